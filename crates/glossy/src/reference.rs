//! Brute force in the angular domain: the exit radiance as the sum over the environment's
//! texels of `L(ω_t) ρ̂(N, V, ω_t) Δω_t`, with nothing truncated and the BRDF evaluated directly
//! ([`Brdf::kernel`]); and the same coefficient maps as [`crate::shrm::build`] computed that way
//! (angular prefiltering), for comparison and timing.
use crate::brdf::{local_normal_view, Brdf};
use crate::brdf_sh::MAX_VIEW_LMAX;
use crate::error::GlossyError;
use crate::shrm::{frame_at, Shrm};
use rayon::prelude::*;
use shlight_maps::brute_force::MapTexels;
use shlight_maps::EnvMap;
use shlight_sh::quadrature::{gauss_legendre, SphereQuadrature};
use shlight_sh::{eval_basis, num_coeffs, ShCoeffs};
use std::f64::consts::PI;

/// An environment as weighted directions with RGB radiance.
#[derive(Clone, Debug, Default)]
pub struct Environment {
    pub dirs: Vec<[f64; 3]>,
    /// Solid angles (sum 4π for a full map).
    pub weights: Vec<f64>,
    pub radiance: Vec<[f64; 3]>,
}

impl Environment {
    /// Every in-domain texel of a map, with its exact solid angle (black texels are dropped).
    pub fn from_envmap(map: &EnvMap) -> Environment {
        let t = MapTexels::of(map);
        let rgb = t.radiance(map);
        let mut e = Environment::default();
        for (k, (d, w)) in t.dirs.iter().zip(&t.solid_angles).enumerate() {
            let c = [rgb[3 * k] as f64, rgb[3 * k + 1] as f64, rgb[3 * k + 2] as f64];
            if c == [0.0; 3] {
                continue;
            }
            e.dirs.push(*d);
            e.weights.push(*w);
            e.radiance.push(c);
        }
        e
    }

    /// A band-limited environment given by SH coefficients (1 or 3 channels), sampled at the
    /// nodes of a Gauss–Legendre × uniform rule with `n_theta × 2 n_theta` nodes.
    pub fn from_coeffs(c: &ShCoeffs, n_theta: usize) -> Result<Environment, GlossyError> {
        let q = SphereQuadrature::product(n_theta, 2 * n_theta);
        let ch = c.channels();
        let mut v = vec![0.0; q.len() * ch];
        c.eval_batch(&q.dirs, &mut v)?;
        let radiance = v.chunks_exact(ch).map(|r| if ch == 1 { [r[0]; 3] } else { [r[0], r[1], r[2]] }).collect();
        Ok(Environment { dirs: q.dirs, weights: q.weights, radiance })
    }

    pub fn len(&self) -> usize {
        self.dirs.len()
    }
    pub fn is_empty(&self) -> bool {
        self.dirs.is_empty()
    }
}

/// `Σ_t L_t ρ̂(n, v, ω_t) Δω_t`: the exit radiance toward `v` at normal `n`, nothing truncated.
pub fn brute_force(brdf: &Brdf, env: &Environment, n: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    let mut acc = [0.0; 3];
    for ((d, w), l) in env.dirs.iter().zip(&env.weights).zip(&env.radiance) {
        let k = brdf.kernel(n, v, *d);
        for c in 0..3 {
            acc[c] += w * k[c] * l[c];
        }
    }
    acc
}

/// [`brute_force`] for many `(normal, view)` pairs, in parallel.
pub fn brute_force_many(brdf: &Brdf, env: &Environment, pairs: &[([f64; 3], [f64; 3])]) -> Vec<[f64; 3]> {
    pairs.par_iter().map(|(n, v)| brute_force(brdf, env, *n, *v)).collect()
}

/// The `(normal, view)` pairs the accuracy measurements use (`examples/shrm_accuracy.rs`,
/// `examples/shrm_view_convergence.rs`, docs/glossy.md "Default accuracy"): the reflection
/// directions R of a Fibonacci spiral of `k` points (uniform in solid angle); N = V = R for a
/// view-independent lobe, else a view V uniform over the sphere in R's frame (μ_o = R·V uniform
/// in (−1, 1), the pixel measure of a sphere image, seed 14) and N = (R + V)/|R + V|.
pub fn measurement_pairs(brdf: &Brdf, k: usize) -> Vec<([f64; 3], [f64; 3])> {
    let mut rng = shlight_sh::rng::Rng::new(14);
    crate::brdf_sh::fibonacci_directions(k)
        .into_iter()
        .map(|r| {
            if brdf.view_independent() {
                return (r, r);
            }
            let (_, _, x, y) = crate::shrm::axis_frame(r);
            let mu = 2.0 * rng.next_f64() - 1.0;
            let ph = 2.0 * PI * rng.next_f64();
            let s = (1.0 - mu * mu).max(0.0).sqrt();
            let (a, b) = (s * ph.cos(), s * ph.sin());
            let v = [a * x[0] + b * y[0] + mu * r[0], a * x[1] + b * y[1] + mu * r[1], a * x[2] + b * y[2] + mu * r[2]];
            let h = [r[0] + v[0], r[1] + v[1], r[2] + v[2]];
            let l = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            ([h[0] / l, h[1] / l, h[2] / l], v)
        })
        .collect()
}

