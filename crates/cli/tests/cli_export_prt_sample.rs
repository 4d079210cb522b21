//! The PRT sample shaders (`crates/export/shaders/prt_diffuse.vert`, `prt_diffuse.wgsl`) on the
//! CPU: their reading of the transfer GLB (`_SH_T<c·K+j>` FLOAT VEC4 = channel c, coefficients
//! 4j..4j+3, K = 3 at lmax 2) and their light packing (`u_light[c·K + j] = L_c[4j..4j+3]`,
//! zero-padded), transcribed here, give what `shlight prt relight` writes, for an RGB and a grey
//! transfer. The GLB is parsed here from the glTF 2.0 container format, not by shlight.
mod common;
use common::*;
use serde_json::Value;
use std::path::Path;

/// The FLOAT VEC4 attribute `name` of the first primitive of a GLB, per vertex.
fn glb_vec4(glb: &[u8], name: &str) -> Vec<[f32; 4]> {
    let u32_at = |o: usize| u32::from_le_bytes(glb[o..o + 4].try_into().unwrap()) as usize;
    assert_eq!(&glb[0..4], b"glTF");
    let json_len = u32_at(12);
    assert_eq!(&glb[16..20], b"JSON");
    let doc: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    assert_eq!(&glb[bin_at + 4..bin_at + 8], b"BIN\0");
    let bin = &glb[bin_at + 8..];
    let acc = &doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"][name].as_u64().unwrap_or_else(|| panic!("no {name}")) as usize];
    assert_eq!((acc["type"].as_str(), acc["componentType"].as_u64()), (Some("VEC4"), Some(5126)), "{name}");
    let view = &doc["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
    let start = view["byteOffset"].as_u64().unwrap_or(0) as usize + acc["byteOffset"].as_u64().unwrap_or(0) as usize;
    let stride = view["byteStride"].as_u64().unwrap_or(16) as usize;
    (0..acc["count"].as_u64().unwrap() as usize)
        .map(|v| std::array::from_fn(|k| f32::from_le_bytes(bin[start + v * stride + 4 * k..start + v * stride + 4 * k + 4].try_into().unwrap())))
        .collect()
}

/// A little-endian f32 `.npy` (format 1.0): the values, row-major.
fn npy_f32(bytes: &[u8]) -> Vec<f32> {
    assert_eq!(&bytes[..6], b"\x93NUMPY");
    let hlen = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + hlen]).unwrap();
    assert!(header.contains("'<f4'") && header.contains("False"), "{header}");
    bytes[10 + hlen..].chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect()
}

#[test]
fn prt_sample_shader_relights_the_glb_as_prt_relight() {
    let d = tmpdir("prt_sample");
    let mesh = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/meshes/bun_zipper_res4.ply");
    let probe = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/grace_probe.hdr");
    let light = d.join("light.json");
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let o = shlight(&["project", &p(&probe), "--lmax", "2", "-o", &p(&light)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lc: Value = serde_json::from_str(&std::fs::read_to_string(&light).unwrap()).unwrap();
    let l: Vec<Vec<f64>> = lc["coefficients"].as_array().unwrap().iter().map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()).collect();
    const K: usize = 3;
    // u_light[c·K + j] = (L_c[4j], …, L_c[4j+3]), zero past the 9 coefficients.
    let u_light: Vec<[f64; 4]> = (0..3 * K).map(|cj| std::array::from_fn(|q| l.get(4 * (cj % K) + q).map_or(0.0, |row| row[cj / K]))).collect();
    for (albedo, channels) in [("0.8,0.7,0.6", 3usize), ("0.5", 1)] {
        let (prt, glb, npy) = (d.join("t.prt"), d.join("t.glb"), d.join("t.npy"));
        let o = shlight(&["prt", "bake", &p(&mesh), "--mode", "shadowed", "--samples", "16", "--lmax", "2", "--albedo", albedo, "-o", &p(&prt), "--glb", &p(&glb), "--quiet"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let o = shlight(&["prt", "relight", &p(&prt), &p(&light), "-o", &p(&npy)]);
        assert!(o.status.success(), "{}", stderr(&o));
        let want = npy_f32(&std::fs::read(&npy).unwrap());
        let bytes = std::fs::read(&glb).unwrap();
        let t: Vec<Vec<[f32; 4]>> = (0..channels * K).map(|j| glb_vec4(&bytes, &format!("_SH_T{j}"))).collect();
        let nv = t[0].len();
        assert_eq!(want.len(), 3 * nv, "relight gives RGB under an RGB light");
        let dot = |a: [f32; 4], b: [f64; 4]| (0..4).map(|q| a[q] as f64 * b[q]).sum::<f64>();
        let (mut peak, mut worst) = (0f64, 0f64);
        for v in 0..nv {
            for c in 0..3 {
                // prt_channel(_SH_T.., c): an RGB transfer reads its channel c, a grey one its only channel.
                let tc = if channels == 3 { c } else { 0 };
                let b: f64 = (0..K).map(|j| dot(t[tc * K + j][v], u_light[c * K + j])).sum();
                peak = peak.max(want[3 * v + c].abs() as f64);
                worst = worst.max((b - want[3 * v + c] as f64).abs());
            }
        }
        assert!(peak > 0.05, "peak {peak}");
        assert!(worst < 1e-5 * peak, "albedo {albedo}: sample shader vs prt relight {worst} (peak {peak})");
    }
}
