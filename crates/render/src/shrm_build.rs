//! Building an SH reflection map, as `shlight shrm build` and `shlight.shrm_build` do.
//!
//! The front end parses its options into [`ShrmBuildOptions`], checks them
//! ([`ShrmBuildOptions::check`], before reading anything), reads the light (an environment map or
//! coefficients: [`ShrmLight`]), and calls [`plan_shrm_build`]: the light's spectrum is measured
//! to [`SPECTRUM_LMAX`] (a map is projected, then turned), the orders left out are chosen for
//! the estimated error, and the [`ShrmPlan`] says what was chosen, with its notes and warnings
//! as data ([`ShrmMessage`]). [`ShrmPlan::build`] then builds the map, in frequency space or by
//! brute-force angular prefiltering.
use crate::error::{RenderError, Result};
use crate::spelling::Spelling;
use shlight_glossy::brdf_sh::{choose_orders, coefficients, lighting_lmax_for, map_bytes, OrderChoice, Spectrum, PEAK_FRACTION};
use shlight_glossy::reference::{reference_maps, Environment};
use shlight_glossy::shrm::{build, Shrm};
use shlight_glossy::Brdf;
use shlight_maps::convert::resample;
use shlight_maps::{project, EnvMap, Layout, ProjectOptions};
use shlight_sh::rotation::{Mat3, ShRotation};
use shlight_sh::ShCoeffs;
use shlight_transfer::progress::Progress;
use std::time::Instant;

/// The least degree a map is projected to before the orders are chosen (the projection goes
/// to [`lighting_lmax_for`] the BRDF when that is higher, once: the build reuses it).
pub const SPECTRUM_LMAX: usize = 32;

/// Wall-clock times of the steps of a build, in order: each step runs from the end of the
/// previous one, so the steps add up to the whole (`Steps::total`).
#[derive(Clone, Debug)]
pub struct Steps {
    last: Instant,
    start: Instant,
    /// `(name, seconds)`.
    pub steps: Vec<(String, f64)>,
}

impl Steps {
    /// Start timing now.
    pub fn start() -> Steps {
        let now = Instant::now();
        Steps { last: now, start: now, steps: Vec::new() }
    }

    /// The step `name` ended now.
    pub fn lap(&mut self, name: impl Into<String>) {
        let now = Instant::now();
        self.steps.push((name.into(), (now - self.last).as_secs_f64()));
        self.last = now;
    }

    /// Seconds since [`Steps::start`] (the sum of the steps up to the last lap).
    pub fn total(&self) -> f64 {
        (self.last - self.start).as_secs_f64()
    }

    /// `"name 0.123 s, …; total 0.456 s"`.
    pub fn describe(&self) -> String {
        let parts: Vec<String> = self.steps.iter().map(|(n, t)| format!("{n} {t:.3} s")).collect();
        format!("{}; total {:.3} s", parts.join(", "), self.total())
    }
}

/// The lighting of a build, as the front end read it.
pub enum ShrmLight {
    /// An environment map.
    Map(EnvMap),
    /// SH coefficients and the quantity they declare (`"radiance"` for bare coefficients).
    Coeffs { coeffs: ShCoeffs, quantity: String },
}

/// The options of a build (`None`: chosen for `epsilon`).
#[derive(Clone, Debug)]
pub struct ShrmBuildOptions {
    pub brdf: Brdf,
    /// P_L, the lighting degree.
    pub lmax: Option<usize>,
    /// P_B, the view degree.
    pub view_lmax: Option<usize>,
    /// Grid steps N over [0, π] (N+1 rows in α, 2N columns in β).
    pub size: Option<usize>,
    /// Turn the lighting first (a light at d moves to R d).
    pub rotation: Option<Mat3>,
    /// The target ε of the automatic choice: mean relative error over the map's axes ≤ ε and
    /// largest error ≤ ε/3 of the peak, estimated per direction (`choose_orders`).
    pub epsilon: f64,
    /// The storage budget of an automatically chosen map, in MiB.
    pub max_mib: f64,
    /// Build by brute-force angular prefiltering of a map instead.
    pub reference: bool,
    /// With `reference`: resample the map to a lat-long 2N×N first.
    pub reference_env: Option<usize>,
    /// With `reference`: extra view nodes against aliasing.
    pub reference_view_extra: usize,
    /// Hold explicit orders to `max_mib` too (an oversized map is an error instead of an
    /// allocation that may exhaust memory). The CLI builds what it is asked for.
    pub strict_budget: bool,
    pub spelling: Spelling,
}

