//! Radiance RGBE (`.hdr`, `.pic`): reader for flat, old-style RLE and new-style (adaptive) RLE
//! scanlines in any of the eight orientations of the resolution line (`-Y N +X M`, `+Y N +X M`,
//! …), and a writer (`-Y H +X W`, new-style RLE, mantissas truncated as Radiance's).
//!
//! Decoding is Radiance's own (`colr_color`): `c = (m + 0.5) · 2^(e−136)` per channel, the
//! midpoint of the interval that Radiance's encoder (`setcolr`, which truncates) maps to `m`;
//! `e = 0` is black. `rgbe.c`, stb_image, Mitsuba and the `image` crate decode `m · 2^(e−136)`,
//! the interval's bottom, which reads every Radiance file 0.2–0.6 % dark per channel (half a
//! mantissa step over a mantissa of 128…255); [`RgbeDecoding::Truncated`] gives their values.
//! The writer truncates like `setcolr`, so that a write–read round trip has no bias. The
//! `EXPOSURE=` header line is ignored, as those readers do.
use crate::{Image, MapError};
use std::path::Path;

/// How RGBE mantissas become floats.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RgbeDecoding {
    /// `(m + 0.5) · 2^(e−136)`: Radiance's `colr_color`, unbiased for its truncating encoder.
    #[default]
    Midpoint,
    /// `m · 2^(e−136)`: `rgbe.c`, stb_image, Mitsuba, the `image` crate (for comparisons).
    Truncated,
}

/// Decode an RGBE file held in memory ([`RgbeDecoding::Midpoint`]); `file` is only used to
/// name it in errors.
pub fn decode(bytes: &[u8], file: &Path) -> Result<Image, MapError> {
    decode_with(bytes, file, RgbeDecoding::Midpoint)
}

