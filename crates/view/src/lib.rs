//! # shlight-view: the WebGL2 viewer's scene, assets and server
//!
//! `shlight view` builds a [`scene::Scene`] (mesh, light, diffuse transfer, CPCA glossy transfer,
//! SH reflection map: everything computed by the other crates) and either serves it with the
//! embedded viewer ([`assets`]) on 127.0.0.1 ([`server`]) or writes it as a static folder
//! ([`write_folder`]). The format is documented in `docs/viewer.md`.
pub mod assets;
pub mod scene;
pub mod server;

use std::path::{Path, PathBuf};

/// The routes of a viewer serving `scene` (the embedded files, `scene.json`, `scene.bin`).
pub fn routes(scene: scene::SceneFiles) -> server::Routes {
    let mut r = server::Routes::new();
    for (name, mime, bytes) in assets::files() {
        r.insert(&format!("/{name}"), mime, bytes.to_vec());
    }
    r.insert("/scene.json", "application/json", scene.json);
    r.insert("/scene.bin", "application/octet-stream", scene.bin);
    r
}

/// Write the viewer and `scene` into folder `dir` (created if missing) as a static site: every
/// file goes to a temporary name first, and all are renamed only once all are written, so a
/// failure leaves no partial viewer (the temporaries are removed).
pub fn write_folder(dir: &Path, scene: &scene::SceneFiles) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut files: Vec<(&str, &[u8])> = assets::files().iter().map(|(n, _, b)| (*n, *b)).collect();
    files.push(("scene.json", &scene.json));
    files.push(("scene.bin", &scene.bin));
    let pid = std::process::id();
    let mut written: Vec<(PathBuf, PathBuf)> = Vec::new();
    let result = (|| -> Result<(), String> {
        for (name, bytes) in &files {
            let fin = dir.join(name);
            let tmp = dir.join(format!(".{name}.tmp-{pid}"));
            written.push((tmp.clone(), fin.clone()));
            std::fs::write(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", fin.display()))?;
        }
        for (tmp, fin) in &written {
            std::fs::rename(tmp, fin).map_err(|e| format!("cannot write {}: {e}", fin.display()))?;
        }
        Ok(())
    })();
    if let Err(e) = result {
        for (tmp, _) in &written {
            let _ = std::fs::remove_file(tmp);
        }
        return Err(e);
    }
    Ok(written.into_iter().map(|(_, f)| f).collect())
}
