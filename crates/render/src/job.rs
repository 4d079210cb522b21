//! A render job: what `shlight render` and `shlight.render` do once their inputs are read.
//!
//! The front ends parse their options into a [`RenderRequest`], check it
//! ([`RenderRequest::check_modes`] before reading any file, [`RenderRequest::check_values`]
//! after), read the mesh, the light and any prebuilt transfer or reflection map, and hand the
//! lot to [`render_job`], which chooses what to bake or build for the mode, projects the light
//! once at the highest degree anything needs, traces the primary rays, shades, and fills the
//! background. The pieces the front ends call while reading inputs are here too:
//! [`check_transfer_mesh`], [`light_from_coeffs`], [`scene_albedo`], and the reflection-map order
//! choice shared with the viewer ([`shrm_orders`], [`shrm_from_choice`]).
//!
//! Reporting goes through [`Hooks`]: stages and cancellation through a
//! [`shlight_transfer::progress::Progress`] (the bake's stages as the bake names them, the path
//! tracer's as `"path tracing"` in pixels, and the job's own short steps in unit [`STEP`]);
//! one line per finished step (what was done and how long it took: the CLI's stderr summary);
//! and the transfer baked on the fly, as soon as it is baked.
use crate::environment::{rotate_coeffs, to_rgb, Environment};
use crate::error::{RenderError, Result};
use crate::figures::{auto_exposure, diffuse_sh};
use crate::mesh::{trace_primary_with, BackFaces, HitBuffer, Scene, VertexAlbedo};
use crate::pathtrace::{path_trace_glossy, path_trace_visibility, GlossyMaterial, PathOptions, PathStats, Sampling, Visibility};
use crate::perspective::PerspectiveCamera;
use crate::prt::{render_diffuse, render_glossy};
use crate::shrm_build::SPECTRUM_LMAX;
use crate::spelling::Spelling;
use shlight_geometry::Mesh;
use shlight_glossy::brdf_sh::{choose_orders, coefficients, OrderChoice, Spectrum, DEFAULT_MAX_BYTES};
use shlight_glossy::shrm::{build as build_shrm, Shrm};
use shlight_glossy::Brdf;
use shlight_maps::Image;
use shlight_sh::rotation::Mat3;
use shlight_sh::ShCoeffs;
use shlight_transfer::export::check_mesh;
use shlight_transfer::progress::Progress;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode, PrtFile, TransferError};
use std::fmt;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// The BRDF of mode shrm without a BRDF or a prebuilt map.
pub const DEFAULT_BRDF: &str = "phong:s=32";
/// Paths per pixel of mode reference when `spp` is left out.
pub const DEFAULT_SPP: usize = 64;
/// The Phong exponent of mode glossy when `phong` is left out.
pub const DEFAULT_PHONG: f64 = 16.0;
/// The estimated error the reflection map's orders are chosen for (the meaning of
/// `shlight shrm build --epsilon`: the mean relative error over the map's axes, the largest
/// error a third of it as a fraction of the peak), the same default as `shrm build`.
pub const SHRM_EPSILON: f64 = shlight_glossy::brdf_sh::DEFAULT_EPSILON;
/// The unit of the job's own short stages (total 1; a terminal bar need not draw them).
pub const STEP: &str = "step";
/// The stage of the path tracer (unit "pixels": the front-facing pixels).
pub const PATH_TRACING: &str = "path tracing";

/// What a render draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderMode {
    /// ρE(n)/π with the SH irradiance at each pixel's normal; no shadows.
    Irradiance,
    /// Unshadowed diffuse PRT.
    Unshadowed,
    /// Shadowed diffuse PRT.
    Shadowed,
    /// Shadowed PRT plus diffuse interreflection.
    Interreflected,
    /// Glossy PRT: transfer matrices and a normalized Phong lobe, plus kd × diffuse.
    Glossy,
    /// The seeded path tracer's ground truth of the same scene (Lambertian, or with a glossy
    /// surface at the primary hits: `brdf` or `phong`, see [`crate::pathtrace::path_trace_glossy`]).
    Reference,
    /// An SH reflection map looked up per pixel (unshadowed glossy).
    Shrm,
}

impl RenderMode {
    pub const ALL: [RenderMode; 7] =
        [RenderMode::Irradiance, RenderMode::Unshadowed, RenderMode::Shadowed, RenderMode::Interreflected, RenderMode::Glossy, RenderMode::Reference, RenderMode::Shrm];

    pub fn name(self) -> &'static str {
        match self {
            RenderMode::Irradiance => "irradiance",
            RenderMode::Unshadowed => "unshadowed",
            RenderMode::Shadowed => "shadowed",
            RenderMode::Interreflected => "interreflected",
            RenderMode::Glossy => "glossy",
            RenderMode::Reference => "reference",
            RenderMode::Shrm => "shrm",
        }
    }

    /// The mode of a name (`"shadowed"`, …).
    pub fn parse(s: &str) -> Result<RenderMode> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| RenderError::new(format!("mode '{s}': expected one of {}", Self::ALL.map(|m| m.name()).join(", "))))
    }

    /// Whether the mode relights a transfer (baked or given).
    pub fn uses_prt(self) -> bool {
        matches!(self, RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Interreflected | RenderMode::Glossy)
    }
}

/// What fills the pixels the mesh does not cover.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Background {
    /// The environment itself (the map, or the coefficients' reconstruction).
    Env,
    /// The SH reconstruction of the light at the lmax that lights the mesh.
    Sh,
    Black,
}

impl Background {
    /// `"env"`, `"sh"` or `"black"`.
    pub fn parse(s: &str) -> Result<Background> {
        match s {
            "env" => Ok(Background::Env),
            "sh" => Ok(Background::Sh),
            "black" => Ok(Background::Black),
            b => Err(RenderError::new(format!("background '{b}': expected 'env', 'sh' or 'black'"))),
        }
    }
}

/// The back-face policy by name: `"black"` or `"two-sided"`.
pub fn parse_backfaces(s: &str) -> Result<BackFaces> {
    s.parse::<BackFaces>().map_err(|_| RenderError::new(format!("back faces '{s}': expected 'black' or 'two-sided'")))
}

