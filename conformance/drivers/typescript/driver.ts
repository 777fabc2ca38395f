// Conformance driver for the generated TypeScript codec (see conformance/README.md).
//
// One JSON request per line on stdin (lines end at "\n" only), one JSON answer per line on
// stdout, in order. The checks follow the Python driver, so that every request gets the same
// answer, messages aside, in every language.

import {
  COMMANDS,
  FINGERPRINT,
  GcuError,
  InvalidValue,
  StreamParser,
  crc16,
  decode,
  encode,
  epoch2time,
  fromDict,
  fromHex,
  gpst2time,
  supports,
  time2gps,
  toDict,
  toHex,
} from "xfgcu";

type Answer = Record<string, unknown>;

/** A JSON number written with a fraction or an exponent: never an integer, as in Python's json. */
class JsonFloat {
  constructor(readonly value: number) {}
  toJSON(): number {
    return this.value;
  }
}

class BadRequest extends Error {}

const NUMBER = /-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/y;

/** A strict JSON parser that keeps the difference between 1 and 1.0 (JSON.parse does not). */
function parseJson(text: string): unknown {
  let i = 0;
  const fail = (what: string): never => {
    throw new SyntaxError(`${what} at char ${String(i)}`);
  };
  const ws = (): void => {
    while (i < text.length && " \t\n\r".includes(text.charAt(i))) i++;
  };
  const value = (depth: number): unknown => {
    if (depth > 200) fail("too deeply nested");
    ws();
    const c = text.charAt(i);
    if (c === "{") {
      i++;
      const out: Record<string, unknown> = {};
      ws();
      if (text.charAt(i) === "}") {
        i++;
        return out;
      }
      for (;;) {
        ws();
        if (text.charAt(i) !== '"') fail("expected a key");
        const key = string();
        ws();
        if (text.charAt(i) !== ":") fail("expected ':'");
        i++;
        out[key] = value(depth + 1);
        ws();
        const sep = text.charAt(i++);
        if (sep === "}") return out;
        if (sep !== ",") fail("expected ',' or '}'");
      }
    }
    if (c === "[") {
      i++;
      const out: unknown[] = [];
      ws();
      if (text.charAt(i) === "]") {
        i++;
        return out;
      }
      for (;;) {
        out.push(value(depth + 1));
        ws();
        const sep = text.charAt(i++);
        if (sep === "]") return out;
        if (sep !== ",") fail("expected ',' or ']'");
      }
    }
    if (c === '"') return string();
    for (const [word, v] of [["true", true], ["false", false], ["null", null]] as const) {
      if (text.startsWith(word, i)) {
        i += word.length;
        return v;
      }
    }
    NUMBER.lastIndex = i;
    const m = NUMBER.exec(text);
    if (m === null) return fail("unexpected character");
    i += m[0].length;
    const n = Number(m[0]);
    return /[.eE]/.test(m[0]) ? new JsonFloat(n) : n;
  };
  const string = (): string => {
    const start = i++;
    for (;;) {
      if (i >= text.length) fail("unterminated string");
      const c = text.charCodeAt(i);
      if (c === 0x22) break;
      if (c < 0x20) fail("control character in a string");
      i += c === 0x5c ? 2 : 1;
    }
    i++;
    try {
      return JSON.parse(text.slice(start, i)) as string;
    } catch {
      return fail("bad escape in a string");
    }
  };
  const out = value(0);
  ws();
  if (i !== text.length) fail("extra data");
  return out;
}

function arg(req: Record<string, unknown>, key: string): unknown {
  if (!Object.hasOwn(req, key)) throw new BadRequest(`missing '${key}'`);
  return req[key];
}

function hexArg(v: unknown, name: string): Uint8Array {
  if (typeof v !== "string") throw new InvalidValue(`${name}: expected a hex string`);
  const data = fromHex(v);
  if (data === null) throw new InvalidValue(`${name}: not a hex string`);
  return data;
}

function isInt(v: unknown): v is number {
  return typeof v === "number" && Number.isInteger(v);
}

