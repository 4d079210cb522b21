//! The `.prt` file: a fixed 128-byte little-endian header, then little-endian f32 arrays.
//!
//! ```text
//! offset type     field
//!      0 [u8; 8]  magic "SHLTPRT\0"
//!      8 u32      version (1)
//!     12 u32      header_bytes (128: the payload starts here)
//!     16 u32      lmax
//!     20 u32      n_coeffs = (lmax+1)^2
//!     24 u32      mode: 0 unshadowed, 1 shadowed, 2 interreflected
//!     28 u32      bounces (interreflection bounces; 0 unless mode 2)
//!     32 u32      vertices
//!     36 u32      triangles (of the mesh the transfer was baked on)
//!     40 u32      channels (diffuse transfer channels: 1 grey or 3 RGB)
//!     44 u32      samples (diffuse rays per vertex; 0 for unshadowed, which is exact)
//!     48 u32      glossy_channels (0: no glossy matrices; 1 self-shadowed; = channels when interreflected)
//!     52 u32      glossy_samples (rays per vertex of the glossy pass)
//!     56 u64      seed
//!     64 u64      mesh_hash (FNV-1a 64 of the positions as f32 LE then the triangles as u32 LE)
//!     72 u32      sampler: 0 stratified (cosine-weighted hemisphere / uniform sphere), 1 a caller's rule,
//!                 2 Owen-scrambled Sobol (the default)
//!     76 u32      flags: bit 0 albedo from the mesh's vertex colours, bit 1 mesh welded on load,
//!                 bit 2 glossy matrices include interreflection, bit 3 two-sided back faces
//!                 (see [`BackFaces`]; clear in files written before the policy existed: black)
//!     80 f32      ray_offset (model units)
//!     84 f32[3]   albedo (the constant albedo; unused channels and mesh albedo: 0)
//!     96 u8[24]   reserved (zero)
//!    120 u64      payload_hash (FNV-1a 64 of every byte after the header)
//!    128          diffuse   f32[vertices][channels][n_coeffs]  (the front sides')
//!                 normals   f32[vertices][3]          (unit vertex normals used by the bake)
//!                 glossy    f32[vertices][glossy_channels][n_coeffs][n_coeffs]  (row i, column j)
//!                 back      f32[vertices][channels][n_coeffs]  (only with flag bit 3: the back
//!                           sides' transfer, hemisphere about −N; last, so a reader of the
//!                           blocks above needs no change)
//! ```
use crate::error::TransferError;

pub const MAGIC: &[u8; 8] = b"SHLTPRT\0";
pub const VERSION: u32 = 1;
pub const HEADER_BYTES: usize = 128;

/// The largest `.prt` or `.cpca` file read: 16 GiB (a header announcing more is refused before
/// anything is read or allocated). The largest bakes in reach are well under it: 437 000
/// vertices (the full Stanford dragon) × 3 channels × 289 coefficients (lmax 16) × 4 bytes is
/// 1.5 GB; glossy matrices at lmax 8 are 26 KB per vertex and channel, 2.6 GB for 100 000 vertices.
pub const MAX_TRANSFER_FILE_BYTES: u64 = 16 << 30;

/// How visibility and interreflection enter the transfer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// `T_i = (ρ/π) Â_l y_i(N)` (exact, no rays).
    Unshadowed,
    /// `T_i = (ρ/π) ∫ V(s) max(N·s,0) y_i(s) ds`.
    Shadowed,
    /// Shadowed plus `bounces` diffuse interreflection bounces.
    Interreflected,
}

impl Mode {
    pub fn code(self) -> u32 {
        match self {
            Mode::Unshadowed => 0,
            Mode::Shadowed => 1,
            Mode::Interreflected => 2,
        }
    }
    pub fn from_code(c: u32) -> Option<Mode> {
        Some(match c {
            0 => Mode::Unshadowed,
            1 => Mode::Shadowed,
            2 => Mode::Interreflected,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Unshadowed => "unshadowed",
            Mode::Shadowed => "shadowed",
            Mode::Interreflected => "interreflected",
        }
    }
}

impl std::str::FromStr for Mode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "unshadowed" => Ok(Mode::Unshadowed),
            "shadowed" => Ok(Mode::Shadowed),
            "interreflected" => Ok(Mode::Interreflected),
            _ => Err(format!("unknown mode '{s}' (expected unshadowed, shadowed or interreflected)")),
        }
    }
}

