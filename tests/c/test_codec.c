/*
 * Unit tests of the generated C codec, run by `make c-test` under AddressSanitizer and
 * UndefinedBehaviorSanitizer (gcc) and once more as built by clang.
 *
 * usage: test_codec GOLDEN_HEX_FILE   (one golden packet per line, lowercase hex)
 *
 * Every buffer handed to the codec is malloc'd at exactly the size it claims, so that
 * a read or write one byte past it is caught by the sanitizer.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gcu.h"

static int failures;
static long checks;

#define CHECK(cond, ...)                                                                                                          \
    do {                                                                                                                          \
        checks++;                                                                                                                 \
        if (!(cond)) {                                                                                                            \
            failures++;                                                                                                           \
            if (failures <= 20) {                                                                                                 \
                printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);                                                           \
                printf(__VA_ARGS__);                                                                                              \
                printf("\n");                                                                                                     \
            }                                                                                                                     \
        }                                                                                                                         \
    } while (0)

static uint8_t *copy(const uint8_t *data, size_t n)
{
    uint8_t *out = malloc(n ? n : 1);
    if (out == NULL) {
        exit(2);
    }
    if (n) {
        memcpy(out, data, n);
    }
    return out;
}

static void fix_crc(uint8_t *data, size_t n)
{
    uint16_t crc = gcu_crc16(data, n - 2);
    data[n - 2] = (uint8_t)(crc >> 8);
    data[n - 1] = (uint8_t)(crc & 0xFFu);
}

/* decode(data) and, when it is accepted, encode(decoded) == data */
static int decode_roundtrip(const uint8_t *data, size_t n)
{
    gcu_packet pkt;
    uint8_t *exact = copy(data, n);
    int rc = gcu_decode(exact, n, &pkt);
    free(exact);
    if (rc == GCU_OK) {
        uint8_t *out = malloc(n);
        int m;
        if (out == NULL) {
            exit(2);
        }
        m = gcu_encode(&pkt, out, n);
        CHECK(m == (int)n && memcmp(out, data, n) == 0, "re-encode of an accepted packet differs (%d bytes)", m);
        free(out);
    }
    return rc;
}

static void test_crc(void)
{
    static const uint8_t check[] = "123456789";
    CHECK(gcu_crc16(check, 9) == GCU_CRC16_CHECK, "check value");
    CHECK(gcu_crc16_update(gcu_crc16_update(GCU_CRC16_INIT, check, 4), check + 4, 5) == GCU_CRC16_CHECK, "in two parts");
    CHECK(gcu_crc16(NULL, 0) == GCU_CRC16_INIT, "empty");
}

static void test_golden(const uint8_t *g, size_t n)
{
    gcu_packet pkt;
    size_t k, i;
    int b, rc;
    uint8_t *buf;

    CHECK(decode_roundtrip(g, n) == GCU_OK, "golden packet decodes");
    /* every prefix is truncated; nothing past the prefix is read */
    for (k = 0; k < n; k++) {
        uint8_t *prefix = copy(g, k);
        rc = gcu_decode(prefix, k, &pkt);
        CHECK(rc == GCU_ERR_TRUNCATED, "prefix %zu of %zu: %s", k, n, gcu_error_kind(rc));
        free(prefix);
    }
    /* a trailing byte */
    buf = malloc(n + 1);
    memcpy(buf, g, n);
    buf[n] = 0;
    CHECK(gcu_decode(buf, n + 1, &pkt) == GCU_ERR_BAD_LENGTH, "trailing byte");
    free(buf);
    /* the length field claims more than there is, up to the largest it may */
    for (k = GCU_MIN_LENGTH; k <= GCU_MAX_LENGTH; k++) {
        uint8_t *lie = copy(g, n);
        lie[2] = (uint8_t)(k & 0xFFu);
        lie[3] = (uint8_t)(k >> 8);
        rc = gcu_decode(lie, n, &pkt);
        CHECK(k == n ? rc == GCU_ERR_BAD_CRC || rc == GCU_OK : k > n ? rc == GCU_ERR_TRUNCATED : rc == GCU_ERR_BAD_LENGTH,
              "length field %zu for %zu bytes: %s", k, n, gcu_error_kind(rc));
        free(lie);
    }
    /* encode into every buffer size: too small until it fits, never a byte past it */
    CHECK(gcu_decode(g, n, &pkt) == GCU_OK, "decode");
    for (k = 0; k <= n; k++) {
        uint8_t *out = malloc(k ? k : 1);
        rc = gcu_encode(&pkt, out, k);
        CHECK(k < n ? rc == GCU_ERR_BUFFER_TOO_SMALL : rc == (int)n && memcmp(out, g, n) == 0, "encode into %zu bytes: %d", k, rc);
        free(out);
    }
    /* single-byte changes, with and without the CRC fixed: never a crash, and lossless when accepted */
    buf = malloc(n);
    for (i = 0; i < n; i++) {
        for (b = 0; b < 256; b++) {
            if (b == g[i]) {
                continue;
            }
            memcpy(buf, g, n);
            buf[i] = (uint8_t)b;
            rc = decode_roundtrip(buf, n);
            CHECK(i < 2 || i >= n - 2 || rc != GCU_OK, "byte %zu = 0x%02x accepted with a stale CRC", i, (unsigned)b);
            if (i < n - 2 && (i < 2 || i >= GCU_ORDER_OFFSET || i == GCU_VERSION_OFFSET || (b & 0x0F) == 0)) {
                fix_crc(buf, n);
                (void)decode_roundtrip(buf, n);
            }
        }
    }
    free(buf);
}

