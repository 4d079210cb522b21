//! Per-texel projection of cube and disc maps (vertical and horizontal cross, six faces, angular
//! map, mirror ball) with the texel geometry shared by symmetry and the texel sums vectorized.
//!
//! **Shared geometry.** Every texel of these layouts has the direction `M · c(x, b)`, where
//! `c(x, b)` is the direction of texel `(x, b)` of one *canonical* `n×n` square and `M` a signed
//! permutation of the axes (an orthogonal matrix, det ±1):
//! * cube faces: `c = (s, t, 1)/√(1+s²+t²)` at the texel centre `(s, t)` of the face, and
//!   `CubeFace::dir(s, t) = M (s, t, 1)` (each entry of `dir` is ±s, ±t or ±1); a cross slot
//!   turned by 180° negates `s` and `t` (two more signs). All six faces share one canonical face.
//! * disc maps: the image itself is the canonical square (`M = I`).
//!
//! The canonical square is symmetric under both mirrors: column `x ↔ n−1−x` maps `c` to
//! `Fx c`, `Fx = diag(−1, 1, 1)` (`s → −s`; on a disc `u → −u`), and row `b ↔ n−1−b` to
//! `Fy c`, `Fy = diag(1, −1, 1)` (`t → −t`; `v → −v`), with the same solid angle (the cube's
//! `cube_row_weights` and the disc's exact areas and sliver assignment are mirror-symmetric;
//! tested). The real SH basis is aligned with the axes, so `y_i(F c) = ε_i y_i(c)` with
//! `ε_i = ±1` for either mirror ([`parities`]).
//!
//! So only the right half of the top half of the canonical square is evaluated: for each
//! canonical row `b ≤ n−1−b` and span of right-half columns, a table `g_i(x) = y_i(c) Δω`
//! (and its mirror `ε^x_i g_i(n−1−x)` for the left columns, with the left texels' own
//! weights), which is then applied to the same row of every instance (six faces or the disc),
//! and to its mirrored row `n−1−b`, whose sums are kept apart and multiplied by `ε^y` at the
//! end. An instance's sums are the coefficients of its radiance in the canonical frame `c`;
//! the environment `f(d) = g(Mᵀ d)` has the coefficients `D(M) S` (`ShRotation` of `M`; a
//! reflection `M = −Q` is `D(Q) P S` with `P = (−1)^l`, since `y_l(−c) = (−1)^l y_l(c)`),
//! and a `--rotate R` is folded into `M` as `R M`.
//!
//! **Vectorized sums.** A table row holds each texel's value three times (one per channel),
//! so that `Σ_x L(x)·g_i(x)` is a lane-wise multiply-add of the image row's RGB floats (as
//! f64) with the table, 12 lanes (4 texels × 3 channels) at a time, four functions per pass
//! ([`span_dots`]). Everything is in f64: the result equals the texel-by-texel sum to
//! rounding (the cube and disc layouts are not the place where f32 tables' 1e-8 would do).
//!
//! Work is split into fixed blocks of canonical rows (independent of the thread count), summed
//! in order: bit-for-bit the same result on any number of threads.
use crate::envmap::{cube_centre, cube_row_weights, disc_row_geometry};
use crate::layout::{CubeFace, Layout, HCROSS_SLOTS, VCROSS_SLOTS};
use crate::project::{Mat3, ProjectOptions};
use crate::EnvMap;
use rayon::prelude::*;
use shlight_sh::rotation::ShRotation;
use shlight_sh::{eval_basis, eval_basis_batch_serial, num_coeffs};

/// Texels per table span: the two tables of a span (`n_coeffs × 3·SPAN` f64 each) stay in L1
/// at low lmax.
const SPAN: usize = 64;
/// f64 lanes per step of the sums: 4 texels × 3 channels (three AVX2 registers).
const LANES: usize = 12;
/// Floats of one table row (a multiple of `LANES`).
const STRIDE: usize = 3 * SPAN;
/// Functions per pass of [`span_dots`]: 4 × 3 accumulator registers + 3 of the row = 15 of the
/// 16 AVX2 registers.
const QB: usize = 4;

/// One image region with the canonical geometry: texel `(x, b)` of the canonical square is
/// texel `(x0 + x, y0 + b)` of image `img`, in direction `m · c(x, b)`.
struct Instance {
    img: usize,
    x0: usize,
    y0: usize,
    m: Mat3,
}

/// The matrix `M` with `face.dir(±s, ±t) = M (s, t, 1)ᵀ` (minus signs for a slot turned by 180°).
fn face_matrix(face: CubeFace, rotated_180: bool) -> Mat3 {
    let o = face.dir(0.0, 0.0);
    let (ds, dt) = (face.dir(1.0, 0.0), face.dir(0.0, 1.0));
    let sign = if rotated_180 { -1.0 } else { 1.0 };
    let mut m = [[0.0; 3]; 3];
    for r in 0..3 {
        m[r] = [sign * (ds[r] - o[r]), sign * (dt[r] - o[r]), o[r]];
    }
    m
}

