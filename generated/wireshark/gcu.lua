-- Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
--
-- Wireshark / tshark dissector for the XF "GCU Private Protocol" (camera gimbal pods).
--
-- Load it for one run:      wireshark -X lua_script:gcu.lua capture.pcap
--                           tshark -X lua_script:gcu.lua -r capture.pcap -V
-- or for good: copy it into the personal Lua plugins folder (Help > About Wireshark >
-- Folders > Personal Lua Plugins, e.g. ~/.local/lib/wireshark/plugins/) and restart.
--
-- Where it dissects:
--   UDP ports 2337 and 2338, TCP port 2332 (packets split across TCP segments are
--   reassembled; one segment may carry several packets), and by heuristic any other UDP or
--   TCP port whose payload starts with a GCU header and a valid length. "Decode As..." works too.
--   Packets are found as the stream parsers (StreamParser) find them: a candidate with an
--   impossible length or a bad CRC is rejected and the scan goes on one byte further, so a false
--   header never hides the packets inside its claimed length. A rejected candidate is shown
--   marked xfgcu.rejected, with what is wrong with it.
--   Serial captures: link type DLT_USER0 (147) is taken as a raw UART byte stream; every
--   record is scanned for packets (bytes between packets are shown as garbage). Map another
--   DLT_USER link type with Edit > Preferences > Protocols > DLT_USER, payload protocol
--   "xfgcu".
--
-- Protocol versions (byte 4): 2 = V0.2 (dissected as document V2.0.6), 1 = V0.1 (dissected as document V2.0.2).
-- Display filters: xfgcu.<frame>.<field>[.<bit>], e.g. xfgcu.gcu_sub.pod_code == 41,
-- xfgcu.cmd.<command>.<parameter>, xfgcu.command == "track", xfgcu.crc.status == 0.
-- A field whose definition differs in an older protocol version is named xfgcu.v<N>.<frame>.<field> there.

local gcu = Proto("xfgcu", "XF GCU Private Protocol")

-- Lua 5.2 has bit32, Wireshark's Lua 5.1 builds bundle `bit`, Lua 5.3+ has the ~ operator.
local bxor
if bit32 then
  bxor = bit32.bxor
elseif bit then
  bxor = bit.bxor
else
  bxor = load("return function(a, b) return a ~ b end")()
end

local MIN_LEN, MAX_LEN = 72, 257
local LENGTH_OFF, VERSION_OFF, ORDER_OFF, PAYLOAD_OFF = 2, 4, 69, 70
local SUB_OFF, SUB_SIZE, SUB_HEADER = 37, 32, 0x01
local HEADERS = { [0xA8E5] = "host", [0x8A5E] = "gcu" }
local FIRST_BYTES = { [0xA8] = true, [0x8A] = true }
local DIRECTION_TEXT = { host = "Host → GCU", gcu = "GCU → host" }

-- CRC-16/XMODEM: poly 0x1021, init 0x0000, xor-out 0x0000, over bytes 0 .. S-3, sent high byte first.
local CRC_INIT, CRC_XOROUT = 0x0000, 0x0000
local CRC_TABLE = { [0] =
  0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
  0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
  0x1231, 0x0210, 0x3273, 0x2252, 0x52B5, 0x4294, 0x72F7, 0x62D6,
  0x9339, 0x8318, 0xB37B, 0xA35A, 0xD3BD, 0xC39C, 0xF3FF, 0xE3DE,
  0x2462, 0x3443, 0x0420, 0x1401, 0x64E6, 0x74C7, 0x44A4, 0x5485,
  0xA56A, 0xB54B, 0x8528, 0x9509, 0xE5EE, 0xF5CF, 0xC5AC, 0xD58D,
  0x3653, 0x2672, 0x1611, 0x0630, 0x76D7, 0x66F6, 0x5695, 0x46B4,
  0xB75B, 0xA77A, 0x9719, 0x8738, 0xF7DF, 0xE7FE, 0xD79D, 0xC7BC,
  0x48C4, 0x58E5, 0x6886, 0x78A7, 0x0840, 0x1861, 0x2802, 0x3823,
  0xC9CC, 0xD9ED, 0xE98E, 0xF9AF, 0x8948, 0x9969, 0xA90A, 0xB92B,
  0x5AF5, 0x4AD4, 0x7AB7, 0x6A96, 0x1A71, 0x0A50, 0x3A33, 0x2A12,
  0xDBFD, 0xCBDC, 0xFBBF, 0xEB9E, 0x9B79, 0x8B58, 0xBB3B, 0xAB1A,
  0x6CA6, 0x7C87, 0x4CE4, 0x5CC5, 0x2C22, 0x3C03, 0x0C60, 0x1C41,
  0xEDAE, 0xFD8F, 0xCDEC, 0xDDCD, 0xAD2A, 0xBD0B, 0x8D68, 0x9D49,
  0x7E97, 0x6EB6, 0x5ED5, 0x4EF4, 0x3E13, 0x2E32, 0x1E51, 0x0E70,
  0xFF9F, 0xEFBE, 0xDFDD, 0xCFFC, 0xBF1B, 0xAF3A, 0x9F59, 0x8F78,
  0x9188, 0x81A9, 0xB1CA, 0xA1EB, 0xD10C, 0xC12D, 0xF14E, 0xE16F,
  0x1080, 0x00A1, 0x30C2, 0x20E3, 0x5004, 0x4025, 0x7046, 0x6067,
  0x83B9, 0x9398, 0xA3FB, 0xB3DA, 0xC33D, 0xD31C, 0xE37F, 0xF35E,
  0x02B1, 0x1290, 0x22F3, 0x32D2, 0x4235, 0x5214, 0x6277, 0x7256,
  0xB5EA, 0xA5CB, 0x95A8, 0x8589, 0xF56E, 0xE54F, 0xD52C, 0xC50D,
  0x34E2, 0x24C3, 0x14A0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405,
  0xA7DB, 0xB7FA, 0x8799, 0x97B8, 0xE75F, 0xF77E, 0xC71D, 0xD73C,
  0x26D3, 0x36F2, 0x0691, 0x16B0, 0x6657, 0x7676, 0x4615, 0x5634,
  0xD94C, 0xC96D, 0xF90E, 0xE92F, 0x99C8, 0x89E9, 0xB98A, 0xA9AB,
  0x5844, 0x4865, 0x7806, 0x6827, 0x18C0, 0x08E1, 0x3882, 0x28A3,
  0xCB7D, 0xDB5C, 0xEB3F, 0xFB1E, 0x8BF9, 0x9BD8, 0xABBB, 0xBB9A,
  0x4A75, 0x5A54, 0x6A37, 0x7A16, 0x0AF1, 0x1AD0, 0x2AB3, 0x3A92,
  0xFD2E, 0xED0F, 0xDD6C, 0xCD4D, 0xBDAA, 0xAD8B, 0x9DE8, 0x8DC9,
  0x7C26, 0x6C07, 0x5C64, 0x4C45, 0x3CA2, 0x2C83, 0x1CE0, 0x0CC1,
  0xEF1F, 0xFF3E, 0xCF5D, 0xDF7C, 0xAF9B, 0xBFBA, 0x8FD9, 0x9FF8,
  0x6E17, 0x7E36, 0x4E55, 0x5E74, 0x2E93, 0x3EB2, 0x0ED1, 0x1EF0
}

