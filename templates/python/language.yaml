# Python as data: what the templates in this folder need to know about the language.
package: xfgcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
# The version of the Python package (pyproject.toml, xfgcu.__version__): semantic versioning, bumped for
# a codec fix as well as for a new spec revision. The document revision and protocol version
# are the spec's (meta.document_version, meta.protocol_version_name), exposed as constants.
version: "0.4.0"
# Jinja2's default delimiters read well in Python.
delimiters: {}
# Words the generated code must not use as identifiers, besides Python's keywords.
reserved: [bytes, int, str, type, object, format, id, len, max, min, range, hex]
# Spec types -> type hints (the struct format of a field, the `fmt` filter, is
# generator/model.py's Field.struct_format).
types:
  u8: {hint: int}
  s8: {hint: int}
  u16: {hint: int}
  s16: {hint: int}
  u32: {hint: int}
  s32: {hint: int}
  bytes: {hint: bytes}
# Engineering-unit accessors are named <field>_<suffix>.
unit_suffix:
  "": value
  deg: deg
  deg/s: dps
  m: m
  m/s: mps
  m/s^2: mps2
  s: s
  x: x
  degC: degc
  h: h
# Generated files are passed through these filters (stdin -> stdout), in order, before they are written.
formatter:
  "*.py":
    - [ruff, check, --quiet, --select, I, --fix-only, --exit-zero, --stdin-filename, "{path}", "-"]
    - [ruff, format, --quiet, --line-length, "100", --stdin-filename, "{path}", "-"]
# Runtime files (runtime/python/) are copied into the package after this line, by file pattern.
copied_banner:
  "*.py": "# Copied from {source} by generator/ (make generate). Edit that file, not this copy."
  "*.pyi": "# Copied from {source} by generator/ (make generate). Edit that file, not this copy."
  "*.c": "/* Copied from {source} by generator/ (make generate). Edit that file, not this copy. */"
