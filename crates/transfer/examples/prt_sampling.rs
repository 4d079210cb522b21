//! Transfer error against sample count, stratified vs Owen-scrambled Sobol direction sets
//! (BENCHMARKS.md, "PRT bake: packets and sample sets (issue 17, part 2)").
//!
//! ```text
//! cargo run --release -p shlight-transfer --example prt_sampling -- [MESH] [--mode shadowed|interreflected]
//!     [--reference 65536] [--counts 64,128,256,512,1024,2048,4096] [--seeds 1]
//! ```
//!
//! The reference is an independent bake of the same mesh with the stratified set at `--reference`
//! samples per vertex and a seed no other bake uses (1000), two-sided back faces (the command
//! line's default), lmax 4, 3 bounces when interreflected. Each row bakes with both samplers at one
//! count (seeds 1..=`--seeds`) and prints the relative RMS error over every vertex, side, channel
//! and coefficient, `sqrt(Σ (T − T_ref)² / Σ T_ref²)`, averaged over the seeds as a mean square.
//! The reference's own error adds in quadrature: at 65536 stratified samples it is below the
//! 4096-sample stratified error divided by 8 (the table shows the stratified error falling at
//! least as N^-0.75), so it moves the smallest errors printed by under 1 %.
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_transfer::progress::Silent;
use shlight_transfer::bake::BackFaces;
use shlight_transfer::{bake, BakeOptions, Mode, Sampler};
use std::path::PathBuf;
use std::time::Instant;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn relative_rms(a: &[f32], reference: &[f32]) -> f64 {
    let (mut num, mut den) = (0.0f64, 0.0f64);
    for (x, r) in a.iter().zip(reference) {
        num += (*x as f64 - *r as f64).powi(2);
        den += (*r as f64).powi(2);
    }
    (num / den).sqrt()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh_path = args.first().filter(|a| !a.starts_with("--")).map(PathBuf::from).unwrap_or_else(|| PathBuf::from("data/meshes/bun_zipper_res4.ply"));
    let mode: Mode = arg::<String>(&args, "--mode", "shadowed".into()).parse().expect("--mode shadowed|interreflected");
    let reference: usize = arg(&args, "--reference", 65536);
    let counts: Vec<usize> = arg::<String>(&args, "--counts", "64,128,256,512,1024,2048,4096".into()).split(',').map(|c| c.parse().expect("--counts N,N,…")).collect();
    let seeds: u64 = arg(&args, "--seeds", 1);
    let mesh = Mesh::load(&mesh_path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let tracer = mesh.tracer(Backend::default()).expect("tracer");
    let bounces = if mode == Mode::Interreflected { 3 } else { 0 };
    let base = BakeOptions { lmax: 4, mode, bounces, backfaces: BackFaces::TwoSided, ..Default::default() };
    let t = Instant::now();
    let r = bake(&mesh, tracer.as_ref(), &BakeOptions { samples: reference, seed: 1000, sampler: Sampler::Stratified, ..base.clone() }, &Silent).expect("reference bake");
    let reference_t = r.prt.diffuse;
    println!(
        "{}: {} vertices, mode {}, {bounces} bounces, lmax 4, two-sided; reference: stratified, {reference} samples, seed 1000 ({:.1} s, backend {} {})",
        mesh_path.display(),
        mesh.positions.len(),
        mode.name(),
        t.elapsed().as_secs_f64(),
        tracer.name(),
        tracer.trace_mode()
    );
    println!("| samples | stratified rel. RMS error | Sobol rel. RMS error | Sobol / stratified |");
    println!("|---|---|---|---|");
    for &n in &counts {
        let err = |sampler: Sampler| -> f64 {
            let ms: f64 = (1..=seeds)
                .map(|seed| {
                    let o = BakeOptions { samples: n, seed, sampler: sampler.clone(), ..base.clone() };
                    relative_rms(&bake(&mesh, tracer.as_ref(), &o, &Silent).expect("bake").prt.diffuse, &reference_t).powi(2)
                })
                .sum();
            (ms / seeds as f64).sqrt()
        };
        let (es, eq) = (err(Sampler::Stratified), err(Sampler::Sobol));
        println!("| {n} | {es:.3e} | {eq:.3e} | {:.2} |", eq / es);
    }
}
