"""The MAVLink bridge end to end on loopback, with pymavlink playing the autopilot and a ground station.

Virtual GCU (TCP, free port) <- xfgcu client <- bridge -> fake PX4 (tests/mavlink_peers.py:
a router that also streams ATTITUDE, GLOBAL_POSITION_INT, GPS_RAW_INT, SYSTEM_TIME) -> a
pymavlink ground station. Every check reads the pod model (the simulator's state, or the
host packets on the wire) or a MAVLink message that came back, never the bridge's own
bookkeeping alone. Every wait is bounded.
"""

from __future__ import annotations

import json
import math
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from typing import Any

import pytest
from mavlink_peers import ROOT, Rig, mav, wait_until  # noqa: E402
from xfgcu import HostPacket, PodCode, PodMode, decode  # noqa: E402
from xfgcu_mavlink.attitude import euler_to_quaternion, quaternion_to_euler, wrap180  # noqa: E402

GIMBAL, CAMERA = 154, 100
ACCEPTED, FAILED, UNSUPPORTED = mav.MAV_RESULT_ACCEPTED, mav.MAV_RESULT_FAILED, mav.MAV_RESULT_UNSUPPORTED
GPS_EPOCH_UNIX = 315_964_800  # 1980-01-06 00:00:00 UTC as a Unix time (the GPS epoch)


@pytest.fixture
def rig() -> Iterator[Rig]:
    with Rig() as r:
        yield r


def capture_host_packets(rig: Rig) -> list[HostPacket]:
    """Wrap the client's link: every host packet the bridge sends is decoded and kept (the last 50)."""
    seen: list[HostPacket] = []
    link = rig.client.link
    send = link.send

    def spy(data: bytes) -> None:
        packet = decode(data)
        assert isinstance(packet, HostPacket)
        seen.append(packet)
        del seen[:-50]
        send(data)

    link.send = spy  # type: ignore[method-assign]
    return seen


def test_carrier_data_reaches_the_pod_with_the_documents_scales(rig: Rig) -> None:
    f = rig.autopilot.flight
    packets = capture_host_packets(rig)
    assert wait_until(lambda: bool(packets) and packets[-1].sub is not None, 3.0)
    assert wait_until(lambda: rig.pod(lambda p: p.gnss is not None and p.ins_valid), 3.0)
    sub = packets[-1].sub  # on the wire
    assert sub is not None
    assert sub.carrier_lat_deg == pytest.approx(f.lat_deg, abs=1e-7)
    assert sub.carrier_lon_deg == pytest.approx(f.lon_deg, abs=1e-7)
    assert sub.carrier_alt_m == pytest.approx(f.alt_m, abs=1e-3)
    assert sub.relative_height_m == pytest.approx(f.relative_alt_m, abs=1e-3)
    assert sub.satellites == f.satellites
    gnss = rig.pod(lambda p: p.gnss)  # as the pod model reads it
    assert (gnss.lat, gnss.lon, gnss.alt, gnss.relative_height, gnss.satellites) == (
        pytest.approx(f.lat_deg, abs=1e-7),
        pytest.approx(f.lon_deg, abs=1e-7),
        pytest.approx(f.alt_m, abs=1e-3),
        pytest.approx(f.relative_alt_m, abs=1e-3),
        f.satellites,
    )
    roll, pitch, yaw = rig.pod(lambda p: p.carrier)
    assert (roll, pitch, yaw) == (pytest.approx(5.0, abs=0.01), pytest.approx(-3.0, abs=0.01), pytest.approx(100.0, abs=0.01))
    main = packets[-1].main
    assert main.status.ins_valid
    north, east, down = f.vel_ned  # NED in MAVLink; the document's velocity is north, east, up
    assert (main.carrier_vel_north_mps, main.carrier_vel_east_mps, main.carrier_vel_up_mps) == (
        pytest.approx(north, abs=0.051),  # resolution 0.1 m/s
        pytest.approx(east, abs=0.051),
        pytest.approx(-down, abs=0.051),
    )
    # GPS week and millisecond of week of the autopilot's UTC (SYSTEM_TIME), counted from the GPS epoch
    sent_at = time.monotonic()
    host_sub = packets[-1].sub
    assert host_sub is not None
    unix_now = f.unix_s + (sent_at - rig.autopilot._started)
    week, second = divmod(unix_now - GPS_EPOCH_UNIX, 604_800)
    assert host_sub.gnss_week == int(week)
    assert host_sub.gnss_time_ms == pytest.approx(second * 1000, abs=300)


