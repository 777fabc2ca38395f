"""What a Python user would write instead of xfgcu, for the benchmark.

Two decoders/encoders of the same packets (protocol V0.2), each checking the
CRC and producing every field the generated codec produces (frame fields,
every bit of the bitfields, command parameters or execution state):

- `construct`: the packet described declaratively with the construct library.
- `handwritten`: struct.unpack_from with precompiled formats and shifts.

bench/python_bench.py checks both against the conformance vectors before it
times anything.
"""

from __future__ import annotations

import binascii
from typing import Any

import construct as c
from python_handwritten import handwritten_decode, handwritten_encode

__all__ = ["construct_decode", "construct_encode", "handwritten_decode", "handwritten_encode"]

# ---- construct --------------------------------------------------------------

HostStatus = c.BitStruct(
    "reserved_b3_7" / c.BitsInteger(5), "control_valid" / c.Flag, "reserved_b1" / c.BitsInteger(1), "ins_valid" / c.Flag
)


def _bits16(*fields: Any) -> Any:
    """A little-endian u16 bitfield, fields given from B15 down to B0."""
    return c.ByteSwapped(c.BitStruct(*fields))


PodStatus = _bits16(
    "reserved_b13_15" / c.BitsInteger(3),
    "upward_power_on" / c.Flag,
    "reserved_b11" / c.BitsInteger(1),
    "lighting_on" / c.Flag,
    "night_vision_on" / c.Flag,
    "ranging_on" / c.Flag,
    "range_valid" / c.Flag,
    "reserved_b1_6" / c.BitsInteger(6),
    "tracking_success" / c.Flag,
)
ErrorCode = _bits16(
    "gcu_hw_error" / c.Flag,
    "gnss_unpositioned" / c.Flag,
    "mavlink_freq_anomaly" / c.Flag,
    "reserved_b8_12" / c.BitsInteger(5),
    "pod_hw_error" / c.Flag,
    "reserved_b0_6" / c.BitsInteger(7),
)
ThermalStatus = c.BitStruct(
    "temp_measure_available" / c.Flag,
    "area_temp_on" / c.Flag,
    "temp_alert_on" / c.Flag,
    "isotherm_on" / c.Flag,
    "spot_temp_on" / c.Flag,
    "reserved_b2" / c.BitsInteger(1),
    "high_temp_alert" / c.Flag,
    "low_temp_alert" / c.Flag,
)
CameraStatus = _bits16(
    "detection_on" / c.Flag,
    "digital_zoom_on" / c.Flag,
    "osd_on" / c.Flag,
    "osd_target_coord" / c.Flag,
    "image_reverse_off" / c.Flag,
    "reserved_b5_10" / c.BitsInteger(6),
    "recording" / c.Flag,
    "reserved_b3" / c.BitsInteger(1),
    "pip_mode" / c.BitsInteger(3),
)
HostMain = c.Struct(
    "roll_control" / c.Int16sl,
    "pitch_control" / c.Int16sl,
    "yaw_control" / c.Int16sl,
    "status" / HostStatus,
    "carrier_roll" / c.Int16sl,
    "carrier_pitch" / c.Int16sl,
    "carrier_yaw" / c.Int16ul,
    "carrier_accel_north" / c.Int16sl,
    "carrier_accel_east" / c.Int16sl,
    "carrier_accel_up" / c.Int16sl,
    "carrier_vel_north" / c.Int16sl,
    "carrier_vel_east" / c.Int16sl,
    "carrier_vel_up" / c.Int16sl,
    "sub_request" / c.Int8ul,
    "reserved_31_36" / c.Bytes(6),
)
HostSub = c.Struct(
    "header" / c.Int8ul,
    "carrier_lon" / c.Int32sl,
    "carrier_lat" / c.Int32sl,
    "carrier_alt" / c.Int32sl,
    "satellites" / c.Int8ul,
    "gnss_time_ms" / c.Int32ul,
    "gnss_week" / c.Int16sl,
    "relative_height" / c.Int32sl,
    "reserved_61_68" / c.Bytes(8),
)
GcuMain = c.Struct(
    "mode" / c.Int8ul,
    "pod_status" / PodStatus,
    "miss_horizontal" / c.Int16sl,
    "miss_vertical" / c.Int16sl,
    "rel_angle_x" / c.Int16sl,
    "rel_angle_y" / c.Int16sl,
    "rel_angle_z" / c.Int16sl,
    "abs_roll" / c.Int16sl,
    "abs_pitch" / c.Int16sl,
    "abs_yaw" / c.Int16ul,
    "ang_vel_x" / c.Int16sl,
    "ang_vel_y" / c.Int16sl,
    "ang_vel_z" / c.Int16sl,
    "reserved_30_36" / c.Bytes(7),
)
GcuSub = c.Struct(
    "header" / c.Int8ul,
    "hw_version" / c.Int8ul,
    "fw_version" / c.Int8ul,
    "pod_code" / c.Int8ul,
    "error_code" / ErrorCode,
    "target_distance" / c.Int32sl,
    "target_lon" / c.Int32sl,
    "target_lat" / c.Int32sl,
    "target_alt" / c.Int32sl,
    "zoom_cam1" / c.Int16ul,
    "zoom_cam2" / c.Int16ul,
    "thermal_status" / ThermalStatus,
    "camera_status" / CameraStatus,
    "time_zone" / c.Int8sl,
    "reserved_67_68" / c.Bytes(2),
)
_U8 = c.Int8ul
# order -> parameter structure (constant leading bytes as c.Const)
PARAMS: dict[int, Any] = {
    0x06: c.Struct("coord" / _U8),
    0x07: c.Struct("reverse" / _U8),
    0x08: c.Struct("zone" / c.Int8sl),
    0x15: c.Struct("lon" / c.Int32sl, "lat" / c.Int32sl, "alt" / c.Int32sl),
    0x17: c.Struct(c.Const(b"\x01"), "action" / _U8, "x0" / c.Int16ul, "y0" / c.Int16ul, "x1" / c.Int16ul, "y1" / c.Int16ul),
    0x1A: c.Struct(c.Const(b"\x01"), "x" / c.Int16ul, "y" / c.Int16ul),
    0x20: c.Struct("cameras" / _U8),
    0x21: c.Struct("cameras" / _U8),
    0x22: c.Struct("cameras" / _U8),
    0x23: c.Struct("cameras" / _U8),
    0x24: c.Struct("cameras" / _U8),
    0x25: c.Struct("cameras" / _U8, "zoom" / c.Int16sl),
    0x26: c.Struct(c.Const(b"\x01")),
    0x2A: c.Struct(c.Const(b"\x02"), "palette" / _U8),
    0x2B: c.Struct(c.Const(b"\x01"), "mode" / _U8),
    0x30: c.Struct(c.Const(b"\x02"), "action" / _U8, "x0" / c.Int16ul, "y0" / c.Int16ul, "x1" / c.Int16ul, "y1" / c.Int16ul),
    0x31: c.Struct(c.Const(b"\x02"), "action" / _U8, "high" / c.Int16sl, "low" / c.Int16sl),
    0x32: c.Struct(c.Const(b"\x02"), "mode" / _U8, "high" / c.Int16sl, "low" / c.Int16sl),
    0x33: c.Struct(c.Const(b"\x02"), "action" / _U8, "x" / c.Int16ul, "y" / c.Int16ul),
    0x73: c.Struct("display" / _U8),
    0x74: c.Struct("mode" / _U8),
    0x75: c.Struct("enable" / _U8),
    0x76: c.Struct("enable" / _U8),
    0x80: c.Struct("intensity" / _U8),
    0x81: c.Struct("mode" / _U8),
}
_EMPTY = c.Struct()
Packet = c.Struct(
    "header" / c.Bytes(2),
    "length" / c.Int16ul,
    "version" / c.Int8ul,
    "main" / c.IfThenElse(c.this.header == b"\xa8\xe5", HostMain, GcuMain),
    "sub" / c.IfThenElse(c.this.header == b"\xa8\xe5", HostSub, GcuSub),
    "order" / c.Int8ul,
    "payload" / c.Bytes(c.this.length - 72),
    "crc" / c.Int16ub,
)


def construct_decode(data: bytes) -> Any:
    if binascii.crc_hqx(data[:-2], 0) != int.from_bytes(data[-2:], "big"):
        raise ValueError("bad CRC")
    pkt = Packet.parse(data)
    if pkt.header == b"\xa8\xe5":
        pkt.params = PARAMS.get(pkt.order, _EMPTY).parse(pkt.payload)
    else:
        pkt.state = pkt.payload[0] if pkt.payload else None
    return pkt


def construct_encode(pkt: Any) -> bytes:
    body = Packet.build(dict(pkt, crc=0))
    return body[:-2] + binascii.crc_hqx(body[:-2], 0).to_bytes(2, "big")
