//! Baking: per-vertex diffuse transfer vectors (unshadowed, shadowed, interreflected) and glossy
//! transfer matrices, by ray tracing a mesh against itself.
//!
//! # Estimators
//! For vertex p (position P, unit normal N, albedo ρ per channel) and a sample set `{(s_k, w_k)}`:
//!
//! * **Shadowed** `T_i = (ρ/π) ∫ V(s) max(N·s,0) y_i(s) ds ≈ (ρ/π) Σ_k w_k V(s_k) y_i(s_k)`.
//!   With the cosine-weighted sets (Owen-scrambled Sobol, the default, or stratified),
//!   `w_k = π/N_s` (the cosine is in the density), so `T_i = (ρ/N_s) Σ_k V(s_k) y_i(s_k)`; with a caller's quadrature rule (weights
//!   `ω_k` over the sphere), `w_k = ω_k max(N·s_k, 0)`. This is the brief's
//!   `(ρ/π)(4π/N_s) max(N·s,0)` estimator with the cosine importance-sampled.
//! * **Interreflected**: `T = T⁰ + T¹ + … + T^B`, `T⁰` the shadowed transfer, and bounce b
//!   gathers bounce b−1 **only** at each blocked ray's hit (triangle (a,b,c), barycentrics β):
//!   `T^b_p = (ρ_p/π) Σ_{k blocked} w_k (β_a T^{b−1}_a + β_b T^{b−1}_b + β_c T^{b−1}_c)`.
//!   The hits are found once (closest hit, in the same pass as `T⁰`) and folded into a sparse
//!   gather matrix `W` (per vertex p, the merged list of (vertex q, Σ w_k β_q / π)), so every
//!   bounce is `T^b = diag(ρ) W T^{b−1}`, channel by channel; nothing is traced twice.
//! * **Back faces** ([`BackFaces`], `BakeOptions::backfaces`): a ray that hits a triangle from
//!   behind (`n_g·s > 0`, n_g the geometric normal `(p1−p0)×(p2−p0)`) is blocked either way (it
//!   counts as an occluder). With [`BackFaces::Black`] it **reflects nothing** (back sides of a
//!   closed oriented mesh are inside the object). With [`BackFaces::TwoSided`] every vertex has a
//!   second, back-side transfer `T̃_p`, baked exactly as the front one over the hemisphere about
//!   `−N` from `P − εN` (its own stream `Rng::stream(seed ^ BACK_STREAM_SALT, v)`), and a ray
//!   that meets a triangle from behind gathers the **back** sides of its corners: the gather
//!   runs over `2V` nodes (front q, back `V + q`), `T^b = diag(ρ) W T^{b−1}` as before, so a
//!   back side lit through a hole of an open mesh is lit as the path tracer lights it (same
//!   albedo both sides). The `.prt` stores the back block after the front one (flag bit 3).
//! * **Glossy** (Sloan 2002): `M_ij = ∫ y_i(s) V(s) y_j(s) ds` over the whole sphere (uniform
//!   stratified set, `w_k = 4π/N_s`); with interreflection the blocked directions add the diffuse
//!   exit radiance of the hit point: `M_ij += Σ_{k blocked, front} w_k y_i(s_k) T̄_j(hit_k)`, where
//!   `T̄` is the hit's total diffuse transfer (all bounces, its albedo included) interpolated with
//!   the barycentrics. Self-shadowed matrices have one channel; interreflected ones one per
//!   albedo channel.
//!
//! Rays start at `P + ε N` (or `P − ε N` for directions below the tangent plane of N, in the glossy
//! pass), ε = `mesh.bounds().ray_offset()` unless given, and run to infinity.
//!
//! # Determinism
//! Vertex v draws its directions from `Rng::stream(seed, v)` (glossy: `Rng::stream(seed ^
//! GLOSSY_STREAM_SALT, v)`, back side: `Rng::stream(seed ^ BACK_STREAM_SALT, v)`); every sum runs in a fixed order inside one vertex; chunks of vertices
//! are concatenated in order. The same inputs and seed give bit-identical output on any number of
//! threads.
use crate::error::TransferError;
pub use crate::format::BackFaces;
use crate::format::{check_finite, mesh_hash, Mode, PrtFile, PrtHeader, FLAG_GLOSSY_INTERREFLECTED, FLAG_MESH_ALBEDO, FLAG_TWO_SIDED, FLAG_WELDED};
use crate::progress::Progress;
use crate::sampling::{cosine_hemisphere, cosine_hemisphere_sobol, sobol_seed, uniform_sphere, uniform_sphere_sobol, GLOSSY_STREAM_SALT};
use crate::{MAX_GLOSSY_LMAX, MAX_LMAX, MAX_SAMPLES};
use rayon::prelude::*;
use shlight_geometry::{offset_origin, Hit, Mesh, Ray, RayTracer};
use shlight_sh::{eval_basis, eval_basis_batch_serial};
use shlight_sh::quadrature::SphereQuadrature;
use shlight_sh::rng::Rng;
use shlight_sh::zonal::clamped_cosine_factors;
use std::f32::consts::PI;
use std::ops::Range;
use std::time::Instant;

/// Where the per-vertex albedo comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Albedo {
    /// The mesh's vertex colours (3 channels); an error if the mesh has none.
    Mesh,
    /// One value (1 channel) or three (RGB) for every vertex, each in [0, 1].
    Constant(Vec<f32>),
}

/// The direction sets. The default is [`Sampler::Sobol`].
#[derive(Clone, Debug, Default)]
pub enum Sampler {
    /// Stratified, seeded: cosine-weighted over the normal's hemisphere (diffuse), uniform over
    /// the sphere (glossy); see [`crate::sampling`].
    Stratified,
    /// Owen-scrambled Sobol points per vertex (the same two maps and weights as
    /// [`Sampler::Stratified`], the scramble seeded from the same per-vertex streams); see
    /// [`crate::sampling`]. Written as sampler 2 in the `.prt` header.
    #[default]
    Sobol,
    /// The same caller-given rule (directions and solid-angle weights summing to 4π, e.g. a
    /// Gauss–Legendre product rule) at every vertex, for both passes. `samples` is ignored.
    Rule(SphereQuadrature),
}

