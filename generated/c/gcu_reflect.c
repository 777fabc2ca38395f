/*
 * Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * The reflection tables of gcu_reflect.h, and the accessors of a decoded packet's parts.
 * The lookups over these tables are hand-written: gcu_reflect_find.c (from runtime/c/).
 */
#include "gcu_reflect.h"

/* ==== Protocol V0.2 ==== */

static const gcu_bit_info host_main_status_bits[] = {
    {"ins_valid", offsetof(gcu_host_main_status, ins_valid), GCU_TYPE_U8, 0, 1, 1u, false},
    {"reserved_b1", offsetof(gcu_host_main_status, reserved_b1), GCU_TYPE_U8, 1, 1, 1u, true},
    {"control_valid", offsetof(gcu_host_main_status, control_valid), GCU_TYPE_U8, 2, 1, 1u, false},
    {"reserved_b3_7", offsetof(gcu_host_main_status, reserved_b3_7), GCU_TYPE_U8, 3, 5, 31u, true}
};

static const gcu_field_info host_main_fields[] = {
    {"roll_control", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, roll_control), 2, -32768, 32767, NULL, 0},
    {"pitch_control", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, pitch_control), 2, -32768, 32767, NULL, 0},
    {"yaw_control", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, yaw_control), 2, -32768, 32767, NULL, 0},
    {"status", GCU_KIND_BITS, GCU_TYPE_U8, offsetof(gcu_host_main, status), 1, 0, 255, host_main_status_bits, 4},
    {"carrier_roll", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_roll), 2, -32768, 32767, NULL, 0},
    {"carrier_pitch", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_pitch), 2, -32768, 32767, NULL, 0},
    {"carrier_yaw", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_host_main, carrier_yaw), 2, 0, 65535, NULL, 0},
    {"carrier_accel_north", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_accel_north), 2, -32768, 32767, NULL, 0},
    {"carrier_accel_east", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_accel_east), 2, -32768, 32767, NULL, 0},
    {"carrier_accel_up", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_accel_up), 2, -32768, 32767, NULL, 0},
    {"carrier_vel_north", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_vel_north), 2, -32768, 32767, NULL, 0},
    {"carrier_vel_east", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_vel_east), 2, -32768, 32767, NULL, 0},
    {"carrier_vel_up", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_main, carrier_vel_up), 2, -32768, 32767, NULL, 0},
    {"sub_request", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_host_main, sub_request), 1, 0, 255, NULL, 0},
    {"reserved_31_36", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_host_main, reserved_31_36), 6, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_host_main_info = {
    "host_main", sizeof(gcu_host_main), host_main_fields, sizeof host_main_fields / sizeof host_main_fields[0]
};

static const gcu_field_info host_sub_fields[] = {
    {"header", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_host_sub, header), 1, 0, 255, NULL, 0},
    {"carrier_lon", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_host_sub, carrier_lon), 4, -2147483648LL, 2147483647, NULL, 0},
    {"carrier_lat", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_host_sub, carrier_lat), 4, -2147483648LL, 2147483647, NULL, 0},
    {"carrier_alt", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_host_sub, carrier_alt), 4, -2147483648LL, 2147483647, NULL, 0},
    {"satellites", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_host_sub, satellites), 1, 0, 255, NULL, 0},
    {"gnss_time_ms", GCU_KIND_INT, GCU_TYPE_U32, offsetof(gcu_host_sub, gnss_time_ms), 4, 0, 4294967295LL, NULL, 0},
    {"gnss_week", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_host_sub, gnss_week), 2, -32768, 32767, NULL, 0},
    {"relative_height", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_host_sub, relative_height), 4, -2147483648LL, 2147483647, NULL, 0},
    {"reserved_61_68", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_host_sub, reserved_61_68), 8, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_host_sub_info = {
    "host_sub", sizeof(gcu_host_sub), host_sub_fields, sizeof host_sub_fields / sizeof host_sub_fields[0]
};

