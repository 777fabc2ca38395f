"""Command line: `python -m generator generate` and `python -m generator check FILE...`."""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

from . import cache
from .cache import ROOT

# The loader (jsonschema), the renderer (Jinja) and the rest are imported where they are
# used: `generate` with nothing to do finishes before it needs them.
if TYPE_CHECKING:
    from . import compat
    from .model import Spec

# Every templates/<lang>/ folder with a language.yaml is a target language.
LANGUAGES = tuple(sorted(p.parent.name for p in (ROOT / "templates").glob("*/language.yaml")))


def spec_files() -> list[Path]:
    return sorted((ROOT / "spec").glob("gcu-v*.yaml"), key=lambda p: [int(x) for x in p.stem[5:].split(".")])


def load_revisions() -> tuple[Spec, ...]:
    """Every spec revision, oldest first, checked to share the framing (loader.load_revisions)."""
    from .loader import load_revisions as load_all

    files = spec_files()
    return load_all(files, [_display_name(f) for f in files])


def _display_name(path: Path) -> str | None:
    """A spec file's name in errors: relative to the repository where it is inside it."""
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return None


def revision_file(name: str) -> Path:
    """A revision number (2.0.6) or a path to a spec file."""
    path = Path(name)
    if path.suffix in (".yaml", ".yml"):
        return path
    return ROOT / "spec" / f"gcu-v{name}.yaml"


LOCK = ROOT / "spec" / "released.yaml"


def gate(base: str) -> int:
    """Released revisions keep their release digest; only documentation may change in place.

    spec/released.yaml is the authority. The comparison with `base` (git) explains
    what changed when a digest does not match.
    """
    from . import compat, release
    from .yamlsrc import SpecError

    try:
        released = release.read(LOCK, display="spec/released.yaml")
    except SpecError as exc:
        print(exc, file=sys.stderr)
        return 1
    failed = 0
    current = {p.name: load_or_exit(p) for p in spec_files()}
    for name in sorted(set(released) - set(current)):
        print(f"spec/released.yaml: {name} is released but spec/{name} is gone", file=sys.stderr)
        failed += 1
    for name, spec in current.items():
        if name not in released:
            print(f"gate: spec/{name} is not released (not in spec/released.yaml): its wire format may still change")
            continue
        digest = compat.release_digest(spec)
        if digest == released[name]:
            continue
        failed += 1
        print(f"spec/{name}: release digest {digest:08x}, but spec/released.yaml records {released[name]:08x}", file=sys.stderr)
        for v in _changes_since(base, name, spec):
            print(f"spec/{name}: {v.kind} change to a released revision: {v}", file=sys.stderr)
    if failed:
        print(
            "gate: a released revision's wire format may not change in place; add a new spec/gcu-v<doc>.yaml"
            " (or, to correct a transcription error, re-record it with `python -m generator release FILE`)",
            file=sys.stderr,
        )
        return 1
    print(f"gate: every released revision has its recorded digest ({len(released)} in spec/released.yaml)")
    return 0


def _changes_since(base: str, name: str, spec: Spec) -> list[compat.Change]:
    """The non-documentation changes to spec/`name` since git revision `base` ([] without one)."""
    from . import compat
    from .loader import SpecErrors, load_spec
    from .yamlsrc import SpecError

    if subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{base}^{{commit}}"], cwd=ROOT, capture_output=True).returncode:
        return []
    with tempfile.TemporaryDirectory() as tmp:
        # the whole spec/ folder at `base`, so that overlays find the revisions they extend
        listed = subprocess.run(["git", "ls-tree", "--name-only", f"{base}:spec"], cwd=ROOT, capture_output=True, text=True)
        for other in listed.stdout.split():
            if other.endswith(".yaml"):
                shown = subprocess.run(["git", "show", f"{base}:spec/{other}"], cwd=ROOT, capture_output=True, text=True)
                (Path(tmp) / other).write_text(shown.stdout, encoding="utf-8")
        old_path = Path(tmp) / name
        if not old_path.exists():
            return []
        try:
            old = load_spec(old_path, display_name=f"{base}:spec/{name}")
        except (SpecErrors, SpecError):
            return []
        return compat.gate(old, spec)


