"""Protocol layout (host -> GCU and GCU -> host), written from the document's tables
independently of the spec, and a decoder into the vectors' `expect` shape.
"""

from typing import TypedDict

from .crc import crc_ok

# (name, lowbit, width) of one bit field.
BitField = tuple[str, int, int]
# u8/s8/u16/s16/s32/u32, "hexN" (N raw bytes), or ("bits", size, [BitField]).
FieldType = str | tuple[str, int, list[BitField]]
# (name, offset, type) of one packet field.
Field = tuple[str, int, FieldType]
# A decoded field: an integer, a hex string or a dict of bit fields.
Value = int | str | dict[str, int]
# A statement of the document disagreeing with the bytes (see claim()).
Claim = dict[str, str]

# name: (order, parameter length, [(param name, offset, type)])
# Constant leading bytes (e.g. the 0x01 of track) are not named parameters.
COMMANDS: dict[str, tuple[int, int, list[tuple[str, int, str]]]] = {
    "null": (0x00, 0, []),
    "calibration": (0x01, 0, []),
    "neutral": (0x03, 0, []),
    "osd_coordinate": (0x06, 1, [("coord", 0, "u8")]),
    "image_reverse": (0x07, 1, [("reverse", 0, "u8")]),
    "time_zone": (0x08, 1, [("zone", 0, "s8")]),
    "angle_control": (0x10, 0, []),
    "head_lock": (0x11, 0, []),
    "head_follow": (0x12, 0, []),
    "orthoview": (0x13, 0, []),
    "euler_control": (0x14, 0, []),
    "gaze_guide": (0x15, 12, [("lon", 0, "s32"), ("lat", 4, "s32"), ("alt", 8, "s32")]),
    "gaze_lock": (0x16, 0, []),
    "track": (0x17, 10, [("action", 1, "u8"), ("x0", 2, "u16"), ("y0", 4, "u16"), ("x1", 6, "u16"), ("y1", 8, "u16")]),
    "click_to_aim": (0x1A, 5, [("x", 1, "u16"), ("y", 3, "u16")]),
    "fpv": (0x1C, 0, []),
    "shutter": (0x20, 1, [("cameras", 0, "u8")]),
    "record": (0x21, 1, [("cameras", 0, "u8")]),
    "zoom_in": (0x22, 1, [("cameras", 0, "u8")]),
    "zoom_out": (0x23, 1, [("cameras", 0, "u8")]),
    "zoom_stop": (0x24, 1, [("cameras", 0, "u8")]),
    "zoom_to": (0x25, 3, [("cameras", 0, "u8"), ("zoom", 1, "s16")]),
    "focus": (0x26, 1, []),
    "palette": (0x2A, 2, [("palette", 1, "u8")]),
    "night_vision": (0x2B, 2, [("mode", 1, "u8")]),
    "area_temp": (0x30, 10, [("action", 1, "u8"), ("x0", 2, "u16"), ("y0", 4, "u16"), ("x1", 6, "u16"), ("y1", 8, "u16")]),
    "temp_alert": (0x31, 6, [("action", 1, "u8"), ("high", 2, "s16"), ("low", 4, "s16")]),
    "isotherm": (0x32, 6, [("mode", 1, "u8"), ("high", 2, "s16"), ("low", 4, "s16")]),
    "spot_temp": (0x33, 6, [("action", 1, "u8"), ("x", 2, "u16"), ("y", 4, "u16")]),
    "osd": (0x73, 1, [("display", 0, "u8")]),
    "pip": (0x74, 1, [("mode", 0, "u8")]),
    "detection": (0x75, 1, [("enable", 0, "u8")]),
    "digital_zoom": (0x76, 1, [("enable", 0, "u8")]),
    "lighting": (0x80, 1, [("intensity", 0, "u8")]),
    "ranging": (0x81, 1, [("mode", 0, "u8")]),
}
COMMAND_BY_ORDER = {v[0]: k for k, v in COMMANDS.items()}
# Constant leading parameter bytes.
CONSTANT_PARAMS = {
    "track": {0: 0x01},
    "click_to_aim": {0: 0x01},
    "focus": {0: 0x01},
    "palette": {0: 0x02},
    "night_vision": {0: 0x01},
    "area_temp": {0: 0x02},
    "temp_alert": {0: 0x02},
    "isotherm": {0: 0x02},
    "spot_temp": {0: 0x02},
}