static const gcu_bit_info gcu_main_pod_status_bits[] = {
    {"tracking_success", offsetof(gcu_gcu_main_pod_status, tracking_success), GCU_TYPE_U8, 0, 1, 1u, false},
    {"reserved_b1_6", offsetof(gcu_gcu_main_pod_status, reserved_b1_6), GCU_TYPE_U8, 1, 6, 63u, true},
    {"range_valid", offsetof(gcu_gcu_main_pod_status, range_valid), GCU_TYPE_U8, 7, 1, 1u, false},
    {"ranging_on", offsetof(gcu_gcu_main_pod_status, ranging_on), GCU_TYPE_U8, 8, 1, 1u, false},
    {"night_vision_on", offsetof(gcu_gcu_main_pod_status, night_vision_on), GCU_TYPE_U8, 9, 1, 1u, false},
    {"lighting_on", offsetof(gcu_gcu_main_pod_status, lighting_on), GCU_TYPE_U8, 10, 1, 1u, false},
    {"reserved_b11", offsetof(gcu_gcu_main_pod_status, reserved_b11), GCU_TYPE_U8, 11, 1, 1u, true},
    {"upward_power_on", offsetof(gcu_gcu_main_pod_status, upward_power_on), GCU_TYPE_U8, 12, 1, 1u, false},
    {"reserved_b13_15", offsetof(gcu_gcu_main_pod_status, reserved_b13_15), GCU_TYPE_U8, 13, 3, 7u, true}
};

static const gcu_field_info gcu_main_fields[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_gcu_main, mode), 1, 0, 255, NULL, 0},
    {"pod_status", GCU_KIND_BITS, GCU_TYPE_U16, offsetof(gcu_gcu_main, pod_status), 2, 0, 65535, gcu_main_pod_status_bits, 9},
    {"miss_horizontal", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, miss_horizontal), 2, -32768, 32767, NULL, 0},
    {"miss_vertical", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, miss_vertical), 2, -32768, 32767, NULL, 0},
    {"rel_angle_x", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, rel_angle_x), 2, -32768, 32767, NULL, 0},
    {"rel_angle_y", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, rel_angle_y), 2, -32768, 32767, NULL, 0},
    {"rel_angle_z", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, rel_angle_z), 2, -32768, 32767, NULL, 0},
    {"abs_roll", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, abs_roll), 2, -32768, 32767, NULL, 0},
    {"abs_pitch", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, abs_pitch), 2, -32768, 32767, NULL, 0},
    {"abs_yaw", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_gcu_main, abs_yaw), 2, 0, 65535, NULL, 0},
    {"ang_vel_x", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, ang_vel_x), 2, -32768, 32767, NULL, 0},
    {"ang_vel_y", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, ang_vel_y), 2, -32768, 32767, NULL, 0},
    {"ang_vel_z", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_gcu_main, ang_vel_z), 2, -32768, 32767, NULL, 0},
    {"reserved_30_36", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_gcu_main, reserved_30_36), 7, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_gcu_main_info = {
    "gcu_main", sizeof(gcu_gcu_main), gcu_main_fields, sizeof gcu_main_fields / sizeof gcu_main_fields[0]
};

static const gcu_bit_info gcu_sub_error_code_bits[] = {
    {"reserved_b0_6", offsetof(gcu_gcu_sub_error_code, reserved_b0_6), GCU_TYPE_U8, 0, 7, 127u, true},
    {"pod_hw_error", offsetof(gcu_gcu_sub_error_code, pod_hw_error), GCU_TYPE_U8, 7, 1, 1u, false},
    {"reserved_b8_12", offsetof(gcu_gcu_sub_error_code, reserved_b8_12), GCU_TYPE_U8, 8, 5, 31u, true},
    {"mavlink_freq_anomaly", offsetof(gcu_gcu_sub_error_code, mavlink_freq_anomaly), GCU_TYPE_U8, 13, 1, 1u, false},
    {"gnss_unpositioned", offsetof(gcu_gcu_sub_error_code, gnss_unpositioned), GCU_TYPE_U8, 14, 1, 1u, false},
    {"gcu_hw_error", offsetof(gcu_gcu_sub_error_code, gcu_hw_error), GCU_TYPE_U8, 15, 1, 1u, false}
};

static const gcu_bit_info gcu_sub_thermal_status_bits[] = {
    {"low_temp_alert", offsetof(gcu_gcu_sub_thermal_status, low_temp_alert), GCU_TYPE_U8, 0, 1, 1u, false},
    {"high_temp_alert", offsetof(gcu_gcu_sub_thermal_status, high_temp_alert), GCU_TYPE_U8, 1, 1, 1u, false},
    {"reserved_b2", offsetof(gcu_gcu_sub_thermal_status, reserved_b2), GCU_TYPE_U8, 2, 1, 1u, true},
    {"spot_temp_on", offsetof(gcu_gcu_sub_thermal_status, spot_temp_on), GCU_TYPE_U8, 3, 1, 1u, false},
    {"isotherm_on", offsetof(gcu_gcu_sub_thermal_status, isotherm_on), GCU_TYPE_U8, 4, 1, 1u, false},
    {"temp_alert_on", offsetof(gcu_gcu_sub_thermal_status, temp_alert_on), GCU_TYPE_U8, 5, 1, 1u, false},
    {"area_temp_on", offsetof(gcu_gcu_sub_thermal_status, area_temp_on), GCU_TYPE_U8, 6, 1, 1u, false},
    {"temp_measure_available", offsetof(gcu_gcu_sub_thermal_status, temp_measure_available), GCU_TYPE_U8, 7, 1, 1u, false}
};

