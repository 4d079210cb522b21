//! Projection of an environment map onto the SH basis:
//! `c_i = Σ_texels L(texel) · y_i(dir(texel)) · Δω(texel)` with the exact solid angles of
//! [`crate::solid_angle`].
//!
//! Two implementations, tested to agree to rounding:
//! * **per texel** (every layout): for cube and disc maps (crosses, faces, angular, mirror
//!   ball) the geometry of one canonical face or disc quadrant is shared by symmetry between the
//!   six faces and a texel's four mirror images, whose radiances are folded into one sum per
//!   parity class before a vectorized f64 dot product with the row's basis table (see
//!   `project_symmetric`); for lat-long maps, for each row, the texels' directions and weights
//!   are computed, the basis is evaluated for a chunk of 64 texels at a time into a small buffer
//!   (`shlight_sh::eval_basis_batch_serial`, which picks the generated fast path for small lmax),
//!   and accumulated into the thread's coefficients at once — no per-texel basis array.
//! * **separable lat-long** (the default for lat-long maps): along a row of a lat-long map the
//!   direction is `(sin p sin a, cos p, −sin p cos a)` with p fixed, so every `y_i` (of degree
//!   `l ≤ lmax`) is a trigonometric polynomial of degree ≤ lmax in the azimuth a. The row is
//!   therefore reduced to its `2·lmax+1` Fourier sums `Σ_j L_j {1, cos k a_j, sin k a_j}` (a
//!   streaming dot product of the row with a precomputed table, vectorized), and those are
//!   projected exactly through `2·lmax+2` equally spaced azimuths (a discrete Fourier identity).
//!   The result is the same texel sum, in `O(W·lmax)` instead of `O(W·lmax²)` per row. A
//!   rotation keeps the structure (rotated directions are still linear in sin a, cos a).
//!
//! Work is split into fixed blocks of rows (independent of the thread count), each block
//! accumulates into its own coefficients (f64), and the blocks are summed in order: the result
//! is bit-for-bit the same on any number of threads. Memory beyond the image is a few rows.
use crate::layout::Layout;
use crate::solid_angle as sa;
use crate::{EnvMap, MapError};
use rayon::prelude::*;
use shlight_sh::{check_lmax, eval_basis_batch_serial, num_coeffs, ShCoeffs, MAX_LMAX};
use std::f64::consts::PI;

/// Which implementation [`project`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// Separable for lat-long maps, per texel otherwise.
    #[default]
    Auto,
    /// Per-texel fused evaluation (any layout).
    PerTexel,
    /// The separable lat-long algorithm (lat-long maps only).
    Separable,
}

/// A 3×3 rotation matrix acting on column vectors (`d' = R d`).
pub type Mat3 = [[f64; 3]; 3];

/// Options of [`project`].
#[derive(Clone, Copy, Default)]
pub struct ProjectOptions<'a> {
    /// Highest degree.
    pub lmax: usize,
    /// Rotate the environment: a light at direction d moves to R d (the coefficients are those
    /// of the rotated environment).
    pub rotation: Option<Mat3>,
    pub method: Method,
    /// Called (from any thread) with the number of rows just finished; the total is
    /// [`progress_total`].
    pub progress: Option<&'a (dyn Fn(usize) + Sync)>,
    /// Polled (from any thread) before each block of rows: once it returns true the remaining
    /// blocks are skipped and [`project`] returns [`MapError::Interrupted`] (Ctrl-C from Python).
    pub cancelled: Option<&'a (dyn Fn() -> bool + Sync)>,
}

impl ProjectOptions<'_> {
    pub(crate) fn is_cancelled(&self) -> bool {
        self.cancelled.is_some_and(|c| c())
    }
}

impl<'a> ProjectOptions<'a> {
    pub fn new(lmax: usize) -> Self {
        ProjectOptions { lmax, ..Default::default() }
    }
}

/// The number of rows [`project`] reports progress over (all rows of all images).
pub fn progress_total(map: &EnvMap) -> usize {
    map.images().iter().map(|im| im.height()).sum()
}

