//! Which pod models support which commands (the document's Appendix 8).
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Commands not listed in the table are supported by all models. The OCR'd table was read by the rule in spec/gcu-v2.0.6.yaml
//! (`support.reading_rule`); [`inferred`] gives the reason for each cell that was inferred
//! rather than read.

use super::commands::Order;

/// Pod codes of the table's columns.
pub const MODELS: [u8; 20] = [
    0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62,
];

/// The pod codes that support `order`, or `None` when the table does not list it (then
/// every model supports it).
pub const fn supported_by(order: Order) -> Option<&'static [u8]> {
    match order {
        Order::Track => Some(&[0, 25, 31, 40, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60]),
        Order::OsdCoordinate => Some(&[45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62]),
        Order::ImageReverse => Some(&[45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62]),
        Order::TimeZone => Some(&[45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62]),
        Order::ZoomTo => Some(&[
            0, 2, 25, 26, 31, 40, 41, 44, 45, 53, 55, 57, 58, 59, 60, 61, 62,
        ]),
        Order::Focus => Some(&[
            0, 2, 25, 26, 31, 40, 41, 44, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62,
        ]),
        Order::Palette => Some(&[31, 41, 45, 53, 57, 58, 59, 60, 61, 62]),
        Order::NightVision => Some(&[
            0, 2, 25, 26, 31, 40, 41, 44, 45, 53, 55, 57, 58, 59, 60, 61, 62,
        ]),
        Order::AreaTemp => Some(&[45, 53, 58, 61]),
        Order::TempAlert => Some(&[45, 53, 58, 61]),
        Order::Isotherm => Some(&[45, 53, 58, 61]),
        Order::SpotTemp => Some(&[45, 53, 58, 61]),
        Order::Osd => Some(&[40, 41, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62]),
        Order::Pip => Some(&[31, 40, 41, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62]),
        Order::Detection => Some(&[45, 49, 50, 52, 53, 57, 58, 59, 60]),
        Order::DigitalZoom => Some(&[45, 53, 57, 58, 59, 60, 61, 62]),
        Order::Lighting => Some(&[31, 40, 44, 58, 59]),
        Order::Ranging => Some(&[25, 26, 31, 41, 45, 53, 55, 57, 58, 59, 60, 61, 62]),
        _ => None,
    }
}