def test_stale_carrier_data_is_marked_invalid(rig: Rig) -> None:
    packets = capture_host_packets(rig)
    assert wait_until(lambda: bool(packets) and packets[-1].main.status.ins_valid, 3.0)
    rig.autopilot.flight.streaming = False  # heartbeats only
    assert wait_until(lambda: not packets[-1].main.status.ins_valid, rig.config.attitude_timeout + 3.0)
    assert wait_until(lambda: packets[-1].sub is None or packets[-1].sub.header == 0, rig.config.position_timeout + 3.0)
    assert rig.pod(lambda p: p.ins_valid) is False
    rig.autopilot.flight.streaming = True
    assert wait_until(lambda: packets[-1].main.status.ins_valid and packets[-1].sub is not None, 2.0)


def test_carrier_data_only_from_the_vehicles_own_system(rig: Rig) -> None:
    """Another vehicle on a shared link (system 2) does not feed the carrier data of this one (system 1)."""
    rig.autopilot.flight.streaming = False  # this vehicle's autopilot goes quiet (heartbeats only)
    other = mav.MAVLink(None, srcSystem=2, srcComponent=1)
    ignored = rig.bridge.stats.mav_ignored
    deadline = time.monotonic() + rig.config.attitude_timeout + 1.5
    while time.monotonic() < deadline:
        for msg in (
            mav.MAVLink_attitude_message(0, 0.5, 0.2, 1.0, 0, 0, 0),
            mav.MAVLink_global_position_int_message(0, 100_000_000, 200_000_000, 10_000, 5_000, 0, 0, 0, 0),
        ):
            rig.autopilot.send_raw_to_bridge(msg.pack(other))
        time.sleep(0.05)
    assert not rig.bridge.carrier.ins_valid(time.monotonic())
    assert wait_until(lambda: not rig.pod(lambda p: p.ins_valid), 2.0)
    lat = rig.bridge.carrier.position[0] if rig.bridge.carrier.position is not None else None
    assert lat == pytest.approx(rig.autopilot.flight.lat_deg, abs=1e-7)  # system 2's 10 deg north never taken
    assert rig.bridge.stats.mav_ignored - ignored >= 40


def test_camera_commands_reach_the_pod_and_are_acknowledged(rig: Rig) -> None:
    ack = rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1)
    assert ack.result == ACCEPTED and ack.get_srcComponent() == CAMERA
    assert rig.pod(lambda p: p.photos) == 1
    captured = rig.wait_message("CAMERA_IMAGE_CAPTURED", src_comp=CAMERA)
    assert captured.image_index == 0 and captured.capture_result == 1
    assert captured.lat == round(rig.autopilot.flight.lat_deg * 1e7)

    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 1.0, 0, 1).result == UNSUPPORTED  # interval capture
    assert rig.pod(lambda p: p.photos) == 1

    assert rig.command(CAMERA, mav.MAV_CMD_VIDEO_START_CAPTURE).result == ACCEPTED
    assert rig.pod(lambda p: p.recording) is True
    assert wait_until(lambda: rig.client.state is not None and rig.client.state.sub.camera_status.recording, 2.0)
    assert rig.command(CAMERA, mav.MAV_CMD_VIDEO_START_CAPTURE).result == ACCEPTED  # already recording: not toggled off
    assert rig.pod(lambda p: p.recording) is True
    rig.wait_message("CAMERA_CAPTURE_STATUS", lambda m: m.video_status == 1, src_comp=CAMERA)
    assert rig.command(CAMERA, mav.MAV_CMD_VIDEO_STOP_CAPTURE).result == ACCEPTED
    assert rig.pod(lambda p: p.recording) is False

    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_RANGE, 50.0).result == ACCEPTED
    assert rig.pod(lambda p: p.zoom[0].target) == pytest.approx(15.0)  # half of the 30x range (the document's example)
    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, 1).result == ACCEPTED
    assert rig.pod(lambda p: p.zoom[0].direction) == 1
    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, 0).result == ACCEPTED
    assert rig.pod(lambda p: p.zoom[0].direction) == 0
    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_FOCAL_LENGTH, 35).result == UNSUPPORTED
    settings = rig.command(CAMERA, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_CAMERA_SETTINGS)
    assert settings.result == ACCEPTED
    zoom_x = rig.client.latest().zoom_x
    level = rig.wait_message("CAMERA_SETTINGS", src_comp=CAMERA).zoomLevel
    assert level == pytest.approx((zoom_x - 1) / 29 * 100, abs=5)

    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_FOCUS, mav.FOCUS_TYPE_AUTO_SINGLE).result == ACCEPTED
    assert rig.pod(lambda p: p.focus_count) == 1
    assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_FOCUS, mav.FOCUS_TYPE_METERS, 20).result == UNSUPPORTED

    assert rig.command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_RECTANGLE, 0.4, 0.4, 0.6, 0.7).result == ACCEPTED
    track = [c for c, _f in rig.executed if c.order == 0x17][-1]
    assert (track.x0, track.y0, track.x1, track.y1) == (4000, 4000, 6000, 7000)
    assert rig.pod(lambda p: p.tracking) is True
    rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS")  # still streaming
    assert rig.command(CAMERA, mav.MAV_CMD_CAMERA_STOP_TRACKING).result == ACCEPTED
    assert rig.pod(lambda p: p.tracking) is False
    assert rig.command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_POINT, 0.5, 0.25, 0.1).result == ACCEPTED
    track = [c for c, _f in rig.executed if c.order == 0x17][-1]
    assert (track.x0, track.y0, track.x1, track.y1) == (4000, 1500, 6000, 3500)

    info = rig.command(CAMERA, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_CAMERA_INFORMATION)
    assert info.result == ACCEPTED
    camera_info = rig.wait_message("CAMERA_INFORMATION", src_comp=CAMERA)
    assert bytes(camera_info.model_name).rstrip(b"\0") == b"D-80AI"
    assert camera_info.flags & mav.CAMERA_CAP_FLAGS_HAS_TRACKING_RECTANGLE
    assert rig.command(CAMERA, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_STORAGE_INFORMATION).result == UNSUPPORTED
    assert rig.command(CAMERA, mav.MAV_CMD_DO_DIGICAM_CONTROL).result == UNSUPPORTED  # not in the tables
    with pytest.raises(AssertionError, match="no COMMAND_ACK"):  # sent to all components: left to the autopilot
        rig.command(0, mav.MAV_CMD_COMPONENT_ARM_DISARM, 1, timeout=0.5)
    assert rig.command(0, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_CAMERA_SETTINGS).result == ACCEPTED


