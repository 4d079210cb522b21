//! # shlight-maps: environment maps in, SH coefficients out
//!
//! * [`io`]: Radiance `.hdr`, OpenEXR, PFM, PNG/JPEG in; `.hdr`, `.exr`, `.pfm`, `.png` out, all
//!   through one [`Image`] type (linear RGB `f32`, row 0 at the top).
//! * [`layout`] and [`EnvMap`]: angular probe, mirror ball, vertical and horizontal cross, six
//!   faces and lat-long, with exact per-texel solid angles ([`solid_angle`]) and bilinear
//!   look-up by direction.
//! * [`project()`](project::project): fused evaluate-and-accumulate projection to SH, multithreaded and
//!   deterministic; [`reconstruct`]: render coefficients into any layout and compare with a
//!   source map; [`convert`]: resample any layout into any other, supersampled.
//! * [`sanitize`]: NaN/Inf and negative texels.
//! * [`limits`]: the cap on image sizes ([`limits::MAX_IMAGE_PIXELS`]) every reader and every
//!   allocation of a requested size checks.
//!
//! Conventions are the project's (`docs/conventions.md`); the layouts, their frames and the
//! solid-angle formulas are in `docs/formats.md` ("Images and light-probe layouts").
pub mod brute_force;
pub mod convert;
pub mod envmap;
pub mod error;
pub mod image;
pub mod io;
pub mod layout;
pub mod limits;
pub mod load;
pub mod project;
mod project_symmetric;
pub mod reconstruct;
pub mod sanitize;
pub mod solid_angle;

pub use envmap::EnvMap;
pub use error::MapError;
pub use image::Image;
pub use layout::{CubeFace, Layout};
pub use project::{project, ProjectOptions};
