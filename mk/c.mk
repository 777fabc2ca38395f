# The generated C codec (generated/c): warning-free builds with gcc, clang and
# arm-none-eabi-gcc (Cortex-M4, -Os), unit tests and the conformance driver under
# AddressSanitizer + UndefinedBehaviorSanitizer, a CMake consumer build, and the
# codec's size. Every build output goes under build/c/.
#
#   make c-driver   the conformance driver (conformance/drivers/c/run runs it)
#   make c-test     everything else; prints the Cortex-M4 size of the codec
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
C_OBJECTS := $(foreach cc,gcc clang arm,$(C_OUT)/$(cc)/gcu.o $(C_OUT)/$(cc)/gcu_reflect.o)

DRIVERS += c-driver
LANG_TESTS += c-test

.PHONY: c-driver c-test c-size

c-driver: $(C_OUT)/conformance-driver

$(C_OUT)/conformance-driver: $(C_CODEC) $(wildcard $(C_DRIVER_DIR)/*.c $(C_DRIVER_DIR)/*.h)
	@test -n "$(GCU_SRCS)" || { echo "generated/c/gcu.mk is missing: run .venv/bin/python -m generator generate --lang c"; exit 1; }
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $(GCU_SRCS) $(GCU_REFLECT_SRCS) $(wildcard $(C_DRIVER_DIR)/*.c)

# The driver once more with clang, for its warnings (the suite runs the gcc-sanitized one).
$(C_OUT)/conformance-driver-clang: $(C_CODEC) $(wildcard $(C_DRIVER_DIR)/*.c $(C_DRIVER_DIR)/*.h)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_CFLAGS) -o $@ $(GCU_SRCS) $(GCU_REFLECT_SRCS) $(wildcard $(C_DRIVER_DIR)/*.c)

$(C_OUT)/gcc/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O2 -c $< -o $@

$(C_OUT)/clang/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 -c $< -o $@

$(C_OUT)/arm/%.o: $(GCU_DIR)/%.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_ARM_CC) $(C_WARN) $(C_ARM_FLAGS) -c $< -o $@

$(C_OUT)/test_codec: $(C_TESTS)/test_codec.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $< $(GCU_SRCS)

$(C_OUT)/test_codec_clang: $(C_TESTS)/test_codec.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_CLANG) $(C_WARN) -O2 $(GCU_CFLAGS) -o $@ $< $(GCU_SRCS)

$(C_OUT)/example: $(C_TESTS)/example.c $(C_CODEC)
	@mkdir -p $(@D)
	$(C_GCC) $(C_WARN) -O1 -g $(C_SAN) $(GCU_CFLAGS) -o $@ $< $(GCU_SRCS)

# The golden packets, one hex line each, for test_codec.
$(C_OUT)/golden.hex: conformance/vectors/packets.yaml
	@mkdir -p $(@D)
	sed -n 's/^ *hex: *"\([0-9a-fA-F]*\)".*/\1/p' $< > $@

c-test: $(C_OBJECTS) $(C_OUT)/test_codec $(C_OUT)/test_codec_clang $(C_OUT)/example $(C_OUT)/golden.hex $(C_OUT)/conformance-driver $(C_OUT)/conformance-driver-clang
	@test "$(GCU_SRCS)" = "generated/c/gcu.c" || { echo "gcu.mk: GCU_SRCS is '$(GCU_SRCS)'"; exit 1; }
	$(C_OUT)/test_codec $(C_OUT)/golden.hex
	$(C_OUT)/test_codec_clang $(C_OUT)/golden.hex
	$(C_OUT)/example | diff -u $(C_TESTS)/example.expected -
	$(C_OUT)/conformance-driver < $(C_TESTS)/driver_smoke.jsonl > $(C_OUT)/driver_smoke.out
	@test "$$(wc -l < $(C_OUT)/driver_smoke.out)" -eq "$$(grep -c '[^ ]' $(C_TESTS)/driver_smoke.jsonl)" || { echo "driver: one answer per request expected"; exit 1; }
	$(C_CMAKE) -S $(C_TESTS)/cmake -B $(C_OUT)/cmake -DGCU_DIR=$(abspath $(GCU_DIR)) -DCMAKE_BUILD_TYPE=Release > $(C_OUT)/cmake.log
	$(C_CMAKE) --build $(C_OUT)/cmake >> $(C_OUT)/cmake.log
	$(C_OUT)/cmake/example | diff -u $(C_TESTS)/example.expected -
	@$(MAKE) --no-print-directory c-size

# No writable data in the codec (reentrant: no global mutable state), and its size.
c-size: $(C_OUT)/arm/gcu.o $(C_OUT)/arm/gcu_reflect.o
	@$(C_ARM_SIZE) -A $(C_OUT)/arm/gcu.o | awk '$$1 ~ /^\.(data|bss)/ && $$2 > 0 { print "gcu.o has writable data: " $$0; bad = 1 } END { exit bad }'
	@$(C_ARM_SIZE) $(C_OUT)/arm/gcu.o $(C_OUT)/arm/gcu_reflect.o
	@$(C_ARM_SIZE) -A $(C_OUT)/arm/gcu.o | awk '$$1 == ".text" { t = $$2 } $$1 ~ /^\.rodata/ { r += $$2 } END { printf "C codec for Cortex-M4 (-Os): .text %d bytes, .rodata %d bytes (tables and names), no .data/.bss\n", t, r }'
