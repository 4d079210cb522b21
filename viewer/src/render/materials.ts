/**
 * The shaders of every mode (GLSL ES 3.00, RawShaderMaterial). World frame = model frame (the
 * mesh is drawn untransformed); per-pixel directions in world coordinates.
 *
 * Mesh attributes: `position`, `normal` (unit, per vertex), `albedo` (linear RGB per vertex: the
 * mesh's colours, or the constant of the albedo control). Back faces (gl_FrontFacing false; the
 * mesh is counter-clockwise seen from the front) are black in every mode, as `shlight render`.
 */
import * as THREE from "three";
import { ATAN2_GLSL, DATA_TEX_WIDTH, ENCODE_GLSL, EXACT_HIT_GLSL, FETCH_GLSL, PIXEL_RAY_GLSL, PRECISION, glslFloat, shBasisGlsl } from "./glsl";

const MESH_VS_HEAD = `
in vec3 position;
in vec3 normal;
in vec3 albedo;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
`;

const FS_HEAD = `
out vec4 fragColor;
`;

function material(vs: string, fs: string, uniforms: Record<string, THREE.IUniform>, side: THREE.Side = THREE.DoubleSide): THREE.RawShaderMaterial {
  return new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: PRECISION + vs,
    fragmentShader: PRECISION + fs,
    uniforms,
    side,
    depthTest: true,
    depthWrite: true,
  });
}

/** The uniforms of PIXEL_RAY_GLSL (set each frame by the viewer: `setPixelRay`). */
export function pixelRayUniforms(): Record<string, THREE.IUniform> {
  return {
    uViewport: { value: new THREE.Vector2(1, 1) },
    uCamU: { value: new THREE.Vector3(1, 0, 0) }, uCamV: { value: new THREE.Vector3(0, 1, 0) }, uCamW: { value: new THREE.Vector3(0, 0, 1) },
    uTanHalf: { value: Math.tan(Math.PI / 12) }, uAspect: { value: 1 },
  };
}

/** Uniforms every mesh and background material has. */
export function commonUniforms(): Record<string, THREE.IUniform> {
  return { uExposureGain: { value: 1 } };
}

/**
 * Irradiance (Ramamoorthi & Hanrahan 2001), per pixel: B = ρ Σ_i (Â_l h_l/π) L'_i y_i(n), n the
 * interpolated vertex normal normalized. `uIrr` holds (Â_l h_l/π) L'_i; the shader is generated for
 * the lmax in use ((lmax+1)² basis functions per pixel, one material per lmax).
 */
