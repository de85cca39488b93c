//! Teaching views: the terms of the next step (the page's force overlay and inspector) and the route search one
//! RLS move at a time (phase 1's move display).
//!
//! Nothing here computes a force or a cost: [`Terms`] wraps the core's [`StepTerms`] (every term of eqs. 3–7
//! and 11–14 or 26, unweighted and weighted, |S_i|, v_i, v_d, the dog's command and the proposed method's join
//! test, all computed by the functions the step itself calls) and [`RouteDesign::step_one`] runs the core's
//! [`crate::world::RouteDesign::step_one`] and keeps the candidate move it reports. As elsewhere in these
//! bindings, JS reads everything per frame through one snapshot (`Float64Array`, indexed by [`TermsSlot`] or
//! [`MoveSlot`]) and typed-array views whose pointers the snapshot holds.
//!
//! # The terms of a frame
//! [`Terms::compute`] looks at a [`Simulation`] at step k and fills the terms of the step it takes **next**
//! (k → k + 1), i.e. exactly what `sheepdog step --terms` prints for that state (README, "`step`"):
//!
//! | view (snapshot slot) | type | length | element |
//! |---|---|---|---|
//! | [`TermsSlot::UnweightedPtr`] | `Float64Array` | [`TermsLayout::SheepStride`] × N | v_i,t+1 ([`SheepTerms::unweighted`](crate::sim::terms::SheepTerms::unweighted)) |
//! | [`TermsSlot::WeightedPtr`] | `Float64Array` | [`TermsLayout::SheepStride`] × N | K_s,t+1 v_i,t+1, laid out alike |
//! | [`TermsSlot::VelocitiesPtr`] | `Float64Array` | 2N | v_i\[k\] (eq. 3, after the step cap of the `capped` readings) |
//! | [`TermsSlot::NeighbourCountsPtr`] | `Uint32Array` | N | \|S_i\[k\]\| (eq. 1) |
//! | [`TermsSlot::DogPtr`] | `Float64Array` | [`TermsLayout::DogLen`] | the dog's terms ([`DogTerms`]) |
//! | [`TermsSlot::NeighbourListPtr`] | `Uint32Array` | [`TermsSlot::NeighbourListLen`] | S_i of the sheep asked for, increasing |
//!
//! The layout inside the term views is the core's ([`crate::sim::terms`], "Buffer layout"); [`TermsLayout`]
//! exports its offsets and strides (JS: `weighted[TermsLayout.SheepStride * i + 2 * t]`,
//! `dog[TermsLayout.DogVelocity]`), checked against the core's constants when this file compiles.
//!
//! Sheep are 0-based here, as everywhere in the bindings; the page shows sheep i + 1.
//!
//! # One RLS move
//! [`RouteDesign::step_one`] runs one iteration of the search. For RLS the [`MoveSlot`] snapshot then holds the
//! candidate: the operator, the positions i and j (0-based), the sheep there, ΔW = W(π′) − W(π) (the value the
//! accept test compared with 0) and whether it was kept, with two orders to draw it from: π before the move
//! ([`MoveSlot::BeforePtr`]) and π′, the order the move tried ([`MoveSlot::TriedPtr`]: π with
//! [`Candidate::mv`](crate::route::Candidate::mv) applied; the current order if it was kept). Any batch step
//! ([`RouteDesign::step`], [`RouteDesign::finish`]) clears the record ([`MoveSlot::Drawn`] = 0). Stepping one
//! move at a time is the same search as batch stepping, bit for bit (the core's guarantee).

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::convert::{f64s, parse_params, to_js, FieldError};
use super::{Phase, RouteDesign, Simulation, StrombomMode};
use crate::choice::Choice;
use crate::error::Error;
use crate::guidance;
use crate::params::MAX_DOGS;
use crate::route::{self, SearchStep};
use crate::sim::dog::DogGains;
use crate::sim::flock::SheepLaw;
use crate::sim::terms::{self, DogTerms};
use crate::world::StepTerms;

/// The four terms of the sheep law (eq. 3), valued by the core's [`Choice::index`]: the `t` of the sheep term
/// views (JS: `SheepTerm.Flight`).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SheepTerm {
    /// v_i,1, separation (eq. 4).
    Separation = 0,
    /// v_i,2, alignment (eq. 5).
    Alignment = 1,
    /// v_i,3, cohesion (eq. 6).
    Cohesion = 2,
    /// v_i,4, flight from the dog (eq. 7).
    Flight = 3,
}

