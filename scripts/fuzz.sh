#!/usr/bin/env bash
# Builds the libFuzzer targets (clang + AddressSanitizer + UBSan) and runs each for a bounded
# time on its committed seed corpus; a crash, hang, sanitizer report or over-large allocation
# fails the script and leaves the reproducer in build-fuzz/artifacts/.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
"$root/scripts/setup.sh"
need=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [[ ${#need[@]} -gt 0 ]]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
build="$root/build-fuzz"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DM2M_FUZZ=ON -DM2M_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_map_parser fuzz_config
mkdir -p "$build/artifacts"
for target in map_parser:corpus_map config:corpus_config; do
  name="${target%%:*}"; corpus="${target##*:}"
  work="$build/corpus_$name"; mkdir -p "$work"
  echo "fuzz_$name: ${seconds}s" >&2
  "$build/bin/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -max_len=65536 -artifact_prefix="$build/artifacts/$name-" \
    "$work" "$root/tests/fuzz/$corpus" 2>"$build/fuzz_$name.log" \
    || { tail -40 "$build/fuzz_$name.log"; exit 1; }
  tail -1 "$build/fuzz_$name.log"
done
