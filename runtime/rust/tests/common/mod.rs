// SPDX-License-Identifier: MIT OR Apache-2.0
//! What the integration tests share: a small deterministic generator (xorshift64*), so that
//! they need no dependency.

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
