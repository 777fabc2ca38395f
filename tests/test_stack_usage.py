"""tests/c/stack_usage.py, the C codec's worst-case stack check, on call graphs written here."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parent / "c" / "stack_usage.py"


def node(name: str, frame: str | None) -> str:
    label = f"{name}\\nx.c:1:1" + (f"\\n{frame}" if frame else "")
    return f'node: {{ title: "{name}" label: "{label}" }}'


def edge(a: str, b: str) -> str:
    return f'edge: {{ sourcename: "{a}" targetname: "{b}" label: "x.c:2:3" }}'


def run(tmp_path: Path, limit: int, *lines: str) -> subprocess.CompletedProcess[str]:
    ci = tmp_path / "x.ci"
    ci.write_text('graph: { title: "x.c"\n' + "\n".join(lines) + "\n}\n", encoding="utf-8")
    return subprocess.run([sys.executable, str(SCRIPT), str(limit), str(ci)], capture_output=True, text=True)


def test_the_worst_case_is_the_deepest_chain_of_frames(tmp_path: Path) -> None:
    done = run(
        tmp_path,
        256,
        node("gcu_decode", "16 bytes (static)"),
        node("x.c:unpack", "40 bytes (static)"),
        node("x.c:leaf", "8 bytes (static)"),
        node("x.c:small", "4 bytes (static)"),
        node("memcpy", None),
        edge("gcu_decode", "x.c:unpack"),
        edge("gcu_decode", "x.c:small"),
        edge("x.c:unpack", "x.c:leaf"),
        edge("x.c:leaf", "memcpy"),
    )
    assert done.returncode == 0, done.stderr
    assert "gcu_decode             64 bytes + memcpy" in done.stdout  # 16 + 40 + 8


def test_recursion_dynamic_frames_indirect_calls_and_the_limit_fail(tmp_path: Path) -> None:
    cases = {
        "gcu_a: recursion": (
            node("gcu_a", "8 bytes (static)"),
            node("x.c:b", "8 bytes (static)"),
            edge("gcu_a", "x.c:b"),
            edge("x.c:b", "gcu_a"),
        ),
        "gcu_a: its frame is dynamic,bounded, not static": (node("gcu_a", "8 bytes (dynamic,bounded)"),),
        "gcu_a: an indirect call": (node("gcu_a", "8 bytes (static)"), node("__indirect_call", None), edge("gcu_a", "__indirect_call")),
        "gcu_a: 300 bytes of stack, over the limit of 256": (node("gcu_a", "300 bytes (static)"),),
    }
    for message, lines in cases.items():
        done = run(tmp_path, 256, *lines)
        assert done.returncode == 1 and message in done.stderr, (message, done.stderr)
