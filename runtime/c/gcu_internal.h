/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * Internal to the C codec: what its files share. gcu.c (generated from the spec) and
 * the hand-written stream parser gcu_stream.c include it (gcu_time.c and gcu_status.c
 * need only gcu.h); applications include gcu.h only, and nothing here is part of the API.
 * What gcu.c's code needs that does not depend on the spec is here: the wire helpers, the
 * CRC loop over gcu.c's tables, the framing checks and the command-table helpers.
 *
 * Values cross the wire only through the helpers below (little-endian, sign by
 * arithmetic rather than by conversion), so the code has no implementation-defined
 * behaviour, no type punning and no alignment assumptions. Every helper is static
 * inline: each file compiles the ones it uses, and no symbol leaves the codec.
 */
#ifndef GCU_INTERNAL_H
#define GCU_INTERNAL_H

#include "gcu.h"

#include <string.h>

/* ---- Wire helpers ------------------------------------------------------- */

static inline uint16_t get_u16(const uint8_t *p)
{
    return (uint16_t)((unsigned)p[0] | ((unsigned)p[1] << 8));
}

static inline void put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

static inline uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static inline void put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
    p[2] = (uint8_t)((v >> 16) & 0xFFu);
    p[3] = (uint8_t)(v >> 24);
}

static inline int8_t s8_of(uint8_t u)
{
    return (int8_t)(u < 0x80u ? (int)u : (int)u - 0x100);
}

static inline int16_t s16_of(uint16_t u)
{
    return (int16_t)(u < 0x8000u ? (int32_t)u : (int32_t)u - (int32_t)0x10000L);
}

static inline int32_t s32_of(uint32_t u)
{
    return u < 0x80000000u ? (int32_t)u : -(int32_t)(0xFFFFFFFFu - u) - 1;
}

/* Whether any of p[0..n-1] is non-zero: eight bytes at a time, each copied into a word (one
 * unaligned load where the target has one; no alignment assumed, and the byte order of the word
 * does not matter to "non-zero"), with no early exit. */
static inline bool any_nonzero(const uint8_t *p, size_t n)
{
    uint64_t acc = 0, word;
    size_t i = 0;
    for (; n - i >= 8u; i += 8u) {
        memcpy(&word, p + i, sizeof word);
        acc |= word;
    }
    for (; i < n; i++) {
        acc |= p[i];
    }
    return acc != 0u;
}

/* ---- CRC and framing ---------------------------------------------------- */

/* The spec's CRC-16 of data[0..len-1], continued from register `crc`: MSB first and not
 * reflected (generator/loader.py accepts no other), one byte at a time through tables[0], the
 * byte table of the spec's polynomial. Built with GCU_CRC_SLICE8, eight bytes at a time first
 * (slice-by-8): tables[k][i] is the register after byte i enters an all-zero register and k
 * zero bytes follow it, so eight bytes take eight independent loads instead of a chain of
 * eight. gcu.c holds the tables (one, or eight with GCU_CRC_SLICE8). */
static inline uint16_t crc16_msb_first(uint16_t crc, const uint8_t *data, size_t len, const uint16_t tables[][256])
{
    /* c may carry bits above bit 15: none is ever read back (the index takes bits 8-15, the result bits 0-15) */
    unsigned c = crc;
    size_t i = 0;
#ifdef GCU_CRC_SLICE8
    for (; len - i >= 8u; i += 8u) {
        const uint8_t *b = data + i;
        /* the six lookups that do not depend on c first, off the critical path */
        unsigned rest = (unsigned)tables[5][b[2]] ^ (unsigned)tables[4][b[3]] ^ (unsigned)tables[3][b[4]] ^
                        (unsigned)tables[2][b[5]] ^ (unsigned)tables[1][b[6]] ^ (unsigned)tables[0][b[7]];
        c = (unsigned)tables[7][((c >> 8) ^ (unsigned)b[0]) & 0xFFu] ^ (unsigned)tables[6][(c ^ (unsigned)b[1]) & 0xFFu] ^ rest;
    }
#endif
    for (; i < len; i++) {
        c = (c << 8) ^ (unsigned)tables[0][((c >> 8) ^ (unsigned)data[i]) & 0xFFu];
    }
    return (uint16_t)c;
}

/* True when the last two bytes of p[0..len-1] are the CRC of the others, high byte first
 * (len >= 2): the CRC of all len bytes is then GCU_CRC16_RESIDUE, and only then (gcu.h). One
 * pass over the whole packet, so the bytes go through the same loop as any other CRC of
 * them, with no byte-at-a-time tail where the CRC field starts. */
static inline bool crc_matches(const uint8_t *p, size_t len)
{
    return gcu_crc16(p, len) == GCU_CRC16_RESIDUE;
}

/* The checks of gcu_check_frame() before the version byte, in the order of gcu.h: a header
 * of either direction (the host's or the GCU's), a length field in [GCU_MIN_LENGTH,
 * GCU_MAX_LENGTH] that is len, and the CRC. GCU_OK, or the first error. gcu.c adds the
 * versions it builds. */
static inline int check_framing(const uint8_t *data, size_t len)
{
    size_t length;
    if (data == NULL && len > 0u) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (len >= 1u && data[0] != GCU_HOST_HEADER_0 && data[0] != GCU_GCU_HEADER_0) {
        return GCU_ERR_BAD_HEADER;
    }
    if (len >= 2u && data[1] != (data[0] == GCU_HOST_HEADER_0 ? GCU_HOST_HEADER_1 : GCU_GCU_HEADER_1)) {
        return GCU_ERR_BAD_HEADER;
    }
    if (len < (size_t)GCU_LENGTH_OFFSET + 2u) {
        return GCU_ERR_TRUNCATED;
    }
    length = get_u16(data + GCU_LENGTH_OFFSET);
    if (length < GCU_MIN_LENGTH || length > GCU_MAX_LENGTH) {
        return GCU_ERR_BAD_LENGTH;
    }
    if (len < length) {
        return GCU_ERR_TRUNCATED;
    }
    if (len > length) {
        return GCU_ERR_BAD_LENGTH;
    }
    return crc_matches(data, length) ? GCU_OK : GCU_ERR_BAD_CRC;
}

