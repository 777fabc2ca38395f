"""Protocol V0.2 packets (document V2.0.6): encode and decode.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Framing (header, length, CRC, version byte) is shared by every protocol version
and lives in xfgcu.framing. Every packet `decode` accepts, `encode` turns back
into the same bytes.
"""

from __future__ import annotations

import struct
from binascii import crc_hqx
from dataclasses import dataclass, field
from typing import ClassVar, TypeAlias

from .. import _check
from ..crc import INIT
from ..errors import BadHeader, InvalidValue, UnsupportedVersion
from ..framing import (
    GCU_HEADER,
    HOST_HEADER,
    MAX_LENGTH,
    MIN_LENGTH,
    ORDER_OFFSET,
    PAYLOAD_OFFSET,
    Buffer,
    check_frame,
)
from .commands import _PARAMETERLESS, _UNPACK_AT, Command, Feedback, Null, UnknownCommand, _order_of
from .frames import (
    _GCU_SUB_THERMAL_STATUS_VALUES,
    _HOST_MAIN_STATUS_VALUES,
    _POD_CODE,
    _POD_MODE,
    _SUB_REQUEST,
    GcuMain,
    GcuMainPodStatus,
    GcuSub,
    GcuSubCameraStatus,
    GcuSubErrorCode,
    HostMain,
    HostSub,
    _int_new,
    _new,
    _pack_gcu_main,
    _pack_host_main,
    _unpack_gcu_main,
    _unpack_gcu_sub,
    _unpack_host_main,
    _unpack_host_sub,
)

VERSION = 2
"""The protocol version byte of these packets (V0.2)."""
FINGERPRINT = 0xE8A50FE7
"""The wire fingerprint of this revision: a hash over every name, type, offset and size (see generator/compat.py)."""
_SUB = slice(37, 69)
_NO_SUB = bytes(32)
_feedback_from_payload = Feedback.from_payload  # bound once: see frames.py on why


def _prefix(header: bytes, length: int) -> bytes:
    """Bytes 0-4 of a packet of `length` bytes: its header, length field and version byte."""
    buf = bytearray(5)
    buf[0:2] = header
    buf[2] = length & 0xFF
    buf[3] = length >> 8
    buf[4] = VERSION
    return bytes(buf)


# encode starts every packet with one of these, by direction and payload size: one copy, not four stores
_HOST_PREFIX = tuple(_prefix(HOST_HEADER, n) for n in range(MIN_LENGTH, MAX_LENGTH + 1))
_GCU_PREFIX = tuple(_prefix(GCU_HEADER, n) for n in range(MIN_LENGTH, MAX_LENGTH + 1))


@dataclass(slots=True)
class HostPacket:
    """A protocol V0.2 packet from the host computer to the GCU.

    `sub` is None when bytes 37-68 are all zero (no sub-frame data).
    """

    main: HostMain = field(default_factory=HostMain)
    sub: HostSub | None = None
    command: Command = field(default_factory=Null)
    version: int = VERSION
    DIRECTION: ClassVar[str] = "host"


@dataclass(slots=True)
class GcuPacket:
    """A protocol V0.2 packet from the GCU to the host computer.

    `sub` is None when bytes 37-68 are all zero (no or illegal sub frame requested).
    """

    main: GcuMain = field(default_factory=GcuMain)
    sub: GcuSub | None = None
    feedback: Feedback = field(default_factory=Feedback)
    version: int = VERSION
    DIRECTION: ClassVar[str] = "gcu"


Packet: TypeAlias = HostPacket | GcuPacket


