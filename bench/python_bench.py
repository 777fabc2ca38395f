"""Python benchmark: xfgcu against construct and a hand-written struct codec.

xfgcu.decode is the C decoder of xfgcu._accel where that module is built (make bench builds it:
mk/python-accel.mk); the python-decode-pure rows time xfgcu.codec.decode_python, the decoder
that runs without it.

Every baseline is first checked against the conformance vectors (same fields,
CRC checked, byte-identical re-encode). Then each pair is timed in this one
process, interleaved, and the median of the repeats is kept. Prints a table and
writes its part of bench/results.json (see bench/run.py). With
--instructions-only it prints only the callgrind instruction counts, timing nothing.
"""

from __future__ import annotations

import json
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))
sys.path.insert(0, str(ROOT / "bench"))

import python_baselines as base  # noqa: E402
import xfgcu  # noqa: E402
import yaml  # noqa: E402
from python_handwritten import FindScanner  # noqa: E402
from python_typed_floor import typed_floor_decode  # noqa: E402
from xfgcu.codec import ACCELERATED, decode_python  # noqa: E402
from xfgcu.stream import _LIMITS as _STREAM_LIMITS  # noqa: E402

GOLDEN = [bytes.fromhex(v["hex"]) for v in yaml.safe_load((ROOT / "conformance" / "vectors" / "packets.yaml").read_text())["vectors"]]


def verify() -> None:
    """The baselines decode the same values as xfgcu and re-encode the same bytes."""
    for data in GOLDEN:
        ours = xfgcu.to_dict(xfgcu.decode(data))
        c = base.construct_decode(data)
        assert base.construct_encode(c) == data
        h = base.handwritten_decode(data)
        assert base.handwritten_encode(h) == data
        main = ours["main"]
        for key, value in main.items():
            got = c.main[key]
            if isinstance(value, dict):
                assert {k: int(got[k]) for k in value} == value, key
            elif isinstance(value, str):
                assert got.hex() == value, key
            else:
                assert got == value, key
        assert len(h[1]) == len(main)
        if ours["command"] and "params" in ours and ours["params"]:
            assert {k: c.params[k] for k in ours["params"]} == ours["params"]
        corrupted = data[:-1] + bytes([data[-1] ^ 1])
        for decode in (xfgcu.decode, decode_python, base.construct_decode, base.handwritten_decode):
            try:
                decode(corrupted)
            except ValueError:
                continue
            raise AssertionError(f"{decode.__name__} accepted a bad CRC")


def _field_readers() -> tuple[Callable[[bytes], Any], Callable[[bytes], Any]]:
    """Decoders that also read every decoded value once, ours by attribute and the baseline by index.

    Each side reads its frames, sub frames and parameters through one C-level getter per shape
    (operator.attrgetter of every field name; operator.itemgetter of every tuple index), so that
    the reading costs the same on both sides and the figure counts whatever a decoder left to
    first access.
    """
    from dataclasses import fields
    from operator import attrgetter, itemgetter

    from xfgcu.v0_2 import commands as v0_2_commands
    from xfgcu.v0_2 import frames as v0_2_frames

    frame_classes = (v0_2_frames.HostMain, v0_2_frames.HostSub, v0_2_frames.GcuMain, v0_2_frames.GcuSub)
    getters: dict[type, Callable[[Any], Any]] = {cls: attrgetter(*(f[0] for f in cls.FIELDS)) for cls in frame_classes}
    for cls in (*v0_2_commands.COMMANDS.values(), v0_2_commands.UnknownCommand, v0_2_commands.Feedback):
        names = [f.name for f in fields(cls)]
        getters[cls] = attrgetter(*names) if names else (lambda _c: None)
    by_index = {n: itemgetter(*range(n)) for n in range(2, 16)}

    def ours(data: bytes) -> Any:
        p = xfgcu.decode(data)
        getters[p.main.__class__](p.main)
        if p.sub is not None:
            getters[p.sub.__class__](p.sub)
        c = p.command if p.__class__ is xfgcu.HostPacket else p.feedback
        getters[c.__class__](c)
        return p.version

    def hand(data: bytes) -> Any:
        p = base.handwritten_decode(data)
        by_index[len(p[1])](p[1])
        if p[2] is not None:
            by_index[len(p[2])](p[2])
        if p[4].__class__ is tuple and len(p[4]) > 1:
            by_index[len(p[4])](p[4])
        return p[3]

    return ours, hand


# Every sample is this process's CPU time, not wall time. A sample lasts a few
# milliseconds, about one scheduler tick: on a shared machine a run that is
# preempted once reads 2-3 times slower in wall time while its CPU time does not
# move (issue 18: StreamParser's 50%-garbage runs read 28 MB/s instead of 74
# whenever the median of its 9 runs fell on preempted ones, with the CPU time of
# the same runs unchanged and no garbage collection in them).
_clock = time.process_time_ns


