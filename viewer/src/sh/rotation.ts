/**
 * Rotation of SH coefficients (a port of crates/sh/src/rotation.rs, Ivanic–Ruedenberg route).
 *
 * ## Frame and semantics
 * A rotation is a proper orthogonal 3×3 matrix R acting on column vectors, stored **row-major**
 * as 9 numbers `[m00, m01, m02, m10, …, m22]` (`v' = R v`). Rotating the coefficients of f by R
 * gives the coefficients of `g(s) = f(Rᵀ s)`: the environment turned by R, so a light at
 * direction d moves to R d (as `shlight rotate` and `--rotate-light`). Per band,
 * `g_lm = Σ_n D^l_mn(R) f_ln`, `D^l(R₁R₂) = D^l(R₁) D^l(R₂)`, `D^l(Rᵀ) = D^l(R)ᵀ`.
 *
 * Band 1 transforms like the vector components (y, z, x) (no Condon–Shortley phase), so D¹ is R
 * with rows and columns permuted to that order; band l ≥ 2 follows from band 1 and band l−1 by
 * the recurrence of Ivanic & Ruedenberg (J. Phys. Chem. 1996, 100, 6342; errata 1998, 102, 9099),
 * which needs no (−1)^m conjugation in this sign convention.
 *
 * Everything per frame runs on buffers allocated once by the {@link ShRotation} constructor.
 */

/** A 3×3 matrix, row-major, 9 numbers (`m[3*row + col]`), acting on column vectors. */
export type Mat3 = ArrayLike<number>;

/** Highest lmax of the Ivanic–Ruedenberg route (the Rust library switches to Wigner-d above). */
export const ROTATION_MAX_LMAX = 40;

/** Row/column m = −1, 0, 1 of D¹ is the vector component y, z, x. */
const AXIS = [1, 2, 0];

/**
 * The terms of row m of band l ≥ 2 before the column factor 1/√denom(n):
 * `D^l_mn √denom(n) = Σ_t c_t P(i_t, a_t, n)` (at most five), written into the arrays at `base`.
 * Returns the count. (The 1996 paper with the 1998 corrections; see rotation.rs
 * `recurrence_terms` for the u, v, w factors; terms with vanishing coefficients are left out.)
 */
function recurrenceTerms(l: number, m: number, ti: Int8Array, ta: Int16Array, tc: Float64Array, base: number): number {
  const am = Math.abs(m);
  let count = 0;
  const push = (i: number, a: number, c: number) => {
    ti[base + count] = i;
    ta[base + count] = a;
    tc[base + count] = c;
    count++;
  };
  if (am < l) push(0, m, Math.sqrt((l + am) * (l - am)));
  const v = 0.5 * Math.sqrt((l + am - 1) * (l + am));
  if (m === 0) {
    // √(1+δ_m0) = √2 and (1 − 2δ_m0) = −1.
    const v0 = -0.5 * Math.sqrt(2 * (l - 1) * l);
    push(1, 1, v0);
    push(-1, -1, v0);
  } else if (m === 1) {
    push(1, 0, v * Math.SQRT2);
  } else if (m === -1) {
    push(-1, 0, v * Math.SQRT2);
  } else if (m > 0) {
    push(1, m - 1, v);
    push(-1, 1 - m, -v);
  } else {
    push(1, m + 1, v);
    push(-1, -m - 1, v);
  }
  if (m !== 0 && am + 1 < l) {
    const w = -0.5 * Math.sqrt((l - am - 1) * (l - am));
    if (m > 0) {
      push(1, m + 1, w);
      push(-1, -m - 1, w);
    } else {
      push(1, m - 1, w);
      push(-1, 1 - m, -w);
    }
  }
  return count;
}

/**
 * Per-band SH rotation matrices D^l(R), l = 0 … lmax, rebuilt in place by {@link setMatrix}
 * (no allocation after construction), applied to caller-owned coefficient arrays by {@link apply}.
 *
 * ```ts
 * const rot = new ShRotation(8);          // once
 * rot.setMatrix(R);                        // every frame: ~10 µs at lmax 8
 * rot.apply(coeffs, rotated, 8, 3);        // [(lmax+1)²][3] row-major in and out
 * ```
 */
