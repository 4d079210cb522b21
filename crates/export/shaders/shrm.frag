#version 300 es
// shlight sample: shading with an SH reflection map (`.shrm`, `shlight shrm build`), GLSL ES 3.00
// (WebGL 2). Compiled by the test suite (crates/export/tests/sample_shaders.rs, glslangValidator);
// the same look-up as shlight_glossy::Shrm::shade (docs/formats.md, "SH reflection maps").
//
// Texture packing this shader assumes (shlight writes no .shrm texture; a loader uploads the
// .shrm's f32 block as is, reordered): a 2D array texture of (P_B+1)^2 layers, `cols` x `rows`
// texels each. Layer i = p(p+1)+q holds coefficient B_pq; texel (x = k, y = j) holds it at the grid
// node alpha_j = pi j/(rows-1), beta_k = 2 pi k/cols, i.e. the .shrm value at
// data[((j * cols + k) * (P_B+1)^2 + i) * channels + c] in .rgb (a grey map repeated into r, g, b).
// Texel row y = 0 is j = 0 (alpha = 0, the +z pole): upload with no vertical flip.
// Format RGBA16F (filterable in WebGL 2), or RGBA32F with OES_texture_float_linear; LINEAR min and
// mag filter, no mipmaps, wrap S = REPEAT (beta is periodic), wrap T = CLAMP_TO_EDGE. Hardware
// bilinear filtering at the coordinates below is the .shrm's bilinear interpolation on (alpha,
// beta). Layers: view_lmax <= 15 (256 layers, the WebGL 2 minimum of MAX_ARRAY_TEXTURE_LAYERS).
//
// Uniforms from the .shrm header: rows, cols, view_lmax, frame, and for a version-2 map (GGX or
// Beckmann, header key "view_fresnel_f0") the Fresnel view factor: such a map holds the series of
// rho/F(N.V), and the sum is multiplied by Schlick's F(N.V) = F0 + (1 - F0)(1 - N.V)^5 exactly
// (u_shrm_view_fresnel = 1, u_shrm_view_fresnel_f0 = the header's F0; a grey map repeats F0[0]).
// Inputs: world-space normal and
// position (shlight's world frame: right-handed, +y up; the SH frame's polar axis is z).
precision highp float;
precision highp int;
precision highp sampler2DArray;

const int SHRM_FRAME_NORMAL = 0;            // header "frame": "normal"
const int SHRM_FRAME_REFLECTION = 1;        // "reflection"
const int SHRM_FRAME_REFLECTION_NORMAL = 2; // "reflection-normal"
const int SHRM_MAX_VIEW_LMAX = 15;
const float SHRM_PI = 3.14159265358979;

uniform sampler2DArray u_shrm;
uniform int u_shrm_rows;
uniform int u_shrm_cols;
uniform int u_shrm_view_lmax;
uniform int u_shrm_frame;
uniform int u_shrm_view_fresnel;            // 1 where the header has "view_fresnel_f0", else 0
uniform vec3 u_shrm_view_fresnel_f0;
uniform vec3 u_camera_position;
uniform float u_exposure;

in vec3 v_world_normal;
in vec3 v_world_position;
out vec4 frag_color;

vec3 shrm_fetch(vec2 uv, int i) {
    return texture(u_shrm, vec3(uv, float(i))).rgb;
}

// Exit radiance toward the eye v (unit, from the surface) at unit normal n, clamped at 0.
vec3 shrm_shade(vec3 n, vec3 v) {
    // The map axis d (N, or the reflection R = 2(N.V)N - V) and the vector U whose coordinates in
    // d's frame Rz(beta)Ry(alpha) are the look-up's view: V, or N for frame reflection-normal.
    vec3 d = n;
    if (u_shrm_frame != SHRM_FRAME_NORMAL) {
        d = normalize(2.0 * dot(n, v) * n - v);
    }
    vec3 u = u_shrm_frame == SHRM_FRAME_REFLECTION_NORMAL ? n : v;
    float sa = length(d.xy);
    float cb = 1.0;
    float sb = 0.0; // beta = 0 at the poles
    if (sa > 0.0) {
        cb = d.x / sa;
        sb = d.y / sa;
    }
    float ca = d.z;
    float alpha = atan(sa, ca);
    float beta = atan(sb, cb);
    if (beta < 0.0) {
        beta += 2.0 * SHRM_PI;
    }
    vec3 xp = vec3(ca * cb, ca * sb, -sa);
    vec3 yp = vec3(-sb, cb, 0.0);
    vec3 w = vec3(dot(u, xp), dot(u, yp), dot(u, d));
    // Grid node (j, k) sits at the centre of texel (k, j).
    float rows = float(u_shrm_rows);
    float cols = float(u_shrm_cols);
    vec2 uv = vec2((beta / (2.0 * SHRM_PI) * cols + 0.5) / cols, (alpha / SHRM_PI * (rows - 1.0) + 0.5) / rows);
    // sum_i B_i y_i(w), real SH without the Condon-Shortley phase: y_l^0 = Q_l0(z),
    // y_l^{+-m} = sqrt2 Q_lm(z) (C_m | S_m) with C_m + i S_m = (x + i y)^m and the normalized
    // Q_mm = Q_{m-1,m-1} sqrt((2m+1)/(2m)), Q_00 = 1/(2 sqrt(pi)),
    // Q_lm = a z Q_{l-1,m} - b Q_{l-2,m}, a = sqrt((4l^2-1)/(l^2-m^2)),
    // b = sqrt(((l-1)^2-m^2)(2l+1)/((2l-3)(l^2-m^2))).
    vec3 sum = vec3(0.0);
    float qmm = 0.28209479177387814;
    float cm = 1.0;
    float sm = 0.0;
    for (int m = 0; m <= SHRM_MAX_VIEW_LMAX; m++) {
        if (m > u_shrm_view_lmax) {
            break;
        }
        if (m > 0) {
            qmm *= sqrt(float(2 * m + 1) / float(2 * m));
            float c = w.x * cm - w.y * sm;
            sm = w.x * sm + w.y * cm;
            cm = c;
        }
        float q1 = 0.0;
        float q2 = 0.0;
        for (int l = m; l <= SHRM_MAX_VIEW_LMAX; l++) {
            if (l > u_shrm_view_lmax) {
                break;
            }
            float q = qmm;
            if (l > m) {
                float fl = float(l);
                float fm = float(m);
                float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
                float b = 0.0;
                if (l > m + 1) {
                    b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) * (2.0 * fl + 1.0) / ((2.0 * fl - 3.0) * (fl * fl - fm * fm)));
                }
                q = a * w.z * q1 - b * q2;
            }
            int i0 = l * (l + 1);
            if (m == 0) {
                sum += q * shrm_fetch(uv, i0);
            } else {
                sum += 1.4142135623730951 * q * (cm * shrm_fetch(uv, i0 + m) + sm * shrm_fetch(uv, i0 - m));
            }
            q2 = q1;
            q1 = q;
        }
    }
    if (u_shrm_view_fresnel != 0) {
        float nv = clamp(dot(n, v), 0.0, 1.0);
        sum *= u_shrm_view_fresnel_f0 + (1.0 - u_shrm_view_fresnel_f0) * pow(1.0 - nv, 5.0);
    }
    return max(sum, vec3(0.0));
}

void main() {
    vec3 n = normalize(v_world_normal);
    vec3 v = normalize(u_camera_position - v_world_position);
    frag_color = vec4(shrm_shade(n, v) * u_exposure, 1.0);
}
