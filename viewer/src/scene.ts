/**
 * The scene a `shlight view` server or `--export DIR` folder provides (docs/viewer.md):
 * `scene.json` describes it, every array lives in `scene.bin` (little-endian, 4-byte aligned),
 * referenced by `{offset, length, type, shape}`.
 */

/** One array entry of scene.json. */
export interface ArrayRef {
  offset: number;
  length: number;
  type: "f32" | "u32";
  shape: number[];
}

export interface SceneCamera {
  eye: number[];
  target: number[];
  up: number[];
  /** Vertical field of view, degrees. */
  fov: number;
}

interface SceneJson {
  format: string;
  version: number;
  title?: string;
  sources?: { mesh?: string; light?: string; bake?: string | null };
  mesh: {
    vertices: number;
    triangles: number;
    bounds: { min: number[]; max: number[] };
    positions: ArrayRef;
    normals: ArrayRef;
    indices: ArrayRef;
    albedo: ArrayRef | null;
  };
  camera: SceneCamera | null;
  /** Optional: how the page opens (`shlight view --mode`). */
  initial?: { mode?: string } | null;
  light: {
    lmax: number;
    coeffs: ArrayRef;
    auto_exposure: number;
    background: { width: number; height: number; data: ArrayRef } | null;
  };
  transfer: {
    lmax: number;
    channels: number;
    albedo_baked: boolean;
    samples?: number;
    seed?: number;
    unshadowed: ArrayRef | null;
    shadowed: ArrayRef | null;
    bounces: ArrayRef[];
  } | null;
  glossy: {
    lmax: number;
    n: number;
    clusters: number;
    pca: number;
    channels: number;
    phong: number;
    factors: number[];
    relative_sq_error?: number;
    cluster_data: ArrayRef;
    assignment: ArrayRef;
    weights: ArrayRef;
  } | null;
  shrm: {
    brdf: string;
    frame: "normal" | "reflection" | "reflection-normal";
    lmax: number;
    view_lmax: number;
    rows: number;
    cols: number;
    channels: number;
    /** Schlick's F0 per channel where the map carries the Fresnel view factor (.shrm version 2). */
    view_fresnel_f0?: [number, number, number] | null;
    data: ArrayRef;
  } | null;
}

/** Diffuse transfer: each array is [vertices][channels][(lmax+1)²]. */
export interface DiffuseTransfer {
  lmax: number;
  channels: number;
  albedoBaked: boolean;
  samples: number | null;
  unshadowed: Float32Array | null;
  shadowed: Float32Array | null;
  /** T^1 … T^B, each bounce alone. */
  bounces: Float32Array[];
}

/** CPCA-compressed glossy transfer (Sloan et al. 2003). */
export interface GlossyTransfer {
  lmax: number;
  /** Coefficients per matrix side, (lmax+1)². */
  n: number;
  clusters: number;
  pca: number;
  channels: number;
  phong: number;
  /** Zonal factors c_l of the normalized Phong lobe, l = 0..lmax. */
  factors: number[];
  relativeSqError: number | null;
  /** [clusters][1+pca][n][n]: mean matrix, then the PCA basis matrices, row-major. */
  clusterData: Float32Array;
  /** [vertices][channels] cluster index. */
  assignment: Uint32Array;
  /** [vertices][channels][pca]. */
  weights: Float32Array;
}

/** An SH reflection map (Ramamoorthi & Hanrahan 2002) of the scene's original light. */
export interface ShrmData {
  brdf: string;
  frame: "normal" | "reflection" | "reflection-normal";
  lmax: number;
  viewLmax: number;
  rows: number;
  cols: number;
  channels: number;
  /** [rows][cols][(viewLmax+1)²][channels]: B_pq(α_j, β_k). */
  data: Float32Array;
  /**
   * Schlick's F0 per display channel (r, g, b) where the map carries the Fresnel view factor: the
   * series is multiplied by F0 + (1 − F0)(1 − N·V)⁵ at the look-up (crates/glossy `Shrm::view_fresnel`);
   * null for every other map. A one-channel map uses its channel's F0 for all three.
   */
  viewFresnelF0: [number, number, number] | null;
}

