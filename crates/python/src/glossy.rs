//! SH reflection maps for glossy BRDFs (Ramamoorthi & Hanrahan 2002): `shrm_build`, the `Shrm`
//! object (.shrm load/save, properties, `eval`, `brute_force`) and `shrm_eval`, as
//! `shlight shrm build / eval` (crates/cli/src/cmd/shrm.rs) run them.
use crate::arrays::{self, Floats};
use crate::call::{run_long, run_short};
use crate::errors::{read_file, value_error, write_file_atomic, Error, Result};
use crate::relight::{is_path, read_coeffs_file, rotation_from};
use numpy::ndarray::ArrayView;
use numpy::{IxDyn, PyArray};
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use rayon::prelude::*;
use shlight_glossy::brdf_sh::{choose_orders, coefficients, map_bytes, OrderChoice, Spectrum};
use shlight_glossy::reference::{brute_force_many, reference_maps, Environment};
use shlight_glossy::shrm::{build, Shrm as RShrm};
use shlight_glossy::Brdf;
use shlight_maps::convert::resample;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::rotation::{Mat3, ShRotation};
use shlight_sh::ShCoeffs;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// The degree the lighting's spectrum is measured to before the orders are chosen (the CLI's).
const SPECTRUM_LMAX: usize = 32;

fn err(msg: impl std::fmt::Display) -> Error {
    Error(PyValueError::new_err(msg.to_string()))
}

/// Shrm: an SH reflection map, the coefficient maps B_pq(α, β) of an isotropic BRDF under one
/// lighting (Ramamoorthi & Hanrahan 2002; docs/glossy.md): (P_B+1)² coefficients per texel
/// (i = p(p+1)+q) on a grid of `rows` × `cols` texels over the polar angles (α, β) of the map's
/// axis (the normal, or the reflection vector R = 2(N·V)N − V, per `frame`), in the world frame
/// (+y up). Exit radiance toward a viewer V at normal N is Σ_pq B_pq(α, β) y_pq(ω_o), ω_o the
/// view in the axis's frame Rz(β)Ry(α). Made by shrm_build or Shrm.load. Immutable.
#[pyclass(module = "shlight._shlight", frozen)]
pub struct Shrm {
    pub inner: RShrm,
    /// How shrm_build chose the orders (None when loaded).
    build: Option<BuildInfo>,
}

impl Shrm {
    /// A map built elsewhere (e.g. by `render`) with the orders chosen for it.
    pub fn built(inner: RShrm, choice: OrderChoice) -> Shrm {
        Shrm { inner, build: Some(BuildInfo { choice: Some(choice), given: [false; 3], reference: false }) }
    }
}

#[derive(Clone)]
struct BuildInfo {
    choice: Option<OrderChoice>,
    given: [bool; 3],
    reference: bool,
}

fn texel_view<'py>(slf: &Bound<'py, Shrm>) -> PyResult<Bound<'py, PyAny>> {
    let s = &slf.get().inner;
    let shape = [s.rows, s.cols, s.num_coeffs(), s.channels];
    let v = ArrayView::from_shape(IxDyn(&shape), &s.data[..]).map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    // SAFETY: the array keeps `slf` alive as its base, and a frozen Shrm never changes its data.
    let a = unsafe { PyArray::borrow_from_array(&v, slf.clone().into_any()) };
    a.call_method1("setflags", (false,))?;
    Ok(a.into_any())
}