impl From<terms::SheepTerm> for SheepTerm {
    fn from(t: terms::SheepTerm) -> Self {
        match t {
            terms::SheepTerm::Separation => SheepTerm::Separation,
            terms::SheepTerm::Alignment => SheepTerm::Alignment,
            terms::SheepTerm::Cohesion => SheepTerm::Cohesion,
            terms::SheepTerm::Flight => SheepTerm::Flight,
        }
    }
}

/// The three terms of the dog's law (eq. 11), valued by the core's [`Choice::index`] (JS: `DogTerm.Push`).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DogTerm {
    /// v_d1, attraction to the target (eq. 12).
    Attraction = 0,
    /// v_d2, repulsion from the nearest sheep (eq. 13).
    Repulsion = 1,
    /// v_d3, push away from the goal (eq. 14) or from x_πν in the gather phase (eq. 26).
    Push = 2,
}

impl From<terms::DogTerm> for DogTerm {
    fn from(t: terms::DogTerm) -> Self {
        match t {
            terms::DogTerm::Attraction => DogTerm::Attraction,
            terms::DogTerm::Repulsion => DogTerm::Repulsion,
            terms::DogTerm::Push => DogTerm::Push,
        }
    }
}

/// The proposed method's join tests, valued by the core's [`Choice::index`] (JS: `JoinKind.Gather`).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JoinKind {
    /// ν = 1: the capture test ‖x_π1 − x_d‖ ≤ r_d (eq. 19).
    Capture = 0,
    /// ν ≥ 2: the gather test max over I of ‖x_i − x_πν‖ ≤ g_r (eq. 21).
    Gather = 1,
}

impl From<guidance::JoinKind> for JoinKind {
    fn from(k: guidance::JoinKind) -> Self {
        match k {
            guidance::JoinKind::Capture => JoinKind::Capture,
            guidance::JoinKind::Gather => JoinKind::Gather,
        }
    }
}

/// The RLS mutation operators, valued by the core's [`Choice::index`] (JS: `Operator.Reverse`).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operator {
    /// Swap the sheep at positions i and j.
    Exchange = 0,
    /// Move the sheep at position i so that it ends at position j.
    Jump = 1,
    /// Reverse the stretch of positions min(i, j)..=max(i, j).
    Reverse = 2,
}

impl From<route::Operator> for Operator {
    fn from(o: route::Operator) -> Self {
        match o {
            route::Operator::Exchange => Operator::Exchange,
            route::Operator::Jump => Operator::Jump,
            route::Operator::Reverse => Operator::Reverse,
        }
    }
}

/// The offsets and strides, in `f64`, of the term views: the core's [`SheepTerms::F64_PER_SHEEP`] and
/// [`DogTerms`]'s `*_AT` constants, exported (JS: `TermsLayout.DogWeighted`). An x, y pair is two `f64`, x first.
///
/// [`SheepTerms::F64_PER_SHEEP`]: crate::sim::terms::SheepTerms::F64_PER_SHEEP
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TermsLayout {
    /// The `f64` per sheep in the unweighted and weighted sheep views: sheep i's term t (a [`SheepTerm`]) at
    /// `SheepStride * i + 2 * t` (x) and `+ 1` (y).
    SheepStride = 8,
    /// Where the dog's unweighted terms v_d1 … v_d3 start in its view: term t (a [`DogTerm`]) at
    /// `DogUnweighted + 2 * t` (x) and `+ 1` (y).
    DogUnweighted = 0,
    /// Where the dog's weighted terms K_d1 v_d1 … K_d3 v_d3 start, laid out alike.
    DogWeighted = 6,
    /// Where v_d (eq. 11) lies: x, then y.
    DogVelocity = 12,
    /// The length of the dog's view.
    DogLen = 14,
}

