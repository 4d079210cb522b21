"""SH reflection maps, renders and comparisons against the ``shlight`` CLI on the same inputs (the
same Rust code: bit-identical where it is deterministic, the path tracer included)."""
import json
import pickle

import numpy as np
import pytest

import shlight

SIZE = (64, 48)


def read_pfm(path):
    """A PFM file as float32 (height, width, 3), row 0 at the top."""
    b = path.read_bytes()
    kind, dims, scale, data = b.split(b"\n", 3)
    assert kind == b"PF"
    w, h = map(int, dims.split())
    a = np.frombuffer(data, dtype="<f4" if float(scale) < 0 else ">f4").reshape(h, w, 3)
    return np.ascontiguousarray(a[::-1])


@pytest.fixture(scope="module")
def probe(data):
    """A small lat-long probe (fast to project and to sum over)."""
    return data / "probes" / "probulator_grace_latlong.hdr"


@pytest.fixture(scope="module")
def bunny(data):
    return data / "meshes" / "bun_zipper_res4.ply"


@pytest.fixture(scope="module")
def light(cli, probe, tmp_path_factory):
    p = tmp_path_factory.mktemp("light") / "grace8.json"
    cli.run("project", probe, "--lmax", 8, "-o", p)
    return p, np.array(json.loads(p.read_text())["coefficients"])


SHRM_BUILDS = {
    "map-auto": lambda probe, lj: ([probe, "--brdf", "phong:s=8"], (str(probe), "phong:s=8"), {}),
    "json-given": lambda probe, lj: (
        [lj, "--brdf", "blinn:s=16", "--lmax", 6, "--view-lmax", 2, "--grid", 16],
        (str(lj), "blinn:s=16"),
        dict(lmax=6, view_lmax=2, size=16),
    ),
    "rotated": lambda probe, lj: (
        [probe, "--brdf", "lambert:albedo=0.5", "--grid", 12, "--rotate", "axis-angle:1,0,0,40"],
        (str(probe), "lambert:albedo=0.5"),
        dict(size=12, rotation="axis-angle:1,0,0,40"),
    ),
    "reference": lambda probe, lj: (
        [probe, "--brdf", "phong:s=4", "--grid", 8, "--reference", "--reference-env", 16],
        (str(probe), "phong:s=4"),
        dict(size=8, reference=True, reference_env=16),
    ),
}


@pytest.mark.parametrize("name", sorted(SHRM_BUILDS))
def test_shrm_build_is_byte_identical_to_the_cli(cli, probe, light, tmp_path, name):
    args, pos, kw = SHRM_BUILDS[name](probe, light[0])
    out = tmp_path / "cli.shrm"
    cli.run("shrm", "build", *args, "-o", out)
    s = shlight.shrm_build(*pos, **kw)
    assert s.to_bytes() == out.read_bytes()
    assert shlight.Shrm.load(out).to_bytes() == out.read_bytes()
    assert s.build_info["reference"] == ("reference" in kw)


def test_shrm_from_coefficients_matches_the_file_it_came_from(light):
    lj, c = light
    a = shlight.shrm_build(c, "phong:s=8", lmax=8, view_lmax=0, size=16)
    b = shlight.shrm_build(str(lj), "phong:s=8", lmax=8, view_lmax=0, size=16)
    assert np.array_equal(a.data, b.data)
    assert a.source == "" and b.source == str(lj)


def test_shrm_properties_view_and_pickling(probe, tmp_path):
    s = shlight.shrm_build(str(probe), "ggx:alpha=0.5,f0=0.04", lmax=6, view_lmax=2, size=10)
    assert (s.lmax, s.view_lmax, s.rows, s.cols, s.channels) == (6, 2, 11, 20, 3)
    assert s.brdf.startswith("ggx:alpha=0.5") and s.frame in ("normal", "reflection", "reflection-normal")
    assert s.data.shape == (11, 20, 9, 3) and s.data.dtype == np.float32 and not s.data.flags.writeable
    assert len(s.mean_radiance) == 3 and s.estimated_error > 0 and s.source == str(probe)
    info = s.build_info
    assert info["lmax_given"] and info["view_lmax_given"] and info["size_given"]
    # The data are the file's texels, in order, after the JSON header.
    b = s.to_bytes()
    jlen = int.from_bytes(b[12:16], "little")
    assert np.array_equal(np.frombuffer(b[16 + jlen : -8], dtype="<f4"), s.data.ravel())
    s2 = pickle.loads(pickle.dumps(s))
    assert s2.to_bytes() == b and s2.build_info is None
    p = tmp_path / "x.shrm"
    s.save(p)
    assert p.read_bytes() == b


