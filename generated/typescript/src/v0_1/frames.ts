// Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * The four data frames of protocol V0.1: one interface each, whose properties hold
 * the raw values under their spec names (the PACKET shape of conformance/README.md). Bitfields
 * are objects of their bit fields, reserved bits included, so that nothing is lost.
 *
 * A frame or bitfield the newest version (V0.2) has with the same name, layout, ranges and
 * enums is that version's, re-exported from its module (generator/model.py Spec.frame_same,
 * bitfield_same).
 *
 * @module
 */

import { InvalidValue } from "../errors.js";
import { badInteger, checkBytes, outOfRanges, type FieldInfo } from "../fields.js";

export {
  packHostMainStatus,
  unpackHostMainStatus,
  HOST_MAIN_FIELDS,
  hostMain,
  readHostMain,
  checkHostMain,
  writeHostMain,
  type HostMainStatus,
  type HostMain,
} from "../v0_2/frames.js";

export {
  HOST_SUB_FIELDS,
  hostSub,
  readHostSub,
  checkHostSub,
  writeHostSub,
  type HostSub,
} from "../v0_2/frames.js";

/** The bits of gcu_main.camera_status (6-7). */
export interface GcuMainCameraStatus {
  /** Bit 0. 0 - tracking fail; 1 - tracking success */
  tracking_success: number;
  /** Bits 1-6 (reserved). Reserved */
  reserved_b1_6: number;
  /** Bit 7. 0 - range and target coordinate invalid; 1 - valid */
  range_valid: number;
  /** Bit 8. 0 - ranging off; 1 - ranging on */
  ranging_on: number;
  /** Bit 9. 0 - night vision off; 1 - night vision on */
  night_vision_on: number;
  /** Bit 10. 0 - lighting off; 1 - lighting on */
  lighting_on: number;
  /** Bit 11 (reserved). Reserved (exposure mode before V0.1) */
  reserved_b11: number;
  /** Bit 12. 0 - downward power-on; 1 - upward power-on */
  upward_power_on: number;
  /** Bits 13-15 (reserved). Reserved */
  reserved_b13_15: number;
}

/** The raw u16 of `bits`; each bit field must fit its width (InvalidValue otherwise). */
export function packGcuMainCameraStatus(bits: GcuMainCameraStatus): number {
  if ((bits.tracking_success & 0x1) !== bits.tracking_success) throw badInteger(InvalidValue, "gcu_main.camera_status.tracking_success", bits.tracking_success, 0, 1);
  if ((bits.reserved_b1_6 & 0x3f) !== bits.reserved_b1_6) throw badInteger(InvalidValue, "gcu_main.camera_status.reserved_b1_6", bits.reserved_b1_6, 0, 63);
  if ((bits.range_valid & 0x1) !== bits.range_valid) throw badInteger(InvalidValue, "gcu_main.camera_status.range_valid", bits.range_valid, 0, 1);
  if ((bits.ranging_on & 0x1) !== bits.ranging_on) throw badInteger(InvalidValue, "gcu_main.camera_status.ranging_on", bits.ranging_on, 0, 1);
  if ((bits.night_vision_on & 0x1) !== bits.night_vision_on) throw badInteger(InvalidValue, "gcu_main.camera_status.night_vision_on", bits.night_vision_on, 0, 1);
  if ((bits.lighting_on & 0x1) !== bits.lighting_on) throw badInteger(InvalidValue, "gcu_main.camera_status.lighting_on", bits.lighting_on, 0, 1);
  if ((bits.reserved_b11 & 0x1) !== bits.reserved_b11) throw badInteger(InvalidValue, "gcu_main.camera_status.reserved_b11", bits.reserved_b11, 0, 1);
  if ((bits.upward_power_on & 0x1) !== bits.upward_power_on) throw badInteger(InvalidValue, "gcu_main.camera_status.upward_power_on", bits.upward_power_on, 0, 1);
  if ((bits.reserved_b13_15 & 0x7) !== bits.reserved_b13_15) throw badInteger(InvalidValue, "gcu_main.camera_status.reserved_b13_15", bits.reserved_b13_15, 0, 7);
  return (bits.tracking_success | (bits.reserved_b1_6 << 1) | (bits.range_valid << 7) | (bits.ranging_on << 8) | (bits.night_vision_on << 9) | (bits.lighting_on << 10) | (bits.reserved_b11 << 11) | (bits.upward_power_on << 12) | (bits.reserved_b13_15 << 13)) >>> 0;
}