def test_gimbal_manager_and_roi(rig: Rig) -> None:
    ack = rig.command(
        GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, -30, 45, math.nan, math.nan, mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK, 0, GIMBAL
    )
    assert ack.result == ACCEPTED and ack.get_srcComponent() == GIMBAL
    assert rig.pod(lambda p: p.mode) == PodMode.EULER_CONTROL
    assert wait_until(lambda: rig.pod(lambda p: p.absolute()[1:]) == (pytest.approx(-30, abs=0.1), pytest.approx(45, abs=0.1)), 3.0)

    def settled(m: Any) -> bool:
        if any(math.isnan(c) for c in m.q):  # sent before the GCU's first answer
            return False
        _, pitch, yaw = (math.degrees(a) for a in quaternion_to_euler(tuple(m.q)))
        return abs(pitch + 30) < 0.2 and abs(yaw - 45) < 0.2

    status = rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS", settled)
    roll, pitch, yaw = (math.degrees(a) for a in quaternion_to_euler(tuple(status.q)))
    assert (pitch, yaw) == (pytest.approx(-30, abs=0.2), pytest.approx(45, abs=0.2))
    assert status.flags & mav.GIMBAL_DEVICE_FLAGS_YAW_IN_EARTH_FRAME
    assert math.degrees(status.delta_yaw) == pytest.approx(45 - 100, abs=0.2)  # the carrier's yaw is 100 deg
    assert status.failure_flags == 0

    f = rig.autopilot.flight
    ack = rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, f.lat_deg + 0.001, f.lon_deg, f.alt_m - 30)
    assert ack.result == ACCEPTED
    assert rig.pod(lambda p: p.mode) == PodMode.GAZE
    lat, lon, alt = rig.pod(lambda p: p.gaze_point)
    assert (lat, lon, alt) == (
        pytest.approx(f.lat_deg + 0.001, abs=1e-6),
        pytest.approx(f.lon_deg, abs=1e-6),
        pytest.approx(f.alt_m - 30, abs=1e-3),
    )
    assert wait_until(lambda: wrap180(rig.pod(lambda p: p.absolute()[2])) == pytest.approx(0.0, abs=0.5), 3.0)  # north of the carrier
    assert rig.pod(lambda p: p.mode) == PodMode.GAZE and rig.pod(lambda p: p.control_order) == 0x15
    assert rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_NONE).result == ACCEPTED
    assert rig.pod(lambda p: p.mode) == PodMode.HEAD_FOLLOW

    info = rig.command(GIMBAL, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_GIMBAL_MANAGER_INFORMATION)
    assert info.result == ACCEPTED
    manager = rig.wait_message("GIMBAL_MANAGER_INFORMATION", src_comp=GIMBAL)
    assert manager.gimbal_device_id == GIMBAL and manager.cap_flags & mav.GIMBAL_MANAGER_CAP_FLAGS_CAN_POINT_LOCATION_GLOBAL
    assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE, -2, -2, -1, -1).result == ACCEPTED
    rig.wait_message("GIMBAL_MANAGER_STATUS", lambda m: (m.primary_control_sysid, m.primary_control_compid) == (255, 190))
    assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE, -1, -1, 7, 42).result == ACCEPTED  # primary unchanged
    rig.wait_message(
        "GIMBAL_MANAGER_STATUS", lambda m: (m.primary_control_sysid, m.primary_control_compid, m.secondary_control_sysid) == (255, 190, 7)
    )
    assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE, -3, -3, -1, -1).result == ACCEPTED  # released
    rig.wait_message("GIMBAL_MANAGER_STATUS", lambda m: (m.primary_control_sysid, m.secondary_control_compid) == (0, 42))


