// The PRT GLB with its CPCA glossy transfer (`shlight prt export --cpca`), checked by the programs
// that read it: the Khronos glTF validator (no errors or warnings) and three.js's GLTFLoader (the
// custom attributes arrive, with the .cpca's cluster indices and weights).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import validator from 'gltf-validator';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { SHLIGHT, MESH_SMALL, outDir } from './lib/paths.mjs';

const dir = outDir('glb_consumers');
const f = (n) => path.join(dir, n);
const run = (...args) => execFileSync(SHLIGHT, args, { stdio: ['ignore', 'pipe', 'pipe'] });
run('prt', 'bake', MESH_SMALL, '--mode', 'shadowed', '--glossy', '--lmax', '3', '--samples', '32', '-o', f('b.prt'), '--quiet');
run('prt', 'compress', f('b.prt'), '--clusters', '4', '--pca', '5', '-o', f('b.cpca'));
run('prt', 'export', f('b.prt'), '--mesh', MESH_SMALL, '--cpca', f('b.cpca'), '-o', f('b.glb'));
const glb = fs.readFileSync(f('b.glb'));

/** The .cpca's assignment u32[V][G] and weights f32[V][G][P] (docs/formats.md). */
function readCpca(b) {
  const u = (o) => b.readUInt32LE(o);
  const [n, nv, gc, k, pca] = [u(20), u(24), u(28), u(32), u(36)];
  const a0 = 64 + 4 * (nv * 3 + k * (1 + pca) * n * n);
  const assignment = Array.from({ length: nv * gc }, (_, i) => u(a0 + 4 * i));
  const w0 = a0 + 4 * nv * gc;
  const weights = Array.from({ length: nv * gc * pca }, (_, i) => b.readFloatLE(w0 + 4 * i));
  return { nv, gc, pca, assignment, weights };
}

test('the Khronos glTF validator finds no errors or warnings', async () => {
  const r = await validator.validateBytes(new Uint8Array(glb));
  const bad = r.issues.messages.filter((m) => m.severity <= 1);
  assert.equal(r.issues.numErrors, 0, JSON.stringify(bad));
  assert.equal(r.issues.numWarnings, 0, JSON.stringify(bad));
});

test("three.js GLTFLoader exposes the CPCA attributes with the .cpca's values", async () => {
  const gltf = await new Promise((resolve, reject) =>
    new GLTFLoader().parse(glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength), '', resolve, reject));
  const mesh = gltf.scene.children[0];
  const a = mesh.geometry.attributes;
  const c = readCpca(fs.readFileSync(f('b.cpca')));
  assert.equal(a.position.count, c.nv);
  const p4 = Math.ceil(c.pca / 4);
  for (let v = 0; v < c.nv; v++) {
    assert.equal(a._sh_cpca_cluster.array[4 * v], c.assignment[v], `cluster of vertex ${v}`);
    for (let j = 0; j < c.pca; j++) {
      const attr = a[`_sh_cpca_w${Math.floor(j / 4)}`];
      assert.equal(attr.array[4 * v + (j % 4)], Math.fround(c.weights[v * c.pca + j]), `weight ${j} of vertex ${v}`);
    }
  }
  assert.ok(a[`_sh_cpca_w${p4 - 1}`] && !a[`_sh_cpca_w${p4}`]);
  const info = mesh.geometry.userData.shlight_cpca;
  assert.equal(info.clusters, 4);
  assert.equal(info.pca, 5);
  assert.equal(typeof info.cluster_matrices, 'number');
});
