//! The few Embree C API entry points the Embree backend uses, declared by hand.
//!
//! Written against Embree 3.13 (`/usr/include/embree3`, Debian's `libembree-dev`). Embree 4 keeps
//! every declaration here except the two ray queries, whose context argument became an optional
//! `RTCIntersectArguments*` / `RTCOccludedArguments*` placed last; those two differ under
//! `cfg(embree4)` (set by build.rs when it finds `embree4/rtcore.h`), and nothing else needs to.
//! Layouts assume `RTC_MAX_INSTANCE_LEVEL_COUNT == 1` and no `EMBREE_MIN_WIDTH`, which build.rs
//! checks in `rtcore_config.h` before compiling this in.
#![allow(non_camel_case_types, dead_code)]
use std::ffi::{c_char, c_int, c_uint, c_void};

pub type RTCDevice = *mut c_void;
pub type RTCScene = *mut c_void;
pub type RTCGeometry = *mut c_void;

pub const RTC_GEOMETRY_TYPE_TRIANGLE: c_int = 0;
pub const RTC_BUFFER_TYPE_INDEX: c_int = 0;
pub const RTC_BUFFER_TYPE_VERTEX: c_int = 1;
pub const RTC_FORMAT_UINT3: c_int = 0x5003;
pub const RTC_FORMAT_FLOAT3: c_int = 0x9003;
pub const RTC_BUILD_QUALITY_LOW: c_int = 0;
pub const RTC_BUILD_QUALITY_MEDIUM: c_int = 1;
pub const RTC_BUILD_QUALITY_HIGH: c_int = 2;
pub const RTC_SCENE_FLAG_NONE: c_int = 0;
pub const RTC_SCENE_FLAG_ROBUST: c_int = 1 << 2;
pub const RTC_INVALID_GEOMETRY_ID: c_uint = u32::MAX;
pub const RTC_ERROR_NONE: c_int = 0;

/// `struct RTCRay` (16-byte aligned).
#[repr(C, align(16))]
#[derive(Clone, Copy, Debug, Default)]
pub struct RTCRay {
    pub org_x: f32,
    pub org_y: f32,
    pub org_z: f32,
    pub tnear: f32,
    pub dir_x: f32,
    pub dir_y: f32,
    pub dir_z: f32,
    pub time: f32,
    pub tfar: f32,
    pub mask: c_uint,
    pub id: c_uint,
    pub flags: c_uint,
}

/// `struct RTCHit` (16-byte aligned). The trailing reserve leaves room for the `instPrimID` array
/// that later Embree 4 releases add after `instID`; Embree 3 never touches it.
#[repr(C, align(16))]
#[derive(Clone, Copy, Debug, Default)]
pub struct RTCHit {
    pub ng_x: f32,
    pub ng_y: f32,
    pub ng_z: f32,
    pub u: f32,
    pub v: f32,
    pub prim_id: c_uint,
    pub geom_id: c_uint,
    pub inst_id: [c_uint; 1],
    pub reserve: [c_uint; 4],
}

/// `struct RTCRayHit`.
#[repr(C, align(16))]
#[derive(Clone, Copy, Debug, Default)]
pub struct RTCRayHit {
    pub ray: RTCRay,
    pub hit: RTCHit,
}

/// `struct RTCIntersectContext` (Embree 3) for one instance level and no min-width curves.
#[cfg(not(embree4))]
#[repr(C)]
pub struct RTCIntersectContext {
    pub flags: c_int,
    pub filter: *const c_void,
    pub inst_id: [c_uint; 1],
}

#[cfg(not(embree4))]
impl RTCIntersectContext {
    /// What the header's inline `rtcInitIntersectContext` does.
    pub fn new() -> Self {
        RTCIntersectContext { flags: 0 /* RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT */, filter: std::ptr::null(), inst_id: [RTC_INVALID_GEOMETRY_ID] }
    }
}

/// `RTC_INTERSECT_CONTEXT_FLAG_COHERENT`: the rays of one stream call are coherent (Embree 3).
pub const RTC_INTERSECT_CONTEXT_FLAG_COHERENT: c_int = 1;

