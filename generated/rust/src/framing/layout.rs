//! The spec's framing (`packet`), shared by every protocol version, for [`crate::framing`]
//! (which re-exports it): header (2 bytes), length S (u16, the whole packet), protocol
//! version (1), main frame (32), sub frame (32), order (1), parameters or execution
//! state (S - 72 bytes), CRC-16 big-endian. The CRC covers bytes 0..S-3.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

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

/// The value of the length field from its two bytes (little-endian).
#[inline(always)]
pub(crate) const fn length_from(bytes: [u8; 2]) -> u16 {
    u16::from_le_bytes(bytes)
}

/// The two bytes of the length field.
#[inline(always)]
pub(crate) const fn length_bytes(length: u16) -> [u8; 2] {
    length.to_le_bytes()
}

/// The value of the CRC field from its two bytes (big-endian).
#[inline(always)]
pub(crate) const fn crc_from(bytes: [u8; 2]) -> u16 {
    u16::from_be_bytes(bytes)
}

/// The two bytes of the CRC field.
#[inline(always)]
pub(crate) const fn crc_bytes(crc: u16) -> [u8; 2] {
    crc.to_be_bytes()
}
