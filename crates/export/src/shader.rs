//! GLSL, HLSL and WGSL snippets that evaluate the lighting on the GPU.
//!
//! Each snippet is self-contained: the coefficients (RGB) as a constant array or a uniform
//! ([`Storage`]), a straight-line basis function generated for the file's `lmax` (≤ 4), and, with
//! `P` the prefix ([`ShaderOptions::name`], default `shlight`; constants use it upper-cased):
//!
//! * `P_radiance(dir)` = `L(dir) = Σ L_i y_i(dir)`;
//! * `P_irradiance(n)` = `E(n) = Σ Â_l L_i y_i(n)` (`Â = π, 2π/3, π/4, 0, −π/24`; the zero
//!   band is left out);
//! * `P_diffuse(n, albedo)` = `albedo · E(n) / π`, the exit radiance of a Lambertian surface.
//!
//! Every global identifier carries the prefix (`P_basis`, `P_LMAX`, `P_COEFFS`, HLSL's cbuffer
//! `P_SH`), so snippets of different names can be concatenated into one shader. **Pre-scaled**
//! snippets ([`ShaderOptions::prescaled`]) hold `s_i = Â_l/π · K_i · L_i` in `P_PRESCALED_COEFFS`
//! with `y_i = K_i p_i` and `p_i` integer polynomials ([`integer_polynomial`]), so that
//! `E/π = Σ s_i p_i(n)` (Filament cmgen's `--sh-shader` form); they have `P_irradiance` and
//! `P_diffuse` only (with `Â_l` folded in, radiance is gone). **Uniform** snippets declare the
//! array for the application to fill and list this probe's values in a comment (read back by
//! [`read_snippet`]).
//!
//! Directions are in our world frame (right-handed, +y up, −z forward), so three.js and glTF
//! world vectors go in as they are; from Unity's left-handed world pass `(x, y, −z)` (a scene
//! imported by UniGLTF) or `(−x, y, z)` (UnityGLTF, VGltf).
//!
//! **The basis code.** `y_l^{±m} = N_lm · Q_lm(z) · (C_m | S_m)(x, y)` with `C_m + i S_m = (x+iy)^m`
//! (so `C_1 = x`, `S_1 = y`, `C_m = x C_{m−1} − y S_{m−1}`, `S_m = x S_{m−1} + y C_{m−1}`),
//! `Q_lm = d^m P_l / dz^m` (no Condon–Shortley phase) written in Horner form in `z²` (times z when
//! `l − m` is odd), and `N_lm = √((2l+1)/4π · (l−m)!/(l+m)!)`, times √2 for m ≠ 0. The
//! coefficients of `Q_lm` come from Bonnet's recurrence in f64 here and are printed with 17
//! significant digits (the GPU rounds them to f32).
use crate::{ExportError, Target};
use shlight_sh::{num_coeffs, sh_lm, ShCoeffs};
use std::f64::consts::PI;

/// One basis function as code: `b[index] = poly(z) · trig`.
#[derive(Clone, Debug, PartialEq)]
pub struct BasisTerm {
    pub index: usize,
    pub l: usize,
    pub m: i32,
    /// Dense coefficients of the polynomial in z, normalization folded in (`poly[k]` of `z^k`).
    pub poly: Vec<f64>,
}

/// The basis functions up to `lmax` as polynomials: `y_i(d) = Σ_k poly[k] z^k · T_m(x, y)` with
/// `T_m = C_m` (m > 0), `S_|m|` (m < 0), 1 (m = 0).
pub fn basis_terms(lmax: usize) -> Vec<BasisTerm> {
    // Legendre polynomials by Bonnet: (l+1) P_{l+1} = (2l+1) z P_l − l P_{l−1}.
    let mut p: Vec<Vec<f64>> = vec![vec![1.0], vec![0.0, 1.0]];
    for l in 1..lmax {
        let mut next = vec![0.0; l + 2];
        for (k, c) in p[l].iter().enumerate() {
            next[k + 1] += (2 * l + 1) as f64 * c;
        }
        for (k, c) in p[l - 1].iter().enumerate() {
            next[k] -= l as f64 * c;
        }
        for c in &mut next {
            *c /= (l + 1) as f64;
        }
        p.push(next);
    }
    let fact = |n: usize| (1..=n).map(|k| k as f64).product::<f64>();
    let mut out = Vec::with_capacity(num_coeffs(lmax));
    for i in 0..num_coeffs(lmax) {
        let (l, m) = sh_lm(i);
        let am = m.unsigned_abs() as usize;
        let mut q = p[l].clone();
        for _ in 0..am {
            q = q.iter().enumerate().skip(1).map(|(k, c)| k as f64 * c).collect();
        }
        if q.is_empty() {
            q.push(0.0);
        }
        let mut n = ((2 * l + 1) as f64 / (4.0 * PI) * fact(l - am) / fact(l + am)).sqrt();
        if am > 0 {
            n *= std::f64::consts::SQRT_2;
        }
        out.push(BasisTerm { index: i, l, m, poly: q.iter().map(|c| c * n).collect() });
    }
    out
}

