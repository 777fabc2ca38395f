/* The JSON reader and writer of json.h. */
#include "json.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DEPTH 500

typedef struct {
    const char *p;
    const char *end;
    int depth;
} reader;

static void skip_ws(reader *r)
{
    while (r->p < r->end && (*r->p == ' ' || *r->p == '\t' || *r->p == '\n' || *r->p == '\r')) {
        r->p++;
    }
}

static bool literal(reader *r, const char *word)
{
    size_t n = strlen(word);
    if ((size_t)(r->end - r->p) < n || memcmp(r->p, word, n) != 0) {
        return false;
    }
    r->p += n;
    return true;
}

static bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?  and  NaN, Infinity, -Infinity */
static bool parse_number(reader *r, json_value *out)
{
    const char *start = r->p;
    bool negative = false, is_float = false, big = false;
    uint64_t magnitude = 0;
    if (r->p < r->end && *r->p == '-') {
        negative = true;
        r->p++;
        if (literal(r, "Infinity")) {
            out->type = JSON_FLOAT;
            return true;
        }
    }
    if (r->p >= r->end || !is_digit(*r->p)) {
        r->p = start;
        return false;
    }
    if (*r->p == '0') {
        r->p++;
    } else {
        while (r->p < r->end && is_digit(*r->p)) {
            unsigned digit = (unsigned)(*r->p - '0');
            if (magnitude > (UINT64_MAX - digit) / 10u) {
                big = true;
            } else {
                magnitude = magnitude * 10u + digit;
            }
            r->p++;
        }
    }
    if (r->p < r->end && *r->p == '.') {
        r->p++;
        if (r->p >= r->end || !is_digit(*r->p)) {
            return false;
        }
        while (r->p < r->end && is_digit(*r->p)) {
            r->p++;
        }
        is_float = true;
    }
    if (r->p < r->end && (*r->p == 'e' || *r->p == 'E')) {
        r->p++;
        if (r->p < r->end && (*r->p == '+' || *r->p == '-')) {
            r->p++;
        }
        if (r->p >= r->end || !is_digit(*r->p)) {
            return false;
        }
        while (r->p < r->end && is_digit(*r->p)) {
            r->p++;
        }
        is_float = true;
    }
    if (is_float) {
        out->type = JSON_FLOAT;
        return true;
    }
    out->type = JSON_INT;
    if (!negative && magnitude > (uint64_t)INT64_MAX) {
        big = true;
    }
    if (negative && magnitude > (uint64_t)INT64_MAX + 1u) {
        big = true;
    }
    out->big = big;
    if (big) {
        out->integer = negative ? INT64_MIN : INT64_MAX; /* saturated: only its sign is meaningful */
    } else {
        out->integer = negative ? (magnitude == (uint64_t)INT64_MAX + 1u ? INT64_MIN : -(int64_t)magnitude) : (int64_t)magnitude;
    }
    return true;
}

static int hex_digit(char c)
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

static bool read_u4(reader *r, unsigned *out)
{
    int i;
    unsigned v = 0;
    if (r->end - r->p < 4) {
        return false;
    }
    for (i = 0; i < 4; i++) {
        int d = hex_digit(r->p[i]);
        if (d < 0) {
            return false;
        }
        v = v * 16u + (unsigned)d;
    }
    r->p += 4;
    *out = v;
    return true;
}

typedef struct {
    char *data;
    size_t len;
    size_t cap;
} bytes_buf;

static bool put_byte(bytes_buf *b, unsigned c)
{
    if (b->len + 1 >= b->cap) {
        size_t cap = b->cap ? b->cap * 2 : 32;
        char *data = realloc(b->data, cap);
        if (data == NULL) {
            return false;
        }
        b->data = data;
        b->cap = cap;
    }
    b->data[b->len++] = (char)(unsigned char)c;
    return true;
}

/* A code point as UTF-8 (lone surrogates too, as Python keeps them). */
static bool put_utf8(bytes_buf *b, unsigned cp)
{
    if (cp < 0x80u) {
        return put_byte(b, cp);
    }
    if (cp < 0x800u) {
        return put_byte(b, 0xC0u | (cp >> 6)) && put_byte(b, 0x80u | (cp & 0x3Fu));
    }
    if (cp < 0x10000u) {
        return put_byte(b, 0xE0u | (cp >> 12)) && put_byte(b, 0x80u | ((cp >> 6) & 0x3Fu)) && put_byte(b, 0x80u | (cp & 0x3Fu));
    }
    return put_byte(b, 0xF0u | (cp >> 18)) && put_byte(b, 0x80u | ((cp >> 12) & 0x3Fu)) && put_byte(b, 0x80u | ((cp >> 6) & 0x3Fu))
        && put_byte(b, 0x80u | (cp & 0x3Fu));
}

