#!/usr/bin/env bash
# Rust: what `make rust-test rust-driver` needs beyond the preinstalled cargo and rustup:
# the bare-metal target and the rustfmt and clippy components. Idempotent.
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
