// Unit tests of the generated TypeScript package, run with Node's test runner (make typescript-unit).
// The packets are the vendor document's own bytes, as conformance/vectors/packets.yaml holds them
// (ids a1-host-example, a2-gcu-example, a5-zoom-to-camera-1-ratio-5000); each has a valid CRC.

import assert from "node:assert/strict";
import { test } from "node:test";

import {
  BadCrc,
  BadHeader,
  BadLength,
  BadParams,
  CRC16_CHECK,
  GCU_SUB_FIELDS,
  HOST_MAIN_FIELDS,
  InvalidValue,
  StreamParser,
  Truncated,
  UnsupportedVersion,
  crc16,
  decode,
  decodeGcu,
  decodeHost,
  encode,
  enumName,
  epoch2time,
  fromDict,
  fromHex,
  gpst2time,
  hostMain,
  hostPacket,
  inUnits,
  modelName,
  stateName,
  supports,
  time2gps,
  toDict,
  toHex,
  orderOf,
  v0_1,
  v0_2,
  type Command,
  type FieldInfo,
} from "xfgcu";

const HOST_A1 = fromHex(
  "a8e5480002000064009cff0594fb6500c05d700090ff70004008c0f74008010000000000000124f2df6516eeaa16a3a0000013b00c0615e608582f00000000000000000000005d1b",
) as Uint8Array;
const GCU_A2 = fromHex(
  "8a5e4900021201800cfef401ddfc20004a18ffffa5034718ffff0100feff00000000000000011f322900000617000024f2df6516eeaa16a3a000002b0114000000000800002000ec85",
) as Uint8Array;
const ZOOM_TO = "a8e54b00020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000025018813730c";

function field(fields: readonly FieldInfo[], name: string): FieldInfo {
  const f = fields.find((x) => x.name === name);
  assert.ok(f, name);
  return f;
}

function reseal(data: Uint8Array): Uint8Array {
  const out = data.slice();
  const crc = crc16(out, 0, out.length - 2);
  out[out.length - 2] = crc >> 8;
  out[out.length - 1] = crc & 0xff;
  return out;
}

await test("CRC-16/XMODEM of the check string", () => {
  assert.equal(crc16(new TextEncoder().encode("123456789")), 0x31c3);
  assert.equal(CRC16_CHECK, 0x31c3);
});

await test("the document's host example decodes to its stated values and re-encodes", () => {
  const pkt = decodeHost(HOST_A1);
  assert.equal(pkt.version, 2);
  assert.equal(pkt.main.pitch_control, 100);
  assert.equal(pkt.main.yaw_control, -100);
  assert.equal(pkt.main.carrier_roll, -1132);
  assert.equal(inUnits(field(HOST_MAIN_FIELDS, "carrier_roll"), pkt.main.carrier_roll), -11.32);
  assert.deepEqual(pkt.main.status, { ins_valid: 1, reserved_b1: 0, control_valid: 1, reserved_b3_7: 0 });
  assert.ok(pkt.sub);
  assert.equal(pkt.sub.carrier_lon, 1709175332);
  assert.deepEqual(pkt.command, { command: "null" });
  assert.equal(toHex(encode(pkt)), toHex(HOST_A1));
});

await test("the document's GCU example: mode, pod code, distance, shutter feedback", () => {
  const pkt = decodeGcu(GCU_A2);
  assert.equal(enumName("pod_mode", pkt.main.mode), "HEAD_FOLLOW");
  assert.ok(pkt.sub);
  assert.equal(modelName(pkt.sub.pod_code), "D-90AI");
  assert.equal(inUnits(field(GCU_SUB_FIELDS, "target_distance"), pkt.sub.target_distance), 589.4);
  assert.deepEqual(pkt.feedback, { order: 0x20, state: 0, raw: null });
  assert.equal(stateName(pkt.feedback), "success");
  assert.equal(toHex(encode(pkt)), toHex(GCU_A2));
});

await test("a zoom_to built from the API gives the document's bytes", () => {
  const pkt = hostPacket({ main: hostMain({ sub_request: 1 }), command: { command: "zoom_to", cameras: 0x01, zoom: 5000 } });
  assert.equal(toHex(encode(pkt)), ZOOM_TO);
  assert.deepEqual(decode(encode(pkt)), pkt);
});

