//! Names, defaults, limits and states, as the core defines them.

use serde::ser::{Serialize, SerializeMap, Serializer};
use wasm_bindgen::prelude::*;

use super::convert::{to_js, FieldError};
use crate::choice::{self, Choice};
use crate::error::Error;
use crate::guidance::proposed::{DEFAULT_REPLAN_DRIFT, DEFAULT_REPLAN_EVERY};
use crate::guidance::{self, MethodKind, NearestScope, ReplanFrom, SwitchRule};
use crate::params::{self, Alignment, DogStart, FatDogs, FlightCombine, ModelPreset};
use crate::route::{self, Operator, Solver};
use crate::world::OutcomeKind;

/// What the dog is doing: the core's [`guidance::Phase`], valued by its [`Choice::index`] (the position of its
/// name in [`phase_names`]).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Plain FAT towards the goal (the baseline method).
    Fat = 0,
    /// Proposed method, ν = 1: closing on the first sheep of the route.
    Approach = 1,
    /// Proposed method, Operation A with ν ≥ 2: gathering I at the provisional destination.
    Gather = 2,
    /// Proposed method, Operation B: FAT over all sheep towards the goal.
    Drive = 3,
    /// Strömbom's dog (collecting or driving: [`StrombomMode`]).
    Strombom = 4,
}

impl From<guidance::Phase> for Phase {
    fn from(p: guidance::Phase) -> Self {
        match p {
            guidance::Phase::Fat => Phase::Fat,
            guidance::Phase::Approach => Phase::Approach,
            guidance::Phase::Gather => Phase::Gather,
            guidance::Phase::Drive => Phase::Drive,
            guidance::Phase::Strombom => Phase::Strombom,
        }
    }
}

/// What Strömbom's dog does in a step: the core's [`guidance::StrombomMode`], valued by its [`Choice::index`].
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrombomMode {
    /// Some sheep is farther than f(N) from Γ: head for the point behind the farthest sheep.
    Collect = 0,
    /// The flock is within f(N) of Γ: head for the point behind the centre.
    Drive = 1,
}

impl From<guidance::StrombomMode> for StrombomMode {
    fn from(m: guidance::StrombomMode) -> Self {
        match m {
            guidance::StrombomMode::Collect => StrombomMode::Collect,
            guidance::StrombomMode::Drive => StrombomMode::Drive,
        }
    }
}

/// How a run stands: the core's [`OutcomeKind`], valued by its [`Choice::index`] (the position of its name in
/// [`outcome_names`]).
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Neither succeeded nor censored yet.
    Running = 0,
    /// Every sheep reached the goal disk (eq. 8).
    Success = 1,
    /// T steps passed without success.
    Censored = 2,
}

impl From<OutcomeKind> for Outcome {
    fn from(o: OutcomeKind) -> Self {
        match o {
            OutcomeKind::Running => Outcome::Running,
            OutcomeKind::Success => Outcome::Success,
            OutcomeKind::Censored => Outcome::Censored,
        }
    }
}

/// The phase names, indexed by [`Phase`]: `["fat", "approach", "gather", "drive", "strombom"]`.
#[wasm_bindgen]
#[must_use]
pub fn phase_names() -> Vec<String> {
    guidance::Phase::names().map(str::to_string).collect()
}

/// The outcome names, indexed by [`Outcome`]: `["running", "success", "censored"]`.
#[wasm_bindgen]
#[must_use]
pub fn outcome_names() -> Vec<String> {
    OutcomeKind::names().map(str::to_string).collect()
}

/// The values of one named option: `{names, default}`.
#[derive(serde::Serialize)]
struct Setting {
    /// Every value's name, in the core's order ([`Choice::ALL`]).
    names: Vec<&'static str>,
    /// The core's default.
    default: &'static str,
}

impl Setting {
    fn of<T: Choice + Default>() -> (&'static str, Self) {
        let setting = Setting {
            names: T::names().collect(),
            default: T::default().name(),
        };
        (T::FIELD, setting)
    }
}

/// Settings by field, serialised as one object.
struct Settings<const N: usize>([(&'static str, Setting); N]);

impl<const N: usize> Serialize for Settings<N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(N))?;
        for (field, setting) in &self.0 {
            map.serialize_entry(field, setting)?;
        }
        map.end()
    }
}

