//! `shlight irradiance`: irradiance environment maps (Ramamoorthi & Hanrahan 2001) from a map or
//! from radiance coefficients, the brute-force reference, and the comparison of the two.
use crate::{usage, bail_usage};
use crate::cmd::reconstruct::{self, ImageOutput};
use crate::common::{layout_names, read_coeffs, write_output, write_result, ToneMapArg};
use anyhow::{anyhow, bail, Context, Result};
use serde_json::json;
use shlight_maps::brute_force::{diffuse_convolution, MapTexels, TexelSet, NORMAL_TILE};
use shlight_transfer::progress::{Progress, TerminalBar};
use shlight_maps::io::output_format;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::irradiance::{irradiance_coeffs, quadratic_form, relative_error, ErrorStats, LUMINANCE};
use shlight_sh::zonal::clamped_cosine_factors;
use shlight_sh::{ShCoeffs, MAX_LMAX};
use std::path::{Path, PathBuf};

/// Irradiance E(n) = ∫ L(ω) max(n·ω, 0) dω of an environment: SH coefficients E_lm = Â_l L_lm,
/// the irradiance map itself, the brute-force reference, or the error of SH against it.
///
/// Default: write the irradiance coefficients (quantity "irradiance", lmax 2 unless --lmax) and,
/// under the extra key "quadratic_form", the 4×4 matrix M of E(n) = nᵀ M n with n = (x, y, z, 1)
/// for each channel (Ramamoorthi & Hanrahan 2001, eq. 12; bands 0..2 only).
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight irradiance data/probes/grace_probe.hdr -o grace_irr.json\n  \
    shlight irradiance env.json --lmax 4 -o irr4.json\n  \
    shlight irradiance grace_probe.hdr --to latlong --size 256x128 -o grace_irr.hdr\n  \
    shlight irradiance grace_probe.hdr --to latlong --size 256x128 --exposure -3 --tone-map aces -o grace_irr.png\n  \
    shlight irradiance grace_probe.hdr --reference --size 128x64 -o grace_ref.exr\n  \
    shlight irradiance grace_probe.hdr --compare\n\n\
