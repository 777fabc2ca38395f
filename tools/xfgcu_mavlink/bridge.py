# SPDX-License-Identifier: MIT OR Apache-2.0
"""The bridge: one GCU link (through xfgcu.client.Client) and one MAVLink link (pymavlink).

Threads: `rx` reads MAVLink and dispatches (never blocks on the GCU), `worker` runs the
commands one at a time through the client and acknowledges them, `tick` sends the
periodic messages (heartbeats, attitude status, manager and capture status), writes the
carrier data and the gimbal setpoint into the client, and prints the status line.

Everything the bridge holds is bounded: the command queue (`Config.queue`, a full queue
is answered TEMPORARILY_REJECTED), the table of recent commands kept to answer
retransmissions (32), and pymavlink's last-message-per-type cache.
"""

from __future__ import annotations

import contextlib
import dataclasses
import importlib
import json
import math
import os
import queue
import select
import socket
import struct
import sys
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any, TextIO

from xfgcu import (
    AngleControl,
    CameraMask,
    Command,
    EulerControl,
    Focus,
    GazeGuide,
    GcuMain,
    HeadFollow,
    HeadLock,
    Neutral,
    Order,
    Record,
    Shutter,
    Track,
    TrackAction,
    ZoomIn,
    ZoomOut,
    ZoomStop,
    ZoomTo,
    model_name,
    supports,
)
from xfgcu.client import Client, CommandTimeout, GcuState

from . import mapping
from .attitude import camera_rates_to_frd, euler_to_quaternion, quaternion_is_valid, quaternion_to_euler, wrap180
from .carrier import CarrierTracker, from_si
from .mapping import Route

_SETPOINT_ORDERS = {
    (True, True): Order.EULER_CONTROL,  # (angles, yaw in earth frame)
    (True, False): Order.ANGLE_CONTROL,
    (False, True): Order.HEAD_LOCK,
    (False, False): Order.HEAD_FOLLOW,
}
_MODE_COMMANDS: dict[int, Callable[[], Command]] = {
    Order.EULER_CONTROL: EulerControl,
    Order.ANGLE_CONTROL: AngleControl,
    Order.HEAD_LOCK: HeadLock,
    Order.HEAD_FOLLOW: HeadFollow,
}
_CASES = {
    (True, True): "angles, yaw in earth frame",
    (True, False): "angles, yaw in vehicle frame",
    (False, True): "rates, yaw in earth frame",
    (False, False): "rates, yaw in vehicle frame",
}
_RECENT = 32  # commands remembered to answer retransmissions
_PEERS = 16  # MAVLink peers remembered (each new one is sent the information messages)
_RETRANSMIT_S = 3.0
_SETPOINT_TIMEOUT_S = 1.0  # a rate setpoint older than this stops the pod
_MODE_RETRY_S = 1.0


def load_pymavlink() -> tuple[ModuleType, ModuleType]:
    """(mavutil, the common dialect), MAVLink 2. pymavlink is imported only here."""
    os.environ.setdefault("MAVLINK20", "1")
    mavutil = importlib.import_module("pymavlink.mavutil")
    mavutil.set_dialect("common")
    return mavutil, mavutil.mavlink


@dataclass
class Config:
    sysid: int = 1
    gimbal_compid: int = 154  # MAV_COMP_ID_GIMBAL
    camera_compid: int = 100  # MAV_COMP_ID_CAMERA
    manager: bool = True
    """Also act as the gimbal manager (off when the autopilot is the manager, PX4's MNT_MODE_IN=4)."""
    attitude_hz: float = 20.0
    tick_hz: float = 50.0
    command_timeout: float = 1.0
    cameras: int = int(CameraMask.CAMERA_1)
    """The KK camera mask of the zoom, shutter and record commands."""
    model: int | None = None
    """The pod code, if known before the GCU tells it (its sub frame)."""
    queue: int = 16
    zoom_max: float | None = None
    """Camera 1's largest zoom rate, for CAMERA_SETTINGS.zoomLevel (the document gives no optics)."""
    leap_seconds: float = 0.0
    attitude_timeout: float = 0.5
    """The carrier's INS is marked invalid when no attitude came for this long (s)."""
    position_timeout: float = 2.0
    """The host sub frame is left out when no position came for this long (s)."""
    status_s: float = 0.0
    """Print a status line every this many seconds (0: never)."""
    json_log: bool = False


@dataclass
class BridgeStats:
    mav_received: int = 0
    mav_bad: int = 0
    """Frames pymavlink rejected (bad CRC, bad length, unknown message): BAD_DATA."""
    mav_ignored: int = 0
    """Messages for other systems or components, or that the bridge does not use."""
    mav_sent: int = 0
    mav_send_errors: int = 0
    mav_link_errors: int = 0
    commands: int = 0
    duplicates: int = 0
    queue_full: int = 0
    setpoints: int = 0
    mode_changes: int = 0
    acks: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class Setpoint:
    angles: bool
    yaw_earth: bool
    values: tuple[float | None, float | None, float | None]
    """roll, pitch, yaw in deg (angles) or deg/s (rates); None keeps the axis."""
    at: float

    @property
    def order(self) -> int:
        return _SETPOINT_ORDERS[(self.angles, self.yaw_earth)]


@dataclass
class CommandIn:
    """A COMMAND_LONG or COMMAND_INT, normalised."""

    command: int
    params: tuple[float, float, float, float, float, float, float]
    src: tuple[int, int]
    target_component: int
    confirmation: int = 0
    int_frame: bool = False

    @property
    def key(self) -> tuple[int, int, int, bytes]:
        """Sender, command and parameters: what a retransmission repeats (NaN packs the same each time)."""
        return (self.src[0], self.src[1], self.command, struct.pack("<7d", *self.params))


@dataclass
class Job:
    cmd: CommandIn
    route: Route
    commands: list[Command]
    ack_compid: int
    after: Callable[[], None] | None = None
    decide: Callable[[], Outcome | None] | None = None
    """Run by the worker just before the commands: an outcome here answers without sending."""


@dataclass
class Outcome:
    result: str
    param2: int = 0
    why: str = ""
    foreign: bool = False
    """Not a command (or message) of this bridge: sent to all components, it is left to the others."""


