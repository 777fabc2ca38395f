//! Packets of protocol V0.2 (version byte 2): encode and decode.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Layout (both directions): header (2 bytes), length S (u16, the whole packet), protocol
//! version (1), main frame (32), sub frame (32), order (1), parameters or execution
//! state (S - 72 bytes), CRC-16 big-endian. The CRC covers bytes 0..S-3.
//! Every packet [`decode`] accepts, [`encode`] turns back into the same bytes.

use super::commands::{Command, Feedback};
use super::frames::{GcuMain, GcuSub, HostMain, HostSub};
use crate::error::Error;
#[allow(unused_imports)]
use crate::framing::MAX_LENGTH;
use crate::framing::{
    Direction, FRAME, GCU_HEADER, HOST_HEADER, MAIN_AT, ORDER_AT, PAYLOAD_AT, SUB_AT, VERSION_AT,
    after_crc, check_room, frame_at, frame_error, frame_mut, seal, valid_crc, valid_header,
};
use crate::wire::{byte, put};

/// The protocol version byte of this module (V0.2).
pub const VERSION: u8 = 2;
/// The wire fingerprint of this revision: 32 bits over everything that decides its bytes
/// (`python -m generator fingerprint` lists them; in the spirit of MAVLink's CRC_EXTRA).
pub const FINGERPRINT: u32 = 0xE8A50FE7;

/// A packet from the host computer to the GCU.
///
/// `sub` is `None` when bytes 37-68 are all zero (no sub-frame data).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct HostPacket {
    /// The protocol version byte (byte 4).
    pub version: u8,
    /// The main data frame.
    pub main: HostMain,
    /// The sub data frame, if any.
    pub sub: Option<HostSub>,
    /// The order and its parameters.
    pub command: Command,
}

/// A packet from the GCU to the host computer.
///
/// `sub` is `None` when bytes 37-68 are all zero (no or illegal sub frame requested).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct GcuPacket {
    /// The protocol version byte (byte 4).
    pub version: u8,
    /// The main data frame.
    pub main: GcuMain,
    /// The sub data frame, if any.
    pub sub: Option<GcuSub>,
    /// The order and its execution state.
    pub feedback: Feedback,
}

impl Default for HostPacket {
    fn default() -> Self {
        Self {
            version: VERSION,
            main: Default::default(),
            sub: None,
            command: Command::default(),
        }
    }
}

impl Default for GcuPacket {
    fn default() -> Self {
        Self {
            version: VERSION,
            main: Default::default(),
            sub: None,
            feedback: Feedback::default(),
        }
    }
}

/// A packet of either direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Packet {
    /// From the host.
    Host(HostPacket),
    /// From the GCU.
    Gcu(GcuPacket),
}

impl From<HostPacket> for Packet {
    fn from(p: HostPacket) -> Self {
        Self::Host(p)
    }
}

impl From<GcuPacket> for Packet {
    fn from(p: GcuPacket) -> Self {
        Self::Gcu(p)
    }
}

impl Packet {
    /// Who sent the packet.
    pub const fn direction(&self) -> Direction {
        match self {
            Self::Host(_) => Direction::Host,
            Self::Gcu(_) => Direction::Gcu,
        }
    }

    /// The protocol version byte.
    pub const fn version(&self) -> u8 {
        match self {
            Self::Host(p) => p.version,
            Self::Gcu(p) => p.version,
        }
    }

    /// The order byte.
    pub const fn order(&self) -> u8 {
        match self {
            Self::Host(p) => p.command.order(),
            Self::Gcu(p) => p.feedback.order(),
        }
    }

    /// Encodes into `out`; see [`encode`].
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        encode(self, out)
    }
}

impl HostPacket {
    /// Encodes into `out` (at least [`MAX_LENGTH`] bytes always suffice); returns the packet's length.
    ///
    /// ```
    /// use xfgcu::v0_2::{HostPacket, Command, ZoomTo, CameraMask};
    /// let pkt = HostPacket { command: Command::ZoomTo(ZoomTo { cameras: CameraMask::CAMERA_1, zoom: 5000 }), ..Default::default() };
    /// let mut buf = [0u8; xfgcu::MAX_LENGTH];
    /// let n = pkt.encode(&mut buf).unwrap();
    /// assert_eq!(n, 75);
    /// assert_eq!(xfgcu::v0_2::decode_host(&buf[..n]).unwrap(), pkt);
    /// ```
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        let length = check_room(
            out,
            self.version,
            VERSION,
            self.command.checked_params_len()?,
        )?;
        let out = out.get_mut(..length).unwrap_or(&mut []);
        put(out, 0, &HOST_HEADER);
        if let Some(b) = frame_mut(out, MAIN_AT) {
            self.main.write_into(b);
        }
        if let Some(b) = frame_mut(out, SUB_AT) {
            match &self.sub {
                Some(sub) => sub.write_into(b),
                None => b.fill(0),
            }
        }
        put(out, ORDER_AT, &[self.command.order()]);
        self.command
            .write_params(out.get_mut(PAYLOAD_AT..).unwrap_or(&mut []));
        Ok(seal(out, self.version))
    }
}

