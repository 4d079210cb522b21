//! OpenEXR through the `exr` crate: reads the first layer with R, G, B channels (any sample type:
//! half, float or uint; alpha dropped; a missing alpha is fine), or a luminance-only `Y` layer;
//! writes RGB, float or half, with lossless ZIP compression. Headers are checked against the
//! cap and the file's length before any pixel is allocated ([`check_headers`]).
//!
//! The common files (one scan-line part, NONE, ZIPS or ZIP compression, RGB, RGBA or Y in f16
//! or f32) are read by a fast path (`exr_io/fast.rs`: chunks in parallel, straight into the
//! image's rows) with the same result bit for bit; every other file, and any file the fast path
//! finds anything wrong with, goes through the `exr` crate's reader, which gives its result or
//! its error.
use crate::MapError;
use exr::prelude::*;
use std::io::Cursor;
use std::path::Path;

mod fast;

pub const MAGIC: [u8; 4] = [0x76, 0x2f, 0x31, 0x01];

pub fn decode(bytes: &[u8], file: &Path) -> std::result::Result<crate::Image, MapError> {
    if !bytes.starts_with(&MAGIC) {
        return Err(MapError::format(file, "wrong magic: an OpenEXR file starts with the bytes 76 2f 31 01"));
    }
    decode_reader(|| Ok(Cursor::new(bytes)), file)
}

/// Decode from a seekable reader (a buffered file: the pixels are decompressed block by block
/// straight into the [`crate::Image`], so a large EXR needs little more memory than its pixels).
/// `open` is called again for each pass: the header check ([`check_headers`]), the fast path
/// (once per worker thread), the RGB(A) read and the luminance-only fallback (a file that
/// cannot be opened again is an I/O error).
///
/// Every pixel of the image must come from a chunk of the file: the `exr` crate leaves the
/// pixels of a chunk that is missing (an offset table entry repeated, a chunk with the wrong
/// coordinates) at their initial value, so the reader tracks which were written and fails
/// if any were not.
pub fn decode_reader<R: std::io::Read + std::io::Seek + Send>(
    open: impl Fn() -> std::io::Result<R> + Sync,
    file: &Path,
) -> std::result::Result<crate::Image, MapError> {
    decode_reader_checked(open, file).map(|(im, _)| im)
}

/// [`decode_reader`], also telling whether every value is finite and non-negative (checked on
/// each row or pixel as it is stored, see [`crate::io::ReadImage::all_valid`]).
pub fn decode_reader_checked<R: std::io::Read + std::io::Seek + Send>(
    open: impl Fn() -> std::io::Result<R> + Sync,
    file: &Path,
) -> std::result::Result<(crate::Image, bool), MapError> {
    check_headers(open().map_err(|source| MapError::Io { file: file.to_path_buf(), source })?, file)?;
    if let Ok(done) = fast::read(&open) {
        return Ok(done);
    }
    decode_reader_exr_crate(open, file)
}

/// The fast path alone, on a file in memory: the image and whether every value is finite and
/// non-negative, or why the fast path does not take the file (for tests and benchmarks: the
/// readers fall back to the `exr` crate then). [`check_headers`] is not run.
pub fn decode_fast_path(bytes: &[u8]) -> std::result::Result<(crate::Image, bool), String> {
    fast::read(&|| Ok(Cursor::new(bytes))).map_err(|e| e.0)
}

/// The `exr` crate's reader alone, on a file in memory (no fast path; [`check_headers`] runs):
/// the reference the fast path is tested against.
pub fn decode_exr_crate(bytes: &[u8], file: &Path) -> std::result::Result<(crate::Image, bool), MapError> {
    check_headers(Cursor::new(bytes), file)?;
    decode_reader_exr_crate(|| Ok(Cursor::new(bytes)), file)
}

/// The `exr` crate's reader (after [`check_headers`]).
fn decode_reader_exr_crate<R: std::io::Read + std::io::Seek>(
    open: impl Fn() -> std::io::Result<R>,
    file: &Path,
) -> std::result::Result<(crate::Image, bool), MapError> {
    let open = || open().map_err(|source| MapError::Io { file: file.to_path_buf(), source });
    let read = read()
        .no_deep_data()
        .largest_resolution_level()
        .rgba_channels(
            |res, _| Pixels::new(res.width(), res.height()),
            |px: &mut Pixels, pos: Vec2<usize>, (r, g, b, _a): (f32, f32, f32, f32)| px.set(pos, [r, g, b]),
        )
        .first_valid_layer()
        .all_attributes()
        .from_buffered(open()?);
    match read {
        Ok(img) => img.layer_data.channel_data.pixels.into_image(file),
        Err(first) => {
            // No RGB layer: try a luminance-only (Y) image before giving up.
            if let Some(im) = decode_luminance(open()?, file) {
                return im;
            }
            Err(read_error(file, &first, "its pixel data", "not a readable OpenEXR RGB(A) image"))
        }
    }
}

