//! `shlight`: the command line (as a library, so that tests and fuzz targets can parse arguments
//! without running anything). A thin layer: parse arguments, call the library crates, write
//! results atomically. Results go to `-o FILE` or stdout, messages to stderr; exit 0 on success,
//! 1 on failure, 2 on a usage error (clap's own code).
use clap::{Parser, Subcommand};

pub mod cmd;
pub mod common;

#[derive(Parser)]
#[command(name = "shlight", version, about = "Spherical-harmonic lighting, end to end: basis, projection, rotation, irradiance, PRT.",
    long_about = None, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    Basis(cmd::basis::Args),
    Rotate(cmd::rotate::Args),
    /// Analytic lights (directional, cone, sphere, hemisphere) in SH.
    Light(cmd::light::Args),
    /// Irradiance (R&H 2001): SH coefficients and quadratic form, irradiance maps, brute-force reference and comparison.
    Irradiance(cmd::irradiance::Args),
    /// Figures of a sphere lit by an environment (diffuse brute force / SH, difference, mirror).
    RenderSphere(cmd::render_sphere::Args),
    /// Export coefficients for an engine: three.js, glTF, Unity, GLSL/HLSL/WGSL.
    Export(cmd::export::Args),
    /// Project an environment map (any layout and image format) onto SH coefficients.
    Project(cmd::project::Args),
    /// Render SH coefficients into an environment map; compare with a source map.
    Reconstruct(cmd::reconstruct::Args),
    /// Resample an environment map from any layout into any other.
    Convert(cmd::convert::Args),
    /// Precomputed radiance transfer: bake, relight, compress (CPCA), export.
    Prt(cmd::prt::Args),
    /// Triangle meshes: info (counts, bounds, normals, repairs, backend) and convert (OBJ, PLY, GLB).
    Mesh(cmd::mesh::Args),
    /// Render a mesh: SH irradiance, diffuse/glossy PRT, or the path-traced reference.
    Render(cmd::render::Args),
    /// Compare an image with a reference: relative-error heat map with a colour bar, statistics as JSON.
    Compare(cmd::compare::Args),
    /// The whole pipeline on built-in data: writes an HTML page of figures with errors and timings.
    Demo(cmd::demo::Args),
    /// SH reflection maps for glossy BRDFs (R&H 2002): build, eval, render-sphere, export-cubemaps.
    Shrm(cmd::shrm::Args),
    /// Real-time relighting in the browser (WebGL2): serve the viewer on 127.0.0.1, or --export a static folder.
    View(cmd::view::Args),
    /// Prefiltered image-based lighting (GGX split sum): specular cube mip chain, DFG table, irradiance SH as KTX2, PNG/EXR or glTF.
    Ibl(cmd::ibl::Args),
}

/// What `shlight --version` prints after the name: the version and the ray-tracing backends
/// compiled in (which one is the default).
pub fn version_line() -> String {
    let backends: Vec<String> = shlight_geometry::Backend::available()
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let version = match b {
                shlight_geometry::Backend::Embree => shlight_geometry::embree_version().map(|v| format!(" {v}")).unwrap_or_default(),
                _ => String::new(),
            };
            format!("{}{version}{}", b.name(), if i == 0 { " (default)" } else { "" })
        })
        .collect();
    format!("{} (ray tracing: {})", env!("CARGO_PKG_VERSION"), backends.join(", "))
}

/// Run a parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Basis(a) => cmd::basis::run(a),
        Command::Rotate(a) => cmd::rotate::run(a),
        Command::Light(a) => cmd::light::run(a),
        Command::Irradiance(a) => cmd::irradiance::run(a),
        Command::RenderSphere(a) => cmd::render_sphere::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::Project(a) => cmd::project::run(a),
        Command::Reconstruct(a) => cmd::reconstruct::run(a),
        Command::Convert(a) => cmd::convert::run(a),
        Command::Prt(a) => cmd::prt::run(a),
        Command::Mesh(a) => cmd::mesh::run(a),
        Command::Render(a) => cmd::render::run(a),
        Command::Compare(a) => cmd::compare::run(a),
        Command::Demo(a) => cmd::demo::run(a),
        Command::Shrm(a) => cmd::shrm::run(a),
        Command::View(a) => cmd::view::run(a),
        Command::Ibl(a) => cmd::ibl::run(a),
    }
}
