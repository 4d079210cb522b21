/**
 * The page's side of the probe-projection Web Worker (viewer/src/worker.ts, bundled as
 * dist/worker.js, loaded by a relative URL). Protocol (defined in worker.ts):
 *   page → worker  { type: 'project', name, bytes: ArrayBuffer (transferred), lmax, id }
 *   worker → page  { type: 'progress', name, fraction, id }
 *                  { type: 'result', name, lmax, layout, width, height, coeffs: Float64Array
 *                    [(lmax+1)²][3], ms, id }
 *                  { type: 'error', name, message, id }
 */
import type { WorkerReply } from "./worker";

export interface ProjectedProbe {
  lmax: number;
  /** [(lmax+1)²][3] RGB radiance, index l(l+1)+m. */
  coeffs: Float64Array;
  layout: string;
  width: number;
  height: number;
  /** The worker's decode + projection time. */
  ms: number;
}

/** A request with no reply (result, error or progress) for this long fails and restarts the worker. */
export const WORKER_SILENCE_MS = 20000;

export class ProbeClient {
  private worker: Worker | null = null;
  private watchdog: ReturnType<typeof setTimeout> | null = null;
  private nextId = 1;
  private readonly pending = new Map<number, { resolve: (p: ProjectedProbe) => void; reject: (e: Error) => void; progress?: (f: number) => void }>();

  constructor(private readonly url: string) {}

  private ensure(): Worker {
    if (this.worker) return this.worker;
    const w = new Worker(this.url);
    w.onmessage = (e: MessageEvent<WorkerReply>) => {
      this.arm();
      const r = e.data;
      const id = r.id ?? -1;
      const p = this.pending.get(id);
      if (!p) return;
      if (r.type === "progress") {
        p.progress?.(r.fraction);
        return;
      }
      this.pending.delete(id);
      if (!this.pending.size) this.disarm();
      if (r.type === "result") p.resolve({ lmax: r.lmax, coeffs: r.coeffs, layout: r.layout, width: r.width, height: r.height, ms: r.ms });
      else p.reject(new Error(r.message));
    };
    w.onerror = (e: ErrorEvent) => {
      this.fail(new Error(`the probe worker (${this.url}) failed: ${e.message || "could not be loaded"}`));
    };
    this.worker = w;
    return w;
  }

  /** Reject every pending request and drop the worker (a fresh one serves the next request). */
  private fail(err: Error): void {
    this.disarm();
    for (const p of this.pending.values()) p.reject(err);
    this.pending.clear();
    this.worker?.terminate();
    this.worker = null;
  }

  /** (Re)start the silence watchdog. */
  private arm(): void {
    this.disarm();
    this.watchdog = setTimeout(() => {
      this.fail(new Error(`the probe worker gave no answer in ${WORKER_SILENCE_MS / 1000} s (the file may be malformed); it was restarted`));
    }, WORKER_SILENCE_MS);
  }

  private disarm(): void {
    if (this.watchdog !== null) clearTimeout(this.watchdog);
    this.watchdog = null;
  }

  /** Decode and project one probe file to SH at `lmax` in the worker. */
  async project(file: File, lmax: number, progress?: (fraction: number) => void): Promise<ProjectedProbe> {
    const bytes = await file.arrayBuffer();
    const w = this.ensure();
    const id = this.nextId++;
    return new Promise<ProjectedProbe>((resolve, reject) => {
      this.pending.set(id, { resolve, reject, progress });
      this.arm();
      w.postMessage({ type: "project", name: file.name, bytes, lmax, id }, [bytes]);
    });
  }
}
