//! [`EnvMap`]: an image (or six) together with the layout that maps its texels to directions.
//! Gives per-texel directions and exact solid angles, and bilinear look-up by direction.
use crate::layout::{CrossSlot, CubeFace, Layout, HCROSS_SLOTS, VCROSS_SLOTS};
use crate::solid_angle as sa;
use crate::{Image, MapError};
use std::f64::consts::PI;

/// An environment map: one image in a layout, or six cube faces.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvMap {
    layout: Layout,
    images: Vec<Image>,
    /// Face size N for the cube layouts (vcross, hcross, faces); 0 otherwise.
    n: usize,
}

#[inline]
fn normalize(d: [f64; 3]) -> [f64; 3] {
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    [d[0] / n, d[1] / n, d[2] / n]
}

impl EnvMap {
    /// Wrap one image in a layout (not [`Layout::Faces`]; see [`EnvMap::from_faces`]). The size
    /// must fit: square for angular and mirror ball, 3N×4N for vcross, 4N×3N for hcross.
    pub fn new(layout: Layout, image: Image) -> Result<Self, MapError> {
        if layout == Layout::Faces {
            return Err(MapError::layout(None, "the faces layout needs six images (--faces px,nx,py,ny,pz,nz)"));
        }
        layout.check_size(image.width(), image.height())?;
        let n = match layout {
            Layout::VCross => image.width() / 3,
            Layout::HCross => image.width() / 4,
            _ => 0,
        };
        Ok(EnvMap { layout, images: vec![image], n })
    }

    /// Wrap one image in the layout its aspect ratio implies ([`Layout::detect`]).
    pub fn detect(image: Image) -> Result<Self, MapError> {
        let layout = Layout::detect(image.width(), image.height())?;
        Self::new(layout, image)
    }

    /// Six square faces of equal size in OpenGL order `+X −X +Y −Y +Z −Z`.
    pub fn from_faces(faces: Vec<Image>) -> Result<Self, MapError> {
        if faces.len() != 6 {
            return Err(MapError::layout(None, format!("the faces layout needs 6 images, got {}", faces.len())));
        }
        let n = Self::check_faces(&faces)?;
        Ok(EnvMap { layout: Layout::Faces, images: faces, n })
    }

    /// Whether `faces` (the first of the six, or all) are square, all of the size of the first,
    /// and six of them within [`crate::limits::MAX_IMAGE_PIXELS`]; the face size. A reader of
    /// face files checks after each file, so that a wrong one stops the reading.
    pub fn check_faces(faces: &[Image]) -> Result<usize, MapError> {
        let Some(first) = faces.first() else { return Err(MapError::layout(None, "the faces layout needs 6 images, got 0")) };
        let n = first.width();
        for (k, f) in faces.iter().enumerate() {
            if f.width() != f.height() {
                return Err(MapError::layout(
                    None,
                    format!("face {} is {}×{}, but cube faces must be square", CubeFace::ALL[k].short_name(), f.width(), f.height()),
                ));
            }
            if f.width() != n {
                return Err(MapError::layout(
                    None,
                    format!(
                        "faces of unequal size: {} is {n}×{n} but {} is {}×{}",
                        CubeFace::ALL[0].short_name(),
                        CubeFace::ALL[k].short_name(),
                        f.width(),
                        f.height()
                    ),
                ));
            }
        }
        crate::limits::check_map_size(Layout::Faces, n, n)?;
        Ok(n)
    }

    /// A black map of a layout; `(w, h)` is the image size (one face's for [`Layout::Faces`]).
    pub fn blank(layout: Layout, w: usize, h: usize) -> Result<Self, MapError> {
        layout.check_size(w, h)?;
        if layout == Layout::Faces {
            let faces = (0..6).map(|_| Image::new(w, h)).collect::<Result<Vec<_>, _>>()?;
            return Self::from_faces(faces);
        }
        Self::new(layout, Image::new(w, h)?)
    }

    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Replace the images by others of the same sizes.
    pub(crate) fn with_images(&self, images: Vec<Image>) -> EnvMap {
        assert!(images.len() == self.images.len());
        assert!(images.iter().zip(&self.images).all(|(a, b)| a.width() == b.width() && a.height() == b.height()));
        EnvMap { layout: self.layout, images, n: self.n }
    }
    /// One image, or six faces in OpenGL order.
    pub fn images(&self) -> &[Image] {
        &self.images
    }
    pub fn images_mut(&mut self) -> &mut [Image] {
        &mut self.images
    }
    pub fn into_images(self) -> Vec<Image> {
        self.images
    }
    /// Width and height of the (first) image.
    pub fn size(&self) -> (usize, usize) {
        (self.images[0].width(), self.images[0].height())
    }
    /// The face size N of a cube layout.
    pub fn face_size(&self) -> Option<usize> {
        (self.n > 0).then_some(self.n)
    }
    /// Number of texels over all images (including texels outside the layout's domain).
    pub fn texel_count(&self) -> usize {
        self.images.iter().map(|im| im.width() * im.height()).sum()
    }

