//! The projection with the row-wise texel geometry (issue 17: one arc tangent per cube texel,
//! series for the angular map, slivers searched near the rim) against a projection written here
//! texel by texel from the per-texel definitions (`texel_solid_angle`, `texel_dir`) and the
//! basis of one direction at a time, on the real Grace probe resampled into every layout.
use shlight_maps::project::{project, Method, ProjectOptions};
use shlight_maps::{convert, io, EnvMap, Layout};
use shlight_sh::{eval_basis, num_coeffs};
use std::path::Path;

fn texel_by_texel(map: &EnvMap, lmax: usize) -> Vec<f64> {
    let n = num_coeffs(lmax);
    let mut acc = vec![0.0; 3 * n];
    let mut y = vec![0.0; n];
    for (k, im) in map.images().iter().enumerate() {
        for py in 0..im.height() {
            for px in 0..im.width() {
                let wt = map.texel_solid_angle(k, px, py);
                if wt <= 0.0 {
                    continue;
                }
                eval_basis(lmax, map.texel_dir(k, px, py), &mut y).unwrap();
                let rgb = im.get(px, py);
                for i in 0..n {
                    for c in 0..3 {
                        acc[3 * i + c] += y[i] * wt * rgb[c] as f64;
                    }
                }
            }
        }
    }
    acc
}

#[test]
fn every_layout_projects_as_texel_by_texel_on_the_real_probe() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/grace_probe.hdr");
    let src = EnvMap::detect(io::read_image(&p).unwrap()).unwrap();
    for layout in Layout::ALL {
        let (w, h) = layout.parse_size("96").unwrap();
        let map = convert::resample(&src, layout, w, h, 1).unwrap();
        for lmax in [2, 6] {
            let want = texel_by_texel(&map, lmax);
            let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let got = project(&map, &ProjectOptions { method: Method::PerTexel, ..ProjectOptions::new(lmax) }).unwrap();
            let worst = got.as_slice().iter().zip(&want).map(|(a, b)| (a - b).abs() / scale).fold(0.0, f64::max);
            assert!(worst < 1e-9, "{layout} lmax {lmax}: {worst:e} of the largest coefficient");
        }
    }
}
