//! Light-probe layouts and the cube-face conventions (see `docs/formats.md`, "Images and
//! light-probe layouts", for the tables).
use crate::MapError;
use std::fmt;
use std::str::FromStr;

/// How an image (or six) parameterizes the sphere of directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layout {
    /// Debevec's angular map: `θ = π r`, square.
    Angular,
    /// A chrome-ball photograph: `r = sin(θ/2)`, square, same image frame as the angular map.
    MirrorBall,
    /// HDR Shop vertical cross, 3N×4N (back face stored upside down).
    VCross,
    /// Horizontal cross, 4N×3N: `+Y` above `+Z`, middle row `−X +Z +X −Z`, `−Y` below.
    HCross,
    /// Six square images in OpenGL order `+X −X +Y −Y +Z −Z`, OpenGL/KTX/glTF orientation.
    Faces,
    /// Equirectangular, W×H (normally W = 2H).
    LatLong,
}

impl Layout {
    pub const ALL: [Layout; 6] = [Layout::Angular, Layout::MirrorBall, Layout::VCross, Layout::HCross, Layout::Faces, Layout::LatLong];

    pub fn name(self) -> &'static str {
        match self {
            Layout::Angular => "angular",
            Layout::MirrorBall => "mirrorball",
            Layout::VCross => "vcross",
            Layout::HCross => "hcross",
            Layout::Faces => "faces",
            Layout::LatLong => "latlong",
        }
    }

    /// The layout an image's aspect ratio implies, where that is unambiguous: 1:1 → angular
    /// (a mirror ball must be asked for), 3:4 → vcross, 4:3 → hcross, 2:1 → latlong.
    pub fn detect(width: usize, height: usize) -> Result<Layout, MapError> {
        if width == height {
            Ok(Layout::Angular)
        } else if 4 * width == 3 * height {
            Ok(Layout::VCross)
        } else if 3 * width == 4 * height {
            Ok(Layout::HCross)
        } else if width == 2 * height {
            Ok(Layout::LatLong)
        } else {
            Err(MapError::layout(
                None,
                format!(
                    "cannot tell the layout of a {width}×{height} image from its aspect ratio \
                     (1:1 angular, 3:4 vcross, 4:3 hcross, 2:1 latlong); pass --layout"
                ),
            ))
        }
    }

    /// Image size (width, height) for a size spec: `WxH`, or a single `N` meaning the face size
    /// for cube layouts (vcross 3N×4N, hcross 4N×3N, faces N×N each), the height for lat-long
    /// (2N×N) and the diameter for angular and mirror-ball maps (N×N). The result is validated,
    /// the cap [`crate::limits::MAX_IMAGE_PIXELS`] included.
    pub fn parse_size(self, spec: &str) -> Result<(usize, usize), MapError> {
        let bad = || MapError::Invalid(format!("size '{spec}': expected WxH (e.g. 1024x512) or a single N"));
        let parse = |t: &str| t.trim().parse::<usize>().map_err(|_| bad());
        let (w, h) = match spec.split_once(['x', 'X', '×']) {
            Some((a, b)) => (parse(a)?, parse(b)?),
            None => {
                let n = parse(spec)?;
                // Saturating: a product past usize::MAX is still over the cap below.
                let times = |k: usize| n.saturating_mul(k);
                match self {
                    Layout::VCross => (times(3), times(4)),
                    Layout::HCross => (times(4), times(3)),
                    Layout::LatLong => (times(2), n),
                    _ => (n, n),
                }
            }
        };
        self.check_size(w, h)?;
        Ok((w, h))
    }

    /// Whether a `w×h` image (one face for [`Layout::Faces`]) fits this layout, and the map is
    /// within [`crate::limits::MAX_IMAGE_PIXELS`].
    pub fn check_size(self, w: usize, h: usize) -> Result<(), MapError> {
        if w == 0 || h == 0 {
            return Err(MapError::layout(None, format!("zero size image ({w}×{h})")));
        }
        // Within the cap, every product below is far from overflowing.
        crate::limits::check_map_size(self, w, h)?;
        let ok = match self {
            Layout::Angular | Layout::MirrorBall | Layout::Faces => w == h,
            Layout::VCross => w.is_multiple_of(3) && 4 * w == 3 * h,
            Layout::HCross => h.is_multiple_of(3) && 3 * w == 4 * h,
            Layout::LatLong => true,
        };
        if ok {
            return Ok(());
        }
        let need = match self {
            Layout::Angular | Layout::MirrorBall => "a square image".to_string(),
            Layout::Faces => "square faces".to_string(),
            Layout::VCross => format!("3N×4N (e.g. {}×{})", 3 * (w / 3).max(1), 4 * (w / 3).max(1)),
            Layout::HCross => format!("4N×3N (e.g. {}×{})", 4 * (h / 3).max(1), 3 * (h / 3).max(1)),
            Layout::LatLong => unreachable!(),
        };
        Err(MapError::layout(None, format!("a {} map must be {need}, this image is {w}×{h}", self.name())))
    }
}