/// The path tracer's visibility by name: `"on"` or `"off"`.
pub fn parse_visibility(s: &str) -> Result<Visibility> {
    match s {
        "on" => Ok(Visibility::On),
        "off" => Ok(Visibility::Off),
        s => Err(RenderError::new(format!("visibility '{s}': expected 'on' or 'off'"))),
    }
}

/// The back-face policy of a render without a transfer and without the option: two-sided (open
/// scanned meshes show their back sides through holes and folds; a closed, consistently oriented
/// mesh shows none, so two-sided changes nothing there).
pub const DEFAULT_BACKFACES: BackFaces = BackFaces::TwoSided;

/// The path tracer's sampling by name: `"mis"` or `"cosine"`.
pub fn parse_sampling(s: &str) -> Result<Sampling> {
    match s {
        "mis" => Ok(Sampling::Mis),
        "cosine" => Ok(Sampling::Cosine),
        s => Err(RenderError::new(format!("sampling '{s}': expected 'mis' or 'cosine'"))),
    }
}

/// Everything a front end parsed that shapes a render (`None`: the option was not given).
/// Defaults: lmax 2 (irradiance), 4 (PRT), 6 (glossy); bounces 2; spp 64; sampling mis for a
/// map, cosine for SH light; phong 16, kd 0, ks 1; BRDF [`DEFAULT_BRDF`] in mode shrm.
#[derive(Clone, Debug)]
pub struct RenderRequest {
    pub mode: RenderMode,
    pub width: usize,
    pub height: usize,
    /// `None`: from +z looking toward −z at the centre of the mesh's bounding box, framing it.
    pub camera: Option<PerspectiveCamera>,
    /// The environment turned by R (a light at d moves to R d).
    pub rotation: Option<Mat3>,
    pub background: Background,
    pub lmax: Option<usize>,
    /// Rays per vertex of a bake on the fly (default 256).
    pub samples: Option<usize>,
    pub bounces: Option<usize>,
    pub seed: u64,
    pub spp: Option<usize>,
    pub sampling: Option<Sampling>,
    pub light_lmax: Option<usize>,
    pub phong: Option<f64>,
    pub kd: Option<f32>,
    pub ks: Option<f32>,
    /// The BRDF spec of a reflection map to build (mode shrm), or of the path tracer's glossy
    /// surface (mode reference; `phong` gives glossy PRT's lobe instead, `kd`/`ks` weigh either).
    pub brdf: Option<String>,
    /// Whether a prebuilt reflection map is given (mode shrm).
    pub with_shrm: bool,
    /// Whether a baked transfer is given (PRT modes).
    pub with_prt: bool,
    /// Whether an albedo was given (the mesh's vertex colours otherwise).
    pub with_albedo: bool,
    /// Whether the transfer baked on the fly is to be saved (the CLI's `--save-prt`).
    pub save_prt: bool,
    /// What back-face hits show (`None`: a given transfer's policy, else [`DEFAULT_BACKFACES`]).
    pub backfaces: Option<BackFaces>,
    /// Mode reference: whether the gathering rays are traced (`None`: on). Off: direct
    /// environment light only, no self-shadowing, 0 bounces.
    pub visibility: Option<Visibility>,
    pub spelling: Spelling,
}

impl RenderRequest {
    /// A request for `mode` with every option left out (size 512×512, 256 samples, seed 1,
    /// background env).
    pub fn new(mode: RenderMode, spelling: Spelling) -> RenderRequest {
        RenderRequest {
            mode,
            width: 512,
            height: 512,
            camera: None,
            rotation: None,
            background: Background::Env,
            lmax: None,
            samples: None,
            bounces: None,
            seed: 1,
            spp: None,
            sampling: None,
            light_lmax: None,
            phong: None,
            kd: None,
            ks: None,
            brdf: None,
            with_shrm: false,
            with_prt: false,
            with_albedo: false,
            save_prt: false,
            backfaces: None,
            visibility: None,
            spelling,
        }
    }

    /// The back-face policy of the render: the given transfer's (its header), else the option's,
    /// else [`DEFAULT_BACKFACES`].
    pub fn backfaces_for(&self, prt: Option<&PrtFile>) -> BackFaces {
        match prt {
            Some(p) => p.header.backfaces(),
            None => self.backfaces.unwrap_or(DEFAULT_BACKFACES),
        }
    }

    /// A given transfer fixes the policy: an option that differs is refused (a usage error of the
    /// front end), naming the file's policy.
    pub fn check_transfer_backfaces(&self, prt: &PrtFile, name: &str) -> Result<()> {
        let file = prt.header.backfaces();
        match self.backfaces {
            Some(b) if b != file => Err(RenderError::new(format!(
                "{} {} conflicts with {name}, baked with back faces {}: leave out {} (a render uses the transfer's policy) or bake again with {} {}",
                self.spelling.option("backfaces"),
                self.spelling.value(b.name()),
                file.name(),
                self.spelling.option("backfaces"),
                self.spelling.option("backfaces"),
                self.spelling.value(b.name())
            ))),
            _ => Ok(()),
        }
    }

