"""shlight.basis against scipy's complex spherical harmonics, and its argument checks.

The conversion from scipy to shlight's convention (docs/conventions.md):

scipy's complex harmonics include the Condon-Shortley phase,
    Y_l^m(theta, phi) = (-1)^m K_l^m Pbar_l^m(cos theta) e^{i m phi}    (m >= 0),
with K_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) and Pbar_l^m the associated Legendre function
*without* the (-1)^m factor (scipy's lpmv includes it: P_l^m = (-1)^m Pbar_l^m). shlight's real
basis has no Condon-Shortley phase:
    y_l^m  = sqrt(2) K_l^m Pbar_l^m(cos theta) cos(m phi)          (m > 0)
    y_l^0  = K_l^0 P_l(cos theta)
    y_l^-m = sqrt(2) K_l^m Pbar_l^m(cos theta) sin(m phi)          (m > 0).
Since Re Y_l^m = (-1)^m K Pbar cos(m phi) and Im Y_l^m = (-1)^m K Pbar sin(m phi):
    y_l^m  = sqrt(2) (-1)^m Re Y_l^m,    y_l^-m = sqrt(2) (-1)^m Im Y_l^m,    y_l^0 = Re Y_l^0.
Check at l = 1: Y_1^1 = -sqrt(3/(8 pi)) sin(theta) e^{i phi}, so y_1^1 = sqrt(2)(-1)(-sqrt(3/(8 pi)))
sin(theta) cos(phi) = sqrt(3/(4 pi)) x = +0.488603 x, as the table in docs/conventions.md says.

Angles: (x, y, z) = (sin theta cos phi, sin theta sin phi, cos theta), theta from +z.
scipy >= 1.15: sph_harm_y(l, m, theta, phi) (polar first). Older: sph_harm(m, l, phi, theta)
(order m, l; azimuth first).
"""
import math

import numpy as np
import pytest
import scipy.special

import shlight

LMAX = 30


def scipy_complex(l, m, theta, phi):
    if hasattr(scipy.special, "sph_harm_y"):
        return scipy.special.sph_harm_y(l, m, theta, phi)
    return scipy.special.sph_harm(m, l, phi, theta)  # pragma: no cover (old scipy)


def scipy_real_basis(dirs, lmax):
    """(N, (lmax+1)^2) values of shlight's real basis from scipy, in float64."""
    d = np.asarray(dirs, dtype=np.float64)
    d = d / np.linalg.norm(d, axis=1, keepdims=True)
    theta = np.arctan2(np.hypot(d[:, 0], d[:, 1]), d[:, 2])  # accurate near the poles, unlike arccos(z)
    phi = np.arctan2(d[:, 1], d[:, 0])
    out = np.empty((len(d), (lmax + 1) ** 2))
    for l in range(lmax + 1):
        out[:, l * (l + 1)] = scipy_complex(l, 0, theta, phi).real
        for m in range(1, l + 1):
            y = scipy_complex(l, m, theta, phi)
            sign = -1.0 if m % 2 else 1.0
            out[:, l * (l + 1) + m] = math.sqrt(2.0) * sign * y.real
            out[:, l * (l + 1) - m] = math.sqrt(2.0) * sign * y.imag
    return out


def unit_dirs(n, seed):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    poles = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0], [0, 1.0, 0], [0, -1.0, 0], [-1.0, 0, 0],
                      [1e-9, 0, 1.0], [0, -1e-12, -1.0]])
    poles /= np.linalg.norm(poles, axis=1, keepdims=True)
    return np.ascontiguousarray(np.vstack([poles, d]))


@pytest.fixture(scope="module")
def reference():
    dirs = unit_dirs(150, 7)
    return dirs, scipy_real_basis(dirs, LMAX)


def test_first_values_match_the_conventions_table():
    d = np.array([[0.6, 0.0, 0.8], [0.0, 1.0, 0.0]])
    y = shlight.basis(d, 1)
    c = math.sqrt(3 / (4 * math.pi))
    assert y[0] == pytest.approx([0.5 / math.sqrt(math.pi), 0.0, c * 0.8, c * 0.6], abs=1e-15)
    assert y[1, 1] == pytest.approx(c, abs=1e-15)  # y_1,-1 = +0.488603 y


@pytest.mark.parametrize("lmax", [0, 1, 2, 3, 6, 7, 12, 20, LMAX])
def test_float64_matches_scipy(reference, lmax):
    dirs, ref = reference
    n = (lmax + 1) ** 2
    y = shlight.basis(dirs, lmax)
    assert y.dtype == np.float64 and y.shape == (len(dirs), n) and y.flags.c_contiguous
    np.testing.assert_allclose(y, ref[:, :n], rtol=0, atol=2e-13)


@pytest.mark.parametrize("lmax", [0, 2, 6, 7, 16, LMAX])
def test_float32_matches_scipy(reference, lmax):
    dirs, ref = reference
    n = (lmax + 1) ** 2
    d32 = dirs.astype(np.float32)
    y = shlight.basis(d32, lmax)
    assert y.dtype == np.float32 and y.shape == (len(dirs), n)
    # Against scipy at the float32 directions themselves (normalized in float64).
    ref32 = scipy_real_basis(d32, lmax)
    np.testing.assert_allclose(y, ref32, rtol=0, atol=3e-5)
    # And the float32 result is the float64 one to float32 rounding.
    np.testing.assert_allclose(y, shlight.basis(d32.astype(np.float64), lmax), rtol=0, atol=3e-5)


