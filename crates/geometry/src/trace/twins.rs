//! Coincident triangles ("twins"): triangles with the same three corner points, in any order and
//! either winding. Scanned meshes have them (the zippered Stanford bunny at res2 has 87 such
//! faces, res4 40; most are the same face twice with opposite windings). Twins are one surface at
//! one depth, so which of them a closest-hit query meets first is decided by rounding in t (the
//! two intersections are computed from the corners in different orders) and by the backend's
//! traversal order, neither of which the two backends share. With opposite windings one twin is
//! a front face and the other a back face, and a bake reflects light from front faces only, so
//! that coin toss moved whole rays' worth of transfer (up to 28 % of max |T| at one vertex of the
//! res2 bunny; docs/conventions.md, "Ray backends").
//!
//! The rule both backends follow, applied after the backend's own closest hit: a hit on a twin is
//! reported on the twin that faces the ray (`n_g·dir < 0`, `n_g` computed exactly as
//! [`crate::Mesh::geometric_normal`], so the bake's front/back test agrees with this choice bit for
//! bit), the lowest triangle index among several; when none faces the ray, the lowest index. The
//! barycentrics are carried over corner by corner (the same point, the same weight of each corner
//! position), and t is kept; then the barycentrics of every hit on a twin are recomputed on the
//! reported triangle by the watertight formula ([`ShearedRay::barycentrics`]), a function of the
//! ray and that triangle only.
use super::tri::ShearedRay;
use super::{Hit, Ray};
use crate::mesh::{cross, sub};
use rayon::prelude::*;

/// A position as a hash key: its bits, with −0 and +0 the same point.
fn key(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| if c == 0.0 { 0 } else { c.to_bits() })
}

/// The unit geometric normal `(p1−p0)×(p2−p0)/|…|`, computed as [`crate::Mesh::geometric_normal`]
/// computes it (f64 cross product of f64 differences, normalized in f64, rounded to f32).
pub(crate) fn unit_geometric_normal([a, b, c]: [[f32; 3]; 3]) -> [f32; 3] {
    let n = cross(sub(b, a), sub(c, a));
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    [(n[0] / l) as f32, (n[1] / l) as f32, (n[2] / l) as f32]
}

/// Whether a ray along `dir` meets the front of a triangle with unit normal `n`: `n·dir < 0`,
/// summed in f32 in the order the bake sums it (crates/transfer/src/bake.rs, `dot3`).
#[inline]
fn faces(n: [f32; 3], dir: [f32; 3]) -> bool {
    n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2] < 0.0
}

#[derive(Clone, Debug)]
struct Member {
    triangle: u32,
    /// The corner position keys in the triangle's own order.
    corners: [[u32; 3]; 3],
    normal: [f32; 3],
    /// The corner points in the triangle's own order (padded to 4 floats), for the barycentrics.
    points: [[f32; 4]; 3],
}

/// The twin groups of one mesh.
#[derive(Clone, Debug, Default)]
pub(crate) struct Twins {
    /// Per triangle: the index of its group, or `NONE`. Empty when there are no twins.
    group_of: Vec<u32>,
    /// Group g is `members[starts[g]..starts[g+1]]`, in ascending triangle order.
    starts: Vec<u32>,
    members: Vec<Member>,
}

const NONE: u32 = u32::MAX;

