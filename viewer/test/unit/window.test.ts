import assert from 'node:assert/strict';
import { test } from 'node:test';
import { dering, sphereMinimum } from '../../src/sh/dering.js';
import {
  autoExposure,
  clampedCosineFactors,
  defaultWindow,
  meanLuminance,
  parseWindowSpec,
  phongFactors,
  resolveWindow,
  rustFloatString,
  scaleBands,
  windowFactors,
  windowToString,
} from '../../src/sh/window.js';
import { NO_FIXTURES, coeffsOf, manifest, readJson, relErrPerChannel } from './fixtures.js';

test('windows equal the CLI\'s (`shlight project --window SPEC`): resolved name and factors', (t) => {
  const m = manifest();
  if (!m) return t.skip(NO_FIXTURES);
  let worst = 0;
  let deringWorst = 0;
  for (const w of m.windows) {
    const base = coeffsOf(readJson(w.base));
    const ref = readJson<{ coefficients: number[][]; window: string }>(w.ref);
    const spec = parseWindowSpec(w.spec);
    let got: Float64Array;
    let name: string;
    if (spec.kind === 'dering') {
      const t0 = performance.now();
      const r = dering(w.lmax, 3, base, spec.family);
      name = windowToString(r.window);
      got = r.coeffs;
      const err = relErrPerChannel(got, coeffsOf(ref));
      deringWorst = Math.max(deringWorst, err);
      t.diagnostic(`lmax ${w.lmax} ${w.spec}: CLI ${ref.window}, TS ${name} (${(performance.now() - t0).toFixed(0)} ms), rel err ${err.toExponential(2)}`);
    } else {
      const win = resolveWindow(spec, w.lmax);
      name = windowToString(win);
      got = base.slice();
      scaleBands(got, w.lmax, 3, windowFactors(win, w.lmax));
      worst = Math.max(worst, relErrPerChannel(got, coeffsOf(ref)));
    }
    assert.equal(name, ref.window, `lmax ${w.lmax} ${w.spec}`);
  }
  t.diagnostic(`fixed and default windows: max rel err ${worst.toExponential(2)}; dering: ${deringWorst.toExponential(2)}`);
  assert.ok(worst < 1e-12);
  assert.ok(deringWorst < 1e-9);
});

test('window closed forms, defaults and spec errors', () => {
  const h = windowFactors({ family: 'hanning', param: 4 }, 5);
  assert.deepEqual(Array.from(h).map((v) => +v.toFixed(12)), [1, +(0.5 * (1 + Math.cos(Math.PI / 4))).toFixed(12), 0.5, +(0.5 * (1 + Math.cos((3 * Math.PI) / 4))).toFixed(12), 0, 0]);
  // Gaussian and Laplacian defaults damp band lmax as the default Hanning does.
  for (const lmax of [1, 4, 8]) {
    const top = windowFactors(defaultWindow('hanning', lmax), lmax)[lmax];
    for (const f of ['gaussian', 'laplacian'] as const) {
      assert.ok(Math.abs(windowFactors(defaultWindow(f, lmax), lmax)[lmax] - top) < 1e-14);
    }
  }
  assert.equal(windowToString(defaultWindow('lanczos', 8)), 'lanczos:w=9');
  assert.equal(rustFloatString(1e-7), '0.0000001');
  assert.equal(rustFloatString(2.5e21), '2500000000000000000000');
  assert.equal(rustFloatString(-1.25e-8), '-0.0000000125');
  assert.deepEqual(parseWindowSpec(' Dering:Family=Sinc4 '), { kind: 'dering', family: 'sinc4' });
  assert.deepEqual(parseWindowSpec('HANNING'), { kind: 'default', family: 'hanning' });
  assert.deepEqual(parseWindowSpec('gaussian:t=0.5'), { kind: 'fixed', window: { family: 'gaussian', param: 0.5 } });
  const bad: [string, RegExp][] = [
    ['hamming', /unknown window;/],
    ['hanning:x=3', /takes the parameter w, not "x"/],
    ['hanning:w=abc', /"abc" is not a number/],
    ['hanning:w=0', /must be finite and > 0/],
    ['gaussian:t=-1', /must be finite and >= 0/],
    ['none:w=1', /none takes no parameter/],
    ['dering:foo=bar', /dering takes only family=FAMILY/],
    ['dering:family=box', /unknown window family "box"/],
    ['lanczos:3', /expected w=VALUE after the colon/],
  ];
  for (const [s, re] of bad) assert.throws(() => parseWindowSpec(s), re, s);
});

test('zonal factors Â_l and the Phong lobe; auto exposure', () => {
  const a = clampedCosineFactors(6);
  const want = [Math.PI, (2 * Math.PI) / 3, Math.PI / 4, 0, -Math.PI / 24, 0, Math.PI / 64];
  a.forEach((v, l) => assert.ok(Math.abs(v - want[l]) < 1e-15, `l ${l}`));
  const ph = phongFactors(16, 4);
  assert.equal(ph[0], 1);
  assert.ok(Math.abs(ph[1] - 17 / 18) < 1e-15);
  // Uniform radiance 1: c00 = 2√π, mean 1, exposure log2(0.4) as f32.
  const c = [2 * Math.sqrt(Math.PI), 2 * Math.sqrt(Math.PI), 2 * Math.sqrt(Math.PI)];
  assert.ok(Math.abs(meanLuminance(c) - 1) < 1e-15);
  assert.equal(autoExposure(c), Math.fround(Math.log2(0.4)));
  assert.equal(autoExposure([0, 0, 0]), 0);
  assert.equal(autoExposure([-1, -1, -1]), 0);
  assert.ok(Math.abs(meanLuminance([1, 0, 0]) - 0.2126 / (2 * Math.sqrt(Math.PI))) < 1e-16);
});

test('sphere minimum finds the pole of a tilted dipole', () => {
  const d = [0.36, 0.48, 0.8];
  const [v, at] = sphereMinimum(1, 1, [0, d[1], d[2], d[0]], 0);
  assert.ok(Math.abs(v + 0.4886025119029199) < 1e-12, String(v));
  assert.ok(at[0] * d[0] + at[1] * d[1] + at[2] * d[2] < -1 + 1e-10);
});
