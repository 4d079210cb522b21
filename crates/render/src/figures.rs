//! The comparison figures of R&H 2001 on a sphere: diffuse with brute-force irradiance, diffuse
//! with the SH approximation, their difference, and mirror spheres of an SH reconstruction (the
//! ringing figure). All take a [`GBuffer`] (normally [`GBuffer::unit_sphere`]) so a mesh works too.
//! [`titled_row`] lays figures side by side under their titles (the SHRM panel).
use crate::camera::GBuffer;
use crate::font::{draw_text, fit_px, text_height, text_width};
use shlight_maps::brute_force::{diffuse_convolution, TexelSet};
use shlight_maps::{Image, MapError};
use shlight_sh::irradiance::{irradiance_coeffs, LUMINANCE};
use shlight_sh::ShCoeffs;
use std::f64::consts::PI;

fn check_rgb(c: &ShCoeffs) -> Result<(), MapError> {
    if c.channels() != 3 {
        return Err(MapError::Invalid(format!("figures need RGB coefficients (3 channels), got {}", c.channels())));
    }
    Ok(())
}

fn to_rgb(v: &[f64], scale: f64) -> Vec<[f32; 3]> {
    v.chunks_exact(3).map(|c| [(c[0] * scale) as f32, (c[1] * scale) as f32, (c[2] * scale) as f32]).collect()
}

/// Exit radiance `ρ E(n)/π` of a Lambertian surface, `E = Σ_{l≤lmax} Â_l L_lm y_lm(n)`.
pub fn diffuse_sh(g: &GBuffer, radiance: &ShCoeffs, lmax: usize, albedo: f64) -> Result<Image, MapError> {
    check_rgb(radiance)?;
    let e = irradiance_coeffs(radiance, lmax)?;
    g.shade_batch(|pts| {
        let normals: Vec<[f64; 3]> = pts.iter().map(|p| p.normal).collect();
        let mut out = vec![0.0; 3 * normals.len()];
        e.eval_batch(&normals, &mut out).expect("sizes match");
        to_rgb(&out, albedo / PI)
    })
}

/// Exit radiance `ρ E(n)/π` with `E` the brute-force convolution of every texel of the map.
pub fn diffuse_reference(g: &GBuffer, texels: &TexelSet, albedo: f64) -> Result<Image, MapError> {
    g.shade_batch(|pts| {
        let normals: Vec<[f64; 3]> = pts.iter().map(|p| p.normal).collect();
        to_rgb(&diffuse_convolution(texels, &normals), albedo / PI)
    })
}

/// `|a − b| · gain` per channel and pixel (same sizes).
pub fn difference(a: &Image, b: &Image, gain: f32) -> Result<Image, MapError> {
    if a.width() != b.width() || a.height() != b.height() {
        return Err(MapError::Invalid(format!(
            "cannot take the difference of a {}×{} and a {}×{} image",
            a.width(),
            a.height(),
            b.width(),
            b.height()
        )));
    }
    let data = a.data().iter().zip(b.data()).map(|(x, y)| (x - y).abs() * gain).collect();
    Image::from_data(a.width(), a.height(), data)
}

/// Images side by side, each under its title (centred, antialiased, in `text_rgb`, linear), on a
/// black strip as tall as the title line plus a margin: the labelled panel of
/// `shlight shrm render-sphere --what panel`. The titles' size is a twelfth of the tallest image
/// (10 to 20 px), smaller for a title that would not fit over its image (down to 8 px), and a
/// title too long even then is cut with "…" so that no text leaves its column. The images keep
/// their pixels; they are top-aligned when their heights differ. `text_rgb` is in the images'
/// units: pass a value that the output's exposure and tone map take to white.
pub fn titled_row(images: &[(&Image, &str)], text_rgb: [f32; 3]) -> Result<Image, MapError> {
    if images.is_empty() {
        return Err(MapError::Invalid("a panel needs at least one image".into()));
    }
    let tallest = images.iter().map(|(i, _)| i.height()).max().unwrap_or(0);
    let px = (tallest as f32 / 12.0).floor().clamp(10.0, 20.0);
    let margin = (px / 4.0).ceil() as usize;
    let strip = text_height(px) + 2 * margin;
    let width: usize = images.iter().map(|(i, _)| i.width()).sum();
    let mut out = Image::new(width, tallest + strip)?;
    let mut x0 = 0;
    for (img, title) in images {
        for y in 0..img.height() {
            for x in 0..img.width() {
                out.set(x0 + x, strip + y, img.get(x, y));
            }
        }
        let room = img.width().saturating_sub(2 * margin);
        let (text, tpx) = fit_title(title, room, px);
        if let Some(tpx) = tpx {
            let tx = x0 + (img.width() - text_width(&text, tpx)) / 2;
            let ty = margin + (text_height(px) - text_height(tpx)) / 2;
            draw_text(&mut out, tx, ty, &text, tpx, text_rgb);
        }
        x0 += img.width();
    }
    Ok(out)
}

