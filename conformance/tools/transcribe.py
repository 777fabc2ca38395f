#!/usr/bin/env python3
"""Transcribe the example packets of "GCU Private Protocol" V2.0.6 (OCR) into
CRC-verified conformance vectors.

The OCR of the vendor document is noisy (O for 0, S for 5, T for 7, runs of
zeros duplicated or lost, ...).  This tool never trusts a byte it has not
verified: every packet is rebuilt from the visible non-zero bytes and accepted
only if its CRC-16/XMODEM equals the CRC printed at the end of the packet.

Usage:
    transcribe.py search   print the reconstruction of every example packet
    transcribe.py emit     (re)write conformance/vectors/{packets,crc,gps_time}.yaml
    transcribe.py check    validate the three YAML files (load, CRC, length, expect)

Only the Python standard library and PyYAML (for `check`) are used.
"""

import binascii
import calendar
import datetime
import itertools
import json
import os
import re
import sys
import textwrap
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import TypedDict, cast

HERE = os.path.dirname(os.path.abspath(__file__))
VECTORS = os.path.normpath(os.path.join(HERE, "..", "vectors"))
SEED = "/work/shared/seed/000_90bcdc4a09850f2a.txt"


# --------------------------------------------------------------------------
# CRC-16/XMODEM: poly 0x1021, init 0, no reflection, no xorout.
# --------------------------------------------------------------------------


def crc16_xmodem(data: bytes) -> int:
    """Plain bitwise implementation (independent of binascii)."""
    crc = 0
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
    return crc


def crc16(data: bytes) -> int:
    """Bitwise CRC, cross-checked against binascii.crc_hqx on every call."""
    value = crc16_xmodem(data)
    assert value == binascii.crc_hqx(bytes(data), 0)
    return value


def crc_ok(packet: bytes) -> bool:
    return crc16(packet[:-2]) == (packet[-2] << 8 | packet[-1])


# --------------------------------------------------------------------------
# Protocol layout (host -> GCU and GCU -> host).
# --------------------------------------------------------------------------

# (name, lowbit, width) of one bit field.
BitField = tuple[str, int, int]
# u8/s8/u16/s16/s32/u32, "hexN" (N raw bytes), or ("bits", size, [BitField]).
FieldType = str | tuple[str, int, list[BitField]]
# (name, offset, type) of one packet field.
Field = tuple[str, int, FieldType]
# A decoded field: an integer, a hex string or a dict of bit fields.
Value = int | str | dict[str, int]
# A statement of the document disagreeing with the bytes (see claim()).
Claim = dict[str, str]

# name: (order, parameter length, [(param name, offset, type)])
# Constant leading bytes (e.g. the 0x01 of track) are not named parameters.
COMMANDS: dict[str, tuple[int, int, list[tuple[str, int, str]]]] = {
    "null": (0x00, 0, []),
    "calibration": (0x01, 0, []),
    "neutral": (0x03, 0, []),
    "osd_coordinate": (0x06, 1, [("coord", 0, "u8")]),
    "image_reverse": (0x07, 1, [("reverse", 0, "u8")]),
    "time_zone": (0x08, 1, [("zone", 0, "s8")]),
    "angle_control": (0x10, 0, []),
    "head_lock": (0x11, 0, []),
    "head_follow": (0x12, 0, []),
    "orthoview": (0x13, 0, []),
    "euler_control": (0x14, 0, []),
    "gaze_guide": (0x15, 12, [("lon", 0, "s32"), ("lat", 4, "s32"), ("alt", 8, "s32")]),
    "gaze_lock": (0x16, 0, []),
    "track": (0x17, 10, [("action", 1, "u8"), ("x0", 2, "u16"), ("y0", 4, "u16"), ("x1", 6, "u16"), ("y1", 8, "u16")]),
    "click_to_aim": (0x1A, 5, [("x", 1, "u16"), ("y", 3, "u16")]),
    "fpv": (0x1C, 0, []),
    "shutter": (0x20, 1, [("cameras", 0, "u8")]),
    "record": (0x21, 1, [("cameras", 0, "u8")]),
    "zoom_in": (0x22, 1, [("cameras", 0, "u8")]),
    "zoom_out": (0x23, 1, [("cameras", 0, "u8")]),
    "zoom_stop": (0x24, 1, [("cameras", 0, "u8")]),
    "zoom_to": (0x25, 3, [("cameras", 0, "u8"), ("zoom", 1, "s16")]),
    "focus": (0x26, 1, []),
    "palette": (0x2A, 2, [("palette", 1, "u8")]),
    "night_vision": (0x2B, 2, [("mode", 1, "u8")]),
    "area_temp": (0x30, 10, [("action", 1, "u8"), ("x0", 2, "u16"), ("y0", 4, "u16"), ("x1", 6, "u16"), ("y1", 8, "u16")]),
    "temp_alert": (0x31, 6, [("action", 1, "u8"), ("high", 2, "s16"), ("low", 4, "s16")]),
    "isotherm": (0x32, 6, [("mode", 1, "u8"), ("high", 2, "s16"), ("low", 4, "s16")]),
    "spot_temp": (0x33, 6, [("action", 1, "u8"), ("x", 2, "u16"), ("y", 4, "u16")]),
    "osd": (0x73, 1, [("display", 0, "u8")]),
    "pip": (0x74, 1, [("mode", 0, "u8")]),
    "detection": (0x75, 1, [("enable", 0, "u8")]),
    "digital_zoom": (0x76, 1, [("enable", 0, "u8")]),
    "lighting": (0x80, 1, [("intensity", 0, "u8")]),
    "ranging": (0x81, 1, [("mode", 0, "u8")]),
}
COMMAND_BY_ORDER = {v[0]: k for k, v in COMMANDS.items()}
# Constant leading parameter bytes.
CONSTANT_PARAMS = {
    "track": {0: 0x01},
    "click_to_aim": {0: 0x01},
    "focus": {0: 0x01},
    "palette": {0: 0x02},
    "night_vision": {0: 0x01},
    "area_temp": {0: 0x02},
    "temp_alert": {0: 0x02},
    "isotherm": {0: 0x02},
    "spot_temp": {0: 0x02},
}