    /// Which options go with which mode (before any file is read); returns the BRDF of the
    /// reflection map to build: the one given, [`DEFAULT_BRDF`] in mode shrm without a prebuilt
    /// map; in mode reference the BRDF of the path tracer's glossy surface (`brdf`, or
    /// `phong:s=S` from `phong`), none for the diffuse path tracer; else none.
    pub fn check_modes(&self) -> Result<Option<Brdf>> {
        let (sp, mode) = (self.spelling, self.mode);
        let o = |n: &str| sp.option(n);
        if !mode.uses_prt() && self.with_prt {
            return Err(RenderError::new(format!("{} is for the PRT modes (unshadowed, shadowed, interreflected, glossy), not {}", o("prt"), mode.name())));
        }
        if !mode.uses_prt() && self.save_prt {
            return Err(RenderError::new(format!("{} is for the PRT modes, not {}", o("save_prt"), mode.name())));
        }
        // Options that only shape a bake on the fly: a baked transfer already fixed them.
        if self.with_prt {
            let given: Vec<String> = [("samples", self.samples.is_some()), ("bounces", self.bounces.is_some()), ("albedo", self.with_albedo)]
                .iter()
                .filter(|(_, g)| *g)
                .map(|(n, _)| o(n))
                .collect();
            if !given.is_empty() {
                return Err(RenderError::new(format!(
                    "{} shape{} a bake, but the {} transfer is already baked with its own: bake again (shlight prt bake) with {}, or leave out {} to bake on the fly",
                    given.join(", "),
                    if given.len() == 1 { "s" } else { "" },
                    o("prt"),
                    if given.len() == 1 { "it" } else { "them" },
                    o("prt")
                )));
            }
        }
        if mode == RenderMode::Reference && (self.lmax.is_some() || self.samples.is_some()) {
            return Err(RenderError::new(format!(
                "{} and {} are for the SH modes; {} takes {} (band-limit the light) and {} (samples per pixel) instead",
                o("lmax"),
                o("samples"),
                sp.mode("reference"),
                o("light_lmax"),
                o("spp")
            )));
        }
        if self.samples.is_some() && !mode.uses_prt() {
            return Err(RenderError::new(format!("{} (rays per vertex of a bake on the fly) is for the PRT modes (unshadowed, shadowed, interreflected, glossy), not {}", o("samples"), mode.name())));
        }
        if mode != RenderMode::Reference && (self.spp.is_some() || self.light_lmax.is_some() || self.sampling.is_some()) {
            return Err(RenderError::new(format!("{}, {} and {} are for {}", o("spp"), o("sampling"), o("light_lmax"), sp.mode("reference"))));
        }
        if !matches!(mode, RenderMode::Glossy | RenderMode::Reference) && (self.phong.is_some() || self.kd.is_some() || self.ks.is_some()) {
            return Err(RenderError::new(format!("{}, {} and {} are for {} and {}", o("phong"), o("kd"), o("ks"), sp.mode("glossy"), sp.mode("reference"))));
        }
        if mode != RenderMode::Shrm && self.with_shrm {
            return Err(RenderError::new(format!("{} is for {}", o("shrm"), sp.mode("shrm"))));
        }
        if !matches!(mode, RenderMode::Shrm | RenderMode::Reference) && self.brdf.is_some() {
            return Err(RenderError::new(format!("{} is for {} and {}", o("brdf"), sp.mode("shrm"), sp.mode("reference"))));
        }
        if self.brdf.is_some() && self.with_shrm {
            return Err(RenderError::new(format!("give {} (build a reflection map) or {} (use a built one), not both", o("brdf"), o("shrm"))));
        }
        // Mode reference: a glossy surface is --brdf SPEC or --phong S (glossy PRT's lobe), each
        // weighted by --ks, plus --kd × Lambert of the albedo.
        if mode == RenderMode::Reference {
            if self.brdf.is_some() && self.phong.is_some() {
                return Err(RenderError::new(format!("give {} (any BRDF) or {} (glossy PRT's Phong lobe), not both", o("brdf"), o("phong"))));
            }
            if self.brdf.is_none() && self.phong.is_none() && (self.kd.is_some() || self.ks.is_some()) {
                return Err(RenderError::new(format!(
                    "{} and {} weigh the glossy surface of {}: give {} or {} too",
                    o("kd"),
                    o("ks"),
                    sp.mode("reference"),
                    o("brdf"),
                    o("phong")
                )));
            }
        }
        let brdf = match &self.brdf {
            Some(b) => Some(Brdf::parse(b).map_err(|e| RenderError::new(format!("{}: {e}", o("brdf"))))?),
            None if mode == RenderMode::Shrm && !self.with_shrm => Some(Brdf::parse(DEFAULT_BRDF).map_err(|e| RenderError::new(e.to_string()))?),
            None if mode == RenderMode::Reference => match self.phong {
                Some(s) if s.is_finite() && s >= 0.0 => Some(Brdf::parse(&format!("phong:s={s}")).map_err(|e| RenderError::new(format!("{}: {e}", o("phong"))))?),
                _ => None,
            },
            None => None,
        };
        if matches!(mode, RenderMode::Irradiance | RenderMode::Unshadowed | RenderMode::Shadowed | RenderMode::Glossy | RenderMode::Shrm) && self.bounces.is_some() {
            return Err(RenderError::new(format!("{} is for {} and {}", o("bounces"), sp.mode("interreflected"), sp.mode("reference"))));
        }
        if mode != RenderMode::Reference && self.visibility.is_some() {
            return Err(RenderError::new(format!("{} is for {} (the path tracer)", o("visibility"), sp.mode("reference"))));
        }
        if self.visibility == Some(Visibility::Off) && self.bounces.is_some() {
            return Err(RenderError::new(format!(
                "{} {} gathers the environment directly (no bounces): leave out {}",
                o("visibility"),
                sp.value("off"),
                o("bounces")
            )));
        }
        Ok(brdf)
    }

    /// The values of the options (after [`RenderRequest::check_modes`]).
    pub fn check_values(&self) -> Result<()> {
        let o = |n: &str| self.spelling.option(n);
        if self.spp == Some(0) {
            return Err(RenderError::new(format!("{} must be at least 1", o("spp"))));
        }
        let phong = self.phong();
        if !(phong.is_finite() && phong >= 0.0) {
            return Err(RenderError::new(format!("{} {phong} must be a finite number ≥ 0", o("phong"))));
        }
        let (kd, ks) = self.kd_ks();
        if !(kd.is_finite() && ks.is_finite()) {
            return Err(RenderError::new(format!("{} and {} must be finite", o("kd"), o("ks"))));
        }
        if self.mode == RenderMode::Reference && (kd < 0.0 || ks < 0.0) {
            return Err(RenderError::new(format!("{} {kd} and {} {ks} must be ≥ 0 in {} (they weigh the lobes the path tracer samples)", o("kd"), o("ks"), self.spelling.mode("reference"))));
        }
        Ok(())
    }

    /// Rays per vertex of a bake on the fly (default 256).
    pub fn samples(&self) -> usize {
        self.samples.unwrap_or(256)
    }

    /// The Phong exponent of mode glossy (default 16).
    pub fn phong(&self) -> f64 {
        self.phong.unwrap_or(DEFAULT_PHONG)
    }

