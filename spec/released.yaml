# The released spec revisions and their release digests (generator/compat.py release_digest:
# everything but documentation). `make gate` fails when a listed revision no longer has its
# digest: add a new spec/gcu-v<doc>.yaml instead. Written by `python -m generator release FILE`;
# re-record a revision only to correct a transcription error, and say why in the commit.
"gcu-v2.0.2.yaml": "0x21b0e5ab"
"gcu-v2.0.5.yaml": "0x3eeb66b5"
"gcu-v2.0.6.yaml": "0x2a7ffb7b"
