// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * A resynchronising stream parser: bytes in, complete CRC-valid packets out.
 *
 * Feed it chunks of any size; it holds at most one maximum-size packet (257 bytes) of
 * state. A candidate packet starts at a header byte pair and is rejected when its length
 * field is impossible (below 72, above 257, or above the largest the spec allows for its
 * order) or when its CRC does not match. On a rejection the parser drops ONE byte and rescans
 * from the next, so a valid packet that starts inside rejected bytes is still found.
 *
 * A false header can claim up to 257 bytes and so hold back the packets behind it until
 * that many bytes have arrived. The document forbids a bus idle inside a packet, so call
 * `finish()` at the end of the data or when the link goes idle: the incomplete candidate is
 * then rejected like any other and the bytes held behind it are parsed.
 *
 * @module
 */

import { crc16 } from "./crc.js";
import { MAX_LENGTH } from "./framing.js";

/**
 * The longest packet the spec allows for each defined order, by version byte: a table of 512
 * entries, host orders first, then GCU orders. Orders a version does not define may carry up
 * to MAX_LENGTH bytes, as may every order of a version this package does not implement.
 */
const LIMITS: readonly (Uint16Array | undefined)[] = limitTables([
  [
    1,
    [[0x00, 72], [0x01, 72], [0x03, 72], [0x10, 72], [0x11, 72], [0x12, 72], [0x13, 72], [0x14, 72], [0x15, 84], [0x16, 72], [0x17, 82], [0x1A, 77], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 75], [0x26, 73], [0x2A, 74], [0x2B, 74], [0x73, 73], [0x74, 73], [0x80, 73], [0x81, 73]],
    [[0x00, 72], [0x01, 73], [0x03, 73], [0x10, 73], [0x11, 73], [0x12, 73], [0x13, 73], [0x14, 73], [0x15, 73], [0x16, 73], [0x17, 73], [0x1A, 73], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 73], [0x26, 73], [0x2A, 73], [0x2B, 73], [0x73, 73], [0x74, 73], [0x80, 73], [0x81, 73]],
  ],
  [
    2,
    [[0x00, 72], [0x01, 72], [0x03, 72], [0x06, 73], [0x07, 73], [0x08, 73], [0x10, 72], [0x11, 72], [0x12, 72], [0x13, 72], [0x14, 72], [0x15, 84], [0x16, 72], [0x17, 82], [0x1A, 77], [0x1C, 72], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 75], [0x26, 73], [0x2A, 74], [0x2B, 74], [0x30, 82], [0x31, 78], [0x32, 78], [0x33, 78], [0x73, 73], [0x74, 73], [0x75, 73], [0x76, 73], [0x80, 73], [0x81, 73]],
    [[0x00, 72], [0x01, 73], [0x03, 73], [0x06, 73], [0x07, 73], [0x08, 73], [0x10, 73], [0x11, 73], [0x12, 73], [0x13, 73], [0x14, 73], [0x15, 73], [0x16, 73], [0x17, 73], [0x1A, 73], [0x1C, 73], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 73], [0x26, 73], [0x2A, 73], [0x2B, 73], [0x30, 73], [0x31, 73], [0x32, 73], [0x33, 73], [0x73, 73], [0x74, 73], [0x75, 73], [0x76, 73], [0x80, 73], [0x81, 73]],
  ],
]);

function limitTables(versions: readonly (readonly [number, readonly (readonly [number, number])[], readonly (readonly [number, number])[]])[]): (Uint16Array | undefined)[] {
  const out: (Uint16Array | undefined)[] = new Array<Uint16Array | undefined>(256).fill(undefined);
  for (const [version, host, gcu] of versions) {
    const table = new Uint16Array(512).fill(MAX_LENGTH);
    for (const [order, limit] of host) table[order] = limit;
    for (const [order, limit] of gcu) table[256 + order] = limit;
    out[version] = table;
  }
  return out;
}


/**
 * Incremental framing with one-byte resynchronisation.
 *
 * Counters: `packets` (packets out), `skippedBytes` (bytes dropped while resynchronising),
 * `garbageRuns` (maximal runs of dropped bytes: a run of garbage counts once, however long),
 * and the rejected candidates: `crcErrors`, `badLengths`, and `incomplete` (cut off by
 * `finish()`).
 *
 * The parser scans each chunk where it lies and copies each packet once, into the packet it
 * returns; it holds back only the bytes of a candidate that the chunk cuts off. The hot loop
 * has the spec's offsets and header bytes as literals (an imported constant is a module cell,
 * read and checked on every use).
 */
