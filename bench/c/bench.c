/*
 * The C benchmark (issue 7): the generated codec (generated/c) against the hand-written
 * baseline (bench/c/handwritten.c), both built with -O2, in one process, interleaved.
 *
 *   bench_c GOLDEN_HEX                        verify, time, print ONE JSON line on stdout
 *   bench_c GOLDEN_HEX --instructions N M [C] ... with N, M instructions per decode (callgrind),
 *                                             and C per bare CRC pass over the same bytes
 *   bench_c GOLDEN_HEX --callgrind ours|hw|crc  only run decodes (or bare CRC passes) in
 *                                             callgrind_decode_{ours,hw,crc}()
 *   bench_c GOLDEN_HEX --callgrind encode-ours|encode-hw  only encodes, in callgrind_encode_*()
 *
 * Before timing anything it verifies the baseline: every golden packet of
 * conformance/vectors/packets.yaml decodes in both codecs to the same values, field
 * by field, and re-encodes to its own bytes in both; every single-byte change of every
 * golden packet (with and without the CRC fixed) gets the same answer from both.
 * (The generated codec itself is checked against the documented values by the
 * conformance suite.) A difference is reported on stderr and the exit status is 1.
 *
 * Timing: clock_gettime(CLOCK_MONOTONIC) around batches of every golden packet (about
 * 0.2 ms each), the two codecs alternating batch by batch (their order swapped every
 * repeat): the ns figures are the medians over the repeats, each ratio the median of
 * the ratios of the two batches of one repeat. A full decode is timed likewise against
 * a bare CRC pass (gcu_crc16, the loop both decoders run) over the same bytes. The stream parser runs over a clean stream (the golden
 * packets back to back) and a ~50%-garbage one (random bytes as long as each packet
 * before it), fed in 4 KiB reads; CRC throughput over 1 MiB.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gcu.h"
#include "handwritten.h"

#define MAX_PACKETS 128
#define REPEATS 201

/* Both codecs use the same CRC: the byte table, or slice-by-8 in the build with
 * -DGCU_CRC_SLICE8 -DHW_CRC_SLICE8 (results named c-slice8-...). */
#if defined(GCU_CRC_SLICE8) != defined(HW_CRC_SLICE8)
#error "build both codecs with the same CRC (GCU_CRC_SLICE8 and HW_CRC_SLICE8 together)"
#endif
#ifdef GCU_CRC_SLICE8
#define PREFIX "c-slice8"
#define BASELINE "hand-written shifts, slice-by-8 CRC"
#else
#define PREFIX "c"
#define BASELINE "hand-written shifts, byte-table CRC"
#endif

