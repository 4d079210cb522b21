//! RGBD: HDR radiance in an 8-bit RGBA PNG, as `EXT_lights_image_based` specifies and Babylon.js
//! decodes it (`fromRGBD`: `rgb = (png_rgb/255)^2.2 / (png_a/255)`).
//!
//! Encoding is Babylon's `toRGBD` on the CPU: `D = clamp(floor(255 / max(r, g, b)), 1, 255)`
//! (stored as alpha, so the divisor is `D/255`), then `rgb · D/255` raised to `1/2.2` and rounded
//! to 8 bits. Values up to 255 are representable (`D = 1`); brighter texels are clipped at 255
//! and negative or NaN channels written as 0.
use crate::ExportError;
use shlight_maps::Image;

/// Babylon's `LinearEncodePowerApprox`.
pub const GAMMA: f64 = 2.2;
/// The largest radiance RGBD can hold (`rgbdMaxRange`).
pub const MAX_RANGE: f64 = 255.0;

/// RGBD bytes of one texel.
pub fn encode_texel(rgb: [f32; 3]) -> [u8; 4] {
    let c = rgb.map(|v| if v > 0.0 { v as f64 } else { 0.0 });
    let max = c[0].max(c[1]).max(c[2]).max(1e-30);
    let d = (MAX_RANGE / max).floor().clamp(1.0, 255.0);
    let q = |v: f64| ((v * d / 255.0).min(1.0).powf(1.0 / GAMMA) * 255.0).round() as u8;
    [q(c[0]), q(c[1]), q(c[2]), d as u8]
}

/// The radiance Babylon decodes from RGBD bytes.
pub fn decode_texel(p: [u8; 4]) -> [f32; 3] {
    let d = p[3].max(1) as f64 / 255.0;
    [0, 1, 2].map(|k| ((p[k] as f64 / 255.0).powf(GAMMA) / d) as f32)
}

/// An RGBA8 PNG of `img` in RGBD, rows top to bottom; `mirror_x` writes each row right to left.
pub fn encode_png(img: &Image, mirror_x: bool) -> Result<Vec<u8>, ExportError> {
    let (w, h) = (img.width(), img.height());
    let mut rgba = Vec::with_capacity(4 * w * h);
    for y in 0..h {
        for i in 0..w {
            let x = if mirror_x { w - 1 - i } else { i };
            rgba.extend_from_slice(&encode_texel(img.get(x, y)));
        }
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let err = |e: png::EncodingError| ExportError::Value(format!("PNG encoding failed: {e}"));
        let mut wr = enc.write_header().map_err(err)?;
        wr.write_image_data(&rgba).map_err(err)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_within_8_bit_steps() {
        for i in 0..400 {
            let v = 1e-3f32 * 1.03f32.powi(i); // 1e-3 .. ~1.3e2
            let rgb = [v, 0.5 * v, 0.1 * v];
            let enc = encode_texel(rgb);
            let back = decode_texel(enc);
            // The brightest channel is off by at most half an 8-bit step of the gamma code c:
            // |v′ − v| ≤ v ((c/(c − ½))^2.2 − 1).
            let c = enc[0] as f32;
            let bound = rgb[0] * ((c / (c - 0.5)).powf(2.2) - 1.0) + 1e-7;
            assert!((back[0] - rgb[0]).abs() <= bound, "{rgb:?} -> {back:?} (code {c})");
        }
        // Exactly Babylon's alpha for a few maxima: floor(255 / max).
        assert_eq!(encode_texel([1.0, 0.0, 0.0])[3], 255);
        assert_eq!(encode_texel([2.0, 0.0, 0.0])[3], 127);
        assert_eq!(encode_texel([1000.0, 0.0, 0.0])[3], 1);
        assert_eq!(encode_texel([-1.0, f32::NAN, 0.0]), [0, 0, 0, 255]);
    }
}
