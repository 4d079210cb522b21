//! The indexed triangle mesh, its repairs, normals and welding.
use crate::error::GeometryError;
use serde::Serialize;
use std::collections::hash_map::Entry;
use std::collections::{HashMap, HashSet};

/// Where the per-vertex normals came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum NormalSource {
    /// Read from the file (normalized unless already unit to 1e-6, which are kept bit for bit; any
    /// zero or non-finite ones were replaced by angle-weighted normals and counted in
    /// [`RepairReport::normals_recomputed`]).
    File,
    /// Computed: the angle-weighted average of the unit normals of the faces around each vertex.
    AngleWeighted,
}

impl NormalSource {
    pub fn as_str(self) -> &'static str {
        match self {
            NormalSource::File => "file",
            NormalSource::AngleWeighted => "angle-weighted",
        }
    }
}

/// What loading changed or skipped. Every count is zero for a clean file.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct RepairReport {
    /// Triangles dropped because two corners share an index or the three positions span no area
    /// (exactly collinear; computed in f64).
    pub degenerate_triangles: usize,
    /// Vertices whose position had a NaN or infinite coordinate. They keep their place (so indices
    /// still line up with the file) with the position set to (0,0,0); triangles using them are dropped.
    pub nan_vertices: usize,
    /// Triangles dropped because they used a NaN vertex.
    pub nan_triangles: usize,
    /// File normals that were zero or non-finite (or missing for some vertices) and were replaced by
    /// angle-weighted ones.
    pub normals_recomputed: usize,
    /// Polygons with more than three corners, split into triangle fans.
    pub polygons_triangulated: usize,
    /// Extra vertices appended after the file's own because one position was used with several
    /// normals or materials (OBJ) — the file's vertices keep their indices.
    pub vertices_split: usize,
    /// Vertices removed by welding (`--weld`).
    pub vertices_welded: usize,
    /// Triangles that repeat another triangle's three vertices (in any order). Kept, so the face
    /// count matches the file, but reported: they are coincident surfaces (the Stanford res4
    /// Dragon and Buddha have hundreds), where which of the two a ray reports is arbitrary.
    pub duplicate_triangles: usize,
    /// Vertices no triangle uses (kept; their normal is (0,0,1)).
    pub unreferenced_vertices: usize,
    /// Anything else worth knowing: ignored lines, points or textures, missing material libraries.
    pub notes: Vec<String>,
}

/// Vertices at bit-identical positions (see [`Mesh::shared_positions`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct SharedPositions {
    /// Vertices whose position some other vertex has too (every member of each group).
    pub vertices: usize,
    /// Distinct positions held by more than one vertex.
    pub positions: usize,
    /// Vertices, beyond the first at their position, whose normal differs from that first one's.
    pub split_normals: usize,
}

impl RepairReport {
    /// True when nothing was dropped, replaced or split.
    pub fn is_clean(&self) -> bool {
        self.degenerate_triangles == 0
            && self.nan_vertices == 0
            && self.nan_triangles == 0
            && self.normals_recomputed == 0
            && self.vertices_split == 0
    }
}

/// The most triangles one mesh may have, and the most vertices: 2²⁷ = 134,217,728. That is almost
/// five times the largest scanned models in common use (the Stanford Lucy has 28 million
/// triangles), and at that size the mesh alone takes 1.6 GB of indices and 2.4 GB of positions
/// and normals, before any BVH or transfer vectors; a claim beyond it is a corrupt or hostile
/// file. Every reader checks its counts against it before allocating for them (glTF: the triangles
/// of every node instance, before expanding the scene); indices stay far inside `u32`.
pub const MAX_TRIANGLES: usize = 1 << 27;

/// `Err` naming the count when `vertices` or `triangles` is above [`MAX_TRIANGLES`].
pub(crate) fn check_mesh_size(vertices: u64, triangles: u64) -> Result<(), GeometryError> {
    for (n, what) in [(vertices, "vertices"), (triangles, "triangles")] {
        if n > MAX_TRIANGLES as u64 {
            return Err(GeometryError::new(format!(
                "{n} {what} is more than the limit of {MAX_TRIANGLES} (MAX_TRIANGLES) a mesh may have"
            )));
        }
    }
    Ok(())
}

