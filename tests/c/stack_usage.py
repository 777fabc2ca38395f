"""Worst-case stack of the C codec's public functions, from GCC's call graph (-fcallgraph-info=su).

    python tests/c/stack_usage.py LIMIT FILE.ci [FILE.ci ...]

GCC writes, for each object, every function's frame size ("N bytes (static)") and
every call it makes. A public function's worst case is its frame plus the worst case
of the deepest function it calls, all the way down. The check fails, naming the
function, when a frame is not static (alloca or a variable-length array), when the
graph has a cycle (recursion), when a call is indirect (through a pointer, which the
graph cannot follow), or when a worst case exceeds LIMIT bytes. Functions of the C
library or libgcc (memchr, __aeabi_ldivmod) have no frame in the graph: they are
listed beside the functions that reach them.
"""

from __future__ import annotations

import re
import sys
from functools import cache
from pathlib import Path

NODE = re.compile(r'^node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)")
# The entry points a firmware calls, in the order the README lists them.
SHOWN = ("gcu_decode", "gcu_encode_host", "gcu_encode_gcu", "gcu_stream_next", "gcu_stream_finish", "gcu_crc16", "gcu_time2gps")


def load(files: list[Path]) -> tuple[dict[str, tuple[int, str] | None], dict[str, set[str]]]:
    """(function -> (frame bytes, kind) or None for one outside the codec, caller -> callees)."""
    frames: dict[str, tuple[int, str] | None] = {}
    calls: dict[str, set[str]] = {}
    for path in files:
        for line in path.read_text(encoding="utf-8").splitlines():
            node = NODE.match(line)
            if node:
                found = FRAME.search(node[2])
                frames[node[1]] = (int(found[1]), found[2]) if found else frames.get(node[1])
                continue
            edge = EDGE.match(line)
            if edge:
                calls.setdefault(edge[1], set()).add(edge[2])
    return frames, calls


def analyse(
    frames: dict[str, tuple[int, str] | None], calls: dict[str, set[str]]
) -> tuple[dict[str, tuple[int, frozenset[str]]], list[str]]:
    """Each function's (worst-case stack, outside functions it reaches), and the problems found."""
    problems: list[str] = []
    visiting: set[str] = set()

    @cache
    def worst(name: str) -> tuple[int, frozenset[str]]:
        frame = frames.get(name)
        if frame is None:
            return 0, frozenset((name,))
        size, kind = frame
        if kind != "static":
            problems.append(f"{name}: its frame is {kind}, not static")
        if name in visiting:
            problems.append(f"{name}: recursion")
            return size, frozenset()
        visiting.add(name)
        deepest, outside = 0, frozenset[str]()
        for callee in sorted(calls.get(name, ())):
            if "indirect" in callee:
                problems.append(f"{name}: an indirect call, which the call graph cannot follow")
                continue
            depth, reached = worst(callee)
            deepest = max(deepest, depth)
            outside |= reached
        visiting.discard(name)
        return size + deepest, outside

    public = sorted(n for n in frames if ":" not in n and frames[n] is not None)  # static functions are titled file:name
    return {n: worst(n) for n in public}, problems


def main(argv: list[str]) -> int:
    limit, files = int(argv[0]), [Path(a) for a in argv[1:]]
    frames, calls = load(files)
    result, problems = analyse(frames, calls)
    if not result:
        problems.append("no public function in the call graph")
    for name, (depth, _) in result.items():
        if depth > limit:
            problems.append(f"{name}: {depth} bytes of stack, over the limit of {limit}")
    heaviest = max(result, key=lambda n: result[n][0]) if result else ""
    for name in [n for n in SHOWN if n in result] + ([heaviest] if heaviest not in SHOWN else []):
        depth, outside = result[name]
        extra = f" + {', '.join(sorted(outside))}" if outside else ""
        print(f"  {name:<20} {depth:>4} bytes{extra}")
    for p in problems:
        print(f"stack check: {p}", file=sys.stderr)
    if problems:
        return 1
    print(f"  every public function: at most {result[heaviest][0]} bytes ({heaviest}); no recursion, no dynamic frame, no indirect call")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
