//! The DFG table of split-sum GGX shading (Karis 2013): for a view angle `n·v` and a
//! roughness, the environment BRDF's response to Schlick's Fresnel is `F0·A + B` with
//!
//! `A = ∫ f/F · (1 − (1 − v·h)⁵) (n·l) dl`, `B = ∫ f/F · (1 − v·h)⁵ (n·l) dl`,
//!
//! `f = D G F / (4 (n·l)(n·v))` the Cook–Torrance GGX BRDF at `α = roughness²` with Smith's
//! **height-correlated** masking-shadowing `G = 1/(1 + Λ(n·v) + Λ(n·l))`,
//! `Λ(c) = (√(1 + α² (1 − c²)/c²) − 1)/2` (Heitz 2014). Changing variables to the half vector
//! (`dl = 4 (v·h) dh`) and drawing `h` from `D(n·h)(n·h)` by the GGX inverse CDF `u ↦ cos²θ_h =
//! (1 − u)/(1 + (α² − 1)u)`, both are integrals over the unit square of
//! `G (v·h) / ((n·h)(n·v))` times the Fresnel weights, which [`dfg`] evaluates by Gauss–Legendre
//! rules: 64 nodes in u (graded towards the end of the visible range) and, for each, 48 in φ over the part `[0, φ_max]` where `n·l > 0`
//! (closed form; the symmetry φ ↔ −φ gives the rest), so the integrand has no kink.
//!
//! Table layout: texel `(i, j)` (column i, row j, row 0 first) holds `(A, B)` at
//! `n·v = (i + ½)/W` and roughness `(j + ½)/H`.
use std::f64::consts::PI;

/// Default table size (W = H).
pub const DEFAULT_SIZE: usize = 128;

/// Smith's `Λ` for GGX.
pub fn ggx_lambda(c: f64, alpha: f64) -> f64 {
    let c2 = (c * c).max(1e-300);
    0.5 * ((1.0 + alpha * alpha * (1.0 - c2) / c2).sqrt() - 1.0)
}

/// Height-correlated Smith `G2(v, l)`.
pub fn g_height_correlated(n_dot_v: f64, n_dot_l: f64, alpha: f64) -> f64 {
    if n_dot_v <= 0.0 || n_dot_l <= 0.0 {
        return 0.0;
    }
    1.0 / (1.0 + ggx_lambda(n_dot_v, alpha) + ggx_lambda(n_dot_l, alpha))
}

/// `(A, B)` at `n·v` and `roughness`.
pub fn dfg(n_dot_v: f64, roughness: f64) -> (f64, f64) {
    let alpha = roughness * roughness;
    let a2 = alpha * alpha;
    let nv = n_dot_v.clamp(1e-6, 1.0);
        // The two rules, computed once (their Newton iterations cost a sixth of a call).
    static RULES: std::sync::OnceLock<((Vec<f64>, Vec<f64>), (Vec<f64>, Vec<f64>))> = std::sync::OnceLock::new();
    let ((ux, uw), (px, pw)) = RULES.get_or_init(|| (shlight_sh::quadrature::gauss_legendre(64), shlight_sh::quadrature::gauss_legendre(48)));
    let sv = (1.0 - nv * nv).sqrt();
    // Nothing is visible beyond θ_h = π/4 + θ_v/2 (there l leaves the hemisphere even at φ = 0),
    // where the visible φ range closes like a square root: u runs over [0, u_end] with
    // u = u_end (1 − (1 − t)³), which grades the nodes towards that end.
    let c_end2 = (0.25 * PI + 0.5 * nv.acos()).min(0.5 * PI).cos().powi(2);
    let u_end = (1.0 - c_end2) / (1.0 + (a2 - 1.0) * c_end2);
    let (mut a, mut b) = (0.0, 0.0);
    for (xu, wu0) in ux.iter().zip(uw) {
        let t = 0.5 * (xu + 1.0);
        let u = u_end * (1.0 - (1.0 - t).powi(3));
        // du = u_end · 3 (1 − t)² dt, dt = dx/2; the factor 2 makes `wu` the [0, 1] weight that
        // the ½ below expects.
        let wu = &(wu0 * u_end * 3.0 * (1.0 - t).powi(2));
        let c2 = (1.0 - u) / (1.0 + (a2 - 1.0) * u);
        let c = c2.sqrt();
        let s = (1.0 - c2).max(0.0).sqrt();
        // n·l = 2 (v·h)(n·h) − n·v > 0 ⇔ v·h = sv s cos φ + nv c > nv/(2c) ⇔ cos φ > κ: the
        // visible φ range is [0, φ_max] (by symmetry), integrated on its own so that the
        // integrand is smooth.
        let kappa = if sv * s > 0.0 { (nv / (2.0 * c) - nv * c) / (sv * s) } else if nv * c > nv / (2.0 * c) { -2.0 } else { 2.0 };
        if kappa >= 1.0 {
            continue;
        }
        let phi_max = kappa.max(-1.0).acos();
        for (xp, wp) in px.iter().zip(pw) {
            let phi = 0.5 * phi_max * (xp + 1.0);
            let vh = sv * s * phi.cos() + nv * c;
            let nl = 2.0 * vh * c - nv;
            if nl <= 0.0 || vh <= 0.0 {
                continue;
            }
            let g_vis = g_height_correlated(nv, nl, alpha) * vh / (c * nv);
            let fc = (1.0 - vh).powi(5);
            // du: half the [−1, 1] weight; φ ∈ [0, φ_max] stands for [−φ_max, φ_max] and the
            // density in (u, φ) is 1/(2π): 0.5 wu · (φ_max/2) wp · 2 / (2π).
            let w = 0.5 * wu * 0.5 * phi_max * wp / PI;
            a += w * (1.0 - fc) * g_vis;
            b += w * fc * g_vis;
        }
    }
    (a, b)
}

/// The whole table, row-major (`rows = columns = size`), as an RGB image with B = 0.
pub fn table(size: usize) -> shlight_maps::Image {
    use rayon::prelude::*;
    let data: Vec<f32> = (0..size * size)
        .into_par_iter()
        .flat_map_iter(|k| {
            let (i, j) = (k % size, k / size);
            let (a, b) = dfg((i as f64 + 0.5) / size as f64, (j as f64 + 0.5) / size as f64);
            [a as f32, b as f32, 0.0]
        })
        .collect();
    shlight_maps::Image::from_data(size, size, data).expect("sizes match")
}