static const gcu_bit_info gcu_sub_camera_status_bits[] = {
    {"pip_mode", offsetof(gcu_gcu_sub_camera_status, pip_mode), GCU_TYPE_U8, 0, 3, 7u, false},
    {"reserved_b3", offsetof(gcu_gcu_sub_camera_status, reserved_b3), GCU_TYPE_U8, 3, 1, 1u, true},
    {"recording", offsetof(gcu_gcu_sub_camera_status, recording), GCU_TYPE_U8, 4, 1, 1u, false},
    {"reserved_b5_10", offsetof(gcu_gcu_sub_camera_status, reserved_b5_10), GCU_TYPE_U8, 5, 6, 63u, true},
    {"image_reverse_off", offsetof(gcu_gcu_sub_camera_status, image_reverse_off), GCU_TYPE_U8, 11, 1, 1u, false},
    {"osd_target_coord", offsetof(gcu_gcu_sub_camera_status, osd_target_coord), GCU_TYPE_U8, 12, 1, 1u, false},
    {"osd_on", offsetof(gcu_gcu_sub_camera_status, osd_on), GCU_TYPE_U8, 13, 1, 1u, false},
    {"digital_zoom_on", offsetof(gcu_gcu_sub_camera_status, digital_zoom_on), GCU_TYPE_U8, 14, 1, 1u, false},
    {"detection_on", offsetof(gcu_gcu_sub_camera_status, detection_on), GCU_TYPE_U8, 15, 1, 1u, false}
};

static const gcu_field_info gcu_sub_fields[] = {
    {"header", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_gcu_sub, header), 1, 0, 255, NULL, 0},
    {"hw_version", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_gcu_sub, hw_version), 1, 0, 255, NULL, 0},
    {"fw_version", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_gcu_sub, fw_version), 1, 0, 255, NULL, 0},
    {"pod_code", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_gcu_sub, pod_code), 1, 0, 255, NULL, 0},
    {"error_code", GCU_KIND_BITS, GCU_TYPE_U16, offsetof(gcu_gcu_sub, error_code), 2, 0, 65535, gcu_sub_error_code_bits, 6},
    {"target_distance", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_gcu_sub, target_distance), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_lon", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_gcu_sub, target_lon), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_lat", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_gcu_sub, target_lat), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_alt", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_gcu_sub, target_alt), 4, -2147483648LL, 2147483647, NULL, 0},
    {"zoom_cam1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_gcu_sub, zoom_cam1), 2, 0, 65535, NULL, 0},
    {"zoom_cam2", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_gcu_sub, zoom_cam2), 2, 0, 65535, NULL, 0},
    {"thermal_status", GCU_KIND_BITS, GCU_TYPE_U8, offsetof(gcu_gcu_sub, thermal_status), 1, 0, 255, gcu_sub_thermal_status_bits, 8},
    {"camera_status", GCU_KIND_BITS, GCU_TYPE_U16, offsetof(gcu_gcu_sub, camera_status), 2, 0, 65535, gcu_sub_camera_status_bits, 9},
    {"time_zone", GCU_KIND_INT, GCU_TYPE_S8, offsetof(gcu_gcu_sub, time_zone), 1, -128, 127, NULL, 0},
    {"reserved_67_68", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_gcu_sub, reserved_67_68), 2, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_gcu_sub_info = {
    "gcu_sub", sizeof(gcu_gcu_sub), gcu_sub_fields, sizeof gcu_sub_fields / sizeof gcu_sub_fields[0]
};

static const gcu_field_info osd_coordinate_params[] = {
    {"coord", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.osd_coordinate.coord), 1, 0, 255, NULL, 0}
};

static const gcu_field_info image_reverse_params[] = {
    {"reverse", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.image_reverse.reverse), 1, 0, 255, NULL, 0}
};

static const gcu_field_info time_zone_params[] = {
    {"zone", GCU_KIND_INT, GCU_TYPE_S8, offsetof(gcu_command, params.time_zone.zone), 1, -128, 127, NULL, 0}
};

