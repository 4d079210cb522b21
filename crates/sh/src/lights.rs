//! Analytic lights in SH, at any `lmax` (the lights DirectXMath's `XMSHEval*Light` offer, up to
//! degree [`MAX_LMAX`](crate::MAX_LMAX) instead of 5).
//!
//! Every light is symmetric about an axis `a`, so it is described by zonal coefficients `g_l`
//! (about +z) and turned to its axis by zonal rotation: `c_lm = Λ_l g_l y_lm(a)`,
//! `Λ_l = √(4π/(2l+1))` (docs/conventions.md).
//!
//! ## Radiometric meaning
//! The coefficients describe **radiance** `L(ω)` (W m⁻² sr⁻¹, or whatever unit the colour is in),
//! the same quantity a projected environment map holds, so lights add to map coefficients.
//!
//! | light | parameter | unit of the colour | `L(ω)` |
//! |---|---|---|---|
//! | [`Light::Directional`] | direction `d` | **irradiance** `E⊥` on a surface facing the light (W m⁻²) | `E⊥ δ(ω − d)` |
//! | [`Light::Cone`] | axis, inner and outer angle | radiance | `L s(ω·a)` with the soft profile below |
//! | [`Light::Spherical`] | centre `p`, radius `r` (`|p| > r`) | radiance of the sphere's surface | `L` inside the disk of angular radius `asin(r/|p|)` about `p/|p|`, 0 outside |
//! | [`Light::Hemisphere`] | up axis (the world up is +y), sky and ground colours | radiance | `sky` where `ω·up > 0`, `ground` where `ω·up < 0` |
//! | [`Light::HemisphereLinear`] | up axis, sky and ground | radiance | `ground + (sky − ground)(1 + ω·up)/2` (DirectXMath's hemisphere light) |
//!
//! A directional light's coefficients are `c_i = E⊥ y_i(d)` (the delta projected exactly), so its
//! irradiance is `E(n) = E⊥ max(n·d, 0)` up to the truncation of the clamped cosine. DirectXMath
//! instead scales the directional and cone lights so that a white Lambertian surface facing the
//! light has exit radiance 1 *after* truncation to its order (`π / CosWtInt(order)`); we keep the
//! physical value and let the truncation show.
//!
//! **Cone profile.** Full radiance within the inner angle θi, zero beyond the outer angle θo, and
//! between them a smoothstep in `t = cos θ`: `s(t) = S((t − cos θo)/(cos θi − cos θo))`,
//! `S(u) = u²(3 − 2u)`. Its integral over the sphere is closed form:
//! `∫ s dω = 2π (1 − (cos θi + cos θo)/2)` ([`Light::integral`]). θi = θo is a hard-edged cone
//! (DirectXMath's cone light, which has no falloff).
use crate::basis::normalize_dir;
use crate::coeffs::ShCoeffs;
use crate::index::{check_lmax, MAX_LMAX};
use crate::quadrature::gauss_legendre;
use crate::rotation::zonal_rotate;
use crate::ShError;
use std::f64::consts::PI;

/// An analytic light; colours have one value per channel (see the module docs for units).
#[derive(Clone, Debug, PartialEq)]
pub enum Light {
    /// A delta at `dir`; `irradiance` is `E⊥` per channel.
    Directional { dir: [f64; 3], irradiance: Vec<f64> },
    /// A cone about `dir` with a soft edge between `inner` and `outer` (radians, `0 ≤ inner ≤ outer ≤ π`).
    Cone { dir: [f64; 3], inner: f64, outer: f64, radiance: Vec<f64> },
    /// A sphere of radius `radius` centred at `pos` (seen from the origin: a disk of constant radiance).
    Spherical { pos: [f64; 3], radius: f64, radiance: Vec<f64> },
    /// Two constant hemispheres split by the plane normal to `up`.
    Hemisphere { up: [f64; 3], sky: Vec<f64>, ground: Vec<f64> },
    /// Linear in `cos θ` from `ground` (at −up) to `sky` (at +up), as DirectXMath's hemisphere light.
    HemisphereLinear { up: [f64; 3], sky: Vec<f64>, ground: Vec<f64> },
}

/// The world up (+y), the default axis of hemisphere lights.
pub const WORLD_UP: [f64; 3] = [0.0, 1.0, 0.0];

