//! End-to-end tests of `irradiance`, `light add` and `render-sphere` through the built binary.
//! References are independent of the code under test: closed forms (uniform and hemisphere
//! light, the truncated clamped cosine), and the documented errors of real probes.
mod common;
use common::*;
use shlight_maps::io::{pfm, read_image};
use shlight_maps::Image;
use shlight_sh::rng::Rng;
use shlight_sh::{eval_basis, normalize_dir, num_coeffs};
use std::f64::consts::PI;
use std::path::Path;
use std::process::Output;

fn json_out(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&ok(o).stdout).expect("stdout is JSON")
}

fn json_file(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The files in `dir`, sorted.
fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// A lat-long map (2H×H) with radiance f(direction) in every channel, written as PFM.
fn latlong_map(path: &Path, h: usize, f: impl Fn([f64; 3]) -> f32) {
    let w = 2 * h;
    let mut data = Vec::with_capacity(3 * w * h);
    for i in 0..h {
        let p = PI * (i as f64 + 0.5) / h as f64;
        for j in 0..w {
            let a = PI * (2.0 * (j as f64 + 0.5) / w as f64 - 1.0);
            let v = f([p.sin() * a.sin(), p.cos(), -p.sin() * a.cos()]);
            data.extend([v, v, v]);
        }
    }
    std::fs::write(path, pfm::encode(&Image::from_data(w, h, data).unwrap())).unwrap();
}

/// Rows of coefficients (lmax, channels, row-major data) from a coefficient file.
fn coeffs_of(v: &serde_json::Value) -> (usize, usize, Vec<f64>) {
    let lmax = v["lmax"].as_u64().unwrap() as usize;
    let ch = v["channels"].as_u64().unwrap() as usize;
    let data: Vec<f64> = v["coefficients"].as_array().unwrap().iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap())).collect();
    assert_eq!(data.len(), num_coeffs(lmax) * ch);
    (lmax, ch, data)
}

/// Evaluate channel `k` of coefficients at `dir` (our own sum over the basis).
fn eval(c: &(usize, usize, Vec<f64>), k: usize, dir: [f64; 3]) -> f64 {
    let (lmax, ch, data) = c;
    let mut y = vec![0.0; num_coeffs(*lmax)];
    eval_basis(*lmax, dir, &mut y).unwrap();
    y.iter().enumerate().map(|(i, yi)| yi * data[i * ch + k]).sum()
}

fn random_dirs(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut r = Rng::new(seed);
    (0..n).map(|_| normalize_dir([r.next_f64() - 0.5, r.next_f64() - 0.5, r.next_f64() - 0.5]).unwrap()).collect()
}

/// Directions of the texel centres of a w×h lat-long image (row-major).
fn latlong_dirs(w: usize, h: usize) -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for i in 0..h {
        let p = PI * (i as f64 + 0.5) / h as f64;
        for j in 0..w {
            let a = PI * (2.0 * (j as f64 + 0.5) / w as f64 - 1.0);
            v.push([p.sin() * a.sin(), p.cos(), -p.sin() * a.cos()]);
        }
    }
    v
}

#[test]
fn upper_hemisphere_light() {
    // Radiance 1 for y > 0 (the equator is a row boundary of the 256×128 map). Exact irradiance:
    // E(n) = π (1 + n_y)/2, so E(+y) = π and E(−y) = 0. Its SH truncation error is zero for every
    // lmax ≥ 1 (it is linear in n_y; see docs/irradiance.md), so the SH result differs from the
    // closed form only by the map's quadrature error, as does the brute force.
    let d = tmpdir("hemi");
    let map = d.join("hemi.pfm");
    latlong_map(&map, 128, |v| if v[1] > 0.0 { 1.0 } else { 0.0 });
    let refp = d.join("ref.pfm");
    ok(&shlight(&["irradiance", s(&map), "--reference", "--size", "64x32", "-o", s(&refp)]));
    let img = read_image(&refp).unwrap();
    for (k, n) in latlong_dirs(64, 32).iter().enumerate() {
        let got = img.data()[3 * k] as f64;
        assert!((got - PI * (1.0 + n[1]) / 2.0).abs() < 5e-4, "brute force at {n:?}: {got}"); // measured 1.7e-4
    }
    for lmax in ["1", "2", "8"] {
        let irr = d.join(format!("irr{lmax}.json"));
        ok(&shlight(&["irradiance", s(&map), "--lmax", lmax, "-o", s(&irr)]));
        let v = json_file(&irr);
        assert_eq!(v["quantity"], "irradiance");
        let c = coeffs_of(&v);
        // Tolerance: the texel-centre quadrature error of the map in the projection (measured
        // 1.2e-4 to 1.7e-4 at the poles), the same order as the brute force's.
        assert!((eval(&c, 0, [0.0, 1.0, 0.0]) - PI).abs() < 5e-4, "lmax {lmax}: E(+y)");
        assert!(eval(&c, 0, [0.0, -1.0, 0.0]).abs() < 5e-4, "lmax {lmax}: E(-y)");
        for n in random_dirs(50, 3) {
            assert!((eval(&c, 1, n) - PI * (1.0 + n[1]) / 2.0).abs() < 5e-4, "lmax {lmax} at {n:?}");
        }
    }
    // lmax 0 is the mean only: π/2 everywhere (the stated error ±π/2 at the poles).
    let v = json_out(&shlight(&["irradiance", s(&map), "--lmax", "0"]));
    assert!((eval(&coeffs_of(&v), 0, [0.0, 1.0, 0.0]) - PI / 2.0).abs() < 1e-4);
}

