// `shlight export --to threejs-module` and `--to threejs`, checked by three.js itself (the viewer's
// installed three, in node, no browser): the ES module imports `three` as written and its default
// export is a LightProbe; the ObjectLoader JSON loads into one; the irradiance three computes from
// either (SphericalHarmonics3.getIrradianceAt) matches shlight's irradiance map (`shlight irradiance
// --map latlong`, at each texel's direction in shlight's lat-long convention) to 1e-6 of the peak.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { execFileSync } from 'node:child_process';
import { LightProbe, ObjectLoader, Vector3 } from 'three';
import { SHLIGHT, LIGHT, VIEWER, outDir } from './lib/paths.mjs';

const dir = outDir('threejs_probe');
const f = (n) => path.join(dir, n);
const run = (...args) => execFileSync(SHLIGHT, args, { stdio: ['ignore', 'pipe', 'pipe'] });
run('project', LIGHT, '--lmax', '2', '-o', f('grace.json'));
run('export', f('grace.json'), '--to', 'threejs-module', '--name', 'grace', '-o', f('grace_probe.mjs'));
run('export', f('grace.json'), '--to', 'threejs', '--name', 'grace', '-o', f('grace.threejs.json'));
const [W, H] = [24, 12];
run('irradiance', f('grace.json'), '--to', 'latlong', '--size', `${W}x${H}`, '-o', f('irr.pfm'));
// The module's bare `import ... from 'three'` resolves through a node_modules beside it, which
// points at the viewer's three (node resolves the link to the same file, so one three instance).
fs.mkdirSync(f('node_modules'));
fs.symlinkSync(path.join(VIEWER, 'node_modules', 'three'), f('node_modules/three'), 'dir');

/** A little-endian RGB PFM (rows bottom to top, as shlight writes): {w, h, at(row from top, col)}. */
function readPfm(buf) {
  const lines = [];
  let pos = 0;
  while (lines.length < 3) {
    const nl = buf.indexOf(0x0a, pos);
    lines.push(buf.subarray(pos, nl).toString('ascii').trim());
    pos = nl + 1;
  }
  assert.equal(lines[0], 'PF');
  const [w, h] = lines[1].split(/\s+/).map(Number);
  assert.ok(Number(lines[2]) < 0, 'little endian');
  assert.equal(buf.length - pos, 12 * w * h);
  const at = (i, j) => [0, 1, 2].map((c) => buf.readFloatLE(pos + 4 * (3 * ((h - 1 - i) * w + j) + c)));
  return { w, h, at };
}

/** shlight's lat-long texel direction (docs/formats.md): azimuth a = π(2u−1), polar p = πv. */
function latlongDir(i, j, w, h) {
  const a = Math.PI * (2 * (j + 0.5) / w - 1);
  const p = Math.PI * ((i + 0.5) / h);
  return new Vector3(Math.sin(p) * Math.sin(a), Math.cos(p), -Math.sin(p) * Math.cos(a));
}

/** Largest |three − shlight| over the map's texels, relative to the largest shlight irradiance. */
function irradianceError(probe) {
  const m = readPfm(fs.readFileSync(f('irr.pfm')));
  assert.deepEqual([m.w, m.h], [W, H]);
  let peak = 0, worst = 0;
  const e = new Vector3();
  for (let i = 0; i < H; i++) {
    for (let j = 0; j < W; j++) {
      const want = m.at(i, j);
      probe.sh.getIrradianceAt(latlongDir(i, j, W, H), e);
      const got = [e.x, e.y, e.z].map((v) => v * probe.intensity);
      for (let c = 0; c < 3; c++) {
        peak = Math.max(peak, Math.abs(want[c]));
        worst = Math.max(worst, Math.abs(got[c] - want[c]));
      }
    }
  }
  assert.ok(peak > 0.1, `peak ${peak}`);
  return worst / peak;
}

test('the ES module imports three, and its LightProbe gives shlight\'s irradiance to 1e-6', async () => {
  const text = fs.readFileSync(f('grace_probe.mjs'), 'utf8');
  assert.match(text, /^import \{ LightProbe, SphericalHarmonics3 \} from 'three';$/m);
  const mod = await import(pathToFileURL(f('grace_probe.mjs')).href);
  assert.ok(mod.default instanceof LightProbe, 'the default export is a LightProbe of the same three');
  assert.equal(mod.default, mod.lightProbe);
  assert.equal(mod.default.name, 'grace');
  assert.equal(mod.coefficients.length, 27);
  // The probe's coefficients are the coefficient file's, unchanged (three's basis and frame are ours).
  const file = JSON.parse(fs.readFileSync(f('grace.json'), 'utf8'));
  assert.deepEqual(mod.default.sh.toArray(), mod.coefficients);
  const want = file.coefficients.flat();
  for (let k = 0; k < 27; k++) assert.ok(Math.abs(mod.coefficients[k] - want[k]) <= 1e-15 * Math.abs(want[k]), `coefficient ${k}`);
  const err = irradianceError(mod.default);
  console.log(`threejs-module: max |E_three - E_shlight| / peak = ${err.toExponential(2)}`);
  assert.ok(err < 1e-6, `relative error ${err}`);
});

test('the ObjectLoader JSON loads into a LightProbe with the same irradiance', () => {
  const json = JSON.parse(fs.readFileSync(f('grace.threejs.json'), 'utf8'));
  const probe = new ObjectLoader().parse(json);
  assert.ok(probe.isLightProbe, `loaded a ${probe.type}`);
  assert.equal(probe.name, 'grace');
  const err = irradianceError(probe);
  console.log(`threejs (ObjectLoader): max |E_three - E_shlight| / peak = ${err.toExponential(2)}`);
  assert.ok(err < 1e-6, `relative error ${err}`);
});
