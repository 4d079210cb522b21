//! The files of `shlight ibl`: KTX2 textures, PNG (RGBD) or EXR faces, the irradiance SH.
//! The glTF document is [`crate::gltf::ibl_document`].
use super::{dfg, Chain};
use crate::ktx2::{self, Ktx2Format};
use crate::ExportError;
use shlight_maps::io::exr_io;
use shlight_maps::io::ExrPrecision;
use shlight_maps::CubeFace;
use shlight_sh::coeffs_file::CoeffsFile;

/// The `KTXwriter` value.
pub fn writer_name() -> String {
    format!("shlight {}", env!("CARGO_PKG_VERSION"))
}

/// The specular chain as one KTX2 cube map with `chain.levels.len()` mips.
pub fn specular_ktx2(chain: &Chain, format: Ktx2Format) -> Result<Vec<u8>, ExportError> {
    let levels: Vec<Vec<shlight_maps::Image>> = chain.levels.iter().map(|l| l.faces.clone()).collect();
    ktx2::encode(format, &levels, &writer_name())
}

/// The DFG table (`size`², [`dfg`]) as a 2-D `R16G16_SFLOAT` KTX2, one level.
pub fn dfg_ktx2(size: usize) -> Result<Vec<u8>, ExportError> {
    ktx2::encode(Ktx2Format::Rg16Float, &[vec![dfg::table(size)]], &writer_name())
}

/// File name of a face of mip `k`: `{stem}_m{k}_{px|nx|py|ny|pz|nz}.{ext}`.
pub fn face_name(stem: &str, k: usize, face: usize, ext: &str) -> String {
    format!("{stem}_m{k}_{}.{ext}", CubeFace::ALL[face].short_name())
}

/// Every face of every mip as RGBD PNGs (OpenGL orientation, our frame).
pub fn png_faces(chain: &Chain, stem: &str) -> Result<Vec<(String, Vec<u8>)>, ExportError> {
    let mut out = Vec::new();
    for (k, level) in chain.levels.iter().enumerate() {
        for (f, im) in level.faces.iter().enumerate() {
            out.push((face_name(stem, k, f, "png"), crate::rgbd::encode_png(im, false)?));
        }
    }
    Ok(out)
}

/// Every face of every mip as 32-bit float EXRs (OpenGL orientation, our frame).
pub fn exr_faces(chain: &Chain, stem: &str) -> Result<Vec<(String, Vec<u8>)>, ExportError> {
    let mut out = Vec::new();
    for (k, level) in chain.levels.iter().enumerate() {
        for (f, im) in level.faces.iter().enumerate() {
            let bytes = exr_io::encode(im, ExrPrecision::Float).map_err(|e| ExportError::Value(e.to_string()))?;
            out.push((face_name(stem, k, f, "exr"), bytes));
        }
    }
    Ok(out)
}

/// The irradiance SH (`E_lm = Â_l L_lm`, lmax 2, RGB, our basis and frame) as a shlight
/// coefficient file.
pub fn irradiance_json(chain: &Chain) -> Result<String, ExportError> {
    let l2 = chain.radiance_sh.with_lmax(2).map_err(|e| ExportError::Value(e.to_string()))?;
    let mut file = CoeffsFile::new(shlight_sh::zonal::irradiance(&l2), "irradiance");
    file.source = Some("shlight ibl".into());
    Ok(file.to_json_string())
}
