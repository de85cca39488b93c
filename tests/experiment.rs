#![cfg(not(target_arch = "wasm32"))]
//! Tests of the batch experiment (section 4): seeds, shards, resume, the CSV round trip, the summary
//! statistics on a hand-made file, the claims, the single case and the figures.

use std::ops::ControlFlow;
use std::path::PathBuf;

use sheepdog::experiment::grid::{Config, Shard, Sweep, SweepMethod};
use sheepdog::experiment::identity::Producer;
use sheepdog::experiment::plot::{self, Metric};
use sheepdog::experiment::record::{self, RunRow};
use sheepdog::experiment::summary::{self, dedupe};
use sheepdog::experiment::{
    claims, pending_jobs, run_job, run_sweep, trial_seed, Event, SingleCase, Verdict, VERSION,
};
use sheepdog::guidance::ProposedOptions;
use sheepdog::params::{ModelOptions, ModelPreset, Params};
use sheepdog::rng::derive_seed;
use sheepdog::route::Operator;
use sheepdog::sim::placement::place;
use sheepdog::Choice;

fn method(name: &str) -> SweepMethod {
    name.parse().unwrap()
}

/// A small, fast sweep: 2 × 2 cells, FAT and two operators, 3 trials, T = 400, 300 RLS iterations.
fn small_sweep() -> Sweep {
    let config = Config {
        max_steps: 400,
        iterations: 300,
        base_seed: 42,
        ..Config::default()
    };
    Sweep::with_method_names(
        config,
        vec![10, 20],
        vec![0.0012, 0.0014],
        &["fat", "reverse", "jump"],
        3,
    )
    .unwrap()
}

fn run_to_bytes(sweep: &Sweep, shard: Shard) -> Vec<u8> {
    let mut out = record::header_line().into_bytes();
    let jobs = pending_jobs(sweep, shard, &Default::default());
    run_sweep(sweep, &jobs, &mut out, |_| ControlFlow::Continue(())).unwrap();
    out
}