export interface Scene {
  title: string;
  /** The mode the page opens in without ?mode= (scene.json `initial.mode`), if any. */
  initialMode: string | null;
  sources: { mesh: string; light: string; bake: string | null };
  vertices: number;
  triangles: number;
  bounds: { min: number[]; max: number[] };
  /** [vertices][3], model units. */
  positions: Float32Array;
  /** [vertices][3], unit. */
  normals: Float32Array;
  /** [triangles][3], counter-clockwise seen from the front. */
  indices: Uint32Array;
  /** [vertices][3] linear RGB, or null. */
  albedo: Float32Array | null;
  camera: SceneCamera;
  light: {
    lmax: number;
    /** [(lmax+1)²][3] RGB radiance, unrotated. */
    coeffs: Float32Array;
    /** Stops: log2(0.4 / mean luminance). */
    autoExposure: number;
    background: { width: number; height: number; data: Float32Array } | null;
  };
  transfer: DiffuseTransfer | null;
  glossy: GlossyTransfer | null;
  shrm: ShrmData | null;
}

function view(bin: ArrayBuffer, a: ArrayRef, what: string, want: "f32" | "u32"): Float32Array | Uint32Array {
  if (!a || typeof a.offset !== "number" || typeof a.length !== "number") {
    throw new Error(`scene.json: ${what} is not an array entry`);
  }
  if (a.type !== want) throw new Error(`scene.json: ${what} has type ${a.type}, expected ${want}`);
  if (a.offset % 4 !== 0) throw new Error(`scene.json: ${what} is not 4-byte aligned (offset ${a.offset})`);
  const shapeLen = (a.shape || []).reduce((p, q) => p * q, 1);
  if (a.shape && shapeLen !== a.length) {
    throw new Error(`scene.json: ${what} has length ${a.length} but shape [${a.shape.join(", ")}]`);
  }
  if (a.offset + 4 * a.length > bin.byteLength) {
    throw new Error(`scene.json: ${what} (bytes ${a.offset}..${a.offset + 4 * a.length}) lies beyond scene.bin (${bin.byteLength} bytes)`);
  }
  return want === "f32" ? new Float32Array(bin, a.offset, a.length) : new Uint32Array(bin, a.offset, a.length);
}
const f32 = (bin: ArrayBuffer, a: ArrayRef, what: string) => view(bin, a, what, "f32") as Float32Array;
const u32 = (bin: ArrayBuffer, a: ArrayRef, what: string) => view(bin, a, what, "u32") as Uint32Array;

function expectLength(arr: ArrayLike<number>, n: number, what: string): void {
  if (arr.length !== n) throw new Error(`scene.json: ${what} has ${arr.length} values, expected ${n}`);
}

/**
 * The default framing of `shlight render` (crates/render/src/perspective.rs, `framing`): from +z
 * toward −z at the bounding box's centre, +y up, 30° vertical fov, at the nearest distance where
 * all eight corners are inside the image (+5%). Used only when scene.json has no camera.
 */
export function defaultFraming(bounds: { min: number[]; max: number[] }, width: number, height: number): SceneCamera {
  const c = [0, 1, 2].map((k) => 0.5 * (bounds.min[k] + bounds.max[k]));
  const half = [0, 1, 2].map((k) => 0.5 * (bounds.max[k] - bounds.min[k]));
  const tv = Math.tan((15 * Math.PI) / 180);
  const th = (tv * Math.max(width, 1)) / Math.max(height, 1);
  const need = half[2] + Math.max(half[0] / th, half[1] / tv);
  const dist = 1.05 * Math.max(need, 1e-9 * (1 + Math.max(...c.map(Math.abs))));
  return { eye: [c[0], c[1], c[2] + dist], target: c, up: [0, 1, 0], fov: 30 };
}

