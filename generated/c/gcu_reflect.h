/*
 * Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Reflection tables of gcu.h: every frame field, bitfield member and named
 * command parameter by its spec name, with its wire type and where it lives in
 * the codec's structs (offsetof). Generic code (the conformance driver's JSON
 * mapping, loggers, test tools) walks these instead of naming fields one by
 * one. Firmware that only encodes and decodes does not need this file: link
 * gcu.c alone.
 */
#ifndef GCU_REFLECT_H
#define GCU_REFLECT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "gcu.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The C storage type of a value (GCU_TYPE_BYTES: an array of `size` uint8_t). */
typedef enum {
    GCU_TYPE_U8,
    GCU_TYPE_S8,
    GCU_TYPE_U16,
    GCU_TYPE_S16,
    GCU_TYPE_U32,
    GCU_TYPE_S32,
    GCU_TYPE_BYTES
} gcu_type;

typedef enum {
    GCU_KIND_INT,   /* an integer */
    GCU_KIND_ENUM,  /* an integer with named values (open: other values are kept) */
    GCU_KIND_BITS,  /* a bitfield struct: see bits */
    GCU_KIND_BYTES  /* a byte run (reserved bytes) */
} gcu_kind;

/* One member of a bitfield struct. */
typedef struct {
    const char *name;
    size_t offset;  /* offsetof the member in the bitfield struct */
    gcu_type type;  /* its storage type */
    uint8_t lsb;
    uint8_t width;
    uint32_t max;   /* the largest value it may hold: (1 << width) - 1 */
    bool reserved;
} gcu_bit_info;

/* A frame field or a named command parameter. */
typedef struct {
    const char *name;
    gcu_kind kind;
    gcu_type type;           /* storage type: the wire type, or GCU_TYPE_BYTES */
    size_t offset;           /* offsetof the member in its frame struct, or in gcu_command */
    size_t size;             /* bytes on the wire */
    int64_t min;             /* the limits of the wire type (0, 0 for byte runs) */
    int64_t max;
    const gcu_bit_info *bits;  /* GCU_KIND_BITS only, else NULL */
    size_t nbits;
} gcu_field_info;

typedef struct {
    const char *name;        /* "host_main" */
    size_t size;             /* sizeof the frame struct */
    const gcu_field_info *fields;
    size_t nfields;
} gcu_frame_info;

/* A command the spec defines. Its named parameters, in wire order, are at
 * offsets within its protocol version's gcu_*command (inside params). */
typedef struct {
    const char *name;        /* "zoom_to" */
    uint8_t order;
    bool has_state;          /* the GCU may answer with an execution state byte */
    uint32_t fingerprint;    /* the command's wire fingerprint (generator/compat.py) */
    const gcu_field_info *params;
    size_t nparams;
} gcu_command_info;

typedef enum {
    GCU_PAYLOAD_PARAMETERS,      /* the packet carries a gcu_command */
    GCU_PAYLOAD_EXECUTION_STATE  /* the packet carries a gcu_feedback */
} gcu_payload_kind;

typedef struct {
    const char *name;        /* "host" */
    gcu_direction direction;
    gcu_payload_kind payload;
    const gcu_frame_info *main;
    const gcu_frame_info *sub;
} gcu_direction_info;

/* One protocol version: its commands and directions (frames). */
typedef struct {
    const char *name;        /* "v0_1" */
    uint8_t version;         /* its version byte */
    uint32_t fingerprint;    /* the wire fingerprint of its revision */
    const gcu_command_info *commands;
    size_t ncommands;
    const gcu_direction_info *directions;
    size_t ndirections;
} gcu_protocol_info;

/* Protocol V0.2 (document V2.0.6). */
extern const gcu_frame_info gcu_host_main_info;
extern const gcu_frame_info gcu_host_sub_info;
extern const gcu_frame_info gcu_gcu_main_info;
extern const gcu_frame_info gcu_gcu_sub_info;
extern const gcu_command_info gcu_commands_info[];
extern const size_t gcu_commands_count;
extern const gcu_direction_info gcu_directions_info[];
extern const size_t gcu_directions_count;

/* Protocol V0.1 (document V2.0.2): built unless GCU_NO_V0_1. */
#ifndef GCU_NO_V0_1
extern const gcu_frame_info gcu_v0_1_host_main_info;
extern const gcu_frame_info gcu_v0_1_host_sub_info;
extern const gcu_frame_info gcu_v0_1_gcu_main_info;
extern const gcu_frame_info gcu_v0_1_gcu_sub_info;
extern const gcu_command_info gcu_v0_1_commands_info[];
extern const size_t gcu_v0_1_commands_count;
extern const gcu_direction_info gcu_v0_1_directions_info[];
extern const size_t gcu_v0_1_directions_count;
#endif

/* Every protocol version built in, oldest first. */
extern const gcu_protocol_info gcu_protocols_info[];
extern const size_t gcu_protocols_count;

/* The protocol version with this version byte, or NULL. */
const gcu_protocol_info *gcu_reflect_protocol(uint8_t version);

/* The command of a protocol version with this order, or NULL when it does not define it. */
const gcu_command_info *gcu_reflect_protocol_command(const gcu_protocol_info *protocol, uint8_t order);

/* The direction of a protocol version with this name ("host"), or NULL. */
const gcu_direction_info *gcu_reflect_protocol_direction(const gcu_protocol_info *protocol, const char *name);

/* The newest version's command with this order, or NULL when it does not define it. */
const gcu_command_info *gcu_reflect_command(uint8_t order);

/* The newest version's direction of this name ("host"), or NULL. */
const gcu_direction_info *gcu_reflect_direction_named(const char *name);

/* The newest version's direction of a gcu_direction value, or NULL. */
const gcu_direction_info *gcu_reflect_direction(gcu_direction direction);

/* The protocol version of a packet, by its direction and version byte (NULL if not built in). */
const gcu_protocol_info *gcu_packet_protocol(const gcu_packet *pkt);

/* The parts of a packet of either direction, in the layout of its version byte
 * (set the direction and the version first); NULL when its direction has none
 * (a host packet has no feedback, a GCU packet no command) or its version is not built in. */
uint8_t *gcu_packet_version(gcu_packet *pkt);
void *gcu_packet_main(gcu_packet *pkt);
bool *gcu_packet_has_sub(gcu_packet *pkt);
void *gcu_packet_sub(gcu_packet *pkt);
void *gcu_packet_command(gcu_packet *pkt); /* the version's gcu_*command: the offsets of gcu_command_info.params */
gcu_feedback *gcu_packet_feedback(gcu_packet *pkt);
uint8_t *gcu_packet_order(gcu_packet *pkt);        /* the order byte of the command or feedback */
gcu_raw_payload *gcu_packet_raw(gcu_packet *pkt);  /* the bytes of an undefined order */

#ifdef __cplusplus
}
#endif

#endif /* GCU_REFLECT_H */