#[cfg(not(embree4))]
impl RTCIntersectContext {
    /// A context for a stream of coherent rays (`rtcOccluded1M`/`rtcIntersect1M`).
    pub fn coherent() -> Self {
        RTCIntersectContext { flags: RTC_INTERSECT_CONTEXT_FLAG_COHERENT, ..RTCIntersectContext::new() }
    }
}

/// `struct RTCRayN` for a compile-time width N = 4, 8 or 16 (`RTCRay4/8/16`): SoA, one array per
/// field. Embree wants 16/32/64-byte alignment for N = 4/8/16; 64 serves all three, and
/// `12·4·N` bytes is a multiple of 64 for each, so the hit that follows in [`RTCRayHitPacket`]
/// sits at the same offset as in the C struct.
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct RTCRayPacket<const N: usize> {
    pub org_x: [f32; N],
    pub org_y: [f32; N],
    pub org_z: [f32; N],
    pub tnear: [f32; N],
    pub dir_x: [f32; N],
    pub dir_y: [f32; N],
    pub dir_z: [f32; N],
    pub time: [f32; N],
    pub tfar: [f32; N],
    pub mask: [c_uint; N],
    pub id: [c_uint; N],
    pub flags: [c_uint; N],
}

/// `struct RTCHitN` (`RTCHit4/8/16`), with a trailing reserve for the `instPrimID` arrays of later
/// Embree 4 releases (never touched by Embree 3).
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct RTCHitPacket<const N: usize> {
    pub ng_x: [f32; N],
    pub ng_y: [f32; N],
    pub ng_z: [f32; N],
    pub u: [f32; N],
    pub v: [f32; N],
    pub prim_id: [c_uint; N],
    pub geom_id: [c_uint; N],
    pub inst_id: [[c_uint; N]; 1],
    pub reserve: [[c_uint; N]; 1],
}

/// `struct RTCRayHitN` (`RTCRayHit4/8/16`).
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct RTCRayHitPacket<const N: usize> {
    pub ray: RTCRayPacket<N>,
    pub hit: RTCHitPacket<N>,
}

impl<const N: usize> RTCRayPacket<N> {
    pub fn zeroed() -> Self {
        RTCRayPacket {
            org_x: [0.0; N],
            org_y: [0.0; N],
            org_z: [0.0; N],
            tnear: [0.0; N],
            dir_x: [0.0; N],
            dir_y: [0.0; N],
            dir_z: [0.0; N],
            time: [0.0; N],
            tfar: [0.0; N],
            mask: [u32::MAX; N],
            id: [0; N],
            flags: [0; N],
        }
    }
}

impl<const N: usize> RTCHitPacket<N> {
    pub fn invalid() -> Self {
        RTCHitPacket {
            ng_x: [0.0; N],
            ng_y: [0.0; N],
            ng_z: [0.0; N],
            u: [0.0; N],
            v: [0.0; N],
            prim_id: [0; N],
            geom_id: [RTC_INVALID_GEOMETRY_ID; N],
            inst_id: [[RTC_INVALID_GEOMETRY_ID; N]; 1],
            reserve: [[0; N]; 1],
        }
    }
}

pub type RTCErrorFunction = Option<unsafe extern "C" fn(user: *mut c_void, code: c_int, msg: *const c_char)>;

