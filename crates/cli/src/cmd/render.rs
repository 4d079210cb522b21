//! `shlight render`: the CPU mesh renderer (SH irradiance, PRT diffuse and glossy) and its
//! ground truth (a seeded path tracer). The options are parsed and the inputs read here; the job
//! itself is `shlight_render::job` (which `shlight.render` runs too).
use crate::{usage, bail_usage};
use crate::cmd::irradiance::load_map;
use crate::common::{layout_names, parse_float_list, parse_rotation_spec, read_coeffs, Outputs, ToneMapArg};
use anyhow::{anyhow, bail, Result};
use clap::ValueEnum;
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_glossy::shrm::Shrm;
use shlight_maps::io::{encode_image, output_format, ToneMap, WriteOptions};
use shlight_maps::Image;
use shlight_render::environment::Environment;
use shlight_render::error::RenderError;
use shlight_render::job::{self, check_transfer_mesh, light_from_coeffs, render_job, scene_albedo, AlbedoError, Hooks, RenderInputs, RenderRequest, PATH_TRACING, STEP};
use shlight_render::mesh::{Scene, VertexAlbedo};
use shlight_render::pathtrace::Sampling;
use shlight_render::perspective::{parse_camera, PerspectiveCamera, ViewPreset};
use shlight_render::spelling::Spelling;
use shlight_sh::rotation::Mat3;
use shlight_transfer::format::FLAG_WELDED;
use shlight_transfer::progress::{Progress, TerminalBar};
use shlight_transfer::{Albedo, PrtFile};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

pub use shlight_render::job::DEFAULT_BRDF;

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
    /// Path-traced ground truth of the same scene (--spp, --bounces, --seed, --light-lmax);
    /// Lambertian, or glossy at the primary hits with --brdf SPEC or --phong S (× --ks, plus
    /// --kd × Lambert).
    Reference,
    /// Glossy, unshadowed: an SH reflection map (R&H 2002; --brdf, or a prebuilt --shrm) looked up
    /// per pixel with the pixel's normal and view.
    Shrm,
}

