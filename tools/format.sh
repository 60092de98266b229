#!/usr/bin/env bash
# Formats every C++ file of the project with .clang-format (Google style, 100 columns).
#   tools/format.sh           rewrite the files in place
#   tools/format.sh --check   change nothing; list the files that differ and exit 1 if any do
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
command -v clang-format >/dev/null || { echo "format: clang-format is not installed" >&2; exit 2; }
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc' | grep -v '/node_modules/')
if [[ "${1:-}" == "--check" ]]; then
  differ=()
  for file in "${files[@]}"; do
    clang-format "$file" | cmp -s - "$file" || differ+=("$file")
  done
  if (( ${#differ[@]} )); then
    printf 'format: not formatted: %s\n' "${differ[@]}" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files formatted" >&2
  exit 0
fi
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 16 clang-format -i
echo "format: ${#files[@]} files" >&2
