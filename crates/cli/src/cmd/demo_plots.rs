//! The demo page's plots: each measures one trade-off the pipeline makes, on the demo's own data,
//! and draws it with [`shlight_render::plot`] (SVG with labelled axes and a legend). The
//! caption of each states its error measure.
use anyhow::{anyhow, Result};
use rayon::ThreadPoolBuilder;
use serde_json::{json, Value};
use shlight_glossy::reference::{brute_force_many, Environment as GlossyEnv};
use shlight_glossy::Brdf;
use shlight_maps::brute_force::{diffuse_convolution, MapTexels, TexelSet};
use shlight_maps::convert::resample;
use shlight_maps::load::load_map;
use shlight_maps::reconstruct::compare as compare_map;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_render::mesh::Scene;
use shlight_render::plot::{bar_chart_svg, line_chart_svg, BarChart, LineChart, Series};
use shlight_sh::irradiance::{irradiance_coeffs, relative_error, relative_error_floored, RelativeFloor, LUMINANCE};
use shlight_sh::window::WindowSpec;
use shlight_sh::zonal::phong_factors;
use shlight_sh::ShCoeffs;
use shlight_transfer::progress::Silent;
use shlight_transfer::relight::{DiffuseRelighter, Lighting};
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use std::path::Path;
use std::time::Instant;

/// One plot: the SVG, where it goes (`img/NAME.svg`), its title and caption, and its numbers.
pub struct Plot {
    pub name: String,
    pub title: String,
    pub caption: String,
    pub svg: String,
    pub data: Value,
}

/// What the plots measure on.
pub struct PlotInputs<'a> {
    /// The demo's data folder (its `probes/*.hdr` are the probes of the irradiance plot).
    pub data: &'a Path,
    /// The demo's probe, as read.
    pub probe: &'a EnvMap,
    pub scene: &'a Scene,
    pub albedo: f32,
    pub quick: bool,
}

/// Sizes of one run (the quick run is for tests).
struct Sizes {
    recon_lmax: usize,
    recon_w: usize,
    irr_texels_w: usize,
    irr_normals_w: usize,
    prt_lmax: usize,
    prt_samples: Vec<usize>,
    prt_reference_samples: usize,
    prt_bounce_samples: usize,
    prt_max_bounces: usize,
    shrm_env_w: usize,
    shrm_orders: Vec<usize>,
    throughput_samples: usize,
}

impl Sizes {
    fn new(quick: bool) -> Sizes {
        if quick {
            Sizes {
                recon_lmax: 6,
                recon_w: 64,
                irr_texels_w: 64,
                irr_normals_w: 32,
                prt_lmax: 3,
                prt_samples: vec![16, 32, 64],
                prt_reference_samples: 256,
                prt_bounce_samples: 32,
                prt_max_bounces: 4,
                shrm_env_w: 64,
                shrm_orders: vec![2, 4, 8, 12, 16],
                throughput_samples: 32,
            }
        } else {
            Sizes {
                recon_lmax: 12,
                recon_w: 256,
                irr_texels_w: 256,
                irr_normals_w: 64,
                prt_lmax: 4,
                prt_samples: vec![32, 64, 128, 256, 512],
                prt_reference_samples: 2048,
                prt_bounce_samples: 256,
                prt_max_bounces: 8,
                shrm_env_w: 256,
                shrm_orders: vec![2, 4, 6, 8, 12, 16, 20, 24, 32, 40, 48],
                throughput_samples: 256,
            }
        }
    }
}

/// Every plot, in page order; `progress` is told what runs.
pub fn plots(inp: &PlotInputs, progress: &dyn Fn(&str)) -> Result<Vec<Plot>> {
    let z = Sizes::new(inp.quick);
    let mut out = Vec::new();
    progress("plots: reconstruction error and ringing against lmax, per window");
    out.extend(reconstruction(inp, &z)?);
    progress("plots: 9-term irradiance error per probe");
    out.push(irradiance_per_probe(inp, &z)?);
    progress("plots: PRT error against samples and bounces");
    out.extend(prt_convergence(inp, &z)?);
    progress("plots: SH reflection map error against order");
    out.push(shrm_orders(inp, &z)?);
    progress("plots: bake throughput against threads");
    out.push(throughput(inp, &z)?);
    Ok(out)
}

fn plot_err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("{e}")
}