/// Project an environment map (3 channels) to SH coefficients up to `opts.lmax`.
pub fn project(map: &EnvMap, opts: &ProjectOptions) -> Result<ShCoeffs, MapError> {
    check_lmax(opts.lmax, MAX_LMAX)?;
    let method = match opts.method {
        Method::Auto if map.layout() == Layout::LatLong => Method::Separable,
        Method::Auto => Method::PerTexel,
        m => m,
    };
    let data = match method {
        Method::Separable => {
            if map.layout() != Layout::LatLong {
                return Err(MapError::Invalid(format!("the separable projection needs a lat-long map, not {}", map.layout())));
            }
            project_latlong_separable(map, opts)
        }
        _ => project_per_texel(map, opts),
    };
    if opts.is_cancelled() {
        return Err(MapError::Interrupted);
    }
    Ok(ShCoeffs::from_vec(opts.lmax, 3, data)?)
}

#[inline]
fn rotate(r: &Option<Mat3>, d: [f64; 3]) -> [f64; 3] {
    match r {
        None => d,
        Some(m) => [
            m[0][0] * d[0] + m[0][1] * d[1] + m[0][2] * d[2],
            m[1][0] * d[0] + m[1][1] * d[1] + m[1][2] * d[2],
            m[2][0] * d[0] + m[2][1] * d[1] + m[2][2] * d[2],
        ],
    }
}

/// Split `rows` (img, y) pairs into a fixed number of contiguous blocks: at most 256, fewer when
/// the per-block accumulators would exceed 64 MiB in all.
fn row_blocks(map: &EnvMap, n_coeffs: usize) -> Vec<Vec<(usize, usize)>> {
    let rows: Vec<(usize, usize)> =
        map.images().iter().enumerate().flat_map(|(k, im)| (0..im.height()).map(move |y| (k, y))).collect();
    let max_by_mem = ((64usize << 20) / (n_coeffs * 3 * 8)).max(1);
    let blocks = rows.len().min(256).min(max_by_mem).max(1);
    let per = rows.len().div_ceil(blocks);
    rows.chunks(per).map(|c| c.to_vec()).collect()
}

fn sum_in_order(partials: Vec<Vec<f64>>, len: usize) -> Vec<f64> {
    let mut acc = vec![0.0; len];
    for p in partials {
        for (a, b) in acc.iter_mut().zip(p) {
            *a += b;
        }
    }
    acc
}

const CHUNK: usize = 64;

fn project_per_texel(map: &EnvMap, opts: &ProjectOptions) -> Vec<f64> {
    // Cube and disc layouts: the geometry shared by symmetry, the sums vectorized
    // (`project_symmetric`); lat-long maps (and a basis it cannot mirror) texel by texel here.
    if let Some(c) = crate::project_symmetric::project(map, opts) {
        return c;
    }
    project_texel_by_texel(map, opts)
}