fn instances(map: &EnvMap) -> Option<(usize, Vec<Instance>)> {
    const I: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    Some(match map.layout() {
        Layout::Faces => {
            let n = map.face_size()?;
            (n, CubeFace::ALL.iter().enumerate().map(|(k, &f)| Instance { img: k, x0: 0, y0: 0, m: face_matrix(f, false) }).collect())
        }
        Layout::VCross | Layout::HCross => {
            let n = map.face_size()?;
            let slots = if map.layout() == Layout::HCross { &HCROSS_SLOTS } else { &VCROSS_SLOTS };
            (n, slots.iter().map(|s| Instance { img: 0, x0: s.col * n, y0: s.row * n, m: face_matrix(s.face, s.rotated_180) }).collect())
        }
        Layout::Angular | Layout::MirrorBall => (map.size().0, vec![Instance { img: 0, x0: 0, y0: 0, m: I }]),
        Layout::LatLong => return None,
    })
}

fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn det(m: &Mat3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// `D(M) s` for coefficients `s` (`[i][c]`, 3 channels) of a radiance `g` in the canonical frame:
/// the coefficients of `f(d) = g(Mᵀ d)`. `M` orthogonal; a reflection through `−M`.
fn transform(lmax: usize, m: &Mat3, s: &[f64]) -> Option<Vec<f64>> {
    let (q, parity) = if det(m) < 0.0 { (m.map(|r| r.map(|v| -v)), true) } else { (*m, false) };
    let mut input = s.to_vec();
    if parity {
        for l in (1..=lmax).step_by(2) {
            input[3 * l * l..3 * (l + 1) * (l + 1)].iter_mut().for_each(|v| *v = -*v);
        }
    }
    let rot = ShRotation::from_matrix(lmax, &q).ok()?;
    let mut out = vec![0.0; s.len()];
    rot.apply_slice(lmax, &input, 3, &mut out).ok()?;
    Some(out)
}

/// `ε_i` with `y_i(F d) = ε_i y_i(d)` for the reflection `F` = negate axis `axis`, found from the
/// basis itself at a few directions; `None` if some `y_i` is not even or odd under it (a basis
/// not aligned with the axes).
fn parities(lmax: usize, axis: usize) -> Option<Vec<f64>> {
    let n = num_coeffs(lmax);
    let (mut num, mut den) = (vec![0.0; n], vec![0.0; n]);
    let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
    for d in [[0.31, 0.52, 0.79], [-0.63, 0.21, 0.74], [0.45, -0.86, 0.24], [0.11, 0.33, -0.94], [0.7, 0.7, 0.14]] {
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) as f64;
        let d: [f64; 3] = d.map(|v: f64| v / len.sqrt());
        let mut e = d;
        e[axis] = -e[axis];
        eval_basis(lmax, d, &mut a).ok()?;
        eval_basis(lmax, e, &mut b).ok()?;
        for i in 0..n {
            num[i] += a[i] * b[i];
            den[i] += a[i] * a[i];
        }
    }
    let eps: Vec<f64> = num.iter().zip(&den).map(|(x, y)| x / y).collect();
    eps.iter().all(|e| (e.abs() - 1.0).abs() < 1e-9).then(|| eps.iter().map(|e| e.signum()).collect())
}

