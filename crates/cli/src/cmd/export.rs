//! `shlight export`: coefficients in the form an engine wants (three.js, glTF, Unity, shaders).
use crate::common::{read_coeffs, write_result};
use crate::{bail_usage, usage};
use anyhow::{anyhow, Result};
use shlight_export::shader::{check_prefix, Storage};
use shlight_export::unity::UnityImport;
use shlight_export::{export, ExportOptions, Target};
use std::path::PathBuf;

/// Export a coefficient file for an engine: three.js LightProbe (ObjectLoader JSON or an ES
/// module), glTF EXT_lights_image_based, Unity SphericalHarmonicsL2 (+ unity_SH* shader
/// constants), or a GLSL/HLSL/WGSL snippet.
///
/// Every π, sign and axis conversion is listed in docs/formats.md ("Engine exports"). Nine-
/// coefficient targets (threejs, threejs-module, gltf, unity) keep bands 0..2 (higher bands are
/// dropped, with a note on stderr); a 1-channel file is replicated to grey RGB (with a note); other
/// channel counts are an error. Shader snippets are generated for the file's lmax, at most 4
/// (--lmax cuts or pads).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):
  shlight project data/probes/grace_probe.hdr --lmax 2 -o grace.json
  shlight export grace.json --to threejs -o grace.threejs.json
  shlight export grace.json --to threejs-module -o grace_probe.js
  shlight export grace.json --to unity --unity-import unitygltf -o grace.unity.json
  shlight export grace.json --to glsl --name grace > grace.glsl
  shlight export grace.json --to wgsl --name grace --coeffs uniform --wgsl-binding 0,1 --prescaled -o grace.wgsl

