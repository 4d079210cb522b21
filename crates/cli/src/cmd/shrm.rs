//! `shlight shrm`: SH reflection maps (Ramamoorthi & Hanrahan 2002) for glossy BRDFs: build,
//! evaluate, render spheres against brute force, export per-coefficient images. A build is
//! `shlight_render::shrm_build` (which `shlight.shrm_build` runs too).
use crate::{usage, bail_usage};
use crate::common::{layout_parser, Outputs, parse_floats, parse_rotation_spec, read_coeffs, write_output, ToneMapArg};
use anyhow::{anyhow, bail, Result};
use serde_json::json;
use shlight_glossy::reference::{brute_force_many, Environment};
use shlight_glossy::shrm::Shrm;
use shlight_glossy::Brdf;
use shlight_maps::io::{encode_image, output_format, ToneMap, WriteOptions};
use shlight_maps::load::encode_map;
use shlight_maps::{EnvMap, Layout};
use shlight_render::figures::{difference, AUTO_EXPOSURE_KEY};
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_render::mesh::{trace_primary, Scene};
use shlight_render::perspective::PerspectiveCamera;
use shlight_render::shrm_build::{plan_shrm_build_timed, reference_environment, Level, ShrmBuildOptions, ShrmLight, ShrmMessage, Steps};
use shlight_render::spelling::Spelling;
use shlight_render::GBuffer;
use shlight_sh::irradiance::LUMINANCE;
use shlight_transfer::progress::Silent;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// SH reflection maps: coefficient maps B_pq over the normal (or the reflection vector) for an
/// isotropic BRDF under an environment, prefiltered in frequency space; see docs/glossy.md.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  shlight shrm build data/probes/grace_probe.hdr --brdf phong:s=32 -o grace_phong32.shrm\n  shlight shrm render-sphere grace_phong32.shrm --map data/probes/grace_probe.hdr --what panel -o panel.png")]
pub struct Args {
    #[command(subcommand)]
    cmd: Sub,
}

#[derive(clap::Subcommand)]
enum Sub {
    Build(BuildArgs),
    Eval(EvalArgs),
    RenderSphere(SphereArgs),
    ExportCubemaps(ExportArgs),
}

/// Build a reflection map (.shrm) from an environment map or radiance coefficients.
///
/// BRDF specs: lambert[:albedo=A], phong:s=S[,cosine=1], blinn:s=S, ggx:alpha=A[,f0=F],
/// beckmann:alpha=A[,f0=F], table:file=PATH; each also takes
/// frame=normal|reflection|reflection-normal (docs/glossy.md). Orders
/// left out are chosen for --epsilon from the BRDF's coefficients and this lighting's own
/// coefficients, per direction (see --epsilon); they are printed with the estimates, and the
/// time of every step is printed at the end (the steps add up to the total).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight shrm build data/probes/probulator_grace_latlong.hdr --brdf phong:s=32 -o grace_phong32.shrm\n  \
    shlight shrm build grace_probe.hdr --brdf phong:s=32 -o grace_phong32.shrm\n  \
    shlight shrm build env.json --brdf ggx:alpha=0.3,f0=0.04 --lmax 16 --view-lmax 3 --grid 64 -o ggx.shrm\n  \
    shlight shrm build grace_probe.hdr --brdf phong:s=8 --grid 16 --reference --reference-env 64 -o ref.shrm")]
