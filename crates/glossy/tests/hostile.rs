//! Hostile `.shrm` files and BRDF tables: truncated at several points, lying sizes, corrupt
//! headers, non-finite values, files that are not regular files. Each read is an `Err` that names
//! the file and the problem, without allocating what the file cannot justify.
use shlight_glossy::brdf::Brdf;
use shlight_glossy::brdf_sh::coefficients;
use shlight_glossy::shrm::{build, Shrm, MAX_SHRM_FILE_BYTES};
use shlight_glossy::table::{Table, MAX_TABLE_FILE_BYTES};
use shlight_sh::ShCoeffs;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shlight-glossy-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn assert_says(e: &str, want: &str) {
    assert!(e.to_lowercase().contains(&want.to_lowercase()), "want '{want}' in: {e}");
}

/// FNV-1a 64 (the `.shrm` checksum, as docs/formats.md defines it).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

fn small_map() -> Shrm {
    let mut light = ShCoeffs::zeros(4, 3).unwrap();
    for (k, v) in light.as_mut_slice().iter_mut().enumerate() {
        *v = 1.0 / (1.0 + k as f64);
    }
    let brdf = Brdf::parse("phong:s=8").unwrap();
    let co = coefficients(&brdf, 4, 1).unwrap();
    build(&light, &brdf, &co, 4, 1, 6).unwrap()
}

/// The `.shrm` bytes with the JSON header edited by `edit` (padding and checksum redone).
fn with_header(good: &[u8], edit: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    let jlen = u32::from_le_bytes(good[12..16].try_into().unwrap()) as usize;
    let mut h: serde_json::Value = serde_json::from_slice(&good[16..16 + jlen]).unwrap();
    edit(&mut h);
    let mut json = serde_json::to_string(&h).unwrap();
    while (16 + json.len()) % 16 != 0 {
        json.push(' ');
    }
    let mut b = good[..12].to_vec();
    b.extend((json.len() as u32).to_le_bytes());
    b.extend(json.as_bytes());
    b.extend(&good[16 + jlen..good.len() - 8]);
    let sum = fnv1a(&b);
    b.extend(sum.to_le_bytes());
    b
}

fn shrm_read_error(dir: &Path, name: &str, bytes: &[u8]) -> String {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    let e = Shrm::read(&p).expect_err(name).to_string();
    assert!(e.contains(name), "the message does not name {name}: {e}");
    e
}

