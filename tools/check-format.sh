#!/usr/bin/env bash
# Fails when a C++ file of src/, tests/ or tools/ is not as clang-format (.clang-format)
# lays it out; prints the files and the first lines to change. Fix with:
#   find src tests tools -name '*.cpp' -o -name '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(find src tests tools \( -name '*.cpp' -o -name '*.h' \) -type f | sort)
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if ! clang-format --dry-run --Werror "${files[@]}" 2>"$report"; then
  grep -o '^[^:]*\.\(cpp\|h\):[0-9]*' "$report" | sort -u | head -20 >&2
  echo "check-format: the files above are not clang-format clean; run" \
    "find src tests tools -name '*.cpp' -o -name '*.h' | xargs clang-format -i" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files clean"
