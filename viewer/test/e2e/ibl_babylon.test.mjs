// The glTF image-based light of `shlight ibl --format gltf`, checked by the programs that read
// it: the Khronos glTF validator (no errors) and Babylon.js, the reference implementation of
// EXT_lights_image_based, whose loader runs in node on a NullEngine. The GPU upload of the RGBD
// faces is stubbed (RawCubeTexture.updateRGBDAsync records what it is given); the irradiance a
// PBR material would receive is computed as Babylon's shader does (pbrBlockReflection:
// irradianceVector = reflectionMatrix · normalW; harmonicsFunctions' polynomial, which is
// E/π) at the world normal of each glTF normal under the loader's __root__ node, and compared
// with shlight's own irradiance SH (irradiance.json, evaluated here with the real SH basis).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import validator from 'gltf-validator';
import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import { Scene } from '@babylonjs/core/scene.js';
import { Vector3 } from '@babylonjs/core/Maths/math.vector.js';
import { RawCubeTexture } from '@babylonjs/core/Materials/Textures/rawCubeTexture.js';
import { InternalTexture } from '@babylonjs/core/Materials/Textures/internalTexture.js';
import '@babylonjs/core/Materials/Textures/baseTexture.polynomial.js'; // BaseTexture.sphericalPolynomial
import { LoadAssetContainerAsync } from '@babylonjs/core/Loading/sceneLoader.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import '@babylonjs/loaders/glTF/2.0/index.js';
import { SHLIGHT, LIGHT, outDir } from './lib/paths.mjs';

const dir = outDir('ibl_babylon');
const f = (n) => path.join(dir, n);
execFileSync(SHLIGHT, ['ibl', LIGHT, '-o', dir, '--size', '16', '--format', 'gltf'], { stdio: ['ignore', 'pipe', 'pipe'] });
const gltfText = fs.readFileSync(f('ibl.gltf'), 'utf8');
const gltf = JSON.parse(gltfText);

test('the Khronos glTF validator reports no errors', async () => {
  const r = await validator.validateBytes(new TextEncoder().encode(gltfText), {
    uri: 'ibl.gltf',
    externalResourceFunction: (uri) => Promise.resolve(new Uint8Array(fs.readFileSync(f(decodeURIComponent(uri))))),
  });
  const bad = r.issues.messages.filter((m) => m.severity === 0);
  assert.equal(r.issues.numErrors, 0, JSON.stringify(bad));
});

/** Babylon's scene after loading the document (images inlined as data URIs: no file access). */
async function loadInBabylon(useRightHandedSystem) {
  const doc = structuredClone(gltf);
  // A node for the content the light falls on (a mesh would sit here): its world matrix is what
  // Babylon applies to a glTF normal.
  doc.nodes = [{ name: 'content' }];
  doc.scenes[0].nodes = [0];
  for (const im of doc.images) {
    im.uri = 'data:image/png;base64,' + fs.readFileSync(f(im.uri)).toString('base64');
  }
  const engine = new NullEngine();
  const scene = new Scene(engine);
  scene.useRightHandedSystem = useRightHandedSystem;
  const uploads = [];
  RawCubeTexture.prototype.updateRGBDAsync = async function (data, sphericalPolynomial, lodScale) {
    uploads.push({ texture: this, data, lodScale, sphericalPolynomial });
    this._texture._sphericalPolynomial = sphericalPolynomial;
    this._texture.isReady = true;
    return this._texture;
  };
  // GPU stubs: the cube texture is a bare InternalTexture; the RGBD upload records its input and
  // stores the spherical polynomial where Babylon's own upload puts it.
  engine.createRawCubeTexture = (data, size) => {
    const t = new InternalTexture(engine, 0);
    t.isCube = true;
    t.width = t.height = t.baseWidth = t.baseHeight = size;
    return t;
  };
  const source = 'data:' + JSON.stringify(doc);
  const container = await LoadAssetContainerAsync(source, scene, { pluginExtension: '.gltf' });
  container.addAllToScene();
  return { scene, container, uploads };
}

/** shlight's irradiance E(n) from irradiance.json (our real SH basis, no Condon–Shortley phase). */
function shlightIrradiance(n) {
  const e = JSON.parse(fs.readFileSync(f('irradiance.json'), 'utf8'));
  const c = e.coefficients;
  const [x, y, z] = n;
  const basis = [
    0.5 * Math.sqrt(1 / Math.PI),
    Math.sqrt(3 / (4 * Math.PI)) * y,
    Math.sqrt(3 / (4 * Math.PI)) * z,
    Math.sqrt(3 / (4 * Math.PI)) * x,
    0.5 * Math.sqrt(15 / Math.PI) * x * y,
    0.5 * Math.sqrt(15 / Math.PI) * y * z,
    0.25 * Math.sqrt(5 / Math.PI) * (3 * z * z - 1),
    0.5 * Math.sqrt(15 / Math.PI) * x * z,
    0.25 * Math.sqrt(15 / Math.PI) * (x * x - y * y),
  ];
  return [0, 1, 2].map((k) => basis.reduce((s, b, i) => s + b * c[i][k], 0));
}

/** Babylon's E(d) = π · computeEnvironmentIrradiance(d), the SPHERICAL_HARMONICS branch of
 * harmonicsFunctions (PBRMaterial's default, brdf.useSphericalHarmonics) on the uniforms
 * vSphericalL* = sphericalPolynomial.preScaledHarmonics, as materialHelper binds them. */
