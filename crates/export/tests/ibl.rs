//! Image-based lighting (`shlight_export::ibl`, `ktx2`): the prefiltered mips against a brute-force
//! GGX prefilter, the DFG table against a brute-force integral, and the KTX2 files read back by
//! the `ktx2` crate (an independent parser, whose own DFD generator is the reference descriptor).
//!
//! The brute force here is written independently of the code under test: its own GGX `D`, its
//! own height-correlated Smith `G`, sums over the source map's texels (2×2 bilinear subsamples
//! each, exact lat-long solid angles) and over a (θ_h, φ) grid.
use shlight_export::ibl::{self, dfg, Choice, PrefilterOptions};
use shlight_export::ktx2::{self, Ktx2Format};
use shlight_maps::convert::resample;
use shlight_maps::{EnvMap, Image, Layout};
use std::f64::consts::PI;
use std::path::Path;

fn ggx_d(c: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let t = c * c * (a2 - 1.0) + 1.0;
    a2 / (PI * t * t)
}

/// The Grace probe as a 256×128 lat-long (the source of every chain test).
fn grace_small() -> EnvMap {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&root, None).expect("the Grace probe loads");
    resample(&map, Layout::LatLong, 256, 128, 4).expect("resample")
}

/// Brute-force split-sum prefilter at unit direction `r`: Σ L(l) D(r·h)(r·l)⁺ dω / Σ D(r·h)(r·l)⁺ dω
/// over 2×2 subsamples of every texel of the lat-long `map` (bilinear look-ups).
fn brute_force(map: &EnvMap, samples: &[([f64; 3], f64, [f64; 3])], r: [f64; 3], alpha: f64) -> [f64; 3] {
    let (mut acc, mut wsum) = ([0.0; 3], 0.0);
    for (d, domega, v) in samples {
        let t = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
        if t <= 0.0 {
            continue;
        }
        let w = ggx_d(((1.0 + t) * 0.5).sqrt(), alpha) * t * domega;
        for k in 0..3 {
            acc[k] += w * v[k];
        }
        wsum += w;
    }
    let _ = map;
    acc.map(|a| a / wsum)
}

/// Direction, solid angle and radiance of 2×2 subsamples of every texel of a lat-long map.
fn subsamples(map: &EnvMap) -> Vec<([f64; 3], f64, [f64; 3])> {
    let im = &map.images()[0];
    let (w, h) = (im.width(), im.height());
    let mut out = Vec::with_capacity(4 * w * h);
    for y in 0..2 * h {
        // Exact solid angle of a sub-row: Δφ (cos θ0 − cos θ1).
        let (t0, t1) = (PI * y as f64 / (2 * h) as f64, PI * (y + 1) as f64 / (2 * h) as f64);
        let domega = (2.0 * PI / (2 * w) as f64) * (t0.cos() - t1.cos());
        let th = 0.5 * (t0 + t1);
        for x in 0..2 * w {
            let ph = PI * (2.0 * (x as f64 + 0.5) / (2 * w) as f64 - 1.0);
            // Our lat-long: u = 0.5 at −z, azimuth towards +x.
            let d = [th.sin() * ph.sin(), th.cos(), -th.sin() * ph.cos()];
            let v = map.lookup(d);
            out.push((d, domega, [v[0] as f64, v[1] as f64, v[2] as f64]));
        }
    }
    out
}

/// Mean over texels of |got − want| / max(want, 0.1 % of the mip's peak), on the luminance
/// (Rec. 709 weights): the measure of docs/glossy.md. Texels `stride` apart.
fn mip_error(map: &EnvMap, sub: &[([f64; 3], f64, [f64; 3])], level: &ibl::Level, stride: usize) -> f64 {
    use rayon::prelude::*;
    let lum = |v: [f64; 3]| 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    let n = level.size();
    let alpha = level.roughness * level.roughness;
    let grid = EnvMap::blank(Layout::Faces, n, n).unwrap();
    let texels: Vec<(usize, usize, usize)> = (0..6).flat_map(|f| (0..n * n).map(move |i| (f, i % n, i / n))).step_by(stride).collect();
    let pairs: Vec<(f64, f64)> = texels
        .par_iter()
        .map(|&(f, x, y)| {
            let g = level.faces[f].get(x, y);
            (lum([g[0] as f64, g[1] as f64, g[2] as f64]), lum(brute_force(map, sub, grid.texel_dir(f, x, y), alpha)))
        })
        .collect();
    let peak = pairs.iter().map(|p| p.1).fold(0.0f64, f64::max);
    let floor = 1e-3 * peak;
    pairs.iter().map(|(g, w)| (g - w).abs() / w.max(floor)).sum::<f64>() / pairs.len() as f64
}

