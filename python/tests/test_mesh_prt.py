"""Meshes, PRT bakes, relighting, CPCA and the PRT GLB against the ``shlight`` CLI on the same
inputs (the same Rust code: bit-identical results), plus pickling and determinism."""
import json
import pickle
import struct

import numpy as np
import pytest

import shlight

SPEC = "axis-angle:0,1,0,90"


@pytest.fixture(scope="module")
def bunny(data):
    return data / "meshes" / "bun_zipper_res4.ply"


@pytest.fixture(scope="module")
def mesh(bunny):
    return shlight.Mesh.load(bunny)


@pytest.fixture(scope="module")
def light(cli, data, tmp_path_factory):
    """Radiance coefficients (lmax 6, RGB) of a small probe: the file and its array."""
    p = tmp_path_factory.mktemp("light") / "grace6.json"
    cli.run("project", data / "probes" / "probulator_grace_latlong.hdr", "--lmax", 6, "-o", p)
    return p, np.array(json.loads(p.read_text())["coefficients"], dtype=np.float64)


@pytest.fixture(scope="module")
def glossy_prt(cli, bunny, tmp_path_factory):
    """A glossy bake by the CLI (lmax 3) and the same bake through Python."""
    p = tmp_path_factory.mktemp("prt") / "glossy.prt"
    cli.run("prt", "bake", bunny, "--lmax", 3, "--samples", 32, "--glossy", "-q", "-o", p)
    return p, shlight.Transfer.load(p)


BAKES = {
    "shadowed": (dict(lmax=4, samples=64), ["--lmax", 4, "--samples", 64]),
    "interreflected-rgb": (
        dict(lmax=3, mode="interreflected", bounces=2, samples=32, albedo=[0.8, 0.7, 0.6]),
        ["--lmax", 3, "--mode", "interreflected", "--bounces", 2, "--samples", 32, "--albedo", "0.8,0.7,0.6"],
    ),
    "glossy": (dict(lmax=3, samples=32, glossy=True, glossy_samples=48), ["--lmax", 3, "--samples", 32, "--glossy", "--glossy-samples", 48]),
    "unshadowed": (dict(lmax=2, mode="unshadowed"), ["--lmax", 2, "--mode", "unshadowed"]),
}


@pytest.mark.parametrize("name", sorted(BAKES))
def test_bake_is_byte_identical_to_the_cli(cli, bunny, mesh, tmp_path, name):
    kw, args = BAKES[name]
    out = tmp_path / "cli.prt"
    cli.run("prt", "bake", bunny, *args, "-q", "-o", out)
    t = shlight.bake_prt(mesh, **kw)
    assert t.to_bytes() == out.read_bytes()
    # The same through a BakeOptions object.
    assert shlight.bake_prt(mesh, shlight.BakeOptions(**kw)).to_bytes() == out.read_bytes()
    assert t.stats is not None and t.stats["total_seconds"] >= 0


def test_transfer_round_trips_and_header_matches_prt_info(cli, glossy_prt, tmp_path):
    path, t = glossy_prt
    assert t.to_bytes() == path.read_bytes()
    out = tmp_path / "copy.prt"
    t.save(out)
    assert out.read_bytes() == path.read_bytes()
    assert shlight.Transfer.load(out).to_bytes() == path.read_bytes()
    assert shlight.Transfer.from_bytes(path.read_bytes()).to_bytes() == path.read_bytes()
    info = cli.json("prt", "info", path)
    h = t.header
    for k in ["lmax", "mode", "bounces", "vertices", "triangles", "channels", "samples", "glossy_channels", "glossy_samples", "seed", "flags"]:
        assert h[k] == info[k], k
    assert f"{h['mesh_hash']:016x}" == info["mesh_hash"]
    assert (t.lmax, t.mode, t.vertex_count, t.channels) == (3, "shadowed", 453, 1)
    assert t.stats is None


