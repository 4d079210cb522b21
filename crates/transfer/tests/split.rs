//! A bake split into vertex ranges (as the distributed bake runs it) gives the bytes of the
//! whole bake, and the diffuse parts survive their byte encoding; cancellation stops a bake.
mod common;
use common::*;
use shlight_transfer::progress::{Progress, Silent};
use shlight_transfer::{assemble_prt, bake, bake_diffuse_range, bake_glossy_range, combine_diffuse, Albedo, BakeOptions, BakeStats, DiffusePart, Mode};

fn split_bake(mesh: &shlight_geometry::Mesh, o: &BakeOptions, cuts: &[usize]) -> Vec<u8> {
    let tr = tracer(mesh);
    let nv = mesh.positions.len();
    let mut bounds = vec![0];
    bounds.extend_from_slice(cuts);
    bounds.push(nv);
    // Parts go through their byte encoding, and arrive out of order.
    let mut parts: Vec<DiffusePart> = bounds
        .windows(2)
        .map(|w| DiffusePart::from_bytes(&bake_diffuse_range(mesh, tr.as_ref(), o, w[0]..w[1], &Silent).unwrap().to_bytes()).unwrap())
        .collect();
    parts.reverse();
    let (total, _) = combine_diffuse(mesh, o, parts, &Silent, &mut BakeStats::default()).unwrap();
    let mut glossy = Vec::new();
    if o.glossy {
        for w in bounds.windows(2) {
            glossy.extend(bake_glossy_range(mesh, tr.as_ref(), o, &total, w[0]..w[1], &Silent).unwrap().0);
        }
    }
    assemble_prt(mesh, o, total, glossy).unwrap().to_bytes().unwrap()
}

#[test]
fn split_bakes_are_byte_identical_to_whole_bakes() {
    let mesh = load("bun_zipper_res4.ply");
    let nv = mesh.positions.len();
    let cases = [
        BakeOptions { lmax: 3, mode: Mode::Shadowed, samples: 64, ..Default::default() },
        BakeOptions { lmax: 2, mode: Mode::Interreflected, bounces: 2, samples: 64, albedo: Albedo::Constant(vec![0.8, 0.6, 0.4]), ..Default::default() },
        BakeOptions { lmax: 2, mode: Mode::Interreflected, bounces: 1, samples: 32, glossy: true, glossy_samples: Some(48), ..Default::default() },
        BakeOptions { lmax: 4, mode: Mode::Unshadowed, ..Default::default() },
    ];
    for o in &cases {
        let whole = bake(&mesh, tracer(&mesh).as_ref(), o, &Silent).unwrap().prt.to_bytes().unwrap();
        // Cuts off the 16-vertex chunk grid, an empty range, and one vertex alone.
        let split = split_bake(&mesh, o, &[1, 37, 37, nv / 2, nv - 1]);
        assert!(whole == split, "{:?}: the split bake differs from the whole bake", o.mode);
    }
}

#[test]
fn combine_refuses_parts_that_do_not_tile_the_mesh() {
    let mesh = load("bun_zipper_res4.ply");
    let nv = mesh.positions.len();
    let o = BakeOptions { lmax: 2, mode: Mode::Interreflected, bounces: 1, samples: 16, ..Default::default() };
    let tr = tracer(&mesh);
    let a = bake_diffuse_range(&mesh, tr.as_ref(), &o, 0..10, &Silent).unwrap();
    let b = bake_diffuse_range(&mesh, tr.as_ref(), &o, 12..nv, &Silent).unwrap();
    let e = combine_diffuse(&mesh, &o, vec![a.clone(), b], &Silent, &mut BakeStats::default()).unwrap_err();
    assert!(e.to_string().contains("do not tile"), "{e}");
    let e = combine_diffuse(&mesh, &o, vec![a.clone()], &Silent, &mut BakeStats::default()).unwrap_err();
    assert!(e.to_string().contains("cover vertices 0..10"), "{e}");
    let shadowed = BakeOptions { mode: Mode::Shadowed, bounces: 0, ..o.clone() };
    let e = combine_diffuse(&mesh, &shadowed, vec![bake_diffuse_range(&mesh, tr.as_ref(), &o, 0..nv, &Silent).unwrap()], &Silent, &mut BakeStats::default()).unwrap_err();
    assert!(e.to_string().contains("mode"), "{e}");
    assert!(bake_diffuse_range(&mesh, tr.as_ref(), &o, 5..nv + 1, &Silent).is_err());
    // Every truncation of an encoded part is refused, as are flipped header bytes.
    let bytes = a.to_bytes();
    for cut in [0, 7, 8, 71, 72, bytes.len() / 2, bytes.len() - 1] {
        assert!(DiffusePart::from_bytes(&bytes[..cut]).is_err(), "cut at {cut}");
    }
    for at in [0, 16, 24, 56, 64] {
        let mut bad = bytes.clone();
        bad[at + 3] ^= 0x40;
        assert!(DiffusePart::from_bytes(&bad).is_err(), "flipped byte {}", at + 3);
    }
    assert_eq!(DiffusePart::from_bytes(&bytes).unwrap(), a);
}

struct CancelAfter(std::sync::atomic::AtomicU64);
impl Progress for CancelAfter {
    fn stage(&self, _: &str, _: u64, _: &str) {}
    fn advance(&self, n: u64) {
        self.0.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
    }
    fn finish_stage(&self) {}
    fn cancelled(&self) -> bool {
        self.0.load(std::sync::atomic::Ordering::Relaxed) > 1000
    }
}

#[test]
fn a_cancelled_bake_returns_interrupted() {
    let mesh = load("bun_zipper_res4.ply");
    let o = BakeOptions { lmax: 2, mode: Mode::Shadowed, samples: 64, ..Default::default() };
    let e = bake(&mesh, tracer(&mesh).as_ref(), &o, &CancelAfter(0.into())).unwrap_err();
    assert!(e.is_interrupted(), "{e}");
}