fn temp_path(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("sheepdog-experiment-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join("runs.csv")
}

#[test]
fn trial_seeds_are_pinned() {
    // Pinned: changing the derivation would silently change every published figure.
    assert_eq!(trial_seed(1, 10, 0.001, 0), 17_254_604_585_290_757_808);
    assert_eq!(trial_seed(1, 20, 0.0012, 0), 3_460_180_549_545_241_030);
    assert_eq!(trial_seed(7, 50, 0.0006, 99), 6_624_108_212_397_614_535);
    assert_eq!(
        trial_seed(1, 20, 0.0012, 0),
        derive_seed(1, &[20, 0.0012f64.to_bits(), 0])
    );
    assert_ne!(trial_seed(1, 20, 0.0012, 0), trial_seed(1, 20, 0.0012, 1));
    assert_ne!(trial_seed(1, 20, 0.0012, 0), trial_seed(1, 20, 0.0014, 0));
    assert_ne!(trial_seed(1, 20, 0.0012, 0), trial_seed(2, 20, 0.0012, 0));
}

#[test]
fn every_method_of_a_trial_shares_the_seed_and_the_flock() {
    let s = small_sweep();
    let jobs = s.jobs(Shard::WHOLE);
    assert_eq!(jobs.len(), 4 * 3 * 3);
    for chunk in jobs.chunks(3) {
        assert!(chunk
            .iter()
            .all(|j| j.seed == chunk[0].seed && j.trial == chunk[0].trial));
        assert_eq!(
            chunk[0].seed,
            trial_seed(42, chunk[0].cell.n, chunk[0].cell.rho, chunk[0].trial)
        );
    }
    // The flock depends on the seed alone: the placement the world starts from is the same for every method.
    let j = jobs[0];
    let p = s.config().params(j.cell.n, j.cell.rho);
    assert_eq!(place(&p, j.seed).unwrap(), place(&p, j.seed).unwrap());
    let rows: Vec<RunRow> = jobs[..3]
        .iter()
        .map(|j| run_job(s.config(), j).unwrap())
        .collect();
    assert!(rows[0].route_cost.is_none());
    // Every RLS operator starts from the same random initial route.
    assert_eq!(rows[1].initial_route_cost, rows[2].initial_route_cost);
    assert_eq!(
        run_job(s.config(), &jobs[1]).unwrap(),
        rows[1],
        "a run is a pure function of its job"
    );
}

#[test]
fn shards_partition_the_sweep_and_concatenate_to_the_whole() {
    let s = small_sweep();
    let whole = run_to_bytes(&s, Shard::WHOLE);
    let mut expected = record::read_rows_from(whole.as_slice(), "whole").unwrap();
    assert_eq!(expected.len(), 36);
    // Three shards, each in its own file (with its own header), concatenated as `cat` would.
    let mut cat = Vec::new();
    let mut sizes = Vec::new();
    for i in 1..=3 {
        let shard = Shard { index: i, count: 3 };
        let bytes = run_to_bytes(&s, shard);
        sizes.push(
            record::read_rows_from(bytes.as_slice(), "shard")
                .unwrap()
                .len(),
        );
        cat.extend(bytes);
    }
    assert_eq!(
        sizes.iter().sum::<usize>(),
        36,
        "the shards are disjoint and cover the sweep"
    );
    let mut got = record::read_rows_from(cat.as_slice(), "cat").unwrap();
    record::sort_canonical(&mut got);
    record::sort_canonical(&mut expected);
    assert_eq!(got, expected, "the same rows, bit for bit");
    assert_eq!(
        record::to_csv_string(&got),
        record::to_csv_string(&expected)
    );
    // A shard holds whole trials (all methods of a seed together).
    let one = s.jobs(Shard { index: 2, count: 3 });
    assert!(one.iter().all(|j| j.seed % 3 == 1));
    assert_eq!(one.len() % 3, 0);
}

#[test]
fn the_whole_run_is_deterministic_and_in_grid_order() {
    let s = small_sweep();
    let a = run_to_bytes(&s, Shard::WHOLE);
    assert_eq!(
        a,
        run_to_bytes(&s, Shard::WHOLE),
        "byte-identical across runs, whatever the scheduling"
    );
    let rows = record::read_rows_from(a.as_slice(), "a").unwrap();
    let mut sorted = rows.clone();
    record::sort_canonical(&mut sorted);
    assert_eq!(
        rows, sorted,
        "an uninterrupted run is already in canonical order"
    );
}

#[test]
fn an_interrupted_sweep_resumed_equals_an_uninterrupted_one() {
    let s = small_sweep();
    let uninterrupted = run_to_bytes(&s, Shard::WHOLE);

    // Interrupt after the first written cell (as a kill between two flushes would).
    let path = temp_path("resume");
    let _ = std::fs::remove_file(&path);
    {
        let mut f = record::open_append(&path).unwrap();
        let jobs = pending_jobs(&s, Shard::WHOLE, &Default::default());
        let stats = run_sweep(&s, &jobs, &mut f, |e| match e {
            Event::CellWritten { .. } => ControlFlow::Break(()),
            Event::Run(_) => ControlFlow::Continue(()),
        })
        .unwrap();
        assert!(stats.stopped);
        assert!(
            stats.cells_written >= 1 && stats.cells_written < 4,
            "{stats:?}"
        );
    }
    let partial = std::fs::read(&path).unwrap();
    assert!(partial.len() < uninterrupted.len());
    assert_eq!(
        partial[..],
        uninterrupted[..partial.len()],
        "what was written is a prefix of the whole"
    );

    // A kill in the middle of a write leaves a partial line: the resume removes it.
    {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .unwrap();
        f.write_all(b"paper,all-joined,gathered,400,300,42,20,0.00")
            .unwrap();
    }
    let resume = |path: &PathBuf| {
        record::repair_tail(path).unwrap();
        let done = record::keys(&record::read_rows(path).unwrap());
        let jobs = pending_jobs(&s, Shard::WHOLE, &done);
        let mut f = record::open_append(path).unwrap();
        run_sweep(&s, &jobs, &mut f, |_| ControlFlow::Continue(())).unwrap()
    };
    let stats = resume(&path);
    assert!(stats.rows_written > 0 && !stats.stopped);
    assert_eq!(
        std::fs::read(&path).unwrap(),
        uninterrupted,
        "byte-identical to the uninterrupted run"
    );

    // Resuming a complete file runs nothing and changes nothing.
    let stats = resume(&path);
    assert_eq!(stats.rows_written, 0);
    assert_eq!(std::fs::read(&path).unwrap(), uninterrupted);
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn resume_skips_only_exact_key_matches() {
    let s = small_sweep();
    let rows = record::read_rows_from(run_to_bytes(&s, Shard::WHOLE).as_slice(), "a").unwrap();
    let done = record::keys(&rows);
    assert!(pending_jobs(&s, Shard::WHOLE, &done).is_empty());
    // Another model reading, switch rule, T or base seed: nothing is done yet.
    let other = |c: Config| {
        let s2 = Sweep::new(
            c,
            s.ns().to_vec(),
            s.rhos().to_vec(),
            s.methods().to_vec(),
            s.trials(),
        )
        .unwrap();
        pending_jobs(&s2, Shard::WHOLE, &done).len()
    };
    let c = *s.config();
    assert_eq!(
        other(Config {
            model: ModelOptions::preset(ModelPreset::Raw),
            ..c
        }),
        36
    );
    assert_eq!(
        other(Config {
            max_steps: 401,
            ..c
        }),
        36
    );
    assert_eq!(other(Config { base_seed: 43, ..c }), 36);
    let pseudo = ProposedOptions {
        switch: sheepdog::guidance::SwitchRule::Pseudocode,
        ..c.options
    };
    assert_eq!(
        other(Config {
            options: pseudo,
            ..c
        }),
        36
    );
    // More trials: only the new ones run.
    let more = Sweep::new(
        c,
        s.ns().to_vec(),
        s.rhos().to_vec(),
        s.methods().to_vec(),
        4,
    )
    .unwrap();
    assert_eq!(pending_jobs(&more, Shard::WHOLE, &done).len(), 4 * 3);
}

/// A hand-made runs file: one cell (N = 10, ρ = 0.001), FAT 3 runs (one censored), Reverse 2 runs; and one
/// cell (N = 20, ρ = 0.001) with FAT 1 run and Reverse 1 run. Each row ends with this code's producer columns
/// for the paper's configuration.
const HAND_MADE_ROWS: &str = "\
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,fat,0,11,true,300,100,,
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,fat,1,12,true,500,200,,
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,fat,2,13,false,10000,5000,,
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,reverse,0,11,true,100,50,40,90
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,reverse,1,12,true,200,70,60,110
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,20,0.001,reverse,0,21,true,400,300,100,200
paper,all-joined,gathered,10000,10000,1,fixed,,,dog,20,0.001,fat,0,21,true,800,1000,,
";

/// Rows of the paper's configuration without their producer columns (`rows`, one a line) as a runs CSV of the
/// one-dog layout (before several dogs, which is still read as one dog's runs): the header, and each row with
/// this code's producer columns.
fn runs_csv(rows: &str) -> String {
    let producer = format!(",{VERSION},{}", Config::default().hash());
    let mut text = format!("{}\n", record::HEADER_ONE_DOG);
    for line in rows.lines() {
        text.push_str(line);
        text.push_str(&producer);
        text.push('\n');
    }
    text
}

/// [`HAND_MADE_ROWS`] as a runs CSV.
fn hand_made() -> String {
    runs_csv(HAND_MADE_ROWS)
}

#[test]
fn summary_statistics_on_a_hand_made_csv() {
    let rows = record::read_rows_from(hand_made().as_bytes(), "hand").unwrap();
    let s = summary::summarize(&rows);
    assert_eq!(s.cells().len(), 4);
    let names: Vec<(usize, &str)> = s.cells().iter().map(|c| (c.n, c.method.name())).collect();
    assert_eq!(
        names,
        vec![(10, "fat"), (10, "reverse"), (20, "fat"), (20, "reverse")],
        "canonical order"
    );
    assert_eq!(s.axes().ns, [10, 20]);
    assert_eq!(s.axes().rhos, [0.001]);
    assert_eq!(s.axes().methods, [SweepMethod::Fat, method("reverse")]);
    let fat = &s.cells()[0];
    assert_eq!((fat.runs, fat.successes), (3, 2));
    assert!((fat.success_rate - 2.0 / 3.0).abs() < 1e-15);
    assert_eq!(fat.mean_distance, Some(150.0));
    let sd = fat.sd_distance.unwrap();
    assert!(
        (sd - 5000f64.sqrt()).abs() < 1e-12,
        "sample sd of 100, 200: {sd}"
    );
    assert_eq!(fat.mean_k_end, Some(400.0), "over the successful runs only");
    assert!((fat.mean_distance_all - 5300.0 / 3.0).abs() < 1e-9);
    assert_eq!(fat.mean_route_cost, None);
    let rev = &s.cells()[1];
    assert_eq!((rev.runs, rev.successes, rev.success_rate), (2, 2, 1.0));
    assert_eq!(rev.mean_distance, Some(60.0));
    assert_eq!(rev.mean_route_cost, Some(50.0));
    assert_eq!(rev.mean_initial_route_cost, Some(100.0));
    assert_eq!(s.cells()[2].sd_distance, None, "one run has no sample sd");
    assert_eq!(s.cell(20, 0.001, method("reverse")), Some(&s.cells()[3]));

    let csv = summary::summary_csv(&s);
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), summary::SUMMARY_HEADER.join(","));
    assert_eq!(
        lines.next().unwrap(),
        "paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,56.418958354775626,fat,3,2,\
         0.6666666666666666,150,70.71067811865476,400,1766.6666666666667,,"
    );

    let c = claims(&rows).unwrap();
    assert_eq!(c.axes.ns, vec![10, 20]);
    let r = &c.ratios[0];
    assert_eq!(r.method, method("reverse"));
    let at10 = &r.per_n[0];
    assert_eq!(at10.of_means.value, Some(60.0 / 150.0));
    assert_eq!(
        (
            at10.of_means.cells,
            at10.of_means.method_runs,
            at10.of_means.fat_runs
        ),
        (1, 2, 2),
        "the successful runs behind the means"
    );
    assert_eq!((at10.all_runs.method_runs, at10.all_runs.fat_runs), (2, 3));
    assert_eq!(r.per_n[1].of_means.value, Some(0.3));
    // Paired: trials 0 and 1 both succeeded at N = 10 (50/100, 70/200); trial 0 at N = 20.
    assert_eq!(at10.paired.value, Some((0.5 + 0.35) / 2.0));
    assert_eq!(at10.paired.method_runs, 2);
    assert_eq!(r.per_n[1].paired.value, Some(0.3));
    assert_eq!(c.success_near_100(), Verdict::NotConfirmed);
    assert_eq!(
        c.fails_less_than_fat(method("reverse")),
        Verdict::Confirmed,
        "reverse never fails, FAT once"
    );
    assert_eq!(
        c.equal_at_smallest_n(method("reverse")),
        Verdict::NotConfirmed
    );
    assert_eq!((r.cells_compared, r.cells_below_fat), (1, 1));
    assert_eq!(c.smaller_as_n_grows(method("reverse")), Verdict::Confirmed);
    assert_eq!(c.strictly_falling(method("reverse")), Some(true));
    assert_eq!(
        c.smaller_as_n_grows(SweepMethod::Fat),
        Verdict::NotMeasurable
    );
    assert_eq!(
        c.reverse_best(),
        Verdict::NotMeasurable,
        "one operator alone ranks nothing"
    );
    // Add a Jump twice as long on every flock: Reverse is then the best operator.
    let mut with_jump = rows.clone();
    for r in rows.iter().filter(|r| r.method == method("reverse")) {
        with_jump.push(RunRow {
            method: method("jump"),
            distance: r.distance * 2.0,
            ..r.clone()
        });
    }
    let c2 = claims(&with_jump).unwrap();
    assert_eq!(c2.reverse_best(), Verdict::Confirmed);
    assert_eq!(c2.ranking[0].method, method("reverse"));
    assert_eq!(c2.ranking[0].successes_common, 2 + 1, "N = 10 and N = 20");
    assert_eq!(c2.ranking[1].cells_best_distance, 0);
    let md = c.to_markdown();
    assert!(
        md.contains("| fat | 66.7 % | 83.3 % | 100.0 % | 1 of 2 | 3 of 4 |"),
        "{md}"
    );
    assert!(
        md.contains("| reverse | ratio of means | 0.400 (n = 2 / 2) | 0.300 (n = 1 / 1) |"),
        "{md}"
    );
    assert!(
        md.contains("|  | paired | 0.425 (2 pairs) | 0.300 (1 pair) |"),
        "{md}"
    );
}

