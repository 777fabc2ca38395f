# Copied from runtime/python/xfgcu/_fields.py by generator/ (make generate). Edit that file, not this copy.
# SPDX-License-Identifier: MIT OR Apache-2.0
"""Keeping a value inside a frame field: its resolution, its documented range, its circle.

Hand-written runtime (runtime/python/xfgcu/_fields.py, copied into the package with a banner),
shared by the client (`client`) and the pod model (`pod`), so that both wrap an angle
and clamp a value the same way. Every number comes from a frame class's generated
FIELDS table (resolution, unit, documented ranges); nothing of the spec is typed here.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

_TURN_DEG = 360.0


def per_unit(scale: float) -> float:
    """Raw values per engineering unit: 1 / scale, an exact integer for a decimal resolution
    such as 0.01 (100.0), as the codec's unit setters multiply by."""
    inverse = 1 / scale
    return float(round(inverse)) if math.isclose(inverse, round(inverse)) else inverse


@dataclass(frozen=True)
class FieldFit:
    """What keeping a value inside one frame field takes, from the field's FIELDS entry."""

    factor: float
    """Raw values per engineering unit (1 for an unscaled field)."""
    spans: tuple[tuple[int, int], ...]
    """The documented ranges (the type's limits where the document gives none)."""
    turn: int | None
    """The raw values of a full turn, for an angle whose range is the whole circle."""

    @classmethod
    def of(cls, scale: float | None, unit: str, spans: tuple[tuple[int, int], ...]) -> FieldFit:
        factor = 1.0 if scale is None else per_unit(scale)
        turn = round(_TURN_DEG * factor) if unit == "deg" and len(spans) == 1 else None
        if turn is not None and spans[0][1] - spans[0][0] + 1 < turn:
            turn = None  # a half circle (pitch, latitude): clamped, not wrapped
        return cls(factor, spans, turn)

    def fit(self, raw: float) -> int:
        """`raw` wrapped into the field's circle (an angle whose range is one turn), or
        clamped into its documented range. NaN counts as 0; infinities clamp."""
        if raw != raw:  # NaN
            raw = 0.0
        if self.turn is not None and -math.inf < raw < math.inf:
            lo = self.spans[0][0]
            return lo + (round(raw) - lo) % self.turn
        return self.clamp(raw)

    def clamp(self, raw: float) -> int:
        """`raw` clamped into the nearest documented range, also for an angle. NaN counts as 0."""
        if raw != raw:  # NaN
            raw = 0.0
        value = round(raw) if -math.inf < raw < math.inf else raw
        best: int | None = None
        for lo, hi in self.spans:
            inside = lo if value < lo else hi if value > hi else int(value)
            if best is None or abs(inside - value) < abs(best - value):
                best = inside
        assert best is not None
        return best


def field_fit(frame: Any, name: str) -> FieldFit:
    """The FieldFit of the integer field `name` of `frame` (a frame class), read from its
    FIELDS table now; KeyError if it has no such field."""
    for field_name, kind, _arg, scale, unit, spans in frame.FIELDS:
        if field_name == name and kind == "int":
            return FieldFit.of(scale, unit, spans)
    raise KeyError(f"{frame.__name__} has no integer field {name!r}")


def field_fits(frames: Iterable[Any]) -> dict[tuple[type, str], FieldFit]:
    """(frame class, field name) -> FieldFit of every integer field of `frames`."""
    return {
        (frame, name): FieldFit.of(scale, unit, spans)
        for frame in frames
        for name, kind, _arg, scale, unit, spans in frame.FIELDS
        if kind == "int"
    }
