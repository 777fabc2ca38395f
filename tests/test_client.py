"""The host client (xfgcu.client) against hostile or broken peers, on loopback.

Each peer here is a small stub server (a thread with one socket), so that a test can
make it misbehave exactly: accept and close at once, answer with bad CRCs, echo host
packets, split an answer over two datagrams, or inject answers from another loopback
address. Every wait is bounded (WAIT), and every stub stops with its test.
"""

from __future__ import annotations

import contextlib
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from xfgcu import Feedback, GcuPacket, HeadLock, HostMain, HostSub, decode, encode, facts
from xfgcu.client import Client, CommandTimeout, GcuTimeout
from xfgcu.gpstime import gpst2time
from xfgcu.sim import Simulator
from xfgcu.transport import LinkSetupError, UdpLink

WAIT = 5.0  # upper bound of every wait; the tests normally take a fraction of it

OK = encode(GcuPacket(feedback=Feedback(order=HeadLock.ORDER, state=0x00)))
"""A GCU answer: head lock, execution state success."""
FAIL = encode(GcuPacket(feedback=Feedback(order=HeadLock.ORDER, state=0x01)))
"""A GCU answer: head lock, execution state fail."""


def free_port(kind: int = socket.SOCK_STREAM) -> int:
    """A loopback port nothing listens on (bound, then released)."""
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


class UdpStub:
    """A UDP 'GCU' on `host`: `respond(datagram)` gives the datagrams to send back."""

    def __init__(self, respond: Callable[[bytes], list[bytes]], host: str = "127.0.0.1") -> None:
        self.sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((host, 0))
        self.sock.settimeout(0.05)
        self.address: tuple[str, int] = self.sock.getsockname()[:2]
        self.respond = respond
        self.received = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> UdpStub:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(WAIT)
        self.sock.close()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                data, peer = self.sock.recvfrom(65535)
            except TimeoutError:
                continue
            self.received += 1
            for answer in self.respond(data):
                self.sock.sendto(answer, peer)


class AcceptAndClose:
    """A TCP 'GCU' that accepts every connection, sends `greeting` and closes it at once;
    counts them."""

    def __init__(self, greeting: bytes = b"") -> None:
        self.greeting = greeting
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(64)
        self.sock.settimeout(0.05)
        self.address: tuple[str, int] = self.sock.getsockname()
        self.accepted: list[float] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> AcceptAndClose:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(WAIT)
        self.sock.close()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = self.sock.accept()
            except TimeoutError:
                continue
            self.accepted.append(time.monotonic())
            with contextlib.suppress(OSError):
                conn.sendall(self.greeting)
            conn.close()


@pytest.fixture
def clients() -> Iterator[list[Client]]:
    made: list[Client] = []
    yield made
    for client in made:
        client.close()


# ---- 1. a link that cannot be opened says why ---------------------------------------------


def test_serial_without_pyserial_raises_the_transports_message(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "serial", None)  # `import serial` now raises ImportError
    client = Client.serial("/dev/ttyUSB-none", timeout=0.2)
    with pytest.raises(LinkSetupError, match="serial links need pyserial"):
        client.start()
    client.close()


def test_a_missing_serial_device_is_named_in_the_timeout(clients: list[Client]) -> None:
    pytest.importorskip("serial")
    client = Client.serial("/dev/xfgcu-no-such-device", timeout=0.3, reconnect_s=0.05)
    clients.append(client.start())
    with pytest.raises(CommandTimeout, match="the link is down .*xfgcu-no-such-device") as info:
        client.send(HeadLock())
    assert "No such file" in str(info.value)
    assert client.link_error is not None and client.stats.link_failures >= 1


def test_a_refused_tcp_port_is_named_in_the_timeout(clients: list[Client]) -> None:
    client = Client.tcp("127.0.0.1", free_port(), timeout=0.3, reconnect_s=0.05)
    clients.append(client.start())
    with pytest.raises(CommandTimeout, match="the link is down .*connection refused"):
        client.send(HeadLock())
    with pytest.raises(GcuTimeout, match="connection refused"):
        client.wait_state(timeout=0.1)


