// A fixed camera and lighting: the viewer's screenshot equals `shlight render` of the same view
// within 1% mean relative error over the mesh's interior pixels; and rotating the light (test hook
// and the UI) changes it exactly as `shlight render --rotate-light` predicts.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { viewerSession } from './lib/session.mjs';
import { fetchJson } from './lib/browser.mjs';
import { MESH_SMALL, LIGHT, outDir } from './lib/paths.mjs';
import { matchRender, describe, TOLERANCE } from './lib/match.mjs';

const OUT = outDir('render_match');
const ALBEDO = 0.8;
let s, camera, exposure, scene;
const results = [];

before(async () => {
  s = await viewerSession(MESH_SMALL, LIGHT);
  scene = await fetchJson(s.page, 'scene.json');
  camera = scene.camera;
  exposure = Math.round(scene.light.auto_exposure * 100) / 100;
});
after(async () => {
  fs.writeFileSync(path.join(OUT, 'results.json'), JSON.stringify(results, null, 1));
  for (const r of results) console.log('# ' + describe(r));
  await s?.close();
});

function setup(mode, { rotate = 'identity', albedo = ALBEDO, cam = null } = {}) {
  return {
    fn: ([m, c, x, rot, alb]) => {
      const v = window.shlight;
      v.setMode(m); v.setCamera(c); v.setExposure(x); v.setBackground('black'); v.setWindow('none');
      v.setAlbedo([alb, alb, alb]);
      v.setLightRotation(rot);
    },
    arg: [mode, cam || camera, exposure, rotate, mode === 'shrm' ? 1 : albedo],
  };
}

async function check(name, mode, opts = {}) {
  const r = await matchRender(s.page, {
    out: OUT, name, mesh: MESH_SMALL, light: LIGHT, mode, camera: opts.cam || camera, exposure,
    rotate: opts.rotate && opts.rotate !== 'identity' ? opts.rotate : null, albedo: mode === 'shrm' ? null : ALBEDO,
    setup: setup(mode, opts), scene,
  });
  results.push(r);
  assert.ok(r.interior > 1000, `only ${r.interior} interior pixels`);
  assert.ok(r.vsPfm.meanRel <= TOLERANCE, describe(r));
  return r;
}

for (const mode of ['irradiance', 'unshadowed', 'shadowed', 'interreflected', 'shrm']) {
  test(`${mode} equals shlight render (default camera)`, () => check(mode, mode));
}

test('irradiance equals shlight render from another camera (setCamera)', () =>
  check('irradiance_cam2', 'irradiance', { cam: { eye: [0.25, 0.2, 0.1], target: [-0.02, 0.1, 0], up: [0, 1, 0], fov: 35 } }));

const ROTATIONS = ['axis-angle:0,1,0,90', 'euler-zyz:30,60,-45'];
for (const rot of ROTATIONS) {
  for (const mode of ['irradiance', 'shadowed', 'interreflected', 'shrm']) {
    test(`${mode} under setLightRotation('${rot}') equals shlight render --rotate-light`, () => check(`${mode}_rot_${rot.replace(/[^a-z0-9]+/gi, '_')}`, mode, { rotate: rot }));
  }
}

// Informational: glossy PRT is CPCA-compressed in the viewer, exact in the CLI; no tolerance set by the issue.
test('glossy against shlight render (reported, not asserted)', async () => {
  const r = await matchRender(s.page, { out: OUT, name: 'glossy', mesh: MESH_SMALL, light: LIGHT, mode: 'glossy', camera, exposure, albedo: ALBEDO, setup: setup('glossy'), scene });
  results.push(r);
  console.log('# ' + describe(r));
});