def test_shrm_eval_matches_the_cli(cli, probe, tmp_path):
    path = tmp_path / "p.shrm"
    cli.run("shrm", "build", probe, "--brdf", "blinn:s=12", "--lmax", 8, "--view-lmax", 2, "--grid", 16, "-o", path)
    rng = np.random.default_rng(4)
    normals = rng.normal(size=(5, 3)).astype(np.float32)
    views = (normals + rng.normal(scale=0.5, size=(5, 3))).astype(np.float32)
    args = []
    for n, v in zip(normals, views):
        args += ["--normal", ",".join(repr(float(x)) for x in n), "--view", ",".join(repr(float(x)) for x in v)]
    ref = cli.json("shrm", "eval", path, *args, "--brute-force", probe)
    s = shlight.Shrm.load(path)
    got = s.eval(normals, views)
    assert got.dtype == np.float32 and got.shape == (5, 3)
    assert np.array_equal(got, np.array(ref["values"], dtype=np.float32))
    assert np.array_equal(shlight.shrm_eval(str(path), normals, views), got)
    # float64 inputs give the same (the CLI parses these very numbers as float64).
    assert np.array_equal(s.eval(normals.astype(np.float64), views.astype(np.float64)), got)
    # Unnormalized inputs are normalized, as the CLI does.
    assert np.allclose(s.eval(normals * 3, views * 0.5), got, rtol=1e-5, atol=1e-7)
    bf = s.brute_force(probe, normals, views)
    assert bf.dtype == np.float64 and np.array_equal(bf, np.array(ref["brute_force"]))


MODES = {
    "irradiance": ([], {}),
    "unshadowed": (["--samples", 16], dict(samples=16)),
    "shadowed": (["--samples", 32], dict(samples=32)),
    "interreflected": (["--samples", 16, "--bounces", 1, "--albedo", "0.8,0.6,0.5"], dict(samples=16, bounces=1, albedo=(0.8, 0.6, 0.5))),
    "glossy": (["--samples", 16, "--lmax", 3, "--phong", 8, "--kd", 0.3, "--ks", 0.7], dict(samples=16, lmax=3, phong=8, kd=0.3, ks=0.7)),
    "reference": (["--spp", 4, "--bounces", 1], dict(spp=4, bounces=1)),
    "shrm": (["--brdf", "phong:s=16"], dict(brdf="phong:s=16")),
}


@pytest.mark.parametrize("mode", sorted(MODES))
def test_render_is_bit_identical_to_the_cli(cli, bunny, probe, tmp_path, mode):
    args, kw = MODES[mode]
    out = tmp_path / "cli.pfm"
    cli.run("render", bunny, "--light", probe, "--mode", mode, "--size", "64x48", *args, "-q", "-o", out)
    img = shlight.render(str(bunny), str(probe), mode, size=SIZE, **kw)
    assert img.dtype == np.float32 and img.shape == (48, 64, 3)
    assert np.array_equal(img, read_pfm(out))


def test_render_options_and_inputs_match_the_cli(cli, bunny, probe, light, tmp_path):
    lj, c = light
    mesh = shlight.Mesh.load(bunny)
    cam = "0.05,0.2,0.4,-0.02,0.1,0,0,1,0,35"
    # Camera, rotated light, black background, coefficients as the light, a Mesh object.
    out = tmp_path / "a.pfm"
    cov = tmp_path / "cov.pfm"
    cli.run("render", bunny, "--light", lj, "--mode", "shadowed", "--samples", 16, "--size", "40x30", "--camera", cam,
            "--rotate", "axis-angle:0,1,0,60", "--background", "black", "--albedo", 0.7, "--coverage", cov, "-q", "-o", out)
    img, info = shlight.render(mesh, c, "shadowed", samples=16, size="40x30", camera=cam, rotate_light="axis-angle:0,1,0,60",
                               background="black", albedo=0.7, return_info=True)
    assert np.array_equal(img, read_pfm(out))
    assert np.array_equal(info["coverage"], read_pfm(cov)[..., 0] > 0.5)
    assert info["camera"] == cam and info["light_lmax"] == 4
    # The transfer baked on the fly, given back as prt= (object or file), renders the same.
    t = info["transfer"]
    p = tmp_path / "t.prt"
    t.save(p)
    for prt in (t, str(p)):
        again = shlight.render(mesh, c, "shadowed", size="40x30", camera=cam, rotate_light="axis-angle:0,1,0,60", background="black", prt=prt)
        assert np.array_equal(again, img)
    # The transfer fixed the bake's albedo and samples: given again, they are refused.
    for kw in ({"albedo": 0.7}, {"samples": 16}):
        with pytest.raises(ValueError, match="shape.? a bake"):
            shlight.render(mesh, c, "shadowed", size=8, prt=t, **kw)
    # The camera as ten numbers, SH background.
    out = tmp_path / "b.pfm"
    cli.run("render", bunny, "--light", probe, "--mode", "irradiance", "--size", 24, "--camera", cam, "--background", "sh", "-q", "-o", out)
    img = shlight.render(mesh, str(probe), "irradiance", size=24, camera=[float(x) for x in cam.split(",")], background="sh")
    assert np.array_equal(img, read_pfm(out))
    # A prebuilt reflection map, rotated at look-up.
    sp = tmp_path / "m.shrm"
    cli.run("shrm", "build", probe, "--brdf", "phong:s=8", "-o", sp)
    out = tmp_path / "c.pfm"
    cli.run("render", bunny, "--light", probe, "--mode", "shrm", "--shrm", sp, "--rotate", "quaternion:0.9,0,0.3,0.1", "--size", 32, "-q", "-o", out)
    for s in (str(sp), shlight.Shrm.load(sp)):
        img = shlight.render(mesh, str(probe), "shrm", shrm=s, rotate_light="quaternion:0.9,0,0.3,0.1", size=32)
        assert np.array_equal(img, read_pfm(out))


