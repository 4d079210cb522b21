// Frame time of the viewer in each mode against a plain three.js MeshStandardMaterial render of the
// same mesh (the cost floor of drawing it at all): same browser, same run, same canvas and camera,
// measured in interleaved rounds (baseline, then every configuration, R times) so drift hits all.
// Each frame: performance.now() around window.shlight.render() and a 1-pixel readPixels (the sync).
// Two cases per configuration: "static light" orbits the camera 2° per frame (both pages), the light
// fixed; "rotating light" keeps the camera and turns the light every frame (SH rotation, the diffuse
// relight pass, and in glossy the CPCA products and their blend pass).
//
//   node bench/viewer/frame_time.mjs [--size 512] [--frames 20] [--rounds 3] [--meshes bunny,armadillo]
//        [--out /tmp/shlight-bench-viewer] [--json results.json] [--reuse]
//        [--dist before=/tmp/old_dist,after=viewer/dist] [--configs unshadowed:4,irradiance:2] [--no-l4]
// --reuse: keep an existing export in --out even if the binary is newer (the scene data only).
// --dist: measure each labelled viewer bundle (a folder with viewer.js, worker.js and optionally
//   index.html, else viewer/index.html) on the same exported scenes, side by side in one run
//   (default: the bundle the binary embedded in the export).
// Needs target/release/shlight, viewer/dist (the built viewer), viewer/node_modules, /usr/bin/chromium.
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { HERE, REPO, SHLIGHT, VIEWER, esbuild, median, quantile, arg } from './common.mjs';
import { launch } from '../../viewer/test/e2e/lib/browser.mjs';
import { staticServer } from '../../viewer/test/e2e/lib/server.mjs';

const SIZE = Number(arg('size', 512)), FRAMES = Number(arg('frames', 10)), ROUNDS = Number(arg('rounds', 3));
const OUT = arg('out', '/tmp/shlight-bench-viewer');
const LIGHT = path.join(REPO, 'data/probes/grace_probe.hdr');
const MESHES = {
  bunny: path.join(REPO, 'data/meshes/bun_zipper.ply'),
  armadillo: path.join(REPO, 'data/meshes/armadillo_50k.obj'),
  small: path.join(REPO, 'data/meshes/bun_zipper_res4.ply'),
};
const pick = arg('meshes', 'bunny,armadillo').split(',');
const REUSE = process.argv.includes('--reuse');
const NO_L4 = process.argv.includes('--no-l4');
const DISTS = arg('dist', null) ? arg('dist').split(',').map((s) => { const [label, dir] = s.split('='); return { label, dir: path.resolve(dir) }; }) : [{ label: null, dir: null }];
// Diffuse transfer baked at lmax 8 (lmax 4 is the same transfer truncated by setLmax), glossy at 4
// ((lmax+1)^4 floats per vertex: lmax 8 would be 0.9 GB for the bunny).
const VIEW_ARGS = ['--lmax', '8', '--glossy-lmax', '4', '--samples', '64', '--bounces', '2', '--seed', '1', '-q'];
const ALL_CONFIGS = [
  ['irradiance', 2], ['irradiance', 8],
  ['unshadowed', 4], ['unshadowed', 8], ['shadowed', 4], ['shadowed', 8], ['interreflected', 4], ['interreflected', 8],
  ['glossy', 4], ['shrm', null], ['environment', 4], ['environment', 8],
];
const want = arg('configs', null)?.split(',');
const CONFIGS = want ? ALL_CONFIGS.filter(([m, l]) => want.includes(`${m}:${l}`) || want.includes(m)) : ALL_CONFIGS;

fs.mkdirSync(OUT, { recursive: true });
const bundle = path.join(OUT, 'bench-baseline.js');
await esbuild().build({ entryPoints: [path.join(HERE, 'baseline.js')], bundle: true, format: 'iife', target: 'es2020', minify: true, outfile: bundle, nodePaths: [path.join(VIEWER, 'node_modules')], logLevel: 'warning' });

// A second scene baked at lmax 4 natively (diffuse only): the shaders are sized by the bake's lmax,
// so setLmax(4) on the lmax-8 scene still pays for 81 coefficients; this row shows the difference.
const VIEW_ARGS_L4 = ['--lmax', '4', '--samples', '64', '--bounces', '2', '--seed', '1', '--no-glossy', '--no-shrm', '-q'];
const CONFIGS_L4 = NO_L4 ? [] : [['unshadowed', 4], ['shadowed', 4], ['interreflected', 4]].filter(([m, l]) => !want || want.includes(`${m}:${l}`) || want.includes(m));

