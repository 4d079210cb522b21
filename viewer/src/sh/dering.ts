/**
 * Automatic deringing and the sphere minimum of an SH function, a port of crates/sh/src/window.rs
 * (`dering`, `sphere_minimum`), same constants and steps, so the window chosen is the CLI's.
 *
 * dering picks, within one family, the *least* smoothing window whose reconstruction is
 * non-negative on the whole sphere, for every channel at once:
 *  1. certify a strongest window by a bound alone (w = 1 for the cutoff families; for Gaussian
 *     and Laplacian the parameter where Σ_l h_l B_l ≤ m0/2, B_l = √((2l+1)/4π)‖c_l‖);
 *  2. scan the strength geometrically (4 steps per octave, 40 octaves) on a Fibonacci lattice of
 *     16 (lmax+1)² points, a pass confirmed by Newton refinement of the lowest points; bisect
 *     between the first pass and the last failure to 1e-5 relative, keeping the passing end;
 *  3. step 0.1 % stronger, round to 5 significant digits toward stronger, verify on a 4× denser
 *     turned lattice; on failure resume beyond it (4 tries), else use the certified window.
 * Coefficients are [(lmax+1)²][channels] row-major, f64.
 */
import { evalBasis, numCoeffs } from './basis.js';
import { type Window, type WindowFamily, NO_WINDOW, hasCutoff, scaleBands, windowFactors } from './window.js';

const SEARCH_POINTS_PER_COEFF = 16;
const VERIFY_POINTS_PER_COEFF = 64;
const VERIFY_PHASE = 1.0;
const CANDIDATES = 8;
const FD_STEP = 1e-4;
const MAX_NEWTON_STEPS = 60;
const NONNEG_TOLERANCE = 1e-9;
const SCAN_PER_OCTAVE = 4;
const SCAN_OCTAVES = 40;
const BISECT_REL = 1e-5;
const SAFETY_STEP = 1e-3;
const ROUND_DIGITS = 5;
const MAX_SEARCHES = 4;

type Vec3 = [number, number, number];

/** `a^b` for integer b as LLVM's powi (compiler-rt __powidf2: repeated squaring, 1/r for b < 0). */
function powi(a: number, b: number): number {
  const recip = b < 0;
  let r = 1;
  for (;;) {
    if (b & 1) r *= a;
    b = Math.trunc(b / 2);
    if (b === 0) break;
    a *= a;
  }
  return recip ? 1 / r : r;
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** n near-equal-area directions: z uniform in (−1, 1), azimuths a golden angle apart, + phase. */
function fibonacciSphere(n: number, phase: number): Vec3[] {
  const golden = Math.PI * (3 - Math.sqrt(5));
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) {
    const z = 1 - (2 * i + 1) / n;
    const r = Math.sqrt(Math.max(1 - z * z, 0));
    const phi = golden * i + phase;
    out.push([r * Math.cos(phi), r * Math.sin(phi), z]);
  }
  return out;
}

interface Coeffs {
  lmax: number;
  channels: number;
  data: ArrayLike<number>;
}

/** Σ_l h_l Σ_m c^k_lm y_lm(dir); `y` scratch of (lmax+1)². */
function evalWindowed(c: Coeffs, k: number, h: ArrayLike<number>, d: Vec3, y: Float64Array): number {
  evalBasis(c.lmax, d[0], d[1], d[2], y);
  let total = 0;
  for (let l = 0; l <= c.lmax; l++) {
    let s = 0;
    for (let i = l * l; i < (l + 1) * (l + 1); i++) s += c.data[i * c.channels + k] * y[i];
    total += h[l] * s;
  }
  return total;
}

function tangentBasis(d: Vec3): [Vec3, Vec3] {
  const a: Vec3 = Math.abs(d[0]) < 0.6 ? [1, 0, 0] : [0, 1, 0];
  const p = dot(a, d);
  let e1: Vec3 = [a[0] - p * d[0], a[1] - p * d[1], a[2] - p * d[2]];
  const n = Math.sqrt(dot(e1, e1));
  e1 = [e1[0] / n, e1[1] / n, e1[2] / n];
  const e2: Vec3 = [d[1] * e1[2] - d[2] * e1[1], d[2] * e1[0] - d[0] * e1[2], d[0] * e1[1] - d[1] * e1[0]];
  return [e1, e2];
}

