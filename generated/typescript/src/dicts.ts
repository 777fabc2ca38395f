// Copied from runtime/typescript/src/dicts.ts by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * The PACKET shape of conformance/README.md, shared by every protocol version: plain JSON
 * objects, and the checks that turn one back into a packet in the order every language uses.
 *
 * @module
 */

import { InvalidValue, MissingField, UnknownField } from "./errors.js";
import { LIMITS, checkInteger, describe, fromHex, toHex, type FieldInfo } from "./fields.js";

/** A frame as a dictionary: integers (enum values raw), bitfields as objects of every bit, reserved bytes as hex. */
export type FrameDict = Record<string, number | string | Record<string, number>>;

/** A host packet as a dictionary. */
export interface HostPacketDict {
  direction: "host";
  version: number;
  main: FrameDict;
  sub: FrameDict | null;
  order: number;
  command: string | null;
  /** The named parameters; null for an undefined order. */
  params: Record<string, number> | null;
  /** Only for an undefined order: the hex of bytes 70..S-3. */
  raw?: string;
}

/** A GCU packet as a dictionary. */
export interface GcuPacketDict {
  direction: "gcu";
  version: number;
  main: FrameDict;
  sub: FrameDict | null;
  order: number;
  command: string | null;
  /** The execution state byte, or null when the GCU sent none. */
  state: number | null;
  /** Only for an undefined order: the hex of bytes 70..S-3. */
  raw?: string;
}

/** A packet of either direction as a dictionary. */
export type PacketDict = HostPacketDict | GcuPacketDict;

/** The dictionary of a frame, walking its field table. */
export function frameToDict(fields: readonly FieldInfo[], frame: object): FrameDict {
  const values = frame as Readonly<Record<string, unknown>>;
  const out: FrameDict = {};
  for (const f of fields) {
    const value = values[f.name];
    if (value instanceof Uint8Array) {
      out[f.name] = toHex(value);
    } else if (typeof value === "number") {
      out[f.name] = value;
    } else {
      out[f.name] = { ...(value as Record<string, number>) };
    }
  }
  return out;
}

/** The values of a frame dictionary, checked against the field table (an EncodeError naming the field). */
export function frameFromDict(fields: readonly FieldInfo[], obj: unknown, where: string): Record<string, unknown> {
  const d = mapping(obj, where);
  noUnknown(d, fields.map((f) => f.name), where);
  const out: Record<string, unknown> = {};
  for (const f of fields) {
    const path = `${where}.${f.name}`;
    const v = take(d, f.name, where);
    if (f.type === "bytes") {
      out[f.name] = hexValue(v, path, f.size);
    } else if (f.bits.length > 0) {
      const bits = mapping(v, path);
      noUnknown(bits, f.bits.map((b) => b.name), path);
      const values: Record<string, number> = {};
      for (const b of f.bits) {
        values[b.name] = checkInteger(InvalidValue, `${path}.${b.name}`, take(bits, b.name, path), 0, 0xffffffff);
      }
      for (const b of f.bits) {
        checkInteger(InvalidValue, `${path}.${b.name}`, values[b.name], 0, 2 ** b.width - 1);
      }
      out[f.name] = values;
    } else {
      const [lo, hi] = LIMITS[f.type];
      out[f.name] = checkInteger(InvalidValue, path, v, lo, hi);
    }
  }
  return out;
}

/** `obj` as a plain object, or InvalidValue. */
export function mapping(obj: unknown, where: string): Readonly<Record<string, unknown>> {
  if (typeof obj !== "object" || obj === null || Array.isArray(obj) || obj instanceof Uint8Array) {
    throw new InvalidValue(`${where}: expected an object, got ${describe(obj)}`);
  }
  return obj as Readonly<Record<string, unknown>>;
}

/** `d[key]`, or MissingField. */
export function take(d: Readonly<Record<string, unknown>>, key: string, where: string): unknown {
  if (!Object.hasOwn(d, key)) {
    throw new MissingField(`${where}.${key}: missing`);
  }
  return d[key];
}

/** `d[key]`, undefined and null alike being null. */
export function optional(d: Readonly<Record<string, unknown>>, key: string): unknown {
  return Object.hasOwn(d, key) ? (d[key] ?? null) : null;
}

/** UnknownField for the first key of `d` that is not in `known`. */
export function noUnknown(d: Readonly<Record<string, unknown>>, known: readonly string[], where: string): void {
  for (const key of Object.keys(d)) {
    if (!known.includes(key)) {
      throw new UnknownField(`${where}.${key}: no such field`);
    }
  }
}

/** The bytes of a hex string (of `size` bytes when given), or InvalidValue. */
export function hexValue(v: unknown, path: string, size?: number): Uint8Array {
  if (typeof v !== "string") {
    throw new InvalidValue(`${path}: expected a hex string, got ${describe(v)}`);
  }
  const data = fromHex(v);
  if (data === null) {
    throw new InvalidValue(`${path}: not a hex string`);
  }
  if (size !== undefined && data.length !== size) {
    throw new InvalidValue(`${path}: expected ${String(size)} bytes, got ${String(data.length)}`);
  }
  return data;
}
