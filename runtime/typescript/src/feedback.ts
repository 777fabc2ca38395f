// SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * The GCU's order byte and execution state, the same in every protocol version: each version's
 * commands.ts calls these with its own table of commands (its COMMANDS), so that only the table
 * is generated per version.
 *
 * @module
 */

import { BadParams, type ErrorClass } from "./errors.js";
import { checkBytes, checkInteger, hexByte } from "./fields.js";
import { MAX_LENGTH, MIN_LENGTH } from "./framing.js";

/**
 * The GCU's order byte and execution state.
 *
 * `state` is null when the GCU sent no execution state. For an order the spec does not define,
 * `raw` holds the bytes after the order and `state` is null; otherwise `raw` is null.
 */
export interface Feedback {
  order: number;
  state: number | null;
  raw: Uint8Array | null;
}

/** What the feedback of a command depends on: a version's CommandInfo has it. */
export interface StateInfo<Name extends string = string> {
  readonly name: Name;
  /** The named execution states. */
  readonly states: ReadonlyMap<number, string>;
  /** True when any state that is not named is an NN mask of failed cameras. */
  readonly failedCameras: boolean;
  /** True when the GCU may answer this order with an execution state byte. */
  readonly hasState: boolean;
}

/** A version's commands by order code. */
export type StateTable<Name extends string = string> = ReadonlyMap<number, StateInfo<Name>>;

/** The most bytes a packet carries after its order byte. */
const MAX_RAW = MAX_LENGTH - MIN_LENGTH;

/** Throws `err` unless `feedback` can be encoded with the commands of `table`. */
export function checkFeedbackIn(table: StateTable, feedback: Feedback, err: ErrorClass): void {
  checkInteger(err, "order", feedback.order, 0, 255);
  const known = table.get(feedback.order);
  if (known === undefined) {
    if (feedback.state !== null) {
      throw new err(`order ${hexByte(feedback.order)} is not defined; give its bytes as raw, not state`);
    }
    if (feedback.raw === null) {
      throw new err(`order ${hexByte(feedback.order)} is not defined: raw is required`);
    }
    checkBytes(err, "raw", feedback.raw, MAX_RAW, false);
    return;
  }
  if (feedback.raw !== null) {
    throw new err(`order ${hexByte(feedback.order)} is ${known.name}: raw is only for undefined orders`);
  }
  if (feedback.state !== null) {
    if (!known.hasState) {
      throw new err(`${known.name}: has no execution state`);
    }
    checkInteger(err, "state", feedback.state, 0, 255);
  }
}

/** The feedback of `order` from the bytes after it, `data[start .. end)`; BadParams if they do not fit the commands of `table`. */
export function readFeedbackIn(table: StateTable, order: number, data: Uint8Array, start: number, end: number): Feedback {
  const known = table.get(order);
  if (known === undefined) {
    return { order, state: null, raw: data.slice(start, end) };
  }
  if (start === end) {
    return { order, state: null, raw: null };
  }
  if (end - start !== 1 || !known.hasState) {
    throw new BadParams(`${known.name}: ${String(end - start)} execution state bytes, expected ${known.hasState ? "1" : "0"}`);
  }
  return { order, state: data[start], raw: null };
}

/** The name of the command of `order` in `table`, or null. */
export function commandNameIn<Name extends string>(table: StateTable<Name>, order: number): Name | null {
  return table.get(order)?.name ?? null;
}

/** What the execution state means under `table`: its name, "failed_cameras", or null (no state, or unnamed). */
export function stateNameIn(table: StateTable, feedback: Feedback): string | null {
  const known = table.get(feedback.order);
  if (known === undefined || feedback.state === null) {
    return null;
  }
  return known.states.get(feedback.state) ?? (known.failedCameras ? "failed_cameras" : null);
}

/** The NN mask of the cameras that failed (bit n = camera n+1) under `table`; 0 unless the state is one. */
export function failedCamerasIn(table: StateTable, feedback: Feedback): number {
  const known = table.get(feedback.order);
  if (known === undefined || feedback.state === null || !known.failedCameras || known.states.has(feedback.state)) {
    return 0;
  }
  return feedback.state;
}
