"""The seed: the OCR text of the vendor document, and where its examples are.

The seed is not part of the repository. It lives at ../shared/seed/ beside the project
root (CI puts a copy of shared/ beside the clone); `--seed PATH` or the XFGCU_SEED
environment variable names another copy. In a linked git worktree the main worktree's
../shared/seed/ is looked at too.
"""

import os
import re

SEED_NAME = "000_90bcdc4a09850f2a.txt"
# Relative to the project root.
SEED_RELATIVE = os.path.join("..", "shared", "seed", SEED_NAME)
SEED_ENV = "XFGCU_SEED"
# conformance/tools/transcription/seed.py -> the project root.
PROJECT_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))


class SeedMissing(Exception):
    """The seed is not where it was looked for; the message names the paths."""


def _main_worktree(root: str) -> str | None:
    """The main worktree of the linked git worktree `root`, or None.

    A linked worktree's `.git` is a file "gitdir: <common dir>/worktrees/<name>",
    and that directory's `commondir` names the common git directory."""
    dotgit = os.path.join(root, ".git")
    if not os.path.isfile(dotgit):
        return None
    with open(dotgit, encoding="utf-8") as f:
        text = f.read().strip()
    if not text.startswith("gitdir:"):
        return None
    gitdir = os.path.normpath(os.path.join(root, text[len("gitdir:") :].strip()))
    commondir = os.path.join(gitdir, "commondir")
    if not os.path.isfile(commondir):
        return None
    with open(commondir, encoding="utf-8") as f:
        common = os.path.normpath(os.path.join(gitdir, f.read().strip()))
    return os.path.dirname(common) if os.path.basename(common) == ".git" else None


def seed_candidates(root: str = PROJECT_ROOT) -> list[str]:
    """Where the seed is looked for when no path is given, in order."""
    roots = [root]
    main = _main_worktree(root)
    if main is not None and os.path.normpath(main) != os.path.normpath(root):
        roots.append(main)
    return [os.path.normpath(os.path.join(r, SEED_RELATIVE)) for r in roots]


def find_seed(path: str | None = None) -> str:
    """The seed's path: `path`, else $XFGCU_SEED, else ../shared/seed/ beside the project root."""
    given = path or os.environ.get(SEED_ENV)
    if given:
        if not os.path.isfile(given):
            raise SeedMissing(f"the seed {given} (given by --seed or {SEED_ENV}) does not exist")
        return given
    candidates = seed_candidates()
    for candidate in candidates:
        if os.path.isfile(candidate):
            return candidate
    raise SeedMissing(
        f"the seed (the OCR text of the vendor document) is expected at {SEED_RELATIVE} relative to the "
        f"project root, i.e. {' or '.join(candidates)}; it is not there. Put a copy of shared/ beside the "
        f"project, or name the file with --seed PATH or {SEED_ENV}=PATH."
    )


def load_source(path: str | None = None) -> list[str]:
    """The lines of the seed (see find_seed for where it is looked for)."""
    with open(find_seed(path), encoding="utf-8") as f:
        return f.read().splitlines()


def _is_hex_line(line: str) -> bool:
    t = line.replace(" ", "")
    return bool(t) and re.fullmatch(r"[0-9A-Z]+", t) is not None and re.search(r"\d", t) is not None


def appendix5_entries(lines: list[str]) -> list[tuple[str, str]]:
    """[(caption, ocr text)] of Appendix 5, in document order."""
    start = next(i for i, ln in enumerate(lines) if "Appendix 5 Example Data Package" in ln)
    end = next(i for i, ln in enumerate(lines) if "Appendix 6 GPS time" in ln)
    entries: list[tuple[str, str]] = []
    caption: list[str] = []
    hexlines: list[str] = []
    for line in lines[start + 1 : end]:
        if not line.strip():
            continue
        if _is_hex_line(line):
            hexlines.append(line.strip())
        else:
            if hexlines:
                entries.append((" ".join(caption), " ".join(hexlines)))
                caption, hexlines = [], []
            caption.append(line.strip())
    entries.append((" ".join(caption), " ".join(hexlines)))
    return entries


def complete_packet_text(lines: list[str], marker: str) -> str:
    """OCR text of the 'complete data package' following `marker`."""
    i = next(i for i, ln in enumerate(lines) if marker in ln) + 1
    out: list[str] = []
    while not lines[i].strip():
        i += 1
    while lines[i].strip():
        out.append(lines[i].strip())
        i += 1
    return " ".join(out)