def test_transfer_arrays_are_read_only_views_with_the_documented_shapes(glossy_prt, mesh):
    _, t = glossy_prt
    n = 16
    d, nrm, g = t.diffuse, t.normals, t.glossy
    assert d.shape == (453, 1, n) and d.dtype == np.float32
    assert nrm.shape == (453, 3) and nrm.dtype == np.float32
    assert g.shape == (453, 1, n, n) and g.dtype == np.float32
    for a in (d, nrm, g):
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[0] = 1.0
    # The file's bytes, in order: diffuse, normals, glossy after the 128-byte header, then (the
    # default two-sided bake) the back sides' diffuse block last (docs/formats.md).
    raw = np.frombuffer(t.to_bytes()[128:], dtype="<f4")
    assert np.array_equal(raw[: d.size], d.ravel())
    assert np.array_equal(raw[d.size : d.size + nrm.size], nrm.ravel())
    end = d.size + nrm.size + g.size
    assert np.array_equal(raw[d.size + nrm.size : end], g.ravel())
    assert t.backfaces == "two-sided" and raw.size == end + t.back_diffuse.size
    assert np.array_equal(raw[end:], t.back_diffuse.ravel())
    # Self-shadowed glossy matrices are symmetric; unit normals equal the mesh's.
    assert np.array_equal(g[7, 0], g[7, 0].T)
    assert np.allclose(np.linalg.norm(nrm, axis=1), 1.0, atol=1e-6)
    assert np.array_equal(nrm, mesh.normals)
    # A view keeps its Transfer alive.
    view = shlight.Transfer.from_bytes(t.to_bytes()).diffuse
    assert np.array_equal(view, d)
    no_glossy = shlight.bake_prt(mesh, lmax=1, samples=4)
    assert no_glossy.glossy is None


def test_mesh_arrays_info_and_hash(cli, bunny, mesh):
    assert mesh.positions.shape == (453, 3) and mesh.positions.dtype == np.float32
    assert mesh.triangles.shape == (948, 3) and mesh.triangles.dtype == np.uint32
    assert mesh.albedo is None and len(mesh) == 453 and not mesh.welded
    info = mesh.info()
    ref = cli.json("mesh", "info", bunny)
    for k in ["file", "format", "vertices", "triangles", "bounds", "normal_source", "albedo", "welded", "repairs", "ray_offset"]:
        assert info[k] == ref[k], k
    assert info["backend"]["name"] == ref["backend"]["name"]
    assert info["backend"]["available"] == ref["backend"]["available"]
    # The hash is the one a bake records.
    t = shlight.bake_prt(mesh, lmax=1, samples=4)
    assert mesh.hash == t.mesh_hash
    # From arrays: the same mesh (normals recomputed the same way), no file.
    m2 = shlight.Mesh(mesh.positions, mesh.triangles)
    assert m2.hash == mesh.hash and np.array_equal(m2.normals, mesh.normals)
    assert m2.info()["file"] is None and m2.info()["format"] is None


def test_pickling_round_trips(mesh, glossy_prt):
    _, t = glossy_prt
    m2 = pickle.loads(pickle.dumps(mesh))
    for a in ["positions", "normals", "triangles"]:
        assert np.array_equal(getattr(m2, a), getattr(mesh, a))
    assert m2.hash == mesh.hash and m2.normal_source == mesh.normal_source
    coloured = shlight.Mesh(mesh.positions, mesh.triangles, albedo=np.full((453, 3), 0.5, np.float32))
    assert np.array_equal(pickle.loads(pickle.dumps(coloured)).albedo, coloured.albedo)
    assert pickle.loads(pickle.dumps(t)).to_bytes() == t.to_bytes()
    o = shlight.BakeOptions(lmax=3, mode="interreflected", bounces=2, albedo=[0.8, 0.7, 0.6], offset=1e-4, seed=7, glossy=True, glossy_samples=9)
    o2 = pickle.loads(pickle.dumps(o))
    assert o2 == o and repr(o2) == repr(o) and hash(o2) == hash(o)
    # repr is Python syntax that rebuilds the same options.
    assert "glossy=True" in repr(o) and "Some(" not in repr(o)
    assert eval(repr(o), {"BakeOptions": shlight.BakeOptions}) == o
    assert o != shlight.BakeOptions()
    # A pickled mesh bakes the same bytes.
    assert shlight.bake_prt(m2, lmax=2, samples=16).to_bytes() == shlight.bake_prt(mesh, lmax=2, samples=16).to_bytes()


def test_same_seed_same_bytes_on_any_thread_count(mesh):
    kw = dict(lmax=3, mode="interreflected", bounces=1, samples=32, glossy=True)
    a = shlight.bake_prt(mesh, threads=1, **kw).to_bytes()
    b = shlight.bake_prt(mesh, threads=2, **kw).to_bytes()
    assert a == b
    assert shlight.bake_prt(mesh, threads=2, seed=2, **kw).to_bytes() != a


