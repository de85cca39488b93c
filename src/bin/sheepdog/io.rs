//! Shared CLI plumbing: reading JSON from a file or stdin, the common parameter flags, and errors as strings.

use std::io::Read;
use std::path::{Path, PathBuf};

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::Args;
use sheepdog::params::{Alignment, ModelOptions, ModelPreset, Params};
use sheepdog::Choice;

/// The value parser of a core [`Choice`]: exactly its names, listed in `--help` and in the error for any other
/// value.
pub fn choice<T: Choice + Clone + Send + Sync>() -> impl TypedValueParser<Value = T> {
    PossibleValuesParser::new(T::names()).try_map(|name| sheepdog::choice::parse::<T>(&name))
}

/// Reads a whole file, or stdin when `path` is `None` or `-`.
pub fn read_input(path: Option<&Path>) -> Result<String, String> {
    match path {
        Some(p) if p != Path::new("-") => {
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))
        }
        _ => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| format!("cannot read stdin: {e}"))?;
            Ok(s)
        }
    }
}

/// Parses JSON into `T`, naming the source in the error.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str, source: &str) -> Result<T, String> {
    serde_json::from_str(text).map_err(|e| format!("{source}: invalid JSON: {e}"))
}

/// Writes `text` to `path`.
pub fn write_file(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The flags that set the flock, the parameters and the model reading; shared by every subcommand.
#[derive(Debug, Clone, Args)]
pub struct ParamArgs {
    /// N: the number of sheep.
    #[arg(long, default_value_t = 20)]
    pub n: usize,
    /// ρ: the initial density (R_init = sqrt(N / (π ρ))).
    #[arg(long, default_value_t = 0.0012, allow_negative_numbers = true)]
    pub rho: f64,
    /// A JSON file of parameter overrides (any subset of the Params fields; see the README).
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// The model reading: paper (literal), raw (raw-velocity alignment), capped (step cap 10), raw-capped.
    #[arg(long, default_value_t = ModelPreset::Paper, value_parser = choice::<ModelPreset>())]
    pub model: ModelPreset,
    /// Override the alignment reading of the preset.
    #[arg(long, value_parser = choice::<Alignment>())]
    pub alignment: Option<Alignment>,
    /// Override the step cap of the preset (a positive length; `none` removes it).
    #[arg(long, value_name = "LEN|none", allow_negative_numbers = true)]
    pub step_cap: Option<String>,
    /// Whether the standing dog repels the flock while it settles (paper: yes).
    #[arg(long, value_name = "BOOL")]
    pub settle_with_dog: Option<bool>,
    /// T: the censoring time.
    #[arg(long)]
    pub max_steps: Option<u32>,
}

impl ParamArgs {
    /// The validated parameters these flags describe.
    pub fn params(&self) -> Result<Params, String> {
        let mut p = match &self.params {
            Some(path) => {
                parse_json::<Params>(&read_input(Some(path))?, &path.display().to_string())?
            }
            None => Params::default(),
        };
        p.n = self.n;
        p.density = self.rho;
        if self.params.is_none() || self.model != ModelPreset::Paper {
            p.model = ModelOptions::preset(self.model);
        }
        if let Some(a) = self.alignment {
            p.model.alignment = a;
        }
        if let Some(cap) = &self.step_cap {
            p.model.step_cap = if cap == "none" {
                None
            } else {
                Some(cap.parse::<f64>().map_err(|_| {
                    format!("invalid --step-cap {cap:?}: expected a number or none")
                })?)
            };
        }
        if let Some(b) = self.settle_with_dog {
            p.model.settle_with_dog = b;
        }
        if let Some(t) = self.max_steps {
            p.max_steps = t;
        }
        p.validate().map_err(|e| e.to_string())?;
        Ok(p)
    }
}
