#!/usr/bin/env bash
# Regenerate the seed corpora of shlight's own formats (every seed written by target/release/shlight,
# each at most 64 KB):
#   tools/fuzz/seeds-formats.sh [TARGET...]   (default: all of them)
# coeffs_json, rotation_spec, prt (also .prt files' diffuse bake parts and PRT GLBs), cpca, shrm,
# brdf_table. Seeds go to fuzz/corpus/TARGET/seed-*; the rest of each corpus is left alone.
set -euo pipefail
cd "$(dirname "$0")/../.."
B=target/release/shlight
[ -x "$B" ] || { echo "build shlight first: cargo build --release -p shlight" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
MAX=65536
# put TARGET NAME FILE: copy FILE as the seed NAME of TARGET, if it fits the 64 KB seed budget.
put() {
  local size
  size=$(stat -c %s "$3")
  if [ "$size" -gt "$MAX" ]; then echo "skip $1/$2: $size bytes" >&2; return; fi
  mkdir -p "fuzz/corpus/$1"
  cp "$3" "fuzz/corpus/$1/seed-$2"
}
targets=${*:-coeffs_json rotation_spec prt cpca shrm brdf_table}
# A 64×32 lat-long cut of a real probe: the input of the projections and map builds below.
"$B" convert data/probes/grace_probe.hdr --to latlong --size 32 -o "$tmp/env.hdr" 2>/dev/null
M=data/meshes/bun_zipper_res4.ply
# A cut of the bunny for the bakes whose files would exceed 64 KB on the whole res4 bunny: the
# faces among its first 100 vertices (67 faces; the unused vertices are kept, as in the file).
python3 - "$M" "$tmp/bunny_cut.ply" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
h = lines.index("end_header")
nv = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
verts = lines[h + 1:h + 1 + 100]
faces = [f for f in lines[h + 1 + nv:] if f.strip() and all(int(i) < 100 for i in f.split()[1:4])]
head = [("element vertex 100" if l.startswith("element vertex") else "element face %d" % len(faces) if l.startswith("element face") else l) for l in lines[:h + 1]]
open(sys.argv[2], "w").write("\n".join(head + verts + faces) + "\n")
PY
# bake NAME MESH ARGS...: a .prt seed (and keep the file for the compress/export seeds).
bake() {
  local name=$1 mesh=$2
  shift 2
  "$B" prt bake "$mesh" --samples 16 --seed 7 -q "$@" -o "$tmp/$name.prt"
}

for t in $targets; do case $t in
coeffs_json)
  for l in 0 1 2 4 8; do
    "$B" project "$tmp/env.hdr" --lmax $l -o "$tmp/p$l.json"
    put coeffs_json "project-lmax$l.json" "$tmp/p$l.json"
  done
  "$B" project "$tmp/env.hdr" --lmax 3 --window hanning --rotate axis-angle:0,1,0,30 -o "$tmp/pw.json"
  put coeffs_json project-lmax3-window.json "$tmp/pw.json"
  for c in 1 2 4; do
    "$B" light add --lmax 2 --channels $c --directional 0.3,1,0.2,5,4.5,4 -o "$tmp/l$c.json" 2>/dev/null ||
      "$B" light add --lmax 2 --channels $c --directional 0.3,1,0.2,5 -o "$tmp/l$c.json"
    put coeffs_json "light-lmax2-ch$c.json" "$tmp/l$c.json"
  done
  "$B" irradiance "$tmp/env.hdr" -o "$tmp/irr.json"
  put coeffs_json irradiance-lmax2.json "$tmp/irr.json"
  ;;
rotation_spec)
  # Every form the CLI's --rotate takes, long and short kind names, odd spacing and scales, and
  # the rejected kinds (reflection, zero axis, non-finite, unknown kind, no kind).
  mkdir -p fuzz/corpus/rotation_spec
  i=0
  for s in axis-angle:0,1,0,90 "axis: 0, 2, 0 , 90" axis:1e-200,0,0,45 euler-zyz:30,45,10 zyz:-720,0.5,1e3 \
           quaternion:0.7071067811865476,0,0.7071067811865476,0 quat:2,0,0,0 quat:1e-170,1e-170,0,0 \
           matrix:-1,0,0,0,1,0,0,0,-1 "matrix:1,0,0,0,0.6,-0.8,0,0.8,0.6" matrix:1,0,0,0,1,0,0,0,-1 \
           axis:0,0,0,10 zyz:1,inf,2 zyz:1,NaN,2 spin:1,2 0,1,0,90; do
    printf '%s' "$s" >"fuzz/corpus/rotation_spec/seed-$i"
    i=$((i + 1))
  done
  ;;
