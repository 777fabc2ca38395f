# Copied from runtime/python/xfgcu/sim.py by generator/ (make generate). Edit that file, not this copy.
# SPDX-License-Identifier: MIT OR Apache-2.0
"""The virtual GCU: `python -m xfgcu.sim` serves a modelled pod over UDP, TCP and a pty.

Hand-written runtime (runtime/python/xfgcu/sim.py, copied into the package with a banner); every
packet it reads or writes goes through the generated codec, and every port is the spec's
(`xfgcu.facts`).

- UDP, as the real pod under erratum E-UDP-PORT-ROLES: it listens on its own port 2337
  (`UDP_GCU_PORT`) and answers from it to port 2338 (`UDP_HOST_PORT`) of the address the
  host packet came from (a real pod sends to the LAN broadcast address by default; the
  virtual GCU answers the sender only). `udp_reply="source"` (`--udp-reply source`) answers
  to the packet's source address and port instead, which a host with a connected UDP
  socket needs (ArduPilot's UDP client). `udp_source_port` (`--udp-source-port`) answers
  from another port; with `udp_port` and `udp_host_port` it models the erratum's readings B
  (`--udp-port 2338 --udp-host-port 2337`) and C (`--udp-port 2338 --udp-source-port
  2337`). A datagram is read as a stream of
  packets: a host that writes back to back may coalesce several into one datagram, and
  each is answered.
- TCP: a server on 2332 that takes `tcp_clients` clients at once (1, as a real Z-1 Mini is
  reported to accept one); a client beyond that is accepted and closed at once. A client
  that sends no valid host packet for `tcp_idle_s` seconds is closed, so a silent or
  trickling peer cannot hold the slot.
- Serial: `--pty` opens a pseudo-terminal and prints its device path; open it with
  pyserial (any baud rate) as you would the pod's UART.

Q&A mode: each valid host packet gets one answer. Every packet it drops is counted by
reason in `SimStats.rejected` (bad_crc, bad_length, truncated, bad_params,
unsupported_version, not_host), as a pod drops bad packets silently, and shown in the
status line (`SimStats.line()`).

No peer can stall another: the loop never blocks on a write. Every peer has one ordered
queue of pending writes (so `split` and `delay` faults never interleave or reorder answers
on a stream), bounded by `queue_bytes`; a TCP client whose queue overflows (it does not
read) is dropped and counted. The UDP peer table (the execute-once state of each host
address) holds at most `udp_peers` entries, created only for valid host packets and
evicted least recently used first.

The pod is `xfgcu.pod.Pod` (see there for what is modelled). Each host link has its own
execute-once state. Faults can be injected into the answers: drop, delay, corrupt (one
byte changed) or split (two writes, or two datagrams), each at a rate, from a seeded
random generator.

In Python: `with Simulator(PodCode.D_90AI, udp_port=0, tcp_port=0).start() as sim:` binds
free ports (see `sim.udp_address`, `sim.tcp_address`) and runs in a thread.
"""

from __future__ import annotations

import argparse
import collections
import concurrent.futures
import contextlib
import errno
import functools
import heapq
import itertools
import os
import random
import selectors
import signal
import socket
import sys
import threading
import time
import traceback
from collections import Counter, OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from . import (
    BY_VERSION,
    MODEL_NAMES,
    Command,
    DecodeError,
    Feedback,
    HostPacket,
    PodCode,
    StreamParser,
    decode,
    encode,
)
from .facts import TCP_GCU_PORT, UDP_GCU_PORT, UDP_HOST_PORT
from .framing import GCU_HEADER, HOST_HEADER
from .pod import Pod, Profile, Session

T = TypeVar("T")
_STREAM_IDLE_S = 0.1  # a partial packet this old on a stream link is given up (bus idle)
_SPLIT_GAP_S = 0.002
_TICK_S = 0.05  # housekeeping period: idle streams, idle TCP clients
_UDP_BATCH = 64  # datagrams read per readiness event, before the other peers get their turn
_ACCEPT_BATCH = 16
_TCP_SNDBUF = 16384  # a pod's send buffer is small; the kernel's share per client stays bounded
_BACKLOG = 128
_GCU_PACKETS = tuple(module.GcuPacket for module in BY_VERSION.values())
_PARSER_REASONS = ("bad_crc", "bad_length", "truncated")  # StreamParser's rejected candidates
_DATAGRAM_BAD_CRCS = 16  # a datagram with more bad-CRC candidates is given up (bad_datagram)
_DATAGRAM_STEP = 64  # bytes of a datagram parsed between two checks of that count

UDP_REPLIES = ("host-port", "source")
"""Where UDP answers go: port UDP_HOST_PORT of the sender's address, or the sender's port."""


class SimError(OSError):
    """The virtual GCU could not open a server; the message names the protocol and port."""


@dataclass(frozen=True)
class Faults:
    """Fault injection into the GCU's answers: each rate is a probability in [0, 1]."""

    drop: float = 0.0
    delay: float = 0.0
    delay_s: float = 0.05
    corrupt: float = 0.0
    split: float = 0.0
    seed: int | None = None

    def __post_init__(self) -> None:
        for name in ("drop", "delay", "corrupt", "split"):
            rate = getattr(self, name)
            if not 0.0 <= rate <= 1.0:
                raise ValueError(f"fault rate {name}={rate} is outside [0, 1]")
        if not self.delay_s >= 0:
            raise ValueError("delay_s must not be negative")