#[test]
fn uniform_light_gives_pi_for_every_lmax() {
    let d = tmpdir("uniform");
    let map = d.join("one.pfm");
    latlong_map(&map, 128, |_| 1.0);
    // Tolerance: the texel-centre quadrature error of a 256×128 map (band 2 picks up ~1e-5).
    for lmax in 0..=8 {
        let v = json_out(&shlight(&["irradiance", s(&map), "--lmax", &lmax.to_string()]));
        let c = coeffs_of(&v);
        for n in random_dirs(20, lmax as u64) {
            for k in 0..3 {
                assert!((eval(&c, k, n) - PI).abs() < 1e-4, "lmax {lmax}: {}", eval(&c, k, n));
            }
        }
    }
    let v = json_out(&shlight(&["irradiance", s(&map), "--compare", "--json", "--size", "32x16"]));
    for e in v["errors"].as_array().unwrap() {
        assert!(e["max"].as_f64().unwrap() < 2e-4, "{e}");
    }
}

#[test]
fn quadratic_form_equals_the_sh_sum() {
    let d = tmpdir("quad");
    let env = d.join("env.json");
    ok(&shlight(&["light", "add", "--lmax", "4", "--directional", "0.3,0.9,-0.2,3,2,1", "--cone=-1,0.2,0.4,10,30,0.5,0.7,0.9",
        "--hemisphere", "0.2,0.3,0.5,0.1,0.05,0.02", "-o", s(&env)]));
    let v = json_out(&shlight(&["irradiance", s(&env)]));
    assert_eq!(v["lmax"], 2);
    let c = coeffs_of(&v);
    let ms = v["quadratic_form"]["matrices"].as_array().unwrap();
    assert_eq!(ms.len(), 3);
    for n in random_dirs(1000, 9) {
        let nn = [n[0], n[1], n[2], 1.0];
        for (k, m) in ms.iter().enumerate() {
            let mut q = 0.0;
            for i in 0..4 {
                for j in 0..4 {
                    q += nn[i] * m[i][j].as_f64().unwrap() * nn[j];
                }
            }
            assert!((q - eval(&c, k, n)).abs() < 1e-6, "channel {k} at {n:?}");
        }
    }
}

/// The documented 9-term errors of two real probes (docs/irradiance.md, 128×64 lat-long grid of
/// normals): Grace Cathedral and the Eucalyptus Grove, the probes of R&H 2001.
#[test]
fn nine_terms_within_documented_error_on_real_probes() {
    let probes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes");
    // (file, documented mean relative error, documented mean error / peak irradiance)
    for (file, mean, mean_peak) in [("grace_probe.hdr", 0.0577, 0.0150), ("rnl_probe.hdr", 0.0301, 0.0071)] {
        let p = probes.join(file);
        let v = json_out(&shlight(&["irradiance", s(&p), "--compare", "--json"]));
        let errs = v["errors"].as_array().unwrap();
        let e2 = errs.iter().find(|e| e["lmax"] == 2).unwrap();
        let (m, mp) = (e2["mean"].as_f64().unwrap(), e2["mean_vs_peak"].as_f64().unwrap());
        // Within the documented value (rounded to 0.01%), and not suspiciously better.
        assert!(m <= mean + 1e-4 && m > 0.8 * mean, "{file}: mean relative error {m}");
        assert!(mp <= mean_peak + 1e-4 && mp > 0.8 * mean_peak, "{file}: mean error / peak {mp}");
        // More bands, less error.
        let means: Vec<f64> = errs.iter().map(|e| e["mean"].as_f64().unwrap()).collect();
        assert!(means.windows(2).all(|w| w[1] < w[0]), "{file}: {means:?}");
        // The irradiance is carried by bands 0..2 (R&H's observation): > 99.5% of its energy.
        let irr2: f64 = v["band_energy"].as_array().unwrap().iter().filter(|b| b["l"].as_u64().unwrap() <= 2)
            .map(|b| b["irradiance_fraction"].as_f64().unwrap()).sum();
        assert!(irr2 > 0.995, "{file}: {irr2}");
    }
}

