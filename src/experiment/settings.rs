//! The grammar of a sweep's settings: text keyed by `sheepdog sweep`'s flag names to a validated [`Sweep`], and
//! a [`Sweep`] back to its flags. The CLI (clap for the syntax, then [`Settings::sweep`]) and the page's bindings
//! (`src/wasm/sweep.rs`) both read a sweep through it, so every rule is written here once:
//!
//! * **Keys** ([`Key`], [`KEY_NAMES`]): the CLI's flag names without `--`, which are also the page's URL keys:
//!   `n`, `rho`, `methods`, `trials`, `seed`, `model`, `max-steps`, `iterations`, `switch`, `nearest`,
//!   `dog-start`, `replan-every`, `replan-drift`, `replan-from`. An unknown key is refused ([`Settings`]'
//!   `Deserialize` names it).
//! * **Defaults**: a key not given takes the CLI's default ([`Key::default_text`], the paper's protocol:
//!   [`Sweep::paper`] under [`Config::default`]); an empty text is given (an empty list is refused by the sweep),
//!   except for the re-planning keys, where an empty text is a flag not given.
//! * **Values** are parsed as the CLI parses them: lists split at commas, surrounding spaces ignored, N, ρ and
//!   methods each at most once (see [`Sweep::new`]), numbers in their type's range, choices by their names.
//! * **Re-planning**: the keys `replan-every`, `replan-drift` and `replan-from` apply only when `methods` lists a
//!   `replan-*` method (otherwise they are refused, and the sweep records re-planning as off); with neither
//!   trigger given both defaults apply (K = 100 and D = 20, from the destination: [`replan_options`]).
//! * **Errors** are [`ExperimentError`]s naming the core's field (`density`, `method`, `max_steps`, …), with a
//!   stable `reason` for the grammar's own refusals (`whole`, `whole_list`, `decimal_list`, `steps`,
//!   `distance`, `replan_only`) and the sweep's (`empty`, `twice`, `zero`, `mismatch`, `no_trigger`);
//!   [`Key::at_fault`] gives the key to show one on. Messages name a key as [`Spelling`] says: `rho` on the
//!   page, `--rho` on the command line.
//! * **Flags** ([`Settings::to_flags`], [`Sweep::cli_args`]): every setting spelled out, numbers as the runs CSV
//!   writes them so they read back to the same values; the settings added later (a random dog start, the
//!   re-planning keys) only where set, as in the hashed settings.
//!
//! An option added later is one [`Key`] here (its name, its core field, its default and its parse), plus its
//! words in the page's catalogues.

use std::sync::OnceLock;

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};

use super::grid::{Config, Sweep, SweepMethod};
use super::{ExperimentError, Result};
use crate::choice::{self, Choice};
use crate::error::Error;
use crate::guidance::{NearestScope, ProposedOptions, ReplanFrom, ReplanOptions, SwitchRule};
use crate::params::{DogStart, ModelOptions};
use crate::route::{Operator, Solver};

/// One setting of a sweep, named by the CLI's flag ([`Key::name`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Key {
    /// `n`: the N list.
    N,
    /// `rho`: the ρ list.
    Rho,
    /// `methods`: the methods by name ([`SweepMethod`]).
    Methods,
    /// `trials`: trials per cell and method.
    Trials,
    /// `seed`: the base seed.
    Seed,
    /// `model`: the model reading by name ([`ModelOptions::from_name`]).
    Model,
    /// `max-steps`: T.
    MaxSteps,
    /// `iterations`: RLS iterations.
    Iterations,
    /// `switch`: the switch rule.
    Switch,
    /// `nearest`: the nearest-sheep scope.
    Nearest,
    /// `dog-start`: where the dog starts.
    DogStart,
    /// `replan-every`: K.
    ReplanEvery,
    /// `replan-drift`: D.
    ReplanDrift,
    /// `replan-from`: where a re-planned path starts.
    ReplanFrom,
}