pub const FLAG_MESH_ALBEDO: u32 = 1;
pub const FLAG_WELDED: u32 = 2;
pub const FLAG_GLOSSY_INTERREFLECTED: u32 = 4;
/// The transfer was baked with [`BackFaces::TwoSided`] and holds a back-side block.
pub const FLAG_TWO_SIDED: u32 = 8;

/// What a ray that meets a triangle from behind (`n_g·d > 0`, `n_g = (p1−p0)×(p2−p0)`) sees.
///
/// Shadows never depend on it: every face blocks light from either side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BackFaces {
    /// The back side reflects nothing: a back hit is black (in the bake's interreflection
    /// gather, at primary hits, in the path tracer). Right for a closed, consistently oriented
    /// mesh, whose back sides are inside; the behaviour of files written before the policy.
    #[default]
    Black,
    /// Every surface has two sides, each a Lambertian reflector of the same albedo: a back hit is
    /// shaded as a front hit with the shading and geometric normals flipped, with the back
    /// side's own light (a second transfer vector per vertex, baked over the hemisphere about
    /// `−N` from `P − εN`). What production renderers do for open scanned meshes.
    TwoSided,
}

impl BackFaces {
    pub const ALL: [BackFaces; 2] = [BackFaces::Black, BackFaces::TwoSided];

    /// `"black"` or `"two-sided"` (the spelling of `--backfaces`).
    pub fn name(self) -> &'static str {
        match self {
            BackFaces::Black => "black",
            BackFaces::TwoSided => "two-sided",
        }
    }

    /// Sides of transfer a bake stores per vertex: 1 (front) or 2 (front, then back).
    pub fn sides(self) -> usize {
        match self {
            BackFaces::Black => 1,
            BackFaces::TwoSided => 2,
        }
    }

    /// The policy a header's flags record (bit 3 clear: black).
    pub fn from_flags(flags: u32) -> BackFaces {
        if flags & FLAG_TWO_SIDED != 0 {
            BackFaces::TwoSided
        } else {
            BackFaces::Black
        }
    }
}

impl std::str::FromStr for BackFaces {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        BackFaces::ALL.into_iter().find(|b| b.name() == s).ok_or_else(|| format!("unknown back-face policy '{s}' (expected black or two-sided)"))
    }
}

/// The header fields of a `.prt` file (see the module docs for the byte layout).
#[derive(Clone, Debug, PartialEq)]
pub struct PrtHeader {
    pub lmax: u32,
    pub mode: Mode,
    pub bounces: u32,
    pub vertices: u32,
    pub triangles: u32,
    pub channels: u32,
    pub samples: u32,
    pub glossy_channels: u32,
    pub glossy_samples: u32,
    pub seed: u64,
    pub mesh_hash: u64,
    pub sampler: u32,
    pub flags: u32,
    pub ray_offset: f32,
    pub albedo: [f32; 3],
}

impl PrtHeader {
    pub fn n_coeffs(&self) -> usize {
        ((self.lmax + 1) * (self.lmax + 1)) as usize
    }
    /// The back-face policy the transfer was baked with (flag bit 3).
    pub fn backfaces(&self) -> BackFaces {
        BackFaces::from_flags(self.flags)
    }
    /// Length in f32 of each payload block: (diffuse, both sides when two-sided; normals; glossy).
    pub fn block_lens(&self) -> (usize, usize, usize) {
        let v = self.vertices as usize;
        let n = self.n_coeffs();
        (self.backfaces().sides() * v * self.channels as usize * n, v * 3, v * self.glossy_channels as usize * n * n)
    }
    /// The total file size this header announces, `None` when it overflows a u64 (checked
    /// arithmetic: the fields come from a file).
    pub fn announced_bytes(&self) -> Option<u64> {
        let (v, c, g, n) = (self.vertices as u64, self.channels as u64, self.glossy_channels as u64, self.n_coeffs() as u64);
        let diffuse = v.checked_mul(c)?.checked_mul(n)?.checked_mul(self.backfaces().sides() as u64)?;
        let glossy = v.checked_mul(g)?.checked_mul(n)?.checked_mul(n)?;
        let floats = diffuse.checked_add(v.checked_mul(3)?)?.checked_add(glossy)?;
        floats.checked_mul(4)?.checked_add(HEADER_BYTES as u64)
    }
    /// The total file size this header announces (a header from [`PrtFile::header_from_bytes`]
    /// announces at most [`MAX_TRANSFER_FILE_BYTES`]).
    pub fn file_bytes(&self) -> usize {
        let (a, b, c) = self.block_lens();
        HEADER_BYTES + 4 * (a + b + c)
    }
}

