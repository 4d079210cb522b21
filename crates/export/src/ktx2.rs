//! A KTX 2.0 writer (Khronos KTX File Format Specification 2.0): uncompressed 2-D textures and
//! cube maps with mip levels, no supercompression, one basic data format descriptor.
//!
//! File layout written (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 0..12 | identifier `«KTX 20»\r\n\x1A\n` |
//! | 12..48 | `vkFormat, typeSize, pixelWidth, pixelHeight, pixelDepth = 0, layerCount = 0, faceCount (1 or 6), levelCount, supercompressionScheme = 0` (u32 each) |
//! | 48..80 | index: `dfdByteOffset, dfdByteLength, kvdByteOffset, kvdByteLength` (u32), `sgdByteOffset = 0, sgdByteLength = 0` (u64) |
//! | 80.. | level index: per level (0 = largest) `byteOffset, byteLength, uncompressedByteLength` (u64) |
//! | | data format descriptor: `dfdTotalSize` (u32) and one basic block (KHR_DF_MODEL_RGBSDA, BT.709 primaries, linear transfer, one sample per channel) |
//! | | key/value data: `KTXwriter` |
//! | | mip levels, **smallest first**, each aligned to `lcm(texel size, 4)`; within a level the faces in order `+X −X +Y −Y +Z −Z`, rows top to bottom, tightly packed |
//!
//! Texels are taken from [`Image`]s (RGB `f32`): `R16G16B16A16_SFLOAT` writes A = 1,
//! `R16G16_SFLOAT` drops B; floats are rounded to nearest, clamped to the format's finite range
//! (NaN written as 0; the unsigned `B10G11R11_UFLOAT_PACK32` also clamps negatives to 0).
use crate::ExportError;
use shlight_maps::Image;

/// The identifier that starts every KTX 2.0 file.
pub const IDENTIFIER: [u8; 12] = [0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A];

/// A texel format this writer supports (values of Vulkan's `VkFormat`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ktx2Format {
    /// `VK_FORMAT_R16G16_SFLOAT` (83): two half floats, 4 bytes.
    Rg16Float,
    /// `VK_FORMAT_R16G16B16A16_SFLOAT` (97): four half floats, 8 bytes.
    Rgba16Float,
    /// `VK_FORMAT_B10G11R11_UFLOAT_PACK32` (122): one 32-bit word, R in bits 0–10 (5-bit exponent,
    /// 6-bit mantissa), G in bits 11–21 (same), B in bits 22–31 (5-bit exponent, 5-bit mantissa).
    B10G11R11Ufloat,
}

impl Ktx2Format {
    pub fn vk_format(self) -> u32 {
        match self {
            Ktx2Format::Rg16Float => 83,
            Ktx2Format::Rgba16Float => 97,
            Ktx2Format::B10G11R11Ufloat => 122,
        }
    }

    /// `typeSize`: the size of the upload data type (2 for half floats, 4 for a packed word).
    pub fn type_size(self) -> u32 {
        match self {
            Ktx2Format::Rg16Float | Ktx2Format::Rgba16Float => 2,
            Ktx2Format::B10G11R11Ufloat => 4,
        }
    }

    /// Bytes per texel.
    pub fn texel_bytes(self) -> usize {
        match self {
            Ktx2Format::Rg16Float | Ktx2Format::B10G11R11Ufloat => 4,
            Ktx2Format::Rgba16Float => 8,
        }
    }

    /// The Vulkan name.
    pub fn name(self) -> &'static str {
        match self {
            Ktx2Format::Rg16Float => "R16G16_SFLOAT",
            Ktx2Format::Rgba16Float => "R16G16B16A16_SFLOAT",
            Ktx2Format::B10G11R11Ufloat => "B10G11R11_UFLOAT_PACK32",
        }
    }

    /// The samples of the basic descriptor block: (bit offset, bit length, channel id, signed).
    fn samples(self) -> Vec<(u16, u8, u8, bool)> {
        // KHR_DF_CHANNEL_RGBSDA_{RED, GREEN, BLUE, ALPHA} = 0, 1, 2, 15.
        match self {
            Ktx2Format::Rg16Float => vec![(0, 16, 0, true), (16, 16, 1, true)],
            Ktx2Format::Rgba16Float => vec![(0, 16, 0, true), (16, 16, 1, true), (32, 16, 2, true), (48, 16, 15, true)],
            Ktx2Format::B10G11R11Ufloat => vec![(0, 11, 0, false), (11, 11, 1, false), (22, 10, 2, false)],
        }
    }

    /// Append one texel's bytes.
    fn push_texel(self, rgb: [f32; 3], out: &mut Vec<u8>) {
        match self {
            Ktx2Format::Rg16Float => {
                for v in [rgb[0], rgb[1]] {
                    out.extend_from_slice(&half_bits(v).to_le_bytes());
                }
            }
            Ktx2Format::Rgba16Float => {
                for v in [rgb[0], rgb[1], rgb[2], 1.0] {
                    out.extend_from_slice(&half_bits(v).to_le_bytes());
                }
            }
            Ktx2Format::B10G11R11Ufloat => out.extend_from_slice(&pack_b10g11r11(rgb).to_le_bytes()),
        }
    }
}

