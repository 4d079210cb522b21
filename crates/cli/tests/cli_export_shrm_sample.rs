//! The `.shrm` sample shaders (`crates/export/shaders/shrm.frag`, `shrm.wgsl`) on the CPU: their
//! texture packing (layer i = coefficient, texel (k, j) = grid node (row j, column k)), texture
//! coordinates, GL/WebGPU LINEAR sampling with S repeat and T clamp-to-edge, frame and the
//! normalized Legendre loop, transcribed here line for line, give `Shrm::shade` for maps that
//! `shlight shrm build` writes, in each of the three frames. (The shaders' compilation is checked
//! in crates/export/tests/sample_shaders.rs.)
mod common;
use common::*;
use shlight_glossy::shrm::Shrm;
use shlight_glossy::Frame;
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::ShCoeffs;
use std::f64::consts::PI;

/// Seeded unit directions, uniform on the sphere.
fn random_dirs(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut r = shlight_sh::rng::Rng::new(seed);
    (0..n)
        .map(|_| {
            let z = 2.0 * r.next_f64() - 1.0;
            let phi = 2.0 * PI * r.next_f64();
            let s = (1.0 - z * z).max(0.0).sqrt();
            [s * phi.cos(), s * phi.sin(), z]
        })
        .collect()
}

/// GL LINEAR filtering of layer `i` at `(s, t)`: texel centres at `(k + ½)/cols`, S wraps
/// (REPEAT), T clamps (CLAMP_TO_EDGE). The layer's texel (k, j), channel c, is
/// `data[((j·cols + k)·(P_B+1)² + i)·channels + c]` (the packing the shaders state).
fn sample(m: &Shrm, s: f64, t: f64, i: usize) -> [f64; 3] {
    let nq = (m.view_lmax + 1) * (m.view_lmax + 1);
    let x = s * m.cols as f64 - 0.5;
    let y = t * m.rows as f64 - 0.5;
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let texel = |k: i64, j: i64| -> [f64; 3] {
        let k = k.rem_euclid(m.cols as i64) as usize;
        let j = j.clamp(0, m.rows as i64 - 1) as usize;
        let at = |c: usize| m.data[((j * m.cols + k) * nq + i) * m.channels + c.min(m.channels - 1)] as f64;
        [at(0), at(1), at(2)]
    };
    let (x0, y0) = (x0 as i64, y0 as i64);
    let (a, b, c, d) = (texel(x0, y0), texel(x0 + 1, y0), texel(x0, y0 + 1), texel(x0 + 1, y0 + 1));
    std::array::from_fn(|ch| (1.0 - fy) * ((1.0 - fx) * a[ch] + fx * b[ch]) + fy * ((1.0 - fx) * c[ch] + fx * d[ch]))
}

/// `shrm_shade` of shrm.frag, transcribed.
fn shader_shade(m: &Shrm, n: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let norm = |a: [f64; 3]| {
        let l = dot(a, a).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    };
    let mut d = n;
    if m.frame != Frame::Normal {
        let k = 2.0 * dot(n, v);
        d = norm([k * n[0] - v[0], k * n[1] - v[1], k * n[2] - v[2]]);
    }
    let u = if m.frame == Frame::ReflectionNormal { n } else { v };
    let sa = (d[0] * d[0] + d[1] * d[1]).sqrt();
    let (mut cb, mut sb) = (1.0, 0.0);
    if sa > 0.0 {
        cb = d[0] / sa;
        sb = d[1] / sa;
    }
    let ca = d[2];
    let alpha = sa.atan2(ca);
    let mut beta = sb.atan2(cb);
    if beta < 0.0 {
        beta += 2.0 * PI;
    }
    let xp = [ca * cb, ca * sb, -sa];
    let yp = [-sb, cb, 0.0];
    let w = [dot(u, xp), dot(u, yp), dot(u, d)];
    let (rows, cols) = (m.rows as f64, m.cols as f64);
    let uv = ((beta / (2.0 * PI) * cols + 0.5) / cols, (alpha / PI * (rows - 1.0) + 0.5) / rows);
    let fetch = |i: usize| sample(m, uv.0, uv.1, i);
    let mut sum = [0.0; 3];
    let mut add = |k: f64, b: [f64; 3]| {
        for c in 0..3 {
            sum[c] += k * b[c];
        }
    };
    let lv = m.view_lmax as i64;
    let (mut qmm, mut cm, mut sm) = (0.282_094_791_773_878_14, 1.0, 0.0);
    for mm in 0..=lv {
        if mm > 0 {
            qmm *= ((2 * mm + 1) as f64 / (2 * mm) as f64).sqrt();
            let c = w[0] * cm - w[1] * sm;
            sm = w[0] * sm + w[1] * cm;
            cm = c;
        }
        let (mut q1, mut q2) = (0.0, 0.0);
        for l in mm..=lv {
            let mut q = qmm;
            if l > mm {
                let (fl, fm) = (l as f64, mm as f64);
                let a = ((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm)).sqrt();
                let b = if l > mm + 1 { (((fl - 1.0) * (fl - 1.0) - fm * fm) * (2.0 * fl + 1.0) / ((2.0 * fl - 3.0) * (fl * fl - fm * fm))).sqrt() } else { 0.0 };
                q = a * w[2] * q1 - b * q2;
            }
            let i0 = (l * (l + 1)) as usize;
            if mm == 0 {
                add(q, fetch(i0));
            } else {
                add(std::f64::consts::SQRT_2 * q * cm, fetch(i0 + mm as usize));
                add(std::f64::consts::SQRT_2 * q * sm, fetch(i0 - mm as usize));
            }
            q2 = q1;
            q1 = q;
        }
    }
    // u_shrm_view_fresnel / u_shrm_view_fresnel_f0: the header's F0 (a grey map repeats F0[0]).
    if let Some(f0) = m.view_fresnel {
        let f0 = if m.channels == 1 { [f0[0]; 3] } else { f0 };
        let nv = dot(n, v).clamp(0.0, 1.0);
        for c in 0..3 {
            sum[c] *= f0[c] + (1.0 - f0[c]) * (1.0 - nv).powi(5);
        }
    }
    sum.map(|x| x.max(0.0))
}

