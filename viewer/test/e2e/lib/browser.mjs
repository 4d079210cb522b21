// Debian's chromium through playwright-core, SwiftShader WebGL2, headless; never a downloaded browser.
import fs from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM } from './paths.mjs';
import { decodePng } from './png.mjs';

export const ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];

export async function launch() {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`no browser at ${CHROMIUM} (install Debian's chromium, or set CHROMIUM)`);
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: ARGS });
}

/// A page with a fixed viewport at device scale 1, console errors and page errors collected.
export async function openViewer(browser, url, { width = 256, height = 256, timeoutMs = 120000 } = {}) {
  // The page's fixed-size layout (?w=&h=): the canvas at its size, the panel beside it.
  const context = await browser.newContext({ deviceScaleFactor: 1, viewport: { width: Math.max(width + 420, 1024), height: Math.max(height + 40, 720) } });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.setDefaultTimeout(timeoutMs);
  await page.goto(`${url}${url.includes('?') ? '&' : '?'}w=${width}&h=${height}`);
  await page.waitForFunction(() => window.shlight && window.shlight.ready, null, { timeout: timeoutMs });
  await page.evaluate(() => window.shlight.ready);
  await page.evaluate(([w, h]) => window.shlight.setSize(w, h), [width, height]);
  return { context, page, problems };
}

/// Draw one frame now and capture the canvas as an RGBA8 image (the element's own pixels).
export async function grab(page, file) {
  await page.evaluate(() => window.shlight.render());
  const canvas = page.locator('canvas').first();
  const png = await canvas.screenshot({ animations: 'disabled', caret: 'initial', scale: 'css' });
  if (file) fs.writeFileSync(file, png);
  return decodePng(png);
}

/// The canvas's own pixels (toDataURL right after drawing, in the same task), RGBA8.
export async function readCanvas(page, selector = 'canvas') {
  const url = await page.evaluate((sel) => { window.shlight.render(); return document.querySelector(sel).toDataURL('image/png'); }, selector);
  return decodePng(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}

/// Fetch a served file's JSON from the page's origin.
export const fetchJson = (page, p) => page.evaluate(async (u) => (await fetch(u)).json(), p);
