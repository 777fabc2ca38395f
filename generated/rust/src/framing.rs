// Copied from runtime/rust/src/framing.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! Framing shared by every protocol version: header, length, CRC, version byte. The places
//! and sizes are the spec's (`framing/layout.rs`).

use crate::crc::crc16;
use crate::error::{Error, Invalid, Reason};
use crate::wire::{byte, put, take};

mod layout;

pub(crate) use layout::{FRAME, LENGTH_AT, MAIN_AT, ORDER_AT, PAYLOAD_AT, SUB_AT, VERSION_AT};
pub use layout::{GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, VERSIONS};
pub(crate) use layout::{crc_bytes, crc_from, length_bytes, length_from};

/// Who sent a packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// From the host computer (flight controller, companion computer, ground station) to the GCU.
    Host,
    /// From the GCU (gimbal control unit of the pod) to the host, one answer per valid host packet.
    Gcu,
}

impl Direction {
    /// The two header bytes of this direction.
    pub const fn header(self) -> [u8; 2] {
        match self {
            Self::Host => HOST_HEADER,
            Self::Gcu => GCU_HEADER,
        }
    }

    /// `"host"` or `"gcu"`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Host => "host",
            Self::Gcu => "gcu",
        }
    }
}

/// Checks header, length, CRC and version of one packet; returns who sent it and its
/// version byte (one of [`VERSIONS`]).
///
/// The checks, in this order: the header bytes present ([`Error::BadHeader`]), at least 4
/// bytes ([`Error::Truncated`]), [`MIN_LENGTH`] <= S <= [`MAX_LENGTH`] ([`Error::BadLength`]), at least S bytes
/// ([`Error::Truncated`]), exactly S bytes ([`Error::BadLength`]), the CRC ([`Error::BadCrc`]),
/// a version byte this crate implements ([`Error::UnsupportedVersion`]).
pub fn check_frame(data: &[u8]) -> Result<(Direction, u8), Error> {
    let Some(direction) = valid_frame(data) else {
        return Err(frame_error(data));
    };
    let version = byte(data, VERSION_AT);
    if !VERSIONS.contains(&version) {
        return Err(Error::UnsupportedVersion { version });
    }
    Ok((direction, version))
}

/// Who sent `data`, when it passes every check of [`check_frame`] before the version byte;
/// `None` when it fails one ([`frame_error`] then says which).
#[inline]
fn valid_frame(data: &[u8]) -> Option<Direction> {
    valid_header(data).filter(|_| valid_crc(data))
}

/// Who sent `data`, when its header and length field pass the checks of [`check_frame`]
/// (the CRC not looked at): both read at once, a result that fits in a register.
#[inline]
pub(crate) fn valid_header(data: &[u8]) -> Option<Direction> {
    let n = data.len();
    let [h0, h1, l0, l1] = take(data, 0);
    let direction = match [h0, h1] {
        HOST_HEADER => Direction::Host,
        GCU_HEADER => Direction::Gcu,
        _ => return None,
    };
    let length = usize::from(length_from([l0, l1]));
    (length == n && (MIN_LENGTH..=MAX_LENGTH).contains(&length)).then_some(direction)
}

/// True when the CRC of `data` (a whole packet) is right.
#[inline]
pub(crate) fn valid_crc(data: &[u8]) -> bool {
    let crc_at = data.len().saturating_sub(2);
    crc16(data.get(..crc_at).unwrap_or(&[])) == crc_from(take(data, crc_at))
}

/// `error`, found by a check that comes after the CRC's in a packet whose header and
/// length field passed ([`valid_header`]), unless the CRC is wrong: then its
/// [`Error::BadCrc`]. For a decode that looks at the CRC later than the documented order
/// says, so that its errors keep that order.
#[cold]
#[inline(never)]
pub(crate) fn after_crc(data: &[u8], error: Error) -> Error {
    if valid_crc(data) {
        error
    } else {
        frame_error(data)
    }
}

/// The error of [`check_frame`] for a packet that [`valid_frame`] refuses: the first check it
/// fails, in the documented order. Out of line: bad packets are rare, and this takes the
/// checks one at a time (and the CRC again).
#[cold]
#[inline(never)]
pub(crate) fn frame_error(data: &[u8]) -> Error {
    let n = data.len();
    let direction = match data.first() {
        None => Direction::Host,
        Some(&b) if b == HOST_HEADER[0] => Direction::Host,
        Some(&b) if b == GCU_HEADER[0] => Direction::Gcu,
        Some(&b) => return Error::BadHeader { offset: 0, byte: b },
    };
    if let Some(&b) = data.get(1) {
        if b != direction.header()[1] {
            return Error::BadHeader { offset: 1, byte: b };
        }
    }
    if n < 4 {
        return Error::Truncated { len: n, needed: 4 };
    }
    let length = usize::from(length_from(take(data, LENGTH_AT)));
    if !(MIN_LENGTH..=MAX_LENGTH).contains(&length) || n > length {
        return Error::BadLength { length, len: n };
    }
    if n < length {
        return Error::Truncated {
            len: n,
            needed: length,
        };
    }
    let crc_at = length.saturating_sub(2);
    let computed = crc16(data.get(..crc_at).unwrap_or(&[]));
    let sent = crc_from(take(data, crc_at));
    // (valid_frame refused it, so the CRC is what fails here)
    Error::BadCrc { sent, computed }
}

// ---- the steps every protocol version's packet.rs takes ----------------------------------------

/// The frame of `out` at `at`, to be written in place (`None` past the end: callers check lengths first).
#[inline]
pub(crate) fn frame_mut(out: &mut [u8], at: usize) -> Option<&mut [u8; FRAME]> {
    out.get_mut(at..at.saturating_add(FRAME))
        .and_then(|s| s.try_into().ok())
}

/// The frame of `data` at `at`, borrowed (all zero past the end: callers check lengths first).
#[inline]
pub(crate) fn frame_at(data: &[u8], at: usize) -> &[u8; FRAME] {
    data.get(at..at.saturating_add(FRAME))
        .and_then(|s| s.try_into().ok())
        .unwrap_or(&[0; FRAME])
}

/// The length of a packet with `payload` bytes after its order byte, once `version` is
/// `expected` (the encoding module's) and `out` has room for it.
#[inline]
pub(crate) fn check_room(
    out: &[u8],
    version: u8,
    expected: u8,
    payload: usize,
) -> Result<usize, Error> {
    if version != expected {
        return Err(Error::InvalidValue(Invalid {
            field: "version",
            value: i64::from(version),
            reason: Reason::UnsupportedVersion,
        }));
    }
    let length = MIN_LENGTH.saturating_add(payload);
    if out.len() < length {
        return Err(Error::BufferTooSmall {
            needed: length,
            len: out.len(),
        });
    }
    Ok(length)
}

/// Writes the length field, the version byte and the CRC of the packet that fills `out`;
/// returns its length.
#[inline]
pub(crate) fn seal(out: &mut [u8], version: u8) -> usize {
    let length = out.len();
    let crc_at = length.saturating_sub(2);
    put(
        out,
        LENGTH_AT,
        &length_bytes(u16::try_from(length).unwrap_or(u16::MAX)),
    );
    put(out, VERSION_AT, &[version]);
    let crc = crc16(out.get(..crc_at).unwrap_or(&[]));
    put(out, crc_at, &crc_bytes(crc));
    length
}
