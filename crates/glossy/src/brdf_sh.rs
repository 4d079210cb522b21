//! SH coefficients `ρ̂_lpq` of a BRDF's reflection kernel in its map frame, the error model that
//! picks the orders `P_L` (lighting) and `P_B` (view), and an in-memory cache.
//!
//! ## The expansion
//! `ρ̂(ω', ω_o) = Σ_{l,p} Σ_{|q| ≤ min(l,p)} ρ̂_lpq y_lq(ω') y_pq(ω_o)`: an isotropic kernel depends on
//! `(μ_i, μ_o, Δφ)` only and is even in Δφ, so every term with `q ≠ q'` vanishes and
//! `ρ̂_lpq = ρ̂_lp(−q)`. Only `q ≥ 0` is stored. The coefficients come from the 3-D integral
//! `ρ̂_lpq = 2π ∫∫∫ ρ̂(μ_i, μ_o, Δφ) P̄_l^q(μ_i) P̄_p^q(μ_o) cos(qΔφ) dμ_i dμ_o dΔφ`
//! (`P̄_l^q = K_l^q P_l^q`, the normalized associated Legendre functions without the
//! Condon–Shortley phase; the phase would cancel anyway, `P^q` appears twice), computed by:
//! * θ_i: composite Gauss–Legendre in θ (weight sin θ) on `[0, θ_c]` and `[θ_c, π]` with
//!   `θ_c = 6 ×` the lobe width, so sharp lobes get their own nodes (plus a break at π/2 in the
//!   normal frame, where the cosine clamps);
//! * μ_o: Gauss–Legendre on [−1, 1] (reflection frame), or on [0, 1] with the parity
//!   `(1 + (−1)^{p+q})` for the normal frame's even extension;
//! * Δφ: the trapezoid rule on [0, π] (the periodic rule on [0, 2π) folded by the evenness).
//!
//! The pure normalized Phong lobe in the reflection frame is zonal: `ρ̂_l00 = √(4π) c_l / Λ_l`
//! with `c_l = (s+1) ∫_0^1 t^s P_l(t) dt` (the recurrence of `shlight_sh::zonal::phong_factors`)
//! and everything else zero.
//!
//! ## The error model
//! The exit radiance over all (axis, view) pairs is `B(α, β, ω_o) = Σ Λ_l ρ̂_lpq L_lm × (a
//! spin-weighted harmonic of (α, β)) × y_pq(ω_o)`; those functions are orthogonal with the same norm
//! for every (m, q) of a band, so dropping a set of (l, p, q) removes the energy
//! `Σ_dropped Λ_l² ρ̂²_lpq E_l`, with `E_l = Σ_m L²_lm` the lighting's band energy. For a lighting
//! with a flat spectrum (`E_l` constant) the relative L² error (over the map's domain: every axis
//! and every view, uniformly) is therefore
//! `ε_trunc² = Σ_dropped G²_lpq / Σ_all G²_lpq`, `G_lpq = Λ_l ρ̂_lpq` (channels summed);
//! for a spectrum that does not increase with l the lighting part of it is an upper bound. For
//! any other spectrum each term is weighted by `E_l` ([`Spectrum`]): the CLI uses the band
//! energies of the lighting being filtered. Bilinear interpolation of a band-l component over a
//! grid step h has an RMS relative error of about `0.13 (h l)²`, which gives `ε_interp` the same
//! way. The measure "every axis and every view uniformly" is also the pixel measure of spheres:
//! an orthographic sphere image has its normals distributed as `(N·V) dω_N`, which is uniform in
//! `μ_o = cos 2θ_v`, the view's polar coordinate in the reflection frame.
use crate::brdf::{Brdf, Frame};
use crate::error::GlossyError;
use rayon::prelude::*;
use shlight_sh::quadrature::gauss_legendre;
use shlight_sh::zonal::{lambda, phong_factors};
use std::collections::HashMap;
use std::f64::consts::PI;
use shlight_sh::num_coeffs;
use std::sync::{Arc, Mutex, OnceLock};

/// The highest lighting degree `P_L` of a reflection map.
pub const MAX_LIGHT_LMAX: usize = 160;
/// The highest view degree `P_B`.
pub const MAX_VIEW_LMAX: usize = 16;
/// Share of the error budget ε given to truncation; the rest (in quadrature) goes to
/// interpolation: `ε_trunc ≤ 0.94 ε`, `ε_interp ≤ ε/3`, so the total stays below ε.
pub const TRUNCATION_SHARE: f64 = 0.94;
pub const INTERPOLATION_SHARE: f64 = 1.0 / 3.0;
/// RMS relative error of bilinear interpolation of a band-l component per `(h l)²`.
pub const BILINEAR_CONSTANT: f64 = 0.13;

/// `ρ̂_lpq` for `l ≤ lmax`, `p ≤ view_lmax`, `0 ≤ q ≤ min(l, p)`, one or three channels.
#[derive(Clone, Debug, PartialEq)]
pub struct BrdfCoeffs {
    lmax: usize,
    view_lmax: usize,
    channels: usize,
    /// `[((p (P+1) + q) (L+1) + l) channels + c]`, zero where q > min(l, p).
    data: Vec<f64>,
    /// The map frame and F0 of the Fresnel view factor these coefficients were divided by, if
    /// any: they expand `ρ̂ / F(N·V)` ([`Brdf::view_fresnel`], [`coefficients`]).
    view_factor: Option<(Frame, [f64; 3])>,
}

impl BrdfCoeffs {
    pub fn zeros(lmax: usize, view_lmax: usize, channels: usize) -> BrdfCoeffs {
        BrdfCoeffs { lmax, view_lmax, channels, data: vec![0.0; (view_lmax + 1) * (view_lmax + 1) * (lmax + 1) * channels], view_factor: None }
    }
    /// The F0 of the Fresnel view factor `F(N·V)` the kernel was divided by before the expansion
    /// (multiply it back per channel at the look-up: [`crate::brdf::schlick`]), if any.
    pub fn view_fresnel(&self) -> Option<[f64; 3]> {
        self.view_factor.map(|v| v.1)
    }
    /// The per-channel view factor these coefficients' series is multiplied by at the view
    /// coordinate `wo` (in the map's frame; 1 without a factor).
    pub fn view_factor_at(&self, wo: [f64; 3]) -> [f64; 3] {
        match self.view_factor {
            Some((frame, f0)) => crate::brdf::schlick(f0, crate::brdf::local_cos_view(frame, wo)),
            None => [1.0; 3],
        }
    }
    pub fn lmax(&self) -> usize {
        self.lmax
    }
    pub fn view_lmax(&self) -> usize {
        self.view_lmax
    }
    pub fn channels(&self) -> usize {
        self.channels
    }
    #[inline]
    fn idx(&self, l: usize, p: usize, q: usize) -> usize {
        ((p * (self.view_lmax + 1) + q) * (self.lmax + 1) + l) * self.channels
    }
    /// `ρ̂_lpq` for channel `c` (any sign of q; zero outside the stored range). A one-channel
    /// set answers every channel.
    #[inline]
    pub fn get(&self, l: usize, p: usize, q: i32, c: usize) -> f64 {
        let q = q.unsigned_abs() as usize;
        if l > self.lmax || p > self.view_lmax || q > l.min(p) {
            return 0.0;
        }
        self.data[self.idx(l, p, q) + if self.channels == 1 { 0 } else { c }]
    }
    /// All channels of `ρ̂_lpq`, q ≥ 0.
    #[inline]
    pub fn get_all(&self, l: usize, p: usize, q: usize) -> &[f64] {
        let i = self.idx(l, p, q);
        &self.data[i..i + self.channels]
    }
    fn set(&mut self, l: usize, p: usize, q: usize, c: usize, v: f64) {
        let i = self.idx(l, p, q) + c;
        self.data[i] = v;
    }

    /// The same coefficients cut to smaller orders.
    pub fn truncate(&self, lmax: usize, view_lmax: usize) -> BrdfCoeffs {
        let (lmax, view_lmax) = (lmax.min(self.lmax), view_lmax.min(self.view_lmax));
        let mut out = BrdfCoeffs::zeros(lmax, view_lmax, self.channels);
        out.view_factor = self.view_factor;
        for p in 0..=view_lmax {
            for q in 0..=p {
                for l in q..=lmax {
                    for c in 0..self.channels {
                        out.set(l, p, q, c, self.get(l, p, q as i32, c));
                    }
                }
            }
        }
        out
    }

    /// `G²_lpq = Λ_l² Σ_c ρ̂²_lpq` counted for both signs of q (the energy weights of the error model).
    pub fn energy(&self, l: usize, p: usize, q: usize) -> f64 {
        let e: f64 = self.get_all(l, p, q).iter().map(|v| v * v).sum();
        let lam = lambda(l);
        lam * lam * e * if q == 0 { 1.0 } else { 2.0 }
    }

    /// The RMS gain of lighting band l: `√(Σ_{p,q} G²_lpq)` (for pure Phong, the factor `c_l`).
    pub fn band_gain(&self, l: usize) -> f64 {
        let mut s = 0.0;
        for p in 0..=self.view_lmax {
            for q in 0..=p.min(l) {
                s += self.energy(l, p, q);
            }
        }
        (s / self.channels as f64).sqrt()
    }
}

/// Normalized associated Legendre functions `P̄_l^q(μ) = K_l^q P_l^q(μ)` (no Condon–Shortley
/// phase) for `q ≤ qmax`, `q ≤ l ≤ lmax`, into `out[q (lmax+1) + l]` (zero for l < q), by the
/// stable recurrence in l from `P̄_q^q`.
pub fn legendre_normalized(lmax: usize, qmax: usize, mu: f64, out: &mut [f64]) {
    let s = (1.0 - mu * mu).max(0.0).sqrt();
    out[..(qmax + 1) * (lmax + 1)].fill(0.0);
    let mut pqq = (1.0 / (4.0 * PI)).sqrt();
    for q in 0..=qmax.min(lmax) {
        if q > 0 {
            pqq *= s * ((2 * q + 1) as f64 / (2 * q) as f64).sqrt();
        }
        let row = &mut out[q * (lmax + 1)..(q + 1) * (lmax + 1)];
        row[q] = pqq;
        if q < lmax {
            row[q + 1] = mu * ((2 * q + 3) as f64).sqrt() * pqq;
        }
        let qf = q as f64;
        for l in q + 2..=lmax {
            let lf = l as f64;
            let a = ((4.0 * lf * lf - 1.0) / (lf * lf - qf * qf)).sqrt();
            let b = (((lf - 1.0) * (lf - 1.0) - qf * qf) / (4.0 * (lf - 1.0) * (lf - 1.0) - 1.0)).sqrt();
            row[l] = a * (mu * row[l - 1] - b * row[l - 2]);
        }
    }
}

