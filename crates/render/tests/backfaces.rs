//! Back faces at the renderer (issue 14 part 5): no black hit pixel under two-sided, the black
//! policy as before, and PRT against the path tracer under the same policy on open meshes.
//!
//! References: the bunny res4 seen from below (its base is open: ~2500 of the 256² pixels meet a
//! back face); a unit sphere with its cap above y = 0.5 cut away, seen from above through the hole,
//! under a uniform unit light, whose inside (every vertex's back side) has the spherical-enclosure
//! closed form `B = ρ a Σ_{k=0}^{K} (ρ (1 − a))^k` (`a` the cut area over the whole: inside a sphere
//! the form factor to any region is its area fraction), and whose convex outside has `B = ρ`.
use shlight_geometry::{shapes, Backend, LoadOptions, Mesh};
use shlight_render::environment::Environment;
use shlight_render::mesh::{trace_primary, trace_primary_with, BackFaces, HitBuffer, Scene, VertexAlbedo};
use shlight_render::pathtrace::{path_trace, path_trace_visibility, PathOptions, Sampling, Visibility};
use shlight_render::perspective::PerspectiveCamera;
use shlight_render::prt::{render_diffuse, render_glossy};
use shlight_sh::ShCoeffs;
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile};
use std::path::PathBuf;

fn uniform(v: f64) -> ShCoeffs {
    let mut c = ShCoeffs::zeros(2, 3).unwrap();
    c.coeff_mut(0).copy_from_slice(&[v * 2.0 * std::f64::consts::PI.sqrt(); 3]);
    c
}

fn bunny() -> Scene {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/meshes/bun_zipper_res4.ply");
    Scene::new(Mesh::load(&p, &LoadOptions::default()).unwrap(), Backend::default()).unwrap()
}

/// From below, looking up into the bunny's open base.
fn below(w: usize) -> PerspectiveCamera {
    PerspectiveCamera::new(w, w, [-0.02, -0.25, 0.0], [-0.02, 0.1, 0.0], [0.0, 0.0, 1.0], 35.0).unwrap()
}

fn bake_ir(s: &Scene, backfaces: BackFaces, rho: f32, bounces: usize, samples: usize) -> PrtFile {
    let o = BakeOptions { lmax: 2, mode: Mode::Interreflected, bounces, samples, albedo: Albedo::Constant(vec![rho]), backfaces, ..Default::default() };
    bake(&s.mesh, s.tracer.as_ref(), &o, &Silent).unwrap().prt
}

/// Hit pixels whose value is 0 in every channel.
fn black_hit_pixels(hb: &HitBuffer, img: &shlight_maps::Image) -> usize {
    (0..hb.hits.len()).filter(|&k| hb.hits[k].is_some() && img.get(k % hb.width, k / hb.width).iter().all(|&c| c == 0.0)).count()
}

#[test]
fn two_sided_leaves_no_black_pixel_and_black_keeps_its_rule() {
    let s = bunny();
    let cam = below(256);
    let black = trace_primary(&s, &cam);
    let two = trace_primary_with(&s, &cam, BackFaces::TwoSided);
    let back_pixels = black.hits.iter().flatten().filter(|h| !h.front).count();
    assert!(back_pixels > 1000, "the camera should see the open base: {back_pixels} back-face pixels");
    assert_eq!(black.black_hits(), back_pixels);
    assert_eq!(two.black_hits(), 0);
    let light = uniform(1.0);
    // PRT, interreflected, two-sided: every hit pixel lit.
    let p2 = bake_ir(&s, BackFaces::TwoSided, 0.8, 3, 64);
    let img2 = render_diffuse(&two, &s.mesh, &p2, &light).unwrap();
    assert_eq!(black_hit_pixels(&two, &img2), 0);
    // The path tracer, two-sided: every hit pixel traced (with 4 paths a deep inside pixel may
    // still draw 0 by chance; the estimate's mean is checked on the open sphere below).
    let albedo = VertexAlbedo::Constant([0.8; 3]);
    let o = PathOptions { spp: 4, bounces: 3, seed: 1, sampling: Sampling::Cosine };
    let (_, st2) = path_trace(&s, &two, &Environment::Sh(light.clone()), &albedo, &o, &|_, _| {}).unwrap();
    assert_eq!(st2.pixels, two.covered());
    // Black: a back hit is 0; a front hit is the barycentric blend of the vertices' T·L, which the
    // test computes itself from the file (T·L = 2√π T_00 under the unit light).
    let p1 = bake_ir(&s, BackFaces::Black, 0.8, 3, 64);
    let img1 = render_diffuse(&black, &s.mesh, &p1, &light).unwrap();
    let l00 = 2.0 * std::f64::consts::PI.sqrt();
    for (k, h) in black.hits.iter().enumerate() {
        let px = img1.get(k % 256, k / 256);
        match h {
            Some(h) if !h.front => assert_eq!(px, [0.0; 3], "back-face pixel {k}"),
            Some(h) => {
                let tri = s.mesh.triangles[h.triangle as usize];
                let want: f64 = (0..3).map(|j| h.bary[j] as f64 * l00 * p1.transfer(tri[j] as usize, 0)[0] as f64).sum();
                assert!((px[0] as f64 - want).abs() < 1e-5, "pixel {k}: {} vs {want}", px[0]);
            }
            None => assert_eq!(px, [0.0; 3]),
        }
    }
    // A two-sided hit buffer cannot be shaded with a bake of black back faces.
    let e = render_diffuse(&two, &s.mesh, &p1, &light).unwrap_err();
    assert!(e.to_string().contains("two-sided"), "{e}");
    // The black path tracer leaves back-face pixels black, as before.
    let (pt1, st1) = path_trace(&s, &black, &Environment::Sh(light), &albedo, &o, &|_, _| {}).unwrap();
    for (k, h) in black.hits.iter().enumerate() {
        if h.is_some_and(|h| !h.front) {
            assert_eq!(pt1.get(k % 256, k / 256), [0.0; 3], "back-face pixel {k}");
        }
    }
    assert_eq!(st1.pixels, black.covered() - back_pixels);
}

