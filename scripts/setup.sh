#!/usr/bin/env bash
# Installs riskpath's build and test dependencies from Debian's archive, only those missing.
# Idempotent; needs root (or sudo) when something is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libgeographiclib-dev   # geodesy: WGS84 local tangent plane, DMS parsing
  libyaml-cpp-dev        # scenario files
  nlohmann-json3-dev     # result JSON, JSON scenarios, GeoJSON
  libcli11-dev           # command-line parsing
  libfmt-dev             # formatting (g++ 12 has no <format>)
  libgtest-dev           # unit tests
  libbenchmark-dev       # micro-benchmarks
  libpagmo-dev           # baseline optimisers
  libnlopt-cxx-dev       # local refinement
  libtbb-dev             # the thread pool: the planner's local searches side by side
  libboost-dev           # Boost.Math's Brent minimiser (header-only): the steering-rate extremum
  python3-matplotlib python3-numpy  # figures, run by /usr/bin/python3
  pybind11-dev python3-dev python3-pytest  # the Python module (python/) and its tests
  clang libclang-rt-14-dev          # libFuzzer targets (scripts/reliability, docs/reliability.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