def test_reference_render_is_deterministic_on_any_thread_count_and_reports_progress(bunny, probe):
    calls = []
    a = shlight.render(str(bunny), str(probe), "reference", size=24, spp=2, threads=1, progress=lambda s, d, n: calls.append((s, d, n)))
    b = shlight.render(str(bunny), str(probe), "reference", size=24, spp=2, threads=2)
    assert np.array_equal(a, b)
    c = shlight.render(str(bunny), str(probe), "reference", size=24, spp=2, seed=5)
    assert not np.array_equal(a, c)
    pt = [d for s, d, n in calls if s == "path tracing"]
    assert pt and pt == sorted(pt) and calls[-1][1] == calls[-1][2] > 0


def test_compare_matches_the_cli(cli, bunny, probe, tmp_path):
    a, b = tmp_path / "a.pfm", tmp_path / "b.pfm"
    cov = tmp_path / "cov.pfm"
    cli.run("render", bunny, "--light", probe, "--mode", "shadowed", "--samples", 16, "--size", 40, "--background", "black", "--coverage", cov, "-q", "-o", a)
    cli.run("render", bunny, "--light", probe, "--mode", "reference", "--spp", 4, "--size", 40, "--background", "black", "-q", "-o", b)
    ia, ib = read_pfm(a), read_pfm(b)
    for extra, kw in [([], {}), (["--mask", "all", "--range", 0.2], dict(mask="all", range=0.2)), (["--mask", cov], dict(mask=read_pfm(cov)))]:
        heat = tmp_path / "heat.pfm"
        ref = cli.json("compare", a, b, *extra, "-o", heat)
        hm, stats = shlight.compare(ia, ib, **kw)
        for k, v in stats.items():
            assert v == ref[k], k
        assert hm.dtype == np.float32 and hm.shape[0] == 40 and hm.shape[1] > 40
        assert np.array_equal(hm, read_pfm(heat))
    # Files and a bool coverage mask work too.
    hm2, stats2 = shlight.compare(str(a), str(b), mask=read_pfm(cov)[..., 0] > 0.5)
    assert stats2 == shlight.compare(ia, ib, mask=read_pfm(cov))[1]
    # Identical images: no error, PSNR None.
    _, same = shlight.compare(ia, ia)
    assert same["mean_rel_error"] == 0.0 and same["psnr_db"] is None


def test_render_view_presets_match_the_cli(cli, bunny, light, tmp_path):
    """view= frames the bounding box from a named side, as `shlight render --view` (the same
    image, the same printed camera); "front" is the default framing; view= with camera= is a
    ValueError."""
    lj, c = light
    for view in ["back", "top", "three-quarter"]:
        out = tmp_path / f"{view}.pfm"
        r = cli.run("render", bunny, "--light", lj, "--mode", "irradiance", "--size", "24x16", "--view", view, "-o", out)
        img, info = shlight.render(bunny, c, "irradiance", size="24x16", view=view, return_info=True)
        assert np.array_equal(img, read_pfm(out)), view
        assert f"camera: --view {view}: --camera {info['camera']}" in r.stderr
    front, fi = shlight.render(bunny, c, "irradiance", size="24x16", view="front", return_info=True)
    default, di = shlight.render(bunny, c, "irradiance", size="24x16", return_info=True)
    assert fi["camera"] == di["camera"] and np.array_equal(front, default)
    with pytest.raises(ValueError, match="camera and view"):
        shlight.render(bunny, c, "irradiance", size=8, view="back", camera="0,0,5,0,0,0,0,1,0,30")
    with pytest.raises(ValueError, match="three-quarter"):
        shlight.render(bunny, c, "irradiance", size=8, view="side")
