// The glTF image-based light of `shlight ibl --format gltf`, checked by the programs that read
// it: the Khronos glTF validator (no errors) and Babylon.js, the reference implementation of
// EXT_lights_image_based, whose loader runs in node on a NullEngine. The GPU upload of the RGBD
// faces is stubbed (RawCubeTexture.updateRGBDAsync records what it is given); the irradiance a
// PBR material would receive is computed as Babylon's shader does (pbrBlockReflection:
// irradianceVector = reflectionMatrix · normalW; harmonicsFunctions' polynomial, which is
// E/π) at the world normal of each glTF normal under the loader's __root__ node, and compared
// with shlight's own irradiance SH (irradiance.json, evaluated here with the real SH basis).
// The specular faces' orientation is checked by Babylon too: the mip-0 faces exactly as the
// loader hands them to the GPU upload go through Babylon's own cube-map reader
// (CubeMapToSphericalPolynomialTools, its file-face orientation of a GL cube), whose irradiance
// must match shlight's; mirrored, swapped or flipped face layouts must not.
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
import { CubeMapToSphericalPolynomialTools } from '@babylonjs/core/Misc/HighDynamicRange/cubemapToSphericalPolynomial.js';
import zlib from 'node:zlib';
import { SHLIGHT, LIGHT, outDir } from './lib/paths.mjs';

const dir = outDir('ibl_babylon');
const f = (n) => path.join(dir, n);
execFileSync(SHLIGHT, ['ibl', LIGHT, '-o', dir, '--size', '64', '--format', 'gltf'], { stdio: ['ignore', 'pipe', 'pipe'] });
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

/** An 8-bit RGBA, non-interlaced PNG (what the RGBD faces are): width and the raw RGBA bytes. */
function decodePng(bytes) {
  const buf = Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  assert.equal(buf.toString('latin1', 1, 4), 'PNG');
  let at = 8;
  let width = 0, height = 0;
  const idat = [];
  while (at < buf.length) {
    const len = buf.readUInt32BE(at);
    const type = buf.toString('latin1', at + 4, at + 8);
    const body = buf.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      assert.deepEqual([body[8], body[9], body[12]], [8, 6, 0], 'RGBA8, not interlaced');
    } else if (type === 'IDAT') {
      idat.push(body);
    }
    at += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = 4 * width;
  const out = new Uint8Array(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= 4 ? out[y * stride + i - 4] : 0;
      const b = y > 0 ? out[(y - 1) * stride + i] : 0;
      const c = i >= 4 && y > 0 ? out[(y - 1) * stride + i - 4] : 0;
      const p = a + b - c;
      const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      out[y * stride + i] = (line[i] + pred) & 255;
    }
  }
  return { width, rgba: out };
}

/** RGBD to linear RGBA floats as Babylon's rgbdDecode shader does (fromRGBD: toLinearSpace =
 * pow 2.2 of rgb/255, divided by alpha/255). */
function fromRgbd(rgba) {
  const out = new Float32Array(rgba.length);
  for (let i = 0; i < rgba.length; i += 4) {
    const d = rgba[i + 3] / 255;
    for (let k = 0; k < 3; k++) out[i + k] = Math.pow(rgba[i + k] / 255, 2.2) / d;
    out[i + 3] = 1;
  }
  return out;
}

/** A face (n×n RGBA floats) turned a quarter turn (texel (x, y) from (y, n−1−x)). */
function turnFace(face, n) {
  const out = new Float32Array(face.length);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) out.set(face.subarray(4 * ((n - 1 - x) * n + y), 4 * ((n - 1 - x) * n + y) + 4), 4 * (y * n + x));
  }
  return out;
}

