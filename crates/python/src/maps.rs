//! Environment maps: image files in and out, projection onto SH (exact solid angles), the
//! reconstruction of coefficients into any layout, and resampling between layouts.
//!
//! Images are float32 arrays of linear RGB radiance, shape `(H, W, 3)`, row 0 at the top; the six
//! cube faces of the `faces` layout are one `(6, N, N, 3)` array in OpenGL order
//! `+X −X +Y −Y +Z −Z` (px nx py ny pz nz), each face in OpenGL/KTX orientation
//! (docs/formats.md, "Images and light-probe layouts").
use crate::arrays;
use crate::call::{run_long, run_short};
use crate::errors::{value_error, write_file_atomic, Error, Result};
use crate::sh::{coeffs_from, coeffs_to, rotation_from};
use numpy::PyUntypedArrayMethods;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};
use shlight_maps::io::{self, ToneMap, WriteOptions};
use shlight_maps::project::{progress_total, Method, ProjectOptions};
use shlight_maps::sanitize::{sanitize as check_texels, SanitizeReport};
use shlight_maps::{EnvMap, Image, Layout, MapError};
use shlight_sh::window::WindowSpec;
use shlight_sh::{ShCoeffs, MAX_LMAX};
use std::path::{Path, PathBuf};

fn layout_from(s: &str) -> PyResult<Layout> {
    s.parse::<Layout>().map_err(value_error)
}

fn method_from(s: &str) -> PyResult<Method> {
    match s {
        "auto" => Ok(Method::Auto),
        "per-texel" => Ok(Method::PerTexel),
        "separable" => Ok(Method::Separable),
        _ => Err(PyValueError::new_err(format!("method: expected 'auto', 'per-texel' or 'separable', got '{s}'"))),
    }
}

fn check_lmax(lmax: usize) -> PyResult<()> {
    if lmax > MAX_LMAX {
        return Err(PyValueError::new_err(format!("lmax {lmax} is out of range (supported: 0..={MAX_LMAX})")));
    }
    Ok(())
}

fn window_from(spec: Option<&str>) -> PyResult<Option<WindowSpec>> {
    spec.map(|s| s.parse::<WindowSpec>().map_err(|e| PyValueError::new_err(format!("window: {e}")))).transpose()
}

/// Apply a parsed window as the CLI's `apply_window` does (deringing included).
fn apply_window(c: ShCoeffs, w: Option<&WindowSpec>) -> Result<ShCoeffs> {
    match w {
        None => Ok(c),
        Some(ws) => Ok(ws.apply(&c).map_err(|e| Error(value_error(format!("window {ws}: {e}"))))?.coeffs),
    }
}

/// A texel-check error of an in-memory image: prefixed with the argument's name, and the CLI's
/// "--sanitize" given as the keyword that does the same here.
fn texel_error(name: &str, e: MapError) -> Error {
    Error(value_error(format!("{name}: {}", e.to_string().replace("pass --sanitize", "pass sanitize=True"))))
}

/// A projection failure: KeyboardInterrupt when cancelled, else a ValueError naming the input.
fn projection_error(name: &str, e: MapError) -> Error {
    match e {
        MapError::Interrupted => Error(crate::errors::interrupted()),
        e => Error(value_error(format!("{name}: {e}"))),
    }
}

/// Issue the CLI's stderr report of a sanitized map as a Python warning.
fn warn_sanitized(py: Python<'_>, name: &str, rep: &SanitizeReport) -> PyResult<()> {
    if let Some(msg) = rep.message(name, "sanitize=True") {
        py.import("warnings")?.call_method1("warn", (msg,))?;
    }
    Ok(())
}

/// An image argument borrowed as float32: `(H, W, 3)`, or `(6, N, N, 3)` when `faces`.
fn image_arg<'py>(obj: &Bound<'py, PyAny>, name: &str, faces: bool) -> PyResult<numpy::PyReadonlyArrayDyn<'py, f32>> {
    if faces {
        arrays::f32_array(obj, name, &[Some(6), None, None, Some(3)])
    } else {
        arrays::f32_array(obj, name, &[None, None, Some(3)])
    }
}

