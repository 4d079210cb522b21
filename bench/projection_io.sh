#!/usr/bin/env bash
# Issue 17, parts 1, 4 and 5: projection from a file against numpy's read-and-sum floor, the
# decoders against reading bytes and memcpy, peak memory, every layout's projection against the
# memory floor, and the scaling of projection time with image size and threads.
#
#   bench/projection_io.sh [WORKDIR]     (default /tmp/shlight-projection-io; run from the repo root)
#
# Generates its test images in WORKDIR from data/probes (never committed): a 4096×2048 lat-long
# (PFM, ZIP OpenEXR, uncompressed OpenEXR, Radiance RGBE) resampled from the Grace lat-long probe,
# and 2896² angular and 836-face vertical-cross PFMs (8.4 M texels each) from the Grace angular
# probe. The uncompressed OpenEXR is written by the example bench_read (`--write-exr`; shlight
# itself writes ZIP).
# Needs hyperfine, /usr/bin/time and numpy (.venv/bin/python or python3).
#
# BASELINE=/path/to/an/older/shlight adds its OpenEXR commands to the same hyperfine run and the
# peak-memory table (a before/after comparison on the same load).
set -euo pipefail
W=${1:-/tmp/shlight-projection-io}
B=${BASELINE:-}
mkdir -p "$W"
PY=.venv/bin/python; [ -x "$PY" ] || PY=python3
cargo build --release -q -p shlight
cargo build --release -q -p shlight-maps --example bench_layouts --example bench_read
S=target/release/shlight
[ -f "$W/big.pfm" ] || $S convert data/probes/probulator_grace_latlong.hdr --to latlong --size 4096x2048 --supersample 1 -o "$W/big.pfm"
[ -f "$W/big.exr" ] || $S convert "$W/big.pfm" --to latlong --size 4096x2048 --supersample 1 -o "$W/big.exr"
[ -f "$W/big.hdr" ] || $S convert "$W/big.pfm" --to latlong --size 4096x2048 --supersample 1 -o "$W/big.hdr"
[ -f "$W/big_none.exr" ] || target/release/examples/bench_read --write-exr "$W/big.pfm" "$W/big_none.exr" none f32
[ -f "$W/angular.pfm" ] || $S convert data/probes/grace_probe.hdr --to angular --size 2896 --supersample 1 -o "$W/angular.pfm"
[ -f "$W/vcross.pfm" ] || $S convert data/probes/grace_probe.hdr --to vcross --size 836 --supersample 1 -o "$W/vcross.pfm"
[ -f "$W/grace.json" ] || $S project "$W/big.pfm" --lmax 2 -o "$W/grace.json"
cat > "$W/floor.py" <<'PYEOF'
import sys, numpy as np
np.fromfile(sys.argv[1], dtype=np.float32).sum()
PYEOF
cat > "$W/floor_inproc.py" <<'PYEOF'
import sys, time, numpy as np
ts = []
for _ in range(11):
    t = time.perf_counter(); np.fromfile(sys.argv[1], dtype=np.float32).sum(); ts.append(time.perf_counter() - t)
ts.sort(); print("numpy fromfile+sum in-process, %s: best %.1f ms, median %.1f ms" % (sys.argv[1], 1e3 * ts[0], 1e3 * ts[5]))
PYEOF
echo "## uptime: $(uptime)"
echo "## 1. whole commands against numpy's read-and-sum (hyperfine; the floor is floor.py minus python+numpy start-up)"
$PY "$W/floor_inproc.py" "$W/big.pfm"
BASE_CMDS=()
[ -n "$B" ] && BASE_CMDS=("$B project $W/big.exr --layout latlong --lmax 2 -o $W/o.json" "$B project $W/big_none.exr --layout latlong --lmax 2 -o $W/o.json")
hyperfine -N -w 2 -r 10 --export-markdown "$W/commands.md" \
  "$PY -c 'import numpy'" \
  "$PY $W/floor.py $W/big.pfm" \
  "$S project $W/big.pfm --layout latlong --lmax 2 -o $W/o.json" \
  "${BASE_CMDS[@]}" \
  "$S project $W/big.exr --layout latlong --lmax 2 -o $W/o.json" \
  "$S project $W/big_none.exr --layout latlong --lmax 2 -o $W/o.json" \
  "$S project $W/big.hdr --layout latlong --lmax 2 -o $W/o.json" \
  "$S project $W/angular.pfm --layout angular --lmax 2 -o $W/o.json" \
  "$S project $W/vcross.pfm --layout vcross --lmax 2 -o $W/o.json" \
  "$S convert $W/big.pfm --to latlong --size 256 -o $W/small.pfm" \
  "$S convert $W/big.exr --to latlong --size 256 -o $W/small.pfm" \
  "$S reconstruct $W/grace.json --to latlong --size 64 -o $W/r.pfm --compare $W/big.pfm" \
  "$S reconstruct $W/grace.json --to latlong --size 64 -o $W/r.pfm --compare $W/big.exr"
$PY "$W/floor_inproc.py" "$W/big.pfm"
cat "$W/commands.md"
echo "## 2. decoders against reading bytes and memcpy (one process)"
target/release/examples/bench_read --reps 7 "$W/big.pfm" "$W/big.hdr" "$W/big.exr" "$W/big_none.exr"
echo "## 3. peak memory (decoded image: 4096·2048·12 = 100663296 bytes)"
peak() { # BINARY ARGS...: one row of the peak-memory table
  local bin=$1; shift
  kb=$( { /usr/bin/time -v $bin "$@" >/dev/null; } 2>&1 | awk '/Maximum resident/ {print $6}')
  echo "| $(basename $bin) $1 $(basename $2) | $kb KiB | $(awk -v k=$kb 'BEGIN{printf "%.3f", k*1024/100663296}') × decoded |"
}
for c in "project $W/big.pfm --layout latlong --lmax 2 -o $W/o.json" "project $W/big.hdr --layout latlong --lmax 2 -o $W/o.json" \
         "project $W/big.exr --layout latlong --lmax 2 -o $W/o.json" "project $W/big_none.exr --layout latlong --lmax 2 -o $W/o.json" \
         "convert $W/big.pfm --to latlong --size 256 -o $W/small.pfm" "convert $W/big.exr --to latlong --size 256 -o $W/small.pfm" \
         "reconstruct $W/grace.json --to latlong --size 64 -o $W/r.pfm --compare $W/big.pfm" \
         "reconstruct $W/grace.json --to latlong --size 64 -o $W/r.pfm --compare $W/big.exr"; do
  peak $S $c
  case "$c" in *.exr*) if [ -n "$B" ]; then peak $B $c; fi ;; esac
done
echo "## 4. every layout in memory against the memory floor (8.4 M texels, lmax 2)"
target/release/examples/bench_layouts --texels 8388608 --threads 2 --reps 7 --lmax 2
echo "## 5. scaling: time against texels and threads (lat-long separable, angular per-texel)"
target/release/examples/bench_layouts --layouts latlong,angular --texels 262144,1048576,4194304,16777216,33554432 --threads 1,2 --reps 3 --lmax 2
