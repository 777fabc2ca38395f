"""`python -m xfgcu dump` of what ArduPilot writes to the pod's UART (conformance/vectors/peers.yaml, streams)."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

from conformance.harness import ROOT, VECTORS, vectors


def _stream(name: str) -> dict[str, object]:
    return next(s for s in vectors("peers")["streams"] if s["id"] == name)


def _dump(log: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {"PYTHONPATH": str(ROOT / "generated" / "python")}
    return subprocess.run([sys.executable, "-m", "xfgcu", "dump", *args, str(log)], capture_output=True, text=True, env=env, timeout=60)


def test_dump_of_an_ardupilot_transmit_log_finds_every_packet() -> None:
    stream = _stream("ardupilot-uart-tx")
    log = VECTORS / str(stream["file"])
    done = _dump(log, "--json")
    assert done.returncode == 0, done.stderr
    packets = [json.loads(line) for line in done.stdout.splitlines()]
    assert len(packets) == stream["packets"] == 161
    assert all(p["direction"] == "host" for p in packets)
    orders = stream["orders"]
    assert isinstance(orders, dict)
    assert Counter(p["order"] for p in packets) == Counter({int(k): n for k, n in orders.items()})
    # The 50 Hz angle control with its carrier data, and the commands between them in ArduPilot's order.
    assert sum(1 for p in packets if p["command"] == "angle_control" and p["sub"] is not None) == 150
    between = [(p["command"], p["params"]) for p in packets if p["order"] != 0x10]
    assert between == [
        ("shutter", {"cameras": 1}),
        ("record", {"cameras": 1}),
        ("record", {"cameras": 0}),
        ("zoom_in", {"cameras": 1}),
        ("zoom_stop", {"cameras": 1}),
        ("zoom_out", {"cameras": 1}),
        ("zoom_stop", {"cameras": 1}),
        ("focus", {}),
        ("pip", {"mode": 4}),
        ("pip", {"mode": 2}),
        ("pip", {"mode": 1}),
    ]
    assert "packets 161, skipped_bytes 0, garbage_runs 0, crc_errors 0, bad_lengths 0, incomplete 0" in done.stderr


def test_dump_of_an_ardupilot_log_prints_every_packet() -> None:
    # The text form too, from standard input as `cat /dev/ttyUSB0 | python -m xfgcu dump -` would feed it.
    log = VECTORS / str(_stream("ardupilot-uart-tx")["file"])
    env = {"PYTHONPATH": str(ROOT / "generated" / "python")}
    done = subprocess.run([sys.executable, "-m", "xfgcu", "dump", "-"], input=log.read_bytes(), capture_output=True, env=env, timeout=60)
    assert done.returncode == 0, done.stderr.decode()
    text = done.stdout.decode()
    assert text.count("host packet, protocol version 2") == 161
    assert "packet 161: host packet" in text