/// An environment map from an image array (copied once into the library's images). `layout`
/// None: detected from the aspect ratio. Errors name the argument.
fn envmap_from(data: &[f32], shape: &[usize], layout: Option<Layout>, name: &str) -> Result<EnvMap> {
    let err = |e: MapError| Error(value_error(format!("{name}: {e}")));
    if layout == Some(Layout::Faces) {
        let (h, w) = (shape[1], shape[2]);
        let faces = data.chunks_exact(h * w * 3).map(|f| Image::from_data(w, h, f.to_vec())).collect::<std::result::Result<Vec<_>, _>>().map_err(err)?;
        return EnvMap::from_faces(faces).map_err(err);
    }
    let im = Image::from_data(shape[1], shape[0], data.to_vec()).map_err(err)?;
    match layout {
        Some(l) => EnvMap::new(l, im),
        None => EnvMap::detect(im),
    }
    .map_err(err)
}

/// A map's images as one float32 array: `(H, W, 3)`, or `(6, N, N, 3)` for faces (the faces are
/// copied into one buffer; a single image is handed over without a copy).
fn map_to_numpy(py: Python<'_>, map: EnvMap) -> PyResult<Bound<'_, PyAny>> {
    let faces = map.layout() == Layout::Faces;
    let (w, h) = map.size();
    let mut images = map.into_images();
    if faces {
        let mut all = Vec::with_capacity(6 * w * h * 3);
        for im in &images {
            all.extend_from_slice(im.data());
        }
        return arrays::to_numpy_f32(py, all, &[6, h, w, 3]);
    }
    let im = images.swap_remove(0);
    arrays::to_numpy_f32(py, im.into_data(), &[h, w, 3])
}

/// The output size of a layout from `size`: a "WxH" or "N" string (as the CLI's --size), an int
/// N, or a (W, H) pair.
fn size_from(layout: Layout, size: &Bound<'_, PyAny>) -> PyResult<(usize, usize)> {
    let err = |e: MapError| PyValueError::new_err(format!("size: {e}"));
    if let Ok(s) = size.cast::<PyString>() {
        return layout.parse_size(&s.to_cow()?).map_err(err);
    }
    if let Ok(n) = size.extract::<usize>() {
        return layout.parse_size(&n.to_string()).map_err(err);
    }
    if let Ok((w, h)) = size.extract::<(usize, usize)>() {
        layout.check_size(w, h).map_err(err)?;
        return Ok((w, h));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "size: expected \"WxH\", \"N\", an int N or a (W, H) pair, got {}",
        arrays::describe(size)
    )))
}

/// Read an image file as linear RGB radiance: float32 array of shape (H, W, 3), row 0 at the
/// top. Formats (told by the file's first bytes, so a misnamed file still reads): Radiance .hdr,
/// OpenEXR (.exr; the R, G, B channels, or Y replicated; alpha dropped), PFM, PNG and JPEG (8/16
/// bit sRGB decoded to linear; grey replicated to three channels). The GIL is released.
/// Raises FileNotFoundError/PermissionError/OSError when the file cannot be read, ValueError
/// naming the file when it is truncated, corrupt or of an unknown format.
#[pyfunction]
fn read_image(py: Python<'_>, path: PathBuf) -> PyResult<Bound<'_, PyAny>> {
    let im = run_short(py, None, || Ok(io::read_image(&path)?))?;
    let (w, h) = (im.width(), im.height());
    arrays::to_numpy_f32(py, im.into_data(), &[h, w, 3])
}

/// Write an image atomically (a temporary file in the same folder, then a rename: a failed call
/// never leaves a partial file), in the format of the path's extension: .hdr (RGBE; negative
/// values are written as 0), .exr (32-bit float, or half with half=True), .pfm (32-bit float)
/// or .png (8-bit sRGB after multiplying by 2**exposure and the tone map: "clamp", "reinhard" or
/// "aces"), as `shlight reconstruct/convert -o` write.
///
/// image: float32 array, C-contiguous, of shape (H, W, 3) (linear RGB, row 0 at the top), or
/// (6, N, N, 3) for six cube faces, which needs a path with "{face}" (written as six files
/// px nx py ny pz nz). The array is copied once into the encoder's image. The GIL is released.
#[pyfunction]
#[pyo3(signature = (path, image, exposure=0.0, tonemap="clamp", half=false))]
fn write_image(py: Python<'_>, path: PathBuf, image: &Bound<'_, PyAny>, exposure: f32, tonemap: &str, half: bool) -> PyResult<()> {
    let tone_map: ToneMap = tonemap.parse().map_err(|e| PyValueError::new_err(format!("tonemap: {e}")))?;
    if !exposure.is_finite() {
        return Err(PyValueError::new_err("exposure must be finite"));
    }
    let opts = WriteOptions { exposure, tone_map, exr_precision: if half { io::ExrPrecision::Half } else { io::ExrPrecision::Float } };
    let faces = image.cast::<numpy::PyUntypedArray>().map(|a| a.ndim() == 4).unwrap_or(false);
    let a = image_arg(image, "image", faces)?;
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(value_error)?;
    run_short(py, None, || {
        let files = if faces {
            let map = envmap_from(data, &shape, Some(Layout::Faces), "image")?;
            shlight_maps::load::encode_map(&map, &path, &opts)?
        } else {
            let fmt = io::output_format(&path)?;
            let im = Image::from_data(shape[1], shape[0], data.to_vec()).map_err(|e| Error(value_error(format!("image: {e}"))))?;
            vec![(path.clone(), io::encode_image(&im, fmt, &opts)?)]
        };
        for (p, bytes) in &files {
            write_file_atomic(p, bytes)?;
        }
        Ok(())
    })
}

/// The name of a map input for messages and coefficient files, as the CLI's: the faces spec,
/// or the input's file name.
fn input_name(path: Option<&Path>, faces: Option<&str>) -> String {
    match (faces, path) {
        (Some(f), _) => f.to_string(),
        (None, Some(p)) => p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| p.display().to_string()),
        (None, None) => String::new(),
    }
}

