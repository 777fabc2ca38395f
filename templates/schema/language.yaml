# JSON Schema as a target: the PACKET dictionary of each protocol version (the shape of
# to_dict / from_dict and of the conformance driver contract). render.py reads `banner`;
# filters.py builds the schema from the model.
banner: "Generated from {spec} (document V{document}, protocol {protocol}) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0"
delimiters: {}
reserved: []
types: {}
unit_suffix: {"": ""}
