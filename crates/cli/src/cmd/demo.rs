//! `shlight demo`: the whole pipeline on the data shipped in the repository, as one static HTML
//! page of figures with their errors and timings.
use crate::cmd::demo_plots::PlotInputs;
use crate::common::Outputs;
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Value};
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_glossy::brdf_sh::{coefficients, Spectrum, DEFAULT_MAX_BYTES};
use shlight_glossy::reference::{brute_force_many, Environment as GlossyEnv};
use shlight_glossy::shrm::build as build_shrm;
use shlight_glossy::brdf_sh::{lighting_lmax_for, DEFAULT_EPSILON};
use shlight_glossy::{choose_orders, Brdf};
use shlight_maps::brute_force::TexelSet;
use shlight_maps::convert::resample;
use shlight_maps::io::{encode_image, ImageFormat, ToneMap, WriteOptions};
use shlight_maps::load::load_map;
use shlight_maps::reconstruct::{compare as compare_map, render as render_map};
use shlight_maps::{project, EnvMap, Image, Layout, ProjectOptions};
use shlight_render::compare::{auto_range, compare, heat_map, percent_label, CompareStats, Mask};
use shlight_render::environment::Environment;
use shlight_render::figures::{auto_exposure, diffuse_reference, diffuse_sh};
use shlight_render::mesh::{trace_primary_with, BackFaces, Scene, VertexAlbedo};
use shlight_render::pathtrace::{path_trace, PathOptions, Sampling};
use shlight_render::perspective::PerspectiveCamera;
use shlight_render::prt::{render_diffuse, render_glossy};
use shlight_render::GBuffer;
use shlight_sh::window::WindowSpec;
use shlight_transfer::progress::{Progress, TerminalBar};
use std::sync::atomic::{AtomicUsize, Ordering};
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Run the whole pipeline on built-in data and write DIR/index.html: the light probe and its SH
/// reconstructions (lmax 2, 4, 8, with and without a Hanning window); R&H's 9-term irradiance
/// against brute-force convolution on a sphere and on the bunny; unshadowed, shadowed and
/// interreflected PRT against the path-traced reference (with the band-limited light, which
/// isolates the transfer's error, and with the full probe); glossy PRT and an SH reflection map
/// against brute force. Every figure has its errors and timings beside it.
///
/// Data (in the repository's data/ folder, with attribution in data/SOURCES.md): Paul Debevec's
/// Grace Cathedral light probe (grace_probe.hdr) and the Stanford bunny (bun_zipper_res2.ply).
/// Progress goes to stderr; the page and its PNGs (relative links) go to DIR.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  \
    shlight demo                      (writes demo-out/index.html)\n  \
    shlight demo -o /tmp/demo --quick\n\n\
