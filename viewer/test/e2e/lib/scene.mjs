// The one scene recipe the tests share: `shlight view` arguments and the matching `shlight render`
// arguments (same bake options, so both sides hold the same transfer).
export const BAKE = { lmax: 4, samples: 64, bounces: 2, seed: 1 };
export const SHRM = { brdf: 'phong:s=32' };
export const SIZE = 256;

/// `shlight view` arguments for MESH under LIGHT (quick: the server tests, which never draw).
export function viewArgs(mesh, light, { quick = false } = {}) {
  const b = quick ? { ...BAKE, samples: 16 } : BAKE;
  const a = [mesh, '--light', light, '--lmax', String(b.lmax), '--samples', String(b.samples), '--bounces', String(b.bounces), '--seed', String(b.seed), '--brdf', SHRM.brdf];
  if (quick) a.push('--no-glossy');
  return a;
}

/// `shlight render` arguments reproducing the viewer's mode `mode` of the same scene.
export function renderArgs(mesh, light, mode, { camera, size = SIZE, rotate = null, albedo = null, brdf = SHRM.brdf, phong = 16 } = {}) {
  const a = [mesh, '--light', light, '--mode', mode, '--size', String(size), '--background', 'black', '-q'];
  if (camera) a.push('--camera', cameraSpec(camera));
  if (rotate) a.push('--rotate', rotate);
  if (albedo != null && mode !== 'shrm') a.push('--albedo', String(albedo));
  if (['unshadowed', 'shadowed', 'interreflected', 'glossy'].includes(mode)) a.push('--lmax', String(BAKE.lmax), '--samples', String(BAKE.samples), '--seed', String(BAKE.seed));
  if (mode === 'interreflected') a.push('--bounces', String(BAKE.bounces));
  if (mode === 'shrm') a.push('--brdf', brdf);
  if (mode === 'glossy') a.push('--phong', String(phong));
  return a;
}

export const cameraSpec = (c) => [...c.eye, ...c.target, ...c.up, c.fov].join(',');
export const MODES = ['irradiance', 'unshadowed', 'shadowed', 'interreflected', 'glossy', 'shrm', 'environment'];