/// Axis-aligned bounds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bounds {
    pub min: [f32; 3],
    pub max: [f32; 3],
}

/// Secondary-ray origins are offset by `OFFSET_FACTOR` times [`Bounds::scale`] (see
/// [`crate::offset_origin`]). f32 has 2⁻²³ ≈ 1.2e-7 relative precision, so 1e-5 leaves about two
/// orders of magnitude over the rounding error of a surface point, and is below any feature of a
/// model larger than 1e-5 of its size.
pub const OFFSET_FACTOR: f32 = 1e-5;

impl Bounds {
    pub fn diagonal(&self) -> f32 {
        let d: f32 = (0..3).map(|k| (self.max[k] - self.min[k]).powi(2)).sum();
        d.sqrt()
    }
    /// The length that ray offsets scale with: the larger of the diagonal and the largest absolute
    /// coordinate of the box (a model far from the origin has coarser f32 spacing than its size suggests).
    pub fn scale(&self) -> f32 {
        let far = (0..3).map(|k| self.min[k].abs().max(self.max[k].abs())).fold(0.0f32, f32::max);
        self.diagonal().max(far)
    }
    /// `OFFSET_FACTOR * scale()`: the default offset for [`crate::offset_origin`].
    pub fn ray_offset(&self) -> f32 {
        OFFSET_FACTOR * self.scale()
    }
}

/// One indexed triangle mesh.
///
/// Invariants after loading: every index is in range, no triangle is degenerate or uses a NaN
/// vertex, every position is finite, every normal is unit length, `albedo` (when present) has one
/// entry per vertex, and there is at least one triangle. Triangles wind counter-clockwise seen from
/// the front: the geometric normal is `(p1-p0)×(p2-p0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// Per-vertex linear albedo in the file's own values (no sRGB decoding), or None.
    pub albedo: Option<Vec<[f32; 3]>>,
    pub triangles: Vec<[u32; 3]>,
    pub normal_source: NormalSource,
    pub repairs: RepairReport,
}

impl RawMesh {
    /// Add one face given by its corner indices (already checked in range): fewer than three
    /// corners is counted as degenerate and dropped; more are fan-triangulated and counted.
    pub fn push_polygon<I: Copy>(&mut self, corners: &[I], index: impl Fn(I) -> u32) {
        if corners.len() < 3 {
            self.repairs.degenerate_triangles += 1;
            return;
        }
        if corners.len() > 3 {
            self.repairs.polygons_triangulated += 1;
        }
        let first = index(corners[0]);
        for k in 1..corners.len() - 1 {
            self.triangles.push([first, index(corners[k]), index(corners[k + 1])]);
        }
    }
}

/// What a loader hands to [`finish`]: positions, optional per-vertex normals (NaN marks a vertex
/// whose normal is missing), optional albedo, and triangles (already triangulated).
#[derive(Default)]
pub(crate) struct RawMesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Option<Vec<[f32; 3]>>,
    pub albedo: Option<Vec<[f32; 3]>>,
    pub triangles: Vec<[u32; 3]>,
    pub repairs: RepairReport,
}

pub(crate) fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
    [a[0] as f64 - b[0] as f64, a[1] as f64 - b[1] as f64, a[2] as f64 - b[2] as f64]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// The identity of a position for welding: its bits, with −0 and +0 the same.
