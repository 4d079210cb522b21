//! Prefiltered image-based lighting for split-sum GGX shading: the radiance cube mip chain
//! (roughness mapped evenly to mips, `α = roughness²`), the DFG table ([`dfg`]) and the
//! irradiance SH, written as KTX2, PNG/EXR faces or a glTF `EXT_lights_image_based` document
//! ([`output`]).
//!
//! Each mip k of an `L`-level chain of base size N holds `P(R)` ([`ggx`]) at roughness
//! `r_k = k/(L−1)` on `max(1, N >> k)²` faces in the OpenGL/KTX orientation
//! ([`shlight_maps::CubeFace::dir`]), evaluated at texel centres. Mip 0 (r = 0) is the map
//! itself, resampled. The others are built one of two ways, chosen per mip ([`Method`]):
//!
//! * **SH** (frequency space, Ramamoorthi & Hanrahan): `P_lm = f_l L_lm`, the radiance projected
//!   once to [`PrefilterOptions::sh_lmax`], truncated at the smallest band that meets
//!   [`PrefilterOptions::sh_target`] by the error estimate below, evaluated per texel.
//! * **Filtered quadrature** ([`quadrature_faces`]) for the sharp mips, where the SH series would
//!   need hundreds of bands. The lobe is split by a smooth partition of unity in the angle from R
//!   ([`core_window`]): its core (θ < 0.45 rad) by rings at the lobe's mass quantiles (at most
//!   0.07 rad wide, none narrower than a source texel), each cut into at most 64 cells, one look-up
//!   per cell in a box-filtered mip pyramid of the source cube at the level whose texel spans the
//!   cell, trilinearly; its tail (smooth, nearly band-limited) in SH like the blurry mips, with
//!   the Funk–Hecke factors of the windowed kernel. The tail was ~40 % of the nodes and most of
//!   the error of a quadrature-only lobe.
//!
//! [`Choice::Sampling`] is Křivánek & Colbert's filtered importance sampling (Hammersley GGX
//! samples, each read at `lod = ½ log2(Ω_s/Ω_p) + 1`) and [`Choice::Plain`] plain importance
//! sampling of level 0; both were measured against brute force and miss 1 % (docs/formats.md).
//!
//! The SH error estimate is the relative RMS of the dropped bands of the prefiltered map,
//! `sqrt(Σ_{l>L} f_l² e_l / Σ_l f_l² e_l)`, with `e_l` the lighting's band energy (summed over
//! channels) up to the projection order and extrapolated as `e_P (P/l)²` beyond (a natural-image
//! spectrum). SH is used where that estimate is within target, the filtered quadrature otherwise.
pub mod dfg;
pub mod ggx;
pub mod output;

use crate::ExportError;
use rayon::prelude::*;
use shlight_maps::convert::resample;
use shlight_maps::project::{project, ProjectOptions};
use shlight_maps::{EnvMap, Image, Layout};
use shlight_sh::ShCoeffs;
use std::f64::consts::PI;

/// How a mip was (or is to be) computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The map resampled (mip 0, roughness 0).
    Source,
    /// SH convolution with the lobe's zonal factors.
    Sh,
    /// Filtered importance sampling.
    FilteredSampling,
    /// Filtered polar quadrature of the lobe (rings of equal lobe mass, near-square cells, each
    /// cell one pyramid look-up at the level of its solid angle).
    FilteredQuadrature,
    /// Plain importance sampling of the full-resolution source (the baseline of the benchmark).
    PlainSampling,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Source => "source",
            Method::Sh => "sh",
            Method::FilteredSampling => "filtered-sampling",
            Method::FilteredQuadrature => "filtered-quadrature",
            Method::PlainSampling => "plain-sampling",
        }
    }
}

/// Which methods the builder may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Choice {
    /// SH where its estimated error is within target, filtered quadrature elsewhere.
    Auto,
    /// Filtered quadrature for every mip above 0.
    Quadrature,
    /// Filtered importance sampling for every mip above 0.
    Sampling,
    /// Plain importance sampling (no source pyramid) for every mip above 0: the baseline.
    Plain,
}

