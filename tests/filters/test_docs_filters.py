"""templates/docs/filters.py: Markdown escaping, byte spans, numbers and ranges of the reference pages."""

from __future__ import annotations

from generator import model as m
from generator.render import Language, environment

F = environment(Language("docs"), None).filters


def test_md_escapes_what_markdown_would_read() -> None:
    assert F["md"]("a | b") == "a \\| b"
    assert F["md"]("<b> *x* ~y~ `z`") == "&lt;b> \\*x\\* \\~y\\~ \\`z\\`"
    assert F["md"]("sub_request and _lead trail_") == "sub_request and \\_lead trail\\_"  # inner underscores stay
    assert F["md"]("two\n\n  lines") == "two lines"
    assert F["code"]("a|b") == "`a\\|b`"


def test_anchor_and_span() -> None:
    assert F["anchor"]("E-CARRIER-VELOCITY-RESOLUTION") == "e-carrier-velocity-resolution"
    assert F["anchor"]("Zoom to (x2)!") == "zoom-to-x2"
    assert [F["span"](12, 1), F["span"](12, 2), F["span"](31, 6)] == ["12", "12-13", "31-36"]


def test_numbers_have_no_float_noise() -> None:
    assert [F["number"](x) for x in (0.01, 0.1, 1e-07, 100, 2.0, -179.99, 0.001)] == ["0.01", "0.1", "1e-7", "100", "2", "-179.99", "0.001"]
    assert F["eng"](-17999, 0.01) == "-179.99"
    assert F["eng"](1800000000, 1e-7) == "180"
    assert F["eng"](-25, 0.1) == "-2.5"


def test_raw_range_in_raw_and_in_units() -> None:
    yaw = m.Field("abs_yaw", 6, "u16", 2, ranges=((0, 35999),), scale=0.01, unit="deg")
    assert F["raw_range"](yaw) == "0\u00a0…\u00a035999<br>(0\u00a0…\u00a0359.99\u00a0deg)"
    full = m.Field("v", 0, "s16", 2, ranges=((-32768, 32767),))
    assert F["raw_range"](full) == "-"
    assert F["raw_range"](m.Field("r", 0, "bytes", 4)) == "-"
    assert F["nb"]("2-3 a b") == "2\u20113\u00a0a\u00a0b"
