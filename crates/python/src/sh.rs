//! The SH math core: basis, rotation (with a reusable rotation object and the CLI's rotation
//! specs), windows, dering, irradiance, analytic lights, products.
//!
//! Coefficients are float64 arrays of shape `((lmax+1)², channels)` in index order
//! `i = l(l+1)+m` (or `((lmax+1)²,)` for one channel), as `ShCoeffs` stores them.
use crate::arrays::{self, Floats};
use crate::call::{run_here, run_short};
use crate::errors::{value_error, Error};
use numpy::prelude::*;
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyString};
use shlight_sh::irradiance::{eval_quadratic as eval_quadratic_form, irradiance_coeffs, quadratic_form};
use shlight_sh::lights::{Light, WORLD_UP};
use shlight_sh::rotation::{Mat3, ShRotation};
use shlight_sh::window::{Window, WindowFamily, WindowSpec};
use shlight_sh::{num_coeffs, ShCoeffs, MAX_LMAX};

/// Below this many output values, `basis` keeps the GIL (releasing it costs more).
const DETACH_MIN_VALUES: usize = 1 << 14;

fn check_lmax(lmax: usize, max: usize) -> PyResult<()> {
    if lmax > max {
        return Err(PyValueError::new_err(format!("lmax {lmax} is out of range (supported: 0..={max})")));
    }
    Ok(())
}

/// Coefficients from a Python array of shape `(n,)` or `(n, channels)`; returns them and
/// whether the input was one-dimensional.
pub fn coeffs_from(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(ShCoeffs, bool)> {
    let (v, shape) = arrays::small_f64(obj, name)?;
    let (n, channels, one_d) = match shape.as_slice() {
        [n] => (*n, 1, true),
        [n, c] => (*n, *c, false),
        _ => return Err(PyValueError::new_err(format!("{name}: expected shape ((lmax+1)**2,) or ((lmax+1)**2, channels), got {}", arrays::describe(obj)))),
    };
    let lmax = ((n as f64).sqrt().round() as usize).max(1) - 1;
    if n == 0 || (lmax + 1) * (lmax + 1) != n {
        return Err(PyValueError::new_err(format!("{name}: {n} coefficients is not (lmax+1)**2 for any lmax")));
    }
    if lmax > MAX_LMAX {
        return Err(PyValueError::new_err(format!("{name}: lmax {lmax} is out of range (supported: 0..={MAX_LMAX})")));
    }
    if channels == 0 {
        return Err(PyValueError::new_err(format!("{name}: zero channels")));
    }
    arrays::check_finite(name, &v, channels)?;
    Ok((ShCoeffs::from_vec(lmax, channels, v).map_err(value_error)?, one_d))
}

/// Coefficients to numpy, one-dimensional when `one_d` and there is one channel.
pub fn coeffs_to<'py>(py: Python<'py>, c: ShCoeffs, one_d: bool) -> PyResult<Bound<'py, PyAny>> {
    let (n, ch) = (c.num_coeffs(), c.channels());
    if one_d && ch == 1 {
        arrays::to_numpy_f64(py, c.into_vec(), &[n])
    } else {
        arrays::to_numpy_f64(py, c.into_vec(), &[n, ch])
    }
}

/// A 3×3 rotation matrix from an array-like (checked orthonormal with determinant +1).
pub fn matrix_from(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Mat3> {
    let (v, shape) = arrays::small_f64(obj, name)?;
    if shape != [3, 3] {
        return Err(PyValueError::new_err(format!("{name}: expected a 3x3 matrix, got {}", arrays::describe(obj))));
    }
    let m = [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]];
    shlight_sh::rotation::check_rotation(&m).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    Ok(m)
}

/// `N` finite numbers from a sequence or array of shape `(N,)`.
fn vec_n<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; N]> {
    let (v, shape) = arrays::small_f64(obj, name)?;
    if shape != [N] {
        return Err(PyValueError::new_err(format!("{name}: expected {N} numbers (shape ({N},)), got {}", arrays::describe(obj))));
    }
    arrays::check_finite(name, &v, N)?;
    Ok(std::array::from_fn(|k| v[k]))
}

/// A finite number.
fn finite(v: f64, name: &str) -> PyResult<f64> {
    if !v.is_finite() {
        return Err(PyValueError::new_err(format!("{name} must be finite, got {v}")));
    }
    Ok(v)
}

