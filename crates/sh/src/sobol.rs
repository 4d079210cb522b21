//! Owen-scrambled Sobol points for low-discrepancy Monte Carlo (Burley 2020).
//!
//! Reference: Brent Burley, "Practical Hash-based Owen Scrambling", Journal of Computer Graphics
//! Techniques 9(4), 2020. The permutation hash is Nathan Vegdahl's improvement of Burley's
//! Laine–Karras-style hash ("Building a Better LK Hash", 2021): same structure, better avalanche.
//! Direction numbers: Joe & Kuo, "Constructing Sobol sequences with better two-dimensional
//! projections", SIAM J. Sci. Comput. 30, 2008 (file `new-joe-kuo-6.21201`), first
//! [`SOBOL_DIMS`] dimensions.
//!
//! ## What is provided
//! * [`sobol_u32`]: the plain (unscrambled) Sobol sequence in *binary* index order (point `i` is
//!   the XOR of the direction vectors of the set bits of `i`; SciPy's `qmc.Sobol` lists the same
//!   points in Gray-code order, point `n` of SciPy = `sobol_u32(n ^ (n >> 1), d)`).
//! * [`owen_scramble`]: a nested uniform (Owen) scramble of a 32-bit fraction by a hash: output bit
//!   `b` (counted from the most significant) is input bit `b` flipped by a function of the seed and
//!   the bits *above* it only, so every elementary interval maps onto an elementary interval of the
//!   same size and nets stay nets.
//! * [`sobol_owen`] / [`sobol_owen_2d`] (and `_f32` variants): Burley's *padded* sampler. Dimension
//!   `d` belongs to pair `p = d / 2`; every pair is Sobol dimensions (0, 1) — a (0, 2)-sequence, so
//!   every prefix of length 2^k of a pair is a (0, k, 2)-net — with its own index shuffle (an Owen
//!   scramble of the index bits, which permutes aligned blocks of 2^k indices among themselves and so
//!   keeps each block's net) and its own per-component value scramble. Different pairs are
//!   decorrelated by their independent shuffles, like padded stratified samples: any number of
//!   dimensions, each 2-D pair as good as the best 2-D Sobol projection.
//!
//! ## Use in a renderer
//! `index` = sample number within the pixel (0, 1, 2, …), `seed` = a per-pixel value (e.g. a hash
//! of the pixel index and the user seed), `dim` = a fixed slot per decision (pixel jitter = pair 0,
//! bounce 0 BSDF direction = pair 1, …). All functions are pure and deterministic.

/// Number of Sobol dimensions with Joe–Kuo direction numbers available to [`sobol_u32`].
pub const SOBOL_DIMS: u32 = 8;

/// Bits of every direction vector (and of every point); indices may use all 32 bits.
const BITS: usize = 32;

/// Joe–Kuo (degree s, polynomial coefficients a, initial m_1 … m_s) for dimensions 1 … 7
/// (`new-joe-kuo-6.21201`, lines d = 2 … 8). Dimension 0 is the van der Corput sequence.
const JOE_KUO: [(u32, u32, [u32; 5]); 7] = [
    (1, 0, [1, 0, 0, 0, 0]),
    (2, 1, [1, 3, 0, 0, 0]),
    (3, 1, [1, 3, 1, 0, 0]),
    (3, 2, [1, 1, 1, 0, 0]),
    (4, 1, [1, 1, 3, 3, 0]),
    (4, 4, [1, 3, 5, 13, 0]),
    (5, 2, [1, 1, 5, 5, 17]),
];

/// Direction vectors `v[d][k]` (k = 0 for the most significant bit), by the Bratley–Fox
/// recurrence: for k ≥ s, `v_k = v_{k-s} ⊕ (v_{k-s} >> s) ⊕ Σ_{j=1}^{s-1} a_j v_{k-j}` where
/// `a_j` is bit `s-1-j` of `a`; for k < s, `v_k = m_{k+1} << (31 - k)`.
const fn direction_vectors() -> [[u32; BITS]; SOBOL_DIMS as usize] {
    let mut v = [[0u32; BITS]; SOBOL_DIMS as usize];
    let mut k = 0;
    while k < BITS {
        v[0][k] = 1 << (31 - k);
        k += 1;
    }
    let mut d = 1;
    while d < SOBOL_DIMS as usize {
        let (s, a, m) = JOE_KUO[d - 1];
        let s = s as usize;
        let mut k = 0;
        while k < BITS {
            if k < s {
                v[d][k] = m[k] << (31 - k);
            } else {
                let mut x = v[d][k - s] ^ (v[d][k - s] >> s);
                let mut j = 1;
                while j < s {
                    if (a >> (s - 1 - j)) & 1 == 1 {
                        x ^= v[d][k - j];
                    }
                    j += 1;
                }
                v[d][k] = x;
            }
            k += 1;
        }
        d += 1;
    }
    v
}

