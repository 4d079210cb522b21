/**
 * The viewer core: one three.js WebGLRenderer (WebGL2, no tone mapping, no colour management:
 * the shaders write sRGB-encoded values themselves), the mesh with one material per mode, a
 * full-screen background, an OrbitControls camera, and the relighting state. Renders on demand.
 */
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { Scene, SceneCamera } from "./scene";
import {
  GPU_MAX_LMAX, RotatedLight, bandScaled, cpcaProject, effectiveTransfer, hasDiffuse, lambertBandGains, packAssignWeights, packInterreflectedGrey, packLight, packProjections, packTransfer, type DiffuseKind, type PackedTransfer,
} from "./lighting";
import {
  backgroundMaterial, cpcaBlendMaterial, diffusePrtMaterial, diffuseRelightMaterial, diffuseRelightPackedMaterial, glossyMaterial, irradianceMaterial, shBackgroundMapMaterial, shrmMaterial,
} from "./render/materials";
import { DATA_TEX_WIDTH } from "./render/glsl";
import { imageTexture, recordRows, recordTexture, setMaxTextureSize, updateRecordTexture } from "./render/textures";
import { dering } from "./sh/dering";
import { autoExposure, parseWindowSpec, resolveWindow, windowFactors, windowToString, type Window, type WindowSpec } from "./sh/window";

export const MODES = ["irradiance", "unshadowed", "shadowed", "interreflected", "glossy", "shrm", "environment"] as const;
export type Mode = (typeof MODES)[number];
export const BACKGROUNDS = ["env", "sh", "black"] as const;
export type Background = (typeof BACKGROUNDS)[number];

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** Rolling average of the last frames' measured times. */
class Rolling {
  private v: number[] = [];
  constructor(private readonly size = 30) {}
  push(x: number): void {
    this.v.push(x);
    if (this.v.length > this.size) this.v.shift();
  }
  get mean(): number {
    return this.v.length ? this.v.reduce((a, b) => a + b, 0) / this.v.length : 0;
  }
  get last(): number {
    return this.v.length ? this.v[this.v.length - 1] : 0;
  }
}

