//! The viewer's scene: `scene.json` (a description) and `scene.bin` (every array it names,
//! little-endian, each 4-byte aligned). The layout is documented in `docs/viewer.md`; this module
//! only packages arrays the caller computed (no baking, projecting or fitting here).
use serde_json::{json, Map, Value};

/// The version written in `scene.json`'s `"version"`.
pub const SCENE_VERSION: u32 = 1;

/// A growing `scene.bin` and the array descriptors pointing into it.
#[derive(Default)]
pub struct SceneBuffer {
    bytes: Vec<u8>,
}

impl SceneBuffer {
    pub fn new() -> Self {
        SceneBuffer::default()
    }

    /// Append f32 values of the given shape; returns the descriptor
    /// `{"offset", "length", "type": "f32", "shape"}`.
    pub fn f32s(&mut self, data: &[f32], shape: &[usize]) -> Value {
        self.push(data.iter().map(|v| v.to_le_bytes()), data.len(), "f32", shape)
    }

    /// Append u32 values of the given shape (see [`Self::f32s`]).
    pub fn u32s(&mut self, data: &[u32], shape: &[usize]) -> Value {
        self.push(data.iter().map(|v| v.to_le_bytes()), data.len(), "u32", shape)
    }

    fn push(&mut self, words: impl Iterator<Item = [u8; 4]>, len: usize, ty: &str, shape: &[usize]) -> Value {
        debug_assert_eq!(len, shape.iter().product::<usize>(), "shape of {shape:?}");
        let offset = self.bytes.len();
        self.bytes.reserve(len * 4);
        words.for_each(|w| self.bytes.extend_from_slice(&w));
        json!({"offset": offset, "length": len, "type": ty, "shape": shape})
    }

    pub fn len(&self) -> usize {
        self.bytes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// The mesh as the viewer draws it.
pub struct SceneMesh<'a> {
    /// `[vertex]`, model units.
    pub positions: &'a [[f32; 3]],
    /// `[vertex]`, unit.
    pub normals: &'a [[f32; 3]],
    /// Counter-clockwise seen from the front.
    pub triangles: &'a [[u32; 3]],
    /// Linear vertex colours, when the mesh has them.
    pub albedo: Option<&'a [[f32; 3]]>,
}

/// The light: RGB radiance coefficients, unrotated, and optionally the map itself as a lat-long.
pub struct SceneLight<'a> {
    pub lmax: usize,
    /// `[(lmax+1)²][3]`, index `l(l+1)+m`.
    pub coeffs: &'a [f32],
    /// Exposure in stops of `shlight render`'s automatic PNG exposure.
    pub auto_exposure: f32,
    /// `(width, height, [height][width][3])`: the map resampled to lat-long.
    pub background: Option<(usize, usize, &'a [f32])>,
}

/// Diffuse transfer: unit-albedo (or albedo-baked) vectors per vertex.
pub struct SceneTransfer<'a> {
    pub lmax: usize,
    /// 1 (grey) or 3 (RGB).
    pub channels: usize,
    /// The arrays already hold the albedo (the mesh's colours or a bake's constant).
    pub albedo_baked: bool,
    pub samples: usize,
    pub seed: u64,
    /// Each `[vertex][channel][(lmax+1)²]`.
    pub unshadowed: Option<&'a [f32]>,
    pub shadowed: Option<&'a [f32]>,
    /// `T¹ … T^B`, each bounce alone.
    pub bounces: Vec<&'a [f32]>,
}

/// Glossy transfer compressed by CPCA.
pub struct SceneGlossy<'a> {
    pub lmax: usize,
    pub clusters: usize,
    pub pca: usize,
    pub channels: usize,
    pub phong: f64,
    /// `c_l`, `l = 0..=lmax`.
    pub factors: &'a [f64],
    pub relative_sq_error: f32,
    /// `[clusters][1+pca][n][n]`.
    pub cluster_data: &'a [f32],
    /// `[vertex][channels]`.
    pub assignment: &'a [u32],
    /// `[vertex][channels][pca]`.
    pub weights: &'a [f32],
}

