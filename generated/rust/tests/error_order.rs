// Copied from runtime/rust/tests/error_order.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! When a packet fails several checks, every decoder reports the first of them in the order
//! `check_frame` documents (header, length, CRC, version), then the version and direction of
//! the decoder, then the parameters: whatever order the decoders make the checks in (they
//! look at the CRC late, issue 18), `decode_into` among them.

use xfgcu::{
    Direction, Error, Packet, VERSION, VERSIONS, check_frame, crc16, decode, decode_any,
    decode_gcu, decode_host, decode_into,
};

mod common;
use common::Rng;

/// A packet with real headers and a length field that fits, and any version byte, order and
/// body; its CRC right or wrong, its sub frame zero or not.
fn candidate(rng: &mut Rng) -> Vec<u8> {
    let mut data = common::framed(rng);
    let len = data.len();
    data[4] = match rng.below(4) {
        0 => rng.byte(),
        _ => VERSIONS[rng.below(VERSIONS.len())],
    };
    if rng.below(2) == 0 {
        data[37..69].fill(0);
    }
    if rng.below(3) == 0 {
        // a few orders with no parameters, to reach the packets that decode
        data[69] = [0x00, 0x01, 0x03, 0x10][rng.below(4)];
    }
    let mut crc = crc16(&data[..len - 2]);
    if rng.below(2) == 0 {
        crc ^= 1 << rng.below(16);
    }
    data[len - 2..].copy_from_slice(&crc.to_be_bytes());
    data
}

/// What a decoder of the newest version must return first, if anything, before it looks at
/// the parameters: check_frame's error, then the version, then (`expected`) the direction.
fn first_error(data: &[u8], expected: Option<Direction>) -> Option<Error> {
    let (direction, version) = match check_frame(data) {
        Err(e) => return Some(e),
        Ok(checked) => checked,
    };
    if version != VERSION {
        return Some(Error::UnsupportedVersion { version });
    }
    match expected {
        Some(e) if e != direction => Some(Error::BadHeader {
            offset: 0,
            byte: direction.header()[0],
        }),
        _ => None,
    }
}

#[test]
fn the_first_failing_check_is_the_error_in_the_documented_order() {
    let mut rng = Rng(0x5EED_0018_0000_0002);
    let (mut crc, mut version, mut direction, mut params, mut ok) = (0, 0, 0, 0, 0);
    for _ in 0..20_000 {
        let data = candidate(&mut rng);
        for cut in [data.len(), data.len() - 1, 72, 71, 5, 4, 3, 2, 1, 0] {
            let data = &data[..cut.min(data.len())];
            let any = decode_any(data);
            match check_frame(data) {
                Err(e) => assert_eq!(any.err(), Some(e), "decode_any {data:02X?}"),
                Ok(_) => assert!(
                    !matches!(any, Err(Error::BadCrc { .. })),
                    "decode_any {data:02X?}"
                ),
            }
            for (expected, result) in [
                (None, decode(data).map(|_| ())),
                (
                    None,
                    decode_into(data, &mut Packet::Gcu(Default::default())),
                ),
                (Some(Direction::Host), decode_host(data).map(|_| ())),
                (Some(Direction::Gcu), decode_gcu(data).map(|_| ())),
            ] {
                match first_error(data, expected) {
                    Some(e) => {
                        match e {
                            Error::BadCrc { .. } => crc += 1,
                            Error::UnsupportedVersion { .. } => version += 1,
                            Error::BadHeader { offset: 0, .. } if data.len() >= 4 => direction += 1,
                            _ => {}
                        }
                        assert_eq!(result, Err(e), "{expected:?} {data:02X?}");
                    }
                    None => match result {
                        Ok(()) => ok += 1,
                        Err(Error::BadParams(_)) => params += 1,
                        Err(e) => panic!("{expected:?} {data:02X?}: {e:?}"),
                    },
                }
            }
        }
    }
    // Every kind of clash was met many times.
    for (what, n) in [
        ("bad CRC", crc),
        ("version", version),
        ("direction", direction),
        ("parameters", params),
        ("decoded", ok),
    ] {
        assert!(n > 1000, "{what}: only {n}");
    }
}
