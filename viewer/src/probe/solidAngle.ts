/**
 * Exact per-texel solid angles of every layout, a port of crates/maps/src/solid_angle.rs (they
 * sum to 4π to rounding):
 *   - lat-long W×H: row i has (2π/W)(cos p_top − cos p_bottom), p = π i/H … π(i+1)/H;
 *   - cube faces: ∫∫ (1+s²+t²)^(−3/2) ds dt over the texel, closed form with
 *     A(s, t) = atan2(s t, √(1+s²+t²));
 *   - mirror ball (r = sin(θ/2)): dω = 4 du dv, so 4 · area(texel ∩ unit disc), closed form;
 *   - angular (θ = π r): dω = π² (sinθ/θ) du dv integrated over the texel: 4×4 Gauss–Legendre
 *     inside the disc, and for texels cut by the rim the radial antiderivative
 *     ∫∫ π sin(πr)/r dA = ∫ [1 − cos(π r)] dφ along rays, 8 Gauss–Legendre nodes per piece.
 * Texel coordinates: u = (j − w/2)/(w/2) at the texel's left edge, v up.
 */

/** Solid angle of every texel of lat-long row i (of h rows, w columns). */
export function latlongRow(w: number, h: number, i: number): number {
  const p0 = (Math.PI * i) / h;
  const p1 = (Math.PI * (i + 1)) / h;
  // cos p0 − cos p1 = 2 sin((p0+p1)/2) sin((p1−p0)/2), without cancellation near the poles.
  return ((2 * Math.PI) / w) * 2 * Math.sin((p0 + p1) * 0.5) * Math.sin((p1 - p0) * 0.5);
}

function areaCorner(s: number, t: number): number {
  return Math.atan2(s * t, Math.sqrt(1 + s * s + t * t));
}

/** Solid angle of the face-local rectangle [s0,s1]×[t0,t1] of a cube face. */
export function cubeRect(s0: number, s1: number, t0: number, t1: number): number {
  return areaCorner(s1, t1) - areaCorner(s0, t1) - areaCorner(s1, t0) + areaCorner(s0, t0);
}

/** Solid angle of texel (a, b) (column, row) of an n×n cube face. */
export function cubeTexel(n: number, a: number, b: number): number {
  const h = 2 / n;
  const s0 = a * h - 1;
  const t0 = b * h - 1;
  return cubeRect(s0, s0 + h, t0, t0 + h);
}

/** The (u, v) rectangle [u0,u1]×[v0,v1] of texel (row i, column j) of a w×w disc map. */
export function discTexelRect(w: number, i: number, j: number): [number, number, number, number] {
  const h = 2 / w;
  const u0 = j * h - 1;
  const v1 = 1 - i * h;
  return [u0, u0 + h, v1 - h, v1];
}

/** Area of {0 ≤ x ≤ a, 0 ≤ y ≤ b, x² + y² ≤ 1} for a, b ≥ 0. */
function quarterArea(a0: number, b0: number): number {
  const a = Math.min(a0, 1);
  const b = Math.min(b0, 1);
  if (a * a + b * b <= 1) return a * b;
  const xc = Math.sqrt(Math.max(1 - b * b, 0));
  const prim = (x: number) => 0.5 * (x * Math.sqrt(Math.max(1 - x * x, 0)) + Math.asin(Math.min(Math.max(x, -1), 1)));
  return xc * b + prim(a) - prim(xc);
}

/** Area of [x0,x1]×[y0,y1] ∩ unit disc, any signs. */
export function rectDiscArea(x0: number, x1: number, y0: number, y1: number): number {
  let area = 0;
  const xs: [number, number][] = [[Math.max(x0, 0), Math.max(x1, 0)], [Math.max(-x1, 0), Math.max(-x0, 0)]];
  const ys: [number, number][] = [[Math.max(y0, 0), Math.max(y1, 0)], [Math.max(-y1, 0), Math.max(-y0, 0)]];
  for (const [xa, xb] of xs) {
    if (xb <= xa) continue;
    for (const [ya, yb] of ys) {
      if (yb <= ya) continue;
      area += quarterArea(xb, yb) - quarterArea(xa, yb) - quarterArea(xb, ya) + quarterArea(xa, ya);
    }
  }
  return Math.max(area, 0);
}

/** Exact solid angle of texel (row i, column j) of a w×w mirror-ball image (texel ∩ disc). */
export function mirrorballTexel(w: number, i: number, j: number): number {
  const [u0, u1, v0, v1] = discTexelRect(w, i, j);
  return 4 * rectDiscArea(u0, u1, v0, v1);
}

const GL4_X = [-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526];
const GL4_W = [0.3478548451374539, 0.6521451548625461, 0.6521451548625461, 0.3478548451374539];
const GL8_X = [
  -0.9602898564975363, -0.7966664774136267, -0.525532409916329, -0.1834346424956498, 0.1834346424956498,
  0.525532409916329, 0.7966664774136267, 0.9602898564975363,
];
const GL8_W = [
  0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.362683783378362, 0.362683783378362,
  0.3137066458778873, 0.2223810344533745, 0.1012285362903763,
];

