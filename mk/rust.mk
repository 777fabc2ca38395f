# Rust: the generated no_std crate (generated/rust) and its conformance driver
# (conformance/drivers/rust). Every build output goes to build/rust/.
RUST_TARGET_DIR := $(CURDIR)/build/rust
RUST_CARGO := CARGO_TARGET_DIR=$(RUST_TARGET_DIR) cargo
RUST_CRATE := --manifest-path generated/rust/Cargo.toml
RUST_DRIVER := --manifest-path conformance/drivers/rust/Cargo.toml
RUST_EMBEDDED := thumbv7em-none-eabihf

DRIVERS += rust-driver
LANG_TESTS += rust-test

.PHONY: rust-driver rust-test rust-fmt rust-clippy rust-unit rust-doc rust-embedded

## rust-driver: build the Rust conformance driver (conformance/driver rust)
# Not --locked: the driver's Cargo.lock records the generated crate's version (the document
# version), which a new spec revision changes; serde_json is pinned exactly in Cargo.toml.
rust-driver:
	$(RUST_CARGO) build --release $(RUST_DRIVER)

## rust-test: fmt, clippy, unit tests and doctests, docs, and the bare-metal build of the crate
rust-test: rust-fmt rust-clippy rust-unit rust-doc rust-embedded

rust-fmt:
	cargo fmt --check $(RUST_CRATE)
	cargo fmt --check $(RUST_DRIVER)

rust-clippy:
	$(RUST_CARGO) clippy --locked $(RUST_CRATE) --all-targets -- -D warnings
	$(RUST_CARGO) clippy --locked $(RUST_CRATE) --all-targets --all-features -- -D warnings
	$(RUST_CARGO) clippy $(RUST_DRIVER) --all-targets -- -D warnings

rust-unit:
	$(RUST_CARGO) test --locked $(RUST_CRATE)
	$(RUST_CARGO) test --locked $(RUST_CRATE) --all-features

rust-doc:
	RUSTDOCFLAGS="-D warnings" $(RUST_CARGO) doc --locked --no-deps --all-features $(RUST_CRATE)

# no_std and allocation-free: the crate must build for a bare-metal Cortex-M4F.
rust-embedded:
	$(RUST_CARGO) build --locked --release $(RUST_CRATE) --target $(RUST_EMBEDDED)

# ---- benchmark (issue 7) and fuzzing (issue 5) ---------------------------------------------
# bench/rust and fuzz/rust are cargo projects of their own (path dependency on generated/rust).
# Not --locked, like the driver: their Cargo.lock pins every dependency, but it also records the
# generated crate's version, which a new spec revision changes.
RUST_BENCH_DIR := $(CURDIR)/build/rust-bench
RUST_FUZZ_DIR := $(CURDIR)/build/rust-fuzz
RUST_FUZZ_BIN := $(RUST_FUZZ_DIR)/x86_64-unknown-linux-gnu/release
RUST_FUZZ_TARGETS := decode stream

FUZZERS += fuzz-rust

.PHONY: bench-rust fuzz-rust

## bench-rust: xfgcu against deku and a hand-written codec (Criterion); the last stdout line is JSON
# Criterion's report goes to stdout before it; build messages and the summary table to stderr.
bench-rust:
	@CARGO_TARGET_DIR=$(RUST_BENCH_DIR) cargo build --quiet --release --manifest-path bench/rust/Cargo.toml
	@CRITERION_HOME=$(RUST_BENCH_DIR)/criterion $(RUST_BENCH_DIR)/release/xfgcu-bench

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
