# SPDX-License-Identifier: MIT OR Apache-2.0
"""The carrier's attitude, velocity, position and time from the autopilot's MAVLink messages.

Every GCU host packet carries the carrier's attitude, acceleration and velocity (host bytes
12-29, with the INS-valid bit B0) and, in the host sub frame, its GNSS position, GPS week
and millisecond of week and relative height (bytes 37-68). The tracker keeps the newest
values from ATTITUDE (or AUTOPILOT_STATE_FOR_GIMBAL_DEVICE's quaternion),
GLOBAL_POSITION_INT, GPS_RAW_INT and SYSTEM_TIME, in SI units, and hands them to the
client, which writes them into the frames. MAVLink's scales are read from the message
definitions (`fieldunits_by_name`: degE7, mm, cm/s, ...), not typed here.

Stale data is not sent as if it were current: the INS-valid bit is cleared when no
attitude came for `attitude_timeout` seconds, and the sub frame is left out (all zero)
when no position came for `position_timeout` seconds (velocity and acceleration are sent
as 0 when none came for as long).

Time: the document's Appendix 6 converts UTC to GPS week and second without leap seconds,
and `xfgcu.client` does the same with the system clock; the tracker passes the autopilot's
UTC (SYSTEM_TIME.time_unix_usec, advanced by the local clock since it arrived) plus
`leap_seconds` (default 0, as the document does) when it has one.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Protocol

from .attitude import quaternion_is_valid, quaternion_to_euler

# MAVLink unit names -> the factor to SI (deg, m, m/s, s), as the message definitions name them.
_UNITS = {"degE7": 1e-7, "mm": 1e-3, "cm/s": 1e-2, "m/s": 1.0, "us": 1e-6, "ms": 1e-3, "rad": 1.0, "cdeg": 1e-2}


def si(msg: Any, field: str) -> float:
    """`msg.field` in SI units (deg for degE7/cdeg), from the field's MAVLink unit."""
    unit = msg.fieldunits_by_name.get(field, "")
    if unit not in _UNITS:
        raise KeyError(f"{msg.get_type()}.{field}: unit {unit!r} has no conversion")
    return float(getattr(msg, field)) * _UNITS[unit]


def from_si(msg_class: Any, field: str, value: float) -> int:
    """An SI value (deg for degE7) as the raw integer of `msg_class.field`."""
    return round(value / _UNITS[msg_class.fieldunits_by_name[field]])


class CarrierSink(Protocol):
    """What the tracker writes into: xfgcu.client.Client's carrier setters."""

    def set_carrier(
        self,
        *,
        roll_deg: float = ...,
        pitch_deg: float = ...,
        yaw_deg: float = ...,
        accel_mps2: tuple[float, float, float] = ...,
        vel_mps: tuple[float, float, float] = ...,
        ins_valid: bool = ...,
    ) -> None: ...

    def set_gnss(
        self,
        *,
        lat_deg: float,
        lon_deg: float,
        alt_m: float,
        satellites: int = ...,
        relative_height_m: float = ...,
        gps_time_s: float | None = ...,
    ) -> None: ...

    def clear_gnss(self) -> None: ...


@dataclass
class CarrierStats:
    attitude: int = 0
    position: int = 0
    gps: int = 0
    time: int = 0
    rejected: int = 0
    """Messages with values that cannot be an attitude or a position (NaN, out of range)."""


