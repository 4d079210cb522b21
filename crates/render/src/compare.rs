//! Comparing two renders: per-pixel relative error, statistics, and a heat map with a colour bar.
//!
//! **Error against the peak** (the figure to quote first): both images reduced to Rec. 709
//! luminance `Y`, `|Y_a − Y_b| / max Y_b` per pixel, its mean (`mean_vs_peak`) and maximum.
//!
//! **Relative error** of pixel `k` (image `a` against reference `b`):
//! `e_k = |Y_a − Y_b| / max(|Y_b|, ε · max Y_b)` with `ε` = [`RELATIVE_ERROR_FLOOR`] (1 %): a pixel
//! darker than 1 % of the reference's brightest is measured against 1 % of it, so that a handful
//! of near-black reference pixels (a shadow, the edge of the coverage) cannot push the mean to
//! thousands of percent; elsewhere it is the plain relative error. The mean and maximum come from
//! `shlight_sh::irradiance::relative_error_floored`. Also reported: the RMSE over all compared
//! pixels and the three channels, and the PSNR
//! `20 log10(peak / RMSE)` with `peak` the largest reference channel value among the compared
//! pixels (HDR images have no fixed white, so the reference's own peak stands in).
//!
//! **Mask**: which pixels count. [`Mask::NonZero`] (the default of `shlight compare`) skips pixels
//! that are exactly zero in both images (the black background of `--background black`, back
//! faces); [`Mask::Coverage`] takes a coverage image such as the one `shlight render --coverage`
//! writes (compared where its luminance is above 0.5).
use crate::error::{RenderError, Result};
use crate::font::{draw_text, draw_text_vertical, fit_px, text_height, text_width};
use shlight_maps::io::ldr::srgb_to_linear;
use shlight_maps::Image;
use shlight_sh::irradiance::{relative_error_floored, RelativeFloor, LUMINANCE};

/// `ε` of the relative error's floor, as a fraction of the reference's brightest luminance.
pub const RELATIVE_ERROR_FLOOR: f64 = 0.01;

/// Which pixels a comparison uses.
#[derive(Clone, Debug, PartialEq)]
pub enum Mask {
    /// Every pixel.
    All,
    /// Pixels not exactly zero (all channels) in both images.
    NonZero,
    /// Pixels where this image's luminance is above 0.5.
    Coverage(Image),
}

/// The statistics of a comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompareStats {
    /// Pixels compared.
    pub pixels: usize,
    /// Pixels the mask left out.
    pub ignored: usize,
    /// Mean relative error of the luminance, floored at [`RELATIVE_ERROR_FLOOR`] of the peak.
    pub mean_rel: f64,
    /// Largest such relative error.
    pub max_rel: f64,
    /// Pixel `[x, y]` of the largest relative error.
    pub max_at: [usize; 2],
    /// Mean of `|Y_a − Y_b| / max Y_b`: the error as a fraction of the brightest reference pixel.
    pub mean_vs_peak: f64,
    /// Largest `|Y_a − Y_b| / max Y_b`.
    pub max_vs_peak: f64,
    pub rmse: f64,
    /// `+∞` when the images are identical on the compared pixels.
    pub psnr: f64,
    /// Largest reference channel value among the compared pixels.
    pub peak: f64,
}

impl CompareStats {
    /// The statistics as a JSON object (`psnr` is `null` for identical images).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "pixels": self.pixels,
            "ignored": self.ignored,
            "relative_error_floor": RELATIVE_ERROR_FLOOR,
            "mean_rel_error": self.mean_rel,
            "max_rel_error": self.max_rel,
            "max_at": self.max_at,
            "mean_error_vs_peak": self.mean_vs_peak,
            "max_error_vs_peak": self.max_vs_peak,
            "rmse": self.rmse,
            "psnr_db": if self.psnr.is_finite() { serde_json::json!(self.psnr) } else { serde_json::Value::Null },
            "peak": self.peak,
        })
    }
}

fn same_size(a: &Image, b: &Image, what: &str) -> Result<()> {
    if a.width() != b.width() || a.height() != b.height() {
        return Err(RenderError::new(format!(
            "{what}: sizes differ ({}×{} and {}×{})",
            a.width(),
            a.height(),
            b.width(),
            b.height()
        )));
    }
    Ok(())
}

#[inline]
fn lum(p: [f32; 3]) -> f64 {
    LUMINANCE[0] * p[0] as f64 + LUMINANCE[1] * p[1] as f64 + LUMINANCE[2] * p[2] as f64
}

