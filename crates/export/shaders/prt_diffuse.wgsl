// shlight sample: diffuse PRT relighting from the transfer GLB (`shlight prt export B.prt --mesh M
// -o B.glb`), WGSL (WebGPU). Validated by the test suite (crates/export/tests/sample_shaders.rs,
// naga). Attribute layout and light packing as in prt_diffuse.vert beside it (docs/formats.md,
// "Transfer glTF"): lmax 2, K = 3 vec4 per channel; _SH_T<c*K + j> holds transfer channel c,
// coefficients 4j .. 4j+3. Vertex buffers at the locations below: 0 POSITION, 1 NORMAL, then
// _SH_T0 ... at 2, 3, ... (vs_rgb: an RGB transfer, 9 attributes; vs_grey: a grey one, 3).
// light[c*K + j] = L_c[4j .. 4j+3], the light's radiance SH (shlight's frame), zero-padded.

struct PrtUniforms {
    model_view_projection: mat4x4<f32>,
    light: array<vec4<f32>, 9>,
    exposure: f32,
}

@group(0) @binding(0) var<uniform> prt: PrtUniforms;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) radiance: vec3<f32>,
}

// B_c = sum_j dot(T_j, light[c*K + j]) for the three vec4 of one transfer channel.
fn prt_channel(t0: vec4<f32>, t1: vec4<f32>, t2: vec4<f32>, c: u32) -> f32 {
    return dot(t0, prt.light[3u * c]) + dot(t1, prt.light[3u * c + 1u]) + dot(t2, prt.light[3u * c + 2u]);
}

fn finish(position: vec3<f32>, b: vec3<f32>) -> VertexOut {
    var o: VertexOut;
    o.clip = prt.model_view_projection * vec4<f32>(position, 1.0);
    o.radiance = max(b, vec3<f32>(0.0)) * prt.exposure;
    return o;
}

@vertex
fn vs_rgb(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) t0: vec4<f32>, @location(3) t1: vec4<f32>, @location(4) t2: vec4<f32>,
    @location(5) t3: vec4<f32>, @location(6) t4: vec4<f32>, @location(7) t5: vec4<f32>,
    @location(8) t6: vec4<f32>, @location(9) t7: vec4<f32>, @location(10) t8: vec4<f32>,
) -> VertexOut {
    let b = vec3<f32>(prt_channel(t0, t1, t2, 0u), prt_channel(t3, t4, t5, 1u), prt_channel(t6, t7, t8, 2u));
    return finish(position, b);
}

@vertex
fn vs_grey(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) t0: vec4<f32>, @location(3) t1: vec4<f32>, @location(4) t2: vec4<f32>,
) -> VertexOut {
    let b = vec3<f32>(prt_channel(t0, t1, t2, 0u), prt_channel(t0, t1, t2, 1u), prt_channel(t0, t1, t2, 2u));
    return finish(position, b);
}

@fragment
fn fs_main(i: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(i.radiance, 1.0);
}
