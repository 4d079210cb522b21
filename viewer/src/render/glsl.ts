/**
 * GLSL ES 3.00 snippets shared by every mode: the SH basis (generated straight-line code), the
 * output encoding, float-array texture fetches.
 */

/** Width in texels of every data texture (a power of two ≤ WebGL2's guaranteed 2048). */
export const DATA_TEX_WIDTH = 2048;
const WIDTH_LOG2 = 11;

/** A GLSL float literal with f32 precision (always has a '.' or an exponent). */
export function glslFloat(v: number): string {
  if (!Number.isFinite(v)) throw new Error(`non-finite GLSL constant ${v}`);
  if (v === 0) return "0.0";
  const s = v.toPrecision(9);
  return /[.e]/.test(s) ? s : s + ".0";
}

/**
 * GLSL of `void shBasis(vec3 d, out float y[N])`, N = (lmax+1)², d a unit vector: the real SH
 * basis of docs/conventions.md (no Condon–Shortley phase, index l(l+1)+m), by the recurrence of
 * crates/sh/src/basis.rs unrolled with its constants evaluated here in f64:
 *
 *   y_l^m = √2 Q_l^m C_m (m > 0), √2 Q_l^|m| S_|m| (m < 0), Q_l^0 (m = 0), where
 *   C_m + i S_m = (x + iy)^m, and Q_l^m = K_l^m P_l^m(z)/sin^mθ is a polynomial in z:
 *   Q_0^0 = 1/√(4π), Q_m^m = √((2m+1)/(2m)) Q_{m−1}^{m−1},
 *   Q_l^m = a_l^m (z Q_{l−1}^m − Q_{l−2}^m / a_{l−1}^m),  a_l^m = √((4l²−1)/(l²−m²)).
 * The √2 of m ≠ 0 is folded into each column's starting value Q_m^m (the recurrence is linear).
 * Checked against `shlight basis` and viewer/src/sh/basis.ts (see viewer/test).
 */
export function shBasisGlsl(lmax: number, name = "shBasis"): string {
  const n = (lmax + 1) ** 2;
  const a = (l: number, m: number) => Math.sqrt((4 * l * l - 1) / (l * l - m * m));
  const lines: string[] = [];
  lines.push(`void ${name}(vec3 d, out float y[${n}]) {`);
  lines.push(`  float x = d.x, yv = d.y, z = d.z;`);
  // C_m, S_m by repeated multiplication with x + iy.
  if (lmax >= 1) lines.push(`  float c1 = x, s1 = yv;`);
  for (let m = 2; m <= lmax; m++) {
    lines.push(`  float c${m} = x * c${m - 1} - yv * s${m - 1}, s${m} = x * s${m - 1} + yv * c${m - 1};`);
  }
  let qmm = 1 / Math.sqrt(4 * Math.PI);
  for (let m = 0; m <= lmax; m++) {
    if (m > 0) qmm *= Math.sqrt((2 * m + 1) / (2 * m));
    const start = m === 0 ? qmm : Math.SQRT2 * qmm;
    // Q_m^m (with √2) is a constant; then the recurrence up the column.
    lines.push(`  float q${m}_${m} = ${glslFloat(start)};`);
    for (let l = m + 1; l <= lmax; l++) {
      const al = a(l, m);
      if (l === m + 1) {
        lines.push(`  float q${l}_${m} = ${glslFloat(al)} * z * q${l - 1}_${m};`);
      } else {
        const b = 1 / a(l - 1, m);
        lines.push(`  float q${l}_${m} = ${glslFloat(al)} * (z * q${l - 1}_${m} - ${glslFloat(b)} * q${l - 2}_${m});`);
      }
    }
    for (let l = m; l <= lmax; l++) {
      const i = l * (l + 1);
      if (m === 0) lines.push(`  y[${i}] = q${l}_0;`);
      else lines.push(`  y[${i + m}] = q${l}_${m} * c${m}; y[${i - m}] = q${l}_${m} * s${m};`);
    }
  }
  lines.push(`}`);
  return lines.join("\n");
}

/**
 * `vec3 encodeOutput(vec3 linear)`: ×2^exposure, clamp to [0, 1], sRGB transfer curve, exactly as
 * `shlight render`'s PNG with `--tone-map clamp` (crates/maps/src/io/ldr.rs `linear_to_srgb`;
 * non-finite values become 0). The canvas is RGBA8 without colour management.
 */
export const ENCODE_GLSL = `
uniform float uExposureGain; // 2^exposure (stops)
vec3 encodeOutput(vec3 v) {
  v *= uExposureGain;
  bvec3 bad = bvec3(isnan(v.x) || isinf(v.x), isnan(v.y) || isinf(v.y), isnan(v.z) || isinf(v.z));
  v = mix(clamp(v, 0.0, 1.0), vec3(0.0), bvec3(bad));
  vec3 lo = v * 12.92;
  vec3 hi = 1.055 * pow(v, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, lessThanEqual(v, vec3(0.0031308)));
}
`;

