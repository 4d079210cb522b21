//! glTF `EXT_lights_image_based`: the `irradianceCoefficients` of an image-based light.
//!
//! The extension says only "spherical harmonic coefficients for irradiance up to l=2 … a 9x3
//! array" and cites Ramamoorthi & Hanrahan. Its reference implementation, the Babylon.js glTF
//! loader, reads the nine rows into `SphericalHarmonics` (`l00, l1_1, l10, l11, l2_2, l2_1, l20,
//! l21, l22`), multiplies by `intensity`, divides by π (`convertIrradianceToLambertianRadiance`)
//! and evaluates them with its basis constants, which carry the **Condon–Shortley phase**
//! (`−√(3/4π)·y`, `√(3/4π)·z`, `−√(3/4π)·x`, `√(15/4π)·xy`, `−√(15/4π)·yz`, `√(5/16π)·(3z²−1)`,
//! `−√(15/4π)·xz`, `√(15/16π)·(x²−y²)`). So each row is an **irradiance** coefficient
//! `E_i = Â_l L_i` (no 1/π; `Â = π, 2π/3, π/4`) in that basis:
//!
//! `irradianceCoefficients[i] = (−1)^|m| · Â_l · L_i`,
//!
//! in glTF's frame (right-handed, +y up, the frame of the extension's cube faces), which is ours:
//! no axis change. `rotation` is written as the identity and `intensity` as 1.
//!
//! [`export`] writes a fragment without the required `specularImages`; [`ibl_document`] writes
//! the complete document (`shlight ibl --format gltf`), in the frame Babylon's default
//! left-handed scene needs: the lighting mirrored in x (see [`babylon_irradiance_rows`] and
//! `docs/formats.md`, "Image-based lighting").
use crate::convention::{ahat, condon_shortley_sign, reflect_x_sign};
use crate::json::{self, num, obj, to_pretty, val, J};
use crate::ExportError;
use serde_json::{json, Value};
use shlight_sh::ShCoeffs;

pub const EXTENSION: &str = "EXT_lights_image_based";

/// Export nine RGB radiance coefficients as a glTF fragment declaring one image-based light.
/// `specularImages` and `specularImageSize`, which the extension also requires, are not SH data:
/// the fragment says so in the light's `extras` for the user to add them.
pub fn export(rgb: &ShCoeffs, name: &str) -> String {
    assert!(rgb.lmax() == 2 && rgb.channels() == 3, "prepared by the caller");
    let rows: Vec<Vec<f64>> = (0..9)
        .map(|i| {
            let f = condon_shortley_sign(i) * ahat(i);
            rgb.coeff(i).iter().map(|v| num(f * v)).collect()
        })
        .collect();
    let light = obj(vec![
        ("name", val(name)),
        ("intensity", val(1.0)),
        ("rotation", val(json!([0.0, 0.0, 0.0, 1.0]))),
        ("irradianceCoefficients", val(rows)),
        (
            "extras",
            obj(vec![(
                "shlight",
                obj(vec![
                    ("quantity", val("irradiance E_lm = A_l L_lm (A_0 = pi, A_1 = 2pi/3, A_2 = pi/4), no 1/pi")),
                    ("basis", val("real SH with the Condon-Shortley phase (Babylon.js order l00, l1-1, l10, l11, l2-2, l2-1, l20, l21, l22)")),
                    ("frame", val("glTF: right-handed, +y up")),
                    ("todo", val("add specularImages and specularImageSize (required by the extension)")),
                ]),
            )]),
        ),
    ]);
    let v = obj(vec![
        ("extensionsUsed", val(json!([EXTENSION]))),
        ("extensions", obj(vec![(EXTENSION, obj(vec![("lights", J::Arr(vec![light]))]))])),
    ]);
    to_pretty(&v)
}

