# SPDX-License-Identifier: MIT OR Apache-2.0
"""Attitude conversions between MAVLink's conventions and the document's angles.

MAVLink (common.xml, Gimbal Protocol v2): an attitude is a quaternion (w, x, y, z) that
rotates the earth frame NED (north, east, down) into the body frame FRD (forward, right,
down); (1, 0, 0, 0) is level and pointing north. Euler angles are applied in the order
yaw (about down), pitch (about the new right axis, positive nose up), roll (about the new
forward axis, positive right side down).

The document (Appendix 4) gives the camera's absolute roll, pitch and yaw (GCU bytes
18-23) as Euler angles with the rotate order Z-Y-X: the same order as MAVLink's
yaw-pitch-roll, yaw clockwise from north in [0, 360), pitch positive upwards. Its
angular velocities (bytes 24-29) are about the camera's own X/Y/Z axes, which
Appendix 4 relates to the Euler angles by CamPhi = +AngleY, CamThe = -AngleX,
CamPsi = +AngleZ: roll rate = +Y, pitch rate = -X, yaw rate = +Z.
"""

from __future__ import annotations

import math

Quaternion = tuple[float, float, float, float]


def euler_to_quaternion(roll: float, pitch: float, yaw: float) -> Quaternion:
    """The quaternion (w, x, y, z) of Z-Y-X Euler angles in radians."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def quaternion_to_euler(q: Quaternion) -> tuple[float, float, float]:
    """Z-Y-X Euler angles (roll, pitch, yaw) in radians of a quaternion (w, x, y, z).

    The quaternion need not be normalised; yaw is in (-pi, pi]."""
    w, x, y, z = q
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if not norm > 0 or not math.isfinite(norm):
        raise ValueError(f"not a rotation quaternion: {q}")
    w, x, y, z = w / norm, x / norm, y / norm, z / norm
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    sin_pitch = max(-1.0, min(1.0, 2 * (w * y - z * x)))
    pitch = math.asin(sin_pitch)
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def quaternion_is_valid(q: tuple[float, ...]) -> bool:
    """False for MAVLink's 'ignore' quaternions: NaN components or all zero."""
    return len(q) == 4 and all(math.isfinite(v) for v in q) and any(v != 0 for v in q)


def wrap180(deg: float) -> float:
    """`deg` in [-180, 180)."""
    return (deg + 180.0) % 360.0 - 180.0


def camera_rates_to_frd(ang_vel_x_dps: float, ang_vel_y_dps: float, ang_vel_z_dps: float) -> tuple[float, float, float]:
    """The document's camera-axis angular velocities (deg/s) as MAVLink's roll, pitch, yaw rates (rad/s).

    Appendix 4: roll = +Y, pitch = -X, yaw = +Z."""
    return (math.radians(ang_vel_y_dps), math.radians(-ang_vel_x_dps), math.radians(ang_vel_z_dps))
