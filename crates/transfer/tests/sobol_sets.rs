//! The Owen-scrambled Sobol direction set (`Sampler::Sobol`, the default) against closed forms.
//!
//! On a convex mesh (an icosphere seen from outside) nothing is shadowed, so the shadowed
//! transfer equals the unshadowed one, which the bake computes exactly from the clamped-cosine
//! zonal factors (`(Â_l/π) y_lm(N)`, no rays). Here the integrand is smooth over the hemisphere
//! and the scrambled (0, m, 2)-net beats the jittered grid by more than on the bunnies (measured at
//! 256 rays: relative RMS error 1.1e-2 against 4.0e-2; bounds 0.5× and 2e-2).
mod common;
use shlight_geometry::{shapes, Backend};
use shlight_transfer::progress::Silent;
use shlight_transfer::{bake, BakeOptions, Mode, Sampler};

fn relative_rms(a: &[f32], reference: &[f32]) -> f64 {
    let num: f64 = a.iter().zip(reference).map(|(x, r)| (*x as f64 - *r as f64).powi(2)).sum();
    let den: f64 = reference.iter().map(|r| (*r as f64).powi(2)).sum();
    (num / den).sqrt()
}

#[test]
fn sobol_sets_converge_to_the_unshadowed_closed_form_faster_than_stratified() {
    let sphere = shapes::icosphere([0.2, -0.1, 0.3], 1.0, 3);
    let tracer = sphere.tracer(Backend::default()).unwrap();
    let exact = bake(&sphere, tracer.as_ref(), &BakeOptions { mode: Mode::Unshadowed, ..Default::default() }, &Silent).unwrap();
    let shadowed = |sampler: Sampler| {
        let o = BakeOptions { mode: Mode::Shadowed, samples: 256, sampler, ..Default::default() };
        let r = bake(&sphere, tracer.as_ref(), &o, &Silent).unwrap();
        assert_eq!(r.stats.blocked_fraction, 0.0, "a convex mesh shadows nothing");
        r.prt
    };
    let (sobol, strat) = (shadowed(Sampler::Sobol), shadowed(Sampler::Stratified));
    assert_eq!(sobol.header.sampler, 2);
    assert_eq!(strat.header.sampler, 0);
    let (es, et) = (relative_rms(&sobol.diffuse, &exact.prt.diffuse), relative_rms(&strat.diffuse, &exact.prt.diffuse));
    println!("256 rays per vertex, relative RMS error against the closed form: Sobol {es:.3e}, stratified {et:.3e}");
    assert!(es < 0.5 * et, "Sobol {es:.3e} is not well below stratified {et:.3e}");
    assert!(es < 2e-2, "Sobol error {es:.3e}");
}

#[test]
fn the_default_is_sobol_and_deterministic() {
    assert!(matches!(BakeOptions::default().sampler, Sampler::Sobol));
    let sphere = shapes::icosphere([0.0; 3], 1.0, 2);
    let tracer = sphere.tracer(Backend::default()).unwrap();
    let o = BakeOptions { mode: Mode::Shadowed, samples: 64, ..Default::default() };
    let a = bake(&sphere, tracer.as_ref(), &o, &Silent).unwrap().prt.to_bytes().unwrap();
    let b = bake(&sphere, tracer.as_ref(), &o, &Silent).unwrap().prt.to_bytes().unwrap();
    assert_eq!(a, b);
    let c = bake(&sphere, tracer.as_ref(), &BakeOptions { seed: 2, ..o }, &Silent).unwrap().prt.to_bytes().unwrap();
    assert_ne!(a, c, "the seed must change the scramble");
}
