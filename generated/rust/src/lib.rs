//! Codec for the XF GCU Private Protocol: protocol V0.2, document V2.0.6.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! `#![no_std]`, no allocation, no dependencies. [`Error`] implements `core::error::Error`
//! (the trait `std::error::Error` re-exports), so `?` works in a function returning
//! `Result<_, Box<dyn std::error::Error>>`.
//!
//! Protocol versions: [`v0_1`] (V0.1, version byte 1, document V2.0.2), [`v0_2`] (V0.2, version byte 2, document V2.0.6).
//! The top-level types are those of the newest, [`v0_2`]; [`decode`] reads that version only,
//! [`decode_any`] every version (by the version byte). [`decode_into`] is [`decode`] into a
//! [`Packet`] the caller keeps (a `static` on a microcontroller), with nothing copied out.
//!
//! ```
//! use xfgcu::{decode, CameraMask, Command, HostMain, HostPacket, Packet, PodCode, PodMode, SubRequest, ZoomTo};
//!
//! let mut main = HostMain { sub_request: SubRequest::SubFrame1, ..Default::default() };
//! main.set_carrier_roll_deg(-11.32).unwrap(); // engineering units set the raw field
//! assert_eq!(main.carrier_roll, -1132);
//! let pkt = HostPacket { main, command: Command::ZoomTo(ZoomTo { cameras: CameraMask::CAMERA_1, zoom: 5000 }), ..Default::default() };
//! let mut buf = [0u8; xfgcu::MAX_LENGTH];
//! let n = pkt.encode(&mut buf).unwrap(); // CRC included
//! assert_eq!(&buf[n - 2..n], &[0x90, 0x92]);
//!
//! let reply = [
//!     0x8a, 0x5e, 0x49, 0x00, 0x02, 0x12, 0x01, 0x80, 0x0c, 0xfe, 0xf4, 0x01, 0xdd, 0xfc, 0x20, 0x00,
//!     0x4a, 0x18, 0xff, 0xff, 0xa5, 0x03, 0x47, 0x18, 0xff, 0xff, 0x01, 0x00, 0xfe, 0xff, 0x00, 0x00,
//!     0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x1f, 0x32, 0x29, 0x00, 0x00, 0x06, 0x17, 0x00, 0x00, 0x24,
//!     0xf2, 0xdf, 0x65, 0x16, 0xee, 0xaa, 0x16, 0xa3, 0xa0, 0x00, 0x00, 0x2b, 0x01, 0x14, 0x00, 0x00,
//!     0x00, 0x00, 0x08, 0x00, 0x00, 0x20, 0x00, 0xec, 0x85,
//! ];
//! let Ok(Packet::Gcu(reply)) = decode(&reply) else { panic!("not a GCU packet") };
//! assert_eq!(reply.main.mode, PodMode::HeadFollow);
//! let sub = reply.sub.unwrap();
//! assert_eq!(sub.pod_code, PodCode::D90ai);
//! assert_eq!(sub.target_distance_m(), 589.4);
//! assert_eq!(reply.feedback.command_name(), Some("shutter"));
//! assert_eq!(reply.feedback.execution_state().and_then(|s| s.name()), Some("success"));
//! ```
//!
//! What the codec guarantees:
//! - **Frames** are structs whose fields hold raw integers; `<field>_<unit>()` methods give
//!   engineering units and `set_<field>_<unit>()` set the raw value from them.
//! - **Bitfields** are newtypes over their raw integer with one accessor per member,
//!   reserved bits included.
//! - **Enums** are open: a value the spec does not name is kept as `Unknown(value)`.
//! - **Commands** are the variants of [`Command`]; an undefined order is kept as
//!   [`Command::Unknown`] on the host side and [`Feedback::Unknown`] on the GCU side.
//! - **Decoding is lossless**: every packet [`decode`] accepts, [`encode`] turns back into
//!   the identical bytes.
//! - **Errors are typed** ([`Error`], with [`Error::kind`] as in every other language) and
//!   checked in the documented order. Nothing panics on any input.
//! - **Helpers**: [`crc16`], [`epoch2time`] / [`gpst2time`] / [`time2gps`], [`model_name`],
//!   [`supports`], the [`StreamParser`], and [`reflect`] for code that works on any field by name.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![deny(
    clippy::indexing_slicing,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::unreachable,
    clippy::todo,
    clippy::unimplemented,
    clippy::arithmetic_side_effects
)]
#![cfg_attr(
    test,
    allow(
        clippy::indexing_slicing,
        clippy::unwrap_used,
        clippy::arithmetic_side_effects
    )
)]

#[cfg(feature = "std")]
extern crate std;

mod any;
mod crc;
mod error;
mod framing;
mod gpstime;
mod payload;
pub mod reflect;
mod stream;
pub mod v0_1;
pub mod v0_2;
mod wire;

pub use any::{AnyPacket, decode_any, order_name, order_params};
pub use crc::{CRC_CHECK, CRC_INIT, CRC_POLY, CRC_TABLE, crc16, crc16_update};
pub use error::{Error, Invalid, Reason};
pub use framing::{
    Direction, GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, VERSIONS, check_frame,
};
pub use gpstime::{
    GPS_EPOCH, GpsTime, MAX_WEEK, MAX_YEAR, MIN_YEAR, SECONDS_PER_WEEK, epoch2time, gpst2time,
    time2gps,
};
pub use stream::StreamParser;
/// The newest protocol version, V0.2: its types are the crate's top-level types.
pub use v0_2::*;

/// The revision of the vendor document the top-level types follow (document V2.0.6).
/// The crate's own version is `CARGO_PKG_VERSION`: a codec fix bumps it, not this.
pub const DOCUMENT_REVISION: &str = "2.0.6";
/// The protocol version of the top-level types (V0.2); its version byte is [`VERSION`].
pub const PROTOCOL_VERSION: &str = "0.2";

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctest;