/// [`decode`] with the mantissa decoding chosen.
pub fn decode_with(bytes: &[u8], file: &Path, decoding: RgbeDecoding) -> Result<Image, MapError> {
    let err = |m: String| MapError::format(file, m);
    if !bytes.starts_with(b"#?") {
        return Err(err("wrong magic: a Radiance .hdr file starts with '#?' (e.g. '#?RADIANCE')".into()));
    }
    // Header lines up to the first empty line.
    let mut pos = 0usize;
    let next_line = |pos: &mut usize| -> Option<&[u8]> {
        let rest = &bytes[*pos..];
        let end = rest.iter().position(|&b| b == b'\n')?;
        *pos += end + 1;
        let line = &rest[..end];
        Some(line.strip_suffix(b"\r").unwrap_or(line))
    };
    loop {
        let line = next_line(&mut pos).ok_or_else(|| err("truncated: the header has no end (no empty line)".into()))?;
        if line.is_empty() {
            break;
        }
        if let Some(f) = line.strip_prefix(b"FORMAT=") {
            let f = String::from_utf8_lossy(f).trim().to_string();
            if f != "32-bit_rle_rgbe" {
                if f == "32-bit_rle_xyze" {
                    return Err(err("FORMAT=32-bit_rle_xyze (CIE XYZ) is not supported; convert it to RGB first".into()));
                }
                return Err(err(format!("unknown FORMAT={f} (expected 32-bit_rle_rgbe)")));
            }
        }
    }
    let res = next_line(&mut pos).ok_or_else(|| err("truncated: no resolution line after the header".into()))?;
    let res = String::from_utf8_lossy(res).to_string();
    let tok: Vec<&str> = res.split_whitespace().collect();
    let bad_res = || err(format!("bad resolution line '{res}' (expected e.g. '-Y 512 +X 1024')"));
    if tok.len() != 4 {
        return Err(bad_res());
    }
    let parse_axis = |a: &str| -> Option<(char, bool)> {
        let mut c = a.chars();
        let sign = c.next()?;
        let axis = c.next()?;
        if c.next().is_some() || !matches!(sign, '+' | '-') || !matches!(axis, 'X' | 'Y') {
            return None;
        }
        Some((axis, sign == '+'))
    };
    let (a1, plus1) = parse_axis(tok[0]).ok_or_else(bad_res)?;
    let (a2, plus2) = parse_axis(tok[2]).ok_or_else(bad_res)?;
    if a1 == a2 {
        return Err(bad_res());
    }
    let n1: usize = tok[1].parse().map_err(|_| bad_res())?;
    let n2: usize = tok[3].parse().map_err(|_| bad_res())?;
    if n1 == 0 || n2 == 0 {
        return Err(err(format!("zero size image ({res})")));
    }
    let (width, height) = if a1 == 'Y' { (n2, n1) } else { (n1, n2) };
    crate::limits::check_image_size(width, height).map_err(|e| e.with_file(file))?;
    // Every scanline takes at least min_scanline_bytes: a file that cannot hold them lies
    // about its size (found before the image is allocated). Within the cap, no overflow.
    let present = bytes.len() - pos;
    let need = n1 * min_scanline_bytes(n2);
    if present < need {
        return Err(err(format!(
            "the header claims {width}×{height} pixels but the file holds {present} bytes of pixel data \
             (truncated or corrupt: {n1} scanlines of {n2} pixels take at least {need})"
        )));
    }
    // Pass 1: find where every scanline starts and ends, checking each as the decoder would
    // (the same errors, in file order) but writing nothing; the runs' counts are read, not
    // their pixels.
    let data = &bytes[pos..];
    let mut offsets = Vec::with_capacity(n1 + 1);
    let mut rest = data;
    offsets.push(0);
    for a in 0..n1 {
        walk_scanline::<false>(&mut rest, n2, &mut []).map_err(|m| err(format!("truncated or corrupt: scanline {} of {n1}: {m}", a + 1)))?;
        offsets.push(data.len() - rest.len());
    }
    let mut img = Image::new(width, height).map_err(|e| e.with_file(file))?;
    super::pfm::advise_huge_pages(img.data_mut());
    let pow2 = pow2_table();
    let half = if decoding == RgbeDecoding::Midpoint { 0.5 } else { 0.0 };
    // Pass 2: decode the scanlines (valid, so decoding them cannot fail).
    let decode_line = |a: usize, line: &mut Vec<[u8; 4]>| {
        line.resize(n2, [0; 4]);
        let mut src = &data[offsets[a]..offsets[a + 1]];
        walk_scanline::<true>(&mut src, n2, line).expect("checked in pass 1");
    };
    if a1 == 'Y' {
        // Scanlines are image rows (the usual `-Y H +X W`): rows in parallel.
        use rayon::prelude::*;
        img.data_mut().par_chunks_mut(3 * width).enumerate().for_each_init(Vec::new, |line, (y, row)| {
            let a = if !plus1 { y } else { n1 - 1 - y };
            decode_line(a, line);
            for (b, px) in line.iter().enumerate() {
                let x = if plus2 { b } else { n2 - 1 - b };
                row[3 * x..3 * x + 3].copy_from_slice(&rgbe_to_float_with(*px, &pow2, half));
            }
        });
    } else {
        // Scanlines are columns: one at a time.
        let mut line = Vec::new();
        for a in 0..n1 {
            decode_line(a, &mut line);
            let x = if plus1 { a } else { n1 - 1 - a };
            for (b, px) in line.iter().enumerate() {
                let y = if !plus2 { b } else { n2 - 1 - b };
                img.set(x, y, rgbe_to_float_with(*px, &pow2, half));
            }
        }
    }
    Ok(img)
}

/// RGBE to floats as `decoding` says.
#[cfg(test)]
fn rgbe_to_float(p: [u8; 4], decoding: RgbeDecoding) -> [f32; 3] {
    rgbe_to_float_with(p, &pow2_table(), if decoding == RgbeDecoding::Midpoint { 0.5 } else { 0.0 })
}

/// RGBE to floats: `(m + half) · 2^(e−136)`, black for `e = 0`. Exact in f32: m + 0.5 has 9
/// significant bits and `pow2[e]` is a power of two in range.
#[inline]
fn rgbe_to_float_with(p: [u8; 4], pow2: &[f32; 256], half: f32) -> [f32; 3] {
    if p[3] == 0 {
        return [0.0; 3];
    }
    let f = pow2[p[3] as usize];
    [(p[0] as f32 + half) * f, (p[1] as f32 + half) * f, (p[2] as f32 + half) * f]
}

/// `2^(e−136)` for every exponent byte `e` (entry 0 unused: black), exact.
fn pow2_table() -> [f32; 256] {
    std::array::from_fn(|e| (2.0f64).powi(e as i32 - 136) as f32)
}