/* ---- Command tables ----------------------------------------------------- */

/* gcu.c holds one command_row per order of each protocol version (sorted by order)
 * and one state_row per named execution state. */
#define HAS_STATE 0x01u      /* the GCU may answer with one execution state byte */
#define FAILED_CAMERAS 0x02u /* any non-zero state not named is a failed-camera mask */

typedef struct {
    uint8_t order;
    uint8_t param_size;
    uint8_t flags;
    const char *name;
} command_row;

typedef struct {
    uint8_t order;
    uint8_t value;
    const char *name;
} state_row;

/* The row of `order` in rows[0..count-1] (sorted by order), or NULL. */
static inline const command_row *find_row(const command_row *rows, size_t count, uint8_t order)
{
    size_t lo = 0, hi = count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2u;
        if (rows[mid].order < order) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    return lo < count && rows[lo].order == order ? &rows[lo] : NULL;
}

static inline const state_row *find_state_row(const state_row *rows, size_t count, uint8_t order, uint8_t state)
{
    size_t i;
    for (i = 0; i < count; i++) {
        if (rows[i].order == order && rows[i].value == state) {
            return &rows[i];
        }
    }
    return NULL;
}

static inline const char *state_name_of(const command_row *row, const state_row *named)
{
    if (row == NULL) {
        return NULL;
    }
    if (named != NULL) {
        return named->name;
    }
    return (row->flags & FAILED_CAMERAS) != 0u ? "failed_cameras" : NULL;
}

static inline uint8_t failed_cameras_of(const command_row *row, const state_row *named, uint8_t state)
{
    if (row == NULL || (row->flags & FAILED_CAMERAS) == 0u || named != NULL) {
        return 0u;
    }
    return state;
}

/* The parameter byte count of an undefined order's raw payload, or GCU_ERR_INVALID_VALUE. */
static inline int raw_size(const gcu_raw_payload *raw)
{
    return raw->len > GCU_MAX_PAYLOAD ? GCU_ERR_INVALID_VALUE : (int)raw->len;
}

/* The execution state byte count of a feedback of an order with `row`, or GCU_ERR_INVALID_VALUE. */
static inline int feedback_size(const command_row *row, const gcu_feedback *fb)
{
    if (row == NULL) {
        if (fb->has_state || fb->raw.len > GCU_MAX_PAYLOAD) {
            return GCU_ERR_INVALID_VALUE;
        }
        return (int)fb->raw.len;
    }
    if (fb->raw.len != 0u) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (!fb->has_state) {
        return 0;
    }
    return (row->flags & HAS_STATE) != 0u ? 1 : GCU_ERR_INVALID_VALUE;
}

static inline void encode_feedback(const gcu_feedback *fb, uint8_t *d)
{
    if (fb->has_state) {
        d[0] = fb->state;
    } else {
        memcpy(d, fb->raw.data, fb->raw.len);
    }
}

static inline int decode_feedback(const command_row *row, uint8_t order, const uint8_t *d, size_t n, gcu_feedback *fb)
{
    fb->order = order;
    fb->has_state = false;
    fb->state = 0;
    fb->raw.len = 0;
    if (row == NULL) {
        memcpy(fb->raw.data, d, n);
        fb->raw.len = (uint8_t)n;
        return GCU_OK;
    }
    if (n == 0u) {
        return GCU_OK;
    }
    if (n != 1u || (row->flags & HAS_STATE) == 0u) {
        return GCU_ERR_BAD_PARAMS;
    }
    fb->has_state = true;
    fb->state = d[0];
    return GCU_OK;
}

/* Header, length, version, order and CRC around a packet whose frames and payload are written. */
static inline void finish(uint8_t *buf, uint8_t header0, uint8_t header1, size_t length, uint8_t version, uint8_t order)
{
    uint16_t crc;
    buf[0] = header0;
    buf[1] = header1;
    put_u16(buf + GCU_LENGTH_OFFSET, (uint16_t)length);
    buf[GCU_VERSION_OFFSET] = version;
    buf[GCU_ORDER_OFFSET] = order;
    crc = gcu_crc16(buf, length - 2u);
    buf[length - 2u] = (uint8_t)(crc >> 8);
    buf[length - 1u] = (uint8_t)(crc & 0xFFu);
}

/* Appendix 8 style support tables: is `pod_code` one of the model columns set in row_bits? */
static inline bool supported_in(const uint8_t *models, size_t nmodels, const uint8_t *row_bits, uint8_t pod_code)
{
    size_t col;
    for (col = 0; col < nmodels; col++) {
        if (models[col] == pod_code) {
            return (((unsigned)row_bits[col / 8u] >> (col % 8u)) & 1u) != 0u;
        }
    }
    return false;
}

/* ---- Defined in gcu.c, used by the stream parser (gcu_stream.c) ---------- */

/* The longest packet (header to CRC) that protocol `version` allows for `order`
 * from the host or from the GCU; GCU_MAX_LENGTH for a version or an order it
 * does not define (and for the versions left out with GCU_NO_*). */
size_t gcu_internal_longest_packet(uint8_t version, bool host, uint8_t order);

#endif /* GCU_INTERNAL_H */