fn position_key(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| if c == 0.0 { 0u32 } else { c.to_bits() })
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl Mesh {
    /// A mesh from positions and triangles alone, with angle-weighted normals and the usual repairs.
    pub fn from_triangles(positions: Vec<[f32; 3]>, triangles: Vec<[u32; 3]>) -> Result<Mesh, GeometryError> {
        finish(RawMesh { positions, triangles, ..Default::default() }, false)
    }

    /// Bounds of the vertices the triangles use.
    pub fn bounds(&self) -> Bounds {
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        for t in &self.triangles {
            for &i in t {
                let p = self.positions[i as usize];
                for k in 0..3 {
                    min[k] = min[k].min(p[k]);
                    max[k] = max[k].max(p[k]);
                }
            }
        }
        Bounds { min, max }
    }

    /// The unit geometric normal of triangle `t`, `(p1-p0)×(p2-p0)` normalized (in f64).
    pub fn geometric_normal(&self, t: usize) -> [f32; 3] {
        let [a, b, c] = self.corners(t);
        let n = cross(sub(b, a), sub(c, a));
        let l = norm(n);
        [(n[0] / l) as f32, (n[1] / l) as f32, (n[2] / l) as f32]
    }

    /// Area of triangle `t`.
    pub fn triangle_area(&self, t: usize) -> f64 {
        let [a, b, c] = self.corners(t);
        0.5 * norm(cross(sub(b, a), sub(c, a)))
    }

    /// The point with barycentrics `u` (of vertex 1) and `v` (of vertex 2) on triangle `t`.
    pub fn surface_point(&self, t: usize, u: f32, v: f32) -> [f32; 3] {
        let [a, b, c] = self.corners(t);
        let w = 1.0 - u - v;
        [0, 1, 2].map(|k| w * a[k] + u * b[k] + v * c[k])
    }

    /// The three corner positions of triangle `t`.
    pub fn corners(&self, t: usize) -> [[f32; 3]; 3] {
        self.triangles[t].map(|i| self.positions[i as usize])
    }

    /// Vertices that share their position with another vertex (what [`Mesh::weld`] would merge),
    /// and how many of those carry a normal different from the first vertex at that position:
    /// split normals, i.e. a seam that shades, and bakes, as two separate surfaces.
    pub fn shared_positions(&self) -> SharedPositions {
        let mut first: HashMap<[u32; 3], usize> = HashMap::with_capacity(self.positions.len());
        let mut out = SharedPositions::default();
        let mut grouped: HashSet<usize> = HashSet::new();
        for (i, &p) in self.positions.iter().enumerate() {
            match first.entry(position_key(p)) {
                Entry::Vacant(e) => {
                    e.insert(i);
                }
                Entry::Occupied(e) => {
                    let f = *e.get();
                    out.vertices += 1;
                    if grouped.insert(f) {
                        out.vertices += 1;
                        out.positions += 1;
                    }
                    if self.normals[i] != self.normals[f] {
                        out.split_normals += 1;
                    }
                }
            }
        }
        out
    }

    /// Merge vertices with bit-identical positions (−0 and +0 count as equal). Survivors keep the
    /// order of their first occurrence; normals of merged vertices are averaged (then normalized),
    /// albedo averaged; triangles that collapse are dropped and counted as degenerate.
    pub fn weld(&mut self) {
        let key = position_key;
        let mut map: HashMap<[u32; 3], u32> = HashMap::with_capacity(self.positions.len());
        let mut remap = Vec::with_capacity(self.positions.len());
        let mut pos = Vec::new();
        let mut nsum: Vec<[f64; 3]> = Vec::new();
        let mut asum: Vec<[f64; 4]> = Vec::new();
        for (i, &p) in self.positions.iter().enumerate() {
            let id = *map.entry(key(p)).or_insert_with(|| {
                pos.push(p);
                nsum.push([0.0; 3]);
                asum.push([0.0; 4]);
                (pos.len() - 1) as u32
            });
            remap.push(id);
            let n = self.normals[i];
            let s = &mut nsum[id as usize];
            for k in 0..3 {
                s[k] += n[k] as f64;
            }
            if let Some(al) = &self.albedo {
                let a = &mut asum[id as usize];
                for k in 0..3 {
                    a[k] += al[i][k] as f64;
                }
                a[3] += 1.0;
            }
        }
        let welded = self.positions.len() - pos.len();
        if welded == 0 {
            return;
        }
        let mut normals: Vec<[f32; 3]> = nsum
            .iter()
            .map(|s| {
                let l = norm(*s);
                if l > 0.0 && l.is_finite() {
                    [(s[0] / l) as f32, (s[1] / l) as f32, (s[2] / l) as f32]
                } else {
                    [f32::NAN; 3]
                }
            })
            .collect();
        let albedo = self.albedo.as_ref().map(|_| {
            asum.iter().map(|a| [(a[0] / a[3]) as f32, (a[1] / a[3]) as f32, (a[2] / a[3]) as f32]).collect::<Vec<_>>()
        });
        let mut tris = Vec::with_capacity(self.triangles.len());
        for t in &self.triangles {
            let t2 = t.map(|i| remap[i as usize]);
            if t2[0] == t2[1] || t2[1] == t2[2] || t2[0] == t2[2] {
                self.repairs.degenerate_triangles += 1;
            } else {
                tris.push(t2);
            }
        }
        self.repairs.vertices_welded += welded;
        self.repairs.notes.push(format!("welded {welded} vertices with identical positions; their normals were averaged"));
        self.positions = pos;
        self.triangles = tris;
        // Opposite normals can cancel when averaged: fall back to the angle-weighted normal there.
        let aw = angle_weighted_normals(&self.positions, &self.triangles);
        for (n, a) in normals.iter_mut().zip(&aw) {
            if !n[0].is_finite() {
                *n = a.unwrap_or([0.0, 0.0, 1.0]);
            }
        }
        self.normals = normals;
        self.albedo = albedo;
        self.repairs.unreferenced_vertices = count_unreferenced(self.positions.len(), &self.triangles);
        self.repairs.duplicate_triangles = count_duplicates(&self.triangles);
    }
}