def _unresolvable(monkeypatch: pytest.MonkeyPatch, name: str) -> None:
    """`name` does not resolve (without asking a name server: loopback only)."""
    real = socket.getaddrinfo

    def fake(host: Any, *args: Any, **kw: Any) -> Any:
        if host == name:
            raise socket.gaierror(socket.EAI_NONAME, "Name or service not known")
        return real(host, *args, **kw)

    monkeypatch.setattr(socket, "getaddrinfo", fake)


def test_an_unresolvable_host_is_named(monkeypatch: pytest.MonkeyPatch, clients: list[Client]) -> None:
    _unresolvable(monkeypatch, "gcu.invalid")
    with pytest.raises(OSError, match="cannot resolve host 'gcu.invalid'"):
        Client.udp("gcu.invalid", local_port=0).start()
    client = Client.tcp("gcu.invalid", timeout=0.3, reconnect_s=0.05)
    clients.append(client.start())  # TCP is retried in the background: the name may appear
    with pytest.raises(CommandTimeout, match="cannot resolve host 'gcu.invalid'"):
        client.send(HeadLock())


# ---- 2. reconnecting backs off -------------------------------------------------------------


def test_a_gcu_that_accepts_and_closes_is_not_hammered(clients: list[Client]) -> None:
    with AcceptAndClose() as gcu:
        client = Client.tcp(*gcu.address, timeout=0.5, reconnect_s=0.05, reconnect_max_s=0.4)
        clients.append(client.start())
        time.sleep(1.5)
        client.close()
        accepts = len(gcu.accepted)
    # waits 0.05, 0.1, 0.2, 0.4, 0.4, ...: about 6 connections in 1.5 s (before: thousands)
    assert 3 <= accepts <= 10, gcu.accepted
    assert "the GCU closed the connection" in str(client.link_error)
    assert client.stats.link_failures >= accepts - 1


def test_the_backoff_is_capped(clients: list[Client]) -> None:
    with AcceptAndClose() as gcu:
        client = Client.tcp(*gcu.address, timeout=0.5, reconnect_s=0.02, reconnect_max_s=0.1)
        clients.append(client.start())
        time.sleep(1.5)
        client.close()
        times = list(gcu.accepted)
    # capped at 0.1 s: about 17 connections in 1.5 s; doubling without a cap gives 7
    assert 10 <= len(times) <= 30, times
    assert client.backoff_s() == 0.1


def test_a_gcu_that_answers_once_and_closes_is_not_hammered(clients: list[Client]) -> None:
    with AcceptAndClose(greeting=OK) as gcu:
        client = Client.tcp(*gcu.address, timeout=0.5, reconnect_s=0.1, reconnect_max_s=0.4)
        clients.append(client.start())
        time.sleep(1.0)
        client.close()
        accepts = len(gcu.accepted)
    # an answer resets the wait to reconnect_s, not to nothing: at most about 10 in 1 s
    assert 3 <= accepts <= 12, gcu.accepted
    assert client.stats.received >= 3 and client.stats.reconnects >= 2


def test_a_taken_tcp_slot_is_retried_with_backoff(clients: list[Client]) -> None:
    with Simulator(udp_port=None, tcp_port=0).start() as sim:
        first = Client.tcp(*sim.tcp_address, rate_hz=50.0, timeout=WAIT)
        clients.append(first.start())
        first.wait_state()
        second = Client.tcp(*sim.tcp_address, timeout=0.3, reconnect_s=0.05, reconnect_max_s=0.4)
        clients.append(second.start())
        with pytest.raises(CommandTimeout, match="closed the connection"):
            second.send(HeadLock())
        time.sleep(1.0)
        second.close()
        refused = sim.snapshot().tcp_refused
    assert 3 <= refused <= 10, refused


