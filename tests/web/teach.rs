//! The teaching views (`Terms`, `RouteDesign::step_one`, `term_table`, `check_agent`): the core's, bit for bit.

use super::*;
use sheepdog::guidance::JoinKind as CoreJoinKind;
use sheepdog::sim::terms::{DogTerm as CoreDogTerm, SheepTerm as CoreSheepTerm};
use sheepdog::wasm::{CommandLayout, MoveSlot, Terms, TermsLayout, TermsSlot};
use sheepdog::StepTerms;

/// The bindings' terms of `sim` (computed with the neighbour list of `of`) equal the core's `StepTerms` of the
/// same state (`core`), read through the snapshot and the views as the page reads them.
#[track_caller]
fn assert_terms(t: &Terms, core: &World, of: Option<usize>) {
    let mut c = StepTerms::new();
    c.compute(core);
    let s = f64_view(t.snapshot_ptr(), t.snapshot_len());
    assert_eq!(s.len(), TermsSlot::ALL.len());
    let slot = |x: TermsSlot| s[x as usize];
    let n = core.sheep().len();
    let d = c.decision().unwrap();
    let k = core.k();
    assert_eq!(slot(TermsSlot::K), f64::from(k));
    assert_eq!(slot(TermsSlot::SheepLen), n as f64);
    assert_eq!(
        slot(TermsSlot::Phase),
        f64::from(Phase::from(d.phase) as u8)
    );
    assert_eq!(slot(TermsSlot::Nu), d.nu.unwrap_or(0) as f64);
    assert_eq!(
        slot(TermsSlot::Destination),
        d.destination.map_or(-1.0, |x| x as f64)
    );
    assert_eq!(slot(TermsSlot::Target), d.command.target as f64, "k = {k}");
    assert_eq!(slot(TermsSlot::Nearest), d.command.nearest as f64);
    assert_eq!(
        [slot(TermsSlot::PushX), slot(TermsSlot::PushY)].map(f64::to_bits),
        d.command.push_point.to_array().map(f64::to_bits)
    );
    assert_eq!(
        slot(TermsSlot::PushEquation),
        f64::from(c.dog_equation(CoreDogTerm::Push))
    );
    match d.join {
        None => {
            assert_eq!(slot(TermsSlot::JoinKind), -1.0);
            assert_eq!(slot(TermsSlot::JoinPassed), -1.0);
            assert!(slot(TermsSlot::JoinDistance).is_nan());
        }
        Some(j) => {
            assert_eq!(
                slot(TermsSlot::JoinKind),
                f64::from(wasm::JoinKind::from(j.kind) as u8)
            );
            assert_eq!(slot(TermsSlot::JoinCandidate), j.candidate as f64);
            assert_eq!(slot(TermsSlot::JoinFarthest), j.farthest as f64);
            assert_eq!(
                slot(TermsSlot::JoinDistance).to_bits(),
                j.distance.to_bits()
            );
            assert_eq!(slot(TermsSlot::JoinRadius).to_bits(), j.radius.to_bits());
            assert_eq!(slot(TermsSlot::JoinPassed), f64::from(u8::from(j.passed)));
        }
    }
    let ptr = |x: TermsSlot| slot(x) as usize as *const f64;
    let sheep = c.sheep();
    let stride = TermsLayout::SheepStride as usize;
    // Read by the exported layout, as the page reads them: sheep i's weighted term t, the dog's terms and v_d.
    let weighted = f64_view(ptr(TermsSlot::WeightedPtr), stride * n);
    for i in 0..n {
        for &t in sheepdog::sim::terms::SheepTerm::ALL {
            let at = stride * i + 2 * t.index();
            assert_eq!(
                [weighted[at], weighted[at + 1]],
                sheep.weighted_term(i, t).to_array(),
                "sheep {i}, {t:?}"
            );
        }
    }
    let dog_view = f64_view(ptr(TermsSlot::DogPtr), TermsLayout::DogLen as usize);
    for (t, (raw, w)) in c.dog().unweighted.iter().zip(&c.dog().weighted).enumerate() {
        let (u, v) = (
            TermsLayout::DogUnweighted as usize + 2 * t,
            TermsLayout::DogWeighted as usize + 2 * t,
        );
        assert_eq!([dog_view[u], dog_view[u + 1]], raw.to_array());
        assert_eq!([dog_view[v], dog_view[v + 1]], w.to_array());
    }
    let at = TermsLayout::DogVelocity as usize;
    assert_eq!(
        [dog_view[at], dog_view[at + 1]],
        c.dog().velocity.to_array()
    );
    assert_eq!(
        bits_of(&f64_view(ptr(TermsSlot::UnweightedPtr), stride * n)),
        bits_of(&flat(sheep.unweighted()))
    );
    assert_eq!(
        bits_of(&f64_view(ptr(TermsSlot::WeightedPtr), stride * n)),
        bits_of(&flat(sheep.weighted()))
    );
    assert_eq!(
        bits_of(&f64_view(ptr(TermsSlot::VelocitiesPtr), 2 * n)),
        bits_of(&flat(sheep.velocities()))
    );
    let counts = u32_view(
        slot(TermsSlot::NeighbourCountsPtr) as usize as *const usize,
        n,
    );
    assert_eq!(counts, sheep.neighbour_counts());
    let dog = c.dog();
    let mut want = flat(&dog.unweighted);
    want.extend(flat(&dog.weighted));
    want.extend([dog.velocity.x, dog.velocity.y]);
    assert_eq!(
        bits_of(&f64_view(
            ptr(TermsSlot::DogPtr),
            TermsLayout::DogLen as usize
        )),
        bits_of(&want)
    );
    // Every dog's terms (DogLen per dog) and command (CommandLayout), dog 1's the view above.
    let m = c.dogs().len();
    assert_eq!(slot(TermsSlot::Dogs), m as f64);
    let dl = TermsLayout::DogLen as usize;
    let all = f64_view(ptr(TermsSlot::DogsPtr), dl * m);
    let cs = CommandLayout::Stride as usize;
    let commands = f64_view(ptr(TermsSlot::CommandsPtr), cs * m);
    for (j, (d, cmd)) in c.dogs().iter().zip(c.commands()).enumerate() {
        let mut want = flat(&d.unweighted);
        want.extend(flat(&d.weighted));
        want.extend([d.velocity.x, d.velocity.y]);
        assert_eq!(
            bits_of(&all[dl * j..dl * (j + 1)]),
            bits_of(&want),
            "dog {j}"
        );
        let row = &commands[cs * j..cs * (j + 1)];
        assert_eq!(row[CommandLayout::Target as usize], cmd.target as f64);
        assert_eq!(row[CommandLayout::Nearest as usize], cmd.nearest as f64);
        assert_eq!(
            [
                row[CommandLayout::PushX as usize],
                row[CommandLayout::PushY as usize]
            ]
            .map(f64::to_bits),
            cmd.push_point.to_array().map(f64::to_bits)
        );
        let decision = if c.decisions().is_empty() {
            c.decision().copied()
        } else {
            c.decisions()[j]
        };
        assert_eq!(
            row[CommandLayout::Phase as usize],
            decision.map_or(-1.0, |d| f64::from(Phase::from(d.phase) as u8)),
            "phase of dog {j}"
        );
        assert_eq!(
            row[CommandLayout::Nu as usize],
            decision.and_then(|d| d.nu).unwrap_or(0) as f64
        );
        assert_eq!(
            row[CommandLayout::Resting as usize],
            f64::from(u8::from(c.resting().get(j).copied().unwrap_or(false)))
        );
        let join = decision.and_then(|d| d.join);
        assert_eq!(
            row[CommandLayout::JoinKind as usize],
            join.map_or(-1.0, |t| f64::from(wasm::JoinKind::from(t.kind) as u8))
        );
        assert_eq!(
            row[CommandLayout::JoinDistance as usize].to_bits(),
            join.map_or(f64::NAN, |t| t.distance).to_bits()
        );
        if m > 1 {
            let mut next = core.clone();
            next.force_step();
            assert_eq!(
                (core.dogs().positions()[j] + d.velocity).to_array(),
                next.dogs().positions()[j].to_array(),
                "dog {j} moves by its v_d"
            );
        }
    }
    // The step moves every agent by exactly these velocities.
    let mut next = core.clone();
    next.force_step();
    for (i, (&x0, &x1)) in core.sheep().iter().zip(next.sheep()).enumerate() {
        assert_eq!(
            (x0 + sheep.velocities()[i]).to_array(),
            x1.to_array(),
            "sheep {i}"
        );
    }
    assert_eq!(
        (core.dog() + dog.velocity).to_array(),
        next.dog().to_array()
    );
    match of {
        None => {
            assert_eq!(slot(TermsSlot::NeighbourOf), -1.0);
            assert_eq!(slot(TermsSlot::NeighbourListLen), 0.0);
        }
        Some(i) => {
            let count = sheep.neighbour_counts()[i] as usize;
            let list = c.neighbours_of(core, i).unwrap().to_vec();
            assert_eq!(slot(TermsSlot::NeighbourOf), i as f64);
            assert_eq!(slot(TermsSlot::NeighbourListLen), list.len() as f64);
            assert_eq!(list.len(), count);
            let view = u32_view(
                slot(TermsSlot::NeighbourListPtr) as usize as *const usize,
                list.len(),
            );
            assert_eq!(view, list);
        }
    }
}

