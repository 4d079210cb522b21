//! The file readers' fast paths (issue 17): a PFM read row by row straight into the image, the
//! texel check fused into the PFM and OpenEXR readers (the separate sanitize pass skipped when
//! they saw nothing wrong). Checked against an independent PFM decoder written here from the
//! format's definition, on the real probes in data/probes, and the errors for bad texels
//! against the wording `sanitize` gives them.
use shlight_maps::io::{self, ImageFormat, WriteOptions};
use shlight_maps::load::load_input;
use shlight_maps::project::{project, Method, ProjectOptions};
use shlight_maps::sanitize::{all_valid, SanitizeReport};
use shlight_maps::{EnvMap, Image, Layout};
use std::path::{Path, PathBuf};

fn probe(name: &str) -> Image {
    io::read_image(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes").join(name)).unwrap()
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shlight-maps-file-reading-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A PFM file by hand: `PF`/`Pf`, the scale's sign for the byte order, rows bottom to top.
fn pfm_bytes(im: &Image, big_endian: bool, grey: bool) -> Vec<u8> {
    let (w, h) = (im.width(), im.height());
    let mut b = format!("{}\n{w} {h}\n{}\n", if grey { "Pf" } else { "PF" }, if big_endian { "1.0" } else { "-1.0" }).into_bytes();
    for y in (0..h).rev() {
        for x in 0..w {
            let p = im.get(x, y);
            let vals: &[f32] = if grey { &p[..1] } else { &p };
            for v in vals {
                b.extend_from_slice(&if big_endian { v.to_be_bytes() } else { v.to_le_bytes() });
            }
        }
    }
    b
}

/// The PFM format decoded from its definition, independently of the crate (whitespace-separated
/// width, height, scale; one whitespace byte; little endian when the scale is negative).
fn reference_pfm(bytes: &[u8]) -> Image {
    let grey = &bytes[..2] == b"Pf";
    let mut pos = 2;
    let mut tok = Vec::new();
    for _ in 0..3 {
        while bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        let s = pos;
        while !bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        tok.push(std::str::from_utf8(&bytes[s..pos]).unwrap().to_string());
    }
    pos += 1;
    let (w, h): (usize, usize) = (tok[0].parse().unwrap(), tok[1].parse().unwrap());
    let little = tok[2].parse::<f64>().unwrap() < 0.0;
    let nch = if grey { 1 } else { 3 };
    let mut data = vec![0.0f32; 3 * w * h];
    for row in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let k = pos + 4 * ((row * w + x) * nch + if grey { 0 } else { c });
                let b = [bytes[k], bytes[k + 1], bytes[k + 2], bytes[k + 3]];
                data[3 * ((h - 1 - row) * w + x) + c] = if little { f32::from_le_bytes(b) } else { f32::from_be_bytes(b) };
            }
        }
    }
    Image::from_data(w, h, data).unwrap()
}

