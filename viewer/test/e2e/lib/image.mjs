// Image statistics for the render-matching checks: sRGB decode, luminance, masks, mean relative error
// (the definition of `shlight compare`: Rec. 709 luminance, |Ya − Yb| / max(|Yb|, 1e-6·mean|Yb|)).
import fs from 'node:fs';
import { decodePng, encodePng } from './png.mjs';

export const LUMA = [0.2126, 0.7152, 0.0722];
export const srgbToLinear = (v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
export const linearToSrgb = (v) => { v = Number.isFinite(v) ? Math.min(1, Math.max(0, v)) : 0; return v <= 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055; };

/// A float RGB image {width, height, data: Float64Array [h][w][3]} (linear) from an RGBA8 PNG.
export function linearFromPng(png) {
  const { width, height, data } = typeof png === 'string' || Buffer.isBuffer(png) ? decodePng(typeof png === 'string' ? fs.readFileSync(png) : png) : png;
  const lut = new Float64Array(256).map((_, i) => srgbToLinear(i / 255));
  const out = new Float64Array(width * height * 3);
  for (let k = 0; k < width * height; k++) for (let c = 0; c < 3; c++) out[3 * k + c] = lut[data[4 * k + c]];
  return { width, height, data: out };
}

/// PFM (PF/Pf, either byte order; rows bottom to top) → float RGB image, top row first.
export function readPfm(file) {
  const b = fs.readFileSync(file);
  const grey = b.toString('latin1', 0, 2) === 'Pf';
  let pos = 2; const tok = [];
  while (tok.length < 3) {
    while (/\s/.test(String.fromCharCode(b[pos]))) pos++;
    const s = pos; while (!/\s/.test(String.fromCharCode(b[pos]))) pos++;
    tok.push(b.toString('latin1', s, pos));
  }
  pos++;
  const [w, h, scale] = [Number(tok[0]), Number(tok[1]), Number(tok[2])];
  const nch = grey ? 1 : 3, le = scale < 0;
  const out = new Float64Array(w * h * 3);
  for (let r = 0; r < h; r++) for (let x = 0; x < w; x++) for (let c = 0; c < 3; c++) {
    const o = pos + 4 * ((r * w + x) * nch + (grey ? 0 : c));
    out[3 * ((h - 1 - r) * w + x) + c] = le ? b.readFloatLE(o) : b.readFloatBE(o);
  }
  return { width: w, height: h, data: out };
}

/// What an 8-bit sRGB PNG of linear radiance × 2^stops holds, without the quantization: the linear
/// value after exposure and clamping (reference side of a comparison).
export function exposeClamp(img, stops) {
  const s = 2 ** stops;
  return { ...img, data: img.data.map((v) => Math.min(1, Math.max(0, v * s))) };
}

export function luminance(img) {
  const n = img.width * img.height, y = new Float64Array(n);
  for (let k = 0; k < n; k++) y[k] = LUMA[0] * img.data[3 * k] + LUMA[1] * img.data[3 * k + 1] + LUMA[2] * img.data[3 * k + 2];
  return y;
}

/// Boolean mask (Uint8Array 0/1) of pixels whose luminance is above 0.5 in a coverage PNG.
export function maskFromCoverage(file) {
  const img = linearFromPng(file); const y = luminance(img);
  return { width: img.width, height: img.height, data: Uint8Array.from(y, (v) => (v > 0.5 ? 1 : 0)) };
}

/// Erode a mask by r pixels (square structuring element; outside the image counts as empty).
export function erode(mask, r) {
  const { width: w, height: h } = mask; let cur = mask.data;
  for (let it = 0; it < r; it++) {
    const nxt = new Uint8Array(w * h);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      let ok = cur[y * w + x];
      for (let dy = -1; ok && dy <= 1; dy++) for (let dx = -1; ok && dx <= 1; dx++) {
        const xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= w || yy >= h || !cur[yy * w + xx]) ok = 0;
      }
      nxt[y * w + x] = ok;
    }
    cur = nxt;
  }
  return { width: w, height: h, data: cur };
}

export function maskCount(m) { let n = 0; for (const v of m.data) n += v; return n; }

/// A mask as a white-on-black PNG (for `shlight compare --mask`).
export function writeMaskPng(mask, file) {
  const d = new Uint8Array(mask.width * mask.height * 4);
  for (let k = 0; k < mask.data.length; k++) { const v = mask.data[k] ? 255 : 0; d[4 * k] = d[4 * k + 1] = d[4 * k + 2] = v; d[4 * k + 3] = 255; }
  fs.writeFileSync(file, encodePng({ width: mask.width, height: mask.height, data: d }));
}

/// Statistics of image a against the reference b over the mask: mean and max relative error of the
/// luminance, and the 8-bit sRGB difference (mean and max, over the three channels).
/// `minRef`: a lower bound of the denominator besides 1e-6 of the mean (8-bit images: the linear
/// value of one sRGB code, below which they hold no relative precision at all).
export const ONE_CODE = srgbToLinear(1 / 255);
export function compareImages(a, b, mask, { minRef = 0 } = {}) {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`size ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  const ya = luminance(a), yb = luminance(b);
  let n = 0, sumB = 0;
  for (let k = 0; k < ya.length; k++) if (!mask || mask.data[k]) { n++; sumB += Math.abs(yb[k]); }
  const floor = Math.max(minRef, 1e-6 * (sumB / Math.max(n, 1)));
  let sum = 0, max = 0, maxAt = null, sumLsb = 0, maxLsb = 0, over1 = 0;
  for (let k = 0; k < ya.length; k++) {
    if (mask && !mask.data[k]) continue;
    const e = Math.abs(ya[k] - yb[k]) / Math.max(Math.abs(yb[k]), floor);
    sum += e; if (e > 0.01) over1++;
    if (e > max) { max = e; maxAt = [k % a.width, Math.floor(k / a.width)]; }
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(linearToSrgb(a.data[3 * k + c]) - linearToSrgb(b.data[3 * k + c])) * 255;
      sumLsb += d; if (d > maxLsb) maxLsb = d;
    }
  }
  return { pixels: n, meanRel: sum / Math.max(n, 1), maxRel: max, maxAt, fracOver1pct: over1 / Math.max(n, 1), meanLsb: sumLsb / Math.max(3 * n, 1), maxLsb };
}

/// Pixel statistics of an RGBA8 image: distinct colours, luminance mean/std/min/max, fraction of non-black.
export function pixelStats({ width, height, data }) {
  const n = width * height, seen = new Set();
  let s = 0, s2 = 0, mn = Infinity, mx = -Infinity, nonBlack = 0;
  for (let k = 0; k < n; k++) {
    const r = data[4 * k], g = data[4 * k + 1], b = data[4 * k + 2];
    if (seen.size < 100000) seen.add((r << 16) | (g << 8) | b);
    const y = LUMA[0] * r + LUMA[1] * g + LUMA[2] * b;
    s += y; s2 += y * y; mn = Math.min(mn, y); mx = Math.max(mx, y);
    if (r + g + b > 0) nonBlack++;
  }
  const mean = s / n;
  return { distinct: seen.size, mean, std: Math.sqrt(Math.max(0, s2 / n - mean * mean)), min: mn, max: mx, nonBlackFrac: nonBlack / n };
}
