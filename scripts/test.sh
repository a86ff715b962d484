#!/usr/bin/env bash
# Sets up, builds and runs every test: `scripts/test.sh [preset [ctest regex]]`, preset dev
# (default), no-osmesa or asan-ubsan; the regex, if given, runs only the tests whose names match
# it (e.g. '^(render3d|cli):'). Installs the Debian packages first (scripts/setup.sh; quick
# when present).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-dev}"
only="${2:-}"
bash scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The tests' scratch folders go under a TMPDIR of this run's own, so that runs from other clones
# on the same machine never share (and delete) each other's folders.
TMPDIR="$(mktemp -d "${TMPDIR:-/tmp}/vochart-test.XXXXXX")"
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
ctest --preset "$preset" -j "$(nproc)" ${only:+-R "$only"}
