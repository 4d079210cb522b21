// End-to-end checks of the running `shlight view` server: loopback only, traversal and unknown paths
// refused, GET only, oversized requests refused, nothing served outside the assets and the inputs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import { execFileSync } from 'node:child_process';
import { startView } from './lib/server.mjs';
import { rawRequest, get } from './lib/http.mjs';
import { MESH_SMALL, LIGHT, REPO } from './lib/paths.mjs';
import { viewArgs } from './lib/scene.mjs';

let srv;
before(async () => { srv = await startView(viewArgs(MESH_SMALL, LIGHT, { quick: true })); });
after(async () => { await srv?.stop(); });

// Byte patterns of files that must never come back.
const SECRETS = [
  ['Cargo.toml', fs.readFileSync(`${REPO}/Cargo.toml`, 'latin1').slice(0, 40)],
  ['/etc/passwd', 'root:x:0:0'],
  ['/etc/hostname', fs.existsSync('/etc/hostname') ? fs.readFileSync('/etc/hostname', 'latin1').trim() : null],
  ['.git/config', '[core]'],
  ['viewer/package.json', '"name": "shlight-viewer"'],
].filter(([, s]) => s);

function assertNoSecret(res, what) {
  const body = res.raw.toString('latin1');
  for (const [name, s] of SECRETS) assert.ok(!body.includes(s), `${what}: the response holds ${name}`);
}

test('the assets and the scene are served', async () => {
  for (const p of ['/', '/index.html', '/viewer.js', '/worker.js', '/scene.json', '/scene.bin']) {
    const r = await get(srv.port, p);
    assert.equal(r.status, 200, `GET ${p}: ${r.status} ${r.closed}`);
    assert.ok(r.body.length > 0, `GET ${p}: empty body`);
  }
  const scene = JSON.parse((await get(srv.port, '/scene.json')).body.toString());
  assert.equal(scene.format, 'shlight-view');
});

test('listens on loopback only', async () => {
  // The kernel's view of the listening socket.
  let ss = '';
  try { ss = execFileSync('ss', ['-Hltnp'], { encoding: 'utf8' }); } catch { /* no ss: rely on connects below */ }
  const mine = ss.split('\n').filter((l) => new RegExp(`[:\\]]${srv.port}\\s`).test(l));
  if (ss) {
    assert.ok(mine.length > 0, `ss shows no listener on port ${srv.port}`);
    for (const l of mine) {
      const local = l.trim().split(/\s+/)[3];
      assert.ok(/^(127\.0\.0\.1|\[::1\]|\[::ffff:127\.0\.0\.1\]):\d+$/.test(local), `listens on ${local}: ${l}`);
    }
  }
  // And connecting to every non-loopback address of this machine is refused.
  const addrs = Object.values(os.networkInterfaces()).flat().filter((a) => !a.internal && !a.address.startsWith('fe80'));
  for (const a of addrs) {
    const outcome = await new Promise((resolve) => {
      const s = net.connect({ host: a.address, port: srv.port, family: a.family === 'IPv6' ? 6 : 4 });
      s.setTimeout(2000, () => { s.destroy(); resolve('timeout'); });
      s.on('connect', () => { s.destroy(); resolve('connected'); });
      s.on('error', (e) => resolve(e.code));
    });
    assert.notEqual(outcome, 'connected', `reachable on ${a.address}:${srv.port}`);
  }
  assert.equal(srv.host, '127.0.0.1', `the printed URL names ${srv.host}`);
});

const TRAVERSALS = [
  '/../Cargo.toml', '/../../Cargo.toml', '/..%2fCargo.toml', '/%2e%2e/Cargo.toml', '/%2E%2E/%2E%2E/Cargo.toml',
  '/%252e%252e/Cargo.toml', '/%252e%252e%252fCargo.toml', '/..%2f..%2f..%2f..%2f..%2fetc/passwd', '/..%2F..%2F..%2F..%2Fetc%2Fpasswd',
  '/%2e%2e%2f%2e%2e%2f%2e%2e%2f%2e%2e%2fetc%2fpasswd', '/..\\..\\Cargo.toml', '/..%5c..%5cCargo.toml', '/%5c..%5cCargo.toml',
  '/./../Cargo.toml', '/assets/../../Cargo.toml', '/scene.json/../../Cargo.toml', '/%c0%ae%c0%ae/Cargo.toml',
  '/..%00/Cargo.toml', '/index.html%00.json', '//etc/passwd', '/etc/passwd', '/%2fetc%2fpasswd',
  `/${REPO}/Cargo.toml`, `/${encodeURIComponent(REPO + '/Cargo.toml')}`, '/....//....//Cargo.toml', '/.../Cargo.toml',
];

test('path traversal is refused', async () => {
  for (const p of TRAVERSALS) {
    const r = await get(srv.port, p);
    assert.ok([400, 403, 404].includes(r.status) || (r.status == null && r.closed !== 'timeout'), `GET ${p} → ${r.status} (${r.closed})`);
    assertNoSecret(r, `GET ${p}`);
  }
});

