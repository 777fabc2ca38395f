"""The virtual GCU on real links, as real hosts use them, and under hostile peers (issues 14 and 15).

Every socket is on loopback and every port is a free one (port 0, or a socket the test owns
standing for the host's port 2338): nothing here needs 2337 or 2338 to be free, and no
answer goes to a port the test does not hold. Every wait is bounded.
"""

from __future__ import annotations

import contextlib
import select
import socket
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from xfgcu import (
    GcuPacket,
    HostMain,
    HostPacket,
    Null,
    PodCode,
    Record,
    Shutter,
    StreamParser,
    SubRequest,
    ZoomTo,
    crc16,
    decode,
    encode,
    v0_1,
)
from xfgcu.sim import Faults, Simulator

WAIT = 5.0


def packet(command: object = None, sub_request: int = SubRequest.SUB_FRAME_1) -> bytes:
    main = HostMain(sub_request=SubRequest(sub_request))
    return encode(HostPacket(main, command=command or Null()))  # type: ignore[arg-type]


def sealed(body: bytes | bytearray) -> bytes:
    """`body` (everything but the CRC) with its CRC, sent high byte first."""
    return bytes(body) + crc16(body).to_bytes(2, "big")


def udp_socket(address: str = "127.0.0.1", timeout: float = WAIT) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind((address, 0))
    sock.settimeout(timeout)
    return sock


def answer_of(data: bytes) -> GcuPacket:
    answer = decode(data)
    assert isinstance(answer, GcuPacket)
    return answer


def wait_until(check: Callable[[], bool], what: str, timeout: float = WAIT) -> None:
    deadline = time.monotonic() + timeout
    while not check():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.01)


@pytest.fixture
def make_sim() -> Iterator[Callable[..., Simulator]]:
    sims: list[Simulator] = []

    def make(**kw: Any) -> Simulator:
        kw.setdefault("udp_port", 0)
        kw.setdefault("tcp_port", 0)
        sim = Simulator(PodCode.D_90AI, **kw).start()
        sims.append(sim)
        return sim

    yield make
    for sim in sims:
        sim.stop()


@pytest.fixture
def host_port() -> Iterator[socket.socket]:
    """The host's socket on its own port: it stands for port 2338."""
    sock = udp_socket()
    yield sock
    sock.close()


# ---- UDP port roles (E-UDP-PORT-ROLES) -----------------------------------------------


def test_a_host_on_the_host_port_sends_to_the_gcu_port_and_gets_the_answers(
    make_sim: Callable[..., Simulator], host_port: socket.socket
) -> None:
    sim = make_sim(udp_host_port=host_port.getsockname()[1])  # the default reply: to the host port
    host_port.sendto(packet(Shutter(cameras=0x01)), sim.udp_address)
    data, source = host_port.recvfrom(1024)
    assert source == sim.udp_address  # the GCU answers from the port it listens on (2337)
    assert answer_of(data).feedback.order == Shutter.ORDER
    with udp_socket(timeout=0.3) as other:  # a host that sends from another port ...
        other.sendto(packet(Record(cameras=0x01)), sim.udp_address)
        data, source = host_port.recvfrom(1024)  # ... gets its answer on the host port
        assert source == sim.udp_address and answer_of(data).feedback.order == Record.ORDER
        with pytest.raises(TimeoutError):
            other.recvfrom(1024)


