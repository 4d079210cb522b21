//! The perspective (pinhole) camera of the mesh renderer and its default framing.
//!
//! A camera at `eye` looks at `target` with `up` giving the image's up direction (made
//! orthogonal to the view direction); `fov` is the **vertical** field of view in degrees. Pixel
//! `(px, py)`, row 0 at the top, sends one ray through its centre: with `f = −(target − eye)/|…|`
//! reversed into the camera's back axis `w`, `u = normalize(up × w)` (image right) and
//! `v = w × u` (image up),
//! `dir = normalize(−w + x·tan(fov/2)·aspect·u + y·tan(fov/2)·v)`, where
//! `x = 2(px+0.5)/width − 1` and `y = 1 − 2(py+0.5)/height` and `aspect = width/height` (square
//! pixels).
use crate::error::{RenderError, Result};
use shlight_geometry::Bounds;

/// A pinhole camera (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerspectiveCamera {
    pub width: usize,
    pub height: usize,
    pub eye: [f64; 3],
    pub target: [f64; 3],
    pub up: [f64; 3],
    /// Vertical field of view in degrees, in (0, 180).
    pub fov: f64,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = norm(a);
    [a[0] / l, a[1] / l, a[2] / l]
}

/// The default vertical field of view of [`PerspectiveCamera::framing`], degrees.
pub const DEFAULT_FOV: f64 = 30.0;

impl PerspectiveCamera {
    /// A checked camera: finite numbers, `eye ≠ target`, `up` not parallel to the view direction,
    /// `0 < fov < 180`, non-zero size.
    pub fn new(width: usize, height: usize, eye: [f64; 3], target: [f64; 3], up: [f64; 3], fov: f64) -> Result<Self> {
        if width == 0 || height == 0 {
            return Err(RenderError::new(format!("image size {width}×{height} is empty")));
        }
        if width > 16384 || height > 16384 {
            return Err(RenderError::new(format!("image size {width}×{height} is too large (at most 16384 per side)")));
        }
        if !eye.iter().chain(&target).chain(&up).chain(std::iter::once(&fov)).all(|v| v.is_finite()) {
            return Err(RenderError::new("the camera has a non-finite number"));
        }
        let d = sub(target, eye);
        if norm(d) == 0.0 {
            return Err(RenderError::new(format!("the camera's eye and target are the same point {eye:?}")));
        }
        if norm(up) == 0.0 {
            return Err(RenderError::new("the camera's up vector is zero"));
        }
        let s = norm(cross(unit(d), unit(up)));
        if s < 1e-6 {
            return Err(RenderError::new(format!("the camera's up vector {up:?} is parallel to the view direction")));
        }
        if !(fov > 0.0 && fov < 180.0) {
            return Err(RenderError::new(format!("the field of view {fov}° must be between 0 and 180 degrees (exclusive)")));
        }
        Ok(PerspectiveCamera { width, height, eye, target, up, fov })
    }

    /// The default view of a model: from **+z looking toward −z** (the world's forward) at the
    /// centre of its bounding box, +y up, vertical field of view [`DEFAULT_FOV`], from the
    /// nearest distance at which all eight corners of the box lie inside the image, plus 5% of
    /// that distance (measured from the box's centre).
    pub fn framing(bounds: &Bounds, width: usize, height: usize) -> Result<Self> {
        let c = [0, 1, 2].map(|k| 0.5 * (bounds.min[k] as f64 + bounds.max[k] as f64));
        let half = [0, 1, 2].map(|k| 0.5 * (bounds.max[k] as f64 - bounds.min[k] as f64));
        let tv = (0.5 * DEFAULT_FOV).to_radians().tan();
        let th = tv * width.max(1) as f64 / height.max(1) as f64;
        // A corner at depth offset dz (toward the eye) and lateral offsets (hx, hy) is inside
        // when eye_z − (c_z + dz) ≥ max(hx / th, hy / tv); the front corners (dz = +half_z) bind.
        let need = half[2] + (half[0] / th).max(half[1] / tv);
        let dist = 1.05 * need.max(1e-9 * (1.0 + c.iter().fold(0.0f64, |m, v| m.max(v.abs()))));
        PerspectiveCamera::new(width, height, [c[0], c[1], c[2] + dist], c, [0.0, 1.0, 0.0], DEFAULT_FOV)
    }