# ---- 3. a timeout says what came instead ---------------------------------------------------


def _bad_crc(packet: bytes) -> bytes:
    return packet[:-1] + bytes([packet[-1] ^ 0xFF])


def test_a_timeout_says_what_was_received_instead(clients: list[Client]) -> None:
    garbage = bytes(range(1, 41))  # no header byte pair in it

    def hostile(data: bytes) -> list[bytes]:
        return [_bad_crc(OK), data, garbage]  # a bad CRC, the host packet echoed, 40 stray bytes

    with UdpStub(hostile) as gcu:
        client = Client.udp(*gcu.address, local_port=0, rate_hz=50.0, timeout=0.4)
        clients.append(client.start())
        with pytest.raises(CommandTimeout) as info:
            client.send(HeadLock())
        message = str(info.value)
        assert "not answering" not in message
        assert "no valid answer (no answer yet), but received" in message
        for what in ("packets with a bad CRC", "host-direction packets", "bytes outside valid packets"):
            assert what in message, message
        with pytest.raises(GcuTimeout, match="packets with a bad CRC") as waited:
            client.wait_state(timeout=0.2)
        assert "not answering" not in str(waited.value)
    s = client.stats
    assert s.crc_errors > 0 and s.host_packets > 0 and s.stray_bytes >= 40 and s.received == 0


def test_a_silent_gcu_still_reads_not_answering(clients: list[Client]) -> None:
    with UdpStub(lambda data: []) as gcu:
        client = Client.udp(*gcu.address, local_port=0, rate_hz=50.0, timeout=0.3)
        clients.append(client.start())
        with pytest.raises(CommandTimeout, match=r"the GCU is not answering \(no answer yet\)"):
            client.send(HeadLock())
        assert gcu.received > 0


def test_tcp_garbage_is_reported(clients: list[Client]) -> None:
    server = socket.create_server(("127.0.0.1", 0))
    server.settimeout(WAIT)

    def serve() -> None:
        conn, _ = server.accept()
        with conn:
            for _ in range(20):  # bounded: 20 chunks of noise, 0.02 s apart
                conn.sendall(b"\x8a\x5e" + bytes(200))  # a header, then an impossible length
                time.sleep(0.02)
            time.sleep(1.0)

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    try:
        client = Client.tcp(*server.getsockname(), rate_hz=50.0, timeout=0.4)
        clients.append(client.start())
        with pytest.raises(CommandTimeout, match="bytes outside valid packets"):
            client.send(HeadLock())
    finally:
        thread.join(WAIT)
        server.close()


# ---- 4. UDP is a datagram link -------------------------------------------------------------


def test_an_answer_split_over_two_datagrams_is_not_joined(clients: list[Client]) -> None:
    with UdpStub(lambda data: [OK[:40], OK[40:]]) as gcu:
        client = Client.udp(*gcu.address, local_port=0, rate_hz=50.0, timeout=0.4)
        clients.append(client.start())
        with pytest.raises(GcuTimeout, match=r"incomplete packets \(cut off by the end of a datagram"):
            client.wait_state()
        assert client.state is None and client.stats.received == 0
        assert client.stats.incomplete >= 1 and client.stats.stray_bytes >= len(OK)


def test_a_datagram_may_hold_several_packets(clients: list[Client]) -> None:
    answered = threading.Event()

    def twice_once(data: bytes) -> list[bytes]:
        if answered.is_set():
            return []
        answered.set()
        return [OK + OK]

    with UdpStub(twice_once) as gcu:
        client = Client.udp(*gcu.address, local_port=0, rate_hz=50.0, timeout=WAIT)
        clients.append(client.start())
        assert client.wait_for(lambda s: s.seq == 2).seq == 2
        assert client.stats.received == 2 and client.stats.stray_bytes == 0


