"""The virtual GCU (xfgcu.sim) and the host client (xfgcu.client), end to end on loopback.

Every server binds free ports (port 0); waits are on events (an answer, a state), each
bounded by a timeout, never fixed sleeps.
"""

from __future__ import annotations

import asyncio
import socket
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from xfgcu import (
    AreaTemp,
    ClickToAim,
    EulerControl,
    GazeGuide,
    GcuPacket,
    HeadFollow,
    HeadLock,
    HostMain,
    HostPacket,
    Lighting,
    Null,
    OnOff,
    Orthoview,
    PodCode,
    PodMode,
    Ranging,
    RangingMode,
    Record,
    Shutter,
    SpotTemp,
    SubRequest,
    TempAlert,
    Track,
    TrackAction,
    ZoomIn,
    ZoomStop,
    ZoomTo,
    decode,
    encode,
)
from xfgcu.client import Client, CommandTimeout, GcuState, GcuTimeout
from xfgcu.sim import Faults, Simulator

WAIT = 5.0  # upper bound of every wait; the tests normally take a fraction of it

SimFactory = Callable[..., Simulator]
ClientFactory = Callable[..., Client]


@pytest.fixture
def make_sim() -> Iterator[SimFactory]:
    sims: list[Simulator] = []

    def make(model: int = PodCode.D_90AI, **kw: Any) -> Simulator:
        kw.setdefault("udp_port", 0)
        kw.setdefault("udp_reply", "source")  # the client's socket has a free port, not 2338
        kw.setdefault("tcp_port", 0)
        sim = Simulator(model, **kw).start()
        sims.append(sim)
        return sim

    yield make
    for sim in sims:
        sim.stop()


@pytest.fixture
def sim(make_sim: SimFactory) -> Simulator:
    return make_sim()


@pytest.fixture
def connect() -> Iterator[ClientFactory]:
    clients: list[Client] = []

    def make(kind: str, sim: Simulator, **kw: Any) -> Client:
        kw.setdefault("rate_hz", 100.0)
        kw.setdefault("timeout", WAIT)
        if kind == "udp":
            kw.setdefault("local_port", 0)  # a free port, not the host port 2338: clients run side by side
            client = Client.udp(*sim.udp_address, **kw)
        elif kind == "tcp":
            client = Client.tcp(*sim.tcp_address, **kw)
        else:
            assert sim.pty_path is not None
            client = Client.serial(sim.pty_path, **kw)
        clients.append(client.start())
        return client

    yield make
    for client in clients:
        client.close()


def packet(command: object = None, sub_request: int = SubRequest.SUB_FRAME_1) -> bytes:
    main = HostMain(sub_request=SubRequest(sub_request))
    return encode(HostPacket(main, command=command or Null()))  # type: ignore[arg-type]


