//! PRT on the mesh renderer: per-vertex results of a `.prt` bake, interpolated per pixel.
//!
//! * Diffuse (unshadowed, shadowed, interreflected): `B_p = T_p · L` per vertex and channel (the
//!   transfer holds the albedo), by the transfer crate's relighter; each pixel gets the
//!   barycentric blend of its triangle's three `B_p`.
//! * Glossy (Sloan 2002, normalized Phong lobe `(s+1)/(2π) max(R·s,0)^s`): per vertex the
//!   transferred incident radiance `L'_p = M_p L` (shadowed, or with interreflection, by the
//!   bake's matrices); each pixel blends its triangle's `L'_p` and evaluates the lobe about its
//!   own reflected view direction `R = 2(N·V)N − V` (N the interpolated normal, V toward the
//!   eye): `B = Σ_lm c_l L'_lm y_lm(R)`, `c_l` the Phong convolution factors. So highlights move
//!   with the per-pixel view even on a coarse mesh; only the incident light is interpolated.
//! * Back faces: with a two-sided hit buffer and a two-sided bake, a back hit blends the back
//!   sides' `B_p = T̃_p · L` (the bake's back block) and, in glossy, evaluates the lobe about
//!   the flipped normal on the same `L'_p` (the glossy matrices cover the whole sphere, rays below
//!   the tangent plane leaving from the back side). A two-sided hit buffer with a bake of black
//!   back faces is refused (the transfer has nothing to shade the back sides with).
use crate::error::{RenderError, Result};
use crate::mesh::HitBuffer;
use rayon::prelude::*;
use shlight_geometry::Mesh;
use shlight_maps::Image;
use shlight_sh::zonal::phong_factors;
use shlight_sh::{eval_basis, ShCoeffs};
use crate::mesh::BackFaces;
use shlight_transfer::{DiffuseRelighter, Lighting, PrtFile};

/// Per-vertex diffuse exit radiance `T_p · L`, RGB (`[vertex][3]`), of RGB (or grey) light
/// coefficients (lmax ≥ the transfer's; already rotated); the front sides only.
pub fn vertex_radiance(prt: &PrtFile, light: &ShCoeffs) -> Result<Vec<f32>> {
    let lmax = prt.header.lmax as usize;
    let lit = Lighting::new(light, lmax, None)?;
    let mut out = Vec::new();
    let ch = DiffuseRelighter::new(prt).relight(&lit, &mut out)?;
    match ch {
        3 => Ok(out),
        1 => Ok(out.into_iter().flat_map(|v| [v, v, v]).collect()),
        k => Err(RenderError::new(format!("relighting gave {k} channels; the renderer draws 1 or 3"))),
    }
}

/// [`vertex_radiance`] of both sides of a two-sided bake (`[side][vertex][3]`, front then back);
/// the front sides only for a bake of black back faces.
pub fn vertex_radiance_sides(prt: &PrtFile, light: &ShCoeffs) -> Result<Vec<f32>> {
    let mut front = vertex_radiance(prt, light)?;
    if prt.header.backfaces() == BackFaces::TwoSided {
        // The back block relit as a one-sided transfer of the same shape.
        let back = PrtFile { header: prt.header.clone(), diffuse: prt.diffuse[prt.front_diffuse().len()..].to_vec(), normals: Vec::new(), glossy: Vec::new() };
        front.extend(vertex_radiance(&back, light)?);
    }
    Ok(front)
}

/// A diffuse PRT image: per-vertex radiance interpolated per pixel (back hits of a two-sided
/// hit buffer from the back sides').
pub fn render_diffuse(hits: &HitBuffer, mesh: &Mesh, prt: &PrtFile, light: &ShCoeffs) -> Result<Image> {
    check_prt(mesh, prt, hits)?;
    let v = vertex_radiance_sides(prt, light)?;
    hits.interpolate(mesh, &v, 3)
}

