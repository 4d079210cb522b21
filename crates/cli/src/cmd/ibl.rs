//! `shlight ibl`: prefiltered image-based lighting for split-sum GGX shading (specular cube mip
//! chain, DFG table, irradiance SH) as KTX2, PNG/EXR faces or a complete glTF
//! `EXT_lights_image_based` document.
use crate::cmd::project::MapInput;
use crate::common::Outputs;
use crate::usage;
use anyhow::{anyhow, Context, Result};
use shlight_export::ibl::{self, dfg, output, Choice, PrefilterOptions};
use shlight_export::ktx2::Ktx2Format;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// specular.ktx2 (cube map, every mip) and dfg.ktx2 (R16G16_SFLOAT).
    Ktx2,
    /// specular_m{k}_{px,nx,py,ny,pz,nz}.png, RGBD (rgb = (png/255)^2.2 / (alpha/255)).
    Png,
    /// specular_m{k}_{face}.exr, 32-bit float.
    Exr,
    /// ibl.gltf with RGBD PNG faces ibl_m{k}_{face}.png (EXT_lights_image_based).
    Gltf,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum KtxTexel {
    /// R16G16B16A16_SFLOAT (A = 1).
    Rgba16f,
    /// B10G11R11_UFLOAT_PACK32.
    B10g11r11,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// SH convolution where its estimated error is within target, filtered quadrature elsewhere.
    Auto,
    /// Filtered polar quadrature of the lobe for every mip.
    Quadrature,
    /// Křivánek–Colbert filtered importance sampling (--samples per texel) for every mip.
    Sampling,
    /// Plain importance sampling of the full-resolution source (benchmark baseline).
    Plain,
}

/// Prefiltered image-based lighting for split-sum GGX (Karis 2013).
///
/// Writes into DIR the radiance cube mip chain prefiltered with GGX (mip k of M at roughness
/// k/(M−1), α = roughness²; mip 0 is the map itself), the DFG table (A, B for F0·A + B with
/// Smith's height-correlated G; texel (i, j) at n·v = (i+½)/W, roughness = (j+½)/H) and the
/// irradiance SH (irradiance.json, E_lm = Â_l L_lm, lmax 2). Blurry mips come from the map's SH
/// convolved with the lobe (frequency space), sharp ones from a filtered quadrature of the lobe's
/// core with its tail in SH; each mip's choice and time are printed to stderr. Faces are +X −X +Y −Y +Z −Z in the
/// OpenGL/KTX orientation in shlight's frame, except in the glTF document (see docs/formats.md,
/// "Image-based lighting").
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  shlight ibl data/probes/probulator_grace_latlong.hdr -o grace_ibl\n  \
shlight ibl data/probes/grace_cross.hdr -o grace_ibl --size 128 --format ktx2,gltf,png --ktx2-texel b10g11r11\n\n\
Defaults: --size 256, --mips log2(size)+1 (down to 1x1), --format ktx2, --ktx2-texel rgba16f, --dfg-size 128,\n\
--samples 128, --source-size: the input's resolution as a cube (at least --size, a power of two), --method auto.")]
pub struct Args {
    #[command(flatten)]
    pub map: MapInput,
    /// Output directory (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Face size of mip 0 (a power of two).
    #[arg(long, default_value_t = 256)]
    pub size: usize,
    /// Number of mips (1..=log2(size)+1); default: down to 1x1.
    #[arg(long)]
    pub mips: Option<usize>,
    /// What to write (comma-separated): ktx2, png, exr, gltf.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "ktx2")]
    pub format: Vec<Format>,
    /// Texel format of specular.ktx2.
    #[arg(long, value_enum)]
    pub ktx2_texel: Option<KtxTexel>,
    /// Size of the DFG table (square).
    #[arg(long, default_value_t = dfg::DEFAULT_SIZE)]
    pub dfg_size: usize,
    /// Importance samples per texel of --method sampling.
    #[arg(long, default_value_t = ibl::DEFAULT_SAMPLES)]
    pub samples: u32,
    /// Face size of the source cube the samples read (a power of two >= --size).
    #[arg(long)]
    pub source_size: Option<usize>,
    /// The light's name in the glTF document.
    #[arg(long, default_value = "shlight")]
    pub name: String,
    /// How mips above 0 are built.
    #[arg(long, value_enum, default_value = "auto")]
    pub method: MethodArg,
    /// Samples per texel of --method plain.
    #[arg(long, hide = true, default_value_t = 2048)]
    pub plain_samples: u32,
}

