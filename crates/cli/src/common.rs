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

/// [`write_output`] for a command's result, saying on stderr what went to a file
/// ("wrote PATH: WHAT"); nothing is said when the result goes to stdout.
pub fn write_result(path: Option<&Path>, bytes: &[u8], what: &str) -> Result<()> {
    write_output(path, bytes)?;
    if let Some(p) = path.filter(|p| p.as_os_str() != "-") {
        eprintln!("wrote {}: {what}", p.display());
    }
    Ok(())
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

/// Atomic file write: temp file + fsync + rename (an [`Outputs`] of one file).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut out = Outputs::new();
    out.stage(path, bytes)?;
    out.commit()
}

/// Every temporary file staged and not yet renamed or removed, process-wide: what the signal
/// handler deletes on SIGINT/SIGTERM/SIGHUP before exiting (see [`remove_staged_files`]).
static STAGED: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

fn staged() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    STAGED.lock().unwrap_or_else(|p| p.into_inner())
}

/// Delete every staged temporary file (called from the signal handler and on failure).
pub fn remove_staged_files() {
    for p in staged().drain(..) {
        let _ = std::fs::remove_file(p);
    }
}

/// The output files of one command, written all or nothing: [`Outputs::stage`] writes each to
/// a temporary sibling (and syncs it), [`Outputs::commit`] renames them all into place once every
/// one was written. Dropping the set without committing (an error, a panic) deletes the
/// temporaries, so a failing command leaves no output and no temporary file, and earlier versions
/// of the outputs stay intact. The only window left is a failed rename between two renames of
/// the commit (the file system refusing a rename in a folder it just let us write into).
#[derive(Default)]
pub struct Outputs {
    /// (temporary, final) paths, in staging order.
    files: Vec<(PathBuf, PathBuf)>,
}

impl Outputs {
    pub fn new() -> Self {
        Self::default()
    }

    /// Write `bytes` to the temporary sibling of `path` now; `path` appears at [`commit`](Self::commit).
    pub fn stage(&mut self, path: &Path, bytes: &[u8]) -> Result<()> {
        if self.files.iter().any(|(_, p)| p == path) {
            bail!("{}: the command would write this file twice", path.display());
        }
        if path.is_dir() {
            bail!("cannot write {}: it is a folder", path.display());
        }
        let tmp = temp_path(path);
        staged().push(tmp.clone());
        let res = (|| -> std::io::Result<()> {
            let mut f = std::fs::File::create(&tmp)?;
            f.write_all(bytes)?;
            f.sync_all()
        })();
        self.files.push((tmp, path.to_path_buf()));
        res.map_err(|e| anyhow!("cannot write {}: {e}", path.display()))
    }

    /// Whether nothing was staged.
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// Rename every staged file into place.
    pub fn commit(mut self) -> Result<()> {
        for (tmp, path) in std::mem::take(&mut self.files) {
            let res = std::fs::rename(&tmp, &path);
            staged().retain(|p| p != &tmp);
            if let Err(e) = res {
                let _ = std::fs::remove_file(&tmp);
                return Err(anyhow!("cannot write {}: {e}", path.display()));
            }
        }
        Ok(())
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        let mut all = staged();
        for (tmp, _) in self.files.drain(..) {
            let _ = std::fs::remove_file(&tmp);
            all.retain(|p| p != &tmp);
        }
    }
}

/// A usage error: an option value that does not parse or does not fit the other options. The
/// top level prints it like any error but exits with 2, as clap does for an unknown option.
#[derive(Debug)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

/// `usage!("--size {s}: ...")`: an [`anyhow::Error`] that is a [`UsageError`] (exit 2).
#[macro_export]
macro_rules! usage {
    ($($t:tt)*) => { anyhow::Error::new($crate::common::UsageError(format!($($t)*))) };
}

/// `bail_usage!(...)`: return a [`usage!`] error.
#[macro_export]
macro_rules! bail_usage {
    ($($t:tt)*) => { return Err($crate::usage!($($t)*)) };
}

/// Whether an error (anywhere in its chain) is a usage error.
pub fn is_usage_error(e: &anyhow::Error) -> bool {
    e.chain().any(|c| c.downcast_ref::<UsageError>().is_some())
}

/// Read and validate a coefficient file; errors name the file.
pub fn read_coeffs(path: &Path) -> Result<CoeffsFile> {
    CoeffsFile::read(path).map_err(|e| anyhow!("{e}"))
}

