#!/usr/bin/env bash
# TypeScript (make typescript-driver typescript-test): Node 20 or newer with npm, which come
# with the machine. The npm tools themselves (typescript, eslint, typescript-eslint,
# @types/node) are pinned by conformance/drivers/typescript/package-lock.json and installed
# into build/typescript/ by `npm ci` when make first needs them. The inspector page's browser
# tests (tests/test_typescript_inspector.py) drive Debian's headless Chromium with
# playwright-core (pinned in the same lock file); Playwright never downloads a browser here.
# Idempotent; run by .ci/setup (make setup), or alone (as root, or with a sudo that asks no password).
set -euo pipefail
source "$(dirname "$0")/lib.bash"
NODE_HOWTO="install Node 20 or newer with npm (https://nodejs.org/en/download)"
need_cmd node "$NODE_HOWTO" "TypeScript: builds and tests the TypeScript package and its driver"
need_cmd npm "$NODE_HOWTO" "TypeScript: installs the pinned TypeScript tools (npm ci)"
need_manual "node 20 or newer" '[ "$(node -p '"'"'process.versions.node.split(".")[0]'"'"')" -ge 20 ]' \
  "$NODE_HOWTO" "TypeScript: the package and its tests need Node 20 or newer"
need_apt chromium chromium "tests/test_typescript_inspector.py drives the inspector page in headless Chromium"
show_version node --version
show_version npm --version
show_version chromium --version
setup_main "$@"
