// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Enumerations of the GCU Private Protocol, protocol V0.2.
 *
 * Each enum is a frozen object of its values and a type of them. Fields hold raw numbers, so a
 * value the spec does not name (a new pod code) is kept; {@link enumName} names it
 * `UNKNOWN_<n>`.
 *
 * @module
 */

import { memberNames } from "../fields.js";

/** Pod operating mode (GCU byte 5). The modes are entered with the order of the same code. */
export const PodMode = Object.freeze({
  /** Angle control (named FPV in V2.0.2, angle control 1 in V2.0.5) */
  ANGLE_CONTROL: 0x10,
  /** Head lock */
  HEAD_LOCK: 0x11,
  /** Head follow */
  HEAD_FOLLOW: 0x12,
  /** Orthoview */
  ORTHOVIEW: 0x13,
  /** Euler angle control */
  EULER_CONTROL: 0x14,
  /** Gaze */
  GAZE: 0x16,
  /** Track */
  TRACK: 0x17,
  /** FPV (named angle control 2 in V2.0.5) */
  FPV: 0x1C,
} as const);
/** A value PodMode names. */
export type PodMode = (typeof PodMode)[keyof typeof PodMode];

/** Request code of sub frame (host byte 30): the header of the sub frame the GCU should return. */
export const SubRequest = Object.freeze({
  /** No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00) */
  NONE: 0x00,
  /** The GCU sub frame with header 0x01 */
  SUB_FRAME_1: 0x01,
} as const);
/** A value SubRequest names. */
export type SubRequest = (typeof SubRequest)[keyof typeof SubRequest];

/** Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA) thermometry type + AI core; (V) view type; (VA) view type + AI core. */
export const PodCode = Object.freeze({
  /** Z-6A */
  Z_6A: 0x00,
  /** Z-6C */
  Z_6C: 0x02,
  /** Z-8RB */
  Z_8RB: 0x19,
  /** Z-8RC */
  Z_8RC: 0x1A,
  /** Z-9B_V3 */
  Z_9B_V3: 0x1F,
  /** D-80AI */
  D_80AI: 0x28,
  /** D-90AI */
  D_90AI: 0x29,
  /** D-80Pro */
  D_80PRO: 0x2C,
  /** D-90Pro(TA) */
  D_90PRO_TA: 0x2D,
  /** Z-1Pro */
  Z_1PRO: 0x31,
  /** Z-1Mini */
  Z_1MINI: 0x32,
  /** Z-2Mini */
  Z_2MINI: 0x34,
  /** D-125AI(T) */
  D_125AI_T: 0x35,
  /** D-90DE */
  D_90DE: 0x37,
  /** D-125AI(V) */
  D_125AI_V: 0x39,
  /** Z-9B_V4(T) */
  Z_9B_V4_T: 0x3A,
  /** Z-9B_V4(V) */
  Z_9B_V4_V: 0x3B,
  /** D-90Pro(VA) */
  D_90PRO_VA: 0x3C,
  /** D-90Pro(T) */
  D_90PRO_T: 0x3D,
  /** D-90Pro(V) */
  D_90PRO_V: 0x3E,
} as const);
/** A value PodCode names. */
export type PodCode = (typeof PodCode)[keyof typeof PodCode];

/** On off */
export const OnOff = Object.freeze({
  /** off */
  OFF: 0x00,
  /** on */
  ON: 0x01,
} as const);
/** A value OnOff names. */
export type OnOff = (typeof OnOff)[keyof typeof OnOff];

/** Track action */
export const TrackAction = Object.freeze({
  /** Exit tracking */
  EXIT: 0x00,
  /** Start tracking */
  START: 0x01,
} as const);
/** A value TrackAction names. */
export type TrackAction = (typeof TrackAction)[keyof typeof TrackAction];

/** Osd coord source */
export const OsdCoordSource = Object.freeze({
  /** OSD displays the carrier's coordinate */
  CARRIER: 0x00,
  /** OSD displays the target's coordinate */
  TARGET: 0x01,
} as const);
/** A value OsdCoordSource names. */
export type OsdCoordSource = (typeof OsdCoordSource)[keyof typeof OsdCoordSource];

