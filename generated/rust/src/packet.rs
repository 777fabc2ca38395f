//! Packets: framing, CRC, encode and decode.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit.
//!
//! Layout (both directions): header (2 bytes), length S (u16, the whole packet), protocol
//! version (1), main frame (32), sub frame (32), order (1), parameters or execution
//! state (S - 72 bytes), CRC-16 big-endian. The CRC covers bytes 0..S-3.
//! Every packet [`decode`] accepts, [`encode`] turns back into the same bytes.

use crate::commands::{Command, Feedback, MAX_PAYLOAD};
use crate::crc::crc16;
use crate::error::{Error, Invalid, Reason};
use crate::frames::{GcuMain, GcuSub, HostMain, HostSub};
use crate::wire::{byte, put, take};

/// The protocol version byte this codec writes (V0.2).
pub const VERSION: u8 = 2;
/// The protocol version bytes this codec reads.
pub const VERSIONS: [u8; 1] = [2];
/// The shortest packet: no parameter / no execution state.
pub const MIN_LENGTH: usize = 72;
/// The longest packet (the document's CRC routine takes a `uint8_t` length: S - 2 <= 255).
pub const MAX_LENGTH: usize = 257;
/// The header of a packet from the host.
pub const HOST_HEADER: [u8; 2] = [0xA8, 0xE5];
/// The header of a packet from the GCU.
pub const GCU_HEADER: [u8; 2] = [0x8A, 0x5E];

const LENGTH_AT: usize = 2;
const VERSION_AT: usize = 4;
const MAIN_AT: usize = 5;
const SUB_AT: usize = 37;
const ORDER_AT: usize = 69;
const PAYLOAD_AT: usize = 70;
const FRAME: usize = 32;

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
    /// use xfgcu::{HostPacket, Command, ZoomTo, CameraMask};
    /// let pkt = HostPacket { command: Command::ZoomTo(ZoomTo { cameras: CameraMask::CAMERA_1, zoom: 5000 }), ..Default::default() };
    /// let mut buf = [0u8; xfgcu::MAX_LENGTH];
    /// let n = pkt.encode(&mut buf).unwrap();
    /// assert_eq!(n, 75);
    /// assert_eq!(xfgcu::decode_host(&buf[..n]).unwrap(), pkt);
    /// ```
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        let mut payload = [0u8; MAX_PAYLOAD];
        let n = self.command.write_params(&mut payload)?;
        let sub = self.sub.map(|s| s.to_bytes());
        assemble(
            out,
            Direction::Host,
            self.version,
            &self.main.to_bytes(),
            sub.as_ref(),
            self.command.order(),
            payload.get(..n).unwrap_or(&[]),
        )
    }
}

impl GcuPacket {
    /// Encodes into `out` (at least [`MAX_LENGTH`] bytes always suffice); returns the packet's length.
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        let mut payload = [0u8; MAX_PAYLOAD];
        let n = self.feedback.write_payload(&mut payload)?;
        let sub = self.sub.map(|s| s.to_bytes());
        assemble(
            out,
            Direction::Gcu,
            self.version,
            &self.main.to_bytes(),
            sub.as_ref(),
            self.feedback.order(),
            payload.get(..n).unwrap_or(&[]),
        )
    }
}

fn assemble(
    out: &mut [u8],
    direction: Direction,
    version: u8,
    main: &[u8; FRAME],
    sub: Option<&[u8; FRAME]>,
    order: u8,
    payload: &[u8],
) -> Result<usize, Error> {
    if !VERSIONS.contains(&version) {
        return Err(Error::InvalidValue(Invalid {
            field: "version",
            value: i64::from(version),
            reason: Reason::UnsupportedVersion,
        }));
    }
    let length = MIN_LENGTH.saturating_add(payload.len());
    if out.len() < length {
        return Err(Error::BufferTooSmall {
            needed: length,
            len: out.len(),
        });
    }
    let crc_at = length.saturating_sub(2);
    put(out, 0, &direction.header());
    put(
        out,
        LENGTH_AT,
        &u16::try_from(length).unwrap_or(u16::MAX).to_le_bytes(),
    );
    put(out, VERSION_AT, &[version]);
    put(out, MAIN_AT, main);
    put(out, SUB_AT, sub.unwrap_or(&[0; FRAME]));
    put(out, ORDER_AT, &[order]);
    put(out, PAYLOAD_AT, payload);
    let crc = crc16(out.get(..crc_at).unwrap_or(&[]));
    put(out, crc_at, &crc.to_be_bytes());
    Ok(length)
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

/// Checks header, length, CRC and version of one packet; returns who sent it.
///
/// The checks, in this order: the header bytes present ([`Error::BadHeader`]), at least 4
/// bytes ([`Error::Truncated`]), 72 <= S <= 257 ([`Error::BadLength`]), at least S bytes
/// ([`Error::Truncated`]), exactly S bytes ([`Error::BadLength`]), the CRC ([`Error::BadCrc`]),
/// the version ([`Error::UnsupportedVersion`]).
pub fn check_frame(data: &[u8]) -> Result<Direction, Error> {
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
    Ok(direction)
}

/// Decodes exactly one packet, of either direction.
///
/// See [`check_frame`] for the checks before the parameters; then the parameters (host) or
/// execution state (GCU) must fit the order ([`Error::BadParams`]). Never panics.
///
/// ```
/// let pkt = xfgcu::decode(&[0xA8, 0xE5, 0x48, 0x00]);
/// assert_eq!(pkt.unwrap_err(), xfgcu::Error::Truncated { len: 4, needed: 72 });
/// ```
pub fn decode(data: &[u8]) -> Result<Packet, Error> {
    let direction = check_frame(data)?;
    let version = byte(data, VERSION_AT);
    let main: [u8; FRAME] = take(data, MAIN_AT);
    let sub: [u8; FRAME] = take(data, SUB_AT);
    let has_sub = sub != [0; FRAME];
    let order = byte(data, ORDER_AT);
    let payload = data
        .get(PAYLOAD_AT..data.len().saturating_sub(2))
        .unwrap_or(&[]);
    Ok(match direction {
        Direction::Host => Packet::Host(HostPacket {
            version,
            main: HostMain::from_bytes(&main),
            sub: has_sub.then(|| HostSub::from_bytes(&sub)),
            command: Command::read_params(order, payload)?,
        }),
        Direction::Gcu => Packet::Gcu(GcuPacket {
            version,
            main: GcuMain::from_bytes(&main),
            sub: has_sub.then(|| GcuSub::from_bytes(&sub)),
            feedback: Feedback::read_payload(order, payload)?,
        }),
    })
}

/// Decodes one packet that must come from the host ([`Error::BadHeader`] otherwise).
pub fn decode_host(data: &[u8]) -> Result<HostPacket, Error> {
    match decode(data)? {
        Packet::Host(p) => Ok(p),
        Packet::Gcu(_) => Err(Error::BadHeader {
            offset: 0,
            byte: GCU_HEADER[0],
        }),
    }
}

/// Decodes one packet that must come from the GCU ([`Error::BadHeader`] otherwise).
pub fn decode_gcu(data: &[u8]) -> Result<GcuPacket, Error> {
    match decode(data)? {
        Packet::Gcu(p) => Ok(p),
        Packet::Host(_) => Err(Error::BadHeader {
            offset: 0,
            byte: HOST_HEADER[0],
        }),
    }
}
