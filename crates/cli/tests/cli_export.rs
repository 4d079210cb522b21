//! End-to-end tests of `shlight export` through the built binary: every target round-trips back
//! into the coefficients through the library's importers; notes, usage and input errors.
mod common;
use common::*;
use shlight_export::{import, Target};
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::ShCoeffs;
use std::path::{Path, PathBuf};

/// No file other than `keep` exists in `dir` (no partial or temporary outputs).
fn only_files(dir: &Path, keep: &[&str]) {
    for e in std::fs::read_dir(dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(keep.contains(&name.as_str()), "unexpected file {name} in {}", dir.display());
    }
}

fn coeffs(lmax: usize, channels: usize) -> ShCoeffs {
    let n = (lmax + 1) * (lmax + 1) * channels;
    ShCoeffs::from_vec(lmax, channels, (0..n).map(|k| if k < channels { 3.0 } else { ((k * 7 % 13) as f64 - 6.0) / 17.0 }).collect()).unwrap()
}

fn write_coeffs(dir: &Path, name: &str, c: &ShCoeffs) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, CoeffsFile::new(c.clone(), "radiance").to_json_string()).unwrap();
    p
}

fn close(a: &ShCoeffs, b: &[f64]) -> bool {
    a.as_slice().len() == b.len() && a.as_slice().iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-13)
}

#[test]
fn every_target_to_stdout_and_file_roundtrips() {
    let d = tmpdir("targets");
    let c = coeffs(2, 3);
    let input = write_coeffs(&d, "probe.json", &c);
    let mut keep = vec!["probe.json".to_string()];
    for t in Target::ALL {
        let o = shlight(&["export", input.to_str().unwrap(), "--to", t.name()]);
        assert!(o.status.success(), "{t}: {}", stderr(&o));
        // glTF alone says it is a fragment and points to `shlight ibl`; nothing else has notes.
        if t == Target::Gltf {
            assert!(stderr(&o).contains("shlight ibl") && stderr(&o).contains("specularImages"), "{t}: {}", stderr(&o));
        } else {
            assert!(stderr(&o).is_empty(), "{t}: unexpected notes {}", stderr(&o));
        }
        let back = import(t, &stdout(&o)).unwrap_or_else(|e| panic!("{t}: {e}"));
        assert!(close(&back, c.as_slice()), "{t}");
        // -o writes the same bytes atomically.
        let out_name = format!("out.{}", t.name());
        let out = d.join(&out_name);
        let o2 = shlight(&["export", input.to_str().unwrap(), "--to", t.name(), "-o", out.to_str().unwrap()]);
        assert!(o2.status.success(), "{t}: {}", stderr(&o2));
        assert!(o2.stdout.is_empty());
        assert_eq!(std::fs::read_to_string(&out).unwrap(), stdout(&o), "{t}");
        keep.push(out_name);
    }
    let keep: Vec<&str> = keep.iter().map(String::as_str).collect();
    only_files(&d, &keep);
}

