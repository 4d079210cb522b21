//! Batched ray tracing behind one trait, with an obvhs and an Embree backend.
use crate::error::GeometryError;
use crate::mesh::Mesh;
use rayon::prelude::*;
use std::fmt;
use std::str::FromStr;

mod bvh;
#[cfg(has_embree)]
mod edges;
mod node;
#[cfg(has_embree)]
mod embree;
#[cfg(has_embree)]
mod embree_sys;
mod tri;
mod twins;

/// A ray segment: the points `origin + t·dir` with `tmin < t ≤ tmax` (Embree's convention).
/// `dir` need not be unit length; `t` is measured in units of `|dir|`.
///
/// A ray is *valid* when origin and dir are finite, dir is not zero, and `0 ≤ tmin ≤ tmax`
/// (`tmax` may be +∞). Invalid rays never hit anything, in every backend.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Ray {
    pub origin: [f32; 3],
    pub dir: [f32; 3],
    pub tmin: f32,
    pub tmax: f32,
}

impl Ray {
    /// A ray from `origin` along `dir` to infinity (`tmin = 0`).
    pub fn new(origin: [f32; 3], dir: [f32; 3]) -> Ray {
        Ray { origin, dir, tmin: 0.0, tmax: f32::INFINITY }
    }
    pub fn is_valid(&self) -> bool {
        self.origin.iter().all(|c| c.is_finite())
            && self.dir.iter().all(|c| c.is_finite())
            && self.dir.iter().any(|&c| c != 0.0)
            && self.tmin >= 0.0
            && self.tmin <= self.tmax
            && !self.tmax.is_nan()
    }
}

/// The closest intersection of a ray: the triangle's index in the mesh, the barycentric weights
/// `u` of its vertex 1 and `v` of its vertex 2 (vertex 0 has `1-u-v`), and the ray parameter `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub triangle: u32,
    pub u: f32,
    pub v: f32,
    pub t: f32,
}

/// Batched ray queries against one triangle mesh. Implementations are immutable after building
/// and safe to call from many threads at once; `occluded` and `closest_hit` trace their batch on
/// the calling thread, the `_par` versions spread it over the current rayon pool.
/// Triangles are two-sided. Coincident triangles (the same three corner points in any order or
/// winding, e.g. a duplicated face) are one surface: a closest hit on them reports the one that
/// faces the ray (`n_g·dir < 0`), the lowest index among several, else the lowest index, with the
/// barycentrics carried over corner by corner, in every backend built by [`build_tracer`].
pub trait RayTracer: Send + Sync {
    /// "obvhs" or "embree".
    fn name(&self) -> &'static str;
    /// Seconds the acceleration structure took to build.
    fn build_seconds(&self) -> f64;
    /// `out[i]` = whether any triangle meets ray `i` (any hit, early exit). Panics when
    /// `out.len() != rays.len()`.
    fn occluded(&self, rays: &[Ray], out: &mut [bool]);
    /// `out[i]` = the nearest hit of ray `i`, or None. Panics when `out.len() != rays.len()`.
    fn closest_hit(&self, rays: &[Ray], out: &mut [Option<Hit>]);

    /// How this tracer traces a coherent batch (see [`TraceMode`]).
    fn trace_mode(&self) -> TraceMode {
        TraceMode::Single
    }
    /// [`RayTracer::occluded`] for a *coherent* batch (rays from one origin into one hemisphere,
    /// e.g. one vertex's rays in a PRT bake), traced in the tracer's [`TraceMode`] (Embree:
    /// packets of 8 by default). The plain methods always trace single rays.
    fn occluded_coherent(&self, rays: &[Ray], out: &mut [bool]) {
        self.occluded(rays, out)
    }
    /// [`RayTracer::closest_hit`] for a coherent batch, as [`RayTracer::occluded_coherent`].
    fn closest_hit_coherent(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        self.closest_hit(rays, out)
    }

    /// [`RayTracer::occluded`] over the rayon pool, in chunks of [`PAR_CHUNK`] rays.
    fn occluded_par(&self, rays: &[Ray], out: &mut [bool]) {
        assert_eq!(rays.len(), out.len(), "occluded_par: one output per ray");
        rays.par_chunks(PAR_CHUNK).zip(out.par_chunks_mut(PAR_CHUNK)).for_each(|(r, o)| self.occluded(r, o));
    }
    /// [`RayTracer::closest_hit`] over the rayon pool, in chunks of [`PAR_CHUNK`] rays.
    fn closest_hit_par(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        assert_eq!(rays.len(), out.len(), "closest_hit_par: one output per ray");
        rays.par_chunks(PAR_CHUNK).zip(out.par_chunks_mut(PAR_CHUNK)).for_each(|(r, o)| self.closest_hit(r, o));
    }
}

