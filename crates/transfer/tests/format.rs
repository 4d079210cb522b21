//! The documented `.prt` byte layout, decoding errors, and the transfer GLB.
mod common;
use common::*;
use shlight_geometry::shapes;
use shlight_transfer::export::{check_mesh, npy_f32, transfer_glb};
use shlight_transfer::format::{Fnv1a, PrtFile, PrtHeader, HEADER_BYTES};
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, mesh_hash, BakeOptions, Mode};

fn u32_at(b: &[u8], o: usize) -> u32 {
    u32::from_le_bytes(b[o..o + 4].try_into().unwrap())
}
fn u64_at(b: &[u8], o: usize) -> u64 {
    u64::from_le_bytes(b[o..o + 8].try_into().unwrap())
}
fn f32_at(b: &[u8], o: usize) -> f32 {
    f32::from_le_bytes(b[o..o + 4].try_into().unwrap())
}

fn sample_file() -> PrtFile {
    let header = PrtHeader {
        lmax: 1,
        mode: Mode::Interreflected,
        bounces: 3,
        vertices: 2,
        triangles: 7,
        channels: 3,
        samples: 1024,
        glossy_channels: 1,
        glossy_samples: 256,
        seed: 0x0123_4567_89ab_cdef,
        mesh_hash: 0xfeed_beef_dead_c0de,
        sampler: 0,
        flags: 5,
        ray_offset: 0.25,
        albedo: [0.5, 0.75, 1.0],
    };
    let diffuse = (0..2 * 3 * 4).map(|i| i as f32 * 0.5).collect();
    let normals = vec![0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
    let glossy = (0..2 * 16).map(|i| -(i as f32)).collect();
    PrtFile { header, diffuse, normals, glossy }
}

#[test]
fn byte_layout_is_as_documented() {
    let f = sample_file();
    let b = f.to_bytes().unwrap();
    assert_eq!(b.len(), 128 + 4 * (24 + 6 + 32));
    assert_eq!(&b[0..8], b"SHLTPRT\0");
    assert_eq!(u32_at(&b, 8), 1, "version");
    assert_eq!(u32_at(&b, 12), 128, "header bytes");
    assert_eq!(u32_at(&b, 16), 1, "lmax");
    assert_eq!(u32_at(&b, 20), 4, "n_coeffs");
    assert_eq!(u32_at(&b, 24), 2, "mode interreflected");
    assert_eq!(u32_at(&b, 28), 3, "bounces");
    assert_eq!(u32_at(&b, 32), 2, "vertices");
    assert_eq!(u32_at(&b, 36), 7, "triangles");
    assert_eq!(u32_at(&b, 40), 3, "channels");
    assert_eq!(u32_at(&b, 44), 1024, "samples");
    assert_eq!(u32_at(&b, 48), 1, "glossy channels");
    assert_eq!(u32_at(&b, 52), 256, "glossy samples");
    assert_eq!(u64_at(&b, 56), 0x0123_4567_89ab_cdef, "seed");
    assert_eq!(u64_at(&b, 64), 0xfeed_beef_dead_c0de, "mesh hash");
    assert_eq!(u32_at(&b, 72), 0, "sampler");
    assert_eq!(u32_at(&b, 76), 5, "flags");
    assert_eq!(f32_at(&b, 80), 0.25, "ray offset");
    assert_eq!([f32_at(&b, 84), f32_at(&b, 88), f32_at(&b, 92)], [0.5, 0.75, 1.0]);
    assert!(b[96..120].iter().all(|x| *x == 0), "reserved");
    let mut h = Fnv1a::default();
    h.update(&b[128..]);
    assert_eq!(u64_at(&b, 120), h.0, "payload hash");
    // Payload: diffuse [v][c][i], then normals [v][3], then glossy [v][gc][i][j].
    assert_eq!(f32_at(&b, 128 + 4 * (4 + 2)), f.transfer(0, 1)[2]); // vertex 0, channel 1, coeff 2
    assert_eq!(f32_at(&b, 128 + 4 * (12 + 4 + 1)), f.transfer(1, 1)[1]);
    let nrm = 128 + 4 * 24;
    assert_eq!([f32_at(&b, nrm + 12), f32_at(&b, nrm + 16), f32_at(&b, nrm + 20)], [0.0, 0.0, -1.0]);
    let gl = nrm + 4 * 6;
    assert_eq!(f32_at(&b, gl + 4 * (16 + 2 * 4 + 3)), f.glossy_matrix(1, 0)[2 * 4 + 3]); // v 1, row 2, col 3
    // Round trip.
    assert_eq!(PrtFile::from_bytes(&b).unwrap(), f);
}

#[test]
fn decoding_errors_say_what_is_wrong() {
    let b = sample_file().to_bytes().unwrap();
    let err = |bytes: &[u8]| PrtFile::from_bytes(bytes).unwrap_err().to_string();
    assert!(err(&b[..100]).contains("shorter than the 128-byte"));
    assert!(err(&b[..b.len() - 4]).contains("truncated"));
    let mut x = b.clone();
    x[0] = b'X';
    assert!(err(&x).contains("bad magic"));
    let mut x = b.clone();
    x[8] = 9;
    assert!(err(&x).contains("version 9"));
    let mut x = b.clone();
    x[HEADER_BYTES + 5] ^= 0x40;
    assert!(err(&x).contains("corrupt"));
    let mut x = b.clone();
    x[16] = 200;
    assert!(err(&x).contains("lmax 200"));
    let mut x = b.clone();
    x[24] = 7;
    assert!(err(&x).contains("mode code 7"));
}

#[test]
fn mesh_hash_is_fnv1a_of_positions_then_triangles() {
    let pos = [[1.0f32, 2.0, 3.0]];
    let tri = [[0u32, 0, 0]];
    let mut bytes = Vec::new();
    for c in pos[0] {
        bytes.extend_from_slice(&c.to_le_bytes());
    }
    for i in tri[0] {
        bytes.extend_from_slice(&i.to_le_bytes());
    }
    // FNV-1a 64 written out independently.
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h = (h ^ b as u64).wrapping_mul(0x100000001b3);
    }
    assert_eq!(mesh_hash(&pos, &tri), h);
    assert_eq!(mesh_hash(&[], &[]), 0xcbf29ce484222325);
}