/**
 * Newton steps in the tangent plane from `start` (finite differences, Levenberg–Marquardt shift
 * μ = max(0, 10⁻³‖H‖ − λ_min(H)), steps capped at `radius` and halved until the value drops).
 */
function refine(c: Coeffs, k: number, h: ArrayLike<number>, start: Vec3, radius: number, y: Float64Array): [number, Vec3] {
  const step = FD_STEP / (c.lmax + 1);
  let d = start;
  let fd = evalWindowed(c, k, h, d, y);
  for (let it = 0; it < MAX_NEWTON_STEPS; it++) {
    const [e1, e2] = tangentBasis(d);
    const at = (a: number, b: number): Vec3 => {
      const v: Vec3 = [d[0] + a * e1[0] + b * e2[0], d[1] + a * e1[1] + b * e2[1], d[2] + a * e1[2] + b * e2[2]];
      const n = Math.sqrt(dot(v, v));
      return [v[0] / n, v[1] / n, v[2] / n];
    };
    const f = (a: number, b: number) => evalWindowed(c, k, h, at(a, b), y);
    const fpx = f(step, 0), fmx = f(-step, 0), fpy = f(0, step), fmy = f(0, -step);
    const fpp = f(step, step), fmm = f(-step, -step), fpm = f(step, -step), fmp = f(-step, step);
    const g = [(fpx - fmx) / (2 * step), (fpy - fmy) / (2 * step)];
    const hxx = (fpx - 2 * fd + fmx) / (step * step);
    const hyy = (fpy - 2 * fd + fmy) / (step * step);
    const hxy = (fpp - fpm - fmp + fmm) / (4 * step * step);
    if (g[0] === 0 && g[1] === 0) break;
    const mean = 0.5 * (hxx + hyy);
    const dev = Math.sqrt(0.25 * (hxx - hyy) ** 2 + hxy * hxy);
    const norm = Math.sqrt(hxx * hxx + hyy * hyy + 2 * hxy * hxy);
    const mu = Math.max(1e-3 * norm - (mean - dev), 0);
    const a = hxx + mu, b = hxy, cc = hyy + mu;
    const det = a * cc - b * b;
    let delta: [number, number];
    if (det > 0 && norm > 0) {
      delta = [-(cc * g[0] - b * g[1]) / det, -(a * g[1] - b * g[0]) / det];
    } else {
      const gn = Math.sqrt(g[0] * g[0] + g[1] * g[1]);
      delta = [(-g[0] / gn) * radius, (-g[1] / gn) * radius];
    }
    const len = Math.sqrt(delta[0] * delta[0] + delta[1] * delta[1]);
    if (len > radius) delta = [(delta[0] * radius) / len, (delta[1] * radius) / len];
    let moved = false;
    for (let s = 0; s < 40; s++) {
      const cand = at(delta[0], delta[1]);
      const fc = evalWindowed(c, k, h, cand, y);
      if (fc < fd) {
        d = cand;
        fd = fc;
        moved = true;
        break;
      }
      delta = [0.5 * delta[0], 0.5 * delta[1]];
    }
    if (!moved || Math.min(len, radius) < 1e-11) break;
  }
  return [fd, d];
}

/** Each band's contribution to each channel at a fixed lattice: F_l^k(s) = Σ_m c^k_lm y_lm(s). */
class MinimumSearch {
  readonly dirs: Vec3[];
  /** bandSums[(p·channels + k)·(lmax+1) + l] */
  readonly bandSums: Float64Array;
  readonly spacing: number;
  private readonly y: Float64Array;

  constructor(readonly c: Coeffs, pointsPerCoeff: number, phase: number) {
    const n = numCoeffs(c.lmax);
    const ch = c.channels;
    const bands = c.lmax + 1;
    const count = Math.max(pointsPerCoeff * n, 64);
    this.dirs = fibonacciSphere(count, phase);
    this.bandSums = new Float64Array(count * ch * bands);
    this.y = new Float64Array(n);
    const y = this.y;
    this.dirs.forEach((d, p) => {
      evalBasis(c.lmax, d[0], d[1], d[2], y);
      const o = p * ch * bands;
      for (let l = 0; l < bands; l++) {
        for (let i = l * l; i < (l + 1) * (l + 1); i++) {
          for (let k = 0; k < ch; k++) this.bandSums[o + k * bands + l] += c.data[i * ch + k] * y[i];
        }
      }
    });
    this.spacing = Math.sqrt((4 * Math.PI) / count);
  }