/// Everything a bake depends on.
#[derive(Clone, Debug)]
pub struct BakeOptions {
    pub lmax: usize,
    pub mode: Mode,
    /// Interreflection bounces (≥ 1 for [`Mode::Interreflected`], 0 otherwise).
    pub bounces: usize,
    /// Diffuse rays per vertex.
    pub samples: usize,
    /// Also bake glossy transfer matrices (interreflected when `mode` is).
    pub glossy: bool,
    /// Glossy rays per vertex (default: `samples`).
    pub glossy_samples: Option<usize>,
    pub albedo: Albedo,
    pub seed: u64,
    pub sampler: Sampler,
    /// Ray origin offset in model units (default `mesh.bounds().ray_offset()`).
    pub ray_offset: Option<f32>,
    /// Keep every bounce `T^b` separately in [`BakeResult::bounce_transfer`] (for diagnostics).
    pub keep_bounces: bool,
    /// Recorded in the header: the mesh was welded when loaded.
    pub welded: bool,
    /// What a ray meeting a triangle from behind gathers (see the module docs). The library's
    /// default is [`BackFaces::Black`], the behaviour of every bake before the option; the
    /// command line and Python default to two-sided.
    pub backfaces: BackFaces,
}

/// Diffuse rays per vertex of [`BakeOptions::default`] (with [`Sampler::Sobol`]).
pub const DEFAULT_SAMPLES: usize = 192;

/// Salt of the back sides' direction streams (two-sided bakes).
pub const BACK_STREAM_SALT: u64 = 0xB5C4_F00D_2E1D_ED00;

impl Default for BakeOptions {
    fn default() -> Self {
        BakeOptions {
            lmax: 4,
            mode: Mode::Shadowed,
            bounces: 0,
            // Owen-scrambled Sobol at 192 rays reaches a lower transfer error than the stratified
            // set at 256, the default before it (BENCHMARKS.md, "PRT bake: packets and sample sets").
            samples: DEFAULT_SAMPLES,
            glossy: false,
            glossy_samples: None,
            albedo: Albedo::Constant(vec![1.0]),
            seed: 1,
            sampler: Sampler::Sobol,
            ray_offset: None,
            keep_bounces: false,
            welded: false,
            backfaces: BackFaces::Black,
        }
    }
}

/// Counters and timings of one bake.
#[derive(Clone, Debug, Default)]
pub struct BakeStats {
    pub diffuse_rays: u64,
    pub glossy_rays: u64,
    /// Fraction of diffuse rays that hit something.
    pub blocked_fraction: f64,
    /// Fraction of diffuse rays that hit a back face.
    pub back_face_fraction: f64,
    /// Entries of the sparse gather matrix (interreflected only).
    pub gather_entries: usize,
    pub diffuse_seconds: f64,
    pub bounce_seconds: Vec<f64>,
    pub glossy_seconds: f64,
    pub total_seconds: f64,
}

impl BakeStats {
    /// Diffuse rays per second of the diffuse pass (tracing and SH accumulation together).
    pub fn diffuse_rays_per_second(&self) -> f64 {
        self.diffuse_rays as f64 / self.diffuse_seconds.max(1e-12)
    }
}

/// A bake's output.
#[derive(Clone, Debug)]
pub struct BakeResult {
    pub prt: PrtFile,
    pub stats: BakeStats,
    /// `T⁰, T¹, …, T^B` (each `[vertex][channel][coeff]`) when `keep_bounces` was set.
    pub bounce_transfer: Vec<Vec<f32>>,
}

/// Check the options against the mesh, returning (channels, glossy samples, diffuse samples).
pub fn check_options(mesh: &Mesh, o: &BakeOptions) -> Result<(usize, usize, usize), TransferError> {
    if o.lmax > MAX_LMAX {
        return Err(TransferError::new(format!("lmax {} is out of range for PRT (0..={MAX_LMAX})", o.lmax)));
    }
    if o.glossy && o.lmax > MAX_GLOSSY_LMAX {
        return Err(TransferError::new(format!(
            "lmax {} is out of range for glossy transfer matrices (0..={MAX_GLOSSY_LMAX}: {} floats per vertex at the top)",
            o.lmax,
            (MAX_GLOSSY_LMAX + 1).pow(4)
        )));
    }
    match o.mode {
        Mode::Interreflected if o.bounces == 0 => {
            return Err(TransferError::new("interreflected mode needs at least one bounce (--bounces 1 or more)"))
        }
        Mode::Unshadowed | Mode::Shadowed if o.bounces != 0 => {
            return Err(TransferError::new(format!("--bounces needs --mode interreflected (mode is {})", o.mode.name())))
        }
        _ => {}
    }
    if o.bounces > 64 {
        return Err(TransferError::new(format!("{} bounces is too many (at most 64)", o.bounces)));
    }
    if o.glossy && o.mode == Mode::Unshadowed {
        return Err(TransferError::new(
            "glossy matrices need --mode shadowed or interreflected (unshadowed glossy transfer is the identity)",
        ));
    }
    let (ns, ng) = match &o.sampler {
        Sampler::Stratified | Sampler::Sobol => (o.samples, o.glossy_samples.unwrap_or(o.samples)),
        Sampler::Rule(r) => (r.len(), r.len()),
    };
    if o.mode != Mode::Unshadowed && !(1..=MAX_SAMPLES).contains(&ns) {
        return Err(TransferError::new(format!("--samples {ns} is out of range (1..={MAX_SAMPLES})")));
    }
    if o.glossy && !(1..=MAX_SAMPLES).contains(&ng) {
        return Err(TransferError::new(format!("glossy samples {ng} is out of range (1..={MAX_SAMPLES})")));
    }
    let channels = match &o.albedo {
        Albedo::Mesh => {
            if mesh.albedo.is_none() {
                return Err(TransferError::new("the mesh has no vertex colours to take the albedo from (pass --albedo)"));
            }
            3
        }
        Albedo::Constant(v) => {
            if v.len() != 1 && v.len() != 3 {
                return Err(TransferError::new(format!("albedo needs 1 or 3 values, got {}", v.len())));
            }
            if let Some(a) = v.iter().find(|a| !(0.0..=1.0).contains(*a)) {
                return Err(TransferError::new(format!("albedo {a} is outside [0, 1]")));
            }
            v.len()
        }
    };
    if mesh.positions.len() > u32::MAX as usize / 2 {
        return Err(TransferError::new("too many vertices for a .prt file"));
    }
    if let Some(e) = o.ray_offset {
        if !(e >= 0.0 && e.is_finite()) {
            return Err(TransferError::new(format!("ray offset {e} must be finite and ≥ 0")));
        }
    }
    let n = (o.lmax + 1) * (o.lmax + 1);
    let gc = if o.glossy { if o.mode == Mode::Interreflected { channels } else { 1 } } else { 0 };
    let bytes = mesh.positions.len() as f64 * 4.0 * (gc * n * n + o.backfaces.sides() * channels * n * (3 + o.bounces.min(1))) as f64;
    if bytes > 16.0 * (1u64 << 30) as f64 {
        return Err(TransferError::new(format!(
            "the transfer would need {:.1} GiB of memory; lower --lmax or drop --glossy",
            bytes / (1u64 << 30) as f64
        )));
    }
    Ok((channels, ng, ns))
}

