"""The SH math bindings against the shlight command line on the same inputs (bit for bit: both
run the same Rust code), closed forms, and their argument checks."""
import json
import math
import pickle

import numpy as np
import pytest

import shlight

PROBE = "probes/probulator_grace_latlong.hdr"  # small lat-long probe (fast to project)


def write_coeffs(path, c, quantity="radiance"):
    c = np.asarray(c, dtype=np.float64)
    if c.ndim == 1:
        c = c[:, None]
    lmax = int(round(math.sqrt(c.shape[0]))) - 1
    path.write_text(json.dumps({
        "format": "shlight-coeffs", "version": 1, "lmax": lmax, "channels": c.shape[1],
        "convention": "real-sh-no-condon-shortley", "frame": "right-handed-y-up",
        "quantity": quantity, "coefficients": c.tolist()}))
    return path


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    """Random RGB radiance coefficients (lmax 6) in a coefficient file."""
    rng = np.random.default_rng(11)
    c = rng.normal(size=(49, 3))
    c[0] += 10.0
    return c, write_coeffs(tmp_path_factory.mktemp("sh") / "env.json", c)


@pytest.fixture(scope="module")
def probe_coeffs(data, cli):
    """The small probe projected by the CLI at lmax 8, unwindowed."""
    return np.array(cli.json("project", data / PROBE, "--lmax", 8)["coefficients"])


SPECS = [("axis-angle", "0,1,0,90"), ("axis-angle", "1,-2,0.5,-33.3"), ("euler-zyz", "30,45,10"),
         ("quaternion", "0.9,0.1,-0.3,0.2"), ("matrix", "-1,0,0,0,1,0,0,0,-1"), ("matrix", "0,-1,0,1,0,0,0,0,1")]


@pytest.mark.parametrize("kind,values", SPECS)
def test_rotate_and_rotation_equal_the_cli(env, cli, kind, values):
    c, path = env
    out = cli.json("rotate", "--coeffs", path, f"--{kind}={values}")
    want = np.array(out["coefficients"])
    spec = f"{kind}:{values}"
    m = shlight.rotation_matrix(spec)
    assert np.array_equal(m, np.array(out["rotation_applied"]))
    assert np.array_equal(shlight.rotate(c, spec), want)
    assert np.array_equal(shlight.rotate(c, m), want)
    r = shlight.Rotation(spec, 6)
    assert np.array_equal(r.apply(c), want)
    assert np.array_equal(shlight.rotate(c, r), want)
    assert np.array_equal(shlight.Rotation(m, 8).apply(c), want)  # a larger lmax: same bands
    # One channel, one-dimensional in and out.
    assert np.array_equal(shlight.rotate(c[:, 1], spec), want[:, 1])
    assert shlight.rotate(c[:, 1], spec).shape == (49,)