function exportScene(name, mesh, args = VIEW_ARGS, tag = 'l8') {
  const dir = path.join(OUT, `${name}_${tag}`);
  const stamp = path.join(dir, '.args');
  const want = JSON.stringify([fs.statSync(SHLIGHT).mtimeMs, mesh, args]);
  if (!(REUSE && fs.existsSync(path.join(dir, 'scene.json'))) && (!fs.existsSync(stamp) || fs.readFileSync(stamp, 'utf8') !== want)) {
    const t0 = Date.now();
    execFileSync(SHLIGHT, ['view', mesh, '--light', LIGHT, ...args, '--export', dir], { stdio: 'inherit' });
    fs.writeFileSync(stamp, want);
    console.error(`exported ${name} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  }
  return dir;
}

// In the page: `frames` frames, each timed from outside render() (and render()'s own figure).
async function measure(page, api, setup, rotating) {
  return page.evaluate(async ([api, setup, frames, rotating]) => {
    const v = window[api];
    if (setup) {
      v.setMode(setup.mode); v.setBackground(setup.mode === 'environment' ? 'sh' : 'black'); v.setWindow('none'); v.setExposure(0); v.setLmax(setup.lmax);
      v.setLightRotation('axis-angle:0,1,0,0');
    }
    // gl.finish() alone did not wait for SwiftShader in the three.js baseline (0.1 ms for a 512²
    // frame); reading back one pixel does, on both pages alike.
    const gl = document.querySelector('canvas').getContext('webgl2'), px = new Uint8Array(4);
    const sync = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    // The static-light case orbits the camera 2° per frame about its up axis through the target.
    const c0 = api === 'bench' ? v.camera() : v.state().camera;
    const orbit = (deg) => {
      const a = (deg * Math.PI) / 180, k = c0.up.map((x) => x / Math.hypot(...c0.up));
      const e = c0.eye.map((x, j) => x - c0.target[j]);
      const kxe = [k[1] * e[2] - k[2] * e[1], k[2] * e[0] - k[0] * e[2], k[0] * e[1] - k[1] * e[0]];
      const kde = k[0] * e[0] + k[1] * e[1] + k[2] * e[2];
      const r = e.map((x, j) => x * Math.cos(a) + kxe[j] * Math.sin(a) + k[j] * kde * (1 - Math.cos(a)));
      v.setCamera({ ...c0, eye: r.map((x, j) => x + c0.target[j]) });
    };
    for (let i = 0; i < 3; i++) { v.render(); sync(); } // warm-up: shaders, textures
    const wall = [], own = [];
    for (let i = 0; i < frames; i++) {
      const t0 = performance.now();
      if (rotating) v.setLightRotation(`axis-angle:0.3,1,0.2,${(7 * (i + 1)) % 360}`);
      else orbit(2 * (i + 1));
      own.push(v.render());
      sync();
      wall.push(performance.now() - t0);
    }
    v.setCamera(c0);
    return { wall, own };
  }, [api, setup, FRAMES, rotating]);
}

const browser = await launch();
const results = [];
// URL overrides serving one labelled bundle instead of the export's own.
const overlay = (d) => {
  if (!d.dir) return {};
  const html = fs.existsSync(path.join(d.dir, 'index.html')) ? path.join(d.dir, 'index.html') : path.join(VIEWER, 'index.html');
  return { '/': html, '/index.html': html, '/viewer.js': path.join(d.dir, 'viewer.js'), '/worker.js': path.join(d.dir, 'worker.js') };
};
const tag = (d) => (d.label ? `${d.label}:` : '');
for (const name of pick) {
  const dir = exportScene(name, MESHES[name]);
  const dir4 = CONFIGS_L4.length ? exportScene(name, MESHES[name], VIEW_ARGS_L4, 'l4') : null;
  const web = await staticServer(dir, { '/bench-baseline.html': path.join(HERE, 'baseline.html'), '/bench-baseline.js': bundle });
  const servers = [web];
  const ctx = await browser.newContext({ deviceScaleFactor: 1, viewport: { width: SIZE + 400, height: SIZE + 200 } });
  const base = await ctx.newPage();
  base.setDefaultTimeout(600000);
  const open = async (root, d) => {
    const w = await staticServer(root, overlay(d));
    servers.push(w);
    const p = await ctx.newPage();
    p.setDefaultTimeout(600000);
    await p.goto(`${w.url}?w=${SIZE}&h=${SIZE}`);
    await p.waitForFunction(() => window.shlight && window.shlight.ready);
    await p.evaluate(async (s) => { await window.shlight.ready; window.shlight.setSize(s, s); }, SIZE);
    return p;
  };
  const pages = [];
  for (const d of DISTS) pages.push({ d, viewer: await open(dir, d), viewer4: dir4 ? await open(dir4, d) : null });
  await base.goto(web.url + 'bench-baseline.html');
  await base.waitForFunction(() => window.bench && (window.bench.render || window.bench.error));
  await base.evaluate((s) => { if (window.bench.error) throw new Error(window.bench.error); window.bench.setSize(s, s); }, SIZE);
  const vertices = await pages[0].viewer.evaluate(() => window.shlight.state().vertices);
  const acc = { baseline: { wall: [], own: [] } };
  const slot = (k) => (acc[k] ??= { wall: [], own: [] });
  for (let r = 0; r < ROUNDS; r++) {
    await base.bringToFront();
    for (const rot of [false, true]) {
      // The floor: static camera orbit and a static frame alike (its cost has no light state).
      const b = await measure(base, 'bench', null, false);
      slot('baseline').wall.push(...b.wall); slot('baseline').own.push(...b.own);
    }
    for (const { d, viewer, viewer4 } of pages) {
      await viewer.bringToFront();
      for (const [mode, lmax] of CONFIGS) for (const rot of [false, true]) {
        const m = await measure(viewer, 'shlight', { mode, lmax }, rot);
        const a = slot(`${tag(d)}${mode}:${lmax}:${rot}`); a.wall.push(...m.wall); a.own.push(...m.own);
      }
      if (viewer4) {
        await viewer4.bringToFront();
        for (const [mode, lmax] of CONFIGS_L4) for (const rot of [false, true]) {
          const m = await measure(viewer4, 'shlight', { mode, lmax }, rot);
          const a = slot(`${tag(d)}l4bake:${mode}:${lmax}:${rot}`); a.wall.push(...m.wall); a.own.push(...m.own);
        }
      }
      const err = await viewer.evaluate(() => window.shlight.state().error);
      if (err) throw new Error(`viewer ${d.label ?? ''} error: ${err}`);
    }
    console.error(`${name}: round ${r + 1}/${ROUNDS} done`);
  }
  const floor = median(acc.baseline.wall);
  results.push({ mesh: name, vertices, dist: null, mode: 'MeshStandardMaterial (floor)', lmax: null, median: floor, p90: quantile(acc.baseline.wall, 0.9), ratio: 1, rotMedian: null, rotRatio: null });
  const row = (d, key, mode, lmax) => {
    const s = acc[`${tag(d)}${key}:false`], t = acc[`${tag(d)}${key}:true`];
    results.push({ mesh: name, vertices, dist: d.label, mode, lmax, median: median(s.wall), p90: quantile(s.wall, 0.9), ratio: median(s.wall) / floor, rotMedian: median(t.wall), rotP90: quantile(t.wall, 0.9), rotRatio: median(t.wall) / floor, ownMedian: median(s.own) });
  };
  for (const [mode, lmax] of CONFIGS) for (const { d } of pages) row(d, `${mode}:${lmax}`, mode, lmax);
  for (const [mode, lmax] of CONFIGS_L4) for (const { d } of pages) row(d, `l4bake:${mode}:${lmax}`, `${mode} (lmax-4 bake)`, lmax);
  await ctx.close();
  for (const w of servers) await w.close();
}
await browser.close();

const f = (x, d = 2) => (x == null ? '–' : x.toFixed(d));
console.log(`Canvas ${SIZE}×${SIZE}, ${ROUNDS} rounds × ${FRAMES} frames per configuration, SwiftShader (CPU), ${browser.version?.() ?? ''}`);
const dcol = DISTS[0].label !== null;
console.log(`| mesh | ${dcol ? 'viewer | ' : ''}mode | lmax | static light (camera orbit): median ms | p90 ms | × floor | light turning every frame: median ms | p90 ms | × floor |`);
console.log(`|:--|${dcol ? ':--|' : ''}:--|--:|--:|--:|--:|--:|--:|--:|`);
for (const r of results) console.log(`| ${r.mesh} (${r.vertices.toLocaleString('en-US')} v) | ${dcol ? (r.dist ?? '–') + ' | ' : ''}${r.mode} | ${r.lmax ?? '–'} | ${f(r.median)} | ${f(r.p90)} | ${f(r.ratio)} | ${f(r.rotMedian)} | ${f(r.rotP90)} | ${f(r.rotRatio)} |`);
const j = arg('json', null);
if (j) fs.writeFileSync(j, JSON.stringify({ size: SIZE, frames: FRAMES, rounds: ROUNDS, results }, null, 1));
