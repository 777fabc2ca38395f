# The packet inspector page (generated/web): HTML, CSS and one classic script, usable from a file.
package: web
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
delimiters: {}
reserved: []
types: {}
unit_suffix: {"": value}
# Runtime files (runtime/web/) are copied into the page after this line, by file pattern.
copied_banner:
  "*.js": "// Copied from {source} by generator/ (make generate). Edit that file, not this copy."
  "*.css": "/* Copied from {source} by generator/ (make generate). Edit that file, not this copy. */"
