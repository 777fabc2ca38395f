//! stream: the fuzzer's bytes are a chunking and a body. Fed whole or in those chunks, the
//! `StreamParser` gives the same packets and counters; every packet out has a valid CRC and
//! a consistent length field; and every byte is accounted for: packet bytes + skipped bytes
//! = body length. Anything else is a crash.
//!
//! Input layout: byte 0 = the number of chunk sizes k (mod 17), then k little-endian u16
//! sizes (each mod 301), then the body.
#![no_main]

use libfuzzer_sys::fuzz_target;
use xfgcu::StreamParser;

fn counters(p: &StreamParser) -> [usize; 6] {
    [
        p.packets(),
        p.skipped_bytes(),
        p.garbage_runs(),
        p.crc_errors(),
        p.bad_lengths(),
        p.incomplete(),
    ]
}

fuzz_target!(|data: &[u8]| {
    let k = usize::from(data.first().copied().unwrap_or(0) % 17);
    let mut sizes = Vec::with_capacity(k);
    let mut rest = data.get(1..).unwrap_or(&[]);
    for _ in 0..k {
        match rest {
            [lo, hi, tail @ ..] => {
                sizes.push(usize::from(u16::from_le_bytes([*lo, *hi])) % 301);
                rest = tail;
            }
            _ => break,
        }
    }
    let body = rest;

    let mut whole = StreamParser::new();
    let mut expected: Vec<Vec<u8>> = Vec::new();
    whole.feed(body, |p| expected.push(p.to_vec()));
    whole.finish(|p| expected.push(p.to_vec()));

    let mut chunked = StreamParser::new();
    let mut got: Vec<Vec<u8>> = Vec::new();
    let mut pos = 0;
    for n in sizes {
        let end = (pos + n).min(body.len());
        chunked.feed(&body[pos..end], |p| got.push(p.to_vec()));
        assert!(
            chunked.pending() <= xfgcu::MAX_LENGTH,
            "holds more than one packet"
        );
        pos = end;
    }
    chunked.feed(&body[pos..], |p| got.push(p.to_vec()));
    chunked.finish(|p| got.push(p.to_vec()));

    assert_eq!(got, expected, "chunking changed the packets");
    assert_eq!(
        counters(&chunked),
        counters(&whole),
        "chunking changed the counters"
    );
    assert_eq!(whole.packets(), expected.len());
    assert_eq!(whole.pending(), 0, "finish left bytes held");
    for p in &expected {
        let n = p.len();
        assert!((xfgcu::MIN_LENGTH..=xfgcu::MAX_LENGTH).contains(&n));
        assert_eq!(
            usize::from(u16::from_le_bytes([p[2], p[3]])),
            n,
            "length field"
        );
        let crc = u16::from_be_bytes([p[n - 2], p[n - 1]]);
        assert_eq!(
            xfgcu::crc16(&p[..n - 2]),
            crc,
            "a packet with a bad CRC came out"
        );
        assert!(
            xfgcu::check_frame(p).is_ok()
                || matches!(
                    xfgcu::check_frame(p),
                    Err(xfgcu::Error::UnsupportedVersion { .. })
                )
        );
    }
    let out: usize = expected.iter().map(Vec::len).sum();
    assert_eq!(
        out + whole.skipped_bytes(),
        body.len(),
        "bytes were lost or invented"
    );
});