def per_packet_ns(fn: Callable[[Any], Any], items: list[Any], loops: int) -> float:
    start = _clock()
    for _ in range(loops):
        for item in items:
            fn(item)
    return (_clock() - start) / (loops * len(items))


def compare(pairs: dict[str, tuple[Callable[[Any], Any], list[Any]]], repeats: int, loops: int) -> dict[str, float]:
    """Median ns per packet of each entry, the entries interleaved in every repeat."""
    samples: dict[str, list[float]] = {k: [] for k in pairs}
    names = list(pairs)
    for r in range(repeats):
        random.Random(r).shuffle(names)
        for name in names:
            fn, items = pairs[name]
            # construct takes some 30 times longer: one pass over the packets is a long enough sample
            samples[name].append(per_packet_ns(fn, items, 1 if name.startswith("construct") else loops))
    return {k: statistics.median(v) for k, v in samples.items()}


# The callgrind counts: name in bench/python_icount.py, key in bench/results.json
_COUNTED = {
    "ours": "python-decode-instructions-ours",
    "ours-encode": "python-encode-instructions-ours",
    "handwritten": "python-decode-instructions-handwritten",
    "handwritten-encode": "python-encode-instructions-handwritten",
    "ourspure": "python-decode-instructions-ours-pure",
    "typedfloor": "python-decode-instructions-typed-floor",
}


def instruction_counts() -> dict[str, float]:
    """Instructions per golden-packet decode (or encode) under callgrind, stable where times are not; no timing.

    One run of bench/python_icount.py under valgrind, with a callgrind dump at every
    call of getpid: for each workload, 10 and then 60 rounds over the golden packets,
    each a dump of its own. Their difference leaves out what a run of rounds costs once
    (the calls around it). A workload counts about 1% more or less depending on what ran
    before it in the process (the allocator's and the caches' state), so the workloads
    run in order and then in reverse, and each figure is the mean of its two. Empty
    without valgrind.
    """
    if shutil.which("valgrind") is None:
        return {}
    a, b = 10, 60
    with tempfile.TemporaryDirectory() as tmp:
        hex_file = Path(tmp) / "golden.hex"
        hex_file.write_text("".join(data.hex() + "\n" for data in GOLDEN), encoding="utf-8")
        out = Path(tmp) / "cg.out"
        names = [*_COUNTED, *reversed(_COUNTED)]
        child = [sys.executable, str(ROOT / "bench" / "python_icount.py"), str(hex_file), str(a), str(b), *names]
        subprocess.run(
            ["valgrind", "--tool=callgrind", "--dump-before=getpid", f"--callgrind-out-file={out}", *child],
            capture_output=True,
            text=True,
            check=True,
        )
        # cg.out.1, cg.out.2, ...: one per getpid call, each what ran since the one before
        dumps = sorted(Path(tmp).glob("cg.out.*"), key=lambda p: int(p.suffix[1:]))
        if len(dumps) != 4 * len(names):
            raise RuntimeError(f"{len(dumps)} callgrind dumps, expected {4 * len(names)}: is getpid called elsewhere?")
        totals = []
        for dump in dumps:
            found = re.search(r"^summary: (\d+)$", dump.read_text(encoding="utf-8"), re.MULTILINE)
            if found is None:
                raise RuntimeError(f"no callgrind summary in {dump.name}")
            totals.append(int(found.group(1)))
    # per run of a workload: [before, rounds a, gap, rounds b]
    counts: dict[str, list[float]] = {}
    for k, name in enumerate(names):
        counts.setdefault(_COUNTED[name], []).append((totals[4 * k + 3] - totals[4 * k + 1]) / ((b - a) * len(GOLDEN)))
    return {key: statistics.mean(values) for key, values in counts.items()}


