//! # shlight-transfer: precomputed radiance transfer (Sloan, Kautz & Snyder 2002)
//!
//! Per-vertex transfer baked by ray tracing a mesh against itself, so relighting under any
//! low-frequency environment — rotated freely — is a dot product per vertex (diffuse) or a
//! matrix-vector product (glossy). Formulas and conventions: Sloan, Kautz & Snyder 2002,
//! `docs/conventions.md` and `docs/formats.md` (the `.prt` file); real SH without the Condon–Shortley phase, index
//! `i = l(l+1)+m`, as everywhere in shlight.
//!
//! * [`bake`]: unshadowed (exact), shadowed and interreflected diffuse transfer vectors
//!   (`T⁰ + … + T^B`, each bounce gathering the previous one only, hits found once), glossy
//!   transfer matrices `M_ij = ∫ y_i V y_j` (plus interreflection), stratified seeded directions,
//!   deterministic on any thread count.
//! * [`format`]: the versioned `.prt` file (128-byte header, little-endian f32 payload).
//! * [`relight`]: CPU relighting, diffuse and glossy (Phong lobe at the reflected view).
//! * [`cpca`]: clustered PCA of the glossy matrices (Sloan et al. 2003) and its error report.
//! * [`export`]: mesh + transfer as GLB (`_SH_T<j>` attributes), radiance as `.npy`/PLY/GLB.
//! * [`progress`]: progress reporting (an `indicatif` bar on a terminal).

pub mod bake;
pub mod cpca;
pub mod eigen;
mod error;
pub mod export;
pub mod format;
pub mod progress;
pub mod relight;
pub mod sampling;

pub use bake::{assemble_prt, bake, bake_diffuse_range, bake_glossy_range, combine_diffuse, trace_throughput, Albedo, BakeOptions, BakeResult, BakeStats, DiffusePart, Sampler};
pub use error::TransferError;
pub use format::{mesh_hash, Mode, PrtFile, PrtHeader};
pub use relight::{DiffuseRelighter, GlossyRelighter, Lighting};

/// Highest lmax of diffuse transfer vectors.
pub const MAX_LMAX: usize = 16;
/// Highest lmax of glossy transfer matrices (`(lmax+1)⁴` floats per vertex and channel).
pub const MAX_GLOSSY_LMAX: usize = 8;
/// Most rays per vertex in one pass.
pub const MAX_SAMPLES: usize = 1 << 20;
