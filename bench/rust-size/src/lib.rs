//! What a firmware links from the crate: decode, encode and the stream parser, reached through
//! C-ABI functions so that nothing is optimised away. Only its size is of interest: `make
//! rust-size` measures the crate's part of the linked-time-optimised object.
#![no_std]

use xfgcu::StreamParser;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

/// Decodes one packet and encodes it again into `out`: every decoder and every encoder is
/// reachable. Returns the encoded length, or 0.
///
/// # Safety
/// `data` points to `len` readable bytes, `out` to `cap` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fw_roundtrip(
    data: *const u8,
    len: usize,
    out: *mut u8,
    cap: usize,
) -> usize {
    let (bytes, out) = (
        core::slice::from_raw_parts(data, len),
        core::slice::from_raw_parts_mut(out, cap),
    );
    #[cfg(feature = "newest-only")]
    let encoded = xfgcu::decode(bytes).and_then(|p| p.encode(out));
    #[cfg(not(feature = "newest-only"))]
    let encoded = xfgcu::decode_any(bytes).and_then(|p| p.encode(out));
    encoded.unwrap_or(0)
}

/// Feeds bytes to the stream parser; returns how many whole packets it found.
///
/// # Safety
/// `parser` points to a StreamParser, `data` to `len` readable bytes.
#[no_mangle]
pub unsafe extern "C" fn fw_stream(parser: *mut StreamParser, data: *const u8, len: usize) -> u32 {
    let mut found = 0u32;
    (*parser).feed(core::slice::from_raw_parts(data, len), |_packet| found += 1);
    found
}