class MavLink:
    """The MAVLink side: one pymavlink connection, sending as several components."""

    def __init__(self, url: str, sysid: int, compids: tuple[int, ...], *, baud: int = 115200) -> None:
        self.mavutil, self.mav = load_pymavlink()
        self.url = url
        self.baud = baud
        self.sysid = sysid
        self._lock = threading.Lock()
        self.conn: Any = None
        self._encoders = {c: self.mav.MAVLink(_Writer(self), srcSystem=sysid, srcComponent=c) for c in compids}
        self.stats: BridgeStats | None = None

    def open(self) -> None:
        kw: dict[str, Any] = {"source_system": self.sysid, "robust_parsing": True}
        if self.url.startswith("tcp:"):
            kw["autoreconnect"] = True
        if self.url.split(":", 1)[0] not in ("udpin", "udpout", "udp", "tcp", "tcpin", "udpbcast"):
            kw["baud"] = self.baud
        self.conn = self.mavutil.mavlink_connection(self.url, **kw)
        if self.url.startswith("udpout:"):
            _bind_source(self.conn.port, self.conn.destination_addr)

    def close(self) -> None:
        conn, self.conn = self.conn, None
        if conn is not None:
            with contextlib.suppress(Exception):
                conn.close()

    def recv(self, timeout: float) -> Any:
        """One message, or None after about `timeout` seconds.

        pymavlink's reconnect (TCP) is not thread-safe: a read that sees EOF and a write that sees a
        reset, in two threads, would each open a new connection and the second would close the first.
        So every call into the connection, reads included, holds the one lock; only the wait for data
        happens outside it.
        """
        conn = self.conn
        if conn is None:
            time.sleep(timeout)
            return None
        with self._lock:
            msg = conn.recv_match(blocking=False)
        if msg is not None:
            return msg
        port = getattr(conn, "port", None)
        try:
            fd = port.fileno() if port is not None and hasattr(port, "fileno") else conn.fd
            if fd is None or fd < 0:
                time.sleep(timeout)
            else:
                select.select([fd], [], [], timeout)
        except (OSError, ValueError):  # closed under us by a reconnect: the next read says what happened
            time.sleep(min(timeout, 0.05))
        with self._lock:
            return conn.recv_match(blocking=False)

    def write(self, data: bytes) -> None:
        conn = self.conn
        if conn is None:
            raise OSError("the MAVLink link is closed")
        with self._lock:
            conn.write(data)

    def send(self, compid: int, msg: Any) -> None:
        encoder = self._encoders[compid]
        with self._lock:  # one sequence number per component, in order
            encoder.send(msg)


def _bind_source(sock: socket.socket, destination: tuple[str, int]) -> None:
    """Bind a udpout socket to the local address its datagrams leave from (127.0.0.1 for a peer
    on loopback). pymavlink leaves it unbound, so the first send binds it to every address."""
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
            probe.connect(destination)  # no datagram: the kernel picks the route and the source address
            local = probe.getsockname()[0]
        sock.bind((local, 0))
    except OSError:  # no route yet (an interface still coming up): the kernel binds it at the first send
        pass


class _Writer:
    def __init__(self, link: MavLink) -> None:
        self.link = link

    def write(self, data: bytes) -> None:
        conn = self.link.conn
        if conn is None:
            raise OSError("the MAVLink link is closed")
        conn.write(data)


