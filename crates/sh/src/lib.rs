//! # shlight-sh: the spherical-harmonic math core
//!
//! Pure functions over slices; no file system, no images, no threads beyond `rayon` for large
//! batches. Every convention is fixed project-wide and written down in `docs/conventions.md`:
//!
//! * real SH **without** the Condon–Shortley phase: `y_1^{-1} = +0.488603 y`, `y_1^0 = 0.488603 z`,
//!   `y_1^1 = +0.488603 x`;
//! * flat index `i = l(l+1) + m`, `lmax` the highest degree, `(lmax+1)²` coefficients;
//! * directions are unit vectors `(x, y, z) = (sinθ cosφ, sinθ sinφ, cosθ)` (θ from +z);
//!   the world is right-handed with +y up, but the SH polar axis stays z.
//!
//! Layout of the crate, bottom up: [`index`] and [`real`] (helpers), [`basis`] (evaluation),
//! [`quadrature`] and [`rng`] (integration), [`coeffs`] (the coefficient type, projection and
//! reconstruction), [`zonal`] (zonal harmonics and convolution), [`rotation`], [`window`], [`product`].

pub mod basis;
pub mod coeffs;
pub mod error;
mod fast_basis;
pub mod index;
pub mod irradiance;
pub mod lights;
pub mod product;
pub mod quadrature;
pub mod real;
pub mod rng;
pub mod rotation;
pub mod sobol;
pub mod window;
pub mod zonal;

pub use basis::{eval_basis, eval_basis_batch, eval_basis_batch_serial, normalize_dir};
pub use coeffs::ShCoeffs;
pub use error::ShError;
pub use index::{check_lmax, num_coeffs, sh_index, sh_lm, MAX_LMAX};
pub use product::sh_product;
pub use real::Real;
pub use rotation::ShRotation;
pub use window::{dering, Window, WindowFamily, WindowSpec};
pub mod coeffs_file;
