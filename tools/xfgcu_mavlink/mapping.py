# SPDX-License-Identifier: MIT OR Apache-2.0
"""The mapping tables: MAVLink messages and commands -> GCU orders, and GCU fields -> MAVLink.

The tables are data. `bridge.py` looks every route up here by its key (the MAVLink name
and the case), so a MAVLink input the bridge handles has a row here, and the tests check
each row both ways (the MAVLink input gives exactly the row's GCU orders, and the orders
reach the virtual GCU's pod model). `render_markdown()` prints the tables; the README's
"PX4 / QGroundControl" section holds its output, and a test keeps the two equal.
"""

from __future__ import annotations

from dataclasses import dataclass

from xfgcu import Order
from xfgcu.facts import PARAMS

# ---- MAVLink -> GCU ----------------------------------------------------------------------


@dataclass(frozen=True)
class Route:
    """One way a MAVLink message or command is carried out on the pod."""

    mavlink: str
    """The MAVLink message or MAV_CMD name."""
    case: str
    """Which variant of it (a flag, a parameter value); '' if there is one."""
    orders: tuple[int, ...]
    """The GCU orders sent, in order ('control values' follow where `control` says)."""
    control: str = ""
    """What the host control values (bytes 5-11) carry afterwards, if anything."""
    note: str = ""

    @property
    def key(self) -> tuple[str, str]:
        return (self.mavlink, self.case)


_ANGLES_EARTH = "roll, pitch, yaw Euler angles"
_ANGLES_VEHICLE = "roll, pitch Euler angles; yaw relative to the vehicle"
_RATES = "pitch and yaw rates (times the zoom rate: the pod divides by it)"
_SETPOINTS = (
    "GIMBAL_DEVICE_SET_ATTITUDE",
    "GIMBAL_MANAGER_SET_ATTITUDE",
    "GIMBAL_MANAGER_SET_PITCHYAW",
    "MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW",
)


def _setpoint_routes(name: str) -> tuple[Route, ...]:
    mode = "the mode command is sent when the mode changes"
    return (
        Route(name, "angles, yaw in earth frame", (Order.EULER_CONTROL,), _ANGLES_EARTH, mode),
        Route(name, "angles, yaw in vehicle frame", (Order.ANGLE_CONTROL,), _ANGLES_VEHICLE, mode),
        Route(name, "rates, yaw in earth frame", (Order.HEAD_LOCK,), _RATES, mode),
        Route(name, "rates, yaw in vehicle frame", (Order.HEAD_FOLLOW,), _RATES, mode),
        Route(name, "neutral flag", (Order.NEUTRAL,), "", "the pod returns to its neutral position"),
    )


ROUTES: tuple[Route, ...] = (
    *(route for name in _SETPOINTS for route in _setpoint_routes(name)),
    Route("MAV_CMD_DO_SET_ROI_LOCATION", "", (Order.GAZE_GUIDE,), "", "the pod aims at the location (needs the carrier's GNSS)"),
    Route("MAV_CMD_DO_SET_ROI_NONE", "", (Order.HEAD_FOLLOW,), "", "back to head follow"),
    Route("MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE", "", (), "", "accepted; recorded in GIMBAL_MANAGER_STATUS"),
    Route("MAV_CMD_IMAGE_START_CAPTURE", "one image", (Order.SHUTTER,), "", "then CAMERA_IMAGE_CAPTURED"),
    Route("MAV_CMD_IMAGE_START_CAPTURE", "interval or several images", (), "", "unsupported: the pod takes one photo per command"),
    Route("MAV_CMD_VIDEO_START_CAPTURE", "not recording", (Order.RECORD,), "", "record toggles: sent only when the pod is not recording"),
    Route("MAV_CMD_VIDEO_START_CAPTURE", "recording", (), "", "accepted, nothing sent"),
    Route("MAV_CMD_VIDEO_STOP_CAPTURE", "recording", (Order.RECORD,), "", "sent only when the pod is recording"),
    Route("MAV_CMD_VIDEO_STOP_CAPTURE", "not recording", (), "", "accepted, nothing sent"),
    Route("MAV_CMD_SET_CAMERA_ZOOM", "continuous in", (Order.ZOOM_IN,)),
    Route("MAV_CMD_SET_CAMERA_ZOOM", "continuous out", (Order.ZOOM_OUT,)),
    Route("MAV_CMD_SET_CAMERA_ZOOM", "continuous stop", (Order.ZOOM_STOP,)),
    Route("MAV_CMD_SET_CAMERA_ZOOM", "range", (Order.ZOOM_TO,), "", "0-100 % of the zoom range as ZZ 1-10000"),
    Route("MAV_CMD_SET_CAMERA_ZOOM", "other zoom types", (), "", "unsupported"),
    Route(
        "MAV_CMD_SET_CAMERA_FOCUS", "auto", (Order.FOCUS,), "", "FOCUS_TYPE_AUTO, AUTO_SINGLE, AUTO_CONTINUOUS: the pod's one-shot focus"
    ),
    Route("MAV_CMD_SET_CAMERA_FOCUS", "other focus types", (), "", "unsupported"),
    Route("MAV_CMD_CAMERA_TRACK_POINT", "", (Order.TRACK,), "", "a square of the given radius around the point"),
    Route("MAV_CMD_CAMERA_TRACK_RECTANGLE", "", (Order.TRACK,)),
    Route("MAV_CMD_CAMERA_STOP_TRACKING", "", (Order.TRACK,), "", "track with action exit"),
    Route("MAV_CMD_SET_CAMERA_MODE", "", (), "", "accepted: the pod takes photos and video in one mode"),
    Route("MAV_CMD_REQUEST_MESSAGE", "a message the bridge sends", (), "", "accepted, then the message"),
    Route("MAV_CMD_REQUEST_MESSAGE", "other messages", (), "", "unsupported"),
)

