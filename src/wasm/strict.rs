//! A strict view of a JS object for serde: unknown keys are refused, and an error remembers the keys it was
//! found under.
//!
//! serde-wasm-bindgen reads only a struct's declared fields (and aliases) from a JS object and silently ignores
//! the rest, which would defeat the core's `deny_unknown_fields` (a typo like `k_seperation` must be refused,
//! as it is from JSON). [`Strict`] checks an object's own keys against the struct's fields first, recursively
//! for nested structs, and records the keys under which an error was found in a [`Path`], so the bindings can
//! name the field at fault without reading the message; everything else is serde-wasm-bindgen's (and its
//! error type, so no deserialiser is compiled twice).
//! (A value read through serde's buffering — an internally tagged enum such as a solver object — is
//! deserialised by serde itself, so errors inside it carry no path.)

use std::cell::RefCell;

use serde::de::{self, value::StrDeserializer, DeserializeSeed, MapAccess, Visitor};
use serde_wasm_bindgen::{Deserializer as Inner, Error};
use wasm_bindgen::{JsCast, JsValue};

/// The keys an error was found under, innermost first (each level adds its key as the error passes).
pub type Path = RefCell<Vec<&'static str>>;

/// A JS value to deserialise strictly; `path` receives the keys of a failing value.
pub struct Strict<'p> {
    value: JsValue,
    path: &'p Path,
}

impl<'p> Strict<'p> {
    /// `value`, recording the keys of an error in `path`.
    pub fn new(value: JsValue, path: &'p Path) -> Self {
        Self { value, path }
    }
}

macro_rules! forward {
    ($($method:ident)*) => {$(
        fn $method<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
            de::Deserializer::$method(Inner::from(self.value), visitor)
        }
    )*};
}

impl<'de> de::Deserializer<'de> for Strict<'_> {
    type Error = Error;

    forward! {
        deserialize_any deserialize_bool deserialize_i8 deserialize_i16 deserialize_i32 deserialize_i64
        deserialize_i128 deserialize_u8 deserialize_u16 deserialize_u32 deserialize_u64 deserialize_u128
        deserialize_f32 deserialize_f64 deserialize_char deserialize_str deserialize_string deserialize_bytes
        deserialize_byte_buf deserialize_option deserialize_unit deserialize_seq deserialize_map
        deserialize_identifier deserialize_ignored_any
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        v: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_unit_struct(Inner::from(self.value), name, v)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        v: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_newtype_struct(Inner::from(self.value), name, v)
    }

    fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, v: V) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_tuple(Inner::from(self.value), len, v)
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        len: usize,
        v: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_tuple_struct(Inner::from(self.value), name, len, v)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_enum(Inner::from(self.value), name, variants, v)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        if !self.value.is_object() {
            return de::Deserializer::deserialize_struct(
                Inner::from(self.value),
                name,
                fields,
                visitor,
            );
        }
        let obj: js_sys::Object = self.value.unchecked_into();
        for key in js_sys::Object::keys(&obj).iter() {
            let key = key.as_string().unwrap_or_default();
            if !fields.contains(&key.as_str()) {
                return Err(de::Error::unknown_field(&key, fields));
            }
        }
        visitor.visit_map(Fields {
            obj,
            fields,
            next: 0,
            value: None,
            path: self.path,
        })
    }
}

/// The declared fields present (not `undefined`) in an object, values deserialised strictly.
struct Fields<'p> {
    obj: js_sys::Object,
    fields: &'static [&'static str],
    next: usize,
    value: Option<(&'static str, JsValue)>,
    path: &'p Path,
}

impl<'de> MapAccess<'de> for Fields<'_> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        while let Some(&field) = self.fields.get(self.next) {
            self.next += 1;
            let value = js_sys::Reflect::get(&self.obj, &JsValue::from_str(field))
                .unwrap_or(JsValue::UNDEFINED);
            if !value.is_undefined() {
                self.value = Some((field, value));
                return seed
                    .deserialize(StrDeserializer::<Error>::new(field))
                    .map(Some);
            }
        }
        Ok(None)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
        let (field, value) = self.value.take().unwrap_or(("", JsValue::UNDEFINED));
        seed.deserialize(Strict::new(value, self.path))
            .inspect_err(|_| self.path.borrow_mut().push(field))
    }
}
