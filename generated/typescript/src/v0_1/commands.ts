// Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.1 commands (host order byte 69 and parameters) and feedback (GCU
 * order and execution state).
 *
 * A command is an object whose `command` property names it and whose other properties are
 * its named parameters: `{ command: "zoom_to", cameras: 0x01, zoom: 5000 }`. Constant
 * parameter bytes are written and checked by the codec and have no property. Parameter values
 * are checked on encode (InvalidValue) and on decode (BadParams). An order the spec does not
 * define is kept as an {@link UnknownCommand} / a {@link Feedback} with `raw` bytes.
 *
 * A command the newest version (V0.2) has with the same name, order and parameters (and
 * the same enums) is that version's: its interface, its check and its entry in COMMANDS are
 * re-exported, and its parameters are written and read by that version's code
 * (generator/model.py Spec.command_same). So is UnknownCommand, which every version shares. The
 * tables (Order, COMMANDS, ORDER_OF) are this version's.
 *
 * @module
 */

import { BadParams, InvalidValue, type ErrorClass, type GcuError } from "../errors.js";
import { badInteger, checkBytes, checkInteger, hexByte, outOfRanges, show, type FieldInfo } from "../fields.js";
import { checkFeedbackIn, commandNameIn, failedCamerasIn, readFeedbackIn, stateNameIn, type Feedback } from "../feedback.js";
import {
  COMMANDS as NEWEST_COMMANDS,
  readParams as newestReadParams,
  writeParams as newestWriteParams,
  checkGazeGuide,
  checkTrack,
  checkClickToAim,
  checkShutter,
  checkRecord,
  checkZoomIn,
  checkZoomOut,
  checkZoomStop,
  checkZoomTo,
  checkNightVision,
  checkOsd,
  checkLighting,
  checkRanging,
  type UnknownCommand,
  type Null,
  type Calibration,
  type Neutral,
  type HeadLock,
  type HeadFollow,
  type Orthoview,
  type EulerControl,
  type GazeGuide,
  type GazeLock,
  type Track,
  type ClickToAim,
  type Shutter,
  type Record,
  type ZoomIn,
  type ZoomOut,
  type ZoomStop,
  type ZoomTo,
  type Focus,
  type NightVision,
  type Osd,
  type Lighting,
  type Ranging,
} from "../v0_2/commands.js";

export {
  checkGazeGuide,
  checkTrack,
  checkClickToAim,
  checkShutter,
  checkRecord,
  checkZoomIn,
  checkZoomOut,
  checkZoomStop,
  checkZoomTo,
  checkNightVision,
  checkOsd,
  checkLighting,
  checkRanging,
  type UnknownCommand,
  type Null,
  type Calibration,
  type Neutral,
  type HeadLock,
  type HeadFollow,
  type Orthoview,
  type EulerControl,
  type GazeGuide,
  type GazeLock,
  type Track,
  type ClickToAim,
  type Shutter,
  type Record,
  type ZoomIn,
  type ZoomOut,
  type ZoomStop,
  type ZoomTo,
  type Focus,
  type NightVision,
  type Osd,
  type Lighting,
  type Ranging,
};

export type { Feedback };

/** The most bytes a packet carries after its order byte (bytes 70..S-3). */
export const MAX_PAYLOAD = 185;

/** The order codes (byte 69) the spec defines. */
export const Order = Object.freeze({
  NULL: 0x00,
  CALIBRATION: 0x01,
  NEUTRAL: 0x03,
  FPV: 0x10,
  HEAD_LOCK: 0x11,
  HEAD_FOLLOW: 0x12,
  ORTHOVIEW: 0x13,
  EULER_CONTROL: 0x14,
  GAZE_GUIDE: 0x15,
  GAZE_LOCK: 0x16,
  TRACK: 0x17,
  CLICK_TO_AIM: 0x1A,
  SHUTTER: 0x20,
  RECORD: 0x21,
  ZOOM_IN: 0x22,
  ZOOM_OUT: 0x23,
  ZOOM_STOP: 0x24,
  ZOOM_TO: 0x25,
  FOCUS: 0x26,
  PALETTE: 0x2A,
  NIGHT_VISION: 0x2B,
  OSD: 0x73,
  PIP: 0x74,
  LIGHTING: 0x80,
  RANGING: 0x81,
} as const);

/**
 * FPV (order 0x10). Roll and pitch are desired Euler angles, yaw the desired relative angle.
 */