static void test_encode_rejects(const uint8_t *host, size_t host_n, const uint8_t *gcu, size_t gcu_n)
{
    gcu_packet pkt, base_host, base_gcu;
    uint8_t out[GCU_MAX_LENGTH];
    CHECK(gcu_decode(host, host_n, &base_host) == GCU_OK && base_host.direction == GCU_DIRECTION_HOST, "host base");
    CHECK(gcu_decode(gcu, gcu_n, &base_gcu) == GCU_OK && base_gcu.direction == GCU_DIRECTION_GCU, "gcu base");

    pkt = base_host;
    pkt.u.host.main.status.reserved_b3_7 = 32; /* 5 bits */
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "bitfield member wider than its bits");
    pkt = base_host;
    pkt.u.host.main.status.ins_valid = 2;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "one-bit member 2");
    pkt = base_host;
    pkt.u.host.version = 3;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "version 3");
    pkt.u.host.version = 1;
    CHECK(gcu_encode_host(&pkt.u.host, out, sizeof out) == GCU_ERR_INVALID_VALUE, "gcu_encode_host writes V0.2 only");
    pkt = base_host;
    pkt.u.host.command.order = GCU_ORDER_ZOOM_TO;
    pkt.u.host.command.params.zoom_to.cameras = 1;
    pkt.u.host.command.params.zoom_to.zoom = 0;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "zoom 0 is in neither range");
    pkt.u.host.command.params.zoom_to.zoom = -10;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_MIN_LENGTH + 3, "zoom -10");
    pkt.u.host.command.params.zoom_to.zoom = -32768;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_MIN_LENGTH + 3, "zoom -32768");
    pkt.u.host.command.params.zoom_to.zoom = 10001;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "zoom 10001");
    pkt.u.host.command.order = GCU_ORDER_RANGING;
    pkt.u.host.command.params.ranging.mode = 1;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "ranging 1 is no enum value");
    pkt.u.host.command.order = GCU_ORDER_TRACK;
    pkt.u.host.command.params.track.action = 1;
    pkt.u.host.command.params.track.x0 = 10001;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "track x0 10001");
    pkt.u.host.command.order = 0x99;
    pkt.u.host.command.params.raw.len = GCU_MAX_PAYLOAD + 1;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "raw payload too long");
    pkt.u.host.command.params.raw.len = GCU_MAX_PAYLOAD;
    memset(pkt.u.host.command.params.raw.data, 0xAB, GCU_MAX_PAYLOAD);
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_MAX_LENGTH, "longest raw payload");
    CHECK(decode_roundtrip(out, GCU_MAX_LENGTH) == GCU_OK, "longest packet decodes");

    pkt = base_gcu;
    pkt.u.gcu.feedback.order = GCU_ORDER_NULL;
    pkt.u.gcu.feedback.has_state = true;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "null has no execution state");
    pkt.u.gcu.feedback.order = 0x99;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "an undefined order has no state");
    pkt.u.gcu.feedback.has_state = false;
    pkt.u.gcu.feedback.raw.len = 3;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_MIN_LENGTH + 3, "undefined order, raw bytes");
    pkt.u.gcu.feedback.order = GCU_ORDER_SHUTTER;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "raw bytes for a defined order");
    pkt = base_gcu;
    pkt.u.gcu.has_sub = true;
    pkt.u.gcu.sub.camera_status.pip_mode = 8; /* 3 bits */
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "pip_mode 8");
    pkt = base_gcu;
    pkt.direction = (gcu_direction)7;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "no such direction");

    CHECK(gcu_encode(NULL, out, sizeof out) == GCU_ERR_INVALID_VALUE, "NULL packet");
    CHECK(gcu_encode(&base_host, NULL, 100) == GCU_ERR_INVALID_VALUE, "NULL buffer");
    CHECK(gcu_decode(NULL, 0, &pkt) == GCU_ERR_TRUNCATED, "no bytes");
    CHECK(gcu_decode(NULL, 5, &pkt) == GCU_ERR_INVALID_VALUE, "NULL data");
    CHECK(gcu_decode(host, host_n, NULL) == GCU_ERR_INVALID_VALUE, "NULL out");
    CHECK(gcu_decode_host(gcu, gcu_n, &pkt.u.host) == GCU_ERR_BAD_HEADER, "a GCU packet is not a host packet");
    CHECK(gcu_decode_gcu(gcu, gcu_n, &pkt.u.gcu) == GCU_OK, "decode_gcu");
}

