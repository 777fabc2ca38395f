"""Appendix 4: the camera's Euler angles from its X/Y/Z-axis angles.

The expected values are worked by hand from the document's formulas (seed lines 1150-1163):

    AngleZ += 90; WARP(AngleZ, 360); CamPhi = +AngleY; CamThe = -AngleX; CamPsi = +AngleZ;

with WARP read as reducing into [0, 360) (the attitude assumptions of the spec).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from xfgcu import InvalidValue
from xfgcu.attitude import ROTATION_ORDER, euler_from_axes_deg, euler_from_axes_raw

ROOT = Path(__file__).resolve().parent.parent

# (AngleX, AngleY, AngleZ) in degrees -> (CamPhi roll, CamThe pitch, CamPsi yaw), by hand
BY_HAND_DEG = [
    ((0, 0, 0), (0, 0, 90)),  # 0 + 90
    ((10, 20, 30), (20, -10, 120)),  # roll = +Y, pitch = -X, yaw = 30 + 90
    ((-45, 0, 0), (0, 45, 90)),  # pitch = -(-45)
    ((0, -30, 269.5), (-30, 0, 359.5)),  # 269.5 + 90 = 359.5, still below 360
    ((0, 0, 270), (0, 0, 0)),  # 270 + 90 = 360 -> 0
    ((0, 0, 300), (0, 0, 30)),  # 390 -> 30
    ((0, 0, -90), (0, 0, 0)),  # -90 + 90 = 0
    ((0, 0, -180), (0, 0, 270)),  # -90 -> 270
    ((90, -90, 180), (-90, -90, 270)),
]

# the same in raw units of 0.01 deg (GCU bytes 12-23)
BY_HAND_RAW = [
    ((0, 0, 0), (0, 0, 9000)),
    ((1000, 2000, 3000), (2000, -1000, 12000)),
    ((-803, 32, 6218), (32, 803, 15218)),  # the Appendix 2 relative angles, as plain numbers
    ((0, 0, 26999), (0, 0, 35999)),  # the last value below a full turn
    ((0, 0, 27000), (0, 0, 0)),
    ((0, 0, -18000), (0, 0, 27000)),
    ((18000, -18000, 17999), (-18000, -18000, 26999)),
]


def test_the_rotation_order_is_z_y_x() -> None:
    assert ROTATION_ORDER == ("z", "y", "x")


@pytest.mark.parametrize(("axes", "euler"), BY_HAND_DEG)
def test_degrees_follow_the_documents_formulas(axes: tuple[float, float, float], euler: tuple[float, float, float]) -> None:
    got = euler_from_axes_deg(*axes)
    assert all(math.isclose(g, e, abs_tol=1e-9) for g, e in zip(got, euler, strict=True)), (axes, got, euler)


@pytest.mark.parametrize(("axes", "euler"), BY_HAND_RAW)
def test_raw_units_follow_the_documents_formulas_exactly(axes: tuple[int, int, int], euler: tuple[int, int, int]) -> None:
    assert euler_from_axes_raw(*axes) == euler


def test_raw_and_degrees_agree() -> None:
    for x, y, z in [(-803, 32, 6218), (1234, -5678, -17999), (0, 0, 35999)]:
        raw = euler_from_axes_raw(x, y, z)
        deg = euler_from_axes_deg(x * 0.01, y * 0.01, z * 0.01)
        assert all(math.isclose(r * 0.01, d, abs_tol=1e-9) for r, d in zip(raw, deg, strict=True))


@pytest.mark.parametrize("angle_z", [-90 - 1e-14, 270 - 1e-14, -450 - 1e-13, 269.999999999999, -90.0])
def test_the_yaw_in_degrees_stays_below_a_full_turn(angle_z: float) -> None:
    # A float remainder can round up to the divisor itself: (-1e-14) % 360 is 360.0.
    # [0, 360) is the range of GCU bytes 22-23 that WARP is read to reduce into.
    yaw = euler_from_axes_deg(0.0, 0.0, angle_z)[2]
    assert 0.0 <= yaw < 360.0, yaw


@pytest.mark.parametrize("bad", [1.5, True, "10", None])
def test_raw_takes_integers_only(bad: object) -> None:
    with pytest.raises(InvalidValue, match="angle_y"):
        euler_from_axes_raw(0, bad, 0)  # type: ignore[arg-type]


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, False, "1"])
def test_degrees_take_finite_numbers_only(bad: object) -> None:
    with pytest.raises(InvalidValue, match="angle_z"):
        euler_from_axes_deg(0.0, 0.0, bad)  # type: ignore[arg-type]


def test_the_reference_renders_appendix_4() -> None:
    text = (ROOT / "generated" / "docs" / "gcu-v2.0.6.md").read_text(encoding="utf-8")
    section = text[text.index('<a id="attitude">') : text.index('<a id="errata">')]
    for needle in ("Z → Y → X", "AngleZ += 90;", "WARP(AngleZ, 360);", "CamThe = -AngleX;", "negative X direction"):
        assert needle in section, needle