/// Unit (normal, view) pairs from two (N, 3) float arrays, normalized as the CLI normalizes
/// `--normal` and `--view` (zero, NaN and infinite rows rejected, naming the row).
fn pairs_from(normals: &Bound<'_, PyAny>, views: &Bound<'_, PyAny>) -> PyResult<Vec<([f64; 3], [f64; 3])>> {
    fn rows(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[f64; 3]>> {
        let a = arrays::floats(obj, name, &[None, Some(3)])?;
        let v: Vec<[f64; 3]> = match &a {
            Floats::F32(a) => arrays::triples(a.as_slice().map_err(value_error)?).iter().map(|d| d.map(|x| x as f64)).collect(),
            Floats::F64(a) => arrays::triples(a.as_slice().map_err(value_error)?).to_vec(),
        };
        v.iter()
            .enumerate()
            .map(|(k, d)| shlight_sh::normalize_dir(*d).map_err(|e| PyValueError::new_err(format!("{name}: row {k}: {e}"))))
            .collect()
    }
    let n = rows(normals, "normals")?;
    let v = rows(views, "views")?;
    if n.len() != v.len() {
        return Err(PyValueError::new_err(format!("give one view per normal ({} normals, {} views)", n.len(), v.len())));
    }
    Ok(n.into_iter().zip(v).collect())
}

fn eval_pairs(s: &RShrm, pairs: &[([f64; 3], [f64; 3])]) -> Vec<f32> {
    let ch = s.channels;
    let mut out = vec![0.0f32; pairs.len() * ch];
    out.par_chunks_mut(ch * 256).zip(pairs.par_chunks(256)).for_each(|(o, p)| {
        let mut v = vec![0.0f64; ch];
        for (oc, (n, w)) in o.chunks_exact_mut(ch).zip(p) {
            s.shade_into(*n, *w, &mut v);
            for (a, b) in oc.iter_mut().zip(&v) {
                *a = *b as f32;
            }
        }
    });
    out
}

/// Read an environment map (layout by name or from the aspect ratio; `{face}` patterns too).
fn load_map(path: &Path, layout: Option<&str>) -> Result<EnvMap> {
    let layout = layout.map(|l| l.parse::<Layout>().map_err(|e| err(format!("layout: {e}")))).transpose()?;
    Ok(shlight_maps::load::load_map(path, layout).map_err(|e| e.with_file(path))?)
}

fn reference_env(map: &Path, layout: Option<&str>, env_size: Option<usize>) -> Result<Environment> {
    let m = load_map(map, layout)?;
    let m = match env_size {
        Some(n) => resample(&m, Layout::LatLong, 2 * n, n, 4).map_err(|e| err(format!("{}: {e}", map.display())))?,
        None => m,
    };
    Ok(Environment::from_envmap(&m))
}

#[pymethods]
impl Shrm {
    /// Shrm.load(path): read and check a .shrm file.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Shrm> {
        let inner = py.detach(|| -> Result<RShrm> {
            let bytes = read_file(&path)?;
            Ok(RShrm::from_bytes(&bytes, &path)?)
        })?;
        Ok(Shrm { inner, build: None })
    }
    /// Shrm.from_bytes(data): decode the bytes of a .shrm file (checked).
    #[staticmethod]
    fn from_bytes(py: Python<'_>, data: &[u8]) -> PyResult<Shrm> {
        let inner = py.detach(|| RShrm::from_bytes(data, Path::new("<bytes>"))).map_err(value_error)?;
        Ok(Shrm { inner, build: None })
    }
    /// to_bytes(): the .shrm file's bytes.
    fn to_bytes<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        let b = py.detach(|| self.inner.to_bytes());
        PyBytes::new(py, &b)
    }
    /// save(path): write the .shrm file atomically (as `shlight shrm build -o`).
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        Ok(py.detach(|| write_file_atomic(&path, &self.inner.to_bytes()))?)
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
        let py = slf.py();
        Ok((py.get_type::<Shrm>().getattr("from_bytes")?, (slf.get().to_bytes(py),)))
    }

    /// eval(normals, views, *, threads=None)
    ///
    /// Exit radiance at (normal, view) pairs, as `shlight shrm eval --normal … --view …`:
    /// normals and views are float32 or float64 arrays of shape (N, 3), C-contiguous, in the
    /// world frame; views point from the surface toward the eye. Both are normalized (zero, NaN
    /// and infinite rows are errors). Returns float32 (N, channels); the GIL is released.
    #[pyo3(signature = (normals, views, *, threads=None))]
    fn eval<'py>(&self, py: Python<'py>, normals: &Bound<'py, PyAny>, views: &Bound<'py, PyAny>, threads: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
        let pairs = pairs_from(normals, views)?;
        let out = run_short(py, threads, || Ok(eval_pairs(&self.inner, &pairs)))?;
        arrays::to_numpy_f32(py, out, &[pairs.len(), self.inner.channels])
    }

    /// brute_force(map, normals, views, *, layout=None, progress=None, threads=None)
    ///
    /// The brute-force value of the map's BRDF (rebuilt from its header) under the environment
    /// map `map` (a path) at each (normal, view) pair (normalized as in eval): the sum of
    /// BRDF × radiance × solid angle over every texel, as `shlight shrm eval --brute-force MAP`.
    /// Returns float64 (N, 3). Slow for large maps (every texel per pair); the GIL is released
    /// and Ctrl-C is honoured once the sum returns.
    #[pyo3(signature = (map, normals, views, *, layout=None, progress=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn brute_force<'py>(
        &self,
        py: Python<'py>,
        map: PathBuf,
        normals: &Bound<'py, PyAny>,
        views: &Bound<'py, PyAny>,
        layout: Option<&str>,
        progress: Option<&Bound<'py, PyAny>>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let pairs = pairs_from(normals, views)?;
        let s = &self.inner;
        let brdf = Brdf::parse(&s.brdf).map_err(|e| PyValueError::new_err(format!("the map's BRDF cannot be rebuilt for the reference: {e}")))?;
        let out = run_long(py, progress, threads, |ticker| {
            let env = reference_env(&map, layout, None)?;
            ticker.start("brute force", pairs.len() as u64);
            let bf = brute_force_many(&brdf, &env, &pairs);
            ticker.add(pairs.len() as u64);
            Ok(bf.into_iter().flatten().collect::<Vec<f64>>())
        })?;
        arrays::to_numpy_f64(py, out, &[pairs.len(), 3])
    }

    /// Canonical BRDF spec (e.g. "phong:s=32").
    #[getter]
    fn brdf(&self) -> &str {
        &self.inner.brdf
    }
    /// The map's axis: "normal", "reflection" or "reflection-normal".
    #[getter]
    fn frame(&self) -> &'static str {
        self.inner.frame.name()
    }
    /// P_L, the lighting degree the map was built with.
    #[getter]
    fn lmax(&self) -> usize {
        self.inner.lmax
    }
    /// P_B, the view degree ((P_B+1)² coefficients per texel).
    #[getter]
    fn view_lmax(&self) -> usize {
        self.inner.view_lmax
    }
    /// Rows over α ∈ [0, π], both poles included (α_j = π j/(rows−1)).
    #[getter]
    fn rows(&self) -> usize {
        self.inner.rows
    }
    /// Columns over β ∈ [0, 2π) (β_k = 2π k/cols).
    #[getter]
    fn cols(&self) -> usize {
        self.inner.cols
    }
    /// Colour channels of the map (3 for RGB lighting).
    #[getter]
    fn channels(&self) -> usize {
        self.inner.channels
    }
    /// Mean radiance of the lighting per channel (L_00 / (2√π)).
    #[getter]
    fn mean_radiance(&self) -> Vec<f64> {
        self.inner.mean_radiance.clone()
    }
    /// The estimated relative RMS error the orders were chosen for (None for brute-force maps).
    #[getter]
    fn estimated_error(&self) -> Option<f64> {
        self.inner.estimated_error
    }
    /// Where the lighting came from (the input's path as given).
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }
    /// The coefficient maps, float32 (rows, cols, (P_B+1)**2, channels), read-only view.
    #[getter]
    fn data<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        texel_view(slf)
    }
    /// How shrm_build chose the orders, as a dict (lmax, view_lmax, size, estimated_error,
    /// truncation, interpolation, reliable, meets_target, and which orders were given), the
    /// numbers `shlight shrm build` prints; None for a loaded map.
    #[getter]
    fn build_info<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(b) = &self.build else { return Ok(None) };
        let d = PyDict::new(py);
        d.set_item("reference", b.reference)?;
        if let Some(c) = &b.choice {
            d.set_item("lmax", c.lmax)?;
            d.set_item("view_lmax", c.view_lmax)?;
            d.set_item("size", c.size)?;
            d.set_item("estimated_error", c.estimate.total())?;
            d.set_item("truncation", c.estimate.truncation)?;
            d.set_item("interpolation", c.estimate.interpolation)?;
            d.set_item("reliable", c.reliable)?;
            d.set_item("meets_target", c.meets_target)?;
        }
        d.set_item("lmax_given", b.given[0])?;
        d.set_item("view_lmax_given", b.given[1])?;
        d.set_item("size_given", b.given[2])?;
        Ok(Some(d))
    }
    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!("Shrm({}, frame {}, P_L {}, P_B {}, {}x{} texels, {} channel(s))", s.brdf, s.frame.name(), s.lmax, s.view_lmax, s.rows, s.cols, s.channels)
    }
}