/// IEEE half bits of `v`, rounded to nearest; beyond ±65504 clamped to ±65504; NaN → 0.
pub fn half_bits(v: f32) -> u16 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(-65504.0, 65504.0) };
    half::f16::from_f32(v).to_bits()
}

/// An unsigned small float with a 5-bit exponent (bias 15) and `m` mantissa bits, no sign
/// (the 11- and 10-bit floats of `B10G11R11_UFLOAT`): rounded to nearest, negatives and NaN → 0,
/// beyond the largest finite value (`2^15 (2 − 2^−m)` = 65024 for m = 6, 64512 for m = 5) clamped.
pub fn encode_ufloat(v: f32, m: u32) -> u32 {
    if !(v > 0.0) {
        return 0;
    }
    let max_bits = (30u32 << m) | ((1 << m) - 1);
    let v = v as f64;
    // Normal numbers: (1 + f/2^m) 2^(e−15), e in 1..=30; subnormals: f/2^m 2^−14.
    let e = v.log2().floor() as i32;
    let bits = if e < -14 {
        (v / 2f64.powi(-14) * f64::from(1u32 << m)).round() as u32 // may round up into e = 1: still right
    } else {
        let mant = ((v / 2f64.powi(e) - 1.0) * f64::from(1u32 << m)).round() as u32;
        // mant == 2^m carries into the exponent, which the addition does.
        (((e + 15) as u32) << m) + mant
    };
    bits.min(max_bits)
}

/// The value of an unsigned small float's bits (inverse of [`encode_ufloat`]).
pub fn decode_ufloat(bits: u32, m: u32) -> f32 {
    let e = bits >> m;
    let f = bits & ((1 << m) - 1);
    let frac = f as f64 / f64::from(1u32 << m);
    let v = if e == 0 { frac * 2f64.powi(-14) } else { (1.0 + frac) * 2f64.powi(e as i32 - 15) };
    v as f32
}

/// One `B10G11R11_UFLOAT_PACK32` word.
pub fn pack_b10g11r11(rgb: [f32; 3]) -> u32 {
    encode_ufloat(rgb[0], 6) | (encode_ufloat(rgb[1], 6) << 11) | (encode_ufloat(rgb[2], 5) << 22)
}

/// Inverse of [`pack_b10g11r11`].
pub fn unpack_b10g11r11(w: u32) -> [f32; 3] {
    [decode_ufloat(w & 0x7FF, 6), decode_ufloat((w >> 11) & 0x7FF, 6), decode_ufloat(w >> 22, 5)]
}

