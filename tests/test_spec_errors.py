"""A broken spec gets `file:line: message` and a non-zero exit.

Each case mutates one spot of the real spec and expects an error naming the
line of that spot.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from generator.loader import SpecErrors, load_spec
from generator.yamlsrc import SpecError

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "spec" / "gcu-v2.0.6.yaml"
TEXT = SPEC.read_text(encoding="utf-8")

# (case id, text to replace (must occur once), replacement, expected message regex)
CASES = [
    (
        "duplicate-key",
        "      - name: pitch_control\n        offset: 7\n",
        "      - name: pitch_control\n        offset: 7\n        offset: 7\n",
        r"duplicate key 'offset'",
    ),
    ("yaml-syntax", "  rate_hz: {min: 30, max: 50,", "  rate_hz: {min: 30, max: [50,", r"YAML syntax"),
    (
        "crc-coverage",
        '  covers: "bytes 0 .. S-3"',
        '  covers: "bytes 2 .. S-3"',
        r"covers is 'bytes 2 \.\. S-3'; the generated codecs implement",
    ),
    (
        "unknown-property",
        '        unit: m/s^2\n        doc: "Northward acceleration',
        '        unitt: m/s^2\n        doc: "Northward acceleration',
        r"Additional properties are not allowed \('unitt'",
    ),
    (
        "bad-type",
        "      - name: yaw_control\n        offset: 9\n        type: s16",
        "      - name: yaw_control\n        offset: 9\n        type: s17",
        r"'s17' is not one of",
    ),
    (
        "field-gap",
        "      - name: pitch_control\n        offset: 7\n",
        "      - name: pitch_control\n        offset: 8\n",
        r"gap before offset 8",
    ),
    (
        "field-overlap",
        "      - name: yaw_control\n        offset: 9\n",
        "      - name: yaw_control\n        offset: 8\n",
        r"overlaps the previous field",
    ),
    (
        "frame-size",
        '    role: main\n    offset: 5\n    size: 32\n    doc: "Main data frame from the host',
        '    role: main\n    offset: 5\n    size: 33\n    doc: "Main data frame from the host',
        r"every frame is 32 bytes",
    ),
    (
        "frame-short",
        "      - name: reserved_31_36\n        offset: 31\n        type: bytes\n        size: 6\n",
        "      - name: reserved_31_36\n        offset: 31\n        type: bytes\n        size: 5\n",
        r"fields end at byte 35, the frame ends at 36",
    ),
    ("bit-overlap", "{name: control_valid, lsb: 2,", "{name: control_valid, lsb: 1,", r"bit control_valid overlaps reserved_b1"),
    ("bit-too-wide", "{name: reserved_b3_7, lsb: 3, width: 5,", "{name: reserved_b3_7, lsb: 3, width: 6,", r"does not fit u8"),
    ("bit-missing", '          - {name: reserved_b1, lsb: 1, reserved: true, doc: "Reserved, 0"}\n', "", r"bits \[1\] are not described"),
    (
        "bitfield-signed",
        "      - name: status\n        offset: 11\n        type: u8",
        "      - name: status\n        offset: 11\n        type: s8",
        r"bitfields must be unsigned",
    ),
    ("enum-duplicate-value", "{name: head_lock, value: 0x11,", "{name: head_lock, value: 0x10,", r"duplicate value 16"),
    ("enum-too-big", "{name: d_90pro_v, value: 62,", "{name: d_90pro_v, value: 300,", r"value 300 does not fit u8"),
    ("duplicate-order", "  - name: isotherm\n    order: 0x32", "  - name: isotherm\n    order: 0x31", r"order 0x31 is already temp_alert"),
    (
        "range-too-big",
        '{name: x0, type: u16, range: [0, 10000], doc: "Target frame',
        '{name: x0, type: u16, range: [0, 70000], doc: "Target frame',
        r"range \[0, 70000\] does not fit u16",
    ),
    ("bytes-without-size", "        type: bytes\n        size: 8\n", "        type: bytes\n", r"a bytes field needs a size"),
    ("range-reversed", "{name: mode, type: u8, range: [0, 4],", "{name: mode, type: u8, range: [4, 0],", r"range \[4, 0\] is empty"),
    ("unknown-enum", "        enum: pod_mode\n", "        enum: pod_modes\n", r"unknown enum 'pod_modes'"),
    ("unknown-erratum", "    erratum: E-ISOTHERM-ORDER\n", "    erratum: E-NO-SUCH-THING\n", r"unknown erratum 'E-NO-SUCH-THING'"),
    ("crc-table", "0x9129, 0xa14a,", "0x9129, 0xa14b,", r"nibble_table\[10\] is 0xa14b, poly 0x1021 gives 0xa14a"),
    ("crc-check", "  check: 0x31C3", "  check: 0x31C4", r"check is 0x31C4, the parameters give 0x31C3"),
    ("support-unknown-model", '  models: ["Z-6A",', '  models: ["Z-6Z",', r"unknown model 'Z-6Z'"),
    (
        "support-cell-count",
        '    track:\n      cells: "Y N Y N Y Y N N Y Y Y Y Y Y Y Y Y Y N N"',
        '    track:\n      cells: "Y N Y N Y Y N N Y Y Y Y Y Y Y Y Y Y N"',
        r"track has 19 cells for 20 models",
    ),
    ("support-unknown-command", "    track:\n      cells:", "    tracking:\n      cells:", r"unknown command 'tracking'"),
    (
        "type-name-collision",
        "  - name: track\n    order: 0x17",
        "  - name: pod_mode\n    order: 0x17",
        r"name 'pod_mode' is used by both enums and commands",
    ),
    (
        "const-too-big",
        "      - {const: 0x01, type: u8}\n      - {name: action, type: u8, enum: track_action",
        "      - {const: 0x101, type: u8}\n      - {name: action, type: u8, enum: track_action",
        r"constant 257 does not fit u8",
    ),
    (
        "attitude-output-not-an-angle",
        "field: gcu_main.abs_roll, axis: y",
        "field: gcu_main.mode, axis: y",
        r"attitude: gcu_main.mode is not a frame field in degrees",
    ),
    (
        "range-source-without-range",
        "        range: [0, 604799999]\n        range_source:",
        "        range_source:",
        r"range_source without a range",
    ),
]


def mutated(old: str, new: str) -> tuple[str, int]:
    assert TEXT.count(old) == 1, f"case target must occur once: {old!r}"
    text = TEXT.replace(old, new)
    start = TEXT.index(old)
    # the first line where the mutation differs from the original
    common = 0
    while common < len(new) and common < len(old) and new[common] == old[common]:
        common += 1
    return text, TEXT[: start + common].count("\n") + 1


@pytest.mark.parametrize(("old", "new", "pattern"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_broken_spec_is_reported_with_its_line(tmp_path: Path, old: str, new: str, pattern: str) -> None:
    text, line = mutated(old, new)
    path = tmp_path / "gcu-v2.0.6.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises((SpecErrors, SpecError)) as info:
        load_spec(path)
    errors = info.value.errors if isinstance(info.value, SpecErrors) else [info.value]
    found = [e for e in errors if re.search(pattern, e.message)]
    assert found, f"no error matches {pattern!r}: {[str(e) for e in errors]}"
    assert any(abs(e.line - line) <= 1 for e in found), f"expected line {line}, got {[str(e) for e in found]}"
    assert all(str(e).startswith(f"{path}:{e.line}: ") for e in errors)


def test_there_are_at_least_15_distinct_cases() -> None:
    assert len({c[0] for c in CASES}) >= 15


def test_the_real_spec_loads() -> None:
    spec = load_spec(SPEC)
    assert len(spec.commands) == 35 and len(spec.frames) == 4


def test_command_line_exit_code_and_format(tmp_path: Path) -> None:
    text, line = mutated("{name: head_lock, value: 0x11,", "{name: head_lock, value: 0x10,")
    path = tmp_path / "broken.yaml"
    path.write_text(text, encoding="utf-8")
    done = subprocess.run([sys.executable, "-m", "generator", "check", str(path)], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 1
    assert re.match(rf"^{re.escape(str(path))}:{line}: enums/|^{re.escape(str(path))}:{line}: enum pod_mode", done.stderr), done.stderr
    ok = subprocess.run([sys.executable, "-m", "generator", "check", str(SPEC)], cwd=ROOT, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr


def test_a_range_the_document_does_not_state_is_not_enforced_on_a_parameter() -> None:
    """Gaze 0x15's longitude and latitude are only 'S32, 1e-7 deg' in the document: their
    geographic ranges are documentation, so a codec decodes any S32 there."""
    import xfgcu  # the generated package (conftest puts generated/python on the path)

    spec = load_spec(SPEC)
    gaze = next(c for c in spec.commands if c.name == "gaze_guide")
    lon, lat, alt = gaze.params
    assert lon.documented_ranges == ((-1800000000, 1800000000),) and lon.checked_ranges == ()
    assert lat.documented_ranges == ((-900000000, 900000000),) and lat.checked_ranges == ()
    host_sub = next(fr for fr in spec.frames if fr.name == "host_sub")
    frame_lon = next(f for f in host_sub.fields if f.name == "carrier_lon")
    assert frame_lon.range_source and frame_lon.ranges == ((-1800000000, 1800000000),)  # strict encoding keeps it
    packet = xfgcu.HostPacket(xfgcu.HostMain(), command=xfgcu.GazeGuide(lon=2_000_000_000, lat=-2_000_000_000, alt=0))
    again = xfgcu.decode(xfgcu.encode(packet))
    assert again.command == xfgcu.GazeGuide(lon=2_000_000_000, lat=-2_000_000_000, alt=0)
