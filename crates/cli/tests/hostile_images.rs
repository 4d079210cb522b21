//! Hostile image files end to end: `shlight project FILE --layout latlong` (and `shlight convert`)
//! must exit 1 with one line naming the file and the problem, under a 4 GB address-space limit,
//! leaving no output. Every format: cut at 10 %, 40 %, 90 % and by its last byte; a header that
//! claims 16384×8192 pixels (within the cap) with a few KB of data; a size over the cap; a
//! corrupt header. The reader-level cases are in crates/maps/tests/hostile.rs.
mod common;
use common::*;
use shlight_maps::io::{self, ImageFormat, WriteOptions};
use shlight_maps::{convert, EnvMap, Layout};
use std::path::{Path, PathBuf};

/// Good files of every format: a 64×32 lat-long resampled from the real probe in data/probes
/// (JPEGs: 32×16 crops of it written by PIL, checked in with the maps tests).
fn good_files() -> Vec<(&'static str, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let map = EnvMap::detect(io::read_image(&root.join("data/probes/probulator_grace_latlong.hdr")).unwrap()).unwrap();
    let img = convert::resample(&map, Layout::LatLong, 64, 32, 2).unwrap().into_images().remove(0);
    let enc = |f| io::encode_image(&img, f, &WriteOptions::default()).unwrap();
    let jpg = |n: &str| std::fs::read(root.join("crates/maps/tests/data").join(n)).unwrap();
    vec![
        ("probe.hdr", enc(ImageFormat::Hdr)),
        ("probe.pfm", enc(ImageFormat::Pfm)),
        ("probe.exr", enc(ImageFormat::Exr)),
        ("probe.png", enc(ImageFormat::Png)),
        ("baseline.jpg", jpg("latlong32_baseline_420.jpg")),
        ("progressive.jpg", jpg("latlong32_progressive.jpg")),
    ]
}

