//! Named, validated parameters. `Default` is the paper's Table 1 exactly.
//!
//! | field | symbol | Table 1 | meaning |
//! |---|---|---|---|
//! | `n` | N | 10 … 50 (default 20) | number of sheep |
//! | `density` | ρ | 6 … 14 × 10⁻⁴ (default 0.0012) | initial density; R_init = √(N / (π ρ)) (eq. 27) |
//! | `goal` | x_g | \[0, 0\] | destination |
//! | `goal_radius` | g_r | 20 | destination radius (eq. 8) |
//! | `capture_radius` | r_d | 30 | radius of the capture test, eq. 19 (the dog has reached π₁) |
//! | `max_steps` | T | 10 000 | censoring time |
//! | `dog_start` | x_d\[0\] | \[−30, 50\] | the dog's initial position (with `dog_start_mode` `fixed`) |
//! | `dog_start_mode` | — | `fixed` | [`DogStart`]: x_d\[0\] as given, or drawn per seed |
//! | `interaction_radius` | r_s | 20 | sheep interact within this closed disk (eq. 1) |
//! | `k_separation` | K_s1 | 100 | gain of v_i,1 |
//! | `k_alignment` | K_s2 | 0.5 | gain of v_i,2 |
//! | `k_cohesion` | K_s3 | 2.0 | gain of v_i,3 |
//! | `k_flight` | K_s4 | 500 | gain of v_i,4 |
//! | `k_attraction` | K_d1 | 10 | gain of v_d1 |
//! | `k_repulsion` | K_d2 | 1000 | gain of v_d2 |
//! | `k_goal_repulsion` | K_d3 | 4.5 | gain of v_d3 (eq. 14; eq. 26 in Operation A) |
//! | `settling_steps` | — | 50 | steps of the sheep law after random placement (section 4.1) |
//!
//! In JSON every field is optional (missing fields take the Table 1 value) and the paper's symbols are accepted
//! as aliases (`"K_s1"`, `"r_s"`, `"x_g"`, …). Unknown fields are an error, so a typo never passes silently.
//!
//! [`ModelOptions`] selects the reading of the sheep law: [`ModelOptions::paper`] (the default) is eqs. 1–7 taken
//! literally; the other presets ([`ModelPreset`]) are documented variants (see the README's model section).
//!
//! The limits every input is checked against are the `MAX_*` / `MIN_*` constants below (and, for the route
//! planner, [`crate::route::MAX_ROUTE_N`] and its companions).

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::choice::{impl_choice, Choice};
use crate::error::{Error, Result};

/// The largest flock N the crate accepts (`n`).
pub const MAX_N: usize = 20_000;
/// The largest censoring time T the crate accepts (`max_steps`).
pub const MAX_T: u32 = 1_000_000;
/// The largest number of settling steps accepted (`settling_steps`).
pub const MAX_SETTLING_STEPS: u32 = 100_000;
/// The smallest initial density ρ accepted (`density`).
pub const MIN_DENSITY: f64 = 1e-8;
/// The largest initial density ρ accepted (`density`).
pub const MAX_DENSITY: f64 = 1.0;
/// Coordinates (goal, dog start, sheep) must lie within ±this bound.
pub const MAX_COORDINATE: f64 = 1e9;
/// Gains and radii must not exceed this bound.
pub const MAX_GAIN: f64 = 1e9;
/// The step-length cap of the `capped` model variants (units per step).
pub const DEFAULT_STEP_CAP: f64 = 10.0;
/// The distance floor of the `lab` reading: `limit = 3` in `shepherding/model/sheep.py` of the public
/// implementation `argyili/shepherding-public` (see [`ModelOptions::distance_floor`]).
pub const LAB_DISTANCE_FLOOR: f64 = 3.0;

/// How the alignment term v_i,2 (eq. 5) averages the neighbours' previous velocities.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Alignment {
    /// Eq. 5 literally: the mean of the neighbours' previous *unit* velocities.
    #[default]
    Unit,
    /// Variant: the mean of the neighbours' previous raw velocities (a drifting cluster slows down).
    Raw,
}

impl Choice for Alignment {
    const FIELD: &'static str = "alignment";
    const ALL: &'static [Self] = &[Alignment::Unit, Alignment::Raw];

    fn name(self) -> &'static str {
        match self {
            Alignment::Unit => "unit",
            Alignment::Raw => "raw",
        }
    }
}

impl_choice!(serde: Alignment);

