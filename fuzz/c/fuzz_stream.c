/*
 * libFuzzer target: the stream parser on any bytes (clang -fsanitize=fuzzer,address,undefined;
 * `make fuzz-c`).
 *
 * The input is the stream. It is fed whole, one byte at a time, and in two chunkings drawn
 * from a generator seeded by the input's hash (one of sizes 0..300, one of the sizes around
 * the parser's limits), each chunk from its own heap buffer of exactly its size, freed
 * before the next call (so ASan catches a pointer kept into the caller's data), then
 * finished. A crash is a sanitizer report or a broken promise:
 * - chunking invariance: the same packets, the same counters and the same bytes pending
 *   before gcu_stream_finish(), whatever the chunking;
 * - every packet out is well framed: a header pair, a length field equal to its size in
 *   [GCU_MIN_LENGTH, GCU_MAX_LENGTH], and a CRC that matches;
 * - bytes are conserved: the packets are disjoint pieces of the input, in order, and their
 *   bytes plus the skipped bytes are all the input;
 * - state stays bounded: fewer than GCU_MAX_LENGTH bytes pending between calls.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gcu.h"

#define REQUIRE(cond)                                                                                                              \
    do {                                                                                                                           \
        if (!(cond)) {                                                                                                             \
            abort();                                                                                                               \
        }                                                                                                                          \
    } while (0)

typedef struct {
    uint8_t *frames; /* the packets out, back to back */
    size_t frames_len;
    size_t count;
    size_t pending;
    gcu_stream s;
} run;

static void take_packet(run *r, const uint8_t *data, size_t size, const uint8_t *pkt, size_t len)
{
    uint16_t crc;
    size_t length;
    REQUIRE(len >= GCU_MIN_LENGTH && len <= GCU_MAX_LENGTH && r->frames_len + len <= size);
    length = (size_t)pkt[GCU_LENGTH_OFFSET] | (size_t)pkt[GCU_LENGTH_OFFSET + 1] << 8;
    REQUIRE(length == len);
    REQUIRE((pkt[0] == GCU_HOST_HEADER_0 && pkt[1] == GCU_HOST_HEADER_1) || (pkt[0] == GCU_GCU_HEADER_0 && pkt[1] == GCU_GCU_HEADER_1));
    crc = gcu_crc16(pkt, len - 2);
    REQUIRE(pkt[len - 2] == (uint8_t)(crc >> 8) && pkt[len - 1] == (uint8_t)(crc & 0xFFu));
    (void)data;
    memcpy(r->frames + r->frames_len, pkt, len);
    r->frames_len += len;
    r->count++;
}

/* Feed data[0..size-1] in chunks of sizes[i] (then the rest), then finish. A chunk is
 * copied to its own heap buffer, freed after the call; one byte at a time (bytewise), it
 * is copied to the last byte of one buffer instead (a read past it is still caught, and a
 * pointer kept into it sees the next byte and changes the result). */
static void feed(run *r, const uint8_t *data, size_t size, const size_t *sizes, size_t nsizes, bool bytewise)
{
    size_t pos = 0, i = 0, len;
    const uint8_t *pkt;
    uint8_t *one = malloc(2);
    REQUIRE(one != NULL);
    r->frames = malloc(size ? size : 1);
    REQUIRE(r->frames != NULL);
    r->frames_len = r->count = 0;
    gcu_stream_init(&r->s);
    while (pos < size) {
        size_t take = bytewise ? 1u : i < nsizes ? sizes[i] : size - pos;
        uint8_t *chunk;
        const uint8_t *p;
        i++;
        take = take < size - pos ? take : size - pos;
        chunk = bytewise ? one + 1 : malloc(take ? take : 1);
        REQUIRE(chunk != NULL);
        memcpy(chunk, data + pos, take);
        pos += take;
        p = chunk;
        while ((len = gcu_stream_next(&r->s, &p, &take, &pkt)) != 0) {
            take_packet(r, data, size, pkt, len);
        }
        REQUIRE(take == 0 && gcu_stream_pending(&r->s) < GCU_MAX_LENGTH);
        if (!bytewise) {
            free(chunk);
        }
    }
    free(one);
    r->pending = gcu_stream_pending(&r->s);
    while ((len = gcu_stream_finish(&r->s, &pkt)) != 0) {
        take_packet(r, data, size, pkt, len);
    }
    REQUIRE(gcu_stream_pending(&r->s) == 0);
}

static bool same(const run *a, const run *b)
{
    return a->count == b->count && a->frames_len == b->frames_len && memcmp(a->frames, b->frames, a->frames_len) == 0
        && a->pending == b->pending && a->s.packets == b->s.packets && a->s.skipped_bytes == b->s.skipped_bytes
        && a->s.garbage_runs == b->s.garbage_runs && a->s.crc_errors == b->s.crc_errors && a->s.bad_lengths == b->s.bad_lengths
        && a->s.incomplete == b->s.incomplete;
}

/* The packets of r are disjoint pieces of data, in order; with the skipped bytes they are all of it. */
static void conserved(const run *r, const uint8_t *data, size_t size)
{
    size_t pos = 0, off = 0, k;
    for (k = 0; k < r->count; k++) {
        const uint8_t *pkt = r->frames + off;
        size_t len = (size_t)pkt[GCU_LENGTH_OFFSET] | (size_t)pkt[GCU_LENGTH_OFFSET + 1] << 8;
        while (pos + len <= size && memcmp(data + pos, pkt, len) != 0) {
            pos++;
        }
        REQUIRE(pos + len <= size);
        pos += len;
        off += len;
    }
    REQUIRE(r->s.packets == r->count && r->frames_len + r->s.skipped_bytes == size);
}

static uint64_t next(uint64_t *x)
{
    *x ^= *x << 13;
    *x ^= *x >> 7;
    *x ^= *x << 17;
    return *x;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const size_t edges[] = {0, 1, 2, 3, 4, 5, 68, 69, 70, 71, 72, 73, 255, 256, 257, 258};
    size_t sizes[2][64];
    uint64_t seed = 0xcbf29ce484222325u;
    size_t i, k;
    run whole, bytewise, chunked[2];
    for (i = 0; i < size; i++) {
        seed = (seed ^ data[i]) * 0x100000001b3u;
    }
    seed |= 1u;
    for (i = 0; i < 64; i++) {
        sizes[0][i] = (size_t)(next(&seed) % 301u);
        sizes[1][i] = edges[next(&seed) % (sizeof edges / sizeof edges[0])];
    }
    feed(&whole, data, size, NULL, 0, false);
    conserved(&whole, data, size);
    feed(&bytewise, data, size, NULL, 0, true);
    REQUIRE(same(&whole, &bytewise));
    for (k = 0; k < 2; k++) {
        feed(&chunked[k], data, size, sizes[k], 64, false);
        REQUIRE(same(&whole, &chunked[k]));
        free(chunked[k].frames);
    }
    free(whole.frames);
    free(bytewise.frames);
    return 0;
}
