# A sigrok protocol decoder (libsigrokdecode, PulseView, sigrok-cli) as a target language:
# a Python package that libsigrokdecode loads from its decoders folder. render.py reads
# `package`, `banner`, `types` and `formatter`; filters.py reads the rest.
package: xfgcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
delimiters: {}
reserved: []
# Spec types -> struct format characters (the decoder unpacks fields with struct).
types:
  u8: {struct: B}
  s8: {struct: b}
  u16: {struct: H}
  s16: {struct: h}
  u32: {struct: I}
  s32: {struct: i}
  bytes: {struct: "{size}s"}
unit_suffix: {"": ""}
# Generated files are passed through these filters (stdin -> stdout), in order, before they are written.
formatter:
  "*.py":
    - [ruff, check, --quiet, --select, I, --fix-only, --exit-zero, --stdin-filename, "{path}", "-"]
    - [ruff, format, --quiet, --line-length, "140", --stdin-filename, "{path}", "-"]
