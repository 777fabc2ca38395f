# SPDX-License-Identifier: MIT OR Apache-2.0
"""Value checks shared by encoding and decoding.

Each check takes the exception class to raise, so that the same rule rejects a
value with InvalidValue when encoding and with BadParams when decoding: what
the decoder accepts, the encoder accepts too.
"""

from __future__ import annotations

from collections.abc import Collection

from .errors import GcuError


def integer(err: type[GcuError], name: str, value: object, lo: int, hi: int) -> int:
    """`value` as an int in [lo, hi]; bools and floats are rejected."""
    if not isinstance(value, int) or isinstance(value, bool):
        raise err(f"{name}: expected an integer, got {type(value).__name__}")
    if not lo <= value <= hi:
        raise err(f"{name}: {value} is outside [{lo}, {hi}]")
    return value


def bit(err: type[GcuError], name: str, value: object, mask: int) -> int:
    """A bitfield member: a bool, or an int in [0, mask]."""
    if isinstance(value, bool):
        return int(value)
    return integer(err, name, value, 0, mask)


def ranges(
    err: type[GcuError], name: str, value: int, allowed: tuple[tuple[int, int], ...]
) -> None:
    for lo, hi in allowed:
        if lo <= value <= hi:
            return
    spans = " or ".join(f"[{lo}, {hi}]" for lo, hi in allowed)
    raise err(f"{name}: {value} is outside {spans}")


def member(err: type[GcuError], name: str, value: int, allowed: Collection[int]) -> None:
    if value not in allowed:
        names = ", ".join(f"0x{v:02X}" for v in sorted(allowed))
        raise err(f"{name}: 0x{value:02X} is not one of {names}")


def raw_bytes(err: type[GcuError], name: str, value: object, size: int) -> bytes:
    if not isinstance(value, (bytes, bytearray)):
        raise err(f"{name}: expected bytes, got {type(value).__name__}")
    if len(value) != size:
        raise err(f"{name}: expected {size} bytes, got {len(value)}")
    return bytes(value)


def byte_string(err: type[GcuError], name: str, value: object, max_size: int) -> bytes:
    """Bytes of any length up to `max_size`."""
    if not isinstance(value, (bytes, bytearray)):
        raise err(f"{name}: expected bytes, got {type(value).__name__}")
    if len(value) > max_size:
        raise err(f"{name}: {len(value)} bytes, at most {max_size}")
    return bytes(value)
