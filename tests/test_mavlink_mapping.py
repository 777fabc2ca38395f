"""The mapping tables of the MAVLink bridge (tools/xfgcu_mavlink/mapping.py), tested both ways.

MAVLink -> GCU: every row has an example input; sent through a real bridge to the virtual
GCU, it makes the pod execute exactly the row's orders (as `on_execute` of the simulator
sees them), and each row's example is the only way the test reaches that row.
GCU -> MAVLink: each GCU order is listed under exactly the rows that were seen to send it;
the error bits map to failure flags and back; the acknowledgement table matches what the
bridge answers; the numbers the tables take from the spec are the spec's.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

from xfgcu import (  # noqa: E402
    AngleControl,
    Command,
    EulerControl,
    Focus,
    GazeGuide,
    GcuMain,
    GcuPacket,
    GcuSub,
    HeadFollow,
    HeadLock,
    Neutral,
    Record,
    Shutter,
    Track,
    TrackAction,
    ZoomIn,
    ZoomOut,
    ZoomStop,
    ZoomTo,
    supports,
)
from xfgcu.v0_2.enums import MODEL_NAMES  # noqa: E402
from xfgcu_mavlink import mapping  # noqa: E402


def test_the_readme_shows_the_tables() -> None:
    readme = (ROOT / "README.md").read_text()
    assert mapping.render_markdown() in readme, "README.md: paste the output of `python -m xfgcu_mavlink.mapping`"


def test_the_numbers_taken_from_the_spec() -> None:
    spec = yaml.safe_load((ROOT / "spec" / "gcu-v2.0.6.yaml").read_text())
    commands = {c["name"]: c for c in spec["commands"]}
    params = {name: {p["name"]: p for p in c["params"] if "name" in p} for name, c in commands.items()}
    for name in ("x0", "y0", "x1", "y1"):
        assert params["track"][name]["range"] == [0, mapping.SCREEN_SPAN]
    assert params["zoom_to"]["zoom"]["range"][1] == [1, mapping.ZOOM_RATIO_SPAN]
    for name, resolution in mapping.GAZE_RESOLUTION.items():
        assert params["gaze_guide"][name]["scale"] == resolution
    for name, raw_range in mapping.GAZE_RAW_RANGE.items():
        assert params["gaze_guide"][name]["range"] == list(raw_range)


def test_every_route_has_a_unique_key_and_known_orders() -> None:
    from xfgcu import COMMANDS

    assert len(mapping.BY_KEY) == len(mapping.ROUTES)
    for route in mapping.ROUTES:
        assert all(order in COMMANDS for order in route.orders), route
    with pytest.raises(KeyError):
        mapping.route("MAV_CMD_DO_DIGICAM_CONTROL")
    # the manager's inputs (not taken with --no-manager) are rows of the table, and the device's own is not one
    assert set(mapping.MANAGER_INPUTS) <= {r.mavlink for r in mapping.ROUTES}
    assert "GIMBAL_DEVICE_SET_ATTITUDE" not in mapping.MANAGER_INPUTS


# ---- MAVLink -> GCU, end to end -----------------------------------------------------------

from mavlink_peers import Rig, mav, wait_until  # noqa: E402
from xfgcu_mavlink.attitude import euler_to_quaternion  # noqa: E402

GIMBAL, CAMERA = 154, 100
NAN = math.nan
Q_DOWN_EAST = euler_to_quaternion(0.0, math.radians(-40), math.radians(90))
Q_NAN = (NAN, NAN, NAN, NAN)
DEV = {
    "lock": mav.GIMBAL_DEVICE_FLAGS_YAW_LOCK,
    "vehicle": mav.GIMBAL_DEVICE_FLAGS_YAW_IN_VEHICLE_FRAME,
    "neutral": mav.GIMBAL_DEVICE_FLAGS_NEUTRAL,
}
MGR = {
    "lock": mav.GIMBAL_MANAGER_FLAGS_YAW_LOCK,
    "vehicle": mav.GIMBAL_MANAGER_FLAGS_YAW_IN_VEHICLE_FRAME,
    "neutral": mav.GIMBAL_MANAGER_FLAGS_NEUTRAL,
}
Send = Callable[[Rig], Any]


def device(flag: str, q: Any, rates: tuple[float, float, float] = (NAN, NAN, NAN)) -> Send:
    return lambda rig: rig.autopilot.send_to_bridge(mav.MAVLink_gimbal_device_set_attitude_message(1, GIMBAL, DEV[flag], q, *rates))


def manager_attitude(flag: str, q: Any, rates: tuple[float, float, float] = (NAN, NAN, NAN)) -> Send:
    return lambda rig: rig.gcs.mav.gimbal_manager_set_attitude_send(1, GIMBAL, MGR[flag], GIMBAL, q, *rates)


def manager_pitchyaw(flag: str, pitch: float, yaw: float, pitch_rate: float = NAN, yaw_rate: float = NAN) -> Send:
    return lambda rig: rig.gcs.mav.gimbal_manager_set_pitchyaw_send(1, GIMBAL, MGR[flag], GIMBAL, pitch, yaw, pitch_rate, yaw_rate)


def command(target: int, cmd: int, *params: float, result: int = mav.MAV_RESULT_ACCEPTED) -> Send:
    def send(rig: Rig) -> None:
        ack = rig.command(target, cmd, *params)
        assert ack.result == result, (cmd, params, ack)

    return send


def pitchyaw_cmd(flag: str, pitch: float, yaw: float, pitch_rate: float = NAN, yaw_rate: float = NAN) -> Send:
    return command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, pitch, yaw, pitch_rate, yaw_rate, MGR[flag], 0, GIMBAL)


def setpoint_examples(name: str, make: Callable[..., Send]) -> dict[tuple[str, str], Send]:
    if make is device or make is manager_attitude:
        angles = {"lock": Q_DOWN_EAST, "vehicle": Q_DOWN_EAST}
        return {
            (name, "angles, yaw in earth frame"): make("lock", angles["lock"]),
            (name, "angles, yaw in vehicle frame"): make("vehicle", angles["vehicle"]),
            (name, "rates, yaw in earth frame"): make("lock", Q_NAN, (0.0, 0.1, 0.0)),
            (name, "rates, yaw in vehicle frame"): make("vehicle", Q_NAN, (0.0, 0.0, 0.1)),
            (name, "neutral flag"): make("neutral", Q_NAN),
        }
    rad = 1.0 if make is pitchyaw_cmd else math.pi / 180
    return {
        (name, "angles, yaw in earth frame"): make("lock", -40 * rad, 90 * rad),
        (name, "angles, yaw in vehicle frame"): make("vehicle", -40 * rad, 10 * rad),
        (name, "rates, yaw in earth frame"): make("lock", NAN, NAN, 5 * rad, 0.0),
        (name, "rates, yaw in vehicle frame"): make("vehicle", NAN, NAN, 0.0, 5 * rad),
        (name, "neutral flag"): make("neutral", NAN, NAN),
    }


def examples(rig: Rig) -> dict[tuple[str, str], Send]:
    f = rig.autopilot.flight
    out: dict[tuple[str, str], Send] = {}
    out.update(setpoint_examples("GIMBAL_DEVICE_SET_ATTITUDE", device))
    out.update(setpoint_examples("GIMBAL_MANAGER_SET_ATTITUDE", manager_attitude))
    out.update(setpoint_examples("GIMBAL_MANAGER_SET_PITCHYAW", manager_pitchyaw))
    out.update(setpoint_examples("MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW", pitchyaw_cmd))
    unsupported = mav.MAV_RESULT_UNSUPPORTED
    out.update(
        {
            ("MAV_CMD_DO_SET_ROI_LOCATION", ""): command(
                GIMBAL, mav.MAV_CMD_DO_SET_ROI_LOCATION, 0, 0, 0, 0, f.lat_deg, f.lon_deg + 0.001, f.alt_m
            ),
            ("MAV_CMD_DO_SET_ROI_NONE", ""): command(GIMBAL, mav.MAV_CMD_DO_SET_ROI_NONE),
            ("MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE", ""): command(GIMBAL, mav.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE, -2, -2, -1, -1),
            ("MAV_CMD_IMAGE_START_CAPTURE", "one image"): command(CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 0, 1, 1),
            ("MAV_CMD_IMAGE_START_CAPTURE", "interval or several images"): command(
                CAMERA, mav.MAV_CMD_IMAGE_START_CAPTURE, 0, 2, 0, 1, result=unsupported
            ),
            ("MAV_CMD_VIDEO_STOP_CAPTURE", "not recording"): command(CAMERA, mav.MAV_CMD_VIDEO_STOP_CAPTURE),
            ("MAV_CMD_VIDEO_START_CAPTURE", "not recording"): command(CAMERA, mav.MAV_CMD_VIDEO_START_CAPTURE),
            ("MAV_CMD_VIDEO_START_CAPTURE", "recording"): command(CAMERA, mav.MAV_CMD_VIDEO_START_CAPTURE),
            ("MAV_CMD_VIDEO_STOP_CAPTURE", "recording"): command(CAMERA, mav.MAV_CMD_VIDEO_STOP_CAPTURE),
            ("MAV_CMD_SET_CAMERA_ZOOM", "continuous in"): command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, 1),
            ("MAV_CMD_SET_CAMERA_ZOOM", "continuous out"): command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, -1),
            ("MAV_CMD_SET_CAMERA_ZOOM", "continuous stop"): command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_CONTINUOUS, 0),
            ("MAV_CMD_SET_CAMERA_ZOOM", "range"): command(CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_RANGE, 25),
            ("MAV_CMD_SET_CAMERA_ZOOM", "other zoom types"): command(
                CAMERA, mav.MAV_CMD_SET_CAMERA_ZOOM, mav.ZOOM_TYPE_STEP, 1, result=unsupported
            ),
            ("MAV_CMD_SET_CAMERA_FOCUS", "auto"): command(CAMERA, mav.MAV_CMD_SET_CAMERA_FOCUS, mav.FOCUS_TYPE_AUTO),
            ("MAV_CMD_SET_CAMERA_FOCUS", "other focus types"): command(
                CAMERA, mav.MAV_CMD_SET_CAMERA_FOCUS, mav.FOCUS_TYPE_STEP, 1, result=unsupported
            ),
            ("MAV_CMD_CAMERA_TRACK_POINT", ""): command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_POINT, 0.5, 0.5, 0.05),
            ("MAV_CMD_CAMERA_TRACK_RECTANGLE", ""): command(CAMERA, mav.MAV_CMD_CAMERA_TRACK_RECTANGLE, 0.1, 0.2, 0.3, 0.4),
            ("MAV_CMD_CAMERA_STOP_TRACKING", ""): command(CAMERA, mav.MAV_CMD_CAMERA_STOP_TRACKING),
            ("MAV_CMD_SET_CAMERA_MODE", ""): command(CAMERA, mav.MAV_CMD_SET_CAMERA_MODE, 0, mav.CAMERA_MODE_VIDEO),
            ("MAV_CMD_REQUEST_MESSAGE", "a message the bridge sends"): command(
                CAMERA, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_CAMERA_CAPTURE_STATUS
            ),
            ("MAV_CMD_REQUEST_MESSAGE", "other messages"): command(
                CAMERA, mav.MAV_CMD_REQUEST_MESSAGE, mav.MAVLINK_MSG_ID_BATTERY_STATUS, result=unsupported
            ),
        }
    )
    return out


def test_each_row_sends_its_orders_to_the_pod_and_nothing_else() -> None:
    with Rig() as rig:
        rows = examples(rig)
        assert set(rows) == set(mapping.BY_KEY), "an example for every row, and a row for every example"
        seen: dict[int, set[tuple[str, str]]] = {}
        for key, send in rows.items():
            route = mapping.BY_KEY[key]
            before = len(rig.executed)
            send(rig)
            if route.orders:
                want = before + len(route.orders)
                assert wait_until(lambda want=want: len(rig.executed) >= want, 3.0), key
            else:
                time.sleep(0.15)  # anything sent would have been answered by now
            got = tuple(c.order for c, _f in rig.executed[before:])
            assert got == route.orders, f"{key}: the pod executed {got}, the table says {route.orders}"
            assert all(fb.state_name == "success" for _c, fb in rig.executed[before:]), key
            for order in got:
                seen.setdefault(order, set()).add(key)
            if key[1] == "neutral flag":
                wait_until(lambda: not rig.pod(lambda p: p.neutral), 3.0)  # let it settle before the next mode
        # the table read from the GCU side: the rows of each order are those seen to send it
        for order, keys in seen.items():
            assert {r.key for r in mapping.routes_of_order(order)} == keys, hex(order)


# ---- GCU -> MAVLink -----------------------------------------------------------------------


def offline_bridge(model: int | None = None) -> Any:
    """A bridge that is not started (no sockets): its message builders and support checks."""
    from xfgcu.client import Client
    from xfgcu_mavlink.bridge import Bridge, Config, MavLink

    return Bridge(Client.tcp("127.0.0.1", 9), MavLink("udpout:127.0.0.1:9", 1, (GIMBAL, CAMERA)), Config(model=model))


def gcu_state(sub: GcuSub, main: GcuMain | None = None) -> Any:
    from xfgcu.client import GcuState

    return GcuState(GcuPacket(main or GcuMain(), sub), sub, time.monotonic(), 1)


def test_error_bits_and_failure_flags_both_ways() -> None:
    bridge = offline_bridge()
    flag_of = dict(mapping.FAILURE_FLAGS)
    bit_of = {flag: bit for bit, flag in mapping.FAILURE_FLAGS}
    assert len(bit_of) == len(flag_of)
    for bit, flag in mapping.FAILURE_FLAGS:
        sub = GcuSub(header=0x01)
        sub.error_code = sub.error_code.replace(**{bit: True})
        flags = bridge.failure_flags(gcu_state(sub))
        assert flags == getattr(mav, flag), bit
        names = [
            n for n, v in mav.enums["GIMBAL_DEVICE_ERROR_FLAGS"].items() if v.name != "GIMBAL_DEVICE_ERROR_FLAGS_ENUM_END" and flags & n
        ]
        assert [bit_of[mav.enums["GIMBAL_DEVICE_ERROR_FLAGS"][n].name] for n in names] == [bit]
    sub = GcuSub(header=0x01)
    sub.error_code = sub.error_code.replace(gnss_unpositioned=True, reserved_b0_6=0x7F, reserved_b8_12=0x1F)
    assert bridge.failure_flags(gcu_state(sub)) == 0  # not a failure of the gimbal
    assert bridge.failure_flags(None) == mav.GIMBAL_DEVICE_ERROR_FLAGS_COMMS_ERROR  # a silent GCU


def test_the_attitude_status_carries_the_documents_angles() -> None:
    from xfgcu_mavlink.attitude import quaternion_to_euler

    bridge = offline_bridge()
    main = GcuMain()
    main.abs_roll_deg, main.abs_pitch_deg, main.abs_yaw_deg = 2.5, -35.0, 250.0
    main.rel_angle_z_deg = -40.0
    main.ang_vel_x_dps, main.ang_vel_y_dps, main.ang_vel_z_dps = -3.0, 1.5, 4.0
    bridge.client._state = gcu_state(GcuSub(header=0x01), main)
    status = bridge.gimbal_device_attitude_status()
    roll, pitch, yaw = (math.degrees(a) for a in quaternion_to_euler(tuple(status.q)))
    assert (roll, pitch, yaw) == pytest.approx((2.5, -35.0, 250.0 - 360.0))
    assert math.degrees(status.delta_yaw) == pytest.approx(-40.0)
    rates = (status.angular_velocity_x, status.angular_velocity_y, status.angular_velocity_z)
    assert tuple(math.degrees(r) for r in rates) == pytest.approx((1.5, 3.0, 4.0))  # roll +Y, pitch -X, yaw +Z
    assert status.gimbal_device_id == 0 and status.flags & mav.GIMBAL_DEVICE_FLAGS_YAW_IN_EARTH_FRAME


def test_limits_come_from_the_spec_ranges() -> None:
    info = offline_bridge().gimbal_device_information()
    degrees = [
        round(math.degrees(v), 2) for v in (info.roll_min, info.roll_max, info.pitch_min, info.pitch_max, info.yaw_min, info.yaw_max)
    ]
    assert degrees == [-90.0, 90.0, -180.0, 179.99, -180.0, 179.99]  # abs_roll, abs_pitch, rel_angle_z documented ranges


ONE_OF_EACH: list[Command] = [
    EulerControl(),
    AngleControl(),
    HeadLock(),
    HeadFollow(),
    Neutral(),
    GazeGuide(lon=0, lat=0, alt=0),
    Shutter(cameras=1),
    Record(cameras=1),
    ZoomIn(cameras=1),
    ZoomOut(cameras=1),
    ZoomStop(cameras=1),
    ZoomTo(cameras=1, zoom=5000),
    Focus(),
    Track(TrackAction.START, 0, 0, 10, 10),
]


def test_unsupported_wherever_the_support_matrix_says_the_model_cannot() -> None:
    from xfgcu_mavlink.bridge import CommandIn, Job

    assert {c.order for c in ONE_OF_EACH} == {o for r in mapping.ROUTES for o in r.orders}
    cmd = CommandIn(0, (0.0,) * 7, (255, 190), CAMERA)
    cases = 0
    for code, name in MODEL_NAMES.items():
        bridge = offline_bridge(code)
        for command in ONE_OF_EACH:
            if supports(code, command.order):
                continue
            outcome = bridge.run(Job(cmd, mapping.ROUTES[0], [Shutter(cameras=1), command] if command.order != 0x20 else [command], CAMERA))
            assert outcome.result == "MAV_RESULT_UNSUPPORTED", (name, command)
            assert name in outcome.why
            cases += 1
    assert cases >= 10  # the matrix has gaps for several of these orders (D-90AI cannot track, ...): 10 since Z-1Pro zooms to a rate
    results = {result for _when, result, _p in mapping.ACKS if result.startswith("MAV_RESULT_")}
    assert all(hasattr(mav, r) for r in results)


@pytest.mark.parametrize("kind", ["GIMBAL_DEVICE", "GIMBAL_MANAGER"])
def test_the_yaw_frame_flags_take_precedence_over_yaw_lock(kind: str) -> None:
    """MAVLink (common.xml, GIMBAL_DEVICE_SET_ATTITUDE): YAW_IN_VEHICLE_FRAME / YAW_IN_EARTH_FRAME say the frame
    of the yaw; only when neither is set does YAW_LOCK say it. An angle in the vehicle frame is the
    pod's angle control (yaw relative to the carrier), in the earth frame its Euler control."""
    from xfgcu import Order

    bridge = offline_bridge()
    enc = mav.MAVLink(None, srcSystem=1, srcComponent=1)
    parser = mav.MAVLink(None)
    lock, vehicle, earth = (getattr(mav, f"{kind}_FLAGS_{name}") for name in ("YAW_LOCK", "YAW_IN_VEHICLE_FRAME", "YAW_IN_EARTH_FRAME"))
    cases = {
        lock | vehicle: Order.ANGLE_CONTROL,
        vehicle: Order.ANGLE_CONTROL,
        earth: Order.EULER_CONTROL,
        lock | earth: Order.EULER_CONTROL,
        lock: Order.EULER_CONTROL,
        0: Order.ANGLE_CONTROL,
    }
    for flags, order in cases.items():
        if kind == "GIMBAL_DEVICE":
            msg = mav.MAVLink_gimbal_device_set_attitude_message(1, GIMBAL, flags, Q_DOWN_EAST, NAN, NAN, NAN)
        else:
            msg = mav.MAVLink_gimbal_manager_set_attitude_message(1, GIMBAL, flags, GIMBAL, Q_DOWN_EAST, NAN, NAN, NAN)
        bridge.handle(parser.parse_char(msg.pack(enc)))
        assert bridge._setpoint is not None and bridge._setpoint.order == order, (kind, flags)
    if kind == "GIMBAL_MANAGER":  # and MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW's flags (param5)
        from xfgcu_mavlink.bridge import CommandIn, Job

        for flags, order in cases.items():
            planned = bridge.plan(
                CommandIn(mav.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW, (-40, 10, NAN, NAN, flags, 0, GIMBAL), (255, 190), GIMBAL)
            )
            assert isinstance(planned, Job)
            frame = "earth" if order == Order.EULER_CONTROL else "vehicle"
            assert planned.route.case == f"angles, yaw in {frame} frame", flags


