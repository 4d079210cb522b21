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
