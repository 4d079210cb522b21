//! Reflection maps with the **default** orders against brute force, per direction (issue 14):
//! the mean relative error over the sphere of reflection directions is at most 3 % and the
//! largest error at most 1 % of the peak, and the map is never negative.
//!
//! The reference is `reference::brute_force`: the sum over every texel of the map as given of
//! radiance × the BRDF evaluated directly × the texel's exact solid angle. It shares nothing with
//! the map's build but the texels (no SH, no truncation). The probe is the small lat-long Grace
//! probe of the repository (256×128), and the lobes are the (Phong s = 32 and 128).
use shlight_glossy::brdf_sh::{choose_orders, coefficients, fibonacci_directions, lighting_lmax_for, Spectrum, DEFAULT_EPSILON, DEFAULT_MAX_BYTES, PEAK_FRACTION, RELATIVE_FLOOR};
use shlight_glossy::reference::{brute_force_many, Environment};
use shlight_glossy::shrm::build;
use shlight_glossy::Brdf;
use shlight_maps::{project, ProjectOptions};
use shlight_sh::irradiance::LUMINANCE;
use std::path::Path;

fn lum(c: &[f64]) -> f64 {
    LUMINANCE[0] * c[0] + LUMINANCE[1] * c[1] + LUMINANCE[2] * c[2]
}

#[test]
fn default_orders_meet_the_per_direction_targets_against_brute_force() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).unwrap();
    let env = Environment::from_envmap(&map);
    // Reflection directions uniform over the sphere; N = V = R (the lobe depends on R only).
    let pairs: Vec<([f64; 3], [f64; 3])> = fibonacci_directions(600).into_iter().map(|r| (r, r)).collect();
    for spec in ["phong:s=32", "phong:s=128"] {
        let brdf = Brdf::parse(spec).unwrap();
        let light = project(&map, &ProjectOptions::new(lighting_lmax_for(&brdf).unwrap().max(32))).unwrap();
        let c = choose_orders(&brdf, DEFAULT_EPSILON, None, None, None, &Spectrum::of(&light), DEFAULT_MAX_BYTES).unwrap();
        assert!(c.meets_target, "{spec}: {c:?}");
        let co = coefficients(&brdf, c.lmax, c.view_lmax).unwrap();
        let m = build(&light, &brdf, &co, c.lmax, c.view_lmax, c.size).unwrap();
        let want: Vec<f64> = brute_force_many(&brdf, &env, &pairs).iter().map(|v| lum(v)).collect();
        let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
        let (mut mean, mut max, mut min) = (0.0, 0.0f64, f64::INFINITY);
        let mut o = [0.0; 3];
        let mut s = [0.0; 3];
        for ((n, v), w) in pairs.iter().zip(&want) {
            m.shade_into(*n, *v, &mut o);
            m.shade_signed_into(*n, *v, &mut s);
            let (got, signed) = (lum(&o), lum(&s));
            // Clamping at 0 never increases the error where the true value is >= 0.
            assert!((got - w).abs() <= (signed - w).abs() + 1e-12, "{spec}: clamp made it worse");
            let d = (got - w).abs();
            mean += d / w.max(RELATIVE_FLOOR * peak);
            max = max.max(d);
            min = min.min(o.iter().fold(f64::INFINITY, |a, b| a.min(*b)));
        }
        mean /= pairs.len() as f64;
        eprintln!("{spec}: P_L {} grid {} estimate {:?}; measured mean {mean:.4}, max {:.4} of the peak", c.lmax, c.size, c.directional, max / peak);
        assert!(mean <= DEFAULT_EPSILON, "{spec}: mean relative error {mean} > {DEFAULT_EPSILON} ({c:?})");
        assert!(max <= PEAK_FRACTION * DEFAULT_EPSILON * peak, "{spec}: max error {} of the peak ({c:?})", max / peak);
        assert!(min >= 0.0, "{spec}: negative radiance {min}");
        // The estimate is not vacuous: the measurement is of its order.
        assert!(mean > 0.1 * c.directional.mean_relative && mean < 2.0 * c.directional.mean_relative, "{spec}: measured {mean}, estimated {:?}", c.directional);
    }
}

