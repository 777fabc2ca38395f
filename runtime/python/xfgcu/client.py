# SPDX-License-Identifier: MIT OR Apache-2.0
"""A host client for a GCU (a real pod or `python -m xfgcu.sim`): the send loop and state.

Hand-written runtime (runtime/python/xfgcu/client.py, copied into the package with a banner);
every byte on the wire goes through the generated codec.

    from xfgcu import HeadLock, ZoomTo
    from xfgcu.client import Client

    with Client.udp("127.0.0.1") as gcu:                  # or Client.tcp(...), Client.serial(...)
        gcu.set_carrier(roll_deg=0.5, pitch_deg=-1.0, yaw_deg=90.0)
        print(gcu.send(HeadLock()).state_name)            # 'success' (blocks, raises on timeout)
        gcu.set_rates(pitch_dps=-10.0)                    # control values, sent in every packet
        print(gcu.send(ZoomTo(cameras=0x01, zoom=5000)))  # CommandResult(zoom_to: success)
        print(gcu.wait_state().mode.name, gcu.state.zoom_x)

The client sends one host packet per period (default 30 Hz, the document's lower
bound), with the carrier attitude, velocity and GNSS data the caller last gave, the
control values, the sub frame request and a command (or the null command).

The execute-once rule is handled here: the GCU executes a command only once while
consecutive packets carry the same order. The client repeats a command in every
packet until an answer of that order arrives (a lost packet or answer only costs a
period, and the rule keeps the repeats from executing it twice), then sends null
commands; before it sends the same order again it waits for an answer to a null
command, so the GCU has seen the separator. Sending the same order twice therefore
executes it twice. The protocol has no sequence numbers: an answer that arrives
later than a newer one (reordered by the network) can be taken for the newer one's.

Each command's result is a `CommandResult` (its execution state), from `send()`
(blocking), `submit()` (a concurrent.futures.Future) or `await send_async()`. A GCU
that stops answering raises `GcuTimeout` (`CommandTimeout` for a command), whose
message says what was received instead (packets with a bad CRC, host-direction
packets, stray bytes) and, when the link is down, why (the last error of the link).
A TCP or serial link that drops, or cannot be opened, is reopened in the background
(`stats.reconnects`), with an exponential backoff from `reconnect_s` up to
`reconnect_max_s` while the attempts end without an answer.

Over UDP each datagram is parsed on its own: it holds whole packets, never part of
one, so two halves of a packet in two datagrams are not joined. Only datagrams from
the GCU's address are taken, unless `accept_any=True`.

The carrier's inputs are given in engineering units and turned into raw values by
the codec's unit setters, then brought into each field's documented range (angles
wrapped around the circle, everything else clamped), so the scales and ranges are
the spec's, never typed here.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import math
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from . import (
    STATES,
    Command,
    DecodeError,
    Feedback,
    GcuError,
    GcuMain,
    GcuPacket,
    GcuSub,
    HostMain,
    HostMainStatus,
    HostPacket,
    HostSub,
    Null,
    Order,
    PodMode,
    StreamParser,
    SubRequest,
    decode,
    encode,
    gpst2time,
    time2gps,
)
from ._fields import field_fit, per_unit
from .facts import CONTROL_VALUES, RATE_HZ_MIN, SUB_FRAME_HEADER
from .transport import (
    DEFAULT_BAUDRATE,
    TCP_GCU_PORT,
    UDP_GCU_PORT,
    UDP_HOST_PORT,
    Link,
    LinkClosed,
    LinkSetupError,
    SerialLink,
    TcpLink,
    UdpLink,
)

DEFAULT_RATE_HZ = float(RATE_HZ_MIN)
"""The document's lowest recommended rate of host packets."""
_IDLE_S = 0.05  # a partial packet held this long is given up (the link went idle)
_RECV_S = 0.05


class GcuTimeout(TimeoutError):
    """The GCU did not answer in time."""


class CommandTimeout(GcuTimeout):
    """No answer carrying the command's order arrived in time."""

    def __init__(self, message: str, command: Command) -> None:
        super().__init__(message)
        self.command = command