#[test]
fn claim_2a_depends_on_the_statistic_when_the_paired_ratio_disagrees() {
    // One cell, two trials: FAT J = 100 and 1000, the proposed method J = 105 and 400. The ratio of means
    // (252.5 / 550 = 0.46) is far from 1, the mean paired ratio ((1.05 + 0.4) / 2 = 0.725) too; make the pairs
    // agree with "about equal" (1.05 and 0.95) while the means do not.
    let text = runs_csv(
        "paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,fat,0,11,true,300,100,,\n\
         paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,fat,1,12,true,300,1000,,\n\
         paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,reverse,0,11,true,100,105,40,90\n\
         paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,reverse,1,12,true,100,950,40,90\n\
         paper,all-joined,gathered,10000,10000,1,fixed,,,dog,10,0.001,reverse,2,13,true,100,50,40,90\n",
    );
    let rows = record::read_rows_from(text.as_bytes(), "mem").unwrap();
    let c = claims(&rows).unwrap();
    let at = &c.ratios[0].per_n[0];
    assert_eq!(at.paired.value, Some((1.05 + 0.95) / 2.0));
    assert_eq!(at.of_means.value, Some((1105.0 / 3.0) / 550.0));
    assert_eq!(
        c.equal_at_smallest_n(method("reverse")),
        Verdict::DependsOnStatistic
    );
    let line = &c.verdicts()[2];
    assert_eq!(line.claim, "2a. J(reverse) ≈ J(FAT) at N = 10");
    assert_eq!(
        line.detail,
        "ratio of means 0.670 (n = 3 / 2), paired 1.000 (2 pairs)"
    );
}

