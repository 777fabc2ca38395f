// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.2 packets (document V2.0.6, version byte 2): encode and decode.
 *
 * Framing (header, length, CRC, version byte) is shared by every protocol version and lives
 * in framing.ts. Every packet `decode` accepts, `encode` turns back into the same bytes.
 *
 * @module
 */

import { crc16 } from "../crc.js";
import { BadHeader, InvalidValue, UnsupportedVersion } from "../errors.js";
import { checkInteger } from "../fields.js";
import { FRAME_SIZE, GCU_HEADER, HOST_HEADER, LENGTH_OFFSET, MAX_LENGTH, MIN_LENGTH, ORDER_OFFSET, PAYLOAD_OFFSET, SUB_OFFSET, VERSION_OFFSET, checkFrame, directionOf } from "../framing.js";
import { checkFeedback, orderOf, readFeedback, readParams, writeParams, type Command, type Feedback } from "./commands.js";
import {
  hostMain,
  gcuMain,
  readHostMain,
  readHostSub,
  readGcuMain,
  readGcuSub,
  writeHostMain,
  writeHostSub,
  writeGcuMain,
  writeGcuSub,
  type GcuMain,
  type GcuSub,
  type HostMain,
  type HostSub,
} from "./frames.js";

/** The protocol version byte of these packets (V0.2). */
export const VERSION = 2;
/** The wire fingerprint of this revision: a hash over every name, type, offset and size (see generator/compat.py). */
export const FINGERPRINT = 0xe8a50fe7;

/** A protocol V0.2 packet from the host computer to the GCU. */
export interface HostPacket {
  readonly direction: "host";
  readonly version: typeof VERSION;
  main: HostMain;
  /** Null when bytes 37-68 are all zero (no sub-frame data). */
  sub: HostSub | null;
  command: Command;
}

/** A protocol V0.2 packet from the GCU to the host computer. */
export interface GcuPacket {
  readonly direction: "gcu";
  readonly version: typeof VERSION;
  main: GcuMain;
  /** Null when bytes 37-68 are all zero (no or illegal sub frame requested). */
  sub: GcuSub | null;
  feedback: Feedback;
}

/** A protocol V0.2 packet of either direction. */
export type Packet = HostPacket | GcuPacket;

/** A host packet: every main field 0, no sub frame, the null command, then the fields of `init`. */
export function hostPacket(init: Partial<Omit<HostPacket, "direction" | "version">> = {}): HostPacket {
  return { direction: "host", version: VERSION, main: hostMain(), sub: null, command: { command: "null" }, ...init };
}

/** A GCU packet: every main field 0, no sub frame, the null order without state, then the fields of `init`. */
export function gcuPacket(init: Partial<Omit<GcuPacket, "direction" | "version">> = {}): GcuPacket {
  return { direction: "gcu", version: VERSION, main: gcuMain(), sub: null, feedback: { order: 0, state: null, raw: null }, ...init };
}

/** Options of {@link encode}. */
export interface EncodeOptions {
  /** Also enforce the ranges the document gives frame fields (pitch within [-9000, 9000], ...). */
  readonly strict?: boolean;
}

/** Where {@link encode} builds a packet: one of the longest, reused (encode returns a copy). */
const SCRATCH = new Uint8Array(MAX_LENGTH);
const SCRATCH_VIEW = new DataView(SCRATCH.buffer);

/**
 * The bytes of `packet`, CRC included; throws InvalidValue naming the first bad field.
 *
 * Every value must fit its field's type, and command parameters their documented ranges and
 * enums. With `strict`, frame fields must also lie in the ranges the document gives them; by
 * default those are not enforced, so that every packet `decode` accepts encodes back to the
 * same bytes.
 */
