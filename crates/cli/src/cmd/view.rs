//! `shlight view`: the WebGL2 viewer. Builds the scene (bakes what is missing, projects the
//! light, fits CPCA, builds a reflection map) with the library crates, then serves it with the
//! embedded viewer on 127.0.0.1 or writes it as a static folder.
use crate::{usage, bail_usage};
use crate::cmd::render::{load_light, DEFAULT_BRDF};
use shlight_render::job::{shrm_from_choice, shrm_orders};
use anyhow::{anyhow, bail, Context, Result};
use serde_json::json;
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_glossy::Brdf;
use shlight_maps::{convert::resample, Layout};
use shlight_render::environment::{to_rgb, Environment};
use shlight_render::figures::auto_exposure;
use shlight_render::perspective::PerspectiveCamera;
use shlight_sh::zonal::phong_factors;
use shlight_transfer::cpca::{self, CpcaFile, CpcaOptions};
use shlight_transfer::export::{check_mesh, read_transfer_glb};
use shlight_transfer::format::{FLAG_MESH_ALBEDO, FLAG_WELDED};
use shlight_transfer::progress::{Progress, Silent, TerminalBar};
use shlight_transfer::format::BackFaces;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use shlight_view::scene::{Scene, SceneFiles, SceneGlossy, SceneLight, SceneMesh, SceneShrm, SceneTransfer};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

/// The highest diffuse transfer degree the viewer draws (81 coefficients per vertex).
pub const VIEW_MAX_LMAX: usize = 8;
/// Size of the lat-long copy of the map shown as the "env" background.
const BACKGROUND_SIZE: (usize, usize) = (1024, 512);

/// Real-time relighting in the browser (WebGL2): irradiance (R&H 2001), diffuse PRT (unshadowed,
/// shadowed, interreflected; lmax ≤ 8), glossy PRT (CPCA-compressed transfer matrices, Sloan
/// 2003), SH reflection maps (R&H 2002), and the environment reconstructed at any lmax and window,
/// with the lighting rotated live (SH rotation of the coefficients every frame).
///
/// INPUT is a mesh (.obj, .ply, .gltf, .glb: baked on the spot, with a progress bar), a transfer
/// baked by `shlight prt bake` (.prt, with --mesh), or a GLB written by `shlight prt bake --glb` /
/// `prt export` (its `_SH_T*` transfer and, when present, its CPCA glossy transfer). The light is a
/// map (any layout and format `shlight project` reads) or a radiance coefficient file.
///
/// Serves on 127.0.0.1 only (--port 0: a free port); prints the URL on stdout; stop with Ctrl-C.
/// With --export DIR, writes the same viewer as a static folder (index.html, viewer.js,
/// worker.js, scene.json, scene.bin) that opens from any static web server.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight view data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --no-glossy --no-shrm --export bunny-viewer\n  \
    shlight view data/meshes/bun_zipper_res2.ply --light data/probes/grace_probe.hdr --open\n  \
    shlight view bunny.prt --mesh bunny.ply --light grace.json --port 8080\n  \
    shlight view bunny_prt.glb --light data/probes/rnl_probe.hdr --mode glossy\n  \
    shlight view data/meshes/bun_zipper.ply --light data/probes/grace_probe.hdr --lmax 6 --export bunny-viewer\n\n\