/// The fewest bytes a scanline of `width` pixels can take in any encoding [`walk_scanline`]
/// accepts: new-style RLE (for `8 <= width < 32768`) is a 4-byte header and, per channel, runs of
/// at most 127 equal bytes at 2 bytes each; flat pixels are 4 bytes each, but old-style
/// `(1,1,1,n)` repeats after one literal pixel cover `n << 8k` more with the `k`-th repeat in a
/// row, so `k` repeats cover `256^k − 1` pixels.
pub fn min_scanline_bytes(width: usize) -> usize {
    let mut repeats = 0;
    let mut covered: u128 = 1; // the literal pixel
    while covered < width as u128 {
        covered += 255u128 << (8 * repeats);
        repeats += 1;
    }
    let flat = 4 + 4 * repeats;
    if (8..0x8000).contains(&width) {
        flat.min(4 + 4 * 2 * width.div_ceil(127))
    } else {
        flat
    }
}

fn take<'a>(data: &mut &'a [u8], n: usize) -> Result<&'a [u8], String> {
    if data.len() < n {
        return Err(format!("needs {n} more bytes, {} left", data.len()));
    }
    let (a, b) = data.split_at(n);
    *data = b;
    Ok(a)
}

/// Read one scanline of `w` pixels from the front of `data` (advancing it) into `line`, or with
/// `WRITE` false only check and skip it (`line` unused, may be empty).
fn walk_scanline<const WRITE: bool>(data: &mut &[u8], w: usize, line: &mut [[u8; 4]]) -> Result<(), String> {
    if (8..0x8000).contains(&w) && data.len() >= 4 && data[0] == 2 && data[1] == 2 && data[2] & 0x80 == 0 {
        let len = ((data[2] as usize) << 8) | data[3] as usize;
        if len != w {
            return Err(format!("run-length scanline of width {len}, expected {w}"));
        }
        *data = &data[4..];
        for ch in 0..4 {
            let mut x = 0;
            while x < w {
                let c = take(data, 1)?[0] as usize;
                if c > 128 {
                    let n = c - 128;
                    let v = take(data, 1)?[0];
                    if x + n > w {
                        return Err("a run overruns the scanline".into());
                    }
                    if WRITE {
                        for px in &mut line[x..x + n] {
                            px[ch] = v;
                        }
                    }
                    x += n;
                } else {
                    if c == 0 || x + c > w {
                        return Err("a bad literal count".into());
                    }
                    let src = take(data, c)?;
                    if WRITE {
                        for (px, v) in line[x..x + c].iter_mut().zip(src) {
                            px[ch] = *v;
                        }
                    }
                    x += c;
                }
            }
        }
        return Ok(());
    }
    // Flat pixels, with old-style run-length (1,1,1,n) repeats.
    let mut x = 0;
    let mut shift = 0;
    while x < w {
        let p = take(data, 4)?;
        let p = [p[0], p[1], p[2], p[3]];
        if p[0] == 1 && p[1] == 1 && p[2] == 1 {
            if x == 0 {
                return Err("an old-style repeat at the start of a scanline".into());
            }
            // The k-th repeat in a row counts in units of 2^(8k); past 2^56 any non-zero count
            // overruns every scanline, and a shift of 64 or more would overflow the word.
            let n = if shift < 64 { (p[3] as u128) << shift } else { u128::MAX };
            if n > (w - x) as u128 {
                return Err("an old-style repeat overruns the scanline".into());
            }
            let n = n as usize;
            if WRITE {
                let prev = line[x - 1];
                for px in &mut line[x..x + n] {
                    *px = prev;
                }
            }
            x += n;
            shift += 8;
        } else {
            if WRITE {
                line[x] = p;
            }
            x += 1;
            shift = 0;
        }
    }
    Ok(())
}