    /// The diffuse and glossy weights of mode glossy (default 0 and 1).
    pub fn kd_ks(&self) -> (f32, f32) {
        (self.kd.unwrap_or(0.0), self.ks.unwrap_or(1.0))
    }
}

/// Check that a mesh is the one a transfer was baked on (vertex and triangle counts, welding).
pub fn check_transfer_mesh(mesh: &Mesh, mesh_name: &str, prt: &PrtFile, prt_name: &str) -> Result<()> {
    check_mesh(mesh, &prt.header).map_err(|e| RenderError::new(format!("{mesh_name} does not match {prt_name}: {e}")))
}

/// The light of a render from coefficients (read from `name`, a file or an argument) that
/// declare `quantity`: radiance only, grey replicated to RGB, turned by `rotation`.
pub fn light_from_coeffs(quantity: &str, coeffs: &ShCoeffs, name: &str, rotation: Option<&Mat3>) -> Result<Environment> {
    if quantity != "radiance" {
        return Err(RenderError::new(format!("{name}: holds \"{quantity}\", but a mesh is lit by radiance coefficients")));
    }
    let c = to_rgb(coeffs).map_err(|e| e.context(name))?;
    Ok(Environment::Sh(rotate_coeffs(&c, rotation).map_err(|e| e.context(name))?))
}

/// Why an albedo option is refused (the front end words it).
#[derive(Clone, Debug, PartialEq)]
pub enum AlbedoError {
    /// Neither one value nor three.
    Count(usize),
    /// A value outside [0, 1].
    OutOfRange(f64),
}

/// The albedo of a render as (the bake's, the renderer's): one value or r, g, b in [0, 1]; by
/// default the mesh's vertex colours, else 1.
pub fn scene_albedo(values: Option<&[f64]>, mesh: &Mesh) -> std::result::Result<(Albedo, VertexAlbedo), AlbedoError> {
    match values {
        Some(v) => {
            if v.len() != 1 && v.len() != 3 {
                return Err(AlbedoError::Count(v.len()));
            }
            if let Some(a) = v.iter().find(|a| !(0.0..=1.0).contains(*a)) {
                return Err(AlbedoError::OutOfRange(*a));
            }
            let rgb = if v.len() == 1 { [v[0] as f32; 3] } else { [v[0] as f32, v[1] as f32, v[2] as f32] };
            Ok((Albedo::Constant(v.iter().map(|&x| x as f32).collect()), VertexAlbedo::Constant(rgb)))
        }
        None => match &mesh.albedo {
            Some(a) => Ok((Albedo::Mesh, VertexAlbedo::PerVertex(a.clone()))),
            None => Ok((Albedo::Constant(vec![1.0]), VertexAlbedo::Constant([1.0; 3]))),
        },
    }
}

/// The orders of an SH reflection map of `env` for `brdf` (the estimated error [`SHRM_EPSILON`],
/// the light's spectrum up to the order the BRDF can use, [`shlight_glossy::brdf_sh::lighting_lmax_for`], and at least
/// [`SPECTRUM_LMAX`]; `lmax` forces the lighting order), and the
/// light's coefficients at that spectrum degree. `shlight render --mode shrm`, `shlight.render`
/// and `shlight view` build their maps through this and [`shrm_from_choice`], so they agree
/// texel for texel. Errors name `light` (the light's file) or the BRDF.
pub fn shrm_orders(env: &Environment, light: &str, brdf: &Brdf, lmax: Option<usize>) -> Result<(OrderChoice, ShCoeffs)> {
    let want = shlight_glossy::brdf_sh::lighting_lmax_for(brdf).map_err(|e| RenderError::new(format!("{}: {e}", brdf.canonical())))?;
    let probe = env.coeffs(want.max(SPECTRUM_LMAX).max(lmax.unwrap_or(0))).map_err(|e| e.context(light))?;
    let c = choose_orders(brdf, SHRM_EPSILON, lmax, None, None, &Spectrum::of(&probe), DEFAULT_MAX_BYTES)
        .map_err(|e| RenderError::new(format!("{}: {e}", brdf.canonical())))?;
    Ok((c, probe))
}

/// Build the reflection map of `choice` from `light` (coefficients at lmax ≥ `choice.lmax`,
/// truncated here).
pub fn shrm_from_choice(light: &ShCoeffs, brdf: &Brdf, c: &OrderChoice) -> Result<Shrm> {
    let co = coefficients(brdf, c.lmax, c.view_lmax).map_err(|e| RenderError::new(e.to_string()))?;
    build_shrm(&light.with_lmax(c.lmax)?, brdf, &co, c.lmax, c.view_lmax, c.size).map_err(|e| RenderError::new(e.to_string()))
}

/// The inputs of a render as the front end read them.
pub struct RenderInputs<'a> {
    /// The mesh and its ray tracer.
    pub scene: &'a Scene,
    /// The mesh's name in messages (its file).
    pub mesh_name: &'a str,
    /// Whether the mesh was welded on load (recorded in a bake).
    pub welded: bool,
    /// The light, already turned by the request's rotation ([`light_from_coeffs`], or
    /// `Environment::Map { map, rotation }`).
    pub env: &'a Environment,
    /// The light's name in messages.
    pub light_name: &'a str,
    /// (the bake's, the renderer's) albedo, from [`scene_albedo`].
    pub albedo: &'a (Albedo, VertexAlbedo),
    /// A baked transfer (PRT modes; checked against the mesh with [`check_transfer_mesh`]) and
    /// its name.
    pub prt: Option<(&'a PrtFile, &'a str)>,
    /// A prebuilt reflection map (mode shrm).
    pub shrm: Option<&'a Shrm>,
    /// The BRDF of a reflection map to build (mode shrm) or of the path tracer's glossy surface
    /// (mode reference), from [`RenderRequest::check_modes`].
    pub brdf: Option<&'a Brdf>,
}

fn no_note(_: &str) {}
fn no_save(_: &PrtFile) -> Result<()> {
    Ok(())
}

