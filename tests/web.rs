//! The browser bindings (`sheepdog::wasm`), tested in headless Chromium:
//! `wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver -- --test web`
//! (or, without a browser, `wasm-pack test --node -- --test web`).
//!
//! * creating a simulation and a route design, stepping them, and reading the typed-array views;
//! * bad parameters, seeds, solvers and indices returning errors (never panicking);
//! * a seed's result through the bindings equal, bit for bit, to the core run in the same module and to the
//!   native result pinned below — `tests/wasm_parity.rs` asserts the same constants natively, so a divergence
//!   between native and wasm fails one of the two (and the e2e test compares the page with the CLI).

#![cfg(target_arch = "wasm32")]

use js_sys::{Float64Array, Object, Reflect, Uint32Array, WebAssembly};
use sheepdog::guidance::{Method, ProposedOptions};
use sheepdog::route::{Operator, Solver};
use sheepdog::wasm::{self, RouteDesign, Simulation};
use sheepdog::{Params, World};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "common/pinned.rs"]
mod pinned;
use pinned::{Pinned, PINNED};

const SEED: &str = "7";

fn obj(fields: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in fields {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn paper_params() -> JsValue {
    obj(&[("n", 20.into()), ("density", 0.0012.into())])
}

fn rls(operator: &str, iterations: u32) -> JsValue {
    obj(&[
        ("solver", "rls".into()),
        ("operator", operator.into()),
        ("iterations", iterations.into()),
    ])
}

#[track_caller]
fn message<T>(r: Result<T, wasm_bindgen::JsError>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => {
            let v: JsValue = e.into();
            v.dyn_into::<js_sys::Error>()
                .expect("a JS Error")
                .message()
                .into()
        }
    }
}

fn buffer() -> js_sys::ArrayBuffer {
    wasm_bindgen::memory()
        .dyn_into::<WebAssembly::Memory>()
        .unwrap()
        .buffer()
        .dyn_into()
        .unwrap()
}

fn f64_view(ptr: *const f64, len: usize) -> Vec<f64> {
    Float64Array::new_with_byte_offset_and_length(&buffer(), ptr as u32, len as u32).to_vec()
}

fn u32_view(ptr: *const usize, len: usize) -> Vec<u32> {
    Uint32Array::new_with_byte_offset_and_length(&buffer(), ptr as u32, len as u32).to_vec()
}

fn summary_field(sim: &Simulation, field: &str) -> JsValue {
    Reflect::get(&sim.summary().unwrap(), &field.into()).unwrap()
}

#[wasm_bindgen_test]
fn create_step_and_read_views() {
    let mut sim = Simulation::fat(paper_params(), SEED).unwrap();
    assert_eq!((sim.k(), sim.n(), sim.sheep_len()), (0, 20, 40));
    assert_eq!(sim.method(), "fat");
    assert_eq!(sim.trail_len(), 2);
    assert_eq!(sim.distance_trail_len(), 1);
    assert_eq!(sim.target(), -1);
    assert!(sim.running());
    // The sheep view is the core's flock, bit for bit.
    let core = World::fat(Params::default(), 7).unwrap();
    let view = f64_view(sim.sheep_ptr(), sim.sheep_len());
    for (i, p) in core.sheep().iter().enumerate() {
        assert_eq!(view[2 * i].to_bits(), p.x.to_bits());
        assert_eq!(view[2 * i + 1].to_bits(), p.y.to_bits());
        let at = sim.sheep_position(i as u32).unwrap();
        assert_eq!((at[0], at[1]), (p.x, p.y));
    }
    assert!(sim.step());
    assert!(sim.advance(9));
    assert_eq!(sim.k(), 10);
    assert!(sim.target() >= 0);
    // x_d[0..=10] and J[0..=10]; the trail ends at the dog, J at the distance, and J[0] = 0.
    let trail = f64_view(sim.trail_ptr(), sim.trail_len());
    assert_eq!(trail.len(), 22);
    assert_eq!((trail[0], trail[1]), (-30.0, 50.0));
    assert_eq!((trail[20], trail[21]), (sim.dog_x(), sim.dog_y()));
    let j = f64_view(sim.distance_trail_ptr(), sim.distance_trail_len());
    assert_eq!(j.len(), 11);
    assert_eq!(j[0], 0.0);
    assert_eq!(j[10], sim.distance());
    assert!(j.windows(2).all(|w| w[1] >= w[0]));
    // The trail pointer is stable (reserved for T + 1 points).
    let ptr = sim.trail_ptr();
    sim.advance(100);
    assert_eq!(sim.trail_ptr(), ptr);
    assert_eq!(sim.trail_capacity(), 10_001);
    assert_eq!(wasm::phase_names()[sim.phase_code() as usize], "fat");
    assert_eq!(sim.order_len(), 0);
    assert_eq!(sim.gathered_len(), 0);
    assert_eq!(sim.destination(), -1);
}

#[wasm_bindgen_test]
fn route_design_improves_and_hands_over() {
    let mut d = RouteDesign::new(paper_params(), rls("reverse", 10_000), SEED).unwrap();
    assert_eq!((d.n(), d.iteration(), d.budget()), (20, 0.0, 10_000.0));
    assert_eq!(d.cost(), d.initial_cost());
    assert_eq!(d.trace_len(), 1);
    assert!(
        Simulation::from_design(&d, JsValue::UNDEFINED).is_err(),
        "not finished yet"
    );
    let mut last = d.cost();
    while d.step(333) {
        assert!(
            d.cost() <= last * (1.0 + 1e-12),
            "RLS never accepts a worse order"
        );
        last = d.cost();
    }
    assert!(d.done());
    assert_eq!(d.iteration(), 10_000.0);
    assert!(
        d.cost() < 0.6 * d.initial_cost(),
        "W fell: {} → {}",
        d.initial_cost(),
        d.cost()
    );
    assert!(d.accepted() > 0.0);
    let trace = f64_view(d.trace_ptr(), d.trace_len());
    assert_eq!(trace.len(), 10_001);
    assert_eq!(trace[0], d.initial_cost());
    assert!(trace.windows(2).all(|w| w[1] <= w[0]));
    let mut order = u32_view(d.order_ptr(), d.order_len());
    order.sort_unstable();
    assert_eq!(
        order,
        (0..20).collect::<Vec<u32>>(),
        "the route is a permutation"
    );

    let mut sim = Simulation::from_design(&d, JsValue::UNDEFINED).unwrap();
    assert_eq!(sim.method(), "proposed");
    assert_eq!(
        u32_view(sim.order_ptr(), sim.order_len()),
        u32_view(d.order_ptr(), d.order_len())
    );
    assert_eq!(wasm::phase_names()[sim.phase_code() as usize], "approach");
    sim.finish();
    assert_eq!(sim.gathered_len(), 20);
    assert!(sim.is_gathered(0).unwrap());
    assert_eq!(summary_field(&sim, "outcome"), "success");
}

#[wasm_bindgen_test]
fn bindings_equal_core_and_pinned_native() {
    for Pinned {
        operator,
        success,
        steps,
        distance,
        route_cost: cost,
    } in PINNED
    {
        let method = if operator.is_some() {
            "proposed"
        } else {
            "fat"
        };
        // Through the bindings, the page's way: animate the design, then herd.
        let mut sim = match operator {
            Some(op) => {
                let mut d = RouteDesign::new(paper_params(), rls(op, 10_000), SEED).unwrap();
                while d.step(1234) {}
                Simulation::from_design(&d, JsValue::UNDEFINED).unwrap()
            }
            None => Simulation::fat(paper_params(), SEED).unwrap(),
        };
        sim.finish();
        let label = format!("{method} {operator:?}");
        assert_eq!(summary_field(&sim, "success"), success, "{label}");
        assert_eq!(
            summary_field(&sim, "steps").as_f64(),
            Some(f64::from(steps)),
            "{label}"
        );
        assert_eq!(sim.k(), steps, "{label}");
        assert_eq!(
            sim.distance().to_bits(),
            distance.to_bits(),
            "{label}: J = {:?}",
            sim.distance()
        );
        match cost {
            Some(w) => assert_eq!(
                sim.route_cost().to_bits(),
                w.to_bits(),
                "{label}: W = {:?}",
                sim.route_cost()
            ),
            None => assert!(sim.route_cost().is_nan()),
        }
        // The core in this same wasm module, in one call.
        let m = match operator {
            Some(op) => Method::Proposed {
                solver: Solver::paper(op.parse::<Operator>().unwrap()),
                options: ProposedOptions::default(),
            },
            None => Method::Fat,
        };
        let core = World::new(Params::default(), &m, 7).unwrap().run();
        assert_eq!(
            (core.success, core.steps, core.distance.to_bits()),
            (success, steps, distance.to_bits()),
            "{label}"
        );
        // And the bindings' one-call constructor.
        let js_method = match operator {
            Some(op) => obj(&[("method", "proposed".into()), ("solver", rls(op, 10_000))]),
            None => obj(&[("method", "fat".into())]),
        };
        let mut direct = Simulation::new(paper_params(), js_method, SEED).unwrap();
        direct.finish();
        assert_eq!(direct.distance().to_bits(), distance.to_bits(), "{label}");
    }
}

#[wasm_bindgen_test]
fn bad_inputs_are_errors_not_panics() {
    let with = |k: &str, v: JsValue| obj(&[("n", 20.into()), ("density", 0.0012.into()), (k, v)]);
    let m = message(Simulation::fat(obj(&[("n", 0.into())]), SEED));
    assert!(m.starts_with("invalid n = 0"), "{m}");
    let m = message(Simulation::fat(obj(&[("n", 20_001.into())]), SEED));
    assert!(m.contains("1..=20000"), "{m}");
    let m = message(Simulation::fat(obj(&[("density", (-1.0).into())]), SEED));
    assert!(m.starts_with("invalid density"), "{m}");
    let m = message(Simulation::fat(obj(&[("density", f64::NAN.into())]), SEED));
    assert!(m.starts_with("invalid density"), "{m}");
    let m = message(Simulation::fat(obj(&[("density", "abc".into())]), SEED));
    assert!(m.starts_with("invalid parameters"), "{m}");
    let m = message(Simulation::fat(with("k_seperation", 1.into()), SEED));
    assert!(
        m.contains("k_seperation"),
        "unknown fields are refused: {m}"
    );
    let m = message(Simulation::fat(
        with("model", obj(&[("alignmnt", "raw".into())])),
        SEED,
    ));
    assert!(m.contains("alignmnt"), "also in nested objects: {m}");
    let raw = Simulation::fat(with("model", obj(&[("alignment", "raw".into())])), SEED).unwrap();
    let model = Reflect::get(&raw.params().unwrap(), &"model".into()).unwrap();
    assert_eq!(Reflect::get(&model, &"alignment".into()).unwrap(), "raw");
    let aliased = Simulation::fat(obj(&[("N", 12.into()), ("rho", 0.001.into())]), SEED).unwrap();
    assert_eq!(
        aliased.n(),
        12,
        "the paper's symbols are accepted as aliases"
    );
    let m = message(Simulation::fat(with("k_flight", (-5.0).into()), SEED));
    assert!(m.starts_with("invalid k_flight"), "{m}");
    let m = message(Simulation::fat(JsValue::from_str("n=20"), SEED));
    assert!(m.starts_with("invalid parameters"), "{m}");
    for seed in ["", "-1", "abc", "1.5", "18446744073709551616", "0x10"] {
        let m = message(Simulation::fat(paper_params(), seed));
        assert!(m.starts_with("invalid seed"), "{seed:?}: {m}");
    }
    assert_eq!(wasm::check_seed(" 007 ").unwrap(), "7");
    assert_eq!(
        wasm::check_seed("18446744073709551615").unwrap(),
        "18446744073709551615"
    );
    let m = message(RouteDesign::new(
        obj(&[("n", 30.into())]),
        obj(&[("solver", "exact".into())]),
        SEED,
    ));
    assert!(m.starts_with("invalid solver = exact"), "{m}");
    assert!(m.contains("Held–Karp"), "{m}");
    let m = message(RouteDesign::new(
        paper_params(),
        rls("reverse", 2_000_000_000),
        SEED,
    ));
    assert!(m.starts_with("invalid iterations"), "{m}");
    let m = message(RouteDesign::new(paper_params(), rls("swap", 10), SEED));
    assert!(m.starts_with("invalid solver"), "{m}");
    let m = message(RouteDesign::new(
        obj(&[("n", 5000.into())]),
        rls("reverse", 10),
        SEED,
    ));
    assert!(m.starts_with("invalid n = 5000"), "{m}");
    assert!(m.contains("1..=4000 for the route planner"), "{m}");
    let m = message(Simulation::new(paper_params(), JsValue::UNDEFINED, SEED));
    assert!(m.starts_with("invalid method"), "{m}");
    let m = message(Simulation::new(
        paper_params(),
        obj(&[("method", "sheep".into())]),
        SEED,
    ));
    assert!(m.starts_with("invalid method"), "{m}");
    assert!(wasm::check_params(with("goal_radius", (-1.0).into())).is_err());
    assert!(wasm::check_params(paper_params()).is_ok());
    assert!(
        wasm::check_params(JsValue::UNDEFINED).is_ok(),
        "undefined = Table 1"
    );
    assert!(wasm::check_solver(rls("exchange", 0)).is_ok());
    assert!(wasm::initial_radius(0.0, 0.0012).is_err());
    assert!(wasm::initial_radius(2.5, 0.0012).is_err());
    assert!(wasm::initial_radius(20.0, 0.0).is_err());
    assert!((wasm::initial_radius(20.0, 0.0012).unwrap() - 72.84).abs() < 0.005);
    // Index arguments are bounds-checked.
    let sim = Simulation::fat(paper_params(), SEED).unwrap();
    assert!(message(sim.is_gathered(20)).starts_with("invalid sheep index"));
    assert!(message(sim.sheep_position(u32::MAX)).starts_with("invalid sheep index"));
    assert!(!sim.is_gathered(19).unwrap());
}

#[wasm_bindgen_test]
fn seeds_and_limits() {
    for _ in 0..4 {
        let s = wasm::random_seed().unwrap();
        assert_eq!(wasm::check_seed(&s).unwrap(), s);
        assert!(s.parse::<u64>().unwrap() <= u64::from(u32::MAX));
    }
    let l = wasm::limits().unwrap();
    assert_eq!(
        Reflect::get(&l, &"n_max".into()).unwrap().as_f64(),
        Some(20_000.0)
    );
    assert_eq!(
        Reflect::get(&l, &"exact_max_sheep".into())
            .unwrap()
            .as_f64(),
        Some(20.0)
    );
    assert!(!wasm::version().is_empty());
    // Named model readings, as the CLI's --model, plug into params.model.
    let raw = wasm::model_options("raw").unwrap();
    assert_eq!(Reflect::get(&raw, &"alignment".into()).unwrap(), "raw");
    assert!(message(wasm::model_options("literal")).starts_with("invalid model"));
    let mut sim = Simulation::fat(obj(&[("model", raw)]), SEED).unwrap();
    sim.finish();
    let native = World::fat(
        Params {
            model: sheepdog::ModelOptions::preset(sheepdog::ModelPreset::Raw),
            ..Params::default()
        },
        7,
    )
    .unwrap()
    .run();
    assert_eq!(
        (sim.k(), sim.distance().to_bits()),
        (native.steps, native.distance.to_bits())
    );
}

#[wasm_bindgen_test]
fn views_survive_memory_growth() {
    let sim = Simulation::fat(paper_params(), SEED).unwrap();
    let before = f64_view(sim.sheep_ptr(), sim.sheep_len());
    let old = buffer();
    // A 2000-sheep route problem holds a 2002² distance matrix (32 MB), and a block larger than the whole
    // current memory must grow it whatever earlier tests left behind.
    let big = RouteDesign::new(obj(&[("n", 2000.into())]), rls("reverse", 100), SEED).unwrap();
    let block = vec![1u8; old.byte_length() as usize + (1 << 20)];
    assert_eq!(
        old.byte_length(),
        0,
        "growth detaches the old buffer: views must be rebuilt"
    );
    assert_eq!(
        f64_view(sim.sheep_ptr(), sim.sheep_len()),
        before,
        "same pointer, new buffer, same data"
    );
    assert_eq!(big.sheep_len(), 4000);
    assert_eq!(block[block.len() - 1], 1);
}
