"""GPS time and UTC conversion without leap seconds (the document's Appendix 6).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

The document's C routines return 0 or wrap around on bad input; these compute
with exact integers and raise InvalidValue instead (erratum E-GPS-TIME-ROUTINES).
Times are integer seconds since 1970-01-01 00:00:00 on the GPS time scale.
"""

from __future__ import annotations

from collections.abc import Sequence

from .errors import InvalidValue

MIN_YEAR = 1970
MAX_YEAR = 2099
MAX_WEEK = 32767
SECONDS_PER_WEEK = 604800
_DAY_OF_YEAR = (1, 32, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335)  # 1-based, non-leap
_MONTH_DAYS = (31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31)


def _is_leap(year: int) -> bool:
    return year % 4 == 0 and (year % 100 != 0 or year % 400 == 0)


def epoch2time(ep: Sequence[int]) -> int:
    """Seconds since 1970 for [year, month, day, hour, minute, second]."""
    if len(ep) != 6 or any(not isinstance(v, int) or isinstance(v, bool) for v in ep):
        raise InvalidValue("epoch2time: expected six integers [Y, M, D, h, m, s]")
    year, mon, day, hour, minute, sec = ep
    if not MIN_YEAR <= year <= MAX_YEAR:
        raise InvalidValue(f"epoch2time: year {year} is outside [{MIN_YEAR}, {MAX_YEAR}]")
    if not 1 <= mon <= 12:
        raise InvalidValue(f"epoch2time: month {mon} is outside [1, 12]")
    last = _MONTH_DAYS[mon - 1] + (1 if mon == 2 and _is_leap(year) else 0)
    if not 1 <= day <= last:
        raise InvalidValue(f"epoch2time: day {day} is outside [1, {last}] for {year}-{mon:02d}")
    if not (0 <= hour <= 23 and 0 <= minute <= 59 and 0 <= sec <= 59):
        raise InvalidValue(f"epoch2time: time {hour}:{minute}:{sec} is not a valid time of day")
    leap_days = (year - 1969) // 4 - (year - 1901) // 100 + (year - 1601) // 400
    days = (year - 1970) * 365 + leap_days + _DAY_OF_YEAR[mon - 1] + day - 2
    if mon >= 3 and _is_leap(year):
        days += 1
    return days * 86400 + hour * 3600 + minute * 60 + sec


GPS_EPOCH = epoch2time((1980, 1, 6, 0, 0, 0))


def gpst2time(week: int, sec: int) -> int:
    """Seconds since 1970 for GPS `week` and second of week `sec`."""
    for name, value, hi in (("week", week, MAX_WEEK), ("sec", sec, SECONDS_PER_WEEK - 1)):
        if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value <= hi:
            raise InvalidValue(f"gpst2time: {name} {value!r} is outside [0, {hi}]")
    return GPS_EPOCH + SECONDS_PER_WEEK * week + sec


def time2gps(time: int) -> tuple[int, int]:
    """(GPS week, millisecond of week) for seconds since 1970."""
    if not isinstance(time, int) or isinstance(time, bool):
        raise InvalidValue("time2gps: expected an integer time")
    t = time - GPS_EPOCH
    if t < 0 or t // SECONDS_PER_WEEK > MAX_WEEK:
        raise InvalidValue(f"time2gps: {time} is outside GPS weeks 0..{MAX_WEEK}")
    return t // SECONDS_PER_WEEK, (t % SECONDS_PER_WEEK) * 1000
