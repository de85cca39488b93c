//! Bad parameters, seeds, solvers, settings and indices: JS `Error`s that name their field and carry a code, never
//! a panic; and the one wasm-only kernel.

use super::*;

/// Every error carries a stable code and the refused value, so the page can word it in any language (the
/// message stays the core's English one, the CLI's).
/// `div_lanes` (one `f64x2.div` here) is the two scalar divisions, bit for bit, on ordinary, subnormal, huge,
/// signed and special values.
#[wasm_bindgen_test]
fn div_lanes_is_two_scalar_divisions() {
    use sheepdog::sim::flock::div_lanes;
    let values = [
        1.0,
        -3.7,
        0.1,
        1e-310,
        -2.5e-320,
        1.7e308,
        0.0,
        -0.0,
        f64::INFINITY,
        f64::NAN,
    ];
    for &x in &values {
        for &y in &values {
            for &s in &values {
                let q = div_lanes(glam::DVec2::new(x, y), s);
                // A NaN's bits are not fixed by wasm (any NaN may come out), so NaN only has to stay NaN.
                let same =
                    |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                assert!(same(q.x, x / s), "{x} / {s}: {}", q.x);
                assert!(same(q.y, y / s), "{y} / {s}: {}", q.y);
            }
        }
    }
}

#[wasm_bindgen_test]
fn errors_carry_a_code_and_the_refused_value() {
    let n0 = || wasm::check_params(obj(&[("n", 0.into())]));
    assert_eq!(
        code_of(n0()),
        ("out_of_range".to_string(), Some("0".to_string()))
    );
    assert_eq!(
        message(n0()),
        format!("invalid n = 0: must be an integer in 1..={MAX_N}")
    );
    assert_eq!(
        code_of(wasm::check_seed("x")),
        ("out_of_range".to_string(), Some("\"x\"".to_string()))
    );
    assert_eq!(
        code_of(wasm::check_choice("model", "literal")),
        ("out_of_range".to_string(), Some("literal".to_string()))
    );
    assert_eq!(
        code_of(wasm::check_params(obj(&[("density", "abc".into())]))),
        ("shape".to_string(), None)
    );
    assert_eq!(code_of(wasm::check_choice("colour", "red")).0, "general");
}

/// The sweep's refusals carry the field of the control at fault, the code, the refused value and the reason
/// that picks the page's message (`error.<code>.<reason>`): what is wrong for the binding's own refusals, the
/// core's field for a core error shown on a sweep control (`density` on `rho`).
#[wasm_bindgen_test]
fn sweep_errors_carry_their_reason() {
    let sweep = |k: &str, v: &str| wasm::check_sweep(obj(&[(k, v.into())]));
    let all = |k: &str, v: &str| {
        let e = thrown(sweep(k, v));
        let s = |p: &str| get(&e, p).as_string();
        (s("field"), s("code"), s("value"), s("reason"))
    };
    let some = |x: &str| Some(x.to_string());
    assert_eq!(
        all("n", "10,abc"),
        (
            some("n"),
            some("invalid"),
            some("10,abc"),
            some("whole_list")
        )
    );
    assert_eq!(
        all("rho", "0.001,x"),
        (
            some("rho"),
            some("invalid"),
            some("0.001,x"),
            some("decimal_list")
        )
    );
    assert_eq!(
        all("trials", "abc"),
        (some("trials"), some("invalid"), some("abc"), some("whole"))
    );
    assert_eq!(
        all("trials", "0"),
        (some("trials"), some("invalid"), None, some("zero"))
    );
    assert_eq!(
        all("n", "10,10"),
        (some("n"), some("invalid"), some("10"), some("twice"))
    );
    assert_eq!(
        all("n", ""),
        (some("n"), some("invalid"), None, some("empty"))
    );
    assert_eq!(
        all("rho", "5"),
        (
            some("rho"),
            some("out_of_range"),
            some("5"),
            some("density")
        )
    );
    assert_eq!(
        all("max-steps", "0"),
        (
            some("max-steps"),
            some("out_of_range"),
            some("0"),
            some("max_steps")
        )
    );
    // The English message is unchanged (it is the CLI's).
    assert_eq!(
        message(sweep("n", "10,abc")),
        "invalid n = \"10,abc\": must be whole numbers separated by commas, e.g. 10,20,30"
    );
    assert_eq!(message(sweep("trials", "0")), "--trials must be at least 1");
}

