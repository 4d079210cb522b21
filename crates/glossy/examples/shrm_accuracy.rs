//! Accuracy of reflection maps with the **default** orders against brute force, per direction
//! (issue 14): the table of docs/glossy.md, "Default accuracy".
//!
//! ```text
//! cargo run --release -p shlight-glossy --example shrm_accuracy -- \
//!     data/probes/grace_probe.hdr data/probes/rnl_probe.hdr data/probes/probulator_grace_latlong.hdr
//! ```
//! Options: `--env N` (default 256): a map with more than 2N² texels is resampled to lat-long
//! 2N×N first and **that** map is then used for both sides (projection and brute force), a smaller
//! one as given; `--env 0` uses every map as given. `--dirs K` (default 1024) evaluation points;
//! `--brdf SPEC` (repeatable) replaces the default list; `--epsilon E` (default the library's).
//! `--where` adds, per map and BRDF, where the error sits: the pairs binned by N·V (the cosine
//! of the view angle θ_o), per bin the count, the mean relative error, the largest error and the
//! largest value over the map's peak, and the same for the exact series at the chosen orders
//! (no grid: `shrm::exact_shade`), which separates the truncation from the interpolation; then
//! the five worst pairs.
//! `--grid N` fixes the grid (the orders are still chosen for ε); with `--where` the map is
//! also compared with the exact series at its orders (the grid's own error).
//! `--project L` projects the lighting to L instead of `lighting_lmax_for` (at least 32).
//! `--gains SPEC` prints the BRDF's zonal-equivalent gains `g_l/g_0` every 4 bands (and, after
//! the slash, the p = 0 part of the band gain) and `lighting_lmax_for`, then stops.
//!
//! Per map and BRDF: the lighting is projected to the order the BRDF can use
//! (`lighting_lmax_for`, at least 32), `choose_orders` picks the orders for ε, the map is built,
//! and it is evaluated (clamped at 0, as `Shrm::shade`) and by brute force (`reference::
//! brute_force`: every texel of the map, the BRDF evaluated directly) at K points:
//! * view-independent lobes (pure Phong): the reflection directions R of a Fibonacci spiral,
//!   uniform over the sphere;
//! * view-dependent BRDFs: the same R, each with a view drawn uniformly in the map's view
//!   coordinate ω_o (μ_o = R·V uniform in (−1, 1), the pixel measure of a sphere image), and
//!   N = (R + V)/|R + V|.
//!
//! Columns: the orders, grid, bytes, the build time (projection + choice + coefficients + maps,
//! one run), the per-direction estimate of `choose_orders`, then on the luminance: the mean
//! relative error `|ΔY| / max(Y, 0.1 % of the peak)` (the measure ε targets), the same floored at
//! 1 % of the peak (as `shlight compare`) and without a floor (`|ΔY|/Y`), the largest error over the peak, the minimum of the
//! unclamped series over the peak (negative: ringing below zero), and what the clamp at 0 adds,
//! `Σ max(−Ŷ, 0) / Σ Y`.
use shlight_glossy::brdf_sh::{choose_orders, coefficients, lighting_lmax_for, map_bytes, Spectrum, DEFAULT_EPSILON, RELATIVE_FLOOR, DEFAULT_MAX_BYTES};
use shlight_glossy::reference::{brute_force_many, measurement_pairs as pairs, Environment};
use shlight_glossy::shrm::{build, exact_shade};
use shlight_glossy::Brdf;
use shlight_maps::convert::resample;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::irradiance::LUMINANCE;
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

const DEFAULT_BRDFS: [&str; 11] = [
    "phong:s=8",
    "phong:s=32",
    "phong:s=128",
    "phong:s=256",
    "blinn:s=32",
    "ggx:alpha=0.1",
    "ggx:alpha=0.3",
    "ggx:alpha=0.5",
    "beckmann:alpha=0.1",
    "beckmann:alpha=0.3",
    "beckmann:alpha=0.5",
];

fn lum(c: &[f64]) -> f64 {
    if c.len() >= 3 {
        LUMINANCE[0] * c[0] + LUMINANCE[1] * c[1] + LUMINANCE[2] * c[2]
    } else {
        c[0]
    }
}

