//! Pinned runs: fixed seeds whose outcome is written down, so any change in the dynamics shows.
//!
//! The numbers are the literal model's (`--model paper`) at Table 1, produced by
//! `sheepdog simulate --method fat --n 10 --rho 0.001 --seed S --json` and
//! `sheepdog simulate --method proposed --operator reverse --n 20 --rho 0.0012 --seed S --json`.
#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, ProposedOptions};
use sheepdog::params::Params;
use sheepdog::route::{Operator, Solver};
use sheepdog::{Outcome, World};

fn assert_close(got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-9 * want, "{got} vs pinned {want}");
}

#[test]
fn fat_pinned_successes_and_a_censored_run() {
    let p = Params::with_flock(10, 0.001);
    for (seed, steps, distance) in [
        (2, 540, 3146.0324207601057),
        (3, 310, 1709.428542481823),
        (6, 115, 614.7392896385371),
    ] {
        let mut w = World::fat(p.clone(), seed).unwrap();
        let s = w.run();
        assert!(s.success, "seed {seed}");
        assert_eq!(
            w.outcome(),
            Outcome::Success { k_end: steps },
            "seed {seed}"
        );
        assert_close(s.distance, distance);
    }
    let mut w = World::fat(p, 1).unwrap();
    let s = w.run();
    assert_eq!(w.outcome(), Outcome::Censored);
    assert_eq!(s.steps, 10_000);
    assert_close(s.distance, 81122.94897863535);
}

#[test]
fn proposed_reverse_pinned_on_the_papers_case() {
    let p = Params::with_flock(20, 0.0012);
    let method = Method::Proposed {
        solver: Solver::paper(Operator::Reverse),
        options: ProposedOptions::default(),
    };
    for (seed, steps, distance, w_route) in [
        (1, 253, 913.9421278223489, 419.0056905364557),
        (2, 400, 1485.064117522256, 467.883015520087),
        (3, 530, 1939.926632909948, 503.28451803992175),
    ] {
        let mut w = World::new(p.clone(), &method, seed).unwrap();
        let s = w.run();
        assert!(s.success, "seed {seed}");
        assert_eq!(s.steps, steps, "seed {seed}");
        assert_close(s.distance, distance);
        assert_close(w.plan().unwrap().cost, w_route);
    }
}

/// The results of the probe sweep per producer: (crate version, `config_hash` of `Config::default()`, FNV-1a
/// 64 of the probe's result columns). A change of code that changes any result must come with a new version
/// (Cargo.toml) or, if it changes a setting, a new hash; either way a new line here (see `src/experiment/
/// record.rs`, "The producer identity"). The probe runs every method under every model reading, so a change of
/// the dynamics, the guidance or a solver shows here as well as in the pinned runs above.
const RESULTS: &[(&str, u64, u64)] = &[("0.1.0", 0x113d_2d28_14f2_1cde, 0x1111_0e5b_71af_388f)];

/// The probe: N = 10, ρ = 0.001, every method (by name, so adding one to the list does not change it), 2
/// trials, T = 300, 200 RLS iterations, under each model reading; the digest covers every column but the
/// producer's and the [`LATER_COLUMNS`].
fn probe_digest(readings: &[sheepdog::params::ModelPreset]) -> u64 {
    use sheepdog::experiment::grid::{Config, Shard, Sweep};
    use sheepdog::experiment::identity::fnv1a64;
    use sheepdog::experiment::record::HEADER;
    use sheepdog::experiment::run_job;
    use sheepdog::params::ModelOptions;
    let mut text = String::new();
    for &model in readings {
        let config = Config {
            model: ModelOptions::preset(model),
            max_steps: 300,
            iterations: 200,
            ..Config::default()
        };
        let methods = ["fat", "reverse", "exchange", "jump", "two-opt", "exact"];
        let sweep = Sweep::with_method_names(config, vec![10], vec![0.001], &methods, 2).unwrap();
        for job in sweep.jobs(Shard::WHOLE) {
            let fields = run_job(&config, &job).unwrap().fields();
            // The columns the probe was pinned with: every column but the producer's and those added later
            // (the dog-start and re-planning settings, fixed and off here, and the team, one dog here: none in the
            // hash at those values).
            let pinned: Vec<&str> = HEADER
                .iter()
                .zip(&fields)
                .filter(|(c, _)| {
                    !LATER_COLUMNS.contains(c) && !["version", "config_hash"].contains(c)
                })
                .map(|(_, f)| f.as_str())
                .collect();
            text.push_str(&pinned.join(","));
            text.push('\n');
        }
    }
    assert_eq!(text.lines().count(), readings.len() * 6 * 2);
    fnv1a64(text.as_bytes())
}

