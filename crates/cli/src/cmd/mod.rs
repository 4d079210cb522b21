//! One module per subcommand; each has `Args` (clap) and `run`.
pub mod basis;
pub mod rotate;
pub mod light;
pub mod export;
pub mod irradiance;
pub mod render_sphere;
pub mod project;
pub mod reconstruct;
pub mod convert;
pub mod prt;
pub mod mesh;
pub mod render;
pub mod shrm;
pub mod compare;
pub mod demo;
pub mod view;
pub mod ibl;
