# SPDX-License-Identifier: MIT OR Apache-2.0
"""The modelled pod behind the virtual GCU (`python -m xfgcu.sim`).

Hand-written runtime (runtime/python/xfgcu/pod.py, copied into the package with a banner).
Every byte it reads or writes goes through the generated codec:
it takes decoded HostPackets and returns GcuPackets for `encode`.

What is modelled, and how (the document leaves the physics open, so these are
the simulator's own choices):

- Operating mode (GCU byte 5). A mode command enters the mode of the same code;
  gaze (geo-coordinates guide) 0x15 enters gaze, click to aim 0x1A ends in head lock.
- Camera angles. Each axis has a joint angle relative to the carrier, limited by
  `Profile` (roll, pitch; yaw is continuous unless limited), and a setpoint that the
  joint slews to at `Profile.slew_dps`. How the roll/pitch/yaw control values
  (host bytes 5-10) move the setpoint is `CONTROL`, the spec's `control` table
  of each mode command: an angular velocity integrates (resolution 0.1 deg/s divided
  by camera 1's zoom, range [-1500, 1500]), a desired Euler angle is an absolute
  target, a desired relative angle a target relative to the carrier (0.01 deg). A
  velocity axis is stabilised in space, except yaw in head follow and orthoview,
  which follows the carrier. Control values count only while host status bit B2
  (control valid) is set. An invalid roll keeps the horizon level; orthoview holds
  pitch at -90 deg.
- Absolute angles are the carrier's attitude (host bytes 12-17, used only while its
  INS is valid, bit B0) plus the joint angles: a small-angle composition, not a
  rotation product. The relative angles are reported in the camera frame of Appendix 4
  (CamPhi = +AngleY, CamThe = -AngleX, as in the Appendix 2 example): rel_angle_x is
  minus the pitch joint angle, rel_angle_y the roll joint angle, rel_angle_z the yaw
  joint angle; the angular velocities ang_vel_x/y/z follow the same mapping.
- Zoom: cameras 1 (visible, up to `Profile.zoom_max`) and 2 (thermal, on models with
  a palette). Continuous zoom in/out until zoom stop or the limit; zoom to a rate
  (ZZ < 0, 0.1x) or to a ratio of the maximum (ZZ > 0: max * ZZ / 10000, the
  document's example). A full sweep takes `Profile.zoom_seconds`.
- Track: the target frame's centre becomes a fixed direction in space; the pod slews
  to it and reports the target-missing (bytes 8-11) from the remaining angle and the
  field of view. Click to aim turns by the clicked point's offset, then holds (head lock).
- Gaze guide: aims at the given point from the carrier's GNSS position (host sub frame,
  flat-earth approximation); gaze lock holds the direction in space. Both need valid INS.
- Recording, OSD, palette, night vision, lighting (turning it on turns night vision on),
  ranging (a rangefinder over flat ground at the carrier's relative height, or a fixed
  `Profile.scene_distance_m` when the height is unknown), thermometry (alerts against
  the scene's `Profile.scene_min_c` / `scene_max_c`), pic-in-pic, detection, digital zoom.
- Execution states: a command the model does not support (Appendix 8, `supports`) gets
  the fail state, or for a failed-camera-mask command the mask of the cameras it named;
  a zoom naming a camera the model lacks fails with those cameras' mask.
- The execute-once rule (`Session`, one per host link): a command whose order equals the
  previous packet's order is not executed again; the answer repeats the execution state
  of the first execution (calibration reports its progress). A null command separates.
- Carrier values outside the document's ranges (decode accepts whatever the field's type
  holds, as real hosts send such values: ArduPilot's signed yaw in the U16 yaw field reads
  535.37 deg for -120 deg). The pod reads an angle as an angle, as firmware that does
  trigonometry with it would: yaw, roll and longitude wrap into their circle (535.37 ->
  175.37 deg, not what the host meant, so its error shows in the reported angles instead
  of being hidden), pitch and latitude, half circles, are clamped to their ends. Nothing is
  rejected, since the document asks the pod to answer every correct packet; each adjusted
  value is counted in `Pod.adjusted` (the simulator's status line shows them).
- Every value the pod reports is kept inside its field (`put`, `fit`, from the generated
  FIELDS: angles wrap, other values are clamped to the documented range), so every answer
  encodes, also with strict=True, whatever the host sent.

The numbers of the spec (control-value ranges and resolutions, parameter resolutions,
screen and zoom spans, field ranges) come from the generated `xfgcu.facts` and FIELDS.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from . import (
    CONTROL,
    ENTERS_MODE,
    STATES,
    AngleControl,
    AreaTemp,
    Calibration,
    CameraMask,
    ClickToAim,
    Command,
    Detection,
    DigitalZoom,
    EulerControl,
    Feedback,
    Focus,
    Fpv,
    GazeGuide,
    GazeLock,
    GcuMain,
    GcuPacket,
    GcuSub,
    HeadFollow,
    HeadLock,
    HostMain,
    HostPacket,
    HostSub,
    ImageReverse,
    ImageReverseMode,
    Isotherm,
    IsothermMode,
    Lighting,
    Neutral,
    NightVision,
    NightVisionMode,
    Null,
    OnOff,
    Order,
    Orthoview,
    Osd,
    OsdCoordinate,
    OsdCoordSource,
    Palette,
    Pip,
    PodCode,
    PodMode,
    Ranging,
    RangingMode,
    Record,
    Shutter,
    SpotTemp,
    SubRequest,
    TempAlert,
    TimeZone,
    Track,
    TrackAction,
    UnknownCommand,
    ZoomIn,
    ZoomOut,
    ZoomStop,
    ZoomTo,
    model_name,
    supports,
)
from ._fields import field_fits, per_unit
from .facts import CONTROL_VALUES, PARAMS, SUB_FRAME_HEADER

VELOCITY = "angular_velocity"
EULER = "euler_angle"
RELATIVE = "relative_angle"
INVALID = "invalid"

# The spec's `control` table and `enters_mode`, as the generator emits them: CONTROL (imported
# above) gives the (roll, pitch, yaw) meaning of the control values in the mode each order enters.
MODE_OF = ENTERS_MODE
"""The operating mode each mode command leads to."""

_FOLLOWING_YAW = (Order.HEAD_FOLLOW, Order.ORTHOVIEW)
_METRES_PER_DEG = 111_320.0  # the model's flat earth: one degree of latitude
_HOLD_S = 0.5  # longest step: a host that goes quiet does not make the pod jump

# The spec's numbers, read from the generated facts and frames (never typed again here).
_SCREEN = PARAMS[("click_to_aim", "x")][0][-1][1]
"""Screen coordinates span [0, _SCREEN] (10000)."""
_ZOOM_RATIO_FULL = PARAMS[("zoom_to", "zoom")][0][-1][1]
"""A positive ZZ of zoom to is a fraction of the zoom range; this value is all of it (10000)."""


def wrap180(deg: float) -> float:
    """`deg` in [-180, 180)."""
    return (deg + 180.0) % 360.0 - 180.0


def _clamp(value: float, lo: float, hi: float) -> float:
    return lo if value < lo else hi if value > hi else value


# ---- frame fields: their resolution and documented range, from the generated FIELDS --------


def to_units(raw: float, scale: float | None) -> float:
    """A raw value (frame field, command parameter or control value) in engineering units."""
    return float(raw) if scale is None else raw / per_unit(scale)


_FIELDS = field_fits((HostMain, HostSub, GcuMain, GcuSub))


def fit(frame: type, name: str, raw: float) -> int:
    """`raw` made a value of the field `name` of `frame` (a frame class).

    An angle whose documented range is the whole circle (yaw [0, 35999], roll and the
    relative angles [-18000, 17999]) wraps into it, as a direction does; any other value is
    clamped into its documented range (or the type's limits where the document gives none).
    NaN counts as 0; infinities clamp. The result always encodes, also with strict=True.
    """
    return _FIELDS[(frame, name)].fit(raw)


def put(frame: Any, name: str, value: float) -> None:
    """Set field `name` of `frame` from `value` in engineering units, kept inside the field."""
    info = _FIELDS[(type(frame), name)]
    setattr(frame, name, info.fit(value * info.factor))


def field_units(frame: Any, name: str, raw: int) -> float:
    """A raw value of field `name` of `frame` in engineering units."""
    return raw / _FIELDS[(type(frame), name)].factor


_ZOOM_FACTOR = _FIELDS[(GcuSub, "zoom_cam1")].factor
"""Raw zoom values per 1x (10: a resolution of 0.1x), the GCU's zoom fields' and a negative ZZ's."""
_FRAME_NAMES = {HostMain: "host_main", HostSub: "host_sub", GcuMain: "gcu_main", GcuSub: "gcu_sub"}
_MISS_FULL = _FIELDS[(GcuMain, "miss_horizontal")].spans[0][1]
"""The target-missing of a target at the edge of the screen (1000), the end of its range."""


def control_units(meaning: str, raw: int) -> float:
    """A control value (host bytes 5-10) read as `meaning`, clamped to its range, in units."""
    span, scale, _ = CONTROL_VALUES[meaning]
    return to_units(raw if span is None else _clamp(raw, *span), scale)


def param_units(command: str, name: str, raw: int) -> float:
    """A command parameter in its engineering units (the spec's resolution)."""
    return to_units(raw, PARAMS[(command, name)][1])


@dataclass(frozen=True)
class Profile:
    """What the document does not say about a model: optics, limits, timings, the scene.

    `Profile.for_model(code)` derives the cameras from the support matrix (camera 1 zooms
    if the model supports zoom to a rate; a palette means a thermal camera 2; area
    temperature measurement means thermometry) and uses the simulator's defaults for the
    rest. Every field can be overridden: `dataclasses.replace(profile, zoom_max=10.0)`.
    """

    code: int
    zoom_max: float = 30.0
    thermal: bool = False
    thermal_zoom_max: float = 8.0
    thermometry: bool = False
    roll_limits: tuple[float, float] = (-45.0, 45.0)
    pitch_limits: tuple[float, float] = (-120.0, 90.0)
    yaw_limits: tuple[float, float] | None = None
    slew_dps: float = 180.0
    zoom_seconds: float = 2.0
    hfov_deg: float = 60.0
    calibration_s: float = 2.0
    hw_version: int = 31
    fw_version: int = 50
    upward: bool = False
    scene_distance_m: float = 500.0
    max_range_m: float = 5000.0
    scene_min_c: float = 15.0
    scene_max_c: float = 35.0

    @classmethod
    def for_model(cls, code: int) -> Profile:
        return cls(
            code=int(code),
            zoom_max=30.0 if supports(code, Order.ZOOM_TO) else 1.0,
            thermal=supports(code, Order.PALETTE),
            thermometry=supports(code, Order.AREA_TEMP),
        )

    @property
    def name(self) -> str:
        return model_name(self.code) or f"unknown model {self.code}"

    @property
    def cameras(self) -> int:
        """The camera mask of the cameras this model has."""
        return int(CameraMask.CAMERA_1 | (CameraMask.CAMERA_2 if self.thermal else 0))


@dataclass
class Axis:
    """One gimbal axis: its joint angle relative to the carrier and the setpoint it slews to.

    The setpoint is absolute (an Euler angle, stabilised in space) or relative to the
    carrier. `lo`/`hi` limit the joint angle; None makes the axis continuous.
    """

    lo: float | None
    hi: float | None
    rel: float = 0.0
    setpoint: float = 0.0
    absolute: bool = True

    def angle(self, carrier: float, absolute: bool) -> float:
        return self.rel + carrier if absolute else self.rel

    def hold(self, absolute: bool, carrier: float) -> None:
        """Keep the current angle, as seen in the given frame."""
        self.absolute = absolute
        self.setpoint = self.angle(carrier, absolute)

    def target(self, absolute: bool, value: float, carrier: float) -> None:
        self.absolute = absolute
        self.setpoint = value

    def desired(self, carrier: float) -> float:
        des = self.setpoint - carrier if self.absolute else self.setpoint
        if self.lo is None or self.hi is None:
            self.setpoint = wrap180(self.setpoint)
            return wrap180(des)
        limited = _clamp(des, self.lo, self.hi)
        if limited != des:  # no wind-up against the limit
            self.setpoint = limited + carrier if self.absolute else limited
        return limited

    def step(self, carrier: float, max_step: float) -> None:
        diff = self.desired(carrier) - self.rel
        if self.lo is None:
            diff = wrap180(diff)
        self.rel += _clamp(diff, -max_step, max_step)
        if self.lo is None:
            self.rel = wrap180(self.rel)

    def settled(self, carrier: float, tolerance: float = 0.01) -> bool:
        diff = self.desired(carrier) - self.rel
        return abs(wrap180(diff) if self.lo is None else diff) <= tolerance


@dataclass
class Zoom:
    """One camera's zoom: the current rate, where it is going, and a continuous direction."""

    max_x: float
    x: float = 1.0
    target: float = 1.0
    direction: int = 0

    def step(self, dt: float, seconds: float) -> None:
        span = self.max_x - 1.0
        if span <= 0:
            return
        move = span / seconds * dt
        if self.direction:
            self.x = _clamp(self.x + self.direction * move, 1.0, self.max_x)
            self.target = self.x
            if self.x in (1.0, self.max_x):
                self.direction = 0
        else:
            self.x += _clamp(self.target - self.x, -move, move)

    def zoom_to(self, zz: int) -> None:
        """ZZ < 0: the rate in 0.1x; ZZ > 0: the fraction of the maximum, 10000 = max.

        A negative ZZ has the resolution of the GCU's zoom fields (0.1x, `_ZOOM_FACTOR`).
        """
        want = -zz / _ZOOM_FACTOR if zz < 0 else self.max_x * zz / _ZOOM_RATIO_FULL
        self.direction = 0
        self.target = _clamp(want, 1.0, self.max_x)


@dataclass(frozen=True)
class Gnss:
    """The carrier's GNSS data from the host's sub frame, as the pod reads them (deg, m)."""

    lat: float
    lon: float
    alt: float
    relative_height: float
    satellites: int


@dataclass
class Session:
    """The execute-once state of one host link: the order of the previous packet."""

    last_order: int = Order.NULL
    last_feedback: Feedback = field(default_factory=Feedback)
    executed: int = 0
    repeats: int = 0


def state_value(order: int, name: str) -> int:
    """The execution state named `name` ('success', 'fail', 'operating') of `order`."""
    for value, state in STATES[order][0].items():
        if state == name:
            return value
    raise KeyError(f"order 0x{order:02X} has no execution state {name!r}")


def fail_state(command: Command) -> int:
    """The execution state of a failure: 'fail', or for a failed-camera-mask command
    the mask of the cameras it named (camera 1 when the mask names none)."""
    named, cameras, _ = STATES[command.order]
    if cameras:
        mask = int(getattr(command, "cameras", CameraMask.CAMERA_1))
        return mask or int(CameraMask.CAMERA_1)
    return state_value(command.order, "fail")


class Pod:
    """A modelled pod of one model. Time is passed in (seconds, any monotonic clock).

    `handle(packet, now, session)` is the whole protocol: it advances the model to `now`,
    takes the host's control values and carrier data, executes the command (once, per the
    execute-once rule) and returns the answer.
    """

    def __init__(
        self,
        model: int = PodCode.D_90AI,
        *,
        profile: Profile | None = None,
        on_execute: Callable[[Command, Feedback], None] | None = None,
    ) -> None:
        self.profile = profile or Profile.for_model(model)
        self.code = self.profile.code
        self.on_execute = on_execute
        p = self.profile
        self.roll = Axis(*p.roll_limits)
        self.pitch = Axis(*p.pitch_limits)
        self.yaw = Axis(*(p.yaw_limits or (None, None)))
        self.zoom = (Zoom(p.zoom_max), Zoom(p.thermal_zoom_max if p.thermal else 1.0))
        self.mode: int = PodMode.HEAD_FOLLOW
        self.control_order: int = Order.HEAD_FOLLOW
        self.now: float | None = None
        # host inputs
        self.carrier = (0.0, 0.0, 0.0)
        self.ins_valid = False
        self.control = (0, 0, 0)
        self.control_valid = False
        self.gnss: Gnss | None = None
        self.adjusted: Counter[str] = Counter()
        """Carrier values outside their documented ranges, by field: wrapped or clamped."""
        # activities
        self.calibrating_until: float | None = None
        self.calibrations = 0
        self.neutral: tuple[Axis, ...] = ()
        self.tracking = False
        self.track_target = (0.0, 0.0)  # absolute (yaw, pitch), deg
        self.before_track = (int(PodMode.HEAD_FOLLOW), int(Order.HEAD_FOLLOW))
        self.miss = (0, 0)
        self.gaze_point: tuple[float, float, float] | None = None  # lat, lon deg, alt m
        self.rates = (0.0, 0.0, 0.0)  # roll, pitch, yaw deg/s
        # camera functions
        self.recording = False
        self.photos = 0
        self.focus_count = 0
        self.osd_on = True
        self.osd_target = False
        self.image_reverse_off = False
        self.time_zone = 0
        self.pip_mode = 1 if p.thermal else 0
        self.palette = 1
        self.night_vision = NightVisionMode.OFF
        self.lighting = 0
        self.ranging = False
        self.detection = False
        self.digital_zoom = False
        self.area_temp = False
        self.area = (0, 0, 0, 0)
        self.temp_alert = False
        self.alert_limits = (0.0, 0.0)  # high, low degC
        self.isotherm = False
        self.isotherm_limits = (0.0, 0.0)
        self.spot_temp = False
        self.spot = (0, 0)
        self._enter(Order.HEAD_FOLLOW)

    # ---- the protocol ------------------------------------------------------------------

    def handle(self, packet: HostPacket, now: float, session: Session) -> GcuPacket:
        """Answer one host packet (the execute-once rule is kept in `session`)."""
        self.advance(now)
        self.take_inputs(packet.main, packet.sub)
        command = packet.command
        order = command.order
        if order == Order.NULL:
            feedback = Feedback(Order.NULL)
        elif order == session.last_order:
            session.repeats += 1
            feedback = self._repeat(session.last_feedback)
        else:
            feedback = self.execute(command, now)
            session.executed += 1
            session.last_feedback = feedback
        session.last_order = order
        sub = self.sub_frame() if packet.main.sub_request == SubRequest.SUB_FRAME_1 else None
        return GcuPacket(self.main_frame(), sub, feedback)

    def execute(self, command: Command, now: float) -> Feedback:
        """Execute one command now, regardless of the execute-once rule."""
        if isinstance(command, UnknownCommand):
            return Feedback(command.order, None, b"")
        if isinstance(command, Null):
            return Feedback(Order.NULL)
        supported = supports(self.code, command.order)
        state = self._run(command, now) if supported else fail_state(command)
        feedback = Feedback(command.order, state)
        if self.on_execute is not None:
            self.on_execute(command, feedback)
        return feedback

    def _repeat(self, previous: Feedback) -> Feedback:
        if previous.order == Order.CALIBRATION and previous.state is not None:
            return Feedback(Order.CALIBRATION, self._calibration_state())
        return previous

    def _calibration_state(self) -> int:
        name = "operating" if self.calibrating_until is not None else "success"
        return state_value(Order.CALIBRATION, name)

    # ---- time --------------------------------------------------------------------------

    def advance(self, now: float) -> None:
        """Move the model on to time `now` with the host inputs it has."""
        if self.now is None:
            self.now = now
            return
        dt = min(now - self.now, _HOLD_S)
        if dt <= 0:
            return
        self.now = now
        before = self.absolute()
        if self.calibrating_until is not None and now >= self.calibrating_until:
            self.calibrating_until = None
        busy = self.calibrating_until is not None or bool(self.neutral)
        meanings = CONTROL.get(self.control_order, (INVALID, INVALID, INVALID))
        if self.control_valid and not busy:
            for axis, meaning, raw in zip(self.axes, meanings, self.control, strict=True):
                if meaning == VELOCITY:
                    axis.setpoint += self.rate_dps(raw) * dt
        if self.control_order == Order.GAZE_GUIDE:
            self._aim_at_gaze_point()
        if self.tracking:
            self.yaw.target(True, self.track_target[0], self.carrier[2])
            self.pitch.target(True, self.track_target[1], self.carrier[1])
        step = self.profile.slew_dps * dt
        for axis, carrier in zip(self.axes, self.carrier, strict=True):
            axis.step(carrier, step)
        if self.neutral and all(a.settled(0.0) for a in self.neutral):
            self.neutral = ()
            self._reanchor()
        for zoom in self.zoom:
            zoom.step(dt, self.profile.zoom_seconds)
        after = self.absolute()
        roll, pitch, yaw = (wrap180(b - a) / dt for a, b in zip(before, after, strict=True))
        self.rates = (roll, pitch, yaw)
        self.miss = self._miss() if self.tracking else (0, 0)

    def carrier_value(self, frame: HostMain | HostSub, name: str) -> float:
        """A carrier value of the host's packet in engineering units, as the modelled pod reads it.

        The document gives each carrier field a range, but a host may send more than that
        (ArduPilot puts its signed yaw into the U16 yaw field: -120.00 deg arrives as 535.37
        deg). The field is an angle, so the pod reads it as firmware doing trigonometry would:
        yaw and roll wrap into their circle (535.37 -> 175.37 deg, not the -120 the host
        meant, so the host's error shows in the reported absolute angles), pitch and latitude,
        whose ranges are half circles, are clamped to them; longitude wraps. Each adjusted
        value is counted in `adjusted` by field.
        """
        raw = getattr(frame, name)
        value = fit(type(frame), name, raw)
        if value != raw:
            self.adjusted[f"{_FRAME_NAMES[type(frame)]}.{name}"] += 1
        return field_units(frame, name, value)

    def take_inputs(self, main: HostMain, sub: HostSub | None) -> None:
        """The host's carrier data and control values (one host packet)."""
        self.ins_valid = main.status.ins_valid
        if self.ins_valid:
            names = ("carrier_roll", "carrier_pitch", "carrier_yaw")
            roll, pitch, yaw = (self.carrier_value(main, name) for name in names)
            self.carrier = (roll, pitch, yaw)
        else:
            self.carrier = (0.0, 0.0, 0.0)
        self.gnss = None
        if sub is not None:
            lat, lon, alt, height = (
                self.carrier_value(sub, name)
                for name in ("carrier_lat", "carrier_lon", "carrier_alt", "relative_height")
            )
            self.gnss = Gnss(lat, lon, alt, height, sub.satellites)
        self.control = (main.roll_control, main.pitch_control, main.yaw_control)
        self.control_valid = main.status.control_valid
        if not self.control_valid or self.calibrating_until is not None or self.neutral:
            return
        if self.control_order == Order.GAZE_GUIDE and any(self.control):
            self.control_order = Order.GAZE_LOCK  # valid, non-zero control values: geo-target lock
            self._reanchor()
        meanings = CONTROL.get(self.control_order, (INVALID, INVALID, INVALID))
        inputs = zip(self.axes, meanings, self.control, self.carrier, strict=True)
        for axis, meaning, raw, carrier in inputs:
            if meaning in (EULER, RELATIVE):
                axis.target(meaning == EULER, control_units(meaning, raw), carrier)

    # ---- derived values ----------------------------------------------------------------

    @property
    def axes(self) -> tuple[Axis, Axis, Axis]:
        return (self.roll, self.pitch, self.yaw)

    def absolute(self) -> tuple[float, float, float]:
        """Absolute (roll, pitch, yaw) of the camera, deg; yaw in [0, 360)."""
        roll, pitch, yaw = (a.rel + c for a, c in zip(self.axes, self.carrier, strict=True))
        return (roll, wrap180(pitch), yaw % 360.0)

    def relative(self) -> tuple[float, float, float]:
        """Joint angles (roll, pitch, yaw) relative to the carrier, deg."""
        return (self.roll.rel, self.pitch.rel, self.yaw.rel)

    def rate_dps(self, raw: int) -> float:
        """An angular velocity control value in deg/s: 0.1 deg/s / the main screen's zoom."""
        return control_units(VELOCITY, raw) / self.zoom[0].x

    def fov(self) -> tuple[float, float]:
        """Horizontal and vertical field of view of camera 1, deg (16:9)."""
        h = self.profile.hfov_deg / self.zoom[0].x
        return h, h * 9 / 16

    def screen_offset(self, x: int, y: int) -> tuple[float, float]:
        """Angles (right, down) from the screen centre to screen point (x, y), deg."""
        h, v = self.fov()
        half = _SCREEN / 2
        return (x - half) / half * h / 2, (y - half) / half * v / 2

    def distance_m(self) -> float:
        """The rangefinder's reading, m; 0 when invalid (ranging off, or nothing in range)."""
        if not self.ranging:
            return 0.0
        height = self.gnss.relative_height if self.gnss is not None else 0.0
        if height <= 0:
            return self.profile.scene_distance_m
        pitch = self.absolute()[1]
        if pitch > -1.0:
            return 0.0
        return min(height / math.sin(math.radians(-pitch)), self.profile.max_range_m)

    def _miss(self) -> tuple[int, int]:
        _, pitch, yaw = self.absolute()
        h, v = self.fov()
        right = wrap180(self.track_target[0] - yaw) / (h / 2) * _MISS_FULL
        down = (pitch - self.track_target[1]) / (v / 2) * _MISS_FULL
        return fit(GcuMain, "miss_horizontal", right), fit(GcuMain, "miss_vertical", down)

    def _aim_at_gaze_point(self) -> None:
        if self.gaze_point is None or self.gnss is None or not self.ins_valid:
            return
        lat, lon, alt = self.gaze_point
        gnss = self.gnss
        north = (lat - gnss.lat) * _METRES_PER_DEG
        east = wrap180(lon - gnss.lon) * _METRES_PER_DEG * math.cos(math.radians(lat))
        up = alt - gnss.alt
        yaw = math.degrees(math.atan2(east, north)) % 360.0
        pitch = math.degrees(math.atan2(up, math.hypot(north, east)))
        self.yaw.target(True, yaw, self.carrier[2])
        self.pitch.target(True, pitch, self.carrier[1])

    # ---- modes -------------------------------------------------------------------------

    def _enter(self, order: int) -> None:
        """Enter the mode of a mode command; every axis holds its angle (no jump)."""
        self.mode = MODE_OF[order]
        self.control_order = Order.HEAD_LOCK if order == Order.CLICK_TO_AIM else order
        self.neutral = ()
        if order != Order.TRACK:
            self.tracking = False
        if order != Order.GAZE_GUIDE:
            self.gaze_point = None
        self._reanchor()

    def _reanchor(self) -> None:
        """Give each axis the frame and setpoint the current mode uses, from its angle now."""
        meanings = CONTROL.get(self.control_order, (INVALID, INVALID, INVALID))
        axes = zip(self.axes, meanings, self.carrier, strict=True)
        for index, (axis, meaning, carrier) in enumerate(axes):
            follows = index == 2 and self.control_order in _FOLLOWING_YAW
            axis.hold(meaning != RELATIVE and not follows, carrier)
        if meanings[0] == INVALID:
            self.roll.target(True, 0.0, self.carrier[0])  # roll invalid: keep the horizon level
        if self.control_order == Order.ORTHOVIEW:
            self.pitch.target(True, -90.0, self.carrier[1])

    def _needs_ins(self) -> bool:
        return self.ins_valid and self.gnss is not None

    # ---- commands ----------------------------------------------------------------------

    def _run(self, cmd: Command, now: float) -> int:
        """Execute a supported command; return its execution state."""
        ok = 0
        fail = fail_state(cmd)
        match cmd:
            case Calibration():
                if self.calibrating_until is None:
                    self.calibrating_until = now + self.profile.calibration_s
                    self.calibrations += 1
                return self._calibration_state()
            case Neutral():
                if self.control_order in (Order.HEAD_LOCK, Order.HEAD_FOLLOW):
                    self.neutral = (self.pitch, self.yaw)
                elif self.control_order == Order.ORTHOVIEW:
                    self.neutral = (self.yaw,)
                else:
                    return fail  # no response in the other modes
                for axis in self.neutral:
                    axis.target(False, 0.0, 0.0)
                return ok
            case GazeGuide(lon=lon, lat=lat, alt=alt):
                if not self._needs_ins():
                    return fail
                self._enter(Order.GAZE_GUIDE)
                lat_deg = _clamp(param_units("gaze_guide", "lat", lat), -90.0, 90.0)
                lon_deg = wrap180(param_units("gaze_guide", "lon", lon))
                self.gaze_point = (lat_deg, lon_deg, param_units("gaze_guide", "alt", alt))
                return ok
            case GazeLock():
                if not self._needs_ins():
                    return fail
                self._enter(Order.GAZE_LOCK)
                return ok
            case Track(action=track_action, x0=x0, y0=y0, x1=x1, y1=y1):
                if track_action == TrackAction.EXIT:
                    if self.tracking:
                        mode, order = self.before_track
                        self._enter(order)
                        self.mode = mode
                    return ok
                if not self.tracking:
                    self.before_track = (self.mode, self.control_order)
                right, down = self.screen_offset((x0 + x1) // 2, (y0 + y1) // 2)
                _, pitch, yaw = self.absolute()
                self._enter(Order.TRACK)
                self.tracking = True
                self.track_target = ((yaw + right) % 360.0, pitch - down)
                self.miss = self._miss()
                return ok
            case ClickToAim(x=x, y=y):
                right, down = self.screen_offset(x, y)
                _, pitch, yaw = self.absolute()
                self._enter(Order.CLICK_TO_AIM)
                self.yaw.target(True, yaw + right, self.carrier[2])
                self.pitch.target(True, pitch - down, self.carrier[1])
                return ok
            case AngleControl() | HeadLock() | HeadFollow() | Orthoview():
                self._enter(cmd.order)
                return ok
            case EulerControl():
                self._enter(cmd.order)
                return ok
            case Fpv():
                self._enter(Order.FPV)
                return ok
            case OsdCoordinate(coord=coord):
                self.osd_target = coord == OsdCoordSource.TARGET
                return ok
            case ImageReverse(reverse=reverse):
                self.image_reverse_off = reverse == ImageReverseMode.AUTO_OFF
                return ok
            case TimeZone(zone=zone):
                self.time_zone = zone
                return ok
            case Shutter():
                self.photos += 1
                return ok
            case Record():
                self.recording = not self.recording
                return ok
            case ZoomIn(cameras=mask) | ZoomOut(cameras=mask) | ZoomStop(cameras=mask):
                direction = {Order.ZOOM_IN: 1, Order.ZOOM_OUT: -1}.get(cmd.order, 0)
                for zoom in self._zooms(mask):
                    zoom.direction = direction
                    zoom.target = zoom.x
                return mask & ~self.profile.cameras
            case ZoomTo(cameras=mask, zoom=zz):
                for zoom in self._zooms(mask):
                    zoom.zoom_to(zz)
                return mask & ~self.profile.cameras
            case Focus():
                self.focus_count += 1
                return ok
            case Palette(palette=palette):
                if not self.profile.thermal:
                    return fail
                self.palette = palette if palette else self.palette % 10 + 1
                return ok
            case NightVision(mode=night_vision):
                self.night_vision = night_vision
                return ok
            case AreaTemp(action=action, x0=x0, y0=y0, x1=x1, y1=y1):
                if not self.profile.thermometry:
                    return fail
                self.area_temp = action == OnOff.ON
                self.area = (x0, y0, x1, y1)
                return ok
            case TempAlert(action=action, high=high, low=low):
                if not self.profile.thermometry:
                    return fail
                self.temp_alert = action == OnOff.ON
                self.alert_limits = (
                    param_units("temp_alert", "high", high),
                    param_units("temp_alert", "low", low),
                )
                return ok
            case Isotherm(mode=isotherm, high=high, low=low):
                if not self.profile.thermometry:
                    return fail
                self.isotherm = isotherm == IsothermMode.INTERVAL
                self.isotherm_limits = (
                    param_units("isotherm", "high", high),
                    param_units("isotherm", "low", low),
                )
                return ok
            case SpotTemp(action=action, x=x, y=y):
                if not self.profile.thermometry:
                    return fail
                self.spot_temp = action == OnOff.ON
                self.spot = (x, y)
                return ok
            case Osd(display=display):
                self.osd_on = display == OnOff.ON
                return ok
            case Pip(mode=pip):
                self.pip_mode = pip if pip else self.pip_mode % 4 + 1
                return ok
            case Detection(enable=enable):
                self.detection = enable == OnOff.ON
                return ok
            case DigitalZoom(enable=enable):
                self.digital_zoom = enable == OnOff.ON
                return ok
            case Lighting(intensity=intensity):
                self.lighting = intensity
                if intensity:  # turning the light on turns night vision on too
                    self.night_vision = NightVisionMode.ON
                return ok
            case Ranging(mode=ranging):
                self.ranging = ranging == RangingMode.ON
                return ok
        return fail

    def _zooms(self, mask: int) -> list[Zoom]:
        present = mask & self.profile.cameras
        return [z for i, z in enumerate(self.zoom) if present & (1 << i)]

    # ---- the GCU's frames ----------------------------------------------------------------

    def main_frame(self) -> GcuMain:
        main = GcuMain(mode=PodMode(self.mode))
        distance = self.distance_m()
        main.pod_status = main.pod_status.replace(
            tracking_success=self.tracking,
            range_valid=distance > 0,
            ranging_on=self.ranging,
            night_vision_on=self.night_vision == NightVisionMode.ON,
            lighting_on=self.lighting > 0,
            upward_power_on=self.profile.upward,
        )
        main.miss_horizontal, main.miss_vertical = self.miss
        roll, pitch, yaw = self.relative()
        put(main, "rel_angle_x", -pitch)
        put(main, "rel_angle_y", roll)
        put(main, "rel_angle_z", yaw)
        roll, pitch, yaw = self.absolute()
        put(main, "abs_roll", roll)  # clamped to the document's [-90, 90]
        put(main, "abs_pitch", pitch)
        put(main, "abs_yaw", yaw)
        roll_rate, pitch_rate, yaw_rate = self.rates
        put(main, "ang_vel_x", -pitch_rate)
        put(main, "ang_vel_y", roll_rate)
        put(main, "ang_vel_z", yaw_rate)
        return main

    def sub_frame(self) -> GcuSub:
        p = self.profile
        sub = GcuSub(header=SUB_FRAME_HEADER, hw_version=p.hw_version, fw_version=p.fw_version)
        sub.pod_code = PodCode(self.code)
        sats = self.gnss.satellites if self.gnss is not None else 0
        sub.error_code = sub.error_code.replace(gnss_unpositioned=sats < 4)
        distance = self.distance_m()
        put(sub, "target_distance", distance)
        if distance > 0 and self._needs_ins():
            lat, lon, alt = self._target_position(distance)
            put(sub, "target_lat", lat)
            put(sub, "target_lon", wrap180(lon))
            put(sub, "target_alt", alt)  # kept inside s32 mm however far the carrier's altitude is
        put(sub, "zoom_cam1", self.zoom[0].x)
        put(sub, "zoom_cam2", self.zoom[1].x if p.thermal else 0.0)
        high, low = self.alert_limits
        sub.thermal_status = sub.thermal_status.replace(
            temp_measure_available=p.thermometry,
            area_temp_on=self.area_temp,
            temp_alert_on=self.temp_alert,
            isotherm_on=self.isotherm,
            spot_temp_on=self.spot_temp,
            high_temp_alert=self.temp_alert and p.scene_max_c > high,
            low_temp_alert=self.temp_alert and p.scene_min_c < low,
        )
        sub.camera_status = sub.camera_status.replace(
            pip_mode=self.pip_mode,
            recording=self.recording,
            image_reverse_off=self.image_reverse_off,
            osd_target_coord=self.osd_target,
            osd_on=self.osd_on,
            digital_zoom_on=self.digital_zoom,
            detection_on=self.detection,
        )
        sub.time_zone = self.time_zone
        return sub

    def _target_position(self, distance: float) -> tuple[float, float, float]:
        assert self.gnss is not None
        _, pitch, yaw = self.absolute()
        ground = distance * math.cos(math.radians(pitch))
        north = ground * math.cos(math.radians(yaw))
        east = ground * math.sin(math.radians(yaw))
        lat = _clamp(self.gnss.lat + north / _METRES_PER_DEG, -90.0, 90.0)
        scale = _METRES_PER_DEG * max(math.cos(math.radians(lat)), 1e-6)
        lon = self.gnss.lon + east / scale
        alt = self.gnss.alt + distance * math.sin(math.radians(pitch))
        return lat, lon, alt
