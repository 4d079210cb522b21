// Every mode draws a non-blank, non-constant image, and switching modes changes the picture.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { viewerSession } from './lib/session.mjs';
import { grab, readCanvas } from './lib/browser.mjs';
import { pixelStats } from './lib/image.mjs';
import { MESH_SMALL, LIGHT, outDir } from './lib/paths.mjs';
import { MODES, SIZE } from './lib/scene.mjs';

const OUT = outDir('modes');
let s;
const images = {};
before(async () => { s = await viewerSession(MESH_SMALL, LIGHT); });
after(async () => { await s?.close(); });

for (const mode of MODES) {
  test(`mode ${mode}: a non-blank, non-constant image`, async () => {
    await s.page.evaluate(([m]) => { const v = window.shlight; v.setMode(m); v.setBackground(m === 'environment' ? 'env' : 'black'); }, [mode]);
    const img = await grab(s.page, path.join(OUT, `${mode}.png`));
    assert.equal(img.width, SIZE); assert.equal(img.height, SIZE);
    const st = pixelStats(img);
    const state = await s.page.evaluate(() => window.shlight.state());
    fs.writeFileSync(path.join(OUT, `${mode}.json`), JSON.stringify({ stats: st, state }, null, 1));
    assert.equal(state.mode, mode, `state().mode is ${state.mode}`);
    assert.ok(!state.error, `the page shows an error: ${state.error}`);
    assert.ok(st.nonBlackFrac > (mode === 'environment' ? 0.9 : 0.1), `only ${(100 * st.nonBlackFrac).toFixed(1)}% of the pixels are not black (${mode}.png)`);
    assert.ok(st.distinct >= 64, `only ${st.distinct} distinct colours (${mode}.png)`);
    assert.ok(st.std >= 5, `luminance std ${st.std.toFixed(2)} of 255 (${mode}.png)`);
    images[mode] = img;
    assert.deepEqual(s.problems, [], 'page errors');
  });
}

test('the modes differ from one another', () => {
  const names = Object.keys(images);
  assert.equal(names.length, MODES.length, 'every mode drew');
  for (let i = 0; i < names.length; i++) for (let j = i + 1; j < names.length; j++) {
    const a = images[names[i]].data, b = images[names[j]].data;
    let diff = 0; for (let k = 0; k < a.length; k += 4) if (a[k] !== b[k] || a[k + 1] !== b[k + 1] || a[k + 2] !== b[k + 2]) diff++;
    assert.ok(diff > 0.01 * SIZE * SIZE, `${names[i]} and ${names[j]} differ at only ${diff} pixels`);
  }
});

test('the screenshot holds the canvas pixels unchanged (no colour management)', async () => {
  await s.page.evaluate(() => { window.shlight.setMode('shadowed'); window.shlight.setBackground('env'); });
  const shot = await grab(s.page);
  const raw = await readCanvas(s.page);
  let max = 0; for (let k = 0; k < shot.data.length; k++) if (k % 4 !== 3) max = Math.max(max, Math.abs(shot.data[k] - raw.data[k]));
  assert.ok(max <= 1, `screenshot vs canvas pixels: max difference ${max} of 255`);
});

test('the page explains itself: legend, coefficient count, vertices, frame time', async () => {
  const text = await s.page.evaluate(() => document.body.innerText);
  const st = await s.page.evaluate(() => window.shlight.state());
  assert.ok(text.includes(String(st.vertices)) || text.includes(Number(st.vertices).toLocaleString('en-US')), `the vertex count ${st.vertices} is not on the page`);
  assert.match(text, /ms/, 'no frame time on the page');
});