/// The columns added after the probe was pinned: left out of its text (the dog's start and re-planning; the team
/// of issue 25, one dog here: `dogs` 1, no combine, no rule, `max_distance` = `distance`).
const LATER_COLUMNS: [&str; 8] = [
    "dog_start_mode",
    "replan_every",
    "replan_drift",
    "replan_from",
    "dogs",
    "flight_combine",
    "fat_dogs",
    "max_distance",
];

/// The readings of the probe behind [`RESULTS`]: the four it was pinned with. A reading added later gets its own
/// pinned digest ([`LAB_PROBE`]), so adding it leaves the digest of the others, and so its evidence, as it was.
const PROBE_READINGS: [sheepdog::params::ModelPreset; 4] = {
    use sheepdog::params::ModelPreset::{Capped, Paper, Raw, RawCapped};
    [Paper, Raw, Capped, RawCapped]
};

/// The probe's digest under the `lab` reading alone, for version 0.1.0 and the default configuration's hash of
/// [`RESULTS`]; a change of the floor, the sign or anything they run through shows here.
const LAB_PROBE: u64 = 0x6836_ddfe_8182_d8bb;

/// The probe's digest under the `lab-dog` reading alone (issue 27; as [`LAB_PROBE`]): a change of the dog's
/// offset, its averaged repulsion or anything they run through shows here.
const LAB_DOG_PROBE: u64 = 0xae31_f4b8_d248_65f3;

#[test]
fn a_change_of_results_comes_with_a_new_version_or_config_hash() {
    use sheepdog::experiment::grid::Config;
    use sheepdog::experiment::VERSION;
    use sheepdog::params::ModelPreset;
    use sheepdog::Choice;
    // Every reading is in one of the two digests.
    assert!(
        ModelPreset::ALL
            .iter()
            .all(|m| PROBE_READINGS.contains(m)
                || [ModelPreset::Lab, ModelPreset::LabDog].contains(m))
    );
    assert_eq!(
        probe_digest(&[ModelPreset::Lab]),
        LAB_PROBE,
        "the lab reading's probe results changed: see RESULTS"
    );
    let lab_dog = probe_digest(&[ModelPreset::LabDog]);
    assert_eq!(
        lab_dog, LAB_DOG_PROBE,
        "the lab-dog reading's probe results changed ({lab_dog:#018x}): see RESULTS"
    );
    let digest = probe_digest(&PROBE_READINGS);
    let hash = Config::default().hash().0;
    let line = format!("(\"{VERSION}\", {hash:#018x}, {digest:#018x})");
    match RESULTS.iter().find(|(v, h, _)| *v == VERSION && *h == hash) {
        Some(&(_, _, pinned)) => assert_eq!(
            digest, pinned,
            "the probe's results changed under the same version {VERSION} and config_hash {hash:016x}: rows of \
             different results would carry the same producer. Bump `version` in Cargo.toml, then add the line \
             this test prints for it to RESULTS and regenerate www/figures/*/runs.csv (now: {line})"
        ),
        None => panic!(
            "version {VERSION} with config_hash {hash:016x} has no pinned results: add {line} to RESULTS in \
             tests/pinned.rs"
        ),
    }
}
