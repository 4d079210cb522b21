//! Diagnostic: the bake's diffuse rays traced with single rays and with one other trace mode;
//! prints every ray whose closest hit differs (triangle, t, u, v bits).
//! `cargo run --release -p shlight-transfer --example trace_mode_diff -- [MESH] [--mode packet8] [--samples 1024]`
use shlight_geometry::{spawn_ray, Backend, LoadOptions, Mesh};
use shlight_sh::rng::Rng;
use shlight_transfer::sampling::cosine_hemisphere;
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |name: &str, d: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned().unwrap_or(d.to_string());
    let mesh_path = args.first().filter(|a| !a.starts_with("--")).map(PathBuf::from).unwrap_or_else(|| PathBuf::from("data/meshes/bun_zipper.ply"));
    let mode = arg("--mode", "packet8");
    let ns: usize = arg("--samples", "1024").parse().unwrap();
    let stride: usize = arg("--stride", "1").parse().unwrap();
    let mesh = Mesh::load(&mesh_path, &LoadOptions::default()).unwrap();
    let single = mesh.tracer_with(Backend::Embree, "single".parse().unwrap()).unwrap();
    let other = mesh.tracer_with(Backend::Embree, mode.parse().unwrap()).unwrap();
    let eps = mesh.bounds().ray_offset();
    let (mut occ_d, mut tri_d, mut t_d, mut uv_d, mut hm_d, mut n) = (0, 0, 0, 0, 0, 0);
    let mut dirs = vec![[0.0f32; 3]; ns];
    for v in (0..mesh.positions.len()).step_by(stride) {
        let nrm = mesh.normals[v];
        cosine_hemisphere(nrm, &mut Rng::stream(1, v as u64), &mut dirs);
        let rays: Vec<_> = dirs.iter().map(|&d| spawn_ray(mesh.positions[v], nrm, d, eps, f32::INFINITY)).collect();
        let (mut a, mut b) = (vec![None; ns], vec![None; ns]);
        single.closest_hit(&rays, &mut a);
        other.closest_hit_coherent(&rays, &mut b);
        let (mut oa, mut ob) = (vec![false; ns], vec![false; ns]);
        single.occluded(&rays, &mut oa);
        other.occluded_coherent(&rays, &mut ob);
        n += ns;
        for j in 0..ns {
            occ_d += (oa[j] != ob[j]) as usize;
            match (a[j], b[j]) {
                (Some(x), Some(y)) if x != y => {
                    if x.triangle != y.triangle { tri_d += 1 } else if x.t != y.t { t_d += 1 } else { uv_d += 1 }
                    if tri_d + t_d + uv_d <= 10 {
                        println!("vertex {v} ray {j}: single {x:?} vs {mode} {y:?}");
                    }
                }
                (None, None) | (Some(_), Some(_)) => {}
                _ => hm_d += 1,
            }
        }
    }
    println!("{n} rays: occluded differs {occ_d}, hit/miss {hm_d}, triangle {tri_d}, t (same triangle) {t_d}, u/v only {uv_d}");
}