    fn slots(&self) -> &'static [CrossSlot; 6] {
        match self.layout {
            Layout::HCross => &HCROSS_SLOTS,
            _ => &VCROSS_SLOTS,
        }
    }

    /// The cross slot containing block (col, row), if any.
    #[inline]
    fn slot_at(&self, col: usize, row: usize) -> Option<&'static CrossSlot> {
        self.slots().iter().find(|s| s.col == col && s.row == row)
    }

    /// Whether texel `(x, y)` of image `img` has a positive solid angle (lies in the layout's
    /// domain: on a face of a cross, at least partly inside the disc of a disc map).
    pub fn in_domain(&self, img: usize, x: usize, y: usize) -> bool {
        match self.layout {
            Layout::LatLong | Layout::Faces => true,
            Layout::VCross | Layout::HCross => self.slot_at(x / self.n, y / self.n).is_some(),
            Layout::Angular | Layout::MirrorBall => disc_member(self.images[img].width(), y, x),
        }
    }

    /// Exact solid angle of texel `(x, y)` of image `img` (0 outside the domain).
    pub fn texel_solid_angle(&self, img: usize, x: usize, y: usize) -> f64 {
        let im = &self.images[img];
        match self.layout {
            Layout::LatLong => sa::latlong_row(im.width(), im.height(), y),
            Layout::Faces => sa::cube_texel(self.n, x, y),
            Layout::VCross | Layout::HCross => {
                let n = self.n;
                if self.slot_at(x / n, y / n).is_some() {
                    sa::cube_texel(n, x % n, y % n)
                } else {
                    0.0
                }
            }
            Layout::Angular | Layout::MirrorBall => disc_texel_weight(self.layout, im.width(), y, x),
        }
    }

    /// Direction and solid angle per unit texel area at continuous texel coordinates
    /// `(px, py)` (texel `(x, y)` covers `[x, x+1]×[y, y+1]`), or `None` outside the domain.
    pub fn param_dir(&self, img: usize, px: f64, py: f64) -> Option<([f64; 3], f64)> {
        let im = &self.images[img];
        let (w, h) = (im.width() as f64, im.height() as f64);
        match self.layout {
            Layout::LatLong => {
                let a = PI * (2.0 * px / w - 1.0);
                let p = PI * py / h;
                let (sp, cp) = p.sin_cos();
                let (sa_, ca) = a.sin_cos();
                Some(([sp * sa_, cp, -sp * ca], (2.0 * PI / w) * (PI / h) * sp))
            }
            Layout::Angular | Layout::MirrorBall => {
                let u = (px - 0.5 * w) / (0.5 * w);
                let v = (0.5 * h - py) / (0.5 * h);
                let r2 = u * u + v * v;
                if r2 > 1.0 {
                    return None;
                }
                let r = r2.sqrt();
                let texel_area = (2.0 / w) * (2.0 / h);
                if self.layout == Layout::Angular {
                    let theta = PI * r;
                    let (st, ct) = theta.sin_cos();
                    let sinc = if theta < 1e-8 { 1.0 } else { st / theta };
                    let (cu, cv) = if r > 0.0 { (u / r, v / r) } else { (1.0, 0.0) };
                    Some(([st * cu, st * cv, ct], texel_area * PI * PI * sinc))
                } else {
                    // r = sin(θ/2): sinθ = 2r√(1−r²), cosθ = 1 − 2r²; dω = 4 du dv.
                    let s = 2.0 * (1.0 - r2).max(0.0).sqrt();
                    Some(([u * s, v * s, 1.0 - 2.0 * r2], texel_area * 4.0))
                }
            }
            Layout::Faces => {
                let n = self.n as f64;
                let s = 2.0 * px / n - 1.0;
                let t = 2.0 * py / n - 1.0;
                let d = CubeFace::ALL[img].dir(s, t);
                Some((normalize(d), (2.0 / n).powi(2) * (1.0 + s * s + t * t).powf(-1.5)))
            }
            Layout::VCross | Layout::HCross => {
                let n = self.n;
                if px < 0.0 || py < 0.0 {
                    return None;
                }
                let (col, row) = ((px as usize / n), (py as usize / n));
                let sl = self.slot_at(col, row)?;
                let nf = n as f64;
                let s = 2.0 * (px - (col * n) as f64) / nf - 1.0;
                let t = 2.0 * (py - (row * n) as f64) / nf - 1.0;
                let (fs, ft) = if sl.rotated_180 { (-s, -t) } else { (s, t) };
                let d = sl.face.dir(fs, ft);
                Some((normalize(d), (2.0 / nf).powi(2) * (1.0 + s * s + t * t).powf(-1.5)))
            }
        }
    }

    /// The direction of texel `(x, y)`'s centre (for a disc-map texel whose centre lies outside
    /// the disc, which is not part of the map, the rim direction −z).
    #[inline]
    pub fn texel_dir(&self, img: usize, x: usize, y: usize) -> [f64; 3] {
        match self.param_dir(img, x as f64 + 0.5, y as f64 + 0.5) {
            Some((d, _)) => d,
            None => [0.0, 0.0, -1.0],
        }
    }

    /// Directions and exact solid angles of every texel of row `y` of image `img` (weights 0
    /// outside the domain, where the direction is unspecified). Both slices hold `width` values.
    pub fn row_geometry(&self, img: usize, y: usize, dirs: &mut [[f64; 3]], weights: &mut [f64]) {
        let im = &self.images[img];
        let w = im.width();
        assert!(dirs.len() == w && weights.len() == w, "row buffers must hold one value per column");
        match self.layout {
            Layout::LatLong => {
                let wt = sa::latlong_row(w, im.height(), y);
                let p = PI * (y as f64 + 0.5) / im.height() as f64;
                let (sp, cp) = p.sin_cos();
                for (x, (d, wo)) in dirs.iter_mut().zip(weights.iter_mut()).enumerate() {
                    let a = PI * (2.0 * (x as f64 + 0.5) / w as f64 - 1.0);
                    let (s_a, c_a) = a.sin_cos();
                    *d = [sp * s_a, cp, -sp * c_a];
                    *wo = wt;
                }
            }
            Layout::Angular | Layout::MirrorBall => disc_row_geometry(self.layout, w, y, dirs, weights),
            Layout::Faces => {
                cube_row_weights(self.n, y, weights);
                let face = CubeFace::ALL[img];
                let t = cube_centre(self.n, y);
                for (x, d) in dirs.iter_mut().enumerate() {
                    *d = cube_dir(face, cube_centre(self.n, x), t, false);
                }
            }
            Layout::VCross | Layout::HCross => {
                let n = self.n;
                let (block_row, b) = (y / n, y % n);
                let mut face_weights = vec![0.0; n];
                cube_row_weights(n, b, &mut face_weights);
                let t = cube_centre(n, b);
                for col in 0..w / n {
                    let (d, wo) = (&mut dirs[col * n..(col + 1) * n], &mut weights[col * n..(col + 1) * n]);
                    match self.slot_at(col, block_row) {
                        Some(sl) => {
                            wo.copy_from_slice(&face_weights);
                            for (a, da) in d.iter_mut().enumerate() {
                                *da = cube_dir(sl.face, cube_centre(n, a), t, sl.rotated_180);
                            }
                        }
                        None => {
                            wo.fill(0.0);
                            d.fill([0.0, 0.0, 1.0]);
                        }
                    }
                }
            }
        }
    }

    /// The sum of every texel's solid angle (4π up to rounding).
    pub fn total_solid_angle(&self) -> f64 {
        let mut total = 0.0;
        for (k, im) in self.images.iter().enumerate() {
            let mut d = vec![[0.0; 3]; im.width()];
            let mut wts = vec![0.0; im.width()];
            for y in 0..im.height() {
                self.row_geometry(k, y, &mut d, &mut wts);
                total += wts.iter().sum::<f64>();
            }
        }
        total
    }

    /// Bilinear look-up of the radiance in direction `dir` (unit length). Lat-long wraps in
    /// azimuth; cube layouts interpolate within the face the direction hits, clamping at the
    /// face's edges (no filtering across faces); disc maps clamp at the image border.
    pub fn lookup(&self, dir: [f64; 3]) -> [f32; 3] {
        let (x, y, z) = (dir[0], dir[1], dir[2]);
        match self.layout {
            Layout::LatLong => {
                let im = &self.images[0];
                let a = x.atan2(-z);
                let p = y.clamp(-1.0, 1.0).acos();
                let fx = (a / PI + 1.0) * 0.5 * im.width() as f64 - 0.5;
                let fy = p / PI * im.height() as f64 - 0.5;
                im.bilinear(fx, fy, true)
            }
            Layout::Angular | Layout::MirrorBall => {
                let im = &self.images[0];
                let rho = (x * x + y * y).sqrt();
                let r = if self.layout == Layout::Angular {
                    z.clamp(-1.0, 1.0).acos() / PI
                } else {
                    (0.5 * (1.0 - z)).max(0.0).sqrt()
                };
                let (u, v) = if rho > 0.0 { (r * x / rho, r * y / rho) } else { (r, 0.0) };
                let (w, h) = (im.width() as f64, im.height() as f64);
                im.bilinear((u + 1.0) * 0.5 * w - 0.5, (1.0 - v) * 0.5 * h - 0.5, false)
            }
            Layout::Faces => {
                let (f, s, t) = CubeFace::from_dir(dir);
                let im = &self.images[f as usize];
                let n = self.n as f64;
                im.bilinear((s + 1.0) * 0.5 * n - 0.5, (t + 1.0) * 0.5 * n - 0.5, false)
            }
            Layout::VCross | Layout::HCross => {
                let (f, s, t) = CubeFace::from_dir(dir);
                let sl = self.slots().iter().find(|sl| sl.face == f).expect("every face has a slot");
                let (s, t) = if sl.rotated_180 { (-s, -t) } else { (s, t) };
                let n = self.n;
                let nf = n as f64;
                let fx = ((s + 1.0) * 0.5 * nf - 0.5).clamp(0.0, nf - 1.0);
                let fy = ((t + 1.0) * 0.5 * nf - 0.5).clamp(0.0, nf - 1.0);
                bilinear_block(&self.images[0], sl.col * n, sl.row * n, n, fx, fy)
            }
        }
    }
}

