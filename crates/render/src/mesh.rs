//! The mesh renderer's geometry stage: a mesh with its ray tracer ([`Scene`]), primary rays
//! through a [`PerspectiveCamera`] (one per pixel centre, traced in batches by the
//! `shlight-geometry` backend), and the per-pixel hits ([`HitBuffer`]) every shading mode runs
//! on.
//!
//! * **Per-vertex results** (PRT radiance, albedo) are interpolated per pixel with the hit
//!   triangle's barycentric weights ([`HitBuffer::interpolate`]).
//! * **Per-pixel shading** (SH irradiance at the interpolated normal, brute force, mirrors) goes
//!   through the sphere figures' [`GBuffer`] ([`HitBuffer::gbuffer`]), so the same shaders draw
//!   spheres and meshes.
//! * **Back faces** ([`BackFaces`], chosen per [`HitBuffer`] by [`trace_primary_with`]): a
//!   primary ray that meets a triangle from behind (geometric normal `(p1−p0)×(p2−p0)` facing
//!   away from the eye) is, with [`BackFaces::Black`] (what [`trace_primary`] gives, the behaviour
//!   before the policy), black in every mode, the path tracer included; with
//!   [`BackFaces::TwoSided`] it is shaded as a front hit with both normals flipped
//!   ([`PixelHit::normal`] and [`PixelHit::geo_normal`] then face the eye) and per-vertex values
//!   of the back sides (a two-sided bake's back block). Either way such pixels count as covered
//!   and [`PixelHit::front`] says which side was met.
//! * Pixels no ray hits are the background (see [`HitBuffer::fill_background`]).
use crate::camera::{GBuffer, SurfacePoint};
use crate::error::{RenderError, Result};
use crate::perspective::PerspectiveCamera;
use rayon::prelude::*;
use shlight_geometry::{Backend, Hit, Mesh, Ray, RayTracer};
use shlight_maps::Image;
pub use shlight_transfer::format::BackFaces;

/// A mesh and a ray tracer built over its triangles.
pub struct Scene {
    pub mesh: Mesh,
    pub tracer: Box<dyn RayTracer>,
    /// Offset of secondary-ray origins (model units), `mesh.bounds().ray_offset()`.
    pub ray_offset: f32,
}

impl Scene {
    pub fn new(mesh: Mesh, backend: Backend) -> Result<Scene> {
        let tracer = mesh.tracer(backend)?;
        let ray_offset = mesh.bounds().ray_offset();
        Ok(Scene { mesh, tracer, ray_offset })
    }

    /// Unit shading normal at barycentrics `b` of triangle `t`: the interpolated vertex normals,
    /// normalized (the geometric normal where they cancel).
    pub fn shading_normal(&self, t: usize, b: [f32; 3]) -> [f32; 3] {
        let tri = self.mesh.triangles[t];
        let mut n = [0.0f32; 3];
        for (k, &i) in tri.iter().enumerate() {
            let vn = self.mesh.normals[i as usize];
            for c in 0..3 {
                n[c] += b[k] * vn[c];
            }
        }
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if l > 1e-12 && l.is_finite() {
            n.map(|c| c / l)
        } else {
            self.mesh.geometric_normal(t)
        }
    }
}

/// Per-vertex albedo, constant or from the mesh (interpolated with the barycentrics).
#[derive(Clone, Debug, PartialEq)]
pub enum VertexAlbedo {
    Constant([f32; 3]),
    PerVertex(Vec<[f32; 3]>),
}

impl VertexAlbedo {
    #[inline]
    pub fn at(&self, tri: [u32; 3], b: [f32; 3]) -> [f32; 3] {
        match self {
            VertexAlbedo::Constant(a) => *a,
            VertexAlbedo::PerVertex(v) => {
                let mut a = [0.0f32; 3];
                for (k, &i) in tri.iter().enumerate() {
                    for c in 0..3 {
                        a[c] += b[k] * v[i as usize][c];
                    }
                }
                a
            }
        }
    }
}

