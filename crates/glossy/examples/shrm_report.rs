//! The measurements of docs/glossy.md and BENCHMARKS.md (glossy), as Markdown tables on stdout.
//!
//! ```text
//! cargo run --release -p shlight-glossy --example shrm_report -- errors data/probes/grace_probe.hdr
//! cargo run --release -p shlight-glossy --example shrm_report -- bench  data/probes/grace_probe.hdr
//! ```
//! `errors`: relative RMS error of reflection maps against brute force over the pixels of an
//! orthographic sphere image (normals ∝ N·V, which is uniform in the reflection frame's view
//! coordinate), as a function of P_L, P_B and the BRDF, plus the automatic choice for ε = 0.02.
//! `bench`: the frequency-space build against brute-force angular prefiltering of the same maps
//! (one run, same environment, same grid), and the per-pixel evaluation cost for P_B = 0, 2, 3.
use shlight_glossy::brdf_sh::{choose_orders, coefficients, quadrature, QuadratureRule, Spectrum};
use shlight_glossy::reference::{brute_force_many, reference_maps, Environment};
use shlight_glossy::shrm::build;
use shlight_glossy::Brdf;
use shlight_maps::convert::resample;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::rng::Rng;
use std::path::Path;
use std::time::Instant;

fn load(path: &str, n: usize) -> (EnvMap, Environment) {
    let m = shlight_maps::load::load_map(Path::new(path), None).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let ll = resample(&m, Layout::LatLong, 2 * n, n, 4).expect("resample");
    let env = Environment::from_envmap(&ll);
    (ll, env)
}

/// The (normal, view) pairs of an orthographic sphere image of `size` pixels seen from +z.
fn sphere_pairs(size: usize) -> Vec<([f64; 3], [f64; 3])> {
    let mut v = Vec::new();
    for py in 0..size {
        for px in 0..size {
            let x = 2.0 * (px as f64 + 0.5) / size as f64 - 1.0;
            let y = 1.0 - 2.0 * (py as f64 + 0.5) / size as f64;
            let r2 = x * x + y * y;
            if r2 < 1.0 {
                v.push(([x, y, (1.0 - r2).sqrt()], [0.0, 0.0, 1.0]));
            }
        }
    }
    v
}

fn rel_rms(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let (mut e, mut s) = (0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        for c in 0..3 {
            e += (x[c] - y[c]).powi(2);
            s += y[c] * y[c];
        }
    }
    (e / s).sqrt()
}