/// Relative L2 error and negative area of the reconstruction against lmax, raw and with each
/// window family, against every texel of the probe resampled to a lat-long map.
fn reconstruction(inp: &PlotInputs, z: &Sizes) -> Result<Vec<Plot>> {
    let src = resample(inp.probe, Layout::LatLong, z.recon_w, z.recon_w / 2, 2).map_err(plot_err)?;
    let top = project(&src, &ProjectOptions::new(z.recon_lmax)).map_err(plot_err)?;
    let windows = ["none", "hanning", "lanczos", "sinc4", "dering"];
    let (mut err, mut neg) = (Vec::new(), Vec::new());
    for w in windows {
        let spec: WindowSpec = w.parse().map_err(|e| anyhow!("{e}"))?;
        let (mut e, mut n) = (Vec::new(), Vec::new());
        for l in 1..=z.recon_lmax {
            let c = spec.apply(&top.with_lmax(l)?)?.coeffs;
            let cmp = compare_map(&c, &src).map_err(plot_err)?;
            e.push((l as f64, cmp.rel_l2_all));
            n.push((l as f64, 100.0 * cmp.negative_fraction));
        }
        let label = if w == "none" { "no window".to_string() } else { w.to_string() };
        err.push(Series { label: label.clone(), points: e });
        neg.push(Series { label, points: n });
    }
    let data = json!({
        "lmax": (1..=z.recon_lmax).collect::<Vec<_>>(),
        "rel_l2": ys(&err),
        "negative_percent": ys(&neg),
    });
    let grid = format!("{}×{}", z.recon_w, z.recon_w / 2);
    Ok(vec![
        Plot {
            name: "plot_recon_error".into(),
            title: "Reconstruction error against lmax".into(),
            caption: format!(
                "Relative L2 error √(Σ ω |f̃ − f|²) / √(Σ ω |f|²) of the SH reconstruction against every texel of the probe (resampled to a {grid} \
                 lat-long map; ω the texel solid angles), raw and with each window at that lmax. The probe's sharp windows keep it high \
                 at any order a lighting engine uses; a window trades more blur (a larger error) for less ringing."
            ),
            svg: line_chart_svg(&LineChart { title: "Reconstruction error against lmax".into(), x_label: "lmax".into(), y_label: "relative L2 error".into(), log_x: false, log_y: false, series: err })
                .map_err(plot_err)?,
            data: data.clone(),
        },
        Plot {
            name: "plot_recon_negative".into(),
            title: "Ringing: negative area against lmax".into(),
            caption: format!(
                "Fraction of the sphere (by solid angle, over the {grid} texels) where some channel of the reconstruction is negative, raw and with \
                 each window; dering picks, per lmax, the least smoothing Laplacian window that is non-negative everywhere."
            ),
            svg: line_chart_svg(&LineChart {
                title: "Ringing: negative area against lmax".into(),
                x_label: "lmax".into(),
                y_label: "negative area (% of the sphere)".into(),
                log_x: false,
                log_y: false,
                series: neg,
            })
            .map_err(plot_err)?,
            data,
        },
    ])
}

/// `{label: [y, …]}` of some series.
fn ys(series: &[Series]) -> Value {
    Value::Object(series.iter().map(|s| (s.label.clone(), json!(s.points.iter().map(|p| p.1).collect::<Vec<_>>()))).collect())
}