/// A colour: one number (one channel, `scalar` true) or a 1-D sequence of one value per channel.
fn colour_from(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<f64>, bool)> {
    // numpy.asarray makes a number one-dimensional, so numbers (and 0-d arrays) are told first.
    let is_array = obj.cast::<numpy::PyUntypedArray>().map(|a| a.ndim() > 0).unwrap_or(false);
    if !is_array {
        if let Ok(v) = obj.extract::<f64>() {
            arrays::check_finite(name, &[v], 1)?;
            return Ok((vec![v], true));
        }
    }
    let (v, shape) = arrays::small_f64(obj, name)?;
    match shape.len() {
        0 => {}
        1 if !v.is_empty() => {}
        _ => {
            return Err(PyValueError::new_err(format!(
                "{name}: expected a number or one value per channel (shape (channels,)), got {}",
                arrays::describe(obj)
            )))
        }
    }
    arrays::check_finite(name, &v, v.len())?;
    Ok((v, shape.is_empty()))
}

/// A rotation given as a 3x3 matrix (array-like) or as a spec string ("axis-angle:0,1,0,90", ...).
pub fn rotation_from(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Mat3> {
    if let Ok(s) = obj.cast::<PyString>() {
        return shlight_sh::rotation::parse_spec(&s.to_cow()?).map_err(value_error);
    }
    if let Ok(r) = obj.cast::<Rotation>() {
        return Ok(r.get().matrix);
    }
    matrix_from(obj, name)
}

fn matrix_to_numpy<'py>(py: Python<'py>, m: &Mat3) -> PyResult<Bound<'py, PyAny>> {
    arrays::to_numpy_f64(py, m.iter().flatten().copied().collect(), &[3, 3])
}

fn parse_window(spec: &str) -> PyResult<WindowSpec> {
    spec.parse::<WindowSpec>().map_err(value_error)
}

/// Apply a window spec as `shlight project --window`/`reconstruct --window` do; returns the
/// windowed coefficients and the window applied (a default resolved for the lmax, or the one
/// deringing chose). Deringing (milliseconds) runs with the GIL released.
pub fn apply_window(py: Python<'_>, c: ShCoeffs, spec: &str) -> PyResult<(ShCoeffs, Window)> {
    let ws = parse_window(spec)?;
    let run = || ws.apply(&c).map_err(|e| Error(value_error(format!("window {ws}: {e}"))));
    let w = if matches!(ws, WindowSpec::Dering(_)) { run_short(py, None, run)? } else { run_here(run)? };
    Ok((w.coeffs, w.window))
}

