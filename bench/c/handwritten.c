/* The hand-written baseline codec of bench/c (see handwritten.h). */
#include "handwritten.h"

#include <string.h>

static const uint16_t CRC_TAB[256] = {
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50a5, 0x60c6, 0x70e7, 0x8108, 0x9129, 0xa14a, 0xb16b, 0xc18c, 0xd1ad, 0xe1ce, 0xf1ef,
    0x1231, 0x0210, 0x3273, 0x2252, 0x52b5, 0x4294, 0x72f7, 0x62d6, 0x9339, 0x8318, 0xb37b, 0xa35a, 0xd3bd, 0xc39c, 0xf3ff, 0xe3de,
    0x2462, 0x3443, 0x0420, 0x1401, 0x64e6, 0x74c7, 0x44a4, 0x5485, 0xa56a, 0xb54b, 0x8528, 0x9509, 0xe5ee, 0xf5cf, 0xc5ac, 0xd58d,
    0x3653, 0x2672, 0x1611, 0x0630, 0x76d7, 0x66f6, 0x5695, 0x46b4, 0xb75b, 0xa77a, 0x9719, 0x8738, 0xf7df, 0xe7fe, 0xd79d, 0xc7bc,
    0x48c4, 0x58e5, 0x6886, 0x78a7, 0x0840, 0x1861, 0x2802, 0x3823, 0xc9cc, 0xd9ed, 0xe98e, 0xf9af, 0x8948, 0x9969, 0xa90a, 0xb92b,
    0x5af5, 0x4ad4, 0x7ab7, 0x6a96, 0x1a71, 0x0a50, 0x3a33, 0x2a12, 0xdbfd, 0xcbdc, 0xfbbf, 0xeb9e, 0x9b79, 0x8b58, 0xbb3b, 0xab1a,
    0x6ca6, 0x7c87, 0x4ce4, 0x5cc5, 0x2c22, 0x3c03, 0x0c60, 0x1c41, 0xedae, 0xfd8f, 0xcdec, 0xddcd, 0xad2a, 0xbd0b, 0x8d68, 0x9d49,
    0x7e97, 0x6eb6, 0x5ed5, 0x4ef4, 0x3e13, 0x2e32, 0x1e51, 0x0e70, 0xff9f, 0xefbe, 0xdfdd, 0xcffc, 0xbf1b, 0xaf3a, 0x9f59, 0x8f78,
    0x9188, 0x81a9, 0xb1ca, 0xa1eb, 0xd10c, 0xc12d, 0xf14e, 0xe16f, 0x1080, 0x00a1, 0x30c2, 0x20e3, 0x5004, 0x4025, 0x7046, 0x6067,
    0x83b9, 0x9398, 0xa3fb, 0xb3da, 0xc33d, 0xd31c, 0xe37f, 0xf35e, 0x02b1, 0x1290, 0x22f3, 0x32d2, 0x4235, 0x5214, 0x6277, 0x7256,
    0xb5ea, 0xa5cb, 0x95a8, 0x8589, 0xf56e, 0xe54f, 0xd52c, 0xc50d, 0x34e2, 0x24c3, 0x14a0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405,
    0xa7db, 0xb7fa, 0x8799, 0x97b8, 0xe75f, 0xf77e, 0xc71d, 0xd73c, 0x26d3, 0x36f2, 0x0691, 0x16b0, 0x6657, 0x7676, 0x4615, 0x5634,
    0xd94c, 0xc96d, 0xf90e, 0xe92f, 0x99c8, 0x89e9, 0xb98a, 0xa9ab, 0x5844, 0x4865, 0x7806, 0x6827, 0x18c0, 0x08e1, 0x3882, 0x28a3,
    0xcb7d, 0xdb5c, 0xeb3f, 0xfb1e, 0x8bf9, 0x9bd8, 0xabbb, 0xbb9a, 0x4a75, 0x5a54, 0x6a37, 0x7a16, 0x0af1, 0x1ad0, 0x2ab3, 0x3a92,
    0xfd2e, 0xed0f, 0xdd6c, 0xcd4d, 0xbdaa, 0xad8b, 0x9de8, 0x8dc9, 0x7c26, 0x6c07, 0x5c64, 0x4c45, 0x3ca2, 0x2c83, 0x1ce0, 0x0cc1,
    0xef1f, 0xff3e, 0xcf5d, 0xdf7c, 0xaf9b, 0xbfba, 0x8fd9, 0x9ff8, 0x6e17, 0x7e36, 0x4e55, 0x5e74, 0x2e93, 0x3eb2, 0x0ed1, 0x1ef0};

