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

from binascii import crc_hqx
from collections.abc import Iterator

from .crc import INIT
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
# The same as 256-entry tuples, by version byte << 1 | is host: the parser's lookup.
_LONGEST: dict[int, tuple[int, ...]] = {
    version << 1 | host: tuple(orders.get(order, MAX_LENGTH) for order in range(256))
    for (version, host), orders in _LIMITS.items()
}
# feed() parses its input this many bytes at a time (held bytes + one window at most in memory).
_WINDOW = 1 << 16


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
        out: list[bytes] = []
        view = memoryview(data)
        buf = self._buf
        for at in range(0, len(view), _WINDOW):
            buf += view[at : at + _WINDOW]
            self._parse(out)
        return out

    def iter_feed(self, data: bytes | bytearray | memoryview) -> Iterator[bytes]:
        """feed(), as an iterator."""
        yield from self.feed(data)

    def finish(self) -> list[bytes]:
        """End of data or bus idle: reject the incomplete candidate and parse what is held behind it."""
        out: list[bytes] = []
        while True:
            self._parse(out)
            if not self._buf:
                return out
            self.incomplete += 1
            self._skip(1)
            del self._buf[:1]

    def _skip(self, n: int) -> None:
        """Count n dropped bytes."""
        self.skipped_bytes += n
        if not self._in_garbage:
            self.garbage_runs += 1
            self._in_garbage = True

    def _parse(self, out: list[bytes]) -> None:
        """Append the packets of the held bytes to `out`; keep only the incomplete candidate (if any)."""
        buf = self._buf
        n = len(buf)
        find = buf.find
        i = 0
        with memoryview(buf) as view:
            while i < n:
                # the first header pair at or after i; else a first header byte that ends the data
                start = find(HOST_HEADER, i)
                other = find(GCU_HEADER, i, n if start < 0 else start + 1)
                if other >= 0:
                    start = other
                elif start < 0:
                    start = n - 1 if buf[n - 1] in _FIRST_BYTES else n
                if start > i:
                    self._skip(start - i)
                    i = start
                if n - i < 4:
                    break  # a lone first header byte, or too few bytes for the length: wait
                length = buf[i + 2] | buf[i + 3] << 8
                if not MIN_LENGTH <= length <= MAX_LENGTH:
                    self.bad_lengths += 1
                    self._skip(1)
                    i += 1
                    continue
                if n - i <= ORDER_OFFSET:
                    break
                longest = _LONGEST.get(buf[i + 4] << 1 | (buf[i] == HOST_HEADER[0]))
                if longest is not None and length > longest[buf[i + ORDER_OFFSET]]:
                    self.bad_lengths += 1
                    self._skip(1)
                    i += 1
                    continue
                if n - i < length:
                    break
                if crc_hqx(
                    view[i : i + length], INIT
                ):  # the CRC over the bytes and their CRC field is 0
                    self.crc_errors += 1
                    self._skip(1)
                    i += 1
                    continue
                out.append(bytes(view[i : i + length]))
                i += length
                self._in_garbage = False
                self.packets += 1
        del buf[:i]


_FIRST_BYTES = (HOST_HEADER[0], GCU_HEADER[0])
