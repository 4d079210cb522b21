// A fixed camera and lighting: the viewer's screenshot equals `shlight render` of the same view
// within 1% mean relative error over the mesh's interior pixels; and rotating the light (test hook
// and the UI) changes it exactly as `shlight render --rotate` predicts.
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

function setup(mode, { rotate = 'axis-angle:0,1,0,0', albedo = ALBEDO, cam = null } = {}) {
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
    rotate: opts.rotate ? opts.rotate : null, albedo: mode === 'shrm' ? null : ALBEDO,
    setup: setup(mode, opts), scene,
  });
  results.push(r);
  assert.ok(r.interior > 1000, `only ${r.interior} interior pixels`);
  assert.ok(r.vsPng.meanRel <= TOLERANCE, describe(r));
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
    test(`${mode} under setLightRotation('${rot}') equals shlight render --rotate`, () => check(`${mode}_rot_${rot.replace(/[^a-z0-9]+/gi, '_')}`, mode, { rotate: rot }));
  }
}

// Informational: glossy PRT is CPCA-compressed in the viewer, exact in the CLI; no tolerance set by the issue.
test('glossy against shlight render (reported, not asserted)', async () => {
  const r = await matchRender(s.page, { out: OUT, name: 'glossy', mesh: MESH_SMALL, light: LIGHT, mode: 'glossy', camera, exposure, albedo: ALBEDO, setup: setup('glossy'), scene });
  results.push(r);
  console.log('# ' + describe(r));
});

// ---- Through the UI: the yaw/pitch/roll sliders (R = Ry(yaw)·Rx(pitch)·Rz(roll)) and a right-button
// drag (0.5° per pixel of yaw). The CLI spec is built here from the slider angles, independently of
// the viewer's code.
function rotY(d) { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [c, 0, s, 0, 1, 0, -s, 0, c]; }
function rotX(d) { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [1, 0, 0, 0, c, -s, 0, s, c]; }
function rotZ(d) { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [c, -s, 0, s, c, 0, 0, 0, 1]; }
function mul(a, b) { const o = []; for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) o.push(a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j]); return o; }
const ypr = (y, p, r) => `matrix:${mul(mul(rotY(y), rotX(p)), rotZ(r)).map((v) => v.toPrecision(17)).join(',')}`;

async function setSliders(yaw, pitch, roll) {
  for (const [id, v] of [['yaw', yaw], ['pitch', pitch], ['roll', roll]]) {
    const el = s.page.locator(`#${id}`);
    await el.fill(String(v)); // sets the value and fires input + change, as a user's drag does
  }
}

async function checkUi(name, mode, spec, act) {
  const base = setup(mode);
  const r = await matchRender(s.page, {
    out: OUT, name, mesh: MESH_SMALL, light: LIGHT, mode, camera, exposure, rotate: spec, albedo: mode === 'shrm' ? null : ALBEDO, scene,
    setup: { fn: base.fn, arg: base.arg },
    afterSetup: act,
  });
  results.push(r);
  const st = await s.page.evaluate(() => window.shlight.state());
  assert.ok(r.interior > 1000);
  assert.ok(r.vsPng.meanRel <= TOLERANCE, `${describe(r)} (viewer rotation ${JSON.stringify(st.lightRotation)})`);
}

for (const mode of ['shadowed', 'shrm']) {
  test(`${mode}: the yaw slider at 90 equals shlight render --rotate axis-angle:0,1,0,90`, () =>
    checkUi(`${mode}_ui_yaw90`, mode, 'axis-angle:0,1,0,90', () => setSliders(90, 0, 0)));
  test(`${mode}: sliders yaw 40, pitch 25, roll -30 equal shlight render --rotate Ry·Rx·Rz`, () =>
    checkUi(`${mode}_ui_ypr`, mode, ypr(40, 25, -30), () => setSliders(40, 25, -30)));
}

test('interreflected: a right-button drag of 120 px (yaw 60°) equals shlight render --rotate axis-angle:0,1,0,60', () =>
  checkUi('interreflected_ui_drag', 'interreflected', 'axis-angle:0,1,0,60', async () => {
    const box = await s.page.locator('canvas').first().boundingBox();
    const x = box.x + 60, y = box.y + box.height / 2;
    await s.page.mouse.move(x, y);
    await s.page.mouse.down({ button: 'right' });
    for (let i = 1; i <= 12; i++) await s.page.mouse.move(x + 10 * i, y);
    await s.page.mouse.up({ button: 'right' });
  }));
