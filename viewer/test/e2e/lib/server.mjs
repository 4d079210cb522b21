// Children: `shlight view … --port 0` (URL read from its output) and a plain static file server.
import { spawn, execFile } from 'node:child_process';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { SHLIGHT } from './paths.mjs';

/// Start `shlight view ARGS --port 0`; resolve {url, port, proc, output(), stop()} once it prints
/// `http://127.0.0.1:PORT/`. Rejects if it exits first or prints nothing in `timeoutMs`.
export function startView(args, { timeoutMs = 240000, env = {} } = {}) {
  return new Promise((resolve, reject) => {
    const proc = spawn(SHLIGHT, ['view', ...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, ...env } });
    let out = '', settled = false;
    const stop = () => new Promise((r) => { if (proc.exitCode != null || proc.signalCode) return r(); proc.once('exit', () => r()); proc.kill('SIGTERM'); });
    const timer = setTimeout(() => { if (!settled) { settled = true; proc.kill('SIGKILL'); reject(new Error(`shlight view printed no URL in ${timeoutMs} ms:\n${out}`)); } }, timeoutMs);
    const onData = (d) => {
      out += d.toString();
      const m = /https?:\/\/(127\.0\.0\.1|\[::1\]|localhost):(\d+)\/?/.exec(out);
      if (m && !settled) {
        settled = true; clearTimeout(timer);
        resolve({ url: `http://127.0.0.1:${m[2]}/`, host: m[1], port: Number(m[2]), proc, output: () => out, stop });
      }
    };
    proc.stdout.on('data', onData); proc.stderr.on('data', onData);
    proc.on('exit', (code, sig) => { if (!settled) { settled = true; clearTimeout(timer); reject(new Error(`shlight view exited (${code ?? sig}) before serving:\n${out}`)); } });
  });
}

/// Run `shlight ARGS`; resolve {stdout, stderr}; reject with both on failure.
export function shlight(args, { timeoutMs = 300000 } = {}) {
  return new Promise((resolve, reject) => {
    execFile(SHLIGHT, args, { timeout: timeoutMs, maxBuffer: 64 << 20 }, (err, stdout, stderr) => {
      if (err) reject(new Error(`shlight ${args.join(' ')} failed: ${err.message}\n${stderr}`));
      else resolve({ stdout, stderr });
    });
  });
}

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json', '.bin': 'application/octet-stream', '.css': 'text/css', '.png': 'image/png', '.wasm': 'application/wasm' };

/// A plain static server of `root` on 127.0.0.1 (GET only, no directory listing; "/" → index.html).
/// `extra` maps URL paths to absolute files served besides the root (e.g. a bench page's bundle).
export function staticServer(root, extra = {}) {
  const rootAbs = path.resolve(root);
  const server = http.createServer((req, res) => {
    const p = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let file = extra[p] || path.resolve(rootAbs, '.' + (p.endsWith('/') ? p + 'index.html' : p));
    if (!extra[p] && !file.startsWith(rootAbs + path.sep)) { res.writeHead(403).end(); return; }
    fs.readFile(file, (e, body) => {
      if (e) { res.writeHead(404).end(); return; }
      res.writeHead(200, { 'content-type': TYPES[path.extname(file)] || 'application/octet-stream', 'cache-control': 'no-store' }).end(body);
    });
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => {
    const port = server.address().port;
    resolve({ url: `http://127.0.0.1:${port}/`, port, close: () => new Promise((r) => server.close(() => r())) });
  }));
}