MANAGER_INPUTS: tuple[str, ...] = (
    "GIMBAL_MANAGER_SET_ATTITUDE",
    "GIMBAL_MANAGER_SET_PITCHYAW",
    "MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW",
    "MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE",
    "MAV_CMD_DO_SET_ROI_LOCATION",
    "MAV_CMD_DO_SET_ROI_NONE",
)
"""The inputs of a gimbal manager (Gimbal Protocol v2): the bridge takes them only as the manager
(`Config.manager`); with `--no-manager` the autopilot (PX4, MNT_MODE_IN=4) is the manager and turns
them into GIMBAL_DEVICE_SET_ATTITUDE."""

BY_KEY: dict[tuple[str, str], Route] = {route.key: route for route in ROUTES}
if len(BY_KEY) != len(ROUTES):
    raise AssertionError("two routes share a key")


def route(mavlink: str, case: str = "") -> Route:
    """The route of a MAVLink input (KeyError if the tables do not list it)."""
    return BY_KEY[(mavlink, case)]


def routes_of_order(order: int) -> tuple[Route, ...]:
    """The routes that send `order`: the table read from the GCU side."""
    return tuple(r for r in ROUTES if order in r.orders)


# Screen coordinates of the track command span [0, SCREEN_SPAN]; zoom to ZZ > 0 is a ratio
# of the zoom range in [1, ZOOM_RATIO_SPAN]; the gaze command's resolutions. All from the
# spec, through the generated xfgcu.facts.
SCREEN_SPAN = PARAMS[("track", "x0")][0][0][1]
ZOOM_RATIO_SPAN = max(hi for _lo, hi in PARAMS[("zoom_to", "zoom")][0])
GAZE_RESOLUTION: dict[str, float] = {}
for _name in ("lon", "lat", "alt"):
    _scale = PARAMS[("gaze_guide", _name)][1]
    if _scale is None:
        raise AssertionError(f"gaze_guide.{_name} has no resolution in the spec")
    GAZE_RESOLUTION[_name] = _scale

GAZE_RAW_RANGE: dict[str, tuple[int, int]] = {}
"""The raw latitude and longitude of a location: the spec's ranges of a latitude and a longitude
(the document gives only the type; the codec accepts the type's limits, the bridge denies a MAVLink
location outside these)."""
for _name in ("lat", "lon"):
    _unstated = PARAMS[("gaze_guide", _name)].unstated
    if len(_unstated) != 1:
        raise AssertionError(f"gaze_guide.{_name} has no range of a location in the spec")
    GAZE_RAW_RANGE[_name] = _unstated[0]

# ---- GCU -> MAVLink ----------------------------------------------------------------------


@dataclass(frozen=True)
class Field:
    """A GCU field and the MAVLink field it fills."""

    gcu: str
    mavlink: str
    how: str


