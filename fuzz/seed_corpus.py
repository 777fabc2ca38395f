"""Write a seed corpus from the conformance vectors: every golden packet, and a noisy stream of them."""

from __future__ import annotations

import binascii
import random
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def main(out: str) -> int:
    vectors = yaml.safe_load((ROOT / "conformance" / "vectors" / "packets.yaml").read_text(encoding="utf-8"))["vectors"]
    golden = [bytes.fromhex(v["hex"]) for v in vectors]
    target = Path(out)
    target.mkdir(parents=True, exist_ok=True)
    for v, data in zip(vectors, golden, strict=True):
        (target / v["id"]).write_bytes(data)
    for v, data in zip(vectors, golden, strict=True):
        v01 = bytearray(data)  # the same packet as protocol V0.1 (version byte 1, CRC fixed)
        v01[4] = 1
        v01[-2:] = binascii.crc_hqx(bytes(v01[:-2]), 0).to_bytes(2, "big")
        (target / f"{v['id']}-v0.1").write_bytes(bytes(v01))
    rng = random.Random(5)
    noisy = b"".join(rng.randbytes(rng.randrange(0, 40)) + p for p in golden[:12])
    (target / "noisy-stream").write_bytes(noisy)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