/// Options of [`prefilter`].
#[derive(Clone, Debug)]
pub struct PrefilterOptions {
    /// Face size of mip 0 (a power of two).
    pub size: usize,
    /// Number of mips (1..=log2(size)+1); roughness `k/(levels−1)`.
    pub levels: usize,
    /// Face size of the source cube the samples look up (a power of two ≥ `size`).
    pub source_size: usize,
    /// Importance samples per texel (filtered sampling).
    pub samples: u32,
    /// Importance samples per texel for [`Choice::Plain`].
    pub plain_samples: u32,
    pub choice: Choice,
    /// The highest SH band the frequency-space path may use.
    pub sh_lmax: usize,
    /// The largest estimated relative RMS error for which a mip is built from SH.
    pub sh_target: f64,
    /// Rings of the filtered quadrature.
    pub rings: usize,
    /// Added to the sample's level `½ log2(Ω_s/Ω_p)` (Křivánek & Colbert use 1).
    pub lod_bias: f64,
}

/// Default importance samples per texel (filtered sampling).
pub const DEFAULT_SAMPLES: u32 = 128;
/// Default highest SH band of the frequency-space path.
pub const DEFAULT_SH_LMAX: usize = 48;
/// Default number of rings of the filtered quadrature.
pub const DEFAULT_RINGS: usize = 32;
/// Default level bias of filtered importance sampling.
pub const DEFAULT_LOD_BIAS: f64 = 1.0;
/// Default SH error target (relative RMS).
pub const DEFAULT_SH_TARGET: f64 = 0.002;

impl PrefilterOptions {
    /// A full chain (`log2(size)+1` mips down to 1×1) from a source cube of
    /// `max(size, natural)` faces, `natural` the face size that matches the input's resolution.
    pub fn new(size: usize, map: &EnvMap) -> PrefilterOptions {
        let levels = size.max(1).ilog2() as usize + 1;
        PrefilterOptions {
            size,
            levels,
            source_size: natural_face_size(map).max(size).next_power_of_two().min(2048),
            samples: DEFAULT_SAMPLES,
            plain_samples: 2048,
            choice: Choice::Auto,
            sh_lmax: DEFAULT_SH_LMAX,
            sh_target: DEFAULT_SH_TARGET,
            lod_bias: DEFAULT_LOD_BIAS,
            rings: DEFAULT_RINGS,
        }
    }

    /// Roughness of mip `k`.
    pub fn roughness(&self, k: usize) -> f64 {
        if self.levels <= 1 {
            0.0
        } else {
            k as f64 / (self.levels - 1) as f64
        }
    }
}

/// The cube face size whose texels have about the solid angle of the input's texels
/// (`√(texels/6)`, rounded down to a power of two).
pub fn natural_face_size(map: &EnvMap) -> usize {
    let n = ((map.texel_count() as f64 / 6.0).sqrt() as usize).max(1);
    1 << n.ilog2()
}

/// One mip of the chain.
#[derive(Clone, Debug)]
pub struct Level {
    pub roughness: f64,
    pub method: Method,
    /// The SH band the SH path truncated at.
    pub sh_lmax: Option<usize>,
    /// The SH path's estimated relative RMS error at the highest allowed band (what the choice
    /// was made on; `None` for mip 0).
    pub sh_estimate: Option<f64>,
    /// The filtered quadrature's SH tail ([`core_window`]): its band and the estimated relative
    /// RMS error (of the whole mip) of the bands dropped beyond it.
    pub tail: Option<(usize, f64)>,
    /// Six faces, `+X −X +Y −Y +Z −Z`, OpenGL/KTX orientation, linear radiance.
    pub faces: Vec<Image>,
    /// Wall-clock seconds this mip took (the shared projection and pyramid not included).
    pub seconds: f64,
}

impl Level {
    pub fn size(&self) -> usize {
        self.faces[0].width()
    }
}

/// The prefiltered chain and the radiance SH it used (lmax = the projection order).
#[derive(Clone, Debug)]
pub struct Chain {
    pub levels: Vec<Level>,
    pub radiance_sh: ShCoeffs,
}

