/* Copied from runtime/python/xfgcu/_accel.c by generator/ (make generate). Edit that file, not this copy. */
/* xfgcu._accel: the C decoder behind xfgcu.decode, optional, for the common case only.
 *
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * xfgcu.codec uses it when it was built (make builds it in place; pip builds it where a C
 * compiler is, and installs the package without it where none is) and decodes in pure Python
 * otherwise, or when XFGCU_PURE_PYTHON is set. It knows nothing of the protocol: xfgcu.codec
 * gives it, once at import, what the generated modules say (the header bytes, the length
 * limits and offsets, the CRC's table, init and xor-out, each frame's struct format, field
 * names and typed conversions, the packet classes and the functions that decode a command's
 * parameters).
 *
 * It decodes one case: a bytes object holding one good packet of the newest version. It
 * makes the very objects the pure-Python decoder makes: instances of the same classes, made
 * without __init__ (object.__new__, as the pure-Python decoder does), every slot set, the
 * same typed values (enum members from the same tables, bitfields by int.__new__, a
 * command's parameters by the same generated function). For anything else (a bytearray or
 * memoryview, another version, an order the spec does not define, any check that fails) it
 * calls the pure-Python decoder, which decodes or raises exactly as it does without this
 * module. tests/test_accel.py checks that the two give equal packets, with values of the same
 * types, or the same error, on every conformance vector, on mutants and on random bytes.
 */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>
#include <string.h>

#if PY_VERSION_HEX >= 0x030C0000
#define MEMBER_OBJECT_EX Py_T_OBJECT_EX
#define MEMBER_READONLY Py_READONLY
#else
#include <structmember.h>
#define MEMBER_OBJECT_EX T_OBJECT_EX
#define MEMBER_READONLY READONLY
#endif

enum { KIND_UNSIGNED, KIND_SIGNED, KIND_BYTES };
enum { CONV_NONE, CONV_TABLE, CONV_MAP, CONV_CALL };

#define MAX_FIELDS 64
#define MAX_PACKET 65535

typedef struct {
    Py_ssize_t at;        /* the field's first byte in the packet */
    Py_ssize_t size;      /* 1, 2 or 4 bytes for an integer; any for bytes */
    int kind;             /* KIND_* */
    int conv;             /* CONV_*: the raw value as it is, an item of a table or of a mapping, or
                             int.__new__(cls, raw) */
    PyObject *conv_obj;   /* the table (a tuple of one item per raw value), the mapping or the class; owned */
    Py_ssize_t slot;      /* where the instance keeps the field (its member descriptor's offset) */
} Field;

typedef struct {
    PyTypeObject *cls;    /* owned */
    Py_ssize_t nfields;
    Field fields[MAX_FIELDS];
} Frame;

typedef struct {
    PyTypeObject *cls;    /* the packet class; owned */
    Py_ssize_t main_slot, sub_slot, payload_slot, version_slot;
    Frame main, sub;
} Direction;

typedef struct {
    PyObject_HEAD
    vectorcallfunc vectorcall;
    PyObject *fallback;       /* the pure-Python decoder */
    PyObject *int_new;        /* int.__new__ */
    PyObject *version_obj;    /* the version byte, as the int the packets hold */
    PyObject *payload_at_obj; /* payload_offset, as an int */
    PyObject *parameterless;  /* host: a tuple, per order, of the shared command (or None) */
    PyObject *unpack_at;      /* host: a tuple, per order, of its parameters' decoder (or None) */
    PyObject *from_payload;   /* GCU: Feedback.from_payload(order, payload) */
    uint16_t crc_table[256];
    uint16_t crc_init, crc_xor_out;
    Py_ssize_t min_length, max_length, length_offset, version_offset, order_offset, payload_offset;
    Py_ssize_t sub_start, sub_end;
    unsigned char host_header[2], gcu_header[2], version;
    Direction host, gcu;
} Decoder;

/* ---- decoding -------------------------------------------------------------------------- */

static PyObject *
call_fallback(Decoder *self, PyObject *const *args, size_t nargsf, PyObject *kwnames)
{
    return PyObject_Vectorcall(self->fallback, args, nargsf, kwnames);
}