@dataclass(frozen=True)
class CommandResult:
    """The GCU's answer to one command: its order and execution state."""

    command: Command
    feedback: Feedback
    latency_s: float

    @property
    def state(self) -> int | None:
        """The execution state byte (None if the GCU sent none)."""
        return self.feedback.state

    @property
    def state_name(self) -> str | None:
        """'success', 'fail', 'operating', 'failed_cameras' or None."""
        return self.feedback.state_name

    @property
    def ok(self) -> bool:
        return self.feedback.state_name == "success"

    @property
    def failed_cameras(self) -> int:
        """The NN mask of the cameras that failed (0 unless the state is one)."""
        return int(self.feedback.failed_cameras)

    def __str__(self) -> str:
        state = self.state_name or ("no state" if self.state is None else f"0x{self.state:02X}")
        return f"CommandResult({self.command.NAME}: {state})"


@dataclass(frozen=True)
class GcuState:
    """One answer of the GCU, with the newest sub frame seen (which may be older)."""

    packet: GcuPacket
    sub: GcuSub | None
    received_at: float
    """time.monotonic() when it arrived."""
    seq: int
    """1 for the first answer, counting up."""

    @property
    def main(self) -> GcuMain:
        return self.packet.main

    @property
    def mode(self) -> PodMode:
        return self.packet.main.mode

    @property
    def feedback(self) -> Feedback:
        return self.packet.feedback

    @property
    def roll_deg(self) -> float:
        """Absolute roll of the camera."""
        return self.main.abs_roll_deg

    @property
    def pitch_deg(self) -> float:
        """Absolute pitch of the camera."""
        return self.main.abs_pitch_deg

    @property
    def yaw_deg(self) -> float:
        """Absolute yaw of the camera, [0, 360)."""
        return self.main.abs_yaw_deg

    @property
    def zoom_x(self) -> float | None:
        """Camera 1's zoom rate (None before a sub frame was received)."""
        return self.sub.zoom_cam1_x if self.sub is not None else None

    def age(self) -> float:
        return time.monotonic() - self.received_at


@dataclass
class ClientStats:
    sent: int = 0
    received: int = 0
    send_errors: int = 0
    crc_errors: int = 0
    incomplete: int = 0
    """Packets cut off: by the end of a datagram, or by a stream link going idle."""
    rejected: int = 0
    """CRC-valid GCU packets the codec rejected."""
    host_packets: int = 0
    """CRC-valid packets in the host direction (an echo of the host's own, or another host's)."""
    stray_bytes: int = 0
    """Bytes that were not part of a valid packet (those of bad-CRC packets included)."""
    foreign_datagrams: int = 0
    """UDP datagrams from another address than the GCU's, dropped."""
    reconnects: int = 0
    link_failures: int = 0
    """Failed attempts to open the link, and connections lost before any answer."""
    commands: int = 0
    command_timeouts: int = 0


@dataclass
class _Noise:
    """What arrived since the last valid answer, other than valid answers."""

    crc_errors: int = 0
    incomplete: int = 0
    host_packets: int = 0
    rejected: int = 0
    last_rejection: str = ""
    stray_bytes: int = 0
    foreign: int = 0
    send_errors: int = 0
    last_send_error: str = ""

    def describe(self) -> str:
        """'3 packets with a bad CRC, 1 host-direction packet, ...', or '' if nothing came."""
        parts = []
        if self.crc_errors:
            parts.append(f"{_count(self.crc_errors, 'packet')} with a bad CRC")
        if self.incomplete:
            cut = "cut off by the end of a datagram or an idle link"
            parts.append(f"{_count(self.incomplete, 'incomplete packet')} ({cut})")
        if self.host_packets:
            echo = "an echo of the host's own packets, or another host's"
            parts.append(f"{_count(self.host_packets, 'host-direction packet')} ({echo})")
        if self.rejected:
            rejected = f"{_count(self.rejected, 'GCU packet')} the codec rejected"
            parts.append(f"{rejected} (last: {self.last_rejection})")
        if self.stray_bytes:
            parts.append(f"{_count(self.stray_bytes, 'byte')} outside valid packets in all")
        if self.foreign:
            dropped = "dropped; accept_any=True takes them"
            parts.append(f"{_count(self.foreign, 'datagram')} from other addresses ({dropped})")
        return ", ".join(parts)


@dataclass
class _Pending:
    command: Command
    future: concurrent.futures.Future[CommandResult]
    deadline: float
    timeout: float
    submitted: float
    first_sent: float | None = None


