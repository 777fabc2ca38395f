# The protocol reference (GitHub-flavoured Markdown) as a target language.
# render.py reads `banner` for every page; the rest is what filters.py and the
# templates need. The docs use no type map or unit suffixes (filters.py formats
# types, units and ranges), so `types` and `unit_suffix` stay minimal.
banner: "<!-- Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0 -->"
delimiters: {}
reserved: []
types: {}
unit_suffix: {"": ""}
# Squeeze the runs of blank lines that template blocks leave behind.
formatter:
  "*.md":
    - [cat, -s]
