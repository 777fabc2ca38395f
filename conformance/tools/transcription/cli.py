"""The command line of conformance/tools/transcribe.py: search, emit, check."""

import argparse
import os
import sys
from collections.abc import Sequence

from . import crc_vectors, gps_time
from .check import check
from .layout import decode, structural_problems
from .packets import build_packet_vectors, compare_expect, emit_packets
from .seed import SEED_ENV, SEED_RELATIVE, SeedMissing, load_source

# The committed vector files.
VECTORS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "vectors"))
# The files emit writes and check reads, in that directory.
VECTOR_FILES = ("packets.yaml", "crc.yaml", "gps_time.yaml")


def cmd_search(seed: str | None) -> None:
    vectors, report = build_packet_vectors(load_source(seed))
    for v in vectors:
        print(f"{v['id']:<45} {v['hex']}")
    print()
    for vid, fixes, unique, trivial in report:
        print("{}{}\n    {}\n    {}".format("" if trivial else "* ", vid, fixes, unique))


def cmd_emit(seed: str | None, vectors_dir: str) -> None:
    vectors, _ = build_packet_vectors(load_source(seed))
    for v in vectors:
        hex_text = v.get("hex")
        if hex_text:
            pkt = bytes.fromhex(hex_text)
            assert not structural_problems(pkt), (v["id"], structural_problems(pkt))
            bad = compare_expect(v["expect"], decode(pkt))
            assert not bad, (v["id"], bad)
    texts = (emit_packets(vectors), crc_vectors.render(vectors), gps_time.render())
    os.makedirs(vectors_dir, exist_ok=True)
    for name, text in zip(VECTOR_FILES, texts, strict=True):
        with open(os.path.join(vectors_dir, name), "w", encoding="utf-8") as f:
            f.write(text)
    print(f"wrote {len(vectors)} packet vectors to {vectors_dir}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="transcribe.py",
        description="Transcribe the example packets of the vendor document (OCR) into CRC-verified conformance vectors.",
    )
    parser.add_argument(
        "command",
        nargs="?",
        default="search",
        choices=("search", "emit", "check"),
        help="search: print the reconstruction of every example packet (the default); "
        "emit: (re)write the vector files; check: validate them (needs no seed)",
    )
    parser.add_argument(
        "--seed",
        metavar="PATH",
        help=f"the OCR text of the vendor document (default: ${SEED_ENV}, else {SEED_RELATIVE} relative to the project root)",
    )
    parser.add_argument(
        "--vectors",
        metavar="DIR",
        default=VECTORS,
        help="the directory emit writes and check reads (default: conformance/vectors)",
    )
    args = parser.parse_args(argv)
    vectors_dir = os.path.normpath(os.path.abspath(args.vectors))
    try:
        if args.command == "search":
            cmd_search(args.seed)
        elif args.command == "emit":
            cmd_emit(args.seed, vectors_dir)
        else:
            return check(vectors_dir)
    except SeedMissing as e:
        print(f"transcribe.py: {e}", file=sys.stderr)
        return 2
    return 0
