/**
 * Light-probe layouts and cube-face conventions (crates/maps/src/layout.rs; tables in
 * docs/formats.md "Layouts and their frames"). Directions are in the frame of
 * docs/conventions.md (right-handed, +y up, −z forward).
 */
import { ProbeError } from './image.js';

export type Layout = 'angular' | 'mirrorball' | 'vcross' | 'hcross' | 'faces' | 'latlong';

export const LAYOUTS: readonly Layout[] = ['angular', 'mirrorball', 'vcross', 'hcross', 'faces', 'latlong'];

/** A layout name as the CLI's `--layout` accepts it (with its aliases), case-insensitive. */
export function parseLayout(s: string): Layout {
  switch (s.toLowerCase()) {
    case 'angular':
    case 'probe':
      return 'angular';
    case 'mirrorball':
    case 'mirror-ball':
    case 'sphere':
      return 'mirrorball';
    case 'vcross':
    case 'cross':
      return 'vcross';
    case 'hcross':
      return 'hcross';
    case 'faces':
    case 'cube':
      return 'faces';
    case 'latlong':
    case 'equirect':
    case 'equirectangular':
      return 'latlong';
    default:
      throw new ProbeError(`unknown layout '${s}' (use angular, mirrorball, vcross, hcross, faces or latlong)`);
  }
}

/**
 * The layout an image's aspect ratio implies, exactly as the CLI detects it: 1:1 → angular (a
 * mirror ball must be asked for), 3:4 → vcross, 4:3 → hcross, 2:1 → latlong; else an error.
 */
export function detectLayout(width: number, height: number): Layout {
  if (width === height) return 'angular';
  if (4 * width === 3 * height) return 'vcross';
  if (3 * width === 4 * height) return 'hcross';
  if (width === 2 * height) return 'latlong';
  throw new ProbeError(
    `cannot tell the layout of a ${width}×${height} image from its aspect ratio (1:1 angular, 3:4 vcross, 4:3 hcross, 2:1 latlong); pass --layout`,
  );
}

/** Whether a w×h image (one face for faces) fits the layout; an error message if not. */
export function checkSize(layout: Layout, w: number, h: number): void {
  if (w === 0 || h === 0) throw new ProbeError(`zero size image (${w}×${h})`);
  let ok: boolean;
  switch (layout) {
    case 'angular':
    case 'mirrorball':
    case 'faces':
      ok = w === h;
      break;
    case 'vcross':
      ok = w % 3 === 0 && 4 * w === 3 * h;
      break;
    case 'hcross':
      ok = h % 3 === 0 && 3 * w === 4 * h;
      break;
    case 'latlong':
      ok = true;
      break;
  }
  if (ok) return;
  const n3 = (k: number) => Math.max(Math.floor(k / 3), 1);
  const need =
    layout === 'angular' || layout === 'mirrorball'
      ? 'a square image'
      : layout === 'faces'
        ? 'square faces'
        : layout === 'vcross'
          ? `3N×4N (e.g. ${3 * n3(w)}×${4 * n3(w)})`
          : `4N×3N (e.g. ${4 * n3(h)}×${3 * n3(h)})`;
  throw new ProbeError(`a ${layout} map must be ${need}, this image is ${w}×${h}`);
}

/** Cube faces in OpenGL order +X −X +Y −Y +Z −Z. */
export const enum CubeFace {
  PosX = 0,
  NegX = 1,
  PosY = 2,
  NegY = 3,
  PosZ = 4,
  NegZ = 5,
}

/** px nx py ny pz nz: the names a {face} pattern expands to. */
export const FACE_NAMES = ['px', 'nx', 'py', 'ny', 'pz', 'nz'] as const;

/**
 * The (unnormalized) direction of face-local (s, t) ∈ [−1, 1]² (s along the columns left → right,
 * t along the rows top → bottom), OpenGL/KTX/glTF orientation, into `out`.
 */
export function faceDir(face: number, s: number, t: number, out: Float64Array | number[], o = 0): void {
  switch (face) {
    case 0: out[o] = 1; out[o + 1] = -t; out[o + 2] = -s; break;
    case 1: out[o] = -1; out[o + 1] = -t; out[o + 2] = s; break;
    case 2: out[o] = s; out[o + 1] = 1; out[o + 2] = t; break;
    case 3: out[o] = s; out[o + 1] = -1; out[o + 2] = -t; break;
    case 4: out[o] = s; out[o + 1] = -t; out[o + 2] = 1; break;
    default: out[o] = -s; out[o + 1] = -t; out[o + 2] = -1; break;
  }
}

/** Where a face sits in a cross: block column and row, and whether it is stored turned by 180°. */
export interface CrossSlot {
  face: number;
  col: number;
  row: number;
  rotated180: boolean;
}

/** HDR Shop vertical cross (3 blocks wide, 4 high); the back face (−Z) is turned by 180°. */
export const VCROSS_SLOTS: readonly CrossSlot[] = [
  { face: CubeFace.PosY, col: 1, row: 0, rotated180: false },
  { face: CubeFace.NegX, col: 0, row: 1, rotated180: false },
  { face: CubeFace.PosZ, col: 1, row: 1, rotated180: false },
  { face: CubeFace.PosX, col: 2, row: 1, rotated180: false },
  { face: CubeFace.NegY, col: 1, row: 2, rotated180: false },
  { face: CubeFace.NegZ, col: 1, row: 3, rotated180: true },
];

/** Horizontal cross (4 wide, 3 high), every face in its OpenGL orientation. */
export const HCROSS_SLOTS: readonly CrossSlot[] = [
  { face: CubeFace.PosY, col: 1, row: 0, rotated180: false },
  { face: CubeFace.NegX, col: 0, row: 1, rotated180: false },
  { face: CubeFace.PosZ, col: 1, row: 1, rotated180: false },
  { face: CubeFace.PosX, col: 2, row: 1, rotated180: false },
  { face: CubeFace.NegZ, col: 3, row: 1, rotated180: false },
  { face: CubeFace.NegY, col: 1, row: 2, rotated180: false },
];
