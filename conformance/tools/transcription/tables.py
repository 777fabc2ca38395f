"""Curated tables: the hand transcription of the Appendix 1 and 2 byte tables (checked
against the complete packets printed in the document), and what the document states
for each example (captions, values, claims that disagree with the bytes).
"""

from .layout import CAMERA_BITS, THERMAL_BITS, Claim, Value

# "Hexadecimal (little-endian)" column of the Appendix 1 table, row by row.
A1_TABLE = [
    "A8",
    "E5",
    "4800",
    "02",
    "0000",
    "6400",
    "9CFF",
    "05",
    "94FB",
    "6500",
    "C05D",
    "7000",
    "90FF",
    "7000",
    "4008",
    "C0F7",
    "4008",
    "01",
    "000000000000",
    "01",
    "24F2DF65",
    "16EEAA16",
    "A3A00000",
    "13",
    "B00C0615",
    "E608",
    "582F0000",
    "0000000000000000",
    "00",
    "5D1B",
]
# OCR glyph fixes needed to turn the printed complete packet into the table bytes.
A1_OCR_FIXES = [("CO 5D", "C0 5D"), ("COF7", "C0F7"), ("AAI16", "AA16"), ("13BO", "13B0")]
A1_OCR_NOTE = (
    "complete packet: 'CO 5D' and 'COF7' read as C0 (O->0); spurious 'I' in "
    "'EEAAI16' dropped; '13BO' read as 13 B0; the table's hex column (glyph fixes "
    "'16EEAA16G' -> 16 EE AA 16, 'COF7' -> C0 F7) gives the same 72 bytes; CRC 5D1B "
    "matches"
)

# "Original Data (Hexadecimal)" column of the Appendix 2 table (byte 0 corrected).
A2_TABLE = [
    "8A",
    "5E",
    "4900",
    "02",
    "12",
    "0180",
    "0CFE",
    "F401",
    "DDFC",
    "2000",
    "4A18",
    "FFFF",
    "A503",
    "4718",
    "FFFF",
    "0100",
    "FEFF",
    "00000000000000",
    "01",
    "1F",
    "32",
    "29",
    "0000",
    "06170000",
    "24F2DF65",
    "16EEAA16",
    "A3A00000",
    "2B01",
    "1400",
    "00",
    "0000",
    "08",
    "0000",
    "2000",
    "EC85",
]
A2_OCR_FIXES: list[tuple[str, str]] = []
A2_OCR_NOTE = (
    "none (the complete packet reads cleanly; the table's byte column agrees "
    "except that its header row shows A8 for byte 0, see doc_claims); CRC EC85 "
    "matches"
)


def table_packet(rows: list[str], ocr_text: str, fixes: list[tuple[str, str]]) -> bytes:
    packet = bytes.fromhex("".join(rows))
    fixed = ocr_text
    for old, new in fixes:
        assert old in fixed, old
        fixed = fixed.replace(old, new)
    assert bytes.fromhex(fixed.replace(" ", "")) == packet, "table and packet disagree"
    return packet


CV1 = {"control_valid": 1}
CV0 = {"control_valid": 0}


def osd_claim(value: int) -> Claim:
    state = "on" if value else "off"
    return {
        "field": "params.display",
        "document_says": f"command table: TT 0x00 - OSD display, 0x01 - OSD undisplay; this example is captioned 'OSD {state}'",
        "bytes_say": f"73 {value:02X}: parameter 0x{value:02X}, i.e. 'OSD {state}' is encoded as {value}",
        "erratum": "E-OSD-PARAM-MEANING",
    }


ISOTHERM_CLAIM: Claim = {
    "field": "order",
    "document_says": "command table lists Isotherm with order 0x02",
    "bytes_say": "byte 69 = 0x32 (the examples and the order sequence 0x30-0x33)",
    "erratum": "E-ISOTHERM-ORDER",
}
RATE_CLAIM: Claim = {
    "field": "main.yaw_control",
    "document_says": "caption '+10 deg/s'; the main-frame table gives an angular velocity resolution of 0.1/zoom deg/s, i.e. 100 raw at 1x",
    "bytes_say": "E8 03 = 1000 (100 deg/s at 1x; 10 deg/s only at 10x zoom or with a 0.01 deg/s resolution)",
    "erratum": "E-ANGULAR-RATE-CAPTION",
}

