#!/bin/bash
# Side by side: umvr against the authors' own codes (VF-Ray: github idvr/vfray, its CPU ray
# caster; ZSweep: github ctsilva/demo-zsweep, its demo linked headless), one thread, pinned to
# CPU $PIN_CPU (default 1), $ROUNDS alternating rounds (default 3). README.md says why and how.
#
#   peers/authors/measure.sh setup     copy both sources into the work folder, patch, build
#   peers/authors/measure.sh convert   the meshes and transfer functions the peers read
#   peers/authors/measure.sh time      the timing rounds -> $WORK/out/times.tsv (a rerun appends)
#   peers/authors/measure.sh images    one image per side -> $WORK/out/img/, out/images.txt
#   peers/authors/measure.sh summary   medians per case -> $WORK/out/times-summary.txt
#   peers/authors/measure.sh           all of the above
# Env: VFRAY_SRC, ZSWEEP_SRC (checkouts of the two repositories; needed by setup), UMVR_DATA_DIR
# (the raw datasets), UMVR (default build/bin/umvr), WORK (default build-peers-authors),
# ROUNDS, PIN_CPU, CASES (default all, below).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
MAIN=$(cd "$HERE/../.." && pwd)
UMVR=${UMVR:-$MAIN/build/bin/umvr}
WORK=${WORK:-$MAIN/build-peers-authors}
: "${UMVR_DATA_DIR:?set UMVR_DATA_DIR to the raw datasets folder (it holds spx/spx.off)}"
RAW=$UMVR_DATA_DIR
export UMVR_DATA_DIR
ROUNDS=${ROUNDS:-3}
PIN="taskset -c ${PIN_CPU:-1}"
PY=/usr/bin/python3
OFFS=$WORK/data/tet_offs
RUN=$WORK/data/run
OUT=$WORK/out
TIMES=${TIMES:-$OUT/times.tsv}  # one line per run; a rerun appends
mkdir -p "$OFFS" "$RUN" "$OUT/json" "$OUT/img" "$OUT/log"

setup() {
  cd "$WORK"
  for d in vfray zsweep; do
    src=$([ $d = vfray ] && echo "${VFRAY_SRC:-}" || echo "${ZSWEEP_SRC:-}")
    if [ ! -d "$d" ]; then
      [ -n "$src" ] && [ -d "$src" ] || { echo "measure.sh: set $([ $d = vfray ] && echo VFRAY_SRC || echo ZSWEEP_SRC) to a checkout of the authors' $d" >&2; exit 2; }
      rm -rf "$d.tmp" && mkdir "$d.tmp"  # a failed earlier setup leaves no half-patched copy behind
      (cd "$src" && tar --exclude=.git -cf - .) | tar -x -C "$d.tmp"
      (cd "$d.tmp" && patch -p1 < "$HERE/$d.patch")
      mv "$d.tmp" "$d"
    fi
  done
  (cd vfray && nice make -f MakefileCPU && nice make -f MakefileCPU vfRayCPU1024)
  (cd zsweep && nice make -f Makefile.headless)
  nice g++ -O2 -std=c++17 -Wall -Wextra -o vtk2peer "$HERE/vtk2peer.cpp"
}

convert() {
  cd "$WORK"
  # umvr's own datasets (make datasets builds them from the raw files)
  ./vtk2peer "$MAIN/datasets/data/blunt.vtk" "$MAIN/datasets/tf/blunt.tf" "$OFFS/blunt"
  ./vtk2peer "$MAIN/datasets/data/spx.vtk" "$MAIN/datasets/tf/spx.tf" "$OFFS/spx"
  ./vtk2peer "$RAW/spx/spx.off" "$MAIN/datasets/tf/spx.tf" "$OFFS/spxsmall"
  cp "$RAW/spx/SPX.TF" "$OFFS/spxsmall.SPX.TF"
  # VF-Ray's own limits/boundary files are computed by its code on first run (not timed)
  (cd "$RUN" && for m in blunt spx spxsmall; do [ -f "$OFFS/$m.lmt" ] || "$WORK/vfray/vfRayCPU" $m > "$OUT/log/vfray-init-$m.txt"; done)
}

