"""The generated protocol reference (generated/docs/): complete, consistent and up to date.

One page per spec revision plus an index. Every field, bit, command, parameter, enum
value, pod code and erratum of a revision is on its page; every example packet shown
is a CRC-valid conformance vector and sits under its own command; every table is well
formed and every in-page link has its anchor.
"""

from __future__ import annotations

import binascii
import re
from pathlib import Path

import pytest

from conformance.harness import packets
from generator import compat
from generator.__main__ import load_revisions
from generator.model import Spec
from generator.render import ROOT, render

DOCS = ROOT / "generated" / "docs"
REVISIONS = load_revisions()
IDS = [r.meta.document_version for r in REVISIONS]
VECTOR_HEX = {v["hex"]: v for v in packets()}
HEX_RUN = re.compile(r"\b[0-9a-f]{144,}\b")


def page(spec: Spec) -> str:
    return (DOCS / f"gcu-v{spec.meta.document_version}.md").read_text(encoding="utf-8")


def plain(text: str) -> str:
    """The page as a reader sees its words: Markdown escapes undone, whitespace collapsed."""
    text = re.sub(r"\\(.)", r"\1", text).replace("&lt;", "<").replace("\u2011", "-").replace("\u00a0", " ")
    return " ".join(text.split())


def section(text: str, anchor: str) -> str:
    """The text from the heading with id `anchor` to the next heading of the same or a higher level."""
    start = text.index(f'<a id="{anchor}"></a>')
    line_start = text.rindex("\n", 0, start) + 1
    level = len(text[line_start:start]) - len(text[line_start:start].lstrip("#"))
    nxt = re.compile(rf"^#{{1,{level}}} ", re.M).search(text, start)
    return text[start : nxt.start() if nxt else len(text)]


def cells(row: str) -> list[str]:
    return [c.strip() for c in re.split(r"(?<!\\)\|", row.strip())[1:-1]]


def test_a_page_for_every_revision_and_an_index() -> None:
    index = (DOCS / "index.md").read_text(encoding="utf-8")
    for spec in REVISIONS:
        doc = spec.meta.document_version
        assert (DOCS / f"gcu-v{doc}.md").is_file(), doc
        assert f"(gcu-v{doc}.md)" in index, f"the index does not link V{doc}"
    assert sorted(p.name for p in DOCS.iterdir()) == sorted(["index.md", *(f"gcu-v{d}.md" for d in IDS)])


def test_pages_are_generated_deterministically_and_committed(tmp_path: Path) -> None:
    render(REVISIONS[-1], "docs", tmp_path, REVISIONS)
    out = tmp_path / "docs"
    assert sorted(p.name for p in out.iterdir()) == sorted(p.name for p in DOCS.iterdir())
    for p in out.iterdir():
        assert p.read_text(encoding="utf-8") == (DOCS / p.name).read_text(encoding="utf-8"), f"{p.name} differs from the committed page"
        assert not re.search(r"20\d\d-\d\d-\d\d[ T]\d\d:\d\d", p.read_text(encoding="utf-8")), p.name
    assert render(REVISIONS[-1], "docs", tmp_path, REVISIONS) == [], "a second run must write nothing"


@pytest.mark.parametrize("spec", REVISIONS, ids=IDS)
def test_every_name_of_the_revision_is_on_its_page(spec: Spec) -> None:
    text = page(spec)
    assert text.startswith(f"<!-- Generated from {spec.file} "), "banner"
    missing = []
    for fr in spec.frames:
        frame = section(text, f"frame-{fr.name}")
        for f in fr.fields:
            missing += [f"{fr.name}.{f.name}"] if f"`{f.name}`" not in frame else []
            missing += [f"{fr.name}.{f.name}.{b.name}" for b in f.bits if f"`{b.name}`" not in text]
    for c in spec.commands:
        cmd = section(text, f"cmd-{c.name}")
        missing += [c.name] if f"(`{c.name}`)" not in cmd else []
        missing += [f"{c.name}.{p.name}" for p in c.named_params if f"`{p.name}`" not in cmd]
        missing += [f"{c.name} state {s.name}" for s in c.states if f"`{s.name}`" not in cmd]
        missing += [f"{c.name} constant" for p in c.params if p.const is not None and f"constant `0x{p.const:02X}`" not in cmd]
    for e in spec.enums:
        table = section(text, "pod-codes" if e.name == "pod_code" else f"enum-{e.name}")
        missing += [f"{e.name}.{v.name}" for v in e.values if f"`{v.name}`" not in table]
        missing += [
            f"pod code {v.value} {v.model}" for v in e.values if v.model and f"| {v.value} | `0x{v.value:02X}` | {v.model} |" not in table
        ]
    words = plain(text)
    for er in spec.errata:
        missing += [er.id] if f'<a id="{er.id.lower()}"></a>{er.id}' not in text else []
        missing += [f"{er.id} evidence"] if " ".join(er.evidence.split()) not in words else []
        missing += [f"{er.id} resolution"] if " ".join(er.resolution.split()) not in words else []
    missing += [f"control value {k}" for k in spec.control_values if f"`{k}`" not in section(text, "control-values")]
    assert not missing, f"V{spec.meta.document_version} lacks: {missing}"


