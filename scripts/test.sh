#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors and runs every test (unit, slow and the GUI smoke test).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" --timeout 900