/// Encode a texture: `levels[k]` holds the faces (1, or 6 for a cube map, in `+X −X +Y −Y +Z −Z`
/// order) of mip level k; level 0 is the largest and level k must be `max(1, size >> k)`.
pub fn encode(format: Ktx2Format, levels: &[Vec<Image>], writer: &str) -> Result<Vec<u8>, ExportError> {
    let bad = |s: String| Err(ExportError::Value(format!("KTX2: {s}")));
    let Some(base) = levels.first().and_then(|l| l.first()) else {
        return bad("no image to write".into());
    };
    let (w0, h0) = (base.width(), base.height());
    let faces = levels[0].len();
    if faces != 1 && faces != 6 {
        return bad(format!("{faces} faces per level (1 or 6 expected)"));
    }
    if faces == 6 && w0 != h0 {
        return bad(format!("cube faces must be square, got {w0}x{h0}"));
    }
    for (k, level) in levels.iter().enumerate() {
        let (w, h) = ((w0 >> k).max(1), (h0 >> k).max(1));
        if level.len() != faces {
            return bad(format!("level {k} has {} faces, level 0 has {faces}", level.len()));
        }
        if let Some(im) = level.iter().find(|im| im.width() != w || im.height() != h) {
            return bad(format!("level {k} should be {w}x{h}, an image is {}x{}", im.width(), im.height()));
        }
    }
    let n_levels = levels.len();
    let samples = format.samples();
    // Data format descriptor: total size, then the basic block (24-byte header + 16 per sample).
    let block_size = 24 + 16 * samples.len();
    let mut dfd = Vec::with_capacity(4 + block_size);
    dfd.extend_from_slice(&((4 + block_size) as u32).to_le_bytes());
    dfd.extend_from_slice(&0u32.to_le_bytes()); // vendorId 0 (Khronos), descriptorType 0 (basic)
    dfd.extend_from_slice(&2u16.to_le_bytes()); // versionNumber (KDF 1.3)
    dfd.extend_from_slice(&(block_size as u16).to_le_bytes());
    dfd.extend_from_slice(&[1, 1, 1, 0]); // RGBSDA model, BT.709 primaries, linear transfer, straight alpha
    dfd.extend_from_slice(&[0, 0, 0, 0]); // texelBlockDimension 1×1×1×1 (stored minus one)
    let mut planes = [0u8; 8];
    planes[0] = format.texel_bytes() as u8;
    dfd.extend_from_slice(&planes);
    for (offset, bits, channel, signed) in samples {
        dfd.extend_from_slice(&offset.to_le_bytes());
        dfd.push(bits - 1);
        // KHR_DF_SAMPLE_DATATYPE_FLOAT = 0x80, _SIGNED = 0x40.
        dfd.push(channel | 0x80 | if signed { 0x40 } else { 0 });
        dfd.extend_from_slice(&[0, 0, 0, 0]); // samplePosition
        let (lower, upper) = if signed { ((-1.0f32).to_bits(), 1.0f32.to_bits()) } else { (0, 1.0f32.to_bits()) };
        dfd.extend_from_slice(&lower.to_le_bytes());
        dfd.extend_from_slice(&upper.to_le_bytes());
    }
    // Key/value data: keyAndValueByteLength, key NUL value NUL, padded to 4 bytes.
    let mut kvd = Vec::new();
    let entry = [b"KTXwriter\0".as_slice(), writer.as_bytes(), b"\0"].concat();
    kvd.extend_from_slice(&(entry.len() as u32).to_le_bytes());
    kvd.extend_from_slice(&entry);
    while kvd.len() % 4 != 0 {
        kvd.push(0);
    }
    let header_len = 80 + 24 * n_levels;
    let dfd_offset = header_len;
    let kvd_offset = dfd_offset + dfd.len();
    let mut out = Vec::new();
    out.extend_from_slice(&IDENTIFIER);
    let depth_layers = 0u32;
    for v in [format.vk_format(), format.type_size(), w0 as u32, h0 as u32, depth_layers, depth_layers, faces as u32, n_levels as u32, 0] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    for v in [dfd_offset as u32, dfd.len() as u32, kvd_offset as u32, kvd.len() as u32] {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out.extend_from_slice(&0u64.to_le_bytes());
    out.extend_from_slice(&0u64.to_le_bytes());
    let index_at = out.len();
    out.resize(header_len, 0); // level index, filled in below
    out.extend_from_slice(&dfd);
    out.extend_from_slice(&kvd);
    // lcm(texel bytes, 4): 8 for RGBA16F, 4 otherwise.
    let align = if format.texel_bytes() % 4 == 0 { format.texel_bytes() } else { 4 * format.texel_bytes() };
    let mut index = vec![(0u64, 0u64); n_levels];
    for k in (0..n_levels).rev() {
        while out.len() % align != 0 {
            out.push(0);
        }
        let start = out.len();
        for im in &levels[k] {
            for y in 0..im.height() {
                for x in 0..im.width() {
                    format.push_texel(im.get(x, y), &mut out);
                }
            }
        }
        index[k] = (start as u64, (out.len() - start) as u64);
    }
    for (k, (offset, len)) in index.into_iter().enumerate() {
        let at = index_at + 24 * k;
        out[at..at + 8].copy_from_slice(&offset.to_le_bytes());
        out[at + 8..at + 16].copy_from_slice(&len.to_le_bytes());
        out[at + 16..at + 24].copy_from_slice(&len.to_le_bytes());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ufloat_round_trip_and_limits() {
        // Exactly representable values come back exactly.
        for (v, m) in [(1.0f32, 6), (0.5, 5), (65024.0, 6), (64512.0, 5), (2f32.powi(-14), 6), (2f32.powi(-20), 6)] {
            assert_eq!(decode_ufloat(encode_ufloat(v, m), m), v, "{v} m={m}");
        }
        // Relative rounding error at most 2^-(m+1) for normal numbers.
        for i in 0..1300 {
            let v = 1e-3f32 * 1.013f32.powi(i); // 1e-3 .. 2e4
            for m in [5, 6] {
                let back = decode_ufloat(encode_ufloat(v, m), m);
                assert!(((back - v) / v).abs() <= 0.5f32.powi(m as i32 + 1) * 1.0001, "{v} {back} m={m}");
            }
        }
        assert_eq!(encode_ufloat(-1.0, 6), 0);
        assert_eq!(encode_ufloat(f32::NAN, 6), 0);
        assert_eq!(decode_ufloat(encode_ufloat(1e9, 6), 6), 65024.0);
        let w = pack_b10g11r11([1.0, 2.0, 0.25]);
        assert_eq!(unpack_b10g11r11(w), [1.0, 2.0, 0.25]);
        // Field positions: 1.0 is exponent 15, mantissa 0.
        assert_eq!(w & 0x7FF, 15 << 6);
        assert_eq!((w >> 11) & 0x7FF, 16 << 6);
        assert_eq!(w >> 22, 13 << 5);
    }
}
