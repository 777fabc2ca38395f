#!/usr/bin/env bash
# sigrok-cli for tests/test_sigrok.py (runs the generated protocol decoder over a UART capture).
# Idempotent; run by .ci/setup (make setup), or alone (as root, or with a sudo that asks no password).
set -euo pipefail
source "$(dirname "$0")/lib.bash"
need_apt sigrok-cli sigrok-cli "tests/test_sigrok.py runs the generated protocol decoder over UART captures"
show_version sigrok-cli --version
setup_main "$@"
