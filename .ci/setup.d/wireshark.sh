#!/usr/bin/env bash
# tshark for tests/test_wireshark.py (runs the generated Lua dissector over a pcap).
# Idempotent; run by .ci/setup (make setup), or alone (as root, or with a sudo that asks no password).
set -euo pipefail
source "$(dirname "$0")/lib.bash"
need_apt tshark tshark "tests/test_wireshark.py runs the generated Lua dissector over pcaps"
# Do not ask whether non-root users may capture: the tests only read files.
before_apt() {
  echo "wireshark-common wireshark-common/install-setuid boolean false" | "$@" debconf-set-selections
}
show_version tshark --version
setup_main "$@"