val() { awk -v k="$2" '$1==k {print $2}' "$OFFS/$1.view"; }
# umvr --width that puts umvr's pixel centres on the peer's: the peer maps [-hw, hw] onto
# pixel centres 0 .. W-1, so the W pixels span 2*hw*W/(W-1)
width() { $PY -c "print(repr(2*$1*$2/($2-1)))"; }
json() { $PY - "$1" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
r = j['renderCpuSeconds']
print(f"{r['median']:.4f}\t{','.join(f'{x:.4f}' for x in r['all'])}\t{j['prepareSeconds']:.4f}\t{j['loadSeconds']:.3f}\t"
      f"{j['frame'].get('cellSteps', j['frame'].get('segments', ''))}")
EOF
}

# case: name peer mesh(umvr) meshfile(peer) size
# ours variants:  M = matched framing (peer's pixel centres), float  (VF-Ray: precision=float)
#                 D = matched framing, the algorithm's default options (VF-Ray: double)
#                 F = umvr's own default view (fitted box, 5% margin) = the brief's command
#                 N = as M plus neighbours=1 (VF-Ray only): a precomputed face-neighbour array,
#                     the connectivity the authors' code reads from its .con file
ours() {  # algo mesh-args size tag hw out
  local algo=$1 meshargs=$2 size=$3 tag=$4 hw=$5 out=$6 W=${3%x*} extra=""
  case $tag in
    M) extra="--dir 0,0,-1 --up 0,1,0 --center $CENTER --width $(width "$hw" "$W")"
       [ "$algo" = vfray ] && extra="$extra --option precision=float" ;;
    D) extra="--dir 0,0,-1 --up 0,1,0 --center $CENTER --width $(width "$hw" "$W")" ;;
    F) extra="" ;;
    N) extra="--dir 0,0,-1 --up 0,1,0 --center $CENTER --width $(width "$hw" "$W") --option precision=float --option neighbours=1" ;;
  esac
  $PIN "$UMVR" run --algorithm "$algo" $meshargs --size "$size" --integrator psi1024 --threads 1 --repeat 3 \
    --counters none $extra --out "$out" > "$OUT/log/$(basename "$out" .json).txt" 2>&1
}

timecase() {  # name peer umvr-mesh-args peer-mesh size hwkey
  local name=$1 peer=$2 meshargs=$3 pm=$4 size=$5 hwkey=$6 W=${5%x*}
  CENTER=$(val "$pm" center)
  local hw; hw=$(val "$pm" "$hwkey")
  for round in $(seq 1 "$ROUNDS"); do
    for tag in ${TAGS:-M D F N}; do
      [ "$peer" = zsweep ] && { [ "$tag" = D ] || [ "$tag" = N ]; } && continue  # ZSweep: no such options (D = M)
      local j="$OUT/json/$(basename "$TIMES" .tsv)/$name-ours$tag-r$round.json"; mkdir -p "$(dirname "$j")"
      ours "$peer" "$meshargs" "$size" "$tag" "$hw" "$j"
      printf '%s\tours%s\t%s\t%s\n' "$name" "$tag" "$round" "$(json "$j")" | tee -a "$TIMES"
    done
    local log="$OUT/log/$name-theirs-r$round.txt"
    if [ "$peer" = vfray ]; then
      local bin=$WORK/vfray/vfRayCPU; [ "$W" = 1024 ] && bin=$WORK/vfray/vfRayCPU1024
      (cd "$RUN" && /usr/bin/time -f 'WALL %e USER %U MAXRSS %M' $PIN "$bin" "$pm" > "$log" 2>&1)
      cp "$RUN/${pm}_cpu_img.ppm" "$OUT/img/$name-theirs.ppm"
    else
      (cd "$RUN" && /usr/bin/time -f 'WALL %e USER %U MAXRSS %M' $PIN "$WORK/zsweep/zsweep-headless" \
        "$OFFS/$pm.off" "$ZSTF" "$W" "$OUT/img/$name-theirs.ppm" > "$log" 2>&1)
    fi
    local t w; t=$(awk '/PEER_RENDER_CPU_SECONDS/ {print $2}' "$log"); w=$(awk '/^WALL/ {print $2 "s-wall-whole-process"}' "$log")
    printf '%s\ttheirs\t%s\t%s\t%s\t\t\t%s\n' "$name" "$round" "$t" "$t" "$w" | tee -a "$TIMES"
  done
}