struct BuildArgs {
    /// Environment map (.hdr, .exr, .pfm, .png, …) or radiance coefficient file (.json).
    input: PathBuf,
    /// Layout of the input map (default: from its aspect ratio).
    #[arg(long, value_parser = crate::common::layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// The BRDF (see above).
    #[arg(long)]
    brdf: String,
    /// Lighting degree P_L (default: chosen for --epsilon).
    #[arg(long)]
    lmax: Option<usize>,
    /// View degree P_B (default: chosen for --epsilon).
    #[arg(long)]
    view_lmax: Option<usize>,
    /// Grid steps N over [0, π]: the map has N+1 rows in α and 2N columns in β (default: chosen
    /// for --epsilon).
    #[arg(long, value_name = "N", alias = "size")]
    grid: Option<usize>,
    /// Rotate the lighting first (the environment turned by R: a light at d moves to R d):
    /// axis-angle:ax,ay,az,DEG | euler-zyz:A,B,C | quaternion:w,x,y,z | matrix:m00,…,m22.
    /// Default: no rotation.
    #[arg(long, allow_hyphen_values = true)]
    rotate: Option<String>,
    /// Target of the automatic choice, per direction: over (axis, view) pairs (axes uniformly
    /// over the sphere, views uniformly in the map's view coordinate, as a sphere image's
    /// pixels; luminance), the mean relative error |error| / max(value, 0.1 % of the peak) is at
    /// most EPSILON and the largest error at most EPSILON/3 of the map's peak, as estimated from
    /// this lighting's coefficients and the BRDF's up to view degree 16 (the lighting and the
    /// view truncation and the grid's interpolation), and the relative RMS error at most
    /// 2·EPSILON/3. View degrees above 16 are not in the estimate: GGX and Beckmann (and
    /// Blinn–Phong in the reflection frame) still miss the largest-error target by that: at the
    /// default 0.03, GGX/Beckmann maps (which factor Schlick's F(N·V) out of the view series)
    /// meet the 3 % mean at alpha 0.3–0.5, not always at 0.1 (2.6–4.3 %), and their largest
    /// error is 3.7–11 % of the peak on the lat-long Grace probe and 25–80 % on probes with
    /// small bright sources, at grazing views, where no view degree a map can store brings it
    /// to 1 % (measured: docs/glossy.md, "Default accuracy" and "Largest error against view
    /// degree"; the build then warns).
    #[arg(long, default_value_t = shlight_glossy::brdf_sh::DEFAULT_EPSILON)]
    epsilon: f64,
    /// Storage budget of an automatically chosen map, in MiB (when ε cannot be met within it,
    /// the smallest estimated error that fits is taken, with a warning).
    #[arg(long, default_value_t = 256.0)]
    max_mib: f64,
    /// Build the same maps by brute-force angular prefiltering instead (slow: every texel ×
    /// every view node × every environment texel).
    #[arg(long)]
    reference: bool,
    /// With --reference: resample the environment to a lat-long map of 2N×N first.
    #[arg(long, value_name = "N")]
    reference_env: Option<usize>,
    /// With --reference: extra view nodes against aliasing (see docs/glossy.md).
    #[arg(long, default_value_t = 6)]
    reference_view_extra: usize,
    /// Output .shrm file.
    #[arg(short, long)]
    output: PathBuf,
}

