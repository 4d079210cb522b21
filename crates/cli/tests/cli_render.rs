//! End-to-end tests of `shlight render`, `shlight compare` and `shlight demo` through the built
//! binary: the white furnace, PRT against the path-traced ground truth, the demo's images,
//! determinism, consistency between modes, and bad input.
mod common;
use common::*;
use shlight_maps::io::read_image;
use shlight_maps::Image;
use std::path::{Path, PathBuf};

fn data(rel: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data").join(rel).display().to_string()
}

#[track_caller]

fn p(d: &Path, f: &str) -> String {
    d.join(f).display().to_string()
}

/// The JSON statistics `shlight compare A B --mask MASK` prints.
fn compare(a: &str, b: &str, mask: &str) -> serde_json::Value {
    let o = shlight(&["compare", a, b, "--mask", mask]);
    ok(&o);
    serde_json::from_slice(&o.stdout).expect("compare prints JSON")
}

/// A closed, watertight torus (major radius 1, minor 0.4, axis +y) as OBJ, outward winding.
fn torus(d: &Path) -> String {
    let (nu, nv) = (96, 48);
    let mut s = String::new();
    for i in 0..nu {
        let a = 2.0 * std::f64::consts::PI * i as f64 / nu as f64;
        for j in 0..nv {
            let b = 2.0 * std::f64::consts::PI * j as f64 / nv as f64;
            let r = 1.0 + 0.4 * b.cos();
            s += &format!("v {} {} {}\n", r * a.cos(), 0.4 * b.sin(), -r * a.sin());
        }
    }
    let id = |i: usize, j: usize| (i % nu) * nv + (j % nv) + 1;
    for i in 0..nu {
        for j in 0..nv {
            s += &format!("f {} {} {}\nf {} {} {}\n", id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1));
        }
    }
    let f = p(d, "torus.obj");
    std::fs::write(&f, s).unwrap();
    f
}

/// Values of the pixels where `mask` is white.
fn covered(img: &Image, mask: &Image) -> Vec<f32> {
    (0..img.height()).flat_map(|y| (0..img.width()).map(move |x| (x, y))).filter(|&(x, y)| mask.get(x, y)[0] > 0.5).map(|(x, y)| img.get(x, y)[1]).collect()
}

#[test]
fn white_furnace_interreflected_is_flat_one_within_the_bounce_error() {
    // Uniform light 1, albedo 1, a closed concave mesh: the exit radiance is exactly 1 with
    // infinitely many bounces. After B bounces what is missing is the light still bouncing,
    // 0 ≤ 1 − B_B(p) ≤ f^(B+1), f the largest cosine-weighted blocked fraction of any point (each
    // bounce passes on at most f of what reaches it). f is measured here by the path tracer's
    // direct lighting (1 − f(p) per pixel), independently of PRT.
    let d = tmpdir("furnace");
    let (mesh, light) = (torus(&d), uniform_light(&d, 1.0));
    let cam = "0,2.2,2.2,0,0,0,0,1,0,45";
    let render = |mode: &str, extra: &[&str], out: &str| {
        let mut args = vec!["render", &mesh, "--light", &light, "--mode", mode, "--albedo", "1", "--camera", cam, "--size", "96", "--background", "black", "-o", out];
        args.extend_from_slice(extra);
        let o = shlight(&args);
        ok(&o);
        read_image(Path::new(out)).unwrap()
    };
    let cov_path = p(&d, "cov.png");
    let direct = render("reference", &["--bounces", "0", "--spp", "256", "--coverage", &cov_path], &p(&d, "direct.pfm"));
    let cov = read_image(Path::new(&cov_path)).unwrap();
    let dv = covered(&direct, &cov);
    assert!(dv.len() > 2000, "{} covered pixels", dv.len());
    let f = dv.iter().map(|v| 1.0 - v).fold(0.0f32, f32::max).min(1.0);
    let f_mean = dv.iter().map(|v| 1.0 - v).sum::<f32>() / dv.len() as f32;
    println!("torus: blocked fraction (cosine-weighted) mean {f_mean:.3}, max {f:.3}");
    assert!(f > 0.2 && f < 0.8, "the torus should shadow itself: f = {f}");
    let noise = 0.02;
    let mut prev = f32::INFINITY;
    for b in [1usize, 3, 6] {
        let img = render("interreflected", &["--bounces", &b.to_string(), "--samples", "256", "--lmax", "2"], &p(&d, &format!("ir{b}.pfm")));
        let v = covered(&img, &cov);
        let bound = f.powi(b as i32 + 1);
        let mean_err = v.iter().map(|x| (1.0 - x).abs()).sum::<f32>() / v.len() as f32;
        let (lo, hi) = v.iter().fold((f32::INFINITY, 0.0f32), |(l, h), &x| (l.min(x), h.max(x)));
        println!("  {b} bounces: mean |1 − B| = {mean_err:.4}, range [{lo:.4}, {hi:.4}], stated bound 1 − {bound:.4}");
        assert!(hi <= 1.0 + noise, "{b} bounces: brighter than the furnace ({hi})");
        assert!(lo >= 1.0 - bound - noise, "{b} bounces: {lo} below 1 − f^(B+1) = {}", 1.0 - bound);
        assert!(mean_err < prev, "{b} bounces did not reduce the error");
        prev = mean_err;
    }
    assert!(prev < 0.005, "6 bounces: mean |1 − B| = {prev}");
    // The path tracer's own furnace with as many bounces: flat 1 as well.
    let pt = render("reference", &["--bounces", "6", "--spp", "16"], &p(&d, "pt6.pfm"));
    let v = covered(&pt, &cov);
    let mean_err = v.iter().map(|x| (1.0 - x).abs()).sum::<f32>() / v.len() as f32;
    assert!(mean_err < 0.005 && v.iter().all(|&x| x <= 1.0 + 1e-4), "path tracer furnace: {mean_err}");
}

