// Per-frame CPU cost of the viewer's TypeScript: the SH rotation of the light (RotatedLight.rotate:
// setMatrix + apply, RGB) at lmax 0..8, and the glossy CPCA cluster products (cpcaProject) at each
// glossy lmax, with the scene format's default CPCA size (64 clusters, 8 PCA vectors, 1 channel).
// The viewer's own sources are bundled with esbuild and run in node (V8, the engine of the page).
//   node bench/viewer/cpu_cost.mjs [--clusters 64] [--pca 8] [--ms 300] [--json out.json]
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import { VIEWER, esbuild, median, quantile, arg } from './common.mjs';

const CLUSTERS = Number(arg('clusters', 64)), PCA = Number(arg('pca', 8)), MIN_MS = Number(arg('ms', 300));

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shlight-cpu-'));
const out = path.join(tmp, 'cpu.mjs');
await esbuild().build({
  stdin: { contents: 'export { RotatedLight, cpcaProject } from "./lighting"; export { matrixFromEulerZyz } from "./sh/rotation";', resolveDir: path.join(VIEWER, 'src'), loader: 'ts' },
  bundle: true, format: 'esm', platform: 'node', outfile: out, logLevel: 'warning',
});
const { RotatedLight, cpcaProject, matrixFromEulerZyz } = await import(out);

// Time `fn` in batches until MIN_MS are spent; per-call µs of each batch → median and p90.
function time(fn) {
  for (let i = 0; i < 200; i++) fn(i);
  const per = [];
  let spent = 0, i = 0;
  while (spent < MIN_MS || per.length < 15) {
    const reps = 50, t0 = process.hrtime.bigint();
    for (let k = 0; k < reps; k++) fn(i++);
    const dt = Number(process.hrtime.bigint() - t0) / 1e6;
    spent += dt; per.push((dt / reps) * 1000);
  }
  return { median_us: median(per), p90_us: quantile(per, 0.9) };
}

let seed = 12345;
const rnd = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32) * 2 - 1;
const rows = [];
for (let lmax = 0; lmax <= 8; lmax++) {
  const n = (lmax + 1) ** 2;
  const light = new RotatedLight(Float64Array.from({ length: 81 * 3 }, rnd), lmax);
  // A different rotation every frame (what dragging the light does).
  const mats = Array.from({ length: 64 }, (_, k) => matrixFromEulerZyz(0.1 * k, 0.05 * k + 0.2, -0.07 * k));
  const rot = time((i) => light.rotate(mats[i & 63]));
  let cp = null;
  if (lmax >= 1) {
    const g = { n, clusters: CLUSTERS, pca: PCA, clusterData: Float32Array.from({ length: CLUSTERS * (1 + PCA) * n * n }, rnd) };
    const lf = Float32Array.from({ length: n * 3 }, rnd), res = new Float32Array(CLUSTERS * (1 + PCA) * n * 4);
    cp = time(() => cpcaProject(g, lf, res));
  }
  rows.push({ lmax, coefficients: n, rotation: rot, cpca: cp });
}
fs.rmSync(tmp, { recursive: true, force: true });

console.log(`| lmax | coefficients | rotation µs (median / p90) | CPCA products µs (${CLUSTERS} clusters × ${1 + PCA} matrices, median / p90) |`);
console.log('|---:|---:|---:|---:|');
for (const r of rows) console.log(`| ${r.lmax} | ${r.coefficients} | ${r.rotation.median_us.toFixed(2)} / ${r.rotation.p90_us.toFixed(2)} | ${r.cpca ? `${r.cpca.median_us.toFixed(1)} / ${r.cpca.p90_us.toFixed(1)}` : '–'} |`);
const j = arg('json', null);
if (j) fs.writeFileSync(j, JSON.stringify({ clusters: CLUSTERS, pca: PCA, node: process.version, rows }, null, 1));