static bool parse_string(reader *r, char **out, size_t *out_len)
{
    bytes_buf b = {NULL, 0, 0};
    if (r->p >= r->end || *r->p != '"') {
        return false;
    }
    r->p++;
    for (;;) {
        unsigned char c;
        if (r->p >= r->end) {
            goto fail;
        }
        c = (unsigned char)*r->p++;
        if (c == '"') {
            break;
        }
        if (c < 0x20u) {
            goto fail; /* control characters are not allowed in strings (json strict mode) */
        }
        if (c != '\\') {
            if (!put_byte(&b, c)) {
                goto fail;
            }
            continue;
        }
        if (r->p >= r->end) {
            goto fail;
        }
        c = (unsigned char)*r->p++;
        switch (c) {
        case '"':
        case '\\':
        case '/':
            if (!put_byte(&b, c)) {
                goto fail;
            }
            break;
        case 'b':
            if (!put_byte(&b, '\b')) {
                goto fail;
            }
            break;
        case 'f':
            if (!put_byte(&b, '\f')) {
                goto fail;
            }
            break;
        case 'n':
            if (!put_byte(&b, '\n')) {
                goto fail;
            }
            break;
        case 'r':
            if (!put_byte(&b, '\r')) {
                goto fail;
            }
            break;
        case 't':
            if (!put_byte(&b, '\t')) {
                goto fail;
            }
            break;
        case 'u': {
            unsigned cp, low;
            if (!read_u4(r, &cp)) {
                goto fail;
            }
            if (cp >= 0xD800u && cp <= 0xDBFFu && r->end - r->p >= 6 && r->p[0] == '\\' && r->p[1] == 'u') {
                reader peek = *r;
                peek.p += 2;
                if (read_u4(&peek, &low) && low >= 0xDC00u && low <= 0xDFFFu) {
                    cp = 0x10000u + ((cp - 0xD800u) << 10) + (low - 0xDC00u);
                    r->p = peek.p;
                }
            }
            if (!put_utf8(&b, cp)) {
                goto fail;
            }
            break;
        }
        default:
            goto fail;
        }
    }
    if (!put_byte(&b, 0)) {
        goto fail;
    }
    *out = b.data;
    *out_len = b.len - 1;
    return true;
fail:
    free(b.data);
    return false;
}

static bool parse_value(reader *r, json_value *out);

static bool parse_array(reader *r, json_value *out)
{
    size_t cap = 0;
    r->p++; /* [ */
    out->type = JSON_ARRAY;
    skip_ws(r);
    if (r->p < r->end && *r->p == ']') {
        r->p++;
        return true;
    }
    for (;;) {
        if (out->length == cap) {
            size_t ncap = cap ? cap * 2 : 4;
            json_value *items = realloc(out->items, ncap * sizeof *items);
            if (items == NULL) {
                return false;
            }
            out->items = items;
            cap = ncap;
        }
        memset(&out->items[out->length], 0, sizeof out->items[0]);
        out->length++;
        if (!parse_value(r, &out->items[out->length - 1])) {
            return false;
        }
        skip_ws(r);
        if (r->p < r->end && *r->p == ',') {
            r->p++;
            continue;
        }
        if (r->p < r->end && *r->p == ']') {
            r->p++;
            return true;
        }
        return false;
    }
}

static bool parse_object(reader *r, json_value *out)
{
    size_t cap = 0;
    r->p++; /* { */
    out->type = JSON_OBJECT;
    skip_ws(r);
    if (r->p < r->end && *r->p == '}') {
        r->p++;
        return true;
    }
    for (;;) {
        json_member *m;
        skip_ws(r);
        if (out->length == cap) {
            size_t ncap = cap ? cap * 2 : 8;
            json_member *members = realloc(out->members, ncap * sizeof *members);
            if (members == NULL) {
                return false;
            }
            out->members = members;
            cap = ncap;
        }
        m = &out->members[out->length];
        memset(m, 0, sizeof *m);
        out->length++;
        if (!parse_string(r, &m->key, &m->key_length)) {
            return false;
        }
        skip_ws(r);
        if (r->p >= r->end || *r->p != ':') {
            return false;
        }
        r->p++;
        if (!parse_value(r, &m->value)) {
            return false;
        }
        skip_ws(r);
        if (r->p < r->end && *r->p == ',') {
            r->p++;
            continue;
        }
        if (r->p < r->end && *r->p == '}') {
            r->p++;
            return true;
        }
        return false;
    }
}