static void test_gps_time(void)
{
    static const int32_t extremes[] = {INT32_MIN, -1, 0, 1, 12, 13, 23, 24, 59, 60, 1969, 1970, 2099, 2100, INT32_MAX};
    const size_t ne = sizeof extremes / sizeof extremes[0];
    int32_t ep[6] = {2024, 2, 29, 12, 34, 56};
    int64_t t = -1;
    int16_t week = -1;
    uint32_t msec = 0;
    size_t f, i;
    int64_t s;

    CHECK(gcu_epoch2time(ep, &t) == GCU_OK && t == 1709210096, "leap day 2024: %lld", (long long)t);
    for (f = 0; f < 6; f++) {
        for (i = 0; i < ne; i++) {
            int32_t e[6] = {2024, 2, 29, 12, 34, 56};
            e[f] = extremes[i];
            (void)gcu_epoch2time(e, &t); /* defined for every input (UBSan watches) */
        }
    }
    ep[2] = 30;
    t = 42;
    CHECK(gcu_epoch2time(ep, &t) == GCU_ERR_INVALID_VALUE && t == 42, "February 30 leaves the output alone");
    CHECK(gcu_gpst2time(32767, 604799, &t) == GCU_OK && t == 20134051199LL, "largest");
    CHECK(gcu_gpst2time(INT32_MAX, INT32_MAX, &t) == GCU_ERR_INVALID_VALUE, "huge");
    CHECK(gcu_gpst2time(INT32_MIN, 0, &t) == GCU_ERR_INVALID_VALUE, "negative week");
    CHECK(gcu_gpst2time(0, -1, &t) == GCU_ERR_INVALID_VALUE, "negative second");
    CHECK(gcu_time2gps(INT64_MIN, &week, &msec) == GCU_ERR_INVALID_VALUE, "INT64_MIN");
    CHECK(gcu_time2gps(INT64_MAX, &week, &msec) == GCU_ERR_INVALID_VALUE, "INT64_MAX");
    CHECK(gcu_time2gps(GCU_GPS_EPOCH - 1, &week, &msec) == GCU_ERR_INVALID_VALUE, "before the GPS epoch");
    CHECK(gcu_time2gps(20134051200LL, &week, &msec) == GCU_ERR_INVALID_VALUE, "week 32768");
    for (s = GCU_GPS_EPOCH; s < 20134051200LL; s += 604800LL * 97 + 12345) {
        int64_t back = 0;
        CHECK(gcu_time2gps(s, &week, &msec) == GCU_OK && gcu_gpst2time(week, (int32_t)(msec / 1000u), &back) == GCU_OK && back == s,
              "round trip of %lld", (long long)s);
    }
    CHECK(gcu_time2gps(20134051199LL, &week, &msec) == GCU_OK && week == 32767 && msec == 604799000u, "last second");
}

