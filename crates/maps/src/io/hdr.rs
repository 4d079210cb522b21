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
//!
//! Two entry points share one decoder: [`decode`] (the file's bytes in memory) and
//! [`read_stream`] (a reader streamed through a bounded buffer, so that a file is never held
//! whole besides its pixels). Either way the scanlines in the bytes at hand are first located
//! and checked in file order (the counts of the runs are read, not their pixels; the same
//! errors, first one first), then that block of scanlines is decoded in parallel straight into
//! its image rows: each scanline's four channel planes with slice fills and copies, then one
//! conversion pass per row to floats.
use crate::{Image, MapError};
use std::io::Read;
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
    decode_window(&mut MemoryWindow { rest: bytes }, bytes.len() as u64, file, decoding)
}

/// The buffers [`crate::io::read_image`] streams an RGBE file through: two of 512 KiB (one
/// decoded while the next is read and scanned), each about 55 scanlines of a 4096-wide RLE
/// lat-long, together 1 % of its decoded image (they grow, doubling, only for a header or a
/// single scanline longer than that).
pub const STREAM_BUFFER_BYTES: usize = 1 << 19;

/// Decode an RGBE file from `reader` (read from its start) through two buffers of
/// `buffer_bytes` (the scanlines in one decoded in parallel while the next is read and its
/// scanlines located; grown only when one header or scanline does not fit), with the same
/// results and the same errors as [`decode_with`] on the same bytes. `file_len` is the file's
/// length, which the header's size is checked against before the image is allocated (as
/// [`decode_with`] checks the bytes it is given); `file` names the file in errors. A reader that
/// yields more than [`crate::limits::MAX_IMAGE_FILE_BYTES`] (a file that grows while it is
/// read) is refused.
pub fn read_stream<R: Read + Send>(reader: R, file_len: u64, file: &Path, decoding: RgbeDecoding, buffer_bytes: usize) -> Result<Image, MapError> {
    let mut w = ReaderWindow {
        reader,
        buf: Vec::new(),
        spare: Vec::new(),
        lo: 0,
        hi: 0,
        eof: false,
        read_total: 0,
        first_size: buffer_bytes.max(64),
        file,
    };
    w.refill()?;
    decode_window(&mut w, file_len, file, decoding)
}

/// The input as a window of bytes that starts at the decoder's position: all of it (in memory)
/// or a buffer refilled from a reader.
trait Window {
    /// The bytes from the current position that are at hand.
    fn bytes(&self) -> &[u8];
    /// Whether [`Window::bytes`] runs to the end of the input.
    fn at_end(&self) -> bool;
    /// Move the position `n` bytes on (`n <= bytes().len()`).
    fn consume(&mut self, n: usize);
    /// Make more bytes after the current ones available, or learn that there are none
    /// ([`Window::at_end`]); called only when not at the end.
    fn refill(&mut self) -> Result<(), MapError>;
    /// Run `work` on the bytes at hand while, at the same time where it can, the window moves
    /// `used` bytes on and reads more after them; then run `then` on the new window's bytes
    /// (and whether it is at the end) and return what it returns. Called only when not at the
    /// end.
    fn overlap<T: Send>(
        &mut self,
        used: usize,
        work: impl FnOnce(&[u8]) + Send,
        then: impl FnOnce(&[u8], bool) -> T + Send,
    ) -> Result<T, MapError>;
}

/// The whole input in memory: always at its end.
struct MemoryWindow<'a> {
    rest: &'a [u8],
}

impl Window for MemoryWindow<'_> {
    fn bytes(&self) -> &[u8] {
        self.rest
    }
    fn at_end(&self) -> bool {
        true
    }
    fn consume(&mut self, n: usize) {
        self.rest = &self.rest[n..];
    }
    fn refill(&mut self) -> Result<(), MapError> {
        Ok(())
    }
    fn overlap<T: Send>(&mut self, used: usize, work: impl FnOnce(&[u8]) + Send, then: impl FnOnce(&[u8], bool) -> T + Send) -> Result<T, MapError> {
        work(self.rest);
        self.consume(used);
        Ok(then(self.rest, true))
    }
}

/// A reader seen through `buf[lo..hi]`; `spare` is the buffer the next bytes are read into
/// while `buf`'s are decoded ([`Window::overlap`]).
struct ReaderWindow<'a, R> {
    reader: R,
    buf: Vec<u8>,
    spare: Vec<u8>,
    lo: usize,
    hi: usize,
    eof: bool,
    /// Bytes read so far (refused past the image file cap).
    read_total: u64,
    /// The buffer's size at the first fill.
    first_size: usize,
    file: &'a Path,
}