#[test]
fn a_method_cannot_fail_less_often_than_a_fat_that_never_fails() {
    let text = hand_made().replace(",fat,2,13,false,10000,5000,,", ",fat,2,13,true,700,300,,");
    let rows = record::read_rows_from(text.as_bytes(), "hand").unwrap();
    let c = claims(&rows).unwrap();
    assert_eq!(c.fat_success().unwrap().failures(), 0);
    assert_eq!(
        c.fails_less_than_fat(method("reverse")),
        Verdict::NotConfirmed
    );
    assert!(c
        .to_markdown()
        .contains("FAT never fails under this reading"));
    assert_eq!(
        c.verdicts()[1].detail,
        "fails in 0 of 3 runs, FAT in 0 of 4"
    );
}

#[test]
fn duplicates_and_conflicts() {
    let rows = record::read_rows_from(hand_made().as_bytes(), "hand").unwrap();
    let twice: Vec<RunRow> = rows.iter().chain(&rows).cloned().collect();
    let (once, dropped) = dedupe(twice).unwrap();
    assert_eq!((once.len(), dropped), (rows.len(), rows.len()));
    let mut bad = rows.clone();
    bad.push(RunRow {
        distance: 101.0,
        ..rows[0].clone()
    });
    assert!(dedupe(bad).is_err());
    let mut mixed = rows.clone();
    mixed.push(RunRow {
        config: Config {
            model: ModelOptions::preset(ModelPreset::Raw),
            ..rows[0].config
        },
        ..rows[0].clone()
    });
    assert!(
        claims(&mixed).is_err(),
        "the claims refuse to mix model readings"
    );
    assert_eq!(summary::configs(&mixed).len(), 2);
    let ids = summary::identities(&mixed);
    assert_eq!(ids.len(), 2);
    assert!(summary::describe_mix(&ids).starts_with("model (paper, raw)"));
    // The same run from another producer: refused as such, and a mix of producers is named by its version.
    let old = Producer {
        version: "0.0.1".into(),
        ..rows[0].producer.clone()
    };
    let mut two = rows.clone();
    two.push(RunRow {
        producer: old.clone(),
        ..rows[0].clone()
    });
    let e = dedupe(two).unwrap_err().to_string();
    assert!(
        e.contains(&format!(
            "from two producers, version {VERSION} config_hash "
        )) && e.contains("and version 0.0.1 config_hash "),
        "{e}"
    );
    let mut later = rows.clone();
    later.push(RunRow {
        producer: old,
        trial: 9,
        ..rows[0].clone()
    });
    let ids = summary::identities(&later);
    assert_eq!(
        summary::describe_mix(&ids),
        format!("version (0.0.1, {VERSION})")
    );
}

