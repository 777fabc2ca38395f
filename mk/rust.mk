# Rust: the generated no_std crate (generated/rust) and its conformance driver
# (conformance/drivers/rust). Every build output goes to build/rust/.
RUST_TARGET_DIR := $(CURDIR)/build/rust
# Not incremental: make test builds each profile of the crate once from scratch, or not at all
# when nothing changed; incremental compilation cost 30% more CPU on those builds.
RUST_CARGO := CARGO_INCREMENTAL=0 CARGO_TARGET_DIR=$(RUST_TARGET_DIR) cargo
RUST_CRATE := --manifest-path generated/rust/Cargo.toml
RUST_DRIVER := --manifest-path conformance/drivers/rust/Cargo.toml
RUST_EMBEDDED := thumbv7em-none-eabihf

DRIVERS += rust-driver
LANG_TESTS += rust-test rust-size

.PHONY: rust-driver rust-test rust-fmt rust-clippy rust-unit rust-doc rust-embedded rust-size rust-package

## rust-driver: build the Rust conformance driver (conformance/driver rust)
# Not --locked: the driver's Cargo.lock records the generated crate's version (the document
# version), which a new spec revision changes; serde_json is pinned exactly in Cargo.toml.
rust-driver:
	$(RUST_CARGO) build --release $(RUST_DRIVER)

## rust-test: fmt, clippy, unit tests and doctests, docs, and the bare-metal build of the crate
# One step at a time, even under make -j: they share one target directory (build/rust), and
# cargo's lock does not stop one command from replacing an rlib that another one's doctests
# are linking against (seen with make test -j2: 4 doctests failed, the rlib gone).
rust-test:
	@$(MAKE) --no-print-directory -j1 rust-fmt rust-clippy rust-unit rust-doc rust-embedded rust-package

# The hand-written runtime (runtime/rust/, copied into the crate) is formatted where it lives too;
# through stdin, since its modules name files that only the generated crate has.
RUST_RUNTIME := $(sort $(shell find runtime/rust -name '*.rs'))
rust-fmt:
	@for f in $(RUST_RUNTIME); do rustfmt --edition 2024 --emit stdout < $$f | diff -u $$f - || { echo "rustfmt: $$f is not formatted"; exit 1; }; done
	cargo fmt --check $(RUST_CRATE)
	cargo fmt --check $(RUST_DRIVER)
	cargo fmt --check --manifest-path bench/rust/Cargo.toml
	cargo fmt --check --manifest-path bench/rust-size/Cargo.toml

rust-clippy:
	$(RUST_CARGO) clippy --locked $(RUST_CRATE) --all-targets -- -D warnings
	$(RUST_CARGO) clippy --locked $(RUST_CRATE) --all-targets --all-features -- -D warnings
	$(RUST_CARGO) clippy $(RUST_DRIVER) --all-targets -- -D warnings

# The doctests (85; edition 2024 compiles them into one program: 2.0 s of CPU, against about
# 18 s as 85 programs under edition 2021) are linked without debug info.
# They run again only when the crate or the toolchain changed: the stamp holds `rustc -V`, and is
# older than any file of the crate that changed (make generate rewrites only changed files).
RUST_DOCTEST_FLAGS := RUSTDOCFLAGS="-C strip=debuginfo"
RUST_UNIT_STAMP := $(RUST_TARGET_DIR)/.unit-passed
RUST_CRATE_FILES := $(shell find generated/rust -type f 2>/dev/null)
RUSTC_VERSION := $(shell rustc -V 2>/dev/null)
ifneq ($(RUSTC_VERSION),$(shell cat $(RUST_UNIT_STAMP) 2>/dev/null))
.PHONY: $(RUST_UNIT_STAMP)
endif
rust-unit: $(RUST_UNIT_STAMP)

$(RUST_UNIT_STAMP): $(RUST_CRATE_FILES) mk/rust.mk
	@rm -f $@
	$(RUST_DOCTEST_FLAGS) $(RUST_CARGO) test --locked $(RUST_CRATE)
	$(RUST_DOCTEST_FLAGS) $(RUST_CARGO) test --locked $(RUST_CRATE) --all-features
	$(RUST_CARGO) run --locked --quiet $(RUST_CRATE) --example readme # the README's example, default features
	@mkdir -p $(@D) && echo '$(RUSTC_VERSION)' > $@

# The crate as crates.io would take it (packaged, then built from the package).
rust-package:
	$(RUST_CARGO) package --locked --allow-dirty --quiet $(RUST_CRATE)

rust-doc:
	RUSTDOCFLAGS="-D warnings" $(RUST_CARGO) doc --locked --no-deps --all-features $(RUST_CRATE)

# no_std and allocation-free: the crate must build for a bare-metal Cortex-M4F.
rust-embedded:
	$(RUST_CARGO) build --locked --release $(RUST_CRATE) --target $(RUST_EMBEDDED)

