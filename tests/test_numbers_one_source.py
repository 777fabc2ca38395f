"""Every number of the spec has one source: hand-written code follows a spec with other numbers.

A fixture spec (spec/gcu-v2.0.6.yaml with other ports, baud rates, control-value and field
resolutions, the recommended rate, the zoom ratio and screen spans, the target-missing range)
is rendered into a temporary directory. The client and the virtual GCU of that package run
against each other over loopback TCP in a subprocess, and what they put on the wire and report
must be the fixture's numbers; the monitor's and the MAVLink bridge's (tools/) defaults and
spans are read in the same subprocess. The same probe run on the committed package gives the
document's numbers, so each value the probe looks at differs between the two: a number typed
into client.py, pod.py, sim.py, transport.py, monitor.py or the bridge fails one of these checks.
The docs filters and the conformance harness's as_version read the packet layout from the
model; that is checked with moved offsets.
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from xfgcu import decode

from conformance import harness
from generator.examples import by_order
from generator.loader import load_spec
from generator.render import ROOT, Language, _language_filters, render

SPEC_TEXT = (ROOT / "spec" / "gcu-v2.0.6.yaml").read_text(encoding="utf-8")

# (what the document says, what the fixture says instead[, how many times the text occurs])
EDITS: list[tuple[str, str] | tuple[str, str, int]] = [
    ("    source_port: 2337\n    destination_port: 2338\n", "    source_port: 47337\n    destination_port: 47338\n"),
    ("  tcp:\n    role: server\n    port: 2332\n", "  tcp:\n    role: server\n    port: 47332\n"),
    ("    baud_rates: [115200, 250000, 500000, 1000000]\n", "    baud_rates: [57600, 115200, 250000, 500000, 1000000]\n"),
    (  # angular velocity: 0.2 deg/s, at most 100 deg/s (the document: 0.1 deg/s, 150 deg/s)
        "  angular_velocity:\n    range: [-1500, 1500]\n    scale: 0.1\n",
        "  angular_velocity:\n    range: [-500, 500]\n    scale: 0.2\n",
    ),
    ("  euler_angle:\n    range: [-18000, 18000]\n    scale: 0.01\n", "  euler_angle:\n    range: [-1800, 1800]\n    scale: 0.1\n"),
    (  # the carrier's yaw in 0.1 deg (the document: 0.01 deg)
        '        range: [0, 35999]\n        scale: 0.01\n        unit: deg\n        doc: "Absolute yaw angle of carrier',
        '        range: [0, 3599]\n        scale: 0.1\n        unit: deg\n        doc: "Absolute yaw angle of carrier',
    ),
    (  # the gaze point's latitude in 1e-6 deg (the document: 1e-7 deg)
        "{name: lat, type: s32, range: [-900000000, 900000000], scale: 1.0e-7,",
        "{name: lat, type: s32, range: [-90000000, 90000000], scale: 1.0e-6,",
    ),
    ("  rate_hz: {min: 30, max: 50,", "  rate_hz: {min: 40, max: 50,"),  # the lowest recommended rate
    (  # zoom to: a positive ZZ is a fraction of [1, 1000] (the document: [1, 10000])
        "{name: zoom, type: s16, range: [[-32768, -10], [1, 10000]],",
        "{name: zoom, type: s16, range: [[-32768, -10], [1, 1000]],",
    ),
    (  # camera 1's zoom in 0.01x, so a negative ZZ is too (the document: 0.1x)
        "      - name: zoom_cam1\n        offset: 59\n        type: u16\n        scale: 0.1\n",
        "      - name: zoom_cam1\n        offset: 59\n        type: u16\n        scale: 0.01\n",
    ),
    ("range: [0, 10000]", "range: [0, 4000]", 12),
    (  # the sub-frame header, and so the code that requests it (the document: 0x01)
        "  sub_frame:\n    header_offset: 37\n    header: 0x01\n",
        "  sub_frame:\n    header_offset: 37\n    header: 0x02\n",
    ),
    ("{name: sub_frame_1, value: 0x01,", "{name: sub_frame_1, value: 0x02,"),  # screen coordinates (track, click to aim, area temperature)
    (  # the target-missing at the screen's edge
        '        range: [-1000, 1000]\n        doc: "Horizontal target-missing',
        '        range: [-500, 500]\n        doc: "Horizontal target-missing',
    ),
]

# What the probe sees with the document's numbers, and with the fixture's.
DOCUMENT = {
    "client_udp_port": 2337,
    "client_udp_local_port": 2338,
    "client_tcp_port": 2332,
    "tcp_link_port": 2332,
    "client_baudrate": 115200,
    "sim_udp_port": 2337,
    "sim_udp_host_port": 2338,
    "sim_tcp_port": 2332,
    "cli_udp_port": 2337,
    "cli_tcp_port": 2332,
    "carrier_yaw_raw": 1000,  # 370 deg wrapped to 10 deg, in 0.01 deg
    "euler_yaw_raw": 4500,  # 45 deg in 0.01 deg
    "euler_pitch_raw": -2000,
    "rate_yaw_raw": 1500,  # 150 deg/s in 0.1 deg/s, inside [-1500, 1500]
    "rate_dps": 150.0,  # 3000 clamped to 1500, in 0.1 deg/s
    "gaze_lat_raw": 123456780,  # 12.345678 deg in 1e-7 deg
    "gaze_lat_deg": 12.345678,
    "pod_gaze_lat_deg": 1.2345678,  # raw 12345678 read as 1e-7 deg
    "client_rate_hz": 30.0,
    "monitor_rate_hz": 30.0,
    "monitor_udp_port": 2337,
    "monitor_local_port": 2338,
    "monitor_tcp_port": 2332,
    "monitor_baudrate": 115200,
    "bridge_rate_hz": 30.0,
    "bridge_udp_port": 2337,
    "bridge_tcp_port": 2332,
    "bridge_screen_span": 10000,
    "bridge_zoom_ratio_span": 10000,
    "bridge_gaze_lat_resolution": 1e-7,
    "pod_zoom_ratio": 0.05,  # ZZ 500 of [1, 10000]: 5 % of the zoom range
    "pod_zoom_rate_x": 3.0,  # ZZ -30 in 0.1x
    "pod_screen_span": 10000,
    "pod_miss_full": 1000,
    "client_sub_request": 1,
    "client_sub_header": 1,
    "pod_sub_header": 1,
}
FIXTURE = {
    "client_udp_port": 47337,
    "client_udp_local_port": 47338,
    "client_tcp_port": 47332,
    "tcp_link_port": 47332,
    "client_baudrate": 57600,
    "sim_udp_port": 47337,
    "sim_udp_host_port": 47338,
    "sim_tcp_port": 47332,
    "cli_udp_port": 47337,
    "cli_tcp_port": 47332,
    "carrier_yaw_raw": 100,  # 370 deg wrapped to 10 deg, in 0.1 deg
    "euler_yaw_raw": 450,  # 45 deg in 0.1 deg
    "euler_pitch_raw": -200,
    "rate_yaw_raw": 500,  # 150 deg/s is 750 in 0.2 deg/s, clamped to [-500, 500]
    "rate_dps": 100.0,  # 3000 clamped to 500, in 0.2 deg/s
    "gaze_lat_raw": 12345678,  # 12.345678 deg in 1e-6 deg
    "gaze_lat_deg": 12.345678,
    "pod_gaze_lat_deg": 12.345678,  # raw 12345678 read as 1e-6 deg
    "client_rate_hz": 40.0,
    "monitor_rate_hz": 40.0,
    "monitor_udp_port": 47337,
    "monitor_local_port": 47338,
    "monitor_tcp_port": 47332,
    "monitor_baudrate": 57600,
    "bridge_rate_hz": 40.0,
    "bridge_udp_port": 47337,
    "bridge_tcp_port": 47332,
    "bridge_screen_span": 4000,
    "bridge_zoom_ratio_span": 1000,
    "bridge_gaze_lat_resolution": 1e-6,
    "pod_zoom_ratio": 0.5,  # ZZ 500 of [1, 1000]
    "pod_zoom_rate_x": 1.0,  # ZZ -30 in 0.01x is 0.3x, below the camera's 1x
    "pod_screen_span": 4000,
    "pod_miss_full": 500,
    "client_sub_request": 2,
    "client_sub_header": 2,
    "pod_sub_header": 2,
}

# Runs in a subprocess with the package under test first on sys.path; prints one JSON object.
PROBE = r"""
import argparse, inspect, json, sys, threading