def test_gimbal_device_set_attitude_as_px4_sends_it(rig: Rig) -> None:
    """PX4 with MNT_MODE_OUT=2 streams GIMBAL_DEVICE_SET_ATTITUDE to the gimbal device."""

    def setpoint(flags: int, q: Any, rates: tuple[float, float, float] = (math.nan,) * 3) -> None:
        rig.autopilot.send_to_bridge(mav.MAVLink_gimbal_device_set_attitude_message(1, GIMBAL, flags, q, *rates))

    q = euler_to_quaternion(0.0, math.radians(-45), math.radians(30))
    for _ in range(10):
        setpoint(mav.GIMBAL_DEVICE_FLAGS_ROLL_LOCK | mav.GIMBAL_DEVICE_FLAGS_PITCH_LOCK | mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK, q)
        time.sleep(0.02)
    assert wait_until(lambda: rig.pod(lambda p: p.mode) == PodMode.EULER_CONTROL, 2.0)
    assert wait_until(lambda: rig.pod(lambda p: p.absolute()[1:]) == (pytest.approx(-45, abs=0.1), pytest.approx(30, abs=0.1)), 3.0)

    q = euler_to_quaternion(0.0, math.radians(-10), math.radians(20))  # yaw relative to the vehicle
    setpoint(mav.GIMBAL_DEVICE_FLAGS_ROLL_LOCK | mav.GIMBAL_DEVICE_FLAGS_PITCH_LOCK | mav.GIMBAL_DEVICE_FLAGS_YAW_IN_VEHICLE_FRAME, q)
    assert wait_until(lambda: rig.pod(lambda p: p.mode) == PodMode.ANGLE_CONTROL, 2.0)
    assert wait_until(lambda: rig.pod(lambda p: p.relative()[2]) == pytest.approx(20, abs=0.1), 3.0)
    assert rig.pod(lambda p: p.absolute()[1]) == pytest.approx(-10, abs=0.1)

    nan_q = (math.nan,) * 4
    before = rig.pod(lambda p: p.absolute()[1])
    for _ in range(25):  # 0.5 s of pitching up at 10 deg/s, yaw locked
        setpoint(mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK, nan_q, (0.0, math.radians(10), 0.0))
        time.sleep(0.02)
    assert rig.pod(lambda p: p.mode) == PodMode.HEAD_LOCK
    assert wait_until(lambda: rig.pod(lambda p: p.absolute()[1]) > before + 2.0, 2.0)
    moved = rig.pod(lambda p: p.absolute()[1])
    time.sleep(1.5)  # the stream stopped: the pod stops too
    assert rig.pod(lambda p: p.absolute()[1]) == pytest.approx(moved, abs=10 * 1.2)
    stopped = rig.pod(lambda p: p.absolute()[1])
    time.sleep(0.3)
    assert rig.pod(lambda p: p.absolute()[1]) == pytest.approx(stopped, abs=0.05)