// The exported layout is the core's: a change there that is not made here fails to compile.
const _: () = {
    assert!(TermsLayout::SheepStride as usize == crate::sim::terms::SheepTerms::F64_PER_SHEEP);
    assert!(TermsLayout::DogUnweighted as usize == DogTerms::UNWEIGHTED_AT);
    assert!(TermsLayout::DogWeighted as usize == DogTerms::WEIGHTED_AT);
    assert!(TermsLayout::DogVelocity as usize == DogTerms::VELOCITY_AT);
    assert!(TermsLayout::DogLen as usize == DogTerms::F64_LEN);
};

/// The slots of [`Terms::snapshot_ptr`]'s `Float64Array` (JS: `snap[TermsSlot.Target]`). "None" is −1.
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TermsSlot {
    /// The step k whose state the terms were computed from; −1 before the first [`Terms::compute`].
    K = 0,
    /// The phase step k runs in (a [`Phase`] value), after its join test.
    Phase = 1,
    /// ν in step k (1-based; N + 1 once every sheep joined); 0 under FAT.
    Nu = 2,
    /// π_ν, the sheep whose position is the push point in the gather phase (0-based), else −1.
    Destination = 3,
    /// The dog's target in step k: t\[k\] (eq. 15) or t̃\[k\] (eq. 24), 0-based.
    Target = 4,
    /// The sheep the dog is repelled from: n\[k\] (eq. 16) or ñ\[k\] (eq. 25), 0-based.
    Nearest = 5,
    /// The push point of v_d3, x: x_g (eq. 14) or x_πν (eq. 26).
    PushX = 6,
    /// The push point, y.
    PushY = 7,
    /// The equation of v_d3 in step k: 14, or 26 in the gather phase.
    PushEquation = 8,
    /// The join test of step k: a [`JoinKind`] value, or −1 (FAT, or every sheep joined).
    JoinKind = 9,
    /// π_ν, the sheep that joins I if the test passes (0-based), or −1.
    JoinCandidate = 10,
    /// The sheep whose distance is tested: π_1 (capture), or the sheep of I farthest from x_πν (gather); −1.
    JoinFarthest = 11,
    /// ‖x_π1 − x_d‖ (capture) or max over I of ‖x_i − x_πν‖ (gather); NaN without a test.
    JoinDistance = 12,
    /// The radius it is tested against: r_d (capture) or g_r (gather); NaN without a test.
    JoinRadius = 13,
    /// 1 if the test passes (π_ν joins I in step k), 0 if not, −1 without a test.
    JoinPassed = 14,
    /// N.
    SheepLen = 15,
    /// The unweighted sheep terms (`Float64Array`, [`TermsLayout::SheepStride`] × N values).
    UnweightedPtr = 16,
    /// The weighted sheep terms (`Float64Array`, [`TermsLayout::SheepStride`] × N values).
    WeightedPtr = 17,
    /// v_i\[k\] (`Float64Array`, 2N values).
    VelocitiesPtr = 18,
    /// |S_i\[k\]| (`Uint32Array`, N values).
    NeighbourCountsPtr = 19,
    /// The dog's terms (`Float64Array`, [`TermsLayout::DogLen`] values, laid out by [`TermsLayout`]).
    DogPtr = 20,
    /// The sheep whose neighbours [`TermsSlot::NeighbourListPtr`] holds (0-based), or −1.
    NeighbourOf = 21,
    /// S_i of that sheep (`Uint32Array` of 0-based indices, increasing).
    NeighbourListPtr = 22,
    /// |S_i| of that sheep: the list's length.
    NeighbourListLen = 23,
    /// Strömbom's mode in step k: a [`StrombomMode`] value, or −1 (another method). Its target point is
    /// [`TermsSlot::PushX`]/[`TermsSlot::PushY`], the sheep farthest from Γ [`TermsSlot::Target`].
    StrombomMode = 24,
    /// f(N) = r_a·N^(2/3), Strömbom's cohesion radius; NaN for another method.
    CohesionRadius = 25,
    /// 1 if Strömbom's dog is within its stop distance of a sheep (and so does not move), 0 if not, −1 for
    /// another method.
    Stopped = 26,
    /// M, the number of dogs whose terms [`TermsSlot::DogsPtr`] holds (0 before the first [`Terms::compute`]).
    Dogs = 27,
    /// Every dog's terms (`Float64Array` of [`TermsLayout::DogLen`] × M values): dog j (0-based) at
    /// `TermsLayout.DogLen * j`, each laid out as [`TermsSlot::DogPtr`]'s (dog 1's is that view).
    DogsPtr = 28,
    /// Every dog's command in step k (`Float64Array` of [`CommandLayout::Stride`] × M values, [`CommandLayout`]).
    CommandsPtr = 29,
}