fn check(opts: &PrefilterOptions) -> Result<(), ExportError> {
    let bad = |s: String| Err(ExportError::Value(s));
    if !opts.size.is_power_of_two() || opts.size > 4096 {
        return bad(format!("the cube size must be a power of two up to 4096, got {}", opts.size));
    }
    let max_levels = opts.size.ilog2() as usize + 1;
    if opts.levels == 0 || opts.levels > max_levels {
        return bad(format!("a {0}x{0} chain has 1..={max_levels} mips, asked for {1}", opts.size, opts.levels));
    }
    if !opts.source_size.is_power_of_two() || opts.source_size < opts.size || opts.source_size > 4096 {
        return bad(format!("the source cube size must be a power of two from {} to 4096, got {}", opts.size, opts.source_size));
    }
    if opts.samples == 0 || opts.plain_samples == 0 || opts.samples > 1 << 20 || opts.plain_samples > 1 << 20 {
        return bad("importance samples per texel must be 1..=1048576".into());
    }
    if opts.sh_lmax > 200 {
        return bad(format!("the SH path's band limit is at most 200, got {}", opts.sh_lmax));
    }
    Ok(())
}

/// Build the prefiltered chain of `map` (3 channels, linear radiance, any layout).
pub fn prefilter(map: &EnvMap, opts: &PrefilterOptions) -> Result<Chain, ExportError> {
    check(opts)?;
    let err = |e: shlight_maps::MapError| ExportError::Value(e.to_string());
    let radiance_sh = project(map, &ProjectOptions::new(opts.sh_lmax.max(2))).map_err(err)?;
    let energy = band_energy(&radiance_sh);
    let needs_pyramid = opts.levels > 1;
    let pyramid = if needs_pyramid { Some(Pyramid::new(map, opts.source_size)?) } else { None };
    let mut levels = Vec::with_capacity(opts.levels);
    for k in 0..opts.levels {
        let n = (opts.size >> k).max(1);
        let roughness = opts.roughness(k);
        let started = std::time::Instant::now();
        if k == 0 {
            let faces = resample(map, Layout::Faces, opts.size, opts.size, 4).map_err(err)?.into_images();
            levels.push(Level { roughness, method: Method::Source, sh_lmax: None, sh_estimate: None, tail: None, faces, seconds: started.elapsed().as_secs_f64() });
            continue;
        }
        let alpha = ggx::alpha_of_roughness(roughness);
        let pyramid = pyramid.as_ref().expect("built for levels > 1");
        let mut level = Level { roughness, method: Method::FilteredQuadrature, sh_lmax: None, sh_estimate: None, tail: None, faces: Vec::new(), seconds: 0.0 };
        match opts.choice {
            Choice::Plain => {
                level.method = Method::PlainSampling;
                level.faces = pyramid.sample(n, alpha, opts.plain_samples, None);
            }
            Choice::Sampling => {
                level.method = Method::FilteredSampling;
                level.faces = pyramid.sample(n, alpha, opts.samples, Some(opts.lod_bias));
            }
            Choice::Quadrature => {
                let (faces, tail) = quadrature_faces(pyramid, &radiance_sh, &energy, n, alpha, opts.rings)?;
                (level.faces, level.tail) = (faces, Some(tail));
            }
            Choice::Auto => {
                let factors = ggx::zonal_factors(alpha, 8 * opts.sh_lmax.max(2));
                let (lmax, estimate) = choose_band(&factors, &energy, opts.sh_lmax, opts.sh_target);
                level.sh_estimate = Some(estimate);
                if estimate <= opts.sh_target {
                    level.method = Method::Sh;
                    level.sh_lmax = Some(lmax);
                    level.faces = sh_faces(&radiance_sh, &factors, lmax, n)?;
                } else {
                    let (faces, tail) = quadrature_faces(pyramid, &radiance_sh, &energy, n, alpha, opts.rings)?;
                    (level.faces, level.tail) = (faces, Some(tail));
                }
            }
        }
        level.seconds = started.elapsed().as_secs_f64();
        levels.push(level);
    }
    Ok(Chain { levels, radiance_sh })
}

/// `e_l = Σ_m Σ_channels L_lm²`.
pub fn band_energy(c: &ShCoeffs) -> Vec<f64> {
    (0..=c.lmax()).map(|l| c.band_energy(l).iter().sum()).collect()
}