impl Light {
    /// Number of channels of the light's colour(s).
    pub fn channels(&self) -> usize {
        match self {
            Light::Directional { irradiance: c, .. } | Light::Cone { radiance: c, .. } | Light::Spherical { radiance: c, .. } => c.len(),
            Light::Hemisphere { sky, .. } | Light::HemisphereLinear { sky, .. } => sky.len(),
        }
    }

    /// Check the parameters; errors say what is wrong.
    pub fn validate(&self) -> Result<(), ShError> {
        let finite = |v: &[f64], what: &str| -> Result<(), ShError> {
            if v.is_empty() {
                return Err(ShError::InvalidArgument(format!("the {what} needs at least one channel")));
            }
            if v.iter().any(|x| !x.is_finite()) {
                return Err(ShError::InvalidArgument(format!("the {what} has a NaN or infinite value")));
            }
            Ok(())
        };
        match self {
            Light::Directional { dir, irradiance } => {
                normalize_dir(*dir)?;
                finite(irradiance, "directional light's irradiance")
            }
            Light::Cone { dir, inner, outer, radiance } => {
                normalize_dir(*dir)?;
                if !(inner.is_finite() && outer.is_finite() && *inner >= 0.0 && inner <= outer && *outer <= PI) {
                    return Err(ShError::InvalidArgument(format!(
                        "a cone light needs 0 <= inner <= outer <= 180 degrees, got inner {:.4}°, outer {:.4}°",
                        inner.to_degrees(),
                        outer.to_degrees()
                    )));
                }
                if *outer == 0.0 {
                    return Err(ShError::InvalidArgument("a cone light of outer angle 0 is empty (use a directional light)".into()));
                }
                finite(radiance, "cone light's radiance")
            }
            Light::Spherical { pos, radius, radiance } => {
                let d = normalize_dir(*pos)?;
                let dist = pos.iter().map(|v| v * v).sum::<f64>().sqrt();
                let _ = d;
                if !(radius.is_finite() && *radius > 0.0) {
                    return Err(ShError::InvalidArgument(format!("a spherical light needs a radius > 0, got {radius}")));
                }
                if *radius >= dist {
                    return Err(ShError::InvalidArgument(format!(
                        "a spherical light of radius {radius} at distance {dist} contains the origin (needs radius < distance)"
                    )));
                }
                finite(radiance, "spherical light's radiance")
            }
            Light::Hemisphere { up, sky, ground } | Light::HemisphereLinear { up, sky, ground } => {
                normalize_dir(*up)?;
                finite(sky, "hemisphere light's sky colour")?;
                finite(ground, "hemisphere light's ground colour")?;
                if sky.len() != ground.len() {
                    return Err(ShError::Mismatch(format!(
                        "the hemisphere light's sky has {} channels but its ground {}",
                        sky.len(),
                        ground.len()
                    )));
                }
                Ok(())
            }
        }
    }

    /// `∫ L(ω) dω` over the whole sphere, per channel (= `2√π c_00`). For a directional light
    /// this is `E⊥`; for a sphere `L · 2π(1 − cos α)`; for the cone `L · 2π(1 − (cos θi + cos θo)/2)`;
    /// for both hemisphere lights `2π (sky + ground)`.
    pub fn integral(&self) -> Result<Vec<f64>, ShError> {
        self.validate()?;
        Ok(match self {
            Light::Directional { irradiance, .. } => irradiance.clone(),
            Light::Cone { inner, outer, radiance, .. } => {
                let w = 2.0 * PI * (1.0 - 0.5 * (inner.cos() + outer.cos()));
                radiance.iter().map(|l| l * w).collect()
            }
            Light::Spherical { pos, radius, radiance } => {
                let w = 2.0 * PI * one_minus_cos(angular_radius(*pos, *radius));
                radiance.iter().map(|l| l * w).collect()
            }
            Light::Hemisphere { sky, ground, .. } | Light::HemisphereLinear { sky, ground, .. } => {
                sky.iter().zip(ground).map(|(s, g)| 2.0 * PI * (s + g)).collect()
            }
        })
    }

    /// Coefficients of this light alone, degree `lmax`, as many channels as its colour.
    pub fn to_coeffs(&self, lmax: usize) -> Result<ShCoeffs, ShError> {
        self.validate()?;
        let mut c = ShCoeffs::zeros(lmax, self.channels())?;
        self.add_to(&mut c)?;
        Ok(c)
    }