fn chain_errors(choice: Choice) -> Vec<(ibl::Method, Option<usize>, f64)> {
    chain_errors_with(choice, |_| {})
}

fn chain_errors_with(choice: Choice, set: impl Fn(&mut PrefilterOptions)) -> Vec<(ibl::Method, Option<usize>, f64)> {
    let map = grace_small();
    let sub = subsamples(&map);
    let mut opts = PrefilterOptions::new(32, &map);
    opts.choice = choice;
    set(&mut opts);
    let chain = ibl::prefilter(&map, &opts).unwrap();
    assert_eq!(chain.levels.len(), 6);
    chain
        .levels
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, l)| {
            assert_eq!(l.size(), 32 >> k);
            assert!((l.roughness - k as f64 / 5.0).abs() < 1e-15);
            let stride = if l.size() >= 16 { 3 } else { 1 };
            (l.method, l.sh_lmax, mip_error(&map, &sub, l, stride))
        })
        .collect()
}

#[test]
fn default_chain_matches_brute_force_within_one_percent_per_mip() {
    let errors = chain_errors(Choice::Auto);
    eprintln!("auto: {errors:?}");
    assert!(errors.iter().any(|e| e.0 == ibl::Method::Sh), "the SH path is exercised: {errors:?}");
    assert!(errors.iter().any(|e| e.0 == ibl::Method::FilteredQuadrature), "the quadrature path is exercised: {errors:?}");
    for (k, (m, _, e)) in errors.iter().enumerate() {
        assert!(*e <= 0.01, "mip {}: {} mean relative error {e}", k + 1, m.name());
    }
}

/// Brute-force `(A, B)`: a midpoint rule over the half vector, `θ_h ∈ [0, π/2]` (fine near 0)
/// and `φ ∈ [0, 2π)`, of `D(n·h)(n·h) · G (v·h)/((n·h)(n·v)) · (1 − F_c, F_c)` with
/// `F_c = (1 − v·h)^5` and Smith's height-correlated `G`.
fn dfg_brute_force(nv: f64, roughness: f64) -> (f64, f64) {
    let alpha = roughness * roughness;
    let lambda = |c: f64| 0.5 * ((1.0 + alpha * alpha * (1.0 / (c * c) - 1.0)).sqrt() - 1.0);
    let v = [(1.0 - nv * nv).sqrt(), 0.0, nv];
    let (nt, np) = (6000, 720);
    let (mut a, mut b) = (0.0, 0.0);
    for i in 0..nt {
        let th = 0.5 * PI * (i as f64 + 0.5) / nt as f64;
        let (s, c) = th.sin_cos();
        let dth = 0.5 * PI / nt as f64;
        for j in 0..np {
            let ph = 2.0 * PI * (j as f64 + 0.5) / np as f64;
            let h = [s * ph.cos(), s * ph.sin(), c];
            let vh = v[0] * h[0] + v[2] * h[2];
            let nl = 2.0 * vh * c - nv;
            if vh <= 0.0 || nl <= 0.0 {
                continue;
            }
            let g = 1.0 / (1.0 + lambda(nv) + lambda(nl));
            let w = ggx_d(c, alpha) * c * s * dth * (2.0 * PI / np as f64) * g * vh / (c * nv);
            let fc = (1.0 - vh).powi(5);
            a += w * (1.0 - fc);
            b += w * fc;
        }
    }
    (a, b)
}

#[test]
fn dfg_matches_brute_force_within_1e3() {
    let n = dfg::DEFAULT_SIZE as f64;
    let mut worst: f64 = 0.0;
    for (i, j) in [(0usize, 40usize), (3, 127), (10, 60), (40, 90), (64, 64), (90, 33), (127, 127), (127, 40), (20, 110), (100, 80)] {
        let (nv, r) = ((i as f64 + 0.5) / n, (j as f64 + 0.5) / n);
        let (a, b) = dfg::dfg(nv, r);
        let (ra, rb) = dfg_brute_force(nv, r);
        worst = worst.max((a - ra).abs()).max((b - rb).abs());
        assert!((a - ra).abs() <= 1e-3 && (b - rb).abs() <= 1e-3, "n·v {nv} roughness {r}: ({a}, {b}) vs ({ra}, {rb})");
    }
    eprintln!("DFG: largest |difference| {worst:.2e}");
    // The table's layout: column i is n·v, row j is roughness.
    let t = dfg::table(8);
    let (a, b) = dfg::dfg(2.5 / 8.0, 6.5 / 8.0);
    assert_eq!(t.get(2, 6), [a as f32, b as f32, 0.0]);
    // A + B at normal incidence and roughness → 0 is the whole of the lobe: 1.
    let (a, b) = dfg::dfg(1.0, 0.02);
    assert!((a + b - 1.0).abs() < 1e-3, "{a} + {b}");
}