#[test]
fn shrm_truncated_lying_corrupt() {
    let dir = scratch("shrm");
    let map = small_map();
    let good = map.to_bytes();
    let p = dir.join("good.shrm");
    std::fs::write(&p, &good).unwrap();
    assert_eq!(Shrm::read(&p).unwrap(), map);
    let jlen = u32::from_le_bytes(good[12..16].try_into().unwrap()) as usize;
    for cut in [0, 9, 15, 16, 16 + jlen / 2, 16 + jlen + 4, good.len() / 2, good.len() - 1] {
        assert_says(&shrm_read_error(&dir, "cut.shrm", &good[..cut]), "truncated .shrm file");
    }
    // A JSON length past the end of the file.
    let mut b = good.clone();
    b[12..16].copy_from_slice(&u32::MAX.to_le_bytes());
    assert_says(&shrm_read_error(&dir, "jlen.shrm", &b), "the header says 4294967295 bytes of JSON");
    // Lying grid sizes (at and past the caps), degrees, channels.
    for (key, value, want) in [
        ("rows", 65_537, "truncated"),
        ("rows", 65_538, "rows 65538: 3..=65537"),
        ("cols", 1 << 17, "truncated"),
        ("cols", 1, "cols 1: 2..="),
        ("channels", 16, "truncated"),
        ("channels", 0, "channels 0: 1..=16"),
        ("view_lmax", 17, "view_lmax 17: at most 16"),
        ("lmax", 161, "lmax 161: at most 160"),
        ("rows", 5, "oversized"),
    ] {
        let b = with_header(&good, |h| h[key] = serde_json::json!(value));
        assert_says(&shrm_read_error(&dir, "lying.shrm", &b), want);
    }
    let b = with_header(&good, |h| h["cols"] = serde_json::json!(8));
    assert_says(&shrm_read_error(&dir, "extra.shrm", &b), "oversized");
    let b = with_header(&good, |h| h["rows"] = serde_json::json!("7"));
    assert_says(&shrm_read_error(&dir, "type.shrm", &b), "lacks the integer \"rows\"");
    let b = with_header(&good, |h| h["frame"] = serde_json::json!("x".repeat(10_000)));
    let e = shrm_read_error(&dir, "frame.shrm", &b);
    assert!(e.len() < 300, "the message echoes the whole value: {} bytes", e.len());
    // Corrupt: magic, version, JSON, a flipped texel, a NaN texel with a matching checksum.
    let mut b = good.clone();
    b[0] = b'X';
    assert_says(&shrm_read_error(&dir, "magic.shrm", &b), "not a .shrm file");
    let mut b = good.clone();
    b[8] = 3;
    assert_says(&shrm_read_error(&dir, "version.shrm", &b), "version 3 is not supported");
    // Version 2 (the Fresnel view factor) needs its F0: absent, short, NaN, out of [0.01, 1).
    let mut v2 = good.clone();
    v2[8] = 2;
    let v2 = with_header(&v2, |_| {});
    assert_says(&shrm_read_error(&dir, "v2.shrm", &v2), "needs \"view_fresnel_f0\"");
    for (k, bad) in [serde_json::json!([0.04, 0.04]), serde_json::json!([0.04, "x", 0.04]), serde_json::json!([0.04, 0.04, 1.0]), serde_json::json!([0.0, 0.5, 0.5]), serde_json::json!("0.04")].into_iter().enumerate() {
        let b = with_header(&v2, |h| h["view_fresnel_f0"] = bad.clone());
        assert_says(&shrm_read_error(&dir, &format!("f0_{k}.shrm"), &b), "three numbers in [0.01, 1)");
    }
    let b = with_header(&v2, |h| h["view_fresnel_f0"] = serde_json::json!([0.04, 0.5, 0.9]));
    let p = dir.join("v2_good.shrm");
    std::fs::write(&p, &b).unwrap();
    assert_eq!(Shrm::read(&p).unwrap().view_fresnel, Some([0.04, 0.5, 0.9]));
    let mut b = good.clone();
    b[16] = b'[';
    assert_says(&shrm_read_error(&dir, "json.shrm", &b), "not valid JSON");
    let mut b = good.clone();
    b[16 + jlen + 3] ^= 0x10;
    assert_says(&shrm_read_error(&dir, "flip.shrm", &b), "checksum does not match");
    let mut b = good[..good.len() - 8].to_vec();
    b[16 + jlen + 4..16 + jlen + 8].copy_from_slice(&f32::NAN.to_le_bytes());
    let sum = fnv1a(&b);
    b.extend(sum.to_le_bytes());
    assert_says(&shrm_read_error(&dir, "nan.shrm", &b), "1 coefficient values are NaN or infinite (the first, value 1, is NaN)");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn readers_refuse_what_is_not_a_regular_file() {
    let dir = scratch("special");
    let fifo = dir.join("fifo.shrm");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status().map(|s| s.success()).unwrap_or(false);
    let mut specials = vec![dir.clone(), PathBuf::from("/dev/zero")];
    if made {
        specials.push(fifo);
    }
    for p in &specials {
        for e in [Shrm::read(p).unwrap_err().to_string(), Table::read(p).unwrap_err().to_string()] {
            assert_says(&e, "not a regular file");
            assert!(e.contains(&*p.display().to_string()), "{e}");
        }
    }
    for (name, cap) in [("big.shrm", MAX_SHRM_FILE_BYTES), ("big.brdf", MAX_TABLE_FILE_BYTES)] {
        let p = dir.join(name);
        let f = std::fs::File::create(&p).unwrap();
        if f.set_len(cap + 1).is_ok() {
            let e = if name.ends_with("shrm") { Shrm::read(&p).unwrap_err().to_string() } else { Table::read(&p).unwrap_err().to_string() };
            assert_says(&e, &format!("more than the {cap} bytes"));
            assert!(e.contains(name), "{e}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

fn example_table() -> Table {
    Table::from_fn(5, 6, 4, 3, |ti, to, dp| [0.2 + ti.cos() * to.cos(), 0.1 + 0.05 * dp, 0.3]).unwrap()
}

fn table_read_error(dir: &Path, name: &str, bytes: &[u8]) -> String {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    let e = Table::read(&p).expect_err(name).to_string();
    assert!(e.contains(name), "the message does not name {name}: {e}");
    e
}

#[test]
fn tables_truncated_lying_corrupt() {
    let dir = scratch("table");
    let t = example_table();
    let bin = t.to_binary();
    let text = t.to_text();
    for cut in [0, 8, 27, 28, 40, bin.len() / 2, bin.len() - 1] {
        let e = table_read_error(&dir, "cut.bin", &bin[..cut]);
        assert_says(&e, if cut == 0 { "empty BRDF table" } else if cut < 8 { "expected the header" } else { "truncated" });
    }
    // Text cut inside the keys, right after `data`, and inside the values.
    let data_at = text.find("data\n").unwrap();
    let mid_line = text[..text.len() / 2].rfind('\n').unwrap() + 1;
    let mid_number = text[..text.len() / 2].rfind('e').unwrap() + 1;
    for (cut, want) in [(25, "missing key"), (data_at + 5, "expected 360 values"), (mid_line, "expected 360 values"), (mid_number, "is not a number")] {
        assert_says(&table_read_error(&dir, "cut.txt", &text.as_bytes()[..cut]), want);
    }
    let dims = |v: [u32; 4]| {
        let mut b = bin.clone();
        for (k, x) in v.iter().enumerate() {
            b[12 + 4 * k..16 + 4 * k].copy_from_slice(&x.to_le_bytes());
        }
        b
    };
    // Lying sizes: the largest grid the caps allow, past the caps, zero, and channels.
    assert_says(&table_read_error(&dir, "max.bin", &dims([4096, 4096, 4096, 3])), "should be 824633720860 bytes");
    assert_says(&table_read_error(&dir, "over.bin", &dims([u32::MAX, u32::MAX, u32::MAX, u32::MAX])), "at most 4096 samples per axis");
    assert_says(&table_read_error(&dir, "zero.bin", &dims([0, 6, 4, 3])), "should be 28 bytes");
    assert_says(&table_read_error(&dir, "ch.bin", &dims([5, 6, 4, 2])), "channels must be 1 or 3, got 2");
    let mut b = bin.clone();
    b[8] = 9;
    assert_says(&table_read_error(&dir, "version.bin", &b), "version 9");
    let mut b = bin.clone();
    b[28..32].copy_from_slice(&f32::NAN.to_le_bytes());
    assert_says(&table_read_error(&dir, "nan.bin", &b), "value 0 is NaN");
    // Text: a grid past the cap, more values than declared (refused at the first extra one).
    let huge = text.replace("theta_i 5", "theta_i 100000");
    assert_says(&table_read_error(&dir, "huge.txt", huge.as_bytes()), "at most 4096 samples per axis");
    let more = format!("{text}1 2 3\n");
    assert_says(&table_read_error(&dir, "more.txt", more.as_bytes()), "more than the 360 values the keys declare");
    let nan = text.replacen("3e-1", "NaN", 1);
    assert_says(&table_read_error(&dir, "nan.txt", nan.as_bytes()), "must be finite");
    let _ = std::fs::remove_dir_all(&dir);
}
