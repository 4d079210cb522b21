//! The CPU mesh renderer and image comparison: `render` (the modes of `shlight render`) and
//! `compare` (`shlight compare`), as crates/cli/src/cmd/{render,compare}.rs run them.
//!
//! `render` composes the same library calls in the same order as the CLI's `run`, so a render
//! with the same inputs is bit-identical to `shlight render … -o x.pfm` (the path tracer too:
//! it is seeded and deterministic on any thread count).
use crate::arrays;
use numpy::prelude::*;
use crate::call::{run_long, run_short, Ticker};
use crate::errors::{io_error, read_file, value_error, Error, Result};
use crate::glossy::{shrm_from, Shrm};
use crate::mesh::{backend_from, Mesh};
use crate::prt::Transfer;
use crate::relight::{is_path, read_coeffs_file, rotation_from};
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use shlight_geometry::{Hit, LoadOptions, Mesh as RMesh, Ray, RayTracer};
use shlight_glossy::brdf_sh::{choose_orders, coefficients, OrderChoice, Spectrum, DEFAULT_MAX_BYTES};
use shlight_glossy::shrm::{build as build_shrm, Shrm as RShrm};
use shlight_glossy::Brdf;
use shlight_maps::{EnvMap, Image, Layout};
use shlight_render::compare::{auto_range, compare as compare_images, heat_map, Mask};
use shlight_render::environment::{rotate_coeffs, to_rgb, Environment};
use shlight_render::figures::{auto_exposure, diffuse_sh};
use shlight_render::mesh::{trace_primary, HitBuffer, Scene, VertexAlbedo};
use shlight_render::pathtrace::{path_trace_cancellable, PathOptions, PathStats, Sampling};
use shlight_render::perspective::{parse_camera, PerspectiveCamera};
use shlight_render::prt::{render_diffuse, render_glossy};
use shlight_sh::rotation::Mat3;
use shlight_sh::ShCoeffs;
use shlight_transfer::export::check_mesh;
use shlight_transfer::format::FLAG_WELDED;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The BRDF of mode "shrm" without brdf= or shrm= (the CLI's).
const DEFAULT_BRDF: &str = "phong:s=32";
/// The estimated error the reflection map's orders are chosen for (the CLI's).
const SHRM_EPSILON: f64 = 0.02;
/// The degree of the light's spectrum the order choice looks at (the CLI's).
const SHRM_SPECTRUM_LMAX: usize = 32;

fn err(msg: impl std::fmt::Display) -> Error {
    Error(PyValueError::new_err(msg.to_string()))
}

/// A mesh's cached tracer behind the renderer's `Box<dyn RayTracer>` (the BVH is built once per
/// Mesh and backend, shared with bakes).
struct Shared(Arc<dyn RayTracer>);

impl RayTracer for Shared {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn build_seconds(&self) -> f64 {
        self.0.build_seconds()
    }
    fn occluded(&self, rays: &[Ray], out: &mut [bool]) {
        self.0.occluded(rays, out)
    }
    fn closest_hit(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        self.0.closest_hit(rays, out)
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum RenderMode {
    Irradiance,
    Unshadowed,
    Shadowed,
    Interreflected,
    Glossy,
    Reference,
    Shrm,
}

impl RenderMode {
    const ALL: [RenderMode; 7] =
        [RenderMode::Irradiance, RenderMode::Unshadowed, RenderMode::Shadowed, RenderMode::Interreflected, RenderMode::Glossy, RenderMode::Reference, RenderMode::Shrm];
    fn name(self) -> &'static str {
        match self {
            RenderMode::Irradiance => "irradiance",
            RenderMode::Unshadowed => "unshadowed",
            RenderMode::Shadowed => "shadowed",
            RenderMode::Interreflected => "interreflected",
            RenderMode::Glossy => "glossy",
            RenderMode::Reference => "reference",
            RenderMode::Shrm => "shrm",
        }
    }
    fn parse(s: &str) -> PyResult<RenderMode> {
        Self::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| {
            PyValueError::new_err(format!("mode '{s}': expected one of {}", Self::ALL.map(|m| m.name()).join(", ")))
        })
    }
    fn uses_prt(self) -> bool {
        matches!(self, RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Interreflected | RenderMode::Glossy)
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Background {
    Env,
    Sh,
    Black,
}

/// Image size from N, (W, H) or "WxH"/"N" (as `--size`).
fn size_from(obj: &Bound<'_, PyAny>) -> PyResult<(usize, usize)> {
    let (w, h) = if let Ok(n) = obj.extract::<usize>() {
        (n, n)
    } else if let Ok((w, h)) = obj.extract::<(usize, usize)>() {
        (w, h)
    } else if let Ok(s) = obj.extract::<String>() {
        let parse = |t: &str| t.trim().parse::<usize>().map_err(|_| PyValueError::new_err(format!("size '{s}': '{t}' is not a whole number")));
        match s.split_once(['x', 'X']) {
            Some((a, b)) => (parse(a)?, parse(b)?),
            None => {
                let n = parse(&s)?;
                (n, n)
            }
        }
    } else {
        return Err(PyTypeError::new_err(format!("size: expected N, (width, height) or 'WxH', got {}", arrays::describe(obj))));
    };
    if w == 0 || h == 0 {
        return Err(PyValueError::new_err(format!("size {w}x{h}: the image must be at least 1x1")));
    }
    if w > 16384 || h > 16384 {
        return Err(PyValueError::new_err(format!("size {w}x{h}: at most 16384 pixels per side")));
    }
    Ok((w, h))
}

/// A camera from a spec string (ten numbers, as `--camera`) or a sequence of ten numbers
/// eye(3), target(3), up(3), vertical fov in degrees.
fn camera_from(obj: &Bound<'_, PyAny>, w: usize, h: usize) -> PyResult<PerspectiveCamera> {
    if let Ok(s) = obj.extract::<String>() {
        return parse_camera(&s, w, h).map_err(value_error);
    }
    let (v, shape) = arrays::small_f64(obj, "camera")?;
    if shape != [10] {
        return Err(PyValueError::new_err(format!("camera: expected 10 numbers eye(3), target(3), up(3), fov, got {}", arrays::describe(obj))));
    }
    PerspectiveCamera::new(w, h, [v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]], v[9]).map_err(|e| PyValueError::new_err(format!("camera: {e}")))
}

/// Albedo: None (the mesh's vertex colours, else 1), one value or three in [0, 1].
fn albedo_from(obj: Option<&Bound<'_, PyAny>>, mesh: &RMesh) -> PyResult<(Albedo, VertexAlbedo)> {
    match obj.filter(|o| !o.is_none()) {
        Some(o) => {
            let (v, shape) = arrays::small_f64(o, "albedo")?;
            if shape.len() > 1 || !(v.len() == 1 || v.len() == 3) {
                return Err(PyValueError::new_err(format!("albedo: give one value or r, g, b, got {}", arrays::describe(o))));
            }
            if let Some(a) = v.iter().find(|a| !(0.0..=1.0).contains(*a)) {
                return Err(PyValueError::new_err(format!("albedo: {a} is outside [0, 1]")));
            }
            let rgb = if v.len() == 1 { [v[0] as f32; 3] } else { [v[0] as f32, v[1] as f32, v[2] as f32] };
            Ok((Albedo::Constant(v.iter().map(|&x| x as f32).collect()), VertexAlbedo::Constant(rgb)))
        }
        None => match &mesh.albedo {
            Some(a) => Ok((Albedo::Mesh, VertexAlbedo::PerVertex(a.clone()))),
            None => Ok((Albedo::Constant(vec![1.0]), VertexAlbedo::Constant([1.0; 3]))),
        },
    }
}

/// The light of a render: a map path, a coefficient .json path, or radiance coefficients.
enum LightInput {
    Map(PathBuf),
    File(PathBuf),
    Coeffs(ShCoeffs),
}

impl LightInput {
    fn from(obj: &Bound<'_, PyAny>) -> PyResult<LightInput> {
        if is_path(obj) {
            let p: PathBuf = obj.extract()?;
            let json = p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"));
            return Ok(if json { LightInput::File(p) } else { LightInput::Map(p) });
        }
        Ok(LightInput::Coeffs(crate::sh::coeffs_from(obj, "light")?.0))
    }
    fn name(&self) -> String {
        match self {
            LightInput::Map(p) | LightInput::File(p) => p.display().to_string(),
            LightInput::Coeffs(_) => "light".into(),
        }
    }
}

/// The CLI's `load_light` (+ its map loader with sanitizing); warnings are collected.
fn load_light(input: &LightInput, layout: Option<&str>, sanitize: bool, rotation: Option<&Mat3>, warnings: &mut Vec<String>) -> Result<Environment> {
    let rgb = |c: &ShCoeffs, name: &str| -> Result<Environment> {
        let c = to_rgb(c).map_err(|e| err(format!("{name}: {e}")))?;
        Ok(Environment::Sh(rotate_coeffs(&c, rotation).map_err(|e| err(format!("{name}: {e}")))?))
    };
    match input {
        LightInput::File(p) => {
            let f = read_coeffs_file(p)?;
            if f.quantity != "radiance" {
                return Err(err(format!("{}: holds \"{}\", but a mesh is lit by radiance coefficients", p.display(), f.quantity)));
            }
            rgb(&f.coeffs, &p.display().to_string())
        }
        LightInput::Coeffs(c) => rgb(c, "light"),
        LightInput::Map(p) => {
            if !p.exists() && !p.to_string_lossy().contains("{face}") {
                return Err(Error(io_error(std::io::ErrorKind::NotFound, format!("{}: no such light file", p.display()))));
            }
            let layout = layout.map(|l| l.parse::<Layout>().map_err(|e| err(format!("layout: {e}")))).transpose()?;
            let mut map: EnvMap = shlight_maps::load::load_map(p, layout)?;
            let rep = shlight_maps::sanitize::sanitize(&mut map, sanitize).map_err(|e| e.with_file(p))?;
            if rep.non_finite + rep.negative > 0 {
                warnings.push(format!("{}: set {} non-finite and {} negative texels to zero (sanitize=True)", p.display(), rep.non_finite, rep.negative));
            }
            Ok(Environment::Map { map, rotation: rotation.copied() })
        }
    }
}

fn transpose(r: &Mat3) -> Mat3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| r[j][i]))
}

