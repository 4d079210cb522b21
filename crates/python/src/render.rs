//! The CPU mesh renderer and image comparison: `render` (the modes of `shlight render`) and
//! `compare` (`shlight compare`), as crates/cli/src/cmd/{render,compare}.rs run them.
//!
//! `render` reads its inputs and runs `shlight_render::job::render_job`, the job the CLI runs,
//! so a render with the same inputs is bit-identical to `shlight render … -o x.pfm` (the path
//! tracer too: it is seeded and deterministic on any thread count).
use crate::arrays;
use numpy::prelude::*;
use crate::call::{run_long, run_short};
use crate::errors::{io_error, read_file, value_error, Error, Result};
use crate::glossy::{shrm_from, Shrm};
use crate::mesh::{backend_from, Mesh};
use crate::prt::Transfer;
use crate::relight::{is_path, read_coeffs_file, rotation_from};
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use shlight_geometry::{Hit, LoadOptions, Mesh as RMesh, Ray, RayTracer};
use shlight_maps::{EnvMap, Image, Layout};
use shlight_render::compare::{auto_range, compare as compare_images, heat_map, Mask};
use shlight_render::environment::Environment;
use shlight_render::job::{check_transfer_mesh, light_from_coeffs, parse_sampling, render_job, scene_albedo, AlbedoError, Background, Hooks, JobError, RenderInputs, RenderMode, RenderRequest};
use shlight_render::mesh::{Scene, VertexAlbedo};
use shlight_render::perspective::{parse_camera, PerspectiveCamera, ViewPreset};
use shlight_render::spelling::Spelling;
use shlight_sh::rotation::Mat3;
use shlight_sh::ShCoeffs;
use shlight_transfer::format::FLAG_WELDED;
use shlight_transfer::{Albedo, PrtFile};
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;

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
    let obj = obj.filter(|o| !o.is_none());
    let count = |o: &Bound<'_, PyAny>| PyValueError::new_err(format!("albedo: give one value or r, g, b, got {}", arrays::describe(o)));
    let values = match obj {
        Some(o) => {
            let (v, shape) = arrays::small_f64(o, "albedo")?;
            if shape.len() > 1 {
                return Err(count(o));
            }
            Some(v)
        }
        None => None,
    };
    scene_albedo(values.as_deref(), mesh).map_err(|e| match (e, obj) {
        (AlbedoError::OutOfRange(a), _) => PyValueError::new_err(format!("albedo: {a} is outside [0, 1]")),
        // A count error comes with values, so with the object they came from.
        (AlbedoError::Count(n), o) => o.map_or_else(|| PyValueError::new_err(format!("albedo: {n} values")), count),
    })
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
    match input {
        LightInput::File(p) => {
            let f = read_coeffs_file(p)?;
            Ok(light_from_coeffs(&f.quantity, &f.coeffs, &p.display().to_string(), rotation)?)
        }
        LightInput::Coeffs(c) => Ok(light_from_coeffs("radiance", c, "light", rotation)?),
        LightInput::Map(p) => {
            if !p.exists() && !p.to_string_lossy().contains("{face}") {
                return Err(Error(io_error(std::io::ErrorKind::NotFound, format!("{}: no such light file", p.display()))));
            }
            let layout = layout.map(|l| l.parse::<Layout>().map_err(|e| err(format!("layout: {e}")))).transpose()?;
            let mut map: EnvMap = shlight_maps::load::load_map(p, layout)?;
            let rep = shlight_maps::sanitize::sanitize(&mut map, sanitize).map_err(|e| e.with_file(p))?;
            warnings.extend(rep.message(&p.display().to_string(), "sanitize=True"));
            Ok(Environment::Map { map, rotation: rotation.copied() })
        }
    }
}

