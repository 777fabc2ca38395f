// The inspector page's decoder (generated/web/inspector.js, a classic script run here in a VM
// context) against the TypeScript codec: on every golden packet of
// conformance/vectors/packets.yaml and on thousands of mutants of them (CRC-valid byte changes,
// bad CRCs, cut and padded packets), the page must report the error kind the codec throws and,
// for a packet the codec accepts, show every value of its PACKET dictionary under the same path.
// The page still has a decoder of its own; this test is what keeps the two from disagreeing.

import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { runInNewContext } from "node:vm";

import { GcuError, crc16, decode, toDict, toHex } from "xfgcu";

const ROOT = new URL("../../../../../", import.meta.url); // build/typescript/driver/dist/test -> the repository

interface PageNode {
  path: string | null;
  value: unknown;
  children: PageNode[];
}
interface PageDecode {
  error: [string, string] | null;
  nodes: PageNode[];
}
interface Inspector {
  decode(data: Uint8Array): PageDecode;
}

function loadInspector(): Inspector {
  const source = readFileSync(new URL("generated/web/inspector.js", ROOT), "utf-8");
  const context: Record<string, unknown> = {};
  runInNewContext(`${source}\nthis.Inspector = Inspector;`, context);
  return context.Inspector as Inspector;
}

function golden(): Uint8Array[] {
  const text = readFileSync(new URL("conformance/vectors/packets.yaml", ROOT), "utf-8");
  const out: Uint8Array[] = [];
  for (const line of text.split("\n")) {
    const t = line.trim();
    if (t.startsWith("hex:")) out.push(new Uint8Array(Buffer.from(t.slice(4).trim().replace(/^["']|["']$/g, ""), "hex")));
  }
  return out;
}

/** The PACKET dictionary of a decoded packet as the page's paths name its values. */
function expectedValues(data: Uint8Array): Map<string, unknown> {
  const dict = toDict(decode(data)) as unknown as Record<string, unknown>;
  const out = new Map<string, unknown>([
    ["direction", dict.direction],
    ["version", dict.version],
    ["order", dict.order],
  ]);
  for (const role of ["main", "sub"]) {
    const frame = dict[role] as Record<string, unknown> | null;
    if (frame === null) {
      out.set(role, null);
      continue;
    }
    for (const [name, value] of Object.entries(frame)) {
      if (typeof value === "object" && value !== null) {
        for (const [bit, v] of Object.entries(value)) out.set(`${role}.${name}.${bit}`, v);
      } else {
        out.set(`${role}.${name}`, value);
      }
    }
  }
  if (typeof dict.raw === "string") out.set("raw", dict.raw);
  if (dict.direction === "host" && dict.params !== null) {
    for (const [name, v] of Object.entries(dict.params as Record<string, number>)) out.set(`params.${name}`, v);
  }
  if (dict.direction === "gcu" && typeof dict.raw !== "string") out.set("state", dict.state);
  return out;
}

function pageValues(nodes: PageNode[], out = new Map<string, unknown>()): Map<string, unknown> {
  for (const n of nodes) {
    if (n.path !== null && n.children.length === 0) out.set(n.path, n.value);
    pageValues(n.children, out);
  }
  return out;
}

function codecKind(data: Uint8Array): string | null {
  try {
    decode(data);
    return null;
  } catch (e) {
    if (e instanceof GcuError) return e.kind;
    throw e;
  }
}

function sealed(body: Uint8Array): Uint8Array {
  const out = new Uint8Array(body.length);
  out.set(body);
  const crc = crc16(out, 0, out.length - 2);
  out[out.length - 2] = crc >> 8;
  out[out.length - 1] = crc & 0xff;
  return out;
}

await test("the inspector page decodes as the TypeScript codec does: error kinds and every value", () => {
  const page = loadInspector();
  let x = 2026;
  const next = (n: number): number => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x % n;
  };
  const cases: Uint8Array[] = [];
  for (const g of golden()) {
    cases.push(g);
    for (let i = 0; i < 40; i++) {
      const m = g.slice();
      m[4 + next(g.length - 6)] = next(256); // anywhere from the version byte to the last parameter
      cases.push(sealed(m));
    }
    const bad = g.slice();
    bad[10] ^= 0x01;
    const header = g.slice();
    header[1] ^= 0x10;
    cases.push(bad, header, g.subarray(0, next(g.length)), Uint8Array.from([...g, 0]), sealed(Uint8Array.from([...g.subarray(0, 2), 0x49, 0x00, ...g.subarray(4), 0])));
  }
  let accepted = 0;
  const kinds = new Set<string>();
  for (const data of cases) {
    const kind = codecKind(data);
    const shown = page.decode(data);
    assert.equal(shown.error?.[0] ?? null, kind, toHex(data));
    if (kind === null) {
      accepted += 1;
      assert.deepEqual([...pageValues(shown.nodes)].sort(), [...expectedValues(data)].sort(), toHex(data));
    } else {
      kinds.add(kind);
    }
  }
  assert.ok(accepted > 1000, `only ${String(accepted)} of ${String(cases.length)} cases decoded`);
  assert.deepEqual([...kinds].sort(), ["bad_crc", "bad_header", "bad_length", "bad_params", "truncated", "unsupported_version"]);
});
