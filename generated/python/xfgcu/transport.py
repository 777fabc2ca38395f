# Copied from runtime/python/xfgcu/transport.py by generator/ (make generate). Edit that file, not this copy.
# SPDX-License-Identifier: MIT OR Apache-2.0
"""Host-side links to a GCU: UDP, TCP client and serial (pyserial).

Hand-written runtime (runtime/python/xfgcu/transport.py, copied into the package with a banner),
for the generated codec. A link moves bytes only; framing is
xfgcu.StreamParser's job. The ports are the spec's (xfgcu.facts, erratum
E-UDP-PORT-ROLES): the GCU listens for UDP on UDP_GCU_PORT and sends from it to
UDP_HOST_PORT, so a host binds UDP_HOST_PORT and sends to the GCU's UDP_GCU_PORT; the
GCU is the TCP server on TCP_GCU_PORT.

pyserial is imported only when a serial link is opened, so the package still needs
nothing outside the standard library unless serial is used (`pip install pyserial`).
"""

from __future__ import annotations

import contextlib
import importlib
import ipaddress
import select
import socket
import threading
import time
from typing import Any

# The ports and the baud rate are the spec's (generated xfgcu.facts, see E-UDP-PORT-ROLES):
# the GCU listens for UDP on UDP_GCU_PORT and sends from it to UDP_HOST_PORT.
from .facts import DEFAULT_BAUDRATE as DEFAULT_BAUDRATE
from .facts import TCP_GCU_PORT as TCP_GCU_PORT
from .facts import UDP_GCU_PORT as UDP_GCU_PORT
from .facts import UDP_HOST_PORT as UDP_HOST_PORT


class LinkClosed(ConnectionError):
    """The link is gone: the TCP peer closed it, or the serial device went away."""


class LinkSetupError(OSError):
    """The link cannot be opened and trying again will not help (pyserial is missing)."""


class Link:
    """A byte link to one GCU. `recv` and `send` may be called from different threads."""

    name = "link"
    reconnectable = False
    """True if `open` may be called again after LinkClosed (TCP, serial)."""
    datagrams = False
    """True if each `recv` returns one datagram that holds whole packets only (UDP);
    False for a byte stream, whose packets may arrive in any number of pieces."""

    def open(self) -> None:
        """Open the link; OSError with the cause if it cannot be (LinkSetupError if it never can)."""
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


def check_port(port: object, what: str = "port", *, zero: bool = False) -> int:
    """`port` as an int in 1-65535 (0-65535 with `zero`, where 0 means any free port);
    ValueError otherwise."""
    low = 0 if zero else 1
    if isinstance(port, bool) or not isinstance(port, int) or not low <= port <= 65535:
        raise ValueError(f"{what} {port!r}: must be an integer in {low}-65535")
    return port


def check_host(host: object) -> str:
    """`host` as a name or address, not empty and without spaces; ValueError otherwise.
    (Whether it resolves is known only when the link opens: see `resolve`.)"""
    if not isinstance(host, str) or not host or any(c.isspace() for c in host):
        raise ValueError(f"host {host!r}: expected a host name or an IP address")
    if all(part.isdigit() for part in host.split(".")):  # dotted digits: an IPv4 address
        try:
            ipaddress.IPv4Address(host)
        except ValueError as exc:
            raise ValueError(f"host {host!r}: not an IPv4 address ({exc})") from None
    return host


def split_address(text: str, default_port: int) -> tuple[str, int]:
    """'host', 'host:port', ':port', '[v6]:port' or a bare IPv6 address -> (host, port);
    the host defaults to 127.0.0.1. ValueError names what is wrong."""
    if text.startswith("["):
        host, sep, rest = text[1:].partition("]")
        if not sep or (rest and not rest.startswith(":")):
            raise ValueError(f"{text!r}: expected [IPv6 address] or [IPv6 address]:port")
        port_text = rest[1:] if rest else None
    elif text.count(":") > 1:  # a bare IPv6 address: no port
        host, port_text = text, None
    else:
        host, sep, port_text = text.partition(":")
        if not sep:
            port_text = None
    if port_text is None:
        port = default_port
    elif not port_text.isdigit():
        raise ValueError(f"{text!r}: the port {port_text!r} must be a number")
    else:
        port = int(port_text)
    return check_host(host or "127.0.0.1"), check_port(port, f"{text!r}: port")