/// Read an environment map as `shlight project` reads its input: `path` one image file (any
/// format read_image reads) in `layout` (angular, mirrorball, vcross, hcross, latlong; None:
/// from the aspect ratio, 1:1 angular, 3:4 vcross, 4:3 hcross, 2:1 latlong; a mirror ball must
/// be named), or a path with "{face}" standing for px nx py ny pz nz; or else `faces`: six
/// files "px.hdr,nx.hdr,py.hdr,ny.hdr,pz.hdr,nz.hdr" or a "{face}" pattern.
///
/// NaN/infinite and negative texels (inside the layout's domain) raise ValueError naming the
/// file and the first such texel, unless sanitize=True, which sets them to zero and issues a
/// warning with the counts. Returns (image, layout): float32 (H, W, 3), or (6, N, N, 3) for
/// faces, and the layout's name. Errors as read_image.
#[pyfunction]
#[pyo3(signature = (path=None, layout=None, faces=None, sanitize=false))]
fn load_map<'py>(py: Python<'py>, path: Option<PathBuf>, layout: Option<&str>, faces: Option<&str>, sanitize: bool) -> PyResult<(Bound<'py, PyAny>, &'static str)> {
    let layout = layout.map(layout_from).transpose()?;
    let (map, rep) = run_short(py, None, || Ok(shlight_maps::load::load_input(path.as_deref(), faces, layout, sanitize)?))?;
    warn_sanitized(py, &input_name(path.as_deref(), faces), &rep)?;
    let name = map.layout().name();
    Ok((map_to_numpy(py, map)?, name))
}