#[test]
fn a_pfm_read_from_its_file_equals_the_reference_decoding_on_real_probes() {
    let d = temp_dir("probes");
    // The angular probe as given, and the lat-long probe as given.
    for (name, layout) in [("grace_probe.hdr", Layout::Angular), ("probulator_grace_latlong.hdr", Layout::LatLong)] {
        let im = probe(name);
        for (big, grey) in [(false, false), (true, false), (false, true), (true, true)] {
            let bytes = pfm_bytes(&im, big, grey);
            let p = d.join(format!("{name}-{big}-{grey}.pfm"));
            std::fs::write(&p, &bytes).unwrap();
            let want = reference_pfm(&bytes);
            let read = io::read_image_checked(&p).unwrap();
            // Bit for bit: the same floats in the same places.
            assert!(read.image == want, "{name} big endian {big} grey {grey}");
            assert!(read.all_valid, "{name}: a probe has no bad texel");
            assert_eq!(io::decode_image(&bytes, &p).unwrap(), want);
            // The whole of `shlight project`'s input path, with the fused check, against the
            // reference image's projection (sanitize found nothing to change in it).
            let (map, rep) = load_input(Some(&p), None, Some(layout), false).unwrap();
            assert_eq!(rep, SanitizeReport::default());
            let mut reference = EnvMap::new(layout, want).unwrap();
            assert_eq!(shlight_maps::sanitize::sanitize(&mut reference, false).unwrap(), SanitizeReport::default());
            for method in [Method::Auto, Method::PerTexel] {
                let opts = ProjectOptions { method, ..ProjectOptions::new(4) };
                let (a, b) = (project(&map, &opts).unwrap(), project(&reference, &opts).unwrap());
                for (x, y) in a.as_slice().iter().zip(b.as_slice()) {
                    assert!((x - y).abs() <= 1e-6 * y.abs().max(1e-3), "{name} {method:?}: {x} vs {y}");
                }
            }
        }
    }
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_header_padded_past_the_first_block_still_reads() {
    // The file reader parses the header from the first 4 KiB; a longer one is read whole.
    let d = temp_dir("padded");
    let mut im = Image::new(8, 4).unwrap();
    for (k, v) in im.data_mut().iter_mut().enumerate() {
        *v = k as f32 * 0.25;
    }
    let mut bytes = b"PF\n8".to_vec();
    bytes.extend(std::iter::repeat_n(b' ', 5000));
    bytes.extend_from_slice(&pfm_bytes(&im, false, false)[4..]);
    let p = d.join("padded.pfm");
    std::fs::write(&p, &bytes).unwrap();
    assert_eq!(io::read_image(&p).unwrap(), reference_pfm(&bytes));
    assert_eq!(reference_pfm(&bytes), im);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn the_fused_check_knows_every_kind_of_bad_value() {
    let sub = f32::from_bits(1); // the smallest subnormal
    for v in [0.0, sub, 1.0, f32::MAX] {
        assert!(all_valid(&[1.0, v, 2.0]), "{v}");
    }
    for v in [-0.0, -sub, -1.0, f32::MIN, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, -f32::NAN] {
        // Every position of a 16-value chunk and of the remainder.
        for at in [0, 7, 15, 16, 18] {
            let mut vals = vec![0.5f32; 19];
            vals[at] = v;
            assert!(!all_valid(&vals), "{v} at {at}");
        }
    }
}

/// The error `load_input` gives for `im` written as `name` (by its extension).
fn load_error(d: &Path, name: &str, im: &Image, layout: Layout) -> String {
    let p = d.join(name);
    let fmt = io::ImageFormat::from_extension(&p).unwrap();
    std::fs::write(&p, io::encode_image(im, fmt, &WriteOptions::default()).unwrap()).unwrap();
    load_input(Some(&p), None, Some(layout), false).unwrap_err().to_string()
}

#[test]
fn bad_texels_are_still_refused_naming_the_file() {
    let d = temp_dir("bad");
    let mut im = Image::new(16, 8).unwrap();
    im.data_mut().fill(0.25);
    for ext in ["pfm", "exr"] {
        let mut nan = im.clone();
        nan.set(5, 3, [f32::NAN, 0.0, 0.0]);
        nan.set(9, 6, [0.0, f32::INFINITY, 0.0]);
        let e = load_error(&d, &format!("nan.{ext}"), &nan, Layout::LatLong);
        let want = format!("{}: 2 texels are NaN or infinite (the first at x=5, y=3)", d.join(format!("nan.{ext}")).display());
        assert!(e.starts_with(&want) && e.contains("--sanitize"), "{e}");
        let mut neg = im.clone();
        neg.set(2, 1, [0.0, 0.0, -3.0]);
        let e = load_error(&d, &format!("neg.{ext}"), &neg, Layout::LatLong);
        assert!(e.starts_with(&format!("{}: 1 texel is negative (the first at x=2, y=1)", d.join(format!("neg.{ext}")).display())), "{e}");
        // −0.0 is not negative: the fused check sends it to the exact test, which accepts it.
        let mut negz = im.clone();
        negz.set(3, 3, [-0.0, 0.0, 0.0]);
        let p = d.join(format!("negzero.{ext}"));
        std::fs::write(&p, io::encode_image(&negz, ImageFormat::from_extension(&p).unwrap(), &WriteOptions::default()).unwrap()).unwrap();
        assert_eq!(load_input(Some(&p), None, None, false).unwrap().1, SanitizeReport::default());
        // Sanitizing zeroes them and counts them, as before.
        let p = d.join(format!("nan.{ext}"));
        let (m, rep) = load_input(Some(&p), None, None, true).unwrap();
        assert_eq!((rep.non_finite, rep.negative), (2, 0));
        assert_eq!((m.images()[0].get(5, 3), m.images()[0].get(9, 6)), ([0.0; 3], [0.0; 3]));
    }
    // Outside the domain of the layout, a bad texel is ignored (the corner of an angular map).
    let mut disc = Image::new(16, 16).unwrap();
    disc.data_mut().fill(1.0);
    disc.set(0, 0, [f32::NAN; 3]);
    let p = d.join("corner.pfm");
    std::fs::write(&p, io::pfm::encode(&disc)).unwrap();
    assert_eq!(load_input(Some(&p), None, Some(Layout::Angular), false).unwrap().1, SanitizeReport::default());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn rgbe_decoded_in_parallel_equals_the_image_crate_on_the_real_probes() {
    // The `image` crate decodes `m · 2^(e−136)` (RgbeDecoding::Truncated): the same floats, bit
    // for bit; shlight's default adds half a mantissa step, `(m + ½) · 2^(e−136)`.
    use shlight_maps::io::hdr::{decode_with, RgbeDecoding};
    for name in ["grace_probe.hdr", "probulator_grace_latlong.hdr", "rnl_cross.hdr"] {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes").join(name);
        let bytes = std::fs::read(&p).unwrap();
        let dec = image::codecs::hdr::HdrDecoder::new(std::io::Cursor::new(&bytes)).unwrap();
        let theirs = image::DynamicImage::from_decoder(dec).unwrap().into_rgb32f();
        let truncated = decode_with(&bytes, &p, RgbeDecoding::Truncated).unwrap();
        assert_eq!((truncated.width() as u32, truncated.height() as u32), theirs.dimensions());
        assert!(truncated.data() == theirs.as_raw().as_slice(), "{name}");
        // Midpoint (what read_image gives): every non-black channel lies above its truncated
        // value (by half a mantissa step), black stays black.
        let mid = decode_with(&bytes, &p, RgbeDecoding::Midpoint).unwrap();
        let read = io::read_image_checked(&p).unwrap();
        assert!(read.all_valid && read.image == mid, "{name}");
        for (m, t) in mid.data().iter().zip(truncated.data()) {
            assert!(*m > *t || (*m == 0.0 && *t == 0.0), "{name}: {m} vs {t}");
        }
    }
}

// ---- Radiance RGBE streamed through a bounded buffer (issue 17, part 1) ----

/// A reader that hands out its bytes a few at a time (1 to 13 per call, cycling), like a pipe
/// or a slow disk: reads that stop short of the buffer and of scanline ends.
struct Trickle<'a> {
    bytes: &'a [u8],
    calls: usize,
}

impl std::io::Read for Trickle<'_> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        self.calls += 1;
        let n = (1 + self.calls % 13).min(out.len()).min(self.bytes.len());
        out[..n].copy_from_slice(&self.bytes[..n]);
        self.bytes = &self.bytes[n..];
        Ok(n)
    }
}

