//! shlight's own formats, hostile, end to end: coefficient files (`rotate`, `reconstruct`,
//! `export`), `.prt` (`prt info`, `relight`, `compress`, `export`), `.cpca` (`prt relight
//! --cpca`, `prt export --cpca`), `.shrm` (`shrm eval`) and BRDF tables (`shrm build --brdf
//! table:file=…`), each truncated at several points, with lying sizes, with corrupt headers, and
//! as something that is not a regular file: exit 1, one line naming the file and the problem, no
//! output, under a 4 GB address-space limit.
mod common;
use common::*;
use std::path::{Path, PathBuf};

fn data(rel: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data").join(rel).display().to_string()
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

/// Scratch folders: `in/` for the inputs, `out/` where every command writes (and must leave nothing).
fn dirs(name: &str) -> (PathBuf, PathBuf) {
    let d = tmpdir(&format!("hostile-formats-{name}"));
    let (i, o) = (d.join("in"), d.join("out"));
    std::fs::create_dir_all(&i).unwrap();
    std::fs::create_dir_all(&o).unwrap();
    (i, o)
}

/// FNV-1a 64 of `bytes` (the payload hash of `.prt` and `.cpca` files, docs/formats.md).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

fn with_u32(bytes: &[u8], off: usize, v: u32) -> Vec<u8> {
    let mut b = bytes.to_vec();
    b[off..off + 4].copy_from_slice(&v.to_le_bytes());
    b
}

/// `bytes` with the f32 at `off` set to NaN and the payload hash (FNV-1a of the bytes after
/// `header`, stored at `hash_at`) recomputed, so that only the value is wrong.
fn with_nan(bytes: &[u8], off: usize, header: usize, hash_at: usize) -> Vec<u8> {
    let mut b = with_u32(bytes, off, f32::NAN.to_bits());
    let h = fnv1a(&b[header..]);
    b[hash_at..hash_at + 8].copy_from_slice(&h.to_le_bytes());
    b
}

/// Write `bytes` to `dir/name` and return the path.
fn put(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// Each `(name, bytes, problem)` written to `dir` and given to `command(path)`: a clean failure.
fn each_clean_failure(dir: &Path, out: &Path, cases: &[(&str, Vec<u8>, &str)], command: impl Fn(&str) -> Vec<String>) {
    for (name, bytes, problem) in cases {
        let p = put(dir, name, bytes);
        let args = command(&s(&p));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_clean_failure(&args, &p, problem, out, &[]);
    }
}

/// A coefficient file of lmax 2, RGB, written by `shlight light add`.
fn coeffs(dir: &Path) -> Vec<u8> {
    let p = dir.join("light.json");
    ok(&shlight(&["light", "add", "--lmax", "2", "--directional", "0.3,1,0.2,3,3,3", "-o", &s(&p)]));
    std::fs::read(&p).unwrap()
}

#[test]
fn coefficient_files() {
    let (i, o) = dirs("coeffs");
    let good = String::from_utf8(coeffs(&i)).unwrap();
    let lie = |from: &str, to: &str| {
        assert!(good.contains(from), "{from}");
        good.replacen(from, to, 1).into_bytes()
    };
    let mut cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("lying-channels.json", lie("\"channels\": 3", "\"channels\": 4000000000000"), "bytes of JSON hold at most"),
        ("lying-lmax.json", lie("\"lmax\": 2", "\"lmax\": 256"), "bytes of JSON hold at most"),
        ("lmax-range.json", lie("\"lmax\": 2", "\"lmax\": 100000"), "out of range"),
        ("format.json", lie("shlight-coeffs", "other-format"), "\"format\" is \"other-format\""),
        ("version.json", lie("\"version\": 1", "\"version\": 7"), "\"version\" 7 is not supported"),
        ("inf.json", lie("\"coefficients\": [\n    [", "\"coefficients\": [\n    [1e999,"), "not valid JSON"),
        ("binary.json", vec![0xff, 0xfe, 0x00, 0x7b], "not"),
    ];
    for (k, frac) in [0.0, 0.3, 0.7, 0.98].iter().enumerate() {
        let name: &str = ["cut0.json", "cut30.json", "cut70.json", "cut98.json"][k];
        cases.push((name, truncated(good.as_bytes(), *frac), "not valid JSON"));
    }
    let out = o.join("r.json");
    each_clean_failure(&i, &o, &cases, |f| ["rotate", f, "--rotate", "axis-angle:0,1,0,30", "-o", &s(&out)].map(String::from).to_vec());
    let out = o.join("r.hdr");
    each_clean_failure(&i, &o, &cases[..3], |f| ["reconstruct", f, "--to", "latlong", "--size", "16x8", "-o", &s(&out)].map(String::from).to_vec());
    let out = o.join("e.js");
    each_clean_failure(&i, &o, &cases[..3], |f| ["export", f, "--to", "threejs", "-o", &s(&out)].map(String::from).to_vec());
}

/// Not regular files: a directory and /dev/zero (reading it whole never ends). Fails while the
/// CLI still reads coefficient files with `read_to_string` (until it calls `CoeffsFile::read`).
#[test]
fn coefficient_files_that_are_not_files() {
    let (i, o) = dirs("coeffs-special");
    let out = s(&o.join("r.json"));
    for p in [i.clone(), PathBuf::from("/dev/zero")] {
        assert_clean_failure(&["rotate", &s(&p), "--rotate", "axis-angle:0,1,0,30", "-o", &out], &p, "not a regular file", &o, &[]);
    }
}

/// A glossy bake of the res4 bunny (lmax 1, grey, few rays) and its CPCA compression.
fn prt_and_cpca(dir: &Path) -> (Vec<u8>, Vec<u8>) {
    let (prt, cpca) = (dir.join("g.prt"), dir.join("g.cpca"));
    ok(&shlight(&["prt", "bake", &data("meshes/bun_zipper_res4.ply"), "--lmax", "1", "--samples", "16", "--glossy", "--glossy-samples", "16", "-q", "-o", &s(&prt)]));
    ok(&shlight(&["prt", "compress", &s(&prt), "--clusters", "4", "--pca", "2", "-o", &s(&cpca)]));
    (std::fs::read(&prt).unwrap(), std::fs::read(&cpca).unwrap())
}

#[test]
fn prt_and_cpca_files() {
    let (i, o) = dirs("prt");
    let (prt, cpca) = prt_and_cpca(&i);
    let light = i.join("light.json");
    std::fs::write(&light, coeffs(&i)).unwrap();
    let mut bad_magic = prt.clone();
    bad_magic[0] = b'Z';
    let prt_cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("cut0.prt", truncated(&prt, 0.0), "shorter than the 128-byte"),
        ("cut-header.prt", prt[..100].to_vec(), "shorter than the 128-byte"),
        ("cut50.prt", truncated(&prt, 0.5), "header announces"),
        ("cut99.prt", truncated(&prt, 0.999), "header announces"),
        ("vertices.prt", with_u32(&prt, 32, u32::MAX), "limit of a .prt file"),
        ("channels.prt", with_u32(&prt, 40, 9), "channels 9 is out of range"),
        ("magic.prt", bad_magic, "bad magic"),
        ("version.prt", with_u32(&prt, 8, 3), "version 3 is not supported"),
        ("nan.prt", with_nan(&prt, 128 + 4, 128, 120), "NaN"),
    ];
    let npy = s(&o.join("lit.npy"));
    let light = s(&light);
    each_clean_failure(&i, &o, &prt_cases, |f| ["prt", "relight", f, &light, "-o", &npy].map(String::from).to_vec());
    each_clean_failure(&i, &o, &prt_cases[..5], |f| vec!["prt".into(), "info".into(), f.into()]);
    let cpca_out = s(&o.join("c.cpca"));
    each_clean_failure(&i, &o, &prt_cases[..5], |f| ["prt", "compress", f, "--clusters", "2", "--pca", "1", "-o", &cpca_out].map(String::from).to_vec());
    let glb = s(&o.join("x.glb"));
    let mesh = data("meshes/bun_zipper_res4.ply");
    each_clean_failure(&i, &o, &prt_cases[..5], |f| ["prt", "export", f, "--mesh", &mesh, "-o", &glb].map(String::from).to_vec());

    let good_prt = s(&put(&i, "good.prt", &prt));
    let assign0 = {
        let nv = u32::from_le_bytes(cpca[24..28].try_into().unwrap()) as usize;
        let (n, k, pca) = (4usize, u32::from_le_bytes(cpca[32..36].try_into().unwrap()) as usize, u32::from_le_bytes(cpca[36..40].try_into().unwrap()) as usize);
        64 + 4 * (nv * 3 + k * (1 + pca) * n * n)
    };
    let mut bad_assign = with_u32(&cpca, assign0, 1000);
    let h = fnv1a(&bad_assign[64..]);
    bad_assign[56..64].copy_from_slice(&h.to_le_bytes());
    let cpca_cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("cut0.cpca", truncated(&cpca, 0.0), "shorter than the 64-byte header"),
        ("cut50.cpca", truncated(&cpca, 0.5), "truncated"),
        ("cut99.cpca", truncated(&cpca, 0.999), "truncated"),
        ("clusters.cpca", with_u32(&cpca, 32, u32::MAX), "4294967295 clusters"),
        ("lmax.cpca", with_u32(&cpca, 16, 40), "lmax 40 is out of range"),
        ("assign.cpca", bad_assign, "cluster index 1000 out of range"),
        ("nan.cpca", with_nan(&cpca, cpca.len() - 4, 64, 56), "NaN"),
    ];
    each_clean_failure(&i, &o, &cpca_cases, |f| ["prt", "relight", &good_prt, &light, "--view", "0,0,1", "--cpca", f, "-o", &npy].map(String::from).to_vec());
    each_clean_failure(&i, &o, &cpca_cases[..4], |f| ["prt", "export", &good_prt, "--mesh", &mesh, "--cpca", f, "-o", &glb].map(String::from).to_vec());
}

