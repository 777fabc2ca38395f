"""OCR glyph rules: how a non-hex glyph of the OCR text is read.

Every non-hex glyph gets its primary reading; in the last 40 characters (order,
parameters and CRC) the ambiguous glyphs get all their readings, and the CRC decides.
"""

import itertools
from collections.abc import Iterator

# Primary reading of non-hex glyphs.
GLYPHS = {"O": "0", "o": "0", "Q": "0", "S": "5", "s": "5", "T": "7", "I": "1", "l": "1", "i": "1", "|": "1", "G": "6", "Z": "2", "Y": "7"}
# Further readings tried in the order/parameter/CRC tail ("" = spurious glyph).
TAIL_ALTERNATIVES = {"O": ["0", "9"], "S": ["5", "9"], "Y": ["7", "9"], "T": ["7", ""]}

# A non-default glyph reading in the tail: (character index, (glyph, reading)).
Reading = tuple[int, tuple[str, str]]


def tail_variants(raw: str) -> Iterator[tuple[str, list[Reading]]]:
    """Yield (normalized string, [(index, (raw glyph, reading))]) for raw OCR text.

    Ambiguous glyphs in the last 40 characters get all their readings; every
    other non-hex glyph gets its primary reading.
    """
    chars = raw.replace(" ", "")
    n = len(chars)
    choices: list[list[tuple[str, tuple[str, str] | None]]] = []
    for k, c in enumerate(chars):
        if c in "0123456789ABCDEF":
            choices.append([(c, None)])
        elif k >= n - 40 and c in TAIL_ALTERNATIVES:
            choices.append([(r, (c, r)) for r in TAIL_ALTERNATIVES[c]])
        else:
            choices.append([(GLYPHS[c], None)])
    for combo in itertools.product(*choices):
        text = "".join(r for r, _ in combo)
        readings = [(k, note) for k, (_, note) in enumerate(combo) if note]
        yield text, readings