export class ShRotation {
  /** The highest lmax this object can hold. */
  readonly maxLmax: number;
  /** The lmax of the bands currently built (≤ maxLmax). */
  lmax = 0;
  /** Band l: (2l+1)² values, row-major, rows and columns m = −l … l. */
  readonly bands: Float64Array[];
  // Recurrence terms per (l ≥ 2, m): 5 slots each, at termBase[l] + 5 (m + l).
  private readonly termI: Int8Array;
  private readonly termA: Int16Array;
  private readonly termC: Float64Array;
  private readonly termCount: Uint8Array;
  private readonly termBase: Int32Array;
  /** 1/√denom(n) per band, n = −l … l, at l² + n + l. */
  private readonly invSqrtDenom: Float64Array;

  constructor(maxLmax = 8) {
    if (!Number.isInteger(maxLmax) || maxLmax < 0 || maxLmax > ROTATION_MAX_LMAX) {
      throw new RangeError(`rotation lmax ${maxLmax} is out of range (supported: 0..=${ROTATION_MAX_LMAX})`);
    }
    this.maxLmax = maxLmax;
    this.bands = [];
    for (let l = 0; l <= maxLmax; l++) this.bands.push(new Float64Array((2 * l + 1) * (2 * l + 1)));
    this.bands[0][0] = 1;
    const termBase = new Int32Array(maxLmax + 1);
    let slots = 0;
    for (let l = 2; l <= maxLmax; l++) {
      termBase[l] = slots;
      slots += 5 * (2 * l + 1);
    }
    this.termBase = termBase;
    this.termI = new Int8Array(slots);
    this.termA = new Int16Array(slots);
    this.termC = new Float64Array(slots);
    this.termCount = new Uint8Array(slots / 5);
    this.invSqrtDenom = new Float64Array((maxLmax + 1) * (maxLmax + 1));
    for (let l = 2; l <= maxLmax; l++) {
      for (let m = -l; m <= l; m++) {
        const base = termBase[l] + 5 * (m + l);
        this.termCount[base / 5] = recurrenceTerms(l, m, this.termI, this.termA, this.termC, base);
      }
      // denom(n) = (l+n)(l−n) for |n| < l, 2l(2l−1) for |n| = l.
      for (let n = -l; n <= l; n++) {
        const denom = Math.abs(n) === l ? 2 * l * (2 * l - 1) : (l + n) * (l - n);
        this.invSqrtDenom[l * l + n + l] = 1 / Math.sqrt(denom);
      }
    }
    this.lmax = maxLmax;
    this.setMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  }