# ---- 5. arguments are checked up front ---------------------------------------------------


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Client.udp(port=99999), "UDP port 99999"),
        (lambda: Client.udp(port=0), "UDP port 0"),
        (lambda: Client.udp(local_port=70000), "local UDP port 70000"),
        (lambda: Client.udp(local_port=-1), "local UDP port -1"),
        (lambda: Client.tcp(port=-1), "TCP port -1"),
        (lambda: Client.udp("bad host"), "host 'bad host'"),
        (lambda: Client.udp(""), "host ''"),
        (lambda: Client.tcp("999.1.1.1"), "not an IPv4 address"),
        (lambda: Client.serial(""), "serial device"),
        (lambda: Client.serial("/dev/ttyS0", baudrate=0), "baud rate 0"),
        (lambda: Client.udp(rate_hz=0), "rate_hz 0"),
        (lambda: Client.udp(rate_hz=-5), "rate_hz -5"),
        (lambda: Client.udp(rate_hz=float("nan")), "rate_hz nan"),
        (lambda: Client.udp(timeout=0), "timeout 0"),
        (lambda: Client.udp(reconnect_s=1.0, reconnect_max_s=0.5), "reconnect_max_s"),
        (lambda: Client.udp(sub_request=256), "256"),
    ],
)
def test_bad_arguments_are_refused_at_once(make: Callable[[], Client], message: str) -> None:
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        make()


def test_bad_inputs_are_refused() -> None:
    client = Client.udp()
    for bad in ({"roll_deg": float("nan")}, {"vel_mps": (0.0, float("inf"), 0.0)}):
        with pytest.raises(ValueError, match="finite"):
            client.set_carrier(**bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="lat_deg"):
        client.set_gnss(lat_deg=float("nan"), lon_deg=0.0, alt_m=0.0)
    with pytest.raises(ValueError, match="pitch_dps"):
        client.set_rates(pitch_dps=float("inf"))


# ---- 6. UDP answers come from the GCU's address ------------------------------------------


def _inject(target: tuple[str, int], stop: threading.Event, source: str = "127.0.0.2") -> threading.Thread:
    """An injector on another loopback address: forged 'fail' answers, 4 every 5 ms."""

    def run() -> None:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.bind((source, 0))
            for _ in range(2000):  # bounded: 10 s at most
                if stop.is_set():
                    return
                for _ in range(4):
                    s.sendto(FAIL, target)
                time.sleep(0.005)

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    return thread


NULL_ANSWER = encode(GcuPacket())
"""A GCU answer to a null command."""


def _late_gcu(data: bytes) -> list[bytes]:
    """A GCU that answers each host packet 30 ms late (so an injector has time to strike):
    head lock with success, anything else as a null command."""
    time.sleep(0.03)
    packet = decode(data)
    return [OK if getattr(packet, "command", None) == HeadLock() else NULL_ANSWER]


def test_answers_from_another_address_are_dropped(clients: list[Client]) -> None:
    with UdpStub(_late_gcu) as gcu:
        client = Client.udp(*gcu.address, local_port=0, rate_hz=20.0, timeout=WAIT)
        clients.append(client.start())
        client.wait_state()
        stop = threading.Event()
        injector = _inject(client.link.local_address, stop)  # type: ignore[attr-defined]
        try:
            deadline = time.monotonic() + WAIT
            while client.stats.foreign_datagrams < 20 and time.monotonic() < deadline:
                time.sleep(0.01)
            results = [client.send(HeadLock()).state_name for _ in range(10)]
            assert results == ["success"] * 10  # never the injected 'fail'
        finally:
            stop.set()
            injector.join(WAIT)
        assert client.stats.foreign_datagrams >= 20
        assert isinstance(client.link, UdpLink) and client.link.source == gcu.address


