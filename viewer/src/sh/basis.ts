/**
 * The real spherical-harmonic basis of shlight (docs/conventions.md), evaluated in f64.
 *
 * Convention: real SH **without** the Condon–Shortley phase, index `i = l(l+1) + m`
 * (band l occupies `l² … (l+1)² − 1`, m = −l … l), polar axis z:
 *
 *   y_l^m = √2 K_l^m cos(mφ) P_l^m(cosθ)   (m > 0)
 *   y_l^0 =    K_l^0 P_l^0(cosθ)
 *   y_l^m = √2 K_l^|m| sin(|m|φ) P_l^|m|(cosθ)   (m < 0)
 *
 * with (x, y, z) = (sinθ cosφ, sinθ sinφ, cosθ). So y_1^{−1}, y_1^0, y_1^1 = 0.488603 (y, z, x).
 *
 * ## The recurrence (a port of crates/sh/src/basis.rs, no trigonometry, no factorials)
 * Write y_l^m = √2 Q_l^m(z) C_m(x, y) (m > 0), √2 Q_l^|m| S_|m| (m < 0), Q_l^0 (m = 0), where
 * C_m + i S_m = (x + i y)^m = sin^mθ e^{imφ} and Q_l^m = K_l^m P_l^m / sin^mθ is a polynomial in z:
 *   - C_m = x C_{m−1} − y S_{m−1},  S_m = x S_{m−1} + y C_{m−1}   (multiplication by x + iy);
 *   - Q_0^0 = 1/√(4π),  Q_m^m = √((2m+1)/(2m)) Q_{m−1}^{m−1}   (√2 of m ≠ 0 folded into Q_1^1);
 *   - Q_l^m = a_l^m (z Q_{l−1}^m − Q_{l−2}^m / a_{l−1}^m),  a_l^m = √((4l²−1)/(l²−m²)).
 * Every factor is a ratio of normalized quantities, so nothing overflows at high degree.
 */

/** Number of coefficients of a set of highest degree `lmax`: (lmax+1)². */
export function numCoeffs(lmax: number): number {
  return (lmax + 1) * (lmax + 1);
}

/** Flat index of (l, m): l(l+1) + m. */
export function shIndex(l: number, m: number): number {
  return l * (l + 1) + m;
}

/** Highest degree the basis is evaluated to (tables grow on demand up to this). */
export const MAX_LMAX = 256;

/** Recurrence factors for every (l, m ≥ 0) up to `tableLmax`, indexed l(l+1)/2 + m. */
interface RecurrenceTable {
  lmax: number;
  /** a_l^m */
  a: Float64Array;
  /** 1 / a_{l−1}^m (0 for l = m+1) */
  b: Float64Array;
  /** Q_m^m / Q_{m−1}^{m−1}, with the √2 of m ≠ 0 folded into m = 1. */
  qmmRatio: Float64Array;
}

function tri(l: number, m: number): number {
  return (l * (l + 1)) / 2 + m;
}

let table: RecurrenceTable | null = null;

function buildTable(lmax: number): RecurrenceTable {
  const n = tri(lmax, lmax) + 1;
  const a = new Float64Array(n);
  const b = new Float64Array(n);
  const af = (l: number, m: number) => Math.sqrt((4 * l * l - 1) / (l * l - m * m));
  for (let m = 0; m <= lmax; m++) {
    for (let l = m + 1; l <= lmax; l++) {
      a[tri(l, m)] = af(l, m);
      b[tri(l, m)] = l === m + 1 ? 0 : 1 / af(l - 1, m);
    }
  }
  const qmmRatio = new Float64Array(lmax + 1).fill(1);
  qmmRatio[0] = 1 / Math.sqrt(4 * Math.PI);
  for (let m = 1; m <= lmax; m++) {
    const ratio = Math.sqrt((2 * m + 1) / (2 * m));
    qmmRatio[m] = m === 1 ? ratio * Math.SQRT2 : ratio;
  }
  return { lmax, a, b, qmmRatio };
}

function tableFor(lmax: number): RecurrenceTable {
  if (table === null || table.lmax < lmax) {
    // Grow in steps so that a caller walking lmax up does not rebuild every time.
    table = buildTable(Math.min(MAX_LMAX, Math.max(lmax, 16, table ? 2 * table.lmax : 0)));
  }
  return table;
}