import xfgcu
from xfgcu import EulerControl, GazeGuide, HeadFollow, HeadLock, PodCode, ZoomTo, decode, monitor, pod
from xfgcu.client import Client
from xfgcu.sim import Simulator, build_parser
from xfgcu.transport import TcpLink
from xfgcu_mavlink import __main__ as bridge_main, mapping

assert xfgcu.__file__.startswith(sys.argv[1]), xfgcu.__file__
assert mapping.PARAMS is xfgcu.facts.PARAMS  # the bridge reads this package's facts
out = {}
sig = inspect.signature
out["client_udp_port"] = sig(Client.udp).parameters["port"].default
out["client_udp_local_port"] = sig(Client.udp).parameters["local_port"].default
out["client_tcp_port"] = sig(Client.tcp).parameters["port"].default
out["tcp_link_port"] = TcpLink().address[1]
out["client_baudrate"] = sig(Client.serial).parameters["baudrate"].default
out["sim_udp_port"] = sig(Simulator).parameters["udp_port"].default
out["sim_udp_host_port"] = sig(Simulator).parameters["udp_host_port"].default
out["sim_tcp_port"] = sig(Simulator).parameters["tcp_port"].default
args = build_parser().parse_args([])
out["cli_udp_port"], out["cli_tcp_port"] = args.udp_port, args.tcp_port
out["client_rate_hz"] = sig(Client).parameters["rate_hz"].default

