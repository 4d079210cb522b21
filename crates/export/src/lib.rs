//! # shlight-export: SH lighting in the form an engine wants
//!
//! Converts a shlight coefficient file (radiance SH in our conventions: real SH **without** the
//! Condon–Shortley phase, index `l(l+1)+m`, world right-handed with +y up and −z forward, SH polar
//! axis z) into:
//!
//! | [`Target`] | what | quantity | basis / frame change |
//! |---|---|---|---|
//! | `threejs` | `LightProbe.toJSON()` object (`SphericalHarmonics3`, 9 × RGB) | radiance `L_i` | none (three's basis and frame are ours) |
//! | `threejs-module` | an ES module: `new LightProbe(new SphericalHarmonics3().fromArray([...]))` | radiance `L_i` | none |
//! | `gltf` | `EXT_lights_image_based` light, `irradianceCoefficients` (9 × RGB) | irradiance `E_i = Â_l L_i` | Condon–Shortley sign `(−1)^|m|`; frame unchanged |
//! | `unity` | `SphericalHarmonicsL2` `sh[rgb, 9]` + the 7 `unity_SH*` shader constants | `ShadeSH9 = E/π`: `s_i = Â_l/π · K_i · L_i` | left-handed: z flipped `(−1)^(l+m)` (UniGLTF, default) or x flipped (UnityGLTF, VGltf) |
//! | `glsl`, `hlsl`, `wgsl` | a self-contained snippet: `P_radiance`, `P_irradiance`, `P_diffuse` (prefix `P` from the name) | radiance (constant or uniform), `Â_l` in code; or pre-scaled `Â_l/π · K_i · L_i` | none (our frame) |
//!
//! Every factor is stated in `docs/formats.md` ("Engine exports") and tested by a round trip:
//! each target has an importer ([`import`]) that parses the exported text back into radiance
//! coefficients in our frame.
//!
//! Nine-coefficient targets take `lmax = 2`: higher bands are cut (with a note), lower ones
//! zero-padded. RGB targets need 3 channels; 1 channel is replicated to grey (with a note).
//! Shader snippets are straight-line code generated for the file's `lmax`, which must be ≤ 4
//! ([`MAX_SHADER_LMAX`]); [`ExportOptions::lmax`] cuts or pads first.
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::ShCoeffs;
use std::fmt;

pub mod convention;
pub mod gltf;
pub mod ibl;
mod json;
pub mod ktx2;
pub mod rgbd;
pub mod shader;
pub mod threejs;
pub mod unity;

/// The highest `lmax` a shader snippet is generated for.
pub const MAX_SHADER_LMAX: usize = 4;

/// An engine format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    ThreeJs,
    ThreeJsModule,
    Gltf,
    Unity,
    Glsl,
    Hlsl,
    Wgsl,
}

impl Target {
    pub const ALL: [Target; 7] = [Target::ThreeJs, Target::ThreeJsModule, Target::Gltf, Target::Unity, Target::Glsl, Target::Hlsl, Target::Wgsl];

    /// The name used on the command line (`--to NAME`).
    pub fn name(self) -> &'static str {
        match self {
            Target::ThreeJs => "threejs",
            Target::ThreeJsModule => "threejs-module",
            Target::Gltf => "gltf",
            Target::Unity => "unity",
            Target::Glsl => "glsl",
            Target::Hlsl => "hlsl",
            Target::Wgsl => "wgsl",
        }
    }

    /// Parse a target name (as [`Target::name`]; case-insensitive).
    pub fn from_name(s: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name().eq_ignore_ascii_case(s))
    }

    /// Whether the target holds exactly nine coefficients (`lmax = 2`).
    pub fn is_nine_coefficient(self) -> bool {
        matches!(self, Target::ThreeJs | Target::ThreeJsModule | Target::Gltf | Target::Unity)
    }

    /// Whether the target is a shader snippet.
    pub fn is_shader(self) -> bool {
        !self.is_nine_coefficient()
    }
}