fn errors(path: &str, only: &[String]) {
    let (ll, env) = load(path, 128);
    let pairs = sphere_pairs(64);
    let light = project(&ll, &ProjectOptions::new(96)).expect("project");
    let spectrum = Spectrum::of(&light);
    // Pixels away from the silhouette (N·V ≥ cos 75°): the grazing views the reflection frame
    // handles worst (docs/glossy.md, "Grazing views").
    let inner: Vec<usize> = (0..pairs.len()).filter(|&k| pairs[k].0[2] >= 75f64.to_radians().cos()).collect();
    let sub = |v: &[[f64; 3]]| -> Vec<[f64; 3]> { inner.iter().map(|&k| v[k]).collect() };
    println!(
        "Environment: {path} resampled to lat-long 256×128 ({} texels); {} sphere pixels (64×64 image). \
         Relative RMS error against brute force over all pixels (in parentheses: over the {} pixels with N·V ≥ cos 75°).\n",
        env.len(),
        pairs.len(),
        inner.len()
    );
    let cases: Vec<(&str, Vec<usize>, Vec<usize>)> = vec![
        ("phong:s=8", vec![2, 4, 6, 8, 12], vec![0]),
        ("phong:s=32", vec![4, 8, 12, 16, 24], vec![0]),
        ("phong:s=128", vec![8, 16, 24, 32, 48], vec![0]),
        ("phong:s=32,cosine=1", vec![8, 16, 24], vec![0, 1, 2, 3, 4]),
        ("blinn:s=32,frame=reflection", vec![8, 16, 24], vec![0, 1, 2, 3, 4]),
        ("ggx:alpha=0.3,f0=0.04", vec![8, 16, 24], vec![0, 1, 2, 3, 4, 6, 8, 12]),
        ("ggx:alpha=0.3,f0=1", vec![8, 16, 24], vec![0, 1, 2, 3, 4, 6, 8, 12]),
        ("ggx:alpha=0.1,f0=0.04", vec![16, 32, 48, 64], vec![0, 1, 2, 3, 4, 6]),
        ("ggx:alpha=0.3,f0=0.04,frame=normal", vec![16, 24], vec![0, 2, 4, 8, 12]),
        ("blinn:s=32,frame=reflection-normal", vec![8, 16, 24], vec![0, 1, 2, 3, 4]),
        ("ggx:alpha=0.3,f0=0.04,frame=reflection-normal", vec![8, 16, 24], vec![0, 1, 2, 3, 4, 6, 8, 12]),
        ("ggx:alpha=0.3,f0=1,frame=reflection-normal", vec![8, 16, 24], vec![0, 1, 2, 3, 4, 6, 8, 12]),
        ("ggx:alpha=0.1,f0=0.04,frame=reflection-normal", vec![16, 32, 48], vec![0, 1, 2, 3, 4, 6, 8]),
    ];
    for (spec, ls, ps) in cases {
        if !only.is_empty() && !only.iter().any(|o| o == spec) {
            continue;
        }
        let brdf = Brdf::parse(spec).expect("spec");
        let t = Instant::now();
        let want = brute_force_many(&brdf, &env, &pairs);
        let bf = t.elapsed().as_secs_f64();
        println!("**{spec}** (brute force {bf:.1} s)\n");
        print!("| P_L \\ P_B |");
        for p in &ps {
            print!(" {p} |");
        }
        println!();
        print!("|---|");
        for _ in &ps {
            print!("---|");
        }
        println!();
        let pmax = *ps.iter().max().expect("non-empty");
        let lmax = *ls.iter().max().expect("non-empty");
        // Compute the largest set once; the smaller ones are truncations of it (cache).
        coefficients(&brdf, lmax, pmax).expect("orders");
        for l in &ls {
            print!("| {l} |");
            for p in &ps {
                let co = coefficients(&brdf, *l, *p).expect("orders");
                let n = (4 * l).max(64);
                let m = build(&light, &brdf, &co, *l, *p, n).expect("build");
                let got: Vec<[f64; 3]> = pairs.iter().map(|(nn, v)| m.shade(*nn, *v).map(|x| x as f64)).collect();
                print!(" {:.4} ({:.4}) |", rel_rms(&got, &want), rel_rms(&sub(&got), &sub(&want)));
            }
            println!();
        }
        let c = choose_orders(&brdf, 0.02, None, None, None, &spectrum, shlight_glossy::brdf_sh::DEFAULT_MAX_BYTES).expect("orders");
        let co = coefficients(&brdf, c.lmax, c.view_lmax).expect("orders");
        let t = Instant::now();
        let m = build(&light, &brdf, &co, c.lmax, c.view_lmax, c.size).expect("build");
        let tb = t.elapsed().as_secs_f64();
        let got: Vec<[f64; 3]> = pairs.iter().map(|(nn, v)| m.shade(*nn, *v).map(|x| x as f64)).collect();
        println!(
            "\nAutomatic (ε = 0.02, this probe's spectrum): P_L {}, P_B {}, grid {}×{}, estimate {:.4}{}, measured {:.4} ({:.4} without the rim), build {:.3} s.\n",
            c.lmax,
            c.view_lmax,
            c.size + 1,
            2 * c.size,
            c.estimate.total(),
            if c.reliable { "" } else { " (lower bound)" },
            rel_rms(&got, &want),
            rel_rms(&sub(&got), &sub(&want)),
            tb
        );
    }
}

