"""Environment-map bindings against the shlight command line (bit for bit: the same Rust code),
image I/O round trips, and the errors for missing, cut and corrupt files and bad texels."""
import shutil
import warnings

import numpy as np
import pytest

import shlight

ANGULAR = "probes/grace_probe.hdr"    # 1000 x 1000 angular map
CROSS = "probes/grace_cross.hdr"      # 768 x 1024 vertical cross
LATLONG = "probes/probulator_grace_latlong.hdr"  # 256 x 128


def cli_coeffs(cli, *args):
    return np.array(cli.json("project", *args)["coefficients"])


@pytest.mark.parametrize("probe,lmax", [(ANGULAR, 4), (CROSS, 6), (LATLONG, 8)])
def test_project_file_equals_the_cli(data, cli, probe, lmax):
    want = cli_coeffs(cli, data / probe, "--lmax", lmax)
    got = shlight.project_file(data / probe, lmax)
    assert got.shape == ((lmax + 1) ** 2, 3) and got.dtype == np.float64
    assert np.array_equal(got, want)
    # The same through an array: read_image, then project in the detected layout.
    im = shlight.read_image(data / probe)
    assert im.dtype == np.float32 and im.ndim == 3 and im.shape[2] == 3 and im.flags.c_contiguous
    assert np.array_equal(shlight.project(im, None, lmax), want)
    image, layout = shlight.load_map(data / probe)
    assert np.array_equal(image, im)
    assert np.array_equal(shlight.project(im, layout, lmax), want)


def test_project_options_equal_the_cli(data, cli):
    p = data / CROSS
    args = ["--lmax", 5, "--rotate", "axis-angle:0,1,0,30", "--window", "hanning"]
    want = cli_coeffs(cli, p, *args)
    assert np.array_equal(shlight.project_file(p, 5, rotation="axis-angle:0,1,0,30", window="hanning"), want)
    m = shlight.rotation_matrix("axis-angle:0,1,0,30")
    assert np.array_equal(shlight.project(shlight.read_image(p), "vcross", 5, rotation=m, window="hanning"), want)
    # Per-texel and separable on the lat-long map, as the CLI's --method.
    q = data / LATLONG
    for method in ["per-texel", "separable"]:
        assert np.array_equal(shlight.project_file(q, 4, method=method), cli_coeffs(cli, q, "--lmax", 4, "--method", method))
    # Thread counts do not change the bits.
    assert np.array_equal(shlight.project_file(p, 5, threads=1), shlight.project_file(p, 5, threads=2))


def test_faces_equal_the_cli(data, cli, tmp_path):
    pattern = str(tmp_path / "env_{face}.pfm")
    cli.run("convert", data / CROSS, "--to", "faces", "--size", 32, "-o", pattern)
    want = cli_coeffs(cli, "--faces", pattern, "--lmax", 4)
    assert np.array_equal(shlight.project_file(None, 4, faces=pattern), want)
    assert np.array_equal(shlight.project_file(pattern, 4), want)
    faces = np.stack([shlight.read_image(pattern.replace("{face}", f)) for f in ["px", "nx", "py", "ny", "pz", "nz"]])
    assert faces.shape == (6, 32, 32, 3)
    assert np.array_equal(shlight.project(faces, "faces", 4), want)
    image, layout = shlight.load_map(faces=pattern)
    assert layout == "faces" and np.array_equal(image, faces)
    # convert_map gives the CLI's faces.
    got = shlight.convert_map(shlight.read_image(data / CROSS), "vcross", "faces", 32)
    assert np.array_equal(got, faces)


@pytest.mark.parametrize("layout,size,ext", [("latlong", "64", "pfm"), ("angular", "48", "exr"), ("faces", "16", "pfm"),
                                             ("hcross", "12", "exr")])
def test_reconstruct_equals_the_cli(data, cli, tmp_path, layout, size, ext):
    coeffs = tmp_path / "c.json"
    cli.run("project", data / LATLONG, "--lmax", 6, "-o", coeffs)
    c = np.array(__import__("json").loads(coeffs.read_text())["coefficients"])
    out = str(tmp_path / (f"r_{{face}}.{ext}" if layout == "faces" else f"r.{ext}"))
    cli.run("reconstruct", coeffs, "--to", layout, "--size", size, "--window", "lanczos", "-o", out)
    got = shlight.reconstruct(c, layout, size, window="lanczos")
    if layout == "faces":
        want = np.stack([shlight.read_image(out.replace("{face}", f)) for f in ["px", "nx", "py", "ny", "pz", "nz"]])
    else:
        want = shlight.read_image(out)
    assert got.dtype == np.float32 and got.shape == want.shape
    assert np.array_equal(got, want)
    assert np.array_equal(shlight.reconstruct(c, layout, int(size), window="lanczos"), got)


