#!/usr/bin/env bash
# Runs every test (set-up and build first, so a fresh clone needs only this).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"${SS2D_JOBS:-$(nproc)}" --timeout 300 "$@"
