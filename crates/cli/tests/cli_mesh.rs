//! End-to-end tests of `shlight mesh info` and `shlight mesh convert` through the built binary.
mod common;
use common::*;
use std::path::Path;
use std::process::Output;

fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/meshes").join(name).display().to_string()
}

fn fails(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(1), "exit code; stderr: {}", stderr(o));
    let e = stderr(o);
    assert!(e.contains(needle), "stderr lacks '{needle}': {e}");
    assert!(!e.contains("panicked"), "a panic escaped: {e}");
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn info_reports_counts_bounds_normals_repairs_backend() {
    let v = json(&shlight(&["mesh", "info", &data("bun_zipper.ply")]));
    assert_eq!(v["vertices"], 35947);
    assert_eq!(v["triangles"], 69451);
    assert_eq!(v["format"], "ply");
    assert_eq!(v["normal_source"], "angle-weighted");
    assert_eq!(v["albedo"], false);
    assert_eq!(v["repairs"]["degenerate_triangles"], 0);
    assert_eq!(v["repairs"]["unreferenced_vertices"], 1113);
    let min: Vec<f64> = v["bounds"]["min"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let max: Vec<f64> = v["bounds"]["max"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    // The bunny's extent (metres), from the file.
    assert!((min[1] - 0.0329874).abs() < 1e-6 && (max[1] - 0.187321).abs() < 1e-6, "{min:?} {max:?}");
    let avail: Vec<&str> = v["backend"]["available"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert!(avail.contains(&"obvhs"));
    // The default is the fastest available: Embree when compiled in.
    assert_eq!(v["backend"]["name"], avail[0]);
    assert!(v["backend"]["build_seconds"].as_f64().unwrap() > 0.0);
    let v = json(&shlight(&["mesh", "info", &data("dragon_vrip_res4.ply"), "--backend", "obvhs"]));
    assert_eq!(v["backend"]["name"], "obvhs");
    assert_eq!(v["vertices"], 5205);
    assert_eq!(v["triangles"], 11102);
    assert_eq!(v["repairs"]["duplicate_triangles"], 502);
    if avail.contains(&"embree") {
        let v = json(&shlight(&["mesh", "info", &data("happy_vrip_res4.ply"), "--backend", "embree"]));
        assert_eq!(v["backend"]["name"], "embree");
        assert_eq!(v["triangles"], 15536);
    } else {
        fails(&shlight(&["mesh", "info", &data("happy_vrip_res4.ply"), "--backend", "embree"]), "not compiled in");
    }
}

#[test]
fn info_to_file_and_weld() {
    let d = tmpdir("weld");
    let cube = d.join("cube.obj");
    let mut text = String::from("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n");
    text += "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n";
    for (f, n) in [("1 4 3 2", 1), ("5 6 7 8", 2), ("1 2 6 5", 3), ("4 8 7 3", 4), ("1 5 8 4", 5), ("2 3 7 6", 6)] {
        text += "f";
        for c in f.split(' ') {
            text += &format!(" {c}//{n}");
        }
        text += "\n";
    }
    std::fs::write(&cube, text).unwrap();
    let out = d.join("info.json");
    let o = shlight(&["mesh", "info", cube.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(o.status.success() && o.stdout.is_empty(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(v["vertices"], 24);
    assert_eq!(v["repairs"]["vertices_split"], 16);
    assert_eq!(v["repairs"]["polygons_triangulated"], 6);
    assert_eq!(v["normal_source"], "file");
    let v = json(&shlight(&["mesh", "info", cube.to_str().unwrap(), "--weld"]));
    assert_eq!(v["vertices"], 8);
    assert_eq!(v["triangles"], 12);
    assert_eq!(v["welded"], true);
    assert_eq!(v["repairs"]["vertices_welded"], 16);
    assert_eq!(names(&d), vec!["cube.obj", "info.json"]);
}

#[test]
fn convert_between_formats_keeps_the_mesh() {
    let d = tmpdir("convert");
    let src = data("dragon_vrip_res4.ply");
    let reference = json(&shlight(&["mesh", "info", &src]));
    let mut prev = src.clone();
    for (k, ext) in ["glb", "obj", "ply", "glb"].iter().enumerate() {
        let out = d.join(format!("dragon{k}.{ext}"));
        let o = shlight(&["mesh", "convert", &prev, "-o", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("5205 vertices, 11102 triangles"), "{}", stderr(&o));
        let v = json(&shlight(&["mesh", "info", out.to_str().unwrap()]));
        assert_eq!(v["vertices"], 5205, "{ext}");
        assert_eq!(v["triangles"], 11102, "{ext}");
        assert_eq!(v["bounds"], reference["bounds"], "{ext}");
        // Normals computed once are carried in the file from then on.
        assert_eq!(v["normal_source"], "file", "{ext}");
        prev = out.display().to_string();
    }
    // Every conversion is exact: the GLB written after going through OBJ and PLY is byte for
    // byte the first one.
    assert_eq!(std::fs::read(d.join("dragon0.glb")).unwrap(), std::fs::read(d.join("dragon3.glb")).unwrap());
    assert_eq!(names(&d), vec!["dragon0.glb", "dragon1.obj", "dragon2.ply", "dragon3.glb"]);
}

#[test]
fn errors_name_the_file_and_leave_nothing_behind() {
    let d = tmpdir("errors");
    let src = data("happy_vrip_res4.ply");
    let bad = d.join("out.stl");
    fails(&shlight(&["mesh", "convert", &src, "-o", bad.to_str().unwrap()]), "out.stl");
    fails(&shlight(&["mesh", "convert", &src, "-o", d.join("out.gltf").to_str().unwrap()]), "use .glb");
    let missing = d.join("missing.ply");
    fails(&shlight(&["mesh", "info", missing.to_str().unwrap()]), "missing.ply");
    fails(&shlight(&["mesh", "convert", missing.to_str().unwrap(), "-o", d.join("x.obj").to_str().unwrap()]), "missing.ply");
    // Truncated and out-of-range input.
    let text = std::fs::read(&src).unwrap();
    let cut = d.join("cut.ply");
    std::fs::write(&cut, &text[..text.len() * 2 / 3]).unwrap();
    fails(&shlight(&["mesh", "info", cut.to_str().unwrap()]), "cut.ply");
    let range = d.join("range.obj");
    std::fs::write(&range, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    fails(&shlight(&["mesh", "convert", range.to_str().unwrap(), "-o", d.join("y.glb").to_str().unwrap()]), "range.obj:4:");
    let empty = d.join("empty.obj");
    std::fs::write(&empty, "v 0 0 0\n").unwrap();
    fails(&shlight(&["mesh", "info", empty.to_str().unwrap()]), "no triangles");
    fails(&shlight(&["mesh", "info", &src, "--backend", "optix"]), "unknown ray-tracing backend");
    // Usage errors are clap's (exit 2).
    assert_eq!(shlight(&["mesh", "convert", &src]).status.code(), Some(2));
    assert_eq!(names(&d), vec!["cut.ply", "empty.obj", "range.obj"]);
}

/// A unit cube written with one normal per face: OBJ's (v, vn) pairs make 24 vertices at 8
/// positions, 3 at each corner with 3 different normals (2 of them differ from the first).
#[test]
fn info_reports_split_normals_and_suggests_weld() {
    let dir = tmpdir("split-normals");
    let cube = dir.join("cube.obj");
    let mut obj = String::new();
    for &(x, y, z) in &[(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)] {
        obj += &format!("v {x} {y} {z}\n");
    }
    obj += "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n";
    for (f, n) in [([1, 4, 3, 2], 1), ([5, 6, 7, 8], 2), ([1, 2, 6, 5], 3), ([4, 8, 7, 3], 4), ([1, 5, 8, 4], 5), ([2, 3, 7, 6], 6)] {
        obj += &format!("f {}//{n} {}//{n} {}//{n} {}//{n}\n", f[0], f[1], f[2], f[3]);
    }
    std::fs::write(&cube, obj).unwrap();
    let o = shlight(&["mesh", "info", cube.to_str().unwrap()]);
    let v = json(&o);
    assert_eq!(v["vertices"], 24);
    assert_eq!(v["shared_positions"]["vertices"], 24);
    assert_eq!(v["shared_positions"]["positions"], 8);
    assert_eq!(v["shared_positions"]["split_normals"], 16);
    let e = stderr(&o);
    assert!(e.contains("24 vertices share 8 positions, 16 of them with a different normal") && e.contains("--weld"), "{e}");
    // Welded: one vertex per corner, nothing shared, no note.
    let o = shlight(&["mesh", "info", cube.to_str().unwrap(), "--weld"]);
    let v = json(&o);
    assert_eq!(v["vertices"], 8);
    assert_eq!(v["shared_positions"]["vertices"], 0);
    assert!(!stderr(&o).contains("--weld"), "{}", stderr(&o));
    // A PLY without normals gets one computed normal per position: nothing to report.
    let o = shlight(&["mesh", "info", &data("bun_zipper_res4.ply")]);
    assert_eq!(json(&o)["shared_positions"]["split_normals"], 0);
    assert!(!stderr(&o).contains("--weld"), "{}", stderr(&o));
}
