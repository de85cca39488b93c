//! Pinned native results shared by `tests/web.rs` (in the browser) and `tests/wasm_parity.rs` (natively): the
//! same constants asserted on both targets, so a divergence between native and wasm fails one of the two.
//! Produced by `sheepdog simulate --n 20 --rho 0.0012 --seed 7 --json` (with `--method proposed --operator X`).

/// The seed of every pinned run (`tests/web.rs` passes it as the string "7").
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