/// The 9-term irradiance of every probe in the data folder against the exact convolution.
fn irradiance_per_probe(inp: &PlotInputs, z: &Sizes) -> Result<Plot> {
    let dir = inp.data.join("probes");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .map_err(|e| anyhow!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("hdr")))
        .collect();
    files.sort();
    let normals = MapTexels::of(&EnvMap::blank(Layout::LatLong, z.irr_normals_w, z.irr_normals_w / 2).map_err(plot_err)?);
    let (mut names, mut rel, mut peak) = (Vec::new(), Vec::new(), Vec::new());
    for f in &files {
        let map = load_map(f, None).map_err(plot_err)?;
        let ll = resample(&map, Layout::LatLong, z.irr_texels_w, z.irr_texels_w / 2, 2).map_err(plot_err)?;
        let set = TexelSet::from_envmap(&ll).map_err(|e| anyhow!("{}: {e}", f.display()))?;
        let reference = diffuse_convolution(&set, &normals.dirs);
        // The SH from the same resampled map: the difference is the truncation alone.
        let e = irradiance_coeffs(&project(&ll, &ProjectOptions::new(2)).map_err(plot_err)?, 2)?;
        let mut sh = vec![0.0; reference.len()];
        e.eval_batch(&normals.dirs, &mut sh)?;
        let st = relative_error(&sh, &reference, 3, &normals.solid_angles)?;
        names.push(f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default());
        rel.push(100.0 * st.mean);
        peak.push(100.0 * st.mean_vs_peak);
    }
    let svg = bar_chart_svg(&BarChart {
        title: "9-term irradiance error per probe".into(),
        y_label: "mean error (%)".into(),
        groups: names.clone(),
        series: vec!["relative |Ê − E| / E".into(), "of the peak |Ê − E| / max E".into()],
        values: vec![rel.clone(), peak.clone()],
    })
    .map_err(plot_err)?;
    Ok(Plot {
        name: "plot_irradiance_probes".into(),
        title: "9-term irradiance error per probe".into(),
        caption: format!(
            "Irradiance from 9 SH coefficients (lmax 2, Ramamoorthi & Hanrahan 2001) against the exact convolution of every texel, for each \
             probe in data/probes (resampled to {}×{} texels; normals on a {}×{} lat-long grid), luminance: the solid-angle-weighted mean \
             relative error, and the mean error as a fraction of the brightest irradiance (the normalization of R&H's 3% bound).",
            z.irr_texels_w,
            z.irr_texels_w / 2,
            z.irr_normals_w,
            z.irr_normals_w / 2
        ),
        svg,
        data: json!({"probes": names, "mean_relative_percent": rel, "mean_of_peak_percent": peak}),
    })
}

/// Exit radiance luminance per vertex of `prt` under `light`.
fn vertex_luminance(prt: &PrtFile, light: &ShCoeffs) -> Result<Vec<f64>> {
    let r = DiffuseRelighter::new(prt);
    let mut out = Vec::new();
    let ch = r.relight(&Lighting::new(light, r.lmax(), None)?, &mut out)?;
    Ok(out.chunks_exact(ch).map(|c| if ch == 3 { c.iter().zip(LUMINANCE).map(|(v, w)| *v as f64 * w).sum() } else { c[0] as f64 }).collect())
}

/// `√(Σ (a − r)²) / √(Σ r²)` over vertices.
fn rel_rms(a: &[f64], r: &[f64]) -> f64 {
    let num: f64 = a.iter().zip(r).map(|(x, y)| (x - y) * (x - y)).sum();
    let den: f64 = r.iter().map(|y| y * y).sum();
    (num / den.max(f64::MIN_POSITIVE)).sqrt()
}