def resolve(host: str, port: int, kind: int = socket.SOCK_DGRAM) -> tuple[int, tuple[Any, ...]]:
    """(address family, socket address) of `host`, IPv4 first if it has both; OSError
    naming the host if it does not resolve. A numeric address never asks a name server."""
    try:
        infos = socket.getaddrinfo(host, port, type=kind)
    except (socket.gaierror, UnicodeError) as exc:
        reason = exc.strerror if isinstance(exc, socket.gaierror) else str(exc)
        raise OSError(f"cannot resolve host {host!r}: {reason}") from exc
    infos.sort(key=lambda info: info[0] != socket.AF_INET)  # stable: the resolver's order otherwise
    family, _, _, _, address = infos[0]
    return int(family), tuple(address)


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
    """UDP: packets go to the GCU's port (`UDP_GCU_PORT`) from `local_port`, by default
    `UDP_HOST_PORT`, the port a GCU sends to (0: any free port, for a GCU that answers to
    the sender's port). Each datagram that comes back holds whole packets. Answers are
    taken from any port of the GCU's address, and datagrams from other addresses are
    dropped and counted (`foreign`), unless `accept_any` (or the address is
    255.255.255.255). `source` is where the last accepted datagram came from."""

    datagrams = True

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = UDP_GCU_PORT,
        *,
        local_host: str = "",
        local_port: int = UDP_HOST_PORT,
        accept_any: bool = False,
    ) -> None:
        super().__init__()
        self.address = (check_host(host), check_port(port, "UDP port"))
        if local_host:
            check_host(local_host)
        self.local = (local_host, check_port(local_port, "local UDP port", zero=True))
        self.accept_any = accept_any or host == "255.255.255.255"
        self.source: tuple[str, int] | None = None
        self.foreign = 0
        """Datagrams dropped because they came from another address than the GCU's."""
        self.name = f"udp {host}:{port}"
        self._target: tuple[Any, ...] = self.address

    def open(self) -> None:
        family, target = resolve(*self.address, kind=socket.SOCK_DGRAM)
        sock = socket.socket(family, socket.SOCK_DGRAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
            sock.bind((self.local[0] or ("::" if family == socket.AF_INET6 else ""), self.local[1]))
        except OSError as exc:
            sock.close()
            raise OSError(f"cannot bind UDP port {self.local[1]}: {exc.strerror}") from exc
        with self._lock:
            self._sock = sock
            self._target = target

    @property
    def local_address(self) -> tuple[str, int]:
        name = self._socket().getsockname()
        return str(name[0]), int(name[1])

    def send(self, data: bytes) -> None:
        # ConnectionRefusedError: an ICMP port-unreachable for an earlier datagram; UDP goes on
        with contextlib.suppress(ConnectionRefusedError):
            self._socket().sendto(data, self._target)

    def recv(self, timeout: float) -> bytes:
        """The next datagram from the GCU's address within `timeout` (b"" if none)."""
        sock = self._socket()
        deadline = time.monotonic() + timeout
        while True:
            if not self._wait_readable(sock, max(0.0, deadline - time.monotonic())):
                return b""
            try:
                data, source = sock.recvfrom(65535)
            except (BlockingIOError, ConnectionRefusedError):
                return b""
            except OSError as exc:
                raise LinkClosed(f"{self.name}: {exc}") from exc
            if self.accept_any or source[0] == self._target[0]:
                self.source = (source[0], source[1])
                return data
            self.foreign += 1
            if time.monotonic() >= deadline:
                return b""


class TcpLink(_SocketLink):
    """TCP client to the GCU's server (`TCP_GCU_PORT`). The GCU takes one client at a time."""

    reconnectable = True

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = TCP_GCU_PORT,
        *,
        connect_timeout: float = 1.0,
    ) -> None:
        super().__init__()
        self.address = (check_host(host), check_port(port, "TCP port"))
        if not connect_timeout > 0:
            raise ValueError(f"connect_timeout {connect_timeout!r}: must be positive")
        self.connect_timeout = connect_timeout
        self.name = f"tcp {host}:{port}"

    def open(self) -> None:
        _, target = resolve(*self.address, kind=socket.SOCK_STREAM)
        try:
            sock = socket.create_connection(target[:2], timeout=self.connect_timeout)
        except ConnectionRefusedError as exc:
            raise ConnectionRefusedError(
                "connection refused (nothing listens on the port)"
            ) from exc
        except TimeoutError as exc:
            raise TimeoutError(f"no connection within {self.connect_timeout:g} s") from exc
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
        if not isinstance(device, str) or not device:
            raise ValueError(f"serial device {device!r}: expected a device path")
        if isinstance(baudrate, bool) or not isinstance(baudrate, int) or baudrate <= 0:
            raise ValueError(f"baud rate {baudrate!r}: must be a positive integer")
        self.device = device
        self.baudrate = baudrate
        self.name = f"serial {device} @ {baudrate}"
        self._port: Any = None
        self._lock = threading.Lock()

    def open(self) -> None:
        try:
            serial: Any = importlib.import_module("serial")
        except ImportError as exc:
            raise LinkSetupError("serial links need pyserial: pip install pyserial") from exc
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
