#!/bin/bash
# Usage: tests/harness/lint.sh [SRCDIR]
# Checks that every *.c *.h *.cpp *.hpp under SRCDIR/{src,include,tests} is formatted
# according to SRCDIR/.clang-format (clang-format --dry-run --Werror), and that no line is
# longer than its ColumnLimit: clang-format breaks code there, but not comments (ReflowComments
# is off, to keep the /*TEST ... TEST*/ blocks intact, which are exempt) or "clang-format off" tables.
# SRCDIR defaults to the repository containing this script.  $CLANG_FORMAT selects
# the binary.  Exit codes: 0 clean, 1 offending files (listed), 2 usage error,
# 77 clang-format not installed (CTest: SKIP_RETURN_CODE 77).
# To fix the files: clang-format -i FILE...
set -u
srcdir=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
if [ ! -f "$srcdir/.clang-format" ]; then
  echo "lint.sh: $srcdir/.clang-format not found" >&2
  exit 2
fi
cf=${CLANG_FORMAT:-}
if [ -z "$cf" ]; then
  for c in clang-format clang-format-14; do
    if command -v "$c" > /dev/null 2>&1; then cf=$c; break; fi
  done
fi
if [ -z "$cf" ] || ! command -v "$cf" > /dev/null 2>&1; then
  echo "lint.sh: clang-format not found (install clang-format or set CLANG_FORMAT); skipping"
  exit 77
fi

bad=()
checked=0
dirs=()
for d in src include tests; do [ -d "$srcdir/$d" ] && dirs+=("$srcdir/$d"); done
if [ ${#dirs[@]} -gt 0 ]; then
  while IFS= read -r -d '' f; do
    checked=$((checked + 1))
    if ! "$cf" --style="file:$srcdir/.clang-format" --dry-run --Werror "$f" > /dev/null 2>&1; then
      bad+=("${f#"$srcdir"/}")
    fi
  done < <(find "${dirs[@]}" -type f \( -name '*.c' -o -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
fi

limit=$(awk '$1 == "ColumnLimit:" { print $2 }' "$srcdir/.clang-format")
long=()
if [ -n "$limit" ] && [ ${#dirs[@]} -gt 0 ]; then
  while IFS= read -r line; do long+=("$line"); done < <(find "${dirs[@]}" -type f \( -name '*.c' -o -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z |
    xargs -0 awk -v lim="$limit" '/\/\*TEST/ { t = 1 } !t && length > lim { print FILENAME ":" FNR ": " length " columns" } /TEST\*\// { t = 0 }')
fi
if [ ${#long[@]} -gt 0 ]; then
  echo "lint.sh: ${#long[@]} lines longer than the ColumnLimit of $limit:"
  printf '  %s\n' "${long[@]#"$srcdir"/}"
  exit 1
fi

if [ ${#bad[@]} -gt 0 ]; then
  echo "lint.sh: ${#bad[@]} of $checked files are not clang-formatted ($("$cf" --version | head -n1)):"
  printf '  %s\n' "${bad[@]}"
  echo "fix with: (cd $srcdir && $cf -i ${bad[*]})"
  exit 1
fi
echo "lint.sh: $checked files checked, all clang-formatted, no line over $limit columns"
exit 0
