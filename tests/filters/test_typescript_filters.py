"""templates/typescript/filters.py: TypeScript literals and doc comments."""

from __future__ import annotations

import pytest

from generator.render import Language, environment

F = environment(Language("typescript"), None).filters


def test_ts_str_is_a_json_string() -> None:
    assert F["ts_str"]('a "b" \\ °\n') == '"a \\"b\\" \\\\ °\\n"'
    assert F["ts_str"](5) == '"5"'


def test_tsdoc_never_closes_the_comment() -> None:
    assert F["tsdoc"]("ends */ here\n and  there") == "ends *\\/ here and there"
    assert F["tsdoc"](None) == ""


def test_ts_num() -> None:
    assert [F["ts_num"](v) for v in (0, -32768, 0.01, 1e-07, 2.5)] == ["0", "-32768", "0.01", "1e-07", "2.5"]
    assert F["ts_num"](None) == "null"
    assert F["ts_num"](True) == "null"  # a bool is no number here
    with pytest.raises(TypeError):
        F["ts_num"]("5")


def test_ts_ranges_and_lower_camel() -> None:
    assert F["ts_ranges"](((-32768, -10), (1, 10000))) == "[[-32768, -10], [1, 10000]]"
    assert F["ts_ranges"](()) == "[]"
    assert [F["lower_camel"](n) for n in ("carrier_vel_north", "zoom", "z_9b_v4_t", "_x")] == ["carrierVelNorth", "zoom", "z9bV4T", "x"]
