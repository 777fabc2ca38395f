"""Jinja filters of the sigrok protocol decoder (generator/render.py loads FILTERS)."""

from __future__ import annotations

from decimal import Decimal
from typing import Any


def decimals(scale: float | None) -> int:
    """The decimals a value in units shows: those of its resolution (0.01 -> 2, 0.1 -> 1, 1e-07 -> 7)."""
    if scale is None:
        return 0
    exponent = Decimal(str(scale)).normalize().as_tuple().exponent
    assert isinstance(exponent, int)
    return max(0, -exponent)


def pylit(value: Any) -> str:
    """A Python literal for a str, int, float or None."""
    return repr(value)


FILTERS = {"decimals": decimals, "pylit": pylit}