fn put(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// `shlight project FILE --layout latlong --lmax 2 -o dir/out.json` fails cleanly, saying
/// `problem`; only `file` stays in `dir`.
fn project_fails(dir: &Path, name: &str, bytes: &[u8], problem: &str) {
    let file = put(dir, name, bytes);
    let out = dir.join("out.json");
    assert_clean_failure(
        &["project", file.to_str().unwrap(), "--layout", "latlong", "--lmax", "2", "-o", out.to_str().unwrap()],
        &file,
        problem,
        dir,
        &[name],
    );
    std::fs::remove_file(&file).unwrap();
}

fn patch(bytes: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
    let k = bytes.windows(from.len()).position(|w| w == from).unwrap();
    [&bytes[..k], to, &bytes[k + from.len()..]].concat()
}

/// The header of `name` edited to claim `w×h` pixels, the data unchanged.
fn with_size(name: &str, bytes: &[u8], w: u32, h: u32) -> Vec<u8> {
    let mut b = bytes.to_vec();
    match name.rsplit('.').next().unwrap() {
        "hdr" => patch(bytes, b"-Y 32 +X 64", format!("-Y {h} +X {w}").as_bytes()),
        "pfm" => patch(bytes, b"64 32", format!("{w} {h}").as_bytes()),
        "exr" => {
            let key = b"dataWindow\0box2i\0";
            let k = bytes.windows(key.len()).position(|m| m == key).unwrap() + key.len() + 4;
            b[k + 8..k + 12].copy_from_slice(&(w as i32 - 1).to_le_bytes());
            b[k + 12..k + 16].copy_from_slice(&(h as i32 - 1).to_le_bytes());
            b
        }
        "png" => {
            // IHDR's width and height; the CRC is left stale (the size is refused first).
            b[16..20].copy_from_slice(&w.to_be_bytes());
            b[20..24].copy_from_slice(&h.to_be_bytes());
            b
        }
        _ => {
            let sof = b.windows(2).position(|m| m == [0xff, 0xc0] || m == [0xff, 0xc2]).unwrap();
            b[sof + 5..sof + 7].copy_from_slice(&(h.min(65535) as u16).to_be_bytes());
            b[sof + 7..sof + 9].copy_from_slice(&(w.min(65535) as u16).to_be_bytes());
            b
        }
    }
}

#[test]
fn the_good_files_project() {
    let d = tmpdir("hostile-images-ok");
    for (name, bytes) in good_files() {
        let p = put(&d, name, &bytes);
        ok(&shlight(&["project", p.to_str().unwrap(), "--layout", "latlong", "--lmax", "2"]));
    }
}

#[test]
fn truncated_images() {
    let d = tmpdir("hostile-images-cut");
    for (name, bytes) in good_files() {
        for frac in [0.1, 0.4, 0.9, 1.0] {
            // 1.0: the last byte removed.
            project_fails(&d, name, &truncated(&bytes, frac), "truncated");
        }
    }
}

#[test]
fn lying_sizes() {
    let d = tmpdir("hostile-images-lie");
    for (name, bytes) in good_files() {
        project_fails(&d, name, &with_size(name, &bytes, 16384, 8192), "the header claims 16384×8192 pixels but the file holds");
        let (w, h) = if name.ends_with(".jpg") { (65535, 65535) } else { (100000, 100000) };
        project_fails(&d, name, &with_size(name, &bytes, w, h), &format!("image size {w}×{h} is too large"));
    }
}

#[test]
fn corrupt_headers() {
    let d = tmpdir("hostile-images-corrupt");
    let files = good_files();
    let get = |n: &str| files.iter().find(|(k, _)| *k == n).unwrap().1.clone();
    project_fails(&d, "probe.hdr", &patch(&get("probe.hdr"), b"-Y 32 +X 64", b"-Y 32 +Q 64"), "bad resolution line");
    project_fails(&d, "probe.pfm", &patch(&get("probe.pfm"), b"64 32", b"64 x2"), "bad height");
    project_fails(&d, "probe.exr", &patch(&get("probe.exr"), b"channels\0chlist\0", b"channels\0chlizt\0"), "OpenEXR");
    project_fails(&d, "probe.png", &patch(&get("probe.png"), b"IHDR", b"IHDX"), "the first chunk is not IHDR");
    project_fails(&d, "baseline.jpg", &patch(&get("baseline.jpg"), &[0xff, 0xc0, 0x00, 0x11], &[0xff, 0xc0, 0x7f, 0xff]), "claims 32767 bytes");
}

#[test]
fn convert_a_truncated_exr_and_a_lying_hdr() {
    let d = tmpdir("hostile-images-convert");
    let files = good_files();
    let get = |n: &str| files.iter().find(|(k, _)| *k == n).unwrap().1.clone();
    for (name, bytes, problem) in [
        ("probe.exr", truncated(&get("probe.exr"), 0.5), "truncated"),
        ("probe.hdr", with_size("probe.hdr", &get("probe.hdr"), 16384, 8192), "claims 16384×8192"),
    ] {
        let file = put(&d, name, &bytes);
        let out = d.join("out.hdr");
        assert_clean_failure(
            &["convert", file.to_str().unwrap(), "--to", "angular", "--size", "16", "-o", out.to_str().unwrap()],
            &file,
            problem,
            &d,
            &[name],
        );
        std::fs::remove_file(&file).unwrap();
    }
}

/// Output sizes over the cap fail before anything is allocated (under the same 4 GB
/// address-space limit), with the one message of `shlight_maps::limits::check_image_size`.
#[test]
fn output_sizes_over_the_cap() {
    let d = tmpdir("hostile-images-size");
    let probe = put(&d, "probe.hdr", &good_files()[0].1);
    let coeffs = d.join("c.json");
    ok(&shlight(&["project", probe.to_str().unwrap(), "--layout", "latlong", "--lmax", "2", "-o", coeffs.to_str().unwrap()]));
    let (p, c) = (probe.to_str().unwrap(), coeffs.to_str().unwrap());
    let out = d.join("big.exr");
    let o = out.to_str().unwrap();
    for args in [
        vec!["reconstruct", c, "--to", "latlong", "--size", "100000x100000", "-o", o],
        vec!["reconstruct", c, "--to", "faces", "--size", "5000", "-o", o],
        vec!["convert", p, "--to", "latlong", "--size", "100000x100000", "-o", o],
        vec!["irradiance", p, "--to", "latlong", "--size", "100000x100000", "-o", o],
    ] {
        let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
        let script = format!("ulimit -v 4194304; exec '{}' {}", env!("CARGO_BIN_EXE_shlight"), quoted.join(" "));
        let r = std::process::Command::new("sh").arg("-c").arg(&script).output().unwrap();
        let err = stderr(&r);
        assert!(!r.status.success() && r.status.code().is_some(), "{args:?}: {:?} {err}", r.status);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains("too large: ") && err.contains("134217728"), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left {o}");
    }
}