/// Per dimension, per index byte `b` (0 = least significant) and byte value `v`: the XOR of the
/// direction vectors `8b + j` for the set bits `j` of `v`. A point is then four look-ups
/// (`x = T[0][i & 255] ⊕ T[1][(i >> 8) & 255] ⊕ …`) instead of a loop over 32 index bits.
const fn byte_tables() -> [[[u32; 256]; 4]; SOBOL_DIMS as usize] {
    let v = direction_vectors();
    let mut t = [[[0u32; 256]; 4]; SOBOL_DIMS as usize];
    let mut d = 0;
    while d < SOBOL_DIMS as usize {
        let mut b = 0;
        while b < 4 {
            let mut x = 0;
            while x < 256 {
                let mut acc = 0u32;
                let mut j = 0;
                while j < 8 {
                    if (x >> j) & 1 == 1 {
                        acc ^= v[d][8 * b + j];
                    }
                    j += 1;
                }
                t[d][b][x] = acc;
                x += 1;
            }
            b += 1;
        }
        d += 1;
    }
    t
}

static BYTE_TABLES: [[[u32; 256]; 4]; SOBOL_DIMS as usize] = byte_tables();

/// Point `index` of the plain Sobol sequence in dimension `dim`, as a 32-bit fraction
/// (value = result / 2^32), binary index order: the XOR of the direction vectors of the set bits
/// of `index` (bit k, least significant first, selects vector k).
///
/// # Panics
/// If `dim >= SOBOL_DIMS` (use [`sobol_owen`] for any number of dimensions).
#[inline]
pub fn sobol_u32(index: u32, dim: u32) -> u32 {
    assert!(dim < SOBOL_DIMS, "sobol_u32: dimension {dim} >= {SOBOL_DIMS}");
    if dim == 0 {
        // Direction vector k is 2^(31-k): the van der Corput radical inverse.
        return index.reverse_bits();
    }
    let t = &BYTE_TABLES[dim as usize];
    let i = index as usize;
    t[0][i & 255] ^ t[1][(i >> 8) & 255] ^ t[2][(i >> 16) & 255] ^ t[3][i >> 24]
}

/// A 32-bit integer hash with full avalanche (Chris Wellons' "lowbias32").
#[inline]
fn hash_u32(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^= x >> 16;
    x
}

/// An independent seed for slot `k` under `seed`.
#[inline]
fn derive_seed(seed: u32, k: u32) -> u32 {
    hash_u32(seed.wrapping_add(hash_u32(k.wrapping_add(0x9e37_79b9))))
}

/// Laine–Karras-style permutation (Vegdahl 2021): output bit b depends only on input bits ≤ b
/// (additions carry upward; multiplication by an even constant, or any constant, only moves
/// information upward), so applied to *bit-reversed* fractions it is a nested uniform scramble.
#[inline]
fn lk_permutation(mut x: u32, seed: u32) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(seed);
    x = x.wrapping_mul((seed >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x
}

/// Nested uniform (Owen) scramble of the 32-bit fraction `x` by `seed` (Burley 2020, §3):
/// bit-reverse, Laine–Karras permutation, bit-reverse. Also used on sample indices, where it is
/// Burley's "shuffle": it maps each aligned block of 2^k indices onto an aligned block of 2^k.
#[inline]
pub fn owen_scramble(x: u32, seed: u32) -> u32 {
    owen_scramble_hashed(x, hash_u32(seed))
}

/// [`owen_scramble`] with the seed already hashed.
#[inline]
fn owen_scramble_hashed(x: u32, hashed_seed: u32) -> u32 {
    lk_permutation(x.reverse_bits(), hashed_seed).reverse_bits()
}

/// One pair of the padded sampler under one seed, its three scrambles hashed once: for callers
/// that draw many samples of the same pair and seed (a renderer's pixel), so that a point costs
/// three scrambles and four table look-ups. `SobolPair::new(pair, seed).point(i)` is
/// [`sobol_owen_2d`]`(i, pair, seed)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SobolPair {
    /// Hashed seeds of the index shuffle and of the two components' value scrambles.
    shuffle: u32,
    x: u32,
    y: u32,
}

