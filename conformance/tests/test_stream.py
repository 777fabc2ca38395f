"""The stream parser: valid packets are recovered from noisy streams, whatever the chunking.

The oracle is the list of valid packets put into the stream, nothing else.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from conformance.harness import Driver, crc_ok, framing, packets

GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]
SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def needs_stream(driver: Driver) -> None:
    ans = driver.one({"op": "stream", "data": ""})
    if not ans.get("ok") and ans.get("error") == "bad_request":
        pytest.skip(f"the {driver.lang} driver has no stream op yet")


def corrupted(packet: bytes, rng: random.Random) -> bytes:
    """The packet with one frame bit flipped (header, length and order intact: only the CRC can reject it)."""
    data = bytearray(packet)
    i = rng.randrange(5, 69)
    data[i] ^= 1 << rng.randrange(8)
    return bytes(data)


def chance_packets(data: bytes, planted: set[int]) -> list[int]:
    """Where `data` holds a CRC-valid packet that was not planted there (an accident of the noise)."""
    headers, length_at, shortest, longest = framing()
    found = []
    for header in headers:
        pos = data.find(header)
        while pos >= 0:
            length = int.from_bytes(data[pos + length_at : pos + length_at + 2], "little")
            whole = pos + length <= len(data)
            if pos not in planted and shortest <= length <= longest and whole and crc_ok(data[pos : pos + length]):
                found.append(pos)
            pos = data.find(header, pos + 1)
    return found


def false_header(rng: random.Random) -> bytes:
    header = rng.choice([b"\xa8\xe5", b"\x8a\x5e"])
    length = rng.choice([72, 73, 82, 257, rng.randrange(0, 65536)])
    return header + length.to_bytes(2, "little") + rng.randbytes(rng.randrange(0, 90))


@st.composite
def noisy_streams(draw: st.DrawFn) -> tuple[bytes, list[bytes], int, list[int]]:
    rng = random.Random(draw(st.integers(0, 2**32)))
    valid: list[bytes] = []
    out = bytearray()
    corrupt = 0
    for _ in range(draw(st.integers(1, 12))):
        kind = rng.randrange(4)
        if kind == 0:
            out += rng.randbytes(rng.randrange(1, 60))
        elif kind == 1:
            out += false_header(rng)
        elif kind == 2:
            out += corrupted(rng.choice(GOLDEN), rng)
            corrupt += 1
        p = rng.choice(GOLDEN)
        valid.append((len(out), p))
        out += p
    # Noise can hold a packet by chance: a false header whose random bytes carry a good CRC
    # (one in 65,536). The oracle is the planted packets, so such a stream is not drawn.
    assume(not chance_packets(bytes(out), {start for start, _ in valid}))
    chunks = []
    left = len(out)
    while left > 0:
        n = rng.choice([1, 2, 3, 7, 64, 100, 257, 1000])
        chunks.append(n)
        left -= n
    return bytes(out), [p for _, p in valid], corrupt, chunks


@SETTINGS
@given(case=noisy_streams())
def test_every_valid_packet_is_recovered_in_order(driver: Driver, case: tuple[bytes, list[bytes], int, list[int]]) -> None:
    needs_stream(driver)
    data, valid, corrupt, chunks = case
    whole = driver.one({"op": "stream", "data": data.hex()})
    chunked = driver.one({"op": "stream", "data": data.hex(), "chunks": chunks})
    bytewise = driver.one({"op": "stream", "data": data.hex(), "chunks": [1] * len(data)})
    assert whole["ok"], whole
    assert whole["frames"] == [p.hex() for p in valid]
    assert chunked == whole and bytewise == whole
    # every byte that is not a valid packet was skipped (the op ends with finish())
    assert whole["skipped_bytes"] == len(data) - sum(len(p) for p in valid)
    assert whole["crc_errors"] >= corrupt


def test_packet_inside_a_rejected_candidate_is_found(driver: Driver) -> None:
    needs_stream(driver)
    # A false header claiming 72 bytes swallows the start of a real packet; after the
    # CRC fails the parser must drop one byte and find the real one.
    real = GOLDEN[5]
    data = b"\xa8\xe5\x48\x00" + b"\x00" * 6 + real
    ans = driver.one({"op": "stream", "data": data.hex()})
    assert ans["frames"] == [real.hex()]
    assert ans["skipped_bytes"] == 10 and ans["crc_errors"] >= 1


def test_back_to_back_packets_and_split_headers(driver: Driver) -> None:
    needs_stream(driver)
    data = b"".join(GOLDEN)
    ans = driver.one({"op": "stream", "data": data.hex(), "chunks": [1, 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144]})
    assert ans == {"ok": True, "frames": [g.hex() for g in GOLDEN], "skipped_bytes": 0, "crc_errors": 0}


def test_garbage_only(driver: Driver) -> None:
    needs_stream(driver)
    rng = random.Random(7)
    data = bytes(b for b in rng.randbytes(5000) if b not in (0xA8, 0x8A))
    ans = driver.one({"op": "stream", "data": data.hex()})
    assert ans == {"ok": True, "frames": [], "skipped_bytes": len(data), "crc_errors": 0}


def test_crc_false_accepts_are_rare(driver: Driver) -> None:
    """Random bodies behind a valid header and length pass the CRC about 1 in 65536 times."""
    needs_stream(driver)
    rng = random.Random(11)
    frames = []
    for _ in range(2000):
        body = b"\xa8\xe5\x48\x00" + rng.randbytes(68)
        frames.append(body)
    ans = driver.one({"op": "stream", "data": b"".join(frames).hex()})
    good = [f for f in frames if crc_ok(f)]
    assert len(ans["frames"]) <= len(good) + 1  # (a frame can also start inside another)


def test_a_long_false_header_holds_packets_until_finish() -> None:
    """A candidate claiming 257 bytes waits for them; finish() (end of data, bus idle) releases what it held."""
    import sys

    from generator.render import ROOT

    sys.path.insert(0, str(ROOT / "generated" / "python"))
    import xfgcu

    parser = xfgcu.StreamParser()
    real = GOLDEN[0]
    # 257 claimed bytes and an undefined order (0x99) at offset 69: nothing rules the candidate out early
    false = b"\x8a\x5e\x01\x01" + bytes(65) + b"\x99"
    assert parser.feed(false + real) == []
    assert parser.pending == len(false) + len(real)
    assert parser.finish() == [real]
    assert parser.incomplete == 1 and parser.skipped_bytes == len(false) and parser.garbage_runs == 1