/// Parse `irradianceCoefficients` back into radiance coefficients in our basis (lmax 2, RGB),
/// multiplied by the light's `intensity`. Accepts a whole glTF (its first light, or the one the
/// first scene references), the extension object, or a light object. A `rotation` other than the
/// identity is refused (it would have to be applied to the coefficients).
pub fn import(text: &str) -> Result<ShCoeffs, ExportError> {
    let v = json::parse(text)?;
    let light = find_light(&v)?;
    let rows = light
        .get("irradianceCoefficients")
        .ok_or_else(|| ExportError::Parse("the light has no \"irradianceCoefficients\"".into()))?;
    let e = json::matrix(rows, 9, 3, "\"irradianceCoefficients\"")?;
    let intensity = match light.get("intensity") {
        Some(i) => json::number(i, "\"intensity\"")?,
        None => 1.0,
    };
    if let Some(r) = light.get("rotation") {
        let q = json::numbers(r, 4, "\"rotation\"")?;
        let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
        let identity = n > 0.0 && (q[3].abs() / n - 1.0).abs() < 1e-12 && q[..3].iter().all(|v| (v / n).abs() < 1e-6);
        if !identity {
            return Err(ExportError::Parse(format!(
                "the light's \"rotation\" {q:?} is not the identity; shlight imports unrotated lights only"
            )));
        }
    }
    let mut data = Vec::with_capacity(27);
    for i in 0..9 {
        let f = intensity * condon_shortley_sign(i) / ahat(i);
        data.extend(e[3 * i..3 * i + 3].iter().map(|v| f * v));
    }
    Ok(ShCoeffs::from_vec(2, 3, data).expect("27 values"))
}

fn find_light(v: &Value) -> Result<&serde_json::Map<String, Value>, ExportError> {
    let obj = v.as_object().ok_or_else(|| ExportError::Parse("expected a JSON object (glTF, extension or light)".into()))?;
    if obj.contains_key("irradianceCoefficients") {
        return Ok(obj);
    }
    let ext = match obj.get("extensions").and_then(|e| e.get(EXTENSION)) {
        Some(e) => e,
        None if obj.contains_key("lights") => v,
        None => return Err(ExportError::Parse(format!("no \"extensions\".\"{EXTENSION}\" object"))),
    };
    let lights = ext
        .get("lights")
        .and_then(Value::as_array)
        .ok_or_else(|| ExportError::Parse(format!("\"{EXTENSION}\" has no \"lights\" array")))?;
    // The light the first scene references, if any; else the first.
    let index = obj
        .get("scenes")
        .and_then(|s| s.get(0))
        .and_then(|s| s.get("extensions"))
        .and_then(|e| e.get(EXTENSION))
        .and_then(|e| e.get("light"))
        .and_then(Value::as_u64)
        .unwrap_or(0) as usize;
    lights
        .get(index)
        .and_then(Value::as_object)
        .ok_or_else(|| ExportError::Parse(format!("\"{EXTENSION}\".\"lights\" has no light {index}")))
}

/// A complete `EXT_lights_image_based` document: the `.gltf` text and its RGBD PNG images
/// (file name, bytes), named relative to the document.
#[derive(Clone, Debug)]
pub struct IblDocument {
    pub gltf: String,
    pub images: Vec<(String, Vec<u8>)>,
}

/// Which of our faces (OpenGL orientation, our frame) fills each of the extension's face slots
/// `+X −X +Y −Y +Z −Z` once the map is mirrored in x ([`ibl_document`]): ±X exchange, the others
/// stay, and every face is stored mirrored left–right.
pub const MIRRORED_FACE_SOURCE: [usize; 6] = [1, 0, 2, 3, 4, 5];

