import path from 'node:path';
import fs from 'node:fs';
import os from 'node:os';
import { fileURLToPath } from 'node:url';

export const E2E = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
export const VIEWER = path.resolve(E2E, '..', '..');
export const REPO = path.resolve(VIEWER, '..');
export const SHLIGHT = process.env.SHLIGHT || path.join(REPO, 'target', 'release', 'shlight');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
export const data = (...p) => path.join(REPO, 'data', ...p);
export const MESH_SMALL = data('meshes', 'bun_zipper_res4.ply');
export const MESH_MED = data('meshes', 'bun_zipper_res2.ply');
export const PROBE = data('probes', 'rnl_probe.hdr');
export const LIGHT = data('probes', 'grace_probe.hdr');

/// A fresh directory for one test file's outputs; kept under $SHLIGHT_E2E_OUT when set (CI artefacts),
/// else under the system temp directory.
export function outDir(name) {
  const root = process.env.SHLIGHT_E2E_OUT || path.join(os.tmpdir(), 'shlight-e2e');
  const d = path.join(root, name);
  fs.rmSync(d, { recursive: true, force: true });
  fs.mkdirSync(d, { recursive: true });
  return d;
}