/// A float literal valid in GLSL, HLSL and WGSL that round-trips the f64 (`1.5e0`, `-2.25e-3`).
fn lit(v: f64) -> String {
    let v = v + 0.0; // no "-0"
    let s = format!("{v:e}");
    let (mant, exp) = s.split_once('e').expect("exponent form");
    let mant = if mant.contains('.') { mant.to_string() } else { format!("{mant}.0") };
    format!("{mant}e{exp}")
}

/// [`lit`], parenthesized when negative (so it can follow `*`).
fn litp(v: f64) -> String {
    if v.is_sign_negative() {
        format!("({})", lit(v))
    } else {
        lit(v)
    }
}

/// The expression of one basis term in the variables `z`, `z2`, `c1..`, `s1..`.
fn term_expr(t: &BasisTerm) -> String {
    let parity = (t.l - t.m.unsigned_abs() as usize) % 2;
    let coeffs: Vec<f64> = t.poly.iter().skip(parity).step_by(2).copied().collect();
    let mut h = litp(*coeffs.last().expect("non-empty"));
    for c in coeffs.iter().rev().skip(1) {
        h = format!("({} + z2 * {})", lit(*c), h);
    }
    if parity == 1 {
        h = format!("{h} * z");
    }
    match t.m {
        0 => h,
        m if m > 0 => format!("{h} * c{m}"),
        m => format!("{h} * s{}", -m),
    }
}

/// Where a snippet keeps its coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Storage {
    /// A constant array in the code (the probe is compiled in).
    #[default]
    Constant,
    /// A uniform array the application fills (one shader, any probe): GLSL `uniform vec3 A[n]`
    /// (`glUniform3fv`), HLSL `cbuffer P_SH { float4 A[n]; }`, WGSL `var<uniform> A:
    /// array<vec4<f32>, n>` (16 bytes a coefficient, rgb then an unused w).
    Uniform,
}

impl Storage {
    /// The name on the command line (`--coeffs NAME`).
    pub fn name(self) -> &'static str {
        match self {
            Storage::Constant => "const",
            Storage::Uniform => "uniform",
        }
    }
}

/// The shader-only choices of an export.
#[derive(Clone, Debug, PartialEq)]
pub struct ShaderOptions<'a> {
    /// The prefix of every global identifier (`sky` → `sky_irradiance`, `SKY_COEFFS`); see
    /// [`check_prefix`].
    pub name: &'a str,
    pub storage: Storage,
    /// Pre-scaled coefficients (`s_i = Â_l/π · K_i · L_i` on integer polynomials `p_i`, Filament
    /// cmgen's `--sh-shader` form) instead of radiance on the normalized basis.
    pub prescaled: bool,
    /// WGSL uniform storage: `@group(G) @binding(B)`.
    pub wgsl_binding: (u32, u32),
    /// Where the coefficients came from (printed in a comment).
    pub source: Option<&'a str>,
}

impl Default for ShaderOptions<'_> {
    fn default() -> Self {
        ShaderOptions { name: "shlight", storage: Storage::Constant, prescaled: false, wgsl_binding: (0, 0), source: None }
    }
}

