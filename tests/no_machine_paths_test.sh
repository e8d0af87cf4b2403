#!/bin/sh
# No tracked file under results/ and no README (nor ARCHITECTURE.md) names a folder of the
# machine it was made on: a user's clone has none of them. Run from the source tree.
set -eu
pattern='/work/|/home/|/tmp/'
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files=$(git ls-files results '*README.md' ARCHITECTURE.md)
else
  files=$(find results ARCHITECTURE.md -type f; find . -name README.md -not -path './build*' -not -path './.git/*')
fi
[ -n "$files" ] || { echo "no files to check (not run from the source tree?)"; exit 1; }
# -a: PNG text chunks (oiiotool's ImageHistory) carry command lines too.
found=$(printf '%s\n' "$files" | tr '\n' '\0' | xargs -0 grep -laE "$pattern" || true)
if [ -n "$found" ]; then
  echo "absolute machine paths ($pattern) in:"
  printf '%s\n' "$found" | sed 's/^/  /'
  printf '%s\n' "$found" | head -3 | tr '\n' '\0' | xargs -0 grep -aoEn ".{0,30}($pattern).{0,40}" | head -5
  exit 1
fi
echo "no machine paths in $(printf '%s\n' "$files" | wc -l) files"
