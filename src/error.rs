//! The crate's one error type.
//!
//! Every fallible boundary (parameter validation, JSON input, route solvers, the CLI and the wasm bindings)
//! reports through [`Error`], whose messages name the offending field and the allowed range, so a user can fix
//! the input without reading the code.

use thiserror::Error as ThisError;

/// Everything that can go wrong when building or running a simulation.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum Error {
    /// A named parameter lies outside its allowed range.
    #[error("invalid {field} = {value}: must be {allowed}")]
    OutOfRange {
        /// The parameter's name as it appears in JSON, the CLI and the page.
        field: &'static str,
        /// The rejected value, as given.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The input is structurally wrong (lengths that disagree, an empty flock, malformed JSON …).
    #[error("invalid input: {0}")]
    Input(String),
    /// A route solver was asked for an instance it cannot handle (e.g. Held–Karp beyond its size limit).
    #[error("route solver: {0}")]
    Solver(String),
}

impl Error {
    /// Builds an [`Error::OutOfRange`] from any displayable value.
    pub fn out_of_range(
        field: &'static str,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        Error::OutOfRange {
            field,
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