static void test_helpers(void)
{
    int code;
    CHECK(strcmp(gcu_model_name(GCU_POD_CODE_D_90AI), "D-90AI") == 0, "model name");
    CHECK(gcu_model_name(1) == NULL, "unknown pod code");
    CHECK(strcmp(gcu_command_name(GCU_ORDER_ZOOM_TO), "zoom_to") == 0, "command name");
    CHECK(gcu_command_name(0x99) == NULL, "undefined order");
    CHECK(strcmp(gcu_state_name(GCU_ORDER_CALIBRATION, 2), "operating") == 0, "state name");
    CHECK(strcmp(gcu_state_name(GCU_ORDER_ZOOM_IN, 3), "failed_cameras") == 0, "failed cameras");
    CHECK(gcu_state_name(GCU_ORDER_NEUTRAL, 3) == NULL, "unnamed state");
    CHECK(gcu_failed_cameras(GCU_ORDER_ZOOM_IN, 3) == (GCU_CAMERA_1 | GCU_CAMERA_2), "failed camera mask");
    CHECK(gcu_failed_cameras(GCU_ORDER_ZOOM_IN, 0) == 0, "success is no failure");
    CHECK(gcu_supports(GCU_POD_CODE_D_90PRO_TA, GCU_ORDER_AREA_TEMP), "thermometry on a (TA) pod");
    CHECK(!gcu_supports(GCU_POD_CODE_D_90AI, GCU_ORDER_AREA_TEMP), "no thermometry on a D-90AI");
    CHECK(gcu_supports(99, GCU_ORDER_NULL), "unlisted command: every model");
    CHECK(!gcu_supports(99, GCU_ORDER_TRACK), "listed command: only the models marked");
    CHECK(!gcu_supports(GCU_POD_CODE_D_90AI, 0x99), "undefined order: no model");
    for (code = 1; code >= -9; code--) {
        CHECK(gcu_error_kind(code) != NULL && gcu_strerror(code) != NULL, "status %d has a name", code);
    }
    CHECK(strcmp(gcu_error_kind(GCU_ERR_BAD_CRC), "bad_crc") == 0, "kind");
}

/* The stream parser: every golden packet, between garbage and false headers, fed in chunks of
 * every size from 1 to 300, each from its own exact-size buffer (freed right after the call,
 * so ASan catches a pointer kept into the caller's data). tests/c/test_c_stream_matches_python.py
 * compares every counter with the Python parser. */
