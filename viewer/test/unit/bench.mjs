#!/usr/bin/env node
// Timing of the per-frame SH math in node (no assertions): node test/unit/bench.mjs
// Rotation of lmax-8 RGB coefficients (build the band matrices from a new 3×3 matrix every call,
// as every frame does, then apply), the apply alone, and the basis at lmax 8.
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';

const here = dirname(fileURLToPath(import.meta.url));
const entry = `
  export { ShRotation, matrixFromEulerZyz } from ${JSON.stringify(join(here, '../../src/sh/rotation.ts'))};
  export { evalBasis } from ${JSON.stringify(join(here, '../../src/sh/basis.ts'))};
`;
const out = await build({ stdin: { contents: entry, resolveDir: here, loader: 'ts' }, bundle: true, format: 'esm', platform: 'node', write: false, logLevel: 'warning' });
const mod = await import('data:text/javascript;base64,' + Buffer.from(out.outputFiles[0].text).toString('base64'));
const { ShRotation, matrixFromEulerZyz, evalBasis } = mod;

function time(label, calls, f) {
  for (let i = 0; i < Math.min(calls, 20000); i++) f(i); // warm up (JIT)
  const runs = [];
  for (let r = 0; r < 5; r++) {
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < calls; i++) f(i);
    runs.push(Number(process.hrtime.bigint() - t0) / 1e6 / calls);
  }
  runs.sort((a, b) => a - b);
  console.log(`${label}: median ${(runs[2] * 1e3).toFixed(2)} µs per call (best ${(runs[0] * 1e3).toFixed(2)} µs)`);
}

const lmax = 8;
const rot = new ShRotation(lmax);
const input = Float64Array.from({ length: 81 * 3 }, (_, i) => Math.sin(i));
const output = new Float64Array(81 * 3);
const mats = Array.from({ length: 64 }, (_, k) => matrixFromEulerZyz(0.1 * k, 0.05 * k + 0.2, -0.07 * k));
time('rotation lmax 8 RGB, setMatrix + apply (one frame)', 20000, (i) => rot.setMatrix(mats[i & 63]).apply(input, output, lmax, 3));
time('  setMatrix only (Ivanic–Ruedenberg bands 0..8)', 20000, (i) => rot.setMatrix(mats[i & 63]));
time('  apply only (band-block products, 3 channels)', 50000, () => rot.apply(input, output, lmax, 3));
for (const l of [2, 4]) {
  const r = new ShRotation(l);
  time(`rotation lmax ${l} RGB, setMatrix + apply`, 50000, (i) => r.setMatrix(mats[i & 63]).apply(input, output, l, 3));
}
const y = new Float64Array(81);
time('basis lmax 8 at one direction', 200000, (i) => evalBasis(8, 0.6, 0.0, 0.8, y));
