"""The virtual GCU: `python -m xfgcu.sim` serves a modelled pod over UDP, TCP and a pty.

Hand-written runtime (templates/python/xfgcu/sim.py, copied into the package as is); every
packet it reads or writes goes through the generated codec.

- UDP: listens on 2338 and answers from 2337 (the document's ports), to the address the
  host packet came from.
- TCP: a server on 2332 that takes one client at a time, as real pods do; a second
  client is accepted and closed at once.
- Serial: `--pty` opens a pseudo-terminal and prints its device path; open it with
  pyserial (any baud rate) as you would the pod's UART.

Q&A mode: each valid host packet gets one answer. Packets with a bad CRC are dropped
silently and counted (`SimStats.crc_errors`), as are CRC-valid packets the codec
rejects (`bad_packets`: parameters out of range, a GCU packet, protocol V0.1).
The pod is `xfgcu.pod.Pod` (see there for what is modelled). Each host link has its
own execute-once state. Faults can be injected into the answers: drop, delay,
corrupt (one byte changed) or split (two writes, or two datagrams), each at a rate,
from a seeded random generator.

In Python: `with Simulator(PodCode.D_90AI, udp_port=0, tcp_port=0).start() as sim:`
binds free ports (see `sim.udp_address`, `sim.tcp_address`) and runs in a thread.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import dataclasses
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
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from .codec import decode, encode
from .errors import BadCrc, DecodeError
from .pod import Pod, Profile, Session
from .stream import StreamParser
from .transport import TCP_GCU_PORT, UDP_GCU_PORT, UDP_GCU_SOURCE_PORT
from .v0_2 import HostPacket
from .v0_2.commands import Command, Feedback
from .v0_2.enums import MODEL_NAMES, PodCode

T = TypeVar("T")
_STREAM_IDLE_S = 0.1  # a partial packet this old on a stream link is given up (bus idle)
_SPLIT_GAP_S = 0.002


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
        if self.delay_s < 0:
            raise ValueError("delay_s must not be negative")


@dataclass
class SimStats:
    """What the virtual GCU saw and did."""

    received: int = 0
    """Valid host packets."""
    answered: int = 0
    """Answers produced (before fault injection)."""
    sent: int = 0
    """Answers written."""
    crc_errors: int = 0
    """Packets dropped for a bad CRC."""
    bad_packets: int = 0
    """CRC-valid packets dropped: rejected by the codec, not from a host, or not protocol V0.2."""
    executed: int = 0
    """Commands executed (not counting repeats the execute-once rule suppressed)."""
    repeats: int = 0
    """Packets whose command repeated the previous order and so was not executed again."""
    dropped: int = 0
    delayed: int = 0
    corrupted: int = 0
    split: int = 0
    tcp_clients: int = 0
    tcp_refused: int = 0
    internal_errors: int = 0
    """Exceptions inside the simulator (printed to stderr); 0 unless there is a bug."""


@dataclass
class _Peer:
    kind: str
    write: Callable[[bytes], None]
    stream: bool
    session: Session = field(default_factory=Session)
    parser: StreamParser = field(default_factory=StreamParser)
    last_data: float = 0.0
    closed: bool = False


def parse_model(text: str) -> int:
    """A pod code from its number, its model name (D-90AI) or its enum name (D_90AI)."""
    if text.isdigit():
        return int(text)
    wanted = text.upper().replace("-", "_").replace("(", "_").replace(")", "")
    for code, name in MODEL_NAMES.items():
        if name.upper() == text.upper() or PodCode(code).name == wanted:
            return code
    raise ValueError(f"unknown model {text!r}; `python -m xfgcu.sim --list-models` lists them")


class Simulator:
    """A virtual GCU serving one modelled pod. Ports 0 pick free ports; None disables a server."""

    def __init__(
        self,
        model: int = PodCode.D_90AI,
        *,
        host: str = "127.0.0.1",
        udp_port: int | None = UDP_GCU_PORT,
        udp_source_port: int = UDP_GCU_SOURCE_PORT,
        tcp_port: int | None = TCP_GCU_PORT,
        pty: bool = False,
        faults: Faults | None = None,
        profile: Profile | None = None,
        on_execute: Callable[[Command, Feedback], None] | None = None,
    ) -> None:
        self.pod = Pod(model, profile=profile, on_execute=self._executed)
        self.host = host
        self.stats = SimStats()
        self._on_execute = on_execute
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
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None
        self._paused = False
        self._udp: socket.socket | None = None
        self._udp_src: socket.socket | None = None
        self._udp_peers: dict[tuple[str, int], _Peer] = {}
        self._tcp: socket.socket | None = None
        self._tcp_client: tuple[socket.socket, _Peer] | None = None
        self._pty: tuple[int, int] | None = None
        self._pty_peer: _Peer | None = None
        self.pty_path: str | None = None
        self._bound = False

    # ---- life cycle --------------------------------------------------------------------

    def bind(self) -> Simulator:
        """Open the servers (without serving yet)."""
        if self._bound:
            return self
        udp_port, src_port, tcp_port, pty = self._want
        self._sel.register(self._wake_r, selectors.EVENT_READ, self._on_wake)
        if udp_port is not None:
            self._udp = _udp_socket(self.host, udp_port)
            if src_port and src_port == udp_port:
                self._udp_src = self._udp
            else:
                self._udp_src = _udp_socket(self.host, src_port)
            self._sel.register(self._udp, selectors.EVENT_READ, self._on_udp)
        if tcp_port is not None:
            srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            srv.bind((self.host, tcp_port))
            srv.listen(4)
            srv.setblocking(False)
            self._tcp = srv
            self._sel.register(srv, selectors.EVENT_READ, self._on_accept)
        if pty:
            self._open_pty()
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
        """Where the GCU listens for UDP (port 2338 by default)."""
        assert self._udp is not None, "UDP is disabled"
        return _name(self._udp)

    @property
    def udp_source_address(self) -> tuple[str, int]:
        """Where the GCU's UDP answers come from (port 2337 by default)."""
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
        """Close the TCP client's connection, as a pod that lost it; True if there was one."""
        return self.call(self._drop_tcp)

    def snapshot(self) -> SimStats:
        """A copy of the counters."""
        return self.call(lambda: dataclasses.replace(self.stats))

    # ---- the loop ----------------------------------------------------------------------

    def _loop(self) -> None:
        while not self._stopping.is_set():
            now = time.monotonic()
            timeout = 0.05
            if self._timers:
                timeout = max(0.0, min(timeout, self._timers[0][0] - now))
            handlers: list[Callable[[], None]] = [key.data for key, _ in self._sel.select(timeout)]
            now = time.monotonic()
            while self._timers and self._timers[0][0] <= now:
                handlers.append(heapq.heappop(self._timers)[2])
            with self._calls_lock:
                handlers += self._calls
                self._calls = []
            handlers.append(functools.partial(self._flush_idle_streams, now))
            for handler in handlers:
                try:
                    handler()
                except Exception:  # a bug must not silence the GCU: report it, go on
                    self.stats.internal_errors += 1
                    traceback.print_exc()

    def _wake(self) -> None:
        with contextlib.suppress(OSError):
            self._wake_w.send(b"x")

    def _on_wake(self) -> None:
        try:
            while self._wake_r.recv(4096):
                pass
        except (BlockingIOError, OSError):
            pass

    def _later(self, delay: float, fn: Callable[[], None]) -> None:
        heapq.heappush(self._timers, (time.monotonic() + delay, next(self._seq), fn))

    # ---- UDP ---------------------------------------------------------------------------

    def _on_udp(self) -> None:
        assert self._udp is not None and self._udp_src is not None
        try:
            data, addr = self._udp.recvfrom(65535)
        except OSError:
            return
        peer = self._udp_peers.get(addr)
        if peer is None:
            src = self._udp_src

            def write(packet: bytes, addr: tuple[str, int] = addr) -> None:
                src.sendto(packet, addr)

            peer = self._udp_peers[addr] = _Peer("udp", write, stream=False)
        try:
            packet = decode(data)
        except BadCrc:
            self.stats.crc_errors += 1
            return
        except DecodeError:
            self.stats.bad_packets += 1
            return
        self._packet(peer, packet)

    # ---- TCP ---------------------------------------------------------------------------

    def _on_accept(self) -> None:
        assert self._tcp is not None
        try:
            conn, _ = self._tcp.accept()
        except OSError:
            return
        if self._tcp_client is not None:  # one client at a time
            self.stats.tcp_refused += 1
            conn.close()
            return
        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        conn.settimeout(1.0)

        def write(packet: bytes) -> None:
            conn.sendall(packet)

        peer = _Peer("tcp", write, stream=True)
        self._tcp_client = (conn, peer)
        self.stats.tcp_clients += 1
        self._sel.register(conn, selectors.EVENT_READ, lambda: self._on_tcp_data(conn, peer))

    def _on_tcp_data(self, conn: socket.socket, peer: _Peer) -> None:
        try:
            data = conn.recv(4096)
        except (TimeoutError, BlockingIOError):
            return
        except OSError:
            data = b""
        if not data:
            self._close_tcp(conn, peer)
            return
        self._stream_data(peer, data)

    def _close_tcp(self, conn: socket.socket, peer: _Peer) -> None:
        peer.closed = True
        with contextlib.suppress(KeyError, ValueError):
            self._sel.unregister(conn)
        with contextlib.suppress(OSError):
            conn.shutdown(socket.SHUT_RDWR)
        conn.close()
        if self._tcp_client is not None and self._tcp_client[0] is conn:
            self._tcp_client = None

    def _drop_tcp(self) -> bool:
        if self._tcp_client is None:
            return False
        self._close_tcp(*self._tcp_client)
        return True

    # ---- pty ---------------------------------------------------------------------------

    def _open_pty(self) -> None:
        if not hasattr(os, "openpty"):
            raise OSError("--pty needs a POSIX system (os.openpty)")
        import tty

        master, slave = os.openpty()
        tty.setraw(slave)  # no echo, no line discipline: bytes pass as they are
        os.set_blocking(master, False)
        self._pty = (master, slave)  # holding the slave open keeps the master readable
        self.pty_path = os.ttyname(slave)

        def write(packet: bytes) -> None:
            with contextlib.suppress(OSError):  # nobody reading: lost, as on a real UART
                os.write(master, packet)

        self._pty_peer = _Peer("pty", write, stream=True)
        self._sel.register(master, selectors.EVENT_READ, self._on_pty)

    def _on_pty(self) -> None:
        assert self._pty is not None and self._pty_peer is not None
        try:
            data = os.read(self._pty[0], 4096)
        except (BlockingIOError, OSError):
            return
        if data:
            self._stream_data(self._pty_peer, data)

    # ---- packets -----------------------------------------------------------------------

    def _stream_data(self, peer: _Peer, data: bytes) -> None:
        peer.last_data = time.monotonic()
        parser = peer.parser
        before = parser.crc_errors
        frames = parser.feed(data)
        self.stats.crc_errors += parser.crc_errors - before
        self._frames(peer, frames)

    def _flush_idle_streams(self, now: float) -> None:
        peers = [p for p in (self._pty_peer,) if p is not None]
        if self._tcp_client is not None:
            peers.append(self._tcp_client[1])
        for peer in peers:
            if peer.parser.pending and now - peer.last_data > _STREAM_IDLE_S:
                before = peer.parser.crc_errors
                frames = peer.parser.finish()
                self.stats.crc_errors += peer.parser.crc_errors - before
                self._frames(peer, frames)

    def _frames(self, peer: _Peer, frames: list[bytes]) -> None:
        for frame in frames:
            try:
                packet = decode(frame)
            except DecodeError:
                self.stats.bad_packets += 1
                continue
            self._packet(peer, packet)

    def _packet(self, peer: _Peer, packet: Any) -> None:
        if not isinstance(packet, HostPacket):  # a GCU packet, or protocol V0.1
            self.stats.bad_packets += 1
            return
        self.stats.received += 1
        if self._paused:
            return
        session = peer.session
        executed, repeats = session.executed, session.repeats
        answer = self.pod.handle(packet, time.monotonic(), session)
        self.stats.executed += session.executed - executed
        self.stats.repeats += session.repeats - repeats
        self.stats.answered += 1
        self._emit(peer, encode(answer))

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
        for i, part in enumerate(parts):
            when = delay + i * _SPLIT_GAP_S
            if when:
                self._later(when, functools.partial(self._write, peer, part))
            else:
                self._write(peer, part)
        self.stats.sent += 1

    def _write(self, peer: _Peer, data: bytes) -> None:
        if peer.closed:
            return
        with contextlib.suppress(OSError):
            peer.write(data)

    def _close_all(self) -> None:
        if self._tcp_client is not None:
            self._close_tcp(*self._tcp_client)
        for sock in {self._udp, self._udp_src, self._tcp}:
            if sock is not None:
                sock.close()
        if self._pty is not None:
            for fd in self._pty:
                with contextlib.suppress(OSError):
                    os.close(fd)
            self._pty = None
        self._sel.close()
        self._wake_r.close()
        self._wake_w.close()