/// Whether `name` can prefix identifiers in all three languages: ASCII letters, digits and `_`,
/// starting with a letter, no `__` (reserved in GLSL and WGSL) and no trailing `_` (it would
/// make one when joined), not `gl_…` (reserved in GLSL), at most 64 characters.
pub fn check_prefix(name: &str) -> Result<(), ExportError> {
    let ok = !name.is_empty()
        && name.len() <= 64
        && name.starts_with(|c: char| c.is_ascii_alphabetic())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !name.contains("__")
        && !name.ends_with('_')
        && !name.to_ascii_lowercase().starts_with("gl_");
    if ok {
        Ok(())
    } else {
        Err(ExportError::Value(format!(
            "the name {name:?} cannot prefix shader identifiers: use ASCII letters, digits and '_' (starting with a letter, at most 64, no '__', no trailing '_', not 'gl_…'), e.g. --name sky"
        )))
    }
}

/// The integer polynomial `p_i` of a basis term and its constant: `y_i = K_i · p_i(x, y, z)`,
/// where `p_i` has coprime integer coefficients and a positive leading one (`1, y, z, x, xy, yz,
/// 3z²−1, xz, x²−y²` for l ≤ 2: Sloan's and Unity's polynomials; `5z³−3z`, … above). Returns
/// `(K_i, q)` with `p_i = q(z) · T_m(x, y)`: `q` is the z part (dense in z) divided by the
/// content of `T_m` (`S_2 = 2xy`, `S_4 = 4(x³y − xy³)`: ½ and ¼), so the code keeps the `C_m`,
/// `S_m` recurrence.
pub fn integer_polynomial(t: &BasisTerm) -> (f64, Vec<f64>) {
    let lead = *t.poly.iter().rev().find(|c| **c != 0.0).expect("a basis polynomial is non-zero");
    let monic: Vec<f64> = t.poly.iter().map(|c| c / lead).collect();
    // Q_lm = d^m P_l/dz^m has rational coefficients with denominators dividing 2^l l!: the
    // smallest multiplier that makes the monic polynomial integral is at most that.
    let near_int = |v: f64| (v - v.round()).abs() < 1e-9 * v.abs().max(1.0);
    let mult = (1..=100_000u32).map(f64::from).find(|k| monic.iter().all(|c| near_int(c * k))).expect("rational coefficients");
    let content = trig_content(t.m);
    let q: Vec<f64> = monic.iter().map(|c| (c * mult).round() / content).collect();
    (lead / mult * content, q)
}

/// The gcd of the integer coefficients of `T_m`: 1 for `C_m` (its `x^m` has coefficient 1),
/// `gcd_k C(|m|, k)` over odd k for `S_|m|` (2 for `S_2 = 2xy`, 4 for `S_4`).
fn trig_content(m: i32) -> f64 {
    if m >= 0 {
        return 1.0;
    }
    let am = m.unsigned_abs() as u64;
    let binom = |n: u64, k: u64| (1..=k).fold(1u64, |acc, j| acc * (n + 1 - j) / j);
    let gcd = |mut a: u64, mut b: u64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    (1..=am).step_by(2).map(|k| binom(am, k)).fold(0, gcd) as f64
}

/// The values a snippet's coefficient array holds, per coefficient (RGB): radiance `L_i`, or
/// pre-scaled `s_i = Â_l/π · K_i · L_i` (zero where `Â_l = 0`).
pub fn array_values(rgb: &ShCoeffs, prescaled: bool) -> Vec<[f64; 3]> {
    let terms = basis_terms(rgb.lmax());
    (0..rgb.num_coeffs())
        .map(|i| {
            let c = rgb.coeff(i);
            let f = if prescaled { prescale_factor(&terms[i]) } else { 1.0 };
            [f * c[0], f * c[1], f * c[2]]
        })
        .collect()
}

/// `s_i / L_i = Â_l/π · K_i`.
fn prescale_factor(t: &BasisTerm) -> f64 {
    crate::convention::ahat(t.index) / PI * integer_polynomial(t).0
}

struct Syntax {
    vec3: &'static str,
    /// `float` / `f32` scalar local declaration prefix, e.g. `float ` or `let `.
    local: &'static str,
    zero3: &'static str,
    one3: &'static str,
}