def test_accept_any_takes_answers_from_any_address(clients: list[Client]) -> None:
    with UdpStub(lambda data: []) as silent:  # the GCU's address answers nothing
        client = Client.udp(*silent.address, local_port=0, rate_hz=50.0, timeout=WAIT, accept_any=True)
        clients.append(client.start())
        stop = threading.Event()
        injector = _inject(client.link.local_address, stop)  # type: ignore[attr-defined]
        try:
            result = client.send(HeadLock())
        finally:
            stop.set()
            injector.join(WAIT)
        assert result.state_name == "fail"
        assert client.link.source is not None and client.link.source[0] == "127.0.0.2"  # type: ignore[attr-defined]


def test_the_drop_is_named_in_the_timeout(clients: list[Client]) -> None:
    with UdpStub(lambda data: []) as silent:
        client = Client.udp(*silent.address, local_port=0, rate_hz=50.0, timeout=0.5)
        clients.append(client.start())
        stop = threading.Event()
        injector = _inject(client.link.local_address, stop)  # type: ignore[attr-defined]
        try:
            with pytest.raises(CommandTimeout, match="from other addresses .*accept_any"):
                client.send(HeadLock())
        finally:
            stop.set()
            injector.join(WAIT)


# ---- 7. the scales and ranges are the codec's ----------------------------------------------


def _first_packet(setup: Callable[[Client], None], **kw: Any) -> bytes:
    """The first host packet a client sends after `setup` (captured on a UDP socket)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as capture:
        capture.bind(("127.0.0.1", 0))
        capture.settimeout(WAIT)
        client = Client.udp(*capture.getsockname(), local_port=0, **kw)
        setup(client)
        client.start()
        try:
            data, _ = capture.recvfrom(1024)
        finally:
            client.close()
    return data


APPENDIX_1 = bytes.fromhex(
    "a8e5480002000064009cff0594fb6500c05d700090ff70004008c0f74008010000000000000124f2df65"
    "16eeaa16a3a0000013b00c0615e608582f00000000000000000000005d1b"
)
"""The document's Appendix 1 host packet (CRC 5D1B checks; conformance/vectors/packets.yaml)."""


def test_the_document_example_from_its_stated_values() -> None:
    """The client, given Appendix 1's 'original data' column, sends Appendix 1's bytes."""

    def setup(client: Client) -> None:
        client.set_control(0, 100, -100)
        client.set_carrier(
            roll_deg=-11.3213,
            pitch_deg=1.01,
            yaw_deg=240.0,
            accel_mps2=(1.123, -1.123, 1.123),
            # the table's 21.123 m/s gives 2112 only at 0.01 m/s; the bytes are 211.2 m/s at the
            # spec's 0.1 m/s (erratum E-CARRIER-VELOCITY-RESOLUTION)
            vel_mps=(211.2, -211.2, 211.2),
        )
        client.set_gnss(
            lat_deg=38.030082231,
            lon_deg=170.917533212,
            alt_m=41.1231,
            satellites=19,
            relative_height_m=12.12,  # the caption says 112.12 m: E-RELATIVE-HEIGHT-CAPTION
            gps_time_s=gpst2time(2278, 352718),  # GNSS week 2278, 352718000 ms
        )

    assert _first_packet(setup).hex() == APPENDIX_1.hex()


def _sent(setup: Callable[[Client], None]) -> Any:
    packet = decode(_first_packet(setup))
    return packet


def test_ranges_come_from_the_codecs_fields(monkeypatch: pytest.MonkeyPatch) -> None:
    """Narrow a documented range in the codec's FIELDS table: the client clamps to it."""
    fields = tuple((n, k, t, s, u, ((-4500, 4500),) if n == "carrier_pitch" else r) for n, k, t, s, u, r in HostMain.FIELDS)
    monkeypatch.setattr(HostMain, "FIELDS", fields)
    sub_fields = tuple((n, k, t, s, u, ((0, 50),) if n == "satellites" else r) for n, k, t, s, u, r in HostSub.FIELDS)
    monkeypatch.setattr(HostSub, "FIELDS", sub_fields)

    def setup(client: Client) -> None:
        client.set_carrier(pitch_deg=80.0, roll_deg=190.0, yaw_deg=-10.0)
        client.set_gnss(lat_deg=91.0, lon_deg=-181.0, alt_m=0.0, satellites=99, gps_time_s=gpst2time(2278, 0))

    packet = _sent(setup)
    assert packet.main.carrier_pitch == 4500  # not 8000: the range is the codec's
    assert packet.main.carrier_roll == -17000 and packet.main.carrier_yaw == 35000  # wrapped
    assert packet.sub.satellites == 50
    assert packet.sub.carrier_lat == 900000000 and packet.sub.carrier_lon == -1800000000