/// Node counts of the 3-D quadrature (chosen from the orders and the lobe width by
/// [`QuadratureRule::for_brdf`]; exposed so tests can refine them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadratureRule {
    /// θ_i break between the lobe and the tail (radians).
    pub theta_split: f64,
    pub n_lobe: usize,
    pub n_tail: usize,
    pub n_view: usize,
    /// Δφ intervals on [0, π].
    pub n_phi: usize,
}

impl QuadratureRule {
    pub fn for_brdf(brdf: &Brdf, lmax: usize, view_lmax: usize) -> QuadratureRule {
        let w = brdf.lobe_width();
        let theta_split = (6.0 * w).min(PI);
        let lf = (lmax + 1) as f64;
        let n_lobe = (lf * theta_split / 2.0 + 8.0 * theta_split / w).ceil() as usize + 16;
        let n_tail = if theta_split < PI { (lf * (PI - theta_split) / 2.0).ceil() as usize + 24 } else { 0 };
        let n_view = if brdf.view_independent() { 4 } else { (6.0 / w).ceil().max(48.0).max((view_lmax + 16) as f64).min(256.0) as usize };
        let n_phi = ((8.0 * PI / w).ceil() as usize).max(32).max(2 * view_lmax + 2).min(1024);
        QuadratureRule { theta_split, n_lobe, n_tail, n_view, n_phi }
    }

    /// Every node count scaled by `f` (for convergence checks).
    pub fn refined(self, f: f64) -> QuadratureRule {
        let s = |n: usize| ((n as f64) * f).ceil() as usize;
        QuadratureRule { n_lobe: s(self.n_lobe), n_tail: s(self.n_tail), n_view: s(self.n_view), n_phi: s(self.n_phi), ..self }
    }
}

/// Gauss–Legendre nodes in θ on `[a, b]`, returned as `(μ = cos θ, weight · sin θ)`.
fn theta_nodes(a: f64, b: f64, n: usize, out: &mut Vec<(f64, f64)>) {
    if n == 0 || b <= a {
        return;
    }
    let (x, w) = gauss_legendre(n);
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    for (xi, wi) in x.iter().zip(&w) {
        let th = mid + half * xi;
        out.push((th.cos(), half * wi * th.sin()));
    }
}

/// `ρ̂_lpq` by the 3-D quadrature, whatever the BRDF (the closed form is [`phong_closed_form`]).
pub fn quadrature(brdf: &Brdf, lmax: usize, view_lmax: usize, rule: &QuadratureRule) -> BrdfCoeffs {
    quadrature_divided(brdf, lmax, view_lmax, rule, None)
}

/// A per-channel function of the view coordinate (in the map's frame) that a kernel is divided
/// by before its expansion ([`quadrature_divided`]).
pub type ViewFactor<'a> = &'a (dyn Fn([f64; 3]) -> [f64; 3] + Sync);

/// [`quadrature`] of the kernel divided by `divide_by(ω_o)` (when given): the coefficients of
/// `ρ̂ / g(ω_o)`, so that `ρ̂ = g(ω_o) Σ ρ̂̃_lpq y_lq y_pq` exactly when the series is complete
/// (the factor depends on the view coordinate alone and comes out of the lighting integral).
/// Without a factor, bit-identical to [`quadrature`]. `g` must be positive at every view node.
pub fn quadrature_divided(brdf: &Brdf, lmax: usize, view_lmax: usize, rule: &QuadratureRule, divide_by: Option<ViewFactor>) -> BrdfCoeffs {
    let channels = if brdf.is_grey() { 1 } else { 3 };
    let (lmax, qmax) = (lmax, view_lmax);
    // θ_i nodes.
    let mut breaks = vec![0.0, rule.theta_split, PI];
    if brdf.frame() == Frame::Normal {
        breaks.push(0.5 * PI);
    }
    breaks.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    breaks.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    let mut inc: Vec<(f64, f64)> = Vec::new();
    for win in breaks.windows(2) {
        let (a, b) = (win[0], win[1]);
        // Nodes in proportion to the piece's share of its part (lobe or tail).
        let n = if b <= rule.theta_split + 1e-12 {
            (rule.n_lobe as f64 * (b - a) / rule.theta_split).ceil() as usize
        } else {
            (rule.n_tail as f64 * (b - a) / (PI - rule.theta_split)).ceil() as usize
        };
        theta_nodes(a, b, n.max(4), &mut inc);
    }
    // μ_o nodes: [−1, 1], or [0, 1] with parity for the normal frame.
    let normal = brdf.frame().even_view();
    let (vx, vw) = gauss_legendre(rule.n_view);
    let view: Vec<(f64, f64)> =
        if normal { vx.iter().zip(&vw).map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w)).collect() } else { vx.iter().zip(&vw).map(|(x, w)| (*x, *w)).collect() };
    // Δφ: trapezoid on [0, π], doubled for [π, 2π).
    let nphi = rule.n_phi;
    let phi: Vec<(f64, f64)> = (0..=nphi)
        .map(|k| {
            let w = if k == 0 || k == nphi { 0.5 } else { 1.0 };
            (PI * k as f64 / nphi as f64, 2.0 * w * PI / nphi as f64)
        })
        .collect();
    let cosq: Vec<Vec<f64>> = phi.iter().map(|(p, _)| (0..=qmax).map(|q| (q as f64 * p).cos()).collect()).collect();
    // P̄_p^q(μ_o) per view node.
    let np = (qmax + 1) * (qmax + 1);
    let pview: Vec<Vec<f64>> = view
        .iter()
        .map(|(mu, _)| {
            let mut t = vec![0.0; np];
            legendre_normalized(qmax, qmax, *mu, &mut t);
            t
        })
        .collect();
    let ch = channels;
    // For each θ_i node: T[(p, q), c] = Σ_o w_o P̄_p^q(μ_o) Σ_k w_k cos(qΔφ_k) ρ̂.
    let per_node: Vec<Vec<f64>> = inc
        .par_iter()
        .map(|&(mu_i, w_i)| {
            let s_i = (1.0 - mu_i * mu_i).max(0.0).sqrt();
            let mut t = vec![0.0; np * ch];
            let mut cq = vec![0.0; (qmax + 1) * ch];
            for ((mu_o, w_o), pv) in view.iter().zip(&pview) {
                let s_o = (1.0 - mu_o * mu_o).max(0.0).sqrt();
                let wo = [s_o, 0.0, *mu_o];
                let inv = divide_by.map(|g| g(wo).map(|x| 1.0 / x));
                cq.fill(0.0);
                for ((ph, w_k), cs) in phi.iter().zip(&cosq) {
                    let (sp, cp) = ph.sin_cos();
                    let mut k = brdf.kernel_local([s_i * cp, s_i * sp, mu_i], wo);
                    if let Some(inv) = inv {
                        k = [k[0] * inv[0], k[1] * inv[1], k[2] * inv[2]];
                    }
                    for q in 0..=qmax {
                        let f = w_k * cs[q];
                        for c in 0..ch {
                            cq[q * ch + c] += f * k[c];
                        }
                    }
                }
                for q in 0..=qmax {
                    for p in q..=qmax {
                        let parity = if normal { if (p + q) % 2 == 0 { 2.0 } else { 0.0 } } else { 1.0 };
                        let f = w_o * parity * pv[q * (qmax + 1) + p];
                        for c in 0..ch {
                            t[(p * (qmax + 1) + q) * ch + c] += f * cq[q * ch + c];
                        }
                    }
                }
            }
            // Times w_i and P̄_l^q(μ_i), for every l: return the node's contribution.
            let mut pl = vec![0.0; (qmax + 1) * (lmax + 1)];
            legendre_normalized(lmax, qmax, mu_i, &mut pl);
            let mut contrib = vec![0.0; np * (lmax + 1) * ch];
            for p in 0..=qmax {
                for q in 0..=p {
                    for l in q..=lmax {
                        let f = 2.0 * PI * w_i * pl[q * (lmax + 1) + l];
                        for c in 0..ch {
                            contrib[((p * (qmax + 1) + q) * (lmax + 1) + l) * ch + c] = f * t[(p * (qmax + 1) + q) * ch + c];
                        }
                    }
                }
            }
            contrib
        })
        .collect();
    let mut out = BrdfCoeffs::zeros(lmax, view_lmax, channels);
    for c in per_node {
        for (a, b) in out.data.iter_mut().zip(c) {
            *a += b;
        }
    }
    out
}

/// The closed form for the pure normalized Phong lobe (zonal about the map's axis):
/// `ρ̂_l00 = √(4π) c_l / Λ_l`.
pub fn phong_closed_form(s: f64, lmax: usize, view_lmax: usize) -> Result<BrdfCoeffs, GlossyError> {
    let c = phong_factors(s, lmax)?;
    let mut out = BrdfCoeffs::zeros(lmax, view_lmax, 1);
    for (l, cl) in c.iter().enumerate() {
        out.set(l, 0, 0, 0, (4.0 * PI).sqrt() * cl / lambda(l));
    }
    Ok(out)
}

type CacheKey = (String, usize, usize);

fn cache() -> &'static Mutex<HashMap<CacheKey, Arc<BrdfCoeffs>>> {
    static CACHE: OnceLock<Mutex<HashMap<CacheKey, Arc<BrdfCoeffs>>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// `ρ̂_lpq` of `brdf` up to `(lmax, view_lmax)`: the closed form for pure Phong, the quadrature
