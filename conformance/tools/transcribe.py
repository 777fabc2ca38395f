#!/usr/bin/env python3
"""Transcribe the example packets of "GCU Private Protocol" V2.0.6 (OCR) into
CRC-verified conformance vectors.

The OCR of the vendor document is noisy (O for 0, S for 5, T for 7, runs of
zeros duplicated or lost, ...).  This tool never trusts a byte it has not
verified: every packet is rebuilt from the visible non-zero bytes and accepted
only if its CRC-16/XMODEM equals the CRC printed at the end of the packet.

Usage:
    transcribe.py search   print the reconstruction of every example packet
    transcribe.py emit     (re)write conformance/vectors/{packets,crc,gps_time}.yaml
    transcribe.py check    validate the three YAML files (load, CRC, length, expect)

Options: --seed PATH (default: $XFGCU_SEED, else ../shared/seed/ relative to the
project root) for search and emit; --vectors DIR (default: conformance/vectors),
the directory emit writes and check reads.  `check` needs no seed.

The code lives in conformance/tools/transcription/, one module per job.
Only the Python standard library and PyYAML (for `check`) are used.
"""

import os
import sys

if __package__ in (None, ""):
    # Run as a script: make the project root importable.
    sys.path.insert(0, os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))

from conformance.tools.transcription.cli import main

if __name__ == "__main__":
    sys.exit(main())
