//! The spec's sizes that [`crate::reflect`] needs (it re-exports them).
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

/// The most named parameters of any command of any protocol version.
pub const MAX_PARAMS: usize = 5;
