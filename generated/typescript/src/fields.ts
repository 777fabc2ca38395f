// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * What the spec says about each field: the tables the dictionary mapping, the inspector and
 * tools read, and the value checks shared by encoding and decoding.
 *
 * @module
 */

import type { ErrorClass, GcuError } from "./errors.js";

/** The integer types of the wire. */
export type IntType = "u8" | "s8" | "u16" | "s16" | "u32" | "s32";

/** The values each integer type holds, [lowest, highest]. */
export const LIMITS: Readonly<Record<IntType, readonly [number, number]>> = {
  u8: [0, 255],
  s8: [-128, 127],
  u16: [0, 65535],
  s16: [-32768, 32767],
  u32: [0, 4294967295],
  s32: [-2147483648, 2147483647],
};

/** One bit field of a bitfield byte or word. */
export interface BitInfo {
  readonly name: string;
  /** The lowest bit. */
  readonly lsb: number;
  readonly width: number;
  readonly reserved: boolean;
  readonly doc: string;
}

/** A frame field or a command parameter. */
export interface FieldInfo {
  readonly name: string;
  /** Absolute for frame fields; from the first parameter byte for command parameters. */
  readonly offset: number;
  readonly type: IntType | "bytes";
  readonly size: number;
  /** Engineering units = raw * scale; null when the field has no resolution. */
  readonly scale: number | null;
  readonly unit: string;
  /** The decimals a value in units shows (those of its resolution). */
  readonly decimals: number;
  /** The name of the enum the values come from, or null. */
  readonly enum: string | null;
  readonly bits: readonly BitInfo[];
  /** The document's ranges; empty when the type's limits are the range. */
  readonly ranges: readonly (readonly [number, number])[];
  readonly reserved: boolean;
  /** The fixed value of a constant parameter byte, or null. */
  readonly constant: number | null;
  /** True for a KK camera bitmask (bit n = camera n+1). */
  readonly cameraMask: boolean;
  readonly doc: string;
}

/** The member names of an enum object by value (value -> name), in the order of its members. */
export function memberNames(members: Readonly<Record<string, number>>): ReadonlyMap<number, string> {
  return new Map(Object.entries(members).map(([name, value]) => [value, name]));
}

/** The value of a raw field in its engineering units (the raw value when it has no scale). */
export function inUnits(info: FieldInfo, raw: number): number {
  return info.scale === null ? raw : Number((raw * info.scale).toFixed(info.decimals));
}

/** The raw value of `value` in engineering units, rounded to the nearest step. */
export function fromUnits(info: FieldInfo, value: number): number {
  return info.scale === null ? Math.round(value) : Math.round(value / info.scale);
}

/** `value` as an integer in [lo, hi], or `err` naming `name`. */
export function checkInteger(err: ErrorClass, name: string, value: unknown, lo: number, hi: number): number {
  if (typeof value !== "number" || !Number.isInteger(value) || value < lo || value > hi) {
    throw badInteger(err, name, value, lo, hi);
  }
  return value;
}

/**
 * The error {@link checkInteger} throws for a `value` that is not an integer in [lo, hi]. The
 * codec tests a value inline (one mask or shift) and builds the error only when it fails.
 */
export function badInteger(err: ErrorClass, name: string, value: unknown, lo: number, hi: number): GcuError {
  if (typeof value !== "number" || !Number.isInteger(value)) {
    return new err(`${name}: expected an integer, got ${describe(value)}`);
  }
  return new err(`${name}: ${String(value)} is outside [${String(lo)}, ${String(hi)}]`);
}

/** Throw `err` unless `value` lies in one of `ranges`. */
export function checkRanges(err: ErrorClass, name: string, value: number, ranges: readonly (readonly [number, number])[]): void {
  for (const [lo, hi] of ranges) {
    if (value >= lo && value <= hi) {
      return;
    }
  }
  throw outOfRanges(err, name, value, ranges);
}

/** The error {@link checkRanges} throws for a `value` outside every one of `ranges`. */
export function outOfRanges(err: ErrorClass, name: string, value: number, ranges: readonly (readonly [number, number])[]): GcuError {
  const spans = ranges.map(([lo, hi]) => `[${String(lo)}, ${String(hi)}]`).join(" or ");
  return new err(`${name}: ${String(value)} is outside ${spans}`);
}

/** Throw `err` unless `value` is one of `allowed`. */
export function checkMember(err: ErrorClass, name: string, value: number, allowed: ReadonlySet<number>): void {
  if (!allowed.has(value)) {
    throw notMember(err, name, value, allowed);
  }
}

/** The error {@link checkMember} throws for a `value` that is not one of `allowed`. */
export function notMember(err: ErrorClass, name: string, value: number, allowed: ReadonlySet<number>): GcuError {
  const names = [...allowed].sort((a, b) => a - b).map(hexByte).join(", ");
  return new err(`${name}: ${hexByte(value)} is not one of ${names}`);
}

/** Throw `err` unless `value` is a Uint8Array of `size` bytes (at most `size` bytes when `exact` is false). */
export function checkBytes(err: ErrorClass, name: string, value: unknown, size: number, exact = true): Uint8Array {
  if (!(value instanceof Uint8Array)) {
    throw new err(`${name}: expected a Uint8Array, got ${describe(value)}`);
  }
  if (exact ? value.length !== size : value.length > size) {
    throw new err(`${name}: ${String(value.length)} bytes, expected ${exact ? "" : "at most "}${String(size)}`);
  }
  return value;
}

/** 0x1C. */
export function hexByte(value: number): string {
  return `0x${value.toString(16).toUpperCase().padStart(2, "0")}`;
}

/** The lowercase hex of `data`, two digits a byte. */
export function toHex(data: Uint8Array): string {
  let out = "";
  for (const b of data) {
    out += HEX_DIGITS[b];
  }
  return out;
}

const HEX_DIGITS: readonly string[] = Array.from({ length: 256 }, (_, i) => i.toString(16).padStart(2, "0"));

/**
 * The bytes of a hex string, as Python's `bytes.fromhex` reads it: pairs of hex digits, ASCII
 * whitespace allowed between pairs. Null when `text` is not such a string.
 */
export function fromHex(text: string): Uint8Array | null {
  const out = new Uint8Array(text.length >>> 1);
  let n = 0;
  let i = 0;
  while (i < text.length) {
    const c = text.charCodeAt(i);
    if (c === 0x20 || (c >= 0x09 && c <= 0x0d)) {
      i++;
      continue;
    }
    const hi = hexDigit(c);
    const lo = i + 1 < text.length ? hexDigit(text.charCodeAt(i + 1)) : -1;
    if (hi < 0 || lo < 0) {
      return null;
    }
    out[n++] = (hi << 4) | lo;
    i += 2;
  }
  return out.slice(0, n);
}

function hexDigit(c: number): number {
  if (c >= 0x30 && c <= 0x39) return c - 0x30;
  if (c >= 0x61 && c <= 0x66) return c - 0x57;
  if (c >= 0x41 && c <= 0x46) return c - 0x37;
  return -1;
}

/** A short description of a value's type, for messages. */
export function describe(value: unknown): string {
  if (value === null) return "null";
  if (Array.isArray(value)) return "array";
  if (typeof value === "number") return Number.isInteger(value) ? "integer" : "float";
  return typeof value;
}

/** A value as JSON would show it, for messages. */
export function show(value: unknown): string {
  return value === undefined || typeof value === "function" || typeof value === "symbol" || typeof value === "bigint" ? String(value) : JSON.stringify(value);
}
