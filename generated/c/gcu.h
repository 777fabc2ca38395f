/*
 * Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * C99 codec of the XF GCU Private Protocol: framing, CRC, the four 32-byte frames, every command,
 * a resynchronising stream parser, for every protocol version of the spec set:
 * V0.2 (version byte 2, document V2.0.6): the gcu_* names.
 * V0.1 (version byte 1, document V2.0.2): the gcu_v0_1_* names; leave it out with -DGCU_NO_V0_1.
 *
 * - gcu_decode() reads the version byte and decodes with that version's layout,
 *   losslessly; gcu_encode() writes the layout of the packet's own version byte.
 *   A type of an older version that is the same as the newest one's is a typedef
 *   of it, and shares its code.
 * - No allocation, no global mutable state (reentrant), no packed structs or
 *   type punning; only <stdint.h>, <stddef.h>, <stdbool.h> and <string.h>.
 * - Frame fields hold the raw integers of the wire (engineering units in the
 *   comments). Bitfields are structs with one member per bit, reserved bits
 *   included; the *_MASK / *_SHIFT macros give the bits' positions in the raw
 *   field. Enum fields are plain integers: a value the spec does not name is
 *   kept as it is.
 * - Decoding is lossless: every packet gcu_decode() accepts, gcu_encode() turns
 *   back into the identical bytes.
 * - gcu_decode*() never read past `len`, whatever the length field says, and
 *   check, in this order: bad header, truncated (< 4 bytes), bad length (field
 *   outside [72, 257]), truncated (fewer bytes than the field
 *   says), bad length (more bytes), bad CRC, unsupported version, bad params.
 * - gcu_encode*() write into the caller's buffer and return the number of
 *   bytes written, or a negative gcu_status. They reject (GCU_ERR_INVALID_VALUE)
 *   command parameters outside their ranges, enums or constants, bitfield
 *   members wider than their bits, undefined versions and oversized raw
 *   payloads. Frame fields are otherwise limited only by their C types.
 *   On error the contents of the buffer are unspecified.
 * - Build options: -DGCU_CRC_SLICE8 for the slice-by-8 CRC (3.5 KB more .rodata).
 */
#ifndef GCU_H
#define GCU_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Packet layout ------------------------------------------------------ */

#define GCU_VERSION 2 /* the newest protocol version byte (V0.2): the gcu_* types */
#define GCU_FINGERPRINT 0xE8A50FE7u /* the wire fingerprint of this revision (generator/compat.py) */
#define GCU_MIN_LENGTH 72 /* a packet without parameters / execution state */
#define GCU_MAX_LENGTH 257 /* the longest packet the document's CRC routine can check */
#define GCU_MAX_PAYLOAD 185 /* parameter / execution state bytes at most */
#define GCU_LENGTH_OFFSET 2
#define GCU_VERSION_OFFSET 4
#define GCU_ORDER_OFFSET 69
#define GCU_PAYLOAD_OFFSET 70
#define GCU_SUB_OFFSET 37
#define GCU_SUB_SIZE 32
#define GCU_HOST_HEADER_0 0xA8u
#define GCU_HOST_HEADER_1 0xE5u
#define GCU_GCU_HEADER_0 0x8Au
#define GCU_GCU_HEADER_1 0x5Eu

/* ---- Status codes ------------------------------------------------------- */

/* What gcu_encode*() (negative) and every other function return.
 * gcu_error_kind() names them as the conformance driver does. */
typedef enum {
    GCU_OK = 0,
    GCU_ERR_TRUNCATED = -1,           /* fewer bytes than the packet needs */
    GCU_ERR_BAD_HEADER = -2,          /* the header bytes present are wrong */
    GCU_ERR_BAD_LENGTH = -3,          /* impossible length field, or more bytes than it says */
    GCU_ERR_BAD_CRC = -4,             /* the CRC does not match */
    GCU_ERR_UNSUPPORTED_VERSION = -5, /* a protocol version byte this codec does not implement */
    GCU_ERR_BAD_PARAMS = -6,          /* parameters / execution state do not fit the order */
    GCU_ERR_INVALID_VALUE = -7,       /* encode or GPS time: a value outside its field's range */
    GCU_ERR_BUFFER_TOO_SMALL = -8     /* encode: the caller's buffer cannot hold the packet */
} gcu_status;

/* A camera bitmask (KK in parameters, NN in failed execution states): bit n
 * set tags camera n+1. */
#define GCU_CAMERA_1 0x01u /* Camera 1: the visible-light zoom camera by default */
#define GCU_CAMERA_2 0x02u /* Camera 2: the thermal camera by default */
#define GCU_CAMERA_3 0x04u
#define GCU_CAMERA_4 0x08u
#define GCU_CAMERA_5 0x10u
#define GCU_CAMERA_6 0x20u
#define GCU_CAMERA_7 0x40u
#define GCU_CAMERA_8 0x80u

/* The bytes after the order of an order the spec does not define. */
typedef struct {
    uint8_t len; /* at most GCU_MAX_PAYLOAD */
    uint8_t data[GCU_MAX_PAYLOAD];
} gcu_raw_payload;

/* The GCU's order byte and execution state (every protocol version). */
typedef struct {
    uint8_t order;       /* an order code, or any other value (then raw) */
    bool has_state;      /* false when the GCU sent no execution state */
    uint8_t state;       /* the execution state byte, when has_state */
    gcu_raw_payload raw; /* undefined orders only: bytes 70..S-3 (len 0 otherwise) */
} gcu_feedback;

typedef enum {
    GCU_DIRECTION_HOST = 0,
    GCU_DIRECTION_GCU = 1
} gcu_direction;

/* ---- Enumerations (V0.2) ------------------------------------------------ */

/* Pod operating mode (GCU byte 5). The modes are entered with the order of
 * the same code.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_POD_MODE_ANGLE_CONTROL = 0x10, /* Angle control (named FPV in V2.0.2, angle control 1 in V2.0.5) */
    GCU_POD_MODE_HEAD_LOCK = 0x11, /* Head lock */
    GCU_POD_MODE_HEAD_FOLLOW = 0x12, /* Head follow */
    GCU_POD_MODE_ORTHOVIEW = 0x13, /* Orthoview */
    GCU_POD_MODE_EULER_CONTROL = 0x14, /* Euler angle control */
    GCU_POD_MODE_GAZE = 0x16, /* Gaze */
    GCU_POD_MODE_TRACK = 0x17, /* Track */
    GCU_POD_MODE_FPV = 0x1C /* FPV (named angle control 2 in V2.0.5) */
} gcu_pod_mode;

/* Request code of sub frame (host byte 30): the header of the sub frame the
 * GCU should return.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_SUB_REQUEST_NONE = 0x00, /* No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00) */
    GCU_SUB_REQUEST_SUB_FRAME_1 = 0x01 /* The GCU sub frame with header 0x01 */
} gcu_sub_request;

/* Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA)
 * thermometry type + AI core; (V) view type; (VA) view type + AI core.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_POD_CODE_Z_6A = 0x00, /* Z-6A */
    GCU_POD_CODE_Z_6C = 0x02, /* Z-6C */
    GCU_POD_CODE_Z_8RB = 0x19, /* Z-8RB */
    GCU_POD_CODE_Z_8RC = 0x1A, /* Z-8RC */
    GCU_POD_CODE_Z_9B_V3 = 0x1F, /* Z-9B_V3 */
    GCU_POD_CODE_D_80AI = 0x28, /* D-80AI */
    GCU_POD_CODE_D_90AI = 0x29, /* D-90AI */
    GCU_POD_CODE_D_80PRO = 0x2C, /* D-80Pro */
    GCU_POD_CODE_D_90PRO_TA = 0x2D, /* D-90Pro(TA) */
    GCU_POD_CODE_Z_1PRO = 0x31, /* Z-1Pro */
    GCU_POD_CODE_Z_1MINI = 0x32, /* Z-1Mini */
    GCU_POD_CODE_Z_2MINI = 0x34, /* Z-2Mini */
    GCU_POD_CODE_D_125AI_T = 0x35, /* D-125AI(T) */
    GCU_POD_CODE_D_90DE = 0x37, /* D-90DE */
    GCU_POD_CODE_D_125AI_V = 0x39, /* D-125AI(V) */
    GCU_POD_CODE_Z_9B_V4_T = 0x3A, /* Z-9B_V4(T) */
    GCU_POD_CODE_Z_9B_V4_V = 0x3B, /* Z-9B_V4(V) */
    GCU_POD_CODE_D_90PRO_VA = 0x3C, /* D-90Pro(VA) */
    GCU_POD_CODE_D_90PRO_T = 0x3D, /* D-90Pro(T) */
    GCU_POD_CODE_D_90PRO_V = 0x3E /* D-90Pro(V) */
} gcu_pod_code;

/* On off
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_ON_OFF_OFF = 0x00,
    GCU_ON_OFF_ON = 0x01
} gcu_on_off;

/* Track action
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_TRACK_ACTION_EXIT = 0x00, /* Exit tracking */
    GCU_TRACK_ACTION_START = 0x01 /* Start tracking */
} gcu_track_action;

/* Osd coord source
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_OSD_COORD_SOURCE_CARRIER = 0x00, /* OSD displays the carrier's coordinate */
    GCU_OSD_COORD_SOURCE_TARGET = 0x01 /* OSD displays the target's coordinate */
} gcu_osd_coord_source;

/* Image reverse mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_IMAGE_REVERSE_MODE_AUTO_ON = 0x00, /* Image auto reverse on */
    GCU_IMAGE_REVERSE_MODE_AUTO_OFF = 0x01 /* Image auto reverse off */
} gcu_image_reverse_mode;

/* Night vision mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_NIGHT_VISION_MODE_OFF = 0x00,
    GCU_NIGHT_VISION_MODE_ON = 0x01,
    GCU_NIGHT_VISION_MODE_AUTO = 0x02
} gcu_night_vision_mode;

/* Isotherm mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_ISOTHERM_MODE_OFF = 0x00, /* Isotherm off */
    GCU_ISOTHERM_MODE_INTERVAL = 0x01 /* Interval mode */
} gcu_isotherm_mode;

/* Ranging mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_RANGING_MODE_OFF = 0x00, /* Ranging off */
    GCU_RANGING_MODE_ON = 0x02 /* Ranging on (0x02, not 0x01: table and example agree) */
} gcu_ranging_mode;

