# Copied from runtime/python/xfgcu/monitor.py by generator/ (make generate). Edit that file, not this copy.
# SPDX-License-Identifier: MIT OR Apache-2.0
"""`python -m xfgcu monitor`: the live state of a GCU, updating in place.

Hand-written runtime (runtime/python/xfgcu/monitor.py, copied into the package with a banner),
on the generated codec and xfgcu.client. The monitor is a
host: it sends null commands at the chosen rate with the control values invalid and
the carrier's INS marked invalid, requests sub frame 0x01, and shows every answer.

Bad arguments (a rate of 0, a port out of range, a host that does not resolve) end
with a message and exit status 2; a link that can never open (serial without pyserial)
or a UDP port that cannot be bound ends with exit status 1. A link that cannot be
opened yet (a refused TCP port, a missing device) is retried, and the screen says why
it is down; when answers stop, it says what arrived instead.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import socket
import sys
import time
from collections.abc import Callable
from typing import TextIO

from . import model_name
from .client import Client, GcuState, GcuTimeout
from .facts import RATE_HZ_MIN
from .transport import (
    DEFAULT_BAUDRATE,
    TCP_GCU_PORT,
    UDP_GCU_PORT,
    UDP_HOST_PORT,
    Link,
    LinkSetupError,
    SerialLink,
    TcpLink,
    UdpLink,
    check_port,
    resolve,
    split_address,
)

_CLEAR_BELOW = "\x1b[J"


def _number(
    kind: Callable[[str], float], test: Callable[[float], bool], wanted: str
) -> Callable[[str], float]:
    def parse(text: str) -> float:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {wanted}") from None
        if not math.isfinite(value) or not test(value):
            raise argparse.ArgumentTypeError(f"{text!r} is not {wanted}")
        return value

    return parse


_positive = _number(float, lambda v: v > 0, "a positive number")
_not_negative = _number(float, lambda v: v >= 0, "a number >= 0")
_count = _number(int, lambda v: v >= 0, "an integer >= 0")
_baud = _number(int, lambda v: v > 0, "a positive integer")
_port = _number(int, lambda v: 0 <= v <= 65535, "a port number (0-65535)")

# (argument, its parser) for the numbers run() checks again when it is given a Namespace
_CHECKS = (
    ("rate", _positive),
    ("stale", _positive),
    ("interval", _not_negative),
    ("count", _count),
    ("baud", _baud),
    ("local_port", _port),
)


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
        type=_baud,
        default=DEFAULT_BAUDRATE,
        help=f"serial baud rate ({DEFAULT_BAUDRATE})",
    )
    parser.add_argument(
        "--local-port",
        type=_port,
        default=UDP_HOST_PORT,
        help=f"UDP port to send from and listen on ({UDP_HOST_PORT}, where a GCU sends; 0: any free port)",
    )
    parser.add_argument(
        "--accept-any",
        action="store_true",
        help="take UDP answers from any address (default: only from the GCU's)",
    )
    parser.add_argument(
        "--rate",
        type=_positive,
        default=float(RATE_HZ_MIN),
        help=f"packets per second sent to the GCU ({RATE_HZ_MIN}, the document's minimum)",
    )
    parser.add_argument(
        "--interval",
        type=_not_negative,
        default=0.2,
        help="seconds between screen updates (0.2)",
    )
    parser.add_argument(
        "--count",
        type=_count,
        default=0,
        help="stop after this many updates (default: run until Ctrl-C)",
    )
    parser.add_argument(
        "--stale",
        type=_positive,
        default=1.0,
        help="call the GCU silent after this many seconds without an answer (1.0)",
    )


def check_args(args: argparse.Namespace) -> None:
    """ValueError naming the first bad argument (argparse has checked them already; a
    Namespace built by hand has not)."""
    for name, parse in _CHECKS:
        value = getattr(args, name, None)
        try:
            parse(str(value))
        except argparse.ArgumentTypeError as exc:
            raise ValueError(f"argument --{name.replace('_', '-')}: {exc}") from None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"argument --{name.replace('_', '-')}: {value!r} is not a number")


def make_link(args: argparse.Namespace) -> Link:
    """The link the arguments name; ValueError for a bad address, OSError for a host
    that does not resolve (checked here, so that a typo is an argument error)."""
    if args.udp is not None:
        host, port = split_address(args.udp, UDP_GCU_PORT)
        resolve(host, port, socket.SOCK_DGRAM)
        local_port = check_port(args.local_port, "--local-port", zero=True)
        return UdpLink(host, port, local_port=local_port, accept_any=args.accept_any)
    if args.tcp is not None:
        host, port = split_address(args.tcp, TCP_GCU_PORT)
        resolve(host, port, socket.SOCK_STREAM)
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
        return [head, f"({why} ...)", f"!! {client.diagnose()}"]
    age = state.age()
    lines = [head]
    if age > stale:
        lines.append(f"!! no answer for {age:.1f} s: {client.diagnose()}")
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
    """Show the GCU until --count screens are shown or Ctrl-C: 0; 2 for a bad argument,
    1 if the link cannot be set up (a message on stderr, either way)."""
    stream = out or sys.stdout
    tty = stream.isatty()
    try:
        check_args(args)
        link = make_link(args)
        client = Client(link, rate_hz=args.rate)
    except (ValueError, OSError) as exc:  # OSError: a host that does not resolve
        print(f"error: {exc}", file=sys.stderr)
        return 2
    try:
        client.start()
    except (LinkSetupError, OSError) as exc:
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