# (name, offset, type); type is u8/s8/u16/s16/s32/u32, "hexN" (N raw bytes),
# or ("bits", size, [(name, lowbit, width)]).
STATUS_BITS: list[BitField] = [("ins_valid", 0, 1), ("reserved_b1", 1, 1), ("control_valid", 2, 1), ("reserved_b3_7", 3, 5)]
HOST_MAIN: list[Field] = [
    ("roll_control", 5, "s16"),
    ("pitch_control", 7, "s16"),
    ("yaw_control", 9, "s16"),
    ("status", 11, ("bits", 1, STATUS_BITS)),
    ("carrier_roll", 12, "s16"),
    ("carrier_pitch", 14, "s16"),
    ("carrier_yaw", 16, "u16"),
    ("carrier_accel_north", 18, "s16"),
    ("carrier_accel_east", 20, "s16"),
    ("carrier_accel_up", 22, "s16"),
    ("carrier_vel_north", 24, "s16"),
    ("carrier_vel_east", 26, "s16"),
    ("carrier_vel_up", 28, "s16"),
    ("sub_request", 30, "u8"),
    ("reserved_31_36", 31, "hex6"),
]
HOST_SUB: list[Field] = [
    ("header", 37, "u8"),
    ("carrier_lon", 38, "s32"),
    ("carrier_lat", 42, "s32"),
    ("carrier_alt", 46, "s32"),
    ("satellites", 50, "u8"),
    ("gnss_time_ms", 51, "u32"),
    ("gnss_week", 55, "s16"),
    ("relative_height", 57, "s32"),
    ("reserved_61_68", 61, "hex8"),
]
POD_STATUS_BITS: list[BitField] = [
    ("tracking_success", 0, 1),
    ("reserved_b1_6", 1, 6),
    ("range_valid", 7, 1),
    ("ranging_on", 8, 1),
    ("night_vision_on", 9, 1),
    ("lighting_on", 10, 1),
    ("reserved_b11", 11, 1),
    ("upward_power_on", 12, 1),
    ("reserved_b13_15", 13, 3),
]
ERROR_BITS: list[BitField] = [
    ("reserved_b0_6", 0, 7),
    ("pod_hw_error", 7, 1),
    ("reserved_b8_12", 8, 5),
    ("mavlink_freq_anomaly", 13, 1),
    ("gnss_unpositioned", 14, 1),
    ("gcu_hw_error", 15, 1),
]
THERMAL_BITS: list[BitField] = [
    ("low_temp_alert", 0, 1),
    ("high_temp_alert", 1, 1),
    ("reserved_b2", 2, 1),
    ("spot_temp_on", 3, 1),
    ("isotherm_on", 4, 1),
    ("temp_alert_on", 5, 1),
    ("area_temp_on", 6, 1),
    ("temp_measure_available", 7, 1),
]
CAMERA_BITS: list[BitField] = [
    ("pip_mode", 0, 3),
    ("reserved_b3", 3, 1),
    ("recording", 4, 1),
    ("reserved_b5_10", 5, 6),
    ("image_reverse_off", 11, 1),
    ("osd_target_coord", 12, 1),
    ("osd_on", 13, 1),
    ("digital_zoom_on", 14, 1),
    ("detection_on", 15, 1),
]
GCU_MAIN: list[Field] = [
    ("mode", 5, "u8"),
    ("pod_status", 6, ("bits", 2, POD_STATUS_BITS)),
    ("miss_horizontal", 8, "s16"),
    ("miss_vertical", 10, "s16"),
    ("rel_angle_x", 12, "s16"),
    ("rel_angle_y", 14, "s16"),
    ("rel_angle_z", 16, "s16"),
    ("abs_roll", 18, "s16"),
    ("abs_pitch", 20, "s16"),
    ("abs_yaw", 22, "u16"),
    ("ang_vel_x", 24, "s16"),
    ("ang_vel_y", 26, "s16"),
    ("ang_vel_z", 28, "s16"),
    ("reserved_30_36", 30, "hex7"),
]
GCU_SUB: list[Field] = [
    ("header", 37, "u8"),
    ("hw_version", 38, "u8"),
    ("fw_version", 39, "u8"),
    ("pod_code", 40, "u8"),
    ("error_code", 41, ("bits", 2, ERROR_BITS)),
    ("target_distance", 43, "s32"),
    ("target_lon", 47, "s32"),
    ("target_lat", 51, "s32"),
    ("target_alt", 55, "s32"),
    ("zoom_cam1", 59, "u16"),
    ("zoom_cam2", 61, "u16"),
    ("thermal_status", 63, ("bits", 1, THERMAL_BITS)),
    ("camera_status", 64, ("bits", 2, CAMERA_BITS)),
    ("time_zone", 66, "s8"),
    ("reserved_67_68", 67, "hex2"),
]

SIZES = {"u8": 1, "s8": 1, "u16": 2, "s16": 2, "u32": 4, "s32": 4}


def get(data: bytes, off: int, typ: FieldType) -> Value:
    if isinstance(typ, tuple):
        _, size, bits = typ
        raw = int.from_bytes(data[off : off + size], "little")
        return {name: (raw >> low) & ((1 << width) - 1) for name, low, width in bits}
    if typ.startswith("hex"):
        return data[off : off + int(typ[3:])].hex()
    size = SIZES[typ]
    return int.from_bytes(data[off : off + size], "little", signed=typ[0] == "s")


class _DecodedBase(TypedDict):
    order: int
    command: str | None
    main: dict[str, Value]
    sub: dict[str, Value]


class Decoded(_DecodedBase, total=False):
    """A packet decoded into the `expect` shape."""

    params: dict[str, Value]
    state: int


def decode(packet: bytes) -> Decoded:
    """Decode a packet into the `expect` shape (full, every field)."""
    host = packet[:2] == b"\xa8\xe5"
    main_fields, sub_fields = (HOST_MAIN, HOST_SUB) if host else (GCU_MAIN, GCU_SUB)
    out: Decoded = {
        "order": packet[69],
        "command": COMMAND_BY_ORDER.get(packet[69]),
        "main": {n: get(packet, o, t) for n, o, t in main_fields},
        "sub": {n: get(packet, o, t) for n, o, t in sub_fields},
    }
    rest = packet[70:-2]
    if host:
        command = out["command"]
        layout = COMMANDS[command][2] if command is not None and command in COMMANDS else []
        out["params"] = {n: get(rest, o, t) for n, o, t in layout}
    elif rest:
        out["state"] = rest[0]
    return out


def structural_problems(packet: bytes) -> list[str]:
    """Header, length field, version, CRC and parameter length checks."""
    problems: list[str] = []
    if packet[:2] not in (b"\xa8\xe5", b"\x8a\x5e"):
        problems.append(f"bad header {packet[:2].hex()}")
    if int.from_bytes(packet[2:4], "little") != len(packet):
        problems.append(f"length field {int.from_bytes(packet[2:4], 'little')} != {len(packet)}")
    if packet[4] != 0x02:
        problems.append(f"version {packet[4]:02x}")
    if not crc_ok(packet):
        problems.append("CRC mismatch")
    if packet[:2] == b"\xa8\xe5" and len(packet) >= 72:
        cmd = COMMAND_BY_ORDER.get(packet[69])
        if cmd is None:
            problems.append(f"unknown order {packet[69]:02x}")
        else:
            plen = COMMANDS[cmd][1]
            if len(packet) - 72 != plen:
                problems.append(f"order {packet[69]:02x} wants {plen} parameter bytes, packet has {len(packet) - 72}")
            for off, val in CONSTANT_PARAMS.get(cmd, {}).items():
                if packet[70 + off] != val:
                    problems.append(f"constant parameter byte {off} is {packet[70 + off]:02x}, not {val:02x}")
    return problems


# --------------------------------------------------------------------------
# OCR source.
# --------------------------------------------------------------------------

# Primary reading of non-hex glyphs.
GLYPHS = {"O": "0", "o": "0", "Q": "0", "S": "5", "s": "5", "T": "7", "I": "1", "l": "1", "i": "1", "|": "1", "G": "6", "Z": "2", "Y": "7"}
# Further readings tried in the order/parameter/CRC tail ("" = spurious glyph).
TAIL_ALTERNATIVES = {"O": ["0", "9"], "S": ["5", "9"], "Y": ["7", "9"], "T": ["7", ""]}