/// What the lighting of a build is.
enum Input {
    Map(PathBuf),
    /// A coefficient file.
    File(PathBuf),
    Array(ShCoeffs),
}

/// shrm_build(light, brdf, *, lmax=None, view_lmax=None, size=None, rotation=None,
///            epsilon=0.02, max_mib=256.0, reference=False, reference_env=None,
///            reference_view_extra=6, layout=None, progress=None, threads=None)
/// --
///
/// Build an SH reflection map, as `shlight shrm build` (same names, defaults and checks).
///
/// light: an environment map path (.hdr, .exr, .pfm, .png, …; `layout` by name or from the
/// aspect ratio), a radiance coefficient .json path, or radiance coefficients (float64
/// ((lmax+1)**2, channels) or ((lmax+1)**2,)). brdf: a spec: lambert[:albedo=A],
/// phong:s=S[,cosine=1], blinn:s=S, ggx:alpha=A[,f0=F], beckmann:alpha=A[,f0=F],
/// table:file=PATH, each with an optional frame=normal|reflection|reflection-normal.
/// lmax (P_L), view_lmax (P_B) and size (grid steps N: N+1 rows in α, 2N columns in β) left as
/// None are chosen from the BRDF's coefficient decay and this lighting's spectrum so that the
/// estimated relative RMS error is at most `epsilon`, within `max_mib` MiB (a UserWarning says
/// when the target cannot be met); a map of explicit orders larger than `max_mib` is a
/// ValueError (unlike the CLI, which builds it). rotation: None, a 3x3 matrix, a Rotation or a spec string;
/// the environment turned by R (a light at d moves to R d). reference=True builds the same maps
/// by brute-force angular prefiltering of a map (slow; reference_env=N resamples it to a
/// lat-long 2N×N first). The GIL is released; Ctrl-C is honoured when the build returns.
/// Returns a Shrm (its build_info says what was chosen).
#[pyfunction]
#[pyo3(signature = (light, brdf, *, lmax=None, view_lmax=None, size=None, rotation=None, epsilon=0.02, max_mib=256.0, reference=false, reference_env=None, reference_view_extra=6, layout=None, progress=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn shrm_build(
    py: Python<'_>,
    light: &Bound<'_, PyAny>,
    brdf: &str,
    lmax: Option<usize>,
    view_lmax: Option<usize>,
    size: Option<usize>,
    rotation: Option<&Bound<'_, PyAny>>,
    epsilon: f64,
    max_mib: f64,
    reference: bool,
    reference_env: Option<usize>,
    reference_view_extra: usize,
    layout: Option<&str>,
    progress: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Shrm> {
    let brdf = Brdf::parse(brdf).map_err(|e| PyValueError::new_err(format!("brdf: {e}")))?;
    if !(epsilon > 0.0 && epsilon < 1.0) {
        return Err(PyValueError::new_err(format!("epsilon {epsilon} must lie in (0, 1)")));
    }
    if !(max_mib.is_finite() && max_mib > 0.0) {
        return Err(PyValueError::new_err(format!("max_mib {max_mib} must be a positive number")));
    }
    let (input, source) = if is_path(light) {
        let p: PathBuf = light.extract()?;
        let s = p.display().to_string();
        let is_json = p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"));
        (if is_json { Input::File(p) } else { Input::Map(p) }, s)
    } else {
        (Input::Array(crate::sh::coeffs_from(light, "light")?.0), String::new())
    };
    if reference && !matches!(input, Input::Map(_)) {
        return Err(PyValueError::new_err(format!(
            "{}: reference=True needs an environment map (brute force runs over its texels), not coefficients",
            if source.is_empty() { "light" } else { &source }
        )));
    }
    if reference_env.is_some() && !reference {
        return Err(PyValueError::new_err("reference_env is for reference=True"));
    }
    let rotation: Option<Mat3> = rotation_from(rotation, "rotation")?;
    if rotation.is_some() && reference {
        return Err(PyValueError::new_err("rotation is not supported with reference=True (rotate the map itself first)"));
    }
    if let Some(n) = size {
        if !(2..=4096).contains(&n) {
            return Err(PyValueError::new_err(format!("size {n} is out of range (2..=4096 grid steps)")));
        }
    }
    if let Some(l) = layout {
        l.parse::<Layout>().map_err(|e| PyValueError::new_err(format!("layout: {e}")))?;
    }
    let given = [lmax.is_some(), view_lmax.is_some(), size.is_some()];
    let (shrm, choice, warnings) = run_long(py, progress, threads, |ticker| {
        let mut warnings = Vec::new();
        let rotate = |c: ShCoeffs| -> Result<ShCoeffs> {
            match &rotation {
                Some(r) => Ok(ShRotation::from_matrix(c.lmax(), r)?.apply(&c)?),
                None => Ok(c),
            }
        };
        let proj = |m: &EnvMap, l: usize, path: &Path| -> Result<ShCoeffs> {
            ticker.start("projection", shlight_maps::project::progress_total(m) as u64);
            let tick = |n: usize| ticker.add(n as u64);
            project(m, &ProjectOptions { progress: Some(&tick), ..ProjectOptions::new(l) }).map_err(|e| err(format!("{}: {e}", path.display())))
        };
        let (map, light_probe, light_path) = match &input {
            Input::File(p) => {
                let f = read_coeffs_file(p)?;
                if f.quantity != "radiance" {
                    return Err(err(format!("{}: holds \"{}\", but a reflection map filters radiance", p.display(), f.quantity)));
                }
                (None, rotate(f.coeffs)?, Some(p.as_path()))
            }
            Input::Array(c) => (None, rotate(c.clone())?, None),
            Input::Map(p) => {
                let m = load_map(p, layout)?;
                let c = proj(&m, SPECTRUM_LMAX, p)?;
                (Some((m, p)), rotate(c)?, Some(p.as_path()))
            }
        };
        let spectrum = Spectrum::of(&light_probe);
        let choice = choose_orders(&brdf, epsilon, lmax, view_lmax, size, &spectrum, (max_mib * 1024.0 * 1024.0) as u64)
            .map_err(|e| err(format!("{}: {e}", brdf.canonical())))?;
        // Explicit orders are held to max_mib too (the CLI does not check them; an oversized
        // map would exhaust memory and abort the interpreter).
        let bytes = map_bytes(choice.view_lmax, choice.size);
        if bytes as f64 > max_mib * 1024.0 * 1024.0 {
            return Err(err(format!(
                "a map of P_B = {} on a {}×{} grid needs {:.1} MiB, more than max_mib {max_mib} (raise max_mib to build it)",
                choice.view_lmax,
                choice.size + 1,
                2 * choice.size,
                bytes as f64 / (1024.0 * 1024.0)
            )));
        }
        if !choice.meets_target && !given.iter().any(|g| *g) {
            warnings.push(format!(
                "shrm: the estimate {:.4} does not meet epsilon {epsilon} within the limits (P_B ≤ 16, P_L ≤ 160, max_mib {max_mib}); this is the smallest map within 10% of the smallest estimate that fits",
                choice.estimate.total()
            ));
        }
        ticker.start("build", 1);
        let mut shrm = if reference {
            let (m, p) = map.as_ref().expect("checked: a map");
            let env_map = match reference_env {
                Some(n) => resample(m, Layout::LatLong, 2 * n, n, 4).map_err(|e| err(format!("{}: {e}", p.display())))?,
                None => m.clone(),
            };
            let env = Environment::from_envmap(&env_map);
            reference_maps(&brdf, &env, choice.view_lmax, choice.size, reference_view_extra)?
        } else {
            let light = if choice.lmax > light_probe.lmax() {
                match &map {
                    Some((m, p)) => rotate(proj(m, choice.lmax, p)?)?,
                    None => {
                        warnings.push(format!(
                            "shrm: {} has lmax {}, so bands {}..={} of the lighting are zero",
                            light_path.map(|p| p.display().to_string()).unwrap_or_else(|| "light".into()),
                            light_probe.lmax(),
                            light_probe.lmax() + 1,
                            choice.lmax
                        ));
                        light_probe.clone()
                    }
                }
            } else {
                light_probe.with_lmax(choice.lmax)?
            };
            let co = coefficients(&brdf, choice.lmax, choice.view_lmax)?;
            build(&light, &brdf, &co, choice.lmax, choice.view_lmax, choice.size)?
        };
        ticker.add(1);
        shrm.source = source.clone();
        if !reference {
            shrm.estimated_error = Some(choice.estimate.total());
            shrm.lmax = choice.lmax;
        }
        Ok((shrm, choice, warnings))
    })?;
    for w in warnings {
        let msg = CString::new(w).unwrap_or_default();
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &msg, 1)?;
    }
    Ok(Shrm { inner: shrm, build: Some(BuildInfo { choice: Some(choice), given, reference }) })
}