impl SobolPair {
    pub fn new(pair: u32, seed: u32) -> SobolPair {
        let base = pair.wrapping_mul(3);
        SobolPair {
            shuffle: hash_u32(derive_seed(seed, base)),
            x: hash_u32(derive_seed(seed, base.wrapping_add(1))),
            y: hash_u32(derive_seed(seed, base.wrapping_add(2))),
        }
    }

    /// Point `index` as 32-bit fractions.
    #[inline]
    pub fn point_u32(&self, index: u32) -> [u32; 2] {
        let shuffled = owen_scramble_hashed(index, self.shuffle);
        [owen_scramble_hashed(sobol_u32(shuffled, 0), self.x), owen_scramble_hashed(sobol_u32(shuffled, 1), self.y)]
    }

    /// Point `index` in [0, 1)², f64.
    #[inline]
    pub fn point(&self, index: u32) -> [f64; 2] {
        let [a, b] = self.point_u32(index);
        [a as f64 * INV_2_32, b as f64 * INV_2_32]
    }
}

/// Both components of pair `pair` (dimensions `2·pair` and `2·pair + 1`) of the padded
/// Owen-scrambled Sobol sampler, as 32-bit fractions.
#[inline]
pub fn sobol_owen_2d_u32(index: u32, pair: u32, seed: u32) -> [u32; 2] {
    SobolPair::new(pair, seed).point_u32(index)
}

/// 2^-32: a 32-bit fraction to [0, 1) in f64 exactly.
const INV_2_32: f64 = 1.0 / 4_294_967_296.0;
/// 2^-24: the top 24 bits of a fraction to [0, 1) in f32 exactly (never rounds up to 1).
const INV_2_24: f32 = 1.0 / 16_777_216.0;

/// Pair `pair` of sample `index` under `seed`, in [0, 1)², f64. See the module doc.
#[inline]
pub fn sobol_owen_2d(index: u32, pair: u32, seed: u32) -> [f64; 2] {
    let [a, b] = sobol_owen_2d_u32(index, pair, seed);
    [a as f64 * INV_2_32, b as f64 * INV_2_32]
}

/// Pair `pair` of sample `index` under `seed`, in [0, 1)², f32.
#[inline]
pub fn sobol_owen_2d_f32(index: u32, pair: u32, seed: u32) -> [f32; 2] {
    let [a, b] = sobol_owen_2d_u32(index, pair, seed);
    [(a >> 8) as f32 * INV_2_24, (b >> 8) as f32 * INV_2_24]
}

/// Dimension `dim` of sample `index` under `seed`, in [0, 1), f64: component `dim % 2` of pair
/// `dim / 2` (so `sobol_owen(i, 2p, s)` and `sobol_owen(i, 2p + 1, s)` are [`sobol_owen_2d`]).
#[inline]
pub fn sobol_owen(index: u32, dim: u32, seed: u32) -> f64 {
    sobol_owen_2d(index, dim / 2, seed)[(dim % 2) as usize]
}