/// Whether the centre of texel (row i, column j) of a `w×w` disc map lies in the disc: the
/// texels that belong to the map (the others are background, e.g. around a chrome ball).
#[inline]
pub(crate) fn disc_member(w: usize, i: usize, j: usize) -> bool {
    let half = w as f64 / 2.0;
    let u = (j as f64 + 0.5 - half) / half;
    let v = (half - i as f64 - 0.5) / half;
    u * u + v * v <= 1.0
}

/// The exact solid angle of (texel ∩ disc) of a disc layout.
#[inline]
fn disc_area(layout: Layout, w: usize, i: usize, j: usize) -> f64 {
    if layout == Layout::Angular {
        sa::angular_texel(w, i, j)
    } else {
        sa::mirrorball_texel(w, i, j)
    }
}

/// A texel whose centre is outside the disc but which overlaps it (a "sliver" texel) gives its
/// piece of the disc to the nearest member texel inward along the ray from the centre of the
/// disc through its own centre. Returns that receiver (row, column).
pub(crate) fn disc_receiver(w: usize, i: usize, j: usize) -> (usize, usize) {
    let half = w as f64 / 2.0;
    let (u, v) = ((j as f64 + 0.5 - half) / half, (half - i as f64 - 0.5) / half);
    let r = (u * u + v * v).sqrt();
    let (du, dv) = (u / r, v / r);
    let mut t = 1.0 - 1e-12;
    loop {
        let (pu, pv) = (du * t, dv * t);
        let jj = (((pu + 1.0) * half).floor() as isize).clamp(0, w as isize - 1) as usize;
        let ii = (((1.0 - pv) * half).floor() as isize).clamp(0, w as isize - 1) as usize;
        if disc_member(w, ii, jj) {
            return (ii, jj);
        }
        t -= 0.5 / half;
        if t <= 0.0 {
            // Only for the tiniest maps (w = 1): the centre texel.
            return (w / 2, w / 2);
        }
    }
}