/// otherwise — of `ρ̂ / F(N·V)` for a microfacet BRDF with a Fresnel view factor
/// ([`Brdf::view_fresnel`]; [`BrdfCoeffs::view_fresnel`] says so); cached in memory, keyed by the canonical spec and the orders. Only an exact key is
/// served from the cache: the quadrature's rule depends on the orders, so a truncated
/// higher-order set would differ in the last bits, and which one was cached depends on the
/// process's history. The result is a function of `(brdf, lmax, view_lmax)` alone (the same
/// map bit for bit in the CLI, in Python and on any worker).
pub fn coefficients(brdf: &Brdf, lmax: usize, view_lmax: usize) -> Result<Arc<BrdfCoeffs>, GlossyError> {
    if lmax > MAX_LIGHT_LMAX {
        return Err(GlossyError::Invalid(format!("the lighting degree P_L = {lmax} is out of range (at most {MAX_LIGHT_LMAX})")));
    }
    if view_lmax > MAX_VIEW_LMAX {
        return Err(GlossyError::Invalid(format!("the view degree P_B = {view_lmax} is out of range (at most {MAX_VIEW_LMAX})")));
    }
    let key = (brdf.canonical().to_string(), lmax, view_lmax);
    {
        let c = cache().lock().unwrap_or_else(|e| e.into_inner());
        if let Some(v) = c.get(&key) {
            return Ok(v.clone());
        }
    }
    let rule = QuadratureRule::for_brdf(brdf, lmax, view_lmax);
    let computed = match (brdf.zonal_phong(), brdf.view_fresnel()) {
        (Some(s), _) => phong_closed_form(s, lmax, view_lmax)?,
        // The Fresnel view factor: expand ρ̂ / F(N·V), F multiplied back at the look-up.
        (None, Some(f0)) => {
            let frame = brdf.frame();
            let g = move |wo: [f64; 3]| crate::brdf::schlick(f0, crate::brdf::local_cos_view(frame, wo));
            let mut c = quadrature_divided(brdf, lmax, view_lmax, &rule, Some(&g));
            c.view_factor = Some((frame, f0));
            c
        }
        (None, None) => quadrature(brdf, lmax, view_lmax, &rule),
    };
    let v = Arc::new(computed);
    cache().lock().unwrap_or_else(|e| e.into_inner()).insert(key, v.clone());
    Ok(v)
}

/// The estimated relative errors of a reflection map with orders `(lmax, view_lmax)` and `n`
/// grid steps over [0, π] (see the module doc), from coefficients computed to higher orders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorEstimate {
    /// From dropping l > P_L or p > P_B (flat lighting spectrum).
    pub truncation: f64,
    /// From bilinear interpolation of the grid.
    pub interpolation: f64,
}

impl ErrorEstimate {
    pub fn total(&self) -> f64 {
        self.truncation.hypot(self.interpolation)
    }
}

/// The band energies `E_l = Σ_m L²_lm` the error model assumes for the lighting.
#[derive(Clone, Debug, PartialEq)]
pub enum Spectrum {
    /// `E_l ∝ (l+1)^−decay`; 0 is flat, the worst case for dropping bands among spectra that do
    /// not increase with l.
    PowerLaw(f64),
    /// Measured band energies `E_0, E_1, …` (e.g. of the lighting being filtered, summed over
    /// channels), continued beyond the last by a power law fitted to the upper half (its
    /// exponent clamped to [0, 4]).
    Bands(Vec<f64>),
    /// The lighting itself ([`Spectrum::of`]): its band energies (as [`Spectrum::Bands`]) and its
    /// coefficients, from which the per-direction error model evaluates the truncated bands at
    /// every map axis ([`directional_estimate`]). Bands above the coefficients' lmax are
    /// continued as for `Bands` and bounded in the worst case.
    Lighting { bands: Vec<f64>, coeffs: Arc<shlight_sh::ShCoeffs> },
}

impl Spectrum {
    /// The band energies of RGB (or any) lighting coefficients, summed over channels.
    pub fn of(light: &shlight_sh::ShCoeffs) -> Spectrum {
        let bands = (0..=light.lmax()).map(|l| light.band_energy(l).iter().sum()).collect();
        Spectrum::Lighting { bands, coeffs: Arc::new(light.clone()) }
    }

    /// The measured band energies, if any.
    fn bands(&self) -> Option<&[f64]> {
        match self {
            Spectrum::PowerLaw(_) => None,
            Spectrum::Bands(b) | Spectrum::Lighting { bands: b, .. } => Some(b),
        }
    }

    /// `E_l` (relative).
    pub fn weight(&self, l: usize) -> f64 {
        match self {
            Spectrum::PowerLaw(d) => (l as f64 + 1.0).powf(-d),
            Spectrum::Bands(b) | Spectrum::Lighting { bands: b, .. } => {
                if l < b.len() {
                    return b[l];
                }
                let (exp, last) = self.tail_law();
                last * ((l as f64 + 1.0) / b.len() as f64).powf(-exp)
            }
        }
    }

    /// `(exponent, E at the last band)` of the continuation of measured bands.
    fn tail_law(&self) -> (f64, f64) {
        let Some(b) = self.bands() else { return (0.0, 1.0) };
        let n = b.len();
        let last = b.last().copied().unwrap_or(0.0).max(1e-300);
        if n < 4 {
            return (2.0, last);
        }
        let (mut sx, mut sy, mut sxx, mut sxy, mut k) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (l, e) in b.iter().enumerate().skip(n / 2) {
            if *e <= 0.0 {
                continue;
            }
            let (x, y) = (((l + 1) as f64).ln(), e.ln());
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            k += 1.0;
        }
        let slope = if k >= 2.0 { (k * sxy - sx * sy) / (k * sxx - sx * sx) } else { -2.0 };
        ((-slope).clamp(0.0, 4.0), last)
    }
}

/// Error estimate of orders `(lmax, view_lmax)` and grid size `n` from probe coefficients, for
/// a lighting of the given spectrum.
pub fn estimate_error(probe: &BrdfCoeffs, lmax: usize, view_lmax: usize, n: usize, spectrum: &Spectrum) -> ErrorEstimate {
    let h = PI / n.max(1) as f64;
    let (mut total, mut dropped, mut interp) = (0.0, 0.0, 0.0);
    for p in 0..=probe.view_lmax {
        for q in 0..=p {
            for l in q..=probe.lmax {
                let e = probe.energy(l, p, q) * spectrum.weight(l);
                total += e;
                if l > lmax || p > view_lmax {
                    dropped += e;
                } else {
                    let b = BILINEAR_CONSTANT * (h * l as f64).powi(2);
                    interp += e * b * b;
                }
            }
        }
    }
    if total == 0.0 {
        return ErrorEstimate { truncation: 0.0, interpolation: 0.0 };
    }
    ErrorEstimate { truncation: (dropped / total).sqrt(), interpolation: (interp / total).sqrt() }
}

// ---------------------------------------------------------------------------------------------
// The per-direction error model (issue 14): what `--epsilon` means.
// ---------------------------------------------------------------------------------------------

/// The default target ε of the automatic choice (`--epsilon`): a mean relative error of 3 % over
/// the map's axes, and a largest error of ε/3 = 1 % of the map's peak ([`PEAK_FRACTION`]).
pub const DEFAULT_EPSILON: f64 = 0.03;
/// The largest error the choice allows, as a fraction of ε, relative to the map's peak.
pub const PEAK_FRACTION: f64 = 1.0 / 3.0;
/// In relative errors a value below this fraction of the peak counts as this fraction (the
/// floor of `shlight compare`): a near-black axis does not make the mean meaningless.
pub const RELATIVE_FLOOR: f64 = 0.001;
/// Shares of the per-direction budget (both measures) for a spectrum without coefficients (the
/// worst-case model of the view average): truncating the lighting at P_L, and bilinear
/// interpolation of the grid; the remaining 0.2 is left to the view truncation (P_B, chosen by
/// the energy model). With the lighting's coefficients see [`TRUNCATION_SPLITS`].
pub const DIRECTION_TRUNCATION_SHARE: f64 = 0.5;
pub const DIRECTION_INTERPOLATION_SHARE: f64 = 0.3;
/// With the lighting's coefficients, the shares of ε (both measures) tried for the truncation
/// (lighting and view together, per pair); the grid gets what the truncation leaves.
pub const TRUNCATION_SPLITS: [f64; 3] = [0.5, 0.7, 0.85];
/// The energy (RMS) target that still chooses P_B, as a fraction of ε (0.02 at the default ε,
/// the old default of the RMS criterion).
pub const RMS_FRACTION: f64 = 2.0 / 3.0;
/// A band whose gain is below this fraction of band 0's is negligible: the lighting is needed
/// up to the last band above it ([`lighting_lmax_for`]).
pub const NEGLIGIBLE_GAIN: f64 = 3e-4;

/// The zonal-equivalent gains `g_l` of a BRDF: its map **averaged over views** at axis d is
/// `Σ_l g_l L_l(d)`, with `L_l(d) = Σ_m L_lm y_lm(d)` the lighting's band-l field and
/// `g_l = Λ_l ρ̂_l00 / √(4π)` (only p = 0 survives the average over ω_o, and
/// `L'_l0(d) = Λ_l L_l(d)`); channels averaged. For pure Phong `g_l = c_l` exactly, and the map is
/// this at every view. The per-pair model uses them for the lighting bands beyond the lighting's
/// coefficients (a worst-case bound of the view average) and, without coefficients, for all.
///
/// With a Fresnel view factor ([`BrdfCoeffs::view_fresnel`]) the coefficients are those of
/// `ρ̂̃ = ρ̂ / F`, and the view average is that of `F ρ̂̃`: F depends on the view's polar angle
/// alone (zonal in ω_o), so `∫ F y_pq dω_o` vanishes unless q = 0 and the kernel's own p = 0
/// coefficient is `Σ_p ρ̂̃_lp0 G_p / √(4π)` with `G_p = ∫ F(ω_o) y_p0(ω_o) dω_o` (to the
/// coefficients' view degree; [`view_factor_moments`]).
pub fn zonal_gains(c: &BrdfCoeffs) -> Vec<f64> {
    let ch = c.channels();
    let moments = c.view_fresnel().map(|_| view_factor_moments(c));
    (0..=c.lmax())
        .map(|l| {
            let sum: f64 = (0..ch)
                .map(|k| match &moments {
                    None => c.get(l, 0, 0, k),
                    Some(g) => (0..=c.view_lmax()).map(|p| c.get(l, p, 0, k) * g[p][k.min(2)]).sum::<f64>() / (4.0 * PI).sqrt(),
                })
                .sum();
            lambda(l) * sum / (ch as f64 * (4.0 * PI).sqrt())
        })
        .collect()
}