static void test_stream(uint8_t golden[][GCU_MAX_LENGTH], const size_t *sizes, size_t count)
{
    static uint8_t data[128 * (GCU_MAX_LENGTH + 16)];
    size_t n = 0, i, chunk, total = 0, pos;
    gcu_stream s;
    const uint8_t *p = NULL, *pkt = NULL;
    size_t len = 5;
    for (i = 0; i < count; i++) {
        static const uint8_t noise[] = {0xA8, 0x00, 0x8A, 0x5E, 0x48, 0x00, 0xA8, 0xE5, 0xFF, 0x01};
        memcpy(data + n, noise, i % sizeof noise);
        n += i % sizeof noise;
        memcpy(data + n, golden[i], sizes[i]);
        n += sizes[i];
        total += sizes[i];
    }
    gcu_stream_init(&s);
    CHECK(gcu_stream_next(NULL, &p, &len, &pkt) == 0 && gcu_stream_next(&s, NULL, &len, &pkt) == 0, "NULL arguments");
    CHECK(gcu_stream_next(&s, &p, &len, &pkt) == 0 && len == 0 && gcu_stream_pending(&s) == 0, "NULL data takes nothing");
    CHECK(gcu_stream_finish(NULL, &pkt) == 0 && gcu_stream_finish(&s, NULL) == 0 && gcu_stream_pending(NULL) == 0, "finish NULL");
    for (chunk = 1; chunk <= 300; chunk += chunk < 80 ? 1 : 37) {
        size_t packets = 0, bytes = 0;
        gcu_stream_init(&s);
        for (pos = 0; pos < n; pos += chunk) {
            size_t take = n - pos < chunk ? n - pos : chunk;
            uint8_t *buf = copy(data + pos, take);
            p = buf;
            while ((len = gcu_stream_next(&s, &p, &take, &pkt)) != 0) {
                CHECK(gcu_check_frame(pkt, len) == GCU_OK, "chunk %zu: a packet out is well framed", chunk);
                packets++;
                bytes += len;
            }
            CHECK(take == 0 && gcu_stream_pending(&s) < GCU_MAX_LENGTH, "chunk %zu: every byte taken", chunk);
            free(buf);
        }
        while ((len = gcu_stream_finish(&s, &pkt)) != 0) {
            packets++;
            bytes += len;
        }
        CHECK(packets == count && bytes == total && s.packets == count, "chunk %zu: %zu of %zu packets", chunk, packets, count);
        CHECK(s.skipped_bytes == n - total && gcu_stream_pending(&s) == 0, "chunk %zu: bytes conserved", chunk);
    }
    /* a parser goes on after finish(); a lone first header byte waits, then is incomplete */
    p = golden[0];
    len = sizes[0];
    CHECK(gcu_stream_next(&s, &p, &len, &pkt) == sizes[0] && pkt == golden[0], "a whole packet is returned in place");
    p = data;
    len = 1;
    data[0] = GCU_HOST_HEADER_0;
    CHECK(gcu_stream_next(&s, &p, &len, &pkt) == 0 && gcu_stream_pending(&s) == 1, "a first header byte waits");
    i = s.incomplete;
    CHECK(gcu_stream_finish(&s, &pkt) == 0 && s.incomplete == i + 1 && gcu_stream_pending(&s) == 0, "and is incomplete at the end");
}

#ifdef GCU_NO_V0_1
/* Built without protocol V0.1: its packets are an unsupported version. */
static void test_v01(uint8_t golden[][GCU_MAX_LENGTH], const size_t *sizes, size_t count)
{
    size_t i;
    gcu_packet pkt;
    uint8_t out[GCU_MAX_LENGTH];
    for (i = 0; i < count; i++) {
        uint8_t data[GCU_MAX_LENGTH];
        memcpy(data, golden[i], sizes[i]);
        data[GCU_VERSION_OFFSET] = 1;
        fix_crc(data, sizes[i]);
        CHECK(gcu_decode(data, sizes[i], &pkt) == GCU_ERR_UNSUPPORTED_VERSION, "GCU_NO_V0_1: version 1 is unsupported");
    }
    CHECK(gcu_decode(golden[0], sizes[0], &pkt) == GCU_OK, "V0.2 still decodes");
    pkt.u.host.version = 1;
    CHECK(gcu_encode(&pkt, out, sizeof out) == GCU_ERR_INVALID_VALUE, "GCU_NO_V0_1: nor written");
}
#else
/* Protocol V0.1 (version byte 1): the V0.2 golden packets with version byte 1 (CRC fixed)
 * decode with the V0.1 layout, or are bad_params where V0.1 lacks the order or range. */
