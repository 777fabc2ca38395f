// Copied from runtime/rust/tests/decode_into.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! `decode_into` returns what `decode` returns, error for error, and on success leaves in `out`
//! the packet `decode` returns, whatever `out` held before: a packet of the other direction or
//! with another version byte, the one before it, or what a failed decode left there.

use xfgcu::{Direction, Error, GcuPacket, HostPacket, Packet, VERSION, crc16, decode, decode_into};

mod common;
use common::Rng;

/// A packet of the newest version with real headers and a length field that fits, any order
/// and body; its CRC right (mostly) or wrong, its sub frame zero or not; a few orders whose
/// parameters are short enough to be right by chance, so that host packets decode too.
fn candidate(rng: &mut Rng) -> Vec<u8> {
    let mut data = common::framed(rng);
    let len = data.len();
    data[4] = if rng.below(20) == 0 {
        rng.byte()
    } else {
        VERSION
    };
    if rng.below(2) == 0 {
        data[37..69].fill(0);
    }
    if rng.below(2) == 0 {
        data[69] = [0x00, 0x01, 0x03, 0x06, 0x07, 0x10][rng.below(6)];
    }
    let mut crc = crc16(&data[..len - 2]);
    if rng.below(10) == 0 {
        crc ^= 1 << rng.below(16);
    }
    data[len - 2..].copy_from_slice(&crc.to_be_bytes());
    data
}

#[test]
fn decode_into_gives_what_decode_gives_whatever_out_held() {
    let mut rng = Rng(0x5EED_0018_1A70_0001);
    let mut kept = Packet::Host(Default::default());
    let (mut host, mut gcu, mut errors, mut switched) = (0, 0, 0, 0);
    for _ in 0..30_000 {
        let data = candidate(&mut rng);
        // the whole packet three times in eight, so that most calls reach the parameters
        for cut in [
            data.len(),
            data.len(),
            data.len(),
            data.len() - 1,
            72,
            70,
            4,
            0,
        ] {
            let data = &data[..cut.min(data.len())];
            let expected = decode(data);
            // `out` starts as what the last call left in it, or as a fresh packet of either
            // direction.
            let mut out = match rng.below(4) {
                0 => Packet::Host(HostPacket {
                    version: rng.byte(),
                    ..Default::default()
                }),
                1 => Packet::Gcu(GcuPacket {
                    version: rng.byte(),
                    ..Default::default()
                }),
                _ => kept,
            };
            let before = out.direction();
            let got = decode_into(data, &mut out);
            assert_eq!(got, expected.map(|_| ()), "{data:02X?}");
            match expected {
                Ok(packet) => {
                    // Debug too: `==` takes an unnamed pod code for the named one of its value
                    assert_eq!(out, packet, "{data:02X?}");
                    assert_eq!(format!("{out:?}"), format!("{packet:?}"));
                    match packet.direction() {
                        Direction::Host => host += 1,
                        Direction::Gcu => gcu += 1,
                    }
                    if packet.direction() != before {
                        switched += 1;
                    }
                }
                Err(Error::BadParams(_) | Error::BadCrc { .. }) => errors += 1,
                Err(_) => {}
            }
            kept = out;
        }
    }
    for (what, n) in [
        ("host packets decoded", host),
        ("GCU packets decoded", gcu),
        ("decoded into a packet of the other direction", switched),
        ("bad CRC or parameters", errors),
    ] {
        assert!(n > 1000, "{what}: only {n}");
    }
}