def test_reconstruct_sizes_and_channels():
    c = np.zeros((4, 3))
    c[0] = [1.0, 2.0, 3.0]
    assert shlight.reconstruct(c, "latlong", "32x8").shape == (8, 32, 3)
    assert shlight.reconstruct(c, "latlong", (32, 8)).shape == (8, 32, 3)
    assert shlight.reconstruct(c, "vcross", 4).shape == (16, 12, 3)
    grey = shlight.reconstruct(c[:, 0], "latlong", 4)
    np.testing.assert_allclose(grey, 1.0 / (2 * np.sqrt(np.pi)), rtol=1e-6)
    with pytest.raises(ValueError, match=r"size: a vcross map must be 3N×4N"):
        shlight.reconstruct(c, "vcross", "10x10")
    with pytest.raises(ValueError, match=r"size: size 'big': expected WxH"):
        shlight.reconstruct(c, "latlong", "big")
    with pytest.raises(ValueError, match="size: zero size"):
        shlight.reconstruct(c, "latlong", (0, 4))
    with pytest.raises(ValueError, match=r"size: image size \d+×\d+ is too large"):
        shlight.reconstruct(c, "latlong", (2**33, 2**33))  # the library's cap, before any allocation
    with pytest.raises(TypeError, match="size: expected"):
        shlight.reconstruct(c, "latlong", 3.5)
    with pytest.raises(ValueError, match="unknown layout 'globe'"):
        shlight.reconstruct(c, "globe", 8)
    with pytest.raises(ValueError, match=r"coeffs: cannot make an RGB image of 2-channel coefficients"):
        shlight.reconstruct(np.ones((4, 2)), "latlong", 4)


def test_image_round_trips(tmp_path):
    rng = np.random.default_rng(3)
    im = (rng.random((5, 7, 3)) * 4).astype(np.float32)
    for ext in ["pfm", "exr"]:
        p = tmp_path / f"a.{ext}"
        shlight.write_image(p, im)
        assert np.array_equal(shlight.read_image(p), im)
    shlight.write_image(tmp_path / "a.hdr", im)
    # RGBE: 8-bit mantissas on the pixel's largest channel's exponent (values < 4: steps of 1/64).
    np.testing.assert_allclose(shlight.read_image(tmp_path / "a.hdr"), im, rtol=0, atol=1 / 64)
    shlight.write_image(tmp_path / "h.exr", im, half=True)
    np.testing.assert_allclose(shlight.read_image(tmp_path / "h.exr"), im, rtol=1e-3)
    ldr = np.clip(im / 4, 0, 1).astype(np.float32)
    shlight.write_image(tmp_path / "a.png", ldr)
    back = shlight.read_image(tmp_path / "a.png")  # sRGB decoded to linear
    np.testing.assert_allclose(back, ldr, atol=0.01)
    # Six faces through a {face} pattern.
    faces = (rng.random((6, 4, 4, 3))).astype(np.float32)
    shlight.write_image(str(tmp_path / "f_{face}.pfm"), faces)
    assert np.array_equal(shlight.read_image(tmp_path / "f_ny.pfm"), faces[3])
    # Writing is atomic: no temporary file is left.
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    with pytest.raises(ValueError, match="unknown output image extension"):
        shlight.write_image(tmp_path / "a.tiff", im)
    with pytest.raises(ValueError, match="cannot write JPEG"):
        shlight.write_image(tmp_path / "a.jpg", im)
    with pytest.raises(TypeError, match="image: expected a float32 numpy array, got a float64"):
        shlight.write_image(tmp_path / "a.pfm", im.astype(np.float64))
    with pytest.raises(ValueError, match="writing the faces layout needs an output pattern"):
        shlight.write_image(tmp_path / "f.pfm", faces)
    with pytest.raises(ValueError, match="tonemap"):
        shlight.write_image(tmp_path / "a.png", im, tonemap="magic")
    with pytest.raises(FileNotFoundError, match="cannot write"):
        shlight.write_image(tmp_path / "no" / "such" / "dir.pfm", im)


