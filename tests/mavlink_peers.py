"""Test peers of the MAVLink bridge, on loopback: a fake autopilot that routes, and a rig.

`FakeAutopilot` plays PX4: it streams HEARTBEAT, ATTITUDE, GLOBAL_POSITION_INT,
GPS_RAW_INT and SYSTEM_TIME as system 1 (or `sysid`) component 1, and routes datagrams between its
companion side (the bridge connects to it with udpout) and its ground side (it sends to
a ground station's udpin port, which answers to where the datagrams came from), as PX4
forwards MAVLink between its instances. Every loop is bounded by `stop()` and timeouts.
"""

from __future__ import annotations

import contextlib
import os
import select
import socket
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
for _path in (ROOT / "generated" / "python", ROOT / "tools"):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))
os.environ.setdefault("MAVLINK20", "1")

from pymavlink import mavutil  # type: ignore[import-untyped]  # noqa: E402

mavutil.set_dialect("common")
mav: Any = mavutil.mavlink


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Flight:
    """What the fake autopilot reports (SI units, degrees)."""

    roll_deg: float = 5.0
    pitch_deg: float = -3.0
    yaw_deg: float = 100.0
    lat_deg: float = 47.3977419
    lon_deg: float = 8.5455938
    alt_m: float = 488.123
    relative_alt_m: float = 30.5
    vel_ned: tuple[float, float, float] = (2.5, -1.25, -0.5)
    satellites: int = 14
    fix_type: int = 3
    unix_s: float = 1_765_000_000.25
    """SYSTEM_TIME.time_unix_usec, at the autopilot's start; it advances with the clock."""
    streaming: bool = True


@dataclass
class Router:
    sent: int = 0
    forwarded_up: int = 0
    forwarded_down: int = 0
    bridge_addr: tuple[str, int] | None = None
    ground_seen: bool = False
    log: list[Any] = field(default_factory=list)


