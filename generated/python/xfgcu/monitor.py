"""`python -m xfgcu monitor`: the live state of a GCU, updating in place.

Hand-written runtime (templates/python/xfgcu/monitor.py, copied into the package as is),
on the generated codec and xfgcu.client. The monitor is a
host: it sends null commands at the chosen rate with the control values invalid and
the carrier's INS marked invalid, requests sub frame 0x01, and shows every answer.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
from typing import TextIO

from .client import Client, GcuState, GcuTimeout
from .transport import (
    DEFAULT_BAUDRATE,
    TCP_GCU_PORT,
    UDP_GCU_PORT,
    Link,
    SerialLink,
    TcpLink,
    UdpLink,
    split_address,
)
from .v0_2.enums import model_name

_CLEAR_BELOW = "\x1b[J"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument(
        "--udp",
        metavar="HOST[:PORT]",
        help=f"the GCU's address and UDP port (default port {UDP_GCU_PORT})",
    )
    where.add_argument(
        "--tcp",
        metavar="HOST[:PORT]",
        help=f"the GCU's TCP server (default port {TCP_GCU_PORT})",
    )
    where.add_argument(
        "--serial",
        metavar="DEVICE",
        help="a serial device or the virtual GCU's pty (needs pyserial)",
    )
    parser.add_argument(
        "--baud",
        type=int,
        default=DEFAULT_BAUDRATE,
        help=f"serial baud rate ({DEFAULT_BAUDRATE})",
    )
    parser.add_argument(
        "--local-port",
        type=int,
        default=0,
        help="UDP port to send from and listen on (default: any free port)",
    )
    parser.add_argument(
        "--rate",
        type=float,
        default=30.0,
        help="packets per second sent to the GCU (30, the document's minimum)",
    )
    parser.add_argument(
        "--interval",
        type=float,
        default=0.2,
        help="seconds between screen updates (0.2)",
    )
    parser.add_argument(
        "--count",
        type=int,
        default=0,
        help="stop after this many updates (default: run until Ctrl-C)",
    )
    parser.add_argument(
        "--stale",
        type=float,
        default=1.0,
        help="call the GCU silent after this many seconds without an answer (1.0)",
    )


def make_link(args: argparse.Namespace) -> Link:
    if args.udp is not None:
        host, port = split_address(args.udp, UDP_GCU_PORT)
        return UdpLink(host, port, local_port=args.local_port)
    if args.tcp is not None:
        host, port = split_address(args.tcp, TCP_GCU_PORT)
        return TcpLink(host, port)
    return SerialLink(args.serial, args.baud)


def _on(bits: object) -> str:
    """The names of the one-bit flags that are set (reserved bits left out)."""
    flags = getattr(bits, "BITS", ())
    names = [n for n, _, width in flags if width == 1 and not n.startswith("reserved")]
    on = [n for n in names if getattr(bits, n)]
    return ", ".join(on) or "-"


def render(client: Client, state: GcuState | None, stale: float) -> list[str]:
    """The monitor's screen for `state`, as lines."""
    s = client.stats
    head = f"XF GCU monitor | {client.link.name} | sent {s.sent} answers {s.received}"
    head += f" bad CRC {s.crc_errors} reconnects {s.reconnects}"
    if state is None:
        why = "connecting" if not client.connected else "waiting for the first answer"
        return [head, f"({why} ...)"]
    age = state.age()
    lines = [head]
    if age > stale:
        lines.append(f"!! no answer for {age:.1f} s: the GCU stopped answering")
    m = state.main
    mode = m.mode
    lines.append(f"mode      {mode.name.lower():<14} (0x{int(mode):02X})")
    x, y, z = m.rel_angle_x_deg, m.rel_angle_y_deg, m.rel_angle_z_deg
    lines.append(f"relative  x {x:8.2f}  y {y:8.2f}  z {z:8.2f} deg")
    x, y, z = m.abs_roll_deg, m.abs_pitch_deg, m.abs_yaw_deg
    lines.append(f"absolute  roll {x:8.2f}  pitch {y:8.2f}  yaw {z:8.2f} deg")
    x, y, z = m.ang_vel_x_dps, m.ang_vel_y_dps, m.ang_vel_z_dps
    lines.append(f"rates     x {x:8.2f}  y {y:8.2f}  z {z:8.2f} deg/s")
    lines.append(f"target    miss h {m.miss_horizontal:5d}  v {m.miss_vertical:5d}")
    lines.append(f"pod       {_on(m.pod_status)}")
    sub = state.sub
    if sub is None:
        lines.append("sub frame (none received)")
    else:
        name = model_name(sub.pod_code) or f"unknown {int(sub.pod_code)}"
        versions = f"hw {sub.hw_version_value:.1f}  fw {sub.fw_version_value:.1f}"
        zone = f"time zone UTC{sub.time_zone:+d}"
        lines.append(f"model     {name} (pod code {int(sub.pod_code)})  {versions}  {zone}")
        lines.append(f"zoom      cam1 {sub.zoom_cam1_x:5.1f}x  cam2 {sub.zoom_cam2_x:5.1f}x")
        distance = f"{sub.target_distance_m:.1f} m" if sub.target_distance_valid else "invalid"
        where = f"{sub.target_lat_deg:.7f}, {sub.target_lon_deg:.7f}, {sub.target_alt_m:.1f} m"
        lines.append(f"range     {distance}  target {where}")
        lines.append(f"camera    {_on(sub.camera_status)}  pip {sub.camera_status.pip_mode}")
        lines.append(f"thermal   {_on(sub.thermal_status)}")
        lines.append(f"errors    {_on(sub.error_code)}")
    fb = state.feedback
    if fb.order:
        state_text = fb.state_name or ("-" if fb.state is None else f"0x{fb.state:02X}")
        lines.append(f"answer    {fb.command or f'order 0x{fb.order:02X}'}: {state_text}")
    return lines


def run(args: argparse.Namespace, out: TextIO | None = None) -> int:
    stream = out or sys.stdout
    tty = stream.isatty()
    try:
        link = make_link(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    client = Client(link, rate_hz=args.rate)
    try:
        client.start()
    except OSError as exc:
        print(f"error: {link.name}: {exc}", file=sys.stderr)
        return 1
    shown = 0
    height = 0
    try:
        with contextlib.suppress(GcuTimeout):  # the first screen shows the GCU, if it answers
            client.wait_state(timeout=args.stale)
        while not args.count or shown < args.count:
            if shown:
                time.sleep(args.interval)
            lines = render(client, client.state, args.stale)
            if tty:
                if height:
                    stream.write(f"\x1b[{height}F")
                stream.write("".join(f"{line}\x1b[K\n" for line in lines) + _CLEAR_BELOW)
            else:
                stream.write("\n".join(lines) + "\n\n")
            stream.flush()
            height = len(lines)
            shown += 1
    except KeyboardInterrupt:
        pass
    finally:
        client.close()
    return 0
