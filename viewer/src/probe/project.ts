/**
 * Projection of an environment map onto the SH basis (crates/maps/src/project.rs, per-texel
 * method): `c_i = Σ_texels L(texel) · y_i(dir(texel)) · Δω(texel)` over the texels with positive
 * weight, every texel at its centre direction, in f64, with the exact solid angles of
 * ./solidAngle.ts. No supersampling (as the CLI). For lat-long maps the CLI defaults to its
 * separable algorithm, which gives the same sum to rounding (~1e-7 relative: f32 partial sums).
 */
import { basisEvaluator, numCoeffs } from '../sh/basis.js';
import { type EnvMap, rowGeometry, totalRows } from './envmap.js';

export interface ProjectOptions {
  /** Rotate the environment first: a light at d moves to R d (row-major 3×3); optional. */
  rotation?: ArrayLike<number>;
  /** Called with the fraction of rows done (0 … 1), at most every `progressEvery` rows. */
  onProgress?: (fraction: number) => void;
  progressEvery?: number;
}

/** Texels per basis batch. */
const CHUNK = 64;

/**
 * The RGB coefficients [(lmax+1)²][3] (row-major) of `map` up to `lmax`, into `out` (allocated
 * if omitted).
 */
export function projectMap(
  map: EnvMap,
  lmax: number,
  options: ProjectOptions = {},
  out: Float64Array = new Float64Array(numCoeffs(lmax) * 3),
): Float64Array {
  const n = numCoeffs(lmax);
  const evalBasis = basisEvaluator(lmax);
  out.fill(0, 0, 3 * n);
  const r = options.rotation;
  const maxWidth = Math.max(...map.images.map((im) => im.width));
  const dirs = new Float64Array(3 * maxWidth);
  const weights = new Float64Array(maxWidth);
  const ybuf = new Float64Array(CHUNK * n);
  const crgb = new Float64Array(CHUNK * 3);
  const total = totalRows(map);
  const every = Math.max(1, options.progressEvery ?? Math.ceil(total / 50));
  let rowsDone = 0;
  const flush = (k: number) => {
    for (let t = 0; t < k; t++) {
      const yo = t * n;
      const cr = crgb[3 * t], cg = crgb[3 * t + 1], cb = crgb[3 * t + 2];
      for (let i = 0; i < n; i++) {
        const y = ybuf[yo + i];
        out[3 * i] += y * cr;
        out[3 * i + 1] += y * cg;
        out[3 * i + 2] += y * cb;
      }
    }
  };
  map.images.forEach((im, img) => {
    const w = im.width;
    const data = im.data;
    for (let y = 0; y < im.height; y++) {
      rowGeometry(map, img, y, dirs, weights);
      let k = 0;
      const rowBase = 3 * y * w;
      for (let x = 0; x < w; x++) {
        const wt = weights[x];
        if (!(wt > 0)) continue;
        let dx = dirs[3 * x], dy = dirs[3 * x + 1], dz = dirs[3 * x + 2];
        if (r) {
          const rx = r[0] * dx + r[1] * dy + r[2] * dz;
          const ry = r[3] * dx + r[4] * dy + r[5] * dz;
          const rz = r[6] * dx + r[7] * dy + r[8] * dz;
          dx = rx; dy = ry; dz = rz;
        }
        evalBasis(dx, dy, dz, ybuf, k * n);
        const p = rowBase + 3 * x;
        crgb[3 * k] = data[p] * wt;
        crgb[3 * k + 1] = data[p + 1] * wt;
        crgb[3 * k + 2] = data[p + 2] * wt;
        if (++k === CHUNK) {
          flush(k);
          k = 0;
        }
      }
      flush(k);
      rowsDone++;
      if (options.onProgress && (rowsDone % every === 0 || rowsDone === total)) options.onProgress(rowsDone / total);
    }
  });
  return out;
}
