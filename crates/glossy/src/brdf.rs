//! Isotropic BRDFs, parsed from a spec string, evaluated as the **reflection kernel**
//! `ρ̂ = f · max(cos θ_i, 0)` (the BRDF times the cosine) that multiplies the incident radiance.
//!
//! ## Spec grammar
//! `NAME[:KEY=VALUE,KEY=VALUE,…]`; colours are one number or `r/g/b`. Every BRDF also takes
//! `frame=normal|reflection|reflection-normal`: the frame its SH reflection map is parameterized
//! in (§1 of the implementation note): `normal` maps are indexed by the surface normal N with the
//! view expressed in N's frame; `reflection` maps by the reflection vector R = 2(N·V)N − V with
//! the view expressed in R's frame (Ramamoorthi & Hanrahan's reparameterization, which puts the
//! lobe's high frequencies in the lighting dimension and needs few view terms);
//! `reflection-normal` maps by R with the normal N expressed in R's frame ([`Frame`]).
//!
//! | spec | kernel ρ̂(N, V, ω_i) | default frame |
//! |---|---|---|
//! | `lambert[:albedo=ρ]` (ρ ≥ 0, default 1) | `ρ/π · max(N·ω_i, 0)` | normal |
//! | `phong:s=S[,cosine=0/1]` (S ≥ 0) | `(S+1)/(2π) · max(ω_i·R, 0)^S`, times `max(N·ω_i, 0)` with `cosine=1` | reflection |
//! | `blinn:s=S` (S ≥ 0) | `(S+8)/(8π) · max(N·H, 0)^S · max(N·ω_i, 0)` | reflection-normal |
//! | `ggx:alpha=A[,f0=F]` (A > 0, 0 ≤ F ≤ 1, default 0.04) | `D(H) G1(ω_i) G1(V) F(V·H) / (4 N·V)` | reflection |
//! | `beckmann:alpha=A[,f0=F]` | the same with Beckmann's D and G1 | reflection |
//! | `table:file=PATH` | `f(θ_i, θ_o, Δφ) · max(N·ω_i, 0)` from a file ([`crate::table`]) | reflection |
//!
//! The normalized Phong lobe without the cosine (the default) is the reparameterized lobe of
//! R&H: it depends on `ω_i·R` only, so its map has one coefficient per texel (P_B = 0) and its SH
//! coefficients have a closed form; it integrates to 1 over the sphere, so a constant
//! environment is returned unchanged. `H = (ω_i + V)/|ω_i + V|`; microfacet models use Smith's
//! separable masking–shadowing `G = G1(ω_i) G1(V)` and Schlick's Fresnel
//! `F = F0 + (1 − F0)(1 − V·H)^5`, and are zero when either direction is below the horizon.
use crate::error::GlossyError;
use crate::table::Table;
use std::f64::consts::PI;
use std::fmt;
use std::path::Path;
use std::sync::Arc;

/// The frame an SH reflection map is parameterized in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// Indexed by the normal N; the view is expressed in N's frame (ω_o = R_Nᵀ V).
    Normal,
    /// Indexed by the reflection vector R = 2(N·V)N − V; the view is expressed in R's frame.
    Reflection,
    /// Indexed by R like [`Frame::Reflection`], but the "view" coordinate is the **normal** N in
    /// R's frame (N lies in R's upper hemisphere; V = 2(N·R)N − R). The grazing limit V → −R,
    /// a single point of the view sphere where the normal is undefined, becomes the horizon
    /// circle of N, where each normal is its own point: kernels that do not vanish at grazing
    /// (microfacet models) stay continuous, and their view series converge much faster.
    /// The kernel is extended evenly below N's horizon, as in the normal frame.
    ReflectionNormal,
}

impl Frame {
    pub fn name(self) -> &'static str {
        match self {
            Frame::Normal => "normal",
            Frame::Reflection => "reflection",
            Frame::ReflectionNormal => "reflection-normal",
        }
    }

    /// Parse a frame name.
    pub fn from_name(s: &str) -> Option<Frame> {
        match s {
            "normal" => Some(Frame::Normal),
            "reflection" => Some(Frame::Reflection),
            "reflection-normal" => Some(Frame::ReflectionNormal),
            _ => None,
        }
    }

    /// Whether the map is indexed by R (else by N).
    pub fn reflection_axis(self) -> bool {
        self != Frame::Normal
    }

    /// Whether the view coordinate lives on a hemisphere, extended evenly (z → −z).
    pub fn even_view(self) -> bool {
        self != Frame::Reflection
    }
}