static const gcu_field_info gaze_guide_params[] = {
    {"lon", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_command, params.gaze_guide.lon), 4, -2147483648LL, 2147483647, NULL, 0},
    {"lat", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_command, params.gaze_guide.lat), 4, -2147483648LL, 2147483647, NULL, 0},
    {"alt", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_command, params.gaze_guide.alt), 4, -2147483648LL, 2147483647, NULL, 0}
};

static const gcu_field_info track_params[] = {
    {"action", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.track.action), 1, 0, 255, NULL, 0},
    {"x0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.track.x0), 2, 0, 65535, NULL, 0},
    {"y0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.track.y0), 2, 0, 65535, NULL, 0},
    {"x1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.track.x1), 2, 0, 65535, NULL, 0},
    {"y1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.track.y1), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info click_to_aim_params[] = {
    {"x", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.click_to_aim.x), 2, 0, 65535, NULL, 0},
    {"y", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.click_to_aim.y), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info shutter_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.shutter.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info record_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.record.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info zoom_in_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.zoom_in.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info zoom_out_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.zoom_out.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info zoom_stop_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.zoom_stop.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info zoom_to_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.zoom_to.cameras), 1, 0, 255, NULL, 0},
    {"zoom", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_command, params.zoom_to.zoom), 2, -32768, 32767, NULL, 0}
};

static const gcu_field_info palette_params[] = {
    {"palette", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.palette.palette), 1, 0, 255, NULL, 0}
};

static const gcu_field_info night_vision_params[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.night_vision.mode), 1, 0, 255, NULL, 0}
};

static const gcu_field_info area_temp_params[] = {
    {"action", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.area_temp.action), 1, 0, 255, NULL, 0},
    {"x0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.area_temp.x0), 2, 0, 65535, NULL, 0},
    {"y0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.area_temp.y0), 2, 0, 65535, NULL, 0},
    {"x1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.area_temp.x1), 2, 0, 65535, NULL, 0},
    {"y1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.area_temp.y1), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info temp_alert_params[] = {
    {"action", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.temp_alert.action), 1, 0, 255, NULL, 0},
    {"high", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_command, params.temp_alert.high), 2, -32768, 32767, NULL, 0},
    {"low", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_command, params.temp_alert.low), 2, -32768, 32767, NULL, 0}
};

static const gcu_field_info isotherm_params[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.isotherm.mode), 1, 0, 255, NULL, 0},
    {"high", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_command, params.isotherm.high), 2, -32768, 32767, NULL, 0},
    {"low", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_command, params.isotherm.low), 2, -32768, 32767, NULL, 0}
};

static const gcu_field_info spot_temp_params[] = {
    {"action", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.spot_temp.action), 1, 0, 255, NULL, 0},
    {"x", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.spot_temp.x), 2, 0, 65535, NULL, 0},
    {"y", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_command, params.spot_temp.y), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info osd_params[] = {
    {"display", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.osd.display), 1, 0, 255, NULL, 0}
};

static const gcu_field_info pip_params[] = {
    {"mode", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.pip.mode), 1, 0, 255, NULL, 0}
};

static const gcu_field_info detection_params[] = {
    {"enable", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.detection.enable), 1, 0, 255, NULL, 0}
};

static const gcu_field_info digital_zoom_params[] = {
    {"enable", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.digital_zoom.enable), 1, 0, 255, NULL, 0}
};

static const gcu_field_info lighting_params[] = {
    {"intensity", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_command, params.lighting.intensity), 1, 0, 255, NULL, 0}
};

static const gcu_field_info ranging_params[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_command, params.ranging.mode), 1, 0, 255, NULL, 0}
};