/** Fetch and check `scene.json` and `scene.bin` (URLs relative to the page). */
export async function loadScene(base = ""): Promise<Scene> {
  const jr = await fetch(base + "scene.json");
  if (!jr.ok) throw new Error(`cannot load scene.json: HTTP ${jr.status}`);
  const j = (await jr.json()) as SceneJson;
  if (j.format !== "shlight-view") throw new Error(`scene.json: format "${j.format}" is not "shlight-view"`);
  if (j.version !== 1) throw new Error(`scene.json: version ${j.version} is not supported (this viewer reads version 1)`);
  const br = await fetch(base + "scene.bin");
  if (!br.ok) throw new Error(`cannot load scene.bin: HTTP ${br.status}`);
  const bin = await br.arrayBuffer();

  const V = j.mesh.vertices;
  const positions = f32(bin, j.mesh.positions, "mesh.positions");
  expectLength(positions, 3 * V, "mesh.positions");
  const normals = f32(bin, j.mesh.normals, "mesh.normals");
  expectLength(normals, 3 * V, "mesh.normals");
  const indices = u32(bin, j.mesh.indices, "mesh.indices");
  expectLength(indices, 3 * j.mesh.triangles, "mesh.indices");
  const albedo = j.mesh.albedo ? f32(bin, j.mesh.albedo, "mesh.albedo") : null;
  if (albedo) expectLength(albedo, 3 * V, "mesh.albedo");

  const ln = (j.light.lmax + 1) ** 2;
  const coeffs = f32(bin, j.light.coeffs, "light.coeffs");
  expectLength(coeffs, 3 * ln, "light.coeffs");
  const bg = j.light.background;
  const background = bg ? { width: bg.width, height: bg.height, data: f32(bin, bg.data, "light.background.data") } : null;
  if (background && bg) expectLength(background.data, 3 * bg.width * bg.height, "light.background.data");

  let transfer: DiffuseTransfer | null = null;
  if (j.transfer) {
    const t = j.transfer;
    const per = V * t.channels * (t.lmax + 1) ** 2;
    const opt = (a: ArrayRef | null, what: string) => {
      if (!a) return null;
      const v = f32(bin, a, what);
      expectLength(v, per, what);
      return v;
    };
    transfer = {
      lmax: t.lmax,
      channels: t.channels,
      albedoBaked: !!t.albedo_baked,
      samples: t.samples ?? null,
      unshadowed: opt(t.unshadowed, "transfer.unshadowed"),
      shadowed: opt(t.shadowed, "transfer.shadowed"),
      bounces: (t.bounces || []).map((b, i) => opt(b, `transfer.bounces[${i}]`) as Float32Array),
    };
    if (t.channels !== 1 && t.channels !== 3) throw new Error(`scene.json: transfer.channels ${t.channels} (1 or 3)`);
  }

  let glossy: GlossyTransfer | null = null;
  if (j.glossy) {
    const g = j.glossy;
    const clusterData = f32(bin, g.cluster_data, "glossy.cluster_data");
    expectLength(clusterData, g.clusters * (1 + g.pca) * g.n * g.n, "glossy.cluster_data");
    const assignment = u32(bin, g.assignment, "glossy.assignment");
    expectLength(assignment, V * g.channels, "glossy.assignment");
    const weights = f32(bin, g.weights, "glossy.weights");
    expectLength(weights, V * g.channels * g.pca, "glossy.weights");
    if (g.n !== (g.lmax + 1) ** 2) throw new Error(`scene.json: glossy.n ${g.n} is not (lmax+1)² for lmax ${g.lmax}`);
    glossy = {
      lmax: g.lmax, n: g.n, clusters: g.clusters, pca: g.pca, channels: g.channels, phong: g.phong,
      factors: g.factors, relativeSqError: g.relative_sq_error ?? null, clusterData, assignment, weights,
    };
  }

  let shrm: ShrmData | null = null;
  if (j.shrm) {
    const s = j.shrm;
    const data = f32(bin, s.data, "shrm.data");
    expectLength(data, s.rows * s.cols * (s.view_lmax + 1) ** 2 * s.channels, "shrm.data");
    const f0 = s.view_fresnel_f0;
    if (f0 != null && !(Array.isArray(f0) && f0.length === 3 && f0.every((f) => typeof f === "number" && f >= 0 && f < 1))) {
      throw new Error(`scene.json: shrm.view_fresnel_f0 must be three numbers in [0, 1), got ${JSON.stringify(f0)}`);
    }
    const viewFresnelF0: [number, number, number] | null = f0 == null ? null : s.channels === 1 ? [f0[0], f0[0], f0[0]] : [f0[0], f0[1], f0[2]];
    shrm = { brdf: s.brdf, frame: s.frame, lmax: s.lmax, viewLmax: s.view_lmax, rows: s.rows, cols: s.cols, channels: s.channels, data, viewFresnelF0 };
  }

  return {
    title: j.title || "shlight scene",
    initialMode: j.initial?.mode ?? null,
    sources: { mesh: j.sources?.mesh ?? "", light: j.sources?.light ?? "", bake: j.sources?.bake ?? null },
    vertices: V,
    triangles: j.mesh.triangles,
    bounds: j.mesh.bounds,
    positions, normals, indices, albedo,
    camera: j.camera ?? defaultFraming(j.mesh.bounds, 1, 1),
    light: { lmax: j.light.lmax, coeffs, autoExposure: j.light.auto_exposure, background },
    transfer, glossy, shrm,
  };
}
