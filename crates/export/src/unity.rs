//! Unity: `UnityEngine.Rendering.SphericalHarmonicsL2` (`sh[rgb, coefficient]`) and the seven
//! shader constants `unity_SHAr … unity_SHC` that built-in `ShadeSH9` (and SRP's `SampleSH9`) read.
//!
//! **What Unity stores.** The coefficients are pre-multiplied for the polynomial evaluation of
//! Sloan's "Stupid SH Tricks" (appendix A10), which Unity's docs cite: with the constant packing
//! `SHAr = (s3, s1, s2, s0 − s6)`, `SHBr = (s4, s5, 3·s6, s7)`, `SHC = (s8_r, s8_g, s8_b, 1)`,
//! `ShadeSH9(n) = SHA·(n, 1) + SHB·(xy, yz, z², zx) + SHC.rgb·(x² − y²)`
//! `= s0 + s1 y + s2 z + s3 x + s4 xy + s5 yz + s6 (3z² − 1) + s7 xz + s8 (x² − y²)`.
//! Unity multiplies `ShadeSH9` by albedo with no 1/π (its lights carry the π: a uniform sky of
//! radiance c gives ShadeSH9 = c), so `ShadeSH9(n) = E(n)/π`, the Lambertian exit radiance for
//! white albedo. Hence, with `K_i` the constant of our basis polynomial ([`POLY_CONST`]),
//!
//! `s_i = (−1)^(l+m) · (Â_l / π) · K_i · L_i`:
//! `s0 = 0.282095 L0`, `s1 = 0.325735 L1`, `s2 = −0.325735 L2`, `s3 = 0.325735 L3`,
//! `s4 = 0.273137 L4`, `s5 = −0.273137 L5`, `s6 = 0.078848 L6`, `s7 = −0.273137 L7`,
//! `s8 = 0.136569 L8` (`1/(2√π)`, `1/√(3π)`, `√15/(8√π)`, `√5/(16√π)`, `√15/(16√π)`).
//!
//! **Frame.** Unity is left-handed, +y up, +z forward; ours (glTF's) is right-handed, +y up, −z
//! forward. Which reflection turns one into the other depends on how the scene came into Unity
//! ([`UnityImport`]): UniGLTF (the default here) maps glTF's `(x, y, z)` to Unity's `(x, y, −z)`,
//! so the Unity function is `f_U(d) = f(x, y, −z)`, coefficients `(−1)^(l+m) L_lm` (indices 2, 5,
//! 7 change sign); UnityGLTF and VGltf map it to `(−x, y, z)`, coefficients with the functions odd
//! in x negated (indices 3, 4, 7). The two differ by a 180° turn about y, so a probe exported for
//! the wrong importer lights the scene from behind. Unity's polynomial basis has no
//! Condon–Shortley phase (all its polynomials enter with +), like ours.
use crate::convention::{ahat, reflect_x_sign, reflect_z_sign, INV_PI, POLY_CONST};
use crate::json::{self, num, obj, to_pretty, val};
use crate::ExportError;

use shlight_sh::ShCoeffs;

/// How the Unity scene's glTF importer converted glTF's frame (ours) into Unity's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UnityImport {
    /// UniGLTF (and UniVRM): glTF `(x, y, z)` → Unity `(x, y, −z)`. The default.
    #[default]
    UniGltf,
    /// UnityGLTF (Khronos / Prefrontal Cortex) and VGltf: glTF `(x, y, z)` → Unity `(−x, y, z)`.
    UnityGltf,
}

impl UnityImport {
    pub const ALL: [UnityImport; 2] = [UnityImport::UniGltf, UnityImport::UnityGltf];