await test("decode errors come in the documented order", () => {
  assert.throws(() => decode(new Uint8Array([0x00, 0x00])), BadHeader);
  assert.throws(() => decode(new Uint8Array([0xa8, 0xe5, 0x48])), Truncated);
  assert.throws(() => decode(HOST_A1.subarray(0, 50)), Truncated);
  const long = new Uint8Array([...HOST_A1, 0]);
  assert.throws(() => decode(long), BadLength);
  const badLen = HOST_A1.slice();
  badLen[2] = 10;
  assert.throws(() => decode(badLen), BadLength);
  const badCrc = HOST_A1.slice();
  badCrc[10] ^= 1;
  assert.throws(() => decode(badCrc), BadCrc);
  const v9 = HOST_A1.slice();
  v9[4] = 9;
  assert.throws(() => decode(reseal(v9)), UnsupportedVersion);
  const zoom = fromHex(ZOOM_TO) as Uint8Array;
  zoom[71] = 0;
  zoom[72] = 0;
  assert.throws(() => decode(reseal(zoom)), BadParams); // zoom 0 is in neither range
  assert.throws(() => decodeHost(GCU_A2), BadHeader);
  assert.throws(() => decodeGcu(HOST_A1), (e: unknown) => e instanceof BadHeader && (e.kind as string) === "bad_header");
});

await test("encode rejects values by name; strict enforces the documented ranges", () => {
  const pkt = hostPacket({ main: hostMain({ roll_control: 40000 }) });
  assert.throws(() => encode(pkt), (e: unknown) => e instanceof InvalidValue && e.message.includes("host_main.roll_control"));
  const pitch = hostPacket({ main: hostMain({ carrier_pitch: 9001 }) });
  assert.equal(encode(pitch).length, 72);
  assert.throws(() => encode(pitch, { strict: true }), InvalidValue);
  assert.throws(() => encode(hostPacket({ command: { command: "zoom_to", cameras: 1, zoom: 0 } })), InvalidValue);
  assert.throws(() => encode(hostPacket({ command: { command: null, order: 0x25, payload: new Uint8Array(3) } })), InvalidValue);
});

await test("a command object that names no command of its version is an InvalidValue, not order 0", () => {
  // Built by hand (not by fromDict), as JavaScript callers and casts can: a misspelt name, a name
  // Object.prototype has, a V0.2 command in a V0.1 packet, and no name at all.
  const misspelt = { command: "zoom_too", cameras: 1, zoom: 5000 } as unknown as Command;
  const inherited = { command: "toString" } as unknown as Command;
  const nameless = {} as unknown as Command;
  for (const command of [misspelt, inherited, nameless]) {
    const named = (e: unknown): boolean => e instanceof InvalidValue && e.message.startsWith("command: ");
    assert.throws(() => encode(hostPacket({ command })), named);
    assert.throws(() => {
      v0_2.checkCommand(command);
    }, named);
    assert.throws(() => orderOf(command), named);
    assert.throws(() => toDict(hostPacket({ command })), named);
  }
  assert.throws(() => {
    v0_2.checkCommand(misspelt, BadParams);
  }, BadParams);
  const newer = { command: "time_zone", zone: 8 } as unknown as v0_1.Command;
  assert.throws(
    () => v0_1.encode(v0_1.hostPacket({ command: newer })),
    (e: unknown) => e instanceof InvalidValue && e.message.includes('"time_zone"') && e.message.includes("V0.1"),
  );
  // what is defined still encodes, in both versions
  assert.equal(encode(hostPacket({ command: { command: "time_zone", zone: 8 } })).length, 73);
  assert.equal(v0_1.encode(v0_1.hostPacket({ command: { command: "zoom_to", cameras: 1, zoom: 5000 } })).length, 75);
});

await test("PACKET dictionaries round-trip, and V0.1 is chosen by the version byte", () => {
  const dict = toDict(decode(GCU_A2));
  assert.equal(toHex(encode(fromDict(JSON.parse(JSON.stringify(dict)) as unknown))), toHex(GCU_A2));
  const v1 = GCU_A2.slice();
  v1[4] = 1;
  const old = decode(reseal(v1));
  assert.equal(old.version, v0_1.VERSION);
  assert.ok(old.direction === "gcu" && old.sub !== null);
  assert.ok("reserved_41_42" in old.sub);
  assert.equal(toHex(encode(old)), toHex(reseal(v1)));
  assert.throws(() => fromDict({ ...dict, version: 7 }), InvalidValue);
  assert.throws(() => fromDict({ ...dict, extra: 1 }), (e: unknown) => e instanceof Error && "kind" in e && e.kind === "unknown_field");
});

