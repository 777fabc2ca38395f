"""CRC-checked reconstruction search for the Appendix 5 packets.

Every packet is rebuilt from the visible non-zero bytes and accepted only if its
CRC-16/XMODEM equals the CRC printed at the end of the packet.
"""

import itertools
from typing import TypedDict

from .crc import crc_ok
from .glyphs import GLYPHS, Reading, tail_variants

SEARCH_WINDOW = 3  # +- bytes around the OCR position of each group
STRAY_01_POSITIONS = (11, 30, 37)
# Host frame bytes where the examples may plausibly carry a non-zero byte:
# control values + status, sub-frame request code, sub-frame header.
PLAUSIBLE = set(range(5, 12)) | {30, 37}
_STRAY_01_TEXT = "/".join(map(str, STRAY_01_POSITIONS))
SEARCH_SPACE = (
    "each visible non-zero group of bytes 5-68 at its OCR position "
    f"+-{SEARCH_WINDOW} bytes (window widened by half the zero-run length error), both "
    "nibble alignments, or dropped as noise; optionally an extra 01 at "
    f"bytes {_STRAY_01_TEXT}; tail glyphs O/S/Y/T tried as 0|9, 5|9, 7|9, 7|spurious"
)


# A non-zero digit group of the body: (char offset, text).
Group = tuple[int, str]
# A placement of a group: (cost, byte position, bytes, OCR byte position);
# (cost, None, None, None) when the group is dropped as OCR noise.
Option = tuple[int, int | None, bytes | None, int | None]


class Candidate(TypedDict):
    """One CRC-matching reconstruction of a host packet."""

    packet: bytes
    cost: int
    groups: list[tuple[Group, Option]]
    extras: list[int]
    readings: list[Reading]
    body_digits: int
    implausible: list[int]


def groups(body: str) -> list[Group]:
    """Non-zero digit groups of the body string: [(char offset, text)]."""
    nz = [k for k, c in enumerate(body) if c != "0"]
    out: list[list[int]] = []
    for k in nz:
        if out and k - out[-1][1] - 1 <= 3:
            out[-1][1] = k
        else:
            out.append([k, k])
    return [(a, body[a : b + 1]) for a, b in out]


def group_options(offset: int, text: str, window: int) -> list[Option]:
    """Placements of one group: (cost, byte position, bytes, OCR position).

    A position of None means the group is dropped as OCR noise."""
    opts: list[Option] = []
    natural = offset % 2
    for pre in (0, 1):
        digits = "0" * pre + text
        if len(digits) % 2:
            digits += "0"
        value = bytes.fromhex(digits)
        est = 5 + (offset - pre) // 2
        for pos in range(est - window, est + window + 1):
            if pos >= 5 and pos + len(value) <= 69:
                cost = abs(pos - est) + (2 if pre != natural else 0)
                opts.append((cost, pos, value, est))
    opts.append((3, None, None, None))  # dropped as OCR noise
    return opts


def reconstruct(raw: str) -> list[Candidate]:
    """Search all reconstructions of one host packet that satisfy the CRC.

    Returns a list of candidate dicts, best (lowest cost) first, one per
    distinct packet.
    """
    found: dict[bytes, Candidate] = {}
    for text, readings in tail_variants(raw):
        if not text.startswith("A8E5") or text[6:10] != "0002":
            continue
        size = int(text[4:6], 16)
        tail_len = (size - 69) * 2
        body, tail = text[10:-tail_len], text[-tail_len:]
        tail_bytes = bytes.fromhex(tail)
        window = SEARCH_WINDOW + abs(len(body) - 128) // 2
        grps = groups(body)
        options = [group_options(a, t, window) for a, t in grps]
        extra = [[None, p] for p in STRAY_01_POSITIONS]
        reading_cost = sum(0 if GLYPHS.get(g) == r else 1 for _, (g, r) in readings)
        for combo in itertools.product(*options):
            base = bytearray(64)
            used: set[int] = set()
            ok = True
            for _cost, pos, value, _ in combo:
                if pos is None or value is None:
                    continue
                span = set(range(pos, pos + len(value)))
                if span & used:
                    ok = False
                    break
                used |= span
                base[pos - 5 : pos - 5 + len(value)] = value
            if not ok:
                continue
            for extras in itertools.product(*extra):
                frame = bytearray(base)
                add = [p for p in extras if p is not None and p not in used]
                if len(add) != len([p for p in extras if p is not None]):
                    continue
                for p in add:
                    frame[p - 5] = 0x01
                packet = bytes.fromhex(text[:10]) + bytes(frame) + tail_bytes
                if not crc_ok(packet):
                    continue
                implausible = [p for p in range(5, 69) if packet[p] and p not in PLAUSIBLE]
                cost = sum(c[0] for c in combo) + 3 * len(add) + reading_cost + 10 * len(implausible)
                cand: Candidate = {
                    "packet": packet,
                    "cost": cost,
                    "groups": list(zip(grps, combo, strict=False)),
                    "extras": add,
                    "readings": readings,
                    "body_digits": len(body),
                    "implausible": implausible,
                }
                if packet not in found or found[packet]["cost"] > cost:
                    found[packet] = cand
    return sorted(found.values(), key=lambda c: c["cost"])