const gcu_command_info gcu_commands_info[] = {
    {"null", 0x00, false, 0x8C108F48u, NULL, 0},
    {"calibration", 0x01, true, 0xE4BD5F7Eu, NULL, 0},
    {"neutral", 0x03, true, 0x042F51C3u, NULL, 0},
    {"osd_coordinate", 0x06, true, 0x9D84AFD0u, osd_coordinate_params, 1},
    {"image_reverse", 0x07, true, 0x0A2000C9u, image_reverse_params, 1},
    {"time_zone", 0x08, true, 0xBDED6B0Au, time_zone_params, 1},
    {"angle_control", 0x10, true, 0x5AB70B82u, NULL, 0},
    {"head_lock", 0x11, true, 0x6E008E48u, NULL, 0},
    {"head_follow", 0x12, true, 0x497CCA24u, NULL, 0},
    {"orthoview", 0x13, true, 0x627CE0CEu, NULL, 0},
    {"euler_control", 0x14, true, 0xCA9FA60Cu, NULL, 0},
    {"gaze_guide", 0x15, true, 0x0609D876u, gaze_guide_params, 3},
    {"gaze_lock", 0x16, true, 0x09F617E4u, NULL, 0},
    {"track", 0x17, true, 0xE533B78Cu, track_params, 5},
    {"click_to_aim", 0x1A, true, 0x7A0A3E2Cu, click_to_aim_params, 2},
    {"fpv", 0x1C, true, 0x5CD077B4u, NULL, 0},
    {"shutter", 0x20, true, 0xD5BB766Au, shutter_params, 1},
    {"record", 0x21, true, 0xE4EB9319u, record_params, 1},
    {"zoom_in", 0x22, true, 0xA3E4A43Fu, zoom_in_params, 1},
    {"zoom_out", 0x23, true, 0x62E6AEFFu, zoom_out_params, 1},
    {"zoom_stop", 0x24, true, 0xF16002E6u, zoom_stop_params, 1},
    {"zoom_to", 0x25, true, 0xA8C13C61u, zoom_to_params, 2},
    {"focus", 0x26, true, 0x8A777CCCu, NULL, 0},
    {"palette", 0x2A, true, 0x765A2D33u, palette_params, 1},
    {"night_vision", 0x2B, true, 0xD699584Du, night_vision_params, 1},
    {"area_temp", 0x30, true, 0xB9515C22u, area_temp_params, 5},
    {"temp_alert", 0x31, true, 0x4A47C3E1u, temp_alert_params, 3},
    {"isotherm", 0x32, true, 0x6036B880u, isotherm_params, 3},
    {"spot_temp", 0x33, true, 0x81298818u, spot_temp_params, 3},
    {"osd", 0x73, true, 0xB9FA7FB5u, osd_params, 1},
    {"pip", 0x74, true, 0xEE9220F6u, pip_params, 1},
    {"detection", 0x75, true, 0x17C901CBu, detection_params, 1},
    {"digital_zoom", 0x76, true, 0xD1BE3FBAu, digital_zoom_params, 1},
    {"lighting", 0x80, true, 0x08945BC9u, lighting_params, 1},
    {"ranging", 0x81, true, 0xFC9201C7u, ranging_params, 1}
};

const size_t gcu_commands_count = sizeof gcu_commands_info / sizeof gcu_commands_info[0];

const gcu_direction_info gcu_directions_info[] = {
    {"host", GCU_DIRECTION_HOST, GCU_PAYLOAD_PARAMETERS, &gcu_host_main_info, &gcu_host_sub_info},
    {"gcu", GCU_DIRECTION_GCU, GCU_PAYLOAD_EXECUTION_STATE, &gcu_gcu_main_info, &gcu_gcu_sub_info}
};

const size_t gcu_directions_count = sizeof gcu_directions_info / sizeof gcu_directions_info[0];

/* ==== Protocol V0.1 ==== */
#ifndef GCU_NO_V0_1

const gcu_frame_info gcu_v0_1_host_main_info = {
    "host_main", sizeof(gcu_v0_1_host_main), host_main_fields, sizeof host_main_fields / sizeof host_main_fields[0]
};

const gcu_frame_info gcu_v0_1_host_sub_info = {
    "host_sub", sizeof(gcu_v0_1_host_sub), host_sub_fields, sizeof host_sub_fields / sizeof host_sub_fields[0]
};

static const gcu_bit_info v0_1_gcu_main_camera_status_bits[] = {
    {"tracking_success", offsetof(gcu_v0_1_gcu_main_camera_status, tracking_success), GCU_TYPE_U8, 0, 1, 1u, false},
    {"reserved_b1_6", offsetof(gcu_v0_1_gcu_main_camera_status, reserved_b1_6), GCU_TYPE_U8, 1, 6, 63u, true},
    {"range_valid", offsetof(gcu_v0_1_gcu_main_camera_status, range_valid), GCU_TYPE_U8, 7, 1, 1u, false},
    {"ranging_on", offsetof(gcu_v0_1_gcu_main_camera_status, ranging_on), GCU_TYPE_U8, 8, 1, 1u, false},
    {"night_vision_on", offsetof(gcu_v0_1_gcu_main_camera_status, night_vision_on), GCU_TYPE_U8, 9, 1, 1u, false},
    {"lighting_on", offsetof(gcu_v0_1_gcu_main_camera_status, lighting_on), GCU_TYPE_U8, 10, 1, 1u, false},
    {"reserved_b11", offsetof(gcu_v0_1_gcu_main_camera_status, reserved_b11), GCU_TYPE_U8, 11, 1, 1u, true},
    {"upward_power_on", offsetof(gcu_v0_1_gcu_main_camera_status, upward_power_on), GCU_TYPE_U8, 12, 1, 1u, false},
    {"reserved_b13_15", offsetof(gcu_v0_1_gcu_main_camera_status, reserved_b13_15), GCU_TYPE_U8, 13, 3, 7u, true}
};

