"""Command line: `python -m generator generate` and `python -m generator check FILE...`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .loader import SpecErrors, load_spec
from .model import Spec
from .render import ROOT, TEMPLATES, render
from .yamlsrc import SpecError

# Every templates/<lang>/ folder with a language.yaml is a target language.
LANGUAGES = tuple(sorted(p.parent.name for p in TEMPLATES.glob("*/language.yaml")))


def spec_files() -> list[Path]:
    return sorted((ROOT / "spec").glob("gcu-v*.yaml"), key=lambda p: [int(x) for x in p.stem[5:].split(".")])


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
    args = parser.parse_args(argv)
    try:
        if args.cmd == "check":
            for f in args.files:
                load_or_exit(f)
            print(f"{len(args.files)} spec file(s) OK")
            return 0
        files = spec_files()
        if not files:
            print("no spec/gcu-v*.yaml found", file=sys.stderr)
            return 1
        spec = load_or_exit(files[-1])
        for lang in args.lang or LANGUAGES:
            for path in render(spec, lang, args.out):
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
