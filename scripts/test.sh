#!/usr/bin/env bash
# Sets up, builds and runs every test: `scripts/test.sh [preset]`, preset dev (default) or
# asan-ubsan. Installs the Debian packages first (scripts/setup.sh; quick when present).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-dev}"
bash scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" -j "$(nproc)"
