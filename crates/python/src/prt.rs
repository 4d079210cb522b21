//! PRT bakes (`bake_prt`, `BakeOptions`), the `.prt` container (`Transfer`), and the split-bake
//! steps `shlight.distributed` runs as Ray tasks (`_bake_diffuse_range`, `_bake_combine`,
//! `_bake_glossy_range`, `_bake_assemble`): the same Rust functions `bake` itself is made of,
//! so a split bake gives the same bytes.
use crate::arrays;
use crate::call::run_long;
use crate::errors::{read_file, value_error, write_file_atomic, Result};
use crate::mesh::{backend_from, Mesh};
use numpy::ndarray::ArrayView;
use numpy::{PyArray, IxDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use shlight_transfer::format::PrtFile;
use shlight_transfer::{Albedo, BakeOptions as ROptions, BakeStats, DiffusePart, Mode};
use std::path::PathBuf;

/// Everything a PRT bake depends on, checked once; the same names and defaults as
/// `shlight prt bake`. mode: "unshadowed" | "shadowed" | "interreflected" (bounces default 3
/// there). albedo: one value (grey) or three (RGB) in [0, 1]; None takes the mesh's vertex
/// colours when it has them, else 1. offset: ray origin offset in model units (default 1e-5 of
/// the model's size). backend: "embree" | "obvhs" (default: the fastest compiled in; the same
/// backend and seed give the same bytes on any thread count and any split). backfaces:
/// "two-sided" (default: each vertex's back side baked too and gathered where a ray meets a
/// triangle from behind) | "black" (back faces reflect nothing), as `--backfaces`.
#[pyclass(module = "shlight._shlight", frozen, from_py_object)]
#[derive(Clone)]
pub struct BakeOptions {
    #[pyo3(get)]
    lmax: usize,
    #[pyo3(get)]
    mode: String,
    #[pyo3(get)]
    samples: usize,
    #[pyo3(get)]
    bounces: usize,
    #[pyo3(get)]
    glossy: bool,
    #[pyo3(get)]
    glossy_samples: Option<usize>,
    #[pyo3(get)]
    albedo: Option<Vec<f32>>,
    #[pyo3(get)]
    seed: u64,
    #[pyo3(get)]
    offset: Option<f32>,
    #[pyo3(get)]
    backend: String,
    #[pyo3(get)]
    backfaces: String,
}

impl BakeOptions {
    /// The library's options for `mesh` (albedo from the mesh when none was given and it has one).
    pub fn for_mesh(&self, mesh: &Mesh) -> ROptions {
        let albedo = match &self.albedo {
            Some(v) => Albedo::Constant(v.clone()),
            None if mesh.inner.albedo.is_some() => Albedo::Mesh,
            None => Albedo::Constant(vec![1.0]),
        };
        ROptions {
            lmax: self.lmax,
            mode: self.mode.parse().expect("checked in new"),
            bounces: self.bounces,
            samples: self.samples,
            glossy: self.glossy,
            glossy_samples: self.glossy_samples,
            albedo,
            seed: self.seed,
            ray_offset: self.offset,
            welded: mesh.welded,
            backfaces: self.backfaces.parse().expect("checked in new"),
            ..Default::default()
        }
    }
    pub fn backend(&self) -> shlight_geometry::Backend {
        self.backend.parse().expect("checked in new")
    }
}

// The signature's literal default (PyO3 needs a literal for the stub) is the library's default.
const _: () = assert!(shlight_transfer::bake::DEFAULT_SAMPLES == 192);

#[pymethods]
impl BakeOptions {
    #[new]
    #[pyo3(signature = (lmax=4, mode="shadowed", samples=192, bounces=None, glossy=false, glossy_samples=None, albedo=None, seed=1, offset=None, backend=None, backfaces="two-sided"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        lmax: usize,
        mode: &str,
        samples: usize,
        bounces: Option<usize>,
        glossy: bool,
        glossy_samples: Option<usize>,
        albedo: Option<&Bound<'_, PyAny>>,
        seed: u64,
        offset: Option<f32>,
        backend: Option<&str>,
        backfaces: &str,
    ) -> PyResult<Self> {
        let bf: shlight_transfer::format::BackFaces = backfaces.parse().map_err(|e: String| PyValueError::new_err(format!("backfaces: {e}")))?;
        let m: Mode = mode.parse().map_err(|e: String| PyValueError::new_err(format!("mode: {e}")))?;
        let bounces = match (m, bounces) {
            (Mode::Interreflected, b) => b.unwrap_or(3),
            (_, Some(b)) if b > 0 => return Err(PyValueError::new_err(format!("bounces={b} needs mode='interreflected' (mode is {})", m.name()))),
            _ => 0,
        };
        let albedo = match albedo {
            None => None,
            Some(a) => {
                let (v, shape) = arrays::small_f64(a, "albedo")?;
                if shape.len() > 1 || !(v.len() == 1 || v.len() == 3) {
                    return Err(PyValueError::new_err(format!("albedo: needs 1 or 3 values, got {}", arrays::describe(a))));
                }
                Some(v.into_iter().map(|x| x as f32).collect())
            }
        };
        let b = backend_from(backend)?;
        let o = BakeOptions { lmax, mode: m.name().to_string(), samples, bounces, glossy, glossy_samples, albedo, seed, offset, backend: b.name().to_string(), backfaces: bf.name().to_string() };
        // Check everything the library checks, against a stand-in one-triangle mesh.
        let probe = shlight_geometry::Mesh::from_triangles(vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], vec![[0, 1, 2]]).map_err(value_error)?;
        let probe = Mesh::new(probe, false, None);
        let mut ro = o.for_mesh(&probe);
        if matches!(ro.albedo, Albedo::Mesh) {
            ro.albedo = Albedo::Constant(vec![1.0]);
        }
        shlight_transfer::bake::check_options(&probe.inner, &ro).map_err(value_error)?;
        Ok(o)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        // Rebuilt through the constructor's checks from a dict of its keywords.
        let py = slf.py();
        let o = slf.get();
        let kw = PyDict::new(py);
        kw.set_item("lmax", o.lmax)?;
        kw.set_item("mode", &o.mode)?;
        kw.set_item("samples", o.samples)?;
        kw.set_item("bounces", o.bounces)?;
        kw.set_item("glossy", o.glossy)?;
        kw.set_item("glossy_samples", o.glossy_samples)?;
        kw.set_item("albedo", o.albedo.clone())?;
        kw.set_item("seed", o.seed)?;
        kw.set_item("offset", o.offset)?;
        kw.set_item("backend", &o.backend)?;
        kw.set_item("backfaces", &o.backfaces)?;
        let rebuild = py.import("shlight._shlight")?.getattr("_bake_options_from_kwargs")?;
        Ok((rebuild, (kw,)))
    }

    /// Python syntax: eval(repr(o)) == o's options (albedo and offset as float32 values).
    fn __repr__(&self) -> String {
        fn opt<T: std::fmt::Display>(v: &Option<T>) -> String {
            v.as_ref().map(|x| x.to_string()).unwrap_or_else(|| "None".into())
        }
        // f32 values as their shortest decimal (Rust's Display), which reads back exactly.
        let albedo = match &self.albedo {
            None => "None".to_string(),
            Some(v) => format!("[{}]", v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", ")),
        };
        let offset = self.offset.map(|x| format!("{x:?}")).unwrap_or_else(|| "None".into());
        format!(
            "BakeOptions(lmax={}, mode='{}', samples={}, bounces={}, glossy={}, glossy_samples={}, albedo={albedo}, seed={}, offset={offset}, backend='{}', backfaces='{}')",
            self.lmax,
            self.mode,
            self.samples,
            self.bounces,
            if self.glossy { "True" } else { "False" },
            opt(&self.glossy_samples),
            self.seed,
            self.backend,
            self.backfaces
        )
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.__repr__().hash(&mut h);
        h.finish()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<BakeOptions>() {
            Ok(o) => {
                let o = o.get();
                (self.lmax, &self.mode, self.samples, self.bounces, self.glossy, self.glossy_samples, &self.albedo, self.seed, self.offset, &self.backend, &self.backfaces)
                    == (o.lmax, &o.mode, o.samples, o.bounces, o.glossy, o.glossy_samples, &o.albedo, o.seed, o.offset, &o.backend, &o.backfaces)
            }
            Err(_) => false,
        }
    }
}

