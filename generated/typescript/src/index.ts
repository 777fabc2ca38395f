// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * GCU Private Protocol codec: protocols V0.1, V0.2; newest document V2.0.6.
 *
 * The top-level names are the newest protocol version (V0.2); `decode` reads any version
 * and returns that version's packets (`version` tells which). Every layout is also in its own
 * namespace: `v0_1`, `v0_2`.
 *
 * ```ts
 * import { decode, encode, hostPacket, hostMain } from "xfgcu";
 * const pkt = hostPacket({ main: hostMain({ sub_request: 1 }), command: { command: "zoom_to", cameras: 0x01, zoom: 5000 } });
 * const bytes = encode(pkt); // Uint8Array, CRC included
 * decode(bytes);             // the same packet
 * ```
 *
 * @module
 */

export * as v0_1 from "./v0_1/index.js";
export * as v0_2 from "./v0_2/index.js";
export {
  COMMANDS,
  CameraMask,
  ENUMS,
  FINGERPRINT,
  MODELS,
  MODEL_NAMES,
  ORDER_OF,
  Order,
  SUPPORTED_BY,
  VERSION,
  commandName,
  decodeBody,
  enumName,
  failedCameras,
  gcuPacket,
  hostPacket,
  modelName,
  orderOf,
  stateName,
  supports,
  PodMode,
  SubRequest,
  PodCode,
  OnOff,
  TrackAction,
  OsdCoordSource,
  ImageReverseMode,
  NightVisionMode,
  IsothermMode,
  RangingMode,
  HOST_MAIN_FIELDS,
  hostMain,
  packHostMainStatus,
  unpackHostMainStatus,
  HOST_SUB_FIELDS,
  hostSub,
  GCU_MAIN_FIELDS,
  gcuMain,
  packGcuMainPodStatus,
  unpackGcuMainPodStatus,
  GCU_SUB_FIELDS,
  gcuSub,
  packGcuSubErrorCode,
  unpackGcuSubErrorCode,
  packGcuSubThermalStatus,
  unpackGcuSubThermalStatus,
  packGcuSubCameraStatus,
  unpackGcuSubCameraStatus,
} from "./v0_2/index.js";
export type {
  Command,
  CommandInfo,
  CommandName,
  EncodeOptions,
  Feedback,
  GcuPacket,
  HostPacket,
  Packet,
  UnknownCommand,
  Null,
  Calibration,
  Neutral,
  AngleControl,
  HeadLock,
  HeadFollow,
  Orthoview,
  EulerControl,
  GazeGuide,
  GazeLock,
  Track,
  ClickToAim,
  Fpv,
  OsdCoordinate,
  ImageReverse,
  TimeZone,
  Shutter,
  Record,
  ZoomIn,
  ZoomOut,
  ZoomStop,
  ZoomTo,
  Focus,
  Palette,
  NightVision,
  AreaTemp,
  TempAlert,
  Isotherm,
  SpotTemp,
  Osd,
  Pip,
  Detection,
  DigitalZoom,
  Lighting,
  Ranging,
  HostMain,
  HostMainStatus,
  HostSub,
  GcuMain,
  GcuMainPodStatus,
  GcuSub,
  GcuSubErrorCode,
  GcuSubThermalStatus,
  GcuSubCameraStatus,
} from "./v0_2/index.js";
/** The version of this package (0.4.0; semantic versioning). */
export const PACKAGE_VERSION = "0.4.0";
/** The newest document revision the package implements. */
export const DOCUMENT_REVISION = "2.0.6";
/** The newest protocol version the package implements. */
export const PROTOCOL_VERSION = "0.2";
export { decode, decodeGcu, decodeHost, encode, fromDict, toDict, type AnyGcuPacket, type AnyHostPacket, type AnyPacket } from "./codec.js";
export { CRC16_CHECK, CRC16_INIT, CRC16_TABLE, crc16 } from "./crc.js";
export type { FrameDict, GcuPacketDict, HostPacketDict, PacketDict } from "./dicts.js";
export * from "./errors.js";
export { LIMITS, fromHex, fromUnits, inUnits, toHex, type BitInfo, type FieldInfo, type IntType } from "./fields.js";
export * from "./framing.js";
export * from "./gpstime.js";
export { StreamParser } from "./stream.js";
