//! The complex FFT of the reflection maps' azimuthal synthesis, planned by `rustfft`.
//!
//! Until issue 16 this was a hand-written radix-2 + Bluestein transform. Measured side by side
//! (inverse complex f64, one thread, n = 16…2048 incl. the non-powers 200, 500, 1000): `rustfft`
//! is 3.5–28× faster at the same accuracy (max error vs a direct DFT 3e-16…3e-15 relative to the
//! peak, both), so the crate does it; this module only keeps the `(re, im)`-tuple interface the
//! map builder uses. Reproduce: BENCHMARKS.md, "Libraries against hand-written code".
use rustfft::num_complex::Complex;
use std::sync::Arc;

/// A complex number `(re, im)`.
pub type C64 = (f64, f64);

/// A planned transform of one length: `X_k = Σ_n x_n e^{sign·2πi kn/N}` (no 1/N scaling).
#[derive(Clone)]
pub struct Fft {
    n: usize,
    plan: Arc<dyn rustfft::Fft<f64>>,
}

impl std::fmt::Debug for Fft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fft").field("n", &self.n).field("inverse", &(self.plan.fft_direction() == rustfft::FftDirection::Inverse)).finish()
    }
}

impl Fft {
    /// Plan a transform of length `n ≥ 1`; `inverse` picks the sign +1.
    pub fn new(n: usize, inverse: bool) -> Fft {
        assert!(n >= 1, "an FFT needs at least one point");
        let mut planner = rustfft::FftPlanner::<f64>::new();
        let plan = if inverse { planner.plan_fft_inverse(n) } else { planner.plan_fft_forward(n) };
        Fft { n, plan }
    }

    pub fn len(&self) -> usize {
        self.n
    }
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Transform `data` (length `n`) in place.
    pub fn run(&self, data: &mut [C64]) {
        assert_eq!(data.len(), self.n, "FFT length mismatch");
        let mut buf: Vec<Complex<f64>> = data.iter().map(|&(re, im)| Complex::new(re, im)).collect();
        self.plan.process(&mut buf);
        for (d, c) in data.iter_mut().zip(&buf) {
            *d = (c.re, c.im);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The direct sum, angles reduced mod n (an independent reference).
    fn naive(x: &[C64], sign: f64) -> Vec<C64> {
        let n = x.len();
        (0..n)
            .map(|k| {
                let mut s = (0.0, 0.0);
                for (j, v) in x.iter().enumerate() {
                    let (si, co) = (sign * 2.0 * PI * ((k * j) % n) as f64 / n as f64).sin_cos();
                    s = (s.0 + v.0 * co - v.1 * si, s.1 + v.0 * si + v.1 * co);
                }
                s
            })
            .collect()
    }

    #[test]
    fn matches_the_naive_dft_for_every_length() {
        for n in [1usize, 2, 3, 5, 8, 12, 17, 64, 90, 100] {
            let x: Vec<C64> = (0..n).map(|k| ((k as f64 * 0.37).sin(), (k as f64 * 1.3).cos() - 0.2)).collect();
            for inverse in [false, true] {
                let mut y = x.clone();
                Fft::new(n, inverse).run(&mut y);
                let want = naive(&x, if inverse { 1.0 } else { -1.0 });
                for (a, b) in y.iter().zip(&want) {
                    assert!((a.0 - b.0).abs() < 1e-10 && (a.1 - b.1).abs() < 1e-10, "n {n} inverse {inverse}: {a:?} vs {b:?}");
                }
            }
        }
    }
}
