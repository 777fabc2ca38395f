//! The spec's GPS-time limits (`gps_time`), for [`crate::gpstime`] (which re-exports them).
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

/// The first year [`epoch2time`](crate::epoch2time) accepts.
pub const MIN_YEAR: i64 = 1970;
/// The last year [`epoch2time`](crate::epoch2time) accepts.
pub const MAX_YEAR: i64 = 2099;
/// The last GPS week [`gpst2time`](crate::gpst2time) and [`time2gps`](crate::time2gps) accept.
pub const MAX_WEEK: i64 = 32767;
/// Seconds in a GPS week.
pub const SECONDS_PER_WEEK: i64 = 604_800;
/// The GPS epoch 1980-1-6-0-0-0 in seconds since 1970.
pub const GPS_EPOCH: i64 = 315_964_800;
#[cfg(test)]
pub(super) const GPS_EPOCH_DATE: [i64; 6] = [1980, 1, 6, 0, 0, 0];
