"""The child that bench/python_bench.py runs under callgrind: ROUNDS decodes (or encodes) of every packet.

    python bench/python_icount.py ours|ourspure|handwritten|typedfloor|ours-encode|handwritten-encode ROUNDS HEX_FILE

The -encode names encode the packets, decoded once before the rounds, back to bytes;
ours is xfgcu.decode (with its C decoder where xfgcu._accel is built), ourspure
xfgcu.codec.decode_python, typedfloor bench/python_typed_floor.py's decoder.

HEX_FILE holds the golden packets, one in hex per line. The child imports only
xfgcu and the hand-written baseline (no YAML, no construct), so that its
start-up, which python_bench.py subtracts, stays small and steady.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))
sys.path.insert(0, str(ROOT / "bench"))

import python_handwritten  # noqa: E402
import python_typed_floor  # noqa: E402
import xfgcu  # noqa: E402


def main() -> int:
    name, rounds, hex_file = sys.argv[1], int(sys.argv[2]), Path(sys.argv[3])
    decoders = {
        "ours": xfgcu.decode,
        "ourspure": xfgcu.codec.decode_python,
        "handwritten": python_handwritten.handwritten_decode,
        "typedfloor": python_typed_floor.typed_floor_decode,
    }
    encoders = {"ours": xfgcu.encode, "handwritten": python_handwritten.handwritten_encode}
    who, _, what = name.partition("-")
    packets: list[Any] = [bytes.fromhex(line) for line in hex_file.read_text(encoding="utf-8").split()]
    run = decoders[who]
    if what == "encode":
        packets = [run(data) for data in packets]
        run = encoders[who]
    for _ in range(rounds):
        for item in packets:
            run(item)
    return 0


if __name__ == "__main__":
    sys.exit(main())
