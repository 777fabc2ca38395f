"""The four 32-byte frames of protocol V0.2: main and sub, from the host and from the GCU.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Fields hold the raw integers of the wire; properties named <field>_<unit>
give engineering units (and set the raw value, rounded). Bitfields are
immutable int subclasses with one property per bit field, reserved bits
included, so decoding loses nothing. Ranges the document gives for frame
fields are recorded in FIELDS but not enforced: only what a field's type can
hold is.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Any, ClassVar

from .. import _check
from .._enum import lookup
from ..errors import InvalidValue
from ..framing import Buffer
from .enums import PodCode, PodMode, SubRequest

_new = object.__new__
_int_new = int.__new__  # a bitfield value from a decoded integer, which fits its type
_POD_MODE = lookup(PodMode)
_SUB_REQUEST = lookup(SubRequest)
_POD_CODE = lookup(PodCode)
_HOST_MAIN = struct.Struct("<hhhBhhHhhhhhhB6s")
_HOST_SUB = struct.Struct("<BiiiBIhi8s")
_GCU_MAIN = struct.Struct("<BHhhhhhhhHhhh7s")
_GCU_SUB = struct.Struct("<BBBBHiiiiHHBHb2s")
# Bound once. CPython compiles `name.method(...)` on a name another module imports as an
# attribute load, which makes a bound method on every call; packet.py imports these instead.
_unpack_host_main = _HOST_MAIN.unpack_from
_pack_host_main = _HOST_MAIN.pack_into
_unpack_host_sub = _HOST_SUB.unpack_from
_pack_host_sub = _HOST_SUB.pack_into
_unpack_gcu_main = _GCU_MAIN.unpack_from
_pack_gcu_main = _GCU_MAIN.pack_into
_unpack_gcu_sub = _GCU_SUB.unpack_from
_pack_gcu_sub = _GCU_SUB.pack_into


class HostMainStatus(int):
    """host_main.status (byte 11): Status

    The raw u8, an int, with one property per bit field, reserved bits
    included. Immutable, like enum.IntFlag: replace() gives a copy with some
    bit fields changed.
    """

    __slots__ = ()
    BYTES: ClassVar[int] = 1
    # (name, lowest bit, width) of every bit field
    BITS: ClassVar[tuple[tuple[str, int, int], ...]] = (
        ("ins_valid", 0, 1),
        ("reserved_b1", 1, 1),
        ("control_valid", 2, 1),
        ("reserved_b3_7", 3, 5),
    )

    def __new__(
        cls,
        raw: int = 0,
        *,
        ins_valid: bool | None = None,
        reserved_b1: int | None = None,
        control_valid: bool | None = None,
        reserved_b3_7: int | None = None,
    ) -> HostMainStatus:
        value = _check.integer(InvalidValue, "host_main.status", raw, 0, 0xFF)
        if ins_valid is not None:
            bits = _check.bit(InvalidValue, "host_main.status.ins_valid", ins_valid, 0x01)
            value = (value & ~0x01) | bits
        if reserved_b1 is not None:
            bits = _check.bit(InvalidValue, "host_main.status.reserved_b1", reserved_b1, 0x01)
            value = (value & ~0x02) | bits << 1
        if control_valid is not None:
            bits = _check.bit(InvalidValue, "host_main.status.control_valid", control_valid, 0x01)
            value = (value & ~0x04) | bits << 2
        if reserved_b3_7 is not None:
            bits = _check.bit(InvalidValue, "host_main.status.reserved_b3_7", reserved_b3_7, 0x1F)
            value = (value & ~0xF8) | bits << 3
        return int.__new__(cls, value)

    def replace(
        self,
        *,
        ins_valid: bool | None = None,
        reserved_b1: int | None = None,
        control_valid: bool | None = None,
        reserved_b3_7: int | None = None,
    ) -> HostMainStatus:
        """A copy with the given bit fields changed."""
        return HostMainStatus(
            int(self),
            ins_valid=ins_valid,
            reserved_b1=reserved_b1,
            control_valid=control_valid,
            reserved_b3_7=reserved_b3_7,
        )

    @property
    def raw(self) -> int:
        """The u8 on the wire."""
        return int(self)

    def to_int(self) -> int:
        return int(self)

    def __repr__(self) -> str:
        bits = ", ".join(f"{name}={getattr(self, name)!r}" for name, _, _ in self.BITS)
        return f"HostMainStatus({bits})"

    @property
    def ins_valid(self) -> bool:
        """B0: 0 - carrier's INS invalid; 1 - carrier's INS valid"""
        return self & 0x01 != 0

    @property
    def reserved_b1(self) -> int:
        """B1: Reserved, 0"""
        return (self >> 1) & 0x01

    @property
    def control_valid(self) -> bool:
        """B2: 0 - control values invalid; 1 - control values valid"""
        return self & 0x04 != 0

    @property
    def reserved_b3_7(self) -> int:
        """B3~B7: Reserved, 0"""
        return (self >> 3) & 0x1F


# every value of the byte, built once: decoding looks them up, as it looks up enum members
_HOST_MAIN_STATUS_VALUES = tuple(map(HostMainStatus, range(256)))


@dataclass(slots=True)
class HostMain:
    """Main data frame from the host computer. Bytes 12-29 are very important:
    incorrect data cause errors in the pod's attitude calculation. Bytes 5-36."""

    roll_control: int = 0
    """Bytes 5-6, s16. Roll control value; its meaning depends on the pod operating
    mode (see control_values and each control mode command). Works only in modes
    that use it. See erratum E-ROLL-CONTROL-MODES."""
    pitch_control: int = 0
    """Bytes 7-8, s16. Pitch control value; meaning per operating mode."""
    yaw_control: int = 0
    """Bytes 9-10, s16. Yaw control value; meaning per operating mode."""
    status: HostMainStatus = HostMainStatus()
    """Byte 11, u8. Status See erratum E-AREA-TEMP-EXAMPLE-STATUS."""
    carrier_roll: int = 0
    """Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute roll
    angle of carrier, Euler angle, [-18000,18000). Carrier coordinate system per
    Appendix 3 (the document's Appendix 2 reference). See erratum
    E-ROLL-PITCH-RANGES."""
    carrier_pitch: int = 0
    """Bytes 14-15, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute pitch
    angle of carrier, Euler angle, [-9000,9000]. See erratum
    E-ROLL-PITCH-RANGES."""
    carrier_yaw: int = 0
    """Bytes 16-17, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle
    of carrier, Euler angle, [0,36000)."""
    carrier_accel_north: int = 0
    """Bytes 18-19, s16, resolution 0.01 m/s^2. Northward acceleration of carrier,
    northwards positive. The three accelerations are all 0 while the carrier
    flies straight at constant speed."""
    carrier_accel_east: int = 0
    """Bytes 20-21, s16, resolution 0.01 m/s^2. Eastward acceleration of carrier,
    eastwards positive."""
    carrier_accel_up: int = 0
    """Bytes 22-23, s16, resolution 0.01 m/s^2. Upward acceleration of carrier,
    upwards positive."""
    carrier_vel_north: int = 0
    """Bytes 24-25, s16, resolution 0.1 m/s. Northward velocity of carrier,
    northwards positive. See erratum E-CARRIER-VELOCITY-RESOLUTION."""
    carrier_vel_east: int = 0
    """Bytes 26-27, s16, resolution 0.1 m/s. Eastward velocity of carrier,
    eastwards positive. See erratum E-CARRIER-VELOCITY-RESOLUTION."""
    carrier_vel_up: int = 0
    """Bytes 28-29, s16, resolution 0.1 m/s. Upward velocity of carrier, upwards
    positive. See erratum E-CARRIER-VELOCITY-RESOLUTION."""
    sub_request: SubRequest = SubRequest.NONE
    """Byte 30, u8. Request code of sub frame: the header of the requested sub data
    frame from the GCU. See erratum E-SUB-REQUEST-ZERO."""
    reserved_31_36: bytes = bytes(6)
    """Bytes 31-36, bytes[6]. Reserved, 0x00"""

    STRUCT: ClassVar[struct.Struct] = _HOST_MAIN
    OFFSET: ClassVar[int] = 5
    # (name, kind, type or enum/bitfield class, scale, unit, documented ranges)
    FIELDS: ClassVar[
        tuple[tuple[str, str, Any, float | None, str, tuple[tuple[int, int], ...]], ...]
    ] = (
        ("roll_control", "int", "s16", None, "", ((-32768, 32767),)),
        ("pitch_control", "int", "s16", None, "", ((-32768, 32767),)),
        ("yaw_control", "int", "s16", None, "", ((-32768, 32767),)),
        ("status", "bits", HostMainStatus, None, "", ((0, 255),)),
        ("carrier_roll", "int", "s16", 0.01, "deg", ((-18000, 17999),)),
        ("carrier_pitch", "int", "s16", 0.01, "deg", ((-9000, 9000),)),
        ("carrier_yaw", "int", "u16", 0.01, "deg", ((0, 35999),)),
        ("carrier_accel_north", "int", "s16", 0.01, "m/s^2", ((-32768, 32767),)),
        ("carrier_accel_east", "int", "s16", 0.01, "m/s^2", ((-32768, 32767),)),
        ("carrier_accel_up", "int", "s16", 0.01, "m/s^2", ((-32768, 32767),)),
        ("carrier_vel_north", "int", "s16", 0.1, "m/s", ((-32768, 32767),)),
        ("carrier_vel_east", "int", "s16", 0.1, "m/s", ((-32768, 32767),)),
        ("carrier_vel_up", "int", "s16", 0.1, "m/s", ((-32768, 32767),)),
        ("sub_request", "enum", SubRequest, None, "", ((0, 255),)),
        ("reserved_31_36", "bytes", 6, None, "", ()),
    )

    @classmethod
    def unpack_from(cls, data: Buffer, offset: int = 5) -> HostMain:
        frame = _new(cls)
        (
            frame.roll_control,
            frame.pitch_control,
            frame.yaw_control,
            status_raw,
            frame.carrier_roll,
            frame.carrier_pitch,
            frame.carrier_yaw,
            frame.carrier_accel_north,
            frame.carrier_accel_east,
            frame.carrier_accel_up,
            frame.carrier_vel_north,
            frame.carrier_vel_east,
            frame.carrier_vel_up,
            sub_request_raw,
            frame.reserved_31_36,
        ) = _unpack_host_main(data, offset)
        frame.status = _HOST_MAIN_STATUS_VALUES[status_raw]
        frame.sub_request = _SUB_REQUEST[sub_request_raw]
        return frame

    def pack_into(self, buf: bytearray, offset: int = 5) -> None:
        value = self.reserved_31_36
        if value.__class__ is not bytes or len(value) != 6:  # the common case without a call
            _check.raw_bytes(InvalidValue, "host_main.reserved_31_36", value, 6)
        try:
            self.STRUCT.pack_into(
                buf,
                offset,
                self.roll_control,
                self.pitch_control,
                self.yaw_control,
                self.status,
                self.carrier_roll,
                self.carrier_pitch,
                self.carrier_yaw,
                self.carrier_accel_north,
                self.carrier_accel_east,
                self.carrier_accel_up,
                self.carrier_vel_north,
                self.carrier_vel_east,
                self.carrier_vel_up,
                self.sub_request,
                self.reserved_31_36,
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
                out.append(f"host_main.{name}: expected an integer, got bool")
            elif (
                kind in ("int", "enum")
                and ranges
                and not any(lo <= value <= hi for lo, hi in ranges)
            ):
                spans = " or ".join(f"[{lo}, {hi}]" for lo, hi in ranges)
                out.append(f"host_main.{name}: {value} is outside the documented range {spans}")
        return out

    def _diagnose(self) -> None:
        """Name the field that made packing fail."""
        _check.integer(InvalidValue, "host_main.roll_control", self.roll_control, -32768, 32767)
        _check.integer(InvalidValue, "host_main.pitch_control", self.pitch_control, -32768, 32767)
        _check.integer(InvalidValue, "host_main.yaw_control", self.yaw_control, -32768, 32767)
        _check.integer(InvalidValue, "host_main.status", self.status, 0, 255)
        _check.integer(InvalidValue, "host_main.carrier_roll", self.carrier_roll, -32768, 32767)
        _check.integer(InvalidValue, "host_main.carrier_pitch", self.carrier_pitch, -32768, 32767)
        _check.integer(InvalidValue, "host_main.carrier_yaw", self.carrier_yaw, 0, 65535)
        _check.integer(
            InvalidValue, "host_main.carrier_accel_north", self.carrier_accel_north, -32768, 32767
        )
        _check.integer(
            InvalidValue, "host_main.carrier_accel_east", self.carrier_accel_east, -32768, 32767
        )
        _check.integer(
            InvalidValue, "host_main.carrier_accel_up", self.carrier_accel_up, -32768, 32767
        )
        _check.integer(
            InvalidValue, "host_main.carrier_vel_north", self.carrier_vel_north, -32768, 32767
        )
        _check.integer(
            InvalidValue, "host_main.carrier_vel_east", self.carrier_vel_east, -32768, 32767
        )
        _check.integer(InvalidValue, "host_main.carrier_vel_up", self.carrier_vel_up, -32768, 32767)
        _check.integer(InvalidValue, "host_main.sub_request", self.sub_request, 0, 255)

    @property
    def carrier_roll_deg(self) -> float:
        """carrier_roll in deg (raw / 100)."""
        return self.carrier_roll / 100

    @carrier_roll_deg.setter
    def carrier_roll_deg(self, value: float) -> None:
        self.carrier_roll = round(value * 100)

    @property
    def carrier_pitch_deg(self) -> float:
        """carrier_pitch in deg (raw / 100)."""
        return self.carrier_pitch / 100

    @carrier_pitch_deg.setter
    def carrier_pitch_deg(self, value: float) -> None:
        self.carrier_pitch = round(value * 100)

    @property
    def carrier_yaw_deg(self) -> float:
        """carrier_yaw in deg (raw / 100)."""
        return self.carrier_yaw / 100

    @carrier_yaw_deg.setter
    def carrier_yaw_deg(self, value: float) -> None:
        self.carrier_yaw = round(value * 100)

    @property
    def carrier_accel_north_mps2(self) -> float:
        """carrier_accel_north in m/s^2 (raw / 100)."""
        return self.carrier_accel_north / 100

    @carrier_accel_north_mps2.setter
    def carrier_accel_north_mps2(self, value: float) -> None:
        self.carrier_accel_north = round(value * 100)

    @property
    def carrier_accel_east_mps2(self) -> float:
        """carrier_accel_east in m/s^2 (raw / 100)."""
        return self.carrier_accel_east / 100

    @carrier_accel_east_mps2.setter
    def carrier_accel_east_mps2(self, value: float) -> None:
        self.carrier_accel_east = round(value * 100)

    @property
    def carrier_accel_up_mps2(self) -> float:
        """carrier_accel_up in m/s^2 (raw / 100)."""
        return self.carrier_accel_up / 100

    @carrier_accel_up_mps2.setter
    def carrier_accel_up_mps2(self, value: float) -> None:
        self.carrier_accel_up = round(value * 100)

    @property
    def carrier_vel_north_mps(self) -> float:
        """carrier_vel_north in m/s (raw / 10)."""
        return self.carrier_vel_north / 10

    @carrier_vel_north_mps.setter
    def carrier_vel_north_mps(self, value: float) -> None:
        self.carrier_vel_north = round(value * 10)

    @property
    def carrier_vel_east_mps(self) -> float:
        """carrier_vel_east in m/s (raw / 10)."""
        return self.carrier_vel_east / 10

    @carrier_vel_east_mps.setter
    def carrier_vel_east_mps(self, value: float) -> None:
        self.carrier_vel_east = round(value * 10)

    @property
    def carrier_vel_up_mps(self) -> float:
        """carrier_vel_up in m/s (raw / 10)."""
        return self.carrier_vel_up / 10

    @carrier_vel_up_mps.setter
    def carrier_vel_up_mps(self, value: float) -> None:
        self.carrier_vel_up = round(value * 10)


@dataclass(slots=True)
class HostSub:
    """Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there is
    no sub-frame data. Bytes 37-68."""

    header: int = 0
    """Byte 37, u8. Sub-frame header, 0x01 See erratum
    E-THERMOMETRY-EXAMPLE-SUBFRAME."""
    carrier_lon: int = 0
    """Bytes 38-41, s32, resolution 1e-07 deg, range [-1800000000, 1800000000].
    Longitude of carrier."""
    carrier_lat: int = 0
    """Bytes 42-45, s32, resolution 1e-07 deg, range [-900000000, 900000000].
    Latitude of carrier."""
    carrier_alt: int = 0
    """Bytes 46-49, s32, resolution 0.001 m. Altitude of carrier, resolution 1 mm."""
    satellites: int = 0
    """Byte 50, u8. Available satellites."""
    gnss_time_ms: int = 0
    """Bytes 51-54, u32, resolution 0.001 s, range [0, 604799999]. GNSS time of
    week in milliseconds (the table says 'GNSS microsecond'). See erratum
    E-GNSS-TIME-UNIT."""
    gnss_week: int = 0
    """Bytes 55-56, s16. GNSS week."""
    relative_height: int = 0
    """Bytes 57-60, s32, resolution 0.001 m. Relative height, resolution 1 mm. May
    be 0 if unneeded."""
    reserved_61_68: bytes = bytes(8)
    """Bytes 61-68, bytes[8]. Reserved, 0x00"""

    STRUCT: ClassVar[struct.Struct] = _HOST_SUB
    OFFSET: ClassVar[int] = 37
    # (name, kind, type or enum/bitfield class, scale, unit, documented ranges)
    FIELDS: ClassVar[
        tuple[tuple[str, str, Any, float | None, str, tuple[tuple[int, int], ...]], ...]
    ] = (
        ("header", "int", "u8", None, "", ((0, 255),)),
        ("carrier_lon", "int", "s32", 1e-07, "deg", ((-1800000000, 1800000000),)),
        ("carrier_lat", "int", "s32", 1e-07, "deg", ((-900000000, 900000000),)),
        ("carrier_alt", "int", "s32", 0.001, "m", ((-2147483648, 2147483647),)),
        ("satellites", "int", "u8", None, "", ((0, 255),)),
        ("gnss_time_ms", "int", "u32", 0.001, "s", ((0, 604799999),)),
        ("gnss_week", "int", "s16", None, "", ((-32768, 32767),)),
        ("relative_height", "int", "s32", 0.001, "m", ((-2147483648, 2147483647),)),
        ("reserved_61_68", "bytes", 8, None, "", ()),
    )

    @classmethod
    def unpack_from(cls, data: Buffer, offset: int = 37) -> HostSub:
        frame = _new(cls)
        (
            frame.header,
            frame.carrier_lon,
            frame.carrier_lat,
            frame.carrier_alt,
            frame.satellites,
            frame.gnss_time_ms,
            frame.gnss_week,
            frame.relative_height,
            frame.reserved_61_68,
        ) = _unpack_host_sub(data, offset)
        return frame

    def pack_into(self, buf: bytearray, offset: int = 37) -> None:
        value = self.reserved_61_68
        if value.__class__ is not bytes or len(value) != 8:  # the common case without a call
            _check.raw_bytes(InvalidValue, "host_sub.reserved_61_68", value, 8)
        try:
            self.STRUCT.pack_into(
                buf,
                offset,
                self.header,
                self.carrier_lon,
                self.carrier_lat,
                self.carrier_alt,
                self.satellites,
                self.gnss_time_ms,
                self.gnss_week,
                self.relative_height,
                self.reserved_61_68,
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
                out.append(f"host_sub.{name}: expected an integer, got bool")
            elif (
                kind in ("int", "enum")
                and ranges
                and not any(lo <= value <= hi for lo, hi in ranges)
            ):
                spans = " or ".join(f"[{lo}, {hi}]" for lo, hi in ranges)
                out.append(f"host_sub.{name}: {value} is outside the documented range {spans}")
        return out

    def _diagnose(self) -> None:
        """Name the field that made packing fail."""
        _check.integer(InvalidValue, "host_sub.header", self.header, 0, 255)
        _check.integer(
            InvalidValue, "host_sub.carrier_lon", self.carrier_lon, -2147483648, 2147483647
        )
        _check.integer(
            InvalidValue, "host_sub.carrier_lat", self.carrier_lat, -2147483648, 2147483647
        )
        _check.integer(
            InvalidValue, "host_sub.carrier_alt", self.carrier_alt, -2147483648, 2147483647
        )
        _check.integer(InvalidValue, "host_sub.satellites", self.satellites, 0, 255)
        _check.integer(InvalidValue, "host_sub.gnss_time_ms", self.gnss_time_ms, 0, 4294967295)
        _check.integer(InvalidValue, "host_sub.gnss_week", self.gnss_week, -32768, 32767)
        _check.integer(
            InvalidValue, "host_sub.relative_height", self.relative_height, -2147483648, 2147483647
        )

    @property
    def carrier_lon_deg(self) -> float:
        """carrier_lon in deg (raw / 10000000)."""
        return self.carrier_lon / 10000000

    @carrier_lon_deg.setter
    def carrier_lon_deg(self, value: float) -> None:
        self.carrier_lon = round(value * 10000000)

    @property
    def carrier_lat_deg(self) -> float:
        """carrier_lat in deg (raw / 10000000)."""
        return self.carrier_lat / 10000000

    @carrier_lat_deg.setter
    def carrier_lat_deg(self, value: float) -> None:
        self.carrier_lat = round(value * 10000000)

    @property
    def carrier_alt_m(self) -> float:
        """carrier_alt in m (raw / 1000)."""
        return self.carrier_alt / 1000

    @carrier_alt_m.setter
    def carrier_alt_m(self, value: float) -> None:
        self.carrier_alt = round(value * 1000)

    @property
    def gnss_time_ms_s(self) -> float:
        """gnss_time_ms in s (raw / 1000)."""
        return self.gnss_time_ms / 1000

    @gnss_time_ms_s.setter
    def gnss_time_ms_s(self, value: float) -> None:
        self.gnss_time_ms = round(value * 1000)

    @property
    def relative_height_m(self) -> float:
        """relative_height in m (raw / 1000)."""
        return self.relative_height / 1000

    @relative_height_m.setter
    def relative_height_m(self, value: float) -> None:
        self.relative_height = round(value * 1000)


class GcuMainPodStatus(int):
    """gcu_main.pod_status (bytes 6-7): Pod status (named camera status before V2.0.5).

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
    ) -> GcuMainPodStatus:
        value = _check.integer(InvalidValue, "gcu_main.pod_status", raw, 0, 0xFFFF)
        if tracking_success is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.pod_status.tracking_success", tracking_success, 0x01
            )
            value = (value & ~0x01) | bits
        if reserved_b1_6 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.pod_status.reserved_b1_6", reserved_b1_6, 0x3F
            )
            value = (value & ~0x7E) | bits << 1
        if range_valid is not None:
            bits = _check.bit(InvalidValue, "gcu_main.pod_status.range_valid", range_valid, 0x01)
            value = (value & ~0x80) | bits << 7
        if ranging_on is not None:
            bits = _check.bit(InvalidValue, "gcu_main.pod_status.ranging_on", ranging_on, 0x01)
            value = (value & ~0x100) | bits << 8
        if night_vision_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.pod_status.night_vision_on", night_vision_on, 0x01
            )
            value = (value & ~0x200) | bits << 9
        if lighting_on is not None:
            bits = _check.bit(InvalidValue, "gcu_main.pod_status.lighting_on", lighting_on, 0x01)
            value = (value & ~0x400) | bits << 10
        if reserved_b11 is not None:
            bits = _check.bit(InvalidValue, "gcu_main.pod_status.reserved_b11", reserved_b11, 0x01)
            value = (value & ~0x800) | bits << 11
        if upward_power_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.pod_status.upward_power_on", upward_power_on, 0x01
            )
            value = (value & ~0x1000) | bits << 12
        if reserved_b13_15 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_main.pod_status.reserved_b13_15", reserved_b13_15, 0x07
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
    ) -> GcuMainPodStatus:
        """A copy with the given bit fields changed."""
        return GcuMainPodStatus(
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
        return f"GcuMainPodStatus({bits})"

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
    pod_status: GcuMainPodStatus = GcuMainPodStatus()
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
        ("pod_status", "bits", GcuMainPodStatus, None, "", ((0, 65535),)),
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
            pod_status_raw,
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
        frame.pod_status = _int_new(GcuMainPodStatus, pod_status_raw)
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
                self.pod_status,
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
        _check.integer(InvalidValue, "gcu_main.pod_status", self.pod_status, 0, 65535)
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


class GcuSubErrorCode(int):
    """gcu_sub.error_code (bytes 41-42): Error code (since V2.0.5).

    The raw u16, an int, with one property per bit field, reserved bits
    included. Immutable, like enum.IntFlag: replace() gives a copy with some
    bit fields changed.
    """

    __slots__ = ()
    BYTES: ClassVar[int] = 2
    # (name, lowest bit, width) of every bit field
    BITS: ClassVar[tuple[tuple[str, int, int], ...]] = (
        ("reserved_b0_6", 0, 7),
        ("pod_hw_error", 7, 1),
        ("reserved_b8_12", 8, 5),
        ("mavlink_freq_anomaly", 13, 1),
        ("gnss_unpositioned", 14, 1),
        ("gcu_hw_error", 15, 1),
    )

    def __new__(
        cls,
        raw: int = 0,
        *,
        reserved_b0_6: int | None = None,
        pod_hw_error: bool | None = None,
        reserved_b8_12: int | None = None,
        mavlink_freq_anomaly: bool | None = None,
        gnss_unpositioned: bool | None = None,
        gcu_hw_error: bool | None = None,
    ) -> GcuSubErrorCode:
        value = _check.integer(InvalidValue, "gcu_sub.error_code", raw, 0, 0xFFFF)
        if reserved_b0_6 is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.error_code.reserved_b0_6", reserved_b0_6, 0x7F)
            value = (value & ~0x7F) | bits
        if pod_hw_error is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.error_code.pod_hw_error", pod_hw_error, 0x01)
            value = (value & ~0x80) | bits << 7
        if reserved_b8_12 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.error_code.reserved_b8_12", reserved_b8_12, 0x1F
            )
            value = (value & ~0x1F00) | bits << 8
        if mavlink_freq_anomaly is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.error_code.mavlink_freq_anomaly", mavlink_freq_anomaly, 0x01
            )
            value = (value & ~0x2000) | bits << 13
        if gnss_unpositioned is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.error_code.gnss_unpositioned", gnss_unpositioned, 0x01
            )
            value = (value & ~0x4000) | bits << 14
        if gcu_hw_error is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.error_code.gcu_hw_error", gcu_hw_error, 0x01)
            value = (value & ~0x8000) | bits << 15
        return int.__new__(cls, value)

    def replace(
        self,
        *,
        reserved_b0_6: int | None = None,
        pod_hw_error: bool | None = None,
        reserved_b8_12: int | None = None,
        mavlink_freq_anomaly: bool | None = None,
        gnss_unpositioned: bool | None = None,
        gcu_hw_error: bool | None = None,
    ) -> GcuSubErrorCode:
        """A copy with the given bit fields changed."""
        return GcuSubErrorCode(
            int(self),
            reserved_b0_6=reserved_b0_6,
            pod_hw_error=pod_hw_error,
            reserved_b8_12=reserved_b8_12,
            mavlink_freq_anomaly=mavlink_freq_anomaly,
            gnss_unpositioned=gnss_unpositioned,
            gcu_hw_error=gcu_hw_error,
        )

    @property
    def raw(self) -> int:
        """The u16 on the wire."""
        return int(self)

    def to_int(self) -> int:
        return int(self)

    def __repr__(self) -> str:
        bits = ", ".join(f"{name}={getattr(self, name)!r}" for name, _, _ in self.BITS)
        return f"GcuSubErrorCode({bits})"

    @property
    def reserved_b0_6(self) -> int:
        """B0~B6: Reserved"""
        return self & 0x7F

    @property
    def pod_hw_error(self) -> bool:
        """B7: Pod hardware error"""
        return self & 0x80 != 0

    @property
    def reserved_b8_12(self) -> int:
        """B8~B12: Reserved"""
        return (self >> 8) & 0x1F

    @property
    def mavlink_freq_anomaly(self) -> bool:
        """B13: MAVLink communication frequency anomaly"""
        return self & 0x2000 != 0

    @property
    def gnss_unpositioned(self) -> bool:
        """B14: GNSS unpositioned"""
        return self & 0x4000 != 0

    @property
    def gcu_hw_error(self) -> bool:
        """B15: GCU hardware error"""
        return self & 0x8000 != 0


class GcuSubThermalStatus(int):
    """gcu_sub.thermal_status (byte 63): Thermal camera status (since V2.0.5).

    The raw u8, an int, with one property per bit field, reserved bits
    included. Immutable, like enum.IntFlag: replace() gives a copy with some
    bit fields changed.
    """

    __slots__ = ()
    BYTES: ClassVar[int] = 1
    # (name, lowest bit, width) of every bit field
    BITS: ClassVar[tuple[tuple[str, int, int], ...]] = (
        ("low_temp_alert", 0, 1),
        ("high_temp_alert", 1, 1),
        ("reserved_b2", 2, 1),
        ("spot_temp_on", 3, 1),
        ("isotherm_on", 4, 1),
        ("temp_alert_on", 5, 1),
        ("area_temp_on", 6, 1),
        ("temp_measure_available", 7, 1),
    )

    def __new__(
        cls,
        raw: int = 0,
        *,
        low_temp_alert: bool | None = None,
        high_temp_alert: bool | None = None,
        reserved_b2: int | None = None,
        spot_temp_on: bool | None = None,
        isotherm_on: bool | None = None,
        temp_alert_on: bool | None = None,
        area_temp_on: bool | None = None,
        temp_measure_available: bool | None = None,
    ) -> GcuSubThermalStatus:
        value = _check.integer(InvalidValue, "gcu_sub.thermal_status", raw, 0, 0xFF)
        if low_temp_alert is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.thermal_status.low_temp_alert", low_temp_alert, 0x01
            )
            value = (value & ~0x01) | bits
        if high_temp_alert is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.thermal_status.high_temp_alert", high_temp_alert, 0x01
            )
            value = (value & ~0x02) | bits << 1
        if reserved_b2 is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.thermal_status.reserved_b2", reserved_b2, 0x01)
            value = (value & ~0x04) | bits << 2
        if spot_temp_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.thermal_status.spot_temp_on", spot_temp_on, 0x01
            )
            value = (value & ~0x08) | bits << 3
        if isotherm_on is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.thermal_status.isotherm_on", isotherm_on, 0x01)
            value = (value & ~0x10) | bits << 4
        if temp_alert_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.thermal_status.temp_alert_on", temp_alert_on, 0x01
            )
            value = (value & ~0x20) | bits << 5
        if area_temp_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.thermal_status.area_temp_on", area_temp_on, 0x01
            )
            value = (value & ~0x40) | bits << 6
        if temp_measure_available is not None:
            bits = _check.bit(
                InvalidValue,
                "gcu_sub.thermal_status.temp_measure_available",
                temp_measure_available,
                0x01,
            )
            value = (value & ~0x80) | bits << 7
        return int.__new__(cls, value)

    def replace(
        self,
        *,
        low_temp_alert: bool | None = None,
        high_temp_alert: bool | None = None,
        reserved_b2: int | None = None,
        spot_temp_on: bool | None = None,
        isotherm_on: bool | None = None,
        temp_alert_on: bool | None = None,
        area_temp_on: bool | None = None,
        temp_measure_available: bool | None = None,
    ) -> GcuSubThermalStatus:
        """A copy with the given bit fields changed."""
        return GcuSubThermalStatus(
            int(self),
            low_temp_alert=low_temp_alert,
            high_temp_alert=high_temp_alert,
            reserved_b2=reserved_b2,
            spot_temp_on=spot_temp_on,
            isotherm_on=isotherm_on,
            temp_alert_on=temp_alert_on,
            area_temp_on=area_temp_on,
            temp_measure_available=temp_measure_available,
        )

    @property
    def raw(self) -> int:
        """The u8 on the wire."""
        return int(self)

    def to_int(self) -> int:
        return int(self)

    def __repr__(self) -> str:
        bits = ", ".join(f"{name}={getattr(self, name)!r}" for name, _, _ in self.BITS)
        return f"GcuSubThermalStatus({bits})"

    @property
    def low_temp_alert(self) -> bool:
        """B0: Low temperature alert"""
        return self & 0x01 != 0

    @property
    def high_temp_alert(self) -> bool:
        """B1: High temperature alert"""
        return self & 0x02 != 0

    @property
    def reserved_b2(self) -> int:
        """B2: Reserved"""
        return (self >> 2) & 0x01

    @property
    def spot_temp_on(self) -> bool:
        """B3: 0 - spot temperature measurement off; 1 - on"""
        return self & 0x08 != 0

    @property
    def isotherm_on(self) -> bool:
        """B4: 0 - isotherm off; 1 - on"""
        return self & 0x10 != 0

    @property
    def temp_alert_on(self) -> bool:
        """B5: 0 - temperature alert off; 1 - on"""
        return self & 0x20 != 0

    @property
    def area_temp_on(self) -> bool:
        """B6: 0 - area temperature measurement off; 1 - on"""
        return self & 0x40 != 0

    @property
    def temp_measure_available(self) -> bool:
        """B7: 0 - temperature measurement unavailable; 1 - available"""
        return self & 0x80 != 0


# every value of the byte, built once: decoding looks them up, as it looks up enum members
_GCU_SUB_THERMAL_STATUS_VALUES = tuple(map(GcuSubThermalStatus, range(256)))


class GcuSubCameraStatus(int):
    """gcu_sub.camera_status (bytes 64-65): Camera status (since V2.0.5).

    The raw u16, an int, with one property per bit field, reserved bits
    included. Immutable, like enum.IntFlag: replace() gives a copy with some
    bit fields changed.
    """

    __slots__ = ()
    BYTES: ClassVar[int] = 2
    # (name, lowest bit, width) of every bit field
    BITS: ClassVar[tuple[tuple[str, int, int], ...]] = (
        ("pip_mode", 0, 3),
        ("reserved_b3", 3, 1),
        ("recording", 4, 1),
        ("reserved_b5_10", 5, 6),
        ("image_reverse_off", 11, 1),
        ("osd_target_coord", 12, 1),
        ("osd_on", 13, 1),
        ("digital_zoom_on", 14, 1),
        ("detection_on", 15, 1),
    )

    def __new__(
        cls,
        raw: int = 0,
        *,
        pip_mode: int | None = None,
        reserved_b3: int | None = None,
        recording: bool | None = None,
        reserved_b5_10: int | None = None,
        image_reverse_off: bool | None = None,
        osd_target_coord: bool | None = None,
        osd_on: bool | None = None,
        digital_zoom_on: bool | None = None,
        detection_on: bool | None = None,
    ) -> GcuSubCameraStatus:
        value = _check.integer(InvalidValue, "gcu_sub.camera_status", raw, 0, 0xFFFF)
        if pip_mode is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.camera_status.pip_mode", pip_mode, 0x07)
            value = (value & ~0x07) | bits
        if reserved_b3 is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.camera_status.reserved_b3", reserved_b3, 0x01)
            value = (value & ~0x08) | bits << 3
        if recording is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.camera_status.recording", recording, 0x01)
            value = (value & ~0x10) | bits << 4
        if reserved_b5_10 is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.camera_status.reserved_b5_10", reserved_b5_10, 0x3F
            )
            value = (value & ~0x7E0) | bits << 5
        if image_reverse_off is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.camera_status.image_reverse_off", image_reverse_off, 0x01
            )
            value = (value & ~0x800) | bits << 11
        if osd_target_coord is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.camera_status.osd_target_coord", osd_target_coord, 0x01
            )
            value = (value & ~0x1000) | bits << 12
        if osd_on is not None:
            bits = _check.bit(InvalidValue, "gcu_sub.camera_status.osd_on", osd_on, 0x01)
            value = (value & ~0x2000) | bits << 13
        if digital_zoom_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.camera_status.digital_zoom_on", digital_zoom_on, 0x01
            )
            value = (value & ~0x4000) | bits << 14
        if detection_on is not None:
            bits = _check.bit(
                InvalidValue, "gcu_sub.camera_status.detection_on", detection_on, 0x01
            )
            value = (value & ~0x8000) | bits << 15
        return int.__new__(cls, value)

    def replace(
        self,
        *,
        pip_mode: int | None = None,
        reserved_b3: int | None = None,
        recording: bool | None = None,
        reserved_b5_10: int | None = None,
        image_reverse_off: bool | None = None,
        osd_target_coord: bool | None = None,
        osd_on: bool | None = None,
        digital_zoom_on: bool | None = None,
        detection_on: bool | None = None,
    ) -> GcuSubCameraStatus:
        """A copy with the given bit fields changed."""
        return GcuSubCameraStatus(
            int(self),
            pip_mode=pip_mode,
            reserved_b3=reserved_b3,
            recording=recording,
            reserved_b5_10=reserved_b5_10,
            image_reverse_off=image_reverse_off,
            osd_target_coord=osd_target_coord,
            osd_on=osd_on,
            digital_zoom_on=digital_zoom_on,
            detection_on=detection_on,
        )

    @property
    def raw(self) -> int:
        """The u16 on the wire."""
        return int(self)

    def to_int(self) -> int:
        return int(self)

    def __repr__(self) -> str:
        bits = ", ".join(f"{name}={getattr(self, name)!r}" for name, _, _ in self.BITS)
        return f"GcuSubCameraStatus({bits})"

    @property
    def pip_mode(self) -> int:
        """B0~B2: Pic-in-pic mode (unsigned)"""
        return self & 0x07

    @property
    def reserved_b3(self) -> int:
        """B3: Reserved"""
        return (self >> 3) & 0x01

    @property
    def recording(self) -> bool:
        """B4: 0 - not recording; 1 - recording"""
        return self & 0x10 != 0

    @property
    def reserved_b5_10(self) -> int:
        """B5~B10: Reserved"""
        return (self >> 5) & 0x3F

    @property
    def image_reverse_off(self) -> bool:
        """B11: 0 - image auto reverse on; 1 - image auto reverse off (inverted, as the
        0x07 parameter)"""
        return self & 0x800 != 0

    @property
    def osd_target_coord(self) -> bool:
        """B12: 0 - OSD displays the carrier's coordinate; 1 - the target's"""
        return self & 0x1000 != 0

    @property
    def osd_on(self) -> bool:
        """B13: 0 - OSD off; 1 - OSD on"""
        return self & 0x2000 != 0

    @property
    def digital_zoom_on(self) -> bool:
        """B14: 0 - digital zoom off; 1 - on"""
        return self & 0x4000 != 0

    @property
    def detection_on(self) -> bool:
        """B15: 0 - target detection off; 1 - on"""
        return self & 0x8000 != 0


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
    error_code: GcuSubErrorCode = GcuSubErrorCode()
    """Bytes 41-42, u16. Error code (since V2.0.5)."""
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
    thermal_status: GcuSubThermalStatus = GcuSubThermalStatus()
    """Byte 63, u8. Thermal camera status (since V2.0.5)."""
    camera_status: GcuSubCameraStatus = GcuSubCameraStatus()
    """Bytes 64-65, u16. Camera status (since V2.0.5)."""
    time_zone: int = 0
    """Byte 66, s8. Time zone, hours from UTC (since V2.0.5)."""
    reserved_67_68: bytes = bytes(2)
    """Bytes 67-68, bytes[2]. Reserved"""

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
        ("error_code", "bits", GcuSubErrorCode, None, "", ((0, 65535),)),
        ("target_distance", "int", "s32", 0.1, "m", ((-2147483648, 2147483647),)),
        ("target_lon", "int", "s32", 1e-07, "deg", ((-1800000000, 1800000000),)),
        ("target_lat", "int", "s32", 1e-07, "deg", ((-900000000, 900000000),)),
        ("target_alt", "int", "s32", 0.001, "m", ((-2147483648, 2147483647),)),
        ("zoom_cam1", "int", "u16", 0.1, "x", ((0, 65535),)),
        ("zoom_cam2", "int", "u16", 0.1, "x", ((0, 65535),)),
        ("thermal_status", "bits", GcuSubThermalStatus, None, "", ((0, 255),)),
        ("camera_status", "bits", GcuSubCameraStatus, None, "", ((0, 65535),)),
        ("time_zone", "int", "s8", None, "h", ((-128, 127),)),
        ("reserved_67_68", "bytes", 2, None, "", ()),
    )

    @classmethod
    def unpack_from(cls, data: Buffer, offset: int = 37) -> GcuSub:
        frame = _new(cls)
        (
            frame.header,
            frame.hw_version,
            frame.fw_version,
            pod_code_raw,
            error_code_raw,
            frame.target_distance,
            frame.target_lon,
            frame.target_lat,
            frame.target_alt,
            frame.zoom_cam1,
            frame.zoom_cam2,
            thermal_status_raw,
            camera_status_raw,
            frame.time_zone,
            frame.reserved_67_68,
        ) = _unpack_gcu_sub(data, offset)
        frame.pod_code = _POD_CODE[pod_code_raw]
        frame.error_code = _int_new(GcuSubErrorCode, error_code_raw)
        frame.thermal_status = _GCU_SUB_THERMAL_STATUS_VALUES[thermal_status_raw]
        frame.camera_status = _int_new(GcuSubCameraStatus, camera_status_raw)
        return frame

    def pack_into(self, buf: bytearray, offset: int = 37) -> None:
        value = self.reserved_67_68
        if value.__class__ is not bytes or len(value) != 2:  # the common case without a call
            _check.raw_bytes(InvalidValue, "gcu_sub.reserved_67_68", value, 2)
        try:
            self.STRUCT.pack_into(
                buf,
                offset,
                self.header,
                self.hw_version,
                self.fw_version,
                self.pod_code,
                self.error_code,
                self.target_distance,
                self.target_lon,
                self.target_lat,
                self.target_alt,
                self.zoom_cam1,
                self.zoom_cam2,
                self.thermal_status,
                self.camera_status,
                self.time_zone,
                self.reserved_67_68,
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
        _check.integer(InvalidValue, "gcu_sub.error_code", self.error_code, 0, 65535)
        _check.integer(
            InvalidValue, "gcu_sub.target_distance", self.target_distance, -2147483648, 2147483647
        )
        _check.integer(InvalidValue, "gcu_sub.target_lon", self.target_lon, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.target_lat", self.target_lat, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.target_alt", self.target_alt, -2147483648, 2147483647)
        _check.integer(InvalidValue, "gcu_sub.zoom_cam1", self.zoom_cam1, 0, 65535)
        _check.integer(InvalidValue, "gcu_sub.zoom_cam2", self.zoom_cam2, 0, 65535)
        _check.integer(InvalidValue, "gcu_sub.thermal_status", self.thermal_status, 0, 255)
        _check.integer(InvalidValue, "gcu_sub.camera_status", self.camera_status, 0, 65535)
        _check.integer(InvalidValue, "gcu_sub.time_zone", self.time_zone, -128, 127)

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
