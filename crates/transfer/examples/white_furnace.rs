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
//!
//! `--split K` (with `--bounces B > K`, e.g. `--bounces 64 --split 8`) also splits the two-sided
//! front error at K bounces into the **series truncation** `B_B − B_K` (light that needs more than
//! K bounces: one bake, `B_K` the partial sum of its kept bounces `T⁰ … T^K`, so the two share
//! every ray) and what is left at B, `B_B − 1` (the policy, the noise, and the tail beyond B,
//! estimated per vertex from the last ratio `r = T^B / T^{B−1}` as `T^B r / (1 − r)`). It counts
//! the vertices that see the sky with `|B_K − 1| > 0.05` but `|B_B − 1| ≤ 0.05` (folds whose
//! light needs more than K bounces), and with `--pockets DIR` writes `DIR/<mesh>_slow.ply`:
//! white, those vertices orange, the vertices still above 0.05 at B blue, no direct sky red.
//!
//! `--cut-sphere` checks the bounce series itself: the inside of a unit icosphere (level 4)
//! with the cap `y > 0.5` cut away sees the hole with the fraction `a` of the sphere's area from
//! every point (the spherical-enclosure property), so with albedo 1 after n bounces
//! `B_n = a Σ_{k≤n} (1 − a)^k = 1 − (1 − a)^{n+1}` exactly; it prints the mean over the inside
//! (back sides) at every n against that closed form.
use shlight_geometry::{shapes, Backend, LoadOptions, Mesh};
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

/// `B_n` per node: `2√π Σ_{k≤n} T^k_00` from the kept bounces (lmax 0, one channel).
fn partial_sum(kept: &[Vec<f32>], n: usize) -> Vec<f64> {
    let l00 = 2.0 * std::f64::consts::PI.sqrt();
    let mut b = vec![0.0f64; kept[0].len()];
    for t in &kept[..=n.min(kept.len() - 1)] {
        for (x, &y) in b.iter_mut().zip(t) {
            *x += l00 * y as f64;
        }
    }
    b
}

/// The tail beyond the last kept bounce B, per node: `T^B r/(1 − r)` with `r = T^B / T^{B−1}`
/// (the series is geometric once its slowest mode dominates), 0 where it has died out or r ≥ 1.
fn tail_estimate(kept: &[Vec<f32>]) -> Vec<f64> {
    let l00 = 2.0 * std::f64::consts::PI.sqrt();
    let (last, prev) = (&kept[kept.len() - 1], &kept[kept.len() - 2]);
    last.iter()
        .zip(prev)
        .map(|(&t, &p)| {
            let (t, p) = (t as f64, p as f64);
            if p > 0.0 && t > 0.0 && t < p {
                let r = t / p;
                l00 * t * r / (1.0 - r)
            } else {
                0.0
            }
        })
        .collect()
}

/// The front-side split of `--split K` (see the module docs) for one mesh: prints the table row
/// and returns the per-vertex class (0 fine, 1 slow series: off at K, within 0.05 at B, 2 still
/// off at B, 3 no direct sky).
fn split_row(name: &str, kept: &[Vec<f32>], nv: usize, k: usize, used: &[bool]) -> (String, Vec<u8>) {
    let bk = partial_sum(kept, k);
    let bb = partial_sum(kept, kept.len() - 1);
    let b0 = partial_sum(kept, 0);
    let tail = tail_estimate(kept);
    let sky: Vec<usize> = (0..nv).filter(|&v| used[v] && b0[v] > 0.0).collect();
    let sorted = |f: &dyn Fn(usize) -> f64| {
        let mut e: Vec<f64> = sky.iter().map(|&v| f(v)).collect();
        e.sort_by(|a, b| a.total_cmp(b));
        e
    };
    let err_k = sorted(&|v| (bk[v] - 1.0).abs());
    let err_b = sorted(&|v| (bb[v] - 1.0).abs());
    let trunc = sorted(&|v| bb[v] - bk[v]);
    let tails = sorted(&|v| tail[v]);
    let err_inf = sorted(&|v| (bb[v] + tail[v] - 1.0).abs());
    let mut class = vec![0u8; nv];
    let (mut off_k, mut slow, mut still) = (0usize, 0usize, 0usize);
    let still_with_tail = sky.iter().filter(|&&v| (bb[v] + tail[v] - 1.0).abs() > 0.05).count();
    for v in 0..nv {
        if !used[v] {
            continue;
        }
        if b0[v] == 0.0 {
            class[v] = 3;
            continue;
        }
        if (bk[v] - 1.0).abs() > 0.05 {
            off_k += 1;
            if (bb[v] - 1.0).abs() <= 0.05 {
                slow += 1;
                class[v] = 1;
            } else {
                still += 1;
                class[v] = 2;
            }
        } else if (bb[v] - 1.0).abs() > 0.05 {
            still += 1;
            class[v] = 2;
        }
    }
    let row = format!(
        "| {name} ({} v seeing the sky) | {:.4} | {:.4} | {:.4} | {:.2e} | {:.4} | {off_k} | {slow} | {still} | {still_with_tail} |",
        sky.len(),
        quantile(&err_k, 0.99),
        quantile(&trunc, 0.99),
        quantile(&err_b, 0.99),
        quantile(&tails, 0.99),
        quantile(&err_inf, 0.99),
    );
    (row, class)
}