/// Shadowed transfer against its sample count (vs a bake with many more rays), and interreflected
/// transfer against its bounce count (vs 8 bounces of the same rays), relit by the probe.
fn prt_convergence(inp: &PlotInputs, z: &Sizes) -> Result<Vec<Plot>> {
    let mesh = &inp.scene.mesh;
    let tracer = inp.scene.tracer.as_ref();
    let light = project(inp.probe, &ProjectOptions::new(z.prt_lmax)).map_err(plot_err)?;
    let base = BakeOptions { lmax: z.prt_lmax, mode: Mode::Shadowed, albedo: Albedo::Constant(vec![inp.albedo]), seed: 7, ..Default::default() };
    let bake_with = |o: &BakeOptions| bake(mesh, tracer, o, &Silent).map_err(|e| anyhow!("{e}"));
    let reference = vertex_luminance(&bake_with(&BakeOptions { samples: z.prt_reference_samples, ..base.clone() })?.prt, &light)?;
    let mut pts = Vec::new();
    for &n in &z.prt_samples {
        let y = vertex_luminance(&bake_with(&BakeOptions { samples: n, seed: 11, ..base.clone() })?.prt, &light)?;
        pts.push((n as f64, 100.0 * rel_rms(&y, &reference)));
    }
    // One-over-square-root reference line through the first point.
    let (n0, e0) = pts[0];
    let ideal: Vec<(f64, f64)> = pts.iter().map(|&(n, _)| (n, e0 * (n0 / n).sqrt())).collect();
    let samples_svg = line_chart_svg(&LineChart {
        title: "Shadowed PRT: error against rays per vertex".into(),
        x_label: "rays per vertex".into(),
        y_label: "relative RMS error (%)".into(),
        log_x: true,
        log_y: true,
        series: vec![Series { label: "stratified bake".into(), points: pts.clone() }, Series { label: "1/√N from the first point".into(), points: ideal }],
    })
    .map_err(plot_err)?;

    let ir = bake_with(&BakeOptions {
        mode: Mode::Interreflected,
        bounces: z.prt_max_bounces,
        samples: z.prt_bounce_samples,
        keep_bounces: true,
        ..base.clone()
    })?;
    let full = vertex_luminance(&ir.prt, &light)?;
    let mut partial = ir.prt.clone();
    let mut acc = vec![0.0f32; partial.diffuse.len()];
    let mut bpts = Vec::new();
    for (b, t) in ir.bounce_transfer.iter().enumerate().take(z.prt_max_bounces) {
        if t.len() != acc.len() {
            return Err(anyhow!("internal: bounce {b} transfer has {} values, the bake {}", t.len(), acc.len()));
        }
        acc.iter_mut().zip(t).for_each(|(a, v)| *a += v);
        partial.diffuse.clone_from(&acc);
        bpts.push((b as f64, 100.0 * rel_rms(&vertex_luminance(&partial, &light)?, &full)));
    }
    let bounces_svg = line_chart_svg(&LineChart {
        title: "Interreflected PRT: error against bounces".into(),
        x_label: "bounces (0 = shadowed)".into(),
        y_label: "relative RMS error (%)".into(),
        log_x: false,
        log_y: true,
        series: vec![Series { label: format!("albedo {}", inp.albedo), points: bpts.clone() }],
    })
    .map_err(plot_err)?;
    let nv = mesh.positions.len();
    Ok(vec![
        Plot {
            name: "plot_prt_samples".into(),
            title: "PRT error against rays per vertex".into(),
            caption: format!(
                "Shadowed transfer (lmax {}) of the bunny ({nv} vertices) baked with N stratified rays per vertex, relit by the probe: relative RMS \
                 error of the vertex luminance against a bake with {} rays (another seed); the bake's Monte Carlo noise, which falls as 1/√N.",
                z.prt_lmax, z.prt_reference_samples
            ),
            svg: samples_svg,
            data: json!({"samples": z.prt_samples, "rel_rms_percent": pts.iter().map(|p| p.1).collect::<Vec<_>>(), "reference_samples": z.prt_reference_samples}),
        },
        Plot {
            name: "plot_prt_bounces".into(),
            title: "PRT error against bounces".into(),
            caption: format!(
                "Interreflected transfer (lmax {}, {} rays per vertex, albedo {}) truncated after B bounces, relit by the probe: relative RMS error \
                 of the vertex luminance against {} bounces of the same rays, so only the truncation shows (each bounce returns about albedo × \
                 the visible fraction of the previous).",
                z.prt_lmax, z.prt_bounce_samples, inp.albedo, z.prt_max_bounces
            ),
            svg: bounces_svg,
            data: json!({"bounces": bpts.iter().map(|p| p.0).collect::<Vec<_>>(), "rel_rms_percent": bpts.iter().map(|p| p.1).collect::<Vec<_>>(), "reference_bounces": z.prt_max_bounces}),
        },
    ])
}

