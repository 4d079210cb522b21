//! Stratified, seeded ray directions: per-vertex streams so the result never depends on the
//! thread count.
//!
//! * Diffuse pass: **cosine-weighted** directions over the hemisphere of the vertex normal N, one
//!   jittered sample per cell of an `a × b` grid on the unit square (`a·b = N_s`, `a` the largest
//!   divisor of `N_s` not above √N_s), mapped by `(u1, u2) ↦ (√u1 cos 2πu2, √u1 sin 2πu2, √(1−u1))`
//!   in the frame of N. The map carries equal areas of the square to equal cosine-weighted solid
//!   angle, so the strata stay equal-measure and the estimator of `∫ f(s) max(N·s,0) ds` is
//!   `(π/N_s) Σ f(s_k)`.
//! * Glossy pass: **uniform** directions over the whole sphere, jittered in an `a × b` grid of
//!   equal-area cells in (cos θ, φ); each carries weight `4π/N_s`.
//! * **Owen-scrambled Sobol** (low discrepancy, [`shlight_sh::sobol`]): the same two maps applied to
//!   the first `N_s` points of pair 0 of the padded Owen-scrambled Sobol sampler instead of jittered
//!   grid points, scrambled per vertex by a 32-bit seed drawn from the vertex's stream
//!   ([`sobol_seed`]). Every prefix of 2^k points is a (0, k, 2)-net: each of the 2^k elementary
//!   intervals of any shape holds one point, a finer stratification than the grid's `a × b` cells
//!   (any `N_s` works; powers of two are the nets). Both maps carry equal areas to equal measure,
//!   so the weights are those of the stratified sets.
use shlight_sh::rng::Rng;
use shlight_sh::sobol::SobolPair;
use std::f64::consts::PI;

/// Salt that separates the glossy pass's streams from the diffuse pass's.
pub const GLOSSY_STREAM_SALT: u64 = 0x6c6f_7373_7967_5f31;

/// `(a, b)` with `a·b = n`, `a ≤ b`, `a` as large as possible (a prime `n` gives `(1, n)`).
pub fn grid_dims(n: usize) -> (usize, usize) {
    if n == 0 {
        return (0, 0);
    }
    let mut a = (n as f64).sqrt() as usize;
    while a * a > n {
        a -= 1;
    }
    while a > 1 && n % a != 0 {
        a -= 1;
    }
    let a = a.max(1);
    (a, n / a)
}

/// An orthonormal basis `(t, b)` completing unit `n` (Duff et al. 2017, branch-free, continuous
/// except across n.z = 0's sign flip).
#[inline]
pub fn tangent_frame(n: [f32; 3]) -> ([f32; 3], [f32; 3]) {
    let sign = if n[2] >= 0.0 { 1.0f32 } else { -1.0 };
    let a = -1.0 / (sign + n[2]);
    let b = n[0] * n[1] * a;
    let t = [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]];
    let bt = [b, sign + n[1] * n[1] * a, -n[1]];
    (t, bt)
}

/// The cosine-weighted map of [`cosine_hemisphere`]: `(u1, u2) ↦ x t + y b + z n` with
/// `(x, y) = √u1 (cos 2πu2, sin 2πu2)` and `z = √(1 − u1)`, rounded to f32 before the frame.
#[inline]
fn cosine_dir(u1: f64, u2: f64, n: [f32; 3], t: [f32; 3], bt: [f32; 3]) -> [f32; 3] {
    let r = u1.sqrt();
    let phi = 2.0 * PI * u2;
    let (x, y) = polar_f32(r, phi);
    let z = (1.0 - u1).max(0.0).sqrt() as f32;
    // Written out (not `[0, 1, 2].map`, which the compiler left as a call): the same operations.
    [x * t[0] + y * bt[0] + z * n[0], x * t[1] + y * bt[1] + z * n[1], x * t[2] + y * bt[2] + z * n[2]]
}