impl Twins {
    /// Find the twin groups. Triangles with two corners at one point (zero area, never hit) are
    /// left out. Cost: one 64-bit hash per triangle and a parallel sort of (hash, index) pairs.
    pub(crate) fn find(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Twins {
        let corners = |t: usize| triangles[t].map(|i| key(positions[i as usize]));
        let sorted_key = |t: usize| {
            let mut k = corners(t);
            k.sort_unstable();
            (k[0] != k[1] && k[1] != k[2]).then_some(k)
        };
        // FNV-1a over the sorted corner keys.
        let hash = |k: &[[u32; 3]; 3]| {
            k.iter().flatten().fold(0xcbf2_9ce4_8422_2325u64, |h, &w| (h ^ w as u64).wrapping_mul(0x0000_0100_0000_01b3))
        };
        let mut by_hash: Vec<(u64, u32)> =
            (0..triangles.len()).into_par_iter().filter_map(|t| sorted_key(t).map(|k| (hash(&k), t as u32))).collect();
        by_hash.par_sort_unstable();
        let mut out = Twins::default();
        let mut i = 0;
        while i < by_hash.len() {
            let mut j = i + 1;
            while j < by_hash.len() && by_hash[j].0 == by_hash[i].0 {
                j += 1;
            }
            if j - i >= 2 {
                // Equal hashes: group by the exact key (a hash collision gives separate groups).
                let mut run: Vec<([[u32; 3]; 3], u32)> =
                    by_hash[i..j].iter().map(|&(_, t)| (sorted_key(t as usize).expect("kept above"), t)).collect();
                run.sort_unstable();
                let mut a = 0;
                while a < run.len() {
                    let mut b = a + 1;
                    while b < run.len() && run[b].0 == run[a].0 {
                        b += 1;
                    }
                    if b - a >= 2 {
                        if out.group_of.is_empty() {
                            out.group_of = vec![NONE; triangles.len()];
                            out.starts.push(0);
                        }
                        let g = (out.starts.len() - 1) as u32;
                        for &(_, t) in &run[a..b] {
                            out.group_of[t as usize] = g;
                            let p = triangles[t as usize].map(|i| positions[i as usize]);
                            let points = p.map(|q| [q[0], q[1], q[2], 0.0]);
                            out.members.push(Member { triangle: t, corners: corners(t as usize), normal: unit_geometric_normal(p), points });
                        }
                        out.starts.push(out.members.len() as u32);
                    }
                    a = b;
                }
            }
            i = j;
        }
        out
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// The hit on the twin the rule picks (see the module docs); other hits pass unchanged.
    #[inline]
    pub(crate) fn resolve(&self, h: Hit, dir: [f32; 3]) -> Hit {
        let g = match self.group_of.get(h.triangle as usize) {
            Some(&g) if g != NONE => g as usize,
            _ => return h,
        };
        let group = &self.members[self.starts[g] as usize..self.starts[g + 1] as usize];
        let pick = group.iter().find(|m| faces(m.normal, dir)).unwrap_or(&group[0]);
        if pick.triangle == h.triangle {
            return h;
        }
        let from = group.iter().find(|m| m.triangle == h.triangle).expect("the hit triangle is in its own group");
        // Weight of each corner position of the hit triangle, then read in the pick's order.
        let w = [1.0 - h.u - h.v, h.u, h.v];
        let weight = |c: &[u32; 3]| w[from.corners.iter().position(|x| x == c).expect("twins share their corner points")];
        Hit { triangle: pick.triangle, u: weight(&pick.corners[1]), v: weight(&pick.corners[2]), t: h.t }
    }

    /// A hit on a twin with its barycentrics recomputed on the triangle it reports by the
    /// watertight formula ([`ShearedRay::barycentrics`]), so that they depend on the ray and the
    /// reported triangle only, not on which twin the backend met (carried over corner by corner,
    /// `1 − u − v` rounds differently); other hits pass unchanged.
    #[inline]
    fn canonical(&self, h: Hit, r: &Ray) -> Hit {
        match self.group_of.get(h.triangle as usize) {
            Some(&g) if g != NONE => {
                let group = &self.members[self.starts[g as usize] as usize..self.starts[g as usize + 1] as usize];
                let m = group.iter().find(|m| m.triangle == h.triangle).expect("the hit triangle is in its own group");
                let [a, b, c] = &m.points;
                let (u, v) = ShearedRay::new(r.origin, r.dir).barycentrics(a, b, c).unwrap_or((h.u, h.v));
                Hit { u, v, ..h }
            }
            _ => h,
        }
    }

    /// [`Twins::resolve`] over a batch of closest hits, then [`Twins::canonical`].
    pub(crate) fn resolve_all(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        for (r, o) in rays.iter().zip(out.iter_mut()) {
            if let Some(h) = o {
                *h = self.canonical(self.resolve(*h, r.dir), r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{LoadOptions, Mesh};

    fn load(name: &str) -> Mesh {
        let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data/meshes").join(name);
        Mesh::load(&p, &LoadOptions::default()).unwrap()
    }

    #[test]
    fn the_normal_is_the_meshs_geometric_normal_bit_for_bit() {
        let m = load("bun_zipper_res2.ply");
        for t in 0..m.triangles.len() {
            assert_eq!(unit_geometric_normal(m.corners(t)).map(f32::to_bits), m.geometric_normal(t).map(f32::to_bits), "triangle {t}");
        }
    }

    #[test]
    fn groups_are_the_triangles_with_the_same_corner_points() {
        // 0: a triangle; 1: reversed; 2: rotated; 3: the same points on other vertices (including
        // −0 for +0); 4: shares two corners only; 5: degenerate (two corners at one point).
        let p = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.0, 0.0, -0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let t = vec![[0, 1, 2], [0, 2, 1], [1, 2, 0], [3, 4, 5], [0, 1, 6], [0, 3, 1]];
        let tw = Twins::find(&p, &t);
        assert_eq!(tw.members.iter().map(|m| m.triangle).collect::<Vec<_>>(), vec![0, 1, 2, 3]);
        assert_eq!(tw.starts, vec![0, 4]);
        assert_eq!(tw.group_of, vec![0, 0, 0, 0, NONE, NONE]);
        // From +z (looking down, dir −z) the triangles wound counter-clockwise seen from +z face
        // the ray: 0, 2, 3; the rule names 0. From −z: only 1.
        let h = Hit { triangle: 1, u: 0.25, v: 0.5, t: 2.0 };
        // Triangle 1 = (p0, p2, p1): weights p0 0.25, p2 0.25, p1 0.5.
        let down = tw.resolve(h, [0.0, 0.0, -1.0]);
        assert_eq!((down.triangle, down.u, down.v, down.t), (0, 0.5, 0.25, 2.0));
        let up = tw.resolve(h, [0.0, 0.0, 1.0]);
        assert_eq!(up, h);
        let h3 = Hit { triangle: 3, u: 0.125, v: 0.5, t: 1.0 };
        assert_eq!(tw.resolve(h3, [0.0, 0.0, 1.0]), Hit { triangle: 1, u: 0.5, v: 0.125, t: 1.0 });
        // Not a twin: unchanged.
        let h4 = Hit { triangle: 4, u: 0.1, v: 0.2, t: 3.0 };
        assert_eq!(tw.resolve(h4, [0.0, 1.0, 0.0]), h4);
        // No twins at all: nothing is allocated.
        assert!(Twins::find(&p, &t[4..5]).group_of.is_empty());
    }

    #[test]
    fn the_res2_bunny_has_its_duplicated_faces_as_twins() {
        let m = load("bun_zipper_res2.ply");
        let tw = Twins::find(&m.positions, &m.triangles);
        // Every repeat RepairReport counts is one member beyond the first of its group.
        assert_eq!(tw.members.len() - (tw.starts.len() - 1), m.repairs.duplicate_triangles);
    }
}
