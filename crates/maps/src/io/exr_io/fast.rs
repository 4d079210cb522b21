//! The fast path of the OpenEXR reader, for the files shlight and most tools write: scan lines
//! (not tiles), one part, no deep data, compression NONE, ZIPS (1 line a chunk) or ZIP (16
//! lines), channels exactly R, G, B, or A, B, G, R, or Y, each f16 or f32, full resolution.
//!
//! The header is parsed and validated by the `exr` crate (the same calls its image reader
//! makes); this module reads the offset table and the chunks itself: chunks in parallel (rayon
//! over bands of image rows, each worker with its own reader from `open`: a band of 128 KiB of
//! raw rows read in one call, or one wide ZIP chunk read into its own image rows and inflated
//! from there into one chunk-sized buffer), each inflated with libdeflate, the ZIP predictor
//! undone (SSE2 prefix sums)
//! and the byte halves interleaved back, converted to f32 and written straight into the
//! image's rows, each row checked for NaN/Inf/negative values while it is in cache.
//!
//! Anything unexpected (a chunk whose line is not the one its place in the offset table says,
//! an offset or a size out of range, inflate output of the wrong size, a read that fails) makes
//! the fast path give up ([`GiveUp`]); the caller then reads the file with the `exr` crate,
//! which gives the file's result or its error, so a hostile file gets the same one-line error
//! as before.
//!
//! The layout undone here (OpenEXR's `ImfZip.cpp`, the `exr` crate's `compression::zip`): a
//! chunk is `i32 y, i32 n, n bytes`, little endian; `n` equal to the chunk's raw size means the
//! bytes are stored raw (for every compression). Raw bytes are line after line, within a line
//! channel after channel (the header's order, alphabetical), `width` little-endian samples
//! each. ZIP stores zlib(`t`) where `t[0] = u[0]`, `t[i] = u[i] − u[i−1] + 128 (mod 256)` and
//! `u` is the raw bytes with the even-indexed ones first: `u[k] = raw[2k]`, `u[h + k] =
//! raw[2k + 1]`, `h = ⌈len/2⌉`.
use crate::Image;
use exr::compression::Compression;
use exr::meta::attribute::SampleType;
use exr::meta::{BlockDescription, MetaData};
use half::slice::HalfFloatSliceExt;
use rayon::prelude::*;
use std::io::{BufReader, Read, Seek, SeekFrom};

/// Why the fast path does not take a file, or gave up on it (for tests and debugging; the
/// reader falls back to the `exr` crate, which reports the file's own error if it has one).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GiveUp(pub String);

fn give_up<T>(why: impl Into<String>) -> Result<T, GiveUp> {
    Err(GiveUp(why.into()))
}

/// Where a channel's samples go in an RGB pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Target {
    /// One of R, G, B (0, 1, 2).
    Component(usize),
    /// Luminance Y: all three.
    Grey,
    /// Alpha: read past, dropped (as the `exr` crate path drops it).
    Skip,
}

#[derive(Clone, Copy, Debug)]
struct Channel {
    target: Target,
    half: bool,
}

impl Channel {
    fn bytes(&self) -> usize {
        if self.half {
            2
        } else {
            4
        }
    }
}

/// What the fast path needs of a file's header.
#[derive(Debug)]
struct Plan {
    width: usize,
    height: usize,
    /// The data window's first line (absolute, as chunks name their lines).
    first_y: i64,
    lines_per_chunk: usize,
    zip: bool,
    /// In the file's order.
    channels: Vec<Channel>,
    bytes_per_pixel: usize,
    chunk_count: usize,
    /// Byte position of the offset table (right after the header).
    table_start: u64,
    file_len: u64,
}

impl Plan {
    /// Raw bytes of a full chunk: the largest `n` a chunk may declare (the `exr` crate's
    /// `max_block_byte_size`).
    fn max_chunk_bytes(&self) -> usize {
        self.lines_per_chunk * self.width * self.bytes_per_pixel
    }
    fn lines_in_chunk(&self, k: usize) -> usize {
        self.lines_per_chunk.min(self.height - k * self.lines_per_chunk)
    }
}