fn syntax(t: Target) -> Syntax {
    match t {
        Target::Glsl => Syntax { vec3: "vec3", local: "float ", zero3: "vec3(0.0)", one3: "vec3(1.0)" },
        Target::Hlsl => Syntax { vec3: "float3", local: "float ", zero3: "float3(0.0, 0.0, 0.0)", one3: "float3(1.0, 1.0, 1.0)" },
        Target::Wgsl => Syntax { vec3: "vec3<f32>", local: "let ", zero3: "vec3<f32>(0.0)", one3: "vec3<f32>(1.0)" },
        _ => unreachable!("shader targets only"),
    }
}

/// The global names of a snippet with prefix `p`.
struct Names {
    lmax: String,
    array: String,
    basis: String,
    radiance: String,
    irradiance: String,
    diffuse: String,
    cbuffer: String,
}

fn names(p: &str, prescaled: bool) -> Names {
    let up = p.to_ascii_uppercase();
    Names {
        lmax: format!("{up}_LMAX"),
        array: if prescaled { format!("{up}_PRESCALED_COEFFS") } else { format!("{up}_COEFFS") },
        basis: if prescaled { format!("{p}_basis_poly") } else { format!("{p}_basis") },
        radiance: format!("{p}_radiance"),
        irradiance: format!("{p}_irradiance"),
        diffuse: format!("{p}_diffuse"),
        cbuffer: format!("{up}_SH"),
    }
}

/// The marker of the comment line that lists a uniform array's values.
const VALUES_MARK: &str = "values of ";