/// The keys' names, in [`Key::ALL`] order (the order of a settings object and of [`Settings::key`]).
pub const KEY_NAMES: &[&str] = &[
    "n",
    "rho",
    "methods",
    "trials",
    "seed",
    "model",
    "max-steps",
    "iterations",
    "switch",
    "nearest",
    "dog-start",
    "replan-every",
    "replan-drift",
    "replan-from",
];

impl Key {
    /// Every key, in the order of a settings object.
    pub const ALL: [Key; 14] = [
        Key::N,
        Key::Rho,
        Key::Methods,
        Key::Trials,
        Key::Seed,
        Key::Model,
        Key::MaxSteps,
        Key::Iterations,
        Key::Switch,
        Key::Nearest,
        Key::DogStart,
        Key::ReplanEvery,
        Key::ReplanDrift,
        Key::ReplanFrom,
    ];

    /// The keys of the re-planning method.
    pub const REPLAN: [Key; 3] = [Key::ReplanEvery, Key::ReplanDrift, Key::ReplanFrom];

    /// Every key in the order of a command line ([`Settings::to_flags`]).
    pub const FLAG_ORDER: [Key; 14] = [
        Key::N,
        Key::Rho,
        Key::Methods,
        Key::Trials,
        Key::Seed,
        Key::Model,
        Key::Switch,
        Key::Nearest,
        Key::MaxSteps,
        Key::Iterations,
        Key::DogStart,
        Key::ReplanEvery,
        Key::ReplanDrift,
        Key::ReplanFrom,
    ];

    /// The flag's name without `--` (`max-steps`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        KEY_NAMES[self as usize]
    }

    /// The key named `name`, if one is.
    #[must_use]
    pub fn parse(name: &str) -> Option<Key> {
        Key::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The core's name of the setting, as [`crate::Error::field`] and [`ExperimentError::field`] give it
    /// (`density` for `rho`, `method` for `methods`, `max_steps`, `dog_start_mode`, `replan_every`, …).
    #[must_use]
    pub const fn field(self) -> &'static str {
        match self {
            Key::N => "n",
            Key::Rho => "density",
            Key::Methods => "method",
            Key::Trials => "trials",
            Key::Seed => "seed",
            Key::Model => "model",
            Key::MaxSteps => "max_steps",
            Key::Iterations => "iterations",
            Key::Switch => "switch",
            Key::Nearest => "nearest",
            Key::DogStart => "dog_start_mode",
            Key::ReplanEvery => "replan_every",
            Key::ReplanDrift => "replan_drift",
            Key::ReplanFrom => "replan_from",
        }
    }

    /// The key of a core field ([`Key::field`]; a method's `solver` and `restarts` are `methods`), or of a key's
    /// own name.
    #[must_use]
    pub fn of_field(field: &str) -> Option<Key> {
        match field {
            "solver" | "restarts" => Some(Key::Methods),
            _ => Key::ALL
                .into_iter()
                .find(|k| k.field() == field)
                .or_else(|| Key::parse(field)),
        }
    }

    /// The key a sweep's error is on, if its field is a setting's.
    #[must_use]
    pub fn at_fault(e: &ExperimentError) -> Option<Key> {
        e.field().and_then(Key::of_field)
    }

    /// Whether this is a key of the re-planning method.
    #[must_use]
    pub fn is_replan(self) -> bool {
        Key::REPLAN.contains(&self)
    }

    /// The CLI's default text of the key (`None` for the re-planning keys, which are off unless given).
    #[must_use]
    pub fn default_text(self) -> Option<&'static str> {
        static DEFAULTS: OnceLock<Settings> = OnceLock::new();
        DEFAULTS.get_or_init(Settings::defaults).get(self)
    }
}

/// How messages name a key: as the page's setting (`replan-every`) or as the CLI's flag (`--replan-every`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spelling {
    /// The key's name.
    Key,
    /// The flag: `--` and the key's name.
    Flag,
}