def load_source(path: str = SEED) -> list[str]:
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines()


def _is_hex_line(line: str) -> bool:
    t = line.replace(" ", "")
    return bool(t) and re.fullmatch(r"[0-9A-Z]+", t) is not None and re.search(r"\d", t) is not None


def appendix5_entries(lines: list[str]) -> list[tuple[str, str]]:
    """[(caption, ocr text)] of Appendix 5, in document order."""
    start = next(i for i, ln in enumerate(lines) if "Appendix 5 Example Data Package" in ln)
    end = next(i for i, ln in enumerate(lines) if "Appendix 6 GPS time" in ln)
    entries: list[tuple[str, str]] = []
    caption: list[str] = []
    hexlines: list[str] = []
    for line in lines[start + 1 : end]:
        if not line.strip():
            continue
        if _is_hex_line(line):
            hexlines.append(line.strip())
        else:
            if hexlines:
                entries.append((" ".join(caption), " ".join(hexlines)))
                caption, hexlines = [], []
            caption.append(line.strip())
    entries.append((" ".join(caption), " ".join(hexlines)))
    return entries


def complete_packet_text(lines: list[str], marker: str) -> str:
    """OCR text of the 'complete data package' following `marker`."""
    i = next(i for i, ln in enumerate(lines) if marker in ln) + 1
    out: list[str] = []
    while not lines[i].strip():
        i += 1
    while lines[i].strip():
        out.append(lines[i].strip())
        i += 1
    return " ".join(out)


# --------------------------------------------------------------------------
# Reconstruction search for the Appendix 5 packets.
# --------------------------------------------------------------------------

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

# A non-default glyph reading in the tail: (character index, (glyph, reading)).
Reading = tuple[int, tuple[str, str]]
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


# --------------------------------------------------------------------------
# Appendix 1 and 2: hand transcription of the byte tables, checked against
# the complete packets printed in the document.
# --------------------------------------------------------------------------

# "Hexadecimal (little-endian)" column of the Appendix 1 table, row by row.
A1_TABLE = [
    "A8",
    "E5",
    "4800",
    "02",
    "0000",
    "6400",
    "9CFF",
    "05",
    "94FB",
    "6500",
    "C05D",
    "7000",
    "90FF",
    "7000",
    "4008",
    "C0F7",
    "4008",
    "01",
    "000000000000",
    "01",
    "24F2DF65",
    "16EEAA16",
    "A3A00000",
    "13",
    "B00C0615",
    "E608",
    "582F0000",
    "0000000000000000",
    "00",
    "5D1B",
]
# OCR glyph fixes needed to turn the printed complete packet into the table bytes.
A1_OCR_FIXES = [("CO 5D", "C0 5D"), ("COF7", "C0F7"), ("AAI16", "AA16"), ("13BO", "13B0")]
A1_OCR_NOTE = (
    "complete packet: 'CO 5D' and 'COF7' read as C0 (O->0); spurious 'I' in "
    "'EEAAI16' dropped; '13BO' read as 13 B0; the table's hex column (glyph fixes "
    "'16EEAA16G' -> 16 EE AA 16, 'COF7' -> C0 F7) gives the same 72 bytes; CRC 5D1B "
    "matches"
)

# "Original Data (Hexadecimal)" column of the Appendix 2 table (byte 0 corrected).
A2_TABLE = [
    "8A",
    "5E",
    "4900",
    "02",
    "12",
    "0180",
    "0CFE",
    "F401",
    "DDFC",
    "2000",
    "4A18",
    "FFFF",
    "A503",
    "4718",
    "FFFF",
    "0100",
    "FEFF",
    "00000000000000",
    "01",
    "1F",
    "32",
    "29",
    "0000",
    "06170000",
    "24F2DF65",
    "16EEAA16",
    "A3A00000",
    "2B01",
    "1400",
    "00",
    "0000",
    "08",
    "0000",
    "2000",
    "EC85",
]
A2_OCR_FIXES: list[tuple[str, str]] = []
A2_OCR_NOTE = (
    "none (the complete packet reads cleanly; the table's byte column agrees "
    "except that its header row shows A8 for byte 0, see doc_claims); CRC EC85 "
    "matches"
)


def table_packet(rows: list[str], ocr_text: str, fixes: list[tuple[str, str]]) -> bytes:
    packet = bytes.fromhex("".join(rows))
    fixed = ocr_text
    for old, new in fixes:
        assert old in fixed, old
        fixed = fixed.replace(old, new)
    assert bytes.fromhex(fixed.replace(" ", "")) == packet, "table and packet disagree"
    return packet


# --------------------------------------------------------------------------
# Curated metadata: what the document states for each example.
# --------------------------------------------------------------------------

CV1 = {"control_valid": 1}
CV0 = {"control_valid": 0}


def osd_claim(value: int) -> Claim:
    state = "on" if value else "off"
    return {
        "field": "params.display",
        "document_says": f"command table: TT 0x00 - OSD display, 0x01 - OSD undisplay; this example is captioned 'OSD {state}'",
        "bytes_say": f"73 {value:02X}: parameter 0x{value:02X}, i.e. 'OSD {state}' is encoded as {value}",
        "erratum": "E-OSD-PARAM-MEANING",
    }


ISOTHERM_CLAIM: Claim = {
    "field": "order",
    "document_says": "command table lists Isotherm with order 0x02",
    "bytes_say": "byte 69 = 0x32 (the examples and the order sequence 0x30-0x33)",
    "erratum": "E-ISOTHERM-ORDER",
}
RATE_CLAIM: Claim = {
    "field": "main.yaw_control",
    "document_says": "caption '+10 deg/s'; the main-frame table gives an angular velocity resolution of 0.1/zoom deg/s, i.e. 100 raw at 1x",
    "bytes_say": "E8 03 = 1000 (100 deg/s at 1x; 10 deg/s only at 10x zoom or with a 0.01 deg/s resolution)",
    "erratum": "E-ANGULAR-RATE-CAPTION",
}

