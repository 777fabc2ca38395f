"""The XF GCU Private Protocol decoder, stacked on sigrok's UART decoder.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

Each UART direction (RX and TX) is scanned for packets as xfgcu.StreamParser
does: a header pair, a length in [72, 257], then the CRC over the whole
packet. On a bad header, length or CRC one byte is dropped and the scan goes on
from the next, so one stray byte costs no packet. A good packet is shown field by
field, in the layout of its version byte; the bytes between packets, a bad CRC
and bad parameters are shown on the error row. A decoder stacked on this one gets
["PACKET", rxtx, bytes] for each packet whose CRC is good.
"""

import struct
from binascii import crc_hqx
from typing import Any

import sigrokdecode as srd

MIN_LENGTH = 72
MAX_LENGTH = 257
ORDER_OFFSET = 69
PAYLOAD_OFFSET = 70
SUB = (37, 69)  # the sub frame's bytes: all zero when it is absent
NO_SUB = bytes(SUB[1] - SUB[0])
# first header byte -> (second header byte, direction, what the packet carries)
HEADERS = {
    0xA8: (0xE5, "host", "parameters"),
    0x8A: (0x5E, "gcu", "execution_state"),
}
ARROW = {"host": "host -> GCU", "gcu": "GCU -> host"}


def crc16(data: bytes) -> int:
    """CRC-16/XMODEM of `data` (binascii.crc_hqx computes it)."""
    return crc_hqx(data, 0)


VERSION_NAMES = {1: "V0.1", 2: "V0.2"}

Byte = tuple[int, int, int]  # a byte the UART decoder gave: (value, first sample, last sample)
Field = tuple[str, int, int, str, float | None, int, str, str | None, tuple[tuple[str, int, int], ...]]
Command = tuple[str, int, tuple[tuple[str, int, int, str, str | None, int | None], ...], dict[int, str]]

