"""The child that bench/python_bench.py runs under callgrind: ROUNDS decodes of every packet.

    python bench/python_icount.py ours|handwritten ROUNDS HEX_FILE

HEX_FILE holds the golden packets, one in hex per line. The child imports only
xfgcu and the hand-written baseline (no YAML, no construct), so that its
start-up, which python_bench.py subtracts, stays small and steady.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))
sys.path.insert(0, str(ROOT / "bench"))

import python_handwritten  # noqa: E402
import xfgcu  # noqa: E402


def main() -> int:
    name, rounds, hex_file = sys.argv[1], int(sys.argv[2]), Path(sys.argv[3])
    decode = {"ours": xfgcu.decode, "handwritten": python_handwritten.handwritten_decode}[name]
    packets = [bytes.fromhex(line) for line in hex_file.read_text(encoding="utf-8").split()]
    for _ in range(rounds):
        for data in packets:
            decode(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