#ifdef HW_CRC_SLICE8
/* Slice-by-8: SLICE[k][i] is the register after byte i and k zero bytes; built by hw_crc_init(). */
static uint16_t SLICE[8][256];

void hw_crc_init(void)
{
    unsigned i, k;
    for (i = 0; i < 256; i++) {
        SLICE[0][i] = CRC_TAB[i];
    }
    for (k = 1; k < 8; k++) {
        for (i = 0; i < 256; i++) {
            SLICE[k][i] = (uint16_t)((SLICE[k - 1][i] << 8) ^ CRC_TAB[SLICE[k - 1][i] >> 8]);
        }
    }
}

uint16_t hw_crc16(const uint8_t *p, size_t n)
{
    unsigned crc = 0;
    for (; n >= 8; n -= 8, p += 8) {
        crc = SLICE[7][(crc >> 8) ^ p[0]] ^ SLICE[6][(crc & 0xFF) ^ p[1]] ^ SLICE[5][p[2]] ^ SLICE[4][p[3]] ^
              SLICE[3][p[4]] ^ SLICE[2][p[5]] ^ SLICE[1][p[6]] ^ SLICE[0][p[7]];
    }
    while (n--) {
        crc = ((crc << 8) & 0xFFFF) ^ CRC_TAB[(crc >> 8) ^ *p++];
    }
    return (uint16_t)crc;
}
#else
void hw_crc_init(void) {}

uint16_t hw_crc16(const uint8_t *p, size_t n)
{
    uint16_t crc = 0;
    while (n--) {
        crc = (uint16_t)((crc << 8) ^ CRC_TAB[(crc >> 8) ^ *p++]);
    }
    return crc;
}
#endif

static inline uint16_t u16(const uint8_t *p) { return (uint16_t)(p[0] | p[1] << 8); }
static inline int16_t s16(const uint8_t *p) { return (int16_t)u16(p); }
static inline uint32_t u32(const uint8_t *p) { return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }
static inline int32_t s32(const uint8_t *p) { return (int32_t)u32(p); }
static inline void w16(uint8_t *p, uint32_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }
static inline void w32(uint8_t *p, uint32_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); p[2] = (uint8_t)(v >> 16); p[3] = (uint8_t)(v >> 24); }

#define XY_OK(v) ((v) <= 10000)

/* Parameter bytes of each defined order; -1 for an order V0.2 does not define. */
static int param_size(uint8_t order)
{
    switch (order) {
    case 0x00: case 0x01: case 0x03: case 0x10: case 0x11: case 0x12: case 0x13: case 0x14: case 0x16: case 0x1C:
        return 0;
    case 0x06: case 0x07: case 0x08: case 0x20: case 0x21: case 0x22: case 0x23: case 0x24: case 0x26:
    case 0x73: case 0x74: case 0x75: case 0x76: case 0x80: case 0x81:
        return 1;
    case 0x2A: case 0x2B:
        return 2;
    case 0x25:
        return 3;
    case 0x1A:
        return 5;
    case 0x31: case 0x32: case 0x33:
        return 6;
    case 0x17: case 0x30:
        return 10;
    case 0x15:
        return 12;
    default:
        return -1;
    }
}

