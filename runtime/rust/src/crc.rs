// SPDX-License-Identifier: MIT OR Apache-2.0
//! The packet CRC, an MSB-first CRC-16 with the spec's parameters (`crc/table.rs`): one byte
//! at a time through its 256-entry table, or eight at a time with the `fast-crc` feature.

mod table;

#[cfg(test)]
use table::CRC_NIBBLES;
use table::CRC_XOR_OUT;
pub use table::{CRC_CHECK, CRC_INIT, CRC_POLY, CRC_TABLE};

/// The CRC of `data`.
///
/// ```
/// assert_eq!(xfgcu::crc16(b"123456789"), xfgcu::CRC_CHECK);
/// ```
pub fn crc16(data: &[u8]) -> u16 {
    crc16_update(CRC_INIT, data) ^ CRC_XOR_OUT
}
/// Continues a CRC (before any final xor) over more bytes: `crc16_update(crc16_update(CRC_INIT, a), b)`
/// is the CRC of `a` followed by `b`.
///
/// By default one byte at a time through [`CRC_TABLE`] (512 bytes). With the `fast-crc`
/// feature, eight bytes at a time ("slice-by-8"): the eight table lookups of a block do not
/// wait for one another, where the byte-at-a-time loop waits for one table load per byte;
/// several times faster on a desktop CPU, for seven more tables (3584 bytes of flash). The
/// 0-7 bytes left over take one more step through the same tables. The results are the same.
// With `fast-crc` never inlined: decode, encode and the stream parser would each carry a copy
// of its two loops in a microcontroller's flash.
#[cfg_attr(feature = "fast-crc", inline(never))]
pub fn crc16_update(crc: u16, data: &[u8]) -> u16 {
    #[cfg(feature = "fast-crc")]
    let crc = {
        let (crc, rest) = by_words(crc, data);
        by_slices(crc, rest)
    };
    #[cfg(not(feature = "fast-crc"))]
    let crc = data.iter().fold(crc, |crc, &b| {
        let index = usize::from((crc >> 8) as u8 ^ b);
        crc.wrapping_shl(8) ^ CRC_TABLE.get(index).copied().unwrap_or(0)
    });
    crc
}

/// The CRC over the whole 8-byte blocks of `data`, and the bytes left over.
#[cfg(feature = "fast-crc")]
#[inline(always)]
fn by_words(crc: u16, data: &[u8]) -> (u16, &[u8]) {
    let mut blocks = data.chunks_exact(8);
    // Each byte read from memory where it is used (one load each, folded into the table
    // lookup's address), not one 8-byte load taken apart with shifts: 13 fewer instructions
    // per block on x86-64.
    let crc = (&mut blocks).fold(crc, |crc, block| {
        let &[a, b, c, d, e, f, g, h] = <&[u8; 8]>::try_from(block).unwrap_or(&[0; 8]);
        // The last six bytes' lookups do not depend on `crc`: combine them first, off the
        // critical path, then add the two that do.
        let independent =
            (slice(5, c) ^ slice(4, d)) ^ (slice(3, e) ^ slice(2, f)) ^ (slice(1, g) ^ slice(0, h));
        let [hi, lo] = crc.to_be_bytes();
        (slice(7, hi ^ a) ^ slice(6, lo ^ b)) ^ independent
    });
    (crc, blocks.remainder())
}

/// The CRC over the 0-7 bytes after the last whole block, as one shorter block: the byte
/// with `k` bytes after it goes through `CRC_SLICES[k]`. One table lookup on the register's
/// path, where a byte at a time takes one per byte: a packet's CRC covers its length less
/// two, which leaves 6 or 7 bytes over for most packets (issue 18).
#[cfg(feature = "fast-crc")]
#[inline(always)]
fn by_slices(crc: u16, rest: &[u8]) -> u16 {
    let [hi, lo] = crc.to_be_bytes();
    match rest {
        [] => crc,
        [a] => u16::from(lo).wrapping_shl(8) ^ slice(0, hi ^ a),
        [a, b, more @ ..] => {
            let independent = more
                .iter()
                .rev()
                .enumerate()
                .fold(0, |sum, (k, &byte)| sum ^ slice(k, byte));
            let k = more.len();
            (slice(k.saturating_add(1), hi ^ a) ^ slice(k, lo ^ b)) ^ independent
        }
    }
}

/// `CRC_SLICES[k][i]`: the CRC register after byte `i` enters an all-zero register and `k`
/// zero bytes follow it (`CRC_SLICES[0]` is [`CRC_TABLE`]).
#[cfg(feature = "fast-crc")]
const CRC_SLICES: [[u16; 256]; 8] = slice_tables();

#[cfg(feature = "fast-crc")]
#[inline(always)]
fn slice(k: usize, byte: u8) -> u16 {
    CRC_SLICES
        .get(k)
        .and_then(|t| t.get(usize::from(byte)))
        .copied()
        .unwrap_or(0)
}

// Evaluated by the compiler: an index out of bounds here would fail the build, not panic.
#[cfg(feature = "fast-crc")]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)]
const fn slice_tables() -> [[u16; 256]; 8] {
    let mut tables = [CRC_TABLE; 8];
    let mut k = 1;
    while k < 8 {
        let mut i = 0;
        while i < 256 {
            let prev = tables[k - 1][i];
            tables[k][i] = prev.wrapping_shl(8) ^ CRC_TABLE[(prev >> 8) as usize];
            i += 1;
        }
        k += 1;
    }
    tables
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The document's CalculateCrc16: one nibble at a time with its 16-entry table (and the
    /// spec's final xor).
    fn nibble_crc(data: &[u8]) -> u16 {
        let mut crc = CRC_INIT;
        for &b in data {
            for nibble in [b >> 4, b & 0x0F] {
                let i = usize::from(((crc >> 12) as u8) ^ nibble);
                crc = crc.wrapping_shl(4) ^ CRC_NIBBLES[i];
            }
        }
        crc ^ CRC_XOR_OUT
    }

    #[test]
    fn table_matches_the_polynomial_and_the_documents_routine() {
        for (i, &entry) in CRC_TABLE.iter().enumerate() {
            let mut crc = (i as u16).wrapping_shl(8);
            for _ in 0..8 {
                crc = if crc & 0x8000 != 0 {
                    crc.wrapping_shl(1) ^ CRC_POLY
                } else {
                    crc.wrapping_shl(1)
                };
            }
            assert_eq!(entry, crc, "table entry {i}");
        }
        let data: [u8; 300] = core::array::from_fn(|i| (i * 7 + 3) as u8);
        assert_eq!(crc16(&data), nibble_crc(&data));
        // Every split into words and a remainder, at every start (with and without `fast-crc`).
        for start in 0..8 {
            for len in 0..60 {
                let part = &data[start..start + len];
                assert_eq!(crc16(part), nibble_crc(part), "start {start}, length {len}");
                let (a, b) = part.split_at(len / 3);
                assert_eq!(
                    crc16_update(crc16_update(CRC_INIT, a), b),
                    crc16_update(CRC_INIT, part)
                );
            }
        }
        assert_eq!(crc16(b"123456789"), CRC_CHECK);
        assert_eq!(crc16(&[]), CRC_INIT ^ CRC_XOR_OUT);
    }
}