/// The plan for a file whose header the `exr` crate parsed, if the file is one the fast path
/// reads.
fn plan(meta: &MetaData, table_start: u64, file_len: u64) -> Result<Plan, GiveUp> {
    let req = &meta.requirements;
    if meta.headers.len() != 1 || req.is_multilayer() || req.is_single_layer_and_tiled || req.has_deep_data {
        return give_up("not a single-part scan-line image");
    }
    let h = &meta.headers[0];
    if h.deep || !matches!(h.blocks, BlockDescription::ScanLines) {
        return give_up("deep or tiled");
    }
    let zip = match h.compression {
        Compression::Uncompressed => false,
        Compression::ZIP1 | Compression::ZIP16 => true,
        c => return give_up(format!("compression {c}")),
    };
    let mut channels = Vec::new();
    let mut names = Vec::new();
    for ch in &h.channels.list {
        if ch.sampling.x() != 1 || ch.sampling.y() != 1 {
            return give_up("subsampled channel");
        }
        let half = match ch.sample_type {
            SampleType::F16 => true,
            SampleType::F32 => false,
            SampleType::U32 => return give_up("u32 channel"),
        };
        let name = ch.name.to_string();
        let target = match name.as_str() {
            "R" => Target::Component(0),
            "G" => Target::Component(1),
            "B" => Target::Component(2),
            "Y" => Target::Grey,
            "A" => Target::Skip,
            _ => return give_up(format!("channel {name}")),
        };
        names.push(name);
        channels.push(Channel { target, half });
    }
    names.sort();
    if names != ["B", "G", "R"] && names != ["A", "B", "G", "R"] && names != ["Y"] {
        return give_up(format!("channels {names:?}"));
    }
    let (width, height) = (h.layer_size.width(), h.layer_size.height());
    let lines_per_chunk = h.compression.scan_lines_per_block();
    let bytes_per_pixel: usize = channels.iter().map(Channel::bytes).sum();
    if width == 0 || height == 0 || bytes_per_pixel != h.channels.bytes_per_pixel || h.chunk_count != height.div_ceil(lines_per_chunk) {
        return give_up("sizes disagree");
    }
    // Before anything is allocated (the readers run `check_headers` first; `decode_fast_path`
    // does not): the image within the cap, the offset table within the file.
    crate::limits::check_image_size(width, height).map_err(|e| GiveUp(e.to_string()))?;
    if table_start + 8 * h.chunk_count as u64 > file_len {
        return give_up("the offset table runs past the end of the file");
    }
    Ok(Plan {
        width,
        height,
        first_y: i64::from(h.own_attributes.layer_position.y()),
        lines_per_chunk,
        zip,
        channels,
        bytes_per_pixel,
        chunk_count: h.chunk_count,
        table_start,
        file_len,
    })
}

/// Read an OpenEXR file through the fast path: the image and whether every value is finite and
/// non-negative, or why the fast path does not take (or gave up on) the file. `open` gives a
/// fresh reader of the file, positioned anywhere (each worker opens its own); `check_headers`
/// has run.
pub fn read<R: Read + Seek + Send>(open: &(impl Fn() -> std::io::Result<R> + Sync)) -> Result<(Image, bool), GiveUp> {
    let io = |e: std::io::Error| GiveUp(format!("I/O: {e}"));
    let mut reader = BufReader::new(open().map_err(io)?);
    let file_len = reader.seek(SeekFrom::End(0)).map_err(io)?;
    reader.seek(SeekFrom::Start(0)).map_err(io)?;
    // The `exr` crate's image reader parses the header with its `pedantic` flag set (its
    // non-pedantic reading inverts it for the header) and then validates it non-pedantically.
    let meta = MetaData::read_from_buffered(&mut reader, true).map_err(|e| GiveUp(format!("header: {e}")))?;
    MetaData::validate(&meta.headers, false).map_err(|e| GiveUp(format!("header: {e}")))?;
    // A single-part header ends with its attribute list's null byte; nothing is read past it.
    let table_start = reader.stream_position().map_err(io)?;
    let plan = plan(&meta, table_start, file_len)?;
    let mut table = vec![0u8; 8 * plan.chunk_count];
    reader.read_exact(&mut table).map_err(io)?;
    let offsets: Vec<u64> = table.chunks_exact(8).map(|b| u64::from_le_bytes(b.try_into().expect("8 bytes"))).collect();
    drop(reader);
    let ends = chunk_ends(&plan, &offsets)?;
    decode_chunks(&plan, &offsets, &ends, open)
}