/// The real SH basis y_lm at unit directions: orthonormal, without the Condon-Shortley phase
/// (y_1,-1 = +0.488603 y, y_1,0 = 0.488603 z, y_1,1 = +0.488603 x), flat index i = l*(l+1)+m,
/// z the polar axis (docs/conventions.md).
///
/// dirs: float32 or float64 array of shape (N, 3), C-contiguous (never copied or converted),
/// unit vectors (x, y, z) in shlight's right-handed, +y-up frame. Every direction is checked,
/// in the same parallel pass that evaluates it (no extra pass over memory): a NaN or infinite
/// component, or a length off 1 by more than the tolerance | |d|**2 - 1 | <= 1e-3 (|d| within
/// about 5e-4 of 1, computed in the array's precision), raises ValueError naming the first bad
/// row; normalize first (d / numpy.linalg.norm(d, axis=1, keepdims=True)).
/// lmax: highest degree, 0..=MAX_LMAX (256).
/// out: optional caller-owned C-contiguous array of shape (N, (lmax+1)**2) and the dtype of
/// dirs, written in place and returned (no allocation; after an error its content is
/// unspecified).
/// threads: None (rayon's pool: all cores, see default_threads()) or a number of threads.
///
/// Returns an array of shape (N, (lmax+1)**2) in the dtype of dirs: row k holds y_i(dirs[k]).
/// Float32 is computed in float32 (max abs. error ~1.6e-5 at lmax 24), float64 in float64
/// (~6e-14). The GIL is released except for tiny batches. Outputs larger than a quarter of the
/// last-level cache are written with non-temporal stores. Raises TypeError for a wrong dtype,
/// ValueError for a wrong shape, non-contiguous arrays, bad directions or lmax.
#[pyfunction]
#[pyo3(signature = (dirs, lmax, out=None, threads=None))]
fn basis<'py>(py: Python<'py>, dirs: &Bound<'py, PyAny>, lmax: usize, out: Option<&Bound<'py, PyAny>>, threads: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax, MAX_LMAX)?;
    let d = arrays::floats(dirs, "dirs", &[None, Some(3)])?;
    let nd = d.shape()[0];
    let n = num_coeffs(lmax);
    let nvalues = nd.checked_mul(n).filter(|&v| v <= isize::MAX as usize / 8).ok_or_else(|| PyValueError::new_err(format!("basis: {nd} directions x {n} values is too large")))?;
    macro_rules! eval {
        ($T:ty, $a:expr, $dtype:expr) => {{
            let out_arr: Bound<'py, PyArrayDyn<$T>> = match out {
                Some(o) => {
                    let arr = o.cast::<PyArrayDyn<$T>>().map_err(|_| {
                        PyTypeError::new_err(format!("out: expected a {} array like dirs, got a {}", $dtype, arrays::describe(o)))
                    })?;
                    if arr.shape() != [nd, n] {
                        return Err(PyValueError::new_err(format!("out: expected shape ({nd}, {n}), got {}", arrays::describe(o))));
                    }
                    if !arr.is_c_contiguous() {
                        return Err(PyValueError::new_err(format!("out: the array must be C-contiguous, got a {}", arrays::describe(o))));
                    }
                    arr.clone()
                }
                // SAFETY: every element is written below before the array is returned (on an
                // error the array is dropped unreturned).
                None => unsafe { PyArrayDyn::<$T>::new(py, numpy::IxDyn(&[nd, n]), false) },
            };
            {
                let src = $a.as_slice().map_err(value_error)?;
                let mut w = out_arr.try_readwrite().map_err(|e| PyValueError::new_err(format!("out: {e}")))?;
                let dst = w.as_slice_mut().map_err(value_error)?;
                let dirs3 = arrays::triples(src);
                // A new array's pages are fresh: ordinary stores (see eval_basis_batch_checked_fresh).
                let fresh = out.is_none();
                let eval = || {
                    let r = if fresh {
                        shlight_sh::basis::eval_basis_batch_checked_fresh(lmax, dirs3, dst)
                    } else {
                        shlight_sh::basis::eval_basis_batch_checked(lmax, dirs3, dst)
                    };
                    r.map_err(|e| Error(PyValueError::new_err(format!("dirs: {e}"))))
                };
                if nvalues < DETACH_MIN_VALUES && threads.is_none() {
                    run_here(eval)?;
                } else {
                    run_short(py, threads, eval)?;
                }
            }
            Ok(out_arr.into_any())
        }};
    }
    match &d {
        Floats::F32(a) => eval!(f32, a, "float32"),
        Floats::F64(a) => eval!(f64, a, "float64"),
    }
}

/// A reusable SH rotation: the block-diagonal matrix D(R) turning the coefficients of f into
/// those of g(s) = f(R^T s), the environment turned by R (a light at direction d moves to R d).
///
/// rotation: a 3x3 rotation matrix (array-like, row-major, acting on column vectors: d' = R d;
/// checked orthonormal to 1e-6 with determinant +1), a rotation spec string as the CLI's
/// --rotate takes it ("axis-angle:ax,ay,az,DEG", "euler-zyz:A,B,C" in degrees with
/// R = Rz(A) Ry(B) Rz(C), "quaternion:w,x,y,z", "matrix:m00,...,m22"; see rotation_matrix),
/// or another Rotation (its matrix). lmax: the highest degree covered, 0..=256.
///
/// Built once (O(lmax^3); Ivanic-Ruedenberg up to lmax 40, Wigner-d above), applied many times
/// with apply(). Immutable and picklable (rebuilt from its matrix: the same bits).
#[pyclass(module = "shlight._shlight", frozen)]
pub struct Rotation {
    inner: ShRotation,
    matrix: Mat3,
}

#[pymethods]
impl Rotation {
    #[new]
    fn new(rotation: &Bound<'_, PyAny>, lmax: usize) -> PyResult<Self> {
        check_lmax(lmax, MAX_LMAX)?;
        let m = rotation_from(rotation, "rotation")?;
        Ok(Rotation { inner: run_here(|| Ok(ShRotation::from_matrix(lmax, &m)?))?, matrix: m })
    }

    /// The highest degree the rotation covers.
    #[getter]
    fn lmax(&self) -> usize {
        self.inner.lmax()
    }

