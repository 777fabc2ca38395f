"""Protocol V0.2 commands (host order byte 69 and parameters) and feedback (GCU order and execution state).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

One dataclass per command holds its typed parameters; constant parameter
bytes are written and checked by the codec and have no attribute. Parameter
values are checked on both encode (InvalidValue) and decode (BadParams).
A parameter with a resolution also has a property named <param>_<unit> in
engineering units (gaze_guide.lat_deg), which sets the raw value, rounded.
An order the spec does not define is kept as UnknownCommand / Feedback.raw.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar, TypeAlias

from .. import _check
from .._enum import CameraMask, OpenEnum, lookup
from ..errors import BadParams, GcuError, InvalidValue
from ..framing import Buffer
from .enums import (
    ImageReverseMode,
    IsothermMode,
    NightVisionMode,
    OnOff,
    OsdCoordSource,
    RangingMode,
    TrackAction,
)

MAX_PAYLOAD = 185
_new = object.__new__
_VALUES_ON_OFF = frozenset(OnOff.__members__.values())
_ON_OFF = lookup(OnOff)
_VALUES_TRACK_ACTION = frozenset(TrackAction.__members__.values())
_TRACK_ACTION = lookup(TrackAction)
_VALUES_OSD_COORD_SOURCE = frozenset(OsdCoordSource.__members__.values())
_OSD_COORD_SOURCE = lookup(OsdCoordSource)
_VALUES_IMAGE_REVERSE_MODE = frozenset(ImageReverseMode.__members__.values())
_IMAGE_REVERSE_MODE = lookup(ImageReverseMode)
_VALUES_NIGHT_VISION_MODE = frozenset(NightVisionMode.__members__.values())
_NIGHT_VISION_MODE = lookup(NightVisionMode)
_VALUES_ISOTHERM_MODE = frozenset(IsothermMode.__members__.values())
_ISOTHERM_MODE = lookup(IsothermMode)
_VALUES_RANGING_MODE = frozenset(RangingMode.__members__.values())
_RANGING_MODE = lookup(RangingMode)


class Order:
    """Order codes (byte 69)."""

    NULL = 0x00
    CALIBRATION = 0x01
    NEUTRAL = 0x03
    OSD_COORDINATE = 0x06
    IMAGE_REVERSE = 0x07
    TIME_ZONE = 0x08
    ANGLE_CONTROL = 0x10
    HEAD_LOCK = 0x11
    HEAD_FOLLOW = 0x12
    ORTHOVIEW = 0x13
    EULER_CONTROL = 0x14
    GAZE_GUIDE = 0x15
    GAZE_LOCK = 0x16
    TRACK = 0x17
    CLICK_TO_AIM = 0x1A
    FPV = 0x1C
    SHUTTER = 0x20
    RECORD = 0x21
    ZOOM_IN = 0x22
    ZOOM_OUT = 0x23
    ZOOM_STOP = 0x24
    ZOOM_TO = 0x25
    FOCUS = 0x26
    PALETTE = 0x2A
    NIGHT_VISION = 0x2B
    AREA_TEMP = 0x30
    TEMP_ALERT = 0x31
    ISOTHERM = 0x32
    SPOT_TEMP = 0x33
    OSD = 0x73
    PIP = 0x74
    DETECTION = 0x75
    DIGITAL_ZOOM = 0x76
    LIGHTING = 0x80
    RANGING = 0x81


@dataclass(slots=True)
class Null:
    """Null (order 0x00).

    Separates commands with the same order (see transport.repeat_rule).
    """

    ORDER: ClassVar[int] = 0x00
    NAME: ClassVar[str] = "null"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x8C108F48
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Null:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Null:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"null: {size} parameter bytes, expected 0")
        return _NULL  # no parameters to keep: one shared instance


@dataclass(slots=True)
class Calibration:
    """Calibration (order 0x01).

    The pod must keep static while calibrating, which lasts a few seconds.
    """

    ORDER: ClassVar[int] = 0x01
    NAME: ClassVar[str] = "calibration"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0xE4BD5F7E
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Calibration:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Calibration:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"calibration: {size} parameter bytes, expected 0")
        return _CALIBRATION  # no parameters to keep: one shared instance


@dataclass(slots=True)
class Neutral:
    """Neutral (order 0x03).

    Head lock and head follow: the pod returns its pitch and yaw to neutral without
    switching mode. Orthoview: returns its yaw to neutral. No response in angle
    control, Euler angle control, gaze, track and FPV modes. The control values
    should be invalid while this command is in progress.

    See erratum E-NEUTRAL-ORTHOVIEW-ORDER.
    """

    ORDER: ClassVar[int] = 0x03
    NAME: ClassVar[str] = "neutral"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x042F51C3
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Neutral:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Neutral:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"neutral: {size} parameter bytes, expected 0")
        return _NEUTRAL  # no parameters to keep: one shared instance


@dataclass(slots=True)
class AngleControl:
    """Angle control (order 0x10).

    Roll and pitch are desired Euler angles, yaw the desired relative angle.

    Control values: roll euler angle, pitch euler angle, yaw relative angle.
    """

    ORDER: ClassVar[int] = 0x10
    NAME: ClassVar[str] = "angle_control"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x5AB70B82
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> AngleControl:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> AngleControl:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"angle_control: {size} parameter bytes, expected 0")
        return _ANGLE_CONTROL  # no parameters to keep: one shared instance


@dataclass(slots=True)
class HeadLock:
    """Head lock (order 0x11).

    Control values: roll invalid, pitch angular velocity, yaw angular velocity.
    """

    ORDER: ClassVar[int] = 0x11
    NAME: ClassVar[str] = "head_lock"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x6E008E48
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> HeadLock:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> HeadLock:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"head_lock: {size} parameter bytes, expected 0")
        return _HEAD_LOCK  # no parameters to keep: one shared instance


@dataclass(slots=True)
class HeadFollow:
    """Head follow (order 0x12).

    The yaw follows the carrier when its control value is 0 or invalid.

    Control values: roll invalid, pitch angular velocity, yaw angular velocity.
    """

    ORDER: ClassVar[int] = 0x12
    NAME: ClassVar[str] = "head_follow"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x497CCA24
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> HeadFollow:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> HeadFollow:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"head_follow: {size} parameter bytes, expected 0")
        return _HEAD_FOLLOW  # no parameters to keep: one shared instance


@dataclass(slots=True)
class Orthoview:
    """Orthoview (order 0x13).

    Pitch is held at -90 deg Euler angle. The yaw follows the carrier when its
    control value is 0 or invalid after switching from head follow.

    Control values: roll invalid, pitch invalid, yaw angular velocity.

    See erratum E-NEUTRAL-ORTHOVIEW-ORDER.
    """

    ORDER: ClassVar[int] = 0x13
    NAME: ClassVar[str] = "orthoview"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x627CE0CE
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Orthoview:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Orthoview:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"orthoview: {size} parameter bytes, expected 0")
        return _ORTHOVIEW  # no parameters to keep: one shared instance


@dataclass(slots=True)
class EulerControl:
    """Euler angle control (order 0x14).

    Control values: roll euler angle, pitch euler angle, yaw euler angle.
    """

    ORDER: ClassVar[int] = 0x14
    NAME: ClassVar[str] = "euler_control"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0xCA9FA60C
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> EulerControl:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> EulerControl:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"euler_control: {size} parameter bytes, expected 0")
        return _EULER_CONTROL  # no parameters to keep: one shared instance


_GAZE_GUIDE_STRUCT = struct.Struct("<iii")


@dataclass(slots=True)
class GazeGuide:
    """Gaze (geo-coordinates guide) (order 0x15).

    The pod constantly aims at the given geo-coordinate point while the control
    values are 0 or invalid; when they are valid and not 0 it switches to gaze
    (geo-target lock). Needs valid carrier INS data.

    Control values: roll invalid, pitch angular velocity, yaw angular velocity.

    See erratum E-GAZE-GUIDE-CONTROL-VALUES.
    """

    ORDER: ClassVar[int] = 0x15
    NAME: ClassVar[str] = "gaze_guide"
    PARAM_SIZE: ClassVar[int] = 12
    FINGERPRINT: ClassVar[int] = 0x0609D876
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("lon", None),
        ("lat", None),
        ("alt", None),
    )
    STRUCT: ClassVar[struct.Struct] = _GAZE_GUIDE_STRUCT
    lon: int
    """s32, resolution 1e-07 deg. Longitude of the point of interest (PP PP PP PP)"""
    lat: int
    """s32, resolution 1e-07 deg. Latitude of the point of interest (QQ QQ QQ QQ)"""
    alt: int
    """s32, resolution 0.001 m. Altitude of the point of interest, 1 mm (RR RR RR RR)"""

    @property
    def order(self) -> int:
        return self.ORDER

    @property
    def lon_deg(self) -> float:
        """lon in deg (raw / 10000000)."""
        return self.lon / 10000000

    @lon_deg.setter
    def lon_deg(self, value: float) -> None:
        self.lon = round(value * 10000000)

    @property
    def lat_deg(self) -> float:
        """lat in deg (raw / 10000000)."""
        return self.lat / 10000000

    @lat_deg.setter
    def lat_deg(self, value: float) -> None:
        self.lat = round(value * 10000000)

    @property
    def alt_m(self) -> float:
        """alt in m (raw / 1000)."""
        return self.alt / 1000

    @alt_m.setter
    def alt_m(self, value: float) -> None:
        self.alt = round(value * 1000)

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "gaze_guide.lon", self.lon, -2147483648, 2147483647)
        _check.integer(err, "gaze_guide.lat", self.lat, -2147483648, 2147483647)
        _check.integer(err, "gaze_guide.alt", self.alt, -2147483648, 2147483647)

    def pack_params(self) -> bytes:
        lon = self.lon
        lat = self.lat
        alt = self.alt
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            lon.__class__ is int
            and -2147483648 <= lon <= 2147483647
            and lat.__class__ is int
            and -2147483648 <= lat <= 2147483647
            and alt.__class__ is int
            and -2147483648 <= alt <= 2147483647
        ):
            return _GAZE_GUIDE_STRUCT.pack(lon, lat, alt)
        self.validate()
        return self.STRUCT.pack(self.lon, self.lat, self.alt)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> GazeGuide:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> GazeGuide:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 12:
            raise BadParams(f"gaze_guide: {size} parameter bytes, expected 12")
        (lon, lat, alt) = _GAZE_GUIDE_STRUCT.unpack_from(data, offset)
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.lon = lon
        command.lat = lat
        command.alt = alt
        return command


@dataclass(slots=True)
class GazeLock:
    """Gaze (geo-target lock) (order 0x16).

    The pod constantly aims at the geographic target in the centre of view while the
    control values are 0 or invalid. Needs valid carrier INS data.

    Control values: roll invalid, pitch angular velocity, yaw angular velocity.
    """

    ORDER: ClassVar[int] = 0x16
    NAME: ClassVar[str] = "gaze_lock"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x09F617E4
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> GazeLock:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> GazeLock:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"gaze_lock: {size} parameter bytes, expected 0")
        return _GAZE_LOCK  # no parameters to keep: one shared instance


_TRACK_STRUCT = struct.Struct("<BBHHHH")


@dataclass(slots=True)
class Track:
    """Track (order 0x17).

    Realised by the pod's built-in image processing unit. Screen coordinates: origin
    top-left, X rightwards, Y downwards; the screen spans [0,0]..[10000,10000].

    Control values: roll invalid, pitch invalid, yaw invalid.
    """

    ORDER: ClassVar[int] = 0x17
    NAME: ClassVar[str] = "track"
    PARAM_SIZE: ClassVar[int] = 10
    FINGERPRINT: ClassVar[int] = 0xE533B78C
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("action", TrackAction),
        ("x0", None),
        ("y0", None),
        ("x1", None),
        ("y1", None),
    )
    STRUCT: ClassVar[struct.Struct] = _TRACK_STRUCT
    action: TrackAction
    """u8. TT"""
    x0: int
    """u16, [0, 10000]. Target frame top-left corner, horizontal"""
    y0: int
    """u16, [0, 10000]. Target frame top-left corner, vertical"""
    x1: int
    """u16, [0, 10000]. Target frame lower-right corner, horizontal"""
    y1: int
    """u16, [0, 10000]. Target frame lower-right corner, vertical"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "track.action", self.action, 0, 255)
        _check.member(err, "track.action", self.action, _VALUES_TRACK_ACTION)

        _check.integer(err, "track.x0", self.x0, 0, 65535)
        _check.ranges(err, "track.x0", self.x0, ((0, 10000),))
        _check.integer(err, "track.y0", self.y0, 0, 65535)
        _check.ranges(err, "track.y0", self.y0, ((0, 10000),))
        _check.integer(err, "track.x1", self.x1, 0, 65535)
        _check.ranges(err, "track.x1", self.x1, ((0, 10000),))
        _check.integer(err, "track.y1", self.y1, 0, 65535)
        _check.ranges(err, "track.y1", self.y1, ((0, 10000),))

    def pack_params(self) -> bytes:
        action = self.action
        x0 = self.x0
        y0 = self.y0
        x1 = self.x1
        y1 = self.y1
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            (action.__class__ is int or action.__class__ is TrackAction)
            and action in _VALUES_TRACK_ACTION
            and x0.__class__ is int
            and 0 <= x0 <= 65535
            and (0 <= x0 <= 10000)
            and y0.__class__ is int
            and 0 <= y0 <= 65535
            and (0 <= y0 <= 10000)
            and x1.__class__ is int
            and 0 <= x1 <= 65535
            and (0 <= x1 <= 10000)
            and y1.__class__ is int
            and 0 <= y1 <= 65535
            and (0 <= y1 <= 10000)
        ):
            return _TRACK_STRUCT.pack(0x01, action, x0, y0, x1, y1)
        self.validate()
        return self.STRUCT.pack(0x01, self.action, self.x0, self.y0, self.x1, self.y1)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Track:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Track:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 10:
            raise BadParams(f"track: {size} parameter bytes, expected 10")
        (byte0, action, x0, y0, x1, y1) = _TRACK_STRUCT.unpack_from(data, offset)
        if byte0 != 0x01:
            raise BadParams(f"track: parameter byte 0 is 0x{byte0:02X}, expected 0x01")
        if action not in _VALUES_TRACK_ACTION:
            raise BadParams(f"track.action: 0x{action:02X} is not one of 0x00, 0x01")
        if not (0 <= x0 <= 10000):
            raise BadParams(f"track.x0: {x0} is outside [0, 10000]")
        if not (0 <= y0 <= 10000):
            raise BadParams(f"track.y0: {y0} is outside [0, 10000]")
        if not (0 <= x1 <= 10000):
            raise BadParams(f"track.x1: {x1} is outside [0, 10000]")
        if not (0 <= y1 <= 10000):
            raise BadParams(f"track.y1: {y1} is outside [0, 10000]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.action = _TRACK_ACTION[action]
        command.x0 = x0
        command.y0 = y0
        command.x1 = x1
        command.y1 = y1
        return command


_CLICK_TO_AIM_STRUCT = struct.Struct("<BHH")


@dataclass(slots=True)
class ClickToAim:
    """Click to aim (order 0x1A).

    Aims at the given screen point, then switches to head lock. The control values
    should be invalid while this command is in progress.
    """

    ORDER: ClassVar[int] = 0x1A
    NAME: ClassVar[str] = "click_to_aim"
    PARAM_SIZE: ClassVar[int] = 5
    FINGERPRINT: ClassVar[int] = 0x7A0A3E2C
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("x", None),
        ("y", None),
    )
    STRUCT: ClassVar[struct.Struct] = _CLICK_TO_AIM_STRUCT
    x: int
    """u16, [0, 10000]. Target, horizontal screen coordinate"""
    y: int
    """u16, [0, 10000]. Target, vertical screen coordinate"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "click_to_aim.x", self.x, 0, 65535)
        _check.ranges(err, "click_to_aim.x", self.x, ((0, 10000),))
        _check.integer(err, "click_to_aim.y", self.y, 0, 65535)
        _check.ranges(err, "click_to_aim.y", self.y, ((0, 10000),))

    def pack_params(self) -> bytes:
        x = self.x
        y = self.y
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            x.__class__ is int
            and 0 <= x <= 65535
            and (0 <= x <= 10000)
            and y.__class__ is int
            and 0 <= y <= 65535
            and (0 <= y <= 10000)
        ):
            return _CLICK_TO_AIM_STRUCT.pack(0x01, x, y)
        self.validate()
        return self.STRUCT.pack(0x01, self.x, self.y)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ClickToAim:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ClickToAim:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 5:
            raise BadParams(f"click_to_aim: {size} parameter bytes, expected 5")
        (byte0, x, y) = _CLICK_TO_AIM_STRUCT.unpack_from(data, offset)
        if byte0 != 0x01:
            raise BadParams(f"click_to_aim: parameter byte 0 is 0x{byte0:02X}, expected 0x01")
        if not (0 <= x <= 10000):
            raise BadParams(f"click_to_aim.x: {x} is outside [0, 10000]")
        if not (0 <= y <= 10000):
            raise BadParams(f"click_to_aim.y: {y} is outside [0, 10000]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.x = x
        command.y = y
        return command


@dataclass(slots=True)
class Fpv:
    """FPV (order 0x1C).

    The control values are desired relative angles between pod and carrier; the pod
    follows the carrier while they are invalid.

    Control values: roll relative angle, pitch relative angle, yaw relative angle.
    """

    ORDER: ClassVar[int] = 0x1C
    NAME: ClassVar[str] = "fpv"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0x5CD077B4
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        return b""

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Fpv:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Fpv:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 0:
            raise BadParams(f"fpv: {size} parameter bytes, expected 0")
        return _FPV  # no parameters to keep: one shared instance


_OSD_COORDINATE_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class OsdCoordinate:
    """OSD coordinate (order 0x06)."""

    ORDER: ClassVar[int] = 0x06
    NAME: ClassVar[str] = "osd_coordinate"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x9D84AFD0
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("coord", OsdCoordSource),)
    STRUCT: ClassVar[struct.Struct] = _OSD_COORDINATE_STRUCT
    coord: OsdCoordSource
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "osd_coordinate.coord", self.coord, 0, 255)
        _check.member(err, "osd_coordinate.coord", self.coord, _VALUES_OSD_COORD_SOURCE)

    def pack_params(self) -> bytes:
        coord = self.coord
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            coord.__class__ is int or coord.__class__ is OsdCoordSource
        ) and coord in _VALUES_OSD_COORD_SOURCE:
            return _OSD_COORDINATE_STRUCT.pack(coord)
        self.validate()
        return self.STRUCT.pack(self.coord)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> OsdCoordinate:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> OsdCoordinate:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"osd_coordinate: {size} parameter bytes, expected 1")
        coord = data[offset]  # one unsigned byte: no struct call
        if coord not in _VALUES_OSD_COORD_SOURCE:
            raise BadParams(f"osd_coordinate.coord: 0x{coord:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.coord = _OSD_COORD_SOURCE[coord]
        return command


_IMAGE_REVERSE_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class ImageReverse:
    """Image auto reverse (order 0x07)."""

    ORDER: ClassVar[int] = 0x07
    NAME: ClassVar[str] = "image_reverse"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x0A2000C9
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("reverse", ImageReverseMode),
    )
    STRUCT: ClassVar[struct.Struct] = _IMAGE_REVERSE_STRUCT
    reverse: ImageReverseMode
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "image_reverse.reverse", self.reverse, 0, 255)
        _check.member(err, "image_reverse.reverse", self.reverse, _VALUES_IMAGE_REVERSE_MODE)

    def pack_params(self) -> bytes:
        reverse = self.reverse
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            reverse.__class__ is int or reverse.__class__ is ImageReverseMode
        ) and reverse in _VALUES_IMAGE_REVERSE_MODE:
            return _IMAGE_REVERSE_STRUCT.pack(reverse)
        self.validate()
        return self.STRUCT.pack(self.reverse)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ImageReverse:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ImageReverse:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"image_reverse: {size} parameter bytes, expected 1")
        reverse = data[offset]  # one unsigned byte: no struct call
        if reverse not in _VALUES_IMAGE_REVERSE_MODE:
            raise BadParams(f"image_reverse.reverse: 0x{reverse:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.reverse = _IMAGE_REVERSE_MODE[reverse]
        return command


_TIME_ZONE_STRUCT = struct.Struct("<b")


@dataclass(slots=True)
class TimeZone:
    """Time zone (order 0x08)."""

    ORDER: ClassVar[int] = 0x08
    NAME: ClassVar[str] = "time_zone"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xBDED6B0A
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("zone", None),)
    STRUCT: ClassVar[struct.Struct] = _TIME_ZONE_STRUCT
    zone: int
    """s8. Hours from UTC (TT: S8)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "time_zone.zone", self.zone, -128, 127)

    def pack_params(self) -> bytes:
        zone = self.zone
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if zone.__class__ is int and -128 <= zone <= 127:
            return _TIME_ZONE_STRUCT.pack(zone)
        self.validate()
        return self.STRUCT.pack(self.zone)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> TimeZone:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> TimeZone:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"time_zone: {size} parameter bytes, expected 1")
        (zone,) = _TIME_ZONE_STRUCT.unpack_from(data, offset)
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.zone = zone
        return command