/** Image reverse mode */
export const ImageReverseMode = Object.freeze({
  /** Image auto reverse on */
  AUTO_ON: 0x00,
  /** Image auto reverse off */
  AUTO_OFF: 0x01,
} as const);
/** A value ImageReverseMode names. */
export type ImageReverseMode = (typeof ImageReverseMode)[keyof typeof ImageReverseMode];

/** Night vision mode */
export const NightVisionMode = Object.freeze({
  /** off */
  OFF: 0x00,
  /** on */
  ON: 0x01,
  /** auto */
  AUTO: 0x02,
} as const);
/** A value NightVisionMode names. */
export type NightVisionMode = (typeof NightVisionMode)[keyof typeof NightVisionMode];

/** Isotherm mode */
export const IsothermMode = Object.freeze({
  /** Isotherm off */
  OFF: 0x00,
  /** Interval mode */
  INTERVAL: 0x01,
} as const);
/** A value IsothermMode names. */
export type IsothermMode = (typeof IsothermMode)[keyof typeof IsothermMode];

/** Ranging mode */
export const RangingMode = Object.freeze({
  /** Ranging off */
  OFF: 0x00,
  /** Ranging on (0x02, not 0x01: table and example agree) */
  ON: 0x02,
} as const);
/** A value RangingMode names. */
export type RangingMode = (typeof RangingMode)[keyof typeof RangingMode];

/** Every enum by its spec name: value -> member name. */
export const ENUMS: ReadonlyMap<string, ReadonlyMap<number, string>> = new Map([
  ["pod_mode", memberNames(PodMode)],
  ["sub_request", memberNames(SubRequest)],
  ["pod_code", memberNames(PodCode)],
  ["on_off", memberNames(OnOff)],
  ["track_action", memberNames(TrackAction)],
  ["osd_coord_source", memberNames(OsdCoordSource)],
  ["image_reverse_mode", memberNames(ImageReverseMode)],
  ["night_vision_mode", memberNames(NightVisionMode)],
  ["isotherm_mode", memberNames(IsothermMode)],
  ["ranging_mode", memberNames(RangingMode)],
]);

/** The member name of `value` in the enum `enumName` (a spec name), or `UNKNOWN_<value>`. */
export function enumName(enumName: string, value: number): string {
  return ENUMS.get(enumName)?.get(value) ?? `UNKNOWN_${String(value)}`;
}

/** Pod code -> the model name as the document spells it (Appendix 7). */
export const MODEL_NAMES: ReadonlyMap<number, string> = new Map([
  [0, "Z-6A"],
  [2, "Z-6C"],
  [25, "Z-8RB"],
  [26, "Z-8RC"],
  [31, "Z-9B_V3"],
  [40, "D-80AI"],
  [41, "D-90AI"],
  [44, "D-80Pro"],
  [45, "D-90Pro(TA)"],
  [49, "Z-1Pro"],
  [50, "Z-1Mini"],
  [52, "Z-2Mini"],
  [53, "D-125AI(T)"],
  [55, "D-90DE"],
  [57, "D-125AI(V)"],
  [58, "Z-9B_V4(T)"],
  [59, "Z-9B_V4(V)"],
  [60, "D-90Pro(VA)"],
  [61, "D-90Pro(T)"],
  [62, "D-90Pro(V)"],
]);

/** The model name of a pod code, or null for a code the spec does not know. */
export function modelName(podCode: number): string | null {
  return MODEL_NAMES.get(podCode) ?? null;
}

/** A camera bitmask (KK in parameters, NN in failed execution states): bit n set tags camera n+1. */
export const CameraMask = Object.freeze({
/** Camera 1: the visible-light zoom camera by default */
CAMERA_1: 0x01,
/** Camera 2: the thermal camera by default */
CAMERA_2: 0x02,
CAMERA_3: 0x04,
CAMERA_4: 0x08,
CAMERA_5: 0x10,
CAMERA_6: 0x20,
CAMERA_7: 0x40,
CAMERA_8: 0x80,
} as const);