/// Per-vertex albedo lookup.
struct AlbedoOf<'a> {
    mesh: Option<&'a [[f32; 3]]>,
    constant: [f32; 3],
}

impl<'a> AlbedoOf<'a> {
    fn new(mesh: &'a Mesh, o: &BakeOptions) -> Self {
        AlbedoOf {
            mesh: match o.albedo {
                Albedo::Mesh => mesh.albedo.as_deref(),
                Albedo::Constant(_) => None,
            },
            constant: match &o.albedo {
                Albedo::Constant(v) if v.len() == 3 => [v[0], v[1], v[2]],
                Albedo::Constant(v) => [v[0], 0.0, 0.0],
                Albedo::Mesh => [0.0; 3],
            },
        }
    }
    #[inline]
    fn get(&self, v: usize, c: usize) -> f32 {
        match self.mesh {
            Some(a) => a[v][c],
            None => self.constant[c],
        }
    }
}

/// The diffuse direction set of vertex `v` about `n`: directions and weights `w_k` (see the
/// module docs); stratified sets draw from `Rng::stream(stream_seed, v)`.
#[allow(clippy::too_many_arguments)]
fn diffuse_set(v: usize, n: [f32; 3], o: &BakeOptions, stream_seed: u64, ns: usize, dirs: &mut Vec<[f32; 3]>, w: &mut Vec<f32>) {
    dirs.clear();
    w.clear();
    match &o.sampler {
        Sampler::Stratified => {
            dirs.resize(ns, [0.0; 3]);
            cosine_hemisphere(n, &mut Rng::stream(stream_seed, v as u64), dirs);
            w.resize(ns, PI / ns as f32);
        }
        Sampler::Sobol => {
            dirs.resize(ns, [0.0; 3]);
            cosine_hemisphere_sobol(n, sobol_seed(&mut Rng::stream(stream_seed, v as u64)), dirs);
            w.resize(ns, PI / ns as f32);
        }
        Sampler::Rule(r) => {
            for (d, &wt) in r.dirs.iter().zip(&r.weights) {
                let d = [d[0] as f32, d[1] as f32, d[2] as f32];
                let c = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
                if c > 0.0 {
                    dirs.push(d);
                    w.push(wt as f32 * c);
                }
            }
        }
    }
}

/// The glossy direction set of vertex `v` (whole sphere).
fn glossy_set(v: usize, o: &BakeOptions, ng: usize, dirs: &mut Vec<[f32; 3]>, w: &mut Vec<f32>) {
    dirs.clear();
    w.clear();
    match &o.sampler {
        Sampler::Stratified => {
            dirs.resize(ng, [0.0; 3]);
            uniform_sphere(&mut Rng::stream(o.seed ^ GLOSSY_STREAM_SALT, v as u64), dirs);
            w.resize(ng, 4.0 * PI / ng as f32);
        }
        Sampler::Sobol => {
            dirs.resize(ng, [0.0; 3]);
            uniform_sphere_sobol(sobol_seed(&mut Rng::stream(o.seed ^ GLOSSY_STREAM_SALT, v as u64)), dirs);
            w.resize(ng, 4.0 * PI / ng as f32);
        }
        Sampler::Rule(r) => {
            for (d, &wt) in r.dirs.iter().zip(&r.weights) {
                dirs.push([d[0] as f32, d[1] as f32, d[2] as f32]);
                w.push(wt as f32);
            }
        }
    }
}

/// `spawn_ray(p, n, d, eps, ∞)` for every direction d. Its origin depends on d only through the
/// side of n·d (`offset_origin(p, ±n, eps)`), so both origins are computed once per vertex: the
/// same bits as calling `spawn_ray` per ray, without a normalisation per ray.
fn make_rays(p: [f32; 3], n: [f32; 3], dirs: &[[f32; 3]], eps: f32, rays: &mut Vec<Ray>) {
    // spawn_ray's `n.map(|c| c * side)` for side ±1: exactly n and −n.
    let front = offset_origin(p, n, eps);
    let back = offset_origin(p, n.map(|c| -c), eps);
    rays.clear();
    rays.extend(dirs.iter().map(|&d| Ray {
        origin: if n[0] * d[0] + n[1] * d[1] + n[2] * d[2] >= 0.0 { front } else { back },
        dir: d,
        tmin: 0.0,
        tmax: f32::INFINITY,
    }));
}

#[inline]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Vertices per parallel task.
const CHUNK: usize = 16;

struct Scratch {
    dirs: Vec<[f32; 3]>,
    w: Vec<f32>,
    rays: Vec<Ray>,
    occ: Vec<bool>,
    hits: Vec<Option<Hit>>,
    y: Vec<f32>,
    acc: Vec<f64>,
    acc32: Vec<f32>,
    row: Vec<(u32, f32)>,
    vis: Vec<[f32; 3]>,
    visw: Vec<f32>,
    ybatch: Vec<f32>,
}

impl Scratch {
    fn new(n: usize) -> Self {
        Scratch {
            dirs: Vec::new(),
            w: Vec::new(),
            rays: Vec::new(),
            occ: Vec::new(),
            hits: Vec::new(),
            y: vec![0.0; n],
            acc: vec![0.0; n],
            acc32: vec![0.0; n],
            row: Vec::new(),
            vis: Vec::new(),
            visw: Vec::new(),
            ybatch: Vec::new(),
        }
    }

    /// Trace `self.rays`: closest hits (kept for the bounce gather) when interreflecting, else
    /// occlusion bits only. Either way `vis`/`visw` are emptied for the caller to refill.
    fn trace(&mut self, tracer: &dyn RayTracer, interreflect: bool) {
        let k = self.rays.len();
        if interreflect {
            self.hits.resize(k, None);
            tracer.closest_hit_coherent(&self.rays, &mut self.hits[..k]);
        } else {
            self.occ.resize(k, false);
            tracer.occluded_coherent(&self.rays, &mut self.occ[..k]);
        }
        self.vis.clear();
        self.visw.clear();
    }
}

struct DiffuseChunk {
    /// Per side (front, back): `(1/π) Σ w V y_i` per vertex (albedo not applied).
    g: [Vec<f32>; 2],
    /// Per side: gather rows (interreflected), concatenated, and each row's length.
    entries: [Vec<(u32, f32)>; 2],
    lens: [Vec<u32>; 2],
    blocked: u64,
    back: u64,
    rays: u64,
}