_SHUTTER_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Shutter:
    """Shutter (order 0x20).

    See erratum E-SHUTTER-RECORD-PARAM.
    """

    ORDER: ClassVar[int] = 0x20
    NAME: ClassVar[str] = "shutter"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xD5BB766A
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("cameras", None),)
    STRUCT: ClassVar[struct.Struct] = _SHUTTER_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "shutter.cameras", self.cameras, 0, 255)

    def pack_params(self) -> bytes:
        cameras = self.cameras
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if cameras.__class__ is int and 0 <= cameras <= 255:
            return _SHUTTER_STRUCT.pack(cameras)
        self.validate()
        return self.STRUCT.pack(self.cameras)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Shutter:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Shutter:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"shutter: {size} parameter bytes, expected 1")
        cameras = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        return command


_RECORD_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Record:
    """Start/stop recording (order 0x21).

    Starts or stops recording (the document's title is 'Start/stop recording';
    whether the pod toggles or reads the byte as start/stop is open, see
    E-SHUTTER-RECORD-PARAM).

    See erratum E-SHUTTER-RECORD-PARAM.
    """

    ORDER: ClassVar[int] = 0x21
    NAME: ClassVar[str] = "record"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xE4EB9319
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("cameras", None),)
    STRUCT: ClassVar[struct.Struct] = _RECORD_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "record.cameras", self.cameras, 0, 255)

    def pack_params(self) -> bytes:
        cameras = self.cameras
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if cameras.__class__ is int and 0 <= cameras <= 255:
            return _RECORD_STRUCT.pack(cameras)
        self.validate()
        return self.STRUCT.pack(self.cameras)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Record:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Record:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"record: {size} parameter bytes, expected 1")
        cameras = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        return command