/// A microfacet normal distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    Ggx,
    Beckmann,
}

/// What a BRDF is, with its parameters.
#[derive(Clone, Debug)]
pub enum Model {
    Lambert { albedo: [f64; 3] },
    Phong { s: f64, cosine: bool },
    Blinn { s: f64 },
    Microfacet { dist: Distribution, alpha: f64, f0: [f64; 3] },
    Table(Arc<Table>),
}

/// A parsed BRDF: its model, the frame of its reflection maps, and its canonical spec.
#[derive(Clone, Debug)]
pub struct Brdf {
    model: Model,
    frame: Frame,
    canonical: String,
}

impl fmt::Display for Brdf {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.canonical)
    }
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    [a[0] / n, a[1] / n, a[2] / n]
}

fn fmt_num(v: f64) -> String {
    format!("{v}")
}

fn fmt_colour(c: [f64; 3]) -> String {
    if c[0] == c[1] && c[1] == c[2] {
        fmt_num(c[0])
    } else {
        format!("{}/{}/{}", c[0], c[1], c[2])
    }
}

/// Parse a finite number of a spec.
fn parse_num(spec: &str, key: &str, v: &str) -> Result<f64, GlossyError> {
    let x: f64 = v.trim().parse().map_err(|_| GlossyError::spec(spec, format!("{key}='{v}' is not a number")))?;
    if !x.is_finite() {
        return Err(GlossyError::spec(spec, format!("{key}='{v}' is not finite")));
    }
    Ok(x)
}

fn parse_colour(spec: &str, key: &str, v: &str) -> Result<[f64; 3], GlossyError> {
    let parts: Vec<&str> = v.split('/').collect();
    match parts.len() {
        1 => {
            let x = parse_num(spec, key, parts[0])?;
            Ok([x; 3])
        }
        3 => Ok([parse_num(spec, key, parts[0])?, parse_num(spec, key, parts[1])?, parse_num(spec, key, parts[2])?]),
        n => Err(GlossyError::spec(spec, format!("{key}='{v}' must be one number or r/g/b, got {n} parts"))),
    }
}

