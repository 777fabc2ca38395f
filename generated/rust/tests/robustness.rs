// Copied from runtime/rust/tests/robustness.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! Decoding never panics, and whatever it accepts re-encodes to the same bytes.

use xfgcu::{MAX_LENGTH, StreamParser, crc16, decode_any};

mod common;
use common::Rng;

/// Random candidates: real headers, a length field that fits, a version byte of this crate,
/// any order and body, and a correct CRC, so that decoding reaches the parameters.
fn candidate(rng: &mut Rng) -> Vec<u8> {
    let mut data = common::framed(rng);
    let len = data.len();
    data[4] = xfgcu::VERSIONS[rng.below(xfgcu::VERSIONS.len())];
    if rng.below(2) == 0 {
        data[37..69].fill(0);
    }
    let crc = crc16(&data[..len - 2]);
    data[len - 2..].copy_from_slice(&crc.to_be_bytes());
    data
}

#[test]
fn random_packets_decode_or_fail_cleanly_and_accepted_ones_are_lossless() {
    let mut rng = Rng(0x5EED_1234_ABCD_0001);
    let mut accepted = 0;
    for _ in 0..20_000 {
        let data = candidate(&mut rng);
        for cut in [data.len(), data.len() - 1, 70, 69, 5, 4, 3, 1, 0] {
            let _ = decode_any(&data[..cut]);
        }
        if let Ok(packet) = decode_any(&data) {
            accepted += 1;
            let mut out = [0u8; MAX_LENGTH];
            let n = packet.encode(&mut out).expect("a decoded packet encodes");
            assert_eq!(&out[..n], &data[..], "lossless");
        }
    }
    assert!(accepted > 1000, "{accepted} accepted");
}

#[test]
fn arbitrary_bytes_never_panic() {
    let mut rng = Rng(42);
    for _ in 0..20_000 {
        let len = rng.below(300);
        let data: Vec<u8> = (0..len).map(|_| rng.byte()).collect();
        let _ = decode_any(&data);
        let _ = xfgcu::decode(&data);
    }
}

#[test]
fn the_stream_parser_finds_packets_in_noise_whatever_the_chunking() {
    let mut rng = Rng(7);
    for _ in 0..200 {
        let mut stream = Vec::new();
        let mut expected = Vec::new();
        for _ in 0..1 + rng.below(6) {
            let noise = rng.below(40);
            stream.extend((0..noise).map(|_| rng.byte() & 0x7F)); // never a header byte
            let packet = loop {
                let c = candidate(&mut rng);
                if decode_any(&c).is_ok() {
                    break c;
                }
            };
            stream.extend_from_slice(&packet);
            expected.push(packet);
        }
        for chunk in [1, 3, 64, 1000] {
            let mut parser = StreamParser::new();
            let mut found = Vec::new();
            for part in stream.chunks(chunk) {
                parser.feed(part, |p| found.push(p.to_vec()));
            }
            parser.finish(|p| found.push(p.to_vec()));
            assert_eq!(found, expected, "chunk size {chunk}");
        }
    }
}
