//! `shlight render-sphere`: the comparison figures of R&H 2001 on a sphere.
use crate::{usage, bail_usage};
use crate::cmd::irradiance::{load_map, pack_texels};
use crate::common::{layout_names, Outputs, read_coeffs, write_output, ToneMapArg};
use anyhow::{anyhow, bail, Result};
use shlight_maps::io::{encode_image, output_format, ToneMap, WriteOptions};
use shlight_maps::{project, EnvMap, Image, ProjectOptions};
use shlight_render::figures::{auto_exposure, difference, diffuse_reference, diffuse_sh, mirror_lookup, mirror_sh};
use shlight_render::GBuffer;
use shlight_sh::window::WindowSpec;
use shlight_sh::{ShCoeffs, MAX_LMAX};
use std::path::{Path, PathBuf};

/// Render a sphere lit by an environment: diffuse with brute-force irradiance, diffuse with SH,
/// their difference, or a mirror sphere showing the environment (the map, or its SH
/// reconstruction, with or without a window).
///
/// Camera: orthographic, at +z looking down −z (the world's forward), image right = +x, up = +y;
/// the unit sphere fills the image, the background is black. Diffuse spheres show the exit
/// radiance ρE/π (albedo ρ, default 1). PNG output is exposed so the environment's mean radiance
/// maps to 0.4 (every figure of one environment gets the same exposure) unless --exposure is
/// given; .hdr/.exr/.pfm output is linear radiance.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight render-sphere data/probes/probulator_grace_latlong.hdr --what diff --size 64 -o diff.png\n  \
    shlight render-sphere grace_probe.hdr --what diffuse-reference --size 256 -o ref.png\n  \
    shlight render-sphere grace_probe.hdr --what diff --lmax 2 -o diff.png\n  \
    shlight render-sphere env.json --what mirror --lmax 4 --window hanning -o mirror.png\n  \
    shlight render-sphere grace_probe.hdr --all figures/\n\n\
--all writes diffuse-reference, diffuse-sh-l2, diff-l2-x10, mirror-map, mirror-l2, mirror-l2-hanning,\n\
mirror-l4 and mirror-l4-hanning (.png, or --all-format) into DIR (with --window, its name instead\n\
of hanning).")]
pub struct Args {
    /// Environment map or radiance coefficient file (.json; no brute force or mirror-map then).
    input: PathBuf,
    /// Layout of the input map (default: from its aspect ratio).
    #[arg(long, value_parser = layout_names(), ignore_case = true)]
    layout: Option<String>,
    /// Set NaN/Inf and negative texels to zero instead of failing.
    #[arg(long)]
    sanitize: bool,
    /// What to draw: diffuse-reference, diffuse-sh, diff, mirror (SH reconstruction) or mirror-map.
    #[arg(long, required_unless_present = "all", value_parser = ["diffuse-reference", "diffuse-sh", "diff", "mirror", "mirror-map"])]
    what: Option<String>,
    /// Degree of the SH used by diffuse-sh, diff and mirror.
    #[arg(long, default_value_t = 2)]
    lmax: usize,
    /// Window for the mirror's reconstruction: none (default), hanning, lanczos, sinc4, gaussian,
    /// dering, … (see `shlight project --help`).
    #[arg(long)]
    window: Option<String>,
    /// Image size in pixels (square).
    #[arg(long, default_value_t = 256)]
    size: usize,
    /// Albedo of the diffuse sphere.
    #[arg(long, default_value_t = 1.0)]
    albedo: f64,
    /// Gain of the difference image (|SH − reference| × GAIN), as `shlight shrm render-sphere`.
    #[arg(long, default_value_t = crate::common::DIFF_GAIN)]
    gain: f32,
    /// PNG exposure in stops (default: automatic from the mean radiance).
    #[arg(long, allow_hyphen_values = true)]
    exposure: Option<f32>,
    /// PNG tone map.
    #[arg(long, value_enum, default_value = "clamp", alias = "tonemap")]
    tone_map: ToneMapArg,
    /// Write the whole set of figures into this folder instead of one image.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["what", "output"])]
    all: Option<PathBuf>,
    /// Extension of the files --all writes.
    #[arg(long, default_value = "png", value_parser = ["png", "hdr", "exr", "pfm"])]
    all_format: String,
    /// Output image (.png, .hdr, .exr, .pfm).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

enum Input {
    Map(EnvMap),
    /// Coefficients only (kept in `Scene::radiance`).
    Coeffs,
}

struct Scene<'a> {
    a: &'a Args,
    input: Input,
    g: GBuffer,
    /// Radiance coefficients (of the map at lmax max(8, --lmax), or the file's).
    radiance: ShCoeffs,
}

