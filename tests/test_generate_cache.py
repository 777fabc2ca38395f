"""`python -m generator generate` keeps caches (generator/cache.py); they never change a byte of the output.

The generator runs in a copy of the tree (generator/, templates/, spec/, the vectors),
so that the test can edit inputs and outputs freely. The formatted-file cache of the
real tree is copied along (its keys hold no paths): only the templates are compiled
again.
"""

from __future__ import annotations

import filecmp
import shutil
import subprocess
import sys
from pathlib import Path

from generator.cache import DIR, INPUTS, ROOT, is_cache


def copy_tree(dest: Path) -> Path:
    for name in INPUTS:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    if (DIR / "format").is_dir():
        shutil.copytree(DIR / "format", dest / "build" / "cache" / "generate" / "format")
    return dest


def generate(tree: Path, *args: str) -> list[str]:
    done = subprocess.run(
        [sys.executable, "-m", "generator", "generate", *args], cwd=tree, capture_output=True, text=True, timeout=300, check=False
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def same_tree(a: Path, b: Path) -> list[str]:
    """The files that differ between two output trees, or exist in only one ([] when identical)."""
    cmp = filecmp.dircmp(a, b, ignore=["__pycache__"])
    diffs: list[str] = []

    def walk(c: filecmp.dircmp[str], prefix: str) -> None:
        # a file a build wrote beside the outputs (the in-place C decoder of generated/python) is no output
        diffs.extend(prefix + n for n in c.left_only + c.right_only + c.funny_files if not is_cache(Path(n)))
        # dircmp compares by os.stat signature only: compare the bytes
        diffs.extend(prefix + n for n in c.common_files if not filecmp.cmp(Path(c.left) / n, Path(c.right) / n, shallow=False))
        for name, sub in c.subdirs.items():
            walk(sub, f"{prefix}{name}/")

    walk(cmp, "")
    return diffs


def test_cached_runs_write_exactly_what_a_fresh_run_writes(tmp_path: Path) -> None:
    tree = copy_tree(tmp_path / "tree")
    out = tree / "generated"
    first = generate(tree)  # the templates are compiled again (their paths key the bytecode)
    assert len(first) > 50 and all(line.startswith("wrote ") for line in first)
    assert same_tree(out, ROOT / "generated") == [], "the copy generates what the repository has committed"

    # nothing changed: nothing is loaded or written
    assert generate(tree) == ["generated: up to date (no input changed since the last run; --no-cache regenerates)"]

    # an output edited by hand, or a stray file beside the outputs, is noticed and put right
    edited = out / "c" / "gcu.h"
    edited.write_text(edited.read_text(encoding="utf-8") + "/* edit */\n", encoding="utf-8")
    (out / "python" / "stray.py").write_text("", encoding="utf-8")
    again = generate(tree)
    assert again == ["wrote generated/c/gcu.h", "removed generated/python/stray.py"]
    assert same_tree(out, ROOT / "generated") == []

    # a spec edit regenerates what it touches; the result is what --no-cache writes from scratch
    spec = tree / "spec" / "gcu-v2.0.6.yaml"
    text = spec.read_text(encoding="utf-8")
    assert text.count("Northward acceleration") == 1
    spec.write_text(text.replace("Northward acceleration", "Northward (north) acceleration"), encoding="utf-8")
    changed = generate(tree)
    assert "wrote generated/python/xfgcu/v0_2/frames.py" in changed and "wrote generated/rust/src/v0_2/frames.rs" in changed
    fresh = tree / "fresh"
    generate(tree, "--no-cache", "--out", str(fresh), "--lang", "python", "--lang", "docs")  # rustfmt: 24 slow runs
    for lang in ("python", "docs"):
        assert same_tree(out / lang, fresh / lang) == [], lang
    assert "Northward (north) acceleration" in (out / "python" / "xfgcu" / "v0_2" / "frames.py").read_text(encoding="utf-8")

    # a template edit is an input too
    template = tree / "templates" / "c" / "gcu.h.j2"
    template.write_text(template.read_text(encoding="utf-8") + "/* end */\n", encoding="utf-8")
    assert generate(tree) == ["wrote generated/c/gcu.h"]
    assert (out / "c" / "gcu.h").read_text(encoding="utf-8").endswith("/* end */\n")
