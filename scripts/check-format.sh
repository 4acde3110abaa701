#!/usr/bin/env bash
# Exits 0 if every tracked *.cpp/*.hpp under lib apps tests bench is formatted
# per .clang-format; otherwise lists the files that are not and exits 1
# (scripts/format.sh fixes them). Uses clang-format from PATH (Debian 12: the
# clang-format package, version 14); without it, says so and exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "check-format: clang-format not found on PATH (Debian: apt-get install clang-format, or scripts/install-deps.sh)" >&2
  exit 1
fi
[ -f .clang-format ] || { echo "check-format: no .clang-format at the repository root" >&2; exit 1; }
files=()
while IFS= read -r -d '' f; do files+=("$f"); done < <(git ls-files -z -- \
  'lib/*.cpp' 'lib/*.hpp' 'apps/*.cpp' 'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'bench/*.cpp' 'bench/*.hpp' 'fuzz/*.cpp' 'fuzz/*.hpp')
[ ${#files[@]} -ne 0 ] || exit 0
# --dry-run -Werror: one "FILE:LINE:COL: error: ..." per offending line, nothing changed.
status=0
report=$(clang-format --dry-run -Werror --style=file "${files[@]}" 2>&1 >/dev/null) || status=$?
[ "$status" -eq 0 ] && exit 0
offending=$(printf '%s\n' "$report" | sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: .*\[-Wclang-format-violations\]$/\1/p' | sort -u)
if [ -z "$offending" ]; then
  printf '%s\n' "$report" >&2
  echo "check-format: clang-format failed (exit status $status)" >&2
  exit 1
fi
printf '%s\n' "$offending"
echo "check-format: $(printf '%s\n' "$offending" | wc -l) file(s) not formatted per .clang-format; scripts/format.sh fixes them" >&2
exit 1
