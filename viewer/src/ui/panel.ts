/**
 * The side panel: every control of the viewer, the legend of the current mode, readouts and a
 * visible error banner. Plain DOM, no framework.
 */
import { MODES, BACKGROUNDS, type Viewer } from "../viewer";
import { MODE_LABELS, MODE_LEGENDS } from "./legend";
import { WINDOW_FAMILIES } from "../sh/window";

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text = ""): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function row(label: string, ...children: HTMLElement[]): HTMLDivElement {
  const r = el("div", { class: "row" });
  r.appendChild(el("label", {}, label));
  for (const c of children) r.appendChild(c);
  return r;
}

export interface PanelHooks {
  /** Yaw/pitch/roll sliders changed (degrees). */
  onLightAngles(yaw: number, pitch: number, roll: number): void;
  onResetLight(): void;
  onFile(f: File): void;
}

export class Panel {
  private readonly banner: HTMLDivElement;
  private readonly note: HTMLDivElement;
  private readonly legend: HTMLParagraphElement;
  private readonly readouts: HTMLPreElement;
  private readonly modeSel: HTMLSelectElement;
  private readonly lmax: HTMLInputElement;
  private readonly lmaxAuto: HTMLInputElement;
  private readonly lmaxOut: HTMLSpanElement;
  private readonly windowSel: HTMLSelectElement;
  private readonly windowText: HTMLInputElement;
  private readonly exposure: HTMLInputElement;
  private readonly exposureAuto: HTMLInputElement;
  private readonly exposureOut: HTMLSpanElement;
  private readonly bgSel: HTMLSelectElement;
  private readonly albedo: HTMLInputElement;
  private readonly albedoMesh: HTMLInputElement;
  readonly yaw: HTMLInputElement;
  readonly pitch: HTMLInputElement;
  readonly roll: HTMLInputElement;
  private readonly angleOut: HTMLSpanElement;
  private readonly glossyRow: HTMLDivElement;
  private errorText = "";

