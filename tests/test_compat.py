"""The compatibility gate and the changelog: one before/after pair per rule.

Each pair is the real V2.0.6 spec and a copy with one edit.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from generator import compat
from generator.loader import load_spec

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "spec" / "gcu-v2.0.6.yaml"
TEXT = SPEC.read_text(encoding="utf-8")
BASE = load_spec(SPEC)

# (rule, text to replace, replacement, expected kind of the change, words the change must mention)
PAIRS = [
    (
        "field-type-changed",
        "      - name: satellites\n        offset: 50\n        type: u8",
        "      - name: satellites\n        offset: 50\n        type: s8",
        compat.BREAKING,
        "type u8[1] -> s8[1]",
    ),
    (
        "fields-moved",
        '      - name: pitch_control\n        offset: 7\n        type: s16\n        doc: "Pitch control value; meaning per operating mode."\n'
        '      - name: yaw_control\n        offset: 9\n        type: s16\n        doc: "Yaw control value; meaning per operating mode."\n',
        '      - name: yaw_control\n        offset: 7\n        type: s16\n        doc: "Yaw control value; meaning per operating mode."\n'
        '      - name: pitch_control\n        offset: 9\n        type: s16\n        doc: "Pitch control value; meaning per operating mode."\n',
        compat.BREAKING,
        "moved from byte 7 to 9",
    ),
    (
        "order-code-changed",
        "  - name: isotherm\n    order: 0x32",
        "  - name: isotherm\n    order: 0x34",
        compat.BREAKING,
        "order code 0x32 -> 0x34",
    ),
    ("enum-value-removed", "      - {name: auto, value: 0x02}\n", "", compat.BREAKING, "value 0x02 auto removed"),
    (
        "bit-reassigned",
        '{name: ranging_on, lsb: 8, doc: "0 - ranging off; 1 - ranging on"}\n          - {name: night_vision_on, lsb: 9,',
        '{name: ranging_on, lsb: 9, doc: "0 - ranging off; 1 - ranging on"}\n          - {name: night_vision_on, lsb: 8,',
        compat.BREAKING,
        "bit moved from B8/1 to B9/1",
    ),
    (
        "constant-changed",
        "      - {const: 0x02, type: u8}\n      - {name: palette,",
        "      - {const: 0x01, type: u8}\n      - {name: palette,",
        compat.BREAKING,
        "constant 2 -> 1",
    ),
    (
        "parameter-range-narrowed",
        "{name: palette, type: u8, range: [0, 10],",
        "{name: palette, type: u8, range: [0, 9],",
        compat.BREAKING,
        "range [0, 10] -> [0, 9]",
    ),
    (
        "parameter-range-widened",
        "{name: palette, type: u8, range: [0, 10],",
        "{name: palette, type: u8, range: [0, 100],",
        compat.COMPATIBLE,
        "range [0, 10] -> [0, 100]",
    ),
    (
        "enum-value-added",
        "      - {name: auto, value: 0x02}\n",
        "      - {name: auto, value: 0x02}\n      - {name: boost, value: 0x03}\n",
        compat.COMPATIBLE,
        "value 0x03 boost added",
    ),
    (
        "reserved-bit-given-meaning",
        '          - {name: reserved_b11, lsb: 11, reserved: true, doc: "Reserved (exposure mode before V0.1)"}',
        '          - {name: exposure_auto, lsb: 11, doc: "Auto exposure"}',
        compat.COMPATIBLE,
        "reserved bits given meaning: exposure_auto",
    ),
    (
        "scale-changed",
        '        scale: 0.1\n        unit: m/s\n        erratum: E-CARRIER-VELOCITY-RESOLUTION\n        doc: "Northward',
        '        scale: 0.01\n        unit: m/s\n        erratum: E-CARRIER-VELOCITY-RESOLUTION\n        doc: "Northward',
        compat.COMPATIBLE,
        "resolution 0.1 m/s -> 0.01 m/s",
    ),
    (
        "field-renamed",
        "      - name: satellites\n        offset: 50",
        "      - name: sats\n        offset: 50",
        compat.COMPATIBLE,
        "renamed sats",
    ),
    (
        "documentation-only",
        '        doc: "Available satellites."',
        '        doc: "Number of satellites used in the fix."',
        compat.DOCS,
        "description changed",
    ),
]


def edited(old: str, new: str, tmp: Path) -> Path:
    assert TEXT.count(old) == 1, old
    path = tmp / "gcu-v2.0.6.yaml"
    path.write_text(TEXT.replace(old, new), encoding="utf-8")
    return path


@pytest.mark.parametrize(("old", "new", "kind", "words"), [p[1:] for p in PAIRS], ids=[p[0] for p in PAIRS])
def test_each_rule(tmp_path: Path, old: str, new: str, kind: str, words: str) -> None:
    after = load_spec(edited(old, new, tmp_path))
    changes = compat.diff(BASE, after)
    assert any(c.kind == kind and words in c.what for c in changes), [f"{c.kind}: {c}" for c in changes]
    worst = {c.kind for c in changes}
    if kind == compat.DOCS:
        assert worst == {compat.DOCS} and compat.gate(BASE, after) == []
        assert compat.spec_fingerprint(after) == compat.spec_fingerprint(BASE)
    else:
        assert compat.gate(BASE, after), "a wire change must not pass the gate"
    if kind == compat.BREAKING:
        assert compat.spec_fingerprint(after) != compat.spec_fingerprint(BASE)
    # the release digest of spec/released.yaml guards exactly what the gate guards
    assert (compat.release_digest(after) == compat.release_digest(BASE)) == (kind == compat.DOCS)


def test_identical_revisions_have_no_changes() -> None:
    assert compat.diff(BASE, load_spec(SPEC)) == []


def test_command_fingerprints_are_distinct_and_stable() -> None:
    prints = [compat.command_fingerprint(c) for c in BASE.commands]
    assert len(set(prints)) == len(prints)
    assert compat.command_fingerprint(BASE.command("track")) == compat.command_fingerprint(load_spec(SPEC).command("track"))


def test_gate_end_to_end_in_a_clone(tmp_path: Path) -> None:
    """`python -m generator gate` fails when a committed revision's wire format is edited in place."""
    clone = tmp_path / "repo"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    for rel in ("generator", "spec"):  # the working tree's generator and spec, committed in the clone
        shutil.rmtree(clone / rel)
        shutil.copytree(ROOT / rel, clone / rel, ignore=shutil.ignore_patterns("__pycache__"))
    git = ["git", "-C", str(clone), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run([*git, "add", "-A"], check=True)
    subprocess.run([*git, "commit", "-q", "--allow-empty", "-m", "base"], check=True)
    spec = clone / "spec" / "gcu-v2.0.6.yaml"

    def gate() -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "generator", "gate"], cwd=clone, capture_output=True, text=True)

    spec.write_text(TEXT.replace('        doc: "Available satellites."', '        doc: "Satellites in use."'), encoding="utf-8")
    subprocess.run([*git, "commit", "-q", "-am", "docs"], check=True)
    assert gate().returncode == 0
    spec.write_text(TEXT.replace("  - name: isotherm\n    order: 0x32", "  - name: isotherm\n    order: 0x34"), encoding="utf-8")
    subprocess.run([*git, "commit", "-q", "-am", "wire"], check=True)
    done = gate()
    assert done.returncode == 1 and "order code 0x32 -> 0x34" in done.stderr
    assert "gcu-v2.0.6.yaml: release digest" in done.stderr
    # a later commit does not hide the edit: spec/released.yaml still records the old digest
    (clone / "README.md").write_text("later\n", encoding="utf-8")
    subprocess.run([*git, "commit", "-q", "-am", "later"], check=True)
    done = gate()
    assert done.returncode == 1 and "gcu-v2.0.6.yaml: release digest" in done.stderr
    # V2.0.5 is an overlay on V2.0.6: it inherits the edit, and the gate says so too
    assert "gcu-v2.0.5.yaml: release digest" in done.stderr
    # re-recording the revisions (a deliberate correction) is the one way through
    subprocess.run([sys.executable, "-m", "generator", "release", "2.0.5", "2.0.6"], cwd=clone, check=True, capture_output=True)
    assert gate().returncode == 0


