// Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Which pod models support which commands (the document's Appendix 8).
 *
 * This revision has no supported-command list (Appendix 8 came with V2.0.6): every command
 * is taken as supported by every model.
 *
 * @module
 */

import { COMMANDS } from "./commands.js";

/** Pod codes of the table's columns. */
export const MODELS: readonly number[] = [0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62];

/** Order -> the pod codes that support it; orders not listed are supported by every model. */
export const SUPPORTED_BY: ReadonlyMap<number, ReadonlySet<number>> = new Map([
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