/// Render the full bunny at 128² with the grace probe band-limited to lmax 4 (PRT projects the
/// map at its bake lmax; the path tracer gets --light-lmax 4): the same light on both sides.
fn bunny_pair(d: &Path, prt_mode: &str, bounces: &str) -> (String, String, String) {
    let (mesh, light) = (data("meshes/bun_zipper.ply"), data("probes/grace_probe.hdr"));
    let common = ["--size", "128", "--albedo", "0.8", "--background", "black"];
    let (prt, pt, cov) = (p(d, &format!("{prt_mode}.pfm")), p(d, &format!("pt{bounces}.pfm")), p(d, "cov.png"));
    let mut args = vec!["render", &mesh, "--light", &light, "--mode", prt_mode, "--lmax", "4", "--samples", "512", "--coverage", &cov, "-o", &prt];
    if prt_mode == "interreflected" {
        args.extend_from_slice(&["--bounces", bounces]);
    }
    args.extend_from_slice(&common);
    ok(&shlight(&args));
    let mut args = vec!["render", &mesh, "--light", &light, "--mode", "reference", "--light-lmax", "4", "--bounces", bounces, "--spp", "2048", "--seed", "5", "-o", &pt];
    args.extend_from_slice(&common);
    let o = shlight(&args);
    ok(&o);
    assert!(stderr(&o).contains("cosine sampling"), "{}", stderr(&o));
    (prt, pt, cov)
}

#[test]
fn shadowed_prt_matches_direct_path_tracing_with_the_same_band_limited_light() {
    let d = tmpdir("shadowed");
    let (prt, pt, cov) = bunny_pair(&d, "shadowed", "0");
    let s = compare(&prt, &pt, &cov);
    let mean = s["mean_rel_error"].as_f64().unwrap();
    println!("shadowed PRT vs direct path tracing: {s}");
    assert!(s["pixels"].as_u64().unwrap() > 5000);
    assert!(mean < 0.02, "mean relative error {mean}");
    // The comparison can fail: unshadowed PRT misses the shadows and is far off.
    let mesh = data("meshes/bun_zipper.ply");
    let un = p(&d, "un.pfm");
    ok(&shlight(&["render", &mesh, "--light", &data("probes/grace_probe.hdr"), "--mode", "unshadowed", "--lmax", "4", "--size", "128", "--albedo", "0.8", "--background", "black", "-o", &un]));
    let su = compare(&un, &pt, &cov)["mean_rel_error"].as_f64().unwrap();
    println!("unshadowed PRT vs direct path tracing: mean relative error {su}");
    assert!(su > 2.0 * mean && su > 0.03, "{su}");
}

