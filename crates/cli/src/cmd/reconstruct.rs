//! `shlight reconstruct`: render SH coefficients into an environment map, optionally comparing
//! the result with a source map. Also the image-output options `convert` shares.
use crate::{usage, bail_usage};
use crate::cmd::project::apply_window;
use crate::common::{layout_parser, Outputs, read_coeffs, write_output, ToneMapArg};
use anyhow::{anyhow, Result};
use serde_json::json;
use shlight_maps::io::{output_format, ExrPrecision, ToneMap, WriteOptions};
use shlight_maps::load::{encode_map, output_paths};
use shlight_maps::reconstruct::{compare, negative_fraction, render};
use shlight_maps::{EnvMap, Layout};
use std::path::{Path, PathBuf};

/// Image output options.
#[derive(clap::Args, Clone, Debug)]
pub struct ImageOutput {
    /// PNG only: exposure in stops (the image is multiplied by 2^STOPS before tone mapping).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub exposure: f32,
    /// PNG only: tone map before the sRGB encoding.
    #[arg(long, value_enum, default_value = "clamp", alias = "tonemap")]
    pub tone_map: ToneMapArg,
    /// EXR only: write half floats instead of 32-bit floats.
    #[arg(long)]
    pub half: bool,
}

impl ImageOutput {
    pub fn options(&self) -> Result<WriteOptions> {
        let tone_map: ToneMap = self.tone_map.into();
        if !self.exposure.is_finite() {
            bail_usage!("--exposure must be finite");
        }
        Ok(WriteOptions {
            exposure: self.exposure,
            tone_map,
            exr_precision: if self.half { ExrPrecision::Half } else { ExrPrecision::Float },
        })
    }

    /// Validate an output path for a layout before any work is done.
    pub fn check_paths(&self, path: &Path, layout: Layout) -> Result<()> {
        self.options()?;
        for p in output_paths(path, layout).map_err(|e| anyhow!("{e}"))? {
            output_format(&p).map_err(|e| anyhow!("{e}"))?;
        }
        Ok(())
    }
}

/// Encode every output image in memory, then write them all or nothing (a per-face pattern
/// gives six files).
pub fn write_map(map: &EnvMap, path: &Path, opts: &ImageOutput) -> Result<()> {
    let files = encode_map(map, path, &opts.options()?).map_err(|e| anyhow!("{e}"))?;
    let mut out = Outputs::new();
    for (p, bytes) in files {
        out.stage(&p, &bytes)?;
    }
    out.commit()
}

/// Render SH coefficients into an environment map image (f~ = Σ c_i y_i at every texel centre).
///
/// With --compare SRC, prints a JSON report to stdout: relative L2 error per channel and overall,
/// the maximum absolute error (and the source's maximum), each band's energy Σ_m c_lm², and the
/// fraction of the sphere (solid-angle weighted) where the reconstruction is negative (ringing),
/// measured on the output grid and on the source's texels. Without it, a negative fraction above
/// zero is reported on stderr.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight project data/probes/probulator_grace_latlong.hdr --lmax 8 -o grace.json\n  \
shlight reconstruct grace.json --to latlong --size 128x64 --compare data/probes/probulator_grace_latlong.hdr -o grace_sh.exr\n  \
shlight reconstruct grace.json --to latlong --size 512x256 -o grace_sh.exr\n  \
shlight reconstruct grace.json --to angular --size 512 --window dering -o grace_sh.png --exposure -3 \\\n      --compare data/probes/grace_probe.hdr\n  \
shlight reconstruct sky.json --to faces --size 64 -o sky_sh_{face}.hdr")]
pub struct Args {
    /// The coefficient file (1 or 3 channels).
    pub coeffs: PathBuf,
    /// Output layout.
    #[arg(long, value_parser = layout_parser(), ignore_case = true, alias = "layout")]
    pub to: Layout,
    /// Output size: WxH, or N (the face size for cube layouts, the height of a 2N×N lat-long,
    /// the diameter of a disc map).
    #[arg(long)]
    pub size: String,
    /// Window the coefficients first (see `shlight project --help`). Default: none.
    #[arg(long)]
    pub window: Option<String>,
    /// Compare with this source map (a path with {face} for six faces).
    #[arg(long, value_name = "SRC")]
    pub compare: Option<PathBuf>,
    /// Layout of the --compare map (default: from its aspect ratio).
    #[arg(long, value_parser = layout_parser(), ignore_case = true)]
    pub compare_layout: Option<Layout>,
    /// Sanitize the --compare map (see `shlight project --help`).
    #[arg(long)]
    pub sanitize: bool,
    #[command(flatten)]
    pub image: ImageOutput,
    /// Output image: .hdr, .exr, .pfm or .png (a pattern with {face} for --to faces).
    /// Radiance .hdr cannot hold negative values: they are written as 0.
    #[arg(short, long)]
    pub output: PathBuf,
}

pub fn run(a: Args) -> Result<()> {
    let (w, h) = a.to.parse_size(&a.size).map_err(|e| usage!("--size: {e}"))?;
    a.image.check_paths(&a.output, a.to)?;
    let file = read_coeffs(&a.coeffs)?;
    let (coeffs, window) = apply_window(file.coeffs, a.window.as_deref())?;
    let source = match &a.compare {
        Some(p) => {
            let input = crate::cmd::project::MapInput { input: Some(p.clone()), layout: a.compare_layout, faces: None, sanitize: a.sanitize };
            Some((input.name(), input.load()?))
        }
        None => None,
    };
    let out = render(&coeffs, a.to, w, h).map_err(|e| anyhow!("{}: {e}", a.coeffs.display()))?;
    let neg = negative_fraction(&coeffs, &out).map_err(|e| anyhow!("{e}"))?;
    write_map(&out, &a.output, &a.image)?;
    eprintln!("wrote {}: the reconstruction at lmax {}, {} {w}x{h}", a.output.display(), coeffs.lmax(), out.layout());
    match source {
        None => {
            if neg > 0.0 {
                eprintln!("shlight: the reconstruction is negative on {:.3}% of the sphere (ringing; try --window)", 100.0 * neg);
            }
        }
        Some((name, src)) => {
            let c = compare(&coeffs, &src).map_err(|e| anyhow!("{e}"))?;
            let bands: Vec<Vec<f64>> = (0..=coeffs.lmax()).map(|l| coeffs.band_energy(l)).collect();
            let report = json!({
                "coefficients": a.coeffs.display().to_string(),
                "source": name,
                "lmax": coeffs.lmax(),
                "window": window,
                "rel_l2": c.rel_l2,
                "rel_l2_all": c.rel_l2_all,
                "max_abs_error": c.max_abs_error,
                "max_abs_source": c.max_abs_source,
                "band_energy": bands,
                "negative_fraction": neg,
                "negative_fraction_source_grid": c.negative_fraction,
            });
            let text = serde_json::to_string_pretty(&report)? + "\n";
            write_output(None, text.as_bytes())?;
        }
    }
    Ok(())
}
