#!/usr/bin/env bash
# Shared prefixes against unshared runs, in one invocation of this script:
# `dcmstress run` of a campaign (default: campaigns/default.toml) and
# `dcmstress max-push` of a search (default: campaigns/fig5.toml), each at
# -j 1 and -j 2, with and without --no-shared-prefix one right after the
# other. Prints the wall and CPU time of each run, the speed-up with sharing
# (a wall-time ratio of two runs made back to back), and checks that both
# runs wrote the same result files. Needs a built ./build/apps/dcmstress/dcmstress.
#   bench/shared-prefix.sh [CAMPAIGN] [MAX_PUSH_CAMPAIGN]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/apps/dcmstress/dcmstress
campaign=${1:-campaigns/default.toml}
search=${2:-campaigns/fig5.toml}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# time_run NAME COMMAND...: runs it, prints and keeps its wall time in $tmp/NAME.wall.
time_run() {
  local name=$1
  shift
  /usr/bin/time -f "%e %U %S" -o "$tmp/$name.time" "$@" >/dev/null
  read -r wall user sys < "$tmp/$name.time"
  echo "$wall" > "$tmp/$name.wall"
  printf "  %-28s %8.1f s wall, %8.1f s CPU\n" "$name" "$wall" "$(echo "$user + $sys" | bc -l)"
}

# same NAME_A NAME_B FILES...: the two output folders hold the same files.
same() {
  local a=$1 b=$2
  shift 2
  for f in "$@"; do cmp -s "$tmp/$a/$f" "$tmp/$b/$f" || { echo "  DIFFERENT: $f" >&2; exit 1; }; done
  echo "  same files: $*"
}

speedup() { printf "  speed-up with sharing: %.2fx\n" "$(echo "$(cat "$tmp/$1.wall") / $(cat "$tmp/$2.wall")" | bc -l)"; }

echo "dcmstress run $campaign"
for jobs in 1 2; do
  time_run "run-j$jobs-unshared" "$exe" run "$campaign" --out "$tmp/run-j$jobs-unshared" -j "$jobs" -q --no-shared-prefix
  time_run "run-j$jobs-shared" "$exe" run "$campaign" --out "$tmp/run-j$jobs-shared" -j "$jobs" -q
  same "run-j$jobs-unshared" "run-j$jobs-shared" episodes.csv recovery.csv summary.json report.md indicators.csv
  speedup "run-j$jobs-unshared" "run-j$jobs-shared"
done
echo "dcmstress max-push $search"
for jobs in 1 2; do
  time_run "max-push-j$jobs-unshared" "$exe" max-push "$search" --out "$tmp/max-push-j$jobs-unshared" -j "$jobs" -q \
    --no-shared-prefix
  time_run "max-push-j$jobs-shared" "$exe" max-push "$search" --out "$tmp/max-push-j$jobs-shared" -j "$jobs" -q
  same "max-push-j$jobs-unshared" "max-push-j$jobs-shared" max_push.csv max_push_summary.csv report.md
  speedup "max-push-j$jobs-unshared" "max-push-j$jobs-shared"
done