/// Float RGB to RGBE as Radiance's `setcolr` does: with `v` the largest channel written as
/// `v = μ · 2^e`, `μ ∈ [0.5, 1)` (frexp), each channel becomes `⌊c · 256 / 2^e⌋` (truncated,
/// so at most 255) and the exponent byte `e + 128`; decoded with the midpoint this is unbiased,
/// within half a mantissa step. Negative and non-finite values are stored as 0 (RGBE cannot
/// hold them), a largest channel below 1e-32 as black (Radiance's threshold), and values beyond
/// the RGBE range (2^127) saturate.
#[inline]
pub fn float_to_rgbe(c: [f32; 3]) -> [u8; 4] {
    let c = c.map(|v| if v.is_finite() && v > 0.0 { v as f64 } else { 0.0 });
    let v = c[0].max(c[1]).max(c[2]);
    if v <= 1e-32 {
        return [0, 0, 0, 0];
    }
    // frexp from the f64 bits (v is normal here): v = μ · 2^e with μ in [0.5, 1).
    let e = ((v.to_bits() >> 52) & 0x7ff) as i32 - 1022;
    let e = e.min(127); // beyond the RGBE range: the channels saturate at 255
    let s = 2f64.powi(8 - e);
    let q = |x: f64| (x * s).floor().min(255.0) as u8;
    [q(c[0]), q(c[1]), q(c[2]), (e + 128) as u8]
}

/// Encode as a Radiance file: `-Y H +X W` (row 0 first), new-style RLE when `8 <= W < 32768`.
pub fn encode(img: &Image) -> Vec<u8> {
    let (w, h) = (img.width(), img.height());
    let mut out = Vec::with_capacity(w * h * 4 / 2 + 128);
    out.extend_from_slice(b"#?RADIANCE\n# written by shlight\nFORMAT=32-bit_rle_rgbe\n\n");
    out.extend_from_slice(format!("-Y {h} +X {w}\n").as_bytes());
    let mut line = vec![[0u8; 4]; w];
    let mut plane = vec![0u8; w];
    for y in 0..h {
        for (x, px) in line.iter_mut().enumerate() {
            *px = float_to_rgbe(img.get(x, y));
        }
        if !(8..0x8000).contains(&w) {
            for px in &line {
                out.extend_from_slice(px);
            }
            continue;
        }
        out.extend_from_slice(&[2, 2, (w >> 8) as u8, (w & 0xff) as u8]);
        for ch in 0..4 {
            for (p, px) in plane.iter_mut().zip(&line) {
                *p = px[ch];
            }
            rle_plane(&plane, &mut out);
        }
    }
    out
}

