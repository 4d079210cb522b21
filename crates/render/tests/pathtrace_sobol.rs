//! The path tracer's low-discrepancy sampling (issue 17, part 3): unbiased, and its error falls
//! faster than Monte Carlo's `spp^{-1/2}` on a smooth integrand (measured: slope −1.30 for cosine
//! sampling, −0.95 for MIS, whose tabulated light density is piecewise constant; bounds −0.8 and
//! −0.7). This checks the primary vertex's continuation and light pairs (the earlier sampler
//! stratified the first direction too); the gain at later vertices has no closed form here and is
//! measured by `bench/pathtrace_vs_mitsuba.py` (BENCHMARKS.md).
//!
//! Scene with a closed form: a flat-shaded icosphere (convex, every shading normal its triangle's
//! normal, so nothing above a triangle's plane is blocked) under the linear light
//! `L(ω) = a + b·ω`, direct light only. By `∫ max(n·ω, 0) dω = π` and
//! `∫ ω max(n·ω, 0) dω = (2π/3) n`, the irradiance is `E(n) = π a + (2π/3) b·n` and the exit
//! radiance `ρ E / π = ρ (a + (2/3) b·n)` at every pixel.
use shlight_geometry::{shapes, Backend, Mesh};
use shlight_render::environment::Environment;
use shlight_render::mesh::{trace_primary, Scene, VertexAlbedo};
use shlight_render::pathtrace::{path_trace, PathOptions, Sampling};
use shlight_render::perspective::PerspectiveCamera;
use shlight_sh::ShCoeffs;

const A: f64 = 1.0;
const B: [f64; 3] = [0.3, 0.8, -0.2];
const ALBEDO: f32 = 0.6;

/// `mesh` with no vertex shared between triangles (flat shading).
fn unshared(mesh: &Mesh) -> Mesh {
    let pos: Vec<[f32; 3]> = mesh.triangles.iter().flat_map(|t| t.map(|i| mesh.positions[i as usize])).collect();
    let tris: Vec<[u32; 3]> = (0..mesh.triangles.len() as u32).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect();
    Mesh::from_triangles(pos, tris).unwrap()
}

/// `a + b·ω` as SH (grey in RGB): `c_0 = a / y_0` with `y_0 = 1/(2√π)`, and `b_k ω_k = c y_1^m`
/// with `y_1^m = √(3/4π) ω_k` (m = −1, 0, 1 for k = y, z, x).
fn linear_light() -> Environment {
    let y0 = 0.5 / std::f64::consts::PI.sqrt();
    let y1 = (3.0 / (4.0 * std::f64::consts::PI)).sqrt();
    let mut c = ShCoeffs::zeros(1, 3).unwrap();
    for (i, v) in [(0, A / y0), (1, B[1] / y1), (2, B[2] / y1), (3, B[0] / y1)] {
        c.coeff_mut(i).copy_from_slice(&[v; 3]);
    }
    Environment::Sh(c)
}

#[test]
fn direct_light_is_unbiased_and_converges_faster_than_monte_carlo() {
    let s = Scene::new(unshared(&shapes::icosphere([0.0; 3], 1.0, 2)), Backend::Obvhs).unwrap();
    let cam = PerspectiveCamera::framing(&s.mesh.bounds(), 20, 20).unwrap();
    let hb = trace_primary(&s, &cam);
    let env = linear_light();
    // The closed form at every shaded pixel.
    let exact: Vec<(usize, f64)> = hb
        .hits
        .iter()
        .enumerate()
        .filter_map(|(k, h)| h.map(|h| (k, ALBEDO as f64 * (A + 2.0 / 3.0 * (0..3).map(|c| B[c] * h.normal[c] as f64).sum::<f64>()))))
        .collect();
    assert!(exact.len() > 150);
    let seeds = [1u64, 2, 3];
    let spps = [4usize, 16, 64, 256];
    for (sampling, max_slope) in [(Sampling::Cosine, -0.8), (Sampling::Mis, -0.7)] {
        let mut rms = Vec::new();
        let mut bias_at_most = 0.0;
        for &spp in &spps {
            let (mut sq, mut sum, mut n) = (0.0, 0.0, 0.0);
            for &seed in &seeds {
                let o = PathOptions { spp, bounces: 0, seed, sampling };
                let (img, _) = path_trace(&s, &hb, &env, &VertexAlbedo::Constant([ALBEDO; 3]), &o, &|_, _| {}).unwrap();
                for &(k, e) in &exact {
                    // Grey light and albedo: the three channels are the same estimate.
                    let r = (img.get(k % 20, k / 20)[1] as f64 - e) / e;
                    sq += r * r;
                    sum += r;
                    n += 1.0;
                }
            }
            rms.push((sq / n).sqrt());
            bias_at_most = (sum / n).abs();
        }
        // Slope of log(rms) against log(spp) (least squares): Monte Carlo's is −1/2.
        let xs: Vec<f64> = spps.iter().map(|&s| (s as f64).ln()).collect();
        let ys: Vec<f64> = rms.iter().map(|r| r.ln()).collect();
        let (mx, my) = (xs.iter().sum::<f64>() / 4.0, ys.iter().sum::<f64>() / 4.0);
        let slope = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum::<f64>() / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>();
        assert!(slope < max_slope, "{sampling:?}: error slope {slope}, rms {rms:?}");
        // Unbiased: the mean relative error at 256 spp over ~500 pixels is far below the rms.
        assert!(bias_at_most < 0.2 * rms[3], "{sampling:?}: mean relative error {bias_at_most} vs rms {}", rms[3]);
    }
}
