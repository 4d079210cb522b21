//! `shlight render`: the CPU mesh renderer (SH irradiance, PRT diffuse and glossy) and its
//! ground truth (a seeded path tracer).
use crate::cmd::irradiance::load_map;
use crate::common::{parse_float_list, parse_rotation_spec, read_coeffs, write_output};
use anyhow::{anyhow, bail, Context, Result};
use clap::ValueEnum;
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_maps::io::{encode_image, output_format, ToneMap, WriteOptions};
use shlight_maps::Image;
use shlight_render::environment::{rotate_coeffs, to_rgb, Environment};
use shlight_render::figures::{auto_exposure, diffuse_sh};
use shlight_render::mesh::{trace_primary, HitBuffer, Scene, VertexAlbedo};
use shlight_render::pathtrace::{path_trace, PathOptions, Sampling};
use shlight_render::perspective::{parse_camera, PerspectiveCamera};
use shlight_render::prt::{render_diffuse, render_glossy};
use shlight_glossy::brdf_sh::{choose_orders, coefficients, OrderChoice, Spectrum, DEFAULT_MAX_BYTES};
use shlight_glossy::shrm::{build as build_shrm, Shrm};
use shlight_glossy::Brdf;
use shlight_sh::rotation::Mat3;
use shlight_sh::ShCoeffs;
use shlight_transfer::export::check_mesh;
use shlight_transfer::format::FLAG_WELDED;
use shlight_transfer::progress::{Silent, TerminalBar};
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What `shlight render` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RenderMode {
    /// ρE(n)/π with the SH irradiance (lmax 2: R&H's nine terms) at each pixel's normal; no shadows.
    Irradiance,
    /// Unshadowed diffuse PRT (exact transfer T = (ρ/π) Â_l y(N)).
    Unshadowed,
    /// Shadowed diffuse PRT.
    Shadowed,
    /// Shadowed PRT plus diffuse interreflection (--bounces).
    Interreflected,
    /// Glossy PRT: transfer matrices and a normalized Phong lobe (--phong), plus --kd × diffuse.
    Glossy,
    /// Path-traced ground truth of the same scene (--spp, --bounces, --seed, --light-lmax).
    Reference,
    /// Glossy, unshadowed: an SH reflection map (R&H 2002; --brdf, or a prebuilt --shrm) looked up
    /// per pixel with the pixel's normal and view.
    Shrm,
}

impl RenderMode {
    fn name(self) -> &'static str {
        match self {
            RenderMode::Irradiance => "irradiance",
            RenderMode::Unshadowed => "unshadowed",
            RenderMode::Shadowed => "shadowed",
            RenderMode::Interreflected => "interreflected",
            RenderMode::Glossy => "glossy",
            RenderMode::Reference => "reference",
            RenderMode::Shrm => "shrm",
        }
    }
    fn uses_prt(self) -> bool {
        matches!(self, RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Interreflected | RenderMode::Glossy)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SamplingKind {
    Mis,
    Cosine,
}

/// The BRDF of `--mode shrm` without --brdf or --shrm.
pub const DEFAULT_BRDF: &str = "phong:s=32";
/// The estimated error the reflection map's orders are chosen for.
const SHRM_EPSILON: f64 = 0.02;
/// The degree of the light's spectrum the order choice looks at.
const SHRM_SPECTRUM_LMAX: usize = 32;

fn transpose(r: &Mat3) -> Mat3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| r[j][i]))
}

/// The orders of an SH reflection map of `env` for `brdf` (the estimated error [`SHRM_EPSILON`],
/// the light's spectrum up to [`SHRM_SPECTRUM_LMAX`]; `lmax` forces the lighting order), and the
/// light's coefficients at that spectrum degree. `shlight render --mode shrm` and `shlight view`
/// both build their maps through this and [`shrm_from_choice`], so they agree texel for texel.
pub fn shrm_orders(env: &Environment, light: &Path, brdf: &Brdf, lmax: Option<usize>) -> Result<(OrderChoice, ShCoeffs)> {
    let probe = env.coeffs(SHRM_SPECTRUM_LMAX).map_err(|e| anyhow!("{}: {e}", light.display()))?;
    let c = choose_orders(brdf, SHRM_EPSILON, lmax, None, None, &Spectrum::of(&probe), DEFAULT_MAX_BYTES).map_err(|e| anyhow!("{}: {e}", brdf.canonical()))?;
    Ok((c, probe))
}

