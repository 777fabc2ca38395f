"""`make bench`: run every language's benchmark, merge into bench/results.json, print a table.

Each bench/<lang>_bench.* prints one JSON object {"ratios": [...], "absolute": {...}}.
Ratios are taken within one run of one benchmark process (interleaved repeats),
never across runs: the machine is shared and noisy.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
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
}


def main() -> int:
    results: dict[str, list[dict[str, object]] | dict[str, object]] = {"ratios": [], "absolute": {}}
    ratios = results["ratios"]
    absolute = results["absolute"]
    assert isinstance(ratios, list) and isinstance(absolute, dict)
    for lang, argv in BENCHES.items():
        done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
        if done.returncode != 0:
            print(f"{lang} benchmark failed:\n{done.stderr}", file=sys.stderr)
            return 1
        part = json.loads(done.stdout.strip().splitlines()[-1])
        ratios += part["ratios"]
        absolute.update(part["absolute"])
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "generator", "generate", "--out", str(ROOT / "build" / "bench-generate")],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    absolute["make-generate-seconds"] = time.perf_counter() - start
    (ROOT / "bench" / "results.json").write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    print(f"{'comparison':40} {'ours ns':>10} {'baseline ns':>12} {'speedup':>8}  baseline")
    for r in ratios:
        print(f"{r['name']:40} {r['ours_ns']:10.0f} {r['baseline_ns']:12.0f} {r['speedup']:8.2f}  {r['baseline']}")
    for key, value in absolute.items():
        print(f"{key:40} {value:10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