/// Sort `(vertex, weight)` pairs by vertex (stable, so equal vertices keep sample order) and merge.
fn merge_row(row: &mut Vec<(u32, f32)>, out: &mut Vec<(u32, f32)>) -> u32 {
    row.sort_by_key(|e| e.0);
    let start = out.len();
    let mut i = 0;
    while i < row.len() {
        let q = row[i].0;
        let mut s = 0.0f64;
        while i < row.len() && row[i].0 == q {
            s += row[i].1 as f64;
            i += 1;
        }
        out.push((q, s as f32));
    }
    (out.len() - start) as u32
}

/// What the diffuse pass gives for one vertex range `start..end` (see [`bake_diffuse_range`]):
/// everything the driver of a split bake needs to combine the ranges into the whole mesh's
/// transfer, byte-identical to [`bake`].
#[derive(Clone, Debug, PartialEq)]
pub struct DiffusePart {
    /// First vertex of the range.
    pub start: usize,
    /// One past the last vertex of the range.
    pub end: usize,
    pub lmax: usize,
    /// Baked in interreflected mode: the part carries gather rows.
    pub interreflected: bool,
    /// Baked [`BackFaces::TwoSided`]: every block holds the range's front sides, then its back
    /// sides.
    pub two_sided: bool,
    /// `(1/π) Σ_k w_k V(s_k) y_i(s_k)` per vertex of the range, `sides × (end − start) ×
    /// (lmax+1)²` (the albedo is not applied yet).
    pub g: Vec<f32>,
    /// Interreflected mode: each (side, vertex)'s gather row length, then the rows concatenated
    /// as (node q of the whole mesh: vertex q's front, or `vertices + q` for its back; Σ w_k β_q / π).
    /// Empty otherwise.
    pub gather_lens: Vec<u32>,
    pub gather: Vec<(u32, f32)>,
    /// Rays traced, rays that hit something, rays that hit a back face.
    pub rays: u64,
    pub blocked: u64,
    pub back: u64,
}

const PART_MAGIC: &[u8; 8] = b"SHLDPRT1";
/// The magic of a two-sided part (the same layout with both sides in every block).
const PART_MAGIC_TWO_SIDED: &[u8; 8] = b"SHLDPRT2";

impl DiffusePart {

    /// A compact little-endian encoding (for shipping a part between processes):
    /// magic (`SHLDPRT1`, or `SHLDPRT2` for a two-sided part), then u64 start, end, lmax, rays,
    /// blocked, back, has-gather (0/1), gather length, then g (f32), gather_lens (u32, when
    /// has-gather), gather (u32, f32 pairs).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(72 + self.g.len() * 4 + self.gather_lens.len() * 4 + self.gather.len() * 8);
        b.extend_from_slice(if self.two_sided { PART_MAGIC_TWO_SIDED } else { PART_MAGIC });
        for v in [self.start as u64, self.end as u64, self.lmax as u64, self.rays, self.blocked, self.back, self.interreflected as u64, self.gather.len() as u64] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        self.g.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
        self.gather_lens.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
        for (q, w) in &self.gather {
            b.extend_from_slice(&q.to_le_bytes());
            b.extend_from_slice(&w.to_le_bytes());
        }
        b
    }

    /// Decode [`DiffusePart::to_bytes`], checking every size against the bytes present.
    pub fn from_bytes(b: &[u8]) -> Result<DiffusePart, TransferError> {
        let bad = |what: &str| TransferError::new(format!("not a diffuse bake part: {what}"));
        if b.len() < 72 || (&b[..8] != PART_MAGIC && &b[..8] != PART_MAGIC_TWO_SIDED) {
            return Err(bad("bad magic or too short"));
        }
        let two_sided = &b[..8] == PART_MAGIC_TWO_SIDED;
        let sides = if two_sided { 2u64 } else { 1 };
        let u = |i: usize| u64::from_le_bytes(b[8 + 8 * i..16 + 8 * i].try_into().expect("8 bytes"));
        let (start, end, lmax, rays, blocked, back, has_gather, ng) = (u(0), u(1), u(2), u(3), u(4), u(5), u(6), u(7));
        if end < start || end > u32::MAX as u64 {
            return Err(bad(&format!("bad vertex range {start}..{end} (at most 0..{})", u32::MAX)));
        }
        if lmax > MAX_LMAX as u64 {
            return Err(bad(&format!("lmax {lmax} is out of range (0..={MAX_LMAX})")));
        }
        if has_gather > 1 || (has_gather == 0 && ng > 0) {
            return Err(bad(&format!("bad gather flag {has_gather} (with {ng} gather entries)")));
        }
        let with_gather = has_gather == 1;
        let nv = (end - start) * sides;
        let n = (lmax + 1) * (lmax + 1);
        let rest = (b.len() - 72) as u128;
        let need = (nv as u128) * (n as u128) * 4 + if with_gather { nv as u128 * 4 + ng as u128 * 8 } else { 0 };
        if need != rest {
            return Err(bad(&format!("{} bytes of data, the header needs {need}", rest)));
        }
        let (nv, n, ng) = (nv as usize, n as usize, ng as usize);
        let mut off = 72;
        let f32s = |count: usize, off: &mut usize| -> Vec<f32> {
            let v = b[*off..*off + 4 * count].chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().expect("4 bytes"))).collect();
            *off += 4 * count;
            v
        };
        let g = f32s(nv * n, &mut off);
        let (mut gather_lens, mut gather) = (Vec::new(), Vec::new());
        if with_gather {
            gather_lens = b[off..off + 4 * nv].chunks_exact(4).map(|c| u32::from_le_bytes(c.try_into().expect("4 bytes"))).collect();
            off += 4 * nv;
            gather = b[off..off + 8 * ng]
                .chunks_exact(8)
                .map(|c| (u32::from_le_bytes(c[..4].try_into().expect("4 bytes")), f32::from_le_bytes(c[4..].try_into().expect("4 bytes"))))
                .collect();
            if gather_lens.iter().map(|&l| l as u64).sum::<u64>() != ng as u64 {
                return Err(bad("gather row lengths do not add up"));
            }
        }
        check_finite(&g, "diffuse part transfer")?;
        if let Some(k) = gather.iter().position(|&(_, w)| !w.is_finite()) {
            return Err(bad(&format!("gather weight {k} is {}", gather[k].1)));
        }
        Ok(DiffusePart { start: start as usize, end: end as usize, lmax: lmax as usize, interreflected: with_gather, two_sided, g, gather_lens, gather, rays, blocked, back })
    }
}