/// What came out of a render besides the image.
struct Outcome {
    img: Image,
    hits: HitBuffer,
    exposure: f32,
    camera: String,
    light_lmax: usize,
    baked: Option<PrtFile>,
    built_shrm: Option<(RShrm, OrderChoice)>,
    path_stats: Option<PathStats>,
    warnings: Vec<String>,
}

/// Every argument of `render`, checked with the GIL held.
struct Job {
    mode: RenderMode,
    w: usize,
    h: usize,
    camera: Option<PerspectiveCamera>,
    rotation: Option<Mat3>,
    background: Background,
    lmax: Option<usize>,
    samples: usize,
    bounces: Option<usize>,
    seed: u64,
    spp: Option<usize>,
    sampling: Option<Sampling>,
    light_lmax: Option<usize>,
    phong: f64,
    kd: f32,
    ks: f32,
    brdf: Option<Brdf>,
    prt: Option<PrtFile>,
    prt_name: String,
    light: LightInput,
    layout: Option<String>,
    sanitize: bool,
}

/// The CLI's `run` after its checks, from the loaded mesh on (see crates/cli/src/cmd/render.rs).
fn run_job(py_shrm: Option<&RShrm>, job: &Job, mesh: &Mesh, mesh_name: &str, albedo_opt: (Albedo, VertexAlbedo), backend: shlight_geometry::Backend, ticker: &Ticker) -> Result<Outcome> {
    let mut warnings = Vec::new();
    let mode = job.mode;
    let (bake_albedo, albedo) = albedo_opt;
    if let Some(p) = &job.prt {
        check_mesh(&mesh.inner, &p.header).map_err(|e| err(format!("{mesh_name} does not match {}: {e}", job.prt_name)))?;
    }
    let env = load_light(&job.light, job.layout.as_deref(), job.sanitize, job.rotation.as_ref(), &mut warnings)?;
    ticker.start("ray tracer", 1);
    let tracer = mesh.tracer(backend)?;
    let inner: RMesh = (*mesh.inner).clone();
    let ray_offset = inner.bounds().ray_offset();
    let scene = Scene { mesh: inner, tracer: Box::new(Shared(tracer)), ray_offset };
    let camera = match job.camera {
        Some(c) => c,
        None => PerspectiveCamera::framing(&scene.mesh.bounds(), job.w, job.h).map_err(|e| err(format!("{mesh_name}: {e}")))?,
    };
    let light_name = job.light.name();
    let prt_lmax = job.prt.as_ref().map(|p| p.header.lmax as usize).unwrap_or(job.lmax.unwrap_or(if mode == RenderMode::Glossy { 6 } else { 4 }));
    let (shrm_choice, spectrum_probe) = match &job.brdf {
        Some(b) => {
            ticker.start("projection", 1);
            let probe = env.coeffs(SHRM_SPECTRUM_LMAX).map_err(|e| err(format!("{light_name}: {e}")))?;
            let c = choose_orders(b, SHRM_EPSILON, job.lmax, None, None, &Spectrum::of(&probe), DEFAULT_MAX_BYTES).map_err(|e| err(format!("{}: {e}", b.canonical())))?;
            (Some(c), Some(probe))
        }
        None => (None, None),
    };
    let light_lmax = match mode {
        RenderMode::Irradiance => job.lmax.unwrap_or(2),
        RenderMode::Shrm => shrm_choice.as_ref().map(|c| c.lmax).unwrap_or(0),
        RenderMode::Reference => job.light_lmax.unwrap_or(0),
        _ => prt_lmax,
    };
    let bg_lmax = if mode == RenderMode::Reference && job.light_lmax.is_none() { env.lmax().unwrap_or(8) } else { light_lmax };
    let need = if job.background == Background::Sh { light_lmax.max(bg_lmax) } else { light_lmax };
    if need > shlight_sh::MAX_LMAX {
        return Err(err(format!("lmax {need} is out of range (supported: 0..={})", shlight_sh::MAX_LMAX)));
    }
    ticker.start("projection", 1);
    let base = match spectrum_probe {
        Some(p) if p.lmax() >= need => p.with_lmax(need)?,
        _ => env.coeffs(need).map_err(|e| err(format!("{light_name}: {e}")))?,
    };
    let exposure = auto_exposure(&base);
    ticker.start("primary rays", 1);
    let hits = trace_primary(&scene, &camera);
    let mut baked = None;
    let mut built_shrm = None;
    let mut path_stats = None;
    let mut img = match mode {
        RenderMode::Irradiance => {
            let c = base.with_lmax(light_lmax)?;
            let mut img = diffuse_sh(&hits.gbuffer(), &c, light_lmax, 1.0)?;
            hits.apply_albedo(&mut img, &scene.mesh, &albedo);
            img
        }
        RenderMode::Shrm => {
            ticker.start("reflection map", 1);
            let built;
            let map: &RShrm = match (py_shrm, &job.brdf, &shrm_choice) {
                (Some(m), _, _) => m,
                (None, Some(b), Some(c)) => {
                    // Built from the unrotated light: the rotation is applied at look-up (below).
                    let unrotated = match &job.rotation {
                        Some(r) => rotate_coeffs(&base, Some(&transpose(r)))?,
                        None => base.clone(),
                    };
                    let co = coefficients(b, c.lmax, c.view_lmax)?;
                    built = build_shrm(&unrotated.with_lmax(c.lmax)?, b, &co, c.lmax, c.view_lmax, c.size)?;
                    &built
                }
                _ => return Err(err("internal: mode shrm without a BRDF or a map")),
            };
            // The environment turned by R seen at (n, v) is the unturned one seen at (Rᵀn, Rᵀv).
            let back = |d: [f64; 3]| match &job.rotation {
                Some(r) => [0, 1, 2].map(|k| r[0][k] * d[0] + r[1][k] * d[1] + r[2][k] * d[2]),
                None => d,
            };
            let img = hits.gbuffer().shade(|p| map.shade(back(p.normal), back(p.view)))?;
            if py_shrm.is_none() {
                if let Some(c) = &shrm_choice {
                    built_shrm = Some((map.clone(), *c));
                }
            }
            img
        }
        RenderMode::Reference => {
            let bounces = job.bounces.unwrap_or(2);
            let spp = job.spp.unwrap_or(64);
            let pt_env = match job.light_lmax {
                Some(l) => Environment::Sh(base.with_lmax(l)?),
                None => env.clone(),
            };
            let auto = if matches!(pt_env, Environment::Sh(_)) { Sampling::Cosine } else { Sampling::Mis };
            let o = PathOptions { spp, bounces, seed: job.seed, sampling: job.sampling.unwrap_or(auto) };
            let front = hits.hits.iter().filter(|h| h.is_some_and(|h| h.front)).count();
            ticker.start("path tracing", front as u64);
            let seen = AtomicUsize::new(0);
            let progress = |done: usize, _total: usize| {
                let prev = seen.fetch_max(done, Ordering::Relaxed);
                if done > prev {
                    ticker.add((done - prev) as u64);
                }
            };
            let (img, st) = path_trace_cancellable(&scene, &hits, &pt_env, &albedo, &o, &progress, &|| ticker.is_cancelled())?;
            path_stats = Some(st);
            img
        }
        _ => {
            let prt = match &job.prt {
                Some(p) => {
                    let want = match mode {
                        RenderMode::Unshadowed => Mode::Unshadowed,
                        RenderMode::Shadowed => Mode::Shadowed,
                        _ => Mode::Interreflected,
                    };
                    if mode == RenderMode::Glossy {
                        if p.header.glossy_channels == 0 {
                            return Err(err(format!("{}: has no glossy matrices (bake with glossy=True) for mode 'glossy'", job.prt_name)));
                        }
                    } else if p.header.mode != want {
                        return Err(err(format!("{}: holds {} transfer, but mode is '{}'", job.prt_name, p.header.mode.name(), mode.name())));
                    }
                    if job.lmax.is_some_and(|l| l != p.header.lmax as usize) {
                        return Err(err(format!("lmax {} differs from the transfer's lmax {}", job.lmax.unwrap_or(0), p.header.lmax)));
                    }
                    p
                }
                None => {
                    let glossy = mode == RenderMode::Glossy;
                    let (bmode, bounces) = match mode {
                        RenderMode::Unshadowed => (Mode::Unshadowed, 0),
                        RenderMode::Shadowed | RenderMode::Glossy => (Mode::Shadowed, 0),
                        _ => (Mode::Interreflected, job.bounces.unwrap_or(2)),
                    };
                    let o = BakeOptions {
                        lmax: prt_lmax,
                        mode: bmode,
                        bounces,
                        samples: job.samples,
                        glossy,
                        albedo: bake_albedo.clone(),
                        seed: job.seed,
                        welded: mesh.welded,
                        ..Default::default()
                    };
                    let r = bake(&scene.mesh, scene.tracer.as_ref(), &o, ticker).map_err(|e| e.with_file(Path::new(mesh_name)))?;
                    baked = Some(r.prt);
                    baked.as_ref().expect("just set")
                }
            };
            let lmax = prt.header.lmax as usize;
            let light = base.with_lmax(lmax)?;
            ticker.start("relight", 1);
            if mode == RenderMode::Glossy {
                render_glossy(&hits, &scene.mesh, prt, &light, job.phong, job.kd, job.ks)?
            } else {
                render_diffuse(&hits, &scene.mesh, prt, &light)?
            }
        }
    };
    // Background (the CLI's fill_background).
    let sh = base.with_lmax(bg_lmax.min(base.lmax()))?;
    match job.background {
        Background::Black => {}
        Background::Env => hits.fill_background(&mut img, |d| env.radiance(d)),
        Background::Sh => {
            let e = Environment::Sh(sh);
            hits.fill_background(&mut img, |d| e.radiance(d));
        }
    }
    Ok(Outcome { img, hits, exposure, camera: camera.spec(), light_lmax, baked, built_shrm, path_stats, warnings })
}

