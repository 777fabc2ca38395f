"""Protocol V0.1 commands (host order byte 69 and parameters) and feedback (GCU order and execution state).

Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

One dataclass per command holds its typed parameters; constant parameter
bytes are written and checked by the codec and have no attribute. Parameter
values are checked on both encode (InvalidValue) and decode (BadParams).
A parameter with a resolution also has a property named <param>_<unit> in
engineering units (gaze_guide.lat_deg), which sets the raw value, rounded.
An order the spec does not define is kept as UnknownCommand / Feedback.raw.

A command the newest version (V0.2) has with the same name, order and parameters
(and the same enums) is that version's class, so its ORDER, NAME and FINGERPRINT are too
(generator/model.py Spec.command_same); the tables here (COMMANDS, STATES, ...) are this version's.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar, TypeAlias

from .. import _check
from .._enum import CameraMask, OpenEnum
from ..errors import BadParams, GcuError, InvalidValue
from ..framing import Buffer
from ..v0_2 import commands as _v0_2

# V0.2's own classes (see above)
Null = _v0_2.Null
Calibration = _v0_2.Calibration
Neutral = _v0_2.Neutral
HeadLock = _v0_2.HeadLock
HeadFollow = _v0_2.HeadFollow
Orthoview = _v0_2.Orthoview
EulerControl = _v0_2.EulerControl
GazeGuide = _v0_2.GazeGuide
GazeLock = _v0_2.GazeLock
Track = _v0_2.Track
ClickToAim = _v0_2.ClickToAim
Shutter = _v0_2.Shutter
Record = _v0_2.Record
ZoomIn = _v0_2.ZoomIn
ZoomOut = _v0_2.ZoomOut
ZoomStop = _v0_2.ZoomStop
ZoomTo = _v0_2.ZoomTo
Focus = _v0_2.Focus
NightVision = _v0_2.NightVision
Osd = _v0_2.Osd
Lighting = _v0_2.Lighting
Ranging = _v0_2.Ranging

MAX_PAYLOAD = 185
_new = object.__new__


class Order:
    """Order codes (byte 69)."""

    NULL = 0x00
    CALIBRATION = 0x01
    NEUTRAL = 0x03
    FPV = 0x10
    HEAD_LOCK = 0x11
    HEAD_FOLLOW = 0x12
    ORTHOVIEW = 0x13
    EULER_CONTROL = 0x14
    GAZE_GUIDE = 0x15
    GAZE_LOCK = 0x16
    TRACK = 0x17
    CLICK_TO_AIM = 0x1A
    SHUTTER = 0x20
    RECORD = 0x21
    ZOOM_IN = 0x22
    ZOOM_OUT = 0x23
    ZOOM_STOP = 0x24
    ZOOM_TO = 0x25
    FOCUS = 0x26
    PALETTE = 0x2A
    NIGHT_VISION = 0x2B
    OSD = 0x73
    PIP = 0x74
    LIGHTING = 0x80
    RANGING = 0x81


@dataclass(slots=True)
class Fpv:
    """FPV (order 0x10).

    Roll and pitch are desired Euler angles, yaw the desired relative angle.

    Control values: roll euler angle, pitch euler angle, yaw relative angle.
    """

    ORDER: ClassVar[int] = 0x10
    NAME: ClassVar[str] = "fpv"
    PARAM_SIZE: ClassVar[int] = 0
    FINGERPRINT: ClassVar[int] = 0xF87279F6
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


_PALETTE_STRUCT = struct.Struct("<BB")


@dataclass(slots=True)
class Palette:
    """Palette (order 0x2A).

    The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask.
    """

    ORDER: ClassVar[int] = 0x2A
    NAME: ClassVar[str] = "palette"
    PARAM_SIZE: ClassVar[int] = 2
    FINGERPRINT: ClassVar[int] = 0xCAF7D145
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("palette", None),)
    STRUCT: ClassVar[struct.Struct] = _PALETTE_STRUCT
    palette: int
    """u8, [0, 100]. TT: desired palette mode; 0x00 - next palette option"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "palette.palette", self.palette, 0, 255)
        _check.ranges(err, "palette.palette", self.palette, ((0, 100),))

    def pack_params(self) -> bytes:
        palette = self.palette
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if palette.__class__ is int and 0 <= palette <= 255 and (0 <= palette <= 100):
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
        if not (0 <= palette <= 100):
            raise BadParams(f"palette.palette: {palette} is outside [0, 100]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.palette = palette
        return command


_PIP_STRUCT = struct.Struct("<B")


@dataclass(slots=True)
class Pip:
    """Pic-in-pic (order 0x74)."""

    ORDER: ClassVar[int] = 0x74
    NAME: ClassVar[str] = "pip"
    PARAM_SIZE: ClassVar[int] = 1
    FINGERPRINT: ClassVar[int] = 0x8B82A0D0
    # (name, enum class or None) of each named parameter, in wire order
    PARAMS: ClassVar[tuple[tuple[str, type[OpenEnum] | None], ...]] = (("mode", None),)
    STRUCT: ClassVar[struct.Struct] = _PIP_STRUCT
    mode: int
    """u8, [0, 0]. TT: 0x00 - next pic-in-pic option (the only value before V2.0.5)"""

    @property
    def order(self) -> int:
        return self.ORDER

    def validate(self, err: type[GcuError] = InvalidValue) -> None:
        """Raise `err` naming the first parameter that is out of range."""
        _check.integer(err, "pip.mode", self.mode, 0, 255)
        _check.ranges(err, "pip.mode", self.mode, ((0, 0),))

    def pack_params(self) -> bytes:
        mode = self.mode
        # the common case, plain ints (or members) in range, without a call; validate() names a bad one
        if mode.__class__ is int and 0 <= mode <= 255 and (0 <= mode <= 0):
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
        if not (0 <= mode <= 0):
            raise BadParams(f"pip.mode: {mode} is outside [0, 0]")
        command = _new(cls)  # the fields stored straight into the slots: no __init__ call
        command.mode = mode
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
    | Fpv
    | HeadLock
    | HeadFollow
    | Orthoview
    | EulerControl
    | GazeGuide
    | GazeLock
    | Track
    | ClickToAim
    | Shutter
    | Record
    | ZoomIn
    | ZoomOut
    | ZoomStop
    | ZoomTo
    | Focus
    | Palette
    | NightVision
    | Osd
    | Pip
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
        | Fpv
        | HeadLock
        | HeadFollow
        | Orthoview
        | EulerControl
        | GazeGuide
        | GazeLock
        | Track
        | ClickToAim
        | Shutter
        | Record
        | ZoomIn
        | ZoomOut
        | ZoomStop
        | ZoomTo
        | Focus
        | Palette
        | NightVision
        | Osd
        | Pip
        | Lighting
        | Ranging
    ],
] = {
    0x00: Null,
    0x01: Calibration,
    0x03: Neutral,
    0x10: Fpv,
    0x11: HeadLock,
    0x12: HeadFollow,
    0x13: Orthoview,
    0x14: EulerControl,
    0x15: GazeGuide,
    0x16: GazeLock,
    0x17: Track,
    0x1A: ClickToAim,
    0x20: Shutter,
    0x21: Record,
    0x22: ZoomIn,
    0x23: ZoomOut,
    0x24: ZoomStop,
    0x25: ZoomTo,
    0x26: Focus,
    0x2A: Palette,
    0x2B: NightVision,
    0x73: Osd,
    0x74: Pip,
    0x80: Lighting,
    0x81: Ranging,
}

