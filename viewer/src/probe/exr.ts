/**
 * OpenEXR reader through three.js's EXRLoader (`parse()` needs no DOM, so it runs in a worker).
 * Reads R, G, B (half, float or uint; alpha dropped) or a luminance-only Y image (replicated),
 * like crates/maps/src/io/exr_io.rs. EXRLoader stores rows bottom-up (GL convention); they are
 * flipped back here so row 0 is the top, as every reader of shlight gives it.
 */
import { FloatType, RGBAFormat } from 'three';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import { type FloatImage, ProbeError, newImage } from './image.js';

export const EXR_MAGIC = [0x76, 0x2f, 0x31, 0x01];

interface ExrParsed {
  width: number;
  height: number;
  data: Float32Array;
  format: number;
}

export function decodeExr(bytes: Uint8Array, file: string): FloatImage {
  const err = (m: string) => new ProbeError(`${file}: ${m}`);
  if (bytes.length < 4 || EXR_MAGIC.some((b, i) => bytes[i] !== b)) {
    throw err('wrong magic: an OpenEXR file starts with the bytes 76 2f 31 01');
  }
  const loader = new EXRLoader();
  loader.setDataType(FloatType);
  loader.setOutputFormat(RGBAFormat);
  // parse() takes an ArrayBuffer holding exactly the file.
  const buffer =
    bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength
      ? (bytes.buffer as ArrayBuffer)
      : (bytes.slice().buffer as ArrayBuffer);
  let parsed: ExrParsed;
  // EXRLoader logs some problems with console.error before throwing; keep the console quiet.
  const consoleError = console.error;
  try {
    console.error = () => {};
    parsed = loader.parse(buffer) as unknown as ExrParsed;
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    if (e instanceof RangeError || /offset|out of bounds|bounds|unexpected EOF|invalid|length/i.test(msg)) {
      throw err(`truncated or corrupt: the file ends before its pixel data does, or a block is damaged (${msg})`);
    }
    throw err(`not a readable OpenEXR RGB(A) image: ${msg.replace(/^THREE\.EXRLoader: /, '')}`);
  } finally {
    console.error = consoleError;
  }
  const { width, height, data } = parsed;
  if (!(width > 0) || !(height > 0)) throw err(`zero size image (${width}×${height})`);
  if (!(data instanceof Float32Array) || data.length < width * height * 4) {
    throw err('not a readable OpenEXR RGB(A) image: the decoder returned no float RGBA pixels');
  }
  const img = newImage(width, height, file);
  const out = img.data;
  for (let y = 0; y < height; y++) {
    const src = 4 * width * (height - 1 - y);
    const dst = 3 * width * y;
    for (let x = 0; x < width; x++) {
      out[dst + 3 * x] = data[src + 4 * x];
      out[dst + 3 * x + 1] = data[src + 4 * x + 1];
      out[dst + 3 * x + 2] = data[src + 4 * x + 2];
    }
  }
  return img;
}