impl Brdf {
    /// Parse a spec (grammar in the module doc). Errors name the spec and the problem.
    /// `table:file=PATH` reads the file (relative paths from the working directory).
    pub fn parse(spec: &str) -> Result<Brdf, GlossyError> {
        let spec_t = spec.trim();
        let (name, rest) = match spec_t.split_once(':') {
            Some((n, r)) => (n.trim(), r),
            None => (spec_t, ""),
        };
        let mut keys: Vec<(String, String)> = Vec::new();
        for part in rest.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (k, v) = part
                .split_once('=')
                .ok_or_else(|| GlossyError::spec(spec, format!("'{part}' is not KEY=VALUE")))?;
            let k = k.trim().to_ascii_lowercase();
            if keys.iter().any(|(kk, _)| *kk == k) {
                return Err(GlossyError::spec(spec, format!("'{k}' is given twice")));
            }
            keys.push((k, v.trim().to_string()));
        }
        let allowed: &[&str] = match name {
            "lambert" => &["albedo", "frame"],
            "phong" => &["s", "cosine", "frame"],
            "blinn" => &["s", "frame"],
            "ggx" | "beckmann" => &["alpha", "f0", "frame"],
            "table" => &["file", "frame", "hash"],
            "" => return Err(GlossyError::spec(spec, "empty BRDF spec (use lambert, phong:s=…, blinn:s=…, ggx:alpha=…, beckmann:alpha=… or table:file=…)")),
            other => {
                return Err(GlossyError::spec(
                    spec,
                    format!("unknown BRDF '{other}' (use lambert, phong:s=…, blinn:s=…, ggx:alpha=…,f0=…, beckmann:alpha=…,f0=… or table:file=…)"),
                ))
            }
        };
        for (k, _) in &keys {
            if !allowed.contains(&k.as_str()) {
                return Err(GlossyError::spec(spec, format!("unknown parameter '{k}' for {name} (allowed: {})", allowed.join(", "))));
            }
        }
        let get = |k: &str| keys.iter().find(|(kk, _)| kk == k).map(|(_, v)| v.as_str());
        let need = |k: &str| get(k).ok_or_else(|| GlossyError::spec(spec, format!("{name} needs {k}=…")));
        let frame = match get("frame") {
            None => None,
            Some(f) => match Frame::from_name(f) {
                Some(fr) => Some(fr),
                None => return Err(GlossyError::spec(spec, format!("frame='{f}' must be normal, reflection or reflection-normal"))),
            },
        };
        let exponent = |spec: &str| -> Result<f64, GlossyError> {
            let s = parse_num(spec, "s", need("s")?)?;
            if s < 0.0 {
                return Err(GlossyError::spec(spec, format!("the exponent s={s} must be >= 0")));
            }
            if s > 1e6 {
                return Err(GlossyError::spec(spec, format!("the exponent s={s} is too large (at most 1e6)")));
            }
            Ok(s)
        };
        let (model, default_frame) = match name {
            "lambert" => {
                let albedo = match get("albedo") {
                    Some(v) => parse_colour(spec, "albedo", v)?,
                    None => [1.0; 3],
                };
                if albedo.iter().any(|a| *a < 0.0) {
                    return Err(GlossyError::spec(spec, "albedo must be >= 0"));
                }
                (Model::Lambert { albedo }, Frame::Normal)
            }
            "phong" => {
                let s = exponent(spec)?;
                let cosine = match get("cosine") {
                    None | Some("0") | Some("false") => false,
                    Some("1") | Some("true") => true,
                    Some(v) => return Err(GlossyError::spec(spec, format!("cosine='{v}' must be 0 or 1"))),
                };
                (Model::Phong { s, cosine }, Frame::Reflection)
            }
            // Blinn–Phong defaults to the reflection-normal frame: indexed by R with the normal
            // as view coordinate, its view series has no grazing point singularity and meets the
            // default target at P_B ≤ 16 (docs/glossy.md, "Default accuracy"); in the reflection
            // frame it misses the largest-error target by 1.5–3×.
            "blinn" => (Model::Blinn { s: exponent(spec)? }, Frame::ReflectionNormal),
            "ggx" | "beckmann" => {
                let alpha = parse_num(spec, "alpha", need("alpha")?)?;
                if alpha <= 0.0 {
                    return Err(GlossyError::spec(spec, format!("the roughness alpha={alpha} must be > 0")));
                }
                if alpha > 2.0 {
                    return Err(GlossyError::spec(spec, format!("the roughness alpha={alpha} must be at most 2")));
                }
                if alpha < 1e-3 {
                    return Err(GlossyError::spec(spec, format!("the roughness alpha={alpha} is below 0.001 (use a mirror)")));
                }
                let f0 = match get("f0") {
                    Some(v) => parse_colour(spec, "f0", v)?,
                    None => [0.04; 3],
                };
                if f0.iter().any(|v| !(0.0..=1.0).contains(v)) {
                    return Err(GlossyError::spec(spec, "f0 must lie in [0, 1]"));
                }
                let dist = if name == "ggx" { Distribution::Ggx } else { Distribution::Beckmann };
                (Model::Microfacet { dist, alpha, f0 }, Frame::Reflection)
            }
            "table" => {
                let file = need("file")?;
                // A table that cannot be read is a file error (naming the file), not a bad spec.
                let t = Table::read(Path::new(file))?;
                if let Some(h) = get("hash") {
                    if h != format!("{:016x}", t.hash()) {
                        return Err(GlossyError::spec(spec, format!("{file} has changed since (its hash is {:016x}, not {h})", t.hash())));
                    }
                }
                (Model::Table(Arc::new(t)), Frame::Reflection)
            }
            _ => unreachable!("names checked above"),
        };
        Ok(Brdf::new(model, frame.unwrap_or(default_frame)))
    }

    /// A BRDF from its model and frame (parameters are not range-checked here; [`Brdf::parse`]
    /// does that).
    pub fn new(model: Model, frame: Frame) -> Brdf {
        let body = match &model {
            Model::Lambert { albedo } => format!("lambert:albedo={}", fmt_colour(*albedo)),
            Model::Phong { s, cosine } => format!("phong:s={}{}", fmt_num(*s), if *cosine { ",cosine=1" } else { "" }),
            Model::Blinn { s } => format!("blinn:s={}", fmt_num(*s)),
            Model::Microfacet { dist, alpha, f0 } => format!(
                "{}:alpha={},f0={}",
                if *dist == Distribution::Ggx { "ggx" } else { "beckmann" },
                fmt_num(*alpha),
                fmt_colour(*f0)
            ),
            Model::Table(t) => format!("table:file={},hash={:016x}", t.source(), t.hash()),
        };
        let canonical = format!("{body},frame={}", frame.name());
        Brdf { model, frame, canonical }
    }

    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn frame(&self) -> Frame {
        self.frame
    }
    /// The canonical spec: every parameter spelled out, the frame included (the cache key).
    pub fn canonical(&self) -> &str {
        &self.canonical
    }

    /// Whether every channel is the same (then coefficients are computed once).
    pub fn is_grey(&self) -> bool {
        match &self.model {
            Model::Lambert { albedo: c } | Model::Microfacet { f0: c, .. } => c[0] == c[1] && c[1] == c[2],
            Model::Phong { .. } | Model::Blinn { .. } => true,
            Model::Table(t) => t.channels() == 1,
        }
    }

    /// The normalized Phong exponent when the kernel is the zonal lobe about the map's axis
    /// (pure Phong in the reflection frame): its coefficients then have a closed form.
    pub fn zonal_phong(&self) -> Option<f64> {
        match self.model {
            Model::Phong { s, cosine: false } if self.frame.reflection_axis() => Some(s),
            _ => None,
        }
    }

    /// Whether the kernel in the map's frame does not depend on the view at all (P_B = 0 is
    /// exact): pure Phong in the reflection frame, Lambert in the normal frame.
    pub fn view_independent(&self) -> bool {
        matches!(
            (&self.model, self.frame),
            (Model::Phong { cosine: false, .. }, Frame::Reflection | Frame::ReflectionNormal) | (Model::Lambert { .. }, Frame::Normal)
        )
    }

    /// The Fresnel view factor of the reflection map, if it has one: a microfacet BRDF's F0 when
    /// every channel lies in `[VIEW_FRESNEL_MIN_F0, 1)` (F0 = 1 makes Schlick's F constant; below
    /// the floor F(N·V) is too close to 0 at normal views to divide by). Its map expands
    /// `ρ̂ / F(N·V)` and multiplies `F(N·V)` back at the look-up ([`schlick`]; docs/glossy.md,
    /// "The Fresnel view factor"): the factor depends on the view alone, so it comes out of
    /// the lighting integral exactly, and the rest is smooth where the Fresnel rise is steep.
    pub fn view_fresnel(&self) -> Option<[f64; 3]> {
        match &self.model {
            Model::Microfacet { f0, .. } if f0.iter().all(|f| (VIEW_FRESNEL_MIN_F0..1.0).contains(f)) => Some(*f0),
            _ => None,
        }
    }

    /// A rough angular width (radians) of the kernel's lobe in the map's frame, used to place
    /// quadrature nodes (it need not be accurate).
    pub fn lobe_width(&self) -> f64 {
        match &self.model {
            Model::Lambert { .. } => 1.5,
            Model::Phong { s, .. } => (2.0 / (s + 2.0)).sqrt().min(1.5),
            Model::Blinn { s } => (8.0 / (s + 2.0)).sqrt().min(1.5),
            Model::Microfacet { alpha, .. } => (2.0 * alpha).min(1.5),
            Model::Table(t) => t.lobe_width(),
        }
    }

    /// The kernel `ρ̂` at unit normal `n`, unit direction to the eye `v` and unit incident
    /// direction `wi`, per channel: the weight of the radiance arriving from `wi` in the exit
    /// radiance toward `v`. The one place each BRDF's formula lives: the SH coefficients, the
    /// brute-force references and the tests all call it.
    pub fn kernel(&self, n: [f64; 3], v: [f64; 3], wi: [f64; 3]) -> [f64; 3] {
        let cos_i = dot(n, wi);
        match &self.model {
            Model::Lambert { albedo } => {
                let c = cos_i.max(0.0) / PI;
                [albedo[0] * c, albedo[1] * c, albedo[2] * c]
            }
            Model::Phong { s, cosine } => {
                let nv = dot(n, v);
                let r = [2.0 * nv * n[0] - v[0], 2.0 * nv * n[1] - v[1], 2.0 * nv * n[2] - v[2]];
                let c = dot(wi, r);
                if c <= 0.0 {
                    return [0.0; 3];
                }
                let mut k = (s + 1.0) / (2.0 * PI) * pow(c, *s);
                if *cosine {
                    k *= cos_i.max(0.0);
                }
                [k; 3]
            }
            Model::Blinn { s } => {
                let cos_o = dot(n, v);
                if cos_i <= 0.0 || cos_o <= 0.0 {
                    return [0.0; 3];
                }
                let h = normalize([wi[0] + v[0], wi[1] + v[1], wi[2] + v[2]]);
                let k = (s + 8.0) / (8.0 * PI) * pow(dot(n, h).max(0.0), *s) * cos_i;
                [k; 3]
            }
            Model::Microfacet { dist, alpha, f0 } => {
                let cos_o = dot(n, v);
                if cos_i <= 0.0 || cos_o <= 0.0 {
                    return [0.0; 3];
                }
                let hs = [wi[0] + v[0], wi[1] + v[1], wi[2] + v[2]];
                let hl = dot(hs, hs).sqrt();
                if hl == 0.0 {
                    return [0.0; 3];
                }
                let h = [hs[0] / hl, hs[1] / hl, hs[2] / hl];
                let nh = dot(n, h);
                let vh = dot(v, h).max(0.0);
                let (d, g) = match dist {
                    Distribution::Ggx => (ggx_d(nh, *alpha), ggx_g1(cos_i, *alpha) * ggx_g1(cos_o, *alpha)),
                    Distribution::Beckmann => (beckmann_d(nh, *alpha), beckmann_g1(cos_i, *alpha) * beckmann_g1(cos_o, *alpha)),
                };
                let w = d * g / (4.0 * cos_o);
                let s5 = (1.0 - vh).powi(5);
                [w * (f0[0] + (1.0 - f0[0]) * s5), w * (f0[1] + (1.0 - f0[1]) * s5), w * (f0[2] + (1.0 - f0[2]) * s5)]
            }
            Model::Table(t) => {
                let cos_o = dot(n, v);
                if cos_i <= 0.0 || cos_o <= 0.0 {
                    return [0.0; 3];
                }
                // Azimuth difference from the tangential parts of wi and v.
                let ti = [wi[0] - cos_i * n[0], wi[1] - cos_i * n[1], wi[2] - cos_i * n[2]];
                let to = [v[0] - cos_o * n[0], v[1] - cos_o * n[1], v[2] - cos_o * n[2]];
                let (li, lo) = (dot(ti, ti).sqrt(), dot(to, to).sqrt());
                let cos_dphi = if li < 1e-12 || lo < 1e-12 { 1.0 } else { (dot(ti, to) / (li * lo)).clamp(-1.0, 1.0) };
                let f = t.eval(cos_i.min(1.0).acos(), cos_o.min(1.0).acos(), cos_dphi.acos());
                [f[0] * cos_i, f[1] * cos_i, f[2] * cos_i]
            }
        }
    }

    /// The kernel in the map's frame: `wi` and `wo` (the view coordinate) are unit vectors in the
    /// frame of the map's axis (z).
    /// * normal frame: z is N, `wo` is the direction to the eye; a view below the horizon is
    ///   mirrored to `(wo_x, wo_y, |wo_z|)` (an even extension: only `wo_z ≥ 0` is ever seen, and
    ///   the extension keeps the kernel continuous);
    /// * reflection frame: z is R, `wo` the direction to the eye, so `N = (z + wo)/|z + wo|`;
    /// * reflection-normal frame: z is R, `wo` is the normal N (mirrored into the upper
    ///   hemisphere like the normal frame's view), so `V = 2 N_z N − z`.
    #[inline]
    pub fn kernel_local(&self, wi: [f64; 3], wo: [f64; 3]) -> [f64; 3] {
        let (n, v) = local_normal_view(self.frame, wo);
        if n == [0.0; 3] {
            return [0.0; 3];
        }
        self.kernel(n, v, wi)
    }
}

