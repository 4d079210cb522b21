/**
 * Windows against ringing (crates/sh/src/window.rs), clamped-cosine and Phong zonal factors
 * (crates/sh/src/zonal.rs), and the automatic exposure of `shlight render` (crates/render/src/
 * figures.rs `auto_exposure`).
 *
 * A window multiplies band l by h_l (h_0 = 1, so the mean is kept): c'_lm = h_l c_lm. Being zonal
 * it commutes with rotation, so the viewer applies it after rotating (or folds it into Â_l).
 *
 * Specs, as the CLI's `--window SPEC` takes them (case-insensitive):
 *   none | hanning[:w=W] | lanczos[:w=W] | sinc4[:w=W] | gaussian[:t=T] | laplacian[:lambda=L]
 *   | dering | dering:family=F
 * A bare family name is the family's default for the lmax at hand ({@link defaultWindow}).
 */

export type WindowFamily = 'hanning' | 'lanczos' | 'gaussian' | 'sinc4' | 'laplacian';

export const WINDOW_FAMILIES: readonly WindowFamily[] = ['hanning', 'lanczos', 'gaussian', 'sinc4', 'laplacian'];

/** A fixed window: `none`, or a family with its parameter (w, t or lambda). */
export type Window = { family: 'none' } | { family: WindowFamily; param: number };

/** A parsed `--window` spec. */
export type WindowSpec =
  | { kind: 'fixed'; window: Window }
  | { kind: 'default'; family: WindowFamily }
  | { kind: 'dering'; family: WindowFamily };

export const NO_WINDOW: Window = { family: 'none' };

/** Whether the family removes bands l ≥ w outright (Hanning, Lanczos, sinc⁴). */
export function hasCutoff(family: WindowFamily): boolean {
  return family === 'hanning' || family === 'lanczos' || family === 'sinc4';
}

/** The name of the family's strength parameter in specs: w, t or lambda. */
export function parameterName(family: WindowFamily): 'w' | 't' | 'lambda' {
  return hasCutoff(family) ? 'w' : family === 'gaussian' ? 't' : 'lambda';
}

function sinc(x: number): number {
  return x === 0 ? 1 : Math.sin(x) / x;
}

/**
 * The factor of band l (h_0 = 1 for every window):
 *   hanning  ½(1 + cos(π l/w)) for l < w, else 0;   lanczos  sinc(π l/w) for l < w, else 0;
 *   sinc4    sinc(π l/w)⁴ for l < w, else 0;         gaussian exp(−t l(l+1));
 *   laplacian 1/(1 + λ l²(l+1)²) (Sloan's: minimizes ∫|f_h − f|² + λ∫|∇²f_h|² per coefficient).
 */
export function windowFactor(window: Window, l: number): number {
  if (l === 0 || window.family === 'none') return 1;
  const p = window.param;
  switch (window.family) {
    case 'hanning':
      return l < p ? 0.5 * (1 + Math.cos((Math.PI * l) / p)) : 0;
    case 'lanczos':
      return l < p ? sinc((Math.PI * l) / p) : 0;
    case 'sinc4': {
      if (!(l < p)) return 0;
      const s = sinc((Math.PI * l) / p);
      return s * s * s * s;
    }
    case 'gaussian':
      return Math.exp(-p * l * (l + 1));
    case 'laplacian': {
      const q = l * (l + 1);
      return 1 / (1 + p * q * q);
    }
  }
}

/** The factors h_0 … h_lmax into `out` (caller-owned, ≥ lmax+1 values; allocated if omitted). */
export function windowFactors(window: Window, lmax: number, out: Float64Array = new Float64Array(lmax + 1)): Float64Array {
  for (let l = 0; l <= lmax; l++) out[l] = windowFactor(window, l);
  return out;
}

/**
 * The family's default for coefficients of degree lmax (what a bare name means): cutoff families
 * w = lmax + 1 (keeps every band); Gaussian and Laplacian damp band lmax exactly as much as the
 * default Hanning does, h_lmax = ½(1 + cos(π lmax/(lmax+1))):
 * t = −ln h_lmax / (lmax(lmax+1)), λ = (1/h_lmax − 1)/(lmax(lmax+1))² (0 at lmax 0).
 */
export function defaultWindow(family: WindowFamily, lmax: number): Window {
  if (hasCutoff(family)) return { family, param: lmax + 1 };
  if (lmax === 0) return { family, param: 0 };
  const top = windowFactor({ family: 'hanning', param: lmax + 1 }, lmax);
  const q = lmax * (lmax + 1);
  return family === 'gaussian' ? { family, param: -Math.log(top) / q } : { family, param: (1 / top - 1) / (q * q) };
}