/// Transfer(...): a baked `.prt` (docs/formats.md): per-vertex diffuse transfer vectors
/// (V, channels, (lmax+1)**2) and, when baked with glossy=True, transfer matrices
/// (V, glossy_channels, n, n), row i column j. Load with Transfer.load, save with save; arrays
/// are read-only views of the file's own buffers (no copy).
#[pyclass(module = "shlight._shlight", frozen)]
pub struct Transfer {
    pub prt: PrtFile,
    /// Timings and counters of the bake that made it (None when loaded from a file).
    pub stats: Option<BakeStats>,
}

fn view<'py>(slf: &Bound<'py, Transfer>, data: &[f32], shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let v = ArrayView::from_shape(IxDyn(shape), data).map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    // SAFETY: the array keeps `slf` alive as its base, and a frozen Transfer never changes its buffers.
    let a = unsafe { PyArray::borrow_from_array(&v, slf.clone().into_any()) };
    a.setattr("flags.writeable", false).or_else(|_| a.call_method1("setflags", (false,)).map(|_| ()))?;
    Ok(a.into_any())
}

#[pymethods]
impl Transfer {
    /// Transfer.load(path): read and check a .prt file.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Transfer> {
        let prt = py.detach(|| -> Result<PrtFile> {
            let bytes = read_file(&path, shlight_transfer::format::MAX_TRANSFER_FILE_BYTES, "a .prt file")?;
            Ok(PrtFile::from_bytes(&bytes).map_err(|e| e.with_file(&path))?)
        })?;
        Ok(Transfer { prt, stats: None })
    }
    /// Transfer.from_bytes(data): decode the bytes of a .prt file (checked).
    #[staticmethod]
    fn from_bytes(data: &[u8]) -> PyResult<Transfer> {
        Ok(Transfer { prt: PrtFile::from_bytes(data).map_err(value_error)?, stats: None })
    }
    /// to_bytes(): the .prt file's bytes.
    fn to_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        Ok(PyBytes::new(py, &self.prt.to_bytes().map_err(value_error)?))
    }
    /// save(path): write the .prt atomically (a temporary file, then a rename).
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let bytes = self.prt.to_bytes().map_err(value_error)?;
        Ok(py.detach(|| write_file_atomic(&path, &bytes))?)
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
        let py = slf.py();
        Ok((py.get_type::<Transfer>().getattr("from_bytes")?, (slf.get().to_bytes(py)?,)))
    }
    /// The header as a dict (the fields `shlight prt info` prints).
    #[getter]
    fn header<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let h = &self.prt.header;
        let d = PyDict::new(py);
        d.set_item("lmax", h.lmax)?;
        d.set_item("mode", h.mode.name())?;
        d.set_item("bounces", h.bounces)?;
        d.set_item("vertices", h.vertices)?;
        d.set_item("triangles", h.triangles)?;
        d.set_item("channels", h.channels)?;
        d.set_item("samples", h.samples)?;
        d.set_item("glossy_channels", h.glossy_channels)?;
        d.set_item("glossy_samples", h.glossy_samples)?;
        d.set_item("seed", h.seed)?;
        d.set_item("mesh_hash", h.mesh_hash)?;
        d.set_item("sampler", match h.sampler {
            0 => "stratified",
            1 => "rule",
            2 => "sobol",
            _ => "unknown",
        })?;
        d.set_item("flags", h.flags)?;
        d.set_item("ray_offset", h.ray_offset)?;
        d.set_item("albedo", h.albedo.to_vec())?;
        Ok(d)
    }
    /// Highest SH degree of the transfer ((lmax+1)**2 coefficients per vector).
    #[getter]
    fn lmax(&self) -> u32 {
        self.prt.header.lmax
    }
    /// "unshadowed", "shadowed" or "interreflected".
    #[getter]
    fn mode(&self) -> &'static str {
        self.prt.header.mode.name()
    }
    /// Number of vertices (in the mesh's vertex order).
    #[getter]
    fn vertex_count(&self) -> u32 {
        self.prt.header.vertices
    }
    /// Albedo channels of the diffuse transfer (1 grey, 3 RGB).
    #[getter]
    fn channels(&self) -> u32 {
        self.prt.header.channels
    }
    /// FNV-1a 64 hash of the mesh's positions and triangles the bake ran on (Mesh.hash).
    #[getter]
    fn mesh_hash(&self) -> u64 {
        self.prt.header.mesh_hash
    }
    /// Diffuse transfer of the vertices' front sides, float32 (V, channels, (lmax+1)**2),
    /// read-only view.
    #[getter]
    fn diffuse<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let p = &slf.get().prt;
        let h = &p.header;
        view(slf, p.front_diffuse(), &[h.vertices as usize, h.channels as usize, h.n_coeffs()])
    }
    /// The back sides' diffuse transfer (hemisphere about −N), float32 (V, channels,
    /// (lmax+1)**2), read-only view; None unless baked with backfaces='two-sided'.
    #[getter]
    fn back_diffuse<'py>(slf: &Bound<'py, Self>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let p = &slf.get().prt;
        let h = &p.header;
        if h.backfaces() != shlight_transfer::format::BackFaces::TwoSided {
            return Ok(None);
        }
        view(slf, &p.diffuse[p.front_diffuse().len()..], &[h.vertices as usize, h.channels as usize, h.n_coeffs()]).map(Some)
    }
    /// The back-face policy the transfer was baked with: 'two-sided' or 'black' (files written
    /// before the policy read as 'black').
    #[getter]
    fn backfaces(&self) -> &'static str {
        self.prt.header.backfaces().name()
    }
    /// The unit vertex normals the bake used, float32 (V, 3), read-only view.
    #[getter]
    fn normals<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let p = &slf.get().prt;
        view(slf, &p.normals, &[p.header.vertices as usize, 3])
    }
    /// Glossy transfer matrices, float32 (V, glossy_channels, n, n), read-only view; None when
    /// the bake had no glossy pass.
    #[getter]
    fn glossy<'py>(slf: &Bound<'py, Self>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let p = &slf.get().prt;
        let h = &p.header;
        if h.glossy_channels == 0 {
            return Ok(None);
        }
        let n = h.n_coeffs();
        view(slf, &p.glossy, &[h.vertices as usize, h.glossy_channels as usize, n, n]).map(Some)
    }
    /// The bake's timings and counters (a dict), or None when loaded from a file.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(s) = &self.stats else { return Ok(None) };
        let d = PyDict::new(py);
        d.set_item("diffuse_rays", s.diffuse_rays)?;
        d.set_item("glossy_rays", s.glossy_rays)?;
        d.set_item("blocked_fraction", s.blocked_fraction)?;
        d.set_item("back_face_fraction", s.back_face_fraction)?;
        d.set_item("gather_entries", s.gather_entries)?;
        d.set_item("diffuse_seconds", s.diffuse_seconds)?;
        d.set_item("bounce_seconds", s.bounce_seconds.clone())?;
        d.set_item("glossy_seconds", s.glossy_seconds)?;
        d.set_item("total_seconds", s.total_seconds)?;
        Ok(Some(d))
    }
    fn __repr__(&self) -> String {
        let h = &self.prt.header;
        format!("Transfer({} vertices, lmax {}, {} mode, {} channel(s){})", h.vertices, h.lmax, h.mode.name(), h.channels, if h.glossy_channels > 0 { ", glossy" } else { "" })
    }
}