impl Spelling {
    /// `key` as this spelling writes it.
    #[must_use]
    pub fn of(self, key: Key) -> String {
        match self {
            Spelling::Key => key.name().to_string(),
            Spelling::Flag => format!("--{}", key.name()),
        }
    }
}

/// The re-planning settings from the triggers and path start given: the triggers given (the others off), or
/// both defaults ([`ReplanOptions::recommended`]) if neither is; from the destination unless `from` is given.
#[must_use]
pub fn replan_options(
    every: Option<u32>,
    drift: Option<f64>,
    from: Option<ReplanFrom>,
) -> ReplanOptions {
    let triggers = if every.is_none() && drift.is_none() {
        ReplanOptions::recommended()
    } else {
        ReplanOptions {
            every,
            drift,
            ..ReplanOptions::NEVER
        }
    };
    ReplanOptions {
        from: from.unwrap_or_default(),
        ..triggers
    }
}

/// The refusal of the re-planning key `key` (given as `value`, if known) in a run without the re-planning method:
/// `replan-every, replan-drift and replan-from apply to the re-planning method only ({why})`, the keys spelled
/// as `spelling` says.
#[must_use]
pub fn replan_only(
    key: Key,
    value: Option<&str>,
    spelling: Spelling,
    why: &str,
) -> ExperimentError {
    let [every, drift, from] = Key::REPLAN.map(|k| spelling.of(k));
    refused(
        key,
        "replan_only",
        value,
        format!("{every}, {drift} and {from} apply to the re-planning method only ({why})"),
    )
}

/// A seed as decimal text: the full `u64` range of the CLI's `--seed`.
///
/// # Errors
/// [`Error::OutOfRange`] on `seed` for anything else.
pub fn parse_seed(text: &str) -> crate::Result<u64> {
    let t = text.trim();
    if !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()) {
        if let Ok(seed) = t.parse::<u64>() {
            return Ok(seed);
        }
    }
    Err(Error::out_of_range(
        "seed",
        format!("{text:?}"),
        format!("an integer in 0..={}", u64::MAX),
    ))
}

/// A refusal of the grammar on `key`'s field.
fn refused(
    key: Key,
    reason: &'static str,
    value: Option<&str>,
    message: String,
) -> ExperimentError {
    ExperimentError::Setting {
        field: key.field(),
        reason,
        value: value.map(str::to_string),
        message,
    }
}

/// `invalid {key} = {value:?}: must be {expected}`, refused for `reason`.
fn invalid(key: Key, reason: &'static str, value: &str, expected: &str) -> ExperimentError {
    let name = key.name();
    refused(
        key,
        reason,
        Some(value),
        format!("invalid {name} = {value:?}: must be {expected}"),
    )
}

fn join<T: ToString>(xs: &[T]) -> String {
    xs.iter().map(T::to_string).collect::<Vec<_>>().join(",")
}

/// The comma-separated values of `text` (none for an empty text: the sweep refuses an empty list).
fn list<T: std::str::FromStr>(text: &str) -> Option<Vec<T>> {
    if text.is_empty() {
        return Some(Vec::new());
    }
    text.split(',').map(|x| x.trim().parse().ok()).collect()
}

/// A sweep's settings: text under the keys, each given or not (see the module documentation).
///
/// Serialised as an object of every key in [`Key::ALL`] order, `null` for a key not given; deserialised from
/// one with any of the keys (`null` or absent: not given), refusing an unknown key.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Settings {
    text: [Option<String>; 14],
}

impl Settings {
    /// No key given (every default).
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The text of `key`, if given.
    #[must_use]
    pub fn get(&self, key: Key) -> Option<&str> {
        self.text[key as usize].as_deref()
    }

    /// Gives `key` the text `value`.
    pub fn set(&mut self, key: Key, value: impl Into<String>) {
        self.text[key as usize] = Some(value.into());
    }

    /// These settings with `key` given as `value`.
    #[must_use]
    pub fn with(mut self, key: Key, value: impl Into<String>) -> Self {
        self.set(key, value);
        self
    }