    /// The orthonormal camera frame `(u, v, w)`: image right, image up, backward (from target to
    /// eye).
    pub fn basis(&self) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let w = unit(sub(self.eye, self.target));
        let u = unit(cross(self.up, w));
        let v = cross(w, u);
        (u, v, w)
    }

    /// The unit direction of the ray through the centre of pixel `(px, py)` (row 0 at the top).
    pub fn dir(&self, px: usize, py: usize) -> [f64; 3] {
        let (u, v, w) = self.basis();
        self.dir_in(&(u, v, w), px as f64 + 0.5, py as f64 + 0.5)
    }

    /// The ray direction through the image point `(fx, fy)` in pixel units (`(0, 0)` the top left
    /// corner), given the frame from [`Self::basis`].
    pub fn dir_in(&self, b: &([f64; 3], [f64; 3], [f64; 3]), fx: f64, fy: f64) -> [f64; 3] {
        let (u, v, w) = *b;
        let t = (0.5 * self.fov).to_radians().tan();
        let aspect = self.width as f64 / self.height as f64;
        let x = (2.0 * fx / self.width as f64 - 1.0) * t * aspect;
        let y = (1.0 - 2.0 * fy / self.height as f64) * t;
        unit([0, 1, 2].map(|k| x * u[k] + y * v[k] - w[k]))
    }

    /// Every pixel's ray direction, row-major.
    pub fn dirs(&self) -> Vec<[f64; 3]> {
        let b = self.basis();
        let mut out = Vec::with_capacity(self.width * self.height);
        for py in 0..self.height {
            for px in 0..self.width {
                out.push(self.dir_in(&b, px as f64 + 0.5, py as f64 + 0.5));
            }
        }
        out
    }

    /// `eye,target,up,fov` as written on the command line, every number in the shortest form
    /// that reads back to the same f64, so that pasting the spec back as `--camera` gives this
    /// camera bit for bit (and the same image).
    pub fn spec(&self) -> String {
        let f = |a: [f64; 3]| format!("{},{},{}", fmt_num(a[0]), fmt_num(a[1]), fmt_num(a[2]));
        format!("{},{},{},{}", f(self.eye), f(self.target), f(self.up), fmt_num(self.fov))
    }
}

/// Rust's shortest round-trip decimal form (`0.1`, `1e-7`), with −0 written 0.
fn fmt_num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    format!("{x}")
}