/// `read_stream` over `bytes` with a `buffer`-byte buffer, fed by [`Trickle`] or all at once.
fn rgbe_stream(bytes: &[u8], name: &str, decoding: shlight_maps::io::hdr::RgbeDecoding, buffer: usize, trickle: bool) -> Result<Image, String> {
    use shlight_maps::io::hdr::read_stream;
    let p = Path::new(name);
    let r = if trickle {
        read_stream(Trickle { bytes, calls: 0 }, bytes.len() as u64, p, decoding, buffer)
    } else {
        read_stream(bytes, bytes.len() as u64, p, decoding, buffer)
    };
    r.map_err(|e| e.to_string())
}

/// RGBE to a float from the format's definition, in f64 (exact, then exact in f32): mantissa
/// `m`, exponent byte `e`, `(m + half)·2^(e−136)`, black for `e = 0`.
fn rgbe_reference(m: u8, e: u8, half: f64) -> f32 {
    if e == 0 {
        0.0
    } else {
        ((m as f64 + half) * 2f64.powi(e as i32 - 136)) as f32
    }
}

/// New-style RLE of one scanline, written here from the format's definition (independently of
/// the crate's writer): `2 2 W/256 W%256`, then per channel runs `(128 + n, v)` of 3 to 127
/// equal bytes and literal packets `(n, n bytes)` of at most 128.
fn rle_scanline(px: &[[u8; 4]]) -> Vec<u8> {
    let w = px.len();
    let mut out = vec![2, 2, (w >> 8) as u8, (w & 0xff) as u8];
    for c in 0..4 {
        let p: Vec<u8> = px.iter().map(|q| q[c]).collect();
        let mut x = 0;
        let mut lit: Vec<u8> = Vec::new();
        let flush = |lit: &mut Vec<u8>, out: &mut Vec<u8>| {
            for chunk in lit.chunks(128) {
                out.push(chunk.len() as u8);
                out.extend_from_slice(chunk);
            }
            lit.clear();
        };
        while x < w {
            let mut n = 1;
            while x + n < w && n < 127 && p[x + n] == p[x] {
                n += 1;
            }
            if n >= 3 {
                flush(&mut lit, &mut out);
                out.extend_from_slice(&[128 + n as u8, p[x]]);
                x += n;
            } else {
                lit.push(p[x]);
                x += 1;
            }
        }
        flush(&mut lit, &mut out);
    }
    out
}

/// Flat pixels, a repeated pixel written as an old-style `(1,1,1,n)` repeat.
fn flat_scanline(px: &[[u8; 4]]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut x = 0;
    while x < px.len() {
        out.extend_from_slice(&px[x]);
        let mut n = 0;
        while x + 1 + n < px.len() && n < 255 && px[x + 1 + n] == px[x] {
            n += 1;
        }
        if n > 0 {
            out.extend_from_slice(&[1, 1, 1, n as u8]);
        }
        x += 1 + n;
    }
    out
}