/// The fields of one dog's command in the [`TermsSlot::CommandsPtr`] view (JS:
/// `commands[CommandLayout.Stride * j + CommandLayout.Target]`), dogs 0-based.
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandLayout {
    /// The dog's target t_j\[k\] (0-based sheep).
    Target = 0,
    /// The sheep the dog is repelled from, n_j\[k\] (0-based).
    Nearest = 1,
    /// The push point, x.
    PushX = 2,
    /// The push point, y.
    PushY = 3,
    /// The phase this dog's step runs in (a [`Phase`] value): its own under the proposed method for several
    /// dogs, −1 for a dog that rests; FAT's otherwise (dog 1's is [`TermsSlot::Phase`]).
    Phase = 4,
    /// This dog's ν (1-based; its route's length + 1 once every sheep of it joined); 0 under FAT or resting.
    Nu = 5,
    /// The equation of this dog's v_d3: 14, or 26 in the gather phase.
    PushEquation = 6,
    /// 1 if the dog rests in this step (the proposed method for several dogs: its sheep are home), else 0.
    Resting = 7,
    /// This dog's join test: a [`JoinKind`] value, or −1 (FAT, resting, or every sheep of its route joined).
    JoinKind = 8,
    /// The sheep whose distance the join test measures (0-based), or −1.
    JoinFarthest = 9,
    /// The distance the join test compares (NaN without a test).
    JoinDistance = 10,
    /// The radius it is compared with (NaN without a test).
    JoinRadius = 11,
    /// 1 if the test passes, 0 if not, −1 without a test.
    JoinPassed = 12,
    /// The `f64` per dog.
    Stride = 13,
}

/// [`CommandLayout::Stride`] as a `usize`.
const COMMAND_STRIDE: usize = CommandLayout::Stride as usize;

impl TermsSlot {
    /// Every slot, in snapshot order.
    pub const ALL: [TermsSlot; 30] = [
        TermsSlot::K,
        TermsSlot::Phase,
        TermsSlot::Nu,
        TermsSlot::Destination,
        TermsSlot::Target,
        TermsSlot::Nearest,
        TermsSlot::PushX,
        TermsSlot::PushY,
        TermsSlot::PushEquation,
        TermsSlot::JoinKind,
        TermsSlot::JoinCandidate,
        TermsSlot::JoinFarthest,
        TermsSlot::JoinDistance,
        TermsSlot::JoinRadius,
        TermsSlot::JoinPassed,
        TermsSlot::SheepLen,
        TermsSlot::UnweightedPtr,
        TermsSlot::WeightedPtr,
        TermsSlot::VelocitiesPtr,
        TermsSlot::NeighbourCountsPtr,
        TermsSlot::DogPtr,
        TermsSlot::NeighbourOf,
        TermsSlot::NeighbourListPtr,
        TermsSlot::NeighbourListLen,
        TermsSlot::StrombomMode,
        TermsSlot::CohesionRadius,
        TermsSlot::Stopped,
        TermsSlot::Dogs,
        TermsSlot::DogsPtr,
        TermsSlot::CommandsPtr,
    ];
}

/// The terms of the next step of a [`Simulation`], for the force overlay and the inspector; wraps one core
/// [`StepTerms`] (reused buffers: nothing allocates once warm at a given N).
#[wasm_bindgen]
pub struct Terms {
    inner: StepTerms,
    neighbour_of: Option<usize>,
    snapshot: [f64; TermsSlot::ALL.len()],
    /// Every dog's command ([`CommandLayout`]; boxed: its pointer, kept in the snapshot, must not move when the
    /// object does).
    commands: Box<[f64; COMMAND_STRIDE * MAX_DOGS]>,
}

impl Default for Terms {
    fn default() -> Self {
        Self::new()
    }
}

