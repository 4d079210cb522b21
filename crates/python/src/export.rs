//! Coefficient files (`shlight-coeffs` JSON, docs/formats.md) and engine exports (three.js
//! LightProbe, glTF EXT_lights_image_based, Unity SphericalHarmonicsL2, GLSL/HLSL/WGSL), the same
//! code as `shlight export`.
use crate::call::run_here;
use crate::errors::{value_error, write_file_atomic};
use crate::sh::{coeffs_from, coeffs_to};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use shlight_export::{ExportOptions, Target};
use shlight_sh::coeffs_file::CoeffsFile;
use std::path::PathBuf;

/// Read a coefficient file (as `shlight project` writes): returns (coeffs, info) with coeffs a
/// float64 array ((lmax+1)**2, channels) and info a dict of the file's other keys (quantity,
/// source, layout, window, ...).
#[pyfunction]
fn load_coeffs<'py>(py: Python<'py>, path: PathBuf) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let file = crate::relight::read_coeffs_file(&path)?;
    let mut info = file.extra.clone();
    info.insert("quantity".into(), serde_json::json!(file.quantity));
    if let Some(s) = &file.source {
        info.insert("source".into(), serde_json::json!(s));
    }
    let info = py.import("json")?.call_method1("loads", (serde_json::Value::Object(info).to_string(),))?;
    Ok((coeffs_to(py, file.coeffs, false)?, info))
}

fn file_of(coeffs: &Bound<'_, PyAny>, quantity: &str, source: Option<String>, extra: Option<&Bound<'_, PyDict>>) -> PyResult<CoeffsFile> {
    let (c, _) = coeffs_from(coeffs, "coeffs")?;
    let mut file = CoeffsFile::new(c, quantity);
    file.source = source;
    if let Some(extra) = extra {
        let py = extra.py();
        let text: String = py.import("json")?.call_method1("dumps", (extra,))?.extract()?;
        let v: serde_json::Value = serde_json::from_str(&text).map_err(value_error)?;
        if let serde_json::Value::Object(m) = v {
            for (k, v) in m {
                if ["format", "version", "lmax", "channels", "convention", "frame", "quantity", "coefficients", "source"].contains(&k.as_str()) {
                    return Err(PyValueError::new_err(format!("'{k}' is written by save_coeffs itself; it cannot be an extra key")));
                }
                file.extra.insert(k, v);
            }
        }
    }
    Ok(file)
}

/// Write a coefficient file (atomically) that every `shlight` command reads. coeffs: shape
/// ((lmax+1)**2,) or ((lmax+1)**2, channels); extra keys (JSON-serializable) are recorded as is.
#[pyfunction]
#[pyo3(signature = (path, coeffs, quantity="radiance", source=None, **extra))]
fn save_coeffs(path: PathBuf, coeffs: &Bound<'_, PyAny>, quantity: &str, source: Option<String>, extra: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
    let file = file_of(coeffs, quantity, source, extra)?;
    Ok(write_file_atomic(&path, file.to_json_string().as_bytes())?)
}

/// Coefficients in the form an engine reads, as `shlight export --to TARGET`: target one of
/// "threejs" (LightProbe, Object3D.toJSON), "gltf" (EXT_lights_image_based light), "unity"
/// (SphericalHarmonicsL2 + unity_SH* constants), "glsl", "hlsl", "wgsl" (shader snippets, lmax
/// at most 4). quantity: "radiance" or "irradiance". Every pi, sign and axis conversion is listed
/// in docs/formats.md. source: where the coefficients came from (shader snippets print it).
/// Returns (text, notes): the exported text and what the CLI prints as notes.
#[pyfunction]
#[pyo3(signature = (coeffs, target, quantity="radiance", lmax=None, name=None, source=None))]
fn export(coeffs: &Bound<'_, PyAny>, target: &str, quantity: &str, lmax: Option<usize>, name: Option<String>, source: Option<String>) -> PyResult<(String, Vec<String>)> {
    let t = Target::from_name(target).ok_or_else(|| PyValueError::new_err(format!("unknown export target '{target}' (expected threejs, gltf, unity, glsl, hlsl or wgsl)")))?;
    let file = file_of(coeffs, quantity, source, None)?;
    let out = run_here(|| Ok(shlight_export::export(t, &file, &ExportOptions { lmax, name, ..Default::default() }).map_err(value_error)?))?;
    Ok((out.text, out.notes))
}

/// Parse text written by export() for target back into radiance coefficients in shlight's frame
/// (float64 ((lmax+1)**2, 3)).
#[pyfunction]
fn import_export<'py>(py: Python<'py>, text: &str, target: &str) -> PyResult<Bound<'py, PyAny>> {
    let t = Target::from_name(target).ok_or_else(|| PyValueError::new_err(format!("unknown export target '{target}' (expected threejs, gltf, unity, glsl, hlsl or wgsl)")))?;
    let c = run_here(|| Ok(shlight_export::import(t, text).map_err(value_error)?))?;
    coeffs_to(py, c, false)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(load_coeffs, m)?)?;
    m.add_function(wrap_pyfunction!(save_coeffs, m)?)?;
    m.add_function(wrap_pyfunction!(export, m)?)?;
    m.add_function(wrap_pyfunction!(import_export, m)?)?;
    Ok(())
}