fn image_to_numpy<'py>(py: Python<'py>, img: Image) -> PyResult<Bound<'py, PyAny>> {
    let (w, h) = (img.width(), img.height());
    arrays::to_numpy_f32(py, img.into_data(), &[h, w, 3])
}

/// render(mesh, light, mode, *, size=None, camera=None, rotate_light=None, background="env",
///        lmax=None, samples=256, bounces=None, albedo=None, seed=1, spp=None, sampling=None,
///        light_lmax=None, phong=None, kd=None, ks=None, brdf=None, shrm=None, prt=None,
///        backend=None, weld=False, layout=None, sanitize=False, return_info=False,
///        progress=None, threads=None)
/// --
///
/// Render a mesh lit by a distant environment on the CPU, as `shlight render` (same modes,
/// names, defaults and checks): one primary ray per pixel centre; returns the linear radiance
/// image, float32 (height, width, 3), row 0 at the top (what `shlight render -o x.pfm`
/// writes, bit for bit; no exposure or tone map applied).
///
/// mesh: a Mesh or a mesh file path (weld=True merges vertices on load; a welded bake's mesh
/// is welded automatically). light: an environment map path (any layout; `layout` names it,
/// sanitize=True zeroes NaN/negative texels), a radiance coefficient .json path, or radiance
/// coefficients (float64 ((lmax+1)**2, 1 or 3) or ((lmax+1)**2,)). mode: "irradiance" (ρE(n)/π
/// from SH irradiance at lmax, default 2; no shadows), "unshadowed" | "shadowed" |
/// "interreflected" (diffuse PRT; prt= a Transfer or .prt path, else baked on the fly with
/// lmax 4, `samples` rays per vertex, `bounces` (default 2) for interreflected), "glossy" (PRT
/// matrices, default lmax 6, normalized Phong lobe `phong` (16), plus kd (0) × diffuse, ks (1)
/// weight), "shrm" (an SH reflection map per pixel, unshadowed glossy: shrm= a Shrm or .shrm
/// path, or built for brdf= (default "phong:s=32") with orders chosen for 2% estimated error),
/// "reference" (the seeded path tracer: spp (64) paths per pixel, bounces (2) after the direct
/// segment, sampling "mis" (default for maps) or "cosine" (default for SH light), light_lmax=L
/// lights it with the SH reconstruction at lmax L).
///
/// size: N, (width, height) or "WxH" (default 512x512). camera: None (from +z looking toward −z at the centre of
/// the bounding box, +y up, 30° vertical field of view, framing the box), a spec string
/// "ex,ey,ez,tx,ty,tz,ux,uy,uz,fov" or those ten numbers. rotate_light: None, a 3x3 matrix, a
/// Rotation or a spec string (the environment turned by R: a light at d moves to R d).
/// background: "env" (the environment itself), "sh" (its SH reconstruction at the lmax that
/// lights the mesh) or "black". albedo: None (the mesh's vertex colours, else 1), one value or
/// (r, g, b) in [0, 1]. Back faces seen by the camera are black in every mode.
///
/// The GIL is released; progress(stage, done, total) reports the bake and the path tracer;
/// Ctrl-C stops both promptly (KeyboardInterrupt). return_info=True returns (image, info) with
/// info a dict: coverage (bool (height, width), pixels the mesh covers), exposure (the stops
/// `shlight render` gives a PNG: the light's mean radiance maps to 0.4), camera (its spec),
/// light_lmax, transfer (the Transfer baked on the fly, or None), shrm (the Shrm built on the
/// fly, or None), path_stats (pixels, paths, rays, seconds of mode "reference", else None).
#[pyfunction]
#[pyo3(signature = (mesh, light, mode, *, size=None, camera=None, rotate_light=None, background="env", lmax=None, samples=256, bounces=None, albedo=None, seed=1, spp=None, sampling=None, light_lmax=None, phong=None, kd=None, ks=None, brdf=None, shrm=None, prt=None, backend=None, weld=false, layout=None, sanitize=false, return_info=false, progress=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn render<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    light: &Bound<'py, PyAny>,
    mode: &str,
    size: Option<&Bound<'py, PyAny>>,
    camera: Option<&Bound<'py, PyAny>>,
    rotate_light: Option<&Bound<'py, PyAny>>,
    background: &str,
    lmax: Option<usize>,
    samples: usize,
    bounces: Option<usize>,
    albedo: Option<&Bound<'py, PyAny>>,
    seed: u64,
    spp: Option<usize>,
    sampling: Option<&str>,
    light_lmax: Option<usize>,
    phong: Option<f64>,
    kd: Option<f32>,
    ks: Option<f32>,
    brdf: Option<&str>,
    shrm: Option<&Bound<'py, PyAny>>,
    prt: Option<&Bound<'py, PyAny>>,
    backend: Option<&str>,
    weld: bool,
    layout: Option<String>,
    sanitize: bool,
    return_info: bool,
    progress: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    // Everything that needs no file first, in the CLI's order and with its words.
    let (w, h) = match size {
        Some(s) if !s.is_none() => size_from(s)?,
        _ => (512, 512),
    };
    let camera = camera.filter(|c| !c.is_none()).map(|c| camera_from(c, w, h)).transpose()?;
    let rotation = rotation_from(rotate_light, "rotate_light")?;
    let mode = RenderMode::parse(mode)?;
    let shrm = shrm.filter(|s| !s.is_none());
    let prt = prt.filter(|s| !s.is_none());
    if !mode.uses_prt() && prt.is_some() {
        return Err(PyValueError::new_err(format!("prt is for the PRT modes (unshadowed, shadowed, interreflected, glossy), not {}", mode.name())));
    }
    if mode != RenderMode::Reference && (spp.is_some() || light_lmax.is_some() || sampling.is_some()) {
        return Err(PyValueError::new_err("spp, sampling and light_lmax are for mode 'reference'"));
    }
    if mode != RenderMode::Glossy && (phong.is_some() || kd.is_some() || ks.is_some()) {
        return Err(PyValueError::new_err("phong, kd and ks are for mode 'glossy'"));
    }
    if mode != RenderMode::Shrm && (brdf.is_some() || shrm.is_some()) {
        return Err(PyValueError::new_err("brdf and shrm are for mode 'shrm'"));
    }
    if brdf.is_some() && shrm.is_some() {
        return Err(PyValueError::new_err("give brdf (build a reflection map) or shrm (use a built one), not both"));
    }
    let brdf = match brdf {
        Some(b) => Some(Brdf::parse(b).map_err(|e| PyValueError::new_err(format!("brdf: {e}")))?),
        None if mode == RenderMode::Shrm && shrm.is_none() => Some(Brdf::parse(DEFAULT_BRDF).map_err(value_error)?),
        None => None,
    };
    if matches!(mode, RenderMode::Irradiance | RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Glossy | RenderMode::Shrm) && bounces.is_some() {
        return Err(PyValueError::new_err("bounces is for mode 'interreflected' and mode 'reference'"));
    }
    let backend = backend_from(backend)?;
    if spp == Some(0) {
        return Err(PyValueError::new_err("spp must be at least 1"));
    }
    let sampling = match sampling {
        None => None,
        Some("mis") => Some(Sampling::Mis),
        Some("cosine") => Some(Sampling::Cosine),
        Some(s) => return Err(PyValueError::new_err(format!("sampling '{s}': expected 'mis' or 'cosine'"))),
    };
    let background = match background {
        "env" => Background::Env,
        "sh" => Background::Sh,
        "black" => Background::Black,
        b => return Err(PyValueError::new_err(format!("background '{b}': expected 'env', 'sh' or 'black'"))),
    };
    let phong = phong.unwrap_or(16.0);
    if !(phong.is_finite() && phong >= 0.0) {
        return Err(PyValueError::new_err(format!("phong {phong} must be a finite number ≥ 0")));
    }
    let (kd, ks) = (kd.unwrap_or(0.0), ks.unwrap_or(1.0));
    if !(kd.is_finite() && ks.is_finite()) {
        return Err(PyValueError::new_err("kd and ks must be finite"));
    }
    if let Some(l) = &layout {
        l.parse::<Layout>().map_err(|e| PyValueError::new_err(format!("layout: {e}")))?;
    }

    // Inputs.
    let (prt_file, prt_name) = match prt {
        None => (None, String::new()),
        Some(p) => match p.cast::<Transfer>() {
            Ok(t) => (Some(t.get().prt.clone()), "the transfer".to_string()),
            Err(_) if is_path(p) => {
                let path: PathBuf = p.extract()?;
                let f = py.detach(|| -> Result<PrtFile> {
                    let bytes = read_file(&path)?;
                    Ok(PrtFile::from_bytes(&bytes).map_err(|e| e.with_file(&path))?)
                })?;
                (Some(f), path.display().to_string())
            }
            Err(_) => return Err(PyTypeError::new_err(format!("prt: expected a Transfer or the path of a .prt file, got a {}", arrays::describe(p)))),
        },
    };
    let prt_welded = prt_file.as_ref().is_some_and(|p| p.header.flags & FLAG_WELDED != 0);
    let mesh_obj: Bound<'py, Mesh> = match mesh.cast::<Mesh>() {
        Ok(m) => {
            if weld && !m.get().welded {
                return Err(PyValueError::new_err("weld=True applies when the mesh is a path (load the Mesh with weld=True)"));
            }
            m.clone()
        }
        Err(_) if is_path(mesh) => {
            let path: PathBuf = mesh.extract()?;
            if !path.exists() {
                return Err(io_error(std::io::ErrorKind::NotFound, format!("{}: no such mesh file", path.display())));
            }
            let w = weld || prt_welded;
            let p2 = path.clone();
            let m = run_short(py, None, move || Ok(RMesh::load(&p2, &LoadOptions { weld: w })?))?;
            Bound::new(py, Mesh::new(m, w, Some(path)))?
        }
        Err(_) => return Err(PyTypeError::new_err(format!("mesh: expected a Mesh or the path of a mesh file, got a {}", arrays::describe(mesh)))),
    };
    let shrm_obj = shrm.map(shrm_from).transpose()?;
    let m = mesh_obj.get();
    let mesh_name = m.name();
    let albedo_opt = albedo_from(albedo, &m.inner)?;
    let job = Job {
        mode,
        w,
        h,
        camera,
        rotation,
        background,
        lmax,
        samples,
        bounces,
        seed,
        spp,
        sampling,
        light_lmax,
        phong,
        kd,
        ks,
        brdf,
        prt: prt_file,
        prt_name,
        light: LightInput::from(light)?,
        layout,
        sanitize,
    };
    let py_shrm = shrm_obj.as_ref().map(|s| &s.get().inner);
    let out = run_long(py, progress, threads, |ticker| run_job(py_shrm, &job, m, &mesh_name, albedo_opt, backend, ticker))?;
    for w in &out.warnings {
        let msg = CString::new(w.as_str()).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &msg, 1)?;
    }
    let Outcome { img, hits, exposure, camera, light_lmax, baked, built_shrm, path_stats, .. } = out;
    let image = image_to_numpy(py, img)?;
    if !return_info {
        return Ok(image);
    }
    let info = PyDict::new(py);
    let cov: Vec<bool> = hits.hits.iter().map(|h| h.is_some()).collect();
    let cov = numpy::ndarray::Array2::from_shape_vec((hits.height, hits.width), cov).map_err(value_error)?;
    info.set_item("coverage", numpy::IntoPyArray::into_pyarray(cov, py))?;
    info.set_item("exposure", exposure)?;
    info.set_item("camera", camera)?;
    info.set_item("light_lmax", light_lmax)?;
    info.set_item("transfer", baked.map(|p| Bound::new(py, Transfer { prt: p, stats: None })).transpose()?)?;
    info.set_item("shrm", built_shrm.map(|(s, c)| Bound::new(py, Shrm::built(s, c))).transpose()?)?;
    match path_stats {
        Some(st) => {
            let d = PyDict::new(py);
            d.set_item("pixels", st.pixels)?;
            d.set_item("paths", st.paths)?;
            d.set_item("rays", st.rays)?;
            d.set_item("seconds", st.seconds)?;
            info.set_item("path_stats", d)?;
        }
        None => info.set_item("path_stats", py.None())?,
    }
    Ok(PyTuple::new(py, [image, info.into_any()])?.into_any())
}

