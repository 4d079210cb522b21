//! Every trace mode of the coherent calls (single rays, packets of 4/8/16, one coherent stream)
//! gives the single-ray answers bit for bit: the same occlusion bits, and the same closest hit (triangle, and `t`, `u`,
//! `v` compared as bits). The reference is the single-ray path of the same backend, which the
//! agreement tests check against obvhs and against closed forms.
//!
//! The batches are what a PRT bake sends (one vertex's rays, all from one origin, in lengths that
//! are and are not multiples of the packet widths) and, to cover the packet lanes' bookkeeping,
//! batches mixing invalid rays (NaN origin, zero direction, tmin > tmax), finite `tmax` and
//! `tmin > 0` with ordinary ones.
mod common;
use common::*;
use shlight_geometry::{spawn_ray, Backend, Hit, LoadOptions, Mesh, Ray, RayTracer};

/// The trace modes, by name (the type is reached through `Mesh::tracer_with`'s argument).
const MODES: [&str; 5] = ["single", "packet4", "packet8", "packet16", "stream"];

fn tracer(mesh: &Mesh, backend: Backend, mode: &str) -> Box<dyn RayTracer> {
    mesh.tracer_with(backend, mode.parse().expect("mode name")).expect("tracer builds")
}

fn hit_bits(h: &Option<Hit>) -> Option<(u32, u32, u32, u32)> {
    h.map(|h| (h.triangle, h.t.to_bits(), h.u.to_bits(), h.v.to_bits()))
}

/// Trace `batches` (each one call) in `mode` and in single-ray mode; panic at the first
/// difference. Returns (rays, occluded, hits) of the reference for the caller's sanity checks.
fn same_as_single(name: &str, mesh: &Mesh, backend: Backend, batches: &[Vec<Ray>]) -> (usize, usize, usize) {
    let single = tracer(mesh, backend, "single");
    let trace = |t: &dyn RayTracer| -> (Vec<Vec<bool>>, Vec<Vec<Option<Hit>>>) {
        let occ = batches
            .iter()
            .map(|b| {
                let mut o = vec![false; b.len()];
                t.occluded_coherent(b, &mut o);
                o
            })
            .collect();
        let hits = batches
            .iter()
            .map(|b| {
                let mut o = vec![None; b.len()];
                t.closest_hit_coherent(b, &mut o);
                o
            })
            .collect();
        (occ, hits)
    };
    let (occ0, hits0) = trace(single.as_ref());
    for mode in &MODES[1..] {
        let t = tracer(mesh, backend, mode);
        let (occ, hits) = trace(t.as_ref());
        for (bi, b) in batches.iter().enumerate() {
            for j in 0..b.len() {
                assert_eq!(occ[bi][j], occ0[bi][j], "{name}, {backend} {mode}: occluded differs from single rays at batch {bi} ray {j}: {:?}", b[j]);
                assert_eq!(
                    hit_bits(&hits[bi][j]),
                    hit_bits(&hits0[bi][j]),
                    "{name}, {backend} {mode}: closest hit differs from single rays at batch {bi} ray {j}: {:?} vs {:?}",
                    hits[bi][j],
                    hits0[bi][j]
                );
            }
        }
    }
    let rays = batches.iter().map(|b| b.len()).sum();
    let occluded = occ0.iter().flatten().filter(|o| **o).count();
    let hits = hits0.iter().flatten().filter(|h| h.is_some()).count();
    (rays, occluded, hits)
}

/// One batch per vertex (every `stride`-th): `per_vertex` rays from the offset vertex into its
/// normal's hemisphere, as the bake sends them.
fn vertex_batches(mesh: &Mesh, per_vertex: usize, stride: usize, seed: u64) -> Vec<Vec<Ray>> {
    let mut rng = Rng::new(seed);
    let eps = mesh.bounds().ray_offset();
    (0..mesh.positions.len())
        .step_by(stride)
        .map(|v| {
            let (p, n) = (mesh.positions[v], mesh.normals[v]);
            (0..per_vertex).map(|_| spawn_ray(p, n, f32x3(rng.hemisphere(f64x3(n))), eps, f32::INFINITY)).collect()
        })
        .collect()
}

/// Batches of 1..=40 rays from random points inside the bounding box in random directions, with
/// about one ray in five invalid, one in five with a finite `tmax`, one in ten with `tmin > 0`.
fn mixed_batches(mesh: &Mesh, batches: usize, seed: u64) -> Vec<Vec<Ray>> {
    let mut rng = Rng::new(seed);
    let b = mesh.bounds();
    let diag = b.diagonal();
    (0..batches)
        .map(|i| {
            let len = 1 + i % 40;
            (0..len)
                .map(|_| {
                    let o = [0, 1, 2].map(|k| rng.range(b.min[k] as f64, b.max[k] as f64) as f32);
                    let mut r = Ray::new(o, f32x3(rng.sphere()));
                    match (rng.f64() * 10.0) as u32 {
                        0 => r.origin[1] = f32::NAN,
                        1 => r.dir = [0.0; 3],
                        2 => r.tmax = diag * rng.f32() * 0.3,
                        3 => r.tmin = diag * rng.f32() * 0.3,
                        4 => {
                            r.tmin = 1.0;
                            r.tmax = 0.5;
                        }
                        _ => {}
                    }
                    r
                })
                .collect()
        })
        .collect()
}

#[test]
fn every_trace_mode_gives_the_single_ray_answers() {
    let bunny = Mesh::load(&mesh_path("bun_zipper_res4.ply"), &LoadOptions::default()).expect("res4 bunny");
    let res2 = Mesh::load(&mesh_path("bun_zipper_res2.ply"), &LoadOptions::default()).expect("res2 bunny");
    for backend in Backend::available() {
        for (name, mesh) in [("res4", &bunny), ("res2", &res2)] {
            // 64 rays (a multiple of every width) and 37 (of none), every vertex / every 4th.
            let (n, occ, hits) = same_as_single(&format!("{name} 64 per vertex"), mesh, backend, &vertex_batches(mesh, 64, if name == "res4" { 1 } else { 4 }, 1));
            assert!(occ > n / 10 && hits == occ, "{name}: {occ} of {n} bake rays blocked, {hits} hits: the test needs a self-shadowing mesh");
            same_as_single(&format!("{name} 37 per vertex"), mesh, backend, &vertex_batches(mesh, 37, 7, 2));
            let (n, occ, hits) = same_as_single(&format!("{name} mixed"), mesh, backend, &mixed_batches(mesh, 400, 3));
            assert!(occ > 0 && occ < n && hits == occ, "{name} mixed: {occ} of {n} occluded, {hits} hits");
        }
    }
}

#[test]
fn trace_modes_parse_and_report() {
    for name in MODES {
        let t = tracer(&shlight_geometry::shapes::icosphere([0.0; 3], 1.0, 1), Backend::Obvhs, name);
        // obvhs has no packet traversal: it reports single rays whatever it was asked for.
        assert_eq!(t.trace_mode().to_string(), "single");
    }
    if Backend::Embree.is_available() {
        for name in MODES {
            let t = tracer(&shlight_geometry::shapes::icosphere([0.0; 3], 1.0, 1), Backend::Embree, name);
            let expected = if name == "stream" && shlight_geometry::embree_version().is_some_and(|v| v.starts_with('4')) { "packet8" } else { name };
            assert_eq!(t.trace_mode().to_string(), expected);
        }
    }
}