    /// Add this light to `coeffs` (channel counts must agree).
    pub fn add_to(&self, coeffs: &mut ShCoeffs) -> Result<(), ShError> {
        self.validate()?;
        if self.channels() != coeffs.channels() {
            return Err(ShError::Mismatch(format!(
                "the light has {} channels but the coefficients have {}",
                self.channels(),
                coeffs.channels()
            )));
        }
        let lmax = coeffs.lmax();
        // Each light is a sum of (zonal coefficients, axis, colour) terms.
        let terms: Vec<(Vec<f64>, [f64; 3], Vec<f64>)> = match self {
            Light::Directional { dir, irradiance } => vec![(delta_zonal(lmax), *dir, irradiance.clone())],
            Light::Cone { dir, inner, outer, radiance } => vec![(soft_cone_zonal(lmax, *inner, *outer)?, *dir, radiance.clone())],
            Light::Spherical { pos, radius, radiance } => {
                vec![(cap_zonal(lmax, angular_radius(*pos, *radius)), *pos, radiance.clone())]
            }
            Light::Hemisphere { up, sky, ground } => {
                // ground everywhere + (sky − ground) on the upper hemisphere.
                let diff: Vec<f64> = sky.iter().zip(ground).map(|(s, g)| s - g).collect();
                vec![(constant_zonal(lmax), *up, ground.clone()), (cap_zonal(lmax, PI / 2.0), *up, diff)]
            }
            Light::HemisphereLinear { up, sky, ground } => {
                let mean: Vec<f64> = sky.iter().zip(ground).map(|(s, g)| 0.5 * (s + g)).collect();
                let half: Vec<f64> = sky.iter().zip(ground).map(|(s, g)| 0.5 * (s - g)).collect();
                // 1 → g_0 = 2√π; cos θ → g_1 = √(4π/3).
                let mut gcos = vec![0.0; lmax + 1];
                if lmax >= 1 {
                    gcos[1] = (4.0 * PI / 3.0).sqrt();
                }
                vec![(constant_zonal(lmax), *up, mean), (gcos, *up, half)]
            }
        };
        for (g, axis, colour) in terms {
            add_zonal(coeffs, &g, axis, &colour)?;
        }
        Ok(())
    }
}

/// Add `colour ⊗ (the zonal function g turned to axis)` to `coeffs`.
fn add_zonal(coeffs: &mut ShCoeffs, g: &[f64], axis: [f64; 3], colour: &[f64]) -> Result<(), ShError> {
    let c = zonal_rotate(g, 1, axis)?;
    for (i, v) in c.as_slice().iter().enumerate() {
        for (k, col) in colour.iter().enumerate() {
            coeffs.coeff_mut(i)[k] += v * col;
        }
    }
    Ok(())
}

/// The angular radius `asin(r/|p|)` of a sphere of radius `r` at `p` seen from the origin.
pub fn angular_radius(pos: [f64; 3], radius: f64) -> f64 {
    let dist = pos.iter().map(|v| v * v).sum::<f64>().sqrt();
    (radius / dist).clamp(0.0, 1.0).asin()
}

/// `1 − cos α` without cancellation for small α.
fn one_minus_cos(alpha: f64) -> f64 {
    2.0 * (0.5 * alpha).sin().powi(2)
}

/// Zonal coefficients of a delta at +z: `g_l = y_l0(+z) = √((2l+1)/(4π))`.
pub fn delta_zonal(lmax: usize) -> Vec<f64> {
    (0..=lmax).map(|l| ((2 * l + 1) as f64 / (4.0 * PI)).sqrt()).collect()
}

/// Zonal coefficients of the constant 1: `g_0 = 2√π`, the rest 0.
pub fn constant_zonal(lmax: usize) -> Vec<f64> {
    let mut g = vec![0.0; lmax + 1];
    g[0] = 2.0 * PI.sqrt();
    g
}

