//! The ground truth: a seeded Monte Carlo path tracer of the same scene the PRT modes draw.
//!
//! Scene: the mesh with a Lambertian albedo ρ (constant or per vertex, interpolated), lit by a
//! distant [`Environment`] (the map, or its SH reconstruction at a chosen lmax so it can be
//! compared with PRT exactly), seen through the same primary hits ([`HitBuffer`]: one ray through
//! each pixel centre, so both renderers shade the very same surface points).
//!
//! Estimator, per pixel and sample: from the primary hit, a path of at most `B + 1` segments
//! (direct lighting plus `B` bounces). Each segment leaves the current point in a
//! cosine-weighted direction about the interpolated shading normal (so the Lambertian
//! `(ρ/π) cos θ / pdf` is just ρ), starting off the surface by the model's ray offset on the side
//! the direction points into (as the PRT bake does). A segment that escapes adds
//! `throughput · L(direction)`; one that hits a front face continues from there with
//! `throughput *= ρ(hit)` unless it was the last allowed segment; a back-face hit follows the
//! hit buffer's [`BackFaces`] policy, as the PRT bake does: black ends the path with nothing
//! (back faces block and reflect nothing), two-sided continues from it as from a front hit with
//! the shading and geometric normals flipped (same albedo). With `B` bounces this
//! estimates exactly what interreflected PRT with `B` bounces approximates, `B = 0` being
//! shadowed PRT.
//!
//! Sample numbers: every random decision of every vertex is low-discrepancy, from Owen-scrambled
//! Sobol points ([`shlight_sh::sobol`], Burley 2020's padded 2-D pairs): sample `s` of a pixel is
//! point `s` of the sequence, each pixel has its own scrambling seed, and vertex `d` (0 = the
//! primary hit) draws pair `3d` for its continuation direction, pair `3d + 1` for its light
//! sample and pair `3d + 2` for its lobe choice (glossy primary hits). Each 2-D decision over a
//! pixel's first `2^k` samples is a (0, k, 2)-net (stratified in every dyadic way at once); pairs
//! are decorrelated by independent shuffles, so the estimate stays unbiased (every sample point
//! is uniform) and the variance falls faster than `1/spp` where the integrand is smooth.
//!
//! With [`Sampling::Mis`] (the default of `shlight render`) every vertex also draws one direction
//! from the environment's brightness ([`EnvSampler`]) and casts a shadow ray; the two strategies
//! are combined with the power heuristic, `w_l = p_l² / (p_l² + p_c²)` for the light sample
//! (contribution `throughput · L · cos/(π p_l) · w_l`) and `w_c = p_c² / (p_c² + p_l²)` for an
//! escaping continuation (`p_c = cos/π`). The expected value is the same; small bright sources
//! (the windows of a light probe) stop producing fireflies.
//!
//! Glossy surfaces ([`path_trace_glossy`]): the primary hits may instead be made of
//! `kd × Lambert(ρ) + ks ×` a `shlight-glossy` BRDF ([`GlossyMaterial`]), the BRDF crate's kernel
//! `f · cos θ_i` importance-sampled per lobe ([`glossy_sampling`]) and combined with the
//! environment sample by the same power heuristic; later vertices stay Lambertian. With
//! [`Visibility::Off`] nothing is traced: the environment's `∫ L ρ̂ dω`, what an SH reflection
//! map shades. Without a glossy surface the code path and the images are the diffuse tracer's,
//! bit for bit.
//!
//! Determinism: sample `s` of pixel `k` is point `s` of the sequence scrambled by
//! [`pixel_seed`]`(seed, k)`; pixels are
//! processed in fixed chunks and each pixel sums its samples in a fixed order, so an image is
//! bit-identical for a seed on any number of threads.
use crate::environment::Environment;
use crate::error::{RenderError, Result};
use crate::mesh::{BackFaces, HitBuffer, Scene, VertexAlbedo};
use rayon::prelude::*;
use shlight_geometry::{spawn_ray, Hit, Ray};
use shlight_maps::Image;
use shlight_sh::rng::Rng;
use shlight_sh::sobol::SobolPair;
use shlight_transfer::sampling::tangent_frame;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

#[path = "glossy_sampling.rs"]
pub mod glossy_sampling;
pub use glossy_sampling::GlossyMaterial;

/// How each path vertex gathers the environment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// Cosine-weighted directions only; an escaping segment adds `throughput · L`.
    Cosine,
    /// Multiple importance sampling (Veach's power heuristic) of two strategies at every vertex:
    /// a direction drawn from the environment's own brightness (an [`EnvSampler`] tabulated from
    /// it) tested with a shadow ray, and the cosine-weighted continuation of the path. Unbiased
    /// like [`Sampling::Cosine`], far less noisy under small bright sources.
    Mis,
}

/// Path-tracer settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathOptions {
    /// Samples (paths) per pixel, ≥ 1.
    pub spp: usize,
    /// Bounces after the direct segment (0: direct lighting with shadows only).
    pub bounces: usize,
    pub seed: u64,
    pub sampling: Sampling,
}

/// Most samples per pixel.
pub const MAX_SPP: usize = 1 << 16;
/// Most bounces.
pub const MAX_BOUNCES: usize = 64;

/// What a run did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathStats {
    /// Pixels shaded (front-facing primary hits).
    pub pixels: usize,
    /// Paths traced (pixels × spp).
    pub paths: u64,
    /// Secondary rays traced (shadow rays included, primary rays not).
    pub rays: u64,
    pub seconds: f64,
}

impl PathStats {
    pub fn paths_per_second(&self) -> f64 {
        self.paths as f64 / self.seconds.max(1e-12)
    }
    pub fn rays_per_second(&self) -> f64 {
        self.rays as f64 / self.seconds.max(1e-12)
    }
}

/// Importance sampling of an environment: a piecewise-constant density over a lat-long grid of
/// cells (`2n × n`, the project's lat-long frame: row 0 at +y, azimuth `a = atan2(x, −z)`), each
/// cell's probability `0.9 · Y_cell Ω_cell / Σ Y Ω + 0.1 · Ω_cell / 4π` with `Y_cell` the mean
/// luminance magnitude of 4×4 (fine tables: 2×2) looks inside the cell (the uniform part keeps the density positive
/// everywhere, so the estimator stays unbiased wherever the tabulation misses light). Directions
/// are uniform in solid angle inside the chosen cell.
#[derive(Clone, Debug)]
pub struct EnvSampler {
    w: usize,
    h: usize,
    /// `cos p` at the row edges (h + 1 values, from +1 down to −1).
    cos_edge: Vec<f64>,
    /// Cumulative row probabilities (h + 1).
    row_cdf: Vec<f64>,
    /// Per row, cumulative column probabilities within the row (w + 1 each).
    col_cdf: Vec<f64>,
    /// Probability of each cell (h × w).
    cell_p: Vec<f64>,
    /// Guide table of `row_cdf` ([`guide_table`], [`GUIDE_BUCKETS`] + 1 entries).
    row_guide: Vec<u32>,
    /// Per row, the guide table of its `col_cdf` ([`GUIDE_BUCKETS`] + 1 entries each).
    col_guide: Vec<u32>,
}