def main() -> int:
    verify()
    if sys.argv[1:] == ["--instructions-only"]:  # bench/run.py's first phase: the counts, beside the builds
        print(json.dumps({"ratios": [], "absolute": instruction_counts()}))
        return 0
    ours_pk = [xfgcu.decode(d) for d in GOLDEN]
    cons_pk = [base.construct_decode(d) for d in GOLDEN]
    hand_pk = [base.handwritten_decode(d) for d in GOLDEN]
    ours_read, hand_read = _field_readers()
    t = compare(
        {
            "ours-decode": (xfgcu.decode, GOLDEN),
            "ours-pure-decode": (decode_python, GOLDEN),
            "ours-decode-read": (ours_read, GOLDEN),
            "handwritten-decode-read": (hand_read, GOLDEN),
            "construct-decode": (base.construct_decode, GOLDEN),
            "handwritten-decode": (base.handwritten_decode, GOLDEN),
            "typed-floor-decode": (typed_floor_decode, GOLDEN),
            "ours-encode": (xfgcu.encode, ours_pk),
            "construct-encode": (base.construct_encode, cons_pk),
            "handwritten-encode": (base.handwritten_encode, hand_pk),
        },
        repeats=61,  # many short interleaved rounds: the median holds on a shared machine
        loops=4,
    )
    rng = random.Random(1)
    clean = b"".join(GOLDEN) * 20
    noisy = bytearray()
    for p in GOLDEN * 20:
        noisy += bytes(b for b in rng.randbytes(len(p)) if b not in (0xA8, 0x8A)) + p  # about 50% garbage
    stream: dict[str, float] = {}
    for name, data in (("clean", clean), ("garbage50", bytes(noisy))):
        chunks = [data[i : i + 4096] for i in range(0, len(data), 4096)]
        runs: dict[str, list[int]] = {"ours": [], "find": []}
        for r in range(15):  # interleaved, the order alternating
            for who in ("ours", "find") if r % 2 else ("find", "ours"):
                parser: Any = xfgcu.StreamParser() if who == "ours" else FindScanner(_STREAM_LIMITS)
                feed = parser.feed
                start = _clock()
                for chunk in chunks:
                    feed(chunk)
                runs[who].append(_clock() - start)
                assert parser.packets == len(GOLDEN) * 20, (who, parser.packets)
        stream[name] = len(data) / statistics.median(runs["ours"]) * 1e3  # MB/s
        stream[name + "-find"] = len(data) / statistics.median(runs["find"]) * 1e3
    blob = bytes(range(256)) * 64
    crc_ns = compare({"crc": (xfgcu.crc16, [blob])}, repeats=7, loops=200)["crc"]
    ratios = [
        {
            "name": "python-decode/construct",
            "ours_ns": t["ours-decode"],
            "baseline": "construct 2.10.70",
            "baseline_ns": t["construct-decode"],
        },
        {
            "name": "python-encode/construct",
            "ours_ns": t["ours-encode"],
            "baseline": "construct 2.10.70",
            "baseline_ns": t["construct-encode"],
        },
        {
            # xfgcu.decode as a user gets it: its C decoder (xfgcu._accel) when built, as make bench does
            "name": "python-decode/handwritten-struct",
            "ours_ns": t["ours-decode"],
            "baseline": "struct.unpack_from, one crc_hqx pass, bitfields as ints",
            "baseline_ns": t["handwritten-decode"],
            "ours": "xfgcu.decode, with its C decoder" if ACCELERATED else "xfgcu.decode, pure Python (xfgcu._accel not built)",
        },
        {
            "name": "python-decode-pure/handwritten-struct",
            "ours_ns": t["ours-pure-decode"],
            "baseline": "struct.unpack_from, one crc_hqx pass, bitfields as ints",
            "baseline_ns": t["handwritten-decode"],
            "ours": "xfgcu.codec.decode_python: the decoder without xfgcu._accel",
        },
        {
            # not ours: the best ratio a decoder that returns objects can reach (bench/python_typed_floor.py)
            "name": "python-typed-floor-decode/handwritten-struct",
            "ours_ns": t["typed-floor-decode"],
            "baseline": "struct.unpack_from, one crc_hqx pass, bitfields as ints",
            "baseline_ns": t["handwritten-decode"],
        },
        {
            "name": "python-decode-read-all/handwritten-struct",
            "ours_ns": t["ours-decode-read"],
            "baseline": "the same decoders, then every decoded value read once (attrgetter / itemgetter)",
            "baseline_ns": t["handwritten-decode-read"],
        },
        {
            "name": "python-encode/handwritten-struct",
            "ours_ns": t["ours-encode"],
            "baseline": "struct.pack_into",
            "baseline_ns": t["handwritten-encode"],
        },
    ]
    for name in ("clean", "garbage50"):
        ratios.append(
            {
                "name": f"python-stream-{name}/bytes-find",
                # ns per 1000 bytes of input
                "ours_ns": 1e6 / stream[name],
                "baseline": "bytes.find scanner (bench/python_handwritten.py)",
                "baseline_ns": 1e6 / stream[name + "-find"],
            }
        )
    for r in ratios:
        r["speedup"] = r["baseline_ns"] / r["ours_ns"]
    absolute = {
        "python-stream-clean-MBps": stream["clean"],
        "python-stream-garbage50-MBps": stream["garbage50"],
        "python-stream-find-clean-MBps": stream["clean-find"],
        "python-stream-find-garbage50-MBps": stream["garbage50-find"],
        "python-crc-MBps": len(blob) / crc_ns * 1e3,
    }
    absolute.update(instruction_counts())
    print(json.dumps({"ratios": ratios, "absolute": absolute}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
