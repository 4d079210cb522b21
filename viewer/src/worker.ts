/**
 * The probe-projection Web Worker (bundled to dist/worker.js).
 *
 * ## Protocol
 * Page → worker (transfer the ArrayBuffers):
 *   { type: 'project', name: string, bytes: ArrayBuffer, lmax: number, layout?: string, id?: number }
 *       one image file (.hdr, .exr, .pfm); `layout` (optional) as the CLI's --layout
 *       (angular, mirrorball, vcross, hcross, latlong, and their aliases); without it the layout is
 *       detected from the aspect ratio exactly as the CLI does (1:1 angular — a mirror ball must be
 *       named —, 3:4 vcross, 4:3 hcross, 2:1 latlong).
 *   { type: 'project-faces', names: string[6], buffers: ArrayBuffer[6], lmax: number, id?: number }
 *       six cube faces in OpenGL order +X −X +Y −Y +Z −Z; `name` in the replies is names.join(',').
 * Worker → page (each reply carries the request's `id` when it had one):
 *   { type: 'progress', name, fraction: number }              // 0 … 1, for big files (> 256k texels)
 *   { type: 'result', name, lmax, layout: string, width, height,
 *     coeffs: Float64Array /* [(lmax+1)²][3] row-major RGB radiance, index l(l+1)+m *\/, ms: number }
 *       (coeffs' buffer is transferred; width/height: the image's, one face's for faces; ms: the
 *       worker's decode + projection time). Equal to `shlight project FILE --lmax L` to ~1e-7.
 *   { type: 'error', name, message: string }
 *       message names the file and the problem like the CLI's, e.g.
 *       "grace.hdr: truncated or corrupt: scanline 12 of 512: needs 4 more bytes, 0 left",
 *       "ball.pfm: 1 texel is NaN or infinite (the first at x=3, y=1); …".
 * Every failure, including malformed messages, becomes an 'error' reply: nothing is thrown out
 * of the worker.
 */
import { loadFacesMap, loadProbeMap, projectProbe } from './probe/load.js';
import { totalRows, type EnvMap } from './probe/envmap.js';

export interface ProjectRequest {
  type: 'project';
  name: string;
  bytes: ArrayBuffer;
  lmax: number;
  layout?: string;
  id?: number;
}
export interface ProjectFacesRequest {
  type: 'project-faces';
  names: string[];
  buffers: ArrayBuffer[];
  lmax: number;
  id?: number;
}
export type WorkerRequest = ProjectRequest | ProjectFacesRequest;

export type WorkerReply =
  | { type: 'progress'; name: string; fraction: number; id?: number }
  | {
      type: 'result';
      name: string;
      lmax: number;
      layout: string;
      width: number;
      height: number;
      coeffs: Float64Array;
      ms: number;
      id?: number;
    }
  | { type: 'error'; name: string; message: string; id?: number };

/** Texels above which progress is reported. */
const PROGRESS_MIN_TEXELS = 1 << 18;

/**
 * Handle one request; `post(reply, transfer)` sends a reply. Pure apart from `post`, so tests
 * run it in node without a Worker. Never throws.
 */
export function handleRequest(msg: unknown, post: (reply: WorkerReply, transfer?: Transferable[]) => void): void {
  /** What a message may hold; every field is checked before use. */
  const m = (typeof msg === 'object' && msg !== null ? msg : {}) as {
    type?: unknown; name?: unknown; names?: unknown; bytes?: unknown; buffers?: unknown; lmax?: unknown; layout?: unknown; id?: unknown;
  };
  const id = typeof m.id === 'number' ? { id: m.id } : {};
  const name =
    m.type === 'project-faces' && Array.isArray(m.names) ? m.names.join(',') : typeof m.name === 'string' ? m.name : '(unnamed)';
  try {
    const t0 = performance.now();
    const lmax = m.lmax;
    if (typeof lmax !== 'number' || !Number.isInteger(lmax) || lmax < 0 || lmax > 64) {
      throw new Error(`${name}: lmax must be an integer in 0..=64, got ${String(lmax)}`);
    }
    let map: EnvMap;
    if (m.type === 'project') {
      if (!(m.bytes instanceof ArrayBuffer)) throw new Error(`${name}: the message has no file bytes (an ArrayBuffer)`);
      if (m.layout !== undefined && m.layout !== null && typeof m.layout !== 'string') {
        throw new Error(`${name}: layout must be a layout name (angular, mirrorball, vcross, hcross, latlong)`);
      }
      map = loadProbeMap(new Uint8Array(m.bytes), name, (m.layout as string | null | undefined) ?? null);
    } else if (m.type === 'project-faces') {
      const names = m.names;
      const buffers = m.buffers;
      if (!Array.isArray(names) || !Array.isArray(buffers) || names.length !== 6 || buffers.length !== 6) {
        throw new Error('the faces layout needs six files (names and buffers, in the order px, nx, py, ny, pz, nz)');
      }
      if (!buffers.every((b) => b instanceof ArrayBuffer)) throw new Error(`${name}: a face has no file bytes (an ArrayBuffer)`);
      map = loadFacesMap(buffers.map((b, k) => ({ bytes: new Uint8Array(b as ArrayBuffer), name: String(names[k]) })));
    } else {
      throw new Error(`unknown request type '${String(m.type)}' (expected 'project' or 'project-faces')`);
    }
    const texels = map.images.reduce((s, im) => s + im.width * im.height, 0);
    const onProgress =
      texels > PROGRESS_MIN_TEXELS ? (fraction: number) => post({ type: 'progress', name, fraction, ...id }) : undefined;
    const res = projectProbe(map, lmax, { onProgress, progressEvery: Math.ceil(totalRows(map) / 20) });
    const ms = performance.now() - t0;
    post(
      {
        type: 'result',
        name,
        lmax,
        layout: res.layout,
        width: res.width,
        height: res.height,
        coeffs: res.coeffs,
        ms,
        ...id,
      },
      [res.coeffs.buffer],
    );
  } catch (e) {
    let message = e instanceof Error ? e.message : String(e);
    if (!(e instanceof Error) || e instanceof RangeError || e instanceof TypeError) {
      // Not one of our messages: say which file it was about.
      if (!message.startsWith(name)) message = `${name}: ${message}`;
    }
    post({ type: 'error', name, message, ...id });
  }
}

// The worker entry: only where this runs as a dedicated worker (not when a test imports it).
declare const WorkerGlobalScope: unknown;
const scope = globalThis as unknown as {
  postMessage?: (m: unknown, t?: Transferable[]) => void;
  addEventListener?: (t: string, f: (e: MessageEvent) => void) => void;
};
if (typeof WorkerGlobalScope !== 'undefined' && typeof scope.addEventListener === 'function') {
  scope.addEventListener('message', (e: MessageEvent) => {
    handleRequest(e.data, (reply, transfer) => scope.postMessage!(reply, transfer ?? []));
  });
}