function checkLmax(lmax: number): void {
  if (!Number.isInteger(lmax) || lmax < 0 || lmax > MAX_LMAX) {
    throw new RangeError(`lmax ${lmax} is out of range (supported: 0..=${MAX_LMAX})`);
  }
}

/**
 * Evaluate all (lmax+1)² basis functions at the unit direction (x, y, z) into
 * `out[offset … offset + (lmax+1)² − 1]`. The direction is not renormalized (see
 * {@link normalizeDirection}). `out` is caller-owned (Float64Array for full precision).
 */
export function evalBasis(
  lmax: number,
  x: number,
  y: number,
  z: number,
  out: Float64Array | Float32Array,
  offset = 0,
): void {
  checkLmax(lmax);
  if (out.length < offset + numCoeffs(lmax)) {
    throw new RangeError(`basis output holds ${out.length - offset} values, (lmax+1)² = ${numCoeffs(lmax)} needed`);
  }
  evalBasisUnchecked(tableFor(lmax), lmax, x, y, z, out, offset);
}

/** The recurrence itself; `t.lmax ≥ lmax` and `out` large enough. */
function evalBasisUnchecked(
  t: RecurrenceTable,
  lmax: number,
  x: number,
  y: number,
  z: number,
  out: Float64Array | Float32Array,
  o: number,
): void {
  const { a, b, qmmRatio } = t;
  // m = 0 column.
  let qmm = qmmRatio[0];
  out[o] = qmm;
  {
    let p1 = qmm;
    let p0 = 0;
    for (let l = 1; l <= lmax; l++) {
      const k = tri(l, 0);
      const p = a[k] * (z * p1 - b[k] * p0);
      out[o + l * (l + 1)] = p;
      p0 = p1;
      p1 = p;
    }
  }
  let c = 1;
  let s = 0;
  for (let m = 1; m <= lmax; m++) {
    const cNew = x * c - y * s;
    s = x * s + y * c;
    c = cNew;
    qmm = qmm * qmmRatio[m];
    const centre = m * (m + 1);
    out[o + centre + m] = qmm * c;
    out[o + centre - m] = qmm * s;
    let p1 = qmm;
    let p0 = 0;
    for (let l = m + 1; l <= lmax; l++) {
      const k = tri(l, m);
      const p = a[k] * (z * p1 - b[k] * p0);
      const cl = l * (l + 1);
      out[o + cl + m] = p * c;
      out[o + cl - m] = p * s;
      p0 = p1;
      p1 = p;
    }
  }
}

/**
 * A basis evaluator bound to one lmax, for hot loops (projection): no checks per call.
 * `evaluator(x, y, z, out, offset)` writes (lmax+1)² values.
 */
export function basisEvaluator(
  lmax: number,
): (x: number, y: number, z: number, out: Float64Array, offset: number) => void {
  checkLmax(lmax);
  const t = tableFor(lmax);
  return (x, y, z, out, offset) => evalBasisUnchecked(t, lmax, x, y, z, out, offset);
}

/**
 * The unit vector along `d`, or an error like the CLI's for zero, NaN or infinite input:
 * "direction (x, y, z) cannot be normalized (zero length or not finite)".
 */
export function normalizeDirection(d: ArrayLike<number>): [number, number, number] {
  const n = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!Number.isFinite(n) || n === 0 || !Number.isFinite(d[0]) || !Number.isFinite(d[1]) || !Number.isFinite(d[2])) {
    throw new Error(`direction (${d[0]}, ${d[1]}, ${d[2]}) cannot be normalized (zero length or not finite)`);
  }
  return [d[0] / n, d[1] / n, d[2] / n];
}

/**
 * Reconstruct `Σ_i c_i y_i(dir)` for every channel: `coeffs` row-major [(lmax+1)²][channels],
 * `scratch` ≥ (lmax+1)² values, result into `out[0 … channels−1]`.
 */
export function evalCoefficients(
  lmax: number,
  channels: number,
  coeffs: ArrayLike<number>,
  x: number,
  y: number,
  z: number,
  scratch: Float64Array,
  out: Float64Array | number[],
): void {
  evalBasis(lmax, x, y, z, scratch);
  for (let k = 0; k < channels; k++) out[k] = 0;
  const n = numCoeffs(lmax);
  for (let i = 0; i < n; i++) {
    const yi = scratch[i];
    for (let k = 0; k < channels; k++) out[k] += coeffs[i * channels + k] * yi;
  }
}