/// `G_p = ∫ F(ω_o) y_p0(ω_o) dω_o = 2π ∫ F(μ) P̄_p(μ) dμ` per channel for `p ≤ P_B` of the view
/// factor of `c` (Gauss–Legendre in μ on each half, 64 nodes: F is a polynomial of N·V, which is
/// `√((1+μ)/2)` in the reflection frame and `|μ|` in the even ones); `√(4π) δ_p0` without one.
pub fn view_factor_moments(c: &BrdfCoeffs) -> Vec<[f64; 3]> {
    let pb = c.view_lmax();
    let mut out = vec![[0.0; 3]; pb + 1];
    let Some((frame, f0)) = c.view_factor else {
        out[0] = [(4.0 * PI).sqrt(); 3];
        return out;
    };
    let (x, w) = gauss_legendre(64);
    let mut pl = vec![0.0; pb + 1];
    for (lo, hi) in [(-1.0, 0.0), (0.0, 1.0)] {
        for (xi, wi) in x.iter().zip(&w) {
            let mu: f64 = 0.5 * (lo + hi) + 0.5 * (hi - lo) * xi;
            let wt = 0.5 * (hi - lo) * wi * 2.0 * PI;
            // N·V of the view coordinate (its azimuth does not matter): √((1+μ)/2) in the
            // reflection frame, the even extension |μ| in the others.
            let s = (1.0 - mu * mu).max(0.0).sqrt();
            let g = crate::brdf::schlick(f0, crate::brdf::local_cos_view(frame, [s, 0.0, mu]));
            legendre_normalized(pb, 0, mu, &mut pl);
            for p in 0..=pb {
                for k in 0..3 {
                    out[p][k] += wt * g[k] * pl[p];
                }
            }
        }
    }
    out
}

/// The highest lighting order [`lighting_lmax_for`] asks for: 96 (Phong s = 256 asks for 64;
/// the microfacet models' slowly decaying gains would otherwise ask for the 160 of
/// [`MAX_LIGHT_LMAX`]: GGX α = 0.1 still has 4·10⁻³ of band 0 at l = 96). 64 until the view
/// convergence study of issue 14 (docs/glossy.md, "Largest error against view degree"): at 64,
/// α = 0.1 maps are limited by the lighting degree (mean relative error 7.3 % on the lat-long
/// Grace probe at the default orders, 3.3 % at 96), at twice the build time.
pub const MAX_AUTO_LIGHT_LMAX: usize = 96;

/// How far the BRDF's probe coefficients grow by doubling before they stop even though their
/// gains are not yet negligible ([`lighting_lmax_for`], [`choose_orders`]; the last doubling may
/// pass it: GGX α = 0.1 stops at 100). Kept at the 64 the probe had before
/// [`MAX_AUTO_LIGHT_LMAX`] became 96, so that the error model of a given lighting is unchanged.
const PROBE_GROWTH_LMAX: usize = 64;

/// The last band whose gain is at least [`NEGLIGIBLE_GAIN`] of band 0's, plus one, from
/// coefficients `c`.
fn needed_lmax(gains: &[f64]) -> usize {
    let g0 = gains[0].abs().max(1e-300);
    gains.iter().rposition(|g| g.abs() >= NEGLIGIBLE_GAIN * g0).map_or(0, |l| l + 1).min(gains.len() - 1)
}

/// The BRDF's coefficients to orders high enough that the bands beyond carry no weight: the
/// view degree 16 (0 for a view-independent kernel; at least `view_lmax`), the lighting degree
/// grown from `10/w` (w the lobe width) until every gain of the last quarter is below
/// [`NEGLIGIBLE_GAIN`] of band 0's (and beyond `lmax + 8`), at most [`MAX_LIGHT_LMAX`].
fn probe_coefficients(brdf: &Brdf, lmax: Option<usize>, view_lmax: Option<usize>) -> Result<Arc<BrdfCoeffs>, GlossyError> {
    let probe_p = if brdf.view_independent() { view_lmax.unwrap_or(0) } else { MAX_VIEW_LMAX.max(view_lmax.unwrap_or(0)) };
    let w = brdf.lobe_width();
    let mut probe_l = ((10.0 / w).ceil() as usize).clamp(16, MAX_LIGHT_LMAX).max(lmax.map(|l| l + 8).unwrap_or(0)).min(MAX_LIGHT_LMAX);
    loop {
        let c = coefficients(brdf, probe_l, probe_p)?;
        let g = zonal_gains(&c);
        let tail = g[probe_l * 3 / 4..].iter().fold(0.0f64, |a, b| a.max(b.abs()));
        if tail < NEGLIGIBLE_GAIN * g[0].abs() || probe_l >= PROBE_GROWTH_LMAX.max(lmax.unwrap_or(0) + 8) {
            return Ok(c);
        }
        probe_l = (probe_l * 2).min(MAX_LIGHT_LMAX);
    }
}

/// The lighting degree a map of `brdf` can use: the last band whose zonal-equivalent gain is at
/// least [`NEGLIGIBLE_GAIN`] of band 0's, plus one. Project the lighting to this order (at
/// least) before [`choose_orders`] so that its per-direction estimate sees every band that
/// matters; bands beyond the lighting given are bounded in the worst case instead.
pub fn lighting_lmax_for(brdf: &Brdf) -> Result<usize, GlossyError> {
    Ok(needed_lmax(&zonal_gains(&*probe_coefficients(brdf, None, None)?)).min(MAX_AUTO_LIGHT_LMAX))
}

/// The luminance of one coefficient's channels (Rec. 709 weights for 3, the mean otherwise).
fn luminance(c: &[f64]) -> f64 {
    match c.len() {
        1 => c[0],
        3 => shlight_sh::irradiance::LUMINANCE.iter().zip(c).map(|(w, v)| w * v).sum(),
        n => c.iter().sum::<f64>() / n as f64,
    }
}

/// `n` directions of a Fibonacci spiral, uniform in solid angle (each stands for `4π/n`).
pub fn fibonacci_directions(n: usize) -> Vec<[f64; 3]> {
    let golden = PI * (3.0 - 5.0f64.sqrt());
    (0..n)
        .map(|k| {
            let z = 1.0 - (2.0 * k as f64 + 1.0) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let (s, c) = (golden * k as f64).sin_cos();
            [r * c, r * s, z]
        })
        .collect()
}

/// The per-direction error estimate of a map ([`directional_estimate`]), luminance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionalEstimate {
    /// Mean over (axis, view) pairs (axes uniform in solid angle, views uniform in the view
    /// coordinate) of `|error| / max(value, 0.1 % of the peak)`: truncation at (P_L, P_B) (after
    /// clamping at 0) plus bilinear interpolation.
    pub mean_relative: f64,
    /// The largest `|error|` over the pairs over the map's peak.
    pub max_over_peak: f64,
    /// The two parts of both measures: `[truncation, interpolation]`.
    pub mean_parts: [f64; 2],
    pub max_parts: [f64; 2],
    /// What clamping the truncated map at 0 adds back, `Σ max(−B̂, 0) / Σ B` over the axes (an
    /// upper bound on the energy clamping changes; clamping never increases the error at an
    /// axis whose true value is ≥ 0).
    pub clamped: f64,
    /// True when evaluated on the lighting's own band fields up to every band that matters;
    /// false when some bands (beyond the lighting's lmax) or the whole estimate (a spectrum
    /// without coefficients) are a worst-case bound `Σ_l |g_l| √((2l+1) E_l / 4π)` (the
    /// largest value a band of energy E_l can take at any direction, reached at a point source).
    pub from_lighting: bool,
    /// The view degree the per-pair series was summed to (the probe's, 16; 0 for view-independent
    /// lobes and for a spectrum without coefficients): view bands above it are not in the estimate.
    pub view_seen_to: usize,
}

/// The exact truncated series of the map at sample (axis, view) pairs, for every `(P_L, P_B)`
/// at once (issue 14: the view truncation seen per direction).
///
/// At a pair (axis d = (α, β), view coordinate ω_o in d's frame) the map is
/// `B(d, ω_o) = Σ_{l,p} c_lp`, `c_lp = Σ_{|q| ≤ min(l,p)} y_pq(ω_o) ρ̂_lp|q| L'_lq(d)` with
/// `L' = D(R_d)ᵀ L` the lighting in the axis frame (luminance; per channel for a coloured BRDF).
/// A map of orders `(P_L, P_B)` is the partial sum over `l ≤ P_L, p ≤ P_B`, so 2-D prefix sums
/// of `c_lp` give every candidate in O(1) per pair; the reference is the sum to the probe's
/// orders. `L'_lq = Σ_m d^l_mq g_lm` with `d^l = D(Ry(α))` (one rotation per row of axes) and
/// `g = D(Rz(β))ᵀ L` (for m > 0: `g_lm = L_lm cos mβ + L_l,−m sin mβ`,
/// `g_l,−m = L_l,−m cos mβ − L_lm sin mβ`), as in `shrm::build`.
struct PairSums {
    n_pairs: usize,
    /// Lighting bands `0..=lk` and view bands `0..=pk` per pair.
    lk: usize,
    pk: usize,
    /// `[k (pk+1)(lk+1) + p (lk+1) + l] = Σ_{p' ≤ p, l' ≤ l} c_l'p'` at pair k.
    sum: Vec<f64>,
    /// The same of `l'(l'+1) c_l'p'` (minus the Laplacian over the axes, band by band).
    lap: Vec<f64>,
}

/// Rows of equal solid angle in the axis sample, and samples per row (fewer for large orders,
/// at least 16 per row).
const PAIR_ROWS: usize = 48;
const PAIR_PER_ROW: usize = 64;

