# Real peers' packets: what widely used host implementations of the XF GCU
# Private Protocol send, and what a real pod answered, as conformance vectors.
#
# These bytes come from outside this project: each packet was produced by
# running the peer's own code (outside this repository, with small stand-ins
# for what it imports) or, where that was not practical, by transcribing its
# packet-building code statement by statement into a harness; the GCU packets
# are a real Z-1Pro's answers as a peer logged them. `peers.<name>.how` says
# which, for each peer. No code of the peers is in this repository: only the
# bytes, the facts, and where they come from.
#
# Format
#   peers:      name -> {repo, files: [{path, commit}], how}
#   vectors:    one packet each:
#     id            unique
#     peer          a key of `peers`
#     provenance    {repo, path, commit, where}: the file and commit read, and
#                   the function (or log line) that produces the bytes
#     means         what the peer means by the packet
#     direction     host (A8 E5) or gcu (8A 5E)
#     hex           the complete packet, CRC included, as the peer wrote it
#     same_bytes_as (optional) the id of a packets.yaml vector (the vendor
#                   document's Appendix 5) with the identical bytes
#     expect        the outcome every codec must give when the packet decodes:
#                   a subset of the PACKET dictionary (conformance/README.md)
#                   with raw integers, written from what the peer's code puts
#                   in each field (and, for the GCU packets, from the peer's own
#                   reading of them), not from a decoder
#     error         instead of expect, when the packet must be rejected:
#                   {kind: a decode error KIND, reason: the document's rule}
#     deviations    (optional) where the peer departs from the document:
#                   {rule: the document's rule, peer_does, codecs: what our
#                   codecs do with it}. docs/peers.md says what the virtual
#                   GCU does.
#   streams:    byte streams of a peer, stored next to this file:
#     file, sha256, packets (how many a stream parser must find), orders
#     (how many of each order), means
#
# Every accepted packet must also re-encode to the identical bytes
# (conformance/tests/test_peers.py checks both, in every built driver).
peers:
  ardupilot:
    repo: ArduPilot/ardupilot
    files:
    - path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
      commit: d420971136c6db2430273e91d117ad8c9044bcee
    - path: libraries/AP_Mount/AP_Mount_XFRobot.h
      commit: 04dbff45dd7ff00887bc863d27e4888bfdd3bc53
    how: 'Transcribed: the packed SendPacketMainAndSubFrame/SetAttitudePacket/SimpleCommand layout (.h) and send_target_angles, send_simple_command,
      take_picture, record_video, set_zoom, set_focus and set_lens (.cpp), statement by statement, into a C++ harness with stand-ins for AP::ahrs(),
      AP::gps() and the UART, built with g++ 12 on x86-64 (little-endian, as the flight controllers; sizeof 72 and 73 as in ArduPilot). An older
      stored version of the .cpp (00f02a67266abf4a5ac287a22ea9a98fdb38561f) writes the same bytes for these inputs except carrier_accel_up (accel_ef.z
      * 100, gravity included, down positive).'
  skyresq:
    repo: AbdullahRaoo/skyresq
    files:
    - path: ros2_ws/src/drone_vision/drone_vision/gimbal/gimbal_controller.py
      commit: 0fffdd707aed39a9dc560a763ce4d1e093996822
    - path: ros2_ws/src/drone_vision/drone_vision/gimbal/gimbal_controller.py
      commit: 213b5290afe0e9de69dd816583f2288e127890b5
    how: 'Ran: the module imported with stand-ins for rclpy, geometry_msgs and std_msgs; build_angle_control_packet(pitch, yaw) called as _send_command_tick
      does (50 Hz, TCP port 2332); the earlier version''s build_euler_angle_packet likewise.'
  aesil-camera:
    repo: FantasyWilly/AESIL-Camera
    files:
    - path: camera_xf_pkg/lib/camera_protocol.py
      commit: 1f77744b861df7cff1887030377f6c69894b6963
    - path: camera_xf_pkg/lib/camera_command.py
      commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    - path: camera_xf_pkg/lib/gcu_controller.py
      commit: 9780087f662f332d5ccd3de8d0cedce3567abe09
    how: 'Ran: its GCUController (TCP) and camera_command functions unchanged, against a loopback TCP listener that recorded the bytes and answered
      each packet with a captured Z-1Pro answer; the ROS2 publisher stubbed; frame size 1920x1080 (main_*.py read it from the RTSP stream).'
  aesil_camera:
    repo: FantasyWilly/AESIL_Camera
    files:
    - path: camera_d80_pkg/lib/camera_protocol.py
      commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    - path: camera_d80_pkg/lib/camera_command.py
      commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    - path: camera_d80_pkg/lib/gcu_ros2_controller.py
      commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    how: 'Ran: its GCUController (gcu_ros2_controller.py, TCP) and camera_command functions unchanged, against the same loopback listener (D-80
      Pro package).'
  cmeng3952:
    repo: cmeng3952/gimbal_control
    files:
    - path: include/gimbal/gcu_packet_builder.hpp
      commit: c19e5054e72908815226a0086d3c10b467b39792
    - path: include/gimbal/z2mini_controller_v2.hpp
      commit: c19e5054e72908815226a0086d3c10b467b39792
    how: 'Ran: its headers compiled unchanged with g++ 12; Z2MiniControllerV2 driven over loopback UDP (local 127.0.0.1:2338, target 127.0.0.1:2337,
      its defaults'' ports) and GCUPacketBuilder called directly; a UDP socket bound to 2337 recorded the datagrams (each one packet, from port
      2338).'
  cybflight:
    repo: cybird-robotics/cybflight
    files:
    - path: crates/drivers/src/gimbal.rs
      commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    - path: crates/cybflight/src/gimbal.rs
      commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    how: 'Transcribed: crc16, Setpoint, CarrierIns, encode, encode_euler and encode_heartbeat (no_std, no dependencies) into a Rust program built
      with rustc; the aiming geometry (nalgebra) left out. Inputs from its own unit test (euler_frame_layout), its self_test sweep and the gimbal_task''s
      CarrierIns mapping.'
  gogoguard:
    repo: crb12546/gogoguard_dog_end
    files:
    - path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
      commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    - path: realtime_dog_end_code/scripts/z1pro_gcu_control.py
      commit: 040de1a2e626a8095ead21132c56e95d3ba65ca9
    - path: z1pro_angle_test/status.txt
      commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    - path: z1pro_focus_test/status.txt
      commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    - path: z1pro_rear_limit_test/status.txt
      commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    how: 'Ran: z1pro_gcu_control.py unchanged with --host 127.0.0.1 --print-hex against the loopback listener; the printed hex equals the bytes
      on the wire. The GCU vectors are a real Z-1Pro''s answers as GoGoGuard logged them (raw=... in the status.txt files, 68 packets, every one
      CRC-valid).'