export function encode(packet: Packet, options?: EncodeOptions): Uint8Array {
  const strict = options?.strict ?? false;
  if ((packet.version as number) !== VERSION) {
    checkInteger(InvalidValue, "version", packet.version, 0, 255);
    throw new InvalidValue(`version: ${String(packet.version)}, but this is a protocol V0.2 (version ${String(VERSION)}) packet`);
  }
  // Each field is checked as it is written, in wire order, into SCRATCH; the packet is a copy
  // of its first `length` bytes. The sub frame's bytes are zeroed when there is none; every
  // other byte of the packet is written (the templates check that fields cover every byte).
  const data = SCRATCH;
  const view = SCRATCH_VIEW;
  let payload: number;
  let order: number;
  if (packet.direction === "host") {
    writeHostMain(packet.main, view, data, strict);
    if (packet.sub !== null) writeHostSub(packet.sub, view, data, strict);
    else data.fill(0, SUB_OFFSET, SUB_OFFSET + FRAME_SIZE);
    payload = writeParams(packet.command, view, data, PAYLOAD_OFFSET);
    order = orderOf(packet.command);
    data[0] = HOST_HEADER[0];
    data[1] = HOST_HEADER[1];
  } else if ((packet as { direction: unknown }).direction === "gcu") {
    writeGcuMain(packet.main, view, data, strict);
    if (packet.sub !== null) writeGcuSub(packet.sub, view, data, strict);
    else data.fill(0, SUB_OFFSET, SUB_OFFSET + FRAME_SIZE);
    const feedback = packet.feedback;
    checkFeedback(feedback);
    if (feedback.raw !== null) {
      data.set(feedback.raw, PAYLOAD_OFFSET);
      payload = feedback.raw.length;
    } else if (feedback.state !== null) {
      data[PAYLOAD_OFFSET] = feedback.state;
      payload = 1;
    } else {
      payload = 0;
    }
    order = feedback.order;
    data[0] = GCU_HEADER[0];
    data[1] = GCU_HEADER[1];
  } else {
    throw new InvalidValue(`direction: ${String((packet as { direction: unknown }).direction)} is not "host" or "gcu"`);
  }
  const length = MIN_LENGTH + payload;
  view.setUint16(LENGTH_OFFSET, length, true);
  data[VERSION_OFFSET] = VERSION;
  data[ORDER_OFFSET] = order;
  view.setUint16(length - 2, crc16(data, 0, length - 2), false);
  return data.slice(0, length);
}

/** True unless bytes 37-68 (the sub frame) are all zero: read as 32-bit words. */
function hasSub(view: DataView): boolean {
  return (
    view.getUint32(37) |
    view.getUint32(41) |
    view.getUint32(45) |
    view.getUint32(49) |
    view.getUint32(53) |
    view.getUint32(57) |
    view.getUint32(61) |
    view.getUint32(65)
  ) !== 0;
}

/** Decodes a packet whose framing {@link checkFrame} accepted with this version byte. */
export function decodeBody(data: Uint8Array): Packet {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const order = data[69];
  const sub = hasSub(view);
  if (data[0] === 0xA8) {
    return {
      direction: "host",
      version: VERSION,
      main: readHostMain(view, data),
      sub: sub ? readHostSub(view, data) : null,
      command: readParams(order, view, data, 70, data.length - 2),
    };
  }
  return {
    direction: "gcu",
    version: VERSION,
    main: readGcuMain(view, data),
    sub: sub ? readGcuSub(view, data) : null,
    feedback: readFeedback(order, data, 70, data.length - 2),
  };
}

/** Decodes exactly one protocol V0.2 packet, of either direction. */
export function decode(data: Uint8Array): Packet {
  const version = checkFrame(data);
  if (version !== VERSION) {
    throw new UnsupportedVersion(`protocol version byte ${String(version)}, expected ${String(VERSION)}`);
  }
  return decodeBody(data);
}

function checkDirection(data: Uint8Array, expected: "host" | "gcu"): void {
  const version = checkFrame(data);
  if (version !== VERSION) {
    throw new UnsupportedVersion(`protocol version byte ${String(version)}, expected ${String(VERSION)}`);
  }
  if (directionOf(data) !== expected) {
    throw new BadHeader(expected === "host" ? "a GCU packet where a host packet was expected" : "a host packet where a GCU packet was expected");
  }
}

/** Decodes one packet that must come from the host (BadHeader right after the framing checks otherwise). */
export function decodeHost(data: Uint8Array): HostPacket {
  checkDirection(data, "host");
  return decodeBody(data) as HostPacket;
}

/** Decodes one packet that must come from the GCU (BadHeader right after the framing checks otherwise). */
export function decodeGcu(data: Uint8Array): GcuPacket {
  checkDirection(data, "gcu");
  return decodeBody(data) as GcuPacket;
}
