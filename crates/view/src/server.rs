//! A deliberately small HTTP/1.1 server for the viewer: loopback only, GET and HEAD only, a fixed
//! table of in-memory files (the embedded assets and the scene built at start), nothing read from
//! disk after start, so no request can reach a file outside that table.
//!
//! Refusals: a request line or header block over [`MAX_REQUEST_BYTES`] → 431; a method other
//! than GET/HEAD → 405; a request with a body → 413; a target that is not an origin-form path
//! (an absolute URL, `*`), or that holds `..`, `%`, `\` or control bytes → 400; a `Host` that
//! is not this server's loopback address (a DNS-rebinding page) → 421; anything else not in the
//! table → 404. Each connection answers one request and closes; at most [`MAX_CONNECTIONS`] are
//! served at once (more wait in the kernel's backlog), each with a read timeout.
use std::collections::HashMap;
use std::io::{self, Read, Write};
use std::net::{Ipv4Addr, SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// The largest request (request line + headers) read before refusing with 431.
pub const MAX_REQUEST_BYTES: usize = 8 * 1024;
/// Connections served at once.
pub const MAX_CONNECTIONS: usize = 32;
/// How long a connection may take to send its request.
pub const READ_TIMEOUT: Duration = Duration::from_secs(10);

/// One file the server answers with.
#[derive(Clone)]
pub struct Asset {
    pub content_type: &'static str,
    pub bytes: Arc<Vec<u8>>,
}

/// The table of paths (`/index.html`, …) the server answers; `/` is `/index.html`.
#[derive(Clone, Default)]
pub struct Routes {
    files: HashMap<String, Asset>,
}

impl Routes {
    pub fn new() -> Self {
        Routes::default()
    }

    /// Add `path` (`/name`, a plain file name) with its bytes.
    pub fn insert(&mut self, path: &str, content_type: &'static str, bytes: Vec<u8>) {
        assert!(path.starts_with('/') && !path.contains(".."), "route {path}");
        self.files.insert(path.to_string(), Asset { content_type, bytes: Arc::new(bytes) });
    }

    pub fn get(&self, path: &str) -> Option<&Asset> {
        let p = if path == "/" { "/index.html" } else { path };
        self.files.get(p)
    }

    /// Every path, sorted.
    pub fn paths(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.files.keys().map(|s| s.as_str()).collect();
        v.sort();
        v
    }
}

/// A response: status, headers beyond the fixed ones, body (not sent for HEAD).
#[derive(Debug)]
pub struct Response {
    pub status: u16,
    pub content_type: &'static str,
    pub body: Arc<Vec<u8>>,
    pub extra_headers: Vec<(&'static str, String)>,
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        404 => "Not Found",
        405 => "Method Not Allowed",
        413 => "Payload Too Large",
        421 => "Misdirected Request",
        431 => "Request Header Fields Too Large",
        _ => "Error",
    }
}

fn refuse(status: u16, why: &str) -> Response {
    Response { status, content_type: "text/plain; charset=utf-8", body: Arc::new(format!("{status} {}: {why}\n", reason(status)).into_bytes()), extra_headers: vec![] }
}

/// The parsed head of a request.
#[derive(Debug, PartialEq)]
pub struct RequestHead<'a> {
    pub method: &'a str,
    pub target: &'a str,
    pub version: &'a str,
    pub headers: Vec<(&'a str, &'a str)>,
}

/// Parse a complete request head (through the blank line). `Err` is a 400 reason.
pub fn parse_head(head: &str) -> Result<RequestHead<'_>, &'static str> {
    let mut lines = head.split("\r\n");
    let line = lines.next().ok_or("empty request")?;
    let mut parts = line.split(' ');
    let (method, target, version) = match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(m), Some(t), Some(v), None) => (m, t, v),
        _ => return Err("malformed request line"),
    };
    if !(version == "HTTP/1.1" || version == "HTTP/1.0") {
        return Err("unsupported HTTP version");
    }
    let mut headers = Vec::new();
    for l in lines {
        if l.is_empty() {
            continue;
        }
        let (k, v) = l.split_once(':').ok_or("malformed header line")?;
        headers.push((k.trim(), v.trim()));
    }
    Ok(RequestHead { method, target, version, headers })
}

/// Whether `host` (a `Host` header) names this server: `127.0.0.1:PORT` or `localhost:PORT`.
fn host_ok(host: &str, port: u16) -> bool {
    let h = host.to_ascii_lowercase();
    h == format!("127.0.0.1:{port}") || h == format!("localhost:{port}")
}