--quick runs every stage at small sizes and sample counts (about 10 s on 2 cores: a first look, tests\n\
and CI; its viewer's glossy mode at lmax 2).")]
pub struct Args {
    /// Output folder (created if missing).
    #[arg(short = 'o', long = "output", alias = "out", value_name = "DIR", default_value = "demo-out")]
    out: PathBuf,
    /// Small images and few samples: every stage, in seconds.
    #[arg(long)]
    quick: bool,
    /// The data folder (default: ./data if it has the demo's files, else the repository's).
    #[arg(long)]
    data: Option<PathBuf>,
}

/// One scale for every PRT-vs-reference heat map, so they compare at a glance.
const PRT_RANGE: f64 = 0.25;

/// Exposure of the environment figures relative to the rest, in stops.
const ENV_STOPS: f32 = -2.0;

const PROBE: &str = "probes/grace_probe.hdr";
const MESH: &str = "meshes/bun_zipper_res2.ply";

/// Sizes and sample counts of one run.
struct Settings {
    quick: bool,
    /// Bunny renders (square).
    render: usize,
    /// Sphere figures.
    sphere: usize,
    /// Lat-long figures (width; height is half).
    env_w: usize,
    /// Lat-long resampling the brute-force irradiance runs over (width).
    bf_w: usize,
    prt_lmax: usize,
    samples: usize,
    bounces: usize,
    glossy_lmax: usize,
    glossy_samples: usize,
    phong: f64,
    spp_band: usize,
    spp_full: usize,
    shrm_sphere: usize,
    shrm_env: usize,
    albedo: f32,
}

impl Settings {
    fn new(quick: bool) -> Self {
        if quick {
            Settings {
                quick,
                render: 96,
                sphere: 64,
                env_w: 128,
                bf_w: 64,
                prt_lmax: 4,
                samples: 64,
                bounces: 2,
                glossy_lmax: 4,
                glossy_samples: 64,
                phong: 16.0,
                spp_band: 16,
                spp_full: 16,
                shrm_sphere: 48,
                shrm_env: 24,
                albedo: 0.8,
            }
        } else {
            Settings {
                quick,
                render: 256,
                sphere: 192,
                env_w: 256,
                bf_w: 256,
                prt_lmax: 6,
                samples: 512,
                bounces: 2,
                glossy_lmax: 6,
                glossy_samples: 256,
                phong: 16.0,
                spp_band: 512,
                spp_full: 256,
                shrm_sphere: 128,
                shrm_env: 64,
                albedo: 0.8,
            }
        }
    }
}

/// One figure on the page.
struct Figure {
    file: String,
    title: String,
    lines: Vec<String>,
}

struct Section {
    title: String,
    intro: String,
    figures: Vec<Figure>,
}

/// Everything the run produces: encoded files, page sections, timings, numbers.
struct Demo {
    t0: Instant,
    files: Vec<(String, Vec<u8>)>,
    sections: Vec<Section>,
    timings: Vec<(String, f64)>,
    summary: serde_json::Map<String, Value>,
    exposure: f32,
    /// The interactive viewer's scene, written to DIR/viewer/.
    viewer: Option<shlight_view::scene::SceneFiles>,
    /// The output folder as given (for the page's instructions).
    out_dir: String,
}

/// A path tracer's progress callback (cumulative `(done, total)` pixels) driving `bar`, a
/// terminal bar on stderr (drawn only on a terminal): one stage per pass.
fn pixel_bar<'a>(what: &'a str, bar: &'a TerminalBar) -> impl Fn(usize, usize) + Sync + 'a {
    let last = AtomicUsize::new(usize::MAX);
    move |done, total| {
        let prev = last.swap(done, Ordering::Relaxed);
        if prev == usize::MAX || done < prev {
            bar.stage(what, total as u64, "pixels");
            bar.advance(done as u64);
        } else {
            bar.advance((done - prev) as u64);
        }
        if done == total {
            bar.finish_stage();
        }
    }
}

fn secs(t: Instant) -> f64 {
    t.elapsed().as_secs_f64()
}

fn ms(s: f64) -> String {
    if s < 1.0 {
        format!("{:.0} ms", s * 1e3)
    } else {
        format!("{s:.2} s")
    }
}

impl Demo {
    fn progress(&self, what: &str) {
        eprintln!("[{:6.1} s] {what}", secs(self.t0));
    }

    fn time(&mut self, what: &str, s: f64) {
        self.timings.push((what.to_string(), s));
    }

    /// Encode a PNG (exposure `ev`) under img/NAME.png and return its page-relative path.
    fn png(&mut self, name: &str, img: &Image, ev: f32, tone: ToneMap) -> Result<String> {
        let bytes = encode_image(img, ImageFormat::Png, &WriteOptions { exposure: ev, tone_map: tone, ..WriteOptions::default() })
            .map_err(|e| anyhow!("{name}: {e}"))?;
        let rel = format!("img/{name}.png");
        self.files.push((rel.clone(), bytes));
        Ok(rel)
    }

    /// A radiance image exposed like every other figure of the probe.
    fn radiance(&mut self, name: &str, img: &Image) -> Result<String> {
        let ev = self.exposure;
        self.png(name, img, ev, ToneMap::Aces)
    }

    /// An environment (probe or reconstruction): [`ENV_STOPS`] darker, so its bright parts show.
    fn environment(&mut self, name: &str, img: &Image) -> Result<String> {
        let ev = self.exposure + ENV_STOPS;
        self.png(name, img, ev, ToneMap::Aces)
    }

    /// A heat map of `a` against `b` (mask: `cov`), its statistics, and the figure.
    fn heat(&mut self, name: &str, title: &str, a: &Image, b: &Image, mask: &Mask, range: Option<f64>) -> Result<(CompareStats, Figure)> {
        let (st, rel) = compare(a, b, mask).map_err(|e| anyhow!("{title}: {e}"))?;
        let range = range.unwrap_or_else(|| auto_range(&rel));
        let img = heat_map(&rel, a.width(), a.height(), range).map_err(|e| anyhow!("{e}"))?;
        let file = self.png(name, &img, 0.0, ToneMap::Clamp)?;
        let fig = Figure {
            file,
            title: title.to_string(),
            lines: vec![
                format!("error vs the peak: mean {}, max {}", pct(st.mean_vs_peak), pct(st.max_vs_peak)),
                format!("relative error: mean {}, max {}", pct(st.mean_rel), pct(st.max_rel)),
                format!("RMSE {:.3e}, PSNR {:.1} dB", st.rmse, st.psnr),
                format!("heat map: relative error of the luminance, 0 – {} (bar)", percent_label(range)),
            ],
        };
        Ok((st, fig))
    }
}

/// What each error figure of the page measures, and why some of them are large.
const ERROR_MEASURES_HTML: &str = "<details open><summary><b>What the error numbers mean</b></summary><ul>\
<li><b>Error vs the peak</b> (quote this one for renders): the luminance difference as a fraction of the reference's \
brightest pixel, |Y − Y<sub>ref</sub>| / max Y<sub>ref</sub>, averaged over the compared pixels. It does not explode in \
dark regions.</li>\
<li><b>Relative error</b>: |Y − Y<sub>ref</sub>| / max(|Y<sub>ref</sub>|, 1% of max Y<sub>ref</sub>) per pixel (pixels darker \
than 1% of the peak are measured against 1% of it); the heat maps show this one. It weighs a dim pixel like a bright one, so \
it is the stricter figure: a render can be within 1% of the peak everywhere and still show 10% relative error in its \
shadows.</li>\
<li><b>Relative L2 of a reconstruction</b> (section 1): ‖L<sub>lmax</sub> − L‖ / ‖L‖ over every texel of the probe, weighted \
by solid angle. A real probe's energy sits in small bright sources (the cathedral's windows), i.e. at frequencies far above \
lmax 8, so even the best band-limited approximation misses most of the L2 norm: 90% and more is expected, and it falls only \
slowly with lmax. A window (Hanning) damps the highest bands further to remove ringing (the negative area it reports), so \
its L2 error is <i>larger</i>: it trades sharpness for no negative light. Diffuse lighting needs only the first 9 \
coefficients, which is why irradiance (section 2) is within a few percent although the reconstruction is not.</li>\
<li><b>Reflection map (SHRM) vs brute force</b>: <code>shrm build</code> picks its orders from an estimated error that is an \
energy-weighted RMS over the sphere of reflection directions; the figure shows the per-pixel relative error, which weighs \
the dark parts of the probe, where truncation rings, as much as the bright ones, hence a mean of several percent for a \
1% estimate.</li></ul></details>";

fn pct(x: f64) -> String {
    if x >= 0.1 {
        format!("{:.1}%", 100.0 * x)
    } else {
        format!("{:.2}%", 100.0 * x)
    }
}

fn stats_json(s: &CompareStats) -> Value {
    s.to_json()
}

/// The data folder: the one given, ./data if it has the demo's files, else the repository's.
fn data_dir(given: Option<&Path>) -> Result<PathBuf> {
    let has = |d: &Path| d.join(PROBE).is_file() && d.join(MESH).is_file();
    if let Some(d) = given {
        if !has(d) {
            bail!("--data {}: needs {PROBE} and {MESH} inside", d.display());
        }
        return Ok(d.to_path_buf());
    }
    let cwd = PathBuf::from("data");
    if has(&cwd) {
        return Ok(cwd);
    }
    let repo = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../data"));
    if has(&repo) {
        return Ok(repo);
    }
    bail!("cannot find the demo data ({PROBE} and {MESH}) in ./data or {}; pass --data DIR", repo.display())
}

fn latlong_image(m: &EnvMap) -> Image {
    m.images()[0].clone()
}

pub fn run(a: Args) -> Result<()> {
    let s = Settings::new(a.quick);
    let data = data_dir(a.data.as_deref())?;
    if a.out.exists() && !a.out.is_dir() {
        bail!("--output {}: exists and is not a folder", a.out.display());
    }
    let mut d = Demo { t0: Instant::now(), files: Vec::new(), sections: Vec::new(), timings: Vec::new(), summary: Default::default(), exposure: 0.0, viewer: None, out_dir: a.out.display().to_string() };
    d.progress(&format!("shlight demo{} → {}", if s.quick { " --quick" } else { "" }, a.out.display()));

    // ---- 1. The probe and its reconstructions -------------------------------------------------
    let probe_path = data.join(PROBE);
    let t = Instant::now();
    let probe = load_map(&probe_path, None).map_err(|e| anyhow!("{e}"))?;
    let t_load = secs(t);
    d.time("read the probe (1000×1000 RGBE)", t_load);
    d.progress("projecting the probe onto SH (lmax 8)");
    let t = Instant::now();
    let c8 = project(&probe, &ProjectOptions::new(8)).map_err(|e| anyhow!("{}: {e}", probe_path.display()))?;
    let t_proj = secs(t);
    d.time("project the probe at lmax 8 (exact texel solid angles)", t_proj);
    d.exposure = auto_exposure(&c8);
    let (ew, eh) = (s.env_w, s.env_w / 2);
    let t = Instant::now();
    let ll = resample(&probe, Layout::LatLong, ew, eh, 2).map_err(|e| anyhow!("{e}"))?;
    d.time("resample the probe to lat-long for display", secs(t));
    let mut sec = Section {
        title: "1. The light probe and its SH reconstructions".into(),
        intro: format!(
            "Grace Cathedral (Debevec), an angular map of {}×{} texels, projected onto real SH with exact texel solid angles \
             ({} at lmax 8), then reconstructed at lmax 2, 4 and 8, raw and with a Hanning window (h_l = ½(1 + cos(π l/(lmax+1)))). \
             Shown as lat-long maps (+y up, centre column −z), 2 stops darker than the renders. Errors against every texel of the probe: relative L2 and the \
             fraction of the sphere where the reconstruction goes negative (ringing).",
            probe.size().0,
            probe.size().1,
            ms(t_proj)
        ),
        figures: Vec::new(),
    };
    let f = d.environment("probe_latlong", &latlong_image(&ll))?;
    sec.figures.push(Figure { file: f, title: "the probe".into(), lines: vec![format!("read in {}", ms(t_load))] });
    let mut recon = Vec::new();
    for l in [2usize, 4, 8] {
        for win in [false, true] {
            d.progress(&format!("reconstructing at lmax {l}{}", if win { " with a Hanning window" } else { "" }));
            let mut c = c8.with_lmax(l)?;
            if win {
                let spec: WindowSpec = "hanning".parse().map_err(|e| anyhow!("{e}"))?;
                c = spec.apply(&c)?.coeffs;
            }
            let t = Instant::now();
            let m = render_map(&c, Layout::LatLong, ew, eh).map_err(|e| anyhow!("{e}"))?;
            let t_r = secs(t);
            let cmp = compare_map(&c, &probe).map_err(|e| anyhow!("{e}"))?;
            let name = format!("recon_l{l}{}", if win { "_hanning" } else { "" });
            let f = d.environment(&name, &latlong_image(&m))?;
            sec.figures.push(Figure {
                file: f,
                title: format!("lmax {l}{}", if win { ", Hanning" } else { "" }),
                lines: vec![
                    format!("rel. L2 error {}", pct(cmp.rel_l2_all)),
                    format!("negative on {} of the sphere", pct(cmp.negative_fraction)),
                    format!("rendered in {}", ms(t_r)),
                ],
            });
            recon.push(json!({"lmax": l, "window": if win { "hanning" } else { "none" }, "rel_l2": cmp.rel_l2_all, "negative_fraction": cmp.negative_fraction}));
        }
    }
    d.summary.insert("reconstruction".into(), json!(recon));
    d.sections.push(sec);

    // ---- 2. Irradiance: 9 terms vs brute force -----------------------------------------------
    d.progress("irradiance: brute-force convolution vs 9 SH terms (sphere)");
    let bf_map = resample(&probe, Layout::LatLong, s.bf_w, s.bf_w / 2, 2).map_err(|e| anyhow!("{e}"))?;
    let texels = TexelSet::from_envmap(&bf_map).map_err(|e| anyhow!("{e}"))?;
    let c_bf = project(&bf_map, &ProjectOptions::new(2)).map_err(|e| anyhow!("{e}"))?;
    let g = GBuffer::unit_sphere(s.sphere);
    let t = Instant::now();
    let sph_ref = diffuse_reference(&g, &texels, 1.0).map_err(|e| anyhow!("{e}"))?;
    let t_bf = secs(t);
    let t = Instant::now();
    let sph_sh = diffuse_sh(&g, &c_bf, 2, 1.0).map_err(|e| anyhow!("{e}"))?;
    let t_sh = secs(t);
    d.time(&format!("brute-force irradiance, sphere ({} normals × {} texels)", g.points.len(), texels.len()), t_bf);
    d.time("9-term SH irradiance, sphere", t_sh);
    let mut sec = Section {
        title: "2. Irradiance: 9 SH terms vs brute force".into(),
        intro: format!(
            "Ramamoorthi & Hanrahan 2001: E(n) from nine coefficients (lmax 2) against the exact convolution of every texel \
             of the probe resampled to a {}×{} lat-long map (the SH is projected from the same map, so the difference is the \
             truncation alone). White Lambertian surfaces, exit radiance E/π. Orthographic sphere from +z; the bunny as below.",
            s.bf_w,
            s.bf_w / 2
        ),
        figures: Vec::new(),
    };
    let f = d.radiance("irr_sphere_bruteforce", &sph_ref)?;
    sec.figures.push(Figure { file: f, title: "sphere, brute force".into(), lines: vec![format!("{} normals × {} texels in {}", g.points.len(), texels.len(), ms(t_bf))] });
    let f = d.radiance("irr_sphere_sh9", &sph_sh)?;
    sec.figures.push(Figure { file: f, title: "sphere, 9 SH terms".into(), lines: vec![format!("in {}", ms(t_sh))] });
    let (st_sph, fig) = d.heat("irr_sphere_error", "sphere: |SH − brute force| / brute force", &sph_sh, &sph_ref, &Mask::NonZero, None)?;
    sec.figures.push(fig);

    // The bunny.
    let mesh_path = data.join(MESH);
    let t = Instant::now();
    let mesh = Mesh::load(&mesh_path, &LoadOptions::default()).map_err(|e| anyhow!("{e}"))?;
    let scene = Scene::new(mesh, Backend::default()).map_err(|e| anyhow!("{}: {e}", mesh_path.display()))?;
    d.time(&format!("read the bunny ({} vertices) and build the {} BVH", scene.mesh.positions.len(), scene.tracer.name()), secs(t));
    let cam = PerspectiveCamera::framing(&scene.mesh.bounds(), s.render, s.render).map_err(|e| anyhow!("{e}"))?;
    let t = Instant::now();
    let hits = trace_primary_with(&scene, &cam, BackFaces::TwoSided);
    d.time(&format!("primary rays ({}², {} hit the bunny)", s.render, hits.covered()), secs(t));
    let cov = Mask::Coverage(hits.coverage());
    let albedo = VertexAlbedo::Constant([s.albedo; 3]);
    d.progress("irradiance on the bunny");
    let gb = hits.gbuffer();
    let t = Instant::now();
    let mut bun_ref = diffuse_reference(&gb, &texels, 1.0).map_err(|e| anyhow!("{e}"))?;
    let t_bbf = secs(t);
    hits.apply_albedo(&mut bun_ref, &scene.mesh, &albedo);
    let t = Instant::now();
    let mut bun_sh = diffuse_sh(&gb, &c_bf, 2, 1.0).map_err(|e| anyhow!("{e}"))?;
    let t_bsh = secs(t);
    hits.apply_albedo(&mut bun_sh, &scene.mesh, &albedo);
    d.time("brute-force irradiance, bunny", t_bbf);
    d.time("9-term SH irradiance, bunny", t_bsh);
    let env_full = Environment::Map { map: probe.clone(), rotation: None };
    let bg = |img: &Image| -> Image {
        let mut i = img.clone();
        hits.fill_background(&mut i, |dir| env_full.radiance(dir));
        i
    };
    let f = d.radiance("irr_bunny_bruteforce", &bg(&bun_ref))?;
    sec.figures.push(Figure { file: f, title: "bunny, brute force (no shadows)".into(), lines: vec![format!("{} pixels in {}", gb.points.len(), ms(t_bbf))] });
    let f = d.radiance("irr_bunny_sh9", &bg(&bun_sh))?;
    sec.figures.push(Figure { file: f, title: "bunny, 9 SH terms (shlight render --mode irradiance)".into(), lines: vec![format!("in {}", ms(t_bsh))] });
    let (st_bun, fig) = d.heat("irr_bunny_error", "bunny: 9 terms vs brute force", &bun_sh, &bun_ref, &cov, None)?;
    sec.figures.push(fig);
    d.summary.insert("irradiance".into(), json!({"sphere": stats_json(&st_sph), "bunny": stats_json(&st_bun)}));
    d.sections.push(sec);

    // ---- 3. PRT vs the path tracer -------------------------------------------------------------
    let lmax = s.prt_lmax;
    let light = c8.with_lmax(lmax)?;
    d.progress(&format!("PRT: baking unshadowed, shadowed and interreflected transfer (lmax {lmax}, {} rays per vertex)", s.samples));
    let base = BakeOptions {
        lmax,
        mode: Mode::Unshadowed,
        samples: s.samples,
        albedo: Albedo::Constant(vec![s.albedo]),
        seed: 1,
        backfaces: BackFaces::TwoSided,
        ..Default::default()
    };
    let t = Instant::now();
    let prt_un = bake(&scene.mesh, scene.tracer.as_ref(), &base, &TerminalBar::new(false)).map_err(|e| anyhow!("{e}"))?.prt;
    let t_un = secs(t);
    let t = Instant::now();
    let ir = bake(
        &scene.mesh,
        scene.tracer.as_ref(),
        &BakeOptions { mode: Mode::Interreflected, bounces: s.bounces, keep_bounces: true, ..base.clone() },
        &TerminalBar::new(false),
    )
    .map_err(|e| anyhow!("{e}"))?;
    let t_ir = secs(t);
    d.time("bake unshadowed transfer (closed form)", t_un);
    d.time(&format!("bake shadowed + interreflected transfer ({} rays, {} bounces)", ir.stats.diffuse_rays, s.bounces), t_ir);
    // Shadowed transfer = the first term of the interreflected bake.
    let mut prt_sh: PrtFile = ir.prt.clone();
    prt_sh.diffuse = ir.bounce_transfer[0].clone();
    prt_sh.header.mode = Mode::Shadowed;
    prt_sh.header.bounces = 0;
    let prt_ir = ir.prt;
    let mut imgs = Vec::new();
    for (name, prt) in [("unshadowed", &prt_un), ("shadowed", &prt_sh), ("interreflected", &prt_ir)] {
        let t = Instant::now();
        let img = render_diffuse(&hits, &scene.mesh, prt, &light).map_err(|e| anyhow!("{e}"))?;
        let tr = secs(t);
        d.time(&format!("relight + shade {name} PRT ({}²)", s.render), tr);
        imgs.push((name, img, tr));
    }
    d.progress(&format!("path tracing the reference with the band-limited light ({} spp, {} bounces)", s.spp_band, s.bounces));
    let pt_bar = TerminalBar::new(false);
    let env_band = Environment::Sh(light.clone());
    let o = PathOptions { spp: s.spp_band, bounces: s.bounces, seed: 7, sampling: Sampling::Cosine };
    let (pt_band, pst_band) = path_trace(&scene, &hits, &env_band, &albedo, &o, &pixel_bar("path tracer, SH light", &pt_bar)).map_err(|e| anyhow!("{e}"))?;
    d.time(&format!("path tracer, SH light lmax {lmax}: {} paths ({:.2} M samples/s)", pst_band.paths, pst_band.paths_per_second() / 1e6), pst_band.seconds);
    let o0 = PathOptions { spp: s.spp_band, bounces: 0, seed: 8, sampling: Sampling::Cosine };
    let (pt_direct, pst_direct) = path_trace(&scene, &hits, &env_band, &albedo, &o0, &pixel_bar("path tracer, direct", &pt_bar)).map_err(|e| anyhow!("{e}"))?;
    d.time(&format!("path tracer, direct only, SH light: {} paths ({:.2} M samples/s)", pst_direct.paths, pst_direct.paths_per_second() / 1e6), pst_direct.seconds);
    d.progress(&format!("path tracing the reference with the full probe ({} spp, {} bounces)", s.spp_full, s.bounces));
    let of = PathOptions { spp: s.spp_full, bounces: s.bounces, seed: 9, sampling: Sampling::Mis };
    let (pt_full, pst_full) = path_trace(&scene, &hits, &env_full, &albedo, &of, &pixel_bar("path tracer, probe", &pt_bar)).map_err(|e| anyhow!("{e}"))?;
    d.time(&format!("path tracer, full probe: {} paths ({:.2} M samples/s)", pst_full.paths, pst_full.paths_per_second() / 1e6), pst_full.seconds);

    let mut sec = Section {
        title: "3. Diffuse PRT vs the path-traced reference".into(),
        intro: format!(
            "The bunny ({} vertices, albedo {}), camera from +z, lit by the probe's SH projection at lmax {lmax}. \
             PRT (Sloan, Kautz & Snyder 2002): per-vertex transfer baked with {} stratified rays per vertex, relit by a dot \
             product per vertex and interpolated per pixel. The reference is a seeded path tracer of the same scene \
             (direct + {} bounces, back faces reflect nothing as in the bake; cosine-weighted paths under the SH light, \
             multiple importance sampling of the probe's brightness under the full probe): lit by the same band-limited \
             light it isolates the transfer's own error (visibility and interreflection sampling, per-vertex interpolation, \
             noise); lit by the full probe it adds what lmax {lmax} cannot hold (sharp shadows of small bright windows). \
             The heat maps share one scale, 0 – 25%.",
            scene.mesh.positions.len(),
            s.albedo,
            s.samples,
            s.bounces
        ),
        figures: Vec::new(),
    };
    let mut prt_stats = serde_json::Map::new();
    for (name, img, tr) in &imgs {
        let f = d.radiance(&format!("prt_{name}"), &bg(img))?;
        let bake_t = if *name == "unshadowed" { t_un } else { t_ir };
        sec.figures.push(Figure { file: f, title: format!("{name} PRT"), lines: vec![format!("bake {}, relight + shade {}", ms(bake_t), ms(*tr))] });
    }
    let f = d.radiance("reference_band", &bg(&pt_band))?;
    sec.figures.push(Figure {
        file: f,
        title: format!("path-traced reference, SH light lmax {lmax}"),
        lines: vec![format!("{} spp, {} bounces, {} ({:.2} M samples/s)", s.spp_band, s.bounces, ms(pst_band.seconds), pst_band.paths_per_second() / 1e6)],
    });
    let f = d.radiance("reference_full", &bg(&pt_full))?;
    sec.figures.push(Figure {
        file: f,
        title: "path-traced reference, full probe".into(),
        lines: vec![format!("{} spp, {} bounces, {} ({:.2} M samples/s)", s.spp_full, s.bounces, ms(pst_full.seconds), pst_full.paths_per_second() / 1e6)],
    });
    sec.figures.push(Figure { file: String::new(), title: String::new(), lines: vec![] });
    for (name, img, _) in &imgs {
        let (st, fig) = d.heat(&format!("err_{name}_vs_band"), &format!("{name} vs reference (same SH light, {} bounces)", s.bounces), img, &pt_band, &cov, Some(PRT_RANGE))?;
        prt_stats.insert(format!("{name}_vs_reference_band"), stats_json(&st));
        sec.figures.push(fig);
    }
    let (st, fig) = d.heat("err_shadowed_vs_direct", "shadowed vs direct-only reference (same SH light)", &imgs[1].1, &pt_direct, &cov, Some(PRT_RANGE))?;
    prt_stats.insert("shadowed_vs_reference_direct".into(), stats_json(&st));
    sec.figures.push(fig);
    let (st, fig) = d.heat("err_interreflected_vs_full", "interreflected vs reference with the full probe", &imgs[2].1, &pt_full, &cov, Some(PRT_RANGE))?;
    prt_stats.insert("interreflected_vs_reference_full".into(), stats_json(&st));
    sec.figures.push(fig);
    prt_stats.insert(
        "path_tracer".into(),
        json!({
            "band": {"spp": s.spp_band, "bounces": s.bounces, "paths": pst_band.paths, "rays": pst_band.rays, "seconds": pst_band.seconds, "samples_per_second": pst_band.paths_per_second()},
            "direct": {"spp": s.spp_band, "bounces": 0, "paths": pst_direct.paths, "seconds": pst_direct.seconds, "samples_per_second": pst_direct.paths_per_second()},
            "full": {"spp": s.spp_full, "bounces": s.bounces, "paths": pst_full.paths, "rays": pst_full.rays, "seconds": pst_full.seconds, "samples_per_second": pst_full.paths_per_second()},
        }),
    );
    d.summary.insert("prt".into(), Value::Object(prt_stats));
    d.sections.push(sec);

    // ---- 4. Glossy ----------------------------------------------------------------------------
    let gl = s.glossy_lmax;
    d.progress(&format!("glossy PRT: baking transfer matrices (lmax {gl}, {} rays per vertex)", s.glossy_samples));
    let t = Instant::now();
    let gb_prt = bake(
        &scene.mesh,
        scene.tracer.as_ref(),
        &BakeOptions { lmax: gl, mode: Mode::Shadowed, glossy: true, samples: s.samples, glossy_samples: Some(s.glossy_samples), ..base.clone() },
        &TerminalBar::new(false),
    )
    .map_err(|e| anyhow!("{e}"))?;
    let t_gb = secs(t);
    d.time(&format!("bake glossy transfer matrices ({}×{} per vertex)", (gl + 1) * (gl + 1), (gl + 1) * (gl + 1)), t_gb);
    let t = Instant::now();
    let glossy = render_glossy(&hits, &scene.mesh, &gb_prt.prt, &c8.with_lmax(gl)?, s.phong, 0.0, 1.0).map_err(|e| anyhow!("{e}"))?;
    let t_gr = secs(t);
    d.time("relight + shade glossy PRT (per-pixel reflected view)", t_gr);
    let t = Instant::now();
    let mixed = render_glossy(&hits, &scene.mesh, &gb_prt.prt, &c8.with_lmax(gl)?, s.phong, 0.5, 0.5).map_err(|e| anyhow!("{e}"))?;
    let t_gm = secs(t);
    let mut sec = Section {
        title: "4. Glossy: PRT transfer matrices and an SH reflection map".into(),
        intro: format!(
            "Left: glossy PRT (Sloan 2002), per-vertex transfer matrices M_ij = ∫ y_i V y_j (lmax {gl}, {} rays per vertex) turn the \
             light into the shadowed incident radiance L' = M L, interpolated per pixel; a normalized Phong lobe (exponent {}) is \
             evaluated about each pixel's reflected view direction. Right: a sphere with an SH reflection map (Ramamoorthi & \
             Hanrahan 2002, shlight-glossy: orders and grid chosen as shrm build does by default, for an estimated mean relative error of 3% and largest error of 1% of the peak) of a {}×{} lat-long resampling of \
             the probe, against brute-force integration of the same BRDF over every texel of that map.",
            s.glossy_samples,
            s.phong,
            2 * s.shrm_env,
            s.shrm_env
        ),
        figures: Vec::new(),
    };
    let f = d.radiance("glossy_prt", &bg(&glossy))?;
    sec.figures.push(Figure { file: f, title: format!("glossy PRT, Phong {}", s.phong), lines: vec![format!("bake {}, shade {}", ms(t_gb), ms(t_gr))] });
    let f = d.radiance("glossy_prt_mixed", &bg(&mixed))?;
    sec.figures.push(Figure { file: f, title: "½ diffuse + ½ glossy".into(), lines: vec![format!("shade {}", ms(t_gm))] });

    d.progress("SH reflection map sphere vs brute force");
    let brdf = Brdf::parse(&format!("phong:s={}", 2.0 * s.phong)).map_err(|e| anyhow!("{e}"))?;
    let t = Instant::now();
    // The map is built from the same resampled probe the brute force integrates, so the
    // difference is the reflection map's own error; its orders come from that probe's spectrum
    // up to the order the BRDF can use, at shrm build's default target.
    let env_small = resample(&probe, Layout::LatLong, 2 * s.shrm_env, s.shrm_env, 4).map_err(|e| anyhow!("{e}"))?;
    let spectrum_lmax = lighting_lmax_for(&brdf).map_err(|e| anyhow!("{e}"))?;
    let spectrum = project(&env_small, &ProjectOptions::new(spectrum_lmax)).map_err(|e| anyhow!("{e}"))?;
    let choice = choose_orders(&brdf, DEFAULT_EPSILON, None, None, None, &Spectrum::of(&spectrum), DEFAULT_MAX_BYTES).map_err(|e| anyhow!("{e}"))?;
    let sh_light = project(&env_small, &ProjectOptions::new(choice.lmax)).map_err(|e| anyhow!("{e}"))?;
    let co = coefficients(&brdf, choice.lmax, choice.view_lmax).map_err(|e| anyhow!("{e}"))?;
    let shrm = build_shrm(&sh_light, &brdf, &co, choice.lmax, choice.view_lmax, choice.size).map_err(|e| anyhow!("{e}"))?;
    let t_build = secs(t);
    d.time(&format!("build the SH reflection map (P_L {}, P_B {}, {}×{} grid)", choice.lmax, choice.view_lmax, choice.size + 1, 2 * choice.size), t_build);
    let gs = GBuffer::unit_sphere(s.shrm_sphere);
    let t = Instant::now();
    let sph_shrm = gs.shade(|p| shrm.shade(p.normal, p.view)).map_err(|e| anyhow!("{e}"))?;
    let t_shade = secs(t);
    let genv = GlossyEnv::from_envmap(&env_small);
    let pairs: Vec<([f64; 3], [f64; 3])> = gs.points.iter().map(|p| (p.normal, p.view)).collect();
    let t = Instant::now();
    let bf = brute_force_many(&brdf, &genv, &pairs);
    let t_gbf = secs(t);
    d.time(&format!("brute-force glossy sphere ({} pixels × {} texels)", pairs.len(), genv.len()), t_gbf);
    let sph_bf = gs.compose(&bf.iter().map(|c| [c[0] as f32, c[1] as f32, c[2] as f32]).collect::<Vec<_>>()).map_err(|e| anyhow!("{e}"))?;
    let f = d.radiance("shrm_sphere", &sph_shrm)?;
    sec.figures.push(Figure {
        file: f,
        title: format!("SH reflection map, {}", brdf.canonical()),
        lines: vec![format!("build {}, shade {} ({} pixels)", ms(t_build), ms(t_shade), gs.points.len())],
    });
    let f = d.radiance("shrm_sphere_bruteforce", &sph_bf)?;
    sec.figures.push(Figure { file: f, title: "brute force".into(), lines: vec![format!("{} texels in {}", genv.len(), ms(t_gbf))] });
    let (st_g, fig) = d.heat("shrm_sphere_error", "reflection map vs brute force", &sph_shrm, &sph_bf, &Mask::NonZero, None)?;
    sec.figures.push(fig);
    d.summary.insert(
        "glossy".into(),
        json!({"shrm_vs_bruteforce": stats_json(&st_g), "shrm": {"brdf": brdf.canonical(), "lmax": choice.lmax, "view_lmax": choice.view_lmax, "grid": choice.size}}),
    );
    d.sections.push(sec);

    // ---- 7. Trade-offs, measured: plots -------------------------------------------------------
    let t = Instant::now();
    let inputs = PlotInputs { data: &data, probe: &probe, scene: &scene, albedo: s.albedo, quick: s.quick };
    let plots = crate::cmd::demo_plots::plots(&inputs, &|what| d.progress(what))?;
    d.time("measure and draw the plots", secs(t));
    let mut sec = Section {
        title: "7. Trade-offs, measured".into(),
        intro: "What each knob buys, measured on the same data: the order and window of a reconstruction, the 9-term irradiance on every                 probe shipped, the rays and bounces of a bake, the order of a reflection map, and the threads of a bake. Each caption                 names its error measure; the numbers are in summary.json under \"plots\"."
            .into(),
        figures: Vec::new(),
    };
    let mut plot_data = serde_json::Map::new();
    for p in plots {
        let rel = format!("img/{}.svg", p.name);
        d.files.push((rel.clone(), p.svg.into_bytes()));
        sec.figures.push(Figure { file: rel, title: p.title, lines: vec![p.caption] });
        plot_data.insert(p.name, p.data);
    }
    d.summary.insert("plots".into(), Value::Object(plot_data));
    d.sections.push(sec);

    // ---- 8. The interactive viewer -------------------------------------------------------------
    d.progress("building the interactive viewer's scene");
    let t = Instant::now();
    let scene = crate::cmd::view::build_scene(&crate::cmd::view::SceneOptions {
        input: data.join(MESH),
        mesh: None,
        light: probe_path.clone(),
        layout: None,
        sanitize: false,
        mode: "interreflected".into(),
        lmax: s.prt_lmax,
        samples: s.samples.min(256),
        bounces: s.bounces,
        seed: 1,
        // --quick: glossy transfer at lmax 2 (81 floats per vertex instead of 625), whose CPCA fit
        // takes 2 s instead of 12 s on the res2 bunny.
        glossy: Some(crate::cmd::view::GlossyOptions { lmax: if s.quick { 2 } else { 4 }, phong: s.phong, clusters: 32, pca: 6 }),
        brdf: Some(crate::cmd::render::DEFAULT_BRDF.into()),
        backend: shlight_geometry::Backend::default(),
        weld: false,
        quiet: true,
    })?;
    let t_view = secs(t);
    d.time("build the viewer's scene (bakes, CPCA, reflection map)", t_view);
    d.viewer = Some(scene);

    // ---- The page ------------------------------------------------------------------------------
    let total = secs(d.t0);
    d.summary.insert("quick".into(), json!(s.quick));
    d.summary.insert("seconds".into(), json!(total));
    d.summary.insert("timings".into(), json!(d.timings.iter().map(|(k, v)| json!({"stage": k, "seconds": v})).collect::<Vec<_>>()));
    let html = page(&d, &s, total);
    let summary = serde_json::to_string_pretty(&Value::Object(d.summary.clone()))?;
    std::fs::create_dir_all(a.out.join("img")).with_context(|| format!("cannot create {}", a.out.join("img").display()))?;
    // Every file of the page is written all or nothing.
    let mut out = Outputs::new();
    for (rel, bytes) in &d.files {
        out.stage(&a.out.join(rel), bytes)?;
    }
    if let Some(scene) = &d.viewer {
        let dir = a.out.join("viewer");
        std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        for (name, bytes) in shlight_view::site_files(scene) {
            out.stage(&dir.join(name), bytes)?;
        }
    }
    out.stage(&a.out.join("summary.json"), format!("{summary}\n").as_bytes())?;
    out.stage(&a.out.join("index.html"), html.as_bytes())?;
    out.commit()?;
    d.progress(&format!("wrote {} ({} images) in {total:.1} s", a.out.join("index.html").display(), d.files.len()));
    Ok(())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn page(d: &Demo, s: &Settings, total: f64) -> String {
    let mut h = String::new();
    h.push_str(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>shlight demo</title>\n<style>\n\
         body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;background:#111;color:#ddd}\n\
         h1,h2{font-weight:600}a{color:#8cf}p{line-height:1.45;max-width:60em}\n\
         .row{display:flex;flex-wrap:wrap;gap:14px}figure{margin:0 0 14px 0;max-width:280px}\n\
         figure img{display:block;max-width:100%;image-rendering:pixelated}\n\
         figure.plot{max-width:640px}figure.plot img{image-rendering:auto;border-radius:3px}figcaption{font-size:13px;margin-top:4px}\n\
         figcaption b{display:block;color:#fff}.sep{flex-basis:100%;height:0}\n\
         table{border-collapse:collapse;font-size:14px}td,th{border-bottom:1px solid #333;padding:3px 10px;text-align:left}\n\
         td.n{text-align:right;font-variant-numeric:tabular-nums}\n</style>\n</head>\n<body>\n",
    );
    let _ = writeln!(h, "<h1>shlight demo</h1>");
    let _ = writeln!(
        h,
        "<p>Every stage of spherical-harmonic lighting on data shipped with shlight, produced by <code>shlight demo{}</code> in \
         {total:.1} s ({} threads). Radiance figures share one exposure (the probe's mean radiance maps to 0.4) and an ACES tone \
         curve; error heat maps show the relative error of the luminance (viridis, scale on each bar; grey: not compared). \
         Numbers are also in <a href=\"summary.json\">summary.json</a>.</p>",
        if s.quick { " --quick" } else { "" },
        rayon::current_num_threads()
    );
    let _ = writeln!(h, "{}", ERROR_MEASURES_HTML);
    if d.viewer.is_some() {
        let _ = writeln!(
            h,
            "<p><b><a href=\"viewer/index.html\">Open the interactive viewer</a></b>: the same bunny and probe relit on the GPU \
             (WebGL2) at frame rate, every mode below switchable live, the lighting turned with the mouse; drop your own \
             .hdr/.exr/.pfm probe onto it. Browsers do not fetch files from <code>file://</code> pages: serve this folder, \
             e.g. <code>python3 -m http.server -d {}</code>, or run <code>shlight view</code>.</p>",
            esc(&d.out_dir)
        );
    }
    for sec in &d.sections {
        let _ = writeln!(h, "<h2>{}</h2>\n<p>{}</p>\n<div class=\"row\">", esc(&sec.title), esc(&sec.intro));
        for f in &sec.figures {
            if f.file.is_empty() {
                h.push_str("<div class=\"sep\"></div>\n");
                continue;
            }
            // Plots (SVG) are drawn for 640 px; the image figures are small multiples.
            let class = if f.file.ends_with(".svg") { " class=\"plot\"" } else { "" };
            let _ = write!(h, "<figure{class}><img src=\"{}\" alt=\"{}\"><figcaption><b>{}</b>", f.file, esc(&f.title), esc(&f.title));
            for l in &f.lines {
                let _ = write!(h, "{}<br>", esc(l));
            }
            h.push_str("</figcaption></figure>\n");
        }
        h.push_str("</div>\n");
    }
    h.push_str("<h2>Timings</h2>\n<table>\n<tr><th>stage</th><th>time</th></tr>\n");
    for (k, v) in &d.timings {
        let _ = writeln!(h, "<tr><td>{}</td><td class=\"n\">{}</td></tr>", esc(k), ms(*v));
    }
    let _ = writeln!(h, "<tr><td><b>total (wall)</b></td><td class=\"n\"><b>{}</b></td></tr>\n</table>", ms(total));
    h.push_str(
        "<h2>Data</h2>\n<p>Light probe: Grace Cathedral, San Francisco, from Paul Debevec's Light Probe Image Gallery \
         (www.pauldebevec.com/Probes/). Mesh: the Stanford Bunny (bun_zipper_res2), Stanford Computer Graphics Laboratory, \
         The Stanford 3D Scanning Repository (graphics.stanford.edu/data/3Dscanrep/). Research/test data used with \
         attribution, not relicensed by shlight; provenance in the repository's data/SOURCES.md and data/meshes/SOURCES.md.</p>\n\
         </body>\n</html>\n",
    );
    h
}