/// The unit sphere without the triangles whose centroid is above y = 0.5, and the cut area's
/// fraction of the whole.
fn cut_sphere() -> (Scene, f64) {
    let full = shapes::icosphere([0.0; 3], 1.0, 4);
    let total: f64 = (0..full.triangles.len()).map(|t| full.triangle_area(t)).sum();
    let keep: Vec<usize> = (0..full.triangles.len()).filter(|&t| full.corners(t).iter().map(|c| c[1]).sum::<f32>() / 3.0 <= 0.5).collect();
    let kept: f64 = keep.iter().map(|&t| full.triangle_area(t)).sum();
    let m = Mesh::from_triangles(full.positions.clone(), keep.iter().map(|&t| full.triangles[t]).collect()).unwrap();
    (Scene::new(m, Backend::default()).unwrap(), 1.0 - kept / total)
}

/// Mean of channel 0 over the hit pixels with `front == want_front`.
fn mean_over(hb: &HitBuffer, img: &shlight_maps::Image, want_front: bool) -> (f64, usize) {
    let ks: Vec<usize> = (0..hb.hits.len()).filter(|&k| hb.hits[k].is_some_and(|h| h.front == want_front)).collect();
    (ks.iter().map(|&k| img.get(k % hb.width, k / hb.width)[0] as f64).sum::<f64>() / ks.len().max(1) as f64, ks.len())
}

#[test]
fn prt_and_the_path_tracer_agree_inside_an_open_sphere() {
    let (s, a) = cut_sphere();
    let cam = PerspectiveCamera::new(96, 96, [0.0, 4.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 30.0).unwrap();
    let hb = trace_primary_with(&s, &cam, BackFaces::TwoSided);
    let (rho, k) = (0.8f64, 3usize);
    let want_in = rho * a * (0..=k).map(|j| (rho * (1.0 - a)).powi(j as i32)).sum::<f64>();
    let light = uniform(1.0);
    let prt = bake_ir(&s, BackFaces::TwoSided, rho as f32, k, 512);
    let img = render_diffuse(&hb, &s.mesh, &prt, &light).unwrap();
    let o = PathOptions { spp: 64, bounces: k, seed: 3, sampling: Sampling::Cosine };
    let (pt, _) = path_trace(&s, &hb, &Environment::Sh(light.clone()), &VertexAlbedo::Constant([rho as f32; 3]), &o, &|_, _| {}).unwrap();
    let (prt_in, n_in) = mean_over(&hb, &img, false);
    let (pt_in, _) = mean_over(&hb, &pt, false);
    let (prt_out, n_out) = mean_over(&hb, &img, true);
    let (pt_out, _) = mean_over(&hb, &pt, true);
    assert!(n_in > 1000 && n_out > 500, "{n_in} inside and {n_out} outside pixels");
    // Inside: both within 2 % of the closed form (faceting, per-vertex interpolation, noise).
    assert!((prt_in / want_in - 1.0).abs() < 0.02, "PRT inside {prt_in:.4}, closed form {want_in:.4}");
    assert!((pt_in / want_in - 1.0).abs() < 0.02, "path tracer inside {pt_in:.4}, closed form {want_in:.4}");
    // Outside: ρ for PRT (nothing blocks a convex surface's vertices), the path tracer within
    // 1e-3 (a few rim pixels' paths from the interpolated normal reach into the hole).
    assert!((prt_out - rho).abs() < 1e-4 && (pt_out - rho).abs() < 1e-3, "outside {prt_out} {pt_out}");
    // Visibility off (direct light, no self-shadowing): ρ everywhere, inside too.
    let o0 = PathOptions { bounces: 0, ..o };
    let (off, st) = path_trace_visibility(&s, &hb, &Environment::Sh(light.clone()), &VertexAlbedo::Constant([rho as f32; 3]), Visibility::Off, &o0, &|_, _| {}, &|| false).unwrap();
    assert_eq!(st.rays, 0);
    let (off_in, _) = mean_over(&hb, &off, false);
    assert!((off_in - rho).abs() < 1e-4, "visibility off inside: {off_in}");
    // Glossy PRT on the same two-sided bake: kd × diffuse uses the back sides' radiance at back
    // hits (kd 1, ks 0 is the diffuse image), and the lobe about the flipped normal inside sees the
    // wall and the hole: between 0 and the unit light, never black.
    let og = BakeOptions { lmax: 2, mode: Mode::Shadowed, samples: 64, glossy: true, glossy_samples: Some(256), albedo: Albedo::Constant(vec![rho as f32]), backfaces: BackFaces::TwoSided, ..Default::default() };
    let g = bake(&s.mesh, s.tracer.as_ref(), &og, &Silent).unwrap().prt;
    let kd_only = render_glossy(&hb, &s.mesh, &g, &light, 8.0, 1.0, 0.0).unwrap();
    assert_eq!(kd_only.data(), render_diffuse(&hb, &s.mesh, &g, &light).unwrap().data());
    let lobe = render_glossy(&hb, &s.mesh, &g, &light, 8.0, 0.0, 1.0).unwrap();
    let (lobe_in, _) = mean_over(&hb, &lobe, false);
    assert!(lobe_in > 0.05 && lobe_in < 1.0, "glossy lobe inside: {lobe_in}");
}