#[test]
fn rgbe_every_exponent_and_orientation_streamed_equals_the_definition() {
    use shlight_maps::io::hdr::{decode_with, RgbeDecoding};
    // 16×32 pixels: exponent bytes cycle through all 256 (row 0 holds the subnormal scales of
    // e = 1..10), every fifth pixel black (e = 0) with non-zero mantissas, runs of equal
    // mantissas and exponents next to literals.
    let (w, h) = (16usize, 32usize);
    let px = |x: usize, y: usize| -> [u8; 4] {
        let k = x + w * y;
        let e = if k % 5 == 3 { 0 } else { (k % 256) as u8 };
        let run = x / 4 % 2 == 0; // 4-pixel runs of one value in r
        [if run { 200 } else { (k * 37 % 256) as u8 }, (k * 91 + 5) as u8, 255 - (k % 256) as u8, e]
    };
    for res in ["-Y 32 +X 16", "+Y 32 +X 16", "-Y 32 -X 16", "+Y 32 -X 16", "+X 16 -Y 32", "-X 16 +Y 32", "+X 16 +Y 32", "-X 16 -Y 32"] {
        let t: Vec<&str> = res.split(' ').collect();
        let (n1, n2): (usize, usize) = (t[1].parse().unwrap(), t[3].parse().unwrap());
        let mut b = format!("#?RADIANCE\n# by hand\nFORMAT=32-bit_rle_rgbe\n\n{res}\n").into_bytes();
        for a in 0..n1 {
            // Scanline a, pixel j: `-Y`/`+X` count from the top/left, `+Y`/`-X` from the bottom/right.
            let line: Vec<[u8; 4]> = (0..n2)
                .map(|j| {
                    let along = |axis: &str, i: usize, n: usize| if axis.starts_with('-') ^ axis.ends_with('X') { i } else { n - 1 - i };
                    let (ia, ib) = (along(t[0], a, n1), along(t[2], j, n2));
                    if t[0].ends_with('Y') { px(ib, ia) } else { px(ia, ib) }
                })
                .collect();
            // RLE where it applies (scanlines of 8 to 32767 pixels), every third one flat.
            b.extend(if a % 3 == 2 { flat_scanline(&line) } else { rle_scanline(&line) });
        }
        for (decoding, half) in [(RgbeDecoding::Midpoint, 0.5), (RgbeDecoding::Truncated, 0.0)] {
            let mem = decode_with(&b, Path::new("o.hdr"), decoding).unwrap();
            assert_eq!((mem.width(), mem.height()), (w, h), "{res}");
            for y in 0..h {
                for x in 0..w {
                    let p = px(x, y);
                    let want = [0, 1, 2].map(|c| rgbe_reference(p[c], p[3], half));
                    assert_eq!(mem.get(x, y).map(f32::to_bits), want.map(f32::to_bits), "{res} {decoding:?} ({x}, {y}): {p:?}");
                }
            }
            // Buffers smaller than a scanline, and a few scanlines; whole and trickled reads.
            for buffer in [1, 7, 64, 150, 1000] {
                for trickle in [false, true] {
                    let s = rgbe_stream(&b, "o.hdr", decoding, buffer, trickle).unwrap();
                    assert!(s == mem, "{res} {decoding:?}: buffer {buffer}, trickle {trickle}");
                }
            }
        }
    }
}

#[test]
fn rgbe_streamed_through_small_buffers_equals_the_image_crate_on_real_probes() {
    // Scanlines straddle every refill; the `image` crate is the independent reference for the
    // truncated decoding, the in-memory decoder for the default.
    use shlight_maps::io::hdr::{decode_with, RgbeDecoding};
    for name in ["probulator_grace_latlong.hdr", "grace_cross.hdr"] {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes").join(name);
        let bytes = std::fs::read(&p).unwrap();
        let theirs = image::load_from_memory_with_format(&bytes, image::ImageFormat::Hdr).unwrap().to_rgb32f();
        let mid = decode_with(&bytes, Path::new(name), RgbeDecoding::Midpoint).unwrap();
        for (buffer, trickle) in [(100, true), (4099, false), (65536, true)] {
            let t = rgbe_stream(&bytes, name, RgbeDecoding::Truncated, buffer, trickle).unwrap();
            assert!(t.data() == theirs.as_raw().as_slice(), "{name}: buffer {buffer}");
            let m = rgbe_stream(&bytes, name, RgbeDecoding::Midpoint, buffer, trickle).unwrap();
            assert!(m == mid, "{name}: buffer {buffer}");
        }
    }
}

#[test]
fn rgbe_a_header_and_a_scanline_longer_than_the_buffer_still_read() {
    use shlight_maps::io::hdr::{decode_with, RgbeDecoding};
    // A 3000-byte comment line, scanlines of 300 pixels (~1.2 KB): the buffer grows for both.
    let line: Vec<[u8; 4]> = (0..300).map(|x| [(x * 7 % 256) as u8, (x % 256) as u8, 3, 120 + (x % 9) as u8]).collect();
    let mut b = format!("#?RADIANCE\n# {}\nFORMAT=32-bit_rle_rgbe\n\n-Y 3 +X 300\n", "c".repeat(3000)).into_bytes();
    for _ in 0..3 {
        b.extend(rle_scanline(&line));
    }
    let mem = decode_with(&b, Path::new("long.hdr"), RgbeDecoding::Midpoint).unwrap();
    assert_eq!(mem.get(299, 2), [0, 1, 2].map(|c| rgbe_reference(line[299][c], line[299][3], 0.5)));
    for buffer in [16, 512] {
        assert!(rgbe_stream(&b, "long.hdr", RgbeDecoding::Midpoint, buffer, true).unwrap() == mem, "buffer {buffer}");
    }
}