/// Whether texel (i, j) is a sliver: not a member, but overlapping the disc.
#[inline]
pub(crate) fn disc_sliver(w: usize, i: usize, j: usize) -> bool {
    if disc_member(w, i, j) {
        return false;
    }
    let (u0, u1, v0, v1) = sa::disc_texel_rect(w, i, j);
    let near = |a: f64, b: f64| if a > 0.0 { a } else if b < 0.0 { -b } else { 0.0 };
    let (nu, nv) = (near(u0, u1), near(v0, v1));
    nu * nu + nv * nv < 1.0
}

/// Receivers lie within this many texels of their donors (in rows and columns).
pub(crate) const REACH: usize = 3;

/// The weight of one texel of a disc map (as [`disc_row_weights`] gives it).
fn disc_texel_weight(layout: Layout, w: usize, y: usize, x: usize) -> f64 {
    if !disc_member(w, y, x) {
        return 0.0;
    }
    let mut s = disc_area(layout, w, y, x);
    for i in y.saturating_sub(REACH)..=(y + REACH).min(w - 1) {
        for j in x.saturating_sub(REACH)..=(x + REACH).min(w - 1) {
            if disc_sliver(w, i, j) && disc_receiver(w, i, j) == (y, x) {
                s += disc_area(layout, w, i, j);
            }
        }
    }
    s
}

/// Solid angles of row `y` of a `w×w` disc map: each member texel gets the exact solid angle of
/// its square ∩ disc, plus the slivers of the non-member texels that give theirs to it (see
/// [`disc_receiver`]); non-members get 0. The weights sum to exactly the disc's 4π, and only
/// texels whose centre is on the sphere's image carry weight.
#[cfg(test)]
fn disc_row_weights(layout: Layout, w: usize, y: usize, out: &mut [f64]) {
    for (x, o) in out.iter_mut().enumerate() {
        *o = if disc_member(w, y, x) { disc_area(layout, w, y, x) } else { 0.0 };
    }
    let (lo, hi) = (y.saturating_sub(REACH), (y + REACH).min(w - 1));
    for i in lo..=hi {
        for j in 0..w {
            if !disc_sliver(w, i, j) {
                continue;
            }
            let (ri, rj) = disc_receiver(w, i, j);
            debug_assert!(ri.abs_diff(i) <= REACH && rj.abs_diff(j) <= REACH);
            if ri == y {
                out[rj] += disc_area(layout, w, i, j);
            }
        }
    }
}

/// Face-local coordinate (s or t, in [−1, 1]) of the centre of texel `k` of an `n`-texel side.
#[inline]
pub(crate) fn cube_centre(n: usize, k: usize) -> f64 {
    2.0 * (k as f64 + 0.5) / n as f64 - 1.0
}

/// The unit direction of face-local `(s, t)` on `face` (turned by 180° in a cross slot that is).
/// `|face.dir(s, t)|² = 1 + s² + t²` for every face: one square root.
#[inline]
fn cube_dir(face: CubeFace, s: f64, t: f64, rotated_180: bool) -> [f64; 3] {
    let (fs, ft) = if rotated_180 { (-s, -t) } else { (s, t) };
    let d = face.dir(fs, ft);
    let inv = 1.0 / (1.0 + s * s + t * t).sqrt();
    [d[0] * inv, d[1] * inv, d[2] * inv]
}

/// Exact solid angles of row `b` of an `n×n` cube face (the same for every face), `n` values.
///
/// [`sa::cube_texel`] is `A(s1,t1) − A(s0,t1) − A(s1,t0) + A(s0,t0)` with
/// `A(s,t) = atan2(s t, √(1+s²+t²))`: four arc tangents a texel. Along a row `t0, t1` are fixed,
/// so it is `D(s1) − D(s0)` with `D(s) = A(s,t1) − A(s,t0)` at the row's `n + 1` column edges,
/// and `atan a − atan b = atan((a−b)/(1+ab))` makes `D` one arc tangent:
/// `D(s) = atan2(s (t1 r0 − t0 r1), r0 r1 + s² t0 t1)`, `r_i = √(1+s²+t_i²)`, whose second
/// argument is positive (`r0 r1 ≥ 1+s² > s² |t0 t1|`). One arc tangent a texel instead of four,
/// and no cancellation of O(1) terms into an O(h²) result.
pub(crate) fn cube_row_weights(n: usize, b: usize, out: &mut [f64]) {
    let h = 2.0 / n as f64;
    let t0 = b as f64 * h - 1.0;
    let t1 = t0 + h;
    let d = |k: usize| {
        let s = k as f64 * h - 1.0;
        let (r0, r1) = ((1.0 + s * s + t0 * t0).sqrt(), (1.0 + s * s + t1 * t1).sqrt());
        let (num, den) = (s * (t1 * r0 - t0 * r1), r0 * r1 + s * s * t0 * t1);
        if n >= 16 {
            atan_small(num / den)
        } else {
            num.atan2(den)
        }
    };
    // D is odd in s and edge n−k is at −s_k: half the arc tangents (edge n/2 of an even n is
    // s = 0, D = 0).
    let first_half: Vec<f64> = (0..=n / 2).map(d).collect();
    let edge = |k: usize| if 2 * k <= n { first_half[k] } else { -first_half[n - k] };
    let mut left = edge(0);
    for (a, o) in out[..n].iter_mut().enumerate() {
        let right = edge(a + 1);
        *o = right - left;
        left = right;
    }
}