@pytest.fixture
def udp_host(sim: Simulator) -> Iterator[Callable[[bytes], GcuPacket]]:
    """A raw UDP host: send bytes, get the decoded answer (which must come from the GCU's port)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.settimeout(WAIT)

    def exchange(data: bytes) -> GcuPacket:
        sock.sendto(data, sim.udp_address)
        reply, source = sock.recvfrom(1024)
        assert source == sim.udp_source_address
        answer = decode(reply)
        assert isinstance(answer, GcuPacket)
        return answer

    yield exchange
    sock.close()


# ---- transports ----------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["udp", "tcp", "pty"])
def test_client_and_sim_over_each_transport(kind: str, make_sim: SimFactory, connect: ClientFactory) -> None:
    sim = make_sim(PodCode.D_90AI, pty=kind == "pty")
    client = connect(kind, sim)
    state = client.wait_state()
    assert state.sub is not None and state.sub.pod_code == PodCode.D_90AI and state.sub.header == 0x01
    assert state.mode == PodMode.HEAD_FOLLOW
    result = client.send(HeadLock())
    assert result.ok and result.feedback.order == HeadLock.ORDER
    assert client.wait_for(lambda s: s.mode == PodMode.HEAD_LOCK).mode == PodMode.HEAD_LOCK
    assert client.send(ZoomTo(cameras=0x01, zoom=-50)).ok  # 5.0x
    assert client.wait_for(lambda s: s.zoom_x == 5.0).zoom_x == 5.0
    assert sim.snapshot().executed == 2


def test_udp_answers_come_from_the_port_the_gcu_listens_on(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim)
    client.wait_state()
    assert sim.udp_source_address == sim.udp_address
    assert client.link.source == sim.udp_address  # type: ignore[attr-defined]


def test_tcp_takes_one_client_at_a_time_and_the_client_reconnects(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("tcp", sim)
    client.wait_state()
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as second:
        assert second.recv(16) == b""  # accepted and closed at once
    assert sim.snapshot().tcp_refused == 1
    assert sim.drop_tcp_client()
    after = client.wait_for(lambda s: client.stats.reconnects >= 1 and s.received_at > 0)
    seq = after.seq
    assert client.wait_for(lambda s: s.seq > seq + 3).mode == PodMode.HEAD_FOLLOW
    assert client.send(Record(cameras=0x01)).ok  # commands work on the new connection
    assert sim.snapshot().tcp_clients == 2


def test_async_send(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim)

    async def run() -> tuple[bool, GcuState]:
        result = await client.send_async(Orthoview())
        state = await client.wait_for_async(lambda s: s.mode == PodMode.ORTHOVIEW)
        return result.ok, state

    ok, state = asyncio.run(run())
    assert ok and state.mode == PodMode.ORTHOVIEW


# ---- modes, angles, zoom -------------------------------------------------------------


def test_mode_changes_and_angle_slews(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim)
    client.set_carrier(roll_deg=0.0, pitch_deg=0.0, yaw_deg=90.0)
    assert client.send(EulerControl()).ok
    client.set_angles(roll_deg=0.0, pitch_deg=-45.0, yaw_deg=120.0)
    state = client.wait_for(lambda s: s.mode == PodMode.EULER_CONTROL and abs(s.pitch_deg + 45) < 0.02 and abs(s.yaw_deg - 120) < 0.02)
    assert abs(state.main.rel_angle_x_deg - 45.0) < 0.02  # camera X = minus the pitch joint angle (Appendix 4)
    assert abs(state.main.rel_angle_z_deg - 30.0) < 0.02  # yaw relative to the carrier heading 90
    client.release_control()
    assert client.send(HeadLock()).ok
    client.set_rates(yaw_dps=50.0)  # 50 deg/s at 1x zoom
    start = client.wait_state().yaw_deg
    moved = client.wait_for(lambda s: (s.yaw_deg - start) % 360 > 20)
    assert moved.main.ang_vel_z_dps > 40
    client.release_control()
    assert client.send(HeadFollow()).ok
    assert client.wait_for(lambda s: s.mode == PodMode.HEAD_FOLLOW and s.main.ang_vel_z == 0).mode == PodMode.HEAD_FOLLOW


def test_zoom_commands(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim)
    assert client.send(ZoomTo(cameras=0x01, zoom=5000)).ok  # half the range of a 30x camera: 15x
    assert client.wait_for(lambda s: s.zoom_x == 15.0).zoom_x == 15.0
    assert client.send(ZoomIn(cameras=0x01)).ok
    client.wait_for(lambda s: s.zoom_x is not None and s.zoom_x > 17.0)
    assert client.send(ZoomStop(cameras=0x01)).ok
    stopped = client.wait_state().zoom_x
    assert stopped is not None and stopped < 30.0
    assert client.wait_state().zoom_x == client.wait_state().zoom_x  # it stays put
    failed = client.send(ZoomTo(cameras=0x05, zoom=-20))  # camera 3 does not exist on a D-90AI
    assert failed.state_name == "failed_cameras" and failed.failed_cameras == 0x04


def test_track_start_and_exit(make_sim: SimFactory, connect: ClientFactory) -> None:
    sim = make_sim(PodCode.D_90PRO_TA)  # has an AI core: supports track
    client = connect("udp", sim)
    client.wait_state()
    assert client.send(HeadLock()).ok
    start = client.send(Track(TrackAction.START, 7000, 4500, 8000, 5500))
    assert start.ok
    tracking = client.wait_for(lambda s: s.mode == PodMode.TRACK and s.main.pod_status.tracking_success)
    assert tracking.main.miss_horizontal > 0  # the target is right of the centre
    assert client.wait_for(lambda s: s.main.miss_horizontal == 0 and s.main.miss_vertical == 0).yaw_deg > 5  # slewed onto it
    assert client.send(Track(TrackAction.EXIT, 0, 0, 0, 0)).ok
    after = client.wait_for(lambda s: s.mode != PodMode.TRACK)
    assert after.mode == PodMode.HEAD_LOCK and not after.main.pod_status.tracking_success


def test_thermometry_on_a_thermal_model_and_rejection_on_a_view_model(make_sim: SimFactory, connect: ClientFactory) -> None:
    thermal = connect("udp", make_sim(PodCode.D_90PRO_T))
    assert thermal.send(AreaTemp(OnOff.ON, 4000, 4000, 6000, 6000)).ok
    assert thermal.send(TempAlert(OnOff.ON, 302, 200)).ok  # 30.2 / 20.0 degC; the scene spans 15-35 degC
    state = thermal.wait_for(lambda s: s.sub is not None and s.sub.thermal_status.temp_alert_on)
    assert state.sub is not None
    status = state.sub.thermal_status
    assert status.temp_measure_available and status.area_temp_on and status.high_temp_alert and status.low_temp_alert
    view = connect("udp", make_sim(PodCode.D_90PRO_V))
    for command in (AreaTemp(OnOff.ON, 0, 0, 10000, 10000), SpotTemp(OnOff.ON, 5000, 5000)):
        result = view.send(command)
        assert not result.ok and result.state == 0x02 and result.state_name == "fail"
    state = view.wait_state()
    assert state.sub is not None and not state.sub.thermal_status.temp_measure_available


def test_unsupported_commands_get_the_fail_state(make_sim: SimFactory, connect: ClientFactory) -> None:
    d90ai = connect("udp", make_sim(PodCode.D_90AI))
    result = d90ai.send(Track(TrackAction.START, 100, 100, 105, 105))  # no AI core
    assert (result.state, result.state_name) == (0x01, "fail")
    assert d90ai.wait_state().mode != PodMode.TRACK
    # Z-1Mini: zoom to is not supported (Appendix 8; the Z-1Pro's cell is Y on a real pod's answer)
    z1mini = connect("udp", make_sim(PodCode.Z_1MINI))
    result = z1mini.send(ZoomTo(cameras=0x03, zoom=5000))  # failed-camera-mask command: the cameras' mask
    assert (result.state, result.state_name, result.failed_cameras) == (0x03, "failed_cameras", 0x03)


def test_ranging_lighting_and_gaze(make_sim: SimFactory, connect: ClientFactory) -> None:
    client = connect("udp", make_sim(PodCode.Z_9B_V4_T))  # has lighting and ranging
    assert client.send(GazeGuide(lon=1_700_010_000, lat=380_000_000, alt=0)).state_name == "fail"  # no INS yet
    client.set_carrier(yaw_deg=0.0)
    client.set_gnss(lat_deg=38.0, lon_deg=170.0, alt_m=100.0, relative_height_m=100.0)
    assert client.send(Ranging(RangingMode.ON)).ok
    assert client.send(GazeGuide(lon=1_700_010_000, lat=380_000_000, alt=0)).ok  # ~88 m east, 100 m below
    state = client.wait_for(lambda s: s.mode == PodMode.GAZE and abs(s.yaw_deg - 90) < 0.1 and abs(s.pitch_deg + 48.6) < 0.5)
    assert state.sub is not None and state.main.pod_status.ranging_on and state.main.pod_status.range_valid
    assert abs(state.sub.target_distance_m - 133.3) < 1.5 and abs(state.sub.target_lon_deg - 170.001) < 1e-4
    assert client.send(Lighting(200)).ok
    lit = client.wait_for(lambda s: s.main.pod_status.lighting_on)
    assert lit.main.pod_status.night_vision_on  # the light turns night vision on too


def test_click_to_aim_ends_in_head_lock(make_sim: SimFactory, connect: ClientFactory) -> None:
    client = connect("udp", make_sim(PodCode.D_90AI))
    client.wait_state()
    assert client.send(ClickToAim(10000, 5000)).ok  # right edge: half the 60 deg field of view
    state = client.wait_for(lambda s: abs(s.yaw_deg - 30.0) < 0.02)
    assert state.mode == PodMode.HEAD_LOCK


# ---- the execute-once rule -----------------------------------------------------------


def test_execute_once_until_a_null_command(sim: Simulator, udp_host: Callable[[bytes], GcuPacket]) -> None:
    def recording(answer: GcuPacket) -> bool:
        assert answer.sub is not None
        return bool(answer.sub.camera_status.recording)

    first = udp_host(packet(Record(cameras=0x01)))
    assert recording(first) and first.feedback.order == Record.ORDER and first.feedback.state == 0
    again = udp_host(packet(Record(cameras=0x01)))  # same order, no null between: not executed again
    assert recording(again) and again.feedback == first.feedback
    null = udp_host(packet(Null()))
    assert null.feedback.order == 0 and null.feedback.state is None
    third = udp_host(packet(Record(cameras=0x01)))  # separated by a null command: executed
    assert not recording(third)
    stats = sim.snapshot()
    assert (stats.executed, stats.repeats) == (2, 1)


def test_the_client_sends_the_same_order_twice(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("tcp", sim)
    assert client.send(Record(cameras=0x01)).ok
    assert client.wait_for(lambda s: s.sub is not None and s.sub.camera_status.recording)
    assert client.send(Record(cameras=0x01)).ok
    assert client.wait_for(lambda s: s.sub is not None and not s.sub.camera_status.recording)
    assert sim.call(lambda: sim.pod.photos) == 0
    for _ in range(3):
        assert client.send(Shutter(cameras=0x01)).ok
    assert sim.call(lambda: sim.pod.photos) == 3


def test_each_host_link_has_its_own_execute_once_state(sim: Simulator, udp_host: Callable[[bytes], GcuPacket]) -> None:
    udp_host(packet(Shutter(cameras=0x01)))
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as other:
        other.settimeout(WAIT)
        other.bind(("127.0.0.1", 0))
        other.sendto(packet(Shutter(cameras=0x01)), sim.udp_address)  # another host: its first shutter
        other.recvfrom(1024)
    udp_host(packet(Shutter(cameras=0x01)))  # the first host repeats its order: not executed
    assert sim.call(lambda: sim.pod.photos) == 2
    assert sim.snapshot().repeats == 1


# ---- sub frames, bad packets, faults, timeouts ---------------------------------------


def test_sub_frame_request(udp_host: Callable[[bytes], GcuPacket]) -> None:
    answer = udp_host(packet(sub_request=0x01))
    assert answer.sub is not None and answer.sub.header == 0x01 and answer.sub.pod_code == PodCode.D_90AI
    assert udp_host(packet(sub_request=0x00)).sub is None  # no request: bytes 37-68 all zero
    assert udp_host(packet(sub_request=0x07)).sub is None  # an illegal header: all zero too


def test_bad_crc_is_dropped_and_counted_over_udp(sim: Simulator, udp_host: Callable[[bytes], GcuPacket]) -> None:
    bad = bytearray(packet(Record(cameras=0x01)))
    bad[-1] ^= 0xFF
    good = packet(Shutter(cameras=0x01))
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.settimeout(WAIT)
    with sock:
        sock.bind(("127.0.0.1", 0))
        sock.sendto(bytes(bad), sim.udp_address)
        sock.sendto(good, sim.udp_address)
        reply, _ = sock.recvfrom(1024)
        sock.settimeout(0)
        with pytest.raises(BlockingIOError):
            sock.recvfrom(1024)
    answer = decode(reply)
    assert isinstance(answer, GcuPacket) and answer.feedback.order == Shutter.ORDER  # the only answer
    stats = sim.snapshot()
    assert (stats.crc_errors, stats.received, stats.answered) == (1, 1, 1)
    assert sim.call(lambda: sim.pod.recording) is False


def test_bad_crc_is_dropped_and_counted_over_tcp(sim: Simulator) -> None:
    bad = bytearray(packet(Record(cameras=0x01)))
    bad[40] ^= 0x55
    with socket.create_connection(sim.tcp_address, timeout=WAIT) as sock:
        sock.sendall(bytes(bad) + packet(Shutter(cameras=0x01)))
        reply = b""
        while len(reply) < 73:
            reply += sock.recv(1024)
    answer = decode(reply)
    assert isinstance(answer, GcuPacket) and answer.feedback.order == Shutter.ORDER
    assert sim.snapshot().crc_errors == 1


@pytest.mark.parametrize("kind", ["udp", "tcp"])
def test_fault_injection_loss_and_corruption(kind: str, make_sim: SimFactory, connect: ClientFactory) -> None:
    sim = make_sim(PodCode.D_90AI, faults=Faults(drop=0.1, corrupt=0.1, split=0.1, seed=7))
    client = connect(kind, sim)
    assert client.send(HeadLock()).ok
    for _ in range(2):  # the same order twice, through lost and damaged answers
        assert client.send(Record(cameras=0x01)).ok
    assert client.send(ZoomTo(cameras=0x01, zoom=-100)).ok
    client.set_rates(pitch_dps=-20.0)
    state = client.wait_for(lambda s: s.zoom_x == 10.0 and s.pitch_deg < -1.0)  # -20/10x = -2 deg/s
    assert state.mode == PodMode.HEAD_LOCK and state.sub is not None and not state.sub.camera_status.recording
    client.release_control()
    stats = sim.snapshot()
    assert stats.dropped > 0 and stats.corrupted > 0 and stats.split > 0
    assert client.stats.crc_errors > 0  # corrupted answers were dropped by the client's parser
    assert stats.executed == 4  # nothing executed twice, nothing lost


def test_delayed_answers(make_sim: SimFactory, connect: ClientFactory) -> None:
    sim = make_sim(PodCode.D_90AI, faults=Faults(delay=0.3, delay_s=0.03, seed=3))
    client = connect("udp", sim)
    for command in (HeadLock(), EulerControl(), Shutter(cameras=0x01), HeadFollow()):
        assert client.send(command).ok
    assert client.wait_for(lambda s: s.mode == PodMode.HEAD_FOLLOW)
    assert sim.snapshot().delayed > 0


def test_a_silent_pod_raises_a_clear_timeout(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim, timeout=0.3)
    client.wait_state()
    sim.pause()
    with pytest.raises(CommandTimeout, match="not answering") as info:
        client.send(Shutter(cameras=0x01))
    assert isinstance(info.value.command, Shutter)
    with pytest.raises(GcuTimeout, match="not answering"):
        client.wait_state()
    with pytest.raises(GcuTimeout):
        client.latest(max_age=0.2)
    sim.resume()
    assert client.wait_state(timeout=WAIT).seq > 0
    assert client.send(Shutter(cameras=0x01), timeout=WAIT).ok


def test_no_gcu_at_all(connect: ClientFactory) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as unused:
        unused.bind(("127.0.0.1", 0))
        port = unused.getsockname()[1]
        client = Client.udp("127.0.0.1", port, rate_hz=100.0, timeout=0.2).start()
        try:
            with pytest.raises(CommandTimeout, match="no answer yet"):
                client.send(Shutter(cameras=0x01))
        finally:
            client.close()


def test_commands_are_validated_when_submitted(sim: Simulator, connect: ClientFactory) -> None:
    client = connect("udp", sim)
    with pytest.raises(ValueError, match="zoom_to.zoom"):
        client.send(ZoomTo(cameras=1, zoom=0))
    with pytest.raises(ValueError, match="null command"):
        client.send(Null())