/* Order codes (byte 69) of V0.2. */
typedef enum {
    GCU_ORDER_NULL = 0x00, /* Null */
    GCU_ORDER_CALIBRATION = 0x01, /* Calibration */
    GCU_ORDER_NEUTRAL = 0x03, /* Neutral */
    GCU_ORDER_OSD_COORDINATE = 0x06, /* OSD coordinate */
    GCU_ORDER_IMAGE_REVERSE = 0x07, /* Image auto reverse */
    GCU_ORDER_TIME_ZONE = 0x08, /* Time zone */
    GCU_ORDER_ANGLE_CONTROL = 0x10, /* Angle control */
    GCU_ORDER_HEAD_LOCK = 0x11, /* Head lock */
    GCU_ORDER_HEAD_FOLLOW = 0x12, /* Head follow */
    GCU_ORDER_ORTHOVIEW = 0x13, /* Orthoview */
    GCU_ORDER_EULER_CONTROL = 0x14, /* Euler angle control */
    GCU_ORDER_GAZE_GUIDE = 0x15, /* Gaze (geo-coordinates guide) */
    GCU_ORDER_GAZE_LOCK = 0x16, /* Gaze (geo-target lock) */
    GCU_ORDER_TRACK = 0x17, /* Track */
    GCU_ORDER_CLICK_TO_AIM = 0x1A, /* Click to aim */
    GCU_ORDER_FPV = 0x1C, /* FPV */
    GCU_ORDER_SHUTTER = 0x20, /* Shutter */
    GCU_ORDER_RECORD = 0x21, /* Start/stop recording */
    GCU_ORDER_ZOOM_IN = 0x22, /* Zoom in continuously */
    GCU_ORDER_ZOOM_OUT = 0x23, /* Zoom out continuously */
    GCU_ORDER_ZOOM_STOP = 0x24, /* Zoom stop */
    GCU_ORDER_ZOOM_TO = 0x25, /* Zoom to specified rate */
    GCU_ORDER_FOCUS = 0x26, /* Focus */
    GCU_ORDER_PALETTE = 0x2A, /* Palette */
    GCU_ORDER_NIGHT_VISION = 0x2B, /* Night vision */
    GCU_ORDER_AREA_TEMP = 0x30, /* Area temperature measurement */
    GCU_ORDER_TEMP_ALERT = 0x31, /* Temperature alert */
    GCU_ORDER_ISOTHERM = 0x32, /* Isotherm */
    GCU_ORDER_SPOT_TEMP = 0x33, /* Spot temperature measurement */
    GCU_ORDER_OSD = 0x73, /* OSD */
    GCU_ORDER_PIP = 0x74, /* Pic-in-pic */
    GCU_ORDER_DETECTION = 0x75, /* Target detection */
    GCU_ORDER_DIGITAL_ZOOM = 0x76, /* Zoom camera digital zoom */
    GCU_ORDER_LIGHTING = 0x80, /* Lighting */
    GCU_ORDER_RANGING = 0x81 /* Continuous ranging */
} gcu_order;

/* ---- Frames (V0.2) ------------------------------------------------------ */

/* host_main.status (byte 11): Status
 * One member per bit, reserved bits included; encode rejects a member wider than its bits. */
typedef struct {
    uint8_t ins_valid; /* B0: 0 - carrier's INS invalid; 1 - carrier's INS valid */
    uint8_t reserved_b1; /* B1, reserved: Reserved, 0 */
    uint8_t control_valid; /* B2: 0 - control values invalid; 1 - control values valid */
    uint8_t reserved_b3_7; /* B3~B7, reserved: Reserved, 0 */
} gcu_host_main_status;
#define GCU_HOST_MAIN_STATUS_INS_VALID_SHIFT 0
#define GCU_HOST_MAIN_STATUS_INS_VALID_MASK 0x01u
#define GCU_HOST_MAIN_STATUS_RESERVED_B1_SHIFT 1
#define GCU_HOST_MAIN_STATUS_RESERVED_B1_MASK 0x02u
#define GCU_HOST_MAIN_STATUS_CONTROL_VALID_SHIFT 2
#define GCU_HOST_MAIN_STATUS_CONTROL_VALID_MASK 0x04u
#define GCU_HOST_MAIN_STATUS_RESERVED_B3_7_SHIFT 3
#define GCU_HOST_MAIN_STATUS_RESERVED_B3_7_MASK 0xF8u

/* Main data frame from the host computer. Bytes 12-29 are very important:
 * incorrect data cause errors in the pod's attitude calculation. Bytes 5-36. */
typedef struct {
    /* Bytes 5-6, s16. Roll control value; its meaning depends on the pod operating mode
     * (see control_values and each control mode command). Works only in modes that use it.
     * See erratum E-ROLL-CONTROL-MODES. */
    int16_t roll_control;
    /* Bytes 7-8, s16. Pitch control value; meaning per operating mode. */
    int16_t pitch_control;
    /* Bytes 9-10, s16. Yaw control value; meaning per operating mode. */
    int16_t yaw_control;
    /* Byte 11, u8. Status See erratum E-AREA-TEMP-EXAMPLE-STATUS. */
    gcu_host_main_status status;
    /* Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute roll angle of
     * carrier, Euler angle, [-18000,18000). Carrier coordinate system per Appendix 3 (the
     * document's Appendix 2 reference). See erratum E-ROLL-PITCH-RANGES. */
    int16_t carrier_roll;
    /* Bytes 14-15, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute pitch angle of
     * carrier, Euler angle, [-9000,9000]. See erratum E-ROLL-PITCH-RANGES. */
    int16_t carrier_pitch;
    /* Bytes 16-17, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle of
     * carrier, Euler angle, [0,36000). */
    uint16_t carrier_yaw;
    /* Bytes 18-19, s16, resolution 0.01 m/s^2. Northward acceleration of carrier,
     * northwards positive. The three accelerations are all 0 while the carrier flies
     * straight at constant speed. */
    int16_t carrier_accel_north;
    /* Bytes 20-21, s16, resolution 0.01 m/s^2. Eastward acceleration of carrier, eastwards
     * positive. */
    int16_t carrier_accel_east;
    /* Bytes 22-23, s16, resolution 0.01 m/s^2. Upward acceleration of carrier, upwards
     * positive. */
    int16_t carrier_accel_up;
    /* Bytes 24-25, s16, resolution 0.1 m/s. Northward velocity of carrier, northwards
     * positive. See erratum E-CARRIER-VELOCITY-RESOLUTION. */
    int16_t carrier_vel_north;
    /* Bytes 26-27, s16, resolution 0.1 m/s. Eastward velocity of carrier, eastwards
     * positive. See erratum E-CARRIER-VELOCITY-RESOLUTION. */
    int16_t carrier_vel_east;
    /* Bytes 28-29, s16, resolution 0.1 m/s. Upward velocity of carrier, upwards positive.
     * See erratum E-CARRIER-VELOCITY-RESOLUTION. */
    int16_t carrier_vel_up;
    /* Byte 30, u8, gcu_sub_request. Request code of sub frame: the header of the requested
     * sub data frame from the GCU. See erratum E-SUB-REQUEST-ZERO. */
    uint8_t sub_request;
    /* Bytes 31-36, bytes[6]. Reserved, 0x00 */
    uint8_t reserved_31_36[6];
} gcu_host_main;

/* Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there
 * is no sub-frame data. Bytes 37-68. */
typedef struct {
    /* Byte 37, u8. Sub-frame header, 0x01 See erratum E-THERMOMETRY-EXAMPLE-SUBFRAME. */
    uint8_t header;
    /* Bytes 38-41, s32, resolution 1e-07 deg, range [-1800000000, 1800000000]. Longitude of
     * carrier. */
    int32_t carrier_lon;
    /* Bytes 42-45, s32, resolution 1e-07 deg, range [-900000000, 900000000]. Latitude of
     * carrier. */
    int32_t carrier_lat;
    /* Bytes 46-49, s32, resolution 0.001 m. Altitude of carrier, resolution 1 mm. */
    int32_t carrier_alt;
    /* Byte 50, u8. Available satellites. */
    uint8_t satellites;
    /* Bytes 51-54, u32, resolution 0.001 s, range [0, 604799999]. GNSS time of week in
     * milliseconds (the table says 'GNSS microsecond'). See erratum E-GNSS-TIME-UNIT. */
    uint32_t gnss_time_ms;
    /* Bytes 55-56, s16. GNSS week. */
    int16_t gnss_week;
    /* Bytes 57-60, s32, resolution 0.001 m. Relative height, resolution 1 mm. May be 0 if
     * unneeded. */
    int32_t relative_height;
    /* Bytes 61-68, bytes[8]. Reserved, 0x00 */
    uint8_t reserved_61_68[8];
} gcu_host_sub;

/* gcu_main.pod_status (bytes 6-7): Pod status (named camera status before V2.0.5).
 * One member per bit, reserved bits included; encode rejects a member wider than its bits. */
typedef struct {
    uint8_t tracking_success; /* B0: 0 - tracking fail; 1 - tracking success */
    uint8_t reserved_b1_6; /* B1~B6, reserved: Reserved */
    uint8_t range_valid; /* B7: 0 - range and target coordinate invalid; 1 - valid */
    uint8_t ranging_on; /* B8: 0 - ranging off; 1 - ranging on */
    uint8_t night_vision_on; /* B9: 0 - night vision off; 1 - night vision on */
    uint8_t lighting_on; /* B10: 0 - lighting off; 1 - lighting on */
    uint8_t reserved_b11; /* B11, reserved: Reserved (exposure mode before V0.1) */
    uint8_t upward_power_on; /* B12: 0 - downward power-on; 1 - upward power-on */
    uint8_t reserved_b13_15; /* B13~B15, reserved: Reserved */
} gcu_gcu_main_pod_status;
#define GCU_GCU_MAIN_POD_STATUS_TRACKING_SUCCESS_SHIFT 0
#define GCU_GCU_MAIN_POD_STATUS_TRACKING_SUCCESS_MASK 0x0001u
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B1_6_SHIFT 1
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B1_6_MASK 0x007Eu
#define GCU_GCU_MAIN_POD_STATUS_RANGE_VALID_SHIFT 7
#define GCU_GCU_MAIN_POD_STATUS_RANGE_VALID_MASK 0x0080u
#define GCU_GCU_MAIN_POD_STATUS_RANGING_ON_SHIFT 8
#define GCU_GCU_MAIN_POD_STATUS_RANGING_ON_MASK 0x0100u
#define GCU_GCU_MAIN_POD_STATUS_NIGHT_VISION_ON_SHIFT 9
#define GCU_GCU_MAIN_POD_STATUS_NIGHT_VISION_ON_MASK 0x0200u
#define GCU_GCU_MAIN_POD_STATUS_LIGHTING_ON_SHIFT 10
#define GCU_GCU_MAIN_POD_STATUS_LIGHTING_ON_MASK 0x0400u
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B11_SHIFT 11
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B11_MASK 0x0800u
#define GCU_GCU_MAIN_POD_STATUS_UPWARD_POWER_ON_SHIFT 12
#define GCU_GCU_MAIN_POD_STATUS_UPWARD_POWER_ON_MASK 0x1000u
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B13_15_SHIFT 13
#define GCU_GCU_MAIN_POD_STATUS_RESERVED_B13_15_MASK 0xE000u