@dataclass
class SimStats:
    """What the virtual GCU saw and did."""

    received: int = 0
    """Valid host packets."""
    answered: int = 0
    """Answers produced (before fault injection)."""
    sent: int = 0
    """Answers handed to their link's write queue (after fault injection)."""
    rejected: Counter[str] = field(default_factory=Counter)
    """Packets dropped, by reason: bad_crc, bad_length, truncated (cut off by the end of a
    datagram or an idle bus), bad_params, unsupported_version (protocol V0.1 included),
    not_host (a GCU packet), bad_datagram (a UDP datagram given up: see _datagram_frames)."""
    garbage_bytes: int = 0
    """Bytes outside any packet (stray bytes, and the bytes of rejected candidates)."""
    carrier_adjusted: Counter[str] = field(default_factory=Counter)
    """Carrier values outside their documented ranges, by field (see Pod.carrier_value)."""
    executed: int = 0
    """Commands executed (not counting repeats the execute-once rule suppressed)."""
    repeats: int = 0
    """Packets whose command repeated the previous order and so was not executed again."""
    dropped: int = 0
    delayed: int = 0
    corrupted: int = 0
    split: int = 0
    tcp_clients: int = 0
    """TCP clients accepted, in all."""
    tcp_refused: int = 0
    """TCP connections closed at once because every client slot was taken."""
    peer_drops: Counter[str] = field(default_factory=Counter)
    """Peers the GCU let go, by reason: tcp_queue_full (a client that does not read),
    tcp_idle_timeout, tcp_closed (by the client), udp_evicted (the peer table was full)."""
    answers_lost: Counter[str] = field(default_factory=Counter)
    """Answers not written, by reason: pty_unread (nobody reads the pty and its queue is
    full), udp_queue_full, udp_send_failed."""
    udp_peers: int = 0
    """UDP hosts in the peer table now."""
    tcp_connected: int = 0
    """TCP clients connected now."""
    queued_bytes: int = 0
    """Bytes waiting in the write queues now."""
    internal_errors: int = 0
    """Exceptions inside the simulator (printed to stderr); 0 unless there is a bug."""

    @property
    def crc_errors(self) -> int:
        """Packets dropped for a bad CRC."""
        return self.rejected["bad_crc"]

    @property
    def bad_packets(self) -> int:
        """Framed packets dropped for anything but the CRC (the codec rejected them, or
        they are not protocol V0.2 host packets)."""
        return sum(n for reason, n in self.rejected.items() if reason != "bad_crc")

    def copy(self) -> SimStats:
        counters = ("rejected", "carrier_adjusted", "peer_drops", "answers_lost")
        copied = {name: Counter(getattr(self, name)) for name in counters}
        return SimStats(**{**self.__dict__, **copied})

    def line(self) -> str:
        """One status line: traffic, what was dropped and why, the peers."""
        parts = [f"{self.received} packets, {self.answered} answers, {self.executed} commands"]
        if self.rejected or self.garbage_bytes:
            why = [f"{n} {reason}" for reason, n in sorted(self.rejected.items())]
            parts.append(f"dropped {', '.join(why) or 'none'} ({self.garbage_bytes} bytes skipped)")
        if self.carrier_adjusted:
            fields = ", ".join(f"{n} {name}" for name, n in sorted(self.carrier_adjusted.items()))
            parts.append(f"carrier out of range {fields}")
        parts.append(f"peers udp {self.udp_peers}, tcp {self.tcp_connected}")
        gone = Counter(self.peer_drops)
        gone["tcp_refused"] += self.tcp_refused
        if +gone:
            parts.append("let go " + ", ".join(f"{n} {why}" for why, n in sorted((+gone).items())))
        if self.answers_lost:
            lost = ", ".join(f"{n} {why}" for why, n in sorted(self.answers_lost.items()))
            parts.append(f"answers lost {lost}")
        faults = [(self.dropped, "dropped"), (self.delayed, "delayed")]
        faults += [(self.corrupted, "corrupted"), (self.split, "split")]
        if any(n for n, _ in faults):
            parts.append("faults " + ", ".join(f"{n} {name}" for n, name in faults if n))
        if self.internal_errors:
            parts.append(f"{self.internal_errors} internal errors")
        return "; ".join(parts)


class _Peer:
    """One host link: its execute-once state and its ordered queue of pending writes."""

    def __init__(
        self, kind: str, name: str, send: Callable[[bytes], int], conn: socket.socket | None = None
    ) -> None:
        self.kind = kind
        self.conn = conn
        """The TCP client's socket."""
        self.name = name
        self.send = send
        """Write bytes without blocking; return how many were taken (BlockingIOError: none)."""
        self.stream = kind != "udp"
        self.session = Session()
        self.parser = StreamParser() if self.stream else None
        self.queue: collections.deque[tuple[float, bytes]] = collections.deque()
        """(not before, bytes) in the order they must go out."""
        self.queued = 0
        self.wake_at: float | None = None
        self.last_data = 0.0
        self.last_packet = time.monotonic()
        self.closed = False
        self.writing = False
        """A stream peer waits for its socket or pty to become writable."""