/// For each chunk, where its bytes can end at most: the next larger offset in the table (chunks
/// do not overlap), or the end of the file, and never past a full raw chunk and its 8-byte
/// header. Every offset must lie between the end of the table and the end of the file.
fn chunk_ends(plan: &Plan, offsets: &[u64]) -> Result<Vec<u64>, GiveUp> {
    let table_end = plan.table_start + 8 * plan.chunk_count as u64;
    let mut sorted = offsets.to_vec();
    sorted.sort_unstable();
    let cap = 8 + plan.max_chunk_bytes() as u64;
    offsets
        .iter()
        .map(|&o| {
            if o < table_end || o.checked_add(8).is_none_or(|e| e > plan.file_len) {
                return give_up(format!("chunk offset {o} outside {table_end}..{}", plan.file_len));
            }
            let next = sorted[sorted.partition_point(|&s| s <= o)..].first().copied().unwrap_or(plan.file_len);
            Ok(next.min(o + cap))
        })
        .collect()
}

/// Raw bytes of the rows a worker decodes at once (a band of whole chunks): big enough that
/// per-band costs (a seek, a read call) vanish, small enough for the caches.
const BAND_BYTES: usize = 128 << 10;

fn decode_chunks<R: Read + Seek + Send>(
    plan: &Plan,
    offsets: &[u64],
    ends: &[u64],
    open: &(impl Fn() -> std::io::Result<R> + Sync),
) -> Result<(Image, bool), GiveUp> {
    let (w, h) = (plan.width, plan.height);
    let mut img = Image::new(w, h).map_err(|e| GiveUp(e.to_string()))?;
    super::super::pfm::advise_huge_pages(img.data_mut());
    let chunks_per_band = (BAND_BYTES / plan.max_chunk_bytes()).max(1);
    let band_floats = 3 * w * plan.lines_per_chunk * chunks_per_band;
    // A few bands a job (each job opens a reader and allocates its buffers).
    let jobs = 4 * rayon::current_num_threads();
    let bands = h.div_ceil(plan.lines_per_chunk * chunks_per_band);
    img.data_mut()
        .par_chunks_mut(band_floats)
        .with_min_len((bands / jobs).max(1))
        .enumerate()
        .map_init(
            || Worker { reader: None, inflater: None, file: Vec::new(), raw: Vec::new(), line: Vec::new(), halves: Vec::new(), floats: Vec::new() },
            |wk, (band, rows)| {
                let first = band * chunks_per_band;
                let last = (first + chunks_per_band).min(plan.chunk_count);
                wk.decode_band(plan, offsets, ends, open, first..last, rows)
            },
        )
        .try_reduce(|| true, |a, b| Ok(a & b))
        .map(|valid| (img, valid))
}

/// One worker's reader and scratch buffers (each at most about a band of the file or a chunk).
struct Worker<R> {
    reader: Option<R>,
    inflater: Option<libdeflater::Decompressor>,
    /// File bytes of the chunks being decoded (when they are not read into their own rows).
    file: Vec<u8>,
    /// One chunk inflated.
    raw: Vec<u8>,
    /// One line's raw bytes, interleaved back from the two halves.
    line: Vec<u8>,
    halves: Vec<u16>,
    floats: Vec<f32>,
}

/// The bytes of a float slice, to read file data into it.
fn as_bytes_mut(v: &mut [f32]) -> &mut [u8] {
    // SAFETY: u8 has alignment 1 and every byte pattern is a valid f32, so the f32 slice's memory
    // may be written and read as bytes; the length is the slice's size in bytes.
    unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
}

