// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Encode and decode packets of every protocol version this package implements.
 *
 * `decode` reads the version byte and decodes with that version's layout (1 = V0.1, 2 = V0.2);
 * `encode`, `toDict` and `fromDict` follow the packet's own `version`. Packets built with the
 * top-level names are of the newest version, V0.2; build older ones from their
 * namespace (`v0_1.hostPacket()`).
 *
 * @module
 */

import type { PacketDict } from "./dicts.js";
import { BadHeader, InvalidValue, MissingField, UnsupportedVersion } from "./errors.js";
import { show } from "./fields.js";
import { checkFrame, directionOf } from "./framing.js";
import * as v0_1 from "./v0_1/index.js";
import { decodeBody as decodeV01 } from "./v0_1/packet.js";
import * as v0_2 from "./v0_2/index.js";
import { decodeBody as decodeV02 } from "./v0_2/packet.js";

/** A packet of any protocol version; `version` tells which. */
export type AnyPacket = v0_1.Packet | v0_2.Packet;
/** A host packet of any protocol version. */
export type AnyHostPacket = v0_1.HostPacket | v0_2.HostPacket;
/** A GCU packet of any protocol version. */
export type AnyGcuPacket = v0_1.GcuPacket | v0_2.GcuPacket;

interface Layout {
  decodeBody(data: Uint8Array): AnyPacket;
  fromDict(obj: unknown): AnyPacket;
}

const BY_VERSION: ReadonlyMap<number, Layout> = new Map<number, Layout>([
  [v0_1.VERSION, v0_1],
  [v0_2.VERSION, v0_2],
]);

/** The packet of the version byte `version` that {@link checkFrame} accepted. */
function decodeBody(version: number, data: Uint8Array): AnyPacket {
  switch (version) {
    case 1:
      return decodeV01(data);
    case 2:
      return decodeV02(data);
    default:
      throw new UnsupportedVersion(`protocol version byte ${String(version)} is not supported`); // checkFrame rejected it already
  }
}

/** Decodes exactly one packet, of either direction and any implemented version. */
export function decode(data: Uint8Array): AnyPacket {
  return decodeBody(checkFrame(data), data);
}

/** Decodes one packet that must come from the host (BadHeader right after the framing checks otherwise). */
export function decodeHost(data: Uint8Array): AnyHostPacket {
  const version = checkFrame(data);
  if (directionOf(data) !== "host") {
    throw new BadHeader("a GCU packet where a host packet was expected");
  }
  return decodeBody(version, data) as AnyHostPacket;
}

/** Decodes one packet that must come from the GCU (BadHeader right after the framing checks otherwise). */
export function decodeGcu(data: Uint8Array): AnyGcuPacket {
  const version = checkFrame(data);
  if (directionOf(data) !== "gcu") {
    throw new BadHeader("a host packet where a GCU packet was expected");
  }
  return decodeBody(version, data) as AnyGcuPacket;
}

/** The bytes of `packet`, in the layout of its version; throws InvalidValue naming the first bad field. */
export function encode(packet: AnyPacket, options?: v0_2.EncodeOptions): Uint8Array {
  switch (packet.version) {
    case v0_1.VERSION:
      return v0_1.encode(packet, options);
    case v0_2.VERSION:
      return v0_2.encode(packet, options);
    default:
      throw new InvalidValue(`version: ${String((packet as { version: unknown }).version)} is not a protocol version this package writes`);
  }
}

/** The PACKET dictionary of `packet` (conformance/README.md), ready for JSON. */
export function toDict(packet: AnyPacket): PacketDict {
  switch (packet.version) {
    case v0_1.VERSION:
      return v0_1.toDict(packet);
    case v0_2.VERSION:
      return v0_2.toDict(packet);
    default:
      throw new InvalidValue(`version: ${String((packet as { version: unknown }).version)} is not a protocol version this package writes`);
  }
}

/** The packet a PACKET dictionary describes, in the layout of its `version`; throws an EncodeError naming the field. */
export function fromDict(obj: unknown): AnyPacket {
  const isObject = typeof obj === "object" && obj !== null && !Array.isArray(obj);
  if (isObject && !Object.hasOwn(obj, "version")) {
    throw new MissingField("packet.version: missing");
  }
  const version: unknown = isObject ? (obj as { version: unknown }).version : undefined;
  const layout = typeof version === "number" ? BY_VERSION.get(version) : undefined;
  if (layout === undefined) {
    throw new InvalidValue(`version: ${show(version)} is not a protocol version this package writes (${[...BY_VERSION.keys()].join(", ")})`);
  }
  return layout.fromDict(obj);
}