/// Project an environment map held in memory onto SH: c_i = sum over texels of
/// L(texel) y_i(dir(texel)) dOmega(texel) with each texel's exact solid angle, as
/// `shlight project` (the same code: project(read_image(f), layout, ...) equals project_file(f,
/// ...) bit for bit).
///
/// image: float32, C-contiguous (H, W, 3) linear RGB, row 0 at the top (never converted: pass
/// numpy.ascontiguousarray(a, dtype=numpy.float32)), or (6, N, N, 3) for layout "faces" (OpenGL
/// order px nx py ny pz nz). It is copied once into the library's image. layout: angular,
/// mirrorball, vcross, hcross, faces or latlong (None: from the aspect ratio). lmax: 0..=256.
/// rotation: None, a 3x3 matrix or a spec string (see rotation_matrix): the environment is
/// turned first (a light at d moves to R d). window: None or a --window spec (see window()),
/// applied to the result. method: "auto" (separable for lat-long maps, per-texel otherwise),
/// "per-texel" or "separable" (lat-long only); all agree to rounding. sanitize: NaN/infinite
/// and negative texels raise ValueError (naming the first) unless True, which zeroes them with
/// a warning. progress: optional callable progress(stage, done, total) (stage "projecting",
/// rows done of total), called on this thread about 20 times a second; Ctrl-C raises
/// KeyboardInterrupt once the projection has finished its work. threads: None for all cores.
///
/// Returns float64 radiance coefficients of shape ((lmax+1)**2, 3), in the image's unit; the
/// result does not depend on the thread count.
#[pyfunction]
#[pyo3(signature = (image, layout, lmax, rotation=None, window=None, method="auto", sanitize=false, progress=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn project<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    layout: Option<&str>,
    lmax: usize,
    rotation: Option<&Bound<'py, PyAny>>,
    window: Option<&str>,
    method: &str,
    sanitize: bool,
    progress: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax)?;
    let layout = layout.map(layout_from).transpose()?;
    let rotation = rotation.map(|r| rotation_from(r, "rotation")).transpose()?;
    let window = window_from(window)?;
    let method = method_from(method)?;
    let a = image_arg(image, "image", layout == Some(Layout::Faces))?;
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(value_error)?;
    let (c, rep) = run_long(py, progress, threads, |ticker| {
        let mut map = envmap_from(data, &shape, layout, "image")?;
        let rep = check_texels(&mut map, sanitize).map_err(|e| texel_error("image", e))?;
        ticker.start("projecting", progress_total(&map) as u64);
        let cb = |rows: usize| ticker.add(rows as u64);
        let cancelled = || ticker.is_cancelled();
        let opts = ProjectOptions { lmax, rotation, method, progress: Some(&cb), cancelled: Some(&cancelled) };
        let c = shlight_maps::project(&map, &opts).map_err(|e| projection_error("image", e))?;
        Ok((apply_window(c, window.as_ref())?, rep))
    })?;
    warn_sanitized(py, "image", &rep)?;
    coeffs_to(py, c, false)
}

/// Read an environment map file and project it onto SH: the coefficients `shlight project PATH
/// --lmax L [--layout ..] [--faces ..] [--sanitize] [--rotate ..] [--window ..] [--method ..]`
/// writes, bit for bit. path, layout, faces, sanitize: as load_map (path None with faces=...;
/// messages name the file). lmax, rotation, window, method, progress, threads: as project()
/// (progress stages "loading", then "projecting"). Returns float64 radiance coefficients of
/// shape ((lmax+1)**2, 3). Raises FileNotFoundError/OSError for unreadable files, ValueError for
/// corrupt ones, bad texels, bad arguments.
#[pyfunction]
#[pyo3(signature = (path, lmax, layout=None, faces=None, sanitize=false, rotation=None, window=None, method="auto", progress=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn project_file<'py>(
    py: Python<'py>,
    path: Option<PathBuf>,
    lmax: usize,
    layout: Option<&str>,
    faces: Option<&str>,
    sanitize: bool,
    rotation: Option<&Bound<'py, PyAny>>,
    window: Option<&str>,
    method: &str,
    progress: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    check_lmax(lmax)?;
    let layout = layout.map(layout_from).transpose()?;
    let rotation = rotation.map(|r| rotation_from(r, "rotation")).transpose()?;
    let window = window_from(window)?;
    let method = method_from(method)?;
    let name = input_name(path.as_deref(), faces);
    let (c, rep) = run_long(py, progress, threads, |ticker| {
        ticker.start("loading", 1);
        let (map, rep) = shlight_maps::load::load_input(path.as_deref(), faces, layout, sanitize)?;
        ticker.add(1);
        ticker.start("projecting", progress_total(&map) as u64);
        let cb = |rows: usize| ticker.add(rows as u64);
        let cancelled = || ticker.is_cancelled();
        let opts = ProjectOptions { lmax, rotation, method, progress: Some(&cb), cancelled: Some(&cancelled) };
        let c = shlight_maps::project(&map, &opts).map_err(|e| projection_error(&name, e))?;
        Ok((apply_window(c, window.as_ref())?, rep))
    })?;
    warn_sanitized(py, &name, &rep)?;
    coeffs_to(py, c, false)
}

