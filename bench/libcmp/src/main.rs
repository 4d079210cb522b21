//! Side by side (issue 16): the FFT shlight carried until commit 659a59a (glossy/src/fft.rs) vs
//! rustfft, and shlight's symmetric eigen-solver
//! (transfer/src/eigen.rs) vs nalgebra's SymmetricEigen and faer's self_adjoint_eigen, and the
//! figure labels' bitmap font vs ab_glyph (font.rs).
mod font;
#[allow(dead_code)]
mod ours_fft;
#[allow(dead_code)]
mod ours_eigen;
use std::time::Instant;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13; self.0 ^= self.0 >> 7; self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

fn time<F: FnMut()>(mut f: F, min_s: f64) -> f64 {
    f();
    let mut reps = 1usize;
    loop {
        let t = Instant::now();
        for _ in 0..reps { f(); }
        let dt = t.elapsed().as_secs_f64();
        if dt > min_s { return dt / reps as f64; }
        reps *= 2;
    }
}

fn dft(x: &[(f64, f64)]) -> Vec<(f64, f64)> {
    // Exact-ish reference: direct sum in f64 with angle reduced mod n (inverse sign, as shrm uses).
    let n = x.len();
    (0..n).map(|k| {
        let (mut re, mut im) = (0.0, 0.0);
        for (j, v) in x.iter().enumerate() {
            let a = 2.0 * std::f64::consts::PI * ((k * j) % n) as f64 / n as f64;
            let (s, c) = a.sin_cos();
            re += v.0 * c - v.1 * s; im += v.0 * s + v.1 * c;
        }
        (re, im)
    }).collect()
}

fn main() {
    let mut rng = Rng(0x9E3779B97F4A7C15);
    println!("FFT (inverse, complex f64): time per transform, max abs error vs direct DFT / max |X|");
    println!("{:>6} {:>12} {:>12} {:>8} {:>10} {:>10}", "n", "ours_ns", "rustfft_ns", "ratio", "ours_err", "rust_err");
    for &n in &[16usize, 64, 128, 200, 256, 500, 512, 1000, 1024, 2048] {
        let x: Vec<(f64, f64)> = (0..n).map(|_| (rng.next(), rng.next())).collect();
        let reference = dft(&x);
        let peak = reference.iter().map(|v| v.0.hypot(v.1)).fold(0.0, f64::max);
        let ours = ours_fft::Fft::new(n, true);
        let mut buf = x.clone();
        ours.run(&mut buf);
        let err_o = buf.iter().zip(&reference).map(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1)).fold(0.0, f64::max) / peak;
        let mut planner = rustfft::FftPlanner::<f64>::new();
        let plan = planner.plan_fft_inverse(n);
        let mut cbuf: Vec<rustfft::num_complex::Complex<f64>> = x.iter().map(|v| rustfft::num_complex::Complex::new(v.0, v.1)).collect();
        let mut scratch = vec![rustfft::num_complex::Complex::new(0.0, 0.0); plan.get_inplace_scratch_len()];
        plan.process_with_scratch(&mut cbuf, &mut scratch);
        let err_r = cbuf.iter().zip(&reference).map(|(a, b)| (a.re - b.0).hypot(a.im - b.1)).fold(0.0, f64::max) / peak;
        let t_o = time(|| { buf.copy_from_slice(&x); ours.run(&mut buf); }, 0.2);
        let t_r = time(|| { for (c, v) in cbuf.iter_mut().zip(&x) { *c = rustfft::num_complex::Complex::new(v.0, v.1); } plan.process_with_scratch(&mut cbuf, &mut scratch); }, 0.2);
        println!("{:>6} {:>12.0} {:>12.0} {:>8.2} {:>10.1e} {:>10.1e}", n, t_o * 1e9, t_r * 1e9, t_o / t_r, err_o, err_r);
    }

    println!("\nSymmetric eigen (all pairs): time, residual max|A v - λ v| / max|λ|, orthogonality max|VᵀV - I|");
    println!("{:>5} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}", "n", "ours_ms", "nalg_ms", "faer_ms", "ours_res", "nalg_res", "faer_res", "ours_orth", "nalg_orth", "faer_orth");
    for &n in &[9usize, 16, 25, 49, 81, 128, 256, 625] {
        // A Gram matrix like CPCA's: B Bᵀ of random rows, with a decaying spectrum.
        let k = n * 2;
        let b: Vec<f64> = (0..n * k).map(|i| rng.next() * (1.0 / (1.0 + (i / k) as f64))).collect();
        let mut a = vec![0.0; n * n];
        for i in 0..n { for j in 0..=i {
            let v: f64 = (0..k).map(|t| b[i * k + t] * b[j * k + t]).sum();
            a[i * n + j] = v; a[j * n + i] = v;
        } }
        let check = |vals: &[f64], vecs_row: &dyn Fn(usize, usize) -> f64| -> (f64, f64) {
            let lmax = vals.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let mut res: f64 = 0.0; let mut orth: f64 = 0.0;
            for e in 0..n {
                for i in 0..n {
                    let av: f64 = (0..n).map(|j| a[i * n + j] * vecs_row(e, j)).sum();
                    res = res.max((av - vals[e] * vecs_row(e, i)).abs() / lmax);
                }
                for f in 0..=e {
                    let d: f64 = (0..n).map(|j| vecs_row(e, j) * vecs_row(f, j)).sum();
                    orth = orth.max((d - if e == f { 1.0 } else { 0.0 }).abs());
                }
            }
            (res, orth)
        };
        let (ov, oe) = ours_eigen::symmetric_eigen(&a, n);
        let (or_, oo) = check(&ov, &|e, j| oe[e * n + j]);
        let m = nalgebra::DMatrix::from_row_slice(n, n, &a);
        let se = m.clone().symmetric_eigen();
        let nv: Vec<f64> = se.eigenvalues.iter().copied().collect();
        let (nr, no) = check(&nv, &|e, j| se.eigenvectors[(j, e)]);
        let fm = faer::Mat::<f64>::from_fn(n, n, |i, j| a[i * n + j]);
        let fe = fm.self_adjoint_eigen(faer::Side::Lower).unwrap();
        let fv: Vec<f64> = (0..n).map(|i| fe.S()[i]).collect();
        let fu = fe.U();
        let (fr, fo) = check(&fv, &|e, j| fu[(j, e)]);
        let min = if n > 128 { 0.5 } else { 0.2 };
        let t_o = time(|| { std::hint::black_box(ours_eigen::symmetric_eigen(&a, n)); }, min);
        let t_n = time(|| { std::hint::black_box(m.clone().symmetric_eigen()); }, min);
        let t_f = time(|| { std::hint::black_box(fm.self_adjoint_eigen(faer::Side::Lower).unwrap()); }, min);
        println!("{:>5} {:>10.3} {:>10.3} {:>10.3} {:>9.1e} {:>9.1e} {:>9.1e} {:>9.1e} {:>9.1e} {:>9.1e}", n, t_o * 1e3, t_n * 1e3, t_f * 1e3, or_, nr, fr, oo, no, fo);
    }
    font::run(&|f, s| time(f, s));
}