/// The per-pixel mask (true = compared).
pub fn mask_pixels(a: &Image, b: &Image, mask: &Mask) -> Result<Vec<bool>> {
    same_size(a, b, "the images to compare")?;
    let n = a.width() * a.height();
    Ok(match mask {
        Mask::All => vec![true; n],
        Mask::NonZero => a.data().chunks_exact(3).zip(b.data().chunks_exact(3)).map(|(x, y)| x.iter().chain(y).any(|&v| v != 0.0)).collect(),
        Mask::Coverage(m) => {
            same_size(a, m, "the mask and the images")?;
            m.data().chunks_exact(3).map(|p| lum([p[0], p[1], p[2]]) > 0.5).collect()
        }
    })
}

/// Compare `a` with the reference `b`: the statistics and every pixel's relative error
/// (`None` where the mask leaves the pixel out).
pub fn compare(a: &Image, b: &Image, mask: &Mask) -> Result<(CompareStats, Vec<Option<f64>>)> {
    let m = mask_pixels(a, b, mask)?;
    let keep: Vec<usize> = (0..m.len()).filter(|&k| m[k]).collect();
    if keep.is_empty() {
        return Err(RenderError::new("no pixels to compare (the mask leaves none)"));
    }
    if let Some(k) = keep.iter().find(|&&k| (0..3).any(|c| !a.data()[3 * k + c].is_finite() || !b.data()[3 * k + c].is_finite())) {
        return Err(RenderError::new(format!("pixel ({}, {}) is not finite", k % a.width(), k / a.width())));
    }
    let pick = |img: &Image| -> Vec<f64> { keep.iter().flat_map(|&k| img.data()[3 * k..3 * k + 3].iter().map(|&v| v as f64)).collect() };
    let (va, vb) = (pick(a), pick(b));
    let s = relative_error_floored(&va, &vb, 3, &vec![1.0; keep.len()], RelativeFloor::OfPeak(RELATIVE_ERROR_FLOOR))?;
    let peak_y = keep.iter().map(|&k| lum(b.get(k % b.width(), k / b.width())).abs()).fold(0.0, f64::max);
    let floor = (RELATIVE_ERROR_FLOOR * peak_y).max(f64::MIN_POSITIVE);
    let mut rel = vec![None; m.len()];
    for &k in &keep {
        let (x, y) = (k % a.width(), k / a.width());
        let (ya, yb) = (lum(a.get(x, y)), lum(b.get(x, y)));
        rel[k] = Some((ya - yb).abs() / yb.abs().max(floor));
    }
    let se: f64 = va.iter().zip(&vb).map(|(x, y)| (x - y) * (x - y)).sum();
    let rmse = (se / va.len() as f64).sqrt();
    let peak = vb.iter().fold(0.0f64, |p, v| p.max(*v));
    let psnr = if rmse > 0.0 { 20.0 * (peak.max(f64::MIN_POSITIVE) / rmse).log10() } else { f64::INFINITY };
    let km = keep[s.argmax];
    let stats = CompareStats {
        pixels: keep.len(),
        ignored: m.len() - keep.len(),
        mean_rel: s.mean,
        max_rel: s.max,
        max_at: [km % a.width(), km / a.width()],
        mean_vs_peak: s.mean_vs_peak,
        max_vs_peak: s.max_vs_peak,
        rmse,
        psnr,
        peak,
    };
    Ok((stats, rel))
}

/// R's `viridis(10)` colours (sRGB), interpolated linearly.
const VIRIDIS: [[u8; 3]; 10] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x28, 0x78],
    [0x3e, 0x4a, 0x89],
    [0x31, 0x68, 0x8e],
    [0x26, 0x82, 0x8e],
    [0x1f, 0x9e, 0x89],
    [0x35, 0xb7, 0x79],
    [0x6d, 0xcd, 0x59],
    [0xb4, 0xde, 0x2c],
    [0xfd, 0xe7, 0x25],
];

/// The viridis colour map at `t ∈ [0, 1]` (clamped), as **linear** RGB.
pub fn viridis(t: f64) -> [f32; 3] {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 1.0 };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    [0, 1, 2].map(|c| {
        let s = (VIRIDIS[i][c] as f64 * (1.0 - f) + VIRIDIS[i + 1][c] as f64 * f) / 255.0;
        srgb_to_linear(s as f32)
    })
}

/// The colour of pixels the mask leaves out (dark grey, linear).
pub const MASKED: [f32; 3] = [0.012, 0.012, 0.012];

