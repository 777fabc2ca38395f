#!/usr/bin/env bash
# CI: tshark for tests/test_wireshark.py (runs the generated Lua dissector over a pcap).
# Idempotent: does nothing when tshark is already installed.
set -euo pipefail

if command -v tshark >/dev/null 2>&1; then
  echo "tshark already installed: $(tshark --version | head -n 1)"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
# Do not ask whether non-root users may capture: the tests only read files.
echo "wireshark-common wireshark-common/install-setuid boolean false" | $SUDO debconf-set-selections
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends tshark
tshark --version | head -n 1
