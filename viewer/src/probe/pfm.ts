/**
 * Portable float map (`.pfm`) reader, a port of crates/maps/src/io/pfm.rs: `PF` (RGB) and `Pf`
 * (grey, replicated), either byte order (the sign of the scale: negative = little endian; its
 * magnitude is ignored). Rows are stored **bottom to top**.
 */
import { type FloatImage, ProbeError, newImage } from './image.js';

/** Rust's `u8::is_ascii_whitespace`: space, \t, \n, \x0C, \r. */
function isWhitespace(b: number): boolean {
  return b === 0x20 || b === 0x09 || b === 0x0a || b === 0x0c || b === 0x0d;
}

export function decodePfm(bytes: Uint8Array, file: string): FloatImage {
  const err = (m: string) => new ProbeError(`${file}: ${m}`);
  let grey: boolean;
  if (bytes.length >= 2 && bytes[0] === 0x50 && bytes[1] === 0x46) grey = false;
  else if (bytes.length >= 2 && bytes[0] === 0x50 && bytes[1] === 0x66) grey = true;
  else throw err("wrong magic: a PFM file starts with 'PF' (colour) or 'Pf' (grey)");
  // Three whitespace-separated tokens after the magic; exactly one whitespace byte ends the scale.
  let pos = 2;
  const tokens: string[] = [];
  for (let k = 0; k < 3; k++) {
    while (pos < bytes.length && isWhitespace(bytes[pos])) pos++;
    const start = pos;
    while (pos < bytes.length && !isWhitespace(bytes[pos])) pos++;
    if (start === pos || pos >= bytes.length) throw err('truncated: the header needs width, height and scale');
    let t = '';
    for (let i = start; i < pos && i < start + 64; i++) t += String.fromCharCode(bytes[i]);
    tokens.push(t);
  }
  pos += 1; // the single whitespace byte after the scale
  const bad = (what: string, t: string) => err(`bad ${what} '${t}' in the header`);
  if (!/^\+?\d+$/.test(tokens[0])) throw bad('width', tokens[0]);
  if (!/^\+?\d+$/.test(tokens[1])) throw bad('height', tokens[1]);
  const w = Number(tokens[0]);
  const h = Number(tokens[1]);
  if (!/^[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf|infinity|nan)$/i.test(tokens[2])) throw bad('scale', tokens[2]);
  const scale = Number(tokens[2]);
  if (w === 0 || h === 0) throw err(`zero size image (${w}×${h})`);
  if (scale === 0 || !Number.isFinite(scale)) throw bad('scale', tokens[2]);
  const little = scale < 0;
  const nch = grey ? 1 : 3;
  const need = w * h * 4 * nch;
  if (!Number.isSafeInteger(need)) throw err(`image size ${w}×${h} is too large`);
  const have = Math.max(0, bytes.length - pos);
  if (have < need) throw err(`truncated: ${w}×${h} needs ${need} bytes of pixel data, the file has ${have}`);
  const img = newImage(w, h, file);
  const view = new DataView(bytes.buffer, bytes.byteOffset + pos, need);
  const out = img.data;
  for (let row = 0; row < h; row++) {
    const y = h - 1 - row; // file rows run bottom to top
    for (let x = 0; x < w; x++) {
      const src = 4 * nch * (row * w + x);
      const dst = 3 * (y * w + x);
      if (grey) {
        const v = view.getFloat32(src, little);
        out[dst] = out[dst + 1] = out[dst + 2] = v;
      } else {
        out[dst] = view.getFloat32(src, little);
        out[dst + 1] = view.getFloat32(src + 4, little);
        out[dst + 2] = view.getFloat32(src + 8, little);
      }
    }
  }
  return img;
}
