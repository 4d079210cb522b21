//! Back faces (issue 14 part 5): two-sided transfer against closed forms on open meshes, the
//! white furnace, the file and the split bake.
//!
//! * A sphere with a cap cut away (normals out): its inside is every vertex's back side. Inside a
//!   sphere the form factor from a point of the wall to any region of it is the region's area over
//!   the sphere's (the classic spherical-enclosure property), so under a uniform unit light every
//!   back side sees the hole with the cosine-weighted fraction `a` (the removed area over the
//!   whole), and every bounce is uniform too: `B = ρ a Σ_{k=0}^{K} (ρ (1 − a))^k` after K bounces.
//!   The outside is convex: `B = ρ` there, whatever the policy.
//! * A bowl (open lower hemisphere, normals out) holding a small closed ball: the ball's lower half
//!   sees the bowl's inside, which is back faces. Under black those rays bring nothing, so the
//!   white furnace (albedo 1) leaves the ball dark; two-sided lets the light bounce in.
mod common;
use common::tracer;
use shlight_geometry::{shapes, Mesh};
use shlight_transfer::bake::{BackFaces, BACK_STREAM_SALT};
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, bake_diffuse_range, combine_diffuse, Albedo, BakeOptions, BakeStats, DiffusePart, Mode, PrtFile};

/// `B = T·L` under the uniform unit light (`L_00 = 2√π`) from transfer coefficient 0.
fn furnace_b(t00: f32) -> f64 {
    2.0 * std::f64::consts::PI.sqrt() * t00 as f64
}

fn area(m: &Mesh, t: usize) -> f64 {
    m.triangle_area(t)
}

/// The unit sphere without the triangles whose centroid is above `y0`, and the removed area's
/// fraction of the whole.
fn cut_sphere(y0: f32) -> (Mesh, f64) {
    let full = shapes::icosphere([0.0; 3], 1.0, 4);
    let total: f64 = (0..full.triangles.len()).map(|t| area(&full, t)).sum();
    let keep: Vec<usize> = (0..full.triangles.len()).filter(|&t| full.corners(t).iter().map(|c| c[1]).sum::<f32>() / 3.0 <= y0).collect();
    let kept: f64 = keep.iter().map(|&t| area(&full, t)).sum();
    let m = Mesh::from_triangles(full.positions.clone(), keep.iter().map(|&t| full.triangles[t]).collect()).unwrap();
    (m, 1.0 - kept / total)
}

fn used(m: &Mesh) -> Vec<bool> {
    let mut u = vec![false; m.positions.len()];
    m.triangles.iter().flatten().for_each(|&v| u[v as usize] = true);
    u
}

#[test]
fn inside_of_a_cut_sphere_matches_the_enclosure_closed_form() {
    let (mesh, a) = cut_sphere(0.5);
    assert!((a - 0.25).abs() < 0.02, "hole fraction {a}");
    let tr = tracer(&mesh);
    let (rho, k) = (0.8f64, 3usize);
    let o = BakeOptions { lmax: 0, mode: Mode::Interreflected, bounces: k, samples: 1024, albedo: Albedo::Constant(vec![rho as f32]), backfaces: BackFaces::TwoSided, ..Default::default() };
    let two = bake(&mesh, tr.as_ref(), &o, &Silent).unwrap().prt;
    let black = bake(&mesh, tr.as_ref(), &BakeOptions { backfaces: BackFaces::Black, ..o.clone() }, &Silent).unwrap().prt;
    let nv = mesh.positions.len();
    assert_eq!(two.header.backfaces(), BackFaces::TwoSided);
    assert_eq!(black.header.backfaces(), BackFaces::Black);
    assert_eq!((two.diffuse.len(), black.diffuse.len()), (2 * nv, nv));
    // The front sides of the surface trace the same rays under both policies: the same bits
    // (nothing on a convex outside meets a back face; the cap's unused vertices, floating over
    // the hole, do see the inside, and are left out).
    let u = used(&mesh);
    let differ = (0..nv).filter(|&v| u[v] && two.transfer(v, 0) != black.transfer(v, 0)).count();
    assert_eq!(differ, 0, "front transfer differs between the policies at {differ} vertices");
    let want: f64 = rho * a * (0..=k).map(|j| (rho * (1.0 - a)).powi(j as i32)).sum::<f64>();
    let (mut sum, mut count, mut worst) = (0.0, 0usize, 0.0f64);
    for v in (0..nv).filter(|&v| u[v]) {
        let front = furnace_b(two.transfer(v, 0)[0]);
        assert!((front - rho).abs() < 1e-5, "outside vertex {v}: B {front}, want ρ = {rho}");
        let back = furnace_b(two.back_transfer(v, 0).unwrap()[0]);
        sum += back;
        count += 1;
        worst = worst.max((back / want - 1.0).abs());
    }
    let mean = sum / count as f64;
    // Mean over ~2000 vertices: the faceting (icosphere level 4) and the noise well under 1 %.
    assert!((mean / want - 1.0).abs() < 0.01, "inside: mean B {mean:.5}, closed form {want:.5}");
    // Each vertex: 1024 stratified rays, ~20 % of them through the hole.
    assert!(worst < 0.15, "inside: worst vertex off by {:.1} %", 100.0 * worst);
    assert!(black.back_transfer(0, 0).is_none());
}