class FakeAutopilot:
    def __init__(self, ground_port: int, *, rate_hz: float = 20.0, flight: Flight | None = None, sysid: int = 1) -> None:
        self.flight = flight or Flight()
        self.router = Router()
        self.rate_hz = rate_hz
        self.companion = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.companion.bind(("127.0.0.1", 0))
        self.ground = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.ground.bind(("127.0.0.1", 0))
        self.ground_addr = ("127.0.0.1", ground_port)
        self._enc = mav.MAVLink(None, srcSystem=sysid, srcComponent=1)
        self._parser = mav.MAVLink(None, srcSystem=sysid, srcComponent=1)
        self._parser.robust_parsing = True
        self._stop = threading.Event()
        self._started = time.monotonic()
        self._thread = threading.Thread(target=self._loop, name="fake-autopilot", daemon=True)
        self.from_bridge: list[Any] = []
        self.lock = threading.Lock()

    @property
    def companion_port(self) -> int:
        return int(self.companion.getsockname()[1])

    def start(self) -> FakeAutopilot:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=3)
        self.companion.close()
        self.ground.close()

    def __enter__(self) -> FakeAutopilot:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def send_to_bridge(self, msg: Any) -> None:
        """Send one message of the autopilot (its system, component 1) to the bridge."""
        if self.router.bridge_addr is not None:
            self.companion.sendto(msg.pack(self._enc), self.router.bridge_addr)
            self._enc.seq = (self._enc.seq + 1) % 256

    def send_raw_to_bridge(self, data: bytes) -> None:
        if self.router.bridge_addr is not None:
            self.companion.sendto(data, self.router.bridge_addr)

    def messages(self, kind: str) -> list[Any]:
        with self.lock:
            return [m for m in self.from_bridge if m.get_type() == kind]

    def _stream(self) -> None:
        f = self.flight
        boot_ms = int((time.monotonic() - self._started) * 1000)
        import math

        n, e, d = f.vel_ned
        msgs = [mav.MAVLink_heartbeat_message(mav.MAV_TYPE_QUADROTOR, mav.MAV_AUTOPILOT_PX4, 0, 0, mav.MAV_STATE_ACTIVE, 3)]
        if f.streaming:
            msgs += [
                mav.MAVLink_attitude_message(
                    boot_ms, math.radians(f.roll_deg), math.radians(f.pitch_deg), math.radians(f.yaw_deg), 0, 0, 0
                ),
                mav.MAVLink_global_position_int_message(
                    boot_ms,
                    round(f.lat_deg * 1e7),
                    round(f.lon_deg * 1e7),
                    round(f.alt_m * 1000),
                    round(f.relative_alt_m * 1000),
                    round(n * 100),
                    round(e * 100),
                    round(d * 100),
                    65535,
                ),  # fmt: skip
                mav.MAVLink_gps_raw_int_message(
                    0, f.fix_type, round(f.lat_deg * 1e7), round(f.lon_deg * 1e7), round(f.alt_m * 1000), 100, 100, 0, 0, f.satellites
                ),
                mav.MAVLink_system_time_message(int((f.unix_s + time.monotonic() - self._started) * 1e6), boot_ms),
            ]
        for msg in msgs:
            data = msg.pack(self._enc)
            self._enc.seq = (self._enc.seq + 1) % 256
            if self.router.bridge_addr is not None:
                self.companion.sendto(data, self.router.bridge_addr)
            self.ground.sendto(data, self.ground_addr)
            self.router.sent += 1

    def _loop(self) -> None:
        period = 1.0 / self.rate_hz
        due = time.monotonic()
        while not self._stop.is_set():
            now = time.monotonic()
            if now >= due:
                due = now + period
                with contextlib.suppress(OSError):
                    self._stream()
            ready, _, _ = select.select([self.companion, self.ground], [], [], max(0.0, min(period, due - now)))
            for sock in ready:
                try:
                    data, addr = sock.recvfrom(65536)
                except OSError:
                    continue
                if sock is self.companion:
                    self.router.bridge_addr = addr
                    self.router.forwarded_down += 1
                    self._record(data)
                    with contextlib.suppress(OSError):
                        self.ground.sendto(data, self.ground_addr)
                else:
                    self.router.ground_seen = True
                    if self.router.bridge_addr is not None:
                        self.router.forwarded_up += 1
                        self.companion.sendto(data, self.router.bridge_addr)

    def _record(self, data: bytes) -> None:
        try:
            msgs = self._parser.parse_buffer(data) or []
        except Exception:
            return
        with self.lock:
            self.from_bridge.extend(msgs)
            del self.from_bridge[:-2000]  # bounded


def wait_until(predicate: Any, timeout: float, step: float = 0.02) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return bool(predicate())


