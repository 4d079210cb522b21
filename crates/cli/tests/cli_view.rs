//! `shlight view`: the scene it builds (checked against the CLI's own bake and projection), the
//! static export, the PRT GLB round trip, the loopback server's refusals, and bad input.
mod common;
use common::*;
use serde_json::Value;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

fn data(p: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data").join(p).display().to_string()
}

const MESH: &str = "meshes/bun_zipper_res4.ply";
const PROBE: &str = "probes/grace_probe.hdr";

struct Scene {
    doc: Value,
    bin: Vec<u8>,
}

impl Scene {
    fn read(dir: &Path) -> Scene {
        let doc: Value = serde_json::from_slice(&std::fs::read(dir.join("scene.json")).unwrap()).unwrap();
        let bin = std::fs::read(dir.join("scene.bin")).unwrap();
        assert_eq!(doc["bin_bytes"].as_u64().unwrap() as usize, bin.len());
        Scene { doc, bin }
    }
    fn f32s(&self, d: &Value) -> Vec<f32> {
        assert_eq!(d["type"], "f32");
        let (o, n) = (d["offset"].as_u64().unwrap() as usize, d["length"].as_u64().unwrap() as usize);
        let shape: usize = d["shape"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as usize).product();
        assert_eq!(shape, n);
        assert!(o % 4 == 0 && o + 4 * n <= self.bin.len());
        self.bin[o..o + 4 * n].chunks_exact(4).map(|b| f32::from_le_bytes(b.try_into().unwrap())).collect()
    }
}

fn export(dir: &Path, extra: &[&str]) -> Scene {
    let out = dir.display().to_string();
    let mesh = data(MESH);
    let probe = data(PROBE);
    let mut args = vec!["view", &mesh, "--light", &probe, "--export", &out, "--quiet"];
    args.extend_from_slice(extra);
    ok(&shlight(&args));
    Scene::read(dir)
}

fn read_prt_diffuse(path: &Path) -> (Value, Vec<f32>) {
    let info = json(&shlight(&["prt", "info", &path.display().to_string()]));
    let bytes = std::fs::read(path).unwrap();
    let n = info["n_coeffs"].as_u64().unwrap() as usize * info["vertices"].as_u64().unwrap() as usize * info["channels"].as_u64().unwrap() as usize;
    let d = bytes[128..128 + 4 * n].chunks_exact(4).map(|b| f32::from_le_bytes(b.try_into().unwrap())).collect();
    (info, d)
}

