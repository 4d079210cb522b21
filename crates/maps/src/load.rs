//! Maps from and to files: one image in a layout (given or detected), six face files (a list
//! or a `{face}` pattern), and the output paths and bytes of a map.
use crate::io::{self, ImageFormat, WriteOptions};
use crate::layout::{CubeFace, Layout};
use crate::sanitize::{sanitize, SanitizeReport};
use crate::{EnvMap, MapError};
use std::path::{Path, PathBuf};

/// Read a map from one image file. `layout` None: detect it from the aspect ratio. A path
/// containing `{face}` is a faces pattern (then `layout` must be None or faces).
pub fn load_map(path: &Path, layout: Option<Layout>) -> Result<EnvMap, MapError> {
    load_map_checked(path, layout).map(|(m, _)| m)
}

/// [`load_map`], also telling whether every texel of every image is known to be finite and
/// non-negative ([`io::ReadImage::all_valid`]).
fn load_map_checked(path: &Path, layout: Option<Layout>) -> Result<(EnvMap, bool), MapError> {
    let s = path.to_string_lossy();
    if s.contains("{face}") {
        if layout.is_some_and(|l| l != Layout::Faces) {
            return Err(MapError::Invalid(format!("{}: a {{face}} pattern is a faces layout, not {}", s, layout.unwrap())));
        }
        return load_faces_checked(&face_paths(&s)?);
    }
    if layout == Some(Layout::Faces) {
        return Err(MapError::Invalid(format!(
            "{}: the faces layout needs six files: --faces px.hdr,nx.hdr,py.hdr,ny.hdr,pz.hdr,nz.hdr or a pattern with {{face}}",
            path.display()
        )));
    }
    let read = io::read_image_checked(path)?;
    let map = match layout {
        Some(l) => EnvMap::new(l, read.image),
        None => EnvMap::detect(read.image),
    };
    Ok((map.map_err(|e| e.with_file(path))?, read.all_valid))
}

/// Six face paths from `a,b,c,d,e,f` (OpenGL order +X −X +Y −Y +Z −Z) or a pattern in which
/// `{face}` stands for px, nx, py, ny, pz, nz.
pub fn face_paths(spec: &str) -> Result<Vec<PathBuf>, MapError> {
    if spec.contains("{face}") {
        return Ok(CubeFace::ALL.iter().map(|f| PathBuf::from(spec.replace("{face}", f.short_name()))).collect());
    }
    let parts: Vec<&str> = spec.split(',').map(str::trim).collect();
    if parts.len() != 6 || parts.iter().any(|p| p.is_empty()) {
        return Err(MapError::Invalid(format!(
            "--faces '{spec}': expected six comma-separated files in the order +X,−X,+Y,−Y,+Z,−Z or a pattern with {{face}}, got {}",
            parts.len()
        )));
    }
    Ok(parts.iter().map(PathBuf::from).collect())
}

/// Read six face files.
pub fn load_faces(paths: &[PathBuf]) -> Result<EnvMap, MapError> {
    load_faces_checked(paths).map(|(m, _)| m)
}

/// [`load_faces`], also telling whether every texel is known to be finite and non-negative.
fn load_faces_checked(paths: &[PathBuf]) -> Result<(EnvMap, bool), MapError> {
    if paths.len() != 6 {
        return Err(MapError::Invalid(format!("the faces layout needs 6 files, got {}", paths.len())));
    }
    let name_faces = |e: MapError| match e {
        MapError::Layout { file: None, msg } => {
            // Name the files involved.
            let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
            MapError::Layout { file: None, msg: format!("{msg} (faces {})", names.join(", ")) }
        }
        e => e,
    };
    // Checked after each file: a face of the wrong size (or a first face too large for six)
    // stops the reading before the next is decoded.
    let mut faces = Vec::with_capacity(6);
    let mut all_valid = true;
    for p in paths {
        let read = io::read_image_checked(p)?;
        all_valid &= read.all_valid;
        faces.push(read.image);
        EnvMap::check_faces(&faces).map_err(|e| match e {
            // Too large for six: the first face's size decides.
            e @ MapError::Size { .. } => e.with_file(&paths[0]),
            e => name_faces(e),
        })?;
    }
    Ok((EnvMap::from_faces(faces).map_err(name_faces)?, all_valid))
}

/// The files a map is written to: `path` itself, or for the faces layout the six expansions of
/// its `{face}` pattern (required).
pub fn output_paths(path: &Path, layout: Layout) -> Result<Vec<PathBuf>, MapError> {
    let s = path.to_string_lossy();
    if layout == Layout::Faces {
        if !s.contains("{face}") {
            return Err(MapError::Invalid(format!(
                "{}: writing the faces layout needs an output pattern with {{face}} (e.g. -o env_{{face}}.hdr)",
                path.display()
            )));
        }
        return face_paths(&s);
    }
    Ok(vec![path.to_path_buf()])
}

