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
//! **Disc geometry.** The quadrant's rows come from [`disc_row`]: inner texels from power series
//! in `ρ = u² + v²` (Chebyshev-economized, [`DiscSeries`]), the texels the rim cuts their exact
//! areas, and the sliver texels' pieces found once per block of rows ([`disc_slivers`]), by the
//! rule of `envmap` (tested equal to the per-texel definitions).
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
use crate::envmap::{cube_centre, cube_row_weights, disc_member, disc_receiver, disc_sliver, REACH};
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
/// registers (the rows and the table are memory operands); 3 where that pads no function
/// ([`functions_per_pass`]).
const QB: usize = 4;

/// The functions per pass of [`span_dots`] for `nc` functions: 3 where 3 divides `nc` and 4
/// does not (lmax 2: 9 functions in 3 passes instead of 12 padded ones), else [`QB`].
fn functions_per_pass(nc: usize) -> usize {
    if !nc.is_multiple_of(QB) && nc.is_multiple_of(3) {
        3
    } else {
        QB
    }
}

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

/// `acc[q][TEX·ch + l] += Σ_c rows[cls[q]][c·LANES + TEX·ch + l] · tab[(c·npad + q)·TEX + l]`
/// over `chunks` chunks of `TEX` texels, for every function `q < npad` (a multiple of `Q`, the
/// functions per pass):
/// function `q` takes the folded row of its parity class `cls[q]` (rows `stride·3` apart).
/// The table is chunk-major (`[chunk][function][TEX]`) so that filling it from the basis rows
/// of the texels writes one contiguous block per chunk.
#[inline(always)]
fn span_dots_impl<const FMA: bool, const Q: usize>(rows: &[f64], cls: &[usize], tab: &[f64], stride: usize, chunks: usize, acc: &mut [[f64; LANES]]) {
    let npad = acc.len();
    let tab = &tab[..chunks * npad * TEX];
    for (blk, acc_blk) in acc.chunks_exact_mut(Q).enumerate() {
        let mut a = [[0.0f64; LANES]; Q];
        let rs: [&[f64]; Q] = std::array::from_fn(|qi| &rows[cls[blk * Q + qi] * 3 * stride..][..chunks * LANES]);
        for c in 0..chunks {
            let tc = &tab[(c * npad + blk * Q) * TEX..][..Q * TEX];
            for qi in 0..Q {
                let t = &tc[qi * TEX..(qi + 1) * TEX];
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
    if acc.len().is_multiple_of(QB) {
        span_dots_impl::<true, QB>(rows, cls, tab, stride, chunks, acc)
    } else {
        span_dots_impl::<true, 3>(rows, cls, tab, stride, chunks, acc)
    }
}

#[inline]
fn span_dots(fma: bool, rows: &[f64], cls: &[usize], tab: &[f64], stride: usize, chunks: usize, acc: &mut [[f64; LANES]]) {
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: `fma` is true only where the CPU has AVX2 and FMA (checked at run time).
        return unsafe { span_dots_avx2(rows, cls, tab, stride, chunks, acc) };
    }
    let _ = fma;
    if acc.len().is_multiple_of(QB) {
        span_dots_impl::<false, QB>(rows, cls, tab, stride, chunks, acc)
    } else {
        span_dots_impl::<false, 3>(rows, cls, tab, stride, chunks, acc)
    }
}

/// Terms of the disc maps' power series in `ρ = u² + v²` ([`DiscSeries`]).
const SERIES_TERMS: usize = 11;

/// Power series in `ρ = r² ∈ [0, 1]` of the angular map's geometry, `θ = π r`:
/// `sinc(ρ) = sin(πr)/r` and `cos(ρ) = cos(πr)` (the direction is `(u·sinc, v·sinc, cos)`), and
/// the Jacobian `jac(ρ) = π sin(πr)/r` (`dω = jac du dv`).
///
/// Each is the Taylor series to degree 24 (remainder < 1e-30) economized to degree 10 on
/// `[0, 1]`: from the top down, `a_k ρ^k` is replaced by `a_k (ρ^k − T*_k(ρ)/2^(2k−1))`
/// (`T*_k(ρ) = T_k(2ρ−1)`, the shifted Chebyshev polynomial, leading coefficient 2^(2k−1), at
/// most 1 in size on `[0, 1]`), a polynomial of degree k−1, at an error of at most
/// `|a_k|/2^(2k−1)`. The errors dropped from degree 24 to 10 sum to 4.6e-18 (sinc), 3.3e-17
/// (cos), 1.4e-17 (jac) (bounds printed by an mpmath script of the same steps; the test
/// `disc_series_equal_sin_and_cos` checks 2e-16 against `sin`/`cos`), below the rounding
/// of the f64 sums: 11 terms where the plain Taylor series needs 17 for the same accuracy.
struct DiscSeries {
    sinc: [f64; SERIES_TERMS],
    cos: [f64; SERIES_TERMS],
    jac: [f64; SERIES_TERMS],
}

impl DiscSeries {
    fn get() -> &'static Self {
        static SERIES: std::sync::OnceLock<DiscSeries> = std::sync::OnceLock::new();
        SERIES.get_or_init(|| {
            const DEG: usize = 24;
            let taylor = |odd: bool, scale: f64| -> [f64; DEG + 1] {
                // (−1)^k π^(2k+o) / (2k+o)!, o = 1 (sinc) or 0 (cos), times `scale`.
                std::array::from_fn(|k| {
                    let o = odd as usize;
                    let mut v = scale * if k % 2 == 0 { 1.0 } else { -1.0 };
                    for q in 1..=2 * k + o {
                        v *= std::f64::consts::PI / q as f64;
                    }
                    v
                })
            };
            let pi = std::f64::consts::PI;
            DiscSeries {
                sinc: economize(taylor(true, 1.0)),
                cos: economize(taylor(false, 1.0)),
                jac: economize(taylor(true, pi)),
            }
        })
    }
}

/// The monomial coefficients (in ρ) of `T*_k(ρ) = T_k(2ρ − 1)`, by
/// `T*_(k+1) = 2 (2ρ − 1) T*_k − T*_(k−1)`.
fn shifted_chebyshev(k: usize) -> Vec<f64> {
    let (mut prev, mut cur) = (vec![1.0], vec![-1.0, 2.0]);
    if k == 0 {
        return prev;
    }
    for _ in 1..k {
        let mut next = vec![0.0; cur.len() + 1];
        for (i, &c) in cur.iter().enumerate() {
            next[i] -= 2.0 * c;
            next[i + 1] += 4.0 * c;
        }
        for (i, &c) in prev.iter().enumerate() {
            next[i] -= c;
        }
        (prev, cur) = (cur, next);
    }
    cur
}

/// Chebyshev economization of a polynomial on `[0, 1]` to `SERIES_TERMS` terms (see
/// [`DiscSeries`]).
fn economize<const N: usize>(mut c: [f64; N]) -> [f64; SERIES_TERMS] {
    for k in (SERIES_TERMS..N).rev() {
        let t = shifted_chebyshev(k);
        let f = c[k] / t[k];
        for (ci, ti) in c.iter_mut().zip(&t) {
            *ci -= f * ti;
        }
        c[k] = 0.0;
    }
    std::array::from_fn(|i| c[i])
}

#[inline(always)]
fn horner<const FMA: bool>(c: &[f64; SERIES_TERMS], x: f64) -> f64 {
    let mut s = 0.0f64;
    for &ck in c.iter().rev() {
        s = if FMA { s.mul_add(x, ck) } else { s * x + ck };
    }
    s
}

/// The last member column of row `i` of a `w×w` disc map (its members are the columns
/// `w−1−last ..= last`, centres inside the disc), or `None` for a row without members.
fn last_member(w: usize, i: usize) -> Option<usize> {
    let half = w as f64 / 2.0;
    let v = (half - i as f64 - 0.5) / half;
    if v * v > 1.0 {
        return None;
    }
    // Estimate from the chord, then settle with the exact test.
    let mut j = ((((1.0 - v * v).sqrt() * half + half - 0.5).floor()).max(0.0) as usize).min(w - 1);
    while j + 1 < w && disc_member(w, i, j + 1) {
        j += 1;
    }
    while !disc_member(w, i, j) {
        if 2 * j < w {
            return None;
        }
        j -= 1;
    }
    Some(j)
}

/// The exact solid angle of (texel ∩ disc) of a disc layout, for the texels the rim cuts.
fn disc_area(layout: Layout, w: usize, i: usize, j: usize) -> f64 {
    if layout == Layout::Angular {
        let (u0, u1, v0, v1) = crate::solid_angle::disc_texel_rect(w, i, j);
        angular_cut_area(u0, u1, v0, v1)
    } else {
        crate::solid_angle::mirrorball_texel(w, i, j)
    }
}

/// `solid_angle::angular_rect` (the solid angle of `[u0,u1]×[v0,v1] ∩ disc` of an angular map)
/// for a rectangle the rim cuts, without its sines and cosines. The same ray integral
/// `∫∫ π sin(πr)/r dA = ∫ dφ [H(r_out) − H(r_in)]`, `H = 1 − cos(π min(r, 1))`, split at the same
/// break points (corners, the circle's crossings of the edges) with 8 Gauss–Legendre nodes a
/// piece, but the rays are parametrized by `s = tan(φ − φ_c)` about the centre's direction `c`
/// (`dφ = ds/(1 + s²)`): the ray of `s` runs along `p(s) = c + s·c⊥`, `|p|² = |c|²(1 + s²)`, a
/// point `P` has `s = (P·c⊥)/(P·c)`, the slab test gives `t_in, t_out` along `p`, and
/// `H = 1 − cos(ρ)` of `ρ = r² = t²|p|²` from [`DiscSeries`]: no `atan2`, `sin_cos` or `cos`.
/// Tested equal to `angular_rect` on every rim texel of several sizes.
fn angular_cut_area(u0: f64, u1: f64, v0: f64, v1: f64) -> f64 {
    let near = |a: f64, b: f64| if a > 0.0 { a } else if b < 0.0 { -b } else { 0.0 };
    let (nu, nv) = (near(u0, u1), near(v0, v1));
    let (fu, fv) = (u0.abs().max(u1.abs()), v0.abs().max(v1.abs()));
    if nu * nu + nv * nv >= 1.0 {
        return 0.0;
    }
    if fu * fu + fv * fv <= 1.0 {
        return crate::solid_angle::angular_rect(u0, u1, v0, v1);
    }
    // One quadrant at a time (as `angular_rect`): each piece spans less than π/2.
    if u0 < 0.0 && u1 > 0.0 {
        return angular_cut_area(u0, 0.0, v0, v1) + angular_cut_area(0.0, u1, v0, v1);
    }
    if v0 < 0.0 && v1 > 0.0 {
        return angular_cut_area(u0, u1, v0, 0.0) + angular_cut_area(u0, u1, 0.0, v1);
    }
    #[allow(clippy::excessive_precision)]
    const GL8: [(f64, f64); 4] = [
        (0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
        (0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
        (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
        (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    ];
    let cos = &DiscSeries::get().cos;
    // H(r_out) − H(r_in) = cos(ρ_in) − cos(ρ_out) (series in ρ = r², ρ ≤ 1) as the divided
    // difference `(a − b) Q`, `Q = (cos(a) − cos(b))/(a − b)` by Horner's scheme for both ends,
    // `Q_k = a Q_(k+1) + P_(k+1)(b)` (`P` the partial Horner sums at `b`): no cancellation of
    // the two values near 2 where the rays leave the disc.
    let dh = |a: f64, b: f64| {
        let (mut pb, mut q) = (0.0f64, 0.0f64);
        for &ck in cos.iter().rev() {
            q = q * a + pb;
            pb = pb * b + ck;
        }
        (a - b) * q
    };
    let c = [0.5 * (u0 + u1), 0.5 * (v0 + v1)];
    let e = [-c[1], c[0]];
    let cc = c[0] * c[0] + c[1] * c[1];
    let tan_of = |u: f64, v: f64| (u * e[0] + v * e[1]) / (u * c[0] + v * c[1]);
    let mut cuts = [0.0f64; 12];
    let mut k = 0;
    for (u, v) in [(u0, v0), (u1, v0), (u0, v1), (u1, v1)] {
        cuts[k] = tan_of(u, v);
        k += 1;
    }
    for u in [u0, u1] {
        if u.abs() < 1.0 {
            let v = (1.0 - u * u).sqrt();
            for vv in [v, -v] {
                if vv >= v0 && vv <= v1 {
                    cuts[k] = tan_of(u, vv);
                    k += 1;
                }
            }
        }
    }
    for v in [v0, v1] {
        if v.abs() < 1.0 {
            let u = (1.0 - v * v).sqrt();
            for uu in [u, -u] {
                if uu >= u0 && uu <= u1 {
                    cuts[k] = tan_of(uu, v);
                    k += 1;
                }
            }
        }
    }
    let cuts = &mut cuts[..k];
    cuts.sort_by(f64::total_cmp);
    let mut total = 0.0;
    for seg in cuts.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        if b - a < 1e-15 {
            continue;
        }
        let (m, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = 0.0;
        for (x, wt) in GL8.iter().flat_map(|&(x, w)| [(-x, w), (x, w)]) {
            let s = m + half * x;
            let p = [c[0] + s * e[0], c[1] + s * e[1]];
            let p2 = cc * (1.0 + s * s);
            // Slab intersection of the ray t·p (t ≥ 0) with the rectangle.
            let (mut tin, mut tout) = (0.0f64, f64::INFINITY);
            for (d, lo, hi) in [(p[0], u0, u1), (p[1], v0, v1)] {
                if d.abs() < 1e-300 {
                    if lo > 0.0 || hi < 0.0 {
                        tout = -1.0;
                    }
                    continue;
                }
                let (ta, tb) = (lo / d, hi / d);
                tin = tin.max(ta.min(tb));
                tout = tout.min(ta.max(tb));
            }
            if tout > tin {
                let (rho_in, rho_out) = (tin * tin * p2, tout * tout * p2);
                let d = if rho_out <= 1.0 { (tin - tout) * (tin + tout) * p2 } else { rho_in - 1.0 };
                let (a, b) = (rho_in.min(1.0), rho_out.min(1.0));
                // dh(a, b) with a − b taken from the t's (exact to rounding).
                let dq = if a == b { 0.0 } else { dh(a, b) / (a - b) * d };
                sum += wt * dq / (1.0 + s * s);
            }
        }
        total += sum * half;
    }
    total
}

/// The pieces of disc that the sliver texels of rows `b0 − REACH .. b1 + REACH` give to
/// receivers in rows `b0..b1`, columns `≥ w/2`: `(row, column, solid angle)`, each sliver's
/// exact area computed once. A row's slivers lie just outside its member columns (or around
/// the centre column in a row without members).
fn disc_slivers(layout: Layout, w: usize, b0: usize, b1: usize) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for i in b0.saturating_sub(REACH)..(b1 + REACH).min(w) {
        let (right, left) = match last_member(w, i) {
            Some(j) => (j + 1, (w - 1 - j).checked_sub(1)),
            None => (w / 2, (w / 2).checked_sub(1)),
        };
        let mut visit = |j: usize| {
            if !disc_sliver(w, i, j) {
                return false;
            }
            let (ri, rj) = disc_receiver(w, i, j);
            if (b0..b1).contains(&ri) && rj >= w / 2 {
                out.push((ri, rj, disc_area(layout, w, i, j)));
            }
            true
        };
        let mut j = right;
        while j < w && visit(j) {
            j += 1;
        }
        if let Some(mut j) = left {
            while visit(j) && j > 0 {
                j -= 1;
            }
        }
    }
    out
}

/// Weights and directions of the columns `w/2 ..` of disc row `y` inside the disc, before the
/// rim: the angular map's exact integral of the series Jacobian over each texel (the
/// antiderivative `F(u) = Σ_m b_m u^(2m+1)` of `∫_{v0}^{v1} jac(u² + v²) dv`, from the moments
/// `V_n = ∫ v^(2n) dv`: `b_m = Σ_n jac_(m+n) C(m+n, m) V_n / (2m+1)`, at the column edges),
/// directions from the series; the mirror ball's `4 du dv` (equal-area) and `(u s, v s, 1 − 2ρ)`,
/// `s = 2 √(1 − ρ)`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn disc_row_interior<const FMA: bool>(angular: bool, w: usize, y: usize, x_end: usize, edges: &mut [f64], dirs: &mut [[f64; 3]], wts: &mut [f64]) {
    let half = w as f64 / 2.0;
    let (_, _, v0, v1) = crate::solid_angle::disc_texel_rect(w, y, 0);
    let du = 2.0 / w as f64;
    let v = (half - y as f64 - 0.5) / half;
    let x_from = w / 2;
    if angular {
        const K: usize = SERIES_TERMS;
        let series = DiscSeries::get();
        let mut vn = [0.0; K];
        let (mut p0, mut p1) = (v0, v1);
        for (n, o) in vn.iter_mut().enumerate() {
            *o = (p1 - p0) / (2 * n + 1) as f64;
            p0 *= v0 * v0;
            p1 *= v1 * v1;
        }
        let mut bm = [0.0; K];
        for (m, o) in bm.iter_mut().enumerate() {
            let mut binom = 1.0;
            let mut acc = 0.0;
            for (n, &v) in vn.iter().enumerate().take(K - m) {
                acc += series.jac[m + n] * binom * v;
                binom = binom * (m + n + 1) as f64 / (n + 1) as f64;
            }
            *o = acc / (2 * m + 1) as f64;
        }
        let edges = &mut edges[..x_end + 1 - x_from];
        for (k, e) in edges.iter_mut().enumerate() {
            let u = -1.0 + (x_from + k) as f64 * du;
            *e = u * horner::<FMA>(&bm, u * u);
        }
        for (o, e) in wts[x_from..x_end].iter_mut().zip(edges.windows(2)) {
            *o = e[1] - e[0];
        }
        for (x, d) in dirs[x_from..x_end].iter_mut().enumerate() {
            let u = ((x_from + x) as f64 + 0.5 - half) / half;
            let rho = u * u + v * v;
            let s = horner::<FMA>(&series.sinc, rho);
            *d = [u * s, v * s, horner::<FMA>(&series.cos, rho)];
        }
    } else {
        let wt = 4.0 * du * (v1 - v0);
        for (x, (o, d)) in wts[x_from..x_end].iter_mut().zip(&mut dirs[x_from..x_end]).enumerate() {
            let u = ((x_from + x) as f64 + 0.5 - half) / half;
            let rho = u * u + v * v;
            let s = 2.0 * (1.0 - rho).max(0.0).sqrt();
            *o = wt;
            *d = [u * s, v * s, 1.0 - 2.0 * rho];
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn disc_row_interior_avx2(angular: bool, w: usize, y: usize, x_end: usize, edges: &mut [f64], dirs: &mut [[f64; 3]], wts: &mut [f64]) {
    disc_row_interior::<true>(angular, w, y, x_end, edges, dirs, wts)
}

/// Directions and weights of the columns `w/2 .. x_end` of row `y` of a `w×w` disc map (those
/// of `envmap::disc_row_geometry`, to rounding), with `x_end` returned: one past the row's last
/// member (the columns after it have no weight). The interior from [`disc_row_interior`], the
/// member texels the rim cuts their exact area, plus the `slivers` received in this row (from
/// [`disc_slivers`]).
#[allow(clippy::too_many_arguments)]
fn disc_row(layout: Layout, fma: bool, w: usize, y: usize, slivers: &[(usize, usize, f64)], edges: &mut [f64], dirs: &mut [[f64; 3]], wts: &mut [f64]) -> usize {
    let Some(last) = last_member(w, y) else { return w / 2 };
    let x_end = last + 1;
    let angular = layout == Layout::Angular;
    #[cfg(target_arch = "x86_64")]
    if fma {
        // SAFETY: `fma` is true only where the CPU has AVX2 and FMA (checked at run time).
        unsafe { disc_row_interior_avx2(angular, w, y, x_end, edges, dirs, wts) };
    } else {
        disc_row_interior::<false>(angular, w, y, x_end, edges, dirs, wts);
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = fma;
        disc_row_interior::<false>(angular, w, y, x_end, edges, dirs, wts);
    }
    // Members the rim cuts (their farthest corner outside): from the last member inward.
    let (_, _, v0, v1) = crate::solid_angle::disc_texel_rect(w, y, 0);
    let fv = v0.abs().max(v1.abs());
    for x in (w / 2..x_end).rev() {
        let (u0, u1, _, _) = crate::solid_angle::disc_texel_rect(w, y, x);
        let fu = u0.abs().max(u1.abs());
        if fu * fu + fv * fv <= 1.0 {
            break;
        }
        wts[x] = disc_area(layout, w, y, x);
    }
    for &(_, x, a) in slivers.iter().filter(|s| s.0 == y) {
        wts[x] += a;
    }
    x_end
}

/// `D(s) = atan2(s (t1 r0 − t0 r1), r0 r1 + s² t0 t1)`, `r_i = √(1+s²+t_i²)`, at the column
/// edges `s_k = k h − 1`, `k = 0 ..= n/2`, of the row `[t0, t1]` of an `n×n` face (`n ≥ 16`),
/// into `d`: `envmap::cube_row_weights`' edge function (a texel's solid angle is
/// `D(s1) − D(s0)`), in a plain loop that vectorizes (its arc tangent by the same series
/// `Σ (−1)^k z^(2k+1)/(2k+1)` to k = 10, |z| ≤ 2/n ≤ 1/8; the next term is below 1e-19 of z).
#[inline(always)]
fn cube_edges<const FMA: bool>(n: usize, t0: f64, t1: f64, d: &mut [f64]) {
    let h = 2.0 / n as f64;
    const ATAN: [f64; 11] = {
        let mut c = [0.0; 11];
        let mut k = 0;
        while k < 11 {
            c[k] = if k % 2 == 0 { 1.0 } else { -1.0 } / (2 * k + 1) as f64;
            k += 1;
        }
        c
    };
    for (k, o) in d.iter_mut().enumerate() {
        let s = k as f64 * h - 1.0;
        let (r0, r1) = ((1.0 + s * s + t0 * t0).sqrt(), (1.0 + s * s + t1 * t1).sqrt());
        let z = s * (t1 * r0 - t0 * r1) / (r0 * r1 + s * s * t0 * t1);
        let z2 = z * z;
        let mut p = 0.0f64;
        for &c in ATAN.iter().rev() {
            p = if FMA { p.mul_add(z2, c) } else { p * z2 + c };
        }
        *o = z * p;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn cube_edges_avx2(n: usize, t0: f64, t1: f64, d: &mut [f64]) {
    cube_edges::<true>(n, t0, t1, d)
}

/// The canonical row `b` of a cube face: the weights (`envmap::cube_row_weights`, to rounding)
/// and directions of the right half `x ≥ n/2`; `edges` holds `n/2 + 1` values.
fn cube_row(fma: bool, n: usize, b: usize, edges: &mut [f64], dirs: &mut [[f64; 3]], wts: &mut [f64]) {
    if n < 16 {
        cube_row_weights(n, b, wts);
    } else {
        let h = 2.0 / n as f64;
        let t0 = b as f64 * h - 1.0;
        let edges = &mut edges[..n / 2 + 1];
        #[cfg(target_arch = "x86_64")]
        if fma {
            // SAFETY: `fma` is true only where the CPU has AVX2 and FMA (checked at run time).
            unsafe { cube_edges_avx2(n, t0, t0 + h, edges) };
        } else {
            cube_edges::<false>(n, t0, t0 + h, edges);
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            let _ = fma;
            cube_edges::<false>(n, t0, t0 + h, edges);
        }
        // D is odd in s and edge n−k is at −s_k (as in `cube_row_weights`).
        let edge = |k: usize| if 2 * k <= n { edges[k] } else { -edges[n - k] };
        for (x, o) in wts.iter_mut().enumerate().skip(n / 2) {
            *o = edge(x + 1) - edge(x);
        }
    }
    let t = cube_centre(n, b);
    for (x, d) in dirs.iter_mut().enumerate().skip(n / 2) {
        let s = cube_centre(n, x);
        let inv = 1.0 / (1.0 + s * s + t * t).sqrt();
        *d = [s * inv, t * inv, inv];
    }
}

/// The chunk-major table (see [`span_dots`]) of a span: `tab[(c·npad + i)·TEX + l] =
/// y_i(texel 4c+l) · w(texel 4c+l)` from the basis rows `ybuf` (`[texel][i]`, `nc` a texel) and
/// the weights `wts` of the span's texels; 0 for the padding functions `nc..npad` and the lanes
/// past the last texel.
fn fill_table(ybuf: &[f64], wts: &[f64], nc: usize, npad: usize, tab: &mut [f64]) {
    let len = wts.len();
    for (c, t) in tab.chunks_exact_mut(npad * TEX).enumerate() {
        let j0 = c * TEX;
        if j0 + TEX <= len {
            // A full chunk: four basis rows, transposed four values at a time.
            let y: [&[f64]; TEX] = std::array::from_fn(|l| &ybuf[(j0 + l) * nc..(j0 + l + 1) * nc]);
            let w: [f64; TEX] = std::array::from_fn(|l| wts[j0 + l]);
            for (i, ti) in t[..nc * TEX].chunks_exact_mut(TEX).enumerate() {
                for l in 0..TEX {
                    ti[l] = y[l][i] * w[l];
                }
            }
        } else {
            t[..nc * TEX].fill(0.0);
            for j in j0..len {
                for i in 0..nc {
                    t[i * TEX + j - j0] = ybuf[j * nc + i] * wts[j];
                }
            }
        }
        t[nc * TEX..].fill(0.0);
    }
}

/// The four rows of one instance's canonical row pair: `top` and `bot` (`None` for the middle
/// row of an odd size, its own mirror) are image rows from the instance's first column on.
struct RowPair<'a> {
    top: &'a [f32],
    bot: Option<&'a [f32]>,
}

/// The fold of one chunk's four mirror images (texel by texel, each channel): `a` (right top),
/// `b` (its mirror, left top), `c` (right bottom), `d` (left bottom) become the sums of the four
/// parity classes `ε_x, ε_y = ±1`: class `(ε_x < 0) + 2 (ε_y < 0)` is `a + ε_x b + ε_y c + ε_x ε_y d`,
/// as `(a+b) ± (c+d)` and `(a−b) ± (c−d)` (the same operations in every path below, so that
/// the vector and scalar paths give the same bits).
#[inline(always)]
fn fold(a: f64, b: f64, c: f64, d: f64) -> [f64; 4] {
    let (s1, d1) = (a + b, a - b);
    let (s2, d2) = (c + d, c - d);
    [s1 + s2, d1 + d2, s1 - s2, d1 - d2]
}

/// Texel `x` (a column of the canonical square) of `row` as f64 RGB.
#[inline(always)]
fn rgb(row: &[f32], x: usize) -> [f64; 3] {
    let p = &row[3 * x..3 * x + 3];
    [p[0] as f64, p[1] as f64, p[2] as f64]
}

/// Chunk `c` of a span (columns `x0 + 4c ..`, `len` texels, mirrors from entry `off` on) loaded
/// and folded texel by texel into `folds` (four class rows `st` apart, `[chunk][channel][TEX]`):
/// the portable path, and the vector path's partial chunks.
#[allow(clippy::too_many_arguments)]
fn load_fold_chunk_scalar(rows: &RowPair, n: usize, x0: usize, len: usize, off: usize, c: usize, folds: &mut [f64], st: usize) {
    for l in 0..TEX {
        let j = c * TEX + l;
        let zero = [0.0; 3];
        let (a, b, cc, d) = if j < len {
            let x = x0 + j;
            let m = n - 1 - x;
            let mirrored = j >= off;
            let a = rgb(rows.top, x);
            let b = if mirrored { rgb(rows.top, m) } else { zero };
            let (cc, d) = match rows.bot {
                Some(bot) => (rgb(bot, x), if mirrored { rgb(bot, m) } else { zero }),
                None => (zero, zero),
            };
            (a, b, cc, d)
        } else {
            (zero, zero, zero, zero)
        };
        for ch in 0..3 {
            let f = fold(a[ch], b[ch], cc[ch], d[ch]);
            for (k, v) in f.iter().enumerate() {
                folds[k * st + c * LANES + TEX * ch + l] = *v;
            }
        }
    }
}

/// Four texels (12 floats, RGB interleaved) at `p` as three f64 planes `[R; 4], [G; 4], [B; 4]`,
/// in reverse texel order when `REV` (the texel at `p` last).
///
/// With `v0 = [R0 G0 B0 R1]`, `v1 = [G1 B1 R2 G2]`, `v2 = [B2 R3 G3 B3]`, each channel is first
/// gathered as the pairs `[X0 X0 X1 X1]`, `[X2 X2 X3 X3]` (one `shufps` each), then the pairs'
/// lanes 0 and 2 in either order.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn planes4<const REV: bool>(p: *const f32) -> [std::arch::x86_64::__m256d; 3] {
    use std::arch::x86_64::*;
    // _MM_SHUFFLE(z, y, x, w): [a[w], a[x], b[y], b[z]].
    const fn sh(w: i32, x: i32, y: i32, z: i32) -> i32 {
        (z << 6) | (y << 4) | (x << 2) | w
    }
    let v0 = _mm_loadu_ps(p);
    let v1 = _mm_loadu_ps(p.add(4));
    let v2 = _mm_loadu_ps(p.add(8));
    let r01 = _mm_shuffle_ps::<{ sh(0, 0, 3, 3) }>(v0, v0);
    let r23 = _mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(v1, v2);
    let g01 = _mm_shuffle_ps::<{ sh(1, 1, 0, 0) }>(v0, v1);
    let g23 = _mm_shuffle_ps::<{ sh(3, 3, 2, 2) }>(v1, v2);
    let b01 = _mm_shuffle_ps::<{ sh(2, 2, 1, 1) }>(v0, v1);
    let b23 = _mm_shuffle_ps::<{ sh(0, 0, 3, 3) }>(v2, v2);
    let pick = |lo: __m128, hi: __m128| {
        if REV {
            _mm_shuffle_ps::<{ sh(2, 0, 2, 0) }>(hi, lo)
        } else {
            _mm_shuffle_ps::<{ sh(0, 2, 0, 2) }>(lo, hi)
        }
    };
    [_mm256_cvtps_pd(pick(r01, r23)), _mm256_cvtps_pd(pick(g01, g23)), _mm256_cvtps_pd(pick(b01, b23))]
}

/// [`load_fold_chunk_scalar`] for every chunk of a span, full chunks four texels at a time
/// (AVX2: [`planes4`], the fold on f64 vectors).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn load_fold_avx2(rows: &RowPair, n: usize, x0: usize, len: usize, off: usize, chunks: usize, folds: &mut [f64], st: usize) {
    use std::arch::x86_64::*;
    assert!(folds.len() >= 3 * st + chunks * LANES && x0 + len <= n && rows.top.len() >= 3 * n);
    assert!(rows.bot.is_none_or(|b| b.len() >= 3 * n));
    let out = folds.as_mut_ptr();
    for c in 0..chunks {
        let j0 = c * TEX;
        if j0 < off || j0 + TEX > len {
            load_fold_chunk_scalar(rows, n, x0, len, off, c, folds, st);
            continue;
        }
        // Columns x0+j0 .. x0+j0+3 and their mirrors n−4−x0−j0 .. n−1−x0−j0 (all < n).
        let (x, m) = (x0 + j0, n - TEX - x0 - j0);
        // SAFETY: `x + 4 ≤ x0 + len ≤ n` and `m + 4 ≤ n`, rows hold `3n` floats (asserted), and
        // the class rows' lanes `k·st + c·LANES .. + LANES` lie in `folds` (asserted).
        let a = planes4::<false>(rows.top.as_ptr().add(3 * x));
        let b = planes4::<true>(rows.top.as_ptr().add(3 * m));
        let (cc, d) = match rows.bot {
            Some(bot) => (planes4::<false>(bot.as_ptr().add(3 * x)), planes4::<true>(bot.as_ptr().add(3 * m))),
            None => ([_mm256_setzero_pd(); 3], [_mm256_setzero_pd(); 3]),
        };
        for ch in 0..3 {
            let (s1, d1) = (_mm256_add_pd(a[ch], b[ch]), _mm256_sub_pd(a[ch], b[ch]));
            let (s2, d2) = (_mm256_add_pd(cc[ch], d[ch]), _mm256_sub_pd(cc[ch], d[ch]));
            let o = out.add(c * LANES + TEX * ch);
            _mm256_storeu_pd(o, _mm256_add_pd(s1, s2));
            _mm256_storeu_pd(o.add(st), _mm256_add_pd(d1, d2));
            _mm256_storeu_pd(o.add(2 * st), _mm256_sub_pd(s1, s2));
            _mm256_storeu_pd(o.add(3 * st), _mm256_sub_pd(d1, d2));
        }
    }
}

/// The folded class rows of one span (see [`load_fold_chunk_scalar`]), vectorized where the CPU
/// has AVX2.
#[allow(clippy::too_many_arguments)]
fn load_fold(simd: bool, rows: &RowPair, n: usize, x0: usize, len: usize, off: usize, chunks: usize, folds: &mut [f64], st: usize) {
    #[cfg(target_arch = "x86_64")]
    if simd {
        // SAFETY: `simd` is true only where the CPU has AVX2 (checked at run time).
        return unsafe { load_fold_avx2(rows, n, x0, len, off, chunks, folds, st) };
    }
    let _ = simd;
    for c in 0..chunks {
        load_fold_chunk_scalar(rows, n, x0, len, off, c, folds, st);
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
    let q = functions_per_pass(nc);
    let npad = nc.div_ceil(q) * q;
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
            let disc = matches!(layout, Layout::Angular | Layout::MirrorBall);
            let slivers = if disc { disc_slivers(layout, n, b0, b1) } else { Vec::new() };
            let mut edges = vec![0.0f64; n + 1];
            for b in b0..b1 {
                let bottom = n - 1 - b;
                // Columns with weight: the right half up to its last texel of weight (all of a
                // cube row; a disc row's members).
                let x_end = if disc {
                    disc_row(layout, fma, n, b, &slivers, &mut edges, &mut dirs, &mut wts)
                } else {
                    cube_row(fma, n, b, &mut edges, &mut dirs, &mut wts);
                    n
                };
                let mut x0 = n / 2;
                while x0 < x_end {
                    let x1 = (x0 + span).min(x_end);
                    let len = x1 - x0;
                    let chunks = len.div_ceil(TEX);
                    eval_basis_batch_serial(lmax, &dirs[x0..x1], &mut ybuf[..len * nc]).expect("lmax checked");
                    // Chunk-major table: texel j, function i at ((j / TEX)·npad + i)·TEX + j % TEX;
                    // the texels past `len` of the last chunk and the padding functions are 0.
                    fill_table(&ybuf[..len * nc], &wts[x0..x1], nc, npad, &mut tab[..chunks * npad * TEX]);
                    // The mirrors of columns x0..x1: n−x1 .. min(n−x0, n/2) reversed (the middle
                    // column of an odd n is its own mirror, counted once, on the right), from
                    // entry `off` of the span on.
                    let (lo, hi) = (n - x1, (n - x0).min(n / 2));
                    let off = len - (hi - lo);
                    for (k, ins) in inst.iter().enumerate() {
                        let im = &map.images()[ins.img];
                        let cols = 3 * ins.x0..3 * (ins.x0 + n);
                        let rows = RowPair { top: &im.row(ins.y0 + b)[cols.clone()], bot: (bottom != b).then(|| &im.row(ins.y0 + bottom)[cols]) };
                        load_fold(fma, &rows, n, x0, len, off, chunks, &mut folds, 3 * span);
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

    /// The economized series against `sin` and `cos` themselves on `[0, 1]` (absolute, the
    /// values are at most π and π²).
    #[test]
    fn disc_series_equal_sin_and_cos() {
        let s = DiscSeries::get();
        let pi = std::f64::consts::PI;
        let mut worst = [0.0f64; 3];
        for k in 0..=4000 {
            let rho = k as f64 / 4000.0;
            let r = rho.sqrt();
            let sinc = if r == 0.0 { pi } else { (pi * r).sin() / r };
            let errs = [horner::<false>(&s.sinc, rho) - sinc, horner::<false>(&s.cos, rho) - (pi * r).cos(), horner::<false>(&s.jac, rho) - pi * sinc];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e.abs());
            }
        }
        assert!(worst[0] < 2e-15 && worst[1] < 2e-15 && worst[2] < 6e-15, "sinc, cos, jac: {worst:?}");
    }

    /// [`angular_cut_area`] against `solid_angle::angular_rect` (the same integral in the ray
    /// angle, with `sin_cos`) on every texel the rim cuts, member or sliver, of odd and even
    /// sizes from 16 on (below, both Gauss rules are off by up to ~1e-9 on the huge texels):
    /// 1e-12 of the texel's full (uncut) solid angle.
    #[test]
    fn angular_cut_area_equals_angular_rect() {
        for w in [16usize, 33, 255, 256, 1001] {
            let mut worst = 0.0f64;
            for i in 0..w {
                for j in 0..w {
                    let (u0, u1, v0, v1) = crate::solid_angle::disc_texel_rect(w, i, j);
                    let near = |a: f64, b: f64| if a > 0.0 { a } else if b < 0.0 { -b } else { 0.0 };
                    let (nu, nv) = (near(u0, u1), near(v0, v1));
                    let (fu, fv) = (u0.abs().max(u1.abs()), v0.abs().max(v1.abs()));
                    if nu * nu + nv * nv >= 1.0 || fu * fu + fv * fv <= 1.0 {
                        continue;
                    }
                    let want = crate::solid_angle::angular_rect(u0, u1, v0, v1);
                    let full = (u1 - u0) * (v1 - v0) * std::f64::consts::PI.powi(2);
                    worst = worst.max((angular_cut_area(u0, u1, v0, v1) - want).abs() / full);
                }
            }
            eprintln!("angular cut areas {w}: {worst:.1e} of a texel");
            assert!(worst < 1e-12, "{w}: {worst:e} of a texel");
        }
    }

    /// [`cube_row`]'s right-half weights against `envmap::cube_row_weights` (itself tested
    /// against the four-arc-tangent solid angle of each texel), odd and even sizes.
    #[test]
    fn cube_rows_equal_cube_row_weights() {
        let fma = {
            #[cfg(target_arch = "x86_64")]
            {
                crate::envmap::has_avx2_fma()
            }
            #[cfg(not(target_arch = "x86_64"))]
            false
        };
        for n in (1usize..=40).chain([255, 1182]) {
            let (mut edges, mut dirs, mut wts, mut want) = (vec![0.0; n + 1], vec![[0.0; 3]; n], vec![0.0; n], vec![0.0; n]);
            for b in 0..n.div_ceil(2) {
                for portable in [false, true] {
                    cube_row(fma && !portable, n, b, &mut edges, &mut dirs, &mut wts);
                    cube_row_weights(n, b, &mut want);
                    for x in n / 2..n {
                        assert!((wts[x] - want[x]).abs() <= 1e-13 * want[x], "{n} ({x}, {b}): {} vs {}", wts[x], want[x]);
                    }
                }
            }
        }
    }

    /// The vector loader-and-fold ([`load_fold`] with AVX2) gives the portable path's bits, on
    /// spans with and without a self-mirrored first texel, partial last chunks and a middle row.
    #[test]
    fn load_fold_vector_path_equals_portable() {
        #[cfg(target_arch = "x86_64")]
        if crate::envmap::has_avx2_fma() {
            for n in [1usize, 2, 7, 16, 33, 64] {
                let row = |seed: usize| -> Vec<f32> { (0..3 * n).map(|k| (((k * 7919 + seed * 104729) % 1000) as f32) * 0.37 - 100.0).collect() };
                let (top, bot) = (row(1), row(2));
                for middle in [false, true] {
                    let rows = RowPair { top: &top, bot: (!middle).then_some(&bot[..]) };
                    for x0 in n / 2..n {
                        for x1 in x0 + 1..=n {
                            let len = x1 - x0;
                            let (lo, hi) = (n - x1, (n - x0).min(n / 2));
                            let off = len - (hi - lo);
                            let (chunks, st) = (len.div_ceil(TEX), 3 * len.next_multiple_of(TEX));
                            let (mut a, mut b) = (vec![f64::NAN; 4 * st], vec![f64::NAN; 4 * st]);
                            load_fold(true, &rows, n, x0, len, off, chunks, &mut a, st);
                            load_fold(false, &rows, n, x0, len, off, chunks, &mut b, st);
                            assert!(a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()), "{n} {x0}..{x1} middle {middle}");
                        }
                    }
                }
            }
        }
    }

    /// The quadrant rows of a disc map ([`disc_row`], slivers from [`disc_slivers`] over blocks
    /// of 1 and of 5 rows and the whole top half) against the per-texel definitions
    /// (`texel_solid_angle`: the exact area of texel ∩ disc plus the slivers found by its own
    /// search; `texel_dir`): weights to 1e-9 relative, zero past the returned end, directions
    /// to 1e-14 (1e-7 for the weights of maps under 16 texels); odd and even sizes.
    #[test]
    fn disc_rows_equal_the_per_texel_definitions() {
        let fma = {
            #[cfg(target_arch = "x86_64")]
            {
                crate::envmap::has_avx2_fma()
            }
            #[cfg(not(target_arch = "x86_64"))]
            false
        };
        for layout in [Layout::Angular, Layout::MirrorBall] {
            for w in (1usize..=24).chain([33, 96, 255, 256, 1000]) {
                let map = EnvMap::blank(layout, w, w).unwrap();
                let n_top = w.div_ceil(2);
                let (mut worst_w, mut worst_d) = (0.0f64, 0.0f64);
                for per in [1, 5, n_top] {
                    if w > 256 && per != 5 {
                        continue;
                    }
                    for b0 in (0..n_top).step_by(per) {
                        let b1 = (b0 + per).min(n_top);
                        let slivers = disc_slivers(layout, w, b0, b1);
                        for y in b0..b1 {
                            let (mut edges, mut dirs, mut wts) = (vec![0.0; w + 1], vec![[0.0; 3]; w], vec![0.0; w]);
                            let x_end = disc_row(layout, fma, w, y, &slivers, &mut edges, &mut dirs, &mut wts);
                            for x in w / 2..w {
                                let want = map.texel_solid_angle(0, x, y);
                                if x >= x_end {
                                    assert_eq!(want, 0.0, "{layout} {w} ({x}, {y}) lies past the row's end {x_end}");
                                    continue;
                                }
                                assert!(want > 0.0, "{layout} {w} ({x}, {y})");
                                worst_w = worst_w.max((wts[x] - want).abs() / want);
                                let d = map.texel_dir(0, x, y);
                                worst_d = worst_d.max((0..3).map(|k| (dirs[x][k] - d[k]).abs()).fold(0.0, f64::max));
                            }
                        }
                    }
                }
                // The reference's 4×4 Gauss rule for inner angular texels is itself off by up to
                // 5e-8 on the huge texels of maps under 16 texels (`envmap`'s test uses the same
                // bound), ~1e-13 from 16 on.
                let tol = if w < 16 { 1e-7 } else { 1e-9 };
                assert!(worst_w < tol && worst_d < 1e-14, "{layout} {w}: weights {worst_w:e} relative, directions {worst_d:e}");
                if w >= 255 {
                    eprintln!("{layout} {w}: weights {worst_w:.1e} relative, directions {worst_d:.1e}");
                }
            }
        }
    }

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