impl fmt::Display for Layout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Layout {
    type Err = MapError;
    fn from_str(s: &str) -> Result<Self, MapError> {
        let low = s.to_ascii_lowercase();
        Ok(match low.as_str() {
            "angular" | "probe" => Layout::Angular,
            "mirrorball" | "mirror-ball" | "sphere" => Layout::MirrorBall,
            "vcross" | "cross" => Layout::VCross,
            "hcross" => Layout::HCross,
            "faces" | "cube" => Layout::Faces,
            "latlong" | "equirect" | "equirectangular" => Layout::LatLong,
            _ => {
                return Err(MapError::Invalid(format!(
                    "unknown layout '{s}' (use angular, mirrorball, vcross, hcross, faces or latlong)"
                )))
            }
        })
    }
}

/// A cube face, in OpenGL order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    PosX = 0,
    NegX = 1,
    PosY = 2,
    NegY = 3,
    PosZ = 4,
    NegZ = 5,
}

impl CubeFace {
    pub const ALL: [CubeFace; 6] = [CubeFace::PosX, CubeFace::NegX, CubeFace::PosY, CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ];

    /// `px nx py ny pz nz`: the names a `{face}` pattern expands to.
    pub fn short_name(self) -> &'static str {
        ["px", "nx", "py", "ny", "pz", "nz"][self as usize]
    }

    /// The (unnormalized) direction of face-local `(s, t)` in [−1, 1]², s along the columns
    /// (left → right), t along the rows (top → bottom), in the OpenGL/KTX/glTF orientation.
    #[inline]
    pub fn dir(self, s: f64, t: f64) -> [f64; 3] {
        match self {
            CubeFace::PosX => [1.0, -t, -s],
            CubeFace::NegX => [-1.0, -t, s],
            CubeFace::PosY => [s, 1.0, t],
            CubeFace::NegY => [s, -1.0, -t],
            CubeFace::PosZ => [s, -t, 1.0],
            CubeFace::NegZ => [-s, -t, -1.0],
        }
    }

    /// The face a direction hits and its face-local `(s, t)` (inverse of [`CubeFace::dir`]).
    #[inline]
    pub fn from_dir(d: [f64; 3]) -> (CubeFace, f64, f64) {
        let (ax, ay, az) = (d[0].abs(), d[1].abs(), d[2].abs());
        if ax >= ay && ax >= az {
            if d[0] > 0.0 {
                (CubeFace::PosX, -d[2] / ax, -d[1] / ax)
            } else {
                (CubeFace::NegX, d[2] / ax, -d[1] / ax)
            }
        } else if ay >= az {
            if d[1] > 0.0 {
                (CubeFace::PosY, d[0] / ay, d[2] / ay)
            } else {
                (CubeFace::NegY, d[0] / ay, -d[2] / ay)
            }
        } else if d[2] > 0.0 {
            (CubeFace::PosZ, d[0] / az, -d[1] / az)
        } else {
            (CubeFace::NegZ, -d[0] / az, -d[1] / az)
        }
    }
}

/// Where a cube face sits in a cross: block column and row (in units of the face size N), and
/// whether it is stored rotated by 180° relative to the OpenGL face orientation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CrossSlot {
    pub face: CubeFace,
    pub col: usize,
    pub row: usize,
    pub rotated_180: bool,
}

const fn slot(face: CubeFace, col: usize, row: usize, rotated_180: bool) -> CrossSlot {
    CrossSlot { face, col, row, rotated_180 }
}

/// The HDR Shop vertical cross (3 blocks wide, 4 high). In the brief's notation:
/// top `(s,1,t)`, left `(−1,−t,s)`, centre `(s,−t,1)`, right `(1,−t,−s)`, bottom `(s,−1,−t)`,
/// back `(s,t,−1)` (the OpenGL −Z face turned by 180°).
pub const VCROSS_SLOTS: [CrossSlot; 6] = [
    slot(CubeFace::PosY, 1, 0, false),
    slot(CubeFace::NegX, 0, 1, false),
    slot(CubeFace::PosZ, 1, 1, false),
    slot(CubeFace::PosX, 2, 1, false),
    slot(CubeFace::NegY, 1, 2, false),
    slot(CubeFace::NegZ, 1, 3, true),
];