def encode(packet: Packet, *, strict: bool = False) -> bytes:
    """The bytes of `packet`; raises InvalidValue naming the first bad field.

    Every value must fit its field's type, and command parameters their documented
    ranges. With `strict=True`, frame fields must also lie in the ranges the document
    gives them (pitch within [-9000, 9000], ...); by default those are not enforced,
    so that every packet `decode` accepts encodes back to the same bytes.
    """
    if isinstance(packet, HostPacket):
        prefixes = _HOST_PREFIX
        command = packet.command
        payload = command.pack_params()
        order = _order_of(command.__class__)
        if order is None:  # UnknownCommand, or a class of the caller's
            order = command.order
    elif isinstance(packet, GcuPacket):
        prefixes = _GCU_PREFIX
        payload = packet.feedback.payload()
        order = packet.feedback.order
    else:
        raise InvalidValue(
            f"expected a protocol V0.2 HostPacket or GcuPacket, got {type(packet).__module__}.{type(packet).__name__}"
        )
    version = packet.version
    if version.__class__ is not int or version != VERSION:  # the common case without a call
        _check.integer(InvalidValue, "version", version, 0, 255)
        raise InvalidValue(
            f"version: {packet.version}, but this is a protocol V0.2 (version {VERSION}) packet"
        )
    if strict:
        for frame in (packet.main, packet.sub):
            problems = frame.range_violations() if frame is not None else []
            if problems:
                raise InvalidValue(problems[0])
    length = MIN_LENGTH + len(payload)
    if length > MAX_LENGTH:  # a command class of the caller's can return any bytes
        raise InvalidValue(f"{len(payload)} parameter bytes, at most {MAX_LENGTH - MIN_LENGTH}")
    buf = bytearray(length)
    buf[0:5] = prefixes[length - MIN_LENGTH]  # header, length, version (checked above)
    main = packet.main
    if (
        main.__class__ is HostMain
        and main.reserved_31_36.__class__ is bytes
        and len(main.reserved_31_36) == 6
    ):
        try:  # main.pack_into, inlined: the common case without a call
            _pack_host_main(
                buf,
                5,
                main.roll_control,
                main.pitch_control,
                main.yaw_control,
                main.status,
                main.carrier_roll,
                main.carrier_pitch,
                main.carrier_yaw,
                main.carrier_accel_north,
                main.carrier_accel_east,
                main.carrier_accel_up,
                main.carrier_vel_north,
                main.carrier_vel_east,
                main.carrier_vel_up,
                main.sub_request,
                main.reserved_31_36,
            )
        except (struct.error, TypeError, OverflowError):
            main.pack_into(buf)  # names the bad field
            raise
    elif (
        main.__class__ is GcuMain
        and main.reserved_30_36.__class__ is bytes
        and len(main.reserved_30_36) == 7
    ):
        try:  # main.pack_into, inlined: the common case without a call
            _pack_gcu_main(
                buf,
                5,
                main.mode,
                main.pod_status,
                main.miss_horizontal,
                main.miss_vertical,
                main.rel_angle_x,
                main.rel_angle_y,
                main.rel_angle_z,
                main.abs_roll,
                main.abs_pitch,
                main.abs_yaw,
                main.ang_vel_x,
                main.ang_vel_y,
                main.ang_vel_z,
                main.reserved_30_36,
            )
        except (struct.error, TypeError, OverflowError):
            main.pack_into(buf)  # names the bad field
            raise
    else:
        main.pack_into(buf)
    if packet.sub is not None:
        packet.sub.pack_into(buf)
    buf[ORDER_OFFSET] = order
    buf[PAYLOAD_OFFSET : PAYLOAD_OFFSET + len(payload)] = payload
    crc = crc_hqx(memoryview(buf)[: length - 2], INIT)
    buf[length - 2] = crc >> 8
    buf[length - 1] = crc & 0xFF
    return bytes(buf)


