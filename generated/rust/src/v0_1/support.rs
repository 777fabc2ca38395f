//! Which pod models support which commands (the document's Appendix 8).
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! This revision has no supported-command list (Appendix 8 came with V2.0.6): every command is taken as supported by every model. The OCR'd table was read by the rule in spec/gcu-v2.0.2.yaml
//! (`support.reading_rule`); [`inferred`] gives the reason for each cell that was inferred
//! rather than read.

use super::commands::Order;

/// Pod codes of the table's columns.
pub const MODELS: [u8; 20] = [
    0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62,
];

/// The pod codes that support `order`, or `None` when the table does not list it (then
/// every model supports it).
pub const fn supported_by(_order: Order) -> Option<&'static [u8]> {
    None
}

/// True if the model with `pod_code` supports `order`.
///
/// An order that is not a command of this spec is supported by no model. A command the table
/// does not list is supported by every model, known or not; a listed command is supported only
/// by the models the table marks.
///
/// ```
/// use xfgcu::v0_1::{supports, Order};
/// assert!(supports(99, Order::Null.raw())); // not in the table: every model
/// assert!(!supports(0, 0x99)); // not a command
/// ```
pub fn supports(pod_code: u8, order: u8) -> bool {
    match Order::from_raw(order) {
        None => false,
        Some(order) => match supported_by(order) {
            None => true,
            Some(pods) => pods.contains(&pod_code),
        },
    }
}

/// Why the table cell of (`pod_code`, `order`) was inferred rather than read, or `None` when
/// it was read directly (or is not in the table).
pub fn inferred(_pod_code: u8, _order: u8) -> Option<&'static str> {
    None
}