/// Chunk `k`'s header, from its first bytes (`len` of them: where it can end at most): its
/// declared size `n`, checked against the chunk's room, and its raw size.
fn chunk_header(plan: &Plan, k: usize, bytes: &[u8]) -> Result<(usize, usize), GiveUp> {
    if bytes.len() < 8 {
        return give_up(format!("chunk {k}: {} bytes before the next chunk, less than a chunk header", bytes.len()));
    }
    let le_i32 = |b: &[u8]| i32::from_le_bytes(b.try_into().expect("4 bytes"));
    let (y, n) = (le_i32(&bytes[0..4]), le_i32(&bytes[4..8]));
    let want_y = plan.first_y + (k * plan.lines_per_chunk) as i64;
    if i64::from(y) != want_y {
        return give_up(format!("chunk {k} holds line {y}, its place in the offset table line {want_y}"));
    }
    let lines = plan.lines_in_chunk(k);
    let raw_len = lines * plan.width * plan.bytes_per_pixel;
    let n = usize::try_from(n).map_err(|_| GiveUp(format!("chunk {k}: negative size {n}")))?;
    if n > plan.max_chunk_bytes() || 8 + n > bytes.len() {
        return give_up(format!("chunk {k}: size {n} past the chunk's room of {}", bytes.len() - 8));
    }
    if n != raw_len && !plan.zip {
        return give_up(format!("chunk {k}: {n} bytes, an uncompressed chunk of {lines} lines has {raw_len}"));
    }
    Ok((n, raw_len))
}

/// Inflate a ZIP chunk's data into `raw` (exactly its raw size) and undo the predictor.
fn inflate(inflater: &mut Option<libdeflater::Decompressor>, k: usize, data: &[u8], raw: &mut [u8]) -> Result<(), GiveUp> {
    // libdeflate checks the zlib header and Adler-32 (as the `exr` crate's zune-inflate does).
    match inflater.get_or_insert_with(libdeflater::Decompressor::new).zlib_decompress(data, raw) {
        Ok(got) if got == raw.len() => {}
        Ok(got) => return give_up(format!("chunk {k}: inflates to {got} bytes, not {}", raw.len())),
        Err(e) => return give_up(format!("chunk {k}: inflate: {e:?} (its raw size {})", raw.len())),
    }
    undo_predictor(raw);
    Ok(())
}

/// Raw bytes stored as they are (line after line) into their rows; whether all are valid.
fn convert_plain(plan: &Plan, data: &[u8], out: &mut [f32], halves: &mut Vec<u16>, floats: &mut Vec<f32>) -> bool {
    let line_bytes = plan.width * plan.bytes_per_pixel;
    let mut valid = true;
    for (src, row) in data.chunks_exact(line_bytes).zip(out.chunks_exact_mut(3 * plan.width)) {
        convert_line(plan, src, row, halves, floats);
        valid &= crate::sanitize::all_valid(row);
    }
    valid
}

/// An inflated chunk (predictor undone, the two byte halves still apart) into its rows.
fn convert_split(plan: &Plan, raw: &[u8], out: &mut [f32], line: &mut Vec<u8>, halves: &mut Vec<u16>, floats: &mut Vec<f32>) -> bool {
    // The raw size is even (samples have 2 or 4 bytes), so the halves have the same length and
    // a line's bytes are the same stretch of both halves.
    let (lo, hi) = raw.split_at(raw.len() / 2);
    let line_bytes = plan.width * plan.bytes_per_pixel;
    line.resize(line_bytes, 0);
    let half_line = line_bytes / 2;
    let mut valid = true;
    for (t, row) in out.chunks_exact_mut(3 * plan.width).enumerate() {
        let span = t * half_line..(t + 1) * half_line;
        interleave(&lo[span.clone()], &hi[span], line);
        convert_line(plan, line, row, halves, floats);
        valid &= crate::sanitize::all_valid(row);
    }
    valid
}

impl<R: Read + Seek> Worker<R> {
    /// Read `len` bytes at `at` into `self.file`, or into `into` when given.
    fn read_at(&mut self, open: &impl Fn() -> std::io::Result<R>, at: u64, len: usize, into: Option<&mut [u8]>) -> Result<(), GiveUp> {
        let io = |e: std::io::Error| GiveUp(format!("I/O: {e}"));
        if self.reader.is_none() {
            self.reader = Some(open().map_err(io)?);
        }
        let r = self.reader.as_mut().expect("opened");
        r.seek(SeekFrom::Start(at)).map_err(io)?;
        match into {
            Some(buf) => r.read_exact(&mut buf[..len]).map_err(io),
            None => {
                self.file.resize(len, 0);
                r.read_exact(&mut self.file[..len]).map_err(io)
            }
        }
    }