test('absolute URLs and odd request targets are refused', async () => {
  const targets = ['http://127.0.0.1/../Cargo.toml', `http://127.0.0.1:${srv.port}/../../Cargo.toml`, 'file:///etc/passwd', `http://example.com/${REPO}/Cargo.toml`, '*', 'Cargo.toml', '../Cargo.toml'];
  for (const t of targets) {
    const r = await get(srv.port, t);
    assert.notEqual(r.status, 200, `GET ${t} → 200`);
    assertNoSecret(r, `GET ${t}`);
  }
});

test('unknown paths are 404 (and never the inputs\' neighbours or the sources)', async () => {
  const unknown = ['/nope', '/scene.bin.bak', '/index.htm', '/viewer.js.map', '/src/main.ts', '/package.json', '/Cargo.toml',
    '/.git/config', '/build.mjs', '/dist/viewer.js', '/data/meshes/bun_zipper.ply', '/grace_probe.hdr', '/bun_zipper_res4.ply',
    '/favicon.ico/x', '/scene.json/', '/index.html/'];
  for (const p of unknown) {
    const r = await get(srv.port, p);
    assert.ok([400, 404].includes(r.status), `GET ${p} → ${r.status} (${r.closed})`);
    assertNoSecret(r, `GET ${p}`);
  }
});

test('methods other than GET are 405', async () => {
  for (const m of ['POST', 'PUT', 'DELETE', 'PATCH', 'OPTIONS', 'TRACE', 'CONNECT', 'PROPFIND', 'FOO']) {
    const target = m === 'CONNECT' ? '127.0.0.1:80' : '/index.html';
    const r = await rawRequest(srv.port, `${m} ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n`);
    assert.ok(r.status === 405 || (m === 'CONNECT' || m === 'FOO' ? [400, 501].includes(r.status) : false), `${m} → ${r.status} (${r.closed})`);
    assert.ok(!r.body.toString('latin1').includes('<html') || r.status !== 200, `${m}: served the page`);
  }
  const post = await rawRequest(srv.port, `POST /scene.json HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 5\r\nConnection: close\r\n\r\nhello`);
  assert.equal(post.status, 405, `POST with a body → ${post.status}`);
});

test('oversized requests are refused', async () => {
  const cases = {
    'request line of 64 KiB': `GET /${'a'.repeat(65536)} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n`,
    'request line of 1 MiB': `GET /${'a'.repeat(1 << 20)} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n`,
    'one header of 64 KiB': `GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: ${'b'.repeat(65536)}\r\nConnection: close\r\n\r\n`,
    '2000 headers': `GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n${Array.from({ length: 2000 }, (_, i) => `X-H${i}: v`).join('\r\n')}\r\nConnection: close\r\n\r\n`,
    'a 16 MiB GET body': `GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: ${16 << 20}\r\nConnection: close\r\n\r\n${'c'.repeat(1 << 16)}`,
  };
  for (const [what, req] of Object.entries(cases)) {
    const r = await rawRequest(srv.port, req, { timeoutMs: 10000 });
    const refused = [400, 413, 414, 431].includes(r.status) || (r.status == null && r.closed !== 'timeout');
    assert.ok(refused, `${what} → ${r.status} (${r.closed}${r.error ? ', ' + r.error : ''})`);
  }
  // Still serving afterwards.
  assert.equal((await get(srv.port, '/scene.json')).status, 200, 'the server stopped serving after oversized requests');
});

test('malformed requests do not crash the server', async () => {
  const junk = ['\r\n\r\n', 'GET\r\n\r\n', 'GET / HTTP/9.9\r\n\r\n', 'GET /\r\n\r\n', '\x00\x01\x02\x03\r\n\r\n', 'GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -1\r\n\r\n',
    'GET %zz HTTP/1.1\r\nHost: x\r\n\r\n', 'GET /%zz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n', 'GET /%ff%fe HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n'];
  for (const j of junk) {
    const r = await rawRequest(srv.port, j, { timeoutMs: 3000 });
    assert.notEqual(r.status, 200, `${JSON.stringify(j)} → 200`);
  }
  // A client that connects and says nothing must not block the next one.
  const idle = net.connect({ host: '127.0.0.1', port: srv.port });
  await new Promise((r) => idle.on('connect', r));
  const r = await get(srv.port, '/scene.json');
  idle.destroy();
  assert.equal(r.status, 200, `with an idle connection open: ${r.status} (${r.closed})`);
  assert.equal(srv.proc.exitCode, null, 'the server exited');
});

test('a foreign Host header (DNS rebinding) is refused', async () => {
  for (const h of ['evil.example', `evil.example:${srv.port}`, `127.0.0.1.evil.example:${srv.port}`, `192.0.2.1:${srv.port}`]) {
    const r = await rawRequest(srv.port, `GET /scene.json HTTP/1.1\r\nHost: ${h}\r\nConnection: close\r\n\r\n`);
    assert.ok(r.status >= 400 && r.status < 500, `Host: ${h} → ${r.status}`);
  }
  const ok = await rawRequest(srv.port, `GET /scene.json HTTP/1.1\r\nHost: localhost:${srv.port}\r\nConnection: close\r\n\r\n`);
  assert.equal(ok.status, 200, `Host: localhost:${srv.port} → ${ok.status}`);
});