    /// The CLI's defaults, every key but the re-planning ones given: the paper's sweep.
    #[must_use]
    pub fn defaults() -> Self {
        Self::of(&Sweep::paper(Config::default()))
    }

    /// The settings of `sweep`, every key filled in (the re-planning keys where it re-plans), normalised.
    #[must_use]
    pub fn of(sweep: &Sweep) -> Self {
        Self::of_lists(
            sweep.config(),
            sweep.ns(),
            sweep.rhos(),
            sweep.methods(),
            u64::from(sweep.trials()),
        )
    }

    /// The settings of a sweep of `config` over these lists.
    #[must_use]
    pub fn of_lists(
        config: &Config,
        ns: &[usize],
        rhos: &[f64],
        methods: &[SweepMethod],
        trials: u64,
    ) -> Self {
        let names: Vec<&str> = methods.iter().map(|m| m.name()).collect();
        Self::of_config(config)
            .with(Key::N, join(ns))
            .with(Key::Rho, join(rhos))
            .with(Key::Methods, names.join(","))
            .with(Key::Trials, trials.to_string())
    }

    /// The configuration's keys of `c` (the lists and trials not given; the re-planning keys only where the
    /// configuration re-plans, an off trigger not given).
    #[must_use]
    pub fn of_config(c: &Config) -> Self {
        let mut s = Self::new()
            .with(Key::Seed, c.base_seed.to_string())
            .with(Key::Model, c.model.name())
            .with(Key::MaxSteps, c.max_steps.to_string())
            .with(Key::Iterations, c.iterations.to_string())
            .with(Key::Switch, c.options.switch.name())
            .with(Key::Nearest, c.options.nearest.name())
            .with(Key::DogStart, c.dog_start.name());
        s.text[Key::ReplanEvery as usize] = c.replan.every.map(|k| k.to_string());
        s.text[Key::ReplanDrift as usize] = c.replan.drift.map(|d| d.to_string());
        s.text[Key::ReplanFrom as usize] =
            (!c.replan.is_never()).then(|| c.replan.from.name().to_string());
        s
    }

