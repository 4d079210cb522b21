//! # shlight-render: sphere figures and the pieces a CPU renderer is made of
//!
//! Rendering is split in two so the same code serves the sphere figures of issue 4 and the mesh
//! renderer: [`trace`](camera::trace) casts one ray per pixel through a [`camera::OrthoCamera`]
//! and keeps, per pixel hit, a [`camera::SurfacePoint`] (position, normal, direction to the eye) in
//! a [`camera::GBuffer`]; shading then runs over the hit points, one at a time
//! ([`camera::GBuffer::shade`]) or as one batch ([`camera::GBuffer::shade_batch`], for shaders such
//! as brute-force convolution that are fast only on many normals at once). Pixels no ray hits
//! stay black. Images are `shlight_maps::Image` (linear RGB `f32`), written with `shlight-maps`'s
//! encoders.
//!
//! ## The sphere figures ([`figures`])
//! A unit sphere at the origin seen by an orthographic camera at +z **looking down −z** (the
//! world's forward), image right = +x, image up = +y, the sphere just filling the image. The
//! visible normals are the hemisphere `z ≥ 0`; the direction to the eye is `v = +z` everywhere.
//! * diffuse: exit radiance `B = ρ E(n) / π` of a Lambertian sphere of albedo ρ, with `E` from the
//!   brute-force convolution of the map or from SH;
//! * difference: `|B_sh − B_ref| · gain` per channel;
//! * mirror: the environment's radiance seen in the reflected direction `r = 2 (n·v) n − v`
//!   (at the centre of the sphere the environment behind the camera, +z; at its rim, −z).
//!
//! ## The mesh renderer and its ground truth (issue 7)
//! * [`perspective`]: the pinhole camera and the default framing (from +z looking toward −z);
//! * [`mesh`]: a mesh with its ray tracer, one primary ray per pixel centre, the per-pixel hits,
//!   barycentric interpolation of per-vertex values, and a [`GBuffer`] of the hits so the sphere
//!   figures' shaders ([`figures`]) draw meshes too;
//! * [`environment`]: the light, a map or SH coefficients, rotated;
//! * [`prt`]: diffuse and glossy PRT from a `.prt` bake, interpolated per pixel;
//! * [`pathtrace`]: the seeded Monte Carlo path tracer the PRT modes are checked against;
//! * [`compare`]: relative-error statistics and heat maps with a colour bar ([`font`] labels it);
//! * [`plot`]: report plots (line and bar charts) as SVG, drawn with `plotters`.
//!
//! ## Jobs: what the CLI and the Python package run
//! * [`job`]: a render of `shlight render` / `shlight.render` from its parsed options and read
//!   inputs: the checks, what to bake or build per mode, the light's projection, the shading;
//! * [`shrm_build`]: an SH reflection map of `shlight shrm build` / `shlight.shrm_build`: the
//!   checks, the order choice with its notes and warnings as data, the build;
//! * [`spelling`]: how each front end names its options in those messages.
pub mod camera;
pub mod figures;

// The mesh renderer, the path tracer, comparisons (issue 7).
pub mod compare;
pub mod environment;
pub mod error;
pub mod font;
pub mod mesh;
pub mod pathtrace;
pub mod perspective;
pub mod plot;
pub mod prt;

// The jobs both front ends run.
pub mod job;
pub mod shrm_build;
pub mod spelling;

pub use camera::{intersect_sphere, Hit, OrthoCamera, Ray, SurfacePoint, GBuffer};
pub use shlight_maps::Image;