/* Read (and check) the parameters of a defined host order at d. */
static int read_params(uint8_t order, const uint8_t *d, hw_params *q)
{
    switch (order) {
    case 0x06: q->osd_coordinate.coord = d[0]; return d[0] <= 1 ? HW_OK : HW_BAD_PARAMS;
    case 0x07: q->image_reverse.reverse = d[0]; return d[0] <= 1 ? HW_OK : HW_BAD_PARAMS;
    case 0x08: q->time_zone.zone = (int8_t)d[0]; return HW_OK;
    case 0x15:
        q->gaze_guide.lon = s32(d);
        q->gaze_guide.lat = s32(d + 4);
        q->gaze_guide.alt = s32(d + 8);
        return HW_OK; /* the document states no lon/lat range */
    case 0x17:
        if (d[0] != 1) return HW_BAD_PARAMS;
        q->track.action = d[1];
        q->track.x0 = u16(d + 2);
        q->track.y0 = u16(d + 4);
        q->track.x1 = u16(d + 6);
        q->track.y1 = u16(d + 8);
        return d[1] <= 1 && XY_OK(q->track.x0) && XY_OK(q->track.y0) && XY_OK(q->track.x1) && XY_OK(q->track.y1) ? HW_OK : HW_BAD_PARAMS;
    case 0x1A:
        if (d[0] != 1) return HW_BAD_PARAMS;
        q->click_to_aim.x = u16(d + 1);
        q->click_to_aim.y = u16(d + 3);
        return XY_OK(q->click_to_aim.x) && XY_OK(q->click_to_aim.y) ? HW_OK : HW_BAD_PARAMS;
    case 0x26: return d[0] == 1 ? HW_OK : HW_BAD_PARAMS; /* focus */
    case 0x20: case 0x21: case 0x22: case 0x23: case 0x24: q->zoom.cameras = d[0]; return HW_OK; /* camera mask */
    case 0x25:
        q->zoom_to.cameras = d[0];
        q->zoom_to.zoom = s16(d + 1);
        return q->zoom_to.zoom <= -10 || (q->zoom_to.zoom >= 1 && q->zoom_to.zoom <= 10000) ? HW_OK : HW_BAD_PARAMS;
    case 0x2A: q->palette.palette = d[1]; return d[0] == 2 && d[1] <= 10 ? HW_OK : HW_BAD_PARAMS;
    case 0x2B: q->night_vision.mode = d[1]; return d[0] == 1 && d[1] <= 2 ? HW_OK : HW_BAD_PARAMS;
    case 0x30:
        if (d[0] != 2) return HW_BAD_PARAMS;
        q->area_temp.action = d[1];
        q->area_temp.x0 = u16(d + 2);
        q->area_temp.y0 = u16(d + 4);
        q->area_temp.x1 = u16(d + 6);
        q->area_temp.y1 = u16(d + 8);
        return d[1] <= 1 && XY_OK(q->area_temp.x0) && XY_OK(q->area_temp.y0) && XY_OK(q->area_temp.x1) && XY_OK(q->area_temp.y1)
                   ? HW_OK : HW_BAD_PARAMS;
    case 0x31:
        if (d[0] != 2) return HW_BAD_PARAMS;
        q->temp_alert.action = d[1];
        q->temp_alert.high = s16(d + 2);
        q->temp_alert.low = s16(d + 4);
        return d[1] <= 1 ? HW_OK : HW_BAD_PARAMS;
    case 0x32:
        if (d[0] != 2) return HW_BAD_PARAMS;
        q->isotherm.mode = d[1];
        q->isotherm.high = s16(d + 2);
        q->isotherm.low = s16(d + 4);
        return d[1] <= 1 ? HW_OK : HW_BAD_PARAMS;
    case 0x33:
        if (d[0] != 2) return HW_BAD_PARAMS;
        q->spot_temp.action = d[1];
        q->spot_temp.x = u16(d + 2);
        q->spot_temp.y = u16(d + 4);
        return d[1] <= 1 && XY_OK(q->spot_temp.x) && XY_OK(q->spot_temp.y) ? HW_OK : HW_BAD_PARAMS;
    case 0x73: case 0x75: case 0x76: q->one.value = d[0]; return d[0] <= 1 ? HW_OK : HW_BAD_PARAMS; /* osd, detection, digital zoom */
    case 0x74: q->one.value = d[0]; return d[0] <= 4 ? HW_OK : HW_BAD_PARAMS;                       /* pip */
    case 0x80: q->one.value = d[0]; return HW_OK;                                                  /* lighting */
    case 0x81: q->one.value = d[0]; return d[0] == 0 || d[0] == 2 ? HW_OK : HW_BAD_PARAMS;         /* ranging */
    default: return HW_OK;                                                                         /* no parameters */
    }
}

