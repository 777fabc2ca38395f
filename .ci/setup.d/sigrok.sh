#!/usr/bin/env bash
# CI: sigrok-cli for tests/test_sigrok.py (runs the generated protocol decoder over a UART capture).
# Idempotent: does nothing when sigrok-cli is already installed.
set -euo pipefail

if command -v sigrok-cli >/dev/null 2>&1; then
  echo "sigrok-cli already installed: $(sigrok-cli --version | head -n 1)"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends sigrok-cli
sigrok-cli --version | head -n 1
