"""templates/wireshark/filters.py: Lua literals, labels and the dissector model."""

from __future__ import annotations

from pathlib import Path

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("wireshark"), None).filters
FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def test_lua_literals() -> None:
    assert F["lua_str"]('a "b" \\') == '"a \\"b\\" \\\\"'
    assert F["lua_str"]("two\n lines") == '"two lines"'
    assert F["lua_hex"](0x1C) == "0x1C" and F["lua_hex"](0x1021, 4) == "0x1021"


def test_labels_read_as_words() -> None:
    assert F["label"]("reserved_31_36") == "Reserved (bytes 31-36)"
    assert F["label"]("reserved_b3_7") == "Reserved (B3-B7)"
    assert F["label"]("reserved_b1") == "Reserved (B1)"
    assert F["label"]("zoom_to")[:1].isupper()


def test_crc_table_is_the_specs_table_eight_to_a_line() -> None:
    spec = load_or_exit(FIXTURES / "crc-profibus.yaml")
    lines = F["crc_table"](spec)
    assert len(lines) == 32
    assert lines[0].startswith("0x0000, 0x1DCF, 0x3B9E") and all(line.count(",") == 7 for line in lines)


def test_a_field_that_differs_in_an_older_version_gets_a_name_of_its_own() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    d = F["dissector"]((older, newer))
    # pod_mode has an other value in V0.1: its value_string, and so gcu_main.mode, is registered again for V0.1
    assert d.valuestrings["pod_mode"] == [(0x11, "head_lock")]
    assert d.valuestrings["pod_mode_v1"] == [(0x11, "head_lock"), (0x10, "fpv")]
    assert d.fields["xfgcu.gcu_main.mode"].vs == "pod_mode" and d.fields["xfgcu.v1.gcu_main.mode"].vs == "pod_mode_v1"
    # a field the same in both keeps one display-filter name; one only V0.1 has needs no prefix
    assert "xfgcu.v1.host_main.roll_control" not in d.fields and "xfgcu.host_main.roll_control" in d.fields
    assert d.fields["xfgcu.gcu_sub.target_distance"].ctor == "int32"
    assert [layout.version for layout in d.layouts] == [2, 1]
    lua = F["protofield"](d.fields["xfgcu.v1.gcu_main.mode"])
    assert lua == 'ProtoField.uint8("xfgcu.v1.gcu_main.mode", "Mode", base.HEX, VS.pod_mode_v1, nil, "")'
