/*
 * Conformance driver for the generated C codec (see conformance/README.md).
 *
 * Reads one JSON request per line on stdin, writes one JSON answer per line on
 * stdout. Every answer equals the Python driver's (messages aside): the PACKET
 * dictionary is read and written by walking the generated reflection tables of
 * generated/c/gcu_reflect.h, with the checks of xfgcu.from_dict in the same
 * order, so that the first problem found has the same error kind. Nothing here
 * names a frame field, a bit or a command parameter.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gcu.h"
#include "gcu_reflect.h"
#include "json.h"

#define INT32_LO (-(int64_t)2147483647 - 1)
#define INT32_HI ((int64_t)2147483647)
#define UINT32_HI ((int64_t)4294967295u)

/* ---- Errors ------------------------------------------------------------- */

typedef struct {
    const char *kind; /* NULL: no error */
    char message[240];
} error;

static bool fail(error *e, const char *kind, const char *fmt, ...)
{
    va_list ap;
    e->kind = kind;
    va_start(ap, fmt);
    vsnprintf(e->message, sizeof e->message, fmt, ap);
    va_end(ap);
    return false;
}

#define INVALID "invalid_value"
#define MISSING "missing_field"
#define UNKNOWN "unknown_field"
#define BAD_REQUEST "bad_request"

/* ---- Values in the codec's structs --------------------------------------- */