pub fn run(a: Args) -> Result<()> {
    if !a.size.is_power_of_two() || a.size > 4096 {
        return Err(usage!("--size must be a power of two up to 4096, got {}", a.size));
    }
    if a.ktx2_texel.is_some() && !a.format.contains(&Format::Ktx2) {
        return Err(usage!("--ktx2-texel applies to --format ktx2 only"));
    }
    if a.samples != ibl::DEFAULT_SAMPLES && a.method != MethodArg::Sampling {
        return Err(usage!("--samples is used by --method sampling only (--method plain takes --plain-samples)"));
    }
    if a.plain_samples != 2048 && a.method != MethodArg::Plain {
        return Err(usage!("--plain-samples is used by --method plain only"));
    }
    if a.dfg_size == 0 || a.dfg_size > 1024 {
        return Err(usage!("--dfg-size must be 1..=1024, got {}", a.dfg_size));
    }
    let t0 = Instant::now();
    let map = a.map.load()?;
    let mut opts = PrefilterOptions::new(a.size, &map);
    if let Some(m) = a.mips {
        opts.levels = m;
    }
    if let Some(s) = a.source_size {
        opts.source_size = s;
    }
    opts.samples = a.samples;
    opts.plain_samples = a.plain_samples;
    opts.choice = match a.method {
        MethodArg::Auto => Choice::Auto,
        MethodArg::Quadrature => Choice::Quadrature,
        MethodArg::Sampling => Choice::Sampling,
        MethodArg::Plain => Choice::Plain,
    };
    let name = a.map.name();
    let t = Instant::now();
    let chain = ibl::prefilter(&map, &opts).map_err(|e| usage_or_failure(&e.to_string(), &name))?;
    let t_chain = t.elapsed().as_secs_f64();
    for (k, l) in chain.levels.iter().enumerate() {
        let mut detail = match (l.sh_lmax, l.sh_estimate) {
            (Some(lmax), Some(e)) => format!(" (lmax {lmax}, estimated error {:.2} %)", 100.0 * e),
            (None, Some(e)) => format!(" (SH estimate {:.2} % over target)", 100.0 * e),
            _ => String::new(),
        };
        if let Some((lmax, e)) = l.tail {
            detail.push_str(&format!(" (tail in SH to lmax {lmax}, estimated error {:.1e} %)", 100.0 * e));
        }
        eprintln!("shlight: mip {k}: {0}x{0}, roughness {1:.3}: {2}{detail}, {3:.3} s", l.size(), l.roughness, l.method.name(), l.seconds);
    }
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let err = |e: shlight_export::ExportError| anyhow!("{name}: {e}");
    if a.format.contains(&Format::Ktx2) {
        let texel = match a.ktx2_texel.unwrap_or(KtxTexel::Rgba16f) {
            KtxTexel::Rgba16f => Ktx2Format::Rgba16Float,
            KtxTexel::B10g11r11 => Ktx2Format::B10G11R11Ufloat,
        };
        files.push(("specular.ktx2".into(), output::specular_ktx2(&chain, texel).map_err(err)?));
        files.push(("dfg.ktx2".into(), output::dfg_ktx2(a.dfg_size).map_err(err)?));
    }
    if a.format.contains(&Format::Png) {
        files.extend(output::png_faces(&chain, "specular").map_err(err)?);
    }
    if a.format.contains(&Format::Exr) {
        files.extend(output::exr_faces(&chain, "specular").map_err(err)?);
    }
    if a.format.contains(&Format::Gltf) {
        let doc = shlight_export::gltf::ibl_document(&chain, &a.name, "ibl").map_err(err)?;
        files.push(("ibl.gltf".into(), doc.gltf.into_bytes()));
        files.extend(doc.images);
    }
    files.push(("irradiance.json".into(), output::irradiance_json(&chain).map_err(err)?.into_bytes()));
    std::fs::create_dir_all(&a.output).with_context(|| format!("cannot create {}", a.output.display()))?;
    let mut out = Outputs::new();
    for (file, bytes) in &files {
        out.stage(&a.output.join(file), bytes)?;
    }
    out.commit()?;
    eprintln!(
        "shlight: wrote {} files to {} (prefilter {t_chain:.2} s, total {:.2} s)",
        files.len(),
        a.output.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Option values the library refuses (sizes, mips) are usage errors; anything else a failure.
fn usage_or_failure(msg: &str, name: &str) -> anyhow::Error {
    if msg.contains("must be") || msg.contains("mips") || msg.contains("samples") {
        usage!("{msg} (--size, --mips, --source-size, --samples)")
    } else {
        anyhow!("{name}: {msg}")
    }
}
