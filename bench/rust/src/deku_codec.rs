//! The deku baseline: the packets of `model` parsed and written by deku's derived code.
//! deku describes the layout; the CRC and the length rules are checked around it.

use crate::model::{crc16, GcuPacket, HostPacket, Packet, Reject};
use deku::{DekuContainerRead, DekuContainerWrite};

/// Decodes one complete packet: CRC first, then deku parses, then every byte must have
/// been consumed and the length field must equal the packet's size.
pub fn decode(data: &[u8]) -> Result<Packet, Reject> {
    let n = data.len();
    if !(72..=257).contains(&n) {
        return Err(Reject::Frame);
    }
    let sent = u16::from_be_bytes([data[n - 2], data[n - 1]]);
    if crc16(&data[..n - 2]) != sent {
        return Err(Reject::Crc);
    }
    let packet = match data[0] {
        0xA8 => {
            let ((rest, _), p) = HostPacket::from_bytes((data, 0)).map_err(|_| Reject::Params)?;
            if !rest.is_empty() || usize::from(p.length) != n {
                return Err(Reject::Frame);
            }
            if p.version != 2 {
                return Err(Reject::Version);
            }
            Packet::Host(p)
        }
        0x8A => {
            let ((rest, _), p) = GcuPacket::from_bytes((data, 0)).map_err(|_| Reject::Params)?;
            if !rest.is_empty() || usize::from(p.length) != n {
                return Err(Reject::Frame);
            }
            if p.version != 2 {
                return Err(Reject::Version);
            }
            Packet::Gcu(p)
        }
        _ => return Err(Reject::Frame),
    };
    Ok(packet)
}

/// Encodes into `out` with deku's `to_slice`, then writes the CRC; returns the length.
pub fn encode(packet: &Packet, out: &mut [u8]) -> Result<usize, Reject> {
    let n = match packet {
        Packet::Host(p) => p.to_slice(out),
        Packet::Gcu(p) => p.to_slice(out),
    }
    .map_err(|_| Reject::Params)?;
    if n < 72 {
        return Err(Reject::Frame);
    }
    let crc = crc16(&out[..n - 2]);
    out[n - 2..n].copy_from_slice(&crc.to_be_bytes());
    Ok(n)
}