static int64_t load(gcu_type type, const unsigned char *at)
{
    switch (type) {
    case GCU_TYPE_U8: {
        uint8_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    case GCU_TYPE_S8: {
        int8_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    case GCU_TYPE_U16: {
        uint16_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    case GCU_TYPE_S16: {
        int16_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    case GCU_TYPE_U32: {
        uint32_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    case GCU_TYPE_S32: {
        int32_t v;
        memcpy(&v, at, sizeof v);
        return v;
    }
    default:
        return 0;
    }
}

/* Store v, already checked to fit `type`. */
static void store(gcu_type type, unsigned char *at, int64_t v)
{
    switch (type) {
    case GCU_TYPE_U8: {
        uint8_t x = (uint8_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    case GCU_TYPE_S8: {
        int8_t x = (int8_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    case GCU_TYPE_U16: {
        uint16_t x = (uint16_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    case GCU_TYPE_S16: {
        int16_t x = (int16_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    case GCU_TYPE_U32: {
        uint32_t x = (uint32_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    case GCU_TYPE_S32: {
        int32_t x = (int32_t)v;
        memcpy(at, &x, sizeof x);
        break;
    }
    default:
        break;
    }
}

/* ---- Reading requests (the checks of xfgcu.dicts, in its order) ----------- */

static bool take(const json_value *obj, const char *key, const char *where, const json_value **out, error *e)
{
    *out = json_get(obj, key);
    return *out != NULL || fail(e, MISSING, "%s.%s: missing", where, key);
}

/* An integer in [lo, hi] (bools and floats are not integers, as in Python). */
static bool integer(const json_value *v, const char *path, int64_t lo, int64_t hi, int64_t *out, error *e)
{
    if (v->type != JSON_INT) {
        return fail(e, INVALID, "%s: expected an integer", path);
    }
    if (v->big || v->integer < lo || v->integer > hi) {
        return fail(e, INVALID, "%s: outside [%lld, %lld]", path, (long long)lo, (long long)hi);
    }
    *out = v->integer;
    return true;
}

static bool is_hex_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

static int nibble(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

/* bytes.fromhex: pairs of hex digits, ASCII whitespace allowed between pairs. *out is malloc'd. */
static bool hex_bytes(const json_value *v, const char *path, uint8_t **out, size_t *n, error *e)
{
    size_t i = 0, count = 0;
    uint8_t *buf;
    if (v->type != JSON_STRING) {
        return fail(e, INVALID, "%s: expected a hex string", path);
    }
    buf = malloc(v->length / 2 + 1);
    if (buf == NULL) {
        return fail(e, INVALID, "%s: out of memory", path);
    }
    while (i < v->length) {
        int hi, lo;
        if (is_hex_space(v->string[i])) {
            i++;
            continue;
        }
        hi = nibble(v->string[i]);
        lo = i + 1 < v->length ? nibble(v->string[i + 1]) : -1;
        if (hi < 0 || lo < 0) {
            free(buf);
            return fail(e, INVALID, "%s: not a hex string", path);
        }
        buf[count++] = (uint8_t)(hi << 4 | lo);
        i += 2;
    }
    *out = buf;
    *n = count;
    return true;
}

typedef bool (*known_fn)(const void *ctx, const char *key, size_t len);

static bool no_unknown(const json_value *obj, known_fn known, const void *ctx, const char *where, error *e)
{
    size_t i;
    for (i = 0; i < obj->length; i++) {
        const json_member *m = &obj->members[i];
        if (!known(ctx, m->key, m->key_length)) {
            return fail(e, UNKNOWN, "%s.%.*s: no such field", where, (int)m->key_length, m->key);
        }
    }
    return true;
}

static bool frame_knows(const void *ctx, const char *key, size_t len)
{
    const gcu_frame_info *fi = ctx;
    size_t i;
    for (i = 0; i < fi->nfields; i++) {
        if (json_equals(key, len, fi->fields[i].name)) {
            return true;
        }
    }
    return false;
}

static bool bits_know(const void *ctx, const char *key, size_t len)
{
    const gcu_field_info *f = ctx;
    size_t i;
    for (i = 0; i < f->nbits; i++) {
        if (json_equals(key, len, f->bits[i].name)) {
            return true;
        }
    }
    return false;
}

static bool params_know(const void *ctx, const char *key, size_t len)
{
    const gcu_command_info *c = ctx;
    size_t i;
    for (i = 0; i < c->nparams; i++) {
        if (json_equals(key, len, c->params[i].name)) {
            return true;
        }
    }
    return false;
}

static bool names_know(const void *ctx, const char *key, size_t len)
{
    const char *const *names = ctx;
    for (; *names != NULL; names++) {
        if (json_equals(key, len, *names)) {
            return true;
        }
    }
    return false;
}

static bool object(const json_value *v, const char *where, error *e)
{
    return v->type == JSON_OBJECT || fail(e, INVALID, "%s: expected an object", where);
}

static bool bits_from_json(const gcu_field_info *f, const json_value *v, unsigned char *base, const char *path, error *e)
{
    int64_t values[64];
    size_t i;
    char where[96];
    if (!object(v, path, e) || !no_unknown(v, bits_know, f, path, e)) {
        return false;
    }
    for (i = 0; i < f->nbits && i < 64; i++) {
        const json_value *bit;
        snprintf(where, sizeof where, "%s.%s", path, f->bits[i].name);
        if (!take(v, f->bits[i].name, path, &bit, e) || !integer(bit, where, 0, UINT32_HI, &values[i], e)) {
            return false;
        }
    }
    for (i = 0; i < f->nbits && i < 64; i++) {
        if (values[i] > (int64_t)f->bits[i].max) {
            return fail(e, INVALID, "%s.%s: %lld is outside [0, %lu]", path, f->bits[i].name, (long long)values[i],
                        (unsigned long)f->bits[i].max);
        }
    }
    for (i = 0; i < f->nbits && i < 64; i++) {
        store(f->bits[i].type, base + f->offset + f->bits[i].offset, values[i]);
    }
    return true;
}

static bool frame_from_json(const gcu_frame_info *fi, const json_value *v, void *frame, const char *where, error *e)
{
    unsigned char *base = frame;
    size_t i;
    if (!object(v, where, e) || !no_unknown(v, frame_knows, fi, where, e)) {
        return false;
    }
    for (i = 0; i < fi->nfields; i++) {
        const gcu_field_info *f = &fi->fields[i];
        const json_value *x;
        char path[64];
        snprintf(path, sizeof path, "%s.%s", where, f->name);
        if (!take(v, f->name, where, &x, e)) {
            return false;
        }
        if (f->kind == GCU_KIND_BYTES) {
            uint8_t *data;
            size_t n;
            if (!hex_bytes(x, path, &data, &n, e)) {
                return false;
            }
            if (n != f->size) {
                free(data);
                return fail(e, INVALID, "%s: expected %zu bytes, got %zu", path, f->size, n);
            }
            memcpy(base + f->offset, data, n);
            free(data);
        } else if (f->kind == GCU_KIND_BITS) {
            if (!bits_from_json(f, x, base, path, e)) {
                return false;
            }
        } else {
            int64_t value;
            if (!integer(x, path, f->min, f->max, &value, e)) {
                return false;
            }
            store(f->type, base + f->offset, value);
        }
    }
    return true;
}

static bool params_from_json(const gcu_command_info *ci, const json_value *v, void *cmd, error *e)
{
    int64_t values[GCU_MAX_PAYLOAD];
    unsigned char *base = cmd;
    size_t i;
    char path[64];
    if (!object(v, "params", e) || !no_unknown(v, params_know, ci, "params", e)) {
        return false;
    }
    /* as xfgcu: every parameter is taken and read as a 32-bit integer (enums within their type) first ... */
    for (i = 0; i < ci->nparams && i < GCU_MAX_PAYLOAD; i++) {
        const gcu_field_info *p = &ci->params[i];
        const json_value *x;
        snprintf(path, sizeof path, "params.%s", p->name);
        if (!take(v, p->name, "params", &x, e) || !integer(x, path, INT32_LO, UINT32_HI, &values[i], e)) {
            return false;
        }
        if (p->kind == GCU_KIND_ENUM && (values[i] < p->min || values[i] > p->max)) {
            return fail(e, INVALID, "%s: %lld does not fit its enum", path, (long long)values[i]);
        }
    }
    /* ... then checked against its type; ranges, enums and constants are the codec's to check */
    for (i = 0; i < ci->nparams && i < GCU_MAX_PAYLOAD; i++) {
        const gcu_field_info *p = &ci->params[i];
        if (values[i] < p->min || values[i] > p->max) {
            return fail(e, INVALID, "params.%s: %lld is outside [%lld, %lld]", p->name, (long long)values[i], (long long)p->min,
                        (long long)p->max);
        }
        store(p->type, base + p->offset, values[i]);
    }
    return true;
}

static const char *const PACKET_KEYS_PARAMS[] = {"direction", "version", "main", "sub", "order", "command", "raw", "params", NULL};
static const char *const PACKET_KEYS_STATE[] = {"direction", "version", "main", "sub", "order", "command", "raw", "state", NULL};

/* The direction of a protocol version by its gcu_direction value. */
static const gcu_direction_info *direction_of(const gcu_protocol_info *proto, gcu_direction direction)
{
    size_t i;
    for (i = 0; proto != NULL && i < proto->ndirections; i++) {
        if (proto->directions[i].direction == direction) {
            return &proto->directions[i];
        }
    }
    return NULL;
}

/* xfgcu.from_dict: the packet a PACKET object describes, in the layout of its version. */
static bool packet_from_json(const json_value *d, gcu_packet *pkt, error *e)
{
    const json_value *v;
    const gcu_protocol_info *proto = NULL;
    const gcu_direction_info *dir = NULL;
    const gcu_command_info *ci;
    gcu_raw_payload *raw_dest;
    int64_t version, order;
    bool raw_too_long = false;
    size_t raw_len = 0;

    /* xfgcu.from_dict picks the protocol version's layout first: a version this codec
     * does not implement is invalid before anything else is looked at */
    if (d->type == JSON_OBJECT && json_get(d, "version") == NULL) {
        return fail(e, MISSING, "packet.version: missing");
    }
    v = json_get(d, "version");
    if (v != NULL && v->type == JSON_INT && !v->big && v->integer >= 0 && v->integer <= 255) {
        proto = gcu_reflect_protocol((uint8_t)v->integer);
    }
    if (proto == NULL) {
        return fail(e, INVALID, "version: not a protocol version this codec writes");
    }
    if (!object(d, "packet", e) || !take(d, "direction", "packet", &v, e)) {
        return false;
    }
    if (v->type == JSON_STRING && strlen(v->string) == v->length) {
        dir = gcu_reflect_protocol_direction(proto, v->string);
    }
    if (dir == NULL) {
        return fail(e, INVALID, "direction: not a direction of the spec");
    }
    memset(pkt, 0, sizeof *pkt);
    pkt->direction = dir->direction;
    *gcu_packet_version(pkt) = proto->version; /* it picks the layout the accessors below use */
    if (!no_unknown(d, names_know, dir->payload == GCU_PAYLOAD_PARAMETERS ? PACKET_KEYS_PARAMS : PACKET_KEYS_STATE, "packet", e)) {
        return false;
    }
    if (!take(d, "main", "packet", &v, e) || !frame_from_json(dir->main, v, gcu_packet_main(pkt), "main", e)) {
        return false;
    }
    v = json_get(d, "sub");
    if (v != NULL && v->type != JSON_NULL) {
        if (!frame_from_json(dir->sub, v, gcu_packet_sub(pkt), "sub", e)) {
            return false;
        }
        *gcu_packet_has_sub(pkt) = true;
    }
    if (!take(d, "version", "packet", &v, e) || !integer(v, "version", 0, 255, &version, e)) {
        return false;
    }
    *gcu_packet_version(pkt) = (uint8_t)version;
    if (!take(d, "order", "packet", &v, e) || !integer(v, "order", 0, 255, &order, e)) {
        return false;
    }
    ci = gcu_reflect_protocol_command(proto, (uint8_t)order);
    if (!take(d, "command", "packet", &v, e)) {
        return false;
    }
    if (ci == NULL ? v->type != JSON_NULL : (v->type != JSON_STRING || !json_equals(v->string, v->length, ci->name))) {
        return fail(e, INVALID, "command: does not match order 0x%02X (%s)", (unsigned)order, ci ? ci->name : "undefined");
    }
    raw_dest = gcu_packet_raw(pkt);
    v = json_get(d, "raw");
    if (v != NULL && v->type == JSON_NULL) {
        v = NULL;
    }
    if (ci != NULL && v != NULL) {
        return fail(e, UNKNOWN, "raw: only an undefined order carries raw bytes (order 0x%02X is %s)", (unsigned)order, ci->name);
    }
    if (ci == NULL && v == NULL) {
        return fail(e, MISSING, "raw: order 0x%02X is undefined, its bytes must be given as raw", (unsigned)order);
    }
    if (v != NULL) {
        uint8_t *data;
        if (!hex_bytes(v, "raw", &data, &raw_len, e)) {
            return false;
        }
        raw_too_long = raw_len > GCU_MAX_PAYLOAD; /* reported after the fields below, as xfgcu does */
        if (!raw_too_long) {
            memcpy(raw_dest->data, data, raw_len);
            raw_dest->len = (uint8_t)raw_len;
        }
        free(data);
    }
    if (dir->payload == GCU_PAYLOAD_PARAMETERS) {
        void *cmd = gcu_packet_command(pkt);
        *gcu_packet_order(pkt) = (uint8_t)order;
        if (!take(d, "params", "packet", &v, e)) {
            return false;
        }
        if (ci == NULL && v->type != JSON_NULL) {
            return fail(e, INVALID, "params: must be null for an undefined order");
        }
        if (ci != NULL && !params_from_json(ci, v, cmd, e)) {
            return false;
        }
    } else {
        gcu_feedback *fb = gcu_packet_feedback(pkt);
        fb->order = (uint8_t)order;
        if (!take(d, "state", "packet", &v, e)) {
            return false;
        }
        if (v->type != JSON_NULL) {
            int64_t state;
            if (!integer(v, "state", 0, 255, &state, e)) {
                return false;
            }
            fb->has_state = true;
            fb->state = (uint8_t)state;
        }
    }
    if (raw_too_long) {
        return fail(e, INVALID, "raw: %zu bytes, at most %d", raw_len, GCU_MAX_PAYLOAD);
    }
    return true;
}

/* ---- Writing packets (xfgcu.to_dict) -------------------------------------- */

static void frame_to_json(json_out *o, const gcu_frame_info *fi, const void *frame)
{
    const unsigned char *base = frame;
    size_t i, j;
    json_out_raw(o, "{");
    for (i = 0; i < fi->nfields; i++) {
        const gcu_field_info *f = &fi->fields[i];
        if (i > 0) {
            json_out_raw(o, ",");
        }
        json_out_string(o, f->name, strlen(f->name));
        json_out_raw(o, ":");
        if (f->kind == GCU_KIND_BYTES) {
            json_out_hex(o, base + f->offset, f->size);
        } else if (f->kind == GCU_KIND_BITS) {
            json_out_raw(o, "{");
            for (j = 0; j < f->nbits; j++) {
                if (j > 0) {
                    json_out_raw(o, ",");
                }
                json_out_string(o, f->bits[j].name, strlen(f->bits[j].name));
                json_out_raw(o, ":");
                json_out_int(o, load(f->bits[j].type, base + f->offset + f->bits[j].offset));
            }
            json_out_raw(o, "}");
        } else {
            json_out_int(o, load(f->type, base + f->offset));
        }
    }
    json_out_raw(o, "}");
}

static void packet_to_json(json_out *o, gcu_packet *pkt)
{
    const gcu_protocol_info *proto = gcu_packet_protocol(pkt);
    const gcu_direction_info *dir = direction_of(proto, pkt->direction);
    const gcu_command_info *ci;
    const gcu_raw_payload *raw = gcu_packet_raw(pkt);
    uint8_t order = *gcu_packet_order(pkt);
    size_t i;
    json_out_raw(o, "{\"direction\":");
    json_out_string(o, dir->name, strlen(dir->name));
    json_out_raw(o, ",\"version\":");
    json_out_int(o, *gcu_packet_version(pkt));
    json_out_raw(o, ",\"main\":");
    frame_to_json(o, dir->main, gcu_packet_main(pkt));
    json_out_raw(o, ",\"sub\":");
    if (*gcu_packet_has_sub(pkt)) {
        frame_to_json(o, dir->sub, gcu_packet_sub(pkt));
    } else {
        json_out_raw(o, "null");
    }
    ci = gcu_reflect_protocol_command(proto, order);
    json_out_raw(o, ",\"order\":");
    json_out_int(o, order);
    json_out_raw(o, ",\"command\":");
    if (ci != NULL) {
        json_out_string(o, ci->name, strlen(ci->name));
    } else {
        json_out_raw(o, "null");
    }
    if (dir->payload == GCU_PAYLOAD_PARAMETERS) {
        json_out_raw(o, ",\"params\":");
        if (ci == NULL) {
            json_out_raw(o, "null");
        } else {
            const unsigned char *base = (const unsigned char *)gcu_packet_command(pkt);
            json_out_raw(o, "{");
            for (i = 0; i < ci->nparams; i++) {
                if (i > 0) {
                    json_out_raw(o, ",");
                }
                json_out_string(o, ci->params[i].name, strlen(ci->params[i].name));
                json_out_raw(o, ":");
                json_out_int(o, load(ci->params[i].type, base + ci->params[i].offset));
            }
            json_out_raw(o, "}");
        }
    } else {
        const gcu_feedback *fb = gcu_packet_feedback(pkt);
        json_out_raw(o, ",\"state\":");
        if (fb->has_state) {
            json_out_int(o, fb->state);
        } else {
            json_out_raw(o, "null");
        }
    }
    if (ci == NULL) {
        json_out_raw(o, ",\"raw\":");
        json_out_hex(o, raw->data, raw->len);
    }
    json_out_raw(o, "}");
}

/* ---- Requests ----------------------------------------------------------- */

static void answer_error(json_out *o, const char *kind, const char *message)
{
    json_out_raw(o, "{\"ok\":false,\"error\":");
    json_out_string(o, kind, strlen(kind));
    json_out_raw(o, ",\"message\":");
    json_out_string(o, message, strlen(message));
    json_out_raw(o, "}");
}

static void answer_status(json_out *o, int status)
{
    answer_error(o, gcu_error_kind(status), gcu_strerror(status));
}

/* The value of a required request key; NULL (and a bad_request answer) when it is missing. */
static const json_value *need(json_out *o, const json_value *req, const char *key)
{
    const json_value *v = json_get(req, key);
    if (v == NULL) {
        char message[64];
        snprintf(message, sizeof message, "missing '%s'", key);
        answer_error(o, BAD_REQUEST, message);
    }
    return v;
}

static void op_decode(json_out *o, const json_value *req)
{
    const json_value *data = need(o, req, "data");
    uint8_t *bytes;
    size_t n;
    error e = {NULL, ""};
    gcu_packet pkt;
    int rc;
    if (data == NULL) {
        return;
    }
    if (!hex_bytes(data, "data", &bytes, &n, &e)) {
        answer_error(o, e.kind, e.message);
        return;
    }
    rc = gcu_decode(bytes, n, &pkt);
    free(bytes);
    if (rc != GCU_OK) {
        answer_status(o, rc);
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"packet\":");
    packet_to_json(o, &pkt);
    json_out_raw(o, "}");
}

static void op_encode(json_out *o, const json_value *req)
{
    const json_value *packet = need(o, req, "packet");
    gcu_packet pkt;
    error e = {NULL, ""};
    uint8_t buf[GCU_MAX_LENGTH];
    int n;
    if (packet == NULL) {
        return;
    }
    if (!packet_from_json(packet, &pkt, &e)) {
        answer_error(o, e.kind, e.message);
        return;
    }
    n = gcu_encode(&pkt, buf, sizeof buf);
    if (n < 0) {
        answer_status(o, n);
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"data\":");
    json_out_hex(o, buf, (size_t)n);
    json_out_raw(o, "}");
}

static void op_crc16(json_out *o, const json_value *req)
{
    const json_value *data = need(o, req, "data");
    uint8_t *bytes;
    size_t n;
    error e = {NULL, ""};
    if (data == NULL) {
        return;
    }
    if (!hex_bytes(data, "data", &bytes, &n, &e)) {
        answer_error(o, e.kind, e.message);
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"crc\":");
    json_out_int(o, gcu_crc16(bytes, n));
    json_out_raw(o, "}");
    free(bytes);
}

static void op_epoch2time(json_out *o, const json_value *req)
{
    const json_value *ep = need(o, req, "ep");
    int32_t fields[6];
    int64_t t;
    size_t i;
    if (ep == NULL) {
        return;
    }
    if (ep->type != JSON_ARRAY) {
        answer_error(o, INVALID, "ep: expected a list");
        return;
    }
    if (ep->length != 6) {
        answer_error(o, INVALID, "epoch2time: expected six integers [Y, M, D, h, m, s]");
        return;
    }
    for (i = 0; i < 6; i++) {
        if (ep->items[i].type != JSON_INT) {
            answer_error(o, INVALID, "epoch2time: expected six integers [Y, M, D, h, m, s]");
            return;
        }
    }
    for (i = 0; i < 6; i++) {
        if (ep->items[i].big || ep->items[i].integer < INT32_LO || ep->items[i].integer > INT32_HI) {
            answer_status(o, GCU_ERR_INVALID_VALUE); /* outside every valid range */
            return;
        }
        fields[i] = (int32_t)ep->items[i].integer;
    }
    if (gcu_epoch2time(fields, &t) != GCU_OK) {
        answer_error(o, INVALID, "epoch2time: not a valid date and time in the supported years");
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"time\":");
    json_out_int(o, t);
    json_out_raw(o, "}");
}

/* A request integer passed to the codec as int32_t; values beyond int32 are outside every valid range. */
static bool int32_arg(const json_value *v, int32_t *out)
{
    if (v->type != JSON_INT || v->big || v->integer < INT32_LO || v->integer > INT32_HI) {
        return false;
    }
    *out = (int32_t)v->integer;
    return true;
}

static void op_gpst2time(json_out *o, const json_value *req)
{
    const json_value *week = need(o, req, "week");
    const json_value *sec;
    int32_t w, s;
    int64_t t;
    if (week == NULL || (sec = need(o, req, "sec")) == NULL) {
        return;
    }
    if (!int32_arg(week, &w) || !int32_arg(sec, &s) || gcu_gpst2time(w, s, &t) != GCU_OK) {
        answer_error(o, INVALID, "gpst2time: week or sec outside [0, 32767] / [0, 604799]");
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"time\":");
    json_out_int(o, t);
    json_out_raw(o, "}");
}

static void op_time2gps(json_out *o, const json_value *req)
{
    const json_value *t = need(o, req, "time");
    int16_t week;
    uint32_t msec;
    if (t == NULL) {
        return;
    }
    if (t->type != JSON_INT || t->big || gcu_time2gps(t->integer, &week, &msec) != GCU_OK) {
        answer_error(o, INVALID, "time2gps: not an integer time within GPS weeks 0..32767");
        return;
    }
    json_out_raw(o, "{\"ok\":true,\"week\":");
    json_out_int(o, week);
    json_out_raw(o, ",\"msec\":");
    json_out_int(o, msec);
    json_out_raw(o, "}");
}

static void op_supports(json_out *o, const json_value *req)
{
    const json_value *pod = need(o, req, "pod");
    const json_value *order;
    if (pod == NULL || (order = need(o, req, "order")) == NULL) {
        return;
    }
    if (pod->type != JSON_INT || order->type != JSON_INT || pod->big || order->big || pod->integer < 0 || pod->integer > 255
        || order->integer < 0 || order->integer > 255) {
        answer_error(o, INVALID, "pod and order are integers 0..255");
        return;
    }
    json_out_raw(o, gcu_supports((uint8_t)pod->integer, (uint8_t)order->integer) ? "{\"ok\":true,\"supported\":true}"
                                                                                    : "{\"ok\":true,\"supported\":false}");
}

/* xfgcu.StreamParser, as the Python driver runs it: the data in the given chunk sizes
 * (what they leave as one last chunk), then finish(). */
static void op_stream(json_out *o, const json_value *req)
{
    const json_value *data = need(o, req, "data");
    const json_value *chunks;
    uint8_t *bytes;
    size_t n, pos = 0, i, count = 0;
    error e = {NULL, ""};
    gcu_stream s;
    const uint8_t *pkt;
    size_t len;
    if (data == NULL) {
        return;
    }
    if (!hex_bytes(data, "data", &bytes, &n, &e)) {
        answer_error(o, e.kind, e.message);
        return;
    }
    chunks = json_get(req, "chunks");
    if (chunks != NULL && chunks->type == JSON_NULL) {
        chunks = NULL;
    }
    if (chunks != NULL) {
        bool ok = chunks->type == JSON_ARRAY;
        for (i = 0; ok && i < chunks->length; i++) {
            ok = chunks->items[i].type == JSON_INT && chunks->items[i].integer >= 0; /* a big integer by its sign */
        }
        if (!ok) {
            free(bytes);
            answer_error(o, BAD_REQUEST, "chunks: a list of non-negative integers");
            return;
        }
    }
    gcu_stream_init(&s);
    json_out_raw(o, "{\"ok\":true,\"frames\":[");
    for (i = 0; i <= (chunks != NULL ? chunks->length : 0u); i++) {
        const uint8_t *p = bytes + pos;
        size_t left = n - pos, take = left;
        if (chunks != NULL && i < chunks->length && !chunks->items[i].big && (uint64_t)chunks->items[i].integer < (uint64_t)left) {
            take = (size_t)chunks->items[i].integer;
        }
        pos += take;
        while ((len = gcu_stream_next(&s, &p, &take, &pkt)) != 0u) {
            json_out_raw(o, count++ ? "," : "");
            json_out_hex(o, pkt, len);
        }
    }
    while ((len = gcu_stream_finish(&s, &pkt)) != 0u) {
        json_out_raw(o, count++ ? "," : "");
        json_out_hex(o, pkt, len);
    }
    json_out_raw(o, "],\"skipped_bytes\":");
    json_out_int(o, s.skipped_bytes);
    json_out_raw(o, ",\"crc_errors\":");
    json_out_int(o, s.crc_errors);
    json_out_raw(o, "}");
    free(bytes);
}

static void op_fingerprint(json_out *o, const json_value *req)
{
    size_t i;
    (void)req;
    json_out_raw(o, "{\"ok\":true,\"revision\":");
    json_out_int(o, GCU_FINGERPRINT);
    json_out_raw(o, ",\"commands\":{");
    for (i = 0; i < gcu_commands_count; i++) {
        if (i > 0) {
            json_out_raw(o, ",");
        }
        json_out_string(o, gcu_commands_info[i].name, strlen(gcu_commands_info[i].name));
        json_out_raw(o, ":");
        json_out_int(o, gcu_commands_info[i].fingerprint);
    }
    json_out_raw(o, "}}");
}

static void answer(json_out *o, const json_value *req)
{
    static const struct {
        const char *name;
        void (*run)(json_out *, const json_value *);
    } ops[] = {
        {"decode", op_decode},
        {"encode", op_encode},
        {"crc16", op_crc16},
        {"epoch2time", op_epoch2time},
        {"gpst2time", op_gpst2time},
        {"time2gps", op_time2gps},
        {"supports", op_supports},
        {"stream", op_stream},
        {"fingerprint", op_fingerprint},
    };
    const json_value *op = json_get(req, "op");
    size_t i;
    if (req->type != JSON_OBJECT || op == NULL || op->type != JSON_STRING) {
        answer_error(o, BAD_REQUEST, "a request is an object with an 'op'");
        return;
    }
    for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
        if (json_equals(op->string, op->length, ops[i].name)) {
            ops[i].run(o, req);
            return;
        }
    }
    answer_error(o, BAD_REQUEST, "unknown op");
}

/* ---- Main loop ---------------------------------------------------------- */

/* The length of the whitespace character (as Python's str.isspace) at p[0..n-1], or 0: ASCII,
 * and the UTF-8 of U+0085, U+00A0, U+1680, U+2000-U+200A, U+2028, U+2029, U+202F, U+205F, U+3000. */
static size_t space_at(const unsigned char *p, size_t n)
{
    if (n >= 1 && (p[0] == ' ' || (p[0] >= '\t' && p[0] <= '\r') || (p[0] >= 0x1Cu && p[0] <= 0x1Fu))) {
        return 1;
    }
    if (n >= 2 && p[0] == 0xC2u && (p[1] == 0x85u || p[1] == 0xA0u)) {
        return 2;
    }
    if (n >= 3 && ((p[0] == 0xE1u && p[1] == 0x9Au && p[2] == 0x80u)
                   || (p[0] == 0xE2u && p[1] == 0x80u && (p[2] <= 0x8Au || p[2] == 0xA8u || p[2] == 0xA9u || p[2] == 0xAFu) && p[2] >= 0x80u)
                   || (p[0] == 0xE2u && p[1] == 0x81u && p[2] == 0x9Fu) || (p[0] == 0xE3u && p[1] == 0x80u && p[2] == 0x80u))) {
        return 3;
    }
    return 0;
}

/* The length of the whitespace character that ends p[0..n-1], or 0. */
static size_t space_before(const unsigned char *p, size_t n)
{
    size_t k;
    for (k = 1; k <= 3 && k <= n; k++) {
        if (space_at(p + n - k, k) == k) {
            return k;
        }
    }
    return 0;
}

static void handle_line(char *line, size_t len)
{
    size_t start = 0, k;
    json_value req;
    json_out o = {NULL, 0, 0, false};
    if (len == 0) {
        return;
    }
    /* Python's str.strip() */
    while ((k = space_at((const unsigned char *)line + start, len - start)) > 0) {
        start += k;
    }
    while ((k = space_before((const unsigned char *)line + start, len - start)) > 0) {
        len -= k;
    }
    if (len == start) {
        return;
    }
    if (!json_parse(line + start, len - start, &req)) {
        answer_error(&o, BAD_REQUEST, "not JSON");
    } else {
        answer(&o, &req);
        json_free(&req);
    }
    json_out_raw(&o, "\n");
    if (o.failed) {
        fputs("{\"ok\":false,\"error\":\"bad_request\",\"message\":\"out of memory\"}\n", stdout);
    } else {
        fwrite(o.data, 1, o.len, stdout);
    }
    fflush(stdout);
    json_out_free(&o);
}

int main(void)
{
    char *line = NULL;
    size_t len = 0, cap = 0;
    int c;
    /* lines end at \n only, as Python's sys.stdin on POSIX (a \r stays in the line) */
    while ((c = getchar()) != EOF) {
        if (c == '\n') {
            handle_line(line, len);
            len = 0;
            continue;
        }
        if (len + 1 >= cap) {
            size_t ncap = cap ? cap * 2 : 4096;
            char *grown = realloc(line, ncap);
            if (grown == NULL) {
                free(line);
                return 1;
            }
            line = grown;
            cap = ncap;
        }
        line[len++] = (char)c;
    }
    if (len > 0) {
        handle_line(line, len);
    }
    free(line);
    return 0;
}