/// A buffer of `size` zero bytes, or the error that it cannot be allocated.
fn zeroed_buffer(size: usize, file: &Path) -> Result<Vec<u8>, MapError> {
    let mut v = Vec::new();
    v.try_reserve_exact(size).map_err(|_| MapError::Io {
        file: file.to_path_buf(),
        source: std::io::Error::new(std::io::ErrorKind::OutOfMemory, format!("cannot allocate {size} bytes to read the file")),
    })?;
    v.resize(size, 0);
    Ok(v)
}

/// Read from `reader` into `buf[hi..]` until it is full or the input ends; returns the new `hi`
/// and whether the input ended. `read_total` counts the bytes read, refused past the image file
/// cap (a file that grows while it is read).
fn fill(reader: &mut impl Read, buf: &mut [u8], mut hi: usize, read_total: &mut u64, file: &Path) -> Result<(usize, bool), MapError> {
    use std::io::{Error, ErrorKind};
    let io_err = |source| MapError::Io { file: file.to_path_buf(), source };
    let mut eof = false;
    while hi < buf.len() {
        match reader.read(&mut buf[hi..]) {
            Ok(0) => {
                eof = true;
                break;
            }
            Ok(n) => {
                hi += n;
                *read_total += n as u64;
            }
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(io_err(e)),
        }
    }
    let max = crate::limits::MAX_IMAGE_FILE_BYTES;
    if *read_total > max {
        return Err(io_err(Error::new(ErrorKind::InvalidData, format!("the file grew past the {max} bytes an image file may have while it was read"))));
    }
    Ok((hi, eof))
}

impl<R: Read + Send> Window for ReaderWindow<'_, R> {
    fn bytes(&self) -> &[u8] {
        &self.buf[self.lo..self.hi]
    }
    fn at_end(&self) -> bool {
        self.eof
    }
    fn consume(&mut self, n: usize) {
        assert!(n <= self.hi - self.lo);
        self.lo += n;
    }
    fn refill(&mut self) -> Result<(), MapError> {
        // Keep the unconsumed bytes (a partial header or scanline) at the front.
        self.buf.copy_within(self.lo..self.hi, 0);
        self.hi -= self.lo;
        self.lo = 0;
        if self.hi == self.buf.len() {
            // Full of one unfinished header or scanline (or the first fill): grow.
            let mut bigger = zeroed_buffer((2 * self.buf.len()).max(self.first_size), self.file)?;
            bigger[..self.hi].copy_from_slice(&self.buf[..self.hi]);
            self.buf = bigger;
        }
        (self.hi, self.eof) = fill(&mut self.reader, &mut self.buf, self.hi, &mut self.read_total, self.file)?;
        Ok(())
    }
    fn overlap<T: Send>(&mut self, used: usize, work: impl FnOnce(&[u8]) + Send, then: impl FnOnce(&[u8], bool) -> T + Send) -> Result<T, MapError> {
        // The unused rest goes to the front of the spare buffer (as large as this one), the
        // input's next bytes after it; `work` meanwhile reads this buffer.
        let rest = self.lo + used..self.hi;
        if self.spare.len() != self.buf.len() {
            self.spare = Vec::new(); // freed before its successor is allocated
            self.spare = zeroed_buffer(self.buf.len(), self.file)?;
        }
        let (buf, spare, reader, read_total, file) = (&self.buf, &mut self.spare, &mut self.reader, &mut self.read_total, self.file);
        let at_hand = &buf[self.lo..self.hi];
        let ((), next) = rayon::join(
            || work(at_hand),
            || -> Result<(usize, bool, T), MapError> {
                let kept = rest.len();
                spare[..kept].copy_from_slice(&buf[rest]);
                let (hi, eof) = fill(reader, spare, kept, read_total, file)?;
                Ok((hi, eof, then(&spare[..hi], eof)))
            },
        );
        let (hi, eof, t) = next?;
        std::mem::swap(&mut self.buf, &mut self.spare);
        (self.lo, self.hi, self.eof) = (0, hi, eof);
        Ok(t)
    }
}