impl GcuPacket {
    /// Encodes into `out` (at least [`MAX_LENGTH`] bytes always suffice); returns the packet's length.
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        self.feedback.validate()?;
        let length = check_room(out, self.version, VERSION, self.feedback.payload_len())?;
        let out = out.get_mut(..length).unwrap_or(&mut []);
        put(out, 0, &GCU_HEADER);
        if let Some(b) = frame_mut(out, MAIN_AT) {
            self.main.write_into(b);
        }
        if let Some(b) = frame_mut(out, SUB_AT) {
            match &self.sub {
                Some(sub) => sub.write_into(b),
                None => b.fill(0),
            }
        }
        put(out, ORDER_AT, &[self.feedback.order()]);
        self.feedback
            .write_payload(out.get_mut(PAYLOAD_AT..).unwrap_or(&mut []));
        Ok(seal(out, self.version))
    }
}

/// Encodes `packet` into `out`; returns the packet's length.
///
/// Command parameters are checked (ranges, enums, constants) and an execution state for an
/// order without one is refused ([`Error::InvalidValue`]), as is a version this codec does
/// not write. `out` needs the packet's length ([`Error::BufferTooSmall`]); [`MAX_LENGTH`]
/// bytes always suffice. Nothing past the packet's length is written.
pub fn encode(packet: &Packet, out: &mut [u8]) -> Result<usize, Error> {
    match packet {
        Packet::Host(p) => p.encode(out),
        Packet::Gcu(p) => p.encode(out),
    }
}

/// Decodes exactly one packet of this protocol version (2), of either direction.
///
/// See [`check_frame`](crate::check_frame) for the checks before the parameters; a version byte other than
/// 2 is [`Error::UnsupportedVersion`] (`xfgcu::decode_any` reads every version). Then
/// the parameters (host) or execution state (GCU) must fit the order ([`Error::BadParams`]).
/// Never panics.
///
/// ```
/// let pkt = xfgcu::v0_2::decode(&[0xA8, 0xE5, 0x48, 0x00]);
/// assert_eq!(pkt.unwrap_err(), xfgcu::Error::Truncated { len: 4, needed: 72 });
/// ```
pub fn decode(data: &[u8]) -> Result<Packet, Error> {
    decode_from(data, None)
}

/// Decodes one packet as [`decode`] does, into `out` instead of a returned value: the same
/// checks, the same errors, and on success the packet [`decode`] returns. Nothing is copied
/// out of a temporary: with `fast-crc` on x86-64 it measured 6-8% faster than [`decode`] in
/// some places of `out` in memory and 4-12% slower in others (issue 18). `out` can live
/// where the caller keeps it (a `static` on a microcontroller, one packet reused for every
/// read) rather than on the stack.
///
/// On an error, `out` holds some valid packet, not always the one it held before: the frames
/// are written into it before the CRC is known. Keep the last good packet elsewhere if it
/// must survive a bad one. Never panics.
///
/// ```
/// let mut pkt = xfgcu::v0_2::Packet::Host(Default::default());
/// let err = xfgcu::v0_2::decode_into(&[0xA8, 0xE5, 0x48, 0x00], &mut pkt).unwrap_err();
/// assert_eq!(err, xfgcu::Error::Truncated { len: 4, needed: 72 });
/// ```
pub fn decode_into(data: &[u8], out: &mut Packet) -> Result<(), Error> {
    let Some(direction) = valid_header(data) else {
        return Err(frame_error(data));
    };
    let version = byte(data, VERSION_AT);
    if version != VERSION {
        return Err(after_crc(data, Error::UnsupportedVersion { version }));
    }
    let Some((head, rest)) = data.split_first_chunk::<PAYLOAD_AT>() else {
        return Err(frame_error(data));
    };
    let payload = rest.get(..rest.len().saturating_sub(2)).unwrap_or(&[]);
    let main = frame_at(head, MAIN_AT);
    let sub = frame_at(head, SUB_AT);
    let has_sub = sub != &[0; FRAME];
    let order = byte(head, ORDER_AT);
    // The checks and reads above are decode_from's and decode_body's, written out again: the
    // same lines as helpers that return a `Result` cost this function 2% (issue 18). The
    // frames go into `out` as they are read and the command after the CRC, through the same
    // `read_params` arms as decode's, so that no value is held across the CRC's call.
    match direction {
        Direction::Host => {
            if !matches!(out, Packet::Host(_)) {
                *out = Packet::Host(HostPacket::default());
            }
            // Always a host packet now; the `else` is never taken.
            let Packet::Host(p) = out else {
                return Err(frame_error(data));
            };
            p.version = VERSION;
            p.main = HostMain::from_bytes(main);
            p.sub = has_sub.then(|| HostSub::from_bytes(sub));
            if !valid_crc(data) {
                return Err(frame_error(data));
            }
            Command::read_params(order, payload, |command| p.command = command)
        }
        Direction::Gcu => {
            if !matches!(out, Packet::Gcu(_)) {
                *out = Packet::Gcu(GcuPacket::default());
            }
            // Always a GCU packet now; the `else` is never taken.
            let Packet::Gcu(p) = out else {
                return Err(frame_error(data));
            };
            p.version = VERSION;
            p.main = GcuMain::from_bytes(main);
            p.sub = has_sub.then(|| GcuSub::from_bytes(sub));
            if !valid_crc(data) {
                return Err(frame_error(data));
            }
            Feedback::read_payload(order, payload, |feedback| p.feedback = feedback)
        }
    }
}