/// IEEE half to f32 (independent of the writer's `half` crate).
fn half_to_f32(h: u16) -> f32 {
    let (s, e, m) = ((h >> 15) as i32, ((h >> 10) & 31) as i32, (h & 1023) as f32);
    let v = if e == 0 { m / 1024.0 * 2f32.powi(-14) } else { (1.0 + m / 1024.0) * 2f32.powi(e - 15) };
    if s == 1 {
        -v
    } else {
        v
    }
}

fn test_levels() -> Vec<Vec<Image>> {
    (0..3)
        .map(|k| {
            let n = 4 >> k;
            (0..6)
                .map(|f| {
                    let data = (0..n * n * 3).map(|i| 0.25 * (1 + f + 7 * k) as f32 + 0.125 * (i % 5) as f32).collect();
                    Image::from_data(n, n, data).unwrap()
                })
                .collect()
        })
        .collect()
}

#[test]
fn ktx2_cube_maps_read_back_with_the_ktx2_crate() {
    let levels = test_levels();
    for (format, reference) in [(Ktx2Format::Rgba16Float, ::ktx2::Format::R16G16B16A16_SFLOAT), (Ktx2Format::B10G11R11Ufloat, ::ktx2::Format::B10G11R11_UFLOAT_PACK32)] {
        let bytes = ktx2::encode(format, &levels, "shlight test").unwrap();
        let r = ::ktx2::Reader::new(&bytes[..]).expect("ktx2 parses the file");
        let h = r.header();
        assert_eq!(h.format, Some(reference));
        assert_eq!((h.pixel_width, h.pixel_height, h.pixel_depth, h.layer_count, h.face_count, h.level_count), (4, 4, 0, 0, 6, 3));
        assert_eq!(h.supercompression_scheme, None);
        // The KTXwriter value is NUL-terminated (KTX 2.0 §5.6.3); ktx2 returns the bytes as stored.
        assert_eq!(r.writer(), Some("shlight test\0"));
        let (dfd, type_size) = ::ktx2::dfd::Basic::from_format(reference).unwrap();
        assert_eq!(r.basic_dfd(), Some(&dfd), "{}: the descriptor ktx2 generates for the format", format.name());
        assert_eq!(h.type_size, type_size);
        for (k, level) in r.levels().enumerate() {
            let n = 4 >> k;
            assert_eq!(level.data.len(), 6 * n * n * format.texel_bytes());
            assert_eq!(level.uncompressed_byte_length as usize, level.data.len());
            for f in 0..6 {
                for y in 0..n {
                    for x in 0..n {
                        let want = levels[k][f].get(x, y);
                        let at = ((f * n + y) * n + x) * format.texel_bytes();
                        let t = &level.data[at..at + format.texel_bytes()];
                        let got = match format {
                            Ktx2Format::Rgba16Float => {
                                let c = |i: usize| half_to_f32(u16::from_le_bytes([t[2 * i], t[2 * i + 1]]));
                                assert_eq!(c(3), 1.0);
                                [c(0), c(1), c(2)]
                            }
                            _ => ktx2::unpack_b10g11r11(u32::from_le_bytes([t[0], t[1], t[2], t[3]])),
                        };
                        // The test values are multiples of 1/8 below 8: exact in both formats.
                        assert_eq!(got, want, "level {k} face {f} ({x}, {y})");
                    }
                }
            }
        }
    }
    // The DFG table: a 2-D RG16F texture.
    let bytes = ibl::output::dfg_ktx2(16).unwrap();
    let r = ::ktx2::Reader::new(&bytes[..]).unwrap();
    let h = r.header();
    assert_eq!(h.format, Some(::ktx2::Format::R16G16_SFLOAT));
    assert_eq!((h.pixel_width, h.pixel_height, h.face_count, h.level_count), (16, 16, 1, 1));
    assert_eq!(r.basic_dfd(), Some(&::ktx2::dfd::Basic::from_format(::ktx2::Format::R16G16_SFLOAT).unwrap().0));
    let data = r.levels().next().unwrap().data;
    let (a, b) = dfg::dfg(3.5 / 16.0, 9.5 / 16.0);
    let at = (9 * 16 + 3) * 4;
    let ga = half_to_f32(u16::from_le_bytes([data[at], data[at + 1]]));
    let gb = half_to_f32(u16::from_le_bytes([data[at + 2], data[at + 3]]));
    assert!((ga as f64 - a).abs() < 1e-3 * a.max(1e-3) && (gb as f64 - b).abs() < 1e-3 * b.max(0.1), "({ga}, {gb}) vs ({a}, {b})");
}