def test_acknowledgements_tell_the_truth() -> None:
    with Rig(PodCode.D_90AI) as rig:  # the support matrix: a D-90AI cannot track
        ack = rig.command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_POINT, 0.5, 0.5, 0.05)
        assert ack.result == UNSUPPORTED
        assert 0x17 not in rig.orders()
        # fail: gaze needs the carrier's INS, and the autopilot stopped streaming
        rig.autopilot.flight.streaming = False

        def stale() -> (
            bool
        ):  # no attitude for longer than the timeout, and the pod saw it (a late datagram can still arrive on a busy machine)
            at = rig.bridge.carrier.attitude_at
            return at is not None and time.monotonic() - at > rig.config.attitude_timeout + 0.2 and not rig.pod(lambda p: p.ins_valid)

        assert wait_until(stale, 8.0)
        f = rig.autopilot.flight
        ack = rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, f.lat_deg, f.lon_deg, f.alt_m)
        assert (ack.result, ack.result_param2) == (FAILED, 1)
        assert rig.executed[-1][1].state_name == "fail"
        # a silent pod: no answer within the timeout
        rig.sim.pause()
        ack = rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1, timeout=5.0)
        assert (ack.result, ack.result_param2) == (FAILED, 2)
        status = rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS", lambda m: m.failure_flags & mav.GIMBAL_DEVICE_ERROR_FLAGS_COMMS_ERROR)
        assert status is not None
        rig.wait_message("HEARTBEAT", lambda m: m.system_status == mav.MAV_STATE_CRITICAL, src_comp=CAMERA)
        rig.sim.resume()
        assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED
        rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS", lambda m: m.failure_flags == 0)


def test_a_retransmitted_command_is_executed_once(rig: Rig) -> None:
    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED
    again = rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1, confirmation=1)  # as if our ack was lost
    assert again.result == ACCEPTED
    assert rig.pod(lambda p: p.photos) == 1
    assert rig.bridge.stats.duplicates == 1
    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 2).result == ACCEPTED  # a new command
    assert rig.pod(lambda p: p.photos) == 2
    # a new command whose first transmission was lost arrives as a retransmission: it is new all the same
    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 3, confirmation=1).result == ACCEPTED
    assert rig.pod(lambda p: p.photos) == 3


def test_roi_as_command_int(rig: Rig) -> None:
    f = rig.autopilot.flight
    lat, lon = round(f.lat_deg * 1e7), round((f.lon_deg - 0.001) * 1e7)  # COMMAND_INT x, y: degE7
    with rig._lock:
        before = len(rig.received)
    frame = mav.MAV_FRAME_GLOBAL
    rig.gcs.mav.command_int_send(1, GIMBAL, frame, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, 0, 0, lat, lon, f.alt_m)
    assert wait_until(lambda: any(m.get_type() == "COMMAND_ACK" for m in rig.received[before:]), 3.0)
    ack = next(m for m in rig.received[before:] if m.get_type() == "COMMAND_ACK")
    why = (ack.result_param2, rig.bridge.last_error, rig.pod(lambda p: (p.ins_valid, p.gnss is not None, p.mode)), rig.bridge.pod_code)
    assert (ack.command, ack.result) == (mav.MAV_CMD_DO_SET_ROI_LOCATION, ACCEPTED), why
    gaze = [c for c, _f in rig.executed if c.order == 0x15][-1]
    assert (gaze.lat, gaze.lon, gaze.alt) == (lat, lon, round(f.alt_m * 1000))
    assert wait_until(lambda: wrap180(rig.pod(lambda p: p.absolute()[2])) == pytest.approx(-90.0, abs=0.5), 3.0)  # due west