/** A number as Rust's `f64` Display prints it (shortest round-trip, never an exponent). */
export function rustFloatString(x: number): string {
  if (!Number.isFinite(x)) return x > 0 ? 'inf' : x < 0 ? '-inf' : 'NaN';
  const s = String(x);
  const e = s.indexOf('e');
  if (e < 0) return s;
  // Expand d.ddde±N into plain decimal digits.
  const neg = s.startsWith('-');
  const mant = s.slice(neg ? 1 : 0, e);
  const exp = Number(s.slice(e + 1));
  const dot = mant.indexOf('.');
  const digits = mant.replace('.', '');
  const intLen = (dot < 0 ? mant.length : dot) + exp;
  let out: string;
  if (intLen <= 0) out = '0.' + '0'.repeat(-intLen) + digits;
  else if (intLen >= digits.length) out = digits + '0'.repeat(intLen - digits.length);
  else out = digits.slice(0, intLen) + '.' + digits.slice(intLen);
  return (neg ? '-' : '') + out;
}

/** `none` or `family:param=value`, as the CLI records a window (`"window"` key of project). */
export function windowToString(window: Window): string {
  if (window.family === 'none') return 'none';
  return `${window.family}:${parameterName(window.family)}=${rustFloatString(window.param)}`;
}

const SPEC_GRAMMAR =
  'expected none, hanning[:w=W], lanczos[:w=W], sinc4[:w=W], gaussian[:t=T], laplacian[:lambda=L], dering or dering:family=FAMILY';

function badSpec(spec: string, why: string): Error {
  return new Error(`bad window spec "${spec}": ${why}; ${SPEC_GRAMMAR}`);
}

function nameToFamily(name: string): WindowFamily | null {
  const n = name.trim();
  return (WINDOW_FAMILIES as readonly string[]).includes(n) ? (n as WindowFamily) : null;
}

/** What Rust's f64 parse accepts. */
function parseRustFloat(t: string): number | null {
  if (!/^[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf|infinity|nan)$/i.test(t)) return null;
  const low = t.toLowerCase().replace(/^\+/, '');
  if (low === 'inf' || low === 'infinity') return Infinity;
  if (low === '-inf' || low === '-infinity') return -Infinity;
  if (low.endsWith('nan')) return NaN;
  return Number(t);
}

/** Check a window's parameter: w finite and > 0; t and lambda finite and ≥ 0. */
export function validateWindow(window: Window): void {
  if (window.family === 'none') return;
  const p = window.param;
  const cut = hasCutoff(window.family);
  const ok = Number.isFinite(p) && (cut ? p > 0 : p >= 0);
  if (!ok) {
    throw new Error(
      `the ${window.family} window's parameter ${parameterName(window.family)} must be ${cut ? 'finite and > 0' : 'finite and >= 0'}, got ${rustFloatString(p)}`,
    );
  }
}

/** Parse a fixed window (`none` or `family:param=value`), as Rust's `Window::from_str`. */
export function parseWindow(s: string): Window {
  const spec = s.trim().toLowerCase();
  if (spec === 'none') return NO_WINDOW;
  const colon = spec.indexOf(':');
  if (colon < 0) {
    const f = nameToFamily(spec);
    throw badSpec(s, f ? `a fixed window needs its parameter, e.g. ${f}:${parameterName(f)}=3` : 'unknown window');
  }
  const name = spec.slice(0, colon);
  const param = spec.slice(colon + 1);
  if (name.trim() === 'none') throw badSpec(s, 'none takes no parameter');
  const family = nameToFamily(name);
  if (!family) throw badSpec(s, `unknown window "${name}"`);
  const eq = param.indexOf('=');
  if (eq < 0) throw badSpec(s, `expected ${parameterName(family)}=VALUE after the colon`);
  const key = param.slice(0, eq).trim();
  const value = param.slice(eq + 1).trim();
  if (key !== parameterName(family)) {
    throw badSpec(s, `the ${family} window takes the parameter ${parameterName(family)}, not "${key}"`);
  }
  const p = parseRustFloat(value);
  if (p === null) throw badSpec(s, `"${value}" is not a number`);
  const window: Window = { family, param: p };
  try {
    validateWindow(window);
  } catch (e) {
    throw badSpec(s, (e as Error).message);
  }
  return window;
}

/** Parse a `--window` spec (grammar in the module docs), as Rust's `WindowSpec::from_str`. */
export function parseWindowSpec(s: string): WindowSpec {
  const spec = s.trim().toLowerCase();
  if (spec === 'dering') return { kind: 'dering', family: 'laplacian' };
  if (spec.startsWith('dering:')) {
    const rest = spec.slice('dering:'.length);
    const eq = rest.indexOf('=');
    const [key, value] = eq < 0 ? [rest, ''] : [rest.slice(0, eq), rest.slice(eq + 1)];
    if (key.trim() !== 'family') throw badSpec(s, 'dering takes only family=FAMILY');
    const family = nameToFamily(value);
    if (!family) throw badSpec(s, `unknown window family "${value.trim()}"`);
    return { kind: 'dering', family };
  }
  const family = nameToFamily(spec);
  if (family) return { kind: 'default', family };
  return { kind: 'fixed', window: parseWindow(s) };
}