vectors:
- id: ardupilot-angle-control-ins
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: send_target_angles(), called through update() -> send_target_to_gimbal(); Copter schedules AP_Mount::update at 50 Hz (ArduCopter/Copter.cpp);
      the older stored update() (00f02a67) sends on every update in the targeting modes and at least once a second otherwise
  means: 'Angle control 0x10: roll 0, pitch -30 deg, body-frame yaw 45 deg, with the vehicle''s INS (roll 2.5, pitch -1.2, heading 240 deg; accel
    NED 0.3/-0.2/-9.9 m/s^2 with gravity removed from up; velocity NED 5.0/-3.0/1.2 m/s) and GNSS (lat -35.3632621, lon 149.1652374, 584.09 m
    AMSL, 10.00 m above home, 12 satellites, week 2345, 345678900 ms)'
  direction: host
  hex: a8e5480002000048f4941105fa0088ff20d11e00ecff09003200e2fff4ff010000000000000116cfe85893feebea9ae908000c34a49a14290910270000000000000000000010752a
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -3000
      yaw_control: 4500
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 250
      carrier_pitch: -120
      carrier_yaw: 53536
      carrier_accel_north: 30
      carrier_accel_east: -20
      carrier_accel_up: 9
      carrier_vel_north: 50
      carrier_vel_east: -30
      carrier_vel_up: -12
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 1491652374
      carrier_lat: -353632621
      carrier_alt: 584090
      satellites: 12
      gnss_time_ms: 345678900
      gnss_week: 2345
      relative_height: 10000
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host main frame, bytes 16-17: absolute yaw angle of carrier, U16, Euler angle, [0, 36000) (resolution 0.01 deg)'
    peer_does: 'writes degrees(wrap_PI(yaw)) * 100 constrained to [-18000, 18000] into an int16: a heading of 240 deg goes out as -12000, i.e.
      the U16 53536 (535.36 deg); headings in [0, 180] are right'
    codecs: decode the raw 53536 (the type holds it; frame ranges are not enforced on decode) and re-encode it byte for byte; range_violations()
      names host_main.carrier_yaw; encode(strict=True) rejects it
  - rule: 'Host main frame, bytes 24-29: velocity S16, resolution 0.1 m/s in the table, 0.01 m/s in Appendix 1''s bytes (erratum E-CARRIER-VELOCITY-RESOLUTION)'
    peer_does: 'writes velocity_ef * 10 (decimetres per second: the table''s reading), under the comment ''ToDo: check scale (cm/s or decimeter/s)'''
    codecs: raw values are unaffected; the unit accessors read 0.1 m/s (5.0 m/s here)
- id: ardupilot-angle-control-no-ins
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: send_target_angles() while AP::ahrs().have_inertial_nav() is false and there is no location
  means: 'Angle control 0x10 to 0/0/0 with the INS bit clear: attitude and acceleration are still written, velocity and position are not; the
    sub-frame header 0x01 is set with all-zero data'
  direction: host
  hex: a8e548000200000000000004fa0088ff20d11e00ecff090000000000000001000000000000010000000000000000000000000000000000000000000000000000000000000010da00
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 250
      carrier_pitch: -120
      carrier_yaw: 53536
      carrier_accel_north: 30
      carrier_accel_east: -20
      carrier_accel_up: 9
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host main frame, bytes 16-17: absolute yaw angle of carrier, U16, Euler angle, [0, 36000) (resolution 0.01 deg)'
    peer_does: 'writes degrees(wrap_PI(yaw)) * 100 constrained to [-18000, 18000] into an int16: a heading of 240 deg goes out as -12000, i.e.
      the U16 53536 (535.36 deg); headings in [0, 180] are right'
    codecs: decode the raw 53536 (the type holds it; frame ranges are not enforced on decode) and re-encode it byte for byte; range_violations()
      names host_main.carrier_yaw; encode(strict=True) rejects it
  - rule: 'Host sub frame: bytes 37-68 are all 0x00 if there is no sub-frame data'
    peer_does: always sets byte 37 = 0x01 and leaves the position, time and height 0 when it has none
    codecs: decode a present sub frame of zeros (sub is not null) and re-encode it byte for byte; a pod would read latitude 0, longitude 0
