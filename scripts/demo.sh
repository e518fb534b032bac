#!/usr/bin/env bash
# Sets up, builds, and runs the demo: the paper's restricted warehouse, then a short lifelong run
# of 40 robots comparing allocators (configs/demo.yaml), and its table.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
m2m="$root/build/bin/m2m"
"$m2m" map restricted
"$m2m" validate "$root/configs/demo.yaml"
"$m2m" run "$root/configs/demo.yaml" -o "$root/build/demo.json"
"$m2m" tables "$root/build/demo.json"
