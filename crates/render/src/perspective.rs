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

    /// A named view of a model ([`ViewPreset`]): from the preset's side, looking at the centre of
    /// the bounding box with the preset's up vector, vertical field of view [`DEFAULT_FOV`], from
    /// the nearest distance at which all eight corners of the box lie inside the image, plus 5%
    /// of that distance (measured from the box's centre). `Front` is [`Self::framing`] itself.
    pub fn view(bounds: &Bounds, width: usize, height: usize, preset: ViewPreset) -> Result<Self> {
        if preset == ViewPreset::Front {
            return Self::framing(bounds, width, height);
        }
        let c = [0, 1, 2].map(|k| 0.5 * (bounds.min[k] as f64 + bounds.max[k] as f64));
        let (d, up) = preset.direction_and_up();
        // The camera frame of an eye along d (as `basis`): right u = up × d, image up v = d × u.
        let u = unit(cross(up, d));
        let v = cross(d, u);
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let tv = (0.5 * DEFAULT_FOV).to_radians().tan();
        let th = tv * width.max(1) as f64 / height.max(1) as f64;
        // A corner at q = p − c is at depth dist − q·d in front of the eye c + dist·d, and inside
        // the image when |q·u| ≤ th (dist − q·d) and |q·v| ≤ tv (dist − q·d).
        let mut need = 0.0f64;
        for i in 0..8 {
            let p = [0, 1, 2].map(|k| if i >> k & 1 == 0 { bounds.min[k] as f64 } else { bounds.max[k] as f64 });
            let q = sub(p, c);
            need = need.max(dot(q, d) + (dot(q, u).abs() / th).max(dot(q, v).abs() / tv));
        }
        let dist = 1.05 * need.max(1e-9 * (1.0 + c.iter().fold(0.0f64, |m, v| m.max(v.abs()))));
        let eye = [0, 1, 2].map(|k| c[k] + dist * d[k]);
        PerspectiveCamera::new(width, height, eye, c, up, DEFAULT_FOV)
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

/// A named view around a model's bounding box (`shlight render --view`, `shlight.render(view=)`).
/// World frame: right-handed, +y up, and a model's front faces +z (glTF's convention), so `Front`
/// is the default framing. Each preset puts the eye on one side of the box, looking at its
/// centre; `d` is the unit direction from the centre to the eye, `up` the camera's up vector,
/// and the image's right is `up × d`:
///
/// | preset | d (centre → eye) | up | image right |
/// |---|---|---|---|
/// | front | +z | +y | +x |
/// | back | −z | +y | −x |
/// | left | −x | +y | +z |
/// | right | +x | +y | −z |
/// | top | +y | −z | +x |
/// | bottom | −y | +z | +x |
/// | three-quarter | (sin 45° cos 30°, sin 30°, cos 45° cos 30°): front-right, 30° above | +y | (cos 45°, 0, −sin 45°) |
///
/// Left and right are the viewer's, facing the model's front (as a CAD side view).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewPreset {
    Front,
    Back,
    Left,
    Right,
    Top,
    Bottom,
    ThreeQuarter,
}

impl ViewPreset {
    /// Every preset, in the order of the table above.
    pub const ALL: [ViewPreset; 7] =
        [ViewPreset::Front, ViewPreset::Back, ViewPreset::Left, ViewPreset::Right, ViewPreset::Top, ViewPreset::Bottom, ViewPreset::ThreeQuarter];

    /// The name `--view` takes.
    pub fn name(self) -> &'static str {
        match self {
            ViewPreset::Front => "front",
            ViewPreset::Back => "back",
            ViewPreset::Left => "left",
            ViewPreset::Right => "right",
            ViewPreset::Top => "top",
            ViewPreset::Bottom => "bottom",
            ViewPreset::ThreeQuarter => "three-quarter",
        }
    }

    /// The unit direction from the box's centre to the eye, and the up vector (see the table).
    pub fn direction_and_up(self) -> ([f64; 3], [f64; 3]) {
        let y = [0.0, 1.0, 0.0];
        match self {
            ViewPreset::Front => ([0.0, 0.0, 1.0], y),
            ViewPreset::Back => ([0.0, 0.0, -1.0], y),
            ViewPreset::Left => ([-1.0, 0.0, 0.0], y),
            ViewPreset::Right => ([1.0, 0.0, 0.0], y),
            ViewPreset::Top => ([0.0, 1.0, 0.0], [0.0, 0.0, -1.0]),
            ViewPreset::Bottom => ([0.0, -1.0, 0.0], [0.0, 0.0, 1.0]),
            ViewPreset::ThreeQuarter => {
                let (az, el) = (45f64.to_radians(), 30f64.to_radians());
                ([az.sin() * el.cos(), el.sin(), az.cos() * el.cos()], y)
            }
        }
    }
}

