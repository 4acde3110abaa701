#!/usr/bin/env bash
# Episodes per second of campaigns/scaling.toml with -j 1 and with -j 2, in
# one run of this script, and their ratio; checks that both runs wrote the
# same episodes.csv and recovery.csv. Needs a built ./build/apps/dcmstress/dcmstress.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/apps/dcmstress/dcmstress
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A rate
for j in 1 2; do
  start=$(date +%s.%N)
  "$exe" run campaigns/scaling.toml --out "$tmp/j$j" -j "$j" -q >/dev/null
  end=$(date +%s.%N)
  episodes=$(($(wc -l < "$tmp/j$j/episodes.csv") - 1))
  rate[$j]=$(echo "$episodes / ($end - $start)" | bc -l)
  printf -- "-j %s: %d episodes in %.1f s wall, %.2f episodes/s\n" "$j" "$episodes" "$(echo "$end - $start" | bc -l)" "${rate[$j]}"
done
printf "scaling -j 2 / -j 1: %.2fx\n" "$(echo "${rate[2]} / ${rate[1]}" | bc -l)"
cmp "$tmp/j1/episodes.csv" "$tmp/j2/episodes.csv" && cmp "$tmp/j1/recovery.csv" "$tmp/j2/recovery.csv" \
  && echo "episodes.csv and recovery.csv identical"
