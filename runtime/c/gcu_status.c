/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * The status codes of gcu.h by name (gcu_error_kind, the words of the conformance
 * contract) and as messages (gcu_strerror).
 */
#include "gcu.h"

/* A macro's value as a string literal: TEXT(GCU_MIN_LENGTH) is "72" when gcu.h defines it as 72. */
#define TEXT_OF(x) #x
#define TEXT(x) TEXT_OF(x)

const char *gcu_error_kind(int code)
{
    switch (code) {
    case GCU_OK:
        return "ok";
    case GCU_ERR_TRUNCATED:
        return "truncated";
    case GCU_ERR_BAD_HEADER:
        return "bad_header";
    case GCU_ERR_BAD_LENGTH:
        return "bad_length";
    case GCU_ERR_BAD_CRC:
        return "bad_crc";
    case GCU_ERR_UNSUPPORTED_VERSION:
        return "unsupported_version";
    case GCU_ERR_BAD_PARAMS:
        return "bad_params";
    case GCU_ERR_INVALID_VALUE:
        return "invalid_value";
    case GCU_ERR_BUFFER_TOO_SMALL:
        return "buffer_too_small";
    default:
        return "unknown_error";
    }
}

const char *gcu_strerror(int code)
{
    switch (code) {
    case GCU_OK:
        return "no error";
    case GCU_ERR_TRUNCATED:
        return "truncated: fewer bytes than the packet needs";
    case GCU_ERR_BAD_HEADER:
        return "bad header: not a packet of the expected direction";
    case GCU_ERR_BAD_LENGTH:
        return "bad length: the length field is outside [" TEXT(GCU_MIN_LENGTH) ", " TEXT(GCU_MAX_LENGTH) "] or below the bytes given";
    case GCU_ERR_BAD_CRC:
        return "bad CRC: the packet's CRC does not match its bytes";
    case GCU_ERR_UNSUPPORTED_VERSION:
        return "unsupported protocol version";
    case GCU_ERR_BAD_PARAMS:
        return "bad parameters: the parameters or execution state do not fit the order";
    case GCU_ERR_INVALID_VALUE:
        return "invalid value: a field or argument is outside its range";
    case GCU_ERR_BUFFER_TOO_SMALL:
        return "buffer too small for the packet";
    default:
        return "unknown error code";
    }
}