# (name, offset, type); type is u8/s8/u16/s16/s32/u32, "hexN" (N raw bytes),
# or ("bits", size, [(name, lowbit, width)]).
STATUS_BITS: list[BitField] = [("ins_valid", 0, 1), ("reserved_b1", 1, 1), ("control_valid", 2, 1), ("reserved_b3_7", 3, 5)]
HOST_MAIN: list[Field] = [
    ("roll_control", 5, "s16"),
    ("pitch_control", 7, "s16"),
    ("yaw_control", 9, "s16"),
    ("status", 11, ("bits", 1, STATUS_BITS)),
    ("carrier_roll", 12, "s16"),
    ("carrier_pitch", 14, "s16"),
    ("carrier_yaw", 16, "u16"),
    ("carrier_accel_north", 18, "s16"),
    ("carrier_accel_east", 20, "s16"),
    ("carrier_accel_up", 22, "s16"),
    ("carrier_vel_north", 24, "s16"),
    ("carrier_vel_east", 26, "s16"),
    ("carrier_vel_up", 28, "s16"),
    ("sub_request", 30, "u8"),
    ("reserved_31_36", 31, "hex6"),
]
HOST_SUB: list[Field] = [
    ("header", 37, "u8"),
    ("carrier_lon", 38, "s32"),
    ("carrier_lat", 42, "s32"),
    ("carrier_alt", 46, "s32"),
    ("satellites", 50, "u8"),
    ("gnss_time_ms", 51, "u32"),
    ("gnss_week", 55, "s16"),
    ("relative_height", 57, "s32"),
    ("reserved_61_68", 61, "hex8"),
]
POD_STATUS_BITS: list[BitField] = [
    ("tracking_success", 0, 1),
    ("reserved_b1_6", 1, 6),
    ("range_valid", 7, 1),
    ("ranging_on", 8, 1),
    ("night_vision_on", 9, 1),
    ("lighting_on", 10, 1),
    ("reserved_b11", 11, 1),
    ("upward_power_on", 12, 1),
    ("reserved_b13_15", 13, 3),
]
ERROR_BITS: list[BitField] = [
    ("reserved_b0_6", 0, 7),
    ("pod_hw_error", 7, 1),
    ("reserved_b8_12", 8, 5),
    ("mavlink_freq_anomaly", 13, 1),
    ("gnss_unpositioned", 14, 1),
    ("gcu_hw_error", 15, 1),
]
THERMAL_BITS: list[BitField] = [
    ("low_temp_alert", 0, 1),
    ("high_temp_alert", 1, 1),
    ("reserved_b2", 2, 1),
    ("spot_temp_on", 3, 1),
    ("isotherm_on", 4, 1),
    ("temp_alert_on", 5, 1),
    ("area_temp_on", 6, 1),
    ("temp_measure_available", 7, 1),
]
CAMERA_BITS: list[BitField] = [
    ("pip_mode", 0, 3),
    ("reserved_b3", 3, 1),
    ("recording", 4, 1),
    ("reserved_b5_10", 5, 6),
    ("image_reverse_off", 11, 1),
    ("osd_target_coord", 12, 1),
    ("osd_on", 13, 1),
    ("digital_zoom_on", 14, 1),
    ("detection_on", 15, 1),
]
GCU_MAIN: list[Field] = [
    ("mode", 5, "u8"),
    ("pod_status", 6, ("bits", 2, POD_STATUS_BITS)),
    ("miss_horizontal", 8, "s16"),
    ("miss_vertical", 10, "s16"),
    ("rel_angle_x", 12, "s16"),
    ("rel_angle_y", 14, "s16"),
    ("rel_angle_z", 16, "s16"),
    ("abs_roll", 18, "s16"),
    ("abs_pitch", 20, "s16"),
    ("abs_yaw", 22, "u16"),
    ("ang_vel_x", 24, "s16"),
    ("ang_vel_y", 26, "s16"),
    ("ang_vel_z", 28, "s16"),
    ("reserved_30_36", 30, "hex7"),
]
GCU_SUB: list[Field] = [
    ("header", 37, "u8"),
    ("hw_version", 38, "u8"),
    ("fw_version", 39, "u8"),
    ("pod_code", 40, "u8"),
    ("error_code", 41, ("bits", 2, ERROR_BITS)),
    ("target_distance", 43, "s32"),
    ("target_lon", 47, "s32"),
    ("target_lat", 51, "s32"),
    ("target_alt", 55, "s32"),
    ("zoom_cam1", 59, "u16"),
    ("zoom_cam2", 61, "u16"),
    ("thermal_status", 63, ("bits", 1, THERMAL_BITS)),
    ("camera_status", 64, ("bits", 2, CAMERA_BITS)),
    ("time_zone", 66, "s8"),
    ("reserved_67_68", 67, "hex2"),
]

