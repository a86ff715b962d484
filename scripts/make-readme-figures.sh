#!/usr/bin/env bash
# Remakes the figures the README shows (docs/figures/): the single-column composite (85 mm,
# 7 pt text, 300 DPI) of the paper's scenario 2 and of Imazu case 16, as PNG, from a build of
# vochart. Commit the images with the change that altered them.
#   scripts/make-readme-figures.sh [BUILD_DIR]   (default: build/dev)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/dev}"
cmake --build "$build" --target vochart
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$root/docs/figures"
for scenario in tian2015-scenario2 imazu/imazu-16; do
  "$build/vochart" render "$root/scenarios/$scenario.yaml" --size single --format png \
    --png-compression max -o "$work" >/dev/null
  name="$(basename "$scenario")"
  cp "$work/$name/composite.png" "$root/docs/figures/$name-single.png"
  echo "docs/figures/$name-single.png"
done