/// The Phong reflection map `Σ_l f_l L_l(R)` truncated at each lighting order, against the
/// brute-force prefilter of the same map, over the sphere of reflection directions.
fn shrm_orders(inp: &PlotInputs, z: &Sizes) -> Result<Plot> {
    let env = resample(inp.probe, Layout::LatLong, z.shrm_env_w, z.shrm_env_w / 2, 2).map_err(plot_err)?;
    let top = *z.shrm_orders.iter().max().expect("orders");
    let light = project(&env, &ProjectOptions::new(top)).map_err(plot_err)?;
    let genv = GlossyEnv::from_envmap(&env);
    let dirs = MapTexels::of(&EnvMap::blank(Layout::LatLong, 48, 24).map_err(plot_err)?);
    let mut series = Vec::new();
    let mut data = serde_json::Map::new();
    for s in [8.0, 32.0, 128.0] {
        let brdf = Brdf::parse(&format!("phong:s={s}")).map_err(|e| anyhow!("{e}"))?;
        // The reflected-lobe kernel at n = v = R is the lobe about R itself.
        let pairs: Vec<_> = dirs.dirs.iter().map(|&d| (d, d)).collect();
        let bf: Vec<f64> = brute_force_many(&brdf, &genv, &pairs).into_iter().flatten().collect();
        let f = phong_factors(s, top)?;
        let mut pts = Vec::new();
        for &order in &z.shrm_orders {
            let mut c = light.with_lmax(order)?;
            for l in 0..=order {
                for i in l * l..(l + 1) * (l + 1) {
                    c.coeff_mut(i).iter_mut().for_each(|v| *v *= f[l]);
                }
            }
            let mut sh = vec![0.0; bf.len()];
            c.eval_batch(&dirs.dirs, &mut sh)?;
            let st = relative_error_floored(&sh, &bf, 3, &dirs.solid_angles, RelativeFloor::OfPeak(0.01))?;
            pts.push((order as f64, 100.0 * st.mean));
        }
        data.insert(format!("phong:s={s}"), json!(pts.iter().map(|p| p.1).collect::<Vec<_>>()));
        series.push(Series { label: format!("Phong s = {s}"), points: pts });
    }
    data.insert("orders".into(), json!(z.shrm_orders));
    Ok(Plot {
        name: "plot_shrm_orders".into(),
        title: "SH reflection map error against order".into(),
        caption: format!(
            "Phong reflection maps (the normalized lobe (s+1)/2π max(0, R·ω)^s) at lighting order P_L against the brute-force prefilter of \
             the same {}×{} map, over 48×24 reflection directions: mean relative error of the luminance, values darker than 1% of the \
             peak measured against 1% of it. Sharper lobes need higher orders: shrm build's default picks the order where this meets 3%.",
            z.shrm_env_w,
            z.shrm_env_w / 2
        ),
        svg: line_chart_svg(&LineChart {
            title: "SH reflection map error against order".into(),
            x_label: "lighting order P_L".into(),
            y_label: "mean relative error (%)".into(),
            log_x: false,
            log_y: true,
            series,
        })
        .map_err(plot_err)?,
        data: Value::Object(data),
    })
}

/// Shadowed-bake rays per second on 1, 2, … threads (up to the machine's).
fn throughput(inp: &PlotInputs, z: &Sizes) -> Result<Plot> {
    let max = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1).min(16);
    let o = BakeOptions { lmax: 4, mode: Mode::Shadowed, samples: z.throughput_samples, seed: 3, ..Default::default() };
    let mut pts = Vec::new();
    let mut t = 1;
    while t <= max {
        let pool = ThreadPoolBuilder::new().num_threads(t).build().map_err(|e| anyhow!("{e}"))?;
        let (rays, secs) = pool.install(|| -> Result<(u64, f64)> {
            let t0 = Instant::now();
            let r = bake(&inp.scene.mesh, inp.scene.tracer.as_ref(), &o, &Silent).map_err(|e| anyhow!("{e}"))?;
            Ok((r.stats.diffuse_rays, t0.elapsed().as_secs_f64()))
        })?;
        pts.push((t as f64, rays as f64 / secs / 1e6));
        t = if t == max { max + 1 } else { (t * 2).min(max) };
    }
    let linear: Vec<(f64, f64)> = pts.iter().map(|&(t, _)| (t, pts[0].1 * t)).collect();
    Ok(Plot {
        name: "plot_bake_threads".into(),
        title: "Bake throughput against threads".into(),
        caption: format!(
            "Shadowed bake of the bunny (lmax 4, {} rays per vertex, {} backend), million rays per second of the whole bake (rays traced ÷ wall \
             time) on 1 to {max} threads, beside linear scaling from one thread. On shared machines the second core is rarely idle.",
            z.throughput_samples,
            inp.scene.tracer.name()
        ),
        svg: line_chart_svg(&LineChart {
            title: "Bake throughput against threads".into(),
            x_label: "threads".into(),
            y_label: "million rays per second".into(),
            log_x: false,
            log_y: false,
            series: vec![Series { label: "measured".into(), points: pts.clone() }, Series { label: "linear from 1 thread".into(), points: linear }],
        })
        .map_err(plot_err)?,
        data: json!({"threads": pts.iter().map(|p| p.0).collect::<Vec<_>>(), "mrays_per_s": pts.iter().map(|p| p.1).collect::<Vec<_>>()}),
    })
}
