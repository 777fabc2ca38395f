// Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
// The packet inspector: finds the packets of a hex paste, a raw UART dump or a pcap/pcapng
// capture as xfgcu's StreamParser does, decodes them from the spec's tables below (every
// protocol version, the same checks and error kinds as the generated codecs), and shows each
// packet's field tree beside its bytes. A classic script with no dependencies: it works from
// file:// and offline.
"use strict";

const SPEC = {"crc":{"init":0,"name":"CRC-16/XMODEM","poly":4129,"xor_out":0},"packet":{"length_offset":2,"max_length":257,"min_length":72,"order_offset":69,"payload_offset":70,"version_offset":4},"protocols":[{"commands":[{"failedCameras":false,"hasState":false,"name":"null","order":0,"params":[],"states":{},"title":"Null"},{"failedCameras":false,"hasState":true,"name":"calibration","order":1,"params":[],"states":{"0":"success","1":"fail","2":"operating"},"title":"Calibration"},{"failedCameras":false,"hasState":true,"name":"neutral","order":3,"params":[],"states":{"0":"success","1":"fail"},"title":"Neutral"},{"failedCameras":false,"hasState":true,"name":"fpv","order":16,"params":[],"states":{"0":"success","1":"fail"},"title":"FPV"},{"failedCameras":false,"hasState":true,"name":"head_lock","order":17,"params":[],"states":{"0":"success","1":"fail"},"title":"Head lock"},{"failedCameras":false,"hasState":true,"name":"head_follow","order":18,"params":[],"states":{"0":"success","1":"fail"},"title":"Head follow"},{"failedCameras":false,"hasState":true,"name":"orthoview","order":19,"params":[],"states":{"0":"success","1":"fail"},"title":"Orthoview"},{"failedCameras":false,"hasState":true,"name":"euler_control","order":20,"params":[],"states":{"0":"success","1":"fail"},"title":"Euler angle control"},{"failedCameras":false,"hasState":true,"name":"gaze_guide","order":21,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of the point of interest (PP PP PP PP)","enum":null,"name":"lon","offset":0,"ranges":[],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of the point of interest (QQ QQ QQ QQ)","enum":null,"name":"lat","offset":4,"ranges":[],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of the point of interest, 1 mm (RR RR RR RR)","enum":null,"name":"alt","offset":8,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"}],"states":{"0":"success","1":"fail"},"title":"Gaze (geo-coordinates guide)"},{"failedCameras":false,"hasState":true,"name":"gaze_lock","order":22,"params":[],"states":{"0":"success","1":"fail"},"title":"Gaze (geo-target lock)"},{"failedCameras":false,"hasState":true,"name":"track","order":23,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT","enum":"track_action","name":"action","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame top-left corner, horizontal","enum":null,"name":"x0","offset":2,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame top-left corner, vertical","enum":null,"name":"y0","offset":4,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame lower-right corner, horizontal","enum":null,"name":"x1","offset":6,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame lower-right corner, vertical","enum":null,"name":"y1","offset":8,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","1":"fail"},"title":"Track"},{"failedCameras":false,"hasState":true,"name":"click_to_aim","order":26,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target, horizontal screen coordinate","enum":null,"name":"x","offset":1,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target, vertical screen coordinate","enum":null,"name":"y","offset":3,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","1":"fail"},"title":"Click to aim"},{"failedCameras":true,"hasState":true,"name":"shutter","order":32,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Shutter"},{"failedCameras":true,"hasState":true,"name":"record","order":33,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Start/stop recording"},{"failedCameras":true,"hasState":true,"name":"zoom_in","order":34,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom in continuously"},{"failedCameras":true,"hasState":true,"name":"zoom_out","order":35,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom out continuously"},{"failedCameras":true,"hasState":true,"name":"zoom_stop","order":36,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom stop"},{"failedCameras":true,"hasState":true,"name":"zoom_to","order":37,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"ZZ: negative = rate in 0.1x; positive = ratio of the zoom range","enum":null,"name":"zoom","offset":1,"ranges":[[-32768,-10],[1,10000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""}],"states":{"0":"success"},"title":"Zoom to specified rate"},{"failedCameras":false,"hasState":true,"name":"focus","order":38,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Focus"},{"failedCameras":false,"hasState":true,"name":"palette","order":42,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT: desired palette mode; 0x00 - next palette option","enum":null,"name":"palette","offset":1,"ranges":[[0,100]],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","2":"fail"},"title":"Palette"},{"failedCameras":false,"hasState":true,"name":"night_vision","order":43,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"night_vision_mode","name":"mode","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Night vision"},{"failedCameras":false,"hasState":true,"name":"osd","order":115,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)","enum":"on_off","name":"display","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"OSD"},{"failedCameras":false,"hasState":true,"name":"pip","order":116,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: 0x00 - next pic-in-pic option (the only value before V2.0.5)","enum":null,"name":"mode","offset":0,"ranges":[[0,0]],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Pic-in-pic"},{"failedCameras":false,"hasState":true,"name":"lighting","order":128,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: lighting intensity; 0 switches the light off (the example)","enum":null,"name":"intensity","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Lighting"},{"failedCameras":false,"hasState":true,"name":"ranging","order":129,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"ranging_mode","name":"mode","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Continuous ranging"}],"directions":{"gcu":{"header":[138,94],"main":"gcu_main","sub":"gcu_sub"},"host":{"header":[168,229],"main":"host_main","sub":"host_sub"}},"document":"2.0.2","enums":{"night_vision_mode":{"0":"off","1":"on","2":"auto"},"on_off":{"0":"off","1":"on"},"pod_code":{"0":"z_6a","2":"z_6c","25":"z_8rb","26":"z_8rc","31":"z_9b_v3","40":"d_80ai","41":"d_90ai","44":"d_80pro","45":"d_90pro_ta","49":"z_1pro","50":"z_1mini","52":"z_2mini","53":"d_125ai_t","55":"d_90de","57":"d_125ai_v","58":"z_9b_v4_t","59":"z_9b_v4_v","60":"d_90pro_va","61":"d_90pro_t","62":"d_90pro_v"},"pod_mode":{"16":"fpv","17":"head_lock","18":"head_follow","19":"orthoview","20":"euler_control","22":"gaze","23":"track"},"ranging_mode":{"0":"off","2":"on"},"sub_request":{"0":"none","1":"sub_frame_1"},"track_action":{"0":"exit","1":"start"}},"frames":{"gcu_main":{"doc":"Main data frame from the GCU.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Pod operating mode.","enum":"pod_mode","name":"mode","offset":5,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[{"doc":"0 - tracking fail; 1 - tracking success","lsb":0,"name":"tracking_success","reserved":false,"width":1},{"doc":"Reserved","lsb":1,"name":"reserved_b1_6","reserved":true,"width":6},{"doc":"0 - range and target coordinate invalid; 1 - valid","lsb":7,"name":"range_valid","reserved":false,"width":1},{"doc":"0 - ranging off; 1 - ranging on","lsb":8,"name":"ranging_on","reserved":false,"width":1},{"doc":"0 - night vision off; 1 - night vision on","lsb":9,"name":"night_vision_on","reserved":false,"width":1},{"doc":"0 - lighting off; 1 - lighting on","lsb":10,"name":"lighting_on","reserved":false,"width":1},{"doc":"Reserved (exposure mode before V0.1)","lsb":11,"name":"reserved_b11","reserved":true,"width":1},{"doc":"0 - downward power-on; 1 - upward power-on","lsb":12,"name":"upward_power_on","reserved":false,"width":1},{"doc":"Reserved","lsb":13,"name":"reserved_b13_15","reserved":true,"width":3}],"cameraMask":false,"const":null,"doc":"Pod status (named camera status before V2.0.5).","enum":null,"name":"camera_status","offset":6,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Horizontal target-missing; origin at the screen centre, rightward positive.","enum":null,"name":"miss_horizontal","offset":8,"ranges":[[-1000,1000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Vertical target-missing; origin at the screen centre, downward positive.","enum":null,"name":"miss_vertical","offset":10,"ranges":[[-1000,1000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4.","enum":null,"name":"rel_angle_x","offset":12,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Y-axis angle of the camera relative to the carrier.","enum":null,"name":"rel_angle_y","offset":14,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Z-axis angle of the camera relative to the carrier.","enum":null,"name":"rel_angle_z","offset":16,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute roll angle of camera; depends on the carrier's INS data.","enum":null,"name":"abs_roll","offset":18,"ranges":[[-9000,9000]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute pitch angle of camera, [-18000,18000).","enum":null,"name":"abs_pitch","offset":20,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed.","enum":null,"name":"abs_yaw","offset":22,"ranges":[[0,35999]],"reserved":false,"scale":0.01,"size":2,"type":"u16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"X-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_x","offset":24,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Y-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_y","offset":26,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Z-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_z","offset":28,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved","enum":null,"name":"reserved_30_36","offset":30,"ranges":[],"reserved":true,"scale":null,"size":7,"type":"bytes","unit":""}],"offset":5,"size":32},"gcu_sub":{"doc":"Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an illegal sub-frame header was requested.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Sub-frame header, 0x01","enum":null,"name":"header","offset":37,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Hardware version (0x1F reads 3.1).","enum":null,"name":"hw_version","offset":38,"ranges":[],"reserved":false,"scale":0.1,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Firmware version (0x32 reads 5.0).","enum":null,"name":"fw_version","offset":39,"ranges":[],"reserved":false,"scale":0.1,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Pod code, Appendix 7.","enum":"pod_code","name":"pod_code","offset":40,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved (error code since V2.0.5)","enum":null,"name":"reserved_41_42","offset":41,"ranges":[],"reserved":true,"scale":null,"size":2,"type":"bytes","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Distance from target, from the range finder. -1 m or 0 m means an invalid measurement.","enum":null,"name":"target_distance","offset":43,"ranges":[],"reserved":false,"scale":0.1,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of target; depends on the carrier's INS data.","enum":null,"name":"target_lon","offset":47,"ranges":[[-1800000000,1800000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of target; depends on the carrier's INS data.","enum":null,"name":"target_lat","offset":51,"ranges":[[-900000000,900000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of target, resolution 1 mm; depends on the carrier's INS data.","enum":null,"name":"target_alt","offset":55,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Current zoom rate of camera 1 (the visible-light zoom camera by default).","enum":null,"name":"zoom_cam1","offset":59,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"u16","unit":"x"},{"bits":[],"cameraMask":false,"const":null,"doc":"Current zoom rate of camera 2 (the thermal camera by default).","enum":null,"name":"zoom_cam2","offset":61,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"u16","unit":"x"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved (thermal camera status, camera status and time zone since V2.0.5)","enum":null,"name":"reserved_63_68","offset":63,"ranges":[],"reserved":true,"scale":null,"size":6,"type":"bytes","unit":""}],"offset":37,"size":32},"host_main":{"doc":"Main data frame from the host computer. Bytes 12-29 are very important: incorrect data cause errors in the pod's attitude calculation.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Roll control value; its meaning depends on the pod operating mode (see control_values and each control mode command). Works only in modes that use it.","enum":null,"name":"roll_control","offset":5,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Pitch control value; meaning per operating mode.","enum":null,"name":"pitch_control","offset":7,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Yaw control value; meaning per operating mode.","enum":null,"name":"yaw_control","offset":9,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[{"doc":"0 - carrier's INS invalid; 1 - carrier's INS valid","lsb":0,"name":"ins_valid","reserved":false,"width":1},{"doc":"Reserved, 0","lsb":1,"name":"reserved_b1","reserved":true,"width":1},{"doc":"0 - control values invalid; 1 - control values valid","lsb":2,"name":"control_valid","reserved":false,"width":1},{"doc":"Reserved, 0","lsb":3,"name":"reserved_b3_7","reserved":true,"width":5}],"cameraMask":false,"const":null,"doc":"Status","enum":null,"name":"status","offset":11,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute roll angle of carrier, Euler angle, [-18000,18000). Carrier coordinate system per Appendix 3 (the document's Appendix 2 reference).","enum":null,"name":"carrier_roll","offset":12,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute pitch angle of carrier, Euler angle, [-9000,9000].","enum":null,"name":"carrier_pitch","offset":14,"ranges":[[-9000,9000]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute yaw angle of carrier, Euler angle, [0,36000).","enum":null,"name":"carrier_yaw","offset":16,"ranges":[[0,35999]],"reserved":false,"scale":0.01,"size":2,"type":"u16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Northward acceleration of carrier, northwards positive. The three accelerations are all 0 while the carrier flies straight at constant speed.","enum":null,"name":"carrier_accel_north","offset":18,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Eastward acceleration of carrier, eastwards positive.","enum":null,"name":"carrier_accel_east","offset":20,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Upward acceleration of carrier, upwards positive.","enum":null,"name":"carrier_accel_up","offset":22,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Northward velocity of carrier, northwards positive.","enum":null,"name":"carrier_vel_north","offset":24,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Eastward velocity of carrier, eastwards positive.","enum":null,"name":"carrier_vel_east","offset":26,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Upward velocity of carrier, upwards positive.","enum":null,"name":"carrier_vel_up","offset":28,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Request code of sub frame: the header of the requested sub data frame from the GCU.","enum":"sub_request","name":"sub_request","offset":30,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved, 0x00","enum":null,"name":"reserved_31_36","offset":31,"ranges":[],"reserved":true,"scale":null,"size":6,"type":"bytes","unit":""}],"offset":5,"size":32},"host_sub":{"doc":"Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there is no sub-frame data.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Sub-frame header, 0x01","enum":null,"name":"header","offset":37,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of carrier.","enum":null,"name":"carrier_lon","offset":38,"ranges":[[-1800000000,1800000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of carrier.","enum":null,"name":"carrier_lat","offset":42,"ranges":[[-900000000,900000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of carrier, resolution 1 mm.","enum":null,"name":"carrier_alt","offset":46,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Available satellites.","enum":null,"name":"satellites","offset":50,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"GNSS time of week in milliseconds (the table says 'GNSS microsecond').","enum":null,"name":"gnss_time_ms","offset":51,"ranges":[[0,604799999]],"reserved":false,"scale":0.001,"size":4,"type":"u32","unit":"s"},{"bits":[],"cameraMask":false,"const":null,"doc":"GNSS week.","enum":null,"name":"gnss_week","offset":55,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Relative height, resolution 1 mm. May be 0 if unneeded.","enum":null,"name":"relative_height","offset":57,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved, 0x00","enum":null,"name":"reserved_61_68","offset":61,"ranges":[],"reserved":true,"scale":null,"size":8,"type":"bytes","unit":""}],"offset":37,"size":32}},"models":{"0":"Z-6A","2":"Z-6C","25":"Z-8RB","26":"Z-8RC","31":"Z-9B_V3","40":"D-80AI","41":"D-90AI","44":"D-80Pro","45":"D-90Pro(TA)","49":"Z-1Pro","50":"Z-1Mini","52":"Z-2Mini","53":"D-125AI(T)","55":"D-90DE","57":"D-125AI(V)","58":"Z-9B_V4(T)","59":"Z-9B_V4(V)","60":"D-90Pro(VA)","61":"D-90Pro(T)","62":"D-90Pro(V)"},"name":"V0.1","version":1},{"commands":[{"failedCameras":false,"hasState":false,"name":"null","order":0,"params":[],"states":{},"title":"Null"},{"failedCameras":false,"hasState":true,"name":"calibration","order":1,"params":[],"states":{"0":"success","1":"fail","2":"operating"},"title":"Calibration"},{"failedCameras":false,"hasState":true,"name":"neutral","order":3,"params":[],"states":{"0":"success","1":"fail"},"title":"Neutral"},{"failedCameras":false,"hasState":true,"name":"osd_coordinate","order":6,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"osd_coord_source","name":"coord","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"OSD coordinate"},{"failedCameras":false,"hasState":true,"name":"image_reverse","order":7,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"image_reverse_mode","name":"reverse","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Image auto reverse"},{"failedCameras":false,"hasState":true,"name":"time_zone","order":8,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"Hours from UTC (TT: S8)","enum":null,"name":"zone","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"s8","unit":"h"}],"states":{"0":"success","1":"fail"},"title":"Time zone"},{"failedCameras":false,"hasState":true,"name":"angle_control","order":16,"params":[],"states":{"0":"success","1":"fail"},"title":"Angle control"},{"failedCameras":false,"hasState":true,"name":"head_lock","order":17,"params":[],"states":{"0":"success","1":"fail"},"title":"Head lock"},{"failedCameras":false,"hasState":true,"name":"head_follow","order":18,"params":[],"states":{"0":"success","1":"fail"},"title":"Head follow"},{"failedCameras":false,"hasState":true,"name":"orthoview","order":19,"params":[],"states":{"0":"success","1":"fail"},"title":"Orthoview"},{"failedCameras":false,"hasState":true,"name":"euler_control","order":20,"params":[],"states":{"0":"success","1":"fail"},"title":"Euler angle control"},{"failedCameras":false,"hasState":true,"name":"gaze_guide","order":21,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of the point of interest (PP PP PP PP)","enum":null,"name":"lon","offset":0,"ranges":[],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of the point of interest (QQ QQ QQ QQ)","enum":null,"name":"lat","offset":4,"ranges":[],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of the point of interest, 1 mm (RR RR RR RR)","enum":null,"name":"alt","offset":8,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"}],"states":{"0":"success","1":"fail"},"title":"Gaze (geo-coordinates guide)"},{"failedCameras":false,"hasState":true,"name":"gaze_lock","order":22,"params":[],"states":{"0":"success","1":"fail"},"title":"Gaze (geo-target lock)"},{"failedCameras":false,"hasState":true,"name":"track","order":23,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT","enum":"track_action","name":"action","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame top-left corner, horizontal","enum":null,"name":"x0","offset":2,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame top-left corner, vertical","enum":null,"name":"y0","offset":4,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame lower-right corner, horizontal","enum":null,"name":"x1","offset":6,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target frame lower-right corner, vertical","enum":null,"name":"y1","offset":8,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","1":"fail"},"title":"Track"},{"failedCameras":false,"hasState":true,"name":"click_to_aim","order":26,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target, horizontal screen coordinate","enum":null,"name":"x","offset":1,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Target, vertical screen coordinate","enum":null,"name":"y","offset":3,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","1":"fail"},"title":"Click to aim"},{"failedCameras":false,"hasState":true,"name":"fpv","order":28,"params":[],"states":{"0":"success","1":"fail"},"title":"FPV"},{"failedCameras":true,"hasState":true,"name":"shutter","order":32,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Shutter"},{"failedCameras":true,"hasState":true,"name":"record","order":33,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate (the cell is illegible, see E-SHUTTER-RECORD-PARAM)","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Start/stop recording"},{"failedCameras":true,"hasState":true,"name":"zoom_in","order":34,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom in continuously"},{"failedCameras":true,"hasState":true,"name":"zoom_out","order":35,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom out continuously"},{"failedCameras":true,"hasState":true,"name":"zoom_stop","order":36,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success"},"title":"Zoom stop"},{"failedCameras":true,"hasState":true,"name":"zoom_to","order":37,"params":[{"bits":[],"cameraMask":true,"const":null,"doc":"KK: cameras to operate","enum":null,"name":"cameras","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"ZZ: negative = rate in 0.1x; positive = ratio of the zoom range","enum":null,"name":"zoom","offset":1,"ranges":[[-32768,-10],[1,10000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""}],"states":{"0":"success"},"title":"Zoom to specified rate"},{"failedCameras":false,"hasState":true,"name":"focus","order":38,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Focus"},{"failedCameras":false,"hasState":true,"name":"palette","order":42,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT: desired palette mode; 0x00 - next palette option","enum":null,"name":"palette","offset":1,"ranges":[[0,10]],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","2":"fail"},"title":"Palette"},{"failedCameras":false,"hasState":true,"name":"night_vision","order":43,"params":[{"bits":[],"cameraMask":false,"const":1,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"night_vision_mode","name":"mode","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Night vision"},{"failedCameras":false,"hasState":true,"name":"area_temp","order":48,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT: area temperature measurement off/on","enum":"on_off","name":"action","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Top-left corner, horizontal","enum":null,"name":"x0","offset":2,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Top-left corner, vertical","enum":null,"name":"y0","offset":4,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Lower-right corner, horizontal","enum":null,"name":"x1","offset":6,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Lower-right corner, vertical","enum":null,"name":"y1","offset":8,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","2":"fail"},"title":"Area temperature measurement"},{"failedCameras":false,"hasState":true,"name":"temp_alert","order":49,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT: temperature alert off/on","enum":"on_off","name":"action","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"High alert temperature","enum":null,"name":"high","offset":2,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"degC"},{"bits":[],"cameraMask":false,"const":null,"doc":"Low alert temperature","enum":null,"name":"low","offset":4,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"degC"}],"states":{"0":"success","2":"fail"},"title":"Temperature alert"},{"failedCameras":false,"hasState":true,"name":"isotherm","order":50,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT","enum":"isotherm_mode","name":"mode","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"High temperature threshold","enum":null,"name":"high","offset":2,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"degC"},{"bits":[],"cameraMask":false,"const":null,"doc":"Low temperature threshold","enum":null,"name":"low","offset":4,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"degC"}],"states":{"0":"success","2":"fail"},"title":"Isotherm"},{"failedCameras":false,"hasState":true,"name":"spot_temp","order":51,"params":[{"bits":[],"cameraMask":false,"const":2,"doc":"","enum":null,"name":"","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"TT: spot temperature measurement off/on","enum":"on_off","name":"action","offset":1,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Measurement point, horizontal screen coordinate","enum":null,"name":"x","offset":2,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Measurement point, vertical screen coordinate","enum":null,"name":"y","offset":4,"ranges":[[0,10000]],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""}],"states":{"0":"success","2":"fail"},"title":"Spot temperature measurement"},{"failedCameras":false,"hasState":true,"name":"osd","order":115,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)","enum":"on_off","name":"display","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"OSD"},{"failedCameras":false,"hasState":true,"name":"pip","order":116,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option","enum":null,"name":"mode","offset":0,"ranges":[[0,4]],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Pic-in-pic"},{"failedCameras":false,"hasState":true,"name":"detection","order":117,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"on_off","name":"enable","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Target detection"},{"failedCameras":false,"hasState":true,"name":"digital_zoom","order":118,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"on_off","name":"enable","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Zoom camera digital zoom"},{"failedCameras":false,"hasState":true,"name":"lighting","order":128,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"TT: lighting intensity; 0 switches the light off (the example)","enum":null,"name":"intensity","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Lighting"},{"failedCameras":false,"hasState":true,"name":"ranging","order":129,"params":[{"bits":[],"cameraMask":false,"const":null,"doc":"","enum":"ranging_mode","name":"mode","offset":0,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""}],"states":{"0":"success","1":"fail"},"title":"Continuous ranging"}],"directions":{"gcu":{"header":[138,94],"main":"gcu_main","sub":"gcu_sub"},"host":{"header":[168,229],"main":"host_main","sub":"host_sub"}},"document":"2.0.6","enums":{"image_reverse_mode":{"0":"auto_on","1":"auto_off"},"isotherm_mode":{"0":"off","1":"interval"},"night_vision_mode":{"0":"off","1":"on","2":"auto"},"on_off":{"0":"off","1":"on"},"osd_coord_source":{"0":"carrier","1":"target"},"pod_code":{"0":"z_6a","2":"z_6c","25":"z_8rb","26":"z_8rc","31":"z_9b_v3","40":"d_80ai","41":"d_90ai","44":"d_80pro","45":"d_90pro_ta","49":"z_1pro","50":"z_1mini","52":"z_2mini","53":"d_125ai_t","55":"d_90de","57":"d_125ai_v","58":"z_9b_v4_t","59":"z_9b_v4_v","60":"d_90pro_va","61":"d_90pro_t","62":"d_90pro_v"},"pod_mode":{"16":"angle_control","17":"head_lock","18":"head_follow","19":"orthoview","20":"euler_control","22":"gaze","23":"track","28":"fpv"},"ranging_mode":{"0":"off","2":"on"},"sub_request":{"0":"none","1":"sub_frame_1"},"track_action":{"0":"exit","1":"start"}},"frames":{"gcu_main":{"doc":"Main data frame from the GCU.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Pod operating mode.","enum":"pod_mode","name":"mode","offset":5,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[{"doc":"0 - tracking fail; 1 - tracking success","lsb":0,"name":"tracking_success","reserved":false,"width":1},{"doc":"Reserved","lsb":1,"name":"reserved_b1_6","reserved":true,"width":6},{"doc":"0 - range and target coordinate invalid; 1 - valid","lsb":7,"name":"range_valid","reserved":false,"width":1},{"doc":"0 - ranging off; 1 - ranging on","lsb":8,"name":"ranging_on","reserved":false,"width":1},{"doc":"0 - night vision off; 1 - night vision on","lsb":9,"name":"night_vision_on","reserved":false,"width":1},{"doc":"0 - lighting off; 1 - lighting on","lsb":10,"name":"lighting_on","reserved":false,"width":1},{"doc":"Reserved (exposure mode before V0.1)","lsb":11,"name":"reserved_b11","reserved":true,"width":1},{"doc":"0 - downward power-on; 1 - upward power-on","lsb":12,"name":"upward_power_on","reserved":false,"width":1},{"doc":"Reserved","lsb":13,"name":"reserved_b13_15","reserved":true,"width":3}],"cameraMask":false,"const":null,"doc":"Pod status (named camera status before V2.0.5).","enum":null,"name":"pod_status","offset":6,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Horizontal target-missing; origin at the screen centre, rightward positive.","enum":null,"name":"miss_horizontal","offset":8,"ranges":[[-1000,1000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Vertical target-missing; origin at the screen centre, downward positive.","enum":null,"name":"miss_vertical","offset":10,"ranges":[[-1000,1000]],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"X-axis angle of the camera relative to the carrier, [-18000,18000). From the motor encoders, independent of the carrier's INS. Camera coordinate system and rotate order per Appendix 4.","enum":null,"name":"rel_angle_x","offset":12,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Y-axis angle of the camera relative to the carrier.","enum":null,"name":"rel_angle_y","offset":14,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Z-axis angle of the camera relative to the carrier.","enum":null,"name":"rel_angle_z","offset":16,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute roll angle of camera; depends on the carrier's INS data.","enum":null,"name":"abs_roll","offset":18,"ranges":[[-9000,9000]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute pitch angle of camera, [-18000,18000).","enum":null,"name":"abs_pitch","offset":20,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute yaw angle of camera, [0,36000). Two real pods have sent it signed.","enum":null,"name":"abs_yaw","offset":22,"ranges":[[0,35999]],"reserved":false,"scale":0.01,"size":2,"type":"u16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"X-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_x","offset":24,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Y-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_y","offset":26,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Z-axis absolute angular velocity of camera.","enum":null,"name":"ang_vel_z","offset":28,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved","enum":null,"name":"reserved_30_36","offset":30,"ranges":[],"reserved":true,"scale":null,"size":7,"type":"bytes","unit":""}],"offset":5,"size":32},"gcu_sub":{"doc":"Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an illegal sub-frame header was requested.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Sub-frame header, 0x01","enum":null,"name":"header","offset":37,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Hardware version (0x1F reads 3.1).","enum":null,"name":"hw_version","offset":38,"ranges":[],"reserved":false,"scale":0.1,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Firmware version (0x32 reads 5.0).","enum":null,"name":"fw_version","offset":39,"ranges":[],"reserved":false,"scale":0.1,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Pod code, Appendix 7.","enum":"pod_code","name":"pod_code","offset":40,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[{"doc":"Reserved","lsb":0,"name":"reserved_b0_6","reserved":true,"width":7},{"doc":"Pod hardware error","lsb":7,"name":"pod_hw_error","reserved":false,"width":1},{"doc":"Reserved","lsb":8,"name":"reserved_b8_12","reserved":true,"width":5},{"doc":"MAVLink communication frequency anomaly","lsb":13,"name":"mavlink_freq_anomaly","reserved":false,"width":1},{"doc":"GNSS unpositioned","lsb":14,"name":"gnss_unpositioned","reserved":false,"width":1},{"doc":"GCU hardware error","lsb":15,"name":"gcu_hw_error","reserved":false,"width":1}],"cameraMask":false,"const":null,"doc":"Error code (since V2.0.5).","enum":null,"name":"error_code","offset":41,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Distance from target, from the range finder. -1 m or 0 m means an invalid measurement.","enum":null,"name":"target_distance","offset":43,"ranges":[],"reserved":false,"scale":0.1,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of target; depends on the carrier's INS data.","enum":null,"name":"target_lon","offset":47,"ranges":[[-1800000000,1800000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of target; depends on the carrier's INS data.","enum":null,"name":"target_lat","offset":51,"ranges":[[-900000000,900000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of target, resolution 1 mm; depends on the carrier's INS data.","enum":null,"name":"target_alt","offset":55,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Current zoom rate of camera 1 (the visible-light zoom camera by default).","enum":null,"name":"zoom_cam1","offset":59,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"u16","unit":"x"},{"bits":[],"cameraMask":false,"const":null,"doc":"Current zoom rate of camera 2 (the thermal camera by default).","enum":null,"name":"zoom_cam2","offset":61,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"u16","unit":"x"},{"bits":[{"doc":"Low temperature alert","lsb":0,"name":"low_temp_alert","reserved":false,"width":1},{"doc":"High temperature alert","lsb":1,"name":"high_temp_alert","reserved":false,"width":1},{"doc":"Reserved","lsb":2,"name":"reserved_b2","reserved":true,"width":1},{"doc":"0 - spot temperature measurement off; 1 - on","lsb":3,"name":"spot_temp_on","reserved":false,"width":1},{"doc":"0 - isotherm off; 1 - on","lsb":4,"name":"isotherm_on","reserved":false,"width":1},{"doc":"0 - temperature alert off; 1 - on","lsb":5,"name":"temp_alert_on","reserved":false,"width":1},{"doc":"0 - area temperature measurement off; 1 - on","lsb":6,"name":"area_temp_on","reserved":false,"width":1},{"doc":"0 - temperature measurement unavailable; 1 - available","lsb":7,"name":"temp_measure_available","reserved":false,"width":1}],"cameraMask":false,"const":null,"doc":"Thermal camera status (since V2.0.5).","enum":null,"name":"thermal_status","offset":63,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[{"doc":"Pic-in-pic mode (unsigned)","lsb":0,"name":"pip_mode","reserved":false,"width":3},{"doc":"Reserved","lsb":3,"name":"reserved_b3","reserved":true,"width":1},{"doc":"0 - not recording; 1 - recording","lsb":4,"name":"recording","reserved":false,"width":1},{"doc":"Reserved","lsb":5,"name":"reserved_b5_10","reserved":true,"width":6},{"doc":"0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter)","lsb":11,"name":"image_reverse_off","reserved":false,"width":1},{"doc":"0 - OSD displays the carrier's coordinate; 1 - the target's","lsb":12,"name":"osd_target_coord","reserved":false,"width":1},{"doc":"0 - OSD off; 1 - OSD on","lsb":13,"name":"osd_on","reserved":false,"width":1},{"doc":"0 - digital zoom off; 1 - on","lsb":14,"name":"digital_zoom_on","reserved":false,"width":1},{"doc":"0 - target detection off; 1 - on","lsb":15,"name":"detection_on","reserved":false,"width":1}],"cameraMask":false,"const":null,"doc":"Camera status (since V2.0.5).","enum":null,"name":"camera_status","offset":64,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"u16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Time zone, hours from UTC (since V2.0.5).","enum":null,"name":"time_zone","offset":66,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"s8","unit":"h"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved","enum":null,"name":"reserved_67_68","offset":67,"ranges":[],"reserved":true,"scale":null,"size":2,"type":"bytes","unit":""}],"offset":37,"size":32},"host_main":{"doc":"Main data frame from the host computer. Bytes 12-29 are very important: incorrect data cause errors in the pod's attitude calculation.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Roll control value; its meaning depends on the pod operating mode (see control_values and each control mode command). Works only in modes that use it.","enum":null,"name":"roll_control","offset":5,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Pitch control value; meaning per operating mode.","enum":null,"name":"pitch_control","offset":7,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Yaw control value; meaning per operating mode.","enum":null,"name":"yaw_control","offset":9,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[{"doc":"0 - carrier's INS invalid; 1 - carrier's INS valid","lsb":0,"name":"ins_valid","reserved":false,"width":1},{"doc":"Reserved, 0","lsb":1,"name":"reserved_b1","reserved":true,"width":1},{"doc":"0 - control values invalid; 1 - control values valid","lsb":2,"name":"control_valid","reserved":false,"width":1},{"doc":"Reserved, 0","lsb":3,"name":"reserved_b3_7","reserved":true,"width":5}],"cameraMask":false,"const":null,"doc":"Status","enum":null,"name":"status","offset":11,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute roll angle of carrier, Euler angle, [-18000,18000). Carrier coordinate system per Appendix 3 (the document's Appendix 2 reference).","enum":null,"name":"carrier_roll","offset":12,"ranges":[[-18000,17999]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute pitch angle of carrier, Euler angle, [-9000,9000].","enum":null,"name":"carrier_pitch","offset":14,"ranges":[[-9000,9000]],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Absolute yaw angle of carrier, Euler angle, [0,36000).","enum":null,"name":"carrier_yaw","offset":16,"ranges":[[0,35999]],"reserved":false,"scale":0.01,"size":2,"type":"u16","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Northward acceleration of carrier, northwards positive. The three accelerations are all 0 while the carrier flies straight at constant speed.","enum":null,"name":"carrier_accel_north","offset":18,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Eastward acceleration of carrier, eastwards positive.","enum":null,"name":"carrier_accel_east","offset":20,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Upward acceleration of carrier, upwards positive.","enum":null,"name":"carrier_accel_up","offset":22,"ranges":[],"reserved":false,"scale":0.01,"size":2,"type":"s16","unit":"m/s^2"},{"bits":[],"cameraMask":false,"const":null,"doc":"Northward velocity of carrier, northwards positive.","enum":null,"name":"carrier_vel_north","offset":24,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Eastward velocity of carrier, eastwards positive.","enum":null,"name":"carrier_vel_east","offset":26,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Upward velocity of carrier, upwards positive.","enum":null,"name":"carrier_vel_up","offset":28,"ranges":[],"reserved":false,"scale":0.1,"size":2,"type":"s16","unit":"m/s"},{"bits":[],"cameraMask":false,"const":null,"doc":"Request code of sub frame: the header of the requested sub data frame from the GCU.","enum":"sub_request","name":"sub_request","offset":30,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved, 0x00","enum":null,"name":"reserved_31_36","offset":31,"ranges":[],"reserved":true,"scale":null,"size":6,"type":"bytes","unit":""}],"offset":5,"size":32},"host_sub":{"doc":"Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there is no sub-frame data.","fields":[{"bits":[],"cameraMask":false,"const":null,"doc":"Sub-frame header, 0x01","enum":null,"name":"header","offset":37,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Longitude of carrier.","enum":null,"name":"carrier_lon","offset":38,"ranges":[[-1800000000,1800000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Latitude of carrier.","enum":null,"name":"carrier_lat","offset":42,"ranges":[[-900000000,900000000]],"reserved":false,"scale":1e-07,"size":4,"type":"s32","unit":"deg"},{"bits":[],"cameraMask":false,"const":null,"doc":"Altitude of carrier, resolution 1 mm.","enum":null,"name":"carrier_alt","offset":46,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Available satellites.","enum":null,"name":"satellites","offset":50,"ranges":[],"reserved":false,"scale":null,"size":1,"type":"u8","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"GNSS time of week in milliseconds (the table says 'GNSS microsecond').","enum":null,"name":"gnss_time_ms","offset":51,"ranges":[[0,604799999]],"reserved":false,"scale":0.001,"size":4,"type":"u32","unit":"s"},{"bits":[],"cameraMask":false,"const":null,"doc":"GNSS week.","enum":null,"name":"gnss_week","offset":55,"ranges":[],"reserved":false,"scale":null,"size":2,"type":"s16","unit":""},{"bits":[],"cameraMask":false,"const":null,"doc":"Relative height, resolution 1 mm. May be 0 if unneeded.","enum":null,"name":"relative_height","offset":57,"ranges":[],"reserved":false,"scale":0.001,"size":4,"type":"s32","unit":"m"},{"bits":[],"cameraMask":false,"const":null,"doc":"Reserved, 0x00","enum":null,"name":"reserved_61_68","offset":61,"ranges":[],"reserved":true,"scale":null,"size":8,"type":"bytes","unit":""}],"offset":37,"size":32}},"models":{"0":"Z-6A","2":"Z-6C","25":"Z-8RB","26":"Z-8RC","31":"Z-9B_V3","40":"D-80AI","41":"D-90AI","44":"D-80Pro","45":"D-90Pro(TA)","49":"Z-1Pro","50":"Z-1Mini","52":"Z-2Mini","53":"D-125AI(T)","55":"D-90DE","57":"D-125AI(V)","58":"Z-9B_V4(T)","59":"Z-9B_V4(V)","60":"D-90Pro(VA)","61":"D-90Pro(T)","62":"D-90Pro(V)"},"name":"V0.2","version":2}]};

const Inspector = (() => {
  const P = SPEC.packet;
  const NEWEST = SPEC.protocols[SPEC.protocols.length - 1];
  const HOST = NEWEST.directions.host.header;
  const GCU = NEWEST.directions.gcu.header;
  const SIZES = { u8: 1, s8: 1, u16: 2, s16: 2, u32: 4, s32: 4 };
  const LIMITS = { u8: [0, 255], s8: [-128, 127], u16: [0, 65535], s16: [-32768, 32767], u32: [0, 4294967295], s32: [-2147483648, 2147483647] };

  // ---- CRC and integers -------------------------------------------------------------------
  const CRC_TABLE = new Uint16Array(256);
  for (let i = 0; i < 256; i++) {
    let c = i << 8;
    for (let k = 0; k < 8; k++) c = c & 0x8000 ? ((c << 1) ^ SPEC.crc.poly) & 0xffff : (c << 1) & 0xffff;
    CRC_TABLE[i] = c;
  }
  function crc16(data, start, end) {
    let crc = SPEC.crc.init;
    for (let i = start; i < end; i++) crc = ((crc << 8) & 0xffff) ^ CRC_TABLE[((crc >>> 8) ^ data[i]) & 0xff];
    return crc ^ SPEC.crc.xor_out;
  }
  function readInt(data, at, type) {
    let v = 0;
    const n = SIZES[type];
    for (let i = n - 1; i >= 0; i--) v = v * 256 + data[at + i];
    if (type[0] === "s" && v >= 2 ** (8 * n - 1)) v -= 2 ** (8 * n);
    return v;
  }
  function writeInt(data, at, type, value) {
    let v = value < 0 ? value + 2 ** (8 * SIZES[type]) : value;
    for (let i = 0; i < SIZES[type]; i++) {
      data[at + i] = v % 256;
      v = Math.floor(v / 256);
    }
  }
  const hex2 = (b) => b.toString(16).padStart(2, "0");
  const toHex = (data) => Array.from(data, hex2).join("");
  const HEX = (v, w = 2) => "0x" + v.toString(16).toUpperCase().padStart(w, "0");

  // ---- the protocol versions ----------------------------------------------------------------
  const BY_VERSION = new Map();
  for (const proto of SPEC.protocols) {
    const commands = new Map(proto.commands.map((c) => [c.order, c]));
    const limits = { host: new Map(), gcu: new Map() };
    for (const c of proto.commands) {
      limits.host.set(c.order, P.min_length + c.params.reduce((s, p) => s + p.size, 0));
      limits.gcu.set(c.order, P.min_length + (c.hasState ? 1 : 0));
    }
    BY_VERSION.set(proto.version, { proto, commands, limits });
  }
  const secondByte = (first) => (first === HOST[0] ? HOST[1] : first === GCU[0] ? GCU[1] : -1);

  /** The first decode error of exactly one packet, in the codecs' order, or null. */
  function frameError(data) {
    const n = data.length;
    if (n >= 1 && secondByte(data[0]) < 0) return ["bad_header", `byte 0 is ${HEX(data[0])}: not a packet header`];
    if (n >= 2 && data[1] !== secondByte(data[0])) return ["bad_header", "bytes 0-1 are not a packet header"];
    if (n < 4) return ["truncated", `${n} bytes: the header and length need 4`];
    const length = data[2] | (data[3] << 8);
    if (length < P.min_length || length > P.max_length) return ["bad_length", `length field ${length} is outside [${P.min_length}, ${P.max_length}]`];
    if (n < length) return ["truncated", `${n} bytes: the length field says ${length}`];
    if (n > length) return ["bad_length", `${n} bytes: the length field says ${length}`];
    const got = (data[length - 2] << 8) | data[length - 1];
    const crc = crc16(data, 0, length - 2);
    if (crc !== got) return ["bad_crc", `CRC is ${HEX(got, 4)}, the packet's bytes give ${HEX(crc, 4)}`];
    if (!BY_VERSION.has(data[P.version_offset])) return ["unsupported_version", `protocol version byte ${HEX(data[P.version_offset])} is not supported`];
    return null;
  }

  function unitsText(f, raw) {
    const parts = [];
    if (f.scale !== null) {
      const decimals = Math.max(0, -Math.floor(Math.log10(f.scale) + 1e-9));
      parts.push(`${(raw * f.scale).toFixed(decimals)}${f.unit ? " " + f.unit : ""}`);
    } else if (f.unit) {
      parts.push(`${raw} ${f.unit}`);
    }
    return parts;
  }

  /** The node of one field (a frame field or a parameter) at absolute offset `at`. */
  function fieldNode(proto, f, data, at, prefix) {
    const path = `${prefix}.${f.name}`;
    if (f.type === "bytes") {
      const bytes = data.subarray(at, at + f.size);
      return { label: f.name, path, offset: at, size: f.size, value: toHex(bytes), text: f.reserved ? "reserved" : "", doc: f.doc, children: [] };
    }
    const raw = readInt(data, at, f.type);
    const text = unitsText(f, raw);
    if (f.enum) text.push(proto.enums[f.enum][raw] ?? `UNKNOWN_${raw}`);
    if (f.enum === "pod_code" && proto.models[raw]) text.push(proto.models[raw]);
    if (f.cameraMask) text.push(`cameras ${[0, 1, 2, 3, 4, 5, 6, 7].filter((b) => raw & (1 << b)).map((b) => b + 1).join(", ") || "none"}`);
    if (f.ranges.length && !f.ranges.some(([lo, hi]) => raw >= lo && raw <= hi)) text.push(`outside the documented range ${f.ranges.map((r) => `[${r[0]}, ${r[1]}]`).join(" or ")}`);
    const node = { label: f.name, path: f.bits.length ? null : path, offset: at, size: f.size, value: raw, text: text.join(", "), doc: f.doc, children: [] };
    for (const b of f.bits) {
      const v = Math.floor(raw / 2 ** b.lsb) % 2 ** b.width;
      const bits = b.width > 1 ? `bits ${b.lsb}-${b.lsb + b.width - 1}` : `bit ${b.lsb}`;
      node.children.push({ label: b.name, path: `${path}.${b.name}`, offset: at, size: f.size, value: v, text: bits + (b.reserved ? ", reserved" : ""), doc: b.doc, children: [] });
    }
    return node;
  }

  /**
   * Decodes one packet's bytes into a tree of nodes { label, path, offset, size, value, text,
   * children }, with the first error the codecs would give ([kind, message]) or null. The
   * tree shows whatever can be read, also for a packet with an error.
   */
  function decode(data) {
    const error = frameError(data);
    const nodes = [];
    const out = { error, nodes, direction: null, version: null, order: null, command: null };
    if (data.length >= 2 && secondByte(data[0]) === data[1]) {
      out.direction = data[0] === HOST[0] ? "host" : "gcu";
      nodes.push({ label: "header", path: "direction", offset: 0, size: 2, value: out.direction, text: out.direction === "host" ? "host to GCU" : "GCU to host", children: [] });
    }
    if (data.length >= 4) nodes.push({ label: "length", path: null, offset: P.length_offset, size: 2, value: data[2] | (data[3] << 8), text: "bytes", children: [] });
    if (data.length > P.version_offset) {
      out.version = data[P.version_offset];
      const v = BY_VERSION.get(out.version);
      nodes.push({ label: "version", path: "version", offset: P.version_offset, size: 1, value: out.version, text: v ? v.proto.name : "unsupported", children: [] });
    }
    const layout = BY_VERSION.get(out.version) ?? BY_VERSION.get(NEWEST.version);
    const proto = layout.proto;
    if (!out.direction) return out;
    const dir = proto.directions[out.direction];
    const length = data.length >= 4 ? data[2] | (data[3] << 8) : 0;
    const complete = error === null || error[0] === "bad_crc" || error[0] === "unsupported_version";
    if (!complete || data.length < P.min_length) return out;
    for (const role of ["main", "sub"]) {
      const frame = proto.frames[dir[role]];
      const present = role === "main" || data.subarray(frame.offset, frame.offset + frame.size).some((b) => b !== 0);
      const node = { label: `${role} frame (${dir[role]})`, path: present ? null : role, offset: frame.offset, size: frame.size, value: present ? "" : null, text: present ? "" : "absent (all zero)", children: [] };
      if (present) for (const f of frame.fields) node.children.push(fieldNode(proto, f, data, f.offset, role));
      nodes.push(node);
    }
    const order = data[P.order_offset];
    const command = layout.commands.get(order);
    out.order = order;
    out.command = command ? command.name : null;
    nodes.push({ label: "order", path: "order", offset: P.order_offset, size: 1, value: order, text: command ? `${command.name}: ${command.title}` : "not defined in " + proto.name, children: [] });
    const payloadEnd = length - 2;
    const payload = data.subarray(P.payload_offset, payloadEnd);
    let paramsError = null;
    if (!command) {
      nodes.push({ label: "raw", path: "raw", offset: P.payload_offset, size: payload.length, value: toHex(payload), text: "bytes of an undefined order", children: [] });
    } else if (out.direction === "host") {
      const size = command.params.reduce((s, p) => s + p.size, 0);
      const node = { label: "params", path: null, offset: P.payload_offset, size: payload.length, value: "", text: `${payload.length} bytes`, children: [] };
      if (payload.length !== size) {
        paramsError = ["bad_params", `${command.name}: ${payload.length} parameter bytes, expected ${size}`];
      } else {
        for (const p of command.params) {
          const at = P.payload_offset + p.offset;
          if (p.const !== null) {
            const v = readInt(data, at, p.type);
            node.children.push({ label: `constant byte ${p.offset}`, path: null, offset: at, size: p.size, value: v, text: v === p.const ? "as documented" : `expected ${HEX(p.const)}`, bad: v !== p.const, children: [] });
            if (v !== p.const && !paramsError) paramsError = ["bad_params", `${command.name}: parameter byte ${p.offset} is ${HEX(v)}, expected ${HEX(p.const)}`];
          }
        }
        for (const p of command.params) {
          if (p.const !== null) continue;
          const child = fieldNode(proto, p, data, P.payload_offset + p.offset, "params");
          const v = child.value;
          const bad = p.enum ? proto.enums[p.enum][v] === undefined : p.ranges.length > 0 && !p.ranges.some(([lo, hi]) => v >= lo && v <= hi);
          if (bad) {
            child.bad = true;
            if (!paramsError) paramsError = ["bad_params", `${command.name}.${p.name}: ${v} does not fit`];
          }
          node.children.push(child);
        }
        node.children.sort((a, b) => a.offset - b.offset);
      }
      nodes.push(node);
    } else if (payload.length === 0) {
      nodes.push({ label: "state", path: "state", offset: P.payload_offset, size: 0, value: null, text: "none sent", children: [] });
    } else if (payload.length !== 1 || !command.hasState) {
      paramsError = ["bad_params", `${command.name}: ${payload.length} execution state bytes, expected ${command.hasState ? 1 : 0}`];
      nodes.push({ label: "state", path: null, offset: P.payload_offset, size: payload.length, value: toHex(payload), text: "does not fit the order", bad: true, children: [] });
    } else {
      const s = payload[0];
      const name = command.states[s] ?? (command.failedCameras ? `failed cameras ${[0, 1, 2, 3, 4, 5, 6, 7].filter((b) => s & (1 << b)).map((b) => b + 1).join(", ")}` : "unnamed");
      nodes.push({ label: "state", path: "state", offset: P.payload_offset, size: 1, value: s, text: name, children: [] });
    }
    const got = (data[length - 2] << 8) | data[length - 1];
    const crc = crc16(data, 0, length - 2);
    nodes.push({ label: "crc", path: null, offset: length - 2, size: 2, value: HEX(got, 4), text: crc === got ? `${SPEC.crc.name}, good` : `bad: the bytes give ${HEX(crc, 4)}`, bad: crc !== got, children: [] });
    if (out.error === null && paramsError) out.error = paramsError;
    return out;
  }

  // ---- finding packets in a byte stream (xfgcu.StreamParser's rules) --------------------------
  /**
   * Every row of a stream: accepted packets, rejected candidates (bad_length, bad_crc,
   * incomplete) and the runs of stray bytes the parser drops. The same packets, in the same
   * order, as StreamParser.feed(data) + finish().
   */
  function scan(data, stream, rows) {
    const n = data.length;
    let pos = 0;
    let strayFrom = -1;
    const drop = () => {
      if (strayFrom < 0) strayFrom = pos;
      pos += 1;
    };
    const endStray = () => {
      if (strayFrom >= 0) rows.push({ kind: "stray", stream, offset: strayFrom, length: pos - strayFrom });
      strayFrom = -1;
    };
    while (pos < n) {
      let start = pos;
      while (start + 1 < n && !((data[start] === HOST[0] && data[start + 1] === HOST[1]) || (data[start] === GCU[0] && data[start + 1] === GCU[1]))) start++;
      if (start + 1 >= n && !(start < n && (data[start] === HOST[0] || data[start] === GCU[0]))) start = n;
      if (start > pos) {
        if (strayFrom < 0) strayFrom = pos;
        pos = start;
        continue;
      }
      const left = n - pos;
      if (left < 4 || left <= P.order_offset) {
        if (left >= 4) {
          const length = data[pos + 2] | (data[pos + 3] << 8);
          if (length < P.min_length || length > P.max_length) rows.push({ kind: "bad_length", stream, offset: pos, length: 4 });
          else rows.push({ kind: "incomplete", stream, offset: pos, length: left });
        } else {
          rows.push({ kind: "incomplete", stream, offset: pos, length: left });
        }
        drop();
        continue;
      }
      const length = data[pos + 2] | (data[pos + 3] << 8);
      const layout = BY_VERSION.get(data[pos + P.version_offset]);
      const limit = layout ? (data[pos] === HOST[0] ? layout.limits.host : layout.limits.gcu).get(data[pos + P.order_offset]) ?? P.max_length : P.max_length;
      if (length < P.min_length || length > P.max_length || length > limit) {
        rows.push({ kind: "bad_length", stream, offset: pos, length: 4 });
        drop();
        continue;
      }
      if (left < length) {
        rows.push({ kind: "incomplete", stream, offset: pos, length: left });
        drop();
        continue;
      }
      if (crc16(data, pos, pos + length - 2) !== ((data[pos + length - 2] << 8) | data[pos + length - 1])) {
        rows.push({ kind: "bad_crc", stream, offset: pos, length });
        drop();
        continue;
      }
      endStray();
      rows.push({ kind: "packet", stream, offset: pos, length });
      pos += length;
    }
    endStray();
  }

  // ---- captures -------------------------------------------------------------------------------
  /** The streams of a capture: [{ name, data }]. Raw bytes are one stream. */
  function streamsOf(buf) {
    const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
    const magic = buf.length >= 4 ? dv.getUint32(0, false) : 0;
    const packets = [];
    if (magic === 0xa1b2c3d4 || magic === 0xd4c3b2a1 || magic === 0xa1b23c4d || magic === 0x4d3cb2a1) {
      const le = magic === 0xd4c3b2a1 || magic === 0x4d3cb2a1;
      const link = dv.getUint32(20, le) & 0xffff;
      for (let at = 24; at + 16 <= buf.length; ) {
        const len = dv.getUint32(at + 8, le);
        if (at + 16 + len > buf.length) break;
        packets.push({ link, data: buf.subarray(at + 16, at + 16 + len) });
        at += 16 + len;
      }
    } else if (magic === 0x0a0d0d0a) {
      let le = true;
      const links = [];
      for (let at = 0; at + 12 <= buf.length; ) {
        if (dv.getUint32(at, true) === 0x0a0d0d0a) le = dv.getUint32(at + 8, true) === 0x1a2b3c4d;
        const type = dv.getUint32(at, le);
        const len = dv.getUint32(at + 4, le);
        if (len < 12 || at + len > buf.length) break;
        if (type === 1) links.push(dv.getUint16(at + 8, le));
        if (type === 6) {
          const cap = dv.getUint32(at + 20, le);
          packets.push({ link: links[dv.getUint32(at + 8, le)] ?? 1, data: buf.subarray(at + 28, at + 28 + cap) });
        }
        if (type === 3) packets.push({ link: links[0] ?? 1, data: buf.subarray(at + 12, at + len - 4) });
        at += len;
      }
    } else {
      return [{ name: "raw bytes", data: buf, datagrams: false }];
    }
    const flows = new Map();
    const add = (name, data, datagram, seq = null, syn = false) => {
      if (datagram) {
        flows.set(`${name} #${flows.size}`, { name, data, datagrams: true });
        return;
      }
      const flow = flows.get(name) ?? { name, parts: [], datagrams: false };
      flow.parts.push({ data, seq, syn });
      flows.set(name, flow);
    };
    for (const p of packets) {
      const ip = p.link === 1 ? ether(p.data) : p.link === 113 ? (p.data.length >= 16 ? [p.data.subarray(16), (p.data[14] << 8) | p.data[15]] : null) : p.link === 0 ? [p.data.subarray(4), 0x0800] : p.link === 101 || p.link === 228 || p.link === 229 ? [p.data, p.data[0] >> 4 === 6 ? 0x86dd : 0x0800] : null;
      if (p.link === 147) {
        add("serial (DLT_USER0)", p.data, false);
        continue;
      }
      if (!ip) continue;
      const t = transport(ip[0], ip[1]);
      if (t) add(t.name, t.payload, t.udp, t.seq, t.syn);
    }
    return [...flows.values()].map((f) => {
      if (!f.parts) return f;
      const tcp = f.parts[0].seq !== null;
      return { name: f.name, data: tcp ? reassemble(f.parts) : concat(f.parts.map((s) => s.data)), datagrams: false };
    });
  }
  /**
   * The bytes of one direction of a TCP connection, in sequence order: segments sorted by their
   * sequence number (relative to the SYN's, or to the lowest seen, modulo 2^32), retransmitted
   * bytes taken once. Bytes the capture lacks are left out; the stream parser then sees the
   * discontinuity as it would see a line fault (a candidate that fails its CRC, stray bytes).
   */
  function reassemble(segments) {
    const syn = segments.find((s) => s.syn);
    let base = syn ? (syn.seq + 1) >>> 0 : segments[0].seq;
    if (!syn) for (const s of segments) if (((s.seq - base) | 0) < 0) base = s.seq;
    const parts = segments
      .filter((s) => s.data.length > 0)
      .map((s, i) => ({ at: ((s.syn ? s.seq + 1 : s.seq) - base) | 0, data: s.data, i }))
      .sort((a, b) => a.at - b.at || a.i - b.i);
    const out = [];
    let end = 0;
    for (const { at, data } of parts) {
      if (at + data.length <= end) continue; // retransmitted: every byte taken already
      out.push(at >= end ? data : data.subarray(end - at));
      end = at + data.length;
    }
    return concat(out);
  }
  function ether(d) {
    if (d.length < 14) return null;
    let type = (d[12] << 8) | d[13];
    let at = 14;
    while ((type === 0x8100 || type === 0x88a8) && d.length >= at + 4) {
      type = (d[at + 2] << 8) | d[at + 3];
      at += 4;
    }
    return [d.subarray(at), type];
  }
  function transport(d, type) {
    let proto, src, dst, at;
    if (type === 0x0800 && d.length >= 20) {
      at = (d[0] & 15) * 4;
      proto = d[9];
      src = Array.from(d.subarray(12, 16)).join(".");
      dst = Array.from(d.subarray(16, 20)).join(".");
    } else if (type === 0x86dd && d.length >= 40) {
      at = 40;
      proto = d[6];
      src = "[v6]";
      dst = "[v6]";
    } else return null;
    const seg = d.subarray(at);
    if (proto === 17 && seg.length >= 8) return { udp: true, name: `UDP ${src}:${(seg[0] << 8) | seg[1]} > ${dst}:${(seg[2] << 8) | seg[3]}`, payload: seg.subarray(8) };
    if (proto === 6 && seg.length >= 20) {
      const off = (seg[12] >> 4) * 4;
      const seq = ((seg[4] << 24) | (seg[5] << 16) | (seg[6] << 8) | seg[7]) >>> 0;
      return { udp: false, name: `TCP ${src}:${(seg[0] << 8) | seg[1]} > ${dst}:${(seg[2] << 8) | seg[3]}`, payload: seg.subarray(off), seq, syn: (seg[13] & 0x02) !== 0 };
    }
    return null;
  }
  function concat(parts) {
    const out = new Uint8Array(parts.reduce((s, p) => s + p.length, 0));
    let at = 0;
    for (const p of parts) {
      out.set(p, at);
      at += p.length;
    }
    return out;
  }

  /** The bytes of pasted hex: 0x prefixes and space, colon, dash and comma separators allowed. */
  function parseHex(text) {
    const clean = text.replace(/0x/gi, "").replace(/[\s:,-]/g, "");
    if (/[^0-9a-fA-F]/.test(clean)) {
      const bad = clean.match(/[^0-9a-fA-F]/)[0];
      return { error: `'${bad}' is not a hex digit` };
    }
    if (clean.length % 2) return { error: `${clean.length} hex digits: an odd number` };
    const out = new Uint8Array(clean.length / 2);
    for (let i = 0; i < out.length; i++) out[i] = parseInt(clean.substr(2 * i, 2), 16);
    return { data: out };
  }

  /** The bytes of a host packet of `proto` carrying `command` with `values` (named parameters). */
  function build(proto, command, values, subRequest) {
    const size = command.params.reduce((s, p) => s + p.size, 0);
    const length = P.min_length + size;
    const data = new Uint8Array(length);
    data.set(proto.directions.host.header, 0);
    data[2] = length & 0xff;
    data[3] = length >> 8;
    data[P.version_offset] = proto.version;
    const sub = proto.frames[proto.directions.host.main].fields.find((f) => f.name === "sub_request");
    if (sub) data[sub.offset] = subRequest;
    data[P.order_offset] = command.order;
    for (const p of command.params) {
      const v = p.const !== null ? p.const : values[p.name];
      const [lo, hi] = LIMITS[p.type];
      if (!Number.isInteger(v) || v < lo || v > hi) throw new Error(`${p.name}: ${v} is outside [${lo}, ${hi}]`);
      if (p.const === null && p.enum && proto.enums[p.enum][v] === undefined) throw new Error(`${p.name}: ${v} is not one of the enum's values`);
      if (p.const === null && p.ranges.length && !p.ranges.some(([a, b]) => v >= a && v <= b)) throw new Error(`${p.name}: ${v} is outside ${p.ranges.map((r) => `[${r[0]}, ${r[1]}]`).join(" or ")}`);
      writeInt(data, P.payload_offset + p.offset, p.type, v);
    }
    const crc = crc16(data, 0, length - 2);
    data[length - 2] = crc >> 8;
    data[length - 1] = crc & 0xff;
    return data;
  }

  return { SPEC, BY_VERSION, decode, scan, streamsOf, reassemble, parseHex, build, toHex, crc16, LIMITS };
})();
