/**
 * Entry point of the viewer page (index.html): loads scene.json + scene.bin (relative URLs),
 * builds the Viewer and the panel, wires the light drag, the probe drop and the test hooks
 * `window.shlight` (docs/viewer.md). Query parameters: `?mode=…&w=…&h=…` (fixed canvas size).
 */
import * as THREE from "three";
import { loadScene, type SceneCamera } from "./scene";
import { Viewer, MODES, type Mode } from "./viewer";
import { Panel } from "./ui/panel";
import { parseRotationSpec } from "./sh/spec";
import { matrixFromYawPitchRoll } from "./sh/spec";
import { ProbeClient } from "./probeClient";

interface ShlightHooks {
  ready: Promise<void>;
  setSize(w: number, h: number): void;
  setMode(m: string): void;
  setCamera(c: SceneCamera): void;
  setLightRotation(spec: string): void;
  setLmax(l: number): void;
  setWindow(name: string): void;
  setExposure(stops: number | null): void;
  setAlbedo(rgb: number[]): void;
  setBackground(b: string): void;
  render(): number;
  lightCoefficients(): { lmax: number; coeffs: number[][] };
  loadProbe(file: File): Promise<void>;
  state(): object;
}

declare global {
  interface Window {
    shlight: ShlightHooks;
  }
}

function queryNumber(q: URLSearchParams, k: string): number | undefined {
  const s = q.get(k);
  if (s === null) return undefined;
  const v = Number(s);
  return Number.isFinite(v) && v >= 1 ? Math.round(v) : undefined;
}

let resolveReady: () => void = () => {};
let rejectReady: (e: Error) => void = () => {};
const ready = new Promise<void>((res, rej) => {
  resolveReady = res;
  rejectReady = rej;
});
// Hooks exist from the first moment; until the scene is loaded they throw a clear error.
let viewer: Viewer | null = null;
let panel: Panel | null = null;
let probe: ProbeClient | null = null;
const need = (): Viewer => {
  if (!viewer) throw new Error("the scene is not loaded yet (await window.shlight.ready)");
  return viewer;
};
/** Run a hook's action; errors are shown in the banner and re-thrown to the caller. */
function hook<T>(f: (v: Viewer) => T): T {
  const v = need();
  try {
    const r = f(v);
    panel?.sync();
    return r;
  } catch (e) {
    panel?.showError((e as Error).message);
    throw e;
  }
}

/** The slider angles (degrees) of the current light rotation; drag updates them. */
const angles = { yaw: 0, pitch: 0, roll: 0 };

function setAngles(v: Viewer, yaw: number, pitch: number, roll: number): void {
  angles.yaw = yaw;
  angles.pitch = pitch;
  angles.roll = roll;
  v.setLightRotation(matrixFromYawPitchRoll(yaw, pitch, roll));
  panel?.setAngles(yaw, pitch, roll);
  panel?.sync();
}

/** Yaw/pitch/roll (degrees) of R = Ry(yaw)·Rx(pitch)·Rz(roll) (three.js Euler order YXZ). */
function anglesOf(r: ArrayLike<number>): [number, number, number] {
  const m = new THREE.Matrix4().set(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1);
  const e = new THREE.Euler().setFromRotationMatrix(m, "YXZ");
  const deg = 180 / Math.PI;
  return [e.y * deg, e.x * deg, e.z * deg];
}

window.shlight = {
  ready,
  setSize: (w, h) => hook((v) => v.setSize(w, h)),
  setMode: (m) => hook((v) => {
    v.setMode(m);
    updateNote(v);
  }),
  setCamera: (c) => hook((v) => v.setCamera(c)),
  setLightRotation: (spec) => hook((v) => {
    const r = parseRotationSpec(spec);
    v.setLightRotation(r);
    const [y, p, ro] = anglesOf(r);
    angles.yaw = y;
    angles.pitch = p;
    angles.roll = ro;
    panel?.setAngles(y, p, ro);
  }),
  setLmax: (l) => hook((v) => v.setLmax(l)),
  setWindow: (name) => hook((v) => v.setWindow(name)),
  setExposure: (stops) => hook((v) => v.setExposure(stops)),
  setAlbedo: (rgb) => hook((v) => v.setAlbedo(rgb)),
  setBackground: (b) => hook((v) => v.setBackground(b)),
  render: () => hook((v) => v.render()),
  lightCoefficients: () => {
    const v = need();
    const L = v.light;
    const n = (L.lmax + 1) ** 2;
    const coeffs: number[][] = [];
    for (let i = 0; i < n; i++) coeffs.push([L.base[3 * i], L.base[3 * i + 1], L.base[3 * i + 2]]);
    return { lmax: L.lmax, coeffs };
  },
  loadProbe: (file) => loadProbe(file),
  state: () => {
    const v = need();
    return { ...v.state(), error: panel?.error || v.error, note: noteText(v) };
  },
};