/// True if the model with `pod_code` supports `order`.
///
/// An order that is not a command of this spec is supported by no model. A command the table
/// does not list is supported by every model, known or not; a listed command is supported only
/// by the models the table marks.
///
/// ```
/// use xfgcu::v0_2::{supports, Order};
/// assert!(supports(0, Order::Track.raw()));
/// assert!(!supports(2, Order::Track.raw()));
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
pub fn inferred(pod_code: u8, order: u8) -> Option<&'static str> {
    match (order, pod_code) {
        (0x17, 44) => Some("table 2: the line yields 17 glyphs, so in the front-anchored reading no glyph is left for Track; every 18-glyph parse ends with 'O' here, and no AI core"),
        (0x07, 55) => Some("table 3: row label lost and 6 tokens 'e e 0 e e e' for 5 columns; taking the first 'e' as label debris puts '0' on D-90DE; if another 'e' is the extra one, '0' lands on D-125AI(V); D-90DE is the only N in the sibling rows OSD coord. and Time zone"),
        (0x07, 57) => Some("table 3: same 6-for-5 row; 'e' under the chosen alignment, '0' under the alternative; sibling rows OSD coord./Time zone are filled for D-125AI(V)"),
        (0x07, 62) => Some("table 4: row 'T e o s' - 'T' taken as label debris; glyph 's' is ambiguous (not 'O'/'0'); OSD coord. and Time zone are filled for D-90Pro(V)"),
        (0x08, 41) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); token is the mixed glyph '06' (or its '6' half); chose not supported because OSD coord. and Image reverse (added in the same revision) are clear 'O' in this column and D-80AI has N - doubtful, the glyph contains a filled-looking '6'"),
        (0x08, 44) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in the front-anchored 17-glyph reading but '6' (from '€6') if '€' counts as its own cell; OSD coord./Image reverse are 'O' here and D-80AI has N - doubtful"),
        (0x25, 0) => Some("glyph 'g' (preceded by a stray '|', 7 tokens for 6 columns) is not one of the circle glyphs; every open circle in the table is 'O'/'0', so a non-O blob is read as filled; also Z-6A has Focus (filled 'o')"),
        (0x25, 41) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '6' or '0'; the Appendix-2 example packet shows this D-90AI's camera 1 at 29.9x, i.e. a zoom camera"),
        (0x25, 55) => Some("table 3: glyph 'S' is not a circle glyph (ambiguous); not 'O'/'0', and D-90DE has Focus (filled '[')"),
        (0x25, 61) => Some("table 4: row 'i e : :' - 'i' is label debris; glyph ':' is ambiguous; D-90Pro(T) has Focus and Digital zoom (filled)"),
        (0x25, 62) => Some("table 4: same row; glyph ':' is ambiguous; D-90Pro(V) has Focus and Digital zoom (filled)"),
        (0x26, 44) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@' in the front-anchored reading and 5 of 6 parses; D-80AI has Y"),
        (0x2A, 44) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in the front-anchored reading and 5 of 6 parses; D-80AI has no thermal camera either (palette N)"),
        (0x2A, 52) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in 15 of 21 parses, '@' only if '@€' is split; note Pic-in-pic reads filled for this model, which suggests a second camera - doubtful"),
        (0x2B, 41) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@' (filled) in 7 of 10 parses but '0' in the parse that treats both '@6' alike; chose filled because every other full-size pod in tables 1/3/4 has Night vision - doubtful"),
        (0x2B, 44) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@' from token '0@' in the front-anchored 17-glyph reading (and in 4 of 6 18-glyph parses); D-80AI has Y"),
        (0x30, 41) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '0' in 9 of 10 parses; not a thermometry model (same example packet)"),
        (0x31, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in 69 of 70 parses; not a thermometry model"),
        (0x31, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in 69 of 70 parses; not a thermometry model"),
        (0x32, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in most parses; not a thermometry model"),
        (0x32, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in most parses; not a thermometry model"),
        (0x33, 41) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' if '@6' is one blob, '6' if split; D-90AI is not a thermometry model and the Appendix-2 example packet from a D-90AI reports thermal status 0x00 (thermometry unavailable)"),
        (0x33, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' or '@€'; not a thermometry model and no palette"),
        (0x33, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' or '@€'; not a thermometry model and no palette"),
        (0x33, 52) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' in most parses, part of '@86' in others; not a thermometry model"),
        (0x73, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@€' in 16 of 17 parses that keep thermometry open"),
        (0x73, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@€' in 16 of 17 parses that keep thermometry open"),
        (0x73, 52) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@86' in most parses, 'O' in a few"),
        (0x74, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' under the chosen split, '@€' under others; single-camera pod (no palette, no zoom)"),
        (0x74, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O' under the chosen split, '@€' under others; single-camera pod (no palette, no zoom)"),
        (0x75, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@€' under the chosen split of 'OO0', 'O' under others; a public Z-1Mini SDK switches OSD (0x73) and target detection (0x75) off at start-up, which fits Y"),
        (0x75, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@€' under the chosen split of 'OO0', 'O' under others; a public Z-1Mini SDK switches OSD (0x73) and target detection (0x75) off at start-up, which fits Y"),
        (0x75, 52) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); '@' in 20 of 21 parses"),
        (0x76, 44) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); the line has only 17 glyphs if '€' is a fragment of the neighbouring '@' (as elsewhere); 'O' under that reading, '€' only if '@€' is split into two cells; D-80AI has N"),
        (0x76, 49) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O0' if the leading 'OO0' run is two rings (the 'O0'/'0O' = one ring convention seen in table 1 'mage 0O'), '@€' if it is one; chose the former"),
        (0x76, 50) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O0' if the leading 'OO0' run is two rings (the 'O0'/'0O' = one ring convention seen in table 1 'mage 0O'), '@€' if it is one; chose the former"),
        (0x76, 52) => Some("table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); 'O0' if the leading 'OO0' is two rings (same convention as Z-1Pro), '@' otherwise"),
        (0x76, 55) => Some("table 3: 6 tokens '[ ) O [ [ [' for 5 columns; dropping ')' as debris (or as the right half of the first '[') gives 'O' here; if ')' is D-90DE's cell the 'O' shifts to D-125AI(V); D-90DE lacks the other late-added features (OSD coord., Image reverse, Time zone, Detection)"),
        (0x76, 57) => Some("table 3: same 6-for-5 row; '[' under the chosen alignment, 'O' under the alternative; D-125AI(T) has Y and D-125AI(V) has focus/zoom"),
        _ => None,
    }
}