/// Generate the snippet for radiance coefficients `rgb` (3 channels, lmax ≤ 4).
pub fn export(target: Target, rgb: &ShCoeffs, o: &ShaderOptions) -> Result<String, ExportError> {
    assert!(rgb.channels() == 3 && rgb.lmax() <= crate::MAX_SHADER_LMAX, "prepared by the caller");
    check_prefix(o.name)?;
    let values = array_values(rgb, o.prescaled);
    if let Some(v) = values.iter().flatten().find(|v| v.abs() > f32::MAX as f64) {
        return Err(ExportError::Value(format!("coefficient {v} is beyond the range of a 32-bit float")));
    }
    let lmax = rgb.lmax();
    let n = num_coeffs(lmax);
    let sx = syntax(target);
    let nm = names(o.name, o.prescaled);
    let clean = |s: &str| s.chars().map(|c| if c.is_control() { ' ' } else { c }).collect::<String>();
    let lang = match target {
        Target::Glsl => "GLSL (3.30 / ES 3.00 and later)",
        Target::Hlsl => "HLSL (Shader Model 4 and later)",
        _ => "WGSL",
    };
    let uniform = o.storage == Storage::Uniform;
    // Uniform arrays in HLSL cbuffers and WGSL uniform buffers are float4/vec4 (16-byte stride).
    let vec4_array = uniform && target != Target::Glsl;
    let at = |i: usize| if vec4_array { format!("{}[{i}].xyz", nm.array) } else { format!("{}[{i}]", nm.array) };
    let mut s = String::new();
    let mut line = |l: &str| {
        s.push_str(l);
        s.push('\n');
    };
    let mut flags = format!("--to {}", target.name());
    if o.name != "shlight" {
        flags.push_str(&format!(" --name {}", o.name));
    }
    if uniform {
        flags.push_str(" --coeffs uniform");
    }
    if o.prescaled {
        flags.push_str(" --prescaled");
    }
    if uniform && target == Target::Wgsl && o.wgsl_binding != (0, 0) {
        flags.push_str(&format!(" --wgsl-binding {},{}", o.wgsl_binding.0, o.wgsl_binding.1));
    }
    line(&format!("// shlight SH lighting \"{}\": {lang}, generated by `shlight export {flags}`.", o.name));
    if let Some(src) = o.source {
        line(&format!("// Source: {}", clean(src)));
    }
    let what = if o.prescaled { "pre-scaled irradiance/pi" } else { "radiance" };
    line(&format!("// lmax {lmax} ({n} RGB {what} coefficients). Conventions (docs/formats.md, \"Engine exports\"):"));
    line("//   real SH without the Condon-Shortley phase, index i = l(l+1)+m, radiance coefficient L_i = integral of L y_i;");
    line("//   directions in shlight's world frame: right-handed, +y up, -z forward (three.js and glTF world vectors");
    line(&format!(
        "//   as they are; from Unity pass {v}(d.x, d.y, -d.z) for scenes imported by UniGLTF, {v}(-d.x, d.y, d.z) by UnityGLTF/VGltf).",
        v = sx.vec3
    ));
    if o.prescaled {
        line(&format!("// {}[i] = s_i = A_l/pi * K_i * L_i: A_l (pi, 2pi/3, pi/4, 0, -pi/24) and the basis constant K_i of", nm.array));
        line(&format!("//   y_i = K_i p_i folded in, so that E(n)/pi = sum_i s_i p_i(n) with integer polynomials p_i ({}).", nm.basis));
        line("//   (For lmax 2: p = 1, y, z, x, xy, yz, 3z^2-1, xz, x^2-y^2, the form of Filament cmgen --sh-shader.)");
        line(&format!("// {}(n)         E(n) = pi * sum_i s_i p_i(n)", nm.irradiance));
        line(&format!("// {}(n, albedo)    albedo * E(n) / pi (Lambertian exit radiance)", nm.diffuse));
    } else {
        line(&format!("// {}(dir)         L(dir) = sum_i L_i y_i(dir)", nm.radiance));
        line(&format!("// {}(n)         E(n) = sum_i A_l L_i y_i(n), A_l = pi, 2pi/3, pi/4, 0, -pi/24", nm.irradiance));
        line(&format!("// {}(n, albedo)    albedo * E(n) / pi (Lambertian exit radiance)", nm.diffuse));
    }
    line("");
    // Constants or uniforms.
    match target {
        Target::Glsl => line(&format!("const int {} = {lmax};", nm.lmax)),
        Target::Hlsl => line(&format!("static const int {} = {lmax};", nm.lmax)),
        _ => line(&format!("const {}: i32 = {lmax};", nm.lmax)),
    }
    if uniform {
        let per = if vec4_array { 4 } else { 3 };
        let flat: Vec<String> = values.iter().flat_map(|v| {
            let mut r: Vec<String> = v.iter().map(|x| lit(*x)).collect();
            if per == 4 {
                r.push("0.0e0".into());
            }
            r
        }).collect();
        let layout = if vec4_array { "r, g, b, 0 per coefficient, 16 bytes each".to_string() } else { format!("r, g, b per coefficient: glUniform3fv(location, {n}, values)") };
        line(&format!("// The application sets {} ({layout}); this probe's {VALUES_MARK}{}:", nm.array, nm.array));
        line(&format!("// [{}]", flat.join(", ")));
        match target {
            Target::Glsl => line(&format!("uniform vec3 {}[{n}];", nm.array)),
            Target::Hlsl => {
                line(&format!("cbuffer {} {{", nm.cbuffer));
                line(&format!("    float4 {}[{n}]; // rgb in xyz", nm.array));
                line("};");
            }
            _ => line(&format!(
                "@group({}) @binding({}) var<uniform> {}: array<vec4<f32>, {n}>; // rgb in xyz",
                o.wgsl_binding.0, o.wgsl_binding.1, nm.array
            )),
        }
    } else {
        match target {
            Target::Glsl => line(&format!("const vec3 {a}[{n}] = vec3[{n}](", a = nm.array)),
            Target::Hlsl => line(&format!("static const float3 {}[{n}] = {{", nm.array)),
            _ => line(&format!("const {}: array<vec3<f32>, {n}> = array<vec3<f32>, {n}>(", nm.array)),
        }
        for (i, c) in values.iter().enumerate() {
            let (l, m) = sh_lm(i);
            let sep = if i + 1 < n { "," } else { "" };
            line(&format!("    {}({}, {}, {}){sep} // i = {i}: l = {l}, m = {m}", sx.vec3, lit(c[0]), lit(c[1]), lit(c[2])));
        }
        line(if target == Target::Hlsl { "};" } else { ");" });
    }
    line("");
    // Basis: normalized y_i, or the integer polynomials p_i (0 for bands with A_l = 0).
    let terms = basis_terms(lmax);
    match target {
        Target::Glsl => line(&format!("void {}(vec3 d, out float b[{n}]) {{", nm.basis)),
        Target::Hlsl => line(&format!("void {}(float3 d, out float b[{n}]) {{", nm.basis)),
        _ => {
            line(&format!("fn {}(d: vec3<f32>) -> array<f32, {n}> {{", nm.basis));
            line(&format!("    var b: array<f32, {n}>;"));
        }
    }
    let used = |t: &BasisTerm| !o.prescaled || crate::convention::ahat(t.index) != 0.0;
    let top = terms.iter().filter(|t| used(t)).map(|t| t.l).max().unwrap_or(0);
    let loc = sx.local;
    line(&format!("    {loc}x = d.x;"));
    line(&format!("    {loc}y = d.y;"));
    line(&format!("    {loc}z = d.z;"));
    if top >= 2 {
        line(&format!("    {loc}z2 = z * z;"));
    }
    if top >= 1 {
        line(&format!("    {loc}c1 = x;"));
        line(&format!("    {loc}s1 = y;"));
    }
    for m in 2..=top {
        line(&format!("    {loc}c{m} = x * c{p} - y * s{p};", p = m - 1));
        line(&format!("    {loc}s{m} = x * s{p} + y * c{p};", p = m - 1));
    }
    for t in &terms {
        if !used(t) {
            line(&format!("    b[{}] = 0.0; // A_{} = 0", t.index, t.l));
        } else if o.prescaled {
            let p = BasisTerm { poly: integer_polynomial(t).1, ..t.clone() };
            line(&format!("    b[{}] = {};", t.index, term_expr(&p)));
        } else {
            line(&format!("    b[{}] = {};", t.index, term_expr(t)));
        }
    }
    if target == Target::Wgsl {
        line("    return b;");
    }
    line("}");
    line("");
    let head = |fname: &str, args: &[&str]| -> String {
        match target {
            Target::Wgsl => {
                let a: Vec<String> = args.iter().map(|a| format!("{a}: vec3<f32>")).collect();
                format!("fn {fname}({}) -> vec3<f32> {{", a.join(", "))
            }
            _ => {
                let a: Vec<String> = args.iter().map(|a| format!("{} {a}", sx.vec3)).collect();
                format!("{v} {fname}({}) {{", a.join(", "), v = sx.vec3)
            }
        }
    };
    let basis_call = |arg: &str| -> Vec<String> {
        match target {
            Target::Wgsl => vec![format!("    let b = {}(normalize({arg}));", nm.basis)],
            _ => vec![format!("    float b[{n}];"), format!("    {}(normalize({arg}), b);", nm.basis)],
        }
    };
    let acc_decl = |acc: &str| match target {
        Target::Wgsl => format!("    var {acc} = {};", sx.zero3),
        _ => format!("    {v} {acc} = {};", sx.zero3, v = sx.vec3),
    };
    if o.prescaled {
        // diffuse = albedo · Σ s_i p_i(n); irradiance = π · diffuse(n, 1).
        line(&head(&nm.diffuse, &["n", "albedo"]));
        for l in basis_call("n") {
            line(&l);
        }
        line(&acc_decl("e"));
        for t in terms.iter().filter(|t| used(t)) {
            line(&format!("    e += {} * b[{}];", at(t.index), t.index));
        }
        line("    return albedo * e;");
        line("}");
        line("");
        line(&head(&nm.irradiance, &["n"]));
        line(&format!("    return {}(n, {}) * {};", nm.diffuse, sx.one3, lit(PI)));
        line("}");
    } else {
        let factors = shlight_sh::zonal::clamped_cosine_factors(lmax);
        for (fname, arg, acc, with_ahat) in [(&nm.radiance, "dir", "r", false), (&nm.irradiance, "n", "e", true)] {
            line(&head(fname, &[arg]));
            for l in basis_call(arg) {
                line(&l);
            }
            line(&acc_decl(acc));
            for i in 0..n {
                if !with_ahat {
                    line(&format!("    {acc} += {} * b[{i}];", at(i)));
                } else {
                    let a = factors[sh_lm(i).0];
                    if a != 0.0 {
                        line(&format!("    {acc} += {} * ({} * b[{i}]);", at(i), litp(a)));
                    }
                }
            }
            line(&format!("    return {acc};"));
            line("}");
            line("");
        }
        line(&head(&nm.diffuse, &["n", "albedo"]));
        line(&format!("    return albedo * {}(n) * {};", nm.irradiance, lit(1.0 / PI)));
        line("}");
    }
    Ok(s)
}

