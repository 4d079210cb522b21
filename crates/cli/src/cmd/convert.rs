//! `shlight convert`: resample an environment map from any layout into any other.
use crate::{usage};
use crate::cmd::project::{progress_bar, MapInput};
use crate::common::layout_parser;
use crate::cmd::reconstruct::{write_map, ImageOutput};
use anyhow::{anyhow, Result};
use shlight_maps::convert::{resample_with_progress, DEFAULT_SUPERSAMPLE};
use shlight_maps::Layout;
use std::path::PathBuf;

/// Resample an environment map into another layout (and size).
///
/// Each output texel is the solid-angle-weighted mean of K×K regularly spaced subsamples over its
/// footprint, each a bilinear look-up in the source, so the map's integral (and its SH
/// projection) is kept. Cube layouts look up within faces (clamped at face edges).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight convert data/probes/grace_cross.hdr --to latlong --size 256x128 -o grace_latlong.exr\n  \
shlight convert data/probes/grace_probe.hdr --to latlong --size 1024x512 -o grace_latlong.exr\n  \
shlight convert data/probes/grace_cross.hdr --to faces --size 256 -o grace_{face}.hdr\n  \
shlight convert env.exr --to vcross --size 256 -o env_cross.png --exposure -2 --tone-map aces")]
pub struct Args {
    #[command(flatten)]
    pub map: MapInput,
    /// Output layout.
    #[arg(long, value_parser = layout_parser(), ignore_case = true)]
    pub to: Layout,
    /// Output size: WxH, or N (the face size for cube layouts, the height of a 2N×N lat-long,
    /// the diameter of a disc map).
    #[arg(long)]
    pub size: String,
    /// Subsamples per output texel side (K×K per texel).
    #[arg(long, default_value_t = DEFAULT_SUPERSAMPLE)]
    pub supersample: usize,
    #[command(flatten)]
    pub image: ImageOutput,
    /// Output image: .hdr, .exr, .pfm or .png (a pattern with {face} for --to faces).
    #[arg(short, long)]
    pub output: PathBuf,
}

pub fn run(a: Args) -> Result<()> {
    let (w, h) = a.to.parse_size(&a.size).map_err(|e| usage!("--size: {e}"))?;
    // Check the output path (extension, {face}) before reading anything.
    a.image.check_paths(&a.output, a.to)?;
    let src = a.map.load()?;
    // A bar over the output rows (six faces of h rows each for `faces`), on a terminal only.
    let rows = if a.to == Layout::Faces { 6 * h } else { h };
    let bar = progress_bar(rows, "converting");
    let cb = |n: usize| {
        if let Some(b) = &bar {
            b.inc(n as u64);
        }
    };
    let out = resample_with_progress(&src, a.to, w, h, a.supersample, Some(&cb)).map_err(|e| anyhow!("{e}"))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    write_map(&out, &a.output, &a.image)?;
    eprintln!("wrote {}: {} {w}x{h}", a.output.display(), out.layout());
    Ok(())
}