/// The smallest F0 (every channel) whose microfacet maps carry the Fresnel view factor
/// ([`Brdf::view_fresnel`]): the factor `F(1) = F0` is the smallest value it takes.
pub const VIEW_FRESNEL_MIN_F0: f64 = 0.01;

/// Schlick's Fresnel `F0 + (1 − F0)(1 − c)^5` per channel at `c = N·V` (clamped to [0, 1]).
#[inline]
pub fn schlick(f0: [f64; 3], c: f64) -> [f64; 3] {
    let s5 = (1.0 - c.clamp(0.0, 1.0)).powi(5);
    f0.map(|f| f + (1.0 - f) * s5)
}

/// `N·V` of a view coordinate `wo` in the map's frame ([`local_normal_view`]; 0 where N is
/// undefined).
#[inline]
pub fn local_cos_view(frame: Frame, wo: [f64; 3]) -> f64 {
    let (n, v) = local_normal_view(frame, wo);
    dot(n, v).clamp(0.0, 1.0)
}

/// The normal and the view, in the map's frame, of a view coordinate `wo` (see
/// [`Brdf::kernel_local`]); `n = 0` where undefined (the reflection frame's `wo = −z`).
#[inline]
pub fn local_normal_view(frame: Frame, wo: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    match frame {
        Frame::Normal => ([0.0, 0.0, 1.0], [wo[0], wo[1], wo[2].abs()]),
        Frame::Reflection => {
            let h = [wo[0], wo[1], wo[2] + 1.0];
            let l = dot(h, h).sqrt();
            if l < 1e-12 {
                return ([0.0; 3], wo);
            }
            ([h[0] / l, h[1] / l, h[2] / l], wo)
        }
        Frame::ReflectionNormal => {
            let n = [wo[0], wo[1], wo[2].abs()];
            let c = 2.0 * n[2];
            (n, [c * n[0], c * n[1], c * n[2] - 1.0])
        }
    }
}