def test_relight_is_bit_identical_to_the_cli(cli, glossy_prt, light, tmp_path):
    path, t = glossy_prt
    lpath, c = light
    cases = [
        ([], dict()),
        (["--rotate", SPEC], dict(rotation=SPEC)),
        (["--view", "0,0,1", "--phong", 16], dict(view=[0, 0, 1], phong=16)),
        (["--view", "0.3,0.2,1", "--rotate", "euler-zyz:10,20,30"], dict(view=(0.3, 0.2, 1.0), rotation="euler-zyz:10,20,30")),
    ]
    r = shlight.Relighter(t)
    for k, (args, kw) in enumerate(cases):
        out = tmp_path / f"r{k}.npy"
        cli.run("prt", "relight", path, lpath, *args, "-o", out)
        want = np.load(out)
        got = t.relight(c, **kw)
        assert got.dtype == np.float32 and got.shape == want.shape == (453, 3)
        assert np.array_equal(got, want), args
        assert np.array_equal(t.relight(str(lpath), **kw), want)
        assert np.array_equal(r.relight(c, **kw), want)
    # A rotation matrix gives what the CLI's matrix: form gives (the same numbers exactly).
    m = shlight.Rotation(np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]), 1).matrix
    out = tmp_path / "m.npy"
    cli.run("prt", "relight", path, lpath, "--rotate", "matrix:" + ",".join(repr(float(x)) for x in m.ravel()), "-o", out)
    assert np.array_equal(t.relight(c, m), np.load(out))
    assert np.array_equal(t.relight(c, shlight.Rotation(m, 3)), np.load(out))
    # Rotating turns the result: not the unrotated one.
    assert not np.array_equal(t.relight(c, m), t.relight(c))


def test_relight_is_t_dot_l(glossy_prt, light):
    _, t = glossy_prt
    _, c = light
    grey = t.relight(c[:, :1])
    want = t.diffuse[:, 0, :].astype(np.float64) @ c[:16, 0]
    assert grey.shape == (453, 1)
    assert np.allclose(grey[:, 0], want, rtol=1e-5, atol=1e-6)
    # One-dimensional coefficients are one channel.
    assert np.array_equal(t.relight(c[:, 0].copy()), grey)


def test_relighter_under_a_turning_light_matches_one_shot_relights(glossy_prt, light):
    _, t = glossy_prt
    _, c = light
    r = shlight.Relighter(t)
    assert r.lmax == 3 and r.vertex_count == 453
    r2 = pickle.loads(pickle.dumps(r))
    assert np.array_equal(r2.relight(c, SPEC), r.relight(c, SPEC))
    for deg in range(0, 360, 45):
        spec = f"axis-angle:0,1,0,{deg}"
        assert np.array_equal(r.relight(c, spec), t.relight(c, spec))
        assert np.array_equal(r.relight(c, spec, view=[0, 0, 1]), t.relight(c, spec, view=[0, 0, 1]))


def test_compress_and_cpca_relight_match_the_cli(cli, glossy_prt, light, tmp_path):
    path, t = glossy_prt
    lpath, c = light
    out = tmp_path / "cli.cpca"
    report = cli.json("prt", "compress", path, "--clusters", 8, "--pca", 4, "-o", out)
    cp = shlight.compress(t, 8, 4)
    assert cp.to_bytes() == out.read_bytes()
    assert (cp.clusters, cp.pca, cp.lmax, cp.vertex_count, cp.glossy_channels, cp.mesh_hash) == (8, 4, 3, 453, 1, t.mesh_hash)
    assert cp.relative_sq_error == pytest.approx(report["rows"][0]["relative_sq_error"], rel=1e-6)
    assert cp.assignment.shape == (453, 1) and cp.assignment.dtype == np.uint32
    assert cp.weights.shape == (453, 1, 4) and cp.cluster_matrices.shape == (8, 5, 16, 16)
    loaded = shlight.Cpca.load(out)
    assert loaded.to_bytes() == out.read_bytes()
    assert pickle.loads(pickle.dumps(cp)).to_bytes() == cp.to_bytes()
    saved = tmp_path / "py.cpca"
    cp.save(saved)
    assert saved.read_bytes() == out.read_bytes()
    # The report with several counts.
    rep = cli.json("prt", "compress", path, "--clusters", "4,8", "--pca", "0,2,4")
    mine = shlight.compress_report(t, [4, 8], [0, 2, 4])
    assert mine["matrices"] == rep["matrices"] and mine["dimension"] == rep["dimension"]
    assert mine["rows"] == rep["rows"]
    # Relighting from the CPCA model.
    rel = tmp_path / "cpca.npy"
    cli.run("prt", "relight", path, lpath, "--view", "0,0,1", "--cpca", out, "-o", rel)
    assert np.array_equal(t.relight(c, view=[0, 0, 1], cpca=cp), np.load(rel))
    assert np.array_equal(shlight.Relighter(t, cpca=cp).relight(c, view=[0, 0, 1]), np.load(rel))
    with pytest.raises(ValueError, match="cpca needs view"):
        t.relight(c, cpca=cp)


