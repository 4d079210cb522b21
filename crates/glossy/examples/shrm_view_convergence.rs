//! How the largest error of a microfacet reflection map falls with the **view degree** P_B
//! (issue 14 part 1; docs/glossy.md, "Largest error against view degree").
//!
//! ```text
//! cargo run --release -p shlight-glossy --example shrm_view_convergence -- \
//!     data/probes/probulator_grace_latlong.hdr data/probes/grace_probe.hdr
//! ```
//! The **exact series** (no grid: the lighting rotated into each pair's axis frame, as
//! `shrm::exact_coefficients`) of the kernel divided by Schlick's F(N·V) (the `.shrm` version 2
//! Fresnel view factor, multiplied back per channel at the pair's N·V), with the coefficients
//! from the 3-D quadrature at the largest orders asked for (`brdf_sh::quadrature_divided`; the
//! map's own `coefficients` stop at P_B 16), clamped at 0, against `reference::brute_force` over
//! every texel of the same map, at the pairs of `shrm_accuracy` (`reference::measurement_pairs`).
//! Per lighting degree P_L (`--lmax 64,96`), view degree P (`--views 8,16,24,32,40`) and view
//! azimuth cap Q (`--qmax 2,4,8`: only |q| ≤ Q kept, for P > Q): the mean relative error
//! (`|ΔY| / max(Y, 0.1 % of the peak)`, luminance), the largest error over the peak and the N·V of
//! that pair, the same two over the pairs with N·V ≥ 0.3, and the coefficients per texel (the
//! current format's (P+1)², and the p + q even half of the normal-type frames). Then, per P_L, a
//! power-law fit `max/peak ≈ C P^−k` over P ≥ 16 and the P it gives for 1 % of the peak.
//!
//! Options: `--env N` (default 256; a map with more than 2N² texels is resampled to lat-long
//! 2N×N first and that map is used on both sides), `--dirs K` (default 1024 pairs), `--brdf SPEC`
//! (repeatable; default GGX and Beckmann α = 0.1, 0.3, F0 0.04, in the reflection and
//! reflection-normal frames), `--refine F` (every quadrature node count × F, to check that the
//! quadrature does not limit the series), `--grid` (also the grid the library's interpolation
//! estimate asks for 1/3 % of the peak at P_B 16, and the bytes a map of each P would take on it).
use rayon::prelude::*;
use shlight_glossy::brdf::{local_cos_view, schlick};
use shlight_glossy::brdf_sh::{directional_estimate_at, quadrature_divided, lighting_lmax_for, QuadratureRule, Spectrum, RELATIVE_FLOOR};
use shlight_glossy::reference::{brute_force_many, measurement_pairs, Environment};
use shlight_glossy::shrm::{axis_frame, lookup_axis, view_coordinate};
use shlight_glossy::{Brdf, Frame};
use shlight_maps::convert::resample;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::irradiance::LUMINANCE;
use shlight_sh::rotation::{matrix_from_euler_zyz, ShRotation};
use shlight_sh::{eval_basis, num_coeffs, ShCoeffs};
use std::path::Path;
use std::time::Instant;

const DEFAULT_BRDFS: [&str; 8] = [
    "ggx:alpha=0.1",
    "ggx:alpha=0.3",
    "beckmann:alpha=0.1",
    "beckmann:alpha=0.3",
    "ggx:alpha=0.1,frame=reflection-normal",
    "ggx:alpha=0.3,frame=reflection-normal",
    "beckmann:alpha=0.1,frame=reflection-normal",
    "beckmann:alpha=0.3,frame=reflection-normal",
];

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn lum(c: [f64; 3]) -> f64 {
    LUMINANCE[0] * c[0] + LUMINANCE[1] * c[1] + LUMINANCE[2] * c[2]
}

fn list(s: &str) -> Vec<usize> {
    s.split(',').map(|x| x.trim().parse().expect("a comma-separated list of integers")).collect()
}

/// Coefficients per texel of view degree `p` with |q| ≤ `q_cap`: all of them, and those with
/// p + q even (what survives in the normal and reflection-normal frames).
fn coefficient_count(p: usize, q_cap: usize) -> (usize, usize) {
    let (mut all, mut even) = (0, 0);
    for pp in 0..=p {
        for q in -(pp.min(q_cap) as i64)..=(pp.min(q_cap) as i64) {
            all += 1;
            if (pp as i64 + q).rem_euclid(2) == 0 {
                even += 1;
            }
        }
    }
    (all, even)
}

/// The lighting in the axis frame of `d` (`D(R_d)ᵀ L`, as `shrm::exact_coefficients`), RGB.
fn local_lighting(light: &ShCoeffs, d: [f64; 3]) -> Vec<f64> {
    let (alpha, beta, _, _) = axis_frame(d);
    let r = matrix_from_euler_zyz(beta, alpha, 0.0);
    ShRotation::from_matrix(light.lmax(), &r).expect("rotation").inverse().apply(light).expect("rotate").as_slice().to_vec()
}

