"""Enumerations of the GCU Private Protocol, protocol V0.2.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Every enum is open (see xfgcu._enum): unknown values are kept.
"""

from __future__ import annotations

from .._enum import OpenU8Enum


class PodMode(OpenU8Enum):
    """Pod operating mode (GCU byte 5). The modes are entered with the order of the same
    code."""

    ANGLE_CONTROL = 0x10  # Angle control (named FPV in V2.0.2, angle control 1 in V2.0.5)
    HEAD_LOCK = 0x11  # Head lock
    HEAD_FOLLOW = 0x12  # Head follow
    ORTHOVIEW = 0x13  # Orthoview
    EULER_CONTROL = 0x14  # Euler angle control
    GAZE = 0x16  # Gaze
    TRACK = 0x17  # Track
    FPV = 0x1C  # FPV (named angle control 2 in V2.0.5)


class SubRequest(OpenU8Enum):
    """Request code of sub frame (host byte 30): the header of the sub frame the GCU should
    return."""

    NONE = 0x00  # No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00)
    SUB_FRAME_1 = 0x01  # The GCU sub frame with header 0x01


class PodCode(OpenU8Enum):
    """Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA) thermometry
    type + AI core; (V) view type; (VA) view type + AI core."""

    Z_6A = 0x00  # Z-6A
    Z_6C = 0x02  # Z-6C
    Z_8RB = 0x19  # Z-8RB
    Z_8RC = 0x1A  # Z-8RC
    Z_9B_V3 = 0x1F  # Z-9B_V3
    D_80AI = 0x28  # D-80AI
    D_90AI = 0x29  # D-90AI
    D_80PRO = 0x2C  # D-80Pro
    D_90PRO_TA = 0x2D  # D-90Pro(TA)
    Z_1PRO = 0x31  # Z-1Pro
    Z_1MINI = 0x32  # Z-1Mini
    Z_2MINI = 0x34  # Z-2Mini
    D_125AI_T = 0x35  # D-125AI(T)
    D_90DE = 0x37  # D-90DE
    D_125AI_V = 0x39  # D-125AI(V)
    Z_9B_V4_T = 0x3A  # Z-9B_V4(T)
    Z_9B_V4_V = 0x3B  # Z-9B_V4(V)
    D_90PRO_VA = 0x3C  # D-90Pro(VA)
    D_90PRO_T = 0x3D  # D-90Pro(T)
    D_90PRO_V = 0x3E  # D-90Pro(V)


class OnOff(OpenU8Enum):
    """On off"""

    OFF = 0x00
    ON = 0x01


class TrackAction(OpenU8Enum):
    """Track action"""

    EXIT = 0x00  # Exit tracking
    START = 0x01  # Start tracking


class OsdCoordSource(OpenU8Enum):
    """Osd coord source"""

    CARRIER = 0x00  # OSD displays the carrier's coordinate
    TARGET = 0x01  # OSD displays the target's coordinate


class ImageReverseMode(OpenU8Enum):
    """Image reverse mode"""

    AUTO_ON = 0x00  # Image auto reverse on
    AUTO_OFF = 0x01  # Image auto reverse off


class NightVisionMode(OpenU8Enum):
    """Night vision mode"""

    OFF = 0x00
    ON = 0x01
    AUTO = 0x02


class IsothermMode(OpenU8Enum):
    """Isotherm mode"""

    OFF = 0x00  # Isotherm off
    INTERVAL = 0x01  # Interval mode


class RangingMode(OpenU8Enum):
    """Ranging mode"""

    OFF = 0x00  # Ranging off
    ON = 0x02  # Ranging on (0x02, not 0x01: table and example agree)


MODEL_NAMES: dict[int, str] = {
    0: "Z-6A",
    2: "Z-6C",
    25: "Z-8RB",
    26: "Z-8RC",
    31: "Z-9B_V3",
    40: "D-80AI",
    41: "D-90AI",
    44: "D-80Pro",
    45: "D-90Pro(TA)",
    49: "Z-1Pro",
    50: "Z-1Mini",
    52: "Z-2Mini",
    53: "D-125AI(T)",
    55: "D-90DE",
    57: "D-125AI(V)",
    58: "Z-9B_V4(T)",
    59: "Z-9B_V4(V)",
    60: "D-90Pro(VA)",
    61: "D-90Pro(T)",
    62: "D-90Pro(V)",
}


def model_name(pod_code: int) -> str | None:
    """The model name of a pod code (Appendix 7), or None for an unknown code."""
    return MODEL_NAMES.get(pod_code)