# (caption prefix in the OCR, id, clean caption, command, main, params, doc_claims)
A5: list[tuple[str, str, str, str, dict[str, Value], dict[str, Value], list[Claim]]] = [
    ("Null command", "null-command", "Null command", "null", {}, {}, []),
    (
        "Pitch control (keep current control mode, control value 100)",
        "pitch-control-100",
        "Pitch control (keep current control mode, control value 100)",
        "null",
        {"pitch_control": 100, "status": CV1},
        {},
        [],
    ),
    (
        "Pitch control (keep current control mode, control value -100)",
        "pitch-control-minus-100",
        "Pitch control (keep current control mode, control value -100)",
        "null",
        {"pitch_control": -100, "status": CV1},
        {},
        [],
    ),
    (
        "Yaw control",
        "yaw-control-1000",
        "Yaw control (keep current control mode, control value 1000)",
        "null",
        {"yaw_control": 1000, "status": CV1},
        {},
        [],
    ),
    ("Neutral", "neutral", "Neutral", "neutral", {}, {}, []),
    ("OSD displays carrier", "osd-coordinate-carrier", "OSD displays carrier's coordinate", "osd_coordinate", {}, {"coord": 0}, []),
    ("OSD displays target", "osd-coordinate-target", "OSD displays target's coordinate", "osd_coordinate", {}, {"coord": 1}, []),
    ("Image auto reverse on", "image-reverse-on", "Image auto reverse on", "image_reverse", {}, {"reverse": 0}, []),
    ("Image auto reverse off", "image-reverse-off", "Image auto reverse off", "image_reverse", {}, {"reverse": 1}, []),
    ("Time zone setting (UTC-2)", "time-zone-utc-minus-2", "Time zone setting (UTC-2)", "time_zone", {}, {"zone": -2}, []),
    (
        "Angle control (control values invalid)",
        "angle-control-invalid",
        "Angle control (control values invalid)",
        "angle_control",
        {"status": CV0},
        {},
        [],
    ),
    (
        "Angle control (Euler angle: roll 0",
        "angle-control-roll-0-pitch-45-yaw-60",
        "Angle control (Euler angle: roll 0°, pitch 45°, yaw 60°)",
        "angle_control",
        {"roll_control": 0, "pitch_control": 4500, "yaw_control": 6000, "status": CV1},
        {},
        [],
    ),
    (
        "Angle control (Euler angle: roll 20",
        "angle-control-roll-20-pitch-0-yaw-0",
        "Angle control (Euler angle: roll 20°, pitch 0°, yaw 0°)",
        "angle_control",
        {"roll_control": 2000, "pitch_control": 0, "yaw_control": 0, "status": CV1},
        {},
        [],
    ),
    ("Head lock (control values invalid)", "head-lock-invalid", "Head lock (control values invalid)", "head_lock", {"status": CV0}, {}, []),
    (
        "Head lock (relative angular velocity",
        "head-lock-rate-plus-10",
        "Head lock (relative angular velocity +10°/s)",
        "head_lock",
        {"yaw_control": 1000, "status": CV1},
        {},
        [RATE_CLAIM],
    ),
    (
        "Head follow (control values invalid)",
        "head-follow-invalid",
        "Head follow (control values invalid)",
        "head_follow",
        {"status": CV0},
        {},
        [],
    ),
    ("Orthoview (control values invalid)", "orthoview-invalid", "Orthoview (control values invalid)", "orthoview", {"status": CV0}, {}, []),
    (
        "Euler angle control (control values invalid)",
        "euler-control-invalid",
        "Euler angle control (control values invalid)",
        "euler_control",
        {"status": CV0},
        {},
        [],
    ),
    (
        "Euler angle control (Euler angle:",
        "euler-control-roll-0-pitch-minus-45-yaw-0",
        "Euler angle control (Euler angle: roll 0°, pitch -45°, yaw 0°)",
        "euler_control",
        {"roll_control": 0, "pitch_control": -4500, "yaw_control": 0, "status": CV1},
        {},
        [],
    ),
    (
        "Start tracking",
        "track-start",
        "Start tracking (X0=100, Y0=100, X1=105, Y1=105)",
        "track",
        {},
        {"action": 1, "x0": 100, "y0": 100, "x1": 105, "y1": 105},
        [],
    ),
    ("Exit tracking", "track-exit", "Exit tracking", "track", {}, {"action": 0}, []),
    ("Click to aim (X=100, Y=100)", "click-to-aim-100-100", "Click to aim (X=100, Y=100)", "click_to_aim", {}, {"x": 100, "y": 100}, []),
    (
        "Click to aim (X=5000, Y=5000)",
        "click-to-aim-5000-5000",
        "Click to aim (X=5000, Y=5000)",
        "click_to_aim",
        {},
        {"x": 5000, "y": 5000},
        [],
    ),
    (
        "Click to aim (X=10000, Y=10000)",
        "click-to-aim-10000-10000",
        "Click to aim (X=10000, Y=10000)",
        "click_to_aim",
        {},
        {"x": 10000, "y": 10000},
        [],
    ),
    (
        "Click to aim (X=10000, Y=5000)",
        "click-to-aim-10000-5000",
        "Click to aim (X=10000, Y=5000)",
        "click_to_aim",
        {},
        {"x": 10000, "y": 5000},
        [],
    ),
    ("FPV (control values invalid)", "fpv-invalid", "FPV (control values invalid)", "fpv", {"status": CV0}, {}, []),
    ("Shutter", "shutter", "Shutter", "shutter", {}, {"cameras": 1}, []),
    ("Start/stop recording", "record", "Start/stop recording", "record", {}, {"cameras": 1}, []),
    ("Camera 1 continuously zooms in", "zoom-in-camera-1", "Camera 1 continuously zooms in", "zoom_in", {}, {"cameras": 1}, []),
    ("Camera 1 continuously zooms out", "zoom-out-camera-1", "Camera 1 continuously zooms out", "zoom_out", {}, {"cameras": 1}, []),
    ("Camera 1 stop zooming", "zoom-stop-camera-1", "Camera 1 stop zooming", "zoom_stop", {}, {"cameras": 1}, []),
    (
        "Camera 1 zooms to specified rate (5000",
        "zoom-to-camera-1-ratio-5000",
        "Camera 1 zooms to specified rate (5000, corresponds to half of max rate)",
        "zoom_to",
        {},
        {"cameras": 1, "zoom": 5000},
        [],
    ),
    (
        "All cameras zoom to specified rate (1.0x)",
        "zoom-to-all-1-0x",
        "All cameras zoom to specified rate (1.0x)",
        "zoom_to",
        {},
        {"cameras": 255, "zoom": -10},
        [],
    ),
    (
        "All cameras zoom to specified rate (5.5x)",
        "zoom-to-all-5-5x",
        "All cameras zoom to specified rate (5.5x)",
        "zoom_to",
        {},
        {"cameras": 255, "zoom": -55},
        [],
    ),
    (
        "Camera 1 zooms to specified rate (60.3x)",
        "zoom-to-camera-1-60-3x",
        "Camera 1 zooms to specified rate (60.3x)",
        "zoom_to",
        {},
        {"cameras": 1, "zoom": -603},
        [],
    ),
    ("Focus", "focus", "Focus", "focus", {}, {}, []),
    ("Next palette option", "palette-next", "Next palette option", "palette", {}, {"palette": 0}, []),
    ("Palette mode 3", "palette-3", "Palette mode 3", "palette", {}, {"palette": 3}, []),
    ("Night vision on", "night-vision-on", "Night vision on", "night_vision", {}, {"mode": 1}, []),
    ("Night vision off", "night-vision-off", "Night vision off", "night_vision", {}, {"mode": 0}, []),
    (
        "Area temperature measurement on",
        "area-temp-on",
        "Area temperature measurement on (X0=4000, Y0=4000, X1=6000, Y1=6000)",
        "area_temp",
        {},
        {"action": 1, "x0": 4000, "y0": 4000, "x1": 6000, "y1": 6000},
        [],
    ),
    ("Area temperature measurement off", "area-temp-off", "Area temperature measurement off", "area_temp", {}, {"action": 0}, []),
    (
        "Temperature alert on",
        "temp-alert-on",
        "Temperature alert on (high alert temperature 30.2 °C, low alert temperature 20.0 °C)",
        "temp_alert",
        {},
        {"action": 1, "high": 302, "low": 200},
        [],
    ),
    ("Temperature alert off", "temp-alert-off", "Temperature alert off", "temp_alert", {}, {"action": 0}, []),
    (
        "Isotherm on",
        "isotherm-on",
        "Isotherm on (interval mode, 15.0 °C~25.2 °C)",
        "isotherm",
        {},
        {"mode": 1, "high": 252, "low": 150},
        [ISOTHERM_CLAIM],
    ),
    ("Isotherm off", "isotherm-off", "Isotherm off", "isotherm", {}, {"mode": 0}, [ISOTHERM_CLAIM]),
    (
        "Spot temperature measurement on",
        "spot-temp-on",
        "Spot temperature measurement on (X=4000, Y=5000)",
        "spot_temp",
        {},
        {"action": 1, "x": 4000, "y": 5000},
        [],
    ),
    ("Spot temperature measurement off", "spot-temp-off", "Spot temperature measurement off", "spot_temp", {}, {"action": 0}, []),
    ("OSD on", "osd-on", "OSD on", "osd", {}, {"display": 1}, [osd_claim(1)]),
    ("OSD off", "osd-off", "OSD off", "osd", {}, {"display": 0}, [osd_claim(0)]),
    ("Next pic-in-pic option", "pip-next", "Next pic-in-pic option", "pip", {}, {"mode": 0}, []),
    ("Pic-in-pic mode 3", "pip-3", "Pic-in-pic mode 3", "pip", {}, {"mode": 3}, []),
    ("Target detection on", "detection-on", "Target detection on", "detection", {}, {"enable": 1}, []),
    ("Target detection off", "detection-off", "Target detection off", "detection", {}, {"enable": 0}, []),
    ("Zoom camera digital zoom on", "digital-zoom-on", "Zoom camera digital zoom on", "digital_zoom", {}, {"enable": 1}, []),
    ("Zoom camera digital zoom off", "digital-zoom-off", "Zoom camera digital zoom off", "digital_zoom", {}, {"enable": 0}, []),
    ("Lighting on (255)", "lighting-on-255", "Lighting on (255)", "lighting", {}, {"intensity": 255}, []),
    ("Lighting off", "lighting-off", "Lighting off", "lighting", {}, {"intensity": 0}, []),
    ("Continuously ranging on", "ranging-on", "Continuously ranging on", "ranging", {}, {"mode": 2}, []),
    ("Continuously ranging off", "ranging-off", "Continuously ranging off", "ranging", {}, {"mode": 0}, []),
]