/// The Embree scene flags the Embree backend uses: `RTC_SCENE_FLAG_ROBUST` (= 4), Embree's
/// watertight mode (a ray through a shared edge or vertex hits one of the triangles). Exposed so
/// that the benchmark's plain-C baseline builds exactly the same scene.
pub const EMBREE_SCENE_FLAGS: i32 = 1 << 2;
/// The Embree build quality the Embree backend uses: `RTC_BUILD_QUALITY_HIGH` (= 2).
pub const EMBREE_BUILD_QUALITY: i32 = 2;

/// Rays per rayon task in the `_par` methods.
pub const PAR_CHUNK: usize = 256;

/// A ray-tracing backend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// obvhs: a compressed 8-wide BVH in pure Rust. Always available.
    Obvhs,
    /// Embree, through its C API; available when the build found the library.
    Embree,
}

impl Backend {
    pub const ALL: [Backend; 2] = [Backend::Obvhs, Backend::Embree];

    pub fn name(self) -> &'static str {
        match self {
            Backend::Obvhs => "obvhs",
            Backend::Embree => "embree",
        }
    }
    /// Whether this backend was compiled in.
    pub fn is_available(self) -> bool {
        match self {
            Backend::Obvhs => true,
            Backend::Embree => cfg!(has_embree),
        }
    }
    /// The compiled-in backends, fastest first.
    pub fn available() -> Vec<Backend> {
        [Backend::Embree, Backend::Obvhs].into_iter().filter(|b| b.is_available()).collect()
    }
}

impl Default for Backend {
    /// The fastest compiled-in backend: Embree when present, else obvhs.
    fn default() -> Self {
        Backend::available()[0]
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Backend {
    type Err = GeometryError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "obvhs" => Ok(Backend::Obvhs),
            "embree" => Ok(Backend::Embree),
            _ => Err(GeometryError::new(format!("unknown ray-tracing backend '{s}' (expected obvhs or embree)"))),
        }
    }
}

/// How a backend traces the rays of one `occluded_coherent`/`closest_hit_coherent` call (the
/// plain `occluded`/`closest_hit` always trace single rays).
///
/// A batch whose rays share an origin (one vertex's rays in a PRT bake) is the most coherent case
/// there is: packets traverse the BVH once for several rays. The obvhs backend has no packet
/// traversal and traces single rays in every mode.
///
/// On the PRT bake's rays every mode gives the single-ray answers bit for bit (tests/trace_modes.rs;
/// the full bunny's 37 M bake rays: the same .prt bytes). That takes two rules of the Embree
/// backend, since Embree's packet kernels find the same triangle and `t` but round `u`, `v`
/// differently in the last bit, and may meet a different triangle at a shared edge: its hits'
/// barycentrics are recomputed by shlight's watertight formula, and hits next to an edge or vertex
/// are settled by one rule (trace/edges.rs). Rays aimed *exactly* at mesh vertices can still
/// differ: Embree's packet kernels are not watertight there (a ray through a vertex can miss every
/// triangle of its fan and hit one behind), which the bake's jittered directions do not meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TraceMode {
    /// One ray at a time (`rtcOccluded1`/`rtcIntersect1`).
    Single,
    /// Packets of 4, 8 or 16 rays in SoA layout (`rtcOccluded4/8/16`, `rtcIntersect4/8/16`),
    /// the batch cut into consecutive groups, an intersect context flagged coherent.
    Packet4,
    Packet8,
    Packet16,
    /// The whole batch as one coherent stream (`rtcOccluded1M`/`rtcIntersect1M`, context flag
    /// `RTC_INTERSECT_CONTEXT_FLAG_COHERENT`; Embree packs it into packets itself). Embree 3
    /// only; Embree 4 builds use [`TraceMode::Packet8`] instead.
    Stream,
}

