// shlight sample: shading with an SH reflection map (`.shrm`, `shlight shrm build`), WGSL
// (WebGPU). Validated by the test suite (crates/export/tests/sample_shaders.rs, naga); the same
// look-up as shlight_glossy::Shrm::shade and as shrm.frag beside it (docs/formats.md).
//
// Texture packing this shader assumes (shlight writes no .shrm texture; a loader uploads the
// .shrm's f32 block reordered): a texture_2d_array of (P_B+1)^2 layers, `cols` x `rows` texels.
// Layer i = p(p+1)+q holds coefficient B_pq; texel (x = k, y = j) holds it at the grid node
// alpha_j = pi j/(rows-1), beta_k = 2 pi k/cols: the .shrm value at
// data[((j * cols + k) * (P_B+1)^2 + i) * channels + c] in .rgb (grey repeated into r, g, b). Row
// y = 0 is j = 0 (alpha = 0, the +z pole). Format rgba16float (filterable) or rgba32float with the
// float32-filterable feature; the sampler: linear min/mag filter, address mode u repeat (beta is
// periodic), v clamp-to-edge, no mipmaps. view_lmax <= 15 keeps the layers within 256.
//
// Bindings: group 0: 0 the texture, 1 the sampler, 2 the uniforms (header values and camera).
// A version-2 map (GGX or Beckmann, header key "view_fresnel_f0") holds the series of rho/F(N.V):
// view_fresnel = 1 and view_fresnel_f0 = the header's F0 (a grey map repeats F0[0]) multiply the sum
// by Schlick's F(N.V) = F0 + (1 - F0)(1 - N.V)^5 exactly; 0 for every other map.

struct ShrmUniforms {
    camera_position: vec3<f32>,
    exposure: f32,
    rows: i32,
    cols: i32,
    view_lmax: i32,
    // 0 "normal", 1 "reflection", 2 "reflection-normal" (the header's "frame")
    frame: i32,
    view_fresnel_f0: vec3<f32>,
    // 1 where the header has "view_fresnel_f0", else 0
    view_fresnel: i32,
    model_view_projection: mat4x4<f32>,
}

@group(0) @binding(0) var shrm_texture: texture_2d_array<f32>;
@group(0) @binding(1) var shrm_sampler: sampler;
@group(0) @binding(2) var<uniform> shrm: ShrmUniforms;

const SHRM_PI: f32 = 3.14159265358979;
const SHRM_MAX_VIEW_LMAX: i32 = 15;

fn shrm_fetch(uv: vec2<f32>, i: i32) -> vec3<f32> {
    return textureSampleLevel(shrm_texture, shrm_sampler, uv, i, 0.0).rgb;
}

// Exit radiance toward the eye v (unit, from the surface) at unit normal n, clamped at 0.
fn shrm_shade(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    var d = n;
    if (shrm.frame != 0) {
        d = normalize(2.0 * dot(n, v) * n - v);
    }
    let u = select(v, n, shrm.frame == 2);
    let sa = length(d.xy);
    var cb = 1.0;
    var sb = 0.0; // beta = 0 at the poles
    if (sa > 0.0) {
        cb = d.x / sa;
        sb = d.y / sa;
    }
    let ca = d.z;
    let alpha = atan2(sa, ca);
    var beta = atan2(sb, cb);
    if (beta < 0.0) {
        beta += 2.0 * SHRM_PI;
    }
    let xp = vec3<f32>(ca * cb, ca * sb, -sa);
    let yp = vec3<f32>(-sb, cb, 0.0);
    let w = vec3<f32>(dot(u, xp), dot(u, yp), dot(u, d));
    let rows = f32(shrm.rows);
    let cols = f32(shrm.cols);
    let uv = vec2<f32>((beta / (2.0 * SHRM_PI) * cols + 0.5) / cols, (alpha / SHRM_PI * (rows - 1.0) + 0.5) / rows);
    // sum_i B_i y_i(w) by the normalized Legendre recurrence (see shrm.frag).
    var sum = vec3<f32>(0.0);
    var qmm = 0.28209479177387814;
    var cm = 1.0;
    var sm = 0.0;
    for (var m: i32 = 0; m <= min(shrm.view_lmax, SHRM_MAX_VIEW_LMAX); m++) {
        if (m > 0) {
            qmm *= sqrt(f32(2 * m + 1) / f32(2 * m));
            let c = w.x * cm - w.y * sm;
            sm = w.x * sm + w.y * cm;
            cm = c;
        }
        var q1 = 0.0;
        var q2 = 0.0;
        for (var l: i32 = m; l <= min(shrm.view_lmax, SHRM_MAX_VIEW_LMAX); l++) {
            var q = qmm;
            if (l > m) {
                let fl = f32(l);
                let fm = f32(m);
                let a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
                var b = 0.0;
                if (l > m + 1) {
                    b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) * (2.0 * fl + 1.0) / ((2.0 * fl - 3.0) * (fl * fl - fm * fm)));
                }
                q = a * w.z * q1 - b * q2;
            }
            let i0 = l * (l + 1);
            if (m == 0) {
                sum += q * shrm_fetch(uv, i0);
            } else {
                sum += 1.4142135623730951 * q * (cm * shrm_fetch(uv, i0 + m) + sm * shrm_fetch(uv, i0 - m));
            }
            q2 = q1;
            q1 = q;
        }
    }
    if (shrm.view_fresnel != 0) {
        let nv = clamp(dot(n, v), 0.0, 1.0);
        sum = sum * (shrm.view_fresnel_f0 + (vec3<f32>(1.0) - shrm.view_fresnel_f0) * pow(1.0 - nv, 5.0));
    }
    return max(sum, vec3<f32>(0.0));
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_normal: vec3<f32>,
    @location(1) world_position: vec3<f32>,
}

// A pass-through vertex stage (world-space positions and normals in, as a GLB gives them for an
// untransformed mesh).
@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOut {
    var o: VertexOut;
    o.clip = shrm.model_view_projection * vec4<f32>(position, 1.0);
    o.world_normal = normal;
    o.world_position = position;
    return o;
}

@fragment
fn fs_main(i: VertexOut) -> @location(0) vec4<f32> {
    let n = normalize(i.world_normal);
    let v = normalize(shrm.camera_position - i.world_position);
    return vec4<f32>(shrm_shade(n, v) * shrm.exposure, 1.0);
}
