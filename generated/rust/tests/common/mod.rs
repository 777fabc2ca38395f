// Copied from runtime/rust/tests/common/mod.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//! What the integration tests share: a small deterministic generator (xorshift64*), so that
//! they need no dependency, and the random packets they start from.

use xfgcu::{GCU_HEADER, HOST_HEADER, MIN_LENGTH};

/// xorshift64*, seeded by the test.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0.wrapping_shl(25);
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn byte(&mut self) -> u8 {
        (self.next() >> 56) as u8
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Random bytes with the header of either direction and a length field that fits (up to 15
/// parameter bytes), the version byte and CRC field left random: each test sets what it needs.
#[allow(dead_code)] // not every test that shares this module builds packets
pub fn framed(rng: &mut Rng) -> Vec<u8> {
    let len = MIN_LENGTH + rng.below(16);
    let mut data: Vec<u8> = (0..len).map(|_| rng.byte()).collect();
    data[..2].copy_from_slice(if rng.below(2) == 0 {
        &HOST_HEADER
    } else {
        &GCU_HEADER
    });
    data[2..4].copy_from_slice(&(len as u16).to_le_bytes());
    data
}
