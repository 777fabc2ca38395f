// Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Enumerations of the GCU Private Protocol, protocol V0.1.
 *
 * Each enum is a frozen object of its values and a type of them. Fields hold raw numbers, so a
 * value the spec does not name (a new pod code) is kept; {@link enumName} names it
 * `UNKNOWN_<n>`.
 *
 * An enum with the same values and names in the newest version (V0.2) is that version's,
 * re-exported from its module (generator/model.py Spec.enum_like).
 *
 * @module
 */

import { memberNames } from "../fields.js";
import { NightVisionMode, OnOff, PodCode, RangingMode, SubRequest, TrackAction } from "../v0_2/enums.js";

export { NightVisionMode, OnOff, PodCode, RangingMode, SubRequest, TrackAction };
export { CameraMask, MODEL_NAMES, modelName } from "../v0_2/enums.js";

/** Pod operating mode (GCU byte 5). The modes are entered with the order of the same code. */
export const PodMode = Object.freeze({
  /** FPV (renamed angle control 1 in V2.0.5, angle control in V2.0.6) */
  FPV: 0x10,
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
} as const);
/** A value PodMode names. */
export type PodMode = (typeof PodMode)[keyof typeof PodMode];

/** Every enum by its spec name: value -> member name. */
export const ENUMS: ReadonlyMap<string, ReadonlyMap<number, string>> = new Map([
  ["pod_mode", memberNames(PodMode)],
  ["sub_request", memberNames(SubRequest)],
  ["pod_code", memberNames(PodCode)],
  ["on_off", memberNames(OnOff)],
  ["track_action", memberNames(TrackAction)],
  ["night_vision_mode", memberNames(NightVisionMode)],
  ["ranging_mode", memberNames(RangingMode)],
]);

/** The member name of `value` in the enum `enumName` (a spec name), or `UNKNOWN_<value>`. */
export function enumName(enumName: string, value: number): string {
  return ENUMS.get(enumName)?.get(value) ?? `UNKNOWN_${String(value)}`;
}
