//! Pinned native results shared by `tests/web/` (in the browser) and `tests/wasm_parity.rs` (natively): the
//! same constants asserted on both targets, so a divergence between native and wasm fails one of the two.
//! Produced by `sheepdog simulate --n 20 --rho 0.0012 --seed 7 --json` (with `--method proposed --operator X`).

/// The seed of every pinned run (`tests/web/` passes it as the string "7").
#[allow(dead_code)]
pub const SEED: u64 = 7;

/// One pinned run: N = 20, ρ = 0.0012, seed 7, the rest Table 1.
pub struct Pinned {
    /// `fat`, or the proposed method's RLS operator.
    pub operator: Option<&'static str>,
    pub success: bool,
    pub steps: u32,
    /// J, compared bit for bit.
    pub distance: f64,
    /// W of the planned route, bit for bit (proposed only).
    pub route_cost: Option<f64>,
}

/// The pinned runs.
pub const PINNED: [Pinned; 3] = [
    Pinned {
        operator: Some("reverse"),
        success: true,
        steps: 534,
        distance: 1886.063176405976,
        route_cost: Some(473.27359483722626),
    },
    Pinned {
        operator: Some("jump"),
        success: true,
        steps: 396,
        distance: 1491.9020530693404,
        route_cost: Some(486.34285213441365),
    },
    Pinned {
        operator: None,
        success: false,
        steps: 10000,
        distance: 81280.87781758231,
        route_cost: None,
    },
];

/// The `config_hash` of each model reading's sweep under the paper's protocol (`Config { model, ..default }`):
/// what the committed `www/figures/<model>/runs.csv` rows carry. FNV-1a 64 of the settings' JSON (see
/// `src/experiment/record.rs`); asserted natively (`tests/experiment.rs`) and in the browser (`tests/web/`),
/// so an accidental change of the hashed settings, or a target that serialises them differently, fails.
#[allow(dead_code)]
pub const CONFIG_HASHES: [(&str, u64); 4] = [
    ("paper", 0x113d_2d28_14f2_1cde),
    ("raw", 0xc0d7_6c42_590b_6876),
    ("capped", 0x48f6_9a8e_414f_ce8f),
    ("raw-capped", 0x5131_2df1_0fa3_ba06),
];

/// A tiny sweep written as a runs CSV, natively and in the browser: its bytes' FNV-1a 64 digest is pinned, so
/// the browser writes exactly the CSV `sheepdog sweep --n 10 --rho 0.001 --methods fat,reverse --trials 2
/// --max-steps 200 --iterations 100` writes (producer columns included). Re-pinned when the runs CSV gained the
/// team's columns (issue 25: `dogs`, `flight_combine`, `fat_dogs`, `max_distance`); the same CSV without them
/// still has the digest of before, [`TINY_SWEEP_ONE_DOG_LAYOUT_DIGEST`] (checked in `tests/wasm_parity.rs`).
#[allow(dead_code)]
pub const TINY_SWEEP_CSV_DIGEST: u64 = 0x34a1_38ec_e833_7eb2;

/// The digest of the tiny sweep's CSV in the one-dog layout (without the team's columns): the digest pinned
/// before they existed, so no run of the tiny sweep changed.
#[allow(dead_code)]
pub const TINY_SWEEP_ONE_DOG_LAYOUT_DIGEST: u64 = 0x654e_2c58_ffd4_264f;

/// The runs CSV of the tiny sweep of [`TINY_SWEEP_CSV_DIGEST`], written through the library as a page would
/// (the jobs in grid order, `run_job`, `to_csv_string`).
#[allow(dead_code)]
pub fn tiny_sweep_csv() -> String {
    use sheepdog::experiment::grid::{Config, Shard, Sweep};
    use sheepdog::experiment::{record, run_job};
    let config = Config {
        max_steps: 200,
        iterations: 100,
        ..Config::default()
    };
    let sweep =
        Sweep::with_method_names(config, vec![10], vec![0.001], &["fat", "reverse"], 2).unwrap();
    let rows: Vec<_> = sweep
        .jobs(Shard::WHOLE)
        .iter()
        .map(|j| run_job(&config, j).unwrap())
        .collect();
    record::to_csv_string(&rows)
}

/// The model reading of `name` under the paper's protocol.
#[allow(dead_code)]
pub fn paper_config(model: &str) -> sheepdog::experiment::grid::Config {
    sheepdog::experiment::grid::Config {
        model: model.parse().unwrap(),
        ..Default::default()
    }
}

/// One pinned run of the re-planning method: N = 20, ρ = 0.0012, seed 7, RLS Reverse with 10 000 iterations, the
/// default triggers (every 100 steps, drift 20, from the provisional destination), the rest Table 1.
/// Produced by `sheepdog simulate --method replan --n 20 --rho 0.0012 --seed 7 --json [--dog-start random]`.
pub struct PinnedReplan {
    /// Whether the dog starts at Table 1's x_d[0] (false) or at its random start (true).
    pub random_start: bool,
    /// x_d[0], bit for bit.
    pub dog_start: [f64; 2],
    pub success: bool,
    pub steps: u32,
    /// J, bit for bit.
    pub distance: f64,
    /// W of the route planned at k = 0, bit for bit.
    pub route_cost: f64,
    /// The step of each re-plan (checked natively and through the bindings, `tests/web/`).
    #[allow(dead_code)]
    pub replan_steps: &'static [u32],
}

/// The pinned re-planning runs, with the fixed and with the random dog start.
#[allow(dead_code)]
pub const PINNED_REPLAN: [PinnedReplan; 2] = [
    PinnedReplan {
        random_start: false,
        dog_start: [-30.0, 50.0],
        success: true,
        steps: 442,
        distance: 1553.3150265550541,
        route_cost: 473.27359483722626,
        replan_steps: &[
            37, 70, 109, 146, 180, 195, 206, 220, 234, 248, 262, 276, 290,
        ],
    },
    PinnedReplan {
        random_start: true,
        dog_start: [-2.8016072571630497, 35.40561606935541],
        success: true,
        steps: 534,
        distance: 2170.4170659761357,
        route_cost: 482.10367778226777,
        replan_steps: &[37, 67, 105, 141, 180, 219, 258, 295, 328],
    },
];

/// One pinned run of Strömbom's dog (issue 26): Table 1 (N = 20, ρ = 0.0012, the literal reading), seed 7, its
/// default parameters. Produced by `sheepdog simulate --method strombom --seed 7 --json`: censored at T, so
/// every one of its 10 000 steps is checked.
#[allow(dead_code)]
pub const PINNED_STROMBOM: Pinned = Pinned {
    operator: None,
    success: false,
    steps: 10_000,
    distance: 50_883.399_999_994_21,
    route_cost: None,
};