await test("V0.1 is V0.2 where the two are the same, and its own where they differ", () => {
  // the same: V0.2's functions and tables, re-exported
  assert.equal(v0_1.hostMain, v0_2.hostMain);
  assert.equal(v0_1.HOST_SUB_FIELDS, v0_2.HOST_SUB_FIELDS);
  assert.equal(v0_1.checkZoomTo, v0_2.checkZoomTo);
  assert.equal(v0_1.PodCode, v0_2.PodCode);
  assert.equal(v0_1.COMMANDS.get(0x25), v0_2.COMMANDS.get(0x25));
  // what differs: the GCU main frame (camera_status, and 0x10 is FPV), palette's command
  assert.notEqual(v0_1.GCU_MAIN_FIELDS, v0_2.GCU_MAIN_FIELDS);
  assert.notEqual(v0_1.COMMANDS.get(0x2a), v0_2.COMMANDS.get(0x2a));
  const fpv = GCU_A2.slice();
  fpv[4] = 1;
  fpv[5] = 0x10;
  const old = v0_1.decodeGcu(reseal(fpv));
  assert.ok("camera_status" in old.main && !("pod_status" in old.main));
  assert.equal(v0_1.enumName("pod_mode", old.main.mode), "FPV");
  assert.equal(enumName("pod_mode", 0x10), "ANGLE_CONTROL");
  assert.equal(v0_1.stateName(old.feedback), "success");
  assert.equal(toHex(v0_1.encode(old)), toHex(reseal(fpv)));
  // a command V0.1 shares is decoded by V0.2's code, under V0.1's version byte
  const zoom = fromHex(ZOOM_TO) as Uint8Array;
  zoom[4] = 1;
  const pkt = v0_1.decodeHost(reseal(zoom));
  assert.deepEqual(pkt.command, { command: "zoom_to", cameras: 1, zoom: 5000 });
  assert.equal(toHex(v0_1.encode(pkt)), toHex(reseal(zoom)));
});

await test("StreamParser finds packets in garbage, in any chunking, with its counters", () => {
  const garbage = new Uint8Array([0x00, 0xa8, 0xe5, 0x01, 0x8a, 0x55]);
  const stream = new Uint8Array([...garbage, ...HOST_A1, 0x8a, ...GCU_A2, ...garbage]);
  for (const chunk of [1, 7, 100, stream.length]) {
    const parser = new StreamParser();
    const frames: Uint8Array[] = [];
    for (let i = 0; i < stream.length; i += chunk) {
      frames.push(...parser.feed(stream.subarray(i, i + chunk)));
    }
    frames.push(...parser.finish());
    assert.deepEqual(frames.map(toHex), [toHex(HOST_A1), toHex(GCU_A2)], `chunk ${String(chunk)}`);
    assert.equal(parser.packets, 2);
    assert.equal(parser.skippedBytes, 2 * garbage.length + 1);
    assert.equal(parser.pending, 0);
  }
});

await test("StreamParser: every counter is the same in every chunking (false headers, bad lengths and CRCs, a long false header)", () => {
  let x = 12345;
  const next = (): number => {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x & 0xff;
  };
  const parts: number[] = [];
  for (let i = 0; i < 60; i++) {
    const good = i % 2 === 0 ? HOST_A1 : GCU_A2;
    switch (i % 5) {
      case 0: // a header with an impossible length
        parts.push(0xa8, 0xe5, 0x10, 0x00);
        break;
      case 1: // a packet with a bad CRC
        parts.push(...good.subarray(0, good.length - 1), good[good.length - 1] ^ 1);
        break;
      case 2: // a false header claiming 257 bytes, cut short by the next packet
        parts.push(0x8a, 0x5e, 0x01, 0x01, 0x02);
        break;
      default:
        for (let k = next() % 40; k > 0; k--) parts.push(next());
    }
    parts.push(...good);
  }
  parts.push(0xa8, 0xe5, 0x48); // an incomplete candidate at the end
  const stream = Uint8Array.from(parts);
  const run = (chunk: number): string => {
    const parser = new StreamParser();
    const frames: Uint8Array[] = [];
    for (let i = 0; i < stream.length; i += chunk) {
      frames.push(...parser.feed(stream.subarray(i, i + chunk)));
      assert.ok(parser.pending <= 257);
    }
    frames.push(...parser.finish());
    const counters = [parser.packets, parser.skippedBytes, parser.garbageRuns, parser.crcErrors, parser.badLengths, parser.incomplete, parser.pending];
    return JSON.stringify([frames.map(toHex), counters]);
  };
  const whole = run(stream.length);
  const [frames, counters] = JSON.parse(whole) as [string[], number[]];
  assert.ok(frames.length >= 60 && counters[3] >= 12 && counters[4] >= 12 && counters[5] >= 1, whole.slice(-80));
  for (const chunk of [1, 2, 3, 5, 64, 257, 4096]) {
    assert.equal(run(chunk), whole, `chunk ${String(chunk)}`);
  }
});

await test("GPS time, support matrix", () => {
  assert.equal(epoch2time([1980, 1, 6, 0, 0, 0]), 315964800);
  assert.equal(gpst2time(0, 0), 315964800);
  assert.deepEqual(time2gps(315964800 + 604800 + 1), [1, 1000]);
  assert.throws(() => epoch2time([2021, 2, 29, 0, 0, 0]), InvalidValue);
  assert.equal(supports(41, 0x25), true);
  assert.equal(supports(41, 0x99), false);
});