@dataclass
class _Inputs:
    main: HostMain = field(default_factory=HostMain)
    sub: HostSub | None = None


class Client:
    """A host: sends at `rate_hz`, keeps the newest GCU state, runs commands one at a time.

    `timeout` is the default for commands and waits. Callbacks added with `on_state` run
    in the client's receive thread for every answer. A link that cannot be opened, or
    that is lost before any answer, is tried again after `reconnect_s`, then twice as
    long each time, up to `reconnect_max_s`; an answer resets the wait to `reconnect_s`.
    """

    def __init__(
        self,
        link: Link,
        *,
        rate_hz: float = DEFAULT_RATE_HZ,
        sub_request: int = SubRequest.SUB_FRAME_1,
        timeout: float = 1.0,
        reconnect_s: float = 0.2,
        reconnect_max_s: float = 5.0,
    ) -> None:
        _check_positive("rate_hz", rate_hz)
        _check_positive("timeout", timeout)
        _check_positive("reconnect_s", reconnect_s)
        _check_positive("reconnect_max_s", reconnect_max_s)
        if reconnect_max_s < reconnect_s:
            raise ValueError(
                f"reconnect_max_s {reconnect_max_s!r} is below reconnect_s {reconnect_s!r}"
            )
        SubRequest(sub_request)  # ValueError for what is not a byte
        self.link = link
        self.rate_hz = rate_hz
        self.sub_request = sub_request
        self.timeout = timeout
        self.reconnect_s = reconnect_s
        self.reconnect_max_s = reconnect_max_s
        self.stats = ClientStats()
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._inputs = _Inputs()
        self._inputs.main.status = HostMainStatus(ins_valid=False, control_valid=False)
        self._queue: deque[_Pending] = deque()
        self._current: _Pending | None = None
        self._last_order = Order.NULL
        self._separated = True
        self._state: GcuState | None = None
        self._sub: GcuSub | None = None
        self._seq = 0
        self._listeners: list[Callable[[GcuState], None]] = []
        self._stop = threading.Event()
        self._connected = threading.Event()
        self._ever_connected = False
        self._threads: list[threading.Thread] = []
        self._parser = StreamParser()
        self._pending_since: float | None = None
        self._null_sent_at: float | None = None
        self._noise = _Noise()
        self._failures = 0  # attempts in a row that ended without an answer
        self._answered = False  # an answer arrived on the link since it was opened
        self._foreign_seen = 0
        self.link_error: Exception | None = None
        """Why the link was last found down: the open that failed, or how it was lost."""
        self.last_error: Exception | None = None
        """The last unexpected error of the client's threads (None: none)."""

    # ---- construction ------------------------------------------------------------------

    @classmethod
    def udp(
        cls,
        host: str = "127.0.0.1",
        port: int = UDP_GCU_PORT,
        *,
        local_port: int = UDP_HOST_PORT,
        accept_any: bool = False,
        **kw: Any,
    ) -> Client:
        """A client for the GCU at `host`, UDP port `port` (`UDP_GCU_PORT`); `local_port`
        is the host's own port (`UDP_HOST_PORT`, where a GCU sends its answers; 0 for any
        free one); `accept_any` takes answers from any address, not only the GCU's. Other
        keywords go to Client()."""
        return cls(UdpLink(host, port, local_port=local_port, accept_any=accept_any), **kw)

    @classmethod
    def tcp(cls, host: str = "127.0.0.1", port: int = TCP_GCU_PORT, **kw: Any) -> Client:
        """A client for the GCU's TCP server at `host`, port `port` (`TCP_GCU_PORT`)."""
        return cls(TcpLink(host, port), **kw)

    @classmethod
    def serial(cls, device: str, baudrate: int = DEFAULT_BAUDRATE, **kw: Any) -> Client:
        """A client on a UART (or the virtual GCU's pty), through pyserial."""
        return cls(SerialLink(device, baudrate), **kw)

    # ---- life cycle --------------------------------------------------------------------

    def start(self) -> Client:
        """Open the link and start sending. A TCP/serial link that cannot be opened yet
        is retried in the background (`link_error` says why it is down); a UDP socket
        that cannot be bound or a host that does not resolve raises OSError, and so does
        a link that can never open (LinkSetupError: pyserial is missing)."""
        if self._threads:
            return self
        try:
            self.link.open()
        except LinkSetupError:
            raise
        except OSError as exc:
            if not self.link.reconnectable:
                raise
            self._failed(exc)
        else:
            self._connected.set()
            self._ever_connected = True
        for target, name in ((self._send_loop, "send"), (self._recv_loop, "recv")):
            thread = threading.Thread(target=target, name=f"xfgcu-client-{name}", daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def close(self) -> None:
        """Stop sending, close the link; pending commands fail with CommandTimeout."""
        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=2)
        self.link.close()
        with self._lock:
            pending = list(self._queue) + ([self._current] if self._current else [])
            self._queue.clear()
            self._current = None
        for p in pending:
            if not p.future.done():
                p.future.set_exception(CommandTimeout("the client was closed", p.command))

    def __enter__(self) -> Client:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def connected(self) -> bool:
        """The link is open (always true for UDP once started)."""
        return self._connected.is_set()

    # ---- host inputs -------------------------------------------------------------------

    def set_carrier(
        self,
        *,
        roll_deg: float = 0.0,
        pitch_deg: float = 0.0,
        yaw_deg: float = 0.0,
        accel_mps2: tuple[float, float, float] = (0.0, 0.0, 0.0),
        vel_mps: tuple[float, float, float] = (0.0, 0.0, 0.0),
        ins_valid: bool = True,
    ) -> None:
        """The carrier's attitude (Euler angles, deg), acceleration and velocity (north,
        east, up), sent in every packet (host bytes 12-29, status bit B0). Roll and yaw
        wrap around the circle; pitch, accelerations and velocities are clamped to their
        fields' ranges. ValueError for a value that is not a finite number."""
        a_north, a_east, a_up = accel_mps2
        v_north, v_east, v_up = vel_mps
        _check_finite(
            ("roll_deg", roll_deg),
            ("pitch_deg", pitch_deg),
            ("yaw_deg", yaw_deg),
            *(("accel_mps2", value) for value in accel_mps2),
            *(("vel_mps", value) for value in vel_mps),
        )
        m = HostMain()
        m.carrier_roll_deg = roll_deg
        m.carrier_pitch_deg = pitch_deg
        m.carrier_yaw_deg = yaw_deg
        m.carrier_accel_north_mps2 = a_north
        m.carrier_accel_east_mps2 = a_east
        m.carrier_accel_up_mps2 = a_up
        m.carrier_vel_north_mps = v_north
        m.carrier_vel_east_mps = v_east
        m.carrier_vel_up_mps = v_up
        for name in _CARRIER:
            _fit(m, name, wrap=True)
        with self._lock:
            main = self._inputs.main
            for name in _CARRIER:
                setattr(main, name, getattr(m, name))
            main.status = main.status.replace(ins_valid=ins_valid)

    def set_gnss(
        self,
        *,
        lat_deg: float,
        lon_deg: float,
        alt_m: float,
        satellites: int = 12,
        relative_height_m: float = 0.0,
        gps_time_s: float | None = None,
    ) -> None:
        """The carrier's GNSS fix, sent in the host sub frame (bytes 37-68).

        `gps_time_s`: seconds since 1970 on the GPS time scale (default: the system clock,
        which runs on UTC, 18 s behind GPS time; the document does no leap seconds).
        Every value is clamped to its field's range; ValueError for one that is not a
        finite number."""
        t = time.time() if gps_time_s is None else gps_time_s
        _check_finite(
            ("lat_deg", lat_deg),
            ("lon_deg", lon_deg),
            ("alt_m", alt_m),
            ("relative_height_m", relative_height_m),
            ("gps_time_s", t),
        )
        week, _ = time2gps(int(t))
        # the document's one sub frame header (also the GCU sub frame's request code)
        sub = HostSub(header=SUB_FRAME_HEADER, satellites=int(satellites), gnss_week=week)
        sub.carrier_lat_deg = lat_deg
        sub.carrier_lon_deg = lon_deg
        sub.carrier_alt_m = alt_m
        sub.relative_height_m = relative_height_m
        # the time of week, truncated to the field's resolution (rounding could reach the next week)
        sub.gnss_time_ms = int((t - gpst2time(week, 0)) * _raw_per_unit(HostSub, "gnss_time_ms"))
        for name in _GNSS:
            _fit(sub, name)
        with self._lock:
            self._inputs.sub = sub

    def clear_gnss(self) -> None:
        """Send no host sub frame (bytes 37-68 all zero)."""
        with self._lock:
            self._inputs.sub = None

    def set_control(
        self,
        roll: int = 0,
        pitch: int = 0,
        yaw: int = 0,
        *,
        valid: bool = True,
    ) -> None:
        """Raw roll/pitch/yaw control values (host bytes 5-10) and the control-valid bit,
        each clamped to its field. Their meaning depends on the mode (xfgcu.pod.CONTROL):
        an angular velocity (divided by the zoom), a Euler angle or a relative angle, in
        the raw units of the spec's `control_values`."""
        _check_finite(("roll", roll), ("pitch", pitch), ("yaw", yaw))
        m = HostMain(roll_control=round(roll), pitch_control=round(pitch), yaw_control=round(yaw))
        for name in _CONTROLS:
            _fit(m, name)
        with self._lock:
            main = self._inputs.main
            main.roll_control, main.pitch_control, main.yaw_control = (
                m.roll_control,
                m.pitch_control,
                m.yaw_control,
            )
            main.status = main.status.replace(control_valid=valid)

    def set_rates(
        self,
        *,
        roll_dps: float = 0.0,
        pitch_dps: float = 0.0,
        yaw_dps: float = 0.0,
    ) -> None:
        """Angular velocity control values, deg/s at 1x zoom (the pod divides by its zoom),
        clamped to the documented range."""
        values = (("roll_dps", roll_dps), ("pitch_dps", pitch_dps), ("yaw_dps", yaw_dps))
        self.set_control(*_control_values("angular_velocity", values))

    def set_angles(
        self,
        *,
        roll_deg: float = 0.0,
        pitch_deg: float = 0.0,
        yaw_deg: float = 0.0,
    ) -> None:
        """Euler or relative angle control values, deg (which one depends on the mode),
        clamped to the documented range."""
        values = (("roll_deg", roll_deg), ("pitch_deg", pitch_deg), ("yaw_deg", yaw_deg))
        self.set_control(*_control_values("euler_angle", values))

    def release_control(self) -> None:
        """Control values invalid (status bit B2 clear)."""
        self.set_control(0, 0, 0, valid=False)

    # ---- commands ----------------------------------------------------------------------

    def submit(
        self,
        command: Command,
        timeout: float | None = None,
    ) -> concurrent.futures.Future[CommandResult]:
        """Queue `command`; the future resolves to its CommandResult or CommandTimeout."""
        if not self._threads or self._stop.is_set():
            raise RuntimeError("the client is not running: call start() (or use `with`)")
        if isinstance(command, Null):
            raise ValueError("the client sends the null command itself, between commands")
        if command.order not in STATES:
            raise ValueError(f"{command!r}: not a command of this protocol (no answer to wait for)")
        command.validate()
        wait = self.timeout if timeout is None else timeout
        now = time.monotonic()
        future: concurrent.futures.Future[CommandResult] = concurrent.futures.Future()
        with self._lock:
            self._queue.append(_Pending(command, future, now + wait, wait, now))
            self.stats.commands += 1
        return future

    def send(self, command: Command, timeout: float | None = None) -> CommandResult:
        """Send `command` and wait for its execution state; raise CommandTimeout."""
        wait = self.timeout if timeout is None else timeout
        future = self.submit(command, wait)
        try:
            return future.result(wait + 2.0)  # the send loop resolves it by `wait`
        except concurrent.futures.TimeoutError as exc:
            if isinstance(exc, CommandTimeout):
                raise
            stalled = f"{self.link.name}: the client's send loop stalled"
            raise CommandTimeout(stalled, command) from exc

    async def send_async(self, command: Command, timeout: float | None = None) -> CommandResult:
        """`send` for asyncio."""
        return await asyncio.wrap_future(self.submit(command, timeout))

    # ---- state -------------------------------------------------------------------------

    @property
    def state(self) -> GcuState | None:
        """The newest answer, or None before the first."""
        return self._state

    def latest(self, max_age: float | None = None) -> GcuState:
        """The newest answer; GcuTimeout if there is none or it is older than `max_age`."""
        limit = self.timeout if max_age is None else max_age
        state = self._state
        if state is None or state.age() > limit:
            raise GcuTimeout(self._silence(limit))
        return state

    def wait_state(self, timeout: float | None = None) -> GcuState:
        """Wait for the next answer (newer than the current one)."""
        seq = self._seq
        return self.wait_for(lambda s: s.seq > seq, timeout)

    def wait_for(
        self,
        predicate: Callable[[GcuState], bool],
        timeout: float | None = None,
    ) -> GcuState:
        """Wait until an answer satisfies `predicate`; GcuTimeout with what was seen."""
        limit = self.timeout if timeout is None else timeout
        deadline = time.monotonic() + limit
        with self._changed:
            while True:
                state = self._state
                if state is not None and predicate(state):
                    return state
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                self._changed.wait(left)
        if state is None or state.age() > limit:
            raise GcuTimeout(self._silence(limit))
        why = f"the GCU answers, but no answer met the condition within {limit:.2f} s"
        raise GcuTimeout(f"{self.link.name}: {why}")

    async def wait_for_async(
        self,
        predicate: Callable[[GcuState], bool],
        timeout: float | None = None,
    ) -> GcuState:
        return await asyncio.to_thread(self.wait_for, predicate, timeout)

    def on_state(self, callback: Callable[[GcuState], None]) -> None:
        """Call `callback(state)` for every answer (in the receive thread)."""
        with self._lock:
            self._listeners.append(callback)

    def diagnose(self) -> str:
        """Why there is no (valid) answer, in a few words: the link and its last error,
        or what was received instead since the last answer."""
        with self._lock:
            return self._diagnosis()

    def _diagnosis(self) -> str:
        """diagnose() with the lock held."""
        state = self._state
        if not self._connected.is_set():
            return f"the link is down ({self._trouble()}); reconnecting"
        last = "no answer yet" if state is None else f"the last answer came {state.age():.2f} s ago"
        if self._failures:
            last += f"; {self._trouble()}"
        noise = self._noise
        received = noise.describe()
        if received:
            why = f"no valid answer ({last}), but received {received}"
        else:
            why = f"the GCU is not answering ({last})"
        if noise.send_errors:
            why += f"; {_count(noise.send_errors, 'send')} failed (last: {noise.last_send_error})"
        return why

    def _trouble(self) -> str:
        """The link's last error and how many attempts in a row failed."""
        cause = "not opened yet" if self.link_error is None else str(self.link_error)
        cause = cause.removeprefix(f"{self.link.name}: ")
        if self._failures > 1:
            cause += f"; {self._failures} attempts in a row ended without an answer"
        return f"last error: {cause}"

    def _silence(self, limit: float) -> str:
        with self._lock:
            why = self._diagnosis()
        return f"{self.link.name}: {why}; waited {limit:.2f} s"

    # ---- the send loop -----------------------------------------------------------------

    def _send_loop(self) -> None:
        period = 1.0 / self.rate_hz
        due = time.monotonic()
        while not self._stop.is_set():
            try:
                self._tick()
            except Exception as exc:  # keep sending; the caller can look at last_error
                self.last_error = exc
            due += period
            now = time.monotonic()
            if due < now - period:  # fell behind (a stalled link): do not burst to catch up
                due = now
            self._stop.wait(max(0.0, due - now))

    def _tick(self) -> None:
        now = time.monotonic()
        with self._lock:
            command = self._next_command(now)
            i = self._inputs
            try:
                i.main.sub_request = SubRequest(self.sub_request)
                data = encode(HostPacket(i.main, i.sub, command))
            except (GcuError, ValueError) as exc:  # a bad sub_request: fail loudly, keep running
                failed, self._current = self._current, None
                if failed is not None and not failed.future.done():
                    failed.future.set_exception(exc)
                return
        if not self._connected.is_set():
            return
        with self._lock:  # counted first: the answer can arrive before send() returns
            self.stats.sent += 1
        try:
            self.link.send(data)
        except OSError as exc:
            with self._lock:
                self.stats.sent -= 1
                self.stats.send_errors += 1
                self._noise.send_errors += 1
                self._noise.last_send_error = str(exc)

    def _next_command(self, now: float) -> Command:
        """The command for the next packet (the lock is held)."""
        current = self._current
        if current is not None:
            if now < current.deadline:
                return current.command
            self._current = None
            self._expire(current, now)
        while self._queue and self._queue[0].deadline <= now:
            self._expire(self._queue.popleft(), now)
        if not self._separated and self._null_sent_at is None:
            self._null_sent_at = now  # the first null command after the last command
        if not self._queue:
            return Null()
        head = self._queue[0]
        if head.command.order == self._last_order and not self._separated:
            return Null()  # the same order again: the GCU must see a null command first
        self._queue.popleft()
        head.first_sent = now
        self._current = head
        self._last_order = head.command.order
        self._separated = False
        self._null_sent_at = None
        return head.command

    def _expire(self, pending: _Pending, now: float) -> None:
        self.stats.command_timeouts += 1
        name = f"{pending.command.NAME} (order 0x{pending.command.order:02X})"
        state = self._state
        since = pending.submitted if pending.first_sent is None else pending.first_sent
        if not self._connected.is_set() or state is None or state.received_at < since:
            why = self._diagnosis()
        elif pending.first_sent is None:
            why = "it was not sent: earlier commands, or the wait for a null command's answer"
            why += " before the same order again (the execute-once rule), took the time"
        else:
            why = "the GCU answers, but not with this order"
        within = f"within {pending.timeout:.2f} s"
        message = f"{self.link.name}: no execution state for {name} {within}; {why}"
        if not pending.future.done():
            pending.future.set_exception(CommandTimeout(message, pending.command))

    # ---- the receive loop --------------------------------------------------------------

    def _recv_loop(self) -> None:
        while not self._stop.is_set():
            if not self._connected.is_set() and not self._reopen():
                continue
            try:
                data = self.link.recv(_RECV_S)
            except LinkClosed as exc:
                self._lost(exc)
                continue
            now = time.monotonic()
            for frame in self._frames(data, now):
                try:
                    self._answer(frame, now)
                except Exception as exc:  # a failing on_state callback must not stop the client
                    self.last_error = exc

    def _frames(self, data: bytes, now: float) -> list[bytes]:
        """The CRC-valid packets in `data`; what was not one is counted."""
        if self.link.datagrams:  # a datagram holds whole packets: parse it on its own
            parser = StreamParser()
            frames = parser.feed(data) + parser.finish() if data else []
            self._count_noise(parser.crc_errors, parser.incomplete, parser.skipped_bytes)
            return frames
        parser = self._parser
        crc_errors, incomplete, skipped = parser.crc_errors, parser.incomplete, parser.skipped_bytes
        frames = parser.feed(data) if data else []
        if parser.pending:
            if self._pending_since is None:
                self._pending_since = now
            elif now - self._pending_since > _IDLE_S:
                frames += parser.finish()
        if not parser.pending:
            self._pending_since = None
        self._count_noise(
            parser.crc_errors - crc_errors,
            parser.incomplete - incomplete,
            parser.skipped_bytes - skipped,
        )
        return frames

    def _count_noise(self, crc_errors: int, incomplete: int, stray_bytes: int) -> None:
        foreign = int(getattr(self.link, "foreign", 0))
        foreign, self._foreign_seen = foreign - self._foreign_seen, foreign
        if not (crc_errors or incomplete or stray_bytes or foreign):
            return
        with self._lock:
            self.stats.crc_errors += crc_errors
            self.stats.incomplete += incomplete
            self.stats.stray_bytes += stray_bytes
            self.stats.foreign_datagrams += foreign
            self._noise.crc_errors += crc_errors
            self._noise.incomplete += incomplete
            self._noise.stray_bytes += stray_bytes
            self._noise.foreign += foreign

    def _failed(self, exc: Exception) -> None:
        """An open failed, or a link was lost before any answer."""
        with self._lock:
            self.link_error = exc
            self._failures += 1
            self.stats.link_failures += 1

    def _lost(self, exc: LinkClosed) -> None:
        self._connected.clear()
        self.link.close()
        if self._answered:
            with self._lock:
                self.link_error = exc
                self._failures = 0
        else:
            self._failed(exc)
        self._parser = StreamParser()
        self._pending_since = None

    def backoff_s(self) -> float:
        """How long the client waits before it tries to open the link again: `reconnect_s`
        after a link that answered or a first failure, twice as long for each further
        attempt in a row that ends without an answer, at most `reconnect_max_s`."""
        doublings = min(max(self._failures - 1, 0), 60)
        return min(self.reconnect_max_s, self.reconnect_s * 2.0**doublings)

    def _reopen(self) -> bool:
        if self._stop.wait(self.backoff_s()):
            return False
        try:
            self.link.open()
        except OSError as exc:  # LinkSetupError included: it is shown, and tried more rarely
            self._failed(exc)
            return False
        if self._ever_connected:
            self.stats.reconnects += 1
        self._ever_connected = True
        self._answered = False
        self._connected.set()
        return True

    def _answer(self, frame: bytes, now: float) -> None:
        try:
            packet = decode(frame)
        except DecodeError as exc:
            with self._lock:
                self.stats.rejected += 1
                self._noise.rejected += 1
                self._noise.last_rejection = str(exc)
            return
        if not isinstance(packet, GcuPacket):
            with self._lock:
                self.stats.host_packets += 1
                self._noise.host_packets += 1
            return
        resolved: tuple[_Pending, CommandResult] | None = None
        with self._changed:
            self._answered = True
            self._failures = 0
            self._noise = _Noise()
            self._seq += 1
            if packet.sub is not None:
                self._sub = packet.sub
            state = GcuState(packet, self._sub, now, self._seq)
            self._state = state
            self.stats.received += 1
            order = packet.feedback.order
            current = self._current
            if current is not None and order == current.command.order:
                self._current = None
                resolved = (
                    current,
                    CommandResult(current.command, packet.feedback, now - current.submitted),
                )
            elif order == Order.NULL and current is None and self._null_sent_at is not None:
                self._separated = True  # the GCU has answered a null sent after the last command
            listeners = list(self._listeners)
            self._changed.notify_all()
        if resolved is not None and not resolved[0].future.done():
            resolved[0].future.set_result(resolved[1])
        for callback in listeners:
            callback(state)