#[test]
fn the_scene_holds_the_clis_own_bake_and_projection() {
    let dir = tmpdir("view-scene");
    let s = export(&dir.join("v"), &["--lmax", "4", "--samples", "64", "--bounces", "2", "--no-shrm", "--clusters", "8", "--pca", "4"]);
    for f in ["index.html", "viewer.js", "worker.js", "scene.json", "scene.bin"] {
        assert!(dir.join("v").join(f).is_file(), "{f}");
    }
    let doc = &s.doc;
    assert_eq!(doc["format"], "shlight-view");
    let nv = doc["mesh"]["vertices"].as_u64().unwrap() as usize;
    let info = json(&shlight(&["mesh", "info", &data(MESH)]));
    assert_eq!(nv as u64, info["vertices"].as_u64().unwrap());
    assert_eq!(s.f32s(&doc["mesh"]["positions"]).len(), 3 * nv);

    // The light: the CLI's projection at lmax 8.
    let pj = dir.join("p.json");
    ok(&shlight(&["project", &data(PROBE), "--lmax", "8", "-o", &pj.display().to_string()]));
    let proj: Value = serde_json::from_slice(&std::fs::read(&pj).unwrap()).unwrap();
    let coeffs = s.f32s(&doc["light"]["coeffs"]);
    let rows = proj["coefficients"].as_array().expect("coefficients");
    assert_eq!(coeffs.len(), 81 * 3);
    for (i, row) in rows.iter().enumerate() {
        for c in 0..3 {
            let want = row[c].as_f64().unwrap();
            assert!((coeffs[i * 3 + c] as f64 - want).abs() <= 1e-6 * want.abs().max(1e-3), "coefficient {i}/{c}: {} vs {want}", coeffs[i * 3 + c]);
        }
    }

    // The diffuse transfer: baked at unit albedo with every bounce kept, so that
    // Σ_b ρ^(b+1) T^b is the CLI's interreflected bake at albedo ρ (same rays, same seed).
    let t = &doc["transfer"];
    assert_eq!(t["lmax"], 4);
    assert_eq!(t["channels"], 1);
    assert_eq!(t["albedo_baked"], false);
    let shadowed = s.f32s(&t["shadowed"]);
    let bounces: Vec<Vec<f32>> = t["bounces"].as_array().unwrap().iter().map(|b| s.f32s(b)).collect();
    assert_eq!(bounces.len(), 2);
    let prt = dir.join("ir.prt");
    ok(&shlight(&["prt", "bake", &data(MESH), "--mode", "interreflected", "--bounces", "2", "--samples", "64", "--lmax", "4", "--albedo", "0.8", "-o", &prt.display().to_string(), "--quiet"]));
    let (_, ir) = read_prt_diffuse(&prt);
    assert_eq!(ir.len(), shadowed.len());
    let rho = 0.8f32;
    let (mut worst, mut scale) = (0.0f32, 0.0f32);
    for i in 0..ir.len() {
        let mine = rho * shadowed[i] + rho * rho * bounces[0][i] + rho * rho * rho * bounces[1][i];
        worst = worst.max((mine - ir[i]).abs());
        scale = scale.max(ir[i].abs());
    }
    assert!(worst <= 1e-5 * scale, "interreflected transfer differs by {worst} (scale {scale})");
    // Shadowed alone: the CLI's shadowed bake at unit albedo.
    let sp = dir.join("sh.prt");
    ok(&shlight(&["prt", "bake", &data(MESH), "--mode", "shadowed", "--samples", "64", "--lmax", "4", "-o", &sp.display().to_string(), "--quiet"]));
    let (_, sh) = read_prt_diffuse(&sp);
    assert!(sh.iter().zip(&shadowed).all(|(a, b)| (a - b).abs() <= 1e-6 * scale), "shadowed transfer differs");
    let un = s.f32s(&t["unshadowed"]);
    assert_eq!(un.len(), sh.len());

    // Glossy: CPCA with the requested sizes and the Phong lobe's factors.
    let g = &doc["glossy"];
    assert_eq!((g["clusters"].as_u64(), g["pca"].as_u64(), g["lmax"].as_u64()), (Some(8), Some(4), Some(4)));
    assert_eq!(s.f32s(&g["cluster_data"]).len(), 8 * 5 * 25 * 25);
    let f = g["factors"].as_array().unwrap();
    assert_eq!(f.len(), 5);
    assert!((f[0].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!(doc["shrm"].is_null());
    assert_eq!(doc["initial"]["mode"], "shadowed");
    // No local paths leak into an exported folder.
    assert_eq!(doc["sources"]["mesh"], "bun_zipper_res4.ply");
    assert_eq!(doc["sources"]["light"], "grace_probe.hdr");
    let text = String::from_utf8(std::fs::read(dir.join("v/scene.json")).unwrap()).unwrap();
    assert!(!text.contains(env!("CARGO_MANIFEST_DIR")), "scene.json holds a local path");
}

#[test]
fn a_prt_glb_with_cpca_opens_in_the_viewer() {
    let dir = tmpdir("view-glb");
    let (prt, cpca, glb) = (dir.join("b.prt"), dir.join("b.cpca"), dir.join("b.glb"));
    let p = |x: &PathBuf| x.display().to_string();
    ok(&shlight(&["prt", "bake", &data(MESH), "--mode", "shadowed", "--glossy", "--lmax", "3", "--samples", "32", "-o", &p(&prt), "--quiet"]));
    ok(&shlight(&["prt", "compress", &p(&prt), "--clusters", "4", "--pca", "3", "-o", &p(&cpca)]));
    ok(&shlight(&["prt", "export", &p(&prt), "--mesh", &data(MESH), "--cpca", &p(&cpca), "-o", &p(&glb)]));
    let out = dir.join("v");
    ok(&shlight(&["view", &p(&glb), "--light", &data(PROBE), "--no-shrm", "--export", &p(&out), "--quiet"]));
    let s = Scene::read(&out);
    let t = &s.doc["transfer"];
    assert_eq!((t["lmax"].as_u64(), t["albedo_baked"].as_bool()), (Some(3), Some(true)));
    let (_, want) = read_prt_diffuse(&prt);
    assert_eq!(s.f32s(&t["shadowed"]), want, "the GLB's _SH_T attributes carry the transfer exactly");
    let g = &s.doc["glossy"];
    assert_eq!((g["clusters"].as_u64(), g["pca"].as_u64(), g["lmax"].as_u64()), (Some(4), Some(3), Some(3)));
    // The cluster matrices are the .cpca's, bit for bit (after its 64-byte header and normals).
    let cb = std::fs::read(&cpca).unwrap();
    let nv = s.doc["mesh"]["vertices"].as_u64().unwrap() as usize;
    let m = s.f32s(&g["cluster_data"]);
    let from_file: Vec<f32> = cb[64 + 12 * nv..64 + 12 * nv + 4 * m.len()].chunks_exact(4).map(|b| f32::from_le_bytes(b.try_into().unwrap())).collect();
    assert_eq!(m, from_file);
    // The same .prt as input (with --mesh) gives the same transfer; without --mesh, a clear error.
    let o2 = dir.join("v2");
    ok(&shlight(&["view", &p(&prt), "--mesh", &data(MESH), "--light", &data(PROBE), "--no-shrm", "--clusters", "4", "--pca", "3", "--export", &p(&o2), "--quiet"]));
    let s2 = Scene::read(&o2);
    assert_eq!(s2.f32s(&s2.doc["transfer"]["shadowed"]), want);
    // A .prt input also gets the unshadowed transfer (no rays needed), as the CLI bakes it.
    let up = dir.join("u.prt");
    ok(&shlight(&["prt", "bake", &data(MESH), "--mode", "unshadowed", "--lmax", "3", "-o", &p(&up), "--quiet"]));
    assert_eq!(s2.f32s(&s2.doc["transfer"]["unshadowed"]), read_prt_diffuse(&up).1);
    // --no-glossy drops the GLB's glossy transfer.
    let o4 = dir.join("v4");
    ok(&shlight(&["view", &p(&glb), "--light", &data(PROBE), "--no-shrm", "--no-glossy", "--export", &p(&o4), "--quiet"]));
    assert!(Scene::read(&o4).doc["glossy"].is_null());
    let e = shlight(&["view", &p(&prt), "--light", &data(PROBE), "--export", &p(&dir.join("v3"))]);
    assert_eq!(e.status.code(), Some(2));
    assert!(stderr(&e).contains("--mesh"), "{}", stderr(&e));
    assert!(!dir.join("v3").join("scene.json").exists());
}

#[test]
fn bad_input_fails_cleanly_and_writes_nothing() {
    let dir = tmpdir("view-bad");
    let out = dir.join("v").display().to_string();
    let mesh = data(MESH);
    let probe = data(PROBE);
    let bad_light = dir.join("bad.hdr");
    std::fs::write(&bad_light, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100 +X 100\n\x02\x02").unwrap();
    let bl = bad_light.display().to_string();
    let missing = dir.join("missing.ply").display().to_string();
    // Bad files fail (1); option values that do not parse or fit are usage errors (2).
    for (args, what, code) in [
        (vec!["view", &mesh, "--light", &bl, "--export", &out], "bad.hdr", 1),
        (vec!["view", &missing, "--light", &probe, "--export", &out], "missing.ply", 1),
        (vec!["view", &mesh, "--light", &probe, "--lmax", "9", "--export", &out], "--lmax 9", 2),
        (vec!["view", &mesh, "--light", &probe, "--brdf", "nonsense", "--export", &out], "--brdf", 2),
        (vec!["view", &mesh, "--light", &probe, "--mesh", &mesh, "--export", &out], "--mesh", 2),
    ] {
        let o = shlight(&args);
        assert_eq!(o.status.code(), Some(code), "{args:?}");
        assert!(stderr(&o).contains(what), "{args:?}: {}", stderr(&o));
        assert!(!dir.join("v").join("scene.json").exists(), "{args:?} left files");
    }
    let o = shlight(&["view", &mesh, "--light", &probe, "--mode", "bogus"]);
    assert_eq!(o.status.code(), Some(2));
    let o = shlight(&["view", "--help"]);
    assert!(stdout(&o).contains("Examples (from the repository root):"));
    // An export over a file is refused.
    let file = dir.join("afile");
    std::fs::write(&file, b"x").unwrap();
    let o = shlight(&["view", &mesh, "--light", &probe, "--export", &file.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}

struct Served {
    child: Child,
    addr: String,
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn serve(extra: &[&str]) -> Served {
    let mut child = Command::new(env!("CARGO_BIN_EXE_shlight"))
        .args(["view", &data(MESH), "--light", &data(PROBE), "--port", "0", "--quiet", "--no-glossy", "--no-shrm", "--lmax", "2", "--samples", "16"])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut line).unwrap();
    let url = line.trim().to_string();
    let addr = url.strip_prefix("http://").and_then(|u| u.strip_suffix('/')).unwrap_or_else(|| panic!("URL line: {url}")).to_string();
    Served { child, addr }
}

fn raw(addr: &str, req: &[u8]) -> String {
    let mut c = TcpStream::connect(addr).unwrap();
    c.set_read_timeout(Some(std::time::Duration::from_secs(20))).unwrap();
    let _ = c.write_all(req);
    let mut out = Vec::new();
    let _ = c.read_to_end(&mut out);
    String::from_utf8_lossy(&out).into_owned()
}

#[test]
fn the_server_is_loopback_only_and_refuses_what_it_should() {
    let s = serve(&[]);
    assert!(s.addr.starts_with("127.0.0.1:"), "{}", s.addr);
    let host = format!("Host: {}\r\n", s.addr);
    let get = |t: &str| raw(&s.addr, format!("GET {t} HTTP/1.1\r\n{host}\r\n").as_bytes());
    let index = get("/");
    assert!(index.starts_with("HTTP/1.1 200"), "{index}");
    assert!(get("/scene.json").contains("\"shlight-view\""));
    assert!(get("/scene.bin").starts_with("HTTP/1.1 200"));
    assert!(get("/worker.js").starts_with("HTTP/1.1 200"));
    for t in ["/../Cargo.toml", "/%2e%2e/Cargo.toml", "/%252e%252e/%252e%252e/etc/passwd", "/..%2f..%2fCargo.toml", "/..\\..\\Cargo.toml", "//etc/passwd", "http://127.0.0.1/scene.json"] {
        let r = get(t);
        assert!(r.starts_with("HTTP/1.1 400"), "{t}: {r}");
    }
    for t in ["/Cargo.toml", "/etc/passwd", "/data/probes/grace_probe.hdr", "/index.htm"] {
        assert!(get(t).starts_with("HTTP/1.1 404"), "{t}");
    }
    for m in ["POST", "PUT", "DELETE", "OPTIONS", "PATCH"] {
        let r = raw(&s.addr, format!("{m} /scene.json HTTP/1.1\r\n{host}Content-Length: 0\r\n\r\n").as_bytes());
        assert!(r.starts_with("HTTP/1.1 405") && r.contains("Allow: GET, HEAD"), "{m}: {r}");
    }
    let big = format!("GET /{} HTTP/1.1\r\n{host}\r\n", "a".repeat(20_000));
    assert!(raw(&s.addr, big.as_bytes()).starts_with("HTTP/1.1 431"));
    let r = raw(&s.addr, format!("GET / HTTP/1.1\r\nHost: attacker.example\r\n\r\n").as_bytes());
    assert!(r.starts_with("HTTP/1.1 421"), "{r}");
    // The server still answers after all that.
    assert!(get("/index.html").starts_with("HTTP/1.1 200"));
}