/// New-style RLE of one channel plane: runs of ≥ 4 equal bytes as (128+n, v), the rest literal.
fn rle_plane(p: &[u8], out: &mut Vec<u8>) {
    const MIN_RUN: usize = 4;
    let n = p.len();
    let mut x = 0;
    while x < n {
        // Find the next run of at least MIN_RUN starting at or after x.
        let mut run_start = x;
        let mut run_len = 0;
        while run_start < n {
            run_len = 1;
            while run_start + run_len < n && run_len < 127 && p[run_start + run_len] == p[run_start] {
                run_len += 1;
            }
            if run_len >= MIN_RUN {
                break;
            }
            run_start += run_len;
        }
        if run_start >= n {
            run_len = 0;
            run_start = n;
        }
        // Literals before the run.
        while x < run_start {
            let k = (run_start - x).min(128);
            out.push(k as u8);
            out.extend_from_slice(&p[x..x + k]);
            x += k;
        }
        if run_len >= MIN_RUN {
            out.push((128 + run_len) as u8);
            out.push(p[run_start]);
            x = run_start + run_len;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_image(w: usize, h: usize) -> Image {
        let mut im = Image::new(w, h).unwrap();
        for y in 0..h {
            for x in 0..w {
                // Runs (constant stretches) and literals, over a wide dynamic range.
                let v = if x % 17 < 6 { 0.25 } else { ((x * 7 + y * 13) % 29) as f32 * 0.37 + 0.01 };
                im.set(x, y, [v * 1000.0, v, v * 0.001 * (y as f32 + 1.0)]);
            }
        }
        im
    }

    fn close(a: &Image, b: &Image) {
        assert_eq!((a.width(), a.height()), (b.width(), b.height()));
        for (p, q) in a.data().chunks(3).zip(b.data().chunks(3)) {
            let m = p.iter().fold(0.0f32, |m, v| m.max(*v));
            for k in 0..3 {
                // Shared exponent: error ≤ half a mantissa step 2^e/512 < max/256.
                assert!((p[k] - q[k]).abs() <= m / 256.0 * 1.0001 + 1e-30, "{p:?} vs {q:?}");
            }
        }
    }

    #[test]
    fn roundtrip_rle_and_flat() {
        for (w, h) in [(37, 5), (5, 3), (300, 2)] {
            let im = test_image(w, h);
            let bytes = encode(&im);
            let back = decode(&bytes, Path::new("t.hdr")).unwrap();
            close(&im, &back);
        }
    }

    #[test]
    fn rgbe_rounding() {
        for v in [1.0f32, 0.5, 255.9 / 256.0, 1e-20, 3.0e30, 123.456, 1.0 - f32::EPSILON] {
            let p = float_to_rgbe([v, v * 0.5, 0.0]);
            let d = rgbe_to_float(p, RgbeDecoding::Midpoint);
            assert!((d[0] - v).abs() <= v / 256.0 * 1.0001, "{v}: {p:?} -> {d:?}");
            assert!(p[0] >= 128, "{v}: the largest mantissa is normalized: {p:?}");
        }
        // Radiance's setcolr: 1.0 = 0.5 · 2^1 → mantissa 128, exponent byte 129; truncation.
        assert_eq!(float_to_rgbe([1.0, 0.999, 0.25]), [128, 127, 32, 129]);
        assert_eq!(rgbe_to_float([128, 127, 32, 129], RgbeDecoding::Midpoint), [128.5 / 128.0, 127.5 / 128.0, 32.5 / 128.0]);
        assert_eq!(rgbe_to_float([128, 127, 32, 129], RgbeDecoding::Truncated), [1.0, 127.0 / 128.0, 0.25]);
        assert_eq!(rgbe_to_float([7, 7, 7, 0], RgbeDecoding::Midpoint), [0.0; 3]);
        assert_eq!(float_to_rgbe([-1.0, f32::NAN, 0.0]), [0, 0, 0, 0]);
        assert_eq!(float_to_rgbe([1e-33, 0.0, 0.0]), [0, 0, 0, 0]);
        assert_eq!(float_to_rgbe([f32::MAX, 1.0, 0.0])[..1], [255]);
    }

    /// The point of truncating on write and decoding the midpoint: over values spread evenly
    /// across mantissas, a round trip has no bias (a rounding writer read with the midpoint is
    /// biased by about +0.3 %, a truncating one read like stb by about −0.3 %).
    #[test]
    fn round_trip_has_no_bias() {
        let mut s = 0x2545F4914F6CDD1Du64;
        let (mut ours, mut stb) = (0.0f64, 0.0f64);
        let n = 200_000;
        for _ in 0..n {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            // log-uniform over six octaves
            let v = 2f64.powf((s >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0) as f32;
            let p = float_to_rgbe([v, 0.0, 0.0]);
            ours += rgbe_to_float(p, RgbeDecoding::Midpoint)[0] as f64 / v as f64 - 1.0;
            stb += rgbe_to_float(p, RgbeDecoding::Truncated)[0] as f64 / v as f64 - 1.0;
        }
        let (ours, stb) = (ours / n as f64, stb / n as f64);
        assert!(ours.abs() < 2e-4, "midpoint round trip bias {ours}");
        assert!(stb < -2e-3, "truncated decoding is dark: {stb}");
    }

    #[test]
    fn orientations() {
        // A 2×3 image written by hand as flat pixels in each orientation.
        let im = test_image(9, 3);
        let vals: Vec<[u8; 4]> = (0..27).map(|k| float_to_rgbe(im.get(k % 9, k / 9))).collect();
        let at = |x: usize, y: usize| vals[y * 9 + x];
        for res in ["-Y 3 +X 9", "+Y 3 +X 9", "-Y 3 -X 9", "+Y 3 -X 9", "+X 9 -Y 3", "-X 9 +Y 3"] {
            let mut b = format!("#?RGBE\nFORMAT=32-bit_rle_rgbe\n\n{res}\n").into_bytes();
            let t: Vec<&str> = res.split(' ').collect();
            let (n1, n2): (usize, usize) = (t[1].parse().unwrap(), t[3].parse().unwrap());
            for a in 0..n1 {
                for bb in 0..n2 {
                    let ia = if t[0].starts_with('-') ^ t[0].ends_with('X') { a } else { n1 - 1 - a };
                    let ib = if t[2].starts_with('-') ^ t[2].ends_with('X') { bb } else { n2 - 1 - bb };
                    let (x, y) = if t[0].ends_with('Y') { (ib, ia) } else { (ia, ib) };
                    b.extend_from_slice(&at(x, y));
                }
            }
            let back = decode(&b, Path::new("o.hdr")).unwrap();
            close(&im, &back);
        }
    }

    #[test]
    fn min_scanline_bytes_is_reached_by_real_encodings() {
        // No real encoding is smaller than the bound: the writer's RLE of a constant scanline
        // (its smallest output) for widths where RLE is used.
        for w in [8usize, 100, 127, 128, 300] {
            let mut im = Image::new(w, 1).unwrap();
            im.data_mut().fill(0.5);
            let header = format!("#?RADIANCE\n# written by shlight\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X {w}\n").len();
            let body = encode(&im).len() - header;
            assert_eq!(body, 4 + 4 * 2 * w.div_ceil(127), "{w}");
            assert!(body >= min_scanline_bytes(w), "{w}: {body}");
        }
        assert_eq!(min_scanline_bytes(1), 4);
        assert_eq!(min_scanline_bytes(256), 8); // a literal pixel and one repeat of 255
        assert_eq!(min_scanline_bytes(257), 12); // and a second repeat (shifted by 8)
        assert_eq!(min_scanline_bytes(7), 8);
        // Old-style repeats decode: one pixel, then 255 and 255 << 8 copies.
        let mut b = b"#?RADIANCE\n\n-Y 1 +X 65536\n".to_vec();
        b.extend_from_slice(&[128, 64, 32, 129, 1, 1, 1, 255, 1, 1, 1, 255]);
        let im = decode(&b, Path::new("old.hdr")).unwrap();
        assert_eq!(im.get(65535, 0), im.get(0, 0));
        assert_eq!(b.len() - b"#?RADIANCE\n\n-Y 1 +X 65536\n".len(), min_scanline_bytes(65536));
    }

    #[test]
    fn zero_count_old_style_repeats_do_not_shift_past_the_word() {
        // Nine (1,1,1,0) repeats in a row: each shifts the next count by 8 more bits.
        let mut b = b"#?RADIANCE\n\n-Y 1 +X 4\n".to_vec();
        b.extend_from_slice(&[128, 64, 32, 129]);
        for _ in 0..9 {
            b.extend_from_slice(&[1, 1, 1, 0]);
        }
        b.extend_from_slice(&[1, 1, 1, 1]);
        let e = decode(&b, Path::new("zero.hdr")).unwrap_err().to_string();
        assert!(e.contains("zero.hdr") && e.contains("scanline 1 of 1"), "{e}");
    }

    #[test]
    fn a_size_the_bytes_cannot_hold_is_an_error_before_allocating() {
        let p = Path::new("lie.hdr");
        let e = decode(b"#?RADIANCE\n\n-Y 8192 +X 16384\n\x02\x02\x40\x00", p).unwrap_err().to_string();
        assert!(e.starts_with("lie.hdr: the header claims 16384×8192 pixels but the file holds 4 bytes"), "{e}");
        let e = decode(b"#?RADIANCE\n\n-Y 100000 +X 100000\n", p).unwrap_err().to_string();
        assert!(e.contains("lie.hdr: image size 100000×100000 is too large"), "{e}");
        let e = decode(format!("#?RADIANCE\n\n-Y {0} +X {0}\n", usize::MAX).as_bytes(), p).unwrap_err().to_string();
        assert!(e.contains("too large"), "{e}");
    }

    #[test]
    fn errors_name_the_problem() {
        let p = Path::new("bad.hdr");
        let e = decode(b"P6\n", p).unwrap_err().to_string();
        assert!(e.contains("bad.hdr") && e.contains("magic"), "{e}");
        let e = decode(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", p).unwrap_err().to_string();
        assert!(e.contains("truncated"), "{e}");
        let e = decode(b"#?RADIANCE\n\n-Y 0 +X 4\n", p).unwrap_err().to_string();
        assert!(e.contains("zero size"), "{e}");
        let mut full = encode(&test_image(40, 4));
        full.truncate(full.len() - 10);
        let e = decode(&full, p).unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("scanline 4 of 4"), "{e}");
        let e = decode(b"#?RADIANCE\n\n-Y 2 Z 4\n", p).unwrap_err().to_string();
        assert!(e.contains("resolution"), "{e}");
    }
}
