//! `shlight prt`: precomputed radiance transfer — bake, relight, compress, export, info.
use crate::{usage, bail_usage};
use crate::cmd::render::BackFacesKind;
use crate::common::{Outputs, parse_float_list, parse_floats, parse_rotation_spec, read_coeffs, write_output};
use anyhow::{anyhow, bail, Result};
use serde_json::json;
use shlight_geometry::{Backend, LoadOptions, Mesh};
use shlight_sh::rotation::ShRotation;
use shlight_sh::zonal::phong_factors;
use shlight_transfer::cpca::{self, CpcaFile, CpcaOptions};
use shlight_transfer::export::{check_mesh, npy_f32, radiance_glb, radiance_ply, transfer_glb};
use shlight_transfer::format::{FLAG_WELDED, PrtFile};
use shlight_transfer::progress::TerminalBar;
use shlight_transfer::relight::unit_view;
use shlight_transfer::{bake, Albedo, BakeOptions, DiffuseRelighter, GlossyRelighter, Lighting, Mode};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Precomputed radiance transfer (Sloan, Kautz & Snyder 2002): bake per-vertex transfer by ray
/// tracing, relight under any SH environment, compress glossy matrices (CPCA).
#[derive(clap::Args)]
#[command(after_help = "Example:\n  shlight prt bake bunny.ply --mode interreflected --bounces 3 -o bunny.prt\n  shlight prt relight bunny.prt grace.json -o bunny.npy")]
pub struct Args {
    #[command(subcommand)]
    action: Action,
}

#[derive(clap::Subcommand)]
enum Action {
    Bake(BakeArgs),
    Relight(RelightArgs),
    Compress(CompressArgs),
    Export(ExportArgs),
    Info(InfoArgs),
}

/// Bake diffuse transfer vectors (and optionally glossy transfer matrices) into a .prt file.
///
/// Diffuse: T_i = (ρ/π) ∫ V(s) max(N·s,0) y_i(s) ds per vertex and albedo channel (unshadowed:
/// exact, V = 1; shadowed: stratified cosine-weighted rays; interreflected: plus B bounces, each
/// gathering the previous bounce at the blocked rays' hits, found once). Back faces block either
/// way; --backfaces two-sided (the default) also bakes each vertex's back side (the hemisphere
/// about −N) and lets a ray that meets a triangle from behind gather that back side's light
/// (what the path tracer does; open scanned meshes show their back sides through holes and folds),
/// black lets back faces reflect nothing (the behaviour before the option; one side stored).
/// Glossy: M_ij = ∫ y_i V y_j ds (with interreflected mode, plus the hit points' diffuse exit
/// radiance). The same inputs and seed give the same file on any thread count.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight prt bake data/meshes/bun_zipper_res4.ply --mode shadowed --samples 64 -o bunny.prt\n  \
    shlight prt bake bunny.ply --mode shadowed --samples 1024 -o bunny.prt\n  \
    shlight prt bake bunny.ply --mode interreflected --bounces 3 --albedo 0.8,0.7,0.6 -o bunny.prt --glb bunny_prt.glb\n  \
    shlight prt bake dragon.ply --mode shadowed --glossy --lmax 4 --samples 256 -o dragon.prt\n  \
    shlight prt bake data/meshes/bun_zipper_res4.ply --mode interreflected --backfaces black -o bunny_black.prt")]
