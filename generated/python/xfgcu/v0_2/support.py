"""Which pod models support which commands (the document's Appendix 8).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Commands not listed in the table are supported by all models.

The OCR'd table was read by the rule in spec/gcu-v2.0.6.yaml (support.reading_rule);
INFERRED lists the cells that were inferred rather than read.
"""

from __future__ import annotations

from .commands import COMMANDS

MODELS: tuple[int, ...] = (
    0,
    2,
    25,
    26,
    31,
    40,
    41,
    44,
    45,
    49,
    50,
    52,
    53,
    55,
    57,
    58,
    59,
    60,
    61,
    62,
)
"""Pod codes of the table's columns."""

# order -> the pod codes that support it; orders not listed are supported by all models
SUPPORTED_BY: dict[int, frozenset[int]] = {
    0x17: frozenset({0, 25, 31, 40, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60}),  # track
    0x06: frozenset({45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62}),  # osd_coordinate
    0x07: frozenset({45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62}),  # image_reverse
    0x08: frozenset({45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62}),  # time_zone
    0x25: frozenset(
        {0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 53, 55, 57, 58, 59, 60, 61, 62}
    ),  # zoom_to
    0x26: frozenset(
        {0, 2, 25, 26, 31, 40, 41, 44, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62}
    ),  # focus
    0x2A: frozenset({31, 41, 45, 53, 57, 58, 59, 60, 61, 62}),  # palette
    0x2B: frozenset(
        {0, 2, 25, 26, 31, 40, 41, 44, 45, 53, 55, 57, 58, 59, 60, 61, 62}
    ),  # night_vision
    0x30: frozenset({45, 53, 58, 61}),  # area_temp
    0x31: frozenset({45, 53, 58, 61}),  # temp_alert
    0x32: frozenset({45, 53, 58, 61}),  # isotherm
    0x33: frozenset({45, 53, 58, 61}),  # spot_temp
    0x73: frozenset({40, 41, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62}),  # osd
    0x74: frozenset({31, 40, 41, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62}),  # pip
    0x75: frozenset({45, 49, 50, 52, 53, 57, 58, 59, 60}),  # detection
    0x76: frozenset({45, 53, 57, 58, 59, 60, 61, 62}),  # digital_zoom
    0x80: frozenset({31, 40, 44, 58, 59}),  # lighting
    0x81: frozenset({25, 26, 31, 41, 45, 53, 55, 57, 58, 59, 60, 61, 62}),  # ranging
}