  /**
   * Build D^l(R) for l = 0 … lmax (default: maxLmax). `r` must be a rotation (see
   * `checkRotation`); it is not checked here (this runs every frame).
   */
  setMatrix(r: Mat3, lmax: number = this.maxLmax): this {
    if (lmax > this.maxLmax || lmax < 0) {
      throw new RangeError(`lmax ${lmax} exceeds this rotation's maxLmax ${this.maxLmax}`);
    }
    this.lmax = lmax;
    if (lmax >= 1) {
      const d1 = this.bands[1];
      for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) d1[i * 3 + j] = r[3 * AXIS[i] + AXIS[j]];
    }
    for (let l = 2; l <= lmax; l++) this.nextBand(l);
    return this;
  }

  /**
   * Band l ≥ 2 from band 1 and band l−1 (rotation.rs `next_band`):
   * `P(i, a, b) = D¹_{i,0} D^{l−1}_{a,b}` for |b| < l (an axpy of a row of band l−1); the edge
   * columns mix its first and last columns:
   * `P(i, a, l) = D¹_{i,1} D^{l−1}_{a,l−1} − D¹_{i,−1} D^{l−1}_{a,1−l}`,
   * `P(i, a, −l) = D¹_{i,1} D^{l−1}_{a,1−l} + D¹_{i,−1} D^{l−1}_{a,l−1}`.
   */
  private nextBand(l: number): void {
    const w = 2 * l + 1;
    const pw = 2 * l - 1;
    const d1 = this.bands[1];
    const prev = this.bands[l - 1];
    const out = this.bands[l];
    const isd = this.invSqrtDenom;
    const isdBase = l * l;
    const { termI, termA, termC, termCount } = this;
    const tBase = this.termBase[l];
    for (let m = -l; m <= l; m++) {
      const row = (m + l) * w;
      for (let k = 0; k < w; k++) out[row + k] = 0;
      const base = tBase + 5 * (m + l);
      const count = termCount[base / 5];
      for (let t = 0; t < count; t++) {
        const i = termI[base + t];
        const a = termA[base + t];
        const c = termC[base + t];
        const prow = (a + l - 1) * pw;
        const first = prev[prow];
        const last = prev[prow + pw - 1];
        const dPlus = d1[(i + 1) * 3 + 2];
        const dMinus = d1[(i + 1) * 3];
        out[row] += c * (dPlus * first + dMinus * last);
        out[row + w - 1] += c * (dPlus * last - dMinus * first);
        const c0 = c * d1[(i + 1) * 3 + 1];
        for (let k = 0; k < pw; k++) out[row + 1 + k] += c0 * prev[prow + k];
      }
      for (let k = 0; k < w; k++) out[row + k] *= isd[isdBase + k];
    }
  }

  /**
   * Rotate caller-owned row-major coefficients `input` ([(lmax+1)²][channels], entry
   * `i*channels + k`) into `output` (same shape; must not alias `input`). `lmax` ≤ the lmax of
   * the last {@link setMatrix}. No allocation.
   */
  apply(
    input: ArrayLike<number>,
    output: Float64Array | Float32Array,
    lmax: number = this.lmax,
    channels = 3,
  ): void {
    if (lmax > this.lmax) {
      throw new RangeError(`coefficients of lmax ${lmax} cannot be rotated by an SH rotation of lmax ${this.lmax}`);
    }
    const n = (lmax + 1) * (lmax + 1) * channels;
    if (input.length < n || output.length < n) {
      throw new RangeError(`rotation buffers hold ${input.length} and ${output.length} values, ${n} needed`);
    }
    if (channels === 3) {
      // The common RGB case, unrolled over channels.
      output[0] = input[0];
      output[1] = input[1];
      output[2] = input[2];
      for (let l = 1; l <= lmax; l++) {
        const d = this.bands[l];
        const w = 2 * l + 1;
        const b0 = l * l * 3;
        for (let m = 0; m < w; m++) {
          let r = 0;
          let g = 0;
          let b = 0;
          const drow = m * w;
          for (let k = 0; k < w; k++) {
            const dmk = d[drow + k];
            const src = b0 + 3 * k;
            r += dmk * input[src];
            g += dmk * input[src + 1];
            b += dmk * input[src + 2];
          }
          const dst = b0 + 3 * m;
          output[dst] = r;
          output[dst + 1] = g;
          output[dst + 2] = b;
        }
      }
      return;
    }
    for (let l = 0; l <= lmax; l++) {
      const d = this.bands[l];
      const w = 2 * l + 1;
      const b0 = l * l * channels;
      for (let m = 0; m < w; m++) {
        for (let ch = 0; ch < channels; ch++) {
          let s = 0;
          for (let k = 0; k < w; k++) s += d[m * w + k] * input[b0 + k * channels + ch];
          output[b0 + m * channels + ch] = s;
        }
      }
    }
  }
}

/** Convenience (allocates): the coefficients rotated by R, [(lmax+1)²][channels]. */
export function rotateCoefficients(r: Mat3, lmax: number, input: ArrayLike<number>, channels = 3): Float64Array {
  const rot = new ShRotation(lmax).setMatrix(r, lmax);
  const out = new Float64Array((lmax + 1) * (lmax + 1) * channels);
  rot.apply(input, out, lmax, channels);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Rotation matrices (rotation.rs `matrix_from_*`, `check_rotation`).

/** Tolerance of {@link checkRotation} on max |RᵀR − I| (entrywise). */
export const ROTATION_TOLERANCE = 1e-6;

/** The identity, row-major. */
export function identityMatrix(): Float64Array {
  return Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
}

/** `out = a · b` (3×3, row-major); `out` may alias neither input. Returns `out`. */
export function multiplyMatrices(a: Mat3, b: Mat3, out: Float64Array = new Float64Array(9)): Float64Array {
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
  return out;
}

/** `out = mᵀ`. Returns `out`. */
export function transposeMatrix(m: Mat3, out: Float64Array = new Float64Array(9)): Float64Array {
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) out[3 * j + i] = m[3 * i + j];
  return out;
}