/// What a job tells its caller as it goes.
pub struct Hooks<'a> {
    /// Stages and cancellation (polled by the bake and the path tracer).
    pub progress: &'a dyn Progress,
    /// One line per finished step: what was done, with its timing.
    pub note: &'a dyn Fn(&str),
    /// The transfer baked on the fly, as soon as it is baked (an error stops the job).
    pub baked: &'a dyn Fn(&PrtFile) -> Result<()>,
}

impl<'a> Hooks<'a> {
    /// Progress only: no notes, nothing done with a bake.
    pub fn new(progress: &'a dyn Progress) -> Hooks<'a> {
        Hooks { progress, note: &no_note, baked: &no_save }
    }
}

/// What came out of a render.
pub struct RenderOutcome {
    /// Linear radiance, row 0 at the top, the background filled.
    pub image: Image,
    /// The primary hits (coverage).
    pub hits: HitBuffer,
    /// The exposure in stops that maps the light's mean radiance to 0.4 (for PNG output).
    pub exposure: f32,
    pub camera: PerspectiveCamera,
    /// The SH degree of the light that lit the mesh (0 for a path-traced light as given).
    pub light_lmax: usize,
    /// The transfer baked on the fly.
    pub baked: Option<PrtFile>,
    /// The reflection map built on the fly and how its orders were chosen.
    pub built_shrm: Option<(Shrm, OrderChoice)>,
    /// Of mode reference.
    pub path_stats: Option<PathStats>,
}

/// A failed render: the bake's error as the bake gave it (with the mesh's name), else the
/// renderer's.
#[derive(Debug, Clone, PartialEq)]
pub enum JobError {
    Bake(TransferError),
    Render(RenderError),
}

impl fmt::Display for JobError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JobError::Bake(e) => write!(f, "{e}"),
            JobError::Render(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for JobError {}

impl From<RenderError> for JobError {
    fn from(e: RenderError) -> Self {
        JobError::Render(e)
    }
}

impl From<shlight_sh::ShError> for JobError {
    fn from(e: shlight_sh::ShError) -> Self {
        JobError::Render(e.into())
    }
}

impl From<shlight_maps::MapError> for JobError {
    fn from(e: shlight_maps::MapError) -> Self {
        JobError::Render(e.into())
    }
}

fn transpose(r: &Mat3) -> Mat3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| r[j][i]))
}