/// The smallest band `L ≤ lmax` whose estimated relative RMS truncation error is within
/// `target`, and the estimate at that band (or `lmax` and its estimate when none is).
/// `factors` run past `lmax`; `energy` holds the bands up to the projection order `P = lmax`,
/// extrapolated as `e_P (P/l)²` beyond.
pub fn choose_band(factors: &[f64], energy: &[f64], lmax: usize, target: f64) -> (usize, f64) {
    let terms = band_terms(factors, energy);
    let total: f64 = terms.iter().sum();
    if total <= 0.0 {
        return (0, 0.0);
    }
    // tail[L] = Σ_{l > L} terms[l].
    let mut tail = vec![0.0; terms.len()];
    for l in (0..terms.len() - 1).rev() {
        tail[l] = tail[l + 1] + terms[l + 1];
    }
    let estimate = |l: usize| (tail[l] / total).sqrt();
    for l in 0..=lmax.min(terms.len() - 1) {
        if estimate(l) <= target {
            return (l, estimate(l));
        }
    }
    (lmax, estimate(lmax.min(terms.len() - 1)))
}

/// `f_l² e_l` for every band of `factors`, `e_l` the lighting's band energy up to the projection
/// order `P` and `e_P (P/l)²` beyond.
fn band_terms(factors: &[f64], energy: &[f64]) -> Vec<f64> {
    let p = energy.len() - 1;
    let e = |l: usize| if l <= p { energy[l] } else { energy[p] * (p as f64 / l as f64).powi(2) };
    factors.iter().enumerate().map(|(l, f)| f * f * e(l)).collect()
}

/// Inner and outer angle (radians from R) of the split between the filtered quadrature (the
/// lobe's core) and SH (its tail): [`core_window`].
pub const CORE_SPLIT: (f64, f64) = (0.15, 0.45);

/// The core's share `w(θ)` of the lobe at angle θ from R, a raised-cosine partition of unity:
/// 1 below `CORE_SPLIT.0`, 0 above `CORE_SPLIT.1`, `½(1 + cos(π(θ − θ₀)/(θ₁ − θ₀)))` between.
/// The tail `1 − w` is smooth (C¹) and the kernel there is slowly varying, so its convolution is
/// nearly band-limited: for the GGX lobes at r ≤ 0.25 the bands beyond 48 hold less than 1e-5 of
/// the prefiltered map's RMS (estimate of [`quadrature_faces`], printed per mip).
pub fn core_window(theta: f64) -> f64 {
    let (t0, t1) = CORE_SPLIT;
    if theta <= t0 {
        1.0
    } else if theta >= t1 {
        0.0
    } else {
        0.5 * (1.0 + (PI * (theta - t0) / (t1 - t0)).cos())
    }
}

/// The filtered-quadrature mip at `alpha`: `P = F · Q + T`, where `Q` is the normalized filtered
/// quadrature of the core `K w` ([`quadrature_nodes`], θ < `CORE_SPLIT.1`), `F = ∫K w / ∫K` its
/// exact share of the lobe, and `T` the tail `K (1 − w)` convolved in SH: `T_lm = g_l L_lm`,
/// `g_l = ∫ K (1 − w) P_l / ∫ K` (Funk–Hecke, [`ggx::kernel_moments`]) up to the projection order
/// of `radiance`. Also returns that order and the estimated relative RMS of the bands dropped
/// beyond it (the [`choose_band`] estimate of the tail, relative to the whole mip).
fn quadrature_faces(pyramid: &Pyramid, radiance: &ShCoeffs, energy: &[f64], n: usize, alpha: f64, rings: usize) -> Result<(Vec<Image>, (usize, f64)), ExportError> {
    let err = |e: shlight_sh::ShError| ExportError::Value(e.to_string());
    let lmax = radiance.lmax();
    let full = ggx::kernel_moments(alpha, 4 * lmax, |_| 1.0);
    let core_share = ggx::kernel_moments(alpha, 0, core_window)[0] / full[0];
    let tail: Vec<f64> = ggx::kernel_moments(alpha, 4 * lmax, |th| 1.0 - core_window(th)).iter().map(|m| m / full[0]).collect();
    let dropped: f64 = band_terms(&tail, energy)[lmax + 1..].iter().sum();
    let total: f64 = band_terms(&full.iter().map(|m| m / full[0]).collect::<Vec<f64>>(), energy).iter().sum();
    let estimate = if total > 0.0 { (dropped / total).sqrt() } else { 0.0 };
    let mut c = radiance.clone();
    c.scale_bands(&tail[..=lmax]).map_err(err)?;
    let ch = c.channels();
    let s = pyramid.size() as f64;
    let core = pyramid.filter(n, &quadrature_nodes(alpha, rings, 4.0 * PI / (6.0 * s * s), CORE_SPLIT.1, core_window));
    let faces = core
        .into_iter()
        .zip(face_directions(n))
        .map(|(im, dirs)| {
            let mut t = vec![0.0; dirs.len() * ch];
            c.eval_batch(&dirs, &mut t).map_err(err)?;
            let data = im
                .data()
                .chunks_exact(3)
                .zip(t.chunks_exact(ch))
                .flat_map(|(q, tv)| [0, 1, 2].map(|k| (core_share * q[k] as f64 + tv[k.min(ch - 1)]).max(0.0) as f32))
                .collect();
            Image::from_data(n, n, data).map_err(|e| ExportError::Value(e.to_string()))
        })
        .collect::<Result<Vec<Image>, ExportError>>()?;
    Ok((faces, (lmax, estimate)))
}