/// Parse `ex,ey,ez,tx,ty,tz,ux,uy,uz,fov` (ten numbers; fov vertical, degrees).
pub fn parse_camera(spec: &str, width: usize, height: usize) -> Result<PerspectiveCamera> {
    let v: Vec<f64> = spec
        .split(',')
        .map(|t| {
            let t = t.trim();
            t.parse::<f64>().map_err(|_| RenderError::new(format!("'{t}' is not a number")))
        })
        .collect::<Result<_>>()
        .map_err(|e| e.context(format!("--camera '{spec}'")))?;
    if v.len() != 10 {
        return Err(RenderError::new(format!(
            "--camera '{spec}': expected 10 comma-separated numbers eye(3),target(3),up(3),fov, got {}",
            v.len()
        )));
    }
    PerspectiveCamera::new(width, height, [v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]], v[9])
        .map_err(|e| e.context(format!("--camera '{spec}'")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_ray_looks_at_target_and_image_is_upright() {
        let c = PerspectiveCamera::new(65, 33, [1.0, 2.0, 5.0], [1.0, 2.0, 0.0], [0.0, 1.0, 0.0], 40.0).unwrap();
        let d = c.dir(32, 16);
        assert!((d[2] + 1.0).abs() < 1e-12 && d[0].abs() < 1e-12);
        // Top row looks up (+y), right column looks right (+x).
        assert!(c.dir(32, 0)[1] > 0.0 && c.dir(64, 16)[0] > 0.0 && c.dir(0, 16)[0] < 0.0);
        // The vertical half-angle at the top edge is fov/2.
        let top = c.dir_in(&c.basis(), 32.5, 0.0);
        assert!((top[1].atan2(-top[2]).to_degrees() - 20.0).abs() < 1e-9);
        assert_eq!(c.dirs().len(), 65 * 33);
    }

    #[test]
    fn framing_fits_the_box_tightly() {
        let b = Bounds { min: [-1.0, 0.0, -2.0], max: [3.0, 2.0, 0.0] };
        for (w, h) in [(100, 100), (200, 100), (100, 300)] {
            let c = PerspectiveCamera::framing(&b, w, h).unwrap();
            assert_eq!(c.target, [1.0, 1.0, -1.0]);
            assert!(c.eye[0] == 1.0 && c.eye[1] == 1.0 && c.eye[2] > 0.0);
            // Every corner of the box projects inside the image.
            let (u, v, wv) = c.basis();
            let t = (0.5 * c.fov).to_radians().tan();
            let mut widest = 0.0f64;
            for i in 0..8 {
                let p = [if i & 1 == 0 { b.min[0] } else { b.max[0] }, if i & 2 == 0 { b.min[1] } else { b.max[1] }, if i & 4 == 0 { b.min[2] } else { b.max[2] }];
                let q = sub([p[0] as f64, p[1] as f64, p[2] as f64], c.eye);
                let depth = -(q[0] * wv[0] + q[1] * wv[1] + q[2] * wv[2]);
                let x = (q[0] * u[0] + q[1] * u[1] + q[2] * u[2]) / depth / (t * w as f64 / h as f64);
                let y = (q[0] * v[0] + q[1] * v[1] + q[2] * v[2]) / depth / t;
                assert!(x.abs() < 1.0 && y.abs() < 1.0, "{w}x{h}: corner {p:?} at ({x}, {y})");
                widest = widest.max(x.abs()).max(y.abs());
            }
            assert!(widest > 0.9, "{w}x{h}: not tight ({widest})");
        }
    }

    #[test]
    fn bad_cameras() {
        assert!(parse_camera("0,0,5,0,0,0,0,1,0,30", 10, 10).is_ok());
        for (s, want) in [
            ("0,0,5,0,0,0,0,1,0", "10 comma-separated"),
            ("0,0,5,0,0,0,0,1,0,x", "'x' is not a number"),
            ("0,0,0,0,0,0,0,1,0,30", "same point"),
            ("0,0,5,0,0,0,0,0,1,30", "parallel"),
            ("0,0,5,0,0,0,0,1,0,180", "field of view"),
            ("0,0,5,0,0,0,0,1,0,inf", "non-finite"),
        ] {
            let e = parse_camera(s, 10, 10).unwrap_err().to_string();
            assert!(e.contains(want) && e.contains("--camera"), "{s}: {e}");
        }
        assert!(PerspectiveCamera::new(0, 10, [0.0; 3], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0], 30.0).is_err());
        let c = parse_camera("0,0,5,0,0,0,0,1,0,30", 10, 10).unwrap();
        assert_eq!(c.spec(), "0,0,5,0,0,0,0,1,0,30");
    }

    /// The printed spec of a default framing, parsed back, is the same camera bit for bit.
    #[test]
    fn the_printed_spec_reads_back_to_the_same_camera() {
        let b = Bounds { min: [-0.0945716, 0.0333891, -0.0618736], max: [0.0609346, 0.186643, 0.0586895] };
        let c = PerspectiveCamera::framing(&b, 640, 480).unwrap();
        let back = parse_camera(&c.spec(), 640, 480).unwrap();
        assert_eq!((back.eye, back.target, back.up, back.fov), (c.eye, c.target, c.up, c.fov), "{}", c.spec());
        assert_eq!(back.dirs(), c.dirs());
        assert_eq!(parse_camera("-0,0,5,0,0,0,0,1,0,30", 4, 4).unwrap().spec(), "0,0,5,0,0,0,0,1,0,30");
    }
}
