// Copied from runtime/rust/src/reflect.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! Dependency-free reflection: every frame field and command parameter by its spec name,
//! with get and set by index, so that generic code (a JSON mapping, a logger, a display)
//! needs no code per field.
//!
//! ```
//! use xfgcu::reflect::{Fields, Value};
//! use xfgcu::HostMain; // the newest protocol's; every protocol module has its own
//! let mut main = HostMain::default();
//! let i = HostMain::index_of("carrier_roll").unwrap();
//! main.set(i, Value::Int(-1132)).unwrap();
//! assert_eq!(main.carrier_roll, -1132);
//! assert_eq!(main.get(i), Some(Value::Int(-1132)));
//! assert!(main.set(i, Value::Int(40_000)).is_err()); // does not fit the s16
//! ```

use crate::error::Error;

mod limits;

pub use limits::MAX_PARAMS;

/// How a field is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A plain integer.
    Int,
    /// An open enum, read and written as its raw integer.
    Enum,
    /// A bitfield, read and written as its raw integer; these are its members in bit order.
    Bits(&'static [Bit]),
    /// A run of bytes (reserved bytes).
    Bytes,
}

/// A member of a bitfield.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bit {
    /// The spec name.
    pub name: &'static str,
    /// The least significant bit.
    pub lsb: u8,
    /// The width in bits.
    pub width: u8,
    /// True for reserved bits.
    pub reserved: bool,
}

impl Bit {
    /// The largest value of the member: `2^width - 1`.
    pub const fn mask(&self) -> u32 {
        match 1u32.checked_shl(self.width as u32) {
            Some(v) => v.wrapping_sub(1),
            None => u32::MAX,
        }
    }

    /// The member's value in the bitfield's raw integer `raw`.
    pub const fn get(&self, raw: u32) -> u32 {
        raw.wrapping_shr(self.lsb as u32) & self.mask()
    }

    /// `raw` with the member set to `value`; a value wider than the member is `None`.
    pub const fn put(&self, raw: u32, value: u32) -> Option<u32> {
        if value > self.mask() {
            return None;
        }
        let shifted = self.mask().wrapping_shl(self.lsb as u32);
        Some((raw & !shifted) | value.wrapping_shl(self.lsb as u32))
    }
}

/// A frame field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldInfo {
    /// The spec name.
    pub name: &'static str,
    /// How the field is held.
    pub kind: Kind,
    /// The spec type: `u8`, `s8`, `u16`, `s16`, `u32`, `s32` or `bytes`.
    pub ty: &'static str,
    /// The offset in the packet.
    pub offset: usize,
    /// The size in bytes.
    pub size: usize,
    /// The smallest raw value the type holds (0 for bytes).
    pub min: i64,
    /// The largest raw value the type holds (0 for bytes).
    pub max: i64,
    /// The ranges the document gives (documented, not enforced for frame fields).
    pub ranges: &'static [(i64, i64)],
    /// Engineering value = raw * scale, in `unit`.
    pub scale: Option<f64>,
    /// The unit of the engineering value.
    pub unit: &'static str,
}

/// A field's value: an integer (raw), or bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Value<'a> {
    /// The raw integer of an integer, enum or bitfield field.
    Int(i64),
    /// The bytes of a bytes field.
    Bytes(&'a [u8]),
}

/// A frame whose fields can be listed, read and written by index.
pub trait Fields: Sized + Default {
    /// The spec name of the frame, e.g. `"host_main"`.
    const NAME: &'static str;
    /// Every field, in wire order.
    const FIELDS: &'static [FieldInfo];

    /// The value of field `index`, or `None` past the last field.
    fn get(&self, index: usize) -> Option<Value<'_>>;

    /// Sets field `index`. A value its type cannot hold, bytes of the wrong count, or a value
    /// of the wrong kind is [`Error::InvalidValue`]; an index past the last field too.
    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error>;

    /// The index of the field named `name`.
    fn index_of(name: &str) -> Option<usize> {
        Self::FIELDS.iter().position(|f| f.name == name)
    }
}

/// A named command parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamInfo {
    /// The spec name.
    pub name: &'static str,
    /// The spec type.
    pub ty: &'static str,
    /// The smallest raw value the type holds.
    pub min: i64,
    /// The largest raw value the type holds.
    pub max: i64,
    /// The values of its enum (empty when it has none): encode and decode allow only these.
    pub members: &'static [i64],
    /// The ranges encode and decode enforce (empty when the type's limits suffice).
    pub ranges: &'static [(i64, i64)],
    /// True for a camera mask.
    pub camera_mask: bool,
    /// Engineering value = raw * scale, in `unit`.
    pub scale: Option<f64>,
    /// The unit of the engineering value.
    pub unit: &'static str,
}

impl ParamInfo {
    /// True when the parameter is an enum.
    pub const fn is_enum(&self) -> bool {
        !self.members.is_empty()
    }
}

/// The raw values of a command's named parameters, in wire order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParamValues {
    values: [i64; MAX_PARAMS],
    len: usize,
}

impl ParamValues {
    /// The values.
    pub fn as_slice(&self) -> &[i64] {
        self.values.get(..self.len).unwrap_or(&[])
    }

    /// Up to [`MAX_PARAMS`] values (the rest are dropped).
    pub fn from_slice(values: &[i64]) -> Self {
        let mut out = Self::default();
        let n = values.len().min(MAX_PARAMS);
        if let (Some(dst), Some(src)) = (out.values.get_mut(..n), values.get(..n)) {
            dst.copy_from_slice(src);
            out.len = n;
        }
        out
    }
}

/// The object-safe face of [`Fields`], for code that handles frames of several types (and
/// several protocol versions) at run time.
pub trait DynFields {
    /// The spec name of the frame.
    fn frame_name(&self) -> &'static str;
    /// Every field, in wire order.
    fn fields(&self) -> &'static [FieldInfo];
    /// See [`Fields::get`].
    fn get_field(&self, index: usize) -> Option<Value<'_>>;
    /// See [`Fields::set`].
    fn set_field(&mut self, index: usize, value: Value<'_>) -> Result<(), Error>;
}

impl<T: Fields> DynFields for T {
    fn frame_name(&self) -> &'static str {
        T::NAME
    }
    fn fields(&self) -> &'static [FieldInfo] {
        T::FIELDS
    }
    fn get_field(&self, index: usize) -> Option<Value<'_>> {
        self.get(index)
    }
    fn set_field(&mut self, index: usize, value: Value<'_>) -> Result<(), Error> {
        self.set(index, value)
    }
}
