//! The projection with the row-wise texel geometry (issue 17: one arc tangent per cube texel,
//! series for the angular map, slivers searched near the rim) against a projection written here
//! texel by texel from the per-texel definitions (`texel_solid_angle`, `texel_dir`) and the
//! basis of one direction at a time, on the real Grace probe resampled into every layout.
use shlight_maps::project::{project, Method, ProjectOptions};
use shlight_maps::{convert, io, EnvMap, Layout};
use shlight_sh::{eval_basis, num_coeffs};
use std::path::Path;

fn texel_by_texel(map: &EnvMap, lmax: usize) -> Vec<f64> {
    texel_by_texel_rotated(map, lmax, None)
}

/// The texel sum with every direction turned by `rot` (`d' = R d`, as `--rotate`).
fn texel_by_texel_rotated(map: &EnvMap, lmax: usize, rot: Option<[[f64; 3]; 3]>) -> Vec<f64> {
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
                let d = map.texel_dir(k, px, py);
                let d = match rot {
                    Some(r) => [0, 1, 2].map(|i| r[i][0] * d[0] + r[i][1] * d[1] + r[i][2] * d[2]),
                    None => d,
                };
                eval_basis(lmax, d, &mut y).unwrap();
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

/// The cube and disc layouts' projection shares one canonical face's (or the disc quadrant's)
/// geometry between the faces and the four mirror images of a texel, and turns each face's
/// sums by the SH rotation of its axis permutation: on odd and even sizes (a middle row and
/// column that are their own mirrors), every lmax from 0 to 8 and with a rotation, it equals
/// the texel-by-texel sum.
#[test]
fn mirrored_projection_equals_texel_by_texel_on_odd_sizes_rotations_and_every_lmax() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/grace_probe.hdr");
    let src = EnvMap::detect(io::read_image(&p).unwrap()).unwrap();
    let rot = shlight_sh::rotation::matrix_from_axis_angle([0.3, -1.0, 0.5], 1.1).unwrap();
    for layout in Layout::ALL.into_iter().filter(|&l| l != Layout::LatLong) {
        for size in ["1", "2", "7", "16", "33"] {
            let (w, h) = layout.parse_size(size).unwrap();
            let map = convert::resample(&src, layout, w, h, 1).unwrap();
            for lmax in [0, 1, 3, 8] {
                for rotation in [None, Some(rot)] {
                    let want = texel_by_texel_rotated(&map, lmax, rotation);
                    let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let got = project(&map, &ProjectOptions { method: Method::PerTexel, rotation, ..ProjectOptions::new(lmax) }).unwrap();
                    let worst = got.as_slice().iter().zip(&want).map(|(a, b)| (a - b).abs() / scale).fold(0.0, f64::max);
                    assert!(worst < 1e-9, "{layout} {size} lmax {lmax} rotated {}: {worst:e} of the largest coefficient", rotation.is_some());
                }
            }
        }
    }
}