/// The error measures of `got` (clamped), `signed` (unclamped) against `want`, luminance:
/// (mean relative floored at 0.1 % of the peak (the model's floor), floored at 1 % (that of
/// `shlight compare`), unfloored, max/peak, min signed/peak, clamped energy share).
pub fn measures(got: &[f64], signed: &[f64], want: &[f64]) -> (f64, f64, f64, f64, f64, f64) {
    let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
    let (mut mf, mut mc, mut mu, mut nu, mut mx, mut neg, mut pos) = (0.0, 0.0, 0.0, 0.0f64, 0.0f64, 0.0, 0.0);
    for (g, w) in got.iter().zip(want) {
        let d = (g - w).abs();
        mf += d / w.max(RELATIVE_FLOOR * peak);
        mc += d / w.max(0.01 * peak);
        if *w > 0.0 {
            mu += d / w;
            nu += 1.0;
        }
        mx = mx.max(d);
        pos += w.max(0.0);
    }
    for s in signed {
        neg += (-s).max(0.0);
    }
    let min = signed.iter().fold(f64::INFINITY, |a, b| a.min(*b));
    let n = got.len() as f64;
    (mf / n, mc / n, mu / nu.max(1.0), mx / peak, min / peak, neg / pos)
}

/// `--factor`: the view factor g(c), c = N·V, that the kernel is divided by before the expansion
/// and multiplied back after it: `fresnel` Schlick's F(c), `view` F(c) G1(c)/(4c) (the kernel's
/// factors that depend on the view alone, F at N·V for V·H); 1 otherwise.
fn view_factor(brdf: &Brdf, kind: &str, c: f64) -> [f64; 3] {
    use shlight_glossy::brdf::{beckmann_g1, ggx_g1, Distribution, Model};
    let c = c.clamp(1e-6, 1.0);
    let Model::Microfacet { dist, alpha, f0 } = brdf.model() else { return [1.0; 3] };
    let s5 = (1.0 - c).powi(5);
    let f = f0.map(|f| f + (1.0 - f) * s5);
    let v = match kind {
        "fresnel" => 1.0,
        "view" => match dist {
            Distribution::Ggx => ggx_g1(c, *alpha) / (4.0 * c),
            Distribution::Beckmann => beckmann_g1(c, *alpha) / (4.0 * c),
        },
        _ => return [1.0; 3],
    };
    f.map(|x| x * v)
}