static const gcu_field_info v0_1_gcu_main_fields[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_gcu_main, mode), 1, 0, 255, NULL, 0},
    {"camera_status", GCU_KIND_BITS, GCU_TYPE_U16, offsetof(gcu_v0_1_gcu_main, camera_status), 2, 0, 65535, v0_1_gcu_main_camera_status_bits, 9},
    {"miss_horizontal", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, miss_horizontal), 2, -32768, 32767, NULL, 0},
    {"miss_vertical", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, miss_vertical), 2, -32768, 32767, NULL, 0},
    {"rel_angle_x", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, rel_angle_x), 2, -32768, 32767, NULL, 0},
    {"rel_angle_y", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, rel_angle_y), 2, -32768, 32767, NULL, 0},
    {"rel_angle_z", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, rel_angle_z), 2, -32768, 32767, NULL, 0},
    {"abs_roll", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, abs_roll), 2, -32768, 32767, NULL, 0},
    {"abs_pitch", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, abs_pitch), 2, -32768, 32767, NULL, 0},
    {"abs_yaw", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_gcu_main, abs_yaw), 2, 0, 65535, NULL, 0},
    {"ang_vel_x", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, ang_vel_x), 2, -32768, 32767, NULL, 0},
    {"ang_vel_y", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, ang_vel_y), 2, -32768, 32767, NULL, 0},
    {"ang_vel_z", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_gcu_main, ang_vel_z), 2, -32768, 32767, NULL, 0},
    {"reserved_30_36", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_v0_1_gcu_main, reserved_30_36), 7, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_v0_1_gcu_main_info = {
    "gcu_main", sizeof(gcu_v0_1_gcu_main), v0_1_gcu_main_fields, sizeof v0_1_gcu_main_fields / sizeof v0_1_gcu_main_fields[0]
};

static const gcu_field_info v0_1_gcu_sub_fields[] = {
    {"header", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_gcu_sub, header), 1, 0, 255, NULL, 0},
    {"hw_version", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_gcu_sub, hw_version), 1, 0, 255, NULL, 0},
    {"fw_version", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_gcu_sub, fw_version), 1, 0, 255, NULL, 0},
    {"pod_code", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_gcu_sub, pod_code), 1, 0, 255, NULL, 0},
    {"reserved_41_42", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_v0_1_gcu_sub, reserved_41_42), 2, 0, 0, NULL, 0},
    {"target_distance", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_gcu_sub, target_distance), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_lon", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_gcu_sub, target_lon), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_lat", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_gcu_sub, target_lat), 4, -2147483648LL, 2147483647, NULL, 0},
    {"target_alt", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_gcu_sub, target_alt), 4, -2147483648LL, 2147483647, NULL, 0},
    {"zoom_cam1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_gcu_sub, zoom_cam1), 2, 0, 65535, NULL, 0},
    {"zoom_cam2", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_gcu_sub, zoom_cam2), 2, 0, 65535, NULL, 0},
    {"reserved_63_68", GCU_KIND_BYTES, GCU_TYPE_BYTES, offsetof(gcu_v0_1_gcu_sub, reserved_63_68), 6, 0, 0, NULL, 0}
};

const gcu_frame_info gcu_v0_1_gcu_sub_info = {
    "gcu_sub", sizeof(gcu_v0_1_gcu_sub), v0_1_gcu_sub_fields, sizeof v0_1_gcu_sub_fields / sizeof v0_1_gcu_sub_fields[0]
};

static const gcu_field_info v0_1_gaze_guide_params[] = {
    {"lon", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_command, params.gaze_guide.lon), 4, -2147483648LL, 2147483647, NULL, 0},
    {"lat", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_command, params.gaze_guide.lat), 4, -2147483648LL, 2147483647, NULL, 0},
    {"alt", GCU_KIND_INT, GCU_TYPE_S32, offsetof(gcu_v0_1_command, params.gaze_guide.alt), 4, -2147483648LL, 2147483647, NULL, 0}
};