/// Which reading of the model the simulation uses.
///
/// Two conventions come from a public implementation of the same sheep law, `argyili/shepherding-public` on
/// GitHub (MIT licence; a multi-shepherd FAT program whose sheep gains 100, 0.5, 2 are Table 1's), file
/// `shepherding/model/sheep.py` at commit 224ed3b. **Whether it is the paper's authors' own code is not known.**
/// The paper states neither convention; both are off by default.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelOptions {
    /// Unit (paper) or raw alignment.
    pub alignment: Alignment,
    /// Optional cap on the length of a sheep's step |v_i\[k\]| (the paper has none).
    pub step_cap: Option<f64>,
    /// Whether the (stationary) dog repels the sheep during the settling steps. The paper's eq. 2 contains the
    /// flight term, and the dog stands at x_d\[0\] from the start, so the literal reading is `true`.
    pub settle_with_dog: bool,
    /// Optional distance floor D of the inverse-square terms, separation (eq. 4) and flight (eq. 7): a pair
    /// closer than D counts as at distance D, so its summand is u/‖u‖ / D² for 0 < ‖u‖ ≤ D and exactly the
    /// paper's u/‖u‖³ beyond (0 for coincident points, as without the floor). `None` (the paper) has no floor.
    ///
    /// Source: `argyili/shepherding-public`, `shepherding/model/sheep.py` (commit 224ed3b), functions
    /// `separation` and `repulsion_from_shepherds`: `u/‖u‖³ if ‖u‖ > limit else unit(u)·limit/‖unit(u)·limit‖³`
    /// with `limit = 3` (provenance not confirmed, see the type's docs). JSON: `"distance_floor": 3` or `null`.
    #[serde(
        deserialize_with = "de_distance_floor",
        skip_serializing_if = "Option::is_none"
    )]
    pub distance_floor: Option<f64>,
    /// +1 (the paper's eq. 5) or −1: the sign that multiplies the alignment term v_i,2.
    ///
    /// Source: `argyili/shepherding-public`, `shepherding/model/sheep.py` (commit 224ed3b), function
    /// `alignment`, which returns −(1/|S_i|) Σ v_η/‖v_η‖, the negative of eq. 5 (provenance not confirmed, see
    /// the type's docs). Any other value is an error on `alignment_sign`.
    #[serde(
        deserialize_with = "de_alignment_sign",
        skip_serializing_if = "is_plus_one"
    )]
    pub alignment_sign: f64,
    /// Optional flight range R: the dog repels a sheep (eq. 7) only while ‖x_d − x_i‖ < R (an open disk), and not
    /// at all beyond. `None` (the paper) has no range: eq. 7 acts at every distance.
    ///
    /// Source: `argyili/shepherding-public`, `shepherding/model/sheep.py` (commit 224ed3b), `agents_in_region`
    /// applied to the shepherds with `R = 20` (provenance not confirmed, see the type's docs). Not part of the
    /// `lab` reading: with it FAT fails again (README, model section). JSON: `"flight_range": 20` or `null`.
    #[serde(
        deserialize_with = "de_flight_range",
        skip_serializing_if = "Option::is_none"
    )]
    pub flight_range: Option<f64>,
}

/// Whether the alignment sign is +1 (eq. 5). The options of the public program (`distance_floor`,
/// `alignment_sign`, `flight_range`) are serialised only where they differ from the paper, so the JSON of the
/// other readings, and the `config_hash` of their runs, is what it was before these options existed.
#[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
fn is_plus_one(sign: &f64) -> bool {
    *sign == 1.0
}

/// Equal when every option is equal bit for bit (valid options hold no NaN and no −0, so this is `==` on them,
/// and an equivalence, which lets a sweep's configuration be a key).
impl PartialEq for ModelOptions {
    fn eq(&self, other: &Self) -> bool {
        self.bits() == other.bits()
    }
}

impl Eq for ModelOptions {}

impl std::hash::Hash for ModelOptions {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.bits().hash(state);
    }
}

/// A number checked as it is read, so that a JSON error names the field and its allowed values.
struct CheckedNumber {
    field: &'static str,
    allowed: &'static str,
    check: fn(f64) -> Result<f64>,
}

impl serde::de::Visitor<'_> for CheckedNumber {
    type Value = f64;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.field, self.allowed)
    }

    fn visit_f64<E: serde::de::Error>(self, v: f64) -> std::result::Result<f64, E> {
        (self.check)(v).map_err(E::custom)
    }

    fn visit_i64<E: serde::de::Error>(self, v: i64) -> std::result::Result<f64, E> {
        self.visit_f64(v as f64)
    }

    fn visit_u64<E: serde::de::Error>(self, v: u64) -> std::result::Result<f64, E> {
        self.visit_f64(v as f64)
    }
}

const ALIGNMENT_SIGN_ALLOWED: &str =
    "+1 (eq. 5) or -1 (the negated alignment of the `lab` reading)";
const DISTANCE_FLOOR_ALLOWED: &str = "a finite number in (0, 1e9], or null for no floor";
const FLIGHT_RANGE_ALLOWED: &str = "a finite number in (0, 1e9], or null for no range";

fn check_alignment_sign(v: f64) -> Result<f64> {
    if v == 1.0 || v == -1.0 {
        Ok(v)
    } else {
        Err(Error::out_of_range(
            "alignment_sign",
            v,
            ALIGNMENT_SIGN_ALLOWED,
        ))
    }
}

/// A positive finite length of at most 10⁹ (a distance floor, a flight range), else an error on `field`.
fn check_length(field: &'static str, allowed: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 && v <= MAX_GAIN {
        Ok(v)
    } else {
        Err(Error::out_of_range(field, v, allowed))
    }
}

