//! The PRT bake's effective ray rate in every trace mode of a backend (BENCHMARKS.md, "PRT bake:
//! packets and sample sets (issue 17, part 2)"): the same bake (default: the full bunny,
//! interreflected, 3 bounces, lmax 4, 1024 stratified samples, black back faces, as in issue 17's
//! figure) with single rays, packets of 4/8/16 and one coherent stream, in rounds that alternate
//! the modes so that load changes on a shared machine hit all of them alike. Each mode's figure is
//! its best round. Every mode's `.prt` must equal the single-ray one byte for byte (checked).
//!
//! ```text
//! cargo run --release -p shlight-transfer --example prt_trace_modes -- [MESH] [--samples 1024]
//!     [--bounces 3] [--mode interreflected|shadowed] [--rounds 3] [--modes single,packet8,…]
//!     [--backend embree|obvhs]
//! ```
//! Effective rays/s = diffuse rays / whole-bake wall time (the issue's figure); the diffuse
//! pass's own rate (tracing and SH accumulation) is printed beside it.
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, trace_throughput, BakeOptions, Mode, Sampler};
use std::path::PathBuf;
use std::time::Instant;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh_path = args.first().filter(|a| !a.starts_with("--")).map(PathBuf::from).unwrap_or_else(|| PathBuf::from("data/meshes/bun_zipper.ply"));
    let samples: usize = arg(&args, "--samples", 1024);
    let mode: Mode = arg::<String>(&args, "--mode", "interreflected".into()).parse().expect("--mode shadowed|interreflected");
    let bounces: usize = arg(&args, "--bounces", if mode == Mode::Interreflected { 3 } else { 0 });
    let rounds: usize = arg(&args, "--rounds", 3);
    let modes: Vec<String> = arg::<String>(&args, "--modes", "single,packet4,packet8,packet16,stream".into()).split(',').map(String::from).collect();
    let backend: Backend = arg::<String>(&args, "--backend", Backend::default().name().into()).parse().expect("--backend");
    let mesh = Mesh::load(&mesh_path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let tracers: Vec<_> = modes.iter().map(|m| mesh.tracer_with(backend, m.parse().expect("--modes: single, packet4, packet8, packet16, stream")).expect("tracer")).collect();
    let o = BakeOptions { lmax: 4, mode, bounces, samples, seed: 1, sampler: Sampler::Stratified, ..Default::default() };
    println!(
        "{}: {} vertices, {} triangles; {} {}, {} bounces, lmax 4, {samples} samples; {} threads; load average {}",
        mesh_path.display(),
        mesh.positions.len(),
        mesh.triangles.len(),
        backend,
        mode.name(),
        bounces,
        rayon::current_num_threads(),
        std::fs::read_to_string("/proc/loadavg").unwrap_or_default().split_whitespace().take(3).collect::<Vec<_>>().join(" ")
    );
    // The backend alone on the bake's rays (every 4th vertex; same batches and query, no SH work).
    let mut trace_only = vec![0.0f64; modes.len()];
    if !args.iter().any(|a| a == "--no-trace-only") {
        for _ in 0..2 {
            for (i, t) in tracers.iter().enumerate() {
                let (n, secs) = trace_throughput(&mesh, t.as_ref(), &o, 4).expect("trace throughput");
                trace_only[i] = trace_only[i].max(n as f64 / secs);
            }
        }
        for (i, m) in modes.iter().enumerate() {
            println!("trace only {m:>8}: {:.2} M rays/s ({:.2}× {})", trace_only[i] / 1e6, trace_only[i] / trace_only[0], modes[0]);
        }
    }
    let mut best: Vec<(f64, f64)> = vec![(f64::INFINITY, f64::INFINITY); modes.len()];
    let mut first: Option<Vec<u8>> = None;
    let mut rays = 0;
    for round in 0..rounds {
        for (i, t) in tracers.iter().enumerate() {
            let start = Instant::now();
            let r = bake(&mesh, t.as_ref(), &o, &Silent).expect("bake");
            let wall = start.elapsed().as_secs_f64();
            rays = r.stats.diffuse_rays;
            let bytes = r.prt.to_bytes().expect("prt bytes");
            match &first {
                None => first = Some(bytes),
                Some(f) => assert!(*f == bytes, "{}: the .prt differs from the {} one", modes[i], modes[0]),
            }
            println!("round {round} {:>8} ({}): wall {wall:.3} s, diffuse pass {:.3} s", modes[i], t.trace_mode(), r.stats.diffuse_seconds);
            best[i] = (best[i].0.min(wall), best[i].1.min(r.stats.diffuse_seconds));
        }
    }
    println!("all {} modes wrote the same .prt bytes", modes.len());
    println!("| trace mode | bake wall s (best of {rounds}) | effective Mrays/s | diffuse pass Mrays/s | trace only Mrays/s | bake speed-up vs {} |", modes[0]);
    println!("|---|---|---|---|---|---|");
    for (i, m) in modes.iter().enumerate() {
        let (w, d) = best[i];
        println!("| {m} | {w:.3} | {:.2} | {:.2} | {:.2} | {:.2}× |", rays as f64 / w / 1e6, rays as f64 / d / 1e6, trace_only[i] / 1e6, best[0].0 / w);
    }
}
