// `shlight view … --export DIR` is self-contained: a plain static server of DIR (nothing else) serves a
// page that loads, draws every mode and asks for nothing outside DIR.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { shlight, staticServer } from './lib/server.mjs';
import { launch, openViewer, grab } from './lib/browser.mjs';
import { pixelStats } from './lib/image.mjs';
import { MESH_SMALL, LIGHT, outDir } from './lib/paths.mjs';
import { viewArgs, MODES } from './lib/scene.mjs';

const OUT = outDir('export');
const DIR = path.join(OUT, 'site');
let web, browser, v;
const requests = [];

before(async () => {
  await shlight(['view', ...viewArgs(MESH_SMALL, LIGHT), '--export', DIR]);
  web = await staticServer(DIR);
  browser = await launch();
  const context = await browser.newContext({ deviceScaleFactor: 1, viewport: { width: 480, height: 480 } });
  context.on('request', (r) => requests.push(r.url()));
  // Anything outside the static server's origin is refused outright: the folder must suffice.
  await context.route((url) => !url.href.startsWith(web.url), (route) => route.abort());
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.setDefaultTimeout(120000);
  await page.goto(web.url);
  await page.waitForFunction(() => window.shlight && window.shlight.ready);
  await page.evaluate(() => window.shlight.ready);
  await page.evaluate(() => window.shlight.setSize(256, 256));
  v = { page, problems, context };
});
after(async () => { await browser?.close(); await web?.close(); });

test('the export holds the viewer and the scene', () => {
  const files = fs.readdirSync(DIR).sort();
  for (const f of ['index.html', 'viewer.js', 'worker.js', 'scene.json', 'scene.bin']) assert.ok(files.includes(f), `${f} missing: ${files}`);
  assert.ok(!files.some((f) => f.includes('.tmp-')), `temporaries left: ${files}`);
  const scene = JSON.parse(fs.readFileSync(path.join(DIR, 'scene.json'), 'utf8'));
  assert.equal(scene.format, 'shlight-view');
  assert.ok(fs.statSync(path.join(DIR, 'scene.bin')).size % 4 === 0);
});

test('the exported page draws every mode from a plain static server', async () => {
  for (const mode of MODES) {
    await v.page.evaluate(([m]) => { window.shlight.setMode(m); window.shlight.setBackground(m === 'environment' ? 'env' : 'black'); }, [mode]);
    const img = await grab(v.page, path.join(OUT, `${mode}.png`));
    const st = pixelStats(img);
    assert.ok(st.distinct >= 64 && st.std >= 5, `${mode}: ${JSON.stringify(st)}`);
  }
  assert.deepEqual(v.problems, []);
});

test('the page asked for nothing outside the folder', () => {
  const outside = requests.filter((u) => !u.startsWith(web.url) && !u.startsWith('data:') && !u.startsWith('blob:'));
  assert.deepEqual(outside, [], 'requests outside the export');
  const names = new Set(fs.readdirSync(DIR));
  for (const u of requests.filter((x) => x.startsWith(web.url))) {
    const p = new URL(u).pathname.slice(1) || 'index.html';
    assert.ok(names.has(p), `asked for ${p}, which the export does not hold`);
  }
});

test('the static server of the test refuses traversal itself (sanity of the harness)', async () => {
  const { get } = await import('./lib/http.mjs');
  const r = await get(web.port, '/../Cargo.toml');
  assert.notEqual(r.status, 200);
});