def parse_model(text: str) -> int:
    """A pod code from its number, its model name (D-90AI) or its enum name (D_90AI)."""
    if text.isdigit():
        return int(text)
    wanted = text.upper().replace("-", "_").replace("(", "_").replace(")", "")
    for code, name in MODEL_NAMES.items():
        if name.upper() == text.upper() or PodCode(code).name == wanted:
            return code
    raise ValueError(f"unknown model {text!r}; `python -m xfgcu.sim --list-models` lists them")


def _check_port(name: str, port: int | None, lowest: int = 0) -> None:
    """A port to bind (0: a free one) or, with lowest=1, a port to send to."""
    if port is not None and not (isinstance(port, int) and lowest <= port <= 65535):
        raise ValueError(f"{name} {port!r} is not a port number ({lowest}-65535)")


class Simulator:
    """A virtual GCU serving one modelled pod. Ports 0 pick free ports; None disables a server."""

    def __init__(
        self,
        model: int = PodCode.D_90AI,
        *,
        host: str = "127.0.0.1",
        udp_port: int | None = UDP_GCU_PORT,
        udp_host_port: int = UDP_HOST_PORT,
        udp_reply: str = "host-port",
        udp_source_port: int | None = None,
        udp_peers: int = 64,
        tcp_port: int | None = TCP_GCU_PORT,
        tcp_clients: int = 1,
        tcp_idle_s: float = 5.0,
        queue_bytes: int = 32768,
        pty: bool = False,
        faults: Faults | None = None,
        profile: Profile | None = None,
        on_execute: Callable[[Command, Feedback], None] | None = None,
        on_event: Callable[[str], None] | None = None,
    ) -> None:
        _check_port("udp_port", udp_port)
        _check_port("udp_host_port", udp_host_port, lowest=1)  # answers go there: never 0
        _check_port("udp_source_port", udp_source_port)
        _check_port("tcp_port", tcp_port)
        if udp_reply not in UDP_REPLIES:
            raise ValueError(f"udp_reply {udp_reply!r} is not one of {', '.join(UDP_REPLIES)}")
        if udp_peers < 1 or tcp_clients < 1:
            raise ValueError("udp_peers and tcp_clients must be at least 1")
        if not tcp_idle_s >= 0:
            raise ValueError("tcp_idle_s must not be negative (0: no idle timeout)")
        if queue_bytes < 512:
            raise ValueError("queue_bytes must be at least 512 (a few answers)")
        self.pod = Pod(model, profile=profile, on_execute=self._executed)
        self.host = host
        self.stats = SimStats()
        self.udp_host_port = udp_host_port
        self.udp_reply = udp_reply
        self.udp_peer_limit = udp_peers
        self.tcp_client_limit = tcp_clients
        self.tcp_idle_s = tcp_idle_s
        self.queue_bytes = queue_bytes
        self._on_execute = on_execute
        self._on_event = on_event
        self._want = (udp_port, udp_source_port, tcp_port, pty)
        self._faults = faults or Faults()
        self._rng = random.Random(self._faults.seed)
        self._sel = selectors.DefaultSelector()
        self._timers: list[tuple[float, int, Callable[[], None]]] = []
        self._seq = itertools.count()
        self._calls: list[Callable[[], None]] = []
        self._calls_lock = threading.Lock()
        self._wake_r, self._wake_w = socket.socketpair()
        self._wake_r.setblocking(False)
        self._wake_w.setblocking(False)
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None
        self._paused = False
        self._udp: socket.socket | None = None
        self._udp_src: socket.socket | None = None
        self._udp_peers: OrderedDict[tuple[str, int], _Peer] = OrderedDict()
        self._tcp: socket.socket | None = None
        self._tcp_peers: dict[socket.socket, _Peer] = {}
        self._pty: tuple[int, int] | None = None
        self._pty_peer: _Peer | None = None
        self.pty_path: str | None = None
        self._next_tick = 0.0
        self._bound = False

    # ---- life cycle --------------------------------------------------------------------

    def bind(self) -> Simulator:
        """Open the servers (without serving yet); SimError names what could not be opened."""
        if self._bound:
            return self
        udp_port, src_port, tcp_port, pty = self._want
        try:
            if udp_port is not None:
                self._udp = _udp_socket(self.host, udp_port)
                self._udp_src = self._udp
                if src_port is not None:
                    self._udp_src = _udp_socket(self.host, src_port, "UDP (answers)")
            if tcp_port is not None:
                self._tcp = _tcp_server(self.host, tcp_port)
            if pty:
                self._open_pty()
        except BaseException:
            self._close_servers()
            raise
        self._sel.register(self._wake_r, selectors.EVENT_READ, self._on_wake)
        if self._udp is not None:
            self._sel.register(self._udp, selectors.EVENT_READ, self._on_udp)
        if self._tcp is not None:
            self._sel.register(self._tcp, selectors.EVENT_READ, self._on_accept)
        if self._pty is not None:
            self._sel.register(self._pty[0], selectors.EVENT_READ, self._on_pty)
        self._bound = True
        return self

    def start(self) -> Simulator:
        """Bind and serve in a background thread."""
        self.bind()
        self._thread = threading.Thread(target=self._loop, name="xfgcu-sim", daemon=True)
        self._thread.start()
        return self

    def serve_forever(self) -> None:
        """Bind and serve in this thread until `stop()` (from a signal handler or a thread)."""
        self.bind()
        self._loop()

    def stop(self) -> None:
        self._stopping.set()
        self._wake()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout=5)
        self._close_all()

    def __enter__(self) -> Simulator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # ---- addresses and control (thread-safe) -------------------------------------------

    @property
    def udp_address(self) -> tuple[str, int]:
        """Where the GCU listens for UDP (port 2337 by default)."""
        assert self._udp is not None, "UDP is disabled"
        return _name(self._udp)

    @property
    def udp_source_address(self) -> tuple[str, int]:
        """Where the GCU's UDP answers come from: `udp_address` unless udp_source_port is set."""
        assert self._udp_src is not None, "UDP is disabled"
        return _name(self._udp_src)

    @property
    def tcp_address(self) -> tuple[str, int]:
        assert self._tcp is not None, "TCP is disabled"
        return _name(self._tcp)

    def call(self, fn: Callable[[], T], timeout: float = 5.0) -> T:
        """Run `fn` in the simulator's thread (safe access to `pod`) and return its result."""
        if self._thread is None or not self._thread.is_alive():
            return fn()
        fut: concurrent.futures.Future[T] = concurrent.futures.Future()

        def run() -> None:
            try:
                fut.set_result(fn())
            except BaseException as exc:  # handed to the caller
                fut.set_exception(exc)

        with self._calls_lock:
            self._calls.append(run)
        self._wake()
        return fut.result(timeout)

    def every(self, seconds: float, fn: Callable[[], None]) -> None:
        """Run `fn` in the simulator's thread every `seconds` (call before serving)."""

        def tick() -> None:
            self._later(seconds, tick)
            fn()

        self._later(seconds, tick)

    def pause(self) -> None:
        """Stop answering (packets are still read and counted): a pod that went silent."""
        self.call(lambda: setattr(self, "_paused", True))

    def resume(self) -> None:
        self.call(lambda: setattr(self, "_paused", False))

    def set_faults(self, faults: Faults) -> None:
        def apply() -> None:
            self._faults = faults
            self._rng = random.Random(faults.seed)

        self.call(apply)

    def drop_tcp_client(self) -> bool:
        """Close the oldest TCP client's connection, as a pod that lost it; True if there was one."""
        return self.call(self._drop_tcp)

    def snapshot(self) -> SimStats:
        """A copy of the counters."""
        return self.call(self._current_stats)

    def _current_stats(self) -> SimStats:
        stats = self.stats
        stats.carrier_adjusted = Counter(self.pod.adjusted)
        stats.udp_peers = len(self._udp_peers)
        stats.tcp_connected = len(self._tcp_peers)
        peers = [*self._udp_peers.values(), *self._tcp_peers.values()]
        if self._pty_peer is not None:
            peers.append(self._pty_peer)
        stats.queued_bytes = sum(p.queued for p in peers)
        return stats.copy()

    def status_line(self) -> str:
        """`SimStats.line()` of the counters now (call from the simulator's thread or via call)."""
        return self._current_stats().line()

    # ---- the loop ----------------------------------------------------------------------

    def _loop(self) -> None:
        while not self._stopping.is_set():
            now = time.monotonic()
            timeout = _TICK_S
            if self._timers:
                timeout = max(0.0, min(timeout, self._timers[0][0] - now))
            for key, mask in self._sel.select(timeout):
                self._guarded(key.data, mask)
            now = time.monotonic()
            while self._timers and self._timers[0][0] <= now:
                self._guarded(heapq.heappop(self._timers)[2])
            with self._calls_lock:
                calls, self._calls = self._calls, []
            for fn in calls:
                self._guarded(fn)
            if now >= self._next_tick:
                self._next_tick = now + _TICK_S
                self._guarded(self._housekeeping, now)

    def _guarded(self, fn: Callable[..., None], *args: Any) -> None:
        try:
            fn(*args)
        except Exception:  # a bug must not silence the GCU: report it, go on
            self.stats.internal_errors += 1
            traceback.print_exc()

    def _wake(self) -> None:
        with contextlib.suppress(OSError):
            self._wake_w.send(b"x")

    def _on_wake(self, mask: int) -> None:
        try:
            while self._wake_r.recv(4096):
                pass
        except OSError:
            pass

    def _later(self, delay: float, fn: Callable[[], None]) -> None:
        heapq.heappush(self._timers, (time.monotonic() + delay, next(self._seq), fn))

    def _event(self, text: str) -> None:
        if self._on_event is not None:
            self._on_event(text)

    def _housekeeping(self, now: float) -> None:
        """Give up partial packets on idle streams; close TCP clients that went quiet."""
        for peer in self._stream_peers():
            parser = peer.parser
            if parser is not None and parser.pending and now - peer.last_data > _STREAM_IDLE_S:
                self._frames(peer, self._parsed(parser, parser.finish))
        if self.tcp_idle_s:
            for peer in list(self._tcp_peers.values()):
                if now - peer.last_packet > self.tcp_idle_s:
                    self._close_tcp(peer, "tcp_idle_timeout")

    def _stream_peers(self) -> list[_Peer]:
        peers = list(self._tcp_peers.values())
        if self._pty_peer is not None:
            peers.append(self._pty_peer)
        return peers

    # ---- UDP ---------------------------------------------------------------------------

    def _on_udp(self, mask: int) -> None:
        assert self._udp is not None
        for _ in range(_UDP_BATCH):
            try:
                data, addr = self._udp.recvfrom(65535)
            except OSError:  # BlockingIOError: nothing left; ICMP errors: nothing to read
                return
            self._datagram(data, (str(addr[0]), int(addr[1])))

    def _datagram(self, data: bytes, source: tuple[str, int]) -> None:
        """A datagram is a stream of whole packets: usually one, several if coalesced."""
        try:
            packets: list[Any] = [decode(data)]
        except DecodeError:
            packets = [p for p in map(self._decoded, self._datagram_frames(data)) if p is not None]
        for packet in packets:
            if self._host_packet(packet):
                self._packet(self._udp_peer(source), packet)

    def _datagram_frames(self, data: bytes) -> list[bytes]:
        """The packets of a datagram, found as StreamParser finds them (fed, then finished).

        Every candidate with a plausible length costs a CRC pass, so a datagram of false
        headers (`a8 e5 48 00` over and over: 16,250 candidates in 64 KB) would keep the
        loop busy while every other UDP host's packets wait in the one socket's queue. A
        datagram with more than _DATAGRAM_BAD_CRCS bad CRCs, which no host sends, is given up
        where it is: counted as bad_datagram, its other bytes as skipped.
        """
        parser = StreamParser()
        frames: list[bytes] = []
        view = memoryview(data)
        headers = data.count(HOST_HEADER) + data.count(GCU_HEADER)  # each at most one CRC pass
        step = len(data) if headers <= _DATAGRAM_BAD_CRCS else _DATAGRAM_STEP
        for at in range(0, len(data), step):
            chunk = view[at : at + step]
            frames += self._parsed(parser, functools.partial(parser.feed, chunk))
            if parser.crc_errors > _DATAGRAM_BAD_CRCS:
                self.stats.rejected["bad_datagram"] += 1
                self.stats.garbage_bytes += parser.pending + len(data) - at - len(chunk)
                return frames
        return frames + self._parsed(parser, parser.finish)

    def _udp_peer(self, source: tuple[str, int]) -> _Peer:
        """The peer record of a host that sent a valid packet (least recently used goes first)."""
        peer = self._udp_peers.get(source)
        if peer is not None:
            self._udp_peers.move_to_end(source)
            return peer
        while len(self._udp_peers) >= self.udp_peer_limit:
            _, old = self._udp_peers.popitem(last=False)
            old.closed = True
            self.stats.peer_drops["udp_evicted"] += 1
        sock = self._udp_src
        assert sock is not None
        dest = source if self.udp_reply == "source" else (source[0], self.udp_host_port)

        def send(data: bytes) -> int:
            return sock.sendto(data, dest)

        peer = self._udp_peers[source] = _Peer("udp", f"udp {source[0]}:{source[1]}", send)
        return peer

    # ---- TCP ---------------------------------------------------------------------------

    def _on_accept(self, mask: int) -> None:
        assert self._tcp is not None
        for _ in range(_ACCEPT_BATCH):
            try:
                conn, addr = self._tcp.accept()
            except OSError:
                return
            if len(self._tcp_peers) >= self.tcp_client_limit:  # every slot is taken
                self.stats.tcp_refused += 1
                conn.close()
                continue
            conn.setblocking(False)
            with contextlib.suppress(OSError):
                conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                conn.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, _TCP_SNDBUF)
            peer = _Peer("tcp", f"tcp {addr[0]}:{addr[1]}", conn.send, conn)
            self._tcp_peers[conn] = peer
            self.stats.tcp_clients += 1
            self._sel.register(conn, selectors.EVENT_READ, functools.partial(self._on_tcp, peer))
            self._event(f"{peer.name} connected")

    def _on_tcp(self, peer: _Peer, mask: int) -> None:
        conn = peer.conn
        if peer.closed or conn is None:
            return
        if mask & selectors.EVENT_WRITE:
            self._pump(peer)
        if peer.closed or not mask & selectors.EVENT_READ:
            return
        try:
            data = conn.recv(4096)
        except BlockingIOError:
            return
        except OSError:
            data = b""
        if not data:
            self._close_tcp(peer, "tcp_closed")
            return
        self._stream_data(peer, data)

    def _close_tcp(self, peer: _Peer, reason: str) -> None:
        conn = peer.conn
        if peer.closed or conn is None:
            return
        peer.closed = True
        peer.queue.clear()
        peer.queued = 0
        self.stats.peer_drops[reason] += 1
        self._tcp_peers.pop(conn, None)
        with contextlib.suppress(KeyError, ValueError):
            self._sel.unregister(conn)
        conn.close()  # no shutdown: a client that does not read would hold a FIN back anyway
        self._event(f"{peer.name} closed: {reason}")

    def _drop_tcp(self) -> bool:
        if not self._tcp_peers:
            return False
        self._close_tcp(next(iter(self._tcp_peers.values())), "dropped_by_gcu")
        return True

    # ---- pty ---------------------------------------------------------------------------

    def _open_pty(self) -> None:
        if not hasattr(os, "openpty"):
            raise SimError("--pty needs a POSIX system (os.openpty)")
        import tty

        try:
            master, slave = os.openpty()
        except OSError as exc:
            raise SimError(f"cannot open a pseudo-terminal: {exc.strerror or exc}") from exc
        tty.setraw(slave)  # no echo, no line discipline: bytes pass as they are
        os.set_blocking(master, False)
        self._pty = (master, slave)  # holding the slave open keeps the master readable
        self.pty_path = os.ttyname(slave)

        def send(data: bytes) -> int:
            return os.write(master, data)

        self._pty_peer = _Peer("pty", f"pty {self.pty_path}", send)

    def _on_pty(self, mask: int) -> None:
        assert self._pty is not None and self._pty_peer is not None
        if mask & selectors.EVENT_WRITE:
            self._pump(self._pty_peer)
        if not mask & selectors.EVENT_READ:
            return
        try:
            data = os.read(self._pty[0], 4096)
        except OSError:
            return
        if data:
            self._stream_data(self._pty_peer, data)

    # ---- packets -----------------------------------------------------------------------

    def _parsed(self, parser: StreamParser, run: Callable[[], list[bytes]]) -> list[bytes]:
        """Run the parser and count what it rejected."""
        before = (parser.crc_errors, parser.bad_lengths, parser.incomplete, parser.skipped_bytes)
        frames = run()
        after = (parser.crc_errors, parser.bad_lengths, parser.incomplete, parser.skipped_bytes)
        if after != before:
            for reason, new, old in zip(_PARSER_REASONS, after, before, strict=False):
                if new != old:
                    self.stats.rejected[reason] += new - old
            self.stats.garbage_bytes += after[3] - before[3]
        return frames

    def _decoded(self, frame: bytes) -> Any:
        try:
            return decode(frame)
        except DecodeError as exc:
            self.stats.rejected[exc.kind] += 1
            return None

    def _host_packet(self, packet: Any) -> bool:
        if isinstance(packet, HostPacket):
            return True
        reason = "not_host" if isinstance(packet, _GCU_PACKETS) else "unsupported_version"
        self.stats.rejected[reason] += 1  # a GCU packet, or a host packet of protocol V0.1
        return False

    def _stream_data(self, peer: _Peer, data: bytes) -> None:
        peer.last_data = time.monotonic()
        parser = peer.parser
        assert parser is not None
        self._frames(peer, self._parsed(parser, lambda: parser.feed(data)))

    def _frames(self, peer: _Peer, frames: list[bytes]) -> None:
        for frame in frames:
            packet = self._decoded(frame)
            if packet is not None and self._host_packet(packet) and not peer.closed:
                self._packet(peer, packet)

    def _packet(self, peer: _Peer, packet: HostPacket) -> None:
        self.stats.received += 1
        now = time.monotonic()
        peer.last_packet = now
        if self._paused:
            return
        session = peer.session
        executed, repeats = session.executed, session.repeats
        try:
            answer = encode(self.pod.handle(packet, now, session))
        except Exception:  # a bug in the model: counted and printed, the next packet goes on
            self.stats.internal_errors += 1
            traceback.print_exc()
            return
        self.stats.executed += session.executed - executed
        self.stats.repeats += session.repeats - repeats
        self.stats.answered += 1
        self._emit(peer, answer)

    def _executed(self, command: Command, feedback: Feedback) -> None:
        if self._on_execute is not None:
            self._on_execute(command, feedback)

    def _emit(self, peer: _Peer, data: bytes) -> None:
        f, rng = self._faults, self._rng
        if f.drop and rng.random() < f.drop:
            self.stats.dropped += 1
            return
        if f.corrupt and rng.random() < f.corrupt:
            self.stats.corrupted += 1
            buf = bytearray(data)
            buf[rng.randrange(len(buf))] ^= rng.randrange(1, 256)
            data = bytes(buf)
        parts = [data]
        if f.split and rng.random() < f.split:
            self.stats.split += 1
            cut = rng.randrange(1, len(data))
            parts = [data[:cut], data[cut:]]
        delay = 0.0
        if f.delay and rng.random() < f.delay:
            self.stats.delayed += 1
            delay = f.delay_s
        if peer.queued + len(data) > self.queue_bytes:
            self._overflow(peer)
            return
        now = time.monotonic()
        for i, part in enumerate(parts):  # one ordered queue: parts and answers never interleave
            peer.queue.append((now + delay + i * _SPLIT_GAP_S, part))
            peer.queued += len(part)
        self.stats.sent += 1
        self._pump(peer)

    def _overflow(self, peer: _Peer) -> None:
        """A peer that does not take its answers: TCP clients are dropped, the rest lose answers."""
        if peer.kind == "tcp":
            self._close_tcp(peer, "tcp_queue_full")
        else:
            self.stats.answers_lost[f"{peer.kind}_unread" if peer.stream else "udp_queue_full"] += 1

    def _pump(self, peer: _Peer) -> None:
        """Write what is due from the head of the peer's queue, in order, without blocking."""
        now = time.monotonic()
        while peer.queue and not peer.closed:
            when, data = peer.queue[0]
            if when > now:
                self._wake_peer_at(peer, when)
                break
            try:
                n = peer.send(data)
            except BlockingIOError:
                if peer.stream:
                    self._want_write(peer, True)
                    return
                n = len(data)  # UDP: the socket buffer is full; the datagram is lost
                self.stats.answers_lost["udp_send_failed"] += 1
            except OSError:
                if peer.kind == "tcp":  # reset by the client
                    self._close_tcp(peer, "tcp_closed")
                    return
                n = len(data)  # UDP, pty: lost, as on a real link nobody listens to
                self.stats.answers_lost[f"{peer.kind}_send_failed"] += 1
            peer.queued -= n
            if n < len(data):  # a stream took part of it: the rest goes first next time
                peer.queue[0] = (when, data[n:])
                self._want_write(peer, True)
                return
            peer.queue.popleft()
        if peer.stream and not peer.closed:
            self._want_write(peer, False)

    def _wake_peer_at(self, peer: _Peer, when: float) -> None:
        if peer.wake_at is not None and peer.wake_at <= when:
            return
        peer.wake_at = when

        def wake() -> None:
            if peer.wake_at == when:
                peer.wake_at = None
                self._pump(peer)

        heapq.heappush(self._timers, (when, next(self._seq), wake))

    def _want_write(self, peer: _Peer, on: bool) -> None:
        if peer.writing == on:
            return
        peer.writing = on
        events = selectors.EVENT_READ | (selectors.EVENT_WRITE if on else 0)
        if peer.kind == "tcp" and peer.conn is not None:
            self._sel.modify(peer.conn, events, functools.partial(self._on_tcp, peer))
        elif peer.kind == "pty" and self._pty is not None:
            self._sel.modify(self._pty[0], events, self._on_pty)

    def _close_servers(self) -> None:
        for sock in {self._udp, self._udp_src, self._tcp}:
            if sock is not None:
                sock.close()
        self._udp = self._udp_src = self._tcp = None
        if self._pty is not None:
            for fd in self._pty:
                with contextlib.suppress(OSError):
                    os.close(fd)
            self._pty = None

    def _close_all(self) -> None:
        for conn in list(self._tcp_peers):
            self._tcp_peers.pop(conn).closed = True
            conn.close()
        self._close_servers()
        with contextlib.suppress(Exception):
            self._sel.close()
        self._wake_r.close()
        self._wake_w.close()


