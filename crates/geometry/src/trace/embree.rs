//! The Embree backend: one device, one scene, one triangle geometry sharing our index order.
use super::embree_sys as sys;
use super::edges::{Incidence, NEAR_EDGE};
use super::tri::ShearedRay;
use super::{Hit, Ray, RayTracer, TraceMode};
use crate::error::GeometryError;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;
use std::time::Instant;

pub(crate) struct EmbreeTracer {
    device: sys::RTCDevice,
    scene: sys::RTCScene,
    build_seconds: f64,
    mode: TraceMode,
    /// Triangle corners (padded to 4 floats) in mesh order, for [`canonical_hit`].
    corners: Vec<[[f32; 4]; 3]>,
    /// The mesh's triangles and their incidence, for hits exactly on an edge.
    triangles: Vec<[u32; 3]>,
    incidence: Incidence,
}

// SAFETY: an Embree device and a committed scene may be used from any thread, and queries
// (rtcIntersect1/rtcOccluded1) on a committed scene are thread-safe; we never modify the scene
// after committing it.
unsafe impl Send for EmbreeTracer {}
unsafe impl Sync for EmbreeTracer {}

static LAST_ERROR: Mutex<String> = Mutex::new(String::new());

unsafe extern "C" fn on_error(_user: *mut c_void, code: c_int, msg: *const c_char) {
    let text = if msg.is_null() { String::new() } else { CStr::from_ptr(msg).to_string_lossy().into_owned() };
    if let Ok(mut e) = LAST_ERROR.lock() {
        *e = format!("Embree error {code}: {text}");
    }
}

fn last_error(what: &str) -> GeometryError {
    let e = LAST_ERROR.lock().map(|e| e.clone()).unwrap_or_default();
    GeometryError::new(if e.is_empty() { format!("Embree: {what} failed") } else { format!("Embree: {what} failed: {e}") })
}

impl EmbreeTracer {
    pub(crate) fn new(positions: &[[f32; 3]], triangles: &[[u32; 3]], mode: TraceMode) -> Result<Self, GeometryError> {
        // Embree 4 has no stream API: its batches go through 8-wide packets instead.
        #[cfg(embree4)]
        let mode = if mode == TraceMode::Stream { TraceMode::Packet8 } else { mode };
        // SAFETY: plain C API calls; buffers returned by rtcSetNewGeometryBuffer are written within
        // the sizes we asked for (Embree pads vertex buffers itself for its 16-byte loads).
        unsafe {
            let device = sys::rtcNewDevice(c"verbose=0".as_ptr());
            if device.is_null() {
                return Err(GeometryError::new("Embree: rtcNewDevice failed (unsupported CPU or out of memory)"));
            }
            sys::rtcSetDeviceErrorFunction(device, Some(on_error), std::ptr::null_mut());
            // The shlight-side tables of canonical_hit (not part of build_seconds).
            let pad = |i: u32| {
                let p = positions[i as usize];
                [p[0], p[1], p[2], 0.0]
            };
            let corners = triangles.iter().map(|t| [pad(t[0]), pad(t[1]), pad(t[2])]).collect();
            let mut t = EmbreeTracer {
                device,
                scene: std::ptr::null_mut(),
                build_seconds: 0.0,
                mode,
                corners,
                triangles: triangles.to_vec(),
                incidence: Incidence::new(positions, triangles),
            };
            // Build time: scene creation to commit (device start-up excluded, as in the C baseline).
            let start = Instant::now();
            let scene = sys::rtcNewScene(device);
            if scene.is_null() {
                return Err(last_error("rtcNewScene"));
            }
            t.scene = scene;
            sys::rtcSetSceneFlags(scene, super::EMBREE_SCENE_FLAGS);
            sys::rtcSetSceneBuildQuality(scene, super::EMBREE_BUILD_QUALITY);
            let geom = sys::rtcNewGeometry(device, sys::RTC_GEOMETRY_TYPE_TRIANGLE);
            if geom.is_null() {
                return Err(last_error("rtcNewGeometry"));
            }
            sys::rtcSetGeometryBuildQuality(geom, super::EMBREE_BUILD_QUALITY);
            let vb = sys::rtcSetNewGeometryBuffer(geom, sys::RTC_BUFFER_TYPE_VERTEX, 0, sys::RTC_FORMAT_FLOAT3, 12, positions.len())
                as *mut [f32; 3];
            let ib = sys::rtcSetNewGeometryBuffer(geom, sys::RTC_BUFFER_TYPE_INDEX, 0, sys::RTC_FORMAT_UINT3, 12, triangles.len())
                as *mut [u32; 3];
            if vb.is_null() || ib.is_null() {
                sys::rtcReleaseGeometry(geom);
                return Err(last_error("rtcSetNewGeometryBuffer"));
            }
            std::ptr::copy_nonoverlapping(positions.as_ptr(), vb, positions.len());
            std::ptr::copy_nonoverlapping(triangles.as_ptr(), ib, triangles.len());
            sys::rtcCommitGeometry(geom);
            sys::rtcAttachGeometry(scene, geom);
            sys::rtcReleaseGeometry(geom);
            sys::rtcCommitScene(scene);
            if sys::rtcGetDeviceError(device) != sys::RTC_ERROR_NONE {
                return Err(last_error("building the scene"));
            }
            t.build_seconds = start.elapsed().as_secs_f64();
            Ok(t)
        }
    }