impl fmt::Display for Target {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Choices beyond the target.
#[derive(Clone, Debug, Default)]
pub struct ExportOptions {
    /// Shader targets only: cut (with a note) or zero-extend to this `lmax` (≤ [`MAX_SHADER_LMAX`])
    /// before generating code. `None`: the file's `lmax`. Ignored by nine-coefficient targets.
    pub lmax: Option<usize>,
    /// A name for the light or probe (`name` in three.js and glTF); in shaders the prefix of every
    /// global identifier (`sky` → `sky_irradiance`, `SKY_COEFFS`), so two probes can share one
    /// shader (see [`shader::check_prefix`]). `None`: "shlight".
    pub name: Option<String>,
    /// Shader targets: a constant array (default) or a uniform the application fills.
    pub storage: shader::Storage,
    /// Shader targets: pre-scaled coefficients (`Â_l/π` and the basis constants folded in).
    pub prescaled: bool,
    /// WGSL with uniform storage: `@group(G) @binding(B)`; `None`: (0, 0).
    pub wgsl_binding: Option<(u32, u32)>,
    /// Unity: the axis conversion of the scene's glTF importer (default UniGLTF's z flip).
    pub unity_import: unity::UnityImport,
}

/// The exported text and what the user should be told about it (truncation, grey replication…).
#[derive(Clone, Debug, PartialEq)]
pub struct Exported {
    pub text: String,
    pub notes: Vec<String>,
}

/// Why an export or import failed. Messages are sentences for a user; the CLI adds the file name.
#[derive(Clone, Debug, PartialEq)]
pub enum ExportError {
    /// The coefficients have a channel count an RGB target cannot take.
    Channels { got: usize },
    /// Too high an `lmax` for a shader snippet.
    Lmax { lmax: usize, max: usize },
    /// The file describes something other than radiance or irradiance.
    Quantity(String),
    /// A value the target cannot represent (e.g. beyond f32 range in a shader).
    Value(String),
    /// Text given to an importer is not what the exporter writes.
    Parse(String),
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportError::Channels { got } => write!(
                f,
                "the coefficients have {got} channels, but engine exports are RGB: they need 3 channels (or 1, replicated to grey)"
            ),
            ExportError::Lmax { lmax, max } => write!(
                f,
                "shader snippets are generated for lmax <= {max}, but the coefficients have lmax {lmax} (pass --lmax {max} to cut them)"
            ),
            ExportError::Quantity(q) => write!(
                f,
                "the coefficients describe \"{q}\", but engine exports need radiance (or irradiance) coefficients"
            ),
            ExportError::Value(s) | ExportError::Parse(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for ExportError {}

/// Export a coefficient file to `target`.
///
/// The file's `quantity` must be `radiance` (as `shlight project` writes) or `irradiance`
/// (`E_lm = Â_l L_lm`; converted back to radiance by dividing by `Â_l`, which needs the bands with
/// `Â_l = 0`, odd l ≥ 3, to be zero).
pub fn export(target: Target, file: &CoeffsFile, opts: &ExportOptions) -> Result<Exported, ExportError> {
    let mut notes = Vec::new();
    let lmax = if target.is_nine_coefficient() {
        2
    } else {
        let l = opts.lmax.unwrap_or(file.coeffs.lmax());
        if l > MAX_SHADER_LMAX {
            return Err(ExportError::Lmax { lmax: l, max: MAX_SHADER_LMAX });
        }
        l
    };
    let rgb = prepare_rgb(file, lmax, &mut notes)?;
    let name = opts.name.as_deref().unwrap_or("shlight");
    let text = match target {
        Target::ThreeJs => threejs::export(&rgb, name),
        Target::ThreeJsModule => threejs::export_module(&rgb, name, file.source.as_deref()),
        Target::Gltf => gltf::export(&rgb, name),
        Target::Unity => unity::export(&rgb, opts.unity_import),
        Target::Glsl | Target::Hlsl | Target::Wgsl => {
            let so = shader::ShaderOptions {
                name,
                storage: opts.storage,
                prescaled: opts.prescaled,
                wgsl_binding: opts.wgsl_binding.unwrap_or((0, 0)),
                source: file.source.as_deref(),
            };
            shader::export(target, &rgb, &so)?
        }
    };
    Ok(Exported { text, notes })
}

/// Parse text written by [`export`] for `target` back into radiance coefficients in our frame
/// (3 channels; `lmax` 2 for nine-coefficient targets, the snippet's `lmax` for shaders).
/// Applies the target's stored intensity, where it has one.
pub fn import(target: Target, text: &str) -> Result<ShCoeffs, ExportError> {
    match target {
        Target::ThreeJs => threejs::import(text),
        Target::ThreeJsModule => threejs::import_module(text),
        Target::Gltf => gltf::import(text),
        Target::Unity => unity::import(text),
        Target::Glsl | Target::Hlsl | Target::Wgsl => shader::import(target, text),
    }
}

/// Radiance, three channels, cut or padded to `lmax`: the common input of every exporter.
fn prepare_rgb(file: &CoeffsFile, lmax: usize, notes: &mut Vec<String>) -> Result<ShCoeffs, ExportError> {
    let c = &file.coeffs;
    if lmax < c.lmax() {
        notes.push(format!(
            "the coefficients have lmax {} ({} per channel); exporting bands 0..={lmax} only ({} per channel), higher bands are dropped",
            c.lmax(),
            c.num_coeffs(),
            (lmax + 1) * (lmax + 1)
        ));
    }
    let cut = c.with_lmax(lmax).map_err(|e| ExportError::Value(e.to_string()))?;
    let radiance = match file.quantity.as_str() {
        "radiance" => cut,
        "irradiance" => irradiance_to_radiance(&cut, notes)?,
        other => return Err(ExportError::Quantity(other.to_string())),
    };
    match radiance.channels() {
        3 => Ok(radiance),
        1 => {
            notes.push("the coefficients have 1 channel; replicating it to grey RGB".into());
            let data: Vec<f64> = radiance.as_slice().iter().flat_map(|v| [*v, *v, *v]).collect();
            Ok(ShCoeffs::from_vec(lmax, 3, data).expect("sizes match"))
        }
        got => Err(ExportError::Channels { got }),
    }
}

/// `L_i = E_i / Â_l`; bands with `Â_l = 0` must be zero (no irradiance has them).
fn irradiance_to_radiance(e: &ShCoeffs, notes: &mut Vec<String>) -> Result<ShCoeffs, ExportError> {
    let mut out = e.clone();
    if e.lmax() >= 3 {
        notes.push("the input is irradiance: radiance bands with Â_l = 0 (odd l >= 3) cannot be recovered and are exported as 0".into());
    }
    for i in 0..e.num_coeffs() {
        let a = convention::ahat(i);
        for v in out.coeff_mut(i) {
            if a == 0.0 {
                if *v != 0.0 {
                    let (l, _) = shlight_sh::sh_lm(i);
                    return Err(ExportError::Value(format!(
                        "irradiance coefficients cannot have a non-zero band {l} (the clamped cosine has no band {l}), so radiance cannot be recovered"
                    )));
                }
            } else {
                *v /= a;
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(lmax: usize, channels: usize, quantity: &str) -> CoeffsFile {
        let n = (lmax + 1) * (lmax + 1) * channels;
        let c = ShCoeffs::from_vec(lmax, channels, (0..n).map(|k| 0.1 * k as f64 - 0.7).collect()).unwrap();
        CoeffsFile::new(c, quantity)
    }

    #[test]
    fn names_roundtrip() {
        for t in Target::ALL {
            assert_eq!(Target::from_name(t.name()), Some(t));
        }
        assert_eq!(Target::from_name("GLTF"), Some(Target::Gltf));
        assert_eq!(Target::from_name("babylon"), None);
    }

    #[test]
    fn channels_lmax_quantity_rules() {
        let opts = ExportOptions::default();
        let e = export(Target::Unity, &file(3, 3, "radiance"), &opts).unwrap();
        assert_eq!(e.notes.len(), 1);
        assert!(e.notes[0].contains("lmax 3"), "{:?}", e.notes);
        let e = export(Target::ThreeJs, &file(1, 1, "radiance"), &opts).unwrap();
        assert_eq!(e.notes.len(), 1);
        assert!(e.notes[0].contains("grey"));
        let got = import(Target::ThreeJs, &e.text).unwrap();
        assert_eq!(got.lmax(), 2);
        for i in 0..9 {
            let want = if i < 4 { file(1, 1, "radiance").coeffs.get(i, 0) } else { 0.0 };
            for k in 0..3 {
                assert!((got.get(i, k) - want).abs() < 1e-15);
            }
        }
        assert_eq!(export(Target::Gltf, &file(2, 2, "radiance"), &opts).unwrap_err(), ExportError::Channels { got: 2 });
        assert!(matches!(export(Target::Glsl, &file(5, 3, "radiance"), &opts), Err(ExportError::Lmax { lmax: 5, max: 4 })));
        let cut = ExportOptions { lmax: Some(4), ..Default::default() };
        assert!(export(Target::Glsl, &file(5, 3, "radiance"), &cut).unwrap().notes[0].contains("lmax 5"));
        assert!(matches!(export(Target::Wgsl, &file(2, 3, "transfer"), &opts), Err(ExportError::Quantity(_))));
    }

    #[test]
    fn irradiance_input_is_converted_back() {
        let rad = file(2, 3, "radiance");
        let irr = CoeffsFile::new(shlight_sh::zonal::irradiance(&rad.coeffs), "irradiance");
        let a = export(Target::Unity, &rad, &ExportOptions::default()).unwrap();
        let b = export(Target::Unity, &irr, &ExportOptions::default()).unwrap();
        let (ca, cb) = (import(Target::Unity, &a.text).unwrap(), import(Target::Unity, &b.text).unwrap());
        for (x, y) in ca.as_slice().iter().zip(cb.as_slice()) {
            assert!((x - y).abs() < 1e-12);
        }
        // Band 3 of an irradiance must vanish.
        let mut bad = shlight_sh::zonal::irradiance(&file(3, 3, "radiance").coeffs);
        bad.coeff_mut(10)[0] = 1.0;
        let err = export(Target::Glsl, &CoeffsFile::new(bad, "irradiance"), &ExportOptions::default()).unwrap_err();
        assert!(err.to_string().contains("band 3"), "{err}");
    }
}