---------------------------------------------------------------------------
-- value_string tables (from the spec's enums)
---------------------------------------------------------------------------
local VS = {}
VS.header = { [0xA8E5] = "host → GCU", [0x8A5E] = "GCU → host" }
VS.version = { [2] = "V0.2 (document V2.0.6)", [1] = "V0.1 (document V2.0.2)" }
VS.sub_present = { [0] = "absent (bytes 37-68 all zero)", [1] = "present" }
VS.crc_status = { [0] = "Bad", [1] = "Good" }
VS.sub_request = { [0] = "none", [1] = "sub_frame_1" }
VS.pod_mode = { [16] = "angle_control", [17] = "head_lock", [18] = "head_follow", [19] = "orthoview", [20] = "euler_control", [22] = "gaze", [23] = "track", [28] = "fpv" }
VS.pod_code = { [0] = "Z-6A", [2] = "Z-6C", [25] = "Z-8RB", [26] = "Z-8RC", [31] = "Z-9B_V3", [40] = "D-80AI", [41] = "D-90AI", [44] = "D-80Pro", [45] = "D-90Pro(TA)", [49] = "Z-1Pro", [50] = "Z-1Mini", [52] = "Z-2Mini", [53] = "D-125AI(T)", [55] = "D-90DE", [57] = "D-125AI(V)", [58] = "Z-9B_V4(T)", [59] = "Z-9B_V4(V)", [60] = "D-90Pro(VA)", [61] = "D-90Pro(T)", [62] = "D-90Pro(V)" }
VS.osd_coord_source = { [0] = "carrier", [1] = "target" }
VS.image_reverse_mode = { [0] = "auto_on", [1] = "auto_off" }
VS.track_action = { [0] = "exit", [1] = "start" }
VS.night_vision_mode = { [0] = "off", [1] = "on", [2] = "auto" }
VS.on_off = { [0] = "off", [1] = "on" }
VS.isotherm_mode = { [0] = "off", [1] = "interval" }
VS.ranging_mode = { [0] = "off", [2] = "on" }
VS.pod_mode_v1 = { [16] = "fpv", [17] = "head_lock", [18] = "head_follow", [19] = "orthoview", [20] = "euler_control", [22] = "gaze", [23] = "track" }

---------------------------------------------------------------------------
-- ProtoFields
---------------------------------------------------------------------------
local F, FIELD_LIST = {}, {}
local function def(abbrev, field)
  F[abbrev] = field
  FIELD_LIST[#FIELD_LIST + 1] = field
end

def("xfgcu.header", ProtoField.uint16("xfgcu.header", "Header", base.HEX, VS.header, nil, "Bytes 0-1: the direction of the packet"))
def("xfgcu.direction", ProtoField.string("xfgcu.direction", "Direction", base.ASCII, "host or gcu, from the header"))
def("xfgcu.length", ProtoField.uint16("xfgcu.length", "Length", base.DEC, nil, nil, "Bytes 2-3: the whole packet length S, header and CRC included"))
def("xfgcu.version", ProtoField.uint8("xfgcu.version", "Protocol version", base.DEC, VS.version, nil, "Byte 4"))
def("xfgcu.sub_present", ProtoField.uint8("xfgcu.sub_present", "Sub frame", base.DEC, VS.sub_present, nil, "Bytes 37-68 are all zero when there is no sub frame"))
def("xfgcu.order", ProtoField.uint8("xfgcu.order", "Order", base.HEX, nil, nil, "Byte 69: the command"))
def("xfgcu.command", ProtoField.string("xfgcu.command", "Command", base.ASCII, "The name of the order in the spec"))
def("xfgcu.cmd.const", ProtoField.uint8("xfgcu.cmd.const", "Constant byte", base.HEX, nil, nil, "A parameter byte with a fixed value"))
def("xfgcu.payload", ProtoField.bytes("xfgcu.payload", "Undecoded payload", base.SPACE, "Bytes 70 .. S-3 of an order this version does not define, or that do not fit the order"))
def("xfgcu.body", ProtoField.bytes("xfgcu.body", "Undecoded body", base.SPACE, "Bytes 5 .. S-3 of a packet of an unsupported protocol version"))
def("xfgcu.state", ProtoField.uint8("xfgcu.state", "Execution state", base.HEX, nil, nil, "GCU byte 70"))
def("xfgcu.state_name", ProtoField.string("xfgcu.state_name", "Execution state name", base.ASCII, "The meaning of the execution state for this order"))
def("xfgcu.failed_cameras", ProtoField.uint8("xfgcu.failed_cameras", "Failed cameras (NN)", base.HEX, nil, nil, "A camera bitmask (KK in parameters, NN in failed execution states): bit n set tags camera n+1."))
def("xfgcu.camera.camera_1", ProtoField.bool("xfgcu.camera.camera_1", "Camera 1", 8, nil, 0x01, "Camera 1: the visible-light zoom camera by default"))
def("xfgcu.camera.camera_2", ProtoField.bool("xfgcu.camera.camera_2", "Camera 2", 8, nil, 0x02, "Camera 2: the thermal camera by default"))
def("xfgcu.camera.camera_3", ProtoField.bool("xfgcu.camera.camera_3", "Camera 3", 8, nil, 0x04, "camera_3"))
def("xfgcu.camera.camera_4", ProtoField.bool("xfgcu.camera.camera_4", "Camera 4", 8, nil, 0x08, "camera_4"))
def("xfgcu.camera.camera_5", ProtoField.bool("xfgcu.camera.camera_5", "Camera 5", 8, nil, 0x10, "camera_5"))
def("xfgcu.camera.camera_6", ProtoField.bool("xfgcu.camera.camera_6", "Camera 6", 8, nil, 0x20, "camera_6"))
def("xfgcu.camera.camera_7", ProtoField.bool("xfgcu.camera.camera_7", "Camera 7", 8, nil, 0x40, "camera_7"))
def("xfgcu.camera.camera_8", ProtoField.bool("xfgcu.camera.camera_8", "Camera 8", 8, nil, 0x80, "camera_8"))
def("xfgcu.crc", ProtoField.uint16("xfgcu.crc", "CRC", base.HEX, nil, nil, "CRC-16/XMODEM of bytes 0 .. S-3, high byte first"))
def("xfgcu.crc.computed", ProtoField.uint16("xfgcu.crc.computed", "Computed CRC", base.HEX, nil, nil, "The CRC of the bytes as received"))
def("xfgcu.crc.status", ProtoField.uint8("xfgcu.crc.status", "CRC status", base.DEC, VS.crc_status, nil, "Good when the received CRC matches"))
def("xfgcu.rejected", ProtoField.string("xfgcu.rejected", "Rejected candidate", base.ASCII, "Why the stream parsers skip these bytes (bad CRC, bad length, truncated, longer than its order allows) and scan on one byte further"))
def("xfgcu.garbage", ProtoField.bytes("xfgcu.garbage", "Bytes outside any packet", base.SPACE, "Bytes before the next packet header"))
def("xfgcu.host_main.roll_control", ProtoField.int16("xfgcu.host_main.roll_control", "Roll control", base.DEC, nil, nil, "Roll control value; its meaning depends on the pod operating mode (see control_values and each control mode command). Works only in modes that use it."))
def("xfgcu.host_main.pitch_control", ProtoField.int16("xfgcu.host_main.pitch_control", "Pitch control", base.DEC, nil, nil, "Pitch control value; meaning per operating mode."))
def("xfgcu.host_main.yaw_control", ProtoField.int16("xfgcu.host_main.yaw_control", "Yaw control", base.DEC, nil, nil, "Yaw control value; meaning per operating mode."))
def("xfgcu.host_main.status", ProtoField.uint8("xfgcu.host_main.status", "Status", base.HEX, nil, nil, "Status"))
def("xfgcu.host_main.status.ins_valid", ProtoField.bool("xfgcu.host_main.status.ins_valid", "INS valid", 8, {"carrier's INS valid", "carrier's INS invalid"}, 0x0001, "0 - carrier's INS invalid; 1 - carrier's INS valid"))
def("xfgcu.host_main.status.reserved_b1", ProtoField.uint8("xfgcu.host_main.status.reserved_b1", "Reserved (B1)", base.DEC, nil, 0x0002, "Reserved, 0"))
def("xfgcu.host_main.status.control_valid", ProtoField.bool("xfgcu.host_main.status.control_valid", "Control valid", 8, {"control values valid", "control values invalid"}, 0x0004, "0 - control values invalid; 1 - control values valid"))
def("xfgcu.host_main.status.reserved_b3_7", ProtoField.uint8("xfgcu.host_main.status.reserved_b3_7", "Reserved (B3-B7)", base.DEC, nil, 0x00F8, "Reserved, 0"))
def("xfgcu.host_main.carrier_roll", ProtoField.int16("xfgcu.host_main.carrier_roll", "Carrier roll", base.DEC, nil, nil, "Absolute roll angle of carrier, Euler angle, [-18000,18000). Carrier coordinate system per Appendix 3 (the document's Appendix 2 reference)."))
def("xfgcu.host_main.carrier_pitch", ProtoField.int16("xfgcu.host_main.carrier_pitch", "Carrier pitch", base.DEC, nil, nil, "Absolute pitch angle of carrier, Euler angle, [-9000,9000]."))
def("xfgcu.host_main.carrier_yaw", ProtoField.uint16("xfgcu.host_main.carrier_yaw", "Carrier yaw", base.DEC, nil, nil, "Absolute yaw angle of carrier, Euler angle, [0,36000)."))
def("xfgcu.host_main.carrier_accel_north", ProtoField.int16("xfgcu.host_main.carrier_accel_north", "Carrier acceleration north", base.DEC, nil, nil, "Northward acceleration of carrier, northwards positive. The three accelerations are all 0 while the carrier flies straight at constant speed."))
def("xfgcu.host_main.carrier_accel_east", ProtoField.int16("xfgcu.host_main.carrier_accel_east", "Carrier acceleration east", base.DEC, nil, nil, "Eastward acceleration of carrier, eastwards positive."))
def("xfgcu.host_main.carrier_accel_up", ProtoField.int16("xfgcu.host_main.carrier_accel_up", "Carrier acceleration up", base.DEC, nil, nil, "Upward acceleration of carrier, upwards positive."))
def("xfgcu.host_main.carrier_vel_north", ProtoField.int16("xfgcu.host_main.carrier_vel_north", "Carrier velocity north", base.DEC, nil, nil, "Northward velocity of carrier, northwards positive."))
def("xfgcu.host_main.carrier_vel_east", ProtoField.int16("xfgcu.host_main.carrier_vel_east", "Carrier velocity east", base.DEC, nil, nil, "Eastward velocity of carrier, eastwards positive."))
def("xfgcu.host_main.carrier_vel_up", ProtoField.int16("xfgcu.host_main.carrier_vel_up", "Carrier velocity up", base.DEC, nil, nil, "Upward velocity of carrier, upwards positive."))
def("xfgcu.host_main.sub_request", ProtoField.uint8("xfgcu.host_main.sub_request", "Sub request", base.HEX, VS.sub_request, nil, "Request code of sub frame: the header of the requested sub data frame from the GCU."))
def("xfgcu.host_main.reserved_31_36", ProtoField.bytes("xfgcu.host_main.reserved_31_36", "Reserved (bytes 31-36)", base.SPACE, "Reserved, 0x00"))
def("xfgcu.host_sub.header", ProtoField.uint8("xfgcu.host_sub.header", "Header", base.DEC, nil, nil, "Sub-frame header, 0x01"))
def("xfgcu.host_sub.carrier_lon", ProtoField.int32("xfgcu.host_sub.carrier_lon", "Carrier longitude", base.DEC, nil, nil, "Longitude of carrier."))
def("xfgcu.host_sub.carrier_lat", ProtoField.int32("xfgcu.host_sub.carrier_lat", "Carrier latitude", base.DEC, nil, nil, "Latitude of carrier."))
def("xfgcu.host_sub.carrier_alt", ProtoField.int32("xfgcu.host_sub.carrier_alt", "Carrier altitude", base.DEC, nil, nil, "Altitude of carrier, resolution 1 mm."))
def("xfgcu.host_sub.satellites", ProtoField.uint8("xfgcu.host_sub.satellites", "Satellites", base.DEC, nil, nil, "Available satellites."))
def("xfgcu.host_sub.gnss_time_ms", ProtoField.uint32("xfgcu.host_sub.gnss_time_ms", "GNSS time (ms)", base.DEC, nil, nil, "GNSS time of week in milliseconds (the table says 'GNSS microsecond')."))
def("xfgcu.host_sub.gnss_week", ProtoField.int16("xfgcu.host_sub.gnss_week", "GNSS week", base.DEC, nil, nil, "GNSS week."))
def("xfgcu.host_sub.relative_height", ProtoField.int32("xfgcu.host_sub.relative_height", "Relative height", base.DEC, nil, nil, "Relative height, resolution 1 mm. May be 0 if unneeded."))
def("xfgcu.host_sub.reserved_61_68", ProtoField.bytes("xfgcu.host_sub.reserved_61_68", "Reserved (bytes 61-68)", base.SPACE, "Reserved, 0x00"))
def("xfgcu.gcu_main.mode", ProtoField.uint8("xfgcu.gcu_main.mode", "Mode", base.HEX, VS.pod_mode, nil, "Pod operating mode."))
def("xfgcu.gcu_main.pod_status", ProtoField.uint16("xfgcu.gcu_main.pod_status", "Pod status", base.HEX, nil, nil, "Pod status (named camera status before V2.0.5)."))
def("xfgcu.gcu_main.pod_status.tracking_success", ProtoField.bool("xfgcu.gcu_main.pod_status.tracking_success", "Tracking success", 16, {"tracking success", "tracking fail"}, 0x0001, "0 - tracking fail; 1 - tracking success"))
def("xfgcu.gcu_main.pod_status.reserved_b1_6", ProtoField.uint16("xfgcu.gcu_main.pod_status.reserved_b1_6", "Reserved (B1-B6)", base.DEC, nil, 0x007E, "Reserved"))
def("xfgcu.gcu_main.pod_status.range_valid", ProtoField.bool("xfgcu.gcu_main.pod_status.range_valid", "Range valid", 16, {"valid", "range and target coordinate invalid"}, 0x0080, "0 - range and target coordinate invalid; 1 - valid"))
def("xfgcu.gcu_main.pod_status.ranging_on", ProtoField.bool("xfgcu.gcu_main.pod_status.ranging_on", "Ranging on", 16, {"ranging on", "ranging off"}, 0x0100, "0 - ranging off; 1 - ranging on"))
def("xfgcu.gcu_main.pod_status.night_vision_on", ProtoField.bool("xfgcu.gcu_main.pod_status.night_vision_on", "Night vision on", 16, {"night vision on", "night vision off"}, 0x0200, "0 - night vision off; 1 - night vision on"))
def("xfgcu.gcu_main.pod_status.lighting_on", ProtoField.bool("xfgcu.gcu_main.pod_status.lighting_on", "Lighting on", 16, {"lighting on", "lighting off"}, 0x0400, "0 - lighting off; 1 - lighting on"))
def("xfgcu.gcu_main.pod_status.reserved_b11", ProtoField.uint16("xfgcu.gcu_main.pod_status.reserved_b11", "Reserved (B11)", base.DEC, nil, 0x0800, "Reserved (exposure mode before V0.1)"))
def("xfgcu.gcu_main.pod_status.upward_power_on", ProtoField.bool("xfgcu.gcu_main.pod_status.upward_power_on", "Upward power on", 16, {"upward power-on", "downward power-on"}, 0x1000, "0 - downward power-on; 1 - upward power-on"))
def("xfgcu.gcu_main.pod_status.reserved_b13_15", ProtoField.uint16("xfgcu.gcu_main.pod_status.reserved_b13_15", "Reserved (B13-B15)", base.DEC, nil, 0xE000, "Reserved"))
def("xfgcu.gcu_main.miss_horizontal", ProtoField.int16("xfgcu.gcu_main.miss_horizontal", "Miss horizontal", base.DEC, nil, nil, "Horizontal target-missing; origin at the screen centre, rightward positive."))
def("xfgcu.gcu_main.miss_vertical", ProtoField.int16("xfgcu.gcu_main.miss_vertical", "Miss vertical", base.DEC, nil, nil, "Vertical target-missing; origin at the screen centre, downward positive."))
def("xfgcu.gcu_main.rel_angle_x", ProtoField.int16("xfgcu.gcu_main.rel_angle_x", "Relative angle X", base.DEC, nil, nil, "X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4."))
def("xfgcu.gcu_main.rel_angle_y", ProtoField.int16("xfgcu.gcu_main.rel_angle_y", "Relative angle Y", base.DEC, nil, nil, "Y-axis angle of the camera relative to the carrier."))
def("xfgcu.gcu_main.rel_angle_z", ProtoField.int16("xfgcu.gcu_main.rel_angle_z", "Relative angle Z", base.DEC, nil, nil, "Z-axis angle of the camera relative to the carrier."))
def("xfgcu.gcu_main.abs_roll", ProtoField.int16("xfgcu.gcu_main.abs_roll", "Absolute roll", base.DEC, nil, nil, "Absolute roll angle of camera; depends on the carrier's INS data."))
def("xfgcu.gcu_main.abs_pitch", ProtoField.int16("xfgcu.gcu_main.abs_pitch", "Absolute pitch", base.DEC, nil, nil, "Absolute pitch angle of camera, [-18000,18000)."))
def("xfgcu.gcu_main.abs_yaw", ProtoField.uint16("xfgcu.gcu_main.abs_yaw", "Absolute yaw", base.DEC, nil, nil, "Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed."))
def("xfgcu.gcu_main.ang_vel_x", ProtoField.int16("xfgcu.gcu_main.ang_vel_x", "Angular velocity X", base.DEC, nil, nil, "X-axis absolute angular velocity of camera."))
def("xfgcu.gcu_main.ang_vel_y", ProtoField.int16("xfgcu.gcu_main.ang_vel_y", "Angular velocity Y", base.DEC, nil, nil, "Y-axis absolute angular velocity of camera."))
def("xfgcu.gcu_main.ang_vel_z", ProtoField.int16("xfgcu.gcu_main.ang_vel_z", "Angular velocity Z", base.DEC, nil, nil, "Z-axis absolute angular velocity of camera."))
def("xfgcu.gcu_main.reserved_30_36", ProtoField.bytes("xfgcu.gcu_main.reserved_30_36", "Reserved (bytes 30-36)", base.SPACE, "Reserved"))
def("xfgcu.gcu_sub.header", ProtoField.uint8("xfgcu.gcu_sub.header", "Header", base.DEC, nil, nil, "Sub-frame header, 0x01"))
def("xfgcu.gcu_sub.hw_version", ProtoField.uint8("xfgcu.gcu_sub.hw_version", "Hardware version", base.DEC, nil, nil, "Hardware version (0x1F reads 3.1)."))
def("xfgcu.gcu_sub.fw_version", ProtoField.uint8("xfgcu.gcu_sub.fw_version", "Firmware version", base.DEC, nil, nil, "Firmware version (0x32 reads 5.0)."))
def("xfgcu.gcu_sub.pod_code", ProtoField.uint8("xfgcu.gcu_sub.pod_code", "Pod code", base.DEC, VS.pod_code, nil, "Pod code, Appendix 7."))
def("xfgcu.gcu_sub.error_code", ProtoField.uint16("xfgcu.gcu_sub.error_code", "Error code", base.HEX, nil, nil, "Error code (since V2.0.5)."))
def("xfgcu.gcu_sub.error_code.reserved_b0_6", ProtoField.uint16("xfgcu.gcu_sub.error_code.reserved_b0_6", "Reserved (B0-B6)", base.DEC, nil, 0x007F, "Reserved"))
def("xfgcu.gcu_sub.error_code.pod_hw_error", ProtoField.bool("xfgcu.gcu_sub.error_code.pod_hw_error", "Pod hardware error", 16, nil, 0x0080, "Pod hardware error"))
def("xfgcu.gcu_sub.error_code.reserved_b8_12", ProtoField.uint16("xfgcu.gcu_sub.error_code.reserved_b8_12", "Reserved (B8-B12)", base.DEC, nil, 0x1F00, "Reserved"))
def("xfgcu.gcu_sub.error_code.mavlink_freq_anomaly", ProtoField.bool("xfgcu.gcu_sub.error_code.mavlink_freq_anomaly", "MAVLink frequency anomaly", 16, nil, 0x2000, "MAVLink communication frequency anomaly"))
def("xfgcu.gcu_sub.error_code.gnss_unpositioned", ProtoField.bool("xfgcu.gcu_sub.error_code.gnss_unpositioned", "GNSS unpositioned", 16, nil, 0x4000, "GNSS unpositioned"))
def("xfgcu.gcu_sub.error_code.gcu_hw_error", ProtoField.bool("xfgcu.gcu_sub.error_code.gcu_hw_error", "GCU hardware error", 16, nil, 0x8000, "GCU hardware error"))
def("xfgcu.gcu_sub.target_distance", ProtoField.int32("xfgcu.gcu_sub.target_distance", "Target distance", base.DEC, nil, nil, "Distance from target, from the range finder. -1 m or 0 m means an invalid measurement."))
def("xfgcu.gcu_sub.target_lon", ProtoField.int32("xfgcu.gcu_sub.target_lon", "Target longitude", base.DEC, nil, nil, "Longitude of target; depends on the carrier's INS data."))
def("xfgcu.gcu_sub.target_lat", ProtoField.int32("xfgcu.gcu_sub.target_lat", "Target latitude", base.DEC, nil, nil, "Latitude of target; depends on the carrier's INS data."))
def("xfgcu.gcu_sub.target_alt", ProtoField.int32("xfgcu.gcu_sub.target_alt", "Target altitude", base.DEC, nil, nil, "Altitude of target, resolution 1 mm; depends on the carrier's INS data."))
def("xfgcu.gcu_sub.zoom_cam1", ProtoField.uint16("xfgcu.gcu_sub.zoom_cam1", "Zoom camera 1", base.DEC, nil, nil, "Current zoom rate of camera 1 (the visible-light zoom camera by default)."))
def("xfgcu.gcu_sub.zoom_cam2", ProtoField.uint16("xfgcu.gcu_sub.zoom_cam2", "Zoom camera 2", base.DEC, nil, nil, "Current zoom rate of camera 2 (the thermal camera by default)."))
def("xfgcu.gcu_sub.thermal_status", ProtoField.uint8("xfgcu.gcu_sub.thermal_status", "Thermal status", base.HEX, nil, nil, "Thermal camera status (since V2.0.5)."))
def("xfgcu.gcu_sub.thermal_status.low_temp_alert", ProtoField.bool("xfgcu.gcu_sub.thermal_status.low_temp_alert", "Low temperature alert", 8, nil, 0x0001, "Low temperature alert"))
def("xfgcu.gcu_sub.thermal_status.high_temp_alert", ProtoField.bool("xfgcu.gcu_sub.thermal_status.high_temp_alert", "High temperature alert", 8, nil, 0x0002, "High temperature alert"))
def("xfgcu.gcu_sub.thermal_status.reserved_b2", ProtoField.uint8("xfgcu.gcu_sub.thermal_status.reserved_b2", "Reserved (B2)", base.DEC, nil, 0x0004, "Reserved"))
def("xfgcu.gcu_sub.thermal_status.spot_temp_on", ProtoField.bool("xfgcu.gcu_sub.thermal_status.spot_temp_on", "Spot temperature on", 8, {"on", "spot temperature measurement off"}, 0x0008, "0 - spot temperature measurement off; 1 - on"))
def("xfgcu.gcu_sub.thermal_status.isotherm_on", ProtoField.bool("xfgcu.gcu_sub.thermal_status.isotherm_on", "Isotherm on", 8, {"on", "isotherm off"}, 0x0010, "0 - isotherm off; 1 - on"))
def("xfgcu.gcu_sub.thermal_status.temp_alert_on", ProtoField.bool("xfgcu.gcu_sub.thermal_status.temp_alert_on", "Temperature alert on", 8, {"on", "temperature alert off"}, 0x0020, "0 - temperature alert off; 1 - on"))
def("xfgcu.gcu_sub.thermal_status.area_temp_on", ProtoField.bool("xfgcu.gcu_sub.thermal_status.area_temp_on", "Area temperature on", 8, {"on", "area temperature measurement off"}, 0x0040, "0 - area temperature measurement off; 1 - on"))
def("xfgcu.gcu_sub.thermal_status.temp_measure_available", ProtoField.bool("xfgcu.gcu_sub.thermal_status.temp_measure_available", "Temperature measure available", 8, {"available", "temperature measurement unavailable"}, 0x0080, "0 - temperature measurement unavailable; 1 - available"))
def("xfgcu.gcu_sub.camera_status", ProtoField.uint16("xfgcu.gcu_sub.camera_status", "Camera status", base.HEX, nil, nil, "Camera status (since V2.0.5)."))
def("xfgcu.gcu_sub.camera_status.pip_mode", ProtoField.uint16("xfgcu.gcu_sub.camera_status.pip_mode", "Pic-in-pic mode", base.DEC, nil, 0x0007, "Pic-in-pic mode (unsigned)"))
def("xfgcu.gcu_sub.camera_status.reserved_b3", ProtoField.uint16("xfgcu.gcu_sub.camera_status.reserved_b3", "Reserved (B3)", base.DEC, nil, 0x0008, "Reserved"))
def("xfgcu.gcu_sub.camera_status.recording", ProtoField.bool("xfgcu.gcu_sub.camera_status.recording", "Recording", 16, {"recording", "not recording"}, 0x0010, "0 - not recording; 1 - recording"))
def("xfgcu.gcu_sub.camera_status.reserved_b5_10", ProtoField.uint16("xfgcu.gcu_sub.camera_status.reserved_b5_10", "Reserved (B5-B10)", base.DEC, nil, 0x07E0, "Reserved"))
def("xfgcu.gcu_sub.camera_status.image_reverse_off", ProtoField.bool("xfgcu.gcu_sub.camera_status.image_reverse_off", "Image reverse off", 16, {"image auto reverse off", "image auto reverse on"}, 0x0800, "0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter)"))
def("xfgcu.gcu_sub.camera_status.osd_target_coord", ProtoField.bool("xfgcu.gcu_sub.camera_status.osd_target_coord", "OSD target coord", 16, {"the target's", "OSD displays the carrier's coordinate"}, 0x1000, "0 - OSD displays the carrier's coordinate; 1 - the target's"))
def("xfgcu.gcu_sub.camera_status.osd_on", ProtoField.bool("xfgcu.gcu_sub.camera_status.osd_on", "OSD on", 16, {"OSD on", "OSD off"}, 0x2000, "0 - OSD off; 1 - OSD on"))
def("xfgcu.gcu_sub.camera_status.digital_zoom_on", ProtoField.bool("xfgcu.gcu_sub.camera_status.digital_zoom_on", "Digital zoom on", 16, {"on", "digital zoom off"}, 0x4000, "0 - digital zoom off; 1 - on"))
def("xfgcu.gcu_sub.camera_status.detection_on", ProtoField.bool("xfgcu.gcu_sub.camera_status.detection_on", "Detection on", 16, {"on", "target detection off"}, 0x8000, "0 - target detection off; 1 - on"))
def("xfgcu.gcu_sub.time_zone", ProtoField.int8("xfgcu.gcu_sub.time_zone", "Time zone", base.DEC, nil, nil, "Time zone, hours from UTC (since V2.0.5)."))
def("xfgcu.gcu_sub.reserved_67_68", ProtoField.bytes("xfgcu.gcu_sub.reserved_67_68", "Reserved (bytes 67-68)", base.SPACE, "Reserved"))
def("xfgcu.cmd.osd_coordinate.coord", ProtoField.uint8("xfgcu.cmd.osd_coordinate.coord", "Coord", base.HEX, VS.osd_coord_source, nil, ""))
def("xfgcu.cmd.image_reverse.reverse", ProtoField.uint8("xfgcu.cmd.image_reverse.reverse", "Reverse", base.HEX, VS.image_reverse_mode, nil, ""))
def("xfgcu.cmd.time_zone.zone", ProtoField.int8("xfgcu.cmd.time_zone.zone", "Zone", base.DEC, nil, nil, "Hours from UTC (TT: S8)"))
def("xfgcu.cmd.gaze_guide.lon", ProtoField.int32("xfgcu.cmd.gaze_guide.lon", "Longitude", base.DEC, nil, nil, "Longitude of the point of interest (PP PP PP PP)"))
def("xfgcu.cmd.gaze_guide.lat", ProtoField.int32("xfgcu.cmd.gaze_guide.lat", "Latitude", base.DEC, nil, nil, "Latitude of the point of interest (QQ QQ QQ QQ)"))
def("xfgcu.cmd.gaze_guide.alt", ProtoField.int32("xfgcu.cmd.gaze_guide.alt", "Altitude", base.DEC, nil, nil, "Altitude of the point of interest, 1 mm (RR RR RR RR)"))
def("xfgcu.cmd.track.action", ProtoField.uint8("xfgcu.cmd.track.action", "Action", base.HEX, VS.track_action, nil, "TT"))
def("xfgcu.cmd.track.x0", ProtoField.uint16("xfgcu.cmd.track.x0", "X0", base.DEC, nil, nil, "Target frame top-left corner, horizontal"))
def("xfgcu.cmd.track.y0", ProtoField.uint16("xfgcu.cmd.track.y0", "Y0", base.DEC, nil, nil, "Target frame top-left corner, vertical"))
def("xfgcu.cmd.track.x1", ProtoField.uint16("xfgcu.cmd.track.x1", "X1", base.DEC, nil, nil, "Target frame lower-right corner, horizontal"))
def("xfgcu.cmd.track.y1", ProtoField.uint16("xfgcu.cmd.track.y1", "Y1", base.DEC, nil, nil, "Target frame lower-right corner, vertical"))
def("xfgcu.cmd.click_to_aim.x", ProtoField.uint16("xfgcu.cmd.click_to_aim.x", "X", base.DEC, nil, nil, "Target, horizontal screen coordinate"))
def("xfgcu.cmd.click_to_aim.y", ProtoField.uint16("xfgcu.cmd.click_to_aim.y", "Y", base.DEC, nil, nil, "Target, vertical screen coordinate"))
def("xfgcu.cmd.shutter.cameras", ProtoField.uint8("xfgcu.cmd.shutter.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"))
def("xfgcu.cmd.record.cameras", ProtoField.uint8("xfgcu.cmd.record.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"))
def("xfgcu.cmd.zoom_in.cameras", ProtoField.uint8("xfgcu.cmd.zoom_in.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate"))
def("xfgcu.cmd.zoom_out.cameras", ProtoField.uint8("xfgcu.cmd.zoom_out.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate"))
def("xfgcu.cmd.zoom_stop.cameras", ProtoField.uint8("xfgcu.cmd.zoom_stop.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate"))
def("xfgcu.cmd.zoom_to.cameras", ProtoField.uint8("xfgcu.cmd.zoom_to.cameras", "Cameras", base.HEX, nil, nil, "KK: cameras to operate"))
def("xfgcu.cmd.zoom_to.zoom", ProtoField.int16("xfgcu.cmd.zoom_to.zoom", "Zoom", base.DEC, nil, nil, "ZZ: negative = rate in 0.1x; positive = ratio of the zoom range"))
def("xfgcu.cmd.palette.palette", ProtoField.uint8("xfgcu.cmd.palette.palette", "Palette", base.DEC, nil, nil, "TT: desired palette mode; 0x00 - next palette option"))
def("xfgcu.cmd.night_vision.mode", ProtoField.uint8("xfgcu.cmd.night_vision.mode", "Mode", base.HEX, VS.night_vision_mode, nil, ""))
def("xfgcu.cmd.area_temp.action", ProtoField.uint8("xfgcu.cmd.area_temp.action", "Action", base.HEX, VS.on_off, nil, "TT: area temperature measurement off/on"))
def("xfgcu.cmd.area_temp.x0", ProtoField.uint16("xfgcu.cmd.area_temp.x0", "X0", base.DEC, nil, nil, "Top-left corner, horizontal"))
def("xfgcu.cmd.area_temp.y0", ProtoField.uint16("xfgcu.cmd.area_temp.y0", "Y0", base.DEC, nil, nil, "Top-left corner, vertical"))
def("xfgcu.cmd.area_temp.x1", ProtoField.uint16("xfgcu.cmd.area_temp.x1", "X1", base.DEC, nil, nil, "Lower-right corner, horizontal"))
def("xfgcu.cmd.area_temp.y1", ProtoField.uint16("xfgcu.cmd.area_temp.y1", "Y1", base.DEC, nil, nil, "Lower-right corner, vertical"))
def("xfgcu.cmd.temp_alert.action", ProtoField.uint8("xfgcu.cmd.temp_alert.action", "Action", base.HEX, VS.on_off, nil, "TT: temperature alert off/on"))
def("xfgcu.cmd.temp_alert.high", ProtoField.int16("xfgcu.cmd.temp_alert.high", "High", base.DEC, nil, nil, "High alert temperature"))
def("xfgcu.cmd.temp_alert.low", ProtoField.int16("xfgcu.cmd.temp_alert.low", "Low", base.DEC, nil, nil, "Low alert temperature"))
def("xfgcu.cmd.isotherm.mode", ProtoField.uint8("xfgcu.cmd.isotherm.mode", "Mode", base.HEX, VS.isotherm_mode, nil, "TT"))
def("xfgcu.cmd.isotherm.high", ProtoField.int16("xfgcu.cmd.isotherm.high", "High", base.DEC, nil, nil, "High temperature threshold"))
def("xfgcu.cmd.isotherm.low", ProtoField.int16("xfgcu.cmd.isotherm.low", "Low", base.DEC, nil, nil, "Low temperature threshold"))
def("xfgcu.cmd.spot_temp.action", ProtoField.uint8("xfgcu.cmd.spot_temp.action", "Action", base.HEX, VS.on_off, nil, "TT: spot temperature measurement off/on"))
def("xfgcu.cmd.spot_temp.x", ProtoField.uint16("xfgcu.cmd.spot_temp.x", "X", base.DEC, nil, nil, "Measurement point, horizontal screen coordinate"))
def("xfgcu.cmd.spot_temp.y", ProtoField.uint16("xfgcu.cmd.spot_temp.y", "Y", base.DEC, nil, nil, "Measurement point, vertical screen coordinate"))
def("xfgcu.cmd.osd.display", ProtoField.uint8("xfgcu.cmd.osd.display", "Display", base.HEX, VS.on_off, nil, "TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)"))
def("xfgcu.cmd.pip.mode", ProtoField.uint8("xfgcu.cmd.pip.mode", "Mode", base.DEC, nil, nil, "TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option"))
def("xfgcu.cmd.detection.enable", ProtoField.uint8("xfgcu.cmd.detection.enable", "Enable", base.HEX, VS.on_off, nil, ""))
def("xfgcu.cmd.digital_zoom.enable", ProtoField.uint8("xfgcu.cmd.digital_zoom.enable", "Enable", base.HEX, VS.on_off, nil, ""))
def("xfgcu.cmd.lighting.intensity", ProtoField.uint8("xfgcu.cmd.lighting.intensity", "Intensity", base.DEC, nil, nil, "TT: lighting intensity; 0 switches the light off (the example)"))
def("xfgcu.cmd.ranging.mode", ProtoField.uint8("xfgcu.cmd.ranging.mode", "Mode", base.HEX, VS.ranging_mode, nil, ""))
def("xfgcu.v1.gcu_main.mode", ProtoField.uint8("xfgcu.v1.gcu_main.mode", "Mode", base.HEX, VS.pod_mode_v1, nil, "Pod operating mode."))
def("xfgcu.gcu_main.camera_status", ProtoField.uint16("xfgcu.gcu_main.camera_status", "Camera status", base.HEX, nil, nil, "Pod status (named camera status before V2.0.5)."))
def("xfgcu.gcu_main.camera_status.tracking_success", ProtoField.bool("xfgcu.gcu_main.camera_status.tracking_success", "Tracking success", 16, {"tracking success", "tracking fail"}, 0x0001, "0 - tracking fail; 1 - tracking success"))
def("xfgcu.gcu_main.camera_status.reserved_b1_6", ProtoField.uint16("xfgcu.gcu_main.camera_status.reserved_b1_6", "Reserved (B1-B6)", base.DEC, nil, 0x007E, "Reserved"))
def("xfgcu.gcu_main.camera_status.range_valid", ProtoField.bool("xfgcu.gcu_main.camera_status.range_valid", "Range valid", 16, {"valid", "range and target coordinate invalid"}, 0x0080, "0 - range and target coordinate invalid; 1 - valid"))
def("xfgcu.gcu_main.camera_status.ranging_on", ProtoField.bool("xfgcu.gcu_main.camera_status.ranging_on", "Ranging on", 16, {"ranging on", "ranging off"}, 0x0100, "0 - ranging off; 1 - ranging on"))
def("xfgcu.gcu_main.camera_status.night_vision_on", ProtoField.bool("xfgcu.gcu_main.camera_status.night_vision_on", "Night vision on", 16, {"night vision on", "night vision off"}, 0x0200, "0 - night vision off; 1 - night vision on"))
def("xfgcu.gcu_main.camera_status.lighting_on", ProtoField.bool("xfgcu.gcu_main.camera_status.lighting_on", "Lighting on", 16, {"lighting on", "lighting off"}, 0x0400, "0 - lighting off; 1 - lighting on"))
def("xfgcu.gcu_main.camera_status.reserved_b11", ProtoField.uint16("xfgcu.gcu_main.camera_status.reserved_b11", "Reserved (B11)", base.DEC, nil, 0x0800, "Reserved (exposure mode before V0.1)"))
def("xfgcu.gcu_main.camera_status.upward_power_on", ProtoField.bool("xfgcu.gcu_main.camera_status.upward_power_on", "Upward power on", 16, {"upward power-on", "downward power-on"}, 0x1000, "0 - downward power-on; 1 - upward power-on"))
def("xfgcu.gcu_main.camera_status.reserved_b13_15", ProtoField.uint16("xfgcu.gcu_main.camera_status.reserved_b13_15", "Reserved (B13-B15)", base.DEC, nil, 0xE000, "Reserved"))
def("xfgcu.gcu_sub.reserved_41_42", ProtoField.bytes("xfgcu.gcu_sub.reserved_41_42", "Reserved (bytes 41-42)", base.SPACE, "Reserved (error code since V2.0.5)"))
def("xfgcu.gcu_sub.reserved_63_68", ProtoField.bytes("xfgcu.gcu_sub.reserved_63_68", "Reserved (bytes 63-68)", base.SPACE, "Reserved (thermal camera status, camera status and time zone since V2.0.5)"))
gcu.fields = FIELD_LIST

local CAMERA_BITS = {
  { pf = F["xfgcu.camera.camera_1"], bit = 0 },
  { pf = F["xfgcu.camera.camera_2"], bit = 1 },
  { pf = F["xfgcu.camera.camera_3"], bit = 2 },
  { pf = F["xfgcu.camera.camera_4"], bit = 3 },
  { pf = F["xfgcu.camera.camera_5"], bit = 4 },
  { pf = F["xfgcu.camera.camera_6"], bit = 5 },
  { pf = F["xfgcu.camera.camera_7"], bit = 6 },
  { pf = F["xfgcu.camera.camera_8"], bit = 7 },
}

local E = {
  bad_crc = ProtoExpert.new("xfgcu.crc.bad", "Bad CRC", expert.group.CHECKSUM, expert.severity.ERROR),
  bad_length = ProtoExpert.new("xfgcu.length.bad", "Length outside [72, 257]", expert.group.MALFORMED, expert.severity.ERROR),
  truncated = ProtoExpert.new("xfgcu.truncated", "Truncated packet", expert.group.MALFORMED, expert.severity.ERROR),
  version = ProtoExpert.new("xfgcu.version.unsupported", "Unsupported protocol version", expert.group.UNDECODED, expert.severity.WARN),
  bad_params = ProtoExpert.new("xfgcu.params.bad", "Parameters or execution state do not fit the order", expert.group.MALFORMED, expert.severity.WARN),
  unknown_order = ProtoExpert.new("xfgcu.order.unknown", "Order not defined by this protocol version", expert.group.UNDECODED, expert.severity.NOTE),
  range = ProtoExpert.new("xfgcu.range", "Value outside the documented range", expert.group.PROTOCOL, expert.severity.NOTE),
  enum = ProtoExpert.new("xfgcu.enum.unknown", "Value not defined by the protocol", expert.group.PROTOCOL, expert.severity.NOTE),
  sub_header = ProtoExpert.new("xfgcu.sub.header", "Sub frame header is not 0x01", expert.group.PROTOCOL, expert.severity.NOTE),
  garbage = ProtoExpert.new("xfgcu.garbage.found", "Bytes outside any packet", expert.group.PROTOCOL, expert.severity.WARN),
}
gcu.experts = { E.bad_crc, E.bad_length, E.truncated, E.version, E.bad_params, E.unknown_order, E.range, E.enum, E.sub_header, E.garbage }

---------------------------------------------------------------------------
-- Layouts, one per protocol version byte. Offsets: frame fields absolute,
-- parameters relative to byte 70. div/mul turn raw values into units.
---------------------------------------------------------------------------
local LAYOUTS = {}

-- How the host's control values (bytes 5-10) read in each control mode (spec control_values).
local CONTROL = {
  angular_velocity = { div = 10, fmt = "%.1f", unit = "deg/s", ranges = { { -1500, 1500 } }, doc = "Desired angular velocity; the resolution is 0.1 deg/s divided by the current main screen's zoom rate." },
  euler_angle = { div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 18000 } }, doc = "Desired Euler angle." },
  relative_angle = { div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 18000 } }, doc = "Desired relative angle between pod and carrier." },
  invalid = { doc = "The control value is ignored on this axis." },
}

