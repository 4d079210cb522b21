//! One spelling per concept in every command (docs/cli.md, "One name per concept"): a walk over
//! the whole clap definition that fails on a second visible spelling of a known concept, and the
//! old spellings, kept as hidden aliases for one release, still working with one deprecation
//! line on stderr.
mod common;
use clap::CommandFactory;
use common::*;

/// Every leaf (sub)command, with its path (`shlight shrm build`).
fn leaves(cmd: &clap::Command, path: String, out: &mut Vec<(String, clap::Command)>) {
    if cmd.get_subcommands().next().is_none() {
        out.push((path.clone(), cmd.clone()));
    }
    // clap's generated `help` subcommands are not commands of shlight.
    for s in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
        leaves(s, format!("{path} {}", s.get_name()), out);
    }
}

fn all_leaves() -> Vec<(String, clap::Command)> {
    let mut out = Vec::new();
    let mut root = shlight::Cli::command();
    root.build();
    leaves(&root, "shlight".into(), &mut out);
    out
}

/// (concept, the one visible name, spellings that must not be visible anywhere).
const CONCEPTS: &[(&str, &str, &[&str])] = &[
    ("PNG tone map", "tone-map", &["tonemap", "tone", "tonemapper", "tone-mapping"]),
    ("rotation of the light", "rotate", &["rotate-light", "rotation", "rotate-env", "axis-angle", "euler-zyz", "quaternion", "matrix"]),
    ("layout of the map written", "to", &["out-layout", "output-layout", "to-layout"]),
    ("layout of the map read", "layout", &["in-layout", "input-layout", "map-layout"]),
    ("grid steps of a reflection map", "grid", &["steps", "grid-size", "grid-steps"]),
    ("size of the image written", "size", &["resolution", "res", "image-size", "dims", "dimensions"]),
    ("gain of a difference image", "gain", &["diff-gain", "scale-diff"]),
    ("output file or folder", "output", &["out", "out-dir", "output-dir"]),
];

/// Spellings reported to the owners of files this project's CLI helper does not edit, until they
/// are renamed; each entry must still exist (so a rename must remove it here).
const PENDING: &[(&str, &str, &str)] = &[];

fn visible_longs(cmd: &clap::Command) -> Vec<(&str, &clap::Arg)> {
    cmd.get_arguments().filter(|a| !a.is_hide_set()).filter_map(|a| a.get_long().map(|l| (l, a))).collect()
}

fn possible(a: &clap::Arg) -> Vec<String> {
    a.get_possible_values().iter().filter(|v| !v.is_hide_set()).map(|v| v.get_name().to_string()).collect()
}

fn help(a: &clap::Arg) -> String {
    format!("{} {}", a.get_help().map(|h| h.to_string()).unwrap_or_default(), a.get_long_help().map(|h| h.to_string()).unwrap_or_default())
}

const LAYOUTS: [&str; 6] = ["angular", "mirrorball", "vcross", "hcross", "faces", "latlong"];

#[test]
fn every_concept_has_one_visible_spelling() {
    let mut bad = Vec::new();
    let mut pending_seen = vec![false; PENDING.len()];
    for (path, cmd) in all_leaves() {
        for (long, arg) in visible_longs(&cmd) {
            if let Some(i) = PENDING.iter().position(|(p, l, _)| *p == path && *l == long) {
                pending_seen[i] = true;
                continue;
            }
            // By name.
            for (concept, canonical, wrong) in CONCEPTS {
                if wrong.contains(&long) {
                    bad.push(format!("{path}: --{long} is a second spelling of {concept}: use --{canonical}"));
                }
            }
            // By value: an option taking a layout is --layout (the map read, or `<what>-layout`
            // for a second map read) or --to (the map written).
            let pv = possible(arg);
            if pv == LAYOUTS && !(long == "layout" || long == "to" || long.ends_with("-layout")) {
                bad.push(format!("{path}: --{long} takes a layout: name it --layout (read) or --to (written)"));
            }
            if pv == ["clamp", "reinhard", "aces"] && long != "tone-map" {
                bad.push(format!("{path}: --{long} is a tone map: name it --tone-map"));
            }
            let h = help(arg);
            if h.contains("axis-angle:") && long != "rotate" {
                bad.push(format!("{path}: --{long} takes a rotation spec: name it --rotate"));
            }
            if long == "gain" {
                let d: Vec<String> = arg.get_default_values().iter().map(|v| v.to_string_lossy().into_owned()).collect();
                if d != ["10"] {
                    bad.push(format!("{path}: --gain defaults to {d:?}, every difference image's default is 10"));
                }
            }
            if long == "size" && h.contains("grid steps") {
                bad.push(format!("{path}: --size counts grid steps: name it --grid (--size is the size of an image written)"));
            }
            // The input of a command is its first positional argument.
            if ["coeffs", "input", "in", "file"].contains(&long) && pv.is_empty() {
                bad.push(format!("{path}: --{long} names the input: make it positional"));
            }
            // Every option that takes a layout or a tone map lists its values in --help.
            if (long == "layout" || long == "to" && path != "shlight export" || long.ends_with("-layout")) && pv != LAYOUTS {
                bad.push(format!("{path}: --{long} does not list the layouts ({pv:?})"));
            }
            if long == "tone-map" && pv != ["clamp", "reinhard", "aces"] {
                bad.push(format!("{path}: --tone-map does not list clamp, reinhard, aces ({pv:?})"));
            }
        }
    }
    for (i, seen) in pending_seen.iter().enumerate() {
        assert!(seen, "{:?} is gone: remove it from PENDING", PENDING[i]);
    }
    assert!(bad.is_empty(), "{} problems:\n{}", bad.len(), bad.join("\n"));
}