    /// The 3x3 matrix R (float64, row-major, acting on column vectors: d' = R d).
    #[getter]
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        matrix_to_numpy(py, &self.matrix)
    }

    /// The (2l+1)x(2l+1) block D^l of band l (float64, row-major, rows and columns m = -l..l):
    /// g_lm = sum_n D^l[m+l, n+l] f_ln. Orthogonal. l at most lmax.
    fn band<'py>(&self, py: Python<'py>, l: usize) -> PyResult<Bound<'py, PyAny>> {
        check_lmax(l, self.inner.lmax())?;
        arrays::to_numpy_f64(py, self.inner.band(l).to_vec(), &[2 * l + 1, 2 * l + 1])
    }

    /// The inverse rotation (R^T; every band transposed), same lmax.
    fn inverse(&self) -> Rotation {
        let m = self.matrix;
        Rotation { inner: self.inner.inverse(), matrix: [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]] }
    }

    /// The rotated coefficients: float64 of the same shape as coeffs, ((lmax+1)**2,) or
    /// ((lmax+1)**2, channels), whose lmax is at most the rotation's. coeffs is read through
    /// numpy.asarray (one copy); NaN/inf raise ValueError. The same bits as rotate() and as
    /// `shlight rotate`.
    fn apply<'py>(&self, py: Python<'py>, coeffs: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
        if c.lmax() > self.inner.lmax() {
            return Err(PyValueError::new_err(format!("coeffs: lmax {} is above the rotation's lmax {}", c.lmax(), self.inner.lmax())));
        }
        let r = run_here(|| Ok(self.inner.apply(&c)?))?;
        coeffs_to(py, r, one_d)
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>, usize))> {
        let py = slf.py();
        let r = slf.get();
        Ok((py.get_type::<Rotation>().into_any(), (matrix_to_numpy(py, &r.matrix)?, r.inner.lmax())))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let mut rows = Vec::with_capacity(3);
        for row in &self.matrix {
            let mut vals = Vec::with_capacity(3);
            for v in row {
                vals.push(PyFloat::new(py, *v).repr()?.to_cow()?.into_owned());
            }
            rows.push(format!("[{}]", vals.join(", ")));
        }
        Ok(format!("Rotation([{}], lmax={})", rows.join(", "), self.inner.lmax()))
    }
}

/// Rotate SH coefficients: the result describes g(s) = f(R^T s), the environment turned by R
/// (a light at direction d moves to R d), as `shlight rotate` (bit for bit).
///
/// coeffs: float64-convertible array of shape ((lmax+1)**2,) or ((lmax+1)**2, channels), read
/// through numpy.asarray (one copy); NaN/inf raise ValueError. rotation: a 3x3 matrix, a spec
/// string ("axis-angle:0,1,0,90", "euler-zyz:A,B,C", "quaternion:w,x,y,z", "matrix:..."; see
/// rotation_matrix) or a Rotation (applied as is; its lmax must cover coeffs'). Returns float64
/// of coeffs' shape. For many coefficient sets under one rotation, build a Rotation once.
#[pyfunction]
fn rotate<'py>(py: Python<'py>, coeffs: &Bound<'py, PyAny>, rotation: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    if let Ok(r) = rotation.cast::<Rotation>() {
        return r.get().apply(py, coeffs);
    }
    let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
    let m = rotation_from(rotation, "rotation")?;
    let r = run_here(|| Ok(ShRotation::from_matrix(c.lmax(), &m)?.apply(&c)?))?;
    coeffs_to(py, r, one_d)
}

/// The 3x3 rotation matrix (float64, row-major, acting on column vectors) of a rotation spec,
/// the grammar of the CLI's --rotate, with its messages:
///
/// * "axis-angle:ax,ay,az,DEG" (or "axis:"): DEG degrees about the axis (normalized), right-hand
///   rule;
/// * "euler-zyz:A,B,C" (or "zyz:"): degrees, R = Rz(A) Ry(B) Rz(C) (C about z acts first);
/// * "quaternion:w,x,y,z" (or "quat:"): scalar part first, normalized;
/// * "matrix:m00,m01,...,m22": row-major, checked orthonormal (1e-6) with determinant +1.
///
/// The rotation turns the environment: a light at direction d moves to R d. Raises ValueError
/// for a bad spec (the message names it).
#[pyfunction]
fn rotation_matrix<'py>(py: Python<'py>, spec: &str) -> PyResult<Bound<'py, PyAny>> {
    let m = shlight_sh::rotation::parse_spec(spec).map_err(value_error)?;
    matrix_to_numpy(py, &m)
}