pub struct BakeArgs {
    /// Mesh file (.obj, .ply, .gltf, .glb).
    mesh: PathBuf,
    /// Highest SH degree (0..=16; glossy 0..=8).
    #[arg(long, default_value_t = 4)]
    lmax: usize,
    /// Rays per vertex (diffuse pass; Owen-scrambled Sobol: 192 reach the error that 256
    /// stratified rays had, see BENCHMARKS.md).
    #[arg(long, default_value_t = shlight_transfer::bake::DEFAULT_SAMPLES)]
    samples: usize,
    /// unshadowed | shadowed | interreflected.
    #[arg(long, default_value = "shadowed")]
    mode: String,
    /// Interreflection bounces (interreflected mode; default 3 there).
    #[arg(long)]
    bounces: Option<usize>,
    /// Also bake glossy transfer matrices ((lmax+1)² × (lmax+1)² per vertex).
    #[arg(long)]
    glossy: bool,
    /// Rays per vertex of the glossy pass (whole sphere; default --samples).
    #[arg(long)]
    glossy_samples: Option<usize>,
    /// Albedo: one value (grey transfer) or r,g,b, each in [0,1]; default: the mesh's vertex
    /// colours if it has them, else 1.
    #[arg(long, allow_hyphen_values = true)]
    albedo: Option<String>,
    /// Seed of the stratified directions.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Back faces: two-sided (each vertex's back side baked too, and gathered where a ray meets a
    /// triangle from behind) or black (back faces reflect nothing).
    #[arg(long, value_enum, default_value = "two-sided")]
    backfaces: BackFacesKind,
    /// Ray-tracing backend: obvhs or embree (default: the fastest compiled in).
    #[arg(long)]
    backend: Option<String>,
    /// Merge vertices with identical positions when loading (relight --mesh then does the same).
    #[arg(long)]
    weld: bool,
    /// Ray origin offset in model units (default 1e-5 of the model's size).
    #[arg(long)]
    offset: Option<f32>,
    /// Also write the mesh with its transfer as a GLB (`_SH_T<j>` vertex attributes).
    #[arg(long)]
    glb: Option<PathBuf>,
    /// No progress bar and no summary.
    #[arg(short, long)]
    quiet: bool,
    /// Output .prt file.
    #[arg(short, long)]
    output: PathBuf,
}

/// Relight baked transfer under SH lighting: per-vertex exit radiance.
///
/// Diffuse: B = T · L per channel. With --view (glossy matrices needed): a normalized Phong lobe
/// of exponent --phong about the reflected view direction R = 2(N·V)N − V, e = Σ c_l (M L)_lm
/// y_lm(R); V points from the surface toward a distant viewer.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight prt bake data/meshes/bun_zipper_res4.ply -o bunny.prt\n  \
    shlight project data/probes/grace_probe.hdr --lmax 4 -o grace.json\n  \
    shlight prt relight bunny.prt grace.json -o bunny.npy\n  \
    shlight prt relight bunny.prt grace.json --rotate axis-angle:0,1,0,90 --mesh bunny.ply -o lit.ply\n  \
    shlight prt relight dragon.prt grace.json --view 0,0,1 --phong 16 --mesh dragon.ply -o glossy.glb\n\n\
--rotate forms (degrees; as everywhere in shlight): axis-angle:x,y,z,DEG | euler-zyz:A,B,C (Rz(A)Ry(B)Rz(C)) |\n  \
    quaternion:w,x,y,z | matrix:m00,...,m22 (row-major); short forms axis:, zyz:, quat:. The environment is turned by R.\n\
