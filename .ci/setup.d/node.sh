#!/usr/bin/env bash
# TypeScript (make typescript-driver typescript-test): Node 20 or newer with npm, which come
# with the machine. The npm tools themselves (typescript, eslint, typescript-eslint,
# @types/node) are pinned by conformance/drivers/typescript/package-lock.json and installed
# into build/typescript/ by `npm ci` when make first needs them. Idempotent.
set -euo pipefail
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "node.sh: node and npm must be installed (they come with the machine)" >&2
  exit 1
fi
major="$(node -p 'process.versions.node.split(".")[0]')"
if [ "$major" -lt 20 ]; then
  echo "node.sh: Node $major found, the TypeScript package and its tests need Node 20 or newer" >&2
  exit 1
fi
echo "node $(node --version), npm $(npm --version)"

# The inspector page's browser tests (tests/test_typescript_inspector.py) drive Debian's
# headless Chromium with playwright-core (pinned in the same lock file); Playwright never
# downloads a browser here.
if [ ! -x /usr/bin/chromium ]; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y chromium
fi
/usr/bin/chromium --version
