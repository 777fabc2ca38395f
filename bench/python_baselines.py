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
import struct
from typing import Any

import construct as c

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
    0x20: c.Struct(c.Const(b"\x01")),
    0x21: c.Struct(c.Const(b"\x01")),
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


# ---- hand-written struct ----------------------------------------------------

_HOST_MAIN = struct.Struct("<hhhBhhHhhhhhhB6s")
_HOST_SUB = struct.Struct("<BiiiBIhi8s")
_GCU_MAIN = struct.Struct("<BHhhhhhhhHhhh7s")
_GCU_SUB = struct.Struct("<BBBBHiiiiHHBHb2s")
# order -> (parameter format, check of the unpacked parameters or None). The checks are
# the document's: fixed bytes, enum values and ranges (V2.0.6 section 4 and appendices).
_P: dict[int, tuple[struct.Struct, Any]] = {
    0x06: (struct.Struct("<B"), lambda p: p[0] <= 1),  # osd_coordinate
    0x07: (struct.Struct("<B"), lambda p: p[0] <= 1),  # image_reverse
    0x08: (struct.Struct("<b"), None),  # time_zone
    0x15: (struct.Struct("<iii"), lambda p: -1800000000 <= p[0] <= 1800000000 and -900000000 <= p[1] <= 900000000),
    0x17: (struct.Struct("<BBHHHH"), lambda p: p[0] == 1 and p[1] <= 1 and max(p[2:]) <= 10000),  # track
    0x1A: (struct.Struct("<BHH"), lambda p: p[0] == 1 and p[1] <= 10000 and p[2] <= 10000),  # click_to_aim
    0x20: (struct.Struct("<B"), lambda p: p[0] == 1),  # shutter
    0x21: (struct.Struct("<B"), lambda p: p[0] == 1),  # record
    0x22: (struct.Struct("<B"), None),  # zoom_in
    0x23: (struct.Struct("<B"), None),  # zoom_out
    0x24: (struct.Struct("<B"), None),  # zoom_stop
    0x25: (struct.Struct("<Bh"), lambda p: p[1] <= -10 or 1 <= p[1] <= 10000),  # zoom_to
    0x26: (struct.Struct("<B"), lambda p: p[0] == 1),  # focus
    0x2A: (struct.Struct("<BB"), lambda p: p[0] == 2 and p[1] <= 10),  # palette
    0x2B: (struct.Struct("<BB"), lambda p: p[0] == 1 and p[1] <= 2),  # night_vision
    0x30: (struct.Struct("<BBHHHH"), lambda p: p[0] == 2 and p[1] <= 1 and max(p[2:]) <= 10000),  # area_temp
    0x31: (struct.Struct("<BBhh"), lambda p: p[0] == 2 and p[1] <= 1),  # temp_alert
    0x32: (struct.Struct("<BBhh"), lambda p: p[0] == 2 and p[1] <= 1),  # isotherm
    0x33: (struct.Struct("<BBHH"), lambda p: p[0] == 2 and p[1] <= 1 and p[2] <= 10000 and p[3] <= 10000),  # spot_temp
    0x73: (struct.Struct("<B"), lambda p: p[0] <= 1),  # osd
    0x74: (struct.Struct("<B"), lambda p: p[0] <= 4),  # pip
    0x75: (struct.Struct("<B"), lambda p: p[0] <= 1),  # detection
    0x76: (struct.Struct("<B"), lambda p: p[0] <= 1),  # digital_zoom
    0x80: (struct.Struct("<B"), None),  # lighting
    0x81: (struct.Struct("<B"), lambda p: p[0] in (0, 2)),  # ranging
}
_NONE = struct.Struct("<")
_NO_PARAMS = (_NONE, None)
# the orders without parameters; every defined order but null may answer with an execution state
_NO_PARAM_ORDERS = frozenset((0x00, 0x01, 0x03, 0x10, 0x11, 0x12, 0x13, 0x14, 0x16, 0x1C))
_HEADER = {0xA8: 0xE5, 0x8A: 0x5E}
_NO_SUB = bytes(32)