/// A "nice" range (1, 2 or 5 × 10^k) at or above the 99th percentile of the relative errors, so
/// the heat map is not washed out by a few extreme pixels (at least 0.1%).
pub fn auto_range(rel: &[Option<f64>]) -> f64 {
    let mut v: Vec<f64> = rel.iter().flatten().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return 0.01;
    }
    v.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    let p = v[((v.len() as f64 * 0.99) as usize).min(v.len() - 1)].max(1e-3);
    let e = p.log10().floor();
    let base = 10f64.powf(e);
    for m in [1.0, 2.0, 5.0, 10.0] {
        if m * base >= p * (1.0 - 1e-12) {
            return m * base;
        }
    }
    10.0 * base
}

/// A percentage label with as few digits as the value needs (`0.025` → `2.5%`).
pub fn percent_label(x: f64) -> String {
    let p = x * 100.0;
    for d in 0..6 {
        let s = format!("{p:.d$}");
        if (s.parse::<f64>().unwrap_or(0.0) - p).abs() <= 1e-9 * p.abs().max(1.0) {
            return format!("{s}%");
        }
    }
    format!("{p:.2e}%")
}

/// What the heat map's colour bar is labelled with, longest first: the first that fits along the
/// bar is drawn (turned, reading upward, right of the tick labels).
pub const HEAT_MAP_MEASURE: [&str; 3] = ["relative error of luminance", "relative error", "rel. error"];

/// The smallest line height the measure is drawn at (px).
const MEASURE_MIN_PX: f32 = 9.0;

/// Sizes of the heat map's colour bar for a map `height` pixels tall: tick labels of `tick_px`,
/// the bar from row `top` (the range) to row `bottom` (0), `gap` pixels right of the map.
struct BarLayout {
    tick_px: f32,
    top: usize,
    bottom: usize,
    gap: usize,
    bar_w: usize,
}

impl BarLayout {
    fn new(height: usize) -> Self {
        // Tick lines a sixth of the height, 10 to 20 px (digits 0.63 of that): three labels' ink
        // stays apart from 30 rows up.
        let tick_px = (height as f32 / 6.0).floor().clamp(10.0, 20.0);
        let th = text_height(tick_px);
        // Inset by half a label (and a row) so the end labels, centred on the ends, stay inside.
        let top = th / 2 + 1;
        let bottom = height.saturating_sub(th / 2 + 2).max(top);
        BarLayout { tick_px, top, bottom, gap: 4, bar_w: (tick_px * 0.6).round() as usize }
    }
}