function noteText(v: Viewer): string {
  if (v.probeLoaded && v.scene.shrm && v.mode === "shrm") {
    return `The SH reflection map was built in Rust from the scene's light (${v.scene.sources.light || "original light"}); ` +
      `it still shows that light, not the dropped probe ${v.lightSource} (rotation still applies).`;
  }
  if (v.probeLoaded && v.background === "env" && v.scene.light.background) {
    return "The env background shows the SH reconstruction of the dropped probe (the scene's map belongs to the original light).";
  }
  return "";
}

function updateNote(v: Viewer): void {
  panel?.showNote(noteText(v));
}

async function loadProbe(file: File): Promise<void> {
  const v = need();
  if (!probe) probe = new ProbeClient("worker.js");
  try {
    const r = await probe.project(file, v.light.lmax);
    v.setLight(r.coeffs, r.lmax, file.name);
    panel?.showError("");
    panel?.sync();
    updateNote(v);
    v.render();
  } catch (e) {
    const m = (e as Error).message;
    const msg = m.startsWith(file.name) ? m : `${file.name}: ${m}`;
    panel?.showError(msg);
    throw new Error(msg);
  }
}

/** Right button or shift+drag turns the light (yaw about world up, pitch about world x). */
function wireLightDrag(v: Viewer, area: HTMLElement): void {
  let drag: { x: number; y: number; id: number } | null = null;
  area.addEventListener("contextmenu", (e) => e.preventDefault());
  area.addEventListener("pointerdown", (e) => {
    if (!(e.button === 2 || (e.button === 0 && e.shiftKey))) return;
    e.stopImmediatePropagation();
    e.preventDefault();
    drag = { x: e.clientX, y: e.clientY, id: e.pointerId };
    area.setPointerCapture(e.pointerId);
  }, { capture: true });
  area.addEventListener("pointermove", (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    e.stopImmediatePropagation();
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    const wrap = (a: number) => ((((a + 180) % 360) + 360) % 360) - 180;
    setAngles(v, wrap(angles.yaw + 0.5 * dx), Math.max(-180, Math.min(180, angles.pitch + 0.5 * dy)), angles.roll);
  }, { capture: true });
  const end = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    e.stopImmediatePropagation();
    drag = null;
    try {
      area.releasePointerCapture(e.pointerId);
    } catch {
      /* already released */
    }
  };
  area.addEventListener("pointerup", end, { capture: true });
  area.addEventListener("pointercancel", end, { capture: true });
}

function wireDrop(): void {
  const body = document.body;
  body.addEventListener("dragover", (e) => {
    e.preventDefault();
    body.classList.add("dragging");
  });
  body.addEventListener("dragleave", () => body.classList.remove("dragging"));
  body.addEventListener("drop", (e) => {
    e.preventDefault();
    body.classList.remove("dragging");
    const f = e.dataTransfer?.files?.[0];
    if (f) loadProbe(f).catch(() => {});
  });
}

async function start(): Promise<void> {
  const q = new URLSearchParams(location.search);
  const w = queryNumber(q, "w");
  const h = queryNumber(q, "h");
  const modeQ = q.get("mode");
  const area = document.getElementById("view") as HTMLElement;
  const side = document.getElementById("panel") as HTMLElement;
  const status = document.getElementById("status");
  if (w && h) document.body.classList.add("fixed-size");
  try {
    const scene = await loadScene();
    if (modeQ && !(MODES as readonly string[]).includes(modeQ)) throw new Error(`?mode=${modeQ}: unknown mode (use ${MODES.join(", ")})`);
    const initial = modeQ || (scene.initialMode && (MODES as readonly string[]).includes(scene.initialMode) ? scene.initialMode : null);
    const v = new Viewer(area, scene, { mode: (initial as Mode) || undefined, width: w, height: h });
    viewer = v;
    document.title = `shlight — ${scene.title}`;
    panel = new Panel(side, v, {
      onLightAngles: (y, p, r) => setAngles(v, y, p, r),
      onResetLight: () => setAngles(v, 0, 0, 0),
      onFile: (f) => {
        loadProbe(f).catch(() => {});
      },
    });
    if (modeQ && v.mode !== modeQ) panel.showError(`?mode=${modeQ}: ${v.modeUnavailableReason(modeQ as Mode)}; showing ${v.mode}`);
    v.onFrame = () => {
      panel?.updateReadouts();
      updateNote(v);
    };
    wireLightDrag(v, area);
    wireDrop();
    if (!(w && h)) {
      new ResizeObserver(() => v.setSize(Math.max(1, area.clientWidth), Math.max(1, area.clientHeight))).observe(area);
    }
    status?.remove();
    v.warmUp();
    v.render();
    panel.sync();
    resolveReady();
  } catch (e) {
    const msg = (e as Error).message;
    if (status) {
      status.textContent = `Error: ${msg}`;
      status.classList.add("banner");
    }
    rejectReady(new Error(msg));
    console.error(e);
  }
}

start();
