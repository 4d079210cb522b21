/**
 * Float data textures (RGBA32F, nearest, no mipmaps) read with texelFetch by a flat index
 * (glsl.ts `fetchVec` / `fetchFloat`): row-major with DATA_TEX_WIDTH texels per row.
 */
import * as THREE from "three";
import { DATA_TEX_WIDTH } from "./glsl";

/** The GPU's MAX_TEXTURE_SIZE (set by the viewer at start; WebGL2 guarantees 2048). */
let maxTextureSize = 2048;
export function setMaxTextureSize(n: number): void {
  maxTextureSize = n;
}

/** Rows of a record texture of `texels` records; a clear error when the GPU cannot hold it. */
export function recordRows(texels: number, what = "data"): number {
  const height = Math.max(1, Math.ceil(texels / DATA_TEX_WIDTH));
  if (height > maxTextureSize) {
    throw new Error(`${what}: ${texels} records need a ${DATA_TEX_WIDTH}×${height} texture, but this GPU allows at most ${maxTextureSize} rows (use a smaller mesh or a lower lmax)`);
  }
  return height;
}

/** A texture of `texels` RGBA records from `rgba` (4 floats per record; padded to whole rows). */
export function recordTexture(rgba: Float32Array, texels: number): THREE.DataTexture {
  const width = DATA_TEX_WIDTH;
  const height = recordRows(texels);
  const data = new Float32Array(width * height * 4);
  data.set(rgba.subarray(0, Math.min(rgba.length, data.length)));
  return nearestFloatTexture(data, width, height);
}

/** An RGBA32F texture of `data` (W×H texels) read with texelFetch: no filtering, mipmaps, flip or
 *  colour management. */
function nearestFloatTexture(data: Float32Array, width: number, height: number): THREE.DataTexture {
  const t = new THREE.DataTexture(data, width, height, THREE.RGBAFormat, THREE.FloatType);
  t.minFilter = THREE.NearestFilter;
  t.magFilter = THREE.NearestFilter;
  t.generateMipmaps = false;
  t.flipY = false;
  t.colorSpace = THREE.NoColorSpace;
  t.needsUpdate = true;
  return t;
}

/** A packed float array: value i at texel i/4, component i%4 (`fetchFloat`). */
export function floatArrayTexture(values: ArrayLike<number>): THREE.DataTexture {
  const texels = Math.ceil(values.length / 4);
  const rgba = new Float32Array(Math.max(4, texels * 4));
  for (let i = 0; i < values.length; i++) rgba[i] = values[i];
  return recordTexture(rgba, Math.max(1, texels));
}

/** Overwrite a record texture's contents (same size) and flag the upload. */
export function updateRecordTexture(t: THREE.DataTexture, rgba: Float32Array): void {
  const data = t.image.data as Float32Array;
  data.set(rgba.subarray(0, Math.min(rgba.length, data.length)));
  t.needsUpdate = true;
}

/** An image texture W×H of RGB rows (row 0 at the top) as RGBA32F for texelFetch(ivec2(x, y)). */
export function imageTexture(rgb: Float32Array, width: number, height: number): THREE.DataTexture {
  const data = new Float32Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    data[4 * i] = rgb[3 * i];
    data[4 * i + 1] = rgb[3 * i + 1];
    data[4 * i + 2] = rgb[3 * i + 2];
    data[4 * i + 3] = 1;
  }
  return nearestFloatTexture(data, width, height);
}