function run(req: Record<string, unknown>, op: string): Answer {
  switch (op) {
    case "decode":
      return { ok: true, packet: toDict(decode(hexArg(arg(req, "data"), "data"))) };
    case "encode":
      return { ok: true, data: toHex(encode(fromDict(arg(req, "packet")))) };
    case "crc16":
      return { ok: true, crc: crc16(hexArg(arg(req, "data"), "data")) };
    case "epoch2time": {
      const ep = arg(req, "ep");
      if (!Array.isArray(ep)) throw new InvalidValue("ep: expected a list");
      return { ok: true, time: epoch2time(ep) };
    }
    case "gpst2time":
      return { ok: true, time: gpst2time(arg(req, "week") as number, arg(req, "sec") as number) };
    case "time2gps": {
      const [week, msec] = time2gps(arg(req, "time") as number);
      return { ok: true, week, msec };
    }
    case "stream":
      return stream(hexArg(arg(req, "data"), "data"), req.chunks);
    case "fingerprint": {
      const commands: Record<string, number> = {};
      for (const info of COMMANDS.values()) commands[info.name] = info.fingerprint;
      return { ok: true, revision: FINGERPRINT, commands };
    }
    case "supports": {
      const pod = arg(req, "pod");
      const order = arg(req, "order");
      if (!isInt(pod) || !isInt(order) || pod < 0 || pod > 255 || order < 0 || order > 255) {
        return { ok: false, error: "invalid_value", message: "pod and order are integers 0..255" };
      }
      return { ok: true, supported: supports(pod, order) };
    }
    default:
      throw new BadRequest(`unknown op '${op}'`);
  }
}

function stream(data: Uint8Array, chunks: unknown): Answer {
  const sizes = chunks ?? [];
  if (!Array.isArray(sizes) || !sizes.every((n) => isInt(n) && n >= 0)) {
    return { ok: false, error: "bad_request", message: "chunks: a list of non-negative integers" };
  }
  const parser = new StreamParser();
  const frames: Uint8Array[] = [];
  let pos = 0;
  for (const n of sizes as number[]) {
    frames.push(...parser.feed(data.subarray(pos, pos + n)));
    pos += n;
  }
  frames.push(...parser.feed(data.subarray(pos)), ...parser.finish());
  return { ok: true, frames: frames.map(toHex), skipped_bytes: parser.skippedBytes, crc_errors: parser.crcErrors };
}

function answer(line: string): Answer {
  let req: unknown;
  try {
    req = parseJson(line);
  } catch (e) {
    return { ok: false, error: "bad_request", message: `not JSON: ${(e as Error).message}` };
  }
  if (typeof req !== "object" || req === null || Array.isArray(req) || !("op" in req) || typeof req.op !== "string") {
    return { ok: false, error: "bad_request", message: "a request is an object with an 'op'" };
  }
  try {
    return run(req, req.op);
  } catch (e) {
    if (e instanceof GcuError) return { ok: false, error: e.kind, message: e.message };
    if (e instanceof BadRequest) return { ok: false, error: "bad_request", message: e.message };
    throw e;
  }
}

function main(): void {
  let pending: Buffer = Buffer.alloc(0);
  const decoder = new TextDecoder();
  const out: string[] = [];
  const flush = (): void => {
    if (out.length > 0) {
      process.stdout.write(out.join(""));
      out.length = 0;
    }
  };
  const handle = (raw: Buffer): void => {
    const line = decoder.decode(raw).trim();
    if (line !== "") out.push(JSON.stringify(answer(line)) + "\n");
  };
  process.stdin.on("data", (chunk: Buffer) => {
    pending = pending.length === 0 ? chunk : Buffer.concat([pending, chunk]);
    let start = 0;
    for (let nl = pending.indexOf(10, start); nl !== -1; nl = pending.indexOf(10, start)) {
      handle(pending.subarray(start, nl));
      start = nl + 1;
    }
    pending = pending.subarray(start);
    flush();
  });
  process.stdin.on("end", () => {
    if (pending.length > 0) handle(pending);
    flush();
  });
}

main();
