// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Packet framing shared by every protocol version: header, length, CRC, version byte.
 *
 * Layout (both directions): header (2 bytes), length S (u16, the whole packet), protocol
 * version (1), main frame (32), sub frame (32), order (1), parameters or execution state
 * (S - 72 bytes), CRC-16 high byte, low byte. The CRC covers bytes 0 .. S-3.
 *
 * @module
 */

import { crc16 } from "./crc.js";
import { BadCrc, BadHeader, BadLength, Truncated, UnsupportedVersion } from "./errors.js";
import { hexByte } from "./fields.js";

/** Who sent a packet. */
export type Direction = "host" | "gcu";

/** The protocol version bytes this package reads (V0.1, V0.2). */
export const VERSIONS: readonly number[] = [1, 2];
/** The shortest packet: no parameters or execution state. */
export const MIN_LENGTH = 72;
/** The longest packet the length field may give. */
export const MAX_LENGTH = 257;
/** The first two bytes of a packet from the host. */
export const HOST_HEADER: readonly [number, number] = [0xA8, 0xE5];
/** The first two bytes of a packet from the GCU. */
export const GCU_HEADER: readonly [number, number] = [0x8A, 0x5E];
/** Where the length field (u16, little-endian) is. */
export const LENGTH_OFFSET = 2;
/** Where the protocol version byte is. */
export const VERSION_OFFSET = 4;
/** Where the main frame starts. */
export const MAIN_OFFSET = 5;
/** Where the sub frame starts. */
export const SUB_OFFSET = 37;
/** The size of each frame. */
export const FRAME_SIZE = 32;
/** Where the order byte is. */
export const ORDER_OFFSET = 69;
/** Where the parameters or the execution state start. */
export const PAYLOAD_OFFSET = 70;

/** The second header byte that goes with a first one, or -1. */
export function secondHeaderByte(first: number): number {
  return first === HOST_HEADER[0] ? HOST_HEADER[1] : first === GCU_HEADER[0] ? GCU_HEADER[1] : -1;
}

/** The length field of `data` (which has at least 4 bytes). */
export function lengthField(data: Uint8Array): number {
  return data[LENGTH_OFFSET] | (data[LENGTH_OFFSET + 1] << 8);
}

/**
 * Checks header, length, CRC and version of exactly one packet and returns its version byte.
 *
 * The checks, in this order: the header bytes present (BadHeader), at least 4 bytes
 * (Truncated), 72 <= S <= 257 (BadLength), at least S bytes (Truncated), exactly S bytes
 * (BadLength), the CRC (BadCrc), and a version byte this package implements
 * (UnsupportedVersion).
 */
export function checkFrame(data: Uint8Array): number {
  // The offsets and header bytes are literals here: an exported constant is a module cell,
  // read and checked on every use, and this runs once for every packet decoded.
  const n = data.length;
  if (n >= 1) {
    const first = data[0];
    const second = first === 0xA8 ? 0xE5 : first === 0x8A ? 0x5E : -1;
    if (second < 0) {
      throw new BadHeader(`byte 0 is ${hexByte(data[0])}: not a packet header (${hexByte(HOST_HEADER[0])} or ${hexByte(GCU_HEADER[0])})`);
    }
    if (n >= 2 && data[1] !== second) {
      throw new BadHeader(`bytes 0-1 are ${hexByte(data[0])} ${hexByte(data[1])}: not a packet header`);
    }
  }
  if (n < 4) {
    throw new Truncated(`${String(n)} bytes: the header and length need 4`);
  }
  const length = data[2] | (data[3] << 8);
  if (length < 72 || length > 257) {
    throw new BadLength(`length field ${String(length)} is outside [${String(MIN_LENGTH)}, ${String(MAX_LENGTH)}]`);
  }
  if (n < length) {
    throw new Truncated(`${String(n)} bytes: the length field says ${String(length)}`);
  }
  if (n > length) {
    throw new BadLength(`${String(n)} bytes: the length field says ${String(length)}`);
  }
  const got = (data[length - 2] << 8) | data[length - 1];
  const crc = crc16(data, 0, length - 2);
  if (crc !== got) {
    throw new BadCrc(`CRC is 0x${got.toString(16).toUpperCase().padStart(4, "0")}, the packet's bytes give 0x${crc.toString(16).toUpperCase().padStart(4, "0")}`);
  }
  const version = data[4];
  if (version !== 1 && version !== 2) {
    throw new UnsupportedVersion(`protocol version byte ${hexByte(version)} is not supported (${VERSIONS.join(", ")})`);
  }
  return version;
}

/** The direction of a packet that passed {@link checkFrame}. */
export function directionOf(data: Uint8Array): Direction {
  return data[0] === HOST_HEADER[0] ? "host" : "gcu";
}
