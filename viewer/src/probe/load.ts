/**
 * A dropped probe from bytes to coefficients, as `shlight project FILE --lmax L` does it:
 * decode (format by magic), layout (given, or detected from the aspect ratio), reject NaN/Inf
 * and negative texels in the domain, project with exact solid angles.
 */
import { decodeImage } from './decode.js';
import { type EnvMap, envMapFromFaces, makeEnvMap } from './envmap.js';
import { ProbeError } from './image.js';
import { type Layout, parseLayout } from './layout.js';
import { type ProjectOptions, projectMap } from './project.js';
import { checkTexels } from './sanitize.js';

export interface ProbeResult {
  layout: Layout;
  /** The image's size (one face's for the faces layout), as the CLI's "map_size". */
  width: number;
  height: number;
  /** [(lmax+1)²][3] RGB radiance coefficients, row-major. */
  coeffs: Float64Array;
}

/** Decode one probe file and wrap it in its layout (`layout`: a CLI layout name, or detect). */
export function loadProbeMap(bytes: Uint8Array, name: string, layout?: string | null): EnvMap {
  const l = layout ? parseLayout(layout) : null;
  if (l === 'faces') {
    throw new ProbeError(`${name}: the faces layout needs six files: px, nx, py, ny, pz, nz`);
  }
  const image = decodeImage(bytes, name);
  const map = makeEnvMap(image, l, name);
  checkTexels(map, [name]);
  return map;
}

/** Decode six face files (OpenGL order +X −X +Y −Y +Z −Z). */
export function loadFacesMap(files: { bytes: Uint8Array; name: string }[]): EnvMap {
  if (files.length !== 6) throw new ProbeError(`the faces layout needs 6 files, got ${files.length}`);
  const images = files.map((f) => decodeImage(f.bytes, f.name));
  const names = files.map((f) => f.name);
  const map = envMapFromFaces(images, names);
  checkTexels(map, names);
  return map;
}

/** Project a loaded map: the result with its layout and size. */
export function projectProbe(map: EnvMap, lmax: number, options: ProjectOptions = {}): ProbeResult {
  if (!Number.isInteger(lmax) || lmax < 0 || lmax > 64) {
    throw new ProbeError(`--lmax ${lmax} is out of range for the viewer (supported: 0..=64)`);
  }
  const coeffs = projectMap(map, lmax, options);
  return { layout: map.layout, width: map.images[0].width, height: map.images[0].height, coeffs };
}