#[test]
fn rgbe_cut_at_and_around_a_buffer_boundary_gives_the_in_memory_error_naming_the_file() {
    use shlight_maps::io::hdr::{decode_with, RgbeDecoding, STREAM_BUFFER_BYTES};
    let bytes = std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/grace_probe.hdr")).unwrap();
    assert!(bytes.len() > STREAM_BUFFER_BYTES + 5000);
    let d = temp_dir("rgbe-cut");
    let p = d.join("cut.hdr");
    // From the file (read_image streams through STREAM_BUFFER_BYTES): cuts at the end of the
    // first buffer and next to it, inside a scanline.
    for cut in [STREAM_BUFFER_BYTES - 1, STREAM_BUFFER_BYTES, STREAM_BUFFER_BYTES + 1, STREAM_BUFFER_BYTES + 1234] {
        let want = decode_with(&bytes[..cut], &p, RgbeDecoding::Midpoint).unwrap_err().to_string();
        assert!(want.starts_with(&format!("{}: truncated or corrupt: scanline ", p.display())), "{want}");
        std::fs::write(&p, &bytes[..cut]).unwrap();
        let got = io::read_image(&p).unwrap_err().to_string();
        assert_eq!(got, want, "cut at {cut}");
    }
    std::fs::remove_dir_all(&d).unwrap();
    // Small buffers: a cut at every multiple of the buffer in the first scanlines, and a byte
    // flipped into a bad count a few buffers in (corrupt, not short: reported at once).
    let head = bytes.windows(2).position(|w| w == b"\n-").unwrap() + 1;
    let head = head + bytes[head..].iter().position(|&b| b == b'\n').unwrap() + 1;
    let buffer = 256;
    for k in 1..12 {
        let cut = head + k * buffer + 3;
        let cut_bytes = &bytes[..cut];
        let want = decode_with(cut_bytes, Path::new("cut.hdr"), RgbeDecoding::Midpoint).unwrap_err().to_string();
        for cut_at_boundary in [cut, cut - 3] {
            let c = &bytes[..cut_at_boundary];
            let want = if cut_at_boundary == cut { want.clone() } else { decode_with(c, Path::new("cut.hdr"), RgbeDecoding::Midpoint).unwrap_err().to_string() };
            for trickle in [false, true] {
                assert_eq!(rgbe_stream(c, "cut.hdr", RgbeDecoding::Midpoint, buffer, trickle).unwrap_err(), want, "cut at {cut_at_boundary}");
            }
        }
    }
    let mut bad = bytes.clone();
    // The first count byte of scanline 10's red plane, made a zero literal count.
    let mut at = head;
    for _ in 0..9 {
        // Skip a scanline: 4 header bytes, then per channel packets up to 1000 pixels.
        at += 4;
        for _ in 0..4 {
            let mut x = 0;
            while x < 1000 {
                let c = bad[at] as usize;
                if c > 128 {
                    at += 2;
                    x += c - 128;
                } else {
                    at += 1 + c;
                    x += c;
                }
            }
        }
    }
    bad[at + 4] = 0;
    let want = decode_with(&bad, Path::new("bad.hdr"), RgbeDecoding::Midpoint).unwrap_err().to_string();
    assert_eq!(want, "bad.hdr: truncated or corrupt: scanline 10 of 1000: a bad literal count");
    assert_eq!(rgbe_stream(&bad, "bad.hdr", RgbeDecoding::Midpoint, buffer, true).unwrap_err(), want);
}

// ---------------------------------------------------------------------------------------------
// OpenEXR fast path (issue 17, part 1): single-part scan-line NONE / ZIPS / ZIP files with RGB,
// RGBA or Y channels in f16 or f32 are read by `exr_io`'s own chunk decoder; the reference is
// the `exr` crate's reader (`exr_io::decode_exr_crate`), an independent implementation, and the
// samples written. Anything the fast path declines must give what the `exr` crate gives.

use exr::prelude::{
    AnyChannel, AnyChannels, Blocks, Compression, Encoding, FlatSamples, Layer, LayerAttributes, LineOrder, Vec2, WritableImage,
};
use shlight_maps::io::exr_io;

/// A sample of the test images: smooth (so that ZIP compresses it), or with `wild` every fifth
/// value arbitrary bits (NaN payloads, infinities, negatives, subnormals included).
fn exr_sample(x: usize, y: usize, c: usize, wild: bool, rng: &mut u32) -> u32 {
    *rng = rng.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
    if wild && (x + 3 * y + c).is_multiple_of(5) {
        *rng
    } else {
        (0.01 + (x * 7 + y * 3 + c * 11) as f32 / 64.0).to_bits()
    }
}

