#!/usr/bin/env bash
# Rust: what `make rust-test rust-driver fuzz-rust` needs beyond cargo and rustup (which come
# with the machine): the bare-metal target, the rustfmt and clippy components, a nightly
# toolchain and cargo-fuzz, pinned. All of it goes to the calling user's ~/.rustup and
# ~/.cargo: no root needed. Idempotent; run by .ci/setup (make setup), or alone.
set -euo pipefail
source "$(dirname "$0")/lib.bash"
# Without them: rustup's installer (https://rustup.rs), then its environment for this shell.
RUSTUP_INSTALL="curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y && . \"\$HOME/.cargo/env\""
need_cmd cargo "$RUSTUP_INSTALL" "Rust: builds and tests the crate and its conformance driver"
need_cmd rustup "$RUSTUP_INSTALL" "Rust: installs the target, components and nightly toolchain"
need_user "rust target thumbv7em-none-eabihf" \
  "rustup target list --installed | grep -qx thumbv7em-none-eabihf" \
  "rustup target add thumbv7em-none-eabihf" \
  "Rust: the bare-metal Cortex-M4F build of the no_std crate (rust-embedded, rust-size)"
need_user "rust component rustfmt" \
  "rustup component list --installed | grep -q '^rustfmt'" \
  "rustup component add rustfmt" \
  "Rust: cargo fmt --check, and make generate formats the crate with rustfmt"
need_user "rust component clippy" \
  "rustup component list --installed | grep -q '^clippy'" \
  "rustup component add clippy" \
  "Rust: cargo clippy -D warnings (rust-clippy)"
# `make fuzz-rust` (issue 5): nightly (AddressSanitizer, -Zsanitizer) and cargo-fuzz, pinned;
# `cargo install --locked` builds it from crates.io with its own lock file.
CARGO_FUZZ_VERSION=0.13.2
need_user "rust toolchain nightly" \
  "rustup toolchain list | grep -q '^nightly'" \
  "rustup toolchain install nightly --profile minimal" \
  "Rust: the cargo-fuzz targets of make fuzz (AddressSanitizer needs nightly)"
need_user "cargo-fuzz $CARGO_FUZZ_VERSION" \
  "[ \"\$(cargo fuzz --version 2>/dev/null)\" = 'cargo-fuzz $CARGO_FUZZ_VERSION' ]" \
  "cargo install cargo-fuzz --version $CARGO_FUZZ_VERSION --locked" \
  "Rust: runs the fuzz targets of fuzz/rust (make fuzz)" \
  cargo-fuzz
show_version cargo --version
show_version rustup run nightly rustc --version
show_version cargo fuzz --version
setup_main "$@"