export class StreamParser {
  packets = 0;
  skippedBytes = 0;
  garbageRuns = 0;
  crcErrors = 0;
  badLengths = 0;
  incomplete = 0;
  readonly #held = new Uint8Array(MAX_LENGTH);
  #len = 0;
  #inGarbage = false;

  /** Bytes held while waiting for the rest of a candidate packet. */
  get pending(): number {
    return this.#len;
  }

  /** Adds bytes; returns the complete packets they finish, in order (each a fresh copy). */
  feed(data: Uint8Array): Uint8Array[] {
    const out: Uint8Array[] = [];
    let pos = 0;
    // First the held bytes, topped up from `data` until the next candidate starts in `data`.
    while (this.#len > 0 && pos < data.length) {
      const held = this.#len;
      const take = Math.min(MAX_LENGTH - held, data.length - pos);
      this.#held.set(data.subarray(pos, pos + take), held);
      const stop = this.#scan(this.#held, 0, held + take, out);
      if (stop >= held) {
        pos += stop - held; // the rest is scanned in place
        this.#len = 0;
        break;
      }
      this.#held.copyWithin(0, stop, held + take);
      this.#len = held + take - stop;
      pos += take;
    }
    if (this.#len === 0 && pos < data.length) {
      const stop = this.#scan(data, pos, data.length, out);
      this.#held.set(data.subarray(stop), 0);
      this.#len = data.length - stop;
    }
    return out;
  }

  /** End of data or bus idle: rejects the incomplete candidate and parses what is held behind it. */
  finish(): Uint8Array[] {
    const out: Uint8Array[] = [];
    const end = this.#len;
    let start = 0;
    for (;;) {
      start = this.#scan(this.#held, start, end, out);
      if (start === end) {
        this.#len = 0;
        return out;
      }
      this.incomplete += 1;
      this.#skip(1);
      start += 1;
    }
  }

  /** Counts `n` dropped bytes. */
  #skip(n: number): void {
    this.skippedBytes += n;
    if (!this.#inGarbage) {
      this.garbageRuns += 1;
      this.#inGarbage = true;
    }
  }

  /**
   * Takes the packets out of `buf[pos .. end)` and returns where the bytes that may still start
   * one begin: buf[returned .. end) is a candidate waiting for more bytes (shorter than a packet).
   */
  #scan(buf: Uint8Array, pos: number, end: number, out: Uint8Array[]): number {
    while (pos < end) {
      const start = findHeader(buf, pos, end);
      if (start > pos) {
        this.#skip(start - pos);
        pos = start;
        continue;
      }
      const n = end - pos;
      if (n < 4) {
        return pos; // a lone first header byte, or no length field yet: wait for more
      }
      const length = buf[pos + 2] | (buf[pos + 3] << 8);
      if (length < 72 || length > 257) {
        this.badLengths += 1;
        this.#skip(1);
        pos += 1;
        continue;
      }
      if (n <= 69) {
        return pos;
      }
      const limit = LIMITS[buf[pos + 4]]?.[(buf[pos] === 0xA8 ? 0 : 256) + buf[pos + 69]] ?? 257;
      if (length > limit) {
        this.badLengths += 1;
        this.#skip(1);
        pos += 1;
        continue;
      }
      if (n < length) {
        return pos;
      }
      const crcAt = pos + length - 2;
      if (crc16(buf, pos, crcAt) !== ((buf[crcAt] << 8) | buf[crcAt + 1])) {
        this.crcErrors += 1;
        this.#skip(1);
        pos += 1;
        continue;
      }
      out.push(buf.slice(pos, pos + length));
      pos += length;
      this.#inGarbage = false;
      this.packets += 1;
    }
    return pos;
  }
}

/** The offset of the first possible packet start in buf[pos .. end): a header pair, or a first header byte at the end. */
function findHeader(buf: Uint8Array, pos: number, end: number): number {
  for (let i = pos; i + 1 < end; i++) {
    const b = buf[i];
    if ((b === 0xA8 && buf[i + 1] === 0xE5) || (b === 0x8A && buf[i + 1] === 0x5E)) {
      return i;
    }
  }
  const last = buf[end - 1];
  return last === 0xA8 || last === 0x8A ? end - 1 : end;
}