/// One channel: name and whether it is f16.
type ExrChannel = (&'static str, bool);

/// An OpenEXR file written by the `exr` crate: scan lines, increasing line order, the data
/// window at `origin`. Returns the bytes and, per pixel, the RGB values a reader must give
/// (alpha dropped, Y in all three; f16 samples as `half` widens them).
fn exr_test_file(w: usize, h: usize, origin: (i32, i32), channels: &[ExrChannel], compression: Compression, wild: bool) -> (Vec<u8>, Vec<f32>) {
    let mut rng = 7u32;
    let mut want = vec![0.0f32; 3 * w * h];
    let mut list = exr::prelude::SmallVec::new();
    for (c, &(name, half)) in channels.iter().enumerate() {
        let bits: Vec<u32> = (0..w * h).map(|k| exr_sample(k % w, k / w, c, wild, &mut rng)).collect();
        let (samples, values): (FlatSamples, Vec<f32>) = if half {
            let hv: Vec<half::f16> = bits.iter().map(|&b| half::f16::from_bits((b >> 16) as u16 ^ (b as u16))).collect();
            let hv: Vec<half::f16> = if wild { hv } else { bits.iter().map(|&b| half::f16::from_f32(f32::from_bits(b))).collect() };
            let vals = hv.iter().map(|v| v.to_f32()).collect();
            (FlatSamples::F16(hv), vals)
        } else {
            let fv: Vec<f32> = bits.iter().map(|&b| f32::from_bits(b)).collect();
            (FlatSamples::F32(fv.clone()), fv)
        };
        let targets: &[usize] = match name {
            "R" => &[0],
            "G" => &[1],
            "B" => &[2],
            "Y" => &[0, 1, 2],
            _ => &[],
        };
        for (k, v) in values.iter().enumerate() {
            for &t in targets {
                want[3 * k + t] = *v;
            }
        }
        list.push(AnyChannel::new(name, samples));
    }
    let encoding = Encoding { compression, blocks: Blocks::ScanLines, line_order: LineOrder::Increasing };
    let attributes = LayerAttributes::default().with_position(Vec2(origin.0, origin.1));
    let layer = Layer::new((w, h), attributes, encoding, AnyChannels::sort(list));
    let mut buf = std::io::Cursor::new(Vec::new());
    exr::image::Image::from_layer(layer).write().to_buffered(&mut buf).unwrap();
    (buf.into_inner(), want)
}

fn bits_of(r: &Result<(Image, bool), shlight_maps::MapError>) -> Result<(usize, usize, bool, Vec<u32>), String> {
    match r {
        Ok((im, valid)) => Ok((im.width(), im.height(), *valid, im.data().iter().map(|v| v.to_bits()).collect())),
        Err(e) => Err(e.to_string()),
    }
}

/// Two decodings the same (sizes, validity flag, every value's bits, or the error), saying
/// where they first differ.
fn assert_same_decoding(a: &Result<(usize, usize, bool, Vec<u32>), String>, b: &Result<(usize, usize, bool, Vec<u32>), String>, tag: &str) {
    match (a, b) {
        (Ok(x), Ok(y)) => {
            assert_eq!((x.0, x.1, x.2), (y.0, y.1, y.2), "{tag}: sizes and validity");
            if let Some(k) = (0..x.3.len()).find(|&k| x.3[k] != y.3[k]) {
                panic!("{tag}: value {k} (pixel {}, channel {}) has bits {:#x}, not {:#x}", k / 3, k % 3, x.3[k], y.3[k]);
            }
        }
        (Err(x), Err(y)) => assert_eq!(x, y, "{tag}"),
        _ => panic!("{tag}: {:?} against {:?}", a.as_ref().map(|_| "an image"), b.as_ref().map(|_| "an image")),
    }
}

#[test]
fn exr_fast_path_equals_the_exr_crate_bit_for_bit() {
    let d = temp_dir("exr-fast");
    let rgb: &[ExrChannel] = &[("R", false), ("G", false), ("B", false)];
    let layouts: [(&str, Vec<ExrChannel>); 4] = [
        ("rgb", rgb.to_vec()),
        ("rgba", vec![("R", false), ("G", false), ("B", false), ("A", false)]),
        ("y", vec![("Y", false)]),
        // Mixed sample types in one file.
        ("mixed", vec![("R", true), ("G", false), ("B", true), ("A", false)]),
    ];
    let mut compressed_checked = 0;
    for compression in [Compression::Uncompressed, Compression::ZIP1, Compression::ZIP16] {
        for (name, chans) in &layouts {
            for half in [false, true] {
                // 37 wide (odd), 45 high (not a multiple of 16: the last ZIP chunk has 13 lines);
                // 701×20: a ZIP chunk wider than a worker's band, read into its own rows.
                for (wild, (w, h)) in [(false, (37, 45)), (true, (37, 45)), (false, (701, 20)), (true, (701, 20))] {
                    let chans: Vec<ExrChannel> = chans.iter().map(|&(n, h)| (n, if *name == "mixed" { h } else { half })).collect();
                    let origin = if wild { (-3, 7) } else { (0, 0) };
                    let (b, want) = exr_test_file(w, h, origin, &chans, compression, wild);
                    let tag = format!("{compression:?} {name} half={half} wild={wild} {w}x{h}");
                    let raw_bytes: usize = w * h * chans.iter().map(|c| if c.1 { 2 } else { 4 }).sum::<usize>();
                    if compression != Compression::Uncompressed && !wild && b.len() < raw_bytes * 3 / 4 {
                        compressed_checked += 1; // the chunks were inflated, not stored raw
                    }
                    let p = Path::new("t.exr");
                    let reference = exr_io::decode_exr_crate(&b, p);
                    let fast = exr_io::decode_fast_path(&b).unwrap_or_else(|why| panic!("{tag}: the fast path declined: {why}"));
                    assert_same_decoding(&bits_of(&Ok(fast.clone())), &bits_of(&reference), &tag);
                    let written = Ok((w, h, fast.1, want.iter().map(|v| v.to_bits()).collect()));
                    assert_same_decoding(&bits_of(&Ok(fast.clone())), &written, &format!("{tag}: against the samples written"));
                    assert_eq!(fast.1, all_valid(&want), "{tag}");
                    assert_eq!(fast.1, !wild, "{tag}");
                    // Through a file (the readers `read_image` uses) and from memory.
                    let f = d.join("t.exr");
                    std::fs::write(&f, &b).unwrap();
                    let from_file = io::read_image_checked(&f).unwrap();
                    assert_same_decoding(&bits_of(&Ok((from_file.image, from_file.all_valid))), &bits_of(&reference), &format!("{tag} (file)"));
                    assert_same_decoding(&bits_of(&io::decode_image(&b, p).map(|im| (im, fast.1))), &bits_of(&reference), &format!("{tag} (memory)"));
                }
            }
        }
    }
    assert!(compressed_checked >= 24, "only {compressed_checked} ZIP files compressed");
}

/// The offset table of a scan-line file written by the `exr` crate (`n` entries, right before
/// the first chunk, increasing).
fn exr_table(b: &[u8], n: usize) -> usize {
    (0..b.len() - 8 * n)
        .find(|&k| {
            let v: Vec<u64> = (0..n).map(|i| u64::from_le_bytes(b[k + 8 * i..k + 8 * i + 8].try_into().unwrap())).collect();
            v[0] as usize == k + 8 * n && v.windows(2).all(|p| p[0] < p[1]) && (v[n - 1] as usize) < b.len()
        })
        .expect("offset table")
}

/// The data window's last line (box2i: xmin, ymin, xmax, ymax) set to `ymax`.
fn exr_with_ymax(b: &[u8], ymax: i32) -> Vec<u8> {
    let key = b"dataWindow\0box2i\0";
    let k = b.windows(key.len()).position(|m| m == key).unwrap() + key.len() + 4;
    let mut out = b.to_vec();
    out[k + 12..k + 16].copy_from_slice(&ymax.to_le_bytes());
    out
}

/// The file taken apart: the bytes before the offset table, and each chunk's line and data.
fn exr_split(b: &[u8], n: usize) -> (Vec<u8>, Vec<(i32, Vec<u8>)>) {
    let t = exr_table(b, n);
    let chunks = (0..n)
        .map(|i| {
            let o = u64::from_le_bytes(b[t + 8 * i..t + 8 * i + 8].try_into().unwrap()) as usize;
            let y = i32::from_le_bytes(b[o..o + 4].try_into().unwrap());
            let len = i32::from_le_bytes(b[o + 4..o + 8].try_into().unwrap()) as usize;
            (y, b[o + 8..o + 8 + len].to_vec())
        })
        .collect();
    (b[..t].to_vec(), chunks)
}

/// Put a file together: `order` says which chunk goes where in the file; the table points at
/// chunk `i`'s place unless `table` overrides it; `size` overrides a chunk's size field.
fn exr_join(head: &[u8], chunks: &[(i32, Vec<u8>)], order: &[usize], table: impl Fn(usize, &[u64]) -> u64, size: impl Fn(usize, usize) -> i64) -> Vec<u8> {
    let n = chunks.len();
    let mut at = vec![0u64; n];
    let mut body = Vec::new();
    let start = (head.len() + 8 * n) as u64;
    for &i in order {
        at[i] = start + body.len() as u64;
        body.extend_from_slice(&chunks[i].0.to_le_bytes());
        body.extend_from_slice(&(size(i, chunks[i].1.len()) as i32).to_le_bytes());
        body.extend_from_slice(&chunks[i].1);
    }
    let mut out = head.to_vec();
    for i in 0..n {
        out.extend_from_slice(&table(i, &at).to_le_bytes());
    }
    out.extend_from_slice(&body);
    out
}

#[test]
fn exr_fast_path_declines_odd_files_and_the_exr_crate_decides() {
    // 37 wide: a worker's band holds all chunks; 701: one ZIP chunk, read into its own rows.
    for w in [37, 701] {
        exr_odd_files(w);
    }
}

fn exr_odd_files(w: usize) {
    // ZIP (16 lines) w×45: 3 chunks; uncompressed: 45.
    let rgb: &[ExrChannel] = &[("R", false), ("G", false), ("B", false)];
    let (zip, _) = exr_test_file(w, 45, (0, 0), rgb, Compression::ZIP16, false);
    let (none, _) = exr_test_file(w, 45, (0, 0), rgb, Compression::Uncompressed, false);
    let p = Path::new("odd.exr");
    let original = bits_of(&exr_io::decode_exr_crate(&zip, p));
    assert!(original.is_ok());
    let (head, chunks) = exr_split(&zip, 3);
    let same = |i: usize, at: &[u64]| at[i];
    let keep = |_: usize, len: usize| len as i64;
    // Put back together unchanged: the fast path takes it.
    let rejoined = exr_io::decode_fast_path(&exr_join(&head, &chunks, &[0, 1, 2], same, keep)).expect("the fast path takes the file put back together");
    assert_same_decoding(&bits_of(&Ok(rejoined)), &original, "put back together");
    let raw_len = |i: usize| w * 12 * if i == 2 { 13 } else { 16 };
    let mut deflate = libdeflater::Compressor::new(libdeflater::CompressionLvl::default());
    let mut zlib = |data: &[u8]| {
        let mut out = vec![0u8; deflate.zlib_compress_bound(data.len())];
        let n = deflate.zlib_compress(data, &mut out).unwrap();
        out.truncate(n);
        out
    };
    let inflates_to = |n: usize, zlib: &mut dyn FnMut(&[u8]) -> Vec<u8>| {
        let mut c = chunks.clone();
        c[1].1 = zlib(&vec![3u8; n]);
        c
    };
    let short = inflates_to(raw_len(1) - 2, &mut zlib);
    let long = inflates_to(raw_len(1) + 16, &mut zlib);
    let mut flipped = chunks.clone();
    let mid = flipped[1].1.len() / 2;
    flipped[1].1[mid] ^= 0x55;
    let mut missing_line = chunks.clone();
    missing_line[2] = chunks[1].clone(); // chunk 1 stored twice, lines 32..44 in no chunk
    let cases: Vec<(&str, Vec<u8>, bool)> = vec![
        // Chunks stored in reverse order (decreasing line order): the fast path reads them too.
        ("reversed storage", exr_join(&head, &chunks, &[2, 1, 0], same, keep), true),
        // The table's entries swapped: the chunks' lines disagree with their places in the table.
        ("table swapped", exr_join(&head, &chunks, &[0, 1, 2], |i, at| at[[1, 0, 2][i]], keep), false),
        ("table repeated", exr_join(&head, &chunks, &[0, 1, 2], |_, at| at[0], keep), false),
        ("offset past the end", exr_join(&head, &chunks, &[0, 1, 2], |i, at| if i == 1 { 1 << 40 } else { at[i] }, keep), false),
        ("offset into the table", exr_join(&head, &chunks, &[0, 1, 2], |i, at| if i == 1 { head.len() as u64 } else { at[i] }, keep), false),
        ("size past the next chunk", exr_join(&head, &chunks, &[0, 1, 2], same, |i, len| if i == 0 { len as i64 + 100 } else { len as i64 }), false),
        ("size negative", exr_join(&head, &chunks, &[0, 1, 2], same, |i, len| if i == 1 { -5 } else { len as i64 }), false),
        ("inflates short", exr_join(&head, &short, &[0, 1, 2], same, keep), false),
        ("inflates long", exr_join(&head, &long, &[0, 1, 2], same, keep), false),
        ("deflate data corrupt", exr_join(&head, &flipped, &[0, 1, 2], same, keep), false),
        ("lines missing", exr_join(&head, &missing_line, &[0, 1, 2], same, keep), false),
        ("truncated in a chunk", zip[..zip.len() - 40].to_vec(), false),
        // A data window of 2^30 lines: refused before the offset table is allocated.
        ("huge data window", exr_with_ymax(&zip, 1 << 30), false),
        ("uncompressed truncated", none[..none.len() - 7].to_vec(), false),
    ];
    for (what, b, fast_takes) in cases {
        let what = &format!("{what} (width {w})");
        let fast = exr_io::decode_fast_path(&b);
        assert_eq!(fast.is_ok(), fast_takes, "{what}: {:?}", fast.as_ref().err());
        let reference = bits_of(&exr_io::decode_exr_crate(&b, p));
        let got = bits_of(&io::decode_image(&b, p).map(|im| (im, true)));
        // The reader gives what the exr crate gives: the same pixels, or the same error.
        match (&got, &reference) {
            (Ok(g), Ok(r)) => assert!(g.3 == r.3, "{what}: not the exr crate's pixels"),
            (Err(g), Err(r)) => assert_eq!(g, r, "{what}"),
            _ => panic!("{what}: {:?} against the exr crate's {:?}", got.as_ref().err(), reference.as_ref().err()),
        }
        if let Err(e) = &got {
            assert!(e.starts_with("odd.exr: "), "{what}: {e}");
        }
        if what.starts_with("reversed storage") || what.starts_with("table swapped") {
            assert!(got.as_ref().ok().map(|g| &g.3) == original.as_ref().ok().map(|o| &o.3), "{what}: not the original image");
        }
        if what.starts_with("table repeated") || what.starts_with("lines missing") {
            assert!(got.as_ref().is_err_and(|e| e.contains("in no chunk")), "{what}: {:?}", got.as_ref().err());
        }
    }
}