/* Main data frame from the GCU. Bytes 5-36. */
typedef struct {
    /* Byte 5, u8, gcu_pod_mode. Pod operating mode. */
    uint8_t mode;
    /* Bytes 6-7, u16. Pod status (named camera status before V2.0.5). See erratum
     * E-POD-STATUS-BYTE-ORDER. */
    gcu_gcu_main_pod_status pod_status;
    /* Bytes 8-9, s16, range [-1000, 1000]. Horizontal target-missing; origin at the screen
     * centre, rightward positive. */
    int16_t miss_horizontal;
    /* Bytes 10-11, s16, range [-1000, 1000]. Vertical target-missing; origin at the screen
     * centre, downward positive. */
    int16_t miss_vertical;
    /* Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. X-axis angle of the
     * camera relative to the carrier, [-18000,18000). From the motor encoders, independent
     * of the carrier's INS. Camera coordinate system and rotate order per Appendix 4. */
    int16_t rel_angle_x;
    /* Bytes 14-15, s16, resolution 0.01 deg, range [-18000, 17999]. Y-axis angle of the
     * camera relative to the carrier. */
    int16_t rel_angle_y;
    /* Bytes 16-17, s16, resolution 0.01 deg, range [-18000, 17999]. Z-axis angle of the
     * camera relative to the carrier. */
    int16_t rel_angle_z;
    /* Bytes 18-19, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute roll angle of
     * camera; depends on the carrier's INS data. See erratum E-ROLL-PITCH-RANGES. */
    int16_t abs_roll;
    /* Bytes 20-21, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute pitch angle of
     * camera, [-18000,18000). See erratum E-ROLL-PITCH-RANGES. */
    int16_t abs_pitch;
    /* Bytes 22-23, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle of
     * camera, [0,36000). Two real pods have sent it signed. See erratum
     * E-CAMERA-YAW-SIGNED. */
    uint16_t abs_yaw;
    /* Bytes 24-25, s16, resolution 0.01 deg/s. X-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_x;
    /* Bytes 26-27, s16, resolution 0.01 deg/s. Y-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_y;
    /* Bytes 28-29, s16, resolution 0.01 deg/s. Z-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_z;
    /* Bytes 30-36, bytes[7]. Reserved */
    uint8_t reserved_30_36[7];
} gcu_gcu_main;

/* gcu_sub.error_code (bytes 41-42): Error code (since V2.0.5).
 * One member per bit, reserved bits included; encode rejects a member wider than its bits. */
typedef struct {
    uint8_t reserved_b0_6; /* B0~B6, reserved: Reserved */
    uint8_t pod_hw_error; /* B7: Pod hardware error */
    uint8_t reserved_b8_12; /* B8~B12, reserved: Reserved */
    uint8_t mavlink_freq_anomaly; /* B13: MAVLink communication frequency anomaly */
    uint8_t gnss_unpositioned; /* B14: GNSS unpositioned */
    uint8_t gcu_hw_error; /* B15: GCU hardware error */
} gcu_gcu_sub_error_code;
#define GCU_GCU_SUB_ERROR_CODE_RESERVED_B0_6_SHIFT 0
#define GCU_GCU_SUB_ERROR_CODE_RESERVED_B0_6_MASK 0x007Fu
#define GCU_GCU_SUB_ERROR_CODE_POD_HW_ERROR_SHIFT 7
#define GCU_GCU_SUB_ERROR_CODE_POD_HW_ERROR_MASK 0x0080u
#define GCU_GCU_SUB_ERROR_CODE_RESERVED_B8_12_SHIFT 8
#define GCU_GCU_SUB_ERROR_CODE_RESERVED_B8_12_MASK 0x1F00u
#define GCU_GCU_SUB_ERROR_CODE_MAVLINK_FREQ_ANOMALY_SHIFT 13
#define GCU_GCU_SUB_ERROR_CODE_MAVLINK_FREQ_ANOMALY_MASK 0x2000u
#define GCU_GCU_SUB_ERROR_CODE_GNSS_UNPOSITIONED_SHIFT 14
#define GCU_GCU_SUB_ERROR_CODE_GNSS_UNPOSITIONED_MASK 0x4000u
#define GCU_GCU_SUB_ERROR_CODE_GCU_HW_ERROR_SHIFT 15
#define GCU_GCU_SUB_ERROR_CODE_GCU_HW_ERROR_MASK 0x8000u

/* gcu_sub.thermal_status (byte 63): Thermal camera status (since V2.0.5).
 * One member per bit, reserved bits included; encode rejects a member wider than its bits. */
typedef struct {
    uint8_t low_temp_alert; /* B0: Low temperature alert */
    uint8_t high_temp_alert; /* B1: High temperature alert */
    uint8_t reserved_b2; /* B2, reserved: Reserved */
    uint8_t spot_temp_on; /* B3: 0 - spot temperature measurement off; 1 - on */
    uint8_t isotherm_on; /* B4: 0 - isotherm off; 1 - on */
    uint8_t temp_alert_on; /* B5: 0 - temperature alert off; 1 - on */
    uint8_t area_temp_on; /* B6: 0 - area temperature measurement off; 1 - on */
    uint8_t temp_measure_available; /* B7: 0 - temperature measurement unavailable; 1 - available */
} gcu_gcu_sub_thermal_status;
#define GCU_GCU_SUB_THERMAL_STATUS_LOW_TEMP_ALERT_SHIFT 0
#define GCU_GCU_SUB_THERMAL_STATUS_LOW_TEMP_ALERT_MASK 0x01u
#define GCU_GCU_SUB_THERMAL_STATUS_HIGH_TEMP_ALERT_SHIFT 1
#define GCU_GCU_SUB_THERMAL_STATUS_HIGH_TEMP_ALERT_MASK 0x02u
#define GCU_GCU_SUB_THERMAL_STATUS_RESERVED_B2_SHIFT 2
#define GCU_GCU_SUB_THERMAL_STATUS_RESERVED_B2_MASK 0x04u
#define GCU_GCU_SUB_THERMAL_STATUS_SPOT_TEMP_ON_SHIFT 3
#define GCU_GCU_SUB_THERMAL_STATUS_SPOT_TEMP_ON_MASK 0x08u
#define GCU_GCU_SUB_THERMAL_STATUS_ISOTHERM_ON_SHIFT 4
#define GCU_GCU_SUB_THERMAL_STATUS_ISOTHERM_ON_MASK 0x10u
#define GCU_GCU_SUB_THERMAL_STATUS_TEMP_ALERT_ON_SHIFT 5
#define GCU_GCU_SUB_THERMAL_STATUS_TEMP_ALERT_ON_MASK 0x20u
#define GCU_GCU_SUB_THERMAL_STATUS_AREA_TEMP_ON_SHIFT 6
#define GCU_GCU_SUB_THERMAL_STATUS_AREA_TEMP_ON_MASK 0x40u
#define GCU_GCU_SUB_THERMAL_STATUS_TEMP_MEASURE_AVAILABLE_SHIFT 7
#define GCU_GCU_SUB_THERMAL_STATUS_TEMP_MEASURE_AVAILABLE_MASK 0x80u

/* gcu_sub.camera_status (bytes 64-65): Camera status (since V2.0.5).
 * One member per bit, reserved bits included; encode rejects a member wider than its bits. */
typedef struct {
    uint8_t pip_mode; /* B0~B2: Pic-in-pic mode (unsigned) */
    uint8_t reserved_b3; /* B3, reserved: Reserved */
    uint8_t recording; /* B4: 0 - not recording; 1 - recording */
    uint8_t reserved_b5_10; /* B5~B10, reserved: Reserved */
    uint8_t image_reverse_off; /* B11: 0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter) */
    uint8_t osd_target_coord; /* B12: 0 - OSD displays the carrier's coordinate; 1 - the target's */
    uint8_t osd_on; /* B13: 0 - OSD off; 1 - OSD on */
    uint8_t digital_zoom_on; /* B14: 0 - digital zoom off; 1 - on */
    uint8_t detection_on; /* B15: 0 - target detection off; 1 - on */
} gcu_gcu_sub_camera_status;
#define GCU_GCU_SUB_CAMERA_STATUS_PIP_MODE_SHIFT 0
#define GCU_GCU_SUB_CAMERA_STATUS_PIP_MODE_MASK 0x0007u
#define GCU_GCU_SUB_CAMERA_STATUS_RESERVED_B3_SHIFT 3
#define GCU_GCU_SUB_CAMERA_STATUS_RESERVED_B3_MASK 0x0008u
#define GCU_GCU_SUB_CAMERA_STATUS_RECORDING_SHIFT 4
#define GCU_GCU_SUB_CAMERA_STATUS_RECORDING_MASK 0x0010u
#define GCU_GCU_SUB_CAMERA_STATUS_RESERVED_B5_10_SHIFT 5
#define GCU_GCU_SUB_CAMERA_STATUS_RESERVED_B5_10_MASK 0x07E0u
#define GCU_GCU_SUB_CAMERA_STATUS_IMAGE_REVERSE_OFF_SHIFT 11
#define GCU_GCU_SUB_CAMERA_STATUS_IMAGE_REVERSE_OFF_MASK 0x0800u
#define GCU_GCU_SUB_CAMERA_STATUS_OSD_TARGET_COORD_SHIFT 12
#define GCU_GCU_SUB_CAMERA_STATUS_OSD_TARGET_COORD_MASK 0x1000u
#define GCU_GCU_SUB_CAMERA_STATUS_OSD_ON_SHIFT 13
#define GCU_GCU_SUB_CAMERA_STATUS_OSD_ON_MASK 0x2000u
#define GCU_GCU_SUB_CAMERA_STATUS_DIGITAL_ZOOM_ON_SHIFT 14
#define GCU_GCU_SUB_CAMERA_STATUS_DIGITAL_ZOOM_ON_MASK 0x4000u
#define GCU_GCU_SUB_CAMERA_STATUS_DETECTION_ON_SHIFT 15
#define GCU_GCU_SUB_CAMERA_STATUS_DETECTION_ON_MASK 0x8000u

/* Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when
 * an illegal sub-frame header was requested. Bytes 37-68. */
typedef struct {
    /* Byte 37, u8. Sub-frame header, 0x01 */
    uint8_t header;
    /* Byte 38, u8, resolution 0.1. Hardware version (0x1F reads 3.1). See erratum
     * E-VERSION-SCALE. */
    uint8_t hw_version;
    /* Byte 39, u8, resolution 0.1. Firmware version (0x32 reads 5.0). See erratum
     * E-VERSION-SCALE. */
    uint8_t fw_version;
    /* Byte 40, u8, gcu_pod_code. Pod code, Appendix 7. */
    uint8_t pod_code;
    /* Bytes 41-42, u16. Error code (since V2.0.5). */
    gcu_gcu_sub_error_code error_code;
    /* Bytes 43-46, s32, resolution 0.1 m. Distance from target, from the range finder. -1 m
     * or 0 m means an invalid measurement. See erratum E-DISTANCE-INVALID-VALUE. */
    int32_t target_distance;
    /* Bytes 47-50, s32, resolution 1e-07 deg, range [-1800000000, 1800000000]. Longitude of
     * target; depends on the carrier's INS data. */
    int32_t target_lon;
    /* Bytes 51-54, s32, resolution 1e-07 deg, range [-900000000, 900000000]. Latitude of
     * target; depends on the carrier's INS data. See erratum E-A2-LATITUDE-BYTES. */
    int32_t target_lat;
    /* Bytes 55-58, s32, resolution 0.001 m. Altitude of target, resolution 1 mm; depends on
     * the carrier's INS data. */
    int32_t target_alt;
    /* Bytes 59-60, u16, resolution 0.1 x. Current zoom rate of camera 1 (the visible-light
     * zoom camera by default). */
    uint16_t zoom_cam1;
    /* Bytes 61-62, u16, resolution 0.1 x. Current zoom rate of camera 2 (the thermal camera
     * by default). */
    uint16_t zoom_cam2;
    /* Byte 63, u8. Thermal camera status (since V2.0.5). */
    gcu_gcu_sub_thermal_status thermal_status;
    /* Bytes 64-65, u16. Camera status (since V2.0.5). */
    gcu_gcu_sub_camera_status camera_status;
    /* Byte 66, s8, in h. Time zone, hours from UTC (since V2.0.5). */
    int8_t time_zone;
    /* Bytes 67-68, bytes[2]. Reserved */
    uint8_t reserved_67_68[2];
} gcu_gcu_sub;