/// Every named setting, once: [`choices`] lists them and [`check_choice`] parses them. (The solver family,
/// [`route::SolverKind`], is not a setting of its own: it is the JSON tag of a solver object, given by
/// [`solver_kind`]; it shares the field name `solver`.)
macro_rules! settings {
    ($($t:ty),+ $(,)?) => {
        fn settings() -> Settings<{ [$(stringify!($t)),+].len() }> {
            Settings([$(Setting::of::<$t>()),+])
        }

        fn parse_setting(field: &str, name: &str) -> Option<Result<&'static str, Error>> {
            $(
                if field == <$t as Choice>::FIELD {
                    return Some(choice::parse::<$t>(name).map(Choice::name));
                }
            )+
            None
        }
    };
}

settings!(
    ModelPreset,
    Alignment,
    MethodKind,
    Solver,
    Operator,
    SwitchRule,
    NearestScope,
    ReplanFrom,
    DogStart,
    FlightCombine,
    FatDogs
);

/// Every named setting's values and default, keyed by its field: `{model: {names: ["paper", "raw", …],
/// default: "paper"}, alignment, method, solver, operator, switch, nearest, replan_from, dog_start_mode,
/// flight_combine, fat_dogs}` (the last two: several dogs, docs/several-dogs.md).
/// `method` is the core's [`MethodKind`] (`fat`, `proposed`, `replan`); `solver` lists the route solvers by name
/// (the RLS operators, then `exact` and `two-opt`); `replan_from` is where a re-planned path starts
/// ([`ReplanFrom`]) and `dog_start_mode` the dog's start ([`DogStart`]: `fixed`, Table 1's, or `random`).
///
/// # Errors
/// None in practice (a conversion failure would be a bug).
#[wasm_bindgen]
pub fn choices() -> Result<JsValue, FieldError> {
    to_js(&settings())
}

/// Checks that `name` is a value of the setting `field` (a key of [`choices`]) and returns it.
///
/// # Errors
/// The core's `invalid <field> = <name>: must be one of …` (field `field`) for an unknown name; an error with
/// field null for an unknown `field`.
#[wasm_bindgen]
pub fn check_choice(field: &str, name: &str) -> Result<String, FieldError> {
    match parse_setting(field, name) {
        Some(parsed) => Ok(parsed?.to_string()),
        None => Err(FieldError::general(format!(
            "no setting named {field:?}: expected one of {}",
            settings().0.map(|(field, _)| field).join(", ")
        ))),
    }
}

/// The family of the solver named `name` (a value of `choices().solver`): `"rls"`, `"exact"` or `"two-opt"`,
/// the `solver` tag of its JSON form (an RLS solver also takes `operator` and `iterations`, two-opt
/// `restarts`).
///
/// # Errors
/// The core's `invalid solver = …` (field `solver`) for an unknown name.
#[wasm_bindgen]
pub fn solver_kind(name: &str) -> Result<String, FieldError> {
    Ok(name.parse::<Solver>()?.kind().name().to_string())
}

/// The core's limits, for the page's help texts and input ranges.
#[derive(serde::Serialize)]
struct Limits {
    n_max: usize,
    route_max_sheep: usize,
    exact_max_sheep: usize,
    density_min: f64,
    density_max: f64,
    max_iterations: u32,
    max_restarts: u32,
    default_iterations: u32,
    default_restarts: u32,
    default_replan_every: u32,
    default_replan_drift: f64,
    max_replan_drift: f64,
    max_dogs: usize,
}

/// `{n_max, route_max_sheep, exact_max_sheep, density_min, density_max, max_iterations, max_restarts,
/// default_iterations, default_restarts, default_replan_every, default_replan_drift, max_replan_drift, max_dogs}` (the
/// core's `MAX_*` and `DEFAULT_*` constants; K ranges over 1..=T, D over (0, `max_replan_drift`]).
///
/// # Errors
/// None in practice (a conversion failure would be a bug).
#[wasm_bindgen]
pub fn limits() -> Result<JsValue, FieldError> {
    to_js(&Limits {
        n_max: params::MAX_N,
        route_max_sheep: route::MAX_ROUTE_N,
        exact_max_sheep: route::MAX_EXACT_N,
        density_min: params::MIN_DENSITY,
        density_max: params::MAX_DENSITY,
        max_iterations: route::MAX_ITERATIONS,
        max_restarts: route::MAX_RESTARTS,
        default_iterations: route::DEFAULT_ITERATIONS,
        default_restarts: route::DEFAULT_RESTARTS,
        default_replan_every: DEFAULT_REPLAN_EVERY,
        default_replan_drift: DEFAULT_REPLAN_DRIFT,
        max_replan_drift: params::MAX_COORDINATE,
        max_dogs: params::MAX_DOGS,
    })
}