/// Buckets of the guide tables that start each inversion of a tabulated CDF (a power of two, so
/// that `u · GUIDE_BUCKETS` and `g / GUIDE_BUCKETS` are exact in floating point).
const GUIDE_BUCKETS: usize = 64;

/// The guide table of a non-decreasing `cdf` (Chen and Asau's cutpoints): entry `g` is the
/// number of values `≤ g / GUIDE_BUCKETS`, with entry 0 set to 0 and the last to `cdf.len()`
/// (bounds that hold for any `u`). For `u` in bucket `g = ⌊u · GUIDE_BUCKETS⌋` the number of
/// values `≤ u` lies between entries `g` and `g + 1`, so the search for it only reads that
/// stretch of `cdf` (on average `cdf.len() / GUIDE_BUCKETS` values) and finds the very index a
/// search of the whole `cdf` finds.
fn guide_table(cdf: &[f64]) -> Vec<u32> {
    let mut g: Vec<u32> = (0..=GUIDE_BUCKETS).map(|b| cdf.partition_point(|&c| c <= b as f64 / GUIDE_BUCKETS as f64) as u32).collect();
    g[0] = 0;
    g[GUIDE_BUCKETS] = cdf.len() as u32;
    g
}

const SUB: usize = 4;

impl EnvSampler {
    /// Tabulate `env` on `2n × n` cells.
    pub fn new(env: &Environment, n: usize) -> EnvSampler {
        Self::with_looks(env, n, SUB, 0.1)
    }

    /// The tabulation [`path_trace`] uses: [`ENV_SAMPLER_ROWS`] rows (4×4 looks per cell) for SH
    /// light (smooth); for a map about one cell per texel, `n = √(texels / 2)` rows clamped to
    /// [`ENV_SAMPLER_ROWS`] … [`ENV_SAMPLER_MAX_ROWS`] (2×2 looks per cell), so that a small
    /// bright source (a window of a light probe) is sampled in proportion to its own texels.
    /// Measured on the bunny under Grace (1024×512 lat-long, 64 spp, 2 bounces): 512 rows have
    /// 0.65× the variance per pixel of 128.
    pub fn for_environment(env: &Environment) -> EnvSampler {
        match env {
            Environment::Map { map, .. } => {
                let rows = ((map.texel_count() as f64 / 2.0).sqrt() as usize).clamp(ENV_SAMPLER_ROWS, ENV_SAMPLER_MAX_ROWS);
                Self::with_looks(env, rows, if rows > ENV_SAMPLER_ROWS { 2 } else { SUB }, 0.1)
            }
            Environment::Sh(_) => Self::new(env, ENV_SAMPLER_ROWS),
        }
    }

    /// `2n × n` cells, `sub × sub` looks per cell, a fraction `uniform` of uniform density.
    fn with_looks(env: &Environment, n: usize, sub: usize, uniform: f64) -> EnvSampler {
        let (w, h) = (2 * n.max(1), n.max(1));
        let cos_edge: Vec<f64> = (0..=h).map(|i| (std::f64::consts::PI * i as f64 / h as f64).cos()).collect();
        let dphi = 2.0 * std::f64::consts::PI / w as f64;
        // The looks are a separable grid: polar angle p by row and sub-row, azimuth a by column
        // and sub-column, so their sines and cosines are computed once per sub-row and once per
        // sub-column (the same expressions as per look, so the same values).
        let azimuth_sin_cos: Vec<(f64, f64)> = (0..w * sub)
            .map(|js| {
                let (j, sj) = (js / sub, js % sub);
                let a = std::f64::consts::PI * (2.0 * (j as f64 + (sj as f64 + 0.5) / sub as f64) / w as f64 - 1.0);
                (a.sin(), a.cos())
            })
            .collect();
        let rows: Vec<Vec<f64>> = (0..h)
            .into_par_iter()
            .map(|i| {
                let omega = dphi * (cos_edge[i] - cos_edge[i + 1]);
                let polar_sin_cos: Vec<(f64, f64)> = (0..sub)
                    .map(|si| {
                        let p = std::f64::consts::PI * (i as f64 + (si as f64 + 0.5) / sub as f64) / h as f64;
                        (p.sin(), p.cos())
                    })
                    .collect();
                let mut dirs = Vec::with_capacity(w * sub * sub);
                for j in 0..w {
                    for &(sp, cp) in &polar_sin_cos {
                        for &(sa, ca) in &azimuth_sin_cos[j * sub..(j + 1) * sub] {
                            dirs.push([(sp * sa) as f32, cp as f32, (-sp * ca) as f32]);
                        }
                    }
                }
                let (mut y, mut rad) = (Vec::new(), Vec::new());
                env.radiance_batch(&dirs, &mut y, &mut rad);
                rad.chunks_exact(sub * sub)
                    .map(|c| {
                        let m: f64 = c.iter().map(|r| (0.2126 * r[0] as f64 + 0.7152 * r[1] as f64 + 0.0722 * r[2] as f64).abs()).sum::<f64>();
                        let m = m / (sub * sub) as f64;
                        if m.is_finite() { m * omega } else { 0.0 }
                    })
                    .collect()
            })
            .collect();
        let total: f64 = rows.iter().flatten().sum();
        let mut cell_p = Vec::with_capacity(w * h);
        for (i, r) in rows.iter().enumerate() {
            let omega = dphi * (cos_edge[i] - cos_edge[i + 1]);
            for &v in r {
                let light = if total > 0.0 { v / total } else { 0.0 };
                let uni = omega / (4.0 * std::f64::consts::PI);
                cell_p.push(if total > 0.0 { (1.0 - uniform) * light + uniform * uni } else { uni });
            }
        }
        let mut row_cdf = vec![0.0; h + 1];
        let mut col_cdf = vec![0.0; h * (w + 1)];
        for i in 0..h {
            let row = &cell_p[i * w..(i + 1) * w];
            let rs: f64 = row.iter().sum();
            row_cdf[i + 1] = row_cdf[i] + rs;
            let c = &mut col_cdf[i * (w + 1)..(i + 1) * (w + 1)];
            for j in 0..w {
                c[j + 1] = c[j] + row[j];
            }
            for x in c.iter_mut() {
                *x /= rs.max(f64::MIN_POSITIVE);
            }
            c[w] = 1.0;
        }
        let last = row_cdf[h];
        row_cdf.iter_mut().for_each(|x| *x /= last);
        row_cdf[h] = 1.0;
        let row_guide = guide_table(&row_cdf);
        let col_guide = col_cdf.chunks_exact(w + 1).flat_map(guide_table).collect();
        EnvSampler { w, h, cos_edge, row_cdf, col_cdf, cell_p, row_guide, col_guide }
    }