Output by extension: .npy (float32, shape (vertices, channels), mesh vertex order), .ply or\n\
.glb (vertex colours; need --mesh, checked against the transfer's mesh hash).")]
pub struct RelightArgs {
    /// The .prt file.
    prt: PathBuf,
    /// Radiance coefficient file (lmax at least the transfer's; 1 or matching channels).
    light: PathBuf,
    /// Rotate the lighting first (see below). Default: no rotation.
    #[arg(long, allow_hyphen_values = true)]
    rotate: Option<String>,
    /// Glossy: direction toward the viewer x,y,z.
    #[arg(long, allow_hyphen_values = true)]
    view: Option<String>,
    /// Glossy: Phong exponent of the normalized lobe (s+1)/(2π) cos^s.
    #[arg(long, default_value_t = 32.0)]
    phong: f64,
    /// Glossy: relight from this compressed .cpca instead of the .prt's matrices.
    #[arg(long)]
    cpca: Option<PathBuf>,
    /// The mesh (needed for .ply/.glb output).
    #[arg(long)]
    mesh: Option<PathBuf>,
    /// Output file (.npy, .ply or .glb).
    #[arg(short, long)]
    output: PathBuf,
}

/// Clustered PCA of the glossy matrices (Sloan et al. 2003): report the reconstruction error per
/// cluster count and PCA vector count, and optionally write one model as .cpca.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight prt bake data/meshes/bun_zipper_res4.ply --glossy --samples 64 -o glossy.prt\n  \
    shlight prt compress glossy.prt --clusters 8 --pca 4 -o glossy.cpca\n  \
    shlight prt compress dragon.prt --clusters 16,64,256 --pca 0,4,8,16      (report only)\n  \
    shlight prt compress dragon.prt --clusters 64 --pca 8 -o dragon.cpca\n\n\
The report (JSON on stdout, a table on stderr) gives, for each pair, the relative squared\n\
error Σ‖M − M̃‖² / Σ‖M‖² and the floats stored per matrix.")]
pub struct CompressArgs {
    /// The .prt file (baked with --glossy).
    prt: PathBuf,
    /// Cluster counts, comma-separated.
    #[arg(long, default_value = "64")]
    clusters: String,
    /// PCA vector counts, comma-separated.
    #[arg(long, default_value = "8")]
    pca: String,
    /// Passes of iterative CPCA (Sloan et al. 2003: reassign each matrix to the cluster whose
    /// mean and PCA vectors reconstruct it best, then redo those clusters' PCA), stopping early
    /// when nothing moves; 0 = static CPCA (clustering by distance to the means, one PCA per
    /// cluster). See docs/cpca.md.
    #[arg(long, default_value_t = 20)]
    iterations: usize,
    /// Write the model (needs one cluster count and one PCA count).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Write the mesh with its diffuse transfer as one GLB (`_SH_T<j>` vertex attributes), and with
/// --cpca its compressed glossy transfer (`_SH_CPCA_*` attributes and the cluster matrices; see
/// docs/formats.md). `shlight view` opens such a GLB.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight prt bake data/meshes/bun_zipper_res4.ply -o bunny.prt\n  \
    shlight prt export bunny.prt --mesh data/meshes/bun_zipper_res4.ply -o bunny_prt.glb\n  \
    shlight prt compress bunny.prt --clusters 32 --pca 6 -o bunny.cpca\n  \
    shlight prt export bunny.prt --mesh bunny.ply --cpca bunny.cpca -o bunny_prt.glb")]
pub struct ExportArgs {
    /// The .prt file.
    prt: PathBuf,
    /// The mesh it was baked on (checked against the hash).
    #[arg(long)]
    mesh: PathBuf,
    /// Also carry this CPCA compression of the .prt's glossy matrices (`shlight prt compress`).
    #[arg(long)]
    cpca: Option<PathBuf>,
    /// Output .glb.
    #[arg(short, long)]
    output: PathBuf,
}

/// Print a .prt file's header as JSON.
#[derive(clap::Args)]
#[command(after_help = "Example (from the repository root):\n  shlight prt bake data/meshes/bun_zipper_res4.ply -o bunny.prt\n  shlight prt info bunny.prt")]
pub struct InfoArgs {
    prt: PathBuf,
}

pub fn run(a: Args) -> Result<()> {
    match a.action {
        Action::Bake(b) => run_bake(b),
        Action::Relight(r) => run_relight(r),
        Action::Compress(c) => run_compress(c),
        Action::Export(e) => run_export(e),
        Action::Info(i) => run_info(i),
    }
}

fn load_mesh(path: &Path, weld: bool) -> Result<Mesh> {
    Mesh::load(path, &LoadOptions { weld }).map_err(|e| anyhow!("{e}"))
}

fn read_prt(path: &Path) -> Result<PrtFile> {
    PrtFile::read(path).map_err(|e| anyhow!("{e}"))
}

fn extension(p: &Path) -> String {
    p.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase()
}

fn run_bake(a: BakeArgs) -> Result<()> {
    let mode: Mode = a.mode.parse().map_err(|e: String| usage!("--mode: {e}"))?;
    let bounces = match (mode, a.bounces) {
        (Mode::Interreflected, b) => b.unwrap_or(3),
        (_, Some(b)) => bail_usage!("--bounces {b} needs --mode interreflected (mode is {})", mode.name()),
        (_, None) => 0,
    };
    if let Some(g) = &a.glb {
        if extension(g) != "glb" {
            bail_usage!("--glb {}: the file name must end in .glb", g.display());
        }
    }
    let backend = match &a.backend {
        Some(b) => b.parse::<Backend>().map_err(|e| usage!("--backend: {e}"))?,
        None => Backend::default(),
    };
    let mesh = load_mesh(&a.mesh, a.weld)?;
    let albedo = match &a.albedo {
        Some(s) => {
            let v = parse_float_list("--albedo", s)?;
            if let Some(x) = v.iter().find(|x| !(0.0..=1.0).contains(*x)) {
                bail_usage!("--albedo '{s}': {x} is outside [0, 1]");
            }
            Albedo::Constant(v.into_iter().map(|x| x as f32).collect())
        }
        None if mesh.albedo.is_some() => Albedo::Mesh,
        None => Albedo::Constant(vec![1.0]),
    };
    let opts = BakeOptions {
        lmax: a.lmax,
        mode,
        bounces,
        samples: a.samples,
        glossy: a.glossy,
        glossy_samples: a.glossy_samples,
        albedo,
        seed: a.seed,
        ray_offset: a.offset,
        welded: a.weld,
        backfaces: a.backfaces.into(),
        ..Default::default()
    };
    let tracer = mesh.tracer(backend).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
    let bar = TerminalBar::new(a.quiet);
    let r = bake(&mesh, tracer.as_ref(), &opts, &bar).map_err(|e| anyhow!("{}: {e}", a.mesh.display()))?;
    let bytes = r.prt.to_bytes().map_err(|e| anyhow!("{e}"))?;
    let glb = match &a.glb {
        Some(_) => Some(transfer_glb(&mesh, &r.prt, None).map_err(|e| anyhow!("{e}"))?),
        None => None,
    };
    // The .prt and the .glb are written all or nothing.
    let mut out = Outputs::new();
    out.stage(&a.output, &bytes)?;
    if let (Some(p), Some(g)) = (&a.glb, glb) {
        out.stage(p, &g)?;
    }
    out.commit()?;
    if !a.quiet {
        let s = &r.stats;
        eprintln!(
            "baked {} vertices ({} mode{}, back faces {}, lmax {}, {} channel(s)) with {} ({:.3} s BVH build)",
            mesh.positions.len(),
            mode.name(),
            if bounces > 0 { format!(", {bounces} bounces") } else { String::new() },
            opts.backfaces.name(),
            a.lmax,
            r.prt.channels(),
            tracer.name(),
            tracer.build_seconds()
        );
        if s.diffuse_rays > 0 {
            eprintln!(
                "  diffuse: {} rays in {:.2} s ({:.2} M rays/s), {:.1}% blocked, {:.2}% back faces",
                s.diffuse_rays,
                s.diffuse_seconds,
                s.diffuse_rays_per_second() / 1e6,
                100.0 * s.blocked_fraction,
                100.0 * s.back_face_fraction
            );
        }
        for (b, t) in s.bounce_seconds.iter().enumerate() {
            eprintln!("  bounce {}: {:.2} s ({} gather entries)", b + 1, t, s.gather_entries);
        }
        if s.glossy_rays > 0 {
            eprintln!("  glossy: {} rays in {:.2} s", s.glossy_rays, s.glossy_seconds);
        }
        eprintln!("  total {:.2} s; wrote {} ({} bytes)", s.total_seconds, a.output.display(), bytes.len());
    }
    Ok(())
}

fn run_relight(a: RelightArgs) -> Result<()> {
    let ext = extension(&a.output);
    if !matches!(ext.as_str(), "npy" | "ply" | "glb") {
        bail!("{}: the output must end in .npy, .ply or .glb", a.output.display());
    }
    if ext != "npy" && a.mesh.is_none() {
        bail_usage!("{}: .{ext} output needs the mesh (--mesh MESH)", a.output.display());
    }
    let prt = read_prt(&a.prt)?;
    let lmax = prt.header.lmax as usize;
    let light = read_coeffs(&a.light)?;
    let rotation = match &a.rotate {
        Some(s) => Some(ShRotation::from_matrix(lmax, &parse_rotation_spec(s).map_err(|e| usage!("--rotate: {e}"))?)?),
        None => None,
    };
    let lit = Lighting::new(&light.coeffs, lmax, rotation.as_ref()).map_err(|e| anyhow!("{}: {e}", a.light.display()))?;
    let mesh = match &a.mesh {
        Some(p) => {
            let m = load_mesh(p, prt.header.flags & FLAG_WELDED != 0)?;
            check_mesh(&m, &prt.header).map_err(|e| anyhow!("{} does not match {}: {e}", p.display(), a.prt.display()))?;
            Some(m)
        }
        None => None,
    };
    let mut out = Vec::new();
    let t = Instant::now();
    let channels = match &a.view {
        Some(v) => {
            let view = unit_view(parse_floats::<3>("--view", v)?).map_err(|e| usage!("--view: {e}"))?;
            let c = phong_factors(a.phong, lmax).map_err(|e| usage!("--phong: {e}"))?;
            match &a.cpca {
                Some(p) => {
                    let f = CpcaFile::read(p).map_err(|e| anyhow!("{e}"))?;
                    if f.mesh_hash != prt.header.mesh_hash || f.lmax as usize != lmax || f.vertices != prt.header.vertices {
                        bail!("{} was not compressed from {} (mesh hash, lmax or vertex count differ)", p.display(), a.prt.display());
                    }
                    f.relight(&lit, view, &c, &mut out).map_err(|e| anyhow!("{}: {e}", a.light.display()))?
                }
                None => GlossyRelighter::new(&prt)
                    .map_err(|e| anyhow!("{}: {e}", a.prt.display()))?
                    .relight(&lit, view, &c, &mut out)
                    .map_err(|e| anyhow!("{}: {e}", a.light.display()))?,
            }
        }
        None => {
            if a.cpca.is_some() {
                bail_usage!("--cpca needs --view (it holds glossy matrices)");
            }
            DiffuseRelighter::new(&prt).relight(&lit, &mut out).map_err(|e| anyhow!("{}: {e}", a.light.display()))?
        }
    };
    let secs = t.elapsed().as_secs_f64();
    let nv = prt.vertices();
    let bytes = match ext.as_str() {
        "npy" => npy_f32(&out, &[nv, channels]),
        "ply" => radiance_ply(mesh.as_ref().expect("checked"), &out, channels),
        _ => radiance_glb(mesh.as_ref().expect("checked"), &out, channels),
    };
    write_output(Some(&a.output), &bytes)?;
    eprintln!("relit {nv} vertices × {channels} channel(s) in {:.2} ms; wrote {}", secs * 1e3, a.output.display());
    Ok(())
}

fn parse_counts(what: &str, s: &str) -> Result<Vec<usize>> {
    s.split(',')
        .map(|t| t.trim().parse::<usize>().map_err(|_| anyhow!("{what}: '{t}' is not a non-negative integer (in '{s}')")))
        .collect()
}

fn run_compress(a: CompressArgs) -> Result<()> {
    let ks = parse_counts("--clusters", &a.clusters)?;
    let ns = parse_counts("--pca", &a.pca)?;
    if ks.contains(&0) {
        bail_usage!("--clusters: every count must be at least 1");
    }
    if a.output.is_some() && (ks.len() != 1 || ns.len() != 1) {
        bail!("-o writes one model: give one --clusters and one --pca value (several values are for the report only)");
    }
    let prt = read_prt(&a.prt)?;
    let (pts, dim) = cpca::points_of(&prt).map_err(|e| anyhow!("{}: {e}", a.prt.display()))?;
    if let Some(n) = ns.iter().find(|n| **n > dim) {
        bail_usage!("--pca {n} exceeds the matrix dimension {dim}");
    }
    let t = Instant::now();
    let rows = cpca::error_table(pts, dim, &ks, &ns, a.iterations).map_err(|e| anyhow!("{}: {e}", a.prt.display()))?;
    eprintln!("CPCA of {} matrices of {dim} floats ({:.1} s)", pts.len() / dim, t.elapsed().as_secs_f64());
    eprintln!("{:>9} {:>5} {:>14} {:>12}", "clusters", "pca", "rel. sq. error", "floats/matrix");
    for r in &rows {
        eprintln!("{:>9} {:>5} {:>14.4e} {:>12.1}", r.clusters, r.pca, r.relative_sq_error, r.floats_per_matrix);
    }
    let report = json!({
        "prt": a.prt.display().to_string(),
        "matrices": pts.len() / dim,
        "dimension": dim,
        "rows": rows.iter().map(|r| json!({"clusters": r.clusters, "pca": r.pca, "relative_sq_error": r.relative_sq_error, "floats_per_matrix": r.floats_per_matrix})).collect::<Vec<_>>(),
    });
    if let Some(out) = &a.output {
        let fit = cpca::fit(pts, dim, &CpcaOptions { clusters: ks[0], pca: ns[0], iterations: a.iterations }).map_err(|e| anyhow!("{}: {e}", a.prt.display()))?;
        write_output(Some(out), &CpcaFile::from_fit(&prt, &fit).to_bytes())?;
    }
    write_output(None, format!("{}\n", serde_json::to_string_pretty(&report)?).as_bytes())
}

fn run_export(a: ExportArgs) -> Result<()> {
    if extension(&a.output) != "glb" {
        bail!("{}: the output must end in .glb", a.output.display());
    }
    let prt = read_prt(&a.prt)?;
    let mesh = load_mesh(&a.mesh, prt.header.flags & FLAG_WELDED != 0)?;
    let cpca = match &a.cpca {
        Some(p) => {
            Some(CpcaFile::read(p).map_err(|e| anyhow!("{e}"))?)
        }
        None => None,
    };
    let glb = transfer_glb(&mesh, &prt, cpca.as_ref()).map_err(|e| anyhow!("{} does not match {}: {e}", a.mesh.display(), a.prt.display()))?;
    write_output(Some(&a.output), &glb)
}

fn run_info(a: InfoArgs) -> Result<()> {
    let f = read_prt(&a.prt)?;
    let h = &f.header;
    let v = json!({
        "lmax": h.lmax, "n_coeffs": h.n_coeffs(), "mode": h.mode.name(), "bounces": h.bounces,
        "vertices": h.vertices, "triangles": h.triangles, "channels": h.channels, "samples": h.samples,
        "glossy_channels": h.glossy_channels, "glossy_samples": h.glossy_samples, "seed": h.seed,
        "mesh_hash": format!("{:016x}", h.mesh_hash), "sampler": h.sampler, "flags": h.flags,
        "ray_offset": h.ray_offset, "albedo": h.albedo, "backfaces": h.backfaces().name(), "bytes": h.file_bytes(),
    });
    write_output(None, format!("{}\n", serde_json::to_string_pretty(&v)?).as_bytes())
}
