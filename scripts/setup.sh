#!/usr/bin/env bash
# Installs every Debian package infoground needs. Idempotent: a second run
# installs nothing and exits quickly.
# Usage: scripts/setup.sh [--bench]   (--bench: also what `make bench` needs)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libtorch-dev            # every network (LibTorch 1.13)
  libopenblas0-pthread    # without it LibTorch falls back to reference BLAS (~8x slower)
  libmujoco-dev           # physics (MuJoCo 2.2.2)
  libqhull-dev            # MuJoCo's CMake config names /usr/include/libqhull_r
  libosmesa6-dev          # offscreen rendering
  libhdf5-dev             # demonstration and score files
  nlohmann-json3-dev      # JSON files
  libcli11-dev            # command line
  libcpp-httplib-dev      # LLM client (and the test server)
  libgtest-dev            # unit tests
  libbenchmark-dev        # benchmarks
  libpng-dev              # PNG pictures (docs, CLIP inputs)
  zlib1g-dev              # gzip'd BPE vocabulary
  libpcre2-dev            # CLIP tokenizer's Unicode classes (\p{L}, \p{N})
  libssl-dev              # SHA-256 fingerprints tying files together (demo .h5/.json pair, scores to their concepts)
  clang libclang-rt-14-dev  # `make fuzz` (libFuzzer) and `make test-asan`
  python3-h5py            # tests cross-check our HDF5 files with an independent reader (/usr/bin/python3)
  nodejs                  # report: npm installs the charting library it inlines (package-lock.json)
  chromium                # report: the browser test renders the page headless and checks its charts
)
# `make bench` only: bench_policy times the reference CoTPC (COTPC_SRC) on
# Debian's PyTorch under /usr/bin/python3; not needed to build or test.
[ "${1:-}" = --bench ] && PACKAGES+=(python3-torch)
# npm is its own Debian package, but a nodejs from elsewhere may carry (and
# conflict with) it: ask for it only when no npm is on PATH.
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "setup: done"
fi

# The report's charting library (Vega, Vega-Lite, vega-embed) at the versions
# and checksums package-lock.json pins, into node_modules/ (git-ignored);
# `npm ci` again only when the lock file changed since the last install.
cd "$(dirname "$0")/.."
if ! cmp -s package-lock.json node_modules/.package-lock.json.installed; then
  echo "setup: npm ci (report charting library)"
  npm ci --no-audit --no-fund --ignore-scripts --loglevel=error
  cp package-lock.json node_modules/.package-lock.json.installed
fi
