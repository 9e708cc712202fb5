#!/usr/bin/env bash
# Installs, from Debian's packages, whatever twbmr needs and the machine lacks.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnlopt-cxx-dev libpagmo-dev libceres-dev libyaml-cpp-dev
  libgtest-dev libcli11-dev libfmt-dev libfccp-dev
  python3 python3-yaml
  pybind11-dev python3-dev python3-numpy python3-scipy python3-matplotlib python3-pytest
  libopenmpi-dev openmpi-bin
  gnuplot-nox
  libfftw3-dev
  libhwy-dev
)
# Extra packages some scripts need (e.g. clang for scripts/fuzz.sh).
for p in ${EXTRA_PACKAGES:-}; do packages+=("$p"); done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
