"""Encode and decode packets of every protocol version this package implements.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

decode() reads the version byte and decodes with that version's layout
(1 = V0.1 (document V2.0.2), 2 = V0.2 (document V2.0.6)); encode(), to_dict()
and from_dict() follow the packet's own version. Packets built with the
top-level classes (xfgcu.HostPacket, ...) are of the newest version,
V0.2; build older ones from their subpackage (xfgcu.v0_1.HostPacket).
"""

from __future__ import annotations

import os
import warnings
from binascii import crc_hqx
from collections.abc import Callable
from types import ModuleType
from typing import Any, TypeAlias

from . import v0_1, v0_2
from .crc import INIT, TABLE, XOR_OUT
from .errors import BadHeader, InvalidValue, MissingField
from .framing import (
    BUFFER_TYPES,
    GCU_HEADER,
    HOST_HEADER,
    MAX_LENGTH,
    MIN_LENGTH,
    VERSIONS,
    Buffer,
    _second_byte,
    check_frame,
    is_host,
)

BY_VERSION: dict[int, ModuleType] = {1: v0_1, 2: v0_2}
"""The subpackage of each protocol version byte."""

Packet: TypeAlias = v0_1.HostPacket | v0_1.GcuPacket | v0_2.HostPacket | v0_2.GcuPacket
HostPackets = (
    v0_1.HostPacket,
    v0_2.HostPacket,
)


_DECODE_BODY = {1: v0_1.packet.decode_body, 2: v0_2.packet.decode_body}
_ENCODE: dict[int, Callable[..., bytes]] = {1: v0_1.packet.encode, 2: v0_2.packet.encode}


def decode_python(data: Buffer) -> Packet:
    """Decode exactly one packet, of either direction and any implemented version."""
    version = None
    try:  # check_frame's fast path, inlined: this is the hot call
        n = len(data)
        if (
            (data.__class__ is bytes or isinstance(data, BUFFER_TYPES))
            and MIN_LENGTH <= n <= MAX_LENGTH
            and data[2] | data[3] << 8 == n
            and _second_byte(data[0]) == data[1]
            and crc_hqx(data, INIT) == 0  # the CRC over the bytes and their CRC field is 0
            and data[4] in VERSIONS
        ):
            version = data[4]
    except Exception:  # noqa: BLE001 - check_frame names what went wrong
        pass
    packet: Packet = _DECODE_BODY[check_frame(data) if version is None else version](data)
    return packet


def _decoder() -> Callable[[Buffer], Packet]:
    """decode_python, or the C decoder of xfgcu._accel that stands for it when that module was built.

    The C decoder decodes a good packet of the newest version (V0.2) in bytes, into the
    objects decode_python makes, and calls decode_python for anything else. XFGCU_PURE_PYTHON=1 in the
    environment keeps it out. A layout it cannot follow (a field type it does not read) is a warning,
    not an import error: decode is then decode_python.
    """
    if os.environ.get("XFGCU_PURE_PYTHON", "") not in ("", "0"):
        return decode_python
    try:
        from ._accel import Decoder
    except (
        ImportError
    ):  # not built: no C compiler where the package was installed, or another interpreter
        return decode_python
    try:
        return Decoder(decode_python, **_accel_layout())
    except (TypeError, ValueError) as e:
        warnings.warn(
            f"xfgcu._accel cannot decode this layout, decoding in Python: {e}",
            RuntimeWarning,
            stacklevel=2,
        )
        return decode_python


def _accel_layout() -> dict[str, Any]:
    """What xfgcu._accel.Decoder takes besides decode_python: the framing and the CRC, and the newest version's layout."""
    return dict(
        host_header=HOST_HEADER,
        gcu_header=GCU_HEADER,
        min_length=MIN_LENGTH,
        max_length=MAX_LENGTH,
        length_offset=2,
        version_offset=4,
        crc_table=TABLE,
        crc_init=INIT,
        crc_xor_out=XOR_OUT,
        **v0_2.packet.ACCEL_LAYOUT,
    )


decode: Callable[[Buffer], Packet] = _decoder()
"""Decode exactly one packet, of either direction and any implemented version (decode_python, in C when it can)."""
ACCELERATED = decode is not decode_python
"""True when decode is xfgcu._accel's C decoder."""


def decode_host(data: Buffer) -> Any:
    """Decode one packet that must come from the host (bad_header right after the framing checks otherwise)."""
    version = check_frame(data)
    if not is_host(data):
        raise BadHeader("a GCU packet where a host packet was expected")
    return BY_VERSION[version].packet.decode_body(data)


def decode_gcu(data: Buffer) -> Any:
    """Decode one packet that must come from the GCU (bad_header right after the framing checks otherwise)."""
    version = check_frame(data)
    if is_host(data):
        raise BadHeader("a host packet where a GCU packet was expected")
    return BY_VERSION[version].packet.decode_body(data)


def _module(version: object) -> ModuleType:
    if not isinstance(version, int) or isinstance(version, bool) or version not in BY_VERSION:
        raise InvalidValue(
            f"version: {version!r} is not a protocol version this package writes ({sorted(BY_VERSION)})"
        )
    return BY_VERSION[version]


def encode(packet: Packet, *, strict: bool = False) -> bytes:
    """The bytes of `packet`, in the layout of its version; raises InvalidValue naming the first bad field."""
    version = getattr(packet, "version", None)
    # the common case, an int version byte, without the call to _module (which names a bad one)
    encode_as = _ENCODE.get(version) if version.__class__ is int else None
    if encode_as is None:
        encode_as = _module(version).packet.encode
    data: bytes = encode_as(packet, strict=strict)
    return data


def to_dict(packet: Packet) -> dict[str, Any]:
    """The PACKET dictionary of `packet`."""
    out: dict[str, Any] = _module(packet.version).dicts.to_dict(packet)
    return out


def from_dict(obj: Any) -> Packet:
    """The packet a PACKET dictionary describes, in the layout of its "version"."""
    if isinstance(obj, dict) and "version" not in obj:
        raise MissingField("packet.version: missing")
    version = obj.get("version") if isinstance(obj, dict) else None
    packet: Packet = _module(version).dicts.from_dict(obj)
    return packet
