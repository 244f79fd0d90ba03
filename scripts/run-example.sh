#!/usr/bin/env bash
# Quick start 1: install dependencies, build the release CLI, run the main example (P0 needle bearing).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
./build/bin/rbsim run examples/p0_needle_bearing.toml
