//! `shlight mesh`: inspect and convert triangle meshes (OBJ, PLY, glTF/GLB).
use crate::common::write_output;
use anyhow::{anyhow, bail, Result};
use serde_json::json;
use shlight_geometry::{backends_description, embree_version, Backend, LoadOptions, Mesh, MeshFormat};
use std::io::Read;
use std::path::{Path, PathBuf};

/// Triangle meshes: what a file holds after loading and repairs, and conversion between formats.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  shlight mesh info data/meshes/bun_zipper_res4.ply\n  shlight mesh convert data/meshes/bun_zipper_res4.ply -o bunny.glb")]
pub struct Args {
    #[command(subcommand)]
    action: Action,
}

#[derive(clap::Subcommand)]
enum Action {
    Info(InfoArgs),
    Convert(ConvertArgs),
}

/// Load a mesh and report it as JSON: vertex and triangle counts, bounds, where the normals came
/// from, albedo, what loading repaired, the default ray offset, and the ray-tracing backend with
/// its BVH build time (and which backends are compiled in, which is the default, the Embree version).
///
/// Loading keeps the file's vertex order (extra vertices, where OBJ needs a split, come after the
/// file's own); drops degenerate triangles and triangles on NaN vertices; triangulates polygons as
/// fans; takes normals from the file or else angle-weighted ones; takes albedo from vertex colours
/// or material base colours. glTF: every mesh of the default scene, with node transforms.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight mesh info data/meshes/bun_zipper_res4.ply\n  shlight mesh info model.glb --weld --backend obvhs -o info.json")]
pub struct InfoArgs {
    /// Mesh file (.obj, .ply, .gltf, .glb; other names are recognized by content).
    file: PathBuf,
    /// Merge vertices with identical positions (seams); their normals are averaged.
    #[arg(long)]
    weld: bool,
    /// Ray-tracing backend to build: obvhs or embree (default: the fastest compiled in).
    #[arg(long)]
    backend: Option<String>,
    /// Output file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Convert a mesh to OBJ, binary PLY or GLB (by the output's extension). Positions, normals,
/// triangles and albedo carry over (PLY stores albedo as 8-bit colour); the loader's repairs apply.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight mesh convert data/meshes/bun_zipper_res4.ply -o bunny.glb\n  shlight mesh convert scene.gltf --weld -o scene.ply")]
pub struct ConvertArgs {
    /// Input mesh file.
    input: PathBuf,
    /// Output file: .obj, .ply (binary little-endian) or .glb.
    #[arg(short, long)]
    output: PathBuf,
    /// Merge vertices with identical positions before writing.
    #[arg(long)]
    weld: bool,
}

pub fn run(a: Args) -> Result<()> {
    match a.action {
        Action::Info(a) => info(a),
        Action::Convert(a) => convert(a),
    }
}

fn load(path: &Path, weld: bool) -> Result<Mesh> {
    Mesh::load(path, &LoadOptions { weld }).map_err(|e| anyhow!("{e}"))
}

fn info(a: InfoArgs) -> Result<()> {
    let backend = match &a.backend {
        Some(b) => b.parse::<Backend>().map_err(|e| anyhow!("--backend: {e}"))?,
        None => Backend::default(),
    };
    if !backend.is_available() {
        bail!("--backend {backend}: not compiled in (available: {})", names(&Backend::available()));
    }
    let mesh = load(&a.file, a.weld)?;
    let tracer = mesh.tracer(backend).map_err(|e| anyhow!("{}: {e}", a.file.display()))?;
    let b = mesh.bounds();
    let format = MeshFormat::from_extension(&a.file)
        .or_else(|| {
            // Sniffing looks at the first 4 KiB only.
            let mut head = Vec::new();
            std::fs::File::open(&a.file).and_then(|f| f.take(4096).read_to_end(&mut head)).ok()?;
            MeshFormat::sniff(&head)
        })
        .map(|f| f.name());
    let shared = mesh.shared_positions();
    if shared.split_normals > 0 && !a.weld {
        eprintln!(
            "shlight: note: {}: {} vertices share {} positions, {} of them with a different normal (split normals: each side of such a seam shades and bakes with its own normal); if the surface is meant to be smooth there, --weld merges them and averages the normals",
            a.file.display(),
            shared.vertices,
            shared.positions,
            shared.split_normals
        );
    }
    let v = json!({
        "file": a.file.display().to_string(),
        "format": format,
        "vertices": mesh.positions.len(),
        "triangles": mesh.triangles.len(),
        "bounds": {"min": b.min, "max": b.max, "diagonal": b.diagonal()},
        "normal_source": mesh.normal_source.as_str(),
        "albedo": mesh.albedo.is_some(),
        "welded": a.weld,
        "repairs": mesh.repairs,
        "shared_positions": shared,
        "ray_offset": b.ray_offset(),
        "backend": {
            "name": tracer.name(),
            "build_seconds": tracer.build_seconds(),
            "available": Backend::available().iter().map(|b| b.name()).collect::<Vec<_>>(),
            "embree_version": embree_version(),
            "default": Backend::default().name(),
            "compiled_in": backends_description(),
        },
    });
    let mut text = serde_json::to_string_pretty(&v)?;
    text.push('\n');
    write_output(a.output.as_deref(), text.as_bytes())
}

fn names(b: &[Backend]) -> String {
    b.iter().map(|b| b.name()).collect::<Vec<_>>().join(", ")
}

fn convert(a: ConvertArgs) -> Result<()> {
    let format = match MeshFormat::from_extension(&a.output) {
        Some(MeshFormat::Gltf) => bail!("{}: writing .gltf is not supported; use .glb", a.output.display()),
        Some(f) => f,
        None => bail!("{}: the output needs a .obj, .ply or .glb extension", a.output.display()),
    };
    let mesh = load(&a.input, a.weld)?;
    let bytes = mesh.to_bytes(format).map_err(|e| anyhow!("{}: {e}", a.output.display()))?;
    write_output(Some(&a.output), &bytes)?;
    let r = &mesh.repairs;
    eprintln!(
        "wrote {}: {} vertices, {} triangles ({} normals{}; dropped {} degenerate and {} NaN-vertex triangles)",
        a.output.display(),
        mesh.positions.len(),
        mesh.triangles.len(),
        mesh.normal_source.as_str(),
        if mesh.albedo.is_some() { ", albedo" } else { "" },
        r.degenerate_triangles,
        r.nan_triangles
    );
    Ok(())
}
