"""Render one language's templates from the model into generated/<lang>/.

Each templates/<lang>/ folder holds `language.yaml` (naming rules, reserved
words, type maps, Jinja delimiters: the language as data), optionally
`filters.py` (a FILTERS dict of Jinja filters for that language), Jinja templates
(`*.j2`, rendered) and macro libraries (`*.jinja`, imported by templates); nothing else.
Hand-written support code (the runtime: code that does not depend on the spec) lives in
runtime/<lang>/, is linted and tested as the plain code it is, and is copied into the output
with a line that names its source (`copied_banner` in language.yaml, per file pattern; files
that take no comment, such as JSON or a licence text, are copied as they are). Output paths
mirror the template and runtime paths, with `{package}` replaced by the language's package name.
Files are written only when their content changes; files the generator no
longer produces are removed, so generated/<lang>/ is exactly the output.

Compiled templates are kept in Jinja's bytecode cache (build/cache/generate/jinja),
and with a `cache.Cache` formatted files are kept too, so that only what renders
differently goes through the formatters; the formatters run side by side.
"""

from __future__ import annotations

import fnmatch
import hashlib
import importlib.util
import keyword
import os
import re
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, TypeVar

import jinja2
import yaml

from . import cache as c
from . import compat, examples
from . import model as m

ROOT = Path(__file__).resolve().parent.parent
TEMPLATES = ROOT / "templates"
RUNTIME = ROOT / "runtime"
V = TypeVar("V")


def camel(name: str) -> str:
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)


def upper(name: str) -> str:
    return name.upper()


class Language:
    def __init__(self, name: str) -> None:
        self.name = name
        self.dir = TEMPLATES / name
        text = (self.dir / "language.yaml").read_text(encoding="utf-8")
        self.data: dict[str, Any] = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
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
    return spec.meta.protocol_version_name.lower().replace(".", "_")


def version_view(build: Callable[[m.Spec, m.Spec], V]) -> Callable[[m.Spec, Any], V]:
    """A target's per-version view filter: `build(spec, newest)` once per (spec, newest) pair.

    The filter is called as `spec | version(protocols)` (protocols oldest first) from many
    templates; the view is computed on the first call and kept with both specs, so that their
    ids stay theirs.
    """
    views: dict[tuple[int, int], tuple[m.Spec, m.Spec, V]] = {}

    def view(spec: m.Spec, protocols: Any) -> V:
        newest = tuple(protocols)[-1]
        key = (id(spec), id(newest))
        if key not in views:
            views[key] = (spec, newest, build(spec, newest))
        return views[key][2]

    view.__doc__ = build.__doc__
    return view


def hex_literal(value: int, width: int = 2) -> str:
    """0x1C; a negative value as -0x01 (a valid literal in Python, C and Rust)."""
    return f"-0x{-value:0{width}X}" if value < 0 else f"0x{value:0{width}X}"


def scale_expr(scale: float) -> tuple[str, str]:
    """(operator, operand) to turn a raw integer into engineering units exactly where possible."""
    inverse = 1 / scale
    if abs(inverse - round(inverse)) < 1e-9:
        return "/", str(round(inverse))
    return "*", repr(scale)


