// The viewer's frame against `shlight render` of the same view: reference PFM (linear, no
// quantization) with the same exposure applied and clamped, coverage eroded by 2 px.
import path from 'node:path';
import fs from 'node:fs';
import { shlight } from './server.mjs';
import { grab } from './browser.mjs';
import { renderArgs } from './scene.mjs';
import { linearFromPng, readPfm, exposeClamp, maskFromCoverage, erode, maskCount, compareImages, writeMaskPng, luminance, ONE_CODE } from './image.mjs';

export const TOLERANCE = 0.01;

/// Render the reference (PFM + coverage + PNG), grab the viewer, compare. `setup` runs in the page
/// before the grab (mode, camera, exposure, rotation…). Returns the statistics and file paths.
export async function matchRender(page, { out, name, mesh, light, mode, camera, exposure, rotate = null, albedo = null, setup, scene = null, afterSetup = null }) {
  const base = path.join(out, name);
  const args = renderArgs(mesh, light, mode, { camera, rotate, albedo, brdf: scene?.shrm?.brdf, phong: scene?.glossy?.phong });
  await shlight(['render', ...args, '--coverage', `${base}_coverage.png`, '-o', `${base}_ref.pfm`]);
  await shlight(['render', ...args, '--exposure', String(exposure), '-o', `${base}_ref.png`]);
  await page.evaluate(setup.fn, setup.arg);
  if (afterSetup) await afterSetup(page);
  const shot = await grab(page, `${base}_viewer.png`);
  const a = linearFromPng(shot);
  const b = exposeClamp(readPfm(`${base}_ref.pfm`), exposure);
  const cov = maskFromCoverage(`${base}_coverage.png`);
  // Interior: covered and front-facing (the reference is exactly 0 only on back faces, which both
  // renderers draw black), eroded by 2 px, so silhouettes and front/back-face boundaries, where the
  // two rasterizers may pick different triangles, are left out.
  const yb = luminance(b);
  const front = { ...cov, data: cov.data.map((v, k) => (v && yb[k] > 0 ? 1 : 0)) };
  const interior = erode(front, 2);
  writeMaskPng(interior, `${base}_interior.png`);
  const stats = compareImages(a, b, interior, { minRef: ONE_CODE });
  // The same against the reference's own 8-bit PNG (both sides quantized), and `shlight compare`'s view.
  const png = compareImages(a, linearFromPng(`${base}_ref.png`), interior, { minRef: ONE_CODE });
  let cli = null;
  try {
    const r = await shlight(['compare', `${base}_viewer.png`, `${base}_ref.png`, '--mask', `${base}_interior.png`, '--range', '0.05', '-o', `${base}_diff.png`]);
    cli = JSON.parse(r.stdout);
  } catch (e) { cli = { error: e.message }; }
  const result = { name, mode, rotate, exposure, covered: maskCount(cov), front: maskCount(front), interior: maskCount(interior), vsPfm: stats, vsPng: png, cli: cli && { mean_rel: cli.mean_rel ?? cli.mean_relative_error, max_rel: cli.max_rel }, args: args.join(' ') };
  fs.writeFileSync(`${base}_stats.json`, JSON.stringify(result, null, 1));
  return result;
}

// Relative error of the luminance, |Ya − Yb| / max(Yb, one 8-bit code in linear (3.0e-4)): the
// definition of `shlight compare`, floored where an 8-bit image holds no relative precision.
// The asserted figure is against `shlight render`'s own PNG (same exposure, clamp tone map, 8-bit
// sRGB: what the issue compares); the linear PFM (exposed and clamped, unquantized) is reported too.
export function describe(r) {
  return `${r.name}: mean rel ${(100 * r.vsPng.meanRel).toFixed(3)}% vs the CLI's PNG (${(100 * r.vsPfm.meanRel).toFixed(3)}% vs its linear PFM), max ${(100 * r.vsPng.maxRel).toFixed(1)}% at ${r.vsPng.maxAt}, ${(100 * r.vsPng.fracOver1pct).toFixed(1)}% of ${r.interior} interior px over 1%, mean ${r.vsPng.meanLsb.toFixed(2)} LSB`;
}