    /// Index `k` with `cdf[k] ≤ u < cdf[k+1]` and the position of `u` inside that interval.
    /// `guide` is `cdf`'s [`guide_table`]: the search reads only the stretch of `cdf` that
    /// `u`'s bucket spans.
    fn invert(cdf: &[f64], guide: &[u32], u: f64) -> (usize, f64) {
        let g = guide_bucket(u);
        Self::invert_in(cdf, guide[g] as usize, guide[g + 1] as usize, u)
    }

    /// [`EnvSampler::invert`] given that the number of values `≤ u` lies in `lo ..= hi` (a
    /// guide table's bounds): only `cdf[lo..hi]` is searched.
    #[inline]
    fn invert_in(cdf: &[f64], lo: usize, hi: usize, u: f64) -> (usize, f64) {
        let n = cdf.len() - 1;
        let above = lo + cdf[lo..hi].partition_point(|&c| c <= u);
        let k = above.saturating_sub(1).min(n - 1);
        let (a, b) = (cdf[k], cdf[k + 1]);
        let t = if b > a { ((u - a) / (b - a)).clamp(0.0, 1.0) } else { 0.5 };
        (k, t)
    }

    fn cell_solid_angle(&self, i: usize) -> f64 {
        2.0 * std::f64::consts::PI / self.w as f64 * (self.cos_edge[i] - self.cos_edge[i + 1])
    }

    /// A direction for the uniform numbers `(u1, u2)` and its density (per steradian).
    pub fn sample(&self, u1: f64, u2: f64) -> ([f32; 3], f64) {
        let (i, t) = Self::invert(&self.row_cdf, &self.row_guide, u1);
        let gs = GUIDE_BUCKETS + 1;
        let (j, s) = Self::invert(self.col_cdf_row(i), &self.col_guide[i * gs..(i + 1) * gs], u2);
        self.cell_direction(i, t, j, s)
    }

    /// Row `i`'s cumulative column probabilities (`w + 1`).
    fn col_cdf_row(&self, i: usize) -> &[f64] {
        &self.col_cdf[i * (self.w + 1)..(i + 1) * (self.w + 1)]
    }

    /// The direction at fraction `t` of cell row `i` in `cos p` and `s` of column `j` in
    /// azimuth (uniform in solid angle within the cell), and the cell's density.
    #[inline]
    fn cell_direction(&self, i: usize, t: f64, j: usize, s: f64) -> ([f32; 3], f64) {
        let cp = self.cos_edge[i] + t * (self.cos_edge[i + 1] - self.cos_edge[i]);
        let sp = (1.0 - cp * cp).max(0.0).sqrt();
        let a = std::f64::consts::PI * (2.0 * (j as f64 + s) / self.w as f64 - 1.0);
        let d = [(sp * a.sin()) as f32, cp as f32, (-sp * a.cos()) as f32];
        (d, self.cell_p[i * self.w + j] / self.cell_solid_angle(i))
    }

    /// [`EnvSampler::sample`] of every pair of `us`, into `out` (cleared first): the same values,
    /// computed stage by stage over the whole batch (rows, then the columns' guide entries, then
    /// the column searches, then directions and densities), so that the reads of many samples'
    /// table entries are in flight at once instead of one sample's chain of dependent reads at a
    /// time (a map's tables are 8 MB, far more than a core's L2 cache).
    pub fn sample_batch(&self, us: &[(f64, f64)], out: &mut Vec<([f32; 3], f64)>) {
        out.clear();
        let gs = GUIDE_BUCKETS + 1;
        let rows: Vec<(usize, f64)> = us.iter().map(|&(u1, _)| Self::invert(&self.row_cdf, &self.row_guide, u1)).collect();
        // The stretch of row i's column CDF that u2's guide bucket spans (as in `invert`).
        let stretches: Vec<(u32, u32)> = us
            .iter()
            .zip(&rows)
            .map(|(&(_, u2), &(i, _))| {
                let g = guide_bucket(u2);
                (self.col_guide[i * gs + g], self.col_guide[i * gs + g + 1])
            })
            .collect();
        let cols = us.iter().zip(&rows).zip(&stretches).map(|((&(_, u2), &(i, _)), &(lo, hi))| {
            Self::invert_in(self.col_cdf_row(i), lo as usize, hi as usize, u2)
        });
        let cols: Vec<(usize, f64)> = cols.collect();
        out.extend(rows.iter().zip(&cols).map(|(&(i, t), &(j, s))| self.cell_direction(i, t, j, s)));
    }

    /// The cell of direction `d` (unit): its row and its index in `cell_p`.
    #[inline]
    fn cell_of(&self, d: [f32; 3]) -> (usize, usize) {
        let y = (d[1] as f64).clamp(-1.0, 1.0);
        let i = ((y.acos() / std::f64::consts::PI * self.h as f64) as usize).min(self.h - 1);
        let a = (d[0] as f64).atan2(-(d[2] as f64));
        let j = (((a / std::f64::consts::PI + 1.0) * 0.5 * self.w as f64) as usize).min(self.w - 1);
        (i, i * self.w + j)
    }

    /// The density of direction `d` (unit).
    pub fn pdf(&self, d: [f32; 3]) -> f64 {
        let (i, c) = self.cell_of(d);
        self.cell_p[c] / self.cell_solid_angle(i)
    }

    /// [`EnvSampler::pdf`] of every direction of `dirs`, into `out` (cleared first): the same
    /// values, the cells found for the whole batch before their densities are read.
    pub fn pdf_batch(&self, dirs: &[[f32; 3]], out: &mut Vec<f64>) {
        out.clear();
        let cells: Vec<(usize, usize)> = dirs.iter().map(|&d| self.cell_of(d)).collect();
        out.extend(cells.iter().map(|&(i, c)| self.cell_p[c] / self.cell_solid_angle(i)));
    }
}

/// The guide bucket of `u` ∈ [0, 1): `⌊u · GUIDE_BUCKETS⌋` (exact: a power of two), clamped.
#[inline]
fn guide_bucket(u: f64) -> usize {
    ((u * GUIDE_BUCKETS as f64) as usize).min(GUIDE_BUCKETS - 1)
}

/// Rows of the environment tabulation [`path_trace`] builds for [`Sampling::Mis`] under SH light,
/// and the fewest for a map ([`EnvSampler::for_environment`]).
pub const ENV_SAMPLER_ROWS: usize = 128;
/// The most rows of a map's tabulation (1024 × 512 cells, 8 MB of tables).
pub const ENV_SAMPLER_MAX_ROWS: usize = 512;

/// Pixels per parallel task.
const PIXELS_PER_TASK: usize = 16;