/// The view coordinate (in the axis frame) of a view drawn in the measure the error targets:
/// the reflection frame, V uniform over the sphere (μ_o = R·V uniform, the pixel measure of a
/// sphere image); reflection-normal, N = (R + V)/|R + V| for the same V; the normal frame, V
/// uniform over the upper hemisphere.
fn sample_view_coordinate(frame: Frame, u1: f64, u2: f64) -> [f64; 3] {
    let ph = 2.0 * PI * u2;
    let uniform = |mu: f64| {
        let s = (1.0 - mu * mu).max(0.0).sqrt();
        [s * ph.cos(), s * ph.sin(), mu]
    };
    match frame {
        Frame::Reflection => uniform(2.0 * u1 - 1.0),
        Frame::Normal => uniform(u1),
        Frame::ReflectionNormal => {
            // Keep V off the single point −R where N is undefined.
            let v = uniform((2.0 * u1 - 1.0).max(-1.0 + 1e-9));
            let h = [v[0], v[1], v[2] + 1.0];
            let l = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            [h[0] / l, h[1] / l, h[2] / l]
        }
    }
}

/// `c_lp` at one pair: `out[p (lk+1) + l]`. `slots`: per output slot, the lighting coefficients
/// (to `lk`), the BRDF channel and its weight in the luminance; `rot` is `D(Ry(α))` of the axis' row;
/// `scale` the view factor per BRDF channel at `wo` (1 without one: [`BrdfCoeffs::view_factor_at`]).
#[allow(clippy::too_many_arguments)]
fn pair_terms(slots: &[(Vec<f64>, usize, f64)], rot: &shlight_sh::rotation::ShRotation, probe: &BrdfCoeffs, lk: usize, pk: usize, beta: f64, wo: [f64; 3], scale: [f64; 3], out: &mut [f64]) {
    let mut y = vec![0.0; num_coeffs(pk)];
    shlight_sh::eval_basis(pk, wo, &mut y).expect("pk <= 16");
    out.fill(0.0);
    let mut g = vec![0.0; 2 * lk + 1];
    let mut lq = vec![0.0; 2 * pk + 1];
    let cs: Vec<(f64, f64)> = (0..=lk).map(|m| (m as f64 * beta).sin_cos()).collect();
    for (light, bc, weight) in slots {
        for l in 0..=lk {
            let li = l as i64;
            // g = D(Rz(β))ᵀ L in band l, at index m + l.
            g[l] = light[l * (l + 1)];
            for m in 1..=li {
                let (s, c) = cs[m as usize];
                let (lp, lm) = (light[l * (l + 1) + m as usize], light[l * (l + 1) - m as usize]);
                g[(li + m) as usize] = lp * c + lm * s;
                g[(li - m) as usize] = lm * c - lp * s;
            }
            let band = rot.band(l);
            let w = 2 * l + 1;
            let qm = l.min(pk) as i64;
            for q in -qm..=qm {
                let col = (q + li) as usize;
                lq[(q + pk as i64) as usize] = (0..w).map(|mi| band[mi * w + col] * g[mi]).sum();
            }
            for p in 0..=pk {
                let qp = l.min(p) as i64;
                let mut s = 0.0;
                for q in -qp..=qp {
                    let r = probe.get(l, p, q as i32, *bc);
                    if r != 0.0 {
                        s += y[((p * (p + 1)) as i64 + q) as usize] * r * lq[(q + pk as i64) as usize];
                    }
                }
                out[p * (lk + 1) + l] += weight * scale[*bc] * s;
            }
        }
    }
}

impl PairSums {
    fn new(coeffs: &shlight_sh::ShCoeffs, probe: &BrdfCoeffs, frame: Frame, view_independent: bool) -> Result<PairSums, GlossyError> {
        let lk = coeffs.lmax().min(probe.lmax());
        let pk = if view_independent { 0 } else { probe.view_lmax() };
        let cell = (lk + 1) * (pk + 1);
        let mut per_row = PAIR_PER_ROW;
        while per_row > 16 && PAIR_ROWS * per_row * cell > 4_000_000 {
            per_row /= 2;
        }
        let (lch, bch) = (coeffs.channels(), probe.channels());
        let out = lch.max(bch);
        let w: Vec<f64> = if out == 3 { shlight_sh::irradiance::LUMINANCE.to_vec() } else { vec![1.0 / out as f64; out] };
        let nk = num_coeffs(lk);
        let raw = coeffs.as_slice();
        let chan = |i: usize, c: usize| raw[i * lch + if lch == 1 { 0 } else { c }];
        let slots: Vec<(Vec<f64>, usize, f64)> = if bch == 1 {
            vec![((0..nk).map(|i| (0..out).map(|c| w[c] * chan(i, c)).sum()).collect(), 0, 1.0)]
        } else {
            (0..out).map(|c| ((0..nk).map(|i| chan(i, c)).collect(), c, w[c])).collect()
        };
        let rows: Vec<Vec<f64>> = (0..PAIR_ROWS)
            .into_par_iter()
            .map(|j| -> Result<Vec<f64>, GlossyError> {
                let alpha = (1.0 - (2 * j + 1) as f64 / PAIR_ROWS as f64).clamp(-1.0, 1.0).acos();
                let rot = shlight_sh::rotation::ShRotation::from_matrix(lk, &shlight_sh::rotation::matrix_from_euler_zyz(0.0, alpha, 0.0))?;
                let mut rng = shlight_sh::rng::Rng::stream(14, j as u64);
                let mut row = vec![0.0; per_row * cell];
                for (s, chunk) in row.chunks_mut(cell).enumerate() {
                    let beta = 2.0 * PI * (s as f64 + rng.next_f64()) / per_row as f64;
                    let wo = sample_view_coordinate(frame, rng.next_f64(), rng.next_f64());
                    pair_terms(&slots, &rot, probe, lk, pk, beta, wo, probe.view_factor_at(wo), chunk);
                }
                Ok(row)
            })
            .collect::<Result<_, _>>()?;
        // The terms, turned into their 2-D prefix sums in place.
        let mut sum = rows.concat();
        let n_pairs = PAIR_ROWS * per_row;
        let mut lap = vec![0.0; sum.len()];
        for k in 0..n_pairs {
            let b = k * cell;
            for p in 0..=pk {
                let (mut rs, mut rl) = (0.0, 0.0);
                for l in 0..=lk {
                    let i = b + p * (lk + 1) + l;
                    rs += sum[i];
                    rl += (l * (l + 1)) as f64 * sum[i];
                    let (up_s, up_l) = if p > 0 { (sum[i - (lk + 1)], lap[i - (lk + 1)]) } else { (0.0, 0.0) };
                    sum[i] = rs + up_s;
                    lap[i] = rl + up_l;
                }
            }
        }
        Ok(PairSums { n_pairs, lk, pk, sum, lap })
    }

    /// `(full, truncated at (p_l, p_b), l(l+1)-weighted truncated)` at pair k.
    #[inline]
    fn at(&self, k: usize, p_l: usize, p_b: usize) -> (f64, f64, f64) {
        let cell = (self.lk + 1) * (self.pk + 1);
        let b = k * cell;
        let i = b + p_b.min(self.pk) * (self.lk + 1) + p_l.min(self.lk);
        (self.sum[b + cell - 1], self.sum[i], self.lap[i])
    }
}

/// The per-direction error model: the exact truncated series at sample (axis, view) pairs
/// ([`PairSums`], with lighting coefficients), the worst-case amplitudes of the bands beyond
/// them; built once per [`choose_orders`].
struct DirectionModel {
    gains: Vec<f64>,
    /// Lighting bands known per pair, `≤ gains.len() − 1`.
    known: usize,
    pairs: Option<PairSums>,
    /// Worst-case amplitude `√((2l+1) E_l / 4π)` of every band (luminance units), used beyond `known`.
    amplitude: Vec<f64>,
}

impl DirectionModel {
    fn new(spectrum: &Spectrum, probe: &BrdfCoeffs, frame: Frame, view_independent: bool) -> Result<DirectionModel, GlossyError> {
        let gains = zonal_gains(probe);
        let top = gains.len() - 1;
        let (known, pairs, scale) = match spectrum {
            Spectrum::Lighting { coeffs, .. } => {
                let known = coeffs.lmax().min(top);
                let pairs = PairSums::new(coeffs, probe, frame, view_independent)?;
                // Luminance over channel-summed energy in the upper known bands, for the worst case beyond.
                let ch = coeffs.channels();
                let lum: Vec<f64> = (0..num_coeffs(known)).map(|i| luminance(&coeffs.as_slice()[i * ch..(i + 1) * ch])).collect();
                let (mut ey, mut e) = (0.0, 0.0);
                for l in known / 2..=known {
                    ey += (l * l..(l + 1) * (l + 1)).map(|i| lum[i] * lum[i]).sum::<f64>();
                    e += spectrum.weight(l);
                }
                (known, Some(pairs), if e > 0.0 { ey / e } else { 1.0 })
            }
            _ => (0, None, 1.0),
        };
        let amplitude = (0..=top).map(|l| ((2 * l + 1) as f64 * scale * spectrum.weight(l) / (4.0 * PI)).sqrt()).collect();
        Ok(DirectionModel { gains, known, pairs, amplitude })
    }

    /// The first band the pair sums do not see, for a truncation at `from`.
    fn unseen_start(&self, from: usize) -> usize {
        if self.pairs.is_some() {
            from.max(self.known) + 1
        } else {
            from + 1
        }
    }

    /// Worst-case error of the bands `l > from` that the pair sums do not see (at any one
    /// direction).
    fn unseen(&self, from: usize) -> f64 {
        (self.unseen_start(from)..self.gains.len()).map(|l| self.gains[l].abs() * self.amplitude[l]).sum()
    }

    /// RMS over the sphere of the same bands' error: `√(Σ g_l² E_l / 4π)` exactly (the band
    /// fields are orthogonal), `amplitude_l² / (2l+1) = E_l / 4π`.
    fn unseen_rms(&self, from: usize) -> f64 {
        (self.unseen_start(from)..self.gains.len()).map(|l| (self.gains[l] * self.amplitude[l]).powi(2) / (2 * l + 1) as f64).sum::<f64>().sqrt()
    }

