# XF "GCU Private Protocol", document V2.0.6 (2024-10-24), protocol version V0.2.
#
# Transcribed from the vendor document (OCR text in ../shared/seed/). Every byte
# offset below is the absolute offset in the packet, as the document numbers it.
# Where the document contradicts itself, the `errata` section at the end records
# both readings, the evidence and the reading the generated codecs follow.
#
# Conventions of this file (checked by spec/schema.json and generator/loader.py):
#   types     u8 s8 u16 s16 u32 s32 (little-endian) and `bytes` (with `size`)
#   range     inclusive [min, max] of the raw integer, or a list of such intervals
#   scale     engineering value = raw * scale, in `unit`
#   bits      every bit of a bitfield is named; reserved bits are explicit

meta:
  title: GCU Private Protocol
  vendor: Nanjing Xianfei Robot Technology Co., Ltd.
  document_version: "2.0.6"
  document_date: "2024-10-24"
  protocol_version: 2
  protocol_version_name: "V0.2"
  source: "../shared/seed/000_90bcdc4a09850f2a.txt"
  history:
    - {document_version: "(undated)", protocol_version_name: "V0.1",
       summary: "UART baud rate self-adaptive; TCP server mode; protocol version byte added; GCU header corrected; desired Euler/relative angle control values; control-valid bit B2; relative height replaces distance from home; FPV and Euler angle modes; null command; FPV/Euler/external tracking/OSD commands; shutter/record/focus/palette/night-vision parameters changed"}
    - {document_version: "2.0.2", date: "2023-10-12", protocol_version_name: "V0.1",
       summary: "byte order explained; carrier coordinate system; lighting bit B10; vertical target-missing direction corrected (downward positive); gaze feedback typo corrected; track/click-to-aim/external-track coordinates; appendices 1, 2, 3 and GPS time"}
    - {document_version: "2.0.5", date: "2024-06-20", protocol_version_name: "V0.2",
       summary: "control-valid bit explained; FPV renamed angle control 1 and angle control 2 added; camera status (6-7) renamed pod status; error code, thermal camera status, camera status, time zone in the GCU sub frame; OSD coordinate, image auto reverse, time zone, angle control 2, thermometry, pic-in-pic mode, detection and digital zoom commands; palette range [0,100] -> [0,10]; appendix 2 (GCU example), 5 (examples) and 7 (pod codes)"}
    - {document_version: "2.0.6", date: "2024-10-24", protocol_version_name: "V0.2",
       summary: "angle control 1 renamed angle control and angle control 2 renamed FPV; feedback split into order and execution state; pod-function command descriptions; appendix 7 renewed; appendix 8 (supported command list) added"}

crc:
  name: CRC-16/XMODEM
  width: 16
  poly: 0x1021
  init: 0x0000
  reflect_in: false
  reflect_out: false
  xor_out: 0x0000
  check: 0x31C3            # CRC of ASCII "123456789"
  covers: "bytes 0 .. S-3"
  byte_order: big          # CRC high byte at S-2, low byte at S-1
  # The document's CalculateCrc16 processes one nibble at a time with this
  # 16-entry table (OCR fixed: 0xal4a -> 0xa14a, 0xc18¢c -> 0xc18c,
  # 0xelce -> 0xe1ce, 0xflef -> 0xf1ef). The loader recomputes the table from
  # `poly` and runs the document's nibble algorithm against `check`.
  nibble_table: [0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50a5, 0x60c6, 0x70e7,
                 0x8108, 0x9129, 0xa14a, 0xb16b, 0xc18c, 0xd1ad, 0xe1ce, 0xf1ef]

packet:
  byte_order: little       # every multi-byte field except the CRC
  length_offset: 2         # u16: the whole packet length S, headers and CRC included
  version_offset: 4
  order_offset: 69
  payload_offset: 70       # parameters (host) / execution state (GCU), bytes 70 .. S-3
  min_length: 72           # no parameter / no execution state
  # The document's CRC routine takes `uint8_t len`, so it cannot check more
  # than 255 bytes: S - 2 <= 255. Packets of unknown orders are accepted up to this.
  max_length: 257
  directions:
    host:
      header: [0xA8, 0xE5]
      main: host_main
      sub: host_sub
      payload: parameters
      doc: "From the host computer (flight controller, companion computer, ground station) to the GCU."
    gcu:
      header: [0x8A, 0x5E]
      main: gcu_main
      sub: gcu_sub
      payload: execution_state
      doc: "From the GCU (gimbal control unit of the pod) to the host, one answer per valid host packet."
  sub_frame:
    header_offset: 37
    header: 0x01
    absent: "Bytes 37-68 are all 0x00 when the host has no sub-frame data, and the GCU sends them all 0x00 when an illegal sub-frame header was requested (host byte 30)."

transport:
  mode: question_answer
  doc: "The host transmits first; after receiving a correct packet the GCU returns its packet."
  repeat_rule: "The GCU executes a command only once while it continuously receives commands with the same order, even if the parameters differ. To trigger the same function again, separate the packets with a packet carrying the null command (order 0x00)."
  rate_hz: {min: 30, max: 50, doc: "Recommended 30-50 Hz; higher is better for control. Do not let the rate drop too low or stop, and do not leave the bus idle inside one packet."}
  uart:
    level: TTL
    data_bits: 8
    stop_bits: 1
    parity: none
    duplex: full
    baud_rates: [115200, 250000, 500000, 1000000]
    doc: "The GCU adapts to the baud rate (self-adaptive since protocol V0.1)."
  udp:
    source_port: 2337
    destination_port: 2338
    destination: "LAN broadcast address by default"
    # The document gives the GCU's own settings (E-UDP-PORT-ROLES): source_port is the
    # GCU's port (it receives on it and sends from it), destination_port the port it sends to.
  tcp:
    role: server
    port: 2332
    doc: "The GCU is the TCP server; the host connects as client to the GCU's IP address, port 2332."

# KK / NN: "ordinal of operation triggered/failed cameras". B7~B0 correspond to
# cameras 8~1; a bit set tags its camera (0x03 = cameras 1 and 2).
camera_mask:
  doc: "A camera bitmask (KK in parameters, NN in failed execution states): bit n set tags camera n+1."
  cameras:
    - {bit: 0, name: camera_1, doc: "Camera 1: the visible-light zoom camera by default"}
    - {bit: 1, name: camera_2, doc: "Camera 2: the thermal camera by default"}
    - {bit: 2, name: camera_3}
    - {bit: 3, name: camera_4}
    - {bit: 4, name: camera_5}
    - {bit: 5, name: camera_6}
    - {bit: 6, name: camera_7}
    - {bit: 7, name: camera_8}

# How roll/pitch/yaw control values (host bytes 5-10) are read; each control
# mode command below says which applies to each axis.
control_values:
  angular_velocity:
    range: [-1500, 1500]
    scale: 0.1
    unit: deg/s
    doc: "Desired angular velocity; the resolution is 0.1 deg/s divided by the current main screen's zoom rate."
  euler_angle:
    range: [-18000, 18000]
    scale: 0.01
    unit: deg
    doc: "Desired Euler angle."
  relative_angle:
    range: [-18000, 18000]
    scale: 0.01
    unit: deg
    doc: "Desired relative angle between pod and carrier."
  invalid:
    doc: "The control value is ignored on this axis."

enums:
  pod_mode:
    type: u8
    doc: "Pod operating mode (GCU byte 5). The modes are entered with the order of the same code."
    values:
      - {name: angle_control, value: 0x10, doc: "Angle control (named FPV in V2.0.2, angle control 1 in V2.0.5)"}
      - {name: head_lock, value: 0x11, doc: "Head lock"}
      - {name: head_follow, value: 0x12, doc: "Head follow"}
      - {name: orthoview, value: 0x13, doc: "Orthoview"}
      - {name: euler_control, value: 0x14, doc: "Euler angle control"}
      - {name: gaze, value: 0x16, doc: "Gaze"}
      - {name: track, value: 0x17, doc: "Track"}
      - {name: fpv, value: 0x1C, doc: "FPV (named angle control 2 in V2.0.5)"}
  sub_request:
    type: u8
    doc: "Request code of sub frame (host byte 30): the header of the sub frame the GCU should return."
    values:
      - {name: none, value: 0x00, doc: "No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00)"}
      - {name: sub_frame_1, value: 0x01, doc: "The GCU sub frame with header 0x01"}
  pod_code:
    type: u8
    doc: "Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA) thermometry type + AI core; (V) view type; (VA) view type + AI core."
    values:
      - {name: z_6a, value: 0, model: "Z-6A"}
      - {name: z_6c, value: 2, model: "Z-6C"}
      - {name: z_8rb, value: 25, model: "Z-8RB"}
      - {name: z_8rc, value: 26, model: "Z-8RC"}
      - {name: z_9b_v3, value: 31, model: "Z-9B_V3"}
      - {name: d_80ai, value: 40, model: "D-80AI"}
      - {name: d_90ai, value: 41, model: "D-90AI"}
      - {name: d_80pro, value: 44, model: "D-80Pro"}
      - {name: d_90pro_ta, value: 45, model: "D-90Pro(TA)"}
      - {name: z_1pro, value: 49, model: "Z-1Pro"}
      - {name: z_1mini, value: 50, model: "Z-1Mini"}
      - {name: z_2mini, value: 52, model: "Z-2Mini"}
      - {name: d_125ai_t, value: 53, model: "D-125AI(T)"}
      - {name: d_90de, value: 55, model: "D-90DE"}
      - {name: d_125ai_v, value: 57, model: "D-125AI(V)"}
      - {name: z_9b_v4_t, value: 58, model: "Z-9B_V4(T)"}
      - {name: z_9b_v4_v, value: 59, model: "Z-9B_V4(V)"}
      - {name: d_90pro_va, value: 60, model: "D-90Pro(VA)"}
      - {name: d_90pro_t, value: 61, model: "D-90Pro(T)"}
      - {name: d_90pro_v, value: 62, model: "D-90Pro(V)"}
  on_off:
    type: u8
    values:
      - {name: "off", value: 0x00}
      - {name: "on", value: 0x01}
  track_action:
    type: u8
    values:
      - {name: exit, value: 0x00, doc: "Exit tracking"}
      - {name: start, value: 0x01, doc: "Start tracking"}
  osd_coord_source:
    type: u8
    values:
      - {name: carrier, value: 0x00, doc: "OSD displays the carrier's coordinate"}
      - {name: target, value: 0x01, doc: "OSD displays the target's coordinate"}
  image_reverse_mode:
    type: u8
    values:
      - {name: auto_on, value: 0x00, doc: "Image auto reverse on"}
      - {name: auto_off, value: 0x01, doc: "Image auto reverse off"}
  night_vision_mode:
    type: u8
    values:
      - {name: "off", value: 0x00}
      - {name: "on", value: 0x01}
      - {name: auto, value: 0x02}
  isotherm_mode:
    type: u8
    values:
      - {name: "off", value: 0x00, doc: "Isotherm off"}
      - {name: interval, value: 0x01, doc: "Interval mode"}
  ranging_mode:
    type: u8
    values:
      - {name: "off", value: 0x00, doc: "Ranging off"}
      - {name: "on", value: 0x02, doc: "Ranging on (0x02, not 0x01: table and example agree)"}