def _bind_error(proto: str, host: str, port: int, exc: OSError) -> SimError:
    where = f"{proto} {host}:{port}"
    if exc.errno == errno.EADDRINUSE:
        return SimError(
            f"{where} is already in use (another program, or another virtual GCU, holds it)"
        )
    if exc.errno == errno.EACCES:
        return SimError(f"{where}: permission denied (ports below 1024 need privileges)")
    if isinstance(exc, socket.gaierror):
        return SimError(f"{where}: cannot resolve host {host!r} ({exc.strerror or exc})")
    if exc.errno == errno.EADDRNOTAVAIL:
        return SimError(f"{where}: {host!r} is not an address of this machine")
    return SimError(f"cannot open {where}: {exc.strerror or exc}")


def _udp_socket(host: str, port: int, proto: str = "UDP") -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise _bind_error(proto, host, port, exc) from exc
    sock.setblocking(False)
    return sock


def _tcp_server(host: str, port: int) -> socket.socket:
    srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    try:
        srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        srv.bind((host, port))
        srv.listen(_BACKLOG)
    except OSError as exc:
        srv.close()
        raise _bind_error("TCP", host, port, exc) from exc
    srv.setblocking(False)
    return srv


def _name(sock: socket.socket) -> tuple[str, int]:
    host, port = sock.getsockname()[:2]
    return str(host), int(port)