fn image_to_numpy<'py>(py: Python<'py>, img: Image) -> PyResult<Bound<'py, PyAny>> {
    let (w, h) = (img.width(), img.height());
    arrays::to_numpy_f32(py, img.into_data(), &[h, w, 3])
}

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
/// lmax 4, `samples` (256) rays per vertex, `bounces` (default 2) for interreflected; samples,
/// bounces and albedo shape a bake, so they are refused with prt=), "glossy" (PRT
/// matrices, default lmax 6, normalized Phong lobe `phong` (16), plus kd (0) × diffuse, ks (1)
/// weight), "shrm" (an SH reflection map per pixel, unshadowed glossy: shrm= a Shrm or .shrm
/// path, or built for brdf= (default "phong:s=32") with orders chosen for 2% estimated error),
/// "reference" (the seeded path tracer: spp (64) paths per pixel, bounces (2) after the direct
/// segment, sampling "mis" (default for maps) or "cosine" (default for SH light), light_lmax=L
/// lights it with the SH reconstruction at lmax L).
///
/// size: N, (width, height) or "WxH" (default 512x512). camera: None (from +z looking toward −z at the centre of
/// the bounding box, +y up, 30° vertical field of view, framing the box), a spec string
/// "ex,ey,ez,tx,ty,tz,ux,uy,uz,fov" or those ten numbers. view: None or a named view around
/// the bounding box, as `shlight render --view`: "front" (from +z, the default framing),
/// "back" (−z), "left" (−x), "right" (+x), "top" (+y, image up −z), "bottom" (−y, image up +z)
/// or "three-quarter" (front right, 45° around and 30° up); not with camera=. rotate_light: None, a 3x3 matrix, a
/// Rotation or a spec string (the environment turned by R: a light at d moves to R d).
/// background: "env" (the environment itself), "sh" (its SH reconstruction at the lmax that
/// lights the mesh) or "black". albedo: None (the mesh's vertex colours, else 1), one value or
/// (r, g, b) in [0, 1]. backfaces: None (a given transfer's policy, else "two-sided"),
/// "two-sided" (a triangle met from behind shaded as its front with the normals flipped, in
/// every mode) or "black" (such pixels black, back faces reflect nothing); a value that
/// differs from prt='s policy is a ValueError. visibility (mode "reference"): None or "on"
/// (shadows and bounces traced), "off" (direct environment light only, no self-shadowing: what
/// an SH reflection map models; no bounces).
///
/// The GIL is released; progress(stage, done, total) reports the bake and the path tracer;
/// Ctrl-C stops both promptly (KeyboardInterrupt). return_info=True returns (image, info) with
/// info a dict: coverage (bool (height, width), pixels the mesh covers), exposure (the stops
/// `shlight render` gives a PNG: the light's mean radiance maps to 0.4), camera (its spec),
/// light_lmax, transfer (the Transfer baked on the fly, or None), shrm (the Shrm built on the
/// fly, or None), path_stats (pixels, paths, rays, seconds of mode "reference", else None).
#[pyfunction]
#[pyo3(signature = (mesh, light, mode, *, size=None, camera=None, view=None, rotate_light=None, background="env", lmax=None, samples=None, bounces=None, albedo=None, seed=1, spp=None, sampling=None, light_lmax=None, phong=None, kd=None, ks=None, brdf=None, shrm=None, prt=None, backend=None, weld=false, layout=None, sanitize=false, return_info=false, progress=None, threads=None, backfaces=None, visibility=None))]
#[allow(clippy::too_many_arguments)]
fn render<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    light: &Bound<'py, PyAny>,
    mode: &str,
    size: Option<&Bound<'py, PyAny>>,
    camera: Option<&Bound<'py, PyAny>>,
    view: Option<&str>,
    rotate_light: Option<&Bound<'py, PyAny>>,
    background: &str,
    lmax: Option<usize>,
    samples: Option<usize>,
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
    backfaces: Option<&str>,
    visibility: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    // Everything that needs no file first, in the CLI's order and with its words.
    let (w, h) = match size {
        Some(s) if !s.is_none() => size_from(s)?,
        _ => (512, 512),
    };
    let camera = camera.filter(|c| !c.is_none()).map(|c| camera_from(c, w, h)).transpose()?;
    let view: Option<ViewPreset> = view.map(|v| v.parse().map_err(|e| PyValueError::new_err(format!("view: {e}")))).transpose()?;
    if camera.is_some() && view.is_some() {
        return Err(PyValueError::new_err("camera and view: give one (view frames the bounding box from a named side; camera places the eye)"));
    }
    let rotation = rotation_from(rotate_light, "rotate_light")?;
    let mode = RenderMode::parse(mode).map_err(value_error)?;
    let sampling = sampling.map(parse_sampling).transpose().map_err(value_error)?;
    let background = Background::parse(background).map_err(value_error)?;
    let shrm = shrm.filter(|s| !s.is_none());
    let prt = prt.filter(|s| !s.is_none());
    let mut req = RenderRequest {
        mode,
        width: w,
        height: h,
        camera,
        rotation,
        background,
        lmax,
        samples,
        with_albedo: albedo.is_some(),
        bounces,
        seed,
        spp,
        sampling,
        light_lmax,
        phong,
        kd,
        ks,
        brdf: brdf.map(str::to_string),
        with_shrm: shrm.is_some(),
        with_prt: prt.is_some(),
        save_prt: false,
        backfaces: backfaces.map(shlight_render::job::parse_backfaces).transpose().map_err(value_error)?,
        visibility: visibility.map(shlight_render::job::parse_visibility).transpose().map_err(value_error)?,
        spelling: Spelling::Python,
    };
    let brdf = req.check_modes().map_err(value_error)?;
    let backend = backend_from(backend)?;
    req.check_values().map_err(value_error)?;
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
                    let bytes = read_file(&path, shlight_transfer::format::MAX_TRANSFER_FILE_BYTES, "a .prt file")?;
                    Ok(PrtFile::from_bytes(&bytes).map_err(|e| e.with_file(&path))?)
                })?;
                (Some(f), path.display().to_string())
            }
            Err(_) => return Err(PyTypeError::new_err(format!("prt: expected a Transfer or the path of a .prt file, got a {}", arrays::describe(p)))),
        },
    };
    if let Some(p) = &prt_file {
        req.check_transfer_backfaces(p, &prt_name).map_err(value_error)?;
    }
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
    if let Some(v) = view {
        req.camera = Some(PerspectiveCamera::view(&m.inner.bounds(), w, h, v).map_err(|e| PyValueError::new_err(format!("{mesh_name}: {e}")))?);
    }
    let albedo = albedo_from(albedo, &m.inner)?;
    let light = LightInput::from(light)?;
    let py_shrm = shrm_obj.as_ref().map(|s| &s.get().inner);
    let (out, warnings) = run_long(py, progress, threads, |ticker| {
        let mut warnings = Vec::new();
        if let Some(p) = &prt_file {
            check_transfer_mesh(&m.inner, &mesh_name, p, &prt_name)?;
        }
        let env = load_light(&light, layout.as_deref(), sanitize, rotation.as_ref(), &mut warnings)?;
        ticker.start("ray tracer", 1);
        let tracer = m.tracer(backend)?;
        let inner: RMesh = (*m.inner).clone();
        let ray_offset = inner.bounds().ray_offset();
        let scene = Scene { mesh: inner, tracer: Box::new(Shared(tracer)), ray_offset };
        let inputs = RenderInputs {
            scene: &scene,
            mesh_name: &mesh_name,
            welded: m.welded,
            env: &env,
            light_name: &light.name(),
            albedo: &albedo,
            prt: prt_file.as_ref().map(|p| (p, prt_name.as_str())),
            shrm: py_shrm,
            brdf: brdf.as_ref(),
        };
        let out = render_job(&req, &inputs, &Hooks::new(ticker)).map_err(|e| match e {
            JobError::Bake(e) => Error::from(e),
            JobError::Render(e) => Error::from(e),
        })?;
        Ok((out, warnings))
    })?;
    for w in &warnings {
        let msg = CString::new(w.as_str()).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &msg, 1)?;
    }
    let image = image_to_numpy(py, out.image)?;
    if !return_info {
        return Ok(image);
    }
    let info = PyDict::new(py);
    let hits = &out.hits;
    let cov: Vec<bool> = hits.hits.iter().map(|h| h.is_some()).collect();
    let cov = numpy::ndarray::Array2::from_shape_vec((hits.height, hits.width), cov).map_err(value_error)?;
    info.set_item("coverage", numpy::IntoPyArray::into_pyarray(cov, py))?;
    info.set_item("exposure", out.exposure)?;
    info.set_item("camera", out.camera.spec())?;
    info.set_item("light_lmax", out.light_lmax)?;
    info.set_item("transfer", out.baked.map(|p| Bound::new(py, Transfer { prt: p, stats: None })).transpose()?)?;
    info.set_item("shrm", out.built_shrm.map(|(s, c)| Bound::new(py, Shrm::built(s, c))).transpose()?)?;
    match out.path_stats {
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