/**
 * The rotation of a quaternion q = (w, x, y, z) (scalar first), normalized here (any non-zero
 * multiple gives the same rotation; q and −q agree): `v ↦ q v q*`. Zero or non-finite: error.
 */
export function matrixFromQuaternion(q: ArrayLike<number>): Float64Array {
  const norm2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!Number.isFinite(norm2) || norm2 === 0) {
    throw new Error(`a rotation quaternion (w, x, y, z) must be finite and non-zero, got (${q[0]}, ${q[1]}, ${q[2]}, ${q[3]})`);
  }
  // With s = 2/|q|², the unit-quaternion matrix scaled so that |q| need not be 1.
  const s = 2 / norm2;
  const [w, x, y, z] = [q[0], q[1], q[2], q[3]];
  return Float64Array.of(
    1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),
    s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),
    s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y),
  );
}

/**
 * The rotation by `angleRad` about `axis` (normalized here), right-hand rule (Rodrigues):
 * `R = cosθ I + sinθ [k]× + (1 − cosθ) k kᵀ`. Zero/non-finite axis or non-finite angle: error.
 */
export function matrixFromAxisAngle(axis: ArrayLike<number>, angleRad: number): Float64Array {
  const n = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!Number.isFinite(n) || n === 0 || !Number.isFinite(axis[0]) || !Number.isFinite(axis[1]) || !Number.isFinite(axis[2])) {
    throw new Error(`direction (${axis[0]}, ${axis[1]}, ${axis[2]}) cannot be normalized (zero length or not finite)`);
  }
  if (!Number.isFinite(angleRad)) throw new Error(`a rotation angle must be finite, got ${angleRad}`);
  const x = axis[0] / n;
  const y = axis[1] / n;
  const z = axis[2] / n;
  const s = Math.sin(angleRad);
  const c = Math.cos(angleRad);
  const t = 1 - c;
  return Float64Array.of(
    c + t * x * x, t * x * y - s * z, t * x * z + s * y,
    t * x * y + s * z, c + t * y * y, t * y * z - s * x,
    t * x * z - s * y, t * y * z + s * x, c + t * z * z,
  );
}

/**
 * `R = Rz(alpha) · Ry(beta) · Rz(gamma)` (radians, each right-handed about the fixed axis):
 * applied to a vector, gamma about z acts first, then beta about y, then alpha about z.
 */
export function matrixFromEulerZyz(alpha: number, beta: number, gamma: number): Float64Array {
  const sa = Math.sin(alpha), ca = Math.cos(alpha);
  const sb = Math.sin(beta), cb = Math.cos(beta);
  const sc = Math.sin(gamma), cc = Math.cos(gamma);
  return Float64Array.of(
    ca * cb * cc - sa * sc, -ca * cb * sc - sa * cc, ca * sb,
    sa * cb * cc + ca * sc, -sa * cb * sc + ca * cc, sa * sb,
    -sb * cc, sb * sc, cb,
  );
}

/**
 * Check that `m` is a rotation: finite, orthonormal (max |RᵀR − I| ≤ 1e-6) and proper (det +1).
 * Throws an Error naming the problem (the CLI's messages).
 */
export function checkRotation(m: Mat3): void {
  for (let k = 0; k < 9; k++) {
    if (!Number.isFinite(m[k])) throw new Error('the rotation matrix has a NaN or infinite entry');
  }
  let maxDev = 0;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const dot = m[i] * m[j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j];
      maxDev = Math.max(maxDev, Math.abs(dot - (i === j ? 1 : 0)));
    }
  }
  if (maxDev > ROTATION_TOLERANCE) {
    throw new Error(
      `the rotation matrix is not orthonormal (max |RᵀR − I| = ${maxDev.toExponential(3)}, tolerance ${ROTATION_TOLERANCE.toExponential()})`,
    );
  }
  const det =
    m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (det < 0) throw new Error(`the matrix is a reflection (det ${det.toFixed(6)}), not a rotation`);
}