/// An error of the `exr` crate as one line: the file ending early (an I/O end of file, or the
/// crate's "reference to missing bytes") is "truncated: the file ends before `part` does".
fn read_error(file: &Path, e: &exr::error::Error, part: &str, otherwise: &str) -> MapError {
    let msg = match e {
        exr::error::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => format!("truncated: the file ends before {part} does"),
        e if e.to_string().contains("missing bytes") => format!("truncated: the file ends before {part} does ({e})"),
        e => format!("{otherwise}: {e}"),
    };
    MapError::format(file, msg)
}

/// Pixels being decoded: RGB values and which pixels a chunk has written (one bit each).
struct Pixels {
    width: usize,
    height: usize,
    rgb: Vec<f32>,
    written: Vec<u64>,
    /// Bits of the sign or exponent-all-ones seen in any stored value (see
    /// [`crate::sanitize::all_valid`]): 0 when every value is finite and non-negative.
    invalid: u32,
}

impl Pixels {
    /// Sizes are within the cap ([`check_headers`] ran first); the `exr` crate calls this with
    /// the data window of the layer it reads.
    fn new(width: usize, height: usize) -> Self {
        let n = width * height;
        Pixels { width, height, rgb: vec![0.0; 3 * n], written: vec![0; n.div_ceil(64)], invalid: 0 }
    }

    #[inline]
    fn set(&mut self, pos: Vec2<usize>, rgb: [f32; 3]) {
        let k = pos.y() * self.width + pos.x();
        self.rgb[3 * k..3 * k + 3].copy_from_slice(&rgb);
        self.written[k / 64] |= 1 << (k % 64);
        for v in rgb {
            self.invalid |= (v.to_bits() >= 0x7f80_0000) as u32;
        }
    }

    fn into_image(self, file: &Path) -> std::result::Result<(crate::Image, bool), MapError> {
        let written: usize = self.written.iter().map(|w| w.count_ones() as usize).sum();
        let total = self.width * self.height;
        if written < total {
            return Err(MapError::format(
                file,
                format!("corrupt: {} of the {total} pixels are in no chunk of the file (chunks missing or repeated)", total - written),
            ));
        }
        let valid = self.invalid == 0;
        Ok((crate::Image::from_data(self.width, self.height, self.rgb).map_err(|e| e.with_file(file))?, valid))
    }
}