/// Texel-centre directions of the six `n×n` faces (OpenGL orientation), face by face, row-major.
pub fn face_directions(n: usize) -> Vec<Vec<[f64; 3]>> {
    let grid = EnvMap::blank(Layout::Faces, n, n).expect("valid size");
    (0..6).map(|f| (0..n * n).map(|i| grid.texel_dir(f, i % n, i / n)).collect()).collect()
}

fn sh_faces(radiance: &ShCoeffs, factors: &[f64], lmax: usize, n: usize) -> Result<Vec<Image>, ExportError> {
    let err = |e: shlight_sh::ShError| ExportError::Value(e.to_string());
    let mut c = radiance.with_lmax(lmax).map_err(err)?;
    c.scale_bands(&factors[..=lmax]).map_err(err)?;
    let ch = c.channels();
    face_directions(n)
        .into_iter()
        .map(|dirs| {
            let mut out = vec![0.0; dirs.len() * ch];
            c.eval_batch(&dirs, &mut out).map_err(err)?;
            // A truncated series rings below zero near bright sources: radiance is clamped at 0.
            let data = out.chunks_exact(ch).flat_map(|v| [v[0].max(0.0) as f32, v[1.min(ch - 1)].max(0.0) as f32, v[2.min(ch - 1)].max(0.0) as f32]).collect();
            Image::from_data(n, n, data).map_err(|e| ExportError::Value(e.to_string()))
        })
        .collect()
}

/// The source cube and its box-filtered mip pyramid (level j: `S >> j`, down to 1×1).
pub struct Pyramid {
    levels: Vec<EnvMap>,
}

impl Pyramid {
    /// Resample `map` to `size`² faces (2×2 subsamples per texel) and box-filter it down.
    pub fn new(map: &EnvMap, size: usize) -> Result<Pyramid, ExportError> {
        let err = |e: shlight_maps::MapError| ExportError::Value(e.to_string());
        let mut levels = vec![resample(map, Layout::Faces, size, size, 2).map_err(err)?];
        while levels.last().expect("non-empty").face_size().unwrap_or(1) > 1 {
            let prev = levels.last().expect("non-empty");
            let faces: Vec<Image> = prev.images().iter().map(halve).collect();
            levels.push(EnvMap::from_faces(faces).map_err(err)?);
        }
        Ok(Pyramid { levels })
    }

    /// Face size of level 0.
    pub fn size(&self) -> usize {
        self.levels[0].face_size().expect("faces")
    }

    /// Trilinear look-up at a fractional level (clamped to the pyramid): bilinear within the
    /// face the direction hits (clamped at its edges, as `EnvMap::lookup` of a cube) on the two
    /// levels around `lod`.
    pub fn lookup(&self, dir: [f64; 3], lod: f64) -> [f64; 3] {
        let top = (self.levels.len() - 1) as f64;
        let lod = lod.clamp(0.0, top);
        // lod ≥ 0: truncation is floor (f64::floor is a libm call on baseline x86-64).
        let j = lod as usize;
        let f = lod - j as f64;
        // The face and its (s, t) once for both levels.
        let (face, s, t) = shlight_maps::CubeFace::from_dir(dir);
        let at = |j: usize| {
            let im = &self.levels[j].images()[face as usize];
            bilinear_face(im.data(), im.width(), s, t)
        };
        let a = at(j);
        if f == 0.0 || j + 1 >= self.levels.len() {
            return [a[0] as f64, a[1] as f64, a[2] as f64];
        }
        let b = at(j + 1);
        [0, 1, 2].map(|k| (1.0 - f) * a[k] as f64 + f * b[k] as f64)
    }

