//! The glossy ground truth (issue 14, part 2): the path tracer with `shlight-glossy` BRDFs at the
//! primary hits, checked against independent quadratures (white furnace), and used to check the
//! SH reflection maps (unshadowed: visibility off) and glossy PRT (shadowed, interreflected).
//!
//! Tolerances come from measured noise: every path-traced comparison also traces a second seed,
//! and the mean relative error between the two seeds divided by √2 is the noise of one image
//! against its expectation (printed with every measurement; run with `--nocapture` to see them).
use shlight_geometry::{shapes, Backend, LoadOptions, Mesh};
use shlight_glossy::brdf::{beckmann_d, beckmann_g1, ggx_d, ggx_g1};
use shlight_glossy::Brdf;
use shlight_maps::Image;
use shlight_render::compare::{compare, Mask};
use shlight_render::environment::Environment;
use shlight_render::job::{shrm_from_choice, shrm_orders};
use shlight_render::mesh::{trace_primary, HitBuffer, Scene, VertexAlbedo};
use shlight_render::pathtrace::glossy_sampling::reflect;
use shlight_render::pathtrace::{path_trace_glossy, GlossyMaterial, PathOptions, Sampling, Visibility};
use shlight_render::perspective::PerspectiveCamera;
use shlight_render::prt::render_glossy;
use shlight_sh::ShCoeffs;
use shlight_transfer::progress::Silent;
use shlight_transfer::bake::Sampler;
use shlight_transfer::{bake, Albedo, BakeOptions, Mode};
use std::f64::consts::PI;
use std::path::PathBuf;