static const gcu_field_info v0_1_track_params[] = {
    {"action", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.track.action), 1, 0, 255, NULL, 0},
    {"x0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.track.x0), 2, 0, 65535, NULL, 0},
    {"y0", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.track.y0), 2, 0, 65535, NULL, 0},
    {"x1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.track.x1), 2, 0, 65535, NULL, 0},
    {"y1", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.track.y1), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info v0_1_click_to_aim_params[] = {
    {"x", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.click_to_aim.x), 2, 0, 65535, NULL, 0},
    {"y", GCU_KIND_INT, GCU_TYPE_U16, offsetof(gcu_v0_1_command, params.click_to_aim.y), 2, 0, 65535, NULL, 0}
};

static const gcu_field_info v0_1_shutter_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.shutter.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_record_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.record.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_zoom_in_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.zoom_in.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_zoom_out_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.zoom_out.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_zoom_stop_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.zoom_stop.cameras), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_zoom_to_params[] = {
    {"cameras", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.zoom_to.cameras), 1, 0, 255, NULL, 0},
    {"zoom", GCU_KIND_INT, GCU_TYPE_S16, offsetof(gcu_v0_1_command, params.zoom_to.zoom), 2, -32768, 32767, NULL, 0}
};

static const gcu_field_info v0_1_palette_params[] = {
    {"palette", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.palette.palette), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_night_vision_params[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.night_vision.mode), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_osd_params[] = {
    {"display", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.osd.display), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_pip_params[] = {
    {"mode", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.pip.mode), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_lighting_params[] = {
    {"intensity", GCU_KIND_INT, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.lighting.intensity), 1, 0, 255, NULL, 0}
};

static const gcu_field_info v0_1_ranging_params[] = {
    {"mode", GCU_KIND_ENUM, GCU_TYPE_U8, offsetof(gcu_v0_1_command, params.ranging.mode), 1, 0, 255, NULL, 0}
};

const gcu_command_info gcu_v0_1_commands_info[] = {
    {"null", 0x00, false, 0x8C108F48u, NULL, 0},
    {"calibration", 0x01, true, 0xE4BD5F7Eu, NULL, 0},
    {"neutral", 0x03, true, 0x042F51C3u, NULL, 0},
    {"fpv", 0x10, true, 0xF87279F6u, NULL, 0},
    {"head_lock", 0x11, true, 0x6E008E48u, NULL, 0},
    {"head_follow", 0x12, true, 0x497CCA24u, NULL, 0},
    {"orthoview", 0x13, true, 0x627CE0CEu, NULL, 0},
    {"euler_control", 0x14, true, 0xCA9FA60Cu, NULL, 0},
    {"gaze_guide", 0x15, true, 0x0609D876u, v0_1_gaze_guide_params, 3},
    {"gaze_lock", 0x16, true, 0x09F617E4u, NULL, 0},
    {"track", 0x17, true, 0xE533B78Cu, v0_1_track_params, 5},
    {"click_to_aim", 0x1A, true, 0x7A0A3E2Cu, v0_1_click_to_aim_params, 2},
    {"shutter", 0x20, true, 0xD5BB766Au, v0_1_shutter_params, 1},
    {"record", 0x21, true, 0xE4EB9319u, v0_1_record_params, 1},
    {"zoom_in", 0x22, true, 0xA3E4A43Fu, v0_1_zoom_in_params, 1},
    {"zoom_out", 0x23, true, 0x62E6AEFFu, v0_1_zoom_out_params, 1},
    {"zoom_stop", 0x24, true, 0xF16002E6u, v0_1_zoom_stop_params, 1},
    {"zoom_to", 0x25, true, 0xA8C13C61u, v0_1_zoom_to_params, 2},
    {"focus", 0x26, true, 0x8A777CCCu, NULL, 0},
    {"palette", 0x2A, true, 0xCAF7D145u, v0_1_palette_params, 1},
    {"night_vision", 0x2B, true, 0xD699584Du, v0_1_night_vision_params, 1},
    {"osd", 0x73, true, 0xB9FA7FB5u, v0_1_osd_params, 1},
    {"pip", 0x74, true, 0x8B82A0D0u, v0_1_pip_params, 1},
    {"lighting", 0x80, true, 0x08945BC9u, v0_1_lighting_params, 1},
    {"ranging", 0x81, true, 0xFC9201C7u, v0_1_ranging_params, 1}
};

const size_t gcu_v0_1_commands_count = sizeof gcu_v0_1_commands_info / sizeof gcu_v0_1_commands_info[0];

const gcu_direction_info gcu_v0_1_directions_info[] = {
    {"host", GCU_DIRECTION_HOST, GCU_PAYLOAD_PARAMETERS, &gcu_v0_1_host_main_info, &gcu_v0_1_host_sub_info},
    {"gcu", GCU_DIRECTION_GCU, GCU_PAYLOAD_EXECUTION_STATE, &gcu_v0_1_gcu_main_info, &gcu_v0_1_gcu_sub_info}
};

const size_t gcu_v0_1_directions_count = sizeof gcu_v0_1_directions_info / sizeof gcu_v0_1_directions_info[0];
#endif

const gcu_protocol_info gcu_protocols_info[] = {
#ifndef GCU_NO_V0_1
    {"v0_1", 1, 0x59FE0CEBu, gcu_v0_1_commands_info, sizeof gcu_v0_1_commands_info / sizeof gcu_v0_1_commands_info[0],
     gcu_v0_1_directions_info, sizeof gcu_v0_1_directions_info / sizeof gcu_v0_1_directions_info[0]},
#endif
    {"v0_2", 2, 0xE8A50FE7u, gcu_commands_info, sizeof gcu_commands_info / sizeof gcu_commands_info[0],
     gcu_directions_info, sizeof gcu_directions_info / sizeof gcu_directions_info[0]},
};

const size_t gcu_protocols_count = sizeof gcu_protocols_info / sizeof gcu_protocols_info[0];

const gcu_protocol_info *gcu_packet_protocol(const gcu_packet *pkt)
{
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
        return gcu_reflect_protocol(pkt->u.host.version);
    case GCU_DIRECTION_GCU:
        return gcu_reflect_protocol(pkt->u.gcu.version);
    default:
        return NULL;
    }
}

uint8_t *gcu_packet_version(gcu_packet *pkt)
{
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
        return &pkt->u.host.version; /* the first member of every host packet struct */
    case GCU_DIRECTION_GCU:
        return &pkt->u.gcu.version; /* the first member of every gcu packet struct */
    default:
        return NULL;
    }
}

