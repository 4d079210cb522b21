#version 300 es
// shlight sample: diffuse PRT relighting from the transfer GLB (`shlight prt export B.prt --mesh M
// -o B.glb`, or `shlight prt bake --glb`), GLSL ES 3.00 (WebGL 2) vertex shader. Compiled by the
// test suite (crates/export/tests/sample_shaders.rs, glslangValidator, for both channel counts).
//
// The GLB's attributes (docs/formats.md, "Transfer glTF"): POSITION, NORMAL and _SH_T0 ... as
// FLOAT VEC4, K = ceil((lmax+1)^2 / 4) of them per transfer channel: _SH_T<c*K + j> holds channel c,
// coefficients 4j .. 4j+3 (i = l(l+1)+m), zero-padded; extras.shlight_prt gives lmax, channels and
// vec4_per_channel (= K). This sample is for lmax 2 (K = 3): an RGB transfer has 9 attributes
// (_SH_T0 .. _SH_T8), a grey one 3; set SHLIGHT_PRT_CHANNELS to the GLB's channels. (three.js's
// GLTFLoader lower-cases custom attribute names: _sh_t0 ...; bind by whatever name your loader uses.)
//
// The light: radiance SH coefficients in shlight's frame (a coefficient file, lmax >= 2; higher
// bands add nothing to a band-limited transfer), RGB, zero-padded and packed like the transfer:
// u_light[c*K + j] = (L_c[4j], L_c[4j+1], L_c[4j+2], L_c[4j+3]). The vertex's exit radiance is
// B_c = sum_j dot(T_<j of c>, u_light[c*K + j]), what `shlight prt relight` computes (a grey
// transfer uses its one channel under each light channel). To turn the light, rotate its
// coefficients on the CPU (shlight rotate / shlight.rotate) and upload them again.
precision highp float;

#ifndef SHLIGHT_PRT_CHANNELS
#define SHLIGHT_PRT_CHANNELS 3
#endif
#define SHLIGHT_PRT_K 3

in vec3 POSITION;
in vec3 NORMAL;
in vec4 _SH_T0;
in vec4 _SH_T1;
in vec4 _SH_T2;
#if SHLIGHT_PRT_CHANNELS == 3
in vec4 _SH_T3;
in vec4 _SH_T4;
in vec4 _SH_T5;
in vec4 _SH_T6;
in vec4 _SH_T7;
in vec4 _SH_T8;
#endif

uniform mat4 u_model_view_projection;
uniform vec4 u_light[3 * SHLIGHT_PRT_K];
uniform float u_exposure;

out vec3 v_radiance;

float prt_channel(vec4 t0, vec4 t1, vec4 t2, int c) {
    return dot(t0, u_light[c * SHLIGHT_PRT_K]) + dot(t1, u_light[c * SHLIGHT_PRT_K + 1]) + dot(t2, u_light[c * SHLIGHT_PRT_K + 2]);
}

void main() {
#if SHLIGHT_PRT_CHANNELS == 3
    vec3 b = vec3(prt_channel(_SH_T0, _SH_T1, _SH_T2, 0), prt_channel(_SH_T3, _SH_T4, _SH_T5, 1), prt_channel(_SH_T6, _SH_T7, _SH_T8, 2));
#else
    vec3 b = vec3(prt_channel(_SH_T0, _SH_T1, _SH_T2, 0), prt_channel(_SH_T0, _SH_T1, _SH_T2, 1), prt_channel(_SH_T0, _SH_T1, _SH_T2, 2));
#endif
    v_radiance = max(b, vec3(0.0)) * u_exposure;
    gl_Position = u_model_view_projection * vec4(POSITION, 1.0);
}
