"""Packets: framing, CRC, encode and decode.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit.

Layout (both directions): header (2 bytes), length S (u16, the whole packet),
protocol version (1), main frame (32), sub frame (32), order (1), parameters or
execution state (S - 72 bytes), CRC-16 high byte, low byte. The CRC covers
bytes 0 .. S-3.

Decoding checks, in this order: the header bytes present (bad_header), at least
4 bytes (truncated), 72 <= S <= 257 (bad_length), at least S bytes
(truncated), exactly S bytes (bad_length), the CRC (bad_crc), the version
(unsupported_version), then the parameters or execution state of the order
(bad_params). Every packet decode accepts, encode turns back into the same bytes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, TypeAlias

from . import _check
from .commands import Command, Feedback, Null, command_from_params
from .crc import crc16
from .errors import BadCrc, BadHeader, BadLength, InvalidValue, Truncated, UnsupportedVersion
from .frames import Buffer, GcuMain, GcuSub, HostMain, HostSub

VERSION = 2
"""The protocol version byte this codec writes (V0.2)."""
FINGERPRINT = 0xA2C9799E
"""The wire fingerprint of this revision: a hash over every name, type, offset and size (see generator/compat.py)."""
VERSIONS = frozenset({2})
"""The protocol version bytes this codec reads."""
MIN_LENGTH = 72
MAX_LENGTH = 257
HOST_HEADER = bytes((0xA8, 0xE5))
GCU_HEADER = bytes((0x8A, 0x5E))
_SUB = slice(37, 69)
_NO_SUB = bytes(32)


@dataclass(slots=True)
class HostPacket:
    """A packet from the host computer to the GCU.

    `sub` is None when bytes 37-68 are all zero (no sub-frame data).
    """

    main: HostMain = field(default_factory=HostMain)
    sub: HostSub | None = None
    command: Command = field(default_factory=Null)
    version: int = VERSION
    DIRECTION: ClassVar[str] = "host"


@dataclass(slots=True)
class GcuPacket:
    """A packet from the GCU to the host computer.

    `sub` is None when bytes 37-68 are all zero (no or illegal sub frame requested).
    """

    main: GcuMain = field(default_factory=GcuMain)
    sub: GcuSub | None = None
    feedback: Feedback = field(default_factory=Feedback)
    version: int = VERSION
    DIRECTION: ClassVar[str] = "gcu"


Packet: TypeAlias = HostPacket | GcuPacket


def encode(packet: Packet, *, strict: bool = False) -> bytes:
    """The bytes of `packet`; raises InvalidValue naming the first bad field.

    Every value must fit its field's type, and command parameters their documented
    ranges. With `strict=True`, frame fields must also lie in the ranges the document
    gives them (pitch within [-9000, 9000], ...); by default those are not enforced,
    so that every packet `decode` accepts encodes back to the same bytes.
    """
    if strict:
        for frame in (packet.main, packet.sub):
            problems = frame.range_violations() if frame is not None else []
            if problems:
                raise InvalidValue(problems[0])
    if isinstance(packet, HostPacket):
        header = HOST_HEADER
        payload = packet.command.pack_params()
        order = packet.command.order
    elif isinstance(packet, GcuPacket):
        header = GCU_HEADER
        payload = packet.feedback.payload()
        order = packet.feedback.order
    else:
        raise InvalidValue(f"expected HostPacket or GcuPacket, got {type(packet).__name__}")
    _check.integer(InvalidValue, "version", packet.version, 0, 255)
    if packet.version not in VERSIONS:
        raise InvalidValue(
            f"version: {packet.version} is not a version this codec writes ({sorted(VERSIONS)})"
        )
    length = MIN_LENGTH + len(payload)
    buf = bytearray(length)
    buf[0:2] = header
    buf[2] = length & 0xFF
    buf[3] = length >> 8
    buf[4] = packet.version
    packet.main.pack_into(buf)
    if packet.sub is not None:
        packet.sub.pack_into(buf)
    buf[69] = order
    buf[70 : 70 + len(payload)] = payload
    crc = crc16(memoryview(buf)[: length - 2])
    buf[length - 2] = crc >> 8
    buf[length - 1] = crc & 0xFF
    return bytes(buf)


def check_frame(data: Buffer) -> int:
    """Check header, length and CRC of one packet; return its direction's header byte 0."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise TypeError(f"expected bytes, bytearray or memoryview, got {type(data).__name__}")
    n = len(data)
    if n >= 1 and data[0] not in (HOST_HEADER[0], GCU_HEADER[0]):
        raise BadHeader(
            f"byte 0 is 0x{data[0]:02X}: not a packet header (0x{HOST_HEADER[0]:02X} or 0x{GCU_HEADER[0]:02X})"
        )
    if n >= 2 and data[1] != (HOST_HEADER if data[0] == HOST_HEADER[0] else GCU_HEADER)[1]:
        raise BadHeader(f"bytes 0-1 are {bytes(data[:2]).hex(' ')}: not a packet header")
    if n < 4:
        raise Truncated(f"{n} bytes: the header and length need 4")
    length = data[2] | data[3] << 8
    if not MIN_LENGTH <= length <= MAX_LENGTH:
        raise BadLength(f"length field {length} is outside [{MIN_LENGTH}, {MAX_LENGTH}]")
    if n < length:
        raise Truncated(f"{n} bytes: the length field says {length}")
    if n > length:
        raise BadLength(f"{n} bytes: the length field says {length}")
    want = crc16(data[: length - 2])
    got = data[length - 2] << 8 | data[length - 1]
    if want != got:
        raise BadCrc(f"CRC is 0x{got:04X}, the packet's bytes give 0x{want:04X}")
    if data[4] not in VERSIONS:
        raise UnsupportedVersion(
            f"protocol version byte 0x{data[4]:02X} is not supported ({sorted(VERSIONS)})"
        )
    return data[0]


def decode(data: Buffer) -> Packet:
    """Decode exactly one packet, of either direction."""
    first = check_frame(data)
    length = len(data)
    payload = bytes(data[70 : length - 2])
    order = data[69]
    has_sub = data[_SUB] != _NO_SUB
    if first == HOST_HEADER[0]:
        return HostPacket(
            HostMain.unpack_from(data),
            HostSub.unpack_from(data) if has_sub else None,
            command_from_params(order, payload),
            data[4],
        )
    return GcuPacket(
        GcuMain.unpack_from(data),
        GcuSub.unpack_from(data) if has_sub else None,
        Feedback.from_payload(order, payload),
        data[4],
    )


def decode_host(data: Buffer) -> HostPacket:
    """Decode one packet that must come from the host."""
    packet = decode(data)
    if not isinstance(packet, HostPacket):
        raise BadHeader("a GCU packet where a host packet was expected")
    return packet


def decode_gcu(data: Buffer) -> GcuPacket:
    """Decode one packet that must come from the GCU."""
    packet = decode(data)
    if not isinstance(packet, GcuPacket):
        raise BadHeader("a host packet where a GCU packet was expected")
    return packet