/// The `irradianceCoefficients` rows Babylon.js lights a glTF mesh with exactly as shlight does:
/// `row_i = (−1)^|m| · s_i · Â_l · L_i` (`s_i` the x reflection [`reflect_x_sign`]; radiance
/// `L_i` in our basis and frame, lmax 2, RGB): the irradiance of the lighting mirrored in x, in
/// the Condon–Shortley basis.
///
/// Why: Babylon's loader divides the rows by π (`convertIrradianceToLambertianRadiance`) and its
/// PBR materials (default `brdf.useSphericalHarmonics`) evaluate them with the basis constants
/// (`preScaledHarmonics`, shader `computeEnvironmentIrradiance`), giving `E/π` — so a row is an
/// irradiance coefficient. Babylon's default scene is left-handed and the loader hangs the glTF
/// nodes under a `__root__` turned 180° about y and scaled by (1, 1, −1): a glTF normal (x, y, z)
/// becomes (−x, y, z) in the world where the environment is evaluated, a reflection that no
/// `rotation` quaternion can undo. Writing the lighting mirrored in x cancels it.
pub fn babylon_irradiance_rows(rgb: &ShCoeffs) -> Vec<Vec<f64>> {
    assert!(rgb.lmax() >= 2 && rgb.channels() == 3, "prepared by the caller");
    (0..9)
        .map(|i| {
            let f = condon_shortley_sign(i) * reflect_x_sign(i) * ahat(i);
            rgb.coeff(i).iter().map(|v| num(f * v)).collect()
        })
        .collect()
}

/// The whole glTF document of an image-based light: `chain`'s mips as RGBD PNG faces in the
/// frame Babylon.js's default (left-handed) scene needs, the irradiance rows of
/// [`babylon_irradiance_rows`], `rotation` identity, `intensity` 1, `specularImageSize` the size
/// of mip 0, one scene referencing the light. Images are named `{stem}_m{k}_{px…nz}.png`.
pub fn ibl_document(chain: &crate::ibl::Chain, name: &str, stem: &str) -> Result<IblDocument, ExportError> {
    let rgb = chain.radiance_sh.with_lmax(2).map_err(|e| ExportError::Value(e.to_string()))?;
    if rgb.channels() != 3 {
        return Err(ExportError::Channels { got: rgb.channels() });
    }
    let mut images = Vec::new();
    let mut image_json = Vec::new();
    let mut specular: Vec<Vec<usize>> = Vec::new();
    for (k, level) in chain.levels.iter().enumerate() {
        let mut slots = Vec::new();
        for (slot, src) in MIRRORED_FACE_SOURCE.iter().enumerate() {
            let file = crate::ibl::output::face_name(stem, k, slot, "png");
            images.push((file.clone(), crate::rgbd::encode_png(&level.faces[*src], true)?));
            slots.push(image_json.len());
            image_json.push(obj(vec![("uri", val(file)), ("mimeType", val("image/png"))]));
        }
        specular.push(slots);
    }
    let light = obj(vec![
        ("name", val(name)),
        ("intensity", val(1.0)),
        ("rotation", val(json!([0.0, 0.0, 0.0, 1.0]))),
        ("irradianceCoefficients", val(babylon_irradiance_rows(&rgb))),
        ("specularImageSize", val(chain.levels[0].size())),
        ("specularImages", val(specular)),
        (
            "extras",
            obj(vec![(
                "shlight",
                obj(vec![
                    ("irradianceCoefficients", val("irradiance E_lm = A_l L_lm (A_0 = pi, A_1 = 2pi/3, A_2 = pi/4) of the lighting mirrored in x, real SH with the Condon-Shortley phase (Babylon.js order l00, l1-1, l10, l11, l2-2, l2-1, l20, l21, l22)")),
                    ("frame", val("the glTF frame mirrored in x (x -> -x), as Babylon.js's default left-handed scene sees glTF content; specular faces: +X/-X exchanged and each face mirrored left-right")),
                    ("specular", val("GGX split-sum prefiltered radiance, mip k at roughness k/(mips-1), alpha = roughness^2, RGBD PNG")),
                ]),
            )]),
        ),
    ]);
    let doc = obj(vec![
        ("asset", obj(vec![("version", val("2.0")), ("generator", val(format!("shlight {}", env!("CARGO_PKG_VERSION"))))])),
        ("extensionsUsed", val(json!([EXTENSION]))),
        ("extensions", obj(vec![(EXTENSION, obj(vec![("lights", J::Arr(vec![light]))]))])),
        ("scene", val(0)),
        ("scenes", J::Arr(vec![obj(vec![("name", val(name)), ("extensions", obj(vec![(EXTENSION, obj(vec![("light", val(0))]))]))])])),
        ("images", J::Arr(image_json)),
    ]);
    Ok(IblDocument { gltf: to_pretty(&doc), images })
}
