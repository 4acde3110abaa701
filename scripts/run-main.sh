#!/usr/bin/env bash
# The README's main job: builds, then runs campaigns/default.toml (ankle
# against ankle+stepping over 8 push directions and 7 impulses, 672 episodes,
# about 2.5 minutes on 2 cores) into a new folder out/default-<UTC time>,
# and prints the recovery table. The build log goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
out="out/default-$(date -u +%Y%m%dT%H%M%SZ)"
./build/apps/dcmstress/dcmstress run campaigns/default.toml --out "$out"
