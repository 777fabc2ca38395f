"""A lower bound for any Python decoder that returns objects: the hand-written baseline, with objects.

xfgcu.decode returns a packet object that holds a main-frame object, a sub-frame
object when bytes 37-68 are not all zero, and a command object (one shared instance
for a command without parameter bytes). typed_floor_decode makes those objects and
nothing else on top of bench/python_handwritten.py's checks: slotted classes made
without __init__ (the cheapest instance a Python class has), the frame fields stored
straight into the slots from struct.unpack_from, the enums and bitfields left as raw
integers, a command's parameters kept as the baseline's int or tuple in one slot.
It does less than xfgcu (no typed enums or bitfields, no named parameters), so its
ratio to handwritten_decode bounds from above what any decoder with a typed API
can reach on this interpreter. tests/test_bench_baselines.py checks that it accepts
what the baseline accepts, with the same values. The checks are the baseline's
lines again, not a shared function: a call would cost each side about 500
instructions, and the baseline would no longer be what it is.
"""

from __future__ import annotations

from binascii import crc_hqx
from typing import Any

from python_handwritten import (
    _NO_SUB,
    FORMATS,
    ONE_OK,
    SIZE,
    _unpack_gcu_main,
    _unpack_gcu_sub,
    _unpack_host_main,
    _unpack_host_sub,
    _valid,
)

_new = object.__new__


class Packet:
    __slots__ = ("host", "main", "sub", "order", "params")


class HostMain:
    __slots__ = tuple(f"f{i}" for i in range(15))


class HostSub:
    __slots__ = tuple(f"f{i}" for i in range(9))


class GcuMain:
    __slots__ = tuple(f"f{i}" for i in range(14))


class GcuSub:
    __slots__ = tuple(f"f{i}" for i in range(15))


class Command:
    __slots__ = ("params",)


class Parameterless:
    __slots__ = ()


_SHARED = Parameterless()


def typed_floor_decode(data: bytes) -> Packet:
    """handwritten_decode's checks and values, in objects; ValueError for what it rejects."""
    n = len(data)
    if not 72 <= n <= 257 or data[2] | data[3] << 8 != n:
        raise ValueError("bad length")
    first = data[0]
    if first == 0xA8:
        if data[1] != 0xE5:
            raise ValueError("bad header")
    elif first != 0x8A or data[1] != 0x5E:
        raise ValueError("bad header")
    if crc_hqx(data, 0):
        raise ValueError("bad CRC")
    if data[4] != 2:
        raise ValueError("unsupported version")
    order = data[69]
    size = SIZE[order]
    has_sub = data[37] or data[37:69] != _NO_SUB
    packet = _new(Packet)
    packet.order = order
    if first == 0xA8:
        command: Any
        if size < 0:
            command = _new(Command)
            command.params = data[70 : n - 2]
        elif n - 72 != size:
            raise ValueError("bad parameter size")
        elif size == 1:
            value = data[70]
            if not ONE_OK[order][value]:
                raise ValueError("bad parameter")
            command = _new(Command)
            command.params = value
        elif size:
            params = FORMATS[order].unpack_from(data, 70)
            if not _valid(order, params):
                raise ValueError("bad parameter")
            command = _new(Command)
            command.params = params
        else:
            command = _SHARED
        main = _new(HostMain)
        (
            main.f0, main.f1, main.f2, main.f3, main.f4, main.f5, main.f6, main.f7,
            main.f8, main.f9, main.f10, main.f11, main.f12, main.f13, main.f14,
        ) = _unpack_host_main(data, 5)  # fmt: skip
        sub: Any = None
        if has_sub:
            sub = _new(HostSub)
            (
                sub.f0, sub.f1, sub.f2, sub.f3, sub.f4, sub.f5, sub.f6, sub.f7, sub.f8,
            ) = _unpack_host_sub(data, 37)  # fmt: skip
        packet.host = True
        packet.main = main
        packet.sub = sub
        packet.params = command
        return packet
    if size < 0:
        state: Any = data[70 : n - 2]
    elif n == 72:
        state = None
    elif n > 73 or order == 0:
        raise ValueError("bad execution state")
    else:
        state = data[70]
    gcu_main = _new(GcuMain)
    (
        gcu_main.f0, gcu_main.f1, gcu_main.f2, gcu_main.f3, gcu_main.f4, gcu_main.f5, gcu_main.f6,
        gcu_main.f7, gcu_main.f8, gcu_main.f9, gcu_main.f10, gcu_main.f11, gcu_main.f12, gcu_main.f13,
    ) = _unpack_gcu_main(data, 5)  # fmt: skip
    gcu_sub: Any = None
    if has_sub:
        gcu_sub = _new(GcuSub)
        (
            gcu_sub.f0, gcu_sub.f1, gcu_sub.f2, gcu_sub.f3, gcu_sub.f4, gcu_sub.f5, gcu_sub.f6, gcu_sub.f7,
            gcu_sub.f8, gcu_sub.f9, gcu_sub.f10, gcu_sub.f11, gcu_sub.f12, gcu_sub.f13, gcu_sub.f14,
        ) = _unpack_gcu_sub(data, 37)  # fmt: skip
    packet.host = False
    packet.main = gcu_main
    packet.sub = gcu_sub
    packet.params = state
    return packet


def as_tuple(packet: Packet) -> tuple[Any, ...]:
    """The packet in handwritten_decode's shape, to compare the two."""

    def values(frame: Any) -> tuple[Any, ...] | None:
        return None if frame is None else tuple(getattr(frame, name) for name in frame.__slots__)

    params = packet.params
    if packet.host:
        params = () if params is _SHARED else params.params
    return packet.host, values(packet.main), values(packet.sub), packet.order, params
