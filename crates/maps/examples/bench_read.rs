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
//! For OpenEXR files a second table compares, from the file's bytes in memory, the fast path
//! (`exr_io::decode_fast_path`) with the `exr` crate's reader alone (`exr_io::decode_exr_crate`)
//! and checks that they give the same image bit for bit.
//!
//! Writing the OpenEXR files the benchmark reads (shlight itself writes ZIP only):
//!
//! ```text
//! cargo run --release -p shlight-maps --example bench_read -- --write-exr IN OUT.exr none|zips|zip f32|f16
//! ```
//! reads IN (any format shlight reads) and writes it as RGB OpenEXR with that compression and
//! sample type through the `exr` crate.
use exr::prelude::*;
use shlight_maps::io::{self, exr_io};
use std::path::Path;
use std::time::Instant;

/// `--write-exr IN OUT none|zips|zip f32|f16`.
fn write_exr(args: &[String]) {
    let [input, output, compression, precision] = args else {
        eprintln!("usage: bench_read --write-exr IN OUT.exr none|zips|zip f32|f16");
        std::process::exit(2);
    };
    let compression = match compression.as_str() {
        "none" => Compression::Uncompressed,
        "zips" => Compression::ZIP1,
        "zip" => Compression::ZIP16,
        c => {
            eprintln!("unknown compression {c} (none, zips or zip)");
            std::process::exit(2);
        }
    };
    let img = io::read_image(Path::new(input)).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1);
    });
    let (w, h) = (img.width(), img.height());
    let encoding = Encoding { compression, ..Encoding::SMALL_LOSSLESS };
    let written = match precision.as_str() {
        "f32" => {
            let ch = SpecificChannels::rgb(|Vec2(x, y)| {
                let p = img.get(x, y);
                (p[0], p[1], p[2])
            });
            exr::image::Image::from_encoded_channels((w, h), encoding, ch).write().to_file(output)
        }
        "f16" => {
            let ch = SpecificChannels::rgb(|Vec2(x, y)| {
                let p = img.get(x, y);
                (f16::from_f32(p[0]), f16::from_f32(p[1]), f16::from_f32(p[2]))
            });
            exr::image::Image::from_encoded_channels((w, h), encoding, ch).write().to_file(output)
        }
        p => {
            eprintln!("unknown sample type {p} (f32 or f16)");
            std::process::exit(2);
        }
    };
    if let Err(e) = written {
        eprintln!("{output}: {e}");
        std::process::exit(1);
    }
    eprintln!("wrote {output}: {w}x{h} RGB {precision} {compression:?}");
}

fn best_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (v[0], v[v.len() / 2])
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--write-exr") {
        return write_exr(&args[1..]);
    }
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
    let exrs: Vec<&String> = files.iter().filter(|f| std::fs::read(f).is_ok_and(|b| b.starts_with(&exr_io::MAGIC))).collect();
    if exrs.is_empty() {
        return;
    }
    println!();
    println!("| OpenEXR file (bytes in memory) | exr crate ms | fast path ms | exr crate / fast path | same bits |");
    println!("|---|---|---|---|---|");
    for f in exrs {
        let p = Path::new(f);
        let bytes = std::fs::read(p).unwrap();
        let bits = |r: &(shlight_maps::Image, bool)| (r.0.width(), r.1, r.0.data().iter().map(|v| v.to_bits()).collect::<Vec<u32>>());
        let same = match (exr_io::decode_exr_crate(&bytes, p), exr_io::decode_fast_path(&bytes)) {
            (Ok(a), Ok(b)) => (bits(&a) == bits(&b)).to_string(),
            (_, Err(why)) => format!("fast path declines: {why}"),
            (Err(e), _) => format!("exr crate fails: {e}"),
        };
        let (mut te, mut tf) = (Vec::new(), Vec::new());
        for _ in 0..reps {
            let s = Instant::now();
            drop(std::hint::black_box(exr_io::decode_exr_crate(&bytes, p)));
            te.push(s.elapsed().as_secs_f64() * 1e3);
            let s = Instant::now();
            drop(std::hint::black_box(exr_io::decode_fast_path(&bytes)));
            tf.push(s.elapsed().as_secs_f64() * 1e3);
        }
        let ((eb, em), (fb, fm)) = (best_median(te), best_median(tf));
        println!(
            "| {} | {eb:.1} ({em:.1}) | {fb:.1} ({fm:.1}) | {:.2} | {same} |",
            p.file_name().unwrap().to_string_lossy(),
            em / fm
        );
    }
}