fn check_distance_floor(v: f64) -> Result<f64> {
    check_length("distance_floor", DISTANCE_FLOOR_ALLOWED, v)
}

fn check_flight_range(v: f64) -> Result<f64> {
    check_length("flight_range", FLIGHT_RANGE_ALLOWED, v)
}

fn de_alignment_sign<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    d.deserialize_f64(CheckedNumber {
        field: "alignment_sign",
        allowed: ALIGNMENT_SIGN_ALLOWED,
        check: check_alignment_sign,
    })
}

/// An optional positive length read as a number or `null`, checked as it is read.
struct OptionalLength(CheckedNumber);

impl<'de> serde::de::Visitor<'de> for OptionalLength {
    type Value = Option<f64>;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.0.field, self.0.allowed)
    }

    fn visit_none<E: serde::de::Error>(self) -> std::result::Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_unit<E: serde::de::Error>(self) -> std::result::Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_some<D: serde::Deserializer<'de>>(
        self,
        d: D,
    ) -> std::result::Result<Self::Value, D::Error> {
        d.deserialize_f64(self.0).map(Some)
    }
}

fn de_distance_floor<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<Option<f64>, D::Error> {
    d.deserialize_option(OptionalLength(CheckedNumber {
        field: "distance_floor",
        allowed: DISTANCE_FLOOR_ALLOWED,
        check: check_distance_floor,
    }))
}

fn de_flight_range<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> std::result::Result<Option<f64>, D::Error> {
    d.deserialize_option(OptionalLength(CheckedNumber {
        field: "flight_range",
        allowed: FLIGHT_RANGE_ALLOWED,
        check: check_flight_range,
    }))
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self::paper()
    }
}

impl ModelOptions {
    /// Eqs. 1–7 literally: unit alignment, no step cap, the stationary dog present while the flock settles, no
    /// distance floor, alignment sign +1, no flight range.
    #[must_use]
    pub const fn paper() -> Self {
        Self {
            alignment: Alignment::Unit,
            step_cap: None,
            settle_with_dog: true,
            distance_floor: None,
            alignment_sign: 1.0,
            flight_range: None,
        }
    }

    /// The options of `preset`.
    #[must_use]
    pub fn preset(preset: ModelPreset) -> Self {
        let paper = Self::paper();
        match preset {
            ModelPreset::Paper => paper,
            ModelPreset::Raw => Self {
                alignment: Alignment::Raw,
                ..paper
            },
            ModelPreset::Capped => Self {
                step_cap: Some(DEFAULT_STEP_CAP),
                ..paper
            },
            ModelPreset::RawCapped => Self {
                alignment: Alignment::Raw,
                step_cap: Some(DEFAULT_STEP_CAP),
                ..paper
            },
            ModelPreset::Lab => Self {
                distance_floor: Some(LAB_DISTANCE_FLOOR),
                alignment_sign: -1.0,
                ..paper
            },
        }
    }

    /// Checks the numeric options: `step_cap` and `distance_floor` finite and positive, `alignment_sign` ±1.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the offending field.
    pub fn validate(&self) -> Result<()> {
        if let Some(cap) = self.step_cap {
            check_positive("step_cap", cap)?;
        }
        if let Some(floor) = self.distance_floor {
            check_distance_floor(floor)?;
        }
        if let Some(range) = self.flight_range {
            check_flight_range(range)?;
        }
        check_alignment_sign(self.alignment_sign).map(|_| ())
    }

    /// Every option as bits, for equality and hashing.
    fn bits(&self) -> (Alignment, Option<u64>, bool, Option<u64>, u64, Option<u64>) {
        (
            self.alignment,
            self.step_cap.map(f64::to_bits),
            self.settle_with_dog,
            self.distance_floor.map(f64::to_bits),
            self.alignment_sign.to_bits(),
            self.flight_range.map(f64::to_bits),
        )
    }

    /// The options' name: the preset's name (`paper`, `lab`, …) when they are one, else the nearest preset and
    /// what differs from it, joined by `+` (see [`ModelOptions::from_name`]), e.g. `lab+range=20` or
    /// `paper+floor=3`. No commas or spaces, so it is one CSV field (the runs CSV's `model` column) and one
    /// word of a configuration line.
    #[must_use]
    pub fn name(&self) -> String {
        if let Some(p) = self.as_preset() {
            return p.name().to_string();
        }
        // The preset that needs the fewest changes (the first in ModelPreset::ALL on a tie).
        let (base, changes) = ModelPreset::ALL
            .iter()
            .map(|&p| (p, self.changes_from(&Self::preset(p))))
            .min_by_key(|(_, c)| c.len())
            .expect("ModelPreset::ALL is not empty");
        std::iter::once(base.name().to_string())
            .chain(changes)
            .collect::<Vec<_>>()
            .join("+")
    }

