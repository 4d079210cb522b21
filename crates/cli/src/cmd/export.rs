//! `shlight export`: coefficients in the form an engine wants (three.js, glTF, Unity, shaders).
use crate::common::{read_coeffs, write_output};
use anyhow::{anyhow, Result};
use shlight_export::{export, ExportOptions, Target};
use std::path::PathBuf;

/// Export a coefficient file for an engine: three.js LightProbe JSON, glTF EXT_lights_image_based,
/// Unity SphericalHarmonicsL2 (+ unity_SH* shader constants), or a GLSL/HLSL/WGSL snippet.
///
/// Every π, sign and axis conversion is listed in docs/formats.md ("Engine exports"). Nine-
/// coefficient targets (threejs, gltf, unity) keep bands 0..2 (higher bands are dropped, with a
/// note on stderr); a 1-channel file is replicated to grey RGB (with a note); other channel counts
/// are an error. Shader snippets are generated for the file's lmax, at most 4 (--lmax cuts).
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  shlight export probe.json --to threejs -o probe.threejs.json\n  shlight export probe.json --to unity -o probe.unity.json\n  shlight export probe.json --to glsl --lmax 2 > sh_lighting.glsl")]
pub struct Args {
    /// Coefficient file (radiance, as `shlight project` writes; irradiance files are accepted too).
    input: PathBuf,
    /// Target format.
    #[arg(long = "to", value_enum)]
    to: TargetArg,
    /// Output file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Shader targets: cut or zero-extend the coefficients to this lmax (0..=4) first.
    #[arg(long)]
    lmax: Option<usize>,
    /// Name of the light or probe written into the export (default "shlight").
    #[arg(long)]
    name: Option<String>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum TargetArg {
    /// three.js LightProbe (Object3D.toJSON format; radiance SH, three's basis = ours).
    Threejs,
    /// glTF EXT_lights_image_based light (irradianceCoefficients: irradiance, Condon–Shortley basis).
    Gltf,
    /// Unity SphericalHarmonicsL2 sh[rgb, 9] and unity_SHAr..unity_SHC (ShadeSH9 = E/π, z flipped).
    Unity,
    /// GLSL snippet: shlight_radiance, shlight_irradiance, shlight_diffuse.
    Glsl,
    /// HLSL snippet: shlight_radiance, shlight_irradiance, shlight_diffuse.
    Hlsl,
    /// WGSL snippet: shlight_radiance, shlight_irradiance, shlight_diffuse.
    Wgsl,
}

impl From<TargetArg> for Target {
    fn from(t: TargetArg) -> Target {
        match t {
            TargetArg::Threejs => Target::ThreeJs,
            TargetArg::Gltf => Target::Gltf,
            TargetArg::Unity => Target::Unity,
            TargetArg::Glsl => Target::Glsl,
            TargetArg::Hlsl => Target::Hlsl,
            TargetArg::Wgsl => Target::Wgsl,
        }
    }
}

pub fn run(a: Args) -> Result<()> {
    let target: Target = a.to.into();
    if a.lmax.is_some() && target.is_nine_coefficient() {
        eprintln!("shlight: note: --lmax applies to shader targets only; {target} always holds lmax 2 (9 coefficients)");
    }
    let file = read_coeffs(&a.input)?;
    let opts = ExportOptions { lmax: a.lmax, name: a.name, ..Default::default() };
    let out = export(target, &file, &opts).map_err(|e| anyhow!("{}: {e}", a.input.display()))?;
    for n in &out.notes {
        eprintln!("shlight: note: {}: {n}", a.input.display());
    }
    write_output(a.output.as_deref(), out.text.as_bytes())
}