/// The per-texel sum one texel at a time: each row's geometry, the basis of 64 texels at a
/// time, accumulated in f64.
fn project_texel_by_texel(map: &EnvMap, opts: &ProjectOptions) -> Vec<f64> {
    let lmax = opts.lmax;
    let n = num_coeffs(lmax);
    let blocks = row_blocks(map, n);
    // Lat-long: the columns' (sin a, cos a) once, instead of per texel in `row_geometry` (the
    // same values: the result is bit-for-bit the same).
    let col_trig: Option<Vec<(f64, f64)>> = (map.layout() == Layout::LatLong).then(|| {
        let w = map.images()[0].width();
        (0..w).map(|x| (PI * (2.0 * (x as f64 + 0.5) / w as f64 - 1.0)).sin_cos()).collect()
    });
    let partials: Vec<Vec<f64>> = blocks
        .par_iter()
        .map(|rows| {
            let mut acc = vec![0.0f64; 3 * n];
            if opts.is_cancelled() {
                return acc;
            }
            let mut ybuf = vec![0.0f64; CHUNK * n];
            let mut cdirs = [[0.0f64; 3]; CHUNK];
            let mut crgb = [[0.0f64; 3]; CHUNK];
            let mut dirs = Vec::new();
            let mut wts = Vec::new();
            let mut flush = |k: usize, cdirs: &[[f64; 3]; CHUNK], crgb: &[[f64; 3]; CHUNK], acc: &mut [f64]| {
                if k == 0 {
                    return;
                }
                eval_basis_batch_serial(lmax, &cdirs[..k], &mut ybuf[..k * n]).expect("lmax checked");
                accumulate(n, &ybuf[..k * n], &crgb[..k], acc);
            };
            for &(img, y) in rows {
                let im = &map.images()[img];
                let w = im.width();
                dirs.resize(w, [0.0; 3]);
                wts.resize(w, 0.0);
                match &col_trig {
                    Some(ct) => {
                        let wt = sa::latlong_row(w, im.height(), y);
                        let (sp, cp) = (PI * (y as f64 + 0.5) / im.height() as f64).sin_cos();
                        for ((d, wo), (s_a, c_a)) in dirs.iter_mut().zip(wts.iter_mut()).zip(ct) {
                            *d = [sp * s_a, cp, -sp * c_a];
                            *wo = wt;
                        }
                    }
                    None => map.row_geometry(img, y, &mut dirs, &mut wts),
                }
                let row = im.row(y);
                let mut k = 0;
                for x in 0..w {
                    let wt = wts[x];
                    if wt <= 0.0 {
                        continue;
                    }
                    cdirs[k] = rotate(&opts.rotation, dirs[x]);
                    let px = &row[3 * x..3 * x + 3];
                    crgb[k] = [px[0] as f64 * wt, px[1] as f64 * wt, px[2] as f64 * wt];
                    k += 1;
                    if k == CHUNK {
                        flush(k, &cdirs, &crgb, &mut acc);
                        k = 0;
                    }
                }
                flush(k, &cdirs, &crgb, &mut acc);
            }
            if let Some(p) = opts.progress {
                p(rows.len());
            }
            acc
        })
        .collect();
    sum_in_order(partials, 3 * n)
}

/// `acc[i][c] += Σ_t y[t][i] · rgb[t][c]` (acc and y laid out `[i][c]`, `[t][i]`), with the
/// sizes of lmax 0…4 (1, 4, 9, 16, 25 coefficients) as constants so that the accumulators stay
/// in registers across the chunk; the same sums in the same order as the generic loop.
fn accumulate(n: usize, y: &[f64], rgb: &[[f64; 3]], acc: &mut [f64]) {
    match n {
        1 => accumulate_n::<1>(y, rgb, acc),
        4 => accumulate_n::<4>(y, rgb, acc),
        9 => accumulate_n::<9>(y, rgb, acc),
        16 => accumulate_n::<16>(y, rgb, acc),
        25 => accumulate_n::<25>(y, rgb, acc),
        _ => {
            for (t, c) in rgb.iter().enumerate() {
                for (a, yv) in acc.chunks_exact_mut(3).zip(&y[t * n..(t + 1) * n]) {
                    a[0] += yv * c[0];
                    a[1] += yv * c[1];
                    a[2] += yv * c[2];
                }
            }
        }
    }
}

#[inline(always)]
fn accumulate_n<const N: usize>(y: &[f64], rgb: &[[f64; 3]], acc: &mut [f64]) {
    let acc: &mut [[f64; 3]; N] = acc.as_chunks_mut::<3>().0.try_into().expect("3 N accumulators");
    let mut local = *acc;
    for (yt, c) in y.as_chunks::<N>().0.iter().zip(rgb) {
        for i in 0..N {
            local[i][0] += yt[i] * c[0];
            local[i][1] += yt[i] * c[1];
            local[i][2] += yt[i] * c[2];
        }
    }
    *acc = local;
}