/// An ASCII PLY of `mesh` coloured by the classes of [`split_row`]: white, orange (slow series),
/// blue (still off), red (no direct sky).
fn classes_ply(mesh: &Mesh, class: &[u8]) -> String {
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions.len(),
        mesh.triangles.len()
    );
    for (p, &c) in mesh.positions.iter().zip(class) {
        let rgb = match c {
            1 => (255, 140, 0),
            2 => (40, 90, 255),
            3 => (255, 0, 0),
            _ => (255, 255, 255),
        };
        s += &format!("{} {} {} {} {} {}\n", p[0], p[1], p[2], rgb.0, rgb.1, rgb.2);
    }
    for t in &mesh.triangles {
        s += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    s
}

/// `--cut-sphere`: the bake's bounce series inside an open sphere against its closed form.
fn cut_sphere(samples: usize, bounces: usize) {
    let full = shapes::icosphere([0.0; 3], 1.0, 4);
    let total: f64 = (0..full.triangles.len()).map(|t| full.triangle_area(t)).sum();
    let keep: Vec<usize> = (0..full.triangles.len()).filter(|&t| full.corners(t).iter().map(|c| c[1]).sum::<f32>() / 3.0 <= 0.5).collect();
    let kept_area: f64 = keep.iter().map(|&t| full.triangle_area(t)).sum();
    let a = 1.0 - kept_area / total;
    let mesh = Mesh::from_triangles(full.positions.clone(), keep.iter().map(|&t| full.triangles[t]).collect()).expect("cut sphere");
    let tracer = mesh.tracer(Backend::default()).expect("tracer");
    let o = BakeOptions {
        lmax: 0,
        mode: Mode::Interreflected,
        bounces,
        samples,
        albedo: Albedo::Constant(vec![1.0]),
        seed: 1,
        keep_bounces: true,
        backfaces: BackFaces::TwoSided,
        ..Default::default()
    };
    let r = bake(&mesh, tracer.as_ref(), &o, &Silent).unwrap_or_else(|e| panic!("{e}"));
    let nv = mesh.positions.len();
    let mut used = vec![false; nv];
    mesh.triangles.iter().flatten().for_each(|&v| used[v as usize] = true);
    let inside: Vec<usize> = (0..nv).filter(|&v| used[v]).map(|v| nv + v).collect();
    println!("cut sphere (icosphere level 4, cap y > 0.5 removed, hole fraction a = {a:.5}), albedo 1, {samples} rays per vertex and side, inside = back sides of {} vertices", inside.len());
    println!();
    println!("| bounces n | mean B_n inside | closed form 1 − (1 − a)^(n+1) | ratio − 1 |");
    println!("|---|---|---|---|");
    for n in 0..=bounces {
        if n > 10 && n % 8 != 0 && n != bounces {
            continue;
        }
        let b = partial_sum(&r.bounce_transfer, n);
        let mean = inside.iter().map(|&v| b[v]).sum::<f64>() / inside.len() as f64;
        let want = 1.0 - (1.0 - a).powi(n as i32 + 1);
        println!("| {n} | {mean:.5} | {want:.5} | {:+.2e} |", mean / want - 1.0);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let samples: usize = arg(&args, "--samples", 256);
    let bounces: usize = arg(&args, "--bounces", 8);
    let split: Option<usize> = args.iter().position(|a| a == "--split").and_then(|i| args.get(i + 1)).and_then(|v| v.parse().ok());
    if args.iter().any(|a| a == "--cut-sphere") {
        cut_sphere(samples, bounces);
        return;
    }
    if let Some(k) = split {
        assert!(k < bounces, "--split {k} needs --bounces above it (given {bounces})");
    }
    let mut split_rows: Vec<String> = Vec::new();
    let pockets: Option<PathBuf> = args.iter().position(|a| a == "--pockets").and_then(|i| args.get(i + 1)).map(PathBuf::from);
    let mut meshes: Vec<PathBuf> = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i] == "--cut-sphere" {
            i += 1;
            continue;
        }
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
                if let Some(k) = split {
                    let (line, class) = split_row(&name, &r.bounce_transfer, nv, k, &used);
                    split_rows.push(line);
                    if let Some(dir) = &pockets {
                        let out = dir.join(format!("{}_slow.ply", name.trim_end_matches(".ply")));
                        std::fs::write(&out, classes_ply(&mesh, &class)).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
                        eprintln!("wrote {}", out.display());
                    }
                }
            }
            eprintln!("{name} {}: baked in {secs:.1} s, {:.2} % of the rays hit a back face; {unused} vertices no triangle uses", policy.name(), 100.0 * r.stats.back_face_fraction);
        }
    }
    if let Some(k) = split {
        println!();
        println!("Two-sided, front sides that see the sky: |B − 1| at {k} and at {bounces} bounces, the truncation B_{bounces} − B_{k}, the tail beyond {bounces} (estimated), and vertices with |B_{k} − 1| > 0.05 (of them: within 0.05 at {bounces}, the slow series; still above)");
        println!();
        println!("| mesh | p99 \\|B_{k} − 1\\| | p99 B_{bounces} − B_{k} | p99 \\|B_{bounces} − 1\\| | p99 tail > {bounces} | p99 \\|B_{bounces} + tail − 1\\| | off at {k} | of them within 0.05 at {bounces} | above 0.05 at {bounces} | above 0.05 with the tail |");
        println!("|---|---|---|---|---|---|---|---|---|---|");
        for l in &split_rows {
            println!("{l}");
        }
    }
}