#[test]
fn interreflected_prt_matches_path_tracing_with_the_same_bounces() {
    let d = tmpdir("interreflected");
    let (prt, pt, cov) = bunny_pair(&d, "interreflected", "2");
    let s = compare(&prt, &pt, &cov);
    let mean = s["mean_rel_error"].as_f64().unwrap();
    println!("interreflected PRT (2 bounces) vs path tracing (2 bounces): {s}");
    assert!(mean < 0.03, "mean relative error {mean}");
    // Without the bounces the same comparison fails: interreflection matters here.
    let mesh = data("meshes/bun_zipper.ply");
    let sh = p(&d, "sh.pfm");
    ok(&shlight(&["render", &mesh, "--light", &data("probes/grace_probe.hdr"), "--mode", "shadowed", "--lmax", "4", "--samples", "256", "--size", "128", "--albedo", "0.8", "--background", "black", "-o", &sh]));
    let ss = compare(&sh, &pt, &cov)["mean_rel_error"].as_f64().unwrap();
    println!("shadowed PRT vs path tracing with 2 bounces: mean relative error {ss}");
    assert!(ss > 0.03 && ss > 2.0 * mean, "{ss}");
}

/// Mean and standard deviation of an image's luminance.
fn image_stats(img: &Image) -> (f64, f64) {
    let l: Vec<f64> = img.data().chunks_exact(3).map(|c| 0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64).collect();
    let m = l.iter().sum::<f64>() / l.len() as f64;
    let v = l.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / l.len() as f64;
    (m, v.sqrt())
}

#[test]
fn demo_writes_a_page_of_non_constant_images() {
    let d = tmpdir("demo");
    let out = d.join("site");
    let o = shlight(&["demo", "--quick", "-o", &out.display().to_string()]);
    ok(&o);
    let err = stderr(&o);
    for stage in ["projecting", "irradiance", "PRT", "path tracing", "glossy", "reflection map"] {
        assert!(err.contains(stage), "no progress for {stage}: {err}");
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    // Every stage has its figures on the page.
    for name in ["probe_latlong", "recon_l2", "recon_l4_hanning", "recon_l8", "irr_sphere_bruteforce", "irr_sphere_sh9", "irr_bunny_error", "prt_unshadowed", "prt_shadowed", "prt_interreflected", "reference_band", "reference_full", "err_interreflected_vs_band", "glossy_prt", "shrm_sphere", "shrm_sphere_error"] {
        assert!(html.contains(&format!("src=\"img/{name}.png\"")), "{name} is not on the page");
    }
    let srcs: Vec<&str> = html.split("src=\"").skip(1).map(|s| &s[..s.find('"').unwrap()]).collect();
    assert!(srcs.len() >= 25, "{} images", srcs.len());
    for s in &srcs {
        assert!(!s.starts_with('/') && !s.contains("://"), "{s}: not a relative link");
        if s.ends_with(".svg") {
            // A plot: an SVG document with a title and labelled axes (checked in shlight-render).
            let svg = std::fs::read_to_string(out.join(s)).unwrap_or_else(|e| panic!("{s}: {e}"));
            assert!(svg.starts_with("<svg") && svg.contains("<polyline") && svg.contains("<text"), "{s}: not a plot");
            continue;
        }
        let img = read_image(&out.join(s)).unwrap_or_else(|e| panic!("{s}: {e}"));
        let (m, sd) = image_stats(&img);
        assert!(m > 1e-3 && m < 0.999, "{s}: blank (mean {m})");
        assert!(sd > 1e-3, "{s}: constant (std {sd})");
    }
    // The interactive viewer page beside the report, linked from it, with its whole scene.
    assert!(html.contains("href=\"viewer/index.html\""), "no link to the viewer");
    for f in ["index.html", "viewer.js", "worker.js", "scene.json", "scene.bin"] {
        assert!(out.join("viewer").join(f).is_file(), "viewer/{f} missing");
    }
    let scene: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("viewer/scene.json")).unwrap()).unwrap();
    assert_eq!(scene["initial"]["mode"], "interreflected");
    for part in ["transfer", "glossy", "shrm"] {
        assert!(!scene[part].is_null(), "the demo's viewer has no {part}");
    }
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["quick"], true);
    assert!(summary["timings"].as_array().unwrap().len() > 10);
    // Sanity of the numbers (loose: --quick uses few samples).
    let irr = summary["irradiance"]["sphere"]["mean_rel_error"].as_f64().unwrap();
    assert!(irr > 0.0 && irr < 0.2, "{irr}");
    let ir = summary["prt"]["interreflected_vs_reference_band"]["mean_rel_error"].as_f64().unwrap();
    let un = summary["prt"]["unshadowed_vs_reference_band"]["mean_rel_error"].as_f64().unwrap();
    assert!(ir < un, "interreflected {ir} should beat unshadowed {un}");
    for (k, v) in summary["reconstruction"].as_array().unwrap().iter().map(|r| (r["lmax"].clone(), r["rel_l2"].as_f64().unwrap())) {
        assert!(v > 0.0 && v < 1.5, "lmax {k}: {v}");
    }
    // The plots are on the page and their numbers show the trends they are drawn for.
    let plots = &summary["plots"];
    for name in ["plot_recon_error", "plot_recon_negative", "plot_irradiance_probes", "plot_prt_samples", "plot_prt_bounces", "plot_shrm_orders", "plot_bake_threads"] {
        assert!(html.contains(&format!("src=\"img/{name}.svg\"")), "{name} is not on the page");
        assert!(plots[name].is_object(), "summary.json has no plots.{name}");
    }
    let ys = |v: &serde_json::Value| v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect::<Vec<_>>();
    let none = ys(&plots["plot_recon_error"]["rel_l2"]["no window"]);
    assert!(none.last() < none.first(), "raw reconstruction error should fall with lmax: {none:?}");
    let dering = ys(&plots["plot_recon_negative"]["negative_percent"]["dering"]);
    assert!(dering.iter().all(|&v| v < 0.5), "dering leaves negative area: {dering:?}");
    let probes = plots["plot_irradiance_probes"]["probes"].as_array().unwrap();
    assert!(probes.len() >= 3, "{probes:?}");
    assert!(ys(&plots["plot_irradiance_probes"]["mean_of_peak_percent"]).iter().all(|&v| v > 0.0 && v < 5.0));
    let samples = ys(&plots["plot_prt_samples"]["rel_rms_percent"]);
    assert!(samples.last() < samples.first(), "more rays should mean less noise: {samples:?}");
    let bounces = ys(&plots["plot_prt_bounces"]["rel_rms_percent"]);
    assert!(bounces.windows(2).all(|w| w[1] < w[0]), "each bounce should shrink the truncation: {bounces:?}");
    let s8 = ys(&plots["plot_shrm_orders"]["phong:s=8"]);
    assert!(s8.last().unwrap() < &1.0 && s8.last() < s8.first(), "Phong 8 converges with order: {s8:?}");
    assert!(ys(&plots["plot_bake_threads"]["mrays_per_s"]).iter().all(|&v| v > 0.0));
}