/// The walk sees every command (a guard against a walk that checks nothing).
#[test]
fn the_walk_reaches_every_leaf_command() {
    let names: Vec<String> = all_leaves().into_iter().map(|(p, _)| p).collect();
    for want in ["shlight render", "shlight convert", "shlight shrm build", "shlight shrm render-sphere", "shlight prt relight", "shlight rotate", "shlight ibl"] {
        assert!(names.iter().any(|n| n == want), "{want} not among {names:?}");
    }
}

/// Each hidden alias of the old spellings (for one release) names its replacement, and the
/// deprecation scanner finds it only in the command it belongs to.
#[test]
fn the_scanner_names_old_spellings_in_their_own_command() {
    let root = shlight::Cli::command();
    let w = |args: &[&str]| {
        let v: Vec<std::ffi::OsString> = std::iter::once("shlight").chain(args.iter().copied()).map(Into::into).collect();
        shlight::common::deprecation_warnings(&root, &v)
    };
    assert_eq!(w(&["reconstruct", "a.json", "--layout", "latlong"]), ["warning: --layout is deprecated, use --to"]);
    assert_eq!(w(&["convert", "a.hdr", "--layout", "angular", "--to", "latlong"]), Vec::<String>::new());
    assert_eq!(w(&["render", "m.ply", "--rotate-light=axis-angle:0,1,0,9", "--tonemap", "aces"]), ["warning: --rotate-light is deprecated, use --rotate", "warning: --tonemap is deprecated, use --tone-map"]);
    assert_eq!(w(&["irradiance", "p.hdr", "--map", "latlong"]), ["warning: --map is deprecated, use --to"]);
    assert_eq!(w(&["shrm", "render-sphere", "x.shrm", "--map", "p.hdr"]), Vec::<String>::new());
    assert_eq!(w(&["shrm", "build", "p.hdr", "--size", "16"]), ["warning: --size is deprecated, use --grid"]);
    assert_eq!(w(&["shrm", "export-cubemaps", "x.shrm", "--layout", "vcross"]), ["warning: --layout is deprecated, use --to"]);
    assert_eq!(w(&["reconstruct", "a.json", "--", "--layout"]), Vec::<String>::new());
}

/// The old spellings still run, with exactly one deprecation line each, and give the same
/// result as the new ones.
#[test]
fn old_spellings_still_work_and_say_so() {
    let d = tmpdir("spelling");
    let c = uniform_light(&d, 0.5);
    let p = |n: &str| d.join(n).display().to_string();
    // reconstruct --layout (now --to) and --tonemap (now --tone-map).
    let new = ok(&shlight(&["reconstruct", &c, "--to", "latlong", "--size", "8", "--tone-map", "aces", "-o", &p("new.png")])).clone();
    let old = ok(&shlight(&["reconstruct", &c, "--layout", "latlong", "--size", "8", "--tonemap", "aces", "-o", &p("old.png")])).clone();
    assert!(!stderr(&new).contains("deprecated"), "{}", stderr(&new));
    let err = stderr(&old);
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("deprecated")).collect();
    assert_eq!(lines, ["warning: --layout is deprecated, use --to", "warning: --tonemap is deprecated, use --tone-map"]);
    assert_eq!(std::fs::read(p("new.png")).unwrap(), std::fs::read(p("old.png")).unwrap());
    // rotate --coeffs FILE --axis-angle V (now: rotate FILE --rotate axis-angle:V).
    let new = ok(&shlight(&["rotate", &c, "--rotate", "axis-angle:0,1,0,90"])).clone();
    let old = ok(&shlight(&["rotate", "--coeffs", &c, "--axis-angle", "0,1,0,90"])).clone();
    assert_eq!(new.stdout, old.stdout);
    let err = stderr(&old);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(lines.iter().any(|l| l.starts_with("warning: --coeffs is deprecated, use the input file as the first argument")), "{lines:?}");
    assert!(lines.contains(&"warning: --axis-angle is deprecated, use --rotate axis-angle:0,1,0,90"), "{lines:?}");
    assert!(stderr(&new).is_empty(), "{}", stderr(&new));
    // The old and the new spelling together is a usage error (clap: the same option twice).
    let both = shlight(&["reconstruct", &c, "--to", "latlong", "--layout", "latlong", "--size", "8", "-o", &p("x.pfm")]);
    assert_eq!(both.status.code(), Some(2), "{}", stderr(&both));
}