/// A whole `.prt` file in memory.
#[derive(Clone, Debug, PartialEq)]
pub struct PrtFile {
    pub header: PrtHeader,
    /// `[vertex][channel][coefficient]`; a two-sided file ([`BackFaces::TwoSided`]) holds the
    /// front sides, then the back sides (`[side][vertex][channel][coefficient]`; on disk the back
    /// block comes last).
    pub diffuse: Vec<f32>,
    /// `[vertex][xyz]`.
    pub normals: Vec<f32>,
    /// `[vertex][glossy channel][row i][column j]`; empty when `glossy_channels == 0`.
    pub glossy: Vec<f32>,
}

/// FNV-1a 64-bit over a byte stream, fed in pieces.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a(pub u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a {
    #[inline]
    pub fn update(&mut self, bytes: &[u8]) {
        let mut h = self.0;
        for &b in bytes {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        self.0 = h;
    }
}

/// The mesh hash stored in `.prt` headers: FNV-1a 64 of every position coordinate as f32
/// little-endian bytes (vertex order, x y z), followed by every triangle index as u32 little-endian.
pub fn mesh_hash(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> u64 {
    let mut h = Fnv1a::default();
    for p in positions {
        for c in p {
            h.update(&c.to_le_bytes());
        }
    }
    for t in triangles {
        for i in t {
            h.update(&i.to_le_bytes());
        }
    }
    h.0
}

fn put_u32(b: &mut [u8], off: usize, v: u32) {
    b[off..off + 4].copy_from_slice(&v.to_le_bytes());
}
fn put_u64(b: &mut [u8], off: usize, v: u64) {
    b[off..off + 8].copy_from_slice(&v.to_le_bytes());
}
fn get_u32(b: &[u8], off: usize) -> u32 {
    u32::from_le_bytes(b[off..off + 4].try_into().expect("4 bytes"))
}
fn get_u64(b: &[u8], off: usize) -> u64 {
    u64::from_le_bytes(b[off..off + 8].try_into().expect("8 bytes"))
}
fn get_f32(b: &[u8], off: usize) -> f32 {
    f32::from_le_bytes(b[off..off + 4].try_into().expect("4 bytes"))
}

fn extend_f32(out: &mut Vec<u8>, v: &[f32]) {
    out.reserve(v.len() * 4);
    for x in v {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

/// Read the whole transfer file `path` (`what`: "a .prt file", "a .cpca file") with
/// [`shlight_sh::coeffs_file::read_file_capped`] and [`MAX_TRANSFER_FILE_BYTES`]; errors name the file.
pub(crate) fn read_transfer_file(path: &std::path::Path, what: &str) -> Result<Vec<u8>, TransferError> {
    shlight_sh::coeffs_file::read_file_capped(path, MAX_TRANSFER_FILE_BYTES, what).map_err(|e| TransferError::in_file(path, format!("cannot read: {e}")))
}

/// An error naming the first NaN or infinite value of `values` (`what`: the block), if any.
/// Bakes write finite values only; a non-finite one is corruption.
pub(crate) fn check_finite(values: &[f32], what: &str) -> Result<(), TransferError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(TransferError::new(format!(
            "{what} value {k} is {} ({} of the {} values are NaN or infinite): the file is corrupt",
            values[k],
            values.iter().filter(|v| !v.is_finite()).count(),
            values.len()
        ))),
        None => Ok(()),
    }
}

fn read_f32s(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().expect("4 bytes"))).collect()
}

impl PrtFile {
    /// Check that the arrays have the lengths the header announces.
    pub fn validate(&self) -> Result<(), TransferError> {
        let (a, b, c) = self.header.block_lens();
        if self.diffuse.len() != a || self.normals.len() != b || self.glossy.len() != c {
            return Err(TransferError::new(format!(
                "payload sizes ({}, {}, {}) do not match the header ({a}, {b}, {c})",
                self.diffuse.len(),
                self.normals.len(),
                self.glossy.len()
            )));
        }
        Ok(())
    }

