#!/usr/bin/env bash
# Prefiltered image-based lighting (issue 15): the build time of a 256² GGX cube chain (9 mips,
# 256 → 1, with the DFG table and the irradiance SH, written as KTX2) from the 2048×1024 Grace
# lat-long as given, by `shlight ibl`'s default (SH for the blurry mips; for the sharp ones a
# filtered quadrature of the lobe's core plus its tail in SH) beside a straightforward
# importance-sampled prefilter of the same quality in the same hyperfine run: Křivánek–Colbert
# filtered importance sampling (`--method sampling`: Hammersley GGX samples, each read from the
# source cube's box-filtered mip pyramid at the level whose texel matches the sample's solid
# angle 1/(N pdf), plus 1 — what glTF-IBL-Sampler and cmgen do), no SH, no quadrature, at
# each count of FIS_SAMPLES per texel (comma-separated) from a source cube of FIS_SOURCE² faces:
# at 131072 samples and 1024² (twice the input's resolution) every mip is at least as close to a
# brute-force prefilter as the default's (errors per mip of a 32² chain:
#   cargo test --release -p shlight-export --test ibl measure_methods -- --ignored --nocapture;
# the default's at this very chain: ... measure_full_chain -- --ignored --nocapture).
# With BASELINE=PATH (another build of shlight, e.g. an older commit) its default runs in the same
# hyperfine as one more command. Run from the repository root:
#   bash bench/ibl.sh [MAP] [FIS_SAMPLES] [FIS_SOURCE] [RUNS]
# Defaults: data/probes/probulator_grace_latlong.hdr, 131072, 1024, 1 (about half an hour). Writes
# target/ibl-bench.md (and the load before and after in target/ibl-bench-load.txt).
set -euo pipefail
MAP=${1:-data/probes/probulator_grace_latlong.hdr}
FIS=${2:-131072}
FIS_SOURCE=${3:-1024}
RUNS=${4:-1}
# SHLIGHT=PATH: time that binary instead of building target/release/shlight.
if [ -z "${SHLIGHT:-}" ]; then cargo build --release -p shlight; fi
B=${SHLIGHT:-target/release/shlight}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
EXTRA=()
for n in ${FIS//,/ }; do
  EXTRA+=(-n "filtered importance sampling, $n samples/texel, source cube $FIS_SOURCE" "$B ibl $MAP -o $TMP/fis$n --size 256 --method sampling --samples $n --source-size $FIS_SOURCE")
done
if [ -n "${BASELINE:-}" ]; then
  EXTRA+=(-n "baseline $BASELINE (its default)" "$BASELINE ibl $MAP -o $TMP/base --size 256")
fi
uptime | tee target/ibl-bench-load.txt
hyperfine --runs "$RUNS" --export-markdown target/ibl-bench.md \
  -n "shlight ibl (SH + filtered quadrature with SH tail)" "$B ibl $MAP -o $TMP/auto --size 256" \
  "${EXTRA[@]}"
uptime | tee -a target/ibl-bench-load.txt
# Each mip's method and the prefilter's own time, from one more run of the default.
$B ibl "$MAP" -o "$TMP/auto" --size 256 2>&1 | tee -a target/ibl-bench.md