In the page: drag to orbit, right-drag (or shift-drag) to turn the lighting, drop an .hdr/.exr/.pfm\n\
probe to relight with it. Modes: irradiance, unshadowed, shadowed, interreflected, glossy, shrm,\n\
environment.")]
pub struct Args {
    /// Mesh (.obj, .ply, .gltf, .glb), transfer (.prt, needs --mesh) or PRT GLB.
    input: PathBuf,
    /// The mesh a .prt was baked on.
    #[arg(long)]
    mesh: Option<PathBuf>,
    /// Environment map (.hdr, .exr, .pfm, .png…; any layout) or radiance coefficient file (.json).
    #[arg(long)]
    light: PathBuf,
    /// Layout of the light map (default: from its aspect ratio).
    #[arg(long, value_parser = crate::common::layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// Set NaN/Inf and negative texels of the map to zero instead of failing.
    #[arg(long)]
    sanitize: bool,
    /// The mode the page opens in.
    #[arg(long, default_value = "shadowed", value_parser = ["irradiance", "unshadowed", "shadowed", "interreflected", "glossy", "shrm", "environment"])]
    mode: String,
    /// Degree of the diffuse transfer baked on the spot (0..=8).
    #[arg(long, default_value_t = 6)]
    lmax: usize,
    /// Rays per vertex of the bakes (stratified).
    #[arg(long, default_value_t = 128)]
    samples: usize,
    /// Interreflection bounces of the diffuse bake (0: no interreflected mode).
    #[arg(long, default_value_t = 2)]
    bounces: usize,
    /// Seed of the bakes' directions.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Degree of the glossy transfer matrices (0..=8; (lmax+1)^4 floats per vertex).
    #[arg(long, default_value_t = 4)]
    glossy_lmax: usize,
    /// Exponent of the glossy PRT mode's normalized Phong lobe.
    #[arg(long, default_value_t = 16.0)]
    phong: f64,
    /// CPCA clusters of the glossy transfer.
    #[arg(long, default_value_t = 32)]
    clusters: usize,
    /// CPCA principal components per cluster.
    #[arg(long, default_value_t = 6)]
    pca: usize,
    /// Skip the glossy PRT mode (no glossy bake and fit).
    #[arg(long)]
    no_glossy: bool,
    /// BRDF of the SH reflection map mode (see `shlight shrm build --help`).
    #[arg(long, default_value = DEFAULT_BRDF)]
    brdf: String,
    /// Skip the reflection-map mode.
    #[arg(long)]
    no_shrm: bool,
    /// Port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 0)]
    port: u16,
    /// Open the page in the desktop's browser (xdg-open).
    #[arg(long)]
    open: bool,
    /// Write the viewer as a static folder instead of serving it.
    #[arg(long, conflicts_with_all = ["port", "open"])]
    export: Option<PathBuf>,
    /// Ray-tracing backend: obvhs or embree (default: the fastest compiled in).
    #[arg(long)]
    backend: Option<String>,
    /// Merge vertices with identical positions when loading the mesh.
    #[arg(long)]
    weld: bool,
    /// No progress or messages on stderr.
    #[arg(short, long)]
    quiet: bool,
}

/// What the scene is built from (the CLI's arguments, or the demo's choices).
pub struct SceneOptions {
    pub input: PathBuf,
    pub mesh: Option<PathBuf>,
    pub light: PathBuf,
    pub layout: Option<String>,
    pub sanitize: bool,
    pub mode: String,
    pub lmax: usize,
    pub samples: usize,
    pub bounces: usize,
    pub seed: u64,
    pub glossy: Option<GlossyOptions>,
    pub brdf: Option<String>,
    pub backend: Backend,
    pub weld: bool,
    pub quiet: bool,
}

pub struct GlossyOptions {
    pub lmax: usize,
    pub phong: f64,
    pub clusters: usize,
    pub pca: usize,
}

