//! `shlight rotate`: rotate SH coefficients (the environment turned by R).
use crate::{bail_usage, usage};
use crate::common::{parse_rotation_spec, read_coeffs, write_result};
use anyhow::Result;
use shlight_sh::rotation::{Mat3, ShRotation};
use std::path::PathBuf;

/// Rotate a coefficient file: the result describes g(s) = f(Rᵀ s), the environment turned by R
/// (a light at direction d moves to R d). Angles are in degrees.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  shlight rotate --coeffs env.json --axis-angle 0,1,0,90 -o turned.json\n  shlight rotate --coeffs env.json --euler-zyz 30,45,0\n  shlight rotate --coeffs env.json --matrix=-1,0,0,0,1,0,0,0,-1 -o back.json")]
pub struct Args {
    /// Input coefficient file.
    #[arg(long)]
    coeffs: PathBuf,
    /// Axis and angle: ax,ay,az,DEG (right-hand rule about the axis).
    #[arg(long, allow_hyphen_values = true, group = "rotation")]
    axis_angle: Option<String>,
    /// ZYZ Euler angles A,B,C in degrees: R = Rz(A)·Ry(B)·Rz(C).
    #[arg(long, allow_hyphen_values = true, group = "rotation")]
    euler_zyz: Option<String>,
    /// Unit quaternion w,x,y,z.
    #[arg(long, allow_hyphen_values = true, group = "rotation")]
    quaternion: Option<String>,
    /// 3×3 rotation matrix m00,m01,…,m22, row-major, acting on column vectors.
    #[arg(long, allow_hyphen_values = true, group = "rotation")]
    matrix: Option<String>,
    /// Output coefficient file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// The one rotation flag given, as the shared `KIND:VALUES` spec of `--rotate`.
fn rotation_of(a: &Args) -> Result<Mat3> {
    let given = [("axis-angle", &a.axis_angle), ("euler-zyz", &a.euler_zyz), ("quaternion", &a.quaternion), ("matrix", &a.matrix)];
    for (kind, value) in given {
        if let Some(v) = value {
            return parse_rotation_spec(&format!("{kind}:{v}")).map_err(|e| usage!("--{kind} {v}: {e}"));
        }
    }
    bail_usage!("no rotation given: use one of --axis-angle, --euler-zyz, --quaternion or --matrix")
}

pub fn run(a: Args) -> Result<()> {
    let m = rotation_of(&a)?;
    let mut file = read_coeffs(&a.coeffs)?;
    let r = ShRotation::from_matrix(file.coeffs.lmax(), &m)?;
    file.coeffs = r.apply(&file.coeffs)?;
    file.extra.insert("rotation_applied".into(), serde_json::json!(m));
    write_result(a.output.as_deref(), file.to_json_string().as_bytes(), "rotated coefficients")
}