    /// Decode the chunks `ks` (consecutive, in table order) into `rows`, their image rows.
    fn decode_band(
        &mut self,
        plan: &Plan,
        offsets: &[u64],
        ends: &[u64],
        open: &impl Fn() -> std::io::Result<R>,
        ks: std::ops::Range<usize>,
        rows: &mut [f32],
    ) -> Result<bool, GiveUp> {
        let row_floats = 3 * plan.width;
        if ks.len() == 1 && plan.zip && ends[ks.start] - offsets[ks.start] <= std::mem::size_of_val(rows) as u64 {
            // A band of one ZIP chunk (ZIP's 16 lines, wide images) whose bytes fit in its own
            // rows: read there, inflated from there into `raw`, then written over (no file buffer).
            let k = ks.start;
            let len = (ends[k] - offsets[k]) as usize;
            self.read_at(open, offsets[k], len, Some(as_bytes_mut(rows)))?;
            let (n, raw_len) = chunk_header(plan, k, &as_bytes_mut(rows)[..len])?;
            self.raw.resize(raw_len, 0);
            let data = &as_bytes_mut(rows)[8..8 + n];
            if n == raw_len {
                self.raw.copy_from_slice(data);
                return Ok(convert_plain(plan, &self.raw, rows, &mut self.halves, &mut self.floats));
            }
            inflate(&mut self.inflater, k, data, &mut self.raw)?;
            return Ok(convert_split(plan, &self.raw, rows, &mut self.line, &mut self.halves, &mut self.floats));
        }
        let mut valid = true;
        // Chunks stored one after the other (increasing line order) are read in one call.
        let contiguous = ks.clone().skip(1).all(|k| offsets[k] == ends[k - 1]);
        if contiguous {
            let (start, end) = (offsets[ks.start], ends[ks.end - 1]);
            self.read_at(open, start, (end - start) as usize, None)?;
        }
        for k in ks.clone() {
            let (at, len) = if contiguous {
                ((offsets[k] - offsets[ks.start]) as usize, (ends[k] - offsets[k]) as usize)
            } else {
                self.read_at(open, offsets[k], (ends[k] - offsets[k]) as usize, None)?;
                (0, (ends[k] - offsets[k]) as usize)
            };
            let first_row = (k - ks.start) * plan.lines_per_chunk;
            let lines = plan.lines_in_chunk(k);
            let out = &mut rows[first_row * row_floats..(first_row + lines) * row_floats];
            let bytes = &self.file[at..at + len];
            let (n, raw_len) = chunk_header(plan, k, bytes)?;
            let data = &bytes[8..8 + n];
            valid &= if n == raw_len {
                // Stored raw (always for NONE; for ZIP when compressing did not make it smaller).
                convert_plain(plan, data, out, &mut self.halves, &mut self.floats)
            } else {
                self.raw.resize(raw_len, 0);
                inflate(&mut self.inflater, k, data, &mut self.raw)?;
                convert_split(plan, &self.raw, out, &mut self.line, &mut self.halves, &mut self.floats)
            };
        }
        Ok(valid)
    }
}

/// `out[2k] = lo[k]`, `out[2k + 1] = hi[k]`.
fn interleave(lo: &[u8], hi: &[u8], out: &mut [u8]) {
    for ((pair, &a), &b) in out.chunks_exact_mut(2).zip(lo).zip(hi) {
        pair[0] = a;
        pair[1] = b;
    }
}

/// One line's raw bytes (channels one after the other, little-endian samples) into an RGB row.
/// f16 goes through the `half` crate's slice conversion (the `exr` crate converts with `half`
/// too: the same f32 for every bit pattern, hardware F16C or not).
fn convert_line(plan: &Plan, src: &[u8], row: &mut [f32], halves: &mut Vec<u16>, floats: &mut Vec<f32>) {
    let w = plan.width;
    let mut at = 0;
    for ch in &plan.channels {
        let bytes = &src[at..at + w * ch.bytes()];
        at += w * ch.bytes();
        if ch.target == Target::Skip {
            continue;
        }
        if ch.half {
            halves.clear();
            halves.extend(bytes.chunks_exact(2).map(|b| u16::from_le_bytes([b[0], b[1]])));
            floats.resize(w, 0.0);
            half::slice::HalfBitsSliceExt::reinterpret_cast::<half::f16>(halves.as_slice()).convert_to_f32_slice(&mut floats[..w]);
            scatter(row, floats[..w].iter().copied(), ch.target);
        } else {
            scatter(row, bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])), ch.target);
        }
    }
}