fn check_prt(mesh: &Mesh, prt: &PrtFile, hits: &HitBuffer) -> Result<()> {
    if prt.vertices() != mesh.positions.len() {
        return Err(RenderError::new(format!(
            "the transfer has {} vertices but the mesh has {}",
            prt.vertices(),
            mesh.positions.len()
        )));
    }
    if hits.backfaces == BackFaces::TwoSided && prt.header.backfaces() != BackFaces::TwoSided {
        return Err(RenderError::new("two-sided shading needs a two-sided bake (the transfer was baked with black back faces)"));
    }
    Ok(())
}

/// Transferred radiance `L'_p = M_p L` per vertex: `[vertex][coefficient][3]`.
pub fn transferred_radiance(prt: &PrtFile, light: &ShCoeffs) -> Result<Vec<f32>> {
    let gc = prt.header.glossy_channels as usize;
    if gc == 0 {
        return Err(RenderError::new("the transfer has no glossy matrices (bake with glossy transfer)"));
    }
    let n = prt.n_coeffs();
    let lmax = prt.header.lmax as usize;
    if light.lmax() < lmax {
        return Err(RenderError::new(format!("the light has lmax {} but the glossy transfer needs lmax {lmax}", light.lmax())));
    }
    let l = crate::environment::to_rgb(&light.with_lmax(lmax)?)?;
    let lf: Vec<[f32; 3]> = (0..n).map(|i| [0, 1, 2].map(|c| l.get(i, c) as f32)).collect();
    let mut out = vec![0.0f32; prt.vertices() * n * 3];
    out.par_chunks_mut(n * 3).enumerate().for_each(|(v, o)| {
        for c in 0..3 {
            let m = prt.glossy_matrix(v, if gc == 1 { 0 } else { c });
            for i in 0..n {
                let row = &m[i * n..(i + 1) * n];
                let s: f32 = row.iter().zip(&lf).map(|(a, b)| a * b[c]).sum();
                o[i * 3 + c] = s;
            }
        }
    });
    Ok(out)
}