fn file_name(p: &Path) -> String {
    p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

fn extension(p: &Path) -> String {
    p.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase()
}

/// The transfer data of a scene, owned.
#[derive(Default)]
struct Transfers {
    lmax: usize,
    channels: usize,
    albedo_baked: bool,
    samples: usize,
    unshadowed: Option<Vec<f32>>,
    shadowed: Option<Vec<f32>>,
    bounces: Vec<Vec<f32>>,
}

/// What a bake input brings (a .prt or a PRT GLB): the mesh it belongs to, its transfer and
/// optionally its compressed glossy transfer.
struct BakeInput {
    mesh: Mesh,
    transfer: Transfers,
    cpca: Option<CpcaFile>,
    description: String,
}

fn transfers_of_prt(prt: &PrtFile) -> Transfers {
    let h = &prt.header;
    let mut t = Transfers {
        lmax: h.lmax as usize,
        channels: h.channels as usize,
        // A .prt holds ρ·T (its own albedo): the viewer must not multiply again.
        albedo_baked: true,
        samples: h.samples as usize,
        ..Default::default()
    };
    match h.mode {
        Mode::Unshadowed => t.unshadowed = Some(prt.front_diffuse().to_vec()),
        Mode::Shadowed => t.shadowed = Some(prt.front_diffuse().to_vec()),
        // The total transfer, bounces not separated: one "bounce" layer with no shadowed layer,
        // so the viewer's interreflected sum (shadowed + Σ bounces) is the total.
        Mode::Interreflected => t.bounces = vec![prt.front_diffuse().to_vec()],
    }
    t
}

fn load_bake_input(o: &SceneOptions, say: &dyn Fn(String)) -> Result<Option<BakeInput>> {
    let ext = extension(&o.input);
    if ext == "prt" {
        let mesh_path = o.mesh.as_ref().ok_or_else(|| usage!("{}: a .prt holds no mesh: give the mesh it was baked on with --mesh", o.input.display()))?;
        let prt = PrtFile::read(&o.input).map_err(|e| anyhow!("{e}"))?;
        let weld = o.weld || prt.header.flags & FLAG_WELDED != 0;
        let mesh = Mesh::load(mesh_path, &LoadOptions { weld }).map_err(|e| anyhow!("{e}"))?;
        check_mesh(&mesh, &prt.header).map_err(|e| anyhow!("{} does not match {}: {e}", mesh_path.display(), o.input.display()))?;
        let description = format!("{} ({} transfer, lmax {})", file_name(&o.input), prt.header.mode.name(), prt.header.lmax);
        say(format!("read {description}"));
        let mut transfer = transfers_of_prt(&prt);
        if prt.header.mode != Mode::Unshadowed {
            // Unshadowed transfer needs no rays (T = ρ/π Â_l y(N)): add it, with the bake's albedo,
            // so the viewer can show what the shadows and bounces add.
            let h = &prt.header;
            let albedo = if h.flags & FLAG_MESH_ALBEDO != 0 { Albedo::Mesh } else { Albedo::Constant(h.albedo[..h.channels as usize].to_vec()) };
            let tracer = mesh.tracer(o.backend).map_err(|e| anyhow!("{}: {e}", mesh_path.display()))?;
            let ub = BakeOptions { lmax: h.lmax as usize, mode: Mode::Unshadowed, albedo, welded: weld, ..Default::default() };
            let u = run_bake(&mesh, tracer.as_ref(), &ub, true).map_err(|e| anyhow!("{}: {e}", mesh_path.display()))?;
            transfer.unshadowed = Some(u.prt.diffuse);
        }
        let mut input = BakeInput { mesh, transfer, cpca: None, description };
        if prt.header.glossy_channels > 0 {
            if let Some(g) = &o.glossy {
                input.cpca = Some(fit_cpca(&prt, g, say)?);
            }
        }
        return Ok(Some(input));
    }
    if o.mesh.is_some() {
        bail_usage!("--mesh is for a .prt input ({} is not one)", o.input.display());
    }
    if ext == "glb" {
        let bytes = shlight_sh::coeffs_file::read_file_capped(&o.input, shlight_transfer::format::MAX_TRANSFER_FILE_BYTES, "a GLB")
            .with_context(|| format!("cannot read {}", o.input.display()))?;
        if let Some(g) = read_transfer_glb(&bytes).map_err(|e| anyhow!("{}: {e}", o.input.display()))? {
            let description = format!("{} (GLB with {} transfer, lmax {}{})", file_name(&o.input), g.mode.name(), g.lmax, if g.cpca.is_some() { ", CPCA glossy transfer" } else { "" });
            say(format!("read {description}"));
            let prt_like = Transfers {
                lmax: g.lmax,
                channels: g.channels,
                albedo_baked: true,
                samples: g.samples,
                unshadowed: (g.mode == Mode::Unshadowed).then(|| g.transfer.clone()),
                shadowed: (g.mode == Mode::Shadowed).then(|| g.transfer.clone()),
                bounces: if g.mode == Mode::Interreflected { vec![g.transfer.clone()] } else { vec![] },
            };
            let mesh = Mesh::load(&o.input, &LoadOptions { weld: o.weld }).map_err(|e| anyhow!("{e}"))?;
            if mesh.positions.len() != g.vertices {
                bail!("{}: the mesh has {} vertices but its transfer attributes {}", o.input.display(), mesh.positions.len(), g.vertices);
            }
            return Ok(Some(BakeInput { mesh, transfer: prt_like, cpca: g.cpca, description }));
        }
    }
    Ok(None)
}

fn fit_cpca(prt: &PrtFile, g: &GlossyOptions, say: &dyn Fn(String)) -> Result<CpcaFile> {
    let t = Instant::now();
    let (pts, dim) = cpca::points_of(prt).map_err(|e| anyhow!("{e}"))?;
    let fit = cpca::fit(pts, dim, &CpcaOptions { clusters: g.clusters, pca: g.pca, iterations: 20 }).map_err(|e| anyhow!("CPCA: {e}"))?;
    say(format!(
        "fitted CPCA to the glossy transfer: {} clusters × {} components, relative squared error {:.4} ({:.2} s)",
        fit.clusters.len(),
        fit.pca,
        fit.relative_error(),
        t.elapsed().as_secs_f64()
    ));
    Ok(CpcaFile::from_fit(prt, &fit))
}

fn run_bake(mesh: &Mesh, tracer: &dyn shlight_geometry::RayTracer, o: &BakeOptions, quiet: bool) -> Result<shlight_transfer::BakeResult> {
    let bar = TerminalBar::new(quiet);
    let p: &dyn Progress = if quiet { &Silent } else { &bar };
    bake(mesh, tracer, o, p).map_err(|e| anyhow!("{e}"))
}

/// Build the viewer's scene.
pub fn build_scene(o: &SceneOptions) -> Result<SceneFiles> {
    let t_all = Instant::now();
    let quiet = o.quiet;
    let say = |m: String| {
        if !quiet {
            eprintln!("{m}");
        }
    };
    if o.lmax > VIEW_MAX_LMAX {
        bail_usage!("--lmax {} is out of range for the viewer (0..={VIEW_MAX_LMAX})", o.lmax);
    }
    if let Some(g) = &o.glossy {
        if g.lmax > shlight_transfer::MAX_GLOSSY_LMAX.min(VIEW_MAX_LMAX) {
            bail_usage!("--glossy-lmax {} is out of range (0..={})", g.lmax, shlight_transfer::MAX_GLOSSY_LMAX.min(VIEW_MAX_LMAX));
        }
        if !(g.phong.is_finite() && g.phong >= 0.0) {
            bail_usage!("--phong {} must be a finite number ≥ 0", g.phong);
        }
        if g.clusters == 0 || g.pca == 0 {
            bail_usage!("--clusters and --pca must be at least 1");
        }
    }
    if o.samples == 0 {
        bail_usage!("--samples must be at least 1");
    }
    let brdf = o.brdf.as_deref().map(|b| Brdf::parse(b).map_err(|e| crate::common::brdf_error(b, e))).transpose()?;
    if !o.input.exists() {
        bail!("{}: no such file", o.input.display());
    }
    // The light first: a bad light fails before any bake.
    let t = Instant::now();
    let env = load_light(&o.light, o.layout.as_deref(), o.sanitize, None)?;
    // One projection serves both: the reflection map's order choice needs the light to lmax 32,
    // whose first bands are the viewer's lmax-8 light.
    let shrm_orders_probe = brdf.as_ref().map(|b| shrm_orders(&env, &o.light.display().to_string(), b, None)).transpose()?;
    let light8 = match &shrm_orders_probe {
        Some((_, probe)) => probe.with_lmax(VIEW_MAX_LMAX).map_err(|e| anyhow!("{e}"))?,
        None => env.coeffs(VIEW_MAX_LMAX).map_err(|e| anyhow!("{}: {e}", o.light.display()))?,
    };
    let light = to_rgb(&light8).map_err(|e| anyhow!("{}: {e}", o.light.display()))?;
    let background = match &env {
        Environment::Map { map, .. } => {
            let (w, h) = BACKGROUND_SIZE;
            let ll = resample(map, Layout::LatLong, w, h, 2).map_err(|e| anyhow!("{}: {e}", o.light.display()))?;
            Some((w, h, ll.images()[0].data().to_vec()))
        }
        Environment::Sh(_) => None,
    };
    say(format!("light {}: coefficients to lmax {VIEW_MAX_LMAX} in {:.2} s", o.light.display(), t.elapsed().as_secs_f64()));

    let bake_input = load_bake_input(o, &say)?;
    let baked_here = bake_input.is_none();
    let (mesh, mut transfer, mut cpca, bake_desc) = match bake_input {
        Some(b) => (b.mesh, Some(b.transfer), b.cpca, Some(b.description)),
        None => {
            let mesh = Mesh::load(&o.input, &LoadOptions { weld: o.weld }).map_err(|e| anyhow!("{e}"))?;
            (mesh, None, None, None)
        }
    };
    let nv = mesh.positions.len();
    say(format!("mesh {}: {nv} vertices, {} triangles", o.input.display(), mesh.triangles.len()));
    let tracer = if baked_here { Some(mesh.tracer(o.backend).map_err(|e| anyhow!("{}: {e}", o.input.display()))?) } else { None };

    let mut notes = Vec::new();
    if let Some(d) = &bake_desc {
        notes.push(format!("transfer read from {d}"));
    }
    if baked_here {
        let tracer = tracer.as_deref().expect("built for the bake");
        let (albedo, albedo_baked) = match &mesh.albedo {
            Some(_) => (Albedo::Mesh, true),
            None => (Albedo::Constant(vec![1.0]), false),
        };
        let t = Instant::now();
        let (mode, bounces) = if o.bounces > 0 { (Mode::Interreflected, o.bounces) } else { (Mode::Shadowed, 0) };
        // Two-sided, as `shlight prt bake` and `shlight render` bake by default, so the viewer's
        // front sides are the CLI's; the scene carries the front sides only (each result holds
        // the front block, then the back block).
        let bo = BakeOptions {
            lmax: o.lmax,
            mode,
            bounces,
            samples: o.samples,
            albedo: albedo.clone(),
            seed: o.seed,
            keep_bounces: true,
            welded: o.weld,
            backfaces: BackFaces::TwoSided,
            ..Default::default()
        };
        let r = run_bake(&mesh, tracer, &bo, quiet).map_err(|e| anyhow!("{}: {e}", o.input.display()))?;
        let front = r.prt.front_diffuse().len();
        let mut kept: Vec<Vec<f32>> = r.bounce_transfer.into_iter().map(|mut t| {
            t.truncate(front);
            t
        }).collect();
        let shadowed = if kept.is_empty() { r.prt.front_diffuse().to_vec() } else { kept.remove(0) };
        let ub = BakeOptions { lmax: o.lmax, mode: Mode::Unshadowed, albedo, ..Default::default() };
        let u = run_bake(&mesh, tracer, &ub, true).map_err(|e| anyhow!("{}: {e}", o.input.display()))?;
        let msg = format!(
            "baked diffuse transfer: lmax {}, {} rays per vertex, {} bounce{}, seed {}, {} albedo ({:.2} s)",
            o.lmax,
            o.samples,
            bounces,
            if bounces == 1 { "" } else { "s" },
            o.seed,
            if albedo_baked { "the mesh's vertex-colour" } else { "unit (applied live)" },
            t.elapsed().as_secs_f64()
        );
        say(msg.clone());
        notes.push(msg);
        transfer = Some(Transfers {
            lmax: o.lmax,
            channels: r.prt.header.channels as usize,
            albedo_baked,
            samples: o.samples,
            unshadowed: Some(u.prt.diffuse),
            shadowed: Some(shadowed),
            bounces: kept,
        });
        if let Some(g) = &o.glossy {
            let t = Instant::now();
            let go = BakeOptions {
                lmax: g.lmax,
                mode: Mode::Shadowed,
                samples: o.samples,
                glossy: true,
                albedo: Albedo::Constant(vec![1.0]),
                seed: o.seed,
                welded: o.weld,
                ..Default::default()
            };
            let r = run_bake(&mesh, tracer, &go, quiet).map_err(|e| anyhow!("{}: {e}", o.input.display()))?;
            let msg = format!("baked glossy transfer matrices: lmax {}, {} rays per vertex ({:.2} s)", g.lmax, o.samples, t.elapsed().as_secs_f64());
            say(msg.clone());
            notes.push(msg);
            cpca = Some(fit_cpca(&r.prt, g, &say)?);
        }
    }
    if o.glossy.is_none() {
        cpca = None; // --no-glossy also drops a GLB's glossy transfer
    }
    let glossy_factors = match (&cpca, &o.glossy) {
        (Some(c), Some(g)) => Some((g.phong, phong_factors(g.phong, c.lmax as usize).map_err(|e| anyhow!("Phong exponent {}: {e}", g.phong))?)),
        _ => None,
    };

    // The reflection map, built exactly as `shlight render --mode shrm` builds it.
    let shrm = match (&brdf, shrm_orders_probe) {
        (Some(b), Some((c, probe))) => {
            let t = Instant::now();
            let base = if probe.lmax() >= c.lmax { probe } else { env.coeffs(c.lmax).map_err(|e| anyhow!("{}: {e}", o.light.display()))? };
            let m = shrm_from_choice(&to_rgb(&base).map_err(|e| anyhow!("{e}"))?, b, &c)?;
            let msg = format!(
                "built an SH reflection map for {}: P_L {}, P_B {}, {}×{} grid ({:.2} s)",
                b.canonical(),
                c.lmax,
                c.view_lmax,
                m.rows,
                m.cols,
                t.elapsed().as_secs_f64()
            );
            say(msg.clone());
            notes.push(msg);
            Some(m)
        }
        _ => None,
    };

    let camera = PerspectiveCamera::framing(&mesh.bounds(), 1, 1).map_err(|e| anyhow!("{}: {e}", o.input.display()))?;
    let light_flat: Vec<f32> = light.as_slice().iter().map(|&v| v as f32).collect();
    let title = format!("{} under {}", file_name(&o.input), file_name(&o.light));
    let bake_input_name = (!baked_here).then(|| file_name(&o.input));
    let scene = Scene {
        title,
        // File names only: an exported folder must not leak the author's paths.
        sources: json!({
            "mesh": file_name(o.mesh.as_ref().unwrap_or(&o.input)),
            "light": file_name(&o.light),
            "bake": bake_input_name,
        }),
        mesh: SceneMesh { positions: &mesh.positions, normals: &mesh.normals, triangles: &mesh.triangles, albedo: mesh.albedo.as_deref() },
        camera: json!({"eye": camera.eye, "target": camera.target, "up": camera.up, "fov": camera.fov}),
        light: SceneLight {
            lmax: VIEW_MAX_LMAX,
            coeffs: &light_flat,
            auto_exposure: auto_exposure(&light),
            background: background.as_ref().map(|(w, h, d)| (*w, *h, d.as_slice())),
        },
        transfer: transfer.as_mut().map(|t| SceneTransfer {
            lmax: t.lmax,
            channels: t.channels,
            albedo_baked: t.albedo_baked,
            samples: t.samples,
            seed: o.seed,
            unshadowed: t.unshadowed.as_deref(),
            shadowed: t.shadowed.as_deref(),
            bounces: t.bounces.iter().map(|b| b.as_slice()).collect(),
        }),
        glossy: match (&cpca, &glossy_factors) {
            (Some(c), Some((phong, f))) => Some(SceneGlossy {
                lmax: c.lmax as usize,
                clusters: c.clusters as usize,
                pca: c.pca as usize,
                channels: c.glossy_channels as usize,
                phong: *phong,
                factors: f,
                relative_sq_error: c.relative_sq_error,
                cluster_data: &c.cluster_data,
                assignment: &c.assignment,
                weights: &c.weights,
            }),
            _ => None,
        },
        shrm: shrm.as_ref().map(|m| SceneShrm {
            brdf: &m.brdf,
            frame: m.frame.name(),
            lmax: m.lmax,
            view_lmax: m.view_lmax,
            rows: m.rows,
            cols: m.cols,
            channels: m.channels,
            data: &m.data,
            view_fresnel_f0: m.view_fresnel,
        }),
        initial_mode: o.mode.clone(),
        notes,
    };
    let files = scene.to_files().map_err(|e| anyhow!("scene: {e}"))?;
    say(format!("scene: {:.1} MB of arrays, built in {:.2} s", files.bin.len() as f64 / 1e6, t_all.elapsed().as_secs_f64()));
    Ok(files)
}

pub fn run(a: Args) -> Result<()> {
    let backend = match &a.backend {
        Some(b) => b.parse::<Backend>().map_err(|e| usage!("--backend: {e}"))?,
        None => Backend::default(),
    };
    if let Some(d) = &a.export {
        if d.exists() && !d.is_dir() {
            bail!("--export {}: exists and is not a folder", d.display());
        }
    }
    let o = SceneOptions {
        input: a.input.clone(),
        mesh: a.mesh.clone(),
        light: a.light.clone(),
        layout: a.layout.clone(),
        sanitize: a.sanitize,
        mode: a.mode.clone(),
        lmax: a.lmax,
        samples: a.samples,
        bounces: a.bounces,
        seed: a.seed,
        glossy: (!a.no_glossy).then_some(GlossyOptions { lmax: a.glossy_lmax, phong: a.phong, clusters: a.clusters, pca: a.pca }),
        brdf: (!a.no_shrm).then(|| a.brdf.clone()),
        backend,
        weld: a.weld,
        quiet: a.quiet,
    };
    let files = build_scene(&o)?;
    if let Some(dir) = &a.export {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let mut out = crate::common::Outputs::new();
        for (name, bytes) in shlight_view::site_files(&files) {
            out.stage(&dir.join(name), bytes)?;
        }
        out.commit()?;
        if !a.quiet {
            eprintln!("wrote the viewer to {} (open {}/index.html through any static web server)", dir.display(), dir.display());
        }
        return Ok(());
    }
    let server = shlight_view::server::Server::bind(a.port, shlight_view::routes(files)).map_err(|e| anyhow!("cannot listen on 127.0.0.1:{}: {e}", a.port))?;
    let url = server.url();
    {
        let mut out = std::io::stdout().lock();
        writeln!(out, "{url}").and_then(|_| out.flush()).context("cannot write to stdout")?;
    }
    if !a.quiet {
        eprintln!("serving the viewer at {url} (127.0.0.1 only; Ctrl-C to stop)");
    }
    if a.open {
        if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
            eprintln!("shlight: cannot open a browser (xdg-open: {e}); open {url} yourself");
        }
    }
    server.serve(Arc::new(AtomicBool::new(false)));
    Ok(())
}