# ---- command line ----------------------------------------------------------------------


def _port(text: str, lowest: int = 0) -> int:
    try:
        port = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a port number") from None
    if not lowest <= port <= 65535:
        raise argparse.ArgumentTypeError(f"{port} is not a port number ({lowest}-65535)")
    return port


def _destination_port(text: str) -> int:
    """A port answers are sent to: 0 is no destination."""
    return _port(text, lowest=1)


def _at_least_one(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is less than 1")
    return value


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not value >= 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"{text} is not a number of seconds (>= 0)")
    return value


def _rate(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a rate") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{text} is not a rate in [0, 1]")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m xfgcu.sim",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        description=f"A virtual GCU: a modelled XF camera pod that answers the GCU Private "
        f"Protocol over UDP (listens on {UDP_GCU_PORT} and answers from it to port "
        f"{UDP_HOST_PORT} of the sender), TCP (server on {TCP_GCU_PORT}) and, with --pty, a "
        "pseudo-terminal. Port 0 picks a free port. Stop it with Ctrl-C. Bad arguments "
        "and ports that cannot be opened exit with status 2.",
    )
    parser.add_argument(
        "--model",
        default="D-90AI",
        help="the pod: a model name (D-90AI), its enum name (D_90AI) or its pod code (41)",
    )
    parser.add_argument("--list-models", action="store_true", help="list the pod codes, exit")
    parser.add_argument("--host", default="127.0.0.1", help="address to serve on")
    udp = parser.add_argument_group("UDP")
    udp.add_argument("--udp-port", type=_port, default=UDP_GCU_PORT, help="the GCU's own port")
    udp.add_argument(
        "--udp-host-port",
        type=_destination_port,
        default=UDP_HOST_PORT,
        help="the port answers go to (with --udp-reply host-port)",
    )
    udp.add_argument(
        "--udp-reply",
        choices=UDP_REPLIES,
        default="host-port",
        help="answer to --udp-host-port of the sender's address, as the real pod, or to the "
        "sender's own port (hosts with a connected UDP socket, such as ArduPilot's)",
    )
    udp.add_argument(
        "--udp-source-port",
        type=_port,
        default=None,
        help="answer from this port instead of --udp-port (E-UDP-PORT-ROLES' reading C: "
        "--udp-port 2338 --udp-source-port 2337)",
    )
    udp.add_argument("--udp-peers", type=_at_least_one, default=64, help="UDP hosts remembered")
    udp.add_argument("--no-udp", action="store_true", help="do not serve UDP")
    tcp = parser.add_argument_group("TCP")
    tcp.add_argument("--tcp-port", type=_port, default=TCP_GCU_PORT, help="TCP server port")
    tcp.add_argument(
        "--tcp-clients", type=_at_least_one, default=1, help="TCP clients served at once"
    )
    tcp.add_argument(
        "--tcp-idle-timeout",
        type=_seconds,
        default=5.0,
        metavar="S",
        help="close a TCP client that sent no valid packet for S seconds (0: never)",
    )
    tcp.add_argument("--no-tcp", action="store_true", help="do not serve TCP")
    parser.add_argument("--pty", action="store_true", help="open a pseudo-terminal, print its path")
    parser.add_argument(
        "--status",
        type=_seconds,
        default=10.0,
        metavar="S",
        help="print a status line every S seconds (0: only when stopping)",
    )
    faults = parser.add_argument_group("fault injection (rates are probabilities per answer)")
    faults.add_argument("--drop", type=_rate, default=0.0, metavar="RATE", help="drop answers")
    faults.add_argument("--delay", type=_rate, default=0.0, metavar="RATE", help="delay answers")
    faults.add_argument("--delay-s", type=_seconds, default=0.05, metavar="S", help="the delay")
    faults.add_argument("--corrupt", type=_rate, default=0.0, metavar="RATE", help="change a byte")
    faults.add_argument("--split", type=_rate, default=0.0, metavar="RATE", help="send in 2 parts")
    faults.add_argument("--seed", type=int, default=None, help="seed of the fault generator")
    parser.add_argument(
        "-v", "--verbose", action="store_true", help="print each command executed, each peer"
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.list_models:
        for code, name in MODEL_NAMES.items():
            print(f"{code:3d}  {name:<12} {PodCode(code).name}")
        return 0
    try:
        model = parse_model(args.model)
        faults = Faults(args.drop, args.delay, args.delay_s, args.corrupt, args.split, args.seed)
    except ValueError as exc:
        parser.error(str(exc))

    def log(command: Command, feedback: Feedback) -> None:
        state = feedback.state_name or f"state {feedback.state}"
        print(f"executed {command} -> {state}", flush=True)

    def event(text: str) -> None:
        print(text, flush=True)

    sim = Simulator(
        model,
        host=args.host,
        udp_port=None if args.no_udp else args.udp_port,
        udp_host_port=args.udp_host_port,
        udp_reply=args.udp_reply,
        udp_source_port=args.udp_source_port,
        udp_peers=args.udp_peers,
        tcp_port=None if args.no_tcp else args.tcp_port,
        tcp_clients=args.tcp_clients,
        tcp_idle_s=args.tcp_idle_timeout,
        pty=args.pty,
        faults=faults,
        on_execute=log if args.verbose else None,
        on_event=event if args.verbose else None,
    )
    try:
        sim.bind()
    except OSError as exc:  # SimError names the protocol and the port
        print(f"{parser.prog}: error: {exc}", file=sys.stderr)
        return 2
    profile = sim.pod.profile
    print(f"virtual GCU: {profile.name} (pod code {profile.code})")
    if sim._udp is not None:
        (host, port), (_, src) = sim.udp_address, sim.udp_source_address
        to = "the sender's port" if args.udp_reply == "source" else f"port {args.udp_host_port}"
        print(f"udp {host}:{port} (answers from port {src} to {to})")
    if sim._tcp is not None:
        print("tcp {}:{} ({} client(s))".format(*sim.tcp_address, args.tcp_clients))
    if sim.pty_path is not None:
        print(f"pty {sim.pty_path}")
    print("ready; Ctrl-C stops", flush=True)
    if args.status:
        sim.every(args.status, lambda: print(f"status: {sim.status_line()}", flush=True))

    def stop(signum: int, frame: object) -> None:
        sim._stopping.set()

    signal.signal(signal.SIGINT, stop)
    signal.signal(signal.SIGTERM, stop)
    try:
        sim.serve_forever()
    finally:
        stats = sim._current_stats()
        sim.stop()
        print(f"stopped: {stats.line()}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
