"""Bad input through Python raises a clear exception (the right type, a message naming the input)
and never takes the interpreter down: wrong shapes and dtypes, non-contiguous arrays, NaN,
missing and corrupt files, bad option values; Ctrl-C and raising progress callbacks stop long
calls."""
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import shlight

@pytest.fixture(scope="module")
def mesh(data):
    return shlight.Mesh.load(data / "meshes" / "bun_zipper_res4.ply")


@pytest.fixture(scope="module")
def prt(mesh):
    return shlight.bake_prt(mesh, lmax=2, samples=16, glossy=True)


@pytest.fixture(scope="module")
def coeffs():
    c = np.zeros((9, 3))
    c[0] = 2 * np.sqrt(np.pi)
    return c


@pytest.fixture(scope="module")
def shrm(coeffs):
    return shlight.shrm_build(coeffs, "phong:s=8", lmax=2, view_lmax=0, size=8)


def test_mesh_arrays_are_checked(mesh):
    p, t = mesh.positions, mesh.triangles
    with pytest.raises(TypeError, match="positions: expected a float32"):
        shlight.Mesh(p.astype(np.float64), t)
    with pytest.raises(TypeError, match="triangles: expected a uint32"):
        shlight.Mesh(p, t.astype(np.int64))
    with pytest.raises(TypeError, match="positions"):
        shlight.Mesh(p.tolist(), t)
    with pytest.raises(ValueError, match=r"positions: expected shape \(N, 3\)"):
        shlight.Mesh(np.ascontiguousarray(p[:, :2]), t)
    with pytest.raises(ValueError, match="C-contiguous"):
        shlight.Mesh(np.asfortranarray(p), t)
    with pytest.raises(ValueError, match="C-contiguous"):
        shlight.Mesh(np.repeat(p, 2, axis=0)[::2], t)
    bad = p.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"positions: element \[3, 1\] is NaN"):
        shlight.Mesh(bad, t)
    bad = p.copy()
    bad[0, 0] = np.inf
    with pytest.raises(ValueError, match="positions"):
        shlight.Mesh(bad, t)
    out = t.copy()
    out[5, 2] = 10_000
    with pytest.raises(ValueError, match="triangle 5 uses vertex index 10000"):
        shlight.Mesh(p, out)
    with pytest.raises(ValueError, match="albedo: 3 rows for 453 vertices"):
        shlight.Mesh(p, t, albedo=np.ones((3, 3), np.float32))
    with pytest.raises(ValueError, match="no triangles"):
        shlight.Mesh(p, np.zeros((0, 3), np.uint32))
    with pytest.raises(ValueError, match="not a pickled shlight mesh"):
        shlight.Mesh.from_bytes(mesh.to_bytes()[:-4])


def test_relight_inputs_are_checked(mesh, prt, coeffs):
    with pytest.raises(ValueError, match=r"10 coefficients is not \(lmax\+1\)\*\*2"):
        prt.relight(np.zeros(10))
    nan = coeffs.copy()
    nan[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"light: element \[2, 1\] is NaN"):
        prt.relight(nan)
    with pytest.raises(ValueError, match="the transfer needs lmax 2"):
        prt.relight(coeffs[:4])
    rgb = shlight.bake_prt(mesh, lmax=1, samples=4, albedo=[0.5, 0.6, 0.7])
    with pytest.raises(ValueError, match="the light has 2 channels but the transfer has 3"):
        rgb.relight(np.zeros((4, 2)))
    with pytest.raises(TypeError, match="light"):
        prt.relight(object())
    with pytest.raises(ValueError, match="not orthonormal"):
        prt.relight(coeffs, np.eye(3) * 2)
    with pytest.raises(ValueError, match="3x3"):
        prt.relight(coeffs, np.eye(4))
    with pytest.raises(ValueError, match="unknown kind 'spin'"):
        prt.relight(coeffs, "spin:1,2")
    with pytest.raises(ValueError, match="rotation"):
        prt.relight(coeffs, "axis-angle:0,0,0,20")
    with pytest.raises(ValueError, match="view: the view direction"):
        prt.relight(coeffs, view=[0, 0, 0])
    with pytest.raises(ValueError, match="view: expected 3 numbers"):
        prt.relight(coeffs, view=[0, 0])
    with pytest.raises(ValueError, match="phong"):
        prt.relight(coeffs, view=[0, 0, 1], phong=-3)
    with pytest.raises(ValueError, match="no glossy matrices"):
        rgb.relight(coeffs, view=[0, 0, 1])
    with pytest.raises(ValueError, match="no glossy matrices"):
        shlight.Relighter(rgb).relight(coeffs, view=[0, 0, 1])