fn bench(path: &str) {
    let (ll, env) = load(path, 64);
    println!("Environment: {path} resampled to lat-long 128×64 ({} texels).\n", env.len());
    println!("| BRDF | P_L | P_B | grid | SHRM build (project + ρ̂ + maps, best of 5) | maps only | brute-force prefiltering | speed-up | max difference / peak |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for (spec, l, p, n) in [("phong:s=32", 16, 0, 32), ("ggx:alpha=0.3,f0=0.04", 16, 3, 16), ("blinn:s=32,frame=normal", 16, 3, 16)] {
        let brdf = Brdf::parse(spec).expect("spec");
        // The SHRM side: best of 5 (the first call also pays for starting rayon's threads).
        let (mut full, mut maps) = (f64::INFINITY, f64::INFINITY);
        let mut m = None;
        for _ in 0..5 {
            let t0 = Instant::now();
            let light = project(&ll, &ProjectOptions::new(l)).expect("project");
            // ρ̂ from scratch (the cache is bypassed on purpose).
            let co = match brdf.zonal_phong() {
                Some(s) => shlight_glossy::brdf_sh::phong_closed_form(s, l, p).expect("orders"),
                None => quadrature(&brdf, l, p, &QuadratureRule::for_brdf(&brdf, l, p)),
            };
            let t1 = Instant::now();
            let built = build(&light, &brdf, &co, l, p, n).expect("build");
            let t2 = Instant::now();
            full = full.min((t2 - t0).as_secs_f64());
            maps = maps.min((t2 - t1).as_secs_f64());
            m = Some(built);
        }
        let m = m.expect("built");
        let t2 = Instant::now();
        let r = reference_maps(&brdf, &env, p, n, 6).expect("reference");
        let t3 = Instant::now();
        let peak = r.data.iter().fold(0.0f32, |a, b| a.max(b.abs()));
        let diff = m.data.iter().zip(&r.data).fold(0.0f32, |a, (x, y)| a.max((x - y).abs()));
        let bf = (t3 - t2).as_secs_f64();
        println!(
            "| {spec} | {l} | {p} | {}×{} | {:.4} s | {:.4} s | {bf:.2} s | {:.0}× | {:.4} |",
            n + 1,
            2 * n,
            full,
            maps,
            bf / full,
            diff / peak
        );
    }
    pixel(path);
}

fn pixel(path: &str) {
    let (ll, _) = load(path, 64);
    println!("\nPer-pixel evaluation (one thread, 10⁶ random (normal, view) pairs, ggx:alpha=0.3, P_L 16, grid 65×128):\n");
    println!("| P_B | coefficients per texel | ns per pixel |");
    println!("|---|---|---|");
    let brdf = Brdf::parse("ggx:alpha=0.3,f0=0.04").expect("spec");
    let light = project(&ll, &ProjectOptions::new(16)).expect("project");
    let mut rng = Rng::new(5);
    let pairs: Vec<([f64; 3], [f64; 3])> = (0..1_000_000)
        .map(|_| {
            let mut d = || {
                let z = 2.0 * rng.next_f64() - 1.0;
                let ph = 2.0 * std::f64::consts::PI * rng.next_f64();
                let s = (1.0 - z * z).sqrt();
                [s * ph.cos(), s * ph.sin(), z]
            };
            let n = d();
            let mut v = d();
            let dot = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
            if dot < 0.0 {
                v = [-v[0], -v[1], -v[2]];
            }
            (n, v)
        })
        .collect();
    for p in [0usize, 2, 3] {
        let co = coefficients(&brdf, 16, p).expect("orders");
        let m = build(&light, &brdf, &co, 16, p, 64).expect("build");
        let mut sink = 0.0f32;
        // Warm up, then time.
        for (n, v) in pairs.iter().take(10_000) {
            sink += m.shade(*n, *v)[0];
        }
        let t = Instant::now();
        for (n, v) in &pairs {
            sink += m.shade(*n, *v)[0];
        }
        let ns = t.elapsed().as_secs_f64() * 1e9 / pairs.len() as f64;
        println!("| {p} | {} | {ns:.0} |", (p + 1) * (p + 1));
        std::hint::black_box(sink);
    }
}