static uint8_t golden[MAX_PACKETS][GCU_MAX_LENGTH];
static size_t sizes[MAX_PACKETS];
static size_t count;
static volatile unsigned sink;
static int differences;

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, size_t n)
{
    qsort(v, n, sizeof v[0], cmp_double);
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

static int hex_value(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

static void load(const char *path)
{
    char line[1024];
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        perror(path);
        exit(2);
    }
    while (count < MAX_PACKETS && fgets(line, sizeof line, f) != NULL) {
        size_t n = 0, j;
        for (j = 0; hex_value(line[j]) >= 0 && hex_value(line[j + 1]) >= 0 && n < GCU_MAX_LENGTH; j += 2) {
            golden[count][n++] = (uint8_t)(hex_value(line[j]) << 4 | hex_value(line[j + 1]));
        }
        if (n > 0) {
            sizes[count++] = n;
        }
    }
    fclose(f);
    if (count < 60) {
        fprintf(stderr, "bench_c: %zu golden packets in %s\n", count, path);
        exit(2);
    }
}

/* ---- Verification: the baseline decodes what the generated codec decodes ---------------- */

static const uint8_t *cur_data;
static size_t cur_len;

#define SAME(a, b)                                                                                                                 \
    do {                                                                                                                           \
        if ((long long)(a) != (long long)(b)) {                                                                                    \
            differences++;                                                                                                         \
            if (differences <= 10) {                                                                                               \
                size_t k_;                                                                                                         \
                fprintf(stderr, "bench_c: %s = %lld but %s = %lld, packet ", #a, (long long)(a), #b, (long long)(b));            \
                for (k_ = 0; k_ < cur_len; k_++) fprintf(stderr, "%02x", cur_data[k_]);                                           \
                fprintf(stderr, "\n");                                                                                             \
            }                                                                                                                      \
        }                                                                                                                          \
    } while (0)
#define SAME_BYTES(a, b, n)                                                                                                        \
    do {                                                                                                                           \
        size_t i_;                                                                                                                 \
        for (i_ = 0; i_ < (n); i_++) SAME((a)[i_], (b)[i_]);                                                                       \
    } while (0)

static void same_host(const gcu_host_packet *o, const hw_packet *h)
{
    const gcu_host_main *m = &o->main;
    const hw_host_main *n = &h->f.host.main;
    SAME(h->host, 1);
    SAME(o->version, h->version);
    SAME(m->roll_control, n->roll_control);
    SAME(m->pitch_control, n->pitch_control);
    SAME(m->yaw_control, n->yaw_control);
    SAME(m->status.ins_valid, n->ins_valid);
    SAME(m->status.reserved_b1, n->reserved_b1);
    SAME(m->status.control_valid, n->control_valid);
    SAME(m->status.reserved_b3_7, n->reserved_b3_7);
    SAME(m->carrier_roll, n->carrier_roll);
    SAME(m->carrier_pitch, n->carrier_pitch);
    SAME(m->carrier_yaw, n->carrier_yaw);
    SAME(m->carrier_accel_north, n->carrier_accel_north);
    SAME(m->carrier_accel_east, n->carrier_accel_east);
    SAME(m->carrier_accel_up, n->carrier_accel_up);
    SAME(m->carrier_vel_north, n->carrier_vel_north);
    SAME(m->carrier_vel_east, n->carrier_vel_east);
    SAME(m->carrier_vel_up, n->carrier_vel_up);
    SAME(m->sub_request, n->sub_request);
    SAME_BYTES(m->reserved_31_36, n->reserved_31_36, 6);
    SAME(o->has_sub, h->has_sub);
    if (o->has_sub && h->has_sub) {
        const gcu_host_sub *s = &o->sub;
        const hw_host_sub *t = &h->f.host.sub;
        SAME(s->header, t->header);
        SAME(s->carrier_lon, t->carrier_lon);
        SAME(s->carrier_lat, t->carrier_lat);
        SAME(s->carrier_alt, t->carrier_alt);
        SAME(s->satellites, t->satellites);
        SAME(s->gnss_time_ms, t->gnss_time_ms);
        SAME(s->gnss_week, t->gnss_week);
        SAME(s->relative_height, t->relative_height);
        SAME_BYTES(s->reserved_61_68, t->reserved_61_68, 8);
    }
    SAME(o->command.order, h->order);
    switch (o->command.order) {
    case GCU_ORDER_OSD_COORDINATE: SAME(o->command.params.osd_coordinate.coord, h->params.osd_coordinate.coord); break;
    case GCU_ORDER_IMAGE_REVERSE: SAME(o->command.params.image_reverse.reverse, h->params.image_reverse.reverse); break;
    case GCU_ORDER_TIME_ZONE: SAME(o->command.params.time_zone.zone, h->params.time_zone.zone); break;
    case GCU_ORDER_GAZE_GUIDE:
        SAME(o->command.params.gaze_guide.lon, h->params.gaze_guide.lon);
        SAME(o->command.params.gaze_guide.lat, h->params.gaze_guide.lat);
        SAME(o->command.params.gaze_guide.alt, h->params.gaze_guide.alt);
        break;
    case GCU_ORDER_TRACK:
        SAME(o->command.params.track.action, h->params.track.action);
        SAME(o->command.params.track.x0, h->params.track.x0);
        SAME(o->command.params.track.y0, h->params.track.y0);
        SAME(o->command.params.track.x1, h->params.track.x1);
        SAME(o->command.params.track.y1, h->params.track.y1);
        break;
    case GCU_ORDER_CLICK_TO_AIM:
        SAME(o->command.params.click_to_aim.x, h->params.click_to_aim.x);
        SAME(o->command.params.click_to_aim.y, h->params.click_to_aim.y);
        break;
    case GCU_ORDER_SHUTTER: SAME(o->command.params.shutter.cameras, h->params.zoom.cameras); break;
    case GCU_ORDER_RECORD: SAME(o->command.params.record.cameras, h->params.zoom.cameras); break;
    case GCU_ORDER_ZOOM_IN: SAME(o->command.params.zoom_in.cameras, h->params.zoom.cameras); break;
    case GCU_ORDER_ZOOM_OUT: SAME(o->command.params.zoom_out.cameras, h->params.zoom.cameras); break;
    case GCU_ORDER_ZOOM_STOP: SAME(o->command.params.zoom_stop.cameras, h->params.zoom.cameras); break;
    case GCU_ORDER_ZOOM_TO:
        SAME(o->command.params.zoom_to.cameras, h->params.zoom_to.cameras);
        SAME(o->command.params.zoom_to.zoom, h->params.zoom_to.zoom);
        break;
    case GCU_ORDER_PALETTE: SAME(o->command.params.palette.palette, h->params.palette.palette); break;
    case GCU_ORDER_NIGHT_VISION: SAME(o->command.params.night_vision.mode, h->params.night_vision.mode); break;
    case GCU_ORDER_AREA_TEMP:
        SAME(o->command.params.area_temp.action, h->params.area_temp.action);
        SAME(o->command.params.area_temp.x0, h->params.area_temp.x0);
        SAME(o->command.params.area_temp.y0, h->params.area_temp.y0);
        SAME(o->command.params.area_temp.x1, h->params.area_temp.x1);
        SAME(o->command.params.area_temp.y1, h->params.area_temp.y1);
        break;
    case GCU_ORDER_TEMP_ALERT:
        SAME(o->command.params.temp_alert.action, h->params.temp_alert.action);
        SAME(o->command.params.temp_alert.high, h->params.temp_alert.high);
        SAME(o->command.params.temp_alert.low, h->params.temp_alert.low);
        break;
    case GCU_ORDER_ISOTHERM:
        SAME(o->command.params.isotherm.mode, h->params.isotherm.mode);
        SAME(o->command.params.isotherm.high, h->params.isotherm.high);
        SAME(o->command.params.isotherm.low, h->params.isotherm.low);
        break;
    case GCU_ORDER_SPOT_TEMP:
        SAME(o->command.params.spot_temp.action, h->params.spot_temp.action);
        SAME(o->command.params.spot_temp.x, h->params.spot_temp.x);
        SAME(o->command.params.spot_temp.y, h->params.spot_temp.y);
        break;
    case GCU_ORDER_OSD: SAME(o->command.params.osd.display, h->params.one.value); break;
    case GCU_ORDER_PIP: SAME(o->command.params.pip.mode, h->params.one.value); break;
    case GCU_ORDER_DETECTION: SAME(o->command.params.detection.enable, h->params.one.value); break;
    case GCU_ORDER_DIGITAL_ZOOM: SAME(o->command.params.digital_zoom.enable, h->params.one.value); break;
    case GCU_ORDER_LIGHTING: SAME(o->command.params.lighting.intensity, h->params.one.value); break;
    case GCU_ORDER_RANGING: SAME(o->command.params.ranging.mode, h->params.one.value); break;
    default:
        if (gcu_command_name(o->command.order) == NULL) {
            SAME(o->command.params.raw.len, h->params.raw.len);
            SAME_BYTES(o->command.params.raw.data, h->params.raw.data, o->command.params.raw.len);
        }
        break;
    }
}

static void same_gcu(const gcu_gcu_packet *o, const hw_packet *h)
{
    const gcu_gcu_main *m = &o->main;
    const hw_gcu_main *n = &h->f.gcu.main;
    SAME(h->host, 0);
    SAME(o->version, h->version);
    SAME(m->mode, n->mode);
    SAME(m->pod_status.tracking_success, n->tracking_success);
    SAME(m->pod_status.reserved_b1_6, n->reserved_b1_6);
    SAME(m->pod_status.range_valid, n->range_valid);
    SAME(m->pod_status.ranging_on, n->ranging_on);
    SAME(m->pod_status.night_vision_on, n->night_vision_on);
    SAME(m->pod_status.lighting_on, n->lighting_on);
    SAME(m->pod_status.reserved_b11, n->reserved_b11);
    SAME(m->pod_status.upward_power_on, n->upward_power_on);
    SAME(m->pod_status.reserved_b13_15, n->reserved_b13_15);
    SAME(m->miss_horizontal, n->miss_horizontal);
    SAME(m->miss_vertical, n->miss_vertical);
    SAME(m->rel_angle_x, n->rel_angle_x);
    SAME(m->rel_angle_y, n->rel_angle_y);
    SAME(m->rel_angle_z, n->rel_angle_z);
    SAME(m->abs_roll, n->abs_roll);
    SAME(m->abs_pitch, n->abs_pitch);
    SAME(m->abs_yaw, n->abs_yaw);
    SAME(m->ang_vel_x, n->ang_vel_x);
    SAME(m->ang_vel_y, n->ang_vel_y);
    SAME(m->ang_vel_z, n->ang_vel_z);
    SAME_BYTES(m->reserved_30_36, n->reserved_30_36, 7);
    SAME(o->has_sub, h->has_sub);
    if (o->has_sub && h->has_sub) {
        const gcu_gcu_sub *s = &o->sub;
        const hw_gcu_sub *t = &h->f.gcu.sub;
        SAME(s->header, t->header);
        SAME(s->hw_version, t->hw_version);
        SAME(s->fw_version, t->fw_version);
        SAME(s->pod_code, t->pod_code);
        SAME(s->error_code.reserved_b0_6, t->ec_reserved_b0_6);
        SAME(s->error_code.pod_hw_error, t->pod_hw_error);
        SAME(s->error_code.reserved_b8_12, t->ec_reserved_b8_12);
        SAME(s->error_code.mavlink_freq_anomaly, t->mavlink_freq_anomaly);
        SAME(s->error_code.gnss_unpositioned, t->gnss_unpositioned);
        SAME(s->error_code.gcu_hw_error, t->gcu_hw_error);
        SAME(s->target_distance, t->target_distance);
        SAME(s->target_lon, t->target_lon);
        SAME(s->target_lat, t->target_lat);
        SAME(s->target_alt, t->target_alt);
        SAME(s->zoom_cam1, t->zoom_cam1);
        SAME(s->zoom_cam2, t->zoom_cam2);
        SAME(s->thermal_status.low_temp_alert, t->low_temp_alert);
        SAME(s->thermal_status.high_temp_alert, t->high_temp_alert);
        SAME(s->thermal_status.reserved_b2, t->ts_reserved_b2);
        SAME(s->thermal_status.spot_temp_on, t->spot_temp_on);
        SAME(s->thermal_status.isotherm_on, t->isotherm_on);
        SAME(s->thermal_status.temp_alert_on, t->temp_alert_on);
        SAME(s->thermal_status.area_temp_on, t->area_temp_on);
        SAME(s->thermal_status.temp_measure_available, t->temp_measure_available);
        SAME(s->camera_status.pip_mode, t->pip_mode);
        SAME(s->camera_status.reserved_b3, t->cs_reserved_b3);
        SAME(s->camera_status.recording, t->recording);
        SAME(s->camera_status.reserved_b5_10, t->cs_reserved_b5_10);
        SAME(s->camera_status.image_reverse_off, t->image_reverse_off);
        SAME(s->camera_status.osd_target_coord, t->osd_target_coord);
        SAME(s->camera_status.osd_on, t->osd_on);
        SAME(s->camera_status.digital_zoom_on, t->digital_zoom_on);
        SAME(s->camera_status.detection_on, t->detection_on);
        SAME(s->time_zone, t->time_zone);
        SAME_BYTES(s->reserved_67_68, t->reserved_67_68, 2);
    }
    SAME(o->feedback.order, h->order);
    if (gcu_command_name(o->feedback.order) == NULL) {
        SAME(o->feedback.raw.len, h->params.raw.len);
        SAME_BYTES(o->feedback.raw.data, h->params.raw.data, o->feedback.raw.len);
    } else {
        SAME(o->feedback.has_state, h->has_state);
        if (o->feedback.has_state && h->has_state) {
            SAME(o->feedback.state, h->state);
        }
    }
}

/* Both codecs on data[0..n-1]: the same status; when accepted, the same fields and both re-encode to data. */
static bool v0_2_only; /* --mutants: the baseline reads V0.2 only, so ours is held to V0.2 too */

static void agree(const uint8_t *data, size_t n)
{
    gcu_packet o;
    hw_packet h;
    uint8_t out[GCU_MAX_LENGTH];
    int ro = gcu_decode(data, n, &o), rh = hw_decode(data, n, &h);
    if (v0_2_only && gcu_check_frame(data, n) == GCU_OK && data[GCU_VERSION_OFFSET] != GCU_VERSION) {
        ro = GCU_ERR_UNSUPPORTED_VERSION; /* as gcu_decode_host / gcu_decode_gcu answer it */
    }
    cur_data = data;
    cur_len = n;
    SAME(ro, rh);
    if (ro != GCU_OK || rh != HW_OK) {
        return;
    }
    if (o.direction == GCU_DIRECTION_HOST) {
        same_host(&o.u.host, &h);
    } else {
        same_gcu(&o.u.gcu, &h);
    }
    SAME(gcu_encode(&o, out, sizeof out), (int)n);
    SAME(memcmp(out, data, n), 0);
    SAME(hw_encode(&h, out, sizeof out), (int)n);
    SAME(memcmp(out, data, n), 0);
}

static size_t verify(void)
{
    size_t i, k, checks = 0;
    for (i = 0; i < count; i++) {
        uint8_t data[GCU_MAX_LENGTH];
        hw_packet h;
        SAME(hw_decode(golden[i], sizes[i], &h), HW_OK);
        agree(golden[i], sizes[i]);
        checks++;
        for (k = 0; k < sizes[i]; k++) {
            unsigned v;
            for (v = 1; v < 256; v += 37) {
                uint16_t crc;
                memcpy(data, golden[i], sizes[i]);
                data[k] = (uint8_t)(data[k] ^ v);
                agree(data, sizes[i]);
                crc = gcu_crc16(data, sizes[i] - 2);
                data[sizes[i] - 2] = (uint8_t)(crc >> 8);
                data[sizes[i] - 1] = (uint8_t)crc;
                agree(data, sizes[i]);
                checks += 2;
            }
        }
        for (k = 0; k < sizes[i]; k += 7) {
            agree(golden[i], k); /* truncated */
            checks++;
        }
    }
    return checks;
}

/* ---- Timing -------------------------------------------------------------------------------- */

static gcu_packet ours_out;
static hw_packet hw_out;

static double time_decode_ours(size_t iters)
{
    double t0 = now_ns();
    size_t it, i;
    unsigned acc = 0;
    for (it = 0; it < iters; it++) {
        for (i = 0; i < count; i++) {
            acc += (unsigned)gcu_decode(golden[i], sizes[i], &ours_out);
        }
    }
    sink += acc;
    return (now_ns() - t0) / (double)(iters * count);
}

static double time_decode_hw(size_t iters)
{
    double t0 = now_ns();
    size_t it, i;
    unsigned acc = 0;
    for (it = 0; it < iters; it++) {
        for (i = 0; i < count; i++) {
            acc += (unsigned)hw_decode(golden[i], sizes[i], &hw_out);
        }
    }
    sink += acc;
    return (now_ns() - t0) / (double)(iters * count);
}

/* A bare CRC pass over every golden packet's bytes (the CRC field included): what a
 * decode cannot go below. */
static double time_crc_golden(size_t iters)
{
    double t0 = now_ns();
    size_t it, i;
    unsigned acc = 0;
    for (it = 0; it < iters; it++) {
        for (i = 0; i < count; i++) {
            acc += gcu_crc16(golden[i], sizes[i]);
        }
    }
    sink += acc;
    return (now_ns() - t0) / (double)(iters * count);
}

static gcu_packet ours_pkts[MAX_PACKETS];
static hw_packet hw_pkts[MAX_PACKETS];

static double time_encode_ours(size_t iters)
{
    uint8_t buf[GCU_MAX_LENGTH];
    double t0 = now_ns();
    size_t it, i;
    unsigned acc = 0;
    for (it = 0; it < iters; it++) {
        for (i = 0; i < count; i++) {
            acc += (unsigned)gcu_encode(&ours_pkts[i], buf, sizeof buf) + buf[70];
        }
    }
    sink += acc;
    return (now_ns() - t0) / (double)(iters * count);
}

static double time_encode_hw(size_t iters)
{
    uint8_t buf[GCU_MAX_LENGTH];
    double t0 = now_ns();
    size_t it, i;
    unsigned acc = 0;
    for (it = 0; it < iters; it++) {
        for (i = 0; i < count; i++) {
            acc += (unsigned)hw_encode(&hw_pkts[i], buf, sizeof buf) + buf[70];
        }
    }
    sink += acc;
    return (now_ns() - t0) / (double)(iters * count);
}

/* Median ns per call of `a` and of `b`, timed in alternation (their order swapped every repeat),
 * and *a_over_b: the median over the repeats of a's time over b's in the same repeat. Two
 * batches a few milliseconds apart see the same machine, so the ratio of each pair holds
 * still where the times themselves move with the load; a batch that was preempted makes one
 * outlying pair, which the median leaves out. */
static void interleaved(double (*a)(size_t), double (*b)(size_t), size_t iters, double *ma, double *mb, double *a_over_b)
{
    double va[REPEATS], vb[REPEATS], ratio[REPEATS];
    int r;
    a(iters / 4); /* warm up */
    b(iters / 4);
    for (r = 0; r < REPEATS; r++) {
        if (r % 2) {
            va[r] = a(iters);
            vb[r] = b(iters);
        } else {
            vb[r] = b(iters);
            va[r] = a(iters);
        }
        ratio[r] = va[r] / vb[r];
    }
    *ma = median(va, REPEATS);
    *mb = median(vb, REPEATS);
    *a_over_b = median(ratio, REPEATS);
}

static uint64_t rng_state = 0x9E3779B97F4A7C15u;

static uint8_t rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (uint8_t)(rng_state >> 24);
}

/* MB/s of the stream parser over data[0..n-1] in 4 KiB reads (median of 9); *packets: how many it found. */
static double stream_mbps(const uint8_t *data, size_t n, size_t *packets)
{
    double v[9];
    int r;
    for (r = 0; r < 9; r++) {
        gcu_stream s;
        size_t pos = 0, found = 0;
        const uint8_t *pkt;
        double t0;
        gcu_stream_init(&s);
        t0 = now_ns();
        while (pos < n) {
            const uint8_t *p = data + pos;
            size_t left = n - pos < 4096 ? n - pos : 4096;
            pos += left;
            while (gcu_stream_next(&s, &p, &left, &pkt) != 0) {
                found++;
            }
        }
        while (gcu_stream_finish(&s, &pkt) != 0) {
            found++;
        }
        v[r] = (double)n / ((now_ns() - t0) / 1e9) / 1e6;
        *packets = found;
    }
    return median(v, 9);
}

static double crc_mbps(void)
{
    static uint8_t buf[1 << 20];
    double v[9];
    size_t i;
    int r;
    for (i = 0; i < sizeof buf; i++) {
        buf[i] = rnd();
    }
    for (r = 0; r < 9; r++) {
        double t0 = now_ns();
        sink += gcu_crc16(buf, sizeof buf);
        v[r] = (double)sizeof buf / ((now_ns() - t0) / 1e9) / 1e6;
    }
    return median(v, 9);
}

/* ---- Mutants: `bench_c GOLDEN_HEX --mutants FILE` ----------------------------------------- */

/* Both codecs over every packet of FILE (hex, one a line): the same status, and when
 * accepted the same fields and byte-identical re-encodes. Prints "MUTANTS ACCEPTED
 * DIFFERENCES" on stdout; exit status 1 on any difference. */
static int mutants(const char *path)
{
    static char line[2048];
    size_t total = 0, accepted = 0;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        perror(path);
        return 2;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        uint8_t data[2 * GCU_MAX_LENGTH];
        gcu_packet o;
        size_t n = 0, j;
        for (j = 0; hex_value(line[j]) >= 0 && hex_value(line[j + 1]) >= 0 && n < sizeof data; j += 2) {
            data[n++] = (uint8_t)(hex_value(line[j]) << 4 | hex_value(line[j + 1]));
        }
        if (j == 0) {
            continue;
        }
        agree(data, n);
        total++;
        accepted += gcu_decode(data, n, &o) == GCU_OK && data[GCU_VERSION_OFFSET] == GCU_VERSION;
    }
    fclose(f);
    printf("%zu %zu %d\n", total, accepted, differences);
    return differences > 0;
}