CASES=${CASES:-"vf-blunt-512 vf-spx-512 vf-spx-1024 zs-spxsmall-512 zs-blunt-512"}
timeall() {
  [ -f "$TIMES" ] || printf 'case\tside\tround\trenderCpuMedian\tallFrames\tprepare\tload\tcellSteps/wallNote\n' > "$TIMES"
  for c in $CASES; do
    case $c in
      vf-blunt-512) timecase $c vfray "--mesh blunt --dataset blunt" blunt 512x512 vfrayHalfWidth ;;
      vf-spx-512) timecase $c vfray "--mesh spx --dataset spx" spx 512x512 vfrayHalfWidth ;;
      vf-spx-1024) timecase $c vfray "--mesh spx --dataset spx" spx 1024x1024 vfrayHalfWidth ;;
      zs-spxsmall-512) ZSTF=$OFFS/spxsmall.SPX.TF timecase $c zsweep \
        "--mesh $RAW/spx/spx.off --tf $MAIN/datasets/tf/spx.tf --dataset spx-small" spxsmall 512x512 zsweepHalfWidth ;;
      zs-blunt-512) ZSTF=$OFFS/blunt.zstf timecase $c zsweep "--mesh blunt --dataset blunt" blunt 512x512 zsweepHalfWidth ;;
    esac
  done
}

images() {  # ours at the matched framing in both directions along z, vs the peer's last image
  : > "$OUT/images.txt"
  for c in vf-blunt-512:vfray:blunt:vfrayHalfWidth:"--mesh blunt" vf-spx-512:vfray:spx:vfrayHalfWidth:"--mesh spx" \
           zs-spxsmall-512:zsweep:spxsmall:zsweepHalfWidth:"--mesh $RAW/spx/spx.off --tf $MAIN/datasets/tf/spx.tf" \
           zs-blunt-512:zsweep:blunt:zsweepHalfWidth:"--mesh blunt"; do
    IFS=: read -r name algo pm hwkey meshargs <<< "$c"
    [ -f "$OUT/img/$name-theirs.ppm" ] || continue
    CENTER=$(val "$pm" center); hw=$(val "$pm" "$hwkey")
    for d in -1 1; do
      "$UMVR" run --algorithm "$algo" $meshargs --size 512x512 --integrator psi1024 --threads 1 --repeat 1 --counters none \
        --dir 0,0,$d --up 0,1,0 --center "$CENTER" --width "$(width "$hw" 512)" \
        --out "$OUT/json/$name-img-dir$d.json" --image "$OUT/img/$name-ours-dir$d.pfm" > /dev/null 2>&1
      # align the peer's image (row 0 = lowest y, column 0 = lowest x) with ours
      if [ $d = -1 ]; then flips="flipy"; else flips="flipx flipy"; fi
      echo "$name ours dir 0,0,$d vs theirs ($flips): $($PY "$HERE/imgtools.py" cmp "$OUT/img/$name-ours-dir$d.pfm" "$OUT/img/$name-theirs.ppm" $flips)" | tee -a "$OUT/images.txt"
      $PY "$HERE/imgtools.py" png "$OUT/img/$name-ours-dir$d.pfm" "$OUT/img/$name-ours-dir$d.png"
    done
    $PY "$HERE/imgtools.py" png "$OUT/img/$name-theirs.ppm" "$OUT/img/$name-theirs-aligned-dir-1.png" flipy
    $PY "$HERE/imgtools.py" stats "$OUT/img/$name-theirs.ppm" "$OUT/img/$name-ours-dir-1.pfm" "$OUT/img/$name-ours-dir1.pfm" | tee -a "$OUT/images.txt"
  done
}

summary() {
  $PY - "$TIMES" <<'EOF' | tee "${TIMES%.tsv}-summary.txt"
import sys, statistics, collections
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])][1:]
d = collections.OrderedDict()
for r in rows:
    d.setdefault(r[0], collections.OrderedDict()).setdefault(r[1], []).append(float(r[3]))
for case, sides in d.items():
    th = statistics.median(sides['theirs']) if 'theirs' in sides else None
    for side, v in sides.items():
        m = statistics.median(v)
        ratio = f'  theirs/ours = {th / m:.2f}' if th and side != 'theirs' else ''
        print(f'{case:18s} {side:8s} rounds {" ".join(f"{x:.3f}" for x in v):28s} median {m:.3f}{ratio}')
EOF
}

case ${1:-all} in
  setup) setup ;;
  convert) convert ;;
  time) timeall ;;
  images) images ;;
  summary) summary ;;
  all) setup; convert; timeall; images; summary ;;
esac
