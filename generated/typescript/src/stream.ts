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
import { GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, ORDER_OFFSET, VERSION_OFFSET, lengthField } from "./framing.js";

/**
 * The longest packet the spec allows for each defined order, by version byte and direction.
 * Orders a version does not define may carry up to MAX_LENGTH bytes.
 */
const LIMITS: ReadonlyMap<number, { readonly host: ReadonlyMap<number, number>; readonly gcu: ReadonlyMap<number, number> }> = new Map([
  [
    1,
    {
      host: new Map([[0x00, 72], [0x01, 72], [0x03, 72], [0x10, 72], [0x11, 72], [0x12, 72], [0x13, 72], [0x14, 72], [0x15, 84], [0x16, 72], [0x17, 82], [0x1A, 77], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 75], [0x26, 73], [0x2A, 74], [0x2B, 74], [0x73, 73], [0x74, 73], [0x80, 73], [0x81, 73]]),
      gcu: new Map([[0x00, 72], [0x01, 73], [0x03, 73], [0x10, 73], [0x11, 73], [0x12, 73], [0x13, 73], [0x14, 73], [0x15, 73], [0x16, 73], [0x17, 73], [0x1A, 73], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 73], [0x26, 73], [0x2A, 73], [0x2B, 73], [0x73, 73], [0x74, 73], [0x80, 73], [0x81, 73]]),
    },
  ],
  [
    2,
    {
      host: new Map([[0x00, 72], [0x01, 72], [0x03, 72], [0x06, 73], [0x07, 73], [0x08, 73], [0x10, 72], [0x11, 72], [0x12, 72], [0x13, 72], [0x14, 72], [0x15, 84], [0x16, 72], [0x17, 82], [0x1A, 77], [0x1C, 72], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 75], [0x26, 73], [0x2A, 74], [0x2B, 74], [0x30, 82], [0x31, 78], [0x32, 78], [0x33, 78], [0x73, 73], [0x74, 73], [0x75, 73], [0x76, 73], [0x80, 73], [0x81, 73]]),
      gcu: new Map([[0x00, 72], [0x01, 73], [0x03, 73], [0x06, 73], [0x07, 73], [0x08, 73], [0x10, 73], [0x11, 73], [0x12, 73], [0x13, 73], [0x14, 73], [0x15, 73], [0x16, 73], [0x17, 73], [0x1A, 73], [0x1C, 73], [0x20, 73], [0x21, 73], [0x22, 73], [0x23, 73], [0x24, 73], [0x25, 73], [0x26, 73], [0x2A, 73], [0x2B, 73], [0x30, 73], [0x31, 73], [0x32, 73], [0x33, 73], [0x73, 73], [0x74, 73], [0x75, 73], [0x76, 73], [0x80, 73], [0x81, 73]]),
    },
  ],
]);

/**
 * Incremental framing with one-byte resynchronisation.
 *
 * Counters: `packets` (packets out), `skippedBytes` (bytes dropped while resynchronising),
 * `garbageRuns` (maximal runs of dropped bytes: a run of garbage counts once, however long),
 * and the rejected candidates: `crcErrors`, `badLengths`, and `incomplete` (cut off by
 * `finish()`).
 */
export class StreamParser {
  packets = 0;
  skippedBytes = 0;
  garbageRuns = 0;
  crcErrors = 0;
  badLengths = 0;
  incomplete = 0;
  readonly #buf = new Uint8Array(MAX_LENGTH);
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
    while (pos < data.length) {
      // Never hold more than one maximum-size packet: take what fits, parse, repeat.
      const take = Math.min(MAX_LENGTH - this.#len, data.length - pos);
      this.#buf.set(data.subarray(pos, pos + take), this.#len);
      this.#len += take;
      pos += take;
      this.#parse(out);
    }
    return out;
  }

  /** End of data or bus idle: rejects the incomplete candidate and parses what is held behind it. */
  finish(): Uint8Array[] {
    const out: Uint8Array[] = [];
    for (;;) {
      this.#parse(out);
      if (this.#len === 0) {
        return out;
      }
      this.incomplete += 1;
      this.#drop(1);
    }
  }

  #drop(n: number): void {
    this.#buf.copyWithin(0, n, this.#len);
    this.#len -= n;
    this.skippedBytes += n;
    if (!this.#inGarbage) {
      this.garbageRuns += 1;
      this.#inGarbage = true;
    }
  }

  #parse(out: Uint8Array[]): void {
    const buf = this.#buf;
    while (this.#len > 0) {
      const start = this.#findHeader();
      if (start > 0) {
        this.#drop(start);
        continue;
      }
      if (this.#len < 4) {
        return; // a lone first header byte, or no length field yet: wait for more
      }
      const length = lengthField(buf);
      if (length < MIN_LENGTH || length > MAX_LENGTH) {
        this.badLengths += 1;
        this.#drop(1);
        continue;
      }
      if (this.#len <= ORDER_OFFSET) {
        return;
      }
      const limits = LIMITS.get(buf[VERSION_OFFSET]);
      const limit = (buf[0] === HOST_HEADER[0] ? limits?.host : limits?.gcu)?.get(buf[ORDER_OFFSET]) ?? MAX_LENGTH;
      if (length > limit) {
        this.badLengths += 1;
        this.#drop(1);
        continue;
      }
      if (this.#len < length) {
        return;
      }
      if (crc16(buf, 0, length - 2) !== ((buf[length - 2] << 8) | buf[length - 1])) {
        this.crcErrors += 1;
        this.#drop(1);
        continue;
      }
      out.push(buf.slice(0, length));
      buf.copyWithin(0, length, this.#len);
      this.#len -= length;
      this.#inGarbage = false;
      this.packets += 1;
    }
  }

  /** The offset of the first possible packet start: a header pair, or a first header byte at the end. */
  #findHeader(): number {
    const buf = this.#buf;
    const n = this.#len;
    for (let i = 0; i + 1 < n; i++) {
      const b = buf[i];
      if ((b === HOST_HEADER[0] && buf[i + 1] === HOST_HEADER[1]) || (b === GCU_HEADER[0] && buf[i + 1] === GCU_HEADER[1])) {
        return i;
      }
    }
    const last = buf[n - 1];
    return last === HOST_HEADER[0] || last === GCU_HEADER[0] ? n - 1 : n;
  }
}