_ZOOM_IN_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class ZoomIn:
    """Zoom in continuously (order 0x22)."""

    ORDER: ClassVar[int] = 0x22
    NAME: ClassVar[str] = "zoom_in"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xA3E4A43F
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("cameras", None),)
    STRUCT: ClassVar[struct.Struct] = _ZOOM_IN_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "zoom_in.cameras", self.cameras, 0, 255)

    def pack_params(self) -> bytes:
        cameras = self.cameras
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if cameras.__class__ is int and 0 <= cameras <= 255:
            return _ZOOM_IN_STRUCT.pack(cameras)
        self.validate()
        return self.STRUCT.pack(self.cameras)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ZoomIn:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ZoomIn:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"zoom_in: {size} parameter bytes, expected 1")
        cameras = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        return command


_ZOOM_OUT_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class ZoomOut:
    """Zoom out continuously (order 0x23)."""

    ORDER: ClassVar[int] = 0x23
    NAME: ClassVar[str] = "zoom_out"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x62E6AEFF
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("cameras", None),)
    STRUCT: ClassVar[struct.Struct] = _ZOOM_OUT_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "zoom_out.cameras", self.cameras, 0, 255)

    def pack_params(self) -> bytes:
        cameras = self.cameras
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if cameras.__class__ is int and 0 <= cameras <= 255:
            return _ZOOM_OUT_STRUCT.pack(cameras)
        self.validate()
        return self.STRUCT.pack(self.cameras)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ZoomOut:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ZoomOut:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"zoom_out: {size} parameter bytes, expected 1")
        cameras = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        return command


