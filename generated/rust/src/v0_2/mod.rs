//! Protocol V0.2 (version byte 2), as document V2.0.6 defines it.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Frames, enums, commands, packets and the support matrix of this protocol version; the
//! framing (header, length, CRC) is shared by every version (`crate::framing`).

mod commands;
mod enums;
mod fields;
mod frames;
mod packet;
mod support;

pub use crate::framing::{Direction, GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, check_frame};
pub use commands::*;
pub use enums::*;
pub use fields::params;
pub use frames::*;
pub(crate) use packet::decode_body;
pub use packet::*;
pub use support::{MODELS, inferred, supported_by, supports};
