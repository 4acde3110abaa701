#!/usr/bin/env bash
# Formats every tracked *.cpp/*.hpp under lib apps tests bench in place, per
# .clang-format (clang-format from PATH; Debian 12: the clang-format package,
# version 14). Files git does not track (build folders) are left alone.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "format: clang-format not found on PATH (Debian: apt-get install clang-format, or scripts/install-deps.sh)" >&2
  exit 1
fi
git ls-files -z -- 'lib/*.cpp' 'lib/*.hpp' 'apps/*.cpp' 'apps/*.hpp' 'tests/*.cpp' 'tests/*.hpp' \
  'bench/*.cpp' 'bench/*.hpp' 'fuzz/*.cpp' 'fuzz/*.hpp' | xargs -0 --no-run-if-empty clang-format -i --style=file