/// A bowl (the unit sphere's lower half, normals out) holding a ball of radius 0.3.
fn bowl_and_ball() -> Mesh {
    let full = shapes::icosphere([0.0; 3], 1.0, 3);
    let tris: Vec<[u32; 3]> = (0..full.triangles.len()).filter(|&t| full.corners(t).iter().map(|c| c[1]).sum::<f32>() < 0.0).map(|t| full.triangles[t]).collect();
    let mut m = Mesh::from_triangles(full.positions.clone(), tris).unwrap();
    m.append(&shapes::icosphere([0.0, -0.5, 0.0], 0.3, 2));
    m
}

/// The |B − 1| quantile `q` over the used vertices' front sides of a white-furnace bake.
fn furnace_quantile(mesh: &Mesh, backfaces: BackFaces, q: f64) -> f64 {
    let o = BakeOptions { lmax: 0, mode: Mode::Interreflected, bounces: 8, samples: 256, albedo: Albedo::Constant(vec![1.0]), backfaces, ..Default::default() };
    let p = bake(mesh, tracer(mesh).as_ref(), &o, &Silent).unwrap().prt;
    let u = used(mesh);
    let mut e: Vec<f64> = (0..mesh.positions.len()).filter(|&v| u[v]).map(|v| (furnace_b(p.transfer(v, 0)[0]) - 1.0).abs()).collect();
    e.sort_by(|a, b| a.total_cmp(b));
    e[((q * e.len() as f64).ceil() as usize).clamp(1, e.len()) - 1]
}

#[test]
fn white_furnace_of_a_ball_in_a_bowl() {
    let m = bowl_and_ball();
    let two = furnace_quantile(&m, BackFaces::TwoSided, 0.99);
    let black = furnace_quantile(&m, BackFaces::Black, 0.99);
    // Two-sided: every path that does not escape meets a surface of albedo 1 (either side); after
    // 8 bounces what is left is the chance of 9 hits in a row, a few 1e-3 here.
    assert!(two <= 0.05, "two-sided p99 |B − 1| = {two:.4}");
    // Black: the ball's lower half loses what the bowl's inside would have sent.
    assert!(black > 0.2, "black p99 |B − 1| = {black:.4}");
}

