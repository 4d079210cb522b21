//! Figure labels (colour-bar ticks and measures, panel titles): antialiased text drawn into
//! linear RGB images with the `ab_glyph` rasterizer from an embedded font, `assets/fonts/
//! label-sans.ttf` (29.8 KB: DejaVu Sans cut down to ASCII, Latin-1 signs, superscripts, Greek and
//! a few operators; provenance and licence in `assets/fonts/SOURCES.md`).
//!
//! Sizes are in pixels: `px` is the height of a line, from the ascender line to the descender
//! line (`ab_glyph`'s `PxScale`; DejaVu Sans's em is 2048/2384 of it, so capitals are about
//! 0.61 `px` tall). A line's box is [`text_height`] pixels tall from its top (the ascender line)
//! and [`text_width`] (the advance) wide. Characters the font lacks draw as its empty box
//! (`.notdef`).
//!
//! This replaced a 5×7 bitmap font of 19 characters (digits and a few signs): the labels need
//! letters, Greek and superscripts for their units. `bench/libcmp/run.sh` measures both
//! (BENCHMARKS.md, "Libraries against hand-written code").
use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use shlight_maps::Image;
use std::sync::OnceLock;

/// The embedded font file.
const LABEL_FONT: &[u8] = include_bytes!("../assets/fonts/label-sans.ttf");

/// The parsed font (parsed once; `ab_glyph` reads its tables in place).
fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(LABEL_FONT).expect("the embedded label font parses (tested)"))
}

/// The pen positions (x of each glyph's origin, in pixels from the text's left edge) and the
/// total advance: horizontal advances plus kerning.
fn layout(text: &str, px: f32) -> (Vec<(ab_glyph::GlyphId, f32)>, f32) {
    let f = font().as_scaled(PxScale::from(px));
    let mut x = 0.0f32;
    let mut prev = None;
    let mut out = Vec::with_capacity(text.len());
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            x += f.kern(p, id);
        }
        out.push((id, x));
        x += f.h_advance(id);
        prev = Some(id);
    }
    (out, x)
}

/// Width in pixels of `text` at `px` (its advance, rounded up).
pub fn text_width(text: &str, px: f32) -> usize {
    layout(text, px).1.ceil() as usize
}

/// Height in pixels of a line at `px`: ascender to descender, rounded up.
pub fn text_height(px: f32) -> usize {
    let f = font().as_scaled(PxScale::from(px));
    (f.ascent() - f.descent()).ceil() as usize
}

/// The text's coverage (0 to 1) on a `text_width × text_height` grid, row-major: what
/// [`draw_text`] blends. Pixels of glyphs that reach past the box (a few italic-like overhangs)
/// are dropped, so nothing is drawn outside the box the two functions report.
pub fn coverage(text: &str, px: f32) -> (usize, usize, Vec<f32>) {
    let (glyphs, advance) = layout(text, px);
    let (w, h) = (advance.ceil() as usize, text_height(px));
    let mut cov = vec![0.0f32; w * h];
    let scaled = font().as_scaled(PxScale::from(px));
    let ascent = scaled.ascent();
    for (id, x) in glyphs {
        let glyph = id.with_scale_and_position(PxScale::from(px), point(x, ascent));
        if let Some(outline) = font().outline_glyph(glyph) {
            let b = outline.px_bounds();
            outline.draw(|gx, gy, c| {
                let (x, y) = (b.min.x as i64 + gx as i64, b.min.y as i64 + gy as i64);
                if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h {
                    let k = y as usize * w + x as usize;
                    cov[k] = (cov[k] + c).min(1.0);
                }
            });
        }
    }
    (w, h, cov)
}

/// Blend `rgb` (linear) into `img` with weight `alpha` at `(x, y)`, skipping pixels outside.
fn blend(img: &mut Image, x: usize, y: usize, rgb: [f32; 3], alpha: f32) {
    if alpha <= 0.0 || x >= img.width() || y >= img.height() {
        return;
    }
    let p = img.get(x, y);
    img.set(x, y, [0, 1, 2].map(|c| p[c] * (1.0 - alpha) + rgb[c] * alpha));
}

/// Draw `text` with the top-left corner of its box at `(x0, y0)` in colour `rgb` (linear),
/// antialiased (coverage-weighted blend with what is there); pixels outside the image are
/// skipped.
pub fn draw_text(img: &mut Image, x0: usize, y0: usize, text: &str, px: f32, rgb: [f32; 3]) {
    let (w, h, cov) = coverage(text, px);
    for y in 0..h {
        for x in 0..w {
            blend(img, x0 + x, y0 + y, rgb, cov[y * w + x]);
        }
    }
}