/// Check a vertex range against the mesh.
fn check_range(nv: usize, range: &Range<usize>) -> Result<(), TransferError> {
    if range.start > range.end || range.end > nv {
        return Err(TransferError::new(format!("vertex range {}..{} is outside the mesh's 0..{nv}", range.start, range.end)));
    }
    Ok(())
}

/// The diffuse pass over the vertices `range` (pass 1 of [`bake`]): direct transfer and, when
/// interreflecting, the gather rows of the blocked rays. Every vertex draws from its own random
/// stream, so any split of `0..vertices` into ranges gives, once combined by [`combine_diffuse`],
/// exactly the bytes of one whole bake.
pub fn bake_diffuse_range(
    mesh: &Mesh,
    tracer: &dyn RayTracer,
    o: &BakeOptions,
    range: Range<usize>,
    progress: &dyn Progress,
) -> Result<DiffusePart, TransferError> {
    let (_, _, ns) = check_options(mesh, o)?;
    let nv = mesh.positions.len();
    check_range(nv, &range)?;
    let n = (o.lmax + 1) * (o.lmax + 1);
    let eps = o.ray_offset.unwrap_or_else(|| mesh.bounds().ray_offset());
    let interreflect = o.mode == Mode::Interreflected;
    let two_sided = o.backfaces == BackFaces::TwoSided;
    let sides = o.backfaces.sides();
    let (r0, r1) = (range.start, range.end);
    let mut part = DiffusePart {
        start: r0,
        end: r1,
        lmax: o.lmax,
        interreflected: interreflect,
        two_sided,
        g: vec![0.0; sides * (r1 - r0) * n],
        gather_lens: Vec::new(),
        gather: Vec::new(),
        rays: 0,
        blocked: 0,
        back: 0,
    };
    if o.mode == Mode::Unshadowed {
        // Exact: (1/π) Â_l y_i(±N) (the back side's normal is −N).
        let a = clamped_cosine_factors(o.lmax);
        let m = r1 - r0;
        part.g.par_chunks_mut(n).enumerate().for_each(|(k, gv)| {
            let (side, v) = (k / m, r0 + k % m);
            let sign = if side == 0 { 1.0 } else { -1.0 };
            let nrm = mesh.normals[v];
            let mut y = vec![0.0f64; n];
            eval_basis(o.lmax, [sign * nrm[0] as f64, sign * nrm[1] as f64, sign * nrm[2] as f64], &mut y).expect("lmax checked");
            for l in 0..=o.lmax {
                for i in l * l..(l + 1) * (l + 1) {
                    gv[i] = (a[l] / std::f64::consts::PI * y[i]) as f32;
                }
            }
        });
        return Ok(part);
    }
    let tri_normals: Vec<[f32; 3]> = if interreflect { (0..mesh.triangles.len()).map(|t| mesh.geometric_normal(t)).collect() } else { Vec::new() };
    progress.stage("diffuse rays", (sides * (r1 - r0) * ns) as u64, "rays");
    let chunks: Vec<DiffuseChunk> = (0..(r1 - r0).div_ceil(CHUNK))
        .into_par_iter()
        .map_init(
            || Scratch::new(n),
            |s, ci| {
                let (v0, v1) = (r0 + ci * CHUNK, (r0 + (ci + 1) * CHUNK).min(r1));
                let mut out = DiffuseChunk { g: [Vec::new(), Vec::new()], entries: [Vec::new(), Vec::new()], lens: [Vec::new(), Vec::new()], blocked: 0, back: 0, rays: 0 };
                if progress.cancelled() {
                    return out;
                }
                for side in 0..sides {
                    out.g[side] = vec![0.0; (v1 - v0) * n];
                    // The back side: the hemisphere about −N, from P − εN, its own stream.
                    let (sign, stream) = if side == 0 { (1.0f32, o.seed) } else { (-1.0f32, o.seed ^ BACK_STREAM_SALT) };
                    for v in v0..v1 {
                        let nrm = mesh.normals[v].map(|c| sign * c);
                        diffuse_set(v, nrm, o, stream, ns, &mut s.dirs, &mut s.w);
                        make_rays(mesh.positions[v], nrm, &s.dirs, eps, &mut s.rays);
                        let k = s.rays.len();
                        out.rays += k as u64;
                        s.acc.iter_mut().for_each(|a| *a = 0.0);
                        s.row.clear();
                        s.trace(tracer, interreflect);
                        for j in 0..k {
                            let d = s.dirs[j];
                            let blocked = if interreflect {
                                if let Some(h) = s.hits[j] {
                                    let t = h.triangle as usize;
                                    let front = dot3(tri_normals[t], d) < 0.0;
                                    if !front {
                                        out.back += 1;
                                    }
                                    // A front hit gathers the corners' front sides; a back hit
                                    // their back sides (two-sided) or nothing (black).
                                    if front || two_sided {
                                        let base = if front { 0 } else { nv as u32 };
                                        let wk = s.w[j] / PI;
                                        let tri = mesh.triangles[t];
                                        s.row.push((base + tri[0], wk * (1.0 - h.u - h.v)));
                                        s.row.push((base + tri[1], wk * h.u));
                                        s.row.push((base + tri[2], wk * h.v));
                                    }
                                    true
                                } else {
                                    false
                                }
                            } else {
                                s.occ[j]
                            };
                            if blocked {
                                out.blocked += 1;
                            } else {
                                s.vis.push(d);
                                s.visw.push(s.w[j]);
                            }
                        }
                        // Σ w_k y(s_k) over the unblocked directions: the basis of all of them
                        // at once (SIMD across directions), then weighted column sums in f32
                        // blocks of 64 rows added into f64.
                        let kv = s.vis.len();
                        s.ybatch.resize(kv * n, 0.0);
                        eval_basis_batch_serial(o.lmax, &s.vis, &mut s.ybatch).expect("lmax checked");
                        for (rows, ws) in s.ybatch.chunks(64 * n).zip(s.visw.chunks(64)) {
                            s.acc32.iter_mut().for_each(|a| *a = 0.0);
                            for (row, &wk) in rows.chunks_exact(n).zip(ws) {
                                for (a, y) in s.acc32.iter_mut().zip(row) {
                                    *a += wk * y;
                                }
                            }
                            for (a, b) in s.acc.iter_mut().zip(&s.acc32) {
                                *a += *b as f64;
                            }
                        }
                        let gv = &mut out.g[side][(v - v0) * n..(v - v0 + 1) * n];
                        for (gi, a) in gv.iter_mut().zip(&s.acc) {
                            *gi = (a / std::f64::consts::PI) as f32;
                        }
                        if interreflect {
                            let len = merge_row(&mut s.row, &mut out.entries[side]);
                            out.lens[side].push(len);
                        }
                    }
                }
                progress.advance(out.rays);
                out
            },
        )
        .collect();
    progress.finish_stage();
    if progress.cancelled() {
        return Err(TransferError::interrupted());
    }
    if interreflect {
        part.gather_lens.reserve(sides * (r1 - r0));
        part.gather.reserve(chunks.iter().map(|c| c.entries[0].len() + c.entries[1].len()).sum());
    }
    for side in 0..sides {
        let mut v0 = side * (r1 - r0) * n;
        for c in &chunks {
            part.g[v0..v0 + c.g[side].len()].copy_from_slice(&c.g[side]);
            v0 += c.g[side].len();
            if interreflect {
                part.gather_lens.extend_from_slice(&c.lens[side]);
                part.gather.extend_from_slice(&c.entries[side]);
            }
        }
    }
    for c in &chunks {
        part.blocked += c.blocked;
        part.back += c.back;
        part.rays += c.rays;
    }
    Ok(part)
}

