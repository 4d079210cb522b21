// Pixel comparison of two viewer bundles on one exported scene (a check while optimizing: the same
// state drawn by both, canvas pixels read back, per-mode mean / max absolute 8-bit difference).
//   node bench/viewer/compare_dists.mjs SCENE_DIR A_DIST B_DIST [--size 256] [--cases mode:lmax:bg[:r/g/b albedo],...]
//        [--rots 'axis-angle:0,1,0,0;…']
import fs from 'node:fs';
import path from 'node:path';
import { VIEWER, arg } from './common.mjs';
import { launch } from '../../viewer/test/e2e/lib/browser.mjs';
import { staticServer } from '../../viewer/test/e2e/lib/server.mjs';

const [scene, A, B] = process.argv.slice(2, 5).map((p) => path.resolve(p));
const SIZE = Number(arg('size', 256));
const CASES = arg('cases', 'irradiance:2:black,irradiance:8:black,unshadowed:4:black,shadowed:8:black,interreflected:4:black,glossy:4:black,shrm:null:black,environment:8:sh,environment:4:sh,environment:8:env,shadowed:4:sh')
  .split(',').map((c) => { const [m, l, bg, alb] = c.split(':'); return { mode: m, lmax: l === 'null' ? null : Number(l), bg, albedo: alb ? alb.split('/').map(Number) : null }; });
const overlay = (d) => {
  const html = fs.existsSync(path.join(d, 'index.html')) ? path.join(d, 'index.html') : path.join(VIEWER, 'index.html');
  return { '/': html, '/index.html': html, '/viewer.js': path.join(d, 'viewer.js'), '/worker.js': path.join(d, 'worker.js') };
};
const browser = await launch();
const ctx = await browser.newContext({ deviceScaleFactor: 1, viewport: { width: SIZE + 400, height: SIZE + 200 } });
const pages = [];
for (const d of [A, B]) {
  const w = await staticServer(scene, overlay(d));
  const p = await ctx.newPage();
  p.setDefaultTimeout(600000);
  await p.goto(`${w.url}?w=${SIZE}&h=${SIZE}`);
  await p.waitForFunction(() => window.shlight && window.shlight.ready);
  await p.evaluate(async (s) => { await window.shlight.ready; window.shlight.setSize(s, s); }, SIZE);
  pages.push({ p, w });
}
const draw = (p, c, rot) => p.evaluate(([c, rot]) => {
  const v = window.shlight;
  if (!v.state().modes.includes(c.mode)) return null;
  v.setMode(c.mode); v.setBackground(c.bg); v.setWindow(c.win || 'none'); v.setExposure(0); v.setLmax(c.lmax);
  v.setLightRotation(rot);
  if (c.albedo) v.setAlbedo(c.albedo);
  v.render();
  const gl = document.querySelector('canvas').getContext('webgl2');
  const px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return { px: Array.from(px), err: v.state().error };
}, [c, rot]);
const ROTS = arg('rots', 'axis-angle:0,1,0,0;axis-angle:0.3,1,0.2,40').split(';');
for (const c of CASES) for (const rot of ROTS) {
  const [a, b] = [await draw(pages[0].p, c, rot), await draw(pages[1].p, c, rot)];
  if (!a || !b) { console.log(`${c.mode}:${c.lmax}:${c.bg} unavailable`); continue; }
  let sum = 0, max = 0, nz = 0;
  for (let i = 0; i < a.px.length; i++) { if (i % 4 === 3) continue; const d = Math.abs(a.px[i] - b.px[i]); sum += d; max = Math.max(max, d); if (d) nz++; }
  console.log(`${c.mode} lmax ${c.lmax} bg ${c.bg} rot ${rot}: mean |Δ| ${(sum / (a.px.length * 0.75)).toFixed(4)}, max ${max}, differing ${nz} ${a.err || ''} ${b.err || ''}`);
}
await browser.close();
for (const { w } of pages) await w.close();