_ZOOM_STOP_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class ZoomStop:
    """Zoom stop (order 0x24)."""

    ORDER: ClassVar[int] = 0x24
    NAME: ClassVar[str] = "zoom_stop"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xF16002E6
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("cameras", None),)
    STRUCT: ClassVar[struct.Struct] = _ZOOM_STOP_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "zoom_stop.cameras", self.cameras, 0, 255)

    def pack_params(self) -> bytes:
        cameras = self.cameras
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if cameras.__class__ is int and 0 <= cameras <= 255:
            return _ZOOM_STOP_STRUCT.pack(cameras)
        self.validate()
        return self.STRUCT.pack(self.cameras)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ZoomStop:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ZoomStop:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"zoom_stop: {size} parameter bytes, expected 1")
        cameras = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        return command


_ZOOM_TO_STRUCT = struct.Struct("<Bh")


@dataclass(slots=True)
class ZoomTo:
    """Zoom to specified rate (order 0x25).

    A negative ZZ is the desired zoom rate, resolution 0.1x (-10 is 1x, -150 is
    15x). A positive ZZ is the desired fraction of the zoom range: 1 is the minimum
    rate, 10000 the maximum (on a 30x camera -10 and 1 give 1x, -150 and 5000 give
    15x, -300 and 10000 give 30x). The attainable maximum depends on the product.
    """

    ORDER: ClassVar[int] = 0x25
    NAME: ClassVar[str] = "zoom_to"
    PARAM_SIZE: ClassVar[int] = 3
    FINGERPRINT: ClassVar[int] = 0xA8C13C61
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("cameras", None),
        ("zoom", None),
    )
    STRUCT: ClassVar[struct.Struct] = _ZOOM_TO_STRUCT
    cameras: int
    """u8, camera mask (bit n = camera n+1). KK: cameras to operate"""
    zoom: int
    """s16, [-32768, -10] or [1, 10000]. ZZ: negative = rate in 0.1x; positive = ratio of the zoom range"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "zoom_to.cameras", self.cameras, 0, 255)
        _check.integer(err, "zoom_to.zoom", self.zoom, -32768, 32767)
        _check.ranges(err, "zoom_to.zoom", self.zoom, ((-32768, -10), (1, 10000)))

    def pack_params(self) -> bytes:
        cameras = self.cameras
        zoom = self.zoom
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            cameras.__class__ is int
            and 0 <= cameras <= 255
            and zoom.__class__ is int
            and -32768 <= zoom <= 32767
            and (-32768 <= zoom <= -10 or 1 <= zoom <= 10000)
        ):
            return _ZOOM_TO_STRUCT.pack(cameras, zoom)
        self.validate()
        return self.STRUCT.pack(self.cameras, self.zoom)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> ZoomTo:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> ZoomTo:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 3:
            raise BadParams(f"zoom_to: {size} parameter bytes, expected 3")
        (cameras, zoom) = _ZOOM_TO_STRUCT.unpack_from(data, offset)
        if not (-32768 <= zoom <= -10 or 1 <= zoom <= 10000):
            raise BadParams(f"zoom_to.zoom: {zoom} is outside [-32768, -10] or [1, 10000]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.cameras = cameras
        command.zoom = zoom
        return command


_FOCUS_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Focus:
    """Focus (order 0x26)."""

    ORDER: ClassVar[int] = 0x26
    NAME: ClassVar[str] = "focus"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x8A777CCC
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = ()
    STRUCT: ClassVar[struct.Struct] = _FOCUS_STRUCT

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        return

    def pack_params(self) -> bytes:
        self.validate()
        return self.STRUCT.pack(0x01)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Focus:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Focus:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"focus: {size} parameter bytes, expected 1")
        byte0 = data[offset]  # one unsigned byte: no struct call
        if byte0 != 0x01:
            raise BadParams(f"focus: parameter byte 0 is 0x{byte0:02X}, expected 0x01")
        return _FOCUS  # no parameters to keep: one shared instance


_PALETTE_STRUCT = struct.Struct("<BB")


@dataclass(slots=True)
class Palette:
    """Palette (order 0x2A).

    The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask.
    """

    ORDER: ClassVar[int] = 0x2A
    NAME: ClassVar[str] = "palette"
    PARAM_SIZE: ClassVar[int] = 2
    FINGERPRINT: ClassVar[int] = 0x765A2D33
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("palette", None),)
    STRUCT: ClassVar[struct.Struct] = _PALETTE_STRUCT
    palette: int
    """u8, [0, 10]. TT: desired palette mode; 0x00 - next palette option"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "palette.palette", self.palette, 0, 255)
        _check.ranges(err, "palette.palette", self.palette, ((0, 10),))

    def pack_params(self) -> bytes:
        palette = self.palette
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if palette.__class__ is int and 0 <= palette <= 255 and (0 <= palette <= 10):
            return _PALETTE_STRUCT.pack(0x02, palette)
        self.validate()
        return self.STRUCT.pack(0x02, self.palette)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Palette:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Palette:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 2:
            raise BadParams(f"palette: {size} parameter bytes, expected 2")
        (byte0, palette) = _PALETTE_STRUCT.unpack_from(data, offset)
        if byte0 != 0x02:
            raise BadParams(f"palette: parameter byte 0 is 0x{byte0:02X}, expected 0x02")
        if not (0 <= palette <= 10):
            raise BadParams(f"palette.palette: {palette} is outside [0, 10]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.palette = palette
        return command


_NIGHT_VISION_STRUCT = struct.Struct("<BB")


@dataclass(slots=True)
class NightVision:
    """Night vision (order 0x2B)."""

    ORDER: ClassVar[int] = 0x2B
    NAME: ClassVar[str] = "night_vision"
    PARAM_SIZE: ClassVar[int] = 2
    FINGERPRINT: ClassVar[int] = 0xD699584D
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("mode", NightVisionMode),)
    STRUCT: ClassVar[struct.Struct] = _NIGHT_VISION_STRUCT
    mode: NightVisionMode
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "night_vision.mode", self.mode, 0, 255)
        _check.member(err, "night_vision.mode", self.mode, _VALUES_NIGHT_VISION_MODE)

    def pack_params(self) -> bytes:
        mode = self.mode
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            mode.__class__ is int or mode.__class__ is NightVisionMode
        ) and mode in _VALUES_NIGHT_VISION_MODE:
            return _NIGHT_VISION_STRUCT.pack(0x01, mode)
        self.validate()
        return self.STRUCT.pack(0x01, self.mode)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> NightVision:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> NightVision:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 2:
            raise BadParams(f"night_vision: {size} parameter bytes, expected 2")
        (byte0, mode) = _NIGHT_VISION_STRUCT.unpack_from(data, offset)
        if byte0 != 0x01:
            raise BadParams(f"night_vision: parameter byte 0 is 0x{byte0:02X}, expected 0x01")
        if mode not in _VALUES_NIGHT_VISION_MODE:
            raise BadParams(f"night_vision.mode: 0x{mode:02X} is not one of 0x00, 0x01, 0x02")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.mode = _NIGHT_VISION_MODE[mode]
        return command


