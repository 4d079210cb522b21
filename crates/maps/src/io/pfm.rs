//! Portable float map (`.pfm`): `PF` (RGB) and `Pf` (grey) in either byte order (the sign of the
//! scale line: negative = little endian). Rows are stored bottom to top. The magnitude of the
//! scale is ignored on reading (as most readers do); the writer writes `-1` (little endian).
//!
//! Two readers with the same results and errors: [`decode`] from bytes in memory, and
//! [`read_file`], which reads a file's rows straight into the [`Image`] (no copy of the file's
//! bytes besides the pixels, rows read in parallel) and checks every texel for
//! [`crate::sanitize`] while the row is in cache.
use crate::{Image, MapError};
use std::path::Path;

/// What a PFM header says.
struct Header {
    width: usize,
    height: usize,
    grey: bool,
    little_endian: bool,
    /// Offset of the first pixel byte.
    data_start: usize,
}

impl Header {
    fn channels(&self) -> usize {
        if self.grey {
            1
        } else {
            3
        }
    }
    /// Bytes of one stored row.
    fn row_bytes(&self) -> usize {
        4 * self.channels() * self.width
    }
}

/// Parse the header at the start of `bytes` (the whole file, or with `complete` false a prefix
/// of it: then a header that runs to the end of the prefix is `Ok(None)`, "read more").
fn parse_header(bytes: &[u8], complete: bool, file: &Path) -> Result<Option<Header>, MapError> {
    let err = |m: String| MapError::format(file, m);
    let grey = match bytes.get(..2) {
        Some(b"PF") => false,
        Some(b"Pf") => true,
        _ => return Err(err("wrong magic: a PFM file starts with 'PF' (colour) or 'Pf' (grey)".into())),
    };
    // Three whitespace-separated tokens after the magic; exactly one whitespace byte ends the scale.
    let mut pos = 2;
    let mut tokens = Vec::new();
    for _ in 0..3 {
        while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        let start = pos;
        while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if start == pos || pos >= bytes.len() {
            if !complete {
                return Ok(None);
            }
            return Err(err("truncated: the header needs width, height and scale".into()));
        }
        tokens.push(String::from_utf8_lossy(&bytes[start..pos]).to_string());
    }
    pos += 1; // the single whitespace byte after the scale
    let bad = |what: &str, t: &str| err(format!("bad {what} '{t}' in the header"));
    let w: usize = tokens[0].parse().map_err(|_| bad("width", &tokens[0]))?;
    let h: usize = tokens[1].parse().map_err(|_| bad("height", &tokens[1]))?;
    let scale: f64 = tokens[2].parse().map_err(|_| bad("scale", &tokens[2]))?;
    if w == 0 || h == 0 {
        return Err(err(format!("zero size image ({w}×{h})")));
    }
    if scale == 0.0 || !scale.is_finite() {
        return Err(bad("scale", &tokens[2]));
    }
    crate::limits::check_image_size(w, h).map_err(|e| e.with_file(file))?;
    Ok(Some(Header { width: w, height: h, grey, little_endian: scale < 0.0, data_start: pos }))
}

/// The pixel data must be exactly what the header claims (`data_len` bytes after the header).
fn check_data_len(hd: &Header, data_len: u64, file: &Path) -> Result<(), MapError> {
    // Within the cap, w·h·4·3 does not overflow.
    let need = hd.row_bytes() * hd.height;
    if data_len != need as u64 {
        let (w, h) = (hd.width, hd.height);
        let what = if data_len < need as u64 { "truncated or corrupt" } else { "corrupt" };
        return Err(MapError::format(
            file,
            format!(
                "the header claims {w}×{h} pixels but the file holds {data_len} bytes of pixel data ({what}: {w}×{h} {} needs exactly {need})",
                if hd.grey { "grey" } else { "RGB" }
            ),
        ));
    }
    Ok(())
}

