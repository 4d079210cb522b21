//! End-to-end tests of `project`, `reconstruct` and `convert` through the built binary.
mod common;
use common::*;
use std::path::{Path, PathBuf};

fn probe(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/probes").join(name).display().to_string()
}

fn p(d: &Path, name: &str) -> String {
    d.join(name).display().to_string()
}

/// No file other than `keep` exists in `dir` (no partial or temporary outputs).
fn only_files(dir: &Path, keep: &[&str]) {
    let mut names: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    for name in &names {
        assert!(keep.contains(&name.as_str()), "unexpected file {name} in {}", dir.display());
    }
}

fn coeffs(path: &str) -> (serde_json::Value, Vec<Vec<f64>>) {
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    let rows = v["coefficients"].as_array().unwrap().iter().map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()).collect();
    (v, rows)
}

#[test]
fn project_probe_and_cross_then_reconstruct_and_compare() {
    let d = tmpdir("project");
    ok(&shlight(&["project", &probe("grace_probe.hdr"), "--lmax", "2", "-o", &p(&d, "probe.json")]));
    ok(&shlight(&["project", &probe("grace_cross.hdr"), "--lmax", "2", "-o", &p(&d, "cross.json")]));
    let (v, a) = coeffs(&p(&d, "probe.json"));
    assert_eq!(v["quantity"], "radiance");
    assert_eq!(v["source"], "grace_probe.hdr");
    assert_eq!(v["layout"], "angular");
    assert_eq!(v["lmax"], 2);
    let (v2, b) = coeffs(&p(&d, "cross.json"));
    assert_eq!(v2["layout"], "vcross");
    // The cross is two stops brighter than the probe.
    for (ra, rb) in a.iter().zip(&b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!((x - 0.25 * y).abs() < 2e-3 * a[0][0], "{x} vs {y}");
        }
    }
    // Reconstruct and compare against the source map: JSON on stdout.
    let o = shlight(&["reconstruct", &p(&d, "probe.json"), "--to", "latlong", "--size", "64", "-o", &p(&d, "sh.exr"), "--compare", &probe("grace_probe.hdr")]);
    ok(&o);
    let rep: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON report");
    let rel = rep["rel_l2_all"].as_f64().unwrap();
    assert!(rel > 0.5 && rel < 1.0, "a 9-term fit of Grace Cathedral is a poor fit: {rel}");
    assert_eq!(rep["band_energy"].as_array().unwrap().len(), 3);
    let neg = rep["negative_fraction"].as_f64().unwrap();
    assert!((0.0..1.0).contains(&neg));
    assert!(rep["max_abs_error"].as_f64().unwrap() <= rep["max_abs_source"].as_f64().unwrap() + 10.0);
    // A deringed projection reconstructs non-negative, and projects back to itself (lat-long
    // 128x64 is plenty for lmax 2).
    ok(&shlight(&["project", &probe("grace_probe.hdr"), "--lmax", "2", "--window", "dering", "-o", &p(&d, "dr.json")]));
    let (_, a) = coeffs(&p(&d, "dr.json"));
    ok(&shlight(&["reconstruct", &p(&d, "dr.json"), "--to", "latlong", "--size", "64", "-o", &p(&d, "sh.exr")]));
    ok(&shlight(&["project", &p(&d, "sh.exr"), "--lmax", "2", "-o", &p(&d, "back.json")]));
    let (_, c) = coeffs(&p(&d, "back.json"));
    for (ra, rc) in a.iter().zip(&c) {
        for (x, y) in ra.iter().zip(rc) {
            assert!((x - y).abs() < 2e-3 * a[0][0], "{x} vs {y}");
        }
    }
    // A windowed, rotated projection records what was done.
    ok(&shlight(&["project", &probe("grace_probe.hdr"), "--lmax", "4", "--rotate", "axis-angle:0,1,0,90", "--window", "hanning", "-o", &p(&d, "w.json")]));
    let (v, _) = coeffs(&p(&d, "w.json"));
    assert_eq!(v["rotation"], "axis-angle:0,1,0,90");
    assert!(v["window"].as_str().unwrap().contains("hanning"), "{}", v["window"]);
    only_files(&d, &["probe.json", "cross.json", "sh.exr", "dr.json", "back.json", "w.json"]);
}

