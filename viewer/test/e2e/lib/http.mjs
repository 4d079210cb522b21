// Raw HTTP/1.1 over node's net: the request goes out byte for byte as written (no URL normalization).
import net from 'node:net';

/// Send `request` (string or Buffer) to host:port; resolve {status, headers, body, closed, raw, error}
/// when the server closes the connection, or after `timeoutMs` of silence once a complete response
/// (per Content-Length) has arrived.
export function rawRequest(port, request, { host = '127.0.0.1', timeoutMs = 5000 } = {}) {
  return new Promise((resolve) => {
    const chunks = []; let done = false, error = null;
    const sock = net.connect({ host, port });
    const finish = (why) => {
      if (done) return; done = true; sock.destroy();
      const raw = Buffer.concat(chunks);
      resolve({ ...parseResponse(raw), raw, closed: why, error });
    };
    sock.setTimeout(timeoutMs, () => finish('timeout'));
    sock.on('connect', () => {
      // A write can fail when the server refuses and closes early: that is fine, read what came back.
      sock.write(request, (e) => { if (e) error = e.code || String(e); });
    });
    sock.on('data', (d) => {
      chunks.push(d);
      const p = parseResponse(Buffer.concat(chunks));
      if (p.status && p.complete) finish('complete');
    });
    sock.on('error', (e) => { error = e.code || String(e); finish('error'); });
    sock.on('end', () => finish('end'));
    sock.on('close', () => finish('close'));
  });
}

export function parseResponse(raw) {
  const sep = raw.indexOf('\r\n\r\n');
  if (sep < 0) return { status: null, headers: {}, body: Buffer.alloc(0), complete: false };
  const head = raw.toString('latin1', 0, sep).split('\r\n');
  const m = /^HTTP\/1\.[01] (\d{3})/.exec(head[0]);
  const headers = {};
  for (const l of head.slice(1)) { const i = l.indexOf(':'); if (i > 0) headers[l.slice(0, i).trim().toLowerCase()] = l.slice(i + 1).trim(); }
  const body = raw.subarray(sep + 4);
  const len = headers['content-length'] != null ? Number(headers['content-length']) : null;
  return { status: m ? Number(m[1]) : null, headers, body, complete: len != null && body.length >= len };
}

export const get = (port, target, extra = '') => rawRequest(port, `GET ${target} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nConnection: close\r\n${extra}\r\n`);
