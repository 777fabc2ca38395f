"""Host-side links to a GCU: UDP, TCP client and serial (pyserial).

Hand-written runtime (templates/python/xfgcu/transport.py, copied into the package as is),
for the generated codec. A link moves bytes only; framing is
xfgcu.StreamParser's job. The ports are the document's (spec `transport`): the GCU
listens for UDP on 2338 and answers from 2337, and is the TCP server on 2332.

pyserial is imported only when a serial link is opened, so the package still needs
nothing outside the standard library unless serial is used (`pip install pyserial`).
"""

from __future__ import annotations

import contextlib
import importlib
import select
import socket
import threading
from typing import Any

# The ports and the baud rate are the spec's (generated xfgcu.facts, see E-UDP-PORT-ROLES):
# the GCU listens for UDP on UDP_GCU_PORT and sends from it to UDP_HOST_PORT.
from .facts import DEFAULT_BAUDRATE as DEFAULT_BAUDRATE
from .facts import TCP_GCU_PORT as TCP_GCU_PORT
from .facts import UDP_GCU_PORT as UDP_GCU_PORT
from .facts import UDP_HOST_PORT as UDP_HOST_PORT


class LinkClosed(ConnectionError):
    """The link is gone: the TCP peer closed it, or the serial device went away."""


class Link:
    """A byte link to one GCU. `recv` and `send` may be called from different threads."""

    name = "link"
    reconnectable = False
    """True if `open` may be called again after LinkClosed (TCP, serial)."""

    def open(self) -> None:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError

    def send(self, data: bytes) -> None:
        """Write one packet; raise LinkClosed (or OSError) if the link is down."""
        raise NotImplementedError

    def recv(self, timeout: float) -> bytes:
        """Bytes that arrived within `timeout` seconds (b"" if none); LinkClosed if gone."""
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name}>"


def split_address(text: str, default_port: int) -> tuple[str, int]:
    """'host', 'host:port' or ':port' -> (host, port); the host defaults to 127.0.0.1."""
    host, sep, port = text.rpartition(":")
    if not sep:
        return text or "127.0.0.1", default_port
    if not port.isdigit():
        raise ValueError(f"{text!r}: the port must be a number")
    return host.strip("[]") or "127.0.0.1", int(port)


class _SocketLink(Link):
    def __init__(self) -> None:
        self._sock: socket.socket | None = None
        self._lock = threading.Lock()

    def _socket(self) -> socket.socket:
        sock = self._sock
        if sock is None:
            raise LinkClosed(f"{self.name}: not open")
        return sock

    def _wait_readable(self, sock: socket.socket, timeout: float) -> bool:
        try:
            ready, _, _ = select.select([sock], [], [], timeout)
        except (OSError, ValueError) as exc:  # closed by another thread
            raise LinkClosed(f"{self.name}: closed") from exc
        return bool(ready)

    def close(self) -> None:
        with self._lock:
            sock, self._sock = self._sock, None
        if sock is not None:
            with contextlib.suppress(OSError):
                sock.shutdown(socket.SHUT_RDWR)
            sock.close()


class UdpLink(_SocketLink):
    """UDP: packets go to the GCU's port 2338; answers are taken from any port of any
    sender (a GCU answers from 2337). `source` is where the last datagram came from.
    Bind `local_port` (default: any free port) if the GCU answers to a fixed port."""

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = UDP_GCU_PORT,
        *,
        local_host: str = "",
        local_port: int = 0,
    ) -> None:
        super().__init__()
        self.address = (host, port)
        self.local = (local_host, local_port)
        self.source: tuple[str, int] | None = None
        self.name = f"udp {host}:{port}"

    def open(self) -> None:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
            sock.bind(self.local)
        except OSError:
            sock.close()
            raise
        with self._lock:
            self._sock = sock

    @property
    def local_address(self) -> tuple[str, int]:
        name: tuple[str, int] = self._socket().getsockname()
        return name

    def send(self, data: bytes) -> None:
        # ConnectionRefusedError: an ICMP port-unreachable for an earlier datagram; UDP goes on
        with contextlib.suppress(ConnectionRefusedError):
            self._socket().sendto(data, self.address)

    def recv(self, timeout: float) -> bytes:
        sock = self._socket()
        if not self._wait_readable(sock, timeout):
            return b""
        try:
            data, source = sock.recvfrom(65535)
        except (BlockingIOError, ConnectionRefusedError):
            return b""
        except OSError as exc:
            raise LinkClosed(f"{self.name}: {exc}") from exc
        self.source = (source[0], source[1])
        return data


class TcpLink(_SocketLink):
    """TCP client to the GCU's server (port 2332). The GCU takes one client at a time."""

    reconnectable = True

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = TCP_GCU_PORT,
        *,
        connect_timeout: float = 1.0,
    ) -> None:
        super().__init__()
        self.address = (host, port)
        self.connect_timeout = connect_timeout
        self.name = f"tcp {host}:{port}"

    def open(self) -> None:
        sock = socket.create_connection(self.address, timeout=self.connect_timeout)
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        sock.settimeout(1.0)  # bounds sendall; recv waits in select
        with self._lock:
            self._sock = sock

    def send(self, data: bytes) -> None:
        try:
            self._socket().sendall(data)
        except OSError as exc:
            raise LinkClosed(f"{self.name}: {exc}") from exc

    def recv(self, timeout: float) -> bytes:
        sock = self._socket()
        if not self._wait_readable(sock, timeout):
            return b""
        try:
            data = sock.recv(4096)
        except TimeoutError:
            return b""
        except OSError as exc:
            raise LinkClosed(f"{self.name}: {exc}") from exc
        if not data:
            raise LinkClosed(f"{self.name}: the GCU closed the connection")
        return data


class SerialLink(Link):
    """A UART (or the virtual GCU's pseudo-terminal) through pyserial: 8N1, no flow control."""

    reconnectable = True

    def __init__(self, device: str, baudrate: int = DEFAULT_BAUDRATE) -> None:
        self.device = device
        self.baudrate = baudrate
        self.name = f"serial {device} @ {baudrate}"
        self._port: Any = None
        self._lock = threading.Lock()

    def open(self) -> None:
        try:
            serial: Any = importlib.import_module("serial")
        except ImportError as exc:  # pragma: no cover - depends on the environment
            raise OSError("serial links need pyserial: pip install pyserial") from exc
        port = serial.Serial(self.device, self.baudrate, timeout=0.05, write_timeout=1.0)
        with self._lock:
            self._port = port

    def close(self) -> None:
        with self._lock:
            port, self._port = self._port, None
        if port is not None:
            with contextlib.suppress(OSError):
                port.close()

    def _current(self) -> Any:
        port = self._port
        if port is None:
            raise LinkClosed(f"{self.name}: not open")
        return port

    def send(self, data: bytes) -> None:
        try:
            self._current().write(data)
        except OSError as exc:  # serial.SerialException is an OSError
            raise LinkClosed(f"{self.name}: {exc}") from exc

    def recv(self, timeout: float) -> bytes:
        port = self._current()
        try:
            data = bytes(port.read(1))  # waits up to the port's timeout (0.05 s)
            if data:
                waiting = int(port.in_waiting)
                if waiting:
                    data += bytes(port.read(waiting))
        except (OSError, TypeError, AttributeError) as exc:
            raise LinkClosed(f"{self.name}: {exc}") from exc
        return data