/* ---- Commands (V0.2; host: order and parameters) ------------------------- */

/* Gaze (geo-coordinates guide) (order 0x15).
 * The pod constantly aims at the given geo-coordinate point while the
 * control values are 0 or invalid; when they are valid and not 0 it
 * switches to gaze (geo-target lock). Needs valid carrier INS data. See erratum E-GAZE-GUIDE-CONTROL-VALUES. */
typedef struct {
    /* s32, resolution 1e-07 deg. Longitude of the point of interest (PP PP PP PP) */
    int32_t lon;
    /* s32, resolution 1e-07 deg. Latitude of the point of interest (QQ QQ QQ QQ) */
    int32_t lat;
    /* s32, resolution 0.001 m. Altitude of the point of interest, 1 mm (RR RR RR RR) */
    int32_t alt;
} gcu_gaze_guide_params;

/* Track (order 0x17); constant parameter bytes are written and checked by the codec.
 * Realised by the pod's built-in image processing unit. Screen coordinates:
 * origin top-left, X rightwards, Y downwards; the screen spans
 * [0,0]..[10000,10000]. */
typedef struct {
    /* u8, gcu_track_action. TT */
    uint8_t action;
    /* u16, range [0, 10000]. Target frame top-left corner, horizontal */
    uint16_t x0;
    /* u16, range [0, 10000]. Target frame top-left corner, vertical */
    uint16_t y0;
    /* u16, range [0, 10000]. Target frame lower-right corner, horizontal */
    uint16_t x1;
    /* u16, range [0, 10000]. Target frame lower-right corner, vertical */
    uint16_t y1;
} gcu_track_params;

/* Click to aim (order 0x1A); constant parameter bytes are written and checked by the codec.
 * Aims at the given screen point, then switches to head lock. The control
 * values should be invalid while this command is in progress. */
typedef struct {
    /* u16, range [0, 10000]. Target, horizontal screen coordinate */
    uint16_t x;
    /* u16, range [0, 10000]. Target, vertical screen coordinate */
    uint16_t y;
} gcu_click_to_aim_params;

/* OSD coordinate (order 0x06). */
typedef struct {
    /* u8, gcu_osd_coord_source. */
    uint8_t coord;
} gcu_osd_coordinate_params;

/* Image auto reverse (order 0x07). */
typedef struct {
    /* u8, gcu_image_reverse_mode. */
    uint8_t reverse;
} gcu_image_reverse_params;

/* Time zone (order 0x08). */
typedef struct {
    /* s8, in h. Hours from UTC (TT: S8) */
    int8_t zone;
} gcu_time_zone_params;

/* Shutter (order 0x20). See erratum E-SHUTTER-RECORD-PARAM. */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate (the cell is illegible, see
     * E-SHUTTER-RECORD-PARAM) */
    uint8_t cameras;
} gcu_shutter_params;

/* Start/stop recording (order 0x21).
 * Starts or stops recording (the document's title is 'Start/stop
 * recording'; whether the pod toggles or reads the byte as start/stop is
 * open, see E-SHUTTER-RECORD-PARAM). See erratum E-SHUTTER-RECORD-PARAM. */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate (the cell is illegible, see
     * E-SHUTTER-RECORD-PARAM) */
    uint8_t cameras;
} gcu_record_params;

/* Zoom in continuously (order 0x22). */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate */
    uint8_t cameras;
} gcu_zoom_in_params;

/* Zoom out continuously (order 0x23). */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate */
    uint8_t cameras;
} gcu_zoom_out_params;

/* Zoom stop (order 0x24). */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate */
    uint8_t cameras;
} gcu_zoom_stop_params;

/* Zoom to specified rate (order 0x25).
 * A negative ZZ is the desired zoom rate, resolution 0.1x (-10 is 1x, -150
 * is 15x). A positive ZZ is the desired fraction of the zoom range: 1 is
 * the minimum rate, 10000 the maximum (on a 30x camera -10 and 1 give 1x,
 * -150 and 5000 give 15x, -300 and 10000 give 30x). The attainable maximum
 * depends on the product. */
typedef struct {
    /* u8, camera mask (GCU_CAMERA_*). KK: cameras to operate */
    uint8_t cameras;
    /* s16, range [-32768, -10] or [1, 10000]. ZZ: negative = rate in 0.1x; positive = ratio
     * of the zoom range */
    int16_t zoom;
} gcu_zoom_to_params;

/* Palette (order 0x2A); constant parameter bytes are written and checked by the codec.
 * The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal)
 * mask. */
typedef struct {
    /* u8, range [0, 10]. TT: desired palette mode; 0x00 - next palette option */
    uint8_t palette;
} gcu_palette_params;

/* Night vision (order 0x2B); constant parameter bytes are written and checked by the codec. */
typedef struct {
    /* u8, gcu_night_vision_mode. */
    uint8_t mode;
} gcu_night_vision_params;

/* Area temperature measurement (order 0x30); constant parameter bytes are written and checked by the codec.
 * Measurement area corners in screen coordinates (origin top-left, X
 * rightwards, Y downwards, [0,0]..[10000,10000]). */
typedef struct {
    /* u8, gcu_on_off. TT: area temperature measurement off/on */
    uint8_t action;
    /* u16, range [0, 10000]. Top-left corner, horizontal */
    uint16_t x0;
    /* u16, range [0, 10000]. Top-left corner, vertical */
    uint16_t y0;
    /* u16, range [0, 10000]. Lower-right corner, horizontal */
    uint16_t x1;
    /* u16, range [0, 10000]. Lower-right corner, vertical */
    uint16_t y1;
} gcu_area_temp_params;

/* Temperature alert (order 0x31); constant parameter bytes are written and checked by the codec. See erratum E-TEMP-ALERT-TT-TEXT. */
typedef struct {
    /* u8, gcu_on_off. TT: temperature alert off/on */
    uint8_t action;
    /* s16, resolution 0.1 degC. High alert temperature */
    int16_t high;
    /* s16, resolution 0.1 degC. Low alert temperature */
    int16_t low;
} gcu_temp_alert_params;

/* Isotherm (order 0x32); constant parameter bytes are written and checked by the codec. See erratum E-ISOTHERM-ORDER. */
typedef struct {
    /* u8, gcu_isotherm_mode. TT */
    uint8_t mode;
    /* s16, resolution 0.1 degC. High temperature threshold */
    int16_t high;
    /* s16, resolution 0.1 degC. Low temperature threshold */
    int16_t low;
} gcu_isotherm_params;

/* Spot temperature measurement (order 0x33); constant parameter bytes are written and checked by the codec. See erratum E-SPOT-TEMP-OFF-COORDINATES. */
typedef struct {
    /* u8, gcu_on_off. TT: spot temperature measurement off/on */
    uint8_t action;
    /* u16, range [0, 10000]. Measurement point, horizontal screen coordinate */
    uint16_t x;
    /* u16, range [0, 10000]. Measurement point, vertical screen coordinate */
    uint16_t y;
} gcu_spot_temp_params;

/* OSD (order 0x73). See erratum E-OSD-PARAM-MEANING. */
typedef struct {
    /* u8, gcu_on_off. TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped) */
    uint8_t display;
} gcu_osd_params;

/* Pic-in-pic (order 0x74). */
typedef struct {
    /* u8, range [0, 4]. TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option */
    uint8_t mode;
} gcu_pip_params;

/* Target detection (order 0x75). */
typedef struct {
    /* u8, gcu_on_off. */
    uint8_t enable;
} gcu_detection_params;

/* Zoom camera digital zoom (order 0x76). */
typedef struct {
    /* u8, gcu_on_off. */
    uint8_t enable;
} gcu_digital_zoom_params;

/* Lighting (order 0x80).
 * Turning the light on turns night vision on too; turning it off does not
 * turn night vision off. See erratum E-LIGHTING-OFF. */
typedef struct {
    /* u8. TT: lighting intensity; 0 switches the light off (the example) */
    uint8_t intensity;
} gcu_lighting_params;

/* Continuous ranging (order 0x81). */
typedef struct {
    /* u8, gcu_ranging_mode. */
    uint8_t mode;
} gcu_ranging_params;

/* A host command of V0.2: the order tags the union. Commands without named parameters
 * (null, calibration, neutral, angle_control, head_lock, head_follow, orthoview, euler_control, gaze_lock, fpv, focus)
 * have no member; an undefined order keeps its bytes in params.raw. */
typedef struct {
    uint8_t order; /* gcu_order, or any other value (then params.raw) */
    union {
        gcu_gaze_guide_params gaze_guide;
        gcu_track_params track;
        gcu_click_to_aim_params click_to_aim;
        gcu_osd_coordinate_params osd_coordinate;
        gcu_image_reverse_params image_reverse;
        gcu_time_zone_params time_zone;
        gcu_shutter_params shutter;
        gcu_record_params record;
        gcu_zoom_in_params zoom_in;
        gcu_zoom_out_params zoom_out;
        gcu_zoom_stop_params zoom_stop;
        gcu_zoom_to_params zoom_to;
        gcu_palette_params palette;
        gcu_night_vision_params night_vision;
        gcu_area_temp_params area_temp;
        gcu_temp_alert_params temp_alert;
        gcu_isotherm_params isotherm;
        gcu_spot_temp_params spot_temp;
        gcu_osd_params osd;
        gcu_pip_params pip;
        gcu_detection_params detection;
        gcu_digital_zoom_params digital_zoom;
        gcu_lighting_params lighting;
        gcu_ranging_params ranging;
        gcu_raw_payload raw;
    } params;
} gcu_command;

/* ---- Feedback (V0.2; GCU: order and execution state) --------------------- */

/* Execution states of calibration (order 0x01). */
typedef enum {
    GCU_CALIBRATION_STATE_SUCCESS = 0x00,
    GCU_CALIBRATION_STATE_FAIL = 0x01,
    GCU_CALIBRATION_STATE_OPERATING = 0x02
} gcu_calibration_state;

/* Execution states of neutral (order 0x03). */
typedef enum {
    GCU_NEUTRAL_STATE_SUCCESS = 0x00,
    GCU_NEUTRAL_STATE_FAIL = 0x01
} gcu_neutral_state;

/* Execution states of angle_control (order 0x10). */
typedef enum {
    GCU_ANGLE_CONTROL_STATE_SUCCESS = 0x00,
    GCU_ANGLE_CONTROL_STATE_FAIL = 0x01
} gcu_angle_control_state;

/* Execution states of head_lock (order 0x11). */
typedef enum {
    GCU_HEAD_LOCK_STATE_SUCCESS = 0x00,
    GCU_HEAD_LOCK_STATE_FAIL = 0x01
} gcu_head_lock_state;

/* Execution states of head_follow (order 0x12). */
typedef enum {
    GCU_HEAD_FOLLOW_STATE_SUCCESS = 0x00,
    GCU_HEAD_FOLLOW_STATE_FAIL = 0x01
} gcu_head_follow_state;

/* Execution states of orthoview (order 0x13). */
typedef enum {
    GCU_ORTHOVIEW_STATE_SUCCESS = 0x00,
    GCU_ORTHOVIEW_STATE_FAIL = 0x01
} gcu_orthoview_state;

