#!/bin/sh
# Build the seed corpora of `make fuzz` in $1/<loader>/: fuzz/seeds plus every matching file
# under tests/data (good and bad); pairs are joined with the fuzz targets' separator.
set -e
out=$1
src=$(dirname "$0")/..
sep='--UMVR-SPLIT--'
for t in off vtk vtu tetgen plot3d tf; do mkdir -p "$out/$t"; cp "$src/fuzz/seeds/$t/"* "$out/$t/" 2>/dev/null || true; done
find "$src/tests/data" -name '*.off' -exec cp {} "$out/off/" \;
find "$src/tests/data" -name '*.vtk' -exec cp {} "$out/vtk/" \;
find "$src/tests/data" -name '*.vtu' -exec cp {} "$out/vtu/" \;
find "$src/tests/data" -name '*.tf' -exec cp {} "$out/tf/" \;
find "$src/tests/data" -name '*.node' | while read -r f; do
  b=${f%.node}; { cat "$f"; printf '%s' "$sep"; cat "$b.ele" 2>/dev/null || true; } > "$out/tetgen/$(basename "$b")"
done
find "$src/tests/data" -name '*.xyz.bin' | while read -r f; do
  b=${f%.xyz.bin}; { cat "$f"; printf '%s' "$sep"; cat "$b.q.bin" 2>/dev/null || true; } > "$out/plot3d/$(basename "$b")"
done