export interface Fpv {
  readonly command: "fpv";
}

/**
 * Palette (order 0x2A). The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal)
 * mask.
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface Palette {
  readonly command: "palette";
  /** u8, [0, 100]. TT: desired palette mode; 0x00 - next palette option */
  palette: number;
}

/**
 * Pic-in-pic (order 0x74).
 */
export interface Pip {
  readonly command: "pip";
  /** u8, [0, 0]. TT: 0x00 - next pic-in-pic option (the only value before V2.0.5) */
  mode: number;
}

/** The command of a host packet. */
export type Command =
  | Null
  | Calibration
  | Neutral
  | Fpv
  | HeadLock
  | HeadFollow
  | Orthoview
  | EulerControl
  | GazeGuide
  | GazeLock
  | Track
  | ClickToAim
  | Shutter
  | Record
  | ZoomIn
  | ZoomOut
  | ZoomStop
  | ZoomTo
  | Focus
  | Palette
  | NightVision
  | Osd
  | Pip
  | Lighting
  | Ranging
  | UnknownCommand;

/** The name of a command the spec defines. */
export type CommandName = NonNullable<Command["command"]>;

/** What the spec says about a command. */
export interface CommandInfo {
  readonly name: CommandName;
  readonly order: number;
  /** The document's title. */
  readonly title: string;
  /** Parameter bytes of the host packet, constant bytes included. */
  readonly paramSize: number;
  /** The wire fingerprint: 32 bits over its name, order, parameter layout and validity. */
  readonly fingerprint: number;
  /** Every parameter byte run, constants included (they have `constant` set), in wire order. */
  readonly params: readonly FieldInfo[];
  /** The named execution states. */
  readonly states: ReadonlyMap<number, string>;
  /** True when any state that is not named is an NN mask of failed cameras. */
  readonly failedCameras: boolean;
  /** True when the GCU may answer this order with an execution state byte. */
  readonly hasState: boolean;
  readonly doc: string;
}

/** V0.2's entry of `order`, a command that is the same in both versions (see the module's comment). */
function shared(order: number): CommandInfo {
  const info = NEWEST_COMMANDS.get(order);
  if (info === undefined) {
    throw new Error(`order ${hexByte(order)} is not one of V0.2`); // the generator shares only commands V0.2 has
  }
  return info as CommandInfo; // its name is a command name of this version too
}

