//! The check of a report before it is printed: every number in it is finite. A report is
//! walked as it would be serialised, and the first NaN or infinity is named by its path
//! (`patches[0].fx_n`), so that no command prints `NaN` as a result (or `null` in JSON).

use super::CliError;
use serde::ser::{self, Serialize};
use std::fmt;

/// `Err` (bad input: the inputs give no result) naming the first field of `report` that is
/// not a finite number; `what` names the result (`contact at`).
pub fn check<T: Serialize + ?Sized>(what: &str, report: &T) -> Result<(), CliError> {
    let mut w = Walker { path: Vec::new() };
    report.serialize(&mut w).map_err(|e| {
        CliError::Input(format!(
            "{what}: the result is not a number ({} = {}); the inputs are outside what the \
             model can compute",
            if e.path.is_empty() { "value" } else { &e.path },
            e.value
        ))
    })
}

/// The first non-finite number found, with its path.
#[derive(Debug)]
pub struct NotFinite {
    path: String,
    value: String,
}

impl fmt::Display for NotFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}", self.path, self.value)
    }
}

impl std::error::Error for NotFinite {}

impl ser::Error for NotFinite {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        NotFinite {
            path: String::new(),
            value: msg.to_string(),
        }
    }
}

/// Walks a value as a serialiser, keeping the path of the field being visited.
struct Walker {
    path: Vec<String>,
}

impl Walker {
    fn float(&self, v: f64) -> Result<(), NotFinite> {
        if v.is_finite() {
            return Ok(());
        }
        Err(NotFinite {
            path: self.path.concat().trim_start_matches('.').to_string(),
            value: format!("{v}"),
        })
    }

    fn nested<T: Serialize + ?Sized>(&mut self, step: String, v: &T) -> Result<(), NotFinite> {
        self.path.push(step);
        let r = v.serialize(&mut *self);
        self.path.pop();
        r
    }
}

type R = Result<(), NotFinite>;

macro_rules! plain {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _: $t) -> R { Ok(()) })*
    };
}

impl ser::Serializer for &mut Walker {
    type Ok = ();
    type Error = NotFinite;
    type SerializeSeq = Self;
    type SerializeTuple = Self;
    type SerializeTupleStruct = Self;
    type SerializeTupleVariant = Self;
    type SerializeMap = Self;
    type SerializeStruct = Self;
    type SerializeStructVariant = Self;

    plain!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_f32(self, v: f32) -> R {
        self.float(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> R {
        self.float(v)
    }
    fn serialize_none(self) -> R {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_unit(self) -> R {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> R {
        self.nested(format!(".{variant}"), v)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, NotFinite> {
        self.path.push("[0]".into());
        Ok(self)
    }
    fn serialize_tuple(self, n: usize) -> Result<Self, NotFinite> {
        self.serialize_seq(Some(n))
    }
    fn serialize_tuple_struct(self, _: &'static str, n: usize) -> Result<Self, NotFinite> {
        self.serialize_seq(Some(n))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        n: usize,
    ) -> Result<Self, NotFinite> {
        self.serialize_seq(Some(n))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self, NotFinite> {
        self.path.push(String::new());
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, NotFinite> {
        self.serialize_map(None)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, NotFinite> {
        self.serialize_map(None)
    }
}

impl Walker {
    /// The next element of a sequence: its index replaces the last one of the path.
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
        let r = v.serialize(&mut *self);
        if let Some(last) = self.path.last_mut() {
            let i: usize = last
                .trim_matches(|c| c == '[' || c == ']')
                .parse()
                .unwrap_or(0);
            *last = format!("[{}]", i + 1);
        }
        r
    }

    fn field<T: Serialize + ?Sized>(&mut self, key: &str, v: &T) -> R {
        if let Some(last) = self.path.last_mut() {
            *last = format!(".{key}");
        }
        v.serialize(&mut *self)
    }

    fn close(&mut self) -> R {
        self.path.pop();
        Ok(())
    }
}

/// The sequence-like compounds (sequences, tuples, tuple structs and variants): each
/// element is walked under its index.
macro_rules! walk_elements {
    ($($compound:ident :: $method:ident),*) => {$(
        impl ser::$compound for &mut Walker {
            type Ok = ();
            type Error = NotFinite;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
                self.element(v)
            }
            fn end(self) -> R {
                self.close()
            }
        }
    )*};
}

walk_elements!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ser::SerializeMap for &mut Walker {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _: &T) -> R {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
        self.field("value", v)
    }
    fn serialize_entry<K: Serialize + ?Sized, V: Serialize + ?Sized>(&mut self, k: &K, v: &V) -> R {
        let key = serde_json::to_value(k)
            .ok()
            .and_then(|k| k.as_str().map(str::to_string))
            .unwrap_or_else(|| "value".into());
        self.field(&key, v)
    }
    fn end(self) -> R {
        self.close()
    }
}

/// The struct-like compounds (structs and struct variants): each field is walked under its
/// name.
macro_rules! walk_fields {
    ($($compound:ident),*) => {$(
        impl ser::$compound for &mut Walker {
            type Ok = ();
            type Error = NotFinite;
            fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> R {
                self.field(key, v)
            }
            fn end(self) -> R {
                self.close()
            }
        }
    )*};
}

walk_fields!(SerializeStruct, SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Patch {
        fx_n: f64,
        width_mm: Option<f64>,
    }

    #[derive(Serialize)]
    struct Report {
        name: String,
        patches: Vec<Patch>,
    }

    #[test]
    fn the_first_non_finite_number_is_named_by_its_path() {
        let p = |fx_n, width_mm| Patch { fx_n, width_mm };
        let mut r = Report {
            name: "a".into(),
            patches: vec![p(1.0, None), p(2.0, Some(3.0))],
        };
        assert!(check("t", &r).is_ok());
        r.patches[1].width_mm = Some(f64::NAN);
        let e = check("contact at", &r).unwrap_err().to_string();
        assert!(
            e.contains("contact at") && e.contains("patches[1].width_mm = NaN"),
            "{e}"
        );
        r.patches[0].fx_n = f64::NEG_INFINITY;
        let e = check("t", &r).unwrap_err().to_string();
        assert!(e.contains("patches[0].fx_n = -inf"), "{e}");
        let j = serde_json::json!({"x_mm": 1.0, "rows": [1.0, 2.0]});
        assert!(check("t", &j).is_ok());
        assert!(check("t", &[1.0, f64::INFINITY])
            .unwrap_err()
            .to_string()
            .contains("[1] = inf"));
    }
}
