"""Jinja filters of the C target (generator/render.py loads FILTERS).

They turn model values into C spellings: storage types, literals that compile
warning-free under -Wconversion -Wtype-limits, validity expressions and comments.
"""

from __future__ import annotations

import calendar
from pathlib import Path
from typing import Any

import yaml

_LANG = yaml.safe_load((Path(__file__).resolve().parent / "language.yaml").read_text(encoding="utf-8"))
_TYPES: dict[str, dict[str, Any]] = _LANG["types"]
_LIMITS = {
    name: ((-(1 << (t["bits"] - 1)), (1 << (t["bits"] - 1)) - 1) if t["signed"] else (0, (1 << t["bits"]) - 1))
    for name, t in _TYPES.items()
    if name != "bytes"
}


def ctype(f: Any) -> str:
    """The C storage type of a field or parameter (the element type for byte runs)."""
    return str(_TYPES[f.type]["c"])


def bit_type(b: Any) -> str:
    """The spec type of a bitfield member: the smallest unsigned type that holds its width."""
    return "u8" if b.width <= 8 else "u16" if b.width <= 16 else "u32"


def bit_ctype(b: Any) -> str:
    return str(_TYPES[bit_type(b)]["c"])


def bit_needs_check(b: Any) -> bool:
    """True when the member's storage type can hold values wider than the bit's width."""
    return bool(b.width < _TYPES[bit_type(b)]["bits"])


def clit(value: int, type_name: str) -> str:
    """A C literal of `value` for comparisons with a `type_name` operand."""
    return f"{value}{_TYPES[type_name]['suffix']}"


def cint(value: int) -> str:
    """An integer constant: hex when non-negative (0x1C), decimal when negative (-1; the shared `hex` filter gives 0x-1)."""
    return f"0x{value:02X}" if value >= 0 else str(value)


def hex_mask(value: int, type_name: str) -> str:
    """An unsigned hex literal, as wide as the type."""
    digits = _TYPES[type_name]["bits"] // 4
    return f"0x{value:0{digits}X}u"


def valid_expr(p: Any, expr: str) -> str:
    """A C expression that is true when `expr` is a value the parameter accepts; "" when every value is.

    Bounds equal to the type's own limits are left out, so that no comparison is
    always true (-Wtype-limits, -Wtautological-compare).
    """
    if p.enum is not None:
        return f"is_{p.enum.name}({expr})"
    lo_lim, hi_lim = _LIMITS[p.type]
    alternatives = []
    for lo, hi in p.checked_ranges:
        parts = []
        if lo > lo_lim:
            parts.append(f"{expr} >= {clit(lo, p.type)}")
        if hi < hi_lim:
            parts.append(f"{expr} <= {clit(hi, p.type)}")
        if not parts:
            return ""
        alternatives.append(" && ".join(parts))
    if len(alternatives) <= 1:
        return "".join(alternatives)
    return " || ".join(f"({a})" for a in alternatives)


def comment(text: Any) -> str:
    """Text that is safe inside a /* */ comment."""
    return str(text).replace("*/", "* /").replace("/*", "/ *")


def cstr(text: Any) -> str:
    """A C string literal."""
    out = []
    for ch in str(text):
        if ch in '"\\':
            out.append("\\" + ch)
        elif " " <= ch <= "~":
            out.append(ch)
        else:
            out.extend(f"\\{b:03o}" for b in ch.encode("utf-8"))
    return '"' + "".join(out) + '"'


def epoch_seconds(ep: Any) -> int:
    """Seconds since 1970 of [Y, M, D, h, m, s] (no leap seconds)."""
    return calendar.timegm(tuple(int(v) for v in ep) + (0, 0, 0))


def require(ok: Any, message: str) -> str:
    """Stop rendering when the spec leaves what the C templates assume."""
    if not ok:
        raise ValueError(f"templates/c: {message}")
    return ""


def wire_types(spec: Any) -> list[str]:
    """The wire types the frames and parameters use (the helpers gcu.c needs)."""
    used = {f.type for fr in spec.frames for f in fr.fields} | {p.type for c in spec.commands for p in c.params}
    return sorted(used)


def bitset_bytes(flags: Any) -> list[str]:
    """Flags as little-endian bytes of a bitset (flag i is bit i % 8 of byte i // 8)."""
    flags = list(flags)
    out = []
    for i in range(0, max(len(flags), 1), 8):
        byte = sum(1 << j for j, ok in enumerate(flags[i : i + 8]) if ok)
        out.append(f"0x{byte:02X}")
    return out


FILTERS = {
    "ctype": ctype,
    "bit_type": bit_type,
    "bit_ctype": bit_ctype,
    "bit_needs_check": bit_needs_check,
    "clit": clit,
    "hex_mask": hex_mask,
    "cint": cint,
    "valid_expr": valid_expr,
    "comment": comment,
    "cstr": cstr,
    "epoch_seconds": epoch_seconds,
    "require": require,
    "wire_types": wire_types,
    "bitset_bytes": bitset_bytes,
}