/** The bit fields of a raw gcu_main.camera_status. */
export function unpackGcuMainCameraStatus(raw: number): GcuMainCameraStatus {
  return {
    tracking_success: raw & 0x01,
    reserved_b1_6: (raw >>> 1) & 0x3F,
    range_valid: (raw >>> 7) & 0x01,
    ranging_on: (raw >>> 8) & 0x01,
    night_vision_on: (raw >>> 9) & 0x01,
    lighting_on: (raw >>> 10) & 0x01,
    reserved_b11: (raw >>> 11) & 0x01,
    upward_power_on: (raw >>> 12) & 0x01,
    reserved_b13_15: (raw >>> 13) & 0x07,
  };
}

/** Main data frame from the GCU. (bytes 5-36) */
export interface GcuMain {
  /** Byte 5, u8, enum PodMode. Pod operating mode. */
  mode: number;
  /** Bytes 6-7, u16. Pod status (named camera status before V2.0.5). See erratum E-POD-STATUS-BYTE-ORDER. */
  camera_status: GcuMainCameraStatus;
  /** Bytes 8-9, s16, range [-1000, 1000]. Horizontal target-missing; origin at the screen centre, rightward positive. */
  miss_horizontal: number;
  /** Bytes 10-11, s16, range [-1000, 1000]. Vertical target-missing; origin at the screen centre, downward positive. */
  miss_vertical: number;
  /** Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4. */
  rel_angle_x: number;
  /** Bytes 14-15, s16, resolution 0.01 deg, range [-18000, 17999]. Y-axis angle of the camera relative to the carrier. */
  rel_angle_y: number;
  /** Bytes 16-17, s16, resolution 0.01 deg, range [-18000, 17999]. Z-axis angle of the camera relative to the carrier. */
  rel_angle_z: number;
  /** Bytes 18-19, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute roll angle of camera; depends on the carrier's INS data. See erratum E-ROLL-PITCH-RANGES. */
  abs_roll: number;
  /** Bytes 20-21, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute pitch angle of camera, [-18000,18000). See erratum E-ROLL-PITCH-RANGES. */
  abs_pitch: number;
  /** Bytes 22-23, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed. See erratum E-CAMERA-YAW-SIGNED. */
  abs_yaw: number;
  /** Bytes 24-25, s16, resolution 0.01 deg/s. X-axis absolute angular velocity of camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
  ang_vel_x: number;
  /** Bytes 26-27, s16, resolution 0.01 deg/s. Y-axis absolute angular velocity of camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
  ang_vel_y: number;
  /** Bytes 28-29, s16, resolution 0.01 deg/s. Z-axis absolute angular velocity of camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
  ang_vel_z: number;
  /** Bytes 30-36, bytes[7]. Reserved */
  reserved_30_36: Uint8Array;
}