#[test]
fn irradiance_map_output() {
    let d = tmpdir("map");
    let env = d.join("env.json");
    ok(&shlight(&["light", "add", "--lmax", "3", "--directional", "0,1,0,2,1,0.5", "-o", s(&env)]));
    let out = d.join("irr.pfm");
    ok(&shlight(&["irradiance", s(&env), "--to", "latlong", "--size", "32x16", "-o", s(&out)]));
    let img = read_image(&out).unwrap();
    assert_eq!((img.width(), img.height()), (32, 16));
    // A directional light along +y at lmax 2: E = E⊥ (1/4 + t/2 + 5(3t²−1)/32), t = n_y.
    for (k, n) in latlong_dirs(32, 16).iter().enumerate() {
        let t = n[1];
        let want = 2.0 * (0.25 + 0.5 * t + 5.0 * (3.0 * t * t - 1.0) / 32.0);
        assert!((img.data()[3 * k] as f64 - want).abs() < 1e-5, "{n:?}");
    }
}

#[test]
fn analytic_lights() {
    let d = tmpdir("lights");
    // Directional: irradiance at lmax 2 is the truncated clamped cosine.
    let dir = normalize_dir([0.5, -0.3, 0.8]).unwrap();
    let l = d.join("dir.json");
    ok(&shlight(&["light", "add", "--lmax", "2", "--directional", &format!("{},{},{},4", dir[0], dir[1], dir[2]), "-o", s(&l)]));
    let c = coeffs_of(&json_out(&shlight(&["irradiance", s(&l)])));
    for n in random_dirs(100, 4) {
        let t = n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2];
        let want = 4.0 * (0.25 + 0.5 * t + 5.0 * (3.0 * t * t - 1.0) / 32.0);
        assert!((eval(&c, 2, n) - want).abs() < 1e-9);
    }
    // A small sphere of radiance E⊥/Ω tends to the directional light (Ω its solid angle).
    let (dist, r) = (10.0f64, 0.01f64);
    let omega = 2.0 * PI * (1.0 - (1.0 - (r / dist).powi(2)).sqrt());
    let sph = json_out(&shlight(&["light", "add", "--lmax", "6", "--sphere",
        &format!("{},{},{},{r},{}", dir[0] * dist, dir[1] * dist, dir[2] * dist, 4.0 / omega)]));
    let dl = json_out(&shlight(&["light", "add", "--lmax", "6", "--directional", &format!("{},{},{},4", dir[0], dir[1], dir[2])]));
    let (cs, cd) = (coeffs_of(&sph), coeffs_of(&dl));
    for (a, b) in cs.2.iter().zip(&cd.2) {
        assert!((a - b).abs() < 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
    }
    // Hemisphere (sky 1, ground 0.25 about +y): irradiance π·ground + π(sky − ground)(1 + n_y)/2.
    let h = d.join("hemi.json");
    ok(&shlight(&["light", "add", "--lmax", "4", "--channels", "1", "--hemisphere", "1,0.25", "-o", s(&h)]));
    let c = coeffs_of(&json_out(&shlight(&["irradiance", s(&h), "--lmax", "4"])));
    for n in random_dirs(100, 5) {
        let want = PI * 0.25 + PI * 0.75 * (1.0 + n[1]) / 2.0;
        assert!((eval(&c, 0, n) - want).abs() < 1e-9);
    }
    // Soft cone: total power ∫L dω = 2√π c00 = 2π L (1 − (cos θi + cos θo)/2).
    let cone = coeffs_of(&json_out(&shlight(&["light", "add", "--lmax", "8", "--channels", "1", "--cone", "0,0,1,20,50,3"])));
    let want = 2.0 * PI * 3.0 * (1.0 - 0.5 * (20f64.to_radians().cos() + 50f64.to_radians().cos()));
    assert!((2.0 * PI.sqrt() * cone.2[0] - want).abs() < 1e-9);
    // Added to an existing file: the sum, and the record of what was added.
    let both = d.join("both.json");
    ok(&shlight(&["light", "add", s(&l), "--hemisphere", "1,0.25", "-o", s(&both)]));
    let v = json_file(&both);
    assert_eq!(v["lights_added"].as_array().unwrap().len(), 2);
    let (cb, cl) = (coeffs_of(&v), coeffs_of(&json_file(&l)));
    let hemi = coeffs_of(&json_out(&shlight(&["light", "add", "--lmax", "2", "--hemisphere", "1,0.25"])));
    for i in 0..cb.2.len() {
        assert!((cb.2[i] - cl.2[i] - hemi.2[i]).abs() < 1e-12);
    }
}