    #[inline(always)]
    fn to_rtc(r: &Ray) -> sys::RTCRay {
        sys::RTCRay {
            org_x: r.origin[0],
            org_y: r.origin[1],
            org_z: r.origin[2],
            tnear: r.tmin,
            dir_x: r.dir[0],
            dir_y: r.dir[1],
            dir_z: r.dir[2],
            time: 0.0,
            tfar: r.tmax,
            mask: u32::MAX,
            id: 0,
            flags: 0,
        }
    }
}

impl Drop for EmbreeTracer {
    fn drop(&mut self) {
        // SAFETY: we own both handles; release order scene then device.
        unsafe {
            if !self.scene.is_null() {
                sys::rtcReleaseScene(self.scene);
            }
            sys::rtcReleaseDevice(self.device);
        }
    }
}

/// A ray Embree skips (`tnear > tfar`): stands in for an invalid ray in a stream, which never hits.
const INACTIVE: sys::RTCRay = sys::RTCRay {
    org_x: 0.0,
    org_y: 0.0,
    org_z: 0.0,
    tnear: 0.0,
    dir_x: 0.0,
    dir_y: 0.0,
    dir_z: 1.0,
    time: 0.0,
    tfar: -1.0,
    mask: u32::MAX,
    id: 0,
    flags: 0,
};

impl EmbreeTracer {
    /// Embree's hit of `ray` on `triangle` at `t`, with the barycentrics recomputed by the
    /// watertight test's formula ([`ShearedRay::barycentrics`], one function of the ray and the
    /// triangle): Embree finds the same triangle and `t` in every trace mode, but its packet
    /// kernels round `u`, `v` differently from the single-ray kernel in the last bit (≤ 1.2e-7
    /// in about 1 of 1500 bake rays), which would make a bake depend on the mode. Embree's own
    /// `u`, `v` are kept only for a ray parallel to the triangle's plane (which Embree does not
    /// report as a hit).
    ///
    ///
    /// A hit within [`NEAR_EDGE`] of an edge is settled by the rule of trace/edges.rs (the nearest
    /// triangle around the corners that the watertight test accepts), since which of
    /// the triangles there Embree reports depends on its traversal order.
    #[inline]
    fn canonical_hit(&self, ray: &Ray, triangle: u32, u: f32, v: f32, t: f32) -> Hit {
        let [a, b, c] = &self.corners[triangle as usize];
        match ShearedRay::new(ray.origin, ray.dir).barycentrics(a, b, c) {
            Some((u, v)) => {
                if u < NEAR_EDGE || v < NEAR_EDGE || 1.0 - u - v < NEAR_EDGE {
                    if let Some(h) = self.incidence.settle(ray, &self.triangles[triangle as usize], &self.corners) {
                        return h;
                    }
                }
                Hit { triangle, u, v, t }
            }
            None => Hit { triangle, u, v, t },
        }
    }