/// An SH reflection map (its fields as in `shlight_glossy::shrm::Shrm`).
pub struct SceneShrm<'a> {
    pub brdf: &'a str,
    /// "normal", "reflection" or "reflection-normal".
    pub frame: &'a str,
    pub lmax: usize,
    pub view_lmax: usize,
    pub rows: usize,
    pub cols: usize,
    pub channels: usize,
    /// `[rows][cols][(view_lmax+1)²][channels]`.
    pub data: &'a [f32],
    /// Schlick's F0 per channel where the map carries the Fresnel view factor (`.shrm` version 2,
    /// `Shrm::view_fresnel`): the series is multiplied by `F0 + (1 − F0)(1 − N·V)⁵` at the look-up.
    pub view_fresnel_f0: Option<[f64; 3]>,
}

/// Everything a scene holds.
pub struct Scene<'a> {
    pub title: String,
    /// `{"mesh": …, "light": …, "bake": …}`: where each part came from.
    pub sources: Value,
    pub mesh: SceneMesh<'a>,
    /// `{"eye", "target", "up", "fov"}`.
    pub camera: Value,
    pub light: SceneLight<'a>,
    pub transfer: Option<SceneTransfer<'a>>,
    pub glossy: Option<SceneGlossy<'a>>,
    pub shrm: Option<SceneShrm<'a>>,
    /// The mode the page opens in.
    pub initial_mode: String,
    /// Informational notes shown by the viewer (what was baked, with which options, timings).
    pub notes: Vec<String>,
}

/// A checked scene in its two files.
#[derive(Debug)]
pub struct SceneFiles {
    pub json: Vec<u8>,
    pub bin: Vec<u8>,
}

fn check(what: &str, got: usize, want: usize) -> Result<(), String> {
    if got != want {
        return Err(format!("{what}: {got} values where the scene needs {want}"));
    }
    Ok(())
}