def test_floods_and_malformed_frames_leave_it_running(rig: Rig) -> None:
    rng = random.Random(19)
    good = mav.MAVLink_command_long_message(1, CAMERA, mav.MAV_CMD_SET_CAMERA_FOCUS, 0, mav.FOCUS_TYPE_AUTO, 0, 0, 0, 0, 0, 0)
    frame = bytearray(good.pack(mav.MAVLink(None, 255, 190)))
    for i in range(1500):  # random bytes, truncated frames, bad CRCs
        kind = i % 3
        if kind == 0:
            data = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 300)))
        elif kind == 1:
            data = bytes(frame[: rng.randrange(1, len(frame))])
        else:
            bad = bytearray(frame)
            bad[rng.randrange(10, len(bad))] ^= 0xFF
            data = bytes(bad)
        rig.autopilot.send_raw_to_bridge(data)
    assert wait_until(lambda: rig.bridge.stats.mav_bad > 100, 5.0)
    time.sleep(0.3)  # let it drain the socket
    for _ in range(300):  # a command flood: more than the queue holds
        rig.autopilot.send_raw_to_bridge(bytes(frame))
    assert wait_until(lambda: rig.bridge.stats.queue_full > 0, 5.0)
    assert wait_until(lambda: rig.bridge._jobs.qsize() == 0, 10.0)
    assert rig.bridge._jobs.qsize() <= rig.config.queue
    assert len(rig.bridge._recent) <= 32
    acks = rig.messages("COMMAND_ACK")
    assert any(a.result == mav.MAV_RESULT_TEMPORARILY_REJECTED for a in acks)
    focus = rig.pod(lambda p: p.focus_count)
    accepted = rig.bridge.stats.acks.get("MAV_RESULT_ACCEPTED", 0)  # acks the bridge sent (a few are lost on the way in a flood)
    assert accepted == focus < 300  # every accepted one ran once, the refused ones never
    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED
    stats = rig.bridge.stats
    assert sum(stats.acks.values()) == stats.commands > 100  # each command it got was answered (the kernel drops some of a flood)
    assert rig.bridge.last_error is None or not isinstance(rig.bridge.last_error, AssertionError)


def test_the_gcu_link_drops_and_comes_back(rig: Rig) -> None:
    assert rig.sim.drop_tcp_client()
    assert wait_until(lambda: rig.client.stats.reconnects >= 1, 5.0)
    assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED
    assert "reconnects 1" in rig.bridge.status_line()


def test_a_tcp_mavlink_link_drops_and_comes_back() -> None:
    import socket

    from xfgcu.client import Client
    from xfgcu.sim import Simulator
    from xfgcu_mavlink.bridge import Bridge, Config, MavLink

    with socket.socket() as server, Simulator(PodCode.D_80AI, udp_port=None, tcp_port=0).start() as sim:
        server.bind(("127.0.0.1", 0))
        server.listen(2)
        server.settimeout(5)
        url = f"tcp:127.0.0.1:{server.getsockname()[1]}"
        bridge = Bridge(Client.tcp(*sim.tcp_address), MavLink(url, 1, (GIMBAL, CAMERA)), Config()).start()
        try:
            for _ in range(2):  # the autopilot end closes the link; the bridge connects again
                conn, _addr = server.accept()
                with conn:
                    conn.settimeout(6)
                    parser = mav.MAVLink(None, 255, 190)
                    kinds: set[str] = set()
                    deadline = time.monotonic() + 6
                    while time.monotonic() < deadline and "HEARTBEAT" not in kinds:
                        chunk = conn.recv(4096)
                        assert chunk, "the bridge closed the link"
                        kinds |= {m.get_type() for m in parser.parse_buffer(chunk) or []}
                    assert "HEARTBEAT" in kinds
        finally:
            bridge.stop()