/// `title` at the largest size from `px` down to 8 px that fits `room` pixels, else cut to fit at
/// 8 px with "…" (`None`: not even "…" fits).
fn fit_title(title: &str, room: usize, px: f32) -> (String, Option<f32>) {
    const MIN_PX: f32 = 8.0;
    if let Some(p) = fit_px(title, room, MIN_PX, px) {
        return (title.to_string(), Some(p));
    }
    let chars: Vec<char> = title.chars().collect();
    for n in (0..chars.len()).rev() {
        let t: String = chars[..n].iter().collect::<String>() + "…";
        if text_width(&t, MIN_PX) <= room {
            return (t, Some(MIN_PX));
        }
    }
    (String::new(), None)
}

/// A mirror: the SH reconstruction of the radiance in the reflected direction of every point.
pub fn mirror_sh(g: &GBuffer, radiance: &ShCoeffs) -> Result<Image, MapError> {
    check_rgb(radiance)?;
    g.shade_batch(|pts| {
        let dirs: Vec<[f64; 3]> = pts.iter().map(|p| p.reflect()).collect();
        let mut out = vec![0.0; 3 * dirs.len()];
        radiance.eval_batch(&dirs, &mut out).expect("sizes match");
        to_rgb(&out, 1.0)
    })
}

/// A mirror showing any environment given as a lookup by direction (e.g. the map itself).
pub fn mirror_lookup<F>(g: &GBuffer, lookup: F) -> Result<Image, MapError>
where
    F: Fn([f64; 3]) -> [f32; 3] + Sync,
{
    g.shade(|p| lookup(p.reflect()))
}

/// Mean radiance (luminance) of an environment: `c_00 / (2√π)` of its coefficients.
pub fn mean_luminance(radiance: &ShCoeffs) -> f64 {
    let c = radiance.coeff(0);
    let l = if c.len() == 3 { LUMINANCE[0] * c[0] + LUMINANCE[1] * c[1] + LUMINANCE[2] * c[2] } else { c[0] };
    l / (2.0 * PI.sqrt())
}

/// The linear value the mean radiance is mapped to by [`auto_exposure`].
pub const AUTO_EXPOSURE_KEY: f64 = 0.4;