export function irradianceMaterial(lmax: number): THREE.RawShaderMaterial {
  const n = (lmax + 1) ** 2;
  const vs = MESH_VS_HEAD + `
out vec3 vNormal;
out vec3 vAlbedo;
void main() {
  vNormal = normal;
  vAlbedo = albedo;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
  const fs = FS_HEAD + ENCODE_GLSL + shBasisGlsl(lmax) + `
in vec3 vNormal;
in vec3 vAlbedo;
uniform vec3 uIrr[${n}];
void main() {
  if (!gl_FrontFacing) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  float y[${n}];
  shBasis(normalize(vNormal), y);
  vec3 e = vec3(0.0);
  for (int i = 0; i < ${n}; i++) e += uIrr[i] * y[i];
  fragColor = vec4(encodeOutput(vAlbedo * e), 1.0);
}`;
  return material(vs, fs, { ...commonUniforms(), uIrr: { value: new Float32Array(3 * n) } });
}

/**
 * Diffuse PRT (Sloan et al. 2002), relight pass (only when the lighting, albedo, lmax or mode
 * changes): the exit radiance of every vertex B_p,c = Σ_i T̃_p,i,c L'_i,c, i < (lmax+1)² (the lmax
 * in use), T̃ the transfer with the albedo folded in (lighting.ts `effectiveTransfer`, record
 * p·stride + i of `uTransfer`, stride the bake's coefficient count), written to a float render
 * target with one RGBA record per vertex (rgb = B_p). A full-screen triangle: fragment (x, y) is
 * vertex y·DATA_TEX_WIDTH + x.
 */
export function diffuseRelightMaterial(o: { lmax: number; stride: number; vertices: number }): THREE.RawShaderMaterial {
  const n = (o.lmax + 1) ** 2;
  const vs = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
  const fs = FS_HEAD + FETCH_GLSL + `
uniform highp sampler2D uTransfer;
uniform vec3 uLight[${n}];
void main() {
  int p = int(gl_FragCoord.y) * ${DATA_TEX_WIDTH} + int(gl_FragCoord.x);
  if (p >= ${o.vertices}) { fragColor = vec4(0.0); return; }
  int base = p * ${o.stride};
  vec3 b = vec3(0.0);
  for (int i = 0; i < ${n}; i++) b += fetchVec(uTransfer, base + i).rgb * uLight[i];
  fragColor = vec4(b, 1.0);
}`;
  const m = material(vs, fs, { uTransfer: { value: null }, uLight: { value: new Float32Array(3 * n) } });
  m.depthTest = false;
  m.depthWrite = false;
  return m;
}

/**
 * Diffuse PRT relight pass for a grey transfer (lighting.ts `packTransfer`: four coefficients per
 * texel, every layer of the scene): B_p = Σ_b ρ_p^(b+1) ⊙ (T^b_p · L') over the mode's `count`
 * layers from `first` (one for unshadowed / shadowed: ρ ⊙ (T · L'); shadowed and each bounce alone
 * for interreflected), ρ_p from `uAlbedo` (record p; 1 with `albedo` false: the bake holds it),
 * L' at the lmax in use as three vec4 arrays per channel (`uLr`, `uLg`, `uLb`, zero past n).
 * Fragment (x, y) is vertex y·DATA_TEX_WIDTH + x, as diffuseRelightMaterial.
 */
export function diffuseRelightPackedMaterial(o: { lmax: number; q: number; layers: number; first: number; count: number; albedo: boolean; vertices: number }): THREE.RawShaderMaterial {
  const qn = Math.ceil((o.lmax + 1) ** 2 / 4);
  const vs = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
  const fs = FS_HEAD + FETCH_GLSL + `
uniform highp sampler2D uTransfer;
uniform highp sampler2D uAlbedo;
uniform vec4 uLr[${qn}];
uniform vec4 uLg[${qn}];
uniform vec4 uLb[${qn}];
void main() {
  int p = int(gl_FragCoord.y) * ${DATA_TEX_WIDTH} + int(gl_FragCoord.x);
  if (p >= ${o.vertices}) { fragColor = vec4(0.0); return; }
  vec3 rho = ${o.albedo ? "fetchVec(uAlbedo, p).rgb" : "vec3(1.0)"};
  vec3 w = rho;
  vec3 b = vec3(0.0);
  for (int l = 0; l < ${o.count}; l++) {
    int base = (p * ${o.layers} + ${o.first} + l) * ${o.q};
    vec3 s = vec3(0.0);
    for (int k = 0; k < ${qn}; k++) {
      vec4 t = fetchVec(uTransfer, base + k);
      s += vec3(dot(t, uLr[k]), dot(t, uLg[k]), dot(t, uLb[k]));
    }
    b += w * s;
    w *= rho;
  }
  fragColor = vec4(b, 1.0);
}`;
  const m = material(vs, fs, {
    uTransfer: { value: null }, uAlbedo: { value: null },
    uLr: { value: new Float32Array(4 * qn) }, uLg: { value: new Float32Array(4 * qn) }, uLb: { value: new Float32Array(4 * qn) },
  });
  m.depthTest = false;
  m.depthWrite = false;
  return m;
}

/**
 * Diffuse PRT, draw pass: the vertex's exit radiance B_p from the relight pass (`uRadiance`,
 * record gl_VertexID), interpolated per pixel (perspective-correct, as the CPU's hit barycentrics).
 */
export function diffusePrtMaterial(): THREE.RawShaderMaterial {
  const vs = MESH_VS_HEAD + FETCH_GLSL + `
uniform highp sampler2D uRadiance;
out vec3 vColor;
void main() {
  vColor = fetchVec(uRadiance, gl_VertexID).rgb;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
  const fs = FS_HEAD + ENCODE_GLSL + `
in vec3 vColor;
void main() {
  if (!gl_FrontFacing) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  fragColor = vec4(encodeOutput(vColor), 1.0);
}`;
  return material(vs, fs, { ...commonUniforms(), uRadiance: { value: null } });
}

/**
 * Glossy PRT with CPCA (Sloan et al. 2003), pass 1 (once per lighting change): the transferred
 * incident radiance of every vertex, L'_p = P_k0 + Σ_j w_pj P_kj, four coefficients per fragment
 * into three float render targets (one per light channel): record p·q + s, q = ⌈n/4⌉, holds
 * coefficients 4s … 4s+3 of vertex p (zero past n) in target R, G, B. Per transfer channel c the
 * vertex's cluster k_c and weights w_c,j come from `uAW`: per (vertex, channel) pt = p·channels + c,
 * ⌈(1+pca)/4⌉ records holding the floats [k, w_0 … w_pca−1] (zero-padded; lighting.ts
 * `packAssignWeights`); the per-cluster products P_kj = M_kj L' (computed on the CPU: lighting.ts
 * `cpcaProject`, repacked by `packProjections`) are in `uProj` at record ((k(1+pca)+j)q + s)·3 + ch,
 * ch the light channel, four coefficients per texel. With three transfer channels, light channel c
 * takes transfer channel c (as `shlight render`).
 * A full-screen triangle: fragment (x, y) is record y·DATA_TEX_WIDTH + x.
 */
export function cpcaBlendMaterial(o: { n: number; pca: number; channels: number; vertices: number }): THREE.RawShaderMaterial {
  const { n, pca: P, channels: ch } = o;
  const q = Math.ceil(n / 4);
  const qa = Math.ceil((1 + P) / 4);
  const vs = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
  const fetchW = (c: number) => Array.from({ length: qa }, (_, k) => `  vec4 w${c}_${k} = fetchVec(uAW, (p * ${ch} + ${c}) * ${qa} + ${k});`).join("\n");
  // Light channel l from transfer channel c: Σ_j w_c,j P_{k_c, j}[l].
  const sum = (c: number, l: number) => {
    const terms = [`fetchVec(uProj, base${c} + ${l})`];
    for (let j = 0; j < P; j++) terms.push(`w${c}_${(j + 1) >> 2}[${(j + 1) & 3}] * fetchVec(uProj, base${c} + ${(j + 1) * q * 3 + l})`);
    return terms.join("\n    + ");
  };
  const body: string[] = [];
  for (let c = 0; c < ch; c++) {
    body.push(fetchW(c));
    body.push(`  int base${c} = ((int(w${c}_0.x + 0.5) * ${(1 + P) * q}) + s) * 3;`);
  }
  const out = ["oR", "oG", "oB"];
  for (let l = 0; l < 3; l++) body.push(`  ${out[l]} = ${sum(ch === 1 ? 0 : l, l)};`);
  const fs = `
layout(location = 0) out vec4 oR;
layout(location = 1) out vec4 oG;
layout(location = 2) out vec4 oB;
` + FETCH_GLSL + `
uniform highp sampler2D uProj;
uniform highp sampler2D uAW;
void main() {
  int rec = int(gl_FragCoord.y) * ${DATA_TEX_WIDTH} + int(gl_FragCoord.x);
  if (rec >= ${o.vertices * q}) { oR = vec4(0.0); oG = vec4(0.0); oB = vec4(0.0); return; }
  int p = rec / ${q};
  int s = rec - p * ${q};
${body.join("\n")}
}`;
  const m = material(vs, fs, { uProj: { value: null }, uAW: { value: null } });
  m.depthTest = false;
  m.depthWrite = false;
  return m;
}

/**
 * Glossy PRT, pass 2, per pixel as crates/render/src/prt.rs `render_glossy`: the hit triangle's
 * three L'_p (pass 1's target `uLp`) blended with the pixel's barycentrics, then the normalized
 * Phong lobe about the pixel's own reflected view: B = ks Σ_l c_l Σ_m L'_lm y_lm(R),
 * R = 2(N·V)N − V, N the interpolated normal, V = −(pixel-centre ray); c_l per coefficient in
 * `uLobe`. Plus kd × the shadowed diffuse PRT, per vertex (VS) and interpolated. Drawn on the
 * de-indexed mesh: each corner carries its triangle's three vertex indices (`tri`), and the
 * fragment takes the ray tracer's exact hit of the pixel ray on that triangle (EXACT_HIT_GLSL).
 */
export function glossyMaterial(o: { lmax: number; diffuseLmax: number | null }): THREE.RawShaderMaterial {
  const n = (o.lmax + 1) ** 2;
  const q = Math.ceil(n / 4);
  const nd = o.diffuseLmax === null ? 0 : (o.diffuseLmax + 1) ** 2;
  const vs = `
in vec3 position;
in vec3 normal;
in vec3 tri;     // the triangle's vertex indices (exact in f32)
in float vertex; // this corner's vertex index
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
` + FETCH_GLSL + `
${nd ? `uniform highp sampler2D uTransfer;
uniform vec3 uDiffuseLight[${nd}];
uniform float uKd;` : ""}
flat out ivec3 vTri;
out vec3 vDiffuse;
void main() {
  vTri = ivec3(tri + 0.5);
  vec3 d = vec3(0.0);
${nd ? `  if (uKd != 0.0) {
    int db = int(vertex + 0.5) * ${nd};
    for (int i = 0; i < ${nd}; i++) d += fetchVec(uTransfer, db + i).rgb * uDiffuseLight[i];
    d *= uKd;
  }` : ""}
  vDiffuse = d;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
  const fs = FS_HEAD + ENCODE_GLSL + FETCH_GLSL + PIXEL_RAY_GLSL + EXACT_HIT_GLSL + shBasisGlsl(o.lmax) + `
flat in ivec3 vTri;
in vec3 vDiffuse;
uniform highp sampler2D uLpR;  // pass 1: record p·${q} + s, coefficients 4s … 4s+3, per light channel
uniform highp sampler2D uLpG;
uniform highp sampler2D uLpB;
uniform float uLobe[${n}];
uniform float uKs;
uniform vec3 uEye;      // camera position, world
void main() {
  if (!gl_FrontFacing) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  // The ray tracer's hit (exact barycentrics), as shlight render: normal and L'_p blend.
  vec3 ray = pixelRay();
  vec3 bc = exactBarycentrics(vTri, uEye, ray);
  vec3 nrm = shadingNormal(vTri, bc);
  vec3 v = -ray;
  vec3 r = normalize(2.0 * dot(nrm, v) * nrm - v);
  float y[${n}];
  shBasis(r, y);
  // Per quad s of four coefficients: c_l y_i(R) dotted with the barycentric blend of L'_p.
  ivec3 vb = vTri * ${q};
  vec3 b = vec3(0.0);
${Array.from({ length: q }, (_, k) => {
    const c = [0, 1, 2, 3].map((t) => (4 * k + t < n ? `uLobe[${4 * k + t}] * y[${4 * k + t}]` : "0.0")).join(", ");
    const f = (t: string) => `bc.x * fetchVec(${t}, vb.x + ${k}) + bc.y * fetchVec(${t}, vb.y + ${k}) + bc.z * fetchVec(${t}, vb.z + ${k})`;
    return `  {
    vec4 cy = vec4(${c});
    b += vec3(dot(cy, ${f("uLpR")}), dot(cy, ${f("uLpG")}), dot(cy, ${f("uLpB")}));
  }`;
  }).join("\n")}
  fragColor = vec4(encodeOutput(uKs * b + vDiffuse), 1.0);
}`;
  const u: Record<string, THREE.IUniform> = {
    ...commonUniforms(), ...pixelRayUniforms(),
    uLpR: { value: null }, uLpG: { value: null }, uLpB: { value: null }, uLobe: { value: new Float32Array(n) }, uKs: { value: 1 },
    uPositions: { value: null }, uNormals: { value: null }, uEye: { value: new THREE.Vector3() },
  };
  if (nd) Object.assign(u, { uTransfer: { value: null }, uDiffuseLight: { value: new Float32Array(3 * nd) }, uKd: { value: 0 } });
  return material(vs, fs, u);
}

/**
 * SH reflection map (Ramamoorthi & Hanrahan 2002), per pixel: a port of
 * crates/glossy/src/shrm.rs `Shrm::shade_into` at (Rᵀn, Rᵀv) (a rotated environment is the same
 * map seen with the normal and view turned back). The axis d (N, or R = 2(N·V)N − V) has polar
 * angles (α, β), frame x' = (cosα cosβ, cosα sinβ, −sinα), y' = (−sinβ, cosβ, 0); the view
 * coordinate u (V, or N in the reflection-normal frame) in that frame is ω_o = (u·x', u·y', u·d);
 * B = Σ_corners w Σ_i y_i(ω_o) B_i, bilinear on the (α, β) grid: rows α_j = πj/(rows−1)
 * (clamped, j0 ≤ rows−2), columns β_k = 2πk/cols (wrapped). `uShrm`: record
 * (row·cols + col)·nq + i, rgb = channels (one channel repeated). A map with the Fresnel view
 * factor (`viewFresnelF0`, .shrm version 2) holds the series of ρ/F(N·V); the sum is multiplied
 * by Schlick's F(N·V) = F0 + (1 − F0)(1 − N·V)⁵ exactly, as `shade_signed_into` does (N·V is the
 * same before and after the turn by Rᵀ).
 */
export function shrmMaterial(o: { viewLmax: number; rows: number; cols: number; channels: number; frame: "normal" | "reflection" | "reflection-normal"; viewFresnelF0?: [number, number, number] | null }): THREE.RawShaderMaterial {
  const nq = (o.viewLmax + 1) ** 2;
  const frame = o.frame === "normal" ? 0 : o.frame === "reflection" ? 1 : 2;
  // Drawn on the de-indexed mesh (see glossyMaterial): the fragment knows its triangle and takes
  // the ray tracer's exact hit (EXACT_HIT_GLSL) instead of the rasterizer's interpolation.
  const vs = `
in vec3 position;
in vec3 tri;     // the triangle's vertex indices (exact in f32)
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
flat out ivec3 vTri;
void main() {
  vTri = ivec3(tri + 0.5);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
  const fs = FS_HEAD + ENCODE_GLSL + FETCH_GLSL + PIXEL_RAY_GLSL + EXACT_HIT_GLSL + ATAN2_GLSL + shBasisGlsl(o.viewLmax, "shBasisView") + `
flat in ivec3 vTri;
uniform highp sampler2D uShrm;
uniform mat3 uLightRotT;  // Rᵀ, R the light rotation
uniform vec3 uEye;
const float PI = ${glslFloat(Math.PI)};
const int ROWS = ${o.rows};
const int COLS = ${o.cols};
const int NQ = ${nq};
void main() {
  if (!gl_FrontFacing) { fragColor = vec4(0.0, 0.0, 0.0, 1.0); return; }
  vec3 ray = pixelRay();
  vec3 n = uLightRotT * shadingNormal(vTri, exactBarycentrics(vTri, uEye, ray));
  // The view: minus the pixel's primary ray (as the CPU's GBuffer), turned back by Rᵀ.
  vec3 v = uLightRotT * -ray;
  // lookup_axis
  vec3 d = n;
  ${frame !== 0 ? "d = normalize(2.0 * dot(n, v) * n - v);" : ""}
  // axis_frame
  float sa = length(d.xy);
  float cb = 1.0, sb = 0.0;
  if (sa > 0.0) { cb = d.x / sa; sb = d.y / sa; }
  float ca = d.z;
  float alpha = atan2Accurate(sa, ca);
  float beta = atan2Accurate(sb, cb);
  if (beta < 0.0) beta += 2.0 * PI;
  vec3 xa = vec3(ca * cb, ca * sb, -sa);
  vec3 ya = vec3(-sb, cb, 0.0);
  // view_coordinate
  vec3 u = ${frame === 2 ? "n" : "v"};
  vec3 wo = vec3(dot(u, xa), dot(u, ya), dot(u, d));
  float yb[${nq}];
  shBasisView(wo, yb);
  float fy = clamp(alpha / PI * float(ROWS - 1), 0.0, float(ROWS - 1));
  int j0 = min(int(floor(fy)), ROWS - 2);
  float ty = fy - float(j0);
  float fx = beta / (2.0 * PI) * float(COLS);
  float fxf = floor(fx);
  float tx = fx - fxf;
  int k0 = int(fxf) % COLS;
  if (k0 < 0) k0 += COLS;
  int k1 = (k0 + 1) % COLS;
  vec3 outv = vec3(0.0);
  for (int cj = 0; cj < 2; cj++) {
    int j = j0 + cj;
    float wj = cj == 0 ? 1.0 - ty : ty;
    for (int ck = 0; ck < 2; ck++) {
      int k = ck == 0 ? k0 : k1;
      float w = wj * (ck == 0 ? 1.0 - tx : tx);
      int base = (j * COLS + k) * NQ;
      vec3 s = vec3(0.0);
      for (int i = 0; i < NQ; i++) s += yb[i] * fetchVec(uShrm, base + i).rgb;
      outv += w * s;
    }
  }
  ${o.viewFresnelF0 ? `const vec3 F0 = vec3(${o.viewFresnelF0.map(glslFloat).join(", ")});
  outv *= F0 + (1.0 - F0) * pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 5.0);` : ""}
  fragColor = vec4(encodeOutput(outv), 1.0);
}`;
  return material(vs, fs, {
    ...commonUniforms(), ...pixelRayUniforms(), uPositions: { value: null }, uNormals: { value: null }, uShrm: { value: null }, uLightRotT: { value: new THREE.Matrix3() }, uEye: { value: new THREE.Vector3() },
  });
}

/**
 * The SH background's lat-long map (a small pass, only when the light, lmax or window changes):
 * texel (x, y) of a W×H float target holds the reconstruction Σ_i h_l L_i y_i(s) of the
 * *unrotated* light (`uBgLight`: windowed, truncated; ringing and all) at the direction s of its
 * centre in the convention of the `env` map (crates/maps `EnvMap`): a = ((x+½)·2/W − 1)·π,
 * p = (y+½)/H·π, s = (sin p sin a, cos p, −sin p cos a) (so atan2(s.x, −s.z) = a, acos(s.y) = p),
 * read from `uDirs` (computed once on the CPU in f64: the GPU's sin and cos may be approximations
 * whose error shows as a sub-pixel warp along the light's steep edges).
 * The background then looks it up at Rᵀd, bilinear, exactly as the `env` map.
 */
export function shBackgroundMapMaterial(lmax: number): THREE.RawShaderMaterial {
  const n = (lmax + 1) ** 2;
  const vs = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;
  const fs = FS_HEAD + shBasisGlsl(lmax) + `
uniform vec3 uBgLight[${n}];
uniform highp sampler2D uDirs;  // texel (x, y): the unit direction of its centre
void main() {
  vec3 s = texelFetch(uDirs, ivec2(gl_FragCoord.xy), 0).xyz;
  float y[${n}];
  shBasis(s, y);
  vec3 c = vec3(0.0);
  for (int i = 0; i < ${n}; i++) c += uBgLight[i] * y[i];
  fragColor = vec4(c, 1.0);
}`;
  const m = material(vs, fs, { uBgLight: { value: new Float32Array(3 * n) }, uDirs: { value: null } });
  m.depthTest = false;
  m.depthWrite = false;
  return m;
}

/**
 * The background, per pixel of a full-screen triangle drawn after the mesh at the far plane
 * (depth test: only pixels the mesh left uncovered run it; a black background skips the pass, the
 * clear colour is black): the ray direction of pixel centre
 * (px, py) exactly as crates/render/src/perspective.rs (`dir = normalize(−w + x·t·aspect·u +
 * y·t·v)`, x = 2(px+½)/W − 1, y = 1 − 2(py+½)/H; gl_FragCoord has y up, so y = 2·fragCoord.y/H − 1);
 * the lat-long map `uEnv` (the `env` map, or the SH reconstruction of shBackgroundMapMaterial) at
 * Rᵀd, bilinear as crates/maps `EnvMap::lookup` (a = atan2(x, −z), p = acos(y) = atan2(|(x, z)|, y),
 * fx = (a/π + 1)·W/2 − ½, fy = p/π·H − ½; x wraps, y clamps), with the accurate atan2 of
 * ATAN2_GLSL (the built-in's error warps the map by a fraction of a pixel).
 */
export function backgroundMaterial(): THREE.RawShaderMaterial {
  const vs = `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 1.0, 1.0); }`;
  const fs = FS_HEAD + ENCODE_GLSL + PIXEL_RAY_GLSL + ATAN2_GLSL + `
uniform highp sampler2D uEnv;
uniform vec2 uEnvSize;      // map width, height (texels)
uniform mat3 uLightRotT;
const float PI = ${glslFloat(Math.PI)};
vec3 envTexel(int x, int y) { return texelFetch(uEnv, ivec2(x, y), 0).rgb; }
void main() {
  vec3 d = pixelRay();
  vec3 s = uLightRotT * d;
  float a = atan2Accurate(s.x, -s.z);
  float p = atan2Accurate(length(s.xz), s.y);
  int W = int(uEnvSize.x), H = int(uEnvSize.y);
  float fx = (a / PI + 1.0) * 0.5 * float(W) - 0.5;
  float fy = clamp(p / PI * float(H) - 0.5, 0.0, float(H - 1));
  float x0f = floor(fx), y0f = floor(fy);
  float ax = fx - x0f, ay = fy - y0f;
  int x0 = int(x0f) % W; if (x0 < 0) x0 += W;
  int x1 = (x0 + 1) % W;
  int y0 = int(y0f);
  int y1 = min(y0 + 1, H - 1);
  vec3 ta = envTexel(x0, y0), tb = envTexel(x1, y0), tc = envTexel(x0, y1), td = envTexel(x1, y1);
  vec3 top = ta + (tb - ta) * ax;
  vec3 bot = tc + (td - tc) * ax;
  vec3 c = top + (bot - top) * ay;
  fragColor = vec4(encodeOutput(c), 1.0);
}`;
  const m = material(vs, fs, {
    ...commonUniforms(),
    ...pixelRayUniforms(),
    uEnv: { value: null }, uEnvSize: { value: new THREE.Vector2(1, 1) },
    uLightRotT: { value: new THREE.Matrix3() },
  }, THREE.DoubleSide);
  m.depthTest = true;
  m.depthWrite = false;
  return m;
}