def read_glb(b):
    magic, version, length = struct.unpack("<4sII", b[:12])
    assert magic == b"glTF" and version == 2 and length == len(b)
    clen, ctype = struct.unpack("<I4s", b[12:20])
    assert ctype == b"JSON"
    return json.loads(b[20 : 20 + clen])


def test_export_glb_matches_the_cli_and_is_readable(cli, glossy_prt, bunny, mesh, tmp_path):
    path, t = glossy_prt
    cp = shlight.compress(t, 4, 2)
    cpath = tmp_path / "m.cpca"
    cp.save(cpath)
    for extra, kw in [([], {}), (["--cpca", cpath], dict(cpca=cp))]:
        want = tmp_path / "cli.glb"
        cli.run("prt", "export", path, "--mesh", bunny, *extra, "-o", want)
        got = tmp_path / "py.glb"
        shlight.export_glb(t, mesh, got, **kw)
        assert got.read_bytes() == want.read_bytes()
        doc = read_glb(got.read_bytes())
        attrs = doc["meshes"][0]["primitives"][0]["attributes"]
        assert "_SH_T0" in attrs and "_SH_T3" in attrs and "POSITION" in attrs
        assert ("_SH_CPCA_CLUSTER" in attrs) == bool(kw)
    # A different mesh is refused, naming the check.
    other = shlight.Mesh(mesh.positions * 2, mesh.triangles)
    with pytest.raises(ValueError, match="does not match"):
        shlight.export_glb(t, other, tmp_path / "x.glb")
    with pytest.raises(ValueError, match=r"\.glb"):
        shlight.export_glb(t, mesh, tmp_path / "x.gltf")


def test_progress_reports_increasing_counts(mesh):
    calls = []
    shlight.bake_prt(mesh, lmax=3, samples=64, mode="interreflected", bounces=1, progress=lambda s, d, n: calls.append((s, d, n)), threads=1)
    assert calls, "progress was never called"
    stages = {}
    for s, d, n in calls:
        assert isinstance(s, str) and 0 <= d <= n or n == 0
        stages.setdefault(s, []).append(d)
    for s, ds in stages.items():
        assert ds == sorted(ds), s
    # The final call reports the last stage complete.
    s, d, n = calls[-1]
    assert d == n and n > 0


def test_write_radiance_matches_the_cli_outputs(cli, glossy_prt, light, bunny, mesh, tmp_path):
    path, t = glossy_prt
    lpath, c = light
    b = t.relight(c, SPEC)
    for ext in ["npy", "ply", "glb"]:
        want = tmp_path / f"cli.{ext}"
        cli.run("prt", "relight", path, lpath, "--rotate", SPEC, "--mesh", bunny, "-o", want)
        got = tmp_path / f"py.{ext}"
        shlight.write_radiance(got, b, mesh, transfer=t)
        assert got.read_bytes() == want.read_bytes(), ext
    assert np.array_equal(np.load(tmp_path / "py.npy"), b)
    with pytest.raises(ValueError, match="needs the mesh"):
        shlight.write_radiance(tmp_path / "x.ply", b)
    with pytest.raises(ValueError, match="does not match"):
        shlight.write_radiance(tmp_path / "x.ply", b, shlight.Mesh(mesh.positions * 2, mesh.triangles), transfer=t)
    with pytest.raises(ValueError, match=r"\.npy, \.ply or \.glb"):
        shlight.write_radiance(tmp_path / "x.txt", b)