/// One channel's values of a line into its place in the RGB row.
#[inline(always)]
fn scatter(row: &mut [f32], values: impl Iterator<Item = f32>, target: Target) {
    match target {
        Target::Component(c) => {
            for (px, v) in row.chunks_exact_mut(3).zip(values) {
                px[c] = v;
            }
        }
        Target::Grey => {
            for (px, v) in row.chunks_exact_mut(3).zip(values) {
                px.fill(v);
            }
        }
        Target::Skip => {}
    }
}

/// Undo ZIP's predictor in place: `u[0] = t[0]`, `u[i] = u[i−1] + t[i] − 128 (mod 256)`, a
/// running sum of bytes. On x86-64 (SSE2 is part of the base instruction set) 16 bytes at a
/// time: each block's inclusive prefix sum in four shift-and-add steps (1, 2, 4, 8 bytes), plus
/// the last sum of the block before broadcast to every byte.
fn undo_predictor(buf: &mut [u8]) {
    let Some((first, rest)) = buf.split_first_mut() else { return };
    let first = *first;
    #[cfg(target_arch = "x86_64")]
    let (prev, rest) = {
        // SAFETY: SSE2 is always present on x86-64; every load and store is within `rest`
        // (16-byte blocks of `chunks_exact_mut`, unaligned accesses).
        unsafe { undo_predictor_sse2(first, rest) }
    };
    #[cfg(not(target_arch = "x86_64"))]
    let prev = first;
    let mut prev = prev;
    for v in rest {
        prev = prev.wrapping_add(*v).wrapping_sub(128);
        *v = prev;
    }
}

/// The whole 16-byte blocks of `rest` (the bytes after the first, whose sum so far is `first`);
/// returns the sum after them and the bytes left over.
#[cfg(target_arch = "x86_64")]
unsafe fn undo_predictor_sse2(first: u8, rest: &mut [u8]) -> (u8, &mut [u8]) {
    use std::arch::x86_64::*;
    // SAFETY (whole function): SSE2 intrinsics, present on every x86-64; pointers from 16-byte
    // chunks of `rest`.
    unsafe {
        let bias = _mm_set1_epi8(-128i8);
        let mut carry = _mm_set1_epi8(first as i8);
        let mut blocks = rest.chunks_exact_mut(16);
        for b in &mut blocks {
            let p = b.as_mut_ptr().cast::<__m128i>();
            // −128 ≡ +128 (mod 256).
            let mut v = _mm_add_epi8(_mm_loadu_si128(p), bias);
            v = _mm_add_epi8(v, _mm_slli_si128::<1>(v));
            v = _mm_add_epi8(v, _mm_slli_si128::<2>(v));
            v = _mm_add_epi8(v, _mm_slli_si128::<4>(v));
            v = _mm_add_epi8(v, _mm_slli_si128::<8>(v));
            v = _mm_add_epi8(v, carry);
            _mm_storeu_si128(p, v);
            // Byte 15 to all 16: bytes 8..15 doubled, then 12..15 four times, then dword 3.
            let t = _mm_unpackhi_epi8(v, v);
            let t = _mm_unpackhi_epi16(t, t);
            carry = _mm_shuffle_epi32::<0xff>(t);
        }
        let prev = _mm_cvtsi128_si32(carry) as u8;
        (prev, blocks.into_remainder())
    }
}

/// The plain definition, for tests of [`undo_predictor`].
#[cfg(test)]
fn undo_predictor_scalar(buf: &mut [u8]) {
    for i in 1..buf.len() {
        buf[i] = buf[i - 1].wrapping_add(buf[i]).wrapping_sub(128);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn predictor_matches_the_definition() {
        // Lengths around the 16-byte blocks, bytes from a fixed LCG.
        let mut s = 12345u32;
        for len in (0..70).chain([255, 256, 257, 1000]) {
            let mut a: Vec<u8> = (0..len)
                .map(|_| {
                    s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                    (s >> 24) as u8
                })
                .collect();
            let mut b = a.clone();
            undo_predictor(&mut a);
            undo_predictor_scalar(&mut b);
            assert_eq!(a, b, "len {len}");
        }
    }

    #[test]
    fn interleave_pairs() {
        let mut out = [0u8; 6];
        interleave(&[1, 3, 5], &[2, 4, 6], &mut out);
        assert_eq!(out, [1, 2, 3, 4, 5, 6]);
    }
}