#[test]
fn bad_chains_are_refused() {
    let levels = test_levels();
    let mut wrong = levels.clone();
    wrong[1].pop();
    assert!(ktx2::encode(Ktx2Format::Rgba16Float, &wrong, "t").unwrap_err().to_string().contains("level 1 has 5 faces"));
    let mut small = levels.clone();
    small[2][0] = Image::new(2, 2).unwrap();
    assert!(ktx2::encode(Ktx2Format::Rgba16Float, &small, "t").unwrap_err().to_string().contains("level 2 should be 1x1"));
    let map = EnvMap::blank(Layout::LatLong, 16, 8).unwrap();
    let mut o = PrefilterOptions::new(16, &map);
    o.size = 12;
    assert!(ibl::prefilter(&map, &o).unwrap_err().to_string().contains("power of two"));
    let mut o = PrefilterOptions::new(16, &map);
    o.levels = 6;
    assert!(ibl::prefilter(&map, &o).unwrap_err().to_string().contains("1..=5 mips"));
}

/// The measurements of docs/formats.md ("Image-based lighting"): mean relative error per mip
/// of every method on the same chain. `cargo test --release -p shlight-export --test ibl
/// measure_methods -- --ignored --nocapture`.
#[test]
#[ignore]
fn measure_methods() {
    let show = |what: &str, e: Vec<(ibl::Method, Option<usize>, f64)>| {
        let cells: Vec<String> = e.iter().map(|x| format!("{} {:.2} %", x.0.name(), 100.0 * x.2)).collect();
        eprintln!("{what}: {}", cells.join(" | "));
    };
    show("auto", chain_errors(Choice::Auto));
    show("quadrature", chain_errors(Choice::Quadrature));
    for source in [128usize, 256] {
        show(&format!("auto, source cube {source}"), chain_errors_with(Choice::Auto, |o| o.source_size = source));
    }
    // The sampler from a source cube twice the input's resolution (64² by default here): from
    // the default cube it stalls near 0.7 % (docs/formats.md).
    let source = 128usize;
    for samples in [8192u32, 32768, 131072] {
        for bias in [1.0, 0.0] {
            show(&format!("K&C sampling {samples}, bias {bias}, source cube {source}"), chain_errors_with(Choice::Sampling, |o| { o.samples = samples; o.lod_bias = bias; o.source_size = source; }));
        }
    }
    for samples in [32768u32, 131072] {
        show(&format!("K&C sampling {samples}, bias 1"), chain_errors_with(Choice::Sampling, |o| o.samples = samples));
    }
    for samples in [128u32, 512, 2048] {
        show(&format!("K&C sampling {samples}, bias 1"), chain_errors_with(Choice::Sampling, |o| o.samples = samples));
        show(&format!("K&C sampling {samples}, bias 0"), chain_errors_with(Choice::Sampling, |o| { o.samples = samples; o.lod_bias = 0.0; }));
    }
    for samples in [1024u32, 4096] {
        show(&format!("plain sampling {samples}"), chain_errors_with(Choice::Plain, |o| o.plain_samples = samples));
    }
}