def test_cli_json_log_lines_and_status() -> None:
    from mavlink_peers import FakeAutopilot, free_udp_port
    from xfgcu.sim import Simulator

    with Simulator(PodCode.D_80AI, udp_port=None, tcp_port=0).start() as sim, FakeAutopilot(free_udp_port(), sysid=7) as ap:
        host, port = sim.tcp_address
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "generated" / "python"), str(ROOT / "tools")])}
        args = [sys.executable, "-m", "xfgcu_mavlink", "--gcu", f"tcp:{host}:{port}", "--mavlink", f"udpout:127.0.0.1:{ap.companion_port}"]
        # the vehicle's system id (the autopilot's, 7 here), MAV_COMP_ID_GIMBAL2, MAV_COMP_ID_CAMERA2
        ids = ["--sysid", "7", "--gimbal-compid", "171", "--camera-compid", "101"]
        proc = subprocess.Popen(
            [*args, *ids, "--json", "--status", "0.2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, text=True
        )
        try:
            assert wait_until(lambda: ap.router.bridge_addr is not None and len(ap.messages("HEARTBEAT")) >= 2, 10.0)
            assert wait_until(lambda: len(ap.messages("GIMBAL_DEVICE_ATTITUDE_STATUS")) >= 5, 5.0)
            time.sleep(0.5)
        finally:
            proc.send_signal(signal.SIGTERM)
            out, err = proc.communicate(timeout=10)
    assert proc.returncode == 0, err
    records = [json.loads(line) for line in out.splitlines()]
    assert records[0]["event"] == "start"
    statuses = [r for r in records if r["event"] == "status"]
    assert statuses and statuses[-1]["pod"] == "D-80AI" and statuses[-1]["gcu"]["received"] > 0
    assert statuses[-1]["carrier"]["ins_valid"] is True
    # identity: a heartbeat from each component, with the ids given on the command line
    heartbeats = {(m.get_srcSystem(), m.get_srcComponent(), m.type) for m in ap.messages("HEARTBEAT")}
    assert heartbeats == {(7, 171, mav.MAV_TYPE_GIMBAL), (7, 101, mav.MAV_TYPE_CAMERA)}
    assert {(m.get_srcSystem(), m.get_srcComponent()) for m in ap.messages("GIMBAL_DEVICE_ATTITUDE_STATUS")} == {(7, 171)}
    assert {m.get_srcComponent() for m in ap.messages("CAMERA_CAPTURE_STATUS")} == {101}


def test_device_only_leaves_the_manager_role_to_the_autopilot() -> None:
    """--no-manager (PX4 with MNT_MODE_IN=4 is the gimbal manager): the bridge is a gimbal device and a camera only.

    The manager's messages and commands (ground stations address them to PX4's manager, or broadcast them)
    must not move the pod behind PX4's back: broadcast, they are left to the autopilot (no answer);
    addressed to the gimbal device, they are UNSUPPORTED. PX4's GIMBAL_DEVICE_SET_ATTITUDE still moves it."""
    with Rig(manager=False) as rig:
        executed = len(rig.executed)
        rig.gcs.mav.gimbal_manager_set_pitchyaw_send(
            1, 0, mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK, 0, math.radians(-20), math.radians(30), math.nan, math.nan
        )
        rig.gcs.mav.gimbal_manager_set_attitude_send(
            1, GIMBAL, mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK, GIMBAL, euler_to_quaternion(0, math.radians(-20), 0), math.nan, math.nan, math.nan
        )
        pitchyaw = (-20, 30, math.nan, math.nan, mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK, 0, GIMBAL)
        with pytest.raises(AssertionError, match="no COMMAND_ACK"):  # broadcast: PX4's manager answers it
            rig.command(0, mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, *pitchyaw, timeout=0.5)
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, *pitchyaw).result == UNSUPPORTED
        f = rig.autopilot.flight
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, f.lat_deg, f.lon_deg + 0.001, f.alt_m).result == UNSUPPORTED
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_NONE).result == UNSUPPORTED
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE, -2, -2, -1, -1).result == UNSUPPORTED
        assert rig.command(GIMBAL, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_GIMBAL_MANAGER_INFORMATION).result == UNSUPPORTED
        time.sleep(0.5)  # the setpoint messages would have changed the pod's mode by now
        assert rig.executed[executed:] == [] and rig.pod(lambda p: p.mode) != PodMode.EULER_CONTROL
        assert rig.messages("GIMBAL_MANAGER_STATUS") == [] and rig.messages("GIMBAL_MANAGER_INFORMATION") == []

        q = euler_to_quaternion(0.0, math.radians(-25), math.radians(40))
        flags = mav.GIMBAL_DEVICE_FLAGS_ROLL_LOCK | mav.GIMBAL_DEVICE_FLAGS_PITCH_LOCK | mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK
        for _ in range(5):
            rig.autopilot.send_to_bridge(mav.MAVLink_gimbal_device_set_attitude_message(1, GIMBAL, flags, q, math.nan, math.nan, math.nan))
            time.sleep(0.02)
        assert wait_until(lambda: rig.pod(lambda p: p.mode) == PodMode.EULER_CONTROL, 2.0)
        assert wait_until(lambda: rig.pod(lambda p: p.absolute()[1:]) == (pytest.approx(-25, abs=0.1), pytest.approx(40, abs=0.1)), 3.0)
        assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED  # still the camera
        assert rig.pod(lambda p: p.photos) == 1
        rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS", src_comp=GIMBAL)
        assert rig.messages("GIMBAL_MANAGER_STATUS") == []


