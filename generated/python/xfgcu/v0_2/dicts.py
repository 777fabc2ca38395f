"""Protocol V0.2 packets as plain dictionaries (the conformance PACKET shape, JSON-ready).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

The conversion is xfgcu._dicts.Dicts (the same in every version) over this
version's frame, command and packet classes; the shape is described there.
"""

from __future__ import annotations

from typing import Any

from .._dicts import Dicts
from .commands import COMMANDS, Feedback, UnknownCommand
from .frames import GcuMain, GcuSub, HostMain, HostSub
from .packet import GcuPacket, HostPacket, Packet

_DICTS = Dicts(
    frames={
        "host": (HostMain, HostSub),
        "gcu": (GcuMain, GcuSub),
    },
    commands=COMMANDS,
    unknown_command=UnknownCommand,
    feedback=Feedback,
    host_packet=HostPacket,
    gcu_packet=GcuPacket,
    limits={
        "u8": (0, 255),
        "s8": (-128, 127),
        "u16": (0, 65535),
        "s16": (-32768, 32767),
        "u32": (0, 4294967295),
        "s32": (-2147483648, 2147483647),
    },
)


def to_dict(packet: Packet) -> dict[str, Any]:
    """The PACKET dictionary of `packet`."""
    return _DICTS.to_dict(packet)


def from_dict(obj: Any) -> Packet:
    """The packet a PACKET dictionary describes; raises an EncodeError naming the field."""
    packet: Packet = _DICTS.from_dict(obj)
    return packet
