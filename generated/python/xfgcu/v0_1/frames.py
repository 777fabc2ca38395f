"""The four 32-byte frames of protocol V0.1: main and sub, from the host and from the GCU.

Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Fields hold the raw integers of the wire; properties named <field>_<unit>
give engineering units (and set the raw value, rounded). Bitfields are
immutable int subclasses with one property per bit field, reserved bits
included, so decoding loses nothing. Ranges the document gives for frame
fields are recorded in FIELDS but not enforced: only what a field's type can
hold is.

A frame or bitfield the newest version (V0.2) has with the same name, layout,
ranges and enums is that version's class (generator/model.py Spec.frame_same, bitfield_same).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Any, ClassVar

from .. import _check
from .._enum import lookup
from ..errors import InvalidValue
from ..framing import Buffer
from ..v0_2 import frames as _v0_2
from .enums import PodCode, PodMode, SubRequest

_new = object.__new__
_int_new = int.__new__  # a bitfield value from a decoded integer, which fits its type
_POD_MODE = lookup(PodMode)
_SUB_REQUEST = lookup(SubRequest)
_POD_CODE = lookup(PodCode)
# V0.2's own classes (see above), with the helpers packet.py imports
HostMain = _v0_2.HostMain
_unpack_host_main = _v0_2._unpack_host_main
_pack_host_main = _v0_2._pack_host_main
HostMainStatus = _v0_2.HostMainStatus
_HOST_MAIN_STATUS_VALUES = _v0_2._HOST_MAIN_STATUS_VALUES
HostSub = _v0_2.HostSub
_unpack_host_sub = _v0_2._unpack_host_sub
_pack_host_sub = _v0_2._pack_host_sub
_GCU_MAIN = struct.Struct("<BHhhhhhhhHhhh7s")
_GCU_SUB = struct.Struct("<BBBB2siiiiHH6s")
# Bound once. CPython compiles `name.method(...)` on a name another module imports as an
# attribute load, which makes a bound method on every call; packet.py imports these instead.
_unpack_gcu_main = _GCU_MAIN.unpack_from
_pack_gcu_main = _GCU_MAIN.pack_into
_unpack_gcu_sub = _GCU_SUB.unpack_from
_pack_gcu_sub = _GCU_SUB.pack_into


class GcuMainCameraStatus(int):
    """gcu_main.camera_status (bytes 6-7): Pod status (named camera status before V2.0.5).

    The raw u16, an int, with one property per bit field, reserved bits
    included. Immutable, like enum.IntFlag: replace() gives a copy with some
    bit fields changed.
    """

    __slots__ = ()
    BYTES: ClassVar[int] = 2
    # (name, lowest bit, width) of every bit field
    BITS: ClassVar[tuple[tuple[str, int, int], ...]] = (
        ("tracking_success", 0, 1),
        ("reserved_b1_6", 1, 6),
        ("range_valid", 7, 1),
        ("ranging_on", 8, 1),
        ("night_vision_on", 9, 1),
        ("lighting_on", 10, 1),
        ("reserved_b11", 11, 1),
        ("upward_power_on", 12, 1),
        ("reserved_b13_15", 13, 3),
    )

    def __new__(
        cls,
        raw: int = 0,
        *,
        tracking_success: bool | None = None,
        reserved_b1_6: int | None = None,
        range_valid: bool | None = None,
        ranging_on: bool | None = None,
        night_vision_on: bool | None = None,
        lighting_on: bool | None = None,
        reserved_b11: int | None = None,
        upward_power_on: bool | None = None,
        reserved_b13_15: int | None = None,
    ) -> GcuMainCameraStatus:
        value = _check.integer(InvalidValue, "gcu_main.camera_status", raw, 0, 0xFFFF)
        if tracking_success is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.tracking_success", tracking_success, 0x01
            )
            value = (value & ~0x01) | bits
        if reserved_b1_6 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.reserved_b1_6", reserved_b1_6, 0x3F
            )
            value = (value & ~0x7E) | bits << 1
        if range_valid is not None:
            bits = _check.bit(InvalidValue, "gcu_main.camera_status.range_valid", range_valid, 0x01)
            value = (value & ~0x80) | bits << 7
        if ranging_on is not None:
            bits = _check.bit(InvalidValue, "gcu_main.camera_status.ranging_on", ranging_on, 0x01)
            value = (value & ~0x100) | bits << 8
        if night_vision_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.night_vision_on", night_vision_on, 0x01
            )
            value = (value & ~0x200) | bits << 9
        if lighting_on is not None:
            bits = _check.bit(InvalidValue, "gcu_main.camera_status.lighting_on", lighting_on, 0x01)
            value = (value & ~0x400) | bits << 10
        if reserved_b11 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.reserved_b11", reserved_b11, 0x01
            )
            value = (value & ~0x800) | bits << 11
        if upward_power_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.upward_power_on", upward_power_on, 0x01
            )
            value = (value & ~0x1000) | bits << 12
        if reserved_b13_15 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.camera_status.reserved_b13_15", reserved_b13_15, 0x07
            )
            value = (value & ~0xE000) | bits << 13
        return int.__new__(cls, value)

    def replace(
        self,
        *,
        tracking_success: bool | None = None,
        reserved_b1_6: int | None = None,
        range_valid: bool | None = None,
        ranging_on: bool | None = None,
        night_vision_on: bool | None = None,
        lighting_on: bool | None = None,
        reserved_b11: int | None = None,
        upward_power_on: bool | None = None,
        reserved_b13_15: int | None = None,
    ) -> GcuMainCameraStatus:
        """A copy with the given bit fields changed."""
        return GcuMainCameraStatus(
            int(self),
            tracking_success=tracking_success,
            reserved_b1_6=reserved_b1_6,
            range_valid=range_valid,
            ranging_on=ranging_on,
            night_vision_on=night_vision_on,
            lighting_on=lighting_on,
            reserved_b11=reserved_b11,
            upward_power_on=upward_power_on,
            reserved_b13_15=reserved_b13_15,
        )

    @property
    def raw(self) -> int:
        """The u16 on the wire."""
        return int(self)

    def to_int(self) -> int:
        return int(self)

    def __repr__(self) -> str:
        bits = ", ".join(f"{name}={getattr(self, name)!r}" for name, _, _ in self.BITS)
        return f"GcuMainCameraStatus({bits})"

    @property
    def tracking_success(self) -> bool:
        """B0: 0 - tracking fail; 1 - tracking success"""
        return self & 0x01 != 0

    @property
    def reserved_b1_6(self) -> int:
        """B1~B6: Reserved"""
        return (self >> 1) & 0x3F

    @property
    def range_valid(self) -> bool:
        """B7: 0 - range and target coordinate invalid; 1 - valid"""
        return self & 0x80 != 0

    @property
    def ranging_on(self) -> bool:
        """B8: 0 - ranging off; 1 - ranging on"""
        return self & 0x100 != 0

    @property
    def night_vision_on(self) -> bool:
        """B9: 0 - night vision off; 1 - night vision on"""
        return self & 0x200 != 0

    @property
    def lighting_on(self) -> bool:
        """B10: 0 - lighting off; 1 - lighting on"""
        return self & 0x400 != 0

    @property
    def reserved_b11(self) -> int:
        """B11: Reserved (exposure mode before V0.1)"""
        return (self >> 11) & 0x01

    @property
    def upward_power_on(self) -> bool:
        """B12: 0 - downward power-on; 1 - upward power-on"""
        return self & 0x1000 != 0

    @property
    def reserved_b13_15(self) -> int:
        """B13~B15: Reserved"""
        return (self >> 13) & 0x07


@dataclass(slots=True)
class GcuMain:
    """Main data frame from the GCU. Bytes 5-36."""

    mode: PodMode = PodMode(0)
    """Byte 5, u8. Pod operating mode."""
    camera_status: GcuMainCameraStatus = GcuMainCameraStatus()
    """Bytes 6-7, u16. Pod status (named camera status before V2.0.5). See erratum
    E-POD-STATUS-BYTE-ORDER."""
    miss_horizontal: int = 0
    """Bytes 8-9, s16, range [-1000, 1000]. Horizontal target-missing; origin at
    the screen centre, rightward positive."""
    miss_vertical: int = 0
    """Bytes 10-11, s16, range [-1000, 1000]. Vertical target-missing; origin at
    the screen centre, downward positive."""
    rel_angle_x: int = 0
    """Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. X-axis angle
    of the camera relative to the carrier, [-18000,18000). From the motor
    encoders, independent of the carrier's INS. Camera coordinate system and
    rotate order per Appendix 4."""
    rel_angle_y: int = 0
    """Bytes 14-15, s16, resolution 0.01 deg, range [-18000, 17999]. Y-axis angle
    of the camera relative to the carrier."""
    rel_angle_z: int = 0
    """Bytes 16-17, s16, resolution 0.01 deg, range [-18000, 17999]. Z-axis angle
    of the camera relative to the carrier."""
    abs_roll: int = 0
    """Bytes 18-19, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute roll
    angle of camera; depends on the carrier's INS data. See erratum
    E-ROLL-PITCH-RANGES."""
    abs_pitch: int = 0
    """Bytes 20-21, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute pitch
    angle of camera, [-18000,18000). See erratum E-ROLL-PITCH-RANGES."""
    abs_yaw: int = 0
    """Bytes 22-23, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle
    of camera, [0,36000). Two real pods have sent it signed. See erratum
    E-CAMERA-YAW-SIGNED."""
    ang_vel_x: int = 0
    """Bytes 24-25, s16, resolution 0.01 deg/s. X-axis absolute angular velocity of
    camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION."""
    ang_vel_y: int = 0
    """Bytes 26-27, s16, resolution 0.01 deg/s. Y-axis absolute angular velocity of
    camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION."""
    ang_vel_z: int = 0
    """Bytes 28-29, s16, resolution 0.01 deg/s. Z-axis absolute angular velocity of
    camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION."""
    reserved_30_36: bytes = bytes(7)
    """Bytes 30-36, bytes[7]. Reserved"""

    STRUCT: ClassVar[struct.Struct] = _GCU_MAIN
    OFFSET: ClassVar[int] = 5
    # (name, kind, type or enum/bitfield class, scale, unit, documented ranges)
    FIELDS: ClassVar[
        tuple[tuple[str, str, Any, float | None, str, tuple[tuple[int, int], ...]], ...]
    ] = (
        ("mode", "enum", PodMode, None, "", ((0, 255),)),
        ("camera_status", "bits", GcuMainCameraStatus, None, "", ((0, 65535),)),
        ("miss_horizontal", "int", "s16", None, "", ((-1000, 1000),)),
        ("miss_vertical", "int", "s16", None, "", ((-1000, 1000),)),
        ("rel_angle_x", "int", "s16", 0.01, "deg", ((-18000, 17999),)),
        ("rel_angle_y", "int", "s16", 0.01, "deg", ((-18000, 17999),)),
        ("rel_angle_z", "int", "s16", 0.01, "deg", ((-18000, 17999),)),
        ("abs_roll", "int", "s16", 0.01, "deg", ((-9000, 9000),)),
        ("abs_pitch", "int", "s16", 0.01, "deg", ((-18000, 17999),)),
        ("abs_yaw", "int", "u16", 0.01, "deg", ((0, 35999),)),
        ("ang_vel_x", "int", "s16", 0.01, "deg/s", ((-32768, 32767),)),
        ("ang_vel_y", "int", "s16", 0.01, "deg/s", ((-32768, 32767),)),
        ("ang_vel_z", "int", "s16", 0.01, "deg/s", ((-32768, 32767),)),
        ("reserved_30_36", "bytes", 7, None, "", ()),
    )

    @classmethod
    def unpack_from(cls, data: Buffer, offset: int = 5) -> GcuMain:
        frame = _new(cls)
        (
            mode_raw,
            camera_status_raw,
            frame.miss_horizontal,
            frame.miss_vertical,
            frame.rel_angle_x,
            frame.rel_angle_y,
            frame.rel_angle_z,
            frame.abs_roll,
            frame.abs_pitch,
            frame.abs_yaw,
            frame.ang_vel_x,
            frame.ang_vel_y,
            frame.ang_vel_z,
            frame.reserved_30_36,
        ) = _unpack_gcu_main(data, offset)
        frame.mode = _POD_MODE[mode_raw]
        frame.camera_status = _int_new(GcuMainCameraStatus, camera_status_raw)
        return frame

    def pack_into(self, buf: bytearray, offset: int = 5) -> None:
        value = self.reserved_30_36
        if value.__class__ is not bytes or len(value) != 7:  # the common case without a call
            _check.raw_bytes(InvalidValue, "gcu_main.reserved_30_36", value, 7)
        try:
            self.STRUCT.pack_into(
                buf,
                offset,
                self.mode,
                self.camera_status,
                self.miss_horizontal,
                self.miss_vertical,
                self.rel_angle_x,
                self.rel_angle_y,
                self.rel_angle_z,
                self.abs_roll,
                self.abs_pitch,
                self.abs_yaw,
                self.ang_vel_x,
                self.ang_vel_y,
                self.ang_vel_z,
                self.reserved_30_36,
            )
        except (struct.error, TypeError, OverflowError):
            self._diagnose()
            raise

    def range_violations(self) -> list[str]:
        """The fields whose values lie outside the ranges the document gives (not enforced by decode).

        A bool is named too: plain encode packs it as 0 or 1, as struct does.
        """
        out = []
        for name, kind, _arg, _scale, _unit, ranges in self.FIELDS:
            value = getattr(self, name)
            if kind != "bytes" and isinstance(value, bool):
                out.append(f"gcu_main.{name}: expected an integer, got bool")
            elif (
                kind in ("int", "enum")
                and ranges
                and not any(lo <= value <= hi for lo, hi in ranges)
            ):
                spans = " or ".join(f"[{lo}, {hi}]" for lo, hi in ranges)
                out.append(f"gcu_main.{name}: {value} is outside the documented range {spans}")
        return out

    def _diagnose(self) -> None:
        """Name the field that made packing fail."""
        _check.integer(InvalidValue, "gcu_main.mode", self.mode, 0, 255)
        _check.integer(InvalidValue, "gcu_main.camera_status", self.camera_status, 0, 65535)
        _check.integer(
            InvalidValue, "gcu_main.miss_horizontal", self.miss_horizontal, -32768, 32767
        )
        _check.integer(InvalidValue, "gcu_main.miss_vertical", self.miss_vertical, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.rel_angle_x", self.rel_angle_x, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.rel_angle_y", self.rel_angle_y, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.rel_angle_z", self.rel_angle_z, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.abs_roll", self.abs_roll, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.abs_pitch", self.abs_pitch, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.abs_yaw", self.abs_yaw, 0, 65535)
        _check.integer(InvalidValue, "gcu_main.ang_vel_x", self.ang_vel_x, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.ang_vel_y", self.ang_vel_y, -32768, 32767)
        _check.integer(InvalidValue, "gcu_main.ang_vel_z", self.ang_vel_z, -32768, 32767)

    @property
    def rel_angle_x_deg(self) -> float:
        """rel_angle_x in deg (raw / 100)."""
        return self.rel_angle_x / 100

    @rel_angle_x_deg.setter
    def rel_angle_x_deg(self, value: float) -> None:
        self.rel_angle_x = round(value * 100)

    @property
    def rel_angle_y_deg(self) -> float:
        """rel_angle_y in deg (raw / 100)."""
        return self.rel_angle_y / 100

    @rel_angle_y_deg.setter
    def rel_angle_y_deg(self, value: float) -> None:
        self.rel_angle_y = round(value * 100)

    @property
    def rel_angle_z_deg(self) -> float:
        """rel_angle_z in deg (raw / 100)."""
        return self.rel_angle_z / 100

    @rel_angle_z_deg.setter
    def rel_angle_z_deg(self, value: float) -> None:
        self.rel_angle_z = round(value * 100)

    @property
    def abs_roll_deg(self) -> float:
        """abs_roll in deg (raw / 100)."""
        return self.abs_roll / 100

    @abs_roll_deg.setter
    def abs_roll_deg(self, value: float) -> None:
        self.abs_roll = round(value * 100)

    @property
    def abs_pitch_deg(self) -> float:
        """abs_pitch in deg (raw / 100)."""
        return self.abs_pitch / 100

    @abs_pitch_deg.setter
    def abs_pitch_deg(self, value: float) -> None:
        self.abs_pitch = round(value * 100)

    @property
    def abs_yaw_deg(self) -> float:
        """abs_yaw in deg (raw / 100)."""
        return self.abs_yaw / 100

    @abs_yaw_deg.setter
    def abs_yaw_deg(self, value: float) -> None:
        self.abs_yaw = round(value * 100)

    @property
    def ang_vel_x_dps(self) -> float:
        """ang_vel_x in deg/s (raw / 100)."""
        return self.ang_vel_x / 100

    @ang_vel_x_dps.setter
    def ang_vel_x_dps(self, value: float) -> None:
        self.ang_vel_x = round(value * 100)

    @property
    def ang_vel_y_dps(self) -> float:
        """ang_vel_y in deg/s (raw / 100)."""
        return self.ang_vel_y / 100

    @ang_vel_y_dps.setter
    def ang_vel_y_dps(self, value: float) -> None:
        self.ang_vel_y = round(value * 100)

    @property
    def ang_vel_z_dps(self) -> float:
        """ang_vel_z in deg/s (raw / 100)."""
        return self.ang_vel_z / 100

    @ang_vel_z_dps.setter
    def ang_vel_z_dps(self, value: float) -> None:
        self.ang_vel_z = round(value * 100)


@dataclass(slots=True)
class GcuSub:
    """Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an
    illegal sub-frame header was requested. Bytes 37-68."""

    header: int = 0
    """Byte 37, u8. Sub-frame header, 0x01"""
    hw_version: int = 0
    """Byte 38, u8, resolution 0.1. Hardware version (0x1F reads 3.1). See erratum
    E-VERSION-SCALE."""
    fw_version: int = 0
    """Byte 39, u8, resolution 0.1. Firmware version (0x32 reads 5.0). See erratum
    E-VERSION-SCALE."""
    pod_code: PodCode = PodCode.Z_6A
    """Byte 40, u8. Pod code, Appendix 7."""
    reserved_41_42: bytes = bytes(2)
    """Bytes 41-42, bytes[2]. Reserved (error code since V2.0.5)"""
    target_distance: int = 0
    """Bytes 43-46, s32, resolution 0.1 m. Distance from target, from the range
    finder. -1 m or 0 m means an invalid measurement. See erratum
    E-DISTANCE-INVALID-VALUE."""
    target_lon: int = 0
    """Bytes 47-50, s32, resolution 1e-07 deg, range [-1800000000, 1800000000].
    Longitude of target; depends on the carrier's INS data."""
    target_lat: int = 0
    """Bytes 51-54, s32, resolution 1e-07 deg, range [-900000000, 900000000].
    Latitude of target; depends on the carrier's INS data. See erratum
    E-A2-LATITUDE-BYTES."""
    target_alt: int = 0
    """Bytes 55-58, s32, resolution 0.001 m. Altitude of target, resolution 1 mm;
    depends on the carrier's INS data."""
    zoom_cam1: int = 0
    """Bytes 59-60, u16, resolution 0.1 x. Current zoom rate of camera 1 (the
    visible-light zoom camera by default)."""
    zoom_cam2: int = 0
    """Bytes 61-62, u16, resolution 0.1 x. Current zoom rate of camera 2 (the
    thermal camera by default)."""
    reserved_63_68: bytes = bytes(6)
    """Bytes 63-68, bytes[6]. Reserved (thermal camera status, camera status and
    time zone since V2.0.5)"""

    STRUCT: ClassVar[struct.Struct] = _GCU_SUB
    OFFSET: ClassVar[int] = 37
    # (name, kind, type or enum/bitfield class, scale, unit, documented ranges)
    FIELDS: ClassVar[
        tuple[tuple[str, str, Any, float | None, str, tuple[tuple[int, int], ...]], ...]
    ] = (
        ("header", "int", "u8", None, "", ((0, 255),)),
        ("hw_version", "int", "u8", 0.1, "", ((0, 255),)),
        ("fw_version", "int", "u8", 0.1, "", ((0, 255),)),
        ("pod_code", "enum", PodCode, None, "", ((0, 255),)),
        ("reserved_41_42", "bytes", 2, None, "", ()),
        ("target_distance", "int", "s32", 0.1, "m", ((-2147483648, 2147483647),)),
        ("target_lon", "int", "s32", 1e-07, "deg", ((-1800000000, 1800000000),)),
        ("target_lat", "int", "s32", 1e-07, "deg", ((-900000000, 900000000),)),
        ("target_alt", "int", "s32", 0.001, "m", ((-2147483648, 2147483647),)),
        ("zoom_cam1", "int", "u16", 0.1, "x", ((0, 65535),)),
        ("zoom_cam2", "int", "u16", 0.1, "x", ((0, 65535),)),
        ("reserved_63_68", "bytes", 6, None, "", ()),
    )

    @classmethod
    def unpack_from(cls, data: Buffer, offset: int = 37) -> GcuSub:
        frame = _new(cls)
        (
            frame.header,
            frame.hw_version,
            frame.fw_version,
            pod_code_raw,
            frame.reserved_41_42,
            frame.target_distance,
            frame.target_lon,
            frame.target_lat,
            frame.target_alt,
            frame.zoom_cam1,
            frame.zoom_cam2,
            frame.reserved_63_68,
        ) = _unpack_gcu_sub(data, offset)
        frame.pod_code = _POD_CODE[pod_code_raw]
        return frame

    def pack_into(self, buf: bytearray, offset: int = 37) -> None:
        value = self.reserved_41_42
        if value.__class__ is not bytes or len(value) != 2:  # the common case without a call
            _check.raw_bytes(InvalidValue, "gcu_sub.reserved_41_42", value, 2)
        value = self.reserved_63_68
        if value.__class__ is not bytes or len(value) != 6:  # the common case without a call
            _check.raw_bytes(InvalidValue, "gcu_sub.reserved_63_68", value, 6)
        try:
            self.STRUCT.pack_into(
                buf,
                offset,
                self.header,
                self.hw_version,
                self.fw_version,
                self.pod_code,
                self.reserved_41_42,
                self.target_distance,
                self.target_lon,
                self.target_lat,
                self.target_alt,
                self.zoom_cam1,
                self.zoom_cam2,
                self.reserved_63_68,
            )
        except (struct.error, TypeError, OverflowError):
            self._diagnose()
            raise

    def range_violations(self) -> list[str]:
        """The fields whose values lie outside the ranges the document gives (not enforced by decode).

        A bool is named too: plain encode packs it as 0 or 1, as struct does.
        """
        out = []
        for name, kind, _arg, _scale, _unit, ranges in self.FIELDS:
            value = getattr(self, name)
            if kind != "bytes" and isinstance(value, bool):
                out.append(f"gcu_sub.{name}: expected an integer, got bool")
            elif (
                kind in ("int", "enum")
                and ranges
                and not any(lo <= value <= hi for lo, hi in ranges)
            ):
                spans = " or ".join(f"[{lo}, {hi}]" for lo, hi in ranges)
                out.append(f"gcu_sub.{name}: {value} is outside the documented range {spans}")
        return out

    def _diagnose(self) -> None:
        """Name the field that made packing fail."""
        _check.integer(InvalidValue, "gcu_sub.header", self.header, 0, 255)
        _check.integer(InvalidValue, "gcu_sub.hw_version", self.hw_version, 0, 255)
        _check.integer(InvalidValue, "gcu_sub.fw_version", self.fw_version, 0, 255)
        _check.integer(InvalidValue, "gcu_sub.pod_code", self.pod_code, 0, 255)
        _check.integer(
            InvalidValue, "gcu_sub.target_distance", self.target_distance, -2147483648, 2147483647
        )
        _check.integer(InvalidValue, "gcu_sub.target_lon", self.target_lon, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.target_lat", self.target_lat, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.target_alt", self.target_alt, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.zoom_cam1", self.zoom_cam1, 0, 65535)
        _check.integer(InvalidValue, "gcu_sub.zoom_cam2", self.zoom_cam2, 0, 65535)

    @property
    def hw_version_value(self) -> float:
        """hw_version in units (raw / 10)."""
        return self.hw_version / 10

    @hw_version_value.setter
    def hw_version_value(self, value: float) -> None:
        self.hw_version = round(value * 10)

    @property
    def fw_version_value(self) -> float:
        """fw_version in units (raw / 10)."""
        return self.fw_version / 10

    @fw_version_value.setter
    def fw_version_value(self, value: float) -> None:
        self.fw_version = round(value * 10)

    @property
    def target_distance_m(self) -> float:
        """target_distance in m (raw / 10)."""
        return self.target_distance / 10

    @target_distance_m.setter
    def target_distance_m(self, value: float) -> None:
        self.target_distance = round(value * 10)

    @property
    def target_lon_deg(self) -> float:
        """target_lon in deg (raw / 10000000)."""
        return self.target_lon / 10000000

    @target_lon_deg.setter
    def target_lon_deg(self, value: float) -> None:
        self.target_lon = round(value * 10000000)

    @property
    def target_lat_deg(self) -> float:
        """target_lat in deg (raw / 10000000)."""
        return self.target_lat / 10000000

    @target_lat_deg.setter
    def target_lat_deg(self, value: float) -> None:
        self.target_lat = round(value * 10000000)

    @property
    def target_alt_m(self) -> float:
        """target_alt in m (raw / 1000)."""
        return self.target_alt / 1000

    @target_alt_m.setter
    def target_alt_m(self, value: float) -> None:
        self.target_alt = round(value * 1000)

    @property
    def zoom_cam1_x(self) -> float:
        """zoom_cam1 in x (raw / 10)."""
        return self.zoom_cam1 / 10

    @zoom_cam1_x.setter
    def zoom_cam1_x(self, value: float) -> None:
        self.zoom_cam1 = round(value * 10)

    @property
    def zoom_cam2_x(self) -> float:
        """zoom_cam2 in x (raw / 10)."""
        return self.zoom_cam2 / 10

    @zoom_cam2_x.setter
    def zoom_cam2_x(self, value: float) -> None:
        self.zoom_cam2 = round(value * 10)

    @property
    def target_distance_valid(self) -> bool:
        """False for the '-1 m or 0 m' invalid measurement (any raw value <= 0, see E-DISTANCE-INVALID-VALUE)."""
        return self.target_distance > 0