  gridValues(k: number, h: ArrayLike<number>): Float64Array {
    const ch = this.c.channels;
    const bands = this.c.lmax + 1;
    const out = new Float64Array(this.dirs.length);
    for (let p = 0; p < this.dirs.length; p++) {
      const o = (p * ch + k) * bands;
      let s = 0;
      for (let l = 0; l < bands; l++) s += this.bandSums[o + l] * h[l];
      out[p] = s;
    }
    return out;
  }

  minimum(k: number, h: ArrayLike<number>, values: Float64Array): [number, Vec3] {
    const order = Array.from(values.keys()).sort((a, b) => values[a] - values[b]);
    const minCos = Math.cos(2 * this.spacing);
    const starts: Vec3[] = [];
    for (const p of order) {
      const d = this.dirs[p];
      if (starts.every((s) => dot(s, d) < minCos)) {
        starts.push(d);
        if (starts.length === CANDIDATES) break;
      }
    }
    let best: [number, Vec3] | null = null;
    for (const s of starts) {
      const r = refine(this.c, k, h, s, this.spacing, this.y);
      if (best === null || r[0] < best[0]) best = r;
    }
    return best!;
  }

  passes(h: ArrayLike<number>, tolerance: number[]): boolean {
    const ch = this.c.channels;
    const values = Array.from({ length: ch }, (_, k) => this.gridValues(k, h));
    for (let k = 0; k < ch; k++) for (const v of values[k]) if (!(v >= -tolerance[k])) return false;
    for (let k = 0; k < ch; k++) if (!(this.minimum(k, h, values[k])[0] >= -tolerance[k])) return false;
    return true;
  }

  minima(h: ArrayLike<number>): number[] {
    return Array.from({ length: this.c.channels }, (_, k) => this.minimum(k, h, this.gridValues(k, h))[0]);
  }
}

/**
 * The minimum over the sphere of channel `channel` of `coeffs` ([(lmax+1)²][channels]) and a
 * unit direction where it is reached (lattice of 64 (lmax+1)² points + Newton refinement).
 */
export function sphereMinimum(lmax: number, channels: number, coeffs: ArrayLike<number>, channel: number): [number, Vec3] {
  const c = { lmax, channels, data: coeffs };
  const search = new MinimumSearch(c, VERIFY_POINTS_PER_COEFF, VERIFY_PHASE);
  const h = new Float64Array(lmax + 1).fill(1);
  return search.minimum(channel, h, search.gridValues(channel, h));
}

/** Per channel the mean m0 = c00 y00 and band bounds B_l = √((2l+1)/4π)‖c_l‖. */
function channelBounds(c: Coeffs): { mean: number[]; band: number[][] } {
  const y00 = 0.5 / Math.sqrt(Math.PI);
  const mean: number[] = [];
  const band: number[][] = [];
  for (let k = 0; k < c.channels; k++) {
    mean.push(c.data[k] * y00);
    const b = new Array<number>(c.lmax + 1).fill(0);
    for (let l = 1; l <= c.lmax; l++) {
      let e = 0;
      for (let i = l * l; i < (l + 1) * (l + 1); i++) e += c.data[i * c.channels + k] ** 2;
      b[l] = Math.sqrt((2 * l + 1) / (4 * Math.PI)) * Math.sqrt(e);
    }
    band.push(b);
  }
  return { mean, band };
}

function windowAt(family: WindowFamily, p: number): Window {
  return { family, param: hasCutoff(family) ? 1 / p : p };
}

function strengthOf(w: Window): number {
  if (w.family === 'none') return 0;
  return hasCutoff(w.family) ? 1 / w.param : w.param;
}

function strongest(family: WindowFamily, bounds: { mean: number[]; band: number[][] }): number {
  if (hasCutoff(family)) return 1;
  let p = 0;
  bounds.mean.forEach((m0, k) => {
    const band = bounds.band[k];
    const total = band.reduce((s, v) => s + v, 0);
    if (total === 0) return;
    if (m0 <= 0) {
      throw new Error(
        `channel ${k} has zero mean but varies, so only a window that removes every band above 0 makes it non-negative; the ${family} family never does (use hanning, lanczos or sinc4)`,
      );
    }
    let pk: number;
    if (family === 'gaussian') pk = 0.5 * Math.log((2 * total) / m0);
    else {
      let weighted = 0;
      for (let l = 1; l < band.length; l++) weighted += band[l] / powi(l * (l + 1), 2);
      pk = (2 * weighted) / m0;
    }
    p = Math.max(p, pk);
  });
  return p;
}

