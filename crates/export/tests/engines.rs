//! Independent checks: each engine's own evaluation formula, re-implemented here from its
//! published source constants, applied to what we export, against our radiance and a
//! brute-force irradiance (hemisphere quadrature, not our `Â_l`).
mod common;
use common::*;
use serde_json::Value;
use shlight_export::unity::UnityImport;
use shlight_export::{export, ExportOptions, Target};
use shlight_sh::ShCoeffs;
use std::f64::consts::PI;

fn exported_json(t: Target, c: &ShCoeffs) -> Value {
    let e = export(t, &radiance_file(c.clone()), &ExportOptions::default()).unwrap();
    serde_json::from_str(&e.text).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// A constant radiance `c` (per channel): `L00 = 2√π c`.
fn constant(c: [f64; 3]) -> ShCoeffs {
    let mut s = ShCoeffs::zeros(2, 3).unwrap();
    for (v, ck) in s.coeff_mut(0).iter_mut().zip(c) {
        *v = 2.0 * PI.sqrt() * ck;
    }
    s
}

// ---- three.js: SphericalHarmonics3.getAt / getIrradianceAt (src/math/SphericalHarmonics3.js) ----

fn three_get_at(sh: &[f64], n: [f64; 3], ch: usize) -> f64 {
    let [x, y, z] = n;
    let c = |i: usize| sh[3 * i + ch];
    c(0) * 0.282095
        + c(1) * 0.488603 * y
        + c(2) * 0.488603 * z
        + c(3) * 0.488603 * x
        + c(4) * 1.092548 * (x * y)
        + c(5) * 1.092548 * (y * z)
        + c(6) * 0.315392 * (3.0 * z * z - 1.0)
        + c(7) * 1.092548 * (x * z)
        + c(8) * 0.546274 * (x * x - y * y)
}

fn three_irradiance_at(sh: &[f64], n: [f64; 3], ch: usize) -> f64 {
    let [x, y, z] = n;
    let c = |i: usize| sh[3 * i + ch];
    c(0) * 0.886227
        + c(1) * 2.0 * 0.511664 * y
        + c(2) * 2.0 * 0.511664 * z
        + c(3) * 2.0 * 0.511664 * x
        + c(4) * 2.0 * 0.429043 * x * y
        + c(5) * 2.0 * 0.429043 * y * z
        + c(6) * (0.743125 * z * z - 0.247708)
        + c(7) * 2.0 * 0.429043 * x * z
        + c(8) * 0.429043 * (x * x - y * y)
}

#[test]
fn threejs_formula_matches_our_radiance_and_irradiance() {
    for seed in 1..=4u64 {
        let c = random_rgb(2, seed);
        let v = exported_json(Target::ThreeJs, &c);
        assert_eq!(v["object"]["type"], "LightProbe");
        assert_eq!(v["metadata"]["type"], "Object");
        let intensity = v["object"]["intensity"].as_f64().unwrap();
        let sh: Vec<f64> = floats(&v["object"]["sh"]).iter().map(|x| x * intensity).collect();
        assert_eq!(sh.len(), 27);
        let scale: f64 = c.as_slice().iter().map(|x| x.abs()).sum();
        let mut ours = [0.0; 3];
        for d in random_dirs(200, seed) {
            c.eval(d, &mut ours);
            let e = brute_irradiance(&c, d);
            for k in 0..3 {
                // three's constants have six significant digits.
                assert!((three_get_at(&sh, d, k) - ours[k]).abs() < 2e-6 * scale, "L at {d:?}");
                assert!((three_irradiance_at(&sh, d, k) - e[k]).abs() < 5e-6 * scale, "E at {d:?}: {} vs {}", three_irradiance_at(&sh, d, k), e[k]);
            }
        }
    }
    // White furnace: radiance 1 everywhere; three's diffuse = E · albedo/π (BRDF_Lambert) = albedo.
    let v = exported_json(Target::ThreeJs, &constant([1.0, 1.0, 1.0]));
    let sh = floats(&v["object"]["sh"]);
    for d in random_dirs(10, 7) {
        assert!((three_irradiance_at(&sh, d, 1) / PI - 1.0).abs() < 1e-6);
    }
}

// ---- glTF EXT_lights_image_based as the Babylon.js loader reads it ----
// SphericalHarmonics.FromArray(irradianceCoefficients), basis SH3ylmBasisConstants (with the
// Condon–Shortley phase), then ÷π for Lambertian radiance (convertIrradianceToLambertianRadiance).

fn babylon_basis(n: [f64; 3]) -> [f64; 9] {
    let [x, y, z] = n;
    let k = |a: f64| (a / PI).sqrt();
    [
        k(1.0 / 4.0),
        -k(3.0 / 4.0) * y,
        k(3.0 / 4.0) * z,
        -k(3.0 / 4.0) * x,
        k(15.0 / 4.0) * x * y,
        -k(15.0 / 4.0) * y * z,
        k(5.0 / 16.0) * (3.0 * z * z - 1.0),
        -k(15.0 / 4.0) * x * z,
        k(15.0 / 16.0) * (x * x - y * y),
    ]
}

#[test]
fn gltf_irradiance_coefficients_are_irradiance_in_the_babylon_basis() {
    for seed in 1..=4u64 {
        let c = random_rgb(2, seed + 10);
        let v = exported_json(Target::Gltf, &c);
        assert_eq!(v["extensionsUsed"][0], "EXT_lights_image_based");
        let light = &v["extensions"]["EXT_lights_image_based"]["lights"][0];
        assert_eq!(floats(&light["rotation"]), vec![0.0, 0.0, 0.0, 1.0]);
        let intensity = light["intensity"].as_f64().unwrap();
        let rows: Vec<Vec<f64>> = light["irradianceCoefficients"].as_array().unwrap().iter().map(floats).collect();
        assert_eq!(rows.len(), 9);
        for d in random_dirs(100, seed) {
            let y = babylon_basis(d);
            let e = brute_irradiance(&c, d);
            for k in 0..3 {
                let babylon: f64 = (0..9).map(|i| intensity * rows[i][k] * y[i]).sum();
                assert!((babylon - e[k]).abs() < 1e-10 * e[0].abs().max(1.0), "{babylon} vs {}", e[k]);
            }
        }
    }
    // White furnace through the loader's ÷π: Lambertian radiance 1.
    let v = exported_json(Target::Gltf, &constant([1.0, 1.0, 1.0]));
    let rows = &v["extensions"]["EXT_lights_image_based"]["lights"][0]["irradianceCoefficients"];
    let l00 = rows[0][0].as_f64().unwrap();
    assert!((l00 * babylon_basis([0.0, 1.0, 0.0])[0] / PI - 1.0).abs() < 1e-14);
}

// ---- Unity: ShadeSH9 (UnityCG.cginc: SHEvalLinearL0L1 + SHEvalLinearL2) ----

fn shade_sh9(k: &Value, n: [f64; 3]) -> [f64; 3] {
    let [x, y, z] = n;
    let get = |name: &str| floats(&k[name]);
    let dot4 = |a: &[f64], b: [f64; 4]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
    let normal = [x, y, z, 1.0];
    let vb = [x * y, y * z, z * z, z * x]; // normal.xyzz * normal.yzzx
    let vc = x * x - y * y;
    let shc = get("unity_SHC");
    let mut out = [0.0; 3];
    for (c, ch) in ["r", "g", "b"].iter().enumerate() {
        out[c] = dot4(&get(&format!("unity_SHA{ch}")), normal) + dot4(&get(&format!("unity_SHB{ch}")), vb) + shc[c] * vc;
    }
    out
}

/// Unity's frame: left-handed, +z forward. Our direction (x, y, z) is Unity's (x, y, −z) in a
/// scene imported by UniGLTF, (−x, y, z) by UnityGLTF / VGltf (written out here, not taken from
/// the library).
fn to_unity(import: UnityImport, d: [f64; 3]) -> [f64; 3] {
    match import {
        UnityImport::UniGltf => [d[0], d[1], -d[2]],
        UnityImport::UnityGltf => [-d[0], d[1], d[2]],
    }
}

fn unity_json(c: &ShCoeffs, import: UnityImport) -> Value {
    let e = export(Target::Unity, &radiance_file(c.clone()), &ExportOptions { unity_import: import, ..Default::default() }).unwrap();
    serde_json::from_str(&e.text).unwrap()
}

#[test]
fn unity_shade_sh9_is_irradiance_over_pi_in_unitys_frame() {
    for import in UnityImport::ALL {
        for seed in 1..=4u64 {
            let c = random_rgb(2, seed + 20);
            let v = unity_json(&c, import);
            assert_eq!(v["gltfImport"], import.name());
            let k = &v["shaderConstants"];
            for d in random_dirs(100, seed) {
                let got = shade_sh9(k, to_unity(import, d));
                let e = brute_irradiance(&c, d);
                for ch in 0..3 {
                    assert!((got[ch] - e[ch] / PI).abs() < 1e-10, "{} vs {}", got[ch], e[ch] / PI);
                }
            }
            // The `sh` table and the constants agree with Unity's packing (SHAr = sh3, sh1, sh2, sh0 − sh6; …).
            let sh: Vec<Vec<f64>> = v["sh"].as_array().unwrap().iter().map(floats).collect();
            // (serde_json's parser may round the last bit, so compare to 1e-15.)
            let close = |a: Vec<f64>, b: Vec<f64>| max_rel(&a, &b, 1.0) < 1e-15;
            assert!(close(floats(&k["unity_SHAr"]), vec![sh[0][3], sh[0][1], sh[0][2], sh[0][0] - sh[0][6]]));
            assert!(close(floats(&k["unity_SHBg"]), vec![sh[1][4], sh[1][5], 3.0 * sh[1][6], sh[1][7]]));
            assert!(close(floats(&k["unity_SHC"]), vec![sh[0][8], sh[1][8], sh[2][8], 1.0]));
        }
    }
    // The default is UniGLTF's frame.
    assert_eq!(exported_json(Target::Unity, &random_rgb(2, 1)), unity_json(&random_rgb(2, 1), UnityImport::UniGltf));
    // A uniform sky of radiance c gives ShadeSH9 = c (Unity's ambient convention: AddAmbientLight(c)).
    let v = exported_json(Target::Unity, &constant([0.25, 0.5, 2.0]));
    let got = shade_sh9(&v["shaderConstants"], [0.0, 0.6, 0.8]);
    for (g, w) in got.iter().zip([0.25, 0.5, 2.0]) {
        assert!((g - w).abs() < 1e-14);
    }
    assert!((v["sh"][2][0].as_f64().unwrap() - 2.0).abs() < 1e-14);
}

#[test]
fn unity_forward_is_our_forward() {
    // A sharp-ish lobe of light arriving from our forward, −z: radiance SH of a delta, L_i = y_i(−z).
    let mut c = ShCoeffs::zeros(2, 3).unwrap();
    let mut y = [0.0; 9];
    shlight_sh::eval_basis(2, [0.0, 0.0, -1.0], &mut y).unwrap();
    for (i, yi) in y.iter().enumerate() {
        c.coeff_mut(i).fill(*yi);
    }
    let v = exported_json(Target::Unity, &c);
    let k = &v["shaderConstants"];
    // UniGLTF: Unity's forward is +z: brightest there, darkest facing back.
    let front = shade_sh9(k, [0.0, 0.0, 1.0])[0];
    let back = shade_sh9(k, [0.0, 0.0, -1.0])[0];
    let side = shade_sh9(k, [1.0, 0.0, 0.0])[0];
    assert!(front > side && side > back, "{front} {side} {back}");
    // UnityGLTF / VGltf keep z and flip x: the scene (and this light) is turned 180° about y, so
    // the light comes from Unity's −z.
    let k = &unity_json(&c, UnityImport::UnityGltf)["shaderConstants"];
    let (front, back) = (shade_sh9(k, [0.0, 0.0, 1.0])[0], shade_sh9(k, [0.0, 0.0, -1.0])[0]);
    assert!(back > shade_sh9(k, [1.0, 0.0, 0.0])[0] && front < back, "{front} {back}");
    // A light from our +x: at Unity's +x for UniGLTF, at Unity's −x for UnityGLTF.
    let mut c_east = ShCoeffs::zeros(2, 3).unwrap();
    let mut y_east = [0.0; 9];
    shlight_sh::eval_basis(2, [1.0, 0.0, 0.0], &mut y_east).unwrap();
    for (i, yi) in y_east.iter().enumerate() {
        c_east.coeff_mut(i).fill(*yi);
    }
    let east = |import| {
        let v = unity_json(&c_east, import);
        shade_sh9(&v["shaderConstants"], [1.0, 0.0, 0.0])[0] - shade_sh9(&v["shaderConstants"], [-1.0, 0.0, 0.0])[0]
    };
    assert!(east(UnityImport::UniGltf) > 0.0 && east(UnityImport::UnityGltf) < 0.0);
    // And in three.js (our frame) the same light is brightest at −z.
    let t = exported_json(Target::ThreeJs, &c);
    let sh = floats(&t["object"]["sh"]);
    assert!(three_irradiance_at(&sh, [0.0, 0.0, -1.0], 0) > three_irradiance_at(&sh, [0.0, 0.0, 1.0], 0));
}