    /// The name on the command line (`--unity-import NAME`) and in the export's `gltfImport`.
    pub fn name(self) -> &'static str {
        match self {
            UnityImport::UniGltf => "unigltf",
            UnityImport::UnityGltf => "unitygltf",
        }
    }

    pub fn from_name(s: &str) -> Option<UnityImport> {
        UnityImport::ALL.into_iter().find(|u| u.name().eq_ignore_ascii_case(s))
    }

    /// Unity's direction of our direction `d`.
    pub fn to_unity(self, d: [f64; 3]) -> [f64; 3] {
        match self {
            UnityImport::UniGltf => [d[0], d[1], -d[2]],
            UnityImport::UnityGltf => [-d[0], d[1], d[2]],
        }
    }

    /// The sign of coefficient `i` under the frame change (its own inverse).
    pub fn sign(self, i: usize) -> f64 {
        match self {
            UnityImport::UniGltf => reflect_z_sign(i),
            UnityImport::UnityGltf => reflect_x_sign(i),
        }
    }

    fn frame_text(self) -> &'static str {
        match self {
            UnityImport::UniGltf => "Unity: left-handed, +y up, +z forward; shlight's (glTF's) (x, y, z) is Unity's (x, y, -z), as UniGLTF imports glTF",
            UnityImport::UnityGltf => "Unity: left-handed, +y up, +z forward; shlight's (glTF's) (x, y, z) is Unity's (-x, y, z), as UnityGLTF and VGltf import glTF",
        }
    }
}

/// The factor `s_i / L_i` for each of the nine coefficients (sign of the frame flip included).
pub fn factors(import: UnityImport) -> [f64; 9] {
    std::array::from_fn(|i| import.sign(i) * ahat(i) * INV_PI * POLY_CONST[i])
}

/// Names of the seven shader constants, in the order [`shader_constants`] returns them.
pub const CONSTANT_NAMES: [&str; 7] = ["unity_SHAr", "unity_SHAg", "unity_SHAb", "unity_SHBr", "unity_SHBg", "unity_SHBb", "unity_SHC"];

/// `SphericalHarmonicsL2` values `sh[rgb][coefficient]` of radiance coefficients in our frame.
pub fn spherical_harmonics_l2(rgb: &ShCoeffs, import: UnityImport) -> [[f64; 9]; 3] {
    let f = factors(import);
    std::array::from_fn(|c| std::array::from_fn(|i| f[i] * rgb.get(i, c)))
}

/// The seven `float4` constants Unity's `ShadeSH9` reads, from `sh[rgb][coefficient]`.
pub fn shader_constants(sh: &[[f64; 9]; 3]) -> [[f64; 4]; 7] {
    let a = |c: usize| [sh[c][3], sh[c][1], sh[c][2], sh[c][0] - sh[c][6]];
    let b = |c: usize| [sh[c][4], sh[c][5], 3.0 * sh[c][6], sh[c][7]];
    [a(0), a(1), a(2), b(0), b(1), b(2), [sh[0][8], sh[1][8], sh[2][8], 1.0]]
}

/// Export nine RGB radiance coefficients as Unity `SphericalHarmonicsL2` data and shader constants.
pub fn export(rgb: &ShCoeffs, import: UnityImport) -> String {
    assert!(rgb.lmax() == 2 && rgb.channels() == 3, "prepared by the caller");
    let sh = spherical_harmonics_l2(rgb, import);
    let consts = shader_constants(&sh);
    let constants = obj(CONSTANT_NAMES.iter().zip(consts).map(|(name, v)| (*name, val(v.map(num).to_vec()))).collect());
    let sh_rows: Vec<Vec<f64>> = sh.iter().map(|r| r.iter().map(|v| num(*v)).collect()).collect();
    let v = obj(vec![
        ("type", val("UnityEngine.Rendering.SphericalHarmonicsL2")),
        ("generator", val("shlight export --to unity")),
        ("layout", val("sh[rgb][coefficient], coefficients L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22; set with sh[rgb, coefficient] = value")),
        ("frame", val(import.frame_text())),
        ("gltfImport", val(import.name())),
        (
            "evaluation",
            val("ShadeSH9(n) = E(n)/pi = s0 + s1 y + s2 z + s3 x + s4 xy + s5 yz + s6 (3z^2 - 1) + s7 xz + s8 (x^2 - y^2), linear colour"),
        ),
        ("sh", val(sh_rows)),
        ("shaderConstants", constants),
    ]);
    to_pretty(&v)
}