    /// The estimate of a map of orders `(p_l, p_b)` on `n` grid steps.
    fn estimate(&self, p_l: usize, p_b: usize, n: usize) -> DirectionalEstimate {
        let h2 = (PI / n.max(1) as f64).powi(2) / 8.0;
        let Some(pairs) = &self.pairs else {
            // Worst case over directions, relative to the mean value (≤ the peak); the view
            // truncation is not seen (left to the energy model).
            let mean = (self.gains[0] * self.amplitude[0]).abs().max(1e-300);
            let t = self.unseen(p_l) / mean;
            let lap: f64 = (0..=p_l.min(self.gains.len() - 1)).map(|l| (l * (l + 1)) as f64 * self.gains[l].abs() * self.amplitude[l]).sum();
            let i = h2 * lap / mean;
            return DirectionalEstimate { mean_relative: t + i, max_over_peak: t + i, mean_parts: [t, i], max_parts: [t, i], clamped: 0.0, from_lighting: false, view_seen_to: 0 };
        };
        let np = pairs.n_pairs;
        // (A physical lighting has `full ≥ 0` everywhere; a signed one, as in tests, is measured
        // as a signed series, unclamped where its value is negative.)
        let peak = (0..np).fold(0.0f64, |a, k| a.max(pairs.at(k, 0, 0).0.abs())).max(1e-300);
        // The bands not seen per pair: at most `unseen` anywhere (the peak measure); in the
        // mean, by Cauchy–Schwarz over the sphere, mean(|e|/den) ≤ RMS(e) · √mean(1/den²).
        let unseen = self.unseen(p_l);
        let floor = RELATIVE_FLOOR * peak;
        let (mut mt, mut mi, mut mx, mut xt, mut xi, mut neg, mut pos, mut inv2) = (0.0, 0.0, 0.0f64, 0.0f64, 0.0f64, 0.0, 0.0, 0.0);
        for k in 0..np {
            let (full, trunc, lap) = pairs.at(k, p_l, p_b);
            let interp = h2 * lap.abs();
            let shown = if full >= 0.0 { trunc.max(0.0) } else { trunc };
            let seen = (shown - full).abs();
            let et = seen + unseen;
            let den = full.abs().max(floor);
            inv2 += 1.0 / (den * den);
            mt += seen / den;
            mi += interp / den;
            xt = xt.max(et);
            xi = xi.max(interp);
            mx = mx.max(et + interp);
            neg += (-trunc).max(0.0);
            pos += full.max(0.0);
        }
        let nd = np as f64;
        mt += nd * self.unseen_rms(p_l) * (inv2 / nd).sqrt();
        DirectionalEstimate {
            mean_relative: (mt + mi) / nd,
            max_over_peak: mx / peak,
            mean_parts: [mt / nd, mi / nd],
            max_parts: [xt / peak, xi / peak],
            clamped: if pos > 0.0 { neg / pos } else { 0.0 },
            from_lighting: unseen <= 1e-3 * floor,
            view_seen_to: pairs.pk,
        }
    }

    /// The largest lighting band an automatic P_L considers.
    fn top(&self) -> usize {
        if self.pairs.is_some() {
            self.known
        } else {
            self.gains.len() - 1
        }
    }

    /// The smallest P_L whose truncation (lighting and view, at `p_b`) meets `share` of ε in
    /// both measures; the P_L with the smallest worst ratio when none does (and false).
    fn smallest_lmax(&self, p_b: usize, epsilon: f64, share: f64) -> (usize, bool) {
        let (tm, tx) = (share * epsilon, share * PEAK_FRACTION * epsilon);
        // No further than the bands the pair sums know (beyond, the worst-case bound of the
        // unseen bands does not shrink with P_L).
        let mut best = (f64::INFINITY, 0);
        for l in 0..=self.top() {
            let e = self.estimate(l, p_b, 1 << 20);
            if e.mean_parts[0] <= tm && e.max_parts[0] <= tx {
                return (l, true);
            }
            let r = (e.mean_parts[0] / tm).max(e.max_parts[0] / tx);
            if r < 0.99 * best.0 {
                best = (r, l);
            }
        }
        (best.1, false)
    }

    /// The smallest grid whose interpolation fits what the truncation leaves of ε in both
    /// measures at `(p_l, p_b)` (the interpolation estimate scales as `1/n²`); at least what
    /// `share_floor` of ε would need.
    /// With `peak` false only the mean measure sets the grid (the fallback of a map that misses
    /// anyway: a finer grid does not mend a truncation the model cannot fully see).
    fn grid_for(&self, p_l: usize, p_b: usize, epsilon: f64, share_floor: f64, peak: bool) -> usize {
        let e = self.estimate(p_l, p_b, 1);
        let t = self.estimate(p_l, p_b, 1 << 20);
        let left_m = (epsilon - t.mean_parts[0]).max(share_floor * epsilon);
        let left_x = (PEAK_FRACTION * epsilon - t.max_parts[0]).max(share_floor * PEAK_FRACTION * epsilon);
        let need = (e.mean_parts[1] / left_m).max(if peak { e.max_parts[1] / left_x } else { 0.0 }).sqrt().ceil();
        need.min(4096.0) as usize
    }

    /// The grid of a candidate that misses ε: [`DirectionModel::grid_for`], except that the
    /// grid's largest error may take [`MISS_GRID_FRACTION`] of the truncation's where that is
    /// more than the target leaves. The truncation's largest error is taken as at least the
    /// estimate two view degrees below the probe's (`probe_p − 2`): the model sees no view degree
    /// above the probe's, so at `p_b = probe_p` its own estimate lacks exactly what the last
    /// degrees still change (GGX α = 0.3, F0 0.9, lat-long Grace probe, P_L 33: 0.77 % of the
    /// peak at P_B 16, 5.4 % at 14; measured 4.7 %). A grid finer than a fraction of that does
    /// not lower the measured error and costs memory as `N²` (docs/glossy.md, "Default accuracy").
    fn grid_for_miss(&self, p_l: usize, p_b: usize, probe_p: usize, epsilon: f64, share_floor: f64) -> usize {
        let e = self.estimate(p_l, p_b, 1);
        let t = self.estimate(p_l, p_b, 1 << 20);
        let unseen_view = if probe_p >= 2 { self.estimate(p_l, p_b.min(probe_p - 2), 1 << 20).max_parts[0] } else { 0.0 };
        let floor_x = t.max_parts[0].max(unseen_view);
        let left_m = (epsilon - t.mean_parts[0]).max(share_floor * epsilon);
        let left_x = (PEAK_FRACTION * epsilon - t.max_parts[0]).max(share_floor * PEAK_FRACTION * epsilon).max(MISS_GRID_FRACTION * floor_x);
        let need = (e.mean_parts[1] / left_m).max(e.max_parts[1] / left_x).sqrt().ceil();
        need.min(4096.0) as usize
    }
}

/// For a map that misses ε, the fraction of its truncation's largest error (as
/// [`choose_orders`] bounds it from below) that the grid's interpolation may add in the peak
/// measure.
pub const MISS_GRID_FRACTION: f64 = 1.0 / 3.0;

/// The per-direction estimate of a map of `brdf` with lighting degree `lmax` on `n` grid steps
/// under `spectrum`, at the largest view degree the model sees (16; 0 for view-independent
/// lobes): see [`directional_estimate_at`].
pub fn directional_estimate(brdf: &Brdf, lmax: usize, n: usize, spectrum: &Spectrum) -> Result<DirectionalEstimate, GlossyError> {
    directional_estimate_at(brdf, lmax, MAX_VIEW_LMAX, n, spectrum)
}

/// The per-direction estimate of a map of orders `(lmax, view_lmax)` on `n` grid steps under
/// `spectrum`: with [`Spectrum::Lighting`], the exact truncated series at 768–3072 (axis, view)
/// pairs drawn in the measure ε targets, against the series to the probe orders (view degree 16);
/// else the worst case over directions of the view average.
pub fn directional_estimate_at(brdf: &Brdf, lmax: usize, view_lmax: usize, n: usize, spectrum: &Spectrum) -> Result<DirectionalEstimate, GlossyError> {
    let probe = probe_coefficients(brdf, Some(lmax), None)?;
    Ok(DirectionModel::new(spectrum, &probe, brdf.frame(), brdf.view_independent())?.estimate(lmax, view_lmax, n))
}

/// Orders and grid size for a reflection map, with the estimates they give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrderChoice {
    pub lmax: usize,
    pub view_lmax: usize,
    /// Grid steps over [0, π]: the map has `n + 1` rows in α and `2n` columns in β.
    pub size: usize,
    /// The energy (RMS) estimate over every axis and view.
    pub estimate: ErrorEstimate,
    /// The per-direction estimate (mean relative error and largest error over the peak).
    pub directional: DirectionalEstimate,
    /// The orders of the coefficients the estimate was computed from.
    pub probe_lmax: usize,
    pub probe_view_lmax: usize,
    /// False when the probe's last view bands still matter (the energy model's last band holds a
    /// noticeable share, or the per-pair estimate at view degree 14 is more than ε/4 above the
    /// one at 16): then the estimate, which cannot see beyond the probe's 16, is a lower bound.
    pub reliable: bool,
    /// Whether the estimates meet ε: per direction, mean relative ≤ ε and max ≤ ε/3 of the
    /// peak; RMS ≤ 2ε/3 (false when the storage budget or the order limits stop it).
    pub meets_target: bool,
}

/// Bytes of a map's coefficients: `4 · 3 · (P_B+1)² · (n+1) · 2n` (RGB f32).
pub fn map_bytes(view_lmax: usize, n: usize) -> u64 {
    4 * 3 * ((view_lmax + 1) * (view_lmax + 1)) as u64 * ((n + 1) * 2 * n) as u64
}

/// The default storage budget of an automatically sized map (256 MiB).
pub const DEFAULT_MAX_BYTES: u64 = 256 << 20;

