#!/usr/bin/env bash
# Configures and builds the Release tree in build/ (all executables land in build/bin/).
# Extra arguments go to CMake, e.g. scripts/build.sh -DM2M_SANITIZE=ON.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${M2M_BUILD_DIR:-$root/build}"
werror=OFF
if [[ "${CI:-}" == "true" ]]; then werror=ON; fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DM2M_WERROR="$werror" "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