/// Parse Unity data written by [`export`] back into radiance coefficients in our frame (lmax 2,
/// RGB). Reads `sh` when present, else unpacks `shaderConstants`; undoes the frame change that
/// `gltfImport` names (absent: `unigltf`, what exports before the key wrote).
pub fn import(text: &str) -> Result<ShCoeffs, ExportError> {
    let v = json::parse(text)?;
    let obj = v.as_object().ok_or_else(|| ExportError::Parse("expected a JSON object".into()))?;
    let gltf_import = match obj.get("gltfImport") {
        None => UnityImport::UniGltf,
        Some(g) => g.as_str().and_then(UnityImport::from_name).ok_or_else(|| {
            ExportError::Parse(format!("\"gltfImport\" is {g}, expected \"unigltf\" or \"unitygltf\""))
        })?,
    };
    let sh: [[f64; 9]; 3] = if let Some(sh) = obj.get("sh") {
        let m = json::matrix(sh, 3, 9, "\"sh\"")?;
        std::array::from_fn(|c| std::array::from_fn(|i| m[9 * c + i]))
    } else if let Some(k) = obj.get("shaderConstants") {
        let get = |name: &str| -> Result<Vec<f64>, ExportError> {
            let val = k.get(name).ok_or_else(|| ExportError::Parse(format!("\"shaderConstants\" has no \"{name}\"")))?;
            json::numbers(val, 4, name)
        };
        let mut sh = [[0.0; 9]; 3];
        let c_all = get("unity_SHC")?;
        for (c, ch) in ["r", "g", "b"].iter().enumerate() {
            let a = get(&format!("unity_SHA{ch}"))?;
            let b = get(&format!("unity_SHB{ch}"))?;
            let s6 = b[2] / 3.0;
            sh[c] = [a[3] + s6, a[1], a[2], a[0], b[0], b[1], s6, b[3], c_all[c]];
        }
        sh
    } else {
        return Err(ExportError::Parse("no \"sh\" array and no \"shaderConstants\" (Unity SphericalHarmonicsL2 data)".into()));
    };
    let f = factors(gltf_import);
    let mut data = Vec::with_capacity(27);
    for i in 0..9 {
        for row in &sh {
            data.push(row[i] / f[i]);
        }
    }
    Ok(ShCoeffs::from_vec(2, 3, data).expect("27 values"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stated_factors() {
        let want = [0.282095, 0.325735, -0.325735, 0.325735, 0.273137, -0.273137, 0.078848, -0.273137, 0.136569];
        for (f, w) in factors(UnityImport::UniGltf).iter().zip(want) {
            assert!((f - w).abs() < 5e-7, "{f} vs {w}");
        }
        let pi = std::f64::consts::PI;
        let closed = [
            1.0 / (2.0 * pi.sqrt()),
            1.0 / (3.0 * pi).sqrt(),
            15f64.sqrt() / (8.0 * pi.sqrt()),
            5f64.sqrt() / (16.0 * pi.sqrt()),
            15f64.sqrt() / (16.0 * pi.sqrt()),
        ];
        let f = factors(UnityImport::UniGltf);
        // UnityGLTF: the same magnitudes, the x-odd functions (3, 4, 7) negated instead of 2, 5, 7.
        let g = factors(UnityImport::UnityGltf);
        let signs: Vec<f64> = (0..9).map(|i| g[i] / f[i]).collect();
        assert_eq!(signs, vec![1.0, 1.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0]);
        for (i, c) in [(0, closed[0]), (1, closed[1]), (4, closed[2]), (6, closed[3]), (8, closed[4])] {
            assert!((f[i] - c).abs() < 1e-15, "i {i}");
        }
    }
}
