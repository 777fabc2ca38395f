# SPDX-License-Identifier: MIT OR Apache-2.0
"""python -m xfgcu_mavlink --gcu tcp:192.168.144.108 --mavlink /dev/ttyS1 [options]

Runs the bridge until interrupted (Ctrl-C, SIGTERM), printing a status line every
--status seconds (or, with --json, one JSON object per event and status).
"""

from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import threading
from typing import Any

from xfgcu.client import DEFAULT_RATE_HZ, Client
from xfgcu.sim import parse_model
from xfgcu.transport import DEFAULT_BAUDRATE, TCP_GCU_PORT, UDP_GCU_PORT

from .bridge import Bridge, Config, MavLink


def gcu_client(spec: str, **kw: Any) -> Client:
    """tcp:HOST[:PORT], udp:HOST[:PORT] or serial:DEVICE[:BAUD] as an xfgcu client."""
    kind, _, rest = spec.partition(":")
    if kind == "serial":
        device, _, baud = rest.rpartition(":") if rest.rpartition(":")[2].isdigit() else (rest, "", "")
        return Client.serial(device, int(baud) if baud else DEFAULT_BAUDRATE, **kw)
    host, _, port = rest.partition(":")
    if kind == "tcp":
        return Client.tcp(host or "127.0.0.1", int(port) if port else TCP_GCU_PORT, **kw)
    if kind == "udp":
        return Client.udp(host or "127.0.0.1", int(port) if port else UDP_GCU_PORT, **kw)
    raise argparse.ArgumentTypeError(f"--gcu {spec!r}: expected tcp:HOST[:PORT], udp:HOST[:PORT] or serial:DEVICE[:BAUD]")


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m xfgcu_mavlink", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gcu", required=True, help="the GCU: tcp:HOST[:PORT], udp:HOST[:PORT] or serial:DEVICE[:BAUD]")
    ap.add_argument(
        "--mavlink",
        required=True,
        help="pymavlink connection: /dev/ttyS1, udpin:0.0.0.0:14540, udpout:HOST:PORT, tcp:HOST:PORT, tcpin:0.0.0.0:PORT",
    )
    ap.add_argument("--baud", type=int, default=921600, help="MAVLink serial baud rate (default 921600)")
    ap.add_argument("--sysid", type=int, default=1, help="MAVLink system id (the vehicle's; default 1)")
    ap.add_argument("--gimbal-compid", type=int, default=154, help="gimbal component id (default 154, MAV_COMP_ID_GIMBAL)")
    ap.add_argument("--camera-compid", type=int, default=100, help="camera component id (default 100, MAV_COMP_ID_CAMERA)")
    ap.add_argument("--no-manager", action="store_true", help="gimbal device only (the autopilot is the gimbal manager: PX4 MNT_MODE_IN=4)")
    ap.add_argument("--model", help="pod model until the GCU reports it (D-90AI, or a pod code)")
    cameras = Config.cameras
    ap.add_argument(
        "--cameras", type=lambda s: int(s, 0), default=cameras, help=f"camera mask of zoom, shutter and record (default 0x{cameras:02X})"
    )
    ap.add_argument("--zoom-max", type=float, help="camera 1's largest zoom rate, for CAMERA_SETTINGS.zoomLevel")
    ap.add_argument("--rate", type=float, default=DEFAULT_RATE_HZ, help=f"GCU packets per second (default {DEFAULT_RATE_HZ:g})")
    ap.add_argument("--attitude-hz", type=float, default=20.0, help="GIMBAL_DEVICE_ATTITUDE_STATUS rate (default 20)")
    ap.add_argument("--timeout", type=float, default=1.0, help="seconds to wait for the GCU's execution state (default 1)")
    ap.add_argument(
        "--leap-seconds",
        type=float,
        default=0.0,
        help="added to the autopilot's UTC for the GPS time (default 0, as the document's Appendix 6)",
    )
    ap.add_argument("--ins-timeout", type=float, default=0.5, help="INS invalid after this long without ATTITUDE (default 0.5 s)")
    ap.add_argument("--status", type=float, default=1.0, help="status line every this many seconds (0: none)")
    ap.add_argument("--json", action="store_true", help="JSON log lines (events and status) instead of the status line")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    config = Config(
        sysid=args.sysid,
        gimbal_compid=args.gimbal_compid,
        camera_compid=args.camera_compid,
        manager=not args.no_manager,
        attitude_hz=args.attitude_hz,
        command_timeout=args.timeout,
        cameras=args.cameras,
        model=parse_model(args.model) if args.model else None,
        zoom_max=args.zoom_max,
        leap_seconds=args.leap_seconds,
        attitude_timeout=args.ins_timeout,
        status_s=args.status,
        json_log=args.json,
    )
    client = gcu_client(args.gcu, rate_hz=args.rate, timeout=args.timeout)
    link = MavLink(args.mavlink, args.sysid, (args.gimbal_compid, args.camera_compid), baud=args.baud)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    out = sys.stdout if args.json else sys.stderr
    sys.stdout = sys.stderr  # pymavlink prints link events ("Attempting reconnect"): keep them out of the JSON lines
    with Bridge(client, link, config, out=out) as bridge:
        with contextlib.suppress(KeyboardInterrupt):
            stop.wait()
        bridge.print_status()
    return 0


if __name__ == "__main__":
    sys.exit(main())
