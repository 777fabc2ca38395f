"""Jinja filters of the TypeScript templates (see generator/render.py)."""

from __future__ import annotations

import json
from typing import Any


def ts_str(value: object) -> str:
    """A TypeScript string literal (JSON's escapes are valid TypeScript)."""
    return json.dumps(str(value), ensure_ascii=False)


def tsdoc(text: object) -> str:
    """Text for a /** */ comment: never closes it early."""
    return " ".join(str(text or "").split()).replace("*/", "*\\/")


def ts_num(value: object) -> str:
    """A number literal: integers as written, floats by repr (1e-07, 0.01)."""
    if isinstance(value, bool) or value is None:
        return "null"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    raise TypeError(f"not a number: {value!r}")


def ts_ranges(ranges: Any) -> str:
    """[[lo, hi], ...] as a TypeScript array literal."""
    return "[" + ", ".join(f"[{lo}, {hi}]" for lo, hi in ranges) + "]"


def ts_misfit(expr: str, lo: int, hi: int) -> str:
    """A test that `expr` is NOT an integer in [lo, hi], in the bit operations V8 runs fastest.

    Each form is exactly `!(typeof v === "number" && Number.isInteger(v) && lo <= v <= hi)`: a
    string, a boolean, NaN or a fraction never equals its own masked or shifted value.
    """
    for bits in range(1, 33):
        if lo == 0 and hi == 2**bits - 1:
            return f"{expr} >>> 0 !== {expr}" if bits == 32 else f"({expr} & {hex(hi)}) !== {expr}"
        if lo == -(2 ** (bits - 1)) and hi == 2 ** (bits - 1) - 1 and bits in (8, 16, 32):
            return f"({expr} | 0) !== {expr}" if bits == 32 else f"({expr} << {32 - bits}) >> {32 - bits} !== {expr}"
    return f'!(typeof {expr} === "number" && Number.isInteger({expr}) && {expr} >= {lo} && {expr} <= {hi})'


def ts_in(expr: str, ranges: Any) -> str:
    """A test that the integer `expr` lies in one of `ranges` ([[lo, hi], ...])."""
    spans = [f"{expr} >= {lo} && {expr} <= {hi}" for lo, hi in ranges]
    return spans[0] if len(spans) == 1 else " || ".join(f"({s})" for s in spans)


def lower_camel(name: str) -> str:
    parts = [p for p in name.split("_") if p]
    return parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:]) if parts else name


FILTERS = {
    "ts_str": ts_str,
    "tsdoc": tsdoc,
    "ts_num": ts_num,
    "ts_ranges": ts_ranges,
    "lower_camel": lower_camel,
    "ts_misfit": ts_misfit,
    "ts_in": ts_in,
}
