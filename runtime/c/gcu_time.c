/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * GPS time and UTC without leap seconds (the document's Appendix 6): gcu_epoch2time,
 * gcu_gpst2time and gcu_time2gps of gcu.h, with checked 64-bit arithmetic where the
 * document's routines wrap around. The limits (GCU_GPS_*) come from gcu.h.
 */
#include "gcu.h"

/* Day of year of each month's first day (1-based, non-leap), and month lengths. */
static const uint16_t DAY_OF_YEAR[12] = {1, 32, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335};
static const uint8_t MONTH_DAYS[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

static bool is_leap(int32_t year)
{
    return year % 4 == 0 && (year % 100 != 0 || year % 400 == 0);
}

int gcu_epoch2time(const int32_t ep[6], int64_t *seconds)
{
    int32_t year, mon, day, hour, min, sec, last;
    int64_t days;
    if (ep == NULL || seconds == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    year = ep[0];
    mon = ep[1];
    day = ep[2];
    hour = ep[3];
    min = ep[4];
    sec = ep[5];
    if (year < GCU_GPS_MIN_YEAR || year > GCU_GPS_MAX_YEAR || mon < 1 || mon > 12) {
        return GCU_ERR_INVALID_VALUE;
    }
    last = (int32_t)MONTH_DAYS[mon - 1] + ((mon == 2 && is_leap(year)) ? 1 : 0);
    if (day < 1 || day > last || hour < 0 || hour > 23 || min < 0 || min > 59 || sec < 0 || sec > 59) {
        return GCU_ERR_INVALID_VALUE;
    }
    /* every operand below is non-negative and small: no overflow, exact division */
    days = (int64_t)(year - 1970) * 365 + (year - 1969) / 4 - (year - 1901) / 100 + (year - 1601) / 400
        + (int64_t)DAY_OF_YEAR[mon - 1] + day - 2;
    if (mon >= 3 && is_leap(year)) {
        days += 1;
    }
    *seconds = days * 86400 + (int64_t)hour * 3600 + (int64_t)min * 60 + sec;
    return GCU_OK;
}

int gcu_gpst2time(int32_t week, int32_t sec, int64_t *seconds)
{
    if (seconds == NULL || week < 0 || week > GCU_GPS_MAX_WEEK || sec < 0 || sec > GCU_GPS_SECONDS_PER_WEEK - 1) {
        return GCU_ERR_INVALID_VALUE;
    }
    *seconds = (int64_t)GCU_GPS_EPOCH + (int64_t)GCU_GPS_SECONDS_PER_WEEK * week + sec;
    return GCU_OK;
}

int gcu_time2gps(int64_t seconds, int16_t *week, uint32_t *msec)
{
    int64_t t, w;
    if (week == NULL || msec == NULL || seconds < (int64_t)GCU_GPS_EPOCH) {
        return GCU_ERR_INVALID_VALUE;
    }
    t = seconds - (int64_t)GCU_GPS_EPOCH; /* in [0, INT64_MAX - GCU_GPS_EPOCH]: no overflow */
    w = t / GCU_GPS_SECONDS_PER_WEEK;
    if (w > GCU_GPS_MAX_WEEK) {
        return GCU_ERR_INVALID_VALUE;
    }
    *week = (int16_t)w;
    *msec = (uint32_t)(t % GCU_GPS_SECONDS_PER_WEEK) * 1000u;
    return GCU_OK;
}