fn options_or_kwargs(options: Option<BakeOptions>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<BakeOptions> {
    match (options, kwargs) {
        (Some(_), Some(k)) if !k.is_empty() => Err(PyValueError::new_err("give either options= or keyword options, not both")),
        (Some(o), _) => Ok(o),
        (None, k) => {
            let py_kw = k.cloned();
            Python::attach(|py| {
                let cls = py.get_type::<BakeOptions>();
                let o = cls.call((), py_kw.as_ref())?;
                Ok(o.cast::<BakeOptions>()?.get().clone())
            })
        }
    }
}

/// Bake per-vertex transfer by ray tracing the mesh against itself (Sloan, Kautz & Snyder 2002),
/// as `shlight prt bake`: diffuse transfer vectors T_i = (rho/pi) ∫ V(s) max(N·s,0) y_i(s) ds per
/// vertex and albedo channel (unshadowed exact; shadowed by stratified cosine-weighted rays;
/// interreflected plus bounces), and with glossy=True transfer matrices M_ij = ∫ y_i V y_j ds.
/// Options as BakeOptions (or its keywords). The GIL is released; Ctrl-C stops the bake;
/// progress(stage, done, total) is called about 20 times a second. Returns a Transfer.
#[pyfunction]
#[pyo3(signature = (mesh, options=None, *, progress=None, threads=None, **kwargs))]
fn bake_prt(
    py: Python<'_>,
    mesh: &Bound<'_, Mesh>,
    options: Option<BakeOptions>,
    progress: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Transfer> {
    let o = options_or_kwargs(options, kwargs)?;
    let m = mesh.get();
    let ro = o.for_mesh(m);
    let backend = o.backend();
    let name = m.name();
    let r = run_long(py, progress, threads, |ticker| {
        let tracer = m.tracer(backend)?;
        Ok(shlight_transfer::bake(&m.inner, tracer.as_ref(), &ro, ticker).map_err(|e| e.with_file(std::path::Path::new(&name)))?)
    })?;
    Ok(Transfer { prt: r.prt, stats: Some(r.stats) })
}

/// One range of the diffuse pass, as bytes (a DiffusePart); for shlight.distributed.
#[pyfunction]
#[pyo3(signature = (mesh, options, start, end, *, threads=None, progress=None))]
fn _bake_diffuse_range<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, Mesh>,
    options: BakeOptions,
    start: usize,
    end: usize,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyBytes>> {
    let m = mesh.get();
    let ro = options.for_mesh(m);
    let backend = options.backend();
    let bytes = run_long(py, progress, threads, |ticker| {
        let tracer = m.tracer(backend)?;
        Ok(shlight_transfer::bake_diffuse_range(&m.inner, tracer.as_ref(), &ro, start..end, ticker)?.to_bytes())
    })?;
    Ok(PyBytes::new(py, &bytes))
}

/// Combine diffuse parts (bytes, any order) into the total diffuse transfer, float32
/// (V, channels, n), or (2V, channels, n) for a two-sided bake (front sides, then back); for
/// shlight.distributed.
#[pyfunction]
#[pyo3(signature = (mesh, options, parts, *, threads=None, progress=None))]
fn _bake_combine<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, Mesh>,
    options: BakeOptions,
    parts: &Bound<'py, PyList>,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = mesh.get();
    let ro = options.for_mesh(m);
    // Borrowed, not copied: the parts can be tens of MB each. The list and its bytes objects stay
    // alive (and bytes are immutable) for the whole call.
    let held: Vec<Bound<'py, PyBytes>> = parts
        .iter()
        .enumerate()
        .map(|(k, p)| p.cast_into::<PyBytes>().map_err(|_| PyValueError::new_err(format!("parts[{k}]: expected bytes from _bake_diffuse_range"))))
        .collect::<PyResult<_>>()?;
    let blobs: Vec<&[u8]> = held.iter().map(|b| b.as_bytes()).collect();
    let total = run_long(py, progress, threads, |ticker| {
        let parts = blobs.iter().map(|b| DiffusePart::from_bytes(b)).collect::<std::result::Result<Vec<_>, _>>()?;
        let (total, _) = shlight_transfer::combine_diffuse(&m.inner, &ro, parts, ticker, &mut BakeStats::default())?;
        Ok(total)
    })?;
    let (nv, n) = (ro.backfaces.sides() * m.inner.positions.len(), (ro.lmax + 1) * (ro.lmax + 1));
    let channels = total.len() / (nv * n).max(1);
    arrays::to_numpy_f32(py, total, &[nv, channels, n])
}

/// One range of the glossy pass, float32 (end-start, glossy_channels, n, n); for shlight.distributed.
#[pyfunction]
#[pyo3(signature = (mesh, options, total_diffuse, start, end, *, threads=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn _bake_glossy_range<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, Mesh>,
    options: BakeOptions,
    total_diffuse: &Bound<'py, PyAny>,
    start: usize,
    end: usize,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = mesh.get();
    let ro = options.for_mesh(m);
    let backend = options.backend();
    let total = arrays::f32_array(total_diffuse, "total_diffuse", &[None, None, None])?;
    let total = total.as_slice().map_err(value_error)?;
    let (g, _) = run_long(py, progress, threads, |ticker| {
        let tracer = m.tracer(backend)?;
        Ok(shlight_transfer::bake_glossy_range(&m.inner, tracer.as_ref(), &ro, total, start..end, ticker)?)
    })?;
    let n = (ro.lmax + 1) * (ro.lmax + 1);
    let gc = if end > start { g.len() / ((end - start) * n * n) } else { 0 };
    arrays::to_numpy_f32(py, g, &[end - start, gc, n, n])
}