/** Every command the spec defines, by order code. */
export const COMMANDS: ReadonlyMap<number, CommandInfo> = new Map<number, CommandInfo>([
  [0x00, shared(0x00)],
  [0x01, shared(0x01)],
  [0x03, shared(0x03)],
  [
    0x10,
    {
      name: "fpv",
      order: 0x10,
      title: "FPV",
      paramSize: 0,
      fingerprint: 0xf87279f6,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Roll and pitch are desired Euler angles, yaw the desired relative angle.",
    },
  ],
  [0x11, shared(0x11)],
  [0x12, shared(0x12)],
  [0x13, shared(0x13)],
  [0x14, shared(0x14)],
  [0x15, shared(0x15)],
  [0x16, shared(0x16)],
  [0x17, shared(0x17)],
  [0x1A, shared(0x1A)],
  [0x20, shared(0x20)],
  [0x21, shared(0x21)],
  [0x22, shared(0x22)],
  [0x23, shared(0x23)],
  [0x24, shared(0x24)],
  [0x25, shared(0x25)],
  [0x26, shared(0x26)],
  [
    0x2A,
    {
      name: "palette",
      order: 0x2A,
      title: "Palette",
      paramSize: 2,
      fingerprint: 0xcaf7d145,
      params: [
        {
          name: "",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: 2,
          cameraMask: false,
          doc: "",
        },
        {
          name: "palette",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 100]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: desired palette mode; 0x00 - next palette option",
        },
      ],
      states: new Map([[0x00, "success"], [0x02, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask.",
    },
  ],
  [0x2B, shared(0x2B)],
  [0x73, shared(0x73)],
  [
    0x74,
    {
      name: "pip",
      order: 0x74,
      title: "Pic-in-pic",
      paramSize: 1,
      fingerprint: 0x8b82a0d0,
      params: [
        {
          name: "mode",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 0]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: 0x00 - next pic-in-pic option (the only value before V2.0.5)",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [0x80, shared(0x80)],
  [0x81, shared(0x81)],
]);

/** The order code of each command name. */
export const ORDER_OF: { readonly [name in CommandName]: number } = {
  null: 0x00,
  calibration: 0x01,
  neutral: 0x03,
  fpv: 0x10,
  head_lock: 0x11,
  head_follow: 0x12,
  orthoview: 0x13,
  euler_control: 0x14,
  gaze_guide: 0x15,
  gaze_lock: 0x16,
  track: 0x17,
  click_to_aim: 0x1A,
  shutter: 0x20,
  record: 0x21,
  zoom_in: 0x22,
  zoom_out: 0x23,
  zoom_stop: 0x24,
  zoom_to: 0x25,
  focus: 0x26,
  palette: 0x2A,
  night_vision: 0x2B,
  osd: 0x73,
  pip: 0x74,
  lighting: 0x80,
  ranging: 0x81,
};

/** The error for a command object whose `command` is no command name of this version (nor null). */
function unknownName(err: ErrorClass, command: unknown): GcuError {
  const name = (command as { command: unknown }).command;
  return new err(`command: ${show(name)} is not a command of protocol V0.1 (an undefined order is given as { command: null, order, payload })`);
}

/** The order byte of `command`; InvalidValue when its `command` names no command of this version. */
export function orderOf(command: Command): number {
  if (command.command === null) {
    return command.order;
  }
  const order: number | undefined = ORDER_OF[command.command]; // undefined, or inherited (toString), for no name of it
  if (typeof order !== "number") {
    throw unknownName(InvalidValue, command);
  }
  return order;
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkPalette(command: Palette, err: ErrorClass): void {
  if ((command.palette & 0xff) !== command.palette) throw badInteger(err, "palette.palette", command.palette, 0, 255);
  if (!(command.palette >= 0 && command.palette <= 100)) throw outOfRanges(err, "palette.palette", command.palette, [[0, 100]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkPip(command: Pip, err: ErrorClass): void {
  if ((command.mode & 0xff) !== command.mode) throw badInteger(err, "pip.mode", command.mode, 0, 255);
  if (!(command.mode >= 0 && command.mode <= 0)) throw outOfRanges(err, "pip.mode", command.mode, [[0, 0]]);
}

/**
 * Throws `err` (InvalidValue by default) unless `command` can be encoded: its `command` a name of
 * this version, its parameters within their ranges and enums, an unknown order really undefined
 * and its payload at most 185 bytes.
 */
export function checkCommand(command: Command, err: ErrorClass = InvalidValue): void {
  switch (command.command) {
    case "gaze_guide":
      checkGazeGuide(command, err);
      return;
    case "track":
      checkTrack(command, err);
      return;
    case "click_to_aim":
      checkClickToAim(command, err);
      return;
    case "shutter":
      checkShutter(command, err);
      return;
    case "record":
      checkRecord(command, err);
      return;
    case "zoom_in":
      checkZoomIn(command, err);
      return;
    case "zoom_out":
      checkZoomOut(command, err);
      return;
    case "zoom_stop":
      checkZoomStop(command, err);
      return;
    case "zoom_to":
      checkZoomTo(command, err);
      return;
    case "palette":
      checkPalette(command, err);
      return;
    case "night_vision":
      checkNightVision(command, err);
      return;
    case "osd":
      checkOsd(command, err);
      return;
    case "pip":
      checkPip(command, err);
      return;
    case "lighting":
      checkLighting(command, err);
      return;
    case "ranging":
      checkRanging(command, err);
      return;
    case "null":
    case "calibration":
    case "neutral":
    case "fpv":
    case "head_lock":
    case "head_follow":
    case "orthoview":
    case "euler_control":
    case "gaze_lock":
    case "focus":
      return;
    case null: {
      checkInteger(err, "order", command.order, 0, 255);
      const known = COMMANDS.get(command.order);
      if (known !== undefined) {
        throw new err(`order ${hexByte(command.order)} is ${known.name}; give it as a { command: "${known.name}" } object`);
      }
      checkBytes(err, "payload", command.payload, MAX_PAYLOAD, false);
      return;
    }
    default:
      throw unknownName(err, command);
  }
}

/** The number of parameter bytes of `command` (checked). */
export function paramsLength(command: Command): number {
  return command.command === null ? command.payload.length : (COMMANDS.get(orderOf(command))?.paramSize ?? 0);
}

/**
 * Checks `command` as {@link checkCommand} does (InvalidValue naming the first bad parameter)
 * and writes its parameter bytes at `at`, constant bytes included; returns how many.
 */
export function writeParams(command: Command, view: DataView, data: Uint8Array, at: number): number {
  switch (command.command) {
    case "null":
    case "calibration":
    case "neutral":
    case "fpv":
    case "head_lock":
    case "head_follow":
    case "orthoview":
    case "euler_control":
    case "gaze_lock":
      return 0;
    case "gaze_guide":
    case "track":
    case "click_to_aim":
    case "shutter":
    case "record":
    case "zoom_in":
    case "zoom_out":
    case "zoom_stop":
    case "zoom_to":
    case "focus":
    case "night_vision":
    case "osd":
    case "lighting":
    case "ranging":
      return newestWriteParams(command, view, data, at); // the same command: V0.2 writes it
    case "palette":
      checkPalette(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.palette);
      return 2;
    case "pip":
      checkPip(command, InvalidValue);
      view.setUint8(at, command.mode);
      return 1;
    case null:
      checkCommand(command);
      data.set(command.payload, at);
      return command.payload.length;
    default:
      throw unknownName(InvalidValue, command);
  }
}

function badSize(name: string, size: number, expected: number): BadParams {
  return new BadParams(`${name}: ${String(size)} parameter bytes, expected ${String(expected)}`);
}

function badConstant(name: string, offset: number, value: number, expected: number): BadParams {
  return new BadParams(`${name}: parameter byte ${String(offset)} is ${hexByte(value)}, expected ${hexByte(expected)}`);
}

/**
 * The command of `order` from its parameter bytes `data[start .. end)`; BadParams if they do
 * not fit: the order's size first, then its constant bytes, then its ranges and enums.
 */
export function readParams(order: number, view: DataView, data: Uint8Array, start: number, end: number): Command {
  const size = end - start;
  switch (order) {
    case 0x00:
    case 0x01:
    case 0x03:
    case 0x11:
    case 0x12:
    case 0x13:
    case 0x14:
    case 0x15:
    case 0x16:
    case 0x17:
    case 0x1A:
    case 0x20:
    case 0x21:
    case 0x22:
    case 0x23:
    case 0x24:
    case 0x25:
    case 0x26:
    case 0x2B:
    case 0x73:
    case 0x80:
    case 0x81:
      return newestReadParams(order, view, data, start, end) as Command; // the same command: V0.2 reads it
    case 0x10: {
      if (size !== 0) {
        throw badSize("fpv", size, 0);
      }
      return { command: "fpv" };
    }
    case 0x2A: {
      if (size !== 2) {
        throw badSize("palette", size, 2);
      }
      if (view.getUint8(start) !== 0x02) {
        throw badConstant("palette", 0, view.getUint8(start), 0x02);
      }
      const command: Palette = {
        command: "palette",
        palette: view.getUint8(start + 1),
      };
      checkPalette(command, BadParams);
      return command;
    }
    case 0x74: {
      if (size !== 1) {
        throw badSize("pip", size, 1);
      }
      const command: Pip = {
        command: "pip",
        mode: view.getUint8(start),
      };
      checkPip(command, BadParams);
      return command;
    }
    default:
      return { command: null, order, payload: data.slice(start, end) };
  }
}

/** Throws `err` (InvalidValue by default) unless `feedback` can be encoded. */
export function checkFeedback(feedback: Feedback, err: ErrorClass = InvalidValue): void {
  checkFeedbackIn(COMMANDS, feedback, err);
}

/** The feedback of `order` from the bytes after it, `data[start .. end)`; BadParams if they do not fit. */
export function readFeedback(order: number, data: Uint8Array, start: number, end: number): Feedback {
  return readFeedbackIn(COMMANDS, order, data, start, end);
}

/** The name of the command of `order`, or null when the spec does not define it. */
export function commandName(order: number): CommandName | null {
  return commandNameIn(COMMANDS, order);
}

/** What the execution state means: its name, "failed_cameras", or null (no state, or unnamed). */
export function stateName(feedback: Feedback): string | null {
  return stateNameIn(COMMANDS, feedback);
}

/** The NN mask of the cameras that failed (bit n = camera n+1); 0 unless the state is one. */
export function failedCameras(feedback: Feedback): number {
  return failedCamerasIn(COMMANDS, feedback);
}