/// Build the reflection map of `choice` from `light` (coefficients at lmax ≥ `choice.lmax`,
/// truncated here).
pub fn shrm_from_choice(light: &ShCoeffs, brdf: &Brdf, c: &OrderChoice) -> Result<Shrm> {
    let co = coefficients(brdf, c.lmax, c.view_lmax).map_err(|e| anyhow!("{e}"))?;
    build_shrm(&light.with_lmax(c.lmax)?, brdf, &co, c.lmax, c.view_lmax, c.size).map_err(|e| anyhow!("{e}"))
}

/// What fills the pixels the mesh does not cover.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BackgroundKind {
    /// The environment itself (the map, or the coefficient file's reconstruction).
    Env,
    /// The SH reconstruction of the light at the lmax that lights the mesh.
    Sh,
    Black,
}

/// Render a mesh lit by an environment on the CPU: one primary ray per pixel centre through the
/// ray-tracing layer, per-vertex results (PRT) interpolated per pixel with the barycentrics.
///
/// Modes: irradiance (SH irradiance at each pixel's normal, no shadows), unshadowed / shadowed /
/// interreflected diffuse PRT, glossy PRT, shrm (an SH reflection map per pixel, unshadowed
/// glossy; default BRDF phong:s=32, orders chosen for 2% estimated error), and reference (a seeded Monte Carlo path tracer of the
/// same scene: Lambertian albedo, environment lighting, direct plus --bounces bounces; the ground
/// truth the PRT modes are compared with). Without --prt the transfer is baked on the fly (lmax 4,
/// glossy lmax 6; 256 stratified rays per vertex; 2 bounces) and what was baked is printed.
///
/// Camera (default): from +z looking toward −z at the centre of the mesh's bounding box, +y up,
/// 30° vertical field of view, at the nearest distance where the whole box is in view (+5%).
/// Back faces seen by the camera are black in every mode (PRT knows nothing of the inside).
/// PNG output is exposed so the light's mean radiance maps to 0.4 (the same for every mode, so
/// renders compare) unless --exposure is given; .hdr/.exr/.pfm output is linear radiance.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shadowed -o bunny.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode interreflected --bounces 3 --albedo 0.8 -o ir.exr\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode reference --spp 256 --bounces 2 -o ref.exr\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode reference --bounces 0 --light-lmax 4 -o direct_l4.exr\n  \
    shlight render bunny.ply --light env.json --mode glossy --phong 32 --kd 0.5 --ks 0.5 -o glossy.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shrm --brdf ggx:alpha=0.2,f0=0.9 -o shrm.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shadowed --prt bunny.prt --camera 0,0.1,0.4,0,0.1,0,0,1,0,35 --size 640x480 -o v.png\n\n\