impl Terms {
    fn refresh(&mut self) {
        let t = &self.inner;
        for (j, (row, c)) in self
            .commands
            .chunks_exact_mut(COMMAND_STRIDE)
            .zip(t.commands())
            .enumerate()
        {
            // Each dog's own decision with the proposed method for several dogs (None: it rests); else the one
            // decision of the step (FAT's phase for every FAT dog; the one dog's).
            let resting = t.resting().get(j).copied().unwrap_or(false);
            let decision = if t.decisions().is_empty() {
                t.decision().copied()
            } else {
                t.decisions()[j]
            };
            let join = decision.and_then(|d| d.join);
            let gather = decision.is_some_and(|d| d.phase == guidance::Phase::Gather);
            let values = [
                (CommandLayout::Target, c.target as f64),
                (CommandLayout::Nearest, c.nearest as f64),
                (CommandLayout::PushX, c.push_point.x),
                (CommandLayout::PushY, c.push_point.y),
                (
                    CommandLayout::Phase,
                    decision.map_or(-1.0, |d| f64::from(Phase::from(d.phase) as u8)),
                ),
                (
                    CommandLayout::Nu,
                    decision.and_then(|d| d.nu).unwrap_or(0) as f64,
                ),
                (
                    CommandLayout::PushEquation,
                    f64::from(terms::DogTerm::Push.equation(gather)),
                ),
                (CommandLayout::Resting, f64::from(u8::from(resting))),
                (
                    CommandLayout::JoinKind,
                    join.map_or(-1.0, |j| f64::from(JoinKind::from(j.kind) as u8)),
                ),
                (
                    CommandLayout::JoinFarthest,
                    join.map_or(-1.0, |j| j.farthest as f64),
                ),
                (
                    CommandLayout::JoinDistance,
                    join.map_or(f64::NAN, |j| j.distance),
                ),
                (
                    CommandLayout::JoinRadius,
                    join.map_or(f64::NAN, |j| j.radius),
                ),
                (
                    CommandLayout::JoinPassed,
                    join.map_or(-1.0, |j| f64::from(u8::from(j.passed))),
                ),
            ];
            for (field, v) in values {
                row[field as usize] = v;
            }
        }
        for slot in TermsSlot::ALL {
            self.snapshot[slot as usize] = self.value(slot);
        }
    }

    fn value(&self, slot: TermsSlot) -> f64 {
        let t = &self.inner;
        let decision = t.decision();
        let join = t.join_test();
        let index = |i: Option<usize>| i.map_or(-1.0, |i| i as f64);
        let sheep = t.sheep();
        match slot {
            TermsSlot::K => t.k().map_or(-1.0, f64::from),
            TermsSlot::Phase => decision.map_or(-1.0, |d| f64::from(Phase::from(d.phase) as u8)),
            TermsSlot::Nu => decision.and_then(|d| d.nu).unwrap_or(0) as f64,
            TermsSlot::Destination => index(decision.and_then(|d| d.destination)),
            TermsSlot::Target => index(decision.map(|d| d.command.target)),
            TermsSlot::Nearest => index(decision.map(|d| d.command.nearest)),
            TermsSlot::PushX => decision.map_or(f64::NAN, |d| d.command.push_point.x),
            TermsSlot::PushY => decision.map_or(f64::NAN, |d| d.command.push_point.y),
            TermsSlot::PushEquation => f64::from(t.dog_equation(terms::DogTerm::Push)),
            TermsSlot::JoinKind => join.map_or(-1.0, |j| f64::from(JoinKind::from(j.kind) as u8)),
            TermsSlot::JoinCandidate => index(join.map(|j| j.candidate)),
            TermsSlot::JoinFarthest => index(join.map(|j| j.farthest)),
            TermsSlot::JoinDistance => join.map_or(f64::NAN, |j| j.distance),
            TermsSlot::JoinRadius => join.map_or(f64::NAN, |j| j.radius),
            TermsSlot::JoinPassed => join.map_or(-1.0, |j| f64::from(u8::from(j.passed))),
            TermsSlot::SheepLen => sheep.len() as f64,
            TermsSlot::UnweightedPtr => f64s(sheep.unweighted()) as usize as f64,
            TermsSlot::WeightedPtr => f64s(sheep.weighted()) as usize as f64,
            TermsSlot::VelocitiesPtr => f64s(sheep.velocities()) as usize as f64,
            TermsSlot::NeighbourCountsPtr => sheep.neighbour_counts().as_ptr() as usize as f64,
            TermsSlot::DogPtr => std::ptr::from_ref::<DogTerms>(t.dog()) as usize as f64,
            TermsSlot::NeighbourOf => index(self.neighbour_of),
            TermsSlot::NeighbourListPtr => t.neighbour_list().as_ptr() as usize as f64,
            TermsSlot::NeighbourListLen => {
                self.neighbour_of.map_or(0, |_| t.neighbour_list().len()) as f64
            }
            TermsSlot::StrombomMode => t
                .strombom()
                .map_or(-1.0, |d| f64::from(StrombomMode::from(d.mode) as u8)),
            TermsSlot::CohesionRadius => t.strombom().map_or(f64::NAN, |d| d.cohesion_radius),
            TermsSlot::Stopped => t
                .strombom()
                .map_or(-1.0, |d| f64::from(u8::from(d.stopped))),
            TermsSlot::Dogs => t.dogs().len() as f64,
            TermsSlot::DogsPtr => t.dogs().as_ptr() as usize as f64,
            TermsSlot::CommandsPtr => self.commands.as_ptr() as usize as f64,
        }
    }
}

