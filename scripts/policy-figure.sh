#!/usr/bin/env bash
# The README's figure "two policies side by side": Imazu case 12 (two ships crossing from
# starboard) run once with each policy and drawn at the same instant by `vochart render`, into
# docs/figures/imazu-12-<policy>.png. Deterministic: the same binary writes the same files.
#
#   scripts/policy-figure.sh [VOCHART]     (default: build/dev/vochart)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vochart=${1:-$root/build/dev/vochart}
case_name=imazu-12
t_s=1300   # both targets close: the paper's port turn, the colreg starboard turn astern of them
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root/docs/figures"
for policy in nearest-current colreg; do
  "$vochart" render "$root/scenarios/imazu/$case_name.yaml" --set "avoidance.policy=$policy" \
    --frames "$t_s" --format png --dpi 64 -o "$tmp/$policy" >/dev/null
  cp "$tmp/$policy/$case_name/frame-a.png" "$root/docs/figures/$case_name-$policy.png"
done
echo "wrote docs/figures/$case_name-nearest-current.png and docs/figures/$case_name-colreg.png"