# (caption prefix in the OCR, id, clean caption, command, main, params, doc_claims)
A5: list[tuple[str, str, str, str, dict[str, Value], dict[str, Value], list[Claim]]] = [
    ("Null command", "null-command", "Null command", "null", {}, {}, []),
    (
        "Pitch control (keep current control mode, control value 100)",
        "pitch-control-100",
        "Pitch control (keep current control mode, control value 100)",
        "null",
        {"pitch_control": 100, "status": CV1},
        {},
        [],
    ),
    (
        "Pitch control (keep current control mode, control value -100)",
        "pitch-control-minus-100",
        "Pitch control (keep current control mode, control value -100)",
        "null",
        {"pitch_control": -100, "status": CV1},
        {},
        [],
    ),
    (
        "Yaw control",
        "yaw-control-1000",
        "Yaw control (keep current control mode, control value 1000)",
        "null",
        {"yaw_control": 1000, "status": CV1},
        {},
        [],
    ),
    ("Neutral", "neutral", "Neutral", "neutral", {}, {}, []),
    ("OSD displays carrier", "osd-coordinate-carrier", "OSD displays carrier's coordinate", "osd_coordinate", {}, {"coord": 0}, []),
    ("OSD displays target", "osd-coordinate-target", "OSD displays target's coordinate", "osd_coordinate", {}, {"coord": 1}, []),
    ("Image auto reverse on", "image-reverse-on", "Image auto reverse on", "image_reverse", {}, {"reverse": 0}, []),
    ("Image auto reverse off", "image-reverse-off", "Image auto reverse off", "image_reverse", {}, {"reverse": 1}, []),
    ("Time zone setting (UTC-2)", "time-zone-utc-minus-2", "Time zone setting (UTC-2)", "time_zone", {}, {"zone": -2}, []),
    (
        "Angle control (control values invalid)",
        "angle-control-invalid",
        "Angle control (control values invalid)",
        "angle_control",
        {"status": CV0},
        {},
        [],
    ),
    (
        "Angle control (Euler angle: roll 0",
        "angle-control-roll-0-pitch-45-yaw-60",
        "Angle control (Euler angle: roll 0°, pitch 45°, yaw 60°)",
        "angle_control",
        {"roll_control": 0, "pitch_control": 4500, "yaw_control": 6000, "status": CV1},
        {},
        [],
    ),
    (
        "Angle control (Euler angle: roll 20",
        "angle-control-roll-20-pitch-0-yaw-0",
        "Angle control (Euler angle: roll 20°, pitch 0°, yaw 0°)",
        "angle_control",
        {"roll_control": 2000, "pitch_control": 0, "yaw_control": 0, "status": CV1},
        {},
        [],
    ),
    ("Head lock (control values invalid)", "head-lock-invalid", "Head lock (control values invalid)", "head_lock", {"status": CV0}, {}, []),
    (
        "Head lock (relative angular velocity",
        "head-lock-rate-plus-10",
        "Head lock (relative angular velocity +10°/s)",
        "head_lock",
        {"yaw_control": 1000, "status": CV1},
        {},
        [RATE_CLAIM],
    ),
    (
        "Head follow (control values invalid)",
        "head-follow-invalid",
        "Head follow (control values invalid)",
        "head_follow",
        {"status": CV0},
        {},
        [],
    ),
    ("Orthoview (control values invalid)", "orthoview-invalid", "Orthoview (control values invalid)", "orthoview", {"status": CV0}, {}, []),
    (
        "Euler angle control (control values invalid)",
        "euler-control-invalid",
        "Euler angle control (control values invalid)",
        "euler_control",
        {"status": CV0},
        {},
        [],
    ),
    (
        "Euler angle control (Euler angle:",
        "euler-control-roll-0-pitch-minus-45-yaw-0",
        "Euler angle control (Euler angle: roll 0°, pitch -45°, yaw 0°)",
        "euler_control",
        {"roll_control": 0, "pitch_control": -4500, "yaw_control": 0, "status": CV1},
        {},
        [],
    ),
    (
        "Start tracking",
        "track-start",
        "Start tracking (X0=100, Y0=100, X1=105, Y1=105)",
        "track",
        {},
        {"action": 1, "x0": 100, "y0": 100, "x1": 105, "y1": 105},
        [],
    ),
    ("Exit tracking", "track-exit", "Exit tracking", "track", {}, {"action": 0}, []),
    ("Click to aim (X=100, Y=100)", "click-to-aim-100-100", "Click to aim (X=100, Y=100)", "click_to_aim", {}, {"x": 100, "y": 100}, []),
    (
        "Click to aim (X=5000, Y=5000)",
        "click-to-aim-5000-5000",
        "Click to aim (X=5000, Y=5000)",
        "click_to_aim",
        {},
        {"x": 5000, "y": 5000},
        [],
    ),
    (
        "Click to aim (X=10000, Y=10000)",
        "click-to-aim-10000-10000",
        "Click to aim (X=10000, Y=10000)",
        "click_to_aim",
        {},
        {"x": 10000, "y": 10000},
        [],
    ),
    (
        "Click to aim (X=10000, Y=5000)",
        "click-to-aim-10000-5000",
        "Click to aim (X=10000, Y=5000)",
        "click_to_aim",
        {},
        {"x": 10000, "y": 5000},
        [],
    ),
    ("FPV (control values invalid)", "fpv-invalid", "FPV (control values invalid)", "fpv", {"status": CV0}, {}, []),
    ("Shutter", "shutter", "Shutter", "shutter", {}, {"cameras": 1}, []),
    ("Start/stop recording", "record", "Start/stop recording", "record", {}, {"cameras": 1}, []),
    ("Camera 1 continuously zooms in", "zoom-in-camera-1", "Camera 1 continuously zooms in", "zoom_in", {}, {"cameras": 1}, []),
    ("Camera 1 continuously zooms out", "zoom-out-camera-1", "Camera 1 continuously zooms out", "zoom_out", {}, {"cameras": 1}, []),
    ("Camera 1 stop zooming", "zoom-stop-camera-1", "Camera 1 stop zooming", "zoom_stop", {}, {"cameras": 1}, []),
    (
        "Camera 1 zooms to specified rate (5000",
        "zoom-to-camera-1-ratio-5000",
        "Camera 1 zooms to specified rate (5000, corresponds to half of max rate)",
        "zoom_to",
        {},
        {"cameras": 1, "zoom": 5000},
        [],
    ),
    (
        "All cameras zoom to specified rate (1.0x)",
        "zoom-to-all-1-0x",
        "All cameras zoom to specified rate (1.0x)",
        "zoom_to",
        {},
        {"cameras": 255, "zoom": -10},
        [],
    ),
    (
        "All cameras zoom to specified rate (5.5x)",
        "zoom-to-all-5-5x",
        "All cameras zoom to specified rate (5.5x)",
        "zoom_to",
        {},
        {"cameras": 255, "zoom": -55},
        [],
    ),
    (
        "Camera 1 zooms to specified rate (60.3x)",
        "zoom-to-camera-1-60-3x",
        "Camera 1 zooms to specified rate (60.3x)",
        "zoom_to",
        {},
        {"cameras": 1, "zoom": -603},
        [],
    ),
    ("Focus", "focus", "Focus", "focus", {}, {}, []),
    ("Next palette option", "palette-next", "Next palette option", "palette", {}, {"palette": 0}, []),
    ("Palette mode 3", "palette-3", "Palette mode 3", "palette", {}, {"palette": 3}, []),
    ("Night vision on", "night-vision-on", "Night vision on", "night_vision", {}, {"mode": 1}, []),
    ("Night vision off", "night-vision-off", "Night vision off", "night_vision", {}, {"mode": 0}, []),
    (
        "Area temperature measurement on",
        "area-temp-on",
        "Area temperature measurement on (X0=4000, Y0=4000, X1=6000, Y1=6000)",
        "area_temp",
        {},
        {"action": 1, "x0": 4000, "y0": 4000, "x1": 6000, "y1": 6000},
        [],
    ),
    ("Area temperature measurement off", "area-temp-off", "Area temperature measurement off", "area_temp", {}, {"action": 0}, []),
    (
        "Temperature alert on",
        "temp-alert-on",
        "Temperature alert on (high alert temperature 30.2 °C, low alert temperature 20.0 °C)",
        "temp_alert",
        {},
        {"action": 1, "high": 302, "low": 200},
        [],
    ),
    ("Temperature alert off", "temp-alert-off", "Temperature alert off", "temp_alert", {}, {"action": 0}, []),
    (
        "Isotherm on",
        "isotherm-on",
        "Isotherm on (interval mode, 15.0 °C~25.2 °C)",
        "isotherm",
        {},
        {"mode": 1, "high": 252, "low": 150},
        [ISOTHERM_CLAIM],
    ),
    ("Isotherm off", "isotherm-off", "Isotherm off", "isotherm", {}, {"mode": 0}, [ISOTHERM_CLAIM]),
    (
        "Spot temperature measurement on",
        "spot-temp-on",
        "Spot temperature measurement on (X=4000, Y=5000)",
        "spot_temp",
        {},
        {"action": 1, "x": 4000, "y": 5000},
        [],
    ),
    ("Spot temperature measurement off", "spot-temp-off", "Spot temperature measurement off", "spot_temp", {}, {"action": 0}, []),
    ("OSD on", "osd-on", "OSD on", "osd", {}, {"display": 1}, [osd_claim(1)]),
    ("OSD off", "osd-off", "OSD off", "osd", {}, {"display": 0}, [osd_claim(0)]),
    ("Next pic-in-pic option", "pip-next", "Next pic-in-pic option", "pip", {}, {"mode": 0}, []),
    ("Pic-in-pic mode 3", "pip-3", "Pic-in-pic mode 3", "pip", {}, {"mode": 3}, []),
    ("Target detection on", "detection-on", "Target detection on", "detection", {}, {"enable": 1}, []),
    ("Target detection off", "detection-off", "Target detection off", "detection", {}, {"enable": 0}, []),
    ("Zoom camera digital zoom on", "digital-zoom-on", "Zoom camera digital zoom on", "digital_zoom", {}, {"enable": 1}, []),
    ("Zoom camera digital zoom off", "digital-zoom-off", "Zoom camera digital zoom off", "digital_zoom", {}, {"enable": 0}, []),
    ("Lighting on (255)", "lighting-on-255", "Lighting on (255)", "lighting", {}, {"intensity": 255}, []),
    ("Lighting off", "lighting-off", "Lighting off", "lighting", {}, {"intensity": 0}, []),
    ("Continuously ranging on", "ranging-on", "Continuously ranging on", "ranging", {}, {"mode": 2}, []),
    ("Continuously ranging off", "ranging-off", "Continuously ranging off", "ranging", {}, {"mode": 0}, []),
]