Errors (--compare): of the luminance (Rec. 709) at each normal of the grid (--to/--size, default\n\
latlong 128x64), relative |E_sh − E_ref| / E_ref and as a fraction of the peak, |E_sh − E_ref| / max E_ref\n\
(R&H's normalization); means are weighted by each normal's solid angle.")]
pub struct Args {
    /// Environment map (.hdr, .exr, .pfm, .png, …) or radiance coefficient file (.json).
    input: PathBuf,
    /// Layout of the input map (default: from its aspect ratio; 1:1 is angular). Six faces: give
    /// INPUT as a pattern with {face} (px, nx, py, ny, pz, nz).
    #[arg(long, value_parser = layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// Set NaN/Inf and negative texels to zero instead of failing.
    #[arg(long)]
    sanitize: bool,
    /// Highest degree of the irradiance (any; 2 is the 9-term approximation).
    #[arg(long, default_value_t = 2)]
    lmax: usize,
    /// Write an irradiance environment map in this layout instead of coefficients (needs -o IMAGE).
    #[arg(long, value_name = "LAYOUT", value_parser = layout_names(), ignore_case = true, alias = "map")]
    to: Option<String>,
    /// Size of the written map or of the grid of normals: WxH, or N (see `shlight project --help`).
    #[arg(long)]
    size: Option<String>,
    /// Write the brute-force irradiance map (exact sum over every texel) instead of SH.
    #[arg(long, conflicts_with = "compare")]
    reference: bool,
    /// Print the mean and max relative error of SH against brute force for several lmax, and the
    /// energy per band.
    #[arg(long)]
    compare: bool,
    /// The lmax values --compare reports.
    #[arg(long, default_value = "1,2,4,6,8", value_name = "L,L,…")]
    compare_lmax: String,
    /// --compare output as JSON instead of a table.
    #[arg(long, requires = "compare")]
    json: bool,
    /// Output file (default: stdout for coefficients and reports; images need a file).
    #[arg(short, long)]
    output: Option<PathBuf>,
    #[command(flatten)]
    image: ImageOutput,
}

fn is_coeffs_file(p: &Path) -> bool {
    p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// Read an environment map (a `{face}` pattern for six faces) and check its texels (NaN, Inf
/// and negative values are an error unless `sanitize`); errors name the file.
pub fn load_map(path: &Path, layout: Option<&str>, sanitize: bool) -> Result<EnvMap> {
    let layout: Option<Layout> = layout.map(|l| l.parse().map_err(|e| usage!("--layout: {e}"))).transpose()?;
    let mut map = shlight_maps::load::load_map(path, layout).map_err(|e| anyhow!("{e}"))?;
    let rep = shlight_maps::sanitize::sanitize(&mut map, sanitize).map_err(|e| anyhow!("{}", e.with_file(path)))?;
    if let Some(m) = rep.message(&path.display().to_string(), "--sanitize") {
        eprintln!("shlight: {m}");
    }
    Ok(map)
}

/// Pack a map's texels for the brute-force sum; errors name the file.
pub fn pack_texels(path: &Path, map: &EnvMap) -> Result<TexelSet> {
    TexelSet::from_envmap(map).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// Radiance coefficients of the input (projected at `lmax` when it is a map).
fn input_radiance(a: &Args, lmax: usize, map: Option<&EnvMap>) -> Result<(ShCoeffs, String)> {
    let source = a.input.display().to_string();
    if let Some(m) = map {
        let c = project(m, &ProjectOptions::new(lmax)).map_err(|e| anyhow!("{}: {e}", a.input.display()))?;
        return Ok((c, source));
    }
    let f = read_coeffs(&a.input)?;
    if f.quantity != "radiance" {
        bail!("{}: holds \"{}\", but irradiance is computed from radiance coefficients", a.input.display(), f.quantity);
    }
    Ok((f.coeffs, f.source.unwrap_or(source)))
}

/// The layout and size of an output map or grid of normals (default latlong 128x64).
fn grid(a: &Args) -> Result<(Layout, usize, usize)> {
    let layout: Layout = match &a.to {
        Some(l) => l.parse().map_err(|e| usage!("--to: {e}"))?,
        None => Layout::LatLong,
    };
    let (w, h) = match &a.size {
        Some(s) => layout.parse_size(s).map_err(|e| usage!("--size: {e}"))?,
        None if a.to.is_none() => (128, 64),
        None => bail_usage!("--to {} needs --size WxH (or N)", layout),
    };
    Ok((layout, w, h))
}

/// Write an irradiance map with the image options (every file encoded first, so a failure writes
/// nothing), say what was written, and warn when a PNG would clip: irradiance is about π times the
/// radiance, so at exposure 0 most of a probe's irradiance map is above 1.
fn write_map(map: &EnvMap, path: &Path, image: &ImageOutput, what: &str) -> Result<()> {
    reconstruct::write_map(map, path, image)?;
    let (w, h) = map.size();
    eprintln!("wrote {}: {what}, {} {w}x{h}", path.display(), map.layout());
    let is_png = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if is_png && image.tone_map == ToneMapArg::Clamp {
        let gain = image.exposure.exp2();
        let (mut clipped, mut total, mut peak) = (0usize, 0usize, 0.0f32);
        for img in map.images() {
            for px in img.data().chunks_exact(3) {
                let m = px[0].max(px[1]).max(px[2]);
                peak = peak.max(m);
                total += 1;
                clipped += usize::from(m * gain > 1.0);
            }
        }
        if total > 0 && clipped * 10 > total && peak > 0.0 {
            eprintln!(
                "shlight: note: {}: {:.0}% of the texels are above 1 at --exposure {} and clip to white; --exposure {:.2} maps the brightest to 1, or use --tone-map reinhard|aces",
                path.display(),
                100.0 * clipped as f64 / total as f64,
                image.exposure,
                -(peak as f64).log2()
            );
        }
    }
    Ok(())
}

/// The image output path, checked (extension, and a `{face}` pattern for the faces layout).
fn image_output(a: &Args) -> Result<&Path> {
    match a.output.as_deref() {
        Some(p) if p.as_os_str() != "-" => {
            let (layout, _, _) = grid(a)?;
            for q in shlight_maps::load::output_paths(p, layout).map_err(|e| anyhow!("{e}"))? {
                output_format(&q).map_err(|e| anyhow!("{e}"))?;
            }
            Ok(p)
        }
        _ => bail!("an image output needs -o FILE (.hdr, .exr, .pfm or .png)"),
    }
}

pub fn run(a: Args) -> Result<()> {
    if a.lmax > MAX_LMAX {
        bail_usage!("--lmax {} is out of range (supported: 0..={MAX_LMAX})", a.lmax);
    }
    let is_json = is_coeffs_file(&a.input);
    if is_json && (a.reference || a.compare) {
        bail!(
            "{}: --reference and --compare need an environment map (the brute-force sum runs over its texels), not coefficients",
            a.input.display()
        );
    }
    if a.reference && a.size.is_none() {
        bail_usage!("--reference needs --size WxH (the grid of normals of the output map)");
    }
    // Validate the output and the grid before the expensive work.
    if a.reference || a.to.is_some() {
        image_output(&a)?;
        a.image.options()?;
    } else if a.image.exposure != 0.0 || a.image.tone_map != ToneMapArg::Clamp || a.image.half {
        bail_usage!("--exposure, --tone-map and --half apply to the image outputs only (--to LAYOUT or --reference, with -o IMAGE)");
    }
    if a.reference || a.to.is_some() || a.compare {
        grid(&a)?;
    }
    let map = if is_json { None } else { Some(load_map(&a.input, a.layout.as_deref(), a.sanitize)?) };

    if a.compare {
        return compare(&a, map.as_ref().expect("checked"));
    }
    if a.reference {
        let (layout, w, h) = grid(&a)?;
        let map = map.as_ref().expect("checked");
        let set = pack_texels(&a.input, map)?;
        let mut out = EnvMap::blank(layout, w, h).map_err(|e| usage!("--to/--size: {e}"))?;
        let normals = MapTexels::of(&out);
        normals.fill(&mut out, &brute_force_irradiance(&set, &normals.dirs)).map_err(|e| anyhow!("{e}"))?;
        return write_map(&out, image_output(&a)?, &a.image, "brute-force irradiance");
    }
    let (radiance, source) = input_radiance(&a, a.lmax, map.as_ref())?;
    let irr = irradiance_coeffs(&radiance, a.lmax)?;
    if a.to.is_some() {
        let (layout, w, h) = grid(&a)?;
        let mut out = EnvMap::blank(layout, w, h).map_err(|e| usage!("--to/--size: {e}"))?;
        let texels = MapTexels::of(&out);
        let mut e = vec![0.0; texels.len() * irr.channels()];
        if irr.channels() != 3 {
            bail!("{}: an irradiance map needs RGB coefficients (3 channels), got {}", a.input.display(), irr.channels());
        }
        irr.eval_batch(&texels.dirs, &mut e)?;
        texels.fill(&mut out, &e).map_err(|e| anyhow!("{e}"))?;
        let what = format!("irradiance from SH at lmax {}", a.lmax);
        return write_map(&out, image_output(&a)?, &a.image, &what);
    }
    let mut file = CoeffsFile::new(irr, "irradiance");
    file.source = Some(source);
    let ms = quadratic_form(&radiance);
    file.extra.insert(
        "quadratic_form".into(),
        json!({
            "definition": "E(n) = n^T M n with n = (x, y, z, 1) and unit (x, y, z); one symmetric 4x4 matrix per channel, row-major; bands 0..2 of the irradiance (Ramamoorthi & Hanrahan 2001, eq. 12)",
            "matrices": ms,
        }),
    );
    file.extra.insert("irradiance_from_radiance".into(), json!("E_lm = A_l L_lm, A_l = clamped-cosine convolution factors (pi, 2pi/3, pi/4, 0, -pi/24, ...)"));
    write_result(a.output.as_deref(), file.to_json_string().as_bytes(), "irradiance coefficients with their quadratic forms")
}

/// The brute-force irradiance at `normals` (RGB, row-major), in slices of normals so that a bar on
/// a terminal shows how far the exact sum over every texel has got (it runs for seconds to
/// minutes: texels × normals).
fn brute_force_irradiance(set: &TexelSet, normals: &[[f64; 3]]) -> Vec<f64> {
    // 64 tiles of NORMAL_TILE normals per slice: enough parallel work for each slice.
    let slice = 64 * NORMAL_TILE;
    let bar = TerminalBar::new(false);
    bar.stage("brute force", normals.len() as u64, "normals");
    let mut e = Vec::with_capacity(normals.len() * 3);
    for part in normals.chunks(slice) {
        e.extend(diffuse_convolution(set, part));
        bar.advance(part.len() as u64);
    }
    bar.finish_stage();
    e
}

/// Band energies `Σ_m c_lm²` of the luminance of RGB coefficients (or of channel 0).
fn luminance_band_energy(c: &ShCoeffs, l: usize) -> f64 {
    let mut e = 0.0;
    for i in l * l..(l + 1) * (l + 1) {
        let row = c.coeff(i);
        let y = if row.len() == 3 { LUMINANCE.iter().zip(row).map(|(w, v)| w * v).sum() } else { row[0] };
        e += y * y;
    }
    e
}

fn compare(a: &Args, map: &EnvMap) -> Result<()> {
    let mut lmaxes: Vec<usize> = Vec::new();
    for t in a.compare_lmax.split(',') {
        let l: usize = t.trim().parse().map_err(|_| usage!("--compare-lmax: '{t}' is not a non-negative integer"))?;
        if l > MAX_LMAX {
            bail_usage!("--compare-lmax: {l} is out of range (supported: 0..={MAX_LMAX})");
        }
        lmaxes.push(l);
    }
    let top = *lmaxes.iter().max().ok_or_else(|| usage!("--compare-lmax is empty"))?;
    let (layout, w, h) = grid(a)?;
    let set = pack_texels(&a.input, map)?;
    let normals = MapTexels::of(&EnvMap::blank(layout, w, h).map_err(|e| usage!("--to/--size: {e}"))?);
    let t0 = std::time::Instant::now();
    let reference = brute_force_irradiance(&set, &normals.dirs);
    let t_ref = t0.elapsed().as_secs_f64();
    let radiance = project(map, &ProjectOptions::new(top.max(8))).map_err(|e| anyhow!("{}: {e}", a.input.display()))?;
    let mut rows: Vec<(usize, ErrorStats)> = Vec::new();
    let mut sh = vec![0.0; reference.len()];
    for &l in &lmaxes {
        irradiance_coeffs(&radiance, l)?.eval_batch(&normals.dirs, &mut sh)?;
        rows.push((l, relative_error(&sh, &reference, 3, &normals.solid_angles)?));
    }
    let bands = radiance.lmax().min(8);
    let factors = clamped_cosine_factors(bands);
    let rad_e: Vec<f64> = (0..=bands).map(|l| luminance_band_energy(&radiance, l)).collect();
    let irr_e: Vec<f64> = (0..=bands).map(|l| rad_e[l] * factors[l] * factors[l]).collect();
    let (rad_tot, irr_tot) = (rad_e.iter().sum::<f64>(), irr_e.iter().sum::<f64>());
    let (mw, mh) = map.size();
    let text = if a.json {
        let v = json!({
            "input": a.input.display().to_string(),
            "layout": map.layout().name(),
            "size": [mw, mh],
            "texels": set.len(),
            "normals": {"layout": layout.name(), "size": [w, h], "count": normals.len()},
            "brute_force_seconds": t_ref,
            "errors": rows.iter().map(|(l, s)| json!({
                "lmax": l, "mean": s.mean, "max": s.max, "max_at": normals.dirs[s.argmax],
                "mean_vs_peak": s.mean_vs_peak, "max_vs_peak": s.max_vs_peak
            })).collect::<Vec<_>>(),
            "band_energy": (0..=bands).map(|l| json!({
                "l": l, "radiance": rad_e[l], "radiance_fraction": rad_e[l] / rad_tot,
                "irradiance": irr_e[l], "irradiance_fraction": irr_e[l] / irr_tot
            })).collect::<Vec<_>>(),
        });
        serde_json::to_string_pretty(&v)? + "\n"
    } else {
        let mut s = format!(
            "{}: {} {mw}x{mh}, {} texels; brute force at {} normals ({} {w}x{h}) in {:.2} s\n\
             error of the SH irradiance (luminance) vs brute force, means weighted by solid angle:\n\
             relative |E_sh-E|/E (mean, max, where) and as a fraction of the peak irradiance |E_sh-E|/max E\n\
             lmax  terms     mean       max  max at normal              mean/peak  max/peak\n",
            a.input.display(),
            map.layout(),
            set.len(),
            normals.len(),
            layout,
            t_ref
        );
        for (l, st) in &rows {
            let n = normals.dirs[st.argmax];
            s += &format!(
                "{l:>4}  {:>5}  {:>6.3}%  {:>7.3}%  ({:+.3}, {:+.3}, {:+.3})  {:>8.3}%  {:>7.3}%\n",
                (l + 1) * (l + 1),
                100.0 * st.mean,
                100.0 * st.max,
                n[0],
                n[1],
                n[2],
                100.0 * st.mean_vs_peak,
                100.0 * st.max_vs_peak
            );
        }
        s += "energy per band (luminance, Σ_m c_lm²), as a fraction of bands 0..";
        s += &format!("{bands}:\n   l  radiance  irradiance\n");
        for l in 0..=bands {
            s += &format!("{l:>4}  {:>7.4}%  {:>9.5}%\n", 100.0 * rad_e[l] / rad_tot, 100.0 * irr_e[l] / irr_tot);
        }
        s
    };
    write_output(a.output.as_deref(), text.as_bytes()).context("writing the comparison")
}