/// Render: the camera (default framing), the light projected once at the highest degree
/// anything below needs, the reflection map's orders, the primary rays, then the mode: SH
/// irradiance × albedo; a reflection map (given, or built from the unrotated light and turned at
/// look-up); the path tracer; or PRT (the given transfer, checked against the mode and lmax, or
/// one baked on the fly: lmax 4, glossy 6; `samples` stratified rays; interreflected with
/// `bounces`, default 2). Then the background. See [`Hooks`] for what it reports.
pub fn render_job(req: &RenderRequest, inp: &RenderInputs, hooks: &Hooks) -> std::result::Result<RenderOutcome, JobError> {
    let (sp, mode, progress) = (req.spelling, req.mode, hooks.progress);
    let note = |s: String| (hooks.note)(&s);
    let scene = inp.scene;
    let env = inp.env;
    let camera = match req.camera {
        Some(c) => c,
        None => {
            let c = PerspectiveCamera::framing(&scene.mesh.bounds(), req.width, req.height).map_err(|e| e.context(inp.mesh_name))?;
            note(format!("camera: default framing from +z looking toward −z: {} {}", sp.option("camera"), c.spec()));
            c
        }
    };
    // Project the light once, at the highest degree anything below needs.
    let prt_lmax = inp.prt.map(|(p, _)| p.header.lmax as usize).unwrap_or(req.lmax.unwrap_or(if mode == RenderMode::Glossy { 6 } else { 4 }));
    let t_proj = Instant::now();
    let (shrm_choice, spectrum_probe) = match inp.brdf {
        Some(b) if mode == RenderMode::Shrm => {
            progress.stage("projection", 1, STEP);
            let (c, probe) = shrm_orders(env, inp.light_name, b, req.lmax)?;
            (Some(c), Some(probe))
        }
        _ => (None, None),
    };
    let light_lmax = match mode {
        RenderMode::Irradiance => req.lmax.unwrap_or(2),
        RenderMode::Shrm => shrm_choice.as_ref().map(|c| c.lmax).unwrap_or(0),
        RenderMode::Reference => req.light_lmax.unwrap_or(0),
        _ => prt_lmax,
    };
    let bg_lmax = if mode == RenderMode::Reference && req.light_lmax.is_none() { env.lmax().unwrap_or(8) } else { light_lmax };
    let need = if req.background == Background::Sh { light_lmax.max(bg_lmax) } else { light_lmax };
    if need > shlight_sh::MAX_LMAX {
        return Err(RenderError::new(format!("lmax {need} is out of range (supported: 0..={})", shlight_sh::MAX_LMAX)).into());
    }
    progress.stage("projection", 1, STEP);
    let projected = need.max(spectrum_probe.as_ref().map_or(0, |p| p.lmax()));
    let base = match spectrum_probe {
        Some(p) if p.lmax() >= need => p.with_lmax(need)?,
        _ => env.coeffs(need).map_err(|e| e.context(inp.light_name))?,
    };
    if matches!(env, Environment::Map { .. }) {
        note(format!("projected the light to SH at lmax {projected} in {:.2} s", t_proj.elapsed().as_secs_f64()));
    }
    let exposure = auto_exposure(&base);

    progress.stage("primary rays", 1, STEP);
    let t = Instant::now();
    if let Some((p, name)) = inp.prt {
        req.check_transfer_backfaces(p, name)?;
    }
    let backfaces = req.backfaces_for(inp.prt.map(|(p, _)| p));
    let hits = trace_primary_with(scene, &camera, backfaces);
    note(format!(
        "traced {}×{} primary rays in {:.3} s ({} pixels cover the mesh; back faces {}: {} back-face pixels{})",
        req.width,
        req.height,
        t.elapsed().as_secs_f64(),
        hits.covered(),
        backfaces.name(),
        hits.hits.iter().flatten().filter(|h| !h.front).count(),
        if backfaces == BackFaces::Black { ", black" } else { ", shaded from their back sides" }
    ));

    let (mut baked, mut built_shrm, mut path_stats) = (None, None, None);
    let t = Instant::now();
    let mut image = match mode {
        RenderMode::Irradiance => {
            let c = base.with_lmax(light_lmax)?;
            let mut img = diffuse_sh(&hits.gbuffer(), &c, light_lmax, 1.0)?;
            hits.apply_albedo(&mut img, &scene.mesh, &inp.albedo.1);
            note(format!("shaded SH irradiance (lmax {light_lmax}) at {} pixels in {:.3} s", hits.covered(), t.elapsed().as_secs_f64()));
            img
        }
        RenderMode::Shrm => {
            progress.stage("reflection map", 1, STEP);
            let t = Instant::now();
            let built;
            let map: &Shrm = match (inp.shrm, inp.brdf, &shrm_choice) {
                (Some(m), _, _) => m,
                (None, Some(b), Some(c)) => {
                    // Built from the unrotated light: the rotation is applied at look-up (below).
                    let unrotated = match &req.rotation {
                        Some(r) => rotate_coeffs(&base, Some(&transpose(r)))?,
                        None => base.clone(),
                    };
                    built = shrm_from_choice(&unrotated, b, c)?;
                    note(format!(
                        "built an SH reflection map for {}: P_L {}, P_B {}, {}×{} grid, estimated error {:.3} ({:.2} s)",
                        b.canonical(),
                        c.lmax,
                        c.view_lmax,
                        c.size + 1,
                        2 * c.size,
                        c.estimate.total(),
                        t.elapsed().as_secs_f64()
                    ));
                    &built
                }
                _ => return Err(RenderError::new("internal: mode shrm without a BRDF or a map").into()),
            };
            let t = Instant::now();
            // The environment turned by R seen at (n, v) is the unturned one seen at (Rᵀn, Rᵀv)
            // (the BRDF is isotropic and the map is a function of the frame only): a map built
            // here and a prebuilt one rotate alike, and as the viewer rotates its map.
            let back = |d: [f64; 3]| match &req.rotation {
                Some(r) => [0, 1, 2].map(|k| r[0][k] * d[0] + r[1][k] * d[1] + r[2][k] * d[2]),
                None => d,
            };
            let img = hits.gbuffer().shade(|p| map.shade(back(p.normal), back(p.view)))?;
            note(format!("shaded the reflection map at {} pixels in {:.3} s", hits.covered(), t.elapsed().as_secs_f64()));
            if inp.shrm.is_none() {
                if let Some(c) = &shrm_choice {
                    built_shrm = Some((map.clone(), *c));
                }
            }
            img
        }
        RenderMode::Reference => {
            let visibility = req.visibility.unwrap_or(Visibility::On);
            let bounces = if visibility == Visibility::Off { 0 } else { req.bounces.unwrap_or(2) };
            let spp = req.spp.unwrap_or(DEFAULT_SPP);
            let pt_env = match req.light_lmax {
                Some(l) => Environment::Sh(base.with_lmax(l)?),
                None => env.clone(),
            };
            let auto = if matches!(pt_env, Environment::Sh(_)) { Sampling::Cosine } else { Sampling::Mis };
            let sampling = req.sampling.unwrap_or(auto);
            let o = PathOptions { spp, bounces, seed: req.seed, sampling };
            let front = hits.hits.iter().flatten().filter(|h| hits.shades(h)).count();
            progress.stage(PATH_TRACING, front as u64, "pixels");
            let seen = AtomicUsize::new(0);
            let report = |done: usize, _total: usize| {
                let prev = seen.fetch_max(done, Ordering::Relaxed);
                if done > prev {
                    progress.advance((done - prev) as u64);
                }
            };
            // A glossy surface (--brdf or --phong, weighted by --ks, plus --kd × Lambert).
            let material = match inp.brdf {
                Some(b) => {
                    let (kd, ks) = req.kd_ks();
                    Some(GlossyMaterial::new(b.clone(), kd as f64, ks as f64)?)
                }
                None => None,
            };
            let (img, st) = match &material {
                Some(m) => path_trace_glossy(scene, &hits, &pt_env, &inp.albedo.1, m, visibility, &o, &report, &|| progress.cancelled())?,
                None => path_trace_visibility(scene, &hits, &pt_env, &inp.albedo.1, visibility, &o, &report, &|| progress.cancelled())?,
            };
            note(format!(
                "path traced {} pixels × {spp} spp ({}{}direct + {bounces} bounce{}, {} sampling, light: {}) in {:.2} s: {:.2} M samples/s, {:.2} M rays/s",
                st.pixels,
                if visibility == Visibility::Off { "visibility off: " } else { "" },
                match &material {
                    Some(m) => format!("surface {} × {} + {} × Lambert, ", m.ks, m.brdf.canonical(), m.kd),
                    None => String::new(),
                },
                if bounces == 1 { "" } else { "s" },
                match (sampling, material.is_some()) {
                    (Sampling::Mis, false) => "MIS",
                    (Sampling::Cosine, false) => "cosine",
                    (Sampling::Mis, true) => "BRDF + environment MIS",
                    (Sampling::Cosine, true) => "BRDF",
                },
                match req.light_lmax {
                    Some(l) => format!("SH reconstruction at lmax {l}"),
                    None => "the light as given".into(),
                },
                st.seconds,
                st.paths_per_second() / 1e6,
                st.rays_per_second() / 1e6
            ));
            path_stats = Some(st);
            img
        }
        _ => {
            let prt: &PrtFile = match inp.prt {
                Some((p, name)) => {
                    let want = match mode {
                        RenderMode::Unshadowed => Mode::Unshadowed,
                        RenderMode::Shadowed => Mode::Shadowed,
                        _ => Mode::Interreflected,
                    };
                    if mode == RenderMode::Glossy {
                        if p.header.glossy_channels == 0 {
                            return Err(RenderError::new(format!("{name}: has no glossy matrices (bake with {}) for {}", sp.flag("glossy"), sp.mode("glossy"))).into());
                        }
                    } else if p.header.mode != want {
                        return Err(RenderError::new(format!("{name}: holds {} transfer, but {} is {}", p.header.mode.name(), sp.option("mode"), sp.value(mode.name()))).into());
                    }
                    if req.lmax.is_some_and(|l| l != p.header.lmax as usize) {
                        return Err(RenderError::new(format!("{} {} differs from the transfer's lmax {}", sp.option("lmax"), req.lmax.unwrap_or(0), p.header.lmax)).into());
                    }
                    p
                }
                None => {
                    let glossy = mode == RenderMode::Glossy;
                    let (bmode, bounces) = match mode {
                        RenderMode::Unshadowed => (Mode::Unshadowed, 0),
                        RenderMode::Shadowed | RenderMode::Glossy => (Mode::Shadowed, 0),
                        _ => (Mode::Interreflected, req.bounces.unwrap_or(2)),
                    };
                    let o = BakeOptions {
                        lmax: prt_lmax,
                        mode: bmode,
                        bounces,
                        samples: req.samples(),
                        glossy,
                        albedo: inp.albedo.0.clone(),
                        seed: req.seed,
                        welded: inp.welded,
                        backfaces,
                        ..Default::default()
                    };
                    let r = bake(&scene.mesh, scene.tracer.as_ref(), &o, progress).map_err(|e| JobError::Bake(e.with_file(Path::new(inp.mesh_name))))?;
                    note(format!(
                        "baked {} transfer on the fly: lmax {prt_lmax}, {} rays per vertex{}{}, back faces {}, seed {} ({:.2} s; pass {} to reuse a bake)",
                        bmode.name(),
                        if bmode == Mode::Unshadowed { 0 } else { req.samples() },
                        if bounces > 0 { format!(", {bounces} bounces") } else { String::new() },
                        if glossy { ", glossy matrices" } else { "" },
                        backfaces.name(),
                        req.seed,
                        r.stats.total_seconds,
                        sp.option("prt")
                    ));
                    (hooks.baked)(&r.prt)?;
                    baked.insert(r.prt)
                }
            };
            let lmax = prt.header.lmax as usize;
            let light = base.with_lmax(lmax)?;
            progress.stage("relight", 1, STEP);
            let t = Instant::now();
            let (phong, (kd, ks)) = (req.phong(), req.kd_ks());
            let img = if mode == RenderMode::Glossy {
                render_glossy(&hits, &scene.mesh, prt, &light, phong, kd, ks)
            } else {
                render_diffuse(&hits, &scene.mesh, prt, &light)
            }?;
            note(format!(
                "relit and shaded {} ({}) in {:.3} s",
                mode.name(),
                if mode == RenderMode::Glossy { format!("Phong {phong}, kd {kd}, ks {ks}") } else { format!("lmax {lmax}") },
                t.elapsed().as_secs_f64()
            ));
            img
        }
    };
    fill_background(&hits, &mut image, env, req.background, &base.with_lmax(bg_lmax.min(base.lmax()))?);
    Ok(RenderOutcome { image, hits, exposure, camera, light_lmax, baked, built_shrm, path_stats })
}

