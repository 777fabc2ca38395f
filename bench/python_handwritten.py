"""The hand-written baseline of the Python benchmark: what a performance-minded engineer writes by hand.

For protocol V0.2, with the standard library only: precompiled struct.Struct
formats, one CRC pass over the whole packet compared with 0 (binascii.crc_hqx,
the CRC-16/XMODEM xfgcu uses), bitfields kept as the raw integers, the
parameter checks as table lookups (a 256-entry validity table per one-byte
parameter) and one if-chain for the multi-byte ones, no per-order dict of
lambdas. It checks exactly what xfgcu checks (tests/test_bench_baselines.py
proves the same accept/reject on CRC-valid mutants) and does no other work.
A module of its own, so that the instruction-count child (bench/python_icount.py)
starts quickly.
"""

from __future__ import annotations

import struct
from binascii import crc_hqx
from typing import Any

_HOST_MAIN = struct.Struct("<hhhBhhHhhhhhhB6s")
_HOST_SUB = struct.Struct("<BiiiBIhi8s")
_GCU_MAIN = struct.Struct("<BHhhhhhhhHhhh7s")
_GCU_SUB = struct.Struct("<BBBBHiiiiHHBHb2s")
_unpack_host_main = _HOST_MAIN.unpack_from
_unpack_host_sub = _HOST_SUB.unpack_from
_unpack_gcu_main = _GCU_MAIN.unpack_from
_unpack_gcu_sub = _GCU_SUB.unpack_from
_pack_host_main = _HOST_MAIN.pack_into
_pack_host_sub = _HOST_SUB.pack_into
_pack_gcu_main = _GCU_MAIN.pack_into
_pack_gcu_sub = _GCU_SUB.pack_into

# Parameter bytes of every order V0.2 defines (document V2.0.6 section 4); -1: undefined.
_SIZES = {0x00: 0, 0x01: 0, 0x03: 0, 0x10: 0, 0x11: 0, 0x12: 0, 0x13: 0, 0x14: 0, 0x16: 0, 0x1C: 0}
_SIZES.update(dict.fromkeys((0x06, 0x07, 0x08, 0x20, 0x21, 0x22, 0x23, 0x24, 0x26, 0x73, 0x74, 0x75, 0x76, 0x80, 0x81), 1))
_SIZES.update({0x2A: 2, 0x2B: 2, 0x25: 3, 0x1A: 5, 0x31: 6, 0x32: 6, 0x33: 6, 0x17: 10, 0x30: 10, 0x15: 12})
SIZE: tuple[int, ...] = tuple(_SIZES.get(order, -1) for order in range(256))

# One-byte parameters: for each order, a 256-byte table, 1 where the value is accepted.
_ONE_BYTE_OK = {
    0x06: range(2),  # osd_coordinate
    0x07: range(2),  # image_reverse
    0x26: (1,),  # focus: the constant 0x01
    0x73: range(2),  # osd
    0x74: range(5),  # pip
    0x75: range(2),  # detection
    0x76: range(2),  # digital_zoom
    0x81: (0, 2),  # ranging
}  # time_zone (s8), shutter, record and the zooms (camera masks), lighting: every value
ONE_OK: tuple[bytes, ...] = tuple(bytes(v in _ONE_BYTE_OK.get(order, range(256)) for v in range(256)) for order in range(256))
_EVERY = struct.Struct("<")
FORMATS: tuple[struct.Struct, ...] = tuple(
    struct.Struct(
        {
            0x15: "<iii",
            0x17: "<BBHHHH",
            0x1A: "<BHH",
            0x25: "<Bh",
            0x2A: "<BB",
            0x2B: "<BB",
            0x30: "<BBHHHH",
            0x31: "<BBhh",
            0x32: "<BBhh",
            0x33: "<BBHH",
        }[order]
    )
    if SIZE[order] > 1
    else _EVERY
    for order in range(256)
)


def _valid(order: int, p: tuple[int, ...]) -> bool:
    """The constant bytes, enums and ranges of a multi-byte parameter set."""
    if order == 0x15:  # gaze_guide: the document states no lon/lat range
        return True
    if order == 0x25:  # zoom_to
        return p[1] <= -10 or 1 <= p[1] <= 10000
    if order == 0x17:  # track
        return p[0] == 1 and p[1] <= 1 and p[2] <= 10000 and p[3] <= 10000 and p[4] <= 10000 and p[5] <= 10000
    if order == 0x30:  # area_temp
        return p[0] == 2 and p[1] <= 1 and p[2] <= 10000 and p[3] <= 10000 and p[4] <= 10000 and p[5] <= 10000
    if order == 0x1A:  # click_to_aim
        return p[0] == 1 and p[1] <= 10000 and p[2] <= 10000
    if order == 0x2A:  # palette
        return p[0] == 2 and p[1] <= 10
    if order == 0x2B:  # night_vision
        return p[0] == 1 and p[1] <= 2
    if order == 0x33:  # spot_temp
        return p[0] == 2 and p[1] <= 1 and p[2] <= 10000 and p[3] <= 10000
    return p[0] == 2 and p[1] <= 1  # temp_alert, isotherm


_NO_SUB = bytes(32)


