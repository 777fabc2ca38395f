"""The test run's order: the slowest test files first, by their time in the last run.

`make test` runs pytest in 2 processes (pytest-xdist, --dist worksteal). A file of 20 s
that starts last keeps one core busy alone at the end; started first, the other tests fill
the other core beside it. So the run records each test's time (setup, call and teardown,
in seconds) in build/pytest-durations.json, and the next run puts the test files in
decreasing order of their total, each file's tests together and in their own order (a
module-scoped fixture is set up once per process, not again after another file). Tests
the record does not know count 0 s; without a record the order is pytest's. The order
never changes what a test checks: tests must not depend on it (xdist already runs them in
whatever process is free). The controller reads the record once and hands it to each
worker (pytest_configure_node), so every worker collects the same order, as xdist needs.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
# The generated package is imported from the tree, as the conformance driver does, or from the copy
# XFGCU_PACKAGE_DIR names (make python-accel-test: one with its C decoder built under the sanitizers).
sys.path.insert(0, os.environ.get("XFGCU_PACKAGE_DIR") or str(ROOT / "generated" / "python"))

DURATIONS = ROOT / "build" / "pytest-durations.json"
_KEY = "xfgcu_durations"
_record = pytest.StashKey[dict[str, float]]()
_measured = pytest.StashKey[dict[str, float]]()
_CONFIG: list[pytest.Config] = []


def _read_record() -> dict[str, float]:
    try:
        data = json.loads(DURATIONS.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    if not isinstance(data, dict):
        return {}
    return {k: float(v) for k, v in data.items() if isinstance(k, str) and isinstance(v, (int, float))}


def pytest_configure(config: pytest.Config) -> None:
    workerinput: dict[str, Any] | None = getattr(config, "workerinput", None)
    if workerinput is not None:
        config.stash[_record] = dict(workerinput.get(_KEY, {}))
    else:
        config.stash[_record] = _read_record()
    config.stash[_measured] = {}
    _CONFIG[:] = [config]


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node: Any) -> None:
    """xdist controller: every worker gets the record the controller read (one order for all)."""
    node.workerinput[_KEY] = node.config.stash[_record]


def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config, items: list[pytest.Item]) -> None:
    record = config.stash[_record]
    if not record:
        return
    files: dict[str, float] = {}
    for item in items:
        path = item.nodeid.split("::", 1)[0]
        files[path] = files.get(path, 0.0) + record.get(item.nodeid, 0.0)
    first_seen = {path: i for i, path in enumerate(files)}
    items.sort(key=lambda item: (-files[item.nodeid.split("::", 1)[0]], first_seen[item.nodeid.split("::", 1)[0]]))


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    if _CONFIG:
        measured = _CONFIG[0].stash[_measured]
        measured[report.nodeid] = measured.get(report.nodeid, 0.0) + report.duration


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """Not in an xdist worker (the controller sees every report), nor for --collect-only."""
    config = session.config
    if hasattr(config, "workerinput") or config.option.collectonly:
        return
    measured = config.stash[_measured]
    if not measured:
        return
    record = {**_read_record(), **{k: round(v, 3) for k, v in measured.items()}}
    try:
        DURATIONS.parent.mkdir(parents=True, exist_ok=True)
        tmp = DURATIONS.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps(record, indent=0, sort_keys=True) + "\n", encoding="utf-8")
        os.replace(tmp, DURATIONS)
    except OSError:
        pass  # a read-only tree: the next run keeps pytest's order