#[test]
fn report_figures_are_svg() {
    let rows = record::read_rows_from(hand_made().as_bytes(), "hand").unwrap();
    let s = summary::summarize(&rows);
    for m in [Metric::Success, Metric::Distance] {
        let svg = plot::heatmaps(&s, m, "test").unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("proposed (Reverse)"));
        let svg = plot::paper_panels(&s, m, "test").unwrap();
        assert!(svg.contains("N = 20"));
    }
    assert!(plot::heatmaps(&summary::Summary::default(), Metric::Success, "").is_err());
}

#[test]
fn single_case_is_consistent_with_the_runs() {
    let params = Params {
        max_steps: 600,
        ..Params::with_flock(12, 0.0012)
    };
    let case = SingleCase::compute(params, 5, 2000, ProposedOptions::default()).unwrap();
    assert_eq!(case.operators.len(), 3);
    assert_eq!(case.runs.len(), 4);
    for (op, run) in case.operators.iter().zip(&case.runs) {
        assert_eq!(case.run_of(op.operator), Some(run));
        assert_eq!(op.operator.name(), run.method.name());
        assert_eq!(op.trace.len(), 2001);
        assert_eq!(op.trace[0], case.initial_cost);
        let iters: Vec<u64> = op.snapshots.iter().map(|s| s.iteration).collect();
        assert_eq!(iters, vec![0, 100, 1000, 2000]);
        assert_eq!(op.snapshots[0].order, case.initial_order);
        // The stepped search ends where the world's own plan does.
        assert_eq!(&op.last().order, &run.plan.as_ref().unwrap().order);
        assert!(
            op.trace.windows(2).all(|w| w[1] <= w[0]),
            "RLS never accepts a worse route"
        );
        assert!(op.last_improvement() <= 2000 && op.within_of_final(0.01) <= op.last_improvement());
    }
    assert_eq!(case.runs[3].method, SweepMethod::Fat);
    assert_eq!(case.operators[0].operator, Operator::Reverse);
    for run in &case.runs {
        assert_eq!(run.dog_trail.len(), run.summary.steps as usize + 1);
    }
    for i in 0..3 {
        assert!(plot::route_figure(&case, i).unwrap().contains("i = 1000"));
    }
    assert!(plot::convergence_figure(&case).unwrap().contains("reverse"));
    for i in 0..4 {
        assert!(plot::trajectory_figure(&case, i)
            .unwrap()
            .starts_with("<svg"));
    }
    assert!(plot::route_figure(&case, 3).is_err());
    assert!(case.to_markdown().contains("W(π_ini) ="));
}

