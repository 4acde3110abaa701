#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the default job.
# Until the campaign engine exists, the default job prints the planned DCM/VRP
# reference of the shipped footstep example (paper timing: T_SS 0.6 s, T_DS 0.2 s).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2   # build log on stderr, so stdout is the CSV alone
./build/apps/dcmstress/dcmstress plan --footsteps campaigns/footsteps-example.csv \
  --t-ss 0.6 --t-ds 0.2 --dz 0.85 --dt 0.01