    /// The `key=value` words that turn `base` into these options, in [`MODEL_CHANGES`] order.
    fn changes_from(&self, base: &Self) -> Vec<String> {
        let length = |v: Option<f64>| v.map_or_else(|| "none".to_string(), |x| x.to_string());
        let mut out = Vec::new();
        if self.alignment != base.alignment {
            out.push(format!("alignment={}", self.alignment.name()));
        }
        if self.step_cap.map(f64::to_bits) != base.step_cap.map(f64::to_bits) {
            out.push(format!("cap={}", length(self.step_cap)));
        }
        if self.settle_with_dog != base.settle_with_dog {
            out.push(format!("settle-with-dog={}", self.settle_with_dog));
        }
        if self.distance_floor.map(f64::to_bits) != base.distance_floor.map(f64::to_bits) {
            out.push(format!("floor={}", length(self.distance_floor)));
        }
        if self.alignment_sign.to_bits() != base.alignment_sign.to_bits() {
            out.push(format!("sign={}", self.alignment_sign));
        }
        if self.flight_range.map(f64::to_bits) != base.flight_range.map(f64::to_bits) {
            out.push(format!("range={}", length(self.flight_range)));
        }
        out
    }

    /// Reads a name of [`ModelOptions::name`]'s form: a preset's name, then any `+key=value` changes, with keys
    /// [`MODEL_CHANGES`] (`alignment=unit|raw`, `cap=LEN|none`, `settle-with-dog=true|false`, `floor=D|none`,
    /// `sign=1|-1`, `range=R|none`). The options are validated.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] on `model` for an unknown preset or key or a malformed value, or on the option's
    /// field for a value out of its range.
    pub fn from_name(name: &str) -> Result<Self> {
        let mut words = name.split('+');
        let preset = words.next().unwrap_or_default();
        let mut m = Self::preset(crate::choice::parse::<ModelPreset>(preset)?);
        for word in words {
            let bad = || {
                Error::out_of_range(
                    "model",
                    name,
                    format!(
                        "a preset ({}) and +key=value changes, keys {}",
                        ModelPreset::names().collect::<Vec<_>>().join(", "),
                        MODEL_CHANGES.join(", ")
                    ),
                )
            };
            let (key, value) = word.split_once('=').ok_or_else(bad)?;
            let length = |v: &str| -> Result<Option<f64>> {
                if v == "none" {
                    Ok(None)
                } else {
                    v.parse().map(Some).map_err(|_| bad())
                }
            };
            match key {
                "alignment" => m.alignment = crate::choice::parse(value)?,
                "cap" => m.step_cap = length(value)?,
                "settle-with-dog" => m.settle_with_dog = value.parse().map_err(|_| bad())?,
                "floor" => m.distance_floor = length(value)?,
                "sign" => m.alignment_sign = value.parse().map_err(|_| bad())?,
                "range" => m.flight_range = length(value)?,
                _ => return Err(bad()),
            }
        }
        m.validate()?;
        Ok(m)
    }

    /// The preset this option set equals, if any.
    #[must_use]
    pub fn as_preset(&self) -> Option<ModelPreset> {
        ModelPreset::ALL
            .iter()
            .copied()
            .find(|&p| Self::preset(p) == *self)
    }
}

/// The keys of the changes in a model name ([`ModelOptions::name`]), in the order it writes them.
pub const MODEL_CHANGES: [&str; 6] = [
    "alignment",
    "cap",
    "settle-with-dog",
    "floor",
    "sign",
    "range",
];

/// The options' name ([`ModelOptions::name`]).
impl std::fmt::Display for ModelOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl std::str::FromStr for ModelOptions {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        Self::from_name(s)
    }
}

/// Named model readings, selectable in the CLI (`--model`), the page and the experiments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ModelPreset {
    /// The literal reading (default).
    #[default]
    Paper,
    /// Raw-velocity alignment.
    Raw,
    /// Step length capped at [`DEFAULT_STEP_CAP`].
    Capped,
    /// Raw alignment and the step cap together.
    RawCapped,
    /// Two conventions of the public implementation `argyili/shepherding-public` (whether it is the paper's
    /// authors' code is not known): distance floor [`LAB_DISTANCE_FLOOR`] and alignment sign −1; the rest literal.
    Lab,
}

impl Choice for ModelPreset {
    const FIELD: &'static str = "model";
    const ALL: &'static [Self] = &[
        ModelPreset::Paper,
        ModelPreset::Raw,
        ModelPreset::Capped,
        ModelPreset::RawCapped,
        ModelPreset::Lab,
    ];

    fn name(self) -> &'static str {
        match self {
            ModelPreset::Paper => "paper",
            ModelPreset::Raw => "raw",
            ModelPreset::Capped => "capped",
            ModelPreset::RawCapped => "raw-capped",
            ModelPreset::Lab => "lab",
        }
    }
}

impl_choice!(serde: ModelPreset);

