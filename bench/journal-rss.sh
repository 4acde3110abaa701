#!/usr/bin/env bash
# Peak memory of `dcmstress run --resume` on complete synthetic journals of
# growing size (bench/synthetic_journal.cpp, campaign bench/journal-rss.toml):
# the run simulates nothing and writes every result from the journal, so the
# peak resident set is what the journal and the results hold. Prints one line
# per size: episodes, journal bytes, peak RSS (KiB, GNU time), wall seconds,
# and whether the results of the previous run of the same size (in WORK) are
# byte-identical (manifest.json aside).
#
#   bash bench/journal-rss.sh [WORK [N...]]    (default: /tmp/journal-rss, 200 2000 20000 200000)
#
# Run from the repository root after building (build/); not a test.
set -euo pipefail
work=${1:-/tmp/journal-rss}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(200 2000 20000 200000)
bin=build/apps/dcmstress/dcmstress
synthetic=build/bench/synthetic_journal
mkdir -p "$work"
echo "episodes journal_bytes peak_rss_kib wall_s same_as_previous"
for n in "${sizes[@]}"; do
  [ $((n % 8)) -eq 0 ] || { echo "N must be a multiple of 8: $n" >&2; exit 2; }
  sed "s/SAMPLES/$((n / 8))/" bench/journal-rss.toml > "$work/campaign-$n.toml"
  out="$work/run-$n"
  rm -rf "$out"
  "$synthetic" "$work/campaign-$n.toml" "$out"
  /usr/bin/time -v -o "$work/time-$n.txt" nice -n 10 "$bin" run "$work/campaign-$n.toml" --out "$out" --resume -q \
    > /dev/null
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time-$n.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time-$n.txt")
  same=none
  if [ -d "$work/previous-$n" ]; then
    same=yes
    for f in "$out"/*; do
      name=$(basename "$f")
      [ "$name" = manifest.json ] && continue
      cmp -s "$f" "$work/previous-$n/$name" || { same="no ($name)"; break; }
    done
  fi
  echo "$n $(stat -c %s "$out/journal.csv") $rss $wall $same"
  rm -rf "$work/previous-$n"
  mv "$out" "$work/previous-$n"
done