/// Pick `P_L`, `P_B` and the grid size for a target `epsilon` (any of them may be given
/// instead), for a lighting of the given spectrum, within `max_bytes` of coefficients.
///
/// **What ε means.** Over (axis, view) pairs (axes uniformly over the sphere, views uniformly in
/// the map's view coordinate, luminance): the mean of `|error| / max(value, 0.1 % of the peak)`
/// is at most ε and the largest error at most ε/3 of the map's peak, as estimated by
/// [`DirectionalEstimate`] (with [`Spectrum::Lighting`]: the exact truncated series at 3072
/// pairs against the series to the probe orders, view degree 16 — view degrees above 16 are not
/// seen, and [`OrderChoice::reliable`] is false where they still matter; a worst-case bound of
/// the view average otherwise), and the energy (RMS) estimate over every axis and view at most
/// `2ε/3`. For every `P_B` and split of ε ([`TRUNCATION_SPLITS`]) the smallest `P_L` whose
/// truncation meets its share and the smallest grid for the rest (at least the energy
/// criterion's) are tried; the smallest map that meets every target within the budget is taken.
/// When none does, the smallest map within 10 % of the best worst ratio of what the estimate
/// exceeds the floor no candidate can lower by (the truncation at the probe's own orders) to
/// target is taken (grids from both measures, within the budget) and
/// [`OrderChoice::meets_target`] is false. The
/// probe orders grow until the BRDF's gains beyond them are negligible (`P_L ≤ 160`, `P_B ≤ 16`).
pub fn choose_orders(
    brdf: &Brdf,
    epsilon: f64,
    lmax: Option<usize>,
    view_lmax: Option<usize>,
    size: Option<usize>,
    spectrum: &Spectrum,
    max_bytes: u64,
) -> Result<OrderChoice, GlossyError> {
    if let Spectrum::PowerLaw(d) = spectrum {
        if !(0.0..=4.0).contains(d) {
            return Err(GlossyError::Invalid(format!("the lighting spectrum exponent {d} must lie in [0, 4]")));
        }
    }
    if let Some(b) = spectrum.bands() {
        if b.is_empty() || b.iter().any(|e| !e.is_finite() || *e < 0.0) || b.iter().all(|e| *e == 0.0) {
            return Err(GlossyError::Invalid("the lighting's band energies must be finite, >= 0 and not all zero".into()));
        }
    }
    if !(epsilon > 0.0 && epsilon < 1.0) {
        return Err(GlossyError::Invalid(format!("the error target epsilon = {epsilon} must lie in (0, 1)")));
    }
    if let Some(l) = lmax {
        if l > MAX_LIGHT_LMAX {
            return Err(GlossyError::Invalid(format!("--lmax {l} is out of range (at most {MAX_LIGHT_LMAX})")));
        }
    }
    if let Some(p) = view_lmax {
        if p > MAX_VIEW_LMAX {
            return Err(GlossyError::Invalid(format!("--view-lmax {p} is out of range (at most {MAX_VIEW_LMAX})")));
        }
    }
    if let Some(n) = size {
        if !(2..=4096).contains(&n) {
            return Err(GlossyError::Invalid(format!("--size {n} is out of range (2..=4096 grid steps)")));
        }
    }
    let probe = probe_coefficients(brdf, lmax, view_lmax)?;
    let probe_p = probe.view_lmax;
    let model = DirectionModel::new(spectrum, &probe, brdf.frame(), brdf.view_independent())?;
    let rms_epsilon = RMS_FRACTION * epsilon;
    let target = TRUNCATION_SHARE * rms_epsilon;
    // ε_interp(n) = C/n², so the grid follows in closed form.
    let interp_c = |l: usize, p: usize| estimate_error(&probe, l, p, 1, spectrum).interpolation;
    let largest_n = |p: usize| -> usize {
        let mut n = 4096;
        while n > 2 && map_bytes(p, n) > max_bytes {
            n = n * 15 / 16;
        }
        n
    };
    let energy_grid = |l: usize, p: usize| -> usize {
        let need = (interp_c(l, p) / (INTERPOLATION_SHARE * rms_epsilon)).sqrt().ceil() as usize;
        need.max(16).max(l + 1).min(4096).min(largest_n(p)).max(2)
    };
    let trunc = |l: usize, p: usize| estimate_error(&probe, l, p, 1 << 20, spectrum).truncation;
    // An automatic P_L goes no further than the lighting's own coefficients (bands above them
    // are zero in the map whatever P_L says).
    let l_cap = match spectrum {
        Spectrum::Lighting { coeffs, .. } => coeffs.lmax(),
        _ => probe.lmax,
    };
    // The energy (RMS) criterion's P_L at P_B = p, if it can be met.
    let energy_l = |p: usize| -> Option<usize> { (0..=probe.lmax).find(|&l| trunc(l, p) <= target) };
    let meets = |d: &DirectionalEstimate, rms: f64| {
        rms <= rms_epsilon * 1.0001 && d.mean_relative <= epsilon * 1.0001 && d.max_over_peak <= PEAK_FRACTION * epsilon * 1.0001
    };
    let views: Vec<usize> = match view_lmax {
        Some(p) => vec![p],
        None => (0..=probe_p).collect(),
    };
    let mut fallback = false;
    let (l, p, n) = if model.pairs.is_some() {
        // The per-direction model sees both truncations (lighting and view) at every pair: for
        // every P_B and split of ε between truncation and interpolation, the smallest P_L and
        // grid that meet both targets; the smallest map of those (then the lowest P_L).
        let grid = |l: usize, p: usize, floor: f64, peak: bool| -> usize { size.unwrap_or_else(|| model.grid_for(l, p, epsilon, floor, peak).max(energy_grid(l, p)).min(largest_n(p)).max(2)) };
        let mut best: Option<(u64, usize, usize, usize)> = None;
        // What no candidate can lower: the truncation estimate at the probe's own orders (the
        // worst-case bound of the lighting bands beyond the lighting's coefficients, and the
        // energy model's bands beyond the probe). A miss is ranked by what is left above it, so
        // that a constant bound does not make every P_B look alike.
        let floor = model.estimate(l_cap.min(model.top()), probe_p, 1 << 20);
        let rms_floor = estimate_error(&probe, l_cap, probe_p, 1 << 20, spectrum).truncation;
        // When nothing meets ε: (worst ratio of estimate to target, bytes, l, p, n) of every
        // candidate within the budget.
        let mut misses: Vec<(f64, u64, usize, usize, usize)> = Vec::new();
        for &p in &views {
            let lr = energy_l(p);
            for share in TRUNCATION_SPLITS {
                let (l, reach) = match lmax {
                    Some(l) => (l, true),
                    None => {
                        let (l, reach) = model.smallest_lmax(p, epsilon, share);
                        (l.max(lr.unwrap_or(0)).min(l_cap), reach)
                    }
                };
                let n = grid(l, p, 1.0 - share, true);
                let d = model.estimate(l, p, n);
                let rms = estimate_error(&probe, l, p, n, spectrum).total();
                let bytes = map_bytes(p, n);
                if reach && bytes <= max_bytes && meets(&d, rms) {
                    if best.map_or(true, |b| bytes < b.0 || (bytes == b.0 && l < b.1)) {
                        best = Some((bytes, l, p, n));
                    }
                } else if best.is_none() {
                    // A miss: no grid finer than a fraction of its truncation error.
                    let n = size.unwrap_or_else(|| model.grid_for_miss(l, p, probe_p, epsilon, 1.0 - share).max(energy_grid(l, p)).min(largest_n(p)).max(2));
                    let d = model.estimate(l, p, n);
                    let rms = estimate_error(&probe, l, p, n, spectrum).total();
                    let over = |x: f64, f: f64| (x - f).max(0.0);
                    let r = (over(d.mean_relative, floor.mean_parts[0]) / epsilon)
                        .max(over(d.max_over_peak, floor.max_parts[0]) / (PEAK_FRACTION * epsilon))
                        .max(over(rms, rms_floor) / rms_epsilon);
                    misses.push((r, map_bytes(p, n), l, p, n));
                }
            }
        }
        // Of the misses, the smallest map whose worst ratio is within 10 % of the best one (a
        // map twice the size for a few percent of an estimate that misses anyway is no gain).
        let r_best = misses.iter().fold(f64::INFINITY, |a, m| a.min(m.0));
        let pick = misses.iter().filter(|m| m.0 <= 1.1 * r_best).min_by(|a, b| a.1.cmp(&b.1).then(a.2.cmp(&b.2)).then(a.0.total_cmp(&b.0)));
        match (best, pick) {
            (Some((_, l, p, n)), _) => (l, p, n),
            (None, Some(&(_, _, l, p, n))) => (l, p, n),
            (None, None) => {
                // Nothing fits the budget at all (a tiny --max-mib): the largest grid it allows.
                let p = views[0];
                let l = lmax.unwrap_or_else(|| model.smallest_lmax(p, epsilon, 0.5).0.min(l_cap));
                (l, p, size.unwrap_or_else(|| largest_n(p)))
            }
        }
    } else {
        // A spectrum without coefficients: the worst-case bound of the view average for P_L and
        // the grid (shares 0.5 and 0.3 of ε), the energy criterion at 2ε/3 for P_B.
        let l_dir = lmax.unwrap_or_else(|| model.smallest_lmax(0, epsilon, DIRECTION_TRUNCATION_SHARE).0);
        let l_cap = l_cap.max(l_dir);
        let grid_for = |l: usize, p: usize| -> usize { energy_grid(l, p).max(model.grid_for(l, p, epsilon, DIRECTION_INTERPOLATION_SHARE, true)).min(largest_n(p)) };
        let smallest_l = |p: usize| -> Option<usize> { energy_l(p).map(|l| l.max(l_dir).min(l_cap)) };
        let (l, p) = match (lmax, view_lmax) {
            (Some(l), Some(p)) => (l, p),
            (None, Some(p)) => (smallest_l(p).unwrap_or(probe.lmax.max(l_dir).min(l_cap)), p),
            (Some(l), None) => (l, (0..=probe_p).find(|&p| trunc(l, p) <= target).unwrap_or(probe_p)),
            (None, None) => {
                let mut best: Option<(u64, usize, usize)> = None;
                for p in 0..=probe_p {
                    if let Some(l) = smallest_l(p) {
                        let n = size.unwrap_or_else(|| grid_for(l, p));
                        let bytes = map_bytes(p, n);
                        let ok = bytes <= max_bytes && meets(&model.estimate(l, p, n), estimate_error(&probe, l, p, n, spectrum).total());
                        if ok && best.map_or(true, |b| bytes < b.0) {
                            best = Some((bytes, l, p));
                        }
                    }
                }
                match best {
                    Some((_, l, p)) => (l, p),
                    None => {
                        // The pair whose worst ratio of estimate to target is smallest, with the
                        // energy criterion's grid.
                        let mut pick: Option<(f64, f64, u64, usize, usize)> = None;
                        for p in 0..=probe_p {
                            let l = smallest_l(p).unwrap_or(probe.lmax.max(l_dir)).min(l_cap);
                            let n = size.unwrap_or_else(|| energy_grid(l, p));
                            let d = model.estimate(l, p, n);
                            let rms = estimate_error(&probe, l, p, n, spectrum).total() / rms_epsilon;
                            let r = rms.max(d.mean_relative / epsilon).max(d.max_over_peak / (PEAK_FRACTION * epsilon));
                            let bytes = map_bytes(p, n);
                            let better = |b: &(f64, f64, u64, usize, usize)| {
                                r < 0.99 * b.0 || (r <= 1.01 * b.0 && (rms < 0.99 * b.1 || (rms <= 1.01 * b.1 && bytes < b.2)))
                            };
                            if pick.as_ref().map_or(true, better) {
                                pick = Some((r, rms, bytes, l, p));
                            }
                        }
                        let (_, _, _, l, p) = pick.expect("at least one candidate");
                        fallback = true;
                        (l, p)
                    }
                }
            }
        };
        (l, p, size.unwrap_or_else(|| if fallback { energy_grid(l, p) } else { grid_for(l, p) }))
    };
    let estimate = estimate_error(&probe, l, p, n, spectrum);
    let directional = model.estimate(l, p, n);
    // The probe cannot see view degrees above its own: trust the view part of the estimate only
    // when the probe's last view bands are themselves small (in the energy measure, and per
    // pair: the estimate two view degrees below the probe's is not much above it).
    let energy_ok = probe_p == 0 || trunc(probe.lmax, probe_p - 1) < 0.5 * target;
    let pairs_ok = model.pairs.is_none() || p + 2 <= probe_p || probe_p < 2 || {
        let below = model.estimate(l, probe_p - 2, n);
        let at = model.estimate(l, probe_p, n);
        below.mean_parts[0] - at.mean_parts[0] < 0.25 * epsilon && below.max_parts[0] - at.max_parts[0] < 0.25 * PEAK_FRACTION * epsilon
    };
    let reliable = energy_ok && pairs_ok;
    let meets_target = meets(&directional, estimate.total());
    Ok(OrderChoice { lmax: l, view_lmax: p, size: n, estimate, directional, probe_lmax: probe.lmax, probe_view_lmax: probe.view_lmax, reliable, meets_target })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_depend_on_the_orders_only_not_on_what_is_cached() {
        // Higher orders cached first (as choose_orders' probes leave them) must not change a
        // later request for lower orders: it equals the direct quadrature bit for bit.
        let b = Brdf::parse("blinn:s=9").unwrap();
        let _ = coefficients(&b, 20, 6).unwrap();
        let _ = coefficients(&b, 24, 5).unwrap();
        let got = coefficients(&b, 5, 2).unwrap();
        let want = quadrature(&b, 5, 2, &QuadratureRule::for_brdf(&b, 5, 2));
        assert_eq!(got.data, want.data);
        // (What a truncation of the cached set would have given instead.)
        assert_ne!(coefficients(&b, 20, 6).unwrap().truncate(5, 2).data, want.data);
        assert!(Arc::ptr_eq(&got, &coefficients(&b, 5, 2).unwrap()), "an exact request is cached");
    }

    #[test]
    fn pair_terms_sum_to_the_exact_coefficients() {
        // The per-pair series of the error model equals the direct rotation of shrm's check
        // (`exact_coefficients_at`, a full ShRotation of Rz(β)Ry(α)) at every order.
        let brdf = Brdf::parse("ggx:alpha=0.4,f0=0.3/0.5/0.9").unwrap();
        let (lk, pk) = (9, 4);
        let probe = coefficients(&brdf, lk, pk).unwrap();
        let mut rng = shlight_sh::rng::Rng::new(5);
        let light = shlight_sh::ShCoeffs::from_vec(lk, 3, (0..num_coeffs(lk) * 3).map(|_| rng.next_f64() - 0.3).collect()).unwrap();
        let slots: Vec<(Vec<f64>, usize, f64)> = (0..3).map(|c| ((0..num_coeffs(lk)).map(|i| light.as_slice()[i * 3 + c]).collect(), c, shlight_sh::irradiance::LUMINANCE[c])).collect();
        for (alpha, beta) in [(0.3, 1.1), (2.0, 5.5), (0.0, 0.7)] {
            let rot = shlight_sh::rotation::ShRotation::from_matrix(lk, &shlight_sh::rotation::matrix_from_euler_zyz(0.0, alpha, 0.0)).unwrap();
            let wo = sample_view_coordinate(Frame::Reflection, 0.37, 0.81);
            let mut c = vec![0.0; (lk + 1) * (pk + 1)];
            pair_terms(&slots, &rot, &probe, lk, pk, beta, wo, [1.0; 3], &mut c);
            let mut y = vec![0.0; num_coeffs(pk)];
            shlight_sh::eval_basis(pk, wo, &mut y).unwrap();
            for (pl, pb) in [(lk, pk), (5, 2), (0, 0)] {
                let b = crate::shrm::exact_coefficients_at(&light, &probe, pl, pb, alpha, beta).unwrap();
                let want: f64 = (0..num_coeffs(pb)).map(|i| y[i] * luminance(&b[i * 3..i * 3 + 3])).sum();
                let got: f64 = (0..=pb).map(|p| (0..=pl).map(|l| c[p * (lk + 1) + l]).sum::<f64>()).sum();
                assert!((got - want).abs() < 1e-10 * (1.0 + want.abs()), "α {alpha} β {beta} ({pl}, {pb}): {got} vs {want}");
            }
        }
    }

    #[test]
    fn fresnel_factored_coefficients_keep_the_kernel_and_its_view_average() {
        // The factored coefficients times F(N·V) give the kernel's own series, and their
        // zonal gains (through the moments G_p) the unfactored kernel's view average.
        for spec in ["ggx:alpha=0.4,f0=0.3/0.5/0.9", "beckmann:alpha=0.5,f0=0.04,frame=reflection-normal"] {
            let brdf = Brdf::parse(spec).unwrap();
            let (lk, pk) = (8, 16);
            let f = coefficients(&brdf, lk, pk).unwrap();
            assert_eq!(f.view_fresnel(), brdf.view_fresnel());
            assert!(f.view_fresnel().is_some(), "{spec}");
            let plain = quadrature(&brdf, lk, pk, &QuadratureRule::for_brdf(&brdf, lk, pk));
            let (gf, gp) = (zonal_gains(&f), zonal_gains(&plain));
            for l in 0..=lk {
                assert!((gf[l] - gp[l]).abs() < 2e-3 * gp[0].abs(), "{spec} l {l}: factored {} plain {}", gf[l], gp[l]);
            }
            // Pointwise: F(wo) Σ ρ̃ y y against Σ ρ y y at a few (ω_i, ω_o).
            let mut yi = vec![0.0; num_coeffs(lk)];
            let mut yo = vec![0.0; num_coeffs(pk)];
            let mut worst = 0.0f64;
            let mut peak = 0.0f64;
            for (t_i, t_o) in [(0.2, 0.7), (0.5, 1.9), (0.1, 2.6), (1.0, 0.3)] {
                let wi = [f64::sin(t_i) * 0.6, f64::sin(t_i) * 0.8, f64::cos(t_i)];
                let wo = [f64::sin(t_o), 0.0, f64::cos(t_o)];
                shlight_sh::eval_basis(lk, wi, &mut yi).unwrap();
                shlight_sh::eval_basis(pk, wo, &mut yo).unwrap();
                let g = f.view_factor_at(wo);
                let series = |c: &BrdfCoeffs, ch: usize| -> f64 {
                    let mut acc = 0.0;
                    for l in 0..=lk {
                        for p in 0..=pk {
                            for q in -(l.min(p) as i32)..=(l.min(p) as i32) {
                                acc += c.get(l, p, q, ch) * yi[((l * (l + 1)) as i64 + q as i64) as usize] * yo[((p * (p + 1)) as i64 + q as i64) as usize];
                            }
                        }
                    }
                    acc
                };
                for ch in 0..3 {
                    let a = g[ch] * series(&f, ch);
                    let b = series(&plain, ch);
                    peak = peak.max(b.abs());
                    worst = worst.max((a - b).abs());
                }
            }
            // Both are truncated series of the same kernel: they agree to the truncation, not
            // exactly; the check is that no factor is lost or doubled.
            assert!(worst < 0.1 * peak, "{spec}: factored {worst} of {peak}");
        }
    }

    #[test]
    fn legendre_matches_the_basis() {
        // y_l^q(θ, 0) = √2 P̄_l^q(cos θ) for q > 0, P̄_l^0 for q = 0.
        let (lmax, qmax) = (12, 5);
        let mut t = vec![0.0; (qmax + 1) * (lmax + 1)];
        let mut y = vec![0.0; (lmax + 1) * (lmax + 1)];
        for mu in [-0.9, -0.3, 0.0, 0.4, 0.99] {
            legendre_normalized(lmax, qmax, mu, &mut t);
            let s: f64 = (1.0f64 - mu * mu).sqrt();
            shlight_sh::eval_basis(lmax, [s, 0.0, mu], &mut y).unwrap();
            for q in 0..=qmax {
                for l in q..=lmax {
                    let f = if q == 0 { 1.0 } else { std::f64::consts::SQRT_2 };
                    let want = y[l * (l + 1) + q];
                    assert!((f * t[q * (lmax + 1) + l] - want).abs() < 1e-12, "l {l} q {q} mu {mu}");
                }
            }
        }
    }
}
