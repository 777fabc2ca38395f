"""The benchmark's baselines decode and encode the golden packets like xfgcu (so the comparison is fair)."""

from __future__ import annotations

import random
import sys
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))

import python_bench  # noqa: E402
import python_handwritten  # noqa: E402
import xfgcu  # noqa: E402

from conformance.harness import seal  # noqa: E402


def test_python_baselines_agree_with_the_codec() -> None:
    python_bench.verify()


def _with_crc(body: bytearray) -> bytes:
    """`body` with its length field set for a CRC field after it, and that CRC."""
    n = len(body) + 2
    body[2], body[3] = n & 0xFF, n >> 8
    return seal(body)


def _mutants(rng: random.Random) -> list[bytes]:
    """CRC-valid variants of the golden packets: other orders, parameter bytes, sizes, versions and headers."""
    out = []
    for data in python_bench.GOLDEN:
        for _ in range(60):
            body = bytearray(data[:-2])
            kind = rng.randrange(5)
            if kind == 0:
                body[69] = rng.choice((rng.randrange(256), *python_handwritten._P, *python_handwritten._NO_PARAM_ORDERS))
            elif kind == 1 and len(body) > 70:
                for _ in range(rng.randrange(1, 4)):
                    body[rng.randrange(70, len(body))] = rng.choice((0, 1, 2, 3, 0x10, 0x27, 0xFF, rng.randrange(256)))
            elif kind == 2:
                del body[70:]
                body += bytes(rng.randrange(256) for _ in range(rng.choice((0, 1, 2, 3, 5, 6, 10, 12, 13))))
            elif kind == 3:
                body[4] = rng.choice((0, 1, 2, 3))
            else:
                body[1] = rng.choice((0xE5, 0x5E, rng.randrange(256)))
            out.append(_with_crc(body))
    return out


def _accepts(decode: Callable[[bytes], object], data: bytes) -> bool:
    try:
        decode(data)
    except ValueError:
        return False
    return True


def test_handwritten_baseline_accepts_exactly_what_the_codec_accepts() -> None:
    """The hand-written decoder is as careful as ours, so the benchmark times the same work."""
    mutants = _mutants(random.Random(7))
    accepted = 0
    for data in mutants:
        ours = _accepts(xfgcu.v0_2.decode, data)  # the baseline reads V0.2 only
        assert _accepts(python_handwritten.handwritten_decode, data) == ours, data.hex()
        if ours:
            accepted += 1
            back = python_handwritten.handwritten_encode(python_handwritten.handwritten_decode(data))
            assert back == data, data.hex()
    # both outcomes are exercised, or the test shows nothing
    assert 500 < accepted < len(mutants) - 500, (accepted, len(mutants))