#[wasm_bindgen_test]
fn terms_are_the_cores_for_fat_and_every_phase_of_the_proposed_method() {
    // FAT, seed 7: k = 0 (what `placement | step --terms` prints) and later states.
    let mut sim = Simulation::fat(paper_params(), SEED).unwrap();
    let mut core = World::fat(Params::default(), 7).unwrap();
    let mut t = Terms::new();
    assert_eq!(
        f64_view(t.snapshot_ptr(), t.snapshot_len())[TermsSlot::K as usize],
        -1.0
    );
    for (k, of) in [(0, Some(0)), (1, None), (25, Some(11)), (200, Some(19))] {
        while core.k() < k {
            core.step();
            sim.step();
        }
        t.compute(&sim, of.map(|i| i as u32)).unwrap();
        assert_terms(&t, &core, of);
    }
    // The proposed method in each phase: approach (capture test), gather (gather test), drive (no test).
    let method = Method::Proposed {
        solver: Solver::Rls {
            operator: Operator::Reverse,
            iterations: 10_000,
        },
        options: ProposedOptions::default(),
    };
    let mut core = World::new(Params::default(), &method, 7).unwrap();
    let mut d = RouteDesign::new(paper_params(), rls("reverse", 10_000), SEED).unwrap();
    d.finish();
    let mut sim = Simulation::from_design(&d, JsValue::UNDEFINED).unwrap();
    let mut seen = Vec::new();
    loop {
        t.compute(&sim, Some(3)).unwrap();
        assert_terms(&t, &core, Some(3));
        let phase = sim.phase();
        if !seen.contains(&phase) {
            seen.push(phase);
        }
        assert_eq!(
            f64_view(sim.snapshot_ptr(), sim.snapshot_len())[SimulationSlot::Nu as usize],
            sim.nu() as f64
        );
        if !sim.running() || core.k() > 3000 {
            break;
        }
        let stride = if phase == Phase::Drive { 25 } else { 1 };
        for _ in 0..stride {
            core.step();
        }
        sim.advance(stride);
    }
    assert_eq!(seen, [Phase::Approach, Phase::Gather, Phase::Drive]);
}

