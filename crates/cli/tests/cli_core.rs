//! End-to-end tests of the core commands (`basis`, `rotate`) through the built binary.
mod common;
use common::*;
use std::path::Path;

/// No file other than `keep` exists in `dir` (no partial or temporary outputs).
fn only_files(dir: &Path, keep: &[&str]) {
    for e in std::fs::read_dir(dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(keep.contains(&name.as_str()), "unexpected file {name} in {}", dir.display());
    }
}

#[test]
fn basis_values_and_normalization() {
    let v = json(&shlight(&["basis", "--lmax", "1", "--dir", "0,2,0", "--dir=-1,0,0"]));
    assert_eq!(v["lmax"], 1);
    let rows = v["values"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    let c = 0.488_602_511_902_92;
    let r0: Vec<f64> = rows[0].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((r0[0] - 0.282_094_791_773_878).abs() < 1e-12);
    assert!((r0[1] - c).abs() < 1e-12 && r0[2].abs() < 1e-15 && r0[3].abs() < 1e-15);
    let r1 = rows[1].as_array().unwrap();
    assert!((r1[3].as_f64().unwrap() + c).abs() < 1e-12);
}

#[test]
fn basis_dirs_file_and_output_file() {
    let d = tmpdir("dirsfile");
    let dirs = d.join("dirs.txt");
    std::fs::write(&dirs, "# comment\n0 0 1\n\n1, 1, 0\n").unwrap();
    let out = d.join("out.json");
    let o = shlight(&["basis", "--lmax", "3", "--dirs", dirs.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["values"].as_array().unwrap().len(), 2);
    assert_eq!(v["values"][0].as_array().unwrap().len(), 16);
    only_files(&d, &["dirs.txt", "out.json"]);
}

#[test]
fn basis_bad_input() {
    let d = tmpdir("basisbad");
    let out = d.join("out.json");
    let o = out.to_str().unwrap();
    // Option values that do not parse are usage errors (2); a missing file is a failure (1).
    for (args, want, code) in [
        (vec!["basis", "--lmax", "1", "--dir", "0,0,0", "-o", o], "cannot be normalized", 2),
        (vec!["basis", "--lmax", "1", "--dir", "nan,0,1", "-o", o], "not", 2),
        (vec!["basis", "--lmax", "1", "--dir", "1,2", "-o", o], "needs 3", 2),
        (vec!["basis", "--lmax", "100000", "--dir", "0,0,1", "-o", o], "out of range", 2),
        (vec!["basis", "--lmax", "1", "-o", o], "no directions", 2),
        (vec!["basis", "--lmax", "1", "--dirs", "/nonexistent/dirs.txt", "-o", o], "/nonexistent/dirs.txt", 1),
    ] {
        let r = shlight(&args);
        assert_eq!(r.status.code(), Some(code), "{args:?}");
        assert!(stderr(&r).contains(want), "{args:?}: {}", stderr(&r));
    }
    let bad = d.join("bad.txt");
    std::fs::write(&bad, "0 0 1\n0 0\n").unwrap();
    let r = shlight(&["basis", "--lmax", "1", "--dirs", bad.to_str().unwrap(), "-o", o]);
    assert_eq!(r.status.code(), Some(1));
    assert!(stderr(&r).contains("bad.txt:2"), "{}", stderr(&r));
    // Usage errors exit 2.
    assert_eq!(shlight(&["basis", "--bogus"]).status.code(), Some(2));
    assert_eq!(shlight(&["frobnicate"]).status.code(), Some(2));
    only_files(&d, &["bad.txt"]);
}

fn write_coeffs(path: &Path, lmax: usize, channels: usize, rows: &[Vec<f64>]) {
    let v = serde_json::json!({"lmax": lmax, "channels": channels, "coefficients": rows});
    std::fs::write(path, v.to_string()).unwrap();
}

fn coeff_rows(v: &serde_json::Value) -> Vec<Vec<f64>> {
    v["coefficients"].as_array().unwrap().iter().map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()).collect()
}

#[test]
fn rotate_moves_a_light_and_all_spellings_agree() {
    let d = tmpdir("rotate");
    let input = d.join("in.json");
    // A band-1 function pointing along +z: f(s) = z (times the basis constant).
    write_coeffs(&input, 1, 1, &[vec![0.0], vec![0.0], vec![1.0], vec![0.0]]);
    let i = input.to_str().unwrap();
    // 90° about +y takes +z to +x.
    let a = coeff_rows(&json(&shlight(&["rotate", i, "--rotate", "axis-angle:0,1,0,90"])));
    assert!((a[3][0] - 1.0).abs() < 1e-12 && a[2][0].abs() < 1e-12 && a[1][0].abs() < 1e-12, "{a:?}");
    let b = coeff_rows(&json(&shlight(&["rotate", i, "--rotate", "euler-zyz:0,90,0"])));
    let c = coeff_rows(&json(&shlight(&["rotate", i, "--rotate", "matrix:0,0,1,0,1,0,-1,0,0"])));
    let e = coeff_rows(&json(&shlight(&["rotate", i, "--rotate=matrix:0,0,1,0,1,0,-1,0,0"])));
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let q = coeff_rows(&json(&shlight(&["rotate", i, "--rotate", &format!("quaternion:{s},0,{s},0")])));
    for other in [&b, &c, &e, &q] {
        for k in 0..4 {
            assert!((other[k][0] - a[k][0]).abs() < 1e-12, "{other:?} vs {a:?}");
        }
    }
}

#[test]
fn rotate_bad_input_writes_nothing() {
    let d = tmpdir("rotatebad");
    let out = d.join("out.json");
    let o = out.to_str().unwrap();
    let wrong_rows = d.join("rows.json");
    write_coeffs(&wrong_rows, 2, 1, &[vec![1.0], vec![0.0]]);
    let missing_key = d.join("nokey.json");
    std::fs::write(&missing_key, r#"{"channels": 1, "coefficients": [[1.0]]}"#).unwrap();
    let malformed = d.join("malformed.json");
    std::fs::write(&malformed, "{\"lmax\": 0,").unwrap();
    let good = d.join("good.json");
    write_coeffs(&good, 0, 1, &[vec![1.0]]);
    // Bad files fail (1); bad rotation values are usage errors (2).
    let cases: Vec<(Vec<&str>, &str, i32)> = vec![
        (vec!["rotate", wrong_rows.to_str().unwrap(), "--rotate", "axis-angle:0,1,0,10", "-o", o], "rows.json", 1),
        (vec!["rotate", missing_key.to_str().unwrap(), "--rotate", "axis-angle:0,1,0,10", "-o", o], "missing key \"lmax\"", 1),
        (vec!["rotate", malformed.to_str().unwrap(), "--rotate", "axis-angle:0,1,0,10", "-o", o], "not valid JSON", 1),
        (vec!["rotate", good.to_str().unwrap(), "--rotate", "axis-angle:0,0,0,10", "-o", o], "axis", 2),
        (vec!["rotate", good.to_str().unwrap(), "--rotate", "matrix:1,0,0,0,1,0,0,0,-1", "-o", o], "reflection", 2),
        (vec!["rotate", good.to_str().unwrap(), "--rotate", "matrix:2,0,0,0,1,0,0,0,1", "-o", o], "orthonormal", 2),
        (vec!["rotate", good.to_str().unwrap(), "-o", o], "no rotation", 2),
    ];
    for (args, want, code) in cases {
        let r = shlight(&args);
        assert_eq!(r.status.code(), Some(code), "{args:?}: {}", stderr(&r));
        assert!(stderr(&r).contains(want), "{args:?}: {}", stderr(&r));
    }
    // Two rotations at once is a usage error.
    let r = shlight(&["rotate", good.to_str().unwrap(), "--rotate", "axis-angle:0,1,0,1", "--rotate", "euler-zyz:0,0,0"]);
    assert_eq!(r.status.code(), Some(2));
    only_files(&d, &["rows.json", "nokey.json", "malformed.json", "good.json"]);
}

/// Every command that writes its result to `-o FILE` says on stderr what it wrote there, and
/// says nothing of the kind when the result goes to stdout.
#[test]
fn commands_say_what_they_wrote() {
    let d = tmpdir("wrote");
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes");
    let probe = data.join("grace_probe.hdr");
    let p = |n: &str| d.join(n).to_str().unwrap().to_string();
    let (c, probe) = (p("c.json"), probe.to_str().unwrap().to_string());
    let cross = data.join("grace_cross.hdr").to_str().unwrap().to_string();
    let runs: Vec<(Vec<String>, String)> = vec![
        (vec!["project".into(), probe.clone(), "--lmax".into(), "2".into(), "-o".into(), c.clone()], c.clone()),
        (vec!["rotate".into(), c.clone(), "--rotate".into(), "axis-angle:0,1,0,90".into(), "-o".into(), p("r.json")], p("r.json")),
        (vec!["light".into(), "add".into(), c.clone(), "--directional".into(), "0,1,0,1,1,1".into(), "-o".into(), p("l.json")], p("l.json")),
        (vec!["irradiance".into(), c.clone(), "-o".into(), p("e.json")], p("e.json")),
        (vec!["export".into(), c.clone(), "--to".into(), "threejs".into(), "-o".into(), p("t.json")], p("t.json")),
        (vec!["reconstruct".into(), c.clone(), "--to".into(), "latlong".into(), "--size".into(), "32x16".into(), "-o".into(), p("m.pfm")], p("m.pfm")),
        (vec!["convert".into(), cross, "--to".into(), "latlong".into(), "--size".into(), "32x16".into(), "-o".into(), p("v.pfm")], p("v.pfm")),
    ];
    for (args, out) in &runs {
        let args: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let o = ok(&shlight(&args)).clone();
        assert!(Path::new(out).is_file(), "{args:?}: no {out}");
        assert!(stderr(&o).contains(&format!("wrote {out}")), "{args:?}: stderr does not say what it wrote: {}", stderr(&o));
    }
    let o = ok(&shlight(&["rotate", &c, "--rotate", "axis-angle:0,1,0,90"])).clone();
    assert!(!stderr(&o).contains("wrote"), "{}", stderr(&o));
}
