"""The camera's Euler angles from its X/Y/Z-axis angles (the document's Appendix 4).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Appendix 4 (seed lines 1123-1164), definition of the camera's coordinate system
and rotate order: mounting (1130-1133), rotate order (1135), angle
transformation (1137-1164). The coordinate systems themselves are drawn in
figures (downward and upward power-on) that the OCR text does not hold; Appendix
3 defines the carrier's coordinate system by a figure only.

Rotate order: Z -> Y -> X. The document transforms the angles as

    AngleZ += 90;
    WARP(AngleZ, 360);
    CamPhi = +AngleY;
    CamThe = -AngleX;
    CamPsi = +AngleZ;

with
    AngleX: X-axis absolute angle of camera
    AngleY: Y-axis absolute angle of camera
    AngleZ: Z-axis absolute angle of camera
    CamPhi: roll (gcu_main.abs_roll)
    CamThe: pitch (gcu_main.abs_pitch)
    CamPsi: yaw (gcu_main.abs_yaw)

Mounting:
- The control port of the pod points to the carrier's negative X direction.
- The damping platform is parallel to the carrier's XOY plane.
- The pod is mounted as close as possible to the carrier's centre of gravity.

What the document leaves open, and how it is read here:
- WARP is not defined by the document. It is read as reducing the angle into
  [0, 360), the range of the absolute yaw (GCU bytes 22-23, [0,36000)).
- The X/Y/Z-axis absolute angles are not fields of any frame: a GCU sends the
  result (bytes 18-23) and the X/Y/Z angles relative to the carrier (bytes
  12-17). The conversion takes angles at the frames' resolution, 0.01 deg, and
  no range is applied to its results (the document gives none).
- The Appendix 2 example cannot check the formulas: its absolute angles
  include the carrier's attitude, which a GCU packet does not carry.
"""

from __future__ import annotations

import math

from .errors import InvalidValue

ROTATION_ORDER: tuple[str, ...] = ("z", "y", "x")
"""The axes in the order the rotations are applied."""
RESOLUTION_DEG = 0.01
"""Degrees per raw unit of the angles (the resolution of GCU bytes 12-23)."""
YAW_OFFSET_RAW = 9000
"""Added to CamPsi (90 deg)."""
YAW_WRAP_RAW = 36000
"""CamPsi is reduced into [0, YAW_WRAP_RAW) (360 deg)."""


def _reduce(angle: float, span: float) -> float:
    """`angle` reduced into [0, span): a float remainder can round up to `span` itself
    (-1e-14 % 360 is 360.0), which is the same angle as 0."""
    reduced = angle % span
    return 0.0 if reduced >= span else reduced


def euler_from_axes_raw(angle_x: int, angle_y: int, angle_z: int) -> tuple[int, int, int]:
    """(roll, pitch, yaw) in raw units of 0.01 deg, as GCU bytes 18-23 carry them,
    from the camera's X/Y/Z-axis angles in the same raw units. Exact integer arithmetic."""
    for name, value in (("angle_x", angle_x), ("angle_y", angle_y), ("angle_z", angle_z)):
        if not isinstance(value, int) or isinstance(value, bool):
            raise InvalidValue(f"euler_from_axes_raw: {name} must be an integer, not {value!r}")
    return (angle_y, -angle_x, (angle_z + YAW_OFFSET_RAW) % YAW_WRAP_RAW)


def euler_from_axes_deg(
    angle_x: float, angle_y: float, angle_z: float
) -> tuple[float, float, float]:
    """(roll, pitch, yaw) in degrees from the camera's X/Y/Z-axis angles in degrees."""
    for name, value in (("angle_x", angle_x), ("angle_y", angle_y), ("angle_z", angle_z)):
        if (
            not isinstance(value, (int, float))
            or isinstance(value, bool)
            or not math.isfinite(value)
        ):
            raise InvalidValue(
                f"euler_from_axes_deg: {name} must be a finite number, not {value!r}"
            )
    angle_x, angle_y, angle_z = float(angle_x), float(angle_y), float(angle_z)
    return (angle_y, -angle_x, _reduce(angle_z + 90, 360))