def claim(field: str, says: str, bytes_say: str, erratum: str) -> Claim:
    return {"field": field, "document_says": says, "bytes_say": bytes_say, "erratum": erratum}


# Appendix 1: every table row, as the raw integer the document states.
A1_EXPECT: dict[str, object] = {
    "order": 0x00,
    "command": "null",
    "main": {
        "roll_control": 0,
        "pitch_control": 100,
        "yaw_control": -100,
        "status": {"ins_valid": 1, "reserved_b1": 0, "control_valid": 1, "reserved_b3_7": 0},
        "carrier_roll": -1132,
        "carrier_pitch": 101,
        "carrier_yaw": 24000,
        "carrier_accel_north": 112,
        "carrier_accel_east": -112,
        "carrier_accel_up": 112,
        "carrier_vel_north": 2112,
        "carrier_vel_east": -2112,
        "carrier_vel_up": 2112,
        "sub_request": 1,
        "reserved_31_36": "000000000000",
    },
    "sub": {
        "header": 1,
        "carrier_lon": 1709175332,
        "carrier_lat": 380300822,
        "carrier_alt": 41123,
        "satellites": 19,
        "gnss_time_ms": 352718000,
        "gnss_week": 2278,
        "relative_height": 12120,
        "reserved_61_68": "0000000000000000",
    },
}
A1_CLAIMS = [
    claim(
        "main.carrier_vel_north",
        "21.123 m/s -> 2112 (table: S16, resolution 0.1 m/s, which would give 211)",
        "40 08 = 2112 (21.12 m/s only at 0.01 m/s)",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.carrier_vel_east",
        "-21.123 m/s -> -2112 (table: resolution 0.1 m/s, which would give -211)",
        "C0 F7 = -2112",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.carrier_vel_up",
        "21.123 m/s -> 2112 (table: resolution 0.1 m/s, which would give 211)",
        "40 08 = 2112",
        "E-CARRIER-VELOCITY-RESOLUTION",
    ),
    claim(
        "sub.gnss_time_ms",
        "row 'GNSS microsecond' (sub-frame table: 'GNSS microsecond U32'), value 352718000",
        "B0 0C 06 15 = 352718000; the value is milliseconds of GNSS week (Appendix 6 "
        "time2gps returns msec; 352718000 ms = 4 d 01:58:38 into week 2278)",
        "E-GNSS-TIME-UNIT",
    ),
    claim("sub.relative_height", "112.12m -> 12120 (resolution 1 mm)", "58 2F 00 00 = 12120 mm = 12.12 m", "E-RELATIVE-HEIGHT-CAPTION"),
]

