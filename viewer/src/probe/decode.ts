/**
 * Decode an image file held in memory, its format told by its first bytes (so a mis-named file
 * still reads), as crates/maps/src/io/mod.rs `decode_image`. Radiance HDR, OpenEXR and PFM are
 * read; PNG and JPEG probes (8-bit, sRGB) are not handled in the viewer (use `shlight project`).
 */
import { decodeExr, EXR_MAGIC } from './exr.js';
import { decodeHdr } from './hdr.js';
import { type FloatImage, ProbeError } from './image.js';
import { decodePfm } from './pfm.js';

export type ImageFormat = 'hdr' | 'exr' | 'pfm' | 'png' | 'jpeg';

/** The format a file name's extension names (case-insensitive), if any. */
export function formatFromExtension(name: string): ImageFormat | null {
  const dot = name.lastIndexOf('.');
  const ext = dot < 0 ? '' : name.slice(dot + 1).toLowerCase();
  switch (ext) {
    case 'hdr':
    case 'pic':
    case 'rgbe':
      return 'hdr';
    case 'exr':
      return 'exr';
    case 'pfm':
      return 'pfm';
    case 'png':
      return 'png';
    case 'jpg':
    case 'jpeg':
      return 'jpeg';
    default:
      return null;
  }
}

function isWhitespace(b: number | undefined): boolean {
  return b === 0x20 || b === 0x09 || b === 0x0a || b === 0x0c || b === 0x0d;
}

/** The format the first bytes identify, if any. */
export function formatFromMagic(b: Uint8Array): ImageFormat | null {
  if (b.length >= 2 && b[0] === 0x23 && b[1] === 0x3f) return 'hdr';
  if (b.length >= 4 && EXR_MAGIC.every((v, i) => b[i] === v)) return 'exr';
  if (b.length >= 3 && b[0] === 0x50 && (b[1] === 0x46 || b[1] === 0x66) && isWhitespace(b[2])) return 'pfm';
  if (b.length >= 8 && [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a].every((v, i) => b[i] === v)) return 'png';
  if (b.length >= 3 && b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) return 'jpeg';
  return null;
}

/** Decode `bytes`; `file` names it in errors (and its extension is the fallback diagnosis). */
export function decodeImage(bytes: Uint8Array, file: string): FloatImage {
  if (bytes.length === 0) throw new ProbeError(`${file}: the file is empty`);
  const fmt = formatFromMagic(bytes);
  switch (fmt) {
    case 'hdr':
      return decodeHdr(bytes, file);
    case 'exr':
      return decodeExr(bytes, file);
    case 'pfm':
      return decodePfm(bytes, file);
    case 'png':
    case 'jpeg':
      throw new ProbeError(
        `${file}: ${fmt === 'png' ? 'PNG' : 'JPEG'} probes are not read by the viewer (drop a .hdr, .exr or .pfm, or project it with shlight project)`,
      );
  }
  const why: Record<ImageFormat, string> = {
    hdr: "wrong magic: a Radiance .hdr file starts with '#?' (e.g. '#?RADIANCE')",
    exr: 'wrong magic: an OpenEXR file starts with the bytes 76 2f 31 01',
    pfm: "wrong magic: a PFM file starts with 'PF' (colour) or 'Pf' (grey)",
    png: 'wrong magic: not a PNG file',
    jpeg: 'wrong magic: not a JPEG file',
  };
  const ext = formatFromExtension(file);
  throw new ProbeError(
    `${file}: ${ext ? why[ext] : 'unknown image format: not Radiance HDR, OpenEXR or PFM (by its first bytes)'}`,
  );
}