/** A face (n×n RGBA floats) mirrored left-right or upside down. */
function flipFace(face, n, horizontal) {
  const out = new Float32Array(face.length);
  for (let y = 0; y < n; y++) {
    for (let x = 0; x < n; x++) {
      const [sx, sy] = horizontal ? [n - 1 - x, y] : [x, n - 1 - y];
      out.set(face.subarray(4 * (sy * n + sx), 4 * (sy * n + sx) + 4), 4 * (y * n + x));
    }
  }
  return out;
}

test("Babylon's own cube-map reader finds shlight's irradiance in the specular mip 0 as the loader uploads it; wrong face layouts fail", async (t) => {
  const { container, uploads } = await loadInBabylon(false);
  const up = uploads[0];
  // data[0][i] is the PNG the loader uploads to GL face TEXTURE_CUBE_MAP_POSITIVE_X + i of mip 0.
  const decoded = up.data[0].map((png) => decodePng(png));
  const n = decoded[0].width;
  const faces = decoded.map((d) => fromRgbd(d.rgba));
  const content = container.transformNodes.find((m) => m.name === 'content') ?? container.meshes.find((m) => m.name === 'content');
  const world = content.computeWorldMatrix(true);
  const reflection = up.texture.getReflectionTextureMatrix();
  const want = normals.map((nrm) => shlightIrradiance(nrm));
  const peak = [0, 1, 2].map((k) => Math.max(...want.map((w) => Math.abs(w[k]))));
  /** Largest difference, over 50 normals × RGB, between shlight's irradiance and what Babylon
   * computes from these six faces (right left up down front back = GL faces 0..5), relative to
   * the channel's largest irradiance over the normals (E nears 0 in blue below the horizon). */
  const worstFor = (f) => {
    const sp = CubeMapToSphericalPolynomialTools.ConvertCubeMapToSphericalPolynomial({
      size: n, right: f[0], left: f[1], up: f[2], down: f[3], front: f[4], back: f[5],
      format: 5, type: 1, gammaSpace: false, // RGBA, float, linear
    });
    let worst = 0;
    normals.forEach((nrm, i) => {
      const nw = Vector3.TransformNormal(new Vector3(...nrm), world).normalize();
      const d = Vector3.TransformNormal(nw, reflection);
      const got = babylonIrradiance(sp, d);
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(got[k] - want[i][k]) / peak[k]);
    });
    return worst;
  };
  const worst = worstFor(faces);
  t.diagnostic(`mip 0 (${n}x${n}, RGBD) read by Babylon: largest difference ${worst.toExponential(2)} of the peak irradiance`);
  // Tolerance: mip 0 is a 64² resample of the map in 8-bit RGBD, shlight's irradiance the map's
  // own SH; they agree to 2.5e-3 of the peak (1.4e-2 at 16², from the resample's sampling of the
  // probe's small bright windows). Every wrong layout below is off by more than 7e-2.
  const TOL = 0.01;
  const swap = (f) => [f[1], f[0], f[2], f[3], f[4], f[5]];
  const wrong = {
    'unmirrored (the OpenGL faces as KTX holds them)': swap(faces).map((f) => flipFace(f, n, true)),
    '+X and -X swapped': swap(faces),
    'every face flipped left-right': faces.map((f) => flipFace(f, n, true)),
    'every face flipped upside down': faces.map((f) => flipFace(f, n, false)),
    '+Y and -Y swapped': [faces[0], faces[1], faces[3], faces[2], faces[4], faces[5]],
    '+Z and -Z swapped': [faces[0], faces[1], faces[2], faces[3], faces[5], faces[4]],
    '+Y and -Y turned a quarter turn': [faces[0], faces[1], turnFace(faces[2], n), turnFace(faces[3], n), faces[4], faces[5]],
  };
  for (const [what, f] of Object.entries(wrong)) {
    const w = worstFor(f);
    t.diagnostic(`${what}: ${w.toExponential(2)}`);
    assert.ok(w > 3 * TOL, `${what}: ${w} (the layout check must be able to fail)`);
  }
  assert.ok(worst < TOL, `largest relative difference ${worst}`);
});
