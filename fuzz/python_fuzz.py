"""Coverage-guided fuzzing of the generated Python codec with atheris (libFuzzer).

    python fuzz/python_fuzz.py decode|stream [libFuzzer flags, e.g. -max_total_time=60]

decode: any bytes -> decode() either raises a DecodeError or returns a packet
        that encode() turns back into exactly those bytes; where decode() is the C
        decoder of xfgcu._accel, the pure-Python decoder gives the same packet or
        the same error.
stream: the bytes, cut into chunks chosen by the fuzzer, give the same packets
        and counters as the bytes fed whole, and every packet out is CRC-valid.
Anything else (another exception, a lossy round trip) is a crash.
"""

from __future__ import annotations

import binascii
import sys
from collections.abc import Callable
from pathlib import Path

import atheris

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))

with atheris.instrument_imports(include=["xfgcu"]):
    import xfgcu


def _outcome(decode: Callable[[bytes], object], data: bytes) -> object:
    """The packet, or the error's type and message."""
    try:
        return decode(data)
    except xfgcu.DecodeError as e:
        return (type(e), str(e))


def fuzz_decode(data: bytes) -> None:
    packet = _outcome(xfgcu.decode, data)
    if xfgcu.codec.ACCELERATED and packet != _outcome(xfgcu.codec.decode_python, data):
        raise AssertionError(f"the C and the pure-Python decoder differ: {data.hex()}")
    if isinstance(packet, tuple):
        return
    if xfgcu.encode(packet) != data:
        raise AssertionError(f"lossy round trip: {data.hex()}")


def fuzz_stream(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    sizes = [fdp.ConsumeIntInRange(0, 300) for _ in range(fdp.ConsumeIntInRange(0, 16))]
    body = fdp.ConsumeBytes(fdp.remaining_bytes())
    whole = xfgcu.StreamParser()
    expected = whole.feed(body) + whole.finish()
    chunked = xfgcu.StreamParser()
    got: list[bytes] = []
    pos = 0
    for n in sizes:
        got += chunked.feed(body[pos : pos + n])
        pos += n
    got += chunked.feed(body[pos:]) + chunked.finish()
    if got != expected or chunked.skipped_bytes != whole.skipped_bytes or chunked.crc_errors != whole.crc_errors:
        raise AssertionError(f"chunking changed the result: {body.hex()} {sizes}")
    for p in got:
        if binascii.crc_hqx(p[:-2], 0) != int.from_bytes(p[-2:], "big"):
            raise AssertionError(f"a packet with a bad CRC came out: {p.hex()}")
    if sum(len(p) for p in got) + whole.skipped_bytes != len(body):
        raise AssertionError("bytes were lost or invented")


TARGETS = {"decode": fuzz_decode, "stream": fuzz_stream}

if __name__ == "__main__":
    target = TARGETS[sys.argv[1]]
    atheris.Setup([sys.argv[0], *sys.argv[2:]], target)
    atheris.Fuzz()
