#!/usr/bin/env bash
# Hand-written kernels against the well-kept crates (issue 16, item 7): the FFT shlight carried
# until commit 659a59a vs rustfft; the symmetric eigen-solver of crates/transfer/src/eigen.rs vs
# nalgebra and faer. Speed on one pinned core, accuracy against a direct DFT / the eigen residual.
# The retired implementation is taken from git history, not kept as a copy. Figures: BENCHMARKS.md,
# "Libraries against hand-written code".
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
git -C "$root" show 659a59a:crates/glossy/src/fft.rs > "$here/src/ours_fft.rs"
cp "$root/crates/transfer/src/eigen.rs" "$here/src/ours_eigen.rs"
cargo build --release --manifest-path "$here/Cargo.toml" >&2
taskset -c 0 "$here/target/release/shlight-libcmp"