    fn occluded_single(&self, rays: &[Ray], out: &mut [bool]) {
        for (r, o) in rays.iter().zip(out.iter_mut()) {
            if !r.is_valid() {
                *o = false;
                continue;
            }
            let mut ray = Self::to_rtc(r);
            // SAFETY: the scene is committed and lives as long as self.
            unsafe { sys::occluded1(self.scene, &mut ray) };
            *o = ray.tfar == f32::NEG_INFINITY;
        }
    }

    fn closest_single(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        for (r, o) in rays.iter().zip(out.iter_mut()) {
            if !r.is_valid() {
                *o = None;
                continue;
            }
            let mut rh = sys::RTCRayHit { ray: Self::to_rtc(r), hit: sys::RTCHit::default() };
            rh.hit.geom_id = sys::RTC_INVALID_GEOMETRY_ID;
            rh.hit.inst_id = [sys::RTC_INVALID_GEOMETRY_ID];
            // SAFETY: as above.
            unsafe { sys::intersect1(self.scene, &mut rh) };
            *o = (rh.hit.geom_id != sys::RTC_INVALID_GEOMETRY_ID).then(|| self.canonical_hit(r, rh.hit.prim_id, rh.hit.u, rh.hit.v, rh.ray.tfar));
        }
    }

    /// The order in which the packets take a batch's rays: grouped by a 12-bit Morton key of
    /// their directions ([`coarse_direction_key`]), so that each packet holds rays of nearby
    /// directions (a PRT bake's batch is a stratified grid or a Sobol net in (radius, angle)
    /// order, whose consecutive rays span a quarter turn of azimuth or the whole hemisphere).
    /// A counting sort on the key's top `log2(len)` bits (at least 4: about one ray per bucket),
    /// rays of one bucket in index order. A full sort of 32-bit keys gave Embree the same work
    /// (perf samples within 2 %) at 2.5 times the ordering cost. Batches of at most N rays keep
    /// their order. Only the speed depends on the order: every ray's answer is a function of the
    /// ray alone.
    fn packet_order<const N: usize>(rays: &[Ray], buf: &mut PacketOrder) {
        let n = rays.len();
        let order = &mut buf.order;
        order.clear();
        if n <= N {
            order.extend(0..n as u32);
            return;
        }
        let bits = n.next_power_of_two().trailing_zeros().clamp(4, ORDER_MAX_BITS);
        let shift = ORDER_MAX_BITS - bits;
        let buckets = 1usize << bits;
        let start = &mut buf.start;
        start.clear();
        start.resize(buckets + 1, 0);
        buf.keys.clear();
        buf.keys.extend(rays.iter().map(|r| (coarse_direction_key(r.dir) >> shift) as u16));
        for &k in &buf.keys {
            start[k as usize + 1] += 1;
        }
        for b in 0..buckets {
            start[b + 1] += start[b];
        }
        order.resize(n, 0);
        for (i, &k) in buf.keys.iter().enumerate() {
            let at = &mut start[k as usize];
            order[*at as usize] = i as u32;
            *at += 1;
        }
    }

    /// Fill the packet with the rays `idx` (at most N); invalid rays stay inactive lanes
    /// (`valid` 0). Returns whether any lane is active.
    #[inline(always)]
    fn fill_packet<const N: usize>(rays: &[Ray], idx: &[u32], p: &mut sys::RTCRayPacket<N>, valid: &mut [i32; N]) -> bool {
        let mut any = false;
        for (lane, &i) in idx.iter().enumerate() {
            let r = &rays[i as usize];
            if !r.is_valid() {
                continue;
            }
            valid[lane] = -1;
            any = true;
            p.org_x[lane] = r.origin[0];
            p.org_y[lane] = r.origin[1];
            p.org_z[lane] = r.origin[2];
            p.tnear[lane] = r.tmin;
            p.dir_x[lane] = r.dir[0];
            p.dir_y[lane] = r.dir[1];
            p.dir_z[lane] = r.dir[2];
            p.tfar[lane] = r.tmax;
        }
        any
    }

