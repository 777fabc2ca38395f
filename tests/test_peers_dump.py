"""Our tools on what real hosts send (conformance/vectors/peers.yaml).

`python -m xfgcu dump` of what ArduPilot writes to the pod's UART (the streams), and the
virtual GCU on the same log and on every peer packet: it answers each packet that decodes
and drops each that the codecs reject, counting it under the vector's error kind
(docs/peers.md). Sockets are on loopback, on free ports; every wait is bounded.
"""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

from xfgcu import GcuPacket, PodCode, StreamParser, decode, supports
from xfgcu.sim import Simulator

from conformance.harness import ROOT, VECTORS, vectors

WAIT = 10.0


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


def _answers(conn: socket.socket, count: int) -> list[GcuPacket]:
    parser, frames = StreamParser(), list[bytes]()
    deadline = time.monotonic() + WAIT
    while len(frames) < count:
        assert time.monotonic() < deadline, f"{len(frames)} of {count} answers"
        data = conn.recv(4096)
        assert data, f"the virtual GCU closed the link after {len(frames)} of {count} answers"
        frames += parser.feed(data)
    answers = [a for a in map(decode, frames) if isinstance(a, GcuPacket)]
    assert len(answers) == len(frames), "the virtual GCU sent something else than GCU packets"
    return answers


def test_the_virtual_gcu_answers_every_packet_of_an_ardupilot_log_over_tcp() -> None:
    """Before E-SHUTTER-RECORD-PARAM was read as a camera mask, the stop (21 00) got no answer."""
    path = VECTORS / str(_stream("ardupilot-uart-tx")["file"])
    log = path.read_bytes()
    sent = [json.loads(line) for line in _dump(path, "--json").stdout.splitlines()]
    assert len(sent) == 161
    sim = Simulator(PodCode.D_90AI, udp_port=None, tcp_port=0, tcp_idle_s=0).start()
    try:
        with socket.create_connection(sim.tcp_address, timeout=WAIT) as conn:
            for i in range(0, len(log), 64):  # as a UART delivers it: in small pieces
                conn.sendall(log[i : i + 64])
            answers = _answers(conn, len(sent))
        stats = sim.snapshot()
    finally:
        sim.stop()
    assert [a.feedback.order for a in answers] == [p["order"] for p in sent]
    by_command = [(p["command"], p["params"], a.feedback.state) for p, a in zip(sent, answers, strict=True) if p["order"] != 0x10]
    assert ("record", {"cameras": 1}, 0x00) in by_command and ("record", {"cameras": 0}, 0x00) in by_command
    assert not stats.rejected and stats.garbage_bytes == 0
    # ArduPilot's signed carrier yaw (U16 bytes 16-17) is wrapped into [0, 360) and counted.
    assert stats.carrier_adjusted.get("host_main.carrier_yaw", 0) > 0


def _sim_reason(vec: dict[str, Any]) -> str:
    """The reason the virtual GCU counts a rejected peer packet under.

    The codecs' typed error, except where the stream parser drops the packet first: a
    length above the longest its order allows is the parser's bad_length (the driver
    contract's stream rule, conformance/README.md), where decode says bad_params.
    """
    if vec["direction"] == "gcu":
        return "not_host"
    parser = StreamParser()
    parser.feed(bytes.fromhex(vec["hex"]))
    parser.finish()
    return "bad_length" if parser.bad_lengths else str(vec["error"]["kind"])


def test_the_virtual_gcu_answers_what_decodes_and_counts_what_is_rejected() -> None:
    peers: list[dict[str, Any]] = list(vectors("peers")["vectors"])
    answered = [v for v in peers if v["direction"] == "host" and "expect" in v]
    dropped = [v for v in peers if v not in answered]
    unsupported: set[str] = set()
    sim = Simulator(PodCode.Z_1PRO, udp_port=0, tcp_port=None, udp_reply="source").start()
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as host:
            host.bind(("127.0.0.1", 0))
            host.settimeout(WAIT)
            for vec in answered:
                host.sendto(bytes.fromhex(vec["hex"]), sim.udp_address)
                answer = decode(host.recvfrom(1024)[0])
                order = vec["expect"]["order"]
                assert isinstance(answer, GcuPacket) and answer.feedback.order == order, vec["id"]
                if not supports(PodCode.Z_1PRO, order):  # Appendix 8: answered with the fail state
                    assert answer.feedback.state not in (None, 0x00), vec["id"]
                    unsupported.add(vec["id"])
                if vec["id"] == "ardupilot-record-stop":
                    assert answer.feedback.state == 0x00  # success, as ArduPilot reads it
            probe = bytes.fromhex(answered[0]["hex"])
            for vec in dropped:
                before = sim.snapshot()
                host.sendto(bytes.fromhex(vec["hex"]), sim.udp_address)
                host.sendto(probe, sim.udp_address)  # answered: the packet before it has been handled
                assert isinstance(decode(host.recvfrom(1024)[0]), GcuPacket), vec["id"]
                after = sim.snapshot()
                assert after.rejected - before.rejected == Counter({_sim_reason(vec): 1}), vec["id"]
                assert after.answered == before.answered + 1, vec["id"]  # the probe's answer only
    finally:
        sim.stop()
    assert {"ardupilot-pip-4", "ardupilot-pip-2", "ardupilot-pip-1"} <= unsupported
    reasons = Counter(_sim_reason(v) for v in dropped)
    assert reasons["bad_params"] and reasons["bad_length"] and reasons["not_host"] == 6