/// The view nodes of the angular prefiltering: one node when the kernel does not depend on
/// the view; else Gauss–Legendre in μ_o (`P_B + 3 + extra` nodes; over [0, 1] in the normal
/// frame, whose kernel is even in μ_o, see [`reference_maps`]) × `2 (P_B + extra) + 3` uniform
/// azimuths (`extra` > 0 keeps view frequencies above P_B from aliasing onto the maps).
/// Returns `(ω_o, weight)`.
pub fn view_nodes(brdf: &Brdf, view_lmax: usize, extra: usize) -> Vec<([f64; 3], f64)> {
    if brdf.view_independent() {
        return vec![([0.0, 0.0, 1.0], 4.0 * PI)];
    }
    let (x, w) = gauss_legendre(view_lmax + 3 + extra);
    let nphi = 2 * (view_lmax + extra) + 3;
    let mut out = Vec::new();
    let normal = brdf.frame().even_view();
    for (xi, wi) in x.iter().zip(&w) {
        let (mu, wmu) = if normal { (0.5 * (xi + 1.0), 0.5 * wi) } else { (*xi, *wi) };
        let s = (1.0 - mu * mu).max(0.0).sqrt();
        for k in 0..nphi {
            let ph = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
            out.push(([s * ph.cos(), s * ph.sin(), mu], wmu * 2.0 * PI / nphi as f64));
        }
    }
    out
}

/// The coefficient maps by brute force: at every texel of an `(n+1) × 2n` grid, the exit
/// radiance for each view node is summed over every environment texel, then projected onto
/// `y_pq(ω_o)` with the view weights ([`view_nodes`] with `extra`). Same layout as
/// [`crate::shrm::build`]. Cost: texels × view nodes × environment texels kernel evaluations.
pub fn reference_maps(brdf: &Brdf, env: &Environment, view_lmax: usize, n: usize, extra: usize) -> Result<Shrm, GlossyError> {
    if view_lmax > MAX_VIEW_LMAX {
        return Err(GlossyError::Invalid(format!("the view degree P_B = {view_lmax} is out of range (at most {MAX_VIEW_LMAX})")));
    }
    if !(2..=4096).contains(&n) {
        return Err(GlossyError::Invalid(format!("the grid size {n} is out of range (2..=4096)")));
    }
    let (rows, cols) = (n + 1, 2 * n);
    let nq = num_coeffs(view_lmax);
    let views = view_nodes(brdf, view_lmax, extra);
    // Per view node: (N, V) in the local frame, w y_pq(ω_o), and the view factor.
    let local: Vec<([f64; 3], [f64; 3], Vec<f64>, [f64; 3])> = views
        .iter()
        .map(|(wo, w)| {
            let (nl, vl) = local_normal_view(brdf.frame(), *wo);
            let mut y = vec![0.0; nq];
            eval_basis(view_lmax, *wo, &mut y).expect("lmax checked");
            if brdf.frame().even_view() && !brdf.view_independent() {
                // The lower hemisphere mirrors the upper one: y(ω) + y(ω̄), ω̄ = (x, y, −z).
                let mut ym = vec![0.0; nq];
                eval_basis(view_lmax, [wo[0], wo[1], -wo[2]], &mut ym).expect("lmax checked");
                for (a, b) in y.iter_mut().zip(&ym) {
                    *a += b;
                }
            }
            // A map with the Fresnel view factor holds the projection of B / F(N·V) (as `build`).
            let g = brdf.view_fresnel().map_or([1.0; 3], |f0| crate::brdf::schlick(f0, nl[0] * vl[0] + nl[1] * vl[1] + nl[2] * vl[2]));
            (nl, vl, y.into_iter().map(|v| v * w).collect::<Vec<f64>>(), g)
        })
        .collect();
    let texels: Vec<(usize, usize)> = (0..rows).flat_map(|j| (0..cols).map(move |k| (j, k))).collect();
    let values: Vec<Vec<f32>> = texels
        .par_iter()
        .map(|&(j, k)| {
            let (d, x, y) = frame_at(PI * j as f64 / n as f64, 2.0 * PI * k as f64 / cols as f64);
            let mut acc = vec![0.0f64; nq * 3];
            let mut b = vec![[0.0f64; 3]; local.len()];
            for ((w, l), dir) in env.weights.iter().zip(&env.radiance).zip(&env.dirs) {
                let wi = [
                    dir[0] * x[0] + dir[1] * x[1] + dir[2] * x[2],
                    dir[0] * y[0] + dir[1] * y[1] + dir[2] * y[2],
                    dir[0] * d[0] + dir[1] * d[1] + dir[2] * d[2],
                ];
                for ((nl, vl, _, _), bv) in local.iter().zip(b.iter_mut()) {
                    let kv = brdf.kernel(*nl, *vl, wi);
                    for c in 0..3 {
                        bv[c] += w * kv[c] * l[c];
                    }
                }
            }
            for ((_, _, yw, g), bv) in local.iter().zip(&b) {
                for i in 0..nq {
                    for c in 0..3 {
                        acc[i * 3 + c] += yw[i] * bv[c] / g[c];
                    }
                }
            }
            acc.into_iter().map(|v| v as f32).collect()
        })
        .collect();
    let data = values.concat();
    let mut mean = [0.0; 3];
    for (w, l) in env.weights.iter().zip(&env.radiance) {
        for c in 0..3 {
            mean[c] += w * l[c] / (4.0 * PI);
        }
    }
    Ok(Shrm {
        brdf: brdf.canonical().to_string(),
        frame: brdf.frame(),
        lmax: 0,
        view_lmax,
        rows,
        cols,
        channels: 3,
        mean_radiance: mean.to_vec(),
        estimated_error: None,
        source: "brute-force angular prefiltering".into(),
        view_fresnel: brdf.view_fresnel(),
        data,
    })
}
