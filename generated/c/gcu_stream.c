/* Copied from runtime/c/gcu_stream.c by generator/ (make generate). Edit that file, not this copy. */
/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * The stream parser of gcu.h (gcu_stream_*): packets out of a byte stream of any
 * chunking, by the rules of the Python StreamParser. A candidate starts at a header
 * byte pair; an impossible length (outside [GCU_MIN_LENGTH, GCU_MAX_LENGTH] or above
 * the longest its order allows) or a bad CRC rejects it, and the scan goes on one byte
 * further. Hand-written: every number comes from gcu.h, the longest packet per order
 * from gcu.c (gcu_internal_longest_packet).
 */
#include "gcu_internal.h"

static void stream_drop(gcu_stream *s, size_t n)
{
    s->skipped_bytes += (uint32_t)n;
    if (!s->in_garbage) {
        s->garbage_runs++;
        s->in_garbage = true;
    }
}

/* The offset of the first possible packet start in p[i..n-1]: a header byte
 * pair; else a first header byte that ends the data (its pair may follow); else n.
 * memchr finds the candidates, so garbage costs no per-byte work here. */
static size_t find_header(const uint8_t *p, size_t i, size_t n)
{
    while (i < n) {
        const uint8_t *at;
        size_t j = n;
        at = memchr(p + i, GCU_HOST_HEADER_0, j - i);
        if (at != NULL) {
            j = (size_t)(at - p);
        }
        at = memchr(p + i, GCU_GCU_HEADER_0, j - i);
        if (at != NULL) {
            j = (size_t)(at - p);
        }
        if (j + 1u >= n) {
            return j;
        }
        if (p[j + 1u] == (p[j] == GCU_HOST_HEADER_0 ? GCU_HOST_HEADER_1 : GCU_GCU_HEADER_1)) {
            return j;
        }
        i = j + 1u;
    }
    return n;
}

/* Scan p[0..n-1], dropping (and counting) garbage and rejected candidates. Returns
 * true at a complete, CRC-valid packet p[*start .. *start + *length - 1]; false
 * when the candidate at *start needs more bytes (nothing is left when *start == n). */
static bool stream_scan(gcu_stream *s, const uint8_t *p, size_t n, size_t *start, size_t *length)
{
    size_t i = 0;
    for (;;) {
        size_t at = find_header(p, i, n), len;
        if (at > i) {
            stream_drop(s, at - i);
            i = at;
        }
        if (n - i < (size_t)GCU_LENGTH_OFFSET + 2u) {
            break;
        }
        len = get_u16(p + i + GCU_LENGTH_OFFSET);
        if (len < GCU_MIN_LENGTH || len > GCU_MAX_LENGTH) {
            s->bad_lengths++;
            stream_drop(s, 1u);
            i++;
            continue;
        }
        if (n - i <= (size_t)GCU_ORDER_OFFSET) {
            break;
        }
        if (len > gcu_internal_longest_packet(p[i + GCU_VERSION_OFFSET], p[i] == GCU_HOST_HEADER_0, p[i + GCU_ORDER_OFFSET])) {
            s->bad_lengths++;
            stream_drop(s, 1u);
            i++;
            continue;
        }
        if (n - i < len) {
            break;
        }
        if (!crc_matches(p + i, len)) {
            s->crc_errors++;
            stream_drop(s, 1u);
            i++;
            continue;
        }
        s->in_garbage = false;
        s->packets++;
        *start = i;
        *length = len;
        return true;
    }
    *start = i;
    return false;
}

void gcu_stream_init(gcu_stream *s)
{
    if (s != NULL) {
        memset(s, 0, sizeof *s);
    }
}

size_t gcu_stream_pending(const gcu_stream *s)
{
    return s == NULL ? 0u : (size_t)(s->len - s->head);
}

size_t gcu_stream_next(gcu_stream *s, const uint8_t **data, size_t *len, const uint8_t **packet)
{
    const uint8_t *in;
    size_t n, start = 0, plen = 0;
    if (s == NULL || data == NULL || len == NULL || packet == NULL) {
        return 0;
    }
    in = *data;
    n = in == NULL ? 0u : *len;
    for (;;) {
        if (s->len > s->head) {
            /* Bytes are held: add what fits behind them and scan them together. */
            size_t held, take, used;
            bool found;
            if (s->head > 0u) {
                memmove(s->buf, s->buf + s->head, (size_t)(s->len - s->head));
                s->len = (uint16_t)(s->len - s->head);
                s->head = 0;
            }
            held = s->len;
            take = n < sizeof s->buf - held ? n : sizeof s->buf - held;
            if (take > 0u) {
                memcpy(s->buf + held, in, take);
            }
            s->len = (uint16_t)(held + take);
            found = stream_scan(s, s->buf, s->len, &start, &plen);
            used = found ? start + plen : start;
            if (used >= held) {
                /* Every byte held before is used up: give back the new bytes not
                 * used yet, and go on in the caller's data. */
                s->head = s->len = 0;
                if (found) {
                    *packet = start >= held ? in + (start - held) : s->buf + start;
                }
                in += used - held;
                n -= used - held;
                if (found) {
                    break;
                }
                continue;
            }
            in += take;
            n -= take;
            s->head = (uint16_t)used;
            if (found) {
                *packet = s->buf + start;
                break;
            }
            if (n == 0u) {
                break;
            }
            continue;
        }
        s->head = s->len = 0;
        if (n == 0u) {
            break;
        }
        /* Nothing held: scan the caller's data in place. */
        if (stream_scan(s, in, n, &start, &plen)) {
            *packet = in + start;
            in += start + plen;
            n -= start + plen;
            break;
        }
        /* Hold the incomplete candidate (fewer than GCU_MAX_LENGTH bytes). */
        memcpy(s->buf, in + start, n - start);
        s->len = (uint16_t)(n - start);
        in += n;
        n = 0;
    }
    *data = in;
    *len = n;
    return plen;
}

size_t gcu_stream_finish(gcu_stream *s, const uint8_t **packet)
{
    size_t start, plen;
    if (s == NULL || packet == NULL) {
        return 0;
    }
    while (s->len > s->head) {
        if (stream_scan(s, s->buf + s->head, (size_t)(s->len - s->head), &start, &plen)) {
            *packet = s->buf + s->head + start;
            s->head = (uint16_t)(s->head + start + plen);
            return plen;
        }
        s->head = (uint16_t)(s->head + start);
        if (s->len > s->head) {
            s->incomplete++;
            stream_drop(s, 1u);
            s->head++;
        }
    }
    s->head = s->len = 0;
    return 0;
}