/// The rotation by `degrees` about `axis` (3 numbers, normalized here; zero or non-finite is a
/// ValueError), counter-clockwise when the axis points at the viewer (right-hand rule), as
/// "axis-angle:ax,ay,az,DEG". Returns a 3x3 float64 matrix acting on column vectors.
#[pyfunction]
fn axis_angle_matrix<'py>(py: Python<'py>, axis: &Bound<'py, PyAny>, degrees: f64) -> PyResult<Bound<'py, PyAny>> {
    let a = vec_n::<3>(axis, "axis")?;
    let m = shlight_sh::rotation::matrix_from_axis_angle(a, finite(degrees, "degrees")?.to_radians()).map_err(value_error)?;
    matrix_to_numpy(py, &m)
}

/// R = Rz(a) Ry(b) Rz(c), angles in degrees, each right-handed about the fixed axis (applied to
/// a vector, c about z acts first, then b about y, then a about z), as "euler-zyz:A,B,C".
/// Returns a 3x3 float64 matrix acting on column vectors.
#[pyfunction]
fn euler_zyz_matrix<'py>(py: Python<'py>, a: f64, b: f64, c: f64) -> PyResult<Bound<'py, PyAny>> {
    let (a, b, c) = (finite(a, "a")?, finite(b, "b")?, finite(c, "c")?);
    matrix_to_numpy(py, &shlight_sh::rotation::matrix_from_euler_zyz(a.to_radians(), b.to_radians(), c.to_radians()))
}

/// The rotation v -> q v q* of the quaternion q = (w, x, y, z) (scalar part first; normalized
/// here, so q and -q, and any non-zero multiple, give the same matrix), as
/// "quaternion:w,x,y,z". Zero or non-finite q is a ValueError. Returns a 3x3 float64 matrix.
#[pyfunction]
fn quaternion_matrix<'py>(py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let q = vec_n::<4>(q, "q")?;
    let m = shlight_sh::rotation::matrix_from_quaternion(q).map_err(value_error)?;
    matrix_to_numpy(py, &m)
}

/// Window coefficients against ringing, as the CLI's --window SPEC (shlight project/reconstruct):
/// band l is multiplied by h_l (h_0 = 1, the mean is kept); windows are zonal, so they commute
/// with rotation. spec (case-insensitive):
///
/// * "none";
/// * "hanning[:w=W]": h_l = (1 + cos(pi l / W))/2 for l < W, else 0;
/// * "lanczos[:w=W]": h_l = sinc(pi l / W) for l < W, else 0;
/// * "sinc4[:w=W]": h_l = sinc(pi l / W)**4 for l < W, else 0 (Filament);
/// * "gaussian[:t=T]": h_l = exp(-T l (l+1)) (heat kernel);
/// * "laplacian[:lambda=L]": h_l = 1 / (1 + L l**2 (l+1)**2) (Sloan's deringing window);
/// * "dering" or "dering:family=F": the least smoothing window of family F (default laplacian,
///   as the CLI) whose reconstruction is non-negative over the whole sphere (see dering()).
///
/// A bare family name uses its default for the coefficients' lmax (W = lmax+1; gaussian and
/// laplacian damp band lmax as much as that Hanning does). coeffs: ((lmax+1)**2,) or
/// ((lmax+1)**2, channels). Returns the windowed coefficients, float64, coeffs' shape; the same
/// bits as the CLI. Bad specs raise ValueError with the CLI's message.
#[pyfunction]
fn window<'py>(py: Python<'py>, coeffs: &Bound<'py, PyAny>, spec: &str) -> PyResult<Bound<'py, PyAny>> {
    let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
    let (w, _) = apply_window(py, c, spec)?;
    coeffs_to(py, w, one_d)
}

/// The per-band factors h_0..h_lmax (float64, shape (lmax+1,)) of a window spec at degree lmax
/// (see window(); a bare family name resolves to its default for this lmax). A "dering" spec
/// depends on the coefficients and raises ValueError: use dering(), whose report gives them.
#[pyfunction]
fn window_factors<'py>(py: Python<'py>, spec: &str, lmax: usize) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax, MAX_LMAX)?;
    let w = match parse_window(spec)? {
        WindowSpec::Fixed(w) => w,
        WindowSpec::Default(f) => f.default_window(lmax),
        WindowSpec::Dering(_) => {
            return Err(PyValueError::new_err(format!(
                "window \"{spec}\": deringing chooses its window from the coefficients; call dering(coeffs) and read its report's \"factors\""
            )))
        }
    };
    arrays::to_numpy_f64(py, w.factors(lmax), &[lmax + 1])
}