ZERO_STATUS = {"ins_valid": 0, "reserved_b1": 0, "control_valid": 0, "reserved_b3_7": 0}


def claim(field: str, says: str, bytes_say: str, erratum: str) -> Claim:
    return {"field": field, "document_says": says, "bytes_say": bytes_say, "erratum": erratum}


# Appendix 1: every table row, as the raw integer the document states.
A1_EXPECT: dict[str, object] = {
    "order": 0x00,
    "command": "null",
    "main": {
        "roll_control": 0,
        "pitch_control": 100,
        "yaw_control": -100,
        "status": {"ins_valid": 1, "reserved_b1": 0, "control_valid": 1, "reserved_b3_7": 0},
        "carrier_roll": -1132,
        "carrier_pitch": 101,
        "carrier_yaw": 24000,
        "carrier_accel_north": 112,
        "carrier_accel_east": -112,
        "carrier_accel_up": 112,
        "carrier_vel_north": 2112,
        "carrier_vel_east": -2112,
        "carrier_vel_up": 2112,
        "sub_request": 1,
        "reserved_31_36": "000000000000",
    },
    "sub": {
        "header": 1,
        "carrier_lon": 1709175332,
        "carrier_lat": 380300822,
        "carrier_alt": 41123,
        "satellites": 19,
        "gnss_time_ms": 352718000,
        "gnss_week": 2278,
        "relative_height": 12120,
        "reserved_61_68": "0000000000000000",
    },
}
A1_CLAIMS = [
    claim(
        "main.carrier_vel_north",
        "21.123 m/s -> 2112 (table: S16, resolution 0.1 m/s, which would give 211)",
        "40 08 = 2112 (21.12 m/s only at 0.01 m/s)",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.carrier_vel_east",
        "-21.123 m/s -> -2112 (table: resolution 0.1 m/s, which would give -211)",
        "C0 F7 = -2112",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.carrier_vel_up",
        "21.123 m/s -> 2112 (table: resolution 0.1 m/s, which would give 211)",
        "40 08 = 2112",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "sub.gnss_time_ms",
        "row 'GNSS microsecond' (sub-frame table: 'GNSS microsecond U32'), value 352718000",
        "B0 0C 06 15 = 352718000; the value is milliseconds of GNSS week (Appendix 6 "
        "time2gps returns msec; 352718000 ms = 4 d 01:58:38 into week 2278)",
        "E-GNSS-TIME-UNIT",
    ),
    claim("sub.relative_height", "112.12m -> 12120 (resolution 1 mm)", "58 2F 00 00 = 12120 mm = 12.12 m", "E-RELATIVE-HEIGHT-CAPTION"),
]

# Appendix 2: every table row, converted to raw with the table resolution,
# except where the bytes disagree (see A2_CLAIMS).
A2_EXPECT: dict[str, object] = {
    "order": 0x20,
    "command": "shutter",
    "state": 0,
    "main": {
        "mode": 0x12,
        "pod_status": {
            "tracking_success": 1,
            "reserved_b1_6": 0,
            "range_valid": 0,
            "ranging_on": 0,
            "night_vision_on": 0,
            "lighting_on": 0,
            "reserved_b11": 0,
            "upward_power_on": 0,
            "reserved_b13_15": 4,
        },
        "miss_horizontal": -500,
        "miss_vertical": 500,
        "rel_angle_x": -803,
        "rel_angle_y": 32,
        "rel_angle_z": 6218,
        "abs_roll": -1,
        "abs_pitch": 933,
        "abs_yaw": 6215,
        "ang_vel_x": -1,
        "ang_vel_y": 1,
        "ang_vel_z": -2,
        "reserved_30_36": "00000000000000",
    },
    "sub": {
        "header": 1,
        "hw_version": 31,
        "fw_version": 50,
        "pod_code": 41,
        "error_code": {
            "reserved_b0_6": 0,
            "pod_hw_error": 0,
            "reserved_b8_12": 0,
            "mavlink_freq_anomaly": 0,
            "gnss_unpositioned": 0,
            "gcu_hw_error": 0,
        },
        "target_distance": 5894,
        "target_lon": 1709175332,
        "target_lat": 380300822,
        "target_alt": 41123,
        "zoom_cam1": 299,
        "zoom_cam2": 20,
        "thermal_status": {n: 0 for n, _, _ in THERMAL_BITS},
        "camera_status": {n: 0 for n, _, _ in CAMERA_BITS},
        "time_zone": 8,
        "reserved_67_68": "0000",
    },
}
A2_CLAIMS = [
    claim(
        "header",
        "table row 'Byte 0 Header A8 0xA8'",
        "byte 0 = 8A (GCU header 8A 5E; the complete packet and the CRC EC85 agree)",
        "E-A2-HEADER-ROW",
    ),
    claim(
        "main.pod_status",
        "01 80 parsed as 0000 0001 1000 0000: ranging on; range and target coordinate valid (0x0180: ranging_on=1, range_valid=1)",
        "01 80 little-endian = 0x8001: tracking_success=1, reserved_b13_15=4 (bit 15)",
        "E-POD-STATUS-BYTE-ORDER",
    ),
    claim(
        "main.ang_vel_x",
        "FF FF = -0.1 deg/s (table: resolution 0.01 deg/s)",
        "FF FF = -1 = -0.01 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.ang_vel_y",
        "01 00 = 0.1 deg/s (table: resolution 0.01 deg/s)",
        "01 00 = 1 = 0.01 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.ang_vel_z",
        "FE FF = -0.2 deg/s (table: resolution 0.01 deg/s)",
        "FE FF = -2 = -0.02 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "sub.target_lat",
        "row 'Byte 51~55 Latitude of target 16 EE AA 16'",
        "latitude is S32 at bytes 51-54 (altitude starts at 55)",
        "E-A2-LATITUDE-BYTES",
    ),
]