void *gcu_packet_main(gcu_packet *pkt)
{
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_host.main;
        }
#endif
        return pkt->u.host.version == GCU_VERSION ? &pkt->u.host.main : NULL;
    case GCU_DIRECTION_GCU:
#ifndef GCU_NO_V0_1
        if (pkt->u.gcu.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_gcu.main;
        }
#endif
        return pkt->u.gcu.version == GCU_VERSION ? &pkt->u.gcu.main : NULL;
    default:
        return NULL;
    }
}

bool *gcu_packet_has_sub(gcu_packet *pkt)
{
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_host.has_sub;
        }
#endif
        return pkt->u.host.version == GCU_VERSION ? &pkt->u.host.has_sub : NULL;
    case GCU_DIRECTION_GCU:
#ifndef GCU_NO_V0_1
        if (pkt->u.gcu.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_gcu.has_sub;
        }
#endif
        return pkt->u.gcu.version == GCU_VERSION ? &pkt->u.gcu.has_sub : NULL;
    default:
        return NULL;
    }
}

void *gcu_packet_sub(gcu_packet *pkt)
{
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_host.sub;
        }
#endif
        return pkt->u.host.version == GCU_VERSION ? &pkt->u.host.sub : NULL;
    case GCU_DIRECTION_GCU:
#ifndef GCU_NO_V0_1
        if (pkt->u.gcu.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_gcu.sub;
        }
#endif
        return pkt->u.gcu.version == GCU_VERSION ? &pkt->u.gcu.sub : NULL;
    default:
        return NULL;
    }
}

void *gcu_packet_command(gcu_packet *pkt)
{
    if (pkt->direction == GCU_DIRECTION_HOST) {
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_host.command;
        }
#endif
        return pkt->u.host.version == GCU_VERSION ? &pkt->u.host.command : NULL;
    }
    return NULL;
}

gcu_feedback *gcu_packet_feedback(gcu_packet *pkt)
{
    if (pkt->direction == GCU_DIRECTION_GCU) {
#ifndef GCU_NO_V0_1
        if (pkt->u.gcu.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_gcu.feedback;
        }
#endif
        return pkt->u.gcu.version == GCU_VERSION ? &pkt->u.gcu.feedback : NULL;
    }
    return NULL;
}

gcu_raw_payload *gcu_packet_raw(gcu_packet *pkt)
{
    gcu_feedback *fb = gcu_packet_feedback(pkt);
    if (fb != NULL) {
        return &fb->raw;
    }
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return &pkt->u.v0_1_host.command.params.raw;
        }
#endif
        return pkt->u.host.version == GCU_VERSION ? &pkt->u.host.command.params.raw : NULL;
    default:
        return NULL;
    }
}
