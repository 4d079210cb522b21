#!/usr/bin/env bash
# Regenerate the image fuzz seeds in fuzz/corpus/{hdr,pfm,exr,png,jpeg}/ from data/probes/:
# 32x16 and 64x32 lat-long crops and a 24x24 angular-probe crop, in every variant shlight reads:
# RGBE new-style RLE, flat, old-style RLE, flipped orientation; PFM colour (both byte orders)
# and grey; OpenEXR in every compression the exr crate writes (none, RLE, ZIPS, ZIP, PIZ, PXR24,
# B44, B44A), half and float, scanlines and tiles, RGBA, luminance only, mip levels (all by
# crates/maps/examples/fuzz_seeds.rs); PNG 8/16-bit RGB, grey 8/16, grey+alpha, RGBA, palette,
# Adam7 interlaced, and JPEG baseline 4:2:0 / 4:4:4, progressive, grey, with restart markers
# (Python PIL, from a PNG written by shlight). Every seed is far under 64 KB.
#   tools/fuzz/seeds-images.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
corpus=fuzz/corpus
cargo run --release -q -p shlight-maps --example fuzz_seeds -- "$corpus"
shlight=target/release/shlight
[ -x "$shlight" ] || cargo build --release -q -p shlight
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$shlight" convert data/probes/probulator_grace_latlong.hdr --to latlong --size 32x16 --tone-map reinhard -o "$tmp/ll32.png"
"$shlight" convert data/probes/grace_probe.hdr --to angular --size 24 --tone-map reinhard -o "$tmp/ang24.png"
mkdir -p "$corpus/png" "$corpus/jpeg"
.venv/bin/python - "$tmp" "$corpus" <<'PY'
import struct, sys, zlib
from PIL import Image
tmp, corpus = sys.argv[1], sys.argv[2]
ll = Image.open(f"{tmp}/ll32.png").convert("RGB")
ang = Image.open(f"{tmp}/ang24.png").convert("RGB")
png, jpg = f"{corpus}/png", f"{corpus}/jpeg"

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

def png_bytes(rows, w, h, bit_depth, colour_type, interlace=False):
    """A PNG written by hand (PIL writes neither 16-bit RGB nor Adam7): rows[y][x] is a tuple of
    samples; filter type 0 per row (1 on odd rows, to exercise the unfiltering)."""
    bps = bit_depth // 8
    def raw(xs, ys):
        out = b""
        for k, y in enumerate(ys):
            line = b"".join(b"".join(v.to_bytes(bps, "big") for v in rows[y][x]) for x in xs)
            if k % 2 == 1:  # Sub filter
                n = len(rows[y][0]) * bps
                line = bytes((line[i] - (line[i - n] if i >= n else 0)) & 255 for i in range(len(line)))
                out += b"\x01" + line
            else:
                out += b"\x00" + line
        return out
    if interlace:
        passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
        data = b"".join(raw(range(x0, w, dx), range(y0, h, dy)) for x0, y0, dx, dy in passes if x0 < w and y0 < h)
    else:
        data = raw(range(w), range(h))
    ihdr = struct.pack(">IIBBBBB", w, h, bit_depth, colour_type, 0, 0, 1 if interlace else 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b"")

def samples(img, sixteen, grey=False):
    w, h = img.size
    px = img.load()
    conv = (lambda v: v * 257) if sixteen else (lambda v: v)
    return [[((conv(sum(px[x, y]) // 3),) if grey else tuple(conv(v) for v in px[x, y])) for x in range(w)] for y in range(h)]

w, h = ll.size
open(f"{png}/latlong32_rgb16.png", "wb").write(png_bytes(samples(ll, True), w, h, 16, 2))
open(f"{png}/latlong32_grey16.png", "wb").write(png_bytes(samples(ll, True, grey=True), w, h, 16, 0))
open(f"{png}/latlong32_rgb8_adam7.png", "wb").write(png_bytes(samples(ll, False), w, h, 8, 2, interlace=True))
open(f"{png}/angular24_rgb16_adam7.png", "wb").write(png_bytes(samples(ang, True), 24, 24, 16, 2, interlace=True))
ll.save(f"{png}/latlong32_rgb8.png")
ang.save(f"{png}/angular24_rgb8.png")
ll.convert("L").save(f"{png}/latlong32_grey8.png")
ll.convert("LA").save(f"{png}/latlong32_grey_alpha.png")
ll.convert("RGBA").save(f"{png}/latlong32_rgba8.png")
ll.quantize(16).save(f"{png}/latlong32_palette4.png", bits=4)
ll.quantize(200).save(f"{png}/latlong32_palette8.png")

ll.save(f"{jpg}/latlong32_baseline_420.jpg", quality=85, subsampling=2)
ll.save(f"{jpg}/latlong32_baseline_444.jpg", quality=95, subsampling=0)
ll.save(f"{jpg}/latlong32_progressive.jpg", quality=85, progressive=True)
ang.save(f"{jpg}/angular24_progressive_444.jpg", quality=90, progressive=True, subsampling=0)
ll.convert("L").save(f"{jpg}/latlong32_grey.jpg", quality=85)
ll.save(f"{jpg}/latlong32_restart.jpg", quality=85, restart_marker_blocks=2)
ll.save(f"{jpg}/latlong32_optimized.jpg", quality=75, optimize=True)
PY
ls -l "$corpus"/{hdr,pfm,exr,png,jpeg} | awk '$5 > 65536 { print "seed over 64 KB:", $0; bad=1 } END { exit bad }'