/// Decodes one packet that must come from the host: [`Error::BadHeader`] for a GCU packet,
/// right after the framing checks (before its parameters are looked at).
pub fn decode_host(data: &[u8]) -> Result<HostPacket, Error> {
    match decode_from(data, Some(Direction::Host))? {
        Packet::Host(p) => Ok(p),
        Packet::Gcu(_) => Err(Error::BadHeader {
            offset: 0,
            byte: GCU_HEADER[0],
        }),
    }
}

/// Decodes one packet that must come from the GCU: [`Error::BadHeader`] for a host packet,
/// right after the framing checks (before its execution state is looked at).
pub fn decode_gcu(data: &[u8]) -> Result<GcuPacket, Error> {
    match decode_from(data, Some(Direction::Gcu))? {
        Packet::Gcu(p) => Ok(p),
        Packet::Host(_) => Err(Error::BadHeader {
            offset: 0,
            byte: HOST_HEADER[0],
        }),
    }
}

/// [`decode`], [`decode_host`] and [`decode_gcu`], with the framing checks: inlined into each,
/// so that a decode is one call with one prologue, and `decode_host` (`decode_gcu`) keeps only
/// the host (GCU) half (issue 18).
#[inline(always)]
fn decode_from(data: &[u8], expected: Option<Direction>) -> Result<Packet, Error> {
    let Some(direction) = valid_header(data) else {
        return Err(frame_error(data));
    };
    // The checks that come after the CRC's in the documented order come first here (the CRC
    // runs later, see decode_body): an error they find goes through `after_crc`, which
    // returns the CRC's error instead when the CRC is wrong too.
    let version = byte(data, VERSION_AT);
    if version != VERSION {
        return Err(after_crc(data, Error::UnsupportedVersion { version }));
    }
    if expected.is_some_and(|e| e != direction) {
        return Err(after_crc(
            data,
            Error::BadHeader {
                offset: 0,
                byte: direction.header()[0],
            },
        ));
    }
    decode_body(data, direction, true)
}

/// Decodes a packet whose header and length field passed [`check_frame`](crate::check_frame)
/// and whose version byte is this module's: the rest of `decode_from`, and `xfgcu::decode_any`
/// after its `check_frame` (`check_crc` false: the CRC is checked already).
#[inline(always)]
pub(crate) fn decode_body(
    data: &[u8],
    direction: Direction,
    check_crc: bool,
) -> Result<Packet, Error> {
    // valid_header saw at least MIN_LENGTH = PAYLOAD_AT + 2 bytes: the bytes up to the order
    // byte as one array, and the parameters or execution state between it and the CRC.
    let Some((head, rest)) = data.split_first_chunk::<PAYLOAD_AT>() else {
        return Err(frame_error(data));
    };
    let payload = rest.get(..rest.len().saturating_sub(2)).unwrap_or(&[]);
    // The frames are read in place (a copy to the stack first costs store-forwarding stalls),
    // at constant offsets of `head`.
    let main = frame_at(head, MAIN_AT);
    let sub = frame_at(head, SUB_AT);
    let has_sub = sub != &[0; FRAME];
    let order = byte(head, ORDER_AT);
    // The frames are read before the CRC runs and the parameters after it (issue 18): the
    // CRC's loop is one long chain of dependent table loads, and the frames' loads and
    // stores, which do not wait for it, fill its gaps (the byte-table decode 7% faster).
    // Reading the parameters before it too made the newest-only Cortex-M4 build a third
    // larger. Then the match on the order, each of whose arms writes its command and the
    // frames straight into the returned packet (see `Command::read_params`). This match is
    // the function's value, so that nothing is gathered into a temporary on the way.
    match direction {
        Direction::Host => {
            let main = HostMain::from_bytes(main);
            let sub = has_sub.then(|| HostSub::from_bytes(sub));
            if check_crc && !valid_crc(data) {
                return Err(frame_error(data));
            }
            Command::read_params(order, payload, move |command| {
                Packet::Host(HostPacket {
                    version: VERSION,
                    main,
                    sub,
                    command,
                })
            })
        }
        Direction::Gcu => {
            let main = GcuMain::from_bytes(main);
            let sub = has_sub.then(|| GcuSub::from_bytes(sub));
            if check_crc && !valid_crc(data) {
                return Err(frame_error(data));
            }
            Feedback::read_payload(order, payload, move |feedback| {
                Packet::Gcu(GcuPacket {
                    version: VERSION,
                    main,
                    sub,
                    feedback,
                })
            })
        }
    }
}