#[wasm_bindgen]
impl Terms {
    /// Empty buffers; nothing computed yet ([`TermsSlot::K`] is −1).
    #[wasm_bindgen(constructor)]
    #[must_use]
    pub fn new() -> Terms {
        let mut terms = Terms {
            inner: StepTerms::new(),
            neighbour_of: None,
            snapshot: [0.0; TermsSlot::ALL.len()],
            commands: Box::new([0.0; COMMAND_STRIDE * MAX_DOGS]),
        };
        terms.refresh();
        terms
    }

    /// Computes the terms of the step `sim` takes next, from its state at k (one neighbour search, as a step),
    /// and, if `neighbours_of` is a sheep (0-based), that sheep's neighbour list S_i in the same state
    /// (`undefined`: no list).
    ///
    /// # Errors
    /// If `neighbours_of` is not a sheep of `sim` (field `sheep`); the terms are computed all the same, without a
    /// list.
    pub fn compute(
        &mut self,
        sim: &Simulation,
        neighbours_of: Option<u32>,
    ) -> Result<(), FieldError> {
        let world = sim.core();
        self.inner.compute(world);
        let listed = neighbours_of
            .map(|i| {
                let i = i as usize;
                self.inner.neighbours_of(world, i).map(|_| i)
            })
            .transpose();
        self.neighbour_of = listed.as_ref().ok().copied().flatten();
        self.refresh();
        listed.map(|_| ()).map_err(FieldError::from)
    }

    /// The snapshot of [`TermsSlot`] values (`Float64Array` of [`Terms::snapshot_len`] values), as of the last
    /// [`Terms::compute`].
    pub fn snapshot_ptr(&self) -> *const f64 {
        self.snapshot.as_ptr()
    }

    /// The number of snapshot slots.
    pub fn snapshot_len(&self) -> usize {
        self.snapshot.len()
    }
}

/// The slots of [`RouteDesign::move_snapshot_ptr`]'s `Float64Array` (JS: `m[MoveSlot.Delta]`): the last RLS
/// candidate move.
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MoveSlot {
    /// 1 if the last call was a [`RouteDesign::step_one`] that drew a move (RLS with at least two sheep), else 0.
    Drawn = 0,
    /// The operator (an [`Operator`] value).
    Operator = 1,
    /// The first drawn position i (0-based): the element Jump moves; one end of the swap or of the stretch.
    I = 2,
    /// The second drawn position j (0-based, ≠ i): where Jump's element ends; the other end.
    J = 3,
    /// The sheep at position i before the move (0-based).
    SheepI = 4,
    /// The sheep at position j before the move (0-based).
    SheepJ = 5,
    /// ΔW = W(π′) − W(π), the value the accept test compared with 0.
    Delta = 6,
    /// 1 if the move was kept (ΔW ≤ 0), else 0.
    Kept = 7,
    /// The iteration this move was (1-based: the iteration counter after it).
    Iteration = 8,
    /// The moves kept so far, this one included.
    Accepted = 9,
    /// π before the move (`Uint32Array` of [`MoveSlot::OrderLen`] sheep indices).
    BeforePtr = 10,
    /// π′, the order the move tried (`Uint32Array`, same length): the current order if kept.
    TriedPtr = 11,
    /// N.
    OrderLen = 12,
}

