import assert from 'node:assert/strict';
import { test } from 'node:test';
import { evalBasis, numCoeffs } from '../../src/sh/basis.js';
import {
  ShRotation,
  checkRotation,
  matrixFromAxisAngle,
  matrixFromEulerZyz,
  matrixFromQuaternion,
  multiplyMatrices,
  rotateCoefficients,
  transposeMatrix,
} from '../../src/sh/rotation.js';
import { matrixFromYawPitchRoll, matrixSpec, parseRotationSpec, toRadians, yawPitchRollSpec } from '../../src/sh/spec.js';
import { clampedCosineFactors } from '../../src/sh/window.js';
import { NO_FIXTURES, coeffsOf, manifest, maxAbsDiff, norm, readJson } from './fixtures.js';

test('rotation equals `shlight rotate` for lmax 0..8 and every spec kind (1e-5 of the norm)', (t) => {
  const m = manifest();
  if (!m) return t.skip(NO_FIXTURES);
  const rot = new ShRotation(8);
  let worst = 0;
  let worstMat = 0;
  for (const c of m.rotations) {
    const input = coeffsOf(readJson(c.input));
    const refFile = readJson<{ coefficients: number[][]; rotation_applied: number[][] }>(c.ref);
    const want = coeffsOf(refFile);
    const r = parseRotationSpec(c.spec);
    worstMat = Math.max(worstMat, maxAbsDiff(r, refFile.rotation_applied.flat()));
    rot.setMatrix(r, c.lmax);
    const got = new Float64Array(input.length);
    rot.apply(input, got, c.lmax, 3);
    worst = Math.max(worst, maxAbsDiff(got, want) / norm(want));
  }
  t.diagnostic(
    `${m.rotations.length} rotations vs CLI: max |Δ|/‖v‖ = ${worst.toExponential(2)}; max |ΔR| of the parsed specs = ${worstMat.toExponential(2)}`,
  );
  assert.ok(worst < 1e-5, `relative error ${worst}`);
  assert.ok(worstMat < 1e-14, `matrix error ${worstMat}`);
});

function randomRotation(rand: () => number): Float64Array {
  return matrixFromQuaternion([2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1]);
}
function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

test('rotation bands are orthogonal, compose, invert by transposition; band 1 is R permuted', () => {
  const rand = lcg(7);
  const lmax = 8;
  const a = new ShRotation(lmax), b = new ShRotation(lmax), ab = new ShRotation(lmax), inv = new ShRotation(lmax);
  let worst = 0;
  for (let trial = 0; trial < 5; trial++) {
    const r1 = randomRotation(rand), r2 = randomRotation(rand);
    a.setMatrix(r1); b.setMatrix(r2); ab.setMatrix(multiplyMatrices(r1, r2)); inv.setMatrix(transposeMatrix(r1));
    for (let l = 0; l <= lmax; l++) {
      const w = 2 * l + 1;
      const [da, db, dab, di] = [a.bands[l], b.bands[l], ab.bands[l], inv.bands[l]];
      for (let i = 0; i < w; i++) {
        for (let j = 0; j < w; j++) {
          let prod = 0, gram = 0;
          for (let k = 0; k < w; k++) {
            prod += da[i * w + k] * db[k * w + j];
            gram += da[i * w + k] * da[j * w + k];
          }
          worst = Math.max(worst, Math.abs(prod - dab[i * w + j]), Math.abs(gram - (i === j ? 1 : 0)), Math.abs(di[i * w + j] - da[j * w + i]));
        }
      }
    }
    const axis = [1, 2, 0];
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) assert.equal(a.bands[1][3 * i + j], r1[3 * axis[i] + axis[j]]);
  }
  assert.ok(worst < 1e-12, `max error ${worst}`);
});

test('rotation semantics: a clamped-cosine lobe at d moves to R d; z-rotation closed form', () => {
  const lmax = 6;
  const n = numCoeffs(lmax);
  const A = clampedCosineFactors(lmax);
  // A zonal kernel about the unit d has coefficients k_l y_lm(d) (addition theorem); any k_l will
  // do, here the clamped cosine's Â_l.
  const lobe = (d: number[]) => {
    const y = new Float64Array(n);
    evalBasis(lmax, d[0], d[1], d[2], y);
    for (let l = 0; l <= lmax; l++) for (let i = l * l; i < (l + 1) * (l + 1); i++) y[i] *= A[l];
    return y;
  };
  const d = [0.36, 0.48, 0.8];
  const r = matrixFromAxisAngle([0.2, -1, 0.4], toRadians(71));
  const rd = [0, 1, 2].map((i) => r[3 * i] * d[0] + r[3 * i + 1] * d[1] + r[3 * i + 2] * d[2]);
  const got = rotateCoefficients(r, lmax, lobe(d), 1);
  assert.ok(maxAbsDiff(got, lobe(rd)) < 1e-13);
  // About z by α: D[m][m] = cos mα, D[m][−m] = −sin mα, D[−m][m] = sin mα (m > 0).
  const alpha = 0.7;
  const rz = new ShRotation(8).setMatrix(matrixFromAxisAngle([0, 0, 1], alpha));
  for (let l = 0; l <= 8; l++) {
    const w = 2 * l + 1;
    for (let m = 1; m <= l; m++) {
      const p = l + m, q = l - m;
      assert.ok(Math.abs(rz.bands[l][p * w + p] - Math.cos(m * alpha)) < 1e-13);
      assert.ok(Math.abs(rz.bands[l][p * w + q] + Math.sin(m * alpha)) < 1e-13);
      assert.ok(Math.abs(rz.bands[l][q * w + p] - Math.sin(m * alpha)) < 1e-13);
    }
  }
});

