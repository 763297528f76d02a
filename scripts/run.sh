#!/usr/bin/env bash
# Installs what is missing, builds (release) and runs the main job on the built-in default body.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target stylevo-cli stylevo  # the programs only, not tests or benchmarks
if [ -x build/release/app/stylevo ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec build/release/app/stylevo "$@"
fi
exec build/release/app/stylevo-cli body info --default "$@"