# order -> {pod code: why the cell was inferred rather than read}
INFERRED: dict[int, dict[int, str]] = {
    0x07: {
        55: "table 3: row label lost and 6 tokens \u0027e e 0 e e e\u0027 for 5 columns; taking the first \u0027e\u0027 as label debris puts \u00270\u0027 on D-90DE; if another \u0027e\u0027 is the extra one, \u00270\u0027 lands on D-125AI(V); D-90DE is the only N in the sibling rows OSD coord. and Time zone",
        57: "table 3: same 6-for-5 row; \u0027e\u0027 under the chosen alignment, \u00270\u0027 under the alternative; sibling rows OSD coord./Time zone are filled for D-125AI(V)",
        62: "table 4: row \u0027T e o s\u0027 - \u0027T\u0027 taken as label debris; glyph \u0027s\u0027 is ambiguous (not \u0027O\u0027/\u00270\u0027); OSD coord. and Time zone are filled for D-90Pro(V)",
    },
    0x08: {
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u002706\u0027 or \u0027O\u0027 depending on which; N: 3 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; the cell is the mixed token \u002706\u0027 in most placements; chose N as OSD coord. and Image reverse (added in the same revision) read N here - doubtful",
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027\u20ac6\u0027 or \u0027O\u0027 depending on which; N: 105 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; chose N as OSD coord. and Image reverse (added in the same revision) read N here and D-80AI has N - doubtful",
    },
    0x25: {
        0: "glyph \u0027g\u0027 (preceded by a stray \u0027|\u0027, 7 tokens for 6 columns) is not one of the circle glyphs; every open circle in the table is \u0027O\u0027/\u00270\u0027, so a non-O blob is read as filled; also Z-6A has Focus (filled \u0027o\u0027)",
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u00276\u0027 or \u002706\u0027 depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; the Appendix-2 example packet shows this D-90AI\u0027s camera 1 at 29.9x, i.e. a zoom camera",
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027@\u0027 or \u0027\u20ac6\u0027 or \u0027O\u0027 depending on which; Y: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        49: "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027o\u0027 (the first of the filled run \u0027o e o o\u0027 at the top of the line) depending on which; 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N, the 4 that put the lacking row in the filled run at the top give Y. Y, on evidence from outside the document: a real Z-1Pro (pod code 49) answered zoom to specified rate (0x25, GoGoGuard\u0027s zoom-set, 1x in vector gogoguard-zoom-to-1x) with success 0x00 and focus with fail 0x01 (crb12546/gogoguard_dog_end z1pro_focus_test/status.txt, commit b5b87fc15c67afcc0633c0a635afb90b36b222ca, lines 3-4; vectors gogoguard-z1pro-zoom-to-success and gogoguard-z1pro-focus-fail), so this firmware does report an unsupported camera command as failed; the Y placements leave every other Z-1Pro cell as read. Not proven: the pod was at 1.0x already (bytes 59-60 read 0A 00 before and after), so a pod that acknowledges a zoom it cannot do would give the same answer; no answer to another rate is logged",
        50: "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027o\u0027 depending on which; N: 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        52: "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027o\u0027 depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        55: "table 3: glyph \u0027S\u0027 is not a circle glyph (ambiguous); not \u0027O\u0027/\u00270\u0027, and D-90DE has Focus (filled \u0027[\u0027)",
        61: "table 4: row \u0027i e : :\u0027 - \u0027i\u0027 is label debris; glyph \u0027:\u0027 is ambiguous; D-90Pro(T) has Focus and Digital zoom (filled)",
        62: "table 4: same row; glyph \u0027:\u0027 is ambiguous; D-90Pro(V) has Focus and Digital zoom (filled)",
    },
    0x26: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027@\u0027 or \u0027\u20ac6\u0027 depending on which; Y: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        52: "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 depending on which; Y: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
    },
    0x2A: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u00270@\u0027 or \u0027O\u0027 or \u0027@\u0027 or \u0027\u20ac6\u0027 depending on which; N: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; D-80AI has no palette (table 1 \u0027O\u0027)",
        52: "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; doubtful, PiP is filled",
    },
    0x2B: {
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u00270\u0027 or \u0027@\u0027 depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u00270O\u0027 or \u00270@\u0027 or \u0027O\u0027 or \u0027@\u0027 or \u0027\u20ac6\u0027 depending on which; Y: 0 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; kept Y because D-80AI (table 1) and every model outside the Z-1/Z-2 minis have night vision - doubtful, no such placement gives a filled glyph here",
    },
    0x30: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u00270\u0027 or \u00270O\u0027 or \u00270@\u0027 or \u0027O\u0027 or \u0027@\u0027 depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
    },
    0x31: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O0\u0027 or \u00270\u0027 or \u00270O\u0027 or \u00270@\u0027 or \u0027O\u0027 depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
    },
    0x32: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027O0\u0027 or \u00270\u0027 or \u00270O\u0027 or \u00270@\u0027 depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
    },
    0x33: {
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@6\u0027 or \u0027O\u0027 depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        49: "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        50: "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        52: "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@86\u0027 or \u0027O\u0027 depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
    },
    0x73: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 or \u0027O0\u0027 or \u00270\u0027 depending on which; N: 209 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        49: "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends \u0027OSD off\u0027 (0x73) at start-up, which fits Y",
        50: "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends \u0027OSD off\u0027 (0x73) at start-up, which fits Y",
    },
    0x74: {
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u0027@\u0027 depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 or \u0027O0\u0027 depending on which; N: 202 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        49: "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        50: "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027@\u20ac\u0027 or \u0027O\u0027 depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
    },
    0x75: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; N: 184 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        49: "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O0\u0027 or \u0027@\u20ac\u0027 depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y",
        50: "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O0\u0027 or \u0027@\u20ac\u0027 depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y",
        52: "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O0\u0027 or \u0027@\u0027 depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
    },
    0x76: {
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; N: 150 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N",
        45: "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027O\u0027 or \u00276\u0027 depending on which; Y: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give Y; D-90Pro(VA/T/V) have Digital zoom filled in table 4",
        55: "table 3: 6 tokens \u0027[ ) O [ [ [\u0027 for 5 columns; dropping \u0027)\u0027 as debris (or as the right half of the first \u0027[\u0027) gives \u0027O\u0027 here; if \u0027)\u0027 is D-90DE\u0027s cell the \u0027O\u0027 shifts to D-125AI(V); D-90DE lacks the other late-added features (OSD coord., Image reverse, Time zone, Detection)",
        57: "table 3: same 6-for-5 row; \u0027[\u0027 under the chosen alignment, \u0027O\u0027 under the alternative; D-125AI(T) has Y and D-125AI(V) has focus/zoom",
    },
    0x80: {
        41: "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027\u00ae\u0027 or \u0027O\u0027 depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; \u0027\u00ae\u0027 only if Ranging is the lacking row",
        44: "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is \u0027O\u0027 or \u0027@\u20ac\u0027 depending on which; Y: 115 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y",
        45: "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is \u0027\u00ae\u0027 or \u0027O\u0027 depending on which; N: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give N; D-90Pro(VA/T/V) read Lighting \u0027O O O\u0027 in table 4",
    },
}


def supports(pod_code: int, order: int) -> bool:
    """True if the model with `pod_code` supports `order`.

    An order that is not a command of this spec is supported by no model. A
    command the table does not list is supported by every model, known or not;
    a listed command is supported only by the models the table marks.
    """
    if order not in COMMANDS:
        return False
    models = SUPPORTED_BY.get(order)
    return models is None or pod_code in models
