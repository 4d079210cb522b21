//! SH reflection maps (Ramamoorthi & Hanrahan 2002): the coefficient maps `B_pq(α, β)`, built in
//! frequency space, looked up per pixel, stored in `.shrm` files and exported as images.
//!
//! ## Frames
//! A map is indexed by an axis `d` (the normal N, or the reflection vector R = 2(N·V)N − V) with
//! polar angles `(α, β)`: `d = (sin α cos β, sin α sin β, cos α)`. Its frame is
//! `R_d = Rz(β) Ry(α)`, with axes `x' = ∂d/∂α = (cos α cos β, cos α sin β, −sin α)`,
//! `y' = (−sin β, cos β, 0)`, `z' = d`; the view in it is `ω_o = R_dᵀ V = (V·x', V·y', V·z')`, and
//! `B(d, V) = Σ_{p ≤ P_B} Σ_q B_pq(α, β) y_pq(ω_o)`. Maps with q ≠ 0 are spin-weighted: their
//! values belong to this particular tangent frame, so they are only ever interpolated on the
//! (α, β) grid, whose texels all use the same rule, and read with ω_o from the exact (α, β) of the
//! look-up. At the poles (sin α = 0) the frame is `Rz(β)` with β = atan2(d_y, d_x) = 0 there.
//!
//! ## Rotation conventions
//! The implementation note defines `M^l(R)` by `y_l(Rω) = M^l(R) y_l(ω)`. Our `ShRotation` `D(R)`
//! maps the coefficients of `f` to those of `f(Rᵀ·)`: `∫ f(Rᵀs) y(s) ds = ∫ f(u) y(Ru) du =
//! M(R) f`, so **`D(R) = M(R)`**, the very same matrices, and the note's lighting in the local
//! frame `L' = M(Ry(α))ᵀ M(Rz(β))ᵀ L = D(R_d)ᵀ L` is the environment seen from the frame.
//!
//! ## Frequency-space build (note §3)
//! With `g = D(Rz(β))ᵀ L` (for m > 0: `g_lm = L_lm cos mβ + L_l,−m sin mβ`,
//! `g_l,−m = L_l,−m cos mβ − L_lm sin mβ`) and `d^l = D(Ry(α))`,
//! `B_pq(α, β) = Σ_l ρ̂_lpq Σ_m d^l_mq g_lm = A_0 + Σ_{k ≥ 1} (A_k cos kβ + S_k sin kβ)` with
//! `A_k = Σ_l ρ̂_lpq (d^l_kq L_lk + d^l_−k,q L_l,−k)`, `S_k = Σ_l ρ̂_lpq (d^l_kq L_l,−k − d^l_−k,q L_lk)`:
//! per row α_j, `O(P_B² P_L²)` sums give the spectrum `A_k − i S_k` (k ≤ P_L), and one FFT per
//! coefficient and channel gives the whole row. The values at the grid columns are exact for any
//! column count (a frequency k ≥ S_β is folded onto k mod S_β).
use crate::brdf::{Brdf, Frame};
use crate::brdf_sh::{BrdfCoeffs, MAX_LIGHT_LMAX, MAX_VIEW_LMAX};
use crate::error::GlossyError;
use crate::fft::Fft;
use rayon::prelude::*;
use shlight_maps::{EnvMap, Image, Layout};
use shlight_sh::rotation::{matrix_from_euler_zyz, ShRotation};
use shlight_sh::{eval_basis, num_coeffs, ShCoeffs};
use std::f64::consts::PI;
use std::path::Path;