class Bridge:
    """An XF pod as a MAVLink gimbal device (and manager) and camera."""

    def __init__(self, client: Client, link: MavLink, config: Config | None = None, *, out: TextIO | None = None) -> None:
        self.client = client
        self.link = link
        self.config = config or Config()
        self.mav = link.mav
        self.stats = BridgeStats()
        c = self.config
        self.carrier = CarrierTracker(attitude_timeout=c.attitude_timeout, position_timeout=c.position_timeout, leap_seconds=c.leap_seconds)
        self.out = out or sys.stderr
        self._jobs: queue.Queue[Job | None] = queue.Queue(maxsize=self.config.queue)
        self._recent: OrderedDict[tuple[int, int, int, bytes], tuple[float, Outcome | None, int]] = OrderedDict()
        self._recent_lock = threading.Lock()
        self._count_lock = threading.Lock()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._started = time.monotonic()
        self._setpoint: Setpoint | None = None
        self._mode_order: int | None = None
        self._mode_pending: int | None = None
        self._mode_tried: tuple[int, float] | None = None
        self._neutral_flag = False
        self.images = 0
        self._recording_since: float | None = None
        self._primary: tuple[int, int] = (0, 0)
        self._secondary: tuple[int, int] = (0, 0)
        self._sent_info = False
        self._peers: dict[tuple[int, int], float] = {}
        self._manager_commands = {int(getattr(self.mav, n)) for n in mapping.MANAGER_INPUTS if n.startswith("MAV_CMD_")}
        self.last_error: Exception | None = None

    # ---- life cycle ----------------------------------------------------------------------

    def start(self) -> Bridge:
        self._event("start", mavlink=self.link.url, gcu=self.client.link.name)
        self.client.start()
        self.link.open()
        for target, name in ((self._rx_loop, "rx"), (self._worker, "worker"), (self._tick_loop, "tick")):
            thread = threading.Thread(target=target, name=f"xfgcu-mavlink-{name}", daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def stop(self) -> None:
        self._stop.set()
        with contextlib.suppress(queue.Full):
            self._jobs.put_nowait(None)
        for thread in self._threads:
            thread.join(timeout=3)
        self.link.close()
        self.client.close()

    def __enter__(self) -> Bridge:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # ---- the pod -------------------------------------------------------------------------

    def state(self, max_age: float = 1.0) -> GcuState | None:
        state = self.client.state
        if state is None or state.age() > max_age:
            return None
        return state

    @property
    def pod_code(self) -> int | None:
        state = self.client.state
        if state is not None and state.sub is not None and state.sub.header != 0:
            return int(state.sub.pod_code)
        return self.config.model

    def supported(self, order: int) -> bool:
        code = self.pod_code
        return True if code is None else supports(code, order)

    def _recording(self) -> bool | None:
        state = self.state()
        if state is None or state.sub is None:
            return None
        return bool(state.sub.camera_status.recording)

    # ---- MAVLink in ----------------------------------------------------------------------

    def _rx_loop(self) -> None:
        while not self._stop.is_set():
            try:
                msg = self.link.recv(0.1)
            except Exception as exc:  # a dropped serial/TCP link: reopen it
                self.stats.mav_link_errors += 1
                self.last_error = exc
                self._event("mavlink_error", error=str(exc))
                self.link.close()
                self._stop.wait(0.5)
                with contextlib.suppress(Exception):
                    self.link.open()
                continue
            if msg is None:
                continue
            try:
                self.handle(msg)
            except Exception as exc:  # a message the bridge cannot take must not stop it
                self.last_error = exc
                self.stats.mav_bad += 1
                self._event("error", error=repr(exc), message=str(msg.get_type()))

    def handle(self, msg: Any) -> None:
        """Take one MAVLink message (from the rx thread)."""
        kind = msg.get_type()
        if kind == "BAD_DATA":
            self.stats.mav_bad += 1
            return
        self.stats.mav_received += 1
        if msg.get_srcSystem() == self.config.sysid and msg.get_srcComponent() in self._own():
            self.stats.mav_ignored += 1  # our own messages, echoed by a router
            return
        if msg.get_srcSystem() == self.config.sysid and self.carrier.feed(msg):
            return  # carrier data of this vehicle only: another vehicle's on a shared link is ignored below
        if kind == "HEARTBEAT":
            self._heartbeat_in(msg)
            return
        if kind in ("COMMAND_LONG", "COMMAND_INT"):
            cmd = self._command_in(msg)
            if cmd is not None:
                self.on_command(cmd)
            return
        setpoint = kind in ("GIMBAL_DEVICE_SET_ATTITUDE", "GIMBAL_MANAGER_SET_ATTITUDE", "GIMBAL_MANAGER_SET_PITCHYAW")
        if setpoint and not self.config.manager and kind in mapping.MANAGER_INPUTS:
            setpoint = False  # the autopilot is the gimbal manager: it sends GIMBAL_DEVICE_SET_ATTITUDE
        if setpoint and self._for_us(msg.target_system, msg.target_component, gimbal=True):
            self._setpoint_message(kind, msg)
            return
        self.stats.mav_ignored += 1

    def _heartbeat_in(self, msg: Any) -> None:
        """A new peer (a ground station, an autopilot): tell it what the bridge is at once."""
        peer = (msg.get_srcSystem(), msg.get_srcComponent())
        if peer in self._peers:
            return
        if len(self._peers) >= _PEERS:
            self._peers.pop(next(iter(self._peers)))
        self._peers[peer] = time.monotonic()
        self._event("peer", system=peer[0], component=peer[1], type=int(msg.type))
        self._announce()

    def _announce(self) -> None:
        c = self.config
        self._send(c.gimbal_compid, self.gimbal_device_information())
        if c.manager:
            self._send(c.gimbal_compid, self.gimbal_manager_information())
        self._send(c.camera_compid, self.camera_information())

    def _own(self) -> tuple[int, int]:
        return (self.config.gimbal_compid, self.config.camera_compid)

    def _for_us(self, system: int, component: int, *, gimbal: bool | None = None) -> bool:
        if system not in (0, self.config.sysid):
            return False
        if component == 0:
            return True
        if gimbal is None:
            return component in self._own()
        return component == (self.config.gimbal_compid if gimbal else self.config.camera_compid)

    def _command_in(self, msg: Any) -> CommandIn | None:
        if not self._for_us(msg.target_system, msg.target_component):
            self.stats.mav_ignored += 1
            return None
        src = (msg.get_srcSystem(), msg.get_srcComponent())
        if msg.get_type() == "COMMAND_LONG":
            params = (msg.param1, msg.param2, msg.param3, msg.param4, msg.param5, msg.param6, msg.param7)
            return CommandIn(msg.command, params, src, msg.target_component, msg.confirmation)
        params = (msg.param1, msg.param2, msg.param3, msg.param4, float(msg.x), float(msg.y), msg.z)
        return CommandIn(msg.command, params, src, msg.target_component, 0, int_frame=True)

    # ---- gimbal setpoints ----------------------------------------------------------------

    def _setpoint_message(self, kind: str, msg: Any) -> None:
        mav = self.mav
        flags = int(msg.flags)
        if kind == "GIMBAL_DEVICE_SET_ATTITUDE":
            earth = self._yaw_earth(
                flags,
                mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK,
                mav.GIMBAL_DEVICE_FLAGS_YAW_IN_EARTH_FRAME,
                mav.GIMBAL_DEVICE_FLAGS_YAW_IN_VEHICLE_FRAME,
            )
            neutral = bool(flags & mav.GIMBAL_DEVICE_FLAGS_NEUTRAL)
        else:
            earth = self._yaw_earth(
                flags,
                mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK,
                mav.GIMBAL_MANAGER_FLAGS_YAW_IN_EARTH_FRAME,
                mav.GIMBAL_MANAGER_FLAGS_YAW_IN_VEHICLE_FRAME,
            )
            neutral = bool(flags & mav.GIMBAL_MANAGER_FLAGS_NEUTRAL)
        if kind != "GIMBAL_DEVICE_SET_ATTITUDE" and msg.gimbal_device_id not in (0, self.config.gimbal_compid):
            self.stats.mav_ignored += 1
            return
        if neutral:
            if not self._neutral_flag:
                self._neutral_flag = True
                self._submit_async(Neutral())
            return
        self._neutral_flag = False
        if kind == "GIMBAL_MANAGER_SET_PITCHYAW":
            sp = self.pitchyaw_setpoint(msg.pitch, msg.yaw, msg.pitch_rate, msg.yaw_rate, earth, radians=True)
        else:
            sp = self.attitude_setpoint(tuple(msg.q), (msg.angular_velocity_x, msg.angular_velocity_y, msg.angular_velocity_z), earth)
        if sp is not None:
            self.stats.setpoints += 1
            mapping.route(kind, _CASES[(sp.angles, sp.yaw_earth)])  # every handled input has a row
            self._setpoint = sp

    @staticmethod
    def _yaw_earth(flags: int, lock: int, earth: int, vehicle: int) -> bool:
        """Whether the yaw is in the earth frame: the frame flags say so, YAW_LOCK only when neither
        is set (common.xml, the description of GIMBAL_DEVICE_SET_ATTITUDE)."""
        if flags & vehicle:
            return False
        if flags & earth:
            return True
        return bool(flags & lock)

    def attitude_setpoint(self, q: tuple[float, ...], rates: tuple[float, float, float], yaw_earth: bool) -> Setpoint | None:
        """A quaternion (or, if it is NaN, rates in rad/s) as a setpoint."""
        now = time.monotonic()
        if quaternion_is_valid(q):
            roll, pitch, yaw = (math.degrees(a) for a in quaternion_to_euler((q[0], q[1], q[2], q[3])))
            return Setpoint(True, yaw_earth, (roll, pitch, wrap180(yaw)), now)
        if any(math.isfinite(r) for r in rates):
            values = tuple(math.degrees(r) if math.isfinite(r) else 0.0 for r in rates)
            return Setpoint(False, yaw_earth, (values[0], values[1], values[2]), now)
        return None

    def pitchyaw_setpoint(
        self, pitch: float, yaw: float, pitch_rate: float, yaw_rate: float, yaw_earth: bool, *, radians: bool
    ) -> Setpoint | None:
        """GIMBAL_MANAGER_SET_PITCHYAW (rad) or MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW (deg)."""
        conv: Callable[[float], float] = math.degrees if radians else float
        now = time.monotonic()
        if math.isfinite(pitch) or math.isfinite(yaw):
            p = conv(pitch) if math.isfinite(pitch) else None
            y = wrap180(conv(yaw)) if math.isfinite(yaw) else None
            return Setpoint(True, yaw_earth, (0.0, p, y), now)
        if math.isfinite(pitch_rate) or math.isfinite(yaw_rate):
            pr = conv(pitch_rate) if math.isfinite(pitch_rate) else 0.0
            yr = conv(yaw_rate) if math.isfinite(yaw_rate) else 0.0
            return Setpoint(False, yaw_earth, (0.0, pr, yr), now)
        return None

    def _apply_setpoint(self, now: float) -> None:
        sp = self._setpoint
        if sp is None:
            return
        order = sp.order
        if self._mode_order != order:
            self.client.release_control()
            if self._mode_pending is None and self.supported(order):
                tried = self._mode_tried
                if tried is None or tried[0] != order or now - tried[1] > _MODE_RETRY_S:
                    self._mode_tried = (order, now)
                    self._change_mode(order)
            return
        state = self.state()
        if sp.angles:
            roll, pitch, yaw = sp.values
            if state is not None:
                main = state.main
                pitch = main.abs_pitch_deg if pitch is None else pitch
                yaw = (wrap180(main.abs_yaw_deg) if sp.yaw_earth else main.rel_angle_z_deg) if yaw is None else yaw
            self.client.set_angles(roll_deg=roll or 0.0, pitch_deg=pitch or 0.0, yaw_deg=yaw or 0.0)
        elif now - sp.at > _SETPOINT_TIMEOUT_S:
            self.client.set_rates()  # a rate stream that stopped: the pod stops too
        else:
            zoom = state.zoom_x if state is not None and state.zoom_x else 1.0
            roll, pitch, yaw = ((v or 0.0) * zoom for v in sp.values)
            self.client.set_rates(roll_dps=roll, pitch_dps=pitch, yaw_dps=yaw)

    def _change_mode(self, order: int) -> None:
        self._mode_pending = order
        self.stats.mode_changes += 1
        future = self.client.submit(_MODE_COMMANDS[order](), self.config.command_timeout)

        def done(f: Any) -> None:
            self._mode_pending = None
            with contextlib.suppress(Exception):
                if f.result().ok:
                    self._mode_order = order

        future.add_done_callback(done)

    def _submit_async(self, command: Command) -> None:
        if self.supported(command.order):
            with contextlib.suppress(Exception):
                self.client.submit(command, self.config.command_timeout)
                if command.order in _MODE_COMMANDS or command.order == Order.NEUTRAL:
                    self._mode_order = None

    # ---- commands ------------------------------------------------------------------------

    def on_command(self, cmd: CommandIn) -> None:
        """Plan a command and queue it, or answer it at once."""
        self.stats.commands += 1
        key = cmd.key
        now = time.monotonic()
        with self._recent_lock:
            recent = self._recent.get(key)
        if recent is not None and cmd.confirmation > 0 and now - recent[0] < _RETRANSMIT_S:
            self.stats.duplicates += 1  # a retransmission: never execute twice
            outcome, compid = recent[1], recent[2]
            if outcome is not None:  # answered already: answer again; still running: its answer comes
                self._ack(cmd, compid, outcome)
            return
        try:
            planned = self.plan(cmd)
        except (ValueError, OverflowError) as exc:
            planned = Outcome("MAV_RESULT_DENIED", 0, str(exc))
        compid = self._ack_compid(cmd)
        if isinstance(planned, Outcome) and planned.foreign and cmd.target_component == 0:
            self.stats.mav_ignored += 1  # a broadcast for another component (the autopilot answers it)
            return
        if isinstance(planned, Outcome):
            self._remember(key, now, planned, compid)
            self._ack(cmd, compid, planned)
            return
        self._remember(key, now, None, compid)
        try:
            self._jobs.put_nowait(planned)
        except queue.Full:
            self.stats.queue_full += 1
            outcome = Outcome("MAV_RESULT_TEMPORARILY_REJECTED", 0, "the command queue is full")
            self._remember(key, now, outcome, compid)
            self._ack(cmd, compid, outcome)

    def _remember(self, key: tuple[int, int, int, bytes], now: float, outcome: Outcome | None, compid: int) -> None:
        with self._recent_lock:
            self._recent[key] = (now, outcome, compid)
            self._recent.move_to_end(key)
            while len(self._recent) > _RECENT:
                self._recent.popitem(last=False)

    def _ack_compid(self, cmd: CommandIn) -> int:
        if cmd.target_component in self._own():
            return cmd.target_component
        camera = cmd.command >= 200 and cmd.command != self.mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW
        camera = camera and cmd.command != self.mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE
        return self.config.camera_compid if camera else self.config.gimbal_compid

    def plan(self, cmd: CommandIn) -> Job | Outcome:
        """What a command becomes: a job of GCU commands, or an answer now."""
        mav = self.mav
        p = cmd.params
        c = cmd.command
        compid = self._ack_compid(cmd)
        accepted = Outcome("MAV_RESULT_ACCEPTED")

        def job(name: str, case: str, commands: list[Command], after: Callable[[], None] | None = None) -> Job:
            return Job(cmd, mapping.route(name, case), commands, compid, after)

        if not self.config.manager and c in self._manager_commands:
            return Outcome("MAV_RESULT_UNSUPPORTED", 0, f"command {c}: the autopilot is the gimbal manager (--no-manager)", foreign=True)

        if c == mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW:
            if p[6] not in (0, self.config.gimbal_compid):
                return Outcome("MAV_RESULT_DENIED", 0, f"gimbal device id {p[6]:g} is not this gimbal")
            flags = int(p[4]) if math.isfinite(p[4]) else 0
            name = "MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW"
            if flags & mav.GIMBAL_MANAGER_FLAGS_NEUTRAL:
                return job(name, "neutral flag", [Neutral()], self._forget_mode)
            earth = self._yaw_earth(
                flags,
                mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK,
                mav.GIMBAL_MANAGER_FLAGS_YAW_IN_EARTH_FRAME,
                mav.GIMBAL_MANAGER_FLAGS_YAW_IN_VEHICLE_FRAME,
            )
            sp = self.pitchyaw_setpoint(p[0], p[1], p[2], p[3], earth, radians=False)
            if sp is None:
                return Outcome("MAV_RESULT_DENIED", 0, "no angle and no rate")
            order = sp.order

            def hold() -> None:
                self._mode_order = order
                self._setpoint = sp

            commands: list[Command] = [] if self._mode_order == order else [_MODE_COMMANDS[order]()]
            return job(name, _CASES[(sp.angles, sp.yaw_earth)], commands, hold)
        if c == mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE:
            self._primary = self._control_id(p[0], p[1], cmd.src, self._primary)
            self._secondary = self._control_id(p[2], p[3], cmd.src, self._secondary)
            mapping.route("MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE")
            return accepted
        if c == mav.MAV_CMD_DO_SET_ROI_LOCATION:
            res = mapping.GAZE_RESOLUTION
            if cmd.int_frame:
                lat, lon = p[4] * 1e-7, p[5] * 1e-7  # COMMAND_INT x, y: degE7 (MAVLink)
            else:
                lat, lon = p[4], p[5]
            if not (math.isfinite(lat) and math.isfinite(lon) and math.isfinite(p[6])):
                return Outcome("MAV_RESULT_DENIED", 0, "no location")
            gaze = GazeGuide(lon=round(lon / res["lon"]), lat=round(lat / res["lat"]), alt=round(p[6] / res["alt"]))
            for axis, raw in (("lat", gaze.lat), ("lon", gaze.lon)):
                lo, hi = mapping.GAZE_RAW_RANGE[axis]
                if not lo <= raw <= hi:
                    raise ValueError(f"ROI {axis} {raw * res[axis]:g} deg is not a {'latitude' if axis == 'lat' else 'longitude'}")
            gaze.validate()
            return job("MAV_CMD_DO_SET_ROI_LOCATION", "", [gaze], self._forget_mode)
        if c == mav.MAV_CMD_DO_SET_ROI_NONE:
            return job("MAV_CMD_DO_SET_ROI_NONE", "", [HeadFollow()], self._forget_mode)
        if c == mav.MAV_CMD_IMAGE_START_CAPTURE:
            if p[2] != 1:
                mapping.route("MAV_CMD_IMAGE_START_CAPTURE", "interval or several images")
                return Outcome("MAV_RESULT_UNSUPPORTED", 0, "only single images")
            return job("MAV_CMD_IMAGE_START_CAPTURE", "one image", [Shutter(cameras=self.config.cameras)], self._captured)
        if c in (mav.MAV_CMD_VIDEO_START_CAPTURE, mav.MAV_CMD_VIDEO_STOP_CAPTURE):
            start = c == mav.MAV_CMD_VIDEO_START_CAPTURE
            name = "MAV_CMD_VIDEO_START_CAPTURE" if start else "MAV_CMD_VIDEO_STOP_CAPTURE"
            recording = self._recording()
            if recording is None:
                return Outcome("MAV_RESULT_FAILED", mapping.RESULT_PARAM2["timeout"], "the pod's recording state is unknown")
            if recording == start:
                mapping.route(name, "recording" if start else "not recording")
                return accepted
            case = "not recording" if start else "recording"
            planned = job(name, case, [Record(cameras=self.config.cameras)], lambda: self._recorded(start))

            def still_needed() -> Outcome | None:  # record toggles: look again when it is this job's turn
                return accepted if self._recording() == start else None

            planned.decide = still_needed
            return planned
        if c == mav.MAV_CMD_SET_CAMERA_ZOOM:
            return self._zoom(cmd, job)
        if c == mav.MAV_CMD_SET_CAMERA_FOCUS:
            if p[0] in (mav.FOCUS_TYPE_AUTO, mav.FOCUS_TYPE_AUTO_SINGLE, mav.FOCUS_TYPE_AUTO_CONTINUOUS):
                return job("MAV_CMD_SET_CAMERA_FOCUS", "auto", [Focus()])
            mapping.route("MAV_CMD_SET_CAMERA_FOCUS", "other focus types")
            return Outcome("MAV_RESULT_UNSUPPORTED", 0, "the pod has one-shot focus only")
        if c == mav.MAV_CMD_CAMERA_TRACK_POINT:
            x, y, radius = p[0], p[1], p[2]
            box = (x - radius, y - radius, x + radius, y + radius)
            return job("MAV_CMD_CAMERA_TRACK_POINT", "", [self._track(box)], self._forget_mode)
        if c == mav.MAV_CMD_CAMERA_TRACK_RECTANGLE:
            return job("MAV_CMD_CAMERA_TRACK_RECTANGLE", "", [self._track(p[:4])], self._forget_mode)
        if c == mav.MAV_CMD_CAMERA_STOP_TRACKING:
            return job("MAV_CMD_CAMERA_STOP_TRACKING", "", [Track(TrackAction.EXIT, 0, 0, 0, 0)], self._forget_mode)
        if c == mav.MAV_CMD_SET_CAMERA_MODE:
            mapping.route("MAV_CMD_SET_CAMERA_MODE")
            return accepted
        if c in (
            mav.MAV_CMD_REQUEST_MESSAGE,
            mav.MAV_CMD_REQUEST_CAMERA_INFORMATION,
            mav.MAV_CMD_REQUEST_CAMERA_SETTINGS,
            mav.MAV_CMD_REQUEST_CAMERA_CAPTURE_STATUS,
        ):
            return self._request(cmd)
        return Outcome("MAV_RESULT_UNSUPPORTED", 0, f"command {c} is not carried out by this bridge", foreign=True)

    @staticmethod
    def _control_id(sysid: float, compid: float, src: tuple[int, int], current: tuple[int, int]) -> tuple[int, int]:
        """MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE's sysid/compid pair: -1 unchanged, -2 the sender, -3 released."""
        if sysid == -2 or compid == -2:
            return src
        if sysid == -3 or compid == -3:
            return (0, 0)
        if sysid == -1 or compid == -1 or not (math.isfinite(sysid) and math.isfinite(compid)):
            return current
        if not (0 <= sysid <= 255 and 0 <= compid <= 255):
            raise ValueError(f"control by {sysid:g}/{compid:g}: not a MAVLink system and component")
        return (int(sysid), int(compid))

    def _zoom(self, cmd: CommandIn, job: Callable[..., Job]) -> Job | Outcome:
        mav = self.mav
        kind, value = cmd.params[0], cmd.params[1]
        name = "MAV_CMD_SET_CAMERA_ZOOM"
        kk = self.config.cameras
        if kind == mav.ZOOM_TYPE_CONTINUOUS:
            if value > 0:
                return job(name, "continuous in", [ZoomIn(cameras=kk)])
            if value < 0:
                return job(name, "continuous out", [ZoomOut(cameras=kk)])
            return job(name, "continuous stop", [ZoomStop(cameras=kk)])
        if kind == mav.ZOOM_TYPE_RANGE:
            if not 0.0 <= value <= 100.0:
                raise ValueError(f"zoom range {value} is outside [0, 100] %")
            zz = max(1, round(value / 100.0 * mapping.ZOOM_RATIO_SPAN))
            return job(name, "range", [ZoomTo(cameras=kk, zoom=zz)])
        mapping.route(name, "other zoom types")
        return Outcome("MAV_RESULT_UNSUPPORTED", 0, f"zoom type {kind:g}")

    @staticmethod
    def _track(box: tuple[float, ...]) -> Track:
        if not all(math.isfinite(v) and -0.5 <= v <= 1.5 for v in box):
            raise ValueError(f"track: {box} are not image coordinates in [0, 1]")
        span = mapping.SCREEN_SPAN
        x0, y0, x1, y1 = (max(0, min(span, round(v * span))) for v in box)
        return Track(TrackAction.START, min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))

    def _request(self, cmd: CommandIn) -> Outcome:
        mav = self.mav
        legacy = {
            mav.MAV_CMD_REQUEST_CAMERA_INFORMATION: mav.MAVLINK_MSG_ID_CAMERA_INFORMATION,
            mav.MAV_CMD_REQUEST_CAMERA_SETTINGS: mav.MAVLINK_MSG_ID_CAMERA_SETTINGS,
            mav.MAV_CMD_REQUEST_CAMERA_CAPTURE_STATUS: mav.MAVLINK_MSG_ID_CAMERA_CAPTURE_STATUS,
        }
        msg_id = legacy.get(cmd.command, cmd.params[0])
        builders = self._builders()
        if not math.isfinite(msg_id) or int(msg_id) not in builders:
            mapping.route("MAV_CMD_REQUEST_MESSAGE", "other messages")
            return Outcome("MAV_RESULT_UNSUPPORTED", 0, f"message {msg_id:g} is not sent by this bridge", foreign=True)
        mapping.route("MAV_CMD_REQUEST_MESSAGE", "a message the bridge sends")
        compid, build = builders[int(msg_id)]
        outcome = Outcome("MAV_RESULT_ACCEPTED")
        self._ack(cmd, compid, outcome)
        self._send(compid, build())
        return Outcome("", 0, "sent")  # acknowledged already

    def _builders(self) -> dict[int, tuple[int, Callable[[], Any]]]:
        mav = self.mav
        g, cam = self.config.gimbal_compid, self.config.camera_compid
        out: dict[int, tuple[int, Callable[[], Any]]] = {
            mav.MAVLINK_MSG_ID_GIMBAL_DEVICE_INFORMATION: (g, self.gimbal_device_information),
            mav.MAVLINK_MSG_ID_GIMBAL_DEVICE_ATTITUDE_STATUS: (g, self.gimbal_device_attitude_status),
            mav.MAVLINK_MSG_ID_CAMERA_INFORMATION: (cam, self.camera_information),
            mav.MAVLINK_MSG_ID_CAMERA_SETTINGS: (cam, self.camera_settings),
            mav.MAVLINK_MSG_ID_CAMERA_CAPTURE_STATUS: (cam, self.camera_capture_status),
            mav.MAVLINK_MSG_ID_CAMERA_TRACKING_IMAGE_STATUS: (cam, self.camera_tracking_image_status),
        }
        if self.config.manager:
            out[mav.MAVLINK_MSG_ID_GIMBAL_MANAGER_INFORMATION] = (g, self.gimbal_manager_information)
            out[mav.MAVLINK_MSG_ID_GIMBAL_MANAGER_STATUS] = (g, self.gimbal_manager_status)
        return out

    def _forget_mode(self) -> None:
        """After a command that changes the pod's mode itself: the next setpoint re-enters its mode."""
        self._mode_order = None
        self._setpoint = None
        self.client.release_control()  # valid control values would move the pod out of gaze or track

    def _captured(self) -> None:
        self.images += 1
        self._send(self.config.camera_compid, self.camera_image_captured(self.images - 1))

    def _recorded(self, start: bool) -> None:
        self._recording_since = time.monotonic() if start else None
        self._send(self.config.camera_compid, self.camera_capture_status())

    # ---- the worker ----------------------------------------------------------------------

    def _worker(self) -> None:
        while not self._stop.is_set():
            job = self._jobs.get()
            if job is None:
                return
            try:
                outcome = self.run(job)
            except Exception as exc:
                self.last_error = exc
                outcome = Outcome("MAV_RESULT_FAILED", mapping.RESULT_PARAM2["fail"], repr(exc))
            self._remember(job.cmd.key, time.monotonic(), outcome, job.ack_compid)
            self._ack(job.cmd, job.ack_compid, outcome)

    def run(self, job: Job) -> Outcome:
        """Send a job's GCU commands in order; the outcome tells the truth of each answer."""
        if job.decide is not None:
            decided = job.decide()
            if decided is not None:
                return decided
        for command in job.commands:
            if not self.supported(command.order):
                code = self.pod_code
                model = model_name(code) if code is not None else None
                return Outcome("MAV_RESULT_UNSUPPORTED", 0, f"{model or code} does not support {command.NAME}")
        for command in job.commands:
            try:
                result = self.client.send(command, self.config.command_timeout)
            except CommandTimeout as exc:
                return Outcome("MAV_RESULT_FAILED", mapping.RESULT_PARAM2["timeout"], str(exc))
            if result.state_name == "failed_cameras" or (result.failed_cameras and not result.ok):
                return Outcome(
                    "MAV_RESULT_FAILED",
                    mapping.RESULT_PARAM2["failed_cameras"],
                    f"{command.NAME}: cameras 0x{result.failed_cameras:02X} failed",
                )
            if not result.ok:
                return Outcome("MAV_RESULT_FAILED", mapping.RESULT_PARAM2["fail"], f"{command.NAME}: {result.state_name}")
        if job.after is not None:
            job.after()
        return Outcome("MAV_RESULT_ACCEPTED")

    def _ack(self, cmd: CommandIn, compid: int, outcome: Outcome) -> None:
        if not outcome.result:
            return
        with self._count_lock:  # two threads answer (rx and worker)
            self.stats.acks[outcome.result] = self.stats.acks.get(outcome.result, 0) + 1
        result = getattr(self.mav, outcome.result)
        ack = self.mav.MAVLink_command_ack_message(cmd.command, result, 0, outcome.param2, cmd.src[0], cmd.src[1])
        self._send(compid, ack)
        self._event("ack", command=cmd.command, result=outcome.result, why=outcome.why)

    # ---- MAVLink out ---------------------------------------------------------------------

    def _send(self, compid: int, msg: Any) -> None:
        try:
            self.link.send(compid, msg)
            self.stats.mav_sent += 1
        except Exception as exc:  # OSError, or pymavlink's own errors on a closed link
            self.stats.mav_send_errors += 1
            self.last_error = exc
            self._event("send_error", message=str(msg.get_type()), error=repr(exc))

    def _boot_ms(self) -> int:
        return int((time.monotonic() - self._started) * 1000) & 0xFFFFFFFF

    def heartbeat(self, camera: bool) -> Any:
        mav = self.mav
        kind = mav.MAV_TYPE_CAMERA if camera else mav.MAV_TYPE_GIMBAL
        status = mav.MAV_STATE_ACTIVE if self.state() is not None else mav.MAV_STATE_CRITICAL
        return mav.MAVLink_heartbeat_message(kind, mav.MAV_AUTOPILOT_INVALID, 0, 0, status, 3)

    def _limits(self) -> tuple[float, float, float, float, float, float]:
        """roll, pitch, yaw limits (rad) from the spec's documented ranges of the GCU angles."""
        ranges = {name: (ranges[0], scale) for name, _k, _t, scale, _u, ranges in GcuMain.FIELDS if ranges}
        out: list[float] = []
        for name in ("abs_roll", "abs_pitch", "rel_angle_z"):
            (lo, hi), scale = ranges[name]
            out += [math.radians(lo * (scale or 1.0)), math.radians(hi * (scale or 1.0))]
        return (out[0], out[1], out[2], out[3], out[4], out[5])

    def _cap_flags(self, prefix: str) -> int:
        mav = self.mav
        names = ["HAS_ROLL_AXIS", "HAS_PITCH_AXIS", "HAS_YAW_AXIS", "HAS_ROLL_LOCK", "HAS_PITCH_LOCK", "SUPPORTS_INFINITE_YAW"]
        if self.supported(Order.NEUTRAL):
            names.append("HAS_NEUTRAL")
        if self.supported(Order.HEAD_FOLLOW) or self.supported(Order.ANGLE_CONTROL):
            names.append("HAS_YAW_FOLLOW")
        if self.supported(Order.HEAD_LOCK) or self.supported(Order.EULER_CONTROL):
            names += ["HAS_YAW_LOCK", "SUPPORTS_YAW_IN_EARTH_FRAME"]
        if prefix == "GIMBAL_MANAGER_CAP_FLAGS_" and self.supported(Order.GAZE_GUIDE):
            names.append("CAN_POINT_LOCATION_GLOBAL")
        flags = 0
        for name in names:
            flags |= int(getattr(mav, prefix + name))
        return flags

    def _versions(self) -> tuple[int, int, str]:
        state = self.client.state
        code = self.pod_code
        model = (model_name(code) if code is not None else None) or "XF pod"
        if state is None or state.sub is None or state.sub.header == 0:
            return 0, 0, model
        return _version(state.sub.fw_version_value), _version(state.sub.hw_version_value), model

    def gimbal_device_information(self) -> Any:
        fw, hw, model = self._versions()
        lim = self._limits()
        return self.mav.MAVLink_gimbal_device_information_message(
            self._boot_ms(), b"XF", model.encode()[:32], b"", fw, hw, 0,
            self._cap_flags("GIMBAL_DEVICE_CAP_FLAGS_") & 0xFFFF, 0,
            lim[0], lim[1], lim[2], lim[3], lim[4], lim[5], 0,
        )  # fmt: skip

    def gimbal_manager_information(self) -> Any:
        lim = self._limits()
        return self.mav.MAVLink_gimbal_manager_information_message(
            self._boot_ms(), self._cap_flags("GIMBAL_MANAGER_CAP_FLAGS_"), self.config.gimbal_compid, *lim
        )

    def gimbal_manager_status(self) -> Any:
        mav = self.mav
        flags = mav.GIMBAL_MANAGER_FLAGS_ROLL_LOCK | mav.GIMBAL_MANAGER_FLAGS_PITCH_LOCK
        sp = self._setpoint
        if sp is not None and sp.yaw_earth:
            flags |= mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK | mav.GIMBAL_MANAGER_FLAGS_YAW_IN_EARTH_FRAME
        else:
            flags |= mav.GIMBAL_MANAGER_FLAGS_YAW_IN_VEHICLE_FRAME
        return mav.MAVLink_gimbal_manager_status_message(
            self._boot_ms(), flags, self.config.gimbal_compid, *self._primary, *self._secondary
        )

    def failure_flags(self, state: GcuState | None) -> int:
        mav = self.mav
        if state is None:
            return int(mav.GIMBAL_DEVICE_ERROR_FLAGS_COMMS_ERROR)
        flags = 0
        if state.sub is not None and state.sub.header != 0:
            for bit, flag in mapping.FAILURE_FLAGS:
                if getattr(state.sub.error_code, bit):
                    flags |= int(getattr(mav, flag))
        return flags

    def gimbal_device_attitude_status(self) -> Any:
        mav = self.mav
        state = self.state()
        last = self.client.state
        nan = float("nan")
        if last is None:
            q: tuple[float, float, float, float] = (nan, nan, nan, nan)
            rates = (nan, nan, nan)
            delta_yaw = nan
        else:
            main = last.main
            q = euler_to_quaternion(math.radians(main.abs_roll_deg), math.radians(main.abs_pitch_deg), math.radians(main.abs_yaw_deg))
            rates = camera_rates_to_frd(main.ang_vel_x_dps, main.ang_vel_y_dps, main.ang_vel_z_dps)
            delta_yaw = math.radians(main.rel_angle_z_deg)
        flags = mav.GIMBAL_DEVICE_FLAGS_ROLL_LOCK | mav.GIMBAL_DEVICE_FLAGS_PITCH_LOCK | mav.GIMBAL_DEVICE_FLAGS_YAW_IN_EARTH_FRAME
        if last is not None and last.main.mode in (Order.HEAD_LOCK, Order.EULER_CONTROL):
            flags |= mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK
        return mav.MAVLink_gimbal_device_attitude_status_message(
            0, 0, self._boot_ms(), flags, q, *rates, self.failure_flags(state), delta_yaw, nan, 0
        )  # gimbal_device_id 0: the device is a MAVLink component of its own (the manager names its compid)

    def camera_information(self) -> Any:
        mav = self.mav
        fw, _hw, model = self._versions()
        caps = mav.CAMERA_CAP_FLAGS_CAPTURE_IMAGE | mav.CAMERA_CAP_FLAGS_CAPTURE_VIDEO
        caps |= mav.CAMERA_CAP_FLAGS_CAN_CAPTURE_IMAGE_IN_VIDEO_MODE | mav.CAMERA_CAP_FLAGS_CAN_CAPTURE_VIDEO_IN_IMAGE_MODE
        if self.supported(Order.ZOOM_TO) or self.supported(Order.ZOOM_IN):
            caps |= mav.CAMERA_CAP_FLAGS_HAS_BASIC_ZOOM
        if self.supported(Order.FOCUS):
            caps |= mav.CAMERA_CAP_FLAGS_HAS_BASIC_FOCUS
        if self.supported(Order.TRACK):
            caps |= mav.CAMERA_CAP_FLAGS_HAS_TRACKING_POINT | mav.CAMERA_CAP_FLAGS_HAS_TRACKING_RECTANGLE
        nan = float("nan")
        return mav.MAVLink_camera_information_message(
            self._boot_ms(),
            _u8_array("XF", 32),
            _u8_array(model, 32),
            fw,
            nan,
            nan,
            nan,
            0,
            0,
            0,
            caps,
            0,
            b"",
            self.config.gimbal_compid,
            0,
        )

    def zoom_level(self) -> float:
        """Camera 1's zoom as a percentage of its range (NaN before the pod told it)."""
        state = self.client.state
        if state is None or state.zoom_x is None:
            return float("nan")
        zoom_max = self.config.zoom_max
        if zoom_max is None or zoom_max <= 1.0:
            return float("nan")
        return max(0.0, min(100.0, (state.zoom_x - 1.0) / (zoom_max - 1.0) * 100.0))

    def camera_settings(self) -> Any:
        mav = self.mav
        return mav.MAVLink_camera_settings_message(self._boot_ms(), mav.CAMERA_MODE_IMAGE, self.zoom_level(), float("nan"), 0)

    def camera_capture_status(self) -> Any:
        recording = self._recording()
        since = self._recording_since
        rec_ms = int((time.monotonic() - since) * 1000) if recording and since is not None else 0
        return self.mav.MAVLink_camera_capture_status_message(
            self._boot_ms(), 0, 1 if recording else 0, 0.0, rec_ms, float("nan"), self.images, 0
        )

    def camera_image_captured(self, index: int) -> Any:
        mav = self.mav
        pos = self.carrier.position if self.carrier.position_valid(time.monotonic()) else None
        lat, lon, alt, rel = pos if pos is not None else (0.0, 0.0, 0.0, 0.0)
        state = self.client.state
        if state is not None:
            m = state.main
            q = euler_to_quaternion(math.radians(m.abs_roll_deg), math.radians(m.abs_pitch_deg), math.radians(m.abs_yaw_deg))
        else:
            q = (float("nan"),) * 4
        utc = self.carrier.gps_time_s(time.monotonic()) or time.time()
        gpi = mav.MAVLink_global_position_int_message  # the scales of its fields, from the definition
        return mav.MAVLink_camera_image_captured_message(
            self._boot_ms(), int(utc * 1e6), 0,
            from_si(gpi, "lat", lat), from_si(gpi, "lon", lon), from_si(gpi, "alt", alt), from_si(gpi, "relative_alt", rel),
            q, index, 1, b"",
        )  # fmt: skip

    def camera_tracking_image_status(self) -> Any:
        mav = self.mav
        state = self.state()
        tracking = state is not None and state.main.pod_status.tracking_success
        status = mav.CAMERA_TRACKING_STATUS_FLAGS_ACTIVE if tracking else mav.CAMERA_TRACKING_STATUS_FLAGS_IDLE
        nan = float("nan")
        return mav.MAVLink_camera_tracking_image_status_message(status, 0, 0, nan, nan, nan, nan, nan, nan, nan, 0)

    # ---- the tick ------------------------------------------------------------------------

    def _tick_loop(self) -> None:
        period = 1.0 / self.config.tick_hz
        att_period = 1.0 / self.config.attitude_hz
        due = {"heartbeat": 0.0, "attitude": 0.0, "manager": 0.0, "capture": 0.0, "status": 0.0}
        while not self._stop.is_set():
            now = time.monotonic()
            try:
                self.carrier.apply(self.client, now)
                self._apply_setpoint(now)
                c = self.config
                if now >= due["heartbeat"]:
                    due["heartbeat"] = now + 1.0
                    self._send(c.gimbal_compid, self.heartbeat(camera=False))
                    self._send(c.camera_compid, self.heartbeat(camera=True))
                    if not self._sent_info and self.pod_code is not None:
                        self._sent_info = True  # the model is known now: its limits and flags
                        self._announce()
                if now >= due["attitude"]:
                    due["attitude"] = now + att_period
                    self._send(c.gimbal_compid, self.gimbal_device_attitude_status())
                if c.manager and now >= due["manager"]:
                    due["manager"] = now + 0.2
                    self._send(c.gimbal_compid, self.gimbal_manager_status())
                if now >= due["capture"]:
                    due["capture"] = now + 1.0
                    self._send(c.camera_compid, self.camera_capture_status())
                if c.status_s > 0 and now >= due["status"]:
                    due["status"] = now + c.status_s
                    self.print_status()
            except Exception as exc:
                self.last_error = exc
            self._stop.wait(period)

    # ---- visibility ----------------------------------------------------------------------

    def status(self) -> dict[str, Any]:
        """The counters and state, as one dictionary (the --json status line)."""
        state = self.client.state
        s = dataclasses.asdict(self.stats)
        s["gcu"] = dataclasses.asdict(self.client.stats)
        s["gcu"]["connected"] = self.client.connected
        s["gcu"]["answer_age_s"] = round(state.age(), 3) if state is not None else None
        s["pod"] = model_name(self.pod_code) if self.pod_code is not None else None
        s["mode"] = state.mode.name if state is not None else None
        s["carrier"] = {
            **dataclasses.asdict(self.carrier.stats),
            "ins_valid": self.carrier.ins_valid(time.monotonic()),
            "position_valid": self.carrier.position_valid(time.monotonic()),
        }
        s["queue"] = self._jobs.qsize()
        s["images"] = self.images
        return s

    def status_line(self) -> str:
        s = self.status()
        g = s["gcu"]
        age = "silent" if g["answer_age_s"] is None or g["answer_age_s"] > 1.0 else f"{g['answer_age_s']:.2f}s"
        acks = ",".join(f"{k.removeprefix('MAV_RESULT_').lower()}={v}" for k, v in sorted(s["acks"].items())) or "-"
        ins = "ok" if s["carrier"]["ins_valid"] else "stale"
        return (
            f"pod {s['pod'] or '?'} {s['mode'] or '-'} answer {age} | gcu tx {g['sent']} rx {g['received']} crc {g['crc_errors']}"
            f" reconnects {g['reconnects']} | mavlink rx {s['mav_received']} bad {s['mav_bad']} ignored {s['mav_ignored']}"
            f" tx {s['mav_sent']} | commands {s['commands']} dup {s['duplicates']} full {s['queue_full']} acks {acks}"
            f" | ins {ins} setpoints {s['setpoints']}"
        )

    def print_status(self) -> None:
        if self.config.json_log:
            self._event("status", **self.status())
        else:
            print(self.status_line(), file=self.out, flush=True)

    def _event(self, event: str, **fields: Any) -> None:
        if self.config.json_log:
            record = {"t": round(time.time(), 3), "event": event, **fields}
            print(json.dumps(record, default=str), file=self.out, flush=True)


def _u8_array(text: str, size: int) -> list[int]:
    """A uint8_t[size] field (CAMERA_INFORMATION's names are bytes, not char arrays)."""
    data = text.encode()[:size]
    return list(data) + [0] * (size - len(data))


def _version(value: float) -> int:
    """A version like 3.1 as MAVLink's (major in byte 0, minor in byte 1)."""
    major, _, minor = f"{value:g}".partition(".")
    return (int(major) & 0xFF) | (int(minor or 0) & 0xFF) << 8
