//! Framing shared by every protocol version: header, length, CRC, version byte.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Layout (both directions): header (2 bytes), length S (u16, the whole packet), protocol
//! version (1), main frame (32), sub frame (32), order (1), parameters or execution
//! state (S - 72 bytes), CRC-16 big-endian. The CRC covers bytes 0..S-3.

use crate::crc::crc16;
use crate::error::Error;
use crate::wire::{byte, take};

/// The protocol version bytes this crate reads and writes, oldest first (V0.1 = 1, V0.2 = 2).
pub const VERSIONS: [u8; 2] = [1, 2];
/// The shortest packet: no parameter / no execution state.
pub const MIN_LENGTH: usize = 72;
/// The longest packet (the document's CRC routine takes a `uint8_t` length: S - 2 <= 255).
pub const MAX_LENGTH: usize = 257;
/// The header of a packet from the host.
pub const HOST_HEADER: [u8; 2] = [0xA8, 0xE5];
/// The header of a packet from the GCU.
pub const GCU_HEADER: [u8; 2] = [0x8A, 0x5E];

pub(crate) const LENGTH_AT: usize = 2;
pub(crate) const VERSION_AT: usize = 4;
pub(crate) const MAIN_AT: usize = 5;
pub(crate) const SUB_AT: usize = 37;
pub(crate) const ORDER_AT: usize = 69;
pub(crate) const PAYLOAD_AT: usize = 70;
pub(crate) const FRAME: usize = 32;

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
/// bytes ([`Error::Truncated`]), 72 <= S <= 257 ([`Error::BadLength`]), at least S bytes
/// ([`Error::Truncated`]), exactly S bytes ([`Error::BadLength`]), the CRC ([`Error::BadCrc`]),
/// a version byte this crate implements ([`Error::UnsupportedVersion`]).
pub fn check_frame(data: &[u8]) -> Result<(Direction, u8), Error> {
    let n = data.len();
    let direction = match data.first() {
        None => Direction::Host,
        Some(&b) if b == HOST_HEADER[0] => Direction::Host,
        Some(&b) if b == GCU_HEADER[0] => Direction::Gcu,
        Some(&b) => return Err(Error::BadHeader { offset: 0, byte: b }),
    };
    if let Some(&b) = data.get(1) {
        if b != direction.header()[1] {
            return Err(Error::BadHeader { offset: 1, byte: b });
        }
    }
    if n < 4 {
        return Err(Error::Truncated { len: n, needed: 4 });
    }
    let length = usize::from(u16::from_le_bytes(take(data, LENGTH_AT)));
    if !(MIN_LENGTH..=MAX_LENGTH).contains(&length) {
        return Err(Error::BadLength { length, len: n });
    }
    if n < length {
        return Err(Error::Truncated {
            len: n,
            needed: length,
        });
    }
    if n > length {
        return Err(Error::BadLength { length, len: n });
    }
    let crc_at = length.saturating_sub(2);
    let computed = crc16(data.get(..crc_at).unwrap_or(&[]));
    let sent = u16::from_be_bytes(take(data, crc_at));
    if computed != sent {
        return Err(Error::BadCrc { sent, computed });
    }
    let version = byte(data, VERSION_AT);
    if !VERSIONS.contains(&version) {
        return Err(Error::UnsupportedVersion { version });
    }
    Ok((direction, version))
}