  constructor(root: HTMLElement, private readonly v: Viewer, hooks: PanelHooks) {
    root.innerHTML = "";
    root.appendChild(el("h1", {}, "shlight viewer"));
    root.appendChild(el("div", { class: "title" }, v.scene.title));
    this.banner = el("div", { class: "banner", role: "alert", id: "error-banner" });
    this.banner.hidden = true;
    root.appendChild(this.banner);
    this.note = el("div", { class: "note", id: "note" });
    this.note.hidden = true;
    root.appendChild(this.note);

    // Mode
    this.modeSel = el("select", { id: "mode" });
    for (const m of MODES) {
      const o = el("option", { value: m }, MODE_LABELS[m]);
      if (!v.modeAvailable(m)) {
        o.disabled = true;
        o.textContent += ` — ${v.modeUnavailableReason(m)}`;
      }
      this.modeSel.appendChild(o);
    }
    this.modeSel.onchange = () => this.guard(() => v.setMode(this.modeSel.value));
    root.appendChild(row("mode", this.modeSel));
    this.legend = el("p", { class: "legend", id: "legend" });
    root.appendChild(this.legend);

    // lmax
    this.lmax = el("input", { type: "range", min: "0", max: "8", step: "1", id: "lmax" });
    this.lmaxOut = el("span", { class: "out" });
    this.lmaxAuto = el("input", { type: "checkbox", id: "lmax-auto", title: "the mode's default: 2 for irradiance, the transfer's lmax for PRT" });
    this.lmax.oninput = () => this.guard(() => v.setLmax(Number(this.lmax.value)));
    this.lmaxAuto.onchange = () => this.guard(() => v.setLmax(this.lmaxAuto.checked ? null : v.lmax()));
    root.appendChild(row("lmax", this.lmax, this.lmaxOut, el("span", { class: "small" }, "auto"), this.lmaxAuto));

    // Window
    this.windowSel = el("select", { id: "window" });
    for (const w of ["none", ...WINDOW_FAMILIES, "dering"]) this.windowSel.appendChild(el("option", { value: w }, w === "dering" ? "dering (least smoothing ≥ 0)" : w));
    this.windowSel.appendChild(el("option", { value: "custom" }, "custom…"));
    this.windowText = el("input", { type: "text", id: "window-spec", placeholder: "e.g. hanning:w=6", size: "14" });
    this.windowSel.onchange = () => {
      if (this.windowSel.value === "custom") {
        this.windowText.focus();
        return;
      }
      this.guard(() => v.setWindow(this.windowSel.value));
    };
    this.windowText.onchange = () => this.guard(() => v.setWindow(this.windowText.value));
    root.appendChild(row("window", this.windowSel, this.windowText));

    // Exposure
    this.exposure = el("input", { type: "range", min: "-12", max: "12", step: "0.1", id: "exposure" });
    this.exposureOut = el("span", { class: "out" });
    this.exposureAuto = el("input", { type: "checkbox", id: "exposure-auto", title: "log2(0.4 / mean luminance) of the light, as shlight render" });
    this.exposure.oninput = () => this.guard(() => v.setExposure(Number(this.exposure.value)));
    this.exposureAuto.onchange = () => this.guard(() => v.setExposure(this.exposureAuto.checked ? null : v.exposure()));
    root.appendChild(row("exposure", this.exposure, this.exposureOut, el("span", { class: "small" }, "auto"), this.exposureAuto));

    // Albedo
    this.albedo = el("input", { type: "color", id: "albedo", value: "#ffffff" });
    this.albedoMesh = el("input", { type: "checkbox", id: "albedo-mesh" });
    this.albedo.oninput = () => this.guard(() => v.setAlbedo(hexToLinear(this.albedo.value)));
    this.albedoMesh.onchange = () => this.guard(() => v.setAlbedo(this.albedoMesh.checked ? null : hexToLinear(this.albedo.value)));
    root.appendChild(row("albedo", this.albedo, el("span", { class: "small" }, v.scene.albedo ? "mesh colours" : "default (1)"), this.albedoMesh));

    // Background
    this.bgSel = el("select", { id: "background" });
    for (const b of BACKGROUNDS) {
      const o = el("option", { value: b }, b === "env" ? "env (the map)" : b === "sh" ? "sh (reconstruction)" : "black");
      if (b === "env" && !v.scene.light.background) o.textContent += " — no map in the scene";
      this.bgSel.appendChild(o);
    }
    this.bgSel.onchange = () => this.guard(() => v.setBackground(this.bgSel.value));
    root.appendChild(row("background", this.bgSel));

    // Light rotation
    root.appendChild(el("h2", {}, "light rotation"));
    root.appendChild(el("p", { class: "small" }, "Drag with the right mouse button (or shift+drag) to turn the environment; R = Ry(yaw)·Rx(pitch)·Rz(roll), a light at d moves to R d."));
    const angle = (id: string) => el("input", { type: "range", min: "-180", max: "180", step: "1", value: "0", id });
    this.yaw = angle("yaw");
    this.pitch = angle("pitch");
    this.roll = angle("roll");
    this.angleOut = el("span", { class: "out" });
    const onAngles = () => hooks.onLightAngles(Number(this.yaw.value), Number(this.pitch.value), Number(this.roll.value));
    for (const s of [this.yaw, this.pitch, this.roll]) s.oninput = onAngles;
    root.appendChild(row("yaw", this.yaw));
    root.appendChild(row("pitch", this.pitch));
    root.appendChild(row("roll", this.roll));
    const reset = el("button", { type: "button", id: "reset-light" }, "reset");
    reset.onclick = () => hooks.onResetLight();
    root.appendChild(row("", reset));
    this.angleOut.className = "small";
    this.angleOut.style.display = "block";
    root.appendChild(this.angleOut);

    // Glossy weights
    const ks = el("input", { type: "range", min: "0", max: "1", step: "0.05", value: String(v.ks), id: "ks" });
    const kd = el("input", { type: "range", min: "0", max: "1", step: "0.05", value: String(v.kd), id: "kd" });
    ks.oninput = () => this.guard(() => { v.ks = Number(ks.value); v.invalidate(); });
    kd.oninput = () => this.guard(() => { v.kd = Number(kd.value); v.invalidate(); });
    this.glossyRow = el("div", { class: "group" });
    this.glossyRow.appendChild(row("glossy ks", ks));
    if (v.scene.transfer?.shadowed) this.glossyRow.appendChild(row("diffuse kd", kd));
    root.appendChild(this.glossyRow);

    // Probe
    root.appendChild(el("h2", {}, "light probe"));
    const file = el("input", { type: "file", accept: ".hdr,.exr,.pfm", id: "probe-file" });
    file.onchange = () => {
      if (file.files && file.files[0]) hooks.onFile(file.files[0]);
      file.value = "";
    };
    root.appendChild(el("p", { class: "small" }, "Drop an .hdr, .exr or .pfm probe on the page (or pick one) to relight: it is projected to SH in a Web Worker."));
    root.appendChild(file);

    root.appendChild(el("h2", {}, "readouts"));
    this.readouts = el("pre", { class: "readouts", id: "readouts" });
    root.appendChild(this.readouts);
    this.sync();
  }

  /** Run a control's action; show its error in the banner. */
  guard(f: () => void): void {
    try {
      f();
      this.sync();
    } catch (e) {
      this.showError((e as Error).message);
    }
  }

