"""The spec's numbers that the hand-written runtime uses: ports, baud rates, rates, the sub-frame header, scales and ranges.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

The links (`transport`), the simulator (`sim`) and its pod model (`pod`) read every port,
rate, range and resolution they need from here, so that each number has one source: the
spec. The UDP port roles follow erratum E-UDP-PORT-ROLES: the GCU's own port is
2337 (it listens on it and sends from it) and it sends to port 2338, on the LAN
broadcast address by default.
"""

from __future__ import annotations

from typing import NamedTuple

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

SUB_FRAME_OFFSET = 37
"""Offset of the sub-frame header byte in host and GCU packets (packet.sub_frame.header_offset)."""
SUB_FRAME_HEADER = 0x01
"""The sub-frame header byte the document defines (packet.sub_frame.header). Host byte 30 requests
it; bytes 37-68 are all 0x00 when there is no sub frame."""


class Param(NamedTuple):
    """What the spec says of one named command parameter's raw value."""

    accepted: tuple[tuple[int, int], ...]
    """The raw ranges every codec accepts and encodes: the document's range where it states
    one, the limits of the parameter's type otherwise."""
    scale: float | None
    """Engineering value = raw * scale, in `unit` (None: the raw value is the value)."""
    unit: str
    """The unit of raw * scale ("" when none)."""
    type: str
    """The wire type (u8 s8 u16 s16 u32 s32); `accepted` is its limits where the document gives no range."""
    unstated: tuple[tuple[int, int], ...]
    """The spec's range where the document states none (e.g. a longitude's +-180 deg), with its
    provenance in `unstated_source`: documentation, never enforced. Empty otherwise."""
    unstated_source: str


# (command, parameter) -> Param
PARAMS: dict[tuple[str, str], Param] = {
    ("gaze_guide", "lon"): Param(
        accepted=((-2147483648, 2147483647),),
        scale=1e-07,
        unit="deg",
        type="s32",
        unstated=((-1800000000, 1800000000),),
        unstated_source="the document gives only 'S32. Revolution 1e-7deg' (seed line 557); the range of a longitude in degrees",
    ),
    ("gaze_guide", "lat"): Param(
        accepted=((-2147483648, 2147483647),),
        scale=1e-07,
        unit="deg",
        type="s32",
        unstated=((-900000000, 900000000),),
        unstated_source="the document gives only 'S32. Revolution 1e-7deg' (seed line 560); the range of a latitude in degrees",
    ),
    ("gaze_guide", "alt"): Param(
        accepted=((-2147483648, 2147483647),),
        scale=0.001,
        unit="m",
        type="s32",
        unstated=(),
        unstated_source="",
    ),
    ("track", "action"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("track", "x0"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("track", "y0"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("track", "x1"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("track", "y1"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("click_to_aim", "x"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("click_to_aim", "y"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("osd_coordinate", "coord"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("image_reverse", "reverse"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("time_zone", "zone"): Param(
        accepted=((-128, 127),),
        scale=None,
        unit="h",
        type="s8",
        unstated=(),
        unstated_source="",
    ),
    ("shutter", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("record", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("zoom_in", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("zoom_out", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("zoom_stop", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("zoom_to", "cameras"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("zoom_to", "zoom"): Param(
        accepted=(
            (-32768, -10),
            (1, 10000),
        ),
        scale=None,
        unit="",
        type="s16",
        unstated=(),
        unstated_source="",
    ),
    ("palette", "palette"): Param(
        accepted=((0, 10),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("night_vision", "mode"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("area_temp", "action"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("area_temp", "x0"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("area_temp", "y0"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("area_temp", "x1"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("area_temp", "y1"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("temp_alert", "action"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("temp_alert", "high"): Param(
        accepted=((-32768, 32767),),
        scale=0.1,
        unit="degC",
        type="s16",
        unstated=(),
        unstated_source="",
    ),
    ("temp_alert", "low"): Param(
        accepted=((-32768, 32767),),
        scale=0.1,
        unit="degC",
        type="s16",
        unstated=(),
        unstated_source="",
    ),
    ("isotherm", "mode"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("isotherm", "high"): Param(
        accepted=((-32768, 32767),),
        scale=0.1,
        unit="degC",
        type="s16",
        unstated=(),
        unstated_source="",
    ),
    ("isotherm", "low"): Param(
        accepted=((-32768, 32767),),
        scale=0.1,
        unit="degC",
        type="s16",
        unstated=(),
        unstated_source="",
    ),
    ("spot_temp", "action"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("spot_temp", "x"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("spot_temp", "y"): Param(
        accepted=((0, 10000),),
        scale=None,
        unit="",
        type="u16",
        unstated=(),
        unstated_source="",
    ),
    ("osd", "display"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("pip", "mode"): Param(
        accepted=((0, 4),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("detection", "enable"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("digital_zoom", "enable"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("lighting", "intensity"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
    ("ranging", "mode"): Param(
        accepted=((0, 255),),
        scale=None,
        unit="",
        type="u8",
        unstated=(),
        unstated_source="",
    ),
}
"""Every named command parameter of protocol V0.2: what the codecs accept, resolution, unit, and
the spec's range where the document states none."""