static inline void
set_slot(PyObject *obj, Py_ssize_t slot, PyObject *value)
{
    /* the slot of a fresh instance is NULL: nothing to release. The offset is the member
     * descriptor's, so aligned; memcpy says so without a cast (one store when compiled). */
    memcpy((char *)obj + slot, &value, sizeof value);
}

static PyObject *
field_value(Decoder *self, const Field *f, const unsigned char *p)
{
    const unsigned char *b = p + f->at;
    PyObject *raw;
    if (f->kind == KIND_BYTES)
        return PyBytes_FromStringAndSize((const char *)b, f->size);
    uint32_t u = b[0];
    if (f->size >= 2)
        u |= (uint32_t)b[1] << 8;
    if (f->size == 4)
        u |= (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
    if (f->conv == CONV_TABLE) {
        /* the table has an item for every raw value of the field's size (checked when made) */
        PyObject *item = PyTuple_GET_ITEM(f->conv_obj, u);
        Py_INCREF(item);
        return item;
    }
    if (f->kind == KIND_SIGNED) {
        long s = f->size == 1 ? (long)(int8_t)u : f->size == 2 ? (long)(int16_t)u : (long)(int32_t)u;
        raw = PyLong_FromLong(s);
    } else {
        raw = PyLong_FromUnsignedLong(u);
    }
    if (raw == NULL || f->conv == CONV_NONE)
        return raw;
    if (f->conv == CONV_MAP) {
        /* mapping[raw]: a dict's item, or what its __missing__ gives (an open enum's pseudo-member) */
        PyObject *item = PyDict_GetItemWithError(f->conv_obj, raw);
        if (item != NULL)
            Py_INCREF(item);
        else if (!PyErr_Occurred())
            item = PyObject_GetItem(f->conv_obj, raw);
        Py_DECREF(raw);
        return item;
    }
    PyObject *args[2] = {f->conv_obj, raw};
    PyObject *typed = PyObject_Vectorcall(self->int_new, args, 2, NULL);
    Py_DECREF(raw);
    return typed;
}

static PyObject *
make_frame(Decoder *self, const Frame *fr, const unsigned char *p)
{
    PyObject *obj = fr->cls->tp_alloc(fr->cls, 0);
    if (obj == NULL)
        return NULL;
    for (Py_ssize_t i = 0; i < fr->nfields; i++) {
        PyObject *value = field_value(self, &fr->fields[i], p);
        if (value == NULL) {
            Py_DECREF(obj);
            return NULL;
        }
        set_slot(obj, fr->fields[i].slot, value);
    }
    return obj;
}

static PyObject *
decode_good(Decoder *self, const Direction *d, PyObject *data, const unsigned char *p, Py_ssize_t n)
{
    unsigned order = p[self->order_offset];
    PyObject *payload = NULL;
    if (d == &self->host) {
        if (n == self->min_length) {
            PyObject *shared = PyTuple_GET_ITEM(self->parameterless, order);
            if (shared != Py_None)
                payload = Py_NewRef(shared);
        }
        if (payload == NULL) {
            PyObject *unpack = PyTuple_GET_ITEM(self->unpack_at, order);
            if (unpack == Py_None) /* an order the spec does not define: UnknownCommand */
                return call_fallback(self, &data, 1, NULL);
            PyObject *size = PyLong_FromSsize_t(n - self->min_length);
            if (size == NULL)
                return NULL;
            PyObject *args[3] = {data, self->payload_at_obj, size};
            payload = PyObject_Vectorcall(unpack, args, 3, NULL);
            Py_DECREF(size);
        }
    } else {
        PyObject *bytes = PyBytes_FromStringAndSize((const char *)p + self->payload_offset,
                                                    n - 2 - self->payload_offset);
        if (bytes == NULL)
            return NULL;
        PyObject *args[2] = {PyLong_FromLong((long)order), bytes}; /* a cached small int */
        payload = args[0] ? PyObject_Vectorcall(self->from_payload, args, 2, NULL) : NULL;
        Py_XDECREF(args[0]);
        Py_DECREF(bytes);
    }
    if (payload == NULL) /* the parameters' decoder raised: bad_params, as without this module */
        return NULL;

    int has_sub = 0;
    for (Py_ssize_t i = self->sub_start; i < self->sub_end && !has_sub; i++)
        has_sub = p[i] != 0;
    PyObject *main = make_frame(self, &d->main, p);
    PyObject *sub = main == NULL ? NULL : has_sub ? make_frame(self, &d->sub, p) : Py_NewRef(Py_None);
    PyObject *packet = sub == NULL ? NULL : d->cls->tp_alloc(d->cls, 0);
    if (packet == NULL) {
        Py_XDECREF(main);
        Py_XDECREF(sub);
        Py_DECREF(payload);
        return NULL;
    }
    set_slot(packet, d->main_slot, main);
    set_slot(packet, d->sub_slot, sub);
    set_slot(packet, d->payload_slot, payload);
    set_slot(packet, d->version_slot, Py_NewRef(self->version_obj));
    return packet;
}

static PyObject *
decoder_vectorcall(PyObject *callable, PyObject *const *args, size_t nargsf, PyObject *kwnames)
{
    Decoder *self = (Decoder *)callable;
    if (PyVectorcall_NARGS(nargsf) != 1 || kwnames != NULL || !PyBytes_CheckExact(args[0]))
        return call_fallback(self, args, nargsf, kwnames);
    PyObject *data = args[0];
    const unsigned char *p = (const unsigned char *)PyBytes_AS_STRING(data);
    Py_ssize_t n = PyBytes_GET_SIZE(data);
    if (n < self->min_length || n > self->max_length ||
        (p[self->length_offset] | p[self->length_offset + 1] << 8) != n ||
        p[self->version_offset] != self->version)
        return call_fallback(self, args, nargsf, kwnames);
    const Direction *d;
    if (p[0] == self->host_header[0] && p[1] == self->host_header[1])
        d = &self->host;
    else if (p[0] == self->gcu_header[0] && p[1] == self->gcu_header[1])
        d = &self->gcu;
    else
        return call_fallback(self, args, nargsf, kwnames);
    uint16_t crc = self->crc_init;
    for (Py_ssize_t i = 0; i < n - 2; i++)
        crc = (uint16_t)(crc << 8) ^ self->crc_table[(crc >> 8) ^ p[i]];
    if ((crc ^ self->crc_xor_out) != (p[n - 2] << 8 | p[n - 1])) /* the CRC, high byte first */
        return call_fallback(self, args, nargsf, kwnames);
    return decode_good(self, d, data, p, n);
}

/* ---- the layout, checked once ------------------------------------------------------------ */

/* The offset of slot `name` of `cls`, after checking that it is a writable object slot of
 * that very class; -1 with an exception set otherwise. */
static Py_ssize_t
slot_offset(PyTypeObject *cls, PyObject *name)
{
    PyObject *descr = PyDict_GetItemWithError(cls->tp_dict, name);
    if (descr == NULL) {
        if (!PyErr_Occurred())
            PyErr_Format(PyExc_ValueError, "%s has no slot %R", cls->tp_name, name);
        return -1;
    }
    if (!Py_IS_TYPE(descr, &PyMemberDescr_Type) ||
        ((PyDescrObject *)descr)->d_type != cls) {
        PyErr_Format(PyExc_ValueError, "%s.%U is not a slot of its own", cls->tp_name, name);
        return -1;
    }
    PyMemberDef *m = ((PyMemberDescrObject *)descr)->d_member;
    if (m->type != MEMBER_OBJECT_EX || (m->flags & MEMBER_READONLY) || m->offset <= 0 ||
        m->offset + (Py_ssize_t)sizeof(PyObject *) > cls->tp_basicsize) {
        PyErr_Format(PyExc_ValueError, "%s.%U is not a writable object slot", cls->tp_name, name);
        return -1;
    }
    return m->offset;
}

/* Check that `names` (a tuple of str) are every slot of `cls`, each once. */
static int
covers_slots(PyTypeObject *cls, PyObject *names)
{
    PyObject *slots = PyObject_GetAttrString((PyObject *)cls, "__slots__");
    if (slots == NULL)
        return -1;
    PyObject *want = PySequence_Tuple(slots);
    Py_DECREF(slots);
    if (want == NULL)
        return -1;
    int ok = PyTuple_GET_SIZE(want) == PyTuple_GET_SIZE(names);
    for (Py_ssize_t i = 0; ok && i < PyTuple_GET_SIZE(want); i++) {
        int found = PySequence_Contains(names, PyTuple_GET_ITEM(want, i));
        if (found < 0) {
            Py_DECREF(want);
            return -1;
        }
        ok = found;
    }
    Py_DECREF(want);
    if (!ok) {
        PyErr_Format(PyExc_ValueError, "the layout of %s does not name each of its __slots__ once",
                     cls->tp_name);
        return -1;
    }
    return 0;
}

static int
parse_class(PyObject *obj, PyTypeObject **out)
{
    if (!PyType_Check(obj) || ((PyTypeObject *)obj)->tp_itemsize != 0) {
        PyErr_SetString(PyExc_TypeError, "expected a class with slots");
        return -1;
    }
    *out = (PyTypeObject *)Py_NewRef(obj);
    return 0;
}

/* frame: (cls, offset, struct format "<...", ((name, conversion), ...)); conversion: None, a
 * tuple (a table with an item per raw value), a dict (its item, or its __missing__) or a
 * class (int.__new__(cls, raw)). */
static int
parse_frame(Frame *fr, PyObject *spec, Py_ssize_t min_length)
{
    PyObject *cls, *fields;
    Py_ssize_t at;
    const char *format;
    if (!PyArg_ParseTuple(spec, "OnsO!;frame: (class, offset, format, fields)", &cls, &at, &format,
                          &PyTuple_Type, &fields))
        return -1;
    if (parse_class(cls, &fr->cls) < 0)
        return -1;
    if (at < 0) {
        PyErr_SetString(PyExc_ValueError, "frame: a negative offset");
        return -1;
    }
    if (*format++ != '<') {
        PyErr_SetString(PyExc_ValueError, "frame format: little-endian ('<') only");
        return -1;
    }
    Py_ssize_t nfields = PyTuple_GET_SIZE(fields);
    if (nfields > MAX_FIELDS) {
        PyErr_SetString(PyExc_ValueError, "frame: too many fields");
        return -1;
    }
    PyObject *names = PyTuple_New(nfields);
    if (names == NULL)
        return -1;
    Py_ssize_t i = 0;
    while (*format) {
        /* [count]code, as struct reads it: "6s" is 6 bytes, "s" one, "3h" three fields */
        Py_ssize_t count = 1;
        if (*format >= '0' && *format <= '9') {
            count = 0;
            while (*format >= '0' && *format <= '9' && count < MAX_PACKET)
                count = count * 10 + (*format++ - '0');
        }
        char code = *format++;
        Py_ssize_t size = code == 's' ? count
                          : code == 'b' || code == 'B' ? 1
                          : code == 'h' || code == 'H' ? 2
                          : code == 'i' || code == 'I' ? 4 : 0;
        Py_ssize_t repeat = code == 's' ? 1 : count;
        if (size == 0) {
            PyErr_Format(PyExc_ValueError, "frame format: unsupported code '%c' or size 0", code ? code : '?');
            goto fail;
        }
        for (Py_ssize_t r = 0; r < repeat; r++, i++) {
            if (i >= nfields) {
                PyErr_SetString(PyExc_ValueError, "frame: the format has more fields than the layout");
                goto fail;
            }
            Field *f = &fr->fields[i];
            PyObject *name, *conv;
            if (!PyArg_ParseTuple(PyTuple_GET_ITEM(fields, i), "UO;field: (name, conversion)", &name,
                                  &conv))
                goto fail;
            PyTuple_SET_ITEM(names, i, Py_NewRef(name));
            f->at = at;
            f->size = size;
            f->kind = code == 's' ? KIND_BYTES : (code == 'b' || code == 'h' || code == 'i') ? KIND_SIGNED
                                                                                           : KIND_UNSIGNED;
            at += size;
            if (at > min_length) {
                PyErr_SetString(PyExc_ValueError, "frame: a field ends after the shortest packet");
                goto fail;
            }
            if ((f->slot = slot_offset(fr->cls, name)) < 0)
                goto fail;
            if (conv == Py_None) {
                f->conv = CONV_NONE;
            } else if (f->kind == KIND_BYTES) {
                PyErr_Format(PyExc_ValueError, "field %U: bytes have no conversion", name);
                goto fail;
            } else if (PyTuple_Check(conv)) {
                if (f->kind != KIND_UNSIGNED || f->size != 1 || PyTuple_GET_SIZE(conv) != 256) {
                    PyErr_Format(PyExc_ValueError, "field %U: a table is for an unsigned byte, with 256 items", name);
                    goto fail;
                }
                f->conv = CONV_TABLE;
            } else if (PyDict_Check(conv)) {
                f->conv = CONV_MAP;
            } else if (PyType_Check(conv) && PyType_IsSubtype((PyTypeObject *)conv, &PyLong_Type)) {
                f->conv = CONV_CALL;
            } else {
                PyErr_Format(PyExc_TypeError, "field %U: conversion is None, a tuple, a dict or an int subclass", name);
                goto fail;
            }
            f->conv_obj = Py_XNewRef(f->conv == CONV_NONE ? NULL : conv);
            fr->nfields = i + 1;
        }
    }
    if (i != nfields) {
        PyErr_SetString(PyExc_ValueError, "frame: the layout has more fields than the format");
        goto fail;
    }
    int rc = covers_slots(fr->cls, names);
    Py_DECREF(names);
    return rc;
fail:
    Py_DECREF(names);
    return -1;
}

/* direction: (packet class, (main, sub, payload, version slot names), main frame, sub frame) */
static int
parse_direction(Direction *d, PyObject *spec, Py_ssize_t min_length)
{
    PyObject *cls, *names, *main, *sub;
    if (!PyArg_ParseTuple(spec, "OO!O!O!;direction: (class, slot names, main, sub)", &cls, &PyTuple_Type,
                          &names, &PyTuple_Type, &main, &PyTuple_Type, &sub))
        return -1;
    if (parse_class(cls, &d->cls) < 0)
        return -1;
    if (PyTuple_GET_SIZE(names) != 4) {
        PyErr_SetString(PyExc_ValueError, "direction: four slot names (main, sub, payload, version)");
        return -1;
    }
    Py_ssize_t *slots[4] = {&d->main_slot, &d->sub_slot, &d->payload_slot, &d->version_slot};
    for (int i = 0; i < 4; i++)
        if ((*slots[i] = slot_offset(d->cls, PyTuple_GET_ITEM(names, i))) < 0)
            return -1;
    if (covers_slots(d->cls, names) < 0)
        return -1;
    if (parse_frame(&d->main, main, min_length) < 0 || parse_frame(&d->sub, sub, min_length) < 0)
        return -1;
    return 0;
}

static int
parse_header(PyObject *obj, unsigned char out[2])
{
    if (!PyBytes_Check(obj) || PyBytes_GET_SIZE(obj) != 2) {
        PyErr_SetString(PyExc_ValueError, "a header is 2 bytes");
        return -1;
    }
    memcpy(out, PyBytes_AS_STRING(obj), 2);
    return 0;
}

static int
is_table(PyObject *obj, Py_ssize_t size)
{
    return PyTuple_Check(obj) && PyTuple_GET_SIZE(obj) == size;
}

static void
clear_frame(Frame *fr)
{
    for (Py_ssize_t i = 0; i < fr->nfields; i++)
        Py_CLEAR(fr->fields[i].conv_obj);
    fr->nfields = 0;
    Py_CLEAR(fr->cls);
}

static void
clear_direction(Direction *d)
{
    clear_frame(&d->main);
    clear_frame(&d->sub);
    Py_CLEAR(d->cls);
}

static int
decoder_clear(PyObject *obj)
{
    Decoder *self = (Decoder *)obj;
    self->vectorcall = NULL; /* a call after this (from a finalizer in the same cycle) is a TypeError */
    Py_CLEAR(self->fallback);
    Py_CLEAR(self->int_new);
    Py_CLEAR(self->version_obj);
    Py_CLEAR(self->payload_at_obj);
    Py_CLEAR(self->parameterless);
    Py_CLEAR(self->unpack_at);
    Py_CLEAR(self->from_payload);
    clear_direction(&self->host);
    clear_direction(&self->gcu);
    return 0;
}

static int
visit_frame(const Frame *fr, visitproc visit, void *arg)
{
    Py_VISIT(fr->cls);
    for (Py_ssize_t i = 0; i < fr->nfields; i++)
        Py_VISIT(fr->fields[i].conv_obj);
    return 0;
}

static int
decoder_traverse(PyObject *obj, visitproc visit, void *arg)
{
    Decoder *self = (Decoder *)obj;
    Py_VISIT(self->fallback);
    Py_VISIT(self->int_new);
    Py_VISIT(self->version_obj);
    Py_VISIT(self->payload_at_obj);
    Py_VISIT(self->parameterless);
    Py_VISIT(self->unpack_at);
    Py_VISIT(self->from_payload);
    const Direction *ds[2] = {&self->host, &self->gcu};
    for (int i = 0; i < 2; i++) {
        Py_VISIT(ds[i]->cls);
        int rc = visit_frame(&ds[i]->main, visit, arg);
        if (rc == 0)
            rc = visit_frame(&ds[i]->sub, visit, arg);
        if (rc)
            return rc;
    }
    return 0;
}

static void
decoder_dealloc(PyObject *obj)
{
    PyObject_GC_UnTrack(obj);
    decoder_clear(obj);
    Py_TYPE(obj)->tp_free(obj);
}

static int
decoder_setup(PyObject *obj, PyObject *args, PyObject *kwargs)
{
    static char *keywords[] = {"fallback", "host_header", "gcu_header", "min_length", "max_length",
                               "length_offset", "version_offset", "version", "order_offset",
                               "payload_offset", "sub_start", "sub_end", "crc_table", "crc_init",
                               "crc_xor_out", "host", "gcu", "parameterless", "unpack_at",
                               "from_payload", NULL};
    Decoder *self = (Decoder *)obj;
    PyObject *fallback, *host_header, *gcu_header, *crc_table, *host, *gcu, *parameterless, *unpack_at,
        *from_payload;
    Py_ssize_t version;
    unsigned long crc_init, crc_xor_out;
    if (!PyArg_ParseTupleAndKeywords(args, kwargs, "OSSnnnnnnnnnO!kkO!O!OOO:Decoder", keywords, &fallback,
                                     &host_header, &gcu_header, &self->min_length, &self->max_length,
                                     &self->length_offset, &self->version_offset, &version,
                                     &self->order_offset, &self->payload_offset, &self->sub_start,
                                     &self->sub_end, &PyTuple_Type, &crc_table, &crc_init, &crc_xor_out, &PyTuple_Type,
                                     &host, &PyTuple_Type, &gcu, &parameterless, &unpack_at, &from_payload))
        return -1;
    if (!PyCallable_Check(fallback) || !PyCallable_Check(from_payload)) {
        PyErr_SetString(PyExc_TypeError, "fallback and from_payload must be callable");
        return -1;
    }
    if (parse_header(host_header, self->host_header) < 0 || parse_header(gcu_header, self->gcu_header) < 0)
        return -1;
    /* the last byte before the CRC of the shortest packet, and the end of what comes before it */
    Py_ssize_t fixed[] = {self->length_offset + 1, self->version_offset, self->order_offset,
                          self->payload_offset - 1, self->sub_end - 1};
    int ok = 2 <= self->min_length && self->min_length <= self->max_length &&
             self->max_length <= MAX_PACKET && 0 <= version && version <= 255 &&
             0 <= self->sub_start && self->sub_start <= self->sub_end && crc_init <= 0xFFFF && crc_xor_out <= 0xFFFF;
    for (size_t i = 0; ok && i < sizeof fixed / sizeof fixed[0]; i++)
        ok = 0 <= fixed[i] && fixed[i] < self->min_length - 2;
    if (!ok) {
        PyErr_SetString(PyExc_ValueError, "Decoder: lengths, offsets, version or CRC init out of range");
        return -1;
    }
    if (!is_table(crc_table, 256) || !is_table(parameterless, 256) || !is_table(unpack_at, 256)) {
        PyErr_SetString(PyExc_ValueError, "crc_table, parameterless and unpack_at have 256 items");
        return -1;
    }
    for (Py_ssize_t i = 0; i < 256; i++) {
        unsigned long v = PyLong_AsUnsignedLong(PyTuple_GET_ITEM(crc_table, i));
        if (v == (unsigned long)-1 && PyErr_Occurred())
            return -1;
        if (v > 0xFFFF) {
            PyErr_SetString(PyExc_ValueError, "crc_table: 16-bit values");
            return -1;
        }
        self->crc_table[i] = (uint16_t)v;
    }
    self->crc_init = (uint16_t)crc_init;
    self->crc_xor_out = (uint16_t)crc_xor_out;
    self->version = (unsigned char)version;
    self->fallback = Py_NewRef(fallback);
    self->parameterless = Py_NewRef(parameterless);
    self->unpack_at = Py_NewRef(unpack_at);
    self->from_payload = Py_NewRef(from_payload);
    self->version_obj = PyLong_FromSsize_t(version);
    self->payload_at_obj = PyLong_FromSsize_t(self->payload_offset);
    self->int_new = PyObject_GetAttrString((PyObject *)&PyLong_Type, "__new__");
    if (self->version_obj == NULL || self->payload_at_obj == NULL || self->int_new == NULL)
        return -1;
    if (parse_direction(&self->host, host, self->min_length) < 0 ||
        parse_direction(&self->gcu, gcu, self->min_length) < 0)
        return -1;
    self->vectorcall = decoder_vectorcall;
    return 0;
}

/* __init__: once. A layout refused half-way leaves nothing behind (what was taken is released),
 * and the Decoder not set up. */
static int
decoder_init(PyObject *obj, PyObject *args, PyObject *kwargs)
{
    if (((Decoder *)obj)->vectorcall != NULL) {
        PyErr_SetString(PyExc_TypeError, "a Decoder is set up once");
        return -1;
    }
    decoder_clear(obj);
    if (decoder_setup(obj, args, kwargs) < 0) {
        decoder_clear(obj);
        return -1;
    }
    return 0;
}

static PyObject *
decoder_new(PyTypeObject *type, PyObject *args, PyObject *kwargs)
{
    (void)args;
    (void)kwargs;
    Decoder *self = (Decoder *)type->tp_alloc(type, 0);
    if (self != NULL)
        self->vectorcall = NULL;
    return (PyObject *)self;
}

static PyObject *
decoder_call(PyObject *obj, PyObject *args, PyObject *kwargs)
{
    /* with no vectorcall set, Python calls tp_call: a Decoder not set up, or cleared */
    if (((Decoder *)obj)->vectorcall == NULL) {
        PyErr_SetString(PyExc_TypeError, "this Decoder is not set up");
        return NULL;
    }
    return PyVectorcall_Call(obj, args, kwargs);
}

/* The pure-Python decoder's name, documentation and signature (inspect.signature follows
 * __wrapped__), so that help(xfgcu.decode) reads the same with or without this module. */
static PyObject *
decoder_fallback_attr(PyObject *obj, void *name)
{
    Decoder *self = (Decoder *)obj;
    if (self->fallback == NULL)
        Py_RETURN_NONE;
    if (name == NULL)
        return Py_NewRef(self->fallback);
    return PyObject_GetAttrString(self->fallback, (const char *)name);
}

static PyGetSetDef decoder_getset[] = {
    {"__wrapped__", decoder_fallback_attr, NULL, "the pure-Python decoder this one stands for", NULL},
    {"__doc__", decoder_fallback_attr, NULL, NULL, "__doc__"},
    {"__name__", decoder_fallback_attr, NULL, NULL, "__name__"},
    {"__qualname__", decoder_fallback_attr, NULL, NULL, "__qualname__"},
    {"__module__", decoder_fallback_attr, NULL, NULL, "__module__"},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyTypeObject DecoderType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "xfgcu._accel.Decoder",
    .tp_basicsize = sizeof(Decoder),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_GC | Py_TPFLAGS_HAVE_VECTORCALL,
    .tp_vectorcall_offset = offsetof(Decoder, vectorcall),
    .tp_call = decoder_call,
    .tp_traverse = decoder_traverse,
    .tp_clear = decoder_clear,
    .tp_dealloc = decoder_dealloc,
    .tp_init = decoder_init,
    .tp_new = decoder_new,
    .tp_getset = decoder_getset,
};

static struct PyModuleDef accel_module = {
    PyModuleDef_HEAD_INIT,
    .m_name = "xfgcu._accel",
    .m_doc = PyDoc_STR("The optional C decoder behind xfgcu.decode (see xfgcu.codec)."),
    .m_size = -1,
};

PyMODINIT_FUNC
PyInit__accel(void)
{
    if (PyType_Ready(&DecoderType) < 0)
        return NULL;
    PyObject *module = PyModule_Create(&accel_module);
    if (module == NULL)
        return NULL;
    if (PyModule_AddObjectRef(module, "Decoder", (PyObject *)&DecoderType) < 0) {
        Py_DECREF(module);
        return NULL;
    }
    return module;
}
