#!/usr/bin/env bash
# Every tracked C++ file must be clang-format clean (.clang-format at the
# root; clang-format 14, Debian bookworm's). Prints the offending files and
# exits 1; `clang-format -i FILE` fixes one.
set -euo pipefail
cd "$(dirname "$0")/.."
formatter="$(command -v clang-format-14 || command -v clang-format || true)"
[ -n "$formatter" ] || { echo "check_format: clang-format not found (Debian package clang-format)" >&2; exit 1; }
bad=()
while IFS= read -r file; do
  "$formatter" --dry-run -Werror "$file" >/dev/null 2>&1 || bad+=("$file")
done < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${#bad[@]}" -ne 0 ]; then
  echo "check_format: ${#bad[@]} file(s) differ from .clang-format; fix with: $formatter -i FILE" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: $(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc' | wc -l) C++ files clang-format clean"