--camera eye_x,eye_y,eye_z,target_x,target_y,target_z,up_x,up_y,up_z,fov (vertical, degrees).\n\
--rotate-light: axis-angle:ax,ay,az,DEG | euler-zyz:A,B,C | quaternion:w,x,y,z | matrix:m00,…,m22\n  \
(the environment turned by R: a light at d moves to R d).\n\
--coverage FILE writes the mask of pixels the mesh covers (white), for `shlight compare --mask`.")]
pub struct Args {
    /// Mesh file (.obj, .ply, .gltf, .glb).
    mesh: PathBuf,
    /// Environment map (.hdr, .exr, .pfm, .png…; any layout) or radiance coefficient file (.json).
    #[arg(long)]
    light: PathBuf,
    /// Layout of the light map (default: from its aspect ratio).
    #[arg(long)]
    layout: Option<String>,
    /// Set NaN/Inf and negative texels of the map to zero instead of failing.
    #[arg(long)]
    sanitize: bool,
    #[arg(long, value_enum)]
    mode: RenderMode,
    /// Transfer baked by `shlight prt bake` (PRT modes; default: bake on the fly).
    #[arg(long)]
    prt: Option<PathBuf>,
    /// Write the transfer baked on the fly to this .prt file.
    #[arg(long, conflicts_with = "prt")]
    save_prt: Option<PathBuf>,
    /// Camera: eye,target,up,fov (ten numbers; see below). Default: framing from +z.
    #[arg(long, allow_hyphen_values = true)]
    camera: Option<String>,
    /// Image size WxH, or N for N×N.
    #[arg(long, default_value = "512")]
    size: String,
    /// Rotate the light (see below).
    #[arg(long, allow_hyphen_values = true)]
    rotate_light: Option<String>,
    #[arg(long, value_enum, default_value = "env")]
    background: BackgroundKind,
    /// PNG exposure in stops (default: automatic from the light's mean radiance).
    #[arg(long, allow_hyphen_values = true)]
    exposure: Option<f32>,
    /// PNG tone map: clamp, reinhard or aces.
    #[arg(long, default_value = "clamp")]
    tone_map: String,
    /// SH degree: of the irradiance (default 2), of the baked transfer (default 4; glossy 6).
    #[arg(long)]
    lmax: Option<usize>,
    /// Rays per vertex of the on-the-fly bake (stratified).
    #[arg(long, default_value_t = 256)]
    samples: usize,
    /// Interreflection bounces: of the bake (interreflected) or of the path tracer (reference; 0 = direct only). Default 2.
    #[arg(long)]
    bounces: Option<usize>,
    /// Albedo: one value or r,g,b in [0,1]; default: the mesh's vertex colours, else 1.
    #[arg(long, allow_hyphen_values = true)]
    albedo: Option<String>,
    /// Seed of the bake's directions and of the path tracer.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Reference: samples (paths) per pixel.
    #[arg(long)]
    spp: Option<usize>,
    /// Reference: how each path vertex gathers light: mis (cosine-weighted continuation plus a
    /// light sample from the environment's brightness, power heuristic) or cosine (continuation
    /// only). Default: mis for a map, cosine for SH light (smooth: the shadow rays don't pay off).
    #[arg(long, value_enum)]
    sampling: Option<SamplingKind>,
    /// Reference: light the path tracer with the SH reconstruction of the light at this lmax
    /// (band-limited, to compare with PRT exactly) instead of the light itself.
    #[arg(long)]
    light_lmax: Option<usize>,
    /// Glossy: exponent of the normalized Phong lobe (s+1)/(2π) cos^s.
    #[arg(long)]
    phong: Option<f64>,
    /// Glossy: weight of the diffuse PRT term.
    #[arg(long)]
    kd: Option<f32>,
    /// Glossy: weight of the Phong term.
    #[arg(long)]
    ks: Option<f32>,
    /// Shrm: the BRDF spec of the reflection map built on the fly (see `shlight shrm build --help`).
    #[arg(long)]
    brdf: Option<String>,
    /// Shrm: a reflection map built by `shlight shrm build` instead of building one.
    #[arg(long)]
    shrm: Option<PathBuf>,
    /// Ray-tracing backend: obvhs or embree (default: the fastest compiled in).
    #[arg(long)]
    backend: Option<String>,
    /// Merge vertices with identical positions when loading the mesh.
    #[arg(long)]
    weld: bool,
    /// Also write the coverage mask (white where the mesh is hit) to this image.
    #[arg(long)]
    coverage: Option<PathBuf>,
    /// No progress or summary on stderr.
    #[arg(short, long)]
    quiet: bool,
    /// Output image (.png, .hdr, .exr, .pfm).
    #[arg(short, long)]
    output: PathBuf,
}