-- protocol V0.2, from spec/gcu-v2.0.6.yaml (document V2.0.6)
LAYOUTS[2] = {
  name = "V0.2, document V2.0.6",
  frames = {
    host = {
      main = { name = "host_main", title = "Main frame (host_main, bytes 5-36)", offset = 5, size = 32, entries = {
        { pf = F["xfgcu.host_main.roll_control"], name = "roll_control", off = 5, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.pitch_control"], name = "pitch_control", off = 7, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.yaw_control"], name = "yaw_control", off = 9, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.status"], name = "status", off = 11, size = 1, kind = "u8", bits = { { pf = F["xfgcu.host_main.status.ins_valid"], name = "ins_valid", lsb = 0, width = 1 }, { pf = F["xfgcu.host_main.status.reserved_b1"], name = "reserved_b1", lsb = 1, width = 1, reserved = true }, { pf = F["xfgcu.host_main.status.control_valid"], name = "control_valid", lsb = 2, width = 1 }, { pf = F["xfgcu.host_main.status.reserved_b3_7"], name = "reserved_b3_7", lsb = 3, width = 5, reserved = true } } },
        { pf = F["xfgcu.host_main.carrier_roll"], name = "carrier_roll", off = 12, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.host_main.carrier_pitch"], name = "carrier_pitch", off = 14, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -9000, 9000 } } },
        { pf = F["xfgcu.host_main.carrier_yaw"], name = "carrier_yaw", off = 16, size = 2, kind = "u16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { 0, 35999 } } },
        { pf = F["xfgcu.host_main.carrier_accel_north"], name = "carrier_accel_north", off = 18, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_accel_east"], name = "carrier_accel_east", off = 20, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_accel_up"], name = "carrier_accel_up", off = 22, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_vel_north"], name = "carrier_vel_north", off = 24, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.carrier_vel_east"], name = "carrier_vel_east", off = 26, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.carrier_vel_up"], name = "carrier_vel_up", off = 28, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.sub_request"], name = "sub_request", off = 30, size = 1, kind = "u8", vs = VS.sub_request },
        { pf = F["xfgcu.host_main.reserved_31_36"], name = "reserved_31_36", off = 31, size = 6, kind = "bytes", reserved = true },
      } },
      sub = { name = "host_sub", title = "Sub frame (host_sub, bytes 37-68)", offset = 37, size = 32, entries = {
        { pf = F["xfgcu.host_sub.header"], name = "header", off = 37, size = 1, kind = "u8" },
        { pf = F["xfgcu.host_sub.carrier_lon"], name = "carrier_lon", off = 38, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -1800000000, 1800000000 } } },
        { pf = F["xfgcu.host_sub.carrier_lat"], name = "carrier_lat", off = 42, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -900000000, 900000000 } } },
        { pf = F["xfgcu.host_sub.carrier_alt"], name = "carrier_alt", off = 46, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.host_sub.satellites"], name = "satellites", off = 50, size = 1, kind = "u8" },
        { pf = F["xfgcu.host_sub.gnss_time_ms"], name = "gnss_time_ms", off = 51, size = 4, kind = "u32", div = 1000, fmt = "%.3f", unit = "s", ranges = { { 0, 604799999 } } },
        { pf = F["xfgcu.host_sub.gnss_week"], name = "gnss_week", off = 55, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_sub.relative_height"], name = "relative_height", off = 57, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.host_sub.reserved_61_68"], name = "reserved_61_68", off = 61, size = 8, kind = "bytes", reserved = true },
      } },
    },
    gcu = {
      main = { name = "gcu_main", title = "Main frame (gcu_main, bytes 5-36)", offset = 5, size = 32, entries = {
        { pf = F["xfgcu.gcu_main.mode"], name = "mode", off = 5, size = 1, kind = "u8", vs = VS.pod_mode },
        { pf = F["xfgcu.gcu_main.pod_status"], name = "pod_status", off = 6, size = 2, kind = "u16", bits = { { pf = F["xfgcu.gcu_main.pod_status.tracking_success"], name = "tracking_success", lsb = 0, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.reserved_b1_6"], name = "reserved_b1_6", lsb = 1, width = 6, reserved = true }, { pf = F["xfgcu.gcu_main.pod_status.range_valid"], name = "range_valid", lsb = 7, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.ranging_on"], name = "ranging_on", lsb = 8, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.night_vision_on"], name = "night_vision_on", lsb = 9, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.lighting_on"], name = "lighting_on", lsb = 10, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.reserved_b11"], name = "reserved_b11", lsb = 11, width = 1, reserved = true }, { pf = F["xfgcu.gcu_main.pod_status.upward_power_on"], name = "upward_power_on", lsb = 12, width = 1 }, { pf = F["xfgcu.gcu_main.pod_status.reserved_b13_15"], name = "reserved_b13_15", lsb = 13, width = 3, reserved = true } } },
        { pf = F["xfgcu.gcu_main.miss_horizontal"], name = "miss_horizontal", off = 8, size = 2, kind = "s16", ranges = { { -1000, 1000 } } },
        { pf = F["xfgcu.gcu_main.miss_vertical"], name = "miss_vertical", off = 10, size = 2, kind = "s16", ranges = { { -1000, 1000 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_x"], name = "rel_angle_x", off = 12, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_y"], name = "rel_angle_y", off = 14, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_z"], name = "rel_angle_z", off = 16, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.abs_roll"], name = "abs_roll", off = 18, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -9000, 9000 } } },
        { pf = F["xfgcu.gcu_main.abs_pitch"], name = "abs_pitch", off = 20, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.abs_yaw"], name = "abs_yaw", off = 22, size = 2, kind = "u16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { 0, 35999 } } },
        { pf = F["xfgcu.gcu_main.ang_vel_x"], name = "ang_vel_x", off = 24, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.ang_vel_y"], name = "ang_vel_y", off = 26, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.ang_vel_z"], name = "ang_vel_z", off = 28, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.reserved_30_36"], name = "reserved_30_36", off = 30, size = 7, kind = "bytes", reserved = true },
      } },
      sub = { name = "gcu_sub", title = "Sub frame (gcu_sub, bytes 37-68)", offset = 37, size = 32, entries = {
        { pf = F["xfgcu.gcu_sub.header"], name = "header", off = 37, size = 1, kind = "u8" },
        { pf = F["xfgcu.gcu_sub.hw_version"], name = "hw_version", off = 38, size = 1, kind = "u8", div = 10, fmt = "%.1f" },
        { pf = F["xfgcu.gcu_sub.fw_version"], name = "fw_version", off = 39, size = 1, kind = "u8", div = 10, fmt = "%.1f" },
        { pf = F["xfgcu.gcu_sub.pod_code"], name = "pod_code", off = 40, size = 1, kind = "u8", vs = VS.pod_code },
        { pf = F["xfgcu.gcu_sub.error_code"], name = "error_code", off = 41, size = 2, kind = "u16", bits = { { pf = F["xfgcu.gcu_sub.error_code.reserved_b0_6"], name = "reserved_b0_6", lsb = 0, width = 7, reserved = true }, { pf = F["xfgcu.gcu_sub.error_code.pod_hw_error"], name = "pod_hw_error", lsb = 7, width = 1 }, { pf = F["xfgcu.gcu_sub.error_code.reserved_b8_12"], name = "reserved_b8_12", lsb = 8, width = 5, reserved = true }, { pf = F["xfgcu.gcu_sub.error_code.mavlink_freq_anomaly"], name = "mavlink_freq_anomaly", lsb = 13, width = 1 }, { pf = F["xfgcu.gcu_sub.error_code.gnss_unpositioned"], name = "gnss_unpositioned", lsb = 14, width = 1 }, { pf = F["xfgcu.gcu_sub.error_code.gcu_hw_error"], name = "gcu_hw_error", lsb = 15, width = 1 } } },
        { pf = F["xfgcu.gcu_sub.target_distance"], name = "target_distance", off = 43, size = 4, kind = "s32", div = 10, fmt = "%.1f", unit = "m" },
        { pf = F["xfgcu.gcu_sub.target_lon"], name = "target_lon", off = 47, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -1800000000, 1800000000 } } },
        { pf = F["xfgcu.gcu_sub.target_lat"], name = "target_lat", off = 51, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -900000000, 900000000 } } },
        { pf = F["xfgcu.gcu_sub.target_alt"], name = "target_alt", off = 55, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.gcu_sub.zoom_cam1"], name = "zoom_cam1", off = 59, size = 2, kind = "u16", div = 10, fmt = "%.1f", unit = "x" },
        { pf = F["xfgcu.gcu_sub.zoom_cam2"], name = "zoom_cam2", off = 61, size = 2, kind = "u16", div = 10, fmt = "%.1f", unit = "x" },
        { pf = F["xfgcu.gcu_sub.thermal_status"], name = "thermal_status", off = 63, size = 1, kind = "u8", bits = { { pf = F["xfgcu.gcu_sub.thermal_status.low_temp_alert"], name = "low_temp_alert", lsb = 0, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.high_temp_alert"], name = "high_temp_alert", lsb = 1, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.reserved_b2"], name = "reserved_b2", lsb = 2, width = 1, reserved = true }, { pf = F["xfgcu.gcu_sub.thermal_status.spot_temp_on"], name = "spot_temp_on", lsb = 3, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.isotherm_on"], name = "isotherm_on", lsb = 4, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.temp_alert_on"], name = "temp_alert_on", lsb = 5, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.area_temp_on"], name = "area_temp_on", lsb = 6, width = 1 }, { pf = F["xfgcu.gcu_sub.thermal_status.temp_measure_available"], name = "temp_measure_available", lsb = 7, width = 1 } } },
        { pf = F["xfgcu.gcu_sub.camera_status"], name = "camera_status", off = 64, size = 2, kind = "u16", bits = { { pf = F["xfgcu.gcu_sub.camera_status.pip_mode"], name = "pip_mode", lsb = 0, width = 3 }, { pf = F["xfgcu.gcu_sub.camera_status.reserved_b3"], name = "reserved_b3", lsb = 3, width = 1, reserved = true }, { pf = F["xfgcu.gcu_sub.camera_status.recording"], name = "recording", lsb = 4, width = 1 }, { pf = F["xfgcu.gcu_sub.camera_status.reserved_b5_10"], name = "reserved_b5_10", lsb = 5, width = 6, reserved = true }, { pf = F["xfgcu.gcu_sub.camera_status.image_reverse_off"], name = "image_reverse_off", lsb = 11, width = 1 }, { pf = F["xfgcu.gcu_sub.camera_status.osd_target_coord"], name = "osd_target_coord", lsb = 12, width = 1 }, { pf = F["xfgcu.gcu_sub.camera_status.osd_on"], name = "osd_on", lsb = 13, width = 1 }, { pf = F["xfgcu.gcu_sub.camera_status.digital_zoom_on"], name = "digital_zoom_on", lsb = 14, width = 1 }, { pf = F["xfgcu.gcu_sub.camera_status.detection_on"], name = "detection_on", lsb = 15, width = 1 } } },
        { pf = F["xfgcu.gcu_sub.time_zone"], name = "time_zone", off = 66, size = 1, kind = "s8", unit = "h" },
        { pf = F["xfgcu.gcu_sub.reserved_67_68"], name = "reserved_67_68", off = 67, size = 2, kind = "bytes", reserved = true },
      } },
    },
  },
  commands = {
    [0x00] = { name = "null", title = "Null", size = 0, failed_cameras = false,
      states = {  },
      params = {
      } },
    [0x01] = { name = "calibration", title = "Calibration", size = 0, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail", [0x02] = "operating" },
      params = {
      } },
    [0x03] = { name = "neutral", title = "Neutral", size = 0, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x06] = { name = "osd_coordinate", title = "OSD coordinate", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.osd_coordinate.coord"], name = "coord", off = 0, size = 1, kind = "u8", vs = VS.osd_coord_source },
      } },
    [0x07] = { name = "image_reverse", title = "Image auto reverse", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.image_reverse.reverse"], name = "reverse", off = 0, size = 1, kind = "u8", vs = VS.image_reverse_mode },
      } },
    [0x08] = { name = "time_zone", title = "Time zone", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.time_zone.zone"], name = "zone", off = 0, size = 1, kind = "s8", unit = "h" },
      } },
    [0x10] = { name = "angle_control", title = "Angle control", size = 0, failed_cameras = false,
      control = { roll_control = "euler_angle", pitch_control = "euler_angle", yaw_control = "relative_angle" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x11] = { name = "head_lock", title = "Head lock", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x12] = { name = "head_follow", title = "Head follow", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x13] = { name = "orthoview", title = "Orthoview", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "invalid", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x14] = { name = "euler_control", title = "Euler angle control", size = 0, failed_cameras = false,
      control = { roll_control = "euler_angle", pitch_control = "euler_angle", yaw_control = "euler_angle" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x15] = { name = "gaze_guide", title = "Gaze (geo-coordinates guide)", size = 12, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.gaze_guide.lon"], name = "lon", off = 0, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg" },
        { pf = F["xfgcu.cmd.gaze_guide.lat"], name = "lat", off = 4, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg" },
        { pf = F["xfgcu.cmd.gaze_guide.alt"], name = "alt", off = 8, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
      } },
    [0x16] = { name = "gaze_lock", title = "Gaze (geo-target lock)", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x17] = { name = "track", title = "Track", size = 10, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "invalid", yaw_control = "invalid" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.track.action"], name = "action", off = 1, size = 1, kind = "u8", vs = VS.track_action },
        { pf = F["xfgcu.cmd.track.x0"], name = "x0", off = 2, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.y0"], name = "y0", off = 4, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.x1"], name = "x1", off = 6, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.y1"], name = "y1", off = 8, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x1A] = { name = "click_to_aim", title = "Click to aim", size = 5, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.click_to_aim.x"], name = "x", off = 1, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.click_to_aim.y"], name = "y", off = 3, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x1C] = { name = "fpv", title = "FPV", size = 0, failed_cameras = false,
      control = { roll_control = "relative_angle", pitch_control = "relative_angle", yaw_control = "relative_angle" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x20] = { name = "shutter", title = "Shutter", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.shutter.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x21] = { name = "record", title = "Start/stop recording", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.record.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x22] = { name = "zoom_in", title = "Zoom in continuously", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_in.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x23] = { name = "zoom_out", title = "Zoom out continuously", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_out.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x24] = { name = "zoom_stop", title = "Zoom stop", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_stop.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x25] = { name = "zoom_to", title = "Zoom to specified rate", size = 3, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_to.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
        { pf = F["xfgcu.cmd.zoom_to.zoom"], name = "zoom", off = 1, size = 2, kind = "s16", ranges = { { -32768, -10 }, { 1, 10000 } } },
      } },
    [0x26] = { name = "focus", title = "Focus", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
      } },
    [0x2A] = { name = "palette", title = "Palette", size = 2, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.palette.palette"], name = "palette", off = 1, size = 1, kind = "u8", ranges = { { 0, 10 } } },
      } },
    [0x2B] = { name = "night_vision", title = "Night vision", size = 2, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.night_vision.mode"], name = "mode", off = 1, size = 1, kind = "u8", vs = VS.night_vision_mode },
      } },
    [0x30] = { name = "area_temp", title = "Area temperature measurement", size = 10, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.area_temp.action"], name = "action", off = 1, size = 1, kind = "u8", vs = VS.on_off },
        { pf = F["xfgcu.cmd.area_temp.x0"], name = "x0", off = 2, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.area_temp.y0"], name = "y0", off = 4, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.area_temp.x1"], name = "x1", off = 6, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.area_temp.y1"], name = "y1", off = 8, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x31] = { name = "temp_alert", title = "Temperature alert", size = 6, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.temp_alert.action"], name = "action", off = 1, size = 1, kind = "u8", vs = VS.on_off },
        { pf = F["xfgcu.cmd.temp_alert.high"], name = "high", off = 2, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "degC" },
        { pf = F["xfgcu.cmd.temp_alert.low"], name = "low", off = 4, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "degC" },
      } },
    [0x32] = { name = "isotherm", title = "Isotherm", size = 6, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.isotherm.mode"], name = "mode", off = 1, size = 1, kind = "u8", vs = VS.isotherm_mode },
        { pf = F["xfgcu.cmd.isotherm.high"], name = "high", off = 2, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "degC" },
        { pf = F["xfgcu.cmd.isotherm.low"], name = "low", off = 4, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "degC" },
      } },
    [0x33] = { name = "spot_temp", title = "Spot temperature measurement", size = 6, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.spot_temp.action"], name = "action", off = 1, size = 1, kind = "u8", vs = VS.on_off },
        { pf = F["xfgcu.cmd.spot_temp.x"], name = "x", off = 2, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.spot_temp.y"], name = "y", off = 4, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x73] = { name = "osd", title = "OSD", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.osd.display"], name = "display", off = 0, size = 1, kind = "u8", vs = VS.on_off },
      } },
    [0x74] = { name = "pip", title = "Pic-in-pic", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.pip.mode"], name = "mode", off = 0, size = 1, kind = "u8", ranges = { { 0, 4 } } },
      } },
    [0x75] = { name = "detection", title = "Target detection", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.detection.enable"], name = "enable", off = 0, size = 1, kind = "u8", vs = VS.on_off },
      } },
    [0x76] = { name = "digital_zoom", title = "Zoom camera digital zoom", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.digital_zoom.enable"], name = "enable", off = 0, size = 1, kind = "u8", vs = VS.on_off },
      } },
    [0x80] = { name = "lighting", title = "Lighting", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.lighting.intensity"], name = "intensity", off = 0, size = 1, kind = "u8" },
      } },
    [0x81] = { name = "ranging", title = "Continuous ranging", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.ranging.mode"], name = "mode", off = 0, size = 1, kind = "u8", vs = VS.ranging_mode },
      } },
  },
}