/// The committed folder of a model reading, `www/figures/<model>/`.
fn figures_dir(model: ModelPreset) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("www/figures")
        .join(model.name())
}

/// Every committed runs file reads and rewrites to the same bytes, and was written by this code: its rows
/// carry this version and the hash of this code's settings for the reading (a change of either means the
/// figures no longer say what this code computes: re-run the sweep).
#[test]
fn committed_runs_files_read_and_rewrite_to_the_same_bytes() {
    for &model in ModelPreset::ALL {
        let text = std::fs::read_to_string(figures_dir(model).join("runs.csv")).unwrap();
        let rows = record::read_rows_from(text.as_bytes(), model.name()).unwrap();
        assert_eq!(rows.len(), 10_000, "{model}");
        let config = Config {
            model: ModelOptions::preset(model),
            ..Config::default()
        };
        let ours = Producer::of(&config);
        for r in &rows {
            assert_eq!(r.config, config, "{model}");
            assert!(
                r.producer == ours,
                "www/figures/{model}/runs.csv holds a run of version {} with config_hash {}, but this code is \
                 version {} with config_hash {} for it: re-run `sheepdog sweep --model {model} --quiet --out \
                 www/figures/{model}/runs.csv` (into a new file) and check that only the producer columns change",
                r.producer.version,
                r.producer.config_hash,
                ours.version,
                ours.config_hash
            );
        }
        assert!(
            record::to_csv_string(&rows) == text,
            "{model}: runs.csv does not round-trip byte for byte"
        );
    }
}

/// `sheepdog report www/figures/<model>/runs.csv --out www/figures/<model>` rewrites every committed file of the
/// folder byte for byte (the CLI writes exactly [`report_files`]), and the folder holds nothing else but the
/// runs and the single-case figures.
#[test]
fn committed_reports_regenerate_byte_for_byte() {
    use sheepdog::experiment::report::report_files;
    let mut readings = Vec::new();
    for &model in ModelPreset::ALL {
        let dir = figures_dir(model);
        let rows = record::read_rows(&dir.join("runs.csv")).unwrap();
        let files = report_files(&rows).unwrap();
        for f in &files {
            let committed = std::fs::read_to_string(dir.join(&f.name))
                .unwrap_or_else(|e| panic!("{model}/{}: {e}", f.name));
            assert!(
                committed == f.contents,
                "{model}/{} differs from what `sheepdog report` writes; regenerate it with \
                 `sheepdog report www/figures/{model}/runs.csv --out www/figures/{model}`",
                f.name
            );
        }
        for entry in std::fs::read_dir(&dir).unwrap() {
            let name = entry.unwrap().file_name().into_string().unwrap();
            assert!(
                name == "runs.csv" || name == "single-case" || files.iter().any(|f| f.name == name),
                "{model}/{name} is not written by `sheepdog report`"
            );
        }
        readings.push((model, claims(&rows).unwrap()));
    }
    // The index's verdict table is the four readings' verdicts side by side.
    let table = sheepdog::experiment::markdown::verdicts_by_reading(
        &readings
            .iter()
            .map(|(m, c)| (m.name(), c))
            .collect::<Vec<_>>(),
    );
    let index = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("www/figures/README.md"),
    )
    .unwrap();
    let expected = format!("## Verdicts by model reading\n\n{table}");
    assert!(
        index.ends_with(&expected),
        "www/figures/README.md must end with:\n{expected}"
    );
}

