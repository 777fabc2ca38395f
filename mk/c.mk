# The generated C codec (generated/c): warning-free builds with gcc, clang and
# arm-none-eabi-gcc (Cortex-M4, -Os), unit tests and the conformance driver under
# AddressSanitizer + UndefinedBehaviorSanitizer, a CMake consumer build, and the
# codec's size. Every build output goes under build/c/.
#
#   make c-driver   the conformance driver (conformance/drivers/c/run runs it)
#   make c-test     everything else; prints the Cortex-M4 size of the codec, with every
#                   protocol version and with the newest only (GCU_NEWEST_ONLY)
#   make fuzz-c     the libFuzzer targets of fuzz/c, FUZZ_SECONDS each (also in `make fuzz`)
#   make bench-c    the benchmark of bench/c: ONE JSON line on stdout
#
# The codec's own Makefile fragment names its sources (GCU_SRCS, GCU_CFLAGS, ...):
# using it here is also its test.
-include generated/c/gcu.mk

C_OUT := build/c
C_TESTS := tests/c
C_DRIVER_DIR := conformance/drivers/c
C_WARN := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wcast-align -Werror
C_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
C_GCC ?= gcc
C_CLANG ?= clang
C_ARM_CC ?= arm-none-eabi-gcc
C_ARM_SIZE ?= arm-none-eabi-size
C_ARM_FLAGS := -mcpu=cortex-m4 -mthumb -Os
C_CMAKE ?= cmake
C_CODEC := $(GCU_SRCS) $(GCU_HDRS) $(GCU_REFLECT_SRCS) $(GCU_REFLECT_HDRS)
# The codec's translation units: gcu.c (generated) and the runtime copied beside it (gcu_stream.c ...);
# the optional reflection tables' units: gcu_reflect.c (generated) and gcu_reflect_find.c (runtime).
C_UNITS := $(notdir $(basename $(GCU_SRCS)))
C_REFLECT_UNITS := $(notdir $(basename $(GCU_REFLECT_SRCS)))
C_OBJECTS := $(foreach cc,gcc clang arm,$(foreach u,$(C_UNITS) $(C_REFLECT_UNITS),$(C_OUT)/$(cc)/$(u).o))
# The codec once more built with only the newest protocol version (GCU_NEWEST_ONLY: -DGCU_NO_V0_1 ...).
C_NEWEST_OBJECTS := $(foreach cc,gcc clang arm,$(foreach u,$(C_UNITS) $(C_REFLECT_UNITS),$(C_OUT)/$(cc)-newest/$(u).o))
# The hand-written runtime (runtime/c/) compiled where it lives, against the generated gcu.h, by
# every compiler: its own lint, apart from the copies in generated/c.
C_RUNTIME_DIR := runtime/c
C_RUNTIME_SRCS := $(wildcard $(C_RUNTIME_DIR)/*.c)
C_RUNTIME_OBJECTS := $(foreach cc,gcc clang arm,$(patsubst $(C_RUNTIME_DIR)/%.c,$(C_OUT)/runtime-$(cc)/%.o,$(C_RUNTIME_SRCS)))

DRIVERS += c-driver
PYTEST_NEEDS += $(C_OUT)/stream_tool
LANG_TESTS += c-test

.PHONY: c-driver c-test c-size

c-driver: $(C_OUT)/conformance-driver

# The codec compiled once per compiler and flags, and linked into every program below that
# uses those flags (gcu.c under the sanitizers takes a few seconds: once, not once per program).
C_SAN_CODEC := $(foreach u,$(C_UNITS),$(C_OUT)/san/$(u).o)
C_SAN_OBJECTS := $(C_SAN_CODEC) $(foreach u,$(C_REFLECT_UNITS),$(C_OUT)/san/$(u).o)
C_CLANG_CODEC := $(foreach u,$(C_UNITS),$(C_OUT)/clang/$(u).o)
C_CLANG_OBJECTS := $(C_CLANG_CODEC) $(foreach u,$(C_REFLECT_UNITS),$(C_OUT)/clang/$(u).o)

$(C_OUT)/san/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@test -n "$(GCU_SRCS)" || { echo "generated/c/gcu.mk is missing: run .venv/bin/python -m generator generate --lang c"; exit 1; }
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -c $< -o $@

$(C_OUT)/conformance-driver: $(C_SAN_OBJECTS) $(wildcard $(C_DRIVER_DIR)/*.c $(C_DRIVER_DIR)/*.h)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $(C_SAN_OBJECTS) $(wildcard $(C_DRIVER_DIR)/*.c)

# The driver once more with clang, for its warnings (the suite runs the gcc-sanitized one).
$(C_OUT)/conformance-driver-clang: $(C_CLANG_OBJECTS) $(wildcard $(C_DRIVER_DIR)/*.c $(C_DRIVER_DIR)/*.h)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_CFLAGS) -o $@ $(C_CLANG_OBJECTS) $(wildcard $(C_DRIVER_DIR)/*.c)

$(C_OUT)/gcc/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O2 -c $< -o $@

$(C_OUT)/clang/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 -c $< -o $@

# -fcallgraph-info=su also writes <object>.ci: each function's frame size and calls (see c-size).
$(C_OUT)/arm/%.o: $(GCU_DIR)/%.c $(C_CODEC) mk/c.mk
	@mkdir -p $(@D)
	$(C_ARM_CC) $(C_WARN) $(C_ARM_FLAGS) -fcallgraph-info=su -c $< -o $@

$(C_OUT)/gcc-newest/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O2 $(GCU_NEWEST_ONLY) -c $< -o $@

$(C_OUT)/clang-newest/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_NEWEST_ONLY) -c $< -o $@

$(C_OUT)/arm-newest/%.o: $(GCU_DIR)/%.c $(C_CODEC) mk/c.mk
	@mkdir -p $(@D)
	$(C_ARM_CC) $(C_WARN) $(C_ARM_FLAGS) $(GCU_NEWEST_ONLY) -fcallgraph-info=su -c $< -o $@

$(C_OUT)/runtime-gcc/%.o: $(C_RUNTIME_DIR)/%.c $(wildcard $(C_RUNTIME_DIR)/*.h) $(GCU_HDRS) $(GCU_REFLECT_HDRS)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O2 $(GCU_CFLAGS) -c $< -o $@

$(C_OUT)/runtime-clang/%.o: $(C_RUNTIME_DIR)/%.c $(wildcard $(C_RUNTIME_DIR)/*.h) $(GCU_HDRS) $(GCU_REFLECT_HDRS)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_CFLAGS) -c $< -o $@

$(C_OUT)/runtime-arm/%.o: $(C_RUNTIME_DIR)/%.c $(wildcard $(C_RUNTIME_DIR)/*.h) $(GCU_HDRS) $(GCU_REFLECT_HDRS) mk/c.mk
	@mkdir -p $(@D)
	$(C_ARM_CC) $(C_WARN) $(C_ARM_FLAGS) $(GCU_CFLAGS) -c $< -o $@

$(C_OUT)/test_codec_newest: $(C_TESTS)/test_codec.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) $(GCU_NEWEST_ONLY) -o $@ $< $(GCU_SRCS)

# The slice-by-8 CRC (-DGCU_CRC_SLICE8) under the sanitizers: the golden packets decode only if it
# computes the byte table's CRC.
$(C_OUT)/test_codec_slice8: $(C_TESTS)/test_codec.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -DGCU_CRC_SLICE8 -o $@ $< $(GCU_SRCS)

$(C_OUT)/test_codec: $(C_TESTS)/test_codec.c $(C_SAN_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $< $(C_SAN_CODEC)

$(C_OUT)/test_codec_clang: $(C_TESTS)/test_codec.c $(C_CLANG_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_CFLAGS) -o $@ $< $(C_CLANG_CODEC)

# The stream parser with all its counters, for tests/c/test_c_stream_matches_python.py
# (built before pytest: PYTEST_NEEDS).
$(C_OUT)/stream_tool: $(C_TESTS)/stream_tool.c $(C_SAN_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $< $(C_SAN_CODEC)

$(C_OUT)/example: $(C_TESTS)/example.c $(C_SAN_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $< $(C_SAN_CODEC)

# The golden packets, one hex line each, for test_codec.
$(C_OUT)/golden.hex: conformance/vectors/packets.yaml
	@mkdir -p $(@D)
	@sed -n 's/^ *hex: *"\([0-9a-fA-F]*\)".*/\1/p' $< > $@

c-test: $(C_OBJECTS) $(C_NEWEST_OBJECTS) $(C_RUNTIME_OBJECTS) $(C_OUT)/test_codec $(C_OUT)/test_codec_clang $(C_OUT)/test_codec_newest $(C_OUT)/test_codec_slice8 $(C_OUT)/stream_tool $(C_OUT)/example $(C_OUT)/golden.hex $(C_OUT)/conformance-driver $(C_OUT)/conformance-driver-clang
	@test "$(GCU_SRCS)" = "generated/c/gcu.c $(patsubst $(C_RUNTIME_DIR)/%,generated/c/%,$(sort $(filter-out $(C_RUNTIME_DIR)/gcu_reflect%,$(C_RUNTIME_SRCS))))" || { echo "gcu.mk: GCU_SRCS is '$(GCU_SRCS)'"; exit 1; }
	@test "$(GCU_REFLECT_SRCS)" = "generated/c/gcu_reflect.c $(patsubst $(C_RUNTIME_DIR)/%,generated/c/%,$(sort $(filter $(C_RUNTIME_DIR)/gcu_reflect%,$(C_RUNTIME_SRCS))))" || { echo "gcu.mk: GCU_REFLECT_SRCS is '$(GCU_REFLECT_SRCS)'"; exit 1; }
	$(C_OUT)/test_codec $(C_OUT)/golden.hex
	$(C_OUT)/test_codec_clang $(C_OUT)/golden.hex
	$(C_OUT)/test_codec_newest $(C_OUT)/golden.hex
	$(C_OUT)/test_codec_slice8 $(C_OUT)/golden.hex
	$(C_OUT)/example | diff -u $(C_TESTS)/example.expected -
	$(C_OUT)/conformance-driver < $(C_TESTS)/driver_smoke.jsonl > $(C_OUT)/driver_smoke.out
	@test "$$(wc -l < $(C_OUT)/driver_smoke.out)" -eq "$$(grep -c '[^ ]' $(C_TESTS)/driver_smoke.jsonl)" || { echo "driver: one answer per request expected"; exit 1; }
	$(C_CMAKE) -S $(C_TESTS)/cmake -B $(C_OUT)/cmake -DGCU_DIR=$(abspath $(GCU_DIR)) -DCMAKE_BUILD_TYPE=Release > $(C_OUT)/cmake.log
	@rm -f $(C_OUT)/cmake/gcu/libgcu_reflect.a
	MAKEFLAGS= $(C_CMAKE) --build $(C_OUT)/cmake >> $(C_OUT)/cmake.log
	$(C_OUT)/cmake/example | diff -u $(C_TESTS)/example.expected -
	@test ! -e $(C_OUT)/cmake/gcu/libgcu_reflect.a || { echo "cmake: a firmware consumer built gcu_reflect"; exit 1; }
	MAKEFLAGS= $(C_CMAKE) --build $(C_OUT)/cmake --target gcu_reflect >> $(C_OUT)/cmake.log
	@$(MAKE) --no-print-directory c-size

# No writable data in the codec (reentrant: no global mutable state), and its size, with every
# protocol version and with the newest only (GCU_NEWEST_ONLY). Then the worst-case stack of
# every public function on the Cortex-M4, from GCC's call graph: no recursion, no dynamic
# frame, no indirect call, and at most C_STACK_LIMIT bytes.
C_STACK_LIMIT ?= 256
C_ARM_CODEC := $(foreach u,$(C_UNITS),$(C_OUT)/arm/$(u).o)
C_ARM_NEWEST_CODEC := $(foreach u,$(C_UNITS),$(C_OUT)/arm-newest/$(u).o)
C_ARM_REFLECT := $(foreach u,$(C_REFLECT_UNITS),$(C_OUT)/arm/$(u).o)
c-size: $(C_ARM_CODEC) $(C_ARM_REFLECT) $(C_ARM_NEWEST_CODEC)
	@for o in $(C_ARM_CODEC) $(C_ARM_NEWEST_CODEC); do \
		$(C_ARM_SIZE) -A $$o | awk -v o=$$o '$$1 ~ /^\.(data|bss)/ && $$2 > 0 { print o " has writable data: " $$0; bad = 1 } END { exit bad }' || exit 1; \
	done
	@$(C_ARM_SIZE) $(C_ARM_CODEC) $(C_ARM_REFLECT) $(C_ARM_NEWEST_CODEC)
	@$(C_ARM_SIZE) -A $(C_ARM_CODEC) | awk '$$1 == ".text" { t += $$2 } $$1 ~ /^\.rodata/ { r += $$2 } END { printf "C codec for Cortex-M4 (-Os): .text %d bytes, .rodata %d bytes (tables and names), no .data/.bss\n", t, r }'
	@$(C_ARM_SIZE) -A $(C_ARM_NEWEST_CODEC) | awk '$$1 == ".text" { t += $$2 } $$1 ~ /^\.rodata/ { r += $$2 } END { printf "  newest protocol only ($(GCU_NEWEST_ONLY)): .text %d bytes, .rodata %d bytes\n", t, r }'
	@echo "C codec for Cortex-M4 (-Os): worst-case stack of the public functions (limit $(C_STACK_LIMIT) bytes)"
	@$(PYTHON) tests/c/stack_usage.py $(C_STACK_LIMIT) $(C_ARM_CODEC:.o=.ci) $(C_ARM_REFLECT:.o=.ci)

# ---- Fuzzing (`make fuzz-c`, also run by `make fuzz`) ----------------------------------------
# libFuzzer targets in fuzz/c/, built with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer (every UB report aborts, so it is a crash), run for
# FUZZ_SECONDS each on the seed corpus of the conformance vectors. New inputs go to
# build/c/fuzz/corpus-<target>, a crashing input to build/c/fuzz/<target>-crash-*.
FUZZERS += fuzz-c
C_FUZZ_OUT := $(C_OUT)/fuzz
C_FUZZ_TARGETS := decode stream
C_FUZZ_FLAGS := -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: fuzz-c c-fuzzers
c-fuzzers: $(foreach t,$(C_FUZZ_TARGETS),$(C_FUZZ_OUT)/fuzz_$(t))

$(C_FUZZ_OUT)/fuzz_%: fuzz/c/fuzz_%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) $(C_FUZZ_FLAGS) $(GCU_CFLAGS) -o $@ $< $(GCU_SRCS)

