//! export → import is the identity for every target (back into our basis, frame and quantity).
mod common;
use common::*;
use shlight_export::{export, import, ExportOptions, Target};

#[test]
fn every_target_roundtrips() {
    for seed in 1..=5u64 {
        let c = random_rgb(2, seed);
        for t in Target::ALL {
            let e = export(t, &radiance_file(c.clone()), &ExportOptions::default()).unwrap();
            assert!(e.notes.is_empty(), "{t}: {:?}", e.notes);
            let back = import(t, &e.text).unwrap_or_else(|err| panic!("{t}: {err}\n{}", e.text));
            assert_eq!((back.lmax(), back.channels()), (2, 3), "{t}");
            let err = max_rel(back.as_slice(), c.as_slice(), 1.0);
            assert!(err < 1e-14, "{t} seed {seed}: {err}");
        }
    }
}

#[test]
fn shader_snippets_roundtrip_at_every_lmax() {
    for lmax in 0..=shlight_export::MAX_SHADER_LMAX {
        let c = random_rgb(lmax, 40 + lmax as u64);
        for t in [Target::Glsl, Target::Hlsl, Target::Wgsl] {
            let e = export(t, &radiance_file(c.clone()), &ExportOptions::default()).unwrap();
            let back = import(t, &e.text).unwrap();
            // Literals are printed to round-trip f64 exactly.
            assert_eq!(back, c, "{t} lmax {lmax}");
        }
    }
}

#[test]
fn exports_are_deterministic() {
    let c = random_rgb(2, 9);
    for t in Target::ALL {
        let a = export(t, &radiance_file(c.clone()), &ExportOptions::default()).unwrap();
        let b = export(t, &radiance_file(c.clone()), &ExportOptions::default()).unwrap();
        assert_eq!(a, b, "{t}");
    }
}

#[test]
fn truncation_and_padding() {
    // lmax 4 into nine coefficients: bands 0..2 survive exactly, with a note.
    let c4 = random_rgb(4, 3);
    for t in [Target::ThreeJs, Target::Gltf, Target::Unity] {
        let e = export(t, &radiance_file(c4.clone()), &ExportOptions::default()).unwrap();
        assert_eq!(e.notes.len(), 1, "{t}");
        let back = import(t, &e.text).unwrap();
        assert!(max_rel(back.as_slice(), &c4.as_slice()[..27], 1.0) < 1e-14, "{t}");
    }
    // lmax 1 into nine coefficients: zero-padded, silently.
    let c1 = random_rgb(1, 4);
    for t in [Target::ThreeJs, Target::Gltf, Target::Unity] {
        let e = export(t, &radiance_file(c1.clone()), &ExportOptions::default()).unwrap();
        assert!(e.notes.is_empty());
        let back = import(t, &e.text).unwrap();
        assert!(max_rel(&back.as_slice()[..12], c1.as_slice(), 1.0) < 1e-14, "{t}");
        assert!(back.as_slice()[12..].iter().all(|v| *v == 0.0), "{t}");
    }
    // Shaders: --lmax pads or cuts.
    let opts = ExportOptions { lmax: Some(3), ..Default::default() };
    let e = export(Target::Wgsl, &radiance_file(c1.clone()), &opts).unwrap();
    let back = import(Target::Wgsl, &e.text).unwrap();
    assert_eq!(back.lmax(), 3);
    assert_eq!(back.with_lmax(1).unwrap(), c1);
}

#[test]
fn importers_reject_foreign_text() {
    let cases: [(Target, &str, &str); 9] = [
        (Target::ThreeJs, "{\"object\": {\"type\": \"Mesh\"}}", "LightProbe"),
        (Target::ThreeJs, "[1, 2, 3]", "27"),
        (Target::ThreeJs, "{\"object\": {\"type\": \"LightProbe\"}}", "sh"),
        (Target::Gltf, "{\"asset\": {}}", "EXT_lights_image_based"),
        (Target::Gltf, "{\"irradianceCoefficients\": [[1, 2, 3]]}", "9"),
        (Target::Gltf, "{\"irradianceCoefficients\": [[1,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0]], \"rotation\": [0, 0.7071, 0, 0.7071]}", "rotation"),
        (Target::Unity, "{\"sh\": [[1, 2]]}", "rows"),
        (Target::Glsl, "void main() {}", "_LMAX constant"),
        (Target::Wgsl, "const SHLIGHT_LMAX: i32 = 1;\nconst SHLIGHT_COEFFS = array<vec3<f32>, 1>(vec3<f32>(1.0, 2.0, 3.0));", "needs 4"),
    ];
    for (t, text, want) in cases {
        let e = import(t, text).unwrap_err().to_string();
        assert!(e.contains(want), "{t} {text}: {e}");
    }
    assert!(import(Target::Unity, "{").unwrap_err().to_string().contains("not valid JSON"));
}
