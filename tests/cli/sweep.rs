//! `sheepdog sweep`, `merge` and `report`: the runs CSV through pipes, shards, resumes and merges.

use super::*;

#[test]
fn a_reader_closing_stdout_early_ends_the_run_quietly() {
    // Each case reads `bytes` bytes and closes the pipe, as `| head -c BYTES` does. With 0 the pipe closes before
    // the first write; otherwise the output is longer than a pipe's buffer (64 KiB), so a later write fails.
    let many_sheep = serde_json::json!({
        "sheep": (0..3000).map(|i| [f64::from(i % 60) * 7.0, f64::from(i / 60) * 7.0]).collect::<Vec<_>>(),
        "dog": [-30, 50],
    })
    .to_string();
    let sweep = [
        "sweep",
        "--n",
        "10",
        "--rho",
        "0.001",
        "--methods",
        "fat",
        "--trials",
        "4",
        "--quiet",
        "--out",
        "/dev/stdout",
    ];
    let cases: [(&[&str], &str, usize); 13] = [
        (
            &["placement", "--n", "2000", "--rho", "0.001", "--seed", "3"],
            "",
            10,
        ),
        (&["placement"], "", 0),
        (&["simulate"], "", 0),
        (&["simulate", "--method", "proposed", "--json"], "", 0),
        (
            &["simulate", "--max-steps", "300", "--trace", "/dev/stdout"],
            "",
            10,
        ),
        (&["route", "--from-placement"], "", 0),
        (
            &["route", "--from-placement", "--trace", "/dev/stdout"],
            "",
            10,
        ),
        (&["compare", "--n", "10", "--operators", "reverse"], "", 0),
        (
            &["compare", "--n", "10", "--operators", "reverse", "--json"],
            "",
            0,
        ),
        (&["step"], &many_sheep, 10),
        (&["step"], r#"{"sheep": [[0, 0]], "dog": [-30, 50]}"#, 0),
        (&sweep, "", 10),
        (&["simulate", "--help"], "", 0),
    ];
    for (args, stdin, bytes) in cases {
        let out = sheepdog_head(args, stdin, bytes);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(
            err.lines().all(is_usual_note),
            "{args:?} ends silently: {err}"
        );
    }
}

#[test]
fn sweep_streams_the_runs_csv_to_a_pipe() {
    let dir = TempDir::new("sweep-pipe");
    let file = dir.path("runs.csv");
    let args = |out: &str| {
        [
            "sweep",
            "--n",
            "10",
            "--rho",
            "0.001",
            "--methods",
            "fat,reverse",
            "--trials",
            "2",
            "--quiet",
            "--out",
        ]
        .into_iter()
        .chain([out])
        .map(str::to_string)
        .collect::<Vec<_>>()
    };
    let run = |out: &str| {
        let args = args(out);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        sheepdog(&args, "")
    };
    let to_file = run(&file);
    assert!(to_file.status.success());
    let to_stdout = run("/dev/stdout");
    assert!(
        to_stdout.status.success(),
        "{}",
        String::from_utf8_lossy(&to_stdout.stderr)
    );
    let written = std::fs::read(&file).unwrap();
    assert_eq!(written.iter().filter(|&&b| b == b'\n').count(), 1 + 4);
    assert_eq!(to_stdout.stdout, written);
}

/// The flags of a small sweep (what `SWEEP_ARGS` holds for sweep.sbatch): 2 × 2 cells, FAT and Reverse, 3 trials,
/// T = 60, 30 RLS iterations; 24 runs. The N and ρ lists as given (not ascending by default, so the single-machine
/// order differs from the canonical one).
fn spec(n: &str, rho: &str, extra: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = [
        "--n",
        n,
        "--rho",
        rho,
        "--methods",
        "fat,reverse",
        "--trials",
        "3",
        "--max-steps",
        "60",
        "--iterations",
        "30",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    // A later flag of the same name replaces the earlier one (value_delimiter lists would append).
    for pair in extra.chunks(2) {
        match v.iter().position(|a| a == pair[0]) {
            Some(i) => v[i + 1] = pair[1].to_string(),
            None => v.extend(pair.iter().map(|s| s.to_string())),
        }
    }
    v
}

/// The small sweep's default flags.
fn small(extra: &[&str]) -> Vec<String> {
    spec("6,5", "0.002,0.001", extra)
}

fn run(args: &[String]) -> std::process::Output {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    sheepdog(&args, "")
}

/// `sheepdog sweep FLAGS [--shard i/n] --quiet --out OUT`, which must succeed.
fn sweep_into(out: &str, flags: &[String], shard: Option<&str>) {
    let mut args = vec!["sweep".to_string()];
    args.extend(flags.iter().cloned());
    if let Some(s) = shard {
        args.extend(["--shard".to_string(), s.to_string()]);
    }
    args.extend(["--quiet", "--out", out].map(String::from));
    let done = run(&args);
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
}

/// `sheepdog merge INPUTS --out OUT FLAGS`.
fn merge(inputs: &[&str], out: &str, flags: &[String]) -> std::process::Output {
    let mut args = vec!["merge".to_string()];
    args.extend(inputs.iter().map(|s| s.to_string()));
    args.extend(["--out".to_string(), out.to_string()]);
    args.extend(flags.iter().cloned());
    run(&args)
}

/// The three shards of the small sweep, in `dir`.
fn three_shards(dir: &TempDir) -> Vec<String> {
    (1..=3)
        .map(|i| {
            let p = dir.path(&format!("shard-{i}-of-3.csv"));
            sweep_into(&p, &small(&[]), Some(&format!("{i}/3")));
            p
        })
        .collect()
}

#[test]
fn merge_puts_the_shards_of_a_sweep_back_into_its_single_machine_file() {
    let dir = TempDir::new("merge");
    let single = dir.path("single.csv");
    sweep_into(&single, &small(&[]), None);
    let shards = three_shards(&dir);
    let merged = dir.path("merged.csv");
    // Any order of the files; with the sweep's flags, the single-machine bytes.
    let done = merge(&[&shards[2], &shards[0], &shards[1]], &merged, &small(&[]));
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let note = String::from_utf8_lossy(&done.stderr);
    assert!(
        note.starts_with("merge: 24 runs from 3 files → ")
            && note
                .contains("the sweep of the flags: N 6,5 × ρ 0.002,0.001 × fat,reverse × 3 trials"),
        "{note}"
    );
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&single).unwrap()
    );
    // To a pipe as well.
    let mut args = vec!["merge".to_string()];
    args.extend(shards.iter().cloned());
    args.extend(["--out".to_string(), "/dev/stdout".to_string()]);
    args.extend(small(&[]));
    let piped = run(&args);
    assert!(piped.status.success());
    assert_eq!(piped.stdout, std::fs::read(&single).unwrap());
    // Without the flags the grid is inferred from the rows and the order is canonical (N and ρ ascending): the
    // single-machine file of the same sweep over ascending lists. The rows are the same runs, so the same shards do.
    let ascending = dir.path("ascending.csv");
    sweep_into(&ascending, &spec("5,6", "0.001,0.002", &[]), None);
    let inferred = dir.path("inferred.csv");
    let done = merge(&[&shards[1], &shards[2], &shards[0]], &inferred, &[]);
    assert!(done.status.success());
    assert!(String::from_utf8_lossy(&done.stderr)
        .contains("the grid the rows span: N 5,6 × ρ 0.001,0.002"));
    assert_eq!(
        std::fs::read(&inferred).unwrap(),
        std::fs::read(&ascending).unwrap()
    );
    // An existing --out is replaced.
    std::fs::write(&merged, "old").unwrap();
    assert!(
        merge(&[&shards[0], &shards[1], &shards[2]], &merged, &small(&[]))
            .status
            .success()
    );
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&single).unwrap()
    );
}

