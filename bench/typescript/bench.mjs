// SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * The TypeScript benchmark (Node 20): the generated package xfgcu, compiled by mk/typescript.mk
 * into build/typescript/xfgcu/dist, against the hand-written DataView codec of handwritten.mjs.
 *
 *   node bench/typescript/bench.mjs                 verify, time, print ONE JSON line (bench/run.py)
 *   node bench/typescript/bench.mjs --mutants FILE  accept/reject of both codecs on the hex lines
 *                                                   of FILE: prints "total accepted differences"
 *
 * 1. Verification, before anything is timed: on every golden packet of
 *    conformance/vectors/packets.yaml the baseline decodes the same values as xfgcu (every
 *    frame field, bitfield, parameter, execution state), both encode them back byte for byte,
 *    and both reject a bad CRC. Any difference aborts the run.
 * 2. Timing, in this one process: decode (bytes to values) and encode (values to bytes, CRC
 *    included) of every golden packet, ns per packet; ours and the baseline interleaved, in a
 *    shuffled order in every repeat, after a warm-up that lets V8 optimise both; the median of
 *    the repeats is kept. The StreamParser over the golden packets x20 fed in 4096-byte chunks,
 *    clean and with as many random bytes as the packet has in front of each packet (no header
 *    byte 0xA8 / 0x8A in them: about 50% garbage, as in bench/python_bench.py), MB/s of input,
 *    against the hand-written indexOf scanner of handwritten.mjs (which first must cut the same
 *    packets and count the same, fed in chunks of 1, 7, 4096 bytes and whole); crc16 over 16
 *    KiB, MB/s.
 * 3. The JSON line goes to stdout, a table to stderr.
 */

import { readFileSync } from "node:fs";
import { hrtime } from "node:process";
import * as hw from "./handwritten.mjs";

const ROOT = new URL("../../", import.meta.url);
const xfgcu = await import(new URL("build/typescript/xfgcu/dist/index.js", ROOT).href);

