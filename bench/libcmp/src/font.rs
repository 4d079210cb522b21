//! Figure labels (issue 16, item 7): the 5×7 bitmap font shlight drew colour-bar labels with until
//! the switch (crates/render/src/font.rs at commit 46930de, copied here by run.sh as
//! ours_font_bitmap.rs) against the ab_glyph text of crates/render/src/font.rs (copied as
//! ours_font_ab.rs, with its embedded DejaVu Sans subset). Both draw into the same minimal image.

/// The one type both fonts draw into (what they use of shlight_maps::Image).
pub mod image {
    pub struct Image { w: usize, h: usize, data: Vec<f32> }
    impl Image {
        pub fn new(w: usize, h: usize) -> Result<Image, ()> { Ok(Image { w, h, data: vec![0.0; 3 * w * h] }) }
        pub fn width(&self) -> usize { self.w }
        pub fn height(&self) -> usize { self.h }
        pub fn get(&self, x: usize, y: usize) -> [f32; 3] { let k = 3 * (y * self.w + x); [self.data[k], self.data[k + 1], self.data[k + 2]] }
        pub fn set(&mut self, x: usize, y: usize, v: [f32; 3]) { let k = 3 * (y * self.w + x); self.data[k..k + 3].copy_from_slice(&v); }
        pub fn clear(&mut self) { self.data.iter_mut().for_each(|v| *v = 0.0); }
        /// (pixels with ink, pixels with partial ink 0 < v < 1) in channel 0.
        pub fn ink(&self) -> (usize, usize) {
            let on = self.data.iter().step_by(3).filter(|&&v| v > 0.0).count();
            let part = self.data.iter().step_by(3).filter(|&&v| v > 0.0 && v < 0.999).count();
            (on, part)
        }
    }
}

#[allow(dead_code)]
#[path = "ours_font_bitmap.rs"]
mod bitmap;
#[allow(dead_code)]
#[path = "ours_font_ab.rs"]
mod ab;

use image::Image;

/// The labels of a 256² heat map's colour bar: three ticks and the measure.
const TICKS: [&str; 3] = ["25%", "12.5%", "0%"];
const MEASURE: &str = "relative error of luminance";

pub fn run(time: &dyn Fn(&mut dyn FnMut(), f64) -> f64) {
    println!("\nFigure labels (a 256² heat map's colour bar: ticks 25% 12.5% 0% and \"{MEASURE}\")");
    // Digits ~14 px tall in both: the bitmap at scale 2 (7 rows × 2); ab_glyph's digits are
    // 1493/2384 of its line height (DejaVu Sans), so a 22 px line.
    let (scale, px) = (2usize, 22.0f32);
    let mut img = Image::new(400, 300).unwrap();
    // White (1.0), so that partial coverage is what is below 1.
    let draw_bitmap = |img: &mut Image, with_measure: bool| {
        for (k, t) in TICKS.iter().enumerate() { bitmap::draw_text(img, 10, 10 + 40 * k, t, scale, [1.0; 3]); }
        if with_measure { bitmap::draw_text(img, 10, 200, MEASURE, scale, [1.0; 3]); }
    };
    let draw_ab = |img: &mut Image, with_measure: bool| {
        for (k, t) in TICKS.iter().enumerate() { ab::draw_text(img, 10, 10 + 40 * k, t, px, [1.0; 3]); }
        if with_measure { ab::draw_text_vertical(img, 300, 10, MEASURE, px, [1.0; 3]); }
    };
    let t_b = time(&mut || draw_bitmap(&mut img, false), 0.3);
    let t_a = time(&mut || draw_ab(&mut img, false), 0.3);
    let t_bm = time(&mut || draw_bitmap(&mut img, true), 0.3);
    let t_am = time(&mut || draw_ab(&mut img, true), 0.3);
    img.clear(); draw_bitmap(&mut img, false); let (ink_b, part_b) = img.ink();
    img.clear(); draw_ab(&mut img, false); let (ink_a, part_a) = img.ink();
    let glyphs_b = (0u32..0x3000).filter_map(char::from_u32).filter(|c| bitmap_has(*c)).count();
    println!("{:>28} {:>12} {:>12} {:>8}", "", "bitmap", "ab_glyph", "ratio");
    println!("{:>28} {:>12.2} {:>12.2} {:>8.2}", "3 tick labels, us", t_b * 1e6, t_a * 1e6, t_a / t_b);
    println!("{:>28} {:>12.2} {:>12.2} {:>8.2}", "ticks + measure, us", t_bm * 1e6, t_am * 1e6, t_am / t_bm);
    println!("{:>28} {:>12} {:>12}", "ink pixels (ticks)", ink_b, ink_a);
    println!("{:>28} {:>11.0}% {:>11.0}%", "antialiased (0<cov<1)", 100.0 * part_b as f64 / ink_b as f64, 100.0 * part_a as f64 / ink_a as f64);
    println!("{:>28} {:>12} {:>12}", "characters with a glyph", glyphs_b, "202 (subset)");
    println!("(the bitmap font draws the measure's letters as boxes: it has none)");
}

/// Whether the bitmap font has a glyph for `c`: it draws a 5×7 box for those it lacks, so compare
/// with the box.
fn bitmap_has(c: char) -> bool {
    let mut a = Image::new(6, 7).unwrap();
    bitmap::draw_text(&mut a, 0, 0, &c.to_string(), 1, [1.0; 3]);
    let mut b = Image::new(6, 7).unwrap();
    bitmap::draw_text(&mut b, 0, 0, "\u{FFFF}", 1, [1.0; 3]);
    (0..7).any(|y| (0..6).any(|x| a.get(x, y) != b.get(x, y)))
}