def handwritten_decode(data: bytes) -> tuple[Any, ...]:
    """(is_host, main tuple with bitfields split, sub tuple or None, order, params tuple or state).

    A careful decoder: it accepts exactly the packets xfgcu accepts (both header
    bytes, 72 <= length <= 257, the CRC, version byte 2, the parameter size of
    the order, its fixed bytes, enum values and ranges). An undefined order keeps
    its bytes. Every rejection is a ValueError.
    """
    n = len(data)
    if n < 72 or n > 257 or _HEADER.get(data[0]) != data[1] or (data[2] | data[3] << 8) != n:
        raise ValueError("bad frame")
    if binascii.crc_hqx(data[: n - 2], 0) != (data[n - 2] << 8 | data[n - 1]):
        raise ValueError("bad CRC")
    if data[4] != 2:
        raise ValueError("unsupported version")
    host = data[0] == 0xA8
    has_sub = data[37:69] != _NO_SUB
    order = data[69]
    if host:
        spec = _P.get(order)
        if spec is None:
            if order not in _NO_PARAM_ORDERS:
                params: Any = bytes(data[70 : n - 2])  # an undefined order: its bytes as they are
            elif n != 72:
                raise ValueError("bad parameter size")
            else:
                params = ()
        else:
            fmt, check = spec
            if n - 72 != fmt.size:
                raise ValueError("bad parameter size")
            params = fmt.unpack_from(data, 70)
            if check is not None and not check(params):
                raise ValueError("bad parameter")
        m = _HOST_MAIN.unpack_from(data, 5)
        st = m[3]
        main = (*m[:3], (st & 1, (st >> 1) & 1, (st >> 2) & 1, st >> 3), *m[4:])
        sub = _HOST_SUB.unpack_from(data, 37) if has_sub else None
        return True, main, sub, order, params
    if order in _P or order in _NO_PARAM_ORDERS:
        if n > 73 or (n == 73 and order == 0x00):
            raise ValueError("bad execution state")
        state: Any = data[70] if n == 73 else None
    else:
        state = bytes(data[70 : n - 2])  # an undefined order: its bytes as they are
    m = _GCU_MAIN.unpack_from(data, 5)
    ps = m[1]
    main = (
        m[0],
        (ps & 1, (ps >> 1) & 0x3F, (ps >> 7) & 1, (ps >> 8) & 1, (ps >> 9) & 1, (ps >> 10) & 1, (ps >> 11) & 1, (ps >> 12) & 1, ps >> 13),
        *m[2:],
    )
    sub = None
    if has_sub:
        s = _GCU_SUB.unpack_from(data, 37)
        ec, ts, cs = s[4], s[11], s[12]
        sub = (
            *s[:4],
            (ec & 0x7F, (ec >> 7) & 1, (ec >> 8) & 0x1F, (ec >> 13) & 1, (ec >> 14) & 1, ec >> 15),
            *s[5:11],
            tuple((ts >> i) & 1 for i in range(8)),
            (
                cs & 7,
                (cs >> 3) & 1,
                (cs >> 4) & 1,
                (cs >> 5) & 0x3F,
                (cs >> 11) & 1,
                (cs >> 12) & 1,
                (cs >> 13) & 1,
                (cs >> 14) & 1,
                cs >> 15,
            ),
            *s[13:],
        )
    return False, main, sub, order, state


def _state_bytes(state: int | bytes | None) -> bytes:
    if isinstance(state, bytes):
        return state
    return b"" if state is None else bytes((state,))


def _param_bytes(order: int, params: tuple[int, ...] | bytes) -> bytes:
    if isinstance(params, bytes):
        return params  # an undefined order's bytes
    return _P.get(order, _NO_PARAMS)[0].pack(*params)


def handwritten_encode(pkt: tuple[Any, ...]) -> bytes:
    host, main, sub, order, payload = pkt
    params = _param_bytes(order, payload) if host else _state_bytes(payload)
    n = 72 + len(params)
    buf = bytearray(n)
    buf[0:5] = (b"\xa8\xe5" if host else b"\x8a\x5e") + bytes((n & 0xFF, n >> 8, 2))
    if host:
        st = main[3]
        _HOST_MAIN.pack_into(buf, 5, *main[:3], st[0] | st[1] << 1 | st[2] << 2 | st[3] << 3, *main[4:])
        if sub is not None:
            _HOST_SUB.pack_into(buf, 37, *sub)
    else:
        b = main[1]
        ps = b[0] | b[1] << 1 | b[2] << 7 | b[3] << 8 | b[4] << 9 | b[5] << 10 | b[6] << 11 | b[7] << 12 | b[8] << 13
        _GCU_MAIN.pack_into(buf, 5, main[0], ps, *main[2:])
        if sub is not None:
            e, t, k = sub[4], sub[11], sub[12]
            ec = e[0] | e[1] << 7 | e[2] << 8 | e[3] << 13 | e[4] << 14 | e[5] << 15
            ts = sum(bit << i for i, bit in enumerate(t))
            cs = k[0] | k[1] << 3 | k[2] << 4 | k[3] << 5 | k[4] << 11 | k[5] << 12 | k[6] << 13 | k[7] << 14 | k[8] << 15
            _GCU_SUB.pack_into(buf, 37, *sub[:4], ec, *sub[5:11], ts, cs, *sub[13:])
    buf[69] = order
    buf[70 : 70 + len(params)] = params
    crc = binascii.crc_hqx(memoryview(buf)[: n - 2], 0)
    buf[n - 2] = crc >> 8
    buf[n - 1] = crc & 0xFF
    return bytes(buf)