# --------------------------------------------------------------------------
# Building the vectors.
# --------------------------------------------------------------------------


class _VectorBase(TypedDict):
    id: str
    source: str
    caption: str
    direction: str


class Vector(_VectorBase, total=False):
    """One entry of packets.yaml (keys are emitted in insertion order)."""

    hex: str | None
    unverified: bool
    ocr_fixes: str
    expect: dict[str, object]
    doc_claims: list[Claim]


# (vector id, ocr fixes, uniqueness statement, no correction needed)
ReportRow = tuple[str, str, str, bool]


def build_packet_vectors(lines: list[str], verbose: bool = False) -> tuple[list[Vector], list[ReportRow]]:
    vectors: list[Vector] = []
    report: list[ReportRow] = []
    a1_text = complete_packet_text(lines, "The complete data package from the host computer:")
    a1 = table_packet(A1_TABLE, a1_text, A1_OCR_FIXES)
    vectors.append(
        {
            "id": "a1-host-example",
            "source": "Appendix 1",
            "caption": "Example of Transformation of Data Frame from Host Computer",
            "direction": "host",
            "hex": a1.hex(),
            "ocr_fixes": A1_OCR_NOTE,
            "expect": A1_EXPECT,
            "doc_claims": A1_CLAIMS,
        }
    )
    a2_text = complete_packet_text(lines, "The complete data package from GCU:")
    a2 = table_packet(A2_TABLE, a2_text, A2_OCR_FIXES)
    vectors.append(
        {
            "id": "a2-gcu-example",
            "source": "Appendix 2",
            "caption": "Example of Transformation of Data Frame from GCU",
            "direction": "gcu",
            "hex": a2.hex(),
            "ocr_fixes": A2_OCR_NOTE,
            "expect": A2_EXPECT,
            "doc_claims": A2_CLAIMS,
        }
    )
    entries = appendix5_entries(lines)
    assert len(entries) == len(A5), (len(entries), len(A5))
    for (caption, raw), meta in zip(entries, A5, strict=False):
        prefix, vid, clean, command, main, params, claims = meta
        assert caption.startswith(prefix), (caption, prefix)
        cands = reconstruct(raw)
        vec: Vector = {"id": "a5-" + vid, "source": "Appendix 5", "caption": clean, "direction": "host"}
        expect: dict[str, object] = {"order": COMMANDS[command][0], "command": command}
        if main:
            expect["main"] = main
        if params:
            expect["params"] = params
        if not cands:
            vec.update({"hex": None, "unverified": True, "ocr_fixes": "no reconstruction matches the printed CRC; tried: " + SEARCH_SPACE})
            report.append((vid, "UNVERIFIED", "", False))
        else:
            best, others = cands[0], cands[1:]
            fixes, unique, trivial = describe(best, others, raw)
            vec["hex"] = best["packet"].hex()
            vec["ocr_fixes"] = fixes + "; " + unique
            report.append((vid, fixes, unique, trivial))
        vec["expect"] = expect
        if claims:
            vec["doc_claims"] = claims
        vectors.append(vec)
    return vectors, report


def compare_expect(expect: Mapping[str, object], decoded: Mapping[str, object], path: str = "") -> list[str]:
    """List of mismatches between an expect subtree and the decoded packet."""
    bad: list[str] = []
    for key, want in expect.items():
        if key not in decoded:
            bad.append(f"{path}{key} missing")
        elif isinstance(want, dict):
            # The decoded subtree has the same shape as the expect subtree.
            sub = cast("Mapping[str, object]", decoded[key])
            bad.extend(compare_expect(want, sub, path + key + "."))
        elif decoded[key] != want:
            bad.append(f"{path}{key}: expect {want!r}, bytes {decoded[key]!r}")
    return bad


# --------------------------------------------------------------------------
# CRC and GPS-time vectors.
# --------------------------------------------------------------------------


class CrcVector(TypedDict):
    name: str
    data: str
    crc: int


def build_crc_vectors(packet_vectors: list[Vector]) -> list[CrcVector]:
    def vec(name: str, data: bytes) -> CrcVector:
        return {"name": name, "data": data.hex(), "crc": crc16(data)}

    out = [
        vec("check-string", b"123456789"),
        vec("empty", b""),
        vec("single-00", b"\x00"),
        vec("single-ff", b"\xff"),
        vec("single-80", b"\x80"),
        vec("single-01", b"\x01"),
        vec("ff-x2", b"\xff" * 2),
        vec("ff-x4", b"\xff" * 4),
        vec("ff-x16", b"\xff" * 16),
        vec("ff-x64", b"\xff" * 64),
        vec("zeros-x70", bytes(70)),
        vec("counter-255", bytes(i & 0xFF for i in range(255))),
        vec("counter-256", bytes(i & 0xFF for i in range(256))),
        vec("counter-300", bytes(i & 0xFF for i in range(300))),
    ]
    by_id = {v["id"]: v for v in packet_vectors}
    for vid, name in (
        ("a5-null-command", "golden-a5-null-command"),
        ("a1-host-example", "golden-a1-host-example"),
        ("a2-gcu-example", "golden-a2-gcu-example"),
    ):
        hex_text = by_id[vid]["hex"]
        assert hex_text is not None, vid
        pkt = bytes.fromhex(hex_text)
        out.append(vec(name, pkt[:-2]))
    return out


GPS_EPOCH = calendar.timegm((1980, 1, 6, 0, 0, 0))


def ref_epoch2time(ep: Sequence[int]) -> int | None:
    y, mo, d, h, mi, s = ep
    if not (1970 <= y <= 2099 and 1 <= mo <= 12 and 0 <= h <= 23 and 0 <= mi <= 59 and 0 <= s <= 59):
        return None
    if not 1 <= d <= calendar.monthrange(y, mo)[1]:
        return None
    t = calendar.timegm((y, mo, d, h, mi, s))
    dt = datetime.datetime(y, mo, d, h, mi, s, tzinfo=datetime.timezone.utc)
    assert t == int(dt.timestamp())
    return t


def ref_gpst2time(week: int, sec: int) -> int | None:
    if not (0 <= week <= 32767 and 0 <= sec <= 604799):
        return None
    t = GPS_EPOCH + 604800 * week + sec
    dt = datetime.datetime(1980, 1, 6, tzinfo=datetime.timezone.utc) + datetime.timedelta(weeks=week, seconds=sec)
    assert t == int(dt.timestamp())
    return t


