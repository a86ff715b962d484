#!/usr/bin/env bash
# Installs the Debian packages vochart needs to build, test and run. Idempotent: when every package
# is already installed it only checks (well under a second) and touches nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev          # vectors and small matrices in the simulation core
  libyaml-cpp-dev        # scenario files
  libfmt-dev             # deterministic number formatting (CSV, messages)
  libcli11-dev           # command line
  nlohmann-json3-dev     # events.json / summary.json
  libcairo2-dev          # PNG/SVG/PDF charts
  libfontconfig-dev      # the charts' font faces, one pair per drawing thread
  libisal-dev            # ISA-L igzip: the default (fast) PNG deflate and the chunk CRCs
  libdeflate-dev         # the smallest PNGs (--png-compression max, the HTML player's frames)
  nettle-dev             # SHA-256 of the report pages' inline scripts (their CSP hashes)
  zlib1g-dev             # tests only: an independent decoder of the PNGs we write
  libosmesa6-dev         # offscreen OpenGL space-time view
  libkainjow-mustache-dev # HTML report templates
  fonts-dejavu-core      # the one font every chart uses
  catch2                 # unit tests
  libbenchmark-dev       # benchmarks
  clang libclang-rt-14-dev # scripts/fuzz.sh: libFuzzer with ASan + UBSan over the scenario loader
  libxml2-utils          # xmllint: tests check that junit.xml parses
  chromium               # the browser test opens a report headless
  ffmpeg                 # vochart animate --format mp4 pipes frames to it; tests check with ffprobe
  clang-format           # CI: scripts/check-format.sh
  clang-tidy             # CI: scripts/check-tidy.sh (run-clang-tidy)
  ccache                 # CI: the no-osmesa and dev builds share compiled objects
  parallel               # scripts/cluster/sweep-parallel.sh: sweep shards under GNU parallel (tested)
  slurm-wlm munge        # scripts/cluster/*.slurm: the test starts a single-node Slurm cluster
)

# One dpkg-query for all: packages it does not list, or lists as not installed, are missing.
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null |
            awk '$NF == "installed" {print $1}' || true)
missing=()
for p in "${packages[@]}"; do
  grep -qx "$p" <<<"$installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
