/**
 * Rotation specs exactly as the CLI parses them (crates/cli/src/common.rs `parse_rotation_spec`),
 * plus yaw/pitch/roll helpers for the viewer's sliders.
 *
 * Spec syntax (`KIND:VALUES`, angles in degrees, comma-separated numbers):
 *   - `axis-angle:ax,ay,az,DEG` (or `axis:`): right-hand rule about the axis (normalized);
 *   - `euler-zyz:A,B,C` (or `zyz:`): R = Rz(A)·Ry(B)·Rz(C);
 *   - `quaternion:w,x,y,z` (or `quat:`): normalized;
 *   - `matrix:m00,m01,…,m22`: row-major, acting on column vectors; must be a rotation.
 * The result rotates the environment: a light at direction d moves to R d.
 */
import {
  checkRotation,
  matrixFromAxisAngle,
  matrixFromEulerZyz,
  matrixFromQuaternion,
  multiplyMatrices,
} from './rotation.js';

/** Degrees to radians as Rust's `f64::to_radians` (x · (π/180)), bit for bit. */
const RADS_PER_DEG = Math.PI / 180;
export function toRadians(deg: number): number {
  return deg * RADS_PER_DEG;
}

/** What Rust's `str::parse::<f64>` accepts (decimal, optional exponent, inf/infinity/nan). */
const RUST_FLOAT = /^[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf|infinity|nan)$/i;

/** Rust's f64 parse of a trimmed token, or null where Rust would fail. */
function parseRustFloat(t: string): number | null {
  if (!RUST_FLOAT.test(t)) return null;
  const low = t.toLowerCase().replace(/^[+]/, '');
  if (low === 'inf' || low === 'infinity') return Infinity;
  if (low === '-inf' || low === '-infinity') return -Infinity;
  if (low === 'nan' || low === '-nan') return NaN;
  return Number(t);
}

/** `parse_float_list`: comma-separated finite numbers; errors say which token is wrong. */
export function parseFloatList(what: string, s: string): number[] {
  return s.split(',').map((raw) => {
    const t = raw.trim();
    const v = parseRustFloat(t);
    if (v === null) throw new Error(`${what}: '${t}' is not a number (in '${s}')`);
    if (!Number.isFinite(v)) throw new Error(`${what}: '${t}' is not finite`);
    return v;
  });
}

function parseFloats(what: string, s: string, n: number): number[] {
  const v = parseFloatList(what, s);
  if (v.length !== n) throw new Error(`${what} needs ${n} comma-separated numbers, got ${v.length} in '${s}'`);
  return v;
}

/**
 * Parse a rotation spec (syntax above) into a row-major 3×3 rotation (9 numbers). Throws an
 * Error with the CLI's message on a bad spec (unknown kind, wrong count, not a number, a zero
 * axis or quaternion, a matrix that is not a rotation).
 */
export function parseRotationSpec(spec: string): Float64Array {
  const colon = spec.indexOf(':');
  if (colon < 0) {
    throw new Error(`rotation '${spec}': expected KIND:VALUES with KIND axis-angle, euler-zyz, quaternion or matrix`);
  }
  const kind = spec.slice(0, colon);
  const values = spec.slice(colon + 1);
  const what = `rotation '${spec}'`;
  const withSpec = (f: () => Float64Array) => {
    try {
      return f();
    } catch (e) {
      throw new Error(`${what}: ${(e as Error).message}`);
    }
  };
  switch (kind) {
    case 'axis-angle':
    case 'axis': {
      const v = parseFloats(what, values, 4);
      return withSpec(() => matrixFromAxisAngle([v[0], v[1], v[2]], toRadians(v[3])));
    }
    case 'euler-zyz':
    case 'zyz': {
      const v = parseFloats(what, values, 3);
      return matrixFromEulerZyz(toRadians(v[0]), toRadians(v[1]), toRadians(v[2]));
    }
    case 'quaternion':
    case 'quat': {
      const v = parseFloats(what, values, 4);
      return withSpec(() => matrixFromQuaternion(v));
    }
    case 'matrix': {
      const m = Float64Array.from(parseFloats(what, values, 9));
      withSpec(() => {
        checkRotation(m);
        return m;
      });
      return m;
    }
    default:
      throw new Error(`rotation '${spec}': unknown kind '${kind}' (use axis-angle, euler-zyz, quaternion or matrix)`);
  }
}

/** The spec `matrix:m00,…,m22` of a matrix (shortest round-trip decimals: parses back exactly). */
export function matrixSpec(m: ArrayLike<number>): string {
  return 'matrix:' + Array.from({ length: 9 }, (_, k) => String(m[k])).join(',');
}

/**
 * The rotation of the viewer's sliders, in the world frame (+y up, −z forward):
 * `R = Ry(yaw) · Rx(pitch) · Rz(roll)` (degrees, each right-handed about the fixed world axis):
 * roll about the view axis z acts first, then pitch about x, then yaw about the up axis y.
 * So yaw alone turns the environment about "up", as `axis-angle:0,1,0,YAW`.
 * `out` (9 values) is caller-owned; returned.
 */
export function matrixFromYawPitchRoll(
  yawDeg: number,
  pitchDeg: number,
  rollDeg: number,
  out: Float64Array = new Float64Array(9),
): Float64Array {
  const ry = matrixFromAxisAngle([0, 1, 0], toRadians(yawDeg));
  const rx = matrixFromAxisAngle([1, 0, 0], toRadians(pitchDeg));
  const rz = matrixFromAxisAngle([0, 0, 1], toRadians(rollDeg));
  return multiplyMatrices(multiplyMatrices(ry, rx), rz, out);
}

/** The spec string of yaw/pitch/roll sliders (a `matrix:` spec the CLI accepts as well). */
export function yawPitchRollSpec(yawDeg: number, pitchDeg: number, rollDeg: number): string {
  return matrixSpec(matrixFromYawPitchRoll(yawDeg, pitchDeg, rollDeg));
}