def test_a_connected_socket_gets_answers_only_with_udp_reply_source(make_sim: Callable[..., Simulator], host_port: socket.socket) -> None:
    default = make_sim(udp_host_port=host_port.getsockname()[1])
    with udp_socket(timeout=0.3) as connected:  # ArduPilot's UDP client: connect(), send(), recv()
        connected.connect(default.udp_address)
        connected.send(packet())
        with pytest.raises(TimeoutError):
            connected.recv(1024)  # the answer went to the host port
        assert answer_of(host_port.recvfrom(1024)[0]).main is not None
    source = make_sim(udp_reply="source")
    with udp_socket() as connected:
        connected.connect(source.udp_address)
        for command in (Shutter(cameras=0x01), Null(), Record(cameras=0x01)):
            connected.send(packet(command))
            assert answer_of(connected.recv(1024)).feedback.order == command.ORDER
    other_reading = make_sim(udp_reply="source", udp_source_port=0)  # answers from another port
    with udp_socket(timeout=0.3) as connected:
        connected.connect(other_reading.udp_address)
        connected.send(packet())
        with pytest.raises(TimeoutError):
            connected.recv(1024)  # the kernel drops a datagram from another port
    assert other_reading.udp_source_address != other_reading.udp_address


def _free_udp_port() -> int:
    with udp_socket() as probe:
        return int(probe.getsockname()[1])


def test_the_other_readings_of_the_port_roles(make_sim: Callable[..., Simulator], host_port: socket.socket) -> None:
    """E-UDP-PORT-ROLES' readings B and C, as the erratum and docs/peers.md set the virtual GCU up.

    Free ports stand for 2337 and 2338. B (`--udp-port 2338 --udp-host-port 2337`): the GCU
    listens on 2338 and answers from it to the host's 2337. C (`--udp-port 2338
    --udp-source-port 2337`): it listens on 2338 and answers from 2337 to port 2338, so the
    host, on an address of its own (127.0.0.2), receives on the same port number. ArduPilot's
    Ethernet set-up, a socket connected to the GCU's 2338, gets answers with `--udp-reply
    source` under B, and never under C, since they come from another port.
    """
    b = make_sim(udp_host_port=host_port.getsockname()[1])  # host_port stands for 2337
    host_port.sendto(packet(Shutter(cameras=0x01)), b.udp_address)
    data, source = host_port.recvfrom(1024)
    assert source == b.udp_address and answer_of(data).feedback.order == Shutter.ORDER
    b_source = make_sim(udp_host_port=host_port.getsockname()[1], udp_reply="source")
    with udp_socket("127.0.0.3") as connected:
        connected.connect(b_source.udp_address)
        connected.send(packet(Record(cameras=0x01)))
        assert answer_of(connected.recv(1024)).feedback.order == Record.ORDER
    port_2338 = _free_udp_port()
    c = make_sim(udp_port=port_2338, udp_host_port=port_2338, udp_source_port=0)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as host:
        host.bind(("127.0.0.2", port_2338))
        host.settimeout(WAIT)
        host.sendto(packet(Shutter(cameras=0x01)), c.udp_address)
        data, source = host.recvfrom(1024)
        assert source == c.udp_source_address != c.udp_address
        assert answer_of(data).feedback.order == Shutter.ORDER
    c_source = make_sim(udp_port=_free_udp_port(), udp_source_port=0, udp_reply="source")
    with udp_socket("127.0.0.3", timeout=0.3) as connected:
        connected.connect(c_source.udp_address)
        connected.send(packet())
        with pytest.raises(TimeoutError):
            connected.recv(1024)
    assert c_source.snapshot().answered == 1  # answered, and the kernel dropped it


