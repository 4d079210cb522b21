"""Coefficient files and engine exports from Python equal the CLI's, byte for byte."""
import json

import numpy as np
import pytest

import shlight


@pytest.fixture(scope="module")
def grace(cli, data, tmp_path_factory):
    p = tmp_path_factory.mktemp("export") / "grace.json"
    cli.run("project", data / "probes" / "grace_probe.hdr", "--lmax", 2, "-o", p)
    return p


def test_load_coeffs_reads_what_the_cli_wrote(grace):
    coeffs, info = shlight.load_coeffs(grace)
    doc = json.loads(grace.read_text())
    assert coeffs.dtype == np.float64 and coeffs.shape == (9, 3)
    assert np.array_equal(coeffs, np.array(doc["coefficients"]))
    assert info["quantity"] == "radiance" and info["source"] == "grace_probe.hdr" and info["layout"] == "angular"


def test_save_coeffs_round_trips_and_the_cli_reads_it(cli, grace, tmp_path):
    coeffs, _ = shlight.load_coeffs(grace)
    out = tmp_path / "again.json"
    shlight.save_coeffs(out, coeffs, source="grace_probe.hdr", layout="angular", map_size=[1500, 1500])
    back, info = shlight.load_coeffs(out)
    assert np.array_equal(back, coeffs) and info["map_size"] == [1500, 1500]
    # The CLI's own export of our file equals its export of its file.
    a = cli.run("export", grace, "--to", "unity").stdout
    b = cli.run("export", out, "--to", "unity").stdout
    assert a == b
    with pytest.raises(ValueError, match="cannot be an extra key"):
        shlight.save_coeffs(out, coeffs, lmax=3)


@pytest.mark.parametrize("target", ["threejs", "gltf", "unity", "glsl", "hlsl", "wgsl"])
def test_export_equals_the_cli(cli, grace, target):
    coeffs, info = shlight.load_coeffs(grace)
    text, notes = shlight.export(coeffs, target, source=info["source"])
    assert text == cli.run("export", grace, "--to", target).stdout
    back = shlight.import_export(text, target)
    assert back.shape == (9, 3)
    np.testing.assert_allclose(back, coeffs, rtol=1e-6, atol=1e-6)


def test_export_errors(grace, tmp_path):
    coeffs, _ = shlight.load_coeffs(grace)
    with pytest.raises(ValueError, match="unknown export target 'babylon'"):
        shlight.export(coeffs, "babylon")
    with pytest.raises(ValueError, match="3 channels"):
        shlight.export(np.zeros((9, 2)), "threejs")
    with pytest.raises(ValueError, match="not .lmax.1.\\*\\*2|is not \\(lmax\\+1\\)"):
        shlight.export(np.zeros((8, 3)), "threejs")
    with pytest.raises(ValueError, match="NaN"):
        shlight.export(np.full((9, 3), np.nan), "threejs")
    with pytest.raises(FileNotFoundError, match="missing.json"):
        shlight.load_coeffs(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "shlight-coeffs", "lmax": 1, "coefficients": [[1.0]]}')
    with pytest.raises(ValueError, match="bad.json"):
        shlight.load_coeffs(bad)