/**
 * Fetches from data textures of width DATA_TEX_WIDTH: `fetchVec(t, i)` the i-th RGBA texel (one
 * record: rgb channels), `fetchFloat(t, i)` the i-th float of a packed float array (4 per texel).
 */
export const FETCH_GLSL = `
ivec2 dataCoord(int i) { return ivec2(i & ${DATA_TEX_WIDTH - 1}, i >> ${WIDTH_LOG2}); }
vec4 fetchVec(highp sampler2D t, int i) { return texelFetch(t, dataCoord(i), 0); }
float fetchFloat(highp sampler2D t, int i) { return texelFetch(t, dataCoord(i >> 2), 0)[i & 3]; }
`;

export const PRECISION = `precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n`;

/**
 * `vec3 pixelRay()`: the unit direction of the primary ray through this fragment's pixel centre,
 * exactly as crates/render/src/perspective.rs `dir_in`: `normalize(−w + x·t·aspect·u + y·t·v)`,
 * x = 2(px+½)/W − 1, y = 1 − 2(py+½)/H (row 0 at the top; gl_FragCoord has y up and holds the
 * pixel centre, so y = 2·fragCoord.y/H − 1). (u, v, w): camera right, up, backward; t = tan(fov/2).
 */
export const PIXEL_RAY_GLSL = `
uniform vec2 uViewport;            // drawing buffer size, pixels
uniform vec3 uCamU, uCamV, uCamW;  // image right, image up, backward (target → eye), world
uniform float uTanHalf, uAspect;   // tan(vertical fov / 2), width / height
vec3 pixelRay() {
  float x = (2.0 * gl_FragCoord.x / uViewport.x - 1.0) * uTanHalf * uAspect;
  float y = (2.0 * gl_FragCoord.y / uViewport.y - 1.0) * uTanHalf;
  return normalize(x * uCamU + y * uCamV - uCamW);
}
`;

/**
 * `float atan2Accurate(float y, float x)`: atan2 to a few f32 ulps (the GPU's built-in atan may be
 * an approximation of ~1e-4 rad; the SHRM grid lookup magnifies such errors where the map is steep).
 * Range reduction to [0, 1], then the half-angle identity atan t = 2 atan(t / (1 + √(1 + t²)))
 * to |u| ≤ tan(π/8) ≈ 0.414, where the odd Taylor series to u^15 is exact to 1e-8.
 */
export const ATAN2_GLSL = `
float atanUnitInterval(float t) {
  float u = t / (1.0 + sqrt(1.0 + t * t));
  float u2 = u * u;
  float p = -1.0 / 15.0;
  p = p * u2 + 1.0 / 13.0;
  p = p * u2 - 1.0 / 11.0;
  p = p * u2 + 1.0 / 9.0;
  p = p * u2 - 1.0 / 7.0;
  p = p * u2 + 1.0 / 5.0;
  p = p * u2 - 1.0 / 3.0;
  p = p * u2 + 1.0;
  return 2.0 * u * p;
}
float atan2Accurate(float y, float x) {
  float ax = abs(x), ay = abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  float a = ay <= ax ? atanUnitInterval(ay / ax) : ${glslFloat(Math.PI / 2)} - atanUnitInterval(ax / ay);
  if (x < 0.0) a = ${glslFloat(Math.PI)} - a;
  return y < 0.0 ? -a : a;
}
`;

/**
 * `vec3 exactBarycentrics(ivec3 tri, vec3 eye, vec3 dir)`: the barycentric weights of the point
 * where the pixel's primary ray (eye + t·dir) meets triangle `tri` (vertex positions from the
 * record texture `uPositions`), by Möller–Trumbore — the ray tracer's hit of `shlight render`,
 * free of the rasterizer's sub-pixel snapping (which moves the interpolated normal by up to ~1e-3
 * of a triangle: enough to show in a sharp reflection map).
 */
export const EXACT_HIT_GLSL = `
uniform highp sampler2D uPositions;  // record v: xyz of vertex v
uniform highp sampler2D uNormals;    // record v: unit normal of vertex v
vec3 exactBarycentrics(ivec3 tri, vec3 eye, vec3 dir) {
  vec3 p0 = fetchVec(uPositions, tri.x).xyz;
  vec3 e1 = fetchVec(uPositions, tri.y).xyz - p0;
  vec3 e2 = fetchVec(uPositions, tri.z).xyz - p0;
  vec3 pv = cross(dir, e2);
  float det = dot(e1, pv);
  vec3 tv = eye - p0;
  float u = dot(tv, pv) / det;
  float v = dot(dir, cross(tv, e1)) / det;
  return vec3(1.0 - u - v, u, v);
}
vec3 shadingNormal(ivec3 tri, vec3 b) {
  return normalize(b.x * fetchVec(uNormals, tri.x).xyz + b.y * fetchVec(uNormals, tri.y).xyz + b.z * fetchVec(uNormals, tri.z).xyz);
}
`;