_FPV = Fpv()

# order -> (named states, any non-zero state is a failed-camera mask, an execution state may be present)
STATES: dict[int, tuple[dict[int, str], bool, bool]] = {
    0x00: ({}, False, False),
    0x01: ({0x00: "success", 0x01: "fail", 0x02: "operating"}, False, True),
    0x03: ({0x00: "success", 0x01: "fail"}, False, True),
    0x10: ({0x00: "success", 0x01: "fail"}, False, True),
    0x11: ({0x00: "success", 0x01: "fail"}, False, True),
    0x12: ({0x00: "success", 0x01: "fail"}, False, True),
    0x13: ({0x00: "success", 0x01: "fail"}, False, True),
    0x14: ({0x00: "success", 0x01: "fail"}, False, True),
    0x15: ({0x00: "success", 0x01: "fail"}, False, True),
    0x16: ({0x00: "success", 0x01: "fail"}, False, True),
    0x17: ({0x00: "success", 0x01: "fail"}, False, True),
    0x1A: ({0x00: "success", 0x01: "fail"}, False, True),
    0x20: ({0x00: "success"}, True, True),
    0x21: ({0x00: "success"}, True, True),
    0x22: ({0x00: "success"}, True, True),
    0x23: ({0x00: "success"}, True, True),
    0x24: ({0x00: "success"}, True, True),
    0x25: ({0x00: "success"}, True, True),
    0x26: ({0x00: "success", 0x01: "fail"}, False, True),
    0x2A: ({0x00: "success", 0x02: "fail"}, False, True),
    0x2B: ({0x00: "success", 0x01: "fail"}, False, True),
    0x73: ({0x00: "success", 0x01: "fail"}, False, True),
    0x74: ({0x00: "success", 0x01: "fail"}, False, True),
    0x80: ({0x00: "success", 0x01: "fail"}, False, True),
    0x81: ({0x00: "success", 0x01: "fail"}, False, True),
}


# order -> (roll, pitch, yaw): what the control values (host bytes 5-10) mean in the mode the order enters
CONTROL: dict[int, tuple[str, str, str]] = {
    0x10: ("euler_angle", "euler_angle", "relative_angle"),  # fpv
    0x11: ("invalid", "angular_velocity", "angular_velocity"),  # head_lock
    0x12: ("invalid", "angular_velocity", "angular_velocity"),  # head_follow
    0x13: ("invalid", "invalid", "angular_velocity"),  # orthoview
    0x14: ("euler_angle", "euler_angle", "euler_angle"),  # euler_control
    0x15: ("invalid", "angular_velocity", "angular_velocity"),  # gaze_guide
    0x16: ("invalid", "angular_velocity", "angular_velocity"),  # gaze_lock
    0x17: ("invalid", "invalid", "invalid"),  # track
}

# order -> the pod operating mode (GCU byte 5) it leads to
ENTERS_MODE: dict[int, int] = {
    0x10: 0x10,  # fpv -> fpv
    0x11: 0x11,  # head_lock -> head_lock
    0x12: 0x12,  # head_follow -> head_follow
    0x13: 0x13,  # orthoview -> orthoview
    0x14: 0x14,  # euler_control -> euler_control
    0x15: 0x16,  # gaze_guide -> gaze
    0x16: 0x16,  # gaze_lock -> gaze
    0x17: 0x17,  # track -> track
    0x1A: 0x11,  # click_to_aim -> head_lock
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