/// Encode a map for writing: one `(path, bytes)` per output file (six for faces). The format
/// comes from each path's extension.
pub fn encode_map(map: &EnvMap, path: &Path, opts: &WriteOptions) -> Result<Vec<(PathBuf, Vec<u8>)>, MapError> {
    let paths = output_paths(path, map.layout())?;
    let mut out = Vec::with_capacity(paths.len());
    for (p, im) in paths.into_iter().zip(map.images()) {
        let fmt: ImageFormat = io::output_format(&p)?;
        let bytes = io::encode_image(im, fmt, opts)?;
        out.push((p, bytes));
    }
    Ok(out)
}

/// Read a map the way `shlight project`'s input options describe it, and check its texels:
/// `input` one image file (in `layout`, or detected from the aspect ratio) or a path with
/// `{face}`, or else `faces` (six files `px,nx,py,ny,pz,nz` or a `{face}` pattern; `layout` must
/// then be None or faces). NaN/infinite and negative texels are an error naming the file (the
/// face's file for six faces) unless `fix`, which zeroes them ([`sanitize`]) and reports how many.
/// The check is the readers' own where they made it ([`io::ReadImage::all_valid`]), a pass of
/// [`sanitize`] otherwise.
pub fn load_input(input: Option<&Path>, faces: Option<&str>, layout: Option<Layout>, fix: bool) -> Result<(EnvMap, SanitizeReport), MapError> {
    let ((mut map, all_valid), files) = match (faces, input) {
        (Some(_), Some(p)) => {
            return Err(MapError::Invalid(format!("give either an input file ({}) or --faces, not both", p.display())));
        }
        (None, None) => return Err(MapError::Invalid("no input map: give a file, or --faces px,nx,py,ny,pz,nz".into())),
        (Some(spec), None) => {
            if let Some(l) = layout.filter(|&l| l != Layout::Faces) {
                return Err(MapError::Invalid(format!("--faces is the faces layout; --layout {l} does not fit it")));
            }
            let paths = face_paths(spec)?;
            (load_faces_checked(&paths)?, paths)
        }
        (None, Some(p)) => {
            let s = p.to_string_lossy();
            let paths = if s.contains("{face}") { face_paths(&s)? } else { vec![p.to_path_buf()] };
            (load_map_checked(p, layout)?, paths)
        }
    };
    // The readers checked every texel as they decoded it (in cache): nothing to find.
    if all_valid {
        return Ok((map, SanitizeReport::default()));
    }
    match sanitize(&mut map, fix) {
        Ok(rep) => Ok((map, rep)),
        Err(e) => {
            let face = match &e {
                MapError::BadTexels { face, .. } => *face,
                _ => None,
            };
            Err(e.with_file(&files[face.unwrap_or(0).min(files.len() - 1)]))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Image;

    fn write(dir: &Path, name: &str, im: &Image) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, io::pfm::encode(im)).unwrap();
        p
    }

    #[test]
    fn load_input_names_the_file_of_a_bad_texel() {
        let dir = std::env::temp_dir().join(format!("shlight-load-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut im = Image::new(8, 4).unwrap();
        im.data_mut().fill(0.5);
        let good = write(&dir, "good.pfm", &im);
        let (m, rep) = load_input(Some(&good), None, None, false).unwrap();
        assert_eq!((m.layout(), rep), (Layout::LatLong, SanitizeReport::default()));
        im.set(2, 1, [f32::NAN, 0.0, 0.0]);
        let bad = write(&dir, "bad.pfm", &im);
        let e = load_input(Some(&bad), None, None, false).unwrap_err().to_string();
        assert!(e.starts_with(&bad.display().to_string()) && e.contains("NaN or infinite") && e.contains("--sanitize"), "{e}");
        let (m, rep) = load_input(Some(&bad), None, None, true).unwrap();
        assert_eq!((rep.non_finite, m.images()[0].get(2, 1)), (1, [0.0; 3]));
        // Six faces: the bad face's file is named.
        let mut f = Image::new(4, 4).unwrap();
        f.data_mut().fill(1.0);
        for face in CubeFace::ALL {
            write(&dir, &format!("env_{}.pfm", face.short_name()), &f);
        }
        f.set(0, 0, [-1.0, 0.0, 0.0]);
        let ny = write(&dir, "env_ny.pfm", &f);
        let pattern = dir.join("env_{face}.pfm").display().to_string();
        let e = load_input(None, Some(&pattern), None, false).unwrap_err().to_string();
        assert!(e.starts_with(&ny.display().to_string()) && e.contains("negative") && e.contains("of face ny"), "{e}");
        assert_eq!(load_input(Some(Path::new(&pattern)), None, None, true).unwrap().1.negative, 1);
        assert!(load_input(None, Some(&pattern), Some(Layout::LatLong), false).unwrap_err().to_string().contains("does not fit"));
        assert!(load_input(Some(&good), Some(&pattern), None, false).unwrap_err().to_string().contains("not both"));
        assert!(load_input(None, None, None, false).unwrap_err().to_string().starts_with("no input map"));
        let e = load_input(Some(&dir.join("missing.hdr")), None, None, false).unwrap_err();
        assert!(matches!(e, MapError::Io { .. }), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