    /// The canonical text of the settings (every key, in [`Key::ALL`] order, empty where not given), for telling
    /// sweeps apart: `n=10,20&rho=…&…&replan-from=`.
    #[must_use]
    pub fn key(&self) -> String {
        Key::ALL
            .iter()
            .map(|&k| format!("{}={}", k.name(), self.get(k).unwrap_or("")))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// The arguments of `sheepdog sweep` for the keys given, in [`Key::FLAG_ORDER`]: `["--n", "10,20", …]`; the
    /// dog start only when not `fixed` (the option was added later, so a command line of before stays as it was).
    #[must_use]
    pub fn to_flags(&self) -> Vec<String> {
        Key::FLAG_ORDER
            .iter()
            .filter_map(|&k| self.get(k).map(|v| (k, v)))
            .filter(|&(k, v)| !(k == Key::DogStart && v == DogStart::Fixed.name()))
            .flat_map(|(k, v)| [Spelling::Flag.of(k), v.to_string()])
            .collect()
    }

    /// The text of `key`: as given, else its default, trimmed.
    fn text(&self, key: Key) -> String {
        self.get(key)
            .or_else(|| key.default_text())
            .unwrap_or_default()
            .trim()
            .to_string()
    }

    /// The text of a re-planning key, if given and not empty.
    fn given(&self, key: Key) -> Option<&str> {
        self.get(key).map(str::trim).filter(|t| !t.is_empty())
    }

    /// The validated sweep these settings describe; messages name keys as `spelling` says.
    ///
    /// # Errors
    /// The first setting at fault: [`ExperimentError::Setting`] for the grammar's refusals and the sweep's (see
    /// [`Sweep::new`]), [`ExperimentError::Model`] for a value the core refuses; [`Key::at_fault`] names its key.
    pub fn sweep(&self, spelling: Spelling) -> Result<Sweep> {
        let whole = |key: Key| -> Result<u32> {
            let value = self.text(key);
            value.parse().map_err(|_| {
                invalid(
                    key,
                    "whole",
                    &value,
                    &format!("a whole number in 0..={}", u32::MAX),
                )
            })
        };
        let n_text = self.text(Key::N);
        let ns: Vec<usize> = list(&n_text).ok_or_else(|| {
            invalid(
                Key::N,
                "whole_list",
                &n_text,
                "whole numbers separated by commas, e.g. 10,20,30",
            )
        })?;
        let rho_text = self.text(Key::Rho);
        let rhos: Vec<f64> = list(&rho_text).ok_or_else(|| {
            invalid(
                Key::Rho,
                "decimal_list",
                &rho_text,
                "decimal numbers separated by commas, e.g. 0.0006,0.001",
            )
        })?;
        let iterations = whole(Key::Iterations)?;
        Solver::paper(Operator::Reverse)
            .with_iterations(iterations)
            .validate()?;
        let method_text = self.text(Key::Methods);
        let methods: Vec<&str> = if method_text.is_empty() {
            Vec::new()
        } else {
            method_text.split(',').collect()
        };
        let base_seed = parse_seed(&self.text(Key::Seed))?;
        let replanning = methods.iter().any(|m| {
            SweepMethod::parse_with_iterations(m.trim(), 1).is_ok_and(SweepMethod::replans)
        });
        let replan = self.replan(replanning, spelling)?;
        let config = Config {
            model: ModelOptions::from_name(&self.text(Key::Model))?,
            options: ProposedOptions {
                switch: choice::parse::<SwitchRule>(&self.text(Key::Switch))?,
                nearest: choice::parse::<NearestScope>(&self.text(Key::Nearest))?,
                ..ProposedOptions::default()
            },
            max_steps: whole(Key::MaxSteps)?,
            iterations,
            base_seed,
            dog_start: choice::parse::<DogStart>(&self.text(Key::DogStart))?,
            replan,
        };
        let trials = whole(Key::Trials)?;
        Sweep::with_method_names(config, ns, rhos, &methods, trials)
    }

    /// The value of a re-planning key, if given: refused for `reason` unless it parses.
    fn parsed<T: std::str::FromStr>(
        &self,
        key: Key,
        reason: &'static str,
        expected: &str,
    ) -> Result<Option<T>> {
        self.given(key)
            .map(|t| t.parse().map_err(|_| invalid(key, reason, t, expected)))
            .transpose()
    }

    /// The re-planning settings: refused unless the sweep re-plans (`replanning`), off if it does not; else
    /// [`replan_options`] of the keys given. (K and D are checked against T by the sweep itself.)
    fn replan(&self, replanning: bool, spelling: Spelling) -> Result<ReplanOptions> {
        if !replanning {
            if let Some(&key) = Key::REPLAN.iter().find(|&&k| self.given(k).is_some()) {
                let why = format!("{} lists no replan-* method", spelling.of(Key::Methods));
                return Err(replan_only(key, self.given(key), spelling, &why));
            }
            return Ok(ReplanOptions::NEVER);
        }
        let every = self.parsed::<u32>(
            Key::ReplanEvery,
            "steps",
            "a whole number of steps ≥ 1 (and at most T)",
        )?;
        let drift = self.parsed::<f64>(
            Key::ReplanDrift,
            "distance",
            "a distance (a positive number)",
        )?;
        let from = self
            .given(Key::ReplanFrom)
            .map(choice::parse::<ReplanFrom>)
            .transpose()?;
        Ok(replan_options(every, drift, from))
    }
}

impl Sweep {
    /// The arguments of `sheepdog sweep` that run exactly this sweep (every setting spelled out, lists as
    /// given), before `--out FILE`: `["--n", "10,20", "--rho", "0.0006,0.001", "--methods", "fat,reverse",
    /// "--trials", "10", "--seed", "1", "--model", "paper", "--switch", "all-joined", "--nearest", "gathered",
    /// "--max-steps", "10000", "--iterations", "10000"]`, then `--dog-start random` if the start is random, and
    /// `--replan-every K`, `--replan-drift D` (each where set) and `--replan-from` if the sweep re-plans
    /// ([`Settings::of`], [`Settings::to_flags`]). Numbers are written as the runs CSV writes them, so they read
    /// back to the same values.
    #[must_use]
    pub fn cli_args(&self) -> Vec<String> {
        Settings::of(self).to_flags()
    }
}

impl Serialize for Settings {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Settings", Key::ALL.len())?;
        for key in Key::ALL {
            out.serialize_field(key.name(), &self.text[key as usize])?;
        }
        out.end()
    }
}

