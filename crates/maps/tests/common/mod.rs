//! Shared helpers of the integration tests: texel directions written straight from the
//! documented layouts (docs/formats.md) and the OpenGL cube-map table, independent of the crate's own geometry,
//! so that a wrong face orientation or frame cannot cancel out between writing and projecting.
#![allow(dead_code)]
use shlight_maps::{EnvMap, Image, Layout};
use shlight_sh::ShCoeffs;
use std::f64::consts::PI;
use std::path::PathBuf;

pub fn norm(d: [f64; 3]) -> [f64; 3] {
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    [d[0] / n, d[1] / n, d[2] / n]
}

/// Face-local (s, t) of texel (a, b) of an N×N face, at the texel centre.
fn st(n: usize, a: usize, b: usize) -> (f64, f64) {
    (2.0 * (a as f64 + 0.5) / n as f64 - 1.0, 2.0 * (b as f64 + 0.5) / n as f64 - 1.0)
}

/// OpenGL cube-map faces (+X −X +Y −Y +Z −Z): the spec's table `sc, tc, ma` per major axis,
/// solved for the direction, with image row 0 at t = 0 (KTX/glTF).
pub fn gl_face_dir(face: usize, s: f64, t: f64) -> [f64; 3] {
    match face {
        0 => [1.0, -t, -s],  // +X: sc = −rz, tc = −ry
        1 => [-1.0, -t, s],  // −X: sc = +rz, tc = −ry
        2 => [s, 1.0, t],    // +Y: sc = +rx, tc = +rz
        3 => [s, -1.0, -t],  // −Y: sc = +rx, tc = −rz
        4 => [s, -t, 1.0],   // +Z: sc = +rx, tc = −ry
        _ => [-s, -t, -1.0], // −Z: sc = −rx, tc = −ry
    }
}

/// Texel-centre direction from the brief's formulas (None outside the layout's domain).
pub fn brief_dir(layout: Layout, img: usize, w: usize, h: usize, x: usize, y: usize) -> Option<[f64; 3]> {
    match layout {
        Layout::Angular | Layout::MirrorBall => {
            let (i, j) = (y as f64, x as f64);
            let half = w as f64 / 2.0;
            let u = (j + 0.5 - half) / half;
            let v = (half - i - 0.5) / half;
            let r = (u * u + v * v).sqrt();
            if r > 1.0 {
                return None;
            }
            let theta = if layout == Layout::Angular { PI * r } else { 2.0 * r.asin() };
            let phi = v.atan2(u);
            Some([theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()])
        }
        Layout::LatLong => {
            let u = (x as f64 + 0.5) / w as f64;
            let v = (y as f64 + 0.5) / h as f64;
            let a = PI * (2.0 * u - 1.0);
            let p = PI * v;
            Some([p.sin() * a.sin(), p.cos(), -p.sin() * a.cos()])
        }
        Layout::VCross => {
            let n = w / 3;
            let (s, t) = st(n, x % n, y % n);
            let d = match (x / n, y / n) {
                (1, 0) => [s, 1.0, t],
                (0, 1) => [-1.0, -t, s],
                (1, 1) => [s, -t, 1.0],
                (2, 1) => [1.0, -t, -s],
                (1, 2) => [s, -1.0, -t],
                (1, 3) => [s, t, -1.0],
                _ => return None,
            };
            Some(norm(d))
        }
        Layout::HCross => {
            let n = w / 4;
            let (s, t) = st(n, x % n, y % n);
            let face = match (x / n, y / n) {
                (1, 0) => 2,
                (0, 1) => 1,
                (1, 1) => 4,
                (2, 1) => 0,
                (3, 1) => 5,
                (1, 2) => 3,
                _ => return None,
            };
            Some(norm(gl_face_dir(face, s, t)))
        }
        Layout::Faces => {
            let (s, t) = st(w, x, y);
            Some(norm(gl_face_dir(img, s, t)))
        }
    }
}

/// A map of `layout` whose texels hold `coeffs` evaluated at the brief's texel centres.
pub fn synth_map(coeffs: &ShCoeffs, layout: Layout, w: usize, h: usize) -> EnvMap {
    let count = if layout == Layout::Faces { 6 } else { 1 };
    let mut imgs = Vec::new();
    let mut v = [0.0f64; 3];
    for k in 0..count {
        let mut im = Image::new(w, h).unwrap();
        for y in 0..h {
            for x in 0..w {
                if let Some(d) = brief_dir(layout, k, w, h, x, y) {
                    coeffs.eval(d, &mut v);
                    im.set(x, y, [v[0] as f32, v[1] as f32, v[2] as f32]);
                }
            }
        }
        imgs.push(im);
    }
    if layout == Layout::Faces {
        EnvMap::from_faces(imgs).unwrap()
    } else {
        EnvMap::new(layout, imgs.pop().unwrap()).unwrap()
    }
}

/// Deterministic test coefficients up to `lmax` (3 channels), a positive mean and decaying bands.
pub fn test_coeffs(lmax: usize, seed: u64) -> ShCoeffs {
    let n = (lmax + 1) * (lmax + 1);
    let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut data = Vec::with_capacity(3 * n);
    for i in 0..n {
        let l = (i as f64).sqrt().floor();
        for c in 0..3 {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let r = ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
            data.push(if i == 0 { 3.0 + c as f64 * 0.5 } else { r / (1.0 + l) });
        }
    }
    ShCoeffs::from_vec(lmax, 3, data).unwrap()
}

/// `‖a − b‖ / ‖b‖` over every coefficient and channel (b zero-extended / cut to a's lmax).
pub fn rel_err(a: &ShCoeffs, b: &ShCoeffs) -> f64 {
    let b = b.with_lmax(a.lmax()).unwrap();
    let num: f64 = a.as_slice().iter().zip(b.as_slice()).map(|(x, y)| (x - y) * (x - y)).sum();
    let den: f64 = b.as_slice().iter().map(|y| y * y).sum();
    (num / den).sqrt()
}

pub fn probe(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/probes").join(name)
}

pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shlight-maps-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}