/// Automatic deringing: the least smoothing window of `family` (hanning, lanczos, sinc4,
/// gaussian or laplacian; default laplacian, Sloan's, as the CLI's bare "dering") whose
/// reconstruction is non-negative over the whole sphere, one window for every channel (colours
/// keep their balance). Input that is already non-negative comes back unchanged (window "none").
///
/// Returns (coeffs, report): the windowed coefficients (float64, coeffs' shape) and a dict with
/// "window" (the spec string of the window applied, e.g. "laplacian:lambda=0.00123", which
/// window() accepts), "factors" (h_0..h_lmax), "min_before" and "min_after" (each channel's
/// minimum over the sphere). The same result as --window dering:family=F. Errors (ValueError):
/// a channel with a negative mean (no window changes the mean), or a zero-mean channel that
/// varies with a family that never removes bands (gaussian, laplacian). Milliseconds at lmax 16;
/// the GIL is released.
#[pyfunction]
#[pyo3(signature = (coeffs, family="laplacian"))]
fn dering<'py>(py: Python<'py>, coeffs: &Bound<'py, PyAny>, family: &str) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyDict>)> {
    let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
    let fam: WindowFamily = family.parse().map_err(value_error)?;
    let lmax = c.lmax();
    let (out, rep) = run_short(py, None, || Ok(shlight_sh::window::dering(&c, fam)?))?;
    let d = PyDict::new(py);
    d.set_item("window", rep.window.to_string())?;
    d.set_item("factors", arrays::to_numpy_f64(py, rep.window.factors(lmax), &[lmax + 1])?)?;
    d.set_item("min_before", rep.min_before)?;
    d.set_item("min_after", rep.min_after)?;
    Ok((coeffs_to(py, out, one_d)?, d))
}

/// Irradiance coefficients E_lm = A_l L_lm (Ramamoorthi & Hanrahan 2001) of radiance
/// coefficients L: E(n) = integral of L(w) max(n.w, 0) dw over the sphere, in the radiance's
/// unit times sr (W m^-2 for W m^-2 sr^-1); A_l = pi, 2pi/3, pi/4, 0, -pi/24, 0, pi/64, ...
/// Diffuse exit radiance is albedo * E / pi.
///
/// radiance: ((lmax_L+1)**2,) or ((lmax_L+1)**2, channels); lmax: the degree of the result
/// (2 is the 9-term approximation; the radiance is cut or zero-extended to it). Returns float64
/// of shape ((lmax+1)**2,) or ((lmax+1)**2, channels): the numbers `shlight irradiance COEFFS
/// --lmax L` writes.
#[pyfunction]
#[pyo3(signature = (radiance, lmax=2))]
fn irradiance<'py>(py: Python<'py>, radiance: &Bound<'py, PyAny>, lmax: usize) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax, MAX_LMAX)?;
    let (c, one_d) = coeffs_from(radiance, "radiance")?;
    let e = run_here(|| Ok(irradiance_coeffs(&c, lmax)?))?;
    coeffs_to(py, e, one_d)
}

/// R&H 2001 eq. 12: one symmetric 4x4 matrix M per channel with E(n) = n^T M n, n = (x, y, z, 1)
/// for a unit normal (x, y, z), from bands 0..2 of the irradiance of the radiance coefficients
/// (missing bands count as zero; higher bands are ignored). Returns float64 of shape
/// (channels, 4, 4) (channels = 1 for one-dimensional radiance), row-major: the "matrices" of
/// the "quadratic_form" that `shlight irradiance` writes. Evaluate with eval_quadratic.
#[pyfunction]
fn irradiance_quadratic_form<'py>(py: Python<'py>, radiance: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let (c, _) = coeffs_from(radiance, "radiance")?;
    let ms = run_here(|| Ok(quadratic_form(&c)))?;
    let k = ms.len();
    arrays::to_numpy_f64(py, ms.iter().flatten().flatten().copied().collect(), &[k, 4, 4])
}