/// What one primary ray hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelHit {
    pub triangle: u32,
    /// Barycentric weights of the triangle's vertices 0, 1, 2.
    pub bary: [f32; 3],
    /// The hit point.
    pub position: [f32; 3],
    /// Unit shading normal (interpolated vertex normals; flipped at a two-sided back hit).
    pub normal: [f32; 3],
    /// Unit geometric normal of the triangle (flipped at a two-sided back hit).
    pub geo_normal: [f32; 3],
    /// Whether the ray met the triangle's front side.
    pub front: bool,
}

/// The primary hits of one image, row-major, with every pixel's ray direction.
#[derive(Clone, Debug)]
pub struct HitBuffer {
    pub width: usize,
    pub height: usize,
    pub hits: Vec<Option<PixelHit>>,
    /// Unit ray direction per pixel (from the eye).
    pub dirs: Vec<[f64; 3]>,
    pub eye: [f64; 3],
    /// Whether back-face hits are shaded (two-sided) or black.
    pub backfaces: BackFaces,
}

/// Rays per batch handed to the tracer.
const PRIMARY_CHUNK: usize = 1024;

/// Trace one ray per pixel centre; back-face hits black ([`BackFaces::Black`]).
pub fn trace_primary(scene: &Scene, cam: &PerspectiveCamera) -> HitBuffer {
    trace_primary_with(scene, cam, BackFaces::Black)
}

/// Trace one ray per pixel centre, back-face hits treated by `backfaces`: two-sided flips a back
/// hit's shading and geometric normals toward the eye (see the module docs).
pub fn trace_primary_with(scene: &Scene, cam: &PerspectiveCamera, backfaces: BackFaces) -> HitBuffer {
    let flip = backfaces == BackFaces::TwoSided;
    let dirs = cam.dirs();
    let eye = [cam.eye[0] as f32, cam.eye[1] as f32, cam.eye[2] as f32];
    let hits: Vec<Option<PixelHit>> = dirs
        .par_chunks(PRIMARY_CHUNK)
        .flat_map_iter(|chunk| {
            let rays: Vec<Ray> = chunk.iter().map(|d| Ray::new(eye, [d[0] as f32, d[1] as f32, d[2] as f32])).collect();
            let mut out: Vec<Option<Hit>> = vec![None; rays.len()];
            scene.tracer.closest_hit(&rays, &mut out);
            out.into_iter()
                .zip(chunk)
                .map(|(h, d)| {
                    h.map(|h| {
                        let t = h.triangle as usize;
                        let bary = [1.0 - h.u - h.v, h.u, h.v];
                        let geo = scene.mesh.geometric_normal(t);
                        let front = geo[0] as f64 * d[0] + geo[1] as f64 * d[1] + geo[2] as f64 * d[2] < 0.0;
                        let sign = if flip && !front { -1.0 } else { 1.0 };
                        PixelHit {
                            triangle: h.triangle,
                            bary,
                            position: scene.mesh.surface_point(t, h.u, h.v),
                            normal: scene.shading_normal(t, bary).map(|c| sign * c),
                            geo_normal: geo.map(|c| sign * c),
                            front,
                        }
                    })
                })
                .collect::<Vec<_>>()
        })
        .collect();
    HitBuffer { width: cam.width, height: cam.height, hits, dirs, eye: cam.eye, backfaces }
}

impl HitBuffer {
    /// Whether a hit is shaded: every front hit, and back hits when two-sided.
    #[inline]
    pub fn shades(&self, h: &PixelHit) -> bool {
        h.front || self.backfaces == BackFaces::TwoSided
    }

    /// Hits that are drawn black: back-face hits under [`BackFaces::Black`].
    pub fn black_hits(&self) -> usize {
        self.hits.iter().flatten().filter(|h| !self.shades(h)).count()
    }

    /// Pixels some ray hit (front or back).
    pub fn covered(&self) -> usize {
        self.hits.iter().filter(|h| h.is_some()).count()
    }