impl std::str::FromStr for ViewPreset {
    type Err = RenderError;
    fn from_str(s: &str) -> Result<Self> {
        ViewPreset::ALL.into_iter().find(|p| p.name() == s).ok_or_else(|| {
            let names: Vec<&str> = ViewPreset::ALL.iter().map(|p| p.name()).collect();
            RenderError::new(format!("unknown view '{s}' (use {})", names.join(", ")))
        })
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

    /// Each preset looks at the box's centre from its stated side: the eye direction, image
    /// right and up against the closed forms of the table, the whole box in view and tight.
    #[test]
    fn view_presets_look_at_the_centre_from_their_side() {
        let b = Bounds { min: [-1.0, 0.0, -2.0], max: [3.0, 2.0, 0.5] };
        let (s45, c45, s30, c30) = (0.5f64.sqrt(), 0.5f64.sqrt(), 0.5, 0.75f64.sqrt());
        // (preset, centre → eye, image right, image up) in closed form.
        let want: [(ViewPreset, [f64; 3], [f64; 3], [f64; 3]); 7] = [
            (ViewPreset::Front, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            (ViewPreset::Back, [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            (ViewPreset::Left, [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            (ViewPreset::Right, [1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
            (ViewPreset::Top, [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]),
            (ViewPreset::Bottom, [0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            // Image up of the three-quarter view: d × right = (−s30·s45, c30, −s30·c45).
            (ViewPreset::ThreeQuarter, [s45 * c30, s30, c45 * c30], [c45, 0.0, -s45], [-s30 * s45, c30, -s30 * c45]),
        ];
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-12);
        for (w, h) in [(100, 100), (200, 100), (100, 300)] {
            for (preset, dir, right, up) in want {
                assert_eq!(preset.name().parse::<ViewPreset>().unwrap(), preset);
                let c = PerspectiveCamera::view(&b, w, h, preset).unwrap();
                assert_eq!(c.target, [1.0, 1.0, -0.75], "{preset:?}");
                let (u, v, wv) = c.basis();
                assert!(close(wv, dir) && close(u, right) && close(v, up), "{preset:?}: {u:?} {v:?} {wv:?}");
                // Every corner inside the image, and the nearest one that fits (with the 5%).
                let t = (0.5 * c.fov).to_radians().tan();
                let mut widest = 0.0f64;
                for i in 0..8 {
                    let p = [0, 1, 2].map(|k| if i >> k & 1 == 0 { b.min[k] as f64 } else { b.max[k] as f64 });
                    let q = sub(p, c.eye);
                    let depth = -(q[0] * wv[0] + q[1] * wv[1] + q[2] * wv[2]);
                    let x = (q[0] * u[0] + q[1] * u[1] + q[2] * u[2]) / depth / (t * w as f64 / h as f64);
                    let y = (q[0] * v[0] + q[1] * v[1] + q[2] * v[2]) / depth / t;
                    assert!(x.abs() < 1.0 && y.abs() < 1.0, "{preset:?} {w}x{h}: corner {p:?} at ({x}, {y})");
                    widest = widest.max(x.abs()).max(y.abs());
                }
                assert!(widest > 0.9, "{preset:?} {w}x{h}: not tight ({widest})");
            }
        }
        assert_eq!(PerspectiveCamera::view(&b, 64, 48, ViewPreset::Front).unwrap(), PerspectiveCamera::framing(&b, 64, 48).unwrap());
        assert!("side".parse::<ViewPreset>().unwrap_err().to_string().contains("three-quarter"));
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