impl ShrmBuildOptions {
    /// The options against each other, before the light is read: `light_is_map` says whether
    /// the light is an environment map (brute force needs one), `light` names it.
    pub fn check(&self, light_is_map: bool, light: &str) -> Result<()> {
        let sp = self.spelling;
        let o = |n: &str| sp.option(n);
        if !(self.epsilon > 0.0 && self.epsilon < 1.0) {
            return Err(RenderError::new(format!("{} {} must lie in (0, 1)", o("epsilon"), self.epsilon)));
        }
        if !(self.max_mib.is_finite() && self.max_mib > 0.0) {
            return Err(RenderError::new(format!("{} {} must be a positive number", o("max_mib"), self.max_mib)));
        }
        if self.reference && !light_is_map {
            return Err(RenderError::new(format!(
                "{light}: {} needs an environment map (brute force runs over its texels), not coefficients",
                sp.flag("reference")
            )));
        }
        if self.reference_env.is_some() && !self.reference {
            return Err(RenderError::new(format!("{} is for {}", o("reference_env"), sp.flag("reference"))));
        }
        if self.rotation.is_some() && self.reference {
            let how = if sp == Spelling::Cli { ", e.g. with `shlight convert`" } else { "" };
            return Err(RenderError::new(format!("{} is not supported with {} (rotate the map itself first{how})", o("rotate"), sp.flag("reference"))));
        }
        // The explicit orders early (choose_orders repeats the check with the same words).
        if let Some(n) = self.size {
            if !(2..=4096).contains(&n) {
                // The CLI names the grid `--grid` (its `--size` is an image's); Python keeps `size=`.
                let name = if sp == Spelling::Cli { "--grid".to_string() } else { o("size") };
                return Err(RenderError::new(format!("{name} {n} is out of range (2..=4096 grid steps)")));
            }
        }
        Ok(())
    }
}

/// How much a message matters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// What was chosen or done.
    Info,
    /// Worth knowing, asked for (e.g. given orders that miss the target).
    Note,
    /// Probably not what was wanted.
    Warning,
}

/// A line for the user (the CLI prints `shrm: `, `shrm: note: ` or `shrm: warning: ` and the
/// text; Python issues the warnings as `UserWarning("shrm: " + text)`).
#[derive(Clone, Debug, PartialEq)]
pub struct ShrmMessage {
    pub level: Level,
    pub text: String,
}

impl ShrmMessage {
    fn new(level: Level, text: String) -> ShrmMessage {
        ShrmMessage { level, text }
    }
}

/// A build with its orders chosen: [`ShrmPlan::build`] makes the map.
pub struct ShrmPlan {
    pub choice: OrderChoice,
    /// Which of (lmax, view_lmax, size) were given.
    pub given: [bool; 3],
    /// The choice, then its notes and warnings, in order.
    pub messages: Vec<ShrmMessage>,
    /// The steps so far (projection, order choice), continued by [`ShrmPlan::build`].
    pub steps: Steps,
    opts: ShrmBuildOptions,
    map: Option<EnvMap>,
    probe: ShCoeffs,
    name: String,
    source: String,
}

/// A built map and what the build took.
pub struct ShrmBuilt {
    /// With `source`, `lmax` and the estimated error set (a brute-force map has none).
    pub shrm: Shrm,
    /// How the map was built and how long each step took (from [`plan_shrm_build`] on).
    pub summary: ShrmMessage,
    /// Every step from [`plan_shrm_build`] on, with its time.
    pub steps: Steps,
}

fn rotated(c: ShCoeffs, rotation: Option<&Mat3>) -> Result<ShCoeffs> {
    match rotation {
        Some(r) => Ok(ShRotation::from_matrix(c.lmax(), r)?.apply(&c)?),
        None => Ok(c),
    }
}

