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
            0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 53, 55, 57, 58, 59, 60, 61, 62,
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
        (0x07, 55) => Some(
            "table 3: row label lost and 6 tokens 'e e 0 e e e' for 5 columns; taking the first 'e' as label debris puts '0' on D-90DE; if another 'e' is the extra one, '0' lands on D-125AI(V); D-90DE is the only N in the sibling rows OSD coord. and Time zone",
        ),
        (0x07, 57) => Some(
            "table 3: same 6-for-5 row; 'e' under the chosen alignment, '0' under the alternative; sibling rows OSD coord./Time zone are filled for D-125AI(V)",
        ),
        (0x07, 62) => Some(
            "table 4: row 'T e o s' - 'T' taken as label debris; glyph 's' is ambiguous (not 'O'/'0'); OSD coord. and Time zone are filled for D-90Pro(V)",
        ),
        (0x08, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '06' or 'O' depending on which; N: 3 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; the cell is the mixed token '06' in most placements; chose N as OSD coord. and Image reverse (added in the same revision) read N here - doubtful",
        ),
        (0x08, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '€6' or 'O' depending on which; N: 105 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; chose N as OSD coord. and Image reverse (added in the same revision) read N here and D-80AI has N - doubtful",
        ),
        (0x25, 0) => Some(
            "glyph 'g' (preceded by a stray '|', 7 tokens for 6 columns) is not one of the circle glyphs; every open circle in the table is 'O'/'0', so a non-O blob is read as filled; also Z-6A has Focus (filled 'o')",
        ),
        (0x25, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '6' or '06' depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; the Appendix-2 example packet shows this D-90AI's camera 1 at 29.9x, i.e. a zoom camera",
        ),
        (0x25, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '@' or '€6' or 'O' depending on which; Y: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x25, 49) => Some(
            "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' (the first of the filled run 'o e o o' at the top of the line) depending on which; 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N, the 4 that put the lacking row in the filled run at the top give Y. Y, on evidence from outside the document: a real Z-1Pro (pod code 49) answered zoom to specified rate (0x25, GoGoGuard's zoom-set, 1x in vector gogoguard-zoom-to-1x) with success 0x00 and focus with fail 0x01 (crb12546/gogoguard_dog_end z1pro_focus_test/status.txt, commit b5b87fc15c67afcc0633c0a635afb90b36b222ca, lines 3-4; vectors gogoguard-z1pro-zoom-to-success and gogoguard-z1pro-focus-fail), so this firmware does report an unsupported camera command as failed; the Y placements leave every other Z-1Pro cell as read. Not proven: the pod was at 1.0x already (bytes 59-60 read 0A 00 before and after), so a pod that acknowledges a zoom it cannot do would give the same answer; no answer to another rate is logged",
        ),
        (0x25, 50) => Some(
            "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' depending on which; N: 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x25, 52) => Some(
            "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x25, 55) => Some(
            "table 3: glyph 'S' is not a circle glyph (ambiguous); not 'O'/'0', and D-90DE has Focus (filled '[')",
        ),
        (0x25, 61) => Some(
            "table 4: row 'i e : :' - 'i' is label debris; glyph ':' is ambiguous; D-90Pro(T) has Focus and Digital zoom (filled)",
        ),
        (0x25, 62) => Some(
            "table 4: same row; glyph ':' is ambiguous; D-90Pro(V) has Focus and Digital zoom (filled)",
        ),
        (0x26, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@' or '€6' depending on which; Y: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x26, 52) => Some(
            "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; Y: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x2A, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0@' or 'O' or '@' or '€6' depending on which; N: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; D-80AI has no palette (table 1 'O')",
        ),
        (0x2A, 52) => Some(
            "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; doubtful, PiP is filled",
        ),
        (0x2B, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '0' or '@' depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x2B, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0O' or '0@' or 'O' or '@' or '€6' depending on which; Y: 0 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; kept Y because D-80AI (table 1) and every model outside the Z-1/Z-2 minis have night vision - doubtful, no such placement gives a filled glyph here",
        ),
        (0x30, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0' or '0O' or '0@' or 'O' or '@' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x31, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O0' or '0' or '0O' or '0@' or 'O' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x32, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or 'O0' or '0' or '0O' or '0@' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x33, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@6' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x33, 49) => Some(
            "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x33, 50) => Some(
            "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x33, 52) => Some(
            "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@86' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x73, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '@€' or 'O' or 'O0' or '0' depending on which; N: 209 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x73, 49) => Some(
            "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends 'OSD off' (0x73) at start-up, which fits Y",
        ),
        (0x73, 50) => Some(
            "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends 'OSD off' (0x73) at start-up, which fits Y",
        ),
        (0x74, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@' depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x74, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' or 'O0' depending on which; N: 202 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x74, 49) => Some(
            "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x74, 50) => Some(
            "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x75, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; N: 184 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x75, 49) => Some(
            "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y",
        ),
        (0x75, 50) => Some(
            "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y",
        ),
        (0x75, 52) => Some(
            "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@' depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x76, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; N: 150 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        ),
        (0x76, 45) => Some(
            "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '6' depending on which; Y: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give Y; D-90Pro(VA/T/V) have Digital zoom filled in table 4",
        ),
        (0x76, 55) => Some(
            "table 3: 6 tokens '[ ) O [ [ [' for 5 columns; dropping ')' as debris (or as the right half of the first '[') gives 'O' here; if ')' is D-90DE's cell the 'O' shifts to D-125AI(V); D-90DE lacks the other late-added features (OSD coord., Image reverse, Time zone, Detection)",
        ),
        (0x76, 57) => Some(
            "table 3: same 6-for-5 row; '[' under the chosen alignment, 'O' under the alternative; D-125AI(T) has Y and D-125AI(V) has focus/zoom",
        ),
        (0x80, 41) => Some(
            "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '®' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; '®' only if Ranging is the lacking row",
        ),
        (0x80, 44) => Some(
            "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; Y: 115 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        ),
        (0x80, 45) => Some(
            "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '®' or 'O' depending on which; N: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give N; D-90Pro(VA/T/V) read Lighting 'O O O' in table 4",
        ),
        _ => None,
    }
}
