//! Image readers: Radiance RGBE, PFM, OpenEXR, PNG, JPEG (each through shlight's own wrapper).
//!
//! Each harness decodes the bytes as the CLI does (`io::decode_image`, signature first) and, when
//! that succeeds, checks what every reader promises: a non-empty image within the pixel cap.
//! The OpenEXR harness also runs the streaming reader `io::read_image` uses (`decode_reader`,
//! from an in-memory cursor: no temporary file) and checks that both paths agree, and that the
//! fast scan-line reader, wherever it accepts a file, gives the `exr` crate's own answer.
use shlight_maps::io::{self, exr_io};
use shlight_maps::limits::MAX_IMAGE_PIXELS;
use shlight_maps::Image;
use std::io::Cursor;
use std::path::Path;

/// What any successfully decoded image must be.
fn check(img: &Image) {
    assert!(img.width() > 0 && img.height() > 0);
    assert!(img.width() * img.height() <= MAX_IMAGE_PIXELS);
    assert_eq!(img.data().len(), 3 * img.width() * img.height());
}

fn decode(data: &[u8], name: &str) -> Option<Image> {
    let img = io::decode_image(data, Path::new(name)).ok()?;
    check(&img);
    Some(img)
}

pub fn hdr(data: &[u8]) {
    decode(data, "fuzz.hdr");
}
pub fn pfm(data: &[u8]) {
    decode(data, "fuzz.pfm");
}
pub fn exr(data: &[u8]) {
    let path = Path::new("fuzz.exr");
    let in_memory = decode(data, "fuzz.exr");
    let streamed = exr_io::decode_reader(|| Ok(Cursor::new(data)), path).ok();
    if let Some(img) = &streamed {
        check(img);
    }
    // The streaming reader skips the signature check `decode` does first; past it both must
    // agree, bit for bit (NaN payloads included).
    if data.starts_with(&exr_io::MAGIC) {
        let bits = |i: &Option<Image>| i.as_ref().map(|i| (i.width(), i.height(), i.data().iter().map(|v| v.to_bits()).collect::<Vec<_>>()));
        assert_eq!(bits(&in_memory), bits(&streamed), "decode and decode_reader disagree");
        // Whatever the fast path (scan-line NONE/ZIPS/ZIP) accepts, the `exr` crate's reader must
        // accept too, with the same bits: the fast path is only a faster route to its answer.
        if let Ok((fast, _)) = exr_io::decode_fast_path(data) {
            let reference = exr_io::decode_exr_crate(data, path).ok().map(|(img, _)| img);
            assert_eq!(bits(&Some(fast)), bits(&reference), "the OpenEXR fast path and the exr crate disagree");
        }
    }
}
pub fn png(data: &[u8]) {
    decode(data, "fuzz.png");
}
pub fn jpeg(data: &[u8]) {
    decode(data, "fuzz.jpg");
}
