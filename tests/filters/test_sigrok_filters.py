"""templates/sigrok/filters.py: Python literals and the field tables shared between versions."""

from __future__ import annotations

from pathlib import Path

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("sigrok"), None).filters
FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def test_pylit() -> None:
    assert [F["pylit"](v) for v in ("a'b", 5, 0.01, None)] == ['"a\'b"', "5", "0.01", "None"]


def test_frames_with_the_same_table_in_two_versions_share_it() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    t = F["frame_tables"]((older, newer))
    assert t.const(1, "host_main") == t.const(2, "host_main") == "HOST_MAIN"
    # gcu_main has the same layout and enum name (pod_mode) in both: one table, the enum looked up per version
    assert t.const(1, "gcu_main") == t.const(2, "gcu_main") == "GCU_MAIN"
    assert (t.const(1, "gcu_sub"), t.const(2, "gcu_sub")) == ("GCU_SUB_V0_1", "GCU_SUB_V0_2")
    assert len(t.tables) == 5