def test_every_band_is_orthonormal_under_the_addition_theorem(reference):
    # sum_m y_lm(s)^2 = (2l+1)/(4 pi) for every s: an independent check of every normalization.
    dirs, _ = reference
    y = shlight.basis(dirs, LMAX)
    for l in range(LMAX + 1):
        s = (y[:, l * l:(l + 1) ** 2] ** 2).sum(axis=1)
        np.testing.assert_allclose(s, (2 * l + 1) / (4 * math.pi), rtol=1e-12)


def test_out_buffer_threads_and_large_batches():
    dirs = unit_dirs(20000, 3)  # large enough for the parallel path
    ref = shlight.basis(dirs, 9, threads=1)
    out = np.full((len(dirs), 100), np.nan)
    got = shlight.basis(dirs, 9, out=out, threads=2)
    assert got is out
    assert np.array_equal(out, ref)
    assert np.array_equal(shlight.basis(dirs, 9), ref)
    # Batches and single directions give the same bits.
    assert np.array_equal(shlight.basis(dirs[5:6].copy(), 9)[0], ref[5])
    d32 = dirs.astype(np.float32)
    o32 = np.empty((len(dirs), 16), np.float32)
    assert shlight.basis(d32, 3, out=o32) is o32
    assert np.array_equal(o32, shlight.basis(d32, 3, threads=1))
    assert shlight.basis(np.empty((0, 3)), 4).shape == (0, 25)


def test_wrong_types_shapes_and_layouts_raise():
    d = unit_dirs(10, 1)
    with pytest.raises(TypeError, match=r"dirs: expected a float32 or float64 numpy array, got a list"):
        shlight.basis(d.tolist(), 2)
    with pytest.raises(TypeError, match=r"int64 array"):
        shlight.basis(np.zeros((3, 3), np.int64), 2)
    with pytest.raises(TypeError, match=r"float16"):
        shlight.basis(d.astype(np.float16), 2)
    with pytest.raises(ValueError, match=rf"dirs: expected shape \(N, 3\), got float64 array of shape \({len(d)}, 2\)"):
        shlight.basis(np.ascontiguousarray(d[:, :2]), 2)
    with pytest.raises(ValueError, match=r"dirs: expected shape \(N, 3\)"):
        shlight.basis(d.ravel(), 2)
    with pytest.raises(ValueError, match=r"C-contiguous.*ascontiguousarray"):
        shlight.basis(d[::2], 2)
    with pytest.raises(ValueError, match=r"C-contiguous"):
        shlight.basis(np.asfortranarray(d), 2)
    with pytest.raises(ValueError, match=r"lmax 257 is out of range \(supported: 0..=256\)"):
        shlight.basis(d, 257)
    with pytest.raises((OverflowError, TypeError)):
        shlight.basis(d, -1)
    # out= errors.
    with pytest.raises(TypeError, match=r"out: expected a float64 array like dirs, got a float32 array"):
        shlight.basis(d, 2, out=np.empty((len(d), 9), np.float32))
    n = len(d)
    with pytest.raises(ValueError, match=rf"out: expected shape \({n}, 9\), got float64 array of shape \({n}, 4\)"):
        shlight.basis(d, 2, out=np.empty((n, 4)))
    with pytest.raises(ValueError, match=r"out: the array must be C-contiguous"):
        shlight.basis(d, 2, out=np.empty((len(d), 18))[:, ::2])
    ro = np.empty((len(d), 9))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match=r"out:"):
        shlight.basis(d, 2, out=ro)
    with pytest.raises(ValueError, match=r"threads=0 is out of range"):
        shlight.basis(d, 2, threads=0)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_nan_inf_and_non_unit_directions_raise_naming_the_row(dtype):
    d = unit_dirs(40, 2).astype(dtype)
    for row, bad, what in [(0, [np.nan, 0, 1], "is not finite"), (17, [0, np.inf, 0], "is not finite"),
                           (39, [0, 0, 0], "is not a unit vector"), (5, [0, 2, 0], "is not a unit vector"),
                           (8, [0, 0, 1.0011], "is not a unit vector")]:
        x = d.copy()
        x[row] = bad
        with pytest.raises(ValueError, match=rf"^dirs: row {row} of the directions, .* {what}"):
            shlight.basis(x, 3)
    # The tolerance: | |d|^2 - 1 | <= 1e-3.
    assert shlight.UNIT_TOLERANCE == 1e-3
    ok = np.array([[0, 0, math.sqrt(1.0009)], [math.sqrt(0.9991), 0, 0]], dtype=dtype)
    shlight.basis(ok, 2)
    with pytest.raises(ValueError, match="row 1"):
        shlight.basis(np.array([[0, 0, 1], [0, 0, math.sqrt(1.0012)]], dtype=dtype), 2)


def test_first_bad_row_is_named_in_a_parallel_batch():
    d = unit_dirs(30000, 4)
    d[21000] = [np.nan, 0, 0]
    d[7000] = [0, 3, 0]
    d[29999] = [0, 0, 0]
    for threads in [None, 1, 2]:
        with pytest.raises(ValueError, match=r"^dirs: row 7000 of the directions, \(0, 3, 0\)"):
            shlight.basis(d, 8, threads=threads)