def test_scales_come_from_the_codecs_unit_setters(monkeypatch: pytest.MonkeyPatch) -> None:
    """Give the codec a velocity resolution of 0.01 m/s and a GNSS time in microseconds (the
    other readings of two errata): the client follows, because it types no scale itself."""

    def centi(name: str) -> property:
        def set_(frame: HostMain, value: float) -> None:
            setattr(frame, name, round(value * 100))

        return property(lambda frame: getattr(frame, name) / 100, set_)

    for axis in ("north", "east", "up"):
        monkeypatch.setattr(HostMain, f"carrier_vel_{axis}_mps", centi(f"carrier_vel_{axis}"))
    sub_fields = tuple(
        (n, k, t, 1e-6 if n == "gnss_time_ms" else s, u, ((0, 2**32 - 1),) if n == "gnss_time_ms" else r)
        for n, k, t, s, u, r in HostSub.FIELDS
    )
    monkeypatch.setattr(HostSub, "FIELDS", sub_fields)

    def setup(client: Client) -> None:
        client.set_carrier(vel_mps=(21.123, -21.123, 1.0))
        client.set_gnss(lat_deg=0.0, lon_deg=0.0, alt_m=0.0, gps_time_s=gpst2time(2278, 3000) + 0.25)

    packet = _sent(setup)
    assert (packet.main.carrier_vel_north, packet.main.carrier_vel_east, packet.main.carrier_vel_up) == (2112, -2112, 100)
    assert packet.sub.gnss_time_ms == 3_000_250_000  # 3000.25 s in microseconds


def test_control_values_come_from_the_facts(monkeypatch: pytest.MonkeyPatch) -> None:
    """Change the spec's angular-velocity control value (xfgcu.facts): the client follows."""
    monkeypatch.setitem(facts.CONTROL_VALUES, "angular_velocity", ((-500, 500), 0.01, "deg/s"))
    monkeypatch.setitem(facts.CONTROL_VALUES, "euler_angle", ((-900, 900), 0.1, "deg"))
    rates = _sent(lambda client: client.set_rates(roll_dps=-2.0, pitch_dps=3.0, yaw_dps=10.0))
    assert (rates.main.roll_control, rates.main.pitch_control, rates.main.yaw_control) == (-200, 300, 500)
    angles = _sent(lambda client: client.set_angles(roll_deg=-1.5, pitch_deg=45.0, yaw_deg=120.0))
    assert (angles.main.roll_control, angles.main.pitch_control, angles.main.yaw_control) == (-15, 450, 900)
    assert angles.main.status.control_valid


def test_the_default_ports_and_rate_are_the_facts() -> None:
    """E-UDP-PORT-ROLES: a host binds UDP_HOST_PORT and sends to the GCU's UDP_GCU_PORT."""
    client = Client.udp("127.0.0.1")
    assert isinstance(client.link, UdpLink)
    assert client.link.address == ("127.0.0.1", facts.UDP_GCU_PORT)
    assert client.link.local == ("", facts.UDP_HOST_PORT)
    assert client.rate_hz == facts.RATE_HZ_MIN
    assert Client.tcp().link.address == ("127.0.0.1", facts.TCP_GCU_PORT)  # type: ignore[attr-defined]
