"""Open enums and the camera mask, shared by every protocol version.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Enums are open: a value the spec does not name decodes to a pseudo-member
named UNKNOWN_<value> (`.known` is False), so nothing on the wire is lost.
"""

from __future__ import annotations

from enum import IntEnum, IntFlag
from typing import Generic, TypeVar


class OpenEnum(IntEnum):
    """An IntEnum that keeps values the spec does not name."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (0, 255)

    @classmethod
    def _missing_(cls, value: object) -> OpenEnum | None:
        lo, hi = cls._bounds()
        if isinstance(value, int) and not isinstance(value, bool) and lo <= value <= hi:
            member = int.__new__(cls, value)
            member._name_ = f"UNKNOWN_{value}"
            member._value_ = value
            return member
        return None

    @property
    def known(self) -> bool:
        """True when the spec names this value."""
        return self._name_ in type(self).__members__


class OpenU8Enum(OpenEnum):
    """An open enum stored as u8."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (0, 255)


class OpenS8Enum(OpenEnum):
    """An open enum stored as s8."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (-128, 127)


class OpenU16Enum(OpenEnum):
    """An open enum stored as u16."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (0, 65535)


class OpenS16Enum(OpenEnum):
    """An open enum stored as s16."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (-32768, 32767)


class OpenU32Enum(OpenEnum):
    """An open enum stored as u32."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (0, 4294967295)


class OpenS32Enum(OpenEnum):
    """An open enum stored as s32."""

    @classmethod
    def _bounds(cls) -> tuple[int, int]:
        return (-2147483648, 2147483647)


class CameraMask(IntFlag):
    """A camera bitmask (KK in parameters, NN in failed execution states): bit n set
    tags camera n+1."""

    CAMERA_1 = 0x01  # Camera 1: the visible-light zoom camera by default
    CAMERA_2 = 0x02  # Camera 2: the thermal camera by default
    CAMERA_3 = 0x04
    CAMERA_4 = 0x08
    CAMERA_5 = 0x10
    CAMERA_6 = 0x20
    CAMERA_7 = 0x40
    CAMERA_8 = 0x80


E = TypeVar("E", bound=OpenEnum)


class lookup(dict[int, E], Generic[E]):  # noqa: N801 - used like a function
    """value -> member at the speed of a dict; unknown values become pseudo-members."""

    def __init__(self, enum: type[E]) -> None:
        super().__init__({int(m): m for m in enum})
        self.enum = enum

    def __missing__(self, value: int) -> E:
        return self.enum(value)