    /// Encode the whole file in memory (the caller writes it atomically).
    pub fn to_bytes(&self) -> Result<Vec<u8>, TransferError> {
        self.validate()?;
        let h = &self.header;
        let mut out = vec![0u8; HEADER_BYTES];
        out.reserve(h.file_bytes() - HEADER_BYTES);
        let front = self.front_diffuse().len();
        extend_f32(&mut out, &self.diffuse[..front]);
        extend_f32(&mut out, &self.normals);
        extend_f32(&mut out, &self.glossy);
        extend_f32(&mut out, &self.diffuse[front..]);
        let mut ph = Fnv1a::default();
        ph.update(&out[HEADER_BYTES..]);
        let b = &mut out[..HEADER_BYTES];
        b[0..8].copy_from_slice(MAGIC);
        put_u32(b, 8, VERSION);
        put_u32(b, 12, HEADER_BYTES as u32);
        put_u32(b, 16, h.lmax);
        put_u32(b, 20, h.n_coeffs() as u32);
        put_u32(b, 24, h.mode.code());
        put_u32(b, 28, h.bounces);
        put_u32(b, 32, h.vertices);
        put_u32(b, 36, h.triangles);
        put_u32(b, 40, h.channels);
        put_u32(b, 44, h.samples);
        put_u32(b, 48, h.glossy_channels);
        put_u32(b, 52, h.glossy_samples);
        put_u64(b, 56, h.seed);
        put_u64(b, 64, h.mesh_hash);
        put_u32(b, 72, h.sampler);
        put_u32(b, 76, h.flags);
        b[80..84].copy_from_slice(&h.ray_offset.to_le_bytes());
        for k in 0..3 {
            b[84 + 4 * k..88 + 4 * k].copy_from_slice(&h.albedo[k].to_le_bytes());
        }
        put_u64(b, 120, ph.0);
        Ok(out)
    }

    /// Decode and validate a whole file: magic, version, sizes, the payload hash. Errors say what
    /// is wrong (the caller adds the file name).
    pub fn from_bytes(bytes: &[u8]) -> Result<PrtFile, TransferError> {
        let h = Self::header_from_bytes(bytes)?;
        let want = h.file_bytes();
        if bytes.len() != want {
            return Err(TransferError::new(format!(
                "file is {} bytes but its header announces {want} (truncated or not a shlight .prt file)",
                bytes.len()
            )));
        }
        let mut ph = Fnv1a::default();
        ph.update(&bytes[HEADER_BYTES..]);
        let stored = get_u64(bytes, 120);
        if ph.0 != stored {
            return Err(TransferError::new(format!(
                "payload hash mismatch (stored {stored:016x}, computed {:016x}): the file is corrupt",
                ph.0
            )));
        }
        let (a, b, c) = h.block_lens();
        let p = &bytes[HEADER_BYTES..];
        // The front block first; a two-sided file's back block is the last one.
        let af = a / h.backfaces().sides();
        let mut diffuse = read_f32s(&p[..4 * af]);
        let normals = read_f32s(&p[4 * af..4 * (af + b)]);
        let glossy = read_f32s(&p[4 * (af + b)..4 * (af + b + c)]);
        diffuse.extend(read_f32s(&p[4 * (af + b + c)..4 * (a + b + c)]));
        check_finite(&diffuse, "diffuse transfer")?;
        check_finite(&normals, "normals")?;
        check_finite(&glossy, "glossy transfer")?;
        Ok(PrtFile { header: h, diffuse, normals, glossy })
    }