/** The angular map's Jacobian π sin(π r)/r (= π² sinθ/θ) in (u, v) units. */
function angularJacobian(r: number): number {
  const x = Math.PI * r;
  return x < 1e-6 ? Math.PI * Math.PI * (1 - (x * x) / 6) : (Math.PI * Math.sin(x)) / r;
}

/** Solid angle of texel (row i, column j) of a w×w angular map (texel ∩ disc). */
export function angularTexel(w: number, i: number, j: number): number {
  const [u0, u1, v0, v1] = discTexelRect(w, i, j);
  return angularRect(u0, u1, v0, v1);
}

const angleScratch = new Float64Array(12);

/** Solid angle of the (u, v) rectangle [u0,u1]×[v0,v1] ∩ disc of an angular map. */
export function angularRect(u0: number, u1: number, v0: number, v1: number): number {
  const near = (a: number, b: number) => (a > 0 ? a : b < 0 ? -b : 0);
  const nu = near(u0, u1);
  const nv = near(v0, v1);
  const fu = Math.max(Math.abs(u0), Math.abs(u1));
  const fv = Math.max(Math.abs(v0), Math.abs(v1));
  if (nu * nu + nv * nv >= 1) return 0;
  if (fu * fu + fv * fv <= 1) {
    // Wholly inside: 4×4 Gauss–Legendre.
    const hu = 0.5 * (u1 - u0);
    const hv = 0.5 * (v1 - v0);
    const cu = 0.5 * (u0 + u1);
    const cv = 0.5 * (v0 + v1);
    let s = 0;
    for (let a = 0; a < 4; a++) {
      for (let b = 0; b < 4; b++) {
        const u = cu + hu * GL4_X[a];
        const v = cv + hv * GL4_X[b];
        s += GL4_W[a] * GL4_W[b] * angularJacobian(Math.sqrt(u * u + v * v));
      }
    }
    return s * hu * hv;
  }
  // Cut by the edge: split a rectangle that straddles an axis, then integrate along rays.
  if (u0 < 0 && u1 > 0) return angularRect(u0, 0, v0, v1) + angularRect(0, u1, v0, v1);
  if (v0 < 0 && v1 > 0) return angularRect(u0, u1, v0, 0) + angularRect(u0, u1, 0, v1);
  // Break points: the corner angles and the circle's crossings of the edges.
  const angles = angleScratch;
  let na = 0;
  angles[na++] = Math.atan2(v0, u0);
  angles[na++] = Math.atan2(v0, u1);
  angles[na++] = Math.atan2(v1, u0);
  angles[na++] = Math.atan2(v1, u1);
  for (const u of [u0, u1]) {
    if (Math.abs(u) < 1) {
      const v = Math.sqrt(1 - u * u);
      for (const vv of [v, -v]) if (vv >= v0 && vv <= v1) angles[na++] = Math.atan2(vv, u);
    }
  }
  for (const v of [v0, v1]) {
    if (Math.abs(v) < 1) {
      const u = Math.sqrt(1 - v * v);
      for (const uu of [u, -u]) if (uu >= u0 && uu <= u1) angles[na++] = Math.atan2(v, uu);
    }
  }
  // Unwrap the angles around the centre's direction (the range is less than π).
  const c = Math.atan2(0.5 * (v0 + v1), 0.5 * (u0 + u1));
  for (let k = 0; k < na; k++) {
    let d = angles[k] - c;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    angles[k] = c + d;
  }
  const sorted = Array.from(angles.subarray(0, na)).sort((a, b) => a - b);
  const hfun = (r: number) => 1 - Math.cos(Math.PI * Math.min(r, 1));
  let total = 0;
  for (let k = 0; k + 1 < sorted.length; k++) {
    const a = sorted[k];
    const b = sorted[k + 1];
    if (b - a < 1e-15) continue;
    const m = 0.5 * (a + b);
    const half = 0.5 * (b - a);
    let s = 0;
    for (let g = 0; g < 8; g++) {
      const phi = m + half * GL8_X[g];
      const dy = Math.sin(phi);
      const dx = Math.cos(phi);
      // Slab intersection of the ray r·(dx, dy) with the rectangle.
      let rin = 0;
      let rout = Infinity;
      for (const [d, lo, hi] of [
        [dx, u0, u1],
        [dy, v0, v1],
      ]) {
        if (Math.abs(d) < 1e-300) {
          if (lo > 0 || hi < 0) rout = -1;
          continue;
        }
        const ta = lo / d;
        const tb = hi / d;
        rin = Math.max(rin, Math.min(ta, tb));
        rout = Math.min(rout, Math.max(ta, tb));
      }
      if (rout > rin) s += GL8_W[g] * (hfun(rout) - hfun(rin));
    }
    total += s * half;
  }
  return total;
}