/* ---- Callgrind: decodes only, in functions to toggle collection on -------------------------- */

#define CALLGRIND_PASSES 50

void callgrind_decode_ours(void);
void callgrind_decode_hw(void);
void callgrind_decode_crc(void);

void callgrind_decode_ours(void)
{
    size_t it, i;
    for (it = 0; it < CALLGRIND_PASSES; it++) {
        for (i = 0; i < count; i++) {
            sink += (unsigned)gcu_decode(golden[i], sizes[i], &ours_out);
        }
    }
}

void callgrind_decode_hw(void)
{
    size_t it, i;
    for (it = 0; it < CALLGRIND_PASSES; it++) {
        for (i = 0; i < count; i++) {
            sink += (unsigned)hw_decode(golden[i], sizes[i], &hw_out);
        }
    }
}

void callgrind_encode_ours(void);
void callgrind_encode_hw(void);

void callgrind_encode_ours(void)
{
    uint8_t buf[GCU_MAX_LENGTH];
    size_t it, i;
    for (it = 0; it < CALLGRIND_PASSES; it++) {
        for (i = 0; i < count; i++) {
            sink += (unsigned)gcu_encode(&ours_pkts[i], buf, sizeof buf) + buf[70];
        }
    }
}

void callgrind_encode_hw(void)
{
    uint8_t buf[GCU_MAX_LENGTH];
    size_t it, i;
    for (it = 0; it < CALLGRIND_PASSES; it++) {
        for (i = 0; i < count; i++) {
            sink += (unsigned)hw_encode(&hw_pkts[i], buf, sizeof buf) + buf[70];
        }
    }
}

