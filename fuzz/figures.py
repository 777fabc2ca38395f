"""Reliability figures for docs/reliability.md: stream recovery in every language, CRC false accepts.

    python fuzz/figures.py [--streams N] [--candidates N]

Stream recovery: N noisy streams (golden packets between random garbage, false
headers and corrupted frames), fed to every driver in random chunkings; counts
the valid packets put in and recovered. False accepts: random bodies behind a
valid header and length field, checked with the CRC, against the expected
1/65536.
"""

from __future__ import annotations

import argparse
import binascii
import os
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from conformance.harness import Driver, languages, packets  # noqa: E402

GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]


def noisy(rng: random.Random) -> tuple[bytes, list[bytes]]:
    out, valid = bytearray(), []
    for _ in range(rng.randrange(1, 20)):
        kind = rng.randrange(4)
        if kind == 0:
            out += rng.randbytes(rng.randrange(1, 200))
        elif kind == 1:
            out += (
                rng.choice([b"\xa8\xe5", b"\x8a\x5e"])
                + rng.randrange(0, 65536).to_bytes(2, "little")
                + rng.randbytes(rng.randrange(0, 100))
            )
        elif kind == 2:
            bad = bytearray(rng.choice(GOLDEN))
            bad[rng.randrange(5, 69)] ^= 1 << rng.randrange(8)
            out += bad
        p = rng.choice(GOLDEN)
        valid.append(p)
        out += p
    return bytes(out), valid


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--streams", type=int, default=500)
    ap.add_argument("--candidates", type=int, default=2_000_000)
    args = ap.parse_args()
    rng = random.Random(2026)
    cases = [noisy(rng) for _ in range(args.streams)]
    total_in = sum(len(v) for _, v in cases)
    total_bytes = sum(len(d) for d, _ in cases)
    for lang in languages():
        d = Driver(lang)
        reqs = []
        for data, _ in cases:
            left, chunks = len(data), []
            while left > 0:
                n = rng.choice([1, 3, 16, 64, 257, 1000])
                chunks.append(n)
                left -= n
            reqs.append({"op": "stream", "data": data.hex(), "chunks": chunks})
        answers = d.ask(reqs)
        d.close()
        recovered = sum(a["frames"] == [p.hex() for p in v] for a, (_, v) in zip(answers, cases, strict=True))
        frames = sum(len(a["frames"]) for a in answers)
        skipped = sum(a["skipped_bytes"] for a in answers)
        print(
            f"stream {lang}: {args.streams} streams, {total_bytes} bytes, {total_in} valid packets in, {frames} out, "
            f"{recovered}/{args.streams} streams exactly recovered, {skipped} bytes skipped"
        )
    accepted = 0
    header = b"\xa8\xe5\x48\x00"
    blob = os.urandom(68 * args.candidates)
    for i in range(args.candidates):
        body = header + blob[68 * i : 68 * i + 68]
        if binascii.crc_hqx(body[:-2], 0) == int.from_bytes(body[-2:], "big"):
            accepted += 1
    expected = args.candidates / 65536
    print(
        f"false accepts: {accepted} of {args.candidates} random 72-byte candidates ({accepted / args.candidates:.3e}); "
        f"expected {expected:.1f} ({1 / 65536:.3e})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