# the monitor's defaults: its rate and the links its arguments name
ap = argparse.ArgumentParser()
monitor.add_arguments(ap)
args = ap.parse_args(["--udp", "127.0.0.1"])
out["monitor_rate_hz"] = args.rate
udp = monitor.make_link(args)
out["monitor_udp_port"], out["monitor_local_port"] = udp.address[1], udp.local[1]
out["monitor_tcp_port"] = monitor.make_link(ap.parse_args(["--tcp", "127.0.0.1"])).address[1]
out["monitor_baudrate"] = ap.parse_args(["--serial", "/dev/null"]).baud

# the MAVLink bridge: its defaults and the spans and resolutions it converts with
args = bridge_main.build_parser().parse_args(["--gcu", "tcp:127.0.0.1", "--mavlink", "udpin:127.0.0.1:0"])
out["bridge_rate_hz"] = args.rate
out["bridge_udp_port"] = bridge_main.gcu_client("udp:127.0.0.1").link.address[1]
out["bridge_tcp_port"] = bridge_main.gcu_client("tcp:127.0.0.1").link.address[1]
out["bridge_screen_span"], out["bridge_zoom_ratio_span"] = mapping.SCREEN_SPAN, mapping.ZOOM_RATIO_SPAN
out["bridge_gaze_lat_resolution"] = mapping.GAZE_RESOLUTION["lat"]

# the pod model's screen and target-missing spans (no scene here to aim at)
out["pod_screen_span"], out["pod_miss_full"] = pod._SCREEN, pod._MISS_FULL

sent = []
lock = threading.Lock()
with Simulator(PodCode.D_90AI, udp_port=None, tcp_port=0).start() as sim:
    client = Client.tcp(*sim.tcp_address, timeout=10.0)
    send = client.link.send

    def record(data):
        with lock:
            sent.append(data)
        send(data)

    client.link.send = record

    def last():
        with lock:
            return decode(sent[-1])

    with client:
        # the carrier's yaw: 370 deg wraps to 10 deg; in head follow the camera looks that way
        client.set_carrier(yaw_deg=370.0, ins_valid=True)
        client.send(HeadFollow())
        client.wait_for(lambda s: abs(s.yaw_deg - 10.0) < 0.01, 10.0)
        out["carrier_yaw_raw"] = last().main.carrier_yaw
        # Euler angle control values: the pod turns to 45 deg yaw, -20 deg pitch
        client.send(EulerControl())
        client.set_angles(yaw_deg=45.0, pitch_deg=-20.0)
        client.wait_for(lambda s: abs(s.yaw_deg - 45.0) < 0.01 and abs(s.pitch_deg + 20.0) < 0.01, 10.0)
        p = last().main
        out["euler_yaw_raw"], out["euler_pitch_raw"] = p.yaw_control, p.pitch_control
        # angular velocity: the client clamps 150 deg/s to the documented range
        client.release_control()
        client.send(HeadLock())
        client.set_rates(yaw_dps=150.0)
        with lock:
            n = len(sent)
        for _ in range(20):  # one packet may be in the making as the rates change: read one built after
            client.wait_state(10.0)
            with lock:
                if len(sent) >= n + 2:
                    break
        out["rate_yaw_raw"] = last().main.yaw_control
        # and so does the pod, given a raw value beyond it (3000, which the s16 field holds)
        client.set_control(yaw=3000)
        client.wait_for(lambda s: abs(s.packet.main.ang_vel_z_dps) > 1.0, 10.0)
        for _ in range(5):  # a few more answers: the turn has reached its rate
            state = client.wait_state(10.0)
        out["rate_dps"] = state.packet.main.ang_vel_z_dps
        client.release_control()
        # gaze guide: the command's unit accessor, then the pod's reading of a raw latitude
        g = GazeGuide(0, 0, 0)
        g.lat_deg = 12.345678
        out["gaze_lat_raw"], out["gaze_lat_deg"] = g.lat, round(g.lat_deg, 9)
        g.lat = 12345678
        client.set_gnss(lat_deg=1.0, lon_deg=2.0, alt_m=100.0)  # the pod aims from the carrier's fix
        for _ in range(5):  # a host packet sent after set_gnss carries the sub frame
            state = client.wait_state(10.0)
            host = last()
            if host.sub is not None:
                break
        out["client_sub_request"], out["client_sub_header"] = host.main.sub_request, host.sub.header
        out["pod_sub_header"] = state.packet.sub.header
        result = client.send(g)
        assert result.ok, result
        out["pod_gaze_lat_deg"] = round(sim.pod.gaze_point[0], 9)
        # zoom to: a positive ZZ as a fraction of the zoom range, a negative one as a rate
        zoom = sim.pod.zoom[0]
        assert client.send(ZoomTo(cameras=1, zoom=500)).ok
        out["pod_zoom_ratio"] = round(zoom.target / zoom.max_x, 6)
        assert client.send(ZoomTo(cameras=1, zoom=-30)).ok
        out["pod_zoom_rate_x"] = round(zoom.target, 6)