/// The horizontal cross (4 blocks wide, 3 high), every face in its OpenGL orientation:
/// row 0 `+Y` over `+Z`; row 1 `−X +Z +X −Z`; row 2 `−Y` under `+Z` (the layout of cmgen,
/// Babylon.js and most cube-map tools). The middle strip and the top and bottom faces join
/// seamlessly, and every face is the same as in the vertical cross except `−Z`, which the
/// vertical cross stores turned by 180°.
pub const HCROSS_SLOTS: [CrossSlot; 6] = [
    slot(CubeFace::PosY, 1, 0, false),
    slot(CubeFace::NegX, 0, 1, false),
    slot(CubeFace::PosZ, 1, 1, false),
    slot(CubeFace::PosX, 2, 1, false),
    slot(CubeFace::NegZ, 3, 1, false),
    slot(CubeFace::NegY, 1, 2, false),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detect_and_parse() {
        assert_eq!(Layout::detect(100, 100).unwrap(), Layout::Angular);
        assert_eq!(Layout::detect(768, 1024).unwrap(), Layout::VCross);
        assert_eq!(Layout::detect(1024, 768).unwrap(), Layout::HCross);
        assert_eq!(Layout::detect(256, 128).unwrap(), Layout::LatLong);
        assert!(Layout::detect(300, 100).unwrap_err().to_string().contains("--layout"));
        assert!("bogus".parse::<Layout>().unwrap_err().to_string().contains("unknown layout 'bogus'"));
        for l in Layout::ALL {
            assert_eq!(l.name().parse::<Layout>().unwrap(), l);
        }
        assert_eq!(Layout::VCross.parse_size("64").unwrap(), (192, 256));
        assert_eq!(Layout::LatLong.parse_size("300x100").unwrap(), (300, 100));
        assert!(Layout::VCross.parse_size("100x100").unwrap_err().to_string().contains("3N×4N"));
        assert!(Layout::HCross.check_size(400, 301).is_err());
        assert!(Layout::Angular.parse_size("0").is_err());
        assert!(Layout::Angular.parse_size("axb").is_err());
    }

    #[test]
    fn parse_size_applies_the_image_cap() {
        // The cap itself (2^27 pixels = 16384×8192) is accepted, anything above it is not,
        // with the one message of limits::check_image_size.
        assert_eq!(Layout::LatLong.parse_size("8192").unwrap(), (16384, 8192));
        let e = Layout::LatLong.parse_size("100000x100000").unwrap_err().to_string();
        assert!(e.contains("image size 100000×100000 is too large") && e.contains("134217728"), "{e}");
        assert!(Layout::LatLong.parse_size("8193").is_err());
        // Single N past usize::MAX / 4: saturates, then fails the cap (no wrap-around).
        let huge = (usize::MAX / 3).to_string();
        assert!(Layout::VCross.parse_size(&huge).unwrap_err().to_string().contains("too large"));
        assert!(Layout::HCross.parse_size(&usize::MAX.to_string()).unwrap_err().to_string().contains("too large"));
        // Faces: N is one face, the six count together.
        assert!(Layout::Faces.parse_size("4729").is_ok());
        assert!(Layout::Faces.parse_size("4730").unwrap_err().to_string().contains("6 images of 4730×4730"));
    }

    #[test]
    fn cube_face_inverse() {
        for f in CubeFace::ALL {
            for (s, t) in [(0.3, -0.7), (-0.99, 0.2), (0.0, 0.0), (0.5, 0.5)] {
                let d = f.dir(s, t);
                let (g, s2, t2) = CubeFace::from_dir(d);
                assert_eq!(g, f);
                assert!((s - s2).abs() < 1e-15 && (t - t2).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn crosses_match_the_brief() {
        // The vertical cross of docs/formats.md (environment-map layouts), slot by slot.
        let brief: [(usize, usize, fn(f64, f64) -> [f64; 3]); 6] = [
            (1, 0, |s, t| [s, 1.0, t]),
            (0, 1, |s, t| [-1.0, -t, s]),
            (1, 1, |s, t| [s, -t, 1.0]),
            (2, 1, |s, t| [1.0, -t, -s]),
            (1, 2, |s, t| [s, -1.0, -t]),
            (1, 3, |s, t| [s, t, -1.0]),
        ];
        for (col, row, f) in brief {
            let sl = VCROSS_SLOTS.iter().find(|sl| sl.col == col && sl.row == row).unwrap();
            for (s, t) in [(0.3, -0.7), (-0.9, 0.2)] {
                let (fs, ft) = if sl.rotated_180 { (-s, -t) } else { (s, t) };
                assert_eq!(sl.face.dir(fs, ft), f(s, t));
            }
        }
    }

    #[test]
    fn hcross_strip_is_seamless() {
        // The right edge of each face in the middle row equals the left edge of the next.
        let strip = [CubeFace::NegX, CubeFace::PosZ, CubeFace::PosX, CubeFace::NegZ, CubeFace::NegX];
        for w in strip.windows(2) {
            for t in [-0.8, 0.0, 0.6] {
                assert_eq!(w[0].dir(1.0, t), w[1].dir(-1.0, t));
            }
        }
        for s in [-0.5, 0.25] {
            assert_eq!(CubeFace::PosY.dir(s, 1.0), CubeFace::PosZ.dir(s, -1.0));
            assert_eq!(CubeFace::NegY.dir(s, -1.0), CubeFace::PosZ.dir(s, 1.0));
        }
    }
}