/// `atan z` for `|z| ≤ 1/8` by its series `Σ (−1)^k z^(2k+1)/(2k+1)` to k = 10 (the next term
/// is below 1e-19 of z). `D(s)` of [`cube_row_weights`] is at most the row's height `2/n` in
/// size (it is the solid angle of a strip of that height and width ≤ 1 seen at distance ≥ 1),
/// so for `n ≥ 16` its arc tangent is always in range.
#[inline(always)]
fn atan_small(z: f64) -> f64 {
    let z2 = z * z;
    let mut p = 0.0;
    for k in (0..=10).rev() {
        let c = if k % 2 == 0 { 1.0 } else { -1.0 } / (2 * k + 1) as f64;
        p = p * z2 + c;
    }
    z * p
}

/// Terms of the power series below: the next is under 1e-19 of the first on the unit disc.
const DISC_SERIES_TERMS: usize = 17;

/// `π^p / q!` in f64 (for the series coefficients).
fn pi_pow_over_factorial(p: i32, q: u32) -> f64 {
    let mut v = PI.powi(p);
    for k in 2..=q {
        v /= k as f64;
    }
    v
}

/// The angular map's direction at `(u, v)` (r = √(u²+v²) ≤ 1, θ = π r) without a square root
/// or a sine: `(u · sin(πr)/r, v · sin(πr)/r, cos(πr))`, both even functions of r and so power
/// series in `ρ = r²`: `sin(πr)/r = Σ (−1)^k π^(2k+1) ρ^k / (2k+1)!`,
/// `cos(πr) = Σ (−1)^k π^(2k) ρ^k / (2k)!` (17 terms: the next is below 1e-19 at ρ = 1).
struct AngularDirSeries {
    sinc: [f64; DISC_SERIES_TERMS],
    cos: [f64; DISC_SERIES_TERMS],
}

impl AngularDirSeries {
    /// The coefficients, computed once.
    fn get() -> &'static Self {
        static SERIES: std::sync::OnceLock<AngularDirSeries> = std::sync::OnceLock::new();
        SERIES.get_or_init(Self::new)
    }
    fn new() -> Self {
        let sign = |k: usize| if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        AngularDirSeries {
            sinc: std::array::from_fn(|k| sign(k) * pi_pow_over_factorial(2 * k as i32 + 1, 2 * k as u32 + 1)),
            cos: std::array::from_fn(|k| sign(k) * pi_pow_over_factorial(2 * k as i32, 2 * k as u32)),
        }
    }
    /// With `FMA` the Horner steps are fused multiply-adds (only where the CPU has them: the
    /// portable `mul_add` is a library call).
    #[inline(always)]
    fn dir<const FMA: bool>(&self, u: f64, v: f64) -> [f64; 3] {
        let rho = u * u + v * v;
        let (mut s, mut c) = (0.0f64, 0.0f64);
        for k in (0..DISC_SERIES_TERMS).rev() {
            (s, c) = if FMA {
                (s.mul_add(rho, self.sinc[k]), c.mul_add(rho, self.cos[k]))
            } else {
                (s * rho + self.sinc[k], c * rho + self.cos[k])
            };
        }
        [u * s, v * s, c]
    }
}

/// The solid angle of a texel of an angular map that lies wholly inside the disc, exactly
/// (to rounding) and without [`sa::angular_rect`]'s 16 sines: the Jacobian `π sin(πr)/r` is
/// `Σ_k c_k ρ^k`, `c_k = (−1)^k π^(2k+2)/(2k+1)!`, `ρ = u² + v²`, and
/// `∫∫ (u²+v²)^k = Σ_m C(k,m) U_m V_(k−m)` with the moments `U_m = ∫ u^(2m) du`,
/// `V_n = ∫ v^(2n) dv` over the texel's sides. So the solid angle is `Σ_m U_m b_m` with
/// `b_m = Σ_n c_(m+n) C(m+n, m) V_n` fixed along a row ([`AngularRow::new`]), evaluated as
/// the difference of an antiderivative at the texel's edges ([`AngularRow::antiderivative`]).
struct AngularRow {
    /// `b'_m = b_m / (2m+1)`: the column integral is `Σ_m b'_m (u1^(2m+1) − u0^(2m+1))`.
    b: [f64; DISC_SERIES_TERMS],
}

impl AngularRow {
    fn new(v0: f64, v1: f64) -> Self {
        const K: usize = DISC_SERIES_TERMS;
        static JACOBIAN: std::sync::OnceLock<[f64; K]> = std::sync::OnceLock::new();
        let c = JACOBIAN.get_or_init(|| {
            let sign = |k: usize| if k.is_multiple_of(2) { 1.0 } else { -1.0 };
            std::array::from_fn(|k| sign(k) * pi_pow_over_factorial(2 * k as i32 + 2, 2 * k as u32 + 1))
        });
        // V_n = (v1^(2n+1) − v0^(2n+1)) / (2n+1).
        let mut vn = [0.0; K];
        let (mut p0, mut p1) = (v0, v1);
        for (n, o) in vn.iter_mut().enumerate() {
            *o = (p1 - p0) / (2 * n + 1) as f64;
            p0 *= v0 * v0;
            p1 *= v1 * v1;
        }
        let mut b = [0.0; K];
        for (m, bm) in b.iter_mut().enumerate() {
            let mut binom = 1.0; // C(m+n, m), n = 0
            let mut s = 0.0;
            for n in 0..K - m {
                s += c[m + n] * binom * vn[n];
                binom = binom * (m + n + 1) as f64 / (n + 1) as f64;
            }
            *bm = s / (2 * m + 1) as f64;
        }
        AngularRow { b }
    }
    /// `F(u) = Σ_m b'_m u^(2m+1)` (Horner in u²): the antiderivative along the row, so that a
    /// texel's solid angle is `F(u1) − F(u0)`, one evaluation per column edge.
    #[inline(always)]
    fn antiderivative<const FMA: bool>(&self, u: f64) -> f64 {
        let q = u * u;
        let mut s = 0.0f64;
        for &bm in self.b.iter().rev() {
            s = if FMA { s.mul_add(q, bm) } else { s * q + bm };
        }
        u * s
    }
}

