"""The generator: deterministic output, no timestamps, written only when changed."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from generator.__main__ import load_revisions
from generator.cache import is_cache
from generator.render import ROOT, render

REVISIONS = load_revisions()
SPEC = REVISIONS[-1]


def tree(path: Path) -> dict[str, str]:
    files = [p for p in sorted(path.rglob("*")) if p.is_file() and not is_cache(p) and not any(part.startswith(".") for part in p.parts)]
    return {str(p.relative_to(path)): p.read_text(encoding="utf-8") for p in files}


def test_output_is_deterministic_and_matches_the_committed_tree(tmp_path: Path) -> None:
    first = render(SPEC, "python", tmp_path / "a", REVISIONS)
    render(SPEC, "python", tmp_path / "b", REVISIONS)
    assert first, "the first run writes every file"
    a, b = tree(tmp_path / "a"), tree(tmp_path / "b")
    assert a == b
    committed = tree(ROOT / "generated")
    committed = {k: v for k, v in committed.items() if k.startswith("python/")}
    assert a == committed


def test_second_run_writes_nothing(tmp_path: Path) -> None:
    render(SPEC, "python", tmp_path, REVISIONS)
    assert render(SPEC, "python", tmp_path, REVISIONS) == []


def test_stale_files_are_removed(tmp_path: Path) -> None:
    render(SPEC, "python", tmp_path, REVISIONS)
    stale = tmp_path / "python" / "xfgcu" / "old_module.py"
    stale.write_text("# left over\n")
    assert stale in render(SPEC, "python", tmp_path, REVISIONS)
    assert not stale.exists()


def test_no_timestamps_and_a_banner_naming_the_spec(tmp_path: Path) -> None:
    render(SPEC, "python", tmp_path, REVISIONS)
    for name, text in tree(tmp_path).items():
        assert not re.search(r"20\d\d-\d\d-\d\d[ T]\d\d:\d\d", text), name
        copied = (ROOT / "runtime" / name).exists()  # hand-written runtime: a banner that names its source
        if copied and name.endswith(".py"):
            assert text.splitlines()[0] == f"# Copied from runtime/{name} by generator/ (make generate). Edit that file, not this copy.", (
                name
            )
            assert text.split("\n", 1)[1] == (ROOT / "runtime" / name).read_text(encoding="utf-8"), name
        elif name.endswith(".py") or name.endswith(".toml"):
            expected = "spec/gcu-v2.0.2.yaml" if "/v0_1/" in name else "spec/gcu-v2.0.6.yaml"
            assert f"Generated from {expected}" in text, name


def test_a_plain_file_among_the_templates_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Templates hold only *.j2 and *.jinja: hand-written code belongs in runtime/<lang>/."""
    import shutil

    from generator import render as r

    templates = tmp_path / "templates"
    shutil.copytree(ROOT / "templates" / "sigrok", templates / "sigrok")
    (templates / "sigrok" / "helper.py").write_text("X = 1\n")
    monkeypatch.setattr(r, "TEMPLATES", templates)
    with pytest.raises(RuntimeError, match=r"helper.py: a plain file among the templates; hand-written code lives in runtime/sigrok/"):
        render(SPEC, "sigrok", tmp_path / "out", REVISIONS, compiled=None)