/// An image from a float32 (H, W, 3) C-contiguous array (copied into the library's Image) or
/// read from a file (.exr, .hdr, .pfm, .png, …).
fn image_from(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Image> {
    if is_path(obj) {
        let p: PathBuf = obj.extract()?;
        return Ok(obj.py().detach(|| shlight_maps::io::read_image(&p)).map_err(Error::from)?);
    }
    let a = arrays::f32_array(obj, name, &[None, None, Some(3)])?;
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(value_error)?.to_vec();
    Image::from_data(shape[1], shape[0], data).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))
}

/// compare(image, reference, *, mask="nonzero", range=None)
/// --
///
/// Compare an image with a reference pixel by pixel, as `shlight compare A B -o heat.pfm`:
/// relative error of the Rec. 709 luminance |Y_A − Y_B| / |Y_B| (floored at 1e-6 of B's mean),
/// its mean and maximum, the error as a fraction of B's brightest pixel, the RMSE over all
/// channels and the PSNR (20 log10(peak/RMSE), peak = B's largest value).
///
/// image, reference: float32 arrays (height, width, 3), C-contiguous, linear radiance (copied
/// once into the library's image type), or image file paths. mask: "nonzero" (default: ignore
/// pixels exactly zero in both), "all", or a coverage image (array as above, a bool array
/// (height, width), or a file path; compared where its luminance is above 0.5). range: top of
/// the heat map's scale as a fraction (default: a round number at the 99th percentile).
/// Returns (heat map, stats): the heat map float32 (height, width + colour bar, 3), linear
/// (viridis from 0 to range, ignored pixels dark grey), and the statistics dict of the CLI's
/// JSON (pixels, ignored, mean_rel_error, max_rel_error, max_at, mean_error_vs_peak,
/// max_error_vs_peak, rmse, psnr_db (None when identical), peak, heat_map_range).
#[pyfunction]
#[pyo3(signature = (image, reference, *, mask=None, range=None))]
fn compare<'py>(py: Python<'py>, image: &Bound<'py, PyAny>, reference: &Bound<'py, PyAny>, mask: Option<&Bound<'py, PyAny>>, range: Option<f64>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    if let Some(r) = range {
        if !(r > 0.0 && r.is_finite()) {
            return Err(PyValueError::new_err(format!("range {r} must be a positive fraction (e.g. 0.05 for 5%)")));
        }
    }
    let ia = image_from(image, "image")?;
    let ib = image_from(reference, "reference")?;
    let mask = match mask.filter(|m| !m.is_none()) {
        None => Mask::NonZero,
        Some(m) if m.is_instance_of::<pyo3::types::PyString>() && matches!(m.extract::<String>()?.as_str(), "nonzero" | "auto") => Mask::NonZero,
        Some(m) if m.is_instance_of::<pyo3::types::PyString>() && matches!(m.extract::<String>()?.as_str(), "all" | "none") => Mask::All,
        Some(m) => {
            if let Ok(b) = arrays::typed::<bool>(m, "mask", "bool", &[None, None]) {
                let s = b.shape().to_vec();
                let data = b.as_slice().map_err(value_error)?.iter().flat_map(|&x| [if x { 1.0f32 } else { 0.0 }; 3]).collect();
                Mask::Coverage(Image::from_data(s[1], s[0], data).map_err(value_error)?)
            } else {
                Mask::Coverage(image_from(m, "mask")?)
            }
        }
    };
    let (stats, heat, range) = run_short(py, None, || {
        let (stats, rel) = compare_images(&ia, &ib, &mask).map_err(|e| err(format!("image vs reference: {e}")))?;
        let range = range.unwrap_or_else(|| auto_range(&rel));
        let heat = heat_map(&rel, ia.width(), ia.height(), range)?;
        Ok((stats, heat, range))
    })?;
    let mut json = stats.to_json();
    json["heat_map_range"] = serde_json::json!(range);
    let text = serde_json::to_string(&json).map_err(value_error)?;
    let d = py.import("json")?.call_method1("loads", (text,))?;
    Ok((image_to_numpy(py, heat)?, d))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(render, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    Ok(())
}