/// Whether the CPU has AVX2 and FMA (looked up once).
#[cfg(target_arch = "x86_64")]
pub(crate) fn has_avx2_fma() -> bool {
    static HAS: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *HAS.get_or_init(|| std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma"))
}

/// The series solid angle and direction of every texel `x ≥ from` of an angular-map row (texels
/// outside the disc or cut by the rim get values their caller replaces; those left of `from`
/// are not written).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn angular_row_series<const FMA: bool>(
    row: &AngularRow,
    u_edge0: f64,
    du: f64,
    half: f64,
    v: f64,
    from: usize,
    weights: &mut [f64],
    dirs: &mut [[f64; 3]],
) {
    let series = AngularDirSeries::get();
    let w = weights.len();
    // F at the column edges from..=w, then differences (the cancellation costs ~eps/h
    // relative, as the per-term differences of the moments did).
    // A plain indexed loop (not an iterator's collect, which is a separate function compiled
    // without this function's AVX2/FMA): the edges' Horner chains vectorize.
    let mut edges = vec![0.0; w + 1 - from];
    for (k, e) in edges.iter_mut().enumerate() {
        *e = row.antiderivative::<FMA>(u_edge0 + (from + k) as f64 * du);
    }
    for (wo, e) in weights[from..].iter_mut().zip(edges.windows(2)) {
        *wo = e[1] - e[0];
    }
    // Directions: column w−1−x has −u (exactly) and the same series values; evaluate the right
    // half (and the middle column of an odd width) and mirror.
    let right = (w / 2).max(from);
    for (x, d) in dirs.iter_mut().enumerate().skip(right) {
        *d = series.dir::<FMA>((x as f64 + 0.5 - half) / half, v);
    }
    for x in right..w {
        if w - 1 - x >= from {
            let d = dirs[x];
            dirs[w - 1 - x] = [-d[0], d[1], d[2]];
        }
    }
}

/// [`angular_row_series`] compiled for AVX2 and FMA (the series' multiply-adds, four texels at
/// a time).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::too_many_arguments)]
unsafe fn angular_row_series_avx2(
    row: &AngularRow,
    u_edge0: f64,
    du: f64,
    half: f64,
    v: f64,
    from: usize,
    weights: &mut [f64],
    dirs: &mut [[f64; 3]],
) {
    angular_row_series::<true>(row, u_edge0, du, half, v, from, weights, dirs)
}

/// The columns of row `i` of a `w×w` disc map that may be slivers ([`disc_sliver`]): those
/// whose centre is outside the disc (|u_c| beyond the row's chord) but within half a texel of
/// the disc's extent over the row's height, with a column of margin each way (the exact test
/// decides). One or two ranges of columns, a few texels each except near the poles of the disc.
fn sliver_candidates(w: usize, i: usize) -> Vec<std::ops::RangeInclusive<usize>> {
    let half = w as f64 / 2.0;
    let h = 1.0 / half;
    let (v1, v0) = (1.0 - i as f64 * h, 1.0 - (i + 1) as f64 * h);
    let vc = 0.5 * (v0 + v1);
    let nv = if v0 > 0.0 { v0 } else if v1 < 0.0 { -v1 } else { 0.0 };
    if nv >= 1.0 {
        return Vec::new();
    }
    let u_overlap = (1.0 - nv * nv).sqrt() + 0.5 * h;
    let u_member = if vc * vc < 1.0 { (1.0 - vc * vc).sqrt() } else { 0.0 };
    // Column of centre u_c: j = u_c·half + half − 0.5.
    let col = |u: f64| u * half + half - 0.5;
    let lo = (col(u_member).floor() - 1.0).max(0.0) as usize;
    let hi = ((col(u_overlap).ceil() + 1.0) as usize).min(w - 1);
    if lo > hi {
        return Vec::new();
    }
    // Mirrored on the left: columns w−1−hi ..= w−1−lo.
    let (llo, lhi) = (w - 1 - hi, w - 1 - lo);
    if lhi + 1 >= lo {
        vec![llo.min(lo)..=hi.max(lhi)]
    } else {
        vec![llo..=lhi, lo..=hi]
    }
}

/// Directions and solid angles of row `y` of a `w×w` disc map (as [`disc_row_weights`] and
/// [`EnvMap::texel_dir`] give them, to rounding), without their per-texel transcendentals:
/// texels wholly inside the disc take [`AngularRow`] (angular) or `4 du dv` (mirror ball, an
/// equal-area map), the few cut by the rim the exact [`disc_area`]; slivers are looked for only
/// near the rim ([`sliver_candidates`]); directions come from [`AngularDirSeries`] (angular) or
/// `(u s, v s, 1 − 2ρ)`, `s = 2√(1−ρ)` (mirror ball).
pub(crate) fn disc_row_geometry(layout: Layout, w: usize, y: usize, dirs: &mut [[f64; 3]], weights: &mut [f64]) {
    disc_row_geometry_from(layout, w, y, 0, dirs, weights)
}