/// `((r cos φ) as f32, (r sin φ) as f32)` with `r cos φ`, `r sin φ` evaluated in f64: **bit for
/// bit** the value of that expression with the platform's `cos`/`sin` (the sets' definition), at
/// a fraction of libm's cost. A polynomial `sin`/`cos` ([`polar_fast`]) is within a few f64 ulps
/// of the true value, as is libm's (glibc: < 1 ulp), so their f64 products round to the same
/// f32 unless the product lies within [`F32_TIE_MARGIN`] f64 ulps of a midpoint between two
/// f32 values; those rare cases (about 4 in a million), and tiny or non-finite values, take
/// libm's `cos`/`sin`. The unit test `polar_f32_is_the_libm_expression` compares both on
/// millions of angles.
#[inline]
pub fn polar_f32(r: f64, phi: f64) -> (f32, f32) {
    let (x, y, fast) = polar_fast(r, phi);
    if fast {
        (x as f32, y as f32)
    } else {
        ((r * phi.cos()) as f32, (r * phi.sin()) as f32)
    }
}

/// [`polar_f32`] of a block of (r, φ) pairs: the polynomial pass first over the whole block
/// (no calls, no data-dependent branches, so that the iterations overlap), then libm for the
/// rare pairs it cannot settle.
#[inline]
fn polar_f32_block(r: &[f64], phi: &[f64], x: &mut [f32], y: &mut [f32]) {
    let mut fast = [false; POLAR_BLOCK];
    for i in 0..r.len().min(POLAR_BLOCK) {
        let (px, py, f) = polar_fast(r[i], phi[i]);
        x[i] = px as f32;
        y[i] = py as f32;
        fast[i] = f;
    }
    for i in 0..r.len().min(POLAR_BLOCK) {
        if !fast[i] {
            (x[i], y[i]) = ((r[i] * phi[i].cos()) as f32, (r[i] * phi[i].sin()) as f32);
        }
    }
}

/// Points per block of the batched direction maps.
const POLAR_BLOCK: usize = 64;

/// f64 ulps from an f32 rounding midpoint below which [`polar_f32`] falls back to libm: far
/// above the two approximations' disagreement (a few ulps).
const F32_TIE_MARGIN: u64 = 1024;

/// Whether an f64 value rounds to f32 the same way as every value within [`F32_TIE_MARGIN`]
/// ulps of it: a normal f32 magnitude (2^-120 … 2^120) whose low 29 mantissa bits (the ones f32
/// drops) are that far from the midpoint pattern 2^28. Moving across a power of two changes the
/// low bits but not the rounding, whose only thresholds are the midpoints.
#[inline(always)]
fn rounds_stably_to_f32(p: f64) -> bool {
    let a = p.abs();
    let low = p.to_bits() & ((1 << 29) - 1);
    (7.52316384526264e-37 /* 2^-120 */..=1.329227995784916e36 /* 2^120 */).contains(&a) & (low.abs_diff(1 << 28) > F32_TIE_MARGIN)
}

/// `(r cos φ, r sin φ)` in f64 and whether both round to f32 as libm's would (false: ask libm),
/// for `φ ∈ [0, 8)`. Reduction to `|τ| ≤ π/4` by the quadrant q: `τ = (φ − q·P1) − q·P1t`
/// (fdlibm's 33-bit `P1` and its tail `P1t`: `q·P1` is exact and so, by Sterbenz's lemma, is
/// the subtraction, leaving an absolute error ~1e-26), then fdlibm's `__kernel_sin`/`__kernel_cos`
/// polynomials (< 1 ulp on `|τ| ≤ π/4`). Results below 2^-20 in magnitude (φ near a multiple of
/// π/2, where the reduction's absolute error would matter) go to libm. Branch-free: the
/// quadrant's swap and signs are bit masks.
#[inline(always)]
#[allow(clippy::excessive_precision)] // fdlibm's constants as published
fn polar_fast(r: f64, phi: f64) -> (f64, f64, bool) {
    const P1: f64 = 1.570_796_326_734_125_614_17; // first 33 bits of π/2
    const P1T: f64 = 6.077_100_506_506_192_249_32e-11; // π/2 − P1
    let in_range = (0.0..8.0).contains(&phi);
    let q = (phi * std::f64::consts::FRAC_2_PI + 0.5) as i64; // saturating; NaN → 0
    let qf = q as f64;
    let tau = (phi - qf * P1) - qf * P1T;
    let z = tau * tau;
    // fdlibm __kernel_sin(τ, 0, 0).
    let sin_t = {
        const S1: f64 = -1.666_666_666_666_663_243_48e-01;
        const S2: f64 = 8.333_333_333_322_489_461_24e-03;
        const S3: f64 = -1.984_126_982_985_794_931_34e-04;
        const S4: f64 = 2.755_731_370_707_006_767_89e-06;
        const S5: f64 = -2.505_076_025_340_686_341_95e-08;
        const S6: f64 = 1.589_690_995_211_550_102_21e-10;
        let v = z * tau;
        let p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
        tau + v * (S1 + z * p)
    };
    // fdlibm __kernel_cos(τ, 0).
    let cos_t = {
        const C1: f64 = 4.166_666_666_666_660_190_37e-02;
        const C2: f64 = -1.388_888_888_887_410_957_49e-03;
        const C3: f64 = 2.480_158_728_947_672_941_78e-05;
        const C4: f64 = -2.755_731_435_139_066_330_35e-07;
        const C5: f64 = 2.087_572_321_298_174_827_90e-09;
        const C6: f64 = -1.135_964_755_778_819_482_65e-11;
        let p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
        let hz = 0.5 * z;
        let w = 1.0 - hz;
        w + (((1.0 - w) - hz) + z * p)
    };
    // cos φ, sin φ for φ = τ + q·π/2: quadrants 1 and 3 swap sin and cos; cos is negative in
    // quadrants 1 and 2, sin in 2 and 3.
    let swap = ((q & 1) as u64).wrapping_neg();
    let (cb, sb) = (cos_t.to_bits(), sin_t.to_bits());
    let c = f64::from_bits(((cb & !swap) | (sb & swap)) ^ ((((q + 1) & 2) as u64) << 62));
    let s = f64::from_bits(((sb & !swap) | (cb & swap)) ^ (((q & 2) as u64) << 62));
    const TINY: f64 = 9.5367431640625e-07; // 2^-20
    let (x, y) = (r * c, r * s);
    (x, y, in_range & (c.abs() >= TINY) & (s.abs() >= TINY) & rounds_stably_to_f32(x) & rounds_stably_to_f32(y))
}

