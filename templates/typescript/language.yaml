# TypeScript as data: what the templates in this folder need to know about the language.
package: xfgcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
# The version of the npm package (package.json, PACKAGE_VERSION in src/index.ts): semantic versioning,
# bumped for a codec fix as well as for a new spec revision. The document revision and protocol
# version are the spec's (meta.document_version, meta.protocol_version_name), exposed as constants.
version: "0.4.0"
# Jinja's default delimiters: the templates never write `{{`, `{%` or `{#` as TypeScript.
delimiters: {}
# Spec names are used as property names (the PACKET shape); none is a reserved word in property
# position, but locals and parameters named after the spec must avoid these.
reserved: [break, case, catch, class, const, continue, debugger, default, delete, do, else, enum, export,
           extends, false, finally, for, function, if, import, in, instanceof, new, null, return, super,
           switch, this, throw, true, try, typeof, var, void, while, with, yield, let, static, implements,
           interface, package, private, protected, public, await, arguments, eval]
# Spec types -> DataView accessors.
types:
  u8: {read: getUint8, write: setUint8}
  s8: {read: getInt8, write: setInt8}
  u16: {read: getUint16, write: setUint16}
  s16: {read: getInt16, write: setInt16}
  u32: {read: getUint32, write: setUint32}
  s32: {read: getInt32, write: setInt32}
  bytes: {read: "", write: ""}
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
# Runtime files (runtime/typescript/) are copied into the package after this line, by file pattern.
copied_banner:
  "*.ts": "// Copied from {source} by generator/ (make generate). Edit that file, not this copy."
