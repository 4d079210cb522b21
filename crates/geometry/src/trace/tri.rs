//! Watertight ray–triangle intersection (Woop, Benthin, Wald: "Watertight Ray/Triangle
//! Intersection", JCGT 2(1), 2013) for the obvhs backend.
//!
//! The ray is sheared so that it runs along +z from the origin; each triangle is projected into
//! that frame and tested with three 2D edge functions. An edge shared by two triangles gets the
//! same edge function in both, up to an exact sign flip (the operands are the same projected
//! vertices, and f32 subtraction is antisymmetric), and edges count as inside: a ray through a
//! shared edge or vertex hits at least one of the triangles, never neither. Edge functions that
//! come out exactly zero are recomputed in f64, as the paper prescribes. Embree's robust mode
//! (which the Embree backend uses) is watertight in the same sense. The Embree backend takes its
//! hits' barycentrics from [`ShearedRay::barycentrics`] too.

/// A ray prepared for the watertight test.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShearedRay {
    pub org: [f32; 4],
    kx: usize,
    ky: usize,
    kz: usize,
    sx: f32,
    sy: f32,
    sz: f32,
}

impl ShearedRay {
    pub fn new(org: [f32; 3], dir: [f32; 3]) -> ShearedRay {
        let a = dir.map(f32::abs);
        let kz = if a[0] > a[1] { if a[0] > a[2] { 0 } else { 2 } } else if a[1] > a[2] { 1 } else { 2 };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        // Keep the winding: swap when looking down −z.
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        ShearedRay {
            org: [org[0], org[1], org[2], 0.0],
            kx,
            ky,
            kz,
            sx: dir[kx] / dir[kz],
            sy: dir[ky] / dir[kz],
            sz: 1.0 / dir[kz],
        }
    }

    /// `(t, u, v)` when the ray meets triangle (a, b, c) with `tmin < t ≤ tmax`; `u`, `v` are the
    /// barycentric weights of `b` and `c`. Two-sided.
    #[inline(always)]
    pub fn intersect(&self, a: &[f32; 4], b: &[f32; 4], c: &[f32; 4], tmin: f32, tmax: f32) -> Option<(f32, f32, f32)> {
        let (u, v, w, az, bz, cz) = self.edge_functions(a, b, c);
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let det = u + v + w;
        if det == 0.0 {
            return None;
        }
        let t = u * (self.sz * az) + v * (self.sz * bz) + w * (self.sz * cz);
        // t/det in (tmin, tmax], without dividing: flip both to det's sign.
        let sign = det.to_bits() & 0x8000_0000;
        let ts = f32::from_bits(t.to_bits() ^ sign);
        let ds = f32::from_bits(det.to_bits() ^ sign);
        if !(ts > tmin * ds && ts <= tmax * ds) {
            return None;
        }
        let inv = 1.0 / det;
        Some((t * inv, v * inv, w * inv))
    }

    /// The barycentric weights `(u, v)` of `b` and `c` at the point where the ray's line meets the
    /// plane of triangle (a, b, c), exactly as [`ShearedRay::intersect`] reports them for a hit,
    /// with no inside or distance test; each clamped to [0, 1] (a hit that another watertight test
    /// placed on an edge may come out a rounding error outside). None when the ray is parallel to
    /// the plane. The Embree backend reports these for its hits, so that its barycentrics are
    /// one function of (ray, triangle) in every trace mode (Embree's packet kernels round `u`, `v`
    /// differently from its single-ray kernel in the last bit).
    #[inline(always)]
    pub fn barycentrics(&self, a: &[f32; 4], b: &[f32; 4], c: &[f32; 4]) -> Option<(f32, f32)> {
        let (u, v, w, _, _, _) = self.edge_functions(a, b, c);
        let det = u + v + w;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = 1.0 / det;
        Some(((v * inv).clamp(0.0, 1.0), (w * inv).clamp(0.0, 1.0)))
    }

    /// The three edge functions (u, v, w) of the sheared, projected triangle, and its corners'
    /// depths along the ray axis before scaling.
    #[inline(always)]
    fn edge_functions(&self, a: &[f32; 4], b: &[f32; 4], c: &[f32; 4]) -> (f32, f32, f32, f32, f32, f32) {
        let (kx, ky, kz) = (self.kx & 3, self.ky & 3, self.kz & 3);
        let o = &self.org;
        let (ax, ay, az) = (a[kx] - o[kx], a[ky] - o[ky], a[kz] - o[kz]);
        let (bx, by, bz) = (b[kx] - o[kx], b[ky] - o[ky], b[kz] - o[kz]);
        let (cx, cy, cz) = (c[kx] - o[kx], c[ky] - o[ky], c[kz] - o[kz]);
        let (ax, ay) = (ax - self.sx * az, ay - self.sy * az);
        let (bx, by) = (bx - self.sx * bz, by - self.sy * bz);
        let (cx, cy) = (cx - self.sx * cz, cy - self.sy * cz);
        let mut u = cx * by - cy * bx;
        let mut v = ax * cy - ay * cx;
        let mut w = bx * ay - by * ax;
        if u == 0.0 || v == 0.0 || w == 0.0 {
            let f = |p: f32, q: f32, r: f32, s: f32| (p as f64 * q as f64 - r as f64 * s as f64) as f32;
            u = f(cx, by, cy, bx);
            v = f(ax, cy, ay, cx);
            w = f(bx, ay, by, ax);
        }
        (u, v, w, az, bz, cz)
    }
}
