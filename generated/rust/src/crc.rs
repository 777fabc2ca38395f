//! CRC-16/XMODEM (poly 0x1021, init 0x0000), sent big-endian.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

/// The generator polynomial.
pub const CRC_POLY: u16 = 0x1021;
/// The initial value.
pub const CRC_INIT: u16 = 0x0000;
/// The CRC of the ASCII bytes `123456789`.
pub const CRC_CHECK: u16 = 0x31C3;

/// The 256-entry byte table, derived from the polynomial.
pub const CRC_TABLE: [u16; 256] = [
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7, 0x8108, 0x9129, 0xA14A, 0xB16B,
    0xC18C, 0xD1AD, 0xE1CE, 0xF1EF, 0x1231, 0x0210, 0x3273, 0x2252, 0x52B5, 0x4294, 0x72F7, 0x62D6,
    0x9339, 0x8318, 0xB37B, 0xA35A, 0xD3BD, 0xC39C, 0xF3FF, 0xE3DE, 0x2462, 0x3443, 0x0420, 0x1401,
    0x64E6, 0x74C7, 0x44A4, 0x5485, 0xA56A, 0xB54B, 0x8528, 0x9509, 0xE5EE, 0xF5CF, 0xC5AC, 0xD58D,
    0x3653, 0x2672, 0x1611, 0x0630, 0x76D7, 0x66F6, 0x5695, 0x46B4, 0xB75B, 0xA77A, 0x9719, 0x8738,
    0xF7DF, 0xE7FE, 0xD79D, 0xC7BC, 0x48C4, 0x58E5, 0x6886, 0x78A7, 0x0840, 0x1861, 0x2802, 0x3823,
    0xC9CC, 0xD9ED, 0xE98E, 0xF9AF, 0x8948, 0x9969, 0xA90A, 0xB92B, 0x5AF5, 0x4AD4, 0x7AB7, 0x6A96,
    0x1A71, 0x0A50, 0x3A33, 0x2A12, 0xDBFD, 0xCBDC, 0xFBBF, 0xEB9E, 0x9B79, 0x8B58, 0xBB3B, 0xAB1A,
    0x6CA6, 0x7C87, 0x4CE4, 0x5CC5, 0x2C22, 0x3C03, 0x0C60, 0x1C41, 0xEDAE, 0xFD8F, 0xCDEC, 0xDDCD,
    0xAD2A, 0xBD0B, 0x8D68, 0x9D49, 0x7E97, 0x6EB6, 0x5ED5, 0x4EF4, 0x3E13, 0x2E32, 0x1E51, 0x0E70,
    0xFF9F, 0xEFBE, 0xDFDD, 0xCFFC, 0xBF1B, 0xAF3A, 0x9F59, 0x8F78, 0x9188, 0x81A9, 0xB1CA, 0xA1EB,
    0xD10C, 0xC12D, 0xF14E, 0xE16F, 0x1080, 0x00A1, 0x30C2, 0x20E3, 0x5004, 0x4025, 0x7046, 0x6067,
    0x83B9, 0x9398, 0xA3FB, 0xB3DA, 0xC33D, 0xD31C, 0xE37F, 0xF35E, 0x02B1, 0x1290, 0x22F3, 0x32D2,
    0x4235, 0x5214, 0x6277, 0x7256, 0xB5EA, 0xA5CB, 0x95A8, 0x8589, 0xF56E, 0xE54F, 0xD52C, 0xC50D,
    0x34E2, 0x24C3, 0x14A0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405, 0xA7DB, 0xB7FA, 0x8799, 0x97B8,
    0xE75F, 0xF77E, 0xC71D, 0xD73C, 0x26D3, 0x36F2, 0x0691, 0x16B0, 0x6657, 0x7676, 0x4615, 0x5634,
    0xD94C, 0xC96D, 0xF90E, 0xE92F, 0x99C8, 0x89E9, 0xB98A, 0xA9AB, 0x5844, 0x4865, 0x7806, 0x6827,
    0x18C0, 0x08E1, 0x3882, 0x28A3, 0xCB7D, 0xDB5C, 0xEB3F, 0xFB1E, 0x8BF9, 0x9BD8, 0xABBB, 0xBB9A,
    0x4A75, 0x5A54, 0x6A37, 0x7A16, 0x0AF1, 0x1AD0, 0x2AB3, 0x3A92, 0xFD2E, 0xED0F, 0xDD6C, 0xCD4D,
    0xBDAA, 0xAD8B, 0x9DE8, 0x8DC9, 0x7C26, 0x6C07, 0x5C64, 0x4C45, 0x3CA2, 0x2C83, 0x1CE0, 0x0CC1,
    0xEF1F, 0xFF3E, 0xCF5D, 0xDF7C, 0xAF9B, 0xBFBA, 0x8FD9, 0x9FF8, 0x6E17, 0x7E36, 0x4E55, 0x5E74,
    0x2E93, 0x3EB2, 0x0ED1, 0x1EF0,
];

/// The CRC of `data`.
///
/// ```
/// assert_eq!(xfgcu::crc16(b"123456789"), xfgcu::CRC_CHECK);
/// assert_eq!(xfgcu::crc16(b"123456789"), 0x31C3);
/// ```
pub fn crc16(data: &[u8]) -> u16 {
    crc16_update(CRC_INIT, data)
}

/// Continues a CRC (before any final xor) over more bytes: `crc16_update(crc16_update(CRC_INIT, a), b)`
/// is the CRC of `a` followed by `b`.
///
/// By default one byte at a time through [`CRC_TABLE`] (512 bytes). With the `fast-crc`
/// feature, eight bytes at a time ("slice-by-8"): the eight table lookups of a block do not
/// wait for one another, where the byte-at-a-time loop waits for one table load per byte;
/// several times faster on a desktop CPU, for seven more tables (3584 bytes of flash). The
/// 0-7 bytes left over go through [`CRC_TABLE`] one at a time. The results are the same.
pub fn crc16_update(crc: u16, data: &[u8]) -> u16 {
    #[cfg(feature = "fast-crc")]
    let (crc, data) = by_words(crc, data);
    data.iter().fold(crc, |crc, &b| {
        let index = usize::from((crc >> 8) as u8 ^ b);
        crc.wrapping_shl(8) ^ CRC_TABLE.get(index).copied().unwrap_or(0)
    })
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

    /// The document's CalculateCrc16: one nibble at a time with its 16-entry table.
    fn nibble_crc(data: &[u8]) -> u16 {
        const NIBBLES: [u16; 16] = [
            0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7, 0x8108, 0x9129, 0xA14A,
            0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
        ];
        let mut crc = CRC_INIT;
        for &b in data {
            for nibble in [b >> 4, b & 0x0F] {
                let i = usize::from(((crc >> 12) as u8) ^ nibble);
                crc = crc.wrapping_shl(4) ^ NIBBLES[i];
            }
        }
        crc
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
        assert_eq!(crc16(&[]), CRC_INIT);
    }
}
