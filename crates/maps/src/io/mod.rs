//! Reading and writing images: Radiance `.hdr`, OpenEXR, PFM, PNG and JPEG in; `.hdr`, `.exr`,
//! `.pfm` and `.png` (exposure + tone map, sRGB) out. Everything goes through [`Image`]
//! (linear RGB f32, row 0 at the top).
//!
//! The format of an input is told by its first bytes (so a mis-named file still reads); a file
//! that matches no known signature is reported against the format its extension names. Writers
//! encode to bytes in memory; writing them (atomically) is the caller's business.
pub mod exr_io;
pub mod hdr;
pub mod ldr;
pub mod pfm;

pub use exr_io::ExrPrecision;
pub use ldr::ToneMap;

use crate::{Image, MapError};
use std::path::Path;

/// The image file formats shlight knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Hdr,
    Exr,
    Pfm,
    Png,
    Jpeg,
}

impl ImageFormat {
    /// The format a file name's extension names (case-insensitive), if any.
    pub fn from_extension(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "hdr" | "pic" | "rgbe" => ImageFormat::Hdr,
            "exr" => ImageFormat::Exr,
            "pfm" => ImageFormat::Pfm,
            "png" => ImageFormat::Png,
            "jpg" | "jpeg" => ImageFormat::Jpeg,
            _ => return None,
        })
    }

    /// The format the first bytes of a file identify, if any.
    pub fn from_magic(bytes: &[u8]) -> Option<Self> {
        if bytes.starts_with(b"#?") {
            Some(ImageFormat::Hdr)
        } else if bytes.starts_with(&exr_io::MAGIC) {
            Some(ImageFormat::Exr)
        } else if (bytes.starts_with(b"PF") || bytes.starts_with(b"Pf")) && bytes.get(2).is_some_and(|b| b.is_ascii_whitespace()) {
            Some(ImageFormat::Pfm)
        } else if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            Some(ImageFormat::Png)
        } else if bytes.starts_with(&[0xff, 0xd8, 0xff]) {
            Some(ImageFormat::Jpeg)
        } else {
            None
        }
    }

    /// Whether shlight can write this format (JPEG is input only).
    pub fn writable(self) -> bool {
        !matches!(self, ImageFormat::Jpeg)
    }

    pub fn name(self) -> &'static str {
        match self {
            ImageFormat::Hdr => "Radiance HDR",
            ImageFormat::Exr => "OpenEXR",
            ImageFormat::Pfm => "PFM",
            ImageFormat::Png => "PNG",
            ImageFormat::Jpeg => "JPEG",
        }
    }
}

/// Read an image file of any supported format: a regular file (a device, FIFO or folder is
/// refused: those can block or never end) of at most [`crate::limits::MAX_IMAGE_FILE_BYTES`].
pub fn read_image(path: &Path) -> Result<Image, MapError> {
    read_image_checked(path).map(|r| r.image)
}

/// An image read from a file, and what its reader learned about the texels on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadImage {
    pub image: Image,
    /// True when every value is known to be finite and non-negative, so that
    /// [`crate::sanitize::sanitize`] would find nothing: PFM and OpenEXR check each row or pixel
    /// as they decode it (in cache, instead of a separate pass over the image); Radiance RGBE,
    /// PNG and JPEG cannot hold anything else (`(m + ½)·2^(e−136)` with `e ≤ 255` is at most
    /// 1.7e38; 8/16-bit sRGB values are in [0, 1]). False: not known (or some value is not).
    pub all_valid: bool,
}