#[test]
fn a_two_sided_split_bake_and_its_file_round_trip() {
    let m = bowl_and_ball();
    let tr = tracer(&m);
    let nv = m.positions.len();
    let o = BakeOptions { lmax: 2, mode: Mode::Interreflected, bounces: 2, samples: 32, glossy: true, glossy_samples: Some(32), albedo: Albedo::Constant(vec![0.7, 0.8, 0.9]), backfaces: BackFaces::TwoSided, ..Default::default() };
    let whole = bake(&m, tr.as_ref(), &o, &Silent).unwrap().prt;
    // Parts of uneven sizes, shipped as bytes, in shuffled order.
    let cuts = [0, 7, 300, nv];
    let mut parts: Vec<DiffusePart> = cuts.windows(2).map(|w| bake_diffuse_range(&m, tr.as_ref(), &o, w[0]..w[1], &Silent).unwrap()).collect();
    parts.reverse();
    let parts: Vec<DiffusePart> = parts.iter().map(|p| DiffusePart::from_bytes(&p.to_bytes()).unwrap()).collect();
    assert!(parts.iter().all(|p| p.two_sided));
    let (total, _) = combine_diffuse(&m, &o, parts.clone(), &Silent, &mut BakeStats::default()).unwrap();
    assert_eq!(total, whole.diffuse);
    // A part of the other policy is refused.
    let e = combine_diffuse(&m, &BakeOptions { backfaces: BackFaces::Black, ..o.clone() }, parts, &Silent, &mut BakeStats::default()).unwrap_err();
    assert!(e.to_string().contains("two-sided"), "{e}");
    // The file: flag bit 3, the front, normals and glossy blocks where a one-sided file has them,
    // the back block last.
    let bytes = whole.to_bytes().unwrap();
    let back = PrtFile::from_bytes(&bytes).unwrap();
    assert_eq!(back, whole);
    let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap());
    assert_eq!(u32::from_le_bytes(bytes[76..80].try_into().unwrap()) & 8, 8);
    let (c, n) = (3usize, 9usize);
    let front_end = 128 + 4 * nv * c * n;
    assert_eq!(f(128 + 4 * ((5 * c + 1) * n + 3)), whole.transfer(5, 1)[3]);
    assert_eq!(f(front_end + 4 * (7 * 3 + 2)), whole.normals[7 * 3 + 2]);
    let glossy_at = front_end + 4 * nv * 3;
    assert_eq!(f(glossy_at + 4 * ((2 * c * n + 3) * n + 1)), whole.glossy_matrix(2, 0)[3 * n + 1]);
    let back_at = glossy_at + 4 * whole.glossy.len();
    assert_eq!(f(back_at + 4 * ((5 * c + 1) * n + 3)), whole.back_transfer(5, 1).unwrap()[3]);
    assert_eq!(bytes.len(), back_at + 4 * nv * c * n);
    // The back sides draw from their own stream (not the front's).
    assert_ne!(BACK_STREAM_SALT, 0);
    assert_ne!(whole.transfer(0, 0), whole.back_transfer(0, 0).unwrap());
}

/// Two-sided bakes through obvhs and Embree agree as one-sided ones do (backend_agreement.rs):
/// the same counts and the transfer of both sides within 1e-5 of max |T| on the res4 bunny,
/// whose open base and twin faces send rays to back faces. Skipped without Embree.
#[test]
fn backends_agree_on_a_two_sided_bake() {
    use shlight_geometry::Backend;
    if !Backend::Embree.is_available() {
        assert!(std::env::var_os("SHLIGHT_REQUIRE_EMBREE").is_none(), "SHLIGHT_REQUIRE_EMBREE is set but the Embree backend is not compiled in");
        eprintln!("SKIPPED: the Embree backend is not compiled in");
        return;
    }
    let mesh = common::load("bun_zipper_res4.ply");
    let o = BakeOptions { lmax: 4, mode: Mode::Interreflected, bounces: 3, samples: 64, backfaces: BackFaces::TwoSided, ..Default::default() };
    let run = |b: Backend| bake(&mesh, mesh.tracer(b).unwrap().as_ref(), &o, &Silent).unwrap();
    let (a, e) = (run(Backend::Obvhs), run(Backend::Embree));
    assert_eq!((a.stats.blocked_fraction, a.stats.back_face_fraction, a.stats.gather_entries), (e.stats.blocked_fraction, e.stats.back_face_fraction, e.stats.gather_entries));
    let max_t = a.prt.diffuse.iter().fold(0.0f32, |m, x| m.max(x.abs()));
    let worst = a.prt.diffuse.iter().zip(&e.prt.diffuse).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max) / max_t;
    assert!(worst < 1e-5, "two-sided transfer differs by {worst:e} of max |T| between the backends");
}
