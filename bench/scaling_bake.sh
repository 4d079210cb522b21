#!/usr/bin/env bash
# Issue 17, part 5: scaling of `shlight prt bake` with mesh size, samples and threads
# (BENCHMARKS.md, "Scaling of projection … (issue 17, part 5)", the bake table). Run from the
# repository root:
#
#   bench/scaling_bake.sh [WORKDIR]     (default /tmp/shlight-scaling-bake)
#
# Meshes: the Stanford bunny at res4 (453 vertices), res2 (8171) and full resolution (35947,
# data/meshes), and a ~1.1 M-triangle mesh made here by two rounds of midpoint subdivision of
# the full bunny (each triangle into four; written to WORKDIR, never committed; numpy).
# Bakes: the default transfer (`--mode shadowed`, lmax 4, two-sided) and `--mode
# interreflected` (3 bounces): every mesh at 64 samples; res2 at 64…1024 and the full bunny at
# 256 samples; RAYON_NUM_THREADS 2, and 1 for res2 and the full bunny at 64. Each configuration
# is timed as the best of 2 wall-clock runs (1 for the full and the subdivided mesh); the table gives
# nanoseconds per vertex·sample, which should be flat in the vertex count and the sample count
# (the bake is rays per vertex), and halve from one thread to two on an idle machine.
# Needs numpy (.venv/bin/python or python3). Takes about 10 minutes on 2 busy cores.
set -euo pipefail
W=${1:-/tmp/shlight-scaling-bake}
mkdir -p "$W"
PY=.venv/bin/python; [ -x "$PY" ] || PY=python3
cargo build --release -q -p shlight
S=target/release/shlight
SUB="$W/bunny_sub2.ply"
if [ ! -f "$SUB" ]; then
  "$PY" - data/meshes/bun_zipper.ply "$SUB" <<'PYEOF'
# Two rounds of midpoint subdivision (each triangle into four at its edges' midpoints, edges
# shared between neighbours), written as a binary little-endian PLY.
import sys, numpy as np
src, dst = sys.argv[1], sys.argv[2]
with open(src, "rb") as f:
    nv = nf = 0
    while True:
        line = f.readline().decode().strip()
        if line.startswith("element vertex"): nv = int(line.split()[2])
        if line.startswith("element face"): nf = int(line.split()[2])
        if line == "end_header": break
    rows = [f.readline().split() for _ in range(nv)]
    v = np.array([[float(x) for x in r[:3]] for r in rows])
    faces = [f.readline().split() for _ in range(nf)]
    t = np.array([[int(x) for x in r[1:4]] for r in faces if r and r[0] == b"3"], dtype=np.int64)
for _ in range(2):
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    e.sort(axis=1)
    uniq, inv = np.unique(e, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    mid = len(v) + inv.reshape(3, -1).T  # midpoint vertex of edges (01, 12, 20) per triangle
    v = np.concatenate([v, 0.5 * (v[uniq[:, 0]] + v[uniq[:, 1]])])
    a, b, c = t[:, 0], t[:, 1], t[:, 2]
    m01, m12, m20 = mid[:, 0], mid[:, 1], mid[:, 2]
    t = np.concatenate([np.stack([a, m01, m20], 1), np.stack([m01, b, m12], 1), np.stack([m20, m12, c], 1), np.stack([m01, m12, m20], 1)])
with open(dst, "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
             "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(v), len(t))).encode())
    f.write(v.astype("<f4").tobytes())
    rec = np.zeros(len(t), dtype=[("n", "u1"), ("i", "<i4", 3)])
    rec["n"] = 3
    rec["i"] = t
    f.write(rec.tobytes())
print("subdivided bunny: %d vertices, %d triangles -> %s" % (len(v), len(t), dst), file=sys.stderr)
PYEOF
fi
verts() { # vertex count from a PLY header
  head -c 4096 "$1" | tr -d '\r' | awk '/^element vertex/ {print $3; exit}'
}
tris() {
  head -c 4096 "$1" | tr -d '\r' | awk '/^element face/ {print $3; exit}'
}
# best wall seconds of $1 runs of the rest of the arguments
best_of() {
  local runs=$1; shift
  local best=""
  for _ in $(seq "$runs"); do
    local t0 t1 dt
    t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N)
    dt=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
    if [ -z "$best" ] || awk -v a="$dt" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$dt; fi
  done
  echo "$best"
}
row() { # mesh mode samples threads runs
  local mesh=$1 mode=$2 samples=$3 threads=$4 runs=$5
  local nv nt t
  nv=$(verts "$mesh"); nt=$(tris "$mesh")
  t=$(RAYON_NUM_THREADS=$threads best_of "$runs" $S prt bake "$mesh" --mode "$mode" --samples "$samples" -q -o "$W/out.prt")
  echo "| $(basename "$mesh") | $nv | $nt | $mode | $samples | $threads | $t | $(awk -v t="$t" -v v="$nv" -v s="$samples" 'BEGIN { printf "%.1f", t * 1e9 / (v * s) }') |"
}
echo "## commit $(git rev-parse --short HEAD), $(nproc) CPUs, load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| mesh | vertices | triangles | mode | samples | threads | wall s (best) | ns / (vertex·sample) |"
echo "|---|---|---|---|---|---|---|---|"
# 1. Mesh size at 64 samples, both modes, 2 threads.
for mode in shadowed interreflected; do
  row data/meshes/bun_zipper_res4.ply $mode 64 2 2
  row data/meshes/bun_zipper_res2.ply $mode 64 2 2
  row data/meshes/bun_zipper.ply $mode 64 2 1
  row "$SUB" $mode 64 2 1
done
# 2. Samples: res2 from 64 to 1024 (64 in part 1), the full bunny at 256, both modes, 2 threads.
for mode in shadowed interreflected; do
  for s in 128 256 512 1024; do
    row data/meshes/bun_zipper_res2.ply $mode $s 2 2
  done
  row data/meshes/bun_zipper.ply $mode 256 2 1
done
# 3. Threads: res2 and the full bunny at 64 samples on one thread (two threads: part 1).
for mode in shadowed interreflected; do
  row data/meshes/bun_zipper_res2.ply $mode 64 1 2
  row data/meshes/bun_zipper.ply $mode 64 1 1
done
echo "## load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