@pytest.mark.parametrize("spec", REVISIONS, ids=IDS)
def test_every_example_shown_is_a_crc_valid_vector_under_its_command(spec: Spec) -> None:
    text = page(spec)
    shown = HEX_RUN.findall(text)
    for hx in shown:
        assert hx in VECTOR_HEX, f"{hx[:40]}... is not a conformance vector"
        data = bytes.fromhex(hx)
        assert binascii.crc_hqx(data[:-2], 0) == int.from_bytes(data[-2:], "big"), VECTOR_HEX[hx]["id"]
        assert int.from_bytes(data[2:4], "little") == len(data)
        cmd = next(c for c in spec.commands if c.order == data[69])
        assert hx in section(text, f"cmd-{cmd.name}"), f"{VECTOR_HEX[hx]['id']} is not under {cmd.name}"
    # the document's examples are V0.2 packets: shown on every V0.2 page, each once
    same_version = [h for h in VECTOR_HEX if bytes.fromhex(h)[4] == spec.version]
    assert sorted(shown) == sorted(same_version)


@pytest.mark.parametrize("name", ["index", *(f"gcu-v{d}" for d in IDS)])
def test_tables_are_well_formed_and_links_resolve(name: str) -> None:
    text = (DOCS / f"{name}.md").read_text(encoding="utf-8")
    lines = text.splitlines()
    in_code = False
    i = 0
    while i < len(lines):
        if lines[i].startswith("```"):
            in_code = not in_code
        if not in_code and lines[i].startswith("|"):
            block = []
            while i < len(lines) and lines[i].startswith("|"):
                block.append(lines[i])
                i += 1
            width = len(cells(block[0]))
            assert len(block) >= 2 and re.fullmatch(r"\|(\s*:?-+:?\s*\|)+", block[1]), f"{name}: table without separator: {block[0]}"
            for row in block:
                assert len(cells(row)) == width, f"{name}: {len(cells(row))} cells, the header has {width}: {row[:120]}"
            continue
        i += 1
    anchors = set(re.findall(r'<a id="([^"]+)"></a>', text))
    for target in re.findall(r"\]\(#([^)]+)\)", text):
        assert target in anchors, f"{name}: link to #{target} has no anchor"
    for target in re.findall(r"\]\(([^)#]+\.md)(?:#[^)]*)?\)", text):
        assert (DOCS / target).is_file(), f"{name}: link to {target}"


@pytest.mark.parametrize("spec", REVISIONS, ids=IDS)
def test_support_matrix_is_the_spec_with_inferred_cells_marked(spec: Spec) -> None:
    matrix = section(page(spec), "support-matrix")
    got: dict[tuple[str, int], tuple[bool, bool]] = {}
    for table in (t for t in matrix.split("\n\n") if t.startswith("| Model |")):
        lines = table.splitlines()
        commands = [re.findall(r"#cmd-([a-z0-9_]+)", c)[0] for c in cells(lines[0])[2:]]
        for line in lines[2:]:
            row_cells = cells(line)
            for cmd, cell in zip(commands, row_cells[2:], strict=True):
                assert cell[:1] in ("✓", "–"), cell
                got[(cmd, int(row_cells[1]))] = (cell.startswith("✓"), "<sup>" in cell)
    want = {
        (r.command.name, m.value): (ok, m.model in r.inferred)
        for r in spec.support.rows
        for m, ok in zip(spec.support.models, r.supported, strict=True)
    }
    assert got == want
    inferred = section(matrix, "inferred-cells") if spec.support.rows else ""
    for row in spec.support.rows:
        for model in row.inferred:
            assert f"[`{row.command.name}`](#cmd-{row.command.name}) | {model} |" in inferred, (row.command.name, model)
    marks = sorted(int(n) for n in re.findall(r"<sup>\\\*(\d+)</sup>", matrix))
    assert marks == list(range(1, sum(len(r.inferred) for r in spec.support.rows) + 1))


@pytest.mark.parametrize("spec", REVISIONS, ids=IDS)
def test_changelog_and_unknowns(spec: Spec) -> None:
    text = page(spec)
    changes = section(text, "changes")
    i = REVISIONS.index(spec)
    if i == 0:
        assert "oldest revision" in changes
    else:
        diff = compat.diff(REVISIONS[i - 1], spec)
        for kind in compat.KINDS:
            assert f"### {kind} ({sum(c.kind == kind for c in diff)})" in changes
        for c in diff:
            assert f"- `{c.where}`:" in changes, str(c)
    unknowns = spec.meta.unknowns or ()
    if unknowns:
        words = plain(section(text, "unknowns"))
        for u in unknowns:
            assert " ".join(u.about.split()) in words and " ".join(u.why.split()) in words, u.about
    else:
        assert 'id="unknowns"' not in text