/// `P_l(t)` and `P_l'(t)` for l = 0..=lmax (Bonnet's recurrence and `P_l' = P_{l−2}' + (2l−1) P_{l−1}`).
fn legendre_with_derivative(t: f64, lmax: usize) -> (Vec<f64>, Vec<f64>) {
    let mut p = vec![0.0; lmax + 1];
    let mut dp = vec![0.0; lmax + 1];
    p[0] = 1.0;
    if lmax >= 1 {
        p[1] = t;
        dp[1] = 1.0;
    }
    for l in 2..=lmax {
        let lf = l as f64;
        p[l] = ((2.0 * lf - 1.0) * t * p[l - 1] - (lf - 1.0) * p[l - 2]) / lf;
        dp[l] = dp[l - 2] + (2.0 * lf - 1.0) * p[l - 1];
    }
    (p, dp)
}

/// Zonal coefficients of the indicator of the cap `θ ≤ α` about +z:
/// `g_l = 2π √((2l+1)/(4π)) ∫_{cos α}^1 P_l(t) dt`, with `∫_c^1 P_0 = 1 − c` and, for l ≥ 1,
/// `∫_c^1 P_l = (1 − c²) P_l'(c) / (l(l+1))` (from `(1−t²)P_l' = l(l+1)/(2l+1) (P_{l−1} − P_{l+1})`),
/// a form free of the cancellation of `P_{l−1} − P_{l+1}` at small α.
pub fn cap_zonal(lmax: usize, alpha: f64) -> Vec<f64> {
    let c = alpha.cos();
    let s2 = alpha.sin().powi(2);
    let (_, dp) = legendre_with_derivative(c, lmax);
    (0..=lmax)
        .map(|l| {
            let integral = if l == 0 {
                if alpha > PI / 2.0 { 1.0 - c } else { one_minus_cos(alpha) }
            } else {
                s2 * dp[l] / (l * (l + 1)) as f64
            };
            2.0 * PI * ((2 * l + 1) as f64 / (4.0 * PI)).sqrt() * integral
        })
        .collect()
}

/// The soft cone profile `s(cos θ)` (see the module docs): 1 inside `inner`, 0 outside `outer`,
/// smoothstep in `cos θ` between.
pub fn soft_cone_profile(t: f64, inner: f64, outer: f64) -> f64 {
    let (ti, to) = (inner.cos(), outer.cos());
    if t >= ti {
        1.0
    } else if t <= to {
        0.0
    } else {
        let u = (t - to) / (ti - to);
        u * u * (3.0 - 2.0 * u)
    }
}

/// Zonal coefficients of the soft cone profile: the cap of the inner angle (closed form) plus the
/// smoothstep ramp, a cubic in t, integrated against `P_l` by Gauss–Legendre on
/// `[cos θo, cos θi]` with enough nodes to be exact (degree l + 3).
pub fn soft_cone_zonal(lmax: usize, inner: f64, outer: f64) -> Result<Vec<f64>, ShError> {
    check_lmax(lmax, MAX_LMAX)?;
    if !(inner >= 0.0 && inner <= outer && outer <= PI) {
        return Err(ShError::InvalidArgument(format!("a cone needs 0 <= inner <= outer <= π, got {inner}, {outer}")));
    }
    let mut g = cap_zonal(lmax, inner);
    let (ti, to) = (inner.cos(), outer.cos());
    if ti > to {
        let (x, w) = gauss_legendre(lmax / 2 + 3);
        let (mid, half) = (0.5 * (ti + to), 0.5 * (ti - to));
        for (xi, wi) in x.iter().zip(&w) {
            let t = mid + half * xi;
            let u = (t - to) / (ti - to);
            let s = u * u * (3.0 - 2.0 * u);
            let (p, _) = legendre_with_derivative(t, lmax);
            for l in 0..=lmax {
                g[l] += 2.0 * PI * ((2 * l + 1) as f64 / (4.0 * PI)).sqrt() * half * wi * s * p[l];
            }
        }
    }
    Ok(g)
}

