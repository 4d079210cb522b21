//! `shlight rotate`: rotate SH coefficients (the environment turned by R).
use crate::{bail_usage, usage};
use crate::common::{parse_rotation_spec, read_coeffs, write_result};
use anyhow::Result;
use shlight_sh::rotation::{Mat3, ShRotation};
use std::path::PathBuf;

/// Rotate a coefficient file: the result describes g(s) = f(Rᵀ s), the environment turned by R
/// (a light at direction d moves to R d). Angles are in degrees.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  \
    shlight project data/probes/grace_probe.hdr --lmax 4 -o grace.json\n  \
    shlight rotate grace.json --rotate axis-angle:0,1,0,90 -o turned.json\n  \
    shlight rotate grace.json --rotate euler-zyz:30,45,0\n  \
    shlight rotate grace.json --rotate matrix:-1,0,0,0,1,0,0,0,-1 -o back.json\n\n\
--rotate: axis-angle:ax,ay,az,DEG (right-hand rule about the axis) | euler-zyz:A,B,C (degrees,\n  \
R = Rz(A)·Ry(B)·Rz(C)) | quaternion:w,x,y,z (unit) | matrix:m00,m01,…,m22 (row-major, acting on\n  \
column vectors); the spec every command's --rotate takes.")]
pub struct Args {
    /// Input coefficient file.
    #[arg(required_unless_present = "coeffs")]
    input: Option<PathBuf>,
    /// The rotation (see below).
    #[arg(long, allow_hyphen_values = true, value_name = "SPEC", group = "rotation")]
    rotate: Option<String>,
    /// Deprecated: the input as a positional argument.
    #[arg(long, hide = true, conflicts_with = "input")]
    coeffs: Option<PathBuf>,
    /// Deprecated: --rotate axis-angle:ax,ay,az,DEG.
    #[arg(long, hide = true, allow_hyphen_values = true, group = "rotation")]
    axis_angle: Option<String>,
    /// Deprecated: --rotate euler-zyz:A,B,C.
    #[arg(long, hide = true, allow_hyphen_values = true, group = "rotation")]
    euler_zyz: Option<String>,
    /// Deprecated: --rotate quaternion:w,x,y,z.
    #[arg(long, hide = true, allow_hyphen_values = true, group = "rotation")]
    quaternion: Option<String>,
    /// Deprecated: --rotate matrix:m00,…,m22.
    #[arg(long, hide = true, allow_hyphen_values = true, group = "rotation")]
    matrix: Option<String>,
    /// Output coefficient file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// The rotation given: `--rotate SPEC`, or one of the deprecated per-kind options (named on
/// stderr with the `--rotate` that replaces it).
fn rotation_of(a: &Args) -> Result<Mat3> {
    if let Some(spec) = &a.rotate {
        return parse_rotation_spec(spec).map_err(|e| usage!("--rotate {spec}: {e}"));
    }
    let old = [("axis-angle", &a.axis_angle), ("euler-zyz", &a.euler_zyz), ("quaternion", &a.quaternion), ("matrix", &a.matrix)];
    for (kind, value) in old {
        if let Some(v) = value {
            eprintln!("warning: --{kind} is deprecated, use --rotate {kind}:{v}");
            return parse_rotation_spec(&format!("{kind}:{v}")).map_err(|e| usage!("--{kind} {v}: {e}"));
        }
    }
    bail_usage!("no rotation given: use --rotate SPEC (e.g. --rotate axis-angle:0,1,0,90)")
}

pub fn run(a: Args) -> Result<()> {
    let input = match (&a.input, &a.coeffs) {
        (Some(p), _) => p.clone(),
        (None, Some(p)) => {
            eprintln!("warning: --coeffs is deprecated, use the input file as the first argument: shlight rotate {} …", p.display());
            p.clone()
        }
        (None, None) => bail_usage!("give the input coefficient file: shlight rotate FILE --rotate SPEC"),
    };
    let m = rotation_of(&a)?;
    let mut file = read_coeffs(&input)?;
    let r = ShRotation::from_matrix(file.coeffs.lmax(), &m)?;
    file.coeffs = r.apply(&file.coeffs)?;
    file.extra.insert("rotation_applied".into(), serde_json::json!(m));
    write_result(a.output.as_deref(), file.to_json_string().as_bytes(), "rotated coefficients")
}