def handwritten_decode(data: bytes) -> tuple[Any, ...]:
    """(is_host, main tuple, sub tuple or None, order, params) with bitfields as raw integers.

    params: () without parameters, the int of a one-byte parameter, the tuple of a
    multi-byte set, the bytes of an undefined order; from the GCU, the execution
    state (int or None) or an undefined order's bytes. It accepts exactly the
    packets xfgcu's V0.2 decoder accepts (both header bytes, 72 <= length <= 257
    and equal to the size, the CRC, version byte 2, the parameter size of the
    order, its constant bytes, enum values and ranges). Every rejection is a ValueError.
    """
    n = len(data)
    if not 72 <= n <= 257 or data[2] | data[3] << 8 != n:
        raise ValueError("bad length")
    first = data[0]
    if first == 0xA8:
        if data[1] != 0xE5:
            raise ValueError("bad header")
    elif first != 0x8A or data[1] != 0x5E:
        raise ValueError("bad header")
    if crc_hqx(data, 0):  # over the bytes and their CRC field: 0 when the CRC is right
        raise ValueError("bad CRC")
    if data[4] != 2:
        raise ValueError("unsupported version")
    order = data[69]
    size = SIZE[order]
    sub = None
    if first == 0xA8:
        if size < 0:
            params: Any = data[70 : n - 2]  # an undefined order: its bytes as they are
        elif n - 72 != size:
            raise ValueError("bad parameter size")
        elif size == 1:
            params = data[70]
            if not ONE_OK[order][params]:
                raise ValueError("bad parameter")
        elif size:
            params = FORMATS[order].unpack_from(data, 70)
            if not _valid(order, params):
                raise ValueError("bad parameter")
        else:
            params = ()
        if data[37] or data[37:69] != _NO_SUB:
            sub = _unpack_host_sub(data, 37)
        return True, _unpack_host_main(data, 5), sub, order, params
    if size < 0:
        state: Any = data[70 : n - 2]  # an undefined order: its bytes as they are
    elif n == 72:
        state = None
    elif n > 73 or order == 0:
        raise ValueError("bad execution state")
    else:
        state = data[70]
    if data[37] or data[37:69] != _NO_SUB:
        sub = _unpack_gcu_sub(data, 37)
    return False, _unpack_gcu_main(data, 5), sub, order, state


def handwritten_encode(pkt: tuple[Any, ...]) -> bytes:
    """The bytes of a packet in handwritten_decode's shape; ValueError for a parameter out of range."""
    host, main, sub, order, payload = pkt
    if isinstance(payload, bytes):
        n = 72 + len(payload)
    elif host:
        n = 72 + SIZE[order]
    else:
        n = 72 if payload is None else 73
    buf = bytearray(n)
    if host:
        buf[0:5] = b"\xa8\xe5" + bytes((n & 0xFF, n >> 8, 2))
        _pack_host_main(buf, 5, *main)
        if sub is not None:
            _pack_host_sub(buf, 37, *sub)
        if isinstance(payload, bytes):
            buf[70 : n - 2] = payload
        elif n == 73:
            if not ONE_OK[order][payload]:
                raise ValueError("bad parameter")
            buf[70] = payload
        elif n > 73:
            if not _valid(order, payload):
                raise ValueError("bad parameter")
            FORMATS[order].pack_into(buf, 70, *payload)
    else:
        buf[0:5] = b"\x8a\x5e" + bytes((n & 0xFF, n >> 8, 2))
        _pack_gcu_main(buf, 5, *main)
        if sub is not None:
            _pack_gcu_sub(buf, 37, *sub)
        if isinstance(payload, bytes):
            buf[70 : n - 2] = payload
        elif payload is not None:
            buf[70] = payload
    buf[69] = order
    crc = crc_hqx(memoryview(buf)[: n - 2], 0)
    buf[n - 2] = crc >> 8
    buf[n - 1] = crc & 0xFF
    return bytes(buf)


# ---- the stream scanner -------------------------------------------------------------------

# The longest packet each V0.2 order allows from the host and from the GCU (72 + its size;
# the GCU may add one state byte but for null); 257 for an undefined order or version.
_HOST_LONGEST = tuple(72 + s if s >= 0 else 257 for s in SIZE)
_GCU_LONGEST = tuple(257 if s < 0 else 72 if order == 0 else 73 for order, s in enumerate(SIZE))


class FindScanner:
    """A resynchronising scanner built on bytes.find: the same rules as xfgcu.StreamParser.

    A candidate starts at a header pair; it is rejected (one byte dropped, rescan from
    the next) when its length is below 72, above 257 or above the longest its order
    allows, or when the CRC over the whole candidate is not 0. Counts packets only.
    """

    def __init__(self, limits: dict[tuple[int, bool], dict[int, int]]) -> None:
        self._buf = bytearray()
        self.packets = 0
        # (version, is host) -> 256-entry tuple of the longest packet per order
        self._longest = {key: tuple(orders.get(o, 257) for o in range(256)) for key, orders in limits.items()}

    def feed(self, data: bytes) -> list[bytes]:
        buf = self._buf
        buf += data
        out = []
        find = buf.find
        longest = self._longest
        i = 0
        end = len(buf)
        while True:
            a = find(b"\xa8\xe5", i)
            b = find(b"\x8a\x5e", i, a if a >= 0 else end)
            start = b if b >= 0 else a
            if start < 0:
                # keep a lone first header byte at the end: its pair may follow
                i = end - 1 if end and buf[-1] in (0xA8, 0x8A) else end
                break
            if end - start < 70:
                i = start
                break
            n = buf[start + 2] | buf[start + 3] << 8
            table = longest.get((buf[start + 4], buf[start] == 0xA8))
            if n < 72 or n > (257 if table is None else table[buf[start + 69]]):
                i = start + 1
                continue
            if end - start < n:
                i = start
                break
            if crc_hqx(memoryview(buf)[start : start + n], 0):
                i = start + 1
                continue
            out.append(bytes(buf[start : start + n]))
            i = start + n
        del buf[:i]
        self.packets += len(out)
        return out
