//! Crossing the boundary: JS values into core types, core values and errors out to JS.

use glam::DVec2;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::strict::{Path, Strict};
use crate::error::Error;
use crate::guidance::{Method, ReplanOptions};
use crate::params::Params;

/// An error on its way to JS, thrown by the generated glue as a JS `Error` whose `message` is the (English)
/// text, whose `field` property names the field at fault (`null` when no single field is), whose `code` says
/// what kind of error it is and whose `value` is the refused value as given (`null` when there is none), so
/// that the page can word the message in any language without reading the English one.
///
/// The codes: `out_of_range` (the core's [`Error::OutOfRange`]: `value` is refused for `field`), `input`
/// ([`Error::Input`]: the input is structurally wrong), `shape` (a value that does not have the right shape
/// or type), `invalid` (a value the binding itself refuses, e.g. the sweep view's lists), `general` (nothing
/// the user typed: a missing browser feature, a conversion failure). Its `reason` (`null` when there is none)
/// says which of the code's messages applies when `field` alone does not: for `invalid`, what is wrong
/// (`whole`, `whole_list`, `decimal_list`, `steps`, `distance`, `replan_only`, `empty`, `twice`, `zero`,
/// `mismatch`, `no_trigger`; the page's catalogue words it as `error.invalid.<reason>`);
/// for an error shown on another control than the core's field (the sweep's `rho` for `density`), the core's
/// field.
///
/// The field is the core's [`Error::field`] (`n`, `density`, `seed`, `iterations`, `restarts`, `solver`,
/// `model`, …); for a value that does not even have the right shape, the innermost key it was found under
/// (`density` for `{density: "abc"}`), or else the name of the argument (`parameters`, `solver`, `method`,
/// `options`). The page maps the field to its form control and never reads the message.
#[derive(Debug)]
pub struct FieldError {
    message: String,
    field: Option<&'static str>,
    code: &'static str,
    value: Option<String>,
    reason: Option<&'static str>,
}

// The sweep view's and the workers' code (the `sweep-view` feature) is what uses most of these: the main view's
// lean module (`--no-default-features`) leaves it out.
#[cfg_attr(not(feature = "sweep-view"), allow(dead_code))]
impl FieldError {
    /// An error that concerns no single field.
    pub(crate) fn general(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            field: None,
            code: "general",
            value: None,
            reason: None,
        }
    }

    /// An error on `field`.
    pub(crate) fn on(field: &'static str, message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            field: Some(field),
            code: "invalid",
            value: None,
            reason: None,
        }
    }

    /// An `invalid` error on `field` for the refused text `value` (if one is), `reason` saying what is wrong
    /// with it (the page's catalogue words it as `error.invalid.<reason>`).
    pub(crate) fn refused(
        field: &'static str,
        reason: &'static str,
        value: Option<&str>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            value: value.map(str::to_string),
            reason: Some(reason),
            ..Self::on(field, message)
        }
    }

    /// This error reported on the form control `field` (a sweep's `rho` for the core's `density`), keeping the
    /// core's field as its reason, so the page still words it as the core's error.
    pub(crate) fn shown_on(mut self, field: &'static str) -> Self {
        if self.reason.is_none() {
            self.reason = self.field;
        }
        self.field = Some(field);
        self
    }

    /// The field at fault.
    pub(crate) fn field(&self) -> Option<&'static str> {
        self.field
    }

    /// The message.
    pub(crate) fn message(&self) -> &str {
        &self.message
    }

    /// The kind of error (`out_of_range`, `input`, `shape`, `invalid`, `general`).
    pub(crate) fn code(&self) -> &'static str {
        self.code
    }
}

impl From<Error> for FieldError {
    fn from(e: Error) -> Self {
        let (code, value) = match &e {
            Error::OutOfRange { value, .. } => ("out_of_range", Some(value.clone())),
            Error::Input(_) => ("input", None),
        };
        Self {
            message: e.to_string(),
            field: e.field(),
            code,
            value,
            reason: None,
        }
    }
}

