"""Enumerations of the GCU Private Protocol, protocol V0.1.

Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Every enum is open (see xfgcu._enum): unknown values are kept.
An enum with the same values and names in the newest version (V0.2) is
that version's class (generator/model.py Spec.enum_like).
"""

from __future__ import annotations

from .._enum import OpenU8Enum
from ..v0_2 import enums as _v0_2

# V0.2's own classes (see above)
SubRequest = _v0_2.SubRequest
PodCode = _v0_2.PodCode
OnOff = _v0_2.OnOff
TrackAction = _v0_2.TrackAction
NightVisionMode = _v0_2.NightVisionMode
RangingMode = _v0_2.RangingMode
MODEL_NAMES = _v0_2.MODEL_NAMES
model_name = _v0_2.model_name


class PodMode(OpenU8Enum):
    """Pod operating mode (GCU byte 5). The modes are entered with the order of the same
    code."""

    FPV = 0x10  # FPV (renamed angle control 1 in V2.0.5, angle control in V2.0.6)
    HEAD_LOCK = 0x11  # Head lock
    HEAD_FOLLOW = 0x12  # Head follow
    ORTHOVIEW = 0x13  # Orthoview
    EULER_CONTROL = 0x14  # Euler angle control
    GAZE = 0x16  # Gaze
    TRACK = 0x17  # Track
