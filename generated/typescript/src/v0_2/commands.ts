// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Protocol V0.2 commands (host order byte 69 and parameters) and feedback (GCU
 * order and execution state).
 *
 * A command is an object whose `command` property names it and whose other properties are
 * its named parameters: `{ command: "zoom_to", cameras: 0x01, zoom: 5000 }`. Constant
 * parameter bytes are written and checked by the codec and have no property. Parameter values
 * are checked on encode (InvalidValue) and on decode (BadParams). An order the spec does not
 * define is kept as an {@link UnknownCommand} / a {@link Feedback} with `raw` bytes.
 *
 * @module
 */

import { BadParams, InvalidValue, type ErrorClass, type GcuError } from "../errors.js";
import { badInteger, checkBytes, checkInteger, hexByte, notMember, outOfRanges, show, type FieldInfo } from "../fields.js";
import { checkFeedbackIn, commandNameIn, failedCamerasIn, readFeedbackIn, stateNameIn, type Feedback } from "../feedback.js";
import { ImageReverseMode, IsothermMode, NightVisionMode, OnOff, OsdCoordSource, RangingMode, TrackAction } from "./enums.js";

export type { Feedback };

/** The most bytes a packet carries after its order byte (bytes 70..S-3). */
export const MAX_PAYLOAD = 185;

/** The order codes (byte 69) the spec defines. */
export const Order = Object.freeze({
  NULL: 0x00,
  CALIBRATION: 0x01,
  NEUTRAL: 0x03,
  OSD_COORDINATE: 0x06,
  IMAGE_REVERSE: 0x07,
  TIME_ZONE: 0x08,
  ANGLE_CONTROL: 0x10,
  HEAD_LOCK: 0x11,
  HEAD_FOLLOW: 0x12,
  ORTHOVIEW: 0x13,
  EULER_CONTROL: 0x14,
  GAZE_GUIDE: 0x15,
  GAZE_LOCK: 0x16,
  TRACK: 0x17,
  CLICK_TO_AIM: 0x1A,
  FPV: 0x1C,
  SHUTTER: 0x20,
  RECORD: 0x21,
  ZOOM_IN: 0x22,
  ZOOM_OUT: 0x23,
  ZOOM_STOP: 0x24,
  ZOOM_TO: 0x25,
  FOCUS: 0x26,
  PALETTE: 0x2A,
  NIGHT_VISION: 0x2B,
  AREA_TEMP: 0x30,
  TEMP_ALERT: 0x31,
  ISOTHERM: 0x32,
  SPOT_TEMP: 0x33,
  OSD: 0x73,
  PIP: 0x74,
  DETECTION: 0x75,
  DIGITAL_ZOOM: 0x76,
  LIGHTING: 0x80,
  RANGING: 0x81,
} as const);

const VALUES_ON_OFF: ReadonlySet<number> = new Set(Object.values(OnOff));

const VALUES_TRACK_ACTION: ReadonlySet<number> = new Set(Object.values(TrackAction));

const VALUES_OSD_COORD_SOURCE: ReadonlySet<number> = new Set(Object.values(OsdCoordSource));

const VALUES_IMAGE_REVERSE_MODE: ReadonlySet<number> = new Set(Object.values(ImageReverseMode));

const VALUES_NIGHT_VISION_MODE: ReadonlySet<number> = new Set(Object.values(NightVisionMode));

const VALUES_ISOTHERM_MODE: ReadonlySet<number> = new Set(Object.values(IsothermMode));

const VALUES_RANGING_MODE: ReadonlySet<number> = new Set(Object.values(RangingMode));

/**
 * Null (order 0x00). Separates commands with the same order (see transport.repeat_rule).
 */
export interface Null {
  readonly command: "null";
}

/**
 * Calibration (order 0x01). The pod must keep static while calibrating, which lasts a few seconds.
 */
export interface Calibration {
  readonly command: "calibration";
}

/**
 * Neutral (order 0x03). Head lock and head follow: the pod returns its pitch and yaw to neutral
 * without switching mode. Orthoview: returns its yaw to neutral. No response in angle control,
 * Euler angle control, gaze, track and FPV modes. The control values should be invalid while this
 * command is in progress.
 *
 * See erratum E-NEUTRAL-ORTHOVIEW-ORDER.
 */
export interface Neutral {
  readonly command: "neutral";
}

/**
 * Angle control (order 0x10). Roll and pitch are desired Euler angles, yaw the desired relative
 * angle.
 */
export interface AngleControl {
  readonly command: "angle_control";
}

/**
 * Head lock (order 0x11).
 */
export interface HeadLock {
  readonly command: "head_lock";
}

/**
 * Head follow (order 0x12). The yaw follows the carrier when its control value is 0 or invalid.
 */
export interface HeadFollow {
  readonly command: "head_follow";
}

/**
 * Orthoview (order 0x13). Pitch is held at -90 deg Euler angle. The yaw follows the carrier when
 * its control value is 0 or invalid after switching from head follow.
 *
 * See erratum E-NEUTRAL-ORTHOVIEW-ORDER.
 */
export interface Orthoview {
  readonly command: "orthoview";
}

/**
 * Euler angle control (order 0x14).
 */
export interface EulerControl {
  readonly command: "euler_control";
}

/**
 * Gaze (geo-coordinates guide) (order 0x15). The pod constantly aims at the given geo-coordinate
 * point while the control values are 0 or invalid; when they are valid and not 0 it switches to
 * gaze (geo-target lock). Needs valid carrier INS data.
 *
 * See erratum E-GAZE-GUIDE-CONTROL-VALUES.
 */
export interface GazeGuide {
  readonly command: "gaze_guide";
  /** s32, resolution 1e-07 deg. Longitude of the point of interest (PP PP PP PP) */
  lon: number;
  /** s32, resolution 1e-07 deg. Latitude of the point of interest (QQ QQ QQ QQ) */
  lat: number;
  /** s32, resolution 0.001 m. Altitude of the point of interest, 1 mm (RR RR RR RR) */
  alt: number;
}

/**
 * Gaze (geo-target lock) (order 0x16). The pod constantly aims at the geographic target in the
 * centre of view while the control values are 0 or invalid. Needs valid carrier INS data.
 */
export interface GazeLock {
  readonly command: "gaze_lock";
}

/**
 * Track (order 0x17). Realised by the pod's built-in image processing unit. Screen coordinates:
 * origin top-left, X rightwards, Y downwards; the screen spans [0,0]..[10000,10000].
 *
 * Constant parameter byte: 0 = 0x01.
 */
export interface Track {
  readonly command: "track";
  /** u8, enum TrackAction. TT */
  action: number;
  /** u16, [0, 10000]. Target frame top-left corner, horizontal */
  x0: number;
  /** u16, [0, 10000]. Target frame top-left corner, vertical */
  y0: number;
  /** u16, [0, 10000]. Target frame lower-right corner, horizontal */
  x1: number;
  /** u16, [0, 10000]. Target frame lower-right corner, vertical */
  y1: number;
}