/* Execution states of euler_control (order 0x14). */
typedef enum {
    GCU_EULER_CONTROL_STATE_SUCCESS = 0x00,
    GCU_EULER_CONTROL_STATE_FAIL = 0x01
} gcu_euler_control_state;

/* Execution states of gaze_guide (order 0x15). */
typedef enum {
    GCU_GAZE_GUIDE_STATE_SUCCESS = 0x00,
    GCU_GAZE_GUIDE_STATE_FAIL = 0x01
} gcu_gaze_guide_state;

/* Execution states of gaze_lock (order 0x16). */
typedef enum {
    GCU_GAZE_LOCK_STATE_SUCCESS = 0x00,
    GCU_GAZE_LOCK_STATE_FAIL = 0x01
} gcu_gaze_lock_state;

/* Execution states of track (order 0x17). */
typedef enum {
    GCU_TRACK_STATE_SUCCESS = 0x00,
    GCU_TRACK_STATE_FAIL = 0x01
} gcu_track_state;

/* Execution states of click_to_aim (order 0x1A). */
typedef enum {
    GCU_CLICK_TO_AIM_STATE_SUCCESS = 0x00,
    GCU_CLICK_TO_AIM_STATE_FAIL = 0x01
} gcu_click_to_aim_state;

/* Execution states of fpv (order 0x1C). */
typedef enum {
    GCU_FPV_STATE_SUCCESS = 0x00,
    GCU_FPV_STATE_FAIL = 0x01
} gcu_fpv_state;

/* Execution states of osd_coordinate (order 0x06). */
typedef enum {
    GCU_OSD_COORDINATE_STATE_SUCCESS = 0x00,
    GCU_OSD_COORDINATE_STATE_FAIL = 0x01
} gcu_osd_coordinate_state;

/* Execution states of image_reverse (order 0x07). */
typedef enum {
    GCU_IMAGE_REVERSE_STATE_SUCCESS = 0x00,
    GCU_IMAGE_REVERSE_STATE_FAIL = 0x01
} gcu_image_reverse_state;

/* Execution states of time_zone (order 0x08). */
typedef enum {
    GCU_TIME_ZONE_STATE_SUCCESS = 0x00,
    GCU_TIME_ZONE_STATE_FAIL = 0x01
} gcu_time_zone_state;

/* Execution states of shutter (order 0x20); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_SHUTTER_STATE_SUCCESS = 0x00
} gcu_shutter_state;

/* Execution states of record (order 0x21); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_RECORD_STATE_SUCCESS = 0x00
} gcu_record_state;

/* Execution states of zoom_in (order 0x22); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_ZOOM_IN_STATE_SUCCESS = 0x00
} gcu_zoom_in_state;

/* Execution states of zoom_out (order 0x23); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_ZOOM_OUT_STATE_SUCCESS = 0x00
} gcu_zoom_out_state;

/* Execution states of zoom_stop (order 0x24); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_ZOOM_STOP_STATE_SUCCESS = 0x00
} gcu_zoom_stop_state;

/* Execution states of zoom_to (order 0x25); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_ZOOM_TO_STATE_SUCCESS = 0x00
} gcu_zoom_to_state;

/* Execution states of focus (order 0x26). */
typedef enum {
    GCU_FOCUS_STATE_SUCCESS = 0x00,
    GCU_FOCUS_STATE_FAIL = 0x01
} gcu_focus_state;

/* Execution states of palette (order 0x2A). */
typedef enum {
    GCU_PALETTE_STATE_SUCCESS = 0x00,
    GCU_PALETTE_STATE_FAIL = 0x02
} gcu_palette_state;

/* Execution states of night_vision (order 0x2B). */
typedef enum {
    GCU_NIGHT_VISION_STATE_SUCCESS = 0x00,
    GCU_NIGHT_VISION_STATE_FAIL = 0x01
} gcu_night_vision_state;

/* Execution states of area_temp (order 0x30). */
typedef enum {
    GCU_AREA_TEMP_STATE_SUCCESS = 0x00,
    GCU_AREA_TEMP_STATE_FAIL = 0x02
} gcu_area_temp_state;

/* Execution states of temp_alert (order 0x31). */
typedef enum {
    GCU_TEMP_ALERT_STATE_SUCCESS = 0x00,
    GCU_TEMP_ALERT_STATE_FAIL = 0x02
} gcu_temp_alert_state;

/* Execution states of isotherm (order 0x32). */
typedef enum {
    GCU_ISOTHERM_STATE_SUCCESS = 0x00,
    GCU_ISOTHERM_STATE_FAIL = 0x02
} gcu_isotherm_state;

/* Execution states of spot_temp (order 0x33). */
typedef enum {
    GCU_SPOT_TEMP_STATE_SUCCESS = 0x00,
    GCU_SPOT_TEMP_STATE_FAIL = 0x02
} gcu_spot_temp_state;

/* Execution states of osd (order 0x73). */
typedef enum {
    GCU_OSD_STATE_SUCCESS = 0x00,
    GCU_OSD_STATE_FAIL = 0x01
} gcu_osd_state;

/* Execution states of pip (order 0x74). */
typedef enum {
    GCU_PIP_STATE_SUCCESS = 0x00,
    GCU_PIP_STATE_FAIL = 0x01
} gcu_pip_state;

/* Execution states of detection (order 0x75). */
typedef enum {
    GCU_DETECTION_STATE_SUCCESS = 0x00,
    GCU_DETECTION_STATE_FAIL = 0x01
} gcu_detection_state;

/* Execution states of digital_zoom (order 0x76). */
typedef enum {
    GCU_DIGITAL_ZOOM_STATE_SUCCESS = 0x00,
    GCU_DIGITAL_ZOOM_STATE_FAIL = 0x01
} gcu_digital_zoom_state;

/* Execution states of lighting (order 0x80). */
typedef enum {
    GCU_LIGHTING_STATE_SUCCESS = 0x00,
    GCU_LIGHTING_STATE_FAIL = 0x01
} gcu_lighting_state;

/* Execution states of ranging (order 0x81). */
typedef enum {
    GCU_RANGING_STATE_SUCCESS = 0x00,
    GCU_RANGING_STATE_FAIL = 0x01
} gcu_ranging_state;

/* ---- Packets (V0.2) ----------------------------------------------------- */

/* From the host computer (flight controller, companion computer, ground
 * station) to the GCU. */
typedef struct {
    uint8_t version;    /* GCU_VERSION (the first member of every packet struct) */
    gcu_host_main main;
    bool has_sub;       /* false: bytes 37-68 are all zero */
    gcu_host_sub sub;
    gcu_command command;
} gcu_host_packet;

/* From the GCU (gimbal control unit of the pod) to the host, one answer per
 * valid host packet. */
typedef struct {
    uint8_t version;    /* GCU_VERSION (the first member of every packet struct) */
    gcu_gcu_main main;
    bool has_sub;       /* false: bytes 37-68 are all zero */
    gcu_gcu_sub sub;
    gcu_feedback feedback;
} gcu_gcu_packet;

/* A host packet with every field zero, version GCU_VERSION and the null command. */
void gcu_host_packet_init(gcu_host_packet *pkt);

/* Write `pkt` (version GCU_VERSION) into buf[0..size-1]: the number of bytes written, or a negative gcu_status. */
int gcu_encode_host(const gcu_host_packet *pkt, uint8_t *buf, size_t size);

/* Decode exactly one host packet of V0.2, after the checks of gcu_check_frame:
 * the other direction's packet is GCU_ERR_BAD_HEADER, another version's GCU_ERR_UNSUPPORTED_VERSION.
 * Every member the packet defines is written (the sub frame is all zero without one; of the
 * params union, only the order's member, or raw for an undefined order). On error *out is unspecified. */
int gcu_decode_host(const uint8_t *data, size_t len, gcu_host_packet *out);

/* A gcu packet with every field zero, version GCU_VERSION. */
void gcu_gcu_packet_init(gcu_gcu_packet *pkt);

/* Write `pkt` (version GCU_VERSION) into buf[0..size-1]: the number of bytes written, or a negative gcu_status. */
int gcu_encode_gcu(const gcu_gcu_packet *pkt, uint8_t *buf, size_t size);

/* Decode exactly one gcu packet of V0.2, after the checks of gcu_check_frame:
 * the other direction's packet is GCU_ERR_BAD_HEADER, another version's GCU_ERR_UNSUPPORTED_VERSION.
 * Every member the packet defines is written (the sub frame is all zero without one; of the
 * params union, only the order's member, or raw for an undefined order). On error *out is unspecified. */
int gcu_decode_gcu(const uint8_t *data, size_t len, gcu_gcu_packet *out);

/* The spec's name of an order of V0.2 ("zoom_to"), or NULL when it does not define it. */
const char *gcu_command_name(uint8_t order);

/* The name of an execution state of `order` ("success", "fail", "operating",
 * "failed_cameras"), or NULL when the order has no such named state. */
const char *gcu_state_name(uint8_t order, uint8_t state);

/* The mask of the cameras that failed (GCU_CAMERA_*) when `state` is one, else 0. */
uint8_t gcu_failed_cameras(uint8_t order, uint8_t state);

/* The model name of a pod code ("D-90AI"), or NULL for a code the spec does not name. */
const char *gcu_model_name(uint8_t pod_code);

/* True if the model with `pod_code` supports `order` (Appendix 8): an order the
 * spec does not define is supported by no model, a command the table does not
 * list by every model, a listed command only by the models the table marks. */
bool gcu_supports(uint8_t pod_code, uint8_t order);

/* ==== Protocol V0.1 (document V2.0.2) ===================================== */

/* Packets with version byte 1, in the layout of document V2.0.2: every
 * name of this version has the prefix gcu_v0_1_ / GCU_V0_1_. Define GCU_NO_V0_1
 * (for every file that includes gcu.h, e.g. in CFLAGS) to build without it:
 * gcu_decode() then answers GCU_ERR_UNSUPPORTED_VERSION for these packets. */
#ifndef GCU_NO_V0_1
#define GCU_V0_1_VERSION 1 /* the protocol version byte of V0.1 */
#define GCU_V0_1_FINGERPRINT 0x59FE0CEBu /* the wire fingerprint of document V2.0.2 */

/* ---- Enumerations (V0.1) ------------------------------------------------ */

/* Pod operating mode (GCU byte 5). The modes are entered with the order of
 * the same code.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_POD_MODE_FPV = 0x10, /* FPV (renamed angle control 1 in V2.0.5, angle control in V2.0.6) */
    GCU_V0_1_POD_MODE_HEAD_LOCK = 0x11, /* Head lock */
    GCU_V0_1_POD_MODE_HEAD_FOLLOW = 0x12, /* Head follow */
    GCU_V0_1_POD_MODE_ORTHOVIEW = 0x13, /* Orthoview */
    GCU_V0_1_POD_MODE_EULER_CONTROL = 0x14, /* Euler angle control */
    GCU_V0_1_POD_MODE_GAZE = 0x16, /* Gaze */
    GCU_V0_1_POD_MODE_TRACK = 0x17 /* Track */
} gcu_v0_1_pod_mode;