/// Draw `text` turned a quarter turn counter-clockwise (reading bottom to top, as the label of a
/// vertical axis): its box is `text_height` wide and `text_width` tall, top-left at `(x0, y0)`.
pub fn draw_text_vertical(img: &mut Image, x0: usize, y0: usize, text: &str, px: f32, rgb: [f32; 3]) {
    let (w, h, cov) = coverage(text, px);
    // Text pixel (u, v) (u along the line, v down) lands at column v, row w − 1 − u.
    for v in 0..h {
        for u in 0..w {
            blend(img, x0 + v, y0 + (w - 1 - u), rgb, cov[v * w + u]);
        }
    }
}

/// The largest size in `[min_px, max_px]` (whole pixels) at which `text` is at most `width`
/// pixels wide, or `None` when it is wider even at `min_px`.
pub fn fit_px(text: &str, width: usize, min_px: f32, max_px: f32) -> Option<f32> {
    let mut px = max_px.floor();
    while px >= min_px {
        if text_width(text, px) <= width {
            return Some(px);
        }
        px -= 1.0;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lit(img: &Image) -> Vec<(usize, usize)> {
        let mut v = Vec::new();
        for y in 0..img.height() {
            for x in 0..img.width() {
                if img.get(x, y)[0] > 0.0 {
                    v.push((x, y));
                }
            }
        }
        v
    }

    #[test]
    fn draws_inside_the_box_it_reports() {
        let mut img = Image::new(120, 30).unwrap();
        let t = "10.5% rel. error (W sr⁻¹ m⁻²) |Δ|";
        let px = 9.0;
        draw_text(&mut img, 2, 3, t, px, [1.0; 3]);
        let (tw, th) = (text_width(t, px), text_height(px));
        // PxScale is the ascender-to-descender height.
        assert_eq!(th, px as usize);
        let on = lit(&img);
        assert!(on.len() > 100, "{}", on.len());
        for &(x, y) in &on {
            assert!((2..2 + tw).contains(&x) && (3..3 + th).contains(&y), "({x}, {y}) outside {tw}×{th}");
        }
        // Antialiased: partial coverage exists, and coverage never exceeds the colour.
        let partial = on.iter().filter(|&&(x, y)| img.get(x, y)[0] < 0.99).count();
        assert!(partial > on.len() / 4, "{partial} of {}", on.len());
        // Every character of the string has a glyph (none falls back to .notdef).
        for c in t.chars().filter(|c| *c != ' ') {
            assert_ne!(font().glyph_id(c).0, 0, "{c}");
        }
        // Off the edge: clipped, no panic.
        draw_text(&mut img, 115, 25, "88", 20.0, [1.0; 3]);
    }

    #[test]
    fn widths_add_up_and_grow_with_size() {
        // DejaVu Sans's hhea table: ascender 1901, descender −483 units, so 20 px is 2384 units;
        // the digits advance 1303 units each (hmtx, read with fontTools).
        let w = layout("0000", 20.0).1;
        assert!((w - 4.0 * 1303.0 / 2384.0 * 20.0).abs() < 1e-3, "{w}");
        assert!(text_width("relative error", 12.0) > text_width("relative error", 9.0));
        assert_eq!(text_width("", 12.0), 0);
        assert_eq!(fit_px("relative error", 10_000, 6.0, 14.0), Some(14.0));
        let need = text_width("relative error", 10.0);
        assert_eq!(fit_px("relative error", need, 6.0, 14.0), Some(10.0));
        assert_eq!(fit_px("relative error", 3, 6.0, 14.0), None);
    }

    #[test]
    fn vertical_text_is_the_horizontal_text_turned() {
        let (t, px) = ("0.5%", 10.0);
        let (w, h) = (text_width(t, px), text_height(px));
        let mut a = Image::new(w, h).unwrap();
        draw_text(&mut a, 0, 0, t, px, [1.0; 3]);
        let mut b = Image::new(h, w).unwrap();
        draw_text_vertical(&mut b, 0, 0, t, px, [1.0; 3]);
        for v in 0..h {
            for u in 0..w {
                assert_eq!(a.get(u, v), b.get(v, w - 1 - u));
            }
        }
    }
}
