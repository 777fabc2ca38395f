"""A resynchronising stream parser: bytes in, complete CRC-valid packets out.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Feed it chunks of any size; it holds at most one maximum-size packet
(257 bytes) of state. A candidate packet starts at a header byte pair
and is rejected when its length field is impossible (below 72, above
257, or above the largest the spec allows for its order) or when its CRC
does not match. On a rejection the parser drops ONE byte and rescans from the
next, never skipping a whole claimed length, so a valid packet that starts
inside rejected bytes is still found.

A false header can claim up to 257 bytes and so hold back the packets behind
it until that many bytes have arrived. The document forbids a bus idle inside
a packet, so call `finish()` at the end of the data or when the link goes
idle: the incomplete candidate is then rejected like any other and the bytes
held behind it are parsed.
"""

from __future__ import annotations

from collections.abc import Iterator

from .crc import crc16
from .framing import GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, ORDER_OFFSET

# The longest packet the spec allows for each defined order: (version byte, is host) -> {order: length}.
# Orders a version does not define may carry up to MAX_LENGTH bytes.
_LIMITS: dict[tuple[int, bool], dict[int, int]] = {
    (1, True): {
        0x00: 72,
        0x01: 72,
        0x03: 72,
        0x10: 72,
        0x11: 72,
        0x12: 72,
        0x13: 72,
        0x14: 72,
        0x15: 84,
        0x16: 72,
        0x17: 82,
        0x1A: 77,
        0x20: 73,
        0x21: 73,
        0x22: 73,
        0x23: 73,
        0x24: 73,
        0x25: 75,
        0x26: 73,
        0x2A: 74,
        0x2B: 74,
        0x73: 73,
        0x74: 73,
        0x80: 73,
        0x81: 73,
    },
    (1, False): {
        0x00: 72,
        0x01: 73,
        0x03: 73,
        0x10: 73,
        0x11: 73,
        0x12: 73,
        0x13: 73,
        0x14: 73,
        0x15: 73,
        0x16: 73,
        0x17: 73,
        0x1A: 73,
        0x20: 73,
        0x21: 73,
        0x22: 73,
        0x23: 73,
        0x24: 73,
        0x25: 73,
        0x26: 73,
        0x2A: 73,
        0x2B: 73,
        0x73: 73,
        0x74: 73,
        0x80: 73,
        0x81: 73,
    },
    (2, True): {
        0x00: 72,
        0x01: 72,
        0x03: 72,
        0x06: 73,
        0x07: 73,
        0x08: 73,
        0x10: 72,
        0x11: 72,
        0x12: 72,
        0x13: 72,
        0x14: 72,
        0x15: 84,
        0x16: 72,
        0x17: 82,
        0x1A: 77,
        0x1C: 72,
        0x20: 73,
        0x21: 73,
        0x22: 73,
        0x23: 73,
        0x24: 73,
        0x25: 75,
        0x26: 73,
        0x2A: 74,
        0x2B: 74,
        0x30: 82,
        0x31: 78,
        0x32: 78,
        0x33: 78,
        0x73: 73,
        0x74: 73,
        0x75: 73,
        0x76: 73,
        0x80: 73,
        0x81: 73,
    },
    (2, False): {
        0x00: 72,
        0x01: 73,
        0x03: 73,
        0x06: 73,
        0x07: 73,
        0x08: 73,
        0x10: 73,
        0x11: 73,
        0x12: 73,
        0x13: 73,
        0x14: 73,
        0x15: 73,
        0x16: 73,
        0x17: 73,
        0x1A: 73,
        0x1C: 73,
        0x20: 73,
        0x21: 73,
        0x22: 73,
        0x23: 73,
        0x24: 73,
        0x25: 73,
        0x26: 73,
        0x2A: 73,
        0x2B: 73,
        0x30: 73,
        0x31: 73,
        0x32: 73,
        0x33: 73,
        0x73: 73,
        0x74: 73,
        0x75: 73,
        0x76: 73,
        0x80: 73,
        0x81: 73,
    },
}
_NO_LIMITS: dict[int, int] = {}


class StreamParser:
    """Incremental framing with one-byte resynchronisation.

    Counters: `packets` (packets out), `skipped_bytes` (bytes dropped while
    resynchronising), `garbage_runs` (maximal runs of dropped bytes: a run of
    garbage counts once, however long), and the rejected candidates:
    `crc_errors`, `bad_lengths`, and `incomplete` (cut off by `finish()`).
    """

    def __init__(self) -> None:
        self._buf = bytearray()
        self.packets = 0
        self.skipped_bytes = 0
        self.garbage_runs = 0
        self.crc_errors = 0
        self.bad_lengths = 0
        self.incomplete = 0
        self._in_garbage = False

    @property
    def pending(self) -> int:
        """Bytes held while waiting for the rest of a candidate packet."""
        return len(self._buf)

    def feed(self, data: bytes | bytearray | memoryview) -> list[bytes]:
        """Add bytes; return the complete packets they finish, in order."""
        return list(self.iter_feed(data))

    def iter_feed(self, data: bytes | bytearray | memoryview) -> Iterator[bytes]:
        view = memoryview(data)
        room = MAX_LENGTH - len(self._buf)
        while view:
            # Never hold more than one maximum-size packet: take what fits, parse, repeat.
            take, view = view[:room], view[room:]
            self._buf += take
            yield from self._parse()
            room = MAX_LENGTH - len(self._buf)

    def finish(self) -> list[bytes]:
        """End of data or bus idle: reject the incomplete candidate and parse what is held behind it."""
        out: list[bytes] = []
        while True:
            out += self._parse()
            if not self._buf:
                return out
            self.incomplete += 1
            self._drop(1)

    def _drop(self, n: int) -> None:
        del self._buf[:n]
        self.skipped_bytes += n
        if not self._in_garbage:
            self.garbage_runs += 1
            self._in_garbage = True

    def _parse(self) -> Iterator[bytes]:
        buf = self._buf
        while buf:
            start = _find_header(buf)
            if start:
                self._drop(start)
                continue
            if len(buf) < 2:
                return  # a lone first header byte: wait for the second
            if len(buf) < 4:
                return
            length = buf[2] | buf[3] << 8
            if not MIN_LENGTH <= length <= MAX_LENGTH:
                self.bad_lengths += 1
                self._drop(1)
                continue
            if len(buf) <= ORDER_OFFSET:
                return
            limit = _LIMITS.get((buf[4], buf[0] == HOST_HEADER[0]), _NO_LIMITS).get(
                buf[ORDER_OFFSET], MAX_LENGTH
            )
            if length > limit:
                self.bad_lengths += 1
                self._drop(1)
                continue
            if len(buf) < length:
                return
            got = buf[length - 2] << 8 | buf[length - 1]
            if crc16(memoryview(buf)[: length - 2]) != got:
                self.crc_errors += 1
                self._drop(1)
                continue
            packet = bytes(buf[:length])
            del buf[:length]
            self._in_garbage = False
            self.packets += 1
            yield packet


def _find_header(buf: bytearray) -> int:
    """Offset of the first possible packet start: a header pair, or a first header byte at the end."""
    n = len(buf)
    first = n
    for header in (HOST_HEADER, GCU_HEADER):
        i = buf.find(header, 0, first + 1)
        if i != -1:
            first = i
    if first == n and n and buf[-1] in _FIRST_BYTES:
        return n - 1
    return first


_FIRST_BYTES = (HOST_HEADER[0], GCU_HEADER[0])