/// Project `map` to `lmax`, reporting the rows as stage "projection"; errors name the light.
fn project_light(map: &EnvMap, lmax: usize, name: &str, progress: &dyn Progress) -> Result<ShCoeffs> {
    progress.stage("projection", shlight_maps::project::progress_total(map) as u64, "rows");
    let tick = |n: usize| progress.advance(n as u64);
    project(map, &ProjectOptions { progress: Some(&tick), ..ProjectOptions::new(lmax) }).map_err(|e| RenderError::new(format!("{name}: {e}")))
}

/// The environment of the brute-force sums over `map`: the map itself, or resampled to a
/// lat-long map of 2N×N (`env_size` N); errors name the map (`name`).
pub fn reference_environment(map: &EnvMap, env_size: Option<usize>, name: &str) -> Result<Environment> {
    Ok(match env_size {
        Some(n) => Environment::from_envmap(&resample(map, Layout::LatLong, 2 * n, n, 4).map_err(|e| RenderError::new(format!("{name}: {e}")))?),
        None => Environment::from_envmap(map),
    })
}

/// Project the light (a map: once, to the order the BRDF can use, [`lighting_lmax_for`], at
/// least [`SPECTRUM_LMAX`] and the given `lmax`) and choose the orders from it (after
/// [`ShrmBuildOptions::check`]). `name` names the light in messages; `source` is recorded in
/// the map. The steps are timed from the call on ([`ShrmPlan::steps`]).
pub fn plan_shrm_build(opts: &ShrmBuildOptions, light: ShrmLight, name: &str, source: &str, progress: &dyn Progress) -> Result<ShrmPlan> {
    plan_shrm_build_timed(opts, light, name, source, progress, Steps::start())
}

/// [`plan_shrm_build`] continuing `steps` (a front end that timed reading the light first).
pub fn plan_shrm_build_timed(opts: &ShrmBuildOptions, light: ShrmLight, name: &str, source: &str, progress: &dyn Progress, mut steps: Steps) -> Result<ShrmPlan> {
    let sp = opts.spelling;
    let rotation = opts.rotation.as_ref();
    let brdf = &opts.brdf;
    let (map, probe) = match light {
        ShrmLight::Coeffs { coeffs, quantity } => {
            if quantity != "radiance" {
                return Err(RenderError::new(format!("{name}: holds \"{quantity}\", but a reflection map filters radiance")));
            }
            (None, rotated(coeffs, rotation)?)
        }
        ShrmLight::Map(m) => {
            // Brute force needs only the spectrum; a frequency-space build the bands it uses.
            let want = match (opts.lmax, opts.reference) {
                (Some(l), _) => l,
                (None, true) => 0,
                (None, false) => lighting_lmax_for(brdf).map_err(|e| RenderError::new(format!("{}: {e}", brdf.canonical())))?,
            };
            let lmax = want.max(SPECTRUM_LMAX);
            let c = project_light(&m, lmax, name, progress)?;
            let c = rotated(c, rotation)?;
            steps.lap(format!("projection (l ≤ {lmax})"));
            (Some(m), c)
        }
    };
    let budget = opts.max_mib * 1024.0 * 1024.0;
    let choice = choose_orders(brdf, opts.epsilon, opts.lmax, opts.view_lmax, opts.size, &Spectrum::of(&probe), budget as u64)
        .map_err(|e| RenderError::new(format!("{}: {e}", brdf.canonical())))?;
    steps.lap("order choice");
    let given = [opts.lmax.is_some(), opts.view_lmax.is_some(), opts.size.is_some()];
    if opts.strict_budget {
        let bytes = map_bytes(choice.view_lmax, choice.size);
        if bytes as f64 > budget {
            return Err(RenderError::new(format!(
                "a map of P_B = {} on a {}×{} grid needs {:.1} MiB, more than {} {} (raise {} to build it)",
                choice.view_lmax,
                choice.size + 1,
                2 * choice.size,
                bytes as f64 / (1024.0 * 1024.0),
                sp.option("max_mib"),
                opts.max_mib,
                sp.option("max_mib")
            )));
        }
    }
    let how = |g: bool| if g { "given" } else { "chosen" };
    let mut messages = vec![ShrmMessage::new(
        Level::Info,
        format!(
            "{}: P_L = {} ({}), P_B = {} ({}), grid {}×{} ({}); estimated per direction for this lighting: mean relative error {:.4}, largest error {:.4} of the peak{} (targets {:.4} and {:.4}); estimated relative RMS error {:.4} (truncation {:.4}, interpolation {:.4}){}",
            brdf.canonical(),
            choice.lmax,
            how(given[0]),
            choice.view_lmax,
            how(given[1]),
            choice.size + 1,
            2 * choice.size,
            how(given[2]),
            choice.directional.mean_relative,
            choice.directional.max_over_peak,
            if choice.directional.from_lighting { "" } else { " (bands beyond the lighting's bounded in the worst case)" },
            opts.epsilon,
            opts.epsilon * PEAK_FRACTION,
            choice.estimate.total(),
            choice.estimate.truncation,
            choice.estimate.interpolation,
            if choice.reliable { "" } else { " (a lower bound: the view degrees beyond 16 still hold energy)" }
        ),
    )];
    if choice.meets_target && !choice.reliable && !given.iter().any(|g| *g) {
        messages.push(ShrmMessage::new(
            Level::Warning,
            format!(
                "the estimates meet {} {} up to view degree 16, but the degrees above it still hold energy for this BRDF: the measured error can be larger (docs/glossy.md, \"Default accuracy\")",
                sp.option("epsilon"),
                opts.epsilon
            ),
        ));
    }
    if !choice.meets_target {
        if given.iter().any(|g| *g) {
            messages.push(ShrmMessage::new(
                Level::Note,
                format!(
                    "with the orders given, the estimates (mean relative {:.4}, largest {:.4} of the peak, RMS {:.4}) miss {} {}",
                    choice.directional.mean_relative,
                    choice.directional.max_over_peak,
                    choice.estimate.total(),
                    sp.option("epsilon"),
                    opts.epsilon
                ),
            ));
        } else {
            messages.push(ShrmMessage::new(
                Level::Warning,
                format!(
                    "the estimates (mean relative {:.4}, largest {:.4} of the peak, RMS {:.4}) do not meet {} {} within the limits (P_B ≤ 16, P_L ≤ 160, {} {}); this is the map that comes closest",
                    choice.directional.mean_relative,
                    choice.directional.max_over_peak,
                    choice.estimate.total(),
                    sp.option("epsilon"),
                    opts.epsilon,
                    sp.option("max_mib"),
                    opts.max_mib
                ),
            ));
        }
    }
    if !opts.reference && map.is_none() && choice.lmax > probe.lmax() {
        messages.push(ShrmMessage::new(
            Level::Warning,
            format!("{name} has lmax {}, so bands {}..={} of the lighting are zero", probe.lmax(), probe.lmax() + 1, choice.lmax),
        ));
    }
    Ok(ShrmPlan { choice, given, messages, steps, opts: opts.clone(), map, probe, name: name.to_string(), source: source.to_string() })
}