print(json.dumps(out))
"""


def probe(package: Path) -> dict[str, Any]:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join((str(package), str(ROOT / "tools")))}
    done = subprocess.run(
        [sys.executable, "-c", PROBE, str(package)], capture_output=True, text=True, timeout=120, env=env, cwd=package, check=False
    )
    assert done.returncode == 0, done.stderr[-3000:]
    result: dict[str, Any] = json.loads(done.stdout)
    return result


@pytest.fixture(scope="module")
def fixture_package(tmp_path_factory: pytest.TempPathFactory) -> Path:
    text = SPEC_TEXT
    for old, new, *count in EDITS:
        assert text.count(old) == (count[0] if count else 1), old
        text = text.replace(old, new)
    root = tmp_path_factory.mktemp("fixture")
    path = root / "gcu-v2.0.6.yaml"
    path.write_text(text, encoding="utf-8")
    spec = load_spec(path, "spec/gcu-v2.0.6.yaml")
    render(spec, "python", root / "out", (spec,))
    return root / "out" / "python"


def test_the_document_s_numbers_and_the_fixture_s_differ_in_every_probed_value() -> None:
    assert DOCUMENT.keys() == FIXTURE.keys()
    same = {k for k in DOCUMENT if DOCUMENT[k] == FIXTURE[k]}
    assert same == {"gaze_lat_deg"}, "a probed value that no typed number could change"  # a unit round trip


def test_the_committed_package_has_the_document_s_numbers() -> None:
    assert probe(ROOT / "generated" / "python") == pytest.approx(DOCUMENT)


def test_the_client_and_the_virtual_gcu_follow_the_spec(fixture_package: Path) -> None:
    assert probe(fixture_package) == pytest.approx(FIXTURE)


# ---- the protocol reference reads the packet layout from the model ----------------------------

FILTERS = _language_filters(Language("docs"))
SPEC = load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml")
EXAMPLES = {d: by_order(d) for d in ("host", "gcu")}


def moved(**offsets: int) -> Any:
    return dataclasses.replace(SPEC, packet=dataclasses.replace(SPEC.packet, **offsets))


def test_the_docs_read_the_version_byte_where_the_layout_keeps_it() -> None:
    zoom = SPEC.command("zoom_to")
    assert FILTERS["shown_examples"](EXAMPLES, zoom, SPEC)
    # byte 3 (the length's high byte, 0) read as the version: no example is this revision's
    assert FILTERS["shown_examples"](EXAMPLES, zoom, moved(version_offset=3)) == []
    assert FILTERS["other_versions"](EXAMPLES, zoom, moved(version_offset=3)) == "0"


def test_the_docs_read_the_order_byte_where_the_layout_keeps_it() -> None:
    order = SPEC.command("zoom_to").order
    example = EXAMPLES["host"][order][0]
    assert f"0x{order:02X} zoom_to" in FILTERS["example_block"](example, SPEC)
    with pytest.raises(ValueError, match=f"vector {example.id}: byte 68 is 0x00, but the vector's order is"):
        FILTERS["example_block"](example, moved(order_offset=68))


# ---- the conformance harness writes the version byte where the layout keeps it ----------------


def test_as_version_writes_the_version_byte_where_the_model_keeps_it(monkeypatch: pytest.MonkeyPatch) -> None:
    packet = bytes.fromhex(harness.packets()[0]["hex"])
    assert decode(harness.as_version(packet, 1)).version == 1  # the codec finds it there
    monkeypatch.setattr(harness, "version_offset", lambda: 3)  # a layout with the version at byte 3
    moved = harness.as_version(packet, 9)
    assert (moved[3], moved[4]) == (9, packet[4])