def decode_body(data: Buffer) -> Packet:
    """Decode a packet whose framing check_frame has accepted with this version byte.

    The frames are decoded inline, as their unpack_from methods do: this is the hot path.
    """
    length = len(data)
    order = data[ORDER_OFFSET]
    has_sub = data[37] != 0 or data[_SUB] != _NO_SUB  # the header byte decides it cheaply
    if data[0] == HOST_HEADER[0]:
        main = _new(HostMain)
        (
            main.roll_control,
            main.pitch_control,
            main.yaw_control,
            status_raw,
            main.carrier_roll,
            main.carrier_pitch,
            main.carrier_yaw,
            main.carrier_accel_north,
            main.carrier_accel_east,
            main.carrier_accel_up,
            main.carrier_vel_north,
            main.carrier_vel_east,
            main.carrier_vel_up,
            sub_request_raw,
            main.reserved_31_36,
        ) = _unpack_host_main(data, 5)
        main.status = _HOST_MAIN_STATUS_VALUES[status_raw]
        main.sub_request = _SUB_REQUEST[sub_request_raw]
        host_sub: HostSub | None = None
        if has_sub:
            host_sub = _new(HostSub)
            (
                host_sub.header,
                host_sub.carrier_lon,
                host_sub.carrier_lat,
                host_sub.carrier_alt,
                host_sub.satellites,
                host_sub.gnss_time_ms,
                host_sub.gnss_week,
                host_sub.relative_height,
                host_sub.reserved_61_68,
            ) = _unpack_host_sub(data, 37)
        host = _new(HostPacket)  # every field is set here: cheaper than the dataclass __init__
        host.main = main
        host.sub = host_sub
        command = _PARAMETERLESS[order] if length == MIN_LENGTH else None
        if command is None:
            unpack = _UNPACK_AT[order]
            command = (
                unpack(data, PAYLOAD_OFFSET, length - MIN_LENGTH)
                if unpack is not None
                else UnknownCommand(order, bytes(data[PAYLOAD_OFFSET : length - 2]))
            )
        host.command = command
        host.version = VERSION  # check_frame has read it
        return host
    gcu_main = _new(GcuMain)
    (
        mode_raw,
        pod_status_raw,
        gcu_main.miss_horizontal,
        gcu_main.miss_vertical,
        gcu_main.rel_angle_x,
        gcu_main.rel_angle_y,
        gcu_main.rel_angle_z,
        gcu_main.abs_roll,
        gcu_main.abs_pitch,
        gcu_main.abs_yaw,
        gcu_main.ang_vel_x,
        gcu_main.ang_vel_y,
        gcu_main.ang_vel_z,
        gcu_main.reserved_30_36,
    ) = _unpack_gcu_main(data, 5)
    gcu_main.mode = _POD_MODE[mode_raw]
    gcu_main.pod_status = _int_new(GcuMainPodStatus, pod_status_raw)
    gcu_sub: GcuSub | None = None
    if has_sub:
        gcu_sub = _new(GcuSub)
        (
            gcu_sub.header,
            gcu_sub.hw_version,
            gcu_sub.fw_version,
            pod_code_raw,
            error_code_raw,
            gcu_sub.target_distance,
            gcu_sub.target_lon,
            gcu_sub.target_lat,
            gcu_sub.target_alt,
            gcu_sub.zoom_cam1,
            gcu_sub.zoom_cam2,
            thermal_status_raw,
            camera_status_raw,
            gcu_sub.time_zone,
            gcu_sub.reserved_67_68,
        ) = _unpack_gcu_sub(data, 37)
        gcu_sub.pod_code = _POD_CODE[pod_code_raw]
        gcu_sub.error_code = _int_new(GcuSubErrorCode, error_code_raw)
        gcu_sub.thermal_status = _GCU_SUB_THERMAL_STATUS_VALUES[thermal_status_raw]
        gcu_sub.camera_status = _int_new(GcuSubCameraStatus, camera_status_raw)
    gcu = _new(GcuPacket)
    gcu.main = gcu_main
    gcu.sub = gcu_sub
    gcu.feedback = _feedback_from_payload(order, data[PAYLOAD_OFFSET : length - 2])
    gcu.version = VERSION
    return gcu