/* Request code of sub frame (host byte 30): the header of the sub frame the
 * GCU should return.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_SUB_REQUEST_NONE = 0x00, /* No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00) */
    GCU_V0_1_SUB_REQUEST_SUB_FRAME_1 = 0x01 /* The GCU sub frame with header 0x01 */
} gcu_v0_1_sub_request;

/* Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA)
 * thermometry type + AI core; (V) view type; (VA) view type + AI core.
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_POD_CODE_Z_6A = 0x00, /* Z-6A */
    GCU_V0_1_POD_CODE_Z_6C = 0x02, /* Z-6C */
    GCU_V0_1_POD_CODE_Z_8RB = 0x19, /* Z-8RB */
    GCU_V0_1_POD_CODE_Z_8RC = 0x1A, /* Z-8RC */
    GCU_V0_1_POD_CODE_Z_9B_V3 = 0x1F, /* Z-9B_V3 */
    GCU_V0_1_POD_CODE_D_80AI = 0x28, /* D-80AI */
    GCU_V0_1_POD_CODE_D_90AI = 0x29, /* D-90AI */
    GCU_V0_1_POD_CODE_D_80PRO = 0x2C, /* D-80Pro */
    GCU_V0_1_POD_CODE_D_90PRO_TA = 0x2D, /* D-90Pro(TA) */
    GCU_V0_1_POD_CODE_Z_1PRO = 0x31, /* Z-1Pro */
    GCU_V0_1_POD_CODE_Z_1MINI = 0x32, /* Z-1Mini */
    GCU_V0_1_POD_CODE_Z_2MINI = 0x34, /* Z-2Mini */
    GCU_V0_1_POD_CODE_D_125AI_T = 0x35, /* D-125AI(T) */
    GCU_V0_1_POD_CODE_D_90DE = 0x37, /* D-90DE */
    GCU_V0_1_POD_CODE_D_125AI_V = 0x39, /* D-125AI(V) */
    GCU_V0_1_POD_CODE_Z_9B_V4_T = 0x3A, /* Z-9B_V4(T) */
    GCU_V0_1_POD_CODE_Z_9B_V4_V = 0x3B, /* Z-9B_V4(V) */
    GCU_V0_1_POD_CODE_D_90PRO_VA = 0x3C, /* D-90Pro(VA) */
    GCU_V0_1_POD_CODE_D_90PRO_T = 0x3D, /* D-90Pro(T) */
    GCU_V0_1_POD_CODE_D_90PRO_V = 0x3E /* D-90Pro(V) */
} gcu_v0_1_pod_code;

/* On off
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_ON_OFF_OFF = 0x00,
    GCU_V0_1_ON_OFF_ON = 0x01
} gcu_v0_1_on_off;

/* Track action
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_TRACK_ACTION_EXIT = 0x00, /* Exit tracking */
    GCU_V0_1_TRACK_ACTION_START = 0x01 /* Start tracking */
} gcu_v0_1_track_action;

/* Night vision mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_NIGHT_VISION_MODE_OFF = 0x00,
    GCU_V0_1_NIGHT_VISION_MODE_ON = 0x01,
    GCU_V0_1_NIGHT_VISION_MODE_AUTO = 0x02
} gcu_v0_1_night_vision_mode;

/* Ranging mode
 * Stored in u8 fields; values the spec does not name are kept. */
typedef enum {
    GCU_V0_1_RANGING_MODE_OFF = 0x00, /* Ranging off */
    GCU_V0_1_RANGING_MODE_ON = 0x02 /* Ranging on (0x02, not 0x01: table and example agree) */
} gcu_v0_1_ranging_mode;

/* Order codes (byte 69) of V0.1. */
typedef enum {
    GCU_V0_1_ORDER_NULL = 0x00, /* Null */
    GCU_V0_1_ORDER_CALIBRATION = 0x01, /* Calibration */
    GCU_V0_1_ORDER_NEUTRAL = 0x03, /* Neutral */
    GCU_V0_1_ORDER_FPV = 0x10, /* FPV */
    GCU_V0_1_ORDER_HEAD_LOCK = 0x11, /* Head lock */
    GCU_V0_1_ORDER_HEAD_FOLLOW = 0x12, /* Head follow */
    GCU_V0_1_ORDER_ORTHOVIEW = 0x13, /* Orthoview */
    GCU_V0_1_ORDER_EULER_CONTROL = 0x14, /* Euler angle control */
    GCU_V0_1_ORDER_GAZE_GUIDE = 0x15, /* Gaze (geo-coordinates guide) */
    GCU_V0_1_ORDER_GAZE_LOCK = 0x16, /* Gaze (geo-target lock) */
    GCU_V0_1_ORDER_TRACK = 0x17, /* Track */
    GCU_V0_1_ORDER_CLICK_TO_AIM = 0x1A, /* Click to aim */
    GCU_V0_1_ORDER_SHUTTER = 0x20, /* Shutter */
    GCU_V0_1_ORDER_RECORD = 0x21, /* Start/stop recording */
    GCU_V0_1_ORDER_ZOOM_IN = 0x22, /* Zoom in continuously */
    GCU_V0_1_ORDER_ZOOM_OUT = 0x23, /* Zoom out continuously */
    GCU_V0_1_ORDER_ZOOM_STOP = 0x24, /* Zoom stop */
    GCU_V0_1_ORDER_ZOOM_TO = 0x25, /* Zoom to specified rate */
    GCU_V0_1_ORDER_FOCUS = 0x26, /* Focus */
    GCU_V0_1_ORDER_PALETTE = 0x2A, /* Palette */
    GCU_V0_1_ORDER_NIGHT_VISION = 0x2B, /* Night vision */
    GCU_V0_1_ORDER_OSD = 0x73, /* OSD */
    GCU_V0_1_ORDER_PIP = 0x74, /* Pic-in-pic */
    GCU_V0_1_ORDER_LIGHTING = 0x80, /* Lighting */
    GCU_V0_1_ORDER_RANGING = 0x81 /* Continuous ranging */
} gcu_v0_1_order;

/* ---- Frames (V0.1) ------------------------------------------------------ */

/* host_main.status (byte 11): the same bits as gcu_host_main_status. */
typedef gcu_host_main_status gcu_v0_1_host_main_status;
#define GCU_V0_1_HOST_MAIN_STATUS_INS_VALID_SHIFT 0
#define GCU_V0_1_HOST_MAIN_STATUS_INS_VALID_MASK 0x01u
#define GCU_V0_1_HOST_MAIN_STATUS_RESERVED_B1_SHIFT 1
#define GCU_V0_1_HOST_MAIN_STATUS_RESERVED_B1_MASK 0x02u
#define GCU_V0_1_HOST_MAIN_STATUS_CONTROL_VALID_SHIFT 2
#define GCU_V0_1_HOST_MAIN_STATUS_CONTROL_VALID_MASK 0x04u
#define GCU_V0_1_HOST_MAIN_STATUS_RESERVED_B3_7_SHIFT 3
#define GCU_V0_1_HOST_MAIN_STATUS_RESERVED_B3_7_MASK 0xF8u

/* host_main of V0.1: the same fields as gcu_host_main. */
typedef gcu_host_main gcu_v0_1_host_main;

/* host_sub of V0.1: the same fields as gcu_host_sub. */
typedef gcu_host_sub gcu_v0_1_host_sub;

/* gcu_main.camera_status (bytes 6-7): the same bits as gcu_gcu_main_pod_status. */
typedef gcu_gcu_main_pod_status gcu_v0_1_gcu_main_camera_status;
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_TRACKING_SUCCESS_SHIFT 0
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_TRACKING_SUCCESS_MASK 0x0001u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B1_6_SHIFT 1
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B1_6_MASK 0x007Eu
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RANGE_VALID_SHIFT 7
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RANGE_VALID_MASK 0x0080u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RANGING_ON_SHIFT 8
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RANGING_ON_MASK 0x0100u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_NIGHT_VISION_ON_SHIFT 9
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_NIGHT_VISION_ON_MASK 0x0200u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_LIGHTING_ON_SHIFT 10
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_LIGHTING_ON_MASK 0x0400u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B11_SHIFT 11
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B11_MASK 0x0800u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_UPWARD_POWER_ON_SHIFT 12
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_UPWARD_POWER_ON_MASK 0x1000u
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B13_15_SHIFT 13
#define GCU_V0_1_GCU_MAIN_CAMERA_STATUS_RESERVED_B13_15_MASK 0xE000u

/* Main data frame from the GCU. Bytes 5-36. */
typedef struct {
    /* Byte 5, u8, gcu_v0_1_pod_mode. Pod operating mode. */
    uint8_t mode;
    /* Bytes 6-7, u16. Pod status (named camera status before V2.0.5). See erratum
     * E-POD-STATUS-BYTE-ORDER. */
    gcu_v0_1_gcu_main_camera_status camera_status;
    /* Bytes 8-9, s16, range [-1000, 1000]. Horizontal target-missing; origin at the screen
     * centre, rightward positive. */
    int16_t miss_horizontal;
    /* Bytes 10-11, s16, range [-1000, 1000]. Vertical target-missing; origin at the screen
     * centre, downward positive. */
    int16_t miss_vertical;
    /* Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 17999]. X-axis angle of the
     * camera relative to the carrier, [-18000,18000). From the motor encoders, independent
     * of the carrier's INS. Camera coordinate system and rotate order per Appendix 4. */
    int16_t rel_angle_x;
    /* Bytes 14-15, s16, resolution 0.01 deg, range [-18000, 17999]. Y-axis angle of the
     * camera relative to the carrier. */
    int16_t rel_angle_y;
    /* Bytes 16-17, s16, resolution 0.01 deg, range [-18000, 17999]. Z-axis angle of the
     * camera relative to the carrier. */
    int16_t rel_angle_z;
    /* Bytes 18-19, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute roll angle of
     * camera; depends on the carrier's INS data. See erratum E-ROLL-PITCH-RANGES. */
    int16_t abs_roll;
    /* Bytes 20-21, s16, resolution 0.01 deg, range [-18000, 17999]. Absolute pitch angle of
     * camera, [-18000,18000). See erratum E-ROLL-PITCH-RANGES. */
    int16_t abs_pitch;
    /* Bytes 22-23, u16, resolution 0.01 deg, range [0, 35999]. Absolute yaw angle of
     * camera, [0,36000). Two real pods have sent it signed. See erratum
     * E-CAMERA-YAW-SIGNED. */
    uint16_t abs_yaw;
    /* Bytes 24-25, s16, resolution 0.01 deg/s. X-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_x;
    /* Bytes 26-27, s16, resolution 0.01 deg/s. Y-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_y;
    /* Bytes 28-29, s16, resolution 0.01 deg/s. Z-axis absolute angular velocity of camera.
     * See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION. */
    int16_t ang_vel_z;
    /* Bytes 30-36, bytes[7]. Reserved */
    uint8_t reserved_30_36[7];
} gcu_v0_1_gcu_main;

/* Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when
 * an illegal sub-frame header was requested. Bytes 37-68. */
