//! Who wrote a run: the producer identity every row of the runs CSV carries (`version`, `config_hash`).
//!
//! A row's results are a pure function of its cell, its trial and the settings of the sweep that ran it, under
//! one version of the code. The configuration columns name the settings a user chooses (model reading, options,
//! T, RLS iterations, base seed), but not the ones fixed in the code (the gains and radii of Table 1, the
//! settling steps, a solver's default budget); and no column names the code. So every row also carries its
//! **producer** ([`Producer`]):
//!
//! * `version`: the crate version that wrote it ([`VERSION`], `CARGO_PKG_VERSION`);
//! * `config_hash`: [`ConfigHash`], FNV-1a 64 over the JSON of [`Settings`] (everything that changes a run's
//!   result besides its cell and trial), as 16 lowercase hex digits.
//!
//! The exact hashed content, the hash function and the rules (what it covers and why, what bumps the version)
//! are written down in [`super::record`]'s documentation, with the CSV columns. `sheepdog sweep` refuses to
//! resume a file whose rows have another producer or configuration, `sheepdog merge` refuses shards that
//! disagree, and `sheepdog report` refuses to mix them ([`differences`] names what differs).

use std::fmt;
use std::hash::Hasher;

use serde::Serialize;

use super::grid::{Config, SweepMethod, Team};
use super::record::{config_fields, HEADER};
use crate::choice::Choice;
use crate::guidance::Method;
use crate::params::Params;

/// The crate version, as every row records it (`version`).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// FNV-1a 64 of `bytes`: offset basis 0xcbf29ce484222325, prime 0x100000001b3, byte by byte (the `fnv`
/// crate's `FnvHasher`; the same on every target).
#[must_use]
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h = fnv::FnvHasher::default();
    h.write(bytes);
    h.finish()
}

/// The hash of a configuration's [`Settings`]: written as exactly 16 lowercase hex digits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ConfigHash(pub u64);

impl fmt::Display for ConfigHash {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:016x}", self.0)
    }
}

impl std::str::FromStr for ConfigHash {
    type Err = String;

    /// Exactly 16 lowercase hex digits (what [`fmt::Display`] writes, so a file round-trips byte for byte).
    fn from_str(s: &str) -> Result<Self, String> {
        let hex = s.len() == 16 && s.bytes().all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f'));
        if !hex {
            return Err(format!(
                "invalid config_hash {s:?}: expected 16 lowercase hex digits"
            ));
        }
        u64::from_str_radix(s, 16)
            .map(ConfigHash)
            .map_err(|e| e.to_string())
    }
}

/// Everything a sweep's runs depend on besides their cell (N, ρ) and trial: what `config_hash` hashes.
///
/// Built from the [`Config`] alone ([`Settings::of`]), so whatever a configuration resolves to is covered: a
/// field added to [`Config`], to [`Params`] (with its `ModelOptions`) or to a [`Method`] (a solver's budget, an
/// option of the proposed method) is serialised, hence hashed, without any change here.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Settings {
    /// The configuration, every field (`model`, `options`, `max_steps`, `iterations`, `base_seed`, …).
    pub config: Config,
    /// The parameters every run of the sweep starts from ([`Config::params`]: Table 1, the model reading's
    /// options, T), with `n` = 0 and `density` = 0: those are the row's cell, in its own columns.
    pub params: Params,
    /// The guidance every method a runs CSV can name gets under this configuration ([`SweepMethod::ALL`] with
    /// the configuration's RLS iterations, through [`Config::method`]): each solver with its budget (RLS
    /// iterations, two-opt restarts) and the proposed method's options. The re-planning methods (`replan-*`) are
    /// listed only when the configuration re-plans (its re-planning settings are not
    /// [`crate::guidance::ReplanOptions::NEVER`]): a sweep without a trigger cannot run them, so a
    /// configuration without re-planning hashes what it hashed before they existed. Strömbom's dog
    /// (`strombom`) is never listed: a sweep runs it with its default parameters only, which are the code's
    /// (as Table 1's gains are, covered by `version`), so every configuration keeps the hash it had before the
    /// method existed, and a `strombom` row carries the hash of the FAT and proposed rows beside it.
    pub methods: Vec<Method>,
}