/** What the spec says about each field of GcuMain, in wire order. */
export const GCU_MAIN_FIELDS: readonly FieldInfo[] = [
  {
    name: "mode",
    offset: 5,
    type: "u8",
    size: 1,
    scale: null,
    unit: "",
    decimals: 0,
    enum: "pod_mode",
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Pod operating mode.",
  },
  {
    name: "camera_status",
    offset: 6,
    type: "u16",
    size: 2,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [
      { name: "tracking_success", lsb: 0, width: 1, reserved: false, doc: "0 - tracking fail; 1 - tracking success" },
      { name: "reserved_b1_6", lsb: 1, width: 6, reserved: true, doc: "Reserved" },
      { name: "range_valid", lsb: 7, width: 1, reserved: false, doc: "0 - range and target coordinate invalid; 1 - valid" },
      { name: "ranging_on", lsb: 8, width: 1, reserved: false, doc: "0 - ranging off; 1 - ranging on" },
      { name: "night_vision_on", lsb: 9, width: 1, reserved: false, doc: "0 - night vision off; 1 - night vision on" },
      { name: "lighting_on", lsb: 10, width: 1, reserved: false, doc: "0 - lighting off; 1 - lighting on" },
      { name: "reserved_b11", lsb: 11, width: 1, reserved: true, doc: "Reserved (exposure mode before V0.1)" },
      { name: "upward_power_on", lsb: 12, width: 1, reserved: false, doc: "0 - downward power-on; 1 - upward power-on" },
      { name: "reserved_b13_15", lsb: 13, width: 3, reserved: true, doc: "Reserved" },
    ],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Pod status (named camera status before V2.0.5).",
  },
  {
    name: "miss_horizontal",
    offset: 8,
    type: "s16",
    size: 2,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [[-1000, 1000]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Horizontal target-missing; origin at the screen centre, rightward positive.",
  },
  {
    name: "miss_vertical",
    offset: 10,
    type: "s16",
    size: 2,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [[-1000, 1000]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Vertical target-missing; origin at the screen centre, downward positive.",
  },
  {
    name: "rel_angle_x",
    offset: 12,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[-18000, 17999]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4.",
  },
  {
    name: "rel_angle_y",
    offset: 14,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[-18000, 17999]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Y-axis angle of the camera relative to the carrier.",
  },
  {
    name: "rel_angle_z",
    offset: 16,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[-18000, 17999]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Z-axis angle of the camera relative to the carrier.",
  },
  {
    name: "abs_roll",
    offset: 18,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[-9000, 9000]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Absolute roll angle of camera; depends on the carrier's INS data.",
  },
  {
    name: "abs_pitch",
    offset: 20,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[-18000, 17999]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Absolute pitch angle of camera, [-18000,18000).",
  },
  {
    name: "abs_yaw",
    offset: 22,
    type: "u16",
    size: 2,
    scale: 0.01,
    unit: "deg",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [[0, 35999]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed.",
  },
  {
    name: "ang_vel_x",
    offset: 24,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg/s",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "X-axis absolute angular velocity of camera.",
  },
  {
    name: "ang_vel_y",
    offset: 26,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg/s",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Y-axis absolute angular velocity of camera.",
  },
  {
    name: "ang_vel_z",
    offset: 28,
    type: "s16",
    size: 2,
    scale: 0.01,
    unit: "deg/s",
    decimals: 2,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Z-axis absolute angular velocity of camera.",
  },
  {
    name: "reserved_30_36",
    offset: 30,
    type: "bytes",
    size: 7,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [],
    reserved: true,
    constant: null,
    cameraMask: false,
    doc: "Reserved",
  },
];

/** A GcuMain with every field 0 (or all-zero bytes), then the fields of `init`. */
export function gcuMain(init: Partial<GcuMain> = {}): GcuMain {
  return {
    mode: 0,
    camera_status: unpackGcuMainCameraStatus(0),
    miss_horizontal: 0,
    miss_vertical: 0,
    rel_angle_x: 0,
    rel_angle_y: 0,
    rel_angle_z: 0,
    abs_roll: 0,
    abs_pitch: 0,
    abs_yaw: 0,
    ang_vel_x: 0,
    ang_vel_y: 0,
    ang_vel_z: 0,
    reserved_30_36: new Uint8Array(7),
    ...init,
  };
}

/** Reads the GcuMain at bytes 5-36 of a packet of at least 37 bytes. */
export function readGcuMain(view: DataView, data: Uint8Array): GcuMain {
  return {
    mode: view.getUint8(5),
    camera_status: unpackGcuMainCameraStatus(view.getUint16(6, true)),
    miss_horizontal: view.getInt16(8, true),
    miss_vertical: view.getInt16(10, true),
    rel_angle_x: view.getInt16(12, true),
    rel_angle_y: view.getInt16(14, true),
    rel_angle_z: view.getInt16(16, true),
    abs_roll: view.getInt16(18, true),
    abs_pitch: view.getInt16(20, true),
    abs_yaw: view.getUint16(22, true),
    ang_vel_x: view.getInt16(24, true),
    ang_vel_y: view.getInt16(26, true),
    ang_vel_z: view.getInt16(28, true),
    reserved_30_36: data.slice(30, 37),
  };
}

/**
 * Checks every field of `frame`: its type must hold it (InvalidValue naming the field). With
 * `strict`, fields must also lie in the ranges the document gives them.
 */
export function checkGcuMain(frame: GcuMain, strict = false): void {
  if ((frame.mode & 0xff) !== frame.mode) throw badInteger(InvalidValue, "gcu_main.mode", frame.mode, 0, 255);
  packGcuMainCameraStatus(frame.camera_status);
  if ((frame.miss_horizontal << 16) >> 16 !== frame.miss_horizontal) throw badInteger(InvalidValue, "gcu_main.miss_horizontal", frame.miss_horizontal, -32768, 32767);
  if ((frame.miss_vertical << 16) >> 16 !== frame.miss_vertical) throw badInteger(InvalidValue, "gcu_main.miss_vertical", frame.miss_vertical, -32768, 32767);
  if ((frame.rel_angle_x << 16) >> 16 !== frame.rel_angle_x) throw badInteger(InvalidValue, "gcu_main.rel_angle_x", frame.rel_angle_x, -32768, 32767);
  if ((frame.rel_angle_y << 16) >> 16 !== frame.rel_angle_y) throw badInteger(InvalidValue, "gcu_main.rel_angle_y", frame.rel_angle_y, -32768, 32767);
  if ((frame.rel_angle_z << 16) >> 16 !== frame.rel_angle_z) throw badInteger(InvalidValue, "gcu_main.rel_angle_z", frame.rel_angle_z, -32768, 32767);
  if ((frame.abs_roll << 16) >> 16 !== frame.abs_roll) throw badInteger(InvalidValue, "gcu_main.abs_roll", frame.abs_roll, -32768, 32767);
  if ((frame.abs_pitch << 16) >> 16 !== frame.abs_pitch) throw badInteger(InvalidValue, "gcu_main.abs_pitch", frame.abs_pitch, -32768, 32767);
  if ((frame.abs_yaw & 0xffff) !== frame.abs_yaw) throw badInteger(InvalidValue, "gcu_main.abs_yaw", frame.abs_yaw, 0, 65535);
  if ((frame.ang_vel_x << 16) >> 16 !== frame.ang_vel_x) throw badInteger(InvalidValue, "gcu_main.ang_vel_x", frame.ang_vel_x, -32768, 32767);
  if ((frame.ang_vel_y << 16) >> 16 !== frame.ang_vel_y) throw badInteger(InvalidValue, "gcu_main.ang_vel_y", frame.ang_vel_y, -32768, 32767);
  if ((frame.ang_vel_z << 16) >> 16 !== frame.ang_vel_z) throw badInteger(InvalidValue, "gcu_main.ang_vel_z", frame.ang_vel_z, -32768, 32767);
  checkBytes(InvalidValue, "gcu_main.reserved_30_36", frame.reserved_30_36, 7);
  if (strict) {
    if (!(frame.miss_horizontal >= -1000 && frame.miss_horizontal <= 1000)) {
      throw outOfRanges(InvalidValue, "gcu_main.miss_horizontal (documented range)", frame.miss_horizontal, [[-1000, 1000]]);
    }
    if (!(frame.miss_vertical >= -1000 && frame.miss_vertical <= 1000)) {
      throw outOfRanges(InvalidValue, "gcu_main.miss_vertical (documented range)", frame.miss_vertical, [[-1000, 1000]]);
    }
    if (!(frame.rel_angle_x >= -18000 && frame.rel_angle_x <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_x (documented range)", frame.rel_angle_x, [[-18000, 17999]]);
    }
    if (!(frame.rel_angle_y >= -18000 && frame.rel_angle_y <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_y (documented range)", frame.rel_angle_y, [[-18000, 17999]]);
    }
    if (!(frame.rel_angle_z >= -18000 && frame.rel_angle_z <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_z (documented range)", frame.rel_angle_z, [[-18000, 17999]]);
    }
    if (!(frame.abs_roll >= -9000 && frame.abs_roll <= 9000)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_roll (documented range)", frame.abs_roll, [[-9000, 9000]]);
    }
    if (!(frame.abs_pitch >= -18000 && frame.abs_pitch <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_pitch (documented range)", frame.abs_pitch, [[-18000, 17999]]);
    }
    if (!(frame.abs_yaw >= 0 && frame.abs_yaw <= 35999)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_yaw (documented range)", frame.abs_yaw, [[0, 35999]]);
    }
  }

}

/**
 * Writes `frame` at bytes 5-36 of `data` (`view` over the same bytes), checking each
 * field as {@link checkGcuMain} does, in the same order, as it goes: the encoder checks and
 * writes in one pass.
 */
export function writeGcuMain(frame: GcuMain, view: DataView, data: Uint8Array, strict = false): void {
  if ((frame.mode & 0xff) !== frame.mode) throw badInteger(InvalidValue, "gcu_main.mode", frame.mode, 0, 255);
  view.setUint8(5, frame.mode);
  view.setUint16(6, packGcuMainCameraStatus(frame.camera_status), true);
  if ((frame.miss_horizontal << 16) >> 16 !== frame.miss_horizontal) throw badInteger(InvalidValue, "gcu_main.miss_horizontal", frame.miss_horizontal, -32768, 32767);
  view.setInt16(8, frame.miss_horizontal, true);
  if ((frame.miss_vertical << 16) >> 16 !== frame.miss_vertical) throw badInteger(InvalidValue, "gcu_main.miss_vertical", frame.miss_vertical, -32768, 32767);
  view.setInt16(10, frame.miss_vertical, true);
  if ((frame.rel_angle_x << 16) >> 16 !== frame.rel_angle_x) throw badInteger(InvalidValue, "gcu_main.rel_angle_x", frame.rel_angle_x, -32768, 32767);
  view.setInt16(12, frame.rel_angle_x, true);
  if ((frame.rel_angle_y << 16) >> 16 !== frame.rel_angle_y) throw badInteger(InvalidValue, "gcu_main.rel_angle_y", frame.rel_angle_y, -32768, 32767);
  view.setInt16(14, frame.rel_angle_y, true);
  if ((frame.rel_angle_z << 16) >> 16 !== frame.rel_angle_z) throw badInteger(InvalidValue, "gcu_main.rel_angle_z", frame.rel_angle_z, -32768, 32767);
  view.setInt16(16, frame.rel_angle_z, true);
  if ((frame.abs_roll << 16) >> 16 !== frame.abs_roll) throw badInteger(InvalidValue, "gcu_main.abs_roll", frame.abs_roll, -32768, 32767);
  view.setInt16(18, frame.abs_roll, true);
  if ((frame.abs_pitch << 16) >> 16 !== frame.abs_pitch) throw badInteger(InvalidValue, "gcu_main.abs_pitch", frame.abs_pitch, -32768, 32767);
  view.setInt16(20, frame.abs_pitch, true);
  if ((frame.abs_yaw & 0xffff) !== frame.abs_yaw) throw badInteger(InvalidValue, "gcu_main.abs_yaw", frame.abs_yaw, 0, 65535);
  view.setUint16(22, frame.abs_yaw, true);
  if ((frame.ang_vel_x << 16) >> 16 !== frame.ang_vel_x) throw badInteger(InvalidValue, "gcu_main.ang_vel_x", frame.ang_vel_x, -32768, 32767);
  view.setInt16(24, frame.ang_vel_x, true);
  if ((frame.ang_vel_y << 16) >> 16 !== frame.ang_vel_y) throw badInteger(InvalidValue, "gcu_main.ang_vel_y", frame.ang_vel_y, -32768, 32767);
  view.setInt16(26, frame.ang_vel_y, true);
  if ((frame.ang_vel_z << 16) >> 16 !== frame.ang_vel_z) throw badInteger(InvalidValue, "gcu_main.ang_vel_z", frame.ang_vel_z, -32768, 32767);
  view.setInt16(28, frame.ang_vel_z, true);
  data.set(checkBytes(InvalidValue, "gcu_main.reserved_30_36", frame.reserved_30_36, 7), 30);
  if (strict) {
    if (!(frame.miss_horizontal >= -1000 && frame.miss_horizontal <= 1000)) {
      throw outOfRanges(InvalidValue, "gcu_main.miss_horizontal (documented range)", frame.miss_horizontal, [[-1000, 1000]]);
    }
    if (!(frame.miss_vertical >= -1000 && frame.miss_vertical <= 1000)) {
      throw outOfRanges(InvalidValue, "gcu_main.miss_vertical (documented range)", frame.miss_vertical, [[-1000, 1000]]);
    }
    if (!(frame.rel_angle_x >= -18000 && frame.rel_angle_x <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_x (documented range)", frame.rel_angle_x, [[-18000, 17999]]);
    }
    if (!(frame.rel_angle_y >= -18000 && frame.rel_angle_y <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_y (documented range)", frame.rel_angle_y, [[-18000, 17999]]);
    }
    if (!(frame.rel_angle_z >= -18000 && frame.rel_angle_z <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.rel_angle_z (documented range)", frame.rel_angle_z, [[-18000, 17999]]);
    }
    if (!(frame.abs_roll >= -9000 && frame.abs_roll <= 9000)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_roll (documented range)", frame.abs_roll, [[-9000, 9000]]);
    }
    if (!(frame.abs_pitch >= -18000 && frame.abs_pitch <= 17999)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_pitch (documented range)", frame.abs_pitch, [[-18000, 17999]]);
    }
    if (!(frame.abs_yaw >= 0 && frame.abs_yaw <= 35999)) {
      throw outOfRanges(InvalidValue, "gcu_main.abs_yaw (documented range)", frame.abs_yaw, [[0, 35999]]);
    }
  }

}

/** Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an illegal sub-frame header was requested. (bytes 37-68) */
export interface GcuSub {
  /** Byte 37, u8. Sub-frame header, 0x01 */
  header: number;
  /** Byte 38, u8, resolution 0.1. Hardware version (0x1F reads 3.1). See erratum E-VERSION-SCALE. */
  hw_version: number;
  /** Byte 39, u8, resolution 0.1. Firmware version (0x32 reads 5.0). See erratum E-VERSION-SCALE. */
  fw_version: number;
  /** Byte 40, u8, enum PodCode. Pod code, Appendix 7. */
  pod_code: number;
  /** Bytes 41-42, bytes[2]. Reserved (error code since V2.0.5) */
  reserved_41_42: Uint8Array;
  /** Bytes 43-46, s32, resolution 0.1 m. Distance from target, from the range finder. -1 m or 0 m means an invalid measurement. See erratum E-DISTANCE-INVALID-VALUE. */
  target_distance: number;
  /** Bytes 47-50, s32, resolution 1e-07 deg, range [-1800000000, 1800000000]. Longitude of target; depends on the carrier's INS data. */
  target_lon: number;
  /** Bytes 51-54, s32, resolution 1e-07 deg, range [-900000000, 900000000]. Latitude of target; depends on the carrier's INS data. See erratum E-A2-LATITUDE-BYTES. */
  target_lat: number;
  /** Bytes 55-58, s32, resolution 0.001 m. Altitude of target, resolution 1 mm; depends on the carrier's INS data. */
  target_alt: number;
  /** Bytes 59-60, u16, resolution 0.1 x. Current zoom rate of camera 1 (the visible-light zoom camera by default). */
  zoom_cam1: number;
  /** Bytes 61-62, u16, resolution 0.1 x. Current zoom rate of camera 2 (the thermal camera by default). */
  zoom_cam2: number;
  /** Bytes 63-68, bytes[6]. Reserved (thermal camera status, camera status and time zone since V2.0.5) */
  reserved_63_68: Uint8Array;
}

/** What the spec says about each field of GcuSub, in wire order. */
export const GCU_SUB_FIELDS: readonly FieldInfo[] = [
  {
    name: "header",
    offset: 37,
    type: "u8",
    size: 1,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Sub-frame header, 0x01",
  },
  {
    name: "hw_version",
    offset: 38,
    type: "u8",
    size: 1,
    scale: 0.1,
    unit: "",
    decimals: 1,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Hardware version (0x1F reads 3.1).",
  },
  {
    name: "fw_version",
    offset: 39,
    type: "u8",
    size: 1,
    scale: 0.1,
    unit: "",
    decimals: 1,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Firmware version (0x32 reads 5.0).",
  },
  {
    name: "pod_code",
    offset: 40,
    type: "u8",
    size: 1,
    scale: null,
    unit: "",
    decimals: 0,
    enum: "pod_code",
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Pod code, Appendix 7.",
  },
  {
    name: "reserved_41_42",
    offset: 41,
    type: "bytes",
    size: 2,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [],
    reserved: true,
    constant: null,
    cameraMask: false,
    doc: "Reserved (error code since V2.0.5)",
  },
  {
    name: "target_distance",
    offset: 43,
    type: "s32",
    size: 4,
    scale: 0.1,
    unit: "m",
    decimals: 1,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Distance from target, from the range finder. -1 m or 0 m means an invalid measurement.",
  },
  {
    name: "target_lon",
    offset: 47,
    type: "s32",
    size: 4,
    scale: 1e-07,
    unit: "deg",
    decimals: 7,
    enum: null,
    bits: [],
    ranges: [[-1800000000, 1800000000]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Longitude of target; depends on the carrier's INS data.",
  },
  {
    name: "target_lat",
    offset: 51,
    type: "s32",
    size: 4,
    scale: 1e-07,
    unit: "deg",
    decimals: 7,
    enum: null,
    bits: [],
    ranges: [[-900000000, 900000000]],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Latitude of target; depends on the carrier's INS data.",
  },
  {
    name: "target_alt",
    offset: 55,
    type: "s32",
    size: 4,
    scale: 0.001,
    unit: "m",
    decimals: 3,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Altitude of target, resolution 1 mm; depends on the carrier's INS data.",
  },
  {
    name: "zoom_cam1",
    offset: 59,
    type: "u16",
    size: 2,
    scale: 0.1,
    unit: "x",
    decimals: 1,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Current zoom rate of camera 1 (the visible-light zoom camera by default).",
  },
  {
    name: "zoom_cam2",
    offset: 61,
    type: "u16",
    size: 2,
    scale: 0.1,
    unit: "x",
    decimals: 1,
    enum: null,
    bits: [],
    ranges: [],
    reserved: false,
    constant: null,
    cameraMask: false,
    doc: "Current zoom rate of camera 2 (the thermal camera by default).",
  },
  {
    name: "reserved_63_68",
    offset: 63,
    type: "bytes",
    size: 6,
    scale: null,
    unit: "",
    decimals: 0,
    enum: null,
    bits: [],
    ranges: [],
    reserved: true,
    constant: null,
    cameraMask: false,
    doc: "Reserved (thermal camera status, camera status and time zone since V2.0.5)",
  },
];

/** A GcuSub with every field 0 (or all-zero bytes), then the fields of `init`. */
export function gcuSub(init: Partial<GcuSub> = {}): GcuSub {
  return {
    header: 0,
    hw_version: 0,
    fw_version: 0,
    pod_code: 0,
    reserved_41_42: new Uint8Array(2),
    target_distance: 0,
    target_lon: 0,
    target_lat: 0,
    target_alt: 0,
    zoom_cam1: 0,
    zoom_cam2: 0,
    reserved_63_68: new Uint8Array(6),
    ...init,
  };
}

/** Reads the GcuSub at bytes 37-68 of a packet of at least 69 bytes. */
export function readGcuSub(view: DataView, data: Uint8Array): GcuSub {
  return {
    header: view.getUint8(37),
    hw_version: view.getUint8(38),
    fw_version: view.getUint8(39),
    pod_code: view.getUint8(40),
    reserved_41_42: data.slice(41, 43),
    target_distance: view.getInt32(43, true),
    target_lon: view.getInt32(47, true),
    target_lat: view.getInt32(51, true),
    target_alt: view.getInt32(55, true),
    zoom_cam1: view.getUint16(59, true),
    zoom_cam2: view.getUint16(61, true),
    reserved_63_68: data.slice(63, 69),
  };
}

/**
 * Checks every field of `frame`: its type must hold it (InvalidValue naming the field). With
 * `strict`, fields must also lie in the ranges the document gives them.
 */
export function checkGcuSub(frame: GcuSub, strict = false): void {
  if ((frame.header & 0xff) !== frame.header) throw badInteger(InvalidValue, "gcu_sub.header", frame.header, 0, 255);
  if ((frame.hw_version & 0xff) !== frame.hw_version) throw badInteger(InvalidValue, "gcu_sub.hw_version", frame.hw_version, 0, 255);
  if ((frame.fw_version & 0xff) !== frame.fw_version) throw badInteger(InvalidValue, "gcu_sub.fw_version", frame.fw_version, 0, 255);
  if ((frame.pod_code & 0xff) !== frame.pod_code) throw badInteger(InvalidValue, "gcu_sub.pod_code", frame.pod_code, 0, 255);
  checkBytes(InvalidValue, "gcu_sub.reserved_41_42", frame.reserved_41_42, 2);
  if ((frame.target_distance | 0) !== frame.target_distance) throw badInteger(InvalidValue, "gcu_sub.target_distance", frame.target_distance, -2147483648, 2147483647);
  if ((frame.target_lon | 0) !== frame.target_lon) throw badInteger(InvalidValue, "gcu_sub.target_lon", frame.target_lon, -2147483648, 2147483647);
  if ((frame.target_lat | 0) !== frame.target_lat) throw badInteger(InvalidValue, "gcu_sub.target_lat", frame.target_lat, -2147483648, 2147483647);
  if ((frame.target_alt | 0) !== frame.target_alt) throw badInteger(InvalidValue, "gcu_sub.target_alt", frame.target_alt, -2147483648, 2147483647);
  if ((frame.zoom_cam1 & 0xffff) !== frame.zoom_cam1) throw badInteger(InvalidValue, "gcu_sub.zoom_cam1", frame.zoom_cam1, 0, 65535);
  if ((frame.zoom_cam2 & 0xffff) !== frame.zoom_cam2) throw badInteger(InvalidValue, "gcu_sub.zoom_cam2", frame.zoom_cam2, 0, 65535);
  checkBytes(InvalidValue, "gcu_sub.reserved_63_68", frame.reserved_63_68, 6);
  if (strict) {
    if (!(frame.target_lon >= -1800000000 && frame.target_lon <= 1800000000)) {
      throw outOfRanges(InvalidValue, "gcu_sub.target_lon (documented range)", frame.target_lon, [[-1800000000, 1800000000]]);
    }
    if (!(frame.target_lat >= -900000000 && frame.target_lat <= 900000000)) {
      throw outOfRanges(InvalidValue, "gcu_sub.target_lat (documented range)", frame.target_lat, [[-900000000, 900000000]]);
    }
  }

}

/**
 * Writes `frame` at bytes 37-68 of `data` (`view` over the same bytes), checking each
 * field as {@link checkGcuSub} does, in the same order, as it goes: the encoder checks and
 * writes in one pass.
 */
export function writeGcuSub(frame: GcuSub, view: DataView, data: Uint8Array, strict = false): void {
  if ((frame.header & 0xff) !== frame.header) throw badInteger(InvalidValue, "gcu_sub.header", frame.header, 0, 255);
  view.setUint8(37, frame.header);
  if ((frame.hw_version & 0xff) !== frame.hw_version) throw badInteger(InvalidValue, "gcu_sub.hw_version", frame.hw_version, 0, 255);
  view.setUint8(38, frame.hw_version);
  if ((frame.fw_version & 0xff) !== frame.fw_version) throw badInteger(InvalidValue, "gcu_sub.fw_version", frame.fw_version, 0, 255);
  view.setUint8(39, frame.fw_version);
  if ((frame.pod_code & 0xff) !== frame.pod_code) throw badInteger(InvalidValue, "gcu_sub.pod_code", frame.pod_code, 0, 255);
  view.setUint8(40, frame.pod_code);
  data.set(checkBytes(InvalidValue, "gcu_sub.reserved_41_42", frame.reserved_41_42, 2), 41);
  if ((frame.target_distance | 0) !== frame.target_distance) throw badInteger(InvalidValue, "gcu_sub.target_distance", frame.target_distance, -2147483648, 2147483647);
  view.setInt32(43, frame.target_distance, true);
  if ((frame.target_lon | 0) !== frame.target_lon) throw badInteger(InvalidValue, "gcu_sub.target_lon", frame.target_lon, -2147483648, 2147483647);
  view.setInt32(47, frame.target_lon, true);
  if ((frame.target_lat | 0) !== frame.target_lat) throw badInteger(InvalidValue, "gcu_sub.target_lat", frame.target_lat, -2147483648, 2147483647);
  view.setInt32(51, frame.target_lat, true);
  if ((frame.target_alt | 0) !== frame.target_alt) throw badInteger(InvalidValue, "gcu_sub.target_alt", frame.target_alt, -2147483648, 2147483647);
  view.setInt32(55, frame.target_alt, true);
  if ((frame.zoom_cam1 & 0xffff) !== frame.zoom_cam1) throw badInteger(InvalidValue, "gcu_sub.zoom_cam1", frame.zoom_cam1, 0, 65535);
  view.setUint16(59, frame.zoom_cam1, true);
  if ((frame.zoom_cam2 & 0xffff) !== frame.zoom_cam2) throw badInteger(InvalidValue, "gcu_sub.zoom_cam2", frame.zoom_cam2, 0, 65535);
  view.setUint16(61, frame.zoom_cam2, true);
  data.set(checkBytes(InvalidValue, "gcu_sub.reserved_63_68", frame.reserved_63_68, 6), 63);
  if (strict) {
    if (!(frame.target_lon >= -1800000000 && frame.target_lon <= 1800000000)) {
      throw outOfRanges(InvalidValue, "gcu_sub.target_lon (documented range)", frame.target_lon, [[-1800000000, 1800000000]]);
    }
    if (!(frame.target_lat >= -900000000 && frame.target_lat <= 900000000)) {
      throw outOfRanges(InvalidValue, "gcu_sub.target_lat (documented range)", frame.target_lat, [[-900000000, 900000000]]);
    }
  }

}
