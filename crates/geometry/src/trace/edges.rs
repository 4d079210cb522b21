//! Edge and vertex ties: a ray through a shared edge or vertex (or within rounding of one) is
//! accepted by the watertight tests of several triangles there, and a backend reports the one its
//! traversal meets first, which differs between Embree's single-ray and packet kernels (1 ray in
//! 4.6 M of the full bunny's bake, more for rays aimed at vertices). The Embree backend settles
//! every hit within [`NEAR_EDGE`] (barycentric) of an edge by one rule, so that every trace mode
//! reports the same hit: among the triangles around the hit triangle's three corners that
//! shlight's watertight test ([`ShearedRay::intersect`]) accepts for the ray, the nearest (the
//! lowest index among equal `t`), with that test's `t`, `u`, `v`.
//!
//! The rule does not depend on which triangle the backend reported: the triangle it picks contains
//! the hit point, which lies next to an edge or vertex that both candidates' corner fans share
//! (a candidate nearer than the true closest hit would have been the backend's closest hit).
//! Triangles meet at a point when their corners have bit-identical positions (−0 = +0), so an
//! unwelded mesh's seams count as shared too.
use super::tri::ShearedRay;
use super::{Hit, Ray};
use rayon::prelude::*;

/// Triangles incident to each distinct corner position.
#[derive(Clone, Debug, Default)]
pub(crate) struct Incidence {
    /// Per mesh vertex: its position's id.
    position_of: Vec<u32>,
    /// Position p's triangles are `triangles[starts[p]..starts[p+1]]`, ascending.
    starts: Vec<u32>,
    triangles: Vec<u32>,
}

/// A position as a sort key: its bits, with −0 and +0 the same point.
fn key(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| if c == 0.0 { 0 } else { c.to_bits() })
}

impl Incidence {
    /// Cost: two parallel sorts, of the vertices by position and of 3 (position, triangle) pairs
    /// per triangle.
    pub(crate) fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Incidence {
        let mut order: Vec<u32> = (0..positions.len() as u32).collect();
        order.par_sort_unstable_by_key(|&i| key(positions[i as usize]));
        let mut position_of = vec![0u32; positions.len()];
        let mut id = 0u32;
        for (k, &i) in order.iter().enumerate() {
            if k > 0 && key(positions[i as usize]) != key(positions[order[k - 1] as usize]) {
                id += 1;
            }
            position_of[i as usize] = id;
        }
        let count = if positions.is_empty() { 0 } else { id as usize + 1 };
        let mut pairs: Vec<(u32, u32)> = triangles
            .par_iter()
            .enumerate()
            .flat_map_iter(|(t, tri)| {
                let mut ps = tri.map(|i| position_of[i as usize]);
                ps.sort_unstable();
                // A corner position repeated within a triangle (degenerate) is listed once.
                let n = if ps[0] == ps[1] { if ps[1] == ps[2] { 1 } else { 2 } } else if ps[1] == ps[2] { 2 } else { 3 };
                let uniq = if ps[0] == ps[1] { [ps[0], ps[2], ps[2]] } else { ps };
                (0..n).map(move |k| (uniq[k], t as u32))
            })
            .collect();
        pairs.par_sort_unstable();
        let mut starts = vec![0u32; count + 1];
        for &(p, _) in &pairs {
            starts[p as usize + 1] += 1;
        }
        for p in 0..count {
            starts[p + 1] += starts[p];
        }
        Incidence { position_of, starts, triangles: pairs.into_iter().map(|(_, t)| t).collect() }
    }

    fn around(&self, vertex: u32) -> &[u32] {
        let p = self.position_of[vertex as usize] as usize;
        &self.triangles[self.starts[p] as usize..self.starts[p + 1] as usize]
    }

    /// The settled hit (see the module docs) of a hit on triangle `tri`, or None when the
    /// watertight test accepts none of the candidates.
    pub(crate) fn settle(&self, ray: &Ray, tri: &[u32; 3], corners: &[[[f32; 4]; 3]]) -> Option<Hit> {
        let sheared = ShearedRay::new(ray.origin, ray.dir);
        let mut candidates: Vec<u32> = tri.iter().flat_map(|&v| self.around(v).iter().copied()).collect();
        candidates.sort_unstable();
        candidates.dedup();
        // The nearest accepted candidate, the lowest index among equal t (candidates ascend).
        candidates.into_iter().fold(None, |best: Option<Hit>, t| {
            let [a, b, c] = &corners[t as usize];
            match sheared.intersect(a, b, c, ray.tmin, ray.tmax) {
                Some((tt, u, v)) if best.is_none_or(|h| tt < h.t) => Some(Hit { triangle: t, u, v, t: tt }),
                _ => best,
            }
        })
    }
}

/// Barycentric distance from an edge below which a hit is settled by the rule: the largest
/// disagreement between two watertight tests' barycentrics at a grazing hit is ~1e-6 (the
/// agreement tests), so 1e-4 is far outside rounding while touching 1 hit in ~2000.
pub(crate) const NEAR_EDGE: f32 = 1e-4;
