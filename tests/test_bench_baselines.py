"""The benchmark's baselines decode and encode the golden packets like xfgcu (so the comparison is fair)."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))

import python_bench  # noqa: E402


def test_python_baselines_agree_with_the_codec() -> None:
    python_bench.verify()
