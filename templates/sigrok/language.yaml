# A sigrok protocol decoder (libsigrokdecode, PulseView, sigrok-cli) as a target language:
# a Python package that libsigrokdecode loads from its decoders folder. render.py reads
# `package`, `banner` and `formatter`; filters.py reads the rest. The struct format of each
# field (the `fmt` filter) is generator/model.py's Field.struct_format.
package: xfgcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
delimiters: {}
reserved: []
unit_suffix: {"": ""}
# Generated files are passed through these filters (stdin -> stdout), in order, before they are written.
formatter:
  "*.py":
    - [ruff, check, --quiet, --select, I, --fix-only, --exit-zero, --stdin-filename, "{path}", "-"]
    - [ruff, format, --quiet, --line-length, "140", --stdin-filename, "{path}", "-"]