impl From<RenderMode> for job::RenderMode {
    fn from(m: RenderMode) -> job::RenderMode {
        match m {
            RenderMode::Irradiance => job::RenderMode::Irradiance,
            RenderMode::Unshadowed => job::RenderMode::Unshadowed,
            RenderMode::Shadowed => job::RenderMode::Shadowed,
            RenderMode::Interreflected => job::RenderMode::Interreflected,
            RenderMode::Glossy => job::RenderMode::Glossy,
            RenderMode::Reference => job::RenderMode::Reference,
            RenderMode::Shrm => job::RenderMode::Shrm,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SamplingKind {
    Mis,
    Cosine,
}

impl From<SamplingKind> for Sampling {
    fn from(s: SamplingKind) -> Sampling {
        match s {
            SamplingKind::Mis => Sampling::Mis,
            SamplingKind::Cosine => Sampling::Cosine,
        }
    }
}

/// What a primary or secondary ray that meets a triangle from behind sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BackFacesKind {
    /// Nothing: back-face hits are black and reflect nothing (closed, oriented meshes).
    Black,
    /// The back side, shaded as a front side with the normals flipped (open scanned meshes).
    TwoSided,
}

impl From<BackFacesKind> for shlight_transfer::format::BackFaces {
    fn from(b: BackFacesKind) -> Self {
        match b {
            BackFacesKind::Black => shlight_transfer::format::BackFaces::Black,
            BackFacesKind::TwoSided => shlight_transfer::format::BackFaces::TwoSided,
        }
    }
}

/// `--view`: a named view around the bounding box ([`ViewPreset`] has each one's direction and up).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ViewArg {
    /// From +z (the default framing).
    Front,
    /// From −z.
    Back,
    /// From −x.
    Left,
    /// From +x.
    Right,
    /// From +y, image up −z.
    Top,
    /// From −y, image up +z.
    Bottom,
    /// From the front right, 45° around and 30° up.
    ThreeQuarter,
}

impl From<ViewArg> for ViewPreset {
    fn from(v: ViewArg) -> ViewPreset {
        match v {
            ViewArg::Front => ViewPreset::Front,
            ViewArg::Back => ViewPreset::Back,
            ViewArg::Left => ViewPreset::Left,
            ViewArg::Right => ViewPreset::Right,
            ViewArg::Top => ViewPreset::Top,
            ViewArg::Bottom => ViewPreset::Bottom,
            ViewArg::ThreeQuarter => ViewPreset::ThreeQuarter,
        }
    }
}

/// Whether the path tracer traces its gathering rays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum VisibilityKind {
    /// Rays are traced: shadows and (with --bounces) interreflection.
    On,
    /// Direct environment light only, no self-shadowing: what an SH reflection map models.
    Off,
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

impl From<BackgroundKind> for job::Background {
    fn from(b: BackgroundKind) -> job::Background {
        match b {
            BackgroundKind::Env => job::Background::Env,
            BackgroundKind::Sh => job::Background::Sh,
            BackgroundKind::Black => job::Background::Black,
        }
    }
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
/// 30° vertical field of view, at the nearest distance where the whole box is in view (+5%);
/// --view picks another side (a mesh modelled facing −z, like the Armadillo, needs --view back).
/// Back faces (--backfaces, default two-sided; with --prt the transfer's policy): two-sided shades
/// a triangle met from behind as its front with the normals flipped, in every mode (PRT from the
/// bake's back-side transfer, the path tracer at every bounce); black draws such pixels black and
/// lets back faces reflect nothing (the behaviour before the option). Shadows are the same.
/// PNG output is exposed so the light's mean radiance maps to 0.4 (the same for every mode, so
/// renders compare) unless --exposure is given; .hdr/.exr/.pfm output is linear radiance.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight render data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --mode shadowed --size 128 -o bunny.png\n  \
    shlight render data/meshes/armadillo_50k.obj --light data/probes/grace_probe.hdr --mode irradiance --view back -o armadillo.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shadowed -o bunny.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode interreflected --bounces 3 --albedo 0.8 -o ir.exr\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode reference --spp 256 --bounces 2 -o ref.exr\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode reference --bounces 0 --light-lmax 4 -o direct_l4.exr\n  \
    shlight render bunny.ply --light env.json --mode glossy --phong 32 --kd 0.5 --ks 0.5 -o glossy.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shrm --brdf ggx:alpha=0.2,f0=0.9 -o shrm.png\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode reference --brdf ggx:alpha=0.2,f0=0.9 --bounces 0 --spp 256 -o shrm_truth.exr\n  \
    shlight render bunny.ply --light env.json --mode reference --phong 32 --kd 0.5 --ks 0.5 --bounces 0 -o glossy_truth.exr\n  \
    shlight render bunny.ply --light grace_probe.hdr --mode shadowed --prt bunny.prt --camera 0,0.1,0.4,0,0.1,0,0,1,0,35 --size 640x480 -o v.png\n  \
    shlight render data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --mode interreflected --backfaces black -o black_backs.png\n  \
    shlight render data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --mode reference --visibility off -o unshadowed_truth.exr\n\n\
--camera eye_x,eye_y,eye_z,target_x,target_y,target_z,up_x,up_y,up_z,fov (vertical, degrees).\n\
--view: the eye on one side of the bounding box, looking at its centre, 30° vertical field of view,\n  \
at the nearest distance that shows the whole box (+5%); +y up, a model's front facing +z (glTF):\n  \
front from +z, back from −z, left from −x, right from +x (up +y); top from +y (up −z); bottom from\n  \
−y (up +z); three-quarter from the front right, 45° around and 30° up (up +y).\n\
--rotate: axis-angle:ax,ay,az,DEG | euler-zyz:A,B,C | quaternion:w,x,y,z | matrix:m00,…,m22\n  \
(the environment turned by R: a light at d moves to R d).\n\
--coverage FILE writes the mask of pixels the mesh covers (white), for `shlight compare --mask`.")]
pub struct Args {
    /// Mesh file (.obj, .ply, .gltf, .glb).
    mesh: PathBuf,
    /// Environment map (.hdr, .exr, .pfm, .png…; any layout) or radiance coefficient file (.json).
    #[arg(long)]
    light: PathBuf,
    /// Layout of the light map (default: from its aspect ratio).
    #[arg(long, value_parser = layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// Set NaN/Inf and negative texels of the map to zero instead of failing.
    #[arg(long)]
    sanitize: bool,
    /// How to light the mesh (see below). Default with --prt: the transfer's own mode
    /// (unshadowed, shadowed or interreflected); required otherwise.
    #[arg(long, value_enum)]
    mode: Option<RenderMode>,
    /// Transfer baked by `shlight prt bake` (PRT modes; default: bake on the fly).
    #[arg(long)]
    prt: Option<PathBuf>,
    /// Write the transfer baked on the fly to this .prt file.
    #[arg(long, conflicts_with = "prt")]
    save_prt: Option<PathBuf>,
    /// Camera: eye,target,up,fov (ten numbers; see below). Default: --view front.
    #[arg(long, allow_hyphen_values = true)]
    camera: Option<String>,
    /// A named view around the mesh's bounding box (see below; the equivalent --camera is
    /// printed). Default: front (from +z).
    #[arg(long, value_enum, conflicts_with = "camera")]
    view: Option<ViewArg>,
    /// Image size WxH, or N for N×N.
    #[arg(long, default_value = "512")]
    size: String,
    /// Rotate the light (see below). Default: no rotation.
    #[arg(long, allow_hyphen_values = true, alias = "rotate-light")]
    rotate: Option<String>,
    #[arg(long, value_enum, default_value = "env")]
    background: BackgroundKind,
    /// PNG exposure in stops (default: automatic from the light's mean radiance).
    #[arg(long, allow_hyphen_values = true)]
    exposure: Option<f32>,
    /// PNG tone map.
    #[arg(long, value_enum, default_value = "clamp", alias = "tonemap")]
    tone_map: ToneMapArg,
    /// SH degree: of the irradiance (default 2), of the baked transfer (default 4; glossy 6).
    #[arg(long)]
    lmax: Option<usize>,
    /// Rays per vertex of the on-the-fly bake (stratified; PRT modes without --prt). Default 256.
    #[arg(long)]
    samples: Option<usize>,
    /// Interreflection bounces: of the bake (interreflected) or of the path tracer (reference; 0 = direct only). Default 2.
    #[arg(long)]
    bounces: Option<usize>,
    /// Albedo: one value or r,g,b in [0,1]; default: the mesh's vertex colours, else 1.
    #[arg(long, allow_hyphen_values = true)]
    albedo: Option<String>,
    /// Seed of the bake's directions and of the path tracer.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Reference: samples (paths) per pixel. Default 64.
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
    /// Back faces: two-sided (shaded as the front side with the normals flipped) or black.
    /// Default: the --prt transfer's policy, else two-sided.
    #[arg(long, value_enum)]
    backfaces: Option<BackFacesKind>,
    /// Reference: on (trace shadows and bounces) or off (direct environment light only, no
    /// self-shadowing: what an SH reflection map models; no --bounces). Default on.
    #[arg(long, value_enum)]
    visibility: Option<VisibilityKind>,
    /// Glossy: exponent of the normalized Phong lobe (s+1)/(2π) cos^s (reference: the same lobe
    /// at the primary hits, to compare with glossy PRT). Default 16 in mode glossy.
    #[arg(long)]
    phong: Option<f64>,
    /// Glossy: weight of the diffuse PRT term (reference: of a Lambertian lobe of the albedo).
    /// Default 0.
    #[arg(long)]
    kd: Option<f32>,
    /// Glossy: weight of the Phong term (reference: of the --brdf or --phong lobe). Default 1.
    #[arg(long)]
    ks: Option<f32>,
    /// Shrm: the BRDF spec of the reflection map built on the fly (see `shlight shrm build
    /// --help`). Reference: the BRDF of the primary hits (importance-sampled, MIS with the
    /// environment); the surfaces paths meet later stay Lambertian.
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
    let parse = |t: &str| -> Result<usize> { t.trim().parse::<usize>().map_err(|_| usage!("--size '{s}': '{t}' is not a whole number")) };
    let (w, h) = match s.split_once(['x', 'X']) {
        Some((a, b)) => (parse(a)?, parse(b)?),
        None => {
            let n = parse(s)?;
            (n, n)
        }
    };
    if w == 0 || h == 0 {
        bail_usage!("--size '{s}': the image must be at least 1×1");
    }
    // The one output-size cap of every command that makes images.
    shlight_maps::limits::check_image_size(w, h).map_err(|e| usage!("--size: {e}"))?;
    Ok((w, h))
}

fn is_json(p: &Path) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// The light of a render: a map or coefficients, rotated; errors name the file.
pub fn load_light(path: &Path, layout: Option<&str>, sanitize: bool, rotation: Option<&Mat3>) -> Result<Environment> {
    if is_json(path) {
        let f = read_coeffs(path)?;
        Ok(light_from_coeffs(&f.quantity, &f.coeffs, &path.display().to_string(), rotation)?)
    } else {
        if !path.exists() {
            bail!("{}: no such light file", path.display());
        }
        let map = load_map(path, layout, sanitize)?;
        Ok(Environment::Map { map, rotation: rotation.copied() })
    }
}

/// The albedo option as (bake albedo, renderer albedo).
fn albedo_of(spec: Option<&str>, mesh: &Mesh) -> Result<(Albedo, VertexAlbedo)> {
    let v = spec.map(|s| parse_float_list("--albedo", s)).transpose()?;
    scene_albedo(v.as_deref(), mesh).map_err(|e| {
        let s = spec.unwrap_or_default();
        match e {
            AlbedoError::Count(_) => usage!("--albedo '{s}': give one value or r,g,b"),
            AlbedoError::OutOfRange(a) => usage!("--albedo '{s}': {a} is outside [0, 1]"),
        }
    })
}

/// Write `img` to `path` (format from the extension; PNG exposed and tone mapped).
pub fn encode(img: &Image, path: &Path, exposure: f32, tone: ToneMap) -> Result<Vec<u8>> {
    let fmt = output_format(path).map_err(|e| anyhow!("{e}"))?;
    encode_image(img, fmt, &WriteOptions { exposure, tone_map: tone, ..WriteOptions::default() }).map_err(|e| anyhow!("{}: {e}", path.display()))
}

fn read_prt(path: &Path) -> Result<PrtFile> {
    PrtFile::read(path).map_err(|e| anyhow!("{e}"))
}

/// The render's progress on a terminal: the bake's bars, and the path tracer's percentage on a
/// line rewritten in place; the job's short steps are not drawn.
struct RenderBar {
    bar: TerminalBar,
    on: bool,
    path_tracing: AtomicBool,
    done: AtomicU64,
    total: AtomicU64,
    last: AtomicU64,
}

impl RenderBar {
    fn new(quiet: bool) -> RenderBar {
        let z = || AtomicU64::new(0);
        RenderBar { bar: TerminalBar::new(quiet), on: !quiet && std::io::stderr().is_terminal(), path_tracing: AtomicBool::new(false), done: z(), total: z(), last: z() }
    }
}

impl Progress for RenderBar {
    fn stage(&self, name: &str, total: u64, unit: &str) {
        let pt = name == PATH_TRACING;
        self.path_tracing.store(pt, Ordering::Relaxed);
        if pt {
            self.total.store(total, Ordering::Relaxed);
        } else if unit != STEP {
            self.bar.stage(name, total, unit);
        }
    }
    fn advance(&self, n: u64) {
        if !self.path_tracing.load(Ordering::Relaxed) {
            return self.bar.advance(n);
        }
        let done = self.done.fetch_add(n, Ordering::Relaxed) + n;
        let total = self.total.load(Ordering::Relaxed);
        if !self.on || total == 0 {
            return;
        }
        let pct = done * 100 / total;
        if self.last.swap(pct, Ordering::Relaxed) != pct {
            eprint!("\r  path tracing: {pct:3}%");
            if done == total {
                eprintln!();
            }
        }
    }
    fn finish_stage(&self) {
        self.bar.finish_stage();
    }
}

pub fn run(a: Args) -> Result<()> {
    let t_all = Instant::now();
    let say = |m: &str| {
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
    let camera = a.camera.as_deref().map(|s| parse_camera(s, w, h)).transpose().map_err(|e| usage!("{e}"))?;
    let tone: ToneMap = a.tone_map.into();
    if a.exposure.is_some_and(|e| !e.is_finite()) {
        bail_usage!("--exposure must be a finite number of stops");
    }
    let rotation = a.rotate.as_deref().map(parse_rotation_spec).transpose().map_err(|e| usage!("--rotate: {e}"))?;
    // The transfer is read first when --mode is left out: its mode is the default.
    let (mode, prt_file) = match (a.mode, &a.prt) {
        (Some(m), _) => (m.into(), None),
        (None, Some(p)) => {
            let f = read_prt(p)?;
            let m = match f.header.mode {
                shlight_transfer::Mode::Unshadowed => job::RenderMode::Unshadowed,
                shlight_transfer::Mode::Shadowed => job::RenderMode::Shadowed,
                shlight_transfer::Mode::Interreflected => job::RenderMode::Interreflected,
            };
            (m, Some((f, p.display().to_string())))
        }
        (None, None) => bail_usage!(
            "--mode is required (one of irradiance, unshadowed, shadowed, interreflected, glossy, reference, shrm), unless --prt gives a transfer, whose mode is then the default"
        ),
    };
    let mut req = RenderRequest {
        mode,
        width: w,
        height: h,
        camera,
        rotation,
        background: a.background.into(),
        lmax: a.lmax,
        samples: a.samples,
        with_albedo: a.albedo.is_some(),
        bounces: a.bounces,
        seed: a.seed,
        spp: a.spp,
        sampling: a.sampling.map(Sampling::from),
        light_lmax: a.light_lmax,
        phong: a.phong,
        kd: a.kd,
        ks: a.ks,
        brdf: a.brdf.clone(),
        with_shrm: a.shrm.is_some(),
        with_prt: a.prt.is_some(),
        save_prt: a.save_prt.is_some(),
        backfaces: a.backfaces.map(Into::into),
        visibility: a.visibility.map(|v| match v {
            VisibilityKind::On => shlight_render::pathtrace::Visibility::On,
            VisibilityKind::Off => shlight_render::pathtrace::Visibility::Off,
        }),
        spelling: Spelling::Cli,
    };
    let brdf = req.check_modes().map_err(|e| usage!("{e}"))?;
    let backend = match &a.backend {
        Some(b) => b.parse::<Backend>().map_err(|e| usage!("--backend: {e}"))?,
        None => Backend::default(),
    };
    req.check_values().map_err(|e| usage!("{e}"))?;

    // Inputs.
    if !a.mesh.exists() {
        bail!("{}: no such mesh file", a.mesh.display());
    }
    let (mesh_name, light_name) = (a.mesh.display().to_string(), a.light.display().to_string());
    let prt_file = match (prt_file, &a.prt) {
        (Some(f), _) => Some(f),
        (None, Some(p)) => Some((read_prt(p)?, p.display().to_string())),
        (None, None) => None,
    };
    if let Some((p, name)) = &prt_file {
        req.check_transfer_backfaces(p, name).map_err(|e| usage!("{e}"))?;
    }
    let weld = a.weld || prt_file.as_ref().is_some_and(|(p, _)| p.header.flags & FLAG_WELDED != 0);
    let t = Instant::now();
    let mesh = Mesh::load(&a.mesh, &LoadOptions { weld }).map_err(|e| anyhow!("{e}"))?;
    if let Some((p, name)) = &prt_file {
        check_transfer_mesh(&mesh, &mesh_name, p, name)?;
    }
    let env = load_light(&a.light, a.layout.as_deref(), a.sanitize, rotation.as_ref())?;
    let albedo = albedo_of(a.albedo.as_deref(), &mesh)?;
    let scene = Scene::new(mesh, backend).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
    if let Some(v) = a.view {
        let preset = ViewPreset::from(v);
        let cam = PerspectiveCamera::view(&scene.mesh.bounds(), w, h, preset).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
        say(&format!("camera: --view {}: --camera {}", preset.name(), cam.spec()));
        req.camera = Some(cam);
    }
    say(&format!(
        "loaded {} ({} vertices, {} triangles) and {} in {:.2} s; ray tracer: {}",
        a.mesh.display(),
        scene.mesh.positions.len(),
        scene.mesh.triangles.len(),
        a.light.display(),
        t.elapsed().as_secs_f64(),
        scene.tracer.name()
    ));
    let shrm_file = a.shrm.as_deref().map(|p| Shrm::read(p).map_err(|e| anyhow!("{e}"))).transpose()?;

    // Every output (the image, --coverage, --save-prt) is written all or nothing, at the end.
    let outputs = std::cell::RefCell::new(Outputs::new());
    let save = |prt: &PrtFile| -> std::result::Result<(), RenderError> {
        if let Some(p) = &a.save_prt {
            let bytes = prt.to_bytes().map_err(|e| RenderError::new(e.to_string()))?;
            outputs.borrow_mut().stage(p, &bytes).map_err(|e| RenderError::new(format!("{e:#}")))?;
        }
        Ok(())
    };
    let bar = RenderBar::new(a.quiet);
    let inputs = RenderInputs {
        scene: &scene,
        mesh_name: &mesh_name,
        welded: weld,
        env: &env,
        light_name: &light_name,
        albedo: &albedo,
        prt: prt_file.as_ref().map(|(p, n)| (p, n.as_str())),
        shrm: shrm_file.as_ref(),
        brdf: brdf.as_ref(),
    };
    let out = render_job(&req, &inputs, &Hooks { progress: &bar, note: &say, baked: &save }).map_err(|e| anyhow!("{e}"))?;
    let exposure = a.exposure.unwrap_or(out.exposure);
    let bytes = encode(&out.image, &a.output, exposure, tone)?;
    let cov = match &a.coverage {
        Some(p) => Some((p, encode(&out.hits.coverage(), p, 0.0, ToneMap::Clamp)?)),
        None => None,
    };
    let mut out = outputs.into_inner();
    out.stage(&a.output, &bytes)?;
    if let Some((p, b)) = cov {
        out.stage(p, &b)?;
    }
    out.commit()?;
    if let Some(p) = &a.save_prt {
        say(&format!("wrote {}", p.display()));
    }
    say(&format!("wrote {} ({} mode, {}×{}) in {:.2} s total", a.output.display(), req.mode.name(), w, h, t_all.elapsed().as_secs_f64()));
    Ok(())
}