frames:
  host_main:
    direction: host
    role: main
    offset: 5
    size: 32
    doc: "Main data frame from the host computer. Bytes 12-29 are very important: incorrect data cause errors in the pod's attitude calculation."
    fields:
      - name: roll_control
        offset: 5
        type: s16
        erratum: E-ROLL-CONTROL-MODES
        doc: "Roll control value; its meaning depends on the pod operating mode (see control_values and each control mode command). Works only in modes that use it."
      - name: pitch_control
        offset: 7
        type: s16
        doc: "Pitch control value; meaning per operating mode."
      - name: yaw_control
        offset: 9
        type: s16
        doc: "Yaw control value; meaning per operating mode."
      - name: status
        offset: 11
        type: u8
        erratum: E-AREA-TEMP-EXAMPLE-STATUS
        doc: "Status"
        bits:
          - {name: ins_valid, lsb: 0, doc: "0 - carrier's INS invalid; 1 - carrier's INS valid"}
          - {name: reserved_b1, lsb: 1, reserved: true, doc: "Reserved, 0"}
          - {name: control_valid, lsb: 2, doc: "0 - control values invalid; 1 - control values valid"}
          - {name: reserved_b3_7, lsb: 3, width: 5, reserved: true, doc: "Reserved, 0"}
      - name: carrier_roll
        offset: 12
        type: s16
        range: [-18000, 17999]
        erratum: E-ROLL-PITCH-RANGES
        scale: 0.01
        unit: deg
        doc: "Absolute roll angle of carrier, Euler angle, [-18000,18000). Carrier coordinate system per Appendix 3 (the document's Appendix 2 reference)."
      - name: carrier_pitch
        offset: 14
        type: s16
        range: [-9000, 9000]
        erratum: E-ROLL-PITCH-RANGES
        scale: 0.01
        unit: deg
        doc: "Absolute pitch angle of carrier, Euler angle, [-9000,9000]."
      - name: carrier_yaw
        offset: 16
        type: u16
        range: [0, 35999]
        scale: 0.01
        unit: deg
        doc: "Absolute yaw angle of carrier, Euler angle, [0,36000)."
      - name: carrier_accel_north
        offset: 18
        type: s16
        scale: 0.01
        unit: m/s^2
        doc: "Northward acceleration of carrier, northwards positive. The three accelerations are all 0 while the carrier flies straight at constant speed."
      - name: carrier_accel_east
        offset: 20
        type: s16
        scale: 0.01
        unit: m/s^2
        doc: "Eastward acceleration of carrier, eastwards positive."
      - name: carrier_accel_up
        offset: 22
        type: s16
        scale: 0.01
        unit: m/s^2
        doc: "Upward acceleration of carrier, upwards positive."
      - name: carrier_vel_north
        offset: 24
        type: s16
        scale: 0.1
        unit: m/s
        erratum: E-CARRIER-VELOCITY-RESOLUTION
        doc: "Northward velocity of carrier, northwards positive."
      - name: carrier_vel_east
        offset: 26
        type: s16
        scale: 0.1
        unit: m/s
        erratum: E-CARRIER-VELOCITY-RESOLUTION
        doc: "Eastward velocity of carrier, eastwards positive."
      - name: carrier_vel_up
        offset: 28
        type: s16
        scale: 0.1
        unit: m/s
        erratum: E-CARRIER-VELOCITY-RESOLUTION
        doc: "Upward velocity of carrier, upwards positive."
      - name: sub_request
        offset: 30
        type: u8
        enum: sub_request
        erratum: E-SUB-REQUEST-ZERO
        doc: "Request code of sub frame: the header of the requested sub data frame from the GCU."
      - name: reserved_31_36
        offset: 31
        type: bytes
        size: 6
        reserved: true
        doc: "Reserved, 0x00"

  host_sub:
    direction: host
    role: sub
    offset: 37
    size: 32
    doc: "Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there is no sub-frame data."
    fields:
      - name: header
        offset: 37
        type: u8
        erratum: E-THERMOMETRY-EXAMPLE-SUBFRAME
        doc: "Sub-frame header, 0x01"
      - name: carrier_lon
        offset: 38
        type: s32
        range: [-1800000000, 1800000000]
        range_source: "the document gives only 'S32. Resolution 1e-7deg' (seed line 293); the range of a longitude in degrees"
        scale: 1.0e-7
        unit: deg
        doc: "Longitude of carrier."
      - name: carrier_lat
        offset: 42
        type: s32
        range: [-900000000, 900000000]
        range_source: "the document gives only 'S32. Resolution 1e-7deg' (seed line 295); the range of a latitude in degrees"
        scale: 1.0e-7
        unit: deg
        doc: "Latitude of carrier."
      - name: carrier_alt
        offset: 46
        type: s32
        scale: 0.001
        unit: m
        doc: "Altitude of carrier, resolution 1 mm."
      - name: satellites
        offset: 50
        type: u8
        doc: "Available satellites."
      - name: gnss_time_ms
        offset: 51
        type: u32
        range: [0, 604799999]
        range_source: "the document gives only U32 (seed line 301); the milliseconds of one GPS week (E-GNSS-TIME-UNIT)"
        scale: 0.001
        unit: s
        erratum: E-GNSS-TIME-UNIT
        doc: "GNSS time of week in milliseconds (the table says 'GNSS microsecond')."
      - name: gnss_week
        offset: 55
        type: s16
        doc: "GNSS week."
      - name: relative_height
        offset: 57
        type: s32
        scale: 0.001
        unit: m
        doc: "Relative height, resolution 1 mm. May be 0 if unneeded."
      - name: reserved_61_68
        offset: 61
        type: bytes
        size: 8
        reserved: true
        doc: "Reserved, 0x00"

  gcu_main:
    direction: gcu
    role: main
    offset: 5
    size: 32
    doc: "Main data frame from the GCU."
    fields:
      - name: mode
        offset: 5
        type: u8
        enum: pod_mode
        doc: "Pod operating mode."
      - name: pod_status
        offset: 6
        type: u16
        doc: "Pod status (named camera status before V2.0.5)."
        erratum: E-POD-STATUS-BYTE-ORDER
        bits:
          - {name: tracking_success, lsb: 0, doc: "0 - tracking fail; 1 - tracking success"}
          - {name: reserved_b1_6, lsb: 1, width: 6, reserved: true, doc: "Reserved"}
          - {name: range_valid, lsb: 7, doc: "0 - range and target coordinate invalid; 1 - valid"}
          - {name: ranging_on, lsb: 8, doc: "0 - ranging off; 1 - ranging on"}
          - {name: night_vision_on, lsb: 9, doc: "0 - night vision off; 1 - night vision on"}
          - {name: lighting_on, lsb: 10, doc: "0 - lighting off; 1 - lighting on"}
          - {name: reserved_b11, lsb: 11, reserved: true, doc: "Reserved (exposure mode before V0.1)"}
          - {name: upward_power_on, lsb: 12, doc: "0 - downward power-on; 1 - upward power-on"}
          - {name: reserved_b13_15, lsb: 13, width: 3, reserved: true, doc: "Reserved"}
      - name: miss_horizontal
        offset: 8
        type: s16
        range: [-1000, 1000]
        doc: "Horizontal target-missing; origin at the screen centre, rightward positive."
      - name: miss_vertical
        offset: 10
        type: s16
        range: [-1000, 1000]
        doc: "Vertical target-missing; origin at the screen centre, downward positive."
      - name: rel_angle_x
        offset: 12
        type: s16
        range: [-18000, 17999]
        scale: 0.01
        unit: deg
        doc: "X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4."
      - name: rel_angle_y
        offset: 14
        type: s16
        range: [-18000, 17999]
        scale: 0.01
        unit: deg
        doc: "Y-axis angle of the camera relative to the carrier."
      - name: rel_angle_z
        offset: 16
        type: s16
        range: [-18000, 17999]
        scale: 0.01
        unit: deg
        doc: "Z-axis angle of the camera relative to the carrier."
      - name: abs_roll
        offset: 18
        type: s16
        range: [-9000, 9000]
        erratum: E-ROLL-PITCH-RANGES
        scale: 0.01
        unit: deg
        doc: "Absolute roll angle of camera; depends on the carrier's INS data."
      - name: abs_pitch
        offset: 20
        type: s16
        range: [-18000, 17999]
        erratum: E-ROLL-PITCH-RANGES
        scale: 0.01
        unit: deg
        doc: "Absolute pitch angle of camera, [-18000,18000)."
      - name: abs_yaw
        offset: 22
        type: u16
        range: [0, 35999]
        scale: 0.01
        unit: deg
        erratum: E-CAMERA-YAW-SIGNED
        doc: "Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed."
      - name: ang_vel_x
        offset: 24
        type: s16
        scale: 0.01
        unit: deg/s
        erratum: E-CAMERA-ANGULAR-VELOCITY-RESOLUTION
        doc: "X-axis absolute angular velocity of camera."
      - name: ang_vel_y
        offset: 26
        type: s16
        scale: 0.01
        unit: deg/s
        erratum: E-CAMERA-ANGULAR-VELOCITY-RESOLUTION
        doc: "Y-axis absolute angular velocity of camera."
      - name: ang_vel_z
        offset: 28
        type: s16
        scale: 0.01
        unit: deg/s
        erratum: E-CAMERA-ANGULAR-VELOCITY-RESOLUTION
        doc: "Z-axis absolute angular velocity of camera."
      - name: reserved_30_36
        offset: 30
        type: bytes
        size: 7
        reserved: true
        doc: "Reserved"

  gcu_sub:
    direction: gcu
    role: sub
    offset: 37
    size: 32
    doc: "Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an illegal sub-frame header was requested."
    fields:
      - name: header
        offset: 37
        type: u8
        doc: "Sub-frame header, 0x01"
      - name: hw_version
        offset: 38
        type: u8
        scale: 0.1
        erratum: E-VERSION-SCALE
        doc: "Hardware version (0x1F reads 3.1)."
      - name: fw_version
        offset: 39
        type: u8
        scale: 0.1
        erratum: E-VERSION-SCALE
        doc: "Firmware version (0x32 reads 5.0)."
      - name: pod_code
        offset: 40
        type: u8
        enum: pod_code
        doc: "Pod code, Appendix 7."
      - name: error_code
        offset: 41
        type: u16
        doc: "Error code (since V2.0.5)."
        bits:
          - {name: reserved_b0_6, lsb: 0, width: 7, reserved: true, doc: "Reserved"}
          - {name: pod_hw_error, lsb: 7, doc: "Pod hardware error"}
          - {name: reserved_b8_12, lsb: 8, width: 5, reserved: true, doc: "Reserved"}
          - {name: mavlink_freq_anomaly, lsb: 13, doc: "MAVLink communication frequency anomaly"}
          - {name: gnss_unpositioned, lsb: 14, doc: "GNSS unpositioned"}
          - {name: gcu_hw_error, lsb: 15, doc: "GCU hardware error"}
      - name: target_distance
        offset: 43
        type: s32
        scale: 0.1
        unit: m
        erratum: E-DISTANCE-INVALID-VALUE
        doc: "Distance from target, from the range finder. -1 m or 0 m means an invalid measurement."
      - name: target_lon
        offset: 47
        type: s32
        range: [-1800000000, 1800000000]
        range_source: "the document gives only 'S32. Resolution 1e-7deg' (seed line 375); the range of a longitude in degrees"
        scale: 1.0e-7
        unit: deg
        doc: "Longitude of target; depends on the carrier's INS data."
      - name: target_lat
        offset: 51
        type: s32
        range: [-900000000, 900000000]
        range_source: "the document gives only 'S32. Resolution 1e-7deg' (seed line 377); the range of a latitude in degrees"
        scale: 1.0e-7
        unit: deg
        erratum: E-A2-LATITUDE-BYTES
        doc: "Latitude of target; depends on the carrier's INS data."
      - name: target_alt
        offset: 55
        type: s32
        scale: 0.001
        unit: m
        doc: "Altitude of target, resolution 1 mm; depends on the carrier's INS data."
      - name: zoom_cam1
        offset: 59
        type: u16
        scale: 0.1
        unit: x
        doc: "Current zoom rate of camera 1 (the visible-light zoom camera by default)."
      - name: zoom_cam2
        offset: 61
        type: u16
        scale: 0.1
        unit: x
        doc: "Current zoom rate of camera 2 (the thermal camera by default)."
      - name: thermal_status
        offset: 63
        type: u8
        doc: "Thermal camera status (since V2.0.5)."
        bits:
          - {name: low_temp_alert, lsb: 0, doc: "Low temperature alert"}
          - {name: high_temp_alert, lsb: 1, doc: "High temperature alert"}
          - {name: reserved_b2, lsb: 2, reserved: true, doc: "Reserved"}
          - {name: spot_temp_on, lsb: 3, doc: "0 - spot temperature measurement off; 1 - on"}
          - {name: isotherm_on, lsb: 4, doc: "0 - isotherm off; 1 - on"}
          - {name: temp_alert_on, lsb: 5, doc: "0 - temperature alert off; 1 - on"}
          - {name: area_temp_on, lsb: 6, doc: "0 - area temperature measurement off; 1 - on"}
          - {name: temp_measure_available, lsb: 7, doc: "0 - temperature measurement unavailable; 1 - available"}
      - name: camera_status
        offset: 64
        type: u16
        doc: "Camera status (since V2.0.5)."
        bits:
          - {name: pip_mode, lsb: 0, width: 3, doc: "Pic-in-pic mode (unsigned)"}
          - {name: reserved_b3, lsb: 3, reserved: true, doc: "Reserved"}
          - {name: recording, lsb: 4, doc: "0 - not recording; 1 - recording"}
          - {name: reserved_b5_10, lsb: 5, width: 6, reserved: true, doc: "Reserved"}
          - {name: image_reverse_off, lsb: 11, doc: "0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter)"}
          - {name: osd_target_coord, lsb: 12, doc: "0 - OSD displays the carrier's coordinate; 1 - the target's"}
          - {name: osd_on, lsb: 13, doc: "0 - OSD off; 1 - OSD on"}
          - {name: digital_zoom_on, lsb: 14, doc: "0 - digital zoom off; 1 - on"}
          - {name: detection_on, lsb: 15, doc: "0 - target detection off; 1 - on"}
      - name: time_zone
        offset: 66
        type: s8
        unit: h
        doc: "Time zone, hours from UTC (since V2.0.5)."
      - name: reserved_67_68
        offset: 67
        type: bytes
        size: 2
        reserved: true
        doc: "Reserved"

