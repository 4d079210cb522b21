// The cost floor: the same mesh drawn with plain three.js MeshStandardMaterial, one directional and
// one ambient light, the scene's camera, same canvas size; frames drawn on demand and timed with
// gl.finish like the viewer's window.shlight.render(). Bundled by frame_time.mjs (esbuild, three
// from viewer/node_modules) and served next to an exported scene (reads its scene.json/scene.bin).
import * as THREE from 'three';

async function load() {
  const json = await (await fetch('scene.json')).json();
  const bin = await (await fetch('scene.bin')).arrayBuffer();
  const arr = (a, T) => new T(bin, a.offset, a.length);
  const m = json.mesh;
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(arr(m.positions, Float32Array), 3));
  g.setAttribute('normal', new THREE.BufferAttribute(arr(m.normals, Float32Array), 3));
  g.setIndex(new THREE.BufferAttribute(arr(m.indices, Uint32Array), 1));
  g.computeBoundingSphere();
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true, alpha: false, powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.setClearColor(0x000000, 1);
  document.body.style.margin = '0';
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const mesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xb0b0b0, roughness: 0.6, metalness: 0 }));
  mesh.frustumCulled = false;
  scene.add(mesh);
  const sun = new THREE.DirectionalLight(0xffffff, 2.5);
  sun.position.set(1, 2, 1.5);
  scene.add(sun, new THREE.AmbientLight(0xffffff, 0.4));
  const c = json.camera;
  const camera = new THREE.PerspectiveCamera(c.fov, 1, 0.01, 100);
  camera.position.set(...c.eye); camera.up.set(...c.up); camera.lookAt(...c.target);
  const b = m.bounds, r = 0.5 * Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]);
  const d = Math.hypot(...c.eye.map((e, i) => e - (b.min[i] + b.max[i]) / 2));
  camera.near = Math.max(d - r, r * 1e-3) * 0.9; camera.far = (d + r) * 1.1;
  camera.updateProjectionMatrix();
  const gl = renderer.getContext();
  return {
    vertices: m.vertices,
    setSize(w, h) { renderer.setSize(w, h, true); camera.aspect = w / h; camera.updateProjectionMatrix(); },
    camera() { return { eye: camera.position.toArray(), target: [...c.target], up: camera.up.toArray(), fov: camera.fov }; },
    setCamera(k) { camera.position.set(...k.eye); camera.up.set(...k.up); camera.lookAt(...k.target); },
    render() { const t0 = performance.now(); renderer.render(scene, camera); gl.finish(); return performance.now() - t0; },
  };
}

const ready = load();
window.bench = { ready: ready.then(() => undefined) };
ready.then((api) => Object.assign(window.bench, api), (e) => { window.bench.error = String(e); });
