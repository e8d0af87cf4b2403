#!/bin/sh
# Every .PHONY target of the Makefile and mk/*.mk (but HELP_INTERNAL) is listed by `make help`.
# Run from the source tree.
set -eu
help=$(make -s --no-print-directory help)
internal=$(make -s --no-print-directory -pn help 2>/dev/null | sed -n 's/^HELP_INTERNAL = //p')
missing=""
for t in $(sed -n 's/^\.PHONY: *//p' Makefile mk/*.mk); do
  case " $internal " in *" $t "*) continue ;; esac
  printf '%s\n' "$help" | grep -q "^make $t\b" || missing="$missing $t"
done
if [ -n "$missing" ]; then echo "make help does not list:$missing"; exit 1; fi
echo "make help lists every target"
