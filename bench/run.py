"""`make bench`: run every language's benchmark, merge into bench/results.json, print a table.

Each bench/<lang>_bench.* prints one JSON object {"ratios": [...], "absolute": {...}}.
Ratios are taken within one run of one benchmark process (interleaved repeats),
never across runs: the machine is shared and noisy.

Two phases, so that a cold `make bench` (a fresh clone) stays short on 2 cores:
1. Nothing timed, side by side: `make -jN bench-build` (the C benchmark in both CRC builds,
   the Rust one with both features, the compiled TypeScript package) and, beside it, the
   Python benchmark's callgrind instruction counts (about 100 s of CPU on one core; an
   instruction count does not depend on the load, a time does): bench/python_bench.py
   --instructions-only, which times nothing.
2. The timed benchmarks, one at a time, each alone on the machine (as far as make bench can
   see to it). The Python one runs with no valgrind on its PATH, so it leaves the counts out
   (bench/python_bench.py: "None without valgrind") and takes only its timings.
Each step prints its wall time, its CPU time (user + sys of its processes) and the load
average to stderr, and the end a total: the figures docs/performance.md quotes.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
JOBS = os.cpu_count() or 2
PYTHON_BENCH = [sys.executable, str(ROOT / "bench" / "python_bench.py")]
BENCHES = {
    "python": PYTHON_BENCH,
    # each C build has the same CRC in both codecs: the byte table, then slice-by-8 (c-slice8-...)
    "c": ["make", "--no-print-directory", "-s", "bench-c"],
    "c-slice8": ["make", "--no-print-directory", "-s", "bench-c", "C_BENCH_CRC=slice8"],
    "rust": ["make", "--no-print-directory", "-s", "bench-rust"],
    # the same benchmark with fast-crc (slice-by-8 in the crate and the baselines), in 3 rounds (5 for the default build): make
    # bench must stay under 3 minutes from a fresh clone
    "rust-fast-crc": ["env", "XFGCU_BENCH_ROUNDS=3", "make", "--no-print-directory", "-s", "bench-rust", "RUST_BENCH_FEATURES=fast-crc"],
    # the compiled package (build/typescript/xfgcu) against a hand-written DataView codec, under Node 20
    "typescript": ["make", "--no-print-directory", "-s", "bench-typescript"],
    # `make generate`: cold, a spec changed, nothing changed (bench/generate_bench.py)
    "generate": [sys.executable, str(ROOT / "bench" / "generate_bench.py")],
}
# Phase 1 builds what these need; `bench/run.py generate` alone builds nothing.
NEEDS_BUILD = {"c", "c-slice8", "rust", "rust-fast-crc", "typescript"}


def _cpu() -> float:
    """User + sys seconds of every child process waited for so far."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def _report(step: str, wall: float, cpu: float, load_before: str) -> None:
    print(f"bench step {step:24} {wall:6.1f} s wall {cpu:6.1f} s CPU  load {load_before} -> {_load()}", file=sys.stderr)


def _part(lang: str, done: subprocess.CompletedProcess[str]) -> dict[str, object] | None:
    if done.returncode != 0:
        print(f"{lang} benchmark failed:\n{done.stderr}", file=sys.stderr)
        return None
    part: dict[str, object] = json.loads(done.stdout.strip().splitlines()[-1])
    return part


def _without_valgrind() -> dict[str, str]:
    """The environment with no directory holding valgrind on PATH."""
    path = [d for d in os.environ.get("PATH", "").split(os.pathsep) if d and not (Path(d) / "valgrind").exists()]
    return {**os.environ, "PATH": os.pathsep.join(path)}


def build_phase(only: list[str]) -> dict[str, object] | None | bool:
    """Phase 1: the builds, beside the Python instruction counts. False on a failure;
    the counting run's output (None when it did not run)."""
    wanted = [lang for lang in BENCHES if not only or lang in only]
    counting = None
    start, cpu0, load0 = time.perf_counter(), _cpu(), _load()
    if "python" in wanted and shutil.which("valgrind") is not None:
        counting = subprocess.Popen(
            [*PYTHON_BENCH, "--instructions-only"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
    ok = True
    # The counting process is waited for (and its CPU time counted) only after the build.
    if NEEDS_BUILD & set(wanted):
        built = subprocess.run(["make", "--no-print-directory", "-s", f"-j{JOBS}", "bench-build"], cwd=ROOT, capture_output=True, text=True)
        if built.returncode != 0:
            print(f"bench build failed:\n{built.stdout}{built.stderr}", file=sys.stderr)
            ok = False
        _report("build (make bench-build)", time.perf_counter() - start, _cpu() - cpu0, load0)
    part = None
    if counting is not None:
        cpu1 = _cpu()
        out, err = counting.communicate()
        part = _part("python (instruction counts)", subprocess.CompletedProcess(PYTHON_BENCH, counting.returncode, out, err))
        ok = ok and part is not None
        _report("python instruction counts", time.perf_counter() - start, _cpu() - cpu1, load0)
    _report("phase 1 (builds, counts)", time.perf_counter() - start, _cpu() - cpu0, load0)
    return part if ok else False


def main() -> int:
    only = sys.argv[1:]  # `bench/run.py generate`: just those benchmarks (results.json keeps the others' last figures)
    results: dict[str, list[dict[str, object]] | dict[str, object]] = {"ratios": [], "absolute": {}}
    ratios = results["ratios"]
    absolute = results["absolute"]
    assert isinstance(ratios, list) and isinstance(absolute, dict)
    results_file = ROOT / "bench" / "results.json"
    if only and results_file.exists():
        results = json.loads(results_file.read_text(encoding="utf-8"))
        ratios = results["ratios"]
        absolute = results["absolute"]
        assert isinstance(ratios, list) and isinstance(absolute, dict)
    total_start, total_cpu0, total_load0 = time.perf_counter(), _cpu(), _load()
    counted = build_phase(only)
    if counted is False:
        return 1
    for lang, argv in BENCHES.items():
        if only and lang not in only:
            continue
        start, cpu0, load0 = time.perf_counter(), _cpu(), _load()
        env = _without_valgrind() if lang == "python" and counted is not None else None
        part = _part(lang, subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, env=env))
        _report(lang, time.perf_counter() - start, _cpu() - cpu0, load0)
        if part is None:
            return 1
        if lang == "python" and isinstance(counted, dict):
            # what only the run with valgrind measured: the instruction counts
            timed = part["absolute"]
            assert isinstance(timed, dict)
            counts = counted["absolute"]
            assert isinstance(counts, dict)
            timed.update({k: v for k, v in counts.items() if k not in timed})
        part_ratios = part["ratios"]
        part_absolute = part["absolute"]
        assert isinstance(part_ratios, list) and isinstance(part_absolute, dict)
        names = {r["name"] for r in part_ratios}
        ratios[:] = [r for r in ratios if r["name"] not in names] + part_ratios
        absolute.update(part_absolute)
        if "generate" in part:
            generate = part["generate"]
            assert isinstance(generate, dict)
            results["generate"] = generate
    _report("total", time.perf_counter() - total_start, _cpu() - total_cpu0, total_load0)
    (ROOT / "bench" / "results.json").write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    print(f"{'comparison':40} {'ours ns':>10} {'baseline ns':>12} {'speedup':>8}  baseline")
    for r in ratios:
        print(f"{r['name']:40} {r['ours_ns']:10.0f} {r['baseline_ns']:12.0f} {r['speedup']:8.2f}  {r['baseline']}")
    for key, value in absolute.items():
        print(f"{key:40} {value:10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
