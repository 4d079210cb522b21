/**
 * An environment map: one image in a layout, or six cube faces, with per-texel directions and
 * exact solid angles (a port of crates/maps/src/envmap.rs, the parts projection needs).
 *
 * Texel (x, y) is represented by its centre (x + ½, y + ½) in pixel units:
 *   - latlong W×H: azimuth a = π(2u − 1), polar p = π v (u = (x+½)/W, v = (y+½)/H), direction
 *     (sin p sin a, cos p, −sin p cos a): row 0 is +y, the centre column −z;
 *   - angular w×w: u = (x+½−w/2)/(w/2), v = (w/2−y−½)/(w/2), r = √(u²+v²), θ = π r, φ = atan2(v, u),
 *     direction (sinθ cosφ, sinθ sinφ, cosθ); mirror ball the same frame with r = sin(θ/2);
 *   - cube faces: s = 2(a+½)/N − 1, t = 2(b+½)/N − 1, direction = normalize(faceDir(s, t)).
 * Disc maps: only texels whose centre is in the disc carry weight; a texel whose centre is
 * outside but which overlaps the disc (a "sliver") gives its piece of the disc to the member
 * texel reached by walking inward along the ray through its centre, so the weights sum to 4π.
 */
import { ProbeError, type FloatImage } from './image.js';
import {
  type CrossSlot,
  type Layout,
  FACE_NAMES,
  HCROSS_SLOTS,
  VCROSS_SLOTS,
  checkSize,
  detectLayout,
  faceDir,
} from './layout.js';
import { angularTexel, cubeTexel, discTexelRect, latlongRow, mirrorballTexel } from './solidAngle.js';

export interface EnvMap {
  layout: Layout;
  /** One image, or six faces in OpenGL order +X −X +Y −Y +Z −Z. */
  images: FloatImage[];
  /** Face size N of a cube layout; 0 otherwise. */
  n: number;
}

/**
 * Wrap one image in `layout` (null: detect it from the aspect ratio, as the CLI does). Errors
 * name `file`. The faces layout needs six images ({@link envMapFromFaces}).
 */
export function makeEnvMap(image: FloatImage, layout: Layout | null, file: string): EnvMap {
  try {
    const l = layout ?? detectLayout(image.width, image.height);
    if (l === 'faces') {
      throw new ProbeError('the faces layout needs six images (px, nx, py, ny, pz, nz)');
    }
    checkSize(l, image.width, image.height);
    const n = l === 'vcross' ? image.width / 3 : l === 'hcross' ? image.width / 4 : 0;
    return { layout: l, images: [image], n };
  } catch (e) {
    throw new ProbeError(`${file}: ${(e as Error).message}`);
  }
}

/** Six square faces of one size in OpenGL order; `files` name them in errors. */
export function envMapFromFaces(faces: FloatImage[], files: string[]): EnvMap {
  if (faces.length !== 6) throw new ProbeError(`the faces layout needs 6 images, got ${faces.length}`);
  const n = faces[0].width;
  const names = ` (faces ${files.join(', ')})`;
  faces.forEach((f, k) => {
    if (f.width !== f.height) {
      throw new ProbeError(`face ${FACE_NAMES[k]} is ${f.width}×${f.height}, but cube faces must be square${names}`);
    }
    if (f.width !== n) {
      throw new ProbeError(
        `faces of unequal size: ${FACE_NAMES[0]} is ${n}×${n} but ${FACE_NAMES[k]} is ${f.width}×${f.height}${names}`,
      );
    }
  });
  return { layout: 'faces', images: faces, n };
}

function slots(map: EnvMap): readonly CrossSlot[] {
  return map.layout === 'hcross' ? HCROSS_SLOTS : VCROSS_SLOTS;
}

function slotAt(map: EnvMap, col: number, row: number): CrossSlot | undefined {
  return slots(map).find((s) => s.col === col && s.row === row);
}

/** Whether the centre of texel (row i, column j) of a w×w disc map lies in the disc. */
export function discMember(w: number, i: number, j: number): boolean {
  const half = w / 2;
  const u = (j + 0.5 - half) / half;
  const v = (half - i - 0.5) / half;
  return u * u + v * v <= 1;
}

function discArea(layout: Layout, w: number, i: number, j: number): number {
  return layout === 'angular' ? angularTexel(w, i, j) : mirrorballTexel(w, i, j);
}

/** The member texel (row, column) a sliver texel gives its solid angle to. */
function discReceiver(w: number, i: number, j: number): [number, number] {
  const half = w / 2;
  const u = (j + 0.5 - half) / half;
  const v = (half - i - 0.5) / half;
  const r = Math.sqrt(u * u + v * v);
  const du = u / r;
  const dv = v / r;
  let t = 1 - 1e-12;
  for (;;) {
    const pu = du * t;
    const pv = dv * t;
    const jj = Math.min(Math.max(Math.floor((pu + 1) * half), 0), w - 1);
    const ii = Math.min(Math.max(Math.floor((1 - pv) * half), 0), w - 1);
    if (discMember(w, ii, jj)) return [ii, jj];
    t -= 0.5 / half;
    if (t <= 0) return [Math.floor(w / 2), Math.floor(w / 2)];
  }
}