/// shrm_eval(shrm, normals, views, *, threads=None)
/// --
///
/// Exit radiance of a reflection map (a Shrm or a .shrm path) at (normal, view) pairs, as
/// `shlight shrm eval`: normals and views float32 or float64 (N, 3), C-contiguous, world frame,
/// views toward the eye, both normalized here. Returns float32 (N, channels). See Shrm.eval.
#[pyfunction]
#[pyo3(signature = (shrm, normals, views, *, threads=None))]
fn shrm_eval<'py>(py: Python<'py>, shrm: &Bound<'py, PyAny>, normals: &Bound<'py, PyAny>, views: &Bound<'py, PyAny>, threads: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
    let s = shrm_from(shrm)?;
    s.get().eval(py, normals, views, threads)
}

/// A Shrm object, or one loaded from a path.
pub fn shrm_from<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, Shrm>> {
    if let Ok(s) = obj.cast::<Shrm>() {
        return Ok(s.clone());
    }
    if is_path(obj) {
        let s = Shrm::load(obj.py(), obj.extract()?)?;
        return Bound::new(obj.py(), s);
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!("shrm: expected a Shrm or the path of a .shrm file, got a {}", arrays::describe(obj))))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Shrm>()?;
    m.add_function(wrap_pyfunction!(shrm_build, m)?)?;
    m.add_function(wrap_pyfunction!(shrm_eval, m)?)?;
    Ok(())
}