def test_rotation_constructors_match_the_specs():
    assert np.array_equal(shlight.axis_angle_matrix([1, -2, 0.5], -33.3), shlight.rotation_matrix("axis:1,-2,0.5,-33.3"))
    assert np.array_equal(shlight.euler_zyz_matrix(30, 45, 10), shlight.rotation_matrix("zyz:30,45,10"))
    assert np.array_equal(shlight.quaternion_matrix([0.9, 0.1, -0.3, 0.2]), shlight.rotation_matrix("quat:0.9,0.1,-0.3,0.2"))
    # Closed forms: 90 degrees about +y takes +z to +x (right-hand rule); a light at d moves to R d.
    m = shlight.axis_angle_matrix([0, 1, 0], 90)
    np.testing.assert_allclose(m @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(shlight.euler_zyz_matrix(90, 0, 0) @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    h = math.sqrt(0.5)
    np.testing.assert_allclose(shlight.quaternion_matrix([h, 0, h, 0]), m, atol=1e-15)
    # A directional light rotated is the light at the rotated direction.
    d = np.array([0.3, 0.5, -0.8])
    d /= np.linalg.norm(d)
    rot = shlight.rotate(shlight.directional_light(d, 1.0, 5), m)
    np.testing.assert_allclose(rot, shlight.directional_light(m @ d, 1.0, 5), atol=1e-13)


def test_rotation_object_inverse_band_repr_pickle():
    r = shlight.Rotation("euler-zyz:10,70,-20", 5)
    assert r.lmax == 5
    assert np.array_equal(r.inverse().matrix, r.matrix.T)
    c = np.random.default_rng(1).normal(size=(36, 2))
    np.testing.assert_allclose(r.inverse().apply(r.apply(c)), c, atol=1e-13)
    b = r.band(2)
    assert b.shape == (5, 5)
    np.testing.assert_allclose(b @ b.T, np.eye(5), atol=1e-14)
    np.testing.assert_allclose(r.apply(c)[4:9], b @ c[4:9], atol=1e-15)
    text = repr(r)
    assert text.startswith("Rotation([[") and text.endswith("], lmax=5)") and "array" not in text
    back = eval(text, {"Rotation": shlight.Rotation})
    assert np.array_equal(back.matrix, r.matrix) and back.lmax == 5
    p = pickle.loads(pickle.dumps(r))
    assert np.array_equal(p.apply(c), r.apply(c))
    with pytest.raises(ValueError, match="lmax 6 is out of range"):
        r.band(6)


@pytest.mark.parametrize("flag,value", [("axis-angle", "0,0,0,10"), ("euler-zyz", "1,2"), ("quaternion", "0,0,0,0"),
                                        ("matrix", "1,0,0,0,1,0,0,0,-1"), ("matrix", "2,0,0,0,1,0,0,0,1"),
                                        ("axis-angle", "1,x,0,3"), ("euler-zyz", "1,inf,2")])
def test_bad_rotation_specs_raise_the_cli_message(env, cli, flag, value):
    _, path = env
    r = cli.run("rotate", "--coeffs", path, f"--{flag}={value}", check=False)
    assert r.returncode != 0
    with pytest.raises(ValueError) as e:
        shlight.rotation_matrix(f"{flag}:{value}")
    assert str(e.value) in r.stderr
    with pytest.raises(ValueError):
        shlight.rotate(np.ones(4), f"{flag}:{value}")


def test_bad_rotation_inputs_raise():
    c = np.ones((9, 3))
    with pytest.raises(ValueError, match="expected KIND:VALUES"):
        shlight.rotate(c, "spin")
    with pytest.raises(ValueError, match="unknown kind 'spin'"):
        shlight.rotation_matrix("spin:1,2,3")
    with pytest.raises(ValueError, match="rotation: expected a 3x3 matrix"):
        shlight.rotate(c, np.eye(4))
    with pytest.raises(ValueError, match="not orthonormal"):
        shlight.rotate(c, np.eye(3) * 2)
    with pytest.raises(ValueError, match="reflection"):
        shlight.Rotation(np.diag([1.0, 1.0, -1.0]), 2)
    with pytest.raises(ValueError, match="NaN or infinite"):
        shlight.rotate(c, np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match=r"coeffs: 10 coefficients is not \(lmax\+1\)\*\*2"):
        shlight.rotate(np.ones(10), np.eye(3))
    with pytest.raises(ValueError, match=r"coeffs: element \[2, 1\] is NaN"):
        bad = c.copy()
        bad[2, 1] = np.nan
        shlight.rotate(bad, np.eye(3))
    with pytest.raises(ValueError, match="expected shape"):
        shlight.rotate(np.ones((9, 3, 1)), np.eye(3))
    with pytest.raises(TypeError, match="coeffs: cannot be read as an array of numbers"):
        shlight.rotate(["a", "b", "c", "d"], np.eye(3))
    with pytest.raises(ValueError, match="above the rotation's lmax 1"):
        shlight.Rotation(np.eye(3), 1).apply(c)
    with pytest.raises(ValueError, match="lmax 300 is out of range"):
        shlight.Rotation(np.eye(3), 300)
    with pytest.raises(ValueError, match="axis"):
        shlight.axis_angle_matrix([0, 0], 3)
    with pytest.raises(ValueError, match="cannot be normalized"):
        shlight.axis_angle_matrix([0, 0, 0], 3)
    with pytest.raises(ValueError, match="degrees must be finite"):
        shlight.axis_angle_matrix([0, 0, 1], math.inf)
    with pytest.raises(ValueError, match="finite and non-zero"):
        shlight.quaternion_matrix([0, 0, 0, 0])


@pytest.mark.parametrize("spec", ["hanning", "hanning:w=6", "lanczos:w=7.5", "sinc4", "gaussian:t=0.01",
                                  "laplacian", "laplacian:lambda=0.001", "none", "dering", "dering:family=hanning",
                                  "dering:family=sinc4"])
def test_window_equals_the_cli(data, cli, probe_coeffs, spec):
    out = cli.json("project", data / PROBE, "--lmax", 8, "--window", spec)
    want = np.array(out["coefficients"])
    assert np.array_equal(shlight.window(probe_coeffs, spec), want)
    if spec.startswith("dering"):
        family = spec.split("=")[1] if "=" in spec else "laplacian"
        c, rep = shlight.dering(probe_coeffs, family)
        assert np.array_equal(c, want)
        assert rep["window"] == out["window"]
        assert np.array_equal(shlight.window(probe_coeffs, rep["window"]), want)  # the spec round-trips
        assert len(rep["min_before"]) == 3 and min(rep["min_after"]) >= 0
        np.testing.assert_array_equal(rep["factors"], shlight.window_factors(rep["window"], 8))
    else:
        f = shlight.window_factors(spec, 8)
        bands = np.repeat(f, [2 * l + 1 for l in range(9)])
        assert np.array_equal(probe_coeffs * bands[:, None], want)


def test_window_factors_closed_forms():
    l = np.arange(7)
    np.testing.assert_allclose(shlight.window_factors("hanning:w=4", 6), np.where(l < 4, 0.5 * (1 + np.cos(np.pi * l / 4)), 0), atol=1e-16)
    np.testing.assert_array_equal(shlight.window_factors("hanning", 6), shlight.window_factors("hanning:w=7", 6))
    np.testing.assert_allclose(shlight.window_factors("gaussian:t=0.02", 6), np.exp(-0.02 * l * (l + 1)), rtol=1e-15)
    np.testing.assert_allclose(shlight.window_factors("laplacian:lambda=0.5", 6), 1 / (1 + 0.5 * l**2 * (l + 1) ** 2), rtol=1e-15)
    np.testing.assert_array_equal(shlight.window_factors("none", 3), np.ones(4))
    with pytest.raises(ValueError, match="deringing chooses its window from the coefficients"):
        shlight.window_factors("dering", 4)


def test_window_and_dering_errors():
    c = np.ones((9, 3))
    with pytest.raises(ValueError, match='bad window spec "bogus": unknown window'):
        shlight.window(c, "bogus")
    with pytest.raises(ValueError, match="must be finite and > 0"):
        shlight.window(c, "hanning:w=0")
    with pytest.raises(ValueError, match="takes the parameter w"):
        shlight.window_factors("hanning:t=3", 4)
    with pytest.raises(ValueError, match='unknown window family "box"'):
        shlight.dering(c, "box")
    neg = np.zeros(9)
    neg[0] = -1.0
    with pytest.raises(ValueError, match="window dering"):
        shlight.window(neg, "dering")
    with pytest.raises(ValueError):
        shlight.dering(neg)
    # Already non-negative: unchanged, window "none".
    flat = np.zeros(9)
    flat[0] = 1.0
    out, rep = shlight.dering(flat, "hanning")
    assert np.array_equal(out, flat) and rep["window"] == "none" and out.shape == (9,)


def test_irradiance_equals_the_cli(env, cli):
    c, path = env
    for lmax in [2, 4, 8]:
        out = cli.json("irradiance", path, "--lmax", lmax)
        e = shlight.irradiance(c, lmax)
        assert np.array_equal(e, np.array(out["coefficients"]))
        m = shlight.irradiance_quadratic_form(c)
        assert m.shape == (3, 4, 4)
        assert np.array_equal(m, np.array(out["quadratic_form"]["matrices"]))
    assert shlight.irradiance(c, 2).shape == (9, 3)
    assert shlight.irradiance(c[:, 0]).shape == (9,)
    assert shlight.irradiance_quadratic_form(c[:4, 0]).shape == (1, 4, 4)


def test_irradiance_closed_forms_and_quadratic_form():
    # Constant radiance 1: E = pi everywhere, so E_00 = pi * 2 sqrt(pi).
    one = np.zeros(9)
    one[0] = 2 * math.sqrt(math.pi)
    e = shlight.irradiance(one, 4)
    assert e[0] == pytest.approx(math.pi * 2 * math.sqrt(math.pi), rel=1e-15) and not e[1:].any()
    rng = np.random.default_rng(5)
    c = rng.normal(size=(16, 3))
    n = rng.normal(size=(50, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    sh = shlight.basis(n, 2) @ shlight.irradiance(c, 2)
    m = shlight.irradiance_quadratic_form(c)
    np.testing.assert_allclose(shlight.eval_quadratic(m, n), sh, atol=1e-12)
    nh = np.hstack([n, np.ones((50, 1))])
    np.testing.assert_allclose(np.einsum("ni,kij,nj->nk", nh, m, nh), sh, atol=1e-12)
    assert shlight.eval_quadratic(m[0], n).shape == (50,)
    assert shlight.eval_quadratic(m, n[0]).shape == (3,)
    assert isinstance(shlight.eval_quadratic(m[1], n[0]), float)
    with pytest.raises(ValueError, match=r"matrices: expected shape \(4, 4\)"):
        shlight.eval_quadratic(np.eye(3), n)
    with pytest.raises(ValueError, match="lmax 257 is out of range"):
        shlight.irradiance(c, 257)


def test_lights_equal_the_cli(cli):
    lmax = 6
    cases = [
        (["--directional", "0.3,1,0.2,5,4.5,4"], shlight.directional_light([0.3, 1, 0.2], [5, 4.5, 4], lmax)),
        (["--cone", "0,1,0,10,20,3,2,1"], shlight.cone_light([0, 1, 0], 10, 20, [3, 2, 1], lmax)),
        (["--cone", "1,1,0,15,15,2"], shlight.cone_light([1, 1, 0], 15, 15, [2, 2, 2], lmax)),
        (["--sphere", "0,10,-5,1,200,190,180"], shlight.sphere_light([0, 10, -5], 1, [200, 190, 180], lmax)),
        (["--hemisphere", "0.6,0.7,1.0,0.2,0.15,0.1"], shlight.hemisphere_light([0.6, 0.7, 1.0], [0.2, 0.15, 0.1], lmax)),
        (["--hemisphere", "0,0,1,2,1"], shlight.hemisphere_light(2, 1, lmax, up=[0, 0, 1])[:, None] * np.ones(3)),
        (["--hemisphere-linear", "1,0,0,0.6,0.7,1.0,0.2,0.15,0.1"],
         shlight.hemisphere_light([0.6, 0.7, 1.0], [0.2, 0.15, 0.1], lmax, up=[1, 0, 0], linear=True)),
    ]
    for args, got in cases:
        want = np.array(cli.json("light", "add", "--lmax", lmax, *args)["coefficients"])
        assert np.array_equal(got, want), args
    # Several lights at once are the sum.
    want = np.array(cli.json("light", "add", "--lmax", lmax, "--directional", "0.3,1,0.2,5,4.5,4", "--cone", "0,1,0,10,20,3,2,1")["coefficients"])
    assert np.array_equal(cases[0][1] + cases[1][1], want)


def test_light_shapes_and_closed_forms():
    d = shlight.directional_light([0, 0, 2], 3.0, 4)
    assert d.shape == (25,)
    np.testing.assert_allclose(d, 3.0 * shlight.basis(np.array([[0, 0, 1.0]]), 4)[0], atol=1e-15)
    assert shlight.directional_light([0, 0, 1], [3.0], 2).shape == (9, 1)
    # A hemisphere light of sky = ground = L is constant radiance L: c_00 = 2 sqrt(pi) L.
    h = shlight.hemisphere_light(0.5, 0.5, 3)
    assert h[0] == pytest.approx(0.5 * 2 * math.sqrt(math.pi), rel=1e-14) and np.abs(h[1:]).max() < 1e-15
    # A sphere light's power is L 2 pi (1 - cos alpha).
    s = shlight.sphere_light([0, 3, 4], 1, 2.0, 2)
    assert 2 * math.sqrt(math.pi) * s[0] == pytest.approx(2.0 * 2 * math.pi * (1 - math.sqrt(24) / 5), rel=1e-12)
    # Mixed scalar and per-channel hemisphere colours broadcast.
    assert shlight.hemisphere_light(1.0, [0.1, 0.2, 0.3], 2).shape == (9, 3)


def test_light_errors():
    with pytest.raises(ValueError, match="cone light needs 0 <= inner <= outer <= 180"):
        shlight.cone_light([0, 1, 0], 30, 20, 1.0, 4)
    with pytest.raises(ValueError, match="contains the origin"):
        shlight.sphere_light([0, 1, 0], 2, 1.0, 4)
    with pytest.raises(ValueError, match="cannot be normalized"):
        shlight.directional_light([0, 0, 0], 1.0, 4)
    with pytest.raises(ValueError, match=r"color: element \[0, 1\] is NaN"):
        shlight.directional_light([0, 0, 1], [1, np.nan, 1], 4)
    with pytest.raises(ValueError, match="expected 1 or 3 values"):
        shlight.hemisphere_light([1, 2, 3], [1, 2], 4)
    with pytest.raises(ValueError, match="direction: expected 3 numbers"):
        shlight.directional_light([0, 1], 1.0, 4)
    with pytest.raises(ValueError, match="lmax 999 is out of range"):
        shlight.directional_light([0, 0, 1], 1.0, 999)
    with pytest.raises(ValueError, match="color"):
        shlight.directional_light([0, 0, 1], [], 2)


def test_sh_product_is_the_pointwise_product():
    rng = np.random.default_rng(9)
    a = rng.normal(size=(9, 3))   # lmax 2
    b = rng.normal(size=16)       # lmax 3, one channel: multiplies every channel
    p = shlight.sh_product(a, b, 5)
    assert p.shape == (36, 3)
    n = rng.normal(size=(200, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    fa = shlight.basis(n, 2) @ a
    fb = shlight.basis(n, 3) @ b
    np.testing.assert_allclose(shlight.basis(n, 5) @ p, fa * fb[:, None], atol=1e-12)
    # Multiplying by the constant 1 (c_00 = 2 sqrt(pi)) changes nothing.
    one = np.zeros(16)
    one[0] = 2 * math.sqrt(math.pi)
    np.testing.assert_allclose(shlight.sh_product(one, b), b, atol=1e-14)
    assert shlight.sh_product(one, b).shape == (16,)
    assert shlight.sh_product(a, a).shape == (9, 3)  # default: max of the two lmax
    with pytest.raises(ValueError, match="cannot multiply SH functions with 3 and 2 channels"):
        shlight.sh_product(a, np.ones((9, 2)))
    with pytest.raises(ValueError):
        shlight.sh_product(a, b, 40)