/// Exposure in stops that maps the environment's mean radiance to [`AUTO_EXPOSURE_KEY`] (a white
/// diffuse sphere under uniform light has exit radiance equal to that mean). Every figure of one
/// environment uses the same exposure, so they compare pixel for pixel. 0 for a black environment.
pub fn auto_exposure(radiance: &ShCoeffs) -> f32 {
    let m = mean_luminance(radiance);
    if m > 0.0 && m.is_finite() {
        (AUTO_EXPOSURE_KEY / m).log2() as f32
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_sh::lights::Light;

    #[test]
    fn uniform_light_white_sphere() {
        // Uniform radiance 1: E = π, B = ρ.
        let mut c = ShCoeffs::zeros(4, 3).unwrap();
        c.coeff_mut(0).copy_from_slice(&[2.0 * PI.sqrt(); 3]);
        let g = GBuffer::unit_sphere(16);
        let img = diffuse_sh(&g, &c, 2, 0.5).unwrap();
        for p in &g.points {
            let v = img.get(p.pixel[0], p.pixel[1]);
            assert!((v[0] - 0.5).abs() < 1e-6);
        }
        assert!((mean_luminance(&c) - 1.0).abs() < 1e-12);
        assert!((auto_exposure(&c) - AUTO_EXPOSURE_KEY.log2() as f32).abs() < 1e-6);
        let m = mirror_sh(&g, &c).unwrap();
        assert!((m.get(8, 8)[2] - 1.0).abs() < 1e-6);
        let d = difference(&img, &m, 10.0).unwrap();
        assert!((d.get(8, 8)[0] - 5.0).abs() < 1e-5 && d.get(0, 0) == [0.0; 3]);
    }

    #[test]
    fn titled_row_keeps_the_pixels_and_the_titles_inside_their_columns() {
        let a = Image::from_data(60, 40, vec![0.25; 60 * 40 * 3]).unwrap();
        let b = Image::from_data(30, 50, vec![0.5; 30 * 50 * 3]).unwrap();
        let long = "a title far too long for thirty pixels";
        let p = titled_row(&[(&a, "SHRM"), (&b, long)], [100.0; 3]).unwrap();
        // 50 px tall at most: 10 px titles, margins of 3 above and below.
        let strip = 10 + 2 * 3;
        assert_eq!((p.width(), p.height()), (90, 50 + strip));
        assert_eq!(p.get(10, strip), [0.25; 3]);
        assert_eq!(p.get(59, strip + 39), [0.25; 3]);
        assert_eq!(p.get(59, strip + 40), [0.0; 3], "below the shorter image: black");
        assert_eq!(p.get(60, strip + 49), [0.5; 3]);
        // Title ink only in the strip, inside each column less its margins, and both drawn.
        let mut ink = [0usize; 2];
        for y in 0..strip {
            for x in 0..90 {
                if p.get(x, y)[0] > 0.0 {
                    let col = usize::from(x >= 60);
                    let (lo, hi) = if col == 0 { (3, 57) } else { (63, 87) };
                    assert!((lo..hi).contains(&x) && y >= 1 && y + 1 < strip, "({x}, {y})");
                    ink[col] += 1;
                }
            }
        }
        assert!(ink[0] > 20 && ink[1] > 5, "{ink:?}");
        assert_eq!(fit_title(long, 24, 10.0).1, Some(8.0));
        assert!(fit_title(long, 24, 10.0).0.ends_with('…'));
        assert_eq!(fit_title("SHRM", 1000, 10.0), ("SHRM".to_string(), Some(10.0)));
        assert!(titled_row(&[], [1.0; 3]).is_err());
    }

    #[test]
    fn brute_force_sphere_matches_directional_light_closed_form() {
        // A small bright cap toward the camera (+z), as texels of a fine lat-long grid.
        let h = 256;
        let w = 2 * h;
        let (mut dirs, mut dw, mut rgb) = (Vec::new(), Vec::new(), Vec::new());
        let light = Light::Cone { dir: [0.0, 0.0, 1.0], inner: 0.1, outer: 0.1, radiance: vec![1.0, 1.0, 1.0] };
        for i in 0..h {
            let (p0, p1) = (PI * i as f64 / h as f64, PI * (i + 1) as f64 / h as f64);
            let p = 0.5 * (p0 + p1);
            for j in 0..w {
                let a = PI * (2.0 * (j as f64 + 0.5) / w as f64 - 1.0);
                let d = [p.sin() * a.sin(), p.cos(), -p.sin() * a.cos()];
                dirs.push(d);
                dw.push(2.0 * PI / w as f64 * (p0.cos() - p1.cos()));
                let v = if d[2] >= 0.1f64.cos() { 1.0 } else { 0.0 };
                rgb.extend([v, v, v]);
            }
        }
        let set = TexelSet::new(&dirs, &dw, &rgb).unwrap();
        let g = GBuffer::unit_sphere(24);
        let img = diffuse_reference(&g, &set, 1.0).unwrap();
        // A small cap of solid angle Ω ≈ 2π(1−cos 0.1) acts like E⊥ = Ω at normals facing it:
        // B(n) ≈ Ω max(n_z, 0) / π (within the cap's size and the grid's resolution).
        let omega = light.integral().unwrap()[0];
        for p in &g.points {
            if p.normal[2] > 0.3 {
                let want = omega * p.normal[2] / PI;
                let got = img.get(p.pixel[0], p.pixel[1])[0] as f64;
                assert!((got - want).abs() < 0.03 * want, "{got} vs {want}");
            }
        }
    }
}