impl From<FieldError> for JsValue {
    fn from(e: FieldError) -> Self {
        let error = js_sys::Error::new(&e.message);
        let field = e.field.map_or(JsValue::NULL, JsValue::from_str);
        // Setting a property on a fresh Error object cannot fail.
        let _ = js_sys::Reflect::set(&error, &JsValue::from_str("field"), &field);
        let value = e.value.as_deref().map_or(JsValue::NULL, JsValue::from_str);
        let _ = js_sys::Reflect::set(
            &error,
            &JsValue::from_str("code"),
            &JsValue::from_str(e.code),
        );
        let _ = js_sys::Reflect::set(&error, &JsValue::from_str("value"), &value);
        let reason = e.reason.map_or(JsValue::NULL, JsValue::from_str);
        let _ = js_sys::Reflect::set(&error, &JsValue::from_str("reason"), &reason);
        error.into()
    }
}

/// `value` as a `T` (`undefined` / `null`: `T::default()`), read strictly (see [`Strict`]); `what` names the
/// argument in messages.
pub(crate) fn from_js<T: for<'de> Deserialize<'de> + Default>(
    value: JsValue,
    what: &'static str,
) -> Result<T, FieldError> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    strictly(value, what)
}

/// `value` deserialised through [`Strict`]; an error names the innermost key it was found under, if any.
pub(crate) fn strictly<T: for<'de> Deserialize<'de>>(
    value: JsValue,
    what: &'static str,
) -> Result<T, FieldError> {
    let path = Path::default();
    T::deserialize(Strict::new(value, &path)).map_err(|e| {
        let path = path.into_inner(); // innermost first
        let message = if path.is_empty() {
            format!("invalid {what}: {e}")
        } else {
            let keys: Vec<_> = path.iter().rev().copied().collect();
            format!("invalid {what}: {e} (at {})", keys.join("."))
        };
        FieldError {
            message,
            field: Some(path.first().copied().unwrap_or(what)),
            code: "shape",
            value: None,
            reason: None,
        }
    })
}

/// `value` as a plain JS object (JSON-compatible: maps become objects).
pub(crate) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, FieldError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| FieldError::general(format!("cannot convert to JS: {e}")))
}

/// A parameter object (every field optional, Table 1 defaults), validated by [`Params::validate`].
pub(crate) fn parse_params(value: JsValue) -> Result<Params, FieldError> {
    let p: Params = from_js(value, "parameters")?;
    p.validate()?;
    Ok(p)
}

/// A method object, `{method: "fat"}` or `{method: "proposed", solver: {…}, options: {…}}`.
pub(crate) fn parse_method(value: JsValue) -> Result<Method, FieldError> {
    if value.is_undefined() || value.is_null() {
        return Err(FieldError {
            message:
                "invalid method: expected {method: \"fat\"} or {method: \"proposed\", solver: …}"
                    .into(),
            field: Some("method"),
            code: "shape",
            value: None,
            reason: None,
        });
    }
    strictly(value, "method")
}

/// A re-planning object, `{every: 500, drift: 5, from: "destination"}` (a missing or null trigger is off;
/// `undefined`/`null`: [`ReplanOptions::recommended`], as a method object without `replan`), checked against
/// T = `max_steps` as [`ReplanOptions::validate`] checks it. An error names the CLI's setting: `replan_every`
/// (K), `replan_drift` (D) or `replan_from`, whether the value has the wrong type or is out of range.
pub(crate) fn parse_replan(value: JsValue, max_steps: u32) -> Result<ReplanOptions, FieldError> {
    if value.is_undefined() || value.is_null() {
        return Ok(ReplanOptions::recommended());
    }
    let replan: ReplanOptions = strictly(value, "replan").map_err(|mut e| {
        e.field = match e.field {
            Some("every") => Some("replan_every"),
            Some("drift") => Some("replan_drift"),
            Some("from") => Some("replan_from"),
            other => other,
        };
        e
    })?;
    replan.validate(max_steps)?;
    Ok(replan)
}

/// A seed as decimal text (the core's, shared with the sweep's settings).
pub(crate) use crate::experiment::settings::parse_seed;

/// A sheep index argument, checked against N.
pub(crate) fn sheep_index(i: u32, n: usize) -> Result<usize, Error> {
    let i = i as usize;
    if i < n {
        Ok(i)
    } else {
        Err(Error::out_of_range(
            "index",
            i,
            format!("a sheep index in 0..{n}"),
        ))
    }
}

/// The positions as a flat `f64` array (x, y interleaved; glam's `DVec2` is `#[repr(C)] {x, y}`).
pub(crate) fn f64s(points: &[DVec2]) -> *const f64 {
    points.as_ptr().cast()
}
