/*
 * A small JSON reader and writer for the C conformance driver (not part of the codec).
 *
 * It reads JSON as Python's json.loads does, because the driver must answer
 * exactly as the Python driver: integers and floats stay distinct (1 and 1.0
 * are different requests), integers of any size are accepted (those beyond
 * int64 are flagged `big`), NaN / Infinity / -Infinity are floats, duplicate
 * object keys keep the last value, strings decode every escape and may hold
 * NUL bytes (hence explicit lengths).
 */
#ifndef GCU_DRIVER_JSON_H
#define GCU_DRIVER_JSON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef enum { JSON_NULL, JSON_BOOL, JSON_INT, JSON_FLOAT, JSON_STRING, JSON_ARRAY, JSON_OBJECT } json_type;

typedef struct json_value json_value;
typedef struct json_member json_member;

struct json_value {
    json_type type;
    bool boolean;        /* JSON_BOOL */
    int64_t integer;     /* JSON_INT, when !big */
    bool big;            /* JSON_INT outside int64: outside every range the driver checks (integer: INT64_MIN or INT64_MAX, by sign) */
    char *string;        /* JSON_STRING: NUL-terminated, but may hold NUL bytes */
    size_t length;       /* JSON_STRING: bytes; JSON_ARRAY / JSON_OBJECT: elements */
    json_value *items;   /* JSON_ARRAY */
    json_member *members; /* JSON_OBJECT, in document order */
};

struct json_member {
    char *key;
    size_t key_length;
    json_value value;
};

/* Parse text[0..len-1] as one JSON value; false (and *out untouched) on any syntax error. */
bool json_parse(const char *text, size_t len, json_value *out);
void json_free(json_value *v);

/* The value of `key` in an object (the last one if repeated), or NULL. */
const json_value *json_get(const json_value *obj, const char *key);

/* True when a string value or key equals the C string `s`. */
bool json_equals(const char *data, size_t len, const char *s);

/* A growable output buffer. */
typedef struct {
    char *data;
    size_t len;
    size_t cap;
    bool failed; /* out of memory */
} json_out;

void json_out_raw(json_out *o, const char *s);
void json_out_string(json_out *o, const char *s, size_t len);
void json_out_int(json_out *o, int64_t v);
void json_out_hex(json_out *o, const uint8_t *data, size_t len);
void json_out_free(json_out *o);

#endif