TELEMETRY: tuple[Field, ...] = (
    Field(
        "gcu_main.abs_roll, abs_pitch, abs_yaw",
        "GIMBAL_DEVICE_ATTITUDE_STATUS.q",
        "Z-Y-X Euler angles -> quaternion, yaw in earth frame (flag YAW_IN_EARTH_FRAME)",
    ),
    Field("gcu_main.rel_angle_z", "GIMBAL_DEVICE_ATTITUDE_STATUS.delta_yaw", "yaw relative to the vehicle, rad"),
    Field("gcu_main.ang_vel_y", "GIMBAL_DEVICE_ATTITUDE_STATUS.angular_velocity_x", "+Y is the roll rate (Appendix 4), rad/s"),
    Field("gcu_main.ang_vel_x", "GIMBAL_DEVICE_ATTITUDE_STATUS.angular_velocity_y", "-X is the pitch rate (Appendix 4), rad/s"),
    Field("gcu_main.ang_vel_z", "GIMBAL_DEVICE_ATTITUDE_STATUS.angular_velocity_z", "+Z is the yaw rate (Appendix 4), rad/s"),
    Field("gcu_sub.zoom_cam1", "CAMERA_SETTINGS.zoomLevel", "percent of the zoom range: (zoom - 1) / (max - 1) * 100"),
    Field("gcu_sub.camera_status.recording", "CAMERA_CAPTURE_STATUS.video_status", "1 while recording"),
    Field("gcu_sub.pod_code", "GIMBAL_DEVICE_INFORMATION.model_name, CAMERA_INFORMATION.model_name", "the model name (Appendix 7)"),
    Field(
        "gcu_sub.hw_version, fw_version", "GIMBAL_DEVICE_INFORMATION.hardware_version, firmware_version", "major in byte 0, minor in byte 1"
    ),
    Field("gcu_main.pod_status.tracking_success", "CAMERA_TRACKING_IMAGE_STATUS.tracking_status", "ACTIVE while tracking"),
)

FAILURE_FLAGS: tuple[tuple[str, str], ...] = (
    ("pod_hw_error", "GIMBAL_DEVICE_ERROR_FLAGS_MOTOR_ERROR"),
    ("gcu_hw_error", "GIMBAL_DEVICE_ERROR_FLAGS_SOFTWARE_ERROR"),
    ("mavlink_freq_anomaly", "GIMBAL_DEVICE_ERROR_FLAGS_COMMS_ERROR"),
)
"""gcu_sub.error_code bits -> GIMBAL_DEVICE_ATTITUDE_STATUS.failure_flags. A GCU that does
not answer sets COMMS_ERROR too. The document gives no finer cause for the two hardware
bits; MOTOR (the pod's mechanics) and SOFTWARE (the control unit) are the closest flags."""

# ---- acknowledgements --------------------------------------------------------------------

ACKS: tuple[tuple[str, str, int], ...] = (
    ("the GCU's execution state is success (every order of the route)", "MAV_RESULT_ACCEPTED", 0),
    ("the support matrix: the pod's model cannot do an order of the route", "MAV_RESULT_UNSUPPORTED", 0),
    ("a MAVLink input the tables do not carry out", "MAV_RESULT_UNSUPPORTED", 0),
    ("a gimbal manager command with `--no-manager` (the autopilot is the manager)", "MAV_RESULT_UNSUPPORTED", 0),
    ("either of these two, sent to all components (target component 0)", "none: left to the others", 0),
    ("the GCU's execution state is fail", "MAV_RESULT_FAILED", 1),
    ("the GCU's execution state names failed cameras", "MAV_RESULT_FAILED", 3),
    ("no answer of the order within the timeout (silent pod, link down)", "MAV_RESULT_FAILED", 2),
    ("the bridge's command queue is full (a flood)", "MAV_RESULT_TEMPORARILY_REJECTED", 0),
    ("bad parameters (NaN, out of range)", "MAV_RESULT_DENIED", 0),
)
"""(when, COMMAND_ACK.result, COMMAND_ACK.result_param2)."""

RESULT_PARAM2 = {"fail": 1, "timeout": 2, "failed_cameras": 3}


def _order_name(order: int) -> str:
    for name, value in vars(Order).items():
        if name.isupper() and value == order:
            return f"{name.lower()} (0x{order:02X})"
    return f"0x{order:02X}"


def render_markdown() -> str:
    """The tables as Markdown, as the README shows them."""
    out = ["| MAVLink | case | GCU orders | control values | note |", "|---|---|---|---|---|"]
    rows: dict[tuple[str, tuple[int, ...], str, str], list[str]] = {}  # the setpoint rows share a line
    for r in ROUTES:
        rows.setdefault((r.case, r.orders, r.control, r.note), []).append(f"`{r.mavlink}`")
    for (case, orders, control, note), names in rows.items():
        named = ", ".join(_order_name(o) for o in orders) or "none"
        out.append(f"| {'<br>'.join(names)} | {case or '-'} | {named} | {control or '-'} | {note or '-'} |")
    out += ["", "| GCU field | MAVLink field | how |", "|---|---|---|"]
    out += [f"| `{f.gcu}` | `{f.mavlink}` | {f.how} |" for f in TELEMETRY]
    out += [f"| `gcu_sub.error_code.{bit}` | `failure_flags` {flag} | set while the bit is set |" for bit, flag in FAILURE_FLAGS]
    out += ["", "| when | COMMAND_ACK result | result_param2 |", "|---|---|---|"]
    out += [f"| {when} | `{result}` | {param2} |" for when, result, param2 in ACKS]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(render_markdown(), end="")