impl TraceMode {
    pub const ALL: [TraceMode; 5] = [TraceMode::Single, TraceMode::Packet4, TraceMode::Packet8, TraceMode::Packet16, TraceMode::Stream];
    /// The variable that overrides [`TraceMode::DEFAULT`] in [`build_tracer`] (for benchmarks:
    /// `SHLIGHT_TRACE=single shlight prt bake …` is the single-ray path).
    pub const ENV: &'static str = "SHLIGHT_TRACE";
    /// The fastest mode on the PRT bake (BENCHMARKS.md, "PRT bake: packets and sample sets").
    pub const DEFAULT: TraceMode = TraceMode::Packet8;

    pub fn name(self) -> &'static str {
        match self {
            TraceMode::Single => "single",
            TraceMode::Packet4 => "packet4",
            TraceMode::Packet8 => "packet8",
            TraceMode::Packet16 => "packet16",
            TraceMode::Stream => "stream",
        }
    }

    /// `SHLIGHT_TRACE` when set and not empty, else [`TraceMode::DEFAULT`]; an error names the
    /// variable and the values it takes.
    pub fn from_env() -> Result<TraceMode, GeometryError> {
        match std::env::var(Self::ENV) {
            Ok(v) if !v.is_empty() => v.parse().map_err(|e: GeometryError| GeometryError::new(format!("{}: {e}", Self::ENV))),
            _ => Ok(Self::DEFAULT),
        }
    }
}

impl Default for TraceMode {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl fmt::Display for TraceMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TraceMode {
    type Err = GeometryError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let lower = s.to_ascii_lowercase();
        TraceMode::ALL.into_iter().find(|m| m.name() == lower).ok_or_else(|| {
            GeometryError::new(format!("unknown trace mode '{s}' (expected single, packet4, packet8, packet16 or stream)"))
        })
    }
}

/// The Embree version compiled in (e.g. "3.13.5"), or None.
pub fn embree_version() -> Option<&'static str> {
    let v = env!("SHLIGHT_EMBREE_VERSION");
    (cfg!(has_embree) && !v.is_empty()).then_some(v)
}

/// One line naming the ray-tracing backends compiled in, fastest (the default) first, with the
/// Embree version: `"embree 3.13.5 (default), obvhs"`, or `"obvhs (default); embree not compiled
/// in"` when the build found no Embree. `shlight --version` and `shlight mesh info` print it.
pub fn backends_description() -> String {
    let names: Vec<String> = Backend::available()
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            let version = match b {
                Backend::Embree => embree_version().map(|v| format!(" {v}")).unwrap_or_default(),
                Backend::Obvhs => String::new(),
            };
            format!("{}{version}{}", b.name(), if i == 0 { " (default)" } else { "" })
        })
        .collect();
    let missing: Vec<&str> = Backend::ALL.iter().filter(|b| !b.is_available()).map(|b| b.name()).collect();
    let mut line = names.join(", ");
    if !missing.is_empty() {
        line += &format!("; {} not compiled in", missing.join(", "));
    }
    line
}

/// Build a tracer for these triangles. The positions must be finite and the indices in range
/// (a loaded [`Mesh`] guarantees both); the error names what is wrong otherwise, or that the
/// backend is not compiled in. The trace mode is [`TraceMode::from_env`] (the default unless
/// `SHLIGHT_TRACE` is set).
pub fn build_tracer(positions: &[[f32; 3]], triangles: &[[u32; 3]], backend: Backend) -> Result<Box<dyn RayTracer>, GeometryError> {
    build_tracer_with(positions, triangles, backend, TraceMode::from_env()?)
}

/// [`build_tracer`] with an explicit trace mode (`SHLIGHT_TRACE` is not read).
pub fn build_tracer_with(positions: &[[f32; 3]], triangles: &[[u32; 3]], backend: Backend, mode: TraceMode) -> Result<Box<dyn RayTracer>, GeometryError> {
    let n = positions.len();
    if let Some((f, &i)) = triangles.iter().enumerate().find_map(|(f, t)| t.iter().find(|&&i| i as usize >= n).map(|i| (f, i))) {
        return Err(GeometryError::new(format!("triangle {f} uses vertex {i}, but there are only {n} vertices")));
    }
    if let Some(i) = positions.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
        return Err(GeometryError::new(format!("vertex {i} has a non-finite position")));
    }
    if triangles.is_empty() {
        return Err(GeometryError::new("cannot build a ray tracer for zero triangles"));
    }
    // Not part of `build_seconds` (which times the backend's acceleration structure alone).
    let twins = twins::Twins::find(positions, triangles);
    let inner: Box<dyn RayTracer> = match backend {
        Backend::Obvhs => Box::new(bvh::ObvhsTracer::new(positions, triangles)),
        #[cfg(has_embree)]
        Backend::Embree => Box::new(embree::EmbreeTracer::new(positions, triangles, mode)?),
        #[cfg(not(has_embree))]
        Backend::Embree => {
            let _ = mode;
            return Err(GeometryError::new(
                "the Embree backend is not compiled in (install libembree-dev or set EMBREE_DIR, then rebuild; or use --backend obvhs)",
            ))
        }
    };
    if twins.is_empty() {
        return Ok(inner);
    }
    Ok(Box::new(TwinResolved { inner, twins }))
}

