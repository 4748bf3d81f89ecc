//! The byte form of an FMU state: a header that says what it is, the state, and a checksum, so a
//! corrupt, truncated or foreign buffer is refused with a message instead of being misread.
//!
//! Layout (little endian): magic "EHAFMUST" | format version u32 | GUID length u16 | GUID |
//! payload length u64 | payload (postcard) | CRC-32 of everything before it.
//!
//! A checksum only says the bytes are the ones written; [`first_non_finite`] says whether the
//! numbers in them can be a state at all (a crafted blob with a correct checksum can hold NaN).

use std::fmt;

use serde::de::DeserializeOwned;
use serde::ser::{self, Serialize};

const MAGIC: &[u8; 8] = b"EHAFMUST";
/// Raised whenever the payload's fields change, so an older state is refused by name, not by a
/// decoding error (2: the simulation's held effect states and its statistics before a rebuilt
/// integrator).
pub const FORMAT_VERSION: u32 = 2;

pub fn to_bytes<T: Serialize>(guid: &str, value: &T) -> Result<Vec<u8>, String> {
    let payload = postcard::to_stdvec(value).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 30);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u16).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or_else(|| {
            format!(
                "serialized FMU state is truncated: {} bytes, but its {what} needs {} more at offset {}",
                self.bytes.len(),
                n,
                self.at
            )
        })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
}

pub fn from_bytes<T: DeserializeOwned>(guid: &str, bytes: &[u8]) -> Result<T, String> {
    let mut r = Reader { bytes, at: 0 };
    if r.take(8, "header")? != MAGIC {
        return Err("the bytes are not a serialized FMU state of this FMU (wrong magic number)".into());
    }
    let version = u32::from_le_bytes(r.take(4, "format version")?.try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let n = u16::from_le_bytes(r.take(2, "GUID length")?.try_into().expect("2 bytes")) as usize;
    let theirs = r.take(n, "GUID")?;
    if theirs != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to the model with GUID {}, not to this one ({guid})",
            String::from_utf8_lossy(theirs)
        ));
    }
    let len = u64::from_le_bytes(r.take(8, "payload length")?.try_into().expect("8 bytes"));
    let len = usize::try_from(len)
        .map_err(|_| "serialized FMU state has an impossible payload length".to_string())?;
    let payload = r.take(len, "payload")?;
    let body_end = r.at;
    let crc = u32::from_le_bytes(r.take(4, "checksum")?.try_into().expect("4 bytes"));
    if crc != crc32fast::hash(&bytes[..body_end]) {
        return Err("serialized FMU state is corrupt (checksum mismatch)".into());
    }
    if r.at != bytes.len() {
        return Err(format!("serialized FMU state has {} trailing bytes", bytes.len() - r.at));
    }
    postcard::from_bytes(payload).map_err(|e| format!("serialized FMU state cannot be decoded: {e}"))
}

/// One step of the path to a number: a field of a struct, an element of a sequence or an entry
/// of a map.
#[derive(Clone, Copy)]
enum Step {
    Field(&'static str),
    Index(usize),
    Entry,
}

/// Walks a value's `Serialize` form and stops at the first NaN or infinity.
struct Walker {
    path: Vec<Step>,
    found: Option<(String, f64)>,
}

/// Stops the walk (at a non-finite number); also what a failing `Serialize` impl gives.
#[derive(Debug)]
struct Stop;

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("stopped")
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<T: fmt::Display>(_: T) -> Self {
        Stop
    }
}

/// The first NaN or infinity in a value (its fields, elements and entries, in `Serialize`
/// order), with the path that leads to it (`model.sim.y[3]`), or None if every number is finite.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<(String, f64)> {
    let mut w = Walker { path: Vec::new(), found: None };
    let _ = value.serialize(&mut w);
    w.found
}

impl Walker {
    fn number(&mut self, v: f64) -> Result<(), Stop> {
        if v.is_finite() {
            return Ok(());
        }
        let mut path = String::new();
        for step in &self.path {
            match step {
                Step::Field(name) => {
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(name);
                }
                Step::Index(i) => path.push_str(&format!("[{i}]")),
                Step::Entry => path.push_str("[..]"),
            }
        }
        self.found = Some((path, v));
        Err(Stop)
    }