impl Scene<'_> {
    fn need_map(&self, what: &str) -> Result<&EnvMap> {
        match &self.input {
            Input::Map(m) => Ok(m),
            Input::Coeffs => bail!("{}: --what {what} needs an environment map, not coefficients", self.a.input.display()),
        }
    }

    fn sh(&self, lmax: usize) -> Result<ShCoeffs> {
        if lmax > self.radiance.lmax() {
            bail!("{}: has lmax {}, cannot render lmax {lmax}", self.a.input.display(), self.radiance.lmax());
        }
        Ok(self.radiance.with_lmax(lmax)?)
    }

    fn reference(&self) -> Result<Image> {
        let map = self.need_map("diffuse-reference")?;
        let set = pack_texels(&self.a.input, map)?;
        diffuse_reference(&self.g, &set, self.a.albedo).map_err(|e| anyhow!("{e}"))
    }

    fn diffuse_sh(&self, lmax: usize) -> Result<Image> {
        diffuse_sh(&self.g, &self.sh(lmax)?, lmax, self.a.albedo).map_err(|e| anyhow!("{e}"))
    }

    fn mirror(&self, lmax: usize, window: Option<&str>) -> Result<Image> {
        let mut c = self.sh(lmax)?;
        if let Some(w) = window {
            let spec: WindowSpec = w.parse().map_err(|e| usage!("--window: {e}"))?;
            c = spec.apply(&c)?.coeffs;
        }
        mirror_sh(&self.g, &c).map_err(|e| anyhow!("{e}"))
    }

    fn mirror_map(&self) -> Result<Image> {
        let map = self.need_map("mirror-map")?;
        mirror_lookup(&self.g, |d| map.lookup(d)).map_err(|e| anyhow!("{e}"))
    }

    fn one(&self, what: &str) -> Result<Image> {
        match what {
            "diffuse-reference" => self.reference(),
            "diffuse-sh" => self.diffuse_sh(self.a.lmax),
            "diff" => {
                let r = self.reference()?;
                difference(&self.diffuse_sh(self.a.lmax)?, &r, self.a.gain).map_err(|e| anyhow!("{e}"))
            }
            "mirror" => self.mirror(self.a.lmax, self.a.window.as_deref()),
            "mirror-map" => self.mirror_map(),
            w => bail_usage!("--what {w}: expected diffuse-reference, diffuse-sh, diff, mirror or mirror-map"),
        }
    }
}

fn encode(a: &Args, img: &Image, path: &Path, exposure: f32) -> Result<Vec<u8>> {
    let fmt = output_format(path).map_err(|e| anyhow!("{e}"))?;
    let tone: ToneMap = a.tone_map.into();
    let opts = WriteOptions { exposure: a.exposure.unwrap_or(exposure), tone_map: tone, ..WriteOptions::default() };
    encode_image(img, fmt, &opts).map_err(|e| anyhow!("{}: {e}", path.display()))
}

