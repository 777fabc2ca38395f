// Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.1 (version byte 1), as document V2.0.2 defines it.
 *
 * @module
 */

export * from "./commands.js";
export * from "./dicts.js";
export * from "./enums.js";
export * from "./frames.js";
export * from "./packet.js";
export * from "./support.js";
