import assert from 'node:assert/strict';
import { test } from 'node:test';
import { effectiveTransfer, packAssignWeights, packInterreflectedGrey, packLight, packProjections, packTransfer } from '../../src/lighting.js';
import type { DiffuseTransfer, GlossyTransfer } from '../../src/scene.js';

// A small random grey transfer: 5 vertices, lmax 2 (n = 9: two full texels and one with 1 of 4).
function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
}
const V = 5, LMAX = 2, N = 9;
function transfer(): DiffuseTransfer {
  const r = rng(7);
  const layer = () => Float32Array.from({ length: V * N }, r);
  return { lmax: LMAX, channels: 1, albedoBaked: false, samples: null, unshadowed: layer(), shadowed: layer(), bounces: [layer(), layer()] };
}

// What the relight pass computes from the packed data (render/materials.ts diffuseRelightPackedMaterial).
function relightPacked(data: Float32Array, q: number, layers: number, first: number, count: number, albedo: Float32Array | null, light: Float32Array, nUse: number): number[] {
  const qn = Math.ceil(nUse / 4);
  const pl = { r: new Float32Array(4 * qn), g: new Float32Array(4 * qn), b: new Float32Array(4 * qn) };
  packLight(light, nUse, pl);
  const out: number[] = [];
  for (let p = 0; p < V; p++) {
    const rho = albedo ? [albedo[3 * p], albedo[3 * p + 1], albedo[3 * p + 2]] : [1, 1, 1];
    const w = rho.slice(), b = [0, 0, 0];
    for (let l = 0; l < count; l++) {
      const base = ((p * layers + first + l) * q) * 4;
      const s = [0, 0, 0];
      for (let k = 0; k < 4 * qn; k++) {
        s[0] += data[base + k] * pl.r[k];
        s[1] += data[base + k] * pl.g[k];
        s[2] += data[base + k] * pl.b[k];
      }
      for (let c = 0; c < 3; c++) { b[c] += w[c] * s[c]; w[c] *= rho[c]; }
    }
    out.push(...b);
  }
  return out;
}

// The reference: effectiveTransfer's records dotted with the light (the former vertex shader).
function relightReference(t: DiffuseTransfer, kind: 'unshadowed' | 'shadowed' | 'interreflected', albedo: Float32Array, light: Float32Array, nUse: number): number[] {
  const e = effectiveTransfer(t, kind, albedo, V);
  const out: number[] = [];
  for (let p = 0; p < V; p++) {
    for (let c = 0; c < 3; c++) {
      let s = 0;
      for (let i = 0; i < nUse; i++) s += e[(p * N + i) * 4 + c] * light[3 * i + c];
      out.push(s);
    }
  }
  return out;
}

test('packed diffuse transfer: the relight of every mode, lmax in use and albedo equals effectiveTransfer · L', () => {
  const t = transfer();
  const pk = packTransfer(t, V);
  assert.equal(pk.q, 3);
  assert.equal(pk.layers, 4);
  const r = rng(11);
  const light = Float32Array.from({ length: 3 * N }, r);
  const coloured = Float32Array.from({ length: 3 * V }, () => 0.5 + 0.4 * r());
  const grey = new Float32Array(3 * V);
  for (let v = 0; v < V; v++) grey.fill(0.3 + 0.1 * v, 3 * v, 3 * v + 3);
  for (const albedo of [coloured, grey]) {
    for (const nUse of [1, 4, 9]) {
      for (const kind of ['unshadowed', 'shadowed', 'interreflected'] as const) {
        const first = kind === 'unshadowed' ? pk.unshadowed! : pk.shadowed!;
        const count = kind === 'interreflected' ? 3 : 1;
        const got = relightPacked(pk.data, pk.q, pk.layers, first, count, albedo, light, nUse);
        const want = relightReference(t, kind, albedo, light, nUse);
        got.forEach((g, i) => assert.ok(Math.abs(g - want[i]) <= 1e-5 * (1 + Math.abs(want[i])), `${kind} n=${nUse} [${i}]: ${g} vs ${want[i]}`));
      }
      // Interreflected folded (grey albedo only): one layer, the albedo inside.
      const folded = packInterreflectedGrey(t, albedo, V);
      if (albedo === coloured) { assert.equal(folded, null); continue; }
      assert.ok(folded);
      const got = relightPacked(folded!, pk.q, 1, 0, 1, null, light, nUse);
      const want = relightReference(t, 'interreflected', albedo, light, nUse);
      got.forEach((g, i) => assert.ok(Math.abs(g - want[i]) <= 1e-5 * (1 + Math.abs(want[i])), `folded n=${nUse} [${i}]: ${g} vs ${want[i]}`));
    }
  }
});

test('packed CPCA assignment and weights: [k, w_0 … w_pca−1] per (vertex, channel), zero-padded to whole texels', () => {
  const pca = 6, channels = 3;
  const assignment = Uint32Array.from({ length: V * channels }, (_, i) => i % 4);
  const weights = Float32Array.from({ length: V * channels * pca }, (_, i) => i + 0.5);
  const g = { pca, channels, assignment, weights } as unknown as GlossyTransfer;
  const { data, records } = packAssignWeights(g, V);
  assert.equal(records, V * channels * 2);
  for (let pt = 0; pt < V * channels; pt++) {
    assert.equal(data[pt * 8], assignment[pt]);
    for (let j = 0; j < pca; j++) assert.equal(data[pt * 8 + 1 + j], weights[pt * pca + j]);
    assert.equal(data[pt * 8 + 7], 0);
  }
});

test('packed CPCA products: record (m·q + s)·3 + c holds coefficients 4s … 4s+3 of matrix m, light channel c', () => {
  const clusters = 2, pca = 1, n = 9, q = 3, mats = clusters * (1 + pca);
  const g = { clusters, pca, n } as unknown as GlossyTransfer;
  const proj = Float32Array.from({ length: mats * n * 4 }, (_, i) => i + 1);
  const out = packProjections(g, proj, new Float32Array(mats * q * 3 * 4).fill(-1));
  for (let m = 0; m < mats; m++) {
    for (let s = 0; s < q; s++) {
      for (let c = 0; c < 3; c++) {
        for (let k = 0; k < 4; k++) {
          const i = 4 * s + k;
          assert.equal(out[((m * q + s) * 3 + c) * 4 + k], i < n ? proj[4 * (m * n + i) + c] : 0);
        }
      }
    }
  }
});
