//! The white furnace of issue 14 (part 5): interreflected transfer with albedo 1 under a uniform
//! unit light, per back-face policy. A closed surface of albedo 1 in a uniform unit environment
//! has radiance exactly 1 everywhere (every path either escapes, radiance 1, or meets a surface
//! of radiance 1), so `|B − 1|` at each vertex measures what the bake loses: paths cut off after
//! the last bounce (deep concavities), and light a back face swallows under `--backfaces black`.
//!
//! `B_p = T_p · L` with `L` the unit light's coefficients (`L_00 = 2√π`, the rest 0), so
//! `B_p = 2√π T_p,00` and lmax 0 gives the same `B` as any lmax. Printed per mesh and policy:
//! median, p90, p99 and max of `|B − 1|` over the vertices' front sides, the fraction above 0.1,
//! the vertices whose front side sees no sky directly (`B⁰ = 0`: every ray of the first pass
//! blocked) and those no light reaches within the bounces (`B = 0`: closed pockets, dark under
//! any policy); for two-sided also the back sides.
//!
//! ```text
//! cargo run --release -p shlight-transfer --example white_furnace -- [MESH...] [--samples N] [--bounces B] [--pockets DIR]
//! ```
//! `--pockets DIR` also writes `DIR/<mesh>_pockets.ply`: the mesh with vertex colours, white, and
//! red at the vertices whose front side sees no sky (for `shlight render … --mode irradiance`,
//! which takes the albedo from the vertex colours).
//! (default: the bunny, dragon and Happy Buddha at res4, 256 rays per vertex, 8 bounces, seed 1).
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode};
use shlight_transfer::bake::BackFaces;
use std::path::PathBuf;
use std::time::Instant;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// The `q`-quantile of sorted values (nearest rank).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[k]
}

/// One side's row over the vertices `used` (those some triangle uses): the |B − 1|
/// distribution, the fraction > 0.1, the vertices that see no sky directly and those no light
/// reaches, then p99 and the fraction > 0.1 over the vertices that see the sky.
fn row(label: &str, b: &[f64], b0: &[f64], used: &[bool]) -> String {
    let sorted = |keep: &dyn Fn(usize) -> bool| {
        let mut e: Vec<f64> = (0..b.len()).filter(|&v| used[v] && keep(v)).map(|v| (b[v] - 1.0).abs()).collect();
        e.sort_by(|a, b| a.total_cmp(b));
        e
    };
    let over = |e: &[f64]| 100.0 * e.iter().filter(|&&x| x > 0.1).count() as f64 / e.len().max(1) as f64;
    let e = sorted(&|_| true);
    let sky = sorted(&|v| b0[v] > 0.0);
    let no_sky = (0..b.len()).filter(|&v| used[v] && b0[v] == 0.0).count();
    let unreached = (0..b.len()).filter(|&v| used[v] && b[v] == 0.0).count();
    format!(
        "| {label} | {:.4} | {:.4} | {:.4} | {:.4} | {:.2} % | {no_sky} | {unreached} | {:.4} | {:.2} % |",
        quantile(&e, 0.5),
        quantile(&e, 0.9),
        quantile(&e, 0.99),
        e.last().copied().unwrap_or(f64::NAN),
        over(&e),
        quantile(&sky, 0.99),
        over(&sky)
    )
}

/// An ASCII PLY of `mesh` with vertex colours: red where `b0` is 0 (no direct sky), else white.
fn pockets_ply(mesh: &Mesh, b0: &[f64]) -> String {
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions.len(),
        mesh.triangles.len()
    );
    for (p, &b) in mesh.positions.iter().zip(b0) {
        let g = if b == 0.0 { 0 } else { 255 };
        s += &format!("{} {} {} 255 {g} {g}\n", p[0], p[1], p[2]);
    }
    for t in &mesh.triangles {
        s += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    s
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let samples: usize = arg(&args, "--samples", 256);
    let bounces: usize = arg(&args, "--bounces", 8);
    let pockets: Option<PathBuf> = args.iter().position(|a| a == "--pockets").and_then(|i| args.get(i + 1)).map(PathBuf::from);
    let mut meshes: Vec<PathBuf> = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i].starts_with("--") {
            i += 2;
            continue;
        }
        meshes.push(PathBuf::from(&args[i]));
        i += 1;
    }
    if meshes.is_empty() {
        meshes = ["bun_zipper_res4.ply", "dragon_vrip_res4.ply", "happy_vrip_res4.ply"].iter().map(|m| PathBuf::from("data/meshes").join(m)).collect();
    }
    println!("white furnace: albedo 1, uniform unit light, {bounces} bounces, {samples} rays per vertex and side, seed 1, lmax 0");
    println!();
    println!("| mesh, policy, side | median \\|B−1\\| | p90 | p99 | max | > 0.1 | no direct sky | unreached | p99, sky seen | > 0.1, sky seen |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let l00 = 2.0 * std::f64::consts::PI.sqrt();
    for path in &meshes {
        let mesh = Mesh::load(path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        let tracer = mesh.tracer(Backend::default()).expect("tracer");
        let nv = mesh.positions.len();
        // Vertices no triangle uses are never drawn: left out of every statistic.
        let mut used = vec![false; nv];
        mesh.triangles.iter().flatten().for_each(|&v| used[v as usize] = true);
        let unused = used.iter().filter(|u| !**u).count();
        let name = path.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        for policy in BackFaces::ALL {
            let o = BakeOptions {
                lmax: 0,
                mode: Mode::Interreflected,
                bounces,
                samples,
                albedo: Albedo::Constant(vec![1.0]),
                seed: 1,
                keep_bounces: true,
                backfaces: policy,
                ..Default::default()
            };
            let t = Instant::now();
            let r = bake(&mesh, tracer.as_ref(), &o, &Silent).unwrap_or_else(|e| panic!("{e}"));
            let secs = t.elapsed().as_secs_f64();
            let b: Vec<f64> = r.prt.diffuse.iter().map(|&t| l00 * t as f64).collect();
            let b0: Vec<f64> = r.bounce_transfer[0].iter().map(|&t| l00 * t as f64).collect();
            println!("{}", row(&format!("{name} ({} v), {}, front", nv - unused, policy.name()), &b[..nv], &b0[..nv], &used));
            if policy == BackFaces::TwoSided {
                println!("{}", row(&format!("{name}, {}, back", policy.name()), &b[nv..], &b0[nv..], &used));
                if let Some(dir) = &pockets {
                    let out = dir.join(format!("{}_pockets.ply", name.trim_end_matches(".ply")));
                    std::fs::write(&out, pockets_ply(&mesh, &b0[..nv])).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
                    eprintln!("wrote {}", out.display());
                }
            }
            eprintln!("{name} {}: baked in {secs:.1} s, {:.2} % of the rays hit a back face; {unused} vertices no triangle uses", policy.name(), 100.0 * r.stats.back_face_fraction);
        }
    }
}