#[test]
fn reference_is_deterministic_on_any_thread_count() {
    let d = tmpdir("determinism");
    let (mesh, light) = (data("meshes/bun_zipper_res4.ply"), data("probes/probulator_grace_latlong.hdr"));
    let run = |threads: &str, seed: &str, out: &str| {
        ok(&shlight_threads(threads, &["render", &mesh, "--light", &light, "--mode", "reference", "--spp", "8", "--bounces", "2", "--size", "48", "--seed", seed, "-o", out]));
        std::fs::read(out).unwrap()
    };
    let a = run("1", "3", &p(&d, "a.pfm"));
    let b = run("2", "3", &p(&d, "b.pfm"));
    let c = run("2", "4", &p(&d, "c.pfm"));
    assert_eq!(a, b, "different on 1 and 2 threads");
    assert_ne!(a, c, "the seed changes nothing");
}

#[test]
fn modes_agree_where_they_should() {
    let d = tmpdir("modes");
    let (mesh, light) = (data("meshes/bun_zipper_res2.ply"), data("probes/grace_probe.hdr"));
    let common = ["--size", "96", "--background", "black", "--albedo", "0.7"];
    let r = |mode: &str, extra: &[&str], out: &str| {
        let mut args = vec!["render", &mesh, "--light", &light, "--mode", mode, "-o", out];
        args.extend_from_slice(&common);
        args.extend_from_slice(extra);
        let o = shlight(&args);
        ok(&o);
        stderr(&o)
    };
    // Unshadowed PRT at lmax 2 is the 9-term irradiance, per vertex instead of per pixel.
    let (irr, un) = (p(&d, "irr.pfm"), p(&d, "un.pfm"));
    let e = r("irradiance", &["--coverage", &p(&d, "cov.png")], &irr);
    assert!(e.contains("default framing from +z"), "{e}");
    r("unshadowed", &["--lmax", "2"], &un);
    let s = compare(&un, &irr, &p(&d, "cov.png"));
    assert!(s["mean_rel_error"].as_f64().unwrap() < 0.02, "{s}");
    // A saved bake renders the same image as the bake on the fly; a mismatched mode is refused.
    let (a, b, prt) = (p(&d, "a.pfm"), p(&d, "b.pfm"), p(&d, "bunny.prt"));
    let e = r("shadowed", &["--samples", "64", "--save-prt", &prt], &a);
    assert!(e.contains("baked shadowed transfer on the fly: lmax 4, 64 rays per vertex"), "{e}");
    // The transfer fixed the albedo (and samples, bounces): given again with --prt, they are a
    // usage error; the mode defaults to the transfer's.
    let prt_common = ["--size", "96", "--background", "black"];
    let with_prt = |extra: &[&str], out: &str| {
        let mut args = vec!["render", &mesh, "--light", &light, "--prt", &prt, "-o", out];
        args.extend_from_slice(&prt_common);
        args.extend_from_slice(extra);
        shlight(&args)
    };
    let o = with_prt(&[], &b);
    ok(&o);
    assert!(stderr(&o).contains("shadowed mode"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    for (extra, want) in [
        (vec!["--albedo", "0.7"], "--albedo shapes a bake"),
        (vec!["--mode", "shadowed", "--samples", "64", "--bounces", "1"], "--samples, --bounces shape a bake"),
    ] {
        let o = with_prt(&extra, &p(&d, "never.pfm"));
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{extra:?}: {}", stderr(&o));
        assert!(!d.join("never.pfm").exists());
    }
    let o = shlight(&["render", &mesh, "--light", &light, "--mode", "interreflected", "--prt", &prt, "-o", &p(&d, "x.png")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("holds shadowed transfer") && stderr(&o).contains("bunny.prt"), "{}", stderr(&o));
    // Rotating the light on the command line equals rotating its coefficients first.
    let (c4, c4r) = (p(&d, "grace4.json"), p(&d, "grace4r.json"));
    ok(&shlight(&["project", &light, "--lmax", "4", "-o", &c4]));
    ok(&shlight(&["rotate", &c4, "--rotate", "axis-angle:0,1,0,90", "-o", &c4r]));
    let (x, y, z) = (p(&d, "x.pfm"), p(&d, "y.pfm"), p(&d, "z.pfm"));
    let shade = |l: &str, extra: &[&str], out: &str| {
        let mut args = vec!["render", &mesh, "--light", l, "--mode", "shadowed", "--prt", &prt, "-o", out];
        args.extend_from_slice(&prt_common);
        args.extend_from_slice(extra);
        ok(&shlight(&args));
    };
    shade(&c4, &["--rotate", "axis-angle:0,1,0,90"], &x);
    shade(&c4r, &[], &y);
    shade(&c4, &[], &z);
    let sxy = compare(&x, &y, "all");
    assert!(sxy["max_rel_error"].as_f64().unwrap() < 1e-3, "{sxy}");
    let sxz = compare(&x, &z, "all");
    assert!(sxz["mean_rel_error"].as_f64().unwrap() > 0.05, "rotation changed nothing: {sxz}");
    // Glossy and reference modes run and differ from diffuse.
    let (g, rf) = (p(&d, "g.pfm"), p(&d, "ref.pfm"));
    let e = r("glossy", &["--lmax", "4", "--samples", "64", "--phong", "8"], &g);
    assert!(e.contains("glossy matrices"), "{e}");
    let e = r("reference", &["--spp", "16"], &rf);
    assert!(e.contains("MIS sampling"), "{e}");
    let sm = p(&d, "shrm.pfm");
    let e = r("shrm", &["--brdf", "phong:s=8"], &sm);
    assert!(e.contains("built an SH reflection map for phong:s=8"), "{e}");
    // A rotated light in shrm mode: the map of the unrotated light looked up at (Rᵀn, Rᵀv), the
    // same for a map built here and for a --shrm file; close to a map built from the rotated
    // coefficients (the two differ only by where the grid interpolates), far from no rotation.
    let (smr, smf, smc, shf) = (p(&d, "shrm_r.pfm"), p(&d, "shrm_f.pfm"), p(&d, "shrm_c.pfm"), p(&d, "g8.shrm"));
    r("shrm", &["--brdf", "phong:s=8", "--rotate", "euler-zyz:30,60,-45"], &smr);
    ok(&shlight(&["shrm", "build", &light, "--brdf", "phong:s=8", "--epsilon", "0.02", "-o", &shf]));
    r("shrm", &["--shrm", &shf, "--rotate", "euler-zyz:30,60,-45"], &smf);
    let (c8, c8r) = (p(&d, "grace_s.json"), p(&d, "grace_sr.json"));
    ok(&shlight(&["project", &light, "--lmax", "16", "-o", &c8]));
    ok(&shlight(&["rotate", &c8, "--rotate", "euler-zyz:30,60,-45", "-o", &c8r]));
    let mut args = vec!["render", &mesh, "--light", &c8r, "--mode", "shrm", "--brdf", "phong:s=8", "-o", &smc];
    args.extend_from_slice(&common);
    ok(&shlight(&args));
    let same = compare(&smf, &smr, "nonzero");
    assert!(same["mean_rel_error"].as_f64().unwrap() < 0.01, "--shrm FILE and a built map rotate differently: {same}");
    let near = compare(&smr, &smc, "nonzero");
    assert!(near["mean_rel_error"].as_f64().unwrap() < 0.03, "rotated look-up vs map of rotated light: {near}");
    let far = compare(&sm, &smr, "nonzero");
    assert!(far["mean_rel_error"].as_f64().unwrap() > 0.05, "rotation changed nothing: {far}");
    let (gi, ri, si) = (read_image(Path::new(&g)).unwrap(), read_image(Path::new(&rf)).unwrap(), read_image(Path::new(&sm)).unwrap());
    assert!(image_stats(&gi).1 > 1e-3 && image_stats(&ri).1 > 1e-3 && image_stats(&si).1 > 1e-3);
    // The glossy PRT and the reflection map see the same light through the same lobe; PRT adds
    // self-shadowing, so it is darker on average but close.
    let (mg, ms) = (image_stats(&gi).0, image_stats(&si).0);
    println!("mean glossy PRT {mg:.4}, reflection map {ms:.4}");
    assert!(mg < ms * 1.05 && mg > 0.5 * ms, "{mg} vs {ms}");
}

#[test]
fn compare_reports_statistics_and_writes_a_heat_map() {
    let d = tmpdir("compare");
    let mut a = Image::new(40, 30).unwrap();
    let mut b = Image::new(40, 30).unwrap();
    for y in 0..30 {
        for x in 0..40 {
            if x >= 5 {
                b.set(x, y, [1.0, 1.0, 1.0]);
                a.set(x, y, if y < 15 { [1.2, 1.2, 1.2] } else { [1.0, 1.0, 1.0] });
            }
        }
    }
    let (fa, fb, heat) = (p(&d, "a.pfm"), p(&d, "b.pfm"), p(&d, "heat.png"));
    std::fs::write(&fa, shlight_maps::io::pfm::encode(&a)).unwrap();
    std::fs::write(&fb, shlight_maps::io::pfm::encode(&b)).unwrap();
    let o = shlight(&["compare", &fa, &fb, "-o", &heat]);
    ok(&o);
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["pixels"], 35 * 30);
    assert_eq!(s["ignored"], 5 * 30);
    assert!((s["mean_rel_error"].as_f64().unwrap() - 0.1).abs() < 1e-5, "{s}");
    assert!((s["max_rel_error"].as_f64().unwrap() - 0.2).abs() < 1e-5, "{s}");
    let rmse = (0.5f64 * 0.04).sqrt();
    assert!((s["rmse"].as_f64().unwrap() - rmse).abs() < 1e-5, "{s}");
    assert!((s["psnr_db"].as_f64().unwrap() - 20.0 * (1.0 / rmse).log10()).abs() < 1e-3, "{s}");
    let h = read_image(Path::new(&heat)).unwrap();
    assert!(h.width() > 40 && h.height() == 30, "the colour bar widens the image");
    // Top rows (error 20%) are brighter than the bottom rows (0) in the heat map.
    assert!(h.get(20, 5)[1] > h.get(20, 25)[1]);
    // Bad input: sizes, missing files, bad range, bad output.
    let small = p(&d, "small.pfm");
    std::fs::write(&small, shlight_maps::io::pfm::encode(&Image::new(4, 4).unwrap())).unwrap();
    let o = shlight(&["compare", &fa, &small]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("sizes differ"), "{}", stderr(&o));
    let o = shlight(&["compare", &fa, &p(&d, "missing.pfm")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("missing.pfm"), "{}", stderr(&o));
    let o = shlight(&["compare", &fa, &fb, "--range", "0", "-o", &p(&d, "h2.png")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!d.join("h2.png").exists());
}

#[test]
fn bad_input_is_refused_with_the_input_named_and_nothing_written() {
    let d = tmpdir("bad");
    let (mesh, light) = (data("meshes/bun_zipper_res4.ply"), data("probes/probulator_grace_latlong.hdr"));
    let out = p(&d, "out.png");
    let jpg = p(&d, "out.jpg");
    // Missing or unwritable files fail (1); option values that do not parse or fit are usage errors (2).
    let cases: Vec<(Vec<&str>, i32, &str)> = vec![
        (vec!["render", "nope.ply", "--light", &light, "--mode", "shadowed", "-o", &out], 1, "nope.ply"),
        (vec!["render", &mesh, "--light", "nolight.hdr", "--mode", "shadowed", "-o", &out], 1, "nolight.hdr"),
        (vec!["render", &mesh, "--light", &light, "--mode", "phong", "-o", &out], 2, "phong"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--camera", "0,0,1,0,0,0,0,1", "-o", &out], 2, "--camera"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--camera", "0,0,1,0,0,1,0,1,0,30", "-o", &out], 2, "same point"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--size", "0", "-o", &out], 2, "--size '0'"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--size", "64x0", "-o", &out], 2, "--size '64x0'"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "-o", &jpg], 1, "out.jpg"),
        (vec!["render", &mesh, "--light", &light, "--mode", "reference", "--spp", "0", "-o", &out], 2, "--spp"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--spp", "4", "-o", &out], 2, "--mode reference"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--albedo", "2", "-o", &out], 2, "--albedo"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--rotate", "axis-angle:0,0,0,30", "-o", &out], 2, "--rotate"),
        (vec!["render", &mesh, "--light", &light, "--mode", "irradiance", "--prt", "x.prt", "-o", &out], 2, "--prt"),
        (vec!["render", &mesh, "--light", &light, "-o", &out], 2, "--mode is required"),
        (vec!["render", &mesh, "--light", &light, "--mode", "reference", "--lmax", "4", "-o", &out], 2, "--light-lmax"),
        (vec!["render", &mesh, "--light", &light, "--mode", "reference", "--samples", "64", "-o", &out], 2, "--spp"),
        (vec!["render", &mesh, "--light", &light, "--mode", "irradiance", "--samples", "64", "-o", &out], 2, "--samples (rays per vertex"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shadowed", "--brdf", "phong:s=8", "-o", &out], 2, "--mode shrm"),
        (vec!["render", &mesh, "--light", &light, "--mode", "shrm", "--brdf", "nonsense", "-o", &out], 2, "--brdf"),
    ];
    for (args, code, want) in cases {
        let o = shlight(&args);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
        assert!(!Path::new(&out).exists(), "{args:?} wrote output");
    }
    // A light file that is not radiance, and a corrupt mesh.
    let irr = p(&d, "irr.json");
    ok(&shlight(&["irradiance", &light, "-o", &irr]));
    let o = shlight(&["render", &mesh, "--light", &irr, "--mode", "shadowed", "-o", &out]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("irr.json") && stderr(&o).contains("irradiance"), "{}", stderr(&o));
    let bad = p(&d, "bad.ply");
    std::fs::write(&bad, "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n").unwrap();
    let o = shlight(&["render", &bad, "--light", &light, "--mode", "shadowed", "-o", &out]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("bad.ply"), "{}", stderr(&o));
    assert!(!Path::new(&out).exists());
    let o = shlight(&["demo", "--data", &p(&d, "nodata"), "-o", &p(&d, "site")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("nodata"), "{}", stderr(&o));
    assert!(!d.join("site").exists());
}

/// The defaults `render --help` states are the ones the job uses.
#[test]
fn render_help_states_the_job_defaults() {
    // clap wraps long help: compare with the whitespace collapsed.
    let h = stdout(&shlight(&["render", "--help"])).split_whitespace().collect::<Vec<_>>().join(" ");
    let spp = format!("per pixel. Default {} ", shlight_render::job::DEFAULT_SPP);
    let phong = format!("Default {} in mode glossy", shlight_render::job::DEFAULT_PHONG);
    assert!(h.contains(&spp) && h.contains(&phong), "render --help lacks '{spp}' or '{phong}'");
}