fuzz-c: build/fuzz/corpus-seed c-fuzzers
	@for target in $(C_FUZZ_TARGETS); do \
		mkdir -p $(C_FUZZ_OUT)/corpus-$$target; \
		$(C_FUZZ_OUT)/fuzz_$$target $(C_FUZZ_OUT)/corpus-$$target build/fuzz/corpus-seed \
			-max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -artifact_prefix=$(C_FUZZ_OUT)/$$target- \
			2> $(C_FUZZ_OUT)/$$target.log \
			|| { tail -40 $(C_FUZZ_OUT)/$$target.log; echo "c $$target: CRASH (input in $(C_FUZZ_OUT)/$$target-*)"; exit 1; }; \
		echo "c $$target: $$(grep -h 'stat::number_of_executed_units' $(C_FUZZ_OUT)/$$target.log | tr -s ' ' | cut -d' ' -f2) executions, no crash"; \
	done

# ---- Benchmark (`make bench-c`) --------------------------------------------------------------
# The generated codec against the hand-written baseline of bench/c (both -O2, gcc), verified
# against the golden packets first, timed interleaved, plus stream parser and CRC throughput
# and callgrind instruction counts per decode. stdout is ONE JSON line (every build step is
# quiet; run it as `make --no-print-directory -s bench-c`).
C_BENCH_CFLAGS := -std=c99 -O2 -Wall -Wextra -Werror

# Two builds, each with the same CRC in both codecs: the byte table (default) and slice-by-8
# (-DGCU_CRC_SLICE8 -DHW_CRC_SLICE8, results named c-slice8-...). C_BENCH_CRC picks one.
C_BENCH_CRC ?= table

.PHONY: bench-c
bench-c: $(C_OUT)/bench/bench_c_$(C_BENCH_CRC) $(C_OUT)/golden.hex
	@bench/c/run.sh $(C_OUT)/bench/bench_c_$(C_BENCH_CRC) $(C_OUT)/golden.hex $(C_OUT)/bench/$(C_BENCH_CRC)

$(C_OUT)/bench/bench_c_table $(C_OUT)/bench/bench_c_slice8: $(C_OUT)/bench/bench_c_%: bench/c/bench.c bench/c/handwritten.c bench/c/handwritten.h $(C_CODEC)
	@mkdir -p $(@D)
	@$(C_GCC) $(C_BENCH_CFLAGS) $(GCU_CFLAGS) $(if $(filter slice8,$*),-DGCU_CRC_SLICE8 -DHW_CRC_SLICE8) -Ibench/c -o $@ bench/c/bench.c bench/c/handwritten.c $(GCU_SRCS) >&2
