"""gps_time.yaml: GPS time conversion vectors (Appendix 6), computed with calendar/datetime."""

import calendar
import datetime
from collections.abc import Sequence

from .yaml_text import emit_list_file

GPS_EPOCH = calendar.timegm((1980, 1, 6, 0, 0, 0))


def ref_epoch2time(ep: Sequence[int]) -> int | None:
    y, mo, d, h, mi, s = ep
    if not (1970 <= y <= 2099 and 1 <= mo <= 12 and 0 <= h <= 23 and 0 <= mi <= 59 and 0 <= s <= 59):
        return None
    if not 1 <= d <= calendar.monthrange(y, mo)[1]:
        return None
    t = calendar.timegm((y, mo, d, h, mi, s))
    dt = datetime.datetime(y, mo, d, h, mi, s, tzinfo=datetime.timezone.utc)
    assert t == int(dt.timestamp())
    return t


def ref_gpst2time(week: int, sec: int) -> int | None:
    if not (0 <= week <= 32767 and 0 <= sec <= 604799):
        return None
    t = GPS_EPOCH + 604800 * week + sec
    dt = datetime.datetime(1980, 1, 6, tzinfo=datetime.timezone.utc) + datetime.timedelta(weeks=week, seconds=sec)
    assert t == int(dt.timestamp())
    return t


def ref_time2gps(time: int) -> tuple[int, int] | None:
    if time < GPS_EPOCH:
        return None
    t = time - GPS_EPOCH
    week, msec = t // 604800, (t % 604800) * 1000
    return None if week > 32767 else (week, msec)


def build_gps_vectors() -> dict[str, list[dict[str, object]]]:
    e_cases = [
        ("unix-epoch", [1970, 1, 1, 0, 0, 0]),
        ("gps-epoch", [1980, 1, 6, 0, 0, 0]),
        ("leap-day-2000", [2000, 2, 29, 0, 0, 0]),
        ("day-after-leap-day-2000", [2000, 3, 1, 0, 0, 0]),
        ("leap-day-2024", [2024, 2, 29, 12, 34, 56]),
        ("end-of-2023", [2023, 12, 31, 23, 59, 59]),
        ("int32-overflow-2038", [2038, 1, 19, 3, 14, 8]),
        ("appendix1-gnss-time", [2023, 9, 7, 1, 58, 38]),
        ("last-valid-second", [2099, 12, 31, 23, 59, 59]),
        ("first-second-1970", [1970, 1, 1, 0, 0, 1]),
        ("year-2100-invalid", [2100, 1, 1, 0, 0, 0]),
        ("year-1969-invalid", [1969, 12, 31, 23, 59, 59]),
        ("feb-29-2023-invalid", [2023, 2, 29, 0, 0, 0]),
        ("feb-30", [2024, 2, 30, 0, 0, 0]),
        ("april-31-invalid", [2024, 4, 31, 0, 0, 0]),
        ("month-0", [2024, 0, 1, 0, 0, 0]),
        ("month-13", [2024, 13, 1, 0, 0, 0]),
        ("day-0", [2024, 1, 0, 0, 0, 0]),
        ("day-32", [2024, 1, 32, 0, 0, 0]),
        ("hour-24", [2024, 1, 1, 24, 0, 0]),
        ("minute-60", [2024, 1, 1, 0, 60, 0]),
        ("second-60", [2024, 1, 1, 0, 0, 60]),
    ]
    epoch2time: list[dict[str, object]] = []
    for name, ep in e_cases:
        t = ref_epoch2time(ep)
        epoch2time.append({"name": name, "ep": ep, **({"time": t} if t is not None else {"invalid": True})})
    g_cases = [
        ("gps-epoch", 0, 0),
        ("appendix1-week-2278", 2278, 352718),
        ("end-of-week-2277", 2277, 604799),
        ("start-of-week-2278", 2278, 0),
        ("rollover-1024", 1024, 0),
        ("rollover-2048", 2048, 0),
        ("week-3551-int32-overflow", 3551, 0),
        ("largest-valid", 32767, 604799),
        ("negative-week", -1, 0),
        ("week-32768", 32768, 0),
        ("sec-604800", 2278, 604800),
        ("negative-sec", 2278, -1),
    ]
    gpst2time: list[dict[str, object]] = []
    for name, week, sec in g_cases:
        t = ref_gpst2time(week, sec)
        gpst2time.append({"name": name, "week": week, "sec": sec, **({"time": t} if t is not None else {"invalid": True})})
    a1_time = GPS_EPOCH + 604800 * 2278 + 352718
    assert ref_epoch2time([2023, 9, 7, 1, 58, 38]) == a1_time
    leap_day_2024 = ref_epoch2time([2024, 2, 29, 12, 34, 56])
    last_second_2099 = ref_epoch2time([2099, 12, 31, 23, 59, 59])
    assert leap_day_2024 is not None and last_second_2099 is not None
    t_cases = [
        ("gps-epoch", GPS_EPOCH),
        ("one-second-after-gps-epoch", GPS_EPOCH + 1),
        ("one-second-before-gps-epoch", GPS_EPOCH - 1),
        ("unix-epoch-invalid", 0),
        ("appendix1-time", a1_time),
        ("end-of-week-2277", GPS_EPOCH + 604800 * 2278 - 1),
        ("start-of-week-2278", GPS_EPOCH + 604800 * 2278),
        ("rollover-1024", GPS_EPOCH + 604800 * 1024),
        ("rollover-2048", GPS_EPOCH + 604800 * 2048),
        ("leap-day-2024", leap_day_2024),
        ("last-second-of-2099", last_second_2099),
        ("largest-valid-week", GPS_EPOCH + 604800 * 32768 - 1),
        ("week-32768-invalid", GPS_EPOCH + 604800 * 32768),
    ]
    time2gps: list[dict[str, object]] = []
    for name, seconds in t_cases:
        r = ref_time2gps(seconds)
        time2gps.append({"name": name, "time": seconds, **({"week": r[0], "msec": r[1]} if r else {"invalid": True})})
    return {"epoch2time": epoch2time, "gpst2time": gpst2time, "time2gps": time2gps}


GPS_HEADER = """\
# GPS time conversion vectors (Appendix 6 routines, with the DEFINED behaviour
# of the conformance spec rather than the document's C):
#   epoch2time(ep=[Y,M,D,h,m,s]) -> seconds since 1970-01-01 (no leap seconds);
#     valid for 1970<=Y<=2099, 1<=M<=12, 1<=D<=days in month, 0<=h<=23,
#     0<=m<=59, 0<=s<=59, else invalid.
#   gpst2time(week, sec) -> epoch2time([1980,1,6,0,0,0]) + 604800*week + sec;
#     valid for 0<=week<=32767 and 0<=sec<=604799, else invalid.
#   time2gps(time) -> (week, msec): t = time - 315964800, week = t // 604800,
#     msec = (t % 604800) * 1000; valid for time >= 315964800 and week <= 32767.
#
# Generated by conformance/tools/transcribe.py: every expected value was
# computed with Python's calendar.timegm / datetime (independently of any
# codec); `invalid: true` marks inputs outside the valid domain.
"""


def render() -> str:
    """The text of gps_time.yaml."""
    return emit_list_file(GPS_HEADER, list(build_gps_vectors().items()))