extern "C" {
    pub fn rtcNewDevice(config: *const c_char) -> RTCDevice;
    pub fn rtcReleaseDevice(device: RTCDevice);
    pub fn rtcGetDeviceError(device: RTCDevice) -> c_int;
    pub fn rtcSetDeviceErrorFunction(device: RTCDevice, f: RTCErrorFunction, user: *mut c_void);

    pub fn rtcNewScene(device: RTCDevice) -> RTCScene;
    pub fn rtcSetSceneFlags(scene: RTCScene, flags: c_int);
    pub fn rtcSetSceneBuildQuality(scene: RTCScene, quality: c_int);
    pub fn rtcCommitScene(scene: RTCScene);
    pub fn rtcReleaseScene(scene: RTCScene);

    pub fn rtcNewGeometry(device: RTCDevice, kind: c_int) -> RTCGeometry;
    pub fn rtcSetNewGeometryBuffer(
        geometry: RTCGeometry,
        buffer_type: c_int,
        slot: c_uint,
        format: c_int,
        byte_stride: usize,
        item_count: usize,
    ) -> *mut c_void;
    pub fn rtcSetGeometryBuildQuality(geometry: RTCGeometry, quality: c_int);
    pub fn rtcCommitGeometry(geometry: RTCGeometry);
    pub fn rtcAttachGeometry(scene: RTCScene, geometry: RTCGeometry) -> c_uint;
    pub fn rtcReleaseGeometry(geometry: RTCGeometry);
}

#[cfg(not(embree4))]
extern "C" {
    fn rtcIntersect1(scene: RTCScene, context: *mut RTCIntersectContext, rayhit: *mut RTCRayHit);
    fn rtcOccluded1(scene: RTCScene, context: *mut RTCIntersectContext, ray: *mut RTCRay);
}

#[cfg(not(embree4))]
extern "C" {
    fn rtcIntersect4(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, rayhit: *mut c_void);
    fn rtcIntersect8(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, rayhit: *mut c_void);
    fn rtcIntersect16(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, rayhit: *mut c_void);
    fn rtcOccluded4(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, ray: *mut c_void);
    fn rtcOccluded8(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, ray: *mut c_void);
    fn rtcOccluded16(valid: *const c_int, scene: RTCScene, context: *mut RTCIntersectContext, ray: *mut c_void);
    fn rtcIntersect1M(scene: RTCScene, context: *mut RTCIntersectContext, rayhit: *mut RTCRayHit, m: c_uint, byte_stride: usize);
    fn rtcOccluded1M(scene: RTCScene, context: *mut RTCIntersectContext, ray: *mut RTCRay, m: c_uint, byte_stride: usize);
}

#[cfg(embree4)]
extern "C" {
    fn rtcIntersect4(valid: *const c_int, scene: RTCScene, rayhit: *mut c_void, args: *mut c_void);
    fn rtcIntersect8(valid: *const c_int, scene: RTCScene, rayhit: *mut c_void, args: *mut c_void);
    fn rtcIntersect16(valid: *const c_int, scene: RTCScene, rayhit: *mut c_void, args: *mut c_void);
    fn rtcOccluded4(valid: *const c_int, scene: RTCScene, ray: *mut c_void, args: *mut c_void);
    fn rtcOccluded8(valid: *const c_int, scene: RTCScene, ray: *mut c_void, args: *mut c_void);
    fn rtcOccluded16(valid: *const c_int, scene: RTCScene, ray: *mut c_void, args: *mut c_void);
}

#[cfg(embree4)]
extern "C" {
    fn rtcIntersect1(scene: RTCScene, rayhit: *mut RTCRayHit, args: *mut c_void);
    fn rtcOccluded1(scene: RTCScene, ray: *mut RTCRay, args: *mut c_void);
}

/// The closest-hit query for one ray (the version-specific call lives here and only here).
///
/// # Safety
/// `scene` must be a committed scene that outlives the call.
#[inline(always)]
pub unsafe fn intersect1(scene: RTCScene, rayhit: &mut RTCRayHit) {
    #[cfg(not(embree4))]
    {
        let mut ctx = RTCIntersectContext::new();
        rtcIntersect1(scene, &mut ctx, rayhit);
    }
    #[cfg(embree4)]
    rtcIntersect1(scene, rayhit, std::ptr::null_mut());
}

/// The any-hit (occlusion) query for one ray; on a hit Embree sets `tfar` to −∞.
///
/// # Safety
/// As [`intersect1`].
#[inline(always)]
pub unsafe fn occluded1(scene: RTCScene, ray: &mut RTCRay) {
    #[cfg(not(embree4))]
    {
        let mut ctx = RTCIntersectContext::new();
        rtcOccluded1(scene, &mut ctx, ray);
    }
    #[cfg(embree4)]
    rtcOccluded1(scene, ray, std::ptr::null_mut());
}