def test_direction_arrays_are_checked(shrm):
    ok = np.tile(np.float32([0, 0, 1]), (2, 1))
    with pytest.raises(ValueError, match="normals: row 0: direction"):
        shrm.eval(np.zeros((2, 3), np.float32), ok)
    bad = ok.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match="views: row 1"):
        shrm.eval(ok, bad)
    with pytest.raises(ValueError, match=r"normals: expected shape \(N, 3\)"):
        shrm.eval(np.ones((2, 2), np.float32), ok)
    with pytest.raises(TypeError, match="float32 or float64"):
        shrm.eval(ok.astype(np.float16), ok)
    with pytest.raises(ValueError, match="C-contiguous"):
        shrm.eval(np.ones((2, 6), np.float32)[:, ::2], ok)
    with pytest.raises(ValueError, match="one view per normal"):
        shrm.eval(ok, np.ones((3, 3), np.float32))
    with pytest.raises(TypeError, match="shrm: expected a Shrm"):
        shlight.shrm_eval(42, ok, ok)


def test_missing_files_raise_file_not_found(tmp_path, mesh, prt, coeffs):
    gone = tmp_path / "gone"
    with pytest.raises(FileNotFoundError, match="gone.ply"):
        shlight.Mesh.load(gone.with_suffix(".ply"))
    with pytest.raises(FileNotFoundError, match="gone.prt"):
        shlight.Transfer.load(gone.with_suffix(".prt"))
    with pytest.raises(FileNotFoundError, match="gone.shrm"):
        shlight.Shrm.load(gone.with_suffix(".shrm"))
    with pytest.raises(FileNotFoundError, match="gone.cpca"):
        shlight.Cpca.load(gone.with_suffix(".cpca"))
    with pytest.raises(FileNotFoundError, match="gone.json"):
        prt.relight(str(gone.with_suffix(".json")))
    with pytest.raises(FileNotFoundError, match="gone.ply: no such mesh file"):
        shlight.render(str(gone.with_suffix(".ply")), coeffs, "irradiance", size=8)
    with pytest.raises(FileNotFoundError, match="gone.hdr: no such light file"):
        shlight.render(mesh, str(gone.with_suffix(".hdr")), "irradiance", size=8)
    with pytest.raises(FileNotFoundError, match="gone.hdr"):
        shlight.shrm_build(str(gone.with_suffix(".hdr")), "phong:s=8")
    with pytest.raises(FileNotFoundError, match="gone.pfm"):
        shlight.compare(str(gone.with_suffix(".pfm")), str(gone.with_suffix(".pfm")))
    with pytest.raises(FileNotFoundError, match="gone.prt"):
        shlight.render(mesh, coeffs, "shadowed", prt=str(gone.with_suffix(".prt")), size=8)
    img = np.ones((4, 4, 3), np.float32)
    with pytest.raises(FileNotFoundError, match="gone.png"):
        shlight.compare(img, img, mask=str(gone.with_suffix(".png")))