/// Fill `out` (length `a·b`) with stratified cosine-weighted directions about unit `n`, drawing the
/// jitter from `rng` in cell order.
pub fn cosine_hemisphere(n: [f32; 3], rng: &mut Rng, out: &mut [[f32; 3]]) {
    let (a, b) = grid_dims(out.len());
    let (t, bt) = tangent_frame(n);
    let mut k = 0;
    for i in 0..a {
        for j in 0..b {
            let u1 = (i as f64 + rng.next_f64()) / a as f64;
            let u2 = (j as f64 + rng.next_f64()) / b as f64;
            out[k] = cosine_dir(u1, u2, n, t, bt);
            k += 1;
        }
    }
}

/// Fill `out` (length `a·b`) with stratified uniform directions over the sphere.
pub fn uniform_sphere(rng: &mut Rng, out: &mut [[f32; 3]]) {
    let (a, b) = grid_dims(out.len());
    let mut k = 0;
    for i in 0..a {
        for j in 0..b {
            let z = 1.0 - 2.0 * (i as f64 + rng.next_f64()) / a as f64;
            let phi = 2.0 * PI * (j as f64 + rng.next_f64()) / b as f64;
            let s = (1.0 - z * z).max(0.0).sqrt();
            let (x, y) = polar_f32(s, phi);
            out[k] = [x, y, z as f32];
            k += 1;
        }
    }
}

/// The 32-bit Owen-scramble seed of one vertex's Sobol set: the top half of the first draw of its
/// stream (`Rng::stream(stream_seed, v)`, the stream the stratified set draws its jitter from).
pub fn sobol_seed(rng: &mut Rng) -> u32 {
    (rng.next_u64() >> 32) as u32
}