/// `render --view`: the printed `--camera` gives the same image; `front` is the default framing;
/// `--view` with `--camera` is a usage error naming both.
#[test]
fn render_view_presets_print_their_camera() {
    let d = tmpdir("views");
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let mesh = format!("{root}/data/meshes/bun_zipper_res4.ply");
    let light = format!("{root}/data/probes/grace_probe.hdr");
    let p = |n: &str| d.join(n).display().to_string();
    let render = |extra: &[&str], out: &str| {
        let mut args = vec!["render", &mesh, "--light", &light, "--mode", "irradiance", "--size", "24x16", "-o", out];
        args.extend_from_slice(extra);
        ok(&shlight(&args)).clone()
    };
    let camera_of = |o: &std::process::Output, prefix: &str| -> String {
        let e = stderr(o);
        let line = e.lines().find(|l| l.starts_with(prefix)).unwrap_or_else(|| panic!("no '{prefix}' in {e}"));
        line.rsplit_once("--camera ").expect("a --camera spec").1.trim().to_string()
    };
    for view in ["front", "back", "three-quarter"] {
        let o = render(&["--view", view], &p(&format!("{view}.pfm")));
        let cam = camera_of(&o, &format!("camera: --view {view}: --camera "));
        render(&["--camera", &cam], &p(&format!("{view}-camera.pfm")));
        assert_eq!(std::fs::read(p(&format!("{view}.pfm"))).unwrap(), std::fs::read(p(&format!("{view}-camera.pfm"))).unwrap(), "{view}");
    }
    // front is the default framing (the same camera, so the same image).
    let o = render(&[], &p("default.pfm"));
    assert!(camera_of(&o, "camera: default framing").len() > 10);
    assert_eq!(std::fs::read(p("default.pfm")).unwrap(), std::fs::read(p("front.pfm")).unwrap());
    // back sees the other side: a different image of the same size.
    assert_ne!(std::fs::read(p("back.pfm")).unwrap(), std::fs::read(p("front.pfm")).unwrap());
    let both = shlight(&["render", &mesh, "--light", &light, "--mode", "irradiance", "--view", "top", "--camera", "0,0,5,0,0,0,0,1,0,30", "-o", &p("x.png")]);
    assert_eq!(both.status.code(), Some(2));
    assert!(stderr(&both).contains("--view") && stderr(&both).contains("--camera"), "{}", stderr(&both));
    assert!(!d.join("x.png").exists());
}

/// The example lines of a command's `--help` (after its "Example…:" header, up to the first
/// blank line), with `\` continuations joined.
fn example_lines(after_help: &str) -> Vec<String> {
    let (mut out, mut cur, mut inside) = (Vec::new(), String::new(), false);
    for line in after_help.lines() {
        let t = line.trim();
        if !inside {
            inside = t.starts_with("Example");
            continue;
        }
        if cur.is_empty() && !t.starts_with("shlight ") {
            if t.is_empty() {
                break;
            }
            continue;
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(t.trim_end_matches('\\').trim());
        if !t.ends_with('\\') {
            out.push(std::mem::take(&mut cur));
        }
    }
    out
}

/// Each command's help starts with an example that runs as written from the repository root:
/// its lines up to the first that runs the command itself (the lines before make its inputs),
/// run by `sh` in a fresh folder holding the repository's `data/` (so outputs land there).
/// `demo` (a minute) and `ibl` (seconds per mip) are left to their own tests.
#[test]
fn every_first_example_runs_from_the_repository_root() {
    let root = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).canonicalize().unwrap();
    let bin_dir = std::path::Path::new(env!("CARGO_BIN_EXE_shlight")).parent().unwrap().to_path_buf();
    let path = format!("{}:{}", bin_dir.display(), std::env::var("PATH").unwrap_or_default());
    let base = tmpdir("examples");
    let mut ran = 0;
    for (i, (cmd_path, cmd)) in all_leaves().into_iter().enumerate() {
        if cmd_path == "shlight demo" || cmd_path == "shlight ibl" {
            continue;
        }
        let help = cmd.get_after_help().map(|h| h.to_string()).unwrap_or_default();
        let lines = example_lines(&help);
        let Some(k) = lines.iter().position(|l| l.starts_with(&format!("{cmd_path} "))) else {
            panic!("{cmd_path}: no example runs it ({lines:?})");
        };
        let dir = base.join(format!("{i}"));
        std::fs::create_dir_all(&dir).unwrap();
        std::os::unix::fs::symlink(root.join("data"), dir.join("data")).unwrap();
        let t = std::time::Instant::now();
        for line in &lines[..=k] {
            let o = std::process::Command::new("sh").arg("-c").arg(line).current_dir(&dir).env("PATH", &path).output().unwrap();
            assert!(o.status.success(), "{cmd_path}: `{line}` failed: {}", String::from_utf8_lossy(&o.stderr));
        }
        eprintln!("{cmd_path}: {:.2} s", t.elapsed().as_secs_f64());
        ran += 1;
    }
    assert!(ran >= 20, "only {ran} commands checked");
}