struct Row {
    p_l: usize,
    p: usize,
    q: usize,
    mean: f64,
    max: f64,
    max_nv: f64,
    mean_open: f64,
    max_open: f64,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut env_n, mut k, mut refine, mut grid) = (256usize, 1024usize, 1.0f64, false);
    let (mut lmaxes, mut views, mut qmaxes) = (vec![64, 96], vec![8, 16, 24, 32, 40], vec![2, 4, 8]);
    let (mut brdfs, mut maps) = (Vec::<String>::new(), Vec::<String>::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = || it.next().cloned().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--env" => env_n = val().parse().expect("--env N"),
            "--dirs" => k = val().parse().expect("--dirs K"),
            "--brdf" => brdfs.push(val()),
            "--lmax" => lmaxes = list(&val()),
            "--views" => views = list(&val()),
            "--qmax" => qmaxes = list(&val()),
            "--refine" => refine = val().parse().expect("--refine F"),
            "--grid" => grid = true,
            _ => maps.push(a.clone()),
        }
    }
    if brdfs.is_empty() {
        brdfs = DEFAULT_BRDFS.iter().map(|s| s.to_string()).collect();
    }
    let l_top = *lmaxes.iter().max().expect("--lmax");
    let p_top = *views.iter().max().expect("--views");
    println!("exact series, Fresnel view factor, {k} pairs, P_L {lmaxes:?}, P {views:?}, azimuth caps {qmaxes:?}, quadrature × {refine}\n");
    println!("| probe | BRDF | P_L | P | |q| ≤ | coeffs/texel (all; p+q even) | mean rel | max / peak | N·V there | mean rel, N·V ≥ 0.3 | max / peak, N·V ≥ 0.3 |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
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
        let t = Instant::now();
        let light = project(&map, &ProjectOptions::new(l_top)).expect("projection");
        assert_eq!(light.channels(), 3, "an RGB map");
        // Every view-dependent BRDF gets the same pairs, and the axis is R in both reflection
        // frames: rotate the lighting once per pair.
        let first = Brdf::parse(&brdfs[0]).expect("BRDF spec");
        let pairs = measurement_pairs(&first, k);
        let locals: Vec<Vec<f64>> = pairs.par_iter().map(|(n, v)| local_lighting(&light, lookup_axis(Frame::Reflection, *n, *v))).collect();
        eprintln!("{name}: {what}, {} texels; projection to {l_top} and {k} rotations {:.1} s", env.len(), t.elapsed().as_secs_f64());
        for spec in &brdfs {
            let brdf = Brdf::parse(spec).expect("BRDF spec");
            assert!(!brdf.view_independent() && brdf.frame() != Frame::Normal, "{spec}: a view-dependent BRDF in a reflection frame");
            assert_eq!(measurement_pairs(&brdf, k), pairs);
            let t = Instant::now();
            let nv: Vec<f64> = pairs.iter().map(|(n, v)| dot(*n, *v)).collect();
            let want: Vec<f64> = brute_force_many(&brdf, &env, &pairs).into_iter().map(lum).collect();
            let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
            let t_bf = t.elapsed().as_secs_f64();
            let frame = brdf.frame();
            let f0 = brdf.view_fresnel();
            let g = move |wo: [f64; 3]| f0.map_or([1.0; 3], |f0| schlick(f0, local_cos_view(frame, wo)));
            let rule = QuadratureRule::for_brdf(&brdf, l_top, p_top).refined(refine);
            let co = quadrature_divided(&brdf, l_top, p_top, &rule, Some(&g));
            let t_co = t.elapsed().as_secs_f64() - t_bf;
            // Per pair: the luminance of the clamped series at every (P_L, P, Q) configuration.
            let mut configs: Vec<(usize, usize, usize)> = Vec::new();
            for &l in &lmaxes {
                for &p in &views {
                    configs.push((l, p, p));
                    for &q in &qmaxes {
                        if q < p {
                            configs.push((l, p, q));
                        }
                    }
                }
            }
            let values: Vec<Vec<f64>> = pairs
                .par_iter()
                .zip(&locals)
                .map(|((n, v), local)| {
                    let d = lookup_axis(frame, *n, *v);
                    let (_, _, x, y) = axis_frame(d);
                    let u = view_coordinate(frame, *n, *v);
                    let wo = [dot(u, x), dot(u, y), dot(u, d)];
                    let mut yb = vec![0.0; num_coeffs(p_top)];
                    eval_basis(p_top, wo, &mut yb).expect("basis");
                    let f = g(wo);
                    // term[p][q + p_top][c] summed over l ≤ P_L, for each P_L asked.
                    let terms: Vec<Vec<[f64; 3]>> = lmaxes
                        .iter()
                        .map(|&p_l| {
                            let mut t = vec![[0.0; 3]; num_coeffs(p_top)];
                            for p in 0..=p_top {
                                for q in -(p as i32)..=(p as i32) {
                                    let i = (p * (p + 1)) as i64 + q as i64;
                                    let mut s = [0.0; 3];
                                    for l in (q.unsigned_abs() as usize)..=p_l {
                                        let li = ((l * (l + 1)) as i64 + q as i64) as usize;
                                        for (c, sc) in s.iter_mut().enumerate() {
                                            *sc += co.get(l, p, q, c) * local[li * 3 + c];
                                        }
                                    }
                                    t[i as usize] = s.map(|x| x * yb[i as usize]);
                                }
                            }
                            t
                        })
                        .collect();
                    configs
                        .iter()
                        .map(|&(p_l, p, qc)| {
                            let t = &terms[lmaxes.iter().position(|&x| x == p_l).expect("P_L")];
                            let mut s = [0.0; 3];
                            for pp in 0..=p {
                                for q in -(pp.min(qc) as i64)..=(pp.min(qc) as i64) {
                                    let i = ((pp * (pp + 1)) as i64 + q) as usize;
                                    for c in 0..3 {
                                        s[c] += t[i][c];
                                    }
                                }
                            }
                            lum([s[0] * f[0], s[1] * f[1], s[2] * f[2]]).max(0.0)
                        })
                        .collect()
                })
                .collect();
            eprintln!("{name} {spec}: brute force {t_bf:.1} s, coefficients to ({l_top}, {p_top}) {t_co:.1} s, series {:.1} s", t.elapsed().as_secs_f64() - t_bf - t_co);
            let mut rows = Vec::new();
            for (ci, &(p_l, p, q)) in configs.iter().enumerate() {
                let (mut mean, mut max, mut max_nv, mut mo, mut xo, mut no) = (0.0, 0.0f64, 0.0, 0.0, 0.0f64, 0usize);
                for (i, w) in want.iter().enumerate() {
                    let d = (values[i][ci] - w).abs();
                    let r = d / w.max(RELATIVE_FLOOR * peak);
                    mean += r;
                    if d > max {
                        max = d;
                        max_nv = nv[i];
                    }
                    if nv[i] >= 0.3 {
                        mo += r;
                        xo = xo.max(d);
                        no += 1;
                    }
                }
                let row = Row { p_l, p, q, mean: mean / want.len() as f64, max: max / peak, max_nv, mean_open: mo / no.max(1) as f64, max_open: xo / peak };
                let (all, even) = coefficient_count(p, q);
                let qs = if q >= p { "all".to_string() } else { q.to_string() };
                println!(
                    "| {name} ({what}) | {spec} | {} | {} | {qs} | {all}; {even} | {:.4} | {:.4} | {:.2} | {:.4} | {:.4} |",
                    row.p_l, row.p, row.mean, row.max, row.max_nv, row.mean_open, row.max_open
                );
                rows.push(row);
            }
            // The power-law fit of the largest error over P ≥ 16 (full azimuths), per P_L.
            for &p_l in &lmaxes {
                let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.p_l == p_l && r.q >= r.p && r.p >= 16).map(|r| ((r.p as f64).ln(), r.max.ln())).collect();
                if pts.len() < 2 {
                    continue;
                }
                let nf = pts.len() as f64;
                let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / nf, pts.iter().map(|p| p.1).sum::<f64>() / nf);
                let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
                let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
                let slope = sxy / sxx;
                let c = (my - slope * mx).exp();
                let need = if slope < 0.0 { format!("{:.0}", (c / 0.01).powf(-1.0 / slope)) } else { "never (not falling)".into() };
                let mean_pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.p_l == p_l && r.q >= r.p && r.p >= 16).map(|r| ((r.p as f64).ln(), r.mean.ln())).collect();
                let (mmx, mmy) = (mean_pts.iter().map(|p| p.0).sum::<f64>() / nf, mean_pts.iter().map(|p| p.1).sum::<f64>() / nf);
                let ms = mean_pts.iter().map(|p| (p.0 - mmx) * (p.1 - mmy)).sum::<f64>() / sxx;
                println!("fit | {name} | {spec} | P_L {p_l} | max/peak ≈ {c:.3} P^{slope:.2} (P ≥ 16) | 1 % of the peak at P ≈ {need} | mean rel ∝ P^{ms:.2}");
            }
            if grid {
                // The grid the library's interpolation estimate (bilinear, h²/8 |f''|, at P_B 16)
                // asks for so that the grid's largest error is 1/3 % of the peak.
                let p_l = lmaxes[0];
                let l_need = lighting_lmax_for(&brdf).expect("orders");
                let lp = project(&map, &ProjectOptions::new(p_l.max(l_need))).expect("projection");
                let e = directional_estimate_at(&brdf, p_l, 16, 1, &Spectrum::of(&lp)).expect("estimate");
                let n_need = (e.max_parts[1] / (0.01 / 3.0)).sqrt().ceil() as usize;
                let texels = ((n_need + 1) * 2 * n_need) as f64;
                let sizes: Vec<String> = views
                    .iter()
                    .map(|&p| {
                        let (all, even) = coefficient_count(p, p);
                        format!("P {p}: {:.0} MiB ({:.0} MiB p+q even)", all as f64 * texels * 12.0 / (1 << 20) as f64, even as f64 * texels * 12.0 / (1 << 20) as f64)
                    })
                    .collect();
                println!("grid | {name} | {spec} | P_L {p_l}: {n_need} steps for a grid error of 1/3 % of the peak | {}", sizes.join(", "));
            }
        }
    }
}