/// Turn one stored row, already copied into `row` (RGB: `3·width` values as stored; grey: the
/// first `width` values), into RGB floats in native byte order, in place. Returns whether every
/// value is finite and non-negative ([`crate::sanitize::all_valid`]).
fn finish_row(row: &mut [f32], hd: &Header) -> bool {
    let swap = hd.little_endian != cfg!(target_endian = "little");
    let stored = hd.channels() * hd.width;
    if swap {
        for v in &mut row[..stored] {
            *v = f32::from_bits(v.to_bits().swap_bytes());
        }
    }
    if hd.grey {
        // Expand from the back so that no value is overwritten before it is read.
        for x in (0..hd.width).rev() {
            let g = row[x];
            row[3 * x..3 * x + 3].fill(g);
        }
    }
    crate::sanitize::all_valid(row)
}

/// The bytes of a float slice, to read file data straight into it.
fn as_bytes_mut(v: &mut [f32]) -> &mut [u8] {
    // SAFETY: u8 has alignment 1 and every byte pattern is a valid f32, so the f32 slice's memory
    // may be written as bytes; the length is the slice's size in bytes.
    unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
}

pub fn decode(bytes: &[u8], file: &Path) -> Result<Image, MapError> {
    let hd = parse_header(bytes, true, file)?.expect("a complete header is parsed or refused");
    let data = &bytes[hd.data_start.min(bytes.len())..];
    check_data_len(&hd, data.len() as u64, file)?;
    let (w, h) = (hd.width, hd.height);
    let mut img = Image::new(w, h).map_err(|e| e.with_file(file))?;
    let rb = hd.row_bytes();
    for (r, src) in data.chunks_exact(rb).enumerate() {
        // Stored bottom to top.
        let row = img.row_mut(h - 1 - r);
        as_bytes_mut(&mut row[..hd.channels() * w]).copy_from_slice(src);
        finish_row(row, &hd);
    }
    Ok(img)
}

/// The bytes of the file's start that [`read_file`] parses the header from; a header longer
/// than that (whitespace padding) goes through [`decode`] instead.
const HEADER_PREFIX: usize = 4096;

/// Read a PFM file whose first bytes are PFM's signature: the header from its first bytes, the
/// length checked against the header before anything is allocated, then every row read
/// (`pread`, in parallel over rows) straight into its place in the image. Returns the image
/// and whether every texel is finite and non-negative (checked on each row while it is in
/// cache; [`crate::load`] skips the separate sanitize pass then). `Ok(None)`: the header does
/// not fit in [`HEADER_PREFIX`] bytes; read the file whole and [`decode`] it.
#[cfg(unix)]
pub fn read_file(f: &std::fs::File, file_len: u64, file: &Path) -> Result<Option<(Image, bool)>, MapError> {
    use rayon::prelude::*;
    use std::os::unix::fs::FileExt;
    let io_err = |source| MapError::Io { file: file.to_path_buf(), source };
    let mut prefix = vec![0u8; HEADER_PREFIX.min(file_len as usize)];
    f.read_exact_at(&mut prefix, 0).map_err(|e| truncated(e, file))?;
    let complete = prefix.len() as u64 == file_len;
    let Some(hd) = parse_header(&prefix, complete, file)? else { return Ok(None) };
    check_data_len(&hd, file_len.saturating_sub(hd.data_start as u64), file)?;
    let (w, h) = (hd.width, hd.height);
    let mut img = Image::new(w, h).map_err(|e| e.with_file(file))?;
    advise_huge_pages(img.data_mut());
    let rb = hd.row_bytes();
    let stored = hd.channels() * w;
    let valid = img
        .data_mut()
        .par_chunks_mut(3 * w)
        .enumerate()
        .map(|(y, row)| -> Result<bool, MapError> {
            // Image row y is stored row h−1−y (bottom to top).
            let at = (hd.data_start + (h - 1 - y) * rb) as u64;
            f.read_exact_at(as_bytes_mut(&mut row[..stored]), at).map_err(|e| truncated(e, file))?;
            Ok(finish_row(row, &hd))
        })
        .try_reduce(|| true, |a, b| Ok(a & b))?;
    // The length was checked; a file that grew while it was read is refused as decode would.
    let now = f.metadata().map_err(io_err)?.len();
    check_data_len(&hd, now.saturating_sub(hd.data_start as u64), file)?;
    Ok(Some((img, valid)))
}