class CarrierTracker:
    def __init__(self, *, attitude_timeout: float = 0.5, position_timeout: float = 2.0, leap_seconds: float = 0.0) -> None:
        self.attitude_timeout = attitude_timeout
        self.position_timeout = position_timeout
        self.leap_seconds = leap_seconds
        self.stats = CarrierStats()
        self.euler_deg: tuple[float, float, float] | None = None
        self.attitude_at: float | None = None
        self.vel_ned: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.accel_ned: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._vel_prev: dict[str, tuple[tuple[float, float, float], float]] = {}  # per message: (velocity, its time)
        self.velocity_at: float | None = None
        self.accel_at: float | None = None
        self.position: tuple[float, float, float, float] | None = None  # lat, lon deg, alt MSL m, relative m
        self.position_at: float | None = None
        self.satellites = 0
        self.fix_type = 0
        self._utc: tuple[float, float] | None = None  # (unix seconds, local monotonic at arrival)

    # ---- input ---------------------------------------------------------------------------

    def feed(self, msg: Any, now: float | None = None) -> bool:
        """Take one MAVLink message from the autopilot; True if it was carrier data."""
        now = time.monotonic() if now is None else now
        kind = msg.get_type()
        if kind == "ATTITUDE":
            angles = (msg.roll, msg.pitch, msg.yaw)
            if not all(math.isfinite(a) for a in angles):
                self.stats.rejected += 1
                return True
            self._attitude(tuple(math.degrees(a) for a in angles), now)  # type: ignore[arg-type]
        elif kind == "AUTOPILOT_STATE_FOR_GIMBAL_DEVICE":
            q = tuple(msg.q)
            if not quaternion_is_valid(q):
                self.stats.rejected += 1
                return True
            self._attitude(tuple(math.degrees(a) for a in quaternion_to_euler(q)), now)  # type: ignore[arg-type]
            vel = (si(msg, "vx"), si(msg, "vy"), si(msg, "vz"))
            if all(math.isfinite(v) for v in vel):
                self._velocity(kind, vel, si(msg, "time_boot_us"), now)
        elif kind == "GLOBAL_POSITION_INT":
            lat, lon = si(msg, "lat"), si(msg, "lon")
            if not (-90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0):
                self.stats.rejected += 1
                return True
            self.position = (lat, lon, si(msg, "alt"), si(msg, "relative_alt"))
            self.position_at = now
            self.stats.position += 1
            self._velocity(kind, (si(msg, "vx"), si(msg, "vy"), si(msg, "vz")), si(msg, "time_boot_ms"), now)
        elif kind == "GPS_RAW_INT":
            self.fix_type = int(msg.fix_type)
            self.satellites = int(msg.satellites_visible) if msg.satellites_visible != 255 else 0
            self.stats.gps += 1
        elif kind == "SYSTEM_TIME":
            if msg.time_unix_usec > 0:
                self._utc = (si(msg, "time_unix_usec"), now)
                self.stats.time += 1
        else:
            return False
        return True

    def _attitude(self, euler_deg: tuple[float, float, float], now: float) -> None:
        self.euler_deg = euler_deg
        self.attitude_at = now
        self.stats.attitude += 1

    def _velocity(self, source: str, vel: tuple[float, float, float], t: float, now: float) -> None:
        """A velocity (NED, m/s) at the autopilot's time `t` (s); the acceleration is the
        difference from the previous velocity of the same message (so two sources do not mix)."""
        prev = self._vel_prev.get(source)
        if prev is not None and 0.0 < t - prev[1] <= 1.0:
            dt = t - prev[1]
            self.accel_ned = ((vel[0] - prev[0][0]) / dt, (vel[1] - prev[0][1]) / dt, (vel[2] - prev[0][2]) / dt)
            self.accel_at = now
        self._vel_prev[source] = (vel, t)
        self.vel_ned = vel
        self.velocity_at = now

    # ---- output --------------------------------------------------------------------------

    def ins_valid(self, now: float) -> bool:
        return self.attitude_at is not None and now - self.attitude_at <= self.attitude_timeout

    def position_valid(self, now: float) -> bool:
        return self.position_at is not None and now - self.position_at <= self.position_timeout

    def gps_time_s(self, now: float) -> float | None:
        """The autopilot's UTC now (plus leap_seconds), or None if it sent none."""
        if self._utc is None:
            return None
        unix, at = self._utc
        return unix + (now - at) + self.leap_seconds

    def apply(self, sink: CarrierSink, now: float | None = None) -> None:
        """Write the carrier data into the client (every packet then carries it)."""
        now = time.monotonic() if now is None else now
        valid = self.ins_valid(now)
        roll, pitch, yaw = self.euler_deg if valid and self.euler_deg is not None else (0.0, 0.0, 0.0)
        north, east, down = self.vel_ned
        an, ae, ad = self.accel_ned
        if self.velocity_at is None or now - self.velocity_at > self.position_timeout:
            north = east = down = 0.0
        if self.accel_at is None or now - self.accel_at > 1.0:  # no two velocities a second apart
            an = ae = ad = 0.0
        fresh = self.position_valid(now)
        sink.set_carrier(
            roll_deg=roll,
            pitch_deg=pitch,
            yaw_deg=yaw % 360.0,
            accel_mps2=(an, ae, -ad),
            vel_mps=(north, east, -down),
            ins_valid=valid,
        )
        if fresh and self.position is not None:
            lat, lon, alt, rel = self.position
            sats = self.satellites if self.fix_type >= 3 else 0
            sink.set_gnss(lat_deg=lat, lon_deg=lon, alt_m=alt, satellites=sats, relative_height_m=rel, gps_time_s=self.gps_time_s(now))
        else:
            sink.clear_gnss()