/// What a snippet holds, as read back by [`read_snippet`].
#[derive(Clone, Debug, PartialEq)]
pub struct Snippet {
    /// The identifier prefix as the constants spell it (upper case).
    pub prefix: String,
    pub lmax: usize,
    pub storage: Storage,
    pub prescaled: bool,
    /// The array's name (`P_COEFFS` or `P_PRESCALED_COEFFS`) and values (RGB), from its
    /// initializer, or for uniform snippets from the comment that lists the probe's values.
    pub array: String,
    pub values: Vec<[f64; 3]>,
}

/// Identifiers of `code` with their byte offsets.
fn identifiers(code: &str) -> Vec<(usize, &str)> {
    let b = code.as_bytes();
    let mut out = Vec::new();
    let mut k = 0;
    while k < b.len() {
        if b[k].is_ascii_alphabetic() || b[k] == b'_' {
            let st = k;
            while k < b.len() && (b[k].is_ascii_alphanumeric() || b[k] == b'_') {
                k += 1;
            }
            out.push((st, &code[st..k]));
        } else if b[k].is_ascii_digit() {
            // Skip numbers whole (so the `e` of `1.0e-3` is not an identifier).
            while k < b.len() && (b[k].is_ascii_alphanumeric() || b[k] == b'.' || ((b[k] == b'-' || b[k] == b'+') && (b[k - 1] == b'e' || b[k - 1] == b'E'))) {
                k += 1;
            }
        } else {
            k += 1;
        }
    }
    out
}

