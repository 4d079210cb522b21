//! The GGX lobe of split-sum prefiltering (Karis 2013) and its two evaluations.
//!
//! Split sum assumes `n = v = R` (the reflection direction), so the prefiltered radiance is
//!
//! `P(R) = ∫ L(l) D(R·h) (R·l)⁺ dl / ∫ D(R·h) (R·l)⁺ dl`, `h = (l + R)/|l + R|`,
//!
//! with `D` the GGX distribution at `α = roughness²`. With `t = R·l = cos θ`, `R·h = cos(θ/2)
//! = √((1 + t)/2)`, so the weight depends on `t` alone: `P` is the convolution of `L` with a
//! zonal kernel `K(t) = D(√((1+t)/2)) t⁺`, and by Funk–Hecke `P_lm = f_l L_lm` with
//! `f_l = ∫₀¹ K(t) P_l(t) dt / ∫₀¹ K(t) dt` ([`zonal_factors`]). The same integral by importance
//! sampling draws `h` from `D(n·h)(n·h)` (pdf of `l`: `D(n·h)(n·h)/(4 v·h) = D/4` at `n = v`)
//! and averages `L(l)` with weights `n·l` (Karis's estimator, [`sample_directions`]).
use shlight_glossy::brdf::ggx_d;
use std::f64::consts::PI;

/// `α = roughness²` (the usual split-sum / glTF / Filament convention).
pub fn alpha_of_roughness(roughness: f64) -> f64 {
    roughness * roughness
}

/// The unnormalized kernel `K(t) = D(√((1+t)/2)) · max(t, 0)`, `t = cos` of the angle between the
/// light direction and R.
pub fn kernel(t: f64, alpha: f64) -> f64 {
    if t <= 0.0 {
        return 0.0;
    }
    ggx_d(((1.0 + t) * 0.5).sqrt(), alpha) * t
}

/// Normalized convolution factors `f_l` (l = 0..=lmax, `f_0 = 1`) of the prefilter kernel.
pub fn zonal_factors(alpha: f64, lmax: usize) -> Vec<f64> {
    let m = kernel_moments(alpha, lmax, |_| 1.0);
    let norm = m[0];
    m.iter().map(|v| v / norm).collect()
}

/// The unnormalized Legendre moments `m_l = ∫₀^{π/2} K(cos θ) w(θ) P_l(cos θ) sin θ dθ` of the
/// kernel times a window `w(θ)` (θ the angle from R, radians); `2π m_0` is the window's share of
/// `∫ K dω`, and `m_l / m_0(w = 1)` the Funk–Hecke factors of the windowed kernel.
///
/// Integrated by composite Gauss–Legendre on panels whose edges grow quadratically from θ = 0,
/// so that the lobe (width ≈ 2α) and the Legendre oscillations (period ≈ 2π/l) get many nodes at
/// any α ≥ 1e-3 and l ≤ a few hundred (the window should be smooth on the scale of a panel,
/// ≈ 0.02 rad at θ = 0.3).
pub fn kernel_moments(alpha: f64, lmax: usize, window: impl Fn(f64) -> f64) -> Vec<f64> {
    let panels = 64 + lmax / 2;
    let (gx, gw) = shlight_sh::quadrature::gauss_legendre(8);
    let mut acc = vec![0.0; lmax + 1];
    let edge = |j: usize| 0.5 * PI * (j as f64 / panels as f64).powi(2);
    for j in 0..panels {
        let (a, b) = (edge(j), edge(j + 1));
        for (x, w) in gx.iter().zip(&gw) {
            let th = 0.5 * (a + b) + 0.5 * (b - a) * x;
            let t = th.cos();
            let weight = 0.5 * (b - a) * w * th.sin() * kernel(t, alpha) * window(th);
            // Bonnet's recurrence for P_l(t).
            let (mut p0, mut p1) = (1.0, t);
            acc[0] += weight;
            if lmax >= 1 {
                acc[1] += weight * t;
            }
            for (l, slot) in acc.iter_mut().enumerate().skip(2) {
                let lf = l as f64;
                let p2 = ((2.0 * lf - 1.0) * t * p1 - (lf - 1.0) * p0) / lf;
                *slot += weight * p2;
                p0 = p1;
                p1 = p2;
            }
        }
    }
    acc
}

/// The `i`-th of `n` Hammersley points in [0, 1)²: `(i/n, radical inverse of i in base 2)`.
pub fn hammersley(i: u32, n: u32) -> (f64, f64) {
    (i as f64 / n as f64, i.reverse_bits() as f64 / 4294967296.0)
}

/// One importance sample of the lobe about the +z axis: the light direction `l` (local frame,
/// `R = +z`), its weight `n·l` and its pdf over solid angle `D(n·h)/4`.
#[derive(Clone, Copy, Debug)]
pub struct LobeSample {
    pub dir: [f64; 3],
    pub n_dot_l: f64,
    pub pdf: f64,
}

