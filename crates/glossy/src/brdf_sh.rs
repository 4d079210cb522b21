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
}

impl BrdfCoeffs {
    pub fn zeros(lmax: usize, view_lmax: usize, channels: usize) -> BrdfCoeffs {
        BrdfCoeffs { lmax, view_lmax, channels, data: vec![0.0; (view_lmax + 1) * (view_lmax + 1) * (lmax + 1) * channels] }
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
                cq.fill(0.0);
                for ((ph, w_k), cs) in phi.iter().zip(&cosq) {
                    let (sp, cp) = ph.sin_cos();
                    let k = brdf.kernel_local([s_i * cp, s_i * sp, mu_i], wo);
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
/// otherwise; cached in memory, keyed by the canonical spec and the orders. Only an exact key is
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
    let computed = match brdf.zonal_phong() {
        Some(s) => phong_closed_form(s, lmax, view_lmax)?,
        None => quadrature(brdf, lmax, view_lmax, &QuadratureRule::for_brdf(brdf, lmax, view_lmax)),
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
}

impl Spectrum {
    /// The band energies of RGB (or any) lighting coefficients, summed over channels.
    pub fn of(light: &shlight_sh::ShCoeffs) -> Spectrum {
        Spectrum::Bands((0..=light.lmax()).map(|l| light.band_energy(l).iter().sum()).collect())
    }

    /// `E_l` (relative).
    pub fn weight(&self, l: usize) -> f64 {
        match self {
            Spectrum::PowerLaw(d) => (l as f64 + 1.0).powf(-d),
            Spectrum::Bands(b) => {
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
        let Spectrum::Bands(b) = self else { return (0.0, 1.0) };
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

/// Orders and grid size for a reflection map, with the estimates they give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrderChoice {
    pub lmax: usize,
    pub view_lmax: usize,
    /// Grid steps over [0, π]: the map has `n + 1` rows in α and `2n` columns in β.
    pub size: usize,
    pub estimate: ErrorEstimate,
    /// The orders of the coefficients the estimate was computed from.
    pub probe_lmax: usize,
    pub probe_view_lmax: usize,
    /// False when the probe's last view band still holds a noticeable share of the energy (then
    /// the view part of the estimate, which cannot see beyond the probe, is a lower bound).
    pub reliable: bool,
    /// Whether the estimate meets ε (false when the storage budget or the order limits stop it).
    pub meets_target: bool,
}

/// Bytes of a map's coefficients: `4 · 3 · (P_B+1)² · (n+1) · 2n` (RGB f32).
pub fn map_bytes(view_lmax: usize, n: usize) -> u64 {
    4 * 3 * ((view_lmax + 1) * (view_lmax + 1)) as u64 * ((n + 1) * 2 * n) as u64
}

/// The default storage budget of an automatically sized map (256 MiB).
pub const DEFAULT_MAX_BYTES: u64 = 256 << 20;

/// Pick `P_L`, `P_B` and the grid size for a relative error `epsilon` (any of them may be given
/// instead), for a lighting of the given spectrum, within `max_bytes` of coefficients.
///
/// For each `P_B` the smallest `P_L` with `ε_trunc ≤ 0.94 ε` and the smallest grid with
/// `ε_interp ≤ ε/3` (at least `max(16, P_L + 1)` steps) are found, and the pair whose map is
/// smallest is taken. When no pair fits the budget, the pair (and grid) within the budget with
/// the smallest estimated error is taken instead and [`OrderChoice::meets_target`] is false.
/// The probe orders grow until the tail beyond them is negligible (`P_L ≤ 160`, `P_B ≤ 16`).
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
    if let Spectrum::Bands(b) = spectrum {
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
    let probe_p = if brdf.view_independent() { view_lmax.unwrap_or(0) } else { MAX_VIEW_LMAX.max(view_lmax.unwrap_or(0)) };
    let w = brdf.lobe_width();
    let mut probe_l = ((10.0 / w).ceil() as usize).clamp(16, MAX_LIGHT_LMAX).max(lmax.map(|l| l + 8).unwrap_or(0)).min(MAX_LIGHT_LMAX);
    let target = TRUNCATION_SHARE * epsilon;
    let probe = loop {
        let c = coefficients(brdf, probe_l, probe_p)?;
        // Is the tail beyond the last quarter negligible?
        let tail_from = probe_l * 3 / 4;
        let tail = estimate_error(&c, tail_from, probe_p, 1 << 20, spectrum).truncation;
        if tail < 0.1 * target || probe_l >= MAX_LIGHT_LMAX {
            break c;
        }
        probe_l = (probe_l * 2).min(MAX_LIGHT_LMAX);
    };
    // ε_interp(n) = C/n², so the grid follows in closed form.
    let interp_c = |l: usize, p: usize| estimate_error(&probe, l, p, 1, spectrum).interpolation;
    let largest_n = |p: usize| -> usize {
        let mut n = 4096;
        while n > 2 && map_bytes(p, n) > max_bytes {
            n = n * 15 / 16;
        }
        n
    };
    let grid_for = |l: usize, p: usize| -> usize {
        let need = (interp_c(l, p) / (INTERPOLATION_SHARE * epsilon)).sqrt().ceil() as usize;
        need.max(16).max(l + 1).min(2048).min(largest_n(p)).max(2)
    };
    let trunc = |l: usize, p: usize| estimate_error(&probe, l, p, 1 << 20, spectrum).truncation;
    let smallest_l = |p: usize| -> Option<usize> { (0..=probe.lmax).find(|&l| trunc(l, p) <= target) };
    let (l, p) = match (lmax, view_lmax) {
        (Some(l), Some(p)) => (l, p),
        (None, Some(p)) => (smallest_l(p).unwrap_or(probe.lmax), p),
        (Some(l), None) => (l, (0..=probe_p).find(|&p| trunc(l, p) <= target).unwrap_or(probe_p)),
        (None, None) => {
            // The smallest map that meets the target within the budget.
            let mut best: Option<(u64, usize, usize)> = None;
            for p in 0..=probe_p {
                if let Some(l) = smallest_l(p) {
                    let n = size.unwrap_or_else(|| grid_for(l, p));
                    let bytes = map_bytes(p, n);
                    let ok = bytes <= max_bytes && estimate_error(&probe, l, p, n, spectrum).total() <= epsilon * 1.0001;
                    if ok && best.map_or(true, |b| bytes < b.0) {
                        best = Some((bytes, l, p));
                    }
                }
            }
            match best {
                Some((_, l, p)) => (l, p),
                None => {
                    // Nothing meets ε within the budget: the smallest map whose estimate is
                    // within 10% of the smallest estimate that fits.
                    let mut all = Vec::new();
                    for p in 0..=probe_p {
                        for l in 0..=probe.lmax {
                            let n = size.unwrap_or_else(|| grid_for(l, p));
                            let e = trunc(l, p).hypot(interp_c(l, p) / (n * n) as f64);
                            all.push((e, map_bytes(p, n) as f64 * (l + 1) as f64, l, p));
                        }
                    }
                    let e_min = all.iter().map(|c| c.0).fold(f64::INFINITY, f64::min);
                    let pick = all
                        .iter()
                        .filter(|c| c.0 <= 1.1 * e_min)
                        .min_by(|a, b| a.1.partial_cmp(&b.1).expect("finite"))
                        .expect("at least one candidate");
                    (pick.2, pick.3)
                }
            }
        }
    };
    let n = size.unwrap_or_else(|| grid_for(l, p));
    let estimate = estimate_error(&probe, l, p, n, spectrum);
    // The probe cannot see view degrees above its own: trust the view part of the estimate only
    // when the probe's last view band is itself small.
    let reliable = probe_p == 0 || trunc(probe.lmax, probe_p - 1) < 0.5 * target;
    let meets_target = estimate.total() <= epsilon * 1.0001;
    Ok(OrderChoice { lmax: l, view_lmax: p, size: n, estimate, probe_lmax: probe.lmax, probe_view_lmax: probe.view_lmax, reliable, meets_target })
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