/// Parse `WxH` or `N`.
pub fn parse_size(s: &str) -> Result<(usize, usize)> {
    let parse = |t: &str| -> Result<usize> { t.trim().parse::<usize>().map_err(|_| anyhow!("--size '{s}': '{t}' is not a whole number")) };
    let (w, h) = match s.split_once(['x', 'X']) {
        Some((a, b)) => (parse(a)?, parse(b)?),
        None => {
            let n = parse(s)?;
            (n, n)
        }
    };
    if w == 0 || h == 0 {
        bail!("--size '{s}': the image must be at least 1×1");
    }
    if w > 16384 || h > 16384 {
        bail!("--size '{s}': at most 16384 pixels per side");
    }
    Ok((w, h))
}

fn is_json(p: &Path) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// The light of a render: a map or coefficients, rotated; errors name the file.
pub fn load_light(path: &Path, layout: Option<&str>, sanitize: bool, rotation: Option<&Mat3>) -> Result<Environment> {
    if is_json(path) {
        let f = read_coeffs(path)?;
        if f.quantity != "radiance" {
            bail!("{}: holds \"{}\", but a mesh is lit by radiance coefficients", path.display(), f.quantity);
        }
        let c = to_rgb(&f.coeffs).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        Ok(Environment::Sh(rotate_coeffs(&c, rotation).map_err(|e| anyhow!("{}: {e}", path.display()))?))
    } else {
        if !path.exists() {
            bail!("{}: no such light file", path.display());
        }
        let map = load_map(path, layout, sanitize)?;
        Ok(Environment::Map { map, rotation: rotation.copied() })
    }
}

/// The albedo option as (bake albedo, renderer albedo).
pub fn albedo_of(spec: Option<&str>, mesh: &Mesh) -> Result<(Albedo, VertexAlbedo)> {
    match spec {
        Some(s) => {
            let v = parse_float_list("--albedo", s)?;
            if v.len() != 1 && v.len() != 3 {
                bail!("--albedo '{s}': give one value or r,g,b");
            }
            if let Some(a) = v.iter().find(|a| !(0.0..=1.0).contains(*a)) {
                bail!("--albedo '{s}': {a} is outside [0, 1]");
            }
            let rgb = if v.len() == 1 { [v[0] as f32; 3] } else { [v[0] as f32, v[1] as f32, v[2] as f32] };
            Ok((Albedo::Constant(v.iter().map(|&x| x as f32).collect()), VertexAlbedo::Constant(rgb)))
        }
        None => match &mesh.albedo {
            Some(a) => Ok((Albedo::Mesh, VertexAlbedo::PerVertex(a.clone()))),
            None => Ok((Albedo::Constant(vec![1.0]), VertexAlbedo::Constant([1.0; 3]))),
        },
    }
}

/// Write `img` to `path` (format from the extension; PNG exposed and tone mapped).
pub fn encode(img: &Image, path: &Path, exposure: f32, tone: ToneMap) -> Result<Vec<u8>> {
    let fmt = output_format(path).map_err(|e| anyhow!("{e}"))?;
    encode_image(img, fmt, &WriteOptions { exposure, tone_map: tone, ..WriteOptions::default() }).map_err(|e| anyhow!("{}: {e}", path.display()))
}

fn read_prt(path: &Path) -> Result<PrtFile> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    PrtFile::from_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// Progress of the path tracer on a terminal (a line rewritten in place).
fn pt_progress(quiet: bool) -> impl Fn(usize, usize) + Sync {
    let on = !quiet && std::io::stderr().is_terminal();
    let last = std::sync::atomic::AtomicUsize::new(0);
    move |done, total| {
        if !on || total == 0 {
            return;
        }
        let pct = done * 100 / total;
        if last.swap(pct, std::sync::atomic::Ordering::Relaxed) != pct {
            eprint!("\r  path tracing: {pct:3}%");
            if done == total {
                eprintln!();
            }
        }
    }
}