/// `n` Hammersley samples of `h ~ D(n·h)(n·h)` (GGX inverse CDF:
/// `cos²θ_h = (1 − u)/(1 + (α² − 1) u)`, `φ = 2πv`), reflected to `l = 2(z·h)h − z`; samples
/// below the horizon (`n·l ≤ 0`) are dropped (they carry weight 0 in Karis's estimator).
pub fn sample_directions(alpha: f64, n: u32) -> Vec<LobeSample> {
    let a2 = alpha * alpha;
    (0..n)
        .filter_map(|i| {
            let (u, v) = hammersley(i, n);
            let c2 = (1.0 - u) / (1.0 + (a2 - 1.0) * u);
            let c = c2.sqrt();
            let s = (1.0 - c2).max(0.0).sqrt();
            let phi = 2.0 * PI * v;
            let h = [s * phi.cos(), s * phi.sin(), c];
            let n_dot_l = 2.0 * c2 - 1.0;
            if n_dot_l <= 0.0 {
                return None;
            }
            let dir = [2.0 * c * h[0], 2.0 * c * h[1], n_dot_l];
            Some(LobeSample { dir, n_dot_l, pdf: ggx_d(c, alpha) / 4.0 })
        })
        .collect()
}

/// An orthonormal frame `(t, b)` completing the unit vector `r` (Duff et al. 2017).
pub fn tangent_frame(r: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let sign = 1f64.copysign(r[2]);
    let a = -1.0 / (sign + r[2]);
    let b = r[0] * r[1] * a;
    ([1.0 + sign * r[0] * r[0] * a, sign * b, -sign * r[0]], [b, sign + r[1] * r[1] * a, -r[1]])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_match_a_direct_sum_and_start_at_one() {
        for alpha in [0.05, 0.3, 1.0] {
            let f = zonal_factors(alpha, 12);
            assert!((f[0] - 1.0).abs() < 1e-15);
            // Independent: midpoint rule in t on a fine grid (the lobe is smooth in t for these α).
            let n = 400_000;
            let (mut num, mut den) = (vec![0.0; 13], 0.0);
            for k in 0..n {
                let t = (k as f64 + 0.5) / n as f64;
                let w = kernel(t, alpha);
                den += w;
                let (mut p0, mut p1) = (1.0, t);
                num[0] += w;
                num[1] += w * t;
                for (l, slot) in num.iter_mut().enumerate().skip(2) {
                    let lf = l as f64;
                    let p2 = ((2.0 * lf - 1.0) * t * p1 - (lf - 1.0) * p0) / lf;
                    *slot += w * p2;
                    p0 = p1;
                    p1 = p2;
                }
            }
            for l in 0..=12 {
                assert!((f[l] - num[l] / den).abs() < 2e-5, "alpha {alpha} l {l}: {} vs {}", f[l], num[l] / den);
            }
        }
    }

    #[test]
    fn windowed_moments_match_a_direct_sum() {
        // A raised-cosine window between 0.15 and 0.45 rad, against the midpoint rule in θ.
        let window = |th: f64| if th < 0.15 { 1.0 } else if th > 0.45 { 0.0 } else { 0.5 * (1.0 + (PI * (th - 0.15) / 0.3).cos()) };
        for alpha in [0.0156, 0.09] {
            let m = kernel_moments(alpha, 8, window);
            let n = 2_000_000;
            let mut want = [0.0; 9];
            for k in 0..n {
                let th = 0.5 * PI * (k as f64 + 0.5) / n as f64;
                let t = th.cos();
                let w = kernel(t, alpha) * window(th) * th.sin() * 0.5 * PI / n as f64;
                let (mut p0, mut p1) = (1.0, t);
                want[0] += w;
                want[1] += w * t;
                for (l, slot) in want.iter_mut().enumerate().skip(2) {
                    let lf = l as f64;
                    let p2 = ((2.0 * lf - 1.0) * t * p1 - (lf - 1.0) * p0) / lf;
                    *slot += w * p2;
                    p0 = p1;
                    p1 = p2;
                }
            }
            for l in 0..=8 {
                assert!((m[l] - want[l]).abs() < 1e-6 * want[0], "alpha {alpha} l {l}: {} vs {}", m[l], want[l]);
            }
        }
    }

    #[test]
    fn samples_follow_the_pdf() {
        // Σ 1/pdf over the samples estimates the solid angle of the part of the hemisphere the
        // lobe reaches... simpler: E[n·l / pdf · pdf] — check the mean of n·l against the
        // exact ∫ D(h)(n·h) (n·l)⁺ dω_h from the zonal integral (u-space midpoint rule).
        let alpha = 0.4;
        let s = sample_directions(alpha, 1 << 16);
        let mean_nl = s.iter().map(|x| x.n_dot_l).sum::<f64>() / (1u32 << 16) as f64;
        let n = 200_000;
        let mut exact = 0.0;
        for k in 0..n {
            let c = (k as f64 + 0.5) / n as f64; // cos θ_h, ∫ D c (2c²−1)⁺ 2π dc
            exact += ggx_d(c, alpha) * c * (2.0 * c * c - 1.0).max(0.0) * 2.0 * PI / n as f64;
        }
        assert!((mean_nl - exact).abs() < 1e-4, "{mean_nl} {exact}");
        for x in &s {
            let len = (x.dir[0].powi(2) + x.dir[1].powi(2) + x.dir[2].powi(2)).sqrt();
            assert!((len - 1.0).abs() < 1e-12);
        }
        let (t, b) = tangent_frame([0.0, 0.6, -0.8]);
        let dot = |a: [f64; 3], c: [f64; 3]| a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
        assert!(dot(t, b).abs() < 1e-15 && dot(t, [0.0, 0.6, -0.8]).abs() < 1e-15 && (dot(b, b) - 1.0).abs() < 1e-15);
    }
}
