"""Transcribe the example packets of "GCU Private Protocol" V2.0.6 (OCR) into
CRC-verified conformance vectors; the command line is conformance/tools/transcribe.py.

One module per job:

    seed         where the seed (the OCR text of the vendor document) is, and its Appendix 1, 2, 5 text
    glyphs       OCR glyph rules (O for 0, S for 5, ...) and the tail readings tried
    crc          CRC-16/XMODEM, cross-checked with binascii
    layout       the packet layout from the document's tables; decode into the `expect` shape
    search       the CRC-checked reconstruction search of the Appendix 5 packets
    tables       curated tables: Appendix 1 and 2 byte tables, captions, stated values, doc claims
    packets      packets.yaml: build the vectors, compare `expect`, emit the file
    crc_vectors  crc.yaml
    gps_time     gps_time.yaml (Appendix 6 routines, computed with calendar/datetime)
    yaml_text    the hand-rolled YAML writer shared by the emitters
    check        re-verify the three committed files (no seed needed)
    cli          search / emit / check

Only the Python standard library and PyYAML (for `check`) are used; nothing here
imports the spec or a codec.
"""