/// Evaluate a reflection map at (normal, view) pairs; prints JSON. With --brute-force MAP, also
/// the brute-force value of the same BRDF under that map, and the relative difference.
#[derive(clap::Args)]
#[command(after_help = "Example (from the repository root):\n  shlight shrm build data/probes/probulator_grace_latlong.hdr --brdf phong:s=32 -o phong32.shrm\n  shlight shrm eval phong32.shrm --normal 0,0,1 --view 0.3,0,1 --normal 0,1,0 --view 0,1,1")]
struct EvalArgs {
    /// The .shrm file.
    shrm: PathBuf,
    /// Unit normals (normalized here), one per pair.
    #[arg(long, allow_hyphen_values = true, required = true)]
    normal: Vec<String>,
    /// Directions toward the eye, one per --normal.
    #[arg(long, allow_hyphen_values = true, required = true)]
    view: Vec<String>,
    /// Environment map for brute-force values (every texel of the map as given, as
    /// `render-sphere` without --env-size).
    #[arg(long)]
    brute_force: Option<PathBuf>,
    #[arg(long, value_parser = crate::common::layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// Output file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Render a sphere with a reflection map (orthographic camera at +z looking down −z, as
/// `shlight render-sphere`); with --map, also the brute-force reference and the difference.
/// With --mesh, a mesh instead (the default camera of `shlight render`: from +z, 30° field of
/// view; unshadowed, like `shlight render --mode shrm`), with the same reference.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight shrm build data/probes/probulator_grace_latlong.hdr --brdf phong:s=32 -o grace_phong32.shrm\n  \
    shlight shrm render-sphere grace_phong32.shrm --map data/probes/probulator_grace_latlong.hdr --what panel --size 48 --env-size 32 -o panel.png\n  \
    shlight shrm render-sphere grace_phong32.shrm -o sphere.png\n  \
    shlight shrm render-sphere grace_phong32.shrm --map grace_probe.hdr --what panel -o panel.png\n  \
    shlight shrm render-sphere grace_phong32.shrm --mesh bunny.ply --map grace_probe.hdr --what panel -o bunny.png\n\n\
--what: shrm (default), reference, diff (|shrm − reference| × --gain) or panel (the three side by side).\n\
The reference sums BRDF × radiance over every texel of the map as given (as `shrm eval --brute-force`);\n\
--env-size N resamples the map to lat-long 2N×N first, for speed (a 1000×1000 probe has 785 000 texels),\n\
and the difference then includes that resampling.")]
struct SphereArgs {
    /// The reflection map (.shrm, from `shlight shrm build`).
    shrm: PathBuf,
    /// Environment map for the reference (the one the map was built from).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Layout of --map: angular, mirrorball, vcross, hcross, faces, latlong (default: from its
    /// aspect ratio).
    #[arg(long, value_parser = crate::common::layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// What to draw: shrm, reference (brute force, needs --map), diff (|shrm − reference| ×
    /// --gain) or panel (the three side by side).
    #[arg(long, default_value = "shrm", value_parser = ["shrm", "reference", "diff", "panel"])]
    what: String,
    /// Image size in pixels (square).
    #[arg(long, default_value_t = 256)]
    size: usize,
    /// Render this mesh (.obj, .ply, .gltf, .glb) instead of the unit sphere.
    #[arg(long)]
    mesh: Option<PathBuf>,
    /// Resample the reference's environment to lat-long 2N×N first, for speed (default: the
    /// map as given, every texel).
    #[arg(long, value_name = "N")]
    env_size: Option<usize>,
    /// Gain of the difference image (|shrm − reference| × GAIN), as `shlight render-sphere`.
    #[arg(long, default_value_t = crate::common::DIFF_GAIN)]
    gain: f32,
    /// PNG exposure in stops (default: the map's mean radiance maps to 0.4).
    #[arg(long, allow_hyphen_values = true)]
    exposure: Option<f32>,
    /// PNG tone map.
    #[arg(long, value_enum, default_value = "clamp", alias = "tonemap")]
    tone_map: ToneMapArg,
    /// Print the relative RMS and max difference against the reference as JSON on stdout.
    #[arg(long)]
    stats: bool,
    /// Output image (.png, .hdr, .exr, .pfm).
    #[arg(short, long)]
    output: PathBuf,
}

/// Write every coefficient map B_pq as an image in an environment-map layout. Each texel holds
/// B_pq at its direction in that direction's (α, β) frame (docs/formats.md); maps with q ≠ 0 are
/// signed, so prefer .exr or .pfm (.hdr and .png clip negative values, with a warning).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight shrm build data/probes/probulator_grace_latlong.hdr --brdf phong:s=8 -o phong8.shrm\n  \
    shlight shrm export-cubemaps phong8.shrm --size 16 -o 'phong8_{coef}_{face}.exr'\n  \
    shlight shrm export-cubemaps ggx.shrm -o 'ggx_{coef}_{face}.exr'\n  \
    shlight shrm export-cubemaps ggx.shrm --to vcross --size 64 -o 'ggx_{coef}.pfm'\n\n\
{coef} becomes pPqQ (e.g. p2q-1, index p(p+1)+q); {face} (faces layout) px nx py ny pz nz.")]
struct ExportArgs {
    shrm: PathBuf,
    /// Output layout.
    #[arg(long, default_value = "faces", value_parser = layout_parser(), ignore_case = true, alias = "layout")]
    to: Layout,
    /// Size of each image written: WxH, or N (the face size for cube layouts, the height of a
    /// 2N×N lat-long, the diameter of a disc map; N at most 4096).
    #[arg(long, default_value = "64")]
    size: String,
    /// Output pattern with {coef} (and {face} for faces).
    #[arg(short, long)]
    output: String,
}

pub fn run(a: Args) -> Result<()> {
    match a.cmd {
        Sub::Build(b) => run_build(b),
        Sub::Eval(e) => run_eval(e),
        Sub::RenderSphere(s) => run_sphere(s),
        Sub::ExportCubemaps(x) => run_export(x),
    }
}

/// Read an environment map (layout from --layout or the aspect ratio; `{face}` patterns too).
fn load_map(path: &Path, layout: Option<&str>) -> Result<EnvMap> {
    let layout = match layout {
        Some(l) => Some(l.parse::<Layout>().map_err(|e| usage!("--layout: {e}"))?),
        None => None,
    };
    shlight_maps::load::load_map(path, layout).map_err(|e| anyhow!("{}", e.with_file(path)))
}

fn is_json(p: &Path) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

fn run_build(a: BuildArgs) -> Result<()> {
    let mut steps = Steps::start();
    let brdf = Brdf::parse(&a.brdf).map_err(|e| crate::common::brdf_error(&a.brdf, e))?;
    if a.output.extension().and_then(|e| e.to_str()) != Some("shrm") {
        bail!("{}: the output must be a .shrm file", a.output.display());
    }
    let rotation = a.rotate.as_deref().map(parse_rotation_spec).transpose().map_err(|e| usage!("--rotate: {e}"))?;
    // The library's own check names the option `size` (its Python name); here it is --grid.
    if let Some(n) = a.grid.filter(|n| !(2..=4096).contains(n)) {
        bail_usage!("--grid {n} is out of range (2..=4096 grid steps)");
    }
    let opts = ShrmBuildOptions {
        brdf,
        lmax: a.lmax,
        view_lmax: a.view_lmax,
        size: a.grid,
        rotation,
        epsilon: a.epsilon,
        max_mib: a.max_mib,
        reference: a.reference,
        reference_env: a.reference_env,
        reference_view_extra: a.reference_view_extra,
        strict_budget: false,
        spelling: Spelling::Cli,
    };
    let name = a.input.display().to_string();
    opts.check(!is_json(&a.input), &name)?;
    let light = if is_json(&a.input) {
        let f = read_coeffs(&a.input)?;
        ShrmLight::Coeffs { coeffs: f.coeffs, quantity: f.quantity }
    } else {
        ShrmLight::Map(load_map(&a.input, a.layout.as_deref())?)
    };
    let say = |m: &ShrmMessage| match m.level {
        Level::Info => eprintln!("shrm: {}", m.text),
        Level::Note => eprintln!("shrm: note: {}", m.text),
        Level::Warning => eprintln!("shrm: warning: {}", m.text),
    };
    steps.lap("read");
    let plan = plan_shrm_build_timed(&opts, light, &name, &name, &Silent, steps)?;
    plan.messages.iter().for_each(say);
    let built = plan.build(&Silent)?;
    let mut steps = built.steps;
    write_output(Some(&a.output), &built.shrm.to_bytes())?;
    steps.lap("write");
    // Every step from the start of the command: the total is its wall time.
    let how = if opts.reference { "brute-force build" } else { "frequency-space build" };
    eprintln!("shrm: {how}: {}", steps.describe());
    Ok(())
}

fn read_shrm(p: &Path) -> Result<Shrm> {
    Shrm::read(p).map_err(|e| anyhow!("{e}"))
}

fn unit(what: &str, s: &str) -> Result<[f64; 3]> {
    let v = parse_floats::<3>(what, s)?;
    shlight_sh::normalize_dir(v).map_err(|e| anyhow!("{what} '{s}': {e}"))
}

/// The BRDF of a map's header, re-parsed (a table is read again and its hash checked).
fn header_brdf(shrm: &Shrm, path: &Path) -> Result<Brdf> {
    Brdf::parse(&shrm.brdf).map_err(|e| anyhow!("{}: the map's BRDF cannot be rebuilt for the reference: {e}", path.display()))
}

fn reference_env(map_path: &Path, layout: Option<&str>, env_size: Option<usize>) -> Result<Environment> {
    let m = load_map(map_path, layout)?;
    Ok(reference_environment(&m, env_size, &map_path.display().to_string())?)
}

fn run_eval(a: EvalArgs) -> Result<()> {
    if a.normal.len() != a.view.len() {
        bail_usage!("give one --view per --normal ({} normals, {} views)", a.normal.len(), a.view.len());
    }
    let pairs: Vec<([f64; 3], [f64; 3])> =
        a.normal.iter().zip(&a.view).map(|(n, v)| Ok((unit("--normal", n)?, unit("--view", v)?))).collect::<Result<_>>()?;
    let shrm = read_shrm(&a.shrm)?;
    let values: Vec<Vec<f64>> = pairs
        .iter()
        .map(|(n, v)| {
            let mut o = vec![0.0; shrm.channels];
            shrm.shade_into(*n, *v, &mut o);
            o
        })
        .collect();
    let mut out = json!({
        "shrm": a.shrm.display().to_string(),
        "brdf": shrm.brdf,
        "lmax": shrm.lmax,
        "view_lmax": shrm.view_lmax,
        "values": values,
    });
    if let Some(mp) = &a.brute_force {
        let brdf = header_brdf(&shrm, &a.shrm)?;
        let env = reference_env(mp, a.layout.as_deref(), None)?;
        let bf = brute_force_with_bar(&brdf, &env, &pairs);
        let rel: Vec<f64> = values
            .iter()
            .zip(&bf)
            .map(|(s, b)| {
                let num: f64 = (0..3).map(|c| (s[c.min(s.len() - 1)] - b[c]).powi(2)).sum::<f64>().sqrt();
                let den: f64 = (0..3).map(|c| b[c] * b[c]).sum::<f64>().sqrt();
                if den > 0.0 {
                    num / den
                } else {
                    num
                }
            })
            .collect();
        out["brute_force"] = json!(bf);
        out["relative_difference"] = json!(rel);
    }
    let mut text = serde_json::to_string_pretty(&out)?;
    text.push('\n');
    write_output(a.output.as_deref(), text.as_bytes())
}

fn exposure_of(mean: &[f64]) -> f32 {
    let l = if mean.len() >= 3 { LUMINANCE[0] * mean[0] + LUMINANCE[1] * mean[1] + LUMINANCE[2] * mean[2] } else { mean.first().copied().unwrap_or(0.0) };
    if l > 0.0 && l.is_finite() {
        (AUTO_EXPOSURE_KEY / l).log2() as f32
    } else {
        0.0
    }
}

fn run_sphere(a: SphereArgs) -> Result<()> {
    if a.size == 0 || a.size > 8192 {
        bail_usage!("--size {} must be between 1 and 8192", a.size);
    }
    if let Some(n) = a.env_size {
        if !(4..=2048).contains(&n) {
            bail_usage!("--env-size {n} must be between 4 and 2048");
        }
    }
    let tone: ToneMap = a.tone_map.into();
    let fmt = output_format(&a.output).map_err(|e| anyhow!("{e}"))?;
    let needs_ref = match a.what.as_str() {
        "shrm" => false,
        "reference" | "diff" | "panel" => true,
        w => bail_usage!("--what {w}: expected shrm, reference, diff or panel"),
    };
    if (needs_ref || a.stats) && a.map.is_none() {
        bail_usage!("--what {} and --stats need --map (the environment the map was built from)", a.what);
    }
    let shrm = read_shrm(&a.shrm)?;
    let g = match &a.mesh {
        None => GBuffer::unit_sphere(a.size),
        Some(p) => {
            let mesh = Mesh::load(p, &LoadOptions::default()).map_err(|e| anyhow!("{e}"))?;
            let cam = PerspectiveCamera::framing(&mesh.bounds(), a.size, a.size).map_err(|e| anyhow!("{}: {e}", p.display()))?;
            let scene = Scene::new(mesh, Backend::default()).map_err(|e| anyhow!("{}: {e}", p.display()))?;
            trace_primary(&scene, &cam).gbuffer()
        }
    };
    let t0 = Instant::now();
    let img = g.shade(|p| shrm.shade(p.normal, p.view)).map_err(|e| anyhow!("{e}"))?;
    let shade_secs = t0.elapsed().as_secs_f64();
    let mut reference = None;
    if needs_ref || a.stats {
        let brdf = header_brdf(&shrm, &a.shrm)?;
        let env = reference_env(a.map.as_ref().expect("checked"), a.layout.as_deref(), a.env_size)?;
        let pairs: Vec<([f64; 3], [f64; 3])> = g.points.iter().map(|p| (p.normal, p.view)).collect();
        let t1 = Instant::now();
        let bf = brute_force_with_bar(&brdf, &env, &pairs);
        eprintln!("shrm: {} pixels shaded in {shade_secs:.3} s; brute force over {} texels in {:.2} s", pairs.len(), env.len(), t1.elapsed().as_secs_f64());
        let colours: Vec<[f32; 3]> = bf.iter().map(|c| [c[0] as f32, c[1] as f32, c[2] as f32]).collect();
        let r = g.compose(&colours).map_err(|e| anyhow!("{e}"))?;
        if a.stats {
            let (mut e2, mut s2, mut emax, mut smax) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for (p, b) in g.points.iter().zip(&bf) {
                let s = img.get(p.pixel[0], p.pixel[1]);
                for c in 0..3 {
                    let d = s[c] as f64 - b[c];
                    e2 += d * d;
                    s2 += b[c] * b[c];
                    emax = emax.max(d.abs());
                    smax = smax.max(b[c].abs());
                }
            }
            let stats = json!({
                "shrm": a.shrm.display().to_string(),
                "brdf": shrm.brdf, "lmax": shrm.lmax, "view_lmax": shrm.view_lmax,
                "rows": shrm.rows, "cols": shrm.cols,
                "pixels": g.points.len(),
                "relative_rms": (e2 / s2).sqrt(),
                "max_difference_over_peak": emax / smax,
            });
            println!("{}", serde_json::to_string(&stats)?);
        }
        reference = Some(r);
    }
    let ev = a.exposure.unwrap_or_else(|| exposure_of(&shrm.mean_radiance));
    let out = match a.what.as_str() {
        "shrm" => img,
        "reference" => reference.expect("computed"),
        "diff" => difference(&img, reference.as_ref().expect("computed"), a.gain).map_err(|e| anyhow!("{e}"))?,
        _ => {
            let r = reference.expect("computed");
            let d = difference(&img, &r, a.gain).map_err(|e| anyhow!("{e}"))?;
            // Titles in a radiance that comes out white after the exposure under every tone map.
            let white = [64.0 * (-ev).exp2(); 3];
            let diff_title = format!("|SHRM − reference| × {}", a.gain);
            shlight_render::figures::titled_row(&[(&img, "SHRM"), (&r, "brute force"), (&d, &diff_title)], white).map_err(|e| anyhow!("{e}"))?
        }
    };
    let opts = WriteOptions { exposure: ev, tone_map: tone, ..WriteOptions::default() };
    let bytes = encode_image(&out, fmt, &opts).map_err(|e| anyhow!("{}: {e}", a.output.display()))?;
    write_output(Some(&a.output), &bytes)
}

fn run_export(a: ExportArgs) -> Result<()> {
    let layout = a.to;
    if !a.output.contains("{coef}") {
        bail!("-o '{}': the pattern needs {{coef}} (one file, or six faces, per coefficient)", a.output);
    }
    if layout == Layout::Faces && !a.output.contains("{face}") {
        bail!("-o '{}': the faces layout needs {{face}} in the pattern", a.output);
    }
    if a.size.trim().parse::<usize>().is_ok_and(|n| n > 4096) {
        bail_usage!("--size {} must be between 1 and 4096", a.size);
    }
    let (w, h) = layout.parse_size(&a.size).map_err(|e| usage!("--size: {e}"))?;
    let shrm = read_shrm(&a.shrm)?;
    // Render everything first; write only when all succeeded.
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    let mut clipped = false;
    for p in 0..=shrm.view_lmax {
        for q in -(p as i64)..=(p as i64) {
            let i = (p * (p + 1)) as i64 + q;
            let map: EnvMap = shrm.coefficient_image(i as usize, layout, w, h).map_err(|e| anyhow!("{e}"))?;
            let path = a.output.replace("{coef}", &format!("p{p}q{q}"));
            let fmt = output_format(Path::new(&path.replace("{face}", "px"))).map_err(|e| anyhow!("{e}"))?;
            if matches!(fmt, shlight_maps::io::ImageFormat::Hdr | shlight_maps::io::ImageFormat::Png)
                && map.images().iter().any(|im| im.data().iter().any(|v| *v < 0.0))
            {
                clipped = true;
            }
            files.extend(encode_map(&map, Path::new(&path), &WriteOptions::default()).map_err(|e| anyhow!("{e}"))?);
        }
    }
    if clipped {
        eprintln!("shrm: warning: some coefficient maps have negative values, which .hdr/.png clip to 0 (write .exr or .pfm to keep them)");
    }
    let mut out = Outputs::new();
    for (p, bytes) in &files {
        out.stage(p, bytes)?;
    }
    out.commit()?;
    eprintln!("shrm: wrote {} files", files.len());
    Ok(())
}

/// The brute-force prefilter at every `(normal, view)` pair (texels × pairs: seconds to minutes),
/// in slices of pairs so that a bar on a terminal shows how far it has got.
fn brute_force_with_bar(brdf: &shlight_glossy::Brdf, env: &Environment, pairs: &[([f64; 3], [f64; 3])]) -> Vec<[f64; 3]> {
    use shlight_transfer::progress::{Progress, TerminalBar};
    let bar = TerminalBar::new(false);
    bar.stage("brute force", pairs.len() as u64, "pixels");
    let mut out = Vec::with_capacity(pairs.len());
    for part in pairs.chunks(2048) {
        out.extend(brute_force_many(brdf, env, part));
        bar.advance(part.len() as u64);
    }
    bar.finish_stage();
    out
}
