# XF "GCU Private Protocol", document V2.0.2 (2023-10-12), protocol version V0.1.
#
# Reconstructed from the revision history of document V2.0.6: its V2.0.5 entry
# lists what V2.0.5 changed from this revision, so this file is V2.0.5 with
# those changes undone. The V2.0.2 document itself is not in hand: every item
# the history leaves open carries an `unknown` note, and meta.unknowns lists
# what could not be placed at all.
extends: gcu-v2.0.5.yaml

meta:
  title: GCU Private Protocol
  vendor: Nanjing Xianfei Robot Technology Co., Ltd.
  document_version: "2.0.2"
  document_date: "2023-10-12"
  protocol_version: 1
  protocol_version_name: "V0.1"
  source: "Revision history of ../shared/seed/000_90bcdc4a09850f2a.txt (document V2.0.6)"
  history:
    - {document_version: "(undated)", protocol_version_name: "V0.1",
       summary: "UART baud rate self-adaptive; TCP server mode; protocol version byte added; GCU header corrected; desired Euler/relative angle control values; control-valid bit B2; relative height replaces distance from home; FPV and Euler angle modes; null command; FPV/Euler/external tracking/OSD commands; shutter/record/focus/palette/night-vision parameters changed"}
    - {document_version: "2.0.2", date: "2023-10-12", protocol_version_name: "V0.1",
       summary: "byte order explained; carrier coordinate system; lighting bit B10; vertical target-missing direction corrected (downward positive); gaze feedback typo corrected; track/click-to-aim/external-track coordinates; appendices 1, 2, 3 and GPS time"}
  unknowns:
    - {about: "External track mode command", why: "The V0.1 history adds an 'external tracking mode' command and V2.0.2 describes its target-missing coordinates (history 4.5), but neither its order code nor its parameters survive in V2.0.6, so it cannot be placed here. No later revision records its removal: the V2.0.5 and V2.0.6 histories do not mention it, yet V2.0.6's command table has no such row."}
    - {about: "Protocol version byte 0x01", why: "The V0.1 history adds the protocol version byte (byte 4) but the document gives only the V0.2 value 0x02. 0x01 for V0.1 is an assumption from the version name and from V0.2 being 0x02. Outside evidence reported for it (an 'XF_SDK' said to send 0x01) could not be located or checked for this spec; a package of that name in the public code index (killernova/xf_sdk) is an unrelated speech SDK."}
    - {about: "Descriptions of FPV, head lock, head follow, Euler angle control", why: "V2.0.2 modified them (history 4.1) and V2.0.5 again (4.2); only the V2.0.6 texts are known."}
    - {about: "GCU sub frame bytes 41-42 and 63-68", why: "V2.0.5 added error code (41-42), thermal camera status (63), camera status (64-65) and time zone (66); what these bytes held before is not said. They are taken as reserved."}
    - {about: "Example packets", why: "V2.0.5 renewed Appendix 5; the V2.0.2 examples are not in hand, so no V0.1 golden packet is transcribed from the document."}