/// [`sobol_owen`] in f32.
#[inline]
pub fn sobol_owen_f32(index: u32, dim: u32, seed: u32) -> f32 {
    sobol_owen_2d_f32(index, dim / 2, seed)[(dim % 2) as usize]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    /// SciPy 1.17 `qmc.Sobol(8, scramble=False).random(32) * 32` (Gray-code order), generated by
    /// `python -c "from scipy.stats import qmc; print((qmc.Sobol(8, scramble=False).random(32)*32).astype(int))"`.
    const SCIPY_SOBOL_32: [[u32; 8]; 32] = [
        [0, 0, 0, 0, 0, 0, 0, 0],
        [16, 16, 16, 16, 16, 16, 16, 16],
        [24, 8, 8, 8, 24, 24, 8, 24],
        [8, 24, 24, 24, 8, 8, 24, 8],
        [12, 12, 20, 28, 12, 4, 12, 28],
        [28, 28, 4, 12, 28, 20, 28, 12],
        [20, 4, 28, 20, 20, 28, 4, 4],
        [4, 20, 12, 4, 4, 12, 20, 20],
        [6, 10, 30, 14, 18, 10, 14, 30],
        [22, 26, 14, 30, 2, 26, 30, 14],
        [30, 2, 22, 6, 10, 18, 6, 6],
        [14, 18, 6, 22, 26, 2, 22, 22],
        [10, 6, 10, 18, 30, 14, 2, 2],
        [26, 22, 26, 2, 14, 30, 18, 18],
        [18, 14, 2, 26, 6, 22, 10, 26],
        [2, 30, 18, 10, 22, 6, 26, 10],
        [3, 15, 15, 21, 9, 31, 17, 27],
        [19, 31, 31, 5, 25, 15, 1, 11],
        [27, 7, 7, 29, 17, 7, 25, 3],
        [11, 23, 23, 13, 1, 23, 9, 19],
        [15, 3, 27, 9, 5, 27, 29, 7],
        [31, 19, 11, 25, 21, 11, 13, 23],
        [23, 11, 19, 1, 29, 3, 21, 31],
        [7, 27, 3, 17, 13, 19, 5, 15],
        [5, 5, 17, 27, 27, 21, 31, 5],
        [21, 21, 1, 11, 11, 5, 15, 21],
        [29, 13, 25, 19, 3, 13, 23, 29],
        [13, 29, 9, 3, 19, 29, 7, 13],
        [9, 9, 5, 7, 23, 17, 19, 25],
        [25, 25, 21, 23, 7, 1, 3, 9],
        [17, 1, 13, 15, 15, 9, 27, 1],
        [1, 17, 29, 31, 31, 25, 11, 17],
    ];

    #[test]
    fn plain_sobol_matches_scipy_in_all_dimensions() {
        // 32 points fix the top 5 bits, which depend on every initial m_i of dimensions < 8.
        for (n, row) in SCIPY_SOBOL_32.iter().enumerate() {
            let n = n as u32;
            for d in 0..SOBOL_DIMS {
                assert_eq!(sobol_u32(n ^ (n >> 1), d) >> 27, row[d as usize], "point {n}, dim {d}");
            }
        }
    }

    /// True when the 2^k points (as 32-bit fractions) put exactly one point in every elementary
    /// interval [a 2^-i, (a+1) 2^-i) × [b 2^-(k-i), (b+1) 2^-(k-i)) for every i = 0 … k.
    fn is_0k2_net(points: &[[u32; 2]], k: u32) -> bool {
        assert_eq!(points.len(), 1 << k);
        (0..=k).all(|i| {
            let mut seen = vec![false; 1 << k];
            points.iter().all(|&[x, y]| {
                // Top i bits of x select the column, top k-i bits of y the row.
                let col = if i == 0 { 0 } else { (x >> (32 - i)) as usize };
                let row = if i == k { 0 } else { (y >> (32 - (k - i))) as usize };
                let cell = (col << (k - i)) | row;
                !std::mem::replace(&mut seen[cell], true)
            })
        })
    }

    #[test]
    fn table_lookup_is_the_xor_of_the_direction_vectors() {
        let v = direction_vectors();
        let mut rng = Rng::new(5);
        for _ in 0..2000 {
            let i = rng.next_u64() as u32;
            for d in 0..SOBOL_DIMS {
                let x = (0..32).filter(|k| (i >> k) & 1 == 1).fold(0u32, |x, k| x ^ v[d as usize][k]);
                assert_eq!(sobol_u32(i, d), x, "index {i}, dim {d}");
            }
        }
    }

    #[test]
    fn plain_sobol_dims_0_1_are_0k2_nets() {
        for k in 0..=12 {
            let pts: Vec<[u32; 2]> = (0..1u32 << k).map(|i| [sobol_u32(i, 0), sobol_u32(i, 1)]).collect();
            assert!(is_0k2_net(&pts, k), "first 2^{k} points");
            // Any aligned block of 2^k points is a net too (the shuffle relies on it).
            let off = 7u32 << k;
            let pts: Vec<[u32; 2]> = (off..off + (1 << k)).map(|i| [sobol_u32(i, 0), sobol_u32(i, 1)]).collect();
            assert!(is_0k2_net(&pts, k), "block 7 of 2^{k} points");
        }
    }

    #[test]
    fn net_check_rejects_a_non_net() {
        // Dims 0 and 0 put 2^k points on the diagonal: not a net for k >= 2 (i = 1 fails).
        let pts: Vec<[u32; 2]> = (0..16u32).map(|i| [sobol_u32(i, 0), sobol_u32(i, 0)]).collect();
        assert!(!is_0k2_net(&pts, 4));
        let pts: Vec<[u32; 2]> = (0..16u32).map(|i| [i << 28, 0]).collect();
        assert!(!is_0k2_net(&pts, 4));
    }

    #[test]
    fn owen_scrambled_pairs_stay_nets() {
        for seed in [0u32, 1, 2, 12345, 0xdead_beef] {
            for pair in [0u32, 1, 5, 1000] {
                for k in [1u32, 4, 7, 10] {
                    let pts: Vec<[u32; 2]> = (0..1u32 << k).map(|i| sobol_owen_2d_u32(i, pair, seed)).collect();
                    assert!(is_0k2_net(&pts, k), "seed {seed} pair {pair} 2^{k}");
                }
            }
        }
    }

    #[test]
    fn owen_scramble_is_a_bijection_that_changes_points() {
        // On 16-bit prefixes: distinct inputs give distinct outputs, and a seed changes the map.
        let seed = 99;
        let mut seen = vec![false; 1 << 16];
        let mut moved = 0;
        for x in 0..1u32 << 16 {
            let y = owen_scramble(x << 16, seed) >> 16;
            assert!(!std::mem::replace(&mut seen[y as usize], true));
            moved += (y != x) as u32;
        }
        assert!(moved > 60_000, "only {moved} of 65536 moved");
        // Different pairs and seeds give different samples.
        assert_ne!(sobol_owen_2d_u32(3, 0, 1), sobol_owen_2d_u32(3, 1, 1));
        assert_ne!(sobol_owen_2d_u32(3, 0, 1), sobol_owen_2d_u32(3, 0, 2));
    }

    #[test]
    fn values_are_in_unit_interval_and_components_agree() {
        for i in [0u32, 1, 2, 1 << 20, u32::MAX] {
            for dim in 0..6 {
                let x = sobol_owen(i, dim, 7);
                let xf = sobol_owen_f32(i, dim, 7);
                assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&xf));
                assert!((x - xf as f64).abs() < 1e-7);
                assert_eq!(x, sobol_owen_2d(i, dim / 2, 7)[(dim % 2) as usize]);
            }
        }
    }

    /// Least-squares slope of log(err) against log(n).
    fn loglog_slope(ns: &[f64], errs: &[f64]) -> f64 {
        let xs: Vec<f64> = ns.iter().map(|n| n.ln()).collect();
        let ys: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
        let mx = xs.iter().sum::<f64>() / xs.len() as f64;
        let my = ys.iter().sum::<f64>() / ys.len() as f64;
        let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
        let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
        sxy / sxx
    }

    #[test]
    fn smooth_integrand_converges_faster_than_random() {
        // ∫∫_{[0,1]²} e^x sin(πy) dx dy = (e − 1) · 2/π. Owen-scrambled nets have RMS error
        // O(n^{-3/2}) for smooth integrands (Owen 1997); plain Monte Carlo O(n^{-1/2}).
        let f = |x: f64, y: f64| x.exp() * (std::f64::consts::PI * y).sin();
        let exact = (std::f64::consts::E - 1.0) * 2.0 / std::f64::consts::PI;
        let seeds = 32u32;
        let ks: Vec<u32> = (4..=12).step_by(2).collect();
        let mut ns = Vec::new();
        let (mut rms_qmc, mut rms_mc) = (Vec::new(), Vec::new());
        for &k in &ks {
            let n = 1u32 << k;
            let (mut sq_qmc, mut sq_mc) = (0.0, 0.0);
            for seed in 0..seeds {
                let qmc = (0..n).map(|i| {
                    let [x, y] = sobol_owen_2d(i, 3, seed);
                    f(x, y)
                });
                let e = qmc.sum::<f64>() / n as f64 - exact;
                sq_qmc += e * e;
                let mut rng = Rng::stream(77, seed as u64);
                let e = (0..n).map(|_| f(rng.next_f64(), rng.next_f64())).sum::<f64>() / n as f64 - exact;
                sq_mc += e * e;
            }
            ns.push(n as f64);
            rms_qmc.push((sq_qmc / seeds as f64).sqrt());
            rms_mc.push((sq_mc / seeds as f64).sqrt());
        }
        let slope_qmc = loglog_slope(&ns, &rms_qmc);
        let slope_mc = loglog_slope(&ns, &rms_mc);
        assert!(slope_qmc < -1.2, "Owen-Sobol slope {slope_qmc} (rms {rms_qmc:?})");
        assert!(slope_mc > -0.8 && slope_mc < -0.2, "random slope {slope_mc}");
        assert!(rms_qmc.last().unwrap() * 50.0 < *rms_mc.last().unwrap());
    }
}