    /// 1 where a ray hit the mesh, 0 elsewhere (white on black).
    pub fn coverage(&self) -> Image {
        let data = self.hits.iter().flat_map(|h| [if h.is_some() { 1.0f32 } else { 0.0 }; 3]).collect();
        Image::from_data(self.width, self.height, data).expect("size of a valid camera")
    }

    /// The shaded hits ([`HitBuffer::shades`]) as the sphere figures' [`GBuffer`] (position,
    /// shading normal, direction to the eye), for per-pixel shaders.
    pub fn gbuffer(&self) -> GBuffer {
        let points = self
            .hits
            .iter()
            .enumerate()
            .filter_map(|(k, h)| {
                let h = h.as_ref().filter(|h| self.shades(h))?;
                let d = self.dirs[k];
                Some(SurfacePoint {
                    pixel: [k % self.width, k / self.width],
                    position: h.position.map(|c| c as f64),
                    normal: h.normal.map(|c| c as f64),
                    view: [-d[0], -d[1], -d[2]],
                })
            })
            .collect();
        GBuffer { width: self.width, height: self.height, points }
    }

    /// An image of per-vertex values (`channels` = 1 or 3 per vertex; one is replicated),
    /// interpolated with each pixel's barycentrics; hits not shaded and background black.
    /// `per_vertex` holds one value set per vertex (`vertices × channels`, used for both sides),
    /// or two (`2 × vertices × channels`: the front sides, then the back sides, which two-sided
    /// back hits use).
    pub fn interpolate(&self, mesh: &Mesh, per_vertex: &[f32], channels: usize) -> Result<Image> {
        let nv = mesh.positions.len();
        if !(channels == 1 || channels == 3) || (per_vertex.len() != nv * channels && per_vertex.len() != 2 * nv * channels) {
            return Err(RenderError::new(format!(
                "per-vertex values: {} values for {} vertices × {channels} channels (one or two sides)",
                per_vertex.len(),
                mesh.positions.len()
            )));
        }
        let two = per_vertex.len() == 2 * nv * channels;
        let mut img = Image::new(self.width, self.height)?;
        img.data_mut().par_chunks_mut(3).zip(self.hits.par_iter()).for_each(|(px, h)| {
            if let Some(h) = h.filter(|h| self.shades(h)) {
                let tri = mesh.triangles[h.triangle as usize];
                let base = if two && !h.front { nv } else { 0 };
                let mut v = [0.0f32; 3];
                for (k, &i) in tri.iter().enumerate() {
                    for (c, vc) in v.iter_mut().enumerate() {
                        let src = if channels == 1 { 0 } else { c };
                        *vc += h.bary[k] * per_vertex[(base + i as usize) * channels + src];
                    }
                }
                px.copy_from_slice(&v);
            }
        });
        Ok(img)
    }

    /// Multiply every shaded pixel by the albedo there (one albedo for both sides).
    pub fn apply_albedo(&self, img: &mut Image, mesh: &Mesh, albedo: &VertexAlbedo) {
        img.data_mut().par_chunks_mut(3).zip(self.hits.par_iter()).for_each(|(px, h)| {
            if let Some(h) = h.filter(|h| self.shades(h)) {
                let a = albedo.at(mesh.triangles[h.triangle as usize], h.bary);
                for c in 0..3 {
                    px[c] *= a[c];
                }
            }
        });
    }

