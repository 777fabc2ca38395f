//! decode: any bytes -> `xfgcu::decode` either returns an error or a packet that `encode`
//! turns back into exactly those bytes; the same for `xfgcu::decode_any` (every protocol
//! version) and its `AnyPacket::encode`. An accepted packet must also pass `check_frame`.
//! Each input is tried twice: as it is, and with its length field and CRC made right, so
//! that mutations get past the framing checks into the frames and parameters.
//! Anything else (a panic, a lossy round trip) is a crash.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    check(data);
    if (xfgcu::MIN_LENGTH..=xfgcu::MAX_LENGTH).contains(&data.len()) {
        let mut fixed = data.to_vec();
        let n = fixed.len();
        fixed[2..4].copy_from_slice(&(n as u16).to_le_bytes());
        let crc = xfgcu::crc16(&fixed[..n - 2]);
        fixed[n - 2..].copy_from_slice(&crc.to_be_bytes());
        check(&fixed);
    }
});

fn check(data: &[u8]) {
    let mut buf = [0u8; xfgcu::MAX_LENGTH];
    if let Ok(packet) = xfgcu::decode(data) {
        let n = packet.encode(&mut buf).expect("an accepted packet encodes");
        assert_eq!(&buf[..n], data, "decode -> encode is lossy");
        assert!(xfgcu::check_frame(data).is_ok());
    }
    match xfgcu::decode_any(data) {
        Ok(any) => {
            let n = any.encode(&mut buf).expect("an accepted packet encodes");
            assert_eq!(&buf[..n], data, "decode_any -> encode is lossy");
            assert_eq!(any.version(), data[4]);
        }
        Err(e) => {
            // decode_any reads a superset of what decode reads.
            assert!(
                xfgcu::decode(data).is_err(),
                "decode accepts what decode_any rejects: {e}"
            );
        }
    }
}