impl std::str::FromStr for Brdf {
    type Err = GlossyError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Brdf::parse(s)
    }
}

/// `x^s` for x in [0, 1] (0^0 = 1).
#[inline]
pub fn pow(x: f64, s: f64) -> f64 {
    if s == 0.0 {
        1.0
    } else {
        x.powf(s)
    }
}

/// GGX (Trowbridge–Reitz) `D(cos θ_h) = α² / (π (cos²θ_h (α² − 1) + 1)²)`.
#[inline]
pub fn ggx_d(nh: f64, alpha: f64) -> f64 {
    if nh <= 0.0 {
        return 0.0;
    }
    let a2 = alpha * alpha;
    let t = nh * nh * (a2 - 1.0) + 1.0;
    a2 / (PI * t * t)
}

/// Smith's GGX masking `G1(cos θ) = 2 cos θ / (cos θ + √(α² + (1 − α²) cos²θ))`.
#[inline]
pub fn ggx_g1(c: f64, alpha: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    let a2 = alpha * alpha;
    2.0 * c / (c + (a2 + (1.0 - a2) * c * c).sqrt())
}

/// Beckmann `D(cos θ_h) = exp(−tan²θ_h/α²) / (π α² cos⁴θ_h)`.
#[inline]
pub fn beckmann_d(nh: f64, alpha: f64) -> f64 {
    if nh <= 0.0 {
        return 0.0;
    }
    let c2 = nh * nh;
    let tan2 = (1.0 - c2) / c2;
    (-tan2 / (alpha * alpha)).exp() / (PI * alpha * alpha * c2 * c2)
}