-- protocol V0.1, from spec/gcu-v2.0.2.yaml (document V2.0.2)
LAYOUTS[1] = {
  name = "V0.1, document V2.0.2",
  frames = {
    host = {
      main = { name = "host_main", title = "Main frame (host_main, bytes 5-36)", offset = 5, size = 32, entries = {
        { pf = F["xfgcu.host_main.roll_control"], name = "roll_control", off = 5, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.pitch_control"], name = "pitch_control", off = 7, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.yaw_control"], name = "yaw_control", off = 9, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_main.status"], name = "status", off = 11, size = 1, kind = "u8", bits = { { pf = F["xfgcu.host_main.status.ins_valid"], name = "ins_valid", lsb = 0, width = 1 }, { pf = F["xfgcu.host_main.status.reserved_b1"], name = "reserved_b1", lsb = 1, width = 1, reserved = true }, { pf = F["xfgcu.host_main.status.control_valid"], name = "control_valid", lsb = 2, width = 1 }, { pf = F["xfgcu.host_main.status.reserved_b3_7"], name = "reserved_b3_7", lsb = 3, width = 5, reserved = true } } },
        { pf = F["xfgcu.host_main.carrier_roll"], name = "carrier_roll", off = 12, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.host_main.carrier_pitch"], name = "carrier_pitch", off = 14, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -9000, 9000 } } },
        { pf = F["xfgcu.host_main.carrier_yaw"], name = "carrier_yaw", off = 16, size = 2, kind = "u16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { 0, 35999 } } },
        { pf = F["xfgcu.host_main.carrier_accel_north"], name = "carrier_accel_north", off = 18, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_accel_east"], name = "carrier_accel_east", off = 20, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_accel_up"], name = "carrier_accel_up", off = 22, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "m/s^2" },
        { pf = F["xfgcu.host_main.carrier_vel_north"], name = "carrier_vel_north", off = 24, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.carrier_vel_east"], name = "carrier_vel_east", off = 26, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.carrier_vel_up"], name = "carrier_vel_up", off = 28, size = 2, kind = "s16", div = 10, fmt = "%.1f", unit = "m/s" },
        { pf = F["xfgcu.host_main.sub_request"], name = "sub_request", off = 30, size = 1, kind = "u8", vs = VS.sub_request },
        { pf = F["xfgcu.host_main.reserved_31_36"], name = "reserved_31_36", off = 31, size = 6, kind = "bytes", reserved = true },
      } },
      sub = { name = "host_sub", title = "Sub frame (host_sub, bytes 37-68)", offset = 37, size = 32, entries = {
        { pf = F["xfgcu.host_sub.header"], name = "header", off = 37, size = 1, kind = "u8" },
        { pf = F["xfgcu.host_sub.carrier_lon"], name = "carrier_lon", off = 38, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -1800000000, 1800000000 } } },
        { pf = F["xfgcu.host_sub.carrier_lat"], name = "carrier_lat", off = 42, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -900000000, 900000000 } } },
        { pf = F["xfgcu.host_sub.carrier_alt"], name = "carrier_alt", off = 46, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.host_sub.satellites"], name = "satellites", off = 50, size = 1, kind = "u8" },
        { pf = F["xfgcu.host_sub.gnss_time_ms"], name = "gnss_time_ms", off = 51, size = 4, kind = "u32", div = 1000, fmt = "%.3f", unit = "s", ranges = { { 0, 604799999 } } },
        { pf = F["xfgcu.host_sub.gnss_week"], name = "gnss_week", off = 55, size = 2, kind = "s16" },
        { pf = F["xfgcu.host_sub.relative_height"], name = "relative_height", off = 57, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.host_sub.reserved_61_68"], name = "reserved_61_68", off = 61, size = 8, kind = "bytes", reserved = true },
      } },
    },
    gcu = {
      main = { name = "gcu_main", title = "Main frame (gcu_main, bytes 5-36)", offset = 5, size = 32, entries = {
        { pf = F["xfgcu.v1.gcu_main.mode"], name = "mode", off = 5, size = 1, kind = "u8", vs = VS.pod_mode_v1 },
        { pf = F["xfgcu.gcu_main.camera_status"], name = "camera_status", off = 6, size = 2, kind = "u16", bits = { { pf = F["xfgcu.gcu_main.camera_status.tracking_success"], name = "tracking_success", lsb = 0, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.reserved_b1_6"], name = "reserved_b1_6", lsb = 1, width = 6, reserved = true }, { pf = F["xfgcu.gcu_main.camera_status.range_valid"], name = "range_valid", lsb = 7, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.ranging_on"], name = "ranging_on", lsb = 8, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.night_vision_on"], name = "night_vision_on", lsb = 9, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.lighting_on"], name = "lighting_on", lsb = 10, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.reserved_b11"], name = "reserved_b11", lsb = 11, width = 1, reserved = true }, { pf = F["xfgcu.gcu_main.camera_status.upward_power_on"], name = "upward_power_on", lsb = 12, width = 1 }, { pf = F["xfgcu.gcu_main.camera_status.reserved_b13_15"], name = "reserved_b13_15", lsb = 13, width = 3, reserved = true } } },
        { pf = F["xfgcu.gcu_main.miss_horizontal"], name = "miss_horizontal", off = 8, size = 2, kind = "s16", ranges = { { -1000, 1000 } } },
        { pf = F["xfgcu.gcu_main.miss_vertical"], name = "miss_vertical", off = 10, size = 2, kind = "s16", ranges = { { -1000, 1000 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_x"], name = "rel_angle_x", off = 12, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_y"], name = "rel_angle_y", off = 14, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.rel_angle_z"], name = "rel_angle_z", off = 16, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.abs_roll"], name = "abs_roll", off = 18, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -9000, 9000 } } },
        { pf = F["xfgcu.gcu_main.abs_pitch"], name = "abs_pitch", off = 20, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { -18000, 17999 } } },
        { pf = F["xfgcu.gcu_main.abs_yaw"], name = "abs_yaw", off = 22, size = 2, kind = "u16", div = 100, fmt = "%.2f", unit = "deg", ranges = { { 0, 35999 } } },
        { pf = F["xfgcu.gcu_main.ang_vel_x"], name = "ang_vel_x", off = 24, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.ang_vel_y"], name = "ang_vel_y", off = 26, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.ang_vel_z"], name = "ang_vel_z", off = 28, size = 2, kind = "s16", div = 100, fmt = "%.2f", unit = "deg/s" },
        { pf = F["xfgcu.gcu_main.reserved_30_36"], name = "reserved_30_36", off = 30, size = 7, kind = "bytes", reserved = true },
      } },
      sub = { name = "gcu_sub", title = "Sub frame (gcu_sub, bytes 37-68)", offset = 37, size = 32, entries = {
        { pf = F["xfgcu.gcu_sub.header"], name = "header", off = 37, size = 1, kind = "u8" },
        { pf = F["xfgcu.gcu_sub.hw_version"], name = "hw_version", off = 38, size = 1, kind = "u8", div = 10, fmt = "%.1f" },
        { pf = F["xfgcu.gcu_sub.fw_version"], name = "fw_version", off = 39, size = 1, kind = "u8", div = 10, fmt = "%.1f" },
        { pf = F["xfgcu.gcu_sub.pod_code"], name = "pod_code", off = 40, size = 1, kind = "u8", vs = VS.pod_code },
        { pf = F["xfgcu.gcu_sub.reserved_41_42"], name = "reserved_41_42", off = 41, size = 2, kind = "bytes", reserved = true },
        { pf = F["xfgcu.gcu_sub.target_distance"], name = "target_distance", off = 43, size = 4, kind = "s32", div = 10, fmt = "%.1f", unit = "m" },
        { pf = F["xfgcu.gcu_sub.target_lon"], name = "target_lon", off = 47, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -1800000000, 1800000000 } } },
        { pf = F["xfgcu.gcu_sub.target_lat"], name = "target_lat", off = 51, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg", ranges = { { -900000000, 900000000 } } },
        { pf = F["xfgcu.gcu_sub.target_alt"], name = "target_alt", off = 55, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
        { pf = F["xfgcu.gcu_sub.zoom_cam1"], name = "zoom_cam1", off = 59, size = 2, kind = "u16", div = 10, fmt = "%.1f", unit = "x" },
        { pf = F["xfgcu.gcu_sub.zoom_cam2"], name = "zoom_cam2", off = 61, size = 2, kind = "u16", div = 10, fmt = "%.1f", unit = "x" },
        { pf = F["xfgcu.gcu_sub.reserved_63_68"], name = "reserved_63_68", off = 63, size = 6, kind = "bytes", reserved = true },
      } },
    },
  },
  commands = {
    [0x00] = { name = "null", title = "Null", size = 0, failed_cameras = false,
      states = {  },
      params = {
      } },
    [0x01] = { name = "calibration", title = "Calibration", size = 0, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail", [0x02] = "operating" },
      params = {
      } },
    [0x03] = { name = "neutral", title = "Neutral", size = 0, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x10] = { name = "fpv", title = "FPV", size = 0, failed_cameras = false,
      control = { roll_control = "euler_angle", pitch_control = "euler_angle", yaw_control = "relative_angle" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x11] = { name = "head_lock", title = "Head lock", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x12] = { name = "head_follow", title = "Head follow", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x13] = { name = "orthoview", title = "Orthoview", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "invalid", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x14] = { name = "euler_control", title = "Euler angle control", size = 0, failed_cameras = false,
      control = { roll_control = "euler_angle", pitch_control = "euler_angle", yaw_control = "euler_angle" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x15] = { name = "gaze_guide", title = "Gaze (geo-coordinates guide)", size = 12, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.gaze_guide.lon"], name = "lon", off = 0, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg" },
        { pf = F["xfgcu.cmd.gaze_guide.lat"], name = "lat", off = 4, size = 4, kind = "s32", div = 10000000, fmt = "%.7f", unit = "deg" },
        { pf = F["xfgcu.cmd.gaze_guide.alt"], name = "alt", off = 8, size = 4, kind = "s32", div = 1000, fmt = "%.3f", unit = "m" },
      } },
    [0x16] = { name = "gaze_lock", title = "Gaze (geo-target lock)", size = 0, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "angular_velocity", yaw_control = "angular_velocity" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
      } },
    [0x17] = { name = "track", title = "Track", size = 10, failed_cameras = false,
      control = { roll_control = "invalid", pitch_control = "invalid", yaw_control = "invalid" },
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.track.action"], name = "action", off = 1, size = 1, kind = "u8", vs = VS.track_action },
        { pf = F["xfgcu.cmd.track.x0"], name = "x0", off = 2, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.y0"], name = "y0", off = 4, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.x1"], name = "x1", off = 6, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.track.y1"], name = "y1", off = 8, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x1A] = { name = "click_to_aim", title = "Click to aim", size = 5, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.click_to_aim.x"], name = "x", off = 1, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
        { pf = F["xfgcu.cmd.click_to_aim.y"], name = "y", off = 3, size = 2, kind = "u16", ranges = { { 0, 10000 } } },
      } },
    [0x20] = { name = "shutter", title = "Shutter", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.shutter.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x21] = { name = "record", title = "Start/stop recording", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.record.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x22] = { name = "zoom_in", title = "Zoom in continuously", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_in.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x23] = { name = "zoom_out", title = "Zoom out continuously", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_out.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x24] = { name = "zoom_stop", title = "Zoom stop", size = 1, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_stop.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
      } },
    [0x25] = { name = "zoom_to", title = "Zoom to specified rate", size = 3, failed_cameras = true,
      states = { [0x00] = "success" },
      params = {
        { pf = F["xfgcu.cmd.zoom_to.cameras"], name = "cameras", off = 0, size = 1, kind = "u8", camera_mask = true },
        { pf = F["xfgcu.cmd.zoom_to.zoom"], name = "zoom", off = 1, size = 2, kind = "s16", ranges = { { -32768, -10 }, { 1, 10000 } } },
      } },
    [0x26] = { name = "focus", title = "Focus", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
      } },
    [0x2A] = { name = "palette", title = "Palette", size = 2, failed_cameras = false,
      states = { [0x00] = "success", [0x02] = "fail" },
      params = {
        { const = 0x02, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.palette.palette"], name = "palette", off = 1, size = 1, kind = "u8", ranges = { { 0, 100 } } },
      } },
    [0x2B] = { name = "night_vision", title = "Night vision", size = 2, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { const = 0x01, off = 0, size = 1, kind = "u8" },
        { pf = F["xfgcu.cmd.night_vision.mode"], name = "mode", off = 1, size = 1, kind = "u8", vs = VS.night_vision_mode },
      } },
    [0x73] = { name = "osd", title = "OSD", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.osd.display"], name = "display", off = 0, size = 1, kind = "u8", vs = VS.on_off },
      } },
    [0x74] = { name = "pip", title = "Pic-in-pic", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.pip.mode"], name = "mode", off = 0, size = 1, kind = "u8", ranges = { { 0, 0 } } },
      } },
    [0x80] = { name = "lighting", title = "Lighting", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.lighting.intensity"], name = "intensity", off = 0, size = 1, kind = "u8" },
      } },
    [0x81] = { name = "ranging", title = "Continuous ranging", size = 1, failed_cameras = false,
      states = { [0x00] = "success", [0x01] = "fail" },
      params = {
        { pf = F["xfgcu.cmd.ranging.mode"], name = "mode", off = 0, size = 1, kind = "u8", vs = VS.ranging_mode },
      } },
  },
}