pub fn run(a: Args) -> Result<()> {
    let t_all = Instant::now();
    let say = |m: String| {
        if !a.quiet {
            eprintln!("{m}");
        }
    };
    // Check everything that needs no file first.
    output_format(&a.output).map_err(|e| anyhow!("{e}"))?;
    if let Some(c) = &a.coverage {
        output_format(c).map_err(|e| anyhow!("--coverage: {e}"))?;
    }
    let (w, h) = parse_size(&a.size)?;
    let camera = a.camera.as_deref().map(|s| parse_camera(s, w, h)).transpose().map_err(|e| anyhow!("{e}"))?;
    let tone: ToneMap = a.tone_map.parse().map_err(|e| anyhow!("--tone-map: {e}"))?;
    if a.exposure.is_some_and(|e| !e.is_finite()) {
        bail!("--exposure must be a finite number of stops");
    }
    let rotation = a.rotate_light.as_deref().map(parse_rotation_spec).transpose().map_err(|e| anyhow!("--rotate-light: {e}"))?;
    let mode = a.mode;
    if !mode.uses_prt() && a.prt.is_some() {
        bail!("--prt is for the PRT modes (unshadowed, shadowed, interreflected, glossy), not {}", mode.name());
    }
    if !mode.uses_prt() && a.save_prt.is_some() {
        bail!("--save-prt is for the PRT modes, not {}", mode.name());
    }
    if mode != RenderMode::Reference && (a.spp.is_some() || a.light_lmax.is_some() || a.sampling.is_some()) {
        bail!("--spp, --sampling and --light-lmax are for --mode reference");
    }
    if mode != RenderMode::Glossy && (a.phong.is_some() || a.kd.is_some() || a.ks.is_some()) {
        bail!("--phong, --kd and --ks are for --mode glossy");
    }
    if mode != RenderMode::Shrm && (a.brdf.is_some() || a.shrm.is_some()) {
        bail!("--brdf and --shrm are for --mode shrm");
    }
    if a.brdf.is_some() && a.shrm.is_some() {
        bail!("give --brdf (build a reflection map) or --shrm (use a built one), not both");
    }
    let brdf = match &a.brdf {
        Some(b) => Some(Brdf::parse(b).map_err(|e| anyhow!("--brdf: {e}"))?),
        None if mode == RenderMode::Shrm && a.shrm.is_none() => Some(Brdf::parse(DEFAULT_BRDF).map_err(|e| anyhow!("{e}"))?),
        None => None,
    };
    if matches!(mode, RenderMode::Irradiance | RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Glossy | RenderMode::Shrm) && a.bounces.is_some() {
        bail!("--bounces is for --mode interreflected and --mode reference");
    }
    let backend = match &a.backend {
        Some(b) => b.parse::<Backend>().map_err(|e| anyhow!("--backend: {e}"))?,
        None => Backend::default(),
    };
    if let Some(s) = a.spp {
        if s == 0 {
            bail!("--spp must be at least 1");
        }
    }
    let phong = a.phong.unwrap_or(16.0);
    if !(phong.is_finite() && phong >= 0.0) {
        bail!("--phong {phong} must be a finite number ≥ 0");
    }
    let (kd, ks) = (a.kd.unwrap_or(0.0), a.ks.unwrap_or(1.0));
    if !(kd.is_finite() && ks.is_finite()) {
        bail!("--kd and --ks must be finite");
    }

    // Inputs.
    if !a.mesh.exists() {
        bail!("{}: no such mesh file", a.mesh.display());
    }
    let prt_file = a.prt.as_deref().map(read_prt).transpose()?;
    let weld = a.weld || prt_file.as_ref().is_some_and(|p| p.header.flags & FLAG_WELDED != 0);
    let t = Instant::now();
    let mesh = Mesh::load(&a.mesh, &LoadOptions { weld }).map_err(|e| anyhow!("{e}"))?;
    if let (Some(p), Some(path)) = (&prt_file, &a.prt) {
        check_mesh(&mesh, &p.header).map_err(|e| anyhow!("{} does not match {}: {e}", a.mesh.display(), path.display()))?;
    }
    let env = load_light(&a.light, a.layout.as_deref(), a.sanitize, rotation.as_ref())?;
    let (bake_albedo, albedo) = albedo_of(a.albedo.as_deref(), &mesh)?;
    let scene = Scene::new(mesh, backend).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
    say(format!(
        "loaded {} ({} vertices, {} triangles) and {} in {:.2} s; ray tracer: {}",
        a.mesh.display(),
        scene.mesh.positions.len(),
        scene.mesh.triangles.len(),
        a.light.display(),
        t.elapsed().as_secs_f64(),
        scene.tracer.name()
    ));
    let camera = match camera {
        Some(c) => c,
        None => {
            let c = PerspectiveCamera::framing(&scene.mesh.bounds(), w, h).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
            say(format!("camera: default framing from +z looking toward −z: --camera {}", c.spec()));
            c
        }
    };
    // Project the light once, at the highest degree anything below needs.
    let prt_lmax = prt_file.as_ref().map(|p| p.header.lmax as usize).unwrap_or(a.lmax.unwrap_or(if mode == RenderMode::Glossy { 6 } else { 4 }));
    let shrm_file = a.shrm.as_deref().map(|p| Shrm::read(p).map_err(|e| anyhow!("{e}"))).transpose()?;
    let t_proj = Instant::now();
    let (shrm_choice, spectrum_probe) = match &brdf {
        Some(b) => {
            let (c, probe) = shrm_orders(&env, &a.light, b, a.lmax)?;
            (Some(c), Some(probe))
        }
        None => (None, None),
    };
    let light_lmax = match mode {
        RenderMode::Irradiance => a.lmax.unwrap_or(2),
        RenderMode::Shrm => shrm_choice.as_ref().map(|c| c.lmax).unwrap_or(0),
        RenderMode::Reference => a.light_lmax.unwrap_or(0),
        _ => prt_lmax,
    };
    let bg_lmax = if mode == RenderMode::Reference && a.light_lmax.is_none() { env.lmax().unwrap_or(8) } else { light_lmax };
    let need = if a.background == BackgroundKind::Sh { light_lmax.max(bg_lmax) } else { light_lmax };
    if need > shlight_sh::MAX_LMAX {
        bail!("lmax {need} is out of range (supported: 0..={})", shlight_sh::MAX_LMAX);
    }
    let projected = need.max(spectrum_probe.as_ref().map_or(0, |p| p.lmax()));
    let base = match spectrum_probe {
        Some(p) if p.lmax() >= need => p.with_lmax(need)?,
        _ => env.coeffs(need).map_err(|e| anyhow!("{}: {e}", a.light.display()))?,
    };
    if matches!(env, Environment::Map { .. }) {
        say(format!("projected the light to SH at lmax {projected} in {:.2} s", t_proj.elapsed().as_secs_f64()));
    }
    let exposure = a.exposure.unwrap_or_else(|| auto_exposure(&base));

    let t = Instant::now();
    let hits = trace_primary(&scene, &camera);
    say(format!("traced {}×{} primary rays in {:.3} s ({} pixels cover the mesh)", w, h, t.elapsed().as_secs_f64(), hits.covered()));

    let t = Instant::now();
    let mut img = match mode {
        RenderMode::Irradiance => {
            let lmax = light_lmax;
            let c = base.with_lmax(lmax)?;
            let mut img = diffuse_sh(&hits.gbuffer(), &c, lmax, 1.0).map_err(|e| anyhow!("{e}"))?;
            hits.apply_albedo(&mut img, &scene.mesh, &albedo);
            say(format!("shaded SH irradiance (lmax {lmax}) at {} pixels in {:.3} s", hits.covered(), t.elapsed().as_secs_f64()));
            img
        }
        RenderMode::Shrm => {
            let t = Instant::now();
            let map = match (shrm_file, &brdf, &shrm_choice) {
                (Some(m), _, _) => m,
                (None, Some(b), Some(c)) => {
                    // Built from the unrotated light: the rotation is applied at look-up (below).
                    let unrotated = match &rotation {
                        Some(r) => rotate_coeffs(&base, Some(&transpose(r))).map_err(|e| anyhow!("{e}"))?,
                        None => base.clone(),
                    };
                    let m = shrm_from_choice(&unrotated, b, c)?;
                    say(format!(
                        "built an SH reflection map for {}: P_L {}, P_B {}, {}×{} grid, estimated error {:.3} ({:.2} s)",
                        b.canonical(),
                        c.lmax,
                        c.view_lmax,
                        c.size + 1,
                        2 * c.size,
                        c.estimate.total(),
                        t.elapsed().as_secs_f64()
                    ));
                    m
                }
                _ => unreachable!("a BRDF or a map is given"),
            };
            let t = Instant::now();
            // The environment turned by R seen at (n, v) is the unturned one seen at (Rᵀn, Rᵀv)
            // (the BRDF is isotropic and the map is a function of the frame only): a map built
            // here and a --shrm FILE rotate alike, and as the viewer rotates its map.
            let back = |d: [f64; 3]| match &rotation {
                Some(r) => [0, 1, 2].map(|k| r[0][k] * d[0] + r[1][k] * d[1] + r[2][k] * d[2]),
                None => d,
            };
            let img = hits.gbuffer().shade(|p| map.shade(back(p.normal), back(p.view))).map_err(|e| anyhow!("{e}"))?;
            say(format!("shaded the reflection map at {} pixels in {:.3} s", hits.covered(), t.elapsed().as_secs_f64()));
            img
        }
        RenderMode::Reference => {
            let bounces = a.bounces.unwrap_or(2);
            let spp = a.spp.unwrap_or(64);
            let pt_env = match a.light_lmax {
                Some(l) => Environment::Sh(base.with_lmax(l)?),
                None => env.clone(),
            };
            let auto = if matches!(pt_env, Environment::Sh(_)) { SamplingKind::Cosine } else { SamplingKind::Mis };
            let sampling = match a.sampling.unwrap_or(auto) {
                SamplingKind::Mis => Sampling::Mis,
                SamplingKind::Cosine => Sampling::Cosine,
            };
            let o = PathOptions { spp, bounces, seed: a.seed, sampling };
            let (img, st) = path_trace(&scene, &hits, &pt_env, &albedo, &o, &pt_progress(a.quiet)).map_err(|e| anyhow!("{e}"))?;
            say(format!(
                "path traced {} pixels × {spp} spp (direct + {bounces} bounce{}, {} sampling, light: {}) in {:.2} s: {:.2} M samples/s, {:.2} M rays/s",
                st.pixels,
                if bounces == 1 { "" } else { "s" },
                if sampling == Sampling::Mis { "MIS" } else { "cosine" },
                match a.light_lmax {
                    Some(l) => format!("SH reconstruction at lmax {l}"),
                    None => "the light as given".into(),
                },
                st.seconds,
                st.paths_per_second() / 1e6,
                st.rays_per_second() / 1e6
            ));
            img
        }
        _ => {
            let prt = match prt_file {
                Some(p) => {
                    let want = match mode {
                        RenderMode::Unshadowed => Mode::Unshadowed,
                        RenderMode::Shadowed => Mode::Shadowed,
                        _ => Mode::Interreflected,
                    };
                    if mode == RenderMode::Glossy {
                        if p.header.glossy_channels == 0 {
                            bail!("{}: has no glossy matrices (bake with --glossy) for --mode glossy", a.prt.as_ref().expect("given").display());
                        }
                    } else if p.header.mode != want {
                        bail!(
                            "{}: holds {} transfer, but --mode is {}",
                            a.prt.as_ref().expect("given").display(),
                            p.header.mode.name(),
                            mode.name()
                        );
                    }
                    if a.lmax.is_some_and(|l| l != p.header.lmax as usize) {
                        bail!("--lmax {} differs from the transfer's lmax {}", a.lmax.unwrap_or(0), p.header.lmax);
                    }
                    p
                }
                None => {
                    let glossy = mode == RenderMode::Glossy;
                    let (bmode, bounces) = match mode {
                        RenderMode::Unshadowed => (Mode::Unshadowed, 0),
                        RenderMode::Shadowed | RenderMode::Glossy => (Mode::Shadowed, 0),
                        _ => (Mode::Interreflected, a.bounces.unwrap_or(2)),
                    };
                    let lmax = prt_lmax;
                    let o = BakeOptions {
                        lmax,
                        mode: bmode,
                        bounces,
                        samples: a.samples,
                        glossy,
                        albedo: bake_albedo.clone(),
                        seed: a.seed,
                        welded: weld,
                        ..Default::default()
                    };
                    let bar = TerminalBar::new(a.quiet);
                    let r = if a.quiet {
                        bake(&scene.mesh, scene.tracer.as_ref(), &o, &Silent)
                    } else {
                        bake(&scene.mesh, scene.tracer.as_ref(), &o, &bar)
                    }
                    .map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
                    say(format!(
                        "baked {} transfer on the fly: lmax {lmax}, {} rays per vertex{}{}, seed {} ({:.2} s; pass --prt to reuse a bake)",
                        bmode.name(),
                        if bmode == Mode::Unshadowed { 0 } else { a.samples },
                        if bounces > 0 { format!(", {bounces} bounces") } else { String::new() },
                        if glossy { ", glossy matrices" } else { "" },
                        a.seed,
                        r.stats.total_seconds
                    ));
                    if let Some(p) = &a.save_prt {
                        write_output(Some(p), &r.prt.to_bytes().map_err(|e| anyhow!("{e}"))?)?;
                        say(format!("wrote {}", p.display()));
                    }
                    r.prt
                }
            };
            let lmax = prt.header.lmax as usize;
            let light = base.with_lmax(lmax)?;
            let t = Instant::now();
            let img = if mode == RenderMode::Glossy {
                render_glossy(&hits, &scene.mesh, &prt, &light, phong, kd, ks)
            } else {
                render_diffuse(&hits, &scene.mesh, &prt, &light)
            }
            .map_err(|e| anyhow!("{e}"))?;
            say(format!("relit and shaded {} ({}) in {:.3} s", mode.name(), if mode == RenderMode::Glossy { format!("Phong {phong}, kd {kd}, ks {ks}") } else { format!("lmax {lmax}") }, t.elapsed().as_secs_f64()));
            img
        }
    };
    fill_background(&hits, &mut img, &env, a.background, &base.with_lmax(bg_lmax.min(base.lmax()))?);
    let bytes = encode(&img, &a.output, exposure, tone)?;
    let cov = match &a.coverage {
        Some(p) => Some((p, encode(&hits.coverage(), p, 0.0, ToneMap::Clamp)?)),
        None => None,
    };
    write_output(Some(&a.output), &bytes)?;
    if let Some((p, b)) = cov {
        write_output(Some(p), &b)?;
    }
    say(format!("wrote {} ({} mode, {}×{}) in {:.2} s total", a.output.display(), mode.name(), w, h, t_all.elapsed().as_secs_f64()));
    Ok(())
}

/// Fill the pixels the mesh does not cover: the environment, its SH reconstruction `sh`, or black.
pub fn fill_background(hits: &HitBuffer, img: &mut Image, env: &Environment, kind: BackgroundKind, sh: &ShCoeffs) {
    match kind {
        BackgroundKind::Black => {}
        BackgroundKind::Env => hits.fill_background(img, |d| env.radiance(d)),
        BackgroundKind::Sh => {
            let e = Environment::Sh(sh.clone());
            hits.fill_background(img, |d| e.radiance(d));
        }
    }
}
