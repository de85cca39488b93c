//! The flock and the dog: the physics of section 2 — pure, deterministic, no I/O, no strategy.
//!
//! * [`flock`]: the flock state ([`Flock`]), the sheep law (eqs. 1–7) with its conventions for degenerate
//!   cases, and its stepping ([`FlockDynamics`]).
//! * [`grid`]: the neighbour search of eq. 1 (uniform hashed grid, bit-identical to all-pairs).
//! * [`dog`]: the dog's control law (eqs. 10–14) as a function of (target, nearest, push point).
//! * [`placement`]: the initial flock on the disk of eq. 27 and the 50 settling steps; the dog's start.
//! * [`terms`]: the terms of one step as the step computes them (eqs. 3–7 and 11–14, 26), in flat buffers for
//!   the page's force overlay and inspector and for `sheepdog step --terms`.
//!
//! Which sheep the dog targets is not physics: that is [`crate::guidance`]. A whole run (state, step,
//! metrics) is [`crate::world`].

pub mod dog;
pub mod flock;
pub mod grid;
pub mod placement;
pub mod terms;

pub use flock::{Flock, FlockDynamics};
pub use placement::{dog_start, place};
