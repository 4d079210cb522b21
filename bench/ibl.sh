#!/usr/bin/env bash
# Prefiltered image-based lighting (issue 15): the build time of a 256² GGX cube chain (9 mips,
# 256 → 1, with the DFG table and the irradiance SH, written as KTX2) from the 2048×1024 Grace
# lat-long as given, by `shlight ibl`'s default (SH for the blurry mips, filtered quadrature for
# the sharp ones) beside a straightforward importance-sampled prefilter (plain GGX importance
# sampling of the full-resolution source, no pyramid: `--method plain`) in the same hyperfine
# run. Run from the repository root:
#   bash bench/ibl.sh [MAP] [PLAIN_SAMPLES] [RUNS]
# Defaults: data/probes/probulator_grace_latlong.hdr, 4096, 1. Writes target/ibl-bench.md.
# The errors of each method against a brute-force prefilter are measured by
#   cargo test --release -p shlight-export --test ibl measure_methods -- --ignored --nocapture
set -euo pipefail
MAP=${1:-data/probes/probulator_grace_latlong.hdr}
PLAIN=${2:-4096}
RUNS=${3:-1}
cargo build --release -p shlight
B=target/release/shlight
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
hyperfine --runs "$RUNS" --export-markdown target/ibl-bench.md \
  -n "shlight ibl (SH + filtered quadrature)" "$B ibl $MAP -o $TMP/auto --size 256" \
  -n "plain importance sampling, $PLAIN samples/texel" "$B ibl $MAP -o $TMP/plain --size 256 --method plain --plain-samples $PLAIN"
# Each mip's method and the prefilter's own time, from one more run of each.
$B ibl "$MAP" -o "$TMP/auto" --size 256 2>&1 | tee -a target/ibl-bench.md
$B ibl "$MAP" -o "$TMP/plain" --size 256 --method plain --plain-samples "$PLAIN" 2>&1 | tail -1 | tee -a target/ibl-bench.md