/// `--where`: the errors binned by N·V (see the module docs).
fn where_report(pr: &[([f64; 3], [f64; 3])], got: &[f64], exact: &[f64], want: &[f64]) {
    let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
    let nv: Vec<f64> = pr.iter().map(|(n, v)| n[0] * v[0] + n[1] * v[1] + n[2] * v[2]).collect();
    let edges = [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0001];
    eprintln!("  | N·V | pairs | mean rel | max err / peak | max value / peak | mean rel, exact series | max err / peak, exact series |");
    for w in edges.windows(2) {
        let idx: Vec<usize> = (0..pr.len()).filter(|&i| nv[i] >= w[0] && nv[i] < w[1]).collect();
        if idx.is_empty() {
            continue;
        }
        let rel = |g: &[f64]| idx.iter().map(|&i| (g[i] - want[i]).abs() / want[i].max(RELATIVE_FLOOR * peak)).sum::<f64>() / idx.len() as f64;
        let mx = |g: &[f64]| idx.iter().map(|&i| (g[i] - want[i]).abs()).fold(0.0f64, f64::max) / peak;
        let mv = idx.iter().map(|&i| want[i]).fold(0.0f64, f64::max) / peak;
        eprintln!("  | {:.2}–{:.2} | {} | {:.4} | {:.4} | {:.3} | {:.4} | {:.4} |", w[0], w[1].min(1.0), idx.len(), rel(got), mx(got), mv, rel(exact), mx(exact));
    }
    let mut order: Vec<usize> = (0..pr.len()).collect();
    order.sort_by(|&a, &b| (got[b] - want[b]).abs().total_cmp(&(got[a] - want[a]).abs()));
    for &i in order.iter().take(5) {
        let (n, v) = pr[i];
        let r = [2.0 * nv[i] * n[0] - v[0], 2.0 * nv[i] * n[1] - v[1], 2.0 * nv[i] * n[2] - v[2]];
        eprintln!("  worst: N·V {:.4}, R {:?}, value/peak {:.4}, map/peak {:.4}, exact/peak {:.4}", nv[i], r.map(|x| (x * 1000.0).round() / 1000.0), want[i] / peak, got[i] / peak, exact[i] / peak);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut env_n, mut k, mut eps, mut brdfs, mut maps) = (256usize, 1024usize, DEFAULT_EPSILON, Vec::<String>::new(), Vec::<String>::new());
    let mut where_ = false;
    let mut factor = String::new();
    let mut grid: Option<usize> = None;
    let mut project_to: Option<usize> = None;
    let mut orders: Vec<(usize, usize)> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = || it.next().cloned().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--env" => env_n = val().parse().expect("--env N"),
            "--dirs" => k = val().parse().expect("--dirs K"),
            "--epsilon" => eps = val().parse().expect("--epsilon E"),
            "--brdf" => brdfs.push(val()),
            "--where" => where_ = true,
            "--factor" => factor = val(),
            // The grid given (the orders still chosen for ε): to see what the grid costs.
            "--grid" => grid = Some(val().parse().expect("--grid N")),
            // Project the lighting to L instead of `lighting_lmax_for` (what a higher
            // MAX_AUTO_LIGHT_LMAX would do; the order choice may then use every band to L).
            "--project" => project_to = Some(val().parse().expect("--project L")),
            "--orders" => {
                // P_L,P_B (P_B may exceed the maps' limit of 16): the exact series at these orders
                // (3-D quadrature coefficients, no grid) against brute force, with --where's bins.
                let v = val();
                let (l, p) = v.split_once(',').expect("--orders P_L,P_B");
                orders.push((l.parse().expect("P_L"), p.parse().expect("P_B")));
            }
            "--gains" => {
                // The zonal-equivalent gains g_l/g_0 of a BRDF and the lighting order it needs.
                let b = Brdf::parse(&val()).expect("BRDF spec");
                let c = coefficients(&b, 96, if b.view_independent() { 0 } else { 16 }).expect("coefficients");
                let g = shlight_glossy::brdf_sh::zonal_gains(&c);
                let p0: Vec<String> = (0..=96).step_by(4).map(|l| format!("{l}:{:.1e}/{:.1e}", g[l] / g[0], c.get(l, 0, 0, 0) * shlight_sh::zonal::lambda(l) / (4.0 * std::f64::consts::PI).sqrt() / g[0])).collect();
                println!("{}: lighting_lmax_for {}\n{}", b.canonical(), lighting_lmax_for(&b).expect("orders"), p0.join(" "));
                return;
            }
            _ => maps.push(a.clone()),
        }
    }
    if brdfs.is_empty() {
        brdfs = DEFAULT_BRDFS.iter().map(|s| s.to_string()).collect();
    }
    println!("ε = {eps}, {k} evaluation points per map and BRDF\n");
    println!("| probe | BRDF | P_L | P_B | grid | bytes | build (s) | est. mean rel | mean rel | mean rel (floor 1 %) | mean rel (no floor) | max / peak | min / peak (unclamped) | clamp adds |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for path in &maps {
        let m = shlight_maps::load::load_map(Path::new(path), None).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(1)
        });
        let texels: usize = m.images().iter().map(|i| i.width() * i.height()).sum();
        let (map, what): (EnvMap, String) = if env_n > 0 && texels > 2 * env_n * env_n {
            (resample(&m, Layout::LatLong, 2 * env_n, env_n, 4).expect("resample"), format!("lat-long {}×{env_n}", 2 * env_n))
        } else {
            (m, "as given".to_string())
        };
        let name = Path::new(path).file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        let env = Environment::from_envmap(&map);
        eprintln!("{name}: {what}, {} texels", env.len());
        for spec in &brdfs {
            let brdf = Brdf::parse(spec).expect("BRDF spec");
            if !orders.is_empty() {
                let lhi = orders.iter().map(|o| o.0).max().unwrap_or(32);
                let light = project(&map, &ProjectOptions::new(lhi)).expect("projection");
                let pr = pairs(&brdf, k);
                let want: Vec<f64> = brute_force_many(&brdf, &env, &pr).iter().map(|v| lum(v)).collect();
                for &(l, p) in &orders {
                    let t = Instant::now();
                    let g = |c: f64| view_factor(&brdf, &factor, c);
                    let by_wo = |wo: [f64; 3]| {
                        let (n, v) = shlight_glossy::brdf::local_normal_view(brdf.frame(), wo);
                        g(n[0] * v[0] + n[1] * v[1] + n[2] * v[2])
                    };
                    let rule = shlight_glossy::brdf_sh::QuadratureRule::for_brdf(&brdf, l, p);
                    let co = shlight_glossy::brdf_sh::quadrature_divided(&brdf, l, p, &rule, if factor.is_empty() { None } else { Some(&by_wo) });
                    let exact: Vec<f64> = pr
                        .par_iter()
                        .map(|(n, v)| {
                            let s = exact_shade(&light, &co, brdf.frame(), l, p, *n, *v).expect("exact");
                            let f = g(n[0] * v[0] + n[1] * v[1] + n[2] * v[2]);
                            let s3 = if s.len() == 3 { [s[0], s[1], s[2]] } else { [s[0]; 3] };
                            lum(&[s3[0] * f[0], s3[1] * f[1], s3[2] * f[2]])
                        })
                        .collect();
                    let clamped: Vec<f64> = exact.iter().map(|x| x.max(0.0)).collect();
                    let (mf, _, _, mx, _, _) = measures(&clamped, &exact, &want);
                    eprintln!("{name} {spec} exact series at P_L {l}, P_B {p} ({:.1} s): mean rel {mf:.4}, max/peak {mx:.4}", t.elapsed().as_secs_f64());
                    where_report(&pr, &clamped, &clamped, &want);
                }
                continue;
            }
            let t0 = Instant::now();
            let lhi = project_to.unwrap_or_else(|| lighting_lmax_for(&brdf).expect("orders").max(32));
            let light = project(&map, &ProjectOptions::new(lhi)).expect("projection");
            let c = choose_orders(&brdf, eps, None, None, grid, &Spectrum::of(&light), DEFAULT_MAX_BYTES).expect("orders");
            let co = coefficients(&brdf, c.lmax, c.view_lmax).expect("coefficients");
            let shrm = build(&light, &brdf, &co, c.lmax, c.view_lmax, c.size).expect("build");
            let secs = t0.elapsed().as_secs_f64();
            let pr = pairs(&brdf, k);
            let want: Vec<f64> = brute_force_many(&brdf, &env, &pr).iter().map(|v| lum(v)).collect();
            let (mut got, mut signed) = (Vec::new(), Vec::new());
            let mut o = vec![0.0; shrm.channels];
            for (n, v) in &pr {
                shrm.shade_into(*n, *v, &mut o);
                got.push(lum(&o));
                shrm.shade_signed_into(*n, *v, &mut o);
                signed.push(lum(&o));
            }
            if where_ {
                let exact: Vec<f64> = pr.par_iter().map(|(n, v)| lum(&exact_shade(&light, &co, brdf.frame(), c.lmax, c.view_lmax, *n, *v).expect("exact")).max(0.0)).collect();
                eprintln!("{name} {spec}: P_L {} P_B {} grid {}", c.lmax, c.view_lmax, c.size);
                where_report(&pr, &got, &exact, &want);
                // The grid's own error: the map against the exact series at its orders.
                let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
                let (gm, gx) = got.iter().zip(&exact).fold((0.0, 0.0f64), |(m, x), (g, e)| (m + (g - e).abs(), x.max((g - e).abs())));
                eprintln!("  grid error (map − exact series): mean {:.4} of the peak, largest {:.4} of the peak", gm / got.len() as f64 / peak, gx / peak);
            }
            let (mf, mc, mu, mx, mn, cl) = measures(&got, &signed, &want);
            eprintln!("{name} {spec}: estimate {:?} (meets {}, reliable {}); measured mean {mf:.4} max {mx:.4}", c.directional, c.meets_target, c.reliable);
            println!(
                "| {name} ({what}) | {spec} | {} | {} | {}×{} | {:.1} MiB | {secs:.2} | {:.4} | {mf:.4} | {mc:.4} | {mu:.4} | {mx:.4} | {mn:.4} | {cl:.1e} |",
                c.lmax,
                c.view_lmax,
                c.size + 1,
                2 * c.size,
                map_bytes(c.view_lmax, c.size) as f64 / (1024.0 * 1024.0),
                c.directional.mean_relative,
            );
        }
    }
}
