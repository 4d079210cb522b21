//! `shlight basis`: evaluate the real SH basis at directions.
use crate::{usage, bail_usage};
use crate::common::{parse_floats, write_output};
use anyhow::{anyhow, Context, Result};
use shlight_sh::{eval_basis, normalize_dir, num_coeffs, MAX_LMAX};
use std::path::PathBuf;

/// The largest `--dirs` file read (256 MiB: some 10 million directions as text).
const MAX_DIRECTIONS_FILE_BYTES: u64 = 256 << 20;

/// Evaluate the real SH basis (no Condon–Shortley phase, index l(l+1)+m) at directions.
///
/// Prints {"lmax": L, "values": [[...], ...]}: one row of (lmax+1)² values per direction, in
/// index order. Directions are normalized; zero, NaN and infinite directions are rejected.
#[derive(clap::Args)]
#[command(after_help = "Examples (from the repository root):\n  shlight basis --lmax 2 --dir 0,1,0 --dir=-1,0,0.5\n  shlight basis --lmax 8 --dirs dirs.txt -o values.json")]
pub struct Args {
    /// Highest degree l.
    #[arg(long)]
    lmax: usize,
    /// A direction x,y,z (repeatable).
    #[arg(long = "dir", allow_hyphen_values = true)]
    dirs: Vec<String>,
    /// A text file with one direction `x y z` per line (blank lines and `#` comments skipped).
    #[arg(long = "dirs")]
    dirs_file: Option<PathBuf>,
    /// Output file (default: stdout).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    if a.lmax > MAX_LMAX {
        bail_usage!("--lmax {} is out of range (supported: 0..={MAX_LMAX})", a.lmax);
    }
    let mut dirs = Vec::new();
    for s in &a.dirs {
        let d = parse_floats::<3>("--dir", s)?;
        dirs.push(normalize_dir(d).map_err(|e| usage!("--dir {s}: {e}"))?);
    }
    if let Some(p) = &a.dirs_file {
        let bytes = shlight_sh::coeffs_file::read_file_capped(p, MAX_DIRECTIONS_FILE_BYTES, "a directions file")
            .with_context(|| format!("cannot read {}", p.display()))?;
        let text = String::from_utf8(bytes).map_err(|_| anyhow!("{}: not UTF-8 text", p.display()))?;
        for (ln, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let v: Vec<&str> = line.split(|c: char| c.is_whitespace() || c == ',').filter(|t| !t.is_empty()).collect();
            let bad = || anyhow!("{}:{}: expected three numbers `x y z`, got '{line}'", p.display(), ln + 1);
            if v.len() != 3 {
                return Err(bad());
            }
            let mut d = [0.0; 3];
            for (k, t) in v.iter().enumerate() {
                d[k] = t.parse().map_err(|_| bad())?;
            }
            dirs.push(normalize_dir(d).map_err(|e| anyhow!("{}:{}: {e}", p.display(), ln + 1))?);
        }
    }
    if dirs.is_empty() {
        bail_usage!("no directions given: use --dir x,y,z (repeatable) or --dirs FILE");
    }
    let n = num_coeffs(a.lmax);
    let mut row = vec![0.0f64; n];
    let mut text = format!("{{\"lmax\": {}, \"values\": [\n", a.lmax);
    for (k, d) in dirs.iter().enumerate() {
        eval_basis(a.lmax, *d, &mut row)?;
        text.push_str("  ");
        text.push_str(&serde_json::to_string(&row)?);
        text.push_str(if k + 1 < dirs.len() { ",\n" } else { "\n" });
    }
    text.push_str("]}\n");
    write_output(a.output.as_deref(), text.as_bytes())
}
