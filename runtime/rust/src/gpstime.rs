// SPDX-License-Identifier: MIT OR Apache-2.0
//! GPS time and UTC conversion without leap seconds (the document's Appendix 6).
//!
//! The document's C routines return 0 or wrap around on bad input; these compute with
//! checked integer arithmetic and return [`Error::InvalidValue`] instead (erratum
//! E-GPS-TIME-ROUTINES). Times are integer seconds since 1970-01-01 00:00:00 on the GPS time
//! scale.

use crate::error::{Error, Invalid};

mod limits;

#[cfg(test)]
use limits::GPS_EPOCH_DATE;
pub use limits::{GPS_EPOCH, MAX_WEEK, MAX_YEAR, MIN_YEAR, SECONDS_PER_WEEK};

const LAST_SECOND: i64 = SECONDS_PER_WEEK - 1;

/// The 1-based day of the year of each month's first day, in a non-leap year.
const DAY_OF_YEAR: [i64; 12] = [1, 32, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335];
const MONTH_DAYS: [i64; 12] = [31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31];

/// A GPS week and millisecond of the week.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct GpsTime {
    /// GPS week, 0..=[`MAX_WEEK`].
    pub week: u16,
    /// Milliseconds of the week.
    pub msec: u32,
}

fn is_leap(year: i64) -> bool {
    let divides = |n: i64| year.checked_rem(n) == Some(0);
    divides(4) && (!divides(100) || divides(400))
}

fn bad(field: &'static str, value: i64) -> Error {
    Error::InvalidValue(Invalid::out_of_range(field, value))
}

fn ok(value: Option<i64>, field: &'static str) -> Result<i64, Error> {
    value.ok_or_else(|| bad(field, 0))
}

fn check(field: &'static str, value: i64, lo: i64, hi: i64) -> Result<i64, Error> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(bad(field, value))
    }
}

/// Seconds since 1970 of `[year, month, day, hour, minute, second]`.
///
/// Accepts [`MIN_YEAR`] <= year <= [`MAX_YEAR`], month 1-12, day 1..days-in-month, hour 0-23, minute 0-59 and
/// second 0-59; anything else is [`Error::InvalidValue`].
///
/// ```
/// assert_eq!(xfgcu::epoch2time([1980, 1, 6, 0, 0, 0]), Ok(xfgcu::GPS_EPOCH));
/// assert_eq!(xfgcu::epoch2time([2024, 2, 29, 12, 0, 0]), Ok(1_709_208_000));
/// assert!(xfgcu::epoch2time([2023, 2, 29, 0, 0, 0]).is_err());
/// ```
pub fn epoch2time(ep: [i64; 6]) -> Result<i64, Error> {
    let [year, mon, day, hour, minute, sec] = ep;
    check("epoch2time.year", year, MIN_YEAR, MAX_YEAR)?;
    check("epoch2time.month", mon, 1, 12)?;
    let index = usize::try_from(mon.saturating_sub(1)).map_err(|_| bad("epoch2time.month", mon))?;
    let month_days = MONTH_DAYS
        .get(index)
        .copied()
        .ok_or_else(|| bad("epoch2time.month", mon))?;
    let last = if mon == 2 && is_leap(year) {
        29
    } else {
        month_days
    };
    check("epoch2time.day", day, 1, last)?;
    check("epoch2time.hour", hour, 0, 23)?;
    check("epoch2time.minute", minute, 0, 59)?;
    check("epoch2time.second", sec, 0, 59)?;
    let first = DAY_OF_YEAR
        .get(index)
        .copied()
        .ok_or_else(|| bad("epoch2time.month", mon))?;
    ok(
        seconds(year, mon, day, first, hour, minute, sec),
        "epoch2time",
    )
}

