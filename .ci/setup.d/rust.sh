#!/usr/bin/env bash
# Rust: what `make rust-test rust-driver fuzz-rust` needs beyond the preinstalled cargo and
# rustup: the bare-metal target, the rustfmt and clippy components, a nightly toolchain and
# cargo-fuzz. Idempotent.
set -euo pipefail
if ! command -v cargo >/dev/null 2>&1 || ! command -v rustup >/dev/null 2>&1; then
  echo "rust.sh: cargo and rustup must be installed (they come with the machine)" >&2
  exit 1
fi
cargo --version
if ! rustup target list --installed | grep -qx thumbv7em-none-eabihf; then
  rustup target add thumbv7em-none-eabihf
fi
installed="$(rustup component list --installed)"
for component in rustfmt clippy; do
  if ! grep -q "^$component" <<<"$installed"; then
    rustup component add "$component"
  fi
done

# `make fuzz-rust` (issue 5): a nightly toolchain (AddressSanitizer, -Zsanitizer) and
# cargo-fuzz, pinned. `cargo install --locked` builds it from crates.io with its own lock file.
CARGO_FUZZ_VERSION=0.13.2
toolchains="$(rustup toolchain list)"
if ! grep -q '^nightly' <<<"$toolchains"; then
  rustup toolchain install nightly --profile minimal
fi
rustup run nightly rustc --version
if [ "$(cargo fuzz --version 2>/dev/null)" != "cargo-fuzz $CARGO_FUZZ_VERSION" ]; then
  cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
fi
cargo fuzz --version