---------------------------------------------------------------------------
-- Dissection
---------------------------------------------------------------------------
local function read(tvb, off, e)
  local r = tvb:range(off, e.size)
  local k = e.kind
  if k == "u8" then return r:uint() end
  if k == "s8" then return r:int() end
  if k == "u16" or k == "u32" then return r:le_uint() end
  return r:le_int()
end

local function bits_of(raw, lsb, width)
  return math.floor(raw / 2 ^ lsb) % 2 ^ width
end

local function crc16(tvb, off, len)
  local bytes = tvb:range(off, len):bytes()
  local crc = CRC_INIT
  for i = 0, len - 1 do
    local idx = bxor(math.floor(crc / 256), bytes:get_index(i))
    crc = bxor((crc % 256) * 256, CRC_TABLE[idx])
  end
  return bxor(crc, CRC_XOROUT)
end

local function ranges_text(ranges)
  local out = {}
  for _, r in ipairs(ranges) do
    out[#out + 1] = string.format("[%d, %d]", r[1], r[2])
  end
  return table.concat(out, " or ")
end

local function in_ranges(ranges, raw)
  for _, r in ipairs(ranges) do
    if raw >= r[1] and raw <= r[2] then return true end
  end
  return false
end

local function cameras_text(mask)
  local out = {}
  for _, c in ipairs(CAMERA_BITS) do
    if bits_of(mask, c.bit, 1) == 1 then out[#out + 1] = tostring(c.bit + 1) end
  end
  if #out == 0 then return "no camera" end
  return (#out == 1 and "camera " or "cameras ") .. table.concat(out, ", ")
end

local function add_camera_bits(item, range)
  for _, c in ipairs(CAMERA_BITS) do
    item:add(c.pf, range)
  end
end

-- One frame field or command parameter. `strict`: a parameter, whose range and enum the
-- codecs enforce (a frame field outside its documented range is only noted).
-- Returns the text for the Info column, whether the value is valid, the tree item and the raw value.
local function add_entry(tree, tvb, off, e, strict)
  local range = tvb:range(off, e.size)
  if e.kind == "bytes" then
    local item = tree:add(e.pf, range)
    return range:bytes():tohex(), true, item, nil
  end
  local item = tree:add_le(e.pf, range)
  local raw = read(tvb, off, e)
  local ok = true
  local text = tostring(raw)
  if e.vs then
    local name = e.vs[raw]
    if name then
      text = name
    else
      ok = not strict
      item:add_proto_expert_info(strict and E.bad_params or E.enum, string.format("%s: %d is not a defined value", e.name, raw))
    end
  elseif e.camera_mask then
    text = cameras_text(raw)
    item:append_text(" (" .. text .. ")")
    add_camera_bits(item, range)
  elseif e.div or e.mul then
    local value = e.div and raw / e.div or raw * e.mul
    text = string.format(e.fmt, value) .. (e.unit and (" " .. e.unit) or "")
    item:append_text(" (" .. text .. ")")
  elseif e.unit then
    text = text .. " " .. e.unit
    item:append_text(" " .. e.unit)
  end
  if e.bits then
    local set = {}
    for _, b in ipairs(e.bits) do
      item:add_le(b.pf, range)
      local v = bits_of(raw, b.lsb, b.width)
      if v ~= 0 then
        set[#set + 1] = (b.width == 1 and not b.reserved) and b.name or string.format("%s=%d", b.name, v)
      end
    end
    text = #set > 0 and table.concat(set, ",") or "none"
    item:append_text(" [" .. (#set > 0 and table.concat(set, ", ") or "all clear") .. "]")
  end
  if e.ranges and not in_ranges(e.ranges, raw) then
    ok = not strict
    item:add_proto_expert_info(strict and E.bad_params or E.range, string.format("%s: %d is outside %s", e.name, raw, ranges_text(e.ranges)))
  end
  return text, ok, item, raw
end

-- What a control value (host bytes 5-10) means under the command's control mode.
local function annotate_control(item, raw, kind, cmd)
  local cv = CONTROL[kind]
  if not (cv.div or cv.mul) then
    item:append_text(string.format(" (%s: ignored by %s)", kind, cmd.name))
    return
  end
  local value = cv.div and raw / cv.div or raw * cv.mul
  item:append_text(string.format(" (%s: %s %s)", kind, string.format(cv.fmt, value), cv.unit or ""))
  if cv.ranges and not in_ranges(cv.ranges, raw) then
    item:add_proto_expert_info(E.range, string.format("%s %d is outside %s", kind, raw, ranges_text(cv.ranges)))
  end
end

-- `control`: the host command's control-value meanings, for the main frame's control fields.
local function add_frame(tree, tvb, base, fr, cmd)
  local sub = tree:add(tvb:range(base + fr.offset, fr.size), fr.title)
  for _, e in ipairs(fr.entries) do
    local _, _, item, raw = add_entry(sub, tvb, base + e.off, e, false)
    local kind = cmd and cmd.control and cmd.control[e.name]
    if kind then annotate_control(item, raw, kind, cmd) end
  end
  return sub
end

local function all_zero(tvb, off, n)
  return tvb:range(off, n):bytes():tohex() == string.rep("0", 2 * n)
end

local function add_params(tree, tvb, base, S, cmd)
  local plen = S - MIN_LEN
  local poff = base + PAYLOAD_OFF
  local pt = tree:add(tvb:range(poff, plen), string.format("Parameters (%d byte%s)", plen, plen == 1 and "" or "s"))
  if plen ~= cmd.size then
    pt:add_proto_expert_info(E.bad_params, string.format("%s takes %d parameter bytes, the packet has %d", cmd.name, cmd.size, plen))
    if plen > 0 then pt:add(F["xfgcu.payload"], tvb:range(poff, plen)) end
    return "(bad parameters)"
  end
  local texts, ok = {}, true
  for _, e in ipairs(cmd.params) do
    if e.const then
      local item = pt:add(F["xfgcu.cmd.const"], tvb:range(poff + e.off, e.size))
      local v = read(tvb, poff + e.off, e)
      if v ~= e.const then
        ok = false
        item:add_proto_expert_info(E.bad_params, string.format("constant byte is 0x%02X, %s needs 0x%02X", v, cmd.name, e.const))
      end
    else
      local text, good = add_entry(pt, tvb, poff + e.off, e, true)
      texts[#texts + 1] = e.name .. "=" .. text
      ok = ok and good
    end
  end
  if #cmd.params == 0 then pt:append_text(": none") end
  return table.concat(texts, " ") .. (ok and "" or " (bad parameters)")
end

local function add_state(tree, tvb, base, S, cmd)
  local plen = S - MIN_LEN
  local poff = base + PAYLOAD_OFF
  if plen == 0 then
    tree:add(tvb:range(poff, 0), "Execution state: none")
    return "(no state)"
  end
  if plen > 1 then
    local item = tree:add(F["xfgcu.payload"], tvb:range(poff, plen))
    item:add_proto_expert_info(E.bad_params, string.format("an execution state is one byte, the packet has %d", plen))
    return "(bad state)"
  end
  local range = tvb:range(poff, 1)
  local v = range:uint()
  local item = tree:add(F["xfgcu.state"], range)
  local name = cmd and cmd.states[v]
  if name == nil and cmd and cmd.failed_cameras and v ~= 0 then
    name = "failed"
    local nn = item:add(F["xfgcu.failed_cameras"], range)
    nn:append_text(" (" .. cameras_text(v) .. ")")
    add_camera_bits(nn, range)
  end
  if name then
    item:append_text(" (" .. name .. ")")
    tree:add(F["xfgcu.state_name"], range, name):set_generated()
    return name
  end
  item:add_proto_expert_info(E.bad_params, string.format("state 0x%02X is not defined for %s", v, cmd and cmd.name or "this order"))
  return string.format("state 0x%02X", v)
end

-- One packet at `base`: S is its length field, `avail` the bytes present (less than S when
-- truncated). `rejected`: why the stream parsers skip these bytes, for a candidate that is not
-- a packet (nil for a packet). Returns the Info column text.
local function dissect_packet(tvb, pinfo, tree, base, S, avail, rejected)
  local dir = HEADERS[tvb:range(base, 2):uint()]
  local root = tree:add(gcu, tvb:range(base, avail))
  if rejected then
    root:add(F["xfgcu.rejected"], tvb:range(base, avail), rejected):set_generated()
    root:append_text(" (rejected: " .. rejected .. ")")
  end
  root:add(F["xfgcu.header"], tvb:range(base, 2))
  root:add(F["xfgcu.direction"], tvb:range(base, 2), dir):set_generated()
  root:append_text(", " .. DIRECTION_TEXT[dir])
  if avail < LENGTH_OFF + 2 then
    root:add_proto_expert_info(E.truncated, string.format("only %d bytes", avail))
    return DIRECTION_TEXT[dir] .. " (truncated)"
  end
  local litem = root:add_le(F["xfgcu.length"], tvb:range(base + LENGTH_OFF, 2))
  if S < MIN_LEN or S > MAX_LEN then
    litem:add_proto_expert_info(E.bad_length, string.format("length %d is outside [%d, %d]", S, MIN_LEN, MAX_LEN))
    return DIRECTION_TEXT[dir] .. " (bad length)"
  end
  if avail < S then
    root:add_proto_expert_info(E.truncated, string.format("%d of %d bytes", avail, S))
    if avail > VERSION_OFF then root:add(F["xfgcu.version"], tvb:range(base + VERSION_OFF, 1)) end
    return DIRECTION_TEXT[dir] .. " (truncated)"
  end
  local version = tvb:range(base + VERSION_OFF, 1):uint()
  local vitem = root:add(F["xfgcu.version"], tvb:range(base + VERSION_OFF, 1))
  local layout = LAYOUTS[version]
  local info = DIRECTION_TEXT[dir]
  if layout == nil then
    vitem:add_proto_expert_info(E.version, string.format("protocol version %d is not known to this dissector", version))
    root:add(F["xfgcu.body"], tvb:range(base + VERSION_OFF + 1, S - VERSION_OFF - 3))
    info = info .. string.format(" (protocol version %d)", version)
  else
    local frames = layout.frames[dir]
    local order = tvb:range(base + ORDER_OFF, 1):uint()
    local cmd = layout.commands[order]
    add_frame(root, tvb, base, frames.main, dir == "host" and cmd or nil)
    local sub_range = tvb:range(base + SUB_OFF, SUB_SIZE)
    if all_zero(tvb, base + SUB_OFF, SUB_SIZE) then
      root:add(F["xfgcu.sub_present"], sub_range, 0)
    else
      root:add(F["xfgcu.sub_present"], sub_range, 1):set_generated()
      local st = add_frame(root, tvb, base, frames.sub)
      local h = tvb:range(base + SUB_OFF, 1):uint()
      if h ~= SUB_HEADER then
        st:add_proto_expert_info(E.sub_header, string.format("sub frame header is 0x%02X", h))
      end
    end
    local oitem = root:add(F["xfgcu.order"], tvb:range(base + ORDER_OFF, 1))
    if cmd then
      oitem:append_text(" (" .. cmd.name .. ": " .. cmd.title .. ")")
      root:add(F["xfgcu.command"], tvb:range(base + ORDER_OFF, 1), cmd.name):set_generated()
      root:append_text(string.format(", %s (0x%02X)", cmd.name, order))
      info = info .. string.format(" %s (0x%02X)", cmd.name, order)
      local detail
      if dir == "host" then
        detail = add_params(root, tvb, base, S, cmd)
      else
        detail = add_state(root, tvb, base, S, cmd)
      end
      if detail ~= "" then info = info .. " " .. detail end
    else
      oitem:append_text(" (undefined)")
      oitem:add_proto_expert_info(E.unknown_order, string.format("order 0x%02X is not defined in %s", order, layout.name))
      if S > MIN_LEN then root:add(F["xfgcu.payload"], tvb:range(base + PAYLOAD_OFF, S - MIN_LEN)) end
      info = info .. string.format(" order 0x%02X (undefined)", order)
    end
  end
  local crc_range = tvb:range(base + S - 2, 2)
  local stored = crc_range:uint()
  local computed = crc16(tvb, base, S - 2)
  local citem = root:add(F["xfgcu.crc"], crc_range)
  root:add(F["xfgcu.crc.computed"], crc_range, computed):set_generated()
  if stored == computed then
    citem:append_text(" [correct]")
    root:add(F["xfgcu.crc.status"], crc_range, 1):set_generated()
  else
    citem:append_text(string.format(" [incorrect, should be 0x%04X]", computed))
    root:add(F["xfgcu.crc.status"], crc_range, 0):set_generated()
    citem:add_proto_expert_info(E.bad_crc, string.format("Bad CRC 0x%04X, computed 0x%04X", stored, computed))
    info = info .. " [BAD CRC]"
  end
  return info
end

-- The longest packet the spec allows for each defined order, as the stream parsers check it:
-- LIMITS[version byte][first header byte][order]. Other orders may carry up to MAX_LEN bytes.
local LIMITS = {
  [1] = {
    [0xA8] = { [0x00] = 72, [0x01] = 72, [0x03] = 72, [0x10] = 72, [0x11] = 72, [0x12] = 72, [0x13] = 72, [0x14] = 72, [0x15] = 84, [0x16] = 72, [0x17] = 82, [0x1A] = 77, [0x20] = 73, [0x21] = 73, [0x22] = 73, [0x23] = 73, [0x24] = 73, [0x25] = 75, [0x26] = 73, [0x2A] = 74, [0x2B] = 74, [0x73] = 73, [0x74] = 73, [0x80] = 73, [0x81] = 73 },
    [0x8A] = { [0x00] = 72, [0x01] = 73, [0x03] = 73, [0x10] = 73, [0x11] = 73, [0x12] = 73, [0x13] = 73, [0x14] = 73, [0x15] = 73, [0x16] = 73, [0x17] = 73, [0x1A] = 73, [0x20] = 73, [0x21] = 73, [0x22] = 73, [0x23] = 73, [0x24] = 73, [0x25] = 73, [0x26] = 73, [0x2A] = 73, [0x2B] = 73, [0x73] = 73, [0x74] = 73, [0x80] = 73, [0x81] = 73 },
  },
  [2] = {
    [0xA8] = { [0x00] = 72, [0x01] = 72, [0x03] = 72, [0x06] = 73, [0x07] = 73, [0x08] = 73, [0x10] = 72, [0x11] = 72, [0x12] = 72, [0x13] = 72, [0x14] = 72, [0x15] = 84, [0x16] = 72, [0x17] = 82, [0x1A] = 77, [0x1C] = 72, [0x20] = 73, [0x21] = 73, [0x22] = 73, [0x23] = 73, [0x24] = 73, [0x25] = 75, [0x26] = 73, [0x2A] = 74, [0x2B] = 74, [0x30] = 82, [0x31] = 78, [0x32] = 78, [0x33] = 78, [0x73] = 73, [0x74] = 73, [0x75] = 73, [0x76] = 73, [0x80] = 73, [0x81] = 73 },
    [0x8A] = { [0x00] = 72, [0x01] = 73, [0x03] = 73, [0x06] = 73, [0x07] = 73, [0x08] = 73, [0x10] = 73, [0x11] = 73, [0x12] = 73, [0x13] = 73, [0x14] = 73, [0x15] = 73, [0x16] = 73, [0x17] = 73, [0x1A] = 73, [0x1C] = 73, [0x20] = 73, [0x21] = 73, [0x22] = 73, [0x23] = 73, [0x24] = 73, [0x25] = 73, [0x26] = 73, [0x2A] = 73, [0x2B] = 73, [0x30] = 73, [0x31] = 73, [0x32] = 73, [0x33] = 73, [0x73] = 73, [0x74] = 73, [0x75] = 73, [0x76] = 73, [0x80] = 73, [0x81] = 73 },
  },
}

local function limit_of(tvb, off)
  local by_dir = LIMITS[tvb:range(off + VERSION_OFF, 1):uint()]
  local limit = by_dir and by_dir[tvb:range(off, 1):uint()][tvb:range(off + ORDER_OFF, 1):uint()]
  return limit or MAX_LEN
end

local function find_header(tvb, off, len)
  for i = off, len - 2 do
    if HEADERS[tvb:range(i, 2):uint()] then return i end
  end
  return nil
end

-- The packets in tvb as the stream parsers (StreamParser) find them: a candidate starts at a
-- header; an impossible length (outside [MIN_LEN, MAX_LEN] or above the longest its order
-- allows) or a bad CRC rejects it, and the scan goes on ONE byte further, so that a false header
-- never swallows the packets inside its claimed length. Returns the accepted packets as
-- { off, S } pairs and, when the candidate at the end is incomplete and TCP can bring more
-- bytes (`can_more`), its offset. Without more bytes to come (a serial record, a datagram) an
-- incomplete candidate is rejected like any other, as StreamParser.finish() does.
local function scan(tvb, len, can_more)
  local found, i = {}, 0
  while i < len do
    local start = find_header(tvb, i, len)
    if start == nil then
      if can_more and FIRST_BYTES[tvb:range(len - 1, 1):uint()] then return found, len - 1 end
      return found, nil
    end
    i = start
    local avail = len - i
    if avail < LENGTH_OFF + 2 then
      if can_more then return found, i end
      i = i + 1
    else
      local S = tvb:range(i + LENGTH_OFF, 2):le_uint()
      if S < MIN_LEN or S > MAX_LEN then
        i = i + 1
      elseif avail <= ORDER_OFF then
        if can_more then return found, i end
        i = i + 1
      elseif S > limit_of(tvb, i) then
        i = i + 1
      elseif avail < S then
        if can_more then return found, i end
        i = i + 1
      elseif crc16(tvb, i, S - 2) == tvb:range(i + S - 2, 2):uint() then
        found[#found + 1] = { i, S }
        i = i + S
      else
        i = i + 1
      end
    end
  end
  return found, nil
end

-- Why the stream parsers reject the candidate of length field S at `off`, of which n bytes are here.
local function rejection(tvb, off, S, n)
  if S < MIN_LEN or S > MAX_LEN then return "bad length" end
  if n < S then return "truncated" end
  local limit = limit_of(tvb, off)
  if S > limit then return string.format("longer than its order allows (%d bytes)", limit) end
  return "bad CRC"
end

local function add_garbage(tree, tvb, off, n)
  local root = tree:add(gcu, tvb:range(off, n), "XF GCU Private Protocol" .. ", bytes outside any packet")
  local item = root:add(F["xfgcu.garbage"], tvb:range(off, n))
  item:add_proto_expert_info(E.garbage, string.format("%d byte%s outside any packet", n, n == 1 and "" or "s"))
end

-- The bytes [a, b) that no packet was accepted from. A rejected candidate that lies wholly inside
-- them (or runs to the end of the data) is shown as a packet, marked rejected, with what is
-- wrong with it (bad CRC, bad length, truncated); the other bytes as bytes outside any packet.
local function add_rejected(tvb, pinfo, tree, a, b, at_end, infos)
  local i, loose = a, a
  while i < b do
    local S = b - i >= LENGTH_OFF + 2 and HEADERS[tvb:range(i, 2):uint()] and tvb:range(i + LENGTH_OFF, 2):le_uint()
    local n
    if S and (S < MIN_LEN or S > MAX_LEN) then
      n = LENGTH_OFF + 2
    elseif S and (i + S <= b or at_end) then
      n = math.min(S, b - i)
    end
    if n then
      if i > loose then add_garbage(tree, tvb, loose, i - loose) end
      infos[#infos + 1] = dissect_packet(tvb, pinfo, tree, i, S, n, rejection(tvb, i, S, n))
      i = i + n
      loose = i
    else
      i = i + 1
    end
  end
  if b > loose then add_garbage(tree, tvb, loose, b - loose) end
end

-- Every packet in `tvb`, with the bytes between them. On TCP, a candidate that runs past the end
-- of the segment is reassembled with the whole next segment, not just the bytes its length
-- claims: if its CRC then fails, the scan goes on from its second byte, and a packet found
-- there may run past the claimed end. (Reassembly to an exact length would cut the stream at
-- the false candidate's end.)
local function dissect_stream(tvb, pinfo, tree)
  local len = tvb:len()
  local found, hold = scan(tvb, len, pinfo.can_desegment > 0)
  local stop = hold or len
  local off, infos = 0, {}
  for _, p in ipairs(found) do
    if p[1] > off then add_rejected(tvb, pinfo, tree, off, p[1], false, infos) end
    infos[#infos + 1] = dissect_packet(tvb, pinfo, tree, p[1], p[2], p[2], nil)
    off = p[1] + p[2]
  end
  if stop > off then add_rejected(tvb, pinfo, tree, off, stop, hold == nil, infos) end
  if hold then
    pinfo.desegment_offset = hold
    pinfo.desegment_len = DESEGMENT_ONE_MORE_SEGMENT
  end
  if #infos > 0 then
    pinfo.cols.protocol = "XF-GCU"
    pinfo.cols.info = table.concat(infos, "; ")
  end
  return len
end

function gcu.dissector(tvb, pinfo, tree)
  return dissect_stream(tvb, pinfo, tree)
end

-- Any other UDP/TCP port: a GCU header, a valid length and, when the packet is complete, its CRC.
local function heuristic(tvb, pinfo, tree)
  local len = tvb:len()
  if len < LENGTH_OFF + 2 or not HEADERS[tvb:range(0, 2):uint()] then return false end
  local S = tvb:range(LENGTH_OFF, 2):le_uint()
  if S < MIN_LEN or S > MAX_LEN then return false end
  if len >= S and crc16(tvb, 0, S - 2) ~= tvb:range(S - 2, 2):uint() then return false end
  dissect_stream(tvb, pinfo, tree)
  return true
end

DissectorTable.get("udp.port"):add(2337, gcu)
DissectorTable.get("udp.port"):add(2338, gcu)
DissectorTable.get("tcp.port"):add(2332, gcu)
DissectorTable.get("wtap_encap"):add(wtap_encaps.USER0, gcu)
gcu:register_heuristic("udp", heuristic)
gcu:register_heuristic("tcp", heuristic)