_AREA_TEMP_STRUCT = struct.Struct("<BBHHHH")


@dataclass(slots=True)
class AreaTemp:
    """Area temperature measurement (order 0x30).

    Measurement area corners in screen coordinates (origin top-left, X rightwards, Y
    downwards, [0,0]..[10000,10000]).
    """

    ORDER: ClassVar[int] = 0x30
    NAME: ClassVar[str] = "area_temp"
    PARAM_SIZE: ClassVar[int] = 10
    FINGERPRINT: ClassVar[int] = 0xB9515C22
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("action", OnOff),
        ("x0", None),
        ("y0", None),
        ("x1", None),
        ("y1", None),
    )
    STRUCT: ClassVar[struct.Struct] = _AREA_TEMP_STRUCT
    action: OnOff
    """u8. TT: area temperature measurement off/on"""
    x0: int
    """u16, [0, 10000]. Top-left corner, horizontal"""
    y0: int
    """u16, [0, 10000]. Top-left corner, vertical"""
    x1: int
    """u16, [0, 10000]. Lower-right corner, horizontal"""
    y1: int
    """u16, [0, 10000]. Lower-right corner, vertical"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "area_temp.action", self.action, 0, 255)
        _check.member(err, "area_temp.action", self.action, _VALUES_ON_OFF)

        _check.integer(err, "area_temp.x0", self.x0, 0, 65535)
        _check.ranges(err, "area_temp.x0", self.x0, ((0, 10000),))
        _check.integer(err, "area_temp.y0", self.y0, 0, 65535)
        _check.ranges(err, "area_temp.y0", self.y0, ((0, 10000),))
        _check.integer(err, "area_temp.x1", self.x1, 0, 65535)
        _check.ranges(err, "area_temp.x1", self.x1, ((0, 10000),))
        _check.integer(err, "area_temp.y1", self.y1, 0, 65535)
        _check.ranges(err, "area_temp.y1", self.y1, ((0, 10000),))

    def pack_params(self) -> bytes:
        action = self.action
        x0 = self.x0
        y0 = self.y0
        x1 = self.x1
        y1 = self.y1
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            (action.__class__ is int or action.__class__ is OnOff)
            and action in _VALUES_ON_OFF
            and x0.__class__ is int
            and 0 <= x0 <= 65535
            and (0 <= x0 <= 10000)
            and y0.__class__ is int
            and 0 <= y0 <= 65535
            and (0 <= y0 <= 10000)
            and x1.__class__ is int
            and 0 <= x1 <= 65535
            and (0 <= x1 <= 10000)
            and y1.__class__ is int
            and 0 <= y1 <= 65535
            and (0 <= y1 <= 10000)
        ):
            return _AREA_TEMP_STRUCT.pack(0x02, action, x0, y0, x1, y1)
        self.validate()
        return self.STRUCT.pack(0x02, self.action, self.x0, self.y0, self.x1, self.y1)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> AreaTemp:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> AreaTemp:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 10:
            raise BadParams(f"area_temp: {size} parameter bytes, expected 10")
        (byte0, action, x0, y0, x1, y1) = _AREA_TEMP_STRUCT.unpack_from(data, offset)
        if byte0 != 0x02:
            raise BadParams(f"area_temp: parameter byte 0 is 0x{byte0:02X}, expected 0x02")
        if action not in _VALUES_ON_OFF:
            raise BadParams(f"area_temp.action: 0x{action:02X} is not one of 0x00, 0x01")
        if not (0 <= x0 <= 10000):
            raise BadParams(f"area_temp.x0: {x0} is outside [0, 10000]")
        if not (0 <= y0 <= 10000):
            raise BadParams(f"area_temp.y0: {y0} is outside [0, 10000]")
        if not (0 <= x1 <= 10000):
            raise BadParams(f"area_temp.x1: {x1} is outside [0, 10000]")
        if not (0 <= y1 <= 10000):
            raise BadParams(f"area_temp.y1: {y1} is outside [0, 10000]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.action = _ON_OFF[action]
        command.x0 = x0
        command.y0 = y0
        command.x1 = x1
        command.y1 = y1
        return command


_TEMP_ALERT_STRUCT = struct.Struct("<BBhh")


@dataclass(slots=True)
class TempAlert:
    """Temperature alert (order 0x31).

    See erratum E-TEMP-ALERT-TT-TEXT.
    """

    ORDER: ClassVar[int] = 0x31
    NAME: ClassVar[str] = "temp_alert"
    PARAM_SIZE: ClassVar[int] = 6
    FINGERPRINT: ClassVar[int] = 0x4A47C3E1
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("action", OnOff),
        ("high", None),
        ("low", None),
    )
    STRUCT: ClassVar[struct.Struct] = _TEMP_ALERT_STRUCT
    action: OnOff
    """u8. TT: temperature alert off/on"""
    high: int
    """s16, resolution 0.1 degC. High alert temperature"""
    low: int
    """s16, resolution 0.1 degC. Low alert temperature"""

    @property
    def order(self) -> int:
        return self.ORDER

    @property
    def high_degc(self) -> float:
        """high in degC (raw / 10)."""
        return self.high / 10

    @high_degc.setter
    def high_degc(self, value: float) -> None:
        self.high = round(value * 10)

    @property
    def low_degc(self) -> float:
        """low in degC (raw / 10)."""
        return self.low / 10

    @low_degc.setter
    def low_degc(self, value: float) -> None:
        self.low = round(value * 10)

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "temp_alert.action", self.action, 0, 255)
        _check.member(err, "temp_alert.action", self.action, _VALUES_ON_OFF)

        _check.integer(err, "temp_alert.high", self.high, -32768, 32767)
        _check.integer(err, "temp_alert.low", self.low, -32768, 32767)

    def pack_params(self) -> bytes:
        action = self.action
        high = self.high
        low = self.low
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            (action.__class__ is int or action.__class__ is OnOff)
            and action in _VALUES_ON_OFF
            and high.__class__ is int
            and -32768 <= high <= 32767
            and low.__class__ is int
            and -32768 <= low <= 32767
        ):
            return _TEMP_ALERT_STRUCT.pack(0x02, action, high, low)
        self.validate()
        return self.STRUCT.pack(0x02, self.action, self.high, self.low)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> TempAlert:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> TempAlert:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 6:
            raise BadParams(f"temp_alert: {size} parameter bytes, expected 6")
        (byte0, action, high, low) = _TEMP_ALERT_STRUCT.unpack_from(data, offset)
        if byte0 != 0x02:
            raise BadParams(f"temp_alert: parameter byte 0 is 0x{byte0:02X}, expected 0x02")
        if action not in _VALUES_ON_OFF:
            raise BadParams(f"temp_alert.action: 0x{action:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.action = _ON_OFF[action]
        command.high = high
        command.low = low
        return command


_ISOTHERM_STRUCT = struct.Struct("<BBhh")


@dataclass(slots=True)
class Isotherm:
    """Isotherm (order 0x32).

    See erratum E-ISOTHERM-ORDER.
    """

    ORDER: ClassVar[int] = 0x32
    NAME: ClassVar[str] = "isotherm"
    PARAM_SIZE: ClassVar[int] = 6
    FINGERPRINT: ClassVar[int] = 0x6036B880
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("mode", IsothermMode),
        ("high", None),
        ("low", None),
    )
    STRUCT: ClassVar[struct.Struct] = _ISOTHERM_STRUCT
    mode: IsothermMode
    """u8. TT"""
    high: int
    """s16, resolution 0.1 degC. High temperature threshold"""
    low: int
    """s16, resolution 0.1 degC. Low temperature threshold"""

    @property
    def order(self) -> int:
        return self.ORDER

    @property
    def high_degc(self) -> float:
        """high in degC (raw / 10)."""
        return self.high / 10

    @high_degc.setter
    def high_degc(self, value: float) -> None:
        self.high = round(value * 10)

    @property
    def low_degc(self) -> float:
        """low in degC (raw / 10)."""
        return self.low / 10

    @low_degc.setter
    def low_degc(self, value: float) -> None:
        self.low = round(value * 10)

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "isotherm.mode", self.mode, 0, 255)
        _check.member(err, "isotherm.mode", self.mode, _VALUES_ISOTHERM_MODE)

        _check.integer(err, "isotherm.high", self.high, -32768, 32767)
        _check.integer(err, "isotherm.low", self.low, -32768, 32767)

    def pack_params(self) -> bytes:
        mode = self.mode
        high = self.high
        low = self.low
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            (mode.__class__ is int or mode.__class__ is IsothermMode)
            and mode in _VALUES_ISOTHERM_MODE
            and high.__class__ is int
            and -32768 <= high <= 32767
            and low.__class__ is int
            and -32768 <= low <= 32767
        ):
            return _ISOTHERM_STRUCT.pack(0x02, mode, high, low)
        self.validate()
        return self.STRUCT.pack(0x02, self.mode, self.high, self.low)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Isotherm:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Isotherm:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 6:
            raise BadParams(f"isotherm: {size} parameter bytes, expected 6")
        (byte0, mode, high, low) = _ISOTHERM_STRUCT.unpack_from(data, offset)
        if byte0 != 0x02:
            raise BadParams(f"isotherm: parameter byte 0 is 0x{byte0:02X}, expected 0x02")
        if mode not in _VALUES_ISOTHERM_MODE:
            raise BadParams(f"isotherm.mode: 0x{mode:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.mode = _ISOTHERM_MODE[mode]
        command.high = high
        command.low = low
        return command


_SPOT_TEMP_STRUCT = struct.Struct("<BBHH")


@dataclass(slots=True)
class SpotTemp:
    """Spot temperature measurement (order 0x33).

    See erratum E-SPOT-TEMP-OFF-COORDINATES.
    """

    ORDER: ClassVar[int] = 0x33
    NAME: ClassVar[str] = "spot_temp"
    PARAM_SIZE: ClassVar[int] = 6
    FINGERPRINT: ClassVar[int] = 0x81298818
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (
        ("action", OnOff),
        ("x", None),
        ("y", None),
    )
    STRUCT: ClassVar[struct.Struct] = _SPOT_TEMP_STRUCT
    action: OnOff
    """u8. TT: spot temperature measurement off/on"""
    x: int
    """u16, [0, 10000]. Measurement point, horizontal screen coordinate"""
    y: int
    """u16, [0, 10000]. Measurement point, vertical screen coordinate"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "spot_temp.action", self.action, 0, 255)
        _check.member(err, "spot_temp.action", self.action, _VALUES_ON_OFF)

        _check.integer(err, "spot_temp.x", self.x, 0, 65535)
        _check.ranges(err, "spot_temp.x", self.x, ((0, 10000),))
        _check.integer(err, "spot_temp.y", self.y, 0, 65535)
        _check.ranges(err, "spot_temp.y", self.y, ((0, 10000),))

    def pack_params(self) -> bytes:
        action = self.action
        x = self.x
        y = self.y
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            (action.__class__ is int or action.__class__ is OnOff)
            and action in _VALUES_ON_OFF
            and x.__class__ is int
            and 0 <= x <= 65535
            and (0 <= x <= 10000)
            and y.__class__ is int
            and 0 <= y <= 65535
            and (0 <= y <= 10000)
        ):
            return _SPOT_TEMP_STRUCT.pack(0x02, action, x, y)
        self.validate()
        return self.STRUCT.pack(0x02, self.action, self.x, self.y)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> SpotTemp:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> SpotTemp:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 6:
            raise BadParams(f"spot_temp: {size} parameter bytes, expected 6")
        (byte0, action, x, y) = _SPOT_TEMP_STRUCT.unpack_from(data, offset)
        if byte0 != 0x02:
            raise BadParams(f"spot_temp: parameter byte 0 is 0x{byte0:02X}, expected 0x02")
        if action not in _VALUES_ON_OFF:
            raise BadParams(f"spot_temp.action: 0x{action:02X} is not one of 0x00, 0x01")
        if not (0 <= x <= 10000):
            raise BadParams(f"spot_temp.x: {x} is outside [0, 10000]")
        if not (0 <= y <= 10000):
            raise BadParams(f"spot_temp.y: {y} is outside [0, 10000]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.action = _ON_OFF[action]
        command.x = x
        command.y = y
        return command


_OSD_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Osd:
    """OSD (order 0x73).

    See erratum E-OSD-PARAM-MEANING.
    """

    ORDER: ClassVar[int] = 0x73
    NAME: ClassVar[str] = "osd"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xB9FA7FB5
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("display", OnOff),)
    STRUCT: ClassVar[struct.Struct] = _OSD_STRUCT
    display: OnOff
    """u8. TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "osd.display", self.display, 0, 255)
        _check.member(err, "osd.display", self.display, _VALUES_ON_OFF)

    def pack_params(self) -> bytes:
        display = self.display
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (display.__class__ is int or display.__class__ is OnOff) and display in _VALUES_ON_OFF:
            return _OSD_STRUCT.pack(display)
        self.validate()
        return self.STRUCT.pack(self.display)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Osd:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Osd:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"osd: {size} parameter bytes, expected 1")
        display = data[offset]  # one unsigned byte: no struct call
        if display not in _VALUES_ON_OFF:
            raise BadParams(f"osd.display: 0x{display:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.display = _ON_OFF[display]
        return command


_PIP_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Pip:
    """Pic-in-pic (order 0x74)."""

    ORDER: ClassVar[int] = 0x74
    NAME: ClassVar[str] = "pip"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xEE9220F6
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("mode", None),)
    STRUCT: ClassVar[struct.Struct] = _PIP_STRUCT
    mode: int
    """u8, [0, 4]. TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "pip.mode", self.mode, 0, 255)
        _check.ranges(err, "pip.mode", self.mode, ((0, 4),))

    def pack_params(self) -> bytes:
        mode = self.mode
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if mode.__class__ is int and 0 <= mode <= 255 and (0 <= mode <= 4):
            return _PIP_STRUCT.pack(mode)
        self.validate()
        return self.STRUCT.pack(self.mode)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Pip:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Pip:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"pip: {size} parameter bytes, expected 1")
        mode = data[offset]  # one unsigned byte: no struct call
        if not (0 <= mode <= 4):
            raise BadParams(f"pip.mode: {mode} is outside [0, 4]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.mode = mode
        return command


_DETECTION_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Detection:
    """Target detection (order 0x75)."""

    ORDER: ClassVar[int] = 0x75
    NAME: ClassVar[str] = "detection"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x17C901CB
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("enable", OnOff),)
    STRUCT: ClassVar[struct.Struct] = _DETECTION_STRUCT
    enable: OnOff
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "detection.enable", self.enable, 0, 255)
        _check.member(err, "detection.enable", self.enable, _VALUES_ON_OFF)

    def pack_params(self) -> bytes:
        enable = self.enable
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (enable.__class__ is int or enable.__class__ is OnOff) and enable in _VALUES_ON_OFF:
            return _DETECTION_STRUCT.pack(enable)
        self.validate()
        return self.STRUCT.pack(self.enable)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Detection:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Detection:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"detection: {size} parameter bytes, expected 1")
        enable = data[offset]  # one unsigned byte: no struct call
        if enable not in _VALUES_ON_OFF:
            raise BadParams(f"detection.enable: 0x{enable:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.enable = _ON_OFF[enable]
        return command


_DIGITAL_ZOOM_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class DigitalZoom:
    """Zoom camera digital zoom (order 0x76)."""

    ORDER: ClassVar[int] = 0x76
    NAME: ClassVar[str] = "digital_zoom"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xD1BE3FBA
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("enable", OnOff),)
    STRUCT: ClassVar[struct.Struct] = _DIGITAL_ZOOM_STRUCT
    enable: OnOff
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "digital_zoom.enable", self.enable, 0, 255)
        _check.member(err, "digital_zoom.enable", self.enable, _VALUES_ON_OFF)

    def pack_params(self) -> bytes:
        enable = self.enable
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (enable.__class__ is int or enable.__class__ is OnOff) and enable in _VALUES_ON_OFF:
            return _DIGITAL_ZOOM_STRUCT.pack(enable)
        self.validate()
        return self.STRUCT.pack(self.enable)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> DigitalZoom:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> DigitalZoom:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"digital_zoom: {size} parameter bytes, expected 1")
        enable = data[offset]  # one unsigned byte: no struct call
        if enable not in _VALUES_ON_OFF:
            raise BadParams(f"digital_zoom.enable: 0x{enable:02X} is not one of 0x00, 0x01")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.enable = _ON_OFF[enable]
        return command