/// The glTF document's faces hold the x-mirrored map: slot f, texel (x, y) of mip k decodes (RGBD)
/// to our mip k at the mirror image (−d_x, d_y, d_z) of the slot's OpenGL direction d.
#[test]
fn gltf_faces_hold_the_map_mirrored_in_x() {
    let map = grace_small();
    let mut opts = PrefilterOptions::new(8, &map);
    opts.levels = 2;
    let chain = ibl::prefilter(&map, &opts).unwrap();
    let doc = shlight_export::gltf::ibl_document(&chain, "t", "ibl").unwrap();
    let json: serde_json::Value = serde_json::from_str(&doc.gltf).unwrap();
    let slots = json["extensions"]["EXT_lights_image_based"]["lights"][0]["specularImages"].clone();
    for (k, level) in chain.levels.iter().enumerate() {
        let n = level.size();
        for f in 0..6 {
            let index = slots[k][f].as_u64().unwrap() as usize;
            let uri = json["images"][index]["uri"].as_str().unwrap();
            let bytes = &doc.images.iter().find(|(name, _)| name == uri).unwrap().1;
            let mut reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().unwrap();
            let mut buf = vec![0; reader.output_buffer_size().unwrap()];
            reader.next_frame(&mut buf).unwrap();
            for y in 0..n {
                for x in 0..n {
                    let (s, t) = (2.0 * (x as f64 + 0.5) / n as f64 - 1.0, 2.0 * (y as f64 + 0.5) / n as f64 - 1.0);
                    let d = shlight_maps::CubeFace::ALL[f].dir(s, t);
                    let (face, s2, t2) = shlight_maps::CubeFace::from_dir([-d[0], d[1], d[2]]);
                    let (x2, y2) = (((s2 + 1.0) * 0.5 * n as f64 - 0.5).round() as usize, ((t2 + 1.0) * 0.5 * n as f64 - 0.5).round() as usize);
                    let want = level.faces[face as usize].get(x2, y2);
                    let p = &buf[4 * (y * n + x)..4 * (y * n + x) + 4];
                    let got = shlight_export::rgbd::decode_texel([p[0], p[1], p[2], p[3]]);
                    let peak = want[0].max(want[1]).max(want[2]);
                    for c in 0..3 {
                        assert!((got[c] - want[c]).abs() <= 0.03 * peak + 1e-4, "mip {k} slot {f} ({x}, {y}) channel {c}: {} vs {}", got[c], want[c]);
                    }
                }
            }
        }
    }
}

/// The chain of bench/ibl.sh (256², 9 mips, from the 2048×1024 Grace lat-long as given) against
/// [`brute_force`] over that whole map (2×2 bilinear subsamples of each of its 2 M texels) at
/// about 100 texels of each of mips 1–3 (every k-th texel of the six faces: the sharp mips, where
/// the filtered quadrature works, and the first SH one); mean relative error of the luminance with
/// the floor of [`mip_error`], and the mip's time. `cargo test --release -p shlight-export --test
/// ibl measure_full_chain -- --ignored --nocapture` (about a minute per configuration on 2 cores).
#[test]
#[ignore]
fn measure_full_chain() {
    use rayon::prelude::*;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/probes/probulator_grace_latlong.hdr");
    let map = shlight_maps::load::load_map(&path, None).expect("the Grace probe loads");
    let sub = subsamples(&map);
    let lum = |v: [f64; 3]| 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    type Set = Box<dyn Fn(&mut PrefilterOptions)>;
    let configs: Vec<(&str, Set)> = vec![
        ("default", Box::new(|_o| {})),
        ("source cube 1024", Box::new(|o| o.source_size = 1024)),
        ("source cube 1024, 24 rings", Box::new(|o| { o.source_size = 1024; o.rings = 24; })),
        ("source cube 1024, 16 rings", Box::new(|o| { o.source_size = 1024; o.rings = 16; })),
    ];
    for (what, set) in configs {
        let mut opts = PrefilterOptions::new(256, &map);
        set(&mut opts);
        let chain = ibl::prefilter(&map, &opts).unwrap();
        let mut cells = Vec::new();
        for level in &chain.levels[1..4] {
            let n = level.size();
            let alpha = level.roughness * level.roughness;
            let grid = EnvMap::blank(Layout::Faces, n, n).unwrap();
            let stride = (6 * n * n / 100).max(1);
            let texels: Vec<(usize, usize, usize)> = (0..6).flat_map(|f| (0..n * n).map(move |i| (f, i % n, i / n))).step_by(stride).collect();
            let pairs: Vec<(f64, f64)> = texels
                .par_iter()
                .map(|&(f, x, y)| {
                    let g = level.faces[f].get(x, y);
                    (lum([g[0] as f64, g[1] as f64, g[2] as f64]), lum(brute_force(&map, &sub, grid.texel_dir(f, x, y), alpha)))
                })
                .collect();
            let floor = 1e-3 * pairs.iter().map(|p| p.1).fold(0.0f64, f64::max);
            let e = pairs.iter().map(|(g, w)| (g - w).abs() / w.max(floor)).sum::<f64>() / pairs.len() as f64;
            cells.push(format!("r {:.3} {} {:.2} % ({:.1} s)", level.roughness, level.method.name(), 100.0 * e, level.seconds));
        }
        eprintln!("{what}: {}", cells.join(" | "));
    }
}
