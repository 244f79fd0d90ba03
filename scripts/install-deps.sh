#!/usr/bin/env bash
# Installs every Debian 12 package rbsim needs to build, test and benchmark (idempotent).
# Later modules (dynamics, thermal, fem) need SUNDIALS, deal.II and Gmsh; they are installed here too so that one
# script keeps every machine (developer, CI) identical.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libsundials-dev libsuitesparse-dev libdeal.ii-dev libgmsh-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-scipy python3-matplotlib calculix-ccx
  python3-dev pybind11-dev python3-pandas python3-pytest python3-distributed python3-dask python3-tqdm chromium
  python3-lmfit python3-emcee
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