patch:
  # V2.0.5 history 2.1: "Rename FPV to angle control 1 and add angle control 2 in pod operating mode (byte 5)."
  - op: set
    at: enums/pod_mode/values/angle_control_1
    value: {name: fpv, value: 0x10, doc: "FPV (renamed angle control 1 in V2.0.5, angle control in V2.0.6)"}
  - {op: remove, at: enums/pod_mode/values/angle_control_2}
  - {op: set, at: commands/angle_control_1/title, value: "FPV"}
  - {op: set, at: commands/angle_control_1/enters_mode, value: fpv}
  - {op: set, at: commands/angle_control_1/unknown, value: "The FPV command of V2.0.2 (order 0x10). Its control-value meanings were changed in V2.0.2 (history 4.1) and V2.0.5 (4.2); the V2.0.6 ones are kept."}
  - {op: set, at: commands/angle_control_1/name, value: fpv}
  # V2.0.5 history 4.3: "Add command of angle control 2."
  - {op: remove, at: commands/angle_control_2}
  # V2.0.5 history 2.2: "Rename camera status (byte 6~7) to pod status."
  - {op: set, at: frames/gcu_main/fields/pod_status/name, value: camera_status}
  # V2.0.5 history 3.1-3.4: error code (41-42), thermal camera status (63), camera status (64-65), time zone (66) added.
  - op: set
    at: frames/gcu_sub/fields/error_code
    value: {name: reserved_41_42, offset: 41, type: bytes, size: 2, reserved: true, doc: "Reserved (error code since V2.0.5)",
            unknown: "The history does not say what bytes 41-42 held before V2.0.5."}
  - {op: remove, at: frames/gcu_sub/fields/thermal_status}
  - {op: remove, at: frames/gcu_sub/fields/camera_status}
  - {op: remove, at: frames/gcu_sub/fields/time_zone}
  - op: set
    at: frames/gcu_sub/fields/reserved_67_68
    value: {name: reserved_63_68, offset: 63, type: bytes, size: 6, reserved: true, doc: "Reserved (thermal camera status, camera status and time zone since V2.0.5)",
            unknown: "The history does not say what bytes 63-68 held before V2.0.5."}
  - {op: set, at: frames/gcu_sub/fields/pod_code/unknown, value: "Appendix 7 (pod codes) came with V2.0.5; whether byte 40 carried the same codes before is not said."}
  # V2.0.5 history 4.1: OSD coordinate, image auto reverse and time zone commands added.
  - {op: remove, at: commands/osd_coordinate}
  - {op: remove, at: commands/image_reverse}
  - {op: remove, at: commands/time_zone}
  - {op: remove, at: enums/osd_coord_source}
  - {op: remove, at: enums/image_reverse_mode}
  # V2.0.5 history 4.4: "Modify the parameter range of palette ([0,100] -> [0,10])."
  - {op: set, at: commands/palette/params/1/range, value: [0, 100]}
  # V2.0.5 history 4.5: area temperature, temperature alert, isotherm and spot temperature commands added.
  - {op: remove, at: commands/area_temp}
  - {op: remove, at: commands/temp_alert}
  - {op: remove, at: commands/isotherm}
  - {op: remove, at: commands/spot_temp}
  - {op: remove, at: enums/isotherm_mode}
  # V2.0.5 history 4.6: "Add function of switching to specified mode in pic-in-pic."
  - {op: set, at: commands/pip/params/0/range, value: [0, 0]}
  - {op: set, at: commands/pip/params/0/doc, value: "TT: 0x00 - next pic-in-pic option (the only value before V2.0.5)"}
  - {op: set, at: commands/pip/params/0/unknown, value: "Before V2.0.5 pic-in-pic could only step to the next option; whether the TT byte was sent then is not said. It is kept, with 0x00 its only value."}
  # V2.0.5 history 4.7: target detection and zoom camera digital zoom commands added.
  - {op: remove, at: commands/detection}
  - {op: remove, at: commands/digital_zoom}
  # Appendix 7 (pod codes) came with V2.0.5.
  - {op: set, at: enums/pod_code/unknown, value: "Appendix 7 came with V2.0.5; these are the V2.0.6 codes."}
  # What V2.0.5 inherited from V2.0.6 and does not fit here
  - {op: set, at: attitude/unknown, value: "V2.0.2 gave the camera coordinate system as its Appendix 3 (history 2023.10.12 item 5); whether it already gave this rotate order and transformation is not known. V2.0.6's Appendix 4 is kept."}
  - {op: set, at: support/unknown, value: "Which models supported which commands in V2.0.2 is not documented."}
  - {op: set, at: errata/E-POD-STATUS-BYTE-ORDER/affects, value: [gcu_main.camera_status]}
  - {op: remove, at: errata/E-ISOTHERM-ORDER}
  - {op: remove, at: errata/E-TEMP-ALERT-TT-TEXT}
  # Errata that rest on the thermometry examples: the commands came with V2.0.5 (history 4.5).
  - {op: remove, at: errata/E-THERMOMETRY-EXAMPLE-SUBFRAME}
  - {op: remove, at: errata/E-AREA-TEMP-EXAMPLE-STATUS}
  - {op: remove, at: errata/E-SPOT-TEMP-OFF-COORDINATES}
  - {op: remove, at: frames/host_sub/fields/header/erratum}
  - {op: remove, at: frames/host_main/fields/status/erratum}
  # Errata whose only evidence is an appendix added or renewed in V2.0.5 (history 5-7:
  # Appendix 2 GCU example, Appendix 5 example packets, Appendix 7 pod codes).
  - {op: set, at: errata/E-CAMERA-ANGULAR-VELOCITY-RESOLUTION/unknown, value: "The contradicting caption is in Appendix 2 (the GCU example), added in V2.0.5. Whether the V2.0.2 document contradicts its table at all is not known; the table's 0.01 deg/s is kept."}
  - {op: set, at: errata/E-POD-STATUS-BYTE-ORDER/unknown, value: "The big-endian parse is in Appendix 2 (the GCU example), added in V2.0.5; V2.0.2 has no such example in hand. The little-endian rule (history 2023.10.12 item 1) is kept."}
  - {op: set, at: errata/E-A2-HEADER-ROW/unknown, value: "Appendix 2 (the GCU example) came with V2.0.5: this erratum has no V2.0.2 counterpart in hand."}
  - {op: set, at: errata/E-A2-LATITUDE-BYTES/unknown, value: "Appendix 2 (the GCU example) came with V2.0.5: this erratum has no V2.0.2 counterpart in hand."}
  - {op: set, at: errata/E-VERSION-SCALE/unknown, value: "The 0.1 scale rests only on Appendix 2 (the GCU example), added in V2.0.5. How V2.0.2 reads bytes 38-39 is not known; the V2.0.5 reading is kept."}
  - {op: set, at: errata/E-OSD-PARAM-MEANING/unknown, value: "Both the evidence (the Appendix 5 examples, renewed in V2.0.5) and the camera status bit B13 (added in V2.0.5) are later than V2.0.2; the V2.0.2 meaning of TT is not known. The V2.0.5 reading is kept."}
  - {op: set, at: errata/E-ANGULAR-RATE-CAPTION/unknown, value: "The caption is in Appendix 5, renewed in V2.0.5; the V2.0.2 examples are not in hand."}
  - {op: set, at: errata/E-SHUTTER-RECORD-PARAM/unknown, value: "The examples cited (Appendix 5, Appendix 2) came with V2.0.5, and the V0.1 history changed these parameters without saying to what; the camera-mask reading rests here on the V2.0.6 table alone."}
  - {op: set, at: errata/E-NEUTRAL-ORTHOVIEW-ORDER/unknown, value: "The example packets that give 0x03 and 0x13 are in Appendix 5, renewed in V2.0.5. 0x13 is also the orthoview mode code; neutral 0x03 rests on the V2.0.5 example alone."}
  - {op: set, at: errata/E-SUB-REQUEST-ZERO/unknown, value: "The ten examples are in Appendix 5, renewed in V2.0.5; the V2.0.2 examples are not in hand."}
  - {op: set, at: errata/E-LIGHTING-OFF/unknown, value: "The 'Lighting off' example is in Appendix 5, renewed in V2.0.5; whether intensity 0 meant off in V2.0.2 is not documented."}
  - {op: set, at: errata/E-ROLL-CONTROL-MODES/unknown, value: "In V2.0.2 FPV is the name of 0x10 and there is no 0x1C, so the host table's sentence agrees with the command table here; the inconsistency is in the V2.0.6 wording."}
  - {op: set, at: errata/E-APPENDIX-NUMBERING/unknown, value: "In V2.0.2 the appendices were numbered as its history says (2: carrier, 3: camera coordinate system), so the frame tables' pointers were right then; the Appendix 4 cited here is V2.0.6's."}
  # V2.0.5 history 2.1 added angle control 2 (0x1C) to the mode list.
  - {op: set, at: errata/E-MODE-LIST-GAPS/readings/0/says, value: "0x10-0x14, 0x16, 0x17 (V2.0.6's list without 0x1C, angle control 2, which V2.0.5 added)"}
  - {op: set, at: errata/E-MODE-LIST-GAPS/resolution, value: "pod_mode keeps only the document's seven values; commands record the mode they lead to (enters_mode). Other mode bytes decode as unknown values and are kept."}
  - {op: set, at: errata/E-MODE-LIST-GAPS/unknown, value: "The V2.0.2 mode list is not in hand: it is taken as V2.0.6's without 0x1C (V2.0.5 history 2.1). Whether V2.0.2's tables also left 0x15 and 0x1A without a mode is not known."}
  - {op: set, at: errata/E-CAMERA-YAW-SIGNED/unknown, value: "The two pods that send a signed yaw answer with protocol version byte 2 (V0.2); what a V0.1 firmware sends in bytes 22-23 is not known. The table's U16 is kept."}