typedef struct {
    /* Byte 37, u8. Sub-frame header, 0x01 */
    uint8_t header;
    /* Byte 38, u8, resolution 0.1. Hardware version (0x1F reads 3.1). See erratum
     * E-VERSION-SCALE. */
    uint8_t hw_version;
    /* Byte 39, u8, resolution 0.1. Firmware version (0x32 reads 5.0). See erratum
     * E-VERSION-SCALE. */
    uint8_t fw_version;
    /* Byte 40, u8, gcu_v0_1_pod_code. Pod code, Appendix 7. */
    uint8_t pod_code;
    /* Bytes 41-42, bytes[2]. Reserved (error code since V2.0.5) */
    uint8_t reserved_41_42[2];
    /* Bytes 43-46, s32, resolution 0.1 m. Distance from target, from the range finder. -1 m
     * or 0 m means an invalid measurement. See erratum E-DISTANCE-INVALID-VALUE. */
    int32_t target_distance;
    /* Bytes 47-50, s32, resolution 1e-07 deg, range [-1800000000, 1800000000]. Longitude of
     * target; depends on the carrier's INS data. */
    int32_t target_lon;
    /* Bytes 51-54, s32, resolution 1e-07 deg, range [-900000000, 900000000]. Latitude of
     * target; depends on the carrier's INS data. See erratum E-A2-LATITUDE-BYTES. */
    int32_t target_lat;
    /* Bytes 55-58, s32, resolution 0.001 m. Altitude of target, resolution 1 mm; depends on
     * the carrier's INS data. */
    int32_t target_alt;
    /* Bytes 59-60, u16, resolution 0.1 x. Current zoom rate of camera 1 (the visible-light
     * zoom camera by default). */
    uint16_t zoom_cam1;
    /* Bytes 61-62, u16, resolution 0.1 x. Current zoom rate of camera 2 (the thermal camera
     * by default). */
    uint16_t zoom_cam2;
    /* Bytes 63-68, bytes[6]. Reserved (thermal camera status, camera status and time zone
     * since V2.0.5) */
    uint8_t reserved_63_68[6];
} gcu_v0_1_gcu_sub;

/* ---- Commands (V0.1; host: order and parameters) ------------------------- */

/* Gaze (geo-coordinates guide) (order 0x15): the same parameters as gcu_gaze_guide_params. */
typedef gcu_gaze_guide_params gcu_v0_1_gaze_guide_params;

/* Track (order 0x17): the same parameters as gcu_track_params. */
typedef gcu_track_params gcu_v0_1_track_params;

/* Click to aim (order 0x1A): the same parameters as gcu_click_to_aim_params. */
typedef gcu_click_to_aim_params gcu_v0_1_click_to_aim_params;

/* Shutter (order 0x20): the same parameters as gcu_shutter_params. */
typedef gcu_shutter_params gcu_v0_1_shutter_params;

/* Start/stop recording (order 0x21): the same parameters as gcu_record_params. */
typedef gcu_record_params gcu_v0_1_record_params;

/* Zoom in continuously (order 0x22): the same parameters as gcu_zoom_in_params. */
typedef gcu_zoom_in_params gcu_v0_1_zoom_in_params;

/* Zoom out continuously (order 0x23): the same parameters as gcu_zoom_out_params. */
typedef gcu_zoom_out_params gcu_v0_1_zoom_out_params;

/* Zoom stop (order 0x24): the same parameters as gcu_zoom_stop_params. */
typedef gcu_zoom_stop_params gcu_v0_1_zoom_stop_params;

/* Zoom to specified rate (order 0x25): the same parameters as gcu_zoom_to_params. */
typedef gcu_zoom_to_params gcu_v0_1_zoom_to_params;

/* Palette (order 0x2A); constant parameter bytes are written and checked by the codec.
 * The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal)
 * mask. */
typedef struct {
    /* u8, range [0, 100]. TT: desired palette mode; 0x00 - next palette option */
    uint8_t palette;
} gcu_v0_1_palette_params;

/* Night vision (order 0x2B): the same parameters as gcu_night_vision_params. */
typedef gcu_night_vision_params gcu_v0_1_night_vision_params;

/* OSD (order 0x73): the same parameters as gcu_osd_params. */
typedef gcu_osd_params gcu_v0_1_osd_params;

/* Pic-in-pic (order 0x74). */
typedef struct {
    /* u8, range [0, 0]. TT: 0x00 - next pic-in-pic option (the only value before V2.0.5) */
    uint8_t mode;
} gcu_v0_1_pip_params;

/* Lighting (order 0x80): the same parameters as gcu_lighting_params. */
typedef gcu_lighting_params gcu_v0_1_lighting_params;

/* Continuous ranging (order 0x81): the same parameters as gcu_ranging_params. */
typedef gcu_ranging_params gcu_v0_1_ranging_params;

/* A host command of V0.1: the order tags the union. Commands without named parameters
 * (null, calibration, neutral, fpv, head_lock, head_follow, orthoview, euler_control, gaze_lock, focus)
 * have no member; an undefined order keeps its bytes in params.raw. */
typedef struct {
    uint8_t order; /* gcu_v0_1_order, or any other value (then params.raw) */
    union {
        gcu_v0_1_gaze_guide_params gaze_guide;
        gcu_v0_1_track_params track;
        gcu_v0_1_click_to_aim_params click_to_aim;
        gcu_v0_1_shutter_params shutter;
        gcu_v0_1_record_params record;
        gcu_v0_1_zoom_in_params zoom_in;
        gcu_v0_1_zoom_out_params zoom_out;
        gcu_v0_1_zoom_stop_params zoom_stop;
        gcu_v0_1_zoom_to_params zoom_to;
        gcu_v0_1_palette_params palette;
        gcu_v0_1_night_vision_params night_vision;
        gcu_v0_1_osd_params osd;
        gcu_v0_1_pip_params pip;
        gcu_v0_1_lighting_params lighting;
        gcu_v0_1_ranging_params ranging;
        gcu_raw_payload raw;
    } params;
} gcu_v0_1_command;

/* ---- Feedback (V0.1; GCU: order and execution state) --------------------- */

/* Execution states of calibration (order 0x01). */
typedef enum {
    GCU_V0_1_CALIBRATION_STATE_SUCCESS = 0x00,
    GCU_V0_1_CALIBRATION_STATE_FAIL = 0x01,
    GCU_V0_1_CALIBRATION_STATE_OPERATING = 0x02
} gcu_v0_1_calibration_state;

/* Execution states of neutral (order 0x03). */
typedef enum {
    GCU_V0_1_NEUTRAL_STATE_SUCCESS = 0x00,
    GCU_V0_1_NEUTRAL_STATE_FAIL = 0x01
} gcu_v0_1_neutral_state;

/* Execution states of fpv (order 0x10). */
typedef enum {
    GCU_V0_1_FPV_STATE_SUCCESS = 0x00,
    GCU_V0_1_FPV_STATE_FAIL = 0x01
} gcu_v0_1_fpv_state;

/* Execution states of head_lock (order 0x11). */
typedef enum {
    GCU_V0_1_HEAD_LOCK_STATE_SUCCESS = 0x00,
    GCU_V0_1_HEAD_LOCK_STATE_FAIL = 0x01
} gcu_v0_1_head_lock_state;

/* Execution states of head_follow (order 0x12). */
typedef enum {
    GCU_V0_1_HEAD_FOLLOW_STATE_SUCCESS = 0x00,
    GCU_V0_1_HEAD_FOLLOW_STATE_FAIL = 0x01
} gcu_v0_1_head_follow_state;

/* Execution states of orthoview (order 0x13). */
typedef enum {
    GCU_V0_1_ORTHOVIEW_STATE_SUCCESS = 0x00,
    GCU_V0_1_ORTHOVIEW_STATE_FAIL = 0x01
} gcu_v0_1_orthoview_state;

/* Execution states of euler_control (order 0x14). */
typedef enum {
    GCU_V0_1_EULER_CONTROL_STATE_SUCCESS = 0x00,
    GCU_V0_1_EULER_CONTROL_STATE_FAIL = 0x01
} gcu_v0_1_euler_control_state;

/* Execution states of gaze_guide (order 0x15). */
typedef enum {
    GCU_V0_1_GAZE_GUIDE_STATE_SUCCESS = 0x00,
    GCU_V0_1_GAZE_GUIDE_STATE_FAIL = 0x01
} gcu_v0_1_gaze_guide_state;

/* Execution states of gaze_lock (order 0x16). */
typedef enum {
    GCU_V0_1_GAZE_LOCK_STATE_SUCCESS = 0x00,
    GCU_V0_1_GAZE_LOCK_STATE_FAIL = 0x01
} gcu_v0_1_gaze_lock_state;

/* Execution states of track (order 0x17). */
typedef enum {
    GCU_V0_1_TRACK_STATE_SUCCESS = 0x00,
    GCU_V0_1_TRACK_STATE_FAIL = 0x01
} gcu_v0_1_track_state;

/* Execution states of click_to_aim (order 0x1A). */
typedef enum {
    GCU_V0_1_CLICK_TO_AIM_STATE_SUCCESS = 0x00,
    GCU_V0_1_CLICK_TO_AIM_STATE_FAIL = 0x01
} gcu_v0_1_click_to_aim_state;

/* Execution states of shutter (order 0x20); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_SHUTTER_STATE_SUCCESS = 0x00
} gcu_v0_1_shutter_state;

/* Execution states of record (order 0x21); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_RECORD_STATE_SUCCESS = 0x00
} gcu_v0_1_record_state;

/* Execution states of zoom_in (order 0x22); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_ZOOM_IN_STATE_SUCCESS = 0x00
} gcu_v0_1_zoom_in_state;

/* Execution states of zoom_out (order 0x23); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_ZOOM_OUT_STATE_SUCCESS = 0x00
} gcu_v0_1_zoom_out_state;

/* Execution states of zoom_stop (order 0x24); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_ZOOM_STOP_STATE_SUCCESS = 0x00
} gcu_v0_1_zoom_stop_state;

/* Execution states of zoom_to (order 0x25); any other non-zero state is the mask of the cameras that failed (GCU_CAMERA_*). */
typedef enum {
    GCU_V0_1_ZOOM_TO_STATE_SUCCESS = 0x00
} gcu_v0_1_zoom_to_state;

/* Execution states of focus (order 0x26). */
typedef enum {
    GCU_V0_1_FOCUS_STATE_SUCCESS = 0x00,
    GCU_V0_1_FOCUS_STATE_FAIL = 0x01
} gcu_v0_1_focus_state;

/* Execution states of palette (order 0x2A). */
typedef enum {
    GCU_V0_1_PALETTE_STATE_SUCCESS = 0x00,
    GCU_V0_1_PALETTE_STATE_FAIL = 0x02
} gcu_v0_1_palette_state;

/* Execution states of night_vision (order 0x2B). */
typedef enum {
    GCU_V0_1_NIGHT_VISION_STATE_SUCCESS = 0x00,
    GCU_V0_1_NIGHT_VISION_STATE_FAIL = 0x01
} gcu_v0_1_night_vision_state;

/* Execution states of osd (order 0x73). */
typedef enum {
    GCU_V0_1_OSD_STATE_SUCCESS = 0x00,
    GCU_V0_1_OSD_STATE_FAIL = 0x01
} gcu_v0_1_osd_state;

/* Execution states of pip (order 0x74). */
typedef enum {
    GCU_V0_1_PIP_STATE_SUCCESS = 0x00,
    GCU_V0_1_PIP_STATE_FAIL = 0x01
} gcu_v0_1_pip_state;