/// Not regular files. Fails while the CLI still reads `.prt`/`.cpca` with `std::fs::read`
/// (until it calls `PrtFile::read`/`CpcaFile::read`).
#[test]
fn prt_and_cpca_that_are_not_files() {
    let (i, o) = dirs("prt-special");
    let npy = s(&o.join("lit.npy"));
    let light = i.join("light.json");
    std::fs::write(&light, coeffs(&i)).unwrap();
    for p in [i.clone(), PathBuf::from("/dev/zero")] {
        assert_clean_failure(&["prt", "relight", &s(&p), &s(&light), "-o", &npy], &p, "not a regular file", &o, &[]);
        assert_clean_failure(&["prt", "info", &s(&p)], &p, "not a regular file", &o, &[]);
    }
}

/// A small reflection map of a 64×32 cut of the Grace probe.
fn shrm_file(dir: &Path) -> (PathBuf, Vec<u8>) {
    let (env, map) = (dir.join("env.hdr"), dir.join("m.shrm"));
    ok(&shlight(&["convert", &data("probes/grace_probe.hdr"), "--to", "latlong", "--size", "32", "-o", &s(&env)]));
    ok(&shlight(&["shrm", "build", &s(&env), "--brdf", "phong:s=8", "--lmax", "4", "--view-lmax", "1", "--grid", "8", "-o", &s(&map)]));
    (env, std::fs::read(&map).unwrap())
}

