"""The C stream parser agrees with xfgcu.StreamParser on every output and every counter.

conformance/tests/test_stream.py checks recovery through the drivers, which report
frames, skipped_bytes and crc_errors only. This runs build/c/stream_tool (the C
parser with all its counters, built by `make c-test`) and the Python parser on
thousands of hostile streams, in many chunkings: packets of both protocol
versions, false headers whose length field sits exactly at, just above and just
below the longest the spec allows for their (version, direction, order), runs of
header bytes, corrupted and truncated packets, packets that start inside rejected
candidates, and a candidate left incomplete at the end. Frames, packets,
skipped_bytes, garbage_runs, crc_errors, bad_lengths, incomplete and the bytes
pending before finish() must all be equal.

Run directly (`python tests/c/test_c_stream_matches_python.py`) it prints the numbers.
"""

from __future__ import annotations

import binascii
import random
import subprocess
import sys
from pathlib import Path

import pytest

from conformance.harness import ROOT, packets

sys.path.insert(0, str(ROOT / "generated" / "python"))
import xfgcu  # noqa: E402
from xfgcu import stream as pystream  # noqa: E402

TOOL = ROOT / "build" / "c" / "stream_tool"
GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]
SEED = 20250105


def recrc(data: bytes | bytearray) -> bytes:
    out = bytearray(data)
    out[-2:] = binascii.crc_hqx(bytes(out[:-2]), 0).to_bytes(2, "big")
    return bytes(out)


def as_version(packet: bytes, version: int) -> bytes:
    data = bytearray(packet)
    data[4] = version
    return recrc(data)


VALID = GOLDEN + [as_version(g, 1) for g in GOLDEN]


def false_candidate(rng: random.Random) -> bytes:
    """A header pair, a length field near a limit, and a version and order that pick the limit."""
    header = rng.choice([b"\xa8\xe5", b"\x8a\x5e"])
    version = rng.choice([1, 2, 2, 0, 3, rng.randrange(256)])
    limits = pystream._LIMITS.get((version, header[0] == 0xA8), {})
    order = rng.choice([*limits, rng.randrange(256)]) if limits else rng.randrange(256)
    limit = limits.get(order, 257)
    length = rng.choice([limit, limit + 1, limit - 1, 71, 72, 73, 257, 258, rng.randrange(65536)])
    body = bytearray(rng.randbytes(max(length, 70) + 2))
    body[0:2] = header
    body[2:4] = (length % 65536).to_bytes(2, "little")
    body[4] = version
    body[69] = order
    if rng.random() < 0.5 and 72 <= length <= len(body):
        body = bytearray(recrc(body[:length])) + body[length:]  # a valid CRC: accepted unless the length is impossible
    return bytes(body[: rng.randrange(0, len(body) + 1)] if rng.random() < 0.3 else body)


def piece(rng: random.Random) -> bytes:
    kind = rng.randrange(9)
    if kind == 0:
        return rng.randbytes(rng.randrange(1, 80))
    if kind == 1:
        return false_candidate(rng)
    if kind == 2:  # a corrupted packet: one bit of the frames flipped
        data = bytearray(rng.choice(VALID))
        data[rng.randrange(5, len(data))] ^= 1 << rng.randrange(8)
        return bytes(data)
    if kind == 3:  # a truncated packet
        p = rng.choice(VALID)
        return p[: rng.randrange(1, len(p))]
    if kind == 4:  # runs of header bytes
        return bytes(rng.choice([0xA8, 0xE5, 0x8A, 0x5E]) for _ in range(rng.randrange(1, 8)))
    if kind == 5:  # a false header that swallows the start of a real packet
        return b"\xa8\xe5" + rng.choice([b"\x48\x00", b"\x49\x00", b"\x01\x01"]) + bytes(rng.randrange(0, 8))
    return rng.choice(VALID)


def stream(rng: random.Random) -> bytes:
    return b"".join(piece(rng) for _ in range(rng.randrange(1, 16)))


def chunkings(data: bytes, rng: random.Random) -> list[list[int]]:
    out: list[list[int]] = [[], [1] * len(data)]
    for _ in range(2):
        sizes, left = [], len(data)
        while left > 0:
            n = rng.choice([0, 1, 2, 3, 4, 5, 69, 70, 71, 72, 100, 256, 257, 258, 1000, rng.randrange(1, 300)])
            sizes.append(n)
            left -= n
        out.append(sizes)
    return out


def python(data: bytes, chunks: list[int]) -> str:
    parser = xfgcu.StreamParser()
    frames: list[bytes] = []
    pos = 0
    for n in chunks:
        frames += parser.feed(data[pos : pos + n])
        pos += n
    frames += parser.feed(data[pos:])
    pending = parser.pending
    frames += parser.finish()
    counters = (
        parser.packets,
        parser.skipped_bytes,
        parser.garbage_runs,
        parser.crc_errors,
        parser.bad_lengths,
        parser.incomplete,
        pending,
    )
    return " ".join(["/".join(f.hex() for f in frames) or "-", *map(str, counters)])


def cases() -> list[tuple[bytes, list[int]]]:
    rng = random.Random(SEED)
    out: list[tuple[bytes, list[int]]] = []
    for _ in range(1000):
        data = stream(rng)
        out += [(data, c) for c in chunkings(data, rng)]
    # the README's cases: a long false header held until finish, a packet inside a rejected candidate
    false = b"\x8a\x5e\x01\x01" + bytes(65) + b"\x99"
    out.append((false + GOLDEN[0], []))
    out.append((b"\xa8\xe5\x48\x00" + bytes(6) + GOLDEN[5], [1, 1, 1]))
    out.append((b"".join(VALID), []))
    out.append((b"", []))
    return out


def compare(tool: Path = TOOL) -> tuple[int, list[str]]:
    todo = cases()
    lines = "".join(f"{data.hex()} {','.join(map(str, chunks))}\n" for data, chunks in todo)
    done = subprocess.run([str(tool)], input=lines, capture_output=True, text=True, check=True)
    got = done.stdout.splitlines()
    assert len(got) == len(todo), (len(got), len(todo))
    diffs = []
    for (data, chunks), c in zip(todo, got, strict=True):
        want = python(data, chunks)
        if c != want:
            diffs.append(f"{data.hex()} chunks={chunks}\n  c:      {c[-80:]}\n  python: {want[-80:]}")
    return len(todo), diffs


@pytest.mark.skipif(not TOOL.exists(), reason="build/c/stream_tool is not built (make c-test)")
def test_c_stream_parser_matches_python() -> None:
    count, diffs = compare()
    assert count > 4000
    assert not diffs, "\n".join(diffs[:10])


if __name__ == "__main__":
    n, d = compare()
    print(f"{n} streams compared, {len(d)} differ")
    for line in d[:10]:
        print(line)