    /// Packets of N rays, in [`EmbreeTracer::packet_order`].
    fn occluded_packets<const N: usize>(&self, rays: &[Ray], out: &mut [bool]) {
        PACKET_ORDER.with_borrow_mut(|buf| {
            Self::packet_order::<N>(rays, buf);
            for idx in buf.order.chunks(N) {
                let mut p = sys::RTCRayPacket::<N>::zeroed();
                let mut valid = [0i32; N];
                if Self::fill_packet(rays, idx, &mut p, &mut valid) {
                    // SAFETY: the scene is committed and lives as long as self; N is 4, 8 or 16.
                    unsafe { sys::occluded_packet(&valid, self.scene, &mut p) };
                }
                for (lane, &i) in idx.iter().enumerate() {
                    out[i as usize] = valid[lane] != 0 && p.tfar[lane] == f32::NEG_INFINITY;
                }
            }
        });
    }

    fn closest_packets<const N: usize>(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        PACKET_ORDER.with_borrow_mut(|buf| {
            Self::packet_order::<N>(rays, buf);
            for idx in buf.order.chunks(N) {
                let mut rh = sys::RTCRayHitPacket::<N> { ray: sys::RTCRayPacket::zeroed(), hit: sys::RTCHitPacket::invalid() };
                let mut valid = [0i32; N];
                if Self::fill_packet(rays, idx, &mut rh.ray, &mut valid) {
                    // SAFETY: as above.
                    unsafe { sys::intersect_packet(&valid, self.scene, &mut rh) };
                }
                for (lane, &i) in idx.iter().enumerate() {
                    let hit = valid[lane] != 0 && rh.hit.geom_id[lane] != sys::RTC_INVALID_GEOMETRY_ID;
                    out[i as usize] =
                        hit.then(|| self.canonical_hit(&rays[i as usize], rh.hit.prim_id[lane], rh.hit.u[lane], rh.hit.v[lane], rh.ray.tfar[lane]));
                }
            }
        });
    }

    #[cfg(not(embree4))]
    fn occluded_stream(&self, rays: &[Ray], out: &mut [bool]) {
        STREAM_RAYS.with_borrow_mut(|buf| {
            buf.clear();
            buf.extend(rays.iter().map(|r| if r.is_valid() { Self::to_rtc(r) } else { INACTIVE }));
            // SAFETY: the scene is committed and lives as long as self.
            unsafe { sys::occluded_stream(self.scene, buf) };
            for (o, r) in out.iter_mut().zip(buf.iter()) {
                *o = r.tfar == f32::NEG_INFINITY;
            }
        });
    }

    #[cfg(not(embree4))]
    fn closest_stream(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        STREAM_HITS.with_borrow_mut(|buf| {
            buf.clear();
            buf.extend(rays.iter().map(|r| {
                let mut rh = sys::RTCRayHit { ray: if r.is_valid() { Self::to_rtc(r) } else { INACTIVE }, hit: sys::RTCHit::default() };
                rh.hit.geom_id = sys::RTC_INVALID_GEOMETRY_ID;
                rh.hit.inst_id = [sys::RTC_INVALID_GEOMETRY_ID];
                rh
            }));
            // SAFETY: as above; every hit is initialised as for rtcIntersect1.
            unsafe { sys::intersect_stream(self.scene, buf) };
            for ((o, rh), r) in out.iter_mut().zip(buf.iter()).zip(rays) {
                *o = (rh.hit.geom_id != sys::RTC_INVALID_GEOMETRY_ID).then(|| self.canonical_hit(r, rh.hit.prim_id, rh.hit.u, rh.hit.v, rh.ray.tfar));
            }
        });
    }
}

/// Key bits of the packet order's counting sort at most (4096 buckets).
const ORDER_MAX_BITS: u32 = 12;

