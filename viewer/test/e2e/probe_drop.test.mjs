// Dropping a probe relights with the CLI's coefficients; a corrupt or truncated file shows a visible
// error and the previous lighting stays.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { viewerSession } from './lib/session.mjs';
import { shlight } from './lib/server.mjs';
import { dropFile } from './lib/drop.mjs';
import { MESH_SMALL, LIGHT, PROBE, data, outDir } from './lib/paths.mjs';

const SMALL_PROBE = data('probes', 'probulator_grace_latlong.hdr');

const OUT = outDir('probe_drop');
let s;
before(async () => { s = await viewerSession(MESH_SMALL, LIGHT); });
after(async () => { await s?.close(); });

const coeffs = () => s.page.evaluate(() => window.shlight.lightCoefficients());
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

async function waitForChange(before, name, timeoutMs = 120000) {
  const t0 = Date.now();
  for (;;) {
    const [c, st] = await s.page.evaluate(() => [window.shlight.lightCoefficients(), window.shlight.state()]);
    if (!same(c, before)) return c;
    if (st.error && st.error.includes(name)) throw new Error(`the page shows an error: ${st.error}`);
    if (Date.now() - t0 > timeoutMs) throw new Error('the coefficients did not change after the drop');
    await new Promise((r) => setTimeout(r, 250));
  }
}

/// What a drop does, through the hook (resolves once the light is replaced).
async function loadViaHook(file) {
  await s.page.evaluate(async ([b64, n]) => {
    const bin = atob(b64), u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    await window.shlight.loadProbe(new File([u8], n));
  }, [fs.readFileSync(file).toString('base64'), path.basename(file)]);
}

async function waitForNoError(timeoutMs = 120000) {
  const t0 = Date.now();
  while ((await s.page.evaluate(() => window.shlight.state().error))) {
    if (Date.now() - t0 > timeoutMs) throw new Error('the error stays after a good drop');
    await new Promise((r) => setTimeout(r, 200));
  }
}

/// Wait for a visible element whose text holds the page's error text; return that text.
async function visibleError(timeoutMs = 60000) {
  const t0 = Date.now();
  let err = '';
  while (!(err = (await s.page.evaluate(() => window.shlight.state().error)) || '')) {
    if (Date.now() - t0 > timeoutMs) throw new Error('no error in state() after the bad drop');
    await new Promise((r) => setTimeout(r, 200));
  }
  const snippet = String(err).split('\n')[0].slice(0, 60);
  const loc = s.page.getByText(snippet, { exact: false }).first();
  await loc.waitFor({ state: 'visible', timeout: 10000 });
  const box = await loc.boundingBox();
  assert.ok(box && box.width > 10 && box.height > 5, `the error element is ${JSON.stringify(box)}`);
  return { text: String(err), shown: await loc.innerText() };
}

let cli;
test('a dropped probe gives the CLI\'s coefficients (1e-4 of the largest per channel)', async () => {
  const json = path.join(OUT, 'rnl_l8.json');
  await shlight(['project', PROBE, '--lmax', '8', '-o', json]);
  cli = JSON.parse(fs.readFileSync(json, 'utf8')).coefficients;
  const before = await coeffs();
  await dropFile(s.page, PROBE);
  const after = await waitForChange(before, path.basename(PROBE));
  fs.writeFileSync(path.join(OUT, 'viewer_coeffs.json'), JSON.stringify(after));
  assert.ok(after.lmax >= 8, `lmax ${after.lmax}`);
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    const scale = Math.max(...cli.map((r) => Math.abs(r[c])));
    for (let i = 0; i < cli.length; i++) {
      const e = Math.abs(after.coeffs[i][c] - cli[i][c]) / scale;
      worst = Math.max(worst, e);
      assert.ok(e <= 1e-4, `coefficient ${i} channel ${c}: viewer ${after.coeffs[i][c]}, CLI ${cli[i][c]} (${e.toExponential(2)} of the largest)`);
    }
  }
  console.log(`# dropped probe: worst coefficient difference ${worst.toExponential(2)} of the channel's largest`);
  const st = await s.page.evaluate(() => window.shlight.state());
  assert.ok(!st.error, `error after a good drop: ${st.error}`);
});

const full = fs.readFileSync(PROBE);
const BAD = {
  'truncated.hdr': full.subarray(0, Math.floor(full.length / 2)),
  'header_only.hdr': full.subarray(0, full.indexOf('\n\n') + 2 + 12),
  'garbage.hdr': Buffer.from(Array.from({ length: 50000 }, (_, i) => (i * 2654435761) >>> 24)),
  'garbage.exr': Buffer.concat([Buffer.from([0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0]), Buffer.alloc(3000, 7)]),
  'empty.pfm': Buffer.alloc(0),
  'notes.txt': Buffer.from('not an image at all\n'),
};
for (const [name, bytes] of Object.entries(BAD)) {
  test(`a bad drop (${name}) shows a visible error and keeps the lighting`, async () => {
    // First a good (small) probe, so that no earlier error is on the page and the lighting is known.
    await loadViaHook(SMALL_PROBE);
    await waitForNoError();
    const before = await coeffs();
    await dropFile(s.page, bytes, name);
    const err = await visibleError();
    fs.writeFileSync(path.join(OUT, `error_${name}.png`), await s.page.screenshot());
    console.log(`# ${name}: "${err.text}"`);
    assert.ok(err.text.length >= 10, `error text "${err.text}"`);
    assert.ok(err.text.includes(name) || /truncat|corrupt|invalid|not|unknown|unsupported|bad|short|missing|empty|format|read/i.test(err.text), `the error does not name the problem: "${err.text}"`);
    // The worker may still be busy for a moment: the lighting must stay as it was, now and a little later.
    await new Promise((r) => setTimeout(r, 1000));
    assert.ok(same(await coeffs(), before), 'the lighting changed after a bad drop');
  });
}

test('a good drop after a bad one clears the error', async () => {
  const before = await coeffs();
  // Back to the scene's light by dropping the other probe (grace), then check the error is gone.
  await dropFile(s.page, LIGHT);
  await waitForChange(before, path.basename(LIGHT));
  const st = await s.page.evaluate(() => window.shlight.state());
  assert.ok(!st.error, `error still shown: ${st.error}`);
});
