// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Which pod models support which commands (the document's Appendix 8).
 *
 * Commands not listed in the table are supported by all models.
 *
 * @module
 */

import { COMMANDS } from "./commands.js";

/** Pod codes of the table's columns. */
export const MODELS: readonly number[] = [0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62];

/** Order -> the pod codes that support it; orders not listed are supported by every model. */
export const SUPPORTED_BY: ReadonlyMap<number, ReadonlySet<number>> = new Map([
  [0x17, new Set([0, 25, 31, 40, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60])], // track
  [0x06, new Set([45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62])], // osd_coordinate
  [0x07, new Set([45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62])], // image_reverse
  [0x08, new Set([45, 49, 50, 52, 53, 57, 58, 59, 60, 61, 62])], // time_zone
  [0x25, new Set([0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 53, 55, 57, 58, 59, 60, 61, 62])], // zoom_to
  [0x26, new Set([0, 2, 25, 26, 31, 40, 41, 44, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62])], // focus
  [0x2A, new Set([31, 41, 45, 53, 57, 58, 59, 60, 61, 62])], // palette
  [0x2B, new Set([0, 2, 25, 26, 31, 40, 41, 44, 45, 53, 55, 57, 58, 59, 60, 61, 62])], // night_vision
  [0x30, new Set([45, 53, 58, 61])], // area_temp
  [0x31, new Set([45, 53, 58, 61])], // temp_alert
  [0x32, new Set([45, 53, 58, 61])], // isotherm
  [0x33, new Set([45, 53, 58, 61])], // spot_temp
  [0x73, new Set([40, 41, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62])], // osd
  [0x74, new Set([31, 40, 41, 45, 52, 53, 55, 57, 58, 59, 60, 61, 62])], // pip
  [0x75, new Set([45, 49, 50, 52, 53, 57, 58, 59, 60])], // detection
  [0x76, new Set([45, 53, 57, 58, 59, 60, 61, 62])], // digital_zoom
  [0x80, new Set([31, 40, 44, 58, 59])], // lighting
  [0x81, new Set([25, 26, 31, 41, 45, 53, 55, 57, 58, 59, 60, 61, 62])], // ranging
]);

/**
 * True if the model with `podCode` supports `order`.
 *
 * An order that is not a command of this spec is supported by no model. A command the table
 * does not list is supported by every model, known or not; a listed command is supported only
 * by the models the table marks.
 */
export function supports(podCode: number, order: number): boolean {
  if (!COMMANDS.has(order)) {
    return false;
  }
  const models = SUPPORTED_BY.get(order);
  return models === undefined || models.has(podCode);
}
