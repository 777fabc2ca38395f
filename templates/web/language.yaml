# The packet inspector page (generated/web): HTML, CSS and one classic script, usable from a file.
package: web
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
delimiters: {}
reserved: []
types: {}
unit_suffix: {"": value}
