// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.2 packets as plain dictionaries (the conformance PACKET shape, JSON-ready).
 *
 * @module
 */

import { InvalidValue, MissingField, UnknownField } from "../errors.js";
import { LIMITS, checkInteger, hexByte, show, toHex } from "../fields.js";
import { frameFromDict, frameToDict, hexValue, mapping, noUnknown, optional, take, type PacketDict } from "../dicts.js";
import { COMMANDS, checkCommand, checkFeedback, orderOf, type Command } from "./commands.js";
import {
  HOST_MAIN_FIELDS,
  HOST_SUB_FIELDS,
  GCU_MAIN_FIELDS,
  GCU_SUB_FIELDS,
  type GcuMain,
  type GcuSub,
  type HostMain,
  type HostSub,
} from "./frames.js";
import { VERSION, type Packet } from "./packet.js";

/** The PACKET dictionary of `packet`. */
export function toDict(packet: Packet): PacketDict {
  if (packet.direction === "host") {
    const command = packet.command;
    const base = {
      direction: "host" as const,
      version: packet.version,
      main: frameToDict(HOST_MAIN_FIELDS, packet.main),
      sub: packet.sub === null ? null : frameToDict(HOST_SUB_FIELDS, packet.sub),
    };
    if (command.command === null) {
      return { ...base, order: command.order, command: null, params: null, raw: toHex(command.payload) };
    }
    const order = orderOf(command);
    const values = command as unknown as Readonly<Record<string, number>>;
    const params: Record<string, number> = {};
    for (const p of COMMANDS.get(order)?.params ?? []) {
      if (p.constant === null) {
        params[p.name] = values[p.name];
      }
    }
    return { ...base, order, command: command.command, params };
  }
  const fb = packet.feedback;
  return {
    direction: "gcu",
    version: packet.version,
    main: frameToDict(GCU_MAIN_FIELDS, packet.main),
    sub: packet.sub === null ? null : frameToDict(GCU_SUB_FIELDS, packet.sub),
    order: fb.order,
    command: COMMANDS.get(fb.order)?.name ?? null,
    state: fb.state,
    ...(fb.raw === null ? {} : { raw: toHex(fb.raw) }),
  };
}

/** The packet a PACKET dictionary describes; throws an EncodeError naming the field. */
export function fromDict(obj: unknown): Packet {
  const d = mapping(obj, "packet");
  const direction = take(d, "direction", "packet");
  if (direction !== "host" && direction !== "gcu") {
    throw new InvalidValue(`direction: ${show(direction)} is not 'host' or 'gcu'`);
  }
  noUnknown(d, ["direction", "version", "main", "sub", "order", "command", "raw", direction === "host" ? "params" : "state"], "packet");
  const host = direction === "host";
  const main = frameFromDict(host ? HOST_MAIN_FIELDS : GCU_MAIN_FIELDS, take(d, "main", "packet"), "main");
  const subObj = optional(d, "sub");
  const sub = subObj === null ? null : frameFromDict(host ? HOST_SUB_FIELDS : GCU_SUB_FIELDS, subObj, "sub");
  const version = checkInteger(InvalidValue, "version", take(d, "version", "packet"), 0, 255);
  if (version !== VERSION) {
    throw new InvalidValue(`version: ${String(version)}, but this is a protocol V0.2 (version ${String(VERSION)}) packet`);
  }
  const order = checkInteger(InvalidValue, "order", take(d, "order", "packet"), 0, 255);
  const name = take(d, "command", "packet");
  const info = COMMANDS.get(order);
  if (name !== (info?.name ?? null)) {
    throw new InvalidValue(`command: ${show(name)} does not match order ${hexByte(order)} (${info?.name ?? "undefined"})`);
  }
  const raw = optional(d, "raw");
  if (info !== undefined && raw !== null) {
    throw new UnknownField(`raw: only an undefined order carries raw bytes (order ${hexByte(order)} is ${info.name})`);
  }
  if (info === undefined && raw === null) {
    throw new MissingField(`raw: order ${hexByte(order)} is undefined, its bytes must be given as raw`);
  }
  const payload = raw === null ? null : hexValue(raw, "raw");
  if (host) {
    const params = take(d, "params", "packet");
    let command: Command;
    if (info === undefined) {
      if (params !== null) {
        throw new InvalidValue("params: must be null for an undefined order");
      }
      command = { command: null, order, payload: payload ?? new Uint8Array(0) };
    } else {
      const p = mapping(params, "params");
      const named = info.params.filter((q) => q.constant === null);
      noUnknown(p, named.map((q) => q.name), "params");
      const values: Record<string, unknown> = { command: info.name };
      for (const q of named) {
        const v = checkInteger(InvalidValue, `params.${q.name}`, take(p, q.name, "params"), -(2 ** 31), 2 ** 32 - 1);
        if (q.enum !== null && q.type !== "bytes") {
          checkInteger(InvalidValue, `params.${q.name}`, v, ...LIMITS[q.type]);
        }
        values[q.name] = v;
      }
      command = values as unknown as Command;
      checkCommand(command, InvalidValue);
    }
    return { direction: "host", version: VERSION, main: main as unknown as HostMain, sub: sub as unknown as HostSub | null, command };
  }
  const stateObj = take(d, "state", "packet");
  const state = stateObj === null ? null : checkInteger(InvalidValue, "state", stateObj, 0, 255);
  const feedback = { order, state, raw: payload };
  checkFeedback(feedback, InvalidValue);
  return { direction: "gcu", version: VERSION, main: main as unknown as GcuMain, sub: sub as unknown as GcuSub | null, feedback };
}
