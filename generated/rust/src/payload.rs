// Copied from runtime/rust/src/payload.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! The raw bytes after an order byte that no protocol version defines: the same in every
//! version, since every version shares the framing (`crate::framing`).

use crate::error::{Error, Invalid, Reason};
use crate::framing::{MAX_LENGTH, MIN_LENGTH};

/// The most bytes a packet carries after its order byte (its parameters or execution state).
pub const MAX_PAYLOAD: usize = MAX_LENGTH.saturating_sub(MIN_LENGTH);

/// Up to [`MAX_PAYLOAD`] raw bytes: the parameters of an unknown order, or what a GCU sent
/// after one. A fixed-capacity buffer, so nothing is allocated.
///
/// ```
/// let p = xfgcu::Payload::from_slice(&[1, 2, 3]).unwrap();
/// assert_eq!(p.as_slice(), &[1, 2, 3]);
/// assert!(xfgcu::Payload::from_slice(&[0; xfgcu::MAX_LENGTH]).is_err());
/// ```
#[derive(Clone, Copy)]
pub struct Payload {
    len: u8,
    bytes: [u8; MAX_PAYLOAD],
}

impl Payload {
    /// The capacity in bytes.
    pub const CAPACITY: usize = MAX_PAYLOAD;

    /// No bytes.
    pub const fn new() -> Self {
        Self {
            len: 0,
            bytes: [0; MAX_PAYLOAD],
        }
    }

    /// A copy of `data`; more than [`Payload::CAPACITY`] bytes is [`Error::InvalidValue`].
    pub fn from_slice(data: &[u8]) -> Result<Self, Error> {
        let too_long = || {
            Error::InvalidValue(Invalid {
                field: "payload",
                value: i64::try_from(data.len()).unwrap_or(i64::MAX),
                reason: Reason::TooLong(MAX_PAYLOAD),
            })
        };
        let len = u8::try_from(data.len()).map_err(|_| too_long())?;
        let mut out = Self::new();
        out.bytes
            .get_mut(..data.len())
            .ok_or_else(too_long)?
            .copy_from_slice(data);
        out.len = len;
        Ok(out)
    }

    /// The bytes.
    pub fn as_slice(&self) -> &[u8] {
        self.bytes.get(..usize::from(self.len)).unwrap_or(&[])
    }

    /// The number of bytes.
    pub const fn len(&self) -> usize {
        self.len as usize
    }

    /// True when there are no bytes.
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl Default for Payload {
    fn default() -> Self {
        Self::new()
    }
}

impl AsRef<[u8]> for Payload {
    fn as_ref(&self) -> &[u8] {
        self.as_slice()
    }
}

impl core::ops::Deref for Payload {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        self.as_slice()
    }
}

impl core::fmt::Debug for Payload {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_tuple("Payload").field(&self.as_slice()).finish()
    }
}

impl PartialEq for Payload {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl Eq for Payload {}

impl core::hash::Hash for Payload {
    fn hash<H: core::hash::Hasher>(&self, state: &mut H) {
        self.as_slice().hash(state);
    }
}
