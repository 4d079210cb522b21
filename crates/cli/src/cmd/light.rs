//! `shlight light add`: analytic lights (directional, cone, sphere, hemisphere) added to an
//! environment's radiance coefficients, or to nothing.
use crate::{usage, bail_usage};
use crate::common::{parse_float_list, read_coeffs, write_result};
use anyhow::{anyhow, bail, Result};
use serde_json::json;
use shlight_sh::coeffs_file::CoeffsFile;
use shlight_sh::lights::{Light, WORLD_UP};
use shlight_sh::{ShCoeffs, MAX_LMAX};
use std::path::PathBuf;

/// Analytic lights in SH (the lights of DirectXMath's SHMath, at any lmax).
#[derive(clap::Args)]
#[command(after_help = "Example:\n  shlight light add --lmax 4 --directional 0.3,1,0.2,5,4.5,4 -o sun.json\n(see `shlight light add --help` for every light)")]
pub struct Args {
    #[command(subcommand)]
    action: Action,
}

#[derive(clap::Subcommand)]
enum Action {
    Add(AddArgs),
}

/// Add analytic lights to radiance coefficients (or start from black with --lmax).
///
/// Units: a directional light's colour is the irradiance E⊥ it gives a surface facing it
/// (its coefficients are E⊥·y_i(d)); cone, sphere and hemisphere colours are radiance. The result
/// is radiance, like a projected map, so `shlight irradiance` turns it into irradiance.
/// Colours have one value per channel, or one value for all. Angles are in degrees.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight light add --lmax 4 --directional 0.3,1,0.2,5,4.5,4 -o sun.json\n  \
    shlight light add sun.json --directional 0.3,1,0.2,5,4.5,4 -o lit.json\n  \
    shlight light add --lmax 4 --hemisphere 0.6,0.7,1.0,0.2,0.15,0.1 --sphere 0,10,-5,1,200,190,180 -o sky.json\n  \
    shlight light add --lmax 8 --cone 0,1,0,10,20,3,3,3 -o spot.json\n\n\
Option formats (C = one value per channel, or one value for all):\n  \
    --directional x,y,z,C           a delta toward (x,y,z); C = irradiance at normal incidence\n  \
    --cone x,y,z,INNER,OUTER,C      radiance C within INNER degrees of (x,y,z), a smoothstep in cos θ\n                                  \
    down to 0 at OUTER degrees (INNER = OUTER: a hard-edged cone)\n  \
    --sphere px,py,pz,R,C           a sphere of radius R centred at p (|p| > R), radiance C: a disk of\n                                  \
    angular radius asin(R/|p|) seen from the origin\n  \
    --hemisphere [ux,uy,uz,]SKY,GROUND    radiance SKY where ω·up > 0, GROUND below (up: +y by default)\n  \
    --hemisphere-linear [ux,uy,uz,]SKY,GROUND   linear in cos θ from GROUND at −up to SKY at +up\n                                  \
    (DirectXMath's hemisphere light)")]
pub struct AddArgs {
    /// Radiance coefficient file to add to (omit to start from black; then --lmax is required).
    coeffs: Option<PathBuf>,
    /// Degree of the result (default: that of COEFFS; lights are exact at any lmax).
    #[arg(long)]
    lmax: Option<usize>,
    /// Channels when starting from black (default 3).
    #[arg(long)]
    channels: Option<usize>,
    /// Directional light x,y,z,C (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    directional: Vec<String>,
    /// Cone light x,y,z,INNER_DEG,OUTER_DEG,C (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    cone: Vec<String>,
    /// Spherical light px,py,pz,RADIUS,C (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    sphere: Vec<String>,
    /// Hemisphere light [ux,uy,uz,]SKY,GROUND (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    hemisphere: Vec<String>,
    /// Linear hemisphere light [ux,uy,uz,]SKY,GROUND (repeatable).
    #[arg(long, allow_hyphen_values = true)]
    hemisphere_linear: Vec<String>,
    /// Output coefficient file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    match a.action {
        Action::Add(a) => add(a),
    }
}

/// `C` values: one per channel, or one broadcast to all.
fn colour(opt: &str, spec: &str, v: &[f64], channels: usize) -> Result<Vec<f64>> {
    match v.len() {
        1 => Ok(vec![v[0]; channels]),
        n if n == channels => Ok(v.to_vec()),
        n => bail_usage!("{opt} {spec}: expected 1 or {channels} colour values (one per channel), got {n}"),
    }
}

fn vec3(v: &[f64]) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

