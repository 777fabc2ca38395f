"""A real MAVSDK client (mavsdk 4.x from PyPI: its native libcmavsdk ships in the wheel) drives the bridge.

MAVSDK connects as a ground station to the fake PX4 (tests/mavlink_peers.py), which routes
to the bridge as PX4 routes to its companion computer. MAVSDK discovers the gimbal (through
GIMBAL_MANAGER_INFORMATION) and the camera (CAMERA_INFORMATION) on its own; its Gimbal and
Camera plugins then point the gimbal, take a photo, start and stop video, zoom and track.
Each action is checked at the pod model of the virtual GCU, and MAVSDK's result (which it
takes from our COMMAND_ACK) is checked against what the model can do.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import AsyncIterator, Callable
from typing import Any, TypeVar

import pytest
from mavlink_peers import Rig, wait_until  # noqa: E402
from mavsdk.asyncio.plugins.camera import CameraAsync  # noqa: E402
from mavsdk.asyncio.plugins.gimbal import ControlMode, GimbalAsync, GimbalMode, SendMode  # noqa: E402
from xfgcu import PodCode, PodMode  # noqa: E402
from xfgcu_mavlink.attitude import wrap180  # noqa: E402

T = TypeVar("T")


async def first(gen: AsyncIterator[T], ok: Callable[[T], bool], timeout: float) -> T:
    async def scan() -> T:
        async for item in gen:
            if ok(item):
                return item
        raise AssertionError("the subscription ended")

    return await asyncio.wait_for(scan(), timeout)


async def connect(rig: Rig) -> tuple[Any, Any, Any]:
    from mavsdk.asyncio import ComponentType, Configuration, Mavsdk

    mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    await mavsdk.add_any_connection(f"udpin://127.0.0.1:{rig.autopilot.ground_addr[1]}")
    system = await mavsdk.first_autopilot(timeout_s=5.0)
    assert system is not None, "MAVSDK saw no autopilot"
    return mavsdk, GimbalAsync(system), CameraAsync(system)


def mavsdk_rig(model: int) -> Rig:
    # the fake PX4 sends to MAVSDK's udpin port: MAVSDK answers to where that came from
    return Rig(model, ground_station=False)


def test_mavsdk_gimbal_and_camera_reach_the_pod() -> None:
    rig = mavsdk_rig(PodCode.D_80AI)
    rig.start()
    try:
        asyncio.run(asyncio.wait_for(_drive(rig), 40))
    finally:
        rig.stop()


async def _drive(rig: Rig) -> None:
    mavsdk, gimbal, camera = await connect(rig)
    try:
        gimbals = await first(gimbal.subscribe_gimbal_list(), lambda g: bool(g.gimbals), 10)
        item = gimbals.gimbals[0]
        assert item.gimbal_manager_component_id == 154 and item.gimbal_device_id == 154
        cameras = await first(camera.subscribe_camera_list(), lambda c: bool(c.cameras), 10)
        cam = cameras.cameras[0]
        assert cam.component_id == 100 and cam.model_name == "D-80AI" and cam.vendor_name == "XF"
        gid = item.gimbal_id

        await gimbal.take_control(gid, ControlMode.PRIMARY)
        await gimbal.set_angles(gid, 0.0, -30.0, 60.0, GimbalMode.YAW_LOCK, SendMode.ONCE)
        assert rig.pod(lambda p: p.mode) == PodMode.EULER_CONTROL
        assert wait_until(lambda: rig.pod(lambda p: p.absolute()[1:]) == (pytest.approx(-30, abs=0.1), pytest.approx(60, abs=0.1)), 3)
        # MAVSDK's own reading of GIMBAL_DEVICE_ATTITUDE_STATUS: the pod's absolute angles
        attitude = await first(
            gimbal.subscribe_attitude(),
            lambda a: abs(a.euler_angle_north.pitch_deg + 30) < 0.2 and abs(a.euler_angle_north.yaw_deg - 60) < 0.2,
            5,
        )
        assert attitude.euler_angle_north.roll_deg == pytest.approx(0.0, abs=0.2)
        assert attitude.euler_angle_forward.yaw_deg == pytest.approx(60 - rig.autopilot.flight.yaw_deg, abs=0.2)

        await gimbal.set_angles(gid, 0.0, -10.0, 15.0, GimbalMode.YAW_FOLLOW, SendMode.ONCE)  # yaw relative to the vehicle
        assert rig.pod(lambda p: p.mode) == PodMode.ANGLE_CONTROL
        assert wait_until(lambda: rig.pod(lambda p: p.relative()[2]) == pytest.approx(15, abs=0.1), 3)

        f = rig.autopilot.flight
        await gimbal.set_roi_location(gid, f.lat_deg, f.lon_deg + 0.001, f.alt_m)
        assert rig.pod(lambda p: p.mode) == PodMode.GAZE
        assert wait_until(lambda: wrap180(rig.pod(lambda p: p.absolute()[2])) == pytest.approx(90.0, abs=0.5), 3)  # due east

        photos = rig.pod(lambda p: p.photos)
        await camera.take_photo(cam.component_id)
        assert rig.pod(lambda p: p.photos) == photos + 1

        await camera.start_video(cam.component_id)
        assert rig.pod(lambda p: p.recording) is True
        assert wait_until(lambda: rig.client.latest().sub.camera_status.recording, 2)
        await camera.stop_video(cam.component_id)
        assert rig.pod(lambda p: p.recording) is False

        await camera.zoom_range(cam.component_id, 100.0)
        assert rig.pod(lambda p: p.zoom[0].target) == pytest.approx(30.0)
        await camera.zoom_in_start(cam.component_id)
        await camera.zoom_stop(cam.component_id)
        assert rig.pod(lambda p: p.zoom[0].direction) == 0
        assert [o for o in rig.orders() if o in (0x22, 0x24)][-2:] == [0x22, 0x24]

        await camera.track_rectangle(cam.component_id, 0.25, 0.25, 0.75, 0.5)
        assert rig.pod(lambda p: p.tracking) is True
        await camera.track_stop(cam.component_id)
        assert rig.pod(lambda p: p.tracking) is False
        await camera.track_point(cam.component_id, 0.5, 0.5, 0.1)
        assert rig.pod(lambda p: p.tracking) is True
        await camera.focus_auto_single(cam.component_id)
        assert rig.pod(lambda p: p.focus_count) == 1
        assert not math.isnan(rig.bridge.zoom_level())
    finally:
        mavsdk.destroy()


def test_mavsdk_hears_unsupported_for_what_the_model_cannot_do() -> None:
    from mavsdk.plugins.camera import CameraError

    rig = mavsdk_rig(PodCode.D_90AI)  # Appendix 8: no track
    rig.start()

    async def drive() -> None:
        mavsdk, _gimbal, camera = await connect(rig)
        try:
            cameras = await first(camera.subscribe_camera_list(), lambda c: bool(c.cameras), 10)
            cid = cameras.cameras[0].component_id
            with pytest.raises(CameraError, match="UNSUPPORTED"):
                await camera.track_point(cid, 0.5, 0.5, 0.05)
            assert 0x17 not in rig.orders()
            await camera.take_photo(cid)  # what it can do still works
            assert rig.pod(lambda p: p.photos) == 1
        finally:
            mavsdk.destroy()

    try:
        asyncio.run(asyncio.wait_for(drive(), 30))
    finally:
        rig.stop()