def ref_time2gps(time: int) -> tuple[int, int] | None:
    if time < GPS_EPOCH:
        return None
    t = time - GPS_EPOCH
    week, msec = t // 604800, (t % 604800) * 1000
    return None if week > 32767 else (week, msec)


def build_gps_vectors() -> dict[str, list[dict[str, object]]]:
    e_cases = [
        ("unix-epoch", [1970, 1, 1, 0, 0, 0]),
        ("gps-epoch", [1980, 1, 6, 0, 0, 0]),
        ("leap-day-2000", [2000, 2, 29, 0, 0, 0]),
        ("day-after-leap-day-2000", [2000, 3, 1, 0, 0, 0]),
        ("leap-day-2024", [2024, 2, 29, 12, 34, 56]),
        ("end-of-2023", [2023, 12, 31, 23, 59, 59]),
        ("int32-overflow-2038", [2038, 1, 19, 3, 14, 8]),
        ("appendix1-gnss-time", [2023, 9, 7, 1, 58, 38]),
        ("last-valid-second", [2099, 12, 31, 23, 59, 59]),
        ("first-second-1970", [1970, 1, 1, 0, 0, 1]),
        ("year-2100-invalid", [2100, 1, 1, 0, 0, 0]),
        ("year-1969-invalid", [1969, 12, 31, 23, 59, 59]),
        ("feb-29-2023-invalid", [2023, 2, 29, 0, 0, 0]),
        ("feb-30", [2024, 2, 30, 0, 0, 0]),
        ("april-31-invalid", [2024, 4, 31, 0, 0, 0]),
        ("month-0", [2024, 0, 1, 0, 0, 0]),
        ("month-13", [2024, 13, 1, 0, 0, 0]),
        ("day-0", [2024, 1, 0, 0, 0, 0]),
        ("day-32", [2024, 1, 32, 0, 0, 0]),
        ("hour-24", [2024, 1, 1, 24, 0, 0]),
        ("minute-60", [2024, 1, 1, 0, 60, 0]),
        ("second-60", [2024, 1, 1, 0, 0, 60]),
    ]
    epoch2time: list[dict[str, object]] = []
    for name, ep in e_cases:
        t = ref_epoch2time(ep)
        epoch2time.append({"name": name, "ep": ep, **({"time": t} if t is not None else {"invalid": True})})
    g_cases = [
        ("gps-epoch", 0, 0),
        ("appendix1-week-2278", 2278, 352718),
        ("end-of-week-2277", 2277, 604799),
        ("start-of-week-2278", 2278, 0),
        ("rollover-1024", 1024, 0),
        ("rollover-2048", 2048, 0),
        ("week-3551-int32-overflow", 3551, 0),
        ("largest-valid", 32767, 604799),
        ("negative-week", -1, 0),
        ("week-32768", 32768, 0),
        ("sec-604800", 2278, 604800),
        ("negative-sec", 2278, -1),
    ]
    gpst2time: list[dict[str, object]] = []
    for name, week, sec in g_cases:
        t = ref_gpst2time(week, sec)
        gpst2time.append({"name": name, "week": week, "sec": sec, **({"time": t} if t is not None else {"invalid": True})})
    a1_time = GPS_EPOCH + 604800 * 2278 + 352718
    assert ref_epoch2time([2023, 9, 7, 1, 58, 38]) == a1_time
    leap_day_2024 = ref_epoch2time([2024, 2, 29, 12, 34, 56])
    last_second_2099 = ref_epoch2time([2099, 12, 31, 23, 59, 59])
    assert leap_day_2024 is not None and last_second_2099 is not None
    t_cases = [
        ("gps-epoch", GPS_EPOCH),
        ("one-second-after-gps-epoch", GPS_EPOCH + 1),
        ("one-second-before-gps-epoch", GPS_EPOCH - 1),
        ("unix-epoch-invalid", 0),
        ("appendix1-time", a1_time),
        ("end-of-week-2277", GPS_EPOCH + 604800 * 2278 - 1),
        ("start-of-week-2278", GPS_EPOCH + 604800 * 2278),
        ("rollover-1024", GPS_EPOCH + 604800 * 1024),
        ("rollover-2048", GPS_EPOCH + 604800 * 2048),
        ("leap-day-2024", leap_day_2024),
        ("last-second-of-2099", last_second_2099),
        ("largest-valid-week", GPS_EPOCH + 604800 * 32768 - 1),
        ("week-32768-invalid", GPS_EPOCH + 604800 * 32768),
    ]
    time2gps: list[dict[str, object]] = []
    for name, seconds in t_cases:
        r = ref_time2gps(seconds)
        time2gps.append({"name": name, "time": seconds, **({"week": r[0], "msec": r[1]} if r else {"invalid": True})})
    return {"epoch2time": epoch2time, "gpst2time": gpst2time, "time2gps": time2gps}


# --------------------------------------------------------------------------
# YAML emission (hand-rolled to keep hex integers and comments).
# --------------------------------------------------------------------------