  showError(text: string): void {
    this.errorText = text;
    this.banner.textContent = text ? `Error: ${text}` : "";
    this.banner.hidden = !text;
    const dismiss = el("button", { type: "button", class: "dismiss" }, "×");
    dismiss.onclick = () => this.showError("");
    if (text) this.banner.appendChild(dismiss);
  }

  get error(): string {
    return this.errorText;
  }

  showNote(text: string): void {
    this.note.textContent = text;
    this.note.hidden = !text;
  }

  /** Bring every control in line with the viewer's state. */
  sync(): void {
    const v = this.v;
    this.modeSel.value = v.mode;
    this.legend.textContent = MODE_LEGENDS[v.mode];
    this.lmax.max = String(v.maxLmax());
    this.lmax.value = String(v.lmax());
    this.lmaxAuto.checked = v.lmaxChoice === null;
    this.lmaxOut.textContent = String(v.lmax());
    this.lmax.disabled = v.mode === "shrm";
    const wn = v.windowName.toLowerCase();
    if ((["none", ...WINDOW_FAMILIES, "dering"] as string[]).includes(wn)) this.windowSel.value = wn;
    else {
      this.windowSel.value = "custom";
      this.windowText.value = v.windowName;
    }
    this.exposure.value = String(v.exposure());
    this.exposureAuto.checked = v.exposureChoice === null;
    this.exposureOut.textContent = `${v.exposure().toFixed(2)} stops`;
    this.albedoMesh.checked = v.albedoChoice === null;
    if (v.albedoChoice) this.albedo.value = linearToHex(v.albedoChoice);
    this.bgSel.value = v.background;
    this.glossyRow.hidden = v.mode !== "glossy";
    this.updateReadouts();
  }

  updateReadouts(): void {
    const v = this.v;
    const s = v.scene;
    const lines = [
      `vertices      ${s.vertices}`,
      `triangles     ${s.triangles}`,
      `lmax          ${v.lmax()}  (${(v.lmax() + 1) ** 2} coefficients × RGB)`,
      `window        ${v.windowDescription()}`,
      `light         ${v.lightSource} (lmax ${v.light.lmax})`,
      `transfer lmax ${s.transfer ? `${s.transfer.lmax} (${s.transfer.channels === 1 ? "grey" : "RGB"}${s.transfer.albedoBaked ? ", albedo baked" : ""}${s.transfer.bounces.length ? `, ${s.transfer.bounces.length} bounces` : ""})` : "none"}`,
      `glossy        ${s.glossy ? `lmax ${s.glossy.lmax}, ${s.glossy.clusters} clusters, pca ${s.glossy.pca}, Phong ${s.glossy.phong}` : "none"}`,
      `shrm          ${s.shrm ? `${s.shrm.brdf}, ${s.shrm.frame} frame, P_L ${s.shrm.lmax}, P_B ${s.shrm.viewLmax}, ${s.shrm.rows}×${s.shrm.cols}` : "none"}`,
      `frame         ${v.frameTimes.mean.toFixed(2)} ms (mean of the last frames, CPU+GPU to gl.finish)`,
      ...(v.mode === "glossy" ? [`CPCA P = M·L   ${v.cpcaProjectMs.toFixed(2)} ms on the CPU (per lighting change)`] : []),
      ...(["unshadowed", "shadowed", "interreflected"].includes(v.mode) ? [`transfer·ρ     ${v.transferBuildMs.toFixed(2)} ms on the CPU (per albedo/mode change)`] : []),
    ];
    const r = v.lightRotation;
    this.angleOut.textContent = `R = [${Array.from(r).map((x) => x.toFixed(2)).join(" ")}]`;
    this.readouts.textContent = lines.join("\n");
    if (v.error && v.error !== this.errorText) this.showError(v.error);
  }

  setAngles(yaw: number, pitch: number, roll: number): void {
    this.yaw.value = String(Math.round(yaw));
    this.pitch.value = String(Math.round(pitch));
    this.roll.value = String(Math.round(roll));
  }
}

/** `#rrggbb` (sRGB-encoded, as the colour picker shows it) → linear RGB. */
function hexToLinear(hex: string): number[] {
  const v = [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16) / 255);
  return v.map((e) => (e <= 0.04045 ? e / 12.92 : Math.pow((e + 0.055) / 1.055, 2.4)));
}

function linearToHex(rgb: number[]): string {
  return (
    "#" +
    rgb
      .map((x) => {
        const v = Math.min(1, Math.max(0, x));
        const e = v <= 0.0031308 ? v * 12.92 : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
        return Math.round(e * 255).toString(16).padStart(2, "0");
      })
      .join("")
  );
}
