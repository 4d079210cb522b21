// Shared by the viewer benchmarks: paths, esbuild from viewer/node_modules, statistics.
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

export const HERE = path.dirname(fileURLToPath(import.meta.url));
export const REPO = path.resolve(HERE, '..', '..');
export const VIEWER = path.join(REPO, 'viewer');
export const SHLIGHT = process.env.SHLIGHT || path.join(REPO, 'target', 'release', 'shlight');
export const viewerRequire = createRequire(path.join(VIEWER, 'package.json'));
export const esbuild = () => viewerRequire('esbuild');

export function quantile(xs, q) {
  const s = [...xs].sort((a, b) => a - b);
  if (!s.length) return NaN;
  const i = (s.length - 1) * q, lo = Math.floor(i), hi = Math.ceil(i);
  return s[lo] + (s[hi] - s[lo]) * (i - lo);
}
export const median = (xs) => quantile(xs, 0.5);

export function arg(name, dflt) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : dflt;
}