/// The header checks made before any pixel is allocated: for every part (layer) of the file,
/// its data window within [`crate::limits::MAX_IMAGE_PIXELS`], its samples (all channels, full
/// resolution) within [`crate::limits::MAX_DECODED_BYTES`], and the file long enough for what
/// the headers claim: an 8-byte offset-table entry and at least an 8-byte chunk header per
/// chunk (all resolution levels), and the full-resolution samples at the largest compression
/// ratio ([`crate::limits::MAX_COMPRESSION_RATIO`]; uncompressed: byte for byte).
pub fn check_headers<R: std::io::Read + std::io::Seek>(mut reader: R, file: &Path) -> std::result::Result<(), MapError> {
    use crate::limits::{check_image_size, MAX_COMPRESSION_RATIO, MAX_DECODED_BYTES};
    use std::io::SeekFrom;
    let io_err = |e: std::io::Error| MapError::Io { file: file.to_path_buf(), source: e };
    let file_bytes = reader.seek(SeekFrom::End(0)).map_err(io_err)?;
    reader.seek(SeekFrom::Start(0)).map_err(io_err)?;
    let meta = exr::meta::MetaData::read_from_buffered(std::io::BufReader::new(reader), false)
        .map_err(|e| read_error(file, &e, "its header", "not a readable OpenEXR file"))?;
    let mut need: u128 = 0;
    for header in &meta.headers {
        if header.deep {
            return Err(MapError::format(file, "deep OpenEXR data is not supported"));
        }
        let (w, h) = (header.layer_size.width(), header.layer_size.height());
        check_image_size(w, h).map_err(|e| e.with_file(file))?;
        let mut samples_bytes: u128 = 0;
        for ch in &header.channels.list {
            let (sx, sy) = (ch.sampling.x(), ch.sampling.y());
            if sx == 0 || sy == 0 {
                return Err(MapError::format(file, format!("corrupt: channel '{}' has a zero sampling rate", ch.name)));
            }
            samples_bytes += (w / sx) as u128 * (h / sy) as u128 * ch.sample_type.bytes_per_sample() as u128;
        }
        if samples_bytes > MAX_DECODED_BYTES as u128 {
            return Err(MapError::format(
                file,
                format!(
                    "{w}×{h} pixels of {} channels are {samples_bytes} bytes of samples, more than the {MAX_DECODED_BYTES} shlight decodes",
                    header.channels.list.len()
                ),
            ));
        }
        let ratio = if header.compression == exr::compression::Compression::Uncompressed { 1 } else { MAX_COMPRESSION_RATIO };
        need += header.chunk_count as u128 * 16 + samples_bytes.div_ceil(ratio as u128);
    }
    if (file_bytes as u128) < need {
        let (w, h) = meta.headers.first().map(|h| (h.layer_size.width(), h.layer_size.height())).unwrap_or((0, 0));
        return Err(MapError::format(
            file,
            format!(
                "the header claims {w}×{h} pixels but the file holds {file_bytes} bytes (truncated or corrupt: its chunks need at least {need})"
            ),
        ));
    }
    Ok(())
}

fn decode_luminance<R: std::io::Read + std::io::Seek>(reader: R, file: &Path) -> Option<std::result::Result<(crate::Image, bool), MapError>> {
    let img = read()
        .no_deep_data()
        .largest_resolution_level()
        .specific_channels()
        .required("Y")
        .collect_pixels(
            |res, _| Pixels::new(res.width(), res.height()),
            |px: &mut Pixels, pos: Vec2<usize>, (y,): (f32,)| px.set(pos, [y; 3]),
        )
        .first_valid_layer()
        .all_attributes()
        .from_buffered(reader)
        .ok()?;
    Some(img.layer_data.channel_data.pixels.into_image(file))
}

/// Sample precision of written EXR files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ExrPrecision {
    #[default]
    Float,
    Half,
}

pub fn encode(img: &crate::Image, precision: ExrPrecision) -> std::result::Result<Vec<u8>, MapError> {
    let (w, h) = (img.width(), img.height());
    let mut buf = Cursor::new(Vec::new());
    let res = match precision {
        ExrPrecision::Float => {
            let ch = SpecificChannels::rgb(|Vec2(x, y)| {
                let p = img.get(x, y);
                (p[0], p[1], p[2])
            });
            exr::image::Image::from_encoded_channels((w, h), Encoding::SMALL_LOSSLESS, ch).write().to_buffered(&mut buf)
        }
        ExrPrecision::Half => {
            let ch = SpecificChannels::rgb(|Vec2(x, y)| {
                let p = img.get(x, y);
                (f16::from_f32(p[0]), f16::from_f32(p[1]), f16::from_f32(p[2]))
            });
            exr::image::Image::from_encoded_channels((w, h), Encoding::SMALL_LOSSLESS, ch).write().to_buffered(&mut buf)
        }
    };
    res.map_err(|e| MapError::Invalid(format!("cannot encode OpenEXR: {e}")))?;
    Ok(buf.into_inner())
}

/// Write an RGBA EXR (for tests of the reader: alpha is dropped on reading).
pub fn encode_rgba_half(img: &crate::Image) -> std::result::Result<Vec<u8>, MapError> {
    let (w, h) = (img.width(), img.height());
    let mut buf = Cursor::new(Vec::new());
    let ch = SpecificChannels::rgba(|Vec2(x, y)| {
        let p = img.get(x, y);
        (f16::from_f32(p[0]), f16::from_f32(p[1]), f16::from_f32(p[2]), f16::from_f32(0.5))
    });
    exr::image::Image::from_encoded_channels((w, h), Encoding::FAST_LOSSLESS, ch)
        .write()
        .to_buffered(&mut buf)
        .map_err(|e| MapError::Invalid(format!("cannot encode OpenEXR: {e}")))?;
    Ok(buf.into_inner())
}
