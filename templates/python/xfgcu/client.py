"""A host client for a GCU (a real pod or `python -m xfgcu.sim`): the send loop and state.

Hand-written runtime (templates/python/xfgcu/client.py, copied into the package as is);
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
that stops answering raises `GcuTimeout` (`CommandTimeout` for a command); a TCP or
serial link that drops is reopened in the background (`stats.reconnects`).
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from .codec import decode, encode
from .errors import DecodeError, GcuError
from .gpstime import time2gps
from .stream import StreamParser
from .transport import (
    DEFAULT_BAUDRATE,
    TCP_GCU_PORT,
    UDP_GCU_PORT,
    Link,
    LinkClosed,
    SerialLink,
    TcpLink,
    UdpLink,
)
from .v0_2.commands import STATES, Command, Feedback, Null, Order
from .v0_2.enums import PodMode, SubRequest
from .v0_2.frames import GcuMain, GcuSub, HostMain, HostMainStatus, HostSub
from .v0_2.packet import GcuPacket, HostPacket

DEFAULT_RATE_HZ = 30.0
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
    rejected: int = 0
    """CRC-valid packets the codec rejected, or that were not GCU packets."""
    reconnects: int = 0
    commands: int = 0
    command_timeouts: int = 0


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
    in the client's receive thread for every answer.
    """

    def __init__(
        self,
        link: Link,
        *,
        rate_hz: float = DEFAULT_RATE_HZ,
        sub_request: int = SubRequest.SUB_FRAME_1,
        timeout: float = 1.0,
        reconnect_s: float = 0.2,
    ) -> None:
        if rate_hz <= 0:
            raise ValueError("rate_hz must be positive")
        self.link = link
        self.rate_hz = rate_hz
        self.sub_request = sub_request
        self.timeout = timeout
        self.reconnect_s = reconnect_s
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
        self._crc_base = 0
        self.last_error: Exception | None = None
        """The last unexpected error of the client's threads (None: none)."""

    # ---- construction ------------------------------------------------------------------

    @classmethod
    def udp(cls, host: str = "127.0.0.1", port: int = UDP_GCU_PORT, **kw: Any) -> Client:
        """A client for the GCU at `host`, UDP port `port` (2338); `local_port` binds the
        host's own port (default: any free one). Other keywords go to Client()."""
        local_port = int(kw.pop("local_port", 0))
        return cls(UdpLink(host, port, local_port=local_port), **kw)

    @classmethod
    def tcp(cls, host: str = "127.0.0.1", port: int = TCP_GCU_PORT, **kw: Any) -> Client:
        """A client for the GCU's TCP server at `host`, port `port` (2332)."""
        return cls(TcpLink(host, port), **kw)

    @classmethod
    def serial(cls, device: str, baudrate: int = DEFAULT_BAUDRATE, **kw: Any) -> Client:
        """A client on a UART (or the virtual GCU's pty), through pyserial."""
        return cls(SerialLink(device, baudrate), **kw)

    # ---- life cycle --------------------------------------------------------------------

    def start(self) -> Client:
        """Open the link and start sending. A TCP/serial link that cannot be opened yet
        is retried in the background; a UDP socket that cannot be bound raises."""
        if self._threads:
            return self
        try:
            self.link.open()
            self._connected.set()
            self._ever_connected = True
        except OSError:
            if not self.link.reconnectable:
                raise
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
        east, up), sent in every packet (host bytes 12-29, status bit B0)."""
        with self._lock:
            m = self._inputs.main
            m.carrier_roll = _wrap_centi(roll_deg)
            m.carrier_pitch = round(max(-90.0, min(90.0, pitch_deg)) * 100)
            m.carrier_yaw = round(yaw_deg * 100) % 36000
            north, east, up = accel_mps2
            m.carrier_accel_north = _s16(north * 100)
            m.carrier_accel_east = _s16(east * 100)
            m.carrier_accel_up = _s16(up * 100)
            north, east, up = vel_mps
            m.carrier_vel_north = _s16(north * 10)
            m.carrier_vel_east = _s16(east * 10)
            m.carrier_vel_up = _s16(up * 10)
            m.status = m.status.replace(ins_valid=ins_valid)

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
        which runs on UTC, 18 s behind GPS time; the document does no leap seconds)."""
        t = time.time() if gps_time_s is None else gps_time_s
        week, msec = time2gps(int(t))
        sub = HostSub(header=0x01, satellites=max(0, min(255, satellites)))
        sub.carrier_lat = round(max(-90.0, min(90.0, lat_deg)) * 1e7)
        sub.carrier_lon = round(max(-180.0, min(180.0, lon_deg)) * 1e7)
        sub.carrier_alt = round(alt_m * 1000)
        sub.gnss_time_ms = msec + int((t % 1) * 1000)
        sub.gnss_week = week
        sub.relative_height = round(relative_height_m * 1000)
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
        """Raw roll/pitch/yaw control values (host bytes 5-10) and the control-valid bit.
        Their meaning depends on the mode (xfgcu.pod.CONTROL): angular velocity in
        0.1 deg/s / zoom, Euler or relative angle in 0.01 deg."""
        with self._lock:
            m = self._inputs.main
            m.roll_control, m.pitch_control, m.yaw_control = _s16(roll), _s16(pitch), _s16(yaw)
            m.status = m.status.replace(control_valid=valid)

    def set_rates(
        self,
        *,
        roll_dps: float = 0.0,
        pitch_dps: float = 0.0,
        yaw_dps: float = 0.0,
    ) -> None:
        """Angular velocity control values, deg/s at 1x zoom (the pod divides by its zoom)."""
        self.set_control(*(_limit(round(v * 10), 1500) for v in (roll_dps, pitch_dps, yaw_dps)))

    def set_angles(
        self,
        *,
        roll_deg: float = 0.0,
        pitch_deg: float = 0.0,
        yaw_deg: float = 0.0,
    ) -> None:
        """Euler or relative angle control values, deg (which one depends on the mode)."""
        self.set_control(*(_limit(round(v * 100), 18000) for v in (roll_deg, pitch_deg, yaw_deg)))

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

    def _silence(self, limit: float) -> str:
        state = self._state
        if not self.connected:
            link = "the link is down (reconnecting)"
        elif state is None:
            link = "no answer yet"
        else:
            link = f"the last answer came {state.age():.2f} s ago"
        return f"{self.link.name}: the GCU is not answering ({link}; waited {limit:.2f} s)"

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
        self.stats.sent += 1
        try:
            self.link.send(data)
        except OSError:
            self.stats.sent -= 1
            self.stats.send_errors += 1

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
        if not self._connected.is_set():
            why = "the link is down (reconnecting)"
        elif state is None:
            why = "the GCU is not answering (no answer yet)"
        elif state.received_at < since:
            why = f"the GCU is not answering (last answer {now - state.received_at:.2f} s ago)"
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
            except LinkClosed:
                self._lost()
                continue
            now = time.monotonic()
            frames = self._parser.feed(data) if data else []
            if self._parser.pending:
                if self._pending_since is None:
                    self._pending_since = now
                elif now - self._pending_since > _IDLE_S:
                    frames += self._parser.finish()
            if not self._parser.pending:
                self._pending_since = None
            self.stats.crc_errors = self._crc_base + self._parser.crc_errors
            for frame in frames:
                try:
                    self._answer(frame, now)
                except Exception as exc:  # a failing on_state callback must not stop the client
                    self.last_error = exc

    def _lost(self) -> None:
        self._connected.clear()
        self.link.close()
        self._crc_base += self._parser.crc_errors
        self._parser = StreamParser()
        self._pending_since = None

    def _reopen(self) -> bool:
        try:
            self.link.open()
        except OSError:
            self._stop.wait(self.reconnect_s)
            return False
        if self._ever_connected:
            self.stats.reconnects += 1
        self._ever_connected = True
        self._connected.set()
        return True

    def _answer(self, frame: bytes, now: float) -> None:
        try:
            packet = decode(frame)
        except DecodeError:
            self.stats.rejected += 1
            return
        if not isinstance(packet, GcuPacket):
            self.stats.rejected += 1
            return
        resolved: tuple[_Pending, CommandResult] | None = None
        with self._changed:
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


def _s16(value: float) -> int:
    return max(-32768, min(32767, round(value)))


def _limit(value: int, bound: int) -> int:
    return max(-bound, min(bound, value))


def _wrap_centi(deg: float) -> int:
    raw = round(((deg + 180.0) % 360.0 - 180.0) * 100)
    return raw - 36000 if raw >= 18000 else raw