# The fields of each frame: (name, offset, size, struct format (little-endian), resolution, decimals, unit,
# enum, bits), where enum names an ENUMS table (of the packet's version) or is None, and bits
# are (name, lowest bit, width). A frame that is the same in several versions has one table.
HOST_MAIN: tuple[Field, ...] = (
    ("roll_control", 5, 2, "<h", None, 0, "", None, ()),
    ("pitch_control", 7, 2, "<h", None, 0, "", None, ()),
    ("yaw_control", 9, 2, "<h", None, 0, "", None, ()),
    (
        "status",
        11,
        1,
        "<B",
        None,
        0,
        "",
        None,
        (
            ("ins_valid", 0, 1),
            ("reserved_b1", 1, 1),
            ("control_valid", 2, 1),
            ("reserved_b3_7", 3, 5),
        ),
    ),
    ("carrier_roll", 12, 2, "<h", 0.01, 2, "deg", None, ()),
    ("carrier_pitch", 14, 2, "<h", 0.01, 2, "deg", None, ()),
    ("carrier_yaw", 16, 2, "<H", 0.01, 2, "deg", None, ()),
    ("carrier_accel_north", 18, 2, "<h", 0.01, 2, "m/s^2", None, ()),
    ("carrier_accel_east", 20, 2, "<h", 0.01, 2, "m/s^2", None, ()),
    ("carrier_accel_up", 22, 2, "<h", 0.01, 2, "m/s^2", None, ()),
    ("carrier_vel_north", 24, 2, "<h", 0.1, 1, "m/s", None, ()),
    ("carrier_vel_east", 26, 2, "<h", 0.1, 1, "m/s", None, ()),
    ("carrier_vel_up", 28, 2, "<h", 0.1, 1, "m/s", None, ()),
    ("sub_request", 30, 1, "<B", None, 0, "", "sub_request", ()),
    ("reserved_31_36", 31, 6, "<6s", None, 0, "", None, ()),
)
HOST_SUB: tuple[Field, ...] = (
    ("header", 37, 1, "<B", None, 0, "", None, ()),
    ("carrier_lon", 38, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("carrier_lat", 42, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("carrier_alt", 46, 4, "<i", 0.001, 3, "m", None, ()),
    ("satellites", 50, 1, "<B", None, 0, "", None, ()),
    ("gnss_time_ms", 51, 4, "<I", 0.001, 3, "s", None, ()),
    ("gnss_week", 55, 2, "<h", None, 0, "", None, ()),
    ("relative_height", 57, 4, "<i", 0.001, 3, "m", None, ()),
    ("reserved_61_68", 61, 8, "<8s", None, 0, "", None, ()),
)
GCU_MAIN_V0_1: tuple[Field, ...] = (
    ("mode", 5, 1, "<B", None, 0, "", "pod_mode", ()),
    (
        "camera_status",
        6,
        2,
        "<H",
        None,
        0,
        "",
        None,
        (
            ("tracking_success", 0, 1),
            ("reserved_b1_6", 1, 6),
            ("range_valid", 7, 1),
            ("ranging_on", 8, 1),
            ("night_vision_on", 9, 1),
            ("lighting_on", 10, 1),
            ("reserved_b11", 11, 1),
            ("upward_power_on", 12, 1),
            ("reserved_b13_15", 13, 3),
        ),
    ),
    ("miss_horizontal", 8, 2, "<h", None, 0, "", None, ()),
    ("miss_vertical", 10, 2, "<h", None, 0, "", None, ()),
    ("rel_angle_x", 12, 2, "<h", 0.01, 2, "deg", None, ()),
    ("rel_angle_y", 14, 2, "<h", 0.01, 2, "deg", None, ()),
    ("rel_angle_z", 16, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_roll", 18, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_pitch", 20, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_yaw", 22, 2, "<H", 0.01, 2, "deg", None, ()),
    ("ang_vel_x", 24, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("ang_vel_y", 26, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("ang_vel_z", 28, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("reserved_30_36", 30, 7, "<7s", None, 0, "", None, ()),
)
GCU_MAIN_V0_2: tuple[Field, ...] = (
    ("mode", 5, 1, "<B", None, 0, "", "pod_mode", ()),
    (
        "pod_status",
        6,
        2,
        "<H",
        None,
        0,
        "",
        None,
        (
            ("tracking_success", 0, 1),
            ("reserved_b1_6", 1, 6),
            ("range_valid", 7, 1),
            ("ranging_on", 8, 1),
            ("night_vision_on", 9, 1),
            ("lighting_on", 10, 1),
            ("reserved_b11", 11, 1),
            ("upward_power_on", 12, 1),
            ("reserved_b13_15", 13, 3),
        ),
    ),
    ("miss_horizontal", 8, 2, "<h", None, 0, "", None, ()),
    ("miss_vertical", 10, 2, "<h", None, 0, "", None, ()),
    ("rel_angle_x", 12, 2, "<h", 0.01, 2, "deg", None, ()),
    ("rel_angle_y", 14, 2, "<h", 0.01, 2, "deg", None, ()),
    ("rel_angle_z", 16, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_roll", 18, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_pitch", 20, 2, "<h", 0.01, 2, "deg", None, ()),
    ("abs_yaw", 22, 2, "<H", 0.01, 2, "deg", None, ()),
    ("ang_vel_x", 24, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("ang_vel_y", 26, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("ang_vel_z", 28, 2, "<h", 0.01, 2, "deg/s", None, ()),
    ("reserved_30_36", 30, 7, "<7s", None, 0, "", None, ()),
)
GCU_SUB_V0_1: tuple[Field, ...] = (
    ("header", 37, 1, "<B", None, 0, "", None, ()),
    ("hw_version", 38, 1, "<B", 0.1, 1, "", None, ()),
    ("fw_version", 39, 1, "<B", 0.1, 1, "", None, ()),
    ("pod_code", 40, 1, "<B", None, 0, "", "pod_code", ()),
    ("reserved_41_42", 41, 2, "<2s", None, 0, "", None, ()),
    ("target_distance", 43, 4, "<i", 0.1, 1, "m", None, ()),
    ("target_lon", 47, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("target_lat", 51, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("target_alt", 55, 4, "<i", 0.001, 3, "m", None, ()),
    ("zoom_cam1", 59, 2, "<H", 0.1, 1, "x", None, ()),
    ("zoom_cam2", 61, 2, "<H", 0.1, 1, "x", None, ()),
    ("reserved_63_68", 63, 6, "<6s", None, 0, "", None, ()),
)
GCU_SUB_V0_2: tuple[Field, ...] = (
    ("header", 37, 1, "<B", None, 0, "", None, ()),
    ("hw_version", 38, 1, "<B", 0.1, 1, "", None, ()),
    ("fw_version", 39, 1, "<B", 0.1, 1, "", None, ()),
    ("pod_code", 40, 1, "<B", None, 0, "", "pod_code", ()),
    (
        "error_code",
        41,
        2,
        "<H",
        None,
        0,
        "",
        None,
        (
            ("reserved_b0_6", 0, 7),
            ("pod_hw_error", 7, 1),
            ("reserved_b8_12", 8, 5),
            ("mavlink_freq_anomaly", 13, 1),
            ("gnss_unpositioned", 14, 1),
            ("gcu_hw_error", 15, 1),
        ),
    ),
    ("target_distance", 43, 4, "<i", 0.1, 1, "m", None, ()),
    ("target_lon", 47, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("target_lat", 51, 4, "<i", 1e-07, 7, "deg", None, ()),
    ("target_alt", 55, 4, "<i", 0.001, 3, "m", None, ()),
    ("zoom_cam1", 59, 2, "<H", 0.1, 1, "x", None, ()),
    ("zoom_cam2", 61, 2, "<H", 0.1, 1, "x", None, ()),
    (
        "thermal_status",
        63,
        1,
        "<B",
        None,
        0,
        "",
        None,
        (
            ("low_temp_alert", 0, 1),
            ("high_temp_alert", 1, 1),
            ("reserved_b2", 2, 1),
            ("spot_temp_on", 3, 1),
            ("isotherm_on", 4, 1),
            ("temp_alert_on", 5, 1),
            ("area_temp_on", 6, 1),
            ("temp_measure_available", 7, 1),
        ),
    ),
    (
        "camera_status",
        64,
        2,
        "<H",
        None,
        0,
        "",
        None,
        (
            ("pip_mode", 0, 3),
            ("reserved_b3", 3, 1),
            ("recording", 4, 1),
            ("reserved_b5_10", 5, 6),
            ("image_reverse_off", 11, 1),
            ("osd_target_coord", 12, 1),
            ("osd_on", 13, 1),
            ("digital_zoom_on", 14, 1),
            ("detection_on", 15, 1),
        ),
    ),
    ("time_zone", 66, 1, "<b", None, 0, "h", None, ()),
    ("reserved_67_68", 67, 2, "<2s", None, 0, "", None, ()),
)

# version byte -> direction -> its frames: (role, offset, size, fields)
FRAMES: dict[int, dict[str, tuple[tuple[str, int, int, tuple[Field, ...]], ...]]] = {
    1: {
        "host": (
            ("main", 5, 32, HOST_MAIN),
            ("sub", 37, 32, HOST_SUB),
        ),
        "gcu": (
            ("main", 5, 32, GCU_MAIN_V0_1),
            ("sub", 37, 32, GCU_SUB_V0_1),
        ),
    },
    2: {
        "host": (
            ("main", 5, 32, HOST_MAIN),
            ("sub", 37, 32, HOST_SUB),
        ),
        "gcu": (
            ("main", 5, 32, GCU_MAIN_V0_2),
            ("sub", 37, 32, GCU_SUB_V0_2),
        ),
    },
}

# version byte -> enum -> value -> name (a pod code's name is its model, as the document spells it)
ENUMS: dict[int, dict[str, dict[int, str]]] = {
    1: {
        "pod_mode": {16: "FPV", 17: "HEAD_LOCK", 18: "HEAD_FOLLOW", 19: "ORTHOVIEW", 20: "EULER_CONTROL", 22: "GAZE", 23: "TRACK"},
        "sub_request": {0: "NONE", 1: "SUB_FRAME_1"},
        "pod_code": {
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
        },
        "on_off": {0: "OFF", 1: "ON"},
        "track_action": {0: "EXIT", 1: "START"},
        "night_vision_mode": {0: "OFF", 1: "ON", 2: "AUTO"},
        "ranging_mode": {0: "OFF", 2: "ON"},
    },
    2: {
        "pod_mode": {
            16: "ANGLE_CONTROL",
            17: "HEAD_LOCK",
            18: "HEAD_FOLLOW",
            19: "ORTHOVIEW",
            20: "EULER_CONTROL",
            22: "GAZE",
            23: "TRACK",
            28: "FPV",
        },
        "sub_request": {0: "NONE", 1: "SUB_FRAME_1"},
        "pod_code": {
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
        },
        "on_off": {0: "OFF", 1: "ON"},
        "track_action": {0: "EXIT", 1: "START"},
        "osd_coord_source": {0: "CARRIER", 1: "TARGET"},
        "image_reverse_mode": {0: "AUTO_ON", 1: "AUTO_OFF"},
        "night_vision_mode": {0: "OFF", 1: "ON", 2: "AUTO"},
        "isotherm_mode": {0: "OFF", 1: "INTERVAL"},
        "ranging_mode": {0: "OFF", 2: "ON"},
    },
}

# version byte -> order -> (command, parameter size, parameters, execution states). A parameter
# is (name, offset in the payload, size, struct format (little-endian), enum or None, fixed value or None).
COMMANDS: dict[int, dict[int, Command]] = {
    1: {
        0x00: (
            "null",
            0,
            (),
            {},
        ),
        0x01: (
            "calibration",
            0,
            (),
            {0: "success", 1: "fail", 2: "operating"},
        ),
        0x03: (
            "neutral",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x10: (
            "fpv",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x11: (
            "head_lock",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x12: (
            "head_follow",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x13: (
            "orthoview",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x14: (
            "euler_control",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x15: (
            "gaze_guide",
            12,
            (
                ("lon", 0, 4, "<i", None, None),
                ("lat", 4, 4, "<i", None, None),
                ("alt", 8, 4, "<i", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x16: (
            "gaze_lock",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x17: (
            "track",
            10,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("action", 1, 1, "<B", "track_action", None),
                ("x0", 2, 2, "<H", None, None),
                ("y0", 4, 2, "<H", None, None),
                ("x1", 6, 2, "<H", None, None),
                ("y1", 8, 2, "<H", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x1A: (
            "click_to_aim",
            5,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("x", 1, 2, "<H", None, None),
                ("y", 3, 2, "<H", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x20: (
            "shutter",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x21: (
            "record",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x22: (
            "zoom_in",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x23: (
            "zoom_out",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x24: (
            "zoom_stop",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x25: (
            "zoom_to",
            3,
            (
                ("cameras", 0, 1, "<B", None, None),
                ("zoom", 1, 2, "<h", None, None),
            ),
            {0: "success"},
        ),
        0x26: (
            "focus",
            1,
            (("byte70", 0, 1, "<B", None, 1),),
            {0: "success", 1: "fail"},
        ),
        0x2A: (
            "palette",
            2,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("palette", 1, 1, "<B", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x2B: (
            "night_vision",
            2,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("mode", 1, 1, "<B", "night_vision_mode", None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x73: (
            "osd",
            1,
            (("display", 0, 1, "<B", "on_off", None),),
            {0: "success", 1: "fail"},
        ),
        0x74: (
            "pip",
            1,
            (("mode", 0, 1, "<B", None, None),),
            {0: "success", 1: "fail"},
        ),
        0x80: (
            "lighting",
            1,
            (("intensity", 0, 1, "<B", None, None),),
            {0: "success", 1: "fail"},
        ),
        0x81: (
            "ranging",
            1,
            (("mode", 0, 1, "<B", "ranging_mode", None),),
            {0: "success", 1: "fail"},
        ),
    },
    2: {
        0x00: (
            "null",
            0,
            (),
            {},
        ),
        0x01: (
            "calibration",
            0,
            (),
            {0: "success", 1: "fail", 2: "operating"},
        ),
        0x03: (
            "neutral",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x06: (
            "osd_coordinate",
            1,
            (("coord", 0, 1, "<B", "osd_coord_source", None),),
            {0: "success", 1: "fail"},
        ),
        0x07: (
            "image_reverse",
            1,
            (("reverse", 0, 1, "<B", "image_reverse_mode", None),),
            {0: "success", 1: "fail"},
        ),
        0x08: (
            "time_zone",
            1,
            (("zone", 0, 1, "<b", None, None),),
            {0: "success", 1: "fail"},
        ),
        0x10: (
            "angle_control",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x11: (
            "head_lock",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x12: (
            "head_follow",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x13: (
            "orthoview",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x14: (
            "euler_control",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x15: (
            "gaze_guide",
            12,
            (
                ("lon", 0, 4, "<i", None, None),
                ("lat", 4, 4, "<i", None, None),
                ("alt", 8, 4, "<i", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x16: (
            "gaze_lock",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x17: (
            "track",
            10,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("action", 1, 1, "<B", "track_action", None),
                ("x0", 2, 2, "<H", None, None),
                ("y0", 4, 2, "<H", None, None),
                ("x1", 6, 2, "<H", None, None),
                ("y1", 8, 2, "<H", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x1A: (
            "click_to_aim",
            5,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("x", 1, 2, "<H", None, None),
                ("y", 3, 2, "<H", None, None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x1C: (
            "fpv",
            0,
            (),
            {0: "success", 1: "fail"},
        ),
        0x20: (
            "shutter",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x21: (
            "record",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x22: (
            "zoom_in",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x23: (
            "zoom_out",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x24: (
            "zoom_stop",
            1,
            (("cameras", 0, 1, "<B", None, None),),
            {0: "success"},
        ),
        0x25: (
            "zoom_to",
            3,
            (
                ("cameras", 0, 1, "<B", None, None),
                ("zoom", 1, 2, "<h", None, None),
            ),
            {0: "success"},
        ),
        0x26: (
            "focus",
            1,
            (("byte70", 0, 1, "<B", None, 1),),
            {0: "success", 1: "fail"},
        ),
        0x2A: (
            "palette",
            2,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("palette", 1, 1, "<B", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x2B: (
            "night_vision",
            2,
            (
                ("byte70", 0, 1, "<B", None, 1),
                ("mode", 1, 1, "<B", "night_vision_mode", None),
            ),
            {0: "success", 1: "fail"},
        ),
        0x30: (
            "area_temp",
            10,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("action", 1, 1, "<B", "on_off", None),
                ("x0", 2, 2, "<H", None, None),
                ("y0", 4, 2, "<H", None, None),
                ("x1", 6, 2, "<H", None, None),
                ("y1", 8, 2, "<H", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x31: (
            "temp_alert",
            6,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("action", 1, 1, "<B", "on_off", None),
                ("high", 2, 2, "<h", None, None),
                ("low", 4, 2, "<h", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x32: (
            "isotherm",
            6,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("mode", 1, 1, "<B", "isotherm_mode", None),
                ("high", 2, 2, "<h", None, None),
                ("low", 4, 2, "<h", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x33: (
            "spot_temp",
            6,
            (
                ("byte70", 0, 1, "<B", None, 2),
                ("action", 1, 1, "<B", "on_off", None),
                ("x", 2, 2, "<H", None, None),
                ("y", 4, 2, "<H", None, None),
            ),
            {0: "success", 2: "fail"},
        ),
        0x73: (
            "osd",
            1,
            (("display", 0, 1, "<B", "on_off", None),),
            {0: "success", 1: "fail"},
        ),
        0x74: (
            "pip",
            1,
            (("mode", 0, 1, "<B", None, None),),
            {0: "success", 1: "fail"},
        ),
        0x75: (
            "detection",
            1,
            (("enable", 0, 1, "<B", "on_off", None),),
            {0: "success", 1: "fail"},
        ),
        0x76: (
            "digital_zoom",
            1,
            (("enable", 0, 1, "<B", "on_off", None),),
            {0: "success", 1: "fail"},
        ),
        0x80: (
            "lighting",
            1,
            (("intensity", 0, 1, "<B", None, None),),
            {0: "success", 1: "fail"},
        ),
        0x81: (
            "ranging",
            1,
            (("mode", 0, 1, "<B", "ranging_mode", None),),
            {0: "success", 1: "fail"},
        ),
    },
}


class Ann:
    PACKET, FIELD, CRC, ERROR, GARBAGE = range(5)


def _value_text(version: int, field: Field, value: int | bytes) -> str:
    """How a field's value reads: raw first, then its meaning (units, enum name or bits)."""
    _name, _offset, size, _fmt, scale, decimals, unit, enum, bits = field
    if isinstance(value, bytes):
        return f"{value.hex().upper()} ({len(value)} bytes)"
    if bits:
        parts = ", ".join(f"{b}={(value >> lsb) & ((1 << width) - 1)}" for b, lsb, width in bits)
        return f"0x{value:0{2 * size}X} {{{parts}}}"
    if enum is not None:
        return f"{value} ({ENUMS[version][enum].get(value, 'unknown')})"
    if scale is not None:
        shown = f"{value * scale:.{decimals}f}"
        return f"{value} ({shown}{' ' + unit if unit else ''})"
    return str(value)


class Decoder(srd.Decoder):
    api_version = 3
    id = "xfgcu"
    name = "XF GCU"
    longname = "XF GCU Private Protocol"
    desc = "Camera gimbal pod commands and telemetry (XF GCU Private Protocol)."
    license = "MIT OR Apache-2.0"  # SPDX; libsigrokdecode shows it as given
    inputs = ["uart"]
    outputs = ["xfgcu"]
    tags = ["Embedded/industrial"]
    annotations = (
        ("packet", "Packet"),
        ("field", "Field"),
        ("crc", "CRC"),
        ("error", "Error"),
        ("garbage", "Bytes outside any packet"),
    )
    annotation_rows = (
        ("packets", "Packets", (Ann.PACKET,)),
        ("fields", "Fields", (Ann.FIELD, Ann.CRC)),
        ("errors", "Errors", (Ann.ERROR, Ann.GARBAGE)),
    )

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        # per UART direction (0 RX, 1 TX): the bytes not yet placed, as (value, ss, es)
        self.pending: dict[int, list[Byte]] = {0: [], 1: []}
        self.skipped: dict[int, list[Byte]] = {0: [], 1: []}

    def start(self) -> None:
        self.out_ann = self.register(srd.OUTPUT_ANN)
        self.out_python = self.register(srd.OUTPUT_PYTHON)

    def decode(self, ss: int, es: int, data: tuple[str, int, Any]) -> None:
        ptype, rxtx, pdata = data
        if ptype != "DATA":
            return
        self.pending[rxtx].append((pdata[0] & 0xFF, ss, es))
        self.scan(rxtx)

    def put_span(self, spans: list[Byte], first: int, last: int, cls: int, texts: list[str]) -> None:
        self.put(spans[first][1], spans[last][2], self.out_ann, [cls, texts])

    def skip(self, rxtx: int) -> None:
        """Drop the first pending byte: it starts no packet. A long run is shown in pieces, as it goes."""
        self.skipped[rxtx].append(self.pending[rxtx].pop(0))
        if len(self.skipped[rxtx]) == MAX_LENGTH:
            self.flush_skipped(rxtx)

    def flush_skipped(self, rxtx: int) -> None:
        run = self.skipped[rxtx]
        if run:
            count = len(run)
            text = " ".join(f"{b:02X}" for b, _, _ in run[:8]) + (" ..." if count > 8 else "")
            self.put_span(run, 0, count - 1, Ann.GARBAGE, [f"{count} byte(s) outside any packet: {text}", f"{count} byte(s)"])
            self.skipped[rxtx] = []

    def scan(self, rxtx: int) -> None:
        buf = self.pending[rxtx]
        while buf:
            header = HEADERS.get(buf[0][0])
            if header is None or (len(buf) >= 2 and buf[1][0] != header[0]):
                self.skip(rxtx)
                continue
            if len(buf) < 4:
                return
            length = buf[2][0] | buf[3][0] << 8
            if not MIN_LENGTH <= length <= MAX_LENGTH:
                self.flush_skipped(rxtx)
                self.put_span(buf, 2, 3, Ann.ERROR, [f"bad length {length}: not in [{MIN_LENGTH}, {MAX_LENGTH}]", "bad length"])
                self.skip(rxtx)
                continue
            if len(buf) < length:
                return
            data = bytes(b for b, _, _ in buf[:length])
            if crc16(data) != 0:  # the CRC over the bytes and their CRC field is 0
                self.flush_skipped(rxtx)
                want = crc16(data[:-2])
                self.put_span(
                    buf,
                    length - 2,
                    length - 1,
                    Ann.ERROR,
                    [f"bad CRC 0x{data[-2] << 8 | data[-1]:04X}: the bytes give 0x{want:04X}", "bad CRC"],
                )
                self.skip(rxtx)
                continue
            self.flush_skipped(rxtx)
            self.show(buf[:length], data, header)
            # for a decoder stacked on this one: ["PACKET", rxtx, the packet's bytes], CRC checked
            self.put(buf[0][1], buf[length - 1][2], self.out_python, ["PACKET", rxtx, data])
            del buf[:length]

    def show(self, spans: list[Byte], data: bytes, header: tuple[int, str, str]) -> None:
        """Annotate one packet whose header, length and CRC are good."""
        _, direction, payload = header
        length = len(data)
        version = data[4]
        order = data[ORDER_OFFSET]
        frames = FRAMES.get(version)
        command = COMMANDS.get(version, {}).get(order)
        name = command[0] if command else f"order 0x{order:02X}"
        version_name = VERSION_NAMES.get(version, f"version {version}")
        self.put_span(
            spans, 0, length - 1, Ann.PACKET, [f"{ARROW[direction]}, {version_name}: {name} ({length} bytes)", f"{direction}: {name}", name]
        )
        self.put_span(spans, 0, 1, Ann.FIELD, [f"header = {data[0]:02X} {data[1]:02X} ({ARROW[direction]})", "header"])
        self.put_span(spans, 2, 3, Ann.FIELD, [f"length = {length}", "length"])
        if frames is None:
            self.put_span(spans, 4, 4, Ann.ERROR, [f"unsupported version {version} (known: {sorted(FRAMES)})", "unsupported version"])
            return
        self.put_span(spans, 4, 4, Ann.FIELD, [f"version = {version} ({version_name})", "version"])
        for role, offset, size, fields in frames[direction]:
            if role == "sub" and data[SUB[0] : SUB[1]] == NO_SUB:
                self.put_span(
                    spans, offset, offset + size - 1, Ann.FIELD, [f"sub = none (bytes {SUB[0]}-{SUB[1] - 1} are zero)", "no sub frame"]
                )
                continue
            for field in fields:
                fname, foffset, fsize, fmt = field[:4]
                value = struct.unpack_from(fmt, data, foffset)[0]
                text = _value_text(version, field, value)
                self.put_span(spans, foffset, foffset + fsize - 1, Ann.FIELD, [f"{role}.{fname} = {text}", f"{fname} = {text}", text])
        meaning = command[0] if command else "undefined"
        self.put_span(spans, ORDER_OFFSET, ORDER_OFFSET, Ann.FIELD, [f"order = 0x{order:02X} ({meaning})", name])
        body = data[PAYLOAD_OFFSET : length - 2]
        if payload == "parameters":
            self.show_params(spans, version, command, body)
        elif body:
            self.show_state(spans, command, body)
        crc = data[-2] << 8 | data[-1]
        self.put_span(spans, length - 2, length - 1, Ann.CRC, [f"crc = 0x{crc:04X} (good)", "CRC good"])

    def show_params(self, spans: list[Byte], version: int, command: Command | None, body: bytes) -> None:
        if not body:
            return
        last = PAYLOAD_OFFSET + len(body) - 1
        if command is None:
            self.put_span(spans, PAYLOAD_OFFSET, last, Ann.FIELD, [f"parameters = {body.hex().upper()} (undefined order)", "parameters"])
            return
        cname, size, params, _states = command
        if len(body) != size:
            self.put_span(
                spans, PAYLOAD_OFFSET, last, Ann.ERROR, [f"bad parameters: {cname} takes {size} byte(s), got {len(body)}", "bad parameters"]
            )
            return
        for pname, offset, psize, fmt, enum, const in params:
            value = struct.unpack_from(fmt, body, offset)[0]
            first = PAYLOAD_OFFSET + offset
            if const is not None:
                ok = value == const
                texts = [
                    f"{cname}.{pname} = 0x{value:02X} (fixed 0x{const:02X})"
                    if ok
                    else f"bad parameters: {cname} byte {first} is 0x{value:02X}, must be 0x{const:02X}"
                ]
                self.put_span(spans, first, first + psize - 1, Ann.FIELD if ok else Ann.ERROR, texts)
                continue
            meaning = ""
            if enum is not None:
                meaning = f" ({ENUMS[version][enum].get(value, 'not a documented value')})"
            self.put_span(
                spans, first, first + psize - 1, Ann.FIELD, [f"{cname}.{pname} = {value}{meaning}", f"{pname} = {value}{meaning}"]
            )

    def show_state(self, spans: list[Byte], command: Command | None, body: bytes) -> None:
        last = PAYLOAD_OFFSET + len(body) - 1
        if command is None or len(body) != 1:
            self.put_span(spans, PAYLOAD_OFFSET, last, Ann.FIELD, [f"state = {body.hex().upper()} (raw)", "state"])
            return
        state = body[0]
        meaning = command[3].get(state, "not a documented state")
        self.put_span(spans, PAYLOAD_OFFSET, last, Ann.FIELD, [f"state = {state} ({meaning})", meaning])