_CARRIER = (
    "carrier_roll",
    "carrier_pitch",
    "carrier_yaw",
    "carrier_accel_north",
    "carrier_accel_east",
    "carrier_accel_up",
    "carrier_vel_north",
    "carrier_vel_east",
    "carrier_vel_up",
)
_GNSS = (
    "carrier_lat",
    "carrier_lon",
    "carrier_alt",
    "satellites",
    "gnss_time_ms",
    "relative_height",
)
_CONTROLS = ("roll_control", "pitch_control", "yaw_control")


def _field(cls: Any, name: str) -> tuple[float | None, int, int]:
    """(scale, lowest, highest) of a field, from the codec's FIELDS table."""
    for field_name, _kind, _type, scale, _unit, ranges in cls.FIELDS:
        if field_name == name:
            return scale, min(lo for lo, _ in ranges), max(hi for _, hi in ranges)
    raise KeyError(f"{cls.__name__} has no field {name!r}")


def _raw_per_unit(cls: Any, name: str) -> float:
    scale = _field(cls, name)[0]
    if scale is None:
        raise KeyError(f"{cls.__name__}.{name} has no scale")
    return per_unit(scale)


def _fit(frame: Any, name: str, *, wrap: bool = False) -> None:
    """Bring a raw field into its documented range: around the circle (`wrap`, for an
    angle whose range is one turn; xfgcu._fields, as the pod model does) or clamped."""
    fits = field_fit(type(frame), name)  # read now: the codec's FIELDS are the authority
    raw = int(getattr(frame, name))
    setattr(frame, name, fits.fit(raw) if wrap else fits.clamp(raw))


def _control_values(kind: str, values: tuple[tuple[str, float], ...]) -> list[int]:
    """Raw control values of `kind` (spec `control_values`, xfgcu.facts) for engineering
    values, clamped to the spec's range."""
    _check_finite(*values)
    span, scale, _unit = CONTROL_VALUES[kind]
    if span is None or scale is None:
        raise ValueError(f"{kind} control values have no range or resolution")
    lo, hi = span
    factor = per_unit(scale)
    return [max(lo, min(hi, round(value * factor))) for _, value in values]


def _check_finite(*values: tuple[str, float]) -> None:
    for name, value in values:
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not math.isfinite(value)
        ):
            raise ValueError(f"{name} {value!r}: expected a finite number")


def _check_positive(name: str, value: float) -> None:
    _check_finite((name, value))
    if value <= 0:
        raise ValueError(f"{name} {value!r}: must be positive")


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"
