#!/usr/bin/env bash
# Hand-written kernels against the well-kept crates (issue 16, item 7): the FFT shlight carried
# until commit 659a59a vs rustfft; the symmetric eigen-solver of crates/transfer/src/eigen.rs vs
# nalgebra and faer; the figure labels' 5×7 bitmap font (until 46930de) vs ab_glyph. Speed on one
# pinned core, accuracy against a direct DFT / the eigen residual, the labels' ink and glyphs.
# The retired implementation is taken from git history, not kept as a copy. Figures: BENCHMARKS.md,
# "Libraries against hand-written code".
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
git -C "$root" show 659a59a:crates/glossy/src/fft.rs > "$here/src/ours_fft.rs"
cp "$root/crates/transfer/src/eigen.rs" "$here/src/ours_eigen.rs"
# The labels' fonts: the bitmap font as it was before ab_glyph, and today's; both drawing into the
# bench's own Image, the embedded font read from the render crate.
git -C "$root" show 46930de:crates/render/src/font.rs | sed 's/^use shlight_maps::Image;/use super::image::Image;/' > "$here/src/ours_font_bitmap.rs"
sed -e 's/^use shlight_maps::Image;/use super::image::Image;/' \
    -e 's|include_bytes!("../assets/fonts/label-sans.ttf")|include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../crates/render/assets/fonts/label-sans.ttf"))|' \
    "$root/crates/render/src/font.rs" > "$here/src/ours_font_ab.rs"
cargo build --release --manifest-path "$here/Cargo.toml" >&2
taskset -c 0 "$here/target/release/shlight-libcmp"