/// A backend whose closest hits on coincident triangles are resolved by the shared rule
/// (trace/twins.rs), so that every backend reports the same triangle there.
struct TwinResolved {
    inner: Box<dyn RayTracer>,
    twins: twins::Twins,
}

impl RayTracer for TwinResolved {
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn build_seconds(&self) -> f64 {
        self.inner.build_seconds()
    }
    fn trace_mode(&self) -> TraceMode {
        self.inner.trace_mode()
    }
    fn occluded(&self, rays: &[Ray], out: &mut [bool]) {
        self.inner.occluded(rays, out)
    }
    fn closest_hit(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        self.inner.closest_hit(rays, out);
        self.twins.resolve_all(rays, out);
    }
    fn occluded_coherent(&self, rays: &[Ray], out: &mut [bool]) {
        self.inner.occluded_coherent(rays, out)
    }
    fn closest_hit_coherent(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        self.inner.closest_hit_coherent(rays, out);
        self.twins.resolve_all(rays, out);
    }
}

impl Mesh {
    /// A ray tracer over this mesh's triangles (hits report indices into `self.triangles`).
    pub fn tracer(&self, backend: Backend) -> Result<Box<dyn RayTracer>, GeometryError> {
        build_tracer(&self.positions, &self.triangles, backend)
    }
    /// [`Mesh::tracer`] with an explicit trace mode (`SHLIGHT_TRACE` is not read).
    pub fn tracer_with(&self, backend: Backend, mode: TraceMode) -> Result<Box<dyn RayTracer>, GeometryError> {
        build_tracer_with(&self.positions, &self.triangles, backend, mode)
    }
}

/// Move a surface point off its surface: `p + scale · n/|n|`, where `n` is the triangle's
/// geometric normal, flipped by the caller to the side the new ray leaves on (see [`spawn_ray`]).
///
/// Use `scale = mesh.bounds().ray_offset()` (= [`crate::OFFSET_FACTOR`] × the larger of the
/// bounding-box diagonal and its largest absolute coordinate): large enough that a ray leaving a
/// closed surface never re-hits the triangle it starts on (no "acne"), small enough not to step
/// through walls thicker than 1e-5 of the model (no leaks).
pub fn offset_origin(p: [f32; 3], geometric_normal: [f32; 3], scale: f32) -> [f32; 3] {
    let n = geometric_normal;
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if !l.is_finite() || l <= 0.0 {
        return p;
    }
    let s = scale / l;
    [p[0] + s * n[0], p[1] + s * n[1], p[2] + s * n[2]]
}

/// A ray leaving surface point `p` (geometric normal `n`, either orientation) in direction `dir`:
/// the origin is offset by `scale` to the side of the surface that `dir` points into, with
/// `tmin = 0` and the given `tmax`.
pub fn spawn_ray(p: [f32; 3], n: [f32; 3], dir: [f32; 3], scale: f32, tmax: f32) -> Ray {
    let side = if n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2] >= 0.0 { 1.0 } else { -1.0 };
    Ray { origin: offset_origin(p, n.map(|c| c * side), scale), dir, tmin: 0.0, tmax }
}

#[cfg(test)]
mod tests {
    use super::TraceMode;

    #[test]
    fn trace_mode_names_round_trip() {
        for m in TraceMode::ALL {
            assert_eq!(m.name().parse::<TraceMode>().unwrap(), m);
            assert_eq!(m.name().to_uppercase().parse::<TraceMode>().unwrap(), m);
        }
        let e = "packet32".parse::<TraceMode>().unwrap_err().to_string();
        assert!(e.contains("'packet32'") && e.contains("single, packet4, packet8, packet16 or stream"), "{e}");
    }
}