/// The 8 bytes every `.shrm` file starts with.
pub const MAGIC: &[u8; 8] = b"SHLTSHRM";
/// The format version of a map without a view factor (every map before issue 14's factor).
pub const VERSION: u32 = 1;
/// The format version of a map with the Fresnel view factor (header key `view_fresnel_f0`): a
/// reader of version 1 would ignore the key and shade without the factor, so these files say 2.
pub const VERSION_VIEW_FACTOR: u32 = 2;
/// The largest `.shrm` file [`Shrm::read`] reads: 16 GiB (a larger one is refused before it is
/// read). The build's default storage budget is 256 MiB (`--max-mib`); a 512-step map
/// (513 × 1024 texels) at view degree 8 (81 coefficients) in RGB is 0.5 GB, and the cap leaves
/// room for far larger explicit sizes while refusing a file no map of the header's limits needs.
pub const MAX_SHRM_FILE_BYTES: u64 = 16 << 30;
/// The most channels a `.shrm` file may have: 16 (maps are RGB or grey; the build takes the
/// lighting's channels).
pub const MAX_SHRM_CHANNELS: usize = 16;
/// The most rows (α samples) of a `.shrm` grid: 2¹⁶ + 1 (a 65 536-step map).
pub const MAX_SHRM_ROWS: usize = (1 << 16) + 1;
/// The most columns (β samples) of a `.shrm` grid: 2¹⁷ (a 65 536-step map).
pub const MAX_SHRM_COLS: usize = 1 << 17;

/// A reflection map: `B_pq` on an `(n+1) × 2n` grid over (α, β), RGB (or any channel count).
#[derive(Clone, Debug, PartialEq)]
pub struct Shrm {
    /// Canonical BRDF spec.
    pub brdf: String,
    pub frame: Frame,
    /// `P_L`: lighting degree the map was built with.
    pub lmax: usize,
    /// `P_B`: view degree (`(P_B+1)²` coefficients per texel).
    pub view_lmax: usize,
    /// Rows over α ∈ [0, π] (both poles included): `α_j = π j/(rows−1)`.
    pub rows: usize,
    /// Columns over β ∈ [0, 2π): `β_k = 2π k/cols`.
    pub cols: usize,
    pub channels: usize,
    /// Mean radiance of the lighting per channel (`L_00/(2√π)`), for exposure.
    pub mean_radiance: Vec<f64>,
    /// The build's estimated error, if known: the per-direction mean relative error of
    /// `choose_orders` (luminance, floored at 0.1 % of the peak).
    pub estimated_error: Option<f64>,
    /// Where the lighting came from.
    pub source: String,
    /// The F0 (per channel, r/g/b) of the **Fresnel view factor**, if any: the coefficients hold
    /// the map of `ρ̂ / F(N·V)` and the exit radiance is `F(N·V) Σ B_i y_i(ω_o)` with Schlick's
    /// `F(c) = F0 + (1 − F0)(1 − c)^5` at the look-up's own N·V (docs/glossy.md, "The Fresnel
    /// view factor"). Channel c of a map uses `view_fresnel[min(c, 2)]`.
    pub view_fresnel: Option<[f64; 3]>,
    /// `[((row · cols + col) · (P_B+1)² + i) · channels + c]`, `i = p(p+1)+q`.
    pub data: Vec<f32>,
}

/// The frame of an axis: `(α, β ∈ [0, 2π), x', y')`.
#[inline]
pub fn axis_frame(d: [f64; 3]) -> (f64, f64, [f64; 3], [f64; 3]) {
    let sa = d[0].hypot(d[1]);
    let (cb, sb) = if sa > 0.0 { (d[0] / sa, d[1] / sa) } else { (1.0, 0.0) };
    let ca = d[2];
    let alpha = sa.atan2(ca);
    let mut beta = sb.atan2(cb);
    if beta < 0.0 {
        beta += 2.0 * PI;
    }
    (alpha, beta, [ca * cb, ca * sb, -sa], [-sb, cb, 0.0])
}

/// The frame `Rz(β) Ry(α)` of grid point `(α, β)`: `(d, x', y')` (at the poles each β has its
/// own frame, as in the grid).
#[inline]
pub fn frame_at(alpha: f64, beta: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    ([sa * cb, sa * sb, ca], [ca * cb, ca * sb, -sa], [-sb, cb, 0.0])
}