Frames: three.js and glTF world vectors are shlight's (right-handed, +y up, -z forward), so the
probe is exported as it is. But three.js samples an equirectangular (lat-long) image with its
centre column toward +x, while shlight's lat-long has its centre column toward -z: a lat-long
shown as a three.js background appears turned by -90 degrees about +y against the probe (a light
at shlight's direction d appears at R_y(-90 deg) d). To line the probe up with such a background,
export the output of `shlight rotate grace.json --rotate axis-angle:0,1,0,-90 -o turned.json`.
Unity is left-handed: --unity-import names how the scene's glTF was imported (UniGLTF flips z,
UnityGLTF and VGltf flip x; the two differ by a 180 degree turn about y).")]
pub struct Args {
    /// Coefficient file (radiance, as `shlight project` writes; irradiance files are accepted too).
    input: PathBuf,
    /// Target format.
    #[arg(long = "to", value_enum)]
    to: TargetArg,
    /// Output file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Shader targets: cut or zero-extend the coefficients to this lmax (0..=4) first [default: the file's lmax].
    #[arg(long)]
    lmax: Option<usize>,
    /// Name of the light or probe (threejs, gltf: its name); for shaders the prefix of every
    /// global identifier (NAME_irradiance, NAME_COEFFS, ...), so that two probes can live in one
    /// shader: letters, digits and '_' [default: shlight].
    #[arg(long)]
    name: Option<String>,
    /// Shader targets: the coefficients as a constant array in the code, or a uniform array the
    /// application sets (the probe's values are listed in a comment) [default: const].
    #[arg(long = "coeffs", value_enum, value_name = "STORAGE")]
    coeffs: Option<StorageArg>,
    /// Shader targets: pre-scaled coefficients, A_l/pi and the basis constants folded in (E/pi =
    /// sum s_i p_i(n) on integer polynomials, the form of Filament cmgen --sh-shader); gives
    /// NAME_irradiance and NAME_diffuse only [default: off, radiance coefficients].
    #[arg(long)]
    prescaled: bool,
    /// WGSL with --coeffs uniform: @group(G) @binding(B) of the uniform array [default: 0,0].
    #[arg(long, value_name = "G,B")]
    wgsl_binding: Option<String>,
    /// Unity: the glTF importer of the scene, whose axis flip the export follows: unigltf
    /// (x, y, -z) or unitygltf (-x, y, z; also VGltf) [default: unigltf].
    #[arg(long, value_enum, value_name = "IMPORTER")]
    unity_import: Option<UnityImportArg>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum TargetArg {
    /// three.js LightProbe (Object3D.toJSON format; radiance SH, three's basis = ours).
    Threejs,
    /// three.js ES module: `new LightProbe(new SphericalHarmonics3().fromArray([...]))`, default export.
    ThreejsModule,
    /// glTF EXT_lights_image_based light object only (irradianceCoefficients: irradiance,
    /// Condon–Shortley basis), to paste into a document; `shlight ibl MAP -o DIR --format gltf`
    /// writes a complete, loadable document with the specular images.
    Gltf,
    /// Unity SphericalHarmonicsL2 sh[rgb, 9] and unity_SHAr..unity_SHC (ShadeSH9 = E/π, frame per --unity-import).
    Unity,
    /// GLSL snippet: NAME_radiance, NAME_irradiance, NAME_diffuse.
    Glsl,
    /// HLSL snippet: NAME_radiance, NAME_irradiance, NAME_diffuse.
    Hlsl,
    /// WGSL snippet: NAME_radiance, NAME_irradiance, NAME_diffuse.
    Wgsl,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum StorageArg {
    /// A constant array in the code.
    Const,
    /// A uniform array (GLSL uniform vec3[n]; HLSL cbuffer float4[n]; WGSL var<uniform> array<vec4<f32>, n>).
    Uniform,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum UnityImportArg {
    /// UniGLTF / UniVRM: glTF (x, y, z) is Unity (x, y, -z).
    Unigltf,
    /// UnityGLTF and VGltf: glTF (x, y, z) is Unity (-x, y, z).
    Unitygltf,
}

impl From<TargetArg> for Target {
    fn from(t: TargetArg) -> Target {
        match t {
            TargetArg::Threejs => Target::ThreeJs,
            TargetArg::ThreejsModule => Target::ThreeJsModule,
            TargetArg::Gltf => Target::Gltf,
            TargetArg::Unity => Target::Unity,
            TargetArg::Glsl => Target::Glsl,
            TargetArg::Hlsl => Target::Hlsl,
            TargetArg::Wgsl => Target::Wgsl,
        }
    }
}

/// `G,B` of `--wgsl-binding`.
fn parse_binding(s: &str) -> Result<(u32, u32)> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [g, b] => match (g.parse::<u32>(), b.parse::<u32>()) {
            (Ok(g), Ok(b)) => Ok((g, b)),
            _ => Err(usage!("--wgsl-binding {s}: expected two non-negative integers GROUP,BINDING, e.g. 0,1")),
        },
        _ => Err(usage!("--wgsl-binding {s}: expected GROUP,BINDING, e.g. 0,1")),
    }
}

/// The options a target does not use are usage errors that say which target uses them.
fn check_options(a: &Args, target: Target) -> Result<()> {
    if !target.is_shader() {
        let shader_only = [
            (a.lmax.is_some(), "--lmax"),
            (a.coeffs.is_some(), "--coeffs"),
            (a.prescaled, "--prescaled"),
            (a.wgsl_binding.is_some(), "--wgsl-binding"),
        ];
        if let Some((_, flag)) = shader_only.iter().find(|(given, _)| *given) {
            let hint = if *flag == "--lmax" { format!(" ({target} always holds lmax 2, 9 coefficients)") } else { String::new() };
            bail_usage!("{flag} applies to the shader targets (--to glsl, hlsl or wgsl), not --to {target}{hint}");
        }
    }
    if a.unity_import.is_some() && target != Target::Unity {
        bail_usage!("--unity-import applies to --to unity only, not --to {target}");
    }
    if a.wgsl_binding.is_some() && target.is_shader() {
        if target != Target::Wgsl {
            bail_usage!("--wgsl-binding applies to --to wgsl only, not --to {target}");
        }
        if !matches!(a.coeffs, Some(StorageArg::Uniform)) {
            bail_usage!("--wgsl-binding applies to a uniform array: add --coeffs uniform (a constant array has no binding)");
        }
    }
    if target.is_shader() {
        if let Some(n) = &a.name {
            check_prefix(n).map_err(|e| usage!("--name: {e}"))?;
        }
    }
    Ok(())
}

pub fn run(a: Args) -> Result<()> {
    let target: Target = a.to.into();
    check_options(&a, target)?;
    let wgsl_binding = a.wgsl_binding.as_deref().map(parse_binding).transpose()?;
    let file = read_coeffs(&a.input)?;
    let opts = ExportOptions {
        lmax: a.lmax,
        name: a.name,
        storage: match a.coeffs {
            Some(StorageArg::Uniform) => Storage::Uniform,
            _ => Storage::Constant,
        },
        prescaled: a.prescaled,
        wgsl_binding,
        unity_import: match a.unity_import {
            Some(UnityImportArg::Unitygltf) => UnityImport::UnityGltf,
            _ => UnityImport::UniGltf,
        },
    };
    let out = export(target, &file, &opts).map_err(|e| anyhow!("{}: {e}", a.input.display()))?;
    for n in &out.notes {
        eprintln!("shlight: note: {}: {n}", a.input.display());
    }
    if matches!(target, Target::Gltf) {
        eprintln!(
            "shlight: note: this is the light object alone, without the specularImages the extension requires (Babylon.js refuses a document without them); `shlight ibl MAP -o DIR --format gltf` writes a complete document from the map"
        );
    }
    write_result(a.output.as_deref(), out.text.as_bytes(), &format!("{target} export"))
}
