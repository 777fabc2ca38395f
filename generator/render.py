"""Render one language's templates from the model into generated/<lang>/.

Each templates/<lang>/ folder holds `language.yaml` (naming rules, reserved
words, type maps, Jinja delimiters: the language as data), optionally
`filters.py` (a FILTERS dict of Jinja filters for that language), Jinja templates
(`*.j2`, rendered), macro libraries (`*.jinja`, imported by templates)
and plain files (copied). Output paths mirror the template
paths, with `{package}` replaced by the language's package name.
Files are written only when their content changes; files the generator no
longer produces are removed, so generated/<lang>/ is exactly the output.
"""

from __future__ import annotations

import fnmatch
import importlib.util
import keyword
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import jinja2
import yaml

from . import compat, examples
from . import model as m

ROOT = Path(__file__).resolve().parent.parent
TEMPLATES = ROOT / "templates"


def camel(name: str) -> str:
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)


def upper(name: str) -> str:
    return name.upper()


class Language:
    def __init__(self, name: str) -> None:
        self.name = name
        self.dir = TEMPLATES / name
        self.data: dict[str, Any] = yaml.safe_load((self.dir / "language.yaml").read_text(encoding="utf-8"))
        self.reserved = set(self.data.get("reserved", []))
        if name == "python":
            self.reserved |= set(keyword.kwlist) | set(keyword.softkwlist)

    def ident(self, name: str) -> str:
        """A name safe to use as an identifier in this language."""
        return name + "_" if name in self.reserved else name

    def type_of(self, fld: m.Field, key: str) -> str:
        entry = self.data["types"][fld.type]
        return str(entry[key]).format(size=fld.size)

    def unit_suffix(self, unit: str) -> str:
        return str(self.data["unit_suffix"].get(unit, self.data["unit_suffix"][""]))


def protocol_name(spec: m.Spec) -> str:
    """An identifier for the protocol version of `spec`: V0.2 -> v0_2."""
    return str(spec.meta["protocol_version_name"]).lower().replace(".", "_")


def hex_literal(value: int, width: int = 2) -> str:
    """0x1C; a negative value as -0x01 (a valid literal in Python, C and Rust)."""
    return f"-0x{-value:0{width}X}" if value < 0 else f"0x{value:0{width}X}"


def scale_expr(scale: float) -> tuple[str, str]:
    """(operator, operand) to turn a raw integer into engineering units exactly where possible."""
    inverse = 1 / scale
    if abs(inverse - round(inverse)) < 1e-9:
        return "/", str(round(inverse))
    return "*", repr(scale)


def environment(lang: Language) -> jinja2.Environment:
    delims = lang.data.get("delimiters", {})
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(lang.dir)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
        **delims,
    )
    env.filters.update(
        camel=camel,
        upper=upper,
        ident=lang.ident,
        hex=hex_literal,
        hint=lambda f: lang.type_of(f, "hint"),
        fmt=lambda f: lang.type_of(f, "struct"),
        suffix=lang.unit_suffix,
        scale_expr=scale_expr,
        decimals=m.scale_decimals,
        wrap=_wrap,
        protocol_name=protocol_name,
        zip_supported=lambda models, flags: [str(v.value) for v, ok in zip(models, flags, strict=True) if ok],
    )
    env.globals.update(lang=lang.data, limits=m.type_limits)
    env.filters.update(fingerprint=compat.command_fingerprint, spec_fingerprint=compat.spec_fingerprint)
    env.filters.update(_language_filters(lang))
    return env