impl MoveSlot {
    /// Every slot, in snapshot order.
    pub const ALL: [MoveSlot; 13] = [
        MoveSlot::Drawn,
        MoveSlot::Operator,
        MoveSlot::I,
        MoveSlot::J,
        MoveSlot::SheepI,
        MoveSlot::SheepJ,
        MoveSlot::Delta,
        MoveSlot::Kept,
        MoveSlot::Iteration,
        MoveSlot::Accepted,
        MoveSlot::BeforePtr,
        MoveSlot::TriedPtr,
        MoveSlot::OrderLen,
    ];
}

/// The last candidate move of a [`RouteDesign`] and the two orders to draw it from.
#[derive(Debug, Clone)]
pub(super) struct MoveRecord {
    snapshot: [f64; MoveSlot::ALL.len()],
    before: Vec<usize>,
    tried: Vec<usize>,
}

impl Default for MoveRecord {
    fn default() -> Self {
        let mut record = Self {
            snapshot: [0.0; MoveSlot::ALL.len()],
            before: Vec::new(),
            tried: Vec::new(),
        };
        record.clear();
        record
    }
}

impl MoveRecord {
    /// No move to show (after a batch step).
    pub(super) fn clear(&mut self) {
        self.snapshot = [-1.0; MoveSlot::ALL.len()];
        self.snapshot[MoveSlot::Drawn as usize] = 0.0;
        self.snapshot[MoveSlot::Delta as usize] = f64::NAN;
        self.set_pointers();
    }

    fn set_pointers(&mut self) {
        let s = &mut self.snapshot;
        s[MoveSlot::BeforePtr as usize] = self.before.as_ptr() as usize as f64;
        s[MoveSlot::TriedPtr as usize] = self.tried.as_ptr() as usize as f64;
        s[MoveSlot::OrderLen as usize] = self.before.len() as f64;
    }

    /// Keeps the order `before` the next step runs on.
    fn begin(&mut self, before: &[usize]) {
        self.before.clear();
        self.before.extend_from_slice(before);
    }

    /// Records `step`, which ran on the order kept by [`MoveRecord::begin`].
    fn record(&mut self, step: Option<SearchStep>) {
        self.clear();
        let Some(SearchStep {
            progress,
            candidate: Some(c),
        }) = step
        else {
            return;
        };
        self.tried.clear();
        self.tried.extend_from_slice(&self.before);
        c.mv().apply(&mut self.tried);
        let s = &mut self.snapshot;
        let values = [
            (MoveSlot::Drawn, 1.0),
            (
                MoveSlot::Operator,
                f64::from(Operator::from(c.operator) as u8),
            ),
            (MoveSlot::I, c.i as f64),
            (MoveSlot::J, c.j as f64),
            (MoveSlot::SheepI, c.sheep_i as f64),
            (MoveSlot::SheepJ, c.sheep_j as f64),
            (MoveSlot::Delta, c.delta),
            (MoveSlot::Kept, f64::from(u8::from(c.kept))),
            (MoveSlot::Iteration, progress.iteration as f64),
            (MoveSlot::Accepted, progress.accepted as f64),
        ];
        for (slot, v) in values {
            s[slot as usize] = v;
        }
        self.set_pointers();
    }
}

#[wasm_bindgen]
impl RouteDesign {
    /// Runs one iteration of the search (RLS: one candidate move, recorded in the [`MoveSlot`] snapshot; two-opt:
    /// one round; exact: the solve); returns whether the search is still going.
    pub fn step_one(&mut self) -> bool {
        self.moves.begin(self.inner.search().order());
        let step = self.inner.step_one();
        self.moves.record(step);
        self.refresh();
        !self.inner.is_done()
    }

    /// The snapshot of [`MoveSlot`] values (`Float64Array` of [`RouteDesign::move_snapshot_len`] values), as of
    /// the last call that changed the search.
    pub fn move_snapshot_ptr(&self) -> *const f64 {
        self.moves.snapshot.as_ptr()
    }

