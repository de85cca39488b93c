//! The crate's one error type.
//!
//! Every fallible boundary (parameter validation, JSON input, route solvers, the CLI and the wasm bindings)
//! reports through [`Error`], whose messages name the offending field and the allowed range, so a user can fix
//! the input without reading the code. Bindings and the page never parse the message: [`Error::field`] is the
//! stable, machine-readable name of the field at fault.

use thiserror::Error as ThisError;

/// Everything that can go wrong when building or running a simulation.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum Error {
    /// A named input lies outside its allowed range, or a named choice is unknown. This includes the limits
    /// of the route planner: more than [`crate::route::MAX_ROUTE_N`] (= [`crate::params::MAX_N`]) sheep is an
    /// error on `n`, and the exact solver beyond [`crate::route::MAX_EXACT_N`] sheep an error on `solver` (the
    /// choice to change, as the page shows it next to the solver menu).
    #[error("invalid {field} = {value}: must be {allowed}")]
    OutOfRange {
        /// The field's name as it appears in JSON, the CLI and the page.
        field: &'static str,
        /// The rejected value, as given.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The input is structurally wrong (lengths that disagree, an empty flock, a route that is not a
    /// permutation, a coordinate that is not finite …): no single field is at fault.
    #[error("invalid input: {0}")]
    Input(String),
}

impl Error {
    /// Builds an [`Error::OutOfRange`] from any displayable value.
    #[must_use]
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

    /// The field at fault (`n`, `density`, `solver`, `iterations`, …), if a single field is; a stable code for
    /// bindings and the page, which must never parse the message.
    #[must_use]
    pub fn field(&self) -> Option<&'static str> {
        match self {
            Error::OutOfRange { field, .. } => Some(field),
            Error::Input(_) => None,
        }
    }
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_is_the_out_of_range_field() {
        let e = Error::out_of_range("n", 0, "an integer in 1..=20000");
        assert_eq!(e.field(), Some("n"));
        assert_eq!(
            e.to_string(),
            "invalid n = 0: must be an integer in 1..=20000"
        );
        assert_eq!(Error::Input("the flock is empty".into()).field(), None);
    }
}
