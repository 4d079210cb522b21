//! `shlight project`: an environment map (any layout, any image format) to SH coefficients.
//! Also the map-input options and helpers `reconstruct` and `convert` share.
use crate::{usage, bail_usage};
use crate::common::{parse_rotation_spec, write_result};
use anyhow::{anyhow, Context, Result};
use shlight_maps::project::{progress_total, Method, ProjectOptions};
use shlight_maps::{EnvMap, Layout};
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::window::WindowSpec;
use shlight_sh::{ShCoeffs, MAX_LMAX};
use std::io::IsTerminal;
use std::path::PathBuf;

/// clap value parser for `--layout`/`--to`.
pub fn parse_layout(s: &str) -> std::result::Result<Layout, String> {
    s.parse::<Layout>().map_err(|e| e.to_string())
}

/// The input map options shared by `project` and `convert`.
#[derive(clap::Args, Clone, Debug)]
pub struct MapInput {
    /// The environment map: .hdr, .exr, .pfm, .png or .jpg (a path with `{face}` is six faces).
    pub input: Option<PathBuf>,
    /// Layout of the input (default: from the aspect ratio: 1:1 angular, 3:4 vcross, 4:3 hcross,
    /// 2:1 latlong; a mirror ball must be named).
    #[arg(long, value_parser = crate::common::layout_parser(), ignore_case = true)]
    pub layout: Option<Layout>,
    /// Six cube faces in OpenGL order: px.hdr,nx.hdr,py.hdr,ny.hdr,pz.hdr,nz.hdr, or a pattern
    /// with {face} standing for px nx py ny pz nz (e.g. env_{face}.exr).
    #[arg(long, value_name = "LIST|PATTERN")]
    pub faces: Option<String>,
    /// Set NaN/infinite texels to black and negative values to zero (reported on stderr)
    /// instead of failing.
    #[arg(long)]
    pub sanitize: bool,
}

impl MapInput {
    /// A name for the input (the file name, or the faces spec).
    pub fn name(&self) -> String {
        match (&self.faces, &self.input) {
            (Some(f), _) => f.clone(),
            (None, Some(p)) => p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| p.display().to_string()),
            (None, None) => String::new(),
        }
    }

    /// Read the map and check (or sanitize) its texels; every error names the file.
    pub fn load(&self) -> Result<EnvMap> {
        let (map, rep) = shlight_maps::load::load_input(self.input.as_deref(), self.faces.as_deref(), self.layout, self.sanitize)
            .map_err(|e| anyhow!("{e}"))?;
        if let Some(m) = rep.message(&self.name(), "--sanitize") {
            eprintln!("shlight: {m}");
        }
        Ok(map)
    }
}

/// A progress bar on stderr over `total` rows, only when stderr is a terminal.
pub fn progress_bar(total: usize, what: &str) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} rows ({eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    Some(bar)
}

/// Apply a `--window` spec; report deringing on stderr; returns the window's description.
pub fn apply_window(coeffs: ShCoeffs, spec: Option<&str>) -> Result<(ShCoeffs, Option<String>)> {
    let Some(spec) = spec else { return Ok((coeffs, None)) };
    let spec: WindowSpec = spec.parse().map_err(|e| usage!("--window: {e}"))?;
    let w = spec.apply(&coeffs).map_err(|e| anyhow!("--window {spec}: {e}"))?;
    if let Some(rep) = &w.dering {
        eprintln!(
            "shlight: dering chose {} (minimum over the sphere per channel: {:?} -> {:?})",
            rep.window, rep.min_before, rep.min_after
        );
    }
    Ok((w.coeffs, Some(w.window.to_string())))
}

/// Project an environment map onto SH: writes a coefficient file (quantity "radiance").
///
/// Every texel is weighted by its exact solid angle (docs/formats.md). Runs on all cores
/// (RAYON_NUM_THREADS to limit); the result does not depend on the thread count.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight project data/probes/grace_probe.hdr --lmax 2 -o grace.json\n  \
shlight project env.exr --layout latlong --lmax 8 --rotate axis-angle:0,1,0,90 --window hanning -o env.json\n  \
shlight project --faces sky_{face}.hdr --lmax 4 -o sky.json\n  \
shlight project ball.png --layout mirrorball --lmax 2 --sanitize -o ball.json")]
pub struct Args {
    #[command(flatten)]
    pub map: MapInput,
    /// Highest degree l (bands = lmax+1).
    #[arg(long)]
    pub lmax: usize,
    /// Rotate the environment first: axis-angle:ax,ay,az,DEG | euler-zyz:A,B,C (degrees,
    /// R = Rz(A)·Ry(B)·Rz(C)) | quaternion:w,x,y,z | matrix:m00,…,m22. A light at d moves to R d.
    /// Default: no rotation.
    #[arg(long, allow_hyphen_values = true)]
    pub rotate: Option<String>,
    /// Window the coefficients against ringing: none, hanning[:w=W], lanczos[:w=W], sinc4[:w=W],
    /// gaussian[:t=T], laplacian[:lambda=L], dering[:family=F]. Default: none.
    #[arg(long)]
    pub window: Option<String>,
    /// Projection algorithm: auto (separable for lat-long maps, per-texel otherwise),
    /// per-texel, separable. All give the same result to rounding.
    #[arg(long, default_value = "auto", value_parser = ["auto", "per-texel", "separable"])]
    pub method: String,
    /// Output coefficient file (default: stdout).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    if a.lmax > MAX_LMAX {
        bail_usage!("--lmax {} is out of range (supported: 0..={MAX_LMAX})", a.lmax);
    }
    let rotation = a.rotate.as_deref().map(parse_rotation_spec).transpose()?;
    // Check the window spec before the (possibly long) projection.
    if let Some(w) = &a.window {
        w.parse::<WindowSpec>().map_err(|e| usage!("--window: {e}"))?;
    }
    let map = a.map.load()?;
    let method = match a.method.as_str() {
        "per-texel" => Method::PerTexel,
        "separable" => Method::Separable,
        _ => Method::Auto,
    };
    let bar = progress_bar(progress_total(&map), "projecting");
    let cb = |rows: usize| {
        if let Some(b) = &bar {
            b.inc(rows as u64);
        }
    };
    let opts = ProjectOptions { lmax: a.lmax, rotation, method, progress: Some(&cb), cancelled: None };
    let coeffs = shlight_maps::project(&map, &opts).map_err(|e| anyhow!("{}: {e}", a.map.name()))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let (coeffs, window) = apply_window(coeffs, a.window.as_deref())?;
    let mut file = CoeffsFile::new(coeffs, "radiance");
    file.source = Some(a.map.name());
    let (w, h) = map.size();
    file.extra.insert("layout".into(), serde_json::json!(map.layout().name()));
    file.extra.insert("map_size".into(), serde_json::json!([w, h]));
    if let Some(r) = &a.rotate {
        file.extra.insert("rotation".into(), serde_json::json!(r));
    }
    if let Some(wd) = window {
        file.extra.insert("window".into(), serde_json::json!(wd));
    }
    let what = format!("radiance coefficients, lmax {}, {} channel(s)", file.coeffs.lmax(), file.coeffs.channels());
    write_result(a.output.as_deref(), file.to_json_string().as_bytes(), &what).with_context(|| "writing the coefficient file".to_string())
}
