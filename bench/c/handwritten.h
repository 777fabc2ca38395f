/*
 * The baseline of the C benchmark: the codec a careful engineer writes by hand
 * for protocol V0.2 (document V2.0.6), without the generator. It reads and
 * writes every field with shifts (no memcpy of structs, no packed structs), keeps
 * the same fields as generated/c/gcu.h (bitfields as one member per bit, reserved
 * bytes, the sub frame's presence), checks header, length, CRC (byte table, or
 * slice-by-8 with HW_CRC_SLICE8: one pass over the whole packet, CRC field
 * included, compared with 0) and version, and checks the command parameters'
 * constants, ranges and enums, as the generated codec does. bench/c/bench.c verifies it against the golden
 * packets and against the generated codec before timing anything.
 */
#ifndef HW_H
#define HW_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum { HW_OK = 0, HW_TRUNCATED = -1, HW_BAD_HEADER = -2, HW_BAD_LENGTH = -3, HW_BAD_CRC = -4, HW_BAD_VERSION = -5, HW_BAD_PARAMS = -6,
       HW_INVALID = -7, HW_TOO_SMALL = -8 };

typedef struct {
    int16_t roll_control, pitch_control, yaw_control;
    uint8_t ins_valid, reserved_b1, control_valid, reserved_b3_7; /* status, byte 11 */
    int16_t carrier_roll, carrier_pitch;
    uint16_t carrier_yaw;
    int16_t carrier_accel_north, carrier_accel_east, carrier_accel_up;
    int16_t carrier_vel_north, carrier_vel_east, carrier_vel_up;
    uint8_t sub_request;
    uint8_t reserved_31_36[6];
} hw_host_main;

typedef struct {
    uint8_t header;
    int32_t carrier_lon, carrier_lat, carrier_alt;
    uint8_t satellites;
    uint32_t gnss_time_ms;
    int16_t gnss_week;
    int32_t relative_height;
    uint8_t reserved_61_68[8];
} hw_host_sub;

typedef struct {
    uint8_t mode;
    /* pod_status, bytes 6-7 */
    uint8_t tracking_success, reserved_b1_6, range_valid, ranging_on, night_vision_on, lighting_on, reserved_b11, upward_power_on,
        reserved_b13_15;
    int16_t miss_horizontal, miss_vertical, rel_angle_x, rel_angle_y, rel_angle_z, abs_roll, abs_pitch;
    uint16_t abs_yaw;
    int16_t ang_vel_x, ang_vel_y, ang_vel_z;
    uint8_t reserved_30_36[7];
} hw_gcu_main;

typedef struct {
    uint8_t header, hw_version, fw_version, pod_code;
    /* error_code, bytes 41-42 */
    uint8_t ec_reserved_b0_6, pod_hw_error, ec_reserved_b8_12, mavlink_freq_anomaly, gnss_unpositioned, gcu_hw_error;
    int32_t target_distance, target_lon, target_lat, target_alt;
    uint16_t zoom_cam1, zoom_cam2;
    /* thermal_status, byte 63 */
    uint8_t low_temp_alert, high_temp_alert, ts_reserved_b2, spot_temp_on, isotherm_on, temp_alert_on, area_temp_on, temp_measure_available;
    /* camera_status, bytes 64-65 */
    uint8_t pip_mode, cs_reserved_b3, recording, cs_reserved_b5_10, image_reverse_off, osd_target_coord, osd_on, digital_zoom_on,
        detection_on;
    int8_t time_zone;
    uint8_t reserved_67_68[2];
} hw_gcu_sub;

/* The parameters of the host commands (one member per command with named parameters). */
typedef union {
    struct { uint8_t coord; } osd_coordinate;
    struct { uint8_t reverse; } image_reverse;
    struct { int8_t zone; } time_zone;
    struct { int32_t lon, lat, alt; } gaze_guide;
    struct { uint8_t action; uint16_t x0, y0, x1, y1; } track;
    struct { uint16_t x, y; } click_to_aim;
    struct { uint8_t cameras; } zoom; /* shutter, record, zoom_in, zoom_out, zoom_stop: a camera mask */
    struct { uint8_t cameras; int16_t zoom; } zoom_to;
    struct { uint8_t palette; } palette;
    struct { uint8_t mode; } night_vision;
    struct { uint8_t action; uint16_t x0, y0, x1, y1; } area_temp;
    struct { uint8_t action; int16_t high, low; } temp_alert;
    struct { uint8_t mode; int16_t high, low; } isotherm;
    struct { uint8_t action; uint16_t x, y; } spot_temp;
    struct { uint8_t value; } one; /* osd, pip, detection, digital_zoom, lighting, ranging */
    struct { uint8_t len; uint8_t data[185]; } raw; /* an undefined order */
} hw_params;

typedef struct {
    bool host;       /* header A8 E5 (else 8A 5E) */
    uint8_t version;
    bool has_sub;
    union {
        struct { hw_host_main main; hw_host_sub sub; } host;
        struct { hw_gcu_main main; hw_gcu_sub sub; } gcu;
    } f;
    uint8_t order;
    hw_params params;  /* host */
    bool has_state;    /* gcu */
    uint8_t state;
} hw_packet;

/* CRC-16/XMODEM: the byte table, or slice-by-8 when built with -DHW_CRC_SLICE8 (call
 * hw_crc_init() once first, which builds its tables). */
void hw_crc_init(void);
uint16_t hw_crc16(const uint8_t *p, size_t n);
int hw_decode(const uint8_t *p, size_t n, hw_packet *out);
int hw_encode(const hw_packet *pkt, uint8_t *buf, size_t size); /* bytes written, or a negative HW_* */

#endif