/// A glossy PRT image: `kd · (diffuse PRT) + ks · (Phong lobe of exponent `phong` on the
/// transferred radiance)` (see the module docs); background black, back faces black or (two-sided hit buffer) shaded from the back sides.
pub fn render_glossy(hits: &HitBuffer, mesh: &Mesh, prt: &PrtFile, light: &ShCoeffs, phong: f64, kd: f32, ks: f32) -> Result<Image> {
    check_prt(mesh, prt, hits)?;
    let lmax = prt.header.lmax as usize;
    let n = prt.n_coeffs();
    let nv = prt.vertices();
    let c = phong_factors(phong, lmax).map_err(|e| RenderError::new(format!("Phong exponent {phong}: {e}")))?;
    let lp = transferred_radiance(prt, light)?;
    let diffuse = if kd != 0.0 { Some(vertex_radiance_sides(prt, light)?) } else { None };
    let mut img = Image::new(hits.width, hits.height)?;
    let w = hits.width;
    img.data_mut().par_chunks_mut(3 * w).enumerate().for_each(|(py, row)| {
        let mut y = vec![0.0f64; n];
        let mut blend = vec![0.0f32; n * 3];
        for px in 0..w {
            let k = py * w + px;
            let Some(h) = hits.hits[k].filter(|h| hits.shades(h)) else { continue };
            let tri = mesh.triangles[h.triangle as usize];
            blend.iter_mut().for_each(|x| *x = 0.0);
            for (j, &vi) in tri.iter().enumerate() {
                let src = &lp[vi as usize * n * 3..(vi as usize + 1) * n * 3];
                for (b, s) in blend.iter_mut().zip(src) {
                    *b += h.bary[j] * s;
                }
            }
            let nn = h.normal.map(|x| x as f64);
            let d = hits.dirs[k];
            let v = [-d[0], -d[1], -d[2]];
            let dot = 2.0 * (nn[0] * v[0] + nn[1] * v[1] + nn[2] * v[2]);
            let r = [dot * nn[0] - v[0], dot * nn[1] - v[1], dot * nn[2] - v[2]];
            let rl = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
            eval_basis(lmax, [r[0] / rl, r[1] / rl, r[2] / rl], &mut y).expect("lmax of a valid .prt");
            let mut out = [0.0f64; 3];
            for (l, &cl) in c.iter().enumerate().take(lmax + 1) {
                for i in l * l..(l + 1) * (l + 1) {
                    let f = cl * y[i];
                    for ch in 0..3 {
                        out[ch] += f * blend[i * 3 + ch] as f64;
                    }
                }
            }
            let mut rgb = [0.0f32; 3];
            for ch in 0..3 {
                rgb[ch] = ks * out[ch] as f32;
            }
            if let Some(dv) = &diffuse {
                let base = if !h.front && dv.len() == 6 * nv { nv } else { 0 };
                for (j, &vi) in tri.iter().enumerate() {
                    for ch in 0..3 {
                        rgb[ch] += kd * h.bary[j] * dv[(base + vi as usize) * 3 + ch];
                    }
                }
            }
            row[3 * px..3 * px + 3].copy_from_slice(&rgb);
        }
    });
    Ok(img)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{trace_primary, Scene};
    use crate::perspective::PerspectiveCamera;
    use shlight_geometry::{shapes, Backend};
    use shlight_transfer::progress::Silent;
    use shlight_transfer::{bake, Albedo, BakeOptions, Mode};

    #[test]
    fn convex_sphere_glossy_and_diffuse_match_closed_forms() {
        // A convex sphere: shadowed = unshadowed, and the glossy matrices are (nearly) the
        // identity on the visible hemisphere. Under uniform light 1, diffuse B = ρ and a
        // normalized Phong lobe fully above the horizon gives 1; check the pixel-centre values.
        let s = Scene::new(shapes::icosphere([0.0; 3], 1.0, 3), Backend::Obvhs).unwrap();
        let o = BakeOptions { lmax: 4, mode: Mode::Shadowed, samples: 256, glossy: true, albedo: Albedo::Constant(vec![0.5]), ..Default::default() };
        let prt = bake(&s.mesh, s.tracer.as_ref(), &o, &Silent).unwrap().prt;
        let cam = PerspectiveCamera::framing(&s.mesh.bounds(), 16, 16).unwrap();
        let hb = trace_primary(&s, &cam);
        let mut light = ShCoeffs::zeros(4, 3).unwrap();
        light.coeff_mut(0).copy_from_slice(&[2.0 * std::f64::consts::PI.sqrt(); 3]);
        let d = render_diffuse(&hb, &s.mesh, &prt, &light).unwrap();
        assert!((d.get(8, 8)[0] - 0.5).abs() < 0.01, "{:?}", d.get(8, 8));
        assert_eq!(d.get(0, 0), [0.0; 3]);
        let g = render_glossy(&hb, &s.mesh, &prt, &light, 8.0, 0.0, 1.0).unwrap();
        // At the centre R ≈ V = +z: the lobe sees only the upper hemisphere, all unblocked.
        // The band-limited V (lmax 4) rings a little; allow 10%.
        assert!((g.get(8, 8)[1] - 1.0).abs() < 0.1, "{:?}", g.get(8, 8));
        let m = render_glossy(&hb, &s.mesh, &prt, &light, 8.0, 2.0, 0.0).unwrap();
        assert!((m.get(8, 8)[2] - 1.0).abs() < 0.02);
        // No glossy matrices: a clear error.
        let o2 = BakeOptions { glossy: false, ..o };
        let p2 = bake(&s.mesh, s.tracer.as_ref(), &o2, &Silent).unwrap().prt;
        assert!(render_glossy(&hb, &s.mesh, &p2, &light, 8.0, 0.0, 1.0).unwrap_err().to_string().contains("glossy"));
        assert!(render_diffuse(&hb, &s.mesh, &prt, &light.with_lmax(2).unwrap()).is_err());
    }
}
