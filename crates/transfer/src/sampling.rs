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
            let r = u1.sqrt();
            let phi = 2.0 * PI * u2;
            let (x, y, z) = ((r * phi.cos()) as f32, (r * phi.sin()) as f32, (1.0 - u1).max(0.0).sqrt() as f32);
            out[k] = [0, 1, 2].map(|c| x * t[c] + y * bt[c] + z * n[c]);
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
            out[k] = [(s * phi.cos()) as f32, (s * phi.sin()) as f32, z as f32];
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
    for (k, o) in out.iter_mut().enumerate() {
        let [u1, u2] = pair.point(k as u32);
        let r = u1.sqrt();
        let phi = 2.0 * PI * u2;
        let (x, y, z) = ((r * phi.cos()) as f32, (r * phi.sin()) as f32, (1.0 - u1).max(0.0).sqrt() as f32);
        *o = [0, 1, 2].map(|c| x * t[c] + y * bt[c] + z * n[c]);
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
        *o = [(s * phi.cos()) as f32, (s * phi.sin()) as f32, z as f32];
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

    #[test]
    fn sphere_samples_are_balanced() {
        let mut dirs = vec![[0.0f32; 3]; 1024];
        uniform_sphere(&mut Rng::stream(1, 0), &mut dirs);
        let mean: Vec<f64> = (0..3).map(|k| dirs.iter().map(|d| d[k] as f64).sum::<f64>() / 1024.0).collect();
        assert!(mean.iter().all(|m| m.abs() < 0.01), "{mean:?}");
        assert!(dirs.iter().all(|d| ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.0).abs() < 1e-5));
    }
}
