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


def lower_camel(name: str) -> str:
    parts = [p for p in name.split("_") if p]
    return parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:]) if parts else name


FILTERS = {"ts_str": ts_str, "tsdoc": tsdoc, "ts_num": ts_num, "ts_ranges": ts_ranges, "lower_camel": lower_camel}
