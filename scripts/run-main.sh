#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/dcmstress/dcmstress --version