#[test]
fn blinn_phong_at_the_default_orders_meets_the_per_pair_targets() {
    // Blinn–Phong s = 32 in its default frame (reflection-normal) at 600 (R, V) pairs: R on a
    // Fibonacci spiral, V uniform over the sphere about R (μ_o = R·V uniform: a sphere image's
    // pixel measure), N = (R + V)/|R + V|; the same brute force over the probe's texels.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).unwrap();
    let env = Environment::from_envmap(&map);
    let brdf = Brdf::parse("blinn:s=32").unwrap();
    assert_eq!(brdf.frame(), shlight_glossy::brdf::Frame::ReflectionNormal);
    let mut rng = shlight_sh::rng::Rng::new(77);
    let pairs: Vec<([f64; 3], [f64; 3])> = fibonacci_directions(600)
        .into_iter()
        .map(|r| {
            let (_, _, x, y) = shlight_glossy::shrm::axis_frame(r);
            let mu = 2.0 * rng.next_f64() - 1.0;
            let ph = 2.0 * std::f64::consts::PI * rng.next_f64();
            let st = (1.0 - mu * mu).max(0.0).sqrt();
            let (a, b) = (st * ph.cos(), st * ph.sin());
            let v: [f64; 3] = std::array::from_fn(|i| a * x[i] + b * y[i] + mu * r[i]);
            let h: [f64; 3] = std::array::from_fn(|i| r[i] + v[i]);
            let l = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            (h.map(|c| c / l), v)
        })
        .collect();
    let light = project(&map, &ProjectOptions::new(lighting_lmax_for(&brdf).unwrap().max(32))).unwrap();
    let c = choose_orders(&brdf, DEFAULT_EPSILON, None, None, None, &Spectrum::of(&light), DEFAULT_MAX_BYTES).unwrap();
    assert!(c.meets_target, "{c:?}");
    let co = coefficients(&brdf, c.lmax, c.view_lmax).unwrap();
    let m = build(&light, &brdf, &co, c.lmax, c.view_lmax, c.size).unwrap();
    let want: Vec<f64> = brute_force_many(&brdf, &env, &pairs).iter().map(|v| lum(v)).collect();
    let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
    let (mut mean, mut max) = (0.0, 0.0f64);
    let mut o = [0.0; 3];
    for ((n, v), w) in pairs.iter().zip(&want) {
        m.shade_into(*n, *v, &mut o);
        let d = (lum(&o) - w).abs();
        mean += d / w.max(RELATIVE_FLOOR * peak);
        max = max.max(d);
    }
    mean /= pairs.len() as f64;
    eprintln!("blinn:s=32: P_L {} P_B {} grid {} estimate {:?}; measured mean {mean:.4}, max {:.4} of the peak", c.lmax, c.view_lmax, c.size, c.directional, max / peak);
    assert!(mean <= DEFAULT_EPSILON, "mean relative error {mean} ({c:?})");
    assert!(max <= PEAK_FRACTION * DEFAULT_EPSILON * peak, "max error {} of the peak ({c:?})", max / peak);
}

#[test]
fn the_old_energy_orders_are_too_low_per_direction() {
    // At the order where the energy (RMS) criterion alone stops (ε_rms = 0.02), Phong s = 128
    // misses the per-direction targets on this probe: the dark directions ring. The
    // per-direction estimate sees it; the choice goes higher.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).unwrap();
    let brdf = Brdf::parse("phong:s=128").unwrap();
    let light = project(&map, &ProjectOptions::new(lighting_lmax_for(&brdf).unwrap())).unwrap();
    let spectrum = Spectrum::of(&light);
    let auto = choose_orders(&brdf, DEFAULT_EPSILON, None, None, None, &spectrum, DEFAULT_MAX_BYTES).unwrap();
    let energy_l = (0..auto.lmax)
        .find(|&l| shlight_glossy::brdf_sh::estimate_error(&coefficients(&brdf, 64, 0).unwrap(), l, 0, 1 << 20, &spectrum).truncation <= 0.94 * 0.02)
        .expect("the energy criterion stops below the per-direction choice");
    let d = shlight_glossy::brdf_sh::directional_estimate(&brdf, energy_l, auto.size, &spectrum).unwrap();
    assert!(d.mean_relative > DEFAULT_EPSILON, "P_L {energy_l}: {d:?}");
    assert!(auto.lmax > energy_l + 5, "{auto:?}");
}