    /// The number of move snapshot slots.
    pub fn move_snapshot_len(&self) -> usize {
        self.moves.snapshot.len()
    }
}

/// One term's names and gain, for the page's equation panel and inspector.
#[derive(Serialize)]
struct TermInfo {
    /// The core's name (`separation`, …, `push`): the page's `data-metric="term-…"` / `"dog-…"`.
    name: &'static str,
    /// Its equation number (EQUATIONS.md); for v_d3 the one outside the gather phase (14).
    equation: u8,
    /// v_d3 in the gather phase: 26; otherwise the same as `equation`.
    gather_equation: u8,
    /// `v_i,1` … `v_d3`.
    symbol: &'static str,
    /// `K_s1` … `K_d3` (Table 1).
    gain_symbol: &'static str,
    /// The gain in the given parameters.
    gain: f64,
}

/// The terms of both laws.
#[derive(Serialize)]
struct TermTable {
    sheep: Vec<TermInfo>,
    dog: Vec<TermInfo>,
}

/// Every term's name, equation number, symbol, gain symbol and gain under `params` (`{n, density, …}`, Table 1
/// for the rest): `{sheep: [{name, equation, gather_equation, symbol, gain_symbol, gain}, …], dog: […]}`, in the
/// core's order ([`SheepTerm`], [`DogTerm`]).
///
/// # Errors
/// As [`super::check_params`].
#[wasm_bindgen]
pub fn term_table(params: JsValue) -> Result<JsValue, FieldError> {
    let params = parse_params(params)?;
    let law = SheepLaw::from_params(&params);
    let gains = DogGains::from_params(&params);
    let sheep = terms::SheepTerm::ALL
        .iter()
        .map(|&t| TermInfo {
            name: t.name(),
            equation: t.equation(),
            gather_equation: t.equation(),
            symbol: t.symbol(),
            gain_symbol: t.gain_symbol(),
            gain: t.gain(&law),
        })
        .collect();
    let dog = terms::DogTerm::ALL
        .iter()
        .map(|&t| TermInfo {
            name: t.name(),
            equation: t.equation(false),
            gather_equation: t.equation(true),
            symbol: t.symbol(),
            gain_symbol: t.gain_symbol(),
            gain: t.gain(&gains),
        })
        .collect();
    to_js(&TermTable { sheep, dog })
}

/// Reads an agent to inspect, as the page's `inspect=` and its sheep-number box take it: `"dog"` (dog 1) or
/// `"dog1"` … `"dogM"` gives −1 − (j − 1) (dog 1: −1, dog 2: −2, …), a sheep number `"1"` … `"N"` (the paper's
/// numbering) gives its 0-based index i − 1. `dogs`: M (`undefined`: one dog).
///
/// # Errors
/// `invalid inspect = "0": must be a sheep number in 1..=20 or "dog"` (field `inspect`; with M > 1 `"dog1"` …
/// `"dogM"` too) for anything else.
#[wasm_bindgen]
pub fn check_agent(text: &str, n: u32, dogs: Option<u32>) -> Result<i32, FieldError> {
    let t = text.trim();
    let m = dogs.unwrap_or(1).clamp(1, MAX_DOGS as u32);
    let number = |d: &str| -> Option<u32> {
        if !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()) {
            d.parse::<u32>().ok()
        } else {
            None
        }
    };
    if t.eq_ignore_ascii_case("dog") {
        return Ok(-1);
    }
    if let (Some(head), Some(tail)) = (t.get(..3), t.get(3..)) {
        if let Some(j) =
            number(tail).filter(|j| head.eq_ignore_ascii_case("dog") && (1..=m).contains(j))
        {
            // j ≤ MAX_DOGS.
            return Ok(-(j as i32));
        }
    }
    if let Some(i) = number(t).filter(|i| (1..=n).contains(i)) {
        // n ≤ MAX_N, far below i32::MAX.
        return Ok(i as i32 - 1);
    }
    let dogs = if m > 1 {
        format!(" or \"dog\", \"dog1\" … \"dog{m}\"")
    } else {
        " or \"dog\"".to_string()
    };
    Err(Error::out_of_range(
        "inspect",
        format!("{text:?}"),
        format!("a sheep number in 1..={n}{dogs}"),
    )
    .into())
}
