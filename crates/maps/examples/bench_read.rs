//! Benchmark: decoding image files against reading their bytes, in one process. Run by
//! `bench/projection_io.sh`:
//!
//! ```text
//! cargo run --release -p shlight-maps --example bench_read -- [--reps 7] FILE...
//! ```
//! Per file (best and median of `--reps` interleaved rounds, the file in the page cache):
//! `std::fs::read` of its bytes (into a fresh buffer), a `memcpy` of as many bytes as the decoded
//! image holds (between two buffers already in memory: the copy's own speed, no page faults)
//! and `io::read_image`; the decoding rate in MB/s of file bytes and of decoded (f32 RGB) bytes.
use shlight_maps::io;
use std::path::Path;
use std::time::Instant;

fn best_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (v[0], v[v.len() / 2])
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut reps = 7;
    let mut files = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--reps" {
            reps = it.next().and_then(|v| v.parse().ok()).expect("--reps N");
        } else {
            files.push(a.clone());
        }
    }
    println!("| file | file MB | decoded MB | read bytes ms | memcpy of decoded size ms | read_image ms | decoding MB/s (file / decoded) | memcpy MB/s | read_image / memcpy |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for f in &files {
        let p = Path::new(f);
        let file_bytes = std::fs::metadata(p).expect("file").len() as f64;
        let probe = io::read_image(p).expect("decode");
        let decoded = (probe.data().len() * 4) as f64;
        let src = vec![1u8; decoded as usize];
        let mut dst = vec![2u8; decoded as usize];
        drop(probe);
        let (mut tr, mut tm, mut td) = (Vec::new(), Vec::new(), Vec::new());
        let mut sink = 0usize;
        for _ in 0..reps {
            let s = Instant::now();
            sink += std::fs::read(p).unwrap().len();
            tr.push(s.elapsed().as_secs_f64() * 1e3);
            let s = Instant::now();
            dst.copy_from_slice(std::hint::black_box(&src));
            sink += dst[dst.len() / 2] as usize;
            tm.push(s.elapsed().as_secs_f64() * 1e3);
            let s = Instant::now();
            let im = io::read_image(p).unwrap();
            sink += im.width();
            drop(im);
            td.push(s.elapsed().as_secs_f64() * 1e3);
        }
        std::hint::black_box(sink);
        let ((rb, rm), (mb, mm), (db, dm)) = (best_median(tr), best_median(tm), best_median(td));
        let mbs = |bytes: f64, ms: f64| bytes / 1e6 / (ms / 1e3);
        println!(
            "| {} | {:.1} | {:.1} | {rb:.1} ({rm:.1}) | {mb:.1} ({mm:.1}) | {db:.1} ({dm:.1}) | {:.0} / {:.0} | {:.0} | {:.2} |",
            p.file_name().unwrap().to_string_lossy(),
            file_bytes / 1e6,
            decoded / 1e6,
            mbs(file_bytes, dm),
            mbs(decoded, dm),
            mbs(decoded, mm),
            dm / mm
        );
    }
}
