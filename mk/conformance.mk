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
# It takes about 28 s of CPU (the glyph search), so a run that passed records the digest of
# everything the result depends on (build/transcribe.digest): the seed's content, the tool's
# code (conformance/tools/transcribe.py and transcription/*.py, standard library only), the
# committed vector files, this recipe and the Python that runs it. The next run with the same
# digest says so and stops; any change to one of them runs it again (TRANSCRIBE_FORCE=1: always).
TRANSCRIBE_DIGEST := build/transcribe.digest
TRANSCRIBE_INPUTS := conformance/tools/transcribe.py $(sort $(wildcard conformance/tools/transcription/*.py)) \
	$(addprefix conformance/vectors/,$(TRANSCRIBE_FILES)) mk/conformance.mk
TRANSCRIBE_FORCE ?=

transcribe-reproduce: $(STAMP)
	@seed=$$($(PY) -c 'from conformance.tools.transcription.seed import find_seed; print(find_seed())' 2>/dev/null) || seed=""; \
	digest=$$({ $(PY) -VV; echo "seed $$(sha256sum < "$${seed:-/dev/null}")"; sha256sum $(TRANSCRIBE_INPUTS); } | sha256sum | cut -d' ' -f1); \
	if [ -n "$$seed" ] && [ -z "$(TRANSCRIBE_FORCE)" ] && [ "$$(cat $(TRANSCRIBE_DIGEST) 2>/dev/null)" = "$$digest" ]; then \
		echo "transcribe.py emit reproduced conformance/vectors/{$$(echo $(TRANSCRIBE_FILES) | tr ' ' ,)} from these very inputs before (seed, tool, vectors: $(TRANSCRIBE_DIGEST)); not run again"; \
		exit 0; \
	fi; \
	rm -rf $(TRANSCRIBE_OUT) $(TRANSCRIBE_DIGEST); \
	echo "$(TRANSCRIBE) emit --vectors $(TRANSCRIBE_OUT)"; \
	$(TRANSCRIBE) emit --vectors $(TRANSCRIBE_OUT) || exit 1; \
	for f in $(TRANSCRIBE_FILES); do \
		cmp conformance/vectors/$$f $(TRANSCRIBE_OUT)/$$f || { \
			echo "conformance/vectors/$$f differs from what transcribe.py emit writes ($(TRANSCRIBE_OUT)/$$f)"; exit 1; }; \
	done; \
	mkdir -p $(dir $(TRANSCRIBE_DIGEST)) && echo "$$digest" > $(TRANSCRIBE_DIGEST); \
	echo "transcribe.py emit reproduces conformance/vectors/{$$(echo $(TRANSCRIBE_FILES) | tr ' ' ,)} byte for byte"
