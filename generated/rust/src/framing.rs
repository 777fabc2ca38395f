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
    let packet = checked(data)?;
    if !VERSIONS.contains(&packet.version) {
        return Err(Error::UnsupportedVersion {
            version: packet.version,
        });
    }
    Ok((packet.direction, packet.version))
}

/// A packet that passed [`check_frame`], split where every protocol version has the same
/// layout: the bytes up to and with the order byte as one array (its frames are read at
/// constant offsets, with no bounds check left), and the bytes between the order byte and the CRC.
#[derive(Clone, Copy)]
pub(crate) struct Checked<'a> {
    /// Who sent it.
    pub(crate) direction: Direction,
    /// Its version byte, not checked yet.
    pub(crate) version: u8,
    /// Bytes 0..=ORDER_AT.
    pub(crate) head: &'a [u8; PAYLOAD_AT],
    /// Bytes PAYLOAD_AT..S-3: the parameters or the execution state.
    pub(crate) payload: &'a [u8],
}

/// [`check_frame`] but for the version byte, which it leaves to the caller (a decode of one
/// version checks for that one, with the same error), keeping the split it leaves. Inlined
/// into every decode: a few instructions, with the CRC and the errors out of line.
#[inline(always)]
pub(crate) fn checked(data: &[u8]) -> Result<Checked<'_>, Error> {
    // The common case in a few instructions: the four bytes of header and length field at
    // once, the length field equal to the size and in range. Any other input takes the
    // checks one at a time, in their documented order, for its error.
    let n = data.len();
    let [h0, h1, l0, l1] = take(data, 0);
    let direction = match [h0, h1] {
        HOST_HEADER => Direction::Host,
        GCU_HEADER => Direction::Gcu,
        _ => return Err(framing_error(data)),
    };
    let length = usize::from(length_from([l0, l1]));
    if length != n || !(MIN_LENGTH..=MAX_LENGTH).contains(&length) {
        return Err(framing_error(data));
    }
    // MIN_LENGTH = PAYLOAD_AT + 2 <= n, so neither split fails.
    let (Some((covered, &sent)), Some((head, rest))) = (
        data.split_last_chunk::<2>(),
        data.split_first_chunk::<PAYLOAD_AT>(),
    ) else {
        return Err(framing_error(data));
    };
    let computed = crc16(covered);
    let sent = crc_from(sent);
    if computed != sent {
        return Err(Error::BadCrc { sent, computed });
    }
    Ok(Checked {
        direction,
        version: byte(head, VERSION_AT),
        head,
        payload: rest.get(..rest.len().saturating_sub(2)).unwrap_or(&[]),
    })
}

/// The first of the checks before the CRC that `data` fails, in the order [`check_frame`]
/// documents (`checked` comes here only for a packet that fails one).
#[cold]
#[inline(never)]
fn framing_error(data: &[u8]) -> Error {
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
    if n < length && (MIN_LENGTH..=MAX_LENGTH).contains(&length) {
        return Error::Truncated {
            len: n,
            needed: length,
        };
    }
    Error::BadLength { length, len: n }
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