/// The answer to one complete request head (pure: the unit tests call it directly).
pub fn respond(routes: &Routes, head: &str, port: u16) -> (Response, bool) {
    let req = match parse_head(head) {
        Ok(r) => r,
        Err(why) => return (refuse(400, why), false),
    };
    let head_only = req.method == "HEAD";
    if req.method != "GET" && !head_only {
        let mut r = refuse(405, "only GET and HEAD are served");
        r.extra_headers.push(("Allow", "GET, HEAD".into()));
        return (r, false);
    }
    let header = |name: &str| req.headers.iter().find(|(k, _)| k.eq_ignore_ascii_case(name)).map(|(_, v)| *v);
    if header("transfer-encoding").is_some() || header("content-length").is_some_and(|v| v != "0") {
        return (refuse(413, "requests with a body are not accepted"), head_only);
    }
    match header("host") {
        Some(h) if host_ok(h, port) => {}
        Some(_) => return (refuse(421, "this server answers only for 127.0.0.1 and localhost"), head_only),
        // HTTP/1.0 has no Host header; HTTP/1.1 requires one.
        None if req.version == "HTTP/1.0" => {}
        None => return (refuse(400, "no Host header"), head_only),
    }
    let t = req.target;
    if !t.starts_with('/') {
        return (refuse(400, "the target must be a path starting with /"), head_only);
    }
    let path = t.split(['?', '#']).next().unwrap_or("");
    if path.contains("..") || path.contains('%') || path.contains('\\') || path.bytes().any(|b| b < 0x21 || b > 0x7e) || path.contains("//") {
        return (refuse(400, "the path holds '..', '%', '\\', '//' or bytes outside printable ASCII"), head_only);
    }
    match routes.get(path) {
        Some(a) => (
            Response {
                status: 200,
                content_type: a.content_type,
                body: a.bytes.clone(),
                extra_headers: vec![],
            },
            head_only,
        ),
        None => (refuse(404, "no such file in this viewer"), head_only),
    }
}

fn write_response(stream: &mut TcpStream, r: &Response, head_only: bool) -> io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n",
        r.status,
        reason(r.status),
        r.content_type,
        r.body.len()
    );
    for (k, v) in &r.extra_headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    head.push_str("\r\n");
    stream.write_all(head.as_bytes())?;
    if !head_only {
        stream.write_all(&r.body)?;
    }
    stream.flush()
}

/// Read one request head (up to the blank line), at most [`MAX_REQUEST_BYTES`].
fn read_head(stream: &mut TcpStream) -> Result<String, u16> {
    let mut buf = Vec::with_capacity(1024);
    let mut chunk = [0u8; 1024];
    // One deadline for the whole head, so a client trickling bytes cannot hold a connection.
    let start = std::time::Instant::now();
    loop {
        if start.elapsed() > READ_TIMEOUT {
            return Err(0);
        }
        if let Some(end) = buf.windows(4).position(|w| w == b"\r\n\r\n") {
            if end + 4 > MAX_REQUEST_BYTES {
                return Err(431);
            }
            buf.truncate(end + 4);
            return String::from_utf8(buf).map_err(|_| 400);
        }
        if buf.len() > MAX_REQUEST_BYTES {
            return Err(431);
        }
        match stream.read(&mut chunk) {
            Ok(0) => return Err(0),
            Ok(n) => buf.extend_from_slice(&chunk[..n]),
            Err(_) => return Err(0),
        }
    }
}

fn handle(mut stream: TcpStream, routes: &Routes, port: u16) {
    let _ = stream.set_read_timeout(Some(READ_TIMEOUT));
    let _ = stream.set_write_timeout(Some(Duration::from_secs(60)));
    let (resp, head_only) = match read_head(&mut stream) {
        Ok(head) => respond(routes, &head, port),
        Err(0) => return,
        Err(431) => (refuse(431, "request line and headers exceed 8 KiB"), false),
        Err(_) => (refuse(400, "the request is not UTF-8"), false),
    };
    let _ = write_response(&mut stream, &resp, head_only);
    // Close our side first, then discard what the client may still be sending (an oversized
    // request): closing a socket with unread input resets the connection, and the client would
    // lose the refusal it has not read yet. Bounded in bytes and time.
    let _ = stream.shutdown(std::net::Shutdown::Write);
    let _ = stream.set_read_timeout(Some(Duration::from_millis(500)));
    let mut sink = [0u8; 4096];
    let mut drained = 0usize;
    while drained < 1 << 20 {
        match stream.read(&mut sink) {
            Ok(0) | Err(_) => break,
            Ok(n) => drained += n,
        }
    }
}

/// A server bound to `127.0.0.1:port` (0: a free port).
pub struct Server {
    listener: TcpListener,
    routes: Arc<Routes>,
    addr: SocketAddr,
}

