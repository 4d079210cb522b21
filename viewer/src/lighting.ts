/**
 * The CPU side of relighting, once per frame or per change: the light rotated (by the rotation
 * of viewer/src/sh/rotation.ts), windowed and truncated, turned into the uniform arrays of each
 * mode; the CPCA per-cluster projections; the albedo-weighted diffuse transfer.
 *
 * Coefficient arrays are [(lmax+1)²][3] RGB, index l(l+1)+m (docs/conventions.md).
 */
import { ShRotation } from "./sh/rotation";
import { clampedCosineFactors } from "./sh/window";
import type { DiffuseTransfer, GlossyTransfer } from "./scene";

/** The highest degree the GPU evaluates (GLSL basis unrolled to lmax 8, 81 coefficients). */
export const GPU_MAX_LMAX = 8;

/** The light of the scene (or of a dropped probe), rotated on demand. */
export class RotatedLight {
  readonly lmax: number;
  /** Unrotated [(lmax+1)²][3]. */
  readonly base: Float64Array;
  /** Rotated by the last `rotate`, [(lmax+1)²][3]. */
  readonly rotated: Float64Array;
  private readonly rot: ShRotation;

  constructor(coeffs: ArrayLike<number>, lmax: number) {
    // Anything above the GPU's degree is never used: keep lmax ≤ 8.
    this.lmax = Math.min(lmax, GPU_MAX_LMAX);
    const n = (this.lmax + 1) ** 2 * 3;
    this.base = Float64Array.from({ length: n }, (_, i) => coeffs[i]);
    this.rotated = new Float64Array(n);
    this.rot = new ShRotation(this.lmax);
    this.rotate([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  }

  /** Rotated = D(R) base: the environment turned by R (row-major 3×3; a light at d moves to R d). */
  rotate(r: ArrayLike<number>): void {
    this.rot.setMatrix(r, this.lmax);
    this.rot.apply(this.base, this.rotated, this.lmax, 3);
  }
}

/**
 * `out[i·3 + c] = g_l · h_l · L'_i,c` for l ≤ lmaxUse, 0 above (up to `nOut` coefficients):
 * truncation and window in one pass. `bandGain[l]` is a per-band factor (Â_l/π for irradiance,
 * 1 for radiance), `h` the window factors (length ≥ lmaxUse+1).
 */
export function bandScaled(light: RotatedLight, lmaxUse: number, nOut: number, h: ArrayLike<number>, bandGain: ArrayLike<number> | null, out: Float32Array): Float32Array {
  out.fill(0);
  const top = Math.min(lmaxUse, light.lmax);
  for (let l = 0; l <= top; l++) {
    const g = h[l] * (bandGain ? bandGain[l] : 1);
    for (let i = l * l; i < (l + 1) * (l + 1) && i < nOut; i++) {
      for (let c = 0; c < 3; c++) out[3 * i + c] = g * light.rotated[3 * i + c];
    }
  }
  return out;
}

/**
 * Exit radiance factors of a Lambertian surface per band: Â_l/π (so B = ρ Σ (Â_l/π) L_lm y_lm(n)),
 * Â_l from viewer/src/sh/window.ts (the recurrence of crates/sh/src/zonal.rs: Â_0 = π,
 * Â_1 = 2π/3, Â_2 = π/4, odd l > 1 zero, Â_4 = −π/24, Â_6 = π/64, Â_8 = −5π/768 …).
 */
export function lambertBandGains(lmax: number): Float64Array {
  const a = clampedCosineFactors(lmax);
  for (let l = 0; l <= lmax; l++) a[l] /= Math.PI;
  return a;
}

/** Which diffuse transfer a PRT mode uses. */
export type DiffuseKind = "unshadowed" | "shadowed" | "interreflected";

/** Whether the scene's transfer supports a mode. */
export function hasDiffuse(t: DiffuseTransfer | null, kind: DiffuseKind): boolean {
  if (!t) return false;
  if (kind === "unshadowed") return !!t.unshadowed;
  if (kind === "shadowed") return !!t.shadowed;
  return !!t.shadowed && t.bounces.length > 0;
}

/**
 * The per-vertex transfer with the albedo folded in, one RGBA record per (vertex, coefficient),
 * rgb = channels: unshadowed `ρ T_u`, shadowed `ρ T^0`, interreflected `Σ_b ρ^(b+1) T^b`
 * (b = 0 the shadowed transfer, b ≥ 1 bounce b alone: a unit-albedo bake is linear in ρ^(b+1)
 * per bounce). With `albedoBaked` the arrays already hold the albedo: plain sums.
 * `albedo`: [vertices][3] per vertex. Recomputed when the mode or the albedo changes.
 */
export function effectiveTransfer(t: DiffuseTransfer, kind: DiffuseKind, albedo: Float32Array, vertices: number, out?: Float32Array): Float32Array {
  const n = (t.lmax + 1) ** 2;
  const ch = t.channels;
  const layers: Float32Array[] =
    kind === "unshadowed" ? [t.unshadowed!] : kind === "shadowed" ? [t.shadowed!] : [t.shadowed!, ...t.bounces];
  const res = out && out.length === vertices * n * 4 ? out : new Float32Array(vertices * n * 4);
  res.fill(0);
  for (let v = 0; v < vertices; v++) {
    for (let c = 0; c < 3; c++) {
      const rho = t.albedoBaked ? 1 : albedo[3 * v + c];
      const src = ch === 1 ? 0 : c;
      let pow = rho; // ρ^(b+1)
      for (let b = 0; b < layers.length; b++) {
        const layer = layers[b];
        const base = (v * ch + src) * n;
        const o = v * n * 4 + c;
        for (let i = 0; i < n; i++) res[o + 4 * i] += pow * layer[base + i];
        pow *= rho;
      }
    }
  }
  return res;
}

/**
 * The CPCA runtime's per-frame step (crates/transfer/src/cpca.rs `CpcaFile::relight`):
 * `P_kj = M_kj L'` for every cluster k and j = 0 (the mean) … pca, per light channel, written as
 * one RGBA record per (k, j, i) at ((k(1+pca) + j) n + i), rgb = light channels.
 * `light`: [n][3], the glossy lighting (rotated, windowed, truncated).
 */
export function cpcaProject(g: GlossyTransfer, light: Float32Array, out: Float32Array): Float32Array {
  const n = g.n;
  const nn = n * n;
  const mats = g.clusters * (1 + g.pca);
  for (let m = 0; m < mats; m++) {
    const mat = m * nn;
    for (let i = 0; i < n; i++) {
      let r = 0, gr = 0, b = 0;
      const row = mat + i * n;
      for (let j = 0; j < n; j++) {
        const a = g.clusterData[row + j];
        r += a * light[3 * j];
        gr += a * light[3 * j + 1];
        b += a * light[3 * j + 2];
      }
      const o = 4 * (m * n + i);
      out[o] = r;
      out[o + 1] = gr;
      out[o + 2] = b;
    }
  }
  return out;
}

/**
 * A grey (one-channel) diffuse transfer packed for the relight pass, every layer of the scene at
 * once (independent of mode and albedo): layers [unshadowed?, shadowed?, bounce 1 … B], record
 * (v·layers + layer)·q + k holds coefficients 4k … 4k+3 of that vertex and layer (zero past n),
 * q = ⌈n/4⌉. `unshadowed` / `shadowed`: their layer index (null: absent); bounces follow shadowed.
 */
export interface PackedTransfer {
  data: Float32Array;
  layers: number;
  q: number;
  unshadowed: number | null;
  shadowed: number | null;
}

export function packTransfer(t: DiffuseTransfer, vertices: number): PackedTransfer {
  if (t.channels !== 1) throw new Error("packTransfer: a one-channel transfer only");
  const n = (t.lmax + 1) ** 2;
  const q = Math.ceil(n / 4);
  const list: Float32Array[] = [];
  const unshadowed = t.unshadowed ? list.push(t.unshadowed) - 1 : null;
  const shadowed = t.shadowed ? list.push(t.shadowed) - 1 : null;
  if (t.shadowed) list.push(...t.bounces);
  const L = list.length;
  const data = new Float32Array(vertices * L * q * 4);
  for (let v = 0; v < vertices; v++) {
    for (let b = 0; b < L; b++) data.set(list[b].subarray(v * n, v * n + n), (v * L + b) * q * 4);
  }
  return { data, layers: L, q, unshadowed, shadowed };
}

/** The light [n][3] as three vec4 arrays (red, green, blue; 4 coefficients each, zero past `nUse`). */
export function packLight(light: Float32Array, nUse: number, out: { r: Float32Array; g: Float32Array; b: Float32Array }): void {
  out.r.fill(0); out.g.fill(0); out.b.fill(0);
  for (let i = 0; i < nUse; i++) {
    out.r[i] = light[3 * i];
    out.g[i] = light[3 * i + 1];
    out.b[i] = light[3 * i + 2];
  }
}

/**
 * The CPCA assignment and weights of every (vertex, channel) pt, packed for the blend pass
 * (render/materials.ts `cpcaBlendMaterial`): ⌈(1+pca)/4⌉ RGBA records per pt holding
 * [k, w_0 … w_pca−1], zero-padded. Returns the floats and the record count.
 */
export function packAssignWeights(g: GlossyTransfer, vertices: number): { data: Float32Array; records: number } {
  const P = g.pca, ch = g.channels, qa = Math.ceil((1 + P) / 4);
  const records = vertices * ch * qa;
  const data = new Float32Array(records * 4);
  for (let pt = 0; pt < vertices * ch; pt++) {
    const o = pt * qa * 4;
    data[o] = g.assignment[pt];
    for (let j = 0; j < P; j++) data[o + 1 + j] = g.weights[pt * P + j];
  }
  return { data, records };
}

/**
 * Interreflected with a grey albedo (ρ_r = ρ_g = ρ_b at every vertex: no mesh colours, or the
 * constant control): the layers folded into one grey transfer Σ_b ρ^(b+1) T^b, packed as
 * `packTransfer` (one layer), so the relight pass fetches one layer instead of 1 + bounces.
 * Null when the albedo is coloured somewhere (the pass then weighs each layer itself).
 */
export function packInterreflectedGrey(t: DiffuseTransfer, albedo: Float32Array, vertices: number): Float32Array | null {
  if (t.channels !== 1 || !t.shadowed) return null;
  if (!t.albedoBaked) for (let v = 0; v < vertices; v++) if (albedo[3 * v] !== albedo[3 * v + 1] || albedo[3 * v] !== albedo[3 * v + 2]) return null;
  const n = (t.lmax + 1) ** 2, q = Math.ceil(n / 4);
  const layers = [t.shadowed, ...t.bounces];
  const data = new Float32Array(vertices * q * 4);
  for (let v = 0; v < vertices; v++) {
    const rho = t.albedoBaked ? 1 : albedo[3 * v];
    const o = v * q * 4;
    let pow = rho;
    for (const layer of layers) {
      for (let i = 0; i < n; i++) data[o + i] += pow * layer[v * n + i];
      pow *= rho;
    }
  }
  return data;
}

/**
 * `cpcaProject`'s output (record m·n + i, rgb = light channels) repacked for the blend pass:
 * record (m·q + s)·3 + c holds coefficients 4s … 4s+3 of matrix m, light channel c (zero past n),
 * q = ⌈n/4⌉.
 */
export function packProjections(g: GlossyTransfer, proj: Float32Array, out: Float32Array): Float32Array {
  const n = g.n, q = Math.ceil(n / 4), mats = g.clusters * (1 + g.pca);
  out.fill(0);
  for (let m = 0; m < mats; m++) {
    for (let i = 0; i < n; i++) {
      const src = 4 * (m * n + i), dst = ((m * q + (i >> 2)) * 3) * 4 + (i & 3);
      out[dst] = proj[src];
      out[dst + 4] = proj[src + 1];
      out[dst + 8] = proj[src + 2];
    }
  }
  return out;
}