impl Scene<'_> {
    /// Check every array's size against the counts it belongs to, then write both files.
    pub fn to_files(&self) -> Result<SceneFiles, String> {
        let nv = self.mesh.positions.len();
        check("normals", self.mesh.normals.len(), nv)?;
        if let Some(a) = self.mesh.albedo {
            check("vertex colours", a.len(), nv)?;
        }
        if self.mesh.triangles.is_empty() {
            return Err("the mesh has no triangles".into());
        }
        if let Some(t) = self.mesh.triangles.iter().flatten().find(|&&i| i as usize >= nv) {
            return Err(format!("triangle index {t} out of range ({nv} vertices)"));
        }
        let mut buf = SceneBuffer::new();
        let flat3 = |v: &[[f32; 3]]| -> Vec<f32> { v.iter().flatten().copied().collect() };
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in self.mesh.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let tris: Vec<u32> = self.mesh.triangles.iter().flatten().copied().collect();
        let mesh = json!({
            "vertices": nv,
            "triangles": self.mesh.triangles.len(),
            "bounds": {"min": lo, "max": hi},
            "positions": buf.f32s(&flat3(self.mesh.positions), &[nv, 3]),
            "normals": buf.f32s(&flat3(self.mesh.normals), &[nv, 3]),
            "indices": buf.u32s(&tris, &[self.mesh.triangles.len(), 3]),
            "albedo": match self.mesh.albedo { Some(a) => buf.f32s(&flat3(a), &[nv, 3]), None => Value::Null },
        });

        let l = &self.light;
        let n = (l.lmax + 1) * (l.lmax + 1);
        check("light coefficients", l.coeffs.len(), n * 3)?;
        let background = match l.background {
            Some((w, h, d)) => {
                check("background map", d.len(), w * h * 3)?;
                json!({"width": w, "height": h, "data": buf.f32s(d, &[h, w, 3])})
            }
            None => Value::Null,
        };
        let light = json!({
            "lmax": l.lmax,
            "coeffs": buf.f32s(l.coeffs, &[n, 3]),
            "auto_exposure": l.auto_exposure,
            "background": background,
        });

        let transfer = match &self.transfer {
            Some(t) => {
                let n = (t.lmax + 1) * (t.lmax + 1);
                let len = nv * t.channels * n;
                let shape = [nv, t.channels, n];
                let mut arr = |name: &str, d: Option<&[f32]>| -> Result<Value, String> {
                    match d {
                        Some(d) => {
                            check(name, d.len(), len)?;
                            Ok(buf.f32s(d, &shape))
                        }
                        None => Ok(Value::Null),
                    }
                };
                let unshadowed = arr("unshadowed transfer", t.unshadowed)?;
                let shadowed = arr("shadowed transfer", t.shadowed)?;
                let bounces: Vec<Value> =
                    t.bounces.iter().enumerate().map(|(b, d)| arr(&format!("bounce {} transfer", b + 1), Some(d))).collect::<Result<_, _>>()?;
                json!({
                    "lmax": t.lmax, "channels": t.channels, "albedo_baked": t.albedo_baked,
                    "samples": t.samples, "seed": t.seed,
                    "unshadowed": unshadowed, "shadowed": shadowed, "bounces": bounces,
                })
            }
            None => Value::Null,
        };

        let glossy = match &self.glossy {
            Some(g) => {
                let n = (g.lmax + 1) * (g.lmax + 1);
                check("glossy cluster matrices", g.cluster_data.len(), g.clusters * (1 + g.pca) * n * n)?;
                check("glossy cluster assignment", g.assignment.len(), nv * g.channels)?;
                check("glossy CPCA weights", g.weights.len(), nv * g.channels * g.pca)?;
                check("glossy lobe factors", g.factors.len(), g.lmax + 1)?;
                if let Some(k) = g.assignment.iter().find(|&&k| k as usize >= g.clusters) {
                    return Err(format!("glossy cluster index {k} out of range ({} clusters)", g.clusters));
                }
                json!({
                    "lmax": g.lmax, "n": n, "clusters": g.clusters, "pca": g.pca, "channels": g.channels,
                    "phong": g.phong, "factors": g.factors, "relative_sq_error": g.relative_sq_error,
                    "cluster_data": buf.f32s(g.cluster_data, &[g.clusters, 1 + g.pca, n, n]),
                    "assignment": buf.u32s(g.assignment, &[nv, g.channels]),
                    "weights": buf.f32s(g.weights, &[nv, g.channels, g.pca]),
                })
            }
            None => Value::Null,
        };

        let shrm = match &self.shrm {
            Some(s) => {
                let nq = (s.view_lmax + 1) * (s.view_lmax + 1);
                check("reflection map", s.data.len(), s.rows * s.cols * nq * s.channels)?;
                if s.rows < 2 || s.cols < 1 {
                    return Err(format!("reflection map grid {}×{} is too small", s.rows, s.cols));
                }
                json!({
                    "brdf": s.brdf, "frame": s.frame, "lmax": s.lmax, "view_lmax": s.view_lmax,
                    "rows": s.rows, "cols": s.cols, "channels": s.channels,
                    "view_fresnel_f0": s.view_fresnel_f0,
                    "data": buf.f32s(s.data, &[s.rows, s.cols, nq, s.channels]),
                })
            }
            None => Value::Null,
        };

        let mut doc = Map::new();
        doc.insert("format".into(), json!("shlight-view"));
        doc.insert("version".into(), json!(SCENE_VERSION));
        doc.insert("title".into(), json!(self.title));
        doc.insert("sources".into(), self.sources.clone());
        doc.insert("mesh".into(), mesh);
        doc.insert("camera".into(), self.camera.clone());
        doc.insert("light".into(), light);
        doc.insert("transfer".into(), transfer);
        doc.insert("glossy".into(), glossy);
        doc.insert("shrm".into(), shrm);
        doc.insert("initial".into(), json!({"mode": self.initial_mode}));
        doc.insert("notes".into(), json!(self.notes));
        doc.insert("bin_bytes".into(), json!(buf.len()));
        let json = serde_json::to_vec_pretty(&Value::Object(doc)).map_err(|e| format!("cannot write scene.json: {e}"))?;
        Ok(SceneFiles { json, bin: buf.into_bytes() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri_scene<'a>(pos: &'a [[f32; 3]], nrm: &'a [[f32; 3]], tris: &'a [[u32; 3]], coeffs: &'a [f32]) -> Scene<'a> {
        Scene {
            title: "t".into(),
            sources: json!({}),
            mesh: SceneMesh { positions: pos, normals: nrm, triangles: tris, albedo: None },
            camera: json!({"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 30}),
            light: SceneLight { lmax: 0, coeffs, auto_exposure: 0.0, background: None },
            transfer: None,
            glossy: None,
            shrm: None,
            initial_mode: "shadowed".into(),
            notes: vec![],
        }
    }

    #[test]
    fn arrays_land_where_the_json_says() {
        let pos = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let nrm = [[0.0, 0.0, 1.0]; 3];
        let tris = [[0, 1, 2]];
        let coeffs = [1.0, 2.0, 3.0];
        let f = tri_scene(&pos, &nrm, &tris, &coeffs).to_files().unwrap();
        let doc: Value = serde_json::from_slice(&f.json).unwrap();
        let read_f32 = |d: &Value| -> Vec<f32> {
            let o = d["offset"].as_u64().unwrap() as usize;
            let n = d["length"].as_u64().unwrap() as usize;
            assert_eq!(o % 4, 0);
            (0..n).map(|i| f32::from_le_bytes(f.bin[o + 4 * i..o + 4 * i + 4].try_into().unwrap())).collect()
        };
        assert_eq!(read_f32(&doc["mesh"]["positions"])[3], 1.0);
        assert_eq!(read_f32(&doc["light"]["coeffs"]), vec![1.0, 2.0, 3.0]);
        let ix = &doc["mesh"]["indices"];
        assert_eq!(ix["type"], "u32");
        let o = ix["offset"].as_u64().unwrap() as usize;
        assert_eq!(u32::from_le_bytes(f.bin[o + 8..o + 12].try_into().unwrap()), 2);
        assert_eq!(doc["bin_bytes"].as_u64().unwrap() as usize, f.bin.len());
        assert!(doc["transfer"].is_null() && doc["glossy"].is_null() && doc["shrm"].is_null());
    }

    #[test]
    fn wrong_sizes_are_errors() {
        let pos = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let nrm = [[0.0, 0.0, 1.0]; 3];
        let coeffs = [1.0, 2.0, 3.0];
        let bad_tris = [[0, 1, 3]];
        assert!(tri_scene(&pos, &nrm, &bad_tris, &coeffs).to_files().unwrap_err().contains("out of range"));
        let tris = [[0, 1, 2]];
        let short = [1.0, 2.0];
        assert!(tri_scene(&pos, &nrm, &tris, &short).to_files().unwrap_err().contains("light coefficients"));
        let t = [0.5f32; 3 * 4];
        let mut s = tri_scene(&pos, &nrm, &tris, &coeffs);
        s.transfer = Some(SceneTransfer {
            lmax: 1,
            channels: 1,
            albedo_baked: false,
            samples: 1,
            seed: 1,
            unshadowed: Some(&t),
            shadowed: Some(&t[..11]),
            bounces: vec![],
        });
        assert!(s.to_files().unwrap_err().contains("shadowed transfer"));
    }
}
