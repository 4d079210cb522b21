//! End-to-end tests of `shlight shrm` through the built binary: build (from coefficients and
//! from a map, frequency space and brute force), eval, render-sphere, export-cubemaps, and the
//! bad inputs (each a clear error naming the input, a non-zero exit and nothing written).
mod common;
use common::{shlight, stderr, tmpdir};
use std::path::{Path, PathBuf};
use std::process::Output;

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A radiance coefficient file: constant radiance `c` plus a little of band 1 and 2.
fn coeffs_file(dir: &Path, name: &str, c: f64, extra: f64) -> PathBuf {
    let y00 = 2.0 * std::f64::consts::PI.sqrt();
    let mut rows = vec![format!("[{}, {}, {}]", c * y00, c * y00, c * y00)];
    for i in 1..9 {
        let v = extra * (i as f64 * 0.7).sin();
        rows.push(format!("[{v}, {}, {}]", 0.5 * v, -v));
    }
    let text = format!(
        "{{\"format\": \"shlight-coeffs\", \"version\": 1, \"lmax\": 2, \"channels\": 3, \"quantity\": \"radiance\",\n \"coefficients\": [{}]}}\n",
        rows.join(", ")
    );
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A small lat-long PFM map: a bright patch toward +y on a dim background.
fn pfm_map(dir: &Path) -> PathBuf {
    let (w, h) = (32usize, 16usize);
    let mut bytes = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
    // PFM rows go bottom to top.
    for i in (0..h).rev() {
        for j in 0..w {
            let v: f32 = if i < 4 && (8..16).contains(&j) { 5.0 } else { 0.2 + 0.01 * j as f32 };
            for c in 0..3 {
                bytes.extend((v * [1.0, 0.8, 0.6][c]).to_le_bytes());
            }
        }
    }
    let p = dir.join("env.pfm");
    std::fs::write(&p, bytes).unwrap();
    p
}

fn eval_values(o: &Output) -> Vec<Vec<f64>> {
    assert!(o.status.success(), "{}", stderr(o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    v["values"].as_array().unwrap().iter().map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()).collect()
}

#[test]
fn build_eval_and_energy_conservation_from_coefficients() {
    let d = tmpdir("shrm-coeffs");
    let c = coeffs_file(&d, "const.json", 0.75, 0.0);
    let out = d.join("p.shrm");
    let o = shlight(&["shrm", "build", s(&c), "--brdf", "phong:s=8", "--lmax", "6", "--grid", "12", "-o", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("P_L = 6 (given)") && stderr(&o).contains("P_B = 0 (chosen)"), "{}", stderr(&o));
    // Constant light 0.75 through normalized Phong: 0.75 everywhere.
    let o = shlight(&["shrm", "eval", s(&out), "--normal", "0,0,1", "--view", "0.3,0.2,1", "--normal=-1,0.2,0", "--view=-1,0,0.4"]);
    for row in eval_values(&o) {
        for v in row {
            assert!((v - 0.75).abs() < 1e-5, "{v}");
        }
    }
    // Automatic orders are printed.
    let c2 = coeffs_file(&d, "var.json", 0.5, 0.3);
    let out2 = d.join("g.shrm");
    let o = shlight(&["shrm", "build", s(&c2), "--brdf", "ggx:alpha=0.4,f0=0.04", "--epsilon", "0.1", "-o", s(&out2)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("(chosen)") && e.contains("estimated relative RMS error"), "{e}");
    // --rotate turns the lighting: rebuilding with R and looking up (N, V) equals looking up
    // (Rᵀ N, Rᵀ V) in the unrotated map (R = 90° about +y: (x, y, z) → (z, y, −x)).
    let r1 = d.join("r1.shrm");
    let r0 = d.join("r0.shrm");
    let common = ["--brdf", "ggx:alpha=0.4", "--lmax", "6", "--view-lmax", "2", "--size", "64"];
    let o = shlight(&[&["shrm", "build", s(&c2)][..], &common[..], &["--rotate", "axis-angle:0,1,0,90", "-o", s(&r1)][..]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let o = shlight(&[&["shrm", "build", s(&c2)][..], &common[..], &["-o", s(&r0)][..]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let a = eval_values(&shlight(&["shrm", "eval", s(&r1), "--normal", "0.6,0,0.8", "--view", "0,0,1"]));
    // Rᵀ (0.6, 0, 0.8) = (−0.8, 0, 0.6); Rᵀ (0, 0, 1) = (−1, 0, 0).
    let b = eval_values(&shlight(&["shrm", "eval", s(&r0), "--normal=-0.8,0,0.6", "--view=-1,0,0"]));
    for (x, y) in a[0].iter().zip(&b[0]) {
        assert!((x - y).abs() < 2e-3 * y.abs().max(0.05), "rotated rebuild {x} vs rotated look-up {y}");
    }
    let o = shlight(&["shrm", "build", s(&c2), "--brdf", "lambert", "--rotate", "axis-angle:0,0,0,90", "-o", s(&d.join("bad.shrm"))]);
    assert!(!o.status.success() && stderr(&o).contains("--rotate"), "{}", stderr(&o));
    assert_eq!(files(&d), ["const.json", "g.shrm", "p.shrm", "r0.shrm", "r1.shrm", "var.json"]);
}

#[test]
fn map_build_matches_brute_force_and_reference_maps() {
    let d = tmpdir("shrm-map");
    let m = pfm_map(&d);
    let a = d.join("a.shrm");
    let b = d.join("b.shrm");
    let o = shlight(&["shrm", "build", s(&m), "--brdf", "phong:s=4", "--lmax", "12", "--grid", "24", "-o", s(&a)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = shlight(&["shrm", "build", s(&m), "--brdf", "phong:s=4", "--lmax", "12", "--grid", "24", "--reference", "-o", s(&b)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("brute-force angular prefiltering"));
    let args = ["--normal", "0,1,0", "--view", "0,1,0.2", "--normal", "0.5,0.5,0.7", "--view", "0,0,1"];
    let mut cmd = vec!["shrm", "eval", s(&a), "--brute-force", s(&m)];
    cmd.extend(args);
    let o = shlight(&cmd);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for r in v["relative_difference"].as_array().unwrap() {
        assert!(r.as_f64().unwrap() < 0.03, "SHRM vs brute force: {r}");
    }
    let va = eval_values(&shlight(&[&["shrm", "eval", s(&a)][..], &args[..]].concat()));
    let vb = eval_values(&shlight(&[&["shrm", "eval", s(&b)][..], &args[..]].concat()));
    for (x, y) in va.iter().zip(&vb) {
        for (p, q) in x.iter().zip(y) {
            assert!((p - q).abs() < 0.03 * q.abs().max(0.1), "frequency space {p} vs angular prefiltering {q}");
        }
    }
}

#[test]
fn a_default_build_times_every_step_and_meets_brute_force_on_the_map_as_given() {
    let d = tmpdir("shrm-default");
    let m = pfm_map(&d);
    let a = d.join("p32.shrm");
    let o = shlight(&["shrm", "build", s(&m), "--brdf", "phong:s=32", "-o", s(&a)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("estimated per direction for this lighting: mean relative error"), "{e}");
    // The last line lists every step, the projection to the chosen order included, and their
    // total: the printed steps add up to the printed total (to the printed rounding).
    let last = e.lines().last().unwrap();
    let body = last.strip_prefix("shrm: frequency-space build: ").unwrap_or_else(|| panic!("{last}"));
    let (parts, total) = body.split_once("; total ").unwrap();
    let secs = |t: &str| t.trim().trim_end_matches(" s").rsplit(' ').next().unwrap().parse::<f64>().unwrap();
    let names: Vec<&str> = parts.split(", ").map(|p| p.rsplitn(3, ' ').nth(2).unwrap()).collect();
    assert_eq!(names[0], "read");
    assert!(names[1].starts_with("projection (l ≤ "), "{names:?}");
    assert_eq!(&names[2..], ["order choice", "BRDF coefficients", "maps", "write"]);
    let sum: f64 = parts.split(", ").map(secs).sum();
    assert!((sum - secs(total)).abs() <= 0.0005 * (names.len() + 1) as f64, "{last}");
    // The reference of render-sphere is the map as given (no --env-size), as eval --brute-force.
    let png = d.join("panel.png");
    let o = shlight(&["shrm", "render-sphere", s(&a), "--map", s(&m), "--what", "panel", "--size", "24", "--stats", "-o", s(&png)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("brute force over 512 texels"), "{}", stderr(&o));
    let st: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(st["relative_rms"].as_f64().unwrap() < 0.01 && st["max_difference_over_peak"].as_f64().unwrap() < 0.01, "{st}");
    // Never negative, even facing away from the bright patch.
    let o = shlight(&["shrm", "eval", s(&a), "--normal", "0,-1,0", "--view", "0,-1,0", "--normal", "1,0,0", "--view", "1,0,0", "--brute-force", s(&m)]);
    for row in eval_values(&o) {
        assert!(row.iter().all(|v| *v >= 0.0), "{row:?}");
    }
}

#[test]
fn render_sphere_and_export() {
    let d = tmpdir("shrm-render");
    let m = pfm_map(&d);
    let a = d.join("g.shrm");
    let o = shlight(&["shrm", "build", s(&m), "--brdf", "ggx:alpha=0.5", "--lmax", "8", "--view-lmax", "2", "--grid", "16", "-o", s(&a)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let png = d.join("panel.png");
    let o = shlight(&["shrm", "render-sphere", s(&a), "--map", s(&m), "--what", "panel", "--size", "24", "--env-size", "16", "--stats", "-o", s(&png)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let st: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(st["relative_rms"].as_f64().unwrap() < 0.3, "{st}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // A mesh instead of the sphere: an octahedron written here.
    let obj = d.join("octa.obj");
    std::fs::write(&obj, "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
        f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n").unwrap();
    let mesh_png = d.join("mesh.png");
    let ph = d.join("p.shrm");
    let o = shlight(&["shrm", "build", s(&m), "--brdf", "phong:s=4", "--lmax", "12", "--grid", "24", "-o", s(&ph)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = shlight(&["shrm", "render-sphere", s(&ph), "--mesh", s(&obj), "--map", s(&m), "--what", "diff", "--size", "16", "--env-size", "16", "--stats", "-o", s(&mesh_png)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let st: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(st["pixels"].as_u64().unwrap() > 20 && st["relative_rms"].as_f64().unwrap() < 0.05, "{st}");
    let o = shlight(&["shrm", "render-sphere", s(&a), "--mesh", s(&d.join("none.obj")), "-o", s(&d.join("no.png"))]);
    assert!(!o.status.success() && stderr(&o).contains("none.obj"), "{}", stderr(&o));
    assert!(!d.join("no.png").exists());
    let pat = d.join("c_{coef}_{face}.pfm");
    let o = shlight(&["shrm", "export-cubemaps", s(&a), "--size", "4", "-o", s(&pat)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let n = files(&d).iter().filter(|f| f.starts_with("c_p")).count();
    assert_eq!(n, 9 * 6, "{:?}", files(&d));
    assert!(d.join("c_p2q-1_nz.pfm").exists());
}

#[test]
fn bad_inputs_fail_cleanly_and_write_nothing() {
    let d = tmpdir("shrm-bad");
    let c = coeffs_file(&d, "l.json", 0.5, 0.1);
    let out = d.join("o.shrm");
    let bad_table = d.join("bad_table.txt");
    std::fs::write(&bad_table, "shlight-brdf-table 1\ntheta_i 2\ntheta_o 2\ndphi 2\nchannels 1\ndata\n1 2 3\n").unwrap();
    let table_spec = format!("table:file={}", bad_table.display());
    for (brdf, want) in [
        ("velvet:s=3", "unknown BRDF 'velvet'"),
        ("ggx:alpha=0", "alpha=0 must be > 0"),
        ("beckmann:alpha=-1", "must be > 0"),
        ("phong:s=-2", "s=-2 must be >= 0"),
        (table_spec.as_str(), "expected 8 values"),
    ] {
        let o = shlight(&["shrm", "build", s(&c), "--brdf", brdf, "-o", s(&out)]);
        assert!(!o.status.success(), "{brdf} should fail");
        let e = stderr(&o);
        assert!(e.contains(want) && e.contains(brdf), "{brdf}: {e}");
        if brdf.starts_with("table") {
            assert!(e.contains("bad_table.txt"), "names the file: {e}");
        }
    }
    // Orders out of range, a missing input, an output that is not .shrm.
    for (args, want) in [
        (vec!["--brdf", "phong:s=8", "--view-lmax", "40"], "out of range"),
        (vec!["--brdf", "phong:s=8", "--grid", "1"], "--grid 1"),
        (vec!["--brdf", "phong:s=8", "--epsilon", "2"], "--epsilon"),
    ] {
        let mut cmd = vec!["shrm", "build", s(&c)];
        cmd.extend(args);
        cmd.extend(["-o", s(&out)]);
        let o = shlight(&cmd);
        assert!(!o.status.success());
        assert!(stderr(&o).contains(want), "{want}: {}", stderr(&o));
    }
    let o = shlight(&["shrm", "build", s(&d.join("missing.hdr")), "--brdf", "lambert", "-o", s(&out)]);
    assert!(!o.status.success() && stderr(&o).contains("missing.hdr"), "{}", stderr(&o));
    let o = shlight(&["shrm", "build", s(&c), "--brdf", "lambert", "-o", s(&d.join("x.png"))]);
    assert!(!o.status.success() && stderr(&o).contains(".shrm"), "{}", stderr(&o));
    // A truncated .shrm.
    let good = d.join("good.shrm");
    let o = shlight(&["shrm", "build", s(&c), "--brdf", "ggx:alpha=0.5", "--lmax", "4", "--view-lmax", "1", "--grid", "6", "-o", s(&good)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(&good).unwrap();
    let cut = d.join("cut.shrm");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let png = d.join("s.png");
    for cmd in [
        vec!["shrm", "eval", s(&cut), "--normal", "0,0,1", "--view", "0,0,1"],
        vec!["shrm", "render-sphere", s(&cut), "-o", s(&png)],
        vec!["shrm", "export-cubemaps", s(&cut), "-o", "x_{coef}_{face}.exr"],
    ] {
        let o = shlight(&cmd);
        assert!(!o.status.success());
        let e = stderr(&o);
        assert!(e.contains("cut.shrm") && e.contains("truncated"), "{e}");
    }
    // A zero direction.
    let o = shlight(&["shrm", "eval", s(&good), "--normal", "0,0,0", "--view", "0,0,1"]);
    assert!(!o.status.success() && stderr(&o).contains("--normal"), "{}", stderr(&o));
    assert_eq!(files(&d), ["bad_table.txt", "cut.shrm", "good.shrm", "l.json"]);
}

#[test]
fn tabulated_brdf_file_builds() {
    let d = tmpdir("shrm-table");
    // A small example table (constant 1/π: Lambertian with albedo 1), written here.
    let mut text = String::from("shlight-brdf-table 1\n# Lambertian, albedo 1\ntheta_i 3\ntheta_o 3\ndphi 2\nchannels 1\ndata\n");
    for _ in 0..18 {
        text.push_str(&format!("{} ", 1.0 / std::f64::consts::PI));
    }
    text.push('\n');
    let t = d.join("lambert_table.txt");
    std::fs::write(&t, text).unwrap();
    let c = coeffs_file(&d, "l.json", 1.0, 0.0);
    let out = d.join("t.shrm");
    let spec = format!("table:file={},frame=normal", t.display());
    let o = shlight(&["shrm", "build", s(&c), "--brdf", &spec, "--lmax", "4", "--view-lmax", "2", "--grid", "8", "-o", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Uniform radiance 1 on a Lambertian surface: exit radiance 1 for any view above the horizon.
    let v = eval_values(&shlight(&["shrm", "eval", s(&out), "--normal", "0,1,0", "--view", "0.2,1,0.3"]));
    assert!((v[0][0] - 1.0).abs() < 0.02, "{v:?}");
}