/**
 * The window a non-dering spec means for coefficients of degree lmax (a default resolved).
 * For a dering spec use `dering()` (sh/dering.ts), which needs the coefficients.
 */
export function resolveWindow(spec: WindowSpec, lmax: number): Window {
  switch (spec.kind) {
    case 'fixed':
      return spec.window;
    case 'default':
      return defaultWindow(spec.family, lmax);
    case 'dering':
      throw new Error('a dering window depends on the coefficients: use dering()');
  }
}

/** Multiply band l of `coeffs` ([(lmax+1)²][channels]) by `factors[l]`, in place. */
export function scaleBands(coeffs: Float64Array | Float32Array, lmax: number, channels: number, factors: ArrayLike<number>): void {
  for (let l = 0; l <= lmax; l++) {
    const h = factors[l];
    for (let i = l * l * channels; i < (l + 1) * (l + 1) * channels; i++) coeffs[i] *= h;
  }
}

// ---------------------------------------------------------------------------------------------
// Zonal factors (crates/sh/src/zonal.rs).

/** Λ_l = √(4π/(2l+1)). */
export function lambda(l: number): number {
  return Math.sqrt((4 * Math.PI) / (2 * l + 1));
}

/**
 * I_l(s) = ∫_0^1 t^s P_l(t) dt, l = 0 … lmax (s > −1), by the overflow-free recurrence
 * I_l = (s − l + 2)/(s + l + 1) I_{l−2}, I_0 = 1/(s+1), I_1 = 1/(s+2).
 */
export function momentsPowerLegendre(s: number, lmax: number, out: Float64Array = new Float64Array(lmax + 1)): Float64Array {
  if (!(s > -1) || !Number.isFinite(s)) throw new Error(`the exponent must be finite and > -1, got ${s}`);
  out[0] = 1 / (s + 1);
  if (lmax >= 1) out[1] = 1 / (s + 2);
  for (let l = 2; l <= lmax; l++) out[l] = ((s - l + 2) / (s + l + 1)) * out[l - 2];
  return out;
}

/**
 * Â_l of the clamped cosine, l = 0 … lmax: 2π ∫_0^1 t P_l(t) dt, so Â_0 = π, Â_1 = 2π/3,
 * Â_2 = π/4, odd l > 1 vanish, Â_4 = −π/24, Â_6 = π/64. Irradiance E_lm = Â_l L_lm.
 */
export function clampedCosineFactors(lmax: number, out: Float64Array = new Float64Array(lmax + 1)): Float64Array {
  momentsPowerLegendre(1, lmax, out);
  for (let l = 0; l <= lmax; l++) out[l] *= 2 * Math.PI;
  return out;
}

/** Convolution factors of the normalized Phong lobe (s+1)/(2π) cos^s: (s+1) ∫_0^1 t^s P_l dt. */
export function phongFactors(s: number, lmax: number, out: Float64Array = new Float64Array(lmax + 1)): Float64Array {
  momentsPowerLegendre(s, lmax, out);
  for (let l = 0; l <= lmax; l++) out[l] *= s + 1;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Exposure (crates/render/src/figures.rs).

/** Rec. 709 luminance weights. */
export const LUMINANCE = [0.2126, 0.7152, 0.0722] as const;
/** The linear value the mean radiance is mapped to by {@link autoExposure}. */
export const AUTO_EXPOSURE_KEY = 0.4;

/** Mean radiance (luminance) of an environment: c_00 / (2√π) (RGB: luminance of c_00). */
export function meanLuminance(coeffs: ArrayLike<number>, channels = 3): number {
  const l = channels === 3 ? LUMINANCE[0] * coeffs[0] + LUMINANCE[1] * coeffs[1] + LUMINANCE[2] * coeffs[2] : coeffs[0];
  return l / (2 * Math.sqrt(Math.PI));
}

/**
 * Exposure in stops mapping the mean radiance to 0.4: log2(0.4 / mean luminance), rounded to
 * f32 as the Rust function returns it; 0 for a black (or non-finite) environment.
 */
export function autoExposure(coeffs: ArrayLike<number>, channels = 3): number {
  const m = meanLuminance(coeffs, channels);
  return m > 0 && Number.isFinite(m) ? Math.fround(Math.log2(AUTO_EXPOSURE_KEY / m)) : 0;
}