#[test]
fn committed_single_case_figures_regenerate_byte_for_byte() {
    use sheepdog::experiment::report::single_case_files;
    use sheepdog::params::ModelOptions;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("www/figures");
    for (&model, dir) in ModelPreset::ALL.iter().zip([
        root.join("single-case"),
        figures_dir(ModelPreset::Raw).join("single-case"),
        figures_dir(ModelPreset::Capped).join("single-case"),
        figures_dir(ModelPreset::RawCapped).join("single-case"),
    ]) {
        // `sheepdog figures --model <model>`: N = 20, ρ = 0.0012, seed 1, 10 000 iterations.
        let params = Params {
            model: ModelOptions::preset(model),
            ..Params::with_flock(20, 0.0012)
        };
        let case = SingleCase::compute(params, 1, 10_000, ProposedOptions::default()).unwrap();
        for f in single_case_files(&case).unwrap() {
            let committed = std::fs::read_to_string(dir.join(&f.name)).unwrap();
            assert!(
                committed == f.contents,
                "{}/{} differs from what `sheepdog figures --model {model}` writes",
                dir.display(),
                f.name
            );
        }
    }
}

/// The re-planning sweeps of `www/figures/replan/<model>-<dog start>/`.
const REPLAN_FOLDERS: [(ModelPreset, &str); 4] = [
    (ModelPreset::Paper, "fixed"),
    (ModelPreset::Paper, "random"),
    (ModelPreset::RawCapped, "fixed"),
    (ModelPreset::RawCapped, "random"),
];

/// `sheepdog report www/figures/replan/<folder>/runs.csv --out www/figures/replan/<folder>` rewrites every file of
/// the four re-planning folders byte for byte; their FAT and Reverse rows with the fixed start are the runs of the
/// committed model sweeps (the same seeds, the same flocks); and the index ends with their verdicts side by side.
#[test]
fn committed_replan_reports_regenerate_and_share_the_flocks_of_the_model_sweeps() {
    use sheepdog::experiment::report::report_files;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("www/figures/replan");
    let mut readings = Vec::new();
    for (model, start) in REPLAN_FOLDERS {
        let name = format!("{model}-{start}");
        let dir = root.join(&name);
        let rows = record::read_rows(&dir.join("runs.csv")).unwrap();
        assert_eq!(rows.len(), 25 * 100 * 3, "{name}");
        assert!(rows
            .iter()
            .all(|r| r.config.model == ModelOptions::preset(model)
                && r.config.dog_start.name() == start));
        for f in report_files(&rows).unwrap() {
            let committed = std::fs::read_to_string(dir.join(&f.name))
                .unwrap_or_else(|e| panic!("{name}/{}: {e}", f.name));
            assert!(
                committed == f.contents,
                "{name}/{} differs from what `sheepdog report` writes; regenerate it with `sheepdog report \
                 www/figures/replan/{name}/runs.csv --out www/figures/replan/{name}`",
                f.name
            );
        }
        if start == "fixed" {
            let key = |r: &RunRow| (r.n, r.rho.to_bits(), r.trial, r.method.name());
            let base = record::read_rows(&figures_dir(model).join("runs.csv")).unwrap();
            let base: std::collections::HashMap<_, RunRow> =
                base.into_iter().map(|r| (key(&r), r)).collect();
            let result = |r: &RunRow| {
                let w = (
                    r.route_cost.map(f64::to_bits),
                    r.initial_route_cost.map(f64::to_bits),
                );
                (r.seed, r.success, r.k_end, r.distance.to_bits(), w)
            };
            let mut shared = 0;
            for r in rows.iter().filter(|r| !r.method.replans()) {
                assert_eq!(result(&base[&key(r)]), result(r), "{name}: {r:?}");
                shared += 1;
            }
            assert_eq!(shared, 25 * 100 * 2);
        }
        readings.push((name, claims(&rows).unwrap()));
    }
    let table = sheepdog::experiment::markdown::verdicts_by_reading(
        &readings
            .iter()
            .map(|(m, c)| (m.as_str(), c))
            .collect::<Vec<_>>(),
    );
    let index = std::fs::read_to_string(root.join("README.md")).unwrap();
    let expected = format!("## Verdicts by model reading and dog start\n\n{table}");
    assert!(
        index.ends_with(&expected),
        "www/figures/replan/README.md must end with:\n{expected}"
    );
}

