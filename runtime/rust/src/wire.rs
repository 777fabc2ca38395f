// SPDX-License-Identifier: MIT OR Apache-2.0
//! Panic-free byte access and rounding, shared by every module.

use crate::error::{Error, Invalid};

/// `N` bytes of `data` from `at`, or zeros where `data` is shorter (callers check lengths first).
pub(crate) fn take<const N: usize>(data: &[u8], at: usize) -> [u8; N] {
    data.get(at..at.saturating_add(N))
        .and_then(|s| s.try_into().ok())
        .unwrap_or([0; N])
}

/// The byte at `at`, or 0 past the end (callers check lengths first).
pub(crate) fn byte(data: &[u8], at: usize) -> u8 {
    data.get(at).copied().unwrap_or(0)
}

/// Copies `bytes` into `out` at `at`; nothing past the end of `out` is written.
pub(crate) fn put(out: &mut [u8], at: usize, bytes: &[u8]) {
    if let Some(dst) = out.get_mut(at..at.saturating_add(bytes.len())) {
        dst.copy_from_slice(bytes);
    }
}

/// `x` rounded half to even (as Python's `round`) into an integer type; a value the type
/// cannot hold, or a NaN or infinity, is [`Error::InvalidValue`] naming `field`.
pub(crate) fn round_to<T: TryFrom<i64>>(x: f64, field: &'static str) -> Result<T, Error> {
    // Within +-2^53 every integer is exact, so truncation and the fraction are exact too.
    if !(x > -9.0e15 && x < 9.0e15) {
        let clamped = if x > 0.0 { i64::MAX } else { i64::MIN };
        return Err(Error::InvalidValue(Invalid::out_of_range(field, clamped)));
    }
    #[allow(clippy::cast_possible_truncation)]
    let t = x as i64;
    #[allow(clippy::cast_precision_loss)]
    let frac = x - t as f64;
    let odd = t & 1 != 0;
    let rounded = if frac > 0.5 || (frac == 0.5 && odd) {
        t.saturating_add(1)
    } else if frac < -0.5 || (frac == -0.5 && odd) {
        t.saturating_sub(1)
    } else {
        t
    };
    T::try_from(rounded).map_err(|_| Error::InvalidValue(Invalid::out_of_range(field, rounded)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_half_to_even() {
        let r = |x: f64| round_to::<i64>(x, "t").ok();
        assert_eq!(r(0.5), Some(0));
        assert_eq!(r(1.5), Some(2));
        assert_eq!(r(-0.5), Some(0));
        assert_eq!(r(-1.5), Some(-2));
        assert_eq!(r(-1_132.000_001), Some(-1132));
        assert_eq!(r(2.500_001), Some(3));
        assert_eq!(r(f64::NAN), None);
        assert_eq!(r(f64::INFINITY), None);
        assert_eq!(round_to::<i16>(32767.4, "t").ok(), Some(32767));
        assert_eq!(round_to::<i16>(32767.6, "t").ok(), None);
        assert_eq!(round_to::<u16>(-0.6, "t").ok(), None);
    }

    #[test]
    fn short_input_reads_zeros() {
        assert_eq!(take::<2>(&[1], 0), [0, 0]);
        assert_eq!(take::<2>(&[1, 2, 3], 1), [2, 3]);
        assert_eq!(byte(&[], 5), 0);
        let mut out = [0u8; 2];
        put(&mut out, 1, &[7, 8]);
        assert_eq!(out, [0, 0]);
    }
}