#[test]
fn ggx_fresnel_view_factor_is_exact_and_shrinks_the_view_truncation() {
    // GGX α = 0.3, F0 = 0.04 under the probe projected to l = 20 and sampled band-limited (the
    // brute force sees exactly that lighting: what is left is the view truncation at P_B = 16).
    // The same exact series (no grid) with and without the Fresnel view factor F(N·V) (the
    // factored coefficients times F at the look-up, as `Shrm::shade`; the plain 3-D quadrature),
    // at 400 (R, V) pairs drawn as the estimate draws them. The factor comes out of the lighting
    // integral exactly, so it can only change the truncation; measured (docs/glossy.md, "The
    // Fresnel view factor"; here 6.0 % and 2.2 % of the peak against 9.2 % and 4.2 %): the
    // factored mean and largest error are well below the plain ones.
    use shlight_glossy::brdf_sh::{quadrature, QuadratureRule};
    use shlight_glossy::shrm::exact_shade;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).unwrap();
    let light = project(&map, &ProjectOptions::new(20)).unwrap();
    let env = Environment::from_coeffs(&light, 48).unwrap();
    let brdf = Brdf::parse("ggx:alpha=0.3").unwrap();
    assert_eq!(brdf.view_fresnel(), Some([0.04; 3]));
    let (pl, pb) = (20, 16);
    let factored = coefficients(&brdf, pl, pb).unwrap();
    assert_eq!(factored.view_fresnel(), Some([0.04; 3]));
    let plain = quadrature(&brdf, pl, pb, &QuadratureRule::for_brdf(&brdf, pl, pb));
    assert_eq!(plain.view_fresnel(), None);
    let mut rng = shlight_sh::rng::Rng::new(78);
    let pairs: Vec<([f64; 3], [f64; 3])> = fibonacci_directions(400)
        .into_iter()
        .map(|r| {
            let (_, _, x, y) = shlight_glossy::shrm::axis_frame(r);
            let mu = 2.0 * rng.next_f64() - 1.0;
            let ph = 2.0 * std::f64::consts::PI * rng.next_f64();
            let st = (1.0 - mu * mu).max(0.0).sqrt();
            let v: [f64; 3] = std::array::from_fn(|i| st * ph.cos() * x[i] + st * ph.sin() * y[i] + mu * r[i]);
            let h: [f64; 3] = std::array::from_fn(|i| r[i] + v[i]);
            let l = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            (h.map(|c| c / l), v)
        })
        .collect();
    let want: Vec<f64> = brute_force_many(&brdf, &env, &pairs).iter().map(|v| lum(v)).collect();
    let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
    let measure = |co: &shlight_glossy::BrdfCoeffs| -> (f64, f64) {
        let (mut mean, mut max) = (0.0, 0.0f64);
        for ((n, v), w) in pairs.iter().zip(&want) {
            let got = lum(&exact_shade(&light, co, brdf.frame(), pl, pb, *n, *v).unwrap()).max(0.0);
            let d = (got - w).abs();
            mean += d / w.max(RELATIVE_FLOOR * peak);
            max = max.max(d);
        }
        (mean / pairs.len() as f64, max / peak)
    };
    let (mf, xf) = measure(&factored);
    let (mp, xp) = measure(&plain);
    eprintln!("GGX α 0.3 at (P_L {pl}, P_B {pb}), band-limited light: with the view factor mean {mf:.4} max/peak {xf:.4}; without {mp:.4}, {xp:.4}");
    assert!(mf < 0.8 * mp && xf < 0.7 * xp, "factored {mf:.4}/{xf:.4}, plain {mp:.4}/{xp:.4}");
    // And the map does what the exact series does: Shrm::shade carries F (a small grid).
    let m = build(&light, &brdf, &factored, pl, pb, 24).unwrap();
    assert_eq!(m.view_fresnel, Some([0.04; 3]));
    let back = shlight_glossy::Shrm::from_bytes(&m.to_bytes(), Path::new("g.shrm")).unwrap();
    assert_eq!(back, m, "a version 2 file round-trips");
    let mut o = [0.0; 3];
    let (n, v) = pairs[7];
    m.shade_signed_into(n, v, &mut o);
    let e = exact_shade(&light, &factored, brdf.frame(), pl, pb, n, v).unwrap();
    assert!((lum(&o) - lum(&e)).abs() < 0.02 * peak, "map {} exact {}", lum(&o), lum(&e));
}

