#!/usr/bin/env bash
# Sets up, builds and runs the test suite (Catch2 tests discovered one by one by ctest), then the
# small deterministic CI sweep and its regression check against the committed baseline.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
if [[ "${1:-}" == "--sanitize" ]]; then
  export M2M_BUILD_DIR="$root/build-sanitize"
  "$root/scripts/build.sh" -DM2M_SANITIZE=ON -DM2M_BUILD_BENCH=OFF
else
  export M2M_BUILD_DIR="$root/build"
  "$root/scripts/build.sh"
fi
cd "$M2M_BUILD_DIR"
ctest --output-on-failure -j "$(nproc)"
if [[ -f "$root/configs/ci.yaml" && -f "$root/results/ci/baseline.json" ]]; then
  "$M2M_BUILD_DIR/bin/m2m" run "$root/configs/ci.yaml" -o "$M2M_BUILD_DIR/ci.json" --quiet
  "$M2M_BUILD_DIR/bin/m2m" check "$M2M_BUILD_DIR/ci.json" --baseline "$root/results/ci/baseline.json"
fi