def environment(lang: Language, compiled: Path | None = None) -> jinja2.Environment:
    """The language's Jinja environment; with `compiled`, its templates' bytecode is kept under that folder."""
    delims = lang.data.get("delimiters", {})
    options: dict[str, Any] = dict(keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True, autoescape=False, **delims)
    bytecode_cache = None
    if compiled is not None:
        # Jinja keys its bytecode on the template's name and source only; the options that change
        # the compiled code (delimiters, whitespace control) and the versions key the folder.
        key = repr((jinja2.__version__, sys.version, sorted(options.items())))
        folder = compiled / f"{lang.name}-{hashlib.sha256(key.encode()).hexdigest()[:16]}"
        try:
            folder.mkdir(parents=True, exist_ok=True)
            bytecode_cache = jinja2.FileSystemBytecodeCache(str(folder))
        except OSError:
            pass  # a read-only tree: compile every time
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(lang.dir)),
        undefined=jinja2.StrictUndefined,
        bytecode_cache=bytecode_cache,
        **options,
    )
    env.filters.update(
        camel=camel,
        upper=upper,
        ident=lang.ident,
        hex=hex_literal,
        hint=lambda f: lang.type_of(f, "hint"),
        fmt=lambda f: f.struct_format,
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


def render(
    spec: m.Spec,
    lang_name: str,
    out_root: Path,
    revisions: tuple[m.Spec, ...] = (),
    cache: c.Cache | None = None,
    compiled: Path | None = c.DIR / "jinja",
) -> list[Path]:
    """Render `lang_name` for `spec` into out_root/<lang>; return the files written or removed.

    `revisions` are all the spec revisions, oldest first (default: just `spec`). A template whose
    path contains `{revision}` is rendered once per revision, with `spec` set to that revision;
    one whose path contains `{protocol}` once per protocol version (its newest revision), as
    `protocol_name(spec)` (v0_2). Templates also see `protocols`, those revisions by version.
    Templates also see `revisions`, `examples` (the document's example packets by direction and
    order) and `changelog(old, new)` (a list of compat.Change).

    With `cache`, formatted files are taken from it when their unformatted text is unchanged.
    `compiled` is the folder of the compiled templates (None: compile them every time).
    """
    lang = Language(lang_name)
    env = environment(lang, compiled)
    revisions = revisions or (spec,)
    protocols = m.protocols(revisions)
    env.globals.update(
        revisions=revisions,
        protocols=protocols,
        examples={d: examples.by_order(d) for d in ("host", "gcu")},
        changelog=compat.diff,
    )
    out_dir = out_root / lang_name
    package = lang.data.get("package", "")
    produced: dict[Path, str] = {}
    rendered: list[Path] = []
    for src in sorted(p for p in lang.dir.rglob("*") if p.is_file()):
        rel = src.relative_to(lang.dir)
        if str(rel) in ("language.yaml", "filters.py") or rel.suffix == ".jinja" or c.is_cache(rel):
            continue  # language data, filters and macro libraries (*.jinja) are not outputs
        per = revisions if "{revision}" in str(rel) else protocols if "{protocol}" in str(rel) else (spec,)
        for rev in per:
            name = str(rel).replace("{package}", package).replace("{revision}", rev.meta.document_version)
            target = out_dir / name.replace("{protocol}", protocol_name(rev))
            if src.suffix == ".j2":
                doc, proto = rev.meta.document_version, rev.meta.protocol_version_name
                banner = lang.data["banner"].format(spec=rev.file, document=doc, protocol=proto)
                text = env.get_template(rel.as_posix()).render(spec=rev, banner=banner, package=package)
                produced[target.with_suffix("")] = text
                rendered.append(target.with_suffix(""))
            else:
                raise RuntimeError(
                    f"{_shown(src)}: a plain file among the templates; hand-written code lives in "
                    f"runtime/{lang_name}/ (copied with a banner), templates hold only *.j2 and *.jinja"
                )
    runtime_dir = RUNTIME / lang_name
    for src in sorted(p for p in runtime_dir.rglob("*") if p.is_file() and not c.is_cache(p.relative_to(runtime_dir))):
        rel = src.relative_to(runtime_dir)
        target = out_dir / str(rel).replace("{package}", package)
        if target in produced:
            raise RuntimeError(f"{_shown(src)}: also rendered from a template ({target.relative_to(out_root)})")
        produced[target] = copied(lang, src)
    produced.update(_format_all(lang, {path: produced[path] for path in rendered}, cache))
    changed = []
    for path, text in produced.items():
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            changed.append(path)
    if out_dir.exists():
        for path in sorted(out_dir.rglob("*"), reverse=True):
            if path.is_file() and path not in produced and not c.is_cache(path):
                path.unlink()
                changed.append(path)
            elif path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    return changed


def _shown(path: Path) -> str:
    """A path as errors show it: relative to the repository where it is inside it."""
    return path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else str(path)


def copied(lang: Language, src: Path) -> str:
    """A runtime file as it goes into the output: its text, after a line that names its source."""
    text = src.read_text(encoding="utf-8")
    source = _shown(src)
    for pattern, banner in lang.data.get("copied_banner", {}).items():
        if fnmatch.fnmatch(src.name, pattern):
            line = str(banner).format(source=source)
            if text.startswith("#!"):  # a script's first line stays first
                first, _, rest = text.partition("\n")
                return f"{first}\n{line}\n{rest}"
            return f"{line}\n{text}"
    return text


def _formatters(lang: Language, path: Path) -> list[list[str]]:
    """The formatter command lines for a generated file, in order ({path} filled in)."""
    out = []
    for pattern, commands in lang.data.get("formatter", {}).items():
        if fnmatch.fnmatch(path.name, pattern):
            out += [[a.format(path=path.name) for a in argv] for argv in commands]
    return out


def _format_all(lang: Language, texts: dict[Path, str], cache: c.Cache | None) -> dict[Path, str]:
    """Pass each generated file through its formatters; with `cache`, only those it has not seen."""
    done: dict[Path, str] = {}
    todo: dict[Path, tuple[list[list[str]], str | None]] = {}
    for path, text in texts.items():
        argvs = _formatters(lang, path)
        if not argvs:
            done[path] = text
            continue
        key = None
        if cache is not None:
            versions = cache.tool_versions(c.find_tool(a[0]) or f"missing:{a[0]}" for a in argvs)
            key = cache.format_key(lang.name, argvs, list(versions.values()), path.name, text)
            hit = cache.formatted(lang.name, key)
            if hit is not None:
                done[path] = hit
                continue
        todo[path] = (argvs, key)
    if todo:
        with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 1)) as pool:
            futures = {path: pool.submit(_format, path, argvs, texts[path]) for path, (argvs, _) in todo.items()}
            for path, future in futures.items():
                done[path] = future.result()
                key = todo[path][1]
                if cache is not None and key is not None:
                    cache.store_formatted(lang.name, key, done[path])
    if cache is not None:
        cache.prune_formatted(lang.name)
    return {path: done[path] for path in texts}


def _format(path: Path, argvs: list[list[str]], text: str) -> str:
    """Pass a generated file through formatter command lines (stdin -> stdout), in order."""
    for cmd in argvs:
        exe = c.find_tool(cmd[0])
        if exe is None:
            raise RuntimeError(f"formatter {cmd[0]!r} not found; run `make generate` (it installs the tools)")
        done = subprocess.run([exe, *cmd[1:]], input=text, capture_output=True, text=True, check=False, cwd=ROOT)
        if done.returncode != 0:
            raise RuntimeError(f"{cmd[0]} failed on {path.name}:\n{done.stderr}")
        text = done.stdout
    return text