/// Several dogs (FAT, issue 25): every dog's terms and command through the views, as the core's.
#[wasm_bindgen_test]
fn terms_of_several_dogs_are_the_cores() {
    let js = obj(&[
        ("n", 30.into()),
        ("density", 0.001.into()),
        ("dogs", 2.into()),
        ("fat_dogs", "partitioned".into()),
    ]);
    let mut sim = Simulation::fat(js, "3").unwrap();
    let params: Params = serde_json::from_value(serde_json::json!({
        "n": 30, "density": 0.001, "dogs": 2, "fat_dogs": "partitioned"
    }))
    .unwrap();
    let mut core = World::fat(params, 3).unwrap();
    let mut t = Terms::new();
    for k in [0, 1, 40, 300] {
        while core.k() < k {
            core.step();
            sim.step();
        }
        t.compute(&sim, Some(4)).unwrap();
        assert_terms(&t, &core, Some(4));
    }
}

/// The proposed method with several dogs: each dog's own phase, ν and join test through the command rows.
#[wasm_bindgen_test]
fn terms_of_several_proposed_dogs_are_the_cores() {
    let js = obj(&[("dogs", 2.into())]);
    let method = obj(&[
        ("method", "proposed".into()),
        ("solver", rls("reverse", 2000)),
    ]);
    let mut sim = Simulation::new(js, method, SEED).unwrap();
    let core_method = Method::Proposed {
        solver: Solver::Rls {
            operator: Operator::Reverse,
            iterations: 2000,
        },
        options: ProposedOptions::default(),
    };
    let params = Params {
        dogs: 2,
        ..Params::default()
    };
    let mut core = World::new(params, &core_method, 7).unwrap();
    let mut t = Terms::new();
    for k in [0, 1, 60, 200] {
        while core.k() < k {
            core.step();
            sim.step();
        }
        t.compute(&sim, Some(2)).unwrap();
        assert_terms(&t, &core, Some(2));
    }
}