/// The Transfer of a split bake from its total diffuse transfer and its glossy ranges (arrays in
/// vertex order); for shlight.distributed.
#[pyfunction]
#[pyo3(signature = (mesh, options, total_diffuse, glossy_parts))]
fn _bake_assemble(py: Python<'_>, mesh: &Bound<'_, Mesh>, options: BakeOptions, total_diffuse: &Bound<'_, PyAny>, glossy_parts: &Bound<'_, PyList>) -> PyResult<Transfer> {
    let m = mesh.get();
    let ro = options.for_mesh(m);
    let total = arrays::f32_array(total_diffuse, "total_diffuse", &[None, None, None])?.as_slice().map_err(value_error)?.to_vec();
    let mut glossy = Vec::new();
    for (k, p) in glossy_parts.iter().enumerate() {
        let a = arrays::f32_array(&p, &format!("glossy_parts[{k}]"), &[None, None, None, None])?;
        glossy.extend_from_slice(a.as_slice().map_err(value_error)?);
    }
    let prt = py.detach(|| shlight_transfer::assemble_prt(&m.inner, &ro, total, glossy)).map_err(value_error)?;
    Ok(Transfer { prt, stats: None })
}

/// BakeOptions from a dict of its keywords (unpickling).
#[pyfunction]
fn _bake_options_from_kwargs(kwargs: &Bound<'_, PyDict>) -> PyResult<BakeOptions> {
    options_or_kwargs(None, Some(kwargs))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BakeOptions>()?;
    m.add_class::<Transfer>()?;
    m.add_function(wrap_pyfunction!(bake_prt, m)?)?;
    m.add_function(wrap_pyfunction!(_bake_diffuse_range, m)?)?;
    m.add_function(wrap_pyfunction!(_bake_combine, m)?)?;
    m.add_function(wrap_pyfunction!(_bake_glossy_range, m)?)?;
    m.add_function(wrap_pyfunction!(_bake_assemble, m)?)?;
    m.add_function(wrap_pyfunction!(_bake_options_from_kwargs, m)?)?;
    Ok(())
}
