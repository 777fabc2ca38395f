// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * GPS time and UTC conversion without leap seconds (the document's Appendix 6).
 *
 * The document's C routines return 0 or wrap around on bad input; these check their input and
 * throw InvalidValue instead (erratum E-GPS-TIME-ROUTINES). Times are integer seconds since
 * 1970-01-01 00:00:00 on the GPS time scale; every result is an exact integer (far below 2^53).
 *
 * @module
 */

import { InvalidValue } from "./errors.js";

export const MIN_YEAR = 1970;
export const MAX_YEAR = 2099;
export const MAX_WEEK = 32767;
export const SECONDS_PER_WEEK = 604800;
const DAY_OF_YEAR = [1, 32, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335]; // 1-based, non-leap
const MONTH_DAYS = [31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31];

function isLeap(year: number): boolean {
  return year % 4 === 0 && (year % 100 !== 0 || year % 400 === 0);
}

function isInt(value: unknown): value is number {
  return typeof value === "number" && Number.isSafeInteger(value);
}

/** Seconds since 1970 for [year, month, day, hour, minute, second]. */
export function epoch2time(ep: readonly number[]): number {
  if (ep.length !== 6 || !ep.every(isInt)) {
    throw new InvalidValue("epoch2time: expected six integers [Y, M, D, h, m, s]");
  }
  const [year, mon, day, hour, minute, sec] = ep as [number, number, number, number, number, number];
  if (year < MIN_YEAR || year > MAX_YEAR) {
    throw new InvalidValue(`epoch2time: year ${String(year)} is outside [${String(MIN_YEAR)}, ${String(MAX_YEAR)}]`);
  }
  if (mon < 1 || mon > 12) {
    throw new InvalidValue(`epoch2time: month ${String(mon)} is outside [1, 12]`);
  }
  const last = MONTH_DAYS[mon - 1] + (mon === 2 && isLeap(year) ? 1 : 0);
  if (day < 1 || day > last) {
    throw new InvalidValue(`epoch2time: day ${String(day)} is outside [1, ${String(last)}] for ${String(year)}-${String(mon).padStart(2, "0")}`);
  }
  if (!(hour >= 0 && hour <= 23 && minute >= 0 && minute <= 59 && sec >= 0 && sec <= 59)) {
    throw new InvalidValue(`epoch2time: time ${String(hour)}:${String(minute)}:${String(sec)} is not a valid time of day`);
  }
  const leapDays = Math.floor((year - 1969) / 4) - Math.floor((year - 1901) / 100) + Math.floor((year - 1601) / 400);
  let days = (year - 1970) * 365 + leapDays + DAY_OF_YEAR[mon - 1] + day - 2;
  if (mon >= 3 && isLeap(year)) {
    days += 1;
  }
  return days * 86400 + hour * 3600 + minute * 60 + sec;
}

/** The GPS epoch (1980, 1, 6, 0, 0, 0) in seconds since 1970. */
export const GPS_EPOCH = epoch2time([1980, 1, 6, 0, 0, 0]);

/** Seconds since 1970 for GPS `week` and second of week `sec`. */
export function gpst2time(week: number, sec: number): number {
  for (const [name, value, hi] of [["week", week, MAX_WEEK], ["sec", sec, SECONDS_PER_WEEK - 1]] as const) {
    if (!isInt(value) || value < 0 || value > hi) {
      throw new InvalidValue(`gpst2time: ${name} ${String(value)} is outside [0, ${String(hi)}]`);
    }
  }
  return GPS_EPOCH + SECONDS_PER_WEEK * week + sec;
}

/** [GPS week, millisecond of week] for seconds since 1970. */
export function time2gps(time: number): [week: number, msec: number] {
  if (!isInt(time)) {
    throw new InvalidValue("time2gps: expected an integer time");
  }
  const t = time - GPS_EPOCH;
  if (t < 0 || Math.floor(t / SECONDS_PER_WEEK) > MAX_WEEK) {
    throw new InvalidValue(`time2gps: ${String(time)} is outside GPS weeks 0..${String(MAX_WEEK)}`);
  }
  return [Math.floor(t / SECONDS_PER_WEEK), (t % SECONDS_PER_WEEK) * 1000];
}
