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
    0x25: frozenset({0, 2, 25, 26, 31, 40, 41, 44, 45, 53, 55, 57, 58, 59, 60, 61, 62}),  # zoom_to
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
    0x17: {
        44: "table 2: the line yields 17 glyphs, so in the front-anchored reading no glyph is left for Track; every 18-glyph parse ends with \u0027O\u0027 here, and no AI core",
    },
    0x07: {
        55: "table 3: row label lost and 6 tokens \u0027e e 0 e e e\u0027 for 5 columns; taking the first \u0027e\u0027 as label debris puts \u00270\u0027 on D-90DE; if another \u0027e\u0027 is the extra one, \u00270\u0027 lands on D-125AI(V); D-90DE is the only N in the sibling rows OSD coord. and Time zone",
        57: "table 3: same 6-for-5 row; \u0027e\u0027 under the chosen alignment, \u00270\u0027 under the alternative; sibling rows OSD coord./Time zone are filled for D-125AI(V)",
        62: "table 4: row \u0027T e o s\u0027 - \u0027T\u0027 taken as label debris; glyph \u0027s\u0027 is ambiguous (not \u0027O\u0027/\u00270\u0027); OSD coord. and Time zone are filled for D-90Pro(V)",
    },
    0x08: {
        41: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); token is the mixed glyph \u002706\u0027 (or its \u00276\u0027 half); chose not supported because OSD coord. and Image reverse (added in the same revision) are clear \u0027O\u0027 in this column and D-80AI has N - doubtful, the glyph contains a filled-looking \u00276\u0027",
        44: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in the front-anchored 17-glyph reading but \u00276\u0027 (from \u0027\u20ac6\u0027) if \u0027\u20ac\u0027 counts as its own cell; OSD coord./Image reverse are \u0027O\u0027 here and D-80AI has N - doubtful",
    },
    0x25: {
        0: "glyph \u0027g\u0027 (preceded by a stray \u0027|\u0027, 7 tokens for 6 columns) is not one of the circle glyphs; every open circle in the table is \u0027O\u0027/\u00270\u0027, so a non-O blob is read as filled; also Z-6A has Focus (filled \u0027o\u0027)",
        41: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u00276\u0027 or \u00270\u0027; the Appendix-2 example packet shows this D-90AI\u0027s camera 1 at 29.9x, i.e. a zoom camera",
        55: "table 3: glyph \u0027S\u0027 is not a circle glyph (ambiguous); not \u0027O\u0027/\u00270\u0027, and D-90DE has Focus (filled \u0027[\u0027)",
        61: "table 4: row \u0027i e : :\u0027 - \u0027i\u0027 is label debris; glyph \u0027:\u0027 is ambiguous; D-90Pro(T) has Focus and Digital zoom (filled)",
        62: "table 4: same row; glyph \u0027:\u0027 is ambiguous; D-90Pro(V) has Focus and Digital zoom (filled)",
    },
    0x26: {
        44: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u0027 in the front-anchored reading and 5 of 6 parses; D-80AI has Y",
    },
    0x2A: {
        44: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in the front-anchored reading and 5 of 6 parses; D-80AI has no thermal camera either (palette N)",
        52: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in 15 of 21 parses, \u0027@\u0027 only if \u0027@\u20ac\u0027 is split; note Pic-in-pic reads filled for this model, which suggests a second camera - doubtful",
    },
    0x2B: {
        41: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u0027 (filled) in 7 of 10 parses but \u00270\u0027 in the parse that treats both \u0027@6\u0027 alike; chose filled because every other full-size pod in tables 1/3/4 has Night vision - doubtful",
        44: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u0027 from token \u00270@\u0027 in the front-anchored 17-glyph reading (and in 4 of 6 18-glyph parses); D-80AI has Y",
    },
    0x30: {
        41: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u00270\u0027 in 9 of 10 parses; not a thermometry model (same example packet)",
    },
    0x31: {
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in 69 of 70 parses; not a thermometry model",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in 69 of 70 parses; not a thermometry model",
    },
    0x32: {
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in most parses; not a thermometry model",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in most parses; not a thermometry model",
    },
    0x33: {
        41: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 if \u0027@6\u0027 is one blob, \u00276\u0027 if split; D-90AI is not a thermometry model and the Appendix-2 example packet from a D-90AI reports thermal status 0x00 (thermometry unavailable)",
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 or \u0027@\u20ac\u0027; not a thermometry model and no palette",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 or \u0027@\u20ac\u0027; not a thermometry model and no palette",
        52: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 in most parses, part of \u0027@86\u0027 in others; not a thermometry model",
    },
    0x73: {
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u20ac\u0027 in 16 of 17 parses that keep thermometry open",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u20ac\u0027 in 16 of 17 parses that keep thermometry open",
        52: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@86\u0027 in most parses, \u0027O\u0027 in a few",
    },
    0x74: {
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 under the chosen split, \u0027@\u20ac\u0027 under others; single-camera pod (no palette, no zoom)",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O\u0027 under the chosen split, \u0027@\u20ac\u0027 under others; single-camera pod (no palette, no zoom)",
    },
    0x75: {
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u20ac\u0027 under the chosen split of \u0027OO0\u0027, \u0027O\u0027 under others; a public Z-1Mini SDK switches OSD (0x73) and target detection (0x75) off at start-up, which fits Y",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u20ac\u0027 under the chosen split of \u0027OO0\u0027, \u0027O\u0027 under others; a public Z-1Mini SDK switches OSD (0x73) and target detection (0x75) off at start-up, which fits Y",
        52: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027@\u0027 in 20 of 21 parses",
    },
    0x76: {
        44: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); the line has only 17 glyphs if \u0027\u20ac\u0027 is a fragment of the neighbouring \u0027@\u0027 (as elsewhere); \u0027O\u0027 under that reading, \u0027\u20ac\u0027 only if \u0027@\u20ac\u0027 is split into two cells; D-80AI has N",
        49: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O0\u0027 if the leading \u0027OO0\u0027 run is two rings (the \u0027O0\u0027/\u00270O\u0027 = one ring convention seen in table 1 \u0027mage 0O\u0027), \u0027@\u20ac\u0027 if it is one; chose the former",
        50: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O0\u0027 if the leading \u0027OO0\u0027 run is two rings (the \u0027O0\u0027/\u00270O\u0027 = one ring convention seen in table 1 \u0027mage 0O\u0027), \u0027@\u20ac\u0027 if it is one; chose the former",
        52: "table 2 line split: this position moves with how the merged glyph runs of the line are split (18-glyph parses disagree here); \u0027O0\u0027 if the leading \u0027OO0\u0027 is two rings (same convention as Z-1Pro), \u0027@\u0027 otherwise",
        55: "table 3: 6 tokens \u0027[ ) O [ [ [\u0027 for 5 columns; dropping \u0027)\u0027 as debris (or as the right half of the first \u0027[\u0027) gives \u0027O\u0027 here; if \u0027)\u0027 is D-90DE\u0027s cell the \u0027O\u0027 shifts to D-125AI(V); D-90DE lacks the other late-added features (OSD coord., Image reverse, Time zone, Detection)",
        57: "table 3: same 6-for-5 row; \u0027[\u0027 under the chosen alignment, \u0027O\u0027 under the alternative; D-125AI(T) has Y and D-125AI(V) has focus/zoom",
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
