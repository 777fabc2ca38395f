# C as data: what the templates in this folder need to know about the language.
# Every public identifier starts with the prefix below (gcu_ / GCU_).
package: gcu
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
# The version of the C codec (CMake's project VERSION, gcu.mk's GCU_CODEC_VERSION): semantic versioning, bumped for
# a codec fix as well as for a new spec revision. The document revision and protocol version
# are the spec's (meta.document_version, meta.protocol_version_name), exposed as constants.
version: "0.4.0"
# Jinja delimiters that leave C's braces and shift operators alone:
#   <% for ... %>   <$ expression $>   <# comment #>
delimiters:
  block_start_string: "<%"
  block_end_string: "%>"
  variable_start_string: "<$"
  variable_end_string: "$>"
  comment_start_string: "<#"
  comment_end_string: "#>"
# Names the generated code must not use as identifiers (struct members, union
# members): C99/C11/C23 keywords, C++ keywords (the header is usable from C++),
# standard macros and typedefs, and the names the codec itself uses inside its
# containers (gcu_command.params.raw, gcu_packet.u).
reserved: [
  auto, break, case, char, const, continue, default, do, double, else, enum, extern,
  float, for, goto, if, inline, int, long, register, restrict, return, short, signed,
  sizeof, static, struct, switch, typedef, union, unsigned, void, volatile, while,
  _Bool, _Complex, _Imaginary, _Alignas, _Alignof, _Atomic, _Generic, _Noreturn,
  _Static_assert, _Thread_local, alignas, alignof, bool, constexpr, false, nullptr,
  static_assert, thread_local, true, typeof, typeof_unqual,
  and, and_eq, asm, bitand, bitor, catch, class, compl, concept, const_cast, consteval,
  constinit, co_await, co_return, co_yield, decltype, delete, dynamic_cast, explicit,
  export, friend, mutable, namespace, new, noexcept, not, not_eq, operator, or, or_eq,
  private, protected, public, reinterpret_cast, requires, static_cast, template, this,
  throw, try, typeid, typename, using, virtual, wchar_t, xor, xor_eq, char8_t, char16_t,
  char32_t,
  NULL, EOF, errno, assert, offsetof, size_t, int8_t, uint8_t, int16_t, uint16_t,
  int32_t, uint32_t, int64_t, uint64_t,
  raw, u,
]
# Spec types -> C storage types, the wire helpers of gcu.c, and literal suffixes.
types:
  u8: {c: uint8_t, bits: 8, signed: false, suffix: ""}
  s8: {c: int8_t, bits: 8, signed: true, suffix: ""}
  u16: {c: uint16_t, bits: 16, signed: false, suffix: ""}
  s16: {c: int16_t, bits: 16, signed: true, suffix: ""}
  u32: {c: uint32_t, bits: 32, signed: false, suffix: "u"}
  s32: {c: int32_t, bits: 32, signed: true, suffix: ""}
  bytes: {c: uint8_t, bits: 8, signed: false, suffix: ""}
# Units as the field comments spell them.
unit_suffix:
  "": ""
  deg: deg
  deg/s: deg/s
  m: m
  m/s: m/s
  m/s^2: m/s^2
  s: s
  x: x
  degC: degC
  h: h
# No formatter: the templates are written as the code should read.
# Runtime files (runtime/c/: the stream parser, GPS time, status strings and the internal header)
# are copied next to the generated sources after this line, by file pattern.
copied_banner:
  "*.c": "/* Copied from {source} by generator/ (make generate). Edit that file, not this copy. */"
  "*.h": "/* Copied from {source} by generator/ (make generate). Edit that file, not this copy. */"