    /// Importance-sampled prefilter of six `n×n` faces at `alpha` with `samples` per texel;
    /// `lod_bias`: Křivánek–Colbert level selection with that bias, `None`: every sample reads
    /// level 0. Each sample weighs `n·l`.
    pub fn sample(&self, n: usize, alpha: f64, samples: u32, lod_bias: Option<f64>) -> Vec<Image> {
        let lobe = ggx::sample_directions(alpha, samples);
        // Texel solid angle of level 0 (the cube's mean) and each sample's solid angle 1/(N pdf),
        // N the samples drawn (those dropped below the horizon included: the pdf is over all N).
        let s = self.size() as f64;
        let omega_p = 4.0 * PI / (6.0 * s * s);
        let nodes: Vec<Node> = lobe
            .iter()
            .map(|x| Node {
                dir: x.dir,
                weight: x.n_dot_l,
                lod: match lod_bias {
                    Some(bias) => (0.5 * (1.0 / (samples as f64 * x.pdf) / omega_p).log2() + bias).max(0.0),
                    None => 0.0,
                },
            })
            .collect();
        self.filter(n, &nodes)
    }

    /// Six `n×n` faces, each texel the normalized weighted sum `Σ w v / Σ w` of the pyramid read
    /// at every node (directions in the lobe's frame, R = +z, turned to the texel's direction).
    fn filter(&self, n: usize, nodes: &[Node]) -> Vec<Image> {
        face_directions(n)
            .into_iter()
            .map(|dirs| {
                let data: Vec<f32> = dirs
                    .par_iter()
                    .flat_map_iter(|r| {
                        let (t, b) = ggx::tangent_frame(*r);
                        let (mut acc, mut wsum) = ([0.0f64; 3], 0.0);
                        for x in nodes {
                            let d = x.dir;
                            let l = [0, 1, 2].map(|k| d[0] * t[k] + d[1] * b[k] + d[2] * r[k]);
                            let v = self.lookup(l, x.lod);
                            for k in 0..3 {
                                acc[k] += x.weight * v[k];
                            }
                            wsum += x.weight;
                        }
                        acc.map(|a| if wsum > 0.0 { (a / wsum) as f32 } else { 0.0 })
                    })
                    .collect();
                Image::from_data(n, n, data).expect("sizes match")
            })
            .collect()
    }
}

/// One node of the filtered quadrature: the light direction in the lobe's frame (R = +z), its
/// weight `K(θ) dω` and its pyramid level.
#[derive(Clone, Copy, Debug)]
struct Node {
    dir: [f64; 3],
    weight: f64,
    lod: f64,
}

