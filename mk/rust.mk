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
