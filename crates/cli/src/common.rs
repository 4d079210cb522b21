//! Helpers every command shares: atomic output, reading coefficient files, list parsing.
use anyhow::{anyhow, bail, Context, Result};
use shlight_sh::coeffs_file::CoeffsFile;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `bytes` to `path` atomically (a temporary file in the same folder, then a rename), or to
/// stdout when `path` is `None` or `-`. A failed or interrupted command never leaves a partial file.
pub fn write_output(path: Option<&Path>, bytes: &[u8]) -> Result<()> {
    match path {
        None => write_stdout(bytes),
        Some(p) if p.as_os_str() == "-" => write_stdout(bytes),
        Some(p) => write_atomic(p, bytes),
    }
}

fn write_stdout(bytes: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(bytes).and_then(|_| out.flush()).context("cannot write to stdout")
}

/// The temporary sibling of `path` used while writing it.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Atomic file write: temp file + fsync + rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temp_path(path);
    let res = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = res {
        let _ = std::fs::remove_file(&tmp);
        return Err(anyhow!("cannot write {}: {e}", path.display()));
    }
    Ok(())
}

/// Read and validate a coefficient file; errors name the file.
pub fn read_coeffs(path: &Path) -> Result<CoeffsFile> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    CoeffsFile::from_json_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// Parse `N` comma-separated finite numbers, for options like `--dir x,y,z`.
pub fn parse_floats<const N: usize>(what: &str, s: &str) -> Result<[f64; N]> {
    let v = parse_float_list(what, s)?;
    if v.len() != N {
        bail!("{what} needs {N} comma-separated numbers, got {} in '{s}'", v.len());
    }
    Ok(v.try_into().expect("length checked"))
}

/// Parse a comma-separated list of finite numbers.
pub fn parse_float_list(what: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|t| {
            let t = t.trim();
            let v: f64 = t.parse().map_err(|_| anyhow!("{what}: '{t}' is not a number (in '{s}')"))?;
            if !v.is_finite() {
                bail!("{what}: '{t}' is not finite");
            }
            Ok(v)
        })
        .collect()
}

/// Parse a rotation spec shared by every command with `--rotate`:
/// `axis-angle:ax,ay,az,DEG`, `euler-zyz:A,B,C` (degrees, R = Rz(A)·Ry(B)·Rz(C)),
/// `quaternion:w,x,y,z`, or `matrix:m00,m01,…,m22` (row-major, acting on column vectors);
/// the short forms `axis:`, `zyz:` and `quat:` are accepted too.
/// The result rotates the environment: a light at direction d moves to R d.
pub fn parse_rotation_spec(spec: &str) -> Result<shlight_sh::rotation::Mat3> {
    shlight_sh::rotation::parse_spec(spec).map_err(|e| anyhow!("{e}"))
}