/// Ask the kernel to back a large, not yet touched buffer with transparent huge pages: the
/// first write of a 100 MB image then takes ~50 page faults of 2 MiB instead of ~25 000 of
/// 4 KiB (the faults were a third of the time of reading a 4096×2048 PFM). Only advice: where
/// the kernel has huge pages off (or on other systems) nothing changes.
pub(crate) fn advise_huge_pages(buf: &mut [f32]) {
    #[cfg(target_os = "linux")]
    {
        const HUGE: usize = 2 << 20;
        let (start, len) = (buf.as_mut_ptr() as usize, std::mem::size_of_val(buf));
        if len < 2 * HUGE {
            return;
        }
        // The whole huge pages inside the buffer (madvise needs a page-aligned start).
        let lo = start.next_multiple_of(HUGE);
        let hi = (start + len) / HUGE * HUGE;
        if hi > lo {
            // SAFETY: [lo, hi) lies inside `buf`'s allocation; MADV_HUGEPAGE changes no contents
            // and no mapping, only how the kernel backs the pages. Its result is advice only.
            unsafe {
                libc::madvise(lo as *mut libc::c_void, hi - lo, libc::MADV_HUGEPAGE);
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = buf;
}

/// A read that ended early: the file shrank after its length was checked.
#[cfg(unix)]
fn truncated(e: std::io::Error, file: &Path) -> MapError {
    if e.kind() == std::io::ErrorKind::UnexpectedEof {
        MapError::format(file, "truncated: the file ended while it was read (it shrank after its length was checked)")
    } else {
        MapError::Io { file: file.to_path_buf(), source: e }
    }
}

/// `PF`, little endian (scale `-1`), rows bottom to top.
pub fn encode(img: &Image) -> Vec<u8> {
    let (w, h) = (img.width(), img.height());
    let mut out = format!("PF\n{w} {h}\n-1\n").into_bytes();
    out.reserve(w * h * 12);
    for y in (0..h).rev() {
        for v in img.row(y) {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roundtrip_and_endianness() {
        let mut im = Image::new(3, 2).unwrap();
        for (k, v) in im.data_mut().iter_mut().enumerate() {
            *v = k as f32 * 0.5 - 3.0;
        }
        let back = decode(&encode(&im), Path::new("a.pfm")).unwrap();
        assert_eq!(back, im);
        // Big endian, written by hand: bottom row first.
        let mut b = b"PF\n3 2\n1.0\n".to_vec();
        for y in [1, 0] {
            for v in im.row(y) {
                b.extend_from_slice(&v.to_be_bytes());
            }
        }
        assert_eq!(decode(&b, Path::new("b.pfm")).unwrap(), im);
    }

    #[test]
    fn grey() {
        let mut b = b"Pf\n2 2\n-1.0\n".to_vec();
        for v in [1.0f32, 2.0, 3.0, 4.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let im = decode(&b, Path::new("g.pfm")).unwrap();
        // Bottom row is (1, 2), top row (3, 4).
        assert_eq!(im.get(0, 0), [3.0; 3]);
        assert_eq!(im.get(1, 1), [2.0; 3]);
    }

    #[test]
    fn errors() {
        let p = Path::new("x.pfm");
        assert!(decode(b"P6\n1 1\n255\n", p).unwrap_err().to_string().contains("magic"));
        let e = decode(b"PF\n2 2\n-1\n\0\0\0\0", p).unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("x.pfm"), "{e}");
        assert!(decode(b"PF\n0 2\n-1\n", p).unwrap_err().to_string().contains("zero size"));
        assert!(decode(b"PF\n2", p).unwrap_err().to_string().contains("truncated"));
    }
}