int hw_decode(const uint8_t *p, size_t n, hw_packet *out)
{
    size_t len, i;
    uint64_t sub_words[4];
    int size;
    if (n >= 1 && p[0] != 0xA8 && p[0] != 0x8A) return HW_BAD_HEADER;
    if (n >= 2 && p[1] != (p[0] == 0xA8 ? 0xE5 : 0x5E)) return HW_BAD_HEADER;
    if (n < 4) return HW_TRUNCATED;
    len = u16(p + 2);
    if (len < 72 || len > 257) return HW_BAD_LENGTH;
    if (n < len) return HW_TRUNCATED;
    if (n > len) return HW_BAD_LENGTH;
    if (hw_crc16(p, len) != 0) return HW_BAD_CRC; /* one pass over the CRC field too: 0 when it is right */
    if (p[4] != 2) return HW_BAD_VERSION;

    out->host = p[0] == 0xA8;
    out->version = p[4];
    memcpy(sub_words, p + 37, sizeof sub_words); /* the 32 bytes of the sub frame, as four words */
    out->has_sub = (sub_words[0] | sub_words[1] | sub_words[2] | sub_words[3]) != 0;
    out->order = p[69];
    size = param_size(p[69]);
    if (out->host) {
        hw_host_main *m = &out->f.host.main;
        m->roll_control = s16(p + 5);
        m->pitch_control = s16(p + 7);
        m->yaw_control = s16(p + 9);
        m->ins_valid = p[11] & 1;
        m->reserved_b1 = (p[11] >> 1) & 1;
        m->control_valid = (p[11] >> 2) & 1;
        m->reserved_b3_7 = p[11] >> 3;
        m->carrier_roll = s16(p + 12);
        m->carrier_pitch = s16(p + 14);
        m->carrier_yaw = u16(p + 16);
        m->carrier_accel_north = s16(p + 18);
        m->carrier_accel_east = s16(p + 20);
        m->carrier_accel_up = s16(p + 22);
        m->carrier_vel_north = s16(p + 24);
        m->carrier_vel_east = s16(p + 26);
        m->carrier_vel_up = s16(p + 28);
        m->sub_request = p[30];
        for (i = 0; i < 6; i++) m->reserved_31_36[i] = p[31 + i];
        if (out->has_sub) {
            hw_host_sub *s = &out->f.host.sub;
            s->header = p[37];
            s->carrier_lon = s32(p + 38);
            s->carrier_lat = s32(p + 42);
            s->carrier_alt = s32(p + 46);
            s->satellites = p[50];
            s->gnss_time_ms = u32(p + 51);
            s->gnss_week = s16(p + 55);
            s->relative_height = s32(p + 57);
            for (i = 0; i < 8; i++) s->reserved_61_68[i] = p[61 + i];
        }
        if (size < 0) {
            out->params.raw.len = (uint8_t)(len - 72);
            for (i = 0; i < len - 72; i++) out->params.raw.data[i] = p[70 + i];
            return HW_OK;
        }
        if ((size_t)size != len - 72) return HW_BAD_PARAMS;
        return read_params(p[69], p + 70, &out->params);
    } else {
        hw_gcu_main *m = &out->f.gcu.main;
        hw_gcu_sub *s = &out->f.gcu.sub;
        uint16_t v = u16(p + 6);
        m->mode = p[5];
        m->tracking_success = v & 1;
        m->reserved_b1_6 = (v >> 1) & 0x3F;
        m->range_valid = (v >> 7) & 1;
        m->ranging_on = (v >> 8) & 1;
        m->night_vision_on = (v >> 9) & 1;
        m->lighting_on = (v >> 10) & 1;
        m->reserved_b11 = (v >> 11) & 1;
        m->upward_power_on = (v >> 12) & 1;
        m->reserved_b13_15 = (uint8_t)(v >> 13);
        m->miss_horizontal = s16(p + 8);
        m->miss_vertical = s16(p + 10);
        m->rel_angle_x = s16(p + 12);
        m->rel_angle_y = s16(p + 14);
        m->rel_angle_z = s16(p + 16);
        m->abs_roll = s16(p + 18);
        m->abs_pitch = s16(p + 20);
        m->abs_yaw = u16(p + 22);
        m->ang_vel_x = s16(p + 24);
        m->ang_vel_y = s16(p + 26);
        m->ang_vel_z = s16(p + 28);
        for (i = 0; i < 7; i++) m->reserved_30_36[i] = p[30 + i];
        if (out->has_sub) {
            s->header = p[37];
            s->hw_version = p[38];
            s->fw_version = p[39];
            s->pod_code = p[40];
            v = u16(p + 41);
            s->ec_reserved_b0_6 = v & 0x7F;
            s->pod_hw_error = (v >> 7) & 1;
            s->ec_reserved_b8_12 = (v >> 8) & 0x1F;
            s->mavlink_freq_anomaly = (v >> 13) & 1;
            s->gnss_unpositioned = (v >> 14) & 1;
            s->gcu_hw_error = (uint8_t)(v >> 15);
            s->target_distance = s32(p + 43);
            s->target_lon = s32(p + 47);
            s->target_lat = s32(p + 51);
            s->target_alt = s32(p + 55);
            s->zoom_cam1 = u16(p + 59);
            s->zoom_cam2 = u16(p + 61);
            v = p[63];
            s->low_temp_alert = v & 1;
            s->high_temp_alert = (v >> 1) & 1;
            s->ts_reserved_b2 = (v >> 2) & 1;
            s->spot_temp_on = (v >> 3) & 1;
            s->isotherm_on = (v >> 4) & 1;
            s->temp_alert_on = (v >> 5) & 1;
            s->area_temp_on = (v >> 6) & 1;
            s->temp_measure_available = (uint8_t)(v >> 7);
            v = u16(p + 64);
            s->pip_mode = v & 7;
            s->cs_reserved_b3 = (v >> 3) & 1;
            s->recording = (v >> 4) & 1;
            s->cs_reserved_b5_10 = (v >> 5) & 0x3F;
            s->image_reverse_off = (v >> 11) & 1;
            s->osd_target_coord = (v >> 12) & 1;
            s->osd_on = (v >> 13) & 1;
            s->digital_zoom_on = (v >> 14) & 1;
            s->detection_on = (uint8_t)(v >> 15);
            s->time_zone = (int8_t)p[66];
            s->reserved_67_68[0] = p[67];
            s->reserved_67_68[1] = p[68];
        }
        out->has_state = false;
        if (size < 0) {
            out->params.raw.len = (uint8_t)(len - 72);
            for (i = 0; i < len - 72; i++) out->params.raw.data[i] = p[70 + i];
            return HW_OK;
        }
        if (len == 72) return HW_OK;
        if (len != 73 || p[69] == 0x00) return HW_BAD_PARAMS; /* null has no execution state */
        out->has_state = true;
        out->state = p[70];
        return HW_OK;
    }
}

