//! Robustness of the command line as a whole (issue 13): exit codes, the panic safety net,
//! all-or-nothing outputs, signals, determinism. The per-reader hostile-file tests are in
//! hostile_images.rs, hostile_meshes.rs and hostile_formats.rs.
mod common;
use common::*;
use std::path::Path;
use std::process::Command;

fn data(rel: &str) -> String {
    format!("{}/../../data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

fn p(d: &Path, f: &str) -> String {
    d.join(f).to_string_lossy().into_owned()
}

/// The names in `d` (sorted).
fn names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// Coefficients of the Grace probe at `lmax` in `d/light.json`.
fn light(d: &Path, lmax: usize) -> String {
    let out = p(d, &format!("light{lmax}.json"));
    ok(&shlight(&["project", &data("probes/grace_probe.hdr"), "--lmax", &lmax.to_string(), "-o", &out]));
    out
}

#[test]
fn option_values_that_do_not_parse_exit_2_and_write_nothing() {
    let d = tmpdir("robust-usage");
    let l = light(&d, 2);
    let probe = data("probes/grace_probe.hdr");
    let mesh = data("meshes/bun_zipper_res4.ply");
    let out = p(&d, "out.json");
    let png = p(&d, "out.png");
    let prt = p(&d, "out.prt");
    let shrm = p(&d, "x.shrm");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["project", &probe, "--lmax", "2", "--window", "hann", "-o", &out], "--window"),
        (vec!["project", &probe, "--lmax", "2", "--rotate", "axis-angle:1,2", "-o", &out], "axis-angle"),
        (vec!["project", &probe, "--lmax", "2", "--rotate", "euler-zyz:a,b,c", "-o", &out], "euler-zyz"),
        (vec!["project", &probe, "--lmax", "9999", "-o", &out], "--lmax"),
        (vec!["reconstruct", &l, "--to", "latlong", "--size", "12xfoo", "-o", &png], "--size"),
        (vec!["reconstruct", &l, "--to", "latlong", "--size", "64x32", "--tone-map", "sepia", "-o", &png], "--tone-map"),
        (vec!["rotate", &l, "--rotate", "axis-angle:0,0,0,90", "-o", &out], "axis"),
        (vec!["basis", "--lmax", "2", "--dir", "1,2"], "--dir"),
        (vec!["prt", "bake", &mesh, "--mode", "sideways", "-o", &prt], "--mode"),
        (vec!["prt", "bake", &mesh, "--backend", "optix", "-o", &prt], "--backend"),
        (vec!["render", &mesh, "--light", &l, "--size", "0x0", "-o", &png], "--size"),
        (vec!["render", &mesh, "--light", &l, "--tone-map", "sepia", "-o", &png], "--tone-map"),
        (vec!["shrm", "build", &probe, "--brdf", "velvet:3", "-o", &shrm], "--brdf"),
    ];
    for (args, what) in cases {
        let o = shlight(&args);
        assert_eq!(o.status.code(), Some(2), "shlight {args:?}: want exit 2 (usage), got {:?}: {}", o.status, stderr(&o));
        assert!(stderr(&o).contains(what), "shlight {args:?}: the message does not name {what}: {}", stderr(&o));
        assert_eq!(names(&d), ["light2.json"], "shlight {args:?} wrote something");
    }
    // An unknown option is clap's usage error, also 2.
    let o = shlight(&["project", &probe, "--lmax", "2", "--colour", "red"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn a_panic_is_caught_reported_and_exits_1() {
    let o = Command::new(env!("CARGO_BIN_EXE_shlight")).env("SHLIGHT_TEST_PANIC", "1").args(["basis", "--lmax", "1", "--dir", "0,0,1"]).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "want exit 1, got {:?}: {err}", o.status);
    assert!(err.contains("internal error: deliberate panic"), "{err}");
    assert!(err.contains("please report it"), "{err}");
    assert!(!err.contains("RUST_BACKTRACE"), "Rust's own panic message leaked: {err}");
}

#[test]
fn version_names_the_ray_tracing_backends() {
    let out = stdout(ok(&shlight(&["--version"])));
    assert!(out.starts_with("shlight "), "{out}");
    assert!(out.contains("ray tracing:") && out.contains("obvhs") && out.contains("(default)"), "{out}");
}

#[test]
fn prt_bake_with_its_glb_is_all_or_nothing() {
    let d = tmpdir("robust-bake-glb");
    let prt = p(&d, "bunny.prt");
    std::fs::write(&prt, b"old").unwrap();
    let glb = p(&d, "missing/bunny.glb");
    let o = shlight(&["prt", "bake", &data("meshes/bun_zipper_res4.ply"), "--samples", "16", "-q", "-o", &prt, "--glb", &glb]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("bunny.glb"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&prt).unwrap(), b"old", "the old .prt was replaced although the command failed");
    assert_eq!(names(&d), ["bunny.prt"]);
}

#[test]
fn a_per_face_output_pattern_is_all_or_nothing() {
    let d = tmpdir("robust-faces");
    let l = light(&d, 2);
    let out = d.join("out");
    std::fs::create_dir(&out).unwrap();
    // The fifth face cannot be written (a folder has its name); the first four must not appear.
    std::fs::create_dir(out.join("pz.hdr")).unwrap();
    let o = shlight(&["reconstruct", &l, "--to", "faces", "--size", "8", "-o", &p(&out, "{face}.hdr")]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("pz.hdr"), "{}", stderr(&o));
    assert_eq!(names(&out), ["pz.hdr"], "a failed per-face write left files behind");
    // With the obstacle gone all six are written.
    std::fs::remove_dir(out.join("pz.hdr")).unwrap();
    ok(&shlight(&["reconstruct", &l, "--to", "faces", "--size", "8", "-o", &p(&out, "{face}.hdr")]));
    assert_eq!(names(&out), ["nx.hdr", "ny.hdr", "nz.hdr", "px.hdr", "py.hdr", "pz.hdr"]);
}

/// Start `args`, let it run 1.5 s, send `signal`: it must still have been running, exit 130,
/// leave the old output `old` intact and no temporary file in `dir`.
fn interrupt(args: &[&str], signal: &str, dir: &Path, old: &str) {
    std::fs::write(old, b"old").unwrap();
    let before = names(dir);
    let mut child = Command::new(env!("CARGO_BIN_EXE_shlight")).args(args).stderr(std::process::Stdio::piped()).spawn().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    assert!(child.try_wait().unwrap().is_none(), "shlight {args:?} finished before it could be interrupted");
    let k = Command::new("kill").args([&format!("-{signal}"), &child.id().to_string()]).status().unwrap();
    assert!(k.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "shlight {args:?} after SIG{signal}: {:?} {}", o.status, stderr(&o));
    assert!(stderr(&o).contains("interrupted"), "{}", stderr(&o));
    assert_eq!(std::fs::read(old).unwrap(), b"old", "SIG{signal} replaced the old output");
    assert_eq!(names(dir), before, "SIG{signal} left files behind");
}

#[test]
fn sigint_and_sigterm_during_a_bake_leave_the_old_output_intact() {
    let d = tmpdir("robust-signal-bake");
    let out = p(&d, "bunny.prt");
    let args = ["prt", "bake", &data("meshes/bun_zipper.ply"), "--mode", "interreflected", "--samples", "4096", "-q", "-o", &out];
    interrupt(&args, "INT", &d, &out);
    interrupt(&args, "TERM", &d, &out);
}

#[test]
fn sigint_and_sigterm_during_a_large_projection_leave_the_old_output_intact() {
    let d = tmpdir("robust-signal-project");
    let out = p(&d, "grace.json");
    // A high-order per-texel projection of a 1000x1000 probe: seconds of work.
    let args = ["project", &data("probes/grace_probe.hdr"), "--lmax", "120", "-o", &out];
    interrupt(&args, "INT", &d, &out);
    interrupt(&args, "TERM", &d, &out);
}

#[test]
fn outputs_are_byte_identical_on_one_and_two_threads_and_across_runs() {
    let d = tmpdir("robust-determinism");
    let mesh = data("meshes/bun_zipper_res4.ply");
    let probe = data("probes/grace_probe.hdr");
    let run = |tag: &str, threads: &str| -> Vec<Vec<u8>> {
        let f = |name: &str| p(&d, &format!("{tag}-{name}"));
        ok(&shlight_threads(threads, &["project", &probe, "--lmax", "6", "-o", &f("light.json")]));
        ok(&shlight_threads(threads, &["prt", "bake", &mesh, "--mode", "shadowed", "--samples", "64", "--lmax", "3", "--glossy", "--glossy-samples", "32", "--seed", "3", "-q", "-o", &f("s.prt")]));
        ok(&shlight_threads(threads, &["prt", "compress", &f("s.prt"), "--clusters", "4", "--pca", "2", "-o", &f("s.cpca")]));
        ok(&shlight_threads(threads, &["shrm", "build", &probe, "--brdf", "phong:s=16", "--lmax", "6", "--grid", "16", "-o", &f("p.shrm")]));
        ["light.json", "s.prt", "s.cpca", "p.shrm"].iter().map(|n| std::fs::read(f(n)).unwrap()).collect()
    };
    let one = run("one", "1");
    let two = run("two", "2");
    let again = run("again", "2");
    for (i, name) in ["coefficients", ".prt", ".cpca", ".shrm"].iter().enumerate() {
        assert!(one[i] == two[i], "{name}: 1 and 2 threads differ");
        assert!(two[i] == again[i], "{name}: two runs differ");
    }
}

#[test]
fn one_output_size_cap_and_message_everywhere() {
    let d = tmpdir("robust-size-cap");
    let l = light(&d, 2);
    let probe = data("probes/grace_probe.hdr");
    let mesh = data("meshes/bun_zipper_res4.ply");
    let hdr = p(&d, "x.hdr");
    let png = p(&d, "x.png");
    let cases: Vec<Vec<&str>> = vec![
        vec!["reconstruct", &l, "--to", "latlong", "--size", "100000x100000", "-o", &hdr],
        vec!["convert", &probe, "--to", "latlong", "--size", "100000x100000", "-o", &hdr],
        vec!["irradiance", &l, "--to", "latlong", "--size", "100000x100000", "-o", &hdr],
        vec!["render", &mesh, "--light", &l, "--mode", "unshadowed", "--size", "100000x100000", "-o", &png],
        vec!["render-sphere", &l, "--what", "diffuse-sh", "--size", "100000", "-o", &png],
    ];
    let mut messages = Vec::new();
    for args in cases {
        // Under a 4 GB address-space limit: the cap must refuse before anything is allocated.
        let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
        let script = format!("ulimit -v 4194304; exec '{}' {}", env!("CARGO_BIN_EXE_shlight"), quoted.join(" "));
        let o = Command::new("sh").arg("-c").arg(&script).output().unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "shlight {args:?}: {err}");
        assert!(err.contains("too large") && err.contains("2^27"), "shlight {args:?}: {err}");
        messages.push(err.split("--size: ").nth(1).unwrap_or_default().split(':').next().unwrap_or_default().to_string());
        assert_eq!(names(&d), ["light2.json"], "shlight {args:?} wrote something");
    }
    // One cap, one message: the same words after the option name (the render-sphere size is N×N).
    assert!(messages[..4].iter().all(|m| m == &messages[0]), "{messages:?}");
}