/// Fill `out` with the first `out.len()` Owen-scrambled Sobol points (pair 0, scrambled by
/// `seed`) mapped to cosine-weighted directions about unit `n` (the map of [`cosine_hemisphere`]).
pub fn cosine_hemisphere_sobol(n: [f32; 3], seed: u32, out: &mut [[f32; 3]]) {
    let (t, bt) = tangent_frame(n);
    // `SobolPair::new(0, seed).point(k)` is `sobol_owen_2d(k, 0, seed)` with the seed's
    // scrambles hashed once per set instead of once per point.
    let pair = SobolPair::new(0, seed);
    // In blocks: the points and radii, the polar map of the block, then the frame (the
    // operations of `cosine_dir`, split into passes).
    let (mut r, mut phi, mut zc) = ([0.0f64; POLAR_BLOCK], [0.0f64; POLAR_BLOCK], [0.0f32; POLAR_BLOCK]);
    let (mut x, mut y) = ([0.0f32; POLAR_BLOCK], [0.0f32; POLAR_BLOCK]);
    for (b, block) in out.chunks_mut(POLAR_BLOCK).enumerate() {
        let m = block.len();
        for i in 0..m {
            let [u1, u2] = pair.point((b * POLAR_BLOCK + i) as u32);
            r[i] = u1.sqrt();
            phi[i] = 2.0 * PI * u2;
            zc[i] = (1.0 - u1).max(0.0).sqrt() as f32;
        }
        polar_f32_block(&r[..m], &phi[..m], &mut x[..m], &mut y[..m]);
        for (i, o) in block.iter_mut().enumerate() {
            let (x, y, z) = (x[i], y[i], zc[i]);
            *o = [x * t[0] + y * bt[0] + z * n[0], x * t[1] + y * bt[1] + z * n[1], x * t[2] + y * bt[2] + z * n[2]];
        }
    }
}