#[test]
fn a_map_that_misses_the_largest_error_target_does_not_fill_the_budget() {
    // GGX α = 0.3, F0 = 0.9 on the lat-long probe: the view degrees above 16 keep the largest
    // error near 4.7 % of the peak whatever the grid (measured at 68, 121 and 191 steps:
    // docs/glossy.md, "Default accuracy"), so the target (1 % of the peak) is out of reach. The
    // grid of such a miss is sized for a fraction of its truncation error, not for the target
    // (which filled the 256 MiB budget: 191 steps, 240 MiB); the map against brute force is as
    // good as the exact series at the same orders (no grid) at 400
    // pairs drawn as `shrm_accuracy` draws them, but for the MISS_GRID_FRACTION of the
    // truncation's largest error the rule lets the grid add.
    use shlight_glossy::brdf_sh::{map_bytes, MISS_GRID_FRACTION};
    use shlight_glossy::reference::measurement_pairs;
    use shlight_glossy::shrm::exact_shade;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).unwrap();
    let env = Environment::from_envmap(&map);
    let brdf = Brdf::parse("ggx:alpha=0.3,f0=0.9").unwrap();
    let light = project(&map, &ProjectOptions::new(lighting_lmax_for(&brdf).unwrap().max(32))).unwrap();
    let c = choose_orders(&brdf, DEFAULT_EPSILON, None, None, None, &Spectrum::of(&light), DEFAULT_MAX_BYTES).unwrap();
    assert!(!c.meets_target, "{c:?}");
    assert!(map_bytes(c.view_lmax, c.size) <= DEFAULT_MAX_BYTES / 2, "a miss takes {} MiB: {c:?}", map_bytes(c.view_lmax, c.size) >> 20);
    let co = coefficients(&brdf, c.lmax, c.view_lmax).unwrap();
    let m = build(&light, &brdf, &co, c.lmax, c.view_lmax, c.size).unwrap();
    let pairs = measurement_pairs(&brdf, 400);
    let want: Vec<f64> = brute_force_many(&brdf, &env, &pairs).iter().map(|v| lum(v)).collect();
    let peak = want.iter().fold(0.0f64, |a, b| a.max(*b));
    let (mut map_mean, mut map_max, mut exact_mean, mut exact_max) = (0.0, 0.0f64, 0.0, 0.0f64);
    let mut o = [0.0; 3];
    for ((n, v), w) in pairs.iter().zip(&want) {
        m.shade_into(*n, *v, &mut o);
        let e = lum(&exact_shade(&light, &co, brdf.frame(), c.lmax, c.view_lmax, *n, *v).unwrap()).max(0.0);
        let (dm, de) = ((lum(&o) - w).abs(), (e - w).abs());
        map_mean += dm / w.max(RELATIVE_FLOOR * peak);
        exact_mean += de / w.max(RELATIVE_FLOOR * peak);
        map_max = map_max.max(dm);
        exact_max = exact_max.max(de);
    }
    let k = pairs.len() as f64;
    eprintln!("{}: P_L {} P_B {} grid {}: map mean {:.4} max {:.4}; exact series mean {:.4} max {:.4}", brdf.canonical(), c.lmax, c.view_lmax, c.size, map_mean / k, map_max / peak, exact_mean / k, exact_max / peak);
    // The grid may add MISS_GRID_FRACTION of the truncation's largest error, by design (here
    // 3.5 % of the peak against the exact series' 3.1 %), and nothing measurable to the mean.
    assert!(map_mean <= 1.05 * exact_mean, "the grid adds to the mean: {} against {}", map_mean / k, exact_mean / k);
    assert!(map_max <= (1.0 + MISS_GRID_FRACTION) * exact_max, "the grid adds to the largest error: {} against {} of the peak", map_max / peak, exact_max / peak);
}