/// [`disc_row_geometry`] for the columns `x ≥ from` only (the others are not written): the
/// right half of a row, whose left half is its mirror image (`project_symmetric`).
pub(crate) fn disc_row_geometry_from(layout: Layout, w: usize, y: usize, from: usize, dirs: &mut [[f64; 3]], weights: &mut [f64]) {
    let half = w as f64 / 2.0;
    let (u_edge0, _, v0, v1) = sa::disc_texel_rect(w, y, 0);
    let du = 2.0 / w as f64;
    let fv = v0.abs().max(v1.abs());
    let v = (half - y as f64 - 0.5) / half;
    // Every texel of the row first, branch-free (so that the loops vectorize and the texels'
    // series interleave), then the texels outside the disc and those the rim cuts are fixed.
    if layout == Layout::Angular {
        let row = AngularRow::new(v0, v1);
        #[cfg(target_arch = "x86_64")]
        if has_avx2_fma() {
            // SAFETY: the CPU has AVX2 and FMA (checked at run time).
            unsafe { angular_row_series_avx2(&row, u_edge0, du, half, v, from, weights, dirs) };
        } else {
            angular_row_series::<false>(&row, u_edge0, du, half, v, from, weights, dirs);
        }
        #[cfg(not(target_arch = "x86_64"))]
        angular_row_series::<false>(&row, u_edge0, du, half, v, from, weights, dirs);
    } else {
        for (x, (wo, d)) in weights.iter_mut().zip(dirs.iter_mut()).enumerate().skip(from) {
            let u0 = u_edge0 + x as f64 * du;
            *wo = 4.0 * ((u0 + du) - u0) * (v1 - v0);
            let u = (x as f64 + 0.5 - half) / half;
            let r2 = u * u + v * v;
            let s = 2.0 * (1.0 - r2).max(0.0).sqrt();
            *d = [u * s, v * s, 1.0 - 2.0 * r2];
        }
    }
    for x in from..w {
        if !disc_member(w, y, x) {
            weights[x] = 0.0;
            dirs[x] = [0.0, 0.0, 1.0];
            continue;
        }
        let u0 = u_edge0 + x as f64 * du;
        let fu = u0.abs().max((u0 + du).abs());
        if fu * fu + fv * fv > 1.0 {
            weights[x] = disc_area(layout, w, y, x);
        }
    }
    // Slivers of the rows within reach give their pieces to receivers in this row.
    let (lo, hi) = (y.saturating_sub(REACH), (y + REACH).min(w - 1));
    for i in lo..=hi {
        for range in sliver_candidates(w, i) {
            for j in range {
                // Receivers are within REACH columns of their donors.
                if j + REACH < from || !disc_sliver(w, i, j) {
                    continue;
                }
                let (ri, rj) = disc_receiver(w, i, j);
                if ri == y && rj >= from {
                    weights[rj] += disc_area(layout, w, i, j);
                }
            }
        }
    }
}