#[test]
fn shrm_files_and_brdf_tables() {
    let (i, o) = dirs("shrm");
    let (env, shrm) = shrm_file(&i);
    let jlen = u32::from_le_bytes(shrm[12..16].try_into().unwrap()) as usize;
    let json = std::str::from_utf8(&shrm[16..16 + jlen]).unwrap();
    // A lying grid: "rows" 9 turned into 99999 (the JSON re-framed; its length is the file's).
    let lying_rows = {
        let j = json.replacen("\"rows\":9,", "\"rows\":99999,", 1);
        assert_ne!(j, json, "the header has \"rows\":9: {json}");
        let mut b = shrm[..12].to_vec();
        b.extend((j.len() as u32).to_le_bytes());
        b.extend(j.as_bytes());
        b.extend(&shrm[16 + jlen..]);
        b
    };
    let mut bad_magic = shrm.clone();
    bad_magic[2] = b'x';
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("cut0.shrm", truncated(&shrm, 0.0), "truncated .shrm file"),
        ("cut-json.shrm", shrm[..16 + jlen / 2].to_vec(), "truncated .shrm file"),
        ("cut50.shrm", truncated(&shrm, 0.5), "truncated .shrm file"),
        ("cut99.shrm", truncated(&shrm, 0.999), "truncated .shrm file"),
        ("jlen.shrm", with_u32(&shrm, 12, u32::MAX), "the header says 4294967295 bytes of JSON"),
        ("rows.shrm", lying_rows, "rows 99999"),
        ("magic.shrm", bad_magic, "not a .shrm file"),
        ("version.shrm", with_u32(&shrm, 8, 3), "version 3 is not supported"),
    ];
    let out = s(&o.join("e.json"));
    each_clean_failure(&i, &o, &cases, |f| ["shrm", "eval", f, "--normal", "0,0,1", "--view", "0,0.6,0.8", "-o", &out].map(String::from).to_vec());

    // Tables: text and binary, truncated, lying dimensions, a NaN.
    let text = "shlight-brdf-table 1\ntheta_i 3\ntheta_o 3\ndphi 2\nchannels 1\ndata\n0.3 0.3 0.3 0.3 0.3 0.3\n0.3 0.3 0.3 0.3 0.3 0.3\n0.3 0.3 0.3 0.3 0.3 0.3\n";
    let mut bin = b"SHLTBRDF".to_vec();
    for v in [1u32, 3, 3, 2, 1] {
        bin.extend(v.to_le_bytes());
    }
    for _ in 0..18 {
        bin.extend(0.3f32.to_le_bytes());
    }
    let tables: Vec<(&str, Vec<u8>, &str)> = vec![
        ("cut.txt", text.as_bytes()[..text.len() / 2].to_vec(), "expected 18 values"),
        ("cut.bin", truncated(&bin, 0.5), "truncated"),
        ("dims.bin", with_u32(&bin, 12, 4096), "should be"),
        ("huge.bin", with_u32(&bin, 12, u32::MAX), "at most 4096 samples per axis"),
        ("huge.txt", text.replace("theta_i 3", "theta_i 99999999").into_bytes(), "at most 4096 samples per axis"),
        ("nan.txt", text.replacen("0.3", "nan", 1).into_bytes(), "must be finite"),
    ];
    let map = s(&o.join("t.shrm"));
    let env = s(&env);
    each_clean_failure(&i, &o, &tables, |f| {
        ["shrm", "build", &env, "--brdf", &format!("table:file={f}"), "--lmax", "2", "--view-lmax", "1", "--grid", "4", "-o", &map].map(String::from).to_vec()
    });
    let good = put(&i, "good.txt", text.as_bytes());
    ok(&shlight(&["shrm", "build", &env, "--brdf", &format!("table:file={}", s(&good)), "--lmax", "2", "--view-lmax", "1", "--grid", "4", "-o", &s(&i.join("t.shrm"))]));
}

/// Not regular files, for `.shrm` and tables (read through `Shrm::read` and `Table::read`).
#[test]
fn shrm_and_tables_that_are_not_files() {
    let (i, o) = dirs("shrm-special");
    let (env, _) = shrm_file(&i);
    let out = s(&o.join("e.json"));
    for p in [o.clone(), PathBuf::from("/dev/zero")] {
        let keep: &[&str] = &[];
        assert_clean_failure(&["shrm", "eval", &s(&p), "--normal", "0,0,1", "--view", "0,0,1", "-o", &out], &p, "not a regular file", &o, keep);
        let spec = format!("table:file={}", s(&p));
        assert_clean_failure(&["shrm", "build", &s(&env), "--brdf", &spec, "--lmax", "2", "--view-lmax", "1", "--grid", "4", "-o", &s(&o.join("t.shrm"))], &p, "not a regular file", &o, keep);
    }
}