impl<'de> Deserialize<'de> for Settings {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Keys;
        impl<'de> Visitor<'de> for Keys {
            type Value = Settings;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a sweep's settings: text under the CLI's flag names")
            }

            fn visit_map<A: MapAccess<'de>>(
                self,
                mut map: A,
            ) -> std::result::Result<Settings, A::Error> {
                let mut s = Settings::new();
                let mut seen = [false; 14];
                while let Some(name) = map.next_key::<String>()? {
                    let key = Key::parse(&name)
                        .ok_or_else(|| de::Error::unknown_field(&name, KEY_NAMES))?;
                    if std::mem::replace(&mut seen[key as usize], true) {
                        return Err(de::Error::duplicate_field(key.name()));
                    }
                    s.text[key as usize] = map.next_value::<Option<String>>()?;
                }
                Ok(s)
            }
        }
        d.deserialize_struct("Settings", KEY_NAMES, Keys)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_name_their_fields_and_back() {
        assert_eq!(KEY_NAMES.len(), Key::ALL.len());
        for (i, k) in Key::ALL.iter().enumerate() {
            assert_eq!(*k as usize, i);
            assert_eq!(Key::parse(k.name()), Some(*k));
            assert_eq!(Key::of_field(k.field()), Some(*k));
            assert!(Key::FLAG_ORDER.contains(k));
            assert_eq!(k.default_text().is_none(), k.is_replan(), "{k:?}");
        }
        assert_eq!(Key::of_field("restarts"), Some(Key::Methods));
        assert_eq!(Key::of_field("flight_range"), None);
    }

    #[test]
    fn the_defaults_are_the_papers() {
        assert_eq!(Key::N.default_text(), Some("10,20,30,40,50"));
        assert_eq!(
            Key::Rho.default_text(),
            Some("0.0006,0.0008,0.001,0.0012,0.0014")
        );
        assert_eq!(
            Key::Methods.default_text(),
            Some("fat,reverse,exchange,jump")
        );
        assert_eq!(
            Settings::new().sweep(Spelling::Key).unwrap(),
            Sweep::paper(Config::default())
        );
    }

    #[test]
    fn cli_args_spell_out_every_setting() {
        let c = Config {
            base_seed: 18_446_744_073_709_551_615,
            ..Config::default()
        };
        let m = vec![
            SweepMethod::parse_with_iterations("reverse", c.iterations).unwrap(),
            SweepMethod::Fat,
        ];
        let s = Sweep::new(c, vec![20, 10], vec![0.0006, 1e-3], m, 3).unwrap();
        assert_eq!(
            s.cli_args().join(" "),
            "--n 20,10 --rho 0.0006,0.001 --methods reverse,fat --trials 3 --seed 18446744073709551615 \
             --model paper --switch all-joined --nearest gathered --max-steps 10000 --iterations 10000"
        );
        let replanning = Config {
            dog_start: DogStart::Random,
            replan: ReplanOptions {
                every: None,
                ..ReplanOptions::recommended()
            },
            ..c
        };
        let m = vec![SweepMethod::parse_with_iterations("replan-reverse", c.iterations).unwrap()];
        let s = Sweep::new(replanning, vec![10], vec![0.001], m, 1).unwrap();
        assert!(s
            .cli_args()
            .join(" ")
            .ends_with("--dog-start random --replan-drift 20 --replan-from destination"));
    }
}