class Rig:
    """Virtual GCU (TCP) <- client <- bridge -> fake autopilot (router) -> pymavlink ground station."""

    def __init__(
        self,
        model: int | None = None,
        *,
        flight: Flight | None = None,
        autopilot_rate_hz: float = 20.0,
        ground_station: bool = True,
        **config: Any,
    ) -> None:
        """`ground_station=False`: no pymavlink ground station (another one, MAVSDK, takes its port)."""
        from xfgcu import PodCode
        from xfgcu.client import Client
        from xfgcu.sim import Simulator
        from xfgcu_mavlink.bridge import Bridge, Config, MavLink

        self.executed: list[tuple[Any, Any]] = []
        self.sim = Simulator(PodCode.D_80AI if model is None else model, udp_port=None, tcp_port=0, on_execute=self._executed)
        ground_port = free_udp_port()
        self.autopilot = FakeAutopilot(ground_port, flight=flight, rate_hz=autopilot_rate_hz)
        self.gcs: Any = None
        if ground_station:
            self.gcs = mavutil.mavlink_connection(f"udpin:127.0.0.1:{ground_port}", source_system=255, source_component=190)
        self.sim.start()
        self.autopilot.start()
        self.client = Client.tcp(*self.sim.tcp_address, timeout=1.0)
        self.link = MavLink(f"udpout:127.0.0.1:{self.autopilot.companion_port}", 1, (154, 100))
        # 1 s without an attitude makes the INS invalid: a shared test machine can stall threads for 0.5 s
        # Timeouts with room for a loaded build machine (two fresh-clone CI runs acked a gaze command
        # FAILED while cargo builds ran beside the tests); the tests that watch them read these values.
        self.config = Config(**{"zoom_max": 30.0, "attitude_timeout": 2.0, "command_timeout": 3.0, **config})
        self.bridge = Bridge(self.client, self.link, self.config)
        self.received: list[Any] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._reader = threading.Thread(target=self._read, name="gcs-reader", daemon=True)

    def _executed(self, command: Any, feedback: Any) -> None:
        self.executed.append((command, feedback))

    def start(self) -> Rig:
        self.bridge.start()
        if self.gcs is not None:
            self._reader.start()
            self.gcs.mav.heartbeat_send(mav.MAV_TYPE_GCS, mav.MAV_AUTOPILOT_INVALID, 0, 0, mav.MAV_STATE_ACTIVE)
        if not wait_until(lambda: self.client.state is not None and self.autopilot.router.bridge_addr is not None, 5.0):
            raise RuntimeError("the rig did not come up")
        if self.autopilot.flight.streaming and not wait_until(
            lambda: self.bridge.carrier.position_valid(time.monotonic()) and self.bridge.carrier.ins_valid(time.monotonic()), 3.0
        ):
            raise RuntimeError("no carrier data reached the bridge")
        # and through the bridge's client to the pod: a test may send a gaze command at once, which the pod
        # refuses without a valid INS (seen once: ROI acked FAILED when the pod had no carrier data yet)
        if self.autopilot.flight.streaming and not wait_until(lambda: self.pod(lambda p: p.gnss is not None and p.ins_valid), 3.0):
            raise RuntimeError("no carrier data reached the pod")
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._reader.is_alive():
            self._reader.join(timeout=2)
        self.bridge.stop()
        self.autopilot.stop()
        self.sim.stop()
        if self.gcs is not None:
            self.gcs.close()

    def __enter__(self) -> Rig:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _read(self) -> None:
        while not self._stop.is_set():
            try:
                msg = self.gcs.recv_match(blocking=True, timeout=0.05)
            except Exception:
                continue
            if msg is not None and msg.get_type() != "BAD_DATA":
                with self._lock:
                    self.received.append(msg)
                    del self.received[:-5000]

    def messages(self, kind: str, src_comp: int | None = None) -> list[Any]:
        with self._lock:
            return [m for m in self.received if m.get_type() == kind and (src_comp is None or m.get_srcComponent() == src_comp)]

    def wait_message(self, kind: str, predicate: Any = None, timeout: float = 3.0, src_comp: int | None = None) -> Any:
        found: list[Any] = []

        def seen() -> bool:
            found[:] = [m for m in self.messages(kind, src_comp) if predicate is None or predicate(m)]
            return bool(found)

        if not wait_until(seen, timeout):
            raise AssertionError(f"no {kind} within {timeout} s")
        return found[-1]

    def command(self, target_comp: int, command: int, *params: float, timeout: float = 4.0, confirmation: int = 0) -> Any:
        """COMMAND_LONG to the bridge; the COMMAND_ACK that answers it."""
        with self._lock:
            before = len(self.received)
        p = list(params) + [0.0] * (7 - len(params))
        self.gcs.mav.command_long_send(1, target_comp, command, confirmation, *p)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self._lock:
                acks = [m for m in self.received[before:] if m.get_type() == "COMMAND_ACK" and m.command == command]
            if acks:
                return acks[0]
            time.sleep(0.01)
        raise AssertionError(f"no COMMAND_ACK for command {command} within {timeout} s")

    def orders(self) -> list[int]:
        return [c.order for c, _f in self.executed]

    def pod(self, fn: Any) -> Any:
        return self.sim.call(lambda: fn(self.sim.pod))
