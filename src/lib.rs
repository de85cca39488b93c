//! # sheepdog
//!
//! A faithful, deterministic reproduction of *Route Design in Sheepdog System — Traveling Salesman Problem
//! Formulation and Evolutionary Computation Solution* (Imahayashi, Tsunoda, Ogura).
//!
//! * [`params`]: the parameters, `Default` = Table 1, and the model readings ([`params::ModelOptions`]).
//! * [`sim`]: the Boids flock (eqs. 1–7), the FAT dog (eqs. 10–16), placement and settling (eq. 20), the world.
//! * [`guidance`]: the strategies — FAT, and the proposed route-based gathering (section 3.2).
//! * [`route`]: the path-TSP of section 3.1 — W(π), steppable RLS (Exchange, Jump, Reverse), Held–Karp, 2-opt.
//! * [`rng`]: seeds and independent named random streams (PCG-64).
//!
//! The core is pure Rust and compiles natively and for `wasm32-unknown-unknown`; the browser bindings live in
//! the `wasm` module (wasm32 only) and the command line in `src/bin/sheepdog`.

pub mod error;
#[cfg(not(target_arch = "wasm32"))]
pub mod experiment;
pub mod guidance;
pub mod params;
pub mod rng;
pub mod route;
pub mod sim;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Result};
pub use params::{ModelOptions, ModelPreset, Params};
pub use sim::{Flock, Outcome, RunSummary, World};