## rust-size: the flash the crate takes in a Cortex-M4 firmware (opt-level "s", LTO, panic=abort)
# bench/rust-size is a staticlib whose C-ABI functions decode a packet, encode it again and run
# the stream parser: every decoder and encoder is reachable. Counted: the .text and .rodata of
# its link-time-optimised object, that is the crate and the parts of core it uses; memcpy and
# the like come from compiler_builtins, which every firmware links anyway. Three builds: every
# protocol version, the newest only, and every version with fast-crc.
RUST_SIZE_DIR := $(CURDIR)/build/rust-size
ARM_SIZE ?= arm-none-eabi-size
ARM_AR ?= arm-none-eabi-ar
rust-size:
	@for features in "" newest-only fast-crc; do \
	  CARGO_TARGET_DIR=$(RUST_SIZE_DIR)/$${features:-default} cargo build --quiet --release \
	    --manifest-path bench/rust-size/Cargo.toml --target $(RUST_EMBEDDED) $${features:+--features $$features} || exit 1; \
	  objs=$(RUST_SIZE_DIR)/$${features:-default}/objs; rm -rf $$objs; mkdir -p $$objs; \
	  (cd $$objs && $(ARM_AR) x ../$(RUST_EMBEDDED)/release/libxfgcu_size.a) || exit 1; \
	  $(ARM_SIZE) -A $$objs/xfgcu_size-*.o | awk -v f="$${features:-default}" \
	    '$$1 ~ /^\.text/ { t += $$2 } $$1 ~ /^\.rodata/ { r += $$2 } $$1 ~ /^\.(data|bss)/ && $$2 > 0 { w += $$2 } \
	     END { printf "Rust crate for Cortex-M4 (opt-level s, LTO), %s: .text %d bytes, .rodata %d bytes, .data/.bss %d\n", f, t, r, w; exit w > 0 }' || exit 1; \
	done

# ---- benchmark (issue 7) and fuzzing (issue 5) ---------------------------------------------
# bench/rust and fuzz/rust are cargo projects of their own (path dependency on generated/rust).
# Not --locked, like the driver: their Cargo.lock pins every dependency, but it also records the
# generated crate's version, which a new spec revision changes.
RUST_BENCH_DIR := $(CURDIR)/build/rust-bench
RUST_FUZZ_DIR := $(CURDIR)/build/rust-fuzz
RUST_FUZZ_BIN := $(RUST_FUZZ_DIR)/x86_64-unknown-linux-gnu/release
RUST_FUZZ_TARGETS := decode stream

FUZZERS += fuzz-rust

.PHONY: bench-rust bench-rust-build fuzz-rust

## bench-rust: xfgcu against deku and a hand-written codec (Criterion); the last stdout line is JSON
# Criterion's report goes to stdout before it; build messages and the summary table to stderr.
# RUST_BENCH_FEATURES=fast-crc times the crate with that feature (results named rust-fast-crc-...).
RUST_BENCH_FEATURES ?=
# One target directory for both: a change of features rebuilds only xfgcu and the bench itself,
# and cargo keeps both builds: going back to the other one relinks nothing, it copies the binary.
bench-rust:
	@CARGO_TARGET_DIR=$(RUST_BENCH_DIR) cargo build --quiet --release \
	  --manifest-path bench/rust/Cargo.toml $(if $(RUST_BENCH_FEATURES),--features $(RUST_BENCH_FEATURES))
	@CRITERION_HOME=$(RUST_BENCH_DIR)/criterion-$(or $(RUST_BENCH_FEATURES),default) $(RUST_BENCH_DIR)/release/xfgcu-bench

# bench-rust-build: both builds of the benchmark, one after the other (they share the target directory)
bench-rust-build:
	@for features in "" fast-crc; do \
	  CARGO_TARGET_DIR=$(RUST_BENCH_DIR) cargo build --quiet --release \
	    --manifest-path bench/rust/Cargo.toml $${features:+--features $$features} || exit 1; \
	done

## fuzz-rust: the cargo-fuzz targets of fuzz/rust (nightly, AddressSanitizer), FUZZ_SECONDS each
# The targets are built by cargo-fuzz and run directly, so that crash artifacts land in
# build/fuzz/rust-<target>-artifacts/ and the corpus in build/fuzz/rust-<target>/.
fuzz-rust: build/fuzz/corpus-seed
	cargo +nightly fuzz build --fuzz-dir fuzz/rust --target-dir $(RUST_FUZZ_DIR)
	@for target in $(RUST_FUZZ_TARGETS); do \
		mkdir -p build/fuzz/rust-$$target build/fuzz/rust-$$target-artifacts; \
		$(RUST_FUZZ_BIN)/$$target build/fuzz/rust-$$target build/fuzz/corpus-seed \
			-artifact_prefix=build/fuzz/rust-$$target-artifacts/ \
			-max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 > build/fuzz/rust-$$target.log 2>&1 \
			|| { tail -30 build/fuzz/rust-$$target.log; exit 1; }; \
		echo "rust $$target: $$(grep -h 'stat::number_of_executed_units' build/fuzz/rust-$$target.log | tr -s ' ' | cut -d' ' -f2) executions, no crash"; \
	done