impl Server {
    pub fn bind(port: u16, routes: Routes) -> io::Result<Server> {
        let listener = TcpListener::bind((Ipv4Addr::LOCALHOST, port))?;
        let addr = listener.local_addr()?;
        Ok(Server { listener, routes: Arc::new(routes), addr })
    }

    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// `http://127.0.0.1:PORT/`.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }

    /// Serve until `stop` is set (checked between connections; a connection to the server
    /// after setting it wakes the loop).
    pub fn serve(self, stop: Arc<AtomicBool>) {
        let active = Arc::new(AtomicUsize::new(0));
        let port = self.addr.port();
        for stream in self.listener.incoming() {
            if stop.load(Ordering::SeqCst) {
                break;
            }
            let Ok(stream) = stream else { continue };
            while active.load(Ordering::SeqCst) >= MAX_CONNECTIONS {
                std::thread::sleep(Duration::from_millis(2));
            }
            active.fetch_add(1, Ordering::SeqCst);
            let routes = self.routes.clone();
            let active = active.clone();
            std::thread::spawn(move || {
                handle(stream, &routes, port);
                active.fetch_sub(1, Ordering::SeqCst);
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn routes() -> Routes {
        let mut r = Routes::new();
        r.insert("/index.html", "text/html", b"<html>".to_vec());
        r.insert("/scene.json", "application/json", b"{}".to_vec());
        r
    }

    fn status(head: &str) -> u16 {
        respond(&routes(), head, 8000).0.status
    }

    #[test]
    fn serves_the_table_and_nothing_else() {
        let get = |t: &str| status(&format!("GET {t} HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n\r\n"));
        assert_eq!(get("/"), 200);
        assert_eq!(get("/index.html"), 200);
        assert_eq!(get("/scene.json?x=1"), 200);
        assert_eq!(get("/Cargo.toml"), 404);
        for t in ["/../Cargo.toml", "/%2e%2e/Cargo.toml", "/%252e%252e/x", "/..%2f..%2fetc/passwd", "/a\\..\\b", "//etc/passwd"] {
            assert_eq!(get(t), 400, "{t}");
        }
        assert_eq!(get("http://127.0.0.1:8000/index.html"), 400);
        assert_eq!(get("*"), 400);
        assert_eq!(status("POST /index.html HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n\r\n"), 405);
        assert_eq!(status("DELETE / HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n\r\n"), 405);
        assert_eq!(status("GET / HTTP/1.1\r\nHost: evil.example:8000\r\n\r\n"), 421);
        assert_eq!(status("GET / HTTP/1.1\r\nHost: localhost:8000\r\n\r\n"), 200);
        assert_eq!(status("GET / HTTP/1.1\r\nHost: 127.0.0.1:8000\r\nContent-Length: 5\r\n\r\n"), 413);
        assert_eq!(status("GET / HTTP/2\r\n\r\n"), 400);
        assert_eq!(status("GET /\r\n\r\n"), 400);
        let (r, head_only) = respond(&routes(), "HEAD /scene.json HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n\r\n", 8000);
        assert!(head_only && r.status == 200 && r.content_type == "application/json");
    }

    #[test]
    fn a_real_connection() {
        let s = Server::bind(0, routes()).unwrap();
        let addr = s.addr();
        assert!(addr.ip().is_loopback());
        let stop = Arc::new(AtomicBool::new(false));
        let st = stop.clone();
        let th = std::thread::spawn(move || s.serve(st));
        let ask = |req: &[u8]| -> String {
            let mut c = TcpStream::connect(addr).unwrap();
            c.write_all(req).unwrap();
            let mut out = Vec::new();
            let _ = c.read_to_end(&mut out);
            String::from_utf8_lossy(&out).into_owned()
        };
        let host = format!("Host: {addr}\r\n");
        let ok = ask(format!("GET /scene.json HTTP/1.1\r\n{host}\r\n").as_bytes());
        assert!(ok.starts_with("HTTP/1.1 200 OK") && ok.ends_with("{}"), "{ok}");
        let big = format!("GET /{} HTTP/1.1\r\n{host}\r\n", "a".repeat(MAX_REQUEST_BYTES + 10));
        assert!(ask(big.as_bytes()).starts_with("HTTP/1.1 431"));
        let many = format!("GET / HTTP/1.1\r\n{host}{}\r\n", "X-Pad: yyyyyyyyyyyyyyyyyyyyyyyyyyyyyy\r\n".repeat(400));
        assert!(ask(many.as_bytes()).starts_with("HTTP/1.1 431"));
        stop.store(true, Ordering::SeqCst);
        let _ = TcpStream::connect(addr);
        th.join().unwrap();
    }
}