impl Settings {
    /// The settings of `config` (one dog).
    #[must_use]
    pub fn of(config: &Config) -> Self {
        Self::of_team(config, Team::ONE)
    }

    /// The settings of `config` with the team `team` (issue 25): `params` gains M and the flight combine where
    /// M > 1 (`dogs` and `flight_combine` of [`Params`], serialised only where they differ from one dog), so a
    /// one-dog run hashes what it hashed before several dogs existed. FAT's target rule is not hashed: like the
    /// method, it is the row's own column (`fat_dogs`).
    #[must_use]
    pub fn of_team(config: &Config, team: Team) -> Self {
        Self {
            config: *config,
            params: config.team_params(0, 0.0, team.hashed()),
            methods: SweepMethod::ALL
                .iter()
                .filter(|m| !m.replans() || !config.replan.is_never())
                .filter(|m| **m != SweepMethod::Strombom)
                .map(|m| config.method(&m.with_iterations(config.iterations)))
                .collect(),
        }
    }

    /// The canonical serialisation that is hashed: `serde_json::to_string` (fields in declaration order, no
    /// whitespace, floats in their shortest round-trip form, `u64` exactly).
    #[must_use]
    pub fn canonical_json(&self) -> String {
        serde_json::to_string(self).expect("the settings serialise (no maps with non-string keys)")
    }

    /// FNV-1a 64 ([`fnv1a64`]) of [`Settings::canonical_json`].
    #[must_use]
    pub fn hash(&self) -> ConfigHash {
        ConfigHash(fnv1a64(self.canonical_json().as_bytes()))
    }
}

/// Who wrote a row: the crate version and the hash of its configuration's settings.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Producer {
    /// The crate version (`version`).
    pub version: String,
    /// The settings' hash (`config_hash`).
    pub config_hash: ConfigHash,
}

impl Producer {
    /// This code, running `config` with one dog: [`VERSION`] and [`Config::hash`].
    #[must_use]
    pub fn of(config: &Config) -> Self {
        Self::of_team(config, Team::ONE)
    }

    /// This code, running `config` with the team `team`: [`VERSION`] and the hash of
    /// [`Settings::of_team`].
    #[must_use]
    pub fn of_team(config: &Config, team: Team) -> Self {
        Self {
            version: VERSION.to_string(),
            config_hash: Settings::of_team(config, team).hash(),
        }
    }
}

/// One setting on which two rows (or a row and a sweep) disagree.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Difference {
    /// The column: a configuration column of [`HEADER`], `version` or `config_hash`.
    pub setting: &'static str,
    /// Its value on one side…
    pub this: String,
    /// …and on the other.
    pub other: String,
}

/// How two identities (a configuration and its producer) differ: the configuration columns and `version` that
/// differ, or, when those all agree, `config_hash` alone (a setting outside the columns differs: code with
/// other defaults). Empty if they are the same.
#[must_use]
pub fn differences(this: (&Config, &Producer), other: (&Config, &Producer)) -> Vec<Difference> {
    let (a, b) = (config_fields(this.0), config_fields(other.0));
    let mut out: Vec<Difference> = HEADER
        .iter()
        .zip(a.into_iter().zip(b))
        .filter(|(_, (x, y))| x != y)
        .map(|(&setting, (this, other))| Difference {
            setting,
            this,
            other,
        })
        .collect();
    if this.1.version != other.1.version {
        out.push(Difference {
            setting: "version",
            this: this.1.version.clone(),
            other: other.1.version.clone(),
        });
    }
    if out.is_empty() && this.1.config_hash != other.1.config_hash {
        out.push(Difference {
            setting: "config_hash",
            this: this.1.config_hash.to_string(),
            other: other.1.config_hash.to_string(),
        });
    }
    out
}

