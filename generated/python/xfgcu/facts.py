"""The spec's numbers that the hand-written runtime uses: ports, baud rates, rates, scales.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

The links (`transport`), the simulator (`sim`) and its pod model (`pod`) read every port,
rate, range and resolution they need from here, so that each number has one source: the
spec. The UDP port roles follow erratum E-UDP-PORT-ROLES: the GCU's own port is
2337 (it listens on it and sends from it) and it sends to port 2338, on the LAN
broadcast address by default.
"""

from __future__ import annotations

UDP_GCU_PORT = 2337
"""The GCU's own UDP port: it listens on it and sends from it (spec transport.udp.source_port)."""
UDP_HOST_PORT = 2338
"""The UDP port the GCU sends to, by default on the LAN broadcast address (transport.udp.destination_port)."""
TCP_GCU_PORT = 2332
"""The GCU's TCP server port (transport.tcp.port)."""
UART_BAUD_RATES: tuple[int, ...] = (
    115200,
    250000,
    500000,
    1000000,
)
"""The document's UART baud rates; the GCU adapts to any of them (transport.uart.baud_rates)."""
DEFAULT_BAUDRATE = UART_BAUD_RATES[0]
"""The first of the document's UART baud rates."""
RATE_HZ_MIN = 30
"""The lowest recommended rate of host packets, per second (transport.rate_hz)."""
RATE_HZ_MAX = 50
"""The highest recommended rate of host packets, per second (transport.rate_hz)."""

# (raw range or None, resolution or None, unit) of each meaning of the host's control values
CONTROL_VALUES: dict[str, tuple[tuple[int, int] | None, float | None, str]] = {
    "angular_velocity": ((-1500, 1500), 0.1, "deg/s"),
    "euler_angle": ((-18000, 18000), 0.01, "deg"),
    "relative_angle": ((-18000, 18000), 0.01, "deg"),
    "invalid": (None, None, ""),
}
"""The spec's `control_values`: how host bytes 5-10 read under each meaning."""

# (command, parameter) -> (documented raw ranges, resolution or None, unit)
PARAMS: dict[tuple[str, str], tuple[tuple[tuple[int, int], ...], float | None, str]] = {
    ("gaze_guide", "lon"): (((-2147483648, 2147483647),), 1e-07, "deg"),
    ("gaze_guide", "lat"): (((-2147483648, 2147483647),), 1e-07, "deg"),
    ("gaze_guide", "alt"): (((-2147483648, 2147483647),), 0.001, "m"),
    ("track", "action"): (((0, 255),), None, ""),
    ("track", "x0"): (((0, 10000),), None, ""),
    ("track", "y0"): (((0, 10000),), None, ""),
    ("track", "x1"): (((0, 10000),), None, ""),
    ("track", "y1"): (((0, 10000),), None, ""),
    ("click_to_aim", "x"): (((0, 10000),), None, ""),
    ("click_to_aim", "y"): (((0, 10000),), None, ""),
    ("osd_coordinate", "coord"): (((0, 255),), None, ""),
    ("image_reverse", "reverse"): (((0, 255),), None, ""),
    ("time_zone", "zone"): (((-128, 127),), None, "h"),
    ("shutter", "cameras"): (((0, 255),), None, ""),
    ("record", "cameras"): (((0, 255),), None, ""),
    ("zoom_in", "cameras"): (((0, 255),), None, ""),
    ("zoom_out", "cameras"): (((0, 255),), None, ""),
    ("zoom_stop", "cameras"): (((0, 255),), None, ""),
    ("zoom_to", "cameras"): (((0, 255),), None, ""),
    ("zoom_to", "zoom"): (
        (
            (-32768, -10),
            (1, 10000),
        ),
        None,
        "",
    ),
    ("palette", "palette"): (((0, 10),), None, ""),
    ("night_vision", "mode"): (((0, 255),), None, ""),
    ("area_temp", "action"): (((0, 255),), None, ""),
    ("area_temp", "x0"): (((0, 10000),), None, ""),
    ("area_temp", "y0"): (((0, 10000),), None, ""),
    ("area_temp", "x1"): (((0, 10000),), None, ""),
    ("area_temp", "y1"): (((0, 10000),), None, ""),
    ("temp_alert", "action"): (((0, 255),), None, ""),
    ("temp_alert", "high"): (((-32768, 32767),), 0.1, "degC"),
    ("temp_alert", "low"): (((-32768, 32767),), 0.1, "degC"),
    ("isotherm", "mode"): (((0, 255),), None, ""),
    ("isotherm", "high"): (((-32768, 32767),), 0.1, "degC"),
    ("isotherm", "low"): (((-32768, 32767),), 0.1, "degC"),
    ("spot_temp", "action"): (((0, 255),), None, ""),
    ("spot_temp", "x"): (((0, 10000),), None, ""),
    ("spot_temp", "y"): (((0, 10000),), None, ""),
    ("osd", "display"): (((0, 255),), None, ""),
    ("pip", "mode"): (((0, 4),), None, ""),
    ("detection", "enable"): (((0, 255),), None, ""),
    ("digital_zoom", "enable"): (((0, 255),), None, ""),
    ("lighting", "intensity"): (((0, 255),), None, ""),
    ("ranging", "mode"): (((0, 255),), None, ""),
}
"""The range, resolution and unit of every named command parameter of protocol V0.2."""