/// What the header and resolution line say.
#[derive(Clone, Copy, Debug)]
struct Header {
    /// Scanlines, and pixels per scanline (the resolution line's first and second numbers).
    n1: usize,
    n2: usize,
    /// Scanlines are image rows (`±Y N ±X M`); else columns (`±X N ±Y M`).
    rows: bool,
    /// The signs of the first and second axis (`+` true).
    plus1: bool,
    plus2: bool,
    width: usize,
    height: usize,
    /// Bytes of the header and the resolution line (where the first scanline starts).
    len: usize,
}

/// Parse the header and resolution line at the start of `bytes`: the whole input, or with
/// `complete` false a prefix of it, where running out of bytes is `Ok(None)` ("read more").
/// Errors as found in file order; the image size is checked against the cap.
fn parse_header(bytes: &[u8], complete: bool, file: &Path) -> Result<Option<Header>, MapError> {
    let err = |m: String| MapError::format(file, m);
    if bytes.len() < 2 && !complete {
        return Ok(None);
    }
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
        let Some(line) = next_line(&mut pos) else {
            return if complete { Err(err("truncated: the header has no end (no empty line)".into())) } else { Ok(None) };
        };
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
    let Some(res) = next_line(&mut pos) else {
        return if complete { Err(err("truncated: no resolution line after the header".into())) } else { Ok(None) };
    };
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
    let rows = a1 == 'Y';
    let (width, height) = if rows { (n2, n1) } else { (n1, n2) };
    crate::limits::check_image_size(width, height).map_err(|e| e.with_file(file))?;
    Ok(Some(Header { n1, n2, rows, plus1, plus2, width, height, len: pos }))
}

/// The decoder: header, size check, then per window of bytes: locate and check the complete
/// scanlines in it (in file order), decode them in parallel into the image, move on, refill.
/// `total_len` is the input's length in bytes.
fn decode_window<W: Window>(w: &mut W, total_len: u64, file: &Path, decoding: RgbeDecoding) -> Result<Image, MapError> {
    let err = |m: String| MapError::format(file, m);
    let hd = loop {
        match parse_header(w.bytes(), w.at_end(), file)? {
            Some(hd) => break hd,
            None => w.refill()?,
        }
    };
    let (n1, n2) = (hd.n1, hd.n2);
    // Every scanline takes at least min_scanline_bytes: a file that cannot hold them lies
    // about its size (found before the image is allocated). Within the cap, no overflow.
    let present = total_len.saturating_sub(hd.len as u64);
    let need = n1 * min_scanline_bytes(n2);
    if present < need as u64 {
        let (width, height) = (hd.width, hd.height);
        return Err(err(format!(
            "the header claims {width}×{height} pixels but the file holds {present} bytes of pixel data \
             (truncated or corrupt: {n1} scanlines of {n2} pixels take at least {need})"
        )));
    }
    w.consume(hd.len);
    let mut img = Image::new(hd.width, hd.height).map_err(|e| e.with_file(file))?;
    super::pfm::advise_huge_pages(img.data_mut());
    let conv = Conversion::new(decoding);
    // Locate and check the complete scanlines from `first` on in `data` (the window's bytes;
    // `at_end`: all that is left of the input): their offsets into `offsets` (scanline
    // `first + k` is `data[offsets[k]..offsets[k + 1]]`), and the first scanline not found.
    let scan = |data: &[u8], at_end: bool, first: usize, offsets: &mut Vec<usize>| -> Result<usize, MapError> {
        offsets.clear();
        offsets.push(0);
        let mut rest = data;
        let mut next = first;
        while next < n1 {
            match scan_scanline(&mut rest, n2) {
                Ok(()) => offsets.push(data.len() - rest.len()),
                // The scanline goes on past the bytes at hand: stop before it, read more.
                Err(e) if e.ran_out && !at_end => break,
                Err(e) => return Err(err(format!("truncated or corrupt: scanline {} of {n1}: {}", next + 1, e.message))),
            }
            next += 1;
        }
        Ok(next)
    };
    let (mut offsets, mut offsets_after) = (Vec::new(), Vec::new());
    let mut first = 0; // the first scanline in the window, not yet decoded
    let mut next = scan(w.bytes(), w.at_end(), first, &mut offsets)?;
    loop {
        if next == n1 {
            decode_block(&mut img, &hd, w.bytes(), &offsets, first, &conv);
            return Ok(img);
        }
        if next == first {
            // Not one whole scanline at hand: read more (the buffer grows if it is full).
            w.refill()?;
            next = scan(w.bytes(), w.at_end(), first, &mut offsets)?;
        } else {
            // Decode the scanlines at hand while the rest and the bytes after it are read
            // (into a second buffer) and scanned.
            let used = *offsets.last().expect("offsets start with 0");
            let after = {
                let (img, hd, conv, offsets, offsets_after) = (&mut img, &hd, &conv, &offsets, &mut offsets_after);
                w.overlap(used, |data| decode_block(img, hd, data, offsets, first, conv), |data, at_end| scan(data, at_end, next, offsets_after))??
            };
            std::mem::swap(&mut offsets, &mut offsets_after);
            (first, next) = (next, after);
        }
    }
}

