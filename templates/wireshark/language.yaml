# The Wireshark Lua dissector as a target language: what the templates and
# filters.py of this folder need to know. render.py reads `banner` and
# `delimiters`; the rest is read by filters.py.
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
# Jinja delimiters that leave Lua's table braces alone:
#   <% for ... %>   <$ expression $>   <# comment #>
delimiters:
  block_start_string: "<%"
  block_end_string: "%>"
  variable_start_string: "<$"
  variable_end_string: "$>"
  comment_start_string: "<#"
  comment_end_string: "#>"
reserved: []
types: {}
unit_suffix: {"": ""}
# Display filter names: <proto>.<frame>.<field>[.<bit>], <proto>.cmd.<command>.<param>.
proto: xfgcu
proto_title: XF GCU Private Protocol
column: XF-GCU
# The Lua ProtoField constructor of each spec type.
protofield:
  u8: uint8
  s8: int8
  u16: uint16
  s16: int16
  u32: uint32
  s32: int32
# Enums shown in decimal (the document lists pod codes in decimal); the others are hex.
decimal_enums: [pod_code]
# How spec names read as field labels: a word here replaces the word of the name.
words:
  ins: INS
  gnss: GNSS
  osd: OSD
  hw: hardware
  fw: firmware
  pip: pic-in-pic
  gcu: GCU
  mavlink: MAVLink
  vel: velocity
  accel: acceleration
  lon: longitude
  lat: latitude
  alt: altitude
  abs: absolute
  rel: relative
  ang: angular
  cam1: camera 1
  cam2: camera 2
  temp: temperature
  freq: frequency
  ms: (ms)
  hw_error: hardware error
  x0: X0
  y0: Y0
  x1: X1
  y1: Y1
  x: X
  y: Y
  z: Z