fn data(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../data").join(rel)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// Constant radiance `v` as SH (lmax 0, RGB).
fn uniform(v: f64) -> Environment {
    let mut c = ShCoeffs::zeros(0, 3).unwrap();
    c.coeff_mut(0).copy_from_slice(&[v * 2.0 * PI.sqrt(); 3]);
    Environment::Sh(c)
}

fn grace() -> Environment {
    let map = shlight_maps::load::load_map(&data("probes/probulator_grace_latlong.hdr"), None).unwrap();
    Environment::Map { map, rotation: None }
}

/// The Grace probe turned by 90° about +x (its bright dome, at +y, moved to +z, toward the
/// default camera), so the side of the mesh the camera sees is the lit one.
fn grace_facing() -> Environment {
    let map = shlight_maps::load::load_map(&data("probes/probulator_grace_latlong.hdr"), None).unwrap();
    Environment::Map { map, rotation: Some([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]) }
}

fn sphere() -> Scene {
    Scene::new(shapes::icosphere([0.0; 3], 1.0, 4), Backend::Obvhs).unwrap()
}

fn bunny(name: &str) -> Scene {
    Scene::new(Mesh::load(&data(&format!("meshes/{name}")), &LoadOptions { weld: false }).unwrap(), Backend::Obvhs).unwrap()
}

/// A torus (major radius 1, minor 0.45) about an axis tilted 35° from +z toward +y, so the
/// default camera (from +z) sees into its hole: smooth, finely tessellated (96 × 48 quads), and
/// shadowing itself on the inner side.
fn torus(nu: usize, nv: usize) -> Scene {
    let (ca, sa) = (35f64.to_radians().cos(), 35f64.to_radians().sin());
    let mut p = Vec::new();
    for i in 0..nu {
        let a = 2.0 * PI * i as f64 / nu as f64;
        for j in 0..nv {
            let b = 2.0 * PI * j as f64 / nv as f64;
            let r = 1.0 + 0.45 * b.cos();
            let (x, y, z) = (r * a.cos(), r * a.sin(), 0.45 * b.sin());
            // Turn about +x by −35°: the axis +z goes to (0, sin 35°, cos 35°).
            p.push([x as f32, (y * ca + z * sa) as f32, (-y * sa + z * ca) as f32]);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + (j % nv)) as u32;
    let mut t = Vec::new();
    for i in 0..nu {
        for j in 0..nv {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Scene::new(Mesh::from_triangles(p, t).unwrap(), Backend::Obvhs).unwrap()
}

fn primary(s: &Scene, w: usize, h: usize) -> HitBuffer {
    trace_primary(s, &PerspectiveCamera::framing(&s.mesh.bounds(), w, h).unwrap())
}

/// The mesh's interior pixels: front hits whose four neighbours are front hits too (the
/// silhouette's grazing pixels left out), as a coverage mask.
fn interior(hb: &HitBuffer) -> Mask {
    let (w, h) = (hb.width, hb.height);
    let front = |x: i64, y: i64| x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h && hb.hits[y as usize * w + x as usize].is_some_and(|p| p.front);
    let mut m = Image::new(w, h).unwrap();
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            if front(x, y) && front(x - 1, y) && front(x + 1, y) && front(x, y - 1) && front(x, y + 1) {
                m.set(x as usize, y as usize, [1.0; 3]);
            }
        }
    }
    Mask::Coverage(m)
}

#[allow(clippy::too_many_arguments)]
fn trace(s: &Scene, hb: &HitBuffer, env: &Environment, albedo: f32, m: &GlossyMaterial, vis: Visibility, spp: usize, bounces: usize, seed: u64) -> Image {
    let o = PathOptions { spp, bounces, seed, sampling: Sampling::Mis };
    path_trace_glossy(s, hb, env, &VertexAlbedo::Constant([albedo; 3]), m, vis, &o, &|_, _| {}, &|| false).unwrap().0
}

/// (mean relative error of `a` against `reference`, the reference's own noise): the noise is
/// the mean relative error between two seeds of the reference over √2.
fn error_and_noise(a: &Image, reference: &Image, reference2: &Image, mask: &Mask) -> (f64, f64) {
    let e = compare(a, reference, mask).unwrap().0.mean_rel;
    let n = compare(reference2, reference, mask).unwrap().0.mean_rel / 2f64.sqrt();
    (e, n)
}

// ---------------------------------------------------------------------------------------------
// White furnace.

/// `∫ ρ̂(n, v, ω) dω` by a midpoint product rule over the hemisphere about `axis` (`nt` polar ×
/// `np` azimuthal cells), `g` the integrand in direction `ω`.
fn hemisphere_rule(axis: [f64; 3], nt: usize, np: usize, theta_max: f64, g: impl Fn([f64; 3]) -> f64) -> f64 {
    let t = if axis[2].abs() < 0.9 { unit([axis[1], -axis[0], 0.0]) } else { unit([0.0, axis[2], -axis[1]]) };
    let b = [axis[1] * t[2] - axis[2] * t[1], axis[2] * t[0] - axis[0] * t[2], axis[0] * t[1] - axis[1] * t[0]];
    let (dt, dp) = (theta_max / nt as f64, 2.0 * PI / np as f64);
    let mut s = 0.0;
    for i in 0..nt {
        let th = (i as f64 + 0.5) * dt;
        let (st, ct) = th.sin_cos();
        for j in 0..np {
            let ph = (j as f64 + 0.5) * dp;
            let w = [0, 1, 2].map(|k| st * ph.cos() * t[k] + st * ph.sin() * b[k] + ct * axis[k]);
            s += g(w) * st * dt * dp;
        }
    }
    s
}

/// The directional albedo `∫ ρ̂ dω_i` at `(n, v)` in half-vector coordinates: `ω_i = 2(v·h)h − v`,
/// `dω_i = 4 (v·h) dω_h` (a different parametrization from the tracer's sampling of ω_i).
fn albedo_half(brdf: &Brdf, n: [f64; 3], v: [f64; 3], nt: usize, np: usize) -> f64 {
    hemisphere_rule(n, nt, np, PI / 2.0, |h| {
        let vh = dot(v, h);
        if vh <= 0.0 {
            return 0.0;
        }
        brdf.kernel(n, v, reflect(v, h))[1] * 4.0 * vh
    })
}

/// The same directly in ω_i over the hemisphere about the reflected view (Phong's lobe axis).
fn albedo_about_r(brdf: &Brdf, n: [f64; 3], v: [f64; 3], nt: usize, np: usize) -> f64 {
    hemisphere_rule(unit(reflect(v, n)), nt, np, PI / 2.0, |w| brdf.kernel(n, v, w)[1])
}

/// The view at polar cosine `mu` in the xz plane, normal +z.
fn view(mu: f64) -> [f64; 3] {
    [(1.0 - mu * mu).sqrt(), 0.0, mu]
}

#[test]
fn quadratures_of_the_albedo_agree_and_masking_loses_energy_exactly_as_smith_says() {
    let n = [0.0, 0.0, 1.0];
    // Two parametrizations (half vector; ω_i directly on a fine full-hemisphere grid) agree.
    for spec in ["ggx:alpha=0.3,f0=1", "beckmann:alpha=0.3,f0=1", "blinn:s=32"] {
        let b = Brdf::parse(spec).unwrap();
        let v = view(0.6);
        let direct = hemisphere_rule(n, 3000, 1024, PI / 2.0, |w| b.kernel(n, v, w)[1]);
        let half = albedo_half(&b, n, v, 1200, 256);
        assert!((direct - half).abs() < 2e-3, "{spec}: {direct} vs {half}");
    }
    // Smith's masking normalizes the visible normals: ∫ D(h) G1(v) max(v·h, 0) dω_h = n·v. The
    // albedo at Fresnel 1 is therefore 1 − ∫ D G1(v) (v·h)/(n·v) (1 − G1(ω_i) [ω_i above]) dω_h:
    // at most 1, the loss being the light the second masking term (shadowing) removes.
    for (name, alpha) in [("ggx", 0.2), ("ggx", 0.5), ("beckmann", 0.3)] {
        for mu in [1.0, 0.7, 0.3] {
            let v = view(mu);
            let (d, g1): (fn(f64, f64) -> f64, fn(f64, f64) -> f64) = if name == "ggx" { (ggx_d, ggx_g1) } else { (beckmann_d, beckmann_g1) };
            let visible = hemisphere_rule(n, 1200, 256, PI / 2.0, |h| d(h[2], alpha) * g1(mu, alpha) * dot(v, h).max(0.0));
            assert!((visible - mu).abs() < 2e-3 * mu, "{name} {alpha} mu {mu}: ∫ D G1 (v·h) = {visible}");
            let loss = hemisphere_rule(n, 1200, 256, PI / 2.0, |h| {
                let vh = dot(v, h);
                if vh <= 0.0 {
                    return 0.0;
                }
                let wi = reflect(v, h);
                let shadow = if wi[2] > 0.0 { g1(wi[2], alpha) } else { 0.0 };
                d(h[2], alpha) * g1(mu, alpha) * vh / mu * (1.0 - shadow)
            });
            let a = albedo_half(&Brdf::parse(&format!("{name}:alpha={alpha},f0=1")).unwrap(), n, v, 1200, 256);
            assert!(loss > 0.0 && (a - (1.0 - loss)).abs() < 3e-3, "{name} {alpha} mu {mu}: albedo {a}, 1 − loss {}", 1.0 - loss);
        }
    }
    // Blinn–Phong's (s+8)/(8π) is an approximate normalization: at normal view the albedo is
    // (s+8) [2(1 − c^{s+4})/(s+4) − (1 − c^{s+2})/(s+2)], c = cos 45° (ω_i = reflect(n, h),
    // cos θ_i = cos 2θ_h): 1.0458 for s = 32, above 1.
    let s = 32.0f64;
    let c = 0.5f64.sqrt();
    let closed = (s + 8.0) * (2.0 * (1.0 - c.powf(s + 4.0)) / (s + 4.0) - (1.0 - c.powf(s + 2.0)) / (s + 2.0));
    let q = albedo_half(&Brdf::parse("blinn:s=32").unwrap(), n, n, 1200, 256);
    assert!((q - closed).abs() < 1e-3 && closed > 1.04, "{q} vs {closed}");
}

#[test]
fn white_furnace_radiance_is_the_directional_albedo() {
    // A sphere under uniform radiance 1 with the environment seen directly (visibility off):
    // each pixel's radiance is the directional albedo ∫ ρ̂ dω at its (n, v), tabulated by
    // quadrature in μ_o = n·v (the BRDFs are isotropic) and interpolated linearly.
    let s = sphere();
    let hb = primary(&s, 24, 24);
    let env = uniform(1.0);
    for spec in ["phong:s=32", "phong:s=32,cosine=1", "blinn:s=32", "ggx:alpha=0.2,f0=1", "ggx:alpha=0.5,f0=1", "beckmann:alpha=0.3,f0=1", "ggx:alpha=0.3,f0=0.04"] {
        let brdf = Brdf::parse(spec).unwrap();
        let m = GlossyMaterial::pure(brdf.clone());
        let (a, b) = (trace(&s, &hb, &env, 1.0, &m, Visibility::Off, 64, 0, 1), trace(&s, &hb, &env, 1.0, &m, Visibility::Off, 64, 0, 2));
        let nmu = 48;
        let mus: Vec<f64> = (0..=nmu).map(|i| 0.15 + 0.85 * i as f64 / nmu as f64).collect();
        let n = [0.0, 0.0, 1.0];
        let table: Vec<f64> = mus.iter().map(|&mu| if spec.starts_with("phong") { albedo_about_r(&brdf, n, view(mu), 600, 128) } else { albedo_half(&brdf, n, view(mu), 600, 128) }).collect();
        let albedo = |mu: f64| {
            let t = ((mu - 0.15) / 0.85 * nmu as f64).clamp(0.0, nmu as f64 - 1e-9);
            let i = t as usize;
            table[i] + (t - i as f64) * (table[i + 1] - table[i])
        };
        let (mut d_sum, mut noise2, mut count, mut worst) = (0.0, 0.0, 0usize, 0.0f64);
        for (k, h) in hb.hits.iter().enumerate() {
            let Some(h) = h else { continue };
            let dv = hb.dirs[k];
            let mu = dot(h.normal.map(|x| x as f64), [-dv[0], -dv[1], -dv[2]]);
            if mu < 0.2 {
                continue;
            }
            let (x, y) = (k % 24, k / 24);
            let (pa, pb) = (a.get(x, y)[1] as f64, b.get(x, y)[1] as f64);
            let q = albedo(mu);
            d_sum += pa - q;
            noise2 += (pa - pb) * (pa - pb) / 2.0;
            worst = worst.max((pa - q).abs());
            count += 1;
        }
        let sigma_pixel = (noise2 / count as f64).sqrt();
        let bias = d_sum / count as f64;
        let sigma_mean = sigma_pixel / (count as f64).sqrt();
        let top = table.iter().fold(0.0f64, |m, &x| m.max(x));
        println!("furnace {spec}: table at mu = 0.15, 0.5, 1: {:.4} {:.4} {:.4}", table[0], table[20], table[nmu]);
        println!("furnace {spec}: {count} pixels, mean(pt − albedo) {bias:.2e} (noise of the mean {sigma_mean:.1e}), max |pt − albedo| {worst:.2e} (pixel noise {sigma_pixel:.1e}), albedo {:.4}..{top:.4}", table[0]);
        assert!(bias.abs() < 4.0 * sigma_mean + 2e-4, "{spec}: mean bias {bias} vs noise {sigma_mean}");
        assert!(worst < 5.0 * sigma_pixel + 1e-3, "{spec}: worst pixel {worst} vs noise {sigma_pixel}");
        if spec.starts_with("blinn") {
            assert!(top > 1.0, "Blinn–Phong's approximate normalization exceeds 1 near normal view");
        } else {
            assert!(top <= 1.0 + 1e-3, "{spec}: energy {top} above 1");
        }
        if spec == "phong:s=32" {
            // The lobe without the cosine integrates to 1 over the sphere (the kernel's definition).
            assert!(table.iter().all(|&x| (x - 1.0).abs() < 1e-3), "{table:?}");
        }
    }
}

#[test]
fn furnace_on_a_closed_sphere_loses_the_lobe_below_the_horizon() {
    // Visibility on: the (convex, faceted) sphere blocks exactly the directions below the plane
    // of the facet hit, so cosine-less Phong keeps the part of its lobe above it,
    // ∫ (s+1)/(2π) (ω·R)^s [ω·n_g > 0] dω (R from the shading normal, n_g the facet's normal).
    let s = sphere();
    let hb = primary(&s, 24, 24);
    let brdf = Brdf::parse("phong:s=8").unwrap();
    let m = GlossyMaterial::pure(brdf.clone());
    let (a, b) = (trace(&s, &hb, &uniform(1.0), 1.0, &m, Visibility::On, 64, 0, 3), trace(&s, &hb, &uniform(1.0), 1.0, &m, Visibility::On, 64, 0, 4));
    let (mut sum_d, mut noise2, mut count, mut grazing) = (0.0, 0.0, 0usize, 0usize);
    for (k, h) in hb.hits.iter().enumerate() {
        let Some(h) = h else { continue };
        if k % 3 != 0 {
            continue; // every third pixel is enough (the quadrature is per pixel)
        }
        let dv = hb.dirs[k];
        let (n, ng, v) = (h.normal.map(|x| x as f64), h.geo_normal.map(|x| x as f64), [-dv[0], -dv[1], -dv[2]]);
        let above = hemisphere_rule(ng, 400, 128, PI / 2.0, |w| brdf.kernel(n, v, w)[1]);
        let (pa, pb) = (a.get(k % 24, k / 24)[1] as f64, b.get(k % 24, k / 24)[1] as f64);
        sum_d += pa - above;
        noise2 += (pa - pb) * (pa - pb) / 2.0;
        count += 1;
        grazing += (above < 0.9) as usize;
    }
    let sigma_mean = (noise2 / count as f64).sqrt() / (count as f64).sqrt();
    let bias = sum_d / count as f64;
    println!("closed-sphere furnace phong:s=8: {count} pixels ({grazing} lose > 10 %), mean(pt − quadrature) {bias:.2e}, noise of the mean {sigma_mean:.1e}");
    assert!(grazing > 10, "the test needs views where the lobe dips under the horizon");
    assert!(bias.abs() < 4.0 * sigma_mean + 2e-4, "{bias} vs {sigma_mean}");
}

#[test]
fn direct_light_matches_the_brute_force_sum_over_the_texels() {
    // Visibility off under a real map: the exit radiance is Σ_t L_t ρ̂(n, v, ω_t) Δω_t over the
    // map's texels (shlight-glossy's angular brute force, nothing sampled). The tracer reads the
    // map bilinearly, the sum texel by texel: they differ by that reconstruction only.
    let s = sphere();
    let hb = primary(&s, 16, 16);
    let map = shlight_maps::load::load_map(&data("probes/probulator_grace_latlong.hdr"), None).unwrap();
    let texels = shlight_glossy::reference::Environment::from_envmap(&map);
    let env = Environment::Map { map, rotation: None };
    for spec in ["phong:s=32", "blinn:s=32", "ggx:alpha=0.2,f0=0.9", "beckmann:alpha=0.3,f0=0.5"] {
        let brdf = Brdf::parse(spec).unwrap();
        let m = GlossyMaterial::pure(brdf.clone());
        let img = trace(&s, &hb, &env, 1.0, &m, Visibility::Off, 8192, 0, 5);
        for (x, y) in [(8, 8), (5, 8), (8, 4), (10, 11)] {
            let k = y * 16 + x;
            let h = hb.hits[k].unwrap();
            let dv = hb.dirs[k];
            let want = shlight_glossy::reference::brute_force(&brdf, &texels, h.normal.map(|c| c as f64), [-dv[0], -dv[1], -dv[2]]);
            let got = img.get(x, y);
            let rel = (got[1] as f64 - want[1]).abs() / want[1];
            println!("{spec} ({x}, {y}): path tracer {:.5}, texel sum {:.5}, {:.2} %", got[1], want[1], 100.0 * rel);
            assert!(rel < 0.01, "{spec} at ({x}, {y}): {got:?} vs {want:?}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// SH reflection maps against the path tracer with visibility off.

/// (error, noise) of the SHRM render of `brdf` at the default orders under the Grace probe
/// against the path tracer (visibility off, the map as given), over the interior pixels, for
/// each scene (the map is built once: it depends on the light and the BRDF only).
fn shrm_errors(scenes: &[(&str, Scene)], size: usize, spec: &str, spp: usize) -> Vec<(f64, f64)> {
    let env = grace();
    let brdf = Brdf::parse(spec).unwrap();
    let (choice, probe) = shrm_orders(&env, "grace", &brdf, None).unwrap();
    let map = shrm_from_choice(&probe, &brdf, &choice).unwrap();
    let m = GlossyMaterial::pure(brdf);
    scenes
        .iter()
        .map(|(name, s)| {
            let hb = primary(s, size, size);
            let shrm = hb.gbuffer().shade(|p| map.shade(p.normal, p.view)).unwrap();
            let a = trace(s, &hb, &env, 1.0, &m, Visibility::Off, spp, 0, 11);
            let b = trace(s, &hb, &env, 1.0, &m, Visibility::Off, spp, 0, 12);
            let (e, n) = error_and_noise(&shrm, &a, &b, &interior(&hb));
            println!("shrm {spec} on the {name} (P_L {}, P_B {}, {} steps): mean relative error {e:.4} (path tracer noise {n:.4})", choice.lmax, choice.view_lmax, choice.size);
            (e, n)
        })
        .collect()
}

#[test]
fn shrm_of_a_sphere_and_the_bunny_matches_direct_environment_light() {
    let scenes = [("sphere", sphere()), ("bunny", bunny("bun_zipper_res4.ply"))];
    // ggx:alpha=0.2,f0=0.9 (the CLI's example) is measured by measure_shrm_of_ggx_0_2 (its map
    // takes ~25 s to build); see docs/glossy.md, "Glossy ground truth".
    // Every BRDF family at the default orders. Beckmann in the default reflection frame misses
    // 2 % on the sphere (2.45 %: its view degrees above 16, docs/glossy.md; measured by
    // measure_shrm_of_beckmann); in the reflection-normal frame (no grazing singularity) it
    // meets it.
    for spec in ["phong:s=32", "blinn:s=32", "ggx:alpha=0.3,f0=0.9", "beckmann:alpha=0.3,f0=0.9,frame=reflection-normal"] {
        for ((name, _), (e, n)) in scenes.iter().zip(shrm_errors(&scenes, 24, spec, 4096)) {
            // The noise adds to the measured error: keep it well under the 2 % being measured.
            assert!(n < 0.0075, "{name} {spec}: the reference is too noisy ({n}) to measure 2%");
            assert!(e < 0.02, "{name} {spec}: SHRM mean relative error {e} (noise {n})");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Glossy PRT against the path tracer with the same lobes and the band-limited light.

/// A smooth band-limited sky (lmax 2): `(1 + s·d)²/2 + 0.05` about `d = (0, 0.6, 0.8)` (above
/// and toward the default camera), tinted, by quadrature.
fn sky() -> ShCoeffs {
    let d = [0.0, 0.6, 0.8];
    let f = ShCoeffs::project_quadrature(2, 1, 2, |s, out| out[0] = 0.5 * (1.0 + s[0] * d[0] + s[1] * d[1] + s[2] * d[2]).powi(2) + 0.05).unwrap();
    let mut c = ShCoeffs::zeros(2, 3).unwrap();
    for i in 0..9 {
        let v = f.get(i, 0);
        c.coeff_mut(i).copy_from_slice(&[v, 0.8 * v, 0.6 * v]);
    }
    c
}

fn glossy_prt_error(s: &Scene, size: usize, mode: Mode, bounces: usize, lmax: usize, phong: f64, kd: f32, ks: f32, samples: usize, spp: usize) -> (f64, f64) {
    let light = match std::env::var("SHLIGHT_TEST_GRACE") {
        // The measurements of docs/glossy.md under a high-contrast light (see measure_* below).
        Ok(_) => grace_facing().coeffs(lmax).unwrap(),
        Err(_) => sky().with_lmax(lmax).unwrap(),
    };
    glossy_prt_error_with(s, size, mode, bounces, &light, phong, kd, ks, Sampler::Stratified, samples, spp)
}

/// [`glossy_prt_error`] under `light` (its lmax is the bake's), with the bake's direction set
/// `sampler` (`samples` rays per vertex for [`Sampler::Stratified`]).
#[allow(clippy::too_many_arguments)]
fn glossy_prt_error_with(s: &Scene, size: usize, mode: Mode, bounces: usize, light: &ShCoeffs, phong: f64, kd: f32, ks: f32, sampler: Sampler, samples: usize, spp: usize) -> (f64, f64) {
    let albedo = 0.8f32;
    let lmax = light.lmax();
    let o = BakeOptions {
        lmax,
        mode,
        bounces,
        samples,
        glossy: true,
        glossy_samples: Some(samples),
        albedo: Albedo::Constant(vec![albedo]),
        sampler,
        ..Default::default()
    };
    let prt = bake(&s.mesh, s.tracer.as_ref(), &o, &Silent).unwrap().prt;
    let light = light.clone();
    let hb = primary(s, size, size);
    let img = render_glossy(&hb, &s.mesh, &prt, &light, phong, kd, ks).unwrap();
    let env = Environment::Sh(light);
    let m = GlossyMaterial::new(Brdf::parse(&format!("phong:s={phong}")).unwrap(), kd as f64, ks as f64).unwrap();
    // The glossy matrices of a B-bounce bake gather the hits' total diffuse transfer (B + 1
    // segments from the hit), so the Phong term's paths have B + 2 segments: B + 1 bounces.
    let pt_bounces = if mode == Mode::Interreflected { bounces + 1 } else { 0 };
    let a = trace(s, &hb, &env, albedo, &m, Visibility::On, spp, pt_bounces, 21);
    let b = trace(s, &hb, &env, albedo, &m, Visibility::On, spp, pt_bounces, 22);
    let (e, n) = error_and_noise(&img, &a, &b, &interior(&hb));
    println!("glossy PRT {} (bake bounces {bounces}, lmax {lmax}, Phong {phong}, kd {kd}, ks {ks}, {samples} rays/vertex): mean relative error {e:.4} (path tracer noise {n:.4})", mode.name());
    (e, n)
}

#[test]
fn glossy_prt_matches_the_path_tracer_with_the_same_lobes() {
    // A smooth, finely tessellated self-shadowing shape under a smooth band-limited sky, Phong 8
    // at lmax 6 (its factors c_7 = 0.035, c_8 = 0.011 are what lmax 6 truncates). Glossy PRT as
    // `render --mode glossy` draws it (kd × diffuse + ks × Phong), shadowed; and the Phong term
    // alone with interreflection (see glossy_prt_error for the bounce count).
    let s = torus(64, 32);
    let (e, n) = glossy_prt_error(&s, 32, Mode::Shadowed, 0, 6, 8.0, 0.5, 0.5, 512, 1024);
    assert!(n < 0.01 && e < 0.03, "shadowed: {e} (noise {n})");
    let (e, n) = glossy_prt_error(&s, 32, Mode::Interreflected, 1, 6, 8.0, 0.0, 1.0, 512, 1024);
    assert!(n < 0.01 && e < 0.03, "interreflected: {e} (noise {n})");
}

// ---------------------------------------------------------------------------------------------
// Measurements quoted in docs/glossy.md ("Glossy ground truth"), too slow for the suite:
// `SHLIGHT_TEST_GRACE=1 cargo test --release -p shlight-render --test glossy_reference -- --ignored --nocapture`
// (the SHRM one needs no variable).

#[test]
fn glossy_prt_of_a_phong_lobe_under_the_grace_probe() {
    // The high-contrast case: Phong alone (the dim reflected pixels carry the relative error)
    // under the Grace probe band-limited to the bake's lmax 6. The bake's stratified Monte Carlo
    // noise in the matrices (9 % at 512 rays per vertex, measure_glossy_prt_under_the_grace_probe)
    // is replaced by one deterministic Gauss–Legendre × uniform product rule at every vertex
    // (BakeOptions::sampler, weights summing to 4π): exact for the band-limited integrand
    // y_i y_j (degree 12) where nothing is shadowed, and a fine quadrature of the shadow edges
    // elsewhere. The path tracer (independent: its own sampling, the SH light evaluated per ray)
    // sees the same band-limited light.
    let s = torus(96, 48);
    let light = grace_facing().coeffs(6).unwrap();
    let rule = shlight_sh::quadrature::SphereQuadrature::product(GRACE_RULE.0, GRACE_RULE.1);
    let (e, n) = glossy_prt_error_with(&s, 32, Mode::Shadowed, 0, &light, 8.0, 0.0, 1.0, Sampler::Rule(rule), 0, 4096);
    assert!(n < 0.01 && e < 0.03, "Phong 8 alone, shadowed, under the Grace probe: {e} (noise {n})");
    let rule = shlight_sh::quadrature::SphereQuadrature::product(GRACE_RULE.0, GRACE_RULE.1);
    let (e, n) = glossy_prt_error_with(&s, 32, Mode::Interreflected, 1, &light, 8.0, 0.0, 1.0, Sampler::Rule(rule), 0, 4096);
    assert!(n < 0.01 && e < 0.03, "Phong 8 alone, interreflected, under the Grace probe: {e} (noise {n})");
}

/// The bake's rule for glossy_prt_of_a_phong_lobe_under_the_grace_probe: Gauss–Legendre nodes in
/// cos θ × uniform azimuths.
const GRACE_RULE: (usize, usize) = (32, 64);

#[test]
#[ignore]
fn measure_glossy_prt_under_the_grace_probe() {
    if std::env::var("SHLIGHT_TEST_GRACE").is_err() {
        println!("set SHLIGHT_TEST_GRACE=1 to light these with the Grace probe");
    }
    let t = torus(96, 48);
    glossy_prt_error(&t, 32, Mode::Shadowed, 0, 6, 8.0, 0.5, 0.5, 512, 1024);
    glossy_prt_error(&t, 32, Mode::Shadowed, 0, 6, 8.0, 0.0, 1.0, 512, 1024);
    glossy_prt_error(&t, 32, Mode::Shadowed, 0, 6, 4.0, 0.0, 1.0, 512, 1024);
    glossy_prt_error(&t, 32, Mode::Shadowed, 0, 6, 4.0, 0.0, 1.0, 2048, 1024);
    glossy_prt_error(&t, 32, Mode::Interreflected, 1, 6, 8.0, 0.0, 1.0, 512, 1024);
    glossy_prt_error(&bunny("bun_zipper_res4.ply"), 32, Mode::Shadowed, 0, 6, 8.0, 0.5, 0.5, 1024, 1024);
}

#[test]
#[ignore]
fn measure_shrm_of_ggx_0_2() {
    let scenes = [("sphere", sphere()), ("bunny", bunny("bun_zipper_res4.ply"))];
    shrm_errors(&scenes, 24, "ggx:alpha=0.2,f0=0.9", 4096);
}

#[test]
#[ignore]
fn measure_shrm_of_beckmann() {
    let scenes = [("sphere", sphere()), ("bunny", bunny("bun_zipper_res4.ply"))];
    for spec in ["beckmann:alpha=0.3,f0=0.9", "beckmann:alpha=0.3,f0=0.9,frame=reflection-normal", "beckmann:alpha=0.5,f0=0.9"] {
        shrm_errors(&scenes, 24, spec, 4096);
    }
}