#[wasm_bindgen_test]
fn terms_refuse_a_sheep_that_is_not_there() {
    let sim = Simulation::fat(paper_params(), SEED).unwrap();
    let core = World::fat(Params::default(), 7).unwrap();
    let mut t = Terms::new();
    fails_on(
        t.compute(&sim, Some(20)),
        Some("sheep"),
        "invalid sheep = 20: must be a sheep index in 0..20",
    );
    // The terms are computed all the same, without a list.
    assert_terms(&t, &core, None);
}

#[wasm_bindgen_test]
fn step_one_reports_the_cores_candidate_move() {
    for op in ["exchange", "jump", "reverse"] {
        let mut d = RouteDesign::new(paper_params(), rls(op, 300), SEED).unwrap();
        let solver = Solver::Rls {
            operator: op.parse().unwrap(),
            iterations: 300,
        };
        let mut core = sheepdog::RouteDesign::new(Params::default(), solver, 7).unwrap();
        core.record_trace(true);
        let m0 = f64_view(d.move_snapshot_ptr(), d.move_snapshot_len());
        assert_eq!(m0.len(), MoveSlot::ALL.len());
        assert_eq!(m0[MoveSlot::Drawn as usize], 0.0, "nothing drawn yet");
        let (mut kept, mut rejected) = (0, 0);
        for it in 1..=300u64 {
            let before: Vec<u32> = core.search().order().iter().map(|&i| i as u32).collect();
            let step = core.step_one().unwrap();
            let c = step.candidate.unwrap();
            let going = d.step_one();
            assert_eq!(going, !core.is_done());
            let m = f64_view(d.move_snapshot_ptr(), d.move_snapshot_len());
            let at = |s: MoveSlot| m[s as usize];
            assert_eq!(at(MoveSlot::Drawn), 1.0);
            assert_eq!(
                at(MoveSlot::Operator),
                f64::from(wasm::Operator::from(c.operator) as u8)
            );
            assert_eq!(
                [
                    at(MoveSlot::I),
                    at(MoveSlot::J),
                    at(MoveSlot::SheepI),
                    at(MoveSlot::SheepJ)
                ],
                [c.i, c.j, c.sheep_i, c.sheep_j].map(|x| x as f64)
            );
            assert_eq!(at(MoveSlot::Delta).to_bits(), c.delta.to_bits());
            assert_eq!(at(MoveSlot::Kept), f64::from(u8::from(c.kept)));
            assert_eq!(at(MoveSlot::Iteration), it as f64);
            assert_eq!(at(MoveSlot::Accepted), step.progress.accepted as f64);
            let len = at(MoveSlot::OrderLen) as usize;
            let view = |s: MoveSlot| u32_view(at(s) as usize as *const usize, len);
            assert_eq!(view(MoveSlot::BeforePtr), before);
            let mut tried: Vec<usize> = before.iter().map(|&i| i as usize).collect();
            c.mv().apply(&mut tried);
            assert_eq!(
                view(MoveSlot::TriedPtr),
                tried.iter().map(|&i| i as u32).collect::<Vec<_>>()
            );
            if c.kept {
                kept += 1;
                assert_eq!(
                    u32_view(d.order_ptr(), d.order_len()),
                    view(MoveSlot::TriedPtr)
                );
            } else {
                rejected += 1;
                assert_eq!(u32_view(d.order_ptr(), d.order_len()), before);
            }
            assert_design_snapshot(&d, &core);
        }
        assert!(
            kept > 0 && rejected > 0,
            "{op}: {kept} kept, {rejected} rejected"
        );
        assert!(d.done());
        assert!(!d.step_one(), "the budget is spent");
        let m = f64_view(d.move_snapshot_ptr(), d.move_snapshot_len());
        assert_eq!(m[MoveSlot::Drawn as usize], 0.0, "no move once done");
    }
    // A batch step clears the move; two-opt and exact draw none.
    let mut d = RouteDesign::new(paper_params(), rls("reverse", 100), SEED).unwrap();
    d.step_one();
    d.step(5);
    assert_eq!(
        f64_view(d.move_snapshot_ptr(), d.move_snapshot_len())[MoveSlot::Drawn as usize],
        0.0
    );
    let two_opt = obj(&[("solver", "two-opt".into()), ("restarts", 3.into())]);
    let exact = obj(&[("solver", "exact".into())]);
    for solver in [two_opt, exact] {
        let mut d = RouteDesign::new(obj(&[("n", 8.into())]), solver, SEED).unwrap();
        let before = d.iteration();
        d.step_one();
        assert_eq!(d.iteration(), before + 1.0);
        assert_eq!(
            f64_view(d.move_snapshot_ptr(), d.move_snapshot_len())[MoveSlot::Drawn as usize],
            0.0
        );
    }
}

