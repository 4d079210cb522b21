//! The SH math core: basis, rotation (with a reusable rotation object), windows, dering,
//! irradiance, analytic lights, products.
//!
//! Coefficients are float64 arrays of shape `((lmax+1)², channels)` in index order
//! `i = l(l+1)+m` (or `((lmax+1)²,)` for one channel), as `ShCoeffs` stores them.
use crate::arrays::{self, Floats};
use crate::call::{run_here, run_short};
use crate::errors::value_error;
use numpy::prelude::*;
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use shlight_sh::rotation::{Mat3, ShRotation};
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

/// basis(dirs, lmax, out=None, threads=None)
/// --
///
/// The real SH basis y_lm (orthonormal, no Condon-Shortley phase, index l(l+1)+m) at unit
/// directions.
///
/// dirs: float32 or float64 array of shape (N, 3), C-contiguous, unit vectors in shlight's
/// frame (+y up; see docs/conventions.md). out: optional caller-owned array of shape
/// (N, (lmax+1)**2) and the same dtype, written in place and returned. Returns the values, one
/// row per direction. Runs on all cores (threads=k for k threads) with the GIL released.
#[pyfunction]
#[pyo3(signature = (dirs, lmax, out=None, threads=None))]
fn basis<'py>(py: Python<'py>, dirs: &Bound<'py, PyAny>, lmax: usize, out: Option<&Bound<'py, PyAny>>, threads: Option<usize>) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax, MAX_LMAX)?;
    let d = arrays::floats(dirs, "dirs", &[None, Some(3)])?;
    let nd = d.shape()[0];
    let n = num_coeffs(lmax);
    macro_rules! eval {
        ($T:ty, $a:expr) => {{
            let out_arr: Bound<'py, PyArrayDyn<$T>> = match out {
                Some(o) => {
                    let arr = o.cast::<PyArrayDyn<$T>>().map_err(|_| {
                        PyTypeError::new_err(format!("out: expected a {} array like dirs, got a {}", stringify!($T).replace("f", "float"), arrays::describe(o)))
                    })?;
                    if arr.shape() != [nd, n] {
                        return Err(PyValueError::new_err(format!("out: expected shape ({nd}, {n}), got {}", arrays::describe(o))));
                    }
                    if !arr.is_c_contiguous() {
                        return Err(PyValueError::new_err(format!("out: the array must be C-contiguous, got a {}", arrays::describe(o))));
                    }
                    arr.clone()
                }
                // Every element is written below.
                None => unsafe { PyArrayDyn::<$T>::new(py, numpy::IxDyn(&[nd, n]), false) },
            };
            {
                let src = $a.as_slice().map_err(value_error)?;
                let mut w = out_arr.try_readwrite().map_err(|e| PyValueError::new_err(format!("out: {e}")))?;
                let dst = w.as_slice_mut().map_err(value_error)?;
                let dirs3 = arrays::triples(src);
                if nd * n < DETACH_MIN_VALUES && threads.is_none() {
                    run_here(|| Ok(shlight_sh::eval_basis_batch(lmax, dirs3, dst)?))?;
                } else {
                    run_short(py, threads, || Ok(shlight_sh::eval_basis_batch(lmax, dirs3, dst)?))?;
                }
            }
            Ok(out_arr.into_any())
        }};
    }
    match &d {
        Floats::F32(a) => eval!(f32, a),
        Floats::F64(a) => eval!(f64, a),
    }
}

/// Rotation(matrix, lmax)
/// --
///
/// A reusable SH rotation: the block-diagonal matrix turning coefficients of f into those of
/// g(s) = f(R^T s), the environment turned by R (a light at direction d moves to R d).
/// matrix: 3x3 rotation acting on column vectors. Built once (O(lmax^3)), applied many times.
#[pyclass(module = "shlight._shlight", frozen)]
pub struct Rotation {
    inner: ShRotation,
    matrix: Mat3,
}

#[pymethods]
impl Rotation {
    #[new]
    fn new(matrix: &Bound<'_, PyAny>, lmax: usize) -> PyResult<Self> {
        check_lmax(lmax, MAX_LMAX)?;
        let m = matrix_from(matrix, "matrix")?;
        Ok(Rotation { inner: run_here(|| Ok(ShRotation::from_matrix(lmax, &m)?))?, matrix: m })
    }

    /// The highest degree the rotation covers.
    #[getter]
    fn lmax(&self) -> usize {
        self.inner.lmax()
    }

    /// The 3x3 matrix R (row-major, acting on column vectors).
    #[getter]
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        arrays::to_numpy_f64(py, self.matrix.iter().flatten().copied().collect(), &[3, 3])
    }

    /// The (2l+1)x(2l+1) block of band l (row-major), acting on that band's coefficients.
    fn band<'py>(&self, py: Python<'py>, l: usize) -> PyResult<Bound<'py, PyAny>> {
        check_lmax(l, self.inner.lmax())?;
        arrays::to_numpy_f64(py, self.inner.band(l).to_vec(), &[2 * l + 1, 2 * l + 1])
    }

    /// The inverse rotation (R^T).
    fn inverse(&self) -> Rotation {
        let m = self.matrix;
        Rotation { inner: self.inner.inverse(), matrix: [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]] }
    }

    /// apply(coeffs): the rotated coefficients (same shape as coeffs; its lmax at most the
    /// rotation's).
    fn apply<'py>(&self, py: Python<'py>, coeffs: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
        if c.lmax() > self.inner.lmax() {
            return Err(PyValueError::new_err(format!("coeffs: lmax {} is above the rotation's lmax {}", c.lmax(), self.inner.lmax())));
        }
        let r = run_here(|| Ok(self.inner.apply(&c)?))?;
        coeffs_to(py, r, one_d)
    }

    fn __repr__(&self) -> String {
        format!("Rotation(lmax={}, matrix={:?})", self.inner.lmax(), self.matrix)
    }
}

/// rotate(coeffs, matrix)
/// --
///
/// Rotate SH coefficients: the result describes g(s) = f(R^T s), the environment turned by R
/// (a light at direction d moves to R d), as `shlight rotate`. coeffs: shape ((lmax+1)**2,) or
/// ((lmax+1)**2, channels). For many coefficient sets under one rotation, build a Rotation once.
#[pyfunction]
fn rotate<'py>(py: Python<'py>, coeffs: &Bound<'py, PyAny>, matrix: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let (c, one_d) = coeffs_from(coeffs, "coeffs")?;
    let m = matrix_from(matrix, "matrix")?;
    let r = run_here(|| Ok(ShRotation::from_matrix(c.lmax(), &m)?.apply(&c)?))?;
    coeffs_to(py, r, one_d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(basis, m)?)?;
    m.add_function(wrap_pyfunction!(rotate, m)?)?;
    m.add_class::<Rotation>()?;
    Ok(())
}
