//! The exported enums, option lists, defaults and limits, seeds and model readings: the core's.

use super::*;

#[wasm_bindgen_test]
fn enums_and_lists_are_the_cores() {
    for &p in guidance::Phase::ALL {
        assert_eq!(Phase::from(p) as usize, p.index(), "{p:?}");
        assert_eq!(wasm::phase_names()[p.index()], p.name());
    }
    assert_eq!(wasm::phase_names().len(), guidance::Phase::ALL.len());
    for &o in OutcomeKind::ALL {
        assert_eq!(Outcome::from(o) as usize, o.index(), "{o:?}");
        assert_eq!(wasm::outcome_names()[o.index()], o.name());
    }
    assert_eq!(wasm::outcome_names().len(), OutcomeKind::ALL.len());

    let choices = wasm::choices().unwrap();
    fn check<T: Choice + Default>(choices: &JsValue) {
        let setting = get(choices, T::FIELD);
        assert_eq!(
            strings(&get(&setting, "names")),
            T::names().collect::<Vec<_>>(),
            "{}",
            T::FIELD
        );
        assert_eq!(
            get(&setting, "default"),
            T::default().name(),
            "{}",
            T::FIELD
        );
        for name in T::names() {
            assert_eq!(wasm::check_choice(T::FIELD, name).unwrap(), name);
        }
        fails_on(
            wasm::check_choice(T::FIELD, "no-such-name"),
            Some(T::FIELD),
            &format!("invalid {} = no-such-name: must be one of", T::FIELD),
        );
    }
    check::<ModelPreset>(&choices);
    check::<Alignment>(&choices);
    // The page's methods: every MethodKind, the re-planning method and Strömbom's dog included.
    check::<MethodKind>(&choices);
    assert_eq!(
        strings(&get(&get(&choices, "method"), "names")),
        ["fat", "proposed", "replan", "strombom"]
    );
    check::<Solver>(&choices);
    check::<Operator>(&choices);
    check::<SwitchRule>(&choices);
    check::<NearestScope>(&choices);
    check::<guidance::ReplanFrom>(&choices);
    check::<sheepdog::params::DogStart>(&choices);
    check::<sheepdog::params::FlightCombine>(&choices);
    check::<sheepdog::params::FatDogs>(&choices);
    assert_eq!(Object::keys(choices.unchecked_ref::<Object>()).length(), 11);
    for &s in Solver::ALL {
        assert_eq!(wasm::solver_kind(s.name()).unwrap(), s.kind().name(), "{s}");
    }
    fails_on(
        wasm::solver_kind("rls"),
        Some("solver"),
        "invalid solver = rls",
    );
    fails_on(
        wasm::check_choice("colour", "red"),
        None,
        "no setting named \"colour\"",
    );

    let l = wasm::limits().unwrap();
    let num = |k: &str| get(&l, k).as_f64().unwrap();
    assert_eq!(num("n_max"), MAX_N as f64);
    assert_eq!(num("route_max_sheep"), route::MAX_ROUTE_N as f64);
    assert_eq!(num("exact_max_sheep"), route::MAX_EXACT_N as f64);
    assert_eq!(
        (num("density_min"), num("density_max")),
        (MIN_DENSITY, MAX_DENSITY)
    );
    assert_eq!(num("max_iterations"), f64::from(route::MAX_ITERATIONS));
    assert_eq!(num("max_restarts"), f64::from(route::MAX_RESTARTS));
    assert_eq!(
        num("default_iterations"),
        f64::from(route::DEFAULT_ITERATIONS)
    );
    assert_eq!(num("default_restarts"), f64::from(route::DEFAULT_RESTARTS));
    assert_eq!(
        num("default_replan_every"),
        f64::from(guidance::proposed::DEFAULT_REPLAN_EVERY)
    );
    assert_eq!(
        num("default_replan_drift"),
        guidance::proposed::DEFAULT_REPLAN_DRIFT
    );
    assert_eq!(num("max_replan_drift"), sheepdog::params::MAX_COORDINATE);
    assert_eq!(num("max_dogs"), sheepdog::params::MAX_DOGS as f64);
    let table1 = wasm::default_params().unwrap();
    assert_eq!(get(&table1, "n").as_f64(), Some(20.0));
    assert_eq!(get(&table1, "density").as_f64(), Some(0.0012));
    assert_eq!(get(&get(&table1, "model"), "alignment"), "unit");
}

#[wasm_bindgen_test]
fn seeds_and_model_readings() {
    for _ in 0..4 {
        let s = wasm::random_seed().unwrap();
        assert_eq!(wasm::check_seed(&s).unwrap(), s);
        assert!(s.parse::<u64>().unwrap() <= u64::from(u32::MAX));
    }
    assert!(!wasm::version().is_empty());
    // Named model readings, as the CLI's --model, plug into params.model.
    let raw = wasm::model_options("raw").unwrap();
    assert_eq!(get(&raw, "alignment"), "raw");
    let mut sim = Simulation::fat(obj(&[("model", raw)]), SEED).unwrap();
    sim.finish();
    let native = World::fat(
        Params {
            model: sheepdog::ModelOptions::preset(ModelPreset::Raw),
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
    // Every reading (lab too), and options that are no preset (lab with the flight range), run as natively: the
    // same steps and J, bit for bit (T = 1500 keeps the censored readings short).
    let lab_range = sheepdog::ModelOptions {
        flight_range: Some(20.0),
        ..sheepdog::ModelOptions::preset(ModelPreset::Lab)
    };
    let readings = ModelPreset::ALL
        .iter()
        .map(|&p| {
            (
                wasm::model_options(p.name()).unwrap(),
                sheepdog::ModelOptions::preset(p),
            )
        })
        .chain(std::iter::once((
            obj(&[
                ("distance_floor", 3.into()),
                ("alignment_sign", (-1).into()),
                ("flight_range", 20.into()),
            ]),
            lab_range,
        )));
    for (js, model) in readings {
        let params = obj(&[("model", js), ("max_steps", 1500.into())]);
        let mut sim = Simulation::fat(params, SEED).unwrap();
        sim.finish();
        let native = World::fat(
            Params {
                model,
                max_steps: 1500,
                ..Params::default()
            },
            7,
        )
        .unwrap()
        .run();
        assert_eq!(
            (sim.k(), sim.distance().to_bits()),
            (native.steps, native.distance.to_bits()),
            "{model}"
        );
    }
    // lab-dog with the proposed method: its averaged repulsion ranges over I while gathering (issue 27).
    let params = obj(&[
        ("model", wasm::model_options("lab-dog").unwrap()),
        ("max_steps", 1500.into()),
    ]);
    let method = obj(&[
        ("method", "proposed".into()),
        ("solver", rls("reverse", 2000)),
    ]);
    let mut sim = Simulation::new(params, method, SEED).unwrap();
    sim.finish();
    let native = World::new(
        Params {
            model: sheepdog::ModelOptions::preset(ModelPreset::LabDog),
            max_steps: 1500,
            ..Params::default()
        },
        &Method::Proposed {
            solver: Solver::paper(Operator::Reverse).with_iterations(2000),
            options: ProposedOptions::default(),
        },
        7,
    )
    .unwrap()
    .run();
    assert_eq!(
        (sim.k(), sim.distance().to_bits()),
        (native.steps, native.distance.to_bits()),
        "lab-dog, proposed"
    );
}