/// Parse every light option for `channels` channels.
fn parse_lights(a: &AddArgs, channels: usize) -> Result<Vec<(Light, String)>> {
    let mut out = Vec::new();
    let fixed = |opt: &str, spec: &str, head: usize| -> Result<(Vec<f64>, Vec<f64>)> {
        let v = parse_float_list(opt, spec)?;
        if v.len() <= head {
            bail_usage!("{opt} {spec}: expected {head} numbers and then the colour");
        }
        let c = colour(opt, spec, &v[head..], channels)?;
        Ok((v[..head].to_vec(), c))
    };
    for s in &a.directional {
        let (h, c) = fixed("--directional", s, 3)?;
        out.push((Light::Directional { dir: vec3(&h), irradiance: c }, format!("directional {s}")));
    }
    for s in &a.cone {
        let (h, c) = fixed("--cone", s, 5)?;
        out.push((Light::Cone { dir: vec3(&h), inner: h[3].to_radians(), outer: h[4].to_radians(), radiance: c }, format!("cone {s}")));
    }
    for s in &a.sphere {
        let (h, c) = fixed("--sphere", s, 4)?;
        out.push((Light::Spherical { pos: vec3(&h), radius: h[3], radiance: c }, format!("sphere {s}")));
    }
    for (opt, list, linear) in [("--hemisphere", &a.hemisphere, false), ("--hemisphere-linear", &a.hemisphere_linear, true)] {
        for s in list {
            let v = parse_float_list(opt, s)?;
            // [up,] SKY, GROUND with SKY and GROUND of 1 or `channels` values each.
            let (up, rest) = match v.len() {
                n if n == 2 || n == 2 * channels => (WORLD_UP, &v[..]),
                n if n == 5 || n == 3 + 2 * channels => (vec3(&v), &v[3..]),
                n => bail_usage!(
                    "{opt} {s}: expected SKY,GROUND ({} or 2 numbers), optionally after an up axis ux,uy,uz; got {n} numbers",
                    2 * channels
                ),
            };
            let half = rest.len() / 2;
            let sky = colour(opt, s, &rest[..half], channels)?;
            let ground = colour(opt, s, &rest[half..], channels)?;
            let l = if linear { Light::HemisphereLinear { up, sky, ground } } else { Light::Hemisphere { up, sky, ground } };
            out.push((l, format!("{} {s}", &opt[2..])));
        }
    }
    for (l, desc) in &out {
        l.validate().map_err(|e| usage!("--{desc}: {e}"))?;
    }
    Ok(out)
}

fn add(a: AddArgs) -> Result<()> {
    if let Some(l) = a.lmax {
        if l > MAX_LMAX {
            bail_usage!("--lmax {l} is out of range (supported: 0..={MAX_LMAX})");
        }
    }
    let mut file = match &a.coeffs {
        Some(p) => {
            if a.channels.is_some() {
                bail_usage!("--channels is only for starting from black; {} sets the channels", p.display());
            }
            let mut f = read_coeffs(p)?;
            if f.quantity != "radiance" {
                bail!("{}: holds \"{}\", but lights add to radiance coefficients", p.display(), f.quantity);
            }
            if let Some(l) = a.lmax {
                f.coeffs = f.coeffs.with_lmax(l)?;
            }
            f
        }
        None => {
            let lmax = a.lmax.ok_or_else(|| anyhow!("give a coefficient file to add to, or --lmax L to start from black"))?;
            let ch = a.channels.unwrap_or(3);
            if ch == 0 {
                bail_usage!("--channels must be at least 1");
            }
            let mut f = CoeffsFile::new(ShCoeffs::zeros(lmax, ch)?, "radiance");
            f.source = Some("shlight light add".into());
            f
        }
    };
    let lights = parse_lights(&a, file.coeffs.channels())?;
    if lights.is_empty() {
        bail_usage!("no lights given: use --directional, --cone, --sphere, --hemisphere or --hemisphere-linear");
    }
    let mut added: Vec<serde_json::Value> = match file.extra.get("lights_added") {
        Some(serde_json::Value::Array(v)) => v.clone(),
        _ => Vec::new(),
    };
    for (l, desc) in &lights {
        l.add_to(&mut file.coeffs).map_err(|e| usage!("--{desc}: {e}"))?;
        added.push(json!(desc));
    }
    file.extra.insert("lights_added".into(), json!(added));
    write_result(a.output.as_deref(), file.to_json_string().as_bytes(), "coefficients with the lights added")
}
