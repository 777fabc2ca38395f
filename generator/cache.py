"""What `python -m generator generate` keeps between runs, in build/cache/generate/.

Every cache here is exact: its key covers everything the cached result depends on,
so a run with caches writes the same bytes as a run without (`--no-cache`, which
`make check` uses).

- The run stamp: a digest of every input of a run (the files under INPUTS, the
  Python version, the output folder and languages), the formatters' versions
  (`--version`), and the sha256 of every file the run left in the output folders. When the inputs
  match and every output file is still there, unchanged, with no other file
  beside it, the run has nothing to do and stops before loading anything.
- Formatted files: a formatter's output, keyed by its command line, its version,
  the file name and the unformatted text. A run formats only what it renders
  differently from the run before.
- Compiled templates (Jinja's bytecode cache, see render.py), keyed by template
  name and source, in a folder keyed by the environment's options.

This module uses only the standard library, so that a run with nothing to do
starts in a few tens of milliseconds.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DIR = ROOT / "build" / "cache" / "generate"
# Everything a run reads: the generator, the templates (with each language's data and
# filters), the specs with their schema, the example packets of the conformance vectors
# (generator/examples.py), the pinned tool versions and the formatters' settings
# (pyproject.toml: ruff runs in the repository, see FORMATTER_CONFIGS).
INPUTS = ("generator", "templates", "runtime", "spec", "conformance/vectors", "requirements.txt", "pyproject.toml")
# The files a formatter reads its settings from: in the folder it runs in (the repository)
# or any folder above it, or the user's configuration folder.
FORMATTER_CONFIGS = ("pyproject.toml", "ruff.toml", ".ruff.toml", "rustfmt.toml", ".rustfmt.toml")
_SKIPPED_PARTS = {"__pycache__", ".mypy_cache", ".ruff_cache", ".pytest_cache"}
# What a build writes beside its sources in an output tree: Python's compiled modules, and the
# extension module make builds in place from generated/python/xfgcu/_accel.c (mk/python-accel.mk).
_BUILT_SUFFIXES = (".pyc", ".so", ".pyd")


def is_cache(path: Path) -> bool:
    """A tool's cache folder (or an egg-info), or a file a build wrote: never an input or output."""
    return path.name.endswith(_BUILT_SUFFIXES) or any(part in _SKIPPED_PARTS or part.endswith(".egg-info") for part in path.parts)


def _files(top: Path) -> Iterator[Path]:
    if top.is_file():
        yield top
        return
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = sorted(d for d in dirnames if d not in _SKIPPED_PARTS and not d.endswith(".egg-info"))
        for name in sorted(filenames):
            if not name.endswith(_BUILT_SUFFIXES):
                yield Path(dirpath) / name


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


