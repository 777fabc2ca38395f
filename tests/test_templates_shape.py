"""Templates emit only what depends on the spec, and each stays small enough to read.

A template that reads nothing but its banner is fixed code: it belongs in runtime/<lang>/,
where it is linted and tested as the plain code it is (generator/render.py copies it with a
line naming its source). Which names a template reads is Jinja's own answer
(the names the parsed template loads and does not assign itself, with that language's delimiters;
the language's own data, `lang`, counts: a version number from language.yaml is not fixed code).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from jinja2 import nodes

from generator.render import RUNTIME, TEMPLATES, Language, environment

MAX_LINES = 600
LANGUAGES = sorted(p.parent.name for p in TEMPLATES.glob("*/language.yaml"))
# What every template is given that does not come from the spec.
NOT_THE_SPEC = {"banner", "package"}


def reads(env: Any, source: str) -> set[str]:
    """The names a template reads from what it is given (not those it assigns itself)."""
    tree = env.parse(source)
    loaded = {n.name for n in tree.find_all(nodes.Name) if n.ctx == "load"}
    stored = {n.name for n in tree.find_all(nodes.Name) if n.ctx in ("store", "param")}
    return loaded - stored - NOT_THE_SPEC


def templates(lang: str) -> list[Path]:
    return sorted((TEMPLATES / lang).rglob("*.j2"))


@pytest.mark.parametrize("lang", LANGUAGES)
def test_no_template_is_fixed_code(lang: str) -> None:
    env = environment(Language(lang), None)
    fixed = [str(src.relative_to(TEMPLATES)) for src in templates(lang) if not reads(env, src.read_text(encoding="utf-8"))]
    assert not fixed, f"templates that read nothing from the spec (move them to runtime/{lang}/): {fixed}"


@pytest.mark.parametrize("lang", LANGUAGES)
def test_no_template_is_longer_than_600_lines(lang: str) -> None:
    files = [*templates(lang), *(TEMPLATES / lang).rglob("*.jinja")]
    long = {str(p.relative_to(TEMPLATES)): n for p in files if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert not long, f"templates over {MAX_LINES} lines: {long}"


def test_the_check_can_fail(tmp_path: Path) -> None:
    """A template that prints only its banner is found; one that reads the spec is not."""
    env = environment(Language("python"), None)
    assert not reads(env, "# {{ banner }}\nX = 1\n")
    assert not reads(env, "# {{ banner }}\n{% set x = 1 %}X = {{ x }}\n")
    assert reads(env, "# {{ banner }}\nX = {{ spec.meta.document_version }}\n") == {"spec"}


def test_runtime_homes_hold_no_templates() -> None:
    assert not [p for p in RUNTIME.rglob("*") if p.suffix in (".j2", ".jinja")]