def _udp_socket(host: str, port: int) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind((host, port))
    sock.setblocking(False)
    return sock


def _name(sock: socket.socket) -> tuple[str, int]:
    host, port = sock.getsockname()[:2]
    return str(host), int(port)


# ---- command line ----------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m xfgcu.sim",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
        description="A virtual GCU: a modelled XF camera pod that answers the GCU Private "
        "Protocol over UDP (listens on 2338, answers from 2337), TCP (server on 2332) and, "
        "with --pty, a pseudo-terminal. Port 0 picks a free port. Stop it with Ctrl-C.",
    )
    parser.add_argument(
        "--model",
        default="D-90AI",
        help="the pod: a model name (D-90AI), its enum name (D_90AI) or its pod code (41)",
    )
    parser.add_argument("--list-models", action="store_true", help="list the pod codes, exit")
    parser.add_argument("--host", default="127.0.0.1", help="address to serve on")
    parser.add_argument("--udp-port", type=int, default=UDP_GCU_PORT, help="UDP listen port")
    src = UDP_GCU_SOURCE_PORT
    parser.add_argument("--udp-source-port", type=int, default=src, help="UDP port of the answers")
    parser.add_argument("--tcp-port", type=int, default=TCP_GCU_PORT, help="TCP server port")
    parser.add_argument("--no-udp", action="store_true", help="do not serve UDP")
    parser.add_argument("--no-tcp", action="store_true", help="do not serve TCP")
    parser.add_argument("--pty", action="store_true", help="open a pseudo-terminal, print its path")
    faults = parser.add_argument_group("fault injection (rates are probabilities per answer)")
    faults.add_argument("--drop", type=float, default=0.0, metavar="RATE", help="drop answers")
    faults.add_argument("--delay", type=float, default=0.0, metavar="RATE", help="delay answers")
    faults.add_argument("--delay-s", type=float, default=0.05, metavar="S", help="the delay")
    faults.add_argument("--corrupt", type=float, default=0.0, metavar="RATE", help="change a byte")
    faults.add_argument("--split", type=float, default=0.0, metavar="RATE", help="send in 2 parts")
    faults.add_argument("--seed", type=int, default=None, help="seed of the fault generator")
    parser.add_argument("-v", "--verbose", action="store_true", help="print each command executed")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.list_models:
        for code, name in MODEL_NAMES.items():
            print(f"{code:3d}  {name:<12} {PodCode(code).name}")
        return 0
    try:
        model = parse_model(args.model)
        faults = Faults(args.drop, args.delay, args.delay_s, args.corrupt, args.split, args.seed)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2

    def log(command: Command, feedback: Feedback) -> None:
        state = feedback.state_name or f"state {feedback.state}"
        print(f"executed {command} -> {state}", flush=True)

    sim = Simulator(
        model,
        host=args.host,
        udp_port=None if args.no_udp else args.udp_port,
        udp_source_port=args.udp_source_port,
        tcp_port=None if args.no_tcp else args.tcp_port,
        pty=args.pty,
        faults=faults,
        on_execute=log if args.verbose else None,
    )
    try:
        sim.bind()
    except OSError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    profile = sim.pod.profile
    print(f"virtual GCU: {profile.name} (pod code {profile.code})")
    if sim._udp is not None:
        (host, port), (_, src) = sim.udp_address, sim.udp_source_address
        print(f"udp {host}:{port} (answers from port {src})")
    if sim._tcp is not None:
        print("tcp {}:{}".format(*sim.tcp_address))
    if sim.pty_path is not None:
        print(f"pty {sim.pty_path}")
    print("ready; Ctrl-C stops", flush=True)

    def stop(signum: int, frame: object) -> None:
        sim._stopping.set()

    signal.signal(signal.SIGINT, stop)
    signal.signal(signal.SIGTERM, stop)
    try:
        sim.serve_forever()
    finally:
        sim.stop()
        s = sim.stats
        counts = f"{s.received} packets, {s.answered} answers, {s.executed} commands"
        print(f"stopped: {counts}, {s.crc_errors} bad CRC, {s.bad_packets} rejected", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
