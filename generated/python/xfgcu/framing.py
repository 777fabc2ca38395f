"""Packet framing shared by every protocol version: header, length, CRC, version byte.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Layout (both directions): header (2 bytes), length S (u16, the whole packet),
protocol version (1), main frame (32), sub frame (32), order (1), parameters or
execution state (S - 72 bytes), CRC-16 high byte, low byte. The CRC covers
bytes 0 .. S-3.

check_frame checks, in this order: the header bytes present (bad_header), at
least 4 bytes (truncated), 72 <= S <= 257 (bad_length), at least S bytes
(truncated), exactly S bytes (bad_length), the CRC (bad_crc), and a version
byte of a protocol version this package implements (unsupported_version).
"""

from __future__ import annotations

from binascii import crc_hqx

from .crc import INIT, crc16
from .errors import BadCrc, BadHeader, BadLength, Truncated, UnsupportedVersion

Buffer = bytes | bytearray | memoryview
BUFFER_TYPES = (bytes, bytearray, memoryview)
"""The types of Buffer, for isinstance."""

VERSIONS = frozenset({1, 2})
"""The protocol version bytes this package reads (V0.1, V0.2)."""
MIN_LENGTH = 72
MAX_LENGTH = 257
HOST_HEADER = bytes((0xA8, 0xE5))
GCU_HEADER = bytes((0x8A, 0x5E))
ORDER_OFFSET = 69
PAYLOAD_OFFSET = 70


def check_frame(data: Buffer) -> int:
    """Check header, length, CRC and version of one packet; return its version byte."""
    # The common case, a good packet, in one expression; any failure is diagnosed
    # by _first_failure, which checks in the documented order and raises.
    try:
        n = len(data)
        if (
            (data.__class__ is bytes or isinstance(data, BUFFER_TYPES))
            and MIN_LENGTH <= n <= MAX_LENGTH
            and data[2] | data[3] << 8 == n
            and _second_byte(data[0]) == data[1]
            and crc_hqx(data, INIT) == 0  # the CRC over the bytes and their CRC field is 0
            and data[4] in VERSIONS
        ):
            return data[4]
    except Exception:  # noqa: BLE001 - whatever went wrong, _first_failure names it
        pass
    return _first_failure(data)


def _first_failure(data: Buffer) -> int:
    """check_frame, one check at a time: raise the first that fails."""
    if not isinstance(data, BUFFER_TYPES):
        raise TypeError(f"expected bytes, bytearray or memoryview, got {type(data).__name__}")
    if isinstance(data, memoryview) and (
        data.format != "B" or data.ndim != 1 or not data.contiguous
    ):
        raise TypeError(
            "expected a contiguous one-dimensional memoryview of unsigned bytes (format 'B'),"
            f" got format {data.format!r}, {data.ndim} dimension(s), {'' if data.contiguous else 'not '}contiguous"
        )
    n = len(data)
    if n >= 4:
        second = SECOND_BYTE.get(data[0])
        if second is None or data[1] != second:
            _bad_header(data)
    else:
        _bad_header(data)
        raise Truncated(f"{n} bytes: the header and length need 4")
    length = data[2] | data[3] << 8
    if not MIN_LENGTH <= length <= MAX_LENGTH:
        raise BadLength(f"length field {length} is outside [{MIN_LENGTH}, {MAX_LENGTH}]")
    if n < length:
        raise Truncated(f"{n} bytes: the length field says {length}")
    if n > length:
        raise BadLength(f"{n} bytes: the length field says {length}")
    if crc16(data[: length - 2]) != data[length - 2] << 8 | data[length - 1]:
        got = data[length - 2] << 8 | data[length - 1]
        raise BadCrc(
            f"CRC is 0x{got:04X}, the packet's bytes give 0x{crc16(data[: length - 2]):04X}"
        )
    if data[4] not in VERSIONS:
        raise UnsupportedVersion(
            f"protocol version byte 0x{data[4]:02X} is not supported ({sorted(VERSIONS)})"
        )
    return data[4]


SECOND_BYTE = {HOST_HEADER[0]: HOST_HEADER[1], GCU_HEADER[0]: GCU_HEADER[1]}
"""The second header byte that goes with each first one."""
_second_byte = SECOND_BYTE.get  # bound once, for check_frame and codec.decode: see frames.py on why


def _bad_header(data: Buffer) -> None:
    """Raise BadHeader if a header byte that is present is wrong."""
    if len(data) >= 1 and data[0] not in SECOND_BYTE:
        raise BadHeader(
            f"byte 0 is 0x{data[0]:02X}: not a packet header (0x{HOST_HEADER[0]:02X} or 0x{GCU_HEADER[0]:02X})"
        )
    if len(data) >= 2 and data[1] != SECOND_BYTE[data[0]]:
        raise BadHeader(f"bytes 0-1 are {bytes(data[:2]).hex(' ')}: not a packet header")


def is_host(data: Buffer) -> bool:
    return data[0] == HOST_HEADER[0]