def _language_filters(lang: Language) -> dict[str, Any]:
    """The FILTERS of templates/<lang>/filters.py, if the language has one (nunavut-style)."""
    path = lang.dir / "filters.py"
    if not path.exists():
        return {}
    spec = importlib.util.spec_from_file_location(f"_filters_{lang.name}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses and typing look their module up here
    spec.loader.exec_module(module)
    return dict(module.FILTERS)


def _wrap(text: str, width: int = 88, indent: str = "") -> str:
    words = re.split(r"\s+", text.strip())
    lines: list[str] = []
    line = ""
    for word in words:
        if line and len(indent) + len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    if line:
        lines.append(line)
    return ("\n" + indent).join(lines)


def render(spec: m.Spec, lang_name: str, out_root: Path, revisions: tuple[m.Spec, ...] = ()) -> list[Path]:
    """Render `lang_name` for `spec` into out_root/<lang>; return the files written or removed.

    `revisions` are all the spec revisions, oldest first (default: just `spec`). A template whose
    path contains `{revision}` is rendered once per revision, with `spec` set to that revision;
    one whose path contains `{protocol}` once per protocol version (its newest revision), as
    `protocol_name(spec)` (v0_2). Templates also see `protocols`, those revisions by version.
    Templates also see `revisions`, `examples` (the document's example packets by direction and
    order) and `changelog(old, new)` (a list of compat.Change).
    """
    lang = Language(lang_name)
    env = environment(lang)
    revisions = revisions or (spec,)
    newest_per_version = {r.version: r for r in revisions}  # revisions are oldest first
    protocols = tuple(newest_per_version[v] for v in sorted(newest_per_version))
    env.globals.update(
        revisions=revisions,
        protocols=protocols,
        examples={d: examples.by_order(d) for d in ("host", "gcu")},
        changelog=compat.diff,
    )
    out_dir = out_root / lang_name
    package = lang.data.get("package", "")
    produced: dict[Path, str] = {}
    for src in sorted(p for p in lang.dir.rglob("*") if p.is_file()):
        rel = src.relative_to(lang.dir)
        if str(rel) in ("language.yaml", "filters.py") or rel.suffix == ".jinja" or _is_cache(rel):
            continue  # language data, filters and macro libraries (*.jinja) are not outputs
        per = revisions if "{revision}" in str(rel) else protocols if "{protocol}" in str(rel) else (spec,)
        for rev in per:
            name = str(rel).replace("{package}", package).replace("{revision}", rev.meta["document_version"])
            target = out_dir / name.replace("{protocol}", protocol_name(rev))
            if src.suffix == ".j2":
                doc, proto = rev.meta["document_version"], rev.meta["protocol_version_name"]
                banner = lang.data["banner"].format(spec=rev.file, document=doc, protocol=proto)
                text = env.get_template(rel.as_posix()).render(spec=rev, banner=banner, package=package)
                produced[target.with_suffix("")] = _format(lang, target.with_suffix(""), text)
            else:
                produced[target] = src.read_text(encoding="utf-8")
    changed = []
    for path, text in produced.items():
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            changed.append(path)
    if out_dir.exists():
        for path in sorted(out_dir.rglob("*"), reverse=True):
            if path.is_file() and path not in produced and not _is_cache(path):
                path.unlink()
                changed.append(path)
            elif path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    return changed


def _format(lang: Language, path: Path, text: str) -> str:
    """Pass a generated file through the language's formatters for its file type, if any."""
    for pattern, commands in lang.data.get("formatter", {}).items():
        if fnmatch.fnmatch(path.name, pattern):
            for argv in commands:
                cmd = [a.format(path=path.name) for a in argv]
                exe = shutil.which(cmd[0], path=str(Path(sys.executable).parent)) or shutil.which(cmd[0])
                if exe is None:
                    raise RuntimeError(f"formatter {cmd[0]!r} not found; run `make generate` (it installs the tools)")
                done = subprocess.run([exe, *cmd[1:]], input=text, capture_output=True, text=True, check=False, cwd=ROOT)
                if done.returncode != 0:
                    raise RuntimeError(f"{cmd[0]} failed on {path.name}:\n{done.stderr}")
                text = done.stdout
    return text


def _is_cache(path: Path) -> bool:
    return any(part in {"__pycache__", ".mypy_cache", ".ruff_cache", ".pytest_cache"} or part.endswith(".egg-info") for part in path.parts)