#[test]
fn render_sphere_figures() {
    let d = tmpdir("render");
    let map = d.join("env.pfm");
    latlong_map(&map, 32, |v| 1.0 + v[1].max(0.0) as f32);
    let figs = d.join("figs");
    std::fs::create_dir_all(&figs).unwrap();
    ok(&shlight(&["render-sphere", s(&map), "--all", s(&figs), "--size", "33", "--all-format", "pfm"]));
    assert_eq!(
        files(&figs),
        ["diff-l2-x10.pfm", "diffuse-reference.pfm", "diffuse-sh-l2.pfm", "mirror-l2-hanning.pfm", "mirror-l2.pfm", "mirror-l4-hanning.pfm", "mirror-l4.pfm", "mirror-map.pfm"]
    );
    // Diffuse reference at the centre pixel of the 33×33 image, whose normal is exactly +z (toward
    // the camera). For L = 1 + max(y, 0): E(+z) = π + ∫_{y>0, z>0} y z dω = π + 2/3, and B = E/π.
    let r = read_image(&figs.join("diffuse-reference.pfm")).unwrap();
    let centre = r.get(16, 16)[0] as f64;
    assert!((centre - (1.0 + 2.0 / 3.0 / PI)).abs() < 2e-3, "{centre}");
    assert_eq!(r.get(0, 0), [0.0; 3]); // background black
    // The difference image is |SH − reference| · 10.
    let sh = read_image(&figs.join("diffuse-sh-l2.pfm")).unwrap();
    let diff = read_image(&figs.join("diff-l2-x10.pfm")).unwrap();
    for k in 0..sh.data().len() {
        assert!((diff.data()[k] - 10.0 * (sh.data()[k] - r.data()[k]).abs()).abs() < 1e-4);
    }
    // One figure from coefficients: a uniform light makes a uniform mirror and diffuse sphere.
    let env = d.join("one.json");
    ok(&shlight(&["light", "add", "--lmax", "4", "--hemisphere", "1,1", "-o", s(&env)]));
    let m = d.join("m.pfm");
    ok(&shlight(&["render-sphere", s(&env), "--what", "mirror", "--lmax", "4", "--size", "16", "-o", s(&m)]));
    let img = read_image(&m).unwrap();
    assert!((img.get(8, 8)[1] - 1.0).abs() < 1e-5 && img.get(0, 0) == [0.0; 3]);
    let png = d.join("diffuse.png");
    ok(&shlight(&["render-sphere", s(&env), "--what", "diffuse-sh", "--size", "16", "-o", s(&png)]));
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    // Brute force needs a map.
    let bad = d.join("bad.png");
    let o = shlight(&["render-sphere", s(&env), "--what", "diffuse-reference", "-o", s(&bad)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("one.json"), "{}", stderr(&o));
    assert!(!bad.exists());
}

#[test]
fn bad_input_is_reported_and_writes_nothing() {
    let d = tmpdir("bad");
    let corrupt = d.join("corrupt.hdr");
    std::fs::write(&corrupt, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\nshort").unwrap();
    let irr = d.join("irr.json");
    std::fs::write(&irr, r#"{"lmax":0,"channels":1,"quantity":"irradiance","coefficients":[[1]]}"#).unwrap();
    let map = d.join("ok.pfm");
    latlong_map(&map, 8, |_| 1.0);
    let out = d.join("out.json");
    let outimg = d.join("out.exr");
    // Bad files fail (1); option values that do not parse or fit are usage errors (2).
    let cases: Vec<(Vec<&str>, &str, i32)> = vec![
        (vec!["irradiance", s(&corrupt), "-o", s(&out)], "corrupt.hdr", 1),
        (vec!["irradiance", "/nonexistent/probe.hdr", "-o", s(&out)], "probe.hdr", 1),
        (vec!["irradiance", s(&irr), "-o", s(&out)], "irr.json", 1),
        (vec!["irradiance", s(&irr), "--compare"], "irr.json", 1),
        (vec!["irradiance", s(&map), "--layout", "nonsense", "-o", s(&out)], "nonsense", 2),
        (vec!["irradiance", s(&map), "--reference", "--size", "7x3x", "-o", s(&outimg)], "size", 2),
        (vec!["irradiance", s(&map), "--reference", "--size", "16x8", "-o", s(&out)], "out.json", 1),
        (vec!["irradiance", s(&map), "--to", "vcross", "--size", "10x10", "-o", s(&outimg)], "vcross", 2),
        (vec!["light", "add", s(&irr), "--directional", "0,1,0,1", "-o", s(&out)], "irr.json", 1),
        (vec!["light", "add", "--lmax", "2", "--directional", "0,0,0,1", "-o", s(&out)], "directional", 2),
        (vec!["light", "add", "--lmax", "2", "--sphere", "0,1,0,2,1", "-o", s(&out)], "contains the origin", 2),
        (vec!["light", "add", "--lmax", "2", "--directional", "0,1,0,1,2", "-o", s(&out)], "colour", 2),
        (vec!["light", "add", "--lmax", "2", "-o", s(&out)], "no lights", 2),
        (vec!["render-sphere", s(&map), "--what", "sideways", "-o", s(&outimg)], "sideways", 2),
        (vec!["render-sphere", s(&corrupt), "--what", "mirror", "-o", s(&outimg)], "corrupt.hdr", 1),
    ];
    for (args, needle, code) in cases {
        let o = shlight(&args);
        assert_eq!(o.status.code(), Some(code), "{args:?} should fail with {code}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: '{}' does not mention {needle}", stderr(&o));
        assert_eq!(files(&d), ["corrupt.hdr", "irr.json", "ok.pfm"], "{args:?} left files behind");
    }
}

/// `--map … -o x.png` takes the image options (exposure, tone map) of `reconstruct`: the PNG,
/// read back (sRGB decoded), is the linear map times 2^exposure, clamped, to 8-bit precision (exposure −4 keeps the peak, ≈ 8.5, below 1); at
/// exposure 0 a bright map gets a note with the exposure that fits; the options without an image
/// output are a usage error.
#[test]
fn irradiance_png_takes_exposure_and_tone_map() {
    let d = tmpdir("irr-png");
    let env = d.join("env.json");
    ok(&shlight(&["light", "add", "--lmax", "2", "--directional", "0,1,0,8,6,4", "-o", s(&env)]));
    let (pfm_out, png) = (d.join("irr.pfm"), d.join("irr.png"));
    ok(&shlight(&["irradiance", s(&env), "--to", "latlong", "--size", "32x16", "-o", s(&pfm_out)]));
    let o = ok(&shlight(&["irradiance", s(&env), "--to", "latlong", "--size", "32x16", "--exposure", "-4", "-o", s(&png)])).clone();
    assert!(stderr(&o).contains("wrote") && !stderr(&o).contains("clip"), "{}", stderr(&o));
    let (lin, img) = (read_image(&pfm_out).unwrap(), read_image(&png).unwrap());
    let mut worst = 0.0f32;
    for (a, b) in lin.data().iter().zip(img.data()) {
        let want = (a * 0.0625).clamp(0.0, 1.0);
        worst = worst.max((want - b).abs() / want.max(0.05));
    }
    assert!(worst < 0.03, "PNG vs linear map × 2^-4: worst relative difference {worst}");
    // At exposure 0 most of it clips: the note names the exposure that maps the peak to 1.
    let peak = lin.data().iter().cloned().fold(0.0f32, f32::max);
    let o = ok(&shlight(&["irradiance", s(&env), "--to", "latlong", "--size", "32x16", "-o", s(&png)])).clone();
    let want = format!("--exposure {:.2}", -(peak as f64).log2());
    assert!(stderr(&o).contains("clip to white") && stderr(&o).contains(&want), "{} (want {want})", stderr(&o));
    let o = shlight(&["irradiance", s(&env), "--exposure", "-3"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}
