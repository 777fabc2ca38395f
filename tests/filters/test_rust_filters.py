"""templates/rust/filters.py: Rust literals, types and doc text."""

from __future__ import annotations

from generator import model as m
from generator.render import Language, environment

F = environment(Language("rust"), None).filters


def test_lit_is_hex_for_unsigned_values_with_clippy_separators() -> None:
    assert [F["lit"](v) for v in (0, 0x1C, 0xABC, 0xA8E5, 0x12345, 0xFFFFFFFF)] == [
        "0x00",
        "0x1C",
        "0x0ABC",
        "0xA8E5",
        "0x01_2345",
        "0xFFFF_FFFF",
    ]
    assert F["lit"](-1) == "-1" and F["lit"](-32768) == "-32768"  # negative: decimal, never 0x-1


def test_dec_groups_by_three_past_four_digits() -> None:
    assert [F["dec"](v) for v in (0, 1234, 12345, 1800000000, -900000000, -1000)] == [
        "0",
        "1234",
        "12_345",
        "1_800_000_000",
        "-900_000_000",
        "-1000",
    ]


def test_types() -> None:
    assert [F["rs_type"](t) for t in ("u8", "s8", "u16", "s16", "u32", "s32")] == ["u8", "i8", "u16", "i16", "u32", "i32"]
    assert F["rs_type"](m.Field("reserved", 31, "bytes", 6)) == "[u8; 6]"
    assert F["rs_float"](m.Field("lat", 0, "s32", 4, scale=1e-7)) == "f64"
    assert [F["bits_type"](w) for w in (1, 2, 8, 9, 16, 17)] == ["bool", "u8", "u8", "u16", "u16", "u32"]
    assert F["shifted"](0x7, 3) == 0x38


def test_strings_and_doc_text_are_escaped() -> None:
    assert F["rs_str"]('a "b" \\ °') == '"a \\"b\\" \\\\ °"'
    assert F["rdoc"]("see [x] <b> *y* a_b `c`") == r"see \[x\] \<b\> \*y\* a\_b \`c\`"
    assert F["rdoc"]("two\n  lines") == "two lines"


def test_float_literals_and_unit_examples_are_exact() -> None:
    assert [F["float_lit"](v) for v in (100, 10.0, 1e7, 0.01, 1e-07)] == ["100.0", "10.0", "10000000.0", "0.01", "1e-07"]
    lat = m.Field("lat", 0, "s32", 4, scale=1e-7, unit="deg")
    assert F["unit_example"](lat) == {"raw": "123456789", "value": "12.3456789"}
    assert F["unit_example"](m.Field("v", 0, "u8", 1, scale=0.1)) == {"raw": "123", "value": "12.3"}
    assert F["unit_example"](m.Field("t", 0, "u16", 2, scale=1)) == {"raw": "1234", "value": "1234.0"}
    assert F["epoch_seconds"]([1980, 1, 6, 0, 0, 0]) == 315964800  # the GPS epoch