def test_corrupt_files_raise_value_error_naming_the_file(tmp_path, data, prt, shrm):
    def write(name, b):
        p = tmp_path / name
        p.write_bytes(b)
        return p

    b = prt.to_bytes()
    cases = [
        (shlight.Transfer.load, write("trunc.prt", b[:1000]), "truncated"),
        (shlight.Transfer.load, write("flip.prt", b[:5000] + bytes([b[5000] ^ 1]) + b[5001:]), "corrupt"),
        (shlight.Transfer.load, write("junk.prt", b"hello"), "shorter than"),
        (shlight.Shrm.load, write("trunc.shrm", shrm.to_bytes()[:100]), "truncated"),
        (shlight.Shrm.load, write("flip.shrm", shrm.to_bytes()[:-12] + b"\0\0\0\0" + shrm.to_bytes()[-8:]), "checksum"),
        (shlight.Shrm.load, write("junk.shrm", b"SHLTSHRM" + b"\0" * 20), "version"),
        (shlight.Cpca.load, write("junk.cpca", b"nothing here"), "not a shlight .cpca"),
    ]
    ply = (data / "meshes" / "bun_zipper_res4.ply").read_bytes()
    cases += [
        (shlight.Mesh.load, write("trunc.ply", ply[: len(ply) // 2]), "truncated"),
        (shlight.Mesh.load, write("junk.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n"), "x, y or z"),
        (shlight.Mesh.load, write("junk.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 7\n"), "junk.obj"),
    ]
    for load, path, words in cases:
        with pytest.raises(ValueError) as e:
            load(path)
        assert str(path) in str(e.value) and words in str(e.value), (path, str(e.value))
    hdr = (data / "probes" / "probulator_grace_latlong.hdr").read_bytes()
    bad_map = write("trunc.hdr", hdr[: len(hdr) // 3])
    with pytest.raises(ValueError, match="trunc.hdr"):
        shlight.shrm_build(str(bad_map), "phong:s=8")
    with pytest.raises(ValueError, match="not valid JSON"):
        prt.relight(str(write("bad.json", b"{ not json")))


def test_bad_option_values(mesh, prt, coeffs, shrm):
    bad = [
        (lambda: shlight.BakeOptions(mode="foo"), "mode: unknown mode 'foo'"),
        (lambda: shlight.BakeOptions(lmax=17), "lmax 17 is out of range"),
        (lambda: shlight.BakeOptions(lmax=9, glossy=True), "glossy transfer matrices"),
        (lambda: shlight.BakeOptions(albedo=2.0), r"albedo 2 is outside \[0, 1\]"),
        (lambda: shlight.BakeOptions(albedo=[0.5, 0.5]), "1 or 3 values"),
        (lambda: shlight.BakeOptions(samples=0), "out of range"),
        (lambda: shlight.BakeOptions(offset=float("nan")), "ray offset"),
        (lambda: shlight.BakeOptions(bounces=2), "needs mode='interreflected'"),
        (lambda: shlight.BakeOptions(backend="optix"), "backend 'optix'"),
        (lambda: shlight.bake_prt(mesh, lmax=17), "lmax 17"),
        (lambda: shlight.bake_prt(mesh, shlight.BakeOptions(), lmax=2), "not both"),
        (lambda: shlight.render(mesh, coeffs, "foo"), "mode 'foo': expected one of"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", size=0), "at least 1x1"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", size="12xq"), "not a whole number"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", albedo=2.0), r"outside \[0, 1\]"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", spp=3), "for mode 'reference'"),
        (lambda: shlight.render(mesh, coeffs, "reference", spp=0), "spp must be at least 1"),
        (lambda: shlight.render(mesh, coeffs, "reference", sampling="magic"), "sampling 'magic'"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", camera="1,2,3"), "10 comma-separated numbers"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", camera=[0, 0, 1, 0, 0, 1, 0, 1, 0, 30]), "same point"),
        (lambda: shlight.render(mesh, coeffs, "shadowed", background="white"), "background 'white'"),
        (lambda: shlight.render(mesh, coeffs, "irradiance", lmax=300), "lmax 300 is out of range"),
        (lambda: shlight.render(mesh, coeffs, "shrm", brdf="phong:s=8", shrm=shrm), "not both"),
        (lambda: shlight.render(mesh, coeffs, "unshadowed", prt=prt), "holds shadowed transfer"),
        (lambda: shlight.render(mesh, coeffs, "glossy", prt=prt, lmax=3), "differs from the transfer's lmax 2"),
        (lambda: shlight.render(shlight.Mesh(mesh.positions * 2, mesh.triangles), coeffs, "shadowed", prt=prt), "does not match"),
        (lambda: shlight.shrm_build(coeffs, "foo"), "unknown BRDF 'foo'"),
        (lambda: shlight.shrm_build(coeffs, "phong:s=8", epsilon=2), "epsilon 2"),
        (lambda: shlight.shrm_build(coeffs, "phong:s=8", size=1), "size 1 is out of range"),
        (lambda: shlight.shrm_build(coeffs, "phong:s=8", lmax=8, view_lmax=16, size=4096), "more than max_mib"),
        (lambda: shlight.shrm_build(coeffs, "phong:s=8", reference=True), "needs an environment map"),
        (lambda: shlight.compress(prt, 0, 4), "at least 1"),
        (lambda: shlight.compress(prt, 4, 10_000), "exceeds the matrix dimension"),
        (lambda: shlight.compare(np.zeros((4, 4, 3), np.float32), np.zeros((4, 5, 3), np.float32)), "sizes differ"),
        (lambda: shlight.compare(np.zeros((4, 4, 3), np.float32), np.zeros((4, 4, 3), np.float32)), "no pixels"),
        (lambda: shlight.compare(np.ones((4, 4, 3), np.float32), np.ones((4, 4, 3), np.float32), range=-1), "positive fraction"),
        (lambda: shlight.bake_prt(mesh, lmax=1, samples=4, threads=0), "threads=0"),
    ]
    for call, words in bad:
        with pytest.raises(ValueError, match=words):
            call()
    with pytest.raises(TypeError, match="float32"):
        shlight.compare(np.zeros((4, 4, 3)), np.zeros((4, 4, 3), np.float32))


def run_child(code):
    """Start `code` in a fresh interpreter that imports the same shlight as this one (the code
    prints STARTED before its long call)."""
    here = os.path.dirname(os.path.dirname(os.path.abspath(shlight.__file__)))
    env = dict(os.environ, PYTHONPATH=here + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


CHILD_SIGINT = """
import sys, time, shlight
m = shlight.Mesh.load(sys.argv[1] if len(sys.argv) > 1 else {mesh!r})
{setup}
print("STARTED", flush=True)
t0 = time.monotonic()
try:
    {call}
    print("FINISHED")
except KeyboardInterrupt:
    print("INTERRUPTED %.3f" % (time.monotonic() - t0))
t = shlight.bake_prt(m, lmax=1, samples=4, threads=1)
print("STILL USABLE", t.vertex_count, flush=True)
"""


@pytest.mark.parametrize(
    "setup,call",
    [
        ("", "shlight.bake_prt(m, lmax=6, samples=1 << 16, threads=1)"),
        ("", "shlight.render(m, {light!r}, 'reference', size=256, spp=4096, threads=1)"),
        # Clustered PCA of 8171 glossy matrices of 625 values into 1024 clusters: minutes.
        ("g = shlight.bake_prt(m, lmax=4, samples=16, glossy=True, glossy_samples=16)",
         "shlight.compress(g, clusters=1024, pca=16, iterations=500, threads=1)"),
        # A per-texel projection of the 1500x1500 probe at lmax 140 (19,881 functions per texel):
        # about 20 s on one core here.
        ("", "shlight.project_file({probe!r}, 140, method='per-texel', threads=1)"),
    ],
    ids=["bake", "path-tracer", "cpca", "projection"],
)
def test_ctrl_c_interrupts_a_long_call_promptly(data, setup, call):
    import time

    mesh = str(data / "meshes" / "bun_zipper_res2.ply")
    light = str(data / "probes" / "probulator_grace_latlong.hdr")
    probe = str(data / "probes" / "grace_probe.hdr")
    code = CHILD_SIGINT.format(mesh=mesh, setup=setup, call=call.format(light=light, probe=probe))
    p = run_child(code)
    try:
        assert p.stdout.readline().strip() == "STARTED"
        time.sleep(0.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    lines = out.split("\n")
    assert lines[0].startswith("INTERRUPTED"), (out, err)
    # The work would take minutes; the interrupt lands within a few seconds of the signal.
    assert float(lines[0].split()[1]) < 0.5 + 5.0, out
    assert lines[1] == "STILL USABLE 8171", out


class Stop(Exception):
    pass


def test_a_raising_progress_callback_stops_the_call_with_its_exception(data, mesh):
    big = shlight.Mesh.load(data / "meshes" / "bun_zipper_res2.ply")
    seen = []

    def cb(stage, done, total):
        seen.append((stage, done, total))
        raise Stop("enough")

    # A bake of minutes stops at the first report (about 50 ms in).
    with pytest.raises(Stop, match="enough"):
        shlight.bake_prt(big, lmax=6, samples=1 << 16, threads=1, progress=cb)
    assert len(seen) == 1
    with pytest.raises(Stop):
        shlight.render(big, str(data / "probes" / "probulator_grace_latlong.hdr"), "reference", size=256, spp=4096, threads=1, progress=cb)
    # Short calls that finish before the first report still raise it (from the final report).
    with pytest.raises(Stop):
        shlight.bake_prt(mesh, lmax=1, samples=4, progress=cb)
    # And the module is fine afterwards.
    assert shlight.bake_prt(mesh, lmax=1, samples=4).vertex_count == 453


def test_progress_counts_increase_to_the_total(mesh):
    calls = []
    shlight.bake_prt(mesh, lmax=4, samples=256, mode="interreflected", bounces=2, glossy=True, threads=1, progress=lambda *a: calls.append(a))
    assert calls
    by_stage = {}
    for stage, done, total in calls:
        assert 0 <= done <= total
        by_stage.setdefault(stage, []).append(done)
    assert all(v == sorted(v) for v in by_stage.values()), by_stage
    assert calls[-1][1] == calls[-1][2]


def test_panic_guard():
    pytest.skip("no input found that makes the library panic: every bad input checked here raises a Python exception")
