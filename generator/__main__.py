"""Command line: `python -m generator generate` and `python -m generator check FILE...`."""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from . import compat
from .loader import SpecErrors, load_spec
from .model import Spec
from .render import ROOT, TEMPLATES, render
from .yamlsrc import SpecError

# Every templates/<lang>/ folder with a language.yaml is a target language.
LANGUAGES = tuple(sorted(p.parent.name for p in TEMPLATES.glob("*/language.yaml")))


def spec_files() -> list[Path]:
    return sorted((ROOT / "spec").glob("gcu-v*.yaml"), key=lambda p: [int(x) for x in p.stem[5:].split(".")])


def load_revisions() -> tuple[Spec, ...]:
    """Every spec revision, oldest first."""
    return tuple(load_or_exit(f) for f in spec_files())


def revision_file(name: str) -> Path:
    """A revision number (2.0.6) or a path to a spec file."""
    path = Path(name)
    if path.suffix in (".yaml", ".yml"):
        return path
    return ROOT / "spec" / f"gcu-v{name}.yaml"


def gate(base: str) -> int:
    """Compare every spec file with its version at `base`; only documentation may change in place."""
    if subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{base}^{{commit}}"], cwd=ROOT, capture_output=True).returncode:
        print(f"gate: no git revision {base!r} to compare with; nothing to check")
        return 0
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        # the whole spec/ folder at `base`, so that overlays find the revisions they extend
        listed = subprocess.run(["git", "ls-tree", "--name-only", f"{base}:spec"], cwd=ROOT, capture_output=True, text=True)
        for name in listed.stdout.split():
            if name.endswith(".yaml"):
                shown = subprocess.run(["git", "show", f"{base}:spec/{name}"], cwd=ROOT, capture_output=True, text=True)
                (Path(tmp) / name).write_text(shown.stdout, encoding="utf-8")
        for path in spec_files():
            rel = path.relative_to(ROOT).as_posix()
            old_path = Path(tmp) / path.name
            if not old_path.exists():
                print(f"gate: {rel} is new since {base}")
                continue
            try:
                old = load_spec(old_path, display_name=f"{base}:{rel}")
            except (SpecErrors, SpecError):
                print(f"gate: {base}:{rel} does not load; skipping it")
                continue
            violations = compat.gate(old, load_or_exit(path))
            for v in violations:
                print(f"{rel}: {v.kind} change to a released revision: {v}", file=sys.stderr)
            failed += len(violations)
    if failed:
        print("gate: a released revision's wire format may not change in place; add a new spec/gcu-v<doc>.yaml", file=sys.stderr)
        return 1
    print(f"gate: no wire changes to released revisions since {base}")
    return 0


def load_or_exit(path: Path) -> Spec:
    try:
        rel = path.resolve().relative_to(ROOT)
        return load_spec(path, display_name=str(rel))
    except ValueError:
        return load_spec(path)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m generator", description=__doc__)
    sub = parser.add_subparsers(dest="cmd", required=True)
    gen = sub.add_parser("generate", help="regenerate generated/ from the newest spec")
    gen.add_argument("--out", type=Path, default=ROOT / "generated")
    gen.add_argument("--lang", action="append", choices=LANGUAGES)
    chk = sub.add_parser("check", help="load and check spec files; report file:line: message")
    chk.add_argument("files", nargs="+", type=Path)
    dif = sub.add_parser("diff", help="changelog between two revisions (e.g. 2.0.5 2.0.6, or spec paths)")
    dif.add_argument("old")
    dif.add_argument("new")
    gat = sub.add_parser("gate", help="fail if a committed revision's wire format changed in place")
    gat.add_argument("--base", default="HEAD~1", help="the git revision to compare with (default HEAD~1)")
    fp = sub.add_parser("fingerprint", help="print the wire fingerprints of a revision")
    fp.add_argument("revision", nargs="?")
    args = parser.parse_args(argv)
    try:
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
        if args.cmd == "check":
            for f in args.files:
                load_or_exit(f)
            print(f"{len(args.files)} spec file(s) OK")
            return 0
        files = spec_files()
        if not files:
            print("no spec/gcu-v*.yaml found", file=sys.stderr)
            return 1
        revisions = load_revisions()
        spec = revisions[-1]
        for lang in args.lang or LANGUAGES:
            for path in render(spec, lang, args.out, revisions):
                shown = path.relative_to(args.out.parent) if path.is_relative_to(args.out.parent) else path
                print(f"{'wrote' if path.exists() else 'removed'} {shown}")
        return 0
    except SpecErrors as exc:
        for e in exc.errors:
            print(e, file=sys.stderr)
        return 1
    except SpecError as exc:
        print(exc, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