- id: ardupilot-shutter
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: take_picture() -> send_simple_command(SHUTTER, 0x01)
  means: Take a picture
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000020015b6c
  same_bytes_as: a5-shutter
  expect:
    order: 32
    command: shutter
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-record-start
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: record_video(true) -> send_simple_command(RECORD_VIDEO, uint8_t(true))
  means: Start recording (ArduPilot's parameter is a start flag)
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002101685d
  same_bytes_as: a5-record
  expect:
    order: 33
    command: record
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
  deviations:
  - rule: Record 0x21 toggles recording; its parameter cell is illegible (E-SHUTTER-RECORD-PARAM), Appendix 5's example carries 0x01
    peer_does: sends 0x01 to start and 0x00 to stop, and tracks the recording state from its own requests
    codecs: 'decode the byte as the camera mask: {cameras: 1}'
- id: ardupilot-record-stop
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: record_video(false) -> send_simple_command(RECORD_VIDEO, uint8_t(false))
  means: Stop recording
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002100787c
  expect:
    order: 33
    command: record
    params:
      cameras: 0
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
  deviations:
  - rule: 'Record 0x21: the parameter cell is illegible; the execution state fails with NN, a camera mask; the V0.1 history speaks of changed
      record parameters (E-SHUTTER-RECORD-PARAM)'
    peer_does: sends 0x00 to stop (parameter = start flag)
    codecs: 'decode it as record with cameras 0 (no camera tagged): the document does not forbid the byte, so decoders accept it and re-encode
      it byte for byte'
- id: ardupilot-zoom-in
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_zoom(RATE, > 0) -> send_simple_command(ZOOM_IN, 0x01)
  means: Zoom in, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000022013d0e
  same_bytes_as: a5-zoom-in-camera-1
  expect:
    order: 34
    command: zoom_in
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-zoom-out
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_zoom(RATE, < 0) -> send_simple_command(ZOOM_OUT, 0x01)
  means: Zoom out, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000023010e3f
  same_bytes_as: a5-zoom-out-camera-1
  expect:
    order: 35
    command: zoom_out
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-zoom-stop
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_zoom(RATE, 0) -> send_simple_command(ZOOM_STOP, 0x01)
  means: Zoom stop, camera 1
  direction: host
  hex: a8e549000200000000000000000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000240197a8
  same_bytes_as: a5-zoom-stop-camera-1
  expect:
    order: 36
    command: zoom_stop
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-focus
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_focus(FocusType::AUTO) -> send_simple_command(FOCUS, 0x01)
  means: Auto focus
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002601f1ca
  same_bytes_as: a5-focus
  expect:
    order: 38
    command: focus
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-pip-4
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_lens(0) -> send_simple_command(PIC_IN_PIC, CameraType::MAIN_ZOOM_SUB_THERMAL = 4)
  means: Pic-in-pic mode 4 (MAIN_ZOOM_SUB_THERMAL in ArduPilot's CameraType; the document gives no names to modes 1-4)
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000007404c9b2
  expect:
    order: 116
    command: pip
    params:
      mode: 4
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-pip-2
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_lens(1) -> send_simple_command(PIC_IN_PIC, CameraType::MAIN_THERMAL_SUB_ZOOM = 2)
  means: Pic-in-pic mode 2 (MAIN_THERMAL_SUB_ZOOM in ArduPilot's CameraType; the document gives no names to modes 1-4)
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000007402a974
  expect:
    order: 116
    command: pip
    params:
      mode: 2
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: ardupilot-pip-1
  peer: ardupilot
  provenance:
    repo: ArduPilot/ardupilot
    path: libraries/AP_Mount/AP_Mount_XFRobot.cpp
    commit: d420971136c6db2430273e91d117ad8c9044bcee
    where: set_lens(2) -> send_simple_command(PIC_IN_PIC, CameraType::MAIN_PIP_ZOOM_SUB_THERMAL = 1)
  means: Pic-in-pic mode 1 (MAIN_PIP_ZOOM_SUB_THERMAL in ArduPilot's CameraType; the document gives no names to modes 1-4)
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000074019917
  expect:
    order: 116
    command: pip
    params:
      mode: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: skyresq-angle-nadir
  peer: skyresq
  provenance:
    repo: AbdullahRaoo/skyresq
    path: ros2_ws/src/drone_vision/drone_vision/gimbal/gimbal_controller.py
    commit: 0fffdd707aed39a9dc560a763ce4d1e093996822
    where: build_angle_control_packet(-90.0, 0.0), the startup pose (initial_pitch_deg -90), sent by _send_command_tick at command_rate_hz 50
  means: 'Angle control 0x10: pitch -90 deg (nadir), yaw 0, no carrier data (status 0x04: control valid only)'
  direction: host
  hex: a8e54800020000d8dc00000400000000000000000000000000000000000001000000000000010000000000000000000000000000000000000000000000000000000000000010669c
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -9000
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host sub frame: bytes 37-68 are all 0x00 if there is no sub-frame data'
    peer_does: sets the sub-frame header 0x01 with all-zero position and time (it has no GNSS)
    codecs: decode a present sub frame of zeros and re-encode it byte for byte
- id: skyresq-angle-pan
  peer: skyresq
  provenance:
    repo: AbdullahRaoo/skyresq
    path: ros2_ws/src/drone_vision/drone_vision/gimbal/gimbal_controller.py
    commit: 0fffdd707aed39a9dc560a763ce4d1e093996822
    where: build_angle_control_packet(-10.0, 30.0)
  means: 'Angle control 0x10: pitch -10 deg, yaw 30 deg right'
  direction: host
  hex: a8e5480002000018fcb80b0400000000000000000000000000000000000001000000000000010000000000000000000000000000000000000000000000000000000000000010f791
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -1000
      yaw_control: 3000
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host sub frame: bytes 37-68 are all 0x00 if there is no sub-frame data'
    peer_does: sets the sub-frame header 0x01 with all-zero position and time (it has no GNSS)
    codecs: decode a present sub frame of zeros and re-encode it byte for byte
- id: skyresq-early-euler
  peer: skyresq
  provenance:
    repo: AbdullahRaoo/skyresq
    path: ros2_ws/src/drone_vision/drone_vision/gimbal/gimbal_controller.py
    commit: 213b5290afe0e9de69dd816583f2288e127890b5
    where: 'build_euler_angle_packet(-90.0, 0.0) (replaced in 1e953566: ''rewrite Z-1 Mini gimbal protocol to match ArduPilot reference'')'
  means: 'Euler angle control 0x14 in the project''s first, guessed framing: A8 E5, version, a 1-byte-order-plus-payload length, order, pitch/yaw/roll,
    CRC-16/CCITT-FALSE low byte first (14 bytes)'
  direction: host
  hex: a8e502070014d8dc000000009a6d
  error:
    kind: bad_length
    reason: 'Packet structure: bytes 2-3 hold the whole packet length S (72 + parameters) and byte 4 the version; here bytes 2-3 are 02 07, the
      length field 0x0702 = 1794, outside [72, 257]'
  deviations:
  - rule: 'Packet structure: header, length (bytes 2-3), version (byte 4), 32-byte main and sub frames, order (byte 69), CRC-16 (init 0) high
      byte first'
    peer_does: a 14-byte packet with the version before the length and a CRC with init 0xFFFF, low byte first (its own notes list the five mistakes;
      the pod discarded it silently)
    codecs: reject it as bad_length; a stream parser skips it byte by byte
- id: aesil-camera-null
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: empty() and gcu_loop.loop_in_background (4 Hz) -> build_packet(0x00, b'', enable_request=True)
  means: Null command asking for the sub frame (the poll that keeps the GCU answering)
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000000fd13
  same_bytes_as: a5-null-command
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-control-gimbal
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: 'control_gimbal(controller, 5.0, -3.2) -> build_packet(0x00, pitch=5.0, yaw=-3.2): bytes 7-8 and 9-10 = int(deg * 100), byte 11 = 0x04'
  means: 'Move the gimbal: pitch 5 deg, yaw -3.2 deg (the Xbox hat sends steps of 5 deg)'
  direction: host
  hex: a8e54800020000f401c0fe0400000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000000ea97
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 500
      yaw_control: -320
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
  deviations:
  - rule: 'Null 0x00: ''to separate commands with same order'', no parameter; the control values (bytes 5-10) mean what the current operating
      mode says (angular velocity in head lock/follow, 0.1 deg/s divided by the zoom)'
    peer_does: sends its gimbal moves as the null command with valid control values
    codecs: decode it as null with the control values; the virtual GCU applies them in the mode it is in
- id: aesil-camera-calibration
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: calibration() -> build_packet(0x01, b'', enable_request=True)
  means: Calibration
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000001ed32
  expect:
    order: 1
    command: calibration
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-neutral
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: reset() -> build_packet(0x03, b'', enable_request=True)
  means: Neutral
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000003cd70
  same_bytes_as: a5-neutral
  expect:
    order: 3
    command: neutral
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-head-lock
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: lock() -> build_packet(0x11, b'', enable_request=True)
  means: Head lock
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000011ff03
  same_bytes_as: a5-head-lock-invalid
  expect:
    order: 17
    command: head_lock
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-head-follow
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: follow() -> build_packet(0x12, b'', enable_request=True)
  means: Head follow
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000012cf60
  same_bytes_as: a5-head-follow-invalid
  expect:
    order: 18
    command: head_follow
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-orthoview
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: down() -> build_packet(0x13, b'', enable_request=True)
  means: Orthoview
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000013df41
  same_bytes_as: a5-orthoview-invalid
  expect:
    order: 19
    command: orthoview
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-track-start
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: track_in(controller, 860, 440, 1060, 640) -> build_packet(0x17, b'\x01\x01', x0..y1 scaled by 10000/1920 and 10000/1080, int())
  means: Start tracking the box (860,440)-(1060,640) of a 1920x1080 frame
  direction: host
  hex: a8e5520002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000001701017f11ea0f901525179bf0
  expect:
    order: 23
    command: track
    params:
      action: 1
      x0: 4479
      y0: 4074
      x1: 5520
      y1: 5925
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-track-exit
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: track_out(controller, 860, 440, 1060, 640)
  means: Exit tracking (the box is sent again)
  direction: host
  hex: a8e5520002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000001701007f11ea0f9015251770d3
  expect:
    order: 23
    command: track
    params:
      action: 0
      x0: 4479
      y0: 4074
      x1: 5520
      y1: 5925
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-click-to-aim
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: 'point_controll(controller, 960, 540, 960, 540) -> build_packet(0x1A, b''\x01'', x0, y0, x1, y1): the same four-corner code as track'
  means: Aim at the centre of the frame (960, 540 of 1920x1080)
  direction: host
  hex: a8e5510002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000001a0188138813881388134126
  error:
    kind: bad_params
    reason: 'Click to aim 0x1A: parameter ''0x01 X0 X0 Y0 Y0'', 5 bytes; the packet carries 9 (0x01 and two corners)'
  deviations:
  - rule: 'Click to aim 0x1A: parameter 0x01 X0 X0 Y0 Y0 (one point, 5 bytes)'
    peer_does: sends 0x01 and four coordinates (x0, y0, x1, y1), 9 bytes, as for track
    codecs: reject it as bad_params (9 parameter bytes, 5 expected); the virtual GCU drops it and counts it, so the peer's recv() waits for its
      5 s timeout
- id: aesil-camera-photo
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: photo() -> build_packet(0x20, b'\x01', enable_request=True)
  means: Take a picture
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000020015b6c
  same_bytes_as: a5-shutter
  expect:
    order: 32
    command: shutter
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-video
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: video() -> build_packet(0x21, b'\x01', enable_request=True)
  means: Start/stop recording (toggle)
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002101685d
  same_bytes_as: a5-record
  expect:
    order: 33
    command: record
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-zoom-in
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: zoom_in() -> build_packet(0x22, b'\x01', enable_request=True)
  means: Zoom in, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000022013d0e
  same_bytes_as: a5-zoom-in-camera-1
  expect:
    order: 34
    command: zoom_in
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-zoom-out
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: zoom_out() -> build_packet(0x23, b'\x01', enable_request=True)
  means: Zoom out, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000023010e3f
  same_bytes_as: a5-zoom-out-camera-1
  expect:
    order: 35
    command: zoom_out
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-zoom-stop
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: zoom_stop() -> build_packet(0x24, b'\x01', enable_request=True)
  means: Zoom stop, camera 1
  direction: host
  hex: a8e549000200000000000000000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000240197a8
  same_bytes_as: a5-zoom-stop-camera-1
  expect:
    order: 36
    command: zoom_stop
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-focus
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: focus() -> build_packet(0x26, b'\x01', enable_request=True)
  means: Focus
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002601f1ca
  same_bytes_as: a5-focus
  expect:
    order: 38
    command: focus
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-osd-on
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: osd_on() -> build_packet(0x73, b'\x01', enable_request=True)
  means: OSD on (0x01, as Appendix 5's examples; E-OSD-PARAM-MEANING)
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000073010080
  expect:
    order: 115
    command: osd
    params:
      display: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-osd-off
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: osd_off() -> build_packet(0x73, b'\x00', enable_request=True)
  means: OSD off
  direction: host
  hex: a8e549000200000000000000000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000730010a1
  expect:
    order: 115
    command: osd
    params:
      display: 0
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-laser-on
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: laser_on() -> build_packet(0x81, b'\x02', enable_request=True)
  means: Laser ranging on (0x02)
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000081024540
  same_bytes_as: a5-ranging-on
  expect:
    order: 129
    command: ranging
    params:
      mode: 2
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil-camera-laser-off
  peer: aesil-camera
  provenance:
    repo: FantasyWilly/AESIL-Camera
    path: camera_xf_pkg/lib/camera_command.py
    commit: 4792f402b6f72f3c475998839f8cbcfcfb24e41f
    where: laser_off() -> build_packet(0x81, b'\x00', enable_request=True)
  means: Laser ranging off
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000081006502
  same_bytes_as: a5-ranging-off
  expect:
    order: 129
    command: ranging
    params:
      mode: 0
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil_camera-null
  peer: aesil_camera
  provenance:
    repo: FantasyWilly/AESIL_Camera
    path: camera_d80_pkg/lib/camera_command.py
    commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    where: empty() and gcu_loop (2 Hz) -> build_packet(0x00, b'', enable_request=True)
  means: Null command asking for the sub frame
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000000fd13
  same_bytes_as: a5-null-command
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil_camera-null-stray-byte
  peer: aesil_camera
  provenance:
    repo: FantasyWilly/AESIL_Camera
    path: camera_d80_pkg/lib/camera_protocol.py
    commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    where: 'send_empty_command(): build_packet(command=0x00, parameters=b'''', include_empty_command=True), sent by GCUController.send_command
      after every command'
  means: The null command that separates repeated commands, with a stray 0x00 and no sub-frame request (byte 30 = 0)
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000f54b
  error:
    kind: bad_params
    reason: 'Null 0x00 has no parameter (document: ''Null 0x00 | - | -''); the packet carries 1 parameter byte'
  deviations:
  - rule: 'Null 0x00: Parameter ''-'' (no parameter); bytes 70..S-3 are the order''s parameters'
    peer_does: 'build_packet(include_empty_command=True) appends a 0x00 ''empty command'' byte after the order''s parameters: the null command
      goes out with one stray parameter byte'
    codecs: reject it as bad_params (1 parameter byte, 0 expected); the virtual GCU drops it and counts it, and the peer never reads an answer
      to it
- id: aesil_camera-control-gimbal
  peer: aesil_camera
  provenance:
    repo: FantasyWilly/AESIL_Camera
    path: camera_d80_pkg/lib/camera_command.py
    commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    where: control_gimbal(controller, 5.0, -3.2) -> build_packet(0x00, b'', include_empty_command=True, enable_request=True, pitch, yaw)
  means: 'Move the gimbal: pitch 5 deg, yaw -3.2 deg, sent as the null command with a stray byte'
  direction: host
  hex: a8e54900020000f401c0fe040000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000000000ab7d
  error:
    kind: bad_params
    reason: 'Null 0x00 has no parameter (document: ''Null 0x00 | - | -''); the packet carries 1 parameter byte'
  deviations:
  - rule: 'Null 0x00: Parameter ''-'' (no parameter); bytes 70..S-3 are the order''s parameters'
    peer_does: 'build_packet(include_empty_command=True) appends a 0x00 ''empty command'' byte after the order''s parameters: the null command
      goes out with one stray parameter byte'
    codecs: reject it as bad_params (1 parameter byte, 0 expected); the virtual GCU drops it and counts it, and the peer never reads an answer
      to it
  - rule: 'Null 0x00: ''to separate commands with same order'', no parameter; the control values (bytes 5-10) mean what the current operating
      mode says (angular velocity in head lock/follow, 0.1 deg/s divided by the zoom)'
    peer_does: sends its gimbal moves as the null command with valid control values
    codecs: decode it as null with the control values; the virtual GCU applies them in the mode it is in
- id: aesil_camera-neutral
  peer: aesil_camera
  provenance:
    repo: FantasyWilly/AESIL_Camera
    path: camera_d80_pkg/lib/camera_command.py
    commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    where: reset() -> build_packet(0x03, b'', enable_request=True), then send_empty_command()
  means: Neutral
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000003cd70
  same_bytes_as: a5-neutral
  expect:
    order: 3
    command: neutral
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: aesil_camera-shutter
  peer: aesil_camera
  provenance:
    repo: FantasyWilly/AESIL_Camera
    path: camera_d80_pkg/lib/camera_command.py
    commit: 1f2f2cabdeb5b2b78dc3cf328c357151b58373d1
    where: photo() -> build_packet(0x20, b'\x01', enable_request=True), then send_empty_command()
  means: Take a picture
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000020015b6c
  same_bytes_as: a5-shutter
  expect:
    order: 32
    command: shutter
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: cmeng3952-angle
  peer: cmeng3952
  provenance:
    repo: cmeng3952/gimbal_control
    path: include/gimbal/gcu_packet_builder.hpp
    commit: c19e5054e72908815226a0086d3c10b467b39792
    where: Z2MiniControllerV2::setAngle(-30, 45, 0) -> buildAngleControlPacket(pitch, yaw, roll), sent over UDP from port 2338 to 2337
  means: 'Angle control 0x10: pitch -30 deg, yaw 45 deg'
  direction: host
  hex: a8e5480002000048f494110500000000000000000000000000000000000001000000000000010000000000000000000000000000000000000000000000000000000000000010d998
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -3000
      yaw_control: 4500
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host status B0: carrier''s INS valid; bytes 12-29 ''are very important: incorrect data cause errors in the pod''s attitude calculation'''
    peer_does: 'sets B0 (status 0x05) whenever the control values are valid, with the builder''s default carrier data: all zero (level, heading
      north, at rest, at latitude 0 longitude 0)'
    codecs: decode it as sent; the virtual GCU takes the zero attitude as the carrier's
  - rule: 'Host sub frame: bytes 37-68 are all 0x00 if there is no sub-frame data'
    peer_does: sets the sub-frame header 0x01 with all-zero position and time (it has no GNSS)
    codecs: decode a present sub frame of zeros and re-encode it byte for byte
- id: cmeng3952-angle-mode
  peer: cmeng3952
  provenance:
    repo: cmeng3952/gimbal_control
    path: include/gimbal/gcu_packet_builder.hpp
    commit: c19e5054e72908815226a0086d3c10b467b39792
    where: 'setAngleMode() and center() -> buildModeSwitchPacket(MODE_ANGLE): the angle packet of 0/0/0 with its order set'
  means: Switch to angle control (control values 0, valid)
  direction: host
  hex: a8e54800020000000000000500000000000000000000000000000000000001000000000000010000000000000000000000000000000000000000000000000000000000000010729a
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host status B0: carrier''s INS valid; bytes 12-29 ''are very important: incorrect data cause errors in the pod''s attitude calculation'''
    peer_does: 'sets B0 (status 0x05) whenever the control values are valid, with the builder''s default carrier data: all zero (level, heading
      north, at rest, at latitude 0 longitude 0)'
    codecs: decode it as sent; the virtual GCU takes the zero attitude as the carrier's
- id: cmeng3952-neutral
  peer: cmeng3952
  provenance:
    repo: cmeng3952/gimbal_control
    path: include/gimbal/gcu_packet_builder.hpp
    commit: c19e5054e72908815226a0086d3c10b467b39792
    where: 'center() -> buildCenterPacket(): order 0x03, status 0x00, request and sub-frame header 0x01'
  means: Neutral, sent right after switching to angle control
  direction: host
  hex: a8e5480002000000000000000000000000000000000000000000000000000100000000000001000000000000000000000000000000000000000000000000000000000000000340ac
  expect:
    order: 3
    command: neutral
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 0
      carrier_lat: 0
      carrier_alt: 0
      satellites: 0
      gnss_time_ms: 0
      gnss_week: 0
      relative_height: 0
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Neutral 0x03: ''Pod does not response while in Angle control, Euler angle control, Gaze, Track and FPV mode'''
    peer_does: switches to angle control first, then sends neutral, then a zero-angle set 'to ensure action'
    codecs: decode it; the pod (and the virtual GCU) ignores the neutral in angle control, the zero-angle packet after it centres the camera
  - rule: 'Host sub frame: bytes 37-68 are all 0x00 if there is no sub-frame data'
    peer_does: sets the sub-frame header 0x01 with all-zero position and time (it has no GNSS)
    codecs: decode a present sub frame of zeros and re-encode it byte for byte
- id: cmeng3952-angle-with-aircraft
  peer: cmeng3952
  provenance:
    repo: cmeng3952/gimbal_control
    path: include/gimbal/gcu_packet_builder.hpp
    commit: c19e5054e72908815226a0086d3c10b467b39792
    where: GCUPacketBuilder with aircraft_yaw_deg -120, aircraft_north_vel 5.0 m/s, aircraft_up_acc 0.09 m/s^2 and GNSS set, buildAngleControlPacket(-30,
      45, 0)
  means: 'Angle control with carrier data: every carrier value is written as float * 100 into an int16'
  direction: host
  hex: a8e5480002000048f49411050000000020d1000000000900f40100000000010000000000000116cfe85893feebea9ae908000c34a49a142909102700000000000000000000104cdb
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -3000
      yaw_control: 4500
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 53536
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 9
      carrier_vel_north: 500
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 1491652374
      carrier_lat: -353632621
      carrier_alt: 584090
      satellites: 12
      gnss_time_ms: 345678900
      gnss_week: 2345
      relative_height: 10000
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host main frame, bytes 16-17: absolute yaw angle of carrier, U16, Euler angle, [0, 36000) (resolution 0.01 deg)'
    peer_does: 'writes aircraft_yaw_deg * 100 into an int16 with no wrap: a signed heading (-120 deg) goes out as the U16 53536'
    codecs: decode the raw 53536 (the type holds it; frame ranges are not enforced on decode) and re-encode it byte for byte; range_violations()
      names host_main.carrier_yaw; encode(strict=True) rejects it
  - rule: 'Host main frame, bytes 24-29: velocity S16, resolution 0.1 m/s in the table, 0.01 m/s in Appendix 1''s bytes (erratum E-CARRIER-VELOCITY-RESOLUTION)'
    peer_does: 'writes velocities * 100 (centimetres per second): 5 m/s goes out as 500, 50 m/s at the table''s 0.1 m/s'
    codecs: raw values are unaffected; the unit accessors read 0.1 m/s (50.0 m/s here)
- id: cmeng3952-head-lock-invalid
  peer: cmeng3952
  provenance:
    repo: cmeng3952/gimbal_control
    path: include/gimbal/gcu_packet_builder.hpp
    commit: c19e5054e72908815226a0086d3c10b467b39792
    where: buildModeSwitchPacket(MODE_RATE = 0x11) with control_valid = false
  means: Head lock ('rate control'), control values invalid; the INS bit goes with them
  direction: host
  hex: a8e5480002000000000000000000000020d1000000000900f40100000000010000000000000116cfe85893feebea9ae908000c34a49a14290910270000000000000000000011e79c
  expect:
    order: 17
    command: head_lock
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 53536
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 9
      carrier_vel_north: 500
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub:
      header: 1
      carrier_lon: 1491652374
      carrier_lat: -353632621
      carrier_alt: 584090
      satellites: 12
      gnss_time_ms: 345678900
      gnss_week: 2345
      relative_height: 10000
      reserved_61_68: '0000000000000000'
  deviations:
  - rule: 'Host status: B0 (INS valid) and B2 (control values valid) are independent bits'
    peer_does: writes 0x05 or 0x00 from one flag, so its carrier data are flagged invalid whenever the control values are
    codecs: decode it as sent; the virtual GCU ignores the carrier data of this packet
- id: cybflight-heartbeat
  peer: cybflight
  provenance:
    repo: cybird-robotics/cybflight
    path: crates/drivers/src/gimbal.rs
    commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    where: encode_heartbeat(), streamed by wait_for_pod() until the pod answers
  means: Null command, control invalid, sub frame requested ('byte-identical to the protocol PDF's 空命令 example')
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000000fd13
  same_bytes_as: a5-null-command
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: cybflight-fpv-selftest
  peer: cybflight
  provenance:
    repo: cybird-robotics/cybflight
    path: crates/drivers/src/gimbal.rs
    commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    where: 'self_test(): encode(FPV, Setpoint(0, 600, 0), None), the first of 30 steps toward the pitch stop, every 15 ms'
  means: 'FPV 0x1C: relative pitch 6 deg, no INS, no sub-frame request'
  direction: host
  hex: a8e5480002000058020000040000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001c8d0d
  expect:
    order: 28
    command: fpv
    params: {}
    main:
      roll_control: 0
      pitch_control: 600
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 0
      reserved_31_36: '000000000000'
    sub: null
- id: cybflight-fpv-pitch-stop
  peer: cybflight
  provenance:
    repo: cybird-robotics/cybflight
    path: crates/drivers/src/gimbal.rs
    commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    where: 'self_test(): encode(FPV, Setpoint(0, 18000, 0), None), the waypoint (0, FULL, 0)'
  means: 'FPV 0x1C: relative pitch 180 deg, for the pod to clamp at its stop'
  direction: host
  hex: a8e5480002000050460000040000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001ce943
  expect:
    order: 28
    command: fpv
    params: {}
    main:
      roll_control: 0
      pitch_control: 18000
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 0
      reserved_31_36: '000000000000'
    sub: null
- id: cybflight-euler-unit-test
  peer: cybflight
  provenance:
    repo: cybird-robotics/cybflight
    path: crates/drivers/src/gimbal.rs
    commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    where: 'encode_euler(Setpoint(0, -1500, -9000), CarrierIns{yaw_cd: 9000, vel_n: 50}), its unit test euler_frame_layout'
  means: 'Euler angle control 0x14: pitch -15 deg, yaw -90 deg, carrier heading 90 deg moving north at 0.5 m/s (0.01 m/s units)'
  direction: host
  hex: a8e5480002000024fad8dc05000000002823000000000000320000000000000000000000000000000000000000000000000000000000000000000000000000000000000000142dd2
  expect:
    order: 20
    command: euler_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -1500
      yaw_control: -9000
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 9000
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 50
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 0
      reserved_31_36: '000000000000'
    sub: null
- id: cybflight-euler-tracking
  peer: cybflight
  provenance:
    repo: cybird-robotics/cybflight
    path: crates/drivers/src/gimbal.rs
    commit: 2b0abbf3c008d441182a83fcc257fb683f9d8f9d
    where: 'gimbal_task(): encode_euler(aim, CarrierIns) every 10 ms (100 Hz); velocity and acceleration ENU -> NEU * 100'
  means: 'Euler angle control 0x14: pitch -30 deg, yaw 45 deg, carrier roll 2.5 pitch -1.2 heading 240 deg, accel N/E/U 0.3/0.2/0.09 m/s^2, velocity
    N/E/U 5.0/3.0/-1.2 m/s'
  direction: host
  hex: a8e5480002000048f4941105fa0088ffc05d1e0014000900f4012c0188ff0000000000000000000000000000000000000000000000000000000000000000000000000000001406b1
  expect:
    order: 20
    command: euler_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -3000
      yaw_control: 4500
      status:
        ins_valid: 1
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 250
      carrier_pitch: -120
      carrier_yaw: 24000
      carrier_accel_north: 30
      carrier_accel_east: 20
      carrier_accel_up: 9
      carrier_vel_north: 500
      carrier_vel_east: 300
      carrier_vel_up: -120
      sub_request: 0
      reserved_31_36: '000000000000'
    sub: null
  deviations:
  - rule: 'Host main frame, bytes 24-29: velocity S16, resolution 0.1 m/s in the table, 0.01 m/s in Appendix 1''s bytes (erratum E-CARRIER-VELOCITY-RESOLUTION)'
    peer_does: 'writes velocities in 0.01 m/s (''velocity in 0.01 m/s'', Appendix 1''s reading): 5 m/s goes out as 500'
    codecs: raw values are unaffected; the unit accessors read 0.1 m/s (50.0 m/s here)
  - rule: 'Transport: a rate of 30-50 Hz is recommended (''higher is better for control'')'
    peer_does: streams at 100 Hz and never requests the sub frame (byte 30 = 0) or sends GNSS data
    codecs: 'nothing to decide: each packet decodes'
- id: gogoguard-probe
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''probe'' -> build_packet(0x00, ...), one TCP connection per packet'
  means: Null command asking for the sub frame (probe)
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000000fd13
  same_bytes_as: a5-null-command
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-home
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''home'' -> build_packet(0x03, ...), one TCP connection per packet'
  means: Neutral (home)
  direction: host
  hex: a8e54800020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000003cd70
  same_bytes_as: a5-neutral
  expect:
    order: 3
    command: neutral
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-angle-pitch-down-10
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''angle'' -> build_packet(0x10, ...), one TCP connection per packet'
  means: 'Angle control: pitch -10 deg (z1pro_preset.sh down)'
  direction: host
  hex: a8e5480002000018fc00000400000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000010b182
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -1000
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-angle-yaw-15
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''angle'' -> build_packet(0x10, ...), one TCP connection per packet'
  means: 'Angle control: yaw 15 deg (z1pro_preset.sh right)'
  direction: host
  hex: a8e548000200000000dc0504000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000105fb6
  expect:
    order: 16
    command: angle_control
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 1500
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-euler
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''euler'' -> build_packet(0x14, ...), one TCP connection per packet'
  means: 'Euler angle control: pitch -10 deg, yaw 30 deg, no carrier INS'
  direction: host
  hex: a8e5480002000018fcb80b04000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000143ac9
  expect:
    order: 20
    command: euler_control
    params: {}
    main:
      roll_control: 0
      pitch_control: -1000
      yaw_control: 3000
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-photo
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''photo'' -> build_packet(0x20, ...), one TCP connection per packet'
  means: Take a picture
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000020015b6c
  same_bytes_as: a5-shutter
  expect:
    order: 32
    command: shutter
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-record-toggle
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''record-toggle'' -> build_packet(0x21, ...), one TCP connection per packet'
  means: Toggle recording
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002101685d
  same_bytes_as: a5-record
  expect:
    order: 33
    command: record
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-focus
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''focus'' -> build_packet(0x26, ...), one TCP connection per packet'
  means: 'Focus (the Z-1Pro answers fail 0x01: fixed-focus lens)'
  direction: host
  hex: a8e5490002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002601f1ca
  same_bytes_as: a5-focus
  expect:
    order: 38
    command: focus
    params: {}
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-zoom-in
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''zoom-in'' -> build_packet(0x22, ...), one TCP connection per packet'
  means: Zoom in, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000022013d0e
  same_bytes_as: a5-zoom-in-camera-1
  expect:
    order: 34
    command: zoom_in
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-zoom-out
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''zoom-out'' -> build_packet(0x23, ...), one TCP connection per packet'
  means: Zoom out, camera 1
  direction: host
  hex: a8e54900020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000023010e3f
  same_bytes_as: a5-zoom-out-camera-1
  expect:
    order: 35
    command: zoom_out
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-zoom-stop
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''zoom-stop'' -> build_packet(0x24, ...), one TCP connection per packet'
  means: Zoom stop, camera 1
  direction: host
  hex: a8e549000200000000000000000000000000000000000000000000000000010000000000000000000000000000000000000000000000000000000000000000000000000000240197a8
  same_bytes_as: a5-zoom-stop-camera-1
  expect:
    order: 36
    command: zoom_stop
    params:
      cameras: 1
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-zoom-to-1x
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''zoom-set'' -> build_packet(0x25, ...), one TCP connection per packet'
  means: Zoom camera 1 to 1.0x (ZZ = -10, 0.1x)
  direction: host
  hex: a8e54b0002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002501f6ff64f8
  expect:
    order: 37
    command: zoom_to
    params:
      cameras: 1
      zoom: -10
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-zoom-to-4-5x
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''zoom-set'' -> build_packet(0x25, ...), one TCP connection per packet'
  means: Zoom camera 1 to 4.5x (ZZ = -45)
  direction: host
  hex: a8e54b0002000000000000000000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000002501d3ff9deb
  expect:
    order: 37
    command: zoom_to
    params:
      cameras: 1
      zoom: -45
    main:
      roll_control: 0
      pitch_control: 0
      yaw_control: 0
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 0
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
- id: gogoguard-rate
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''rate --pitch 5 --yaw -3.2'' -> build_packet(0x00, roll, pitch, yaw = round(deg/s * 10), control_valid=True)'
  means: Angular rates pitch 5 deg/s, yaw -3.2 deg/s, sent as the null command
  direction: host
  hex: a8e548000200003200e0ff040000000000000000000000000000000000000100000000000000000000000000000000000000000000000000000000000000000000000000000015ca
  expect:
    order: 0
    command: 'null'
    params: {}
    main:
      roll_control: 0
      pitch_control: 50
      yaw_control: -32
      status:
        ins_valid: 0
        reserved_b1: 0
        control_valid: 1
        reserved_b3_7: 0
      carrier_roll: 0
      carrier_pitch: 0
      carrier_yaw: 0
      carrier_accel_north: 0
      carrier_accel_east: 0
      carrier_accel_up: 0
      carrier_vel_north: 0
      carrier_vel_east: 0
      carrier_vel_up: 0
      sub_request: 1
      reserved_31_36: '000000000000'
    sub: null
  deviations:
  - rule: 'Null 0x00: ''to separate commands with same order'', no parameter; the control values (bytes 5-10) mean what the current operating
      mode says (angular velocity in head lock/follow, 0.1 deg/s divided by the zoom)'
    peer_does: sends its gimbal moves as the null command with valid control values
    codecs: decode it as null with the control values; the virtual GCU applies them in the mode it is in
- id: gogoguard-track-exit
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: orin_go2_fastlio_ws/scripts/z1pro_gcu_control.py
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'command_packet(): ''track-exit'' -> build_packet(0x17, b''\x00\x01'' + 8 zero bytes)'
  means: Exit tracking
  direction: host
  hex: a8e55200020000000000000000000000000000000000000000000000000001000000000000000000000000000000000000000000000000000000000000000000000000000017000100000000000000008f6b
  error:
    kind: bad_params
    reason: 'Track 0x17: parameter ''0x01 TT X0 X0 Y0 Y0 X1 X1 Y1 Y1'', the first byte is the constant 0x01; the packet''s first parameter byte
      is 0x00'
  deviations:
  - rule: 'Track 0x17: 0x01 TT X0X0 Y0Y0 X1X1 Y1Y1 (TT: 0x01 start, 0x00 exit)'
    peer_does: sends 00 01 (TT before the constant byte)
    codecs: reject it as bad_params (constant byte 0x00, 0x01 expected); the virtual GCU drops it and counts it
- id: gogoguard-z1pro-angle-control-success
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_angle_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 2: ''send[1] angle: len=73 version=2 mode=16 command=16 status=0 rel_xyz_deg=(-1.91, -2.07, 0.04) ab...'' (GoGoGuard''s own reading:
      angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: angle control answered success 0x00 (73 bytes)'
  direction: gcu
  hex: 8a5e4900021000100000000041ff31ff040001000000851503000100020000000000000000010143310040000000000000000000000000000000000a000a000000600800001000af81
  expect:
    order: 16
    command: angle_control
    state: 0
    main:
      mode: 16
      rel_angle_x: -191
      rel_angle_y: -207
      rel_angle_z: 4
      abs_pitch: 0
      abs_yaw: 5509
      ang_vel_x: 3
      ang_vel_y: 1
      ang_vel_z: 2
    sub:
      header: 1
      pod_code: 49
- id: gogoguard-z1pro-null-no-state
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_angle_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 3: ''send[1] probe: len=72 version=2 mode=16 command=0 status=12 rel_xyz_deg=(-1.91, -2.07, 0.03) ab...'' (GoGoGuard''s own reading:
      angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: null command answered without an execution state (72 bytes)'
  direction: gcu
  hex: 8a5e4800021000100000000041ff31ff0300000000008715feff0100000000000000000000010143310040000000000000000000000000000000000a000a00000060080000000c73
  expect:
    order: 0
    command: 'null'
    state: null
    main:
      mode: 16
      rel_angle_x: -191
      rel_angle_y: -207
      rel_angle_z: 3
      abs_pitch: 0
      abs_yaw: 5511
      ang_vel_x: -2
      ang_vel_y: 1
      ang_vel_z: 0
    sub:
      header: 1
      pod_code: 49
- id: gogoguard-z1pro-neutral-success
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_angle_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 17: ''send[1] home: len=73 version=2 mode=16 command=3 status=0 rel_xyz_deg=(-1.56, -0.78, -14.99) a...'' (GoGoGuard''s own reading:
      angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: neutral answered success'
  direction: gcu
  hex: 8a5e4900021000100000000064ffb2ff25fafefff8ffbf100000ffffffff00000000000000010143310040000000000000000000000000000000000a000a000000600800000300a1da
  expect:
    order: 3
    command: neutral
    state: 0
    main:
      mode: 16
      rel_angle_x: -156
      rel_angle_y: -78
      rel_angle_z: -1499
      abs_pitch: -8
      abs_yaw: 4287
      ang_vel_x: 0
      ang_vel_y: -1
      ang_vel_z: -1
    sub:
      header: 1
      pod_code: 49
- id: gogoguard-z1pro-focus-fail
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_focus_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 3: ''send[1] focus: len=73 version=2 mode=16 command=38 status=1 rel_xyz_deg=(-1.92, -1.99, 0.03) ab...'' (GoGoGuard''s own reading:
      angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: focus answered fail 0x01 (the Z-1Pro''s visible lens is fixed-focus)'
  direction: gcu
  hex: 8a5e4900021000100000000040ff39ff030000000000722000000000000000000000000000010143310040000000000000000000000000000000000a000a000000600800002601b6d6
  expect:
    order: 38
    command: focus
    state: 1
    main:
      mode: 16
      rel_angle_x: -192
      rel_angle_y: -199
      rel_angle_z: 3
      abs_pitch: 0
      abs_yaw: 8306
      ang_vel_x: 0
      ang_vel_y: 0
      ang_vel_z: 0
    sub:
      header: 1
      pod_code: 49
- id: gogoguard-z1pro-zoom-to-success
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_focus_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 4: ''send[1] zoom-set: len=73 version=2 mode=16 command=37 status=0 rel_xyz_deg=(-1.95, -2.04, 0.04) ab...'' (GoGoGuard''s own
      reading: angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: zoom to 1x answered success'
  direction: gcu
  hex: 8a5e490002100010000000003dff34ff0400010000008f20fcfffeff010000000000000000010143310040000000000000000000000000000000000a000a0000006008000025001ec4
  expect:
    order: 37
    command: zoom_to
    state: 0
    main:
      mode: 16
      rel_angle_x: -195
      rel_angle_y: -204
      rel_angle_z: 4
      abs_pitch: 0
      abs_yaw: 8335
      ang_vel_x: -4
      ang_vel_y: -2
      ang_vel_z: 1
    sub:
      header: 1
      pod_code: 49
- id: gogoguard-z1pro-null-signed-yaw
  peer: gogoguard
  provenance:
    repo: crb12546/gogoguard_dog_end
    path: z1pro_rear_limit_test/status.txt
    commit: b5b87fc15c67afcc0633c0a635afb90b36b222ca
    where: 'line 4: ''send[1] probe: len=72 version=2 mode=16 command=0 status=86 rel_xyz_deg=(-8.15, -1.91, 138.96) ...'' (GoGoGuard''s own reading:
      angles / 100, rates / 10)'
  means: 'A real Z-1Pro''s answer: after angle control to yaw 140 deg (relative yaw 138.96 deg), absolute yaw 51552 (515.52 deg unsigned)'
  direction: gcu
  hex: 8a5e48000210001000000000d1fc41ff48362500050060c9fbfff7ff070000000000000000010143310040000000000000000000000000000000000a000a00000060080000005675
  expect:
    order: 0
    command: 'null'
    state: null
    main:
      mode: 16
      rel_angle_x: -815
      rel_angle_y: -191
      rel_angle_z: 13896
      abs_pitch: 5
      abs_yaw: 51552
      ang_vel_x: -5
      ang_vel_y: -9
      ang_vel_z: 7
    sub:
      header: 1
      pod_code: 49
  deviations:
  - rule: 'GCU main frame, bytes 22-23: absolute yaw angle of camera, U16, [0, 36000)'
    peer_does: 'the pod writes a value outside the range; read as a signed 16-bit value, 51552 is -139.84 deg (skyresq''s notes report the same
      of a Z-1 Mini: -30 deg came back as 0xF43C)'
    codecs: decode the raw 51552 and re-encode it byte for byte; range_violations() names gcu_main.abs_yaw
streams:
- id: ardupilot-uart-tx
  peer: ardupilot
  file: peers-ardupilot-tx.bin
  sha256: 343837a533223dddc20b442aa7ba1dc3b2b95dabff76c79211e1d39a3aaf277b
  means: 'What ArduPilot writes to the pod''s UART in 3 s at 50 Hz: send_target_angles() every tick (pitch slewing from -30 deg, body yaw from
    45 deg, heading from 240 deg, GNSS time advancing 20 ms), and in between take_picture (tick 10), record start (20) and stop (40), zoom in
    (50), stop (60), out (70), stop (80), auto focus (90), set_lens 0, 1, 2 (100, 110, 120)'
  packets: 161
  orders:
    16: 150
    32: 1
    33: 2
    34: 1
    35: 1
    36: 2
    38: 1
    116: 3