/// Evaluate irradiance quadratic forms: E = n^T M n with n = (x, y, z, 1). matrices: (4, 4) or
/// (channels, 4, 4) (as irradiance_quadratic_form returns; symmetric, the upper triangle is
/// read); dirs: unit normals, float64 array of shape (N, 3) or one normal of shape (3,) (read
/// through numpy.asarray). Returns float64 of shape (N, channels), or (N,) for one (4, 4)
/// matrix (one normal: (channels,) or a float).
#[pyfunction]
fn eval_quadratic<'py>(py: Python<'py>, matrices: &Bound<'py, PyAny>, dirs: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let (mv, ms) = arrays::small_f64(matrices, "matrices")?;
    let (k, one_m) = match ms.as_slice() {
        [4, 4] => (1, true),
        [k, 4, 4] if *k > 0 => (*k, false),
        _ => return Err(PyValueError::new_err(format!("matrices: expected shape (4, 4) or (channels, 4, 4), got {}", arrays::describe(matrices)))),
    };
    arrays::check_finite("matrices", &mv, 16)?;
    let (dv, ds) = arrays::small_f64(dirs, "dirs")?;
    let (nd, one_d) = match ds.as_slice() {
        [3] => (1, true),
        [n, 3] => (*n, false),
        _ => return Err(PyValueError::new_err(format!("dirs: expected shape (N, 3) or (3,), got {}", arrays::describe(dirs)))),
    };
    arrays::check_finite("dirs", &dv, 3)?;
    let mats: Vec<[[f64; 4]; 4]> = mv.chunks_exact(16).map(|m| std::array::from_fn(|r| std::array::from_fn(|c| m[4 * r + c]))).collect();
    let dirs3 = arrays::triples(&dv);
    let out: Vec<f64> = dirs3.iter().flat_map(|d| mats.iter().map(move |m| eval_quadratic_form(m, *d))).collect();
    match (one_d, one_m) {
        (true, true) => Ok(PyFloat::new(py, out[0]).into_any()),
        (true, false) => arrays::to_numpy_f64(py, out, &[k]),
        (false, true) => arrays::to_numpy_f64(py, out, &[nd]),
        (false, false) => arrays::to_numpy_f64(py, out, &[nd, k]),
    }
}

/// Coefficients of one light at `lmax`; one-dimensional when every colour given was a number.
fn light_coeffs<'py>(py: Python<'py>, light: Light, lmax: usize, scalar: bool) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax, MAX_LMAX)?;
    let c = run_here(|| Ok(light.to_coeffs(lmax)?))?;
    coeffs_to(py, c, scalar)
}

/// A directional light (a delta toward `direction`, 3 numbers, normalized here) in SH, as
/// `shlight light add --directional x,y,z,C`: c_i = E y_i(d), exactly projected at any lmax.
/// color: the irradiance E (W m^-2, or your unit) that the light gives a surface facing it, one
/// number (one channel) or one value per channel. The coefficients are radiance, like a
/// projected map, so irradiance() turns them into irradiance (then E(n) = E max(n.d, 0) up to
/// the truncation of the clamped cosine). Returns float64 ((lmax+1)**2,) for a number, else
/// ((lmax+1)**2, channels); add several lights (and map coefficients) with +.
#[pyfunction]
fn directional_light<'py>(py: Python<'py>, direction: &Bound<'py, PyAny>, color: &Bound<'py, PyAny>, lmax: usize) -> PyResult<Bound<'py, PyAny>> {
    let dir = vec_n::<3>(direction, "direction")?;
    let (c, scalar) = colour_from(color, "color")?;
    light_coeffs(py, Light::Directional { dir, irradiance: c }, lmax, scalar)
}

/// A cone light, as `shlight light add --cone x,y,z,INNER,OUTER,C`: radiance `color` within
/// `inner` degrees of `direction` (normalized), falling to 0 at `outer` degrees along a
/// smoothstep in cos(theta) (inner == outer: a hard-edged cone); 0 <= inner <= outer <= 180,
/// outer > 0. color: radiance, a number or one value per channel. Returns float64 radiance
/// coefficients ((lmax+1)**2,) or ((lmax+1)**2, channels).
#[pyfunction]
fn cone_light<'py>(py: Python<'py>, direction: &Bound<'py, PyAny>, inner: f64, outer: f64, color: &Bound<'py, PyAny>, lmax: usize) -> PyResult<Bound<'py, PyAny>> {
    let dir = vec_n::<3>(direction, "direction")?;
    let (c, scalar) = colour_from(color, "color")?;
    light_coeffs(py, Light::Cone { dir, inner: inner.to_radians(), outer: outer.to_radians(), radiance: c }, lmax, scalar)
}

/// A spherical light, as `shlight light add --sphere px,py,pz,R,C`: a sphere of radius `radius`
/// centred at `position` (3 numbers, |position| > radius > 0) with surface radiance `color`,
/// seen from the origin as a disk of angular radius asin(radius/|position|). color: a number or
/// one value per channel. Returns float64 radiance coefficients ((lmax+1)**2,) or
/// ((lmax+1)**2, channels).
#[pyfunction]
fn sphere_light<'py>(py: Python<'py>, position: &Bound<'py, PyAny>, radius: f64, color: &Bound<'py, PyAny>, lmax: usize) -> PyResult<Bound<'py, PyAny>> {
    let pos = vec_n::<3>(position, "position")?;
    let (c, scalar) = colour_from(color, "color")?;
    light_coeffs(py, Light::Spherical { pos, radius, radiance: c }, lmax, scalar)
}

