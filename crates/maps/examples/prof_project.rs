//! Profiling aid: resample the Grace probe into one layout once, then project it `--reps`
//! times (so that a profiler sees the projection, not the set-up).
//!
//! ```text
//! cargo run --release -p shlight-maps --example prof_project -- --layout angular --size 2896 --lmax 2 --reps 20
//! ```
use shlight_maps::project::{project, ProjectOptions};
use shlight_maps::{convert, io, EnvMap, Layout};
use std::time::Instant;

fn arg(args: &[String], name: &str, default: &str) -> String {
    args.iter().position(|a| a == name).and_then(|k| args.get(k + 1)).cloned().unwrap_or_else(|| default.to_string())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let layout: Layout = arg(&args, "--layout", "angular").parse().expect("--layout");
    let (w, h) = layout.parse_size(&arg(&args, "--size", "1024")).expect("--size");
    let lmax: usize = arg(&args, "--lmax", "2").parse().expect("--lmax");
    let reps: usize = arg(&args, "--reps", "10").parse().expect("--reps");
    let src = EnvMap::detect(io::read_image(std::path::Path::new("data/probes/grace_probe.hdr")).expect("probe")).expect("layout");
    let map = convert::resample(&src, layout, w, h, 1).expect("resample").clone();
    let mut times = Vec::new();
    let mut sink = 0.0;
    for _ in 0..reps {
        let s = Instant::now();
        sink += project(&map, &ProjectOptions::new(lmax)).unwrap().as_slice()[0];
        times.push(s.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!("{layout} {w}×{h} lmax {lmax}: best {:.1} ms, median {:.1} ms ({sink:.3})", times[0], times[reps / 2]);
}