/// The nodes of the filtered quadrature at `alpha` of the kernel times `window(θ)`, over
/// θ ∈ [0, `theta_max`], for a pyramid whose level-0 texels subtend `omega_p`.
///
/// Ring edges in θ_l are the lobe's mass quantiles (equal mass of `D(n·h)(n·h)` between edges:
/// `θ_l = 2θ_h`, `cos²θ_h = (1 − u)/(1 + (α² − 1)u)` at `u = k/rings · u_end`, `u_end` the mass
/// inside θ_h = π/4), an edge closer than one level-0 texel side `√Ω_p` to the previous one skipped
/// (no cell smaller than what the source resolves), rings wider than `MAX_RING` split evenly.
/// Each ring is cut into `N_φ ≈ 2π sin θ / Δθ` (3..=`MAX_PHI`) cells; its node sits at the ring's
/// weighted mean angle and weighs the ring's exact share `Δφ ∫ K w sin θ dθ` (8-point
/// Gauss–Legendre over the ring), and reads the level whose texel spans the cell's longer side
/// `s`, `½ log2(s²/Ω_p)`.
fn quadrature_nodes(alpha: f64, rings: usize, omega_p: f64, theta_max: f64, window: impl Fn(f64) -> f64) -> Vec<Node> {
    let a2 = alpha * alpha;
    let c_end2 = (0.25 * PI).cos().powi(2);
    let u_end = (1.0 - c_end2) / (1.0 + (a2 - 1.0) * c_end2);
    let theta_l = |u: f64| 2.0 * ((1.0 - u) / (1.0 + (a2 - 1.0) * u)).sqrt().clamp(-1.0, 1.0).acos();
    const MAX_RING: f64 = 0.07;
    const MAX_PHI: usize = 64;
    let min_ring = omega_p.sqrt();
    let theta_max = theta_max.min(0.5 * PI);
    let mut edges = vec![0.0];
    for k in 1..=rings {
        let last = *edges.last().expect("non-empty");
        if last >= theta_max {
            break;
        }
        let t = theta_l(u_end * k as f64 / rings as f64).min(theta_max);
        if t - last < min_ring && t < theta_max {
            continue;
        }
        let pieces = ((t - last) / MAX_RING).ceil().max(1.0) as usize;
        for p in 1..=pieces {
            edges.push(last + (t - last) * p as f64 / pieces as f64);
        }
    }
    if *edges.last().expect("non-empty") < theta_max {
        let last = *edges.last().expect("non-empty");
        let pieces = ((theta_max - last) / MAX_RING).ceil().max(1.0) as usize;
        for p in 1..=pieces {
            edges.push(last + (theta_max - last) * p as f64 / pieces as f64);
        }
    }
    let (gx, gw) = shlight_sh::quadrature::gauss_legendre(8);
    let mut nodes = Vec::new();
    for w in edges.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let dth = t1 - t0;
        // The ring's mass ∫ K w sin θ dθ and its mean angle.
        let (mut mass, mut moment) = (0.0, 0.0);
        for (x, g) in gx.iter().zip(&gw) {
            let th = 0.5 * (t0 + t1) + 0.5 * dth * x;
            let m = 0.5 * dth * g * ggx::kernel(th.cos(), alpha) * window(th) * th.sin();
            mass += m;
            moment += m * th;
        }
        if mass <= 0.0 {
            continue;
        }
        let th = moment / mass;
        let n_phi = ((2.0 * PI * th.sin() / dth).round() as usize).clamp(3, MAX_PHI);
        let dphi = 2.0 * PI / n_phi as f64;
        let weight = mass * dphi;
        // The look-up covers the cell's longer side (cells are square up to MAX_PHI).
        let side = dth.max(th.sin() * dphi);
        let lod = (0.5 * (side * side / omega_p).log2()).max(0.0);
        let (st, ct) = th.sin_cos();
        for j in 0..n_phi {
            let ph = dphi * (j as f64 + 0.5);
            nodes.push(Node { dir: [st * ph.cos(), st * ph.sin(), ct], weight, lod });
        }
    }
    nodes
}

/// Bilinear look-up of an `n×n` RGB face (row-major f32 triples) at face coordinates
/// `(s, t) ∈ [−1, 1]²`, texel centres at `(i + ½)/n`, clamped at the edges: the arithmetic of
/// `Image::bilinear` without wrap, with the floors as truncations of non-negative values.
#[inline]
fn bilinear_face(data: &[f32], n: usize, s: f64, t: f64) -> [f32; 3] {
    let last = (n - 1) as f64;
    let fx = ((s + 1.0) * 0.5 * n as f64 - 0.5).clamp(0.0, last);
    let fy = ((t + 1.0) * 0.5 * n as f64 - 0.5).clamp(0.0, last);
    let (x0, y0) = (fx as usize, fy as usize);
    let (ax, ay) = ((fx - x0 as f64) as f32, (fy - y0 as f64) as f32);
    let (x1, y1) = ((x0 + 1).min(n - 1), (y0 + 1).min(n - 1));
    let p = |x: usize, y: usize| {
        let i = 3 * (y * n + x);
        [data[i], data[i + 1], data[i + 2]]
    };
    let (a, b, c, d) = (p(x0, y0), p(x1, y0), p(x0, y1), p(x1, y1));
    [0, 1, 2].map(|k| {
        let top = a[k] + (b[k] - a[k]) * ax;
        let bot = c[k] + (d[k] - c[k]) * ax;
        top + (bot - top) * ay
    })
}

/// 2×2 box filter of a square face (sizes ≥ 2; a 1×1 face is returned as is).
fn halve(im: &Image) -> Image {
    let n = im.width();
    if n < 2 {
        return im.clone();
    }
    let h = n / 2;
    let mut out = Image::new(h, h).expect("valid size");
    for y in 0..h {
        for x in 0..h {
            let mut v = [0.0f32; 3];
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let p = im.get(2 * x + dx, 2 * y + dy);
                for k in 0..3 {
                    v[k] += 0.25 * p[k];
                }
            }
            out.set(x, y, v);
        }
    }
    out
}
