"""The child that bench/python_bench.py runs once under callgrind: decodes (or encodes) of every golden packet, for each NAME.

    python bench/python_icount.py HEX_FILE ROUNDS_A ROUNDS_B NAME [NAME ...]

NAME is ours, ourspure, handwritten, typedfloor, ours-encode or handwritten-encode.
ours is xfgcu.decode (with its C decoder where xfgcu._accel is built), ourspure
xfgcu.codec.decode_python, typedfloor bench/python_typed_floor.py's decoder; the
-encode names encode the packets, decoded once before their rounds, back to bytes.

For each NAME in turn, ROUNDS_A and then ROUNDS_B rounds over the packets, each
run of rounds between two calls of os.getpid(). The parent runs valgrind with
--dump-before=getpid, so that every run of rounds is a callgrind dump of its own:
four dumps per NAME, in order (what came before, ROUNDS_A, the gap between,
ROUNDS_B). Nothing else here calls getpid. One interpreter start-up under
callgrind serves every count (each costs some 6 s of CPU there).

HEX_FILE holds the golden packets, one in hex per line. The child imports only
xfgcu and the hand-written baseline (no YAML, no construct).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))
sys.path.insert(0, str(ROOT / "bench"))

import python_handwritten  # noqa: E402
import python_typed_floor  # noqa: E402
import xfgcu  # noqa: E402


def rounds(run: Callable[[Any], object], items: list[Any], n: int) -> None:
    """n rounds of run over items, between two dumps."""
    os.getpid()
    for _ in range(n):
        for item in items:
            run(item)
    os.getpid()


def main() -> int:
    hex_file, rounds_a, rounds_b, names = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
    decoders = {
        "ours": xfgcu.decode,
        "ourspure": xfgcu.codec.decode_python,
        "handwritten": python_handwritten.handwritten_decode,
        "typedfloor": python_typed_floor.typed_floor_decode,
    }
    encoders = {"ours": xfgcu.encode, "handwritten": python_handwritten.handwritten_encode}
    golden = [bytes.fromhex(line) for line in hex_file.read_text(encoding="utf-8").split()]
    for name in names:
        who, _, what = name.partition("-")
        run: Callable[[Any], object] = decoders[who]
        items: list[Any] = golden
        if what == "encode":
            items = [run(data) for data in golden]
            run = encoders[who]
        rounds(run, items, rounds_a)
        rounds(run, items, rounds_b)
    return 0


if __name__ == "__main__":
    sys.exit(main())
