"""MAVProxy as a second real ground station of the MAVLink bridge (optional).

MAVProxy 1.8.75 installs from PyPI with matplotlib, numpy and opencv-python, too much for
the project's tool set, so it is pinned apart (requirements-mavproxy.txt). This test runs
when `mavproxy.py` is found: $XFGCU_MAVPROXY, beside the Python running the tests, or
on PATH; it is skipped otherwise. MAVProxy's `long` command (module cmdlong) sends
COMMAND_LONG to the camera component; the test checks the pod model and MAVProxy's own
report of the COMMAND_ACK.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from mavlink_peers import Rig, wait_until  # noqa: E402


def mavproxy() -> str | None:
    candidates = [os.environ.get("XFGCU_MAVPROXY"), str(Path(sys.executable).with_name("mavproxy.py")), shutil.which("mavproxy.py")]
    return next((c for c in candidates if c and Path(c).is_file()), None)


@pytest.mark.skipif(mavproxy() is None, reason="mavproxy.py is not installed (requirements-mavproxy.txt)")
def test_mavproxy_takes_a_photo_and_records(tmp_path: Path) -> None:
    exe = mavproxy()
    assert exe is not None
    with Rig(ground_station=False) as rig:
        port = rig.autopilot.ground_addr[1]
        args = [exe, f"--master=udpin:127.0.0.1:{port}", "--target-system=1", "--target-component=100", "--default-modules=cmdlong"]
        proc = subprocess.Popen(
            [*args, "--nowait"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path
        )
        lines: list[str] = []
        reader = threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")), daemon=True)  # type: ignore[union-attr]
        reader.start()
        assert proc.stdin is not None
        try:
            assert wait_until(lambda: any("Detected vehicle 1:100" in line for line in lines), 15.0), lines
            proc.stdin.write("long IMAGE_START_CAPTURE 0 0 1 1\n")
            proc.stdin.flush()
            assert wait_until(lambda: rig.pod(lambda p: p.photos) == 1, 5.0)
            proc.stdin.write("long VIDEO_START_CAPTURE 0 0\n")
            proc.stdin.flush()
            assert wait_until(lambda: rig.pod(lambda p: p.recording), 5.0)
            assert wait_until(lambda: any("VIDEO_START_CAPTURE: ACCEPTED" in line for line in lines), 5.0), lines
            assert any("IMAGE_START_CAPTURE: ACCEPTED" in line for line in lines)
        finally:
            proc.stdin.close()  # MAVProxy reads its console until end of input
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=5)