/* The floor of a decode: the bare CRC pass of time_crc_golden over the same bytes. */
void callgrind_decode_crc(void)
{
    size_t it, i;
    for (it = 0; it < CALLGRIND_PASSES; it++) {
        for (i = 0; i < count; i++) {
            sink += gcu_crc16(golden[i], sizes[i]);
        }
    }
}

int main(int argc, char **argv)
{
    double dec_ours, dec_hw, enc_ours, enc_hw, clean, dirty, crc, dec_ours2, crc_golden, dec_hw2, crc_golden2;
    double dec_ratio, enc_ratio, ours_over_crc, hw_over_crc;
    double ins_ours = -1, ins_hw = -1, ins_crc = -1;
    size_t checks, i, n_clean = 0, n_dirty = 0, total = 0, found_clean, found_dirty, iters;
    uint8_t *clean_buf, *dirty_buf;
    const size_t stream_size = 8u << 20;

    if (argc < 2) {
        fprintf(stderr, "usage: %s GOLDEN_HEX [--instructions OURS HW [CRC] | --callgrind ours|hw|crc]\n", argv[0]);
        return 2;
    }
    hw_crc_init();
    load(argv[1]);
    if (argc == 4 && strcmp(argv[2], "--mutants") == 0) {
        v0_2_only = true;
        return mutants(argv[3]);
    }
    if (argc == 4 && strcmp(argv[2], "--callgrind") == 0) {
        for (i = 0; i < count; i++) {
            if (gcu_decode(golden[i], sizes[i], &ours_pkts[i]) != GCU_OK || hw_decode(golden[i], sizes[i], &hw_pkts[i]) != HW_OK) {
                return 1;
            }
        }
        if (strcmp(argv[3], "ours") == 0) {
            callgrind_decode_ours();
        } else if (strcmp(argv[3], "crc") == 0) {
            callgrind_decode_crc();
        } else if (strcmp(argv[3], "encode-ours") == 0) {
            callgrind_encode_ours();
        } else if (strcmp(argv[3], "encode-hw") == 0) {
            callgrind_encode_hw();
        } else {
            callgrind_decode_hw();
        }
        printf("%zu\n", (size_t)CALLGRIND_PASSES * count); /* decodes run */
        return 0;
    }
    if ((argc == 5 || argc == 6) && strcmp(argv[2], "--instructions") == 0) {
        ins_ours = atof(argv[3]);
        ins_hw = atof(argv[4]);
        ins_crc = argc == 6 ? atof(argv[5]) : -1;
    }

    checks = verify();
    if (differences > 0) {
        fprintf(stderr, "bench_c: the hand-written codec differs from the generated one (%d differences): not timing\n", differences);
        return 1;
    }
    fprintf(stderr, "bench_c: baseline verified: %zu golden packets, %zu comparisons, 0 differences\n", count, checks);
    for (i = 0; i < count; i++) {
        if (gcu_decode(golden[i], sizes[i], &ours_pkts[i]) != GCU_OK || hw_decode(golden[i], sizes[i], &hw_pkts[i]) != HW_OK) {
            return 1;
        }
    }

    /* about 0.2 ms a batch: most batches then run without being preempted */
    iters = (size_t)(2e5 / (time_decode_ours(20) * (double)count)) + 1;
    interleaved(time_decode_ours, time_decode_hw, iters, &dec_ours, &dec_hw, &dec_ratio);
    iters = (size_t)(2e5 / (time_encode_ours(20) * (double)count)) + 1;
    interleaved(time_encode_ours, time_encode_hw, iters, &enc_ours, &enc_hw, &enc_ratio);
    /* a full decode against a bare CRC pass over the same bytes, interleaved likewise, for
     * both codecs */
    iters = (size_t)(2e5 / (time_decode_ours(20) * (double)count)) + 1;
    interleaved(time_decode_ours, time_crc_golden, iters, &dec_ours2, &crc_golden, &ours_over_crc);
    interleaved(time_decode_hw, time_crc_golden, iters, &dec_hw2, &crc_golden2, &hw_over_crc);

    clean_buf = malloc(stream_size + 2 * GCU_MAX_LENGTH);
    dirty_buf = malloc(stream_size + 2 * GCU_MAX_LENGTH);
    if (clean_buf == NULL || dirty_buf == NULL) {
        return 2;
    }
    for (i = 0; n_clean < stream_size; i++) {
        memcpy(clean_buf + n_clean, golden[i % count], sizes[i % count]);
        n_clean += sizes[i % count];
        total++;
    }
    for (i = 0; n_dirty < stream_size; i++) {
        size_t k;
        for (k = 0; k < sizes[i % count]; k++) {
            dirty_buf[n_dirty++] = rnd();
        }
        memcpy(dirty_buf + n_dirty, golden[i % count], sizes[i % count]);
        n_dirty += sizes[i % count];
    }
    clean = stream_mbps(clean_buf, n_clean, &found_clean);
    dirty = stream_mbps(dirty_buf, n_dirty, &found_dirty);
    if (found_clean != total || found_dirty < i) {
        fprintf(stderr, "bench_c: the stream parser found %zu of %zu clean and %zu of %zu noisy packets\n", found_clean, total, found_dirty, i);
        return 1;
    }
    crc = crc_mbps();
    free(clean_buf);
    free(dirty_buf);

    printf("{\"ratios\":["
           "{\"name\":\"" PREFIX "-decode/handwritten\",\"ours_ns\":%.1f,\"baseline\":\"" BASELINE "\",\"baseline_ns\":%.1f,\"speedup\":%.3f},"
           "{\"name\":\"" PREFIX "-encode/handwritten\",\"ours_ns\":%.1f,\"baseline\":\"" BASELINE "\",\"baseline_ns\":%.1f,\"speedup\":%.3f}],"
           "\"absolute\":{\"" PREFIX "-stream-clean-MBps\":%.1f,\"" PREFIX "-stream-garbage50-MBps\":%.1f,\"" PREFIX "-crc-MBps\":%.1f,"
           "\"" PREFIX "-decode-over-bare-crc\":%.3f,\"" PREFIX "-decode-handwritten-over-bare-crc\":%.3f,\"" PREFIX "-bare-crc-ns\":%.1f",
           dec_ours, dec_hw, 1.0 / dec_ratio, enc_ours, enc_hw, 1.0 / enc_ratio, clean, dirty, crc, ours_over_crc, hw_over_crc,
           crc_golden);
    if (ins_ours >= 0 && ins_hw >= 0) {
        printf(",\"" PREFIX "-decode-instructions\":%.1f,\"" PREFIX "-decode-handwritten-instructions\":%.1f", ins_ours, ins_hw);
    }
    if (ins_crc >= 0) {
        printf(",\"" PREFIX "-bare-crc-instructions\":%.1f", ins_crc);
    }
    printf("}}\n");
    return 0;
}
