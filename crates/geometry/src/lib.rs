//! Triangle meshes and batched ray tracing for shlight.
//!
//! * [`Mesh`]: one indexed triangle mesh loaded from OBJ, PLY (ascii and binary) or glTF 2.0
//!   (`.gltf`/`.glb`), with per-vertex normals (from the file, else angle-weighted), optional
//!   per-vertex albedo, and a [`RepairReport`] of what loading had to fix. Writers for OBJ, binary
//!   PLY and GLB. See `docs/formats.md` (section Meshes) for every rule.
//! * [`RayTracer`]: a batched, thread-safe ray-tracing trait (`occluded`, `closest_hit`) with two
//!   backends, [`Backend::Obvhs`] (pure Rust, always present) and [`Backend::Embree`] (Embree 3/4
//!   through a small FFI, compiled in when the build finds the library).
//! * [`offset_origin`] / [`spawn_ray`]: start secondary rays off a surface without self-hits.
//! * [`shapes`]: closed test shapes (icosphere, box, UV sphere) used by the tests and benchmarks.

mod error;
mod io;
mod mesh;
pub mod shapes;
mod trace;

pub use error::GeometryError;
pub use io::{LoadOptions, MeshFormat, MAX_MESH_FILE_BYTES};
pub use mesh::{
    Bounds, Mesh, NormalSource, RepairReport, SharedPositions, MAX_TRIANGLES, OFFSET_FACTOR,
};
pub use trace::{
    backends_description, build_tracer, build_tracer_with, embree_version, offset_origin,
    spawn_ray, Backend, Hit, Ray, RayTracer, TraceMode, EMBREE_BUILD_QUALITY, EMBREE_SCENE_FLAGS,
    PAR_CHUNK,
};