class Cache:
    """The caches of one run; `directory` is build/cache/generate unless a test says otherwise."""

    def __init__(self, directory: Path = DIR) -> None:
        self.dir = directory
        self._versions: dict[str, str] = {}
        self._used: dict[str, set[str]] = {}
        self._settings: str | None = None

    # ---- formatter versions --------------------------------------------------
    def tool_versions(self, executables: Iterable[str]) -> dict[str, str]:
        """`exe --version` of each executable (run side by side), memoized for the run."""
        executables = list(executables)
        todo = sorted({e for e in executables if e not in self._versions and not e.startswith("missing:")})
        running = {e: subprocess.Popen([e, "--version"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True) for e in todo}
        for exe, proc in running.items():
            out, _ = proc.communicate()
            self._versions[exe] = f"{proc.returncode} {out.strip()}"
        return {e: self._versions.get(e, "missing") for e in executables}

    # ---- formatted files -----------------------------------------------------
    def format_key(self, lang: str, argvs: list[list[str]], versions: list[str], name: str, text: str) -> str:
        """The key of a formatted file: command lines, versions, settings, file name and unformatted text."""
        h = hashlib.sha256(json.dumps([lang, argvs, versions, self.formatter_settings(), name]).encode())
        h.update(text.encode("utf-8"))
        return h.hexdigest()

    def formatted(self, lang: str, key: str) -> str | None:
        self._used.setdefault(lang, set()).add(key)
        try:
            return (self.dir / "format" / lang / key).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            return None

    def store_formatted(self, lang: str, key: str, text: str) -> None:
        self._used.setdefault(lang, set()).add(key)
        _write_atomic(self.dir / "format" / lang / key, text.encode("utf-8"))

    def prune_formatted(self, lang: str) -> None:
        """Drop the formatted files this run did not ask for (they belong to older renderings)."""
        folder = self.dir / "format" / lang
        used = self._used.get(lang, set())
        if not folder.is_dir():
            return
        for entry in folder.iterdir():
            if entry.name not in used and not entry.name.startswith("."):
                entry.unlink(missing_ok=True)

    # ---- the run stamp -------------------------------------------------------
    def _stamp(self, out_root: Path, langs: tuple[str, ...]) -> Path:
        where = hashlib.sha256(json.dumps([str(out_root.resolve()), langs]).encode()).hexdigest()[:16]
        return self.dir / f"run-{where}.json"

    def inputs_digest(self, out_root: Path, langs: tuple[str, ...]) -> str:
        """A digest of every input file, the formatters' settings, the Python version, the output folder and the languages."""
        h = hashlib.sha256(json.dumps([sys.version, str(out_root.resolve()), langs, self.formatter_settings()]).encode())
        for top in INPUTS:
            for path in _files(ROOT / top):
                h.update(f"\0{path.relative_to(ROOT).as_posix()}\0".encode())
                h.update(path.read_bytes())
        return h.hexdigest()

    def formatter_settings(self) -> str:
        """A digest of every settings file a formatter may read (see FORMATTER_CONFIGS)."""
        if self._settings is None:
            h = hashlib.sha256()
            home = Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config")
            folders = [ROOT, *ROOT.parents, home / "rustfmt", home / "ruff"]
            for i, folder in enumerate(folders):
                for name in FORMATTER_CONFIGS:
                    path = folder / name
                    if path.is_file():
                        h.update(f"\0{i}/{name}\0".encode())  # where it sits from the repository, not its path
                        h.update(path.read_bytes())
            self._settings = h.hexdigest()
        return self._settings

    def outputs(self, out_root: Path, langs: tuple[str, ...]) -> dict[str, str]:
        """sha256 of every file in the output folders of `langs`, by path relative to out_root."""
        found = {}
        for lang in langs:
            top = out_root / lang
            if top.is_dir():
                for path in _files(top):
                    found[path.relative_to(out_root).as_posix()] = _sha256(path)
        return found

    def up_to_date(self, out_root: Path, langs: tuple[str, ...], digest: str) -> bool:
        """True when the last run had these inputs and formatters and its outputs are still exactly there.

        The formatters are the ones the stamp names: when a language.yaml names others, the
        input digest differs already.
        """
        try:
            stamp = json.loads(self._stamp(out_root, langs).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return False
        if not isinstance(stamp, dict) or stamp.get("inputs") != digest or not isinstance(stamp.get("tools"), dict):
            return False
        if self.tool_versions(stamp["tools"]) != stamp["tools"]:
            return False
        return bool(stamp.get("outputs") == self.outputs(out_root, langs))

    def record(self, out_root: Path, langs: tuple[str, ...], digest: str, tools: Iterable[str]) -> None:
        stamp = {"inputs": digest, "tools": self.tool_versions(tools), "outputs": self.outputs(out_root, langs)}
        _write_atomic(self._stamp(out_root, langs), json.dumps(stamp, indent=1, sort_keys=True).encode())

    def forget(self, out_root: Path, langs: tuple[str, ...]) -> None:
        self._stamp(out_root, langs).unlink(missing_ok=True)


def find_tool(name: str) -> str | None:
    """A formatter's executable: the tools' virtual environment first (ruff), then PATH."""
    return shutil.which(name, path=str(Path(sys.executable).parent)) or shutil.which(name)


def formatter_tools(langs: Iterable[str]) -> list[str]:
    """The executables of every formatter the languages' language.yaml name ("missing:<name>" if not found)."""
    import yaml  # only here: the check for a run with nothing to do needs this one file of each language

    tools = set()
    for lang in langs:
        text = (ROOT / "templates" / lang / "language.yaml").read_text(encoding="utf-8")
        data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        for commands in (data.get("formatter") or {}).values():
            for argv in commands:
                tools.add(find_tool(argv[0]) or f"missing:{argv[0]}")
    return sorted(tools)


def _write_atomic(path: Path, data: bytes) -> None:
    """Write through a temporary file and rename, so a reader (another run) never sees half a file."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)  # a read-only or full disk: run without the cache


def clear(directory: Path = DIR) -> None:
    shutil.rmtree(directory, ignore_errors=True)