SIZES = {"u8": 1, "s8": 1, "u16": 2, "s16": 2, "u32": 4, "s32": 4}


def get(data: bytes, off: int, typ: FieldType) -> Value:
    if isinstance(typ, tuple):
        _, size, bits = typ
        raw = int.from_bytes(data[off : off + size], "little")
        return {name: (raw >> low) & ((1 << width) - 1) for name, low, width in bits}
    if typ.startswith("hex"):
        return data[off : off + int(typ[3:])].hex()
    size = SIZES[typ]
    return int.from_bytes(data[off : off + size], "little", signed=typ[0] == "s")


class _DecodedBase(TypedDict):
    order: int
    command: str | None
    main: dict[str, Value]
    sub: dict[str, Value]


class Decoded(_DecodedBase, total=False):
    """A packet decoded into the `expect` shape."""

    params: dict[str, Value]
    state: int


def decode(packet: bytes) -> Decoded:
    """Decode a packet into the `expect` shape (full, every field)."""
    host = packet[:2] == b"\xa8\xe5"
    main_fields, sub_fields = (HOST_MAIN, HOST_SUB) if host else (GCU_MAIN, GCU_SUB)
    out: Decoded = {
        "order": packet[69],
        "command": COMMAND_BY_ORDER.get(packet[69]),
        "main": {n: get(packet, o, t) for n, o, t in main_fields},
        "sub": {n: get(packet, o, t) for n, o, t in sub_fields},
    }
    rest = packet[70:-2]
    if host:
        command = out["command"]
        layout = COMMANDS[command][2] if command is not None and command in COMMANDS else []
        out["params"] = {n: get(rest, o, t) for n, o, t in layout}
    elif rest:
        out["state"] = rest[0]
    return out


def structural_problems(packet: bytes) -> list[str]:
    """Header, length field, version, CRC and parameter length checks."""
    problems: list[str] = []
    if packet[:2] not in (b"\xa8\xe5", b"\x8a\x5e"):
        problems.append(f"bad header {packet[:2].hex()}")
    if int.from_bytes(packet[2:4], "little") != len(packet):
        problems.append(f"length field {int.from_bytes(packet[2:4], 'little')} != {len(packet)}")
    if packet[4] != 0x02:
        problems.append(f"version {packet[4]:02x}")
    if not crc_ok(packet):
        problems.append("CRC mismatch")
    if packet[:2] == b"\xa8\xe5" and len(packet) >= 72:
        cmd = COMMAND_BY_ORDER.get(packet[69])
        if cmd is None:
            problems.append(f"unknown order {packet[69]:02x}")
        else:
            plen = COMMANDS[cmd][1]
            if len(packet) - 72 != plen:
                problems.append(f"order {packet[69]:02x} wants {plen} parameter bytes, packet has {len(packet) - 72}")
            for off, val in CONSTANT_PARAMS.get(cmd, {}).items():
                if packet[70 + off] != val:
                    problems.append(f"constant parameter byte {off} is {packet[70 + off]:02x}, not {val:02x}")
    return problems