static void test_v01(uint8_t golden[][GCU_MAX_LENGTH], const size_t *sizes, size_t count)
{
    size_t i, ok = 0;
    gcu_packet pkt;
    gcu_gcu_packet v2;
    gcu_v0_1_gcu_packet v1;
    uint8_t out[GCU_MAX_LENGTH];
    for (i = 0; i < count; i++) {
        uint8_t data[GCU_MAX_LENGTH];
        int rc;
        memcpy(data, golden[i], sizes[i]);
        data[GCU_VERSION_OFFSET] = GCU_V0_1_VERSION;
        fix_crc(data, sizes[i]);
        rc = gcu_decode(data, sizes[i], &pkt);
        CHECK(rc == GCU_OK || rc == GCU_ERR_BAD_PARAMS, "V0.1 packet %zu: %s", i, gcu_error_kind(rc));
        if (rc == GCU_OK) {
            ok++;
            CHECK(pkt.u.host.version == GCU_V0_1_VERSION, "the version byte tags the union");
            test_golden(data, sizes[i]); /* prefixes, length lies, every byte changed: as for V0.2 */
            if (data[0] == GCU_GCU_HEADER_0) {
                CHECK(gcu_decode_gcu(data, sizes[i], &v2) == GCU_ERR_UNSUPPORTED_VERSION, "gcu_decode_gcu reads V0.2 only");
                CHECK(gcu_v0_1_decode_gcu(data, sizes[i], &v1) == GCU_OK, "gcu_v0_1_decode_gcu");
                CHECK(v1.main.camera_status.tracking_success == pkt.u.v0_1_gcu.main.camera_status.tracking_success, "V0.1 names");
                CHECK(gcu_v0_1_decode_gcu(golden[i], sizes[i], &v1) == GCU_ERR_UNSUPPORTED_VERSION, "and V0.1 reads V0.1 only");
                CHECK(gcu_v0_1_encode_gcu(&v1, out, sizeof out) == (int)sizes[i] && memcmp(out, data, sizes[i]) == 0, "V0.1 encode");
            }
        }
    }
    CHECK(ok >= 40, "V0.1 packets decoded: %zu", ok);
    CHECK(strcmp(gcu_v0_1_command_name(GCU_V0_1_ORDER_FPV), "fpv") == 0 && GCU_V0_1_ORDER_FPV == 0x10, "V0.1 fpv is order 0x10");
    CHECK(strcmp(gcu_command_name(0x10), "angle_control") == 0 && GCU_ORDER_FPV == 0x1C, "V0.2 renamed it");
    CHECK(gcu_v0_1_command_name(GCU_ORDER_AREA_TEMP) == NULL, "V0.1 has no area temperature");
    CHECK(gcu_v0_1_supports(GCU_POD_CODE_D_90AI, GCU_V0_1_ORDER_TRACK) && !gcu_v0_1_supports(GCU_POD_CODE_D_90AI, 0x99),
          "V0.1: every model supports every order defined");
    CHECK(strcmp(gcu_v0_1_model_name(GCU_V0_1_POD_CODE_D_90AI), "D-90AI") == 0, "V0.1 model names");
    gcu_v0_1_gcu_packet_init(&v1);
    CHECK(v1.version == GCU_V0_1_VERSION && gcu_v0_1_encode_gcu(&v1, out, sizeof out) == GCU_MIN_LENGTH, "V0.1 init");
    v1.version = GCU_VERSION;
    CHECK(gcu_v0_1_encode_gcu(&v1, out, sizeof out) == GCU_ERR_INVALID_VALUE, "gcu_v0_1_encode_gcu writes V0.1 only");
}
#endif

static int hex_value(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

int main(int argc, char **argv)
{
    static uint8_t golden[128][GCU_MAX_LENGTH];
    size_t sizes[128];
    size_t count = 0, i, host = 128, gcu = 128;
    char line[1024];
    FILE *f;
    if (argc != 2 || (f = fopen(argv[1], "r")) == NULL) {
        fprintf(stderr, "usage: %s GOLDEN_HEX_FILE\n", argv[0]);
        return 2;
    }
    while (count < 128 && fgets(line, sizeof line, f) != NULL) {
        size_t n = 0, j;
        for (j = 0; hex_value(line[j]) >= 0 && hex_value(line[j + 1]) >= 0 && n < GCU_MAX_LENGTH; j += 2) {
            golden[count][n++] = (uint8_t)(hex_value(line[j]) << 4 | hex_value(line[j + 1]));
        }
        if (n > 0) {
            sizes[count++] = n;
        }
    }
    fclose(f);
    CHECK(count >= 60, "golden packets read: %zu", count);

    test_crc();
    for (i = 0; i < count; i++) {
        test_golden(golden[i], sizes[i]);
        if (golden[i][0] == GCU_HOST_HEADER_0 && host == 128) {
            host = i;
        }
        if (golden[i][0] == GCU_GCU_HEADER_0 && gcu == 128) {
            gcu = i;
        }
    }
    if (host < 128 && gcu < 128) {
        test_encode_rejects(golden[host], sizes[host], golden[gcu], sizes[gcu]);
    }
    test_stream(golden, sizes, count);
    test_v01(golden, sizes, count);
    test_gps_time();
    test_helpers();
    printf("test_codec: %zu golden packets, %ld checks, %d failures\n", count, checks, failures);
    return failures == 0 ? 0 : 1;
}