def test_missing_cut_and_corrupt_files(data, tmp_path):
    missing = tmp_path / "missing.hdr"
    with pytest.raises(FileNotFoundError, match="missing.hdr"):
        shlight.read_image(missing)
    with pytest.raises(FileNotFoundError, match="missing.hdr"):
        shlight.project_file(missing, 2)
    cut = tmp_path / "cut.hdr"
    shutil.copy(data / ANGULAR, cut)
    with open(cut, "r+b") as f:
        f.truncate(cut.stat().st_size // 2)
    with pytest.raises(ValueError, match=r"^" + str(cut).replace("\\", "\\\\")):
        shlight.read_image(cut)
    with pytest.raises(ValueError, match="cut.hdr"):
        shlight.project_file(cut, 2)
    junk = tmp_path / "junk.exr"
    junk.write_bytes(b"this is not an image at all")
    with pytest.raises(ValueError, match=r"junk.exr: wrong magic: an OpenEXR file"):
        shlight.read_image(junk)
    empty = tmp_path / "empty.pfm"
    empty.write_bytes(b"")
    with pytest.raises(ValueError, match="empty.pfm: the file is empty"):
        shlight.read_image(empty)
    bad_pfm = tmp_path / "bad.pfm"
    bad_pfm.write_bytes(b"PF\n4 4\n-1\n" + b"\0" * 20)
    with pytest.raises(ValueError, match="bad.pfm"):
        shlight.load_map(bad_pfm)


def test_bad_texels_raise_unless_sanitized(tmp_path):
    im = np.full((8, 16, 3), 0.5, np.float32)
    im[2, 5] = [np.nan, 0, 0]
    im[3, 1] = [0, np.inf, 0]
    with pytest.raises(ValueError, match=r"image: 2 texels are NaN or infinite \(the first at x=5, y=2\); pass sanitize=True"):
        shlight.project(im, "latlong", 2)
    with pytest.warns(UserWarning, match="set 2 NaN/infinite texel"):
        c = shlight.project(im, "latlong", 2, sanitize=True)
    fixed = im.copy()
    fixed[2, 5] = fixed[3, 1] = 0
    assert np.array_equal(c, shlight.project(fixed, "latlong", 2))
    neg = np.full((8, 16, 3), 0.5, np.float32)
    neg[0, 0, 1] = -1
    with pytest.raises(ValueError, match="1 texel is negative"):
        shlight.project(neg, "latlong", 2)
    # In a file: the message names the file, as the CLI's.
    p = tmp_path / "nan.pfm"
    shlight.write_image(p, im)
    with pytest.raises(ValueError, match=r"nan.pfm: 2 texels are NaN or infinite .*--sanitize"):
        shlight.project_file(p, 2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert np.array_equal(shlight.project_file(p, 2, sanitize=True), c)
    with pytest.raises(ValueError, match="NaN or infinite"):
        shlight.convert_map(im, "latlong", "angular", 8)


def test_image_argument_checks(data):
    im = np.ones((8, 16, 3), np.float32)
    with pytest.raises(TypeError, match="image: expected a float32 numpy array, got a float64"):
        shlight.project(im.astype(np.float64), "latlong", 2)
    with pytest.raises(ValueError, match="image: the array must be C-contiguous"):
        shlight.project(np.ones((16, 8, 3), np.float32).transpose(1, 0, 2), "latlong", 2)
    with pytest.raises(ValueError, match=r"image: expected shape"):
        shlight.project(np.ones((8, 16), np.float32), "latlong", 2)
    with pytest.raises(ValueError, match=r"image: expected shape \(6, "):
        shlight.project(im, "faces", 2)
    with pytest.raises(ValueError, match=r"image: a vcross map must be 3N×4N"):
        shlight.project(im, "vcross", 2)
    with pytest.raises(ValueError, match="image: cannot tell the layout of a 13×8 image from its aspect ratio"):
        shlight.project(np.ones((8, 13, 3), np.float32), None, 2)
    with pytest.raises(ValueError, match="unknown layout"):
        shlight.project(im, "cylinder", 2)
    with pytest.raises(ValueError, match="method: expected"):
        shlight.project(im, "latlong", 2, method="fast")
    with pytest.raises(ValueError, match="image: the separable projection needs a lat-long map, not angular"):
        shlight.project(np.ones((8, 8, 3), np.float32), "angular", 2, method="separable")
    with pytest.raises(ValueError, match="lmax 300 is out of range"):
        shlight.project(im, "latlong", 300)
    with pytest.raises(ValueError, match='window: bad window spec "x"'):
        shlight.project(im, "latlong", 2, window="x")
    with pytest.raises(ValueError, match="rotation 'turn'"):
        shlight.project(im, "latlong", 2, rotation="turn")
    with pytest.raises(ValueError, match="not both"):
        shlight.project_file(data / LATLONG, 2, faces="a,b,c,d,e,f")
    with pytest.raises(ValueError, match="no input map"):
        shlight.project_file(None, 2)
    with pytest.raises(ValueError, match="expected six comma-separated files"):
        shlight.project_file(None, 2, faces="a,b")


def test_progress_is_reported_and_its_errors_raise(data):
    calls = []
    shlight.project_file(data / ANGULAR, 2, progress=lambda *a: calls.append(a))
    assert calls and calls[-1] == ("projecting", 1000, 1000)
    assert all(isinstance(s, str) and 0 <= d <= t for s, d, t in calls)
    calls.clear()
    shlight.reconstruct(np.ones((9, 3)), "faces", 8, progress=lambda *a: calls.append(a))
    assert calls[-1] == ("reconstructing", 48, 48)
    calls.clear()
    shlight.convert_map(np.ones((8, 16, 3), np.float32), "latlong", "angular", 10, progress=lambda *a: calls.append(a))
    assert calls[-1] == ("converting", 10, 10)

    def stop(stage, done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        shlight.project(shlight.read_image(data / LATLONG), "latlong", 2, progress=stop)