/// Bad re-planning settings: the core's message (the CLI's) on the CLI's setting, never a panic.
#[wasm_bindgen_test]
fn replanning_settings_errors_name_their_field() {
    let design = || {
        let mut d = RouteDesign::new(paper_params(), rls("reverse", 100), SEED).unwrap();
        d.finish();
        d
    };
    let d = design();
    let bad = |replan: JsValue| {
        error(Simulation::replanning_from_design(
            &d,
            JsValue::UNDEFINED,
            replan,
        ))
    };
    let cases: &[(JsValue, &str, &str)] = &[
        (
            obj(&[("every", 0.into())]),
            "replan_every",
            "invalid replan_every = 0: must be a whole number of steps in 1..=10000 (T, the censoring time)",
        ),
        (
            obj(&[("every", 10_001.into())]),
            "replan_every",
            "invalid replan_every = 10001: must be a whole number of steps in 1..=10000",
        ),
        (obj(&[("every", 2.5.into())]), "replan_every", "invalid replan"),
        (obj(&[("every", "ten".into())]), "replan_every", "invalid replan"),
        (
            obj(&[("drift", 0.into())]),
            "replan_drift",
            "invalid replan_drift = 0: must be a finite distance in (0, 1e9]",
        ),
        (
            obj(&[("drift", f64::NAN.into())]),
            "replan_drift",
            "invalid replan_drift = NaN",
        ),
        (
            obj(&[("drift", 2e9.into())]),
            "replan_drift",
            "invalid replan_drift = 2000000000",
        ),
        (obj(&[("from", "goal".into())]), "replan_from", "invalid replan"),
        (obj(&[("evry", 10.into())]), "replan", "invalid replan"),
    ];
    for (replan, field, start) in cases {
        let (m, f) = bad(replan.clone());
        assert_eq!(f.as_deref(), Some(*field), "{m}");
        assert!(m.starts_with(start), "{m:?} should start with {start:?}");
        let (m2, f2) = error(wasm::check_replan(replan.clone(), JsValue::UNDEFINED));
        assert_eq!((m2, f2), (m, f), "check_replan says the same");
    }
    // K is checked against the run's own T.
    let short = obj(&[("max_steps", 50.into())]);
    fails_on(
        wasm::check_replan(obj(&[("every", 60.into())]), short),
        Some("replan_every"),
        "invalid replan_every = 60: must be a whole number of steps in 1..=50",
    );
    // Normalised: a missing trigger is off (null), the start defaults to the destination.
    let ok = wasm::check_replan(obj(&[("drift", 5.into())]), JsValue::UNDEFINED).unwrap();
    assert!(get(&ok, "every").is_null());
    assert_eq!(get(&ok, "drift"), 5);
    assert_eq!(get(&ok, "from"), "destination");
    let defaults = wasm::check_replan(JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap();
    assert_eq!(
        (get(&defaults, "every"), get(&defaults, "drift")),
        (100.into(), 20.into())
    );
    // An unfinished design, and a plan not made for it, are refused as for the proposed method.
    let unfinished = RouteDesign::new(paper_params(), rls("reverse", 100), SEED).unwrap();
    fails_on(
        Simulation::replanning_from_design(&unfinished, JsValue::UNDEFINED, JsValue::UNDEFINED),
        None,
        "invalid input: the route design has not finished",
    );
    let other = wasm::plan_route(paper_params(), rls("reverse", 100), "8").unwrap();
    fails_on(
        Simulation::replanning_from_plan(
            &unfinished,
            other,
            JsValue::UNDEFINED,
            JsValue::UNDEFINED,
        ),
        None,
        "invalid input: the plan was not made for this route design",
    );
    // A never-firing trigger is the proposed method, bit for bit, through the bindings too.
    let mut never = Simulation::replanning_from_design(
        &d,
        JsValue::UNDEFINED,
        obj(&[("every", 10_000.into())]),
    )
    .unwrap();
    let mut proposed = Simulation::from_design(&d, JsValue::UNDEFINED).unwrap();
    never.finish();
    proposed.finish();
    assert_eq!(never.replan_count(), 0);
    assert_eq!(
        (never.k(), never.distance().to_bits()),
        (proposed.k(), proposed.distance().to_bits())
    );
}

#[wasm_bindgen_test]
fn errors_name_their_field() {
    let with = |k: &str, v: JsValue| obj(&[("n", 20.into()), ("density", 0.0012.into()), (k, v)]);
    // The core's range checks.
    fails_on(
        Simulation::fat(obj(&[("n", 0.into())]), SEED),
        Some("n"),
        "invalid n = 0",
    );
    let m = message(Simulation::fat(obj(&[("n", 20_001.into())]), SEED));
    assert!(m.contains("1..=20000"), "{m}");
    fails_on(
        Simulation::fat(obj(&[("density", (-1.0).into())]), SEED),
        Some("density"),
        "invalid density",
    );
    fails_on(
        Simulation::fat(obj(&[("density", f64::NAN.into())]), SEED),
        Some("density"),
        "invalid density",
    );
    fails_on(
        Simulation::fat(with("k_flight", (-5.0).into()), SEED),
        Some("k_flight"),
        "invalid k_flight",
    );
    fails_on(
        wasm::check_params(with("goal_radius", (-1.0).into())),
        Some("goal_radius"),
        "invalid goal_radius",
    );
    // A value of the wrong shape names the key it was found under.
    let (m, f) = error(Simulation::fat(obj(&[("density", "abc".into())]), SEED));
    assert_eq!(f.as_deref(), Some("density"), "{m}");
    assert!(
        m.starts_with("invalid parameters: ") && m.ends_with("(at density)"),
        "{m}"
    );
    let (m, f) = error(Simulation::fat(obj(&[("n", 2.5.into())]), SEED));
    assert_eq!(f.as_deref(), Some("n"), "{m}");
    let (m, f) = error(Simulation::fat(
        with("model", obj(&[("alignment", "rawx".into())])),
        SEED,
    ));
    assert_eq!(f.as_deref(), Some("alignment"), "the innermost key: {m}");
    assert!(
        m.contains("invalid alignment = rawx") && m.ends_with("(at model.alignment)"),
        "{m}"
    );
    // Unknown keys are refused, at the top and in nested objects.
    let (m, f) = error(Simulation::fat(with("k_seperation", 1.into()), SEED));
    assert!(
        m.contains("k_seperation"),
        "unknown fields are refused: {m}"
    );
    assert_eq!(f.as_deref(), Some("parameters"));
    let (m, f) = error(Simulation::fat(
        with("model", obj(&[("alignmnt", "raw".into())])),
        SEED,
    ));
    assert!(m.contains("alignmnt"), "also in nested objects: {m}");
    assert_eq!(f.as_deref(), Some("model"));
    fails_on(
        Simulation::fat(JsValue::from_str("n=20"), SEED),
        Some("parameters"),
        "invalid parameters",
    );
    // Accepted forms.
    let raw = Simulation::fat(with("model", obj(&[("alignment", "raw".into())])), SEED).unwrap();
    assert_eq!(
        get(&get(&raw.params().unwrap(), "model"), "alignment"),
        "raw"
    );
    let aliased = Simulation::fat(obj(&[("N", 12.into()), ("rho", 0.001.into())]), SEED).unwrap();
    assert_eq!(
        aliased.n(),
        12,
        "the paper's symbols are accepted as aliases"
    );
    assert!(wasm::check_params(paper_params()).is_ok());
    assert!(
        wasm::check_params(JsValue::UNDEFINED).is_ok(),
        "undefined = Table 1"
    );
    // The number of dogs (the page's `dogs` field), as the core checks it.
    for m in [1.0, 2.0, 8.0] {
        assert!(wasm::check_dogs(m).is_ok(), "{m}");
    }
    for m in [0.0, 9.0, 2.5, -1.0, 1e20, f64::NAN] {
        fails_on(wasm::check_dogs(m), Some("dogs"), "invalid dogs = ");
        assert_eq!(code_of(wasm::check_dogs(m)).0, "out_of_range");
    }
    assert_eq!(
        message(wasm::check_dogs(9.0)),
        "invalid dogs = 9: must be an integer in 1..=8"
    );
    // Seeds.
    for seed in ["", "-1", "abc", "1.5", "18446744073709551616", "0x10"] {
        fails_on(
            Simulation::fat(paper_params(), seed),
            Some("seed"),
            "invalid seed",
        );
        fails_on(wasm::check_seed(seed), Some("seed"), "invalid seed");
    }
    assert_eq!(wasm::check_seed(" 007 ").unwrap(), "7");
    assert_eq!(
        wasm::check_seed("18446744073709551615").unwrap(),
        "18446744073709551615"
    );
    // Solvers: the core's limits, on the field the page shows them at.
    let (m, f) = error(RouteDesign::new(
        obj(&[("n", 30.into())]),
        obj(&[("solver", "exact".into())]),
        SEED,
    ));
    assert_eq!(f.as_deref(), Some("solver"));
    assert!(
        m.starts_with("invalid solver = exact") && m.contains("Held–Karp"),
        "{m}"
    );
    fails_on(
        RouteDesign::new(paper_params(), rls("reverse", 2_000_000_000), SEED),
        Some("iterations"),
        "invalid iterations = 2000000000",
    );
    fails_on(
        wasm::check_solver(obj(&[
            ("solver", "two-opt".into()),
            ("restarts", 20_000_000.into()),
        ])),
        Some("restarts"),
        "invalid restarts",
    );
    fails_on(
        RouteDesign::new(paper_params(), rls("swap", 10), SEED),
        Some("solver"),
        "invalid solver",
    );
    let (m, f) = error(RouteDesign::new(
        obj(&[("n", 20001.into())]),
        rls("reverse", 10),
        SEED,
    ));
    assert_eq!(f.as_deref(), Some("n"));
    assert!(
        m.starts_with("invalid n = 20001") && m.contains("1..=20000"),
        "{m}"
    );
    assert!(wasm::check_solver(rls("exchange", 0)).is_ok());
    // Methods and options.
    fails_on(
        Simulation::new(paper_params(), JsValue::UNDEFINED, SEED),
        Some("method"),
        "invalid method",
    );
    fails_on(
        Simulation::new(paper_params(), obj(&[("method", "sheep".into())]), SEED),
        Some("method"),
        "invalid method",
    );
    let mut d = RouteDesign::new(paper_params(), rls("reverse", 10), SEED).unwrap();
    d.finish();
    let (m, f) = error(Simulation::from_design(
        &d,
        obj(&[("switch", "never".into())]),
    ));
    assert_eq!(f.as_deref(), Some("switch"), "{m}");
    assert!(Simulation::from_design(&d, obj(&[("switch", "pseudocode".into())])).is_ok());
    // Model readings by name.
    fails_on(
        wasm::model_options("literal"),
        Some("model"),
        "invalid model = literal",
    );
    // R_init (eq. 27) through the core's validation.
    let radius =
        |n: JsValue, rho: f64| wasm::initial_radius(obj(&[("n", n), ("density", rho.into())]));
    fails_on(radius(0.into(), 0.0012), Some("n"), "invalid n = 0");
    assert_eq!(error(radius(2.5.into(), 0.0012)).1.as_deref(), Some("n"));
    fails_on(radius(20.into(), 0.0), Some("density"), "invalid density");
    assert!((radius(20.into(), 0.0012).unwrap() - 72.84).abs() < 0.005);
    assert_eq!(
        radius(20.into(), 0.0012).unwrap(),
        Params::default().initial_radius()
    );
    // Index arguments are bounds-checked.
    let sim = Simulation::fat(paper_params(), SEED).unwrap();
    fails_on(sim.is_gathered(20), Some("index"), "invalid index = 20");
    fails_on(sim.sheep_position(u32::MAX), Some("index"), "invalid index");
    assert!(!sim.is_gathered(19).unwrap());
}