/// A hemisphere light, as `shlight light add --hemisphere [ux,uy,uz,]SKY,GROUND`: radiance `sky`
/// where w.up > 0 and `ground` below (up: the world's +y by default, normalized here). With
/// linear=True, DirectXMath's hemisphere light (--hemisphere-linear): linear in cos(theta) from
/// ground at -up to sky at +up. sky, ground: radiance, each a number or one value per channel
/// (a number is repeated for every channel of the other). Returns float64 radiance coefficients
/// ((lmax+1)**2,) when both are numbers, else ((lmax+1)**2, channels).
#[pyfunction]
#[pyo3(signature = (sky, ground, lmax, up=None, linear=false))]
fn hemisphere_light<'py>(py: Python<'py>, sky: &Bound<'py, PyAny>, ground: &Bound<'py, PyAny>, lmax: usize, up: Option<&Bound<'py, PyAny>>, linear: bool) -> PyResult<Bound<'py, PyAny>> {
    let up = match up {
        Some(u) => vec_n::<3>(u, "up")?,
        None => WORLD_UP,
    };
    let (mut s, s1) = colour_from(sky, "sky")?;
    let (mut g, g1) = colour_from(ground, "ground")?;
    let channels = s.len().max(g.len());
    for (v, name) in [(&mut s, "sky"), (&mut g, "ground")] {
        if v.len() == 1 {
            *v = vec![v[0]; channels];
        } else if v.len() != channels {
            return Err(PyValueError::new_err(format!("{name}: expected 1 or {channels} values (one per channel), got {}", v.len())));
        }
    }
    let l = if linear { Light::HemisphereLinear { up, sky: s, ground: g } } else { Light::Hemisphere { up, sky: s, ground: g } };
    light_coeffs(py, l, lmax, s1 && g1)
}

/// The pointwise product of two SH functions projected onto degree lmax, per channel:
/// (f g)_k = sum_ij G_ijk a_i b_j with the Gaunt coefficients G_ijk = integral y_i y_j y_k.
/// Exact to rounding; with lmax >= lmax_a + lmax_b it is the whole product, otherwise its
/// least-squares truncation. lmax: None for max(lmax_a, lmax_b) (the truncated product PRT
/// uses); every degree at most 32. Channels must be equal, or one side has one channel (a
/// ((n,) array, or (n, 1)) and multiplies every channel of the other. Returns float64
/// ((lmax+1)**2,) when both inputs are one-dimensional, else ((lmax+1)**2, channels). The
/// Gaunt table of each (lmax_a, lmax_b, lmax) is built once and cached; the GIL is released.
#[pyfunction]
#[pyo3(signature = (a, b, lmax=None))]
fn sh_product<'py>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>, lmax: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
    let (ca, a1) = coeffs_from(a, "a")?;
    let (cb, b1) = coeffs_from(b, "b")?;
    let lmax = lmax.unwrap_or(ca.lmax().max(cb.lmax()));
    let r = run_short(py, None, || Ok(shlight_sh::sh_product(&ca, &cb, lmax)?))?;
    coeffs_to(py, r, a1 && b1)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("UNIT_TOLERANCE", shlight_sh::basis::UNIT_TOLERANCE)?;
    m.add_function(wrap_pyfunction!(basis, m)?)?;
    m.add_function(wrap_pyfunction!(rotate, m)?)?;
    m.add_class::<Rotation>()?;
    m.add_function(wrap_pyfunction!(rotation_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(axis_angle_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(euler_zyz_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(quaternion_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(window, m)?)?;
    m.add_function(wrap_pyfunction!(window_factors, m)?)?;
    m.add_function(wrap_pyfunction!(dering, m)?)?;
    m.add_function(wrap_pyfunction!(irradiance, m)?)?;
    m.add_function(wrap_pyfunction!(irradiance_quadratic_form, m)?)?;
    m.add_function(wrap_pyfunction!(eval_quadratic, m)?)?;
    m.add_function(wrap_pyfunction!(directional_light, m)?)?;
    m.add_function(wrap_pyfunction!(cone_light, m)?)?;
    m.add_function(wrap_pyfunction!(sphere_light, m)?)?;
    m.add_function(wrap_pyfunction!(hemisphere_light, m)?)?;
    m.add_function(wrap_pyfunction!(sh_product, m)?)?;
    Ok(())
}