impl ShrmPlan {
    /// Build the map (stage "build"), timing each step after those of the plan: the summary
    /// lists every step from [`plan_shrm_build`] on and their total.
    pub fn build(self, progress: &dyn Progress) -> Result<ShrmBuilt> {
        let ShrmPlan { choice, opts, map, probe, name, source, mut steps, .. } = self;
        progress.stage("build", 1, crate::job::STEP);
        let (mut shrm, how) = if opts.reference {
            let map = map.as_ref().ok_or_else(|| RenderError::new(format!("{name}: brute force needs an environment map")))?;
            let env = reference_environment(map, opts.reference_env, &name)?;
            steps.lap("environment");
            let r = reference_maps(&opts.brdf, &env, choice.view_lmax, choice.size, opts.reference_view_extra)?;
            steps.lap(format!("brute-force angular prefiltering over {} texels", env.len()));
            (r, "brute-force build")
        } else {
            // The plan projected the map to at least choice.lmax (or the coefficients are all
            // there is): no second projection.
            let light = probe.with_lmax(choice.lmax.min(probe.lmax()))?;
            let co = coefficients(&opts.brdf, choice.lmax, choice.view_lmax)?;
            steps.lap("BRDF coefficients");
            let m = build(&light, &opts.brdf, &co, choice.lmax, choice.view_lmax, choice.size)?;
            steps.lap("maps");
            (m, "frequency-space build")
        };
        progress.advance(1);
        shrm.source = source;
        if !opts.reference {
            shrm.estimated_error = Some(choice.directional.mean_relative);
            shrm.lmax = choice.lmax;
        }
        let summary = ShrmMessage::new(Level::Info, format!("{how}: {}", steps.describe()));
        Ok(ShrmBuilt { shrm, summary, steps })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_transfer::progress::Silent;

    fn options(spelling: Spelling) -> ShrmBuildOptions {
        ShrmBuildOptions {
            brdf: Brdf::parse("phong:s=8").unwrap(),
            lmax: None,
            view_lmax: None,
            size: None,
            rotation: None,
            epsilon: 0.02,
            max_mib: 256.0,
            reference: false,
            reference_env: None,
            reference_view_extra: 6,
            strict_budget: false,
            spelling,
        }
    }

    fn light(lmax: usize) -> ShCoeffs {
        let mut c = ShCoeffs::zeros(lmax, 3).unwrap();
        for i in 0..c.num_coeffs() {
            let v = 1.0 / (1.0 + i as f64);
            c.coeff_mut(i).copy_from_slice(&[v, 0.5 * v, 0.25 * v]);
        }
        c
    }

    #[test]
    fn the_checks_name_the_options_as_each_front_end_spells_them() {
        let mut o = options(Spelling::Cli);
        o.reference = true;
        assert_eq!(o.check(false, "e.json").unwrap_err().0, "e.json: --reference needs an environment map (brute force runs over its texels), not coefficients");
        o.rotation = Some([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        assert_eq!(o.check(true, "m.hdr").unwrap_err().0, "--rotate is not supported with --reference (rotate the map itself first, e.g. with `shlight convert`)");
        o.spelling = Spelling::Python;
        assert_eq!(o.check(true, "m.hdr").unwrap_err().0, "rotation is not supported with reference=True (rotate the map itself first)");
        let mut o = options(Spelling::Python);
        o.reference_env = Some(8);
        assert_eq!(o.check(true, "m.hdr").unwrap_err().0, "reference_env is for reference=True");
        o.reference_env = None;
        o.max_mib = -1.0;
        assert_eq!(o.check(true, "m.hdr").unwrap_err().0, "max_mib -1 must be a positive number");
    }

    #[test]
    fn a_plan_says_what_it_chose_and_warns_of_missing_bands() {
        let mut o = options(Spelling::Cli);
        o.lmax = Some(6);
        o.size = Some(8);
        let quantity = "radiance".to_string();
        let plan = plan_shrm_build(&o, ShrmLight::Coeffs { coeffs: light(2), quantity: quantity.clone() }, "l.json", "l.json", &Silent).unwrap();
        assert_eq!(plan.given, [true, false, true]);
        assert_eq!(plan.choice.lmax, 6);
        assert_eq!(plan.messages[0].level, Level::Info);
        assert!(plan.messages[0].text.starts_with("phong:s=8,frame=reflection: P_L = 6 (given), P_B = "), "{:?}", plan.messages);
        let last = plan.messages.last().unwrap();
        assert_eq!((last.level, last.text.as_str()), (Level::Warning, "l.json has lmax 2, so bands 3..=6 of the lighting are zero"));
        let built = plan.build(&Silent).unwrap();
        assert_eq!((built.shrm.lmax, built.shrm.rows, built.shrm.source.as_str()), (6, 9, "l.json"));
        assert!(built.shrm.estimated_error.is_some());
        assert!(built.summary.text.starts_with("frequency-space build: order choice "), "{}", built.summary.text);
        // The steps add up to the total the summary prints.
        let sum: f64 = built.steps.steps.iter().map(|s| s.1).sum();
        assert!((sum - built.steps.total()).abs() < 1e-9, "{:?}", built.steps);
        // Radiance only; explicit orders held to the budget when asked.
        let e = plan_shrm_build(&o, ShrmLight::Coeffs { coeffs: light(2), quantity: "irradiance".into() }, "l.json", "", &Silent).err().unwrap();
        assert_eq!(e.0, "l.json: holds \"irradiance\", but a reflection map filters radiance");
        o.spelling = Spelling::Python;
        o.strict_budget = true;
        (o.view_lmax, o.size, o.max_mib) = (Some(4), Some(512), 1.0);
        let e = plan_shrm_build(&o, ShrmLight::Coeffs { coeffs: light(2), quantity }, "light", "", &Silent).err().unwrap();
        assert!(e.0.ends_with("more than max_mib 1 (raise max_mib to build it)"), "{e}");
    }
}
