# XF "GCU Private Protocol", document V2.0.5 (2024-06-20), protocol version V0.2.
#
# Reconstructed from the revision history of document V2.0.6, which lists what
# V2.0.6 changed from this revision. The V2.0.5 document itself is not in hand:
# every item the history leaves open carries an `unknown` note, and
# meta.unknowns lists what could not be placed at all.
#
# The wire format is the one of V2.0.6 (same protocol version byte, frames,
# orders and parameters); names and descriptions differ.
extends: gcu-v2.0.6.yaml

meta:
  title: GCU Private Protocol
  vendor: Nanjing Xianfei Robot Technology Co., Ltd.
  document_version: "2.0.5"
  document_date: "2024-06-20"
  protocol_version: 2
  protocol_version_name: "V0.2"
  source: "Revision history of ../shared/seed/000_90bcdc4a09850f2a.txt (document V2.0.6)"
  history:
    - {document_version: "(undated)", protocol_version_name: "V0.1",
       summary: "UART baud rate self-adaptive; TCP server mode; protocol version byte added; GCU header corrected; desired Euler/relative angle control values; control-valid bit B2; relative height replaces distance from home; FPV and Euler angle modes; null command; FPV/Euler/external tracking/OSD commands; shutter/record/focus/palette/night-vision parameters changed"}
    - {document_version: "2.0.2", date: "2023-10-12", protocol_version_name: "V0.1",
       summary: "byte order explained; carrier coordinate system; lighting bit B10; vertical target-missing direction corrected (downward positive); gaze feedback typo corrected; track/click-to-aim/external-track coordinates; appendices 1, 2, 3 and GPS time"}
    - {document_version: "2.0.5", date: "2024-06-20", protocol_version_name: "V0.2",
       summary: "control-valid bit explained; FPV renamed angle control 1 and angle control 2 added; camera status (6-7) renamed pod status; error code, thermal camera status, camera status, time zone in the GCU sub frame; OSD coordinate, image auto reverse, time zone, angle control 2, thermometry, pic-in-pic mode, detection and digital zoom commands; palette range [0,100] -> [0,10]; appendix 2 (GCU example), 5 (examples) and 7 (pod codes)"}
  unknowns:
    - {about: "Pod codes (Appendix 7)", why: "V2.0.6 'renewed' Appendix 7 without saying how; the V2.0.6 codes are kept here."}
    - {about: "Descriptions of the pod-function commands", why: "V2.0.6 modified them (history 2.2) without saying from what; the V2.0.6 texts are kept."}
    - {about: "External track mode command", why: "Added in V0.1 (history) and absent from V2.0.6's command table, but no revision history records its removal; whether V2.0.5 still had it, and with which order code, is not known."}
    - {about: "Errata", why: "The errata were found in the V2.0.6 document; whether V2.0.5 has the same contradictions is not known."}

patch:
  # V2.0.6 history 1.1: "Rename Angle control 1 to Angle control and Angle control2 to FPV in Pod operating mode (byte 5)."
  - op: set
    at: enums/pod_mode/values/angle_control
    value: {name: angle_control_1, value: 0x10, doc: "Angle control 1 (FPV in V2.0.2; renamed angle control in V2.0.6)"}
  - op: set
    at: enums/pod_mode/values/fpv
    value: {name: angle_control_2, value: 0x1C, doc: "Angle control 2 (added in V2.0.5; renamed FPV in V2.0.6)"}
  - {op: set, at: commands/angle_control/title, value: "Angle control 1"}
  - {op: set, at: commands/angle_control/enters_mode, value: angle_control_1}
  - {op: set, at: commands/angle_control/unknown, value: "V2.0.6 modified the description of this command (history 2.2); the V2.0.5 control-value meanings are not known, the V2.0.6 ones are kept."}
  - {op: set, at: commands/angle_control/name, value: angle_control_1}
  - {op: set, at: commands/fpv/title, value: "Angle control 2"}
  - {op: set, at: commands/fpv/enters_mode, value: angle_control_2}
  - {op: set, at: commands/fpv/unknown, value: "Described as 'angle control 2' in V2.0.5 (history 4.3 of V2.0.5); its V2.0.5 control-value meanings are not known, the V2.0.6 ones are kept."}
  - {op: set, at: commands/fpv/name, value: angle_control_2}
  # V2.0.6 history 4: "Add Appendix 8: Supported Command List."
  - op: set
    at: support
    value:
      rule: "This revision has no supported-command list (Appendix 8 came with V2.0.6): every command is taken as supported by every model."
      reading_rule: "No table to read."
      unknown: "Which models supported which commands in V2.0.5 is not documented."
      models: ["Z-6A", "Z-6C", "Z-8RB", "Z-8RC", "Z-9B_V3", "D-80AI", "D-90AI", "D-80Pro", "D-90Pro(TA)", "Z-1Pro", "Z-1Mini", "Z-2Mini", "D-125AI(T)", "D-90DE", "D-125AI(V)", "Z-9B_V4(T)", "Z-9B_V4(V)", "D-90Pro(VA)", "D-90Pro(T)", "D-90Pro(V)"]
      matrix: {}
  - {op: set, at: enums/pod_code/unknown, value: "V2.0.6 renewed Appendix 7 (history 3) without saying how; these are the V2.0.6 codes."}