pub fn run(a: Args) -> Result<()> {
    if a.lmax > MAX_LMAX {
        bail_usage!("--lmax {} is out of range (supported: 0..={MAX_LMAX})", a.lmax);
    }
    if a.size == 0 {
        bail_usage!("--size {} must be at least 1", a.size);
    }
    shlight_maps::limits::check_image_size(a.size, a.size).map_err(|e| usage!("--size: {e}"))?;
    if !(a.albedo.is_finite() && a.albedo >= 0.0) {
        bail_usage!("--albedo {} must be a finite number >= 0", a.albedo);
    }
    if let Some(w) = &a.window {
        let _: WindowSpec = w.parse().map_err(|e| usage!("--window: {e}"))?;
    }
    // Check the output names before any work.
    let out = match (&a.all, &a.output) {
        (Some(_), _) => None,
        (None, Some(p)) => {
            output_format(p).map_err(|e| anyhow!("{e}"))?;
            Some(p.clone())
        }
        (None, None) => bail_usage!("give -o FILE (.png, .hdr, .exr, .pfm) or --all DIR"),
    };
    if let Some(dir) = &a.all {
        if !dir.is_dir() {
            bail!("--all {}: not a folder (create it first)", dir.display());
        }
        output_format(&dir.join(format!("x.{}", a.all_format))).map_err(|e| usage!("--all-format: {e}"))?;
    }
    let is_json = a.input.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let need_l = if a.all.is_some() { a.lmax.max(4) } else { a.lmax };
    let (input, radiance) = if is_json {
        let f = read_coeffs(&a.input)?;
        if f.quantity != "radiance" {
            bail!("{}: holds \"{}\", but the sphere is lit by radiance coefficients", a.input.display(), f.quantity);
        }
        if f.coeffs.channels() != 3 {
            bail!("{}: has {} channels; the figures need RGB (3)", a.input.display(), f.coeffs.channels());
        }
        (Input::Coeffs, f.coeffs)
    } else {
        let m = load_map(&a.input, a.layout.as_deref(), a.sanitize)?;
        let c = project(&m, &ProjectOptions::new(need_l.max(8))).map_err(|e| anyhow!("{}: {e}", a.input.display()))?;
        (Input::Map(m), c)
    };
    let exposure = auto_exposure(&radiance);
    let scene = Scene { a: &a, input, g: GBuffer::unit_sphere(a.size), radiance };

    if let Some(p) = out {
        let img = scene.one(a.what.as_deref().expect("clap requires --what without --all"))?;
        return write_output(Some(&p), &encode(&a, &img, &p, exposure)?);
    }
    // The whole set: render everything first, then write (a failure writes nothing).
    let dir = a.all.as_ref().expect("checked");
    let win = a.window.clone().unwrap_or_else(|| "hanning".into());
    let win_name: String = win.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '-' }).collect();
    let mut images: Vec<(String, Image)> = Vec::new();
    if let Input::Map(_) = scene.input {
        let r = scene.reference()?;
        let s = scene.diffuse_sh(2)?;
        images.push((format!("diff-l2-x{}", a.gain), difference(&s, &r, a.gain).map_err(|e| anyhow!("{e}"))?));
        images.push(("diffuse-reference".into(), r));
        images.push(("diffuse-sh-l2".into(), s));
        images.push(("mirror-map".into(), scene.mirror_map()?));
    } else {
        images.push(("diffuse-sh-l2".into(), scene.diffuse_sh(2)?));
    }
    for l in [2, 4] {
        images.push((format!("mirror-l{l}"), scene.mirror(l, None)?));
        images.push((format!("mirror-l{l}-{win_name}"), scene.mirror(l, Some(&win))?));
    }
    let mut files = Vec::new();
    for (name, img) in &images {
        let p = dir.join(format!("{name}.{}", a.all_format));
        files.push((encode(&a, img, &p, exposure)?, p));
    }
    let mut out = Outputs::new();
    for (bytes, p) in &files {
        out.stage(p, bytes)?;
    }
    out.commit()?;
    for (_, p) in &files {
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}