/// Fill the pixels the mesh does not cover: the environment, its SH reconstruction `sh`, or black.
pub fn fill_background(hits: &HitBuffer, img: &mut Image, env: &Environment, kind: Background, sh: &ShCoeffs) {
    match kind {
        Background::Black => {}
        Background::Env => hits.fill_background(img, |d| env.radiance(d)),
        Background::Sh => {
            let e = Environment::Sh(sh.clone());
            hits.fill_background(img, |d| e.radiance(d));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_geometry::{shapes, Backend};
    use std::cell::RefCell;
    use std::sync::Mutex;

    /// Records the stages a job reports.
    #[derive(Default)]
    struct Stages(Mutex<Vec<(String, String)>>);
    impl Progress for Stages {
        fn stage(&self, name: &str, _total: u64, unit: &str) {
            self.0.lock().unwrap().push((name.into(), unit.into()));
        }
        fn advance(&self, _: u64) {}
        fn finish_stage(&self) {}
    }

    fn uniform(l: f64) -> Environment {
        let mut c = ShCoeffs::zeros(2, 3).unwrap();
        c.coeff_mut(0).copy_from_slice(&[l * 2.0 * std::f64::consts::PI.sqrt(); 3]);
        Environment::Sh(c)
    }

    #[test]
    fn the_checks_name_the_options_as_each_front_end_spells_them() {
        let mut r = RenderRequest::new(RenderMode::Shadowed, Spelling::Cli);
        r.light_lmax = Some(4);
        assert_eq!(r.check_modes().unwrap_err().0, "--spp, --sampling and --light-lmax are for --mode reference");
        r.spelling = Spelling::Python;
        assert_eq!(r.check_modes().unwrap_err().0, "spp, sampling and light_lmax are for mode 'reference'");
        let mut r = RenderRequest::new(RenderMode::Glossy, Spelling::Cli);
        r.bounces = Some(1);
        assert_eq!(r.check_modes().unwrap_err().0, "--bounces is for --mode interreflected and --mode reference");
        let mut r = RenderRequest::new(RenderMode::Irradiance, Spelling::Python);
        r.with_prt = true;
        assert_eq!(r.check_modes().unwrap_err().0, "prt is for the PRT modes (unshadowed, shadowed, interreflected, glossy), not irradiance");
        let mut r = RenderRequest::new(RenderMode::Glossy, Spelling::Cli);
        r.phong = Some(-1.0);
        assert!(r.check_modes().unwrap().is_none());
        assert_eq!(r.check_values().unwrap_err().0, "--phong -1 must be a finite number ≥ 0");
        // Mode shrm builds the default BRDF unless a map is given; both at once are refused.
        let mut r = RenderRequest::new(RenderMode::Shrm, Spelling::Cli);
        assert_eq!(r.check_modes().unwrap().unwrap().canonical(), Brdf::parse(DEFAULT_BRDF).unwrap().canonical());
        r.with_shrm = true;
        assert!(r.check_modes().unwrap().is_none());
        r.brdf = Some("ggx:alpha=0.2".into());
        assert!(r.check_modes().unwrap_err().0.starts_with("give --brdf"));
        // A baked transfer fixed the bake's options; mode reference has its own; no bake, no samples.
        let mut r = RenderRequest::new(RenderMode::Interreflected, Spelling::Cli);
        (r.with_prt, r.samples, r.with_albedo) = (true, Some(64), true);
        assert_eq!(
            r.check_modes().unwrap_err().0,
            "--samples, --albedo shape a bake, but the --prt transfer is already baked with its own: bake again (shlight prt bake) with them, or leave out --prt to bake on the fly"
        );
        (r.samples, r.with_albedo, r.bounces) = (None, false, Some(3));
        assert!(r.check_modes().unwrap_err().0.starts_with("--bounces shapes a bake"));
        r.with_prt = false;
        assert!(r.check_modes().is_ok());
        let mut r = RenderRequest::new(RenderMode::Reference, Spelling::Cli);
        r.lmax = Some(4);
        assert_eq!(
            r.check_modes().unwrap_err().0,
            "--lmax and --samples are for the SH modes; --mode reference takes --light-lmax (band-limit the light) and --spp (samples per pixel) instead"
        );
        let mut r = RenderRequest::new(RenderMode::Shrm, Spelling::Python);
        r.samples = Some(16);
        assert!(r.check_modes().unwrap_err().0.starts_with("samples (rays per vertex of a bake on the fly) is for the PRT modes"));
        assert_eq!(RenderMode::parse("bogus").unwrap_err().0, "mode 'bogus': expected one of irradiance, unshadowed, shadowed, interreflected, glossy, reference, shrm");
        assert_eq!(Background::parse("sh").unwrap(), Background::Sh);
        assert!(parse_sampling("x").is_err());
    }

    #[test]
    fn albedo_and_coefficient_lights_are_checked() {
        let m = shapes::icosphere([0.0; 3], 1.0, 1);
        assert_eq!(scene_albedo(Some(&[0.1, 0.2]), &m).unwrap_err(), AlbedoError::Count(2));
        assert_eq!(scene_albedo(Some(&[2.0]), &m).unwrap_err(), AlbedoError::OutOfRange(2.0));
        assert_eq!(scene_albedo(None, &m).unwrap().1, VertexAlbedo::Constant([1.0; 3]));
        let c = ShCoeffs::zeros(2, 1).unwrap();
        let e = light_from_coeffs("irradiance", &c, "e.json", None).unwrap_err();
        assert_eq!(e.0, "e.json: holds \"irradiance\", but a mesh is lit by radiance coefficients");
        match light_from_coeffs("radiance", &c, "e.json", None).unwrap() {
            Environment::Sh(s) => assert_eq!(s.channels(), 3),
            _ => panic!("coefficients give an SH light"),
        }
    }

    #[test]
    fn a_job_bakes_relights_and_reports_its_steps() {
        // A convex sphere under uniform light 1 with albedo 0.5: shadowed PRT gives 0.5 at the
        // centre, the irradiance mode too; the bake is handed to the hook and returned.
        let scene = Scene::new(shapes::icosphere([0.0; 3], 1.0, 3), Backend::Obvhs).unwrap();
        let env = uniform(1.0);
        let albedo = scene_albedo(Some(&[0.5]), &scene.mesh).unwrap();
        let inputs = RenderInputs { scene: &scene, mesh_name: "sphere", welded: false, env: &env, light_name: "light", albedo: &albedo, prt: None, shrm: None, brdf: None };
        let stages = Stages::default();
        let notes = RefCell::new(Vec::new());
        let saved = RefCell::new(0);
        let note = |s: &str| notes.borrow_mut().push(s.to_string());
        let baked = |p: &PrtFile| {
            assert_eq!(p.header.lmax, 4);
            *saved.borrow_mut() += 1;
            Ok(())
        };
        let mut req = RenderRequest::new(RenderMode::Shadowed, Spelling::Cli);
        (req.width, req.height, req.samples) = (16, 16, Some(64));
        let out = render_job(&req, &inputs, &Hooks { progress: &stages, note: &note, baked: &baked }).unwrap();
        assert!((out.image.get(8, 8)[0] - 0.5).abs() < 0.02, "{:?}", out.image.get(8, 8));
        assert_eq!(*saved.borrow(), 1);
        assert!(out.baked.is_some() && out.built_shrm.is_none() && out.path_stats.is_none());
        assert_eq!(out.light_lmax, 4);
        let n = notes.borrow();
        assert!(n[0].starts_with("camera: default framing from +z looking toward −z: --camera "), "{n:?}");
        assert!(n.iter().any(|s| s.starts_with("baked shadowed transfer on the fly: lmax 4, 64 rays per vertex") && s.ends_with("pass --prt to reuse a bake)")), "{n:?}");
        let st = stages.0.lock().unwrap();
        assert_eq!(st.iter().filter(|(_, u)| u == STEP).map(|(s, _)| s.as_str()).collect::<Vec<_>>(), ["projection", "primary rays", "relight"]);
        // The bake given back: the same image without a bake, the mode and lmax checked.
        let prt = out.baked.unwrap();
        req.with_prt = true;
        let given = RenderInputs { prt: Some((&prt, "b.prt")), ..inputs };
        let again = render_job(&req, &given, &Hooks::new(&Silent)).unwrap();
        assert_eq!(again.image.data(), out.image.data());
        req.mode = RenderMode::Unshadowed;
        let e = render_job(&req, &given, &Hooks::new(&Silent)).err().unwrap();
        assert_eq!(e.to_string(), "b.prt: holds shadowed transfer, but --mode is unshadowed");
        req.spelling = Spelling::Python;
        let e = render_job(&req, &given, &Hooks::new(&Silent)).err().unwrap();
        assert_eq!(e.to_string(), "b.prt: holds shadowed transfer, but mode is 'unshadowed'");
        // A bake error keeps the bake's error type and names the mesh.
        let mut req = RenderRequest::new(RenderMode::Shadowed, Spelling::Python);
        req.samples = Some(0);
        match render_job(&req, &inputs, &Hooks::new(&Silent)).err().unwrap() {
            JobError::Bake(e) => assert!(e.to_string().starts_with("sphere: "), "{e}"),
            e => panic!("{e}"),
        }
    }

    use shlight_transfer::progress::Silent;
}