    /// Set every pixel no ray hit to `env(direction of its ray)`.
    pub fn fill_background<F>(&self, img: &mut Image, env: F)
    where
        F: Fn([f64; 3]) -> [f32; 3] + Sync,
    {
        img.data_mut().par_chunks_mut(3).zip(self.hits.par_iter().zip(self.dirs.par_iter())).for_each(|(px, (h, d))| {
            if h.is_none() {
                px.copy_from_slice(&env(*d));
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_geometry::shapes;

    fn sphere_scene() -> Scene {
        Scene::new(shapes::icosphere([0.0, 0.0, 0.0], 1.0, 4), Backend::Obvhs).unwrap()
    }

    #[test]
    fn primary_rays_hit_the_sphere_front_side() {
        let s = sphere_scene();
        let cam = PerspectiveCamera::framing(&s.mesh.bounds(), 48, 40).unwrap();
        let hb = trace_primary(&s, &cam);
        assert_eq!(hb.hits.len(), 48 * 40);
        // The centre pixel hits near (0, 0, 1) with normal ≈ +z.
        let h = hb.hits[20 * 48 + 24].unwrap();
        assert!(h.front && h.normal[2] > 0.98 && (h.position[2] - 1.0).abs() < 0.02, "{h:?}");
        // Corners miss; coverage is a disc.
        assert!(hb.hits[0].is_none() && hb.hits[48 * 40 - 1].is_none());
        let cov = hb.coverage();
        assert_eq!(cov.get(24, 20), [1.0; 3]);
        assert_eq!(cov.get(0, 0), [0.0; 3]);
        assert!(hb.hits.iter().flatten().all(|h| h.front));
        // Interpolating per-vertex y coordinates reproduces the hit's y (linear on triangles).
        let ys: Vec<f32> = s.mesh.positions.iter().map(|p| p[1]).collect();
        let img = hb.interpolate(&s.mesh, &ys, 1).unwrap();
        for (k, h) in hb.hits.iter().enumerate() {
            if let Some(h) = h {
                assert!((img.get(k % 48, k / 48)[0] - h.position[1]).abs() < 1e-5);
            }
        }
        let g = hb.gbuffer();
        assert_eq!(g.points.len(), hb.covered());
        assert!(hb.interpolate(&s.mesh, &ys[1..], 1).is_err());
        let mut img = hb.interpolate(&s.mesh, &vec![0.5; ys.len()], 1).unwrap();
        hb.apply_albedo(&mut img, &s.mesh, &VertexAlbedo::Constant([0.5, 1.0, 2.0]));
        hb.fill_background(&mut img, |d| [d[1] as f32, 7.0, 0.0]);
        assert_eq!(img.get(24, 20), [0.25, 0.5, 1.0]);
        assert_eq!(img.get(0, 0)[1], 7.0);
        assert!(img.get(0, 0)[0] > 0.0 && img.get(0, 39)[0] < 0.0);
    }

    #[test]
    fn a_camera_inside_sees_back_faces() {
        let s = sphere_scene();
        let cam = PerspectiveCamera::new(8, 8, [0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0], 60.0).unwrap();
        let hb = trace_primary(&s, &cam);
        assert!(hb.hits.iter().all(|h| h.is_some_and(|h| !h.front)));
        let img = hb.interpolate(&s.mesh, &vec![1.0; s.mesh.positions.len()], 1).unwrap();
        assert!(img.data().iter().all(|&v| v == 0.0));
        assert!(hb.gbuffer().points.is_empty());
        assert_eq!(hb.black_hits(), 64);
        // Two-sided: the same hits, normals toward the eye, shaded with the back values.
        let two = trace_primary_with(&s, &cam, BackFaces::TwoSided);
        assert_eq!(two.black_hits(), 0);
        for (k, (a, b)) in hb.hits.iter().zip(&two.hits).enumerate() {
            let (a, b) = (a.unwrap(), b.unwrap());
            assert_eq!((a.triangle, a.bary, a.front), (b.triangle, b.bary, b.front));
            assert_eq!(a.normal.map(|c| -c), b.normal);
            let d = two.dirs[k];
            assert!(b.normal[0] as f64 * d[0] + b.normal[1] as f64 * d[1] + b.normal[2] as f64 * d[2] < 0.0);
        }
        let nv = s.mesh.positions.len();
        let sides: Vec<f32> = (0..2 * nv).map(|k| if k < nv { 1.0 } else { 0.25 }).collect();
        let img = two.interpolate(&s.mesh, &sides, 1).unwrap();
        assert!(img.data().iter().all(|&v| (v - 0.25).abs() < 1e-6));
        assert_eq!(two.gbuffer().points.len(), 64);
    }
}
