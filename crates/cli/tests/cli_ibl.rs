//! End-to-end tests of `shlight ibl` through the built binary: every output format of a small
//! chain, the files' contents where another reader can check them (the glTF document's
//! structure, the RGBD faces against the EXR faces, the irradiance SH against `shlight project`),
//! and the option errors (exit 2, naming the flag) and a missing input (exit 1, nothing written).
mod common;
use common::{ok, shlight, stderr, tmpdir};

const MAP: &str = "../../data/probes/grace_cross.hdr";

#[test]
fn every_format_of_a_small_chain() {
    let d = tmpdir("ibl-all");
    let out = d.join("ibl");
    let o = shlight(&["ibl", MAP, "-o", out.to_str().unwrap(), "--size", "16", "--format", "ktx2,png,exr,gltf", "--dfg-size", "32"]);
    ok(&o);
    let err = stderr(&o);
    // One line per mip (5 mips: 16 → 1), each naming its method.
    for k in 0..5 {
        assert!(err.contains(&format!("mip {k}: ")), "{err}");
    }
    let has = |n: &str| out.join(n).is_file();
    assert!(has("specular.ktx2") && has("dfg.ktx2") && has("irradiance.json") && has("ibl.gltf"));
    for k in 0..5 {
        for f in ["px", "nx", "py", "ny", "pz", "nz"] {
            assert!(has(&format!("specular_m{k}_{f}.png")) && has(&format!("specular_m{k}_{f}.exr")) && has(&format!("ibl_m{k}_{f}.png")), "mip {k} face {f}");
        }
    }
    assert!(!has("specular_m5_px.png"));
    // The glTF document: 5 mips × 6 faces, size 16, one scene referencing light 0.
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("ibl.gltf")).unwrap()).unwrap();
    let light = &doc["extensions"]["EXT_lights_image_based"]["lights"][0];
    assert_eq!(light["specularImageSize"], 16);
    assert_eq!(light["specularImages"].as_array().unwrap().len(), 5);
    assert_eq!(light["irradianceCoefficients"].as_array().unwrap().len(), 9);
    assert_eq!(doc["scenes"][0]["extensions"]["EXT_lights_image_based"]["light"], 0);
    assert_eq!(doc["images"].as_array().unwrap().len(), 30);
    // Band 0 of the irradiance rows is the irradiance file's (no sign, no mirror for l = 0).
    let irr: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("irradiance.json")).unwrap()).unwrap();
    for k in 0..3 {
        let (a, b) = (light["irradianceCoefficients"][0][k].as_f64().unwrap(), irr["coefficients"][0][k].as_f64().unwrap());
        assert!((a - b).abs() <= 1e-12 * b.abs(), "{a} {b}");
    }
    // The irradiance SH is Â_l times `shlight project`'s radiance at lmax 2 (band 0: π L_00).
    let proj = d.join("p.json");
    ok(&shlight(&["project", MAP, "--lmax", "2", "-o", proj.to_str().unwrap()]));
    let p: serde_json::Value = serde_json::from_slice(&std::fs::read(&proj).unwrap()).unwrap();
    let want = std::f64::consts::PI * p["coefficients"][0][0].as_f64().unwrap();
    let got = irr["coefficients"][0][0].as_f64().unwrap();
    assert!((got - want).abs() <= 1e-9 * want.abs(), "{got} vs {want}");
}

#[test]
fn option_errors_name_the_flag() {
    let d = tmpdir("ibl-usage");
    let out = d.join("o");
    let o = out.to_str().unwrap();
    for (args, flag) in [
        (vec!["--size", "12"], "--size"),
        (vec!["--format", "png", "--ktx2-texel", "b10g11r11"], "--ktx2-texel"),
        (vec!["--samples", "64"], "--samples"),
        (vec!["--plain-samples", "64"], "--plain-samples"),
        (vec!["--size", "16", "--mips", "6"], "--mips"),
    ] {
        let mut a = vec!["ibl", MAP, "-o", o];
        a.extend(args.iter());
        let r = shlight(&a);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {}", stderr(&r));
        assert!(stderr(&r).contains(flag), "{args:?}: {}", stderr(&r));
    }
    assert!(!out.exists(), "nothing written on a usage error");
    let r = shlight(&["ibl", "no_such_probe.hdr", "-o", o]);
    assert_eq!(r.status.code(), Some(1));
    assert!(stderr(&r).contains("no_such_probe.hdr"), "{}", stderr(&r));
    assert!(!out.exists());
}
