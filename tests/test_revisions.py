"""The reconstructed revisions, and their changelogs against the document's own revision history."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from generator import compat
from generator.loader import SpecErrors, load_spec

ROOT = Path(__file__).resolve().parent.parent


def changes(old: str, new: str) -> list[compat.Change]:
    a, b = load_spec(ROOT / "spec" / f"gcu-v{old}.yaml"), load_spec(ROOT / "spec" / f"gcu-v{new}.yaml")
    return compat.diff(a, b)


def has(found: list[compat.Change], kind: str, where: str, words: str) -> bool:
    return any(c.kind == kind and c.where == where and words in c.what for c in found)


# V2.0.6's revision history, item by item, and the change each must produce.
HISTORY_2_0_6 = [
    ("1.1 angle control 1 -> angle control", compat.COMPATIBLE, "enums.pod_mode", "0x10 renamed angle_control_1 -> angle_control"),
    ("1.1 angle control 2 -> FPV", compat.COMPATIBLE, "enums.pod_mode", "0x1C renamed angle_control_2 -> fpv"),
    ("2.2 pod-function command descriptions", compat.DOCS, "commands.angle_control", "description changed"),
    ("4 Appendix 8 added", compat.DOCS, "support", "supported-command list added"),
]
HISTORY_2_0_5 = [
    ("protocol V0.1 -> V0.2", compat.BREAKING, "packet.version", "1 -> 2"),
    ("2.1 FPV -> angle control 1", compat.COMPATIBLE, "enums.pod_mode", "0x10 renamed fpv -> angle_control_1"),
    ("2.1 angle control 2 added", compat.COMPATIBLE, "enums.pod_mode", "0x1C angle_control_2 added"),
    ("2.2 camera status -> pod status", compat.COMPATIBLE, "gcu_main.camera_status", "renamed pod_status"),
    ("3.1 error code", compat.COMPATIBLE, "gcu_sub.error_code", "added (u16 at byte 41)"),
    ("3.2 thermal camera status", compat.COMPATIBLE, "gcu_sub.thermal_status", "added (u8 at byte 63)"),
    ("3.3 camera status", compat.COMPATIBLE, "gcu_sub.camera_status", "added (u16 at byte 64)"),
    ("3.4 time zone", compat.COMPATIBLE, "gcu_sub.time_zone", "added (s8 at byte 66)"),
    ("4.1 OSD coordinate", compat.COMPATIBLE, "commands.osd_coordinate", "order 0x06 added"),
    ("4.1 image auto reverse", compat.COMPATIBLE, "commands.image_reverse", "order 0x07 added"),
    ("4.1 time zone setting", compat.COMPATIBLE, "commands.time_zone", "order 0x08 added"),
    ("4.3 angle control 2", compat.COMPATIBLE, "commands.angle_control_2", "order 0x1C added"),
    ("4.4 palette [0,100] -> [0,10]", compat.BREAKING, "commands.palette.palette", "range [0, 100] -> [0, 10]"),
    ("4.5 area temperature", compat.COMPATIBLE, "commands.area_temp", "order 0x30 added"),
    ("4.5 temperature alert", compat.COMPATIBLE, "commands.temp_alert", "order 0x31 added"),
    ("4.5 isotherm", compat.COMPATIBLE, "commands.isotherm", "order 0x32 added"),
    ("4.5 spot temperature", compat.COMPATIBLE, "commands.spot_temp", "order 0x33 added"),
    ("4.6 pic-in-pic specified mode", compat.COMPATIBLE, "commands.pip.mode", "range [0, 0] -> [0, 4]"),
    ("4.7 target detection", compat.COMPATIBLE, "commands.detection", "order 0x75 added"),
    ("4.7 digital zoom", compat.COMPATIBLE, "commands.digital_zoom", "order 0x76 added"),
]


@pytest.mark.parametrize(("item", "kind", "where", "words"), HISTORY_2_0_6, ids=[h[0] for h in HISTORY_2_0_6])
def test_changelog_2_0_5_to_2_0_6_matches_the_history(item: str, kind: str, where: str, words: str) -> None:
    assert has(changes("2.0.5", "2.0.6"), kind, where, words), item


@pytest.mark.parametrize(("item", "kind", "where", "words"), HISTORY_2_0_5, ids=[h[0] for h in HISTORY_2_0_5])
def test_changelog_2_0_2_to_2_0_5_matches_the_history(item: str, kind: str, where: str, words: str) -> None:
    assert has(changes("2.0.2", "2.0.5"), kind, where, words), item


def test_2_0_5_and_2_0_6_share_the_wire() -> None:
    # V2.0.6 only renamed and re-described: no byte means something else.
    assert not [c for c in changes("2.0.5", "2.0.6") if c.kind == compat.BREAKING]


def test_nothing_unexplained_changes_between_revisions() -> None:
    explained_6 = {(k, w) for _, k, w, _ in HISTORY_2_0_6}
    explained_5 = {(k, w) for _, k, w, _ in HISTORY_2_0_5}
    extra_6 = [c for c in changes("2.0.5", "2.0.6") if c.kind != compat.DOCS and (c.kind, c.where) not in explained_6]
    assert [str(c) for c in extra_6 if not c.where.startswith("commands.")] == []
    extra_5 = [c for c in changes("2.0.2", "2.0.5") if (c.kind, c.where) not in explained_5 and c.kind != compat.DOCS]
    # what remains is bookkeeping of the same items: enums of the new commands, the reserved bytes they replace
    assert all(c.where.startswith(("enums.", "gcu_sub.reserved", "commands.fpv")) for c in extra_5), [str(c) for c in extra_5]


def test_overlays_do_not_copy_the_base() -> None:
    for rev in ("2.0.5", "2.0.2"):
        text = (ROOT / "spec" / f"gcu-v{rev}.yaml").read_text(encoding="utf-8")
        assert text.count("\n") < 150 and "extends:" in text


def test_unknowns_are_marked() -> None:
    for rev in ("2.0.5", "2.0.2"):
        text = (ROOT / "spec" / f"gcu-v{rev}.yaml").read_text(encoding="utf-8")
        assert "unknowns:" in text and text.count("unknown") >= 4


def test_unknown_notes_reach_the_model() -> None:
    """The per-item `unknown` notes are in the typed model, with the place they belong to."""
    old = dict(load_spec(ROOT / "spec" / "gcu-v2.0.2.yaml").unknowns)
    assert any(where.startswith("gcu_sub.") and "bytes 41-42" in note for where, note in old.items()), old
    assert any("bytes 63-68" in note for note in old.values())
    assert dict(load_spec(ROOT / "spec" / "gcu-v2.0.5.yaml").unknowns)
    assert load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml").unknowns == ()


def test_protocol_versions() -> None:
    assert load_spec(ROOT / "spec" / "gcu-v2.0.2.yaml").version == 1
    assert load_spec(ROOT / "spec" / "gcu-v2.0.5.yaml").version == 2


def test_overlay_errors_point_into_the_overlay(tmp_path: Path) -> None:
    (tmp_path / "gcu-v2.0.6.yaml").write_text((ROOT / "spec" / "gcu-v2.0.6.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    text = (ROOT / "spec" / "gcu-v2.0.5.yaml").read_text(encoding="utf-8")
    bad = text.replace("  - {op: set, at: commands/fpv/title,", "  - {op: set, at: commands/fpvv/title,")
    (tmp_path / "gcu-v2.0.5.yaml").write_text(bad, encoding="utf-8")
    line = bad[: bad.index("commands/fpvv/title")].count("\n") + 1
    with pytest.raises(Exception) as info:
        load_spec(tmp_path / "gcu-v2.0.5.yaml")
    assert f"gcu-v2.0.5.yaml:{line}: patch: commands/fpvv/title: no item named 'fpvv'" in str(info.value)
    # a patched value that breaks a rule is reported at the patch's line
    bad2 = text.replace("value: {name: angle_control_2, value: 0x1C,", "value: {name: angle_control_2, value: 0x11,")
    (tmp_path / "gcu-v2.0.5.yaml").write_text(bad2, encoding="utf-8")
    line2 = bad2[: bad2.index("value: {name: angle_control_2, value: 0x11,")].count("\n") + 1
    with pytest.raises(SpecErrors) as info2:
        load_spec(tmp_path / "gcu-v2.0.5.yaml")
    assert any(
        e.file.endswith("gcu-v2.0.5.yaml") and abs(e.line - line2) <= 1 and "duplicate value 17" in e.message for e in info2.value.errors
    ), str(info2.value)


def test_make_diff_prints_the_changelog() -> None:
    done = subprocess.run(["make", "-s", "diff", "FROM=2.0.5", "TO=2.0.6"], cwd=ROOT, capture_output=True, text=True, check=True)
    assert done.stdout.startswith("Changes from document V2.0.5 (protocol V0.2) to V2.0.6 (protocol V0.2)")
    assert "wire-breaking (0)" in done.stdout
    assert subprocess.run([sys.executable, "-m", "generator", "diff", "2.0.2", "2.0.6"], cwd=ROOT, capture_output=True).returncode == 0
