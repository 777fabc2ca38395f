"""The filters every language gets from generator/render.py (hex, camel, ident, suffix, scale_expr, ...).

Tests of templates/<lang>/filters.py sit beside this file, one file per language: templates/ may
hold only templates, language.yaml and filters.py (generator/render.py fails on any other file).
"""

from __future__ import annotations

import keyword
import re
from functools import cache
from pathlib import Path

import pytest
import yaml

from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
IDENTIFIER_LANGUAGES = ("c", "python", "rust", "typescript")


def test_hex_writes_negative_values_as_a_valid_literal() -> None:
    hexf = environment(Language("python"), None).filters["hex"]
    assert hexf(0x1C) == "0x1C"
    assert hexf(0) == "0x00"
    assert hexf(-1) == "-0x01"  # not 0x-1, which no language parses
    assert hexf(-0x8000, 4) == "-0x8000"
    assert hexf(0xA8E5, 4) == "0xA8E5"
    assert hexf(0x1ABC) == "0x1ABC"  # wider than the width: all digits kept
    assert [eval(hexf(v)) for v in (-1, -0x8000, 255)] == [-1, -0x8000, 255]  # literals Python (and C, Rust) parse


def test_camel_and_upper() -> None:
    f = environment(Language("rust"), None).filters
    assert f["camel"]("carrier_vel_north") == "CarrierVelNorth"
    assert f["camel"]("z_9b_v4_t") == "Z9bV4T"
    assert f["camel"]("_leading__double_") == "LeadingDouble"
    assert f["upper"]("sub_frame_1") == "SUB_FRAME_1"


@pytest.mark.parametrize(
    ("lang", "word"),
    [
        ("python", "from"),
        ("python", "match"),  # a soft keyword
        ("python", "type"),  # a builtin the generated code uses (reserved in language.yaml)
        ("c", "default"),
        ("c", "bool"),
        ("c", "class"),  # C++ too: gcu.h is included from C++
        ("rust", "type"),
        ("rust", "match"),
        ("typescript", "delete"),
    ],
)
def test_ident_renames_a_reserved_word(lang: str, word: str) -> None:
    ident = environment(Language(lang), None).filters["ident"]
    assert ident(word) == word + "_"
    assert ident("zoom") == "zoom"


def test_every_python_keyword_is_renamed() -> None:
    ident = Language("python").ident
    for word in [*keyword.kwlist, *keyword.softkwlist]:
        assert ident(word) == word + "_", word


@cache
def _spec_units() -> frozenset[str]:
    units: set[str] = set()

    def walk(node: object) -> None:
        if isinstance(node, dict):
            if isinstance(node.get("unit"), str):
                units.add(node["unit"])
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    for path in sorted((ROOT / "spec").glob("gcu-v*.yaml")):
        walk(yaml.load(path.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)))
    return frozenset(units)


@pytest.mark.parametrize("lang", ["python", "rust", "typescript"])
def test_every_unit_of_the_specs_has_an_identifier_suffix(lang: str) -> None:
    """deg/s -> dps, m/s^2 -> mps2: each a valid identifier part, none falling back to the default."""
    language = Language(lang)
    table = language.data["unit_suffix"]
    units = _spec_units()
    assert {"deg", "deg/s", "m/s^2"} <= units
    for unit in sorted(units):
        assert unit in table, f"templates/{lang}/language.yaml: unit {unit!r} has no suffix (it would read as {table['']!r})"
        assert re.fullmatch(r"[a-z][a-z0-9]*", language.unit_suffix(unit)), unit
    assert language.unit_suffix("deg/s") == "dps" and language.unit_suffix("m/s^2") == "mps2"
    assert len({language.unit_suffix(u) for u in units}) == len(units), "two units share a suffix"
    assert language.unit_suffix("furlong") == table[""]  # what an unlisted unit gets


@pytest.mark.parametrize(
    ("scale", "expected"),
    [(0.01, ("/", "100")), (0.1, ("/", "10")), (1e-7, ("/", "10000000")), (0.001, ("/", "1000")), (0.3, ("*", "0.3")), (2.5, ("*", "2.5"))],
)
def test_scale_expr_divides_where_exact(scale: float, expected: tuple[str, str]) -> None:
    assert environment(Language("python"), None).filters["scale_expr"](scale) == expected


def test_decimals_of_a_resolution() -> None:
    decimals = environment(Language("c"), None).filters["decimals"]
    assert [decimals(s) for s in (0.01, 0.1, 1e-7, 1, None, 0.25)] == [2, 1, 7, 0, 0, 2]


def test_wrap_keeps_words_and_indent() -> None:
    wrap = environment(Language("python"), None).filters["wrap"]
    text = "one two three four five six seven"
    assert wrap(text, 14) == "one two three\nfour five six\nseven"
    assert wrap(text, 14, "    ") == "one two\n    three four\n    five six\n    seven"  # the width counts the indent
    assert wrap("averyveryverylongword x", 5) == "averyveryverylongword\nx"  # a long word is not cut
    assert wrap("  spaced \n  out  ") == "spaced out"
