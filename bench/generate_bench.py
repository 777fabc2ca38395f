"""`make generate` timings, for bench/run.py: ONE JSON line on stdout.

In a copy of the tree (build/bench-generate/tree: the generator's inputs and the
committed generated/), each run is a new `python -m generator generate` process:
- cold: no cache at all, as in a fresh clone (every template compiled, every file formatted);
- spec changed: a field's doc in spec/gcu-v2.0.6.yaml edited before each run (the frames
  of every language, the C header, the three docs pages and the dissector change);
- nothing changed: the run right after.
Wall-clock seconds (median, min and max of ROUNDS runs) and the CPU seconds of the run
(user + sys of the child), since the machine is shared.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from generator.cache import INPUTS  # noqa: E402

ROUNDS = int(os.environ.get("XFGCU_BENCH_ROUNDS", "5"))
GOALS = {"spec_changed": 2.0, "unchanged": 0.5}
EDIT = "Northward acceleration"


def run(tree: Path) -> tuple[float, float, list[str]]:
    """(wall seconds, CPU seconds, output lines) of one generate run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "generator", "generate"], cwd=tree, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"generate failed:\n{done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.stdout.splitlines()


def summary(runs: list[tuple[float, float, list[str]]]) -> dict[str, float]:
    walls = [r[0] for r in runs]
    return {
        "median_s": round(statistics.median(walls), 3),
        "min_s": round(min(walls), 3),
        "max_s": round(max(walls), 3),
        "cpu_median_s": round(statistics.median(r[1] for r in runs), 3),
    }


def main() -> int:
    work = ROOT / "build" / "bench-generate"
    shutil.rmtree(work, ignore_errors=True)
    tree = work / "tree"
    for name in (*INPUTS, "generated"):
        src = ROOT / name
        if src.is_dir():
            # not what a build wrote beside the outputs (the in-place C decoder of generated/python)
            shutil.copytree(src, tree / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.so", "*.pyd"))
        else:
            tree.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, tree / name)
    spec = tree / "spec" / "gcu-v2.0.6.yaml"
    text = spec.read_text(encoding="utf-8")
    if text.count(EDIT) != 1:
        raise SystemExit(f"bench/generate_bench.py: {EDIT!r} must occur once in spec/gcu-v2.0.6.yaml")

    cold = run(tree)
    if cold[2]:
        raise SystemExit("generate: the committed generated/ differs from what the spec gives:\n" + "\n".join(cold[2]))
    changed, unchanged = [], []
    for i in range(ROUNDS):
        spec.write_text(text.replace(EDIT, f"{EDIT} (edit {i})"), encoding="utf-8")
        changed.append(run(tree))
        if not any(line.endswith("v0_2/frames.py") for line in changed[-1][2]):
            raise SystemExit("generate: the edit did not reach the Python frames:\n" + "\n".join(changed[-1][2]))
        unchanged.append(run(tree))
        if not unchanged[-1][2] or "up to date" not in unchanged[-1][2][0]:
            raise SystemExit("generate: a run with nothing changed did something:\n" + "\n".join(unchanged[-1][2]))
    spec.write_text(text, encoding="utf-8")
    back = run(tree)
    shutil.rmtree(tree / "fresh", ignore_errors=True)
    fresh = [sys.executable, "-m", "generator", "generate", "--no-cache", "--out", str(tree / "fresh")]
    same = subprocess.run(fresh, cwd=tree, capture_output=True, text=True)
    compare = ["diff", "-r", "-q", "-x", "__pycache__", str(tree / "generated"), str(tree / "fresh")]
    diff = subprocess.run(compare, capture_output=True, text=True)
    if same.returncode != 0 or diff.returncode != 0 or not back[2]:
        raise SystemExit("generate: the cached runs left other bytes than a --no-cache run:\n" + diff.stdout)

    result = {
        "cold": summary([cold]),
        "spec_changed": summary(changed),
        "unchanged": summary(unchanged),
        "rounds": ROUNDS,
        "goals_s": GOALS,
        "load_average": [round(x, 2) for x in os.getloadavg()],
    }
    absolute = {
        "generate-cold-s": result["cold"]["median_s"],
        "generate-spec-changed-s": result["spec_changed"]["median_s"],
        "generate-unchanged-s": result["unchanged"]["median_s"],
    }
    print(json.dumps({"ratios": [], "absolute": absolute, "generate": result}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