/// Strömbom's dog (issue 26): `www/figures/strombom/<model>/` for `paper` and `lab`. `sheepdog report` rewrites
/// every file of each folder byte for byte, the folder holds nothing else, and its FAT and Reverse rows are the
/// runs of the committed model sweep, bit for bit and under the same config hash (adding the method changed no
/// run).
#[test]
fn committed_strombom_reports_regenerate_and_share_the_runs_of_the_model_sweeps() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("www/figures/strombom");
    for model in [ModelPreset::Paper, ModelPreset::Lab] {
        let dir = root.join(model.name());
        let rows = record::read_rows(&dir.join("runs.csv")).unwrap();
        assert_eq!(rows.len(), 25 * 100 * 3, "{model}");
        report_regenerates(&rows, &dir, &format!("strombom/{model}"));
        let base = model_sweep_runs(model);
        let mut shared = 0;
        for r in rows.iter().filter(|r| r.method != SweepMethod::Strombom) {
            assert_eq!(&base[&run_key(r)], r, "strombom/{model}");
            shared += 1;
        }
        assert_eq!(shared, 25 * 100 * 2, "{model}");
    }
}

/// Several dogs (issue 25 item 4): `www/figures/dogs/<model>/` for `paper` and `lab`. Every row carries this code's
/// version and its team's hash; `sheepdog report` rewrites every file of each folder byte for byte and the folder
/// holds nothing else; and the one-dog rows are the committed model sweep's runs at ρ = 0.001, bit for bit and
/// under the same config hash (several dogs changed no one-dog run).
#[test]
fn committed_dogs_reports_regenerate_and_share_the_one_dog_runs() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("www/figures/dogs");
    for model in [ModelPreset::Paper, ModelPreset::Lab] {
        let dir = root.join(model.name());
        let text = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
        let rows = record::read_rows_from(text.as_bytes(), model.name()).unwrap();
        assert!(
            record::to_csv_string(&rows) == text,
            "dogs/{model}: runs.csv does not round-trip byte for byte"
        );
        let config = Config {
            model: ModelOptions::preset(model),
            ..Config::default()
        };
        for r in &rows {
            assert_eq!(r.config, config, "dogs/{model}");
            assert_eq!(
                r.producer,
                Producer::of_team(&config, r.team),
                "dogs/{model}: a run of another version or team hash: re-run the sweep of \
                 www/figures/dogs/{model}/README.md"
            );
        }
        report_regenerates(&rows, &dir, &format!("dogs/{model}"));
        let base = model_sweep_runs(model);
        let mut shared = 0;
        for r in rows.iter().filter(|r| r.team.is_one()) {
            assert_eq!(&base[&run_key(r)], r, "dogs/{model}");
            shared += 1;
        }
        assert_eq!(shared, 5 * 100 * 2, "{model}");
    }
}

/// `sheepdog report` of `rows` rewrites every committed file of `dir` (named `name` in messages) byte for byte,
/// and the folder holds nothing else but `runs.csv`.
fn report_regenerates(rows: &[RunRow], dir: &std::path::Path, name: &str) {
    let files = sheepdog::experiment::report::report_files(rows).unwrap();
    for f in &files {
        let committed = std::fs::read_to_string(dir.join(&f.name))
            .unwrap_or_else(|e| panic!("{name}/{}: {e}", f.name));
        assert!(
            committed == f.contents,
            "{name}/{} differs from what `sheepdog report` writes; regenerate it with `sheepdog report \
             www/figures/{name}/runs.csv --out www/figures/{name}`",
            f.name
        );
    }
    for entry in std::fs::read_dir(dir).unwrap() {
        let file = entry.unwrap().file_name().into_string().unwrap();
        assert!(
            file == "runs.csv" || files.iter().any(|f| f.name == file),
            "{name}/{file} is not written by `sheepdog report`"
        );
    }
}

/// A run's place in a one-dog sweep: (N, ρ bits, trial, method).
fn run_key(r: &RunRow) -> (usize, u64, u32, &'static str) {
    (r.n, r.rho.to_bits(), r.trial, r.method.name())
}

/// The runs of the committed model sweep `www/figures/<model>/runs.csv`, by [`run_key`].
fn model_sweep_runs(
    model: ModelPreset,
) -> std::collections::HashMap<(usize, u64, u32, &'static str), RunRow> {
    record::read_rows(&figures_dir(model).join("runs.csv"))
        .unwrap()
        .into_iter()
        .map(|r| (run_key(&r), r))
        .collect()
}