/// Lanes of the vectorized row dot products (16 texels × 3 channels: a multiple of 3 so lane l
/// is channel l mod 3, and of 16 so it fills whole AVX-512 / AVX2 registers).
const LANES: usize = 48;
/// Chunks of `LANES` floats per f32 partial sum before it is added into f64 (bounds the f32
/// rounding to that of a 32-term sum, whatever the width of the map).
const CHUNKS_PER_FLUSH: usize = 32;

/// The column table of the separable projection, laid out for [`row_dots`]: for each block of
/// `qb` trigonometric functions, for each chunk of `LANES` row floats, the `qb` functions' values
/// at those floats (each texel's value repeated for its three channels). The number of functions
/// is padded with zeros to a multiple of `qb`.
struct ColumnTable {
    qb: usize,
    q_padded: usize,
    chunks: usize,
    /// `[q_block][chunk][qi][LANES]`.
    data: Vec<f32>,
    /// The values for the tail floats (`len % LANES`), `[q][tail]`, in f64.
    tail: Vec<f64>,
    tail_len: usize,
}

impl ColumnTable {
    fn new(values: &dyn Fn(usize, usize) -> f64, q_count: usize, w: usize, qb: usize) -> Self {
        let len = 3 * w;
        let chunks = len / LANES;
        let tail_len = len % LANES;
        let q_padded = q_count.div_ceil(qb) * qb;
        let mut data = vec![0.0f32; q_padded * chunks * LANES];
        for q in 0..q_count {
            let (blk, qi) = (q / qb, q % qb);
            for c in 0..chunks {
                for l in 0..LANES {
                    let j = (c * LANES + l) / 3;
                    data[((blk * chunks + c) * qb + qi) * LANES + l] = values(q, j) as f32;
                }
            }
        }
        let mut tail = vec![0.0f64; q_count * tail_len];
        for q in 0..q_count {
            for t in 0..tail_len {
                tail[q * tail_len + t] = values(q, (chunks * LANES + t) / 3);
            }
        }
        ColumnTable { qb, q_padded, chunks, data, tail, tail_len }
    }
}

/// `outs[r][q][c] += Σ_j rows[r][3j+c] · g_q(j)` for every q and each of `R` rows: every table
/// chunk is loaded once for the `R` rows and every row chunk once per block of `QB` functions,
/// with `R·QB` register-resident accumulators.
#[inline(always)]
fn row_dots_impl<const QB: usize, const R: usize, const FMA: bool>(rows: [&[f32]; R], t: &ColumnTable, outs: &mut [Vec<[f64; 3]>]) {
    debug_assert_eq!(t.qb, QB);
    let chunks = t.chunks;
    let q_count = outs[0].len();
    // Spans of CHUNKS_PER_FLUSH chunks (6 KiB of each row, L1-resident) outside, function
    // blocks inside: each row streams from memory once however many functions there are.
    let mut c0 = 0;
    while c0 < chunks {
        let c1 = (c0 + CHUNKS_PER_FLUSH).min(chunks);
        for blk in 0..t.q_padded / QB {
            let tab = &t.data[blk * chunks * QB * LANES..(blk + 1) * chunks * QB * LANES];
            let mut acc = [[[0.0f32; LANES]; QB]; R];
            for c in c0..c1 {
                let g: &[[f32; LANES]; QB] = tab[c * QB * LANES..(c + 1) * QB * LANES]
                    .as_chunks::<LANES>()
                    .0
                    .try_into()
                    .unwrap();
                for ri in 0..R {
                    let r: &[f32; LANES] = rows[ri][c * LANES..(c + 1) * LANES].try_into().unwrap();
                    for qi in 0..QB {
                        for l in 0..LANES {
                            let a = &mut acc[ri][qi][l];
                            *a = if FMA { r[l].mul_add(g[qi][l], *a) } else { *a + r[l] * g[qi][l] };
                        }
                    }
                }
            }
            for ri in 0..R {
                for qi in 0..QB {
                    let q = blk * QB + qi;
                    if q < q_count {
                        let mut s = [0.0f64; 3];
                        for v in acc[ri][qi].chunks_exact(3) {
                            s[0] += v[0] as f64;
                            s[1] += v[1] as f64;
                            s[2] += v[2] as f64;
                        }
                        let o = &mut outs[ri][q];
                        o[0] += s[0];
                        o[1] += s[1];
                        o[2] += s[2];
                    }
                }
            }
        }
        c0 = c1;
    }
    let base = chunks * LANES;
    for ri in 0..R {
        for (q, o) in outs[ri].iter_mut().enumerate() {
            for k in 0..t.tail_len {
                o[(base + k) % 3] += rows[ri][base + k] as f64 * t.tail[q * t.tail_len + k];
            }
        }
    }
}