/// Triangles whose sorted vertex triple occurred before.
pub(crate) fn count_duplicates(tris: &[[u32; 3]]) -> usize {
    let mut seen = std::collections::HashSet::with_capacity(tris.len());
    tris.iter()
        .filter(|t| {
            let mut k = **t;
            k.sort_unstable();
            !seen.insert(k)
        })
        .count()
}

fn count_unreferenced(n: usize, tris: &[[u32; 3]]) -> usize {
    let mut used = vec![false; n];
    for t in tris {
        for &i in t {
            used[i as usize] = true;
        }
    }
    used.iter().filter(|u| !**u).count()
}

/// Angle-weighted vertex normals (Thürmer & Wüthrich): each face adds its unit normal times the
/// corner angle. `None` for vertices no face touches or where the sum vanishes.
pub(crate) fn angle_weighted_normals(pos: &[[f32; 3]], tris: &[[u32; 3]]) -> Vec<Option<[f32; 3]>> {
    let mut acc = vec![[0.0f64; 3]; pos.len()];
    let mut first_face: Vec<Option<[f64; 3]>> = vec![None; pos.len()];
    for t in tris {
        let p = t.map(|i| pos[i as usize]);
        let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        let l = norm(n);
        if l.is_nan() || l <= 0.0 {
            continue;
        }
        let n = [n[0] / l, n[1] / l, n[2] / l];
        for c in 0..3 {
            let e1 = sub(p[(c + 1) % 3], p[c]);
            let e2 = sub(p[(c + 2) % 3], p[c]);
            let (l1, l2) = (norm(e1), norm(e2));
            let cosang = (dot(e1, e2) / (l1 * l2)).clamp(-1.0, 1.0);
            let ang = cosang.acos();
            let a = &mut acc[t[c] as usize];
            for k in 0..3 {
                a[k] += n[k] * ang;
            }
            first_face[t[c] as usize].get_or_insert(n);
        }
    }
    acc.iter()
        .zip(&first_face)
        .map(|(a, f)| {
            let l = norm(*a);
            if l > 1e-12 {
                Some([(a[0] / l) as f32, (a[1] / l) as f32, (a[2] / l) as f32])
            } else {
                f.map(|n| [n[0] as f32, n[1] as f32, n[2] as f32])
            }
        })
        .collect()
}

