//! `--backfaces` on `prt bake` and `render`, and `render --mode reference --visibility`.
mod common;
use common::{json, ok, shlight, stderr, tmpdir, uniform_light};
use std::path::{Path, PathBuf};

fn mesh(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/meshes").join(name).display().to_string()
}

fn p(d: &Path, f: &str) -> String {
    d.join(f).display().to_string()
}

/// Exit status 2 (a usage error) with `words` in the message.
fn usage_error(args: &[&str], words: &str) {
    let o = shlight(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    assert!(stderr(&o).contains(words), "{args:?}: {}", stderr(&o));
}

#[test]
fn the_policy_is_baked_recorded_and_enforced() {
    let d = tmpdir("backfaces");
    let bunny = mesh("bun_zipper_res4.ply");
    let (two, black) = (p(&d, "two.prt"), p(&d, "black.prt"));
    ok(&shlight(&["prt", "bake", &bunny, "--samples", "16", "--lmax", "2", "-q", "-o", &two]));
    ok(&shlight(&["prt", "bake", &bunny, "--samples", "16", "--lmax", "2", "--backfaces", "black", "-q", "-o", &black]));
    let (i2, i1) = (json(&shlight(&["prt", "info", &two])), json(&shlight(&["prt", "info", &black])));
    assert_eq!((i2["backfaces"].as_str(), i1["backfaces"].as_str()), (Some("two-sided"), Some("black")));
    // Two-sided stores a second transfer block: 453 vertices × 1 channel × 9 coefficients × 4 bytes.
    assert_eq!(i2["bytes"].as_u64().unwrap() - i1["bytes"].as_u64().unwrap(), 453 * 9 * 4);
    assert_eq!(i2["flags"].as_u64().unwrap() & 8, 8);
    usage_error(&["prt", "bake", &bunny, "--backfaces", "mirror", "-o", &p(&d, "x.prt")], "--backfaces");

    let light = uniform_light(&d, 1.0);
    let out = p(&d, "r.pfm");
    let render = |extra: &[&str]| {
        let mut a = vec!["render", bunny.as_str(), "--light", light.as_str(), "--size", "32", "-o", out.as_str()];
        a.extend_from_slice(extra);
        a.into_iter().map(String::from).collect::<Vec<_>>()
    };
    let run = |extra: &[&str]| {
        let a = render(extra);
        shlight(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    // A render with a transfer uses the transfer's policy; a different --backfaces is a usage error.
    let o = ok(&run(&["--prt", &two])).clone();
    assert!(stderr(&o).contains("back faces two-sided"), "{}", stderr(&o));
    let o = ok(&run(&["--prt", &black, "--backfaces", "black"])).clone();
    assert!(stderr(&o).contains("back faces black"), "{}", stderr(&o));
    let a = render(&["--prt", &two, "--backfaces", "black"]);
    usage_error(&a.iter().map(String::as_str).collect::<Vec<_>>(), "--backfaces black conflicts with");
    // Without a transfer: the default is two-sided, the bake on the fly says so.
    let o = ok(&run(&["--mode", "shadowed", "--samples", "8"])).clone();
    assert!(stderr(&o).contains("back faces two-sided"), "{}", stderr(&o));
    let o = ok(&run(&["--mode", "irradiance", "--backfaces", "black"])).clone();
    assert!(stderr(&o).contains("back faces black"), "{}", stderr(&o));

    // --visibility: mode reference only, and off takes no bounces.
    let a = render(&["--mode", "shadowed", "--visibility", "off"]);
    usage_error(&a.iter().map(String::as_str).collect::<Vec<_>>(), "--visibility is for --mode reference");
    let a = render(&["--mode", "reference", "--visibility", "off", "--bounces", "1"]);
    usage_error(&a.iter().map(String::as_str).collect::<Vec<_>>(), "leave out --bounces");
    let o = ok(&run(&["--mode", "reference", "--visibility", "off", "--spp", "4"])).clone();
    assert!(stderr(&o).contains("visibility off: direct + 0 bounces"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&d);
}