/// Bilinear interpolation inside the `n×n` block at `(x0, y0)`, at block coordinates
/// `(fx, fy)` already clamped to `[0, n−1]`.
#[inline]
fn bilinear_block(im: &Image, x0: usize, y0: usize, n: usize, fx: f64, fy: f64) -> [f32; 3] {
    let (xa, ya) = (fx.floor() as usize, fy.floor() as usize);
    let (xb, yb) = ((xa + 1).min(n - 1), (ya + 1).min(n - 1));
    let (ax, ay) = ((fx - xa as f64) as f32, (fy - ya as f64) as f32);
    let p = |x: usize, y: usize| im.get(x0 + x, y0 + y);
    let (a, b, c, d) = (p(xa, ya), p(xb, ya), p(xa, yb), p(xb, yb));
    crate::image::mix_bilinear(a, b, c, d, ax, ay)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn maps(size: usize) -> Vec<EnvMap> {
        let mut v = Vec::new();
        for layout in Layout::ALL {
            let (w, h) = layout.parse_size(&size.to_string()).unwrap();
            v.push(EnvMap::blank(layout, w, h).unwrap());
        }
        v
    }

    #[test]
    fn solid_angles_sum_to_4pi() {
        for size in [1, 2, 3, 7, 16, 33, 64, 100, 256] {
            for m in maps(size) {
                let s = m.total_solid_angle();
                let rel = (s - 4.0 * PI).abs() / (4.0 * PI);
                // Exact formulas: rounding only, except the angular map's Gauss rule on the few
                // huge texels of tiny maps (1.6e-8 at 3×3).
                let tol = if size < 16 { 1e-7 } else { 1e-12 };
                if size >= 100 {
                    eprintln!("{} {size}: relative error of Σ Δω = {rel:.2e}", m.layout());
                }
                assert!(rel < tol, "{} at {size}: {s} (rel {rel:e})", m.layout());
            }
        }
    }

    #[test]
    fn fast_row_geometry_equals_the_per_texel_formulas() {
        // row_geometry's row-wise paths (one arc tangent a cube texel, the angular map's series,
        // slivers searched near the rim only) against the per-texel definitions
        // (texel_solid_angle: four arc tangents a cube texel, a 4×4 Gauss–Legendre rule or the
        // ray integral a disc texel; texel_dir: sin_cos), every texel, odd and even sizes.
        for size in [1, 2, 3, 5, 8, 16, 33, 64, 101, 256] {
            for m in maps(size) {
                let mut worst = (0.0f64, 0.0f64);
                for (k, im) in m.images().iter().enumerate() {
                    let w = im.width();
                    let (mut d, mut wt) = (vec![[0.0; 3]; w], vec![0.0; w]);
                    let mut disc = vec![0.0; w];
                    for y in 0..im.height() {
                        m.row_geometry(k, y, &mut d, &mut wt);
                        if matches!(m.layout(), Layout::Angular | Layout::MirrorBall) {
                            disc_row_weights(m.layout(), w, y, &mut disc);
                        }
                        for x in 0..w {
                            let want = m.texel_solid_angle(k, x, y);
                            assert_eq!(wt[x] > 0.0, want > 0.0, "{} {size} ({x},{y})", m.layout());
                            if matches!(m.layout(), Layout::Angular | Layout::MirrorBall) {
                                assert!((disc[x] - want).abs() <= 1e-15 * want.max(1e-300) + 1e-300 || disc[x] == want);
                            }
                            if want > 0.0 {
                                worst.0 = worst.0.max((wt[x] - want).abs() / want);
                                let e = m.texel_dir(k, x, y);
                                worst.1 = worst.1.max((0..3).map(|c| (d[x][c] - e[c]).abs()).fold(0.0, f64::max));
                            }
                        }
                    }
                }
                // Solid angles to 1e-9 relative (the cube's old four-term form loses ~eps/h² to
                // cancellation; the disc's 4×4 Gauss rule is good to ~1e-13, except on the few
                // huge texels of tiny maps: 5e-8 at 3×3, where the series is the exact one),
                // directions to 1e-14.
                let tol = if size < 16 { 1e-7 } else { 1e-9 };
                if size >= 100 {
                    eprintln!("{} {size}: weights {:.1e}, directions {:.1e}", m.layout(), worst.0, worst.1);
                }
                assert!(worst.0 < tol && worst.1 < 1e-14, "{} at {size}: weights {:.1e}, directions {:.1e}", m.layout(), worst.0, worst.1);
            }
        }
    }

    #[test]
    fn the_portable_angular_series_equals_the_fma_one() {
        // CI machines without AVX2/FMA run the portable build of the series; this machine runs
        // the fused one in row_geometry, so both are compared here on every row of two maps.
        for w in [37usize, 256] {
            let half = w as f64 / 2.0;
            let du = 2.0 / w as f64;
            for y in 0..w {
                let (u_edge0, _, v0, v1) = sa::disc_texel_rect(w, y, 0);
                let v = (half - y as f64 - 0.5) / half;
                let row = AngularRow::new(v0, v1);
                let (mut wa, mut da) = (vec![0.0; w], vec![[0.0; 3]; w]);
                let (mut wb, mut db) = (vec![0.0; w], vec![[0.0; 3]; w]);
                angular_row_series::<false>(&row, u_edge0, du, half, v, 0, &mut wa, &mut da);
                angular_row_series::<true>(&row, u_edge0, du, half, v, 0, &mut wb, &mut db);
                for x in 0..w {
                    if disc_member(w, y, x) {
                        // The edge differences cancel to ~eps/h relative, more where the
                        // Jacobian is small near the rim (6e-11 seen): the tolerance of the
                        // comparison with the exact rule.
                        assert!((wa[x] - wb[x]).abs() <= 1e-9 * wa[x].abs(), "w {w} ({x},{y}): {} vs {}", wa[x], wb[x]);
                        assert!((0..3).all(|c| (da[x][c] - db[x][c]).abs() < 1e-14), "w {w} ({x},{y})");
                    }
                }
            }
        }
    }

    #[test]
    fn brief_point_rule_for_the_angular_map_is_close() {
        // The brief's per-texel formula (2π/w)² sinθ/θ at the centre, for comparison.
        for w in [64usize, 256, 1000] {
            let mut s = 0.0;
            for i in 0..w {
                for j in 0..w {
                    s += sa::angular_texel_point_rule(w, i, j);
                }
            }
            let rel = (s - 4.0 * PI).abs() / (4.0 * PI);
            assert!(rel < 2e-3, "w {w}: rel {rel:e}");
        }
    }

    #[test]
    fn texel_dirs_are_unit_and_lookup_inverts_them() {
        for m in maps(8) {
            for (k, im) in m.images().iter().enumerate() {
                let mut blank = m.clone();
                // Mark texel (x, y) of image k and look it up by its own direction.
                for y in 0..im.height() {
                    for x in 0..im.width() {
                        if m.texel_solid_angle(k, x, y) <= 0.0 {
                            continue;
                        }
                        let d = m.texel_dir(k, x, y);
                        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                        assert!((n - 1.0).abs() < 1e-12);
                        let (u, v) = if let Some((_, _)) = m.param_dir(k, x as f64 + 0.5, y as f64 + 0.5) { (x, y) } else { continue };
                        blank.images_mut()[k].set(u, v, [1.0, 2.0, 3.0]);
                        let got = blank.lookup(d);
                        assert!((got[0] - 1.0).abs() < 1e-5 && (got[2] - 3.0).abs() < 1e-5, "{} img {k} ({x},{y}): {got:?}", m.layout());
                        blank.images_mut()[k].set(u, v, [0.0; 3]);
                    }
                }
            }
        }
    }

    #[test]
    fn layout_errors() {
        let e = EnvMap::new(Layout::VCross, Image::new(100, 100).unwrap()).unwrap_err().to_string();
        assert!(e.contains("3N×4N"), "{e}");
        let e = EnvMap::new(Layout::Angular, Image::new(100, 50).unwrap()).unwrap_err().to_string();
        assert!(e.contains("square"), "{e}");
        let mut faces: Vec<Image> = (0..6).map(|_| Image::new(8, 8).unwrap()).collect();
        faces[3] = Image::new(9, 9).unwrap();
        let e = EnvMap::from_faces(faces).unwrap_err().to_string();
        assert!(e.contains("unequal") && e.contains("ny"), "{e}");
        assert!(EnvMap::from_faces(vec![Image::new(2, 2).unwrap()]).is_err());
        assert!(EnvMap::new(Layout::Faces, Image::new(2, 2).unwrap()).is_err());
    }

    #[test]
    fn param_jacobian_integrates_to_4pi() {
        // The continuous Jacobian of param_dir, midpoint rule on a fine grid.
        for m in maps(4) {
            let mut s = 0.0;
            let k = 64;
            for (img, im) in m.images().iter().enumerate() {
                for y in 0..im.height() * k {
                    for x in 0..im.width() * k {
                        let (px, py) = ((x as f64 + 0.5) / k as f64, (y as f64 + 0.5) / k as f64);
                        if let Some((_, j)) = m.param_dir(img, px, py) {
                            s += j / (k * k) as f64;
                        }
                    }
                }
            }
            assert!((s - 4.0 * PI).abs() < 2e-3 * 4.0 * PI, "{}: {s}", m.layout());
        }
    }
}