/// Validate and repair a loaded mesh (see [`RepairReport`]); optionally weld.
pub(crate) fn finish(raw: RawMesh, weld: bool) -> Result<Mesh, GeometryError> {
    let RawMesh { mut positions, normals, albedo, triangles, mut repairs } = raw;
    let n = positions.len();
    check_mesh_size(n as u64, triangles.len() as u64)?;
    if triangles.is_empty() {
        return Err(GeometryError::new(if n == 0 {
            "no vertices and no triangles".to_string()
        } else {
            format!("no triangles ({n} vertices but no faces)")
        }));
    }
    for (f, t) in triangles.iter().enumerate() {
        for &i in t {
            if i as usize >= n {
                return Err(GeometryError::new(format!(
                    "triangle {f} uses vertex index {i}, but there are only {n} vertices (valid: 0..={})",
                    n.saturating_sub(1)
                )));
            }
        }
    }
    if let Some(nm) = &normals {
        assert_eq!(nm.len(), n, "loader produced one normal per vertex");
    }
    if let Some(al) = &albedo {
        assert_eq!(al.len(), n, "loader produced one albedo per vertex");
    }
    let mut bad = vec![false; n];
    for (i, p) in positions.iter_mut().enumerate() {
        if !p.iter().all(|c| c.is_finite()) {
            bad[i] = true;
            *p = [0.0; 3];
            repairs.nan_vertices += 1;
        }
    }
    let mut tris = Vec::with_capacity(triangles.len());
    for t in triangles {
        if t.iter().any(|&i| bad[i as usize]) {
            repairs.nan_triangles += 1;
            continue;
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            repairs.degenerate_triangles += 1;
            continue;
        }
        let p = t.map(|i| positions[i as usize]);
        let c = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        if dot(c, c) == 0.0 {
            repairs.degenerate_triangles += 1;
            continue;
        }
        tris.push(t);
    }
    if tris.is_empty() {
        return Err(GeometryError::new(format!(
            "no usable triangles: all were dropped ({} degenerate, {} using NaN vertices)",
            repairs.degenerate_triangles, repairs.nan_triangles
        )));
    }
    let used = {
        let mut u = vec![false; n];
        for t in &tris {
            for &i in t {
                u[i as usize] = true;
            }
        }
        u
    };
    let aw = angle_weighted_normals(&positions, &tris);
    let (normals, normal_source) = match normals {
        Some(mut nm) => {
            for i in 0..n {
                let v = nm[i];
                let l = (v[0] as f64).hypot(v[1] as f64).hypot(v[2] as f64);
                if l > 0.0 && l.is_finite() {
                    // Already unit to f32 precision: keep the stored bits (exact round trips).
                    if (l - 1.0).abs() > 1e-6 {
                        nm[i] = v.map(|c| (c as f64 / l) as f32);
                    }
                } else {
                    if used[i] {
                        repairs.normals_recomputed += 1;
                    }
                    nm[i] = aw[i].unwrap_or([0.0, 0.0, 1.0]);
                }
            }
            (nm, NormalSource::File)
        }
        None => (aw.iter().map(|a| a.unwrap_or([0.0, 0.0, 1.0])).collect(), NormalSource::AngleWeighted),
    };
    let albedo = albedo.map(|mut a| {
        let mut fixed = 0;
        for c in a.iter_mut() {
            if !c.iter().all(|x| x.is_finite()) {
                *c = [1.0; 3];
                fixed += 1;
            }
        }
        if fixed > 0 {
            repairs.notes.push(format!("{fixed} non-finite vertex colours set to white"));
        }
        a
    });
    repairs.unreferenced_vertices = used.iter().filter(|u| !**u).count();
    repairs.duplicate_triangles = count_duplicates(&tris);
    let mut mesh = Mesh { positions, normals, albedo, triangles: tris, normal_source, repairs };
    if weld {
        mesh.weld();
    }
    Ok(mesh)
}