/** The golden packets: every `hex:` line of conformance/vectors/packets.yaml. */
function golden() {
  const text = readFileSync(new URL("conformance/vectors/packets.yaml", ROOT), "utf-8");
  const out = [];
  for (const line of text.split("\n")) {
    const t = line.trim();
    if (t.startsWith("hex:")) out.push(Buffer.from(t.slice(4).trim().replace(/^["']|["']$/g, ""), "hex"));
  }
  return out.map((b) => new Uint8Array(b));
}

const equalBytes = (a, b) => a instanceof Uint8Array && b instanceof Uint8Array && a.length === b.length && a.every((x, i) => x === b[i]);

/** The raw integer of one of xfgcu's bitfield objects, from the field's bit layout. */
function raw(info, value) {
  let out = 0;
  for (const bit of info.bits) out += value[bit.name] * 2 ** bit.lsb;
  return out;
}

/** Why xfgcu's frame `ours` and the baseline's `base` differ, or null. */
function frameDiff(fields, ours, base) {
  if (Object.keys(base).length !== fields.length) return "field count";
  for (const info of fields) {
    const o = ours[info.name];
    const b = base[info.name];
    const same = info.bits.length ? raw(info, o) === b : o instanceof Uint8Array ? equalBytes(o, b) : o === b;
    if (!same) return info.name;
  }
  return null;
}

/** Why the packets xfgcu and the baseline decoded from the same bytes differ, or null. */
function packetDiff(ours, base) {
  const host = ours.direction === "host";
  if (base.host !== host) return "direction";
  const [mainFields, subFields] = host ? [xfgcu.HOST_MAIN_FIELDS, xfgcu.HOST_SUB_FIELDS] : [xfgcu.GCU_MAIN_FIELDS, xfgcu.GCU_SUB_FIELDS];
  const main = frameDiff(mainFields, ours.main, base.main);
  if (main) return `main.${main}`;
  if ((ours.sub === null) !== (base.sub === null)) return "sub presence";
  const sub = ours.sub === null ? null : frameDiff(subFields, ours.sub, base.sub);
  if (sub) return `sub.${sub}`;
  if (!host) {
    const f = ours.feedback;
    if (f.order !== base.order) return "order";
    return (f.raw === null ? f.state === base.params : equalBytes(f.raw, base.params)) ? null : "execution state";
  }
  const c = ours.command;
  if (xfgcu.orderOf(c) !== base.order) return "order";
  if (c.command === null) return equalBytes(c.payload, base.params) ? null : "payload";
  const values = Object.entries(c).filter(([k]) => k !== "command");
  const p = base.params;
  if (p === null || typeof p === "number") {
    // no parameters, or one byte (focus: the constant byte, which ours does not return)
    const expected = values.length ? values[0][1] : p === null ? null : 1;
    return values.length <= 1 && p === expected ? null : "parameters";
  }
  const same = values.length === Object.keys(p).length && values.every(([k, x]) => p[k] === x);
  return same ? null : "parameters";
}

function accepts(decode, data, kind) {
  try {
    return decode(data);
  } catch (e) {
    if (e instanceof kind) return null;
    throw e;
  }
}

function verify(packets) {
  for (const data of packets) {
    const ours = xfgcu.decode(data);
    const base = hw.decode(data);
    const diff = packetDiff(ours, base);
    if (diff) throw new Error(`baseline differs on ${xfgcu.toHex(data)}: ${diff}`);
    if (!equalBytes(xfgcu.encode(ours), data) || !equalBytes(hw.encode(base), data)) throw new Error(`re-encode differs: ${xfgcu.toHex(data)}`);
    const bad = data.slice();
    bad[bad.length - 1] ^= 1;
    if (accepts(xfgcu.decode, bad, xfgcu.DecodeError) !== null || accepts(hw.decode, bad, hw.BaselineError) !== null) {
      throw new Error(`a bad CRC accepted: ${xfgcu.toHex(data)}`);
    }
  }
}

/** `total accepted differences` of both codecs over the hex lines of `path` (ours held to V0.2). */
function mutants(path) {
  const lines = readFileSync(path, "utf-8").split("\n").filter((l) => l.trim());
  let accepted = 0;
  let differences = 0;
  for (const line of lines) {
    const data = new Uint8Array(Buffer.from(line.trim(), "hex"));
    const ours = accepts(xfgcu.v0_2.decode, data, xfgcu.DecodeError);
    const base = accepts(hw.decode, data, hw.BaselineError);
    let diff = null;
    if ((ours === null) !== (base === null)) diff = `ours ${ours ? "accepts" : "rejects"}, the baseline ${base ? "accepts" : "rejects"}`;
    else if (ours !== null) {
      diff = packetDiff(ours, base);
      if (!diff && !equalBytes(hw.encode(base), data)) diff = "baseline re-encode";
      if (!diff && !equalBytes(xfgcu.encode(ours), data)) diff = "our re-encode";
      accepted += 1;
    }
    if (diff) {
      differences += 1;
      if (differences <= 10) process.stderr.write(`${line.trim()}: ${diff}\n`);
    }
  }
  process.stdout.write(`${lines.length} ${accepted} ${differences}\n`);
}

let keep = null; // every result is stored here, so that V8 cannot drop the work

function perPacketNs(fn, items, loops) {
  const start = hrtime.bigint();
  for (let l = 0; l < loops; l++) {
    for (let i = 0; i < items.length; i++) keep = fn(items[i]);
  }
  return Number(hrtime.bigint() - start) / (loops * items.length);
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

/** xorshift32: deterministic garbage and shuffles. */
function rng(seed) {
  let x = seed >>> 0 || 1;
  return () => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x;
  };
}

/** Median ns per item of each entry, the entries interleaved in a shuffled order in every repeat. */
function compare(pairs, repeats, loops) {
  const names = Object.keys(pairs);
  const samples = Object.fromEntries(names.map((k) => [k, []]));
  for (const [fn, items] of Object.values(pairs)) perPacketNs(fn, items, loops * 4); // warm-up: optimised code first
  const next = rng(7);
  for (let r = 0; r < repeats; r++) {
    for (let i = names.length - 1; i > 0; i--) {
      const j = next() % (i + 1);
      [names[i], names[j]] = [names[j], names[i]];
    }
    for (const name of names) samples[name].push(perPacketNs(pairs[name][0], pairs[name][1], loops));
  }
  return Object.fromEntries(Object.entries(samples).map(([k, v]) => [k, median(v)]));
}

function concat(parts) {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

const COUNTERS = ["packets", "skippedBytes", "garbageRuns", "crcErrors", "badLengths", "incomplete"];

/** The packets and counters of a parser fed `data` in chunks of `size` bytes, then finished. */
function scanAll(parser, data, size) {
  const frames = [];
  for (let i = 0; i < data.length; i += size) frames.push(...parser.feed(data.subarray(i, i + size)));
  frames.push(...parser.finish());
  return { frames, counters: COUNTERS.map((k) => parser[k]) };
}

/** The baseline scanner must cut the same packets and count the same as the StreamParser. */
function verifyStream(streams) {
  for (const data of streams) {
    for (const size of [1, 7, 4096, data.length]) {
      const ours = scanAll(new xfgcu.StreamParser(), data, size);
      const base = scanAll(new hw.StreamScanner(), data, size);
      const same = ours.frames.length === base.frames.length && ours.frames.every((f, i) => equalBytes(f, base.frames[i]));
      if (!same || ours.counters.join() !== base.counters.join()) {
        throw new Error(`stream baseline differs (chunks of ${size}): ${ours.counters.join()} vs ${base.counters.join()}`);
      }
    }
  }
}

/** Ns per run of each parser over `data` fed in 4096-byte chunks, interleaved (median of `runs`). */
function streamNs(parsers, data, expected, runs) {
  const chunks = [];
  for (let i = 0; i < data.length; i += 4096) chunks.push(data.subarray(i, i + 4096));
  const names = Object.keys(parsers);
  const times = Object.fromEntries(names.map((k) => [k, []]));
  for (let r = 0; r < runs; r++) {
    for (const name of r % 2 ? names : [...names].reverse()) {
      const parser = parsers[name]();
      const start = hrtime.bigint();
      for (const chunk of chunks) keep = parser.feed(chunk);
      times[name].push(Number(hrtime.bigint() - start));
      if (parser.packets !== expected) throw new Error(`${name} found ${parser.packets} packets of ${expected}`);
    }
  }
  return Object.fromEntries(names.map((k) => [k, median(times[k])]));
}

function main() {
  const packets = golden();
  if (packets.length < 60) throw new Error(`expected the golden packets, found ${packets.length}`);
  verify(packets);
  const ours = packets.map((d) => xfgcu.decode(d));
  const base = packets.map((d) => hw.decode(d));
  const t = compare(
    {
      "ours-decode": [xfgcu.decode, packets],
      "handwritten-decode": [hw.decode, packets],
      "ours-encode": [xfgcu.encode, ours],
      "handwritten-encode": [hw.encode, base],
    },
    41,
    200,
  );
  const repeat = 20;
  const clean = concat(Array.from({ length: repeat }, () => packets).flat());
  const next = rng(1);
  const noisy = [];
  for (const p of Array.from({ length: repeat }, () => packets).flat()) {
    const junk = Array.from({ length: p.length }, () => next() & 0xff).filter((b) => b !== 0xa8 && b !== 0x8a);
    noisy.push(Uint8Array.from(junk), p);
  }
  const garbage = concat(noisy);
  const expected = packets.length * repeat;
  verifyStream([clean, garbage]);
  const parsers = { ours: () => new xfgcu.StreamParser(), handwritten: () => new hw.StreamScanner() };
  streamNs(parsers, garbage, expected, 3); // warm-up
  const ns = { clean: streamNs(parsers, clean, expected, 21), garbage50: streamNs(parsers, garbage, expected, 21) };
  const mbps = (data, t) => (data.length / t) * 1e3;
  const blob = new Uint8Array(16384).map((_, i) => i & 0xff);
  const crc = compare({ ours: [(b) => xfgcu.crc16(b), [blob]], handwritten: [(b) => hw.crc16(b, b.length), [blob]] }, 21, 30);
  if (keep === null) throw new Error("nothing was timed");
  const baseline = "DataView, object literals, bitfields as ints, same byte-table CRC (bench/typescript/handwritten.mjs)";
  const ratios = ["decode", "encode"].map((what) => ({
    name: `typescript-${what}/handwritten-dataview`,
    ours_ns: t[`ours-${what}`],
    baseline,
    baseline_ns: t[`handwritten-${what}`],
    speedup: t[`handwritten-${what}`] / t[`ours-${what}`],
  }));
  const scanner = "indexOf header search, same checks and counters, held tail joined to the next chunk (bench/typescript/handwritten.mjs StreamScanner)";
  for (const what of ["clean", "garbage50"]) {
    ratios.push({
      name: `typescript-stream-${what}/handwritten-scanner`,
      ours_ns: ns[what].ours,
      baseline: scanner,
      baseline_ns: ns[what].handwritten,
      speedup: ns[what].handwritten / ns[what].ours,
    });
  }
  const absolute = {
    "typescript-stream-clean-MBps": mbps(clean, ns.clean.ours),
    "typescript-stream-garbage50-MBps": mbps(garbage, ns.garbage50.ours),
    "typescript-stream-clean-handwritten-MBps": mbps(clean, ns.clean.handwritten),
    "typescript-stream-garbage50-handwritten-MBps": mbps(garbage, ns.garbage50.handwritten),
    "typescript-crc-MBps": (blob.length / crc.ours) * 1e3,
    "typescript-crc-handwritten-MBps": (blob.length / crc.handwritten) * 1e3,
  };
  for (const r of ratios) process.stderr.write(`${r.name.padEnd(42)} ${r.ours_ns.toFixed(0).padStart(8)} ns ${r.baseline_ns.toFixed(0).padStart(8)} ns ${r.speedup.toFixed(2).padStart(6)}\n`);
  for (const [k, v] of Object.entries(absolute)) process.stderr.write(`${k.padEnd(42)} ${v.toFixed(1)}\n`);
  process.stdout.write(`${JSON.stringify({ ratios, absolute })}\n`);
}

const args = process.argv.slice(2);
if (args[0] === "--mutants") mutants(args[1]);
else main();