export class Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.PerspectiveCamera;
  controls: OrbitControls;
  readonly scene: Scene;

  // --- state (see state())
  mode: Mode;
  /** The user's lmax, or null: the mode's default (irradiance 2, PRT the transfer's, else the light's). */
  lmaxChoice: number | null = null;
  windowName = "none";
  private windowSpec: WindowSpec = { kind: "fixed", window: { family: "none" } };
  /** Exposure in stops, or null: automatic (log2(0.4 / mean luminance) of the current light). */
  exposureChoice: number | null = null;
  /** Constant albedo, or null: the mesh's vertex colours (else 1). */
  albedoChoice: number[] | null = null;
  background: Background;
  /** Light rotation R, row-major 3×3: the environment turned by R. */
  readonly lightRotation = Float64Array.from(IDENTITY);
  /** Glossy: weights of the Phong (ks) and shadowed diffuse (kd) terms. */
  ks = 1;
  kd = 0;
  /** The light: the scene's, or a dropped probe's. */
  light: RotatedLight;
  lightAutoExposure: number;
  lightSource: string;
  /** True once a dropped probe replaced the scene's light (the SHRM still shows the original). */
  probeLoaded = false;
  error = "";
  readonly frameTimes = new Rolling(30);
  private readonly syncPixel = new Uint8Array(4);

  // --- GPU objects
  private readonly glScene = new THREE.Scene();
  private readonly mesh: THREE.Mesh;
  private readonly geometry: THREE.BufferGeometry;
  private readonly albedoAttr: THREE.BufferAttribute;
  private readonly bgMesh: THREE.Mesh;
  private readonly bgMat: THREE.RawShaderMaterial;
  private readonly materials = new Map<string, THREE.RawShaderMaterial>();
  private transferTex: THREE.DataTexture | null = null;
  /** Which diffuse mode `transferTex` holds ("" after an albedo change: rebuild). */
  private transferKey = "";
  /** Incremented whenever `transferTex` is rebuilt (the relight pass's cache key). */
  private transferSerial = 0;
  /** Diffuse relight pass: per-vertex exit radiance B_p, one RGBA32F record per vertex. */
  private diffuseTarget: THREE.WebGLRenderTarget | null = null;
  private diffuseRelightScene: THREE.Scene | null = null;
  private diffuseRelightMesh: THREE.Mesh | null = null;
  private diffuseKey = "";
  /** A grey transfer, packed once (lighting.ts packTransfer), and the per-vertex albedo texture. */
  private packed: PackedTransfer | null = null;
  private packedTex: THREE.DataTexture | null = null;
  private albedoTex: THREE.DataTexture | null = null;
  /** Interreflected with a grey albedo: the layers folded (lighting.ts packInterreflectedGrey); "" stale. */
  private foldedTex: THREE.DataTexture | null = null;
  private foldedState: "" | "folded" | "coloured" = "";
  /** The SH background's lat-long map of the unrotated, windowed, truncated light. */
  private shBgTarget: THREE.WebGLRenderTarget | null = null;
  private shBgScene: THREE.Scene | null = null;
  private shBgMesh: THREE.Mesh | null = null;
  private shBgKey = "";
  private shBgDirs: THREE.DataTexture | null = null;
  private glossyDiffuseFresh = false;
  /** CPU time of the last albedo-weighted transfer build (lighting.ts effectiveTransfer), ms. */
  transferBuildMs = 0;
  /** CPU time of the last CPCA per-cluster projection P_kj = M_kj L', ms. */
  cpcaProjectMs = 0;
  private glossyProj: Float32Array | null = null;
  private glossyProjPacked: Float32Array | null = null;
  private glossyProjTex: THREE.DataTexture | null = null;
  private glossyAssignTex: THREE.DataTexture | null = null;
  private glossyDiffuseTex: THREE.DataTexture | null = null;

  /** Glossy and SHRM: the de-indexed mesh (per corner: its triangle's vertex indices, its vertex). */
  private glossyGeometry: THREE.BufferGeometry | null = null;
  /** Glossy pass 1 output: L'_p, three RGBA32F targets (light channels), four coefficients per record. */
  private glossyTarget: THREE.WebGLRenderTarget | null = null;
  private glossyBlendScene: THREE.Scene | null = null;
  private glossyBlendMat: THREE.RawShaderMaterial | null = null;
  private glossyKey = "";
  private deringKey = "";
  private deringWindow: Window = { family: "none" };
  /** Incremented whenever the light is replaced (a probe drop). */
  private lightSerial = 0;
  private shrmTex: THREE.DataTexture | null = null;
  private envTex: THREE.DataTexture | null = null;
  private dirty = true;
  private rafPending = false;
  /** Called after every drawn frame (the panel's readouts). */
  onFrame: (() => void) | null = null;

  constructor(container: HTMLElement, scene: Scene, opts: { mode?: Mode; width?: number; height?: number }) {
    this.scene = scene;
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true, alpha: false, powerPreference: "high-performance" });
    this.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    this.renderer.toneMapping = THREE.NoToneMapping;
    this.renderer.setPixelRatio(opts.width ? 1 : Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x000000, 1);
    this.canvas = this.renderer.domElement;
    setMaxTextureSize(this.renderer.capabilities.maxTextureSize);
    // A shader that fails to compile is an error the page shows (three.js only logs it).
    this.renderer.debug.onShaderError = (gl, program, vs, fs) => {
      const log = (sh: WebGLShader) => (gl.getShaderParameter(sh, gl.COMPILE_STATUS) ? "" : gl.getShaderInfoLog(sh) || "");
      this.error = `a shader of mode ${this.mode} failed to compile: ${(log(vs) + " " + log(fs) + " " + (gl.getProgramInfoLog(program) || "")).trim().slice(0, 400)}`;
      console.error(this.error);
    };
    container.appendChild(this.canvas);

    this.mode = opts.mode && this.modeAvailable(opts.mode) ? opts.mode : "irradiance";
    this.background = scene.light.background ? "env" : "sh";
    this.light = new RotatedLight(scene.light.coeffs, scene.light.lmax);
    this.lightAutoExposure = scene.light.autoExposure;
    this.lightSource = scene.sources.light || "scene light";

    // Mesh
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(scene.positions, 3));
    g.setAttribute("normal", new THREE.BufferAttribute(scene.normals, 3));
    this.albedoAttr = new THREE.BufferAttribute(new Float32Array(3 * scene.vertices), 3);
    g.setAttribute("albedo", this.albedoAttr);
    g.setIndex(new THREE.BufferAttribute(scene.indices, 1));
    g.computeBoundingSphere();
    this.geometry = g;
    this.mesh = new THREE.Mesh(g, irradianceMaterial(0));
    this.mesh.frustumCulled = false;
    this.glScene.add(this.mesh);
    this.fillAlbedo();

    // Background: one full-screen triangle at the far plane (render/materials.ts backgroundMaterial).
    const bg = new THREE.BufferGeometry();
    bg.setAttribute("position", new THREE.BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
    this.bgMat = backgroundMaterial();
    this.bgMesh = new THREE.Mesh(bg, this.bgMat);
    this.bgMesh.frustumCulled = false;
    // After the mesh, at the far plane: the depth test leaves it only the uncovered pixels.
    this.bgMesh.renderOrder = 1;
    this.glScene.add(this.bgMesh);
    if (scene.light.background) {
      const b = scene.light.background;
      this.envTex = imageTexture(b.data, b.width, b.height);
    }

    this.camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
    this.controls = this.makeControls(scene.camera);
    this.setCamera(scene.camera);
    const w = opts.width ?? Math.max(1, container.clientWidth);
    const h = opts.height ?? Math.max(1, container.clientHeight);
    this.setSize(w, h);
  }

  // ------------------------------------------------------------------------------------------
  // Availability and effective settings

  modeAvailable(m: Mode): boolean {
    const s = this.scene;
    switch (m) {
      case "irradiance":
      case "environment":
        return true;
      case "unshadowed":
      case "shadowed":
      case "interreflected":
        return hasDiffuse(s.transfer, m);
      case "glossy":
        return !!s.glossy;
      case "shrm":
        return !!s.shrm;
    }
  }

  /** Why a mode is unavailable (for the panel). */
  modeUnavailableReason(m: Mode): string {
    if (this.modeAvailable(m)) return "";
    if (m === "glossy") return "the scene has no glossy (CPCA) transfer";
    if (m === "shrm") return "the scene has no SH reflection map";
    return `the scene has no ${m} transfer`;
  }

  /** The highest lmax the current mode can use. */
  maxLmax(): number {
    const s = this.scene;
    switch (this.mode) {
      case "unshadowed":
      case "shadowed":
      case "interreflected":
        return Math.min(s.transfer!.lmax, this.light.lmax);
      case "glossy":
        return Math.min(s.glossy!.lmax, this.light.lmax);
      default:
        return Math.min(GPU_MAX_LMAX, this.light.lmax);
    }
  }

  /** The lmax in use: the user's choice clamped to the mode's range, else the mode's default. */
  lmax(): number {
    const max = this.maxLmax();
    if (this.lmaxChoice !== null) return Math.max(0, Math.min(this.lmaxChoice, max));
    return this.mode === "irradiance" ? Math.min(2, max) : max;
  }

  /** The window at the current lmax (a bare family name resolves to its default there). */
  window(): Window {
    const lmax = this.lmax();
    const spec = this.windowSpec;
    if (spec.kind !== "dering") return resolveWindow(spec, lmax);
    // Deringing (sh/dering.ts, the CLI's algorithm) on the unrotated light at this lmax: the
    // window is zonal, so it commutes with the rotation, and non-negativity does not depend on it.
    const key = `${this.lightSerial}|${lmax}|${spec.family}`;
    if (key !== this.deringKey) {
      const n = (lmax + 1) ** 2;
      this.deringWindow = dering(lmax, 3, this.light.base.subarray(0, 3 * n), spec.family).window;
      this.deringKey = key;
    }
    return this.deringWindow;
  }

  exposure(): number {
    return this.exposureChoice ?? this.lightAutoExposure;
  }

  // ------------------------------------------------------------------------------------------
  // Setters (each marks the frame dirty)

  setMode(m: string): void {
    if (!(MODES as readonly string[]).includes(m)) throw new Error(`unknown mode "${m}" (use ${MODES.join(", ")})`);
    const mode = m as Mode;
    if (!this.modeAvailable(mode)) throw new Error(`mode ${m} is not available: ${this.modeUnavailableReason(mode)}`);
    this.mode = mode;
    this.invalidate();
  }

  setLmax(l: number | null): void {
    if (l !== null && (!Number.isInteger(l) || l < 0)) throw new Error(`lmax ${l} must be a whole number ≥ 0`);
    this.lmaxChoice = l;
    this.invalidate();
  }

  setWindow(name: string): void {
    const spec = parseWindowSpec(name);
    const previous = [this.windowSpec, this.windowName] as const;
    this.windowSpec = spec;
    this.windowName = name.trim();
    try {
      this.window(); // validate (and, for dering, compute it now)
    } catch (e) {
      [this.windowSpec, this.windowName] = previous;
      throw new Error(`window "${name}": ${(e as Error).message}`);
    }
    this.invalidate();
  }

  setExposure(stops: number | null): void {
    if (stops !== null && !Number.isFinite(stops)) throw new Error(`exposure ${stops} must be a finite number of stops (or null: automatic)`);
    this.exposureChoice = stops;
    this.invalidate();
  }

  setAlbedo(rgb: number[] | null): void {
    if (rgb !== null) {
      if (!Array.isArray(rgb) || (rgb.length !== 3 && rgb.length !== 1) || rgb.some((v) => !Number.isFinite(v) || v < 0)) {
        throw new Error(`albedo ${JSON.stringify(rgb)}: give [r, g, b] (finite, ≥ 0)`);
      }
      if (rgb.length === 1) rgb = [rgb[0], rgb[0], rgb[0]];
    }
    this.albedoChoice = rgb ? rgb.slice() : null;
    this.fillAlbedo();
    this.transferKey = "";
    this.albedoTex?.dispose();
    this.albedoTex = null;
    this.foldedState = "";
    this.glossyDiffuseFresh = false;
    this.invalidate();
  }

  setBackground(b: string): void {
    if (!(BACKGROUNDS as readonly string[]).includes(b)) throw new Error(`unknown background "${b}" (use env, sh or black)`);
    this.background = b as Background;
    this.invalidate();
  }

  setLightRotation(r: ArrayLike<number>): void {
    for (let i = 0; i < 9; i++) this.lightRotation[i] = r[i];
    this.invalidate();
  }

  setLight(coeffs: ArrayLike<number>, lmax: number, source: string): void {
    this.light = new RotatedLight(coeffs, lmax);
    this.lightAutoExposure = autoExposure(this.light.base, 3);
    this.lightSource = source;
    this.lightSerial++;
    this.probeLoaded = true;
    this.invalidate();
  }

  setCamera(c: SceneCamera): void {
    const ok = (v: unknown, n: number) => Array.isArray(v) && v.length === n && v.every((x) => Number.isFinite(x));
    if (!c || !ok(c.eye, 3) || !ok(c.target, 3) || !ok(c.up, 3) || !Number.isFinite(c.fov) || !(c.fov > 0 && c.fov < 180)) {
      throw new Error("camera: give {eye: [x,y,z], target: [x,y,z], up: [x,y,z], fov: degrees in (0, 180)}");
    }
    const upChanged = !this.camera.up.equals(new THREE.Vector3(c.up[0], c.up[1], c.up[2]));
    this.camera.position.set(c.eye[0], c.eye[1], c.eye[2]);
    this.camera.up.set(c.up[0], c.up[1], c.up[2]);
    this.camera.fov = c.fov;
    this.camera.lookAt(c.target[0], c.target[1], c.target[2]);
    if (upChanged) {
      // OrbitControls fixes its orbit axis from camera.up at construction.
      this.controls.dispose();
      this.controls = this.makeControls(c);
    }
    this.controls.target.set(c.target[0], c.target[1], c.target[2]);
    this.controls.update();
    this.camera.lookAt(c.target[0], c.target[1], c.target[2]);
    this.invalidate();
  }

  cameraState(): SceneCamera {
    const t = this.controls.target;
    return { eye: this.camera.position.toArray(), target: [t.x, t.y, t.z], up: this.camera.up.toArray(), fov: this.camera.fov };
  }

  setSize(w: number, h: number): void {
    if (!(w >= 1 && h >= 1)) throw new Error(`size ${w}×${h}: at least 1×1`);
    this.renderer.setSize(Math.round(w), Math.round(h), true);
    this.camera.aspect = w / h;
    this.invalidate();
  }

  private makeControls(c: SceneCamera): OrbitControls {
    this.camera.up.set(c.up[0], c.up[1], c.up[2]);
    const ctl = new OrbitControls(this.camera, this.canvas);
    ctl.enablePan = false; // right button and shift+drag rotate the light instead
    ctl.enableDamping = false;
    ctl.mouseButtons = { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: null as unknown as THREE.MOUSE };
    ctl.addEventListener("change", () => this.invalidate());
    return ctl;
  }

  // ------------------------------------------------------------------------------------------
  // Frame

  /** Mark the frame out of date; draw at the next animation frame. */
  invalidate(): void {
    this.dirty = true;
    if (!this.rafPending) {
      this.rafPending = true;
      requestAnimationFrame(() => {
        this.rafPending = false;
        if (this.dirty) this.render();
      });
    }
  }

  private fillAlbedo(): void {
    const a = this.albedoAttr.array as Float32Array;
    const V = this.scene.vertices;
    if (this.albedoChoice) {
      for (let v = 0; v < V; v++) a.set(this.albedoChoice, 3 * v);
    } else if (this.scene.albedo) {
      a.set(this.scene.albedo);
    } else {
      a.fill(1);
    }
    this.albedoAttr.needsUpdate = true;
  }

  private materialFor(key: string, make: () => THREE.RawShaderMaterial): THREE.RawShaderMaterial {
    let m = this.materials.get(key);
    if (!m) {
      m = make();
      this.materials.set(key, m);
    }
    return m;
  }

  /** Update the uniforms and textures of the current mode; return its material (null: no mesh). */
  private prepareMesh(gain: number): THREE.RawShaderMaterial | null {
    const s = this.scene;
    const lmax = this.lmax();
    const h = windowFactors(this.window(), lmax);
    switch (this.mode) {
      case "environment":
        return null;
      case "irradiance": {
        // One shader per lmax in use: (lmax+1)² basis functions per pixel, no zero terms.
        const m = this.materialFor(`irradiance:${lmax}`, () => irradianceMaterial(lmax));
        bandScaled(this.light, lmax, (lmax + 1) ** 2, h, lambertBandGains(lmax), m.uniforms.uIrr.value);
        m.uniforms.uExposureGain.value = gain;
        return m;
      }
      case "unshadowed":
      case "shadowed":
      case "interreflected": {
        const t = s.transfer!;
        const m = this.materialFor("diffuse", () => diffusePrtMaterial());
        const key = `${this.mode}`;
        if (t.channels === 1) {
          // A grey transfer: packed once for every mode; the albedo applied in the relight pass.
          if (!this.packedTex) {
            const tb = performance.now();
            this.packed = packTransfer(t, s.vertices);
            this.transferBuildMs = performance.now() - tb;
            this.packedTex = recordTexture(this.packed.data, s.vertices * this.packed.layers * this.packed.q);
            this.packed.data = new Float32Array(0); // the texture holds its own copy
            this.transferSerial++;
          }
          if (!this.albedoTex) {
            const a = this.albedoAttr.array as Float32Array, V = s.vertices, rgba = new Float32Array(4 * V);
            for (let v = 0; v < V; v++) rgba.set(a.subarray(3 * v, 3 * v + 3), 4 * v);
            this.albedoTex = recordTexture(rgba, V);
            this.transferSerial++;
          }
          if (this.mode === "interreflected" && this.foldedState === "") {
            const tb = performance.now();
            const folded = packInterreflectedGrey(t, this.albedoAttr.array as Float32Array, s.vertices);
            this.transferBuildMs = performance.now() - tb;
            this.foldedTex?.dispose();
            this.foldedTex = folded ? recordTexture(folded, s.vertices * this.packed!.q) : null;
            this.foldedState = folded ? "folded" : "coloured";
            this.transferSerial++;
          }
          this.transferKey = key;
        } else if (this.transferKey !== key || !this.transferTex) {
          const tb = performance.now();
          const data = effectiveTransfer(t, this.mode as DiffuseKind, this.albedoAttr.array as Float32Array, s.vertices);
          this.transferBuildMs = performance.now() - tb;
          if (this.transferTex && (this.transferTex.image.data as Float32Array).length >= data.length) updateRecordTexture(this.transferTex, data);
          else {
            this.transferTex?.dispose();
            this.transferTex = recordTexture(data, s.vertices * (t.lmax + 1) ** 2);
          }
          this.transferKey = key;
          this.transferSerial++;
        }
        // The relight pass only when the lighting, albedo (transfer), lmax or mode changed.
        const rkey = `${this.mode}|${this.transferSerial}|${this.lightSerial}|${Array.from(this.lightRotation).join(",")}|${lmax}|${Array.from(h).join(",")}`;
        if (rkey !== this.diffuseKey) {
          this.updateDiffuseRadiance(lmax, h);
          this.diffuseKey = rkey;
        }
        m.uniforms.uRadiance.value = this.diffuseTarget!.texture;
        m.uniforms.uExposureGain.value = gain;
        return m;
      }
      case "glossy": {
        const g = s.glossy!;
        const diffuse = this.kd !== 0 && hasDiffuse(s.transfer, "shadowed") ? s.transfer!.lmax : null;
        const m = this.materialFor(`glossy:${diffuse}`, () => glossyMaterial({ lmax: g.lmax, diffuseLmax: diffuse }));
        // Pass 1 only when the lighting changed: P_kj = M_kj L' on the CPU, then L'_p per vertex.
        const key = `${this.lightSerial}|${Array.from(this.lightRotation).join(",")}|${lmax}|${Array.from(h).join(",")}`;
        if (key !== this.glossyKey) {
          this.updateGlossyRadiance(bandScaled(this.light, lmax, g.n, h, null, new Float32Array(3 * g.n)));
          this.glossyKey = key;
        }
        const lobe = m.uniforms.uLobe.value as Float32Array;
        for (let l = 0; l <= g.lmax; l++) for (let i = l * l; i < (l + 1) ** 2; i++) lobe[i] = g.factors[l];
        m.uniforms.uLpR.value = this.glossyTarget!.textures[0];
        m.uniforms.uLpG.value = this.glossyTarget!.textures[1];
        m.uniforms.uLpB.value = this.glossyTarget!.textures[2];
        m.uniforms.uPositions.value = this.vertexTexture("positions");
        m.uniforms.uNormals.value = this.vertexTexture("normals");
        m.uniforms.uEye.value.copy(this.camera.position);
        m.uniforms.uKs.value = this.ks;
        this.setPixelRay(m.uniforms);
        if (diffuse !== null) {
          const t = s.transfer!;
          if (!this.glossyDiffuseFresh || !this.glossyDiffuseTex) {
            this.glossyDiffuseTex?.dispose();
            this.glossyDiffuseTex = recordTexture(effectiveTransfer(t, "shadowed", this.albedoAttr.array as Float32Array, s.vertices), s.vertices * (t.lmax + 1) ** 2);
            this.glossyDiffuseFresh = true;
          }
          m.uniforms.uTransfer.value = this.glossyDiffuseTex;
          bandScaled(this.light, Math.min(lmax, t.lmax), (t.lmax + 1) ** 2, windowFactors(this.window(), t.lmax), null, m.uniforms.uDiffuseLight.value);
          m.uniforms.uKd.value = this.kd;
        }
        m.uniforms.uExposureGain.value = gain;
        return m;
      }
      case "shrm": {
        const r = s.shrm!;
        const m = this.materialFor("shrm", () => shrmMaterial({ viewLmax: r.viewLmax, rows: r.rows, cols: r.cols, channels: r.channels, frame: r.frame, viewFresnelF0: r.viewFresnelF0 }));
        if (!this.shrmTex) {
          const nq = (r.viewLmax + 1) ** 2;
          const recs = r.rows * r.cols * nq;
          const rgba = new Float32Array(recs * 4);
          for (let k = 0; k < recs; k++) {
            for (let c = 0; c < 3; c++) rgba[4 * k + c] = r.data[k * r.channels + (r.channels === 1 ? 0 : c)];
          }
          this.shrmTex = recordTexture(rgba, recs);
        }
        m.uniforms.uShrm.value = this.shrmTex;
        m.uniforms.uPositions.value = this.vertexTexture("positions");
        m.uniforms.uNormals.value = this.vertexTexture("normals");
        setTransposed(m.uniforms.uLightRotT.value, this.lightRotation);
        m.uniforms.uEye.value.copy(this.camera.position);
        this.setPixelRay(m.uniforms);
        m.uniforms.uExposureGain.value = gain;
        return m;
      }
    }
  }

  /** Update the background's uniforms (and the SH map when stale); false: black, no pass. */
  private prepareBackground(gain: number): boolean {
    if (this.background === "black") return false;
    const u = this.bgMat.uniforms;
    u.uExposureGain.value = gain;
    if (this.background === "env" && this.envTex && !this.probeLoaded) {
      u.uEnv.value = this.envTex;
      u.uEnvSize.value.set(this.scene.light.background!.width, this.scene.light.background!.height);
    } else {
      // "sh" (or "env" without a map of the current light): the SH reconstruction's map.
      const lmax = this.lmax();
      const h = windowFactors(this.window(), lmax);
      const key = `${this.lightSerial}|${lmax}|${Array.from(h).join(",")}`;
      if (key !== this.shBgKey) {
        this.updateShBackground(lmax, h);
        this.shBgKey = key;
      }
      u.uEnv.value = this.shBgTarget!.texture;
      u.uEnvSize.value.set(SH_BG_WIDTH, SH_BG_HEIGHT);
    }
    this.setPixelRay(u);
    setTransposed(u.uLightRotT.value, this.lightRotation);
    return true;
  }

  /** A float render target of DATA_TEX_WIDTH × rows (or w × h) for a data pass. */
  private static dataTarget(width: number, height: number): THREE.WebGLRenderTarget {
    const t = new THREE.WebGLRenderTarget(width, height, {
      type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter,
      depthBuffer: false, stencilBuffer: false, generateMipmaps: false,
    });
    t.texture.colorSpace = THREE.NoColorSpace;
    return t;
  }

  /** Draw `scene` (a full-screen triangle) into `target`, then back to the canvas. */
  private dataPass(scene: THREE.Scene, target: THREE.WebGLRenderTarget): void {
    const prev = this.renderer.getRenderTarget();
    this.renderer.setRenderTarget(target);
    this.renderer.render(scene, this.camera);
    this.renderer.setRenderTarget(prev);
  }

  /**
   * Diffuse relight pass: B_p = Σ_i T̃_p,i L'_i per vertex at the lmax in use into `diffuseTarget`
   * (render/materials.ts `diffuseRelightMaterial`, one shader per lmax).
   */
  private updateDiffuseRadiance(lmax: number, h: ArrayLike<number>): void {
    const t = this.scene.transfer!;
    const V = this.scene.vertices;
    if (!this.diffuseTarget) {
      this.diffuseTarget = Viewer.dataTarget(DATA_TEX_WIDTH, recordRows(V, "diffuse exit radiance"));
      this.diffuseRelightScene = new THREE.Scene();
      this.diffuseRelightMesh = new THREE.Mesh(this.bgMesh.geometry);
      this.diffuseRelightMesh.frustumCulled = false;
      this.diffuseRelightScene.add(this.diffuseRelightMesh);
    }
    let m: THREE.RawShaderMaterial;
    const n = (lmax + 1) ** 2;
    if (this.packed) {
      const pk = this.packed;
      const kind = this.mode as DiffuseKind;
      const first = kind === "unshadowed" ? pk.unshadowed! : pk.shadowed!;
      const count = kind === "interreflected" ? 1 + t.bounces.length : 1;
      const folded = kind === "interreflected" && this.foldedState === "folded";
      const o = folded
        ? { lmax, q: pk.q, layers: 1, first: 0, count: 1, albedo: false, vertices: V }
        : { lmax, q: pk.q, layers: pk.layers, first, count, albedo: !t.albedoBaked, vertices: V };
      m = this.materialFor(`diffuse-relight-packed:${lmax}:${o.layers}:${o.first}:${o.count}:${o.albedo}`, () => diffuseRelightPackedMaterial(o));
      m.uniforms.uTransfer.value = folded ? this.foldedTex : this.packedTex;
      m.uniforms.uAlbedo.value = this.albedoTex;
      packLight(bandScaled(this.light, lmax, n, h, null, new Float32Array(3 * n)), n, { r: m.uniforms.uLr.value, g: m.uniforms.uLg.value, b: m.uniforms.uLb.value });
    } else {
      m = this.materialFor(`diffuse-relight:${lmax}`, () => diffuseRelightMaterial({ lmax, stride: (t.lmax + 1) ** 2, vertices: V }));
      m.uniforms.uTransfer.value = this.transferTex;
      bandScaled(this.light, lmax, n, h, null, m.uniforms.uLight.value);
    }
    this.diffuseRelightMesh!.material = m;
    this.dataPass(this.diffuseRelightScene!, this.diffuseTarget);
  }

  /** The SH background's map: the unrotated light (windowed, truncated at lmax) per texel. */
  private updateShBackground(lmax: number, h: ArrayLike<number>): void {
    if (!this.shBgTarget) {
      this.shBgTarget = Viewer.dataTarget(SH_BG_WIDTH, SH_BG_HEIGHT);
      this.shBgScene = new THREE.Scene();
      this.shBgMesh = new THREE.Mesh(this.bgMesh.geometry);
      this.shBgMesh.frustumCulled = false;
      this.shBgScene.add(this.shBgMesh);
    }
    const m = this.materialFor(`sh-background:${lmax}`, () => shBackgroundMapMaterial(lmax));
    unrotatedScaled(this.light, lmax, h, m.uniforms.uBgLight.value);
    if (!this.shBgDirs) {
      // Texel centres' directions in the env map's convention, in f64 (render/materials.ts).
      const W = SH_BG_WIDTH, H = SH_BG_HEIGHT, d = new Float32Array(3 * W * H);
      for (let y = 0; y < H; y++) {
        const p = ((y + 0.5) / H) * Math.PI;
        for (let x = 0; x < W; x++) {
          const a = (((x + 0.5) * 2) / W - 1) * Math.PI;
          d.set([Math.sin(p) * Math.sin(a), Math.cos(p), -Math.sin(p) * Math.cos(a)], 3 * (y * W + x));
        }
      }
      this.shBgDirs = imageTexture(d, W, H);
    }
    m.uniforms.uDirs.value = this.shBgDirs;
    this.shBgMesh!.material = m;
    this.dataPass(this.shBgScene!, this.shBgTarget);
  }

  private readonly vertexTextures = new Map<string, THREE.DataTexture>();
  /** Per-vertex positions or normals as a record texture (record v = xyz of vertex v). */
  private vertexTexture(which: "positions" | "normals"): THREE.DataTexture {
    let t = this.vertexTextures.get(which);
    if (!t) {
      const src = this.scene[which];
      const V = this.scene.vertices;
      const rgba = new Float32Array(4 * V);
      for (let v = 0; v < V; v++) rgba.set(src.subarray(3 * v, 3 * v + 3), 4 * v);
      t = recordTexture(rgba, V);
      this.vertexTextures.set(which, t);
    }
    return t;
  }

  /** The de-indexed mesh of the glossy and SHRM modes (built on first use). */
  private glossyMesh(): THREE.BufferGeometry {
    if (this.glossyGeometry) return this.glossyGeometry;
    const s = this.scene;
    const corners = 3 * s.triangles;
    const pos = new Float32Array(3 * corners), nrm = new Float32Array(3 * corners);
    const tri = new Float32Array(3 * corners), vert = new Float32Array(corners);
    for (let t = 0; t < s.triangles; t++) {
      for (let k = 0; k < 3; k++) {
        const c = 3 * t + k;
        const v = s.indices[c];
        for (let a = 0; a < 3; a++) {
          pos[3 * c + a] = s.positions[3 * v + a];
          nrm[3 * c + a] = s.normals[3 * v + a];
          tri[3 * c + a] = s.indices[3 * t + a];
        }
        vert[c] = v;
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    g.setAttribute("normal", new THREE.BufferAttribute(nrm, 3));
    g.setAttribute("tri", new THREE.BufferAttribute(tri, 3));
    g.setAttribute("vertex", new THREE.BufferAttribute(vert, 1));
    this.glossyGeometry = g;
    return g;
  }

  /**
   * Glossy pass 1: per cluster on the CPU P_kj = M_kj L' (`light`: [n][3]), uploaded; then one
   * draw into the L'_p target (render/materials.ts `cpcaBlendMaterial`).
   */
  private updateGlossyRadiance(light: Float32Array): void {
    const g = this.scene.glossy!;
    const V = this.scene.vertices;
    if (!this.glossyBlendMat) {
      const aw = packAssignWeights(g, V);
      this.glossyAssignTex = recordTexture(aw.data, aw.records);
      const q = Math.ceil(g.n / 4);
      this.glossyProj = new Float32Array(g.clusters * (1 + g.pca) * g.n * 4);
      this.glossyProjPacked = new Float32Array(g.clusters * (1 + g.pca) * q * 3 * 4);
      this.glossyProjTex = recordTexture(this.glossyProjPacked, g.clusters * (1 + g.pca) * q * 3);
      const rows = recordRows(V * q, "glossy transferred radiance");
      this.glossyTarget = new THREE.WebGLRenderTarget(DATA_TEX_WIDTH, rows, {
        type: THREE.FloatType, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter,
        depthBuffer: false, stencilBuffer: false, generateMipmaps: false, count: 3,
      });
      for (const t of this.glossyTarget.textures) t.colorSpace = THREE.NoColorSpace;
      this.glossyBlendMat = cpcaBlendMaterial({ n: g.n, pca: g.pca, channels: g.channels, vertices: V });
      this.glossyBlendMat.uniforms.uAW.value = this.glossyAssignTex;
      this.glossyBlendMat.uniforms.uProj.value = this.glossyProjTex;
      this.glossyBlendScene = new THREE.Scene();
      const tri = new THREE.Mesh(this.bgMesh.geometry, this.glossyBlendMat);
      tri.frustumCulled = false;
      this.glossyBlendScene.add(tri);
    }
    const tp = performance.now();
    cpcaProject(g, light, this.glossyProj!);
    packProjections(g, this.glossyProj!, this.glossyProjPacked!);
    this.cpcaProjectMs = performance.now() - tp;
    updateRecordTexture(this.glossyProjTex!, this.glossyProjPacked!);
    const prev = this.renderer.getRenderTarget();
    this.renderer.setRenderTarget(this.glossyTarget);
    this.renderer.render(this.glossyBlendScene!, this.camera);
    this.renderer.setRenderTarget(prev);
  }

  /** The uniforms of the pixel-centre primary ray (render/glsl.ts PIXEL_RAY_GLSL). */
  private setPixelRay(u: Record<string, THREE.IUniform>): void {
    const size = new THREE.Vector2();
    this.renderer.getDrawingBufferSize(size);
    u.uViewport.value.copy(size);
    this.camera.updateMatrixWorld();
    const e = this.camera.matrixWorld.elements; // column-major: columns x (u), y (v), z (w)
    u.uCamU.value.set(e[0], e[1], e[2]).normalize();
    u.uCamV.value.set(e[4], e[5], e[6]).normalize();
    u.uCamW.value.set(e[8], e[9], e[10]).normalize();
    u.uTanHalf.value = Math.tan((this.camera.fov * Math.PI) / 360);
    u.uAspect.value = size.x / size.y;
  }

  private updateClipPlanes(): void {
    const b = this.scene.bounds;
    const c = new THREE.Vector3((b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2);
    const r = 0.5 * Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]) || 1;
    const d = this.camera.position.distanceTo(c);
    this.camera.near = Math.max(d - r, r * 1e-3) * 0.9;
    this.camera.far = (d + r) * 1.1;
    this.camera.updateProjectionMatrix();
  }

  /** Draw one frame now; return its CPU+GPU time in ms (until gl.finish returns). */
  render(): number {
    const t0 = performance.now();
    this.dirty = false;
    try {
      this.light.rotate(this.lightRotation);
      const gain = Math.pow(2, this.exposure());
      const m = this.prepareMesh(gain);
      this.mesh.visible = m !== null;
      if (m) this.mesh.material = m;
      this.mesh.geometry = this.mode === "glossy" || this.mode === "shrm" ? this.glossyMesh() : this.geometry;
      this.bgMesh.visible = this.prepareBackground(gain);
      this.updateClipPlanes();
      this.renderer.render(this.glScene, this.camera);
      // Wait for the GPU: gl.finish, plus a 1-pixel read-back (a round trip every implementation
      // must complete; Chrome's finish alone may return before the GPU process has drawn).
      const gl = this.renderer.getContext();
      gl.finish();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.syncPixel);
    } catch (e) {
      this.error = (e as Error).message;
      console.error(e);
    }
    const ms = performance.now() - t0;
    this.frameTimes.push(ms);
    this.onFrame?.();
    return ms;
  }

  /** Compile every available mode's shaders (so a first switch does not stall). */
  warmUp(): void {
    const keep = this.mode;
    for (const m of MODES) {
      if (!this.modeAvailable(m)) continue;
      this.mode = m;
      const mat = this.prepareMesh(1);
      if (mat) this.mesh.material = mat;
      this.mesh.geometry = m === "glossy" || m === "shrm" ? this.glossyMesh() : this.geometry;
      this.renderer.compile(this.glScene, this.camera);
    }
    this.mode = keep;
  }

  windowDescription(): string {
    return windowToString(this.window());
  }

  state(): Record<string, unknown> {
    const s = this.scene;
    const gl = this.renderer.getContext();
    return {
      mode: this.mode,
      lmax: this.lmax(),
      lmaxChoice: this.lmaxChoice,
      maxLmax: this.maxLmax(),
      window: this.windowName,
      windowResolved: this.windowDescription(),
      exposure: this.exposure(),
      exposureAuto: this.exposureChoice === null,
      albedo: this.albedoChoice ?? (s.albedo ? "mesh" : [1, 1, 1]),
      background: this.background,
      lightRotation: Array.from(this.lightRotation),
      lightSource: this.lightSource,
      probeLoaded: this.probeLoaded,
      camera: this.cameraState(),
      size: [gl.drawingBufferWidth, gl.drawingBufferHeight],
      vertices: s.vertices,
      triangles: s.triangles,
      coefficients: (this.lmax() + 1) ** 2,
      lightLmax: this.light.lmax,
      transferLmax: s.transfer?.lmax ?? null,
      glossy: s.glossy ? { lmax: s.glossy.lmax, clusters: s.glossy.clusters, pca: s.glossy.pca, phong: s.glossy.phong } : null,
      shrm: s.shrm ? { brdf: s.shrm.brdf, frame: s.shrm.frame, lmax: s.shrm.lmax, viewLmax: s.shrm.viewLmax } : null,
      modes: MODES.filter((m) => this.modeAvailable(m)),
      frameMs: this.frameTimes.mean,
      transferBuildMs: this.transferBuildMs,
      cpcaProjectMs: this.cpcaProjectMs,
      lastFrameMs: this.frameTimes.last,
      error: this.error,
    };
  }
}

/** The SH background map's size (lat-long texels): fine enough to show the ringing. */
const SH_BG_WIDTH = 512, SH_BG_HEIGHT = 256;

/** `out[3i + c] = h_l L_i,c` of the *unrotated* light for l ≤ lmax ((lmax+1)² coefficients). */
function unrotatedScaled(light: RotatedLight, lmax: number, h: ArrayLike<number>, out: Float32Array): void {
  out.fill(0);
  const top = Math.min(lmax, light.lmax);
  for (let l = 0; l <= top; l++) {
    for (let i = l * l; i < (l + 1) * (l + 1); i++) for (let c = 0; c < 3; c++) out[3 * i + c] = h[l] * light.base[3 * i + c];
  }
}

/** Set a THREE.Matrix3 to Rᵀ of a row-major 3×3 R. */
function setTransposed(m: THREE.Matrix3, r: ArrayLike<number>): void {
  // Matrix3.set takes row-major arguments: row i of Rᵀ is column i of R.
  m.set(r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]);
}
