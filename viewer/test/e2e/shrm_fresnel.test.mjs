// A microfacet SH reflection map carries the Fresnel view factor (.shrm version 2: the series of
// ρ/F(N·V), F multiplied back at the look-up). The viewer must apply it as the CPU does: its
// screenshot equals `shlight render --mode shrm` of the same GGX map within the shared tolerance
// (without the factor the viewer is ~25× too bright at normal views for F0 = 0.04).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { viewerSession } from './lib/session.mjs';
import { fetchJson } from './lib/browser.mjs';
import { MESH_SMALL, LIGHT, outDir } from './lib/paths.mjs';
import { matchRender, describe, TOLERANCE } from './lib/match.mjs';

const OUT = outDir('shrm_fresnel');
const BRDF = 'ggx:alpha=0.5,f0=0.04';
let s, scene;

before(async () => {
  s = await viewerSession(MESH_SMALL, LIGHT, {
    args: [MESH_SMALL, '--light', LIGHT, '--lmax', '2', '--samples', '16', '--no-glossy', '--brdf', BRDF],
  });
  scene = await fetchJson(s.page, 'scene.json');
});
after(async () => { await s?.close(); });

test(`shrm ${BRDF}: the scene carries F0 and the viewer equals shlight render`, async () => {
  assert.deepEqual(scene.shrm.view_fresnel_f0, [0.04, 0.04, 0.04]);
  const exposure = Math.round(scene.light.auto_exposure * 100) / 100;
  const r = await matchRender(s.page, {
    out: OUT, name: 'ggx_fresnel', mesh: MESH_SMALL, light: LIGHT, mode: 'shrm', camera: scene.camera, exposure, scene,
    setup: {
      fn: ([c, x]) => {
        const v = window.shlight;
        v.setMode('shrm'); v.setCamera(c); v.setExposure(x); v.setBackground('black'); v.setWindow('none');
        v.setLightRotation('axis-angle:0,1,0,0');
      },
      arg: [scene.camera, exposure],
    },
  });
  console.log('# ' + describe(r));
  assert.ok(r.interior > 1000, `only ${r.interior} interior pixels`);
  assert.ok(r.vsPng.meanRel <= TOLERANCE, describe(r));
});
