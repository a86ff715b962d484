#!/usr/bin/env bash
# Sets up, builds (release) and runs the main job: `vochart` with no arguments writes the
# paper's scenarios into output/. Extra arguments go to vochart, e.g. `scripts/run.sh --help`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target vochart
./build/release/vochart "$@"