/* Write (and check) the parameters of a defined host order at d. */
static int write_params(uint8_t order, const hw_params *q, uint8_t *d)
{
    switch (order) {
    case 0x06: d[0] = q->osd_coordinate.coord; return q->osd_coordinate.coord <= 1 ? HW_OK : HW_INVALID;
    case 0x07: d[0] = q->image_reverse.reverse; return q->image_reverse.reverse <= 1 ? HW_OK : HW_INVALID;
    case 0x08: d[0] = (uint8_t)q->time_zone.zone; return HW_OK;
    case 0x15: /* the document states no lon/lat range */
        w32(d, (uint32_t)q->gaze_guide.lon);
        w32(d + 4, (uint32_t)q->gaze_guide.lat);
        w32(d + 8, (uint32_t)q->gaze_guide.alt);
        return HW_OK;
    case 0x17:
        if (q->track.action > 1 || !XY_OK(q->track.x0) || !XY_OK(q->track.y0) || !XY_OK(q->track.x1) || !XY_OK(q->track.y1))
            return HW_INVALID;
        d[0] = 1;
        d[1] = q->track.action;
        w16(d + 2, q->track.x0);
        w16(d + 4, q->track.y0);
        w16(d + 6, q->track.x1);
        w16(d + 8, q->track.y1);
        return HW_OK;
    case 0x1A:
        if (!XY_OK(q->click_to_aim.x) || !XY_OK(q->click_to_aim.y)) return HW_INVALID;
        d[0] = 1;
        w16(d + 1, q->click_to_aim.x);
        w16(d + 3, q->click_to_aim.y);
        return HW_OK;
    case 0x26: d[0] = 1; return HW_OK;
    case 0x20: case 0x21: case 0x22: case 0x23: case 0x24: d[0] = q->zoom.cameras; return HW_OK;
    case 0x25:
        if (!(q->zoom_to.zoom <= -10 || (q->zoom_to.zoom >= 1 && q->zoom_to.zoom <= 10000))) return HW_INVALID;
        d[0] = q->zoom_to.cameras;
        w16(d + 1, (uint16_t)q->zoom_to.zoom);
        return HW_OK;
    case 0x2A: d[0] = 2; d[1] = q->palette.palette; return q->palette.palette <= 10 ? HW_OK : HW_INVALID;
    case 0x2B: d[0] = 1; d[1] = q->night_vision.mode; return q->night_vision.mode <= 2 ? HW_OK : HW_INVALID;
    case 0x30:
        if (q->area_temp.action > 1 || !XY_OK(q->area_temp.x0) || !XY_OK(q->area_temp.y0) || !XY_OK(q->area_temp.x1)
            || !XY_OK(q->area_temp.y1))
            return HW_INVALID;
        d[0] = 2;
        d[1] = q->area_temp.action;
        w16(d + 2, q->area_temp.x0);
        w16(d + 4, q->area_temp.y0);
        w16(d + 6, q->area_temp.x1);
        w16(d + 8, q->area_temp.y1);
        return HW_OK;
    case 0x31:
        if (q->temp_alert.action > 1) return HW_INVALID;
        d[0] = 2;
        d[1] = q->temp_alert.action;
        w16(d + 2, (uint16_t)q->temp_alert.high);
        w16(d + 4, (uint16_t)q->temp_alert.low);
        return HW_OK;
    case 0x32:
        if (q->isotherm.mode > 1) return HW_INVALID;
        d[0] = 2;
        d[1] = q->isotherm.mode;
        w16(d + 2, (uint16_t)q->isotherm.high);
        w16(d + 4, (uint16_t)q->isotherm.low);
        return HW_OK;
    case 0x33:
        if (q->spot_temp.action > 1 || !XY_OK(q->spot_temp.x) || !XY_OK(q->spot_temp.y)) return HW_INVALID;
        d[0] = 2;
        d[1] = q->spot_temp.action;
        w16(d + 2, q->spot_temp.x);
        w16(d + 4, q->spot_temp.y);
        return HW_OK;
    case 0x73: case 0x75: case 0x76: d[0] = q->one.value; return q->one.value <= 1 ? HW_OK : HW_INVALID;
    case 0x74: d[0] = q->one.value; return q->one.value <= 4 ? HW_OK : HW_INVALID;
    case 0x80: d[0] = q->one.value; return HW_OK;
    case 0x81: d[0] = q->one.value; return q->one.value == 0 || q->one.value == 2 ? HW_OK : HW_INVALID;
    default: return HW_OK;
    }
}

