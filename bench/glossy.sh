#!/usr/bin/env bash
# Glossy reflection maps (issues 8 and 14): the benchmark and error tables of BENCHMARKS.md /
# docs/glossy.md and the sphere figures of docs/glossy.md. Run from the repository root:
#   bash bench/glossy.sh [MAP] [FIGURE_DIR] [FIGURE_MAP]
# Defaults: data/probes/grace_probe.hdr, docs/figures/glossy, data/probes/probulator_grace_latlong.hdr.
# Writes the tables to target/glossy-bench.md (the SHRM build side by side with its baseline,
# brute-force prefiltering of the same maps from the same environment) and
# target/glossy-errors.md, the figures (SHRM | brute force | |diff|×4) to FIGURE_DIR, and one
# JSON line of statistics per figure to target/glossy-figures.jsonl. The figures are built from
# FIGURE_MAP and their reference sums over every texel of that same map as given (no
# resampling: one brute-force reference, issue 14); the default orders come from
# `shrm build`'s per-pair choice (--epsilon 0.03), except the GGX pair at fixed P_B 4 and 12.
set -euo pipefail
MAP=${1:-data/probes/grace_probe.hdr}
FIG=${2:-docs/figures/glossy}
FIGMAP=${3:-data/probes/probulator_grace_latlong.hdr}
cargo build --release -p shlight -p shlight-glossy --example shrm_report
target/release/examples/shrm_report bench "$MAP" | tee target/glossy-bench.md
target/release/examples/shrm_report errors "$MAP" | tee target/glossy-errors.md
# One view against the average over 25 views (the error model's measure).
{ target/release/examples/shrm_report views "$MAP" ggx:alpha=0.3,f0=1 24 4
  target/release/examples/shrm_report views "$MAP" ggx:alpha=0.3,f0=1 24 12
  target/release/examples/shrm_report views "$MAP" blinn:s=32,frame=reflection 16 3; } | tee target/glossy-views.md
B=target/release/shlight
mkdir -p "$FIG"
TMP=$(mktemp -d)
: > target/glossy-figures.jsonl
MESH=${MESH:-data/meshes/bun_zipper_res2.ply}
figure() { # NAME SPEC [build options…]: a sphere and the bunny, each SHRM | brute force | |diff|×4
  local name=$1 spec=$2
  shift 2
  "$B" shrm build "$FIGMAP" --brdf "$spec" "$@" -o "$TMP/$name.shrm"
  "$B" shrm render-sphere "$TMP/$name.shrm" --map "$FIGMAP" --what panel --size 160 --gain 4 --stats \
    -o "$FIG/$name.png" | tee -a target/glossy-figures.jsonl
  "$B" shrm render-sphere "$TMP/$name.shrm" --mesh "$MESH" --map "$FIGMAP" --what panel --size 160 --gain 4 --stats \
    -o "$FIG/bunny-$name.png" | tee -a target/glossy-figures.jsonl
}
# Default orders.
figure phong-s8 phong:s=8
figure phong-s32 phong:s=32
figure phong-s128 phong:s=128
figure blinn-s32 blinn:s=32
# GGX with f0 = 1 (a conductor without Fresnel falloff) so the lobe shows at the default exposure:
# the default orders, then fixed P_B 4 and 12 (the view truncation).
figure ggx-a0.3 ggx:alpha=0.3,f0=1
figure ggx-a0.3-pb4 ggx:alpha=0.3,f0=1 --lmax 24 --view-lmax 4
figure ggx-a0.3-pb12 ggx:alpha=0.3,f0=1 --lmax 24 --view-lmax 12
figure ggx-a0.1 ggx:alpha=0.1,f0=1
rm -rf "$TMP"
