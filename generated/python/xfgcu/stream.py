"""A resynchronising stream parser: bytes in, complete CRC-valid packets out.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit.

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
from .packet import GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH

_ORDER = 69
# The longest packet the spec allows for each defined order, per direction.
_MAX_HOST = {
    0x00: 72,  # null
    0x01: 72,  # calibration
    0x03: 72,  # neutral
    0x06: 73,  # osd_coordinate
    0x07: 73,  # image_reverse
    0x08: 73,  # time_zone
    0x10: 72,  # angle_control
    0x11: 72,  # head_lock
    0x12: 72,  # head_follow
    0x13: 72,  # orthoview
    0x14: 72,  # euler_control
    0x15: 84,  # gaze_guide
    0x16: 72,  # gaze_lock
    0x17: 82,  # track
    0x1A: 77,  # click_to_aim
    0x1C: 72,  # fpv
    0x20: 73,  # shutter
    0x21: 73,  # record
    0x22: 73,  # zoom_in
    0x23: 73,  # zoom_out
    0x24: 73,  # zoom_stop
    0x25: 75,  # zoom_to
    0x26: 73,  # focus
    0x2A: 74,  # palette
    0x2B: 74,  # night_vision
    0x30: 82,  # area_temp
    0x31: 78,  # temp_alert
    0x32: 78,  # isotherm
    0x33: 78,  # spot_temp
    0x73: 73,  # osd
    0x74: 73,  # pip
    0x75: 73,  # detection
    0x76: 73,  # digital_zoom
    0x80: 73,  # lighting
    0x81: 73,  # ranging
}
_MAX_GCU = {
    0x00: 72,  # null
    0x01: 73,  # calibration
    0x03: 73,  # neutral
    0x06: 73,  # osd_coordinate
    0x07: 73,  # image_reverse
    0x08: 73,  # time_zone
    0x10: 73,  # angle_control
    0x11: 73,  # head_lock
    0x12: 73,  # head_follow
    0x13: 73,  # orthoview
    0x14: 73,  # euler_control
    0x15: 73,  # gaze_guide
    0x16: 73,  # gaze_lock
    0x17: 73,  # track
    0x1A: 73,  # click_to_aim
    0x1C: 73,  # fpv
    0x20: 73,  # shutter
    0x21: 73,  # record
    0x22: 73,  # zoom_in
    0x23: 73,  # zoom_out
    0x24: 73,  # zoom_stop
    0x25: 73,  # zoom_to
    0x26: 73,  # focus
    0x2A: 73,  # palette
    0x2B: 73,  # night_vision
    0x30: 73,  # area_temp
    0x31: 73,  # temp_alert
    0x32: 73,  # isotherm
    0x33: 73,  # spot_temp
    0x73: 73,  # osd
    0x74: 73,  # pip
    0x75: 73,  # detection
    0x76: 73,  # digital_zoom
    0x80: 73,  # lighting
    0x81: 73,  # ranging
}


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
            if len(buf) <= _ORDER:
                return
            limit = (_MAX_HOST if buf[0] == HOST_HEADER[0] else _MAX_GCU).get(
                buf[_ORDER], MAX_LENGTH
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