function roundStronger(w: Window): Window {
  if (w.family === 'none' || w.param <= 0) return w;
  const p = w.param;
  const scale = powi(10, ROUND_DIGITS - 1 - Math.floor(Math.log10(p)));
  return { family: w.family, param: hasCutoff(w.family) ? Math.floor(p * scale) / scale : Math.ceil(p * scale) / scale };
}

function weakestPassing(weakerThan: number, pMax: number, passes: (p: number) => boolean): number {
  let fail = weakerThan;
  let pass = pMax;
  for (let step = SCAN_PER_OCTAVE * SCAN_OCTAVES; step >= 0; step--) {
    const p = pMax * Math.pow(2, -step / SCAN_PER_OCTAVE);
    if (p <= weakerThan) continue;
    if (step === 0 || passes(p)) {
      pass = p;
      break;
    }
    fail = p;
  }
  while (pass - fail > BISECT_REL * pass) {
    const mid = 0.5 * (fail + pass);
    if (passes(mid)) pass = mid;
    else fail = mid;
  }
  return pass;
}

export interface DeringResult {
  /** The window applied (`none` when the input was already non-negative). */
  window: Window;
  /** The windowed coefficients (a new array). */
  coeffs: Float64Array;
  minBefore: number[];
  minAfter: number[];
}

/**
 * Automatic deringing of `coeffs` ([(lmax+1)²][channels]) with a window of `family` (the CLI's
 * `--window dering[:family=F]`, default family laplacian). Throws on NaN/Inf input, a channel
 * with a negative mean, or a zero-mean varying channel with Gaussian/Laplacian.
 * Cost: O(lmax⁴) lattices, then O(lmax) per lattice point per trial (~0.1–1 s at lmax 8 in JS).
 */
export function dering(lmax: number, channels: number, coeffs: ArrayLike<number>, family: WindowFamily = 'laplacian'): DeringResult {
  const n = numCoeffs(lmax) * channels;
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(coeffs[i])) throw new Error('cannot dering coefficients that are NaN or infinite');
  }
  const c: Coeffs = { lmax, channels, data: coeffs };
  const bounds = channelBounds(c);
  const tolerance = bounds.mean.map((m, k) => NONNEG_TOLERANCE * (Math.abs(m) + bounds.band[k].reduce((s, v) => s + v, 0)));
  const verify = new MinimumSearch(c, VERIFY_POINTS_PER_COEFF, VERIFY_PHASE);
  const minBefore = verify.minima(windowFactors(NO_WINDOW, lmax));
  const applied = (w: Window) => {
    const out = Float64Array.from({ length: n }, (_, i) => coeffs[i]);
    scaleBands(out, lmax, channels, windowFactors(w, lmax));
    return out;
  };
  if (minBefore.every((m, k) => m >= -tolerance[k])) {
    return { window: NO_WINDOW, coeffs: applied(NO_WINDOW), minBefore, minAfter: minBefore.slice() };
  }
  const negative = bounds.mean.findIndex((m) => m < 0);
  if (negative >= 0) {
    throw new Error(
      `channel ${negative} has a negative mean (c00 = ${coeffs[negative]}); no window changes the mean, so none can make it non-negative`,
    );
  }
  const pMax = strongest(family, bounds);
  const search = new MinimumSearch(c, SEARCH_POINTS_PER_COEFF, 0);
  let grid = search;
  let weakerThan = 0;
  for (let s = 0; s < MAX_SEARCHES; s++) {
    const p = weakestPassing(weakerThan, pMax, (q) => grid.passes(windowFactors(windowAt(family, q), lmax), tolerance));
    const window = roundStronger(windowAt(family, Math.min(p * (1 + SAFETY_STEP), pMax)));
    const minAfter = verify.minima(windowFactors(window, lmax));
    if (minAfter.every((m) => m >= 0)) return { window, coeffs: applied(window), minBefore, minAfter };
    weakerThan = strengthOf(window);
    grid = verify;
  }
  const window = windowAt(family, pMax);
  return { window, coeffs: applied(window), minBefore, minAfter: verify.minima(windowFactors(window, lmax)) };
}
