//! The flock and the dog: the model of section 2 — pure, deterministic, no I/O.
//!
//! * [`flock`]: the sheep law (eqs. 1–7) and its conventions for degenerate cases.
//! * [`grid`]: the neighbour search (uniform hashed grid, bit-identical to all-pairs).
//! * [`dog`]: the FAT control law (eqs. 10–16) as a function of (target, nearest, push point).
//! * [`placement`]: the initial flock (eq. 20) and the 50 settling steps.
//! * [`world`]: the state, the fixed step, success (eq. 8), k_end, J (eq. 9) and censoring at T.

pub mod dog;
pub mod flock;
pub mod grid;
pub mod placement;
pub mod world;

pub use placement::{place, Flock, FlockDynamics};
pub use world::{Outcome, RunSummary, World};