#[test]
fn transfer_glb_carries_the_documented_attributes() {
    let mesh = load("bun_zipper_res4.ply");
    let tr = tracer(&mesh);
    let o = BakeOptions { lmax: 4, mode: Mode::Unshadowed, albedo: shlight_transfer::Albedo::Constant(vec![0.2, 0.4, 0.6]), ..Default::default() };
    let prt = bake(&mesh, tr.as_ref(), &o, &Silent).unwrap().prt;
    let glb = transfer_glb(&mesh, &prt, None).unwrap();
    assert_eq!(&glb[0..4], b"glTF");
    let jlen = u32_at(&glb, 12) as usize;
    let doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + jlen]).unwrap();
    let bin = &glb[20 + jlen + 8..];
    let prim = &doc["meshes"][0]["primitives"][0];
    let attrs = prim["attributes"].as_object().unwrap();
    // 25 coefficients → 7 vec4 per channel, 3 channels → _SH_T0.._SH_T20.
    for j in 0..21 {
        assert!(attrs.contains_key(&format!("_SH_T{j}")), "missing _SH_T{j}");
    }
    assert!(!attrs.contains_key("_SH_T21"));
    assert_eq!(prim["extras"]["shlight_prt"]["vec4_per_channel"], 7);
    let read = |name: &str, v: usize, q: usize| {
        let acc = &doc["accessors"][attrs[name].as_u64().unwrap() as usize];
        assert_eq!(acc["type"], "VEC4");
        let view = &doc["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
        let off = view["byteOffset"].as_u64().unwrap() as usize;
        f32_at(bin, off + 4 * (4 * v + q))
    };
    for v in [0, 100, 452] {
        for c in 0..3 {
            for i in 0..25 {
                assert_eq!(read(&format!("_SH_T{}", c * 7 + i / 4), v, i % 4), prt.transfer(v, c)[i]);
            }
            assert_eq!(read(&format!("_SH_T{}", c * 7 + 6), v, 1), 0.0, "padding");
        }
    }
    // POSITION and the indices are the mesh's. (The geometry crate's glTF loader, built without
    // the gltf crate's `extras` feature, rejects `_`-prefixed attribute names, so it is not used
    // here.)
    let view_of = |acc: usize| {
        let a = &doc["accessors"][acc];
        let v = &doc["bufferViews"][a["bufferView"].as_u64().unwrap() as usize];
        (v["byteOffset"].as_u64().unwrap() as usize, a["count"].as_u64().unwrap() as usize)
    };
    let (off, count) = view_of(attrs["POSITION"].as_u64().unwrap() as usize);
    assert_eq!(count, mesh.positions.len());
    for (v, p) in mesh.positions.iter().enumerate() {
        for k in 0..3 {
            assert_eq!(f32_at(bin, off + 4 * (3 * v + k)), p[k]);
        }
    }
    let (off, count) = view_of(prim["indices"].as_u64().unwrap() as usize);
    assert_eq!(count, 3 * mesh.triangles.len());
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            assert_eq!(u32_at(bin, off + 4 * (3 * t + k)), tri[k]);
        }
    }
    assert_eq!(u32_at(&glb, 8) as usize, glb.len());
    // The wrong mesh is refused.
    let other = shapes::icosphere([0.0; 3], 1.0, 1);
    assert!(transfer_glb(&other, &prt, None).unwrap_err().to_string().contains("vertices"));
    let mut moved = mesh.clone();
    moved.positions[3][0] += 1e-3;
    assert!(check_mesh(&moved, &prt.header).unwrap_err().to_string().contains("hash"));
}

#[test]
fn npy_header_is_valid() {
    let b = npy_f32(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], &[3, 2]);
    assert_eq!(&b[0..8], b"\x93NUMPY\x01\x00");
    let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
    assert_eq!((10 + hl) % 64, 0);
    let h = std::str::from_utf8(&b[10..10 + hl]).unwrap();
    assert!(h.starts_with("{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }"));
    assert!(h.ends_with('\n'));
    assert_eq!(f32_at(&b, 10 + hl + 4 * 5), 6.0);
}
