"""The benchmark's baselines decode and encode the golden packets like xfgcu (so the comparison is fair)."""

from __future__ import annotations

import os
import random
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))

import mutants  # noqa: E402
import python_bench  # noqa: E402
import python_handwritten  # noqa: E402
import python_typed_floor  # noqa: E402
import xfgcu  # noqa: E402


def test_python_baselines_agree_with_the_codec() -> None:
    python_bench.verify()


def _accepts(decode: Callable[[bytes], object], data: bytes) -> bool:
    try:
        decode(data)
    except ValueError:
        return False
    return True


def test_handwritten_baseline_accepts_exactly_what_the_codec_accepts() -> None:
    """The hand-written decoder is as careful as ours, so the benchmark times the same work."""
    cases = mutants.mutants(random.Random(7), python_bench.GOLDEN)
    accepted = 0
    for data in cases:
        ours = _accepts(xfgcu.v0_2.decode, data)  # the baseline reads V0.2 only
        assert _accepts(python_handwritten.handwritten_decode, data) == ours, data.hex()
        if ours:
            accepted += 1
            back = python_handwritten.handwritten_encode(python_handwritten.handwritten_decode(data))
            assert back == data, data.hex()
    # both outcomes are exercised, or the test shows nothing
    assert 500 < accepted < len(cases) - 500, (accepted, len(cases))


def test_typed_floor_decodes_what_the_baseline_decodes() -> None:
    """The lower bound of a decoder that returns objects does the baseline's checks and keeps its values."""
    cases = mutants.mutants(random.Random(11), python_bench.GOLDEN)
    accepted = 0
    for data in cases:
        try:
            expected = python_handwritten.handwritten_decode(data)
        except ValueError:
            assert not _accepts(python_typed_floor.typed_floor_decode, data), data.hex()
            continue
        accepted += 1
        assert python_typed_floor.as_tuple(python_typed_floor.typed_floor_decode(data)) == expected, data.hex()
    assert 500 < accepted < len(cases) - 500, (accepted, len(cases))
    for data in python_bench.GOLDEN:  # the mutants all carry a good CRC: a bad one must be rejected too
        if data[4] == 2:
            corrupted = bytearray(data)
            corrupted[10] ^= 0x01
            assert not _accepts(python_typed_floor.typed_floor_decode, bytes(corrupted)), data.hex()


def _mutant_file(tmp_path: Path) -> tuple[Path, int]:
    cases = mutants.mutants(random.Random(7), python_bench.GOLDEN, per_packet=360)
    path = tmp_path / "mutants.hex"
    path.write_text("".join(m.hex() + "\n" for m in cases), encoding="utf-8")
    return path, len(cases)


def _check_counts(out: str, total: int) -> None:
    got_total, accepted, differences = map(int, out.split())
    assert (got_total, differences) == (total, 0)
    assert 3000 < accepted < total - 3000, (accepted, total)  # both outcomes exercised


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
@pytest.mark.parametrize("crc", ["table", "slice8"])
def test_c_baseline_accepts_exactly_what_the_codec_accepts(tmp_path: Path, crc: str) -> None:
    """bench/c/handwritten.c against gcu_decode (held to V0.2), with either CRC build."""
    path, total = _mutant_file(tmp_path)
    binary = f"build/c/bench/bench_c_{crc}"
    subprocess.run(["make", "--no-print-directory", "-s", binary, "build/c/golden.hex"], cwd=ROOT, check=True, timeout=600)
    done = subprocess.run(
        [str(ROOT / binary), str(ROOT / "build/c/golden.hex"), "--mutants", str(path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    _check_counts(done.stdout, total)


@pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo")
@pytest.mark.parametrize("features", ["", "fast-crc"])
def test_rust_baseline_accepts_exactly_what_the_crate_accepts(tmp_path: Path, features: str) -> None:
    """bench/rust/src/handwritten.rs against xfgcu::decode (held to V0.2), with either CRC."""
    path, total = _mutant_file(tmp_path)
    target = ROOT / "build" / "rust-bench"
    argv = ["cargo", "build", "--quiet", "--release", "--manifest-path", str(ROOT / "bench/rust/Cargo.toml")]
    subprocess.run(
        [*argv, *(["--features", features] if features else [])],
        cwd=ROOT,
        check=True,
        timeout=1200,
        env={**os.environ, "CARGO_TARGET_DIR": str(target)},
    )
    done = subprocess.run([str(target / "release" / "xfgcu-bench"), "--mutants", str(path)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    _check_counts(done.stdout, total)


@pytest.mark.skipif(shutil.which("node") is None or shutil.which("npm") is None, reason="needs node and npm")
def test_typescript_baseline_accepts_exactly_what_the_package_accepts(tmp_path: Path) -> None:
    """bench/typescript/handwritten.mjs against the compiled package's v0_2.decode: same accept/reject, values, re-encode."""
    path, total = _mutant_file(tmp_path)
    subprocess.run(["make", "--no-print-directory", "-s", "typescript-driver"], cwd=ROOT, check=True, timeout=900)
    done = subprocess.run(
        ["node", str(ROOT / "bench" / "typescript" / "bench.mjs"), "--mutants", str(path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    _check_counts(done.stdout, total)
