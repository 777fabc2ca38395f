"""The hand-written baseline of the Python benchmark: struct.unpack_from, shifts and tuples.

What a careful user writes by hand for protocol V0.2: it checks what xfgcu
checks and decodes every field, bit and parameter (see handwritten_decode).
A module of its own, with only the standard library, so that the
instruction-count child (bench/python_icount.py) starts quickly.
"""

from __future__ import annotations

import binascii
import struct
from typing import Any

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
    0x15: (struct.Struct("<iii"), None),  # gaze_guide: the document states no lon/lat range
    0x17: (struct.Struct("<BBHHHH"), lambda p: p[0] == 1 and p[1] <= 1 and max(p[2:]) <= 10000),  # track
    0x1A: (struct.Struct("<BHH"), lambda p: p[0] == 1 and p[1] <= 10000 and p[2] <= 10000),  # click_to_aim
    0x20: (struct.Struct("<B"), None),  # shutter (camera mask, E-SHUTTER-RECORD-PARAM)
    0x21: (struct.Struct("<B"), None),  # record (camera mask, E-SHUTTER-RECORD-PARAM)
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
