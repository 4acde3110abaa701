#!/usr/bin/env bash
# Episodes per second of campaigns/scaling.toml with -j 1, with -j 2 and, if
# the build has the MPI executor and mpirun exists, with `mpirun -n 2 ... -j 1`,
# in one run of this script, and the ratios to -j 1; checks that every run
# wrote the same episodes.csv and recovery.csv. Needs a built
# ./build/apps/dcmstress/dcmstress.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/apps/dcmstress/dcmstress
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
names=(j1 j2)
declare -A launch=([j1]="$exe run campaigns/scaling.toml -j 1" [j2]="$exe run campaigns/scaling.toml -j 2")
declare -A label=([j1]="-j 1" [j2]="-j 2")
if command -v mpirun >/dev/null && ldd "$exe" | grep -q libmpi; then
  names+=(mpi2)
  launch[mpi2]="mpirun --allow-run-as-root -n 2 $exe run campaigns/scaling.toml -j 1"
  label[mpi2]="mpirun -n 2 -j 1"
fi
declare -A rate
for name in "${names[@]}"; do
  start=$(date +%s.%N)
  ${launch[$name]} --out "$tmp/$name" -q >/dev/null
  end=$(date +%s.%N)
  episodes=$(($(wc -l < "$tmp/$name/episodes.csv") - 1))
  rate[$name]=$(echo "$episodes / ($end - $start)" | bc -l)
  printf -- "%s: %d episodes in %.1f s wall, %.2f episodes/s\n" "${label[$name]}" "$episodes" \
    "$(echo "$end - $start" | bc -l)" "${rate[$name]}"
done
for name in "${names[@]:1}"; do
  printf "scaling %s / -j 1: %.2fx\n" "${label[$name]}" "$(echo "${rate[$name]} / ${rate[j1]}" | bc -l)"
  cmp "$tmp/j1/episodes.csv" "$tmp/$name/episodes.csv" && cmp "$tmp/j1/recovery.csv" "$tmp/$name/recovery.csv"
done
echo "episodes.csv and recovery.csv identical"
