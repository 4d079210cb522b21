//! Benchmark: in-memory projection of every layout against the memory floor (one parallel read
//! of every texel, as in `bench_projection`), and its scaling with image size and threads.
//! Maps are resampled (bilinear, one sample a texel) from a real probe. Run by
//! `bench/projection_io.sh`:
//!
//! ```text
//! cargo run --release -p shlight-maps --example bench_layouts -- [--probe data/probes/grace_probe.hdr]
//!     [--layouts latlong,angular,mirrorball,vcross,hcross,faces] [--texels 8388608]
//!     [--lmax 2] [--threads 1,2] [--reps 7]
//! ```
//! `--texels` is a list: every layout is sized to about that many texels in its domain's image
//! (a lat-long 2N×N, a disc map N×N, a cross 3N×4N / 4N×3N, six N×N faces). Prints a Markdown
//! table: layout, image size, texels, threads, lmax, floor and projection (best and median ms of
//! `--reps` interleaved rounds), their ratio, and nanoseconds per texel.
use rayon::prelude::*;
use shlight_maps::project::{project, ProjectOptions};
use shlight_maps::{convert, io, EnvMap, Layout};
use std::time::Instant;

fn arg(args: &[String], name: &str, default: &str) -> String {
    args.iter().position(|a| a == name).and_then(|k| args.get(k + 1)).cloned().unwrap_or_else(|| default.to_string())
}

fn list<T: std::str::FromStr>(s: &str) -> Vec<T> {
    s.split(',').map(|v| v.trim().parse().unwrap_or_else(|_| panic!("bad list value '{v}'"))).collect()
}

/// The memory floor: read every f32 of the map once (a parallel sum, 16 lanes per thread).
fn floor_sum(map: &EnvMap) -> f64 {
    map.images()
        .iter()
        .map(|im| {
            im.data()
                .par_chunks(1 << 16)
                .map(|c| {
                    let mut lanes = [0.0f32; 16];
                    let mut it = c.chunks_exact(16);
                    for x in &mut it {
                        for l in 0..16 {
                            lanes[l] += x[l];
                        }
                    }
                    let tail: f32 = it.remainder().iter().sum();
                    lanes.iter().map(|&v| v as f64).sum::<f64>() + tail as f64
                })
                .sum::<f64>()
        })
        .sum()
}

/// The image size (one face's for faces) of `layout` with about `texels` texels in all.
fn size_for(layout: Layout, texels: usize) -> (usize, usize) {
    let t = texels as f64;
    match layout {
        Layout::LatLong => {
            let n = (t / 2.0).sqrt().round() as usize;
            (2 * n, n)
        }
        Layout::Angular | Layout::MirrorBall => {
            let n = t.sqrt().round() as usize;
            (n, n)
        }
        Layout::VCross => {
            let n = (t / 12.0).sqrt().round() as usize;
            (3 * n, 4 * n)
        }
        Layout::HCross => {
            let n = (t / 12.0).sqrt().round() as usize;
            (4 * n, 3 * n)
        }
        Layout::Faces => {
            let n = (t / 6.0).sqrt().round() as usize;
            (n, n)
        }
    }
}

/// The texel geometry alone: `row_geometry` of every row (in parallel), summing the weights.
fn geometry_only(map: &EnvMap) -> f64 {
    map.images()
        .iter()
        .enumerate()
        .map(|(k, im)| {
            (0..im.height())
                .into_par_iter()
                .map_init(
                    || (vec![[0.0; 3]; im.width()], vec![0.0; im.width()]),
                    |(d, w), y| {
                        map.row_geometry(k, y, d, w);
                        w.iter().sum::<f64>() + d[0][2]
                    },
                )
                .sum::<f64>()
        })
        .sum()
}

fn best_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (v[0], v[v.len() / 2])
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let probe = arg(&args, "--probe", "data/probes/grace_probe.hdr");
    let layouts: Vec<Layout> = list(&arg(&args, "--layouts", "latlong,angular,mirrorball,vcross,hcross,faces"));
    let texels: Vec<usize> = list(&arg(&args, "--texels", "8388608"));
    let lmaxes: Vec<usize> = list(&arg(&args, "--lmax", "2"));
    let threads: Vec<usize> = list(&arg(&args, "--threads", "1,2"));
    let reps: usize = arg(&args, "--reps", "7").parse().expect("--reps N");
    let src = EnvMap::detect(io::read_image(std::path::Path::new(&probe)).expect("read the probe")).expect("probe layout");
    println!("| layout | image | texels | threads | lmax | floor ms best (median) | geometry alone ms (median) | projection ms best (median) | × floor best (median) | ns / texel (median) |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for &n in &texels {
        for &layout in &layouts {
            let (w, h) = size_for(layout, n);
            // Cloned: every page of the copy is written, as a map read from a file is (the
            // resampled map leaves a cross's unused blocks as untouched zero pages, which
            // would make the floor read less memory than there is).
            let map = convert::resample(&src, layout, w, h, 1).expect("resample").clone();
            let count = map.texel_count();
            for &t in &threads {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(t).build().expect("thread pool");
                for &lmax in &lmaxes {
                    let opts = ProjectOptions::new(lmax);
                    let (mut tf, mut tg, mut tp) = (Vec::new(), Vec::new(), Vec::new());
                    let mut sink = 0.0;
                    pool.install(|| {
                        // One warm-up of each, then interleaved rounds.
                        sink += floor_sum(&map) + project(&map, &opts).unwrap().as_slice()[0];
                        for _ in 0..reps {
                            let s = Instant::now();
                            sink += floor_sum(&map);
                            tf.push(s.elapsed().as_secs_f64() * 1e3);
                            let s = Instant::now();
                            sink += geometry_only(&map);
                            tg.push(s.elapsed().as_secs_f64() * 1e3);
                            let s = Instant::now();
                            sink += project(&map, &opts).unwrap().as_slice()[0];
                            tp.push(s.elapsed().as_secs_f64() * 1e3);
                        }
                    });
                    let ((fb, fm), (_, gm), (pb, pm)) = (best_median(tf), best_median(tg), best_median(tp));
                    let size = if layout == Layout::Faces { format!("6×{w}×{h}") } else { format!("{w}×{h}") };
                    println!(
                        "| {layout} | {size} | {count} | {t} | {lmax} | {fb:.1} ({fm:.1}) | {gm:.1} | {pb:.1} ({pm:.1}) | {:.2} ({:.2}) | {:.2} |",
                        pb / fb,
                        pm / fm,
                        pm * 1e6 / count as f64
                    );
                    std::hint::black_box(sink);
                }
            }
        }
    }
}
