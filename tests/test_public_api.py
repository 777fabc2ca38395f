"""The tools built on the codec use only the public `xfgcu` API, never a protocol version's module.

The hand-written runtime (runtime/python/xfgcu/: client, monitor, pod, sim, transport) and the
MAVLink bridge (tools/) read the newest protocol version through the top-level names
(xfgcu.HostPacket, xfgcu.ZoomTo, xfgcu.CONTROL, ...), so a new protocol version changes the
generated package and no tool. A versioned module (xfgcu.v0_1, xfgcu.v0_2, ...) named in an
import, an attribute or an import string fails this test, with the file and line.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from generator.render import ROOT

VERSIONED = re.compile(r"v\d+_\d+")
"""The name of a protocol version's subpackage (v0_2)."""
VERSIONED_PATH = re.compile(r"\bxfgcu\.v\d+_\d+\b")

TOOLS = sorted((ROOT / "runtime" / "python" / "xfgcu").glob("*.py")) + sorted((ROOT / "tools").rglob("*.py"))


def versioned_uses(source: str) -> list[str]:
    """Where `source` names a protocol version's module: 'line N: what'."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            parts = (node.module or "").split(".") + [a.name for a in node.names]
            if any(VERSIONED.fullmatch(p) for p in parts):
                out.append(f"line {node.lineno}: from {'.' * node.level}{node.module or ''} import ...")
        elif isinstance(node, ast.Import):
            out += [f"line {node.lineno}: import {a.name}" for a in node.names if any(VERSIONED.fullmatch(p) for p in a.name.split("."))]
        elif isinstance(node, ast.Attribute) and VERSIONED.fullmatch(node.attr):
            out.append(f"line {node.lineno}: .{node.attr}")
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and (m := VERSIONED_PATH.search(node.value)):
            out.append(f"line {node.lineno}: {m[0]!r} in a string")
    return out


def test_the_tools_are_found() -> None:
    names = {p.relative_to(ROOT).as_posix() for p in TOOLS}
    for name in ("client", "monitor", "pod", "sim", "transport"):
        assert f"runtime/python/xfgcu/{name}.py" in names
    assert {"tools/xfgcu_mavlink/bridge.py", "tools/xfgcu_mavlink/mapping.py", "tools/xfgcu_mavlink/__main__.py"} <= names


def test_the_pattern_names_every_protocol_subpackage_of_the_package() -> None:
    import xfgcu

    names = {m.__name__.rpartition(".")[2] for m in xfgcu.BY_VERSION.values()}
    assert names and all(VERSIONED.fullmatch(n) for n in names), names


@pytest.mark.parametrize(
    "line",
    [
        "from .v0_2.commands import CONTROL",
        "from .v0_2 import commands as c",
        "from . import v0_2",
        "from xfgcu.v0_1.frames import GcuMain",
        "import xfgcu.v0_2.commands",
        "import xfgcu\nx = xfgcu.v0_2.HostPacket",
        "import importlib\nm = importlib.import_module('xfgcu.v0_2.enums')",
    ],
)
def test_a_versioned_module_is_caught(line: str) -> None:
    assert versioned_uses(line), line


def test_the_public_names_pass() -> None:
    ok = "from . import CONTROL, HostPacket\nfrom .facts import PARAMS\nfrom xfgcu import GcuMain\nimport xfgcu\nx = xfgcu.BY_VERSION\n"
    assert versioned_uses(ok) == []


@pytest.mark.parametrize("path", TOOLS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_a_tool_imports_no_protocol_version_module(path: Path) -> None:
    uses = versioned_uses(path.read_text(encoding="utf-8"))
    assert uses == [], f"{path.relative_to(ROOT)} names a protocol version's module (use the top-level xfgcu names): {uses}"