def record_release(files: list[Path]) -> int:
    """Record (or re-record) the release digest of each file in spec/released.yaml."""
    from . import compat, release

    released = release.read(LOCK, display="spec/released.yaml")
    for f in files:
        path = revision_file(str(f))
        if path.resolve().parent != (ROOT / "spec").resolve() or not path.exists():
            print(f"{f}: not a spec file in spec/", file=sys.stderr)
            return 1
        digest = compat.release_digest(load_or_exit(path))
        before = released.get(path.name)
        released[path.name] = digest
        was = "new" if before is None else ("unchanged" if before == digest else f"was {before:08x}")
        print(f"spec/released.yaml: {path.name} {digest:08x} ({was})")
    release.write(LOCK, released)
    return 0


def load_or_exit(path: Path) -> Spec:
    """Load a spec file, naming it relative to the repository in errors (raises SpecErrors, SpecError)."""
    from .loader import load_spec

    return load_spec(path, display_name=_display_name(path))


def generate(out: Path, langs: tuple[str, ...], use_cache: bool = True) -> int:
    """Render every language of `langs` from the newest spec into `out`; with nothing changed, do nothing."""
    store = cache.Cache() if use_cache else None
    digest = ""
    if store is not None:
        digest = store.inputs_digest(out, langs)
        if store.up_to_date(out, langs, digest):
            print(f"{_shown(out)}: up to date (no input changed since the last run; --no-cache regenerates)")
            return 0
        store.forget(out, langs)
    from .render import render

    files = spec_files()
    if not files:
        print("no spec/gcu-v*.yaml found", file=sys.stderr)
        return 1
    revisions = load_revisions()
    spec = revisions[-1]
    for lang in langs:
        for path in render(spec, lang, out, revisions, store, cache.DIR / "jinja" if use_cache else None):
            print(f"{'wrote' if path.exists() else 'removed'} {_shown(path)}")
    if store is not None:
        store.record(out, langs, digest, cache.formatter_tools(langs))
    return 0


def _shown(path: Path) -> Path:
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m generator", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    gen = sub.add_parser("generate", help="regenerate generated/ from the newest spec")
    gen.add_argument("--out", type=Path, default=ROOT / "generated")
    gen.add_argument("--lang", action="append", choices=LANGUAGES)
    gen.add_argument("--no-cache", action="store_true", help="regenerate everything from scratch (what `make check` does)")
    chk = sub.add_parser("check", help="load and check spec files; report file:line: message")
    chk.add_argument("files", nargs="+", type=Path)
    dif = sub.add_parser("diff", help="changelog between two revisions (e.g. 2.0.5 2.0.6, or spec paths)")
    dif.add_argument("old")
    dif.add_argument("new")
    gat = sub.add_parser("gate", help="fail if a released revision's wire format changed in place")
    gat.add_argument("--base", default="HEAD~1", help="the git revision that explains a change (default HEAD~1)")
    rel = sub.add_parser("release", help="record the release digests of revisions in spec/released.yaml")
    rel.add_argument("files", nargs="+", type=Path, help="spec files or revision numbers (2.0.6)")
    fp = sub.add_parser("fingerprint", help="print the wire fingerprints of a revision")
    fp.add_argument("revision", nargs="?")
    args = parser.parse_args(argv)
    try:
        if args.cmd == "generate":
            return generate(args.out, tuple(args.lang or LANGUAGES), use_cache=not args.no_cache)
        from . import compat

        if args.cmd == "diff":
            print(compat.changelog(load_or_exit(revision_file(args.old)), load_or_exit(revision_file(args.new))), end="")
            return 0
        if args.cmd == "fingerprint":
            spec = load_or_exit(revision_file(args.revision) if args.revision else spec_files()[-1])
            print(f"{spec.file}: {compat.spec_fingerprint(spec):08x}")
            for c in spec.commands_by_order:
                print(f"  0x{c.order:02X} {c.name:<16} {compat.command_fingerprint(c):08x}")
            return 0
        if args.cmd == "gate":
            return gate(args.base)
        if args.cmd == "release":
            return record_release(args.files)
        if args.cmd == "check":
            for f in args.files:
                load_or_exit(f)
            print(f"{len(args.files)} spec file(s) OK")
            return 0
        raise AssertionError(args.cmd)
    except Exception as exc:
        from .loader import SpecErrors
        from .yamlsrc import SpecError

        if isinstance(exc, SpecErrors):
            for e in exc.errors:
                print(e, file=sys.stderr)
            return 1
        if isinstance(exc, SpecError):
            print(exc, file=sys.stderr)
            return 1
        raise


if __name__ == "__main__":
    sys.exit(main())