/// The arithmetic of [`epoch2time`] on range-checked values: it cannot overflow, and is checked anyway.
fn seconds(
    year: i64,
    mon: i64,
    day: i64,
    first: i64,
    hour: i64,
    minute: i64,
    sec: i64,
) -> Option<i64> {
    // The leap days since 1970 before this year (Gregorian rule); every operand is positive.
    let leap_days = year
        .checked_sub(1969)?
        .checked_div(4)?
        .checked_sub(year.checked_sub(1901)?.checked_div(100)?)?
        .checked_add(year.checked_sub(1601)?.checked_div(400)?)?;
    let after_leap_day = i64::from(mon >= 3 && is_leap(year));
    let days = year
        .checked_sub(1970)?
        .checked_mul(365)?
        .checked_add(leap_days)?
        .checked_add(first)?
        .checked_add(day)?
        .checked_sub(2)?
        .checked_add(after_leap_day)?;
    days.checked_mul(86_400)?
        .checked_add(hour.checked_mul(3600)?)?
        .checked_add(minute.checked_mul(60)?)?
        .checked_add(sec)
}

/// Seconds since 1970 of GPS `week` (0..=[`MAX_WEEK`]) and second of week `sec` (0..[`SECONDS_PER_WEEK`]).
///
/// ```
/// assert_eq!(xfgcu::gpst2time(0, 0), Ok(xfgcu::GPS_EPOCH));
/// assert!(xfgcu::gpst2time(-1, 0).is_err());
/// assert!(xfgcu::gpst2time(0, 604_800).is_err());
/// ```
pub fn gpst2time(week: i64, sec: i64) -> Result<i64, Error> {
    check("gpst2time.week", week, 0, MAX_WEEK)?;
    check("gpst2time.sec", sec, 0, LAST_SECOND)?;
    ok(
        SECONDS_PER_WEEK
            .checked_mul(week)
            .and_then(|s| s.checked_add(GPS_EPOCH))
            .and_then(|s| s.checked_add(sec)),
        "gpst2time",
    )
}

/// The GPS week and millisecond of week of `time` (seconds since 1970), from the GPS epoch
/// to the end of week [`MAX_WEEK`].
///
/// ```
/// let t = xfgcu::gpst2time(2278, 352_718).unwrap();
/// assert_eq!(xfgcu::time2gps(t), Ok(xfgcu::GpsTime { week: 2278, msec: 352_718_000 }));
/// assert!(xfgcu::time2gps(0).is_err());
/// ```
pub fn time2gps(time: i64) -> Result<GpsTime, Error> {
    let t = time
        .checked_sub(GPS_EPOCH)
        .ok_or_else(|| bad("time2gps.time", time))?;
    if t < 0 {
        return Err(bad("time2gps.time", time));
    }
    let week = ok(t.checked_div(SECONDS_PER_WEEK), "time2gps")?;
    let rest = ok(t.checked_rem(SECONDS_PER_WEEK), "time2gps")?;
    if week > MAX_WEEK {
        return Err(bad("time2gps.time", time));
    }
    Ok(GpsTime {
        week: u16::try_from(week).map_err(|_| bad("time2gps.time", time))?,
        msec: u32::try_from(ok(rest.checked_mul(1000), "time2gps")?)
            .map_err(|_| bad("time2gps.time", time))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gps_epoch_constant_is_the_spec_epoch() {
        assert_eq!(epoch2time(GPS_EPOCH_DATE), Ok(GPS_EPOCH));
    }

    #[test]
    fn extremes_are_rejected_not_wrapped() {
        assert!(time2gps(i64::MIN).is_err());
        assert!(time2gps(i64::MAX).is_err());
        assert!(epoch2time([i64::MAX; 6]).is_err());
        assert!(gpst2time(i64::MAX, 0).is_err());
        let last = gpst2time(MAX_WEEK, LAST_SECOND).unwrap();
        assert_eq!(
            time2gps(last).map(|g| g.week),
            Ok(u16::try_from(MAX_WEEK).unwrap())
        );
        assert!(time2gps(last + 1).is_err());
    }
}
