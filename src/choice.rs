//! Named options: one set of names per closed choice, shared by JSON, the CLI, the URL, the page and errors.
//!
//! Every option with a fixed set of values (the model preset, the alignment reading, the switch rule, the
//! nearest-sheep scope, the RLS operator, the route solver and its family, the method kind, the phase and the
//! outcome kind) implements [`Choice`]: a field name ([`Choice::FIELD`]), every value in a documented order
//! ([`Choice::ALL`]) and one name per value ([`Choice::name`]). Everything else is derived from those three,
//! so a name is written exactly once:
//! * [`parse`] (and each type's `FromStr`) accepts exactly the names, and refuses anything else with an
//!   [`Error::OutOfRange`] naming the field and listing the choices;
//! * `Display` prints the name;
//! * serde writes and reads the name (for the unit-like choices; [`crate::route::Solver`] keeps its JSON object
//!   form, whose solver names are its `Choice` names only for the named defaults);
//! * [`Choice::names`] lists the names, for the CLI's value parsers (and `--help`) and the wasm layer's exports.

use crate::error::{Error, Result};

/// A closed set of named values.
pub trait Choice: Copy + PartialEq + Sized + 'static {
    /// The option's field name as JSON, the CLI, the URL and errors spell it (e.g. `"switch"`).
    const FIELD: &'static str;

    /// Every value, in a fixed, documented order.
    const ALL: &'static [Self];

    /// The value's name (lower case, words joined by `-`).
    #[must_use]
    fn name(self) -> &'static str;

    /// Every value's name, in the order of [`Choice::ALL`].
    fn names() -> impl ExactSizeIterator<Item = &'static str> + Clone {
        Self::ALL.iter().map(|c| c.name())
    }

    /// The value's position in [`Choice::ALL`] (a stable small code, e.g. for the wasm layer's exports).
    #[must_use]
    fn index(self) -> usize {
        Self::ALL
            .iter()
            .position(|&c| c == self)
            .expect("ALL lists every value")
    }
}

/// The value of `T` named `name`.
///
/// # Errors
/// [`Error::OutOfRange`] naming [`Choice::FIELD`], with the choices listed ([`one_of`]).
pub fn parse<T: Choice>(name: &str) -> Result<T> {
    T::ALL
        .iter()
        .copied()
        .find(|c| c.name() == name)
        .ok_or_else(|| Error::out_of_range(T::FIELD, name, one_of::<T>()))
}

/// `"one of a, b, c"`: the allowed values of `T`, as [`Error::OutOfRange`] words them.
#[must_use]
pub fn one_of<T: Choice>() -> String {
    format!("one of {}", T::names().collect::<Vec<_>>().join(", "))
}

/// The serde visitor of a [`Choice`]: a string that [`parse`]s.
pub(crate) struct Visitor<T>(pub(crate) std::marker::PhantomData<T>);

impl<T: Choice> serde::de::Visitor<'_> for Visitor<T> {
    type Value = T;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", T::FIELD, one_of::<T>())
    }

    fn visit_str<E: serde::de::Error>(self, v: &str) -> std::result::Result<T, E> {
        parse(v).map_err(E::custom)
    }
}

/// `FromStr` and `Display` through [`Choice`] for each type listed; with `serde`, also `Serialize` and
/// `Deserialize` as the name.
macro_rules! impl_choice {
    (serde: $($t:ty),+ $(,)?) => {$(
        $crate::choice::impl_choice!($t);

        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                s.serialize_str($crate::choice::Choice::name(*self))
            }
        }

        impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
                d.deserialize_str($crate::choice::Visitor::<$t>(std::marker::PhantomData))
            }
        }
    )+};
    ($($t:ty),+ $(,)?) => {$(
        impl std::str::FromStr for $t {
            type Err = $crate::error::Error;
            fn from_str(s: &str) -> $crate::error::Result<Self> {
                $crate::choice::parse(s)
            }
        }

        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str($crate::choice::Choice::name(*self))
            }
        }
    )+};
}
pub(crate) use impl_choice;

/// Checks a [`Choice`]'s contract: every name parses back to its value, names are distinct and non-empty, and
/// an unknown name is an out-of-range error on the field listing every choice. Used by each choice's tests.
#[cfg(test)]
pub(crate) fn assert_round_trip<T: Choice + std::fmt::Debug + std::fmt::Display>() {
    let names: Vec<_> = T::names().collect();
    assert_eq!(names.len(), T::ALL.len());
    for (i, &c) in T::ALL.iter().enumerate() {
        assert!(!c.name().is_empty());
        assert_eq!(parse::<T>(c.name()).unwrap(), c);
        assert_eq!(c.to_string(), c.name());
        assert_eq!(c.index(), i);
        assert!(
            !names[..i].contains(&c.name()),
            "{} is listed twice",
            c.name()
        );
    }
    let e = parse::<T>("no-such-value").unwrap_err();
    assert_eq!(e.field(), Some(T::FIELD));
    for name in names {
        assert!(e.to_string().contains(name), "{e}");
    }
}

/// As [`assert_round_trip`], and serde writes and reads exactly the names.
#[cfg(test)]
pub(crate) fn assert_serde_names<T>()
where
    T: Choice
        + std::fmt::Debug
        + std::fmt::Display
        + serde::Serialize
        + serde::de::DeserializeOwned,
{
    assert_round_trip::<T>();
    for &c in T::ALL {
        let json = serde_json::to_string(&c).unwrap();
        assert_eq!(json, format!("\"{}\"", c.name()));
        assert_eq!(serde_json::from_str::<T>(&json).unwrap(), c);
    }
    let e = serde_json::from_str::<T>("\"no-such-value\"").unwrap_err();
    assert!(e.to_string().contains(T::FIELD), "{e}");
}