#[test]
fn convert_between_layouts_keeps_the_coefficients() {
    let d = tmpdir("convert");
    let src = probe("rnl_cross.hdr");
    ok(&shlight(&["project", &src, "--lmax", "2", "-o", &p(&d, "ref.json")]));
    let (_, r) = coeffs(&p(&d, "ref.json"));
    for (to, size, out) in [("latlong", "256", "ll.pfm"), ("angular", "512", "ang.exr"), ("hcross", "128", "h.exr"), ("faces", "128", "f_{face}.exr")] {
        ok(&shlight(&["convert", &src, "--to", to, "--size", size, "-o", &p(&d, out)]));
        let layout_args: Vec<&str> = if to == "faces" { vec!["--faces", out] } else { vec![out] };
        let json = format!("{to}.json");
        let mut args = vec!["project"];
        let owned: Vec<String> = layout_args.iter().map(|a| if a.ends_with(".exr") || a.ends_with(".pfm") { p(&d, a) } else { a.to_string() }).collect();
        args.extend(owned.iter().map(|s| s.as_str()));
        args.extend(["--lmax", "2", "-o"]);
        let jp = p(&d, &json);
        args.push(&jp);
        ok(&shlight(&args));
        let (_, c) = coeffs(&jp);
        for (ra, rc) in r.iter().zip(&c) {
            for (x, y) in ra.iter().zip(rc) {
                assert!((x - y).abs() < 0.01 * r[0][0], "{to}: {x} vs {y}");
            }
        }
    }
    // PNG output with exposure and tone map.
    ok(&shlight(&["convert", &src, "--to", "latlong", "--size", "64", "-o", &p(&d, "ll.png"), "--exposure", "-1", "--tone-map", "aces"]));
    assert!(std::fs::read(d.join("ll.png")).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn bad_input_fails_cleanly_and_writes_nothing() {
    let d = tmpdir("bad");
    let out = p(&d, "out.json");
    // Truncated file.
    let bytes = std::fs::read(probe("rnl_cross.hdr")).unwrap();
    std::fs::write(d.join("cut.hdr"), &bytes[..bytes.len() / 3]).unwrap();
    // Wrong magic.
    std::fs::write(d.join("magic.hdr"), b"P6\n1 1\n255\n\0\0\0").unwrap();
    // A "cross" that is not 3N x 4N, and zero size.
    std::fs::write(d.join("odd.pfm"), [b"PF\n5 7\n-1\n".to_vec(), vec![0u8; 5 * 7 * 12]].concat()).unwrap();
    std::fs::write(d.join("zero.pfm"), b"PF\n0 0\n-1\n").unwrap();
    // NaN texel.
    let mut nan = b"PF\n4 2\n-1\n".to_vec();
    for k in 0..24 {
        nan.extend_from_slice(&(if k == 7 { f32::NAN } else { 1.0f32 }).to_le_bytes());
    }
    std::fs::write(d.join("nan.pfm"), &nan).unwrap();
    let cases: Vec<(Vec<String>, &str, i32)> = vec![
        (vec![p(&d, "cut.hdr")], "truncated", 1),
        (vec![p(&d, "magic.hdr")], "wrong magic", 1),
        (vec![p(&d, "odd.pfm"), "--layout".into(), "vcross".into()], "3N×4N", 1),
        (vec![p(&d, "zero.pfm")], "zero size", 1),
        (vec![p(&d, "nan.pfm")], "NaN or infinite", 1),
        (vec![p(&d, "missing.hdr")], "missing.hdr", 1),
        (vec![p(&d, "odd.pfm"), "--layout".into(), "octahedral".into()], "invalid value 'octahedral' for '--layout", 2),
    ];
    for (args, want, code) in cases {
        let mut a = vec!["project".to_string()];
        a.extend(args.clone());
        a.extend(["--lmax".into(), "2".into(), "-o".into(), out.clone()]);
        let refs: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        let o = shlight(&refs);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(want), "{args:?}: {e}");
        if code == 1 && !args[0].ends_with("missing.hdr") {
            let file = Path::new(&args[0]).file_name().unwrap().to_string_lossy().into_owned();
            assert!(e.contains(&file), "the error names the file: {e}");
        }
    }
    // --sanitize zeroes the NaN and reports it.
    let o = shlight(&["project", &p(&d, "nan.pfm"), "--lmax", "1", "--sanitize", "-o", &p(&d, "nan.json")]);
    ok(&o);
    assert!(stderr(&o).contains("1 NaN/infinite"), "{}", stderr(&o));
    // Faces of unequal size.
    for (k, f) in ["px", "nx", "py", "ny", "pz", "nz"].iter().enumerate() {
        let n = if k == 2 { 3 } else { 4 };
        std::fs::write(d.join(format!("c_{f}.pfm")), [format!("PF\n{n} {n}\n-1\n").into_bytes(), vec![0u8; n * n * 12]].concat()).unwrap();
    }
    let o = shlight(&["project", "--faces", &p(&d, "c_{face}.pfm"), "--lmax", "1", "-o", &out]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("unequal") && stderr(&o).contains("c_py.pfm"), "{}", stderr(&o));
    // Reconstruct: bad output extension, faces without {face}, bad size: nothing written.
    ok(&shlight(&["project", &probe("rnl_probe.hdr"), "--lmax", "2", "-o", &p(&d, "ok.json")]));
    for (args, want, code) in [
        (vec!["--layout", "latlong", "--size", "64", "-o", "x.jpg"], "cannot write", 1),
        (vec!["--layout", "faces", "--size", "16", "-o", "x.hdr"], "{face}", 1),
        // A size that does not fit the layout is a usage error.
        (vec!["--layout", "vcross", "--size", "100x100", "-o", "x.hdr"], "3N×4N", 2),
    ] {
        let mut a = vec!["reconstruct".to_string(), p(&d, "ok.json")];
        a.extend(args.iter().map(|s| if s.starts_with("x.") { p(&d, s) } else { s.to_string() }));
        let refs: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        let o = shlight(&refs);
        assert_eq!(o.status.code(), Some(code), "{args:?}");
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
    }
    let mut keep = vec!["cut.hdr", "magic.hdr", "odd.pfm", "zero.pfm", "nan.pfm", "nan.json", "ok.json"];
    let faces: Vec<String> = ["px", "nx", "py", "ny", "pz", "nz"].iter().map(|f| format!("c_{f}.pfm")).collect();
    keep.extend(faces.iter().map(|s| s.as_str()));
    only_files(&d, &keep);
}
