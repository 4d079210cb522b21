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
  // EXRLoader trusts the header and the offset table (a cut header can make it loop forever),
  // so check the file's structure first.
  const problem = checkExrStructure(bytes);
  if (problem) throw err(problem);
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

/** Scanlines per chunk of each compression (OpenEXR's table), by compression code. */
const LINES_PER_CHUNK = [1, 1, 1, 16, 32, 16, 32, 32, 32, 256];

/**
 * Walk the header(s) and the chunk offset table of an OpenEXR file with bounds checks; return
 * what is wrong, or null. Layout: magic, version (flags: 0x200 tiled, 0x800 deep, 0x1000
 * multi-part), attributes `name\0 type\0 int32 size, value` ending with an empty name (a
 * multi-part file: headers until an empty header), then per part a table of u64 chunk offsets;
 * each chunk starts with [part int32] and y int32 (scanlines) or 4 tile int32s, then int32 size.
 */
export function checkExrStructure(b: Uint8Array): string | null {
  const truncatedHeader = 'truncated: the file ends inside its header';
  const truncated = 'truncated: the file ends before its pixel data does';
  if (b.length < 8) return truncatedHeader;
  const view = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const flags = view.getUint32(4, true);
  const tiled = (flags & 0x200) !== 0;
  const deep = (flags & 0x800) !== 0;
  const multipart = (flags & 0x1000) !== 0;
  if (deep) return 'deep (multi-sample) OpenEXR images are not supported';
  let p = 8;
  const cstring = (): string | null => {
    const end = b.indexOf(0, p);
    if (end < 0 || end - p > 255) return null;
    let s = '';
    for (let i = p; i < end; i++) s += String.fromCharCode(b[i]);
    p = end + 1;
    return s;
  };
  interface Part { compression: number; lines: number; chunkCount: number | null; channels: string[] }
  const parts: Part[] = [];
  for (;;) {
    const part: Part = { compression: -1, lines: -1, chunkCount: null, channels: [] };
    let attrs = 0;
    for (;;) {
      const name = cstring();
      if (name === null) return truncatedHeader;
      if (name === '') break;
      const type = cstring();
      if (type === null || p + 4 > b.length) return truncatedHeader;
      const size = view.getInt32(p, true);
      p += 4;
      if (size < 0 || p + size > b.length) return truncatedHeader;
      attrs++;
      if (name === 'compression' && size >= 1) part.compression = b[p];
      else if (name === 'dataWindow' && size >= 16) part.lines = view.getInt32(p + 12, true) - view.getInt32(p + 4, true) + 1;
      else if (name === 'chunkCount' && size >= 4) part.chunkCount = view.getInt32(p, true);
      else if (name === 'channels') {
        let q = p;
        const end = p + size;
        while (q < end && b[q] !== 0) {
          const z = b.indexOf(0, q);
          if (z < 0 || z >= end) break;
          let s = '';
          for (let i = q; i < z; i++) s += String.fromCharCode(b[i]);
          part.channels.push(s);
          q = z + 1 + 16;
        }
      }
      p += size;
    }
    if (attrs === 0 && multipart && parts.length > 0) break; // the empty header ending the list
    if (attrs === 0) return 'bad header: no attributes';
    if (part.compression < 0) return "bad header: no 'compression' attribute";
    if (part.compression >= LINES_PER_CHUNK.length) return `unsupported compression (code ${part.compression})`;
    if (part.lines <= 0) return "bad header: no valid 'dataWindow' attribute (zero size image?)";
    if (part.channels.length === 0) return "bad header: no 'channels' attribute";
    parts.push(part);
    if (!multipart) break;
  }
  const first = parts[0].channels.map((c) => c.split('.').pop());
  if (!(first.includes('R') && first.includes('G') && first.includes('B')) && !first.includes('Y')) {
    return `no R, G, B (or luminance Y) channels in the first part (channels: ${parts[0].channels.join(', ')})`;
  }
  // Offset tables, then every chunk's header and size within the file.
  const tables: number[][] = [];
  for (const part of parts) {
    const count = part.chunkCount ?? (tiled ? null : Math.ceil(part.lines / LINES_PER_CHUNK[part.compression]));
    if (count === null) return null; // tiled without chunkCount: leave the rest to the decoder
    if (count < 0 || p + 8 * count > b.length) return truncated;
    const offsets: number[] = [];
    for (let k = 0; k < count; k++, p += 8) offsets.push(view.getUint32(p, true) + 2 ** 32 * view.getUint32(p + 4, true));
    tables.push(offsets);
  }
  const head = (multipart ? 4 : 0) + (tiled ? 16 : 4);
  for (const offsets of tables) {
    for (const off of offsets) {
      if (off + head + 4 > b.length) return truncated;
      const size = view.getInt32(off + head, true);
      if (size < 0 || off + head + 4 + size > b.length) return truncated;
    }
  }
  return null;
}
