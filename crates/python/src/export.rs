//! Coefficient files (`shlight-coeffs` JSON, docs/formats.md) and engine exports (three.js
//! LightProbe, glTF EXT_lights_image_based, Unity SphericalHarmonicsL2, GLSL/HLSL/WGSL), the same
//! code as `shlight export`.
use crate::call::run_here;
use crate::errors::{value_error, write_file_atomic};
use crate::sh::{coeffs_from, coeffs_to};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use shlight_export::shader::Storage;
use shlight_export::unity::UnityImport;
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
/// "threejs" (LightProbe, Object3D.toJSON), "threejs-module" (an ES module whose default export is
/// that LightProbe), "gltf" (EXT_lights_image_based light), "unity" (SphericalHarmonicsL2 +
/// unity_SH* constants), "glsl", "hlsl", "wgsl" (shader snippets, lmax at most 4). quantity:
/// "radiance" or "irradiance". Every pi, sign and axis conversion is listed in docs/formats.md.
/// source: where the coefficients came from (shader snippets print it). name: the light's name;
/// for shaders the prefix of every global identifier (default "shlight"). Shader targets only:
/// lmax (cut or pad first), storage "const" (default) or "uniform", prescaled (A_l/pi and the
/// basis constants folded in), wgsl_binding (group, binding) of a uniform WGSL array (default
/// (0, 0)). Unity only: unity_import "unigltf" (default: glTF (x, y, z) is Unity (x, y, -z)) or
/// "unitygltf" (UnityGLTF, VGltf: (-x, y, z)). An option the target does not use is a ValueError
/// naming it, as the CLI's usage error. Returns (text, notes): the exported text and what the
/// CLI prints as notes.
#[pyfunction]
#[pyo3(signature = (coeffs, target, quantity="radiance", lmax=None, name=None, source=None, storage=None, prescaled=false, wgsl_binding=None, unity_import=None))]
#[allow(clippy::too_many_arguments)]
fn export(
    coeffs: &Bound<'_, PyAny>,
    target: &str,
    quantity: &str,
    lmax: Option<usize>,
    name: Option<String>,
    source: Option<String>,
    storage: Option<&str>,
    prescaled: bool,
    wgsl_binding: Option<(u32, u32)>,
    unity_import: Option<&str>,
) -> PyResult<(String, Vec<String>)> {
    let t = target_of(target)?;
    let misapplied = |what: &str, applies: &str| PyValueError::new_err(format!("{what} applies to {applies}, not target '{target}'"));
    if !t.is_shader() {
        for (given, what) in [(lmax.is_some(), "lmax"), (storage.is_some(), "storage"), (prescaled, "prescaled"), (wgsl_binding.is_some(), "wgsl_binding")] {
            if given {
                return Err(misapplied(what, "the shader targets (glsl, hlsl, wgsl)"));
            }
        }
    }
    if unity_import.is_some() && t != Target::Unity {
        return Err(misapplied("unity_import", "target 'unity' only"));
    }
    if wgsl_binding.is_some() && t != Target::Wgsl {
        return Err(misapplied("wgsl_binding", "target 'wgsl' only"));
    }
    let storage = match storage {
        None | Some("const") => Storage::Constant,
        Some("uniform") => Storage::Uniform,
        Some(other) => return Err(PyValueError::new_err(format!("unknown storage '{other}' (expected 'const' or 'uniform')"))),
    };
    if wgsl_binding.is_some() && storage != Storage::Uniform {
        return Err(PyValueError::new_err("wgsl_binding applies to a uniform array: pass storage='uniform'"));
    }
    let unity_import = match unity_import {
        None => UnityImport::UniGltf,
        Some(u) => UnityImport::from_name(u).ok_or_else(|| PyValueError::new_err(format!("unknown unity_import '{u}' (expected 'unigltf' or 'unitygltf')")))?,
    };
    let file = file_of(coeffs, quantity, source, None)?;
    let opts = ExportOptions { lmax, name, storage, prescaled, wgsl_binding, unity_import };
    let out = run_here(|| Ok(shlight_export::export(t, &file, &opts).map_err(value_error)?))?;
    Ok((out.text, out.notes))
}

fn target_of(target: &str) -> PyResult<Target> {
    Target::from_name(target).ok_or_else(|| {
        let names: Vec<&str> = Target::ALL.iter().map(|t| t.name()).collect();
        PyValueError::new_err(format!("unknown export target '{target}' (expected one of {})", names.join(", ")))
    })
}

/// Parse text written by export() for target back into radiance coefficients in shlight's frame
/// (float64 ((lmax+1)**2, 3)).
#[pyfunction]
fn import_export<'py>(py: Python<'py>, text: &str, target: &str) -> PyResult<Bound<'py, PyAny>> {
    let t = target_of(target)?;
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