/// A `--brdf` spec's error: a table file that cannot be read or parsed is a failure (1), a spec
/// that does not parse a usage error (2).
pub fn brdf_error(spec: &str, e: shlight_glossy::GlossyError) -> anyhow::Error {
    match e {
        shlight_glossy::GlossyError::File { .. } => anyhow!("--brdf {spec}: {e}"),
        e => usage!("--brdf: {e}"),
    }
}

/// Parse `N` comma-separated finite numbers, for options like `--dir x,y,z`.
pub fn parse_floats<const N: usize>(what: &str, s: &str) -> Result<[f64; N]> {
    let v = parse_float_list(what, s)?;
    if v.len() != N {
        bail_usage!("{what} needs {N} comma-separated numbers, got {} in '{s}'", v.len());
    }
    Ok(v.try_into().expect("length checked"))
}

/// Parse a comma-separated list of finite numbers.
pub fn parse_float_list(what: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|t| {
            let t = t.trim();
            let v: f64 = t.parse().map_err(|_| usage!("{what}: '{t}' is not a number (in '{s}')"))?;
            if !v.is_finite() {
                bail_usage!("{what}: '{t}' is not finite");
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
    shlight_sh::rotation::parse_spec(spec).map_err(|e| usage!("{e}"))
}

/// The PNG tone map of every command that writes images (`--tone-map`; `none` is a hidden
/// alias of `clamp`, as [`ToneMap`](shlight_maps::io::ToneMap) reads it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ToneMapArg {
    /// Clip to [0, 1] after the exposure.
    #[value(alias = "none")]
    Clamp,
    /// x / (1 + x).
    Reinhard,
    /// The ACES filmic curve (Narkowicz's fit).
    Aces,
}

impl From<ToneMapArg> for shlight_maps::io::ToneMap {
    fn from(t: ToneMapArg) -> Self {
        match t {
            ToneMapArg::Clamp => shlight_maps::io::ToneMap::Clamp,
            ToneMapArg::Reinhard => shlight_maps::io::ToneMap::Reinhard,
            ToneMapArg::Aces => shlight_maps::io::ToneMap::Aces,
        }
    }
}

/// The environment-map layouts every `--layout` (the map read) and `--to` (the map written)
/// takes, spelled out in `--help` ([possible values: …]); the other names
/// [`Layout`](shlight_maps::Layout) reads (`probe`, `cross`, `cube`, `equirect`, …) are accepted
/// as hidden aliases, in any case. The value is the text as given (parse it with `Layout`).
pub fn layout_names() -> clap::builder::PossibleValuesParser {
    use clap::builder::PossibleValue as V;
    clap::builder::PossibleValuesParser::new([
        V::new("angular").alias("probe"),
        V::new("mirrorball").aliases(["mirror-ball", "sphere"]),
        V::new("vcross").alias("cross"),
        V::new("hcross"),
        V::new("faces").alias("cube"),
        V::new("latlong").aliases(["equirect", "equirectangular"]),
    ])
}

/// [`layout_names`] read as a [`Layout`](shlight_maps::Layout).
pub fn layout_parser() -> impl clap::builder::TypedValueParser<Value = shlight_maps::Layout> {
    use clap::builder::TypedValueParser;
    layout_names().try_map(|s| s.parse::<shlight_maps::Layout>().map_err(|e| e.to_string()))
}

/// The deprecated spellings in a command line: one line `warning: --old is deprecated, use
/// --new` for each option spelled with a hidden alias of the (sub)command it belongs to (the old
/// names kept for one release: see docs/cli.md). The subcommand path is followed through the
/// leading words that name subcommands; everything after `--` is left alone.
pub fn deprecation_warnings(root: &clap::Command, args: &[std::ffi::OsString]) -> Vec<String> {
    let mut cmd = root;
    let mut in_leaf = false;
    let mut out = Vec::new();
    for a in args.iter().skip(1) {
        let Some(s) = a.to_str() else { continue };
        if s == "--" {
            break;
        }
        if let Some(flag) = s.strip_prefix("--") {
            let name = flag.split_once('=').map_or(flag, |(n, _)| n);
            let owner = cmd.get_arguments().find(|arg| arg.get_all_aliases().is_some_and(|al| al.contains(&name)));
            if let Some(long) = owner.and_then(|arg| arg.get_long()) {
                out.push(format!("warning: --{name} is deprecated, use --{long}"));
            }
        } else if !in_leaf && !s.starts_with('-') {
            match cmd.find_subcommand(s) {
                Some(sub) => cmd = sub,
                None => in_leaf = true,
            }
        }
    }
    out
}

/// The default `--gain` of every difference image (`render-sphere --what diff`, `shrm
/// render-sphere --what diff|panel`): |a − b| × 10, as R&H 2001's difference figures.
pub const DIFF_GAIN: f32 = 10.0;