/**
 * Click to aim (order 0x1A). Aims at the given screen point, then switches to head lock. The
 * control values should be invalid while this command is in progress.
 *
 * Constant parameter byte: 0 = 0x01.
 */
export interface ClickToAim {
  readonly command: "click_to_aim";
  /** u16, [0, 10000]. Target, horizontal screen coordinate */
  x: number;
  /** u16, [0, 10000]. Target, vertical screen coordinate */
  y: number;
}

/**
 * FPV (order 0x1C). The control values are desired relative angles between pod and carrier; the pod
 * follows the carrier while they are invalid.
 */
export interface Fpv {
  readonly command: "fpv";
}

/**
 * OSD coordinate (order 0x06).
 */
export interface OsdCoordinate {
  readonly command: "osd_coordinate";
  /** u8, enum OsdCoordSource. */
  coord: number;
}

/**
 * Image auto reverse (order 0x07).
 */
export interface ImageReverse {
  readonly command: "image_reverse";
  /** u8, enum ImageReverseMode. */
  reverse: number;
}

/**
 * Time zone (order 0x08).
 */
export interface TimeZone {
  readonly command: "time_zone";
  /** s8. Hours from UTC (TT: S8) */
  zone: number;
}

/**
 * Shutter (order 0x20).
 *
 * See erratum E-SHUTTER-RECORD-PARAM.
 */
export interface Shutter {
  readonly command: "shutter";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM) */
  cameras: number;
}

/**
 * Start/stop recording (order 0x21). Starts or stops recording (the document's title is 'Start/stop
 * recording'; whether the pod toggles or reads the byte as start/stop is open, see
 * E-SHUTTER-RECORD-PARAM).
 *
 * See erratum E-SHUTTER-RECORD-PARAM.
 */
export interface Record {
  readonly command: "record";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM) */
  cameras: number;
}

/**
 * Zoom in continuously (order 0x22).
 */
export interface ZoomIn {
  readonly command: "zoom_in";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate */
  cameras: number;
}

/**
 * Zoom out continuously (order 0x23).
 */
export interface ZoomOut {
  readonly command: "zoom_out";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate */
  cameras: number;
}

/**
 * Zoom stop (order 0x24).
 */
export interface ZoomStop {
  readonly command: "zoom_stop";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate */
  cameras: number;
}

/**
 * Zoom to specified rate (order 0x25). A negative ZZ is the desired zoom rate, resolution 0.1x (-10
 * is 1x, -150 is 15x). A positive ZZ is the desired fraction of the zoom range: 1 is the minimum
 * rate, 10000 the maximum (on a 30x camera -10 and 1 give 1x, -150 and 5000 give 15x, -300 and
 * 10000 give 30x). The attainable maximum depends on the product.
 */
export interface ZoomTo {
  readonly command: "zoom_to";
  /** u8, camera mask (bit n = camera n+1). KK: cameras to operate */
  cameras: number;
  /** s16, [-32768, -10] or [1, 10000]. ZZ: negative = rate in 0.1x; positive = ratio of the zoom range */
  zoom: number;
}

/**
 * Focus (order 0x26).
 *
 * Constant parameter byte: 0 = 0x01.
 */
export interface Focus {
  readonly command: "focus";
}

/**
 * Palette (order 0x2A). The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal)
 * mask.
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface Palette {
  readonly command: "palette";
  /** u8, [0, 10]. TT: desired palette mode; 0x00 - next palette option */
  palette: number;
}

/**
 * Night vision (order 0x2B).
 *
 * Constant parameter byte: 0 = 0x01.
 */
export interface NightVision {
  readonly command: "night_vision";
  /** u8, enum NightVisionMode. */
  mode: number;
}

/**
 * Area temperature measurement (order 0x30). Measurement area corners in screen coordinates (origin
 * top-left, X rightwards, Y downwards, [0,0]..[10000,10000]).
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface AreaTemp {
  readonly command: "area_temp";
  /** u8, enum OnOff. TT: area temperature measurement off/on */
  action: number;
  /** u16, [0, 10000]. Top-left corner, horizontal */
  x0: number;
  /** u16, [0, 10000]. Top-left corner, vertical */
  y0: number;
  /** u16, [0, 10000]. Lower-right corner, horizontal */
  x1: number;
  /** u16, [0, 10000]. Lower-right corner, vertical */
  y1: number;
}

/**
 * Temperature alert (order 0x31).
 *
 * See erratum E-TEMP-ALERT-TT-TEXT.
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface TempAlert {
  readonly command: "temp_alert";
  /** u8, enum OnOff. TT: temperature alert off/on */
  action: number;
  /** s16, resolution 0.1 degC. High alert temperature */
  high: number;
  /** s16, resolution 0.1 degC. Low alert temperature */
  low: number;
}

/**
 * Isotherm (order 0x32).
 *
 * See erratum E-ISOTHERM-ORDER.
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface Isotherm {
  readonly command: "isotherm";
  /** u8, enum IsothermMode. TT */
  mode: number;
  /** s16, resolution 0.1 degC. High temperature threshold */
  high: number;
  /** s16, resolution 0.1 degC. Low temperature threshold */
  low: number;
}

/**
 * Spot temperature measurement (order 0x33).
 *
 * See erratum E-SPOT-TEMP-OFF-COORDINATES.
 *
 * Constant parameter byte: 0 = 0x02.
 */
export interface SpotTemp {
  readonly command: "spot_temp";
  /** u8, enum OnOff. TT: spot temperature measurement off/on */
  action: number;
  /** u16, [0, 10000]. Measurement point, horizontal screen coordinate */
  x: number;
  /** u16, [0, 10000]. Measurement point, vertical screen coordinate */
  y: number;
}

/**
 * OSD (order 0x73).
 *
 * See erratum E-OSD-PARAM-MEANING.
 */
export interface Osd {
  readonly command: "osd";
  /** u8, enum OnOff. TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped) */
  display: number;
}

/**
 * Pic-in-pic (order 0x74).
 */
export interface Pip {
  readonly command: "pip";
  /** u8, [0, 4]. TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option */
  mode: number;
}

/**
 * Target detection (order 0x75).
 */
export interface Detection {
  readonly command: "detection";
  /** u8, enum OnOff. */
  enable: number;
}

/**
 * Zoom camera digital zoom (order 0x76).
 */
export interface DigitalZoom {
  readonly command: "digital_zoom";
  /** u8, enum OnOff. */
  enable: number;
}

/**
 * Lighting (order 0x80). Turning the light on turns night vision on too; turning it off does not
 * turn night vision off.
 *
 * See erratum E-LIGHTING-OFF.
 */
export interface Lighting {
  readonly command: "lighting";
  /** u8. TT: lighting intensity; 0 switches the light off (the example) */
  intensity: number;
}