/// Decode scanlines `first..first + k` (their bytes `data[offsets[i]..offsets[i + 1]]`, checked
/// by [`scan_scanline`]) into their place in the image: rows in parallel when scanlines are
/// rows, one at a time when they are columns.
fn decode_block(img: &mut Image, hd: &Header, data: &[u8], offsets: &[usize], first: usize, conv: &Conversion) {
    use rayon::prelude::*;
    let k = offsets.len() - 1;
    let (n1, n2) = (hd.n1, hd.n2);
    // Scanline a's bytes and what follows in the window (slack for the decoder's 16-byte copies).
    let line = |a: usize| &data[offsets[a - first]..];
    if hd.rows {
        // `-Y`: scanline a is row a (top first); `+Y`: row n1 − 1 − a (bottom first). Either way
        // scanlines first..first + k fill k consecutive rows from y0.
        let y0 = if hd.plus1 { n1 - first - k } else { first };
        let row_len = 3 * hd.width;
        let rows = &mut img.data_mut()[y0 * row_len..(y0 + k) * row_len];
        rows.par_chunks_mut(row_len).enumerate().for_each_init(
            || vec![0u8; 4 * plane_stride(n2)],
            |planes, (i, row)| {
                let y = y0 + i;
                let a = if hd.plus1 { n1 - 1 - y } else { y };
                decode_planes(line(a), n2, planes);
                conv.row(planes, n2, row, hd.plus2);
            },
        );
    } else {
        let mut planes = vec![0u8; 4 * plane_stride(n2)];
        let mut column = vec![0f32; 3 * n2];
        for a in first..first + k {
            decode_planes(line(a), n2, &mut planes);
            // `-Y`: pixel b of the scanline is row b (top first); `+Y`: row n2 − 1 − b.
            conv.row(&planes, n2, &mut column, !hd.plus2);
            let x = if hd.plus1 { a } else { n1 - 1 - a };
            for (y, px) in column.chunks_exact(3).enumerate() {
                img.set(x, y, [px[0], px[1], px[2]]);
            }
        }
    }
}

/// Mantissas and exponents to floats: `c = (2m + h) · 2^(e−137)`, which is `(m + ½)·2^(e−136)`
/// for `h = 1` (midpoint) and `m · 2^(e−136)` for `h = 0` (truncated); black for `e = 0`. Exact
/// in f32 either way: `2m + h < 512` is an integer of at most 9 bits and `2^(e−137)` a power of
/// two (subnormal below `e = 11`) whose products with it are representable.
struct Conversion {
    h: i32,
    /// `2^(e−137)` for every exponent byte (0 for `e = 0`).
    scale: [f32; 256],
}

impl Conversion {
    fn new(decoding: RgbeDecoding) -> Self {
        let scale = std::array::from_fn(|e| if e == 0 { 0.0 } else { (2.0f64).powi(e as i32 - 137) as f32 });
        Conversion { h: (decoding == RgbeDecoding::Midpoint) as i32, scale }
    }

    /// One pixel from its mantissas and exponent byte.
    #[inline]
    fn pixel(&self, m: [u8; 3], e: u8) -> [f32; 3] {
        let s = self.scale[e as usize];
        m.map(|m| (2 * m as i32 + self.h) as f32 * s)
    }

    /// Convert one scanline of `n` pixels, its planes as [`decode_planes`] leaves them, to `n`
    /// RGB floats in `out` (`3n`): pixel `b` to `out[3b..]` when `forward`, else to
    /// `out[3(n − 1 − b)..]`.
    fn row(&self, planes: &[u8], n: usize, out: &mut [f32], forward: bool) {
        let stride = plane_stride(n);
        let plane = |c: usize| &planes[c * stride..c * stride + n];
        let (r, g, b, e) = (plane(0), plane(1), plane(2), plane(3));
        // Exponent bytes 1..=10 give subnormal scales, which the bit construction below does
        // not make; rows with any (values below 2^-118, never in practice) take the table.
        let tiny = e.iter().fold(false, |t, &e| t | (e.wrapping_sub(1) < 10));
        if forward && !tiny {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2 (checked just above).
                unsafe { row_fast_avx2(r, g, b, e, self.h, out) };
                return;
            }
            row_fast(r, g, b, e, self.h, out);
        } else {
            for i in 0..n {
                let x = if forward { i } else { n - 1 - i };
                out[3 * x..3 * x + 3].copy_from_slice(&self.pixel([r[i], g[i], b[i]], e[i]));
            }
        }
    }
}