#[test]
fn a_shard_without_runs_still_writes_its_csv_and_merges() {
    // 8 trials of one cell and one method in 4 shards by trial seed: shard 2 gets none of them.
    let dir = TempDir::new("empty-shard");
    let flags = spec(
        "10",
        "0.0006",
        &["--methods", "fat", "--trials", "8", "--max-steps", "1"],
    );
    let single = dir.path("single.csv");
    sweep_into(&single, &flags, None);
    let shards: Vec<String> = (1..=4)
        .map(|i| {
            let p = dir.path(&format!("shard-{i}-of-4.csv"));
            sweep_into(&p, &flags, Some(&format!("{i}/4")));
            p
        })
        .collect();
    let header = sheepdog::experiment::record::header_line();
    assert_eq!(
        std::fs::read_to_string(&shards[1]).unwrap(),
        header,
        "the empty shard: its header"
    );
    let merged = dir.path("merged.csv");
    let inputs: Vec<&str> = shards.iter().map(String::as_str).collect();
    let done = merge(&inputs, &merged, &flags);
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&single).unwrap()
    );
    // Run again, the empty shard's file is left as it is (nothing to run, nothing to write).
    let before = std::fs::metadata(&shards[1]).unwrap().modified().unwrap();
    sweep_into(&shards[1], &flags, Some("2/4"));
    assert_eq!(
        std::fs::metadata(&shards[1]).unwrap().modified().unwrap(),
        before
    );
}