def test_a_datagram_is_read_as_a_stream_of_packets(make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(udp_reply="source")
    with udp_socket() as host:
        coalesced = packet(Shutter(cameras=0x01)) + b"\x00\x11\x22" + packet(Null()) + packet(Record(cameras=0x01))
        host.sendto(coalesced, sim.udp_address)
        orders = [answer_of(host.recvfrom(1024)[0]).feedback.order for _ in range(3)]
        assert orders == [Shutter.ORDER, 0, Record.ORDER]  # each answered, in order
        host.sendto(packet(ZoomTo(cameras=1, zoom=-20))[:40], sim.udp_address)  # half a packet
        host.sendto(packet(Null()), sim.udp_address)
        assert answer_of(host.recvfrom(1024)[0]).feedback.order == 0
    stats = sim.snapshot()
    assert (stats.received, stats.answered, stats.executed) == (4, 4, 2)
    assert stats.garbage_bytes == 3 + 40 and stats.rejected == {"truncated": 1}


def test_a_datagram_of_false_headers_is_given_up(make_sim: Callable[..., Simulator]) -> None:
    """64 KB of `a8 e5 48 00` is 16,250 candidates with a CRC to check each (a flood of them held
    every UDP host's answer back by 0.46 s, median; docs/reliability.md); after 16 bad CRCs the
    datagram is given up. A datagram of coalesced packets with a few bad ones is still read."""
    sim = make_sim(udp_reply="source")
    flood = b"\xa8\xe5\x48\x00" * 16250
    with udp_socket() as host:
        host.sendto(flood, sim.udp_address)
        host.sendto(packet(Null()), sim.udp_address)
        assert answer_of(host.recvfrom(1024)[0]).feedback.order == 0
        stats = sim.snapshot()
        assert stats.rejected["bad_datagram"] == 1 and stats.crc_errors <= 32, dict(stats.rejected)
        assert stats.garbage_bytes == len(flood)
        bad = bytearray(packet(Shutter(cameras=0x01)))
        bad[-1] ^= 1
        host.sendto(bytes(bad) * 10 + packet(Record(cameras=0x01)), sim.udp_address)
        assert answer_of(host.recvfrom(1024)[0]).feedback.order == Record.ORDER
    assert sim.snapshot().rejected["bad_datagram"] == 1


# ---- every dropped packet is counted by reason -----------------------------------------


def _bad_packets() -> dict[str, bytes]:
    good = packet(Shutter(cameras=0x01))
    bad_crc = bytearray(good)
    bad_crc[-1] ^= 0x01
    zoom = bytearray(packet(ZoomTo(cameras=1, zoom=100)))[:-2]
    zoom[-2:] = (0).to_bytes(2, "little")  # ZZ = 0 is in neither of zoom to's ranges
    long_null = bytearray(packet(Null()))[:-2] + b"\x00\x00"  # a null command with 2 stray bytes
    long_null[2:4] = (len(long_null) + 2).to_bytes(2, "little")
    gcu = encode(
        answer_of(
            bytes.fromhex(
                "8a5e4900021201800cfef401ddfc20004a18ffffa5034718ffff0100feff0000000000000001"
                "1f3229000006170000"
                "24f2df6516eeaa16a3a000002b011400000000080000"
                "2000ec85"
            )
        )
    )
    old = bytearray(packet(Null()))[:-2]
    old[4] = 1  # the same bytes as a protocol V0.1 packet, which decodes (as V0.1)
    assert isinstance(decode(sealed(old)), v0_1.HostPacket)
    return {
        "bad_crc": bytes(bad_crc),
        "bad_params": sealed(zoom),
        "bad_length": sealed(long_null),
        "not_host": gcu,
        "unsupported_version": sealed(old),
    }


@pytest.mark.parametrize("kind", ["udp", "tcp"])
def test_every_dropped_packet_is_counted_by_reason(kind: str, make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(udp_reply="source")
    bad = _bad_packets()
    if kind == "udp":
        with udp_socket() as host:
            for data in bad.values():
                host.sendto(data, sim.udp_address)
            host.sendto(packet(Record(cameras=0x01)), sim.udp_address)
            assert answer_of(host.recvfrom(1024)[0]).feedback.order == Record.ORDER  # the only answer
    else:
        with socket.create_connection(sim.tcp_address, timeout=WAIT) as conn:
            conn.sendall(b"".join(bad.values()) + packet(Record(cameras=0x01)))
            parser, frames = StreamParser(), []
            while not frames:
                frames = parser.feed(conn.recv(1024))
            assert [answer_of(f).feedback.order for f in frames] == [Record.ORDER]
    stats = sim.snapshot()
    assert dict(stats.rejected) == dict.fromkeys(bad, 1)
    assert (stats.received, stats.crc_errors, stats.bad_packets) == (1, 1, 4)
    line = stats.line()
    for reason in bad:
        assert f"1 {reason}" in line


# ---- --split and delays never interleave or reorder answers on a stream ----------------


def _stream_answers(read: Callable[[], bytes], count: int) -> tuple[list[GcuPacket], StreamParser]:
    parser, frames = StreamParser(), []
    deadline = time.monotonic() + WAIT
    while len(frames) < count:
        assert time.monotonic() < deadline, f"{len(frames)} of {count} answers"
        frames += parser.feed(read())
    return [answer_of(f) for f in frames], parser


@pytest.mark.parametrize("faults", [Faults(split=1.0, seed=1), Faults(split=0.5, delay=0.3, delay_s=0.01, seed=2)])
def test_split_answers_arrive_whole_and_in_order_over_tcp(faults: Faults, make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(faults=faults)
    commands = [Shutter(cameras=0x01), Null(), Record(cameras=0x01), Null()] * 15
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as conn:
        conn.sendall(b"".join(packet(c) for c in commands))  # back to back: 60 answers due at once
        answers, parser = _stream_answers(lambda: conn.recv(4096), len(commands))
    assert [a.feedback.order for a in answers] == [c.ORDER for c in commands]
    assert (parser.skipped_bytes, parser.crc_errors, parser.bad_lengths) == (0, 0, 0)
    assert sim.snapshot().split > 0


def test_split_answers_arrive_whole_and_in_order_over_the_pty(make_sim: Callable[..., Simulator]) -> None:
    import os
    import tty

    sim = make_sim(udp_port=None, tcp_port=None, pty=True, faults=Faults(split=1.0, seed=3))
    assert sim.pty_path is not None
    fd = os.open(sim.pty_path, os.O_RDWR | os.O_NOCTTY)
    try:
        tty.setraw(fd)
        commands = [Shutter(cameras=0x01), Null(), Record(cameras=0x01), Null()] * 10
        os.write(fd, b"".join(packet(c) for c in commands))

        def read() -> bytes:
            import select

            ready, _, _ = select.select([fd], [], [], WAIT)
            return os.read(fd, 4096) if ready else b""

        answers, parser = _stream_answers(read, len(commands))
    finally:
        os.close(fd)
    assert [a.feedback.order for a in answers] == [c.ORDER for c in commands]
    assert (parser.skipped_bytes, parser.crc_errors) == (0, 0)


# ---- no peer stalls another (issue 15) ------------------------------------------------


def test_a_tcp_peer_that_never_reads_does_not_stall_a_udp_host(make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(udp_reply="source", queue_bytes=8192)
    hog = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    hog.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # and it never reads
    hog.settimeout(WAIT)
    hog.connect(sim.tcp_address)
    burst = packet(Null()) * 100
    worst = 0.0
    deadline = time.monotonic() + 20.0
    with hog, udp_socket(timeout=2.0) as host:
        while not sim.snapshot().peer_drops["tcp_queue_full"]:
            assert time.monotonic() < deadline, "the silent reader was never dropped"
            with contextlib.suppress(OSError):  # the GCU closed it
                hog.sendall(burst)
            start = time.monotonic()
            host.sendto(packet(), sim.udp_address)
            host.recvfrom(1024)  # raises TimeoutError if the GCU stalls
            worst = max(worst, time.monotonic() - start)
    assert worst < 0.5, f"a UDP exchange took {worst:.3f} s"
    stats = sim.snapshot()
    assert stats.tcp_connected == 0 and stats.queued_bytes < 8192
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as conn:  # the slot is free again
        conn.sendall(packet(Shutter(cameras=0x01)))
        answers, _ = _stream_answers(lambda: conn.recv(1024), 1)
        assert answers[0].feedback.order == Shutter.ORDER


@pytest.mark.parametrize("trickle", [False, True])
def test_an_idle_tcp_client_is_released(trickle: bool, make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(tcp_idle_s=0.3)
    start = time.monotonic()
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as idle:
        idle.settimeout(0.1)
        closed = b"x"
        while closed:  # wait for the GCU to close it; a trickler sends one stray byte every 0.1 s
            assert time.monotonic() - start < 3.0, "the idle client kept the slot"
            if trickle:
                with contextlib.suppress(OSError):
                    idle.send(b"\x8a")
            try:
                closed = idle.recv(1024)
            except TimeoutError:
                continue
            except ConnectionResetError:
                closed = b""
    assert time.monotonic() - start >= 0.3
    assert sim.snapshot().peer_drops["tcp_idle_timeout"] == 1
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as conn:
        conn.sendall(packet(Record(cameras=0x01)))
        answers, _ = _stream_answers(lambda: conn.recv(1024), 1)
        assert answers[0].feedback.order == Record.ORDER


def test_the_number_of_tcp_clients_is_configurable(make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(tcp_clients=2)
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as a, socket.create_connection(sim.tcp_address, timeout=WAIT) as b:
        for conn, command in ((a, Shutter(cameras=0x01)), (b, Record(cameras=0x01))):
            conn.sendall(packet(command))
            answers, _ = _stream_answers(lambda conn=conn: conn.recv(1024), 1)  # type: ignore[misc]
            assert answers[0].feedback.order == command.ORDER
        with socket.create_connection(sim.tcp_address, timeout=WAIT) as third:
            assert third.recv(16) == b""  # accepted and closed at once
    stats = sim.snapshot()
    assert (stats.tcp_clients, stats.tcp_refused) == (2, 1)


def test_connect_and_close_loops_do_not_stall_connects(make_sim: Callable[..., Simulator]) -> None:
    """A full accept backlog drops a SYN, and the client sends it again 1 s later (issue 15: the backlog was 4).

    The simulator's loop is held busy for 0.8 s (as a loaded machine can hold it) while 100
    connects are started: the kernel completes each handshake into the backlog, so with a backlog
    of 128 all complete at once, and with a backlog of 4 most wait the 1 s. (A loop of one connect
    at a time overflowed the small backlog only when the machine happened to be loaded.)
    """
    sim = make_sim(udp_port=None)
    busy = threading.Event()

    def hold() -> None:
        busy.set()
        time.sleep(0.8)

    holder = threading.Thread(target=sim.call, args=(hold,))
    holder.start()
    burst = [socket.socket(socket.AF_INET, socket.SOCK_STREAM) for _ in range(100)]
    try:
        assert busy.wait(WAIT), "the simulator's loop did not run the hold"
        start = time.monotonic()
        for s in burst:
            s.setblocking(False)
            s.connect_ex(sim.tcp_address)
        pending = set(burst)
        while pending and time.monotonic() - start < 3 * WAIT:
            _, ready, _ = select.select([], list(pending), [], 0.05)
            for s in ready:
                assert s.getsockopt(socket.SOL_SOCKET, socket.SO_ERROR) == 0
                pending.discard(s)
        took = time.monotonic() - start
    finally:
        for s in burst:
            s.close()
        holder.join()
    assert not pending, f"{len(pending)} of 100 connects did not complete"
    assert took < 0.6, f"100 connects took {took:.3f} s"  # a dropped SYN is sent again after 1 s


def test_the_udp_peer_table_is_bounded_and_holds_only_valid_hosts(make_sim: Callable[..., Simulator]) -> None:
    sim = make_sim(udp_reply="source", udp_peers=16, tcp_port=None)
    sources = [f"127.{1 + i // 250}.{i % 250}.{1 + i % 7}" for i in range(1000)]
    # 9 bytes of garbage from 1,000 loopback addresses, 50 at a time: on a loaded machine a burst
    # of 1,000 datagrams can overflow the socket's receive buffer, and the kernel drops the rest.
    for first in range(0, len(sources), 50):
        for address in sources[first : first + 50]:
            with udp_socket(address) as s:
                s.sendto(b"\x8a\x5e\x49\x00\x02garb", sim.udp_address)
        wait_until(lambda n=first + 50: sim.snapshot().garbage_bytes >= 9 * n, "the garbage to be read", timeout=4 * WAIT)
    assert sim.snapshot().udp_peers == 0  # no record for a source that sent no valid packet
    hosts = [udp_socket(address) for address in sources[:100]]
    try:
        for s in hosts:
            s.sendto(packet(), sim.udp_address)
        wait_until(lambda: sim.snapshot().received == 100, "100 valid packets")
    finally:
        for s in hosts:
            s.close()
    stats = sim.snapshot()
    assert stats.udp_peers == 16 and stats.peer_drops["udp_evicted"] == 84
    assert stats.answered == 100


def test_a_source_address_flood_leaves_memory_flat(make_sim: Callable[..., Simulator]) -> None:
    """Issue 15: 9-byte garbage from 959,168 source addresses took the simulator from 50 MB to 641 MB.

    From each of 2,000 loopback addresses, 9 bytes of garbage and one valid packet (the worst
    case: every address earns a peer record), with the default peer table of 64. Python's own
    allocations (tracemalloc, all threads) are counted while the flood goes on. Measured on
    2026-12-17: 0.13 MB (three runs), and 3.49 MB with a table that keeps every address
    (udp_peers=10**6, or the previous simulator's record for every source: both fail here).
    """
    import tracemalloc

    sim = make_sim(udp_reply="source", tcp_port=None)
    sources = [f"127.{1 + i // 250}.{i % 250}.{2 + i % 7}" for i in range(2000 + 64)]

    def flood(addresses: list[str]) -> None:
        start = sim.snapshot().received
        for first in range(0, len(addresses), 50):  # 50 at a time: see the test above
            batch = addresses[first : first + 50]
            for address in batch:
                with udp_socket(address) as s:
                    s.sendto(b"\x8a\x5e\x49\x00\x02garb", sim.udp_address)
                    s.sendto(packet(), sim.udp_address)
            want = start + first + len(batch)
            wait_until(lambda want=want: sim.snapshot().received >= want, "the flood to be read", timeout=4 * WAIT)

    flood(sources[:64])  # the table is full before the count starts
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        flood(sources[64:])
        grown = tracemalloc.get_traced_memory()[0] - base
    finally:
        tracemalloc.stop()
    assert grown < 1024 * 1024, f"{grown / 1e6:.2f} MB more after 2,000 source addresses"
    stats = sim.snapshot()
    assert stats.udp_peers == 64 and stats.answered == len(sources)


def test_a_pty_nobody_reads_loses_answers_whole_and_stalls_nobody(make_sim: Callable[..., Simulator]) -> None:
    import os
    import tty

    sim = make_sim(udp_reply="source", tcp_port=None, pty=True, queue_bytes=4096)
    assert sim.pty_path is not None
    fd = os.open(sim.pty_path, os.O_RDWR | os.O_NOCTTY)
    try:
        tty.setraw(fd)
        with udp_socket(timeout=2.0) as host:
            for _ in range(20):  # 1,500 host packets on the serial line, and no one reads the answers
                os.write(fd, packet() * 75)
                host.sendto(packet(), sim.udp_address)
                host.recvfrom(1024)  # the UDP host still gets its answers
            wait_until(lambda: sim.snapshot().answers_lost["pty_unread"] > 0, "answers to be lost")
            answers, parser = _stream_answers(lambda: os.read(fd, 65536), 2)  # what was written is whole
    finally:
        os.close(fd)
    assert parser.skipped_bytes == 0 and all(a.feedback.order == 0 for a in answers)
    assert sim.snapshot().queued_bytes <= 4096