/// Spheres seen from many directions: the mean squared error over all of them is the error
/// model's average over every (axis, view) pair, a single view is one sample of it.
fn views(path: &str, spec: &str, l: usize, p: usize) {
    let (ll, env) = load(path, 128);
    let light = project(&ll, &ProjectOptions::new(l.max(32))).expect("project");
    let brdf = Brdf::parse(spec).expect("spec");
    let co = coefficients(&brdf, l, p).expect("orders");
    let m = build(&light.with_lmax(l).expect("lmax"), &brdf, &co, l, p, (4 * l).max(64)).expect("build");
    let est = shlight_glossy::brdf_sh::estimate_error(&coefficients(&brdf, 96, 16).expect("orders"), l, p, (4 * l).max(64), &Spectrum::of(&light));
    let base = sphere_pairs(32);
    let mut rng = Rng::new(3);
    let (mut e_all, mut s_all) = (0.0, 0.0);
    println!("**{spec}**, P_L {l}, P_B {p}: estimate {:.4}\n\n| view | relative RMS |\n|---|---|", est.total());
    for k in 0..25 {
        let v = if k == 0 {
            [0.0, 0.0, 1.0]
        } else {
            let z = 2.0 * rng.next_f64() - 1.0;
            let ph = 2.0 * std::f64::consts::PI * rng.next_f64();
            let s = (1.0 - z * z).sqrt();
            [s * ph.cos(), s * ph.sin(), z]
        };
        let t = if v[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
        let dt = t[0] * v[0] + t[1] * v[1] + t[2] * v[2];
        let t = [t[0] - dt * v[0], t[1] - dt * v[1], t[2] - dt * v[2]];
        let tl = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        let t = [t[0] / tl, t[1] / tl, t[2] / tl];
        let b = [v[1] * t[2] - v[2] * t[1], v[2] * t[0] - v[0] * t[2], v[0] * t[1] - v[1] * t[0]];
        let pairs: Vec<([f64; 3], [f64; 3])> =
            base.iter().map(|(n, _)| ([n[0] * t[0] + n[1] * b[0] + n[2] * v[0], n[0] * t[1] + n[1] * b[1] + n[2] * v[1], n[0] * t[2] + n[1] * b[2] + n[2] * v[2]], v)).collect();
        let want = brute_force_many(&brdf, &env, &pairs);
        let got: Vec<[f64; 3]> = pairs.iter().map(|(nn, vv)| m.shade(*nn, *vv).map(|x| x as f64)).collect();
        let (mut e, mut s) = (0.0, 0.0);
        for (x, y) in got.iter().zip(&want) {
            for c in 0..3 {
                e += (x[c] - y[c]).powi(2);
                s += y[c] * y[c];
            }
        }
        e_all += e;
        s_all += s;
        if k < 6 {
            println!("| ({:.2}, {:.2}, {:.2}) | {:.4} |", v[0], v[1], v[2], (e / s).sqrt());
        }
    }
    println!("| all 25 views (pooled) | {:.4} |\n", (e_all / s_all).sqrt());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match (args.get(1).map(String::as_str), args.get(2)) {
        (Some("errors"), Some(p)) => errors(p, &args[3..]),
        (Some("bench"), Some(p)) => bench(p),
        (Some("pixel"), Some(p)) => pixel(p),
        (Some("views"), Some(p)) if args.len() == 6 => views(p, &args[3], args[4].parse().expect("P_L"), args[5].parse().expect("P_B")),
        _ => {
            eprintln!("usage: shrm_report (errors MAP [SPEC…] | bench MAP | pixel MAP | views MAP SPEC P_L P_B)");
            std::process::exit(2);
        }
    }
}
