import assert from 'node:assert/strict';
import { test } from 'node:test';
import { evalBasis, evalCoefficients, normalizeDirection, numCoeffs, shIndex } from '../../src/sh/basis.js';
import { NO_FIXTURES, manifest, maxAbsDiff, readJson } from './fixtures.js';

test('basis equals `shlight basis` at lmax 8 (1e-12)', (t) => {
  const m = manifest();
  if (!m) return t.skip(NO_FIXTURES);
  const ref = readJson<{ lmax: number; values: number[][] }>(m.basis.ref);
  assert.equal(ref.lmax, 8);
  const out = new Float64Array(numCoeffs(8));
  let worst = 0;
  m.basis.dirs.forEach((d, k) => {
    const [x, y, z] = normalizeDirection(d);
    evalBasis(8, x, y, z, out);
    worst = Math.max(worst, maxAbsDiff(out, ref.values[k]));
  });
  t.diagnostic(`basis lmax 8, ${m.basis.dirs.length} directions: max abs error ${worst.toExponential(2)}`);
  assert.ok(worst < 1e-12, `max abs error ${worst}`);
});

test('basis: the first nine polynomials, index order, offsets, Float32Array', () => {
  const [x, y, z] = normalizeDirection([0.3, -0.4, 0.7]);
  const want = [
    0.28209479177387814, 0.4886025119029199 * y, 0.4886025119029199 * z, 0.4886025119029199 * x,
    1.0925484305920792 * x * y, 1.0925484305920792 * y * z, 0.31539156525252005 * (3 * z * z - 1),
    1.0925484305920792 * x * z, 0.5462742152960396 * (x * x - y * y),
  ];
  const out = new Float64Array(12).fill(7);
  evalBasis(2, x, y, z, out, 2);
  assert.ok(maxAbsDiff(out.subarray(2, 11), want) < 1e-15);
  assert.equal(out[0], 7);
  assert.equal(out[11], 7);
  const f32 = new Float32Array(9);
  evalBasis(2, x, y, z, f32);
  assert.ok(maxAbsDiff(f32, want) < 1e-7);
  assert.equal(shIndex(3, -2), 10);
  assert.equal(numCoeffs(8), 81);
  assert.throws(() => evalBasis(2, x, y, z, new Float64Array(8)), /needed/);
  assert.throws(() => evalBasis(-1, x, y, z, out), /out of range/);
  assert.throws(() => normalizeDirection([0, 0, 0]), /cannot be normalized/);
  assert.throws(() => normalizeDirection([NaN, 0, 1]), /cannot be normalized/);
});

test('basis is orthonormal (Gauss–Legendre × uniform azimuth quadrature, lmax 10) and beyond lmax 8', () => {
  const lmax = 10;
  const n = numCoeffs(lmax);
  // Gauss–Legendre nodes in z by Newton on P_N, N = 16 (exact for degree ≤ 31), 32 azimuths.
  const N = 16;
  const nodes: [number, number][] = [];
  for (let i = 1; i <= N; i++) {
    let x = Math.cos((Math.PI * (i - 0.25)) / (N + 0.5));
    for (let it = 0; it < 50; it++) {
      let p0 = 1, p1 = x;
      for (let k = 2; k <= N; k++) [p0, p1] = [p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k];
      const dp = (N * (x * p1 - p0)) / (x * x - 1);
      x -= p1 / dp;
      if (it === 49) nodes.push([x, 2 / ((1 - x * x) * dp * dp)]);
    }
  }
  const gram = new Float64Array(n * n);
  const y = new Float64Array(n);
  const nAz = 32;
  for (const [z, w] of nodes) {
    const s = Math.sqrt(1 - z * z);
    for (let a = 0; a < nAz; a++) {
      const phi = (2 * Math.PI * (a + 0.5)) / nAz;
      evalBasis(lmax, s * Math.cos(phi), s * Math.sin(phi), z, y);
      const wt = (w * 2 * Math.PI) / nAz;
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) gram[i * n + j] += wt * y[i] * y[j];
    }
  }
  let worst = 0;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) worst = Math.max(worst, Math.abs(gram[i * n + j] - (i === j ? 1 : 0)));
  assert.ok(worst < 1e-12, `max |G − I| = ${worst}`);
  // A constant 1 has c_0 = 2√π: Σ c_i y_i reconstructs it.
  const c = new Float64Array(3 * n);
  c[0] = c[1] = c[2] = 2 * Math.sqrt(Math.PI);
  const out = [0, 0, 0];
  evalCoefficients(lmax, 3, c, 0, 1, 0, new Float64Array(n), out);
  assert.ok(Math.abs(out[1] - 1) < 1e-15);
});
