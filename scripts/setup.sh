#!/usr/bin/env bash
# Installs what the build needs from Debian 12's packages. Idempotent, non-interactive, and quick
# when everything is present (it asks dpkg first and runs apt only for what is missing).
set -euo pipefail

packages=(
  cmake ninja-build g++ git          # toolchain
  libeigen3-dev                      # dense cost matrices (C_AS, C_SD, LAP)
  libnanoflann-dev                   # KD-trees per SKU (M2M-wSKU)
  libyaml-cpp-dev                    # experiment configs
  nlohmann-json3-dev                 # results files
  libcli11-dev                       # the m2m command line
  catch2                             # tests (v2)
  libbenchmark-dev                   # micro-benchmarks
  python3                            # test helpers
)
if [[ "${1:-}" == "--plots" ]]; then
  packages+=(python3-matplotlib python3-scipy)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