# Execution states: `states` lists the named values of the GCU's byte 70 for
# this order; `failed_cameras: true` means any non-zero state is the NN mask of
# the cameras that failed (bit n = camera n+1). A GCU answer may carry no
# execution state at all. Parameter offsets are relative to byte 70.
commands:
  - name: "null"
    order: 0x00
    group: none
    title: "Null"
    doc: "Separates commands with the same order (see transport.repeat_rule)."
    params: []
    states: []

  # ---- pod function ----
  - name: calibration
    order: 0x01
    group: pod
    title: Calibration
    doc: "The pod must keep static while calibrating, which lasts a few seconds."
    params: []
    states:
      - {name: success, value: 0x00}
      - {name: fail, value: 0x01}
      - {name: operating, value: 0x02}
  - name: neutral
    order: 0x03
    group: pod
    title: Neutral
    erratum: E-NEUTRAL-ORTHOVIEW-ORDER
    doc: "Head lock and head follow: the pod returns its pitch and yaw to neutral without switching mode. Orthoview: returns its yaw to neutral. No response in angle control, Euler angle control, gaze, track and FPV modes. The control values should be invalid while this command is in progress."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: angle_control
    order: 0x10
    group: pod
    title: Angle control
    enters_mode: angle_control
    control: {roll: euler_angle, pitch: euler_angle, yaw: relative_angle}
    doc: "Roll and pitch are desired Euler angles, yaw the desired relative angle."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: head_lock
    order: 0x11
    group: pod
    title: Head lock
    enters_mode: head_lock
    control: {roll: invalid, pitch: angular_velocity, yaw: angular_velocity}
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: head_follow
    order: 0x12
    group: pod
    title: Head follow
    enters_mode: head_follow
    control: {roll: invalid, pitch: angular_velocity, yaw: angular_velocity}
    doc: "The yaw follows the carrier when its control value is 0 or invalid."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: orthoview
    order: 0x13
    group: pod
    title: Orthoview
    erratum: E-NEUTRAL-ORTHOVIEW-ORDER
    enters_mode: orthoview
    control: {roll: invalid, pitch: invalid, yaw: angular_velocity}
    doc: "Pitch is held at -90 deg Euler angle. The yaw follows the carrier when its control value is 0 or invalid after switching from head follow."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: euler_control
    order: 0x14
    group: pod
    title: Euler angle control
    enters_mode: euler_control
    control: {roll: euler_angle, pitch: euler_angle, yaw: euler_angle}
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: gaze_guide
    order: 0x15
    group: pod
    title: Gaze (geo-coordinates guide)
    erratum: E-GAZE-GUIDE-CONTROL-VALUES
    enters_mode: gaze
    control: {roll: invalid, pitch: angular_velocity, yaw: angular_velocity}
    doc: "The pod constantly aims at the given geo-coordinate point while the control values are 0 or invalid; when they are valid and not 0 it switches to gaze (geo-target lock). Needs valid carrier INS data."
    params:
      - {name: lon, type: s32, range: [-1800000000, 1800000000], scale: 1.0e-7, unit: deg, doc: "Longitude of the point of interest (PP PP PP PP)",
         range_source: "the document gives only 'S32. Revolution 1e-7deg' (seed line 557); the range of a longitude in degrees"}
      - {name: lat, type: s32, range: [-900000000, 900000000], scale: 1.0e-7, unit: deg, doc: "Latitude of the point of interest (QQ QQ QQ QQ)",
         range_source: "the document gives only 'S32. Revolution 1e-7deg' (seed line 560); the range of a latitude in degrees"}
      - {name: alt, type: s32, scale: 0.001, unit: m, doc: "Altitude of the point of interest, 1 mm (RR RR RR RR)"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: gaze_lock
    order: 0x16
    group: pod
    title: Gaze (geo-target lock)
    enters_mode: gaze
    control: {roll: invalid, pitch: angular_velocity, yaw: angular_velocity}
    doc: "The pod constantly aims at the geographic target in the centre of view while the control values are 0 or invalid. Needs valid carrier INS data."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: track
    order: 0x17
    group: pod
    title: Track
    enters_mode: track
    control: {roll: invalid, pitch: invalid, yaw: invalid}
    doc: "Realised by the pod's built-in image processing unit. Screen coordinates: origin top-left, X rightwards, Y downwards; the screen spans [0,0]..[10000,10000]."
    params:
      - {const: 0x01, type: u8}
      - {name: action, type: u8, enum: track_action, doc: "TT"}
      - {name: x0, type: u16, range: [0, 10000], doc: "Target frame top-left corner, horizontal"}
      - {name: y0, type: u16, range: [0, 10000], doc: "Target frame top-left corner, vertical"}
      - {name: x1, type: u16, range: [0, 10000], doc: "Target frame lower-right corner, horizontal"}
      - {name: y1, type: u16, range: [0, 10000], doc: "Target frame lower-right corner, vertical"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: click_to_aim
    order: 0x1A
    group: pod
    title: Click to aim
    enters_mode: head_lock
    doc: "Aims at the given screen point, then switches to head lock. The control values should be invalid while this command is in progress."
    params:
      - {const: 0x01, type: u8}
      - {name: x, type: u16, range: [0, 10000], doc: "Target, horizontal screen coordinate"}
      - {name: y, type: u16, range: [0, 10000], doc: "Target, vertical screen coordinate"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: fpv
    order: 0x1C
    group: pod
    title: FPV
    enters_mode: fpv
    control: {roll: relative_angle, pitch: relative_angle, yaw: relative_angle}
    doc: "The control values are desired relative angles between pod and carrier; the pod follows the carrier while they are invalid."
    params: []
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]

  # ---- camera function ----
  - name: osd_coordinate
    order: 0x06
    group: camera
    title: OSD coordinate
    params:
      - {name: coord, type: u8, enum: osd_coord_source}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: image_reverse
    order: 0x07
    group: camera
    title: Image auto reverse
    params:
      - {name: reverse, type: u8, enum: image_reverse_mode}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: time_zone
    order: 0x08
    group: camera
    title: Time zone
    params:
      - {name: zone, type: s8, unit: h, doc: "Hours from UTC (TT: S8)"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: shutter
    order: 0x20
    group: camera
    title: Shutter
    erratum: E-SHUTTER-RECORD-PARAM
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: record
    order: 0x21
    group: camera
    title: Start/stop recording
    erratum: E-SHUTTER-RECORD-PARAM
    doc: "Starts or stops recording (the document's title is 'Start/stop recording'; whether the pod toggles or reads the byte as start/stop is open, see E-SHUTTER-RECORD-PARAM)."
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: zoom_in
    order: 0x22
    group: camera
    title: Zoom in continuously
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: zoom_out
    order: 0x23
    group: camera
    title: Zoom out continuously
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: zoom_stop
    order: 0x24
    group: camera
    title: Zoom stop
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: zoom_to
    order: 0x25
    group: camera
    title: Zoom to specified rate
    doc: "A negative ZZ is the desired zoom rate, resolution 0.1x (-10 is 1x, -150 is 15x). A positive ZZ is the desired fraction of the zoom range: 1 is the minimum rate, 10000 the maximum (on a 30x camera -10 and 1 give 1x, -150 and 5000 give 15x, -300 and 10000 give 30x). The attainable maximum depends on the product."
    params:
      - {name: cameras, type: u8, camera_mask: true, doc: "KK: cameras to operate"}
      - {name: zoom, type: s16, range: [[-32768, -10], [1, 10000]], doc: "ZZ: negative = rate in 0.1x; positive = ratio of the zoom range"}
    states: [{name: success, value: 0x00}]
    failed_cameras: true
  - name: focus
    order: 0x26
    group: camera
    title: Focus
    params:
      - {const: 0x01, type: u8}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: palette
    order: 0x2A
    group: camera
    title: Palette
    doc: "The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask."
    params:
      - {const: 0x02, type: u8}
      - {name: palette, type: u8, range: [0, 10], doc: "TT: desired palette mode; 0x00 - next palette option"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x02}]
  - name: night_vision
    order: 0x2B
    group: camera
    title: Night vision
    params:
      - {const: 0x01, type: u8}
      - {name: mode, type: u8, enum: night_vision_mode}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: area_temp
    order: 0x30
    group: camera
    title: Area temperature measurement
    doc: "Measurement area corners in screen coordinates (origin top-left, X rightwards, Y downwards, [0,0]..[10000,10000])."
    params:
      - {const: 0x02, type: u8}
      - {name: action, type: u8, enum: on_off, doc: "TT: area temperature measurement off/on"}
      - {name: x0, type: u16, range: [0, 10000], doc: "Top-left corner, horizontal"}
      - {name: y0, type: u16, range: [0, 10000], doc: "Top-left corner, vertical"}
      - {name: x1, type: u16, range: [0, 10000], doc: "Lower-right corner, horizontal"}
      - {name: y1, type: u16, range: [0, 10000], doc: "Lower-right corner, vertical"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x02}]
  - name: temp_alert
    order: 0x31
    group: camera
    title: Temperature alert
    erratum: E-TEMP-ALERT-TT-TEXT
    params:
      - {const: 0x02, type: u8}
      - {name: action, type: u8, enum: on_off, doc: "TT: temperature alert off/on"}
      - {name: high, type: s16, scale: 0.1, unit: degC, doc: "High alert temperature"}
      - {name: low, type: s16, scale: 0.1, unit: degC, doc: "Low alert temperature"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x02}]
  - name: isotherm
    order: 0x32
    group: camera
    title: Isotherm
    erratum: E-ISOTHERM-ORDER
    params:
      - {const: 0x02, type: u8}
      - {name: mode, type: u8, enum: isotherm_mode, doc: "TT"}
      - {name: high, type: s16, scale: 0.1, unit: degC, doc: "High temperature threshold"}
      - {name: low, type: s16, scale: 0.1, unit: degC, doc: "Low temperature threshold"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x02}]
  - name: spot_temp
    order: 0x33
    group: camera
    title: Spot temperature measurement
    erratum: E-SPOT-TEMP-OFF-COORDINATES
    params:
      - {const: 0x02, type: u8}
      - {name: action, type: u8, enum: on_off, doc: "TT: spot temperature measurement off/on"}
      - {name: x, type: u16, range: [0, 10000], doc: "Measurement point, horizontal screen coordinate"}
      - {name: y, type: u16, range: [0, 10000], doc: "Measurement point, vertical screen coordinate"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x02}]
  - name: osd
    order: 0x73
    group: camera
    title: OSD
    erratum: E-OSD-PARAM-MEANING
    params:
      - {name: display, type: u8, enum: on_off, doc: "TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: pip
    order: 0x74
    group: camera
    title: Pic-in-pic
    params:
      - {name: mode, type: u8, range: [0, 4], doc: "TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: detection
    order: 0x75
    group: camera
    title: Target detection
    params:
      - {name: enable, type: u8, enum: on_off}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: digital_zoom
    order: 0x76
    group: camera
    title: Zoom camera digital zoom
    params:
      - {name: enable, type: u8, enum: on_off}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: lighting
    order: 0x80
    group: camera
    title: Lighting
    erratum: E-LIGHTING-OFF
    doc: "Turning the light on turns night vision on too; turning it off does not turn night vision off."
    params:
      - {name: intensity, type: u8, range: [0, 255], doc: "TT: lighting intensity; 0 switches the light off (the example)"}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]
  - name: ranging
    order: 0x81
    group: camera
    title: Continuous ranging
    params:
      - {name: mode, type: u8, enum: ranging_mode}
    states: [{name: success, value: 0x00}, {name: fail, value: 0x01}]

# Appendix 4 (seed lines 1123-1163): the camera's coordinate system, its rotate order and the
# transformation from the camera's X/Y/Z-axis absolute angles to its Euler angles (GCU bytes 18-23).
attitude:
  doc: "Appendix 4 (seed lines 1123-1164), definition of the camera's coordinate system and rotate order: mounting (1130-1133), rotate order (1135), angle transformation (1137-1164). The coordinate systems themselves are drawn in figures (downward and upward power-on) that the OCR text does not hold; Appendix 3 defines the carrier's coordinate system by a figure only."
  mounting:
    - "The control port of the pod points to the carrier's negative X direction."
    - "The damping platform is parallel to the carrier's XOY plane."
    - "The pod is mounted as close as possible to the carrier's centre of gravity."
  rotation_order: [z, y, x]
  inputs:
    - {axis: x, symbol: AngleX, doc: "X-axis absolute angle of camera"}
    - {axis: y, symbol: AngleY, doc: "Y-axis absolute angle of camera"}
    - {axis: z, symbol: AngleZ, doc: "Z-axis absolute angle of camera"}
  outputs:
    - {name: roll, symbol: CamPhi, field: gcu_main.abs_roll, axis: y, sign: 1}
    - {name: pitch, symbol: CamThe, field: gcu_main.abs_pitch, axis: x, sign: -1}
    - {name: yaw, symbol: CamPsi, field: gcu_main.abs_yaw, axis: z, sign: 1, offset: 90, wrap: 360}
  formulas: ["AngleZ += 90;", "WARP(AngleZ, 360);", "CamPhi = +AngleY;", "CamThe = -AngleX;", "CamPsi = +AngleZ;"]
  assumptions:
    - "WARP is not defined by the document. It is read as reducing the angle into [0, 360), the range of the absolute yaw (GCU bytes 22-23, [0,36000))."
    - "The X/Y/Z-axis absolute angles are not fields of any frame: a GCU sends the result (bytes 18-23) and the X/Y/Z angles relative to the carrier (bytes 12-17). The conversion takes angles at the frames' resolution, 0.01 deg, and no range is applied to its results (the document gives none)."
    - "The Appendix 2 example cannot check the formulas: its absolute angles include the carrier's attitude, which a GCU packet does not carry."

gps_time:
  doc: "Appendix 6: GPS time and UTC conversion without leap seconds. The generated routines validate their input (see E-GPS-TIME-ROUTINES)."
  gps_epoch: [1980, 1, 6, 0, 0, 0]
  min_year: 1970
  max_year: 2099
  max_week: 32767
  seconds_per_week: 604800

# Appendix 8. The OCR turned the table's filled/open circles into many glyphs;
# `reading_rule` says how they were read, `ocr` keeps the glyphs of each cell
# (model order as `models`), and `inferred` names every cell that could not be
# read directly, with the reason. The full reasoning: spec/notes/appendix8-support-matrix.md.
support:
  rule: "Commands not listed in the table are supported by all models."
  reading_rule: >
    Every cell is one circle. Open circles (not supported) are rendered only as capital 'O' or the digit
    '0' (including two-character runs such as '0O' or 'O0' for one ring). Filled circles (supported) are
    every other circle-like glyph: lowercase 'o', '[', 'L', '®', '@', '6', '&', '¢', 'e', and filled-only
    runs such as '@€', '€6', '@6', '@86' (one blob split into pieces). Lowercase 'o' against
    capital 'O' is the key contrast: in the thermometry rows of tables 3 and 4 'o' sits exactly on the
    (T) models and 'O' on all the others. Ambiguous are non-circle glyphs ('g', 'S', 's', ':'), mixed
    tokens ('06'), and debris tokens that break the count ('|', ')', 'T', 'i', or an extra 'e'). Debris
    that is a label fragment or rule line is dropped. Table 2 was OCR'd from a rotated page: line k is
    model k, read from Ranging (first cell) up to Track (last cell), and its glyph runs are split under
    one rule: 'l' is debris; a token of open glyphs ('O', '0') is rings, an 'O' with an adjacent '0'
    ('O0', '0O') being one ring and every other open glyph a ring; a token of filled glyphs ('@€', '@6',
    '&6', '@86', '€6') is one blob; a token mixing both ('06', '0@') is one ambiguous cell. This gives
    17, 14, 17, 17, 17 and 17 cells for the 18 rows. A line with d cells too few lacks d rows, each lost
    into a neighbouring token, so row r shows one of the cells r-d .. r; a cell is read only if all of
    them have the same unambiguous class, and is inferred otherwise (spec/notes/appendix8-support-matrix.md).
  models: ["Z-6A", "Z-6C", "Z-8RB", "Z-8RC", "Z-9B_V3", "D-80AI", "D-90AI", "D-80Pro", "D-90Pro(TA)", "Z-1Pro", "Z-1Mini", "Z-2Mini", "D-125AI(T)", "D-90DE", "D-125AI(V)", "Z-9B_V4(T)", "Z-9B_V4(V)", "D-90Pro(VA)", "D-90Pro(T)", "D-90Pro(V)"]
  matrix:
    track:
      cells: "Y N Y N Y Y N N Y Y Y Y Y Y Y Y Y Y N N"
      ocr: ["o", "O", "®", "O", "[", "[", "O", "O", "o", "o", "o", "o", "®", "[", "[", "[", "[", "[", "O", "O"]
    osd_coordinate:
      cells: "N N N N N N N N Y Y Y Y Y N Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "O", "O", "O", "O", "o", "o", "o", "o", "[", "O", "[", "[", "o", "[", "[", "["]
    image_reverse:
      cells: "N N N N N N N N Y Y Y Y Y N Y Y Y Y Y Y"
      ocr: ["0O", "O", "O", "O", "O", "O", "O", "O", "¢/o", "e/o", "e/o", "&/o", "e", "0", "e", "e", "e", "e", "o", "s"]
      inferred:
        "D-90DE": "table 3: row label lost and 6 tokens 'e e 0 e e e' for 5 columns; taking the first 'e' as label debris puts '0' on D-90DE; if another 'e' is the extra one, '0' lands on D-125AI(V); D-90DE is the only N in the sibling rows OSD coord. and Time zone"
        "D-125AI(V)": "table 3: same 6-for-5 row; 'e' under the chosen alignment, '0' under the alternative; sibling rows OSD coord./Time zone are filled for D-125AI(V)"
        "D-90Pro(V)": "table 4: row 'T e o s' - 'T' taken as label debris; glyph 's' is ambiguous (not 'O'/'0'); OSD coord. and Time zone are filled for D-90Pro(V)"
    time_zone:
      cells: "N N N N N N N N Y Y Y Y Y N Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "O", "O", "06/O", "€6/O", "o/¢", "o/e", "o/e", "o/&", "o", "O", "[", "o", "o", "o", "[", "o"]
      inferred:
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '06' or 'O' depending on which; N: 3 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; the cell is the mixed token '06' in most placements; chose N as OSD coord. and Image reverse (added in the same revision) read N here - doubtful"
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '€6' or 'O' depending on which; N: 105 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; chose N as OSD coord. and Image reverse (added in the same revision) read N here and D-80AI has N - doubtful"
    zoom_to:
      cells: "Y Y Y Y Y Y Y Y Y Y N N Y Y Y Y Y Y Y Y"
      ocr: ["g", "®", "®", "®", "e", "o", "6/06", "@/€6/O", "&6/o", "O/o", "O/o", "O/o", "@", "S", "o", "o", "o", "e", ":", ":"]
      inferred:
        "Z-6A": "glyph 'g' (preceded by a stray '|', 7 tokens for 6 columns) is not one of the circle glyphs; every open circle in the table is 'O'/'0', so a non-O blob is read as filled; also Z-6A has Focus (filled 'o')"
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '6' or '06' depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; the Appendix-2 example packet shows this D-90AI's camera 1 at 29.9x, i.e. a zoom camera"
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '@' or '€6' or 'O' depending on which; Y: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
        "Z-1Pro": "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' (the first of the filled run 'o e o o' at the top of the line) depending on which; 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N, the 4 that put the lacking row in the filled run at the top give Y. Y, on evidence from outside the document: a real Z-1Pro (pod code 49) answered zoom to specified rate (0x25, GoGoGuard's zoom-set, 1x in vector gogoguard-zoom-to-1x) with success 0x00 and focus with fail 0x01 (crb12546/gogoguard_dog_end z1pro_focus_test/status.txt, commit b5b87fc15c67afcc0633c0a635afb90b36b222ca, lines 3-4; vectors gogoguard-z1pro-zoom-to-success and gogoguard-z1pro-focus-fail), so this firmware does report an unsupported camera command as failed; the Y placements leave every other Z-1Pro cell as read. Not proven: the pod was at 1.0x already (bytes 59-60 read 0A 00 before and after), so a pod that acknowledges a zoom it cannot do would give the same answer; no answer to another rate is logged"
        "Z-1Mini": "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' depending on which; N: 6 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-2Mini": "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or 'o' depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "D-90DE": "table 3: glyph 'S' is not a circle glyph (ambiguous); not 'O'/'0', and D-90DE has Focus (filled '[')"
        "D-90Pro(T)": "table 4: row 'i e : :' - 'i' is label debris; glyph ':' is ambiguous; D-90Pro(T) has Focus and Digital zoom (filled)"
        "D-90Pro(V)": "table 4: same row; glyph ':' is ambiguous; D-90Pro(V) has Focus and Digital zoom (filled)"
    focus:
      cells: "Y Y Y Y Y Y Y Y Y N N Y Y Y Y Y Y Y Y Y"
      ocr: ["o", "[", "[", "[", "o", "[", "@6/6", "O/@/€6", "6/&6", "O", "O", "@€/O", "®", "[", "o", "[", "[", "®", "[", "["]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@' or '€6' depending on which; Y: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
        "Z-2Mini": "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; Y: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
    palette:
      cells: "N N N N Y N Y N Y N N N Y N Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "L", "O", "@/@6", "0@/O/@/€6", "¢/6", "0O/O", "0O/O", "O/@€", "[", "O", "[", "[", "[", "o", "[", "["]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0@' or 'O' or '@' or '€6' depending on which; N: 140 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; D-80AI has no palette (table 1 'O')"
        "Z-2Mini": "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; N: 4 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; doubtful, PiP is filled"
    night_vision:
      cells: "Y Y Y Y Y Y Y Y Y N N N Y Y Y Y Y Y Y Y"
      ocr: ["o", "o", "[", "[", "[", "[", "0/@", "0O/0@/O/@/€6", "6/¢", "0/0O", "0/0O", "0O/O", "®", "o", "o", "[", "[", "®", "[", "["]
      inferred:
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '0' or '@' depending on which; Y: 5 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0O' or '0@' or 'O' or '@' or '€6' depending on which; Y: 0 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; kept Y because D-80AI (table 1) and every model outside the Z-1/Z-2 minis have night vision - doubtful, no such placement gives a filled glyph here"
    area_temp:
      cells: "N N N N N N N N Y N N N Y N N Y N N Y N"
      ocr: ["O", "O", "O", "O", "O", "O", "O0/0", "0/0O/0@/O/@", "6", "O0/0", "O0/0", "0O", "o", "O", "O", "o", "O", "O", "o", "O"]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '0' or '0O' or '0@' or 'O' or '@' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
    temp_alert:
      cells: "N N N N N N N N Y N N N Y N N Y N N Y N"
      ocr: ["O", "O", "O", "O", "O", "O", "O/O0", "O0/0/0O/0@/O", "6", "O/O0", "O/O0", "O/0O", "o", "O", "O", "o", "O", "O", "o", "O"]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O0' or '0' or '0O' or '0@' or 'O' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
    isotherm:
      cells: "N N N N N N N N Y N N N Y N N Y N N Y N"
      ocr: ["O", "O", "O", "O", "O", "O", "O", "O/O0/0/0O/0@", "6", "O", "O", "O", "o", "O", "O", "o", "O", "O", "o", "O"]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or 'O0' or '0' or '0O' or '0@' depending on which; N: 210 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
    spot_temp:
      cells: "N N N N N N N N Y N N N Y N N Y N N Y N"
      ocr: ["O", "O", "O", "O", "O", "O", "@6/O", "O/O0/0/0O", "6", "@€/O", "@€/O", "@86/O", "[", "O", "O", "o", "O", "O", "o", "O"]
      inferred:
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@6' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Pro": "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Mini": "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-2Mini": "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@86' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
    osd:
      cells: "N N N N N Y Y N Y Y Y Y Y Y Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "O", "[", "@/@6", "@€/O/O0/0", "6", "O/@€", "O/@€", "@/@86", "L", "[", "o", "o", "o", "L", "o", "o"]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is '@€' or 'O' or 'O0' or '0' depending on which; N: 209 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Pro": "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends 'OSD off' (0x73) at start-up, which fits Y"
        "Z-1Mini": "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK sends 'OSD off' (0x73) at start-up, which fits Y"
    pip:
      cells: "N N N N Y Y Y N Y N N Y Y Y Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "o", "o", "O/@", "O/@€/O0", "6", "@€/O", "@€/O", "@", "o", "[", "[", "[", "[", "[", "o", "o"]
      inferred:
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '@' depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' or 'O0' depending on which; N: 202 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Pro": "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Mini": "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '@€' or 'O' depending on which; N: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
    detection:
      cells: "N N N N N N N N Y Y Y Y Y N Y Y Y Y N N"
      ocr: ["O", "O", "O", "O", "O", "O", "O", "O/@€", "6", "O0/@€", "O0/@€", "O0/@", "o", "O", "[", "o", "L", "o", "O", "O"]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; N: 184 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "Z-1Pro": "table 2 line 4 (seed line 1702): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y"
        "Z-1Mini": "table 2 line 5 (seed line 1704): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@€' depending on which; Y: 10 of the 10 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y; a public Z-1Mini SDK switches target detection (0x75) off at start-up, which fits Y"
        "Z-2Mini": "table 2 line 6 (seed line 1706): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O0' or '@' depending on which; Y: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
    digital_zoom:
      cells: "N N N N N N N N Y N N N Y N Y Y Y Y Y Y"
      ocr: ["O", "O", "O", "O", "O", "O", "O", "O/@€", "O/6", "O/O0", "O/O0", "O/O0", "[", "O", "[", "[", "[", "o", "[", "["]
      inferred:
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; N: 150 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N"
        "D-90Pro(TA)": "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is 'O' or '6' depending on which; Y: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give Y; D-90Pro(VA/T/V) have Digital zoom filled in table 4"
        "D-90DE": "table 3: 6 tokens '[ ) O [ [ [' for 5 columns; dropping ')' as debris (or as the right half of the first '[') gives 'O' here; if ')' is D-90DE's cell the 'O' shifts to D-125AI(V); D-90DE lacks the other late-added features (OSD coord., Image reverse, Time zone, Detection)"
        "D-125AI(V)": "table 3: same 6-for-5 row; '[' under the chosen alignment, 'O' under the alternative; D-125AI(T) has Y and D-125AI(V) has focus/zoom"
    lighting:
      cells: "N N N N Y Y N Y N N N N N N N Y Y N N N"
      ocr: ["O", "O", "O", "O", "[", "L", "®/O", "O/@€", "®/O", "O", "O", "O", "O", "O", "O", "[", "[", "O", "O", "O"]
      inferred:
        "D-90AI": "table 2 line 1 (seed line 1696): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '®' or 'O' depending on which; N: 8 of the 8 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give N; '®' only if Ranging is the lacking row"
        "D-80Pro": "table 2 line 2 (seed line 1698): 14 cells under the reading rule for 18 rows, so the line lacks 4 rows and this cell is 'O' or '@€' depending on which; Y: 115 of the 210 placements that keep each lacking row inside a run of same-class glyphs and the thermometry rows open (not a (T) model) give Y"
        "D-90Pro(TA)": "table 2 line 3 (seed line 1700): 17 cells under the reading rule for 18 rows, so the line lacks 1 row and this cell is '®' or 'O' depending on which; N: 15 of the 16 placements that keep each lacking row inside a run of same-class glyphs give N; D-90Pro(VA/T/V) read Lighting 'O O O' in table 4"
    ranging:
      cells: "N N Y Y Y N Y N Y N N N Y Y Y Y Y Y Y Y"
      ocr: ["O", "O", "[", "[", "[", "O", "®", "O", "®", "O", "O", "O", "[", "[", "o", "[", "[", "o", "o", "["]

errata:
  # kind: wire       - the bytes on the wire depend on the choice
  #       semantic   - the raw bytes are certain; their meaning (scale, enum) depends on the choice
  #       document   - a typo or a caption that does not change what codecs do
  - id: E-CARRIER-VELOCITY-RESOLUTION
    kind: semantic
    title: "Carrier velocity resolution: 0.1 m/s (table) or 0.01 m/s (Appendix 1)"
    readings:
      - {source: "Main data frame from host, bytes 24-29 (seed lines 273-276)", says: "S16, resolution 0.1 m/s, stated for each of the three axes"}
      - {source: "Appendix 1, bytes 24-29 (seed lines 1015-1022)", says: "21.123 m/s -> 2112 (40 08), -21.123 m/s -> -2112 (C0 F7): resolution 0.01 m/s"}
      - {source: "ArduPilot libraries/AP_Mount/AP_Mount_XFRobot.cpp (commits 00f02a67266abf4a5ac287a22ea9a98fdb38561f and d420971136c6db2430273e91d117ad8c9044bcee), outside the document", says: "sends velocity_ef * 10 (decimetres per second, the table's 0.1 m/s) under the comment 'ToDo: check scale (cm/s or decimeter/s)'; vector ardupilot-angle-control-ins"}
      - {source: "cmeng3952/gimbal_control include/gimbal/gcu_packet_builder.hpp (commit c19e5054e72908815226a0086d3c10b467b39792), outside the document", says: "writes every carrier value as float * 100 into an int16, velocities included: 5 m/s goes out as 500 (centimetres per second, Appendix 1's 0.01 m/s); vector cmeng3952-angle-with-aircraft"}
      - {source: "cybird-robotics/cybflight crates/drivers/src/gimbal.rs and crates/cybflight/src/gimbal.rs (commit 2b0abbf3c008d441182a83fcc257fb683f9d8f9d), outside the document", says: "CarrierIns carries the velocity in 0.01 m/s and the task maps m/s * 100 into it (Appendix 1's reading); vectors cybflight-euler-unit-test and cybflight-euler-tracking"}
    evidence: "The Appendix 1 packet is CRC-valid, so the raw 2112 is certain; its caption's 21.123 m/s is not covered by the CRC. For 0.1 m/s: the table states it for all three axes, and ArduPilot, the most widely deployed host, sends it. For 0.01 m/s: the example is the only worked case, and Appendix 1 truncates every value at a deliberate resolution (angles at 0.01 deg, accelerations 1.123 m/s^2 -> 112 at 0.01, relative height and altitude at 1 mm), so a 0.01 reading of the velocity rows is consistent with how the example was made; the caption may also have been copied from the acceleration rows; two hosts (cmeng3952's C++ and cybflight's no_std Rust) send centimetres per second. The hosts are not independent confirmations of either reading: ArduPilot's author marks the scale as unchecked, cmeng3952 scales every carrier value by 100 alike (yaw and accelerations too), and none of the three, in the files read, records how a pod behaved with the velocities it sent. No capture of a real pod settles it."
    resolution: "Raw values are unaffected. The engineering accessors use 0.1 m/s (the table). The Appendix 1 vector records the caption's claim as a doc_claim."
    affects: [host_main.carrier_vel_north, host_main.carrier_vel_east, host_main.carrier_vel_up]
  - id: E-CAMERA-YAW-SIGNED
    kind: semantic
    title: "Camera absolute yaw (GCU bytes 22-23): U16 [0, 36000) in the table, a signed value from real pods"
    readings:
      - {source: "Main data frame from GCU, bytes 22-23 (seed line 346)", says: "'Absolute yaw angle of camera U16. [0,36000)': unsigned, 0.01 deg (the resolution of the frame's angles), 0 to 359.99 deg"}
      - {source: "Appendix 4 (seed lines 1156-1158) and Appendix 2 (seed line 1083)", says: "'AngleZ +=90; WARP (AngleZ , 360);' before CamPsi (bytes 22-23) is taken from AngleZ; the only example, 47 18, is 6215 = 62.15 deg, which is the same under both readings"}
      - {source: "A real Z-1Pro, logged by crb12546/gogoguard_dog_end (z1pro_rear_limit_test/status.txt, commit b5b87fc15c67afcc0633c0a635afb90b36b222ca, line 4; vector gogoguard-z1pro-null-signed-yaw), outside the document", says: "a CRC-valid answer (version byte 2, pod code 49) with bytes 22-23 = 60 C9 = 51552 after an angle control to yaw 140 deg (relative Z angle 138.96 deg): 515.52 deg read as U16, -139.84 deg read as S16; the other five Z-1Pro vectors carry 4287-8335, inside [0, 36000)"}
      - {source: "AbdullahRaoo/skyresq ros2_ws/src/drone_vision/docs/GIMBAL_PROTOCOL_NOTES.md (commit d9c11ab6914880a77cbc9a5180980072c81f681b), outside the document", says: "bench notes on a real Z-1 Mini: 'a -30 deg yaw came back as 0xF43C, which as uint16 = 62524 (out of the documented range)'; their parser reads bytes 18-23 as int16 since. 0xF43C read as S16 is -3012 = -30.12 deg (the notes write -3036); the packet itself is not published"}
    evidence: "For U16 [0, 36000): the table states the type and the range, Appendix 4 wraps the yaw into 360 deg before it is sent (WARP is not defined, see attitude.assumptions), the carrier's yaw in the host frame has the same U16 [0, 36000) (seed lines 264-266), and the one example fits. For a signed value: two real pods of two models send values above 36000 that are angles of the expected size only when read as S16 (-139.84 and -30.12 deg; 515.52 and 625.24 deg as U16 are no yaw in [0, 360)); the frame's other angles (bytes 12-21) are S16. What is certain is that these pods' firmware does not keep the value in [0, 36000). Whether -139.84 deg is the camera's heading is not shown: GoGoGuard sends no carrier INS, and its log has no reference heading. The Z-1 Mini report is a note beside a commanded angle, not a logged packet. Both readings give the same bytes for 0 to 327.67 deg."
    resolution: "The field stays U16 in the spec (a wire-type change would alter every released digest and the bytes do not depend on it): decoders accept every value 0-65535 and re-encode it unchanged, range_violations() names a value above 35999 and encode(strict=True) rejects it. The engineering accessors (abs_yaw_deg in Python and Rust; the C codec carries the raw value only) give raw * 0.01 of the unsigned value, 515.52 deg for 51552; no signed accessor is generated. A host that talks to these pods reads raw >= 32768 as raw - 65536 (S16) and may reduce the result into [0, 360): 51552 -> -139.84 deg -> 220.16 deg. Reducing 515.52 modulo 360 (155.52 deg) is not the pods' meaning. The virtual GCU sends the table's reading, [0, 36000)."
    affects: [gcu_main.abs_yaw]
  - id: E-CAMERA-ANGULAR-VELOCITY-RESOLUTION
    kind: semantic
    title: "Camera angular velocity resolution: 0.01 deg/s (table) or 0.1 deg/s (Appendix 2)"
    readings:
      - {source: "Main data frame from GCU, bytes 24-29", says: "S16, resolution 0.01 deg/s"}
      - {source: "Appendix 2, bytes 24-29", says: "FF FF = -0.1 deg/s, 01 00 = 0.1 deg/s, FE FF = -0.2 deg/s: resolution 0.1 deg/s"}
    evidence: "Raw values -1, 1, -2 are CRC-verified. The table states 0.01 deg/s for all three axes; every angle in the same frame uses 0.01."
    resolution: "The accessors use 0.01 deg/s (the table); the Appendix 2 vector records the caption as a doc_claim."
    affects: [gcu_main.ang_vel_x, gcu_main.ang_vel_y, gcu_main.ang_vel_z]
  - id: E-POD-STATUS-BYTE-ORDER
    kind: semantic
    title: "Appendix 2 parses pod status bytes 01 80 big-endian"
    readings:
      - {source: "Packet structure (seed line 229)", says: "This protocol uses little-endian byte order (except CRC): bytes 01 80 are 0x8001 = tracking success (B0) + reserved B15"}
      - {source: "Appendix 2, bytes 6-7 (seed lines 1072-1075)", says: "01 80 = 0000 0001 1000 0000 = 'Ranging on. Range and target coordinate valid' (0x0180, B8 + B7)"}
      - {source: "Appendix 2, bytes 5 and 43-58 (seed lines 1071, 1101-1104)", says: "pod operating mode 0x12, head follow; distance from target 06 17 00 00 = 589.4 m; target longitude 170.9175332 deg, latitude 38.0300822 deg, altitude 41.123 m"}
    evidence: "The packet is CRC-valid with bytes 01 80 at offsets 6-7. For little-endian: the document's general rule, and every other multi-byte field of the same example decodes correctly little-endian (0C FE = -500, F4 01 = 500, 06 17 00 00 = 589.4 m). For the example's big-endian reading: the same packet's sub frame reports a ranging result, distance 589.4 m (positive, so not the '-1 m or 0 m' invalid value) and a target position (170.9175332 deg, 38.0300822 deg, 41.123 m), which is what 'ranging on, range and target coordinate valid' announces; under little-endian the same packet says ranging off and range invalid beside a valid range, reports tracking success in head-follow mode (byte 5 = 0x12) and sets reserved bit B15. The semantic evidence favours the example's reading; the byte-order rule favours little-endian. No capture of a real pod is in hand."
    resolution: "Little-endian, as the document's general rule: the example decodes as 0x8001. The example's reading is recorded as a doc_claim; a pod that really sends 80 01 for ranging-on decodes as intended, and one that sends 01 80 for it would show up as tracking success + B15."
    affects: [gcu_main.pod_status]
  - id: E-OSD-PARAM-MEANING
    kind: semantic
    title: "OSD command 0x73: which TT value turns the OSD on"
    readings:
      - {source: "Command table, OSD 0x73", says: "TT: 0x00 - OSD display; 0x01 - OSD undisplay"}
      - {source: "Appendix 5, 'OSD on' / 'OSD off'", says: "'OSD on' carries 73 01 (CRC B8 60), 'OSD off' carries 73 00 (CRC A8 41)"}
    evidence: "Both examples are CRC-valid. The GCU camera status bit B13 reads 1 = OSD on, and every other on/off command of this document (0x75, 0x76, night vision, thermometry) uses 0x01 = on."
    resolution: "0x01 = on, 0x00 = off (the examples). The parameter is the on_off enum."
    affects: [commands.osd]
  - id: E-ISOTHERM-ORDER
    kind: wire
    title: "Isotherm order code: 0x02 (table) or 0x32 (Appendix 5)"
    readings:
      - {source: "Command table, Isotherm", says: "order 0x02"}
      - {source: "Appendix 5, 'Isotherm on' / 'Isotherm off'", says: "order byte 0x32 (CRC 6F FA, C5 AB)"}
    evidence: "0x02 is not free in meaning (the parameter's leading byte is 0x02, and 0x02 sits in the pod-function range next to calibration 0x01 and neutral 0x03), the thermometry orders run 0x30, 0x31, _, 0x33, and both examples are CRC-valid with 0x32."
    resolution: "0x32."
    affects: [commands.isotherm]
  - id: E-GNSS-TIME-UNIT
    kind: semantic
    title: "Host sub frame bytes 51-54: 'GNSS microsecond' holds milliseconds"
    readings:
      - {source: "Sub data frame from host, bytes 51-54", says: "GNSS microsecond, U32"}
      - {source: "Appendix 1 and Appendix 6", says: "352718000 with week 2278; time2gps returns uint32_t *msec = (t % 604800) * 1000"}
    evidence: "A week has 604.8e9 microseconds, which does not fit a U32; 604.8e6 milliseconds does. The document's own time2gps produces milliseconds of the week for this pair of fields."
    resolution: "Milliseconds of the GPS week, range [0, 604799999]; the field is named gnss_time_ms."
    affects: [host_sub.gnss_time_ms]
  - id: E-RELATIVE-HEIGHT-CAPTION
    kind: document
    title: "Appendix 1 relative height: 112.12 m captioned, 12120 (12.12 m) sent"
    readings:
      - {source: "Sub data frame from host, bytes 57-60", says: "S32, resolution 1 mm"}
      - {source: "Appendix 1", says: "112.12 m -> 12120 -> 58 2F 00 00"}
    evidence: "The bytes (CRC-valid) hold 12120 = 12.12 m at 1 mm. 112.12 m would be 112120 (F8 B5 01 00)."
    resolution: "1 mm, as the table: the caption is wrong (most likely a stray leading 1)."
    affects: [host_sub.relative_height]
  - id: E-A2-HEADER-ROW
    kind: document
    title: "Appendix 2 table shows A8 as byte 0 of a GCU packet"
    readings:
      - {source: "Packet structure from GCU", says: "header 0x8A 0x5E"}
      - {source: "Appendix 2 table", says: "byte 0 'A8 / 0xA8', byte 1 '5E'"}
    evidence: "The complete Appendix 2 packet starts 8A 5E and is CRC-valid."
    resolution: "0x8A 0x5E."
    affects: [packet.directions.gcu.header]
  - id: E-A2-LATITUDE-BYTES
    kind: document
    title: "Appendix 2 labels the target latitude bytes 51~55"
    readings:
      - {source: "Sub data frame from GCU", says: "latitude of target, bytes 51-54, S32"}
      - {source: "Appendix 2", says: "51~55 Latitude of target"}
    evidence: "Altitude starts at 55 in both places; an S32 is four bytes."
    resolution: "Bytes 51-54."
    affects: [gcu_sub.target_lat]
  - id: E-VERSION-SCALE
    kind: semantic
    title: "Hardware/firmware version bytes: the table gives only U8"
    readings:
      - {source: "Sub data frame from GCU, bytes 38-39", says: "U8, no resolution"}
      - {source: "Appendix 2", says: "1F -> 3.1, 32 -> 5.0"}
    evidence: "0x1F = 31 and 0x32 = 50: the example reads the byte as tenths."
    resolution: "Raw U8; the accessors give raw * 0.1 (the example)."
    affects: [gcu_sub.hw_version, gcu_sub.fw_version]
  - id: E-DISTANCE-INVALID-VALUE
    kind: semantic
    title: "Distance from target: '-1 m or 0 m represents invalid measurement'"
    readings:
      - {source: "Sub data frame from GCU, bytes 43-46", says: "S32, resolution 0.1 m; -1 m or 0 m is invalid"}
    evidence: "-1 m is raw -10 at the stated resolution, but a firmware writing -1 as a sentinel would send raw -1 (-0.1 m). The document has no example."
    resolution: "Raw values are kept. The Python accessor target_distance_valid treats any raw value <= 0 as invalid, which covers both readings."
    affects: [gcu_sub.target_distance]
  - id: E-TEMP-ALERT-TT-TEXT
    kind: document
    title: "Temperature alert 0x31: TT described as area temperature measurement"
    readings:
      - {source: "Command table, Temperature alert", says: "TT: 0x00 - area temperature measurement off; 0x01 - on"}
    evidence: "The text is copied from the area temperature row; the examples 'Temperature alert on/off' carry TT 01/00."
    resolution: "TT switches the temperature alert off (0x00) or on (0x01)."
    affects: [commands.temp_alert]
  - id: E-SHUTTER-RECORD-PARAM
    kind: wire
    title: "Shutter 0x20 and record 0x21: the parameter cell is illegible (camera mask KK, or a constant / start-stop byte)"
    readings:
      - {source: "Command table, camera function (seed lines 696-698, OCR)", says: "Shutter '020 o1 Duccess 000'; record 'st ooy oy 0N': a one-byte parameter, success 0x00, and a fail state that ends in 'N' (read as NN)"}
      - {source: "Command table, zoom rows beside them (seed lines 700-711)", says: "zoom in 0x22, zoom out 0x23, zoom stop 0x24 take KK and fail with NN; 'The KK/NN(U8) is ordinal of operation triggered/failed cameras' follows the block that holds shutter and record"}
      - {source: "Revision history V0.1 (seed lines 69-70)", says: "'Modify parameters of shutter, record, focus, palette and Night vision command': the parameters of 0x20 and 0x21 were changed once, without saying to what"}
      - {source: "Appendix 5, 'Shutter' and 'Start/stop recording' (seed lines 1321-1330)", says: "parameter 0x01 (CRC 5B 6C, 68 5D), the same byte as 'Camera 1 continuously zooms in' (22 01)"}
      - {source: "Appendix 2 (seed line 1119)", says: "GCU answer 20 00 = shutter success"}
      - {source: "ArduPilot libraries/AP_Mount/AP_Mount_XFRobot.cpp (commit 00f02a67266abf4a5ac287a22ea9a98fdb38561f), outside the document", says: "take_picture sends 20 01; record_video sends 21 01 to start and 21 00 to stop (uint8_t(start_recording)), and reads execution state 0x00 as done, anything else as failed"}
    evidence: "For a camera mask: the fail state reads as NN, and NN is defined only together with KK, in the note that closes this block of rows; the zoom rows beside them take KK; every example carries 0x01, which is camera 1 under the mask reading and is exactly the zoom examples' byte; the V0.1 history says these parameters changed, which fits a byte that became a mask. For a constant 0x01 or an on/off (start/stop) byte: the examples alone fit a constant; the record title 'Start/stop recording' and ArduPilot's 21 00 (stop) fit a start/stop byte, but ArduPilot's code is not the document and its author may have read the title. No reading is visible in the table cell, and no capture of a pod answering 21 00 is in hand. Both readings give the same bytes for every example (0x01)."
    resolution: "The camera mask (KK), as zoom_in's: a u8 parameter 'cameras' whose every value decodes (0x00 included) and re-encodes unchanged, success 0x00, any non-zero state the NN failed-camera mask. ArduPilot's stop-recording packet (21 00) therefore decodes as record with an empty camera mask; what a real pod does with it (stop, toggle, or fail) is not documented. Before this correction the codecs read a constant 0x01 and rejected 21 00 as bad_params."
    affects: [commands.shutter, commands.record]
  - id: E-ANGULAR-RATE-CAPTION
    kind: semantic
    title: "Appendix 5 'Head lock (relative angular velocity +10 deg/s)' sends 1000 in the yaw bytes"
    readings:
      - {source: "Main data frame from host, bytes 5-10", says: "desired angular velocity: [-1500, 1500], resolution 0.1 deg/s divided by the current main screen's zoom rate"}
      - {source: "Appendix 5, Head lock (+10 deg/s)", says: "yaw control E8 03 = 1000 (CRC DE 79) captioned +10 deg/s"}
    evidence: "At the stated resolution 1000 is 100 deg/s at 1x zoom and 10 deg/s only at 10x; the same bytes are captioned 'Yaw control ... 1000' elsewhere in Appendix 5. The caption also names no axis."
    resolution: "The table's resolution (0.1 deg/s / zoom) is kept; the raw value 1000 is what the vectors check."
    affects: [host_main.yaw_control, control_values.angular_velocity]
  - id: E-GPS-TIME-ROUTINES
    kind: semantic
    title: "Appendix 6 GPS-time routines: undefined and silently wrong cases"
    readings:
      - {source: "Appendix 6 epoch2time (seed lines 1528-1550)", says: "returns 0 for a year outside 1970-2099 or a month outside 1-12 (indistinguishable from 1970-01-01 00:00:00); does not check day, hour, minute or second, so 2023-02-30 silently becomes 2023-03-02; 'uint16_t days' is computed as ...+day-2, so day 0 of January 1970 gives -1, stored as days = 65535 (a time in 2149); floor() of an integer second"}
      - {source: "Appendix 6 gpst2time (seed lines 1552-1563)", says: "int16_t week, uint32_t sec; 'if (sec < -1E9 || 1E9 < sec) sec = 0.0' (the first test can never be true for an unsigned value, a second above 1E9 is silently replaced by 0); in 't += 86400 * 7 * week + sec' the product is an int, which overflows (undefined behaviour) for week > 3550, and int + uint32_t is computed as a 32-bit unsigned value, so the sum wraps modulo 2^32 before it is added to the uint64_t t: a negative week adds about 2^32 seconds instead of going back, and week >= 7102 (week 7101 with sec >= 282496) wraps; sec is in seconds"}
      - {source: "Appendix 6 time2gps (seed lines 1565-1576)", says: "t = time - gpst0 wraps for a time before the GPS epoch; *week = t / 604800 is silently truncated into int16_t; *msec = (t % 604800) * 1000 gives milliseconds, the unit of host bytes 51-54 (E-GNSS-TIME-UNIT), while gpst2time takes seconds, so the packet's value cannot be passed back to gpst2time unchanged; always returns 1"}
    evidence: "Read off the C code as printed, with C's usual arithmetic conversions for a 32-bit int."
    resolution: "Generated routines compute with exact integers and report invalid input instead: epoch2time accepts 1970 <= year <= 2099, month 1-12, day 1..days-in-month, hour 0-23, minute 0-59, second 0-59; gpst2time takes seconds of the week and accepts 0 <= week <= 32767 and 0 <= sec <= 604799; time2gps returns milliseconds of the week and accepts times from the GPS epoch up to the end of week 32767. Valid inputs give exactly the document's results."
    affects: [gps_time]
  - id: E-UDP-PORT-ROLES
    kind: document
    title: "UDP ports: which side sends from and listens on 2337 and 2338"
    readings:
      - {source: "Network Configuration (seed lines 186-189)", says: "'UDP mode: The source port is 2337 and the default destination is the LAN broadcast address. The target port is 2338.'"}
      - {source: "Reading A, the GCU's own settings", says: "The section configures the GCU (the TCP sentence after it speaks of 'the opposite end' and 'the same as GCU', i.e. from the GCU's side): the GCU uses 2337 as its own port, receiving on it and sending from it, and sends its packets to port 2338 of the broadcast address. A host binds 2338 and sends to GCU:2337."}
      - {source: "Reading B, the host's settings", says: "The host sends from port 2337 to port 2338 (of the broadcast address); the GCU listens on 2338 and answers from 2338 to the host's port 2337."}
      - {source: "Reading C, the GCU's settings with the GCU listening on the target port", says: "The GCU sends from 2337 to port 2338 of the broadcast address, as under A, but listens on 2338, which the document does not exclude (it names no port the GCU receives on): a host sends to GCU:2338 and receives on 2338."}
      - {source: "cmeng3952/gimbal_control include/gimbal/z2mini_controller_v2.hpp (commit c19e5054e72908815226a0086d3c10b467b39792), outside the document", says: "Z2MiniControllerV2 binds local port 2338 and sends to the pod's port 2337 (Reading A's host side); the files read do not say whether it was run against a real pod"}
      - {source: "ArduPilot wiki, common/source/docs/common-xfrobot-gimbal.rst (ArduPilot/ardupilot_wiki, commits 169d35c3230635849a630539509fd92e370089a0 and da016a00499f225ee7f76e3cd2ae9c906dd8029a), outside the document", says: "Ethernet set-up: NET_P1_TYPE = 1 (UDP client) to the gimbal's IP address and NET_P1_PORT = 2338, 'port that gimbals listens for commands on'. ArduPilot's UDP client connect()s its socket to that address and port and sends from an ephemeral port (ArduPilot/ardupilot libraries/AP_Networking/AP_Networking_port.cpp, commit 4904d53f6c88649e5838d14c085606d89713b1a5, udp_client_loop)"}
      - {source: "ArduPilot/ardupilot_wiki pull request 6963, 'Common: XFRobot connection over ethernet should use TCP' (rmackay9, 2025-07-01), outside the document", says: "'Upon further testing I found that the UDP connection was not completely working but TCP does work'; the page is changed to recommend TCP"}
    evidence: "For A: a device's network section describes the device; a 'default destination' that is the LAN broadcast address is a device setting (a host addresses one GCU); the sentence on TCP in the same section is written from the GCU's side; cmeng3952's host follows A. For B: the words 'source port' and 'target port' alone do not name the side, and a broadcasting host needs no GCU address; ArduPilot's wiki says the gimbal listens on 2338. The one report from a real pod, ArduPilot's, fits B and C better than A, but weakly. With ArduPilot set up as its wiki said (a connected UDP client sending to the gimbal's port 2338), A predicts that nothing listens on 2338, so that nothing works at all. B and C predict that the gimbal receives the commands and sends its answers from another port (B: to port 2337) or to another port (C: from 2337 to 2338) than the socket is connected to, so that the socket never sees them: ArduPilot then never marks the mount healthy (it needs an answer within 1 s), and since it sends camera commands only while the mount is healthy, the gimbal would follow the angles but take no camera command. 'Not completely working' fits that better than nothing working. The report names no symptom and is not a capture. No capture of a real pod is in hand, and the document has none."
    resolution: "Reading A, which the document's wording supports best; the outside evidence is split (cmeng3952 follows A; ArduPilot's wiki and its maintainer's report lean to B or C) and settles nothing. The spec keeps transport.udp.source_port 2337 (the GCU's own port) and destination_port 2338 (the port the GCU sends to). The codecs do not depend on it; the dissector registers both ports. The virtual GCU models A by default and can be set to the other readings (B: --udp-port 2338 --udp-host-port 2337; C: --udp-port 2338 --udp-source-port 2337), and its --udp-reply source answers to the source port of the packet it received, so that hosts with a connected socket can be tested."
    affects: [transport.udp]
  - id: E-CRC-LENGTH-TYPE
    kind: document
    title: "CalculateCrc16 takes uint8_t len"
    readings:
      - {source: "CRC function", says: "uint16_t CalculateCrc16(uint8_t *ptr, uint8_t len)"}
    evidence: "A length over 255 cannot be passed. Every packet this revision defines is at most 84 bytes, so the document's routine works for it."
    resolution: "The generated CRC takes any length; packet.max_length (257) is the longest packet the document's routine could check."
    affects: [crc]
  - id: E-APPENDIX-NUMBERING
    kind: document
    title: "Appendix numbers in the revision history and the frame tables do not match the document"
    readings:
      - {source: "Revision history V2.0.2", says: "appendix 2: carrier coordinate system; appendix 3: camera coordinate system; appendix 5: GPS time"}
      - {source: "Document body (V2.0.6)", says: "Appendix 2: GCU example; 3: carrier coordinate system; 4: camera coordinate system and rotate order; 5: example packets; 6: GPS time; 7: pod codes; 8: supported commands."}
      - {source: "Main data frame from host, bytes 12-17 (seed line 262)", says: "the carrier coordinate system 'as per Appendix 2' (Appendix 3 in V2.0.6)"}
      - {source: "Main data frame from GCU, bytes 12-17 and 24-29 (seed lines 338-339 and 349-352)", says: "the camera coordinate system and rotate order 'as per Appendix 3' (Appendix 4 in V2.0.6; Appendix 3 is the carrier's)"}
    evidence: "V2.0.5 inserted the GCU example as Appendix 2 and renumbered the rest; the frame tables kept the V2.0.2 numbers."
    resolution: "This spec cites the V2.0.6 numbering: the carrier coordinate system is Appendix 3, the camera coordinate system and rotate order Appendix 4."
    affects: [host_main.carrier_roll, gcu_main.rel_angle_x, gcu_main.ang_vel_x]
  - id: E-GAZE-GUIDE-CONTROL-VALUES
    kind: semantic
    title: "Gaze 0x15 (geo-coordinates guide) lists no control values; the spec's are copied from 0x16"
    readings:
      - {source: "Command table, Gaze (geo-coordinates guide) 0x15 (seed lines 536-571)", says: "no 'Control values:' list; 'The pod constantly aims the target geo-coordinate point when the control values are 0 or invalid' and 'The pod will switch to Gaze (geo-target lock) if the control values are valid and not 0'"}
      - {source: "Command table, Gaze (geo-target lock) 0x16 (seed lines 574-596)", says: "Control values: Roll - Invalid; Pitch - Desired angular velocity; Yaw - Desired angular velocity"}
    evidence: "0x15 only says what 0 or invalid values do and that valid non-zero values switch the pod to 0x16, whose control values are angular velocities. What a non-zero roll value does under 0x15, or how pitch and yaw are scaled before the switch, is not written."
    resolution: "The spec gives 0x15 the control-value meanings of 0x16 (roll invalid, pitch and yaw angular velocity), the mode the pod switches to when they are non-zero; this is an inference, not the document's text."
    affects: [commands.gaze_guide]
  - id: E-ROLL-CONTROL-MODES
    kind: document
    title: "Roll control 'only works in FPV mode and Euler angle control mode': FPV is the old name of 0x10"
    readings:
      - {source: "Main data frame from host, bytes 5-6 (seed lines 239-243)", says: "Roll control value, only works in FPV mode and Euler angle control mode and is invalid in other modes"}
      - {source: "Command table (seed lines 493-498, 514-520, 670-684)", says: "angle control 0x10: roll = desired Euler angle; Euler angle control 0x14: roll = desired Euler angle; FPV 0x1C: the control values are desired relative angles (roll included)"}
      - {source: "Revision history V2.0.5 2.1 and V2.0.6 1.1", says: "FPV (0x10) was renamed angle control 1 in V2.0.5 and angle control in V2.0.6; the new angle control 2 (0x1C) was renamed FPV in V2.0.6"}
    evidence: "The host-table sentence dates from when 'FPV' named 0x10; since V2.0.6 'FPV' names 0x1C, which also uses roll. Read with today's names the sentence drops 0x10 (whose roll is a desired Euler angle in the command table) and means 0x1C only by accident."
    resolution: "The command table decides per mode (control_values of each command): roll is used by angle control 0x10, Euler angle control 0x14 and FPV 0x1C, and invalid in the other modes. Codecs carry the raw value in every mode."
    affects: [host_main.roll_control]
  - id: E-ROLL-PITCH-RANGES
    kind: document
    title: "Roll and pitch ranges are swapped between the carrier and the camera tables"
    readings:
      - {source: "Main data frame from host, bytes 12-15 (seed lines 257-260)", says: "carrier roll S16 [-18000,18000), carrier pitch S16 [-9000,9000]"}
      - {source: "Main data frame from GCU, bytes 18-21 (seed lines 343-344)", says: "camera roll S16 [-9000,9000], camera pitch S16 [-18000,18000)"}
    evidence: "Both tables define Euler angles, of the carrier and of the camera, with the roll and pitch ranges exchanged. The carrier's is the usual Z-Y-X convention (pitch within +-90 deg); the camera's may follow from Appendix 4, which maps the camera's Y-axis angle to roll and its X-axis angle to pitch, or may be a transposition. No example exceeds +-90 deg on either axis."
    resolution: "Each field keeps its own table's range. Frame ranges are documentation: decoders accept any value the type holds, strict encoding and range_violations() use the table's range."
    affects: [host_main.carrier_roll, host_main.carrier_pitch, gcu_main.abs_roll, gcu_main.abs_pitch]
  - id: E-NEUTRAL-ORTHOVIEW-ORDER
    kind: wire
    title: "Neutral and orthoview: the order cells are illegible; the orders come from the examples"
    readings:
      - {source: "Command table, Neutral (seed line 488)", says: "'Neutral s -': the order cell is not legible"}
      - {source: "Command table, Orthoview (seed line 511)", says: "'Dtz illg': neither the name nor the order cell is legible"}
      - {source: "Appendix 5, 'Neutral' and 'Orthoview (control values invalid)' (seed lines 1191-1196, 1260-1264)", says: "order 0x03 (CRC CD ?0, OCR 'CDT0') and order 0x13 (CRC DF 41)"}
      - {source: "Pod operating mode (GCU byte 5, seed line 315)", says: "0x13 - Orthoview"}
    evidence: "Both example packets are CRC-valid with these order bytes (the neutral CRC's low byte is OCR'd 'T0' and fixed by the CRC search). 0x13 is also the orthoview mode code, and every other mode command's order equals its mode code; 0x03 rests on the example alone, and fits between calibration 0x01 and the mode orders 0x10-0x1C."
    resolution: "Neutral 0x03, orthoview 0x13 (the examples)."
    affects: [commands.neutral, commands.orthoview]
  - id: E-SUB-REQUEST-ZERO
    kind: document
    title: "Ten examples request sub frame 0x00, which the document does not define"
    readings:
      - {source: "Main data frame from host, byte 30 (seed line 279)", says: "request code of sub frame: the header of the requested sub data frame from the GCU; the only sub frame defined has header 0x01"}
      - {source: "Sub data frame from GCU (seed line 460)", says: "Byte 37~68 are all 0x00 while an illegal sub frame header is requested"}
      - {source: "Appendix 5", says: "byte 30 = 0x00 in ten CRC-valid examples: the three angle control examples (control values invalid, and two with Euler angles), the two Euler angle control examples (control values invalid, and roll 0 / pitch -45 / yaw 0), the three 'zoom to specified rate' examples (1.0x, 5.5x, 60.3x; the 'ratio 5000' one has 0x01), 'OSD on' and 'OSD off'; every other host example, Appendix 1's included, has 0x01"}
    evidence: "The document defines no sub frame with header 0x00; under its rule 0x00 is an illegal header, which makes the GCU answer with bytes 37-68 all 0x00. The examples may mean 'no sub frame wanted' or may be inconsistently made."
    resolution: "0x00 is the open enum value sub_request.none (no sub frame requested): codecs accept it, and the virtual GCU answers it with an all-zero sub frame, as for any illegal header."
    affects: [host_main.sub_request]
  - id: E-THERMOMETRY-EXAMPLE-SUBFRAME
    kind: document
    title: "Thermometry examples carry sub-frame header 0x01 with all-zero data"
    readings:
      - {source: "Sub data frame from host (seed line 308)", says: "Byte 37~68 are all 0x00 if there is no sub frame data"}
      - {source: "Appendix 5, area temperature, temperature alert, isotherm and spot temperature on/off (seed lines 1403-1454)", says: "byte 37 = 0x01 and bytes 38-68 all 0x00 in all eight examples (CRC-valid); every other Appendix 5 example has byte 37 = 0x00, and the Appendix 1 example has 0x01 with its sub-frame data"}
    evidence: "A header 0x01 announces sub-frame data, but the data are all zero (carrier at 0 deg / 0 deg, 0 satellites, GPS week 0). Under the rule the eight packets should have byte 37 = 0x00."
    resolution: "Codecs decode byte 37 as it comes: these packets decode as a present sub frame with header 0x01 and zero values, and re-encode unchanged. Nothing is rejected."
    affects: [host_sub.header]
  - id: E-AREA-TEMP-EXAMPLE-STATUS
    kind: document
    title: "Area-temperature examples set status B0 (carrier's INS valid) without INS data"
    readings:
      - {source: "Main data frame from host, byte 11 (seed lines 251-255)", says: "B0: 1 - carrier's INS valid; B2: control values valid"}
      - {source: "Appendix 5, 'Area temperature measurement on/off' (seed lines 1403-1414)", says: "byte 11 = 0x01 in both examples (CRC-valid), with carrier attitude, velocity and position all 0; every other thermometry example has 0x00"}
    evidence: "The two examples declare the INS valid while sending no INS data; the other six thermometry examples, made the same way, do not."
    resolution: "Codecs keep the bit as sent; the vectors check the raw 0x01. A host should set B0 only with real INS data."
    affects: [host_main.status]
  - id: E-SPOT-TEMP-OFF-COORDINATES
    kind: document
    title: "The 'spot temperature measurement off' example keeps Y = 5000"
    readings:
      - {source: "Command table, spot temperature 0x33", says: "TT switches the measurement off (0x00) or on (0x01); X, Y give the measurement point"}
      - {source: "Appendix 5 (seed lines 1443-1454)", says: "'on (X=4000, Y=5000)' carries 33 02 01 A0 0F 88 13; 'off' carries 33 02 00 00 00 88 13 (X = 0, Y = 5000), both CRC-valid"}
    evidence: "The off example clears X but not Y; the document does not say what X and Y mean when TT = 0x00."
    resolution: "The coordinates are kept as sent whatever TT is; codecs check their range [0, 10000] only."
    affects: [commands.spot_temp]
  - id: E-LIGHTING-OFF
    kind: semantic
    title: "'Lighting off' is intensity 0: only the example says so"
    readings:
      - {source: "Command table, Lighting 0x80 (seed lines 940-946)", says: "TT: U8, [0,255], lighting intensity; turning the light on turns night vision on, turning it off does not turn it off; no value is named 'off'"}
      - {source: "Appendix 5, 'Lighting on (255)' and 'Lighting off' (seed lines 1501-1512)", says: "80 FF and 80 00, both CRC-valid"}
    evidence: "The table gives only an intensity range; the example labels intensity 0 'off'."
    resolution: "Intensity 0 switches the light off, 1-255 on at that intensity (the example)."
    affects: [commands.lighting]
  - id: E-MODE-LIST-GAPS
    kind: document
    title: "Orders 0x15 and 0x1A have no operating mode of their own"
    readings:
      - {source: "Pod operating mode (GCU byte 5)", says: "0x10-0x14, 0x16, 0x17, 0x1C"}
      - {source: "Command table", says: "0x15 gaze (geo-coordinates guide), 0x1A click to aim (switches to head lock afterwards)"}
    evidence: "Both the gaze orders describe the same 'Gaze' behaviour; 0x1A says it ends in head lock."
    resolution: "pod_mode keeps only the document's eight values; commands record the mode they lead to (enters_mode). Other mode bytes decode as unknown values and are kept."
    affects: [enums.pod_mode]
