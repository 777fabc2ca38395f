"""CRC-valid mutants of the golden packets, for the baselines' accept/reject tests.

    python bench/mutants.py OUT_FILE [SEED]     writes them in hex, one a line

Each mutant is a golden packet with another order, changed parameter bytes, another
parameter size, another version byte or another second header byte, and its length
field and CRC made right again, so that every check after the CRC is exercised.
tests/test_bench_baselines.py runs the Python, C and Rust baselines over the same
mutants as the generated codecs and requires the same accept/reject on every one.
"""

from __future__ import annotations

import binascii
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Orders the mutants pick from besides random ones: every order V0.2 defines, with and without parameters.
_ORDERS = (0x00, 0x01, 0x03, 0x06, 0x07, 0x08, 0x10, 0x11, 0x12, 0x13, 0x14, 0x15, 0x16, 0x17, 0x1A, 0x1C)
_ORDERS += (0x20, 0x21, 0x22, 0x23, 0x24, 0x25, 0x26, 0x2A, 0x2B, 0x30, 0x31, 0x32, 0x33)
_ORDERS += (0x73, 0x74, 0x75, 0x76, 0x80, 0x81)


def golden() -> list[bytes]:
    """The golden packets: every `hex:` line of conformance/vectors/packets.yaml."""
    text = (ROOT / "conformance" / "vectors" / "packets.yaml").read_text(encoding="utf-8")
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("hex:"):
            out.append(bytes.fromhex(line[4:].strip().strip("\"'")))
    return out


def _with_crc(body: bytearray) -> bytes:
    """`body` with its length field set for a CRC field after it, and that CRC."""
    n = len(body) + 2
    body[2], body[3] = n & 0xFF, n >> 8
    return bytes(body) + binascii.crc_hqx(bytes(body), 0).to_bytes(2, "big")


def mutants(rng: random.Random, packets: list[bytes] | None = None, per_packet: int = 60) -> list[bytes]:
    """CRC-valid variants of the golden packets: other orders, parameter bytes, sizes, versions and headers."""
    out = []
    for data in golden() if packets is None else packets:
        for _ in range(per_packet):
            body = bytearray(data[:-2])
            kind = rng.randrange(5)
            if kind == 0:
                body[69] = rng.choice((rng.randrange(256), *_ORDERS))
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


def main() -> int:
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    lines = "".join(m.hex() + "\n" for m in mutants(random.Random(seed)))
    Path(sys.argv[1]).write_text(lines, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
