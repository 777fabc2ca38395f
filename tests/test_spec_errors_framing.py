"""The framing invariants are the loader's: a spec that breaks one gets `file:line: message`.

Every target relies on them (header, length, version, main and sub frame, order, payload and
CRC follow each other; the payload length fits one byte; the CRC is sent high byte first), and
every revision of a spec set has the framing of the newest (loader.load_revisions). Each case
mutates one spot of a real spec file and expects an error naming that spot's line.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from generator.loader import SpecErrors, load_revisions, load_spec

ROOT = Path(__file__).resolve().parent.parent
SPEC_DIR = ROOT / "spec"
NEWEST = SPEC_DIR / "gcu-v2.0.6.yaml"
OLDEST = SPEC_DIR / "gcu-v2.0.2.yaml"
TEXT = NEWEST.read_text(encoding="utf-8")

# (case id, text to replace (must occur once), replacement, expected message regex)
CASES = [
    (
        "length-after-header",
        "  length_offset: 2 ",
        "  length_offset: 3 ",
        r"length_offset is 3: the length \(u16\) follows the 2 header bytes",
    ),
    (
        "version-after-length",
        "  version_offset: 4\n",
        "  version_offset: 5\n",
        r"version_offset is 5: the version byte follows the length, at 4",
    ),
    (
        "sub-frame-after-main-frame",
        "  sub_frame:\n    header_offset: 37\n",
        "  sub_frame:\n    header_offset: 38\n",
        r"sub_frame.header_offset is 38: the sub frame follows the main frame \(bytes 5-36\), at 37",
    ),
    ("sub-frame-header-not-zero", "    header: 0x01\n", "    header: 0x00\n", r"sub_frame.header is 0x00"),
    ("payload-length-fits-a-byte", "  max_length: 257\n", "  max_length: 328\n", r"max_length 328 allows 256 payload bytes"),
    ("crc-high-byte-first", "  byte_order: big ", "  byte_order: little ", r"crc.byte_order is little"),
    ("crc-is-the-last-two-bytes", "  min_length: 72 ", "  min_length: 73 ", r"min_length must be payload_offset \+ 2 CRC bytes = 72"),
    ("order-after-sub-frame", "  order_offset: 69\n", "  order_offset: 70\n", r"the order byte must follow the sub frame"),
]


def mutated(old: str, new: str) -> tuple[str, int]:
    assert TEXT.count(old) == 1, f"case target must occur once: {old!r}"
    start = TEXT.index(old)
    common = 0
    while common < len(new) and common < len(old) and new[common] == old[common]:
        common += 1
    return TEXT.replace(old, new), TEXT[: start + common].count("\n") + 1


@pytest.mark.parametrize(("old", "new", "pattern"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_a_broken_framing_invariant_is_reported_with_its_line(tmp_path: Path, old: str, new: str, pattern: str) -> None:
    text, line = mutated(old, new)
    path = tmp_path / "gcu-v2.0.6.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SpecErrors) as info:
        load_spec(path, "spec/gcu-v2.0.6.yaml")
    found = [e for e in info.value.errors if re.search(pattern, e.message)]
    assert found, f"no error matches {pattern!r}: {[str(e) for e in info.value.errors]}"
    assert any(e.line == line for e in found), f"expected line {line}, got {[str(e) for e in found]}"
    assert all(str(e).startswith(f"spec/gcu-v2.0.6.yaml:{e.line}: ") for e in info.value.errors)


def _spec_set(tmp_path: Path) -> list[Path]:
    for f in SPEC_DIR.glob("gcu-v*.yaml"):
        shutil.copy(f, tmp_path / f.name)
    return [tmp_path / n for n in ("gcu-v2.0.2.yaml", "gcu-v2.0.5.yaml", "gcu-v2.0.6.yaml")]


def test_the_real_revisions_share_their_framing() -> None:
    specs = load_revisions([OLDEST, SPEC_DIR / "gcu-v2.0.5.yaml", NEWEST])
    assert [s.meta.document_version for s in specs] == ["2.0.2", "2.0.5", "2.0.6"]
    assert len({s.packet for s in specs}) == 1


def test_an_older_revision_with_other_framing_is_reported_at_its_own_line(tmp_path: Path) -> None:
    files = _spec_set(tmp_path)
    text = files[0].read_text(encoding="utf-8")
    assert text.endswith("\n") and "  - {op: set, at: packet/max_length" not in text
    # an overlay edit of V2.0.2 that moves its maximum length away from the newest revision's
    lines = text.splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith("patch:"))
    lines.insert(at + 1, "  - {op: set, at: packet/max_length, value: 200}")
    files[0].write_text("\n".join(lines) + "\n", encoding="utf-8")
    load_spec(files[0])  # alone it is a consistent spec
    with pytest.raises(SpecErrors) as info:
        load_revisions(files, ["spec/gcu-v2.0.2.yaml", "spec/gcu-v2.0.5.yaml", "spec/gcu-v2.0.6.yaml"])
    (error,) = info.value.errors
    assert str(error).startswith(
        f"spec/gcu-v2.0.2.yaml:{at + 2}: packet.max_length is 200, spec/gcu-v2.0.6.yaml (the newest revision) has 257"
    )
    assert "every revision shares the framing" in error.message


def test_an_older_revision_with_another_header_is_reported(tmp_path: Path) -> None:
    files = _spec_set(tmp_path)
    text = files[0].read_text(encoding="utf-8")
    lines = text.splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith("patch:"))
    lines.insert(at + 1, "  - {op: set, at: packet/directions/gcu/header, value: [0x8A, 0x5F]}")
    files[0].write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(SpecErrors) as info:
        load_revisions(files)
    (error,) = info.value.errors
    assert error.line == at + 2
    assert "packet.directions.gcu.header is [0x8A, 0x5F]" in error.message and "has [0x8A, 0x5E]" in error.message
