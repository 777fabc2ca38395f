// SPDX-License-Identifier: MIT OR Apache-2.0
//! Typed errors: one variant per error kind of the conformance contract.

use core::fmt;

use crate::framing::{MAX_LENGTH, MIN_LENGTH};

/// Why a value was rejected: the detail of [`Error::BadParams`] and [`Error::InvalidValue`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Reason {
    /// Outside the range (or ranges) the spec gives, or what the type can hold.
    OutOfRange,
    /// Not one of the values of the parameter's enum.
    NotAMember,
    /// A constant parameter byte differs from the spec's value (held here).
    WrongConstant(u8),
    /// The parameter or execution-state bytes are not the count the order needs (held here).
    WrongSize(usize),
    /// More bytes than a packet can carry after its order byte (the maximum is held here).
    TooLong(usize),
    /// An order the spec defines, given as an unknown one.
    DefinedOrder,
    /// An execution state for an order that has none.
    NoExecutionState,
    /// A protocol version this codec does not write.
    UnsupportedVersion,
}

/// A rejected value: the field (`frame.field`, `command.param`, or a function argument),
/// the value and the reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Invalid {
    /// The spec name of the field or parameter, e.g. `"track.x0"`.
    pub field: &'static str,
    /// The rejected value (a byte count for [`Reason::WrongSize`] and [`Reason::TooLong`]).
    pub value: i64,
    /// Why it was rejected.
    pub reason: Reason,
}

impl Invalid {
    /// A value outside its range.
    pub const fn out_of_range(field: &'static str, value: i64) -> Self {
        Self {
            field,
            value,
            reason: Reason::OutOfRange,
        }
    }
}

/// Every error of this crate. [`Error::kind`] gives the same word in every language.
///
/// Decoding checks, in this order: the header bytes present ([`Error::BadHeader`]), at least 4
/// bytes ([`Error::Truncated`]), [`MIN_LENGTH`] <= S <= [`MAX_LENGTH`] ([`Error::BadLength`]),
/// at least S bytes ([`Error::Truncated`]), exactly S bytes ([`Error::BadLength`]), the CRC
/// ([`Error::BadCrc`]), the version ([`Error::UnsupportedVersion`]), then the parameters or
/// execution state of the order ([`Error::BadParams`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// A header byte that is present is wrong: `byte` at `offset` (0 or 1).
    BadHeader {
        /// 0 or 1.
        offset: usize,
        /// The byte found there.
        byte: u8,
    },
    /// Fewer bytes than the packet needs: `len` given, `needed` (4, or the length field).
    Truncated {
        /// Bytes given.
        len: usize,
        /// Bytes needed.
        needed: usize,
    },
    /// The length field is outside [[`MIN_LENGTH`], [`MAX_LENGTH`]], or fewer than the bytes given.
    BadLength {
        /// The length field S.
        length: usize,
        /// Bytes given.
        len: usize,
    },
    /// The CRC does not match the packet.
    BadCrc {
        /// The CRC the packet carries.
        sent: u16,
        /// The CRC of the packet's bytes.
        computed: u16,
    },
    /// The protocol version byte is not one this codec reads.
    UnsupportedVersion {
        /// The version byte (byte 4).
        version: u8,
    },
    /// Decoding: the parameters or execution state do not fit the order.
    BadParams(Invalid),
    /// Encoding, or a helper's argument: a value is outside what its field allows.
    InvalidValue(Invalid),
    /// Encoding: the output buffer is shorter than the packet.
    BufferTooSmall {
        /// Bytes the packet needs.
        needed: usize,
        /// Bytes the buffer has.
        len: usize,
    },
}

impl Error {
    /// The error kind of the conformance contract: `"truncated"`, `"bad_header"`,
    /// `"bad_length"`, `"bad_crc"`, `"unsupported_version"`, `"bad_params"`,
    /// `"invalid_value"` (or `"buffer_too_small"`, which only Rust's encode into a slice has).
    ///
    /// ```
    /// assert_eq!(xfgcu::decode(&[0xA8]).unwrap_err().kind(), "truncated");
    /// assert_eq!(xfgcu::decode(&[0x00]).unwrap_err().kind(), "bad_header");
    /// ```
    pub const fn kind(&self) -> &'static str {
        match self {
            Self::BadHeader { .. } => "bad_header",
            Self::Truncated { .. } => "truncated",
            Self::BadLength { .. } => "bad_length",
            Self::BadCrc { .. } => "bad_crc",
            Self::UnsupportedVersion { .. } => "unsupported_version",
            Self::BadParams(_) => "bad_params",
            Self::InvalidValue(_) => "invalid_value",
            Self::BufferTooSmall { .. } => "buffer_too_small",
        }
    }

    /// True for the errors of decoding.
    pub const fn is_decode_error(&self) -> bool {
        !matches!(self, Self::InvalidValue(_) | Self::BufferTooSmall { .. })
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::OutOfRange => f.write_str("is out of range"),
            Self::NotAMember => f.write_str("is not a value of the enum"),
            Self::WrongConstant(c) => write!(f, "is not the constant 0x{c:02X}"),
            Self::WrongSize(n) => write!(f, "bytes given, expected {n}"),
            Self::TooLong(n) => write!(f, "bytes given, at most {n}"),
            Self::DefinedOrder => {
                f.write_str("is a defined order: use its Command / Feedback variant")
            }
            Self::NoExecutionState => f.write_str("has no execution state"),
            Self::UnsupportedVersion => f.write_str("is not a version this codec writes"),
        }
    }
}

impl fmt::Display for Invalid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {} {}", self.field, self.value, self.reason)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadHeader { offset, byte } => {
                write!(f, "byte {offset} is 0x{byte:02X}: not a packet header")
            }
            Self::Truncated { len, needed } => write!(f, "{len} bytes: the packet needs {needed}"),
            Self::BadLength { length, len } => write!(
                f,
                "length field {length} with {len} bytes given (the length must be in [{MIN_LENGTH}, {MAX_LENGTH}])"
            ),
            Self::BadCrc { sent, computed } => write!(
                f,
                "CRC is 0x{sent:04X}, the packet's bytes give 0x{computed:04X}"
            ),
            Self::UnsupportedVersion { version } => {
                write!(f, "protocol version byte 0x{version:02X} is not supported")
            }
            Self::BadParams(why) => write!(f, "bad parameters: {why}"),
            Self::InvalidValue(why) => write!(f, "invalid value: {why}"),
            Self::BufferTooSmall { needed, len } => {
                write!(f, "the packet needs {needed} bytes, the buffer has {len}")
            }
        }
    }
}

/// `core::error::Error`, which `std::error::Error` re-exports: `?` turns an [`Error`] into a
/// `Box<dyn std::error::Error>` with or without the `std` feature.
impl core::error::Error for Error {}
