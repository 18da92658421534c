#!/usr/bin/env bash
# Installs what the REPORT.html browser check needs: Debian's Chromium (/usr/bin/chromium) and
# playwright-core from the npm registry (into scripts/browser/node_modules, ignored by git; the
# version is pinned in scripts/browser/package.json). Exits 0 when both are there, otherwise
# prints why not and exits 3, so that .ci/run can skip the check with that reason.
set -uo pipefail
cd "$(dirname "$0")/browser"

skip() { echo "browser check skipped: $*" >&2; exit 3; }

if ! command -v chromium > /dev/null; then
  command -v apt-get > /dev/null || skip "no chromium and no apt-get to install it"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo -n)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq > /dev/null 2>&1 || skip "apt-get update failed (no Debian registry?)"
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends chromium > /dev/null 2>&1 \
    || skip "apt-get install chromium failed"
fi
command -v node > /dev/null || skip "no node to drive chromium"
if [ ! -d node_modules/playwright-core ]; then
  npm install --silent --no-audit --no-fund > /dev/null 2>&1 || skip "npm install playwright-core failed"
fi
echo "browser check: $(chromium --version 2>/dev/null), playwright-core $(node -p 'require("playwright-core/package.json").version')"