/// The whole mesh's diffuse transfer from its diffuse parts (in any order; together they must
/// tile `0..vertices` exactly): `T⁰ = ρ g`, then the bounces `T^b = diag(ρ) W T^{b−1}`.
/// Returns the total transfer `[side][vertex][channel][coeff]` (one side unless two-sided), and
/// `T⁰ … T^B` (the same layout) when `o.keep_bounces`.
/// Fills the diffuse counters and the bounce timings of `stats`.
pub fn combine_diffuse(
    mesh: &Mesh,
    o: &BakeOptions,
    mut parts: Vec<DiffusePart>,
    progress: &dyn Progress,
    stats: &mut BakeStats,
) -> Result<(Vec<f32>, Vec<Vec<f32>>), TransferError> {
    let (channels, _, _) = check_options(mesh, o)?;
    let nv = mesh.positions.len();
    let n = (o.lmax + 1) * (o.lmax + 1);
    let interreflect = o.mode == Mode::Interreflected;
    let sides = o.backfaces.sides();
    // Nodes: vertex q's front side is node q, its back side (two-sided) node nv + q.
    let nodes = sides * nv;
    parts.sort_by_key(|p| (p.start, p.end));
    let mut next_vertex = 0;
    for p in &parts {
        let bad = |what: String| TransferError::new(format!("diffuse part {}..{}: {what}", p.start, p.end));
        if p.start != next_vertex {
            return Err(bad(format!("the parts do not tile the mesh's vertices (expected one starting at {next_vertex})")));
        }
        if p.two_sided != (sides == 2) {
            return Err(bad(format!(
                "baked {}, the options say back faces {}",
                if p.two_sided { "two-sided" } else { "with black back faces" },
                o.backfaces.name()
            )));
        }
        if p.lmax != o.lmax || p.g.len() != sides * (p.end - p.start) * n {
            return Err(bad(format!("baked at lmax {}, the options say {}", p.lmax, o.lmax)));
        }
        let want_rows = if interreflect { sides * (p.end - p.start) } else { 0 };
        if p.interreflected != interreflect || p.gather_lens.len() != want_rows || p.gather_lens.iter().map(|&l| l as usize).sum::<usize>() != p.gather.len() {
            return Err(bad("its gather rows do not fit the options' mode".into()));
        }
        if p.gather.iter().any(|&(q, _)| q as usize >= nodes) {
            return Err(bad(format!("a gather row names a node outside 0..{nodes}")));
        }
        next_vertex = p.end;
    }
    if next_vertex != nv {
        return Err(TransferError::new(format!("the diffuse parts cover vertices 0..{next_vertex} of 0..{nv}")));
    }
    let albedo = AlbedoOf::new(mesh, o);
    let mut g = vec![0.0f32; nodes * n];
    let mut gather_off: Vec<usize> = Vec::new();
    let mut gather: Vec<(u32, f32)> = Vec::new();
    let (mut blocked, mut back, mut rays) = (0u64, 0u64, 0u64);
    if interreflect {
        gather_off.reserve(nodes + 1);
        gather_off.push(0);
        gather.reserve(parts.iter().map(|p| p.gather.len()).sum());
    }
    for p in &parts {
        blocked += p.blocked;
        back += p.back;
        rays += p.rays;
    }
    // Node order: every part's front rows, then every part's back rows.
    for side in 0..sides {
        for p in &parts {
            let m = p.end - p.start;
            let at = side * nv + p.start;
            g[at * n..(at + m) * n].copy_from_slice(&p.g[side * m * n..(side + 1) * m * n]);
            if interreflect {
                let lens = &p.gather_lens[side * m..(side + 1) * m];
                let first: usize = p.gather_lens[..side * m].iter().map(|&l| l as usize).sum();
                let count: usize = lens.iter().map(|&l| l as usize).sum();
                for len in lens {
                    gather_off.push(gather_off.last().copied().unwrap_or(0) + *len as usize);
                }
                gather.extend_from_slice(&p.gather[first..first + count]);
            }
        }
    }
    stats.diffuse_rays = rays;
    stats.blocked_fraction = blocked as f64 / rays.max(1) as f64;
    stats.back_face_fraction = back as f64 / rays.max(1) as f64;
    stats.gather_entries = gather.len();

    // T⁰ = ρ g per channel (node v is vertex v % nv's front or back side, one albedo for both).
    let row = channels * n;
    let mut bounce = vec![0.0f32; nodes * row];
    bounce.par_chunks_mut(row).enumerate().for_each(|(v, t)| {
        for c in 0..channels {
            let rho = albedo.get(v % nv, c);
            for i in 0..n {
                t[c * n + i] = rho * g[v * n + i];
            }
        }
    });
    drop(g);
    let mut total = bounce.clone();
    let mut kept = Vec::new();

    // ---- Bounces: T^b = diag(ρ) W T^{b−1}, gathering the previous bounce only. ----
    for b in 1..=o.bounces {
        let tb = Instant::now();
        progress.stage(&format!("bounce {b}"), nodes as u64, "vertices");
        let prev = bounce;
        let mut next = vec![0.0f32; nodes * row];
        next.par_chunks_mut(CHUNK * row).enumerate().for_each(|(ci, block)| {
            let mut acc = vec![0.0f32; row];
            for (k, t) in block.chunks_mut(row).enumerate() {
                let v = ci * CHUNK + k;
                acc.iter_mut().for_each(|a| *a = 0.0);
                for &(q, w) in &gather[gather_off[v]..gather_off[v + 1]] {
                    let src = &prev[q as usize * row..(q as usize + 1) * row];
                    for (a, s) in acc.iter_mut().zip(src) {
                        *a += w * s;
                    }
                }
                for c in 0..channels {
                    let rho = albedo.get(v % nv, c);
                    for i in 0..n {
                        t[c * n + i] = rho * acc[c * n + i];
                    }
                }
            }
            progress.advance((block.len() / row) as u64);
        });
        progress.finish_stage();
        if progress.cancelled() {
            return Err(TransferError::interrupted());
        }
        for (t, x) in total.iter_mut().zip(&next) {
            *t += x;
        }
        if o.keep_bounces {
            kept.push(prev);
        }
        bounce = next;
        stats.bounce_seconds.push(tb.elapsed().as_secs_f64());
    }
    if o.keep_bounces {
        kept.push(bounce);
    }
    Ok((total, kept))
}

