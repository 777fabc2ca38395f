// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.2 (version byte 2), as document V2.0.6 defines it.
 *
 * @module
 */

export * from "./commands.js";
export * from "./dicts.js";
export * from "./enums.js";
export * from "./frames.js";
export * from "./packet.js";
export * from "./support.js";