/// Parse a snippet written by [`export`]: its prefix, lmax, variant and coefficient array.
pub fn read_snippet(target: Target, text: &str) -> Result<Snippet, ExportError> {
    let bad = |s: &str| ExportError::Parse(format!("not a shlight {} snippet: {s}", target.name()));
    // Drop `//` comments first.
    let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
    let ids = identifiers(&code);
    let (lmax_at, lmax_id) = *ids.iter().find(|(_, id)| id.len() > 5 && id.ends_with("_LMAX")).ok_or_else(|| bad("no <NAME>_LMAX constant"))?;
    let prefix = lmax_id.trim_end_matches("_LMAX").to_string();
    let rest = &code[lmax_at..];
    let (eq, semi) = (rest.find('=').ok_or_else(|| bad("the LMAX constant has no value"))?, rest.find(';').ok_or_else(|| bad("the LMAX constant is not terminated"))?);
    if eq > semi {
        return Err(bad("the LMAX constant has no value"));
    }
    let lmax: usize = rest[eq + 1..semi].trim().parse().map_err(|_| bad("the LMAX constant is not an integer"))?;
    if lmax > crate::MAX_SHADER_LMAX {
        return Err(bad("the LMAX constant is out of range"));
    }
    let n = num_coeffs(lmax);
    let raw = format!("{prefix}_COEFFS");
    let pre = format!("{prefix}_PRESCALED_COEFFS");
    let (arr_at, array) = ids
        .iter()
        .find(|(_, id)| *id == raw || *id == pre)
        .map(|(k, id)| (*k, id.to_string()))
        .ok_or_else(|| bad(&format!("no {raw} or {pre} array")))?;
    let prescaled = array == pre;
    let decl = &code[arr_at..];
    let semi = decl.find(';').ok_or_else(|| bad("the array is not terminated"))?;
    let (storage, values) = match decl[..semi].find('=') {
        Some(eq) => {
            // Innermost parenthesized groups are the vector constructors' arguments.
            let init = &decl[eq + 1..semi];
            let mut rows = Vec::new();
            let mut open = None;
            for (k, ch) in init.char_indices() {
                match ch {
                    '(' => open = Some(k),
                    ')' => {
                        if let Some(o) = open.take() {
                            rows.push(&init[o + 1..k]);
                        }
                    }
                    _ => {}
                }
            }
            if rows.len() != n {
                return Err(bad(&format!("{array} has {} vectors, but lmax {lmax} needs {n}", rows.len())));
            }
            let mut values = Vec::with_capacity(n);
            for (i, r) in rows.iter().enumerate() {
                let vals: Vec<&str> = r.split(',').map(str::trim).collect();
                if vals.len() != 3 {
                    return Err(bad(&format!("coefficient {i} does not have three components")));
                }
                let mut v = [0.0; 3];
                for (k, s) in vals.iter().enumerate() {
                    v[k] = s.parse().map_err(|_| bad(&format!("coefficient {i}: '{s}' is not a number")))?;
                }
                values.push(v);
            }
            (Storage::Constant, values)
        }
        None => {
            // A uniform: the values are in the comment line after "values of NAME:".
            let mark = format!("{VALUES_MARK}{array}:");
            let mut lines = text.lines().skip_while(|l| !l.contains(&mark));
            lines.next().ok_or_else(|| bad(&format!("a uniform {array} without the comment that lists its values")))?;
            let list = lines.next().unwrap_or("").trim().trim_start_matches("//").trim();
            let inner = list.strip_prefix('[').and_then(|l| l.strip_suffix(']')).ok_or_else(|| bad("the values comment is not a [..] list"))?;
            let nums: Vec<f64> = inner.split(',').map(|v| v.trim().parse::<f64>().map_err(|_| bad(&format!("'{}' in the values comment is not a number", v.trim())))).collect::<Result<_, _>>()?;
            let per = if target == Target::Glsl { 3 } else { 4 };
            if nums.len() != per * n {
                return Err(bad(&format!("the values comment has {} numbers, lmax {lmax} needs {}", nums.len(), per * n)));
            }
            (Storage::Uniform, nums.chunks(per).map(|c| [c[0], c[1], c[2]]).collect())
        }
    };
    Ok(Snippet { prefix, lmax, storage, prescaled, array, values })
}