#[test]
fn shrm_sample_shader_lookup_is_shrm_shade() {
    let d = tmpdir("shrm_sample");
    // A smooth RGB light with a bright lobe (lmax 4).
    let mut c = ShCoeffs::zeros(4, 3).unwrap();
    let mut y = vec![0.0; 25];
    shlight_sh::eval_basis(4, [0.48, 0.6, 0.64], &mut y).unwrap();
    for i in 0..25 {
        let v = if i == 0 { 4.0 } else { 0.0 } + 2.0 * y[i];
        c.coeff_mut(i).copy_from_slice(&[v, 0.8 * v, 0.6 * v]);
    }
    let light = d.join("light.json");
    std::fs::write(&light, CoeffsFile::new(c, "radiance").to_json_string()).unwrap();
    for (k, brdf) in ["phong:s=16,frame=reflection", "phong:s=16,frame=normal", "phong:s=16,frame=reflection-normal", "ggx:alpha=0.5,f0=0.04"].iter().enumerate() {
        let out = d.join(format!("m{k}.shrm"));
        let o = shlight(&["shrm", "build", light.to_str().unwrap(), "--brdf", brdf, "--lmax", "4", "--view-lmax", "6", "--grid", "16", "-o", out.to_str().unwrap()]);
        assert!(o.status.success(), "{brdf}: {}", stderr(&o));
        let m = Shrm::from_bytes(&std::fs::read(&out).unwrap(), &out).unwrap();
        assert_eq!((m.rows, m.cols, m.view_lmax), (17, 32, 6), "{brdf}");
        // The microfacet map carries the Fresnel view factor (version 2), the others do not.
        assert_eq!(m.view_fresnel.is_some(), brdf.starts_with("ggx"), "{brdf}");
        let mut peak: f64 = 0.0;
        let mut worst: f64 = 0.0;
        let mut count = 0;
        for n in random_dirs(300, 5 + k as u64) {
            for v in random_dirs(3, 1000 + count as u64) {
                count += 1;
                // A view above the surface: reflect v into n's hemisphere.
                let nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
                let v = if nv < 0.0 { [v[0] - 2.0 * nv * n[0], v[1] - 2.0 * nv * n[1], v[2] - 2.0 * nv * n[2]] } else { v };
                let want = m.shade(n, v);
                let got = shader_shade(&m, n, v);
                for ch in 0..3 {
                    peak = peak.max(want[ch] as f64);
                    worst = worst.max((got[ch] - want[ch] as f64).abs());
                }
            }
        }
        assert!(peak > 0.1, "{brdf}: peak {peak}");
        // shade sums in f64 from the same f32 data and returns f32: agreement to f32 rounding.
        assert!(worst < 1e-5 * peak, "{brdf}: shader transcription vs Shrm::shade: {worst} (peak {peak})");
    }
}