/// The glossy pass over the vertices `range`: `glossy_channels × (lmax+1)⁴` floats per vertex
/// (see the module docs). `total_diffuse` is the whole mesh's total diffuse transfer from
/// [`combine_diffuse`] (used only when interreflecting, where blocked directions gather it).
/// Returns the matrices and the rays traced.
pub fn bake_glossy_range(
    mesh: &Mesh,
    tracer: &dyn RayTracer,
    o: &BakeOptions,
    total_diffuse: &[f32],
    range: Range<usize>,
    progress: &dyn Progress,
) -> Result<(Vec<f32>, u64), TransferError> {
    let (channels, ng, _) = check_options(mesh, o)?;
    let nv = mesh.positions.len();
    check_range(nv, &range)?;
    if !o.glossy {
        return Err(TransferError::new("the options do not ask for glossy matrices"));
    }
    let n = (o.lmax + 1) * (o.lmax + 1);
    let row = channels * n;
    let interreflect = o.mode == Mode::Interreflected;
    let sides = o.backfaces.sides();
    if interreflect && total_diffuse.len() != sides * nv * row {
        return Err(TransferError::new(format!(
            "the total diffuse transfer has {} floats, the mesh needs {} ({sides} side(s) × {nv} vertices × {channels} channels × {n})",
            total_diffuse.len(),
            sides * nv * row
        )));
    }
    let eps = o.ray_offset.unwrap_or_else(|| mesh.bounds().ray_offset());
    let gc = if interreflect { channels } else { 1 };
    let two_sided = sides == 2;
    let tri_normals: Vec<[f32; 3]> = if interreflect { (0..mesh.triangles.len()).map(|t| mesh.geometric_normal(t)).collect() } else { Vec::new() };
    let (r0, r1) = (range.start, range.end);
    progress.stage("glossy rays", ((r1 - r0) * ng) as u64, "rays");
    let nn = n * n;
    let tri_normals = &tri_normals;
    let chunks: Vec<(Vec<f32>, u64)> = (0..(r1 - r0).div_ceil(CHUNK))
        .into_par_iter()
        .map_init(
            || (Scratch::new(n), vec![0.0f64; nn], vec![0.0f64; gc * nn], vec![0.0f32; row], vec![0.0f32; nn]),
            |(s, m, mir, th, m32), ci| {
                let (v0, v1) = (r0 + ci * CHUNK, (r0 + (ci + 1) * CHUNK).min(r1));
                let mut out = vec![0.0f32; (v1 - v0) * gc * nn];
                let mut rays = 0u64;
                if progress.cancelled() {
                    return (out, rays);
                }
                for v in v0..v1 {
                    glossy_set(v, o, ng, &mut s.dirs, &mut s.w);
                    make_rays(mesh.positions[v], mesh.normals[v], &s.dirs, eps, &mut s.rays);
                    let k = s.rays.len();
                    rays += k as u64;
                    m.iter_mut().for_each(|x| *x = 0.0);
                    mir.iter_mut().for_each(|x| *x = 0.0);
                    s.trace(tracer, interreflect);
                    for j in 0..k {
                        let d = s.dirs[j];
                        let hit = if interreflect { s.hits[j] } else { None };
                        let blocked = if interreflect { hit.is_some() } else { s.occ[j] };
                        if !blocked {
                            s.vis.push(d);
                            s.visw.push(s.w[j]);
                        } else if let Some(h) = hit {
                            let t = h.triangle as usize;
                            let front = dot3(tri_normals[t], d) < 0.0;
                            if front || two_sided {
                                // Blocked by a front face (or, two-sided, a back face): the
                                // diffuse exit radiance of the side the ray met.
                                let base = if front { 0 } else { nv };
                                eval_basis(o.lmax, d, &mut s.y).expect("lmax checked");
                                let wk = s.w[j] as f64;
                                let tri = mesh.triangles[t];
                                let bw = [1.0 - h.u - h.v, h.u, h.v];
                                th.iter_mut().for_each(|x| *x = 0.0);
                                for (corner, &bc) in tri.iter().zip(&bw) {
                                    let node = base + *corner as usize;
                                    let src = &total_diffuse[node * row..(node + 1) * row];
                                    for (x, sv) in th.iter_mut().zip(src) {
                                        *x += bc * sv;
                                    }
                                }
                                for c in 0..gc {
                                    let thc = &th[c * n..(c + 1) * n];
                                    for a in 0..n {
                                        let ya = wk * s.y[a] as f64;
                                        let rowm = &mut mir[c * nn + a * n..c * nn + (a + 1) * n];
                                        for (r, tv) in rowm.iter_mut().zip(thc) {
                                            *r += ya * *tv as f64;
                                        }
                                    }
                                }
                            }
                        }
                    }
                    // Σ w y yᵀ over the unblocked directions (upper triangle): the basis of all
                    // of them at once, rank-1 updates in f32 blocks of 64 added into f64.
                    let kv = s.vis.len();
                    s.ybatch.resize(kv * n, 0.0);
                    eval_basis_batch_serial(o.lmax, &s.vis, &mut s.ybatch).expect("lmax checked");
                    for (rows, ws) in s.ybatch.chunks(64 * n).zip(s.visw.chunks(64)) {
                        m32.iter_mut().for_each(|x| *x = 0.0);
                        for (y, &wk) in rows.chunks_exact(n).zip(ws) {
                            for a in 0..n {
                                let ya = wk * y[a];
                                let rowm = &mut m32[a * n + a..(a + 1) * n];
                                for (r, yb) in rowm.iter_mut().zip(&y[a..]) {
                                    *r += ya * yb;
                                }
                            }
                        }
                        for (x, y) in m.iter_mut().zip(m32.iter()) {
                            *x += *y as f64;
                        }
                    }
                    for c in 0..gc {
                        let dst = &mut out[((v - v0) * gc + c) * nn..((v - v0) * gc + c + 1) * nn];
                        for a in 0..n {
                            for b in 0..n {
                                let sym = if b >= a { m[a * n + b] } else { m[b * n + a] };
                                dst[a * n + b] = (sym + mir[c * nn + a * n + b]) as f32;
                            }
                        }
                    }
                }
                progress.advance(rays);
                (out, rays)
            },
        )
        .collect();
    progress.finish_stage();
    if progress.cancelled() {
        return Err(TransferError::interrupted());
    }
    let mut glossy = Vec::with_capacity((r1 - r0) * gc * nn);
    let mut rays = 0;
    for (c, r) in chunks {
        glossy.extend_from_slice(&c);
        rays += r;
    }
    Ok((glossy, rays))
}