/// The closest-hit query for a packet of N = 4, 8 or 16 rays; lanes whose `valid` entry is 0 are
/// left alone (−1 = active, Embree's convention).
///
/// # Safety
/// As [`intersect1`]; N must be 4, 8 or 16 (checked: other widths panic).
#[inline(always)]
pub unsafe fn intersect_packet<const N: usize>(valid: &[c_int; N], scene: RTCScene, rayhit: &mut RTCRayHitPacket<N>) {
    let p = rayhit as *mut RTCRayHitPacket<N> as *mut c_void;
    #[cfg(not(embree4))]
    {
        let mut ctx = RTCIntersectContext::coherent();
        match N {
            4 => rtcIntersect4(valid.as_ptr(), scene, &mut ctx, p),
            8 => rtcIntersect8(valid.as_ptr(), scene, &mut ctx, p),
            16 => rtcIntersect16(valid.as_ptr(), scene, &mut ctx, p),
            _ => panic!("Embree packets are 4, 8 or 16 rays wide, not {N}"),
        }
    }
    #[cfg(embree4)]
    match N {
        4 => rtcIntersect4(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        8 => rtcIntersect8(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        16 => rtcIntersect16(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        _ => panic!("Embree packets are 4, 8 or 16 rays wide, not {N}"),
    }
}

/// The any-hit query for a packet of N = 4, 8 or 16 rays; a lane that hits gets `tfar = −∞`.
///
/// # Safety
/// As [`intersect_packet`].
#[inline(always)]
pub unsafe fn occluded_packet<const N: usize>(valid: &[c_int; N], scene: RTCScene, ray: &mut RTCRayPacket<N>) {
    let p = ray as *mut RTCRayPacket<N> as *mut c_void;
    #[cfg(not(embree4))]
    {
        let mut ctx = RTCIntersectContext::coherent();
        match N {
            4 => rtcOccluded4(valid.as_ptr(), scene, &mut ctx, p),
            8 => rtcOccluded8(valid.as_ptr(), scene, &mut ctx, p),
            16 => rtcOccluded16(valid.as_ptr(), scene, &mut ctx, p),
            _ => panic!("Embree packets are 4, 8 or 16 rays wide, not {N}"),
        }
    }
    #[cfg(embree4)]
    match N {
        4 => rtcOccluded4(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        8 => rtcOccluded8(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        16 => rtcOccluded16(valid.as_ptr(), scene, p, std::ptr::null_mut()),
        _ => panic!("Embree packets are 4, 8 or 16 rays wide, not {N}"),
    }
}

/// The closest-hit query for a stream of rays (`rtcIntersect1M`, flagged coherent). Embree 3
/// only (Embree 4 dropped the stream API).
///
/// # Safety
/// As [`intersect1`]; every element's hit must be initialised as for `rtcIntersect1`.
#[cfg(not(embree4))]
#[inline(always)]
pub unsafe fn intersect_stream(scene: RTCScene, rayhits: &mut [RTCRayHit]) {
    let mut ctx = RTCIntersectContext::coherent();
    rtcIntersect1M(scene, &mut ctx, rayhits.as_mut_ptr(), rayhits.len() as c_uint, std::mem::size_of::<RTCRayHit>());
}

/// The any-hit query for a stream of rays (`rtcOccluded1M`, flagged coherent). Embree 3 only.
///
/// # Safety
/// As [`intersect1`].
#[cfg(not(embree4))]
#[inline(always)]
pub unsafe fn occluded_stream(scene: RTCScene, rays: &mut [RTCRay]) {
    let mut ctx = RTCIntersectContext::coherent();
    rtcOccluded1M(scene, &mut ctx, rays.as_mut_ptr(), rays.len() as c_uint, std::mem::size_of::<RTCRay>());
}