/// Fill `out` with the first `out.len()` Owen-scrambled Sobol points mapped to uniform directions
/// over the sphere (the map of [`uniform_sphere`]: `z = 1 − 2u₁`, `φ = 2πu₂`).
pub fn uniform_sphere_sobol(seed: u32, out: &mut [[f32; 3]]) {
    let pair = SobolPair::new(0, seed);
    for (k, o) in out.iter_mut().enumerate() {
        let [u1, u2] = pair.point(k as u32);
        let z = 1.0 - 2.0 * u1;
        let phi = 2.0 * PI * u2;
        let s = (1.0 - z * z).max(0.0).sqrt();
        let (x, y) = polar_f32(s, phi);
        *o = [x, y, z as f32];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids() {
        assert_eq!(grid_dims(1024), (32, 32));
        assert_eq!(grid_dims(1000), (25, 40));
        assert_eq!(grid_dims(7), (1, 7));
        assert_eq!(grid_dims(1), (1, 1));
    }

    #[test]
    fn frame_is_orthonormal() {
        for n in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.6, 0.0, 0.8], [0.0, -0.6, -0.8], [1.0, 0.0, 0.0]] {
            let (t, b) = tangent_frame(n);
            let d = |a: [f32; 3], c: [f32; 3]| a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
            assert!(d(t, b).abs() < 1e-6 && d(t, n).abs() < 1e-6 && d(b, n).abs() < 1e-6);
            assert!((d(t, t) - 1.0).abs() < 1e-6 && (d(b, b) - 1.0).abs() < 1e-6);
            // Right-handed: t × b = n.
            let c = [t[1] * b[2] - t[2] * b[1], t[2] * b[0] - t[0] * b[2], t[0] * b[1] - t[1] * b[0]];
            assert!((d(c, n) - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn cosine_samples_integrate_cosine_moments() {
        // E_cos[cos θ] = 2/3 and E_cos[cos² θ] = 1/2 for the cosine-weighted density.
        let n = [0.36f32, 0.48, 0.8];
        let mut dirs = vec![[0.0f32; 3]; 4096];
        cosine_hemisphere(n, &mut Rng::stream(7, 3), &mut dirs);
        let c: Vec<f64> = dirs.iter().map(|d| (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) as f64).collect();
        assert!(c.iter().all(|&x| x >= -1e-6));
        let m1 = c.iter().sum::<f64>() / c.len() as f64;
        let m2 = c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64;
        assert!((m1 - 2.0 / 3.0).abs() < 1e-3, "{m1}");
        assert!((m2 - 0.5).abs() < 1e-3, "{m2}");
    }

    #[test]
    fn sobol_cosine_samples_integrate_cosine_moments() {
        // As above; a (0, 12, 2)-net integrates these smooth moments far better than 1e-3.
        let n = [0.36f32, 0.48, 0.8];
        let mut dirs = vec![[0.0f32; 3]; 4096];
        cosine_hemisphere_sobol(n, sobol_seed(&mut Rng::stream(7, 3)), &mut dirs);
        let c: Vec<f64> = dirs.iter().map(|d| (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) as f64).collect();
        assert!(c.iter().all(|&x| x >= -1e-6));
        let m1 = c.iter().sum::<f64>() / c.len() as f64;
        let m2 = c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64;
        assert!((m1 - 2.0 / 3.0).abs() < 2e-4, "{m1}");
        assert!((m2 - 0.5).abs() < 2e-4, "{m2}");
    }

    #[test]
    fn sobol_sets_differ_per_vertex_and_are_unit() {
        let mut a = vec![[0.0f32; 3]; 256];
        let mut b = vec![[0.0f32; 3]; 256];
        uniform_sphere_sobol(sobol_seed(&mut Rng::stream(1, 0)), &mut a);
        uniform_sphere_sobol(sobol_seed(&mut Rng::stream(1, 1)), &mut b);
        assert_ne!(a, b);
        let mean: Vec<f64> = (0..3).map(|k| a.iter().map(|d| d[k] as f64).sum::<f64>() / 256.0).collect();
        assert!(mean.iter().all(|m| m.abs() < 0.01), "{mean:?}");
        assert!(a.iter().all(|d| ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0).abs() < 1e-5));
    }

    /// The reference: the expression the sets were defined with, libm's cos and sin.
    fn polar_libm(r: f64, phi: f64) -> (u32, u32) {
        (((r * phi.cos()) as f32).to_bits(), ((r * phi.sin()) as f32).to_bits())
    }

    #[test]
    fn polar_f32_is_the_libm_expression() {
        let mut rng = Rng::new(17);
        let mut fast = 0usize;
        let count = 2_000_000;
        for i in 0..count {
            // The sets' arguments: r = √u1 (or a sphere's ring radius), φ = 2π·u2 with u2 a
            // 32-bit fraction (Sobol) or a 53-bit one (stratified jitter).
            let u2 = if i % 2 == 0 { (rng.next_u64() >> 32) as f64 / 4_294_967_296.0 } else { rng.next_f64() };
            let r = rng.next_f64().sqrt();
            let phi = 2.0 * std::f64::consts::PI * u2;
            let (x, y) = polar_f32(r, phi);
            assert_eq!((x.to_bits(), y.to_bits()), polar_libm(r, phi), "r {r:e}, phi {phi:e}");
            fast += polar_fast(r, phi).2 as usize;
        }
        // The fast path is the rule, libm the rare exception (an impossible bound if the
        // polynomials were off: every case would fail the margin test).
        assert!(fast as f64 > 0.9999 * count as f64, "fast path taken {fast} of {count} times");
        // The block form (what the Sobol sets use) on the same kind of arguments.
        let (mut rs, mut phis) = (vec![0.0f64; POLAR_BLOCK], vec![0.0f64; POLAR_BLOCK]);
        let (mut xs, mut ys) = (vec![0.0f32; POLAR_BLOCK], vec![0.0f32; POLAR_BLOCK]);
        for _ in 0..2000 {
            for i in 0..POLAR_BLOCK {
                rs[i] = rng.next_f64().sqrt();
                phis[i] = 2.0 * std::f64::consts::PI * ((rng.next_u64() >> 32) as f64 / 4_294_967_296.0);
            }
            polar_f32_block(&rs, &phis, &mut xs, &mut ys);
            for i in 0..POLAR_BLOCK {
                assert_eq!((xs[i].to_bits(), ys[i].to_bits()), polar_libm(rs[i], phis[i]), "r {:e}, phi {:e}", rs[i], phis[i]);
            }
        }
        // Quadrant boundaries, tiny and huge radii, r = 0, φ at the ends of the range.
        for k in 0..=64u32 {
            for phi in [k as f64 * std::f64::consts::FRAC_PI_8, 2.0 * std::f64::consts::PI * k as f64 / 64.0, 2.0 * std::f64::consts::PI * (1.0 - k as f64 * 2f64.powi(-32))] {
                for r in [0.0, 1e-40, 1e-30, 0.3, 1.0, 1e30] {
                    let (x, y) = polar_f32(r, phi);
                    assert_eq!((x.to_bits(), y.to_bits()), polar_libm(r, phi), "r {r:e}, phi {phi:e}");
                }
            }
        }
    }

    #[test]
    fn sphere_samples_are_balanced() {
        let mut dirs = vec![[0.0f32; 3]; 1024];
        uniform_sphere(&mut Rng::stream(1, 0), &mut dirs);
        let mean: Vec<f64> = (0..3).map(|k| dirs.iter().map(|d| d[k] as f64).sum::<f64>() / 1024.0).collect();
        assert!(mean.iter().all(|m| m.abs() < 0.01), "{mean:?}");
        assert!(dirs.iter().all(|d| ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0).abs() < 1e-5));
    }
}