    fn at<T: Serialize + ?Sized>(&mut self, step: Step, value: &T) -> Result<(), Stop> {
        self.path.push(step);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

/// A sequence, tuple, map or struct being walked; `next` numbers the elements.
struct Compound<'a> {
    w: &'a mut Walker,
    next: usize,
}

impl Compound<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        let i = self.next;
        self.next += 1;
        self.w.at(Step::Index(i), value)
    }
}

macro_rules! finite_integers {
    ($($f:ident: $t:ty),*) => {
        $(fn $f(self, _: $t) -> Result<(), Stop> { Ok(()) })*
    };
}

impl<'a> ser::Serializer for &'a mut Walker {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    finite_integers!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_i128: i128, serialize_u8: u8, serialize_u16: u16,
        serialize_u32: u32, serialize_u64: u64, serialize_u128: u128, serialize_char: char,
        serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_f32(self, v: f32) -> Result<(), Stop> {
        self.number(v as f64)
    }
    fn serialize_f64(self, v: f64) -> Result<(), Stop> {
        self.number(v)
    }
    fn serialize_none(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, value: &T) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.at(Step::Field(variant), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, Stop> {
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, Stop> {
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Stop> {
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Stop> {
        self.path.push(Step::Field(variant));
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, Stop> {
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Stop> {
        Ok(Compound { w: self, next: 0 })
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Stop> {
        self.path.push(Step::Field(variant));
        Ok(Compound { w: self, next: 0 })
    }
}

/// The compounds whose elements are numbered: sequences, tuples and tuple structs.
macro_rules! numbered {
    ($($tr:ident::$method:ident),*) => {
        $(impl ser::$tr for Compound<'_> {
            type Ok = ();
            type Error = Stop;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
                self.element(value)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        })*
    };
}

numbered!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field
);

/// A variant's compound pushed the variant's name: `end` takes it off again.
impl ser::SerializeTupleVariant for Compound<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.element(value)
    }
    fn end(self) -> Result<(), Stop> {
        self.w.path.pop();
        Ok(())
    }
}

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Stop> {
        self.w.at(Step::Entry, key)
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        self.w.at(Step::Entry, value)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

impl ser::SerializeStruct for Compound<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Stop> {
        self.w.at(Step::Field(key), value)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

impl ser::SerializeStructVariant for Compound<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Stop> {
        self.w.at(Step::Field(key), value)
    }
    fn end(self) -> Result<(), Stop> {
        self.w.path.pop();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: &str = "{0123}";

    #[test]
    fn round_trip() {
        let v = (1.5f64, vec![1u8, 2, 3], "x".to_string());
        let b = to_bytes(G, &v).unwrap();
        assert_eq!(from_bytes::<(f64, Vec<u8>, String)>(G, &b).unwrap(), v);
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_refused() {
        let b = to_bytes(G, &(1.5f64, 7u32)).unwrap();
        for n in 0..b.len() {
            assert!(from_bytes::<(f64, u32)>(G, &b[..n]).is_err(), "truncated at {n}");
        }
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x40;
            assert!(from_bytes::<(f64, u32)>(G, &c).is_err(), "flip at {i}");
        }
    }

    #[derive(serde::Serialize)]
    struct Inner {
        y: Vec<f64>,
    }

    #[derive(serde::Serialize)]
    enum Either {
        A(Inner),
    }

    #[derive(serde::Serialize)]
    struct Outer {
        t: f64,
        n: u32,
        stop: Option<f64>,
        inner: Either,
    }

    #[test]
    fn the_first_non_finite_number_is_found_with_its_path() {
        let mut v = Outer { t: 1.0, n: 3, stop: None, inner: Either::A(Inner { y: vec![0.0, -2.5, 1e300] }) };
        assert!(first_non_finite(&v).is_none());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let Either::A(inner) = &mut v.inner;
            inner.y[2] = bad;
            let (path, x) = first_non_finite(&v).unwrap();
            assert_eq!(path, "inner.A.y[2]");
            assert!(x.is_nan() == bad.is_nan() && (x.is_nan() || x == bad));
        }
        v.stop = Some(f64::NAN);
        assert_eq!(first_non_finite(&v).unwrap().0, "stop", "the first one in field order");
    }

    #[test]
    fn foreign_model_is_named() {
        let b = to_bytes("{other}", &1u8).unwrap();
        let e = from_bytes::<u8>(G, &b).unwrap_err();
        assert!(e.contains("{other}") && e.contains(G), "{e}");
    }
}