struct PathState {
    slot: u32,
    /// The sample's number within its pixel: its point of the Sobol sequence.
    sample: u32,
    throughput: [f32; 3],
    p: [f32; 3],
    n: [f32; 3],
    ng: [f32; 3],
}

/// What a vertex uses a Sobol pair for; vertex `d` uses pairs `PAIRS_PER_VERTEX·d + use`.
#[derive(Clone, Copy)]
enum PairUse {
    /// The continuation direction (cosine-weighted, or the glossy lobe's).
    Continuation = 0,
    /// The light sample from the environment's density ([`Sampling::Mis`]).
    Light = 1,
    /// The lobe choice of a glossy primary hit (first component; the second is unused).
    LobeChoice = 2,
}

/// Sobol pairs each path vertex draws ([`PairUse`]).
const PAIRS_PER_VERTEX: u32 = 3;

/// The scrambling seed of pixel `k` under the user's `seed`: 32 bits of an independent SplitMix64
/// stream, so neighbouring pixels' scrambles are unrelated.
pub fn pixel_seed(seed: u64, k: usize) -> u32 {
    (Rng::stream(seed, k as u64).next_u64() >> 32) as u32
}

impl PathState {
    /// The pair of uniform numbers of this sample for `what` at vertex `depth`; `pairs` holds
    /// each pixel's [`SobolPair`]s (`pairs_per_pixel` of them, scrambled by [`pixel_seed`]).
    #[inline]
    fn uniforms(&self, pairs: &[SobolPair], pairs_per_pixel: usize, depth: usize, what: PairUse) -> (f64, f64) {
        let p = &pairs[self.slot as usize * pairs_per_pixel + depth * PAIRS_PER_VERTEX as usize + what as usize];
        let [a, b] = p.point(self.sample);
        (a, b)
    }
}

#[inline]
fn cosine_dir(n: [f32; 3], u1: f64, u2: f64) -> [f32; 3] {
    let (t, b) = tangent_frame(n);
    let r = u1.sqrt();
    let phi = 2.0 * std::f64::consts::PI * u2;
    let (x, y, z) = ((r * phi.cos()) as f32, (r * phi.sin()) as f32, (1.0 - u1).max(0.0).sqrt() as f32);
    let d = [0, 1, 2].map(|c| x * t[c] + y * b[c] + z * n[c]);
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c / l)
}

