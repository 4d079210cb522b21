//! `shlight compare`: relative-error heat map and statistics of one image against a reference.
use crate::{bail_usage};
use crate::common::write_output;
use anyhow::{anyhow, Result};
use shlight_maps::io::{encode_image, output_format, read_image, ToneMap, WriteOptions};
use shlight_render::compare::{auto_range, compare, heat_map, percent_label, Mask};
use std::path::PathBuf;

/// Compare image A with the reference B pixel by pixel: the luminance error as a fraction of
/// B's brightest pixel (|Y_A − Y_B| / max Y_B, the figure to quote), the relative error
/// |Y_A − Y_B| / max(|Y_B|, 1% · max Y_B) (pixels darker than 1% of the peak are measured
/// against 1% of it), their means and maxima, the RMSE over all channels and the PSNR
/// (20 log10(peak/RMSE), peak = B's largest value). Statistics go to stdout as JSON; -o writes
/// the heat map of the relative error (viridis from 0 to --range, clamped above, with a colour
/// bar; ignored pixels dark grey).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight render data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --mode unshadowed --size 64 -o un.exr\n  \
    shlight render data/meshes/bun_zipper_res4.ply --light data/probes/grace_probe.hdr --mode shadowed --size 64 --coverage cov.png -o sh.exr\n  \
    shlight compare un.exr sh.exr --mask cov.png -o diff.png\n  \
    shlight compare shadowed.exr reference.exr -o diff.png\n  \
    shlight compare ir.pfm ref.pfm --mask coverage.png --range 0.05 -o diff.png\n  \
    shlight compare a.hdr b.hdr --mask all\n\n\
--mask: nonzero (default) ignores pixels that are exactly zero in both images (render with\n\
--background black); all compares every pixel; any other value is a coverage image (e.g. from\n\
`shlight render --coverage FILE`), compared where it is white (luminance > 0.5).\n\
Read linear images (.exr, .hdr, .pfm) for meaningful errors; PNGs are decoded from sRGB.")]
pub struct Args {
    /// The image to judge.
    a: PathBuf,
    /// The reference.
    b: PathBuf,
    /// Which pixels count: nonzero, all, or a coverage image file.
    #[arg(long, default_value = "nonzero")]
    mask: String,
    /// Top of the heat map's scale as a fraction (0.05 = 5%); default: a round number at the 99th
    /// percentile of the errors.
    #[arg(long)]
    range: Option<f64>,
    /// Heat map image (.png, .hdr, .exr, .pfm).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    if let Some(o) = &a.output {
        output_format(o).map_err(|e| anyhow!("{e}"))?;
    }
    if let Some(r) = a.range {
        if !(r > 0.0 && r.is_finite()) {
            bail_usage!("--range {r} must be a positive fraction (e.g. 0.05 for 5%)");
        }
    }
    let ia = read_image(&a.a).map_err(|e| anyhow!("{e}"))?;
    let ib = read_image(&a.b).map_err(|e| anyhow!("{e}"))?;
    let mask = match a.mask.as_str() {
        "nonzero" | "auto" => Mask::NonZero,
        "all" | "none" => Mask::All,
        path => Mask::Coverage(read_image(std::path::Path::new(path)).map_err(|e| anyhow!("--mask: {e}"))?),
    };
    let (stats, rel) = compare(&ia, &ib, &mask).map_err(|e| anyhow!("{} vs {}: {e}", a.a.display(), a.b.display()))?;
    let range = a.range.unwrap_or_else(|| auto_range(&rel));
    let mut json = stats.to_json();
    json["a"] = serde_json::json!(a.a.display().to_string());
    json["reference"] = serde_json::json!(a.b.display().to_string());
    json["heat_map_range"] = serde_json::json!(range);
    let heat = match &a.output {
        Some(o) => {
            let img = heat_map(&rel, ia.width(), ia.height(), range).map_err(|e| anyhow!("{e}"))?;
            let fmt = output_format(o).map_err(|e| anyhow!("{e}"))?;
            Some(encode_image(&img, fmt, &WriteOptions { exposure: 0.0, tone_map: ToneMap::Clamp, ..WriteOptions::default() }).map_err(|e| anyhow!("{}: {e}", o.display()))?)
        }
        None => None,
    };
    let pct = |v: f64| percent_label((v * 1e4).round() / 1e4);
    eprintln!(
        "{} vs {}: {} pixels ({} ignored): error vs peak: mean {}, max {}; relative error (floor 1% of peak): mean {}, max {} at ({}, {}); RMSE {:.4e}, PSNR {}",
        a.a.display(),
        a.b.display(),
        stats.pixels,
        stats.ignored,
        pct(stats.mean_vs_peak),
        pct(stats.max_vs_peak),
        percent_label((stats.mean_rel * 1e4).round() / 1e4),
        percent_label((stats.max_rel * 1e4).round() / 1e4),
        stats.max_at[0],
        stats.max_at[1],
        stats.rmse,
        if stats.psnr.is_finite() { format!("{:.2} dB", stats.psnr) } else { "∞ (identical)".into() }
    );
    if let (Some(o), Some(bytes)) = (&a.output, heat) {
        write_output(Some(o), &bytes)?;
        eprintln!("wrote {} (scale 0 to {})", o.display(), percent_label(range));
    }
    write_output(None, format!("{}\n", serde_json::to_string_pretty(&json)?).as_bytes())
}