static bool parse_value(reader *r, json_value *out)
{
    bool ok;
    skip_ws(r);
    if (r->p >= r->end) {
        return false;
    }
    if (++r->depth > MAX_DEPTH) {
        return false;
    }
    switch (*r->p) {
    case '{':
        ok = parse_object(r, out);
        break;
    case '[':
        ok = parse_array(r, out);
        break;
    case '"':
        out->type = JSON_STRING;
        ok = parse_string(r, &out->string, &out->length);
        break;
    case 'n':
        out->type = JSON_NULL;
        ok = literal(r, "null");
        break;
    case 't':
        out->type = JSON_BOOL;
        out->boolean = true;
        ok = literal(r, "true");
        break;
    case 'f':
        out->type = JSON_BOOL;
        ok = literal(r, "false");
        break;
    case 'N':
        out->type = JSON_FLOAT;
        ok = literal(r, "NaN");
        break;
    case 'I':
        out->type = JSON_FLOAT;
        ok = literal(r, "Infinity");
        break;
    default:
        ok = parse_number(r, out);
        break;
    }
    r->depth--;
    return ok;
}

bool json_parse(const char *text, size_t len, json_value *out)
{
    reader r;
    json_value v;
    r.p = text;
    r.end = text + len;
    r.depth = 0;
    memset(&v, 0, sizeof v);
    if (!parse_value(&r, &v)) {
        json_free(&v);
        return false;
    }
    skip_ws(&r);
    if (r.p != r.end) {
        json_free(&v);
        return false;
    }
    *out = v;
    return true;
}

void json_free(json_value *v)
{
    size_t i;
    if (v == NULL) {
        return;
    }
    if (v->type == JSON_ARRAY) {
        for (i = 0; i < v->length; i++) {
            json_free(&v->items[i]);
        }
    }
    if (v->type == JSON_OBJECT) {
        for (i = 0; i < v->length; i++) {
            free(v->members[i].key);
            json_free(&v->members[i].value);
        }
    }
    free(v->items);
    free(v->members);
    free(v->string);
    memset(v, 0, sizeof *v);
}

bool json_equals(const char *data, size_t len, const char *s)
{
    return data != NULL && strlen(s) == len && memcmp(data, s, len) == 0;
}

const json_value *json_get(const json_value *obj, const char *key)
{
    size_t i;
    if (obj == NULL || obj->type != JSON_OBJECT) {
        return NULL;
    }
    for (i = obj->length; i > 0; i--) {
        if (json_equals(obj->members[i - 1].key, obj->members[i - 1].key_length, key)) {
            return &obj->members[i - 1].value;
        }
    }
    return NULL;
}

static void out_bytes(json_out *o, const char *s, size_t n)
{
    if (o->failed) {
        return;
    }
    if (o->len + n + 1 > o->cap) {
        size_t cap = o->cap ? o->cap : 256;
        char *data;
        while (cap < o->len + n + 1) {
            cap *= 2;
        }
        data = realloc(o->data, cap);
        if (data == NULL) {
            o->failed = true;
            return;
        }
        o->data = data;
        o->cap = cap;
    }
    memcpy(o->data + o->len, s, n);
    o->len += n;
    o->data[o->len] = '\0';
}

void json_out_raw(json_out *o, const char *s)
{
    out_bytes(o, s, strlen(s));
}

void json_out_string(json_out *o, const char *s, size_t len)
{
    size_t i;
    out_bytes(o, "\"", 1);
    for (i = 0; i < len; i++) {
        unsigned char c = (unsigned char)s[i];
        char esc[8];
        if (c == '"' || c == '\\') {
            esc[0] = '\\';
            esc[1] = (char)c;
            out_bytes(o, esc, 2);
        } else if (c < 0x20u || c >= 0x7Fu) {
            /* control bytes escaped; non-ASCII bytes (only ever echoed from a request) as '?' */
            if (c >= 0x7Fu) {
                out_bytes(o, "?", 1);
            } else {
                snprintf(esc, sizeof esc, "\\u%04x", (unsigned)c);
                out_bytes(o, esc, 6);
            }
        } else {
            out_bytes(o, (const char *)&s[i], 1);
        }
    }
    out_bytes(o, "\"", 1);
}

void json_out_int(json_out *o, int64_t v)
{
    char text[32];
    snprintf(text, sizeof text, "%" PRId64, v);
    json_out_raw(o, text);
}

void json_out_hex(json_out *o, const uint8_t *data, size_t len)
{
    static const char digits[] = "0123456789abcdef";
    size_t i;
    out_bytes(o, "\"", 1);
    for (i = 0; i < len; i++) {
        char pair[2];
        pair[0] = digits[data[i] >> 4];
        pair[1] = digits[data[i] & 0x0Fu];
        out_bytes(o, pair, 2);
    }
    out_bytes(o, "\"", 1);
}

void json_out_free(json_out *o)
{
    free(o->data);
    o->data = NULL;
    o->len = o->cap = 0;
    o->failed = false;
}