/// The `.prt` of a bake from its combined diffuse transfer and (with `o.glossy`) all vertices'
/// glossy matrices in vertex order.
pub fn assemble_prt(mesh: &Mesh, o: &BakeOptions, total_diffuse: Vec<f32>, glossy: Vec<f32>) -> Result<PrtFile, TransferError> {
    let (channels, ng, ns) = check_options(mesh, o)?;
    let nv = mesh.positions.len();
    let interreflect = o.mode == Mode::Interreflected;
    let gc = if o.glossy { if interreflect { channels } else { 1 } } else { 0 };
    let eps = o.ray_offset.unwrap_or_else(|| mesh.bounds().ray_offset());
    let albedo = AlbedoOf::new(mesh, o);
    let mut flags = 0;
    if matches!(o.albedo, Albedo::Mesh) {
        flags |= FLAG_MESH_ALBEDO;
    }
    if o.welded {
        flags |= FLAG_WELDED;
    }
    if o.glossy && interreflect {
        flags |= FLAG_GLOSSY_INTERREFLECTED;
    }
    if o.backfaces == BackFaces::TwoSided {
        flags |= FLAG_TWO_SIDED;
    }
    let header = PrtHeader {
        lmax: o.lmax as u32,
        mode: o.mode,
        bounces: o.bounces as u32,
        vertices: nv as u32,
        triangles: mesh.triangles.len() as u32,
        channels: channels as u32,
        samples: if o.mode == Mode::Unshadowed { 0 } else { ns as u32 },
        glossy_channels: gc as u32,
        glossy_samples: if o.glossy { ng as u32 } else { 0 },
        seed: o.seed,
        mesh_hash: mesh_hash(&mesh.positions, &mesh.triangles),
        sampler: match o.sampler {
            Sampler::Stratified => 0,
            Sampler::Rule(_) => 1,
            Sampler::Sobol => 2,
        },
        flags,
        ray_offset: if o.mode == Mode::Unshadowed { 0.0 } else { eps },
        albedo: if matches!(o.albedo, Albedo::Mesh) { [0.0; 3] } else { albedo.constant },
    };
    let normals = mesh.normals.iter().flat_map(|n| n.iter().copied()).collect();
    let prt = PrtFile { header, diffuse: total_diffuse, normals, glossy };
    prt.validate()?;
    Ok(prt)
}

/// Bake transfer for `mesh` with `tracer` (built over the same mesh's triangles): the diffuse
/// pass over all vertices, the bounces, the glossy pass, in one process. A split bake (ranges
/// traced elsewhere, then [`combine_diffuse`], [`bake_glossy_range`], [`assemble_prt`]) gives the
/// same bytes.
pub fn bake(mesh: &Mesh, tracer: &dyn RayTracer, o: &BakeOptions, progress: &dyn Progress) -> Result<BakeResult, TransferError> {
    let t_start = Instant::now();
    check_options(mesh, o)?;
    let nv = mesh.positions.len();
    let mut stats = BakeStats::default();
    let t0 = Instant::now();
    let part = bake_diffuse_range(mesh, tracer, o, 0..nv, progress)?;
    stats.diffuse_seconds = t0.elapsed().as_secs_f64();
    let (total, kept) = combine_diffuse(mesh, o, vec![part], progress, &mut stats)?;
    let mut glossy = Vec::new();
    if o.glossy {
        let tg = Instant::now();
        let (m, rays) = bake_glossy_range(mesh, tracer, o, &total, 0..nv, progress)?;
        glossy = m;
        stats.glossy_rays = rays;
        stats.glossy_seconds = tg.elapsed().as_secs_f64();
    }
    let prt = assemble_prt(mesh, o, total, glossy)?;
    stats.total_seconds = t_start.elapsed().as_secs_f64();
    Ok(BakeResult { prt, stats, bounce_transfer: kept })
}

/// The backend's own throughput on the bake's diffuse rays: the same directions, origins and
/// batches (one vertex's rays per call) as [`bake`], traced with the same query (`occluded` for
/// shadowed, `closest_hit` for interreflected), with no SH work. Every `stride`-th vertex only.
/// Returns (rays, seconds).
pub fn trace_throughput(mesh: &Mesh, tracer: &dyn RayTracer, o: &BakeOptions, stride: usize) -> Result<(u64, f64), TransferError> {
    let (_, _, ns) = check_options(mesh, o)?;
    let eps = o.ray_offset.unwrap_or_else(|| mesh.bounds().ray_offset());
    let interreflect = o.mode == Mode::Interreflected;
    let stride = stride.max(1);
    let nv = mesh.positions.len();
    let t = Instant::now();
    let verts: Vec<usize> = (0..nv).step_by(stride).collect();
    let (rays, _blocked) = verts
        .par_chunks(CHUNK)
        .map_init(
            || Scratch::new(1),
            |s, vs| {
                let (mut rays, mut blocked) = (0u64, 0u64);
                for &v in vs {
                    diffuse_set(v, mesh.normals[v], o, o.seed, ns, &mut s.dirs, &mut s.w);
                    make_rays(mesh.positions[v], mesh.normals[v], &s.dirs, eps, &mut s.rays);
                    let k = s.rays.len();
                    rays += k as u64;
                    if interreflect {
                        s.hits.resize(k, None);
                        tracer.closest_hit_coherent(&s.rays, &mut s.hits[..k]);
                        blocked += s.hits[..k].iter().filter(|h| h.is_some()).count() as u64;
                    } else {
                        s.occ.resize(k, false);
                        tracer.occluded_coherent(&s.rays, &mut s.occ[..k]);
                        blocked += s.occ[..k].iter().filter(|h| **h).count() as u64;
                    }
                }
                (rays, blocked)
            },
        )
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    Ok((rays, t.elapsed().as_secs_f64()))
}