/// The relative errors as a heat map (viridis from 0 to `range`, clamped above; masked pixels
/// dark grey) with a vertical colour bar on the right: ticks and labels at 0, range/2 and range
/// (percent), and the measure ([`HEAT_MAP_MEASURE`]) along the bar, every label inside the image
/// with at least a pixel to spare (the measure is left out on maps too short to hold
/// "rel. error" at 7 px, under about 40 rows). The image is as tall as the map, wider by the bar.
pub fn heat_map(rel: &[Option<f64>], width: usize, height: usize, range: f64) -> Result<Image> {
    if rel.len() != width * height {
        return Err(RenderError::new(format!("{} errors for a {width}×{height} image", rel.len())));
    }
    if !(range > 0.0 && range.is_finite()) {
        return Err(RenderError::new(format!("the heat map's range {range} must be a positive number")));
    }
    let b = BarLayout::new(height);
    let labels = [percent_label(range), percent_label(range / 2.0), percent_label(0.0)];
    let label_w = labels.iter().map(|l| text_width(l, b.tick_px)).max().unwrap_or(0);
    let th = text_height(b.tick_px);
    // The measure, turned: as long as the bar allows, at most the ticks' size.
    let along = b.bottom + 1 - b.top.min(b.bottom + 1);
    let measure = HEAT_MAP_MEASURE.iter().find_map(|m| fit_px(m, along, MEASURE_MIN_PX, b.tick_px).map(|px| (*m, px)));
    // Tick marks, then a space of a third of the labels' height so that a mark does not read as
    // a minus sign.
    let (tick_len, space, pad) = (3, (b.tick_px / 3.0).round() as usize, 3);
    let x0 = width + b.gap;
    let lx = x0 + b.bar_w + tick_len + space;
    let mx = lx + label_w + pad;
    let extra = b.gap + b.bar_w + tick_len + space + label_w + pad + measure.map_or(0, |(_, px)| text_height(px) + pad);
    let mut img = Image::new(width + extra, height)?;
    for y in 0..height {
        for x in 0..width {
            let c = match rel[y * width + x] {
                Some(e) => viridis(e / range),
                None => MASKED,
            };
            img.set(x, y, c);
        }
    }
    // The bar: top = range, bottom = 0.
    if b.bottom > b.top {
        for y in b.top..=b.bottom {
            let t = (b.bottom - y) as f64 / (b.bottom - b.top) as f64;
            for x in x0..x0 + b.bar_w {
                img.set(x, y, viridis(t));
            }
        }
    }
    let white = [0.9f32; 3];
    let ys = [b.top, (b.top + b.bottom) / 2, b.bottom];
    for (l, &yc) in labels.iter().zip(&ys) {
        // Centred on the tick, kept a row inside the image.
        let y = yc.saturating_sub(th / 2).clamp(1, height.saturating_sub(th + 1).max(1));
        draw_text(&mut img, lx, y, l, b.tick_px, white);
        for x in x0 + b.bar_w..x0 + b.bar_w + tick_len {
            img.set(x, yc, white);
        }
    }
    if let Some((m, px)) = measure {
        // Centred along the bar.
        let y = b.top + (along - text_width(m, px)) / 2;
        draw_text_vertical(&mut img, mx, y, m, px, white);
    }
    Ok(img)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(w: usize, h: usize, f: impl Fn(usize, usize) -> [f32; 3]) -> Image {
        let mut i = Image::new(w, h).unwrap();
        for y in 0..h {
            for x in 0..w {
                i.set(x, y, f(x, y));
            }
        }
        i
    }

    #[test]
    fn statistics_of_known_differences() {
        // Reference 1 everywhere except a black corner; approximation 1.1 on the left half.
        let b = img(8, 4, |x, y| if x == 0 && y == 0 { [0.0; 3] } else { [1.0; 3] });
        let a = img(8, 4, |x, y| if x == 0 && y == 0 { [0.0; 3] } else if x < 4 { [1.1; 3] } else { [1.0; 3] });
        let (s, rel) = compare(&a, &b, &Mask::NonZero).unwrap();
        assert_eq!((s.pixels, s.ignored), (31, 1));
        assert!(rel[0].is_none());
        assert!((s.mean_rel - 15.0 * 0.1 / 31.0).abs() < 1e-6, "{}", s.mean_rel);
        assert!((s.max_rel - 0.1).abs() < 1e-6 && s.max_at[0] < 4);
        let rmse = (15.0 * 0.01f64 / 31.0).sqrt();
        assert!((s.rmse - rmse).abs() < 1e-6);
        assert!((s.psnr - 20.0 * (1.0 / rmse).log10()).abs() < 1e-4);
        // Per-pixel errors agree with the statistics.
        let mean: f64 = rel.iter().flatten().sum::<f64>() / s.pixels as f64;
        assert!((mean - s.mean_rel).abs() < 1e-9);
        // All pixels: the black pair counts (error 0).
        let (s2, _) = compare(&a, &b, &Mask::All).unwrap();
        assert_eq!(s2.pixels, 32);
        // A coverage mask of the right half only: identical there.
        let m = img(8, 4, |x, _| if x >= 4 { [1.0; 3] } else { [0.0; 3] });
        let (s3, _) = compare(&a, &b, &Mask::Coverage(m)).unwrap();
        assert_eq!(s3.pixels, 16);
        assert_eq!(s3.mean_rel, 0.0);
        assert!(s3.psnr.is_infinite() && s3.to_json()["psnr_db"].is_null());
        // Errors: sizes, empty masks, NaN.
        assert!(compare(&a, &img(4, 4, |_, _| [1.0; 3]), &Mask::All).unwrap_err().to_string().contains("sizes differ"));
        assert!(compare(&a, &b, &Mask::Coverage(img(8, 4, |_, _| [0.0; 3]))).unwrap_err().to_string().contains("no pixels"));
        let nan = img(8, 4, |x, _| if x == 3 { [f32::NAN; 3] } else { [1.0; 3] });
        assert!(compare(&nan, &b, &Mask::All).unwrap_err().to_string().contains("(3, 0)"));
    }

    #[test]
    fn near_black_reference_pixels_are_measured_against_one_percent_of_the_peak() {
        // 99 pixels of 1 and one of 1e-6; the approximation adds 0.01 everywhere. Unfloored, the
        // dark pixel alone would give a mean of 0.01/1e-6/100 = 100 (10 000 %); floored at 1 % of
        // the peak it contributes 0.01/0.01 = 1: mean (99 · 0.01 + 1) / 100 = 0.0199.
        let b = img(100, 1, |x, _| if x == 7 { [1e-6; 3] } else { [1.0; 3] });
        let a = img(100, 1, |x, _| if x == 7 { [1e-6 + 0.01; 3] } else { [1.01; 3] });
        let (s, rel) = compare(&a, &b, &Mask::All).unwrap();
        assert!((s.mean_rel - 0.0199).abs() < 1e-6, "{}", s.mean_rel);
        assert!((s.max_rel - 1.0).abs() < 1e-4 && s.max_at == [7, 0], "{s:?}");
        assert!((rel[7].unwrap() - 1.0).abs() < 1e-4);
        assert!((s.mean_vs_peak - 0.01).abs() < 1e-6 && (s.max_vs_peak - 0.01).abs() < 1e-6, "{s:?}");
        assert_eq!(s.to_json()["relative_error_floor"], RELATIVE_ERROR_FLOOR);
    }

    #[test]
    fn heat_map_colours_and_bar() {
        let (w, h) = (32, 24);
        let rel: Vec<Option<f64>> = (0..w * h).map(|k| if k % w == 0 { None } else { Some((k % w) as f64 / w as f64 * 0.2) }).collect();
        let m = heat_map(&rel, w, h, 0.1).unwrap();
        assert!(m.width() > w && m.height() == h);
        assert_eq!(m.get(0, 5), MASKED);
        let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|c| (a[c] - b[c]).abs() < 1e-5);
        assert!(close(m.get(1, 5), viridis(1.0 / 32.0 * 2.0)));
        assert_eq!(m.get(w - 1, 5), viridis(1.0)); // clamped above the range
        // The bar runs from viridis(0) at the bottom to viridis(1) at the top.
        let b = BarLayout::new(h);
        let bx = w + b.gap + 1;
        assert_eq!(m.get(bx, b.bottom), viridis(0.0));
        assert_eq!(m.get(bx, b.top), viridis(1.0));
        assert!(heat_map(&rel[1..], w, h, 0.1).is_err());
        assert!(heat_map(&rel, w, h, 0.0).is_err());
        // viridis endpoints in sRGB.
        let e = viridis(0.0);
        assert!((shlight_maps::io::ldr::linear_to_srgb(e[0]) * 255.0 - 68.0).abs() < 0.5);
    }

    #[test]
    fn colour_bar_and_labels_stay_inside_the_image() {
        // Every size the demo and the tests draw: the bar and every label pixel a pixel or more
        // from the border, the measure present from 40 rows up, the range's label at the top.
        for (w, h, range) in [(40, 30, 0.2), (48, 48, 0.05), (64, 64, 0.0125), (96, 96, 0.25), (128, 128, 1e-3), (256, 256, 20.0)] {
            let rel: Vec<Option<f64>> = (0..w * h).map(|k| Some((k / w) as f64 / h as f64 * range)).collect();
            let m = heat_map(&rel, w, h, range).unwrap();
            assert_eq!(m.height(), h);
            let lit = |x: usize, y: usize| m.get(x, y).iter().any(|&c| c > 0.0);
            let mut cols_with_ink = Vec::new();
            for y in 0..h {
                for x in w..m.width() {
                    if lit(x, y) {
                        assert!(y >= 1 && y + 1 < h && x + 1 < m.width(), "{w}×{h}: ({x}, {y}) touches the border ({}×{h})", m.width());
                        cols_with_ink.push(x);
                    }
                }
            }
            let b = BarLayout::new(h);
            assert!(b.top >= 1 && b.bottom + 2 <= h && b.bottom > b.top, "{w}×{h}");
            // The measure's column is right of the tick labels: ink beyond them when it fits.
            let widest = [percent_label(range), percent_label(range / 2.0), percent_label(0.0)].iter().map(|l| text_width(l, b.tick_px)).max().unwrap();
            let tick_end = w + b.gap + b.bar_w + 3 + (b.tick_px / 3.0).round() as usize + widest;
            let has_measure = cols_with_ink.iter().any(|&x| x > tick_end + 1);
            assert_eq!(has_measure, h >= 40, "{w}×{h}");
        }
    }

    #[test]
    fn ranges_and_labels() {
        let rel: Vec<Option<f64>> = (0..1000).map(|k| Some(k as f64 * 0.03 / 1000.0)).collect();
        assert_eq!(auto_range(&rel), 0.05);
        assert_eq!(auto_range(&[Some(0.0)]), 0.001);
        assert_eq!(auto_range(&[Some(0.2)]), 0.2);
        assert_eq!(percent_label(0.025), "2.5%");
        assert_eq!(percent_label(0.1), "10%");
        assert_eq!(percent_label(0.0), "0%");
        assert_eq!(percent_label(0.001), "0.1%");
    }
}
