"""Attitude conversions of the MAVLink bridge, with known angles.

The expected quaternions are written out from their geometric meaning (a rotation of
theta about an axis is (cos theta/2, sin theta/2 * axis)), not computed by the code under
test; the document's own angles come from its Appendix 2 example answer (CRC-checked by
the codec).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest
from xfgcu import GcuPacket, decode

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
from xfgcu_mavlink.attitude import camera_rates_to_frd, euler_to_quaternion, quaternion_is_valid, quaternion_to_euler, wrap180  # noqa: E402

H = math.sqrt(0.5)
APPENDIX_2_ANSWER = bytes.fromhex(
    "8a5e4900021201800cfef401ddfc20004a18ffffa5034718ffff0100feff0000000000000001"
    "1f3229000006170000" "24f2df6516eeaa16a3a000002b011400000000080000" "2000ec85"
)  # fmt: skip


def approx_q(q: tuple[float, float, float, float]) -> object:
    return pytest.approx(q, abs=1e-9)


@pytest.mark.parametrize(
    ("euler_deg", "quaternion"),
    [
        ((0, 0, 0), (1, 0, 0, 0)),  # level, pointing north
        ((0, 0, 90), (H, 0, 0, H)),  # east: +90 about down
        ((0, 0, -90), (H, 0, 0, -H)),  # west
        ((0, 0, 180), (0, 0, 0, 1)),  # south
        ((0, -90, 0), (H, 0, -H, 0)),  # straight down: -90 about the right axis
        ((0, 45, 0), (math.cos(math.pi / 8), 0, math.sin(math.pi / 8), 0)),  # nose up
        ((30, 0, 0), (math.cos(math.pi / 12), math.sin(math.pi / 12), 0, 0)),  # right side down
        ((0, -90, 90), (0.5, 0.5, -0.5, 0.5)),  # yaw east, then pitch down: (H,0,0,H) x (H,0,-H,0)
    ],
)
def test_known_quaternions(euler_deg: tuple[float, float, float], quaternion: tuple[float, float, float, float]) -> None:
    roll, pitch, yaw = (math.radians(a) for a in euler_deg)
    assert euler_to_quaternion(roll, pitch, yaw) == approx_q(quaternion)
    if abs(euler_deg[1]) != 90:  # gimbal lock: yaw and roll are not separable there
        back = tuple(math.degrees(a) for a in quaternion_to_euler(quaternion))
        assert back == pytest.approx((euler_deg[0], euler_deg[1], wrap180(euler_deg[2]) if euler_deg[2] != 180 else 180), abs=1e-9)
    else:
        assert math.degrees(quaternion_to_euler(quaternion)[1]) == pytest.approx(euler_deg[1], abs=1e-6)


def test_a_rotated_vector_points_where_the_angles_say() -> None:
    """The camera's forward axis (FRD x) rotated by the quaternion into NED, for yaw 30, pitch -20."""
    w, x, y, z = euler_to_quaternion(0.0, math.radians(-20), math.radians(30))
    # the first column of the rotation matrix of q: the body x axis in NED
    fx = 1 - 2 * (y * y + z * z)
    fy = 2 * (x * y + w * z)
    fz = 2 * (x * z - w * y)
    expected = (
        math.cos(math.radians(20)) * math.cos(math.radians(30)),
        math.cos(math.radians(20)) * math.sin(math.radians(30)),
        math.sin(math.radians(20)),
    )
    assert (fx, fy, fz) == pytest.approx(expected, abs=1e-12)  # north-east and below the horizon (down is +)


def test_the_documents_example_answer_as_a_mavlink_attitude() -> None:
    packet = decode(APPENDIX_2_ANSWER)
    assert isinstance(packet, GcuPacket)
    m = packet.main
    assert (m.abs_roll_deg, m.abs_pitch_deg, m.abs_yaw_deg) == (-0.01, 9.33, 62.15)  # the document's parsed data
    q = euler_to_quaternion(math.radians(m.abs_roll_deg), math.radians(m.abs_pitch_deg), math.radians(m.abs_yaw_deg))
    assert math.sqrt(sum(c * c for c in q)) == pytest.approx(1.0)
    back = tuple(math.degrees(a) for a in quaternion_to_euler(q))
    assert back == pytest.approx((-0.01, 9.33, 62.15), abs=1e-9)
    # angular velocities X -0.1, Y 0.1, Z -0.2 deg/s: roll +Y, pitch -X, yaw +Z (Appendix 4)
    assert (m.ang_vel_x_dps, m.ang_vel_y_dps, m.ang_vel_z_dps) == (-0.01, 0.01, -0.02)  # 0.01 deg/s: E-CAMERA-ANGULAR-VELOCITY-RESOLUTION
    rates = camera_rates_to_frd(m.ang_vel_x_dps, m.ang_vel_y_dps, m.ang_vel_z_dps)
    assert tuple(math.degrees(r) for r in rates) == pytest.approx((0.01, 0.01, -0.02))


def test_ignore_quaternions() -> None:
    assert not quaternion_is_valid((math.nan, 0.0, 0.0, 0.0))
    assert not quaternion_is_valid((0.0, 0.0, 0.0, 0.0))
    assert quaternion_is_valid((2.0, 0.0, 0.0, 0.0))  # not normalised, still a rotation
    with pytest.raises(ValueError):
        quaternion_to_euler((0.0, 0.0, 0.0, 0.0))
    assert quaternion_to_euler((2.0, 0.0, 0.0, 0.0)) == (0.0, 0.0, 0.0)
