/*
 * The C stream parser with every counter visible, for tests/c/test_c_stream_matches_python.py
 * (the conformance driver's stream op reports only skipped_bytes and crc_errors).
 *
 * Each input line is `HEX [N,N,...]`: the data and the chunk sizes to feed it in (what
 * they leave is fed as one last chunk). Each chunk is fed from its own malloc'd buffer
 * of exactly its size, freed before the next, so that the sanitizers catch a parser
 * that keeps a pointer into the caller's data. The answer line is
 * `FRAMES packets skipped_bytes garbage_runs crc_errors bad_lengths incomplete pending`
 * with FRAMES the packets' hex joined by '/' ('-' for none) and `pending` the bytes
 * held after the last chunk, before gcu_stream_finish().
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gcu.h"

static int nibble(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

static size_t frames;

static void emit(const uint8_t *pkt, size_t len)
{
    size_t i;
    if (frames++ > 0) {
        putchar('/');
    }
    for (i = 0; i < len; i++) {
        printf("%02x", pkt[i]);
    }
}

static void run(const char *line, size_t n)
{
    uint8_t *data = malloc(n / 2 + 1);
    size_t count = 0, i = 0, pos = 0, pending;
    gcu_stream s;
    const uint8_t *pkt;
    size_t len;
    if (data == NULL) {
        exit(2);
    }
    while (i + 1 < n && nibble(line[i]) >= 0 && nibble(line[i + 1]) >= 0) {
        data[count++] = (uint8_t)(nibble(line[i]) << 4 | nibble(line[i + 1]));
        i += 2;
    }
    gcu_stream_init(&s);
    frames = 0;
    for (;;) {
        size_t take = count - pos, size;
        uint8_t *chunk;
        const uint8_t *p;
        bool last = true;
        while (i < n && (line[i] == ' ' || line[i] == ',')) {
            i++;
        }
        if (i < n && line[i] >= '0' && line[i] <= '9') {
            size_t k = (size_t)strtoul(line + i, NULL, 10);
            while (i < n && line[i] >= '0' && line[i] <= '9') {
                i++;
            }
            take = k < take ? k : take;
            last = false;
        }
        chunk = malloc(take ? take : 1);
        if (chunk == NULL) {
            exit(2);
        }
        memcpy(chunk, data + pos, take);
        pos += take;
        size = take;
        p = chunk;
        while ((len = gcu_stream_next(&s, &p, &take, &pkt)) != 0) {
            emit(pkt, len);
        }
        if (take != 0 || p != chunk + size) {
            printf("?"); /* every byte must be taken */
        }
        free(chunk);
        if (last) {
            break;
        }
    }
    pending = gcu_stream_pending(&s);
    while ((len = gcu_stream_finish(&s, &pkt)) != 0) {
        emit(pkt, len);
    }
    if (frames == 0) {
        putchar('-');
    }
    printf(" %lu %lu %lu %lu %lu %lu %lu\n", (unsigned long)s.packets, (unsigned long)s.skipped_bytes, (unsigned long)s.garbage_runs,
           (unsigned long)s.crc_errors, (unsigned long)s.bad_lengths, (unsigned long)s.incomplete, (unsigned long)pending);
    free(data);
}

int main(void)
{
    static char line[1 << 20];
    while (fgets(line, sizeof line, stdin) != NULL) {
        size_t n = strlen(line);
        while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) {
            n--;
        }
        run(line, n);
    }
    return 0;
}
