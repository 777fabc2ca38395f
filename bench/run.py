"""`make bench`: run every language's benchmark, merge into bench/results.json, print a table.

Each bench/<lang>_bench.* prints one JSON object {"ratios": [...], "absolute": {...}}.
Ratios are taken within one run of one benchmark process (interleaved repeats),
never across runs: the machine is shared and noisy.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCHES = {
    "python": [sys.executable, str(ROOT / "bench" / "python_bench.py")],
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
    for lang, argv in BENCHES.items():
        if only and lang not in only:
            continue
        done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{lang} benchmark failed:\n{done.stderr}", file=sys.stderr)
            return 1
        part = json.loads(done.stdout.strip().splitlines()[-1])
        names = {r["name"] for r in part["ratios"]}
        ratios[:] = [r for r in ratios if r["name"] not in names] + part["ratios"]
        absolute.update(part["absolute"])
        if "generate" in part:
            results["generate"] = part["generate"]
    (ROOT / "bench" / "results.json").write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    print(f"{'comparison':40} {'ours ns':>10} {'baseline ns':>12} {'speedup':>8}  baseline")
    for r in ratios:
        print(f"{r['name']:40} {r['ours_ns']:10.0f} {r['baseline_ns']:12.0f} {r['speedup']:8.2f}  {r['baseline']}")
    for key, value in absolute.items():
        print(f"{key:40} {value:10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