#[test]
fn notes_for_truncation_grey_and_lmax_option() {
    let d = tmpdir("notes");
    let c4 = coeffs(4, 3);
    let input = write_coeffs(&d, "l4.json", &c4);
    let o = shlight(&["export", input.to_str().unwrap(), "--to", "unity"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("note") && err.contains("lmax 4") && err.contains("l4.json"), "{err}");
    assert!(close(&import(Target::Unity, &stdout(&o)).unwrap(), &c4.as_slice()[..27]));
    // Shaders take lmax 4 as is, and --lmax cuts with a note.
    let o = shlight(&["export", input.to_str().unwrap(), "--to", "glsl"]);
    assert!(o.status.success() && stderr(&o).is_empty(), "{}", stderr(&o));
    // (the coefficient file goes through serde_json, which may round the last bit)
    assert!(close(&import(Target::Glsl, &stdout(&o)).unwrap(), c4.as_slice()));
    let o = shlight(&["export", input.to_str().unwrap(), "--to", "hlsl", "--lmax", "1"]);
    assert!(o.status.success() && stderr(&o).contains("lmax 4"), "{}", stderr(&o));
    assert_eq!(import(Target::Hlsl, &stdout(&o)).unwrap().lmax(), 1);
    // One channel: replicated to grey, with a note.
    let g = coeffs(2, 1);
    let grey = write_coeffs(&d, "grey.json", &g);
    let o = shlight(&["export", grey.to_str().unwrap(), "--to", "threejs"]);
    assert!(o.status.success() && stderr(&o).contains("grey"), "{}", stderr(&o));
    let back = import(Target::ThreeJs, &stdout(&o)).unwrap();
    for i in 0..9 {
        for k in 0..3 {
            assert!((back.get(i, k) - g.get(i, 0)).abs() < 1e-15);
        }
    }
    // A name goes into the export.
    let o = shlight(&["export", input.to_str().unwrap(), "--to", "gltf", "--name", "studio"]);
    assert!(stdout(&o).contains("\"name\": \"studio\""));
    // The help shows an example.
    let h = shlight(&["export", "--help"]);
    assert!(stdout(&h).contains("shlight export grace.json --to threejs"), "{}", stdout(&h));
}

#[test]
fn bad_input_fails_cleanly_and_writes_nothing() {
    let d = tmpdir("bad");
    let out = d.join("out.json");
    let o_s = out.to_str().unwrap();
    // Missing file.
    let missing = d.join("nope.json");
    let o = shlight(&["export", missing.to_str().unwrap(), "--to", "threejs", "-o", o_s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("nope.json"), "{}", stderr(&o));
    // Malformed JSON.
    let bad = d.join("bad.json");
    std::fs::write(&bad, "{\"lmax\": 2, ").unwrap();
    let o = shlight(&["export", bad.to_str().unwrap(), "--to", "gltf", "-o", o_s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("bad.json") && stderr(&o).contains("JSON"), "{}", stderr(&o));
    // Unknown target: a usage error.
    let good = write_coeffs(&d, "good.json", &coeffs(2, 3));
    let o = shlight(&["export", good.to_str().unwrap(), "--to", "babylon", "-o", o_s]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("babylon"));
    // Channel mismatch: exit 1, the file named.
    let two = write_coeffs(&d, "two.json", &coeffs(2, 2));
    for t in ["unity", "wgsl"] {
        let o = shlight(&["export", two.to_str().unwrap(), "--to", t, "-o", o_s]);
        assert_eq!(o.status.code(), Some(1));
        let e = stderr(&o);
        assert!(e.contains("two.json") && e.contains("2 channels"), "{e}");
    }
    // Too high an lmax for a shader.
    let o = shlight(&["export", good.to_str().unwrap(), "--to", "glsl", "--lmax", "5", "-o", o_s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("lmax"), "{}", stderr(&o));
    // A quantity engines cannot take.
    let t = d.join("transfer.json");
    std::fs::write(&t, CoeffsFile::new(coeffs(2, 3), "transfer").to_json_string()).unwrap();
    let o = shlight(&["export", t.to_str().unwrap(), "--to", "threejs", "-o", o_s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("transfer.json") && stderr(&o).contains("radiance"), "{}", stderr(&o));
    only_files(&d, &["bad.json", "good.json", "two.json", "transfer.json"]);
}

#[test]
fn shader_variants_and_unity_frames_through_the_cli() {
    let d = tmpdir("variants");
    let c = coeffs(2, 3);
    let input = write_coeffs(&d, "probe.json", &c);
    let inp = input.to_str().unwrap();
    // --name prefixes the identifiers; uniform and pre-scaled variants read back to the coefficients.
    let o = shlight(&["export", inp, "--to", "hlsl", "--name", "sky", "--coeffs", "uniform", "--prescaled"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("cbuffer SKY_SH") && text.contains("float3 sky_diffuse(float3 n, float3 albedo)") && !text.contains("shlight_"), "{text}");
    assert!(close(&import(Target::Hlsl, &text).unwrap(), c.as_slice()));
    let o = shlight(&["export", inp, "--to", "wgsl", "--coeffs", "uniform", "--wgsl-binding", "2,3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("@group(2) @binding(3) var<uniform> SHLIGHT_COEFFS: array<vec4<f32>, 9>;"), "{}", stdout(&o));
    // Unity: the default is UniGLTF's frame; unitygltf flips x instead of z (indices 3, 4, 7 vs 2, 5, 7).
    let uni = stdout(&shlight(&["export", inp, "--to", "unity"]));
    assert_eq!(uni, stdout(&shlight(&["export", inp, "--to", "unity", "--unity-import", "unigltf"])));
    let ugl = stdout(&shlight(&["export", inp, "--to", "unity", "--unity-import", "unitygltf"]));
    let sh = |t: &str| -> Vec<f64> {
        let v: serde_json::Value = serde_json::from_str(t).unwrap();
        v["sh"][0].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
    };
    let (a, b) = (sh(&uni), sh(&ugl));
    for i in 0..9 {
        let flip = if [2, 3, 4, 5].contains(&i) { -1.0 } else { 1.0 };
        assert!((b[i] - flip * a[i]).abs() < 1e-15, "i {i}: {} vs {}", b[i], a[i]);
    }
    assert!(close(&import(Target::Unity, &ugl).unwrap(), c.as_slice()));
    // The three.js module.
    let m = stdout(&shlight(&["export", inp, "--to", "threejs-module", "--name", "Studio 1"]));
    assert!(m.contains("import { LightProbe, SphericalHarmonics3 } from 'three';") && m.contains("lightProbe.name = \"Studio 1\";"), "{m}");
    assert!(close(&import(Target::ThreeJsModule, &m).unwrap(), c.as_slice()));
    only_files(&d, &["probe.json"]);
}

#[test]
fn unused_or_conflicting_options_are_usage_errors() {
    let d = tmpdir("usage");
    let input = write_coeffs(&d, "probe.json", &coeffs(2, 3));
    let inp = input.to_str().unwrap();
    let out = d.join("out.txt");
    let o_s = out.to_str().unwrap();
    let cases: [(&[&str], &str); 9] = [
        (&["--to", "glsl", "--unity-import", "unitygltf"], "--unity-import"),
        (&["--to", "threejs", "--unity-import", "unigltf"], "--unity-import"),
        (&["--to", "threejs", "--lmax", "2"], "--lmax"),
        (&["--to", "unity", "--coeffs", "uniform"], "--coeffs"),
        (&["--to", "gltf", "--prescaled"], "--prescaled"),
        (&["--to", "glsl", "--coeffs", "uniform", "--wgsl-binding", "0,1"], "--to wgsl"),
        (&["--to", "wgsl", "--wgsl-binding", "0,1"], "--coeffs uniform"),
        (&["--to", "wgsl", "--coeffs", "uniform", "--wgsl-binding", "0"], "GROUP,BINDING"),
        (&["--to", "glsl", "--name", "two words"], "--name"),
    ];
    for (args, want) in cases {
        let mut all = vec!["export", inp, "-o", o_s];
        all.extend_from_slice(args);
        let o = shlight(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
    }
    assert!(shlight(&["export", inp, "--to", "unity", "--unity-import", "babylon"]).status.code() == Some(2));
    only_files(&d, &["probe.json"]);
    // --help: every default, an example, and the three.js lat-long orientation.
    let h = stdout(&shlight(&["export", "--help"]));
    for want in ["[default: const]", "[default: unigltf]", "[default: 0,0]", "[default: shlight]", "--to threejs-module", "R_y(-90 deg)", "-90 degrees about +y", "UnityGLTF"] {
        assert!(h.contains(want), "help lacks {want:?}:\n{h}");
    }
}