function babylonIrradiance(sp, d) {
  const h = sp.preScaledHarmonics;
  const [x, y, z] = [d.x, d.y, d.z];
  const terms = [[h.l00, 1], [h.l1_1, y], [h.l10, z], [h.l11, x], [h.l2_2, y * x], [h.l2_1, y * z],
    [h.l20, 3 * z * z - 1], [h.l21, z * x], [h.l22, x * x - y * y]];
  return [0, 1, 2].map((k) => Math.PI * terms.reduce((s, [v, t]) => s + [v.x, v.y, v.z][k] * t, 0));
}

/** 50 unit normals, a Fibonacci spiral. */
const normals = Array.from({ length: 50 }, (_, i) => {
  const z = 1 - (2 * i + 1) / 50;
  const r = Math.sqrt(1 - z * z);
  const phi = i * Math.PI * (3 - Math.sqrt(5));
  return [r * Math.cos(phi), r * Math.sin(phi), z];
});

test("Babylon.js loads the document and lights a glTF normal as shlight does (default left-handed scene)", async (t) => {
  const { scene, container, uploads } = await loadInBabylon(false);
  assert.equal(scene.useRightHandedSystem, false);
  assert.equal(new PBRMaterial('probe', scene).brdf.useSphericalHarmonics, true, 'PBR materials evaluate the harmonics');
  assert.equal(uploads.length, 1, 'one cube texture uploaded');
  const up = uploads[0];
  const light = gltf.extensions.EXT_lights_image_based.lights[0];
  assert.equal(up.data.length, light.specularImages.length);
  for (const faces of up.data) assert.equal(faces.length, 6);
  assert.equal(up.lodScale, (light.specularImages.length - 1) / Math.log2(light.specularImageSize));
  assert.equal(scene.environmentTexture, up.texture);
  assert.ok(container.meshes.find((m) => m.name === '__root__'), 'the loader made its __root__ node');
  const content = container.transformNodes.find((m) => m.name === 'content') ?? container.meshes.find((m) => m.name === 'content');
  assert.ok(content, 'the glTF node is in the scene');
  const world = content.computeWorldMatrix(true);
  assert.equal(up.texture.sphericalPolynomial, up.sphericalPolynomial, 'the texture exposes what the loader computed');
  const reflection = up.texture.getReflectionTextureMatrix();
  let worst = 0;
  for (const n of normals) {
    // glTF normal -> Babylon world (under __root__) -> the shader's irradianceVector.
    const nw = Vector3.TransformNormal(new Vector3(...n), world).normalize();
    const d = Vector3.TransformNormal(nw, reflection);
    const got = babylonIrradiance(up.texture.sphericalPolynomial, d);
    const want = shlightIrradiance(n);
    for (let k = 0; k < 3; k++) {
      const rel = Math.abs(got[k] - want[k]) / Math.abs(want[k]);
      worst = Math.max(worst, rel);
    }
  }
  t.diagnostic(`largest relative difference over 50 normals x RGB: ${worst.toExponential(2)}`);
  assert.ok(worst < 1e-4, `largest relative difference ${worst}`);
  // Without the x mirror the same comparison fails: the check can fail.
  let mirroredWorst = 0;
  for (const n of normals) {
    const d = Vector3.TransformNormal(new Vector3(...n), reflection);
    const got = babylonIrradiance(up.texture.sphericalPolynomial, d);
    const want = shlightIrradiance(n);
    for (let k = 0; k < 3; k++) mirroredWorst = Math.max(mirroredWorst, Math.abs(got[k] - want[k]) / Math.abs(want[k]));
  }
  assert.ok(mirroredWorst > 1e-2, `the frame matters: ${mirroredWorst}`);
});

test("in a right-handed Babylon scene the same document with rotation [0, 1, 0, 0] lights as shlight does", async (t) => {
  const saved = gltf.extensions.EXT_lights_image_based.lights[0].rotation;
  gltf.extensions.EXT_lights_image_based.lights[0].rotation = [0, 1, 0, 0];
  try {
    const { scene, container, uploads } = await loadInBabylon(true);
    assert.equal(scene.useRightHandedSystem, true);
    const up = uploads[0];
    const content = container.transformNodes.find((m) => m.name === 'content') ?? container.meshes.find((m) => m.name === 'content');
    const world = content.computeWorldMatrix(true);
    const reflection = up.texture.getReflectionTextureMatrix();
    let worst = 0;
    for (const n of normals) {
      const nw = Vector3.TransformNormal(new Vector3(...n), world).normalize();
      const d = Vector3.TransformNormal(nw, reflection);
      d.z *= -1; // REFLECTIONMAP_OPPOSITEZ: set for a cube texture in a right-handed scene
      const got = babylonIrradiance(up.texture.sphericalPolynomial, d);
      const want = shlightIrradiance(n);
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(got[k] - want[k]) / Math.abs(want[k]));
    }
    t.diagnostic(`largest relative difference: ${worst.toExponential(2)}`);
    assert.ok(worst < 1e-4, `largest relative difference ${worst}`);
  } finally {
    gltf.extensions.EXT_lights_image_based.lights[0].rotation = saved;
  }
});
