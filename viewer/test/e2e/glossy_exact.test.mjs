// Glossy PRT with a lossless CPCA (one cluster per vertex, relative squared error 0): the viewer's
// per-cluster products + per-vertex blend must then equal `shlight render --mode glossy` (exact
// transfer matrices, same bake) within the same 1% as the other modes.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { viewerSession } from './lib/session.mjs';
import { fetchJson } from './lib/browser.mjs';
import { MESH_SMALL, LIGHT, outDir } from './lib/paths.mjs';
import { viewArgs } from './lib/scene.mjs';
import { matchRender, describe, TOLERANCE } from './lib/match.mjs';

const OUT = outDir('glossy_exact');
let s, scene;
before(async () => {
  s = await viewerSession(MESH_SMALL, LIGHT, { args: [...viewArgs(MESH_SMALL, LIGHT), '--clusters', '453', '--pca', '1', '--no-shrm'] });
  scene = await fetchJson(s.page, 'scene.json');
});
after(async () => { await s?.close(); });

for (const rot of [null, 'axis-angle:0,1,0,90']) {
  test(`glossy (lossless CPCA${rot ? ', ' + rot : ''}) equals shlight render --mode glossy`, async () => {
    assert.ok(scene.glossy && scene.glossy.relative_sq_error < 1e-9, `CPCA error ${scene.glossy?.relative_sq_error}`);
    const exposure = Math.round(scene.light.auto_exposure * 100) / 100;
    const r = await matchRender(s.page, {
      out: OUT, name: rot ? 'glossy_rot' : 'glossy', mesh: MESH_SMALL, light: LIGHT, mode: 'glossy', camera: scene.camera, exposure, rotate: rot, scene,
      setup: { fn: ([c, x, rr]) => { const v = window.shlight; v.setMode('glossy'); v.setCamera(c); v.setExposure(x); v.setBackground('black'); v.setWindow('none'); v.setLightRotation(rr); }, arg: [scene.camera, exposure, rot || 'axis-angle:0,1,0,0'] },
    });
    console.log('# ' + describe(r));
    assert.ok(r.interior > 1000);
    assert.ok(r.vsPng.meanRel <= TOLERANCE, describe(r));
  });
}