/// Smith's Beckmann masking `G1 = 1/(1 + Λ)`, `Λ(a) = (erf(a) − 1)/2 + e^{−a²}/(2a√π)`,
/// `a = cos θ / (α sin θ)`.
#[inline]
pub fn beckmann_g1(c: f64, alpha: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    let s = (1.0 - c * c).max(0.0).sqrt();
    if s < 1e-12 {
        return 1.0;
    }
    let a = c / (alpha * s);
    if a > 6.0 {
        return 1.0;
    }
    let lambda = -0.5 * erfc(a) + (-a * a).exp() / (2.0 * a * PI.sqrt());
    1.0 / (1.0 + lambda)
}

/// The complementary error function for x ≥ 0 (Numerical Recipes' Chebyshev fit, relative
/// error below 1.2e-7 everywhere).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let ans = t
        * (-z * z - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98 + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77)))))))))
            .exp();
    if x >= 0.0 {
        ans
    } else {
        2.0 - ans
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_canonical() {
        let b = Brdf::parse("ggx:alpha=0.3,f0=0.04").unwrap();
        assert_eq!(b.canonical(), "ggx:alpha=0.3,f0=0.04,frame=reflection");
        assert_eq!(Brdf::parse(" phong : s=32 ").unwrap().canonical(), "phong:s=32,frame=reflection");
        assert_eq!(Brdf::parse("lambert").unwrap().frame(), Frame::Normal);
        assert_eq!(Brdf::parse("phong:s=8,frame=normal").unwrap().frame(), Frame::Normal);
        assert!(Brdf::parse("phong:s=8").unwrap().view_independent());
        assert!(!Brdf::parse("phong:s=8,cosine=1").unwrap().view_independent());
        assert!(!Brdf::parse("lambert:albedo=0.5/0.6/0.7").unwrap().is_grey());
    }

    #[test]
    fn parse_errors_name_the_problem() {
        for (spec, want) in [
            ("velvet", "unknown BRDF 'velvet'"),
            ("", "empty"),
            ("ggx:alpha=0", "must be > 0"),
            ("ggx:alpha=-0.1", "must be > 0"),
            ("beckmann:f0=0.5", "needs alpha"),
            ("phong:s=-1", "must be >= 0"),
            ("phong", "needs s"),
            ("phong:s=abc", "not a number"),
            ("phong:s=8,shininess=2", "unknown parameter 'shininess'"),
            ("ggx:alpha=0.2,f0=1.5", "f0 must lie"),
            ("ggx:alpha=0.2,frame=world", "frame='world' must be normal, reflection or reflection-normal"),
            ("phong:s=8,s=9", "given twice"),
            ("lambert:albedo", "not KEY=VALUE"),
            ("table:file=/nonexistent/brdf.txt", "/nonexistent/brdf.txt"),
        ] {
            let e = Brdf::parse(spec).unwrap_err().to_string();
            assert!(e.contains(want), "{spec}: {e}");
            // A table that cannot be read is a file error: it names the file (above), not the spec.
            if !spec.starts_with("table:") {
                assert!(e.contains(&format!("'{spec}'")), "{spec}: the message names the spec: {e}");
            }
        }
    }

    #[test]
    fn erfc_values() {
        for (x, want) in [(0.0, 1.0), (0.5, 0.479_500_122_186_953_5), (1.0, 0.157_299_207_050_285_1), (2.0, 0.004_677_734_981_047_266), (3.0, 2.209_049_699_858_544e-5)] {
            let got = erfc(x);
            assert!(((got - want) / want).abs() < 2e-7, "erfc({x}) = {got} vs {want}");
        }
    }

    #[test]
    fn microfacet_distributions_are_normalized() {
        // ∫ D(h) (n·h) dω_h = 1 over the hemisphere.
        let (t, w) = shlight_sh::quadrature::gauss_legendre(400);
        for alpha in [0.1, 0.3, 0.7] {
            for (name, d) in [("ggx", ggx_d as fn(f64, f64) -> f64), ("beckmann", beckmann_d)] {
                // Map t in [-1,1] to cos θ in [0,1] with clustering near 1: cos θ = 1 − u², u in [0,1].
                let mut s = 0.0;
                for (ti, wi) in t.iter().zip(&w) {
                    let u = 0.5 * (ti + 1.0);
                    let c = 1.0 - u * u;
                    s += 0.5 * wi * 2.0 * u * 2.0 * PI * d(c, alpha) * c;
                }
                assert!((s - 1.0).abs() < 2e-3, "{name} alpha {alpha}: {s}");
            }
        }
    }
}