/// Parse a snippet written by [`export`] back into its radiance coefficients (our frame, RGB).
/// Pre-scaled snippets are divided by their factors; bands with `Â_l = 0` (l = 3) come back 0.
pub fn import(target: Target, text: &str) -> Result<ShCoeffs, ExportError> {
    let s = read_snippet(target, text)?;
    let terms = basis_terms(s.lmax);
    let mut data = Vec::with_capacity(3 * s.values.len());
    for (t, v) in terms.iter().zip(&s.values) {
        let f = if s.prescaled { prescale_factor(t) } else { 1.0 };
        for x in v {
            data.push(if f == 0.0 { 0.0 } else { x / f });
        }
    }
    Ok(ShCoeffs::from_vec(s.lmax, 3, data).expect("sizes match"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_sh::eval_basis;

    #[test]
    fn polynomial_terms_match_the_basis() {
        let lmax = crate::MAX_SHADER_LMAX;
        let terms = basis_terms(lmax);
        let mut y = vec![0.0; num_coeffs(lmax)];
        for d in [[0.0f64, 0.0, 1.0], [0.36, -0.48, 0.8], [-0.6, 0.0, -0.8], [0.267_261_241_912_424_4, 0.534_522_483_824_848_8, -0.801_783_725_737_273_2]] {
            eval_basis(lmax, d, &mut y).unwrap();
            let [x, yy, z] = d;
            let (mut c, mut s) = (1.0, 0.0);
            let mut cs = vec![(1.0, 0.0)];
            for _ in 0..lmax {
                let cn = x * c - yy * s;
                s = x * s + yy * c;
                c = cn;
                cs.push((c, s));
            }
            for t in &terms {
                let q: f64 = t.poly.iter().enumerate().map(|(k, a)| a * z.powi(k as i32)).sum();
                let am = t.m.unsigned_abs() as usize;
                let trig = if t.m > 0 { cs[am].0 } else if t.m < 0 { cs[am].1 } else { 1.0 };
                assert!((q * trig - y[t.index]).abs() < 1e-13, "i {} at {d:?}", t.index);
            }
        }
    }

    #[test]
    fn literals() {
        assert_eq!(lit(1.0), "1.0e0");
        assert_eq!(lit(-0.25), "-2.5e-1");
        assert_eq!(litp(-0.25), "(-2.5e-1)");
        for v in [0.1, -3.7e-12, 12345.678, std::f64::consts::PI] {
            assert_eq!(lit(v).parse::<f64>().unwrap(), v);
        }
    }
}