/// What a list of [`differences`] amounts to, for messages: `another version of sheepdog` when only the version
/// (and so perhaps the hash) differs, `another configuration` otherwise.
#[must_use]
pub fn kind(diffs: &[Difference]) -> &'static str {
    if diffs.iter().all(|d| d.setting == "version") {
        "another version of sheepdog"
    } else {
        "another configuration"
    }
}

/// The differences in words: `model raw (other: paper), max_steps 2000 (other: 10000)`, with `other` naming
/// the other side; a lone `config_hash` difference says what it means.
#[must_use]
pub fn describe(diffs: &[Difference], other: &str) -> String {
    let mut text: Vec<String> = diffs
        .iter()
        .map(|d| format!("{} {} ({other}: {})", d.setting, d.this, d.other))
        .collect();
    if diffs.len() == 1 && diffs[0].setting == "config_hash" {
        text.push(
            "the configuration columns agree, so a setting outside them differs (code with other defaults)"
                .into(),
        );
    }
    text.join(", ")
}

impl Config {
    /// The [`Settings`] of this configuration.
    #[must_use]
    pub fn settings(&self) -> Settings {
        Settings::of(self)
    }

    /// The hash of this configuration's [`Settings`]: its rows' `config_hash`.
    #[must_use]
    pub fn hash(&self) -> ConfigHash {
        self.settings().hash()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::{ProposedOptions, ReplanFrom, ReplanOptions, SwitchRule};
    use crate::params::{DogStart, ModelOptions, ModelPreset};

    #[test]
    fn fnv1a64_is_the_published_function() {
        // The FNV reference test vectors (Fowler, Noll, Vo: "FNV-1a", 64 bit).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn hashes_print_and_parse_as_16_lowercase_hex_digits() {
        let h = ConfigHash(0x00ab_cdef_0123_4567);
        assert_eq!(h.to_string(), "00abcdef01234567");
        assert_eq!("00abcdef01234567".parse::<ConfigHash>().unwrap(), h);
        for bad in [
            "abcdef01234567",
            "00ABCDEF01234567",
            "00abcdef0123456g",
            "+0abcdef01234567",
            "",
        ] {
            assert!(bad.parse::<ConfigHash>().is_err(), "{bad}");
        }
    }

    #[test]
    fn the_settings_cover_the_resolved_parameters_and_every_solver_budget() {
        let json = Config::default().settings().canonical_json();
        for needle in [
            r#""config":{"model":"paper","options":{"switch":"all-joined","nearest":"gathered"},"max_steps":10000,"#,
            r#""params":{"n":0,"density":0.0,"#,
            r#""k_separation":100.0,"#,
            r#""settling_steps":50,"#,
            r#""model":{"alignment":"unit","step_cap":null,"settle_with_dog":true}"#,
            r#"{"method":"fat"}"#,
            r#""solver":{"solver":"rls","operator":"reverse","iterations":10000}"#,
            r#""solver":{"solver":"two-opt","restarts":"#,
        ] {
            assert!(json.contains(needle), "{needle} not in {json}");
        }
        // Every setting a user can choose changes the hash; the cell does not enter it.
        let c = Config::default();
        let others = [
            Config {
                model: ModelOptions::preset(ModelPreset::Raw),
                ..c
            },
            Config {
                options: ProposedOptions {
                    switch: SwitchRule::Pseudocode,
                    ..c.options
                },
                ..c
            },
            Config {
                max_steps: 9_999,
                ..c
            },
            Config {
                iterations: 9_999,
                ..c
            },
            Config { base_seed: 2, ..c },
        ];
        for o in others {
            assert_ne!(o.hash(), c.hash(), "{o}");
        }
        assert_eq!(c.hash(), Config::default().hash());
    }

    #[test]
    fn fixed_start_and_no_replanning_leave_the_identity_as_it_was_before_they_existed() {
        // The settings of a configuration with Table 1's dog start and no re-planning are the JSON (and so the
        // hash) they were before either setting existed: no `dog_start` in the configuration, no
        // `dog_start_mode` in the parameters, no `replan` and no `replan-*` method.
        let c = Config::default();
        let json = c.settings().canonical_json();
        for absent in [r#""dog_start":""#, "dog_start_mode", "replan"] {
            assert!(!json.contains(absent), "{absent} in {json}");
        }
        assert_eq!(c.hash(), ConfigHash(0x113d_2d28_14f2_1cde));
        for model in [ModelPreset::Raw, ModelPreset::Lab] {
            let json = Config {
                model: ModelOptions::preset(model),
                ..c
            }
            .settings()
            .canonical_json();
            assert!(!json.contains("dog_start_mode") && !json.contains("replan"));
        }
        // A random start, each trigger and the path's start enter it where they are set, each on its own.
        let random = Config {
            dog_start: DogStart::Random,
            ..c
        };
        let json = random.settings().canonical_json();
        assert!(
            json.contains(r#""base_seed":1,"dog_start":"random"}"#),
            "{json}"
        );
        assert!(json.contains(r#""dog_start_mode":"random""#), "{json}");
        assert!(!json.contains("replan"), "{json}");
        let replanning = Config {
            replan: ReplanOptions::recommended(),
            ..c
        };
        let json = replanning.settings().canonical_json();
        assert!(
            json.contains(r#""replan":{"every":100,"drift":20.0,"from":"destination"}"#),
            "{json}"
        );
        assert!(json.contains(r#"{"method":"replan","solver":"#), "{json}");
        assert!(!json.contains("dog_start_mode"), "{json}");
        let r = ReplanOptions::NEVER;
        let others = [
            random,
            replanning,
            Config {
                replan: ReplanOptions {
                    every: Some(100),
                    ..r
                },
                ..c
            },
            Config {
                replan: ReplanOptions {
                    drift: Some(20.0),
                    ..r
                },
                ..c
            },
            Config {
                replan: ReplanOptions {
                    from: ReplanFrom::Destination,
                    ..r
                },
                ..c
            },
        ];
        let mut hashes: Vec<ConfigHash> = others.iter().map(Config::hash).collect();
        hashes.push(c.hash());
        hashes.sort();
        hashes.dedup();
        assert_eq!(
            hashes.len(),
            others.len() + 1,
            "every setting changes the hash"
        );
    }

    #[test]
    fn differences_name_the_columns_then_the_version_then_the_hash() {
        let c = Config::default();
        let p = Producer::of(&c);
        assert!(differences((&c, &p), (&c, &p)).is_empty());
        let raw = Config {
            model: ModelOptions::preset(ModelPreset::Raw),
            max_steps: 2000,
            ..c
        };
        let d = differences((&raw, &Producer::of(&raw)), (&c, &p));
        assert_eq!(kind(&d), "another configuration");
        assert_eq!(
            describe(&d, "the flags"),
            "model raw (the flags: paper), max_steps 2000 (the flags: 10000)"
        );
        let old = Producer {
            version: "0.0.9".into(),
            config_hash: ConfigHash(1),
        };
        let d = differences((&c, &old), (&c, &p));
        assert_eq!(kind(&d), "another version of sheepdog");
        assert_eq!(
            describe(&d, "this sweep"),
            format!("version 0.0.9 (this sweep: {VERSION})")
        );
        let d = differences(
            (
                &c,
                &Producer {
                    config_hash: ConfigHash(1),
                    ..p.clone()
                },
            ),
            (&c, &p),
        );
        assert_eq!(d.len(), 1);
        assert!(describe(&d, "x").starts_with("config_hash 0000000000000001 (x: "));
        assert!(describe(&d, "x").ends_with("(code with other defaults)"));
    }
}