/* Execution states of lighting (order 0x80). */
typedef enum {
    GCU_V0_1_LIGHTING_STATE_SUCCESS = 0x00,
    GCU_V0_1_LIGHTING_STATE_FAIL = 0x01
} gcu_v0_1_lighting_state;

/* Execution states of ranging (order 0x81). */
typedef enum {
    GCU_V0_1_RANGING_STATE_SUCCESS = 0x00,
    GCU_V0_1_RANGING_STATE_FAIL = 0x01
} gcu_v0_1_ranging_state;

/* ---- Packets (V0.1) ----------------------------------------------------- */

/* From the host computer (flight controller, companion computer, ground
 * station) to the GCU. */
typedef struct {
    uint8_t version;    /* GCU_V0_1_VERSION (the first member of every packet struct) */
    gcu_v0_1_host_main main;
    bool has_sub;       /* false: bytes 37-68 are all zero */
    gcu_v0_1_host_sub sub;
    gcu_v0_1_command command;
} gcu_v0_1_host_packet;

/* From the GCU (gimbal control unit of the pod) to the host, one answer per
 * valid host packet. */
typedef struct {
    uint8_t version;    /* GCU_V0_1_VERSION (the first member of every packet struct) */
    gcu_v0_1_gcu_main main;
    bool has_sub;       /* false: bytes 37-68 are all zero */
    gcu_v0_1_gcu_sub sub;
    gcu_feedback feedback;
} gcu_v0_1_gcu_packet;

/* A host packet with every field zero, version GCU_V0_1_VERSION and the null command. */
void gcu_v0_1_host_packet_init(gcu_v0_1_host_packet *pkt);

/* Write `pkt` (version GCU_V0_1_VERSION) into buf[0..size-1]: the number of bytes written, or a negative gcu_status. */
int gcu_v0_1_encode_host(const gcu_v0_1_host_packet *pkt, uint8_t *buf, size_t size);

/* Decode exactly one host packet of V0.1, after the checks of gcu_check_frame:
 * the other direction's packet is GCU_ERR_BAD_HEADER, another version's GCU_ERR_UNSUPPORTED_VERSION.
 * Every member the packet defines is written (the sub frame is all zero without one; of the
 * params union, only the order's member, or raw for an undefined order). On error *out is unspecified. */
int gcu_v0_1_decode_host(const uint8_t *data, size_t len, gcu_v0_1_host_packet *out);

/* A gcu packet with every field zero, version GCU_V0_1_VERSION. */
void gcu_v0_1_gcu_packet_init(gcu_v0_1_gcu_packet *pkt);

/* Write `pkt` (version GCU_V0_1_VERSION) into buf[0..size-1]: the number of bytes written, or a negative gcu_status. */
int gcu_v0_1_encode_gcu(const gcu_v0_1_gcu_packet *pkt, uint8_t *buf, size_t size);

/* Decode exactly one gcu packet of V0.1, after the checks of gcu_check_frame:
 * the other direction's packet is GCU_ERR_BAD_HEADER, another version's GCU_ERR_UNSUPPORTED_VERSION.
 * Every member the packet defines is written (the sub frame is all zero without one; of the
 * params union, only the order's member, or raw for an undefined order). On error *out is unspecified. */
int gcu_v0_1_decode_gcu(const uint8_t *data, size_t len, gcu_v0_1_gcu_packet *out);

/* The spec's name of an order of V0.1 ("zoom_to"), or NULL when it does not define it. */
const char *gcu_v0_1_command_name(uint8_t order);

/* The name of an execution state of `order` ("success", "fail", "operating",
 * "failed_cameras"), or NULL when the order has no such named state. */
const char *gcu_v0_1_state_name(uint8_t order, uint8_t state);

/* The mask of the cameras that failed (GCU_CAMERA_*) when `state` is one, else 0. */
uint8_t gcu_v0_1_failed_cameras(uint8_t order, uint8_t state);

/* The model name of a pod code ("D-90AI"), or NULL for a code the spec does not name. */
const char *gcu_v0_1_model_name(uint8_t pod_code);

/* True if the model with `pod_code` supports `order`: V0.1 has no
 * supported-command list, so every order it defines is supported by every model. */
bool gcu_v0_1_supports(uint8_t pod_code, uint8_t order);
#endif /* GCU_NO_V0_1 */

/* ---- Packets of every version ------------------------------------------- */

/* A packet of either direction and any protocol version. `direction` and the
 * version byte tag the union: the version is the first member of every packet
 * struct, so u.host.version (u.gcu.version) can be read whichever of the host
 * (GCU) members is in use; GCU_VERSION: u.host, u.gcu; GCU_V0_1_VERSION: u.v0_1_host, u.v0_1_gcu. */
typedef struct {
    gcu_direction direction;
    union {
        gcu_host_packet host;
        gcu_gcu_packet gcu;
#ifndef GCU_NO_V0_1
        gcu_v0_1_host_packet v0_1_host;
        gcu_v0_1_gcu_packet v0_1_gcu;
#endif
    } u;
} gcu_packet;

/* ---- Encoding and decoding ---------------------------------------------- */

/* Either direction, as pkt->direction says, in the layout of the packet's version byte. */
int gcu_encode(const gcu_packet *pkt, uint8_t *buf, size_t size);

/* Decode exactly one packet of either direction and any protocol version built
 * in; GCU_OK or a gcu_status. Check the version byte before reading the union. */
int gcu_decode(const uint8_t *data, size_t len, gcu_packet *out);

/* The checks of decoding up to the version (header, length, CRC, a version byte
 * built in): GCU_OK when data[0..len-1] is one well-framed packet. */
int gcu_check_frame(const uint8_t *data, size_t len);

/* ---- Stream parser ------------------------------------------------------ */

/* Recovers complete, CRC-valid packets from a noisy byte stream (a UART with
 * garbage at power-up, lost bytes, a TCP read that splits a packet anywhere).
 * Feed it chunks of any size, down to one byte; it does no allocation and holds
 * at most one maximum-size packet (GCU_MAX_LENGTH bytes) of state in this
 * caller-owned struct.
 *
 * A candidate packet starts at a header byte pair. It is rejected when its
 * length field is impossible (below GCU_MIN_LENGTH, above GCU_MAX_LENGTH, or
 * above the longest packet the spec allows for its protocol version, direction
 * and order) or when its CRC does not match. On a rejection the parser drops ONE
 * byte and rescans from the next, never skipping a whole claimed length, so a
 * valid packet that starts inside rejected bytes is still found. A false header
 * can claim up to GCU_MAX_LENGTH bytes and so hold back the packets behind it
 * until they have arrived: the document forbids a bus idle inside a packet, so
 * call gcu_stream_finish() at the end of the data or when the link goes idle.
 *
 *     const uint8_t *p = rx, *pkt;
 *     size_t n = rx_len, len;
 *     while ((len = gcu_stream_next(&stream, &p, &n, &pkt)) != 0)
 *         handle(pkt, len);                   (gcu_decode(pkt, len, &packet) ...)
 *
 * The counters are public and only ever grow (modulo 2^32); the other members
 * are the parser's own. */
typedef struct {
    uint32_t packets;       /* packets out */
    uint32_t skipped_bytes; /* bytes dropped while resynchronising */
    uint32_t garbage_runs;  /* maximal runs of dropped bytes between packets: a run counts once */
    uint32_t crc_errors;    /* candidates rejected by their CRC */
    uint32_t bad_lengths;   /* candidates rejected by an impossible length field */
    uint32_t incomplete;    /* candidates cut off by gcu_stream_finish() */
    uint16_t head;          /* private: buf[head..len-1] are the bytes held */
    uint16_t len;
    bool in_garbage;
    uint8_t buf[GCU_MAX_LENGTH];
} gcu_stream;

/* A parser with nothing held and every counter 0. */
void gcu_stream_init(gcu_stream *s);

/* Take bytes from *data (advancing *data and decreasing *len) until a packet is
 * complete: return its length and point *packet at its first byte, or return 0
 * once every byte has been taken (then *len is 0). Call it again, with what is
 * left, until it returns 0. *packet points into your data or into *s, and stays
 * valid until the next call on *s (and while your data does). */
size_t gcu_stream_next(gcu_stream *s, const uint8_t **data, size_t *len, const uint8_t **packet);

/* End of data or bus idle: the incomplete candidate is rejected (counted in
 * `incomplete`, one byte dropped) and the bytes held behind it are parsed. Call
 * it until it returns 0; each packet it finds is returned as by gcu_stream_next(). */
size_t gcu_stream_finish(gcu_stream *s, const uint8_t **packet);

/* Bytes held while waiting for the rest of a candidate packet. */
size_t gcu_stream_pending(const gcu_stream *s);

/* ---- Helpers ------------------------------------------------------------ */

#define GCU_CRC16_INIT 0x0000u
#define GCU_CRC16_CHECK 0x31C3u /* CRC of "123456789" */
/* gcu_crc16 of a whole packet, header to CRC field, when its CRC field is right, and only then:
 * one CRC pass over the packet checks it (the decoders and the stream parser do). */
#define GCU_CRC16_RESIDUE 0x0000u

/* CRC-16/XMODEM (poly 0x1021) of data[0..len-1], table-driven: by default one
 * byte at a time from a 512-byte table (small, for microcontrollers); built with
 * -DGCU_CRC_SLICE8, eight bytes at a time from 4096 bytes of tables (slice-by-8,
 * several times faster on a desktop CPU). The same results either way. */
uint16_t gcu_crc16(const uint8_t *data, size_t len);

/* Continue a CRC: gcu_crc16(d, n) == gcu_crc16_update(GCU_CRC16_INIT, d, n). */
uint16_t gcu_crc16_update(uint16_t crc, const uint8_t *data, size_t len);

/* GPS time and UTC without leap seconds (Appendix 6), with defined behaviour:
 * invalid input returns GCU_ERR_INVALID_VALUE and leaves the outputs alone
 * (erratum E-GPS-TIME-ROUTINES). Times are seconds since 1970-01-01 00:00:00. */
#define GCU_GPS_MIN_YEAR 1970
#define GCU_GPS_MAX_YEAR 2099
#define GCU_GPS_MAX_WEEK 32767
#define GCU_GPS_SECONDS_PER_WEEK 604800
#define GCU_GPS_EPOCH 315964800 /* 1980, 1, 6, 0, 0, 0 */

/* ep = {year, month, day, hour, minute, second}: year in [GCU_GPS_MIN_YEAR, GCU_GPS_MAX_YEAR],
 * a real calendar day, hour 0-23, minute 0-59, second 0-59. */
int gcu_epoch2time(const int32_t ep[6], int64_t *time);

/* week in [0, GCU_GPS_MAX_WEEK], sec (of week) in [0, GCU_GPS_SECONDS_PER_WEEK - 1]. */
int gcu_gpst2time(int32_t week, int32_t sec, int64_t *time);

/* GPS week and millisecond of week (the host sub frame's gnss_week and gnss_time_ms)
 * of a time from GCU_GPS_EPOCH to the end of week GCU_GPS_MAX_WEEK. */
int gcu_time2gps(int64_t time, int16_t *week, uint32_t *msec);

/* The kind of a status code as the conformance driver names it ("bad_crc"), "ok" for GCU_OK. */
const char *gcu_error_kind(int code);

/* A one-line English description of a status code. */
const char *gcu_strerror(int code);

#ifdef __cplusplus
}
#endif

#endif /* GCU_H */
