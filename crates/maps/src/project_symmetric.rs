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
//! **Vectorized sums.** A span of an image row is loaded as f64 in planes of 4 texels per
//! channel (`[chunk][channel][4]`), so that `Σ_x L_c(x)·g_i(x)` is a lane-wise multiply-add
//! of 4 texels at a time for each channel, four functions per pass ([`span_dots`]).
//! Everything is in f64: the result equals the texel-by-texel sum to rounding (f32 tables
//! would cost ~1e-8 of the largest coefficient, more than the 1e-9 the per-texel path is
//! tested to).
//!
//! Work is split into fixed blocks of canonical rows (independent of the thread count), summed
//! in order: bit-for-bit the same result on any number of threads.
use crate::envmap::{cube_centre, cube_row_weights, disc_row_geometry_from};
use crate::layout::{CubeFace, Layout, HCROSS_SLOTS, VCROSS_SLOTS};
use crate::project::{Mat3, ProjectOptions};
use crate::EnvMap;
use rayon::prelude::*;
use shlight_sh::rotation::ShRotation;
use shlight_sh::{eval_basis, eval_basis_batch_serial, num_coeffs};

/// The most texels per table span (and the table's size, `n_coeffs × span` f64, at most
/// `TABLE_BYTES`): the tables and the four folded rows stay in L2.
const MAX_SPAN: usize = 1024;
const TABLE_BYTES: usize = 128 << 10;
/// Texels per step of the sums (one AVX2 register of f64 per channel).
const TEX: usize = 4;
/// f64 lanes per step: `TEX` texels × 3 channels, `[channel][texel]`.
const LANES: usize = 3 * TEX;
/// Functions per pass of [`span_dots`]: 4 × 3 accumulator registers = 12 of the 16 AVX2
/// registers (the rows and the table are memory operands).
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
    for d in [[0.31f64, 0.52, 0.79], [-0.63, 0.21, 0.74], [0.45, -0.86, 0.24], [0.11, 0.33, -0.94], [0.7, 0.7, 0.14]] {
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let d = d.map(|v| v / len);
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

/// `acc[q][TEX·ch + l] += Σ_c rows[cls[q]][c·LANES + TEX·ch + l] · tab[q·stride + TEX·c + l]`
/// over `chunks` chunks of `TEX` texels, for every function `q` (a multiple of `QB` of them):
/// function `q` takes the folded row of its parity class `cls[q]` (rows `stride·3` apart).
#[inline(always)]
fn span_dots_impl<const FMA: bool>(rows: &[f64], cls: &[usize], tab: &[f64], stride: usize, chunks: usize, acc: &mut [[f64; LANES]]) {
    for (blk, acc_blk) in acc.chunks_exact_mut(QB).enumerate() {
        let mut a = [[0.0f64; LANES]; QB];
        let tabs: [&[f64]; QB] = std::array::from_fn(|qi| &tab[(blk * QB + qi) * stride..][..chunks * TEX]);
        let rs: [&[f64]; QB] = std::array::from_fn(|qi| &rows[cls[blk * QB + qi] * 3 * stride..][..chunks * LANES]);
        for c in 0..chunks {
            for qi in 0..QB {
                let t = &tabs[qi][c * TEX..(c + 1) * TEX];
                let r = &rs[qi][c * LANES..(c + 1) * LANES];
                for l in 0..LANES {
                    let tl = t[l % TEX];
                    a[qi][l] = if FMA { r[l].mul_add(tl, a[qi][l]) } else { a[qi][l] + r[l] * tl };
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
unsafe fn span_dots_avx2(rows: &[f64], cls: &[usize], tab: &[f64], stride: usize, chunks: usize, acc: &mut [[f64; LANES]]) {
    span_dots_impl::<true>(rows, cls, tab, stride, chunks, acc)
}

#[inline]
fn span_dots(fma: bool, rows: &[f64], cls: &[usize], tab: &[f64], stride: usize, chunks: usize, acc: &mut [[f64; LANES]]) {
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: `fma` is true only where the CPU has AVX2 and FMA (checked at run time).
        return unsafe { span_dots_avx2(rows, cls, tab, stride, chunks, acc) };
    }
    let _ = fma;
    span_dots_impl::<false>(rows, cls, tab, stride, chunks, acc)
}

/// The canonical row `b`: weights and directions of the right half `x ≥ n/2` (a cube row's
/// weights of all `n` columns).
fn canonical_row(layout: Layout, n: usize, b: usize, dirs: &mut [[f64; 3]], wts: &mut [f64]) {
    match layout {
        Layout::Angular | Layout::MirrorBall => disc_row_geometry_from(layout, n, b, n / 2, dirs, wts),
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

/// Load the RGB floats of `src.len() / 3` texels into `buf` as f64 planes, `[chunk][channel]
/// [TEX]`, from texel `off` on (in reverse order when `reversed`: the last texel of `src` first);
/// every other texel of the `chunks` chunks is 0.
#[inline]
fn load_planes(src: &[f32], reversed: bool, off: usize, chunks: usize, buf: &mut [f64]) {
    let buf = &mut buf[..chunks * LANES];
    let len = src.len() / 3;
    // Zero the texels not written: before `off` and after `off + len`.
    for j in (0..off).chain(off + len..chunks * TEX) {
        let base = (j / TEX) * LANES + j % TEX;
        for ch in 0..3 {
            buf[base + TEX * ch] = 0.0;
        }
    }
    for (m, px) in src.chunks_exact(3).enumerate() {
        let j = off + if reversed { len - 1 - m } else { m };
        let base = (j / TEX) * LANES + j % TEX;
        for ch in 0..3 {
            buf[base + TEX * ch] = px[ch] as f64;
        }
    }
}

/// Fold four rows `(a, b, c, d)` = (right top, mirrored left top, right bottom, mirrored left
/// bottom) in place into the sums of the four parity classes `ε_x, ε_y = ±1`:
/// class `(ε_x < 0) + 2 (ε_y < 0)` is `a + ε_x b + ε_y c + ε_x ε_y d`.
#[inline]
fn fold4(f: &mut [f64], stride3: usize, n: usize) {
    let (a, rest) = f.split_at_mut(stride3);
    let (b, rest) = rest.split_at_mut(stride3);
    let (c, d) = rest.split_at_mut(stride3);
    for k in 0..n {
        let (s1, d1) = (a[k] + b[k], a[k] - b[k]);
        let (s2, d2) = (c[k] + d[k], c[k] - d[k]);
        a[k] = s1 + s2;
        b[k] = d1 + d2;
        c[k] = s1 - s2;
        d[k] = d1 - d2;
    }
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
    // The span: tables of at most TABLE_BYTES, at most the right half.
    let span = (TABLE_BYTES / (8 * npad)).clamp(TEX, MAX_SPAN).min(n.div_ceil(2).next_multiple_of(TEX)) / TEX * TEX;
    // Each function's parity class (padding functions: class 0, zero table).
    let cls: Vec<usize> = (0..npad).map(|i| if i < nc { (eps_x[i] < 0.0) as usize + 2 * (eps_y[i] < 0.0) as usize } else { 0 }).collect();
    // Per block: for each instance the sums `[i][c]` in the canonical frame.
    let partials: Vec<Vec<f64>> = blocks
        .par_iter()
        .map(|&(b0, b1)| {
            let mut acc = vec![[0.0f64; LANES]; n_inst * npad];
            if opts.is_cancelled() {
                return vec![0.0; n_inst * nc * 3];
            }
            let mut dirs = vec![[0.0f64; 3]; n];
            let mut wts = vec![0.0f64; n];
            let mut ybuf = vec![0.0f64; span * nc];
            let mut tab = vec![0.0f64; npad * span];
            let mut folds = vec![0.0f64; 4 * 3 * span];
            for b in b0..b1 {
                canonical_row(layout, n, b, &mut dirs, &mut wts);
                let bottom = n - 1 - b;
                // Columns with weight: the right half up to its last texel of weight (all of a
                // cube row; a disc row's chord).
                let mut x_end = n;
                while x_end > n / 2 && wts[x_end - 1] <= 0.0 {
                    x_end -= 1;
                }
                let mut x0 = n / 2;
                while x0 < x_end {
                    let x1 = (x0 + span).min(x_end);
                    let len = x1 - x0;
                    let chunks = len.div_ceil(TEX);
                    eval_basis_batch_serial(lmax, &dirs[x0..x1], &mut ybuf[..len * nc]).expect("lmax checked");
                    for (j, yj) in ybuf[..len * nc].chunks_exact(nc).enumerate() {
                        let wj = wts[x0 + j];
                        for i in 0..nc {
                            tab[i * span + j] = yj[i] * wj;
                        }
                    }
                    for i in 0..nc {
                        tab[i * span + len..(i + 1) * span].fill(0.0);
                    }
                    // The mirrors of columns x0..x1: n−x1 .. min(n−x0, n/2) reversed (the middle
                    // column of an odd n is its own mirror, counted once, on the right), from
                    // entry `off` of the span on.
                    let (lo, hi) = (n - x1, (n - x0).min(n / 2));
                    let off = len - (hi - lo);
                    for (k, ins) in inst.iter().enumerate() {
                        let im = &map.images()[ins.img];
                        let (top, bot) = (im.row(ins.y0 + b), im.row(ins.y0 + bottom));
                        fn seg(row: &[f32], x: usize, a: usize, z: usize) -> &[f32] {
                            &row[3 * (x + a)..3 * (x + z)]
                        }
                        let seg = |row, a, z| seg(row, ins.x0, a, z);
                        let st = 3 * span;
                        load_planes(seg(top, x0, x1), false, 0, chunks, &mut folds[..st]);
                        load_planes(seg(top, lo, hi), true, off, chunks, &mut folds[st..2 * st]);
                        if bottom != b {
                            load_planes(seg(bot, x0, x1), false, 0, chunks, &mut folds[2 * st..3 * st]);
                            load_planes(seg(bot, lo, hi), true, off, chunks, &mut folds[3 * st..4 * st]);
                        } else {
                            folds[2 * st..].fill(0.0);
                        }
                        fold4(&mut folds, st, chunks * LANES);
                        span_dots(fma, &folds, &cls, &tab, span, chunks, &mut acc[k * npad..(k + 1) * npad]);
                    }
                    x0 = x1;
                }
            }
            if let Some(p) = opts.progress {
                p(total_rows * b1 / n_top - total_rows * b0 / n_top);
            }
            // Lanes to channels: lane l is channel l / TEX.
            let mut out = vec![0.0; n_inst * nc * 3];
            for k in 0..n_inst {
                for i in 0..nc {
                    for (l, v) in acc[k * npad + i].iter().enumerate() {
                        out[(k * nc + i) * 3 + l / TEX] += v;
                    }
                }
            }
            out
        })
        .collect();
    let mut sums = vec![0.0; n_inst * nc * 3];
    for p in partials {
        for (a, b) in sums.iter_mut().zip(p) {
            *a += b;
        }
    }
    let mut result = vec![0.0; 3 * nc];
    for (k, ins) in inst.iter().enumerate() {
        let s = sums[k * nc * 3..(k + 1) * nc * 3].to_vec();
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
                    crate::envmap::disc_row_geometry(layout, w, y, &mut d, r);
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
