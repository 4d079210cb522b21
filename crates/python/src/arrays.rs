//! Borrowing numpy arrays without copies, and handing Rust buffers to numpy without copies.
//!
//! Large inputs must already be C-contiguous arrays of the right dtype ([`floats`],
//! [`f32_array`]); the errors say what was passed and how to convert it. Small inputs go through
//! `numpy.asarray` ([`small_f64`]). Outputs are Rust `Vec`s handed over as the array's own
//! buffer ([`to_numpy_f64`], [`to_numpy_f32`]).
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::prelude::*;
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// `"float32 array of shape (4, 3)"`, `"list"`, … for messages.
pub fn describe(obj: &Bound<'_, PyAny>) -> String {
    match obj.cast::<PyUntypedArray>() {
        Ok(a) => {
            let shape: Vec<String> = a.shape().iter().map(|d| d.to_string()).collect();
            let dims = if shape.len() == 1 { format!("({},)", shape[0]) } else { format!("({})", shape.join(", ")) };
            let order = if a.is_c_contiguous() { "" } else { "non-contiguous " };
            format!("{order}{} array of shape {dims}", a.dtype())
        }
        Err(_) => obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "object".into()),
    }
}

/// A borrowed C-contiguous float array, either precision.
pub enum Floats<'py> {
    F32(PyReadonlyArrayDyn<'py, f32>),
    F64(PyReadonlyArrayDyn<'py, f64>),
}

impl Floats<'_> {
    pub fn shape(&self) -> &[usize] {
        match self {
            Floats::F32(a) => a.shape(),
            Floats::F64(a) => a.shape(),
        }
    }
}

fn check_shape(name: &str, shape: &[usize], want: &[Option<usize>], obj: &Bound<'_, PyAny>) -> PyResult<()> {
    let ok = shape.len() == want.len() && shape.iter().zip(want).all(|(s, w)| w.is_none_or(|w| w == *s));
    if ok {
        return Ok(());
    }
    let dims: Vec<String> = want.iter().enumerate().map(|(i, w)| w.map(|w| w.to_string()).unwrap_or_else(|| ["N", "M", "K"][i.min(2)].into())).collect();
    let want = if dims.len() == 1 { format!("({},)", dims[0]) } else { format!("({})", dims.join(", ")) };
    Err(PyValueError::new_err(format!("{name}: expected shape {want}, got {}", describe(obj))))
}

fn not_contiguous(name: &str, obj: &Bound<'_, PyAny>) -> PyErr {
    PyValueError::new_err(format!("{name}: the array must be C-contiguous, got a {} (pass numpy.ascontiguousarray({name}))", describe(obj)))
}

/// Borrow `obj` as a C-contiguous float32 or float64 array of shape `want` (None: any size).
pub fn floats<'py>(obj: &Bound<'py, PyAny>, name: &str, want: &[Option<usize>]) -> PyResult<Floats<'py>> {
    let f = if let Ok(a) = obj.cast::<PyArrayDyn<f32>>() {
        Floats::F32(a.try_readonly().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?)
    } else if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        Floats::F64(a.try_readonly().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?)
    } else {
        return Err(PyTypeError::new_err(format!(
            "{name}: expected a float32 or float64 numpy array, got a {} (convert it with numpy.asarray({name}, dtype=numpy.float32))",
            describe(obj)
        )));
    };
    check_shape(name, f.shape(), want, obj)?;
    let contiguous = match &f {
        Floats::F32(a) => a.is_c_contiguous(),
        Floats::F64(a) => a.is_c_contiguous(),
    };
    if !contiguous {
        return Err(not_contiguous(name, obj));
    }
    Ok(f)
}

/// Borrow `obj` as a C-contiguous array of element type `T` and shape `want`.
pub fn typed<'py, T: numpy::Element>(obj: &Bound<'py, PyAny>, name: &str, dtype: &str, want: &[Option<usize>]) -> PyResult<PyReadonlyArrayDyn<'py, T>> {
    let a = obj.cast::<PyArrayDyn<T>>().map_err(|_| {
        PyTypeError::new_err(format!("{name}: expected a {dtype} numpy array, got a {} (convert it with numpy.asarray({name}, dtype=numpy.{dtype}))", describe(obj)))
    })?;
    let a = a.try_readonly().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    check_shape(name, a.shape(), want, obj)?;
    if !a.is_c_contiguous() {
        return Err(not_contiguous(name, obj));
    }
    Ok(a)
}

/// A C-contiguous float32 array of shape `want` (the precision of meshes, images and transfer).
pub fn f32_array<'py>(obj: &Bound<'py, PyAny>, name: &str, want: &[Option<usize>]) -> PyResult<PyReadonlyArrayDyn<'py, f32>> {
    typed::<f32>(obj, name, "float32", want)
}

/// A small input (coefficients, a matrix, a colour) as float64 through `numpy.asarray`: one copy
/// at most, which the docs state. Returns the values in C order and the shape.
pub fn small_f64(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<f64>, Vec<usize>)> {
    // Fast path: an input that already is a C-contiguous float64 array is read directly, without
    // a call into numpy (that call is most of the cost of a tiny `rotate`).
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        if let Ok(r) = a.try_readonly() {
            if let Ok(v) = r.as_slice() {
                return Ok((v.to_vec(), r.shape().to_vec()));
            }
        }
    }
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = np
        .call_method1("ascontiguousarray", (obj, "float64"))
        .map_err(|e| PyTypeError::new_err(format!("{name}: cannot be read as an array of numbers ({})", e.value(py))))?;
    let a = arr.cast::<PyArrayDyn<f64>>().map_err(|_| PyTypeError::new_err(format!("{name}: not an array of numbers")))?;
    let r = a.readonly();
    let v = r.as_slice().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?.to_vec();
    Ok((v, r.shape().to_vec()))
}

/// Reject NaN and infinite values, naming the first one.
pub fn check_finite<T: Copy + Into<f64>>(name: &str, values: &[T], per_row: usize) -> PyResult<()> {
    if let Some(i) = values.iter().position(|v| !(*v).into().is_finite()) {
        let (row, col) = (i / per_row.max(1), i % per_row.max(1));
        return Err(PyValueError::new_err(format!("{name}: element [{row}, {col}] is {} (NaN and infinite values are not allowed)", (values[i]).into())));
    }
    Ok(())
}

/// Hand a float64 buffer to numpy as an array of `shape`, without copying.
pub fn to_numpy_f64<'py>(py: Python<'py>, data: Vec<f64>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data).map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    Ok(a.into_pyarray(py).into_any())
}

/// Hand a float32 buffer to numpy as an array of `shape`, without copying.
pub fn to_numpy_f32<'py>(py: Python<'py>, data: Vec<f32>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data).map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    Ok(a.into_pyarray(py).into_any())
}

/// View a slice of `3N` values as `N` triples (no copy).
pub fn triples<T>(v: &[T]) -> &[[T; 3]] {
    let (t, rest) = v.as_chunks::<3>();
    debug_assert!(rest.is_empty());
    t
}
