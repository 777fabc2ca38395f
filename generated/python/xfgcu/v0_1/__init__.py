"""Protocol V0.1 (version byte 1), as document V2.0.2 defines it.

Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
"""

from .commands import COMMANDS, STATES, Command, Feedback, Order, UnknownCommand
from .dicts import from_dict, to_dict
from .enums import MODEL_NAMES, model_name
from .packet import (
    FINGERPRINT,
    VERSION,
    GcuPacket,
    HostPacket,
    Packet,
    decode,
    decode_gcu,
    decode_host,
    encode,
)
from .support import supports

__all__ = [
    "COMMANDS",
    "FINGERPRINT",
    "MODEL_NAMES",
    "STATES",
    "VERSION",
    "Command",
    "Feedback",
    "GcuPacket",
    "HostPacket",
    "Order",
    "Packet",
    "UnknownCommand",
    "decode",
    "decode_gcu",
    "decode_host",
    "encode",
    "from_dict",
    "model_name",
    "supports",
    "to_dict",
]
