//! The per-coefficient factors every exporter is built from: sign conventions, frame changes,
//! normalization constants and the clamped-cosine factors. Each is a pure function of the flat
//! index `i = l(l+1)+m` (see `docs/formats.md`, "Engine exports", for where each target uses which).
use shlight_sh::sh_lm;
use std::f64::consts::PI;

/// `(−1)^|m|`: the factor between a coefficient in our basis (no Condon–Shortley phase) and the
/// same function's coefficient in the basis *with* the phase (DirectXMath, Sloan, Babylon.js).
/// Its own inverse. For `lmax ≤ 2` it flips indices 1, 3, 5 and 7.
pub fn condon_shortley_sign(i: usize) -> f64 {
    let (_, m) = sh_lm(i);
    if m.unsigned_abs() % 2 == 1 {
        -1.0
    } else {
        1.0
    }
}

/// `(−1)^(l+m)`: `y_lm(x, y, −z) = (−1)^(l+m) y_lm(x, y, z)` (θ → π−θ, and
/// `P_l^m(−t) = (−1)^(l+m) P_l^m(t)`). So the coefficients of `g(d) = f(x, y, −z)`, the same
/// lighting seen in a frame whose z axis is flipped (ours → Unity's left-handed frame), are
/// `(−1)^(l+m) c_lm`. Its own inverse. For `lmax ≤ 2` it flips indices 2, 5 and 7.
pub fn reflect_z_sign(i: usize) -> f64 {
    let (l, m) = sh_lm(i);
    if (l as i64 + m as i64).rem_euclid(2) == 1 {
        -1.0
    } else {
        1.0
    }
}

/// `(−1)^m` for m > 0 and `(−1)^(|m|+1)` for m < 0 (1 for m = 0): `y_lm(−x, y, z) = sign ·
/// y_lm(x, y, z)` (φ → π − φ: `cos mφ → (−1)^m cos mφ`, `sin |m|φ → (−1)^(|m|+1) sin |m|φ`). So
/// the coefficients of `g(d) = f(−x, y, z)`, the lighting seen in a frame whose x axis is flipped
/// (ours → Unity's as UnityGLTF and VGltf import glTF), are `sign · c_lm`: the functions odd in x.
/// Its own inverse. For `lmax ≤ 2` it flips indices 3 (x), 4 (xy) and 7 (xz).
pub fn reflect_x_sign(i: usize) -> f64 {
    let (_, m) = sh_lm(i);
    let odd = if m >= 0 { m % 2 == 1 } else { (-m) % 2 == 0 };
    if odd {
        -1.0
    } else {
        1.0
    }
}

/// `Â_l` of the clamped cosine (`π, 2π/3, π/4, 0, −π/24`, …) for the band of flat index `i`:
/// irradiance coefficients are `E_i = Â_l L_i`.
pub fn ahat(i: usize) -> f64 {
    let (l, _) = sh_lm(i);
    shlight_sh::zonal::clamped_cosine_factors(l)[l]
}

/// The constant in front of the polynomial of each of the first nine basis functions, when the
/// polynomials are written as three.js, Unity and Sloan do: `1, y, z, x, xy, yz, (3z²−1), xz,
/// (x²−y²)`. So `y_i(d) = POLY_CONST[i] · poly_i(d)` exactly.
pub const POLY_CONST: [f64; 9] = [
    0.282_094_791_773_878_14, // 1/(2√π)
    0.488_602_511_902_919_9,  // √3/(2√π)
    0.488_602_511_902_919_9,
    0.488_602_511_902_919_9,
    1.092_548_430_592_079,    // √15/(2√π)
    1.092_548_430_592_079,
    0.315_391_565_252_520_05, // √5/(4√π)
    1.092_548_430_592_079,
    0.546_274_215_296_039_5,  // √15/(4√π)
];

/// `poly_i(d)` for the first nine functions (the polynomial parts above).
pub fn poly9(d: [f64; 3]) -> [f64; 9] {
    let [x, y, z] = d;
    [1.0, y, z, x, x * y, y * z, 3.0 * z * z - 1.0, x * z, x * x - y * y]
}

/// `1/π`.
pub const INV_PI: f64 = 1.0 / PI;

#[cfg(test)]
mod tests {
    use super::*;
    use shlight_sh::eval_basis;

    #[test]
    fn poly_constants_match_the_basis() {
        let sq = |v: f64| v.sqrt();
        let want = [
            1.0 / (2.0 * sq(PI)),
            sq(3.0) / (2.0 * sq(PI)),
            sq(3.0) / (2.0 * sq(PI)),
            sq(3.0) / (2.0 * sq(PI)),
            sq(15.0) / (2.0 * sq(PI)),
            sq(15.0) / (2.0 * sq(PI)),
            sq(5.0) / (4.0 * sq(PI)),
            sq(15.0) / (2.0 * sq(PI)),
            sq(15.0) / (4.0 * sq(PI)),
        ];
        for i in 0..9 {
            assert!((POLY_CONST[i] - want[i]).abs() < 1e-15, "i {i}");
        }
        let d = [0.48, -0.6, 0.64];
        let mut y = [0.0; 9];
        eval_basis(2, d, &mut y).unwrap();
        let p = poly9(d);
        for i in 0..9 {
            assert!((POLY_CONST[i] * p[i] - y[i]).abs() < 1e-14, "i {i}");
        }
    }

    #[test]
    fn reflection_sign_matches_the_basis() {
        // y_i(x, y, -z) = s_i y_i(x, y, z) for every index up to l = 8.
        let lmax = 8;
        let n = (lmax + 1) * (lmax + 1);
        let d = [0.3, -0.5, 0.812_403_840_463_596];
        let mut a = vec![0.0; n];
        let mut b = vec![0.0; n];
        eval_basis(lmax, d, &mut a).unwrap();
        eval_basis(lmax, [d[0], d[1], -d[2]], &mut b).unwrap();
        for i in 0..n {
            assert!((b[i] - reflect_z_sign(i) * a[i]).abs() < 1e-13, "i {i}");
        }
        let mut c = vec![0.0; n];
        eval_basis(lmax, [-d[0], d[1], d[2]], &mut c).unwrap();
        for i in 0..n {
            assert!((c[i] - reflect_x_sign(i) * a[i]).abs() < 1e-13, "x flip, i {i}");
        }
        let x_flipped: Vec<usize> = (0..9).filter(|&i| reflect_x_sign(i) < 0.0).collect();
        assert_eq!(x_flipped, vec![3, 4, 7]);
        let flipped: Vec<usize> = (0..9).filter(|&i| reflect_z_sign(i) < 0.0).collect();
        assert_eq!(flipped, vec![2, 5, 7]);
        let cs: Vec<usize> = (0..9).filter(|&i| condon_shortley_sign(i) < 0.0).collect();
        assert_eq!(cs, vec![1, 3, 5, 7]);
    }

    #[test]
    fn ahat_values() {
        let want = [PI, 2.0 * PI / 3.0, 2.0 * PI / 3.0, 2.0 * PI / 3.0, PI / 4.0];
        for (i, w) in want.iter().enumerate() {
            assert!((ahat(i) - w).abs() < 1e-15);
        }
        assert_eq!(ahat(9), 0.0);
        assert!((ahat(16) + PI / 24.0).abs() < 1e-15);
    }
}
