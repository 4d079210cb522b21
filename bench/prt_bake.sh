#!/usr/bin/env bash
# PRT bake: packets and sample sets (BENCHMARKS.md, "PRT bake: packets and sample sets (issue 17,
# part 2)"). Run from anywhere:
#
#   bash bench/prt_bake.sh [RUNS]        (default: 3 runs per command)
#   BEFORE=/path/to/old/shlight bash bench/prt_bake.sh   (adds an earlier build's two commands to
#                                         the same hyperfine run, and compares its .prt bytes too)
#
# 1. The whole command `shlight prt bake` of the full Stanford bunny (interreflected, 3 bounces,
#    lmax 4, 1024 samples, black back faces: the bake of issue 17's 7.4 M rays/s figure) with the
#    single-ray path (SHLIGHT_TRACE=single) and the default packet path, in ONE hyperfine run
#    (its runs alternate between the commands only across rounds, so load changes hit both), and
#    a byte comparison of the two .prt files. Effective rays/s = 35947 × 1024 diffuse rays / wall.
# 2. The library bake in every trace mode, alternating rounds (examples/prt_trace_modes.rs; it
#    checks that every mode writes the same .prt bytes).
# 3. Transfer error against sample count, stratified vs Owen-scrambled Sobol
#    (examples/prt_sampling.rs), on the res4 and res2 bunnies, shadowed and interreflected.
#    Skip with SKIP_SAMPLING=1 (about 3 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-3}
cargo build --release -q -p shlight
cargo build --release -q -p shlight-transfer --example prt_trace_modes --example prt_sampling
B=target/release/shlight
M=data/meshes/bun_zipper.ply
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
echo "host: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
ARGS="prt bake $M --mode interreflected --bounces 3 --lmax 4 --samples 1024 --backfaces black -q"
BEFORE_CMDS=()
if [ -n "${BEFORE:-}" ]; then
  BEFORE_CMDS=(-n before-single "SHLIGHT_TRACE=single $BEFORE $ARGS -o $T/before-single.prt"
               -n before-packet8 "SHLIGHT_TRACE=packet8 $BEFORE $ARGS -o $T/before-packet8.prt")
fi
hyperfine --runs "$RUNS" --export-markdown "$T/hf.md" \
  -n single "SHLIGHT_TRACE=single $B $ARGS -o $T/single.prt" \
  -n packet8 "SHLIGHT_TRACE=packet8 $B $ARGS -o $T/packet8.prt" \
  "${BEFORE_CMDS[@]}"
cmp "$T/single.prt" "$T/packet8.prt" && echo "single and packet8 .prt files are byte-identical"
if [ -n "${BEFORE:-}" ]; then
  for f in before-single before-packet8; do cmp "$T/single.prt" "$T/$f.prt" && echo "$f .prt is byte-identical to single"; done
fi
cat "$T/hf.md"
RAYS=$((35947 * 1024))
awk -v rays=$RAYS -F'|' 'NR > 2 { gsub(/ /, "", $3); split($3, m, "±"); printf "%s: %.2f M effective rays/s\n", $2, rays / m[1] / 1e6 }' "$T/hf.md"
echo "load average after the CLI runs: $(cut -d' ' -f1-3 /proc/loadavg)"
target/release/examples/prt_trace_modes "$M" --rounds 2
if [ -z "${SKIP_SAMPLING:-}" ]; then
  for mesh in bun_zipper_res4.ply bun_zipper_res2.ply; do
    for mode in shadowed interreflected; do
      target/release/examples/prt_sampling "data/meshes/$mesh" --mode $mode --counts 64,128,192,256,512,1024,2048,4096
    done
  done
fi
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