/// The sum of several lights at degree `lmax` with `channels` channels.
pub fn lights_to_coeffs(lights: &[Light], lmax: usize, channels: usize) -> Result<ShCoeffs, ShError> {
    let mut c = ShCoeffs::zeros(lmax, channels)?;
    for l in lights {
        l.add_to(&mut c)?;
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::irradiance::irradiance_coeffs;
    use crate::index::num_coeffs;
    use crate::quadrature::SphereQuadrature;
    use crate::rng::Rng;

    fn random_dirs(n: usize, seed: u64) -> Vec<[f64; 3]> {
        let mut r = Rng::new(seed);
        (0..n).map(|_| normalize_dir([r.next_f64() - 0.5, r.next_f64() - 0.5, r.next_f64() - 0.5]).unwrap()).collect()
    }

    #[test]
    fn directional_irradiance_is_the_truncated_clamped_cosine() {
        // Closed form of Σ_{l≤2} Â_l (2l+1)/(4π) P_l(t): 1/4 + t/2 + 5(3t² − 1)/32.
        let d = normalize_dir([0.3, 0.8, -0.5]).unwrap();
        let light = Light::Directional { dir: d, irradiance: vec![2.0, 1.0, 0.5] };
        let e = irradiance_coeffs(&light.to_coeffs(2).unwrap(), 2).unwrap();
        let mut v = [0.0; 3];
        for n in random_dirs(200, 3) {
            let t = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
            let closed = 0.25 + 0.5 * t + 5.0 * (3.0 * t * t - 1.0) / 32.0;
            e.eval(n, &mut v);
            for (k, s) in [2.0, 1.0, 0.5].iter().enumerate() {
                assert!((v[k] - s * closed).abs() < 1e-12, "{} vs {}", v[k], s * closed);
            }
        }
        // At the light: 17/16 of E⊥ (the 9-term overshoot), opposite: 1/16.
        e.eval(d, &mut v);
        assert!((v[0] - 2.0 * 17.0 / 16.0).abs() < 1e-12);
    }

    #[test]
    fn cap_matches_quadrature_and_the_unstable_form() {
        for alpha in [0.05, 0.7, PI / 2.0, 2.5, PI] {
            let g = cap_zonal(12, alpha);
            // Independent: P_{l−1} − P_{l+1} form (fine at these angles).
            let c = alpha.cos();
            let (p, _) = legendre_with_derivative(c, 13);
            for l in 0..=12 {
                let integral = if l == 0 { 1.0 - c } else { (p[l - 1] - p[l + 1]) / (2 * l + 1) as f64 };
                let want = 2.0 * PI * ((2 * l + 1) as f64 / (4.0 * PI)).sqrt() * integral;
                assert!((g[l] - want).abs() < 1e-12, "alpha {alpha} l {l}: {} vs {want}", g[l]);
            }
        }
        // The full sphere is the constant 1.
        let g = cap_zonal(6, PI);
        assert!((g[0] - 2.0 * PI.sqrt()).abs() < 1e-14 && g[1..].iter().all(|v| v.abs() < 1e-12));
    }

    #[test]
    fn small_sphere_tends_to_directional() {
        let e_perp = [3.0];
        let pos = [1.0, 2.0, -2.0]; // distance 3
        let d = normalize_dir(pos).unwrap();
        let dir = Light::Directional { dir: d, irradiance: e_perp.to_vec() }.to_coeffs(8).unwrap();
        for radius in [3e-3, 3e-4] {
            let alpha = angular_radius(pos, radius);
            let solid = 2.0 * PI * one_minus_cos(alpha);
            let sph = Light::Spherical { pos, radius, radiance: vec![e_perp[0] / solid] }.to_coeffs(8).unwrap();
            // The difference is O(α² l²): g_l/g_l(delta) = 1 − l(l+1) α²/8 + …
            for i in 0..num_coeffs(8) {
                let tol = 0.2 * alpha * alpha * 72.0 * dir.get(i, 0).abs() + 1e-13;
                assert!((sph.get(i, 0) - dir.get(i, 0)).abs() <= tol, "radius {radius} i {i}");
            }
        }
    }

    #[test]
    fn hemisphere_light_closed_form_irradiance() {
        // Step hemisphere: E(n) = π ground + (sky − ground) π (1 + n·up)/2, exactly (it is linear in
        // n·up, so band-limited to l = 1, and Â_l g_l = 0 for every l ≥ 2: odd Â_l vanish, even g_l vanish).
        let up = normalize_dir([0.2, 1.0, 0.1]).unwrap();
        let (sky, ground) = (vec![1.5, 0.7], vec![0.2, 0.1]);
        let l = Light::Hemisphere { up, sky: sky.clone(), ground: ground.clone() };
        for lmax in [1, 2, 5, 8] {
            let e = irradiance_coeffs(&l.to_coeffs(lmax).unwrap(), lmax).unwrap();
            let mut v = [0.0; 2];
            for n in random_dirs(100, 5) {
                e.eval(n, &mut v);
                let t = n[0] * up[0] + n[1] * up[1] + n[2] * up[2];
                for k in 0..2 {
                    let want = PI * ground[k] + (sky[k] - ground[k]) * PI * (1.0 + t) / 2.0;
                    assert!((v[k] - want).abs() < 1e-12, "lmax {lmax}");
                }
            }
        }
        // The linear blend: radiance itself is exact at lmax ≥ 1.
        let lin = Light::HemisphereLinear { up, sky: sky.clone(), ground: ground.clone() }.to_coeffs(3).unwrap();
        let mut v = [0.0; 2];
        for n in random_dirs(50, 6) {
            lin.eval(n, &mut v);
            let t = n[0] * up[0] + n[1] * up[1] + n[2] * up[2];
            assert!((v[0] - (ground[0] + (sky[0] - ground[0]) * (1.0 + t) / 2.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn soft_cone_total_power_and_projection() {
        let (inner, outer) = (0.3, 0.9);
        let light = Light::Cone { dir: [0.0, 0.0, 1.0], inner, outer, radiance: vec![2.0] };
        let c = light.to_coeffs(10).unwrap();
        // Total: 2√π c00 against the closed form 2π(1 − (cos θi + cos θo)/2) · L.
        let want = 2.0 * 2.0 * PI * (1.0 - 0.5 * (inner.cos() + outer.cos()));
        assert!((2.0 * PI.sqrt() * c.get(0, 0) - want).abs() < 1e-12);
        assert!((light.integral().unwrap()[0] - want).abs() < 1e-12);
        // Coefficients against brute-force projection of the profile on a fine product rule.
        let q = SphereQuadrature::product(4000, 24);
        let brute = ShCoeffs::project_with(10, 1, &q, |d, o| o[0] = 2.0 * soft_cone_profile(d[2], inner, outer)).unwrap();
        for i in 0..num_coeffs(10) {
            assert!((brute.get(i, 0) - c.get(i, 0)).abs() < 1e-6, "i {i}: {} vs {}", brute.get(i, 0), c.get(i, 0));
        }
        // Turned to an axis: equals the zonal rotation of the +z coefficients (power unchanged).
        let axis = normalize_dir([1.0, -1.0, 0.5]).unwrap();
        let turned = Light::Cone { dir: axis, inner, outer, radiance: vec![2.0] }.to_coeffs(10).unwrap();
        assert!((turned.get(0, 0) - c.get(0, 0)).abs() < 1e-14);
        for l in 0..=10 {
            let (a, b) = (turned.band_energy(l)[0], c.band_energy(l)[0]);
            assert!((a - b).abs() < 1e-12 * (1.0 + b), "band {l}");
        }
        // Hard cone = spherical light of the same angular radius.
        let hard = Light::Cone { dir: axis, inner: 0.4, outer: 0.4, radiance: vec![1.0] }.to_coeffs(6).unwrap();
        let pos = [axis[0] * 2.0, axis[1] * 2.0, axis[2] * 2.0];
        let sph = Light::Spherical { pos, radius: 2.0 * 0.4f64.sin(), radiance: vec![1.0] }.to_coeffs(6).unwrap();
        for i in 0..num_coeffs(6) {
            assert!((hard.get(i, 0) - sph.get(i, 0)).abs() < 1e-12);
        }
    }

    #[test]
    fn bad_lights_rejected() {
        let bad = [
            Light::Directional { dir: [0.0; 3], irradiance: vec![1.0] },
            Light::Cone { dir: [0.0, 1.0, 0.0], inner: 0.5, outer: 0.2, radiance: vec![1.0] },
            Light::Spherical { pos: [0.0, 1.0, 0.0], radius: 1.5, radiance: vec![1.0] },
            Light::Hemisphere { up: WORLD_UP, sky: vec![1.0, 2.0], ground: vec![1.0] },
            Light::Directional { dir: [0.0, 1.0, 0.0], irradiance: vec![f64::NAN] },
        ];
        for l in bad {
            assert!(l.to_coeffs(2).is_err(), "{l:?}");
        }
        let mut c = ShCoeffs::zeros(2, 3).unwrap();
        assert!(Light::Directional { dir: WORLD_UP, irradiance: vec![1.0] }.add_to(&mut c).is_err());
    }
}