/**
 * Continuous ranging (order 0x81).
 */
export interface Ranging {
  readonly command: "ranging";
  /** u8, enum RangingMode. */
  mode: number;
}

/** An order the spec does not define, with its raw parameter bytes. */
export interface UnknownCommand {
  readonly command: null;
  /** The order byte; not one the spec defines. */
  order: number;
  /** Bytes 70..S-3, at most 185. */
  payload: Uint8Array;
}

/** The command of a host packet. */
export type Command =
  | Null
  | Calibration
  | Neutral
  | OsdCoordinate
  | ImageReverse
  | TimeZone
  | AngleControl
  | HeadLock
  | HeadFollow
  | Orthoview
  | EulerControl
  | GazeGuide
  | GazeLock
  | Track
  | ClickToAim
  | Fpv
  | Shutter
  | Record
  | ZoomIn
  | ZoomOut
  | ZoomStop
  | ZoomTo
  | Focus
  | Palette
  | NightVision
  | AreaTemp
  | TempAlert
  | Isotherm
  | SpotTemp
  | Osd
  | Pip
  | Detection
  | DigitalZoom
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

/** Every command the spec defines, by order code. */
export const COMMANDS: ReadonlyMap<number, CommandInfo> = new Map<number, CommandInfo>([
  [
    0x00,
    {
      name: "null",
      order: 0x00,
      title: "Null",
      paramSize: 0,
      fingerprint: 0x8c108f48,
      params: [],
      states: new Map([]),
      failedCameras: false,
      hasState: false,
      doc: "Separates commands with the same order (see transport.repeat_rule).",
    },
  ],
  [
    0x01,
    {
      name: "calibration",
      order: 0x01,
      title: "Calibration",
      paramSize: 0,
      fingerprint: 0xe4bd5f7e,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"], [0x02, "operating"]]),
      failedCameras: false,
      hasState: true,
      doc: "The pod must keep static while calibrating, which lasts a few seconds.",
    },
  ],
  [
    0x03,
    {
      name: "neutral",
      order: 0x03,
      title: "Neutral",
      paramSize: 0,
      fingerprint: 0x042f51c3,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Head lock and head follow: the pod returns its pitch and yaw to neutral without switching mode. Orthoview: returns its yaw to neutral. No response in angle control, Euler angle control, gaze, track and FPV modes. The control values should be invalid while this command is in progress.",
    },
  ],
  [
    0x06,
    {
      name: "osd_coordinate",
      order: 0x06,
      title: "OSD coordinate",
      paramSize: 1,
      fingerprint: 0x9d84afd0,
      params: [
        {
          name: "coord",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "osd_coord_source",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x07,
    {
      name: "image_reverse",
      order: 0x07,
      title: "Image auto reverse",
      paramSize: 1,
      fingerprint: 0x0a2000c9,
      params: [
        {
          name: "reverse",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "image_reverse_mode",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x08,
    {
      name: "time_zone",
      order: 0x08,
      title: "Time zone",
      paramSize: 1,
      fingerprint: 0xbded6b0a,
      params: [
        {
          name: "zone",
          offset: 0,
          type: "s8",
          size: 1,
          scale: null,
          unit: "h",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Hours from UTC (TT: S8)",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x10,
    {
      name: "angle_control",
      order: 0x10,
      title: "Angle control",
      paramSize: 0,
      fingerprint: 0x5ab70b82,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Roll and pitch are desired Euler angles, yaw the desired relative angle.",
    },
  ],
  [
    0x11,
    {
      name: "head_lock",
      order: 0x11,
      title: "Head lock",
      paramSize: 0,
      fingerprint: 0x6e008e48,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x12,
    {
      name: "head_follow",
      order: 0x12,
      title: "Head follow",
      paramSize: 0,
      fingerprint: 0x497cca24,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "The yaw follows the carrier when its control value is 0 or invalid.",
    },
  ],
  [
    0x13,
    {
      name: "orthoview",
      order: 0x13,
      title: "Orthoview",
      paramSize: 0,
      fingerprint: 0x627ce0ce,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Pitch is held at -90 deg Euler angle. The yaw follows the carrier when its control value is 0 or invalid after switching from head follow.",
    },
  ],
  [
    0x14,
    {
      name: "euler_control",
      order: 0x14,
      title: "Euler angle control",
      paramSize: 0,
      fingerprint: 0xca9fa60c,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x15,
    {
      name: "gaze_guide",
      order: 0x15,
      title: "Gaze (geo-coordinates guide)",
      paramSize: 12,
      fingerprint: 0x0609d876,
      params: [
        {
          name: "lon",
          offset: 0,
          type: "s32",
          size: 4,
          scale: 1e-07,
          unit: "deg",
          decimals: 7,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Longitude of the point of interest (PP PP PP PP)",
        },
        {
          name: "lat",
          offset: 4,
          type: "s32",
          size: 4,
          scale: 1e-07,
          unit: "deg",
          decimals: 7,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Latitude of the point of interest (QQ QQ QQ QQ)",
        },
        {
          name: "alt",
          offset: 8,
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
          doc: "Altitude of the point of interest, 1 mm (RR RR RR RR)",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "The pod constantly aims at the given geo-coordinate point while the control values are 0 or invalid; when they are valid and not 0 it switches to gaze (geo-target lock). Needs valid carrier INS data.",
    },
  ],
  [
    0x16,
    {
      name: "gaze_lock",
      order: 0x16,
      title: "Gaze (geo-target lock)",
      paramSize: 0,
      fingerprint: 0x09f617e4,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "The pod constantly aims at the geographic target in the centre of view while the control values are 0 or invalid. Needs valid carrier INS data.",
    },
  ],
  [
    0x17,
    {
      name: "track",
      order: 0x17,
      title: "Track",
      paramSize: 10,
      fingerprint: 0xe533b78c,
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
          constant: 1,
          cameraMask: false,
          doc: "",
        },
        {
          name: "action",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "track_action",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT",
        },
        {
          name: "x0",
          offset: 2,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target frame top-left corner, horizontal",
        },
        {
          name: "y0",
          offset: 4,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target frame top-left corner, vertical",
        },
        {
          name: "x1",
          offset: 6,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target frame lower-right corner, horizontal",
        },
        {
          name: "y1",
          offset: 8,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target frame lower-right corner, vertical",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Realised by the pod's built-in image processing unit. Screen coordinates: origin top-left, X rightwards, Y downwards; the screen spans [0,0]..[10000,10000].",
    },
  ],
  [
    0x1A,
    {
      name: "click_to_aim",
      order: 0x1A,
      title: "Click to aim",
      paramSize: 5,
      fingerprint: 0x7a0a3e2c,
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
          constant: 1,
          cameraMask: false,
          doc: "",
        },
        {
          name: "x",
          offset: 1,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target, horizontal screen coordinate",
        },
        {
          name: "y",
          offset: 3,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Target, vertical screen coordinate",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Aims at the given screen point, then switches to head lock. The control values should be invalid while this command is in progress.",
    },
  ],
  [
    0x1C,
    {
      name: "fpv",
      order: 0x1C,
      title: "FPV",
      paramSize: 0,
      fingerprint: 0x5cd077b4,
      params: [],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "The control values are desired relative angles between pod and carrier; the pod follows the carrier while they are invalid.",
    },
  ],
  [
    0x20,
    {
      name: "shutter",
      order: 0x20,
      title: "Shutter",
      paramSize: 1,
      fingerprint: 0xd5bb766a,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x21,
    {
      name: "record",
      order: 0x21,
      title: "Start/stop recording",
      paramSize: 1,
      fingerprint: 0xe4eb9319,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "Starts or stops recording (the document's title is 'Start/stop recording'; whether the pod toggles or reads the byte as start/stop is open, see E-SHUTTER-RECORD-PARAM).",
    },
  ],
  [
    0x22,
    {
      name: "zoom_in",
      order: 0x22,
      title: "Zoom in continuously",
      paramSize: 1,
      fingerprint: 0xa3e4a43f,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x23,
    {
      name: "zoom_out",
      order: 0x23,
      title: "Zoom out continuously",
      paramSize: 1,
      fingerprint: 0x62e6aeff,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x24,
    {
      name: "zoom_stop",
      order: 0x24,
      title: "Zoom stop",
      paramSize: 1,
      fingerprint: 0xf16002e6,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x25,
    {
      name: "zoom_to",
      order: 0x25,
      title: "Zoom to specified rate",
      paramSize: 3,
      fingerprint: 0xa8c13c61,
      params: [
        {
          name: "cameras",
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
          constant: null,
          cameraMask: true,
          doc: "KK: cameras to operate",
        },
        {
          name: "zoom",
          offset: 1,
          type: "s16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[-32768, -10], [1, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "ZZ: negative = rate in 0.1x; positive = ratio of the zoom range",
        },
      ],
      states: new Map([[0x00, "success"]]),
      failedCameras: true,
      hasState: true,
      doc: "A negative ZZ is the desired zoom rate, resolution 0.1x (-10 is 1x, -150 is 15x). A positive ZZ is the desired fraction of the zoom range: 1 is the minimum rate, 10000 the maximum (on a 30x camera -10 and 1 give 1x, -150 and 5000 give 15x, -300 and 10000 give 30x). The attainable maximum depends on the product.",
    },
  ],
  [
    0x26,
    {
      name: "focus",
      order: 0x26,
      title: "Focus",
      paramSize: 1,
      fingerprint: 0x8a777ccc,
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
          constant: 1,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x2A,
    {
      name: "palette",
      order: 0x2A,
      title: "Palette",
      paramSize: 2,
      fingerprint: 0x765a2d33,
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
          ranges: [[0, 10]],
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
  [
    0x2B,
    {
      name: "night_vision",
      order: 0x2B,
      title: "Night vision",
      paramSize: 2,
      fingerprint: 0xd699584d,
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
          constant: 1,
          cameraMask: false,
          doc: "",
        },
        {
          name: "mode",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "night_vision_mode",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x30,
    {
      name: "area_temp",
      order: 0x30,
      title: "Area temperature measurement",
      paramSize: 10,
      fingerprint: 0xb9515c22,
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
          name: "action",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: area temperature measurement off/on",
        },
        {
          name: "x0",
          offset: 2,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Top-left corner, horizontal",
        },
        {
          name: "y0",
          offset: 4,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Top-left corner, vertical",
        },
        {
          name: "x1",
          offset: 6,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Lower-right corner, horizontal",
        },
        {
          name: "y1",
          offset: 8,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Lower-right corner, vertical",
        },
      ],
      states: new Map([[0x00, "success"], [0x02, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Measurement area corners in screen coordinates (origin top-left, X rightwards, Y downwards, [0,0]..[10000,10000]).",
    },
  ],
  [
    0x31,
    {
      name: "temp_alert",
      order: 0x31,
      title: "Temperature alert",
      paramSize: 6,
      fingerprint: 0x4a47c3e1,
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
          name: "action",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: temperature alert off/on",
        },
        {
          name: "high",
          offset: 2,
          type: "s16",
          size: 2,
          scale: 0.1,
          unit: "degC",
          decimals: 1,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "High alert temperature",
        },
        {
          name: "low",
          offset: 4,
          type: "s16",
          size: 2,
          scale: 0.1,
          unit: "degC",
          decimals: 1,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Low alert temperature",
        },
      ],
      states: new Map([[0x00, "success"], [0x02, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x32,
    {
      name: "isotherm",
      order: 0x32,
      title: "Isotherm",
      paramSize: 6,
      fingerprint: 0x6036b880,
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
          name: "mode",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "isotherm_mode",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT",
        },
        {
          name: "high",
          offset: 2,
          type: "s16",
          size: 2,
          scale: 0.1,
          unit: "degC",
          decimals: 1,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "High temperature threshold",
        },
        {
          name: "low",
          offset: 4,
          type: "s16",
          size: 2,
          scale: 0.1,
          unit: "degC",
          decimals: 1,
          enum: null,
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Low temperature threshold",
        },
      ],
      states: new Map([[0x00, "success"], [0x02, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x33,
    {
      name: "spot_temp",
      order: 0x33,
      title: "Spot temperature measurement",
      paramSize: 6,
      fingerprint: 0x81298818,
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
          name: "action",
          offset: 1,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: spot temperature measurement off/on",
        },
        {
          name: "x",
          offset: 2,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Measurement point, horizontal screen coordinate",
        },
        {
          name: "y",
          offset: 4,
          type: "u16",
          size: 2,
          scale: null,
          unit: "",
          decimals: 0,
          enum: null,
          bits: [],
          ranges: [[0, 10000]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "Measurement point, vertical screen coordinate",
        },
      ],
      states: new Map([[0x00, "success"], [0x02, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x73,
    {
      name: "osd",
      order: 0x73,
      title: "OSD",
      paramSize: 1,
      fingerprint: 0xb9fa7fb5,
      params: [
        {
          name: "display",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x74,
    {
      name: "pip",
      order: 0x74,
      title: "Pic-in-pic",
      paramSize: 1,
      fingerprint: 0xee9220f6,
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
          ranges: [[0, 4]],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x75,
    {
      name: "detection",
      order: 0x75,
      title: "Target detection",
      paramSize: 1,
      fingerprint: 0x17c901cb,
      params: [
        {
          name: "enable",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x76,
    {
      name: "digital_zoom",
      order: 0x76,
      title: "Zoom camera digital zoom",
      paramSize: 1,
      fingerprint: 0xd1be3fba,
      params: [
        {
          name: "enable",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "on_off",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
  [
    0x80,
    {
      name: "lighting",
      order: 0x80,
      title: "Lighting",
      paramSize: 1,
      fingerprint: 0x08945bc9,
      params: [
        {
          name: "intensity",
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
          constant: null,
          cameraMask: false,
          doc: "TT: lighting intensity; 0 switches the light off (the example)",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "Turning the light on turns night vision on too; turning it off does not turn night vision off.",
    },
  ],
  [
    0x81,
    {
      name: "ranging",
      order: 0x81,
      title: "Continuous ranging",
      paramSize: 1,
      fingerprint: 0xfc9201c7,
      params: [
        {
          name: "mode",
          offset: 0,
          type: "u8",
          size: 1,
          scale: null,
          unit: "",
          decimals: 0,
          enum: "ranging_mode",
          bits: [],
          ranges: [],
          reserved: false,
          constant: null,
          cameraMask: false,
          doc: "",
        },
      ],
      states: new Map([[0x00, "success"], [0x01, "fail"]]),
      failedCameras: false,
      hasState: true,
      doc: "",
    },
  ],
]);

/** The order code of each command name. */
export const ORDER_OF: { readonly [name in CommandName]: number } = {
  null: 0x00,
  calibration: 0x01,
  neutral: 0x03,
  osd_coordinate: 0x06,
  image_reverse: 0x07,
  time_zone: 0x08,
  angle_control: 0x10,
  head_lock: 0x11,
  head_follow: 0x12,
  orthoview: 0x13,
  euler_control: 0x14,
  gaze_guide: 0x15,
  gaze_lock: 0x16,
  track: 0x17,
  click_to_aim: 0x1A,
  fpv: 0x1C,
  shutter: 0x20,
  record: 0x21,
  zoom_in: 0x22,
  zoom_out: 0x23,
  zoom_stop: 0x24,
  zoom_to: 0x25,
  focus: 0x26,
  palette: 0x2A,
  night_vision: 0x2B,
  area_temp: 0x30,
  temp_alert: 0x31,
  isotherm: 0x32,
  spot_temp: 0x33,
  osd: 0x73,
  pip: 0x74,
  detection: 0x75,
  digital_zoom: 0x76,
  lighting: 0x80,
  ranging: 0x81,
};

/** The error for a command object whose `command` is no command name of this version (nor null). */
function unknownName(err: ErrorClass, command: unknown): GcuError {
  const name = (command as { command: unknown }).command;
  return new err(`command: ${show(name)} is not a command of protocol V0.2 (an undefined order is given as { command: null, order, payload })`);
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
export function checkGazeGuide(command: GazeGuide, err: ErrorClass): void {
  if ((command.lon | 0) !== command.lon) throw badInteger(err, "gaze_guide.lon", command.lon, -2147483648, 2147483647);
  if ((command.lat | 0) !== command.lat) throw badInteger(err, "gaze_guide.lat", command.lat, -2147483648, 2147483647);
  if ((command.alt | 0) !== command.alt) throw badInteger(err, "gaze_guide.alt", command.alt, -2147483648, 2147483647);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkTrack(command: Track, err: ErrorClass): void {
  if ((command.action & 0xff) !== command.action) throw badInteger(err, "track.action", command.action, 0, 255);
  if (!VALUES_TRACK_ACTION.has(command.action)) throw notMember(err, "track.action", command.action, VALUES_TRACK_ACTION);
  if ((command.x0 & 0xffff) !== command.x0) throw badInteger(err, "track.x0", command.x0, 0, 65535);
  if (!(command.x0 >= 0 && command.x0 <= 10000)) throw outOfRanges(err, "track.x0", command.x0, [[0, 10000]]);
  if ((command.y0 & 0xffff) !== command.y0) throw badInteger(err, "track.y0", command.y0, 0, 65535);
  if (!(command.y0 >= 0 && command.y0 <= 10000)) throw outOfRanges(err, "track.y0", command.y0, [[0, 10000]]);
  if ((command.x1 & 0xffff) !== command.x1) throw badInteger(err, "track.x1", command.x1, 0, 65535);
  if (!(command.x1 >= 0 && command.x1 <= 10000)) throw outOfRanges(err, "track.x1", command.x1, [[0, 10000]]);
  if ((command.y1 & 0xffff) !== command.y1) throw badInteger(err, "track.y1", command.y1, 0, 65535);
  if (!(command.y1 >= 0 && command.y1 <= 10000)) throw outOfRanges(err, "track.y1", command.y1, [[0, 10000]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkClickToAim(command: ClickToAim, err: ErrorClass): void {
  if ((command.x & 0xffff) !== command.x) throw badInteger(err, "click_to_aim.x", command.x, 0, 65535);
  if (!(command.x >= 0 && command.x <= 10000)) throw outOfRanges(err, "click_to_aim.x", command.x, [[0, 10000]]);
  if ((command.y & 0xffff) !== command.y) throw badInteger(err, "click_to_aim.y", command.y, 0, 65535);
  if (!(command.y >= 0 && command.y <= 10000)) throw outOfRanges(err, "click_to_aim.y", command.y, [[0, 10000]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkOsdCoordinate(command: OsdCoordinate, err: ErrorClass): void {
  if ((command.coord & 0xff) !== command.coord) throw badInteger(err, "osd_coordinate.coord", command.coord, 0, 255);
  if (!VALUES_OSD_COORD_SOURCE.has(command.coord)) throw notMember(err, "osd_coordinate.coord", command.coord, VALUES_OSD_COORD_SOURCE);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkImageReverse(command: ImageReverse, err: ErrorClass): void {
  if ((command.reverse & 0xff) !== command.reverse) throw badInteger(err, "image_reverse.reverse", command.reverse, 0, 255);
  if (!VALUES_IMAGE_REVERSE_MODE.has(command.reverse)) throw notMember(err, "image_reverse.reverse", command.reverse, VALUES_IMAGE_REVERSE_MODE);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkTimeZone(command: TimeZone, err: ErrorClass): void {
  if ((command.zone << 24) >> 24 !== command.zone) throw badInteger(err, "time_zone.zone", command.zone, -128, 127);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkShutter(command: Shutter, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "shutter.cameras", command.cameras, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkRecord(command: Record, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "record.cameras", command.cameras, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkZoomIn(command: ZoomIn, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "zoom_in.cameras", command.cameras, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkZoomOut(command: ZoomOut, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "zoom_out.cameras", command.cameras, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkZoomStop(command: ZoomStop, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "zoom_stop.cameras", command.cameras, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkZoomTo(command: ZoomTo, err: ErrorClass): void {
  if ((command.cameras & 0xff) !== command.cameras) throw badInteger(err, "zoom_to.cameras", command.cameras, 0, 255);
  if ((command.zoom << 16) >> 16 !== command.zoom) throw badInteger(err, "zoom_to.zoom", command.zoom, -32768, 32767);
  if (!((command.zoom >= -32768 && command.zoom <= -10) || (command.zoom >= 1 && command.zoom <= 10000))) throw outOfRanges(err, "zoom_to.zoom", command.zoom, [[-32768, -10], [1, 10000]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkPalette(command: Palette, err: ErrorClass): void {
  if ((command.palette & 0xff) !== command.palette) throw badInteger(err, "palette.palette", command.palette, 0, 255);
  if (!(command.palette >= 0 && command.palette <= 10)) throw outOfRanges(err, "palette.palette", command.palette, [[0, 10]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkNightVision(command: NightVision, err: ErrorClass): void {
  if ((command.mode & 0xff) !== command.mode) throw badInteger(err, "night_vision.mode", command.mode, 0, 255);
  if (!VALUES_NIGHT_VISION_MODE.has(command.mode)) throw notMember(err, "night_vision.mode", command.mode, VALUES_NIGHT_VISION_MODE);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkAreaTemp(command: AreaTemp, err: ErrorClass): void {
  if ((command.action & 0xff) !== command.action) throw badInteger(err, "area_temp.action", command.action, 0, 255);
  if (!VALUES_ON_OFF.has(command.action)) throw notMember(err, "area_temp.action", command.action, VALUES_ON_OFF);
  if ((command.x0 & 0xffff) !== command.x0) throw badInteger(err, "area_temp.x0", command.x0, 0, 65535);
  if (!(command.x0 >= 0 && command.x0 <= 10000)) throw outOfRanges(err, "area_temp.x0", command.x0, [[0, 10000]]);
  if ((command.y0 & 0xffff) !== command.y0) throw badInteger(err, "area_temp.y0", command.y0, 0, 65535);
  if (!(command.y0 >= 0 && command.y0 <= 10000)) throw outOfRanges(err, "area_temp.y0", command.y0, [[0, 10000]]);
  if ((command.x1 & 0xffff) !== command.x1) throw badInteger(err, "area_temp.x1", command.x1, 0, 65535);
  if (!(command.x1 >= 0 && command.x1 <= 10000)) throw outOfRanges(err, "area_temp.x1", command.x1, [[0, 10000]]);
  if ((command.y1 & 0xffff) !== command.y1) throw badInteger(err, "area_temp.y1", command.y1, 0, 65535);
  if (!(command.y1 >= 0 && command.y1 <= 10000)) throw outOfRanges(err, "area_temp.y1", command.y1, [[0, 10000]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkTempAlert(command: TempAlert, err: ErrorClass): void {
  if ((command.action & 0xff) !== command.action) throw badInteger(err, "temp_alert.action", command.action, 0, 255);
  if (!VALUES_ON_OFF.has(command.action)) throw notMember(err, "temp_alert.action", command.action, VALUES_ON_OFF);
  if ((command.high << 16) >> 16 !== command.high) throw badInteger(err, "temp_alert.high", command.high, -32768, 32767);
  if ((command.low << 16) >> 16 !== command.low) throw badInteger(err, "temp_alert.low", command.low, -32768, 32767);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkIsotherm(command: Isotherm, err: ErrorClass): void {
  if ((command.mode & 0xff) !== command.mode) throw badInteger(err, "isotherm.mode", command.mode, 0, 255);
  if (!VALUES_ISOTHERM_MODE.has(command.mode)) throw notMember(err, "isotherm.mode", command.mode, VALUES_ISOTHERM_MODE);
  if ((command.high << 16) >> 16 !== command.high) throw badInteger(err, "isotherm.high", command.high, -32768, 32767);
  if ((command.low << 16) >> 16 !== command.low) throw badInteger(err, "isotherm.low", command.low, -32768, 32767);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkSpotTemp(command: SpotTemp, err: ErrorClass): void {
  if ((command.action & 0xff) !== command.action) throw badInteger(err, "spot_temp.action", command.action, 0, 255);
  if (!VALUES_ON_OFF.has(command.action)) throw notMember(err, "spot_temp.action", command.action, VALUES_ON_OFF);
  if ((command.x & 0xffff) !== command.x) throw badInteger(err, "spot_temp.x", command.x, 0, 65535);
  if (!(command.x >= 0 && command.x <= 10000)) throw outOfRanges(err, "spot_temp.x", command.x, [[0, 10000]]);
  if ((command.y & 0xffff) !== command.y) throw badInteger(err, "spot_temp.y", command.y, 0, 65535);
  if (!(command.y >= 0 && command.y <= 10000)) throw outOfRanges(err, "spot_temp.y", command.y, [[0, 10000]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkOsd(command: Osd, err: ErrorClass): void {
  if ((command.display & 0xff) !== command.display) throw badInteger(err, "osd.display", command.display, 0, 255);
  if (!VALUES_ON_OFF.has(command.display)) throw notMember(err, "osd.display", command.display, VALUES_ON_OFF);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkPip(command: Pip, err: ErrorClass): void {
  if ((command.mode & 0xff) !== command.mode) throw badInteger(err, "pip.mode", command.mode, 0, 255);
  if (!(command.mode >= 0 && command.mode <= 4)) throw outOfRanges(err, "pip.mode", command.mode, [[0, 4]]);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkDetection(command: Detection, err: ErrorClass): void {
  if ((command.enable & 0xff) !== command.enable) throw badInteger(err, "detection.enable", command.enable, 0, 255);
  if (!VALUES_ON_OFF.has(command.enable)) throw notMember(err, "detection.enable", command.enable, VALUES_ON_OFF);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkDigitalZoom(command: DigitalZoom, err: ErrorClass): void {
  if ((command.enable & 0xff) !== command.enable) throw badInteger(err, "digital_zoom.enable", command.enable, 0, 255);
  if (!VALUES_ON_OFF.has(command.enable)) throw notMember(err, "digital_zoom.enable", command.enable, VALUES_ON_OFF);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkLighting(command: Lighting, err: ErrorClass): void {
  if ((command.intensity & 0xff) !== command.intensity) throw badInteger(err, "lighting.intensity", command.intensity, 0, 255);
}

/** Throws `err` naming the first parameter of `command` that is out of its range or enum. */
export function checkRanging(command: Ranging, err: ErrorClass): void {
  if ((command.mode & 0xff) !== command.mode) throw badInteger(err, "ranging.mode", command.mode, 0, 255);
  if (!VALUES_RANGING_MODE.has(command.mode)) throw notMember(err, "ranging.mode", command.mode, VALUES_RANGING_MODE);
}

/**
 * Throws `err` (InvalidValue by default) unless `command` can be encoded: its `command` a name of
 * this version, its parameters within their ranges and enums, an unknown order really undefined
 * and its payload at most 185 bytes.
 */
export function checkCommand(command: Command, err: ErrorClass = InvalidValue): void {
  switch (command.command) {
    case "osd_coordinate":
      checkOsdCoordinate(command, err);
      return;
    case "image_reverse":
      checkImageReverse(command, err);
      return;
    case "time_zone":
      checkTimeZone(command, err);
      return;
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
    case "area_temp":
      checkAreaTemp(command, err);
      return;
    case "temp_alert":
      checkTempAlert(command, err);
      return;
    case "isotherm":
      checkIsotherm(command, err);
      return;
    case "spot_temp":
      checkSpotTemp(command, err);
      return;
    case "osd":
      checkOsd(command, err);
      return;
    case "pip":
      checkPip(command, err);
      return;
    case "detection":
      checkDetection(command, err);
      return;
    case "digital_zoom":
      checkDigitalZoom(command, err);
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
    case "angle_control":
    case "head_lock":
    case "head_follow":
    case "orthoview":
    case "euler_control":
    case "gaze_lock":
    case "fpv":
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
    case "angle_control":
    case "head_lock":
    case "head_follow":
    case "orthoview":
    case "euler_control":
    case "gaze_lock":
    case "fpv":
      return 0;
    case "osd_coordinate":
      checkOsdCoordinate(command, InvalidValue);
      view.setUint8(at, command.coord);
      return 1;
    case "image_reverse":
      checkImageReverse(command, InvalidValue);
      view.setUint8(at, command.reverse);
      return 1;
    case "time_zone":
      checkTimeZone(command, InvalidValue);
      view.setInt8(at, command.zone);
      return 1;
    case "gaze_guide":
      checkGazeGuide(command, InvalidValue);
      view.setInt32(at, command.lon, true);
      view.setInt32(at + 4, command.lat, true);
      view.setInt32(at + 8, command.alt, true);
      return 12;
    case "track":
      checkTrack(command, InvalidValue);
      view.setUint8(at, 0x01);
      view.setUint8(at + 1, command.action);
      view.setUint16(at + 2, command.x0, true);
      view.setUint16(at + 4, command.y0, true);
      view.setUint16(at + 6, command.x1, true);
      view.setUint16(at + 8, command.y1, true);
      return 10;
    case "click_to_aim":
      checkClickToAim(command, InvalidValue);
      view.setUint8(at, 0x01);
      view.setUint16(at + 1, command.x, true);
      view.setUint16(at + 3, command.y, true);
      return 5;
    case "shutter":
      checkShutter(command, InvalidValue);
      view.setUint8(at, command.cameras);
      return 1;
    case "record":
      checkRecord(command, InvalidValue);
      view.setUint8(at, command.cameras);
      return 1;
    case "zoom_in":
      checkZoomIn(command, InvalidValue);
      view.setUint8(at, command.cameras);
      return 1;
    case "zoom_out":
      checkZoomOut(command, InvalidValue);
      view.setUint8(at, command.cameras);
      return 1;
    case "zoom_stop":
      checkZoomStop(command, InvalidValue);
      view.setUint8(at, command.cameras);
      return 1;
    case "zoom_to":
      checkZoomTo(command, InvalidValue);
      view.setUint8(at, command.cameras);
      view.setInt16(at + 1, command.zoom, true);
      return 3;
    case "focus":
      view.setUint8(at, 0x01);
      return 1;
    case "palette":
      checkPalette(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.palette);
      return 2;
    case "night_vision":
      checkNightVision(command, InvalidValue);
      view.setUint8(at, 0x01);
      view.setUint8(at + 1, command.mode);
      return 2;
    case "area_temp":
      checkAreaTemp(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.action);
      view.setUint16(at + 2, command.x0, true);
      view.setUint16(at + 4, command.y0, true);
      view.setUint16(at + 6, command.x1, true);
      view.setUint16(at + 8, command.y1, true);
      return 10;
    case "temp_alert":
      checkTempAlert(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.action);
      view.setInt16(at + 2, command.high, true);
      view.setInt16(at + 4, command.low, true);
      return 6;
    case "isotherm":
      checkIsotherm(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.mode);
      view.setInt16(at + 2, command.high, true);
      view.setInt16(at + 4, command.low, true);
      return 6;
    case "spot_temp":
      checkSpotTemp(command, InvalidValue);
      view.setUint8(at, 0x02);
      view.setUint8(at + 1, command.action);
      view.setUint16(at + 2, command.x, true);
      view.setUint16(at + 4, command.y, true);
      return 6;
    case "osd":
      checkOsd(command, InvalidValue);
      view.setUint8(at, command.display);
      return 1;
    case "pip":
      checkPip(command, InvalidValue);
      view.setUint8(at, command.mode);
      return 1;
    case "detection":
      checkDetection(command, InvalidValue);
      view.setUint8(at, command.enable);
      return 1;
    case "digital_zoom":
      checkDigitalZoom(command, InvalidValue);
      view.setUint8(at, command.enable);
      return 1;
    case "lighting":
      checkLighting(command, InvalidValue);
      view.setUint8(at, command.intensity);
      return 1;
    case "ranging":
      checkRanging(command, InvalidValue);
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
    case 0x00: {
      if (size !== 0) {
        throw badSize("null", size, 0);
      }
      return { command: "null" };
    }
    case 0x01: {
      if (size !== 0) {
        throw badSize("calibration", size, 0);
      }
      return { command: "calibration" };
    }
    case 0x03: {
      if (size !== 0) {
        throw badSize("neutral", size, 0);
      }
      return { command: "neutral" };
    }
    case 0x06: {
      if (size !== 1) {
        throw badSize("osd_coordinate", size, 1);
      }
      const command: OsdCoordinate = {
        command: "osd_coordinate",
        coord: view.getUint8(start),
      };
      checkOsdCoordinate(command, BadParams);
      return command;
    }
    case 0x07: {
      if (size !== 1) {
        throw badSize("image_reverse", size, 1);
      }
      const command: ImageReverse = {
        command: "image_reverse",
        reverse: view.getUint8(start),
      };
      checkImageReverse(command, BadParams);
      return command;
    }
    case 0x08: {
      if (size !== 1) {
        throw badSize("time_zone", size, 1);
      }
      const command: TimeZone = {
        command: "time_zone",
        zone: view.getInt8(start),
      };
      return command;
    }
    case 0x10: {
      if (size !== 0) {
        throw badSize("angle_control", size, 0);
      }
      return { command: "angle_control" };
    }
    case 0x11: {
      if (size !== 0) {
        throw badSize("head_lock", size, 0);
      }
      return { command: "head_lock" };
    }
    case 0x12: {
      if (size !== 0) {
        throw badSize("head_follow", size, 0);
      }
      return { command: "head_follow" };
    }
    case 0x13: {
      if (size !== 0) {
        throw badSize("orthoview", size, 0);
      }
      return { command: "orthoview" };
    }
    case 0x14: {
      if (size !== 0) {
        throw badSize("euler_control", size, 0);
      }
      return { command: "euler_control" };
    }
    case 0x15: {
      if (size !== 12) {
        throw badSize("gaze_guide", size, 12);
      }
      const command: GazeGuide = {
        command: "gaze_guide",
        lon: view.getInt32(start, true),
        lat: view.getInt32(start + 4, true),
        alt: view.getInt32(start + 8, true),
      };
      return command;
    }
    case 0x16: {
      if (size !== 0) {
        throw badSize("gaze_lock", size, 0);
      }
      return { command: "gaze_lock" };
    }
    case 0x17: {
      if (size !== 10) {
        throw badSize("track", size, 10);
      }
      if (view.getUint8(start) !== 0x01) {
        throw badConstant("track", 0, view.getUint8(start), 0x01);
      }
      const command: Track = {
        command: "track",
        action: view.getUint8(start + 1),
        x0: view.getUint16(start + 2, true),
        y0: view.getUint16(start + 4, true),
        x1: view.getUint16(start + 6, true),
        y1: view.getUint16(start + 8, true),
      };
      checkTrack(command, BadParams);
      return command;
    }
    case 0x1A: {
      if (size !== 5) {
        throw badSize("click_to_aim", size, 5);
      }
      if (view.getUint8(start) !== 0x01) {
        throw badConstant("click_to_aim", 0, view.getUint8(start), 0x01);
      }
      const command: ClickToAim = {
        command: "click_to_aim",
        x: view.getUint16(start + 1, true),
        y: view.getUint16(start + 3, true),
      };
      checkClickToAim(command, BadParams);
      return command;
    }
    case 0x1C: {
      if (size !== 0) {
        throw badSize("fpv", size, 0);
      }
      return { command: "fpv" };
    }
    case 0x20: {
      if (size !== 1) {
        throw badSize("shutter", size, 1);
      }
      const command: Shutter = {
        command: "shutter",
        cameras: view.getUint8(start),
      };
      return command;
    }
    case 0x21: {
      if (size !== 1) {
        throw badSize("record", size, 1);
      }
      const command: Record = {
        command: "record",
        cameras: view.getUint8(start),
      };
      return command;
    }
    case 0x22: {
      if (size !== 1) {
        throw badSize("zoom_in", size, 1);
      }
      const command: ZoomIn = {
        command: "zoom_in",
        cameras: view.getUint8(start),
      };
      return command;
    }
    case 0x23: {
      if (size !== 1) {
        throw badSize("zoom_out", size, 1);
      }
      const command: ZoomOut = {
        command: "zoom_out",
        cameras: view.getUint8(start),
      };
      return command;
    }
    case 0x24: {
      if (size !== 1) {
        throw badSize("zoom_stop", size, 1);
      }
      const command: ZoomStop = {
        command: "zoom_stop",
        cameras: view.getUint8(start),
      };
      return command;
    }
    case 0x25: {
      if (size !== 3) {
        throw badSize("zoom_to", size, 3);
      }
      const command: ZoomTo = {
        command: "zoom_to",
        cameras: view.getUint8(start),
        zoom: view.getInt16(start + 1, true),
      };
      checkZoomTo(command, BadParams);
      return command;
    }
    case 0x26: {
      if (size !== 1) {
        throw badSize("focus", size, 1);
      }
      if (view.getUint8(start) !== 0x01) {
        throw badConstant("focus", 0, view.getUint8(start), 0x01);
      }
      return { command: "focus" };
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
    case 0x2B: {
      if (size !== 2) {
        throw badSize("night_vision", size, 2);
      }
      if (view.getUint8(start) !== 0x01) {
        throw badConstant("night_vision", 0, view.getUint8(start), 0x01);
      }
      const command: NightVision = {
        command: "night_vision",
        mode: view.getUint8(start + 1),
      };
      checkNightVision(command, BadParams);
      return command;
    }
    case 0x30: {
      if (size !== 10) {
        throw badSize("area_temp", size, 10);
      }
      if (view.getUint8(start) !== 0x02) {
        throw badConstant("area_temp", 0, view.getUint8(start), 0x02);
      }
      const command: AreaTemp = {
        command: "area_temp",
        action: view.getUint8(start + 1),
        x0: view.getUint16(start + 2, true),
        y0: view.getUint16(start + 4, true),
        x1: view.getUint16(start + 6, true),
        y1: view.getUint16(start + 8, true),
      };
      checkAreaTemp(command, BadParams);
      return command;
    }
    case 0x31: {
      if (size !== 6) {
        throw badSize("temp_alert", size, 6);
      }
      if (view.getUint8(start) !== 0x02) {
        throw badConstant("temp_alert", 0, view.getUint8(start), 0x02);
      }
      const command: TempAlert = {
        command: "temp_alert",
        action: view.getUint8(start + 1),
        high: view.getInt16(start + 2, true),
        low: view.getInt16(start + 4, true),
      };
      checkTempAlert(command, BadParams);
      return command;
    }
    case 0x32: {
      if (size !== 6) {
        throw badSize("isotherm", size, 6);
      }
      if (view.getUint8(start) !== 0x02) {
        throw badConstant("isotherm", 0, view.getUint8(start), 0x02);
      }
      const command: Isotherm = {
        command: "isotherm",
        mode: view.getUint8(start + 1),
        high: view.getInt16(start + 2, true),
        low: view.getInt16(start + 4, true),
      };
      checkIsotherm(command, BadParams);
      return command;
    }
    case 0x33: {
      if (size !== 6) {
        throw badSize("spot_temp", size, 6);
      }
      if (view.getUint8(start) !== 0x02) {
        throw badConstant("spot_temp", 0, view.getUint8(start), 0x02);
      }
      const command: SpotTemp = {
        command: "spot_temp",
        action: view.getUint8(start + 1),
        x: view.getUint16(start + 2, true),
        y: view.getUint16(start + 4, true),
      };
      checkSpotTemp(command, BadParams);
      return command;
    }
    case 0x73: {
      if (size !== 1) {
        throw badSize("osd", size, 1);
      }
      const command: Osd = {
        command: "osd",
        display: view.getUint8(start),
      };
      checkOsd(command, BadParams);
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
    case 0x75: {
      if (size !== 1) {
        throw badSize("detection", size, 1);
      }
      const command: Detection = {
        command: "detection",
        enable: view.getUint8(start),
      };
      checkDetection(command, BadParams);
      return command;
    }
    case 0x76: {
      if (size !== 1) {
        throw badSize("digital_zoom", size, 1);
      }
      const command: DigitalZoom = {
        command: "digital_zoom",
        enable: view.getUint8(start),
      };
      checkDigitalZoom(command, BadParams);
      return command;
    }
    case 0x80: {
      if (size !== 1) {
        throw badSize("lighting", size, 1);
      }
      const command: Lighting = {
        command: "lighting",
        intensity: view.getUint8(start),
      };
      return command;
    }
    case 0x81: {
      if (size !== 1) {
        throw badSize("ranging", size, 1);
      }
      const command: Ranging = {
        command: "ranging",
        mode: view.getUint8(start),
      };
      checkRanging(command, BadParams);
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