/// [`Conversion::row`] for exponent bytes 0 or 11..=255, in order: `2^(e−137)` is built from
/// its bits (biased exponent `e − 10`, masked to 0.0 for `e = 0`) so that the loop has no table
/// look-up and no branch, and vectorizes.
#[inline(always)]
fn row_fast(r: &[u8], g: &[u8], b: &[u8], e: &[u8], h: i32, out: &mut [f32]) {
    let n = e.len();
    let (r, g, b, out) = (&r[..n], &g[..n], &b[..n], &mut out[..3 * n]);
    for (i, o) in out.chunks_exact_mut(3).enumerate() {
        let e = e[i] as u32;
        let s = f32::from_bits((e.wrapping_sub(10) << 23) & 0u32.wrapping_sub((e != 0) as u32));
        o[0] = (2 * r[i] as i32 + h) as f32 * s;
        o[1] = (2 * g[i] as i32 + h) as f32 * s;
        o[2] = (2 * b[i] as i32 + h) as f32 * s;
    }
}

/// [`row_fast`] compiled for AVX2: 8 pixels a step instead of SSE2's 4.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn row_fast_avx2(r: &[u8], g: &[u8], b: &[u8], e: &[u8], h: i32, out: &mut [f32]) {
    row_fast(r, g, b, e, h, out)
}

/// Bytes from one channel plane to the next in [`decode_planes`]'s buffer: `w` and room for
/// the 16-byte stores that run past a plane's last packet.
fn plane_stride(w: usize) -> usize {
    w + 16
}

/// Decode one scanline of `w` pixels at the start of `src` (which may go on past it), already
/// checked by [`scan_scanline`] (so it is complete and well formed), into four planes:
/// `planes[c·s..c·s + w]` holds channel `c` (r, g, b, e), `s` = [`plane_stride`]`(w)`.
///
/// A run or literal is stored 16 bytes at a time, the bytes past its end overwritten by the next
/// packet or left in the plane's slack: the runs of a real image are mostly 4–16 bytes long,
/// where a `memset`/`memcpy` call per packet was a third of the decoding time.
fn decode_planes(src: &[u8], w: usize, planes: &mut [u8]) {
    let stride = plane_stride(w);
    let planes = &mut planes[..4 * stride];
    if is_rle(src, w) {
        let mut i = 4;
        for plane in planes.chunks_exact_mut(stride) {
            let mut x = 0;
            while x < w {
                let c = src[i] as usize;
                if c > 128 {
                    let n = c - 128;
                    let v = [src[i + 1]; 16];
                    let mut j = x;
                    while j < x + n {
                        plane[j..j + 16].copy_from_slice(&v);
                        j += 16;
                    }
                    i += 2;
                    x += n;
                } else {
                    // c >= 1: checked.
                    let lit = &src[i + 1..];
                    if c.next_multiple_of(16) <= lit.len() {
                        let mut j = 0;
                        while j < c {
                            plane[x + j..x + j + 16].copy_from_slice(&lit[j..j + 16]);
                            j += 16;
                        }
                    } else {
                        plane[x..x + c].copy_from_slice(&lit[..c]);
                    }
                    i += 1 + c;
                    x += c;
                }
            }
        }
        return;
    }
    // Flat pixels, with old-style (1,1,1,n) repeats of the previous pixel.
    let mut x = 0;
    let mut shift = 0;
    let mut i = 0;
    while x < w {
        let p = &src[i..i + 4];
        i += 4;
        if p[0] == 1 && p[1] == 1 && p[2] == 1 {
            // Checked: not at the start, within the scanline, and shift < 64 where it matters.
            let n = if shift < 64 { ((p[3] as u128) << shift) as usize } else { 0 };
            for c in 0..4 {
                let v = planes[c * stride + x - 1];
                planes[c * stride + x..c * stride + x + n].fill(v);
            }
            x += n;
            shift += 8;
        } else {
            for c in 0..4 {
                planes[c * stride + x] = p[c];
            }
            x += 1;
            shift = 0;
        }
    }
}

