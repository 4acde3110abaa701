#!/usr/bin/env bash
# Peak memory of `dcmstress run --resume` on complete synthetic journals of
# growing size (bench/synthetic_journal.cpp, campaign bench/journal-rss.toml):
# the run simulates nothing and writes every result from the journal, so the
# peak resident set is what the journal and the results hold. With --real,
# the same campaigns are run for real instead (Bullet, -j 2; about 0.4 s of
# CPU an episode), with --lip on the reduced model (--engine lip, -j 2, about
# a millisecond an episode: the whole run path at sizes Bullet cannot afford
# here). Prints one line per size: episodes, journal bytes, peak
# RSS (KiB, GNU time), wall time, and whether the results of the previous
# run of the same size and kind (in WORK) are byte-identical (manifest.json
# and journal.csv, in completion order, aside).
#
#   bash bench/journal-rss.sh [WORK [--real | --lip] [N...]]    (default: /tmp/journal-rss, 200 2000 20000 200000)
#
# Run from the repository root after building (build/); not a test.
set -euo pipefail
work=${1:-/tmp/journal-rss}
shift || true
kind=synthetic
case "${1:-}" in
  --real) kind=real; shift ;;
  --lip) kind=lip; shift ;;
esac
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(200 2000 20000 200000)
bin=build/apps/dcmstress/dcmstress
synthetic=build/bench/synthetic_journal
mkdir -p "$work"
echo "episodes journal_bytes peak_rss_kib wall_s same_as_previous"
for n in "${sizes[@]}"; do
  [ $((n % 8)) -eq 0 ] || { echo "N must be a multiple of 8: $n" >&2; exit 2; }
  sed "s/SAMPLES/$((n / 8))/" bench/journal-rss.toml > "$work/campaign-$n.toml"
  out="$work/run-$kind-$n"
  rm -rf "$out"
  if [ $kind = real ]; then
    run=(run "$work/campaign-$n.toml" --out "$out" -j 2 -q)
  elif [ $kind = lip ]; then
    run=(run "$work/campaign-$n.toml" --out "$out" -j 2 -q --engine lip)
  else
    "$synthetic" "$work/campaign-$n.toml" "$out"
    run=(run "$work/campaign-$n.toml" --out "$out" --resume -q)
  fi
  /usr/bin/time -v -o "$work/time-$kind-$n.txt" nice -n 10 "$bin" "${run[@]}" > /dev/null
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time-$kind-$n.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time-$kind-$n.txt")
  same=none
  previous="$work/previous-$kind-$n"
  if [ -d "$previous" ]; then
    same=yes
    for f in "$out"/*; do
      name=$(basename "$f")
      case $name in manifest.json | journal.csv) continue ;; esac  # journal.csv: completion order
      cmp -s "$f" "$previous/$name" || { same="no ($name)"; break; }
    done
  fi
  echo "$n $(stat -c %s "$out/journal.csv") $rss $wall $same"
  rm -rf "$previous"
  mv "$out" "$previous"
done