/** Whether texel (i, j) is a sliver: not a member, but overlapping the disc. */
function discSliver(w: number, i: number, j: number): boolean {
  if (discMember(w, i, j)) return false;
  const [u0, u1, v0, v1] = discTexelRect(w, i, j);
  const near = (a: number, b: number) => (a > 0 ? a : b < 0 ? -b : 0);
  const nu = near(u0, u1);
  const nv = near(v0, v1);
  return nu * nu + nv * nv < 1;
}

/** Receivers lie within this many texels of their donors. */
const REACH = 3;

/** Solid angles of row y of a w×w disc map (members: texel ∩ disc plus their slivers). */
function discRowWeights(layout: Layout, w: number, y: number, out: Float64Array): void {
  for (let x = 0; x < w; x++) out[x] = discMember(w, y, x) ? discArea(layout, w, y, x) : 0;
  const lo = Math.max(y - REACH, 0);
  const hi = Math.min(y + REACH, w - 1);
  for (let i = lo; i <= hi; i++) {
    for (let j = 0; j < w; j++) {
      if (!discSliver(w, i, j)) continue;
      const [ri, rj] = discReceiver(w, i, j);
      if (ri === y) out[rj] += discArea(layout, w, i, j);
    }
  }
}

/** Whether texel (x, y) of image `img` lies in the layout's domain (has positive weight). */
export function inDomain(map: EnvMap, img: number, x: number, y: number): boolean {
  switch (map.layout) {
    case 'latlong':
    case 'faces':
      return true;
    case 'vcross':
    case 'hcross':
      return slotAt(map, Math.floor(x / map.n), Math.floor(y / map.n)) !== undefined;
    default:
      return discMember(map.images[img].width, y, x);
  }
}

/**
 * Directions (unit, `dirs[3x … 3x+2]`) and exact solid angles (`weights[x]`) of every texel of
 * row y of image `img`. Texels outside the domain get weight 0 (their direction is unspecified).
 * Both buffers are caller-owned and hold (at least) 3·width and width values.
 */
export function rowGeometry(map: EnvMap, img: number, y: number, dirs: Float64Array, weights: Float64Array): void {
  const im = map.images[img];
  const w = im.width;
  const h = im.height;
  switch (map.layout) {
    case 'latlong': {
      const wt = latlongRow(w, h, y);
      const p = (Math.PI * (y + 0.5)) / h;
      const sp = Math.sin(p);
      const cp = Math.cos(p);
      for (let x = 0; x < w; x++) {
        const a = Math.PI * ((2 * (x + 0.5)) / w - 1);
        dirs[3 * x] = sp * Math.sin(a);
        dirs[3 * x + 1] = cp;
        dirs[3 * x + 2] = -sp * Math.cos(a);
        weights[x] = wt;
      }
      return;
    }
    case 'angular':
    case 'mirrorball': {
      discRowWeights(map.layout, w, y, weights);
      const half = 0.5 * w;
      const v = (0.5 * h - (y + 0.5)) / (0.5 * h);
      for (let x = 0; x < w; x++) {
        if (!(weights[x] > 0)) continue;
        const u = (x + 0.5 - half) / half;
        const r2 = u * u + v * v;
        if (map.layout === 'angular') {
          const r = Math.sqrt(r2);
          const theta = Math.PI * r;
          const st = Math.sin(theta);
          const cu = r > 0 ? u / r : 1;
          const cv = r > 0 ? v / r : 0;
          dirs[3 * x] = st * cu;
          dirs[3 * x + 1] = st * cv;
          dirs[3 * x + 2] = Math.cos(theta);
        } else {
          // r = sin(θ/2): sinθ = 2r√(1−r²), cosθ = 1 − 2r².
          const s = 2 * Math.sqrt(Math.max(1 - r2, 0));
          dirs[3 * x] = u * s;
          dirs[3 * x + 1] = v * s;
          dirs[3 * x + 2] = 1 - 2 * r2;
        }
      }
      return;
    }
    case 'faces':
    case 'vcross':
    case 'hcross': {
      const n = map.n;
      const row = map.layout === 'faces' ? 0 : Math.floor(y / n);
      const t = (2 * (y + 0.5 - row * n)) / n - 1;
      for (let x = 0; x < w; x++) {
        let face: number;
        let fs: number;
        let ft: number;
        const col = map.layout === 'faces' ? 0 : Math.floor(x / n);
        const s = (2 * (x + 0.5 - col * n)) / n - 1;
        if (map.layout === 'faces') {
          face = img;
          fs = s;
          ft = t;
        } else {
          const slot = slotAt(map, col, row);
          if (!slot) {
            weights[x] = 0;
            continue;
          }
          face = slot.face;
          fs = slot.rotated180 ? -s : s;
          ft = slot.rotated180 ? -t : t;
        }
        weights[x] = cubeTexel(n, x - col * n, y - row * n);
        faceDir(face, fs, ft, dirs, 3 * x);
        const len = Math.sqrt(dirs[3 * x] ** 2 + dirs[3 * x + 1] ** 2 + dirs[3 * x + 2] ** 2);
        dirs[3 * x] /= len;
        dirs[3 * x + 1] /= len;
        dirs[3 * x + 2] /= len;
      }
      return;
    }
  }
}

/** The number of rows projection walks over (all rows of all images): the progress total. */
export function totalRows(map: EnvMap): number {
  return map.images.reduce((s, im) => s + im.height, 0);
}
