// Shared helpers of the unit tests: where the CLI fixtures are, reading them, error measures.
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';

export const FIXTURES = process.env.SHLIGHT_FIXTURES ?? resolve('test/fixtures/out');
export const DATA = process.env.SHLIGHT_DATA ?? resolve('../data');

export interface Manifest {
  basis: { lmax: number; dirs: number[][]; ref: string };
  rotations: { lmax: number; kind: string; value: string; spec: string; input: string; ref: string }[];
  projections: { name: string; file: string | null; files?: string[]; layout: string | null; ref: string; rotation?: string }[];
  windows: { lmax: number; spec: string; base: string; ref: string }[];
}

/** The manifest, or null when the fixtures were not made (no shlight binary). */
export function manifest(): Manifest | null {
  const p = join(FIXTURES, 'manifest.json');
  return existsSync(p) ? (JSON.parse(readFileSync(p, 'utf8')) as Manifest) : null;
}

export const NO_FIXTURES = 'no CLI fixtures (shlight binary missing): run test/fixtures/gen.mjs';

export function readJson<T = any>(name: string): T {
  return JSON.parse(readFileSync(join(FIXTURES, name), 'utf8')) as T;
}

/** The coefficient rows of a coefficient file, flattened row-major. */
export function coeffsOf(file: { coefficients: number[][] }): Float64Array {
  return Float64Array.from(file.coefficients.flat());
}

/**
 * Max over channels of max_i |a_ik − b_ik| / max_i |b_ik|: the error relative to the largest
 * |coefficient| of each channel.
 */
export function relErrPerChannel(a: ArrayLike<number>, b: ArrayLike<number>, channels = 3): number {
  let worst = 0;
  const rows = b.length / channels;
  for (let k = 0; k < channels; k++) {
    let scale = 0;
    for (let i = 0; i < rows; i++) scale = Math.max(scale, Math.abs(b[i * channels + k]));
    for (let i = 0; i < rows; i++) {
      const d = Math.abs(a[i * channels + k] - b[i * channels + k]);
      worst = Math.max(worst, scale > 0 ? d / scale : d);
    }
  }
  return worst;
}

export function maxAbsDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < b.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

export function norm(a: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * a[i];
  return Math.sqrt(s);
}

export function readBytes(path: string): Uint8Array {
  return new Uint8Array(readFileSync(path));
}