/// `acc[q][l] += Σ_c row[c·LANES + l] · tab[q·STRIDE + c·LANES + l]` over `chunks` chunks, for
/// every function `q` (a multiple of `QB` of them), `QB` functions per pass over the row.
#[inline(always)]
fn span_dots_impl<const FMA: bool>(row: &[f64], tab: &[f64], chunks: usize, acc: &mut [[f64; LANES]]) {
    let row = &row[..chunks * LANES];
    for (blk, acc_blk) in acc.chunks_exact_mut(QB).enumerate() {
        let mut a = [[0.0f64; LANES]; QB];
        let tabs: [&[f64]; QB] = std::array::from_fn(|qi| &tab[(blk * QB + qi) * STRIDE..][..chunks * LANES]);
        for (c, r) in row.chunks_exact(LANES).enumerate() {
            for qi in 0..QB {
                let t = &tabs[qi][c * LANES..(c + 1) * LANES];
                for l in 0..LANES {
                    a[qi][l] = if FMA { r[l].mul_add(t[l], a[qi][l]) } else { a[qi][l] + r[l] * t[l] };
                }
            }
        }
        for (o, v) in acc_blk.iter_mut().zip(&a) {
            for l in 0..LANES {
                o[l] += v[l];
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn span_dots_avx2(row: &[f64], tab: &[f64], chunks: usize, acc: &mut [[f64; LANES]]) {
    span_dots_impl::<true>(row, tab, chunks, acc)
}

#[inline]
fn span_dots(fma: bool, row: &[f64], tab: &[f64], chunks: usize, acc: &mut [[f64; LANES]]) {
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: `fma` is true only where the CPU has AVX2 and FMA (checked at run time).
        return unsafe { span_dots_avx2(row, tab, chunks, acc) };
    }
    let _ = fma;
    span_dots_impl::<false>(row, tab, chunks, acc)
}

/// The canonical row `b`: weights of all `n` columns, directions of the right half `x ≥ n/2`.
fn canonical_row(layout: Layout, n: usize, b: usize, dirs: &mut [[f64; 3]], wts: &mut [f64]) {
    match layout {
        Layout::Angular | Layout::MirrorBall => disc_row_geometry(layout, n, b, dirs, wts),
        _ => {
            cube_row_weights(n, b, wts);
            let t = cube_centre(n, b);
            for (x, d) in dirs.iter_mut().enumerate().skip(n / 2) {
                let s = cube_centre(n, x);
                let inv = 1.0 / (1.0 + s * s + t * t).sqrt();
                *d = [s * inv, t * inv, inv];
            }
        }
    }
}

/// Copy `3·len` floats into `buf` as f64, zero up to the end of the last `LANES` chunk; the chunks.
#[inline]
fn load_row(src: &[f32], buf: &mut [f64]) -> usize {
    let k = src.len();
    let chunks = k.div_ceil(LANES);
    for (b, s) in buf.iter_mut().zip(src) {
        *b = *s as f64;
    }
    buf[k..chunks * LANES].fill(0.0);
    chunks
}

/// The projection of a cube or disc map (see the module documentation), or `None` for a layout
/// or basis it does not handle (the caller then sums texel by texel).
pub(crate) fn project(map: &EnvMap, opts: &ProjectOptions) -> Option<Vec<f64>> {
    let lmax = opts.lmax;
    let (n, inst) = instances(map)?;
    let (eps_x, eps_y) = (parities(lmax, 0)?, parities(lmax, 1)?);
    let layout = map.layout();
    let nc = num_coeffs(lmax);
    let npad = nc.div_ceil(QB) * QB;
    let fma = {
        #[cfg(target_arch = "x86_64")]
        {
            crate::envmap::has_avx2_fma()
        }
        #[cfg(not(target_arch = "x86_64"))]
        false
    };
    let n_top = n.div_ceil(2);
    let n_blocks = n_top.min(128);
    let per = n_top.div_ceil(n_blocks);
    let blocks: Vec<(usize, usize)> = (0..n_top).step_by(per).map(|b0| (b0, (b0 + per).min(n_top))).collect();
    let total_rows = crate::project::progress_total(map);
    let n_inst = inst.len();
    // Per block: for each instance and half (0: top rows b, 1: mirrored rows n−1−b) the sums
    // `[i][c]` in the canonical frame.
    let partials: Vec<Vec<f64>> = blocks
        .par_iter()
        .map(|&(b0, b1)| {
            let mut acc = vec![[0.0f64; LANES]; n_inst * 2 * npad];
            if opts.is_cancelled() {
                return vec![0.0; n_inst * 2 * nc * 3];
            }
            let mut dirs = vec![[0.0f64; 3]; n];
            let mut wts = vec![0.0f64; n];
            let mut ybuf = vec![0.0f64; SPAN * nc];
            let mut tab_r = vec![0.0f64; npad * STRIDE];
            let mut tab_l = vec![0.0f64; npad * STRIDE];
            let mut rbuf = vec![0.0f64; STRIDE];
            for b in b0..b1 {
                canonical_row(layout, n, b, &mut dirs, &mut wts);
                let bottom = n - 1 - b;
                // Columns with weight: the right half up to the last texel of weight on either
                // side (all of a cube row; a disc row's chord).
                let mut x_end = n;
                while x_end > n / 2 && wts[x_end - 1] <= 0.0 && wts[n - x_end] <= 0.0 {
                    x_end -= 1;
                }
                let mut x0 = n / 2;
                while x0 < x_end {
                    let x1 = (x0 + SPAN).min(x_end);
                    let len = x1 - x0;
                    eval_basis_batch_serial(lmax, &dirs[x0..x1], &mut ybuf[..len * nc]).expect("lmax checked");
                    // Right: columns x0..x1. Left: their mirrors n−x1 .. min(n−x0, n/2)
                    // (the middle column of an odd n is its own mirror, counted once, on the right).
                    let (lo, hi) = (n - x1, (n - x0).min(n / 2));
                    for i in 0..nc {
                        let tr = &mut tab_r[i * STRIDE..(i + 1) * STRIDE];
                        for j in 0..len {
                            let v = ybuf[j * nc + i] * wts[x0 + j];
                            tr[3 * j..3 * j + 3].fill(v);
                        }
                        tr[3 * len..].fill(0.0);
                        let tl = &mut tab_l[i * STRIDE..(i + 1) * STRIDE];
                        for j in 0..hi - lo {
                            let xl = lo + j;
                            let jr = n - 1 - xl - x0;
                            let v = eps_x[i] * ybuf[jr * nc + i] * wts[xl];
                            tl[3 * j..3 * j + 3].fill(v);
                        }
                        tl[3 * (hi - lo)..].fill(0.0);
                    }
                    for (k, ins) in inst.iter().enumerate() {
                        let im = &map.images()[ins.img];
                        for (h, y) in [(0, b), (1, bottom)] {
                            if h == 1 && bottom == b {
                                continue;
                            }
                            let row = im.row(ins.y0 + y);
                            let a = &mut acc[(2 * k + h) * npad..(2 * k + h + 1) * npad];
                            let chunks = load_row(&row[3 * (ins.x0 + x0)..3 * (ins.x0 + x1)], &mut rbuf);
                            span_dots(fma, &rbuf, &tab_r, chunks, a);
                            if hi > lo {
                                let chunks = load_row(&row[3 * (ins.x0 + lo)..3 * (ins.x0 + hi)], &mut rbuf);
                                span_dots(fma, &rbuf, &tab_l, chunks, a);
                            }
                        }
                    }
                    x0 = x1;
                }
            }
            if let Some(p) = opts.progress {
                p(total_rows * b1 / n_top - total_rows * b0 / n_top);
            }
            // Lanes to channels: lane l is channel l mod 3.
            let mut out = vec![0.0; n_inst * 2 * nc * 3];
            for kh in 0..n_inst * 2 {
                for i in 0..nc {
                    for (l, v) in acc[kh * npad + i].iter().enumerate() {
                        out[(kh * nc + i) * 3 + l % 3] += v;
                    }
                }
            }
            out
        })
        .collect();
    let mut sums = vec![0.0; n_inst * 2 * nc * 3];
    for p in partials {
        for (a, b) in sums.iter_mut().zip(p) {
            *a += b;
        }
    }
    let mut result = vec![0.0; 3 * nc];
    for (k, ins) in inst.iter().enumerate() {
        let top = &sums[2 * k * nc * 3..(2 * k + 1) * nc * 3];
        let bot = &sums[(2 * k + 1) * nc * 3..(2 * k + 2) * nc * 3];
        let s: Vec<f64> = (0..nc * 3).map(|j| top[j] + eps_y[j / 3] * bot[j]).collect();
        let m = match &opts.rotation {
            Some(r) => mat_mul(r, &ins.m),
            None => ins.m,
        };
        let identity = m.iter().enumerate().all(|(i, r)| r.iter().enumerate().all(|(j, v)| *v == if i == j { 1.0 } else { 0.0 }));
        let c = if identity { s } else { transform(lmax, &m, &s)? };
        for (a, b) in result.iter_mut().zip(c) {
            *a += b;
        }
    }
    Some(result)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The mirror symmetry the row tables rely on: a disc map's texel weights (exact areas,
    /// slivers given to their receivers) are the same at `(x, y)`, `(w−1−x, y)` and
    /// `(x, w−1−y)`, to rounding: the exact area of a texel the rim cuts loses ~eps·w² of the
    /// largest weight to cancellation (measured: angular within 1e-12 at every size here, mirror
    /// ball 4.3e-12 at 255 and 6.5e-11 at 1000, i.e. 6.5e-17·w²).
    #[test]
    fn disc_weights_are_mirror_symmetric() {
        for layout in [Layout::Angular, Layout::MirrorBall] {
            for w in [1usize, 2, 3, 7, 16, 33, 96, 255, 256, 1000] {
                let mut rows = vec![vec![0.0; w]; w];
                let mut d = vec![[0.0; 3]; w];
                for (y, r) in rows.iter_mut().enumerate() {
                    disc_row_geometry(layout, w, y, &mut d, r);
                }
                let scale = rows.iter().flatten().fold(0.0f64, |m, v| m.max(*v));
                let mut worst = 0.0f64;
                for y in 0..w {
                    for x in 0..w {
                        let v = rows[y][x];
                        worst = worst.max((v - rows[y][w - 1 - x]).abs()).max((v - rows[w - 1 - y][x]).abs());
                    }
                }
                assert!(worst <= (1e-12 + 2e-16 * (w * w) as f64) * scale, "{layout} {w}: {:e} of the largest weight", worst / scale);
            }
        }
    }
}