def test_release_lock_errors_name_the_line(tmp_path: Path) -> None:
    from generator import release
    from generator.yamlsrc import SpecError

    lock = tmp_path / "released.yaml"
    for text, line, words in (
        ('"gcu-v2.0.6.yaml": "0x1d5c9dc7"\n"gcu-v2.0.5.yaml": "12345678"\n', 2, "8 lowercase hex digits"),
        ('"gcu-v2.0.6.yaml": "0x1d5c9dc7"\n"notes.yaml": "0x00000000"\n', 2, "not a spec file name"),
        ("- gcu-v2.0.6.yaml\n", 1, "expected a mapping"),
    ):
        lock.write_text(text, encoding="utf-8")
        with pytest.raises(SpecError) as err:
            release.read(lock, display="released.yaml")
        assert str(err.value).startswith(f"released.yaml:{line}: ") and words in str(err.value)
    lock.write_text('"gcu-v2.0.6.yaml": "0x1d5c9dc7"\n', encoding="utf-8")
    assert release.read(lock) == {"gcu-v2.0.6.yaml": 0x1D5C9DC7}


def test_every_revision_is_released_with_its_digest() -> None:
    """spec/released.yaml lists every revision, and the digests match (what `make gate` checks)."""
    from generator import release

    released = release.read(ROOT / "spec" / "released.yaml")
    files = sorted(p.name for p in (ROOT / "spec").glob("gcu-v*.yaml"))
    assert sorted(released) == files
    assert released["gcu-v2.0.6.yaml"] == compat.release_digest(BASE)