/// Rows processed together by the vectorized kernels.
const ROWS_AT_ONCE: usize = 2;

/// AVX-512 kernel, written with intrinsics so that the 18 accumulators (2 rows × 3 functions ×
/// 3 registers of 16 lanes) stay in registers: together with 9 table and 3 row registers it uses
/// 30 of the 32.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn row_dots_avx512(rows: [&[f32]; ROWS_AT_ONCE], t: &ColumnTable, outs: &mut [Vec<[f64; 3]>]) {
    use std::arch::x86_64::*;
    const QB: usize = QB_AVX512;
    debug_assert_eq!(t.qb, QB);
    let chunks = t.chunks;
    let q_count = outs[0].len();
    assert!(rows.iter().all(|r| r.len() >= chunks * LANES) && t.data.len() >= t.q_padded * chunks * LANES);
    let mut c0 = 0;
    while c0 < chunks {
        let c1 = (c0 + CHUNKS_PER_FLUSH).min(chunks);
        for blk in 0..t.q_padded / QB {
            let tab = t.data.as_ptr().add(blk * chunks * QB * LANES);
            let mut acc = [[_mm512_setzero_ps(); 3]; ROWS_AT_ONCE * QB];
            for c in c0..c1 {
                let gp = tab.add(c * QB * LANES);
                let mut g = [[_mm512_setzero_ps(); 3]; QB];
                for (qi, gq) in g.iter_mut().enumerate() {
                    for (v, gv) in gq.iter_mut().enumerate() {
                        *gv = _mm512_loadu_ps(gp.add(qi * LANES + 16 * v));
                    }
                }
                for ri in 0..ROWS_AT_ONCE {
                    let rp = rows[ri].as_ptr().add(c * LANES);
                    let r = [_mm512_loadu_ps(rp), _mm512_loadu_ps(rp.add(16)), _mm512_loadu_ps(rp.add(32))];
                    for qi in 0..QB {
                        for v in 0..3 {
                            acc[ri * QB + qi][v] = _mm512_fmadd_ps(r[v], g[qi][v], acc[ri * QB + qi][v]);
                        }
                    }
                }
            }
            for ri in 0..ROWS_AT_ONCE {
                for qi in 0..QB {
                    let q = blk * QB + qi;
                    if q >= q_count {
                        continue;
                    }
                    let mut lanes = [0.0f32; LANES];
                    for v in 0..3 {
                        _mm512_storeu_ps(lanes.as_mut_ptr().add(16 * v), acc[ri * QB + qi][v]);
                    }
                    let o = &mut outs[ri][q];
                    for trip in lanes.chunks_exact(3) {
                        o[0] += trip[0] as f64;
                        o[1] += trip[1] as f64;
                        o[2] += trip[2] as f64;
                    }
                }
            }
        }
        c0 = c1;
    }
    let base = chunks * LANES;
    for ri in 0..ROWS_AT_ONCE {
        for (q, o) in outs[ri].iter_mut().enumerate() {
            for k in 0..t.tail_len {
                o[(base + k) % 3] += rows[ri][base + k] as f64 * t.tail[q * t.tail_len + k];
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn row_dots_avx512_one(rows: [&[f32]; 1], t: &ColumnTable, outs: &mut [Vec<[f64; 3]>]) {
    row_dots_impl::<{ QB_AVX512 }, 1, true>(rows, t, outs)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn row_dots_avx2(rows: [&[f32]; 1], t: &ColumnTable, outs: &mut [Vec<[f64; 3]>]) {
    row_dots_impl::<{ QB_AVX2 }, 1, true>(rows, t, outs)
}

/// Functions per register block: AVX-512 has 32 registers (2 rows × 3 functions × 3
/// accumulators + the row and table chunks), AVX2 16 (1 row × 2 × 6 + 3).
const QB_AVX512: usize = 3;
const QB_AVX2: usize = 2;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Isa {
    Avx512,
    Avx2,
    Portable,
}

fn isa() -> Isa {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("fma") {
            return Isa::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
            return Isa::Avx2;
        }
    }
    Isa::Portable
}

/// Row dot products for one or `ROWS_AT_ONCE` rows (`rows.len()` is 1 or `ROWS_AT_ONCE`).
fn row_dots(isa: Isa, rows: &[&[f32]], t: &ColumnTable, outs: &mut [Vec<[f64; 3]>]) {
    match (isa, rows.len()) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `isa()` checked that the CPU has these features.
        (Isa::Avx512, ROWS_AT_ONCE) => unsafe { row_dots_avx512([rows[0], rows[1]], t, outs) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        (Isa::Avx512, _) => unsafe { row_dots_avx512_one([rows[0]], t, outs) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        (Isa::Avx2, _) => unsafe { row_dots_avx2([rows[0]], t, outs) },
        _ => row_dots_impl::<{ QB_AVX2 }, 1, false>([rows[0]], t, outs),
    }
}

fn project_latlong_separable(map: &EnvMap, opts: &ProjectOptions) -> Vec<f64> {
    let lmax = opts.lmax;
    let n = num_coeffs(lmax);
    let im = &map.images()[0];
    let (w, h) = (im.width(), im.height());
    let q_count = 2 * lmax + 1;
    let n_az = 2 * lmax + 2;
    // Column table: q = 0 → 1, q = 2k−1 → cos(k a_j), q = 2k → sin(k a_j).
    let isa = isa();
    let qb = if isa == Isa::Avx512 { QB_AVX512 } else { QB_AVX2 };
    let col = |q: usize, j: usize| -> f64 {
        let a = PI * (2.0 * (j as f64 + 0.5) / w as f64 - 1.0);
        let k = q.div_ceil(2) as f64;
        if q == 0 {
            1.0
        } else if q % 2 == 1 {
            (k * a).cos()
        } else {
            (k * a).sin()
        }
    };
    let table = ColumnTable::new(&col, q_count, w, qb);
    // Sample azimuths b_m = 2π m / N and their trigonometric values.
    let az: Vec<f64> = (0..n_az).map(|m| 2.0 * PI * m as f64 / n_az as f64).collect();
    let mut trig = vec![0.0f64; n_az * q_count];
    for (m, b) in az.iter().enumerate() {
        for q in 0..q_count {
            let k = q.div_ceil(2) as f64;
            trig[m * q_count + q] = if q == 0 {
                1.0
            } else if q % 2 == 1 {
                2.0 * (k * b).cos()
            } else {
                2.0 * (k * b).sin()
            };
        }
    }
    let blocks = row_blocks(map, n);
    let partials: Vec<Vec<f64>> = blocks
        .par_iter()
        .map(|rows| {
            let mut acc = vec![0.0f64; 3 * n];
            if opts.is_cancelled() {
                return acc;
            }
            let mut fs = vec![vec![[0.0f64; 3]; q_count]; ROWS_AT_ONCE];
            let mut e = vec![[0.0f64; 3]; n_az];
            let mut dirs = vec![[0.0f64; 3]; n_az];
            let mut ybuf = vec![0.0f64; n_az * n];
            let group = if isa == Isa::Avx512 { ROWS_AT_ONCE } else { 1 };
            for pair in rows.chunks(group) {
                for f in fs.iter_mut() {
                    f.iter_mut().for_each(|v| *v = [0.0; 3]);
                }
                let row_refs: Vec<&[f32]> = pair.iter().map(|&(_, y)| im.row(y)).collect();
                row_dots(isa, &row_refs, &table, &mut fs[..pair.len()]);
                for (&(_, y), f) in pair.iter().zip(&fs) {
                    let wrow = sa::latlong_row(w, h, y);
                    // E_m = (w_row / N) (F_0 + 2 Σ_k F_ck cos k b_m + F_sk sin k b_m).
                    for m in 0..n_az {
                        let mut s = [0.0f64; 3];
                        for (q, fq) in f.iter().enumerate() {
                            let t = trig[m * q_count + q];
                            s[0] += t * fq[0];
                            s[1] += t * fq[1];
                            s[2] += t * fq[2];
                        }
                        let k = wrow / n_az as f64;
                        e[m] = [s[0] * k, s[1] * k, s[2] * k];
                    }
                    let p = PI * (y as f64 + 0.5) / h as f64;
                    let (sp, cp) = p.sin_cos();
                    for (d, b) in dirs.iter_mut().zip(&az) {
                        let (sb, cb) = b.sin_cos();
                        *d = rotate(&opts.rotation, [sp * sb, cp, -sp * cb]);
                    }
                    eval_basis_batch_serial(lmax, &dirs, &mut ybuf).expect("lmax checked");
                    for (m, em) in e.iter().enumerate() {
                        for (a, yv) in acc.chunks_exact_mut(3).zip(&ybuf[m * n..(m + 1) * n]) {
                            a[0] += yv * em[0];
                            a[1] += yv * em[1];
                            a[2] += yv * em[2];
                        }
                    }
                }
            }
            if let Some(p) = opts.progress {
                p(rows.len());
            }
            acc
        })
        .collect();
    sum_in_order(partials, 3 * n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kernel_gives_the_same_row_sums() {
        // The portable kernel always; AVX2 and AVX-512 where the CPU has them (CI may lack
        // AVX-512, so the portable and AVX2 paths must be right on their own).
        let w = 4 * LANES + 7; // chunks and a tail
        let row_a: Vec<f32> = (0..3 * w).map(|k| ((k * 37 % 101) as f32) * 0.01 - 0.3).collect();
        let row_b: Vec<f32> = (0..3 * w).map(|k| ((k * 53 % 97) as f32) * 0.02).collect();
        let q_count = 7;
        let col = |q: usize, j: usize| ((q + 1) as f64 * 0.37 * j as f64).cos();
        let reference = |row: &[f32]| -> Vec<[f64; 3]> {
            (0..q_count)
                .map(|q| {
                    let mut s = [0.0; 3];
                    for (k, v) in row.iter().enumerate() {
                        s[k % 3] += *v as f64 * (col(q, k / 3) as f32) as f64;
                    }
                    s
                })
                .collect()
        };
        let (ra, rb) = (reference(&row_a), reference(&row_b));
        let mut isas = vec![Isa::Portable];
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                isas.push(Isa::Avx2);
            }
            if isa() == Isa::Avx512 {
                isas.push(Isa::Avx512);
            }
        }
        for isa in isas {
            let qb = if isa == Isa::Avx512 { QB_AVX512 } else { QB_AVX2 };
            let table = ColumnTable::new(&col, q_count, w, qb);
            let rows: Vec<&[f32]> = if isa == Isa::Avx512 { vec![&row_a, &row_b] } else { vec![&row_a] };
            let mut outs = vec![vec![[0.0f64; 3]; q_count]; rows.len()];
            row_dots(isa, &rows, &table, &mut outs);
            for (out, want) in outs.iter().zip([&ra, &rb]) {
                for (o, r) in out.iter().zip(want.iter()) {
                    for c in 0..3 {
                        assert!((o[c] - r[c]).abs() < 1e-4 * (1.0 + r[c].abs()), "{o:?} vs {r:?}");
                    }
                }
            }
        }
    }
}
