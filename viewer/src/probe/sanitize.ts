/**
 * NaN/Inf and negative texels are an error, as the CLI without `--sanitize`
 * (crates/maps/src/sanitize.rs): the message names the count and the first texel. Only texels in
 * the layout's domain are looked at (a cross's unused blocks and a disc map's corners are ignored,
 * as they are by projection).
 */
import { type EnvMap, inDomain } from './envmap.js';
import { ProbeError } from './image.js';
import { FACE_NAMES } from './layout.js';

/**
 * Throw a ProbeError if a texel in the domain is NaN/infinite (checked first) or negative.
 * `files` names the image(s): one file, or the six faces.
 */
export function checkTexels(map: EnvMap, files: string[]): void {
  const found = { nonFinite: 0, negative: 0 };
  let firstNf: [number, number, number] | null = null;
  let firstNeg: [number, number, number] | null = null;
  map.images.forEach((im, k) => {
    const { width: w, height: h, data } = im;
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        const o = 3 * (y * w + x);
        const r = data[o], g = data[o + 1], b = data[o + 2];
        // Fast path: all finite and non-negative (NaN fails every comparison).
        if (r >= 0 && g >= 0 && b >= 0 && r < Infinity && g < Infinity && b < Infinity) continue;
        if (!inDomain(map, k, x, y)) continue;
        if (!Number.isFinite(r) || !Number.isFinite(g) || !Number.isFinite(b)) {
          found.nonFinite++;
          firstNf ??= [k, x, y];
        } else {
          found.negative++;
          firstNeg ??= [k, x, y];
        }
      }
    }
  });
  const report = (what: string, count: number, first: [number, number, number]) => {
    const [k, x, y] = first;
    const faces = map.layout === 'faces';
    const file = files[faces ? Math.min(k, files.length - 1) : 0];
    const face = faces ? ` of face ${FACE_NAMES[k]}` : '';
    return new ProbeError(
      `${file}: ${count} texel${count === 1 ? ' is' : 's are'} ${what} (the first at x=${x}, y=${y}${face}); ` +
        'the viewer does not sanitize: fix the file, or project it with shlight project --sanitize',
    );
  };
  if (firstNf) throw report('NaN or infinite', found.nonFinite, firstNf);
  if (firstNeg) throw report('negative', found.negative, firstNeg);
}
