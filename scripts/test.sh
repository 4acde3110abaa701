#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs every ctest test.
# Pass ctest options to narrow it, e.g. `scripts/test.sh -L unit` for the fast ones.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