/// The direction of `(α, β)`.
#[inline]
pub fn axis_dir(alpha: f64, beta: f64) -> [f64; 3] {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    [sa * cb, sa * sb, ca]
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The map axis of a shading point: N, or R = 2(N·V)N − V (normalized).
#[inline]
pub fn lookup_axis(frame: Frame, n: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    match frame {
        Frame::Normal => n,
        Frame::Reflection | Frame::ReflectionNormal => {
            let d = 2.0 * dot(n, v);
            let r = [d * n[0] - v[0], d * n[1] - v[1], d * n[2] - v[2]];
            let l = dot(r, r).sqrt();
            [r[0] / l, r[1] / l, r[2] / l]
        }
    }
}

/// The vector whose coordinates in the axis frame are the basis map's argument: the view V, or
/// the normal N in the reflection-normal frame.
#[inline]
pub fn view_coordinate(frame: Frame, n: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    if frame == Frame::ReflectionNormal {
        n
    } else {
        v
    }
}

/// Output channels for lighting with `cl` channels and a BRDF with `cb` (1 broadcasts).
fn out_channels(cl: usize, cb: usize) -> Result<usize, GlossyError> {
    match (cl, cb) {
        (a, 1) => Ok(a),
        (1, b) => Ok(b),
        (a, b) if a == b => Ok(a),
        (a, b) => Err(GlossyError::Invalid(format!("lighting with {a} channels cannot be combined with a BRDF with {b}"))),
    }
}

/// Check the arguments shared by the builders.
fn check_build(light: &ShCoeffs, coeffs: &BrdfCoeffs, lmax: usize, view_lmax: usize, n: usize) -> Result<usize, GlossyError> {
    if view_lmax > MAX_VIEW_LMAX {
        return Err(GlossyError::Invalid(format!("the view degree P_B = {view_lmax} is out of range (at most {MAX_VIEW_LMAX})")));
    }
    if coeffs.lmax() < lmax || coeffs.view_lmax() < view_lmax {
        return Err(GlossyError::Invalid(format!(
            "BRDF coefficients of orders ({}, {}) cannot build a map of orders ({lmax}, {view_lmax})",
            coeffs.lmax(),
            coeffs.view_lmax()
        )));
    }
    if !(2..=4096).contains(&n) {
        return Err(GlossyError::Invalid(format!("the grid size {n} is out of range (2..=4096 steps over [0, π])")));
    }
    out_channels(light.channels(), coeffs.channels())
}

/// Lighting coefficients up to `lmax` (zero above the input's own lmax).
fn light_at(light: &ShCoeffs, lmax: usize) -> Vec<f64> {
    let ch = light.channels();
    let mut v = vec![0.0; num_coeffs(lmax) * ch];
    let n = num_coeffs(lmax.min(light.lmax())) * ch;
    v[..n].copy_from_slice(&light.as_slice()[..n]);
    v
}

/// `Ry(α)`.
fn rot_y(alpha: f64) -> [[f64; 3]; 3] {
    matrix_from_euler_zyz(0.0, alpha, 0.0)
}

fn mean_radiance(light: &ShCoeffs, channels: usize) -> Vec<f64> {
    let c = light.coeff(0);
    (0..channels).map(|k| c[if c.len() == 1 { 0 } else { k }] / (2.0 * PI.sqrt())).collect()
}

/// Build the reflection map in frequency space: `n + 1` rows over α, `2n` columns over β.
/// `light`: radiance coefficients (any lmax; missing bands count as zero, bands above `lmax`
/// are dropped).
pub fn build(light: &ShCoeffs, brdf: &Brdf, coeffs: &BrdfCoeffs, lmax: usize, view_lmax: usize, n: usize) -> Result<Shrm, GlossyError> {
    let ch = check_build(light, coeffs, lmax, view_lmax, n)?;
    let (rows, cols) = (n + 1, 2 * n);
    let nq = num_coeffs(view_lmax);
    let lch = light.channels();
    let bch = coeffs.channels();
    let lv = light_at(light, lmax);
    let at = |l: usize, m: i64, c: usize| lv[((l * (l + 1)) as i64 + m) as usize * lch + if lch == 1 { 0 } else { c }];
    let fft = Fft::new(cols, true);
    let mut data = vec![0.0f32; rows * cols * nq * ch];
    data.par_chunks_mut(cols * nq * ch).enumerate().try_for_each(|(j, row)| -> Result<(), GlossyError> {
        let alpha = PI * j as f64 / n as f64;
        let rot = ShRotation::from_matrix(lmax, &rot_y(alpha))?;
        let mut spec = vec![(0.0, 0.0); cols];
        for p in 0..=view_lmax {
            for q in -(p as i64)..=(p as i64) {
                let i = (p * (p + 1)) as i64 + q;
                for c in 0..ch {
                    spec.fill((0.0, 0.0));
                    for l in (q.unsigned_abs() as usize)..=lmax {
                        let r = coeffs.get_all(l, p, q.unsigned_abs() as usize)[if bch == 1 { 0 } else { c }];
                        if r == 0.0 {
                            continue;
                        }
                        let band = rot.band(l);
                        let w = 2 * l + 1;
                        let li = l as i64;
                        let d = |m: i64| band[((m + li) as usize) * w + (q + li) as usize];
                        // k = 0.
                        spec[0].0 += r * d(0) * at(l, 0, c);
                        for k in 1..=li {
                            let (dk, dmk) = (d(k), d(-k));
                            let (lp, lm) = (at(l, k, c), at(l, -k, c));
                            let a = r * (dk * lp + dmk * lm);
                            let s = r * (dk * lm - dmk * lp);
                            let bin = (k as usize) % cols;
                            spec[bin].0 += a;
                            spec[bin].1 -= s;
                        }
                    }
                    fft.run(&mut spec);
                    for (col, v) in spec.iter().enumerate() {
                        row[(col * nq + i as usize) * ch + c] = v.0 as f32;
                    }
                }
            }
        }
        Ok(())
    })?;
    Ok(Shrm {
        brdf: brdf.canonical().to_string(),
        frame: brdf.frame(),
        lmax,
        view_lmax,
        rows,
        cols,
        channels: ch,
        mean_radiance: mean_radiance(light, ch),
        estimated_error: None,
        source: String::new(),
        view_fresnel: coeffs.view_fresnel(),
        data,
    })
}

/// `B_pq` at one axis computed directly (no grid, no FFT): `L' = D(R_d)ᵀ L` by a full rotation,
/// then `B_pq = Σ_l ρ̂_lpq L'_lq`. Returns `(P_B+1)² × channels` values. For checks.
pub fn exact_coefficients(light: &ShCoeffs, coeffs: &BrdfCoeffs, lmax: usize, view_lmax: usize, axis: [f64; 3]) -> Result<Vec<f64>, GlossyError> {
    let (alpha, beta, _, _) = axis_frame(axis);
    exact_coefficients_at(light, coeffs, lmax, view_lmax, alpha, beta)
}

/// [`exact_coefficients`] in the frame `Rz(β) Ry(α)` (at the poles every β is its own frame).
pub fn exact_coefficients_at(light: &ShCoeffs, coeffs: &BrdfCoeffs, lmax: usize, view_lmax: usize, alpha: f64, beta: f64) -> Result<Vec<f64>, GlossyError> {
    let ch = out_channels(light.channels(), coeffs.channels())?;
    let r = matrix_from_euler_zyz(beta, alpha, 0.0);
    let l = ShCoeffs::from_vec(lmax, light.channels(), light_at(light, lmax))?;
    let local = ShRotation::from_matrix(lmax, &r)?.inverse().apply(&l)?;
    let lch = light.channels();
    let mut out = vec![0.0; num_coeffs(view_lmax) * ch];
    for p in 0..=view_lmax {
        for q in -(p as i32)..=(p as i32) {
            for c in 0..ch {
                let mut s = 0.0;
                for ll in (q.unsigned_abs() as usize)..=lmax {
                    let li = (ll * (ll + 1)) as i64 + q as i64;
                    s += coeffs.get(ll, p, q, c) * local.as_slice()[li as usize * lch + if lch == 1 { 0 } else { c }];
                }
                out[((p * (p + 1)) as i64 + q as i64) as usize * ch + c] = s;
            }
        }
    }
    Ok(out)
}

/// Exit radiance toward `v` at normal `n` from [`exact_coefficients`] (no grid). For checks.
pub fn exact_shade(light: &ShCoeffs, coeffs: &BrdfCoeffs, frame: Frame, lmax: usize, view_lmax: usize, n: [f64; 3], v: [f64; 3]) -> Result<Vec<f64>, GlossyError> {
    let d = lookup_axis(frame, n, v);
    let b = exact_coefficients(light, coeffs, lmax, view_lmax, d)?;
    let (_, _, x, y) = axis_frame(d);
    let u = view_coordinate(frame, n, v);
    let wo = [dot(u, x), dot(u, y), dot(u, d)];
    let nq = num_coeffs(view_lmax);
    let mut yb = vec![0.0; nq];
    eval_basis(view_lmax, wo, &mut yb)?;
    let ch = b.len() / nq;
    let g = coeffs.view_factor_at(wo);
    Ok((0..ch).map(|c| g[c.min(2)] * (0..nq).map(|i| b[i * ch + c] * yb[i]).sum::<f64>()).collect())
}

impl Shrm {
    /// Coefficients per texel, `(P_B+1)²`.
    pub fn num_coeffs(&self) -> usize {
        num_coeffs(self.view_lmax)
    }

    /// The values of texel `(row, col)`: `(P_B+1)² × channels`.
    pub fn texel(&self, row: usize, col: usize) -> &[f32] {
        let k = self.num_coeffs() * self.channels;
        &self.data[(row * self.cols + col) * k..][..k]
    }

    /// The direction of texel `(row, col)`.
    pub fn texel_axis(&self, row: usize, col: usize) -> [f64; 3] {
        axis_dir(PI * row as f64 / (self.rows - 1) as f64, 2.0 * PI * col as f64 / self.cols as f64)
    }

    /// Bilinear look-up of `B_pq` at polar angles `(α, β)` into `out` (`(P_B+1)² × channels`).
    #[inline]
    pub fn coefficients_at(&self, alpha: f64, beta: f64, out: &mut [f64]) {
        let k = self.num_coeffs() * self.channels;
        out[..k].fill(0.0);
        let fy = (alpha / PI * (self.rows - 1) as f64).clamp(0.0, (self.rows - 1) as f64);
        let j0 = (fy.floor() as usize).min(self.rows - 2);
        let ty = fy - j0 as f64;
        let fx = beta / (2.0 * PI) * self.cols as f64;
        let fxf = fx.floor();
        let tx = fx - fxf;
        let k0 = (fxf as i64).rem_euclid(self.cols as i64) as usize;
        let k1 = (k0 + 1) % self.cols;
        for (j, wj) in [(j0, 1.0 - ty), (j0 + 1, ty)] {
            for (c, wc) in [(k0, 1.0 - tx), (k1, tx)] {
                let w = wj * wc;
                if w == 0.0 {
                    continue;
                }
                for (o, t) in out[..k].iter_mut().zip(self.texel(j, c)) {
                    *o += w * *t as f64;
                }
            }
        }
    }

    /// Exit radiance toward the eye `v` (unit, from the surface) at unit normal `n`, per channel,
    /// into `out` (`out.len() ≥ channels`). Per pixel: the axis (N or R), its frame and (α, β),
    /// a bilinear fetch of `(P_B+1)²` coefficients, the basis at the local view, a dot product,
    /// **clamped at 0**: radiance is never negative, and where truncation rings below zero the
    /// clamp can only lower the error (for a true value `B ≥ 0` and `B̂ < 0`,
    /// `|0 − B| ≤ |B̂ − B|`); what it adds back is measured in docs/glossy.md. The unclamped sum
    /// is [`Shrm::shade_signed_into`].
    #[inline]
    pub fn shade_into(&self, n: [f64; 3], v: [f64; 3], out: &mut [f64]) {
        self.shade_signed_into(n, v, out);
        for o in out[..self.channels].iter_mut() {
            *o = o.max(0.0);
        }
    }

    /// [`Shrm::shade_into`] without the clamp at 0: the truncated series itself (for checks).
    #[inline]
    pub fn shade_signed_into(&self, n: [f64; 3], v: [f64; 3], out: &mut [f64]) {
        let d = lookup_axis(self.frame, n, v);
        let (alpha, beta, x, y) = axis_frame(d);
        let nq = self.num_coeffs();
        let ch = self.channels;
        // The basis at the local view (on the stack up to P_B = 3).
        let mut ys = [0.0f64; 16];
        let mut yh = Vec::new();
        let yb: &mut [f64] = if nq <= ys.len() {
            &mut ys[..nq]
        } else {
            yh.resize(nq, 0.0);
            &mut yh
        };
        let u = view_coordinate(self.frame, n, v);
        let wo = [dot(u, x), dot(u, y), dot(u, d)];
        eval_basis(self.view_lmax, wo, yb).expect("view lmax checked at construction");
        // Bilinear weights on the (α, β) grid, then Σ_corners w Σ_i y_i B_i.
        let fy = (alpha / PI * (self.rows - 1) as f64).clamp(0.0, (self.rows - 1) as f64);
        let j0 = (fy.floor() as usize).min(self.rows - 2);
        let ty = fy - j0 as f64;
        let fx = beta / (2.0 * PI) * self.cols as f64;
        let fxf = fx.floor();
        let tx = fx - fxf;
        let k0 = (fxf as i64).rem_euclid(self.cols as i64) as usize;
        let k1 = (k0 + 1) % self.cols;
        out[..ch].fill(0.0);
        for (j, wj) in [(j0, 1.0 - ty), (j0 + 1, ty)] {
            for (c, wc) in [(k0, 1.0 - tx), (k1, tx)] {
                let w = wj * wc;
                let t = self.texel(j, c);
                for (i, yi) in yb.iter().enumerate() {
                    let wy = w * yi;
                    for (o, b) in out[..ch].iter_mut().zip(&t[i * ch..(i + 1) * ch]) {
                        *o += wy * *b as f64;
                    }
                }
            }
        }
        if let Some(f0) = self.view_fresnel {
            // The Fresnel view factor, exactly (it depends on N·V alone).
            let g = crate::brdf::schlick(f0, dot(n, v));
            for (c, o) in out[..ch].iter_mut().enumerate() {
                *o *= g[c.min(2)];
            }
        }
    }

    /// Exit radiance as RGB `f32` (the first three channels; one channel is repeated).
    #[inline]
    pub fn shade(&self, n: [f64; 3], v: [f64; 3]) -> [f32; 3] {
        let mut o = [0.0f64; 4];
        if self.channels > 4 {
            let mut big = vec![0.0; self.channels];
            self.shade_into(n, v, &mut big);
            return [big[0] as f32, big[1] as f32, big[2] as f32];
        }
        self.shade_into(n, v, &mut o);
        if self.channels == 1 {
            [o[0] as f32; 3]
        } else {
            [o[0] as f32, o[1] as f32, o[2] as f32]
        }
    }

    /// One coefficient map `B_pq` (index `i = p(p+1)+q`) resampled into an environment-map
    /// layout (`(w, h)` as for `EnvMap::blank`): each texel holds `B_pq` at the texel's direction,
    /// interpolated bilinearly on the (α, β) grid and **in that direction's (α, β) frame** (the
    /// same frame a reader must use for the view, see the module doc). RGB; a one-channel map is
    /// repeated.
    pub fn coefficient_image(&self, i: usize, layout: Layout, w: usize, h: usize) -> Result<EnvMap, GlossyError> {
        if i >= self.num_coeffs() {
            return Err(GlossyError::Invalid(format!("coefficient {i} does not exist (the map has {})", self.num_coeffs())));
        }
        let mut map = EnvMap::blank(layout, w, h)?;
        let nq = self.num_coeffs();
        let ch = self.channels;
        let n_img = map.images().len();
        let mut images: Vec<Image> = Vec::with_capacity(n_img);
        for img in 0..n_img {
            let im = &map.images()[img];
            let (iw, ih) = (im.width(), im.height());
            let mut data = vec![0.0f32; iw * ih * 3];
            data.par_chunks_mut(iw * 3).enumerate().for_each(|(yy, row)| {
                let mut dirs = vec![[0.0; 3]; iw];
                let mut wts = vec![0.0; iw];
                map.row_geometry(img, yy, &mut dirs, &mut wts);
                let mut b = vec![0.0; nq * ch];
                for x in 0..iw {
                    if wts[x] <= 0.0 {
                        continue;
                    }
                    let (a, be, _, _) = axis_frame(dirs[x]);
                    self.coefficients_at(a, be, &mut b);
                    for c in 0..3 {
                        row[x * 3 + c] = b[i * ch + if ch == 1 { 0 } else { c.min(ch - 1) }] as f32;
                    }
                }
            });
            images.push(Image::from_data(iw, ih, data)?);
        }
        for (dst, src) in map.images_mut().iter_mut().zip(images) {
            *dst = src;
        }
        Ok(map)
    }

    /// Serialize (format in `docs/formats.md`, "SH reflection maps").
    pub fn to_bytes(&self) -> Vec<u8> {
        let header = serde_json::json!({
            "format": "shlight-shrm",
            "brdf": self.brdf,
            "frame": self.frame.name(),
            "lmax": self.lmax,
            "view_lmax": self.view_lmax,
            "rows": self.rows,
            "cols": self.cols,
            "channels": self.channels,
            "grid": "alpha-beta: alpha_j = pi j/(rows-1), beta_k = 2 pi k/cols; frame Rz(beta) Ry(alpha)",
            "convention": shlight_sh::coeffs_file::CONVENTION,
            "world_frame": shlight_sh::coeffs_file::FRAME,
            "mean_radiance": self.mean_radiance,
            "estimated_error": self.estimated_error,
            "source": self.source,
        });
        let mut header = header;
        if let Some(f0) = self.view_fresnel {
            header["view_fresnel_f0"] = serde_json::json!(f0);
        }
        let mut json = serde_json::to_string(&header).expect("json");
        // Pad so the data starts on a 16-byte boundary.
        while (16 + json.len()) % 16 != 0 {
            json.push(' ');
        }
        let mut out = Vec::with_capacity(16 + json.len() + 4 * self.data.len() + 8);
        out.extend_from_slice(MAGIC);
        out.extend(if self.view_fresnel.is_some() { VERSION_VIEW_FACTOR } else { VERSION }.to_le_bytes());
        out.extend((json.len() as u32).to_le_bytes());
        out.extend(json.as_bytes());
        for v in &self.data {
            out.extend(v.to_le_bytes());
        }
        let sum = fnv1a(&out);
        out.extend(sum.to_le_bytes());
        out
    }

    /// Parse a `.shrm` file's bytes; `path` names it in errors.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Shrm, GlossyError> {
        let bad = |m: String| GlossyError::file(path, m);
        if bytes.len() < 16 {
            return Err(bad(format!("truncated .shrm file: {} bytes, the fixed header alone is 16", bytes.len())));
        }
        if &bytes[..8] != MAGIC {
            return Err(bad("not a .shrm file (the first 8 bytes are not SHLTSHRM)".into()));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4"));
        if version != VERSION && version != VERSION_VIEW_FACTOR {
            return Err(bad(format!(".shrm version {version} is not supported (this shlight reads versions {VERSION} and {VERSION_VIEW_FACTOR})")));
        }
        let jlen = u32::from_le_bytes(bytes[12..16].try_into().expect("4")) as usize;
        if bytes.len() < 16 + jlen {
            return Err(bad(format!("truncated .shrm file: the header says {jlen} bytes of JSON, but the file has {} bytes", bytes.len())));
        }
        let text = std::str::from_utf8(&bytes[16..16 + jlen]).map_err(|_| bad("the .shrm header is not UTF-8".into()))?;
        let h: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(format!("the .shrm header is not valid JSON: {e}")))?;
        let num = |k: &str| -> Result<usize, GlossyError> {
            h.get(k).and_then(|v| v.as_u64()).map(|v| v as usize).ok_or_else(|| bad(format!("the .shrm header lacks the integer \"{k}\"")))
        };
        let (lmax, view_lmax, rows, cols, channels) = (num("lmax")?, num("view_lmax")?, num("rows")?, num("cols")?, num("channels")?);
        if lmax > MAX_LIGHT_LMAX
            || view_lmax > MAX_VIEW_LMAX
            || !(3..=MAX_SHRM_ROWS).contains(&rows)
            || !(2..=MAX_SHRM_COLS).contains(&cols)
            || !(1..=MAX_SHRM_CHANNELS).contains(&channels)
        {
            return Err(bad(format!(
                "the .shrm header is out of range (lmax {lmax}: at most {MAX_LIGHT_LMAX}; view_lmax {view_lmax}: at most {MAX_VIEW_LMAX}; rows {rows}: 3..={MAX_SHRM_ROWS}; cols {cols}: 2..={MAX_SHRM_COLS}; channels {channels}: 1..={MAX_SHRM_CHANNELS})"
            )));
        }
        let frame = match h.get("frame").and_then(|v| v.as_str()).and_then(Frame::from_name) {
            Some(f) => f,
            None => {
                let shown = match h.get("frame") {
                    Some(serde_json::Value::String(f)) if f.len() <= 40 => format!("{f:?}"),
                    Some(_) => "an unknown value".to_string(),
                    None => "no \"frame\"".to_string(),
                };
                return Err(bad(format!("the .shrm header has {shown}, expected frame \"normal\", \"reflection\" or \"reflection-normal\"")));
            }
        };
        let brdf = h.get("brdf").and_then(|v| v.as_str()).ok_or_else(|| bad("the .shrm header lacks \"brdf\"".into()))?.to_string();
        // Each factor is capped above, so the product fits a u64 (< 2⁵⁴ bytes) on any platform;
        // it is compared with the bytes present before the texels are allocated.
        let want = 16 + jlen as u64 + 4 * (rows as u64 * cols as u64 * num_coeffs(view_lmax) as u64 * channels as u64) + 8;
        if bytes.len() as u64 != want {
            return Err(bad(format!(
                "{} .shrm file: {rows}×{cols} texels × {} coefficients × {channels} channels need {want} bytes, the file has {}",
                if (bytes.len() as u64) < want { "truncated" } else { "oversized" },
                num_coeffs(view_lmax),
                bytes.len()
            )));
        }
        let end = bytes.len() - 8;
        let sum = u64::from_le_bytes(bytes[end..].try_into().expect("8"));
        if sum != fnv1a(&bytes[..end]) {
            return Err(bad("corrupt .shrm file: the checksum does not match".into()));
        }
        let data: Vec<f32> = bytes[16 + jlen..end].chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().expect("4"))).collect();
        if let Some(k) = data.iter().position(|v| !v.is_finite()) {
            let count = data.iter().filter(|v| !v.is_finite()).count();
            return Err(bad(format!("corrupt .shrm file: {count} coefficient values are NaN or infinite (the first, value {k}, is {})", data[k])));
        }
        // Version 2 carries the Fresnel view factor's F0: three numbers in [0.01, 1) (what a build
        // writes); version 1 has none (a key there is ignored, as version 1 readers ignore it).
        let view_fresnel = if version == VERSION_VIEW_FACTOR {
            let f0: Option<Vec<f64>> = h.get("view_fresnel_f0").and_then(|v| v.as_array()).map(|a| a.iter().filter_map(|x| x.as_f64()).collect());
            match f0.as_deref() {
                Some(&[r, g, b]) if [r, g, b].iter().all(|f| (crate::brdf::VIEW_FRESNEL_MIN_F0..1.0).contains(f)) => Some([r, g, b]),
                _ => {
                    return Err(bad(format!(
                        "a version 2 .shrm header needs \"view_fresnel_f0\": three numbers in [{}, 1)",
                        crate::brdf::VIEW_FRESNEL_MIN_F0
                    )))
                }
            }
        } else {
            None
        };
        let mean_radiance: Vec<f64> = h.get("mean_radiance").and_then(|v| v.as_array()).map(|a| a.iter().filter_map(|x| x.as_f64()).collect()).unwrap_or_default();
        Ok(Shrm {
            brdf,
            frame,
            lmax,
            view_lmax,
            rows,
            cols,
            channels,
            mean_radiance,
            estimated_error: h.get("estimated_error").and_then(|v| v.as_f64()),
            source: h.get("source").and_then(|v| v.as_str()).unwrap_or("").to_string(),
            view_fresnel,
            data,
        })
    }

    /// Read a `.shrm` file: a regular file of at most [`MAX_SHRM_FILE_BYTES`], then
    /// [`Shrm::from_bytes`]. Errors name the file.
    pub fn read(path: &Path) -> Result<Shrm, GlossyError> {
        let bytes = shlight_sh::coeffs_file::read_file_capped(path, MAX_SHRM_FILE_BYTES, "a .shrm file")
            .map_err(|e| GlossyError::file(path, format!("cannot read: {e}")))?;
        Shrm::from_bytes(&bytes, path)
    }
}

/// Exit radiance of a reflection map toward the eye `view` at `normal` (both unit, in the world
/// frame), RGB: the function a renderer calls per pixel ([`Shrm::shade`]).
#[inline]
pub fn shade(shrm: &Shrm, normal: [f64; 3], view: [f64; 3]) -> [f32; 3] {
    shrm.shade(normal, view)
}

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}