def test_capability_flags_follow_the_models_support_matrix() -> None:
    """CAMERA_INFORMATION, GIMBAL_DEVICE_INFORMATION and GIMBAL_MANAGER_INFORMATION of each model (Appendix 8)."""
    from xfgcu import Order

    kinds = set()
    for code in MODEL_NAMES:
        bridge = offline_bridge(code)
        camera = bridge.camera_information().flags
        tracking = mav.CAMERA_CAP_FLAGS_HAS_TRACKING_POINT | mav.CAMERA_CAP_FLAGS_HAS_TRACKING_RECTANGLE
        assert (camera & tracking == tracking) is supports(code, Order.TRACK) and bool(camera & tracking) is supports(code, Order.TRACK)
        assert bool(camera & mav.CAMERA_CAP_FLAGS_HAS_BASIC_FOCUS) is supports(code, Order.FOCUS)
        zoom = supports(code, Order.ZOOM_TO) or supports(code, Order.ZOOM_IN)
        assert bool(camera & mav.CAMERA_CAP_FLAGS_HAS_BASIC_ZOOM) is zoom
        device = bridge.gimbal_device_information().cap_flags
        assert bool(device & mav.GIMBAL_DEVICE_CAP_FLAGS_HAS_NEUTRAL) is supports(code, Order.NEUTRAL)
        manager = bridge.gimbal_manager_information().cap_flags
        assert bool(manager & mav.GIMBAL_MANAGER_CAP_FLAGS_CAN_POINT_LOCATION_GLOBAL) is supports(code, Order.GAZE_GUIDE)
        kinds.add((supports(code, Order.TRACK), supports(code, Order.GAZE_GUIDE)))
    assert len(kinds) > 1  # the models differ (a D-90AI cannot track)
