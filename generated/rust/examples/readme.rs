// Copied from runtime/rust/examples/readme.rs by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
//
// The Rust example of the project's README, as it is shown there (tests/test_packaging.py
// checks that the two are the same). `make test` runs it with the default features.

use xfgcu::{CameraMask, Command, HostMain, HostPacket, Packet, SubRequest, ZoomTo, decode};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut main = HostMain {
        sub_request: SubRequest::SubFrame1,
        ..Default::default()
    };
    main.set_carrier_roll_deg(-11.32)?; // engineering units set the raw field (-1132)
    let pkt = HostPacket {
        main,
        command: Command::ZoomTo(ZoomTo {
            cameras: CameraMask::CAMERA_1,
            zoom: 5000,
        }),
        ..Default::default()
    };
    let mut buf = [0u8; xfgcu::MAX_LENGTH]; // no allocation: encode into a slice
    let n = pkt.encode(&mut buf)?; // length, CRC included
    assert_eq!(&buf[n - 2..n], &[0x90, 0x92]);

    let reply_bytes = [
        0x8a, 0x5e, 0x49, 0x00, 0x02, 0x12, 0x01, 0x80, 0x0c, 0xfe, 0xf4, 0x01, 0xdd, 0xfc, 0x20,
        0x00, 0x4a, 0x18, 0xff, 0xff, 0xa5, 0x03, 0x47, 0x18, 0xff, 0xff, 0x01, 0x00, 0xfe, 0xff,
        0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x1f, 0x32, 0x29, 0x00, 0x00, 0x06, 0x17,
        0x00, 0x00, 0x24, 0xf2, 0xdf, 0x65, 0x16, 0xee, 0xaa, 0x16, 0xa3, 0xa0, 0x00, 0x00, 0x2b,
        0x01, 0x14, 0x00, 0x00, 0x00, 0x00, 0x08, 0x00, 0x00, 0x20, 0x00, 0xec, 0x85,
    ]; // a GCU packet of the document
    if let Packet::Gcu(reply) = decode(&reply_bytes)? {
        // typed errors: e.kind() == "bad_crc", ...
        println!("{:?}", reply.main.mode); // HeadFollow
    }
    let any = xfgcu::decode_any(&buf[..n])?; // V0.1 or V0.2, by the version byte
    println!("{:?}", any.command_name()); // Some("zoom_to")
    Ok(())
}