test('rotation specs: kinds, short forms, errors like the CLI', () => {
  const same = (a: ArrayLike<number>, b: ArrayLike<number>) => assert.ok(maxAbsDiff(a, b) < 1e-15);
  same(parseRotationSpec('axis:0,1,0,90'), parseRotationSpec('axis-angle:0,1,0,90'));
  same(parseRotationSpec('zyz:10,20,30'), parseRotationSpec('euler-zyz: 10 , 20,30'));
  same(parseRotationSpec('quat:1,0,0,0'), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  same(parseRotationSpec('euler-zyz:30,45,60'), matrixFromEulerZyz(toRadians(30), toRadians(45), toRadians(60)));
  // A light on +z turned 90° about y is on +x.
  const ry = parseRotationSpec('axis-angle:0,1,0,90');
  assert.ok(Math.abs(ry[2 * 3 + 2]) < 1e-15 && Math.abs(ry[0 * 3 + 2] - 1) < 1e-15);
  const m = parseRotationSpec('matrix:-1,0,0,0,1,0,0,0,-1');
  same(m, [-1, 0, 0, 0, 1, 0, 0, 0, -1]);
  same(parseRotationSpec(matrixSpec(ry)), ry);
  const cases: [string, RegExp][] = [
    ['axis-angle', /expected KIND:VALUES/],
    ['spin:1,2,3', /unknown kind 'spin'/],
    ['axis-angle:0,1,0', /needs 4 comma-separated numbers, got 3 in '0,1,0'/],
    ['euler-zyz:1,x,3', /'x' is not a number \(in '1,x,3'\)/],
    ['euler-zyz:1,inf,3', /'inf' is not finite/],
    ['axis-angle:0,0,0,30', /cannot be normalized/],
    ['quaternion:0,0,0,0', /finite and non-zero/],
    ['matrix:1,0.1,0,0,1,0,0,0,1', /not orthonormal/],
    ['matrix:1,0,0,0,1,0,0,0,-1', /reflection/],
    ['matrix:1,0,0,0,1,0,0,0', /needs 9/],
    ['euler-zyz:0x10,0,0', /not a number/],
  ];
  for (const [spec, re] of cases) assert.throws(() => parseRotationSpec(spec), re, spec);
  checkRotation(parseRotationSpec('quaternion:0.8,0.1,-0.5,0.3'));
});

test('yaw/pitch/roll: R = Ry(yaw)·Rx(pitch)·Rz(roll); yaw alone is axis-angle about +y', () => {
  const same = (a: ArrayLike<number>, b: ArrayLike<number>) => assert.ok(maxAbsDiff(a, b) < 1e-15);
  same(matrixFromYawPitchRoll(40, 0, 0), parseRotationSpec('axis-angle:0,1,0,40'));
  same(matrixFromYawPitchRoll(0, 25, 0), parseRotationSpec('axis-angle:1,0,0,25'));
  same(matrixFromYawPitchRoll(0, 0, -15), parseRotationSpec('axis-angle:0,0,1,-15'));
  const ypr = matrixFromYawPitchRoll(30, -20, 10);
  const want = multiplyMatrices(multiplyMatrices(parseRotationSpec('axis:0,1,0,30'), parseRotationSpec('axis:1,0,0,-20')), parseRotationSpec('axis:0,0,1,10'));
  same(ypr, want);
  same(parseRotationSpec(yawPitchRollSpec(30, -20, 10)), ypr);
});

test('rotation: no allocation per frame; lower lmax through a larger object; bad sizes', () => {
  const rot = new ShRotation(8);
  const r = matrixFromEulerZyz(0.3, 1.1, -0.4);
  const rand = lcg(3);
  const v = Float64Array.from({ length: 81 * 3 }, () => rand() - 0.5);
  const full = new Float64Array(81 * 3);
  rot.setMatrix(r).apply(v, full, 8, 3);
  const low = new Float64Array(25 * 3);
  rot.apply(v.subarray(0, 75), low, 4, 3);
  assert.deepEqual(Array.from(low), Array.from(full.subarray(0, 75)));
  const f32 = new Float32Array(81 * 3);
  rot.apply(v, f32, 8, 3);
  assert.ok(maxAbsDiff(f32, full) < 1e-6);
  // Generic channel count equals the RGB fast path.
  const one = new Float64Array(81);
  const ch0 = Float64Array.from({ length: 81 }, (_, i) => v[3 * i]);
  rot.apply(ch0, one, 8, 1);
  assert.ok(maxAbsDiff(one, Array.from({ length: 81 }, (_, i) => full[3 * i])) < 1e-15);
  rot.setMatrix(r, 3);
  assert.throws(() => rot.apply(v, full, 8, 3), /cannot be rotated/);
  assert.throws(() => new ShRotation(41), /out of range/);
  assert.throws(() => rot.apply(v.subarray(0, 10), full, 3, 3), /needed/);
});
