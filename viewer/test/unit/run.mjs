#!/usr/bin/env node
// Unit tests of viewer/src/sh and viewer/src/probe: `npm run test:unit` (node test/unit/run.mjs).
// 1. (Re)makes the CLI fixtures (test/fixtures/gen.mjs) when test/fixtures/out/ is missing or
//    older than the shlight binary ($SHLIGHT, as the e2e tests, or $SHLIGHT_BIN; default
//    ../target/release/shlight). Without a binary the tests that need fixtures are skipped (and say
//    so), unless a binary was named ($SHLIGHT/$SHLIGHT_BIN, as CI does) or $CI is set: then a
//    missing binary is an error, never a silent skip.
// 2. Bundles every test/unit/*.test.ts with esbuild into a temporary folder and runs them with
//    node's built-in test runner. Extra arguments go to `node --test` (e.g. --test-reporter=spec).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, rmSync, statSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const viewer = resolve(here, '../..');
const fixtures = join(viewer, 'test/fixtures');
const named = process.env.SHLIGHT ?? process.env.SHLIGHT_BIN;
const bin = resolve(named ?? join(viewer, '../target/release/shlight'));
const manifestPath = join(fixtures, 'out/manifest.json');

if (existsSync(bin)) {
  let stale = !existsSync(manifestPath);
  if (!stale) {
    try {
      const m = JSON.parse(readFileSync(manifestPath, 'utf8'));
      stale = statSync(manifestPath).mtimeMs < statSync(bin).mtimeMs || m.binary !== bin;
    } catch {
      stale = true;
    }
  }
  if (stale) {
    const r = spawnSync(process.execPath, [join(fixtures, 'gen.mjs'), '--bin', bin], { stdio: 'inherit' });
    if (r.status !== 0) {
      console.error('test/fixtures/gen.mjs failed');
      process.exit(1);
    }
  }
} else if (named || process.env.CI) {
  console.error(`shlight binary not found at ${bin}: the tests against the CLI cannot run (build it with cargo build --release)`);
  process.exit(1);
} else {
  console.warn(`shlight binary not found at ${bin}: tests against the CLI are skipped (set SHLIGHT)`);
}

const tests = readdirSync(here).filter((f) => f.endsWith('.test.ts')).sort();
const outdir = mkdtempSync(join(tmpdir(), 'shlight-unit-'));
try {
  await build({
    entryPoints: tests.map((f) => join(here, f)),
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    outdir,
    outExtension: { '.js': '.mjs' },
    sourcemap: 'inline',
    logLevel: 'warning',
  });
  const files = tests.map((f) => join(outdir, f.replace(/\.ts$/, '.mjs')));
  const r = spawnSync(process.execPath, ['--enable-source-maps', '--test', ...process.argv.slice(2), ...files], {
    stdio: 'inherit',
    env: { ...process.env, SHLIGHT_FIXTURES: join(fixtures, 'out'), SHLIGHT_DATA: resolve(viewer, '../data'), SHLIGHT_BIN: bin },
  });
  process.exitCode = r.status ?? 1;
} finally {
  rmSync(outdir, { recursive: true, force: true });
}
