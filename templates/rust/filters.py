"""Jinja filters of the Rust target (loaded by generator/render.py as FILTERS)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml

from generator import model as m

_LANG = yaml.safe_load((Path(__file__).parent / "language.yaml").read_text(encoding="utf-8"))
_TYPES: dict[str, dict[str, str]] = _LANG["types"]


def rs_type(f: Any) -> str:
    """The Rust type of a field's raw value (spec type name or Field)."""
    name = f if isinstance(f, str) else f.type
    size = 0 if isinstance(f, str) else f.size
    return _TYPES[name]["rust"].format(size=size)


def rs_float(f: Any) -> str:
    """The float type of a field's engineering-unit accessor."""
    return _TYPES[f.type]["float"]


def bits_type(width: int) -> str:
    """The smallest unsigned Rust type that holds a bitfield member of `width` bits."""
    return "bool" if width == 1 else rs_type(m.storage_type(width))


def lit(value: int) -> str:
    """An integer literal; hex for unsigned values, with `_` separators rustc and clippy like."""
    if value < 0:
        return str(value)
    digits = f"{value:X}"
    if len(digits) % 2:
        digits = "0" + digits
    if len(digits) > 4:
        groups = [digits[max(0, i - 4) : i] for i in range(len(digits), 0, -4)][::-1]
        digits = "_".join(groups)
    return "0x" + digits


def dec(value: int) -> str:
    """A decimal literal with `_` separators every three digits (clippy::unreadable_literal)."""
    sign = "-" if value < 0 else ""
    digits = str(abs(value))
    if len(digits) > 4:
        groups = [digits[max(0, i - 3) : i] for i in range(len(digits), 0, -3)][::-1]
        digits = "_".join(groups)
    return sign + digits


def rs_str(text: str) -> str:
    """A Rust string literal."""
    return json.dumps(text, ensure_ascii=False)


def rdoc(text: str) -> str:
    """Text made safe for a rustdoc comment: no HTML tags, links or code blocks by accident."""
    out = " ".join(str(text).split())
    for ch in ("\\", "[", "]", "<", ">", "*", "_", "`"):
        out = out.replace(ch, "\\" + ch)
    return out


def shifted(mask: int, lsb: int) -> int:
    return mask << lsb


def epoch_seconds(ep: list[int]) -> int:
    """Seconds since 1970 of [Y, M, D, h, m, s] (the spec's GPS epoch), computed here once."""
    return m.epoch_seconds(ep)


def float_lit(value: float) -> str:
    """A float literal of an exact scale factor, e.g. 100.0 or 1e7."""
    text = repr(float(value))
    return text if ("." in text or "e" in text) else text + ".0"


def unit_example(f: Any) -> dict[str, str]:
    """A raw value of the field's type and its exact engineering value, for a doctest."""
    from decimal import Decimal

    size = m.INT_TYPES[f.type][0]
    raw = {1: 123, 2: 1234, 4: 123456789}[size]
    value = Decimal(raw) * Decimal(repr(f.scale))
    text = format(value.normalize(), "f")
    return {"raw": str(raw), "value": text if "." in text else text + ".0"}


FILTERS = {
    "unit_example": unit_example,
    "rs_type": rs_type,
    "rs_float": rs_float,
    "bits_type": bits_type,
    "lit": lit,
    "dec": dec,
    "rs_str": rs_str,
    "rdoc": rdoc,
    "shifted": shifted,
    "epoch_seconds": epoch_seconds,
    "float_lit": float_lit,
}
