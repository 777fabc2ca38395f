# Conformance vectors: conformance/tools/transcribe.py (code in conformance/tools/transcription/).
# transcribe-check re-verifies the committed packets.yaml, crc.yaml and gps_time.yaml (load,
# header, length, CRC, parameter length, expect; CRC and GPS-time values recomputed) and needs
# no seed. transcribe-reproduce rebuilds the three files from the vendor document and fails
# unless they equal the committed ones byte for byte; it needs the seed at ../shared/seed/
# beside the project root (CI has a copy of shared/ beside the clone), or XFGCU_SEED=PATH.
TRANSCRIBE := $(PY) conformance/tools/transcribe.py
TRANSCRIBE_OUT := build/transcribe
TRANSCRIBE_FILES := packets.yaml crc.yaml gps_time.yaml

LANG_TESTS += transcribe-check transcribe-reproduce

.PHONY: transcribe-check transcribe-reproduce

## transcribe-check: re-verify the committed conformance vector files (no seed needed)
transcribe-check: $(STAMP)
	$(TRANSCRIBE) check

## transcribe-reproduce: rebuild the vector files from the seed; fail unless byte-identical
transcribe-reproduce: $(STAMP)
	rm -rf $(TRANSCRIBE_OUT)
	$(TRANSCRIBE) emit --vectors $(TRANSCRIBE_OUT)
	@for f in $(TRANSCRIBE_FILES); do \
		cmp conformance/vectors/$$f $(TRANSCRIBE_OUT)/$$f || { \
			echo "conformance/vectors/$$f differs from what transcribe.py emit writes ($(TRANSCRIBE_OUT)/$$f)"; exit 1; }; \
	done
	@echo "transcribe.py emit reproduces conformance/vectors/{$$(echo $(TRANSCRIBE_FILES) | tr ' ' ,)} byte for byte"