_LIGHTING_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Lighting:
    """Lighting (order 0x80).

    Turning the light on turns night vision on too; turning it off does not turn
    night vision off.

    See erratum E-LIGHTING-OFF.
    """

    ORDER: ClassVar[int] = 0x80
    NAME: ClassVar[str] = "lighting"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x08945BC9
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("intensity", None),)
    STRUCT: ClassVar[struct.Struct] = _LIGHTING_STRUCT
    intensity: int
    """u8. TT: lighting intensity; 0 switches the light off (the example)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "lighting.intensity", self.intensity, 0, 255)

    def pack_params(self) -> bytes:
        intensity = self.intensity
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if intensity.__class__ is int and 0 <= intensity <= 255:
            return _LIGHTING_STRUCT.pack(intensity)
        self.validate()
        return self.STRUCT.pack(self.intensity)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Lighting:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Lighting:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"lighting: {size} parameter bytes, expected 1")
        intensity = data[offset]  # one unsigned byte: no struct call
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.intensity = intensity
        return command


_RANGING_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Ranging:
    """Continuous ranging (order 0x81)."""

    ORDER: ClassVar[int] = 0x81
    NAME: ClassVar[str] = "ranging"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0xFC9201C7
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("mode", RangingMode),)
    STRUCT: ClassVar[struct.Struct] = _RANGING_STRUCT
    mode: RangingMode
    """u8. """

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "ranging.mode", self.mode, 0, 255)
        _check.member(err, "ranging.mode", self.mode, _VALUES_RANGING_MODE)

    def pack_params(self) -> bytes:
        mode = self.mode
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if (
            mode.__class__ is int or mode.__class__ is RangingMode
        ) and mode in _VALUES_RANGING_MODE:
            return _RANGING_STRUCT.pack(mode)
        self.validate()
        return self.STRUCT.pack(self.mode)

    @classmethod
    def unpack_params(cls, payload: Buffer) -> Ranging:
        """Decode the parameter bytes; raise BadParams if they do not fit."""
        return cls._unpack_at(payload, 0, len(payload))

    @classmethod
    def _unpack_at(cls, data: Buffer, offset: int, size: int) -> Ranging:
        """unpack_params of data[offset : offset + size], which the caller guarantees exist."""
        if size != 1:
            raise BadParams(f"ranging: {size} parameter bytes, expected 1")
        mode = data[offset]  # one unsigned byte: no struct call
        if mode not in _VALUES_RANGING_MODE:
            raise BadParams(f"ranging.mode: 0x{mode:02X} is not one of 0x00, 0x02")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.mode = _RANGING_MODE[mode]
        return command


@dataclass(slots=True)
class UnknownCommand:
    """An order the spec does not define, with its raw parameter bytes."""

    order: int
    payload: bytes = b""
    NAME: ClassVar[None] = None

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        _check.integer(err, "order", self.order, 0, 255)
        if self.order in COMMANDS:
            raise err(
                f"order 0x{self.order:02X} is {COMMANDS[self.order].NAME}; use {COMMANDS[self.order].__name__}"
            )
        _check.byte_string(err, "payload", self.payload, MAX_PAYLOAD)

    def pack_params(self) -> bytes:
        self.validate()
        return bytes(self.payload)


Command: TypeAlias = (
    Null
    | Calibration
    | Neutral
    | AngleControl
    | HeadLock
    | HeadFollow
    | Orthoview
    | EulerControl
    | GazeGuide
    | GazeLock
    | Track
    | ClickToAim
    | Fpv
    | OsdCoordinate
    | ImageReverse
    | TimeZone
    | Shutter
    | Record
    | ZoomIn
    | ZoomOut
    | ZoomStop
    | ZoomTo
    | Focus
    | Palette
    | NightVision
    | AreaTemp
    | TempAlert
    | Isotherm
    | SpotTemp
    | Osd
    | Pip
    | Detection
    | DigitalZoom
    | Lighting
    | Ranging
    | UnknownCommand
)

COMMANDS: dict[
    int,
    type[
        Null
        | Calibration
        | Neutral
        | AngleControl
        | HeadLock
        | HeadFollow
        | Orthoview
        | EulerControl
        | GazeGuide
        | GazeLock
        | Track
        | ClickToAim
        | Fpv
        | OsdCoordinate
        | ImageReverse
        | TimeZone
        | Shutter
        | Record
        | ZoomIn
        | ZoomOut
        | ZoomStop
        | ZoomTo
        | Focus
        | Palette
        | NightVision
        | AreaTemp
        | TempAlert
        | Isotherm
        | SpotTemp
        | Osd
        | Pip
        | Detection
        | DigitalZoom
        | Lighting
        | Ranging
    ],
] = {
    0x00: Null,
    0x01: Calibration,
    0x03: Neutral,
    0x06: OsdCoordinate,
    0x07: ImageReverse,
    0x08: TimeZone,
    0x10: AngleControl,
    0x11: HeadLock,
    0x12: HeadFollow,
    0x13: Orthoview,
    0x14: EulerControl,
    0x15: GazeGuide,
    0x16: GazeLock,
    0x17: Track,
    0x1A: ClickToAim,
    0x1C: Fpv,
    0x20: Shutter,
    0x21: Record,
    0x22: ZoomIn,
    0x23: ZoomOut,
    0x24: ZoomStop,
    0x25: ZoomTo,
    0x26: Focus,
    0x2A: Palette,
    0x2B: NightVision,
    0x30: AreaTemp,
    0x31: TempAlert,
    0x32: Isotherm,
    0x33: SpotTemp,
    0x73: Osd,
    0x74: Pip,
    0x75: Detection,
    0x76: DigitalZoom,
    0x80: Lighting,
    0x81: Ranging,
}

_NULL = Null()
_CALIBRATION = Calibration()
_NEUTRAL = Neutral()
_ANGLE_CONTROL = AngleControl()
_HEAD_LOCK = HeadLock()
_HEAD_FOLLOW = HeadFollow()
_ORTHOVIEW = Orthoview()
_EULER_CONTROL = EulerControl()
_GAZE_LOCK = GazeLock()
_FPV = Fpv()
_FOCUS = Focus()

# order -> (named states, any non-zero state is a failed-camera mask, an execution state may be present)
STATES: dict[int, tuple[dict[int, str], bool, bool]] = {
    0x00: ({}, False, False),
    0x01: ({0x00: "success", 0x01: "fail", 0x02: "operating"}, False, True),
    0x03: ({0x00: "success", 0x01: "fail"}, False, True),
    0x06: ({0x00: "success", 0x01: "fail"}, False, True),
    0x07: ({0x00: "success", 0x01: "fail"}, False, True),
    0x08: ({0x00: "success", 0x01: "fail"}, False, True),
    0x10: ({0x00: "success", 0x01: "fail"}, False, True),
    0x11: ({0x00: "success", 0x01: "fail"}, False, True),
    0x12: ({0x00: "success", 0x01: "fail"}, False, True),
    0x13: ({0x00: "success", 0x01: "fail"}, False, True),
    0x14: ({0x00: "success", 0x01: "fail"}, False, True),
    0x15: ({0x00: "success", 0x01: "fail"}, False, True),
    0x16: ({0x00: "success", 0x01: "fail"}, False, True),
    0x17: ({0x00: "success", 0x01: "fail"}, False, True),
    0x1A: ({0x00: "success", 0x01: "fail"}, False, True),
    0x1C: ({0x00: "success", 0x01: "fail"}, False, True),
    0x20: ({0x00: "success"}, True, True),
    0x21: ({0x00: "success"}, True, True),
    0x22: ({0x00: "success"}, True, True),
    0x23: ({0x00: "success"}, True, True),
    0x24: ({0x00: "success"}, True, True),
    0x25: ({0x00: "success"}, True, True),
    0x26: ({0x00: "success", 0x01: "fail"}, False, True),
    0x2A: ({0x00: "success", 0x02: "fail"}, False, True),
    0x2B: ({0x00: "success", 0x01: "fail"}, False, True),
    0x30: ({0x00: "success", 0x02: "fail"}, False, True),
    0x31: ({0x00: "success", 0x02: "fail"}, False, True),
    0x32: ({0x00: "success", 0x02: "fail"}, False, True),
    0x33: ({0x00: "success", 0x02: "fail"}, False, True),
    0x73: ({0x00: "success", 0x01: "fail"}, False, True),
    0x74: ({0x00: "success", 0x01: "fail"}, False, True),
    0x75: ({0x00: "success", 0x01: "fail"}, False, True),
    0x76: ({0x00: "success", 0x01: "fail"}, False, True),
    0x80: ({0x00: "success", 0x01: "fail"}, False, True),
    0x81: ({0x00: "success", 0x01: "fail"}, False, True),
}


# order -> (roll, pitch, yaw): what the control values (host bytes 5-10) mean in the mode the order enters
CONTROL: dict[int, tuple[str, str, str]] = {
    0x10: ("euler_angle", "euler_angle", "relative_angle"),  # angle_control
    0x11: ("invalid", "angular_velocity", "angular_velocity"),  # head_lock
    0x12: ("invalid", "angular_velocity", "angular_velocity"),  # head_follow
    0x13: ("invalid", "invalid", "angular_velocity"),  # orthoview
    0x14: ("euler_angle", "euler_angle", "euler_angle"),  # euler_control
    0x15: ("invalid", "angular_velocity", "angular_velocity"),  # gaze_guide
    0x16: ("invalid", "angular_velocity", "angular_velocity"),  # gaze_lock
    0x17: ("invalid", "invalid", "invalid"),  # track
    0x1C: ("relative_angle", "relative_angle", "relative_angle"),  # fpv
}

# order -> the pod operating mode (GCU byte 5) it leads to
ENTERS_MODE: dict[int, int] = {
    0x10: 0x10,  # angle_control -> angle_control
    0x11: 0x11,  # head_lock -> head_lock
    0x12: 0x12,  # head_follow -> head_follow
    0x13: 0x13,  # orthoview -> orthoview
    0x14: 0x14,  # euler_control -> euler_control
    0x15: 0x16,  # gaze_guide -> gaze
    0x16: 0x16,  # gaze_lock -> gaze
    0x17: 0x17,  # track -> track
    0x1A: 0x11,  # click_to_aim -> head_lock
    0x1C: 0x1C,  # fpv -> fpv
}


# order -> the decoder of its parameters: (data, offset, size) -> command
_UNPACK: dict[int, Callable[[Buffer, int, int], Command]] = {
    order: cls._unpack_at for order, cls in COMMANDS.items()
}
_decoder_of = _UNPACK.get  # bound once, for packet.py: see frames.py on why
# The same by order byte, and the one shared instance of each command without parameter bytes:
# decode's hot path indexes these instead of calling a lookup and a decoder.
_UNPACK_AT: tuple[Callable[[Buffer, int, int], Command] | None, ...] = tuple(
    map(_decoder_of, range(256))
)
_PARAMETERLESS: tuple[Command | None, ...] = tuple(
    unpack(b"", 0, 0) if unpack is not None and COMMANDS[order].PARAM_SIZE == 0 else None
    for order, unpack in enumerate(_UNPACK_AT)
)
# class -> its order byte, for encode: a lookup instead of the `order` property
_ORDER_OF: dict[type, int] = {cls: order for order, cls in COMMANDS.items()}
_order_of = _ORDER_OF.get


def command_from_params(order: int, payload: Buffer) -> Command:
    """Decode the parameters of `order`; raise BadParams if they do not fit."""
    unpack = _decoder_of(order)
    if unpack is None:
        return UnknownCommand(order, bytes(payload))
    return unpack(payload, 0, len(payload))


@dataclass(slots=True)
class Feedback:
    """The GCU's order byte and execution state.

    `state` is None when the GCU sent no execution state. For an order the
    spec does not define, `raw` holds the bytes after the order and `state`
    is None.
    """

    order: int = 0
    state: int | None = None
    raw: bytes | None = None

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        _check.integer(err, "order", self.order, 0, 255)
        known = STATES.get(self.order)
        if known is None:
            if self.state is not None:
                raise err(
                    f"order 0x{self.order:02X} is not defined; give its bytes as raw, not state"
                )
            if self.raw is None:
                raise err(f"order 0x{self.order:02X} is not defined: raw is required")
            _check.byte_string(err, "raw", self.raw, MAX_PAYLOAD)
            return
        if self.raw is not None:
            raise err(
                f"order 0x{self.order:02X} is {COMMANDS[self.order].NAME}: raw is only for undefined orders"
            )
        if self.state is not None:
            if not known[2]:
                raise err(f"{COMMANDS[self.order].NAME}: has no execution state")
            _check.integer(err, "state", self.state, 0, 255)

    def payload(self) -> bytes:
        state, order = self.state, self.order
        if self.raw is None and order.__class__ is int:  # the common case without a call
            known = STATES.get(order)
            if known is not None:
                if state is None:
                    return b""
                if known[2] and state.__class__ is int and 0 <= state <= 255:
                    return bytes((state,))
        self.validate()
        if self.raw is not None:
            return bytes(self.raw)
        return b"" if self.state is None else bytes((self.state,))

    @classmethod
    def from_payload(cls, order: int, payload: Buffer) -> Feedback:
        known = STATES.get(order)
        if known is None:
            return cls(order, None, bytes(payload))
        if not payload:
            return cls(order, None)
        if len(payload) != 1 or not known[2]:
            raise BadParams(
                f"{COMMANDS[order].NAME}: {len(payload)} execution state bytes, expected {1 if known[2] else 0}"
            )
        return cls(order, payload[0])

    @property
    def command(self) -> str | None:
        """The name of the order, or None when the spec does not define it."""
        cls = COMMANDS.get(self.order)
        return cls.NAME if cls else None

    @property
    def state_name(self) -> str | None:
        """'success', 'fail', 'operating', 'failed_cameras', or None (no state, or unnamed)."""
        known = STATES.get(self.order)
        if known is None or self.state is None:
            return None
        if self.state in known[0]:
            return known[0][self.state]
        return "failed_cameras" if known[1] else None

    @property
    def failed_cameras(self) -> CameraMask:
        """The NN mask of cameras that failed (bit n = camera n+1); empty unless the state is one."""
        known = STATES.get(self.order)
        if known is None or self.state is None or not known[1] or self.state in known[0]:
            return CameraMask(0)
        return CameraMask(self.state)
