//! The sample shaders in `crates/export/shaders/` (PRT from the transfer GLB's `_SH_T*`
//! attributes, and an `.shrm` looked up as a 2D array texture) compile: `glslangValidator` for the
//! GLSL (ES 3.00 as written, and for both transfer channel counts), `naga` for the WGSL, each
//! skipped with a note when the tool is absent. A deliberately broken copy must be rejected.
use std::path::{Path, PathBuf};
use std::process::Command;

fn shaders_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders")
}

fn tool(name: &str) -> bool {
    Command::new(name).arg("--version").output().map(|o| o.status.success()).unwrap_or(false)
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shlight-sample-shaders-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Validate `source` as the file `name` (its extension picks the stage / language).
fn validate(source: &str, dir: &Path, name: &str) -> Result<(), String> {
    let f = dir.join(name);
    std::fs::write(&f, source).unwrap();
    let out = if name.ends_with(".wgsl") { Command::new("naga").arg(&f).output() } else { Command::new("glslangValidator").arg(&f).output() }.expect("validator runs");
    if out.status.success() {
        Ok(())
    } else {
        Err(format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
    }
}

fn sample(name: &str) -> String {
    std::fs::read_to_string(shaders_dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Compile sample `name` as it is, or once per entry of `defines` inserted after its precision
/// line (GLSL); check that it states what `must_contain` lists.
fn check(name: &str, defines: &[&str], must_contain: &[&str]) {
    let validator = if name.ends_with(".wgsl") { "naga" } else { "glslangValidator" };
    let src = sample(name);
    for want in must_contain {
        assert!(src.contains(want), "{name} lacks {want:?}");
    }
    if !tool(validator) {
        println!("note: {validator} not found; skipping {name} (apt-get install glslang-tools / cargo install naga-cli)");
        return;
    }
    let dir = scratch(name);
    let variants: Vec<String> = if defines.is_empty() {
        vec![src.clone()]
    } else {
        defines.iter().map(|d| src.replacen("\nprecision highp float;\n", &format!("\nprecision highp float;\n{d}\n"), 1)).collect()
    };
    for (k, v) in variants.iter().enumerate() {
        if let Err(log) = validate(v, &dir, &format!("v{k}_{name}")) {
            panic!("{validator} rejected {name} (variant {k}):\n{log}");
        }
    }
    // The validator really checks: an undefined symbol in the shading code is refused.
    let broken = src.replacen("return ", "return undefined_symbol + ", 1);
    assert!(validate(&broken, &dir, &format!("broken_{name}")).is_err(), "{validator} accepted a broken {name}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn prt_glsl_compiles_for_rgb_and_grey_transfer() {
    check("prt_diffuse.vert", &["#define SHLIGHT_PRT_CHANNELS 3", "#define SHLIGHT_PRT_CHANNELS 1"], &["in vec4 _SH_T0;", "in vec4 _SH_T8;", "#define SHLIGHT_PRT_K 3"]);
}

#[test]
fn prt_wgsl_validates() {
    check("prt_diffuse.wgsl", &[], &["fn vs_rgb(", "fn vs_grey(", "@location(10) t8: vec4<f32>"]);
}

#[test]
fn shrm_glsl_compiles() {
    check("shrm.frag", &[], &["uniform sampler2DArray u_shrm;", "REPEAT", "CLAMP_TO_EDGE"]);
}

#[test]
fn shrm_wgsl_validates() {
    check("shrm.wgsl", &[], &["texture_2d_array<f32>", "textureSampleLevel"]);
}