def decode(data: Buffer) -> Packet:
    """Decode exactly one protocol V0.2 packet, of either direction."""
    if check_frame(data) != VERSION:
        raise UnsupportedVersion(f"protocol version byte 0x{data[4]:02X}, expected {VERSION}")
    return decode_body(data)


def decode_host(data: Buffer) -> HostPacket:
    """Decode one packet that must come from the host."""
    packet = decode(data)
    if not isinstance(packet, HostPacket):
        raise BadHeader("a GCU packet where a host packet was expected")
    return packet


def decode_gcu(data: Buffer) -> GcuPacket:
    """Decode one packet that must come from the GCU."""
    packet = decode(data)
    if not isinstance(packet, GcuPacket):
        raise BadHeader("a host packet where a GCU packet was expected")
    return packet


ACCEL_LAYOUT = {
    "version": VERSION,
    "order_offset": ORDER_OFFSET,
    "payload_offset": PAYLOAD_OFFSET,
    "sub_start": _SUB.start,
    "sub_end": _SUB.stop,
    "host": (
        HostPacket,
        ("main", "sub", "command", "version"),
        (
            HostMain,
            HostMain.OFFSET,
            HostMain.STRUCT.format,
            (
                ("roll_control", None),
                ("pitch_control", None),
                ("yaw_control", None),
                ("status", _HOST_MAIN_STATUS_VALUES),
                ("carrier_roll", None),
                ("carrier_pitch", None),
                ("carrier_yaw", None),
                ("carrier_accel_north", None),
                ("carrier_accel_east", None),
                ("carrier_accel_up", None),
                ("carrier_vel_north", None),
                ("carrier_vel_east", None),
                ("carrier_vel_up", None),
                ("sub_request", _SUB_REQUEST),
                ("reserved_31_36", None),
            ),
        ),
        (
            HostSub,
            HostSub.OFFSET,
            HostSub.STRUCT.format,
            (
                ("header", None),
                ("carrier_lon", None),
                ("carrier_lat", None),
                ("carrier_alt", None),
                ("satellites", None),
                ("gnss_time_ms", None),
                ("gnss_week", None),
                ("relative_height", None),
                ("reserved_61_68", None),
            ),
        ),
    ),
    "gcu": (
        GcuPacket,
        ("main", "sub", "feedback", "version"),
        (
            GcuMain,
            GcuMain.OFFSET,
            GcuMain.STRUCT.format,
            (
                ("mode", _POD_MODE),
                ("pod_status", GcuMainPodStatus),
                ("miss_horizontal", None),
                ("miss_vertical", None),
                ("rel_angle_x", None),
                ("rel_angle_y", None),
                ("rel_angle_z", None),
                ("abs_roll", None),
                ("abs_pitch", None),
                ("abs_yaw", None),
                ("ang_vel_x", None),
                ("ang_vel_y", None),
                ("ang_vel_z", None),
                ("reserved_30_36", None),
            ),
        ),
        (
            GcuSub,
            GcuSub.OFFSET,
            GcuSub.STRUCT.format,
            (
                ("header", None),
                ("hw_version", None),
                ("fw_version", None),
                ("pod_code", _POD_CODE),
                ("error_code", GcuSubErrorCode),
                ("target_distance", None),
                ("target_lon", None),
                ("target_lat", None),
                ("target_alt", None),
                ("zoom_cam1", None),
                ("zoom_cam2", None),
                ("thermal_status", _GCU_SUB_THERMAL_STATUS_VALUES),
                ("camera_status", GcuSubCameraStatus),
                ("time_zone", None),
                ("reserved_67_68", None),
            ),
        ),
    ),
    "parameterless": _PARAMETERLESS,
    "unpack_at": _UNPACK_AT,
    "from_payload": _feedback_from_payload,
}
"""What xfgcu._accel, the optional C decoder, needs to decode these packets as decode_body does (see xfgcu.codec).

Only the newest version has it: the C decoder hands every other version to decode_python.
"""
