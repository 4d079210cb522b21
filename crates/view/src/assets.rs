//! The viewer's files, embedded in the binary so `shlight view` needs no npm or network at run
//! time. They are built from `viewer/` (`npm run build`: TypeScript + three.js bundled by esbuild)
//! and committed; CI rebuilds them and fails when the committed bundle differs from the sources.

/// The page.
pub const INDEX_HTML: &[u8] = include_bytes!("../../../viewer/index.html");
/// The app bundle (three.js included).
pub const VIEWER_JS: &[u8] = include_bytes!("../../../viewer/dist/viewer.js");
/// The Web Worker that projects a dropped probe.
pub const WORKER_JS: &[u8] = include_bytes!("../../../viewer/dist/worker.js");

/// Every embedded file: (name, MIME type, bytes).
pub fn files() -> [(&'static str, &'static str, &'static [u8]); 3] {
    [
        ("index.html", "text/html; charset=utf-8", INDEX_HTML),
        ("viewer.js", "text/javascript; charset=utf-8", VIEWER_JS),
        ("worker.js", "text/javascript; charset=utf-8", WORKER_JS),
    ]
}