def scalar(value: object, key: str | None = None) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        if key in ("order", "crc"):
            return f"0x{value:04X}" if key == "crc" else f"0x{value:02X}"
        return str(value)
    if isinstance(value, list):
        return "[" + ", ".join(scalar(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {scalar(v, k)}" for k, v in value.items()) + "}"
    return json.dumps(value, ensure_ascii=False)


def emit_mapping(d: Mapping[str, object], indent: int, flow_depth: int) -> list[str]:
    """Block mapping.  Down to flow_depth levels, a nested dict that holds
    dicts or more than 6 keys is written in block style; others in flow style."""
    lines: list[str] = []
    pad = " " * indent
    for k, v in d.items():
        if isinstance(v, dict) and flow_depth > 0 and (len(v) > 6 or any(isinstance(x, dict) for x in v.values())):
            lines.append(f"{pad}{k}:")
            lines.extend(emit_mapping(v, indent + 2, flow_depth - 1))
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            lines.append(f"{pad}{k}:")
            for item in v:
                sub = emit_mapping(item, indent + 4, 0)
                sub[0] = pad + "  - " + sub[0].lstrip()
                lines.extend(sub)
        else:
            lines.append(f"{pad}{k}: {scalar(v, k)}")
    return lines


PACKETS_HEADER = """\
# GCU Private Protocol V2.0.6 (XF camera gimbal pods): example packets of
# Appendix 1 (host example), Appendix 2 (GCU example) and Appendix 5 (example
# data packages), transcribed from a noisy OCR of the vendor document.
#
# Generated by conformance/tools/transcribe.py (`transcribe.py emit`); do not
# edit by hand, edit the tool's curated tables and re-run it.
#
# Verification: every `hex` is a complete packet whose CRC-16/XMODEM (poly
# 0x1021, init 0, no reflection, no xorout) over bytes 0..S-3 equals bytes
# S-2 (high), S-1 (low) as printed in the document, and whose length field
# (bytes 2-3, u16 little-endian) equals its size.  Appendix 1 and 2 were
# transcribed from their byte tables and checked against the complete packet
# printed in the document.  Appendix 5 packets were rebuilt by a systematic
# search: the visible non-zero bytes are placed at candidate positions of the
# 72+N byte layout; a reconstruction is accepted only if its CRC equals the
# printed CRC, and among CRC matches the one with non-zero bytes only at
# plausible positions (control values/status 5-11, sub-frame request 30,
# sub-frame header 37) and the fewest corrections is chosen.  Search space:
{}
#
# ocr_fixes: the corrections applied to the OCR text, then a statement on the
# uniqueness of the placement under the CRC.  "glyphs X->Y xN" counts plain
# glyph readings (O for 0, S for 5, ...); a "zero digits removed/restored"
# note means the OCR duplicated or lost zeros in the long zero runs (byte
# positions were then fixed by the CRC).  "none" means the OCR text read
# literally is the packet.
#
# expect: only values the document states (caption numbers; for Appendix 1
# and 2 every table row), as raw integers in the packet's field shape.  Where
# the document's stated value disagrees with the CRC-verified bytes, `expect`
# holds the value the bytes give and `doc_claims` records the document's
# claim and an erratum id.  `command: "null"` is quoted so that YAML loads it
# as the command name, not as a null value.
""".format("\n".join(textwrap.wrap(SEARCH_SPACE + ".", 76, initial_indent="# ", subsequent_indent="# ")))

CRC_HEADER = """\
# CRC-16/XMODEM vectors for the GCU Private Protocol (poly 0x1021, init 0x0000,
# no input/output reflection, no xorout).  The packet CRC covers bytes 0..S-3
# and is sent high byte first.
#
# Generated by conformance/tools/transcribe.py: every expected value was
# computed with a plain bitwise loop written for this file and cross-checked
# with Python's binascii.crc_hqx(data, 0).  `data` is hex; counter-N inputs
# are bytes i & 0xff for i in 0..N-1 (N = 255, 256, 300 exercise lengths that
# do not fit the document's `uint8_t len`).  golden-* vectors are bytes 0..S-3
# of CRC-verified packets from packets.yaml; their crc equals the packet's
# last two bytes.
"""

GPS_HEADER = """\
# GPS time conversion vectors (Appendix 6 routines, with the DEFINED behaviour
# of the conformance spec rather than the document's C):
#   epoch2time(ep=[Y,M,D,h,m,s]) -> seconds since 1970-01-01 (no leap seconds);
#     valid for 1970<=Y<=2099, 1<=M<=12, 1<=D<=days in month, 0<=h<=23,
#     0<=m<=59, 0<=s<=59, else invalid.
#   gpst2time(week, sec) -> epoch2time([1980,1,6,0,0,0]) + 604800*week + sec;
#     valid for 0<=week<=32767 and 0<=sec<=604799, else invalid.
#   time2gps(time) -> (week, msec): t = time - 315964800, week = t // 604800,
#     msec = (t % 604800) * 1000; valid for time >= 315964800 and week <= 32767.
#
# Generated by conformance/tools/transcribe.py: every expected value was
# computed with Python's calendar.timegm / datetime (independently of any
# codec); `invalid: true` marks inputs outside the valid domain.
"""


def emit_packets(vectors: list[Vector]) -> str:
    lines = [PACKETS_HEADER.rstrip("\n"), "vectors:"]
    for v in vectors:
        body = emit_mapping(v, 4, 2)
        body[0] = "  - " + body[0].lstrip()
        lines.extend(body)
    return "\n".join(lines) + "\n"


def emit_list_file(header: str, sections: Sequence[tuple[str, Sequence[object]]]) -> str:
    lines = [header.rstrip("\n")]
    for name, items in sections:
        lines.append(f"{name}:")
        for item in items:
            lines.append("  - " + scalar(item))
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------
# Commands.
# --------------------------------------------------------------------------


def cmd_search() -> None:
    vectors, report = build_packet_vectors(load_source())
    for v in vectors:
        print(f"{v['id']:<45} {v['hex']}")
    print()
    for vid, fixes, unique, trivial in report:
        print("{}{}\n    {}\n    {}".format("" if trivial else "* ", vid, fixes, unique))


def cmd_emit() -> None:
    vectors, _ = build_packet_vectors(load_source())
    for v in vectors:
        hex_text = v.get("hex")
        if hex_text:
            pkt = bytes.fromhex(hex_text)
            assert not structural_problems(pkt), (v["id"], structural_problems(pkt))
            bad = compare_expect(v["expect"], decode(pkt))
            assert not bad, (v["id"], bad)
    os.makedirs(VECTORS, exist_ok=True)
    with open(os.path.join(VECTORS, "packets.yaml"), "w", encoding="utf-8") as f:
        f.write(emit_packets(vectors))
    with open(os.path.join(VECTORS, "crc.yaml"), "w", encoding="utf-8") as f:
        f.write(emit_list_file(CRC_HEADER, [("vectors", build_crc_vectors(vectors))]))
    gps = build_gps_vectors()
    with open(os.path.join(VECTORS, "gps_time.yaml"), "w", encoding="utf-8") as f:
        f.write(emit_list_file(GPS_HEADER, list(gps.items())))
    print(f"wrote {len(vectors)} packet vectors to {VECTORS}")


def cmd_check() -> int:
    import yaml

    errors = 0
    with open(os.path.join(VECTORS, "packets.yaml"), encoding="utf-8") as f:
        packets = yaml.safe_load(f)
    ids: set[str] = set()
    verified = 0
    for v in packets["vectors"]:
        assert v["id"] not in ids, v["id"]
        ids.add(v["id"])
        if v.get("hex") is None:
            print("UNVERIFIED", v["id"])
            continue
        pkt = bytes.fromhex(v["hex"])
        problems = structural_problems(pkt)
        exp = v["expect"]
        if pkt[69] != exp["order"] or COMMAND_BY_ORDER.get(pkt[69]) != exp["command"]:
            problems.append("order/command mismatch")
        problems += compare_expect(exp, decode(pkt))
        if problems:
            errors += 1
            print("FAIL", v["id"], problems)
        else:
            verified += 1
    print(f"packets.yaml: {len(packets['vectors'])} vectors, {verified} verified")
    with open(os.path.join(VECTORS, "crc.yaml"), encoding="utf-8") as f:
        crc = yaml.safe_load(f)
    for v in crc["vectors"]:
        data = bytes.fromhex(v["data"])
        if crc16_xmodem(data) != v["crc"] or binascii.crc_hqx(data, 0) != v["crc"]:
            errors += 1
            print("FAIL crc", v["name"])
    print(f"crc.yaml: {len(crc['vectors'])} vectors")
    with open(os.path.join(VECTORS, "gps_time.yaml"), encoding="utf-8") as f:
        gps = yaml.safe_load(f)
    for v in gps["epoch2time"]:
        if ref_epoch2time(v["ep"]) != v.get("time"):
            errors += 1
            print("FAIL epoch2time", v["name"])
    for v in gps["gpst2time"]:
        if ref_gpst2time(v["week"], v["sec"]) != v.get("time"):
            errors += 1
            print("FAIL gpst2time", v["name"])
    for v in gps["time2gps"]:
        want = (v["week"], v["msec"]) if "week" in v else None
        if ref_time2gps(v["time"]) != want:
            errors += 1
            print("FAIL time2gps", v["name"])
    print(f"gps_time.yaml: {sum(len(x) for x in gps.values())} vectors")
    return 1 if errors else 0


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else "search"
    commands: dict[str, Callable[[], int | None]] = {"search": cmd_search, "emit": cmd_emit, "check": cmd_check}
    sys.exit(commands[command]() or 0)
