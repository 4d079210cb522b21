//! NaN/Inf and negative texels. By default they are an error (naming the count and the first
//! texel); sanitizing sets a texel with a NaN or infinite channel to black, and negative channels
//! to zero. Only texels in the layout's domain are looked at (a cross's unused blocks and the
//! corners of a disc map are ignored, as they are by projection).
use crate::{EnvMap, MapError};

/// What [`sanitize`] found (and, when fixing, zeroed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SanitizeReport {
    /// Texels with at least one NaN or infinite channel.
    pub non_finite: usize,
    /// Texels (finite) with at least one negative channel.
    pub negative: usize,
}

impl SanitizeReport {
    /// The one line to tell the user what sanitizing changed (None when it changed nothing):
    /// `name` the map, `option` the switch that asked for it (`--sanitize`, `sanitize=True`).
    pub fn message(&self, name: &str, option: &str) -> Option<String> {
        (self.non_finite + self.negative > 0).then(|| {
            format!(
                "{name}: set {} NaN/infinite texel(s) to zero and clamped {} texel(s) with negative values to zero ({option})",
                self.non_finite, self.negative
            )
        })
    }
}

/// Whether every value is finite and not negative (−0.0 counts as negative here, so a row
/// holding one goes through [`sanitize`]'s exact per-texel test, which accepts it). One test of
/// the bits per value, no branches, so that it vectorizes: a finite non-negative `f32` is one
/// whose bits, as an unsigned integer, are below those of +∞ (`0x7f80_0000`); the sign bit puts
/// every negative value (and −NaN) above, +∞ and +NaN are at or above.
#[inline]
pub fn all_valid(values: &[f32]) -> bool {
    const INF_BITS: u32 = 0x7f80_0000;
    let mut chunks = values.chunks_exact(16);
    let mut bad = 0u32;
    for c in &mut chunks {
        for v in c {
            bad |= (v.to_bits() >= INF_BITS) as u32;
        }
    }
    for v in chunks.remainder() {
        bad |= (v.to_bits() >= INF_BITS) as u32;
    }
    bad == 0
}

/// Count bad texels; with `fix` zero them, without it return an error if there are any.
/// The error's `face` names the cube face (for the faces layout) so the caller can name its file.
pub fn sanitize(map: &mut EnvMap, fix: bool) -> Result<SanitizeReport, MapError> {
    let mut rep = SanitizeReport::default();
    let mut first_nf: Option<(usize, usize, usize)> = None;
    let mut first_neg: Option<(usize, usize, usize)> = None;
    let mut mask = Vec::new();
    for k in 0..map.images().len() {
        let (w, h) = (map.images()[k].width(), map.images()[k].height());
        for y in 0..h {
            // Most rows of most maps are clean: one branch-free test of the row first.
            if all_valid(map.images()[k].row(y)) {
                continue;
            }
            mask.clear();
            mask.extend((0..w).map(|x| map.in_domain(k, x, y)));
            let im = &mut map.images_mut()[k];
            for x in 0..w {
                if !mask[x] {
                    continue;
                }
                let mut p = im.get(x, y);
                if p.iter().any(|v| !v.is_finite()) {
                    rep.non_finite += 1;
                    first_nf.get_or_insert((k, x, y));
                    if fix {
                        im.set(x, y, [0.0; 3]);
                    }
                } else if p.iter().any(|v| *v < 0.0) {
                    rep.negative += 1;
                    first_neg.get_or_insert((k, x, y));
                    if fix {
                        p.iter_mut().for_each(|v| *v = v.max(0.0));
                        im.set(x, y, p);
                    }
                }
            }
        }
    }
    if !fix {
        let faces = map.layout() == crate::Layout::Faces;
        if let Some((k, x, y)) = first_nf {
            return Err(MapError::BadTexels { file: None, what: "NaN or infinite", count: rep.non_finite, first: (x, y), face: faces.then_some(k) });
        }
        if let Some((k, x, y)) = first_neg {
            return Err(MapError::BadTexels { file: None, what: "negative", count: rep.negative, first: (x, y), face: faces.then_some(k) });
        }
    }
    Ok(rep)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Image, Layout};

    #[test]
    fn reports_and_fixes() {
        let mut im = Image::new(8, 4).unwrap();
        im.data_mut().fill(1.0);
        im.set(3, 1, [f32::NAN, 0.0, 0.0]);
        im.set(5, 2, [1.0, f32::INFINITY, 0.0]);
        im.set(6, 3, [1.0, -2.0, 0.0]);
        let mut m = EnvMap::new(Layout::LatLong, im).unwrap();
        let e = sanitize(&mut m.clone(), false).unwrap_err().to_string();
        assert!(e.contains("2 texels are NaN or infinite") && e.contains("x=3, y=1") && e.contains("--sanitize"), "{e}");
        let rep = sanitize(&mut m, true).unwrap();
        assert_eq!(rep, SanitizeReport { non_finite: 2, negative: 1 });
        assert_eq!(m.images()[0].get(3, 1), [0.0; 3]);
        assert_eq!(m.images()[0].get(6, 3), [1.0, 0.0, 0.0]);
        assert_eq!(sanitize(&mut m, false).unwrap(), SanitizeReport::default());
        // Negative only.
        let mut im = Image::new(8, 4).unwrap();
        im.set(1, 0, [-1.0, 0.0, 0.0]);
        let e = sanitize(&mut EnvMap::new(Layout::LatLong, im).unwrap(), false).unwrap_err().to_string();
        assert!(e.contains("1 texel is negative"), "{e}");
    }

    #[test]
    fn ignores_texels_outside_the_domain() {
        let mut im = Image::new(6, 8).unwrap();
        im.set(0, 0, [f32::NAN; 3]); // unused block of a vertical cross
        let mut m = EnvMap::new(Layout::VCross, im).unwrap();
        assert_eq!(sanitize(&mut m, false).unwrap(), SanitizeReport::default());
        let mut im = Image::new(16, 16).unwrap();
        im.set(0, 0, [f32::NAN; 3]); // corner of an angular map
        assert!(sanitize(&mut EnvMap::new(Layout::Angular, im).unwrap(), false).is_ok());
    }
}

#[cfg(test)]
mod message_tests {
    use super::SanitizeReport;

    #[test]
    fn the_report_line_says_what_changed_and_who_asked() {
        assert_eq!(SanitizeReport::default().message("a.hdr", "--sanitize"), None);
        let r = SanitizeReport { non_finite: 2, negative: 5 };
        assert_eq!(
            r.message("a.hdr", "sanitize=True").as_deref(),
            Some("a.hdr: set 2 NaN/infinite texel(s) to zero and clamped 5 texel(s) with negative values to zero (sanitize=True)")
        );
    }
}