/// Where the dog starts: Table 1's fixed x_d\[0\], or a random start per seed.
///
/// Section 4 says the evaluation varies "the initial placements of the sheep and sheepdog", while Table 1 fixes
/// x_d\[0\] = (−30, 50). [`DogStart::Fixed`] (the default) is Table 1: the dog starts at `dog_start`.
/// [`DogStart::Random`] draws x_d\[0\] **uniformly on the same disk as the sheep** (radius R_init around x_g,
/// eq. 27), by rejection from its own stream ([`crate::rng::Stream::DogStart`]), so the sheep placement is the
/// same draw as with the fixed start (only the settling, which feels the standing dog, differs). Why the disk
/// and not a random bearing on the circle through (−30, 50): the sheep's disk is centred on x_g and every law
/// of the model depends on distances only, so rotating the dog about x_g is, in distribution, the same
/// experiment as the fixed start; a random start must vary the distance too. Table 1's start lies inside the
/// disk (‖x_d\[0\] − x_g‖ = 58.3 < R_init in 22 of the 25 cells), so the disk keeps the dog among the flock as
/// the paper's own start does. The `dog_start` field is ignored when the start is random; the world reports
/// the drawn start as its `dog_start`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum DogStart {
    /// x_d\[0\] = `dog_start` (Table 1: (−30, 50)). Default.
    #[default]
    Fixed,
    /// x_d\[0\] uniform on the disk of eq. 27, drawn from the seed's own dog-start stream.
    Random,
}

impl Choice for DogStart {
    const FIELD: &'static str = "dog_start_mode";
    const ALL: &'static [Self] = &[DogStart::Fixed, DogStart::Random];

    fn name(self) -> &'static str {
        match self {
            DogStart::Fixed => "fixed",
            DogStart::Random => "random",
        }
    }
}

impl_choice!(serde: DogStart);

impl DogStart {
    /// Whether this is Table 1's fixed start (the default). The start mode is serialised only when it is
    /// random (`skip_serializing_if`), so the JSON of every configuration with the fixed start, and the
    /// `config_hash` of its runs, is what it was before the option existed.
    #[must_use]
    #[allow(clippy::trivially_copy_pass_by_ref)] // serde's skip_serializing_if passes a reference
    pub fn is_fixed(&self) -> bool {
        *self == DogStart::Fixed
    }
}

/// Every parameter of a simulation except the seed and the guidance method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// N: the number of sheep.
    #[serde(alias = "N")]
    pub n: usize,
    /// ρ: the initial density (sheep per unit area) of eq. 27.
    #[serde(alias = "rho")]
    pub density: f64,
    /// x_g: the destination.
    #[serde(alias = "x_g")]
    pub goal: DVec2,
    /// g_r: the destination radius.
    #[serde(alias = "g_r")]
    pub goal_radius: f64,
    /// r_d: the radius of the capture test, eq. 19.
    #[serde(alias = "r_d")]
    pub capture_radius: f64,
    /// T: the censoring time.
    #[serde(alias = "T")]
    pub max_steps: u32,
    /// x_d\[0\]: the dog's initial position.
    #[serde(alias = "x_d0")]
    pub dog_start: DVec2,
    /// Whether x_d\[0\] is `dog_start` or drawn per seed ([`DogStart`]; serialised only when random).
    #[serde(skip_serializing_if = "DogStart::is_fixed")]
    pub dog_start_mode: DogStart,
    /// r_s: the sheep interaction radius.
    #[serde(alias = "r_s")]
    pub interaction_radius: f64,
    /// K_s1: separation gain.
    #[serde(alias = "K_s1")]
    pub k_separation: f64,
    /// K_s2: alignment gain.
    #[serde(alias = "K_s2")]
    pub k_alignment: f64,
    /// K_s3: cohesion gain.
    #[serde(alias = "K_s3")]
    pub k_cohesion: f64,
    /// K_s4: flight (repulsion from the dog) gain.
    #[serde(alias = "K_s4")]
    pub k_flight: f64,
    /// K_d1: the dog's attraction to its target sheep.
    #[serde(alias = "K_d1")]
    pub k_attraction: f64,
    /// K_d2: the dog's repulsion from the nearest sheep.
    #[serde(alias = "K_d2")]
    pub k_repulsion: f64,
    /// K_d3: the dog's repulsion from the point it pushes the flock towards (x_g, eq. 14; x_πν, eq. 26).
    #[serde(alias = "K_d3")]
    pub k_goal_repulsion: f64,
    /// Steps of the sheep law after the random placement (section 4.1: 50).
    pub settling_steps: u32,
    /// The reading of the model.
    pub model: ModelOptions,
}

impl Default for Params {
    /// Table 1 of the paper, with N = 20 and ρ = 0.0012 (the paper's worked example).
    fn default() -> Self {
        Self {
            n: 20,
            density: 0.0012,
            goal: DVec2::new(0.0, 0.0),
            goal_radius: 20.0,
            capture_radius: 30.0,
            max_steps: 10_000,
            dog_start: DVec2::new(-30.0, 50.0),
            dog_start_mode: DogStart::Fixed,
            interaction_radius: 20.0,
            k_separation: 100.0,
            k_alignment: 0.5,
            k_cohesion: 2.0,
            k_flight: 500.0,
            k_attraction: 10.0,
            k_repulsion: 1000.0,
            k_goal_repulsion: 4.5,
            settling_steps: 50,
            model: ModelOptions::paper(),
        }
    }
}