#[wasm_bindgen_test]
fn teaching_enums_tables_and_agents_are_the_cores() {
    for &t in CoreSheepTerm::ALL {
        assert_eq!(wasm::SheepTerm::from(t) as usize, t.index(), "{t:?}");
    }
    for &t in CoreDogTerm::ALL {
        assert_eq!(wasm::DogTerm::from(t) as usize, t.index(), "{t:?}");
    }
    for &k in CoreJoinKind::ALL {
        assert_eq!(wasm::JoinKind::from(k) as usize, k.index(), "{k:?}");
    }
    for &o in Operator::ALL {
        assert_eq!(wasm::Operator::from(o) as usize, o.index(), "{o:?}");
    }
    let table = wasm::term_table(obj(&[("k_separation", 7.5.into())])).unwrap();
    let sheep = Array::from(&get(&table, "sheep"));
    assert_eq!(sheep.length(), 4);
    for (i, &t) in CoreSheepTerm::ALL.iter().enumerate() {
        let row = sheep.get(i as u32);
        assert_eq!(get(&row, "name"), t.name());
        assert_eq!(
            get(&row, "equation").as_f64(),
            Some(f64::from(t.equation()))
        );
        assert_eq!(get(&row, "symbol"), t.symbol());
        assert_eq!(get(&row, "gain_symbol"), t.gain_symbol());
    }
    let gains: Vec<f64> = sheep
        .iter()
        .map(|r| get(&r, "gain").as_f64().unwrap())
        .collect();
    assert_eq!(gains, [7.5, 0.5, 2.0, 500.0], "the given parameters' gains");
    let dog = Array::from(&get(&table, "dog"));
    let push = dog.get(2);
    assert_eq!(get(&push, "name"), "push");
    assert_eq!(
        (
            get(&push, "equation").as_f64(),
            get(&push, "gather_equation").as_f64()
        ),
        (Some(14.0), Some(26.0))
    );
    let gains: Vec<f64> = dog
        .iter()
        .map(|r| get(&r, "gain").as_f64().unwrap())
        .collect();
    assert_eq!(gains, [10.0, 1000.0, 4.5]);
    fails_on(
        wasm::term_table(obj(&[("k_flight", (-1.0).into())])),
        Some("k_flight"),
        "invalid k_flight",
    );

    assert_eq!(wasm::check_agent("dog", 20, None).unwrap(), -1);
    assert_eq!(wasm::check_agent(" DOG ", 20, None).unwrap(), -1);
    assert_eq!(wasm::check_agent("1", 20, None).unwrap(), 0);
    assert_eq!(wasm::check_agent(" 20 ", 20, None).unwrap(), 19);
    assert_eq!(wasm::check_agent("007", 20, None).unwrap(), 6);
    for bad in [
        "0",
        "21",
        "-1",
        "2.5",
        "",
        "cat",
        "1e1",
        "99999999999",
        "dog2",
        "犬",
    ] {
        fails_on(
            wasm::check_agent(bad, 20, None),
            Some("inspect"),
            &format!("invalid inspect = {bad:?}: must be a sheep number in 1..=20 or \"dog\""),
        );
    }
    // Several dogs: dog j is −j.
    assert_eq!(wasm::check_agent("dog", 20, Some(3)).unwrap(), -1);
    assert_eq!(wasm::check_agent("dog1", 20, Some(3)).unwrap(), -1);
    assert_eq!(wasm::check_agent("Dog3", 20, Some(3)).unwrap(), -3);
    for bad in ["dog0", "dog4", "dog-1", "dogs", "dog 2", "éa1"] {
        fails_on(
            wasm::check_agent(bad, 20, Some(3)),
            Some("inspect"),
            &format!(
                "invalid inspect = {bad:?}: must be a sheep number in 1..=20 or \"dog\", \"dog1\" … \"dog3\""
            ),
        );
    }
}

// ---------------------------------------------------------------- the sweep view (src/wasm/sweep.rs, worker.rs)