/// Whether a scanline of `w` pixels starting with `data` is new-style RLE.
#[inline]
fn is_rle(data: &[u8], w: usize) -> bool {
    (8..0x8000).contains(&w) && data.len() >= 4 && data[0] == 2 && data[1] == 2 && data[2] & 0x80 == 0
}

/// RGBE to floats as `decoding` says.
#[cfg(test)]
fn rgbe_to_float(p: [u8; 4], decoding: RgbeDecoding) -> [f32; 3] {
    Conversion::new(decoding).pixel([p[0], p[1], p[2]], p[3])
}

/// The fewest bytes a scanline of `width` pixels can take in any encoding [`scan_scanline`]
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

/// Why a scanline is refused.
#[derive(Debug)]
struct ScanError {
    message: String,
    /// The bytes ran out (more of the file may complete the scanline); else it is corrupt.
    ran_out: bool,
}

fn corrupt(message: &str) -> ScanError {
    ScanError { message: message.into(), ran_out: false }
}

fn take<'a>(data: &mut &'a [u8], n: usize) -> Result<&'a [u8], ScanError> {
    if data.len() < n {
        return Err(ScanError { message: format!("needs {n} more bytes, {} left", data.len()), ran_out: true });
    }
    let (a, b) = data.split_at(n);
    *data = b;
    Ok(a)
}

/// Check one scanline of `w` pixels at the front of `data` and skip it (advancing `data`): the
/// counts of its runs are read, not their pixels.
fn scan_scanline(data: &mut &[u8], w: usize) -> Result<(), ScanError> {
    if let Some(len) = rle_scanline_len(data, w) {
        *data = &data[len..];
        return Ok(());
    }
    scan_scanline_exactly(data, w)
}

/// The length of the well-formed, complete new-style RLE scanline of `w` pixels at the start of
/// `data`, if there is one (the common case, with no bookkeeping for errors); `None` for
/// anything else, which [`scan_scanline_exactly`] then reads (and words the error for).
#[inline]
fn rle_scanline_len(data: &[u8], w: usize) -> Option<usize> {
    if !is_rle(data, w) || (((data[2] as usize) << 8) | data[3] as usize) != w {
        return None;
    }
    let mut i = 4;
    for _ in 0..4 {
        let mut x = 0;
        while x < w {
            let c = *data.get(i)? as usize;
            // A run is 2 bytes for c − 128 pixels, a literal 1 + c bytes for c (c = 0 refused).
            let (n, bytes) = if c > 128 { (c - 128, 2) } else { (c, 1 + c) };
            if n == 0 {
                return None;
            }
            x += n;
            i += bytes;
        }
        // The last packet overran the plane, or its bytes the data.
        if x != w {
            return None;
        }
    }
    (i <= data.len()).then_some(i)
}

/// [`scan_scanline`] step by step, with the exact error at the first problem.
fn scan_scanline_exactly(data: &mut &[u8], w: usize) -> Result<(), ScanError> {
    if is_rle(data, w) {
        let len = ((data[2] as usize) << 8) | data[3] as usize;
        if len != w {
            return Err(corrupt(&format!("run-length scanline of width {len}, expected {w}")));
        }
        *data = &data[4..];
        for _ in 0..4 {
            let mut x = 0;
            while x < w {
                let c = take(data, 1)?[0] as usize;
                if c > 128 {
                    let n = c - 128;
                    take(data, 1)?;
                    if x + n > w {
                        return Err(corrupt("a run overruns the scanline"));
                    }
                    x += n;
                } else {
                    if c == 0 || x + c > w {
                        return Err(corrupt("a bad literal count"));
                    }
                    take(data, c)?;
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
        if p[0] == 1 && p[1] == 1 && p[2] == 1 {
            if x == 0 {
                return Err(corrupt("an old-style repeat at the start of a scanline"));
            }
            // The k-th repeat in a row counts in units of 2^(8k); past 2^56 any non-zero count
            // overruns every scanline, and a shift of 64 or more would overflow the word.
            let n = if shift < 64 { (p[3] as u128) << shift } else { u128::MAX };
            if n > (w - x) as u128 {
                return Err(corrupt("an old-style repeat overruns the scanline"));
            }
            x += n as usize;
            shift += 8;
        } else {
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