def test_bad_parameters_are_denied_and_failed_cameras_are_named() -> None:
    """The acknowledgement table's DENIED row and its FAILED row with result_param2 3 (failed cameras)."""
    # cameras 1 and 3: a D-80AI has camera 1 only (its profile: no thermal camera), so the pod names camera 3 as failed
    with Rig(PodCode.D_80AI, cameras=0x05) as rig:
        executed = len(rig.executed)
        assert rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_RANGE, 150.0).result == mav.MAV_RESULT_DENIED
        assert rig.command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_POINT, math.nan, 0.5, 0.1).result == mav.MAV_RESULT_DENIED
        assert rig.command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_RECTANGLE, 0.1, 0.1, 3.0, 0.5).result == mav.MAV_RESULT_DENIED
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, 91.0, 8.0, 400.0).result == mav.MAV_RESULT_DENIED
        assert rig.command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, math.nan, math.nan, math.nan, math.nan, 0, 0, GIMBAL).result == (
            mav.MAV_RESULT_DENIED
        )
        assert rig.executed[executed:] == []  # nothing of a denied command reached the pod
        ack = rig.command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, 1)
        assert (ack.result, ack.result_param2) == (FAILED, 3)
        feedback = rig.executed[-1][1]
        assert rig.executed[-1][0].order == 0x22 and feedback.state == 0x04  # the pod's execution state: camera 3's bit
        assert rig.pod(lambda p: p.zoom[0].direction) == 1  # camera 1 zooms all the same; the ack says not all did


def test_gimbal_device_information_and_a_steady_attitude_status(rig: Rig) -> None:
    info_ack = rig.command(GIMBAL, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_GIMBAL_DEVICE_INFORMATION)
    assert info_ack.result == ACCEPTED and info_ack.get_srcComponent() == GIMBAL
    info = rig.wait_message("GIMBAL_DEVICE_INFORMATION", src_comp=GIMBAL)
    assert info.vendor_name.rstrip("\0") == "XF"  # char[32] in pymavlink: a str
    assert info.model_name.rstrip("\0") == "D-80AI"  # the pod code of the GCU's sub frame (Appendix 7)
    # the model sends the document's example versions (Appendix 2: hardware 0x1F = V3.1, firmware 0x32 = V5.0)
    assert (info.hardware_version, info.firmware_version) == (3 | 1 << 8, 5)
    assert [round(math.degrees(v)) for v in (info.roll_min, info.roll_max, info.pitch_min, info.pitch_max)] == [-90, 90, -180, 180]
    want = (
        mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_PITCH_AXIS
        | mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_YAW_AXIS
        | mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_YAW_LOCK
        | mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_YAW_FOLLOW
        | mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_NEUTRAL
    )
    assert info.cap_flags & want == want
    # GIMBAL_DEVICE_ATTITUDE_STATUS at a steady rate (--attitude-hz, 20 by default): counted over 2 s of the
    # bridge's own clock (time_boot_ms), with room for a loaded machine
    first = rig.wait_message("GIMBAL_DEVICE_ATTITUDE_STATUS", src_comp=GIMBAL).time_boot_ms
    assert wait_until(lambda: rig.messages("GIMBAL_DEVICE_ATTITUDE_STATUS")[-1].time_boot_ms - first >= 2000, 6.0)
    stamps = [m.time_boot_ms for m in rig.messages("GIMBAL_DEVICE_ATTITUDE_STATUS") if first < m.time_boot_ms <= first + 2000]
    assert 20 <= len(stamps) <= 42, len(stamps)  # 40 at 20 Hz
    assert max(b - a for a, b in zip(stamps, stamps[1:], strict=False)) < 500


def test_the_peer_table_is_bounded() -> None:
    """A ground station per heartbeat source is remembered to greet it; a flood of new sources does not grow it."""
    with Rig() as rig:
        enc = mav.MAVLink(None, srcSystem=0, srcComponent=0)
        for i in range(200):
            enc.srcSystem, enc.srcComponent = 2 + i % 200, 190
            rig.autopilot.send_raw_to_bridge(mav.MAVLink_heartbeat_message(mav.MAV_TYPE_GCS, 8, 0, 0, 4, 3).pack(enc))
        assert wait_until(lambda: rig.bridge.stats.mav_received > 200, 5.0)
        assert len(rig.bridge._peers) <= 16
        assert rig.command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1).result == ACCEPTED


def test_a_udpout_link_is_bound_where_it_sends() -> None:
    """udpout to a peer on loopback listens on loopback only (pymavlink would bind it to 0.0.0.0 at the first send)."""
    from xfgcu_mavlink.bridge import MavLink

    link = MavLink("udpout:127.0.0.1:9", 1, (GIMBAL, CAMERA))
    link.open()
    try:
        link.send(GIMBAL, mav.MAVLink_heartbeat_message(mav.MAV_TYPE_GIMBAL, mav.MAV_AUTOPILOT_INVALID, 0, 0, 4, 3))
        assert link.conn.port.getsockname()[0] == "127.0.0.1"
    finally:
        link.close()
