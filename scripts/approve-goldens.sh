#!/usr/bin/env bash
# Re-approves the golden SVGs and the golden PNG in tests/golden/ after an intended change to the
# charts: rewrites them from the current build, then shows what changed. Look at the new files
# (open each changed figure at full size) before committing them.
#   scripts/approve-goldens.sh [BUILD_DIR]   (default: build/dev)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/dev}"
cmake --build "$build" --target tests_render
VOCHART_APPROVE=1 "$build/tests/tests_render" "[golden]"
git -C "$root" status --short tests/golden/