    /// Decode only the header (at least 128 bytes), checking magic, version and field ranges.
    pub fn header_from_bytes(bytes: &[u8]) -> Result<PrtHeader, TransferError> {
        if bytes.len() < HEADER_BYTES {
            return Err(TransferError::new(format!(
                "file is {} bytes, shorter than the {HEADER_BYTES}-byte .prt header",
                bytes.len()
            )));
        }
        if &bytes[0..8] != MAGIC {
            return Err(TransferError::new("not a shlight .prt file (bad magic; expected \"SHLTPRT\\0\")"));
        }
        let version = get_u32(bytes, 8);
        if version != VERSION {
            return Err(TransferError::new(format!(".prt version {version} is not supported (this shlight reads version {VERSION})")));
        }
        let hb = get_u32(bytes, 12);
        if hb as usize != HEADER_BYTES {
            return Err(TransferError::new(format!("header size {hb} is not {HEADER_BYTES}")));
        }
        let lmax = get_u32(bytes, 16);
        if lmax > crate::MAX_LMAX as u32 {
            return Err(TransferError::new(format!("lmax {lmax} is out of range (0..={})", crate::MAX_LMAX)));
        }
        let n = get_u32(bytes, 20);
        if n != (lmax + 1) * (lmax + 1) {
            return Err(TransferError::new(format!("n_coeffs {n} does not equal (lmax+1)² for lmax {lmax}")));
        }
        let mode_code = get_u32(bytes, 24);
        let mode = Mode::from_code(mode_code).ok_or_else(|| TransferError::new(format!("unknown mode code {mode_code}")))?;
        let channels = get_u32(bytes, 40);
        if channels == 0 || channels > 4 {
            return Err(TransferError::new(format!("channels {channels} is out of range (1..=4)")));
        }
        let glossy_channels = get_u32(bytes, 48);
        if glossy_channels > channels {
            return Err(TransferError::new(format!("glossy_channels {glossy_channels} exceeds channels {channels}")));
        }
        if glossy_channels > 0 && lmax > crate::MAX_GLOSSY_LMAX as u32 {
            return Err(TransferError::new(format!("glossy matrices at lmax {lmax}: out of range (0..={})", crate::MAX_GLOSSY_LMAX)));
        }
        let h = PrtHeader {
            lmax,
            mode,
            bounces: get_u32(bytes, 28),
            vertices: get_u32(bytes, 32),
            triangles: get_u32(bytes, 36),
            channels,
            samples: get_u32(bytes, 44),
            glossy_channels,
            glossy_samples: get_u32(bytes, 52),
            seed: get_u64(bytes, 56),
            mesh_hash: get_u64(bytes, 64),
            sampler: get_u32(bytes, 72),
            flags: get_u32(bytes, 76),
            ray_offset: get_f32(bytes, 80),
            albedo: [get_f32(bytes, 84), get_f32(bytes, 88), get_f32(bytes, 92)],
        };
        if !h.ray_offset.is_finite() || h.albedo.iter().any(|a| !a.is_finite()) {
            return Err(TransferError::new(format!("the header's ray offset {} or albedo {:?} is not finite", h.ray_offset, h.albedo)));
        }
        let announced = h.announced_bytes();
        if announced.is_none_or(|b| b > MAX_TRANSFER_FILE_BYTES) {
            return Err(TransferError::new(format!(
                "the header announces {} vertices × {channels} channels at lmax {lmax} ({glossy_channels} glossy), {}: more than the {MAX_TRANSFER_FILE_BYTES}-byte limit of a .prt file",
                h.vertices,
                announced.map_or("a size that overflows".to_string(), |b| format!("{b} bytes"))
            )));
        }
        Ok(h)
    }

    /// Read and check the `.prt` file `path`: a regular file of at most
    /// [`MAX_TRANSFER_FILE_BYTES`], then [`PrtFile::from_bytes`]. Errors name the file.
    pub fn read(path: &std::path::Path) -> Result<PrtFile, TransferError> {
        let bytes = read_transfer_file(path, "a .prt file")?;
        PrtFile::from_bytes(&bytes).map_err(|e| e.with_file(path))
    }

    pub fn n_coeffs(&self) -> usize {
        self.header.n_coeffs()
    }
    pub fn vertices(&self) -> usize {
        self.header.vertices as usize
    }
    pub fn channels(&self) -> usize {
        self.header.channels as usize
    }
    /// The diffuse transfer vector of `vertex`, `channel` (its front side).
    pub fn transfer(&self, vertex: usize, channel: usize) -> &[f32] {
        let n = self.n_coeffs();
        let o = (vertex * self.channels() + channel) * n;
        &self.diffuse[o..o + n]
    }
    /// The back side's diffuse transfer vector of `vertex`, `channel` (hemisphere about `−N`);
    /// `None` unless the file is two-sided.
    pub fn back_transfer(&self, vertex: usize, channel: usize) -> Option<&[f32]> {
        if self.header.backfaces() != BackFaces::TwoSided {
            return None;
        }
        let n = self.n_coeffs();
        let o = ((self.vertices() + vertex) * self.channels() + channel) * n;
        Some(&self.diffuse[o..o + n])
    }
    /// The front sides' diffuse transfer, `[vertex][channel][coefficient]`.
    pub fn front_diffuse(&self) -> &[f32] {
        &self.diffuse[..self.vertices() * self.channels() * self.n_coeffs()]
    }
    /// The glossy transfer matrix (row-major n×n) of `vertex`, glossy `channel`.
    pub fn glossy_matrix(&self, vertex: usize, channel: usize) -> &[f32] {
        let n = self.n_coeffs();
        let gc = self.header.glossy_channels as usize;
        let o = (vertex * gc + channel) * n * n;
        &self.glossy[o..o + n * n]
    }
}