fn check_nonneg(field: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && (0.0..=MAX_GAIN).contains(&v) {
        Ok(())
    } else {
        Err(Error::out_of_range(
            field,
            v,
            format!("a finite number in [0, {MAX_GAIN:e}]"),
        ))
    }
}

fn check_positive(field: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 && v <= MAX_GAIN {
        Ok(())
    } else {
        Err(Error::out_of_range(
            field,
            v,
            format!("a finite number in (0, {MAX_GAIN:e}]"),
        ))
    }
}

fn check_point(field: &'static str, p: DVec2) -> Result<()> {
    if p.is_finite() && p.abs().max_element() <= MAX_COORDINATE {
        Ok(())
    } else {
        Err(Error::out_of_range(
            field,
            format!("[{}, {}]", p.x, p.y),
            format!("finite coordinates within ±{MAX_COORDINATE:e}"),
        ))
    }
}

/// Checks a flock size against 1..=[`MAX_N`].
///
/// # Errors
/// [`Error::OutOfRange`] naming `n`.
pub fn validate_n(n: usize) -> Result<()> {
    if (1..=MAX_N).contains(&n) {
        Ok(())
    } else {
        Err(Error::out_of_range(
            "n",
            n,
            format!("an integer in 1..={MAX_N}"),
        ))
    }
}

/// Checks an initial density against [`MIN_DENSITY`]..=[`MAX_DENSITY`].
///
/// # Errors
/// [`Error::OutOfRange`] naming `density`.
pub fn validate_density(density: f64) -> Result<()> {
    if density.is_finite() && (MIN_DENSITY..=MAX_DENSITY).contains(&density) {
        Ok(())
    } else {
        Err(Error::out_of_range(
            "density",
            density,
            format!("a finite number in [{MIN_DENSITY:e}, {MAX_DENSITY}]"),
        ))
    }
}

impl Params {
    /// Table 1 with the given flock size and density.
    #[must_use]
    pub fn with_flock(n: usize, density: f64) -> Self {
        Self {
            n,
            density,
            ..Self::default()
        }
    }

    /// R_init = √(N / (π ρ)) (eq. 27): the radius of the disk the sheep are placed on.
    #[must_use]
    pub fn initial_radius(&self) -> f64 {
        initial_radius(self.n, self.density)
    }

    /// Checks every field against its allowed range.
    ///
    /// # Errors
    /// The first offending field, as [`Error::OutOfRange`] with its name and range.
    pub fn validate(&self) -> Result<()> {
        validate_n(self.n)?;
        validate_density(self.density)?;
        self.validate_dynamics()
    }

    /// Checks every field except `n` and `density` (used where the flock is given explicitly, as in `step`).
    ///
    /// # Errors
    /// The first offending field, as [`Error::OutOfRange`] with its name and range.
    pub fn validate_dynamics(&self) -> Result<()> {
        check_point("goal", self.goal)?;
        check_point("dog_start", self.dog_start)?;
        check_nonneg("goal_radius", self.goal_radius)?;
        check_nonneg("capture_radius", self.capture_radius)?;
        check_nonneg("interaction_radius", self.interaction_radius)?;
        check_nonneg("k_separation", self.k_separation)?;
        check_nonneg("k_alignment", self.k_alignment)?;
        check_nonneg("k_cohesion", self.k_cohesion)?;
        check_nonneg("k_flight", self.k_flight)?;
        check_nonneg("k_attraction", self.k_attraction)?;
        check_nonneg("k_repulsion", self.k_repulsion)?;
        check_nonneg("k_goal_repulsion", self.k_goal_repulsion)?;
        if self.max_steps == 0 || self.max_steps > MAX_T {
            return Err(Error::out_of_range(
                "max_steps",
                self.max_steps,
                format!("an integer in 1..={MAX_T}"),
            ));
        }
        if self.settling_steps > MAX_SETTLING_STEPS {
            return Err(Error::out_of_range(
                "settling_steps",
                self.settling_steps,
                format!("an integer in 0..={MAX_SETTLING_STEPS}"),
            ));
        }
        self.model.validate()
    }
}