#[test]
fn merge_refuses_what_is_not_one_complete_sweep() {
    let dir = TempDir::new("merge-refusals");
    let shards = three_shards(&dir);
    let [s1, s2, s3] = [&shards[0], &shards[1], &shards[2]].map(String::as_str);
    let text = |p: &str| std::fs::read_to_string(p).unwrap();
    let edited = |name: &str, from: &str, to: &str, line: usize| {
        let mut lines: Vec<String> = text(s3).lines().map(String::from).collect();
        assert!(
            lines[line - 1].contains(from),
            "{from} in {}",
            lines[line - 1]
        );
        lines[line - 1] = lines[line - 1].replacen(from, to, 1);
        dir.file(name, (lines.join("\n") + "\n").as_bytes())
    };
    let s3_rows = text(s3).lines().count() - 1;
    let version = format!(",{},", sheepdog::experiment::VERSION);
    let copy = dir.file("copy-of-2.csv", text(s2).as_bytes());
    let other_config = dir.path("other-config.csv");
    sweep_into(&other_config, &small(&["--max-steps", "61"]), Some("3/3"));
    let other_version = edited("other-version.csv", &version, ",0.0.1,", 2);
    let bad_seed = {
        let mut lines: Vec<String> = text(s3).lines().map(String::from).collect();
        let mut f: Vec<String> = lines[1].split(',').map(String::from).collect();
        f[17] = "12345".into();
        lines[1] = f.join(",");
        dir.file("bad-seed.csv", (lines.join("\n") + "\n").as_bytes())
    };
    // The same configuration columns and version, another hash: code with other defaults (say, Table 1's gains).
    let hash = text(s3)
        .lines()
        .nth(1)
        .unwrap()
        .rsplit(',')
        .next()
        .unwrap()
        .to_string();
    let other_hash = edited(
        "other-hash.csv",
        &format!(",{hash}"),
        ",0123456789abcdef",
        2,
    );
    // A shard written before the producer columns existed.
    let pre_producer: String = text(s3)
        .lines()
        .map(|l| l.rsplitn(3, ',').nth(2).unwrap().to_string() + "\n")
        .collect();
    let pre_producer = dir.file("pre-producer.csv", pre_producer.as_bytes());
    let malformed = dir.file(
        "malformed.csv",
        format!("{}paper,all-joined\n", text(s3)).as_bytes(),
    );
    let empty = dir.file("empty.csv", b"");
    let header_only = dir.file(
        "header-only.csv",
        sheepdog::experiment::record::header_line().as_bytes(),
    );
    let out = dir.file("merged.csv", b"old");
    let flags = small(&[]);
    let none: Vec<String> = Vec::new();
    let lost = dir.path("lost.csv");
    let cases: Vec<(Vec<&str>, Vec<String>, String)> = vec![
        (vec![s1, s2], flags.clone(), format!("missing {s3_rows} of the 24 runs of the sweep (N 6,5 × ρ 0.002,0.001 × fat,reverse × 3 trials), e.g. N = ")),
        (vec![s1, s2], none.clone(), format!("missing {s3_rows} of the 24 runs of the sweep (N 5,6 × ρ 0.001,0.002 × fat,reverse × 3 trials), e.g. N = ")),
        (vec![s1, s2, s3, &copy], flags.clone(), format!("{copy}:2: duplicate run N = ")),
        (vec![s1, s2, s3, &copy], flags.clone(), format!(" (also in {s2}:2)")),
        (vec![s1, s2, &other_config], none.clone(), format!("{other_config}:2: a run of another configuration than {s1}:2: max_steps 61 ({s1}:2: 60)")),
        (vec![s1, s2, s3], small(&["--max-steps", "61"]), format!("{s1}:2: not a run of the sweep the flags describe, but of another configuration: max_steps 60 (the flags: 61)")),
        (vec![&other_version, s1, s2], flags.clone(), format!("{other_version}:2: not a run of the sweep the flags describe, but of another version of sheepdog: version 0.0.1 (this sheepdog: {})", sheepdog::experiment::VERSION)),
        (vec![s1, s2, &other_version], none.clone(), format!("{other_version}:2: a run of another version of sheepdog than {s1}:2: version 0.0.1 ({s1}:2: {})", sheepdog::experiment::VERSION)),
        (vec![&other_hash, s1, s2], flags.clone(), format!("{other_hash}:2: not a run of the sweep the flags describe, but of another configuration: config_hash 0123456789abcdef (the flags: {hash}), the configuration columns agree, so a setting outside them differs (code with other defaults)")),
        (vec![s1, s2, &other_hash], none.clone(), format!("{other_hash}:2: a run of another configuration than {s1}:2: config_hash 0123456789abcdef ({s1}:2: {hash})")),
        (vec![s1, s2, &pre_producer], flags.clone(), format!("{pre_producer}:1: a runs CSV without the producer columns version and config_hash")),
        (vec![s1, s2, &bad_seed], flags.clone(), format!("{bad_seed}:2: run N = ")),
        (vec![s1, s2, &bad_seed], flags.clone(), "has seed 12345, but its trial seed under base seed 1 is ".to_string()),
        (vec![s1, s2, s3], small(&["--n", "6"]), " is not part of the sweep (N 6 × ρ 0.002,0.001 × fat,reverse × 3 trials)".to_string()),
        (vec![s1, s2, &malformed], flags.clone(), format!("{malformed}:{}: 2 fields, expected 26", s3_rows + 2)),
        (vec![s1, &empty], flags.clone(), format!("{empty}: empty file, not a runs CSV")),
        (vec![&header_only], none.clone(), format!("no runs in {header_only}: only header lines")),
        (vec![s1, &out], flags.clone(), format!("--out {out} is also an input")),
        (vec![s1, s2, s3, s2], flags.clone(), format!("{s2} is given twice (also as {s2}): each shard once")),
        (vec![s1, &lost], flags.clone(), "cannot read".to_string()),
    ];
    for (inputs, flags, needle) in cases {
        let done = merge(&inputs, &out, &flags);
        assert_clean_error(&done, &needle);
        assert_eq!(
            text(&out),
            "old",
            "{needle}: a refused merge leaves --out as it was"
        );
    }
    let leftovers: Vec<_> = std::fs::read_dir(&dir.0)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn sweep_resumes_only_a_file_of_its_own_configuration_and_version() {
    let dir = TempDir::new("resume-identity");
    let runs = dir.path("runs.csv");
    sweep_into(&runs, &small(&["--trials", "2"]), None);
    let before = std::fs::read(&runs).unwrap();
    let mut args = vec!["sweep".to_string()];
    args.extend(small(&["--max-steps", "61"]));
    args.extend(["--quiet", "--out", &runs].map(String::from));
    assert_clean_error(
        &run(&args),
        &format!("{runs}:2: the file holds runs of another configuration: max_steps 60 (this sweep: 61); sweep into another file, or remove this one"),
    );
    assert_eq!(std::fs::read(&runs).unwrap(), before, "nothing appended");
    // The same configuration with more trials resumes: only the new trials run.
    sweep_into(&runs, &small(&[]), None);
    let all = dir.path("all.csv");
    sweep_into(&all, &small(&[]), None);
    let grown = std::fs::read_to_string(&runs).unwrap();
    assert_eq!(
        grown.lines().count(),
        std::fs::read_to_string(&all).unwrap().lines().count()
    );
    // Rows of another version are refused, even when nothing would be left to run.
    let version = format!(",{},", sheepdog::experiment::VERSION);
    std::fs::write(&runs, grown.replacen(&version, ",0.0.1,", 1)).unwrap();
    let mut args = vec!["sweep".to_string()];
    args.extend(small(&[]));
    args.extend(["--quiet", "--out", &runs].map(String::from));
    assert_clean_error(
        &run(&args),
        &format!("{runs}:2: the file holds runs of another version of sheepdog: version 0.0.1 (this sweep: {})", sheepdog::experiment::VERSION),
    );
    // The same columns and version but another config_hash (code with other defaults): refused too.
    let hash = grown.lines().nth(1).unwrap().rsplit(',').next().unwrap();
    std::fs::write(
        &runs,
        grown.replacen(&format!(",{hash}\n"), ",0123456789abcdef\n", 1),
    )
    .unwrap();
    assert_clean_error(
        &run(&args),
        &format!("{runs}:2: the file holds runs of another configuration: config_hash 0123456789abcdef (this sweep: {hash}), the configuration columns agree, so a setting outside them differs (code with other defaults)"),
    );
    // A file from before the producer columns: its producer cannot be known, so it is not resumed.
    let pre_producer: String = grown
        .lines()
        .map(|l| l.rsplitn(3, ',').nth(2).unwrap().to_string() + "\n")
        .collect();
    std::fs::write(&runs, &pre_producer).unwrap();
    assert_clean_error(
        &run(&args),
        &format!("{runs}:1: a runs CSV without the producer columns version and config_hash"),
    );
    assert_eq!(
        std::fs::read_to_string(&runs).unwrap(),
        pre_producer,
        "nothing appended"
    );
}

#[test]
fn report_names_the_settings_that_differ() {
    let dir = TempDir::new("report-mix");
    let a = dir.path("a.csv");
    let b = dir.path("b.csv");
    sweep_into(&a, &small(&["--trials", "1"]), None);
    sweep_into(&b, &small(&["--trials", "1", "--max-steps", "61"]), None);
    let out = dir.path("report");
    assert_clean_error(
        &sheepdog(&["report", "--out", &out, &a, &b], ""),
        "the rows hold 2 configurations, differing in max_steps (60, 61); pick one with",
    );
    // The same run from another version: refused as such.
    let version = format!(",{},", sheepdog::experiment::VERSION);
    let same_runs = dir.file(
        "same-runs.csv",
        std::fs::read_to_string(&a)
            .unwrap()
            .replace(&version, ",0.0.1,")
            .as_bytes(),
    );
    assert_clean_error(
        &sheepdog(&["report", "--out", &out, &a, &same_runs], ""),
        "from two producers, version ",
    );
    // Other runs of the same configuration by another version: the version is what differs.
    let c = dir.path("c.csv");
    sweep_into(&c, &small(&["--trials", "2"]), None);
    let trial_1: String = std::fs::read_to_string(&c)
        .unwrap()
        .lines()
        .filter(|l| l.split(',').nth(16) != Some("0"))
        .map(|l| l.replace(&version, ",0.0.1,") + "\n")
        .collect();
    let old = dir.file("old.csv", trial_1.as_bytes());
    assert_clean_error(
        &sheepdog(&["report", "--out", &out, &a, &old], ""),
        &format!("the rows hold 2 configurations, differing in version (0.0.1, {}); report each producer's files on their own", sheepdog::experiment::VERSION),
    );
}

/// The page's sweep (`sheepdog::experiment::SweepLog`, rows arriving in any order, as from Web Workers) writes
/// the bytes `sheepdog sweep` writes, run with the flags the page prints (`Sweep::cli_args`).
#[test]
fn a_sweep_collected_in_any_order_is_the_clis_csv() {
    use sheepdog::experiment::grid::{Config, Sweep, SweepMethod};
    use sheepdog::experiment::{run_job, SweepLog};
    let config = Config {
        max_steps: 300,
        iterations: 200,
        base_seed: 9,
        ..Config::default()
    };
    let methods = ["jump", "fat", "exact"]
        .iter()
        .map(|m| SweepMethod::parse_with_iterations(m, 200).unwrap())
        .collect();
    let sweep = Sweep::new(config, vec![24, 8], vec![0.0014, 6e-4], methods, 2).unwrap();
    let mut log = SweepLog::new(sweep.clone());
    let rows: Vec<_> = log
        .jobs()
        .iter()
        .map(|j| run_job(&config, j).unwrap())
        .collect();
    for i in (0..rows.len()).rev() {
        log.add(i, rows[i].clone()).unwrap();
    }
    let args = sweep.cli_args();
    let mut argv: Vec<&str> = vec!["sweep", "--quiet", "--threads", "2", "--out", "/dev/stdout"];
    argv.extend(args.iter().map(String::as_str));
    let out = sheepdog(&argv, "");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(String::from_utf8(out.stdout).unwrap(), log.csv());
}

/// The lines of a runs CSV after its header, sorted.
fn sorted_rows(text: &str) -> Vec<String> {
    let mut rows: Vec<String> = text.lines().skip(1).map(String::from).collect();
    rows.sort();
    rows
}

/// A sweep over several dogs (issue 25 item 4): `--dogs`, `--fat-dogs` and `--flight-combine` are settings like
/// any other. The one-dog rows are the one-dog sweep's, byte for byte; FAT runs once per target rule where M > 1;
/// shards merge into the single-machine file; a file of the one-dog layout is brought up to date and resumed;
/// bad values are refused with exit 2 and nothing written.
#[test]
fn a_sweep_over_dogs_keeps_the_one_dog_rows_and_shards_and_resumes() {
    let dir = TempDir::new("sweep-dogs");
    let one = dir.path("one.csv");
    sweep_into(&one, &small(&[]), None);
    let team_flags = small(&[
        "--dogs",
        "1,2",
        "--fat-dogs",
        "shared,partitioned",
        "--flight-combine",
        "mean",
    ]);
    let team = dir.path("team.csv");
    sweep_into(&team, &team_flags, None);
    let one_text = std::fs::read_to_string(&one).unwrap();
    let team_text = std::fs::read_to_string(&team).unwrap();
    let field = |l: &str, i: usize| l.split(',').nth(i).unwrap().to_string();
    let one_dog: Vec<&str> = team_text.lines().filter(|l| field(l, 12) == "1").collect();
    assert_eq!(
        one_dog,
        one_text.lines().skip(1).collect::<Vec<_>>(),
        "the one-dog rows of a --dogs 1,2 sweep are the one-dog sweep's"
    );
    let two: Vec<&str> = team_text.lines().filter(|l| field(l, 12) == "2").collect();
    let fat_rules: Vec<String> = two
        .iter()
        .filter(|l| field(l, 14) == "fat")
        .map(|l| field(l, 15))
        .collect();
    assert_eq!(
        fat_rules.len(),
        2 * 2 * 2 * 3,
        "FAT once per rule, per cell and trial"
    );
    assert!(fat_rules
        .iter()
        .all(|r| r == "shared" || r == "partitioned"));
    assert!(two.iter().all(|l| field(l, 13) == "mean"));
    // The hash covers M (and the combine) where M > 1 only.
    let hash = |l: &str| l.rsplit(',').next().unwrap().to_string();
    assert_eq!(hash(one_dog[0]), hash(one_text.lines().nth(1).unwrap()));
    assert_ne!(hash(two[0]), hash(one_dog[0]));
    // The report of a team sweep: the figures against M, their table and the summary.
    let rep = dir.path("team-report");
    let report = sheepdog(&["report", "--out", &rep, &team], "");
    assert!(
        report.status.success(),
        "{}",
        String::from_utf8_lossy(&report.stderr)
    );
    for f in [
        "dogs_success.svg",
        "dogs_k_end.svg",
        "dogs_distance.svg",
        "dogs_max_distance.svg",
    ] {
        let svg = std::fs::read_to_string(format!("{rep}/{f}")).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("M (dogs)"), "{f}");
        assert!(
            svg.contains("FAT-shared") && svg.contains("FAT-partitioned"),
            "{f}"
        );
    }
    let index = std::fs::read_to_string(format!("{rep}/README.md")).unwrap();
    assert!(
        index.contains("| N, ρ | M | FAT-shared | FAT-partitioned |"),
        "{index}"
    );
    let summary = std::fs::read_to_string(format!("{rep}/dogs_summary.csv")).unwrap();
    assert!(summary.contains(",2,mean,fat,partitioned,"), "{summary}");
    // Shards of the team sweep merge into its single-machine file.
    let (s1, s2) = (dir.path("s1.csv"), dir.path("s2.csv"));
    sweep_into(&s1, &team_flags, Some("1/2"));
    sweep_into(&s2, &team_flags, Some("2/2"));
    let merged = dir.path("merged.csv");
    let done = merge(&[&s2, &s1], &merged, &team_flags);
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), team_text);
    let inferred = dir.path("inferred.csv");
    let done = merge(&[&s1, &s2], &inferred, &[]);
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    assert_eq!(
        sorted_rows(&std::fs::read_to_string(&inferred).unwrap()),
        sorted_rows(&team_text)
    );
    // A merge whose flags name another team is refused.
    let other = small(&["--dogs", "1,2", "--fat-dogs", "shared,partitioned"]);
    assert_clean_error(
        &merge(&[&s1, &s2], &dir.path("no.csv"), &other),
        "2 dogs (mean, shared), fat, trial 1 is not part of the sweep (N 6,5 × ρ 0.002,0.001 × M 1,2 (FAT \
         shared,partitioned, flight sum) × fat,reverse × 3 trials)",
    );
    // A file of the one-dog layout (before several dogs) reads, resumes and is brought up to date.
    let legacy = sheepdog::experiment::record::to_one_dog_layout(&one_text);
    let old = dir.file("old.csv", legacy.as_bytes());
    // Shards of the one-dog layout merge into the current layout's single-machine file.
    let (o1, o2) = (dir.path("o1.csv"), dir.path("o2.csv"));
    sweep_into(&o1, &small(&[]), Some("1/2"));
    sweep_into(&o2, &small(&[]), Some("2/2"));
    for o in [&o1, &o2] {
        let t =
            sheepdog::experiment::record::to_one_dog_layout(&std::fs::read_to_string(o).unwrap());
        std::fs::write(o, t).unwrap();
    }
    let merged_old = dir.path("merged-old.csv");
    let done = merge(&[&o1, &o2], &merged_old, &small(&[]));
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    assert_eq!(std::fs::read_to_string(&merged_old).unwrap(), one_text);
    let report = sheepdog(&["report", "--out", &dir.path("old-report"), &old], "");
    assert!(
        report.status.success(),
        "{}",
        String::from_utf8_lossy(&report.stderr)
    );
    let resume = run(&[
        vec!["sweep".to_string()],
        team_flags.clone(),
        ["--quiet", "--out", &old].map(String::from).to_vec(),
    ]
    .concat());
    assert!(
        resume.status.success(),
        "{}",
        String::from_utf8_lossy(&resume.stderr)
    );
    assert!(String::from_utf8_lossy(&resume.stderr).contains("had the one-dog layout"));
    let resumed = std::fs::read_to_string(&old).unwrap();
    assert!(
        resumed.starts_with(&one_text),
        "the old rows, brought up to date, first"
    );
    assert_eq!(sorted_rows(&resumed), sorted_rows(&team_text));
    // Bad values: exit 2, one line naming the setting, nothing written.
    for (flag, value, needle) in [
        (
            "--dogs",
            "0",
            "invalid dogs = \"0\": must be whole numbers in 1..=8",
        ),
        ("--dogs", "9", "invalid dogs = \"9\""),
        ("--dogs", "1,x", "invalid dogs = \"1,x\""),
        ("--dogs", "", "the M list must not be empty"),
        ("--dogs", "2,2", "M = 2 is listed twice"),
        ("--fat-dogs", "none", "invalid fat_dogs = none"),
        ("--fat-dogs", "shared,shared", "listed twice"),
        ("--flight-combine", "max", "invalid flight_combine = max"),
    ] {
        let out = dir.path("bad.csv");
        let args = [
            vec!["sweep".to_string()],
            small(&[flag, value]),
            ["--quiet", "--out", &out].map(String::from).to_vec(),
        ]
        .concat();
        let done = run(&args);
        assert_eq!(done.status.code(), Some(2), "{flag} {value}");
        assert_clean_error(&done, needle);
        assert!(!std::path::Path::new(&out).exists(), "{flag} {value}");
    }
}
