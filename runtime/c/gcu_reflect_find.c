/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * The lookups of gcu_reflect.h: a protocol version, command or direction found in the
 * tables that gcu_reflect.c (generated) defines, and the order byte of a decoded packet.
 * Spec-independent: every table and its length come from gcu_reflect.c.
 */
#include "gcu_reflect.h"

#include <string.h>

const gcu_protocol_info *gcu_reflect_protocol(uint8_t version)
{
    size_t i;
    for (i = 0; i < gcu_protocols_count; i++) {
        if (gcu_protocols_info[i].version == version) {
            return &gcu_protocols_info[i];
        }
    }
    return NULL;
}

const gcu_command_info *gcu_reflect_protocol_command(const gcu_protocol_info *protocol, uint8_t order)
{
    size_t i;
    for (i = 0; protocol != NULL && i < protocol->ncommands; i++) {
        if (protocol->commands[i].order == order) {
            return &protocol->commands[i];
        }
    }
    return NULL;
}

const gcu_direction_info *gcu_reflect_protocol_direction(const gcu_protocol_info *protocol, const char *name)
{
    size_t i;
    for (i = 0; protocol != NULL && name != NULL && i < protocol->ndirections; i++) {
        if (strcmp(protocol->directions[i].name, name) == 0) {
            return &protocol->directions[i];
        }
    }
    return NULL;
}

const gcu_command_info *gcu_reflect_command(uint8_t order)
{
    size_t i;
    for (i = 0; i < gcu_commands_count; i++) {
        if (gcu_commands_info[i].order == order) {
            return &gcu_commands_info[i];
        }
    }
    return NULL;
}

const gcu_direction_info *gcu_reflect_direction_named(const char *name)
{
    size_t i;
    for (i = 0; name != NULL && i < gcu_directions_count; i++) {
        if (strcmp(gcu_directions_info[i].name, name) == 0) {
            return &gcu_directions_info[i];
        }
    }
    return NULL;
}

const gcu_direction_info *gcu_reflect_direction(gcu_direction direction)
{
    size_t i;
    for (i = 0; i < gcu_directions_count; i++) {
        if (gcu_directions_info[i].direction == direction) {
            return &gcu_directions_info[i];
        }
    }
    return NULL;
}

uint8_t *gcu_packet_order(gcu_packet *pkt)
{
    void *cmd = gcu_packet_command(pkt);
    gcu_feedback *fb = gcu_packet_feedback(pkt);
    /* the order is the first member of every gcu_*command */
    return cmd != NULL ? (uint8_t *)cmd : fb != NULL ? &fb->order : NULL;
}
