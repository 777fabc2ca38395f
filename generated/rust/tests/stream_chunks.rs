// Copied from runtime/rust/tests/stream_chunks.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! `StreamParser` finds the same packets and counts the same as a plain reference scanner
//! (the parser's rules written out over the whole stream at once: header pair, length limits,
//! CRC, one-byte resynchronisation), however the stream is cut into `feed` calls.

use xfgcu::{GcuPacket, HostPacket, MAX_LENGTH, MIN_LENGTH, StreamParser, crc16};

mod common;
use common::Rng;

const HEADERS: [[u8; 2]; 2] = [[0xA8, 0xE5], [0x8A, 0x5E]];

/// Packets found, then (packets, skipped, garbage runs, CRC errors, bad lengths, incomplete).
type Outcome = (Vec<Vec<u8>>, [usize; 6]);

fn limit(version: u8, order: u8, from_gcu: bool) -> usize {
    match version {
        1 => xfgcu::v0_1::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        2 => xfgcu::v0_2::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        _ => MAX_LENGTH,
    }
}

/// The rules over the whole stream, one decision at a time.
fn reference(stream: &[u8]) -> Outcome {
    let mut found = Vec::new();
    let mut n = [0usize; 6];
    let mut in_garbage = false;
    let mut at = 0;
    let drop = |n: &mut [usize; 6], in_garbage: &mut bool, k: usize| {
        n[1] += k;
        if !*in_garbage {
            n[2] += 1;
            *in_garbage = true;
        }
    };
    loop {
        let rest = &stream[at..];
        if rest.is_empty() {
            break;
        }
        let pair = rest
            .windows(2)
            .position(|w| HEADERS.contains(&[w[0], w[1]]));
        let start = match pair {
            Some(i) => i,
            None if HEADERS.iter().any(|h| h[0] == rest[rest.len() - 1]) => rest.len() - 1,
            None => rest.len(),
        };
        if start > 0 {
            drop(&mut n, &mut in_garbage, start);
            at += start;
            continue;
        }
        // Decide the candidate at `at`; `None` means it needs bytes the stream does not have.
        let verdict = (|| {
            if rest.len() < 4 {
                return None;
            }
            let length = usize::from(u16::from_le_bytes([rest[2], rest[3]]));
            if !(MIN_LENGTH..=MAX_LENGTH).contains(&length) {
                return Some(Err(4));
            }
            if rest.len() < 70 {
                return None;
            }
            if length > limit(rest[4], rest[69], rest[0] == 0x8A) {
                return Some(Err(4));
            }
            if rest.len() < length {
                return None;
            }
            let sent = u16::from_be_bytes([rest[length - 2], rest[length - 1]]);
            if crc16(&rest[..length - 2]) != sent {
                return Some(Err(3));
            }
            Some(Ok(length))
        })();
        match verdict {
            Some(Ok(length)) => {
                found.push(rest[..length].to_vec());
                n[0] += 1;
                in_garbage = false;
                at += length;
            }
            Some(Err(counter)) => {
                n[counter] += 1;
                drop(&mut n, &mut in_garbage, 1);
                at += 1;
            }
            None => {
                // The end of the stream (`finish`): the candidate is incomplete.
                n[5] += 1;
                drop(&mut n, &mut in_garbage, 1);
                at += 1;
            }
        }
    }
    (found, n)
}

fn parse(stream: &[u8], chunk: usize) -> Outcome {
    let mut parser = StreamParser::new();
    let mut found = Vec::new();
    for part in stream.chunks(chunk) {
        parser.feed(part, |p| found.push(p.to_vec()));
        assert!(parser.pending() < MAX_LENGTH);
    }
    parser.finish(|p| found.push(p.to_vec()));
    let n = [
        parser.packets(),
        parser.skipped_bytes(),
        parser.garbage_runs(),
        parser.crc_errors(),
        parser.bad_lengths(),
        parser.incomplete(),
    ];
    (found, n)
}

/// Valid packets of both directions and versions, some damaged, between random bytes, false
/// header pairs, impossible and too long length fields, and cut-off packets.
fn stream(rng: &mut Rng) -> Vec<u8> {
    let mut buf = [0u8; MAX_LENGTH];
    let mut out = Vec::new();
    for _ in 0..40 {
        match rng.below(8) {
            0 | 1 => {
                let n = HostPacket::default().encode(&mut buf).expect("host");
                let mut p = buf[..n].to_vec();
                p[5 + rng.below(32)] = rng.byte();
                let crc = crc16(&p[..n - 2]);
                p[n - 2..].copy_from_slice(&crc.to_be_bytes());
                out.extend_from_slice(&p);
            }
            2 => {
                let n = GcuPacket::default().encode(&mut buf).expect("gcu");
                out.extend_from_slice(&buf[..n]);
            }
            3 => {
                // a damaged packet (its CRC no longer matches), or one cut short
                let n = HostPacket::default().encode(&mut buf).expect("host");
                let mut p = buf[..n].to_vec();
                if rng.below(2) == 0 {
                    p[10] ^= 0x40;
                } else {
                    p.truncate(rng.below(n));
                }
                out.extend_from_slice(&p);
            }
            4 => {
                // a false header pair with any length field
                out.extend_from_slice(&HEADERS[rng.below(2)]);
                out.extend_from_slice(&(rng.below(300) as u16).to_le_bytes());
            }
            5 => out.push(HEADERS[rng.below(2)][0]),
            _ => {
                let k = rng.below(90);
                out.extend((0..k).map(|_| rng.byte()));
            }
        }
    }
    out
}

#[test]
fn any_chunking_matches_the_reference() {
    let mut rng = Rng(0x5EED_0018_0000_0001);
    let mut packets = 0;
    for round in 0..60 {
        let data = stream(&mut rng);
        let want = reference(&data);
        packets += want.0.len();
        for chunk in [
            1,
            2,
            3,
            5,
            16,
            17,
            71,
            72,
            256,
            257,
            258,
            4096,
            data.len().max(1),
        ] {
            assert_eq!(
                parse(&data, chunk),
                want,
                "round {round}, chunks of {chunk}"
            );
        }
    }
    assert!(packets > 300, "only {packets} packets in the streams");
}