/// Render SH coefficients into an environment map: every texel in the layout's domain gets
/// f~ = sum_i c_i y_i at its centre direction (texels outside stay black), as `shlight
/// reconstruct COEFFS --layout L --size S [--window W]` (bit for bit, before the file encoding).
///
/// coeffs: ((lmax+1)**2, 3) RGB, or one channel ((lmax+1)**2,) / ((lmax+1)**2, 1), replicated to
/// grey. layout: angular, mirrorball, vcross, hcross, faces or latlong. size: "WxH" or "N" as
/// the CLI's --size (N: the face size for cube layouts, the height of a 2N x N lat-long, the
/// diameter of a disc map), an int N, or a (W, H) pair (one face's size for faces); it must fit
/// the layout. window: None or a --window spec, applied to the coefficients first. progress:
/// progress(stage, done, total), stage "reconstructing", rows. threads: None for all cores.
/// Returns float32 (H, W, 3), or (6, N, N, 3) for faces; values may be negative (ringing).
#[pyfunction]
#[pyo3(signature = (coeffs, layout, size, window=None, progress=None, threads=None))]
fn reconstruct<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    layout: &str,
    size: &Bound<'py, PyAny>,
    window: Option<&str>,
    progress: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let layout = layout_from(layout)?;
    let (w, h) = size_from(layout, size)?;
    let window = window_from(window)?;
    let (c, _) = coeffs_from(coeffs, "coeffs")?;
    let map = run_long(py, progress, threads, |ticker| {
        let c = apply_window(c, window.as_ref())?;
        let rows = if layout == Layout::Faces { 6 * h } else { h };
        ticker.start("reconstructing", rows as u64);
        let cb = |r: usize| ticker.add(r as u64);
        shlight_maps::reconstruct::render_with_progress(&c, layout, w, h, Some(&cb)).map_err(|e| Error(value_error(format!("coeffs: {e}"))))
    })?;
    map_to_numpy(py, map)
}

/// Resample an environment map into another layout and size, as `shlight convert`: each output
/// texel is the solid-angle-weighted mean of supersample x supersample regularly spaced
/// subsamples over its footprint, each a bilinear look-up in the source, so the map's integral
/// (and its SH projection) is kept; cube layouts look up within faces (clamped at face edges).
///
/// image: float32 C-contiguous (H, W, 3), or (6, N, N, 3) for from_layout "faces" (copied once).
/// from_layout: the input's layout (None: from the aspect ratio); to_layout, size: the output's
/// (size as in reconstruct). supersample: 1..=64. sanitize: as project. progress:
/// progress(stage, done, total), stage "converting", output rows. Returns float32 (H', W', 3),
/// or (6, N', N', 3) for faces.
#[pyfunction]
#[pyo3(signature = (image, from_layout, to_layout, size, supersample=4, sanitize=false, progress=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn convert_map<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    from_layout: Option<&str>,
    to_layout: &str,
    size: &Bound<'py, PyAny>,
    supersample: usize,
    sanitize: bool,
    progress: Option<&Bound<'py, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let from = from_layout.map(layout_from).transpose()?;
    let to = layout_from(to_layout)?;
    let (w, h) = size_from(to, size)?;
    let a = image_arg(image, "image", from == Some(Layout::Faces))?;
    let shape = a.shape().to_vec();
    let data = a.as_slice().map_err(value_error)?;
    let (map, rep) = run_long(py, progress, threads, |ticker| {
        let mut src = envmap_from(data, &shape, from, "image")?;
        let rep = check_texels(&mut src, sanitize).map_err(|e| texel_error("image", e))?;
        let rows = if to == Layout::Faces { 6 * h } else { h };
        ticker.start("converting", rows as u64);
        let cb = |r: usize| ticker.add(r as u64);
        Ok((shlight_maps::convert::resample_with_progress(&src, to, w, h, supersample, Some(&cb))?, rep))
    })?;
    warn_sanitized(py, "image", &rep)?;
    map_to_numpy(py, map)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("LAYOUTS", PyTuple::new(m.py(), Layout::ALL.iter().map(|l| l.name()))?)?;
    m.add_function(wrap_pyfunction!(read_image, m)?)?;
    m.add_function(wrap_pyfunction!(write_image, m)?)?;
    m.add_function(wrap_pyfunction!(load_map, m)?)?;
    m.add_function(wrap_pyfunction!(project, m)?)?;
    m.add_function(wrap_pyfunction!(project_file, m)?)?;
    m.add_function(wrap_pyfunction!(reconstruct, m)?)?;
    m.add_function(wrap_pyfunction!(convert_map, m)?)?;
    Ok(())
}