# Appendix 2: every table row, converted to raw with the table resolution,
# except where the bytes disagree (see A2_CLAIMS).
A2_EXPECT: dict[str, object] = {
    "order": 0x20,
    "command": "shutter",
    "state": 0,
    "main": {
        "mode": 0x12,
        "pod_status": {
            "tracking_success": 1,
            "reserved_b1_6": 0,
            "range_valid": 0,
            "ranging_on": 0,
            "night_vision_on": 0,
            "lighting_on": 0,
            "reserved_b11": 0,
            "upward_power_on": 0,
            "reserved_b13_15": 4,
        },
        "miss_horizontal": -500,
        "miss_vertical": 500,
        "rel_angle_x": -803,
        "rel_angle_y": 32,
        "rel_angle_z": 6218,
        "abs_roll": -1,
        "abs_pitch": 933,
        "abs_yaw": 6215,
        "ang_vel_x": -1,
        "ang_vel_y": 1,
        "ang_vel_z": -2,
        "reserved_30_36": "00000000000000",
    },
    "sub": {
        "header": 1,
        "hw_version": 31,
        "fw_version": 50,
        "pod_code": 41,
        "error_code": {
            "reserved_b0_6": 0,
            "pod_hw_error": 0,
            "reserved_b8_12": 0,
            "mavlink_freq_anomaly": 0,
            "gnss_unpositioned": 0,
            "gcu_hw_error": 0,
        },
        "target_distance": 5894,
        "target_lon": 1709175332,
        "target_lat": 380300822,
        "target_alt": 41123,
        "zoom_cam1": 299,
        "zoom_cam2": 20,
        "thermal_status": {n: 0 for n, _, _ in THERMAL_BITS},
        "camera_status": {n: 0 for n, _, _ in CAMERA_BITS},
        "time_zone": 8,
        "reserved_67_68": "0000",
    },
}
A2_CLAIMS = [
    claim(
        "header",
        "table row 'Byte 0 Header A8 0xA8'",
        "byte 0 = 8A (GCU header 8A 5E; the complete packet and the CRC EC85 agree)",
        "E-A2-HEADER-ROW",
    ),
    claim(
        "main.pod_status",
        "01 80 parsed as 0000 0001 1000 0000: ranging on; range and target coordinate valid (0x0180: ranging_on=1, range_valid=1)",
        "01 80 little-endian = 0x8001: tracking_success=1, reserved_b13_15=4 (bit 15)",
        "E-POD-STATUS-BYTE-ORDER",
    ),
    claim(
        "main.ang_vel_x",
        "FF FF = -0.1 deg/s (table: resolution 0.01 deg/s)",
        "FF FF = -1 = -0.01 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.ang_vel_y",
        "01 00 = 0.1 deg/s (table: resolution 0.01 deg/s)",
        "01 00 = 1 = 0.01 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "main.ang_vel_z",
        "FE FF = -0.2 deg/s (table: resolution 0.01 deg/s)",
        "FE FF = -2 = -0.02 deg/s",
        "E-CAMERA-ANGULAR-VELOCITY-RESOLUTION",
    ),
    claim(
        "sub.target_lat",
        "row 'Byte 51~55 Latitude of target 16 EE AA 16'",
        "latitude is S32 at bytes 51-54 (altitude starts at 55)",
        "E-A2-LATITUDE-BYTES",
    ),
]