/// [`read_image`], also telling whether every texel is finite and non-negative
/// ([`ReadImage::all_valid`]). PFM files are read row by row straight into the image (no copy
/// of the file's bytes), OpenEXR and Radiance RGBE stream from the file (RGBE through a buffer
/// of [`hdr::STREAM_BUFFER_BYTES`]); the other formats are decoded from the file's bytes in
/// memory.
pub fn read_image_checked(path: &Path) -> Result<ReadImage, MapError> {
    use std::io::Read;
    let io_err = |source| MapError::Io { file: path.to_path_buf(), source };
    let max = crate::limits::MAX_IMAGE_FILE_BYTES;
    let meta = std::fs::metadata(path).map_err(io_err)?;
    if meta.is_file() && meta.len() <= max {
        let mut f = std::fs::File::open(path).map_err(io_err)?;
        // The opened file's own length (the path may have been replaced since).
        let meta = f.metadata().map_err(io_err)?;
        if meta.is_file() && meta.len() <= max {
            let mut head = [0u8; 4];
            let n = f.read(&mut head).map_err(io_err)?;
            if n == 4 && head == exr_io::MAGIC {
                // OpenEXR streams from the file (large EXRs are the case where holding the
                // file's bytes besides the pixels would hurt).
                let open = || std::fs::File::open(path).map(std::io::BufReader::new);
                let (image, all_valid) = exr_io::decode_reader_checked(open, path)?;
                return Ok(ReadImage { image, all_valid });
            }
            if n >= 2 && ImageFormat::from_magic(&head[..n]) == Some(ImageFormat::Hdr) {
                // Radiance RGBE streams from the file through a bounded buffer (the file's bytes
                // are never held whole besides the pixels), from its first byte.
                use std::io::Seek;
                f.seek(std::io::SeekFrom::Start(0)).map_err(io_err)?;
                let image = hdr::read_stream(&mut f, meta.len(), path, hdr::RgbeDecoding::Midpoint, hdr::STREAM_BUFFER_BYTES)?;
                return Ok(ReadImage { image, all_valid: true });
            }
            #[cfg(unix)]
            if n >= 3 && ImageFormat::from_magic(&head[..n]) == Some(ImageFormat::Pfm) {
                if let Some((image, all_valid)) = pfm::read_file(&f, meta.len(), path)? {
                    return Ok(ReadImage { image, all_valid });
                }
            }
        }
    }
    // Anything else, a non-regular file or one over the cap included, is refused by the capped read.
    let bytes = shlight_sh::coeffs_file::read_file_capped(path, max, "an image file").map_err(io_err)?;
    let format = ImageFormat::from_magic(&bytes);
    let image = decode_image(&bytes, path)?;
    let all_valid = match format {
        Some(ImageFormat::Hdr | ImageFormat::Png | ImageFormat::Jpeg) => true,
        _ => crate::sanitize::all_valid(image.data()),
    };
    Ok(ReadImage { image, all_valid })
}

/// Decode an image held in memory; `path` names it in errors (and its extension is the
/// fallback when the signature is unknown).
pub fn decode_image(bytes: &[u8], path: &Path) -> Result<Image, MapError> {
    if bytes.is_empty() {
        return Err(MapError::format(path, "the file is empty"));
    }
    match ImageFormat::from_magic(bytes) {
        Some(ImageFormat::Hdr) => hdr::decode(bytes, path),
        Some(ImageFormat::Exr) => exr_io::decode(bytes, path),
        Some(ImageFormat::Pfm) => pfm::decode(bytes, path),
        Some(ImageFormat::Png) => ldr::decode(bytes, image::ImageFormat::Png, path),
        Some(ImageFormat::Jpeg) => ldr::decode(bytes, image::ImageFormat::Jpeg, path),
        None => Err(MapError::format(
            path,
            match ImageFormat::from_extension(path) {
                Some(ImageFormat::Hdr) => "wrong magic: a Radiance .hdr file starts with '#?' (e.g. '#?RADIANCE')".to_string(),
                Some(ImageFormat::Exr) => "wrong magic: an OpenEXR file starts with the bytes 76 2f 31 01".to_string(),
                Some(ImageFormat::Pfm) => "wrong magic: a PFM file starts with 'PF' (colour) or 'Pf' (grey)".to_string(),
                Some(ImageFormat::Png) => "wrong magic: not a PNG file".to_string(),
                Some(ImageFormat::Jpeg) => "wrong magic: not a JPEG file".to_string(),
                None => "unknown image format: not Radiance HDR, OpenEXR, PFM, PNG or JPEG (by its first bytes)".to_string(),
            },
        )),
    }
}

/// How to encode an image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WriteOptions {
    /// PNG only: multiply by `2^exposure` before tone mapping.
    pub exposure: f32,
    /// PNG only.
    pub tone_map: ToneMap,
    /// EXR only.
    pub exr_precision: ExrPrecision,
}

impl Default for WriteOptions {
    fn default() -> Self {
        WriteOptions { exposure: 0.0, tone_map: ToneMap::Clamp, exr_precision: ExrPrecision::Float }
    }
}

/// The output format for a path, from its extension; JPEG and unknown extensions are errors.
pub fn output_format(path: &Path) -> Result<ImageFormat, MapError> {
    match ImageFormat::from_extension(path) {
        Some(f) if f.writable() => Ok(f),
        Some(f) => Err(MapError::Invalid(format!("{}: cannot write {} (write .hdr, .exr, .pfm or .png)", path.display(), f.name()))),
        None => Err(MapError::Invalid(format!(
            "{}: unknown output image extension (use .hdr, .exr, .pfm or .png)",
            path.display()
        ))),
    }
}

/// Encode an image to the bytes of a file of `format`. Radiance HDR stores negative values as 0.
pub fn encode_image(img: &Image, format: ImageFormat, opts: &WriteOptions) -> Result<Vec<u8>, MapError> {
    match format {
        ImageFormat::Hdr => Ok(hdr::encode(img)),
        ImageFormat::Pfm => Ok(pfm::encode(img)),
        ImageFormat::Exr => exr_io::encode(img, opts.exr_precision),
        ImageFormat::Png => ldr::encode_png(img, opts.exposure, opts.tone_map),
        ImageFormat::Jpeg => Err(MapError::Invalid("cannot write JPEG (write .hdr, .exr, .pfm or .png)".into())),
    }
}