/// A 12-bit sort key of a direction: the Morton interleave of its octahedral map's two
/// coordinates, 6 bits each (nearby directions get nearby keys, except across the map's seams).
/// Non-finite or zero directions get some key (they are invalid rays and never hit anyway).
#[inline(always)]
fn coarse_direction_key(d: [f32; 3]) -> u32 {
    let inv = 1.0 / (d[0].abs() + d[1].abs() + d[2].abs());
    let (mut x, mut y) = (d[0] * inv, d[1] * inv);
    if d[2] < 0.0 {
        let (ax, ay) = (x.abs(), y.abs());
        x = (1.0 - ay).copysign(x);
        y = (1.0 - ax).copysign(y);
    }
    // [−1, 1] → 0..=63 (NaN → 0 by the saturating cast).
    let q = |c: f32| (((c * 0.5 + 0.5) * 64.0) as u32).min(63);
    let spread = |v: u32| {
        let mut v = v;
        v = (v | (v << 4)) & 0x0f0f;
        v = (v | (v << 2)) & 0x3333;
        (v | (v << 1)) & 0x5555
    };
    spread(q(x)) | (spread(q(y)) << 1)
}

/// The packet order of one batch ([`EmbreeTracer::packet_order`]) and its scratch.
struct PacketOrder {
    /// Per ray, its bucket (the top bits of its direction key).
    keys: Vec<u16>,
    /// Per bucket, the next free position in `order`.
    start: Vec<u32>,
    /// Ray indices in packet order.
    order: Vec<u32>,
}

thread_local! {
    /// Per-thread buffers of the packet queries' order.
    static PACKET_ORDER: std::cell::RefCell<PacketOrder> = const { std::cell::RefCell::new(PacketOrder { keys: Vec::new(), start: Vec::new(), order: Vec::new() }) };
}

#[cfg(not(embree4))]
thread_local! {
    /// Per-thread staging buffers of the stream queries (reused across calls).
    static STREAM_RAYS: std::cell::RefCell<Vec<sys::RTCRay>> = const { std::cell::RefCell::new(Vec::new()) };
    static STREAM_HITS: std::cell::RefCell<Vec<sys::RTCRayHit>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl RayTracer for EmbreeTracer {
    fn name(&self) -> &'static str {
        "embree"
    }

    fn build_seconds(&self) -> f64 {
        self.build_seconds
    }

    fn trace_mode(&self) -> TraceMode {
        self.mode
    }

    fn occluded(&self, rays: &[Ray], out: &mut [bool]) {
        assert_eq!(rays.len(), out.len(), "occluded: one output per ray");
        self.occluded_single(rays, out)
    }

    fn closest_hit(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        assert_eq!(rays.len(), out.len(), "closest_hit: one output per ray");
        self.closest_single(rays, out)
    }

    fn occluded_coherent(&self, rays: &[Ray], out: &mut [bool]) {
        assert_eq!(rays.len(), out.len(), "occluded: one output per ray");
        self.occluded_in_mode(rays, out)
    }

    fn closest_hit_coherent(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        assert_eq!(rays.len(), out.len(), "closest_hit: one output per ray");
        self.closest_in_mode(rays, out)
    }
}

impl EmbreeTracer {
    /// A coherent batch in the tracer's mode.
    fn occluded_in_mode(&self, rays: &[Ray], out: &mut [bool]) {
        match self.mode {
            TraceMode::Single => self.occluded_single(rays, out),
            TraceMode::Packet4 => self.occluded_packets::<4>(rays, out),
            TraceMode::Packet8 => self.occluded_packets::<8>(rays, out),
            TraceMode::Packet16 => self.occluded_packets::<16>(rays, out),
            #[cfg(not(embree4))]
            TraceMode::Stream => self.occluded_stream(rays, out),
            #[cfg(embree4)]
            TraceMode::Stream => self.occluded_packets::<8>(rays, out),
        }
    }

    fn closest_in_mode(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        match self.mode {
            TraceMode::Single => self.closest_single(rays, out),
            TraceMode::Packet4 => self.closest_packets::<4>(rays, out),
            TraceMode::Packet8 => self.closest_packets::<8>(rays, out),
            TraceMode::Packet16 => self.closest_packets::<16>(rays, out),
            #[cfg(not(embree4))]
            TraceMode::Stream => self.closest_stream(rays, out),
            #[cfg(embree4)]
            TraceMode::Stream => self.closest_packets::<8>(rays, out),
        }
    }
}
