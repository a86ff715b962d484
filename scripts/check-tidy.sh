#!/usr/bin/env bash
# Runs clang-tidy (the root .clang-tidy; every finding is an error) over the sources of src and
# bench, and through them every header of include/ and src/, from a build's
# compile_commands.json: `scripts/check-tidy.sh [BUILD_DIR]` (default build/dev, configured by
# `cmake --preset dev`). Generated sources are skipped, and so are the tests: a third of the run
# time (Catch2), for findings the compiler's -Werror and the sanitizer run cover.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/dev}"
[ -f "$build/compile_commands.json" ] || { echo "check-tidy: no $build/compile_commands.json (cmake --preset dev)" >&2; exit 2; }
# A file that passed before, unchanged with everything it includes, is not run again
# (scripts/tidy_cached.py); the verdicts are kept in the machine's cache folder.
cache="${VOCHART_TIDY_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/vochart-tidy}"
# The system interpreter, so that a python3 of one's own on PATH does not shadow it.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
log="$build/clang-tidy.log"
status=0
"$python" "$root/scripts/tidy_cached.py" "$build" "$root" "$cache" "$(nproc)" "^$root/(src|bench)/" \
  >"$log" 2>&1 || status=$?
# The findings, without clang-tidy's counts of the warnings it suppressed in system headers.
grep -v -E '^[0-9]+ warnings? generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter=|^clang-tidy-[0-9]+ ' \
  "$log" || true
if [ "$status" -ne 0 ]; then
  echo "check-tidy: findings above (full log: $log)" >&2
  exit 1
fi
echo "check-tidy: no findings"