int hw_encode(const hw_packet *pkt, uint8_t *p, size_t size)
{
    int n = param_size(pkt->order), rc;
    size_t len, i;
    uint16_t crc;
    if (pkt->version != 2) return HW_INVALID;
    if (pkt->host) {
        if (n < 0) n = pkt->params.raw.len;
    } else if (n < 0) {
        if (pkt->has_state) return HW_INVALID;
        n = pkt->params.raw.len;
    } else {
        if (pkt->has_state && pkt->order == 0x00) return HW_INVALID;
        n = pkt->has_state ? 1 : 0;
    }
    if (n > 185) return HW_INVALID;
    len = 72 + (size_t)n;
    if (size < len) return HW_TOO_SMALL;
    p[0] = pkt->host ? 0xA8 : 0x8A;
    p[1] = pkt->host ? 0xE5 : 0x5E;
    w16(p + 2, (uint32_t)len);
    p[4] = pkt->version;
    p[69] = pkt->order;
    if (pkt->host) {
        const hw_host_main *m = &pkt->f.host.main;
        if (param_size(pkt->order) < 0) {
            for (i = 0; i < (size_t)n; i++) p[70 + i] = pkt->params.raw.data[i];
        } else if ((rc = write_params(pkt->order, &pkt->params, p + 70)) != HW_OK) {
            return rc;
        }
        if (m->ins_valid > 1 || m->reserved_b1 > 1 || m->control_valid > 1 || m->reserved_b3_7 > 31) return HW_INVALID;
        w16(p + 5, (uint16_t)m->roll_control);
        w16(p + 7, (uint16_t)m->pitch_control);
        w16(p + 9, (uint16_t)m->yaw_control);
        p[11] = (uint8_t)(m->ins_valid | m->reserved_b1 << 1 | m->control_valid << 2 | m->reserved_b3_7 << 3);
        w16(p + 12, (uint16_t)m->carrier_roll);
        w16(p + 14, (uint16_t)m->carrier_pitch);
        w16(p + 16, m->carrier_yaw);
        w16(p + 18, (uint16_t)m->carrier_accel_north);
        w16(p + 20, (uint16_t)m->carrier_accel_east);
        w16(p + 22, (uint16_t)m->carrier_accel_up);
        w16(p + 24, (uint16_t)m->carrier_vel_north);
        w16(p + 26, (uint16_t)m->carrier_vel_east);
        w16(p + 28, (uint16_t)m->carrier_vel_up);
        p[30] = m->sub_request;
        for (i = 0; i < 6; i++) p[31 + i] = m->reserved_31_36[i];
        if (pkt->has_sub) {
            const hw_host_sub *s = &pkt->f.host.sub;
            p[37] = s->header;
            w32(p + 38, (uint32_t)s->carrier_lon);
            w32(p + 42, (uint32_t)s->carrier_lat);
            w32(p + 46, (uint32_t)s->carrier_alt);
            p[50] = s->satellites;
            w32(p + 51, s->gnss_time_ms);
            w16(p + 55, (uint16_t)s->gnss_week);
            w32(p + 57, (uint32_t)s->relative_height);
            for (i = 0; i < 8; i++) p[61 + i] = s->reserved_61_68[i];
        } else {
            for (i = 37; i < 69; i++) p[i] = 0;
        }
    } else {
        const hw_gcu_main *m = &pkt->f.gcu.main;
        if (pkt->has_state) {
            p[70] = pkt->state;
        } else {
            for (i = 0; i < (size_t)n; i++) p[70 + i] = pkt->params.raw.data[i];
        }
        if (m->tracking_success > 1 || m->reserved_b1_6 > 63 || m->range_valid > 1 || m->ranging_on > 1 || m->night_vision_on > 1
            || m->lighting_on > 1 || m->reserved_b11 > 1 || m->upward_power_on > 1 || m->reserved_b13_15 > 7)
            return HW_INVALID;
        p[5] = m->mode;
        w16(p + 6, (uint32_t)(m->tracking_success | m->reserved_b1_6 << 1 | m->range_valid << 7 | m->ranging_on << 8
                              | m->night_vision_on << 9 | m->lighting_on << 10 | m->reserved_b11 << 11 | m->upward_power_on << 12
                              | m->reserved_b13_15 << 13));
        w16(p + 8, (uint16_t)m->miss_horizontal);
        w16(p + 10, (uint16_t)m->miss_vertical);
        w16(p + 12, (uint16_t)m->rel_angle_x);
        w16(p + 14, (uint16_t)m->rel_angle_y);
        w16(p + 16, (uint16_t)m->rel_angle_z);
        w16(p + 18, (uint16_t)m->abs_roll);
        w16(p + 20, (uint16_t)m->abs_pitch);
        w16(p + 22, m->abs_yaw);
        w16(p + 24, (uint16_t)m->ang_vel_x);
        w16(p + 26, (uint16_t)m->ang_vel_y);
        w16(p + 28, (uint16_t)m->ang_vel_z);
        for (i = 0; i < 7; i++) p[30 + i] = m->reserved_30_36[i];
        if (pkt->has_sub) {
            const hw_gcu_sub *s = &pkt->f.gcu.sub;
            if (s->ec_reserved_b0_6 > 127 || s->pod_hw_error > 1 || s->ec_reserved_b8_12 > 31 || s->mavlink_freq_anomaly > 1
                || s->gnss_unpositioned > 1 || s->gcu_hw_error > 1 || s->low_temp_alert > 1 || s->high_temp_alert > 1
                || s->ts_reserved_b2 > 1 || s->spot_temp_on > 1 || s->isotherm_on > 1 || s->temp_alert_on > 1 || s->area_temp_on > 1
                || s->temp_measure_available > 1 || s->pip_mode > 7 || s->cs_reserved_b3 > 1 || s->recording > 1
                || s->cs_reserved_b5_10 > 63 || s->image_reverse_off > 1 || s->osd_target_coord > 1 || s->osd_on > 1
                || s->digital_zoom_on > 1 || s->detection_on > 1)
                return HW_INVALID;
            p[37] = s->header;
            p[38] = s->hw_version;
            p[39] = s->fw_version;
            p[40] = s->pod_code;
            w16(p + 41, (uint32_t)(s->ec_reserved_b0_6 | s->pod_hw_error << 7 | s->ec_reserved_b8_12 << 8 | s->mavlink_freq_anomaly << 13
                                   | s->gnss_unpositioned << 14 | s->gcu_hw_error << 15));
            w32(p + 43, (uint32_t)s->target_distance);
            w32(p + 47, (uint32_t)s->target_lon);
            w32(p + 51, (uint32_t)s->target_lat);
            w32(p + 55, (uint32_t)s->target_alt);
            w16(p + 59, s->zoom_cam1);
            w16(p + 61, s->zoom_cam2);
            p[63] = (uint8_t)(s->low_temp_alert | s->high_temp_alert << 1 | s->ts_reserved_b2 << 2 | s->spot_temp_on << 3
                              | s->isotherm_on << 4 | s->temp_alert_on << 5 | s->area_temp_on << 6 | s->temp_measure_available << 7);
            w16(p + 64, (uint32_t)(s->pip_mode | s->cs_reserved_b3 << 3 | s->recording << 4 | s->cs_reserved_b5_10 << 5
                                   | s->image_reverse_off << 11 | s->osd_target_coord << 12 | s->osd_on << 13 | s->digital_zoom_on << 14
                                   | s->detection_on << 15));
            p[66] = (uint8_t)s->time_zone;
            p[67] = s->reserved_67_68[0];
            p[68] = s->reserved_67_68[1];
        } else {
            for (i = 37; i < 69; i++) p[i] = 0;
        }
    }
    crc = hw_crc16(p, len - 2);
    p[len - 2] = (uint8_t)(crc >> 8);
    p[len - 1] = (uint8_t)crc;
    return (int)len;
}
