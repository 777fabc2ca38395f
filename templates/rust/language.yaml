# Rust as data: what the templates in this folder need to know about the language.
package: xfgcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
# The version of the crate (Cargo.toml, Cargo.lock): semantic versioning, bumped for
# a codec fix as well as for a new spec revision. The document revision and protocol version
# are the spec's (meta.document_version, meta.protocol_version_name), exposed as constants.
version: "0.4.0"
# Jinja delimiters that keep Rust's braces readable: <% block %>, << expression >>, <# comment #>.
# Templates never write Rust's `<<` operator (they use wrapping_shl), so `<<` is free for Jinja.
delimiters:
  block_start_string: "<%"
  block_end_string: "%>"
  variable_start_string: "<<"
  variable_end_string: ">>"
  comment_start_string: "<#"
  comment_end_string: "#>"
# Rust's keywords (strict, reserved and weak); a spec name among them gets a trailing underscore.
reserved: [as, async, await, break, const, continue, crate, dyn, else, enum, extern, false, fn, for,
           if, impl, in, let, loop, match, mod, move, mut, pub, ref, return, self, Self, static,
           struct, super, trait, true, type, unsafe, use, where, while, abstract, become, box, do,
           final, gen, macro, override, priv, try, typeof, unsized, virtual, yield, union]
# Spec types -> Rust types; `float` is the type of the engineering-unit accessors (f64 where
# f32's 24-bit mantissa cannot hold every raw value exactly).
types:
  u8: {rust: u8, float: f32}
  s8: {rust: i8, float: f32}
  u16: {rust: u16, float: f32}
  s16: {rust: i16, float: f32}
  u32: {rust: u32, float: f64}
  s32: {rust: i32, float: f64}
  bytes: {rust: "[u8; {size}]", float: ""}
# Engineering-unit accessors are named <field>_<suffix> (getter) and set_<field>_<suffix> (setter).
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
# Generated Rust files are formatted as `cargo fmt` would format them.
formatter:
  "*.rs":
    - [rustfmt, --edition, "2024", --emit, stdout]
# Runtime files (runtime/rust/) are copied into the crate after this line, by file pattern.
copied_banner:
  "*.rs": "// Copied from {source} by generator/ (make generate). Edit that file, not this copy."