prt|cpca)
  # One pass writes both corpora (the .cpca seeds compress the .prt seeds).
  [ -z "${baked:-}" ] || continue
  baked=1
  bake unshadowed "$M" --lmax 2 --mode unshadowed
  bake shadowed-rgb "$M" --lmax 2 --mode shadowed --albedo 0.8,0.7,0.6
  bake interreflected "$tmp/bunny_cut.ply" --lmax 2 --mode interreflected --bounces 2 --albedo 0.8,0.7,0.6
  bake glossy1 "$M" --lmax 1 --mode shadowed --glossy --glossy-samples 16
  bake glossy2 "$tmp/bunny_cut.ply" --lmax 2 --mode shadowed --glossy --glossy-samples 16
  bake glossy-inter "$tmp/bunny_cut.ply" --lmax 1 --mode interreflected --bounces 1 --glossy --glossy-samples 16 --weld
  for p in unshadowed shadowed-rgb interreflected glossy1 glossy2 glossy-inter; do put prt "$p.prt" "$tmp/$p.prt"; done
  "$B" prt compress "$tmp/glossy1.prt" --clusters 4 --pca 2 -o "$tmp/glossy1.cpca" >/dev/null 2>&1
  "$B" prt compress "$tmp/glossy2.prt" --clusters 2 --pca 3 -o "$tmp/glossy2.cpca" >/dev/null 2>&1
  "$B" prt compress "$tmp/glossy-inter.prt" --clusters 1 --pca 0 -o "$tmp/glossy-inter.cpca" >/dev/null 2>&1
  for p in glossy1 glossy2 glossy-inter; do put cpca "$p.cpca" "$tmp/$p.cpca"; done
  # The PRT GLB reader is fed through the prt harness.
  "$B" prt export "$tmp/unshadowed.prt" --mesh "$M" -o "$tmp/unshadowed.glb"
  "$B" prt export "$tmp/glossy1.prt" --mesh "$M" --cpca "$tmp/glossy1.cpca" -o "$tmp/glossy1.glb"
  "$B" prt export "$tmp/glossy2.prt" --mesh "$tmp/bunny_cut.ply" --cpca "$tmp/glossy2.cpca" -o "$tmp/glossy2.glb"
  for p in unshadowed glossy1 glossy2; do put prt "$p.glb" "$tmp/$p.glb"; done
  # Diffuse bake parts (the wire format of the distributed bake; no CLI command writes them):
  # the transfer crate's test writes them when SHLIGHT_WRITE_PART_SEEDS names a folder.
  mkdir -p "$tmp/parts"
  SHLIGHT_WRITE_PART_SEEDS="$tmp/parts" cargo test -q --release -p shlight-transfer --test hostile diffuse_part_seeds >/dev/null
  for f in "$tmp"/parts/*; do put prt "part-$(basename "$f")" "$f"; done
  ;;
shrm)
  "$B" shrm build "$tmp/env.hdr" --brdf phong:s=8 --lmax 4 --view-lmax 1 --grid 8 -o "$tmp/phong.shrm" 2>/dev/null
  "$B" shrm build "$tmp/env.hdr" --brdf lambert --lmax 2 --view-lmax 0 --grid 4 -o "$tmp/lambert.shrm" 2>/dev/null
  "$B" shrm build "$tmp/env.hdr" --brdf ggx:alpha=0.3,f0=0.04 --lmax 6 --view-lmax 2 --grid 6 -o "$tmp/ggx.shrm" 2>/dev/null
  "$B" light add --lmax 3 --channels 1 --directional 0,1,0,3 -o "$tmp/grey.json"
  "$B" shrm build "$tmp/grey.json" --brdf blinn:s=20 --lmax 3 --view-lmax 2 --grid 5 -o "$tmp/grey.shrm" 2>/dev/null
  for p in phong lambert ggx grey; do put shrm "$p.shrm" "$tmp/$p.shrm"; done
  ;;
brdf_table)
  # No command writes a table: these follow docs/formats.md ("Tabulated BRDFs"), a made-up
  # diffuse-plus-lobe BRDF in text and binary form, grey and RGB; the text one is checked by
  # building a map from it with the CLI.
  python3 - "$tmp" <<'PY'
import math, struct, sys
d = sys.argv[1]
def table(ni, no, nphi, ch):
    vals = []
    for a in range(ni):
        for b in range(no):
            for c in range(nphi):
                ti, to, dp = 0.5 * math.pi * a / (ni - 1), 0.5 * math.pi * b / (no - 1), math.pi * c / (nphi - 1)
                cos = math.cos(ti) * math.cos(to) + math.sin(ti) * math.sin(to) * math.cos(math.pi - dp)
                lobe = max(cos, 0.0) ** 4
                vals += [0.2 + lobe, 0.1 + 0.5 * lobe, 0.05][:ch]
    return vals
for name, dims in [("grey", (5, 5, 4, 1)), ("rgb", (7, 9, 5, 3))]:
    v = table(*dims)
    ni, no, nphi, ch = dims
    with open(f"{d}/{name}.txt", "w") as f:
        f.write(f"shlight-brdf-table 1\n# made-up lobe\ntheta_i {ni}\ntheta_o {no}\ndphi {nphi}\nchannels {ch}\ndata\n")
        row = nphi * ch
        for k in range(0, len(v), row):
            f.write(" ".join("%.6e" % x for x in v[k:k + row]) + "\n")
    with open(f"{d}/{name}.bin", "wb") as f:
        f.write(b"SHLTBRDF" + struct.pack("<5I", 1, ni, no, nphi, ch) + struct.pack("<%df" % len(v), *v))
PY
  for p in grey rgb; do
    "$B" shrm build "$tmp/env.hdr" --brdf "table:file=$tmp/$p.txt" --lmax 2 --view-lmax 1 --grid 4 -o "$tmp/t.shrm" 2>/dev/null
    put brdf_table "$p.txt" "$tmp/$p.txt"
    put brdf_table "$p.bin" "$tmp/$p.bin"
  done
  ;;
esac; done