/// R_init = √(N / (π ρ)) (eq. 27).
#[must_use]
pub fn initial_radius(n: usize, density: f64) -> f64 {
    (n as f64 / (std::f64::consts::PI * density)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_table_1() {
        let p = Params::default();
        assert_eq!(p.goal, DVec2::ZERO);
        assert_eq!(p.goal_radius, 20.0);
        assert_eq!(p.capture_radius, 30.0);
        assert_eq!(p.max_steps, 10_000);
        assert_eq!(p.dog_start, DVec2::new(-30.0, 50.0));
        assert_eq!(p.dog_start_mode, DogStart::Fixed);
        assert_eq!(p.interaction_radius, 20.0);
        assert_eq!(
            (p.k_separation, p.k_alignment, p.k_cohesion, p.k_flight),
            (100.0, 0.5, 2.0, 500.0)
        );
        assert_eq!(
            (p.k_attraction, p.k_repulsion, p.k_goal_repulsion),
            (10.0, 1000.0, 4.5)
        );
        assert_eq!(p.settling_steps, 50);
        assert_eq!(p.model, ModelOptions::paper());
        assert!(p.validate().is_ok());
    }

    #[test]
    fn table_2_initial_radii() {
        // Table 2 of the paper, row by row (ρ), columns N = 10 … 50, to its printed 4 significant figures.
        let table = [
            (0.0006, [72.84, 103.0, 126.2, 145.7, 162.9]),
            (0.0008, [63.08, 89.21, 109.3, 126.2, 141.0]),
            (0.0010, [56.42, 79.79, 97.72, 112.8, 126.2]),
            (0.0012, [51.50, 72.84, 89.21, 103.0, 115.2]),
            (0.0014, [47.68, 67.43, 82.59, 95.47, 106.6]),
        ];
        for (rho, row) in table {
            for (n, printed) in [10, 20, 30, 40, 50].into_iter().zip(row) {
                let got = initial_radius(n, rho);
                if (n, rho) == (40, 0.0014) {
                    // The paper's one slip: eq. 27 gives 95.37, the table prints 95.47.
                    assert!((got - 95.37).abs() < 0.005, "{got}");
                    continue;
                }
                assert!(
                    (got - printed).abs() / printed < 5e-4,
                    "N={n} rho={rho}: {got} vs {printed}"
                );
            }
        }
    }

    #[test]
    fn validation_names_the_field() {
        let bad = |f: fn(&mut Params), field: &str| {
            let mut p = Params::default();
            f(&mut p);
            match p.validate() {
                Err(Error::OutOfRange { field: got, .. }) => assert_eq!(got, field),
                other => panic!("expected an error on {field}, got {other:?}"),
            }
        };
        bad(|p| p.n = 0, "n");
        bad(|p| p.n = MAX_N + 1, "n");
        bad(|p| p.density = 0.0, "density");
        bad(|p| p.density = -1.0, "density");
        bad(|p| p.density = f64::NAN, "density");
        bad(|p| p.density = f64::INFINITY, "density");
        bad(|p| p.k_flight = -1.0, "k_flight");
        bad(|p| p.k_separation = f64::NAN, "k_separation");
        bad(
            |p| p.interaction_radius = f64::INFINITY,
            "interaction_radius",
        );
        bad(|p| p.goal_radius = -0.5, "goal_radius");
        bad(|p| p.max_steps = 0, "max_steps");
        bad(|p| p.max_steps = MAX_T + 1, "max_steps");
        bad(|p| p.dog_start = DVec2::new(f64::NAN, 0.0), "dog_start");
        bad(|p| p.model.step_cap = Some(0.0), "step_cap");
        bad(|p| p.model.distance_floor = Some(0.0), "distance_floor");
        bad(|p| p.model.distance_floor = Some(-3.0), "distance_floor");
        bad(
            |p| p.model.distance_floor = Some(f64::NAN),
            "distance_floor",
        );
        bad(
            |p| p.model.distance_floor = Some(f64::INFINITY),
            "distance_floor",
        );
        bad(|p| p.model.alignment_sign = 0.0, "alignment_sign");
        bad(|p| p.model.alignment_sign = 0.5, "alignment_sign");
        bad(|p| p.model.alignment_sign = f64::NAN, "alignment_sign");
        bad(|p| p.model.flight_range = Some(0.0), "flight_range");
        bad(|p| p.model.flight_range = Some(f64::NAN), "flight_range");
    }

    #[test]
    fn model_names_round_trip() {
        for &p in ModelPreset::ALL {
            assert_eq!(ModelOptions::preset(p).name(), p.name());
            assert_eq!(
                ModelOptions::from_name(p.name()).unwrap(),
                ModelOptions::preset(p)
            );
        }
        let lab = ModelOptions::preset(ModelPreset::Lab);
        let cases = [
            (
                ModelOptions {
                    flight_range: Some(20.0),
                    ..lab
                },
                "lab+range=20",
            ),
            (
                ModelOptions {
                    alignment_sign: 1.0,
                    ..lab
                },
                "paper+floor=3",
            ),
            (
                ModelOptions {
                    distance_floor: Some(0.5),
                    step_cap: Some(2.5),
                    settle_with_dog: false,
                    ..lab
                },
                "lab+cap=2.5+settle-with-dog=false+floor=0.5",
            ),
            (
                ModelOptions {
                    distance_floor: None,
                    ..lab
                },
                "paper+sign=-1",
            ),
        ];
        for (m, name) in cases {
            assert_eq!(m.name(), name);
            assert_eq!(m.to_string(), name);
            assert_eq!(name.parse::<ModelOptions>().unwrap(), m);
        }
        // Any spelling of the same options reads back to them (and to the canonical name).
        let m: ModelOptions = "paper+floor=3+sign=-1".parse().unwrap();
        assert_eq!(m, lab);
        assert_eq!(m.name(), "lab");
        let m: ModelOptions = "lab+floor=none+floor=3".parse().unwrap();
        assert_eq!(m, lab);
        for (bad, field) in [
            ("literal", "invalid model = literal: must be one of paper"),
            ("lab+floor", "invalid model = lab+floor"),
            ("lab+wind=3", "invalid model = lab+wind=3"),
            ("lab+floor=x", "invalid model = lab+floor=x"),
            ("lab+floor=0", "invalid distance_floor = 0"),
            ("lab+sign=2", "invalid alignment_sign = 2"),
            ("lab+range=-1", "invalid flight_range = -1"),
            ("lab+alignment=up", "invalid alignment = up"),
        ] {
            let e = ModelOptions::from_name(bad).unwrap_err().to_string();
            assert!(e.starts_with(field), "{bad}: {e}");
        }
        // Equality is by bits, so options are a key.
        use std::collections::HashSet;
        let set: HashSet<ModelOptions> = ModelPreset::ALL
            .iter()
            .map(|&p| ModelOptions::preset(p))
            .chain([lab])
            .collect();
        assert_eq!(set.len(), ModelPreset::ALL.len());
    }

    #[test]
    fn flight_range_in_json() {
        let m: ModelOptions = serde_json::from_str(r#"{"flight_range": 20}"#).unwrap();
        assert_eq!(m.flight_range, Some(20.0));
        let m: ModelOptions = serde_json::from_str(r#"{"flight_range": null}"#).unwrap();
        assert_eq!(m, ModelOptions::paper());
        for json in [
            r#"{"flight_range": 0}"#,
            r#"{"flight_range": -20}"#,
            r#"{"flight_range": "20"}"#,
            r#"{"flight_range": 1e10}"#,
        ] {
            let e = serde_json::from_str::<ModelOptions>(json).unwrap_err();
            assert!(e.to_string().contains("flight_range"), "{json}: {e}");
        }
    }

    #[test]
    fn lab_options_in_json() {
        let m: ModelOptions =
            serde_json::from_str(r#"{"distance_floor": 3, "alignment_sign": -1}"#).unwrap();
        assert_eq!(m, ModelOptions::preset(ModelPreset::Lab));
        assert_eq!(m.as_preset(), Some(ModelPreset::Lab));
        let m: ModelOptions =
            serde_json::from_str(r#"{"distance_floor": null, "alignment_sign": 1.0}"#).unwrap();
        assert_eq!(m, ModelOptions::paper());
        let m: ModelOptions = serde_json::from_str(r#"{"distance_floor": 0.25}"#).unwrap();
        assert_eq!(m.distance_floor, Some(0.25));
        for (json, field) in [
            (r#"{"alignment_sign": 0}"#, "alignment_sign"),
            (r#"{"alignment_sign": 2}"#, "alignment_sign"),
            (r#"{"alignment_sign": "minus"}"#, "alignment_sign"),
            (r#"{"alignment_sign": null}"#, "alignment_sign"),
            (r#"{"distance_floor": 0}"#, "distance_floor"),
            (r#"{"distance_floor": -1}"#, "distance_floor"),
            (r#"{"distance_floor": "3"}"#, "distance_floor"),
        ] {
            let e = serde_json::from_str::<ModelOptions>(json).unwrap_err();
            assert!(e.to_string().contains(field), "{json}: {e}");
        }
        let round: ModelOptions = serde_json::from_str(
            &serde_json::to_string(&ModelOptions::preset(ModelPreset::Lab)).unwrap(),
        )
        .unwrap();
        assert_eq!(round, ModelOptions::preset(ModelPreset::Lab));
    }

    #[test]
    fn json_overrides_and_aliases() {
        let p: Params =
            serde_json::from_str(r#"{"K_s1": 50, "rho": 0.001, "model": {"alignment": "raw"}}"#)
                .unwrap();
        assert_eq!(p.k_separation, 50.0);
        assert_eq!(p.density, 0.001);
        assert_eq!(p.model.alignment, Alignment::Raw);
        assert_eq!(p.k_flight, 500.0);
        assert!(serde_json::from_str::<Params>(r#"{"k_seperation": 1}"#).is_err());
        let round: Params =
            serde_json::from_str(&serde_json::to_string(&Params::default()).unwrap()).unwrap();
        assert_eq!(round, Params::default());
    }

    #[test]
    fn presets_round_trip() {
        crate::choice::assert_serde_names::<ModelPreset>();
        crate::choice::assert_serde_names::<Alignment>();
        crate::choice::assert_serde_names::<DogStart>();
        for &p in ModelPreset::ALL {
            assert_eq!(ModelOptions::preset(p).as_preset(), Some(p));
        }
        let e = "literal".parse::<ModelPreset>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid model = literal: must be one of paper, raw, capped, raw-capped, lab"
        );
    }
}