def nonzero_map(packet: bytes) -> str:
    return ", ".join(f"{p}={packet[p]:02X}" for p in range(5, 69) if packet[p])


def describe(cand: Candidate, others: list[Candidate], raw: str) -> tuple[str, str, bool]:
    """Human-readable ocr_fixes text for a chosen candidate."""
    parts: list[str] = []
    chars = raw.replace(" ", "")
    primary: dict[str, int] = {}
    for c in chars:
        if c not in "0123456789ABCDEF":
            primary[c] = primary.get(c, 0) + 1
    tail_notes: list[str] = []
    for k, (glyph, reading) in cand["readings"]:
        primary[glyph] -= 1
        ctx = chars[max(0, k - 2) : k + 3]
        if reading == "":
            tail_notes.append(f"spurious '{glyph}' in '{ctx}' dropped")
        elif GLYPHS.get(glyph) != reading:
            tail_notes.append(
                "'{}' in '{}' read as {}{}".format(
                    glyph, ctx, reading, "" if others else f" (the usual {GLYPHS[glyph]} gives no CRC match)"
                )
            )
        else:
            primary[glyph] += 1
    glyphs = [f"{g}->{GLYPHS[g]} x{n}" for g, n in sorted(primary.items()) if n]
    if glyphs:
        parts.append("glyphs " + ", ".join(glyphs))
    parts.extend(tail_notes)
    n = cand["body_digits"]
    if n > 128:
        parts.append(f"bytes 5-68 show {n} hex digits, {n - 128} duplicated zero digits removed")
    elif n < 128:
        parts.append(f"bytes 5-68 show {n} hex digits, {128 - n} lost zero digits restored")
    for (offset, text), (_, pos, value, est) in cand["groups"]:
        if pos is None or value is None:
            parts.append(f"'{text}' inside a zero run (near byte {5 + offset // 2}) is noise, read as 00")
        elif pos != est:
            parts.append(f"'{value.hex().upper()}' placed at byte {pos} (OCR position suggests {est})")
        elif value.hex().upper().lstrip("0").rstrip("0") != text.lstrip("0").rstrip("0"):
            parts.append(f"'{text}' read as {value.hex().upper()}")
    for p in cand["extras"]:
        parts.append(f"01 at byte {p} is not visible in the OCR; restored by CRC search")
    fixes = "; ".join(parts) if parts else "none"
    if not others:
        unique = "placement unique under the CRC"
    else:
        plausible = [o for o in others if not o["implausible"]]
        if plausible:
            maps = " | ".join(nonzero_map(o["packet"]) for o in plausible)
            unique = f"AMBIGUOUS: {len(plausible)} other CRC-matching reconstruction(s) with plausible byte positions: {maps}"
        else:
            maps = " | ".join(nonzero_map(o["packet"]) for o in others)
            unique = (
                f"unique among plausible placements ({len(others)} chance CRC match(es) with "
                f"non-zero bytes at implausible positions rejected: {maps})"
            )
    trivial = not tail_notes and n == 128 and not cand["extras"] and all(c[1] is not None and c[1] == c[3] for _, c in cand["groups"])
    return fixes, unique, trivial