#[inline]
fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Path trace every shaded primary hit ([`HitBuffer::shades`]: front hits, and back hits of a
/// two-sided hit buffer); background and unshaded back-face pixels stay black.
/// `progress(done, total)` is called (from worker threads) as pixels finish.
pub fn path_trace(
    scene: &Scene,
    hits: &HitBuffer,
    env: &Environment,
    albedo: &VertexAlbedo,
    o: &PathOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(Image, PathStats)> {
    path_trace_cancellable(scene, hits, env, albedo, o, progress, &|| false)
}

/// [`path_trace`] that can be stopped: `cancelled()` is polled (from worker threads) before each
/// task of [`PIXELS_PER_TASK`] pixels; once it returns true the remaining tasks are skipped and
/// the call returns [`RenderError::interrupted`]. An image that is returned is complete and the
/// same as [`path_trace`]'s.
pub fn path_trace_cancellable(
    scene: &Scene,
    hits: &HitBuffer,
    env: &Environment,
    albedo: &VertexAlbedo,
    o: &PathOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<(Image, PathStats)> {
    trace(scene, hits, env, albedo, None, Visibility::On, o, progress, cancelled)
}

/// The diffuse tracer with a choice of [`Visibility`]: [`path_trace_cancellable`] with
/// [`Visibility::On`]; with [`Visibility::Off`] (0 bounces only) every gathering direction sees
/// the environment, nothing is traced: `ρ ∫ L max(n·s, 0) ds / π` at each shaded hit, direct
/// environment light with no self-shadowing (what an SH reflection map or unshadowed PRT models).
#[allow(clippy::too_many_arguments)]
pub fn path_trace_visibility(
    scene: &Scene,
    hits: &HitBuffer,
    env: &Environment,
    albedo: &VertexAlbedo,
    visibility: Visibility,
    o: &PathOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<(Image, PathStats)> {
    check_visibility(visibility, o)?;
    trace(scene, hits, env, albedo, None, visibility, o, progress, cancelled)
}

fn check_visibility(visibility: Visibility, o: &PathOptions) -> Result<()> {
    if visibility == Visibility::Off && o.bounces > 0 {
        return Err(RenderError::new(format!(
            "visibility off gathers the environment directly ({} bounces asked): give 0 bounces",
            o.bounces
        )));
    }
    Ok(())
}

/// Whether the primary hits' gathering rays are traced against the mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Visibility {
    /// Rays are traced: the mesh shadows (and, with bounces, lights) itself.
    On,
    /// Every direction sees the environment: `∫ L ρ̂ dω` at each primary hit, nothing traced
    /// (what an SH reflection map shades). Only with 0 bounces.
    Off,
}

/// The glossy ground truth: [`path_trace_cancellable`] with the primary hits made of
/// `material` ([`GlossyMaterial`]: `kd ×` Lambert of the scene's albedo `+ ks ×` a
/// `shlight-glossy` BRDF), seen from the camera (the view at a pixel is the reverse of its primary
/// ray), and the surfaces a path meets later Lambertian of the scene's albedo.
///
/// At a primary hit the continuation is drawn from the mixture of the BRDF's own sampler and the
/// cosine lobe (probability [`GlossyMaterial::glossy_probability`]), weighed `ρ̂ / p_mix`; with
/// [`Sampling::Mis`] a light sample is added as for diffuse vertices, with the power heuristic
/// between `p_mix` and the environment's density (`w_l = p_l² / (p_l² + p_mix²)`, contribution
/// `L ρ̂ / p_l · w_l`; an escaping continuation `L ρ̂ / p_mix · p_mix² / (p_mix² + p_l²)`).
/// Later vertices are exactly the diffuse tracer's. With `bounces = B` a path has at most `B + 1`
/// segments, as for diffuse. The direction, the light sample and the lobe choice are Sobol
/// pairs of the sample, as in the diffuse tracer (module doc).
#[allow(clippy::too_many_arguments)]
pub fn path_trace_glossy(
    scene: &Scene,
    hits: &HitBuffer,
    env: &Environment,
    albedo: &VertexAlbedo,
    material: &GlossyMaterial,
    visibility: Visibility,
    o: &PathOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<(Image, PathStats)> {
    check_visibility(visibility, o)?;
    trace(scene, hits, env, albedo, Some(material), visibility, o, progress, cancelled)
}

#[allow(clippy::too_many_arguments)]
fn trace(
    scene: &Scene,
    hits: &HitBuffer,
    env: &Environment,
    albedo: &VertexAlbedo,
    glossy: Option<&GlossyMaterial>,
    visibility: Visibility,
    o: &PathOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<(Image, PathStats)> {
    if !(1..=MAX_SPP).contains(&o.spp) {
        return Err(RenderError::new(format!("--spp {} is out of range (1..={MAX_SPP})", o.spp)));
    }
    if o.bounces > MAX_BOUNCES {
        return Err(RenderError::new(format!("--bounces {} is too many (at most {MAX_BOUNCES})", o.bounces)));
    }
    if let VertexAlbedo::PerVertex(v) = albedo {
        if v.len() != scene.mesh.positions.len() {
            return Err(RenderError::new(format!("{} albedo values for {} vertices", v.len(), scene.mesh.positions.len())));
        }
    }
    let t0 = Instant::now();
    let sampler = match o.sampling {
        Sampling::Mis => Some(EnvSampler::for_environment(env)),
        Sampling::Cosine => None,
    };
    let pixels: Vec<usize> = (0..hits.hits.len()).filter(|&k| hits.hits[k].is_some_and(|h| hits.shades(&h))).collect();
    let two_sided = hits.backfaces == BackFaces::TwoSided;
    let total = pixels.len();
    let done = AtomicUsize::new(0);
    let mesh = &scene.mesh;
    let eps = scene.ray_offset;
    let inv_pi = std::f64::consts::FRAC_1_PI;
    let stopped = AtomicBool::new(false);
    let results: Vec<(Vec<[f64; 3]>, u64)> = pixels
        .par_chunks(PIXELS_PER_TASK)
        .map(|chunk| {
            if stopped.load(Ordering::Relaxed) || cancelled() {
                stopped.store(true, Ordering::Relaxed);
                return (Vec::new(), 0);
            }
            let mut acc = vec![[0.0f64; 3]; chunk.len()];
            let mut paths: Vec<PathState> = Vec::with_capacity(chunk.len() * o.spp);
            let pairs_per_pixel = (o.bounces + 1) * PAIRS_PER_VERTEX as usize;
            let mut pairs: Vec<SobolPair> = Vec::with_capacity(chunk.len() * pairs_per_pixel);
            for (slot, &k) in chunk.iter().enumerate() {
                let h = hits.hits[k].expect("shaded hits only");
                let alb = albedo.at(mesh.triangles[h.triangle as usize], h.bary);
                let seed = pixel_seed(o.seed, k);
                pairs.extend((0..pairs_per_pixel as u32).map(|p| SobolPair::new(p, seed)));
                for s in 0..o.spp {
                    paths.push(PathState {
                        slot: slot as u32,
                        sample: s as u32,
                        throughput: alb,
                        p: h.position,
                        n: h.normal,
                        ng: h.geo_normal,
                    });
                }
            }
            let mut rays: Vec<Ray> = Vec::new();
            let mut dirs: Vec<[f32; 3]> = Vec::new();
            let mut occ: Vec<bool> = Vec::new();
            let mut hit: Vec<Option<Hit>> = Vec::new();
            // Light samples (MIS): path index, direction, weight factor cos/(π p_l) · w_l.
            let (mut lrays, mut lidx, mut ldirs, mut lw, mut locc) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let (mut esc, mut esc_dirs, mut ybuf, mut rad) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            // Glossy primary vertex: each continuation's mixture density, each light sample's
            // RGB factor ρ̂/p_l · w_l.
            let (mut gpc, mut lrgb): (Vec<f64>, Vec<[f64; 3]>) = (Vec::new(), Vec::new());
            // MIS: the light sample of every path at the current depth, and the environment
            // density of every escaped continuation, each in one batch.
            let mut light_uniforms: Vec<(f64, f64)> = Vec::new();
            let mut light_samples: Vec<([f32; 3], f64)> = Vec::new();
            let mut esc_pl: Vec<f64> = Vec::new();
            let mut nrays = 0u64;
            for depth in 0..=o.bounces {
                if paths.is_empty() {
                    break;
                }
                rays.clear();
                dirs.clear();
                lrays.clear();
                lidx.clear();
                ldirs.clear();
                lw.clear();
                // The primary vertex of a glossy trace: its own lobes (see path_trace_glossy).
                let glossy_here = if depth == 0 { glossy } else { None };
                let unseen = depth == 0 && visibility == Visibility::Off;
                gpc.clear();
                lrgb.clear();
                if let Some(es) = &sampler {
                    light_uniforms.clear();
                    light_uniforms.extend(paths.iter().map(|ps| ps.uniforms(&pairs, pairs_per_pixel, depth, PairUse::Light)));
                    es.sample_batch(&light_uniforms, &mut light_samples);
                }
                for (pi, ps) in paths.iter_mut().enumerate() {
                    if let Some(mat) = glossy_here {
                        let k = chunk[ps.slot as usize];
                        let dv = hits.dirs[k];
                        let v = [-dv[0], -dv[1], -dv[2]];
                        let n = ps.n.map(|x| x as f64);
                        // At depth 0 the throughput still holds the hit's albedo.
                        let alb = ps.throughput;
                        let pg = mat.glossy_probability(alb);
                        let (u1, u2) = ps.uniforms(&pairs, pairs_per_pixel, depth, PairUse::Continuation);
                        let u0 = ps.uniforms(&pairs, pairs_per_pixel, depth, PairUse::LobeChoice).0;
                        let (d, weight, pc) = match mat.sample(pg, n, v, u0, u1, u2) {
                            Some(w) => {
                                let p = mat.pdf(pg, n, v, w);
                                if p > 0.0 {
                                    let kk = mat.kernel(alb, n, v, w);
                                    (w, kk.map(|x| (x / p) as f32), p)
                                } else {
                                    (w, [0.0; 3], 0.0)
                                }
                            }
                            None => (n, [0.0; 3], 0.0),
                        };
                        let d = d.map(|x| x as f32);
                        ps.throughput = weight;
                        gpc.push(pc);
                        dirs.push(d);
                        rays.push(spawn_ray(ps.p, ps.ng, d, eps, f32::INFINITY));
                        if sampler.is_some() {
                            let (dl, pl) = light_samples[pi];
                            let w = dl.map(|x| x as f64);
                            let kk = mat.kernel(alb, n, v, w);
                            if pl > 0.0 && kk.iter().any(|&x| x != 0.0) {
                                let pm = mat.pdf(pg, n, v, w);
                                let wl = pl * pl / (pl * pl + pm * pm);
                                lidx.push(pi);
                                ldirs.push(dl);
                                lw.push(0.0);
                                lrgb.push(kk.map(|x| x / pl * wl));
                                lrays.push(spawn_ray(ps.p, ps.ng, dl, eps, f32::INFINITY));
                            }
                        }
                        continue;
                    }
                    let (u1, u2) = ps.uniforms(&pairs, pairs_per_pixel, depth, PairUse::Continuation);
                    let d = cosine_dir(ps.n, u1, u2);
                    dirs.push(d);
                    rays.push(spawn_ray(ps.p, ps.ng, d, eps, f32::INFINITY));
                    if sampler.is_some() {
                        let (dl, pl) = light_samples[pi];
                        let c = dot(ps.n, dl) as f64;
                        if c > 0.0 && pl > 0.0 {
                            let pc = c * inv_pi;
                            let wl = pl * pl / (pl * pl + pc * pc);
                            lidx.push(pi);
                            ldirs.push(dl);
                            lw.push(c * inv_pi / pl * wl);
                            lrays.push(spawn_ray(ps.p, ps.ng, dl, eps, f32::INFINITY));
                        }
                    }
                }
                if !unseen {
                    nrays += (rays.len() + lrays.len()) as u64;
                }
                // Light samples: unoccluded ones add throughput · L · cos/(π p_l) · w_l
                // (at a glossy vertex L · ρ̂/p_l · w_l).
                if !lrays.is_empty() {
                    locc.clear();
                    locc.resize(lrays.len(), false);
                    if !unseen {
                        scene.tracer.occluded(&lrays, &mut locc);
                    }
                    esc.clear();
                    esc_dirs.clear();
                    for (k, &blocked) in locc.iter().enumerate() {
                        if !blocked {
                            esc.push(k);
                            esc_dirs.push(ldirs[k]);
                        }
                    }
                    env.radiance_batch(&esc_dirs, &mut ybuf, &mut rad);
                    for (&k, l) in esc.iter().zip(&rad) {
                        let ps = &paths[lidx[k]];
                        let a = &mut acc[ps.slot as usize];
                        if glossy_here.is_some() {
                            let f = lrgb[k];
                            for c in 0..3 {
                                a[c] += l[c] as f64 * f[c];
                            }
                            continue;
                        }
                        let f = lw[k];
                        for c in 0..3 {
                            a[c] += ps.throughput[c] as f64 * l[c] as f64 * f;
                        }
                    }
                }
                let last = depth == o.bounces;
                if last {
                    occ.clear();
                    occ.resize(rays.len(), false);
                    if !unseen {
                        scene.tracer.occluded(&rays, &mut occ);
                    }
                } else {
                    hit.clear();
                    hit.resize(rays.len(), None);
                    scene.tracer.closest_hit(&rays, &mut hit);
                }
                // Escaped continuations: their radiance in one batch, added in path order
                // (with MIS, weighted by p_c² / (p_c² + p_l²)).
                esc.clear();
                esc_dirs.clear();
                for (k, d) in dirs.iter().enumerate() {
                    if !(if last { occ[k] } else { hit[k].is_some() }) {
                        esc.push(k);
                        esc_dirs.push(*d);
                    }
                }
                env.radiance_batch(&esc_dirs, &mut ybuf, &mut rad);
                if let Some(es) = &sampler {
                    es.pdf_batch(&esc_dirs, &mut esc_pl);
                }
                for (e, (&k, l)) in esc.iter().zip(&rad).enumerate() {
                    let ps = &paths[k];
                    let wb = match &sampler {
                        Some(_) if glossy_here.is_some() => {
                            let pc = gpc[k];
                            let pl = esc_pl[e];
                            if pc > 0.0 { pc * pc / (pc * pc + pl * pl) } else { 0.0 }
                        }
                        Some(_) => {
                            let pc = (dot(ps.n, dirs[k]) as f64).max(0.0) * inv_pi;
                            let pl = esc_pl[e];
                            if pc > 0.0 { pc * pc / (pc * pc + pl * pl) } else { 0.0 }
                        }
                        None => 1.0,
                    };
                    let a = &mut acc[ps.slot as usize];
                    for c in 0..3 {
                        a[c] += ps.throughput[c] as f64 * l[c] as f64 * wb;
                    }
                }
                let mut next: Vec<PathState> = Vec::with_capacity(if last { 0 } else { paths.len() });
                if !last {
                    for (k, mut ps) in paths.drain(..).enumerate() {
                        let Some(h) = hit[k] else { continue };
                        let d = dirs[k];
                        let t = h.triangle as usize;
                        let mut ng = mesh.geometric_normal(t);
                        // A back face blocks and reflects nothing (black), or is the front of
                        // the other side (two-sided: both normals flipped below).
                        let back = dot(ng, d) >= 0.0;
                        if back && !two_sided {
                            continue;
                        }
                        let sign = if back { -1.0 } else { 1.0 };
                        ng = ng.map(|c| sign * c);
                        let bary = [1.0 - h.u - h.v, h.u, h.v];
                        let alb = albedo.at(mesh.triangles[t], bary);
                        for (tp, a) in ps.throughput.iter_mut().zip(alb) {
                            *tp *= a;
                        }
                        if ps.throughput.iter().all(|&x| x == 0.0) {
                            continue;
                        }
                        ps.p = mesh.surface_point(t, h.u, h.v);
                        ps.n = scene.shading_normal(t, bary).map(|c| sign * c);
                        ps.ng = ng;
                        next.push(ps);
                    }
                }
                paths = next;
            }
            let n = done.fetch_add(chunk.len(), Ordering::Relaxed) + chunk.len();
            progress(n, total);
            for a in acc.iter_mut() {
                for c in a.iter_mut() {
                    *c /= o.spp as f64;
                }
            }
            (acc, nrays)
        })
        .collect();
    if stopped.load(Ordering::Relaxed) {
        return Err(RenderError::interrupted());
    }
    let mut img = Image::new(hits.width, hits.height)?;
    let mut rays = 0;
    let mut it = pixels.iter();
    for (acc, n) in results {
        rays += n;
        for v in acc {
            let k = *it.next().expect("one value per pixel");
            img.set(k % hits.width, k / hits.width, [v[0] as f32, v[1] as f32, v[2] as f32]);
        }
    }
    let stats = PathStats { pixels: total, paths: (total * o.spp) as u64, rays, seconds: t0.elapsed().as_secs_f64() };
    Ok((img, stats))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::trace_primary;
    use crate::perspective::PerspectiveCamera;
    use shlight_geometry::{shapes, Backend};
    use shlight_sh::ShCoeffs;

    fn uniform(v: f64) -> Environment {
        let mut c = ShCoeffs::zeros(0, 3).unwrap();
        c.coeff_mut(0).copy_from_slice(&[v * 2.0 * std::f64::consts::PI.sqrt(); 3]);
        Environment::Sh(c)
    }

    /// `mesh` with no vertex shared between triangles: flat shading, every shading normal is its
    /// triangle's geometric normal.
    fn unshared(mesh: &shlight_geometry::Mesh) -> shlight_geometry::Mesh {
        let pos: Vec<[f32; 3]> = mesh.triangles.iter().flat_map(|t| t.map(|i| mesh.positions[i as usize])).collect();
        let tris: Vec<[u32; 3]> = (0..mesh.triangles.len() as u32).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect();
        shlight_geometry::Mesh::from_triangles(pos, tris).unwrap()
    }

    #[test]
    fn convex_sphere_under_uniform_light_is_albedo_times_light() {
        // Nothing blocks a convex shape: every path escapes on its first segment. Flat shaded, so
        // no cosine direction about a shading normal dips below its triangle (with smooth
        // normals a grazing direction can enter the sphere and end on a back face).
        let s = Scene::new(unshared(&shapes::icosphere([0.0; 3], 1.0, 3)), Backend::Obvhs).unwrap();
        assert!((0..s.mesh.triangles.len()).all(|t| dot(s.shading_normal(t, [0.2, 0.3, 0.5]), s.mesh.geometric_normal(t)) > 0.99999));
        let cam = PerspectiveCamera::framing(&s.mesh.bounds(), 24, 24).unwrap();
        let hb = trace_primary(&s, &cam);
        let o = PathOptions { spp: 4, bounces: 3, seed: 1, sampling: Sampling::Cosine };
        let (img, st) = path_trace(&s, &hb, &uniform(2.0), &VertexAlbedo::Constant([0.5, 0.25, 1.0]), &o, &|_, _| {}).unwrap();
        assert_eq!(st.paths, 4 * st.pixels as u64);
        assert_eq!(st.rays, st.paths);
        for (k, h) in hb.hits.iter().enumerate() {
            let v = img.get(k % 24, k / 24);
            match h {
                Some(_) => assert!((v[0] - 1.0).abs() < 1e-5 && (v[1] - 0.5).abs() < 1e-5 && (v[2] - 2.0).abs() < 1e-5, "{v:?}"),
                None => assert_eq!(v, [0.0; 3]),
            }
        }
    }

    #[test]
    fn deterministic_on_any_thread_count_and_seed_dependent() {
        // A concave scene (a box seen from inside is all back faces; use two boxes instead).
        let mut m = shapes::boxed([-1.0, -1.0, -1.0], [0.0, 1.0, 1.0], 2);
        m.append(&shapes::boxed([0.2, -1.0, -1.0], [1.0, 0.5, 1.0], 2));
        let s = Scene::new(m, Backend::Obvhs).unwrap();
        let cam = PerspectiveCamera::new(20, 16, [0.3, 0.2, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 40.0).unwrap();
        let hb = trace_primary(&s, &cam);
        let env = uniform(1.0);
        let alb = VertexAlbedo::Constant([0.8; 3]);
        let o = PathOptions { spp: 6, bounces: 2, seed: 9, sampling: Sampling::Mis };
        let run = |threads: usize, o: &PathOptions| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| path_trace(&s, &hb, &env, &alb, o, &|_, _| {}).unwrap().0)
        };
        let a = run(1, &o);
        let b = run(3, &o);
        assert_eq!(a, b);
        let c = run(2, &PathOptions { seed: 10, ..o });
        assert_ne!(a, c);
        // Under a uniform light of 1 with albedo 0.8 nothing exceeds 0.8 · (1 + 0.8 + 0.64).
        assert!(a.data().iter().all(|&v| (0.0..=0.8 * 2.44 + 1e-5).contains(&v)));
        assert!(path_trace(&s, &hb, &env, &alb, &PathOptions { spp: 0, ..o }, &|_, _| {}).is_err());
        assert!(path_trace(&s, &hb, &env, &VertexAlbedo::PerVertex(vec![[1.0; 3]; 2]), &o, &|_, _| {}).is_err());
    }

    #[test]
    fn cancellation_stops_the_path_tracer_and_a_finished_image_is_unchanged() {
        let s = Scene::new(shapes::icosphere([0.0; 3], 1.0, 2), Backend::Obvhs).unwrap();
        let cam = PerspectiveCamera::framing(&s.mesh.bounds(), 32, 32).unwrap();
        let hb = trace_primary(&s, &cam);
        let (env, alb) = (uniform(1.0), VertexAlbedo::Constant([0.5; 3]));
        let o = PathOptions { spp: 4, bounces: 1, seed: 3, sampling: Sampling::Mis };
        // Cancelled from the start: nothing is traced, the error says so.
        let polls = AtomicUsize::new(0);
        let traced = AtomicUsize::new(0);
        let e = path_trace_cancellable(&s, &hb, &env, &alb, &o, &|n, _| { traced.store(n, Ordering::Relaxed) }, &|| {
            polls.fetch_add(1, Ordering::Relaxed);
            true
        })
        .unwrap_err();
        assert!(e.is_interrupted(), "{e}");
        assert_eq!(traced.load(Ordering::Relaxed), 0);
        assert!(polls.load(Ordering::Relaxed) >= 1);
        // Cancelled after the first task: the call still fails (no partial image).
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let calls = AtomicUsize::new(0);
        let r = pool.install(|| path_trace_cancellable(&s, &hb, &env, &alb, &o, &|_, _| {}, &|| calls.fetch_add(1, Ordering::Relaxed) >= 1));
        assert!(r.unwrap_err().is_interrupted());
        // Never cancelled: the same image as path_trace.
        let a = path_trace(&s, &hb, &env, &alb, &o, &|_, _| {}).unwrap().0;
        let b = path_trace_cancellable(&s, &hb, &env, &alb, &o, &|_, _| {}, &|| false).unwrap().0;
        assert_eq!(a, b);
    }

    /// A light concentrated around +y (a band-limited positive lobe), as SH.
    fn lobe() -> Environment {
        let mut c = ShCoeffs::zeros(2, 3).unwrap();
        // f(s) = (1 + s_y)² / 2 + 0.05: coefficients by quadrature.
        let f = ShCoeffs::project_quadrature(2, 1, 2, |d, out| out[0] = 0.5 * (1.0 + d[1]).powi(2) + 0.05).unwrap();
        for i in 0..9 {
            let v = f.get(i, 0);
            c.coeff_mut(i).copy_from_slice(&[v, 0.5 * v, 2.0 * v]);
        }
        Environment::Sh(c)
    }

    #[test]
    fn env_sampler_density_is_normalized_and_consistent() {
        let es = EnvSampler::new(&lobe(), 32);
        // ∫ pdf dω = 1 (midpoint rule on a fine grid, the density is piecewise constant).
        let (nt, np) = (400, 800);
        let mut sum = 0.0;
        for i in 0..nt {
            let p = std::f64::consts::PI * (i as f64 + 0.5) / nt as f64;
            for j in 0..np {
                let a = std::f64::consts::PI * (2.0 * (j as f64 + 0.5) / np as f64 - 1.0);
                let d = [(p.sin() * a.sin()) as f32, p.cos() as f32, (-p.sin() * a.cos()) as f32];
                sum += es.pdf(d) * p.sin() * (std::f64::consts::PI / nt as f64) * (2.0 * std::f64::consts::PI / np as f64);
            }
        }
        assert!((sum - 1.0).abs() < 2e-3, "{sum}");
        // Samples carry the density of their own direction, favour the bright pole, and are unit.
        let mut rng = Rng::new(3);
        let mut up = 0;
        for _ in 0..4000 {
            let (d, p) = es.sample(rng.next_f64(), rng.next_f64());
            assert!(((dot(d, d) as f64) - 1.0).abs() < 1e-5);
            assert!((es.pdf(d) - p).abs() <= 1e-9 * p.max(1.0), "{p} vs {}", es.pdf(d));
            up += (d[1] > 0.0) as usize;
        }
        // The lobe holds ≈ 90% of its integral in the upper hemisphere.
        assert!(up > 3000, "{up}");
    }

    #[test]
    fn mis_and_cosine_sampling_agree() {
        let mut m = shapes::boxed([-1.0, -1.0, -1.0], [0.0, 1.0, 1.0], 3);
        m.append(&shapes::boxed([0.2, -1.0, -1.0], [1.0, 0.5, 1.0], 3));
        let s = Scene::new(m, Backend::Obvhs).unwrap();
        let cam = PerspectiveCamera::new(16, 12, [0.5, 1.5, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 40.0).unwrap();
        let hb = trace_primary(&s, &cam);
        let alb = VertexAlbedo::Constant([0.7; 3]);
        let run = |env: &Environment, sampling, spp, seed| {
            path_trace(&s, &hb, env, &alb, &PathOptions { spp, bounces: 1, seed, sampling }, &|_, _| {}).unwrap().0
        };
        // The same expected image: means agree under a smooth light.
        let (c, m1) = (run(&lobe(), Sampling::Cosine, 1024, 1), run(&lobe(), Sampling::Mis, 1024, 2));
        let mean = |i: &Image| i.data().iter().map(|&v| v as f64).sum::<f64>();
        let (sc, sm) = (mean(&c), mean(&m1));
        assert!(sc > 0.0 && ((sm - sc) / sc).abs() < 0.01, "{sm} vs {sc}");
        // Under a small bright source MIS is the far less noisy: two seeds of it lie closer
        // together than two seeds of cosine sampling. (Under the smooth lobe the low-discrepancy
        // cosine directions are already about as good as MIS.)
        let spot = spot_light();
        let dist = |a: &Image, b: &Image| a.data().iter().zip(b.data()).map(|(x, y)| ((x - y) as f64).powi(2)).sum::<f64>();
        let dc = dist(&run(&spot, Sampling::Cosine, 64, 3), &run(&spot, Sampling::Cosine, 64, 4));
        let dm = dist(&run(&spot, Sampling::Mis, 64, 3), &run(&spot, Sampling::Mis, 64, 4));
        assert!(dm < 0.25 * dc, "MIS {dm} vs cosine {dc}");
    }

    #[test]
    fn guided_inversion_and_batches_match_a_whole_search() {
        // A map that is black but for a patch and one texel, tabulated with no uniform part: most
        // cells have probability 0 (long flat stretches of the CDFs, ties at every value), the
        // patch's are steep. And the tracer's own tabulation of the spot light.
        let mut img = Image::new(64, 32).unwrap();
        for y in 0..32 {
            for x in 0..64 {
                let lit = ((4..8).contains(&y) && (20..26).contains(&x)) || (y, x) == (25, 50);
                img.set(x, y, [if lit { 40.0 } else { 0.0 }; 3]);
            }
        }
        let dark = Environment::Map { map: shlight_maps::EnvMap::new(shlight_maps::Layout::LatLong, img).unwrap(), rotation: None };
        let next_up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let next_down = |x: f64| if x > 0.0 { f64::from_bits(x.to_bits() - 1) } else { x };
        for es in [EnvSampler::with_looks(&dark, 48, 2, 0.0), EnvSampler::for_environment(&spot_light())] {
            // Uniform numbers: random, and every guide bucket's edges with their neighbours.
            let mut rng = Rng::new(7);
            let mut u: Vec<f64> = (0..3000).map(|_| rng.next_f64()).collect();
            for g in 0..=GUIDE_BUCKETS {
                let e = g as f64 / GUIDE_BUCKETS as f64;
                u.extend([next_down(e), e, next_up(e)].into_iter().filter(|&x| (0.0..1.0).contains(&x)));
            }
            u.push(next_down(1.0));
            // Every CDF (the rows', each row's columns'): the guided search finds the index of a
            // linear count of the values ≤ u.
            let gs = GUIDE_BUCKETS + 1;
            let mut cdfs = vec![(es.row_cdf.clone(), es.row_guide.clone())];
            cdfs.extend((0..es.h).map(|i| (es.col_cdf_row(i).to_vec(), es.col_guide[i * gs..(i + 1) * gs].to_vec())));
            for (cdf, guide) in &cdfs {
                for &x in &u {
                    let n = cdf.len() - 1;
                    let k = cdf.iter().filter(|&&c| c <= x).count().saturating_sub(1).min(n - 1);
                    let (kk, t) = EnvSampler::invert(cdf, guide, x);
                    assert_eq!(kk, k, "u = {x}");
                    assert!((0.0..=1.0).contains(&t));
                }
            }
            // The batches are the one-by-one values, bit for bit.
            let pairs: Vec<(f64, f64)> = u.iter().zip(u.iter().rev()).map(|(&a, &b)| (a, b)).collect();
            let mut batch = Vec::new();
            es.sample_batch(&pairs, &mut batch);
            let single: Vec<([f32; 3], f64)> = pairs.iter().map(|&(a, b)| es.sample(a, b)).collect();
            assert_eq!(batch, single);
            let dirs: Vec<[f32; 3]> = single.iter().map(|s| s.0).chain((0..500).map(|_| cosine_dir([0.0, 0.0, 1.0], rng.next_f64(), rng.next_f64()).map(|c| -c))).collect();
            let mut pdfs = Vec::new();
            es.pdf_batch(&dirs, &mut pdfs);
            assert_eq!(pdfs, dirs.iter().map(|&d| es.pdf(d)).collect::<Vec<_>>());
            // The cell found has cdf[k] ≤ u < cdf[k + 1]: never one of probability 0.
            assert!(single.iter().all(|&(_, p)| p > 0.0));
        }
    }

    /// A lat-long map of radiance 0.05 with a patch of radiance 40 (about 0.13 sr) up high.
    fn spot_light() -> Environment {
        let mut img = Image::new(64, 32).unwrap();
        for y in 0..32 {
            for x in 0..64 {
                let bright = (4..8).contains(&y) && (20..26).contains(&x);
                img.set(x, y, [if bright { 40.0 } else { 0.05 }; 3]);
            }
        }
        Environment::Map { map: shlight_maps::EnvMap::new(shlight_maps::Layout::LatLong, img).unwrap(), rotation: None }
    }
}
