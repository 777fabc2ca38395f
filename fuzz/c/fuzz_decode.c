/*
 * libFuzzer target: gcu_decode on any bytes (clang -fsanitize=fuzzer,address,undefined;
 * `make fuzz-c`).
 *
 * A crash is: a sanitizer report (a read past the input, which libFuzzer hands over in a
 * heap buffer of exactly its size; undefined behaviour), or a broken promise of gcu.h:
 * - an accepted packet re-encodes to exactly the input bytes (decoding is lossless), into
 *   a buffer of exactly that size, and a buffer one byte smaller is GCU_ERR_BUFFER_TOO_SMALL;
 * - gcu_decode_host / gcu_decode_gcu agree with gcu_decode (the other direction is
 *   GCU_ERR_BAD_HEADER once the framing checks pass), and gcu_check_frame with both;
 * - every status is one of gcu.h's, with a name.
 * Mutations almost always break the CRC, which would keep the fuzzer at the framing
 * checks; so each input is also decoded with its CRC recomputed (when its length field
 * equals its size), which takes the fuzzer into the frames, the commands and the
 * parameter checks.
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

static void check(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    check(data, size);
    if (size >= GCU_MIN_LENGTH && size <= GCU_MAX_LENGTH
        && ((size_t)data[GCU_LENGTH_OFFSET] | (size_t)data[GCU_LENGTH_OFFSET + 1] << 8) == size) {
        uint8_t *fixed = malloc(size);
        uint16_t crc;
        REQUIRE(fixed != NULL);
        memcpy(fixed, data, size);
        crc = gcu_crc16(fixed, size - 2);
        fixed[size - 2] = (uint8_t)(crc >> 8);
        fixed[size - 1] = (uint8_t)(crc & 0xFFu);
        check(fixed, size);
        free(fixed);
    }
    return 0;
}

static void check(const uint8_t *data, size_t size)
{
    gcu_packet pkt;
    gcu_host_packet host;
    gcu_gcu_packet gcu;
    int rc = gcu_decode(data, size, &pkt);
    int frame = gcu_check_frame(data, size);
    int rc_host = gcu_decode_host(data, size, &host);
    int rc_gcu = gcu_decode_gcu(data, size, &gcu);

    REQUIRE(rc <= GCU_OK && rc >= GCU_ERR_BUFFER_TOO_SMALL && strcmp(gcu_error_kind(rc), "unknown_error") != 0);
    if (frame != GCU_OK) {
        REQUIRE(rc == frame && rc_host == frame && rc_gcu == frame);
        return;
    }
    REQUIRE(rc == GCU_OK || rc == GCU_ERR_BAD_PARAMS || rc == GCU_ERR_UNSUPPORTED_VERSION);
    if (data[0] == GCU_HOST_HEADER_0) {
        REQUIRE(rc_gcu == GCU_ERR_BAD_HEADER && (rc_host == rc || rc_host == GCU_ERR_UNSUPPORTED_VERSION));
    } else {
        REQUIRE(rc_host == GCU_ERR_BAD_HEADER && (rc_gcu == rc || rc_gcu == GCU_ERR_UNSUPPORTED_VERSION));
    }
    if (rc == GCU_OK) {
        uint8_t *out = malloc(size);
        REQUIRE(out != NULL);
        REQUIRE(pkt.direction == (data[0] == GCU_HOST_HEADER_0 ? GCU_DIRECTION_HOST : GCU_DIRECTION_GCU));
        REQUIRE(gcu_encode(&pkt, out, size) == (int)size && memcmp(out, data, size) == 0);
        REQUIRE(gcu_encode(&pkt, out, size - 1) == GCU_ERR_BUFFER_TOO_SMALL);
        free(out);
    }
}
